//! Malformations (`shape::malform`) on every shipped preset: none at deformity 0, every
//! deformity-1 item has its malformations at full strength, a required growth is on every
//! deformity-1 item (and its branch is in the mesh), the surface deviation rises with deformity,
//! picks are a deterministic function of (seed, deformity), and bad sections are refused by
//! JSON path.

use ripe::stages::atlas;
use ripe::stages::shape::malform::{self, MalformationKind};
use ripe::{Error, Species, generate, presets};

fn all() -> Vec<Species> {
    presets::ids()
        .map(|id| presets::builtin(id).expect("preset"))
        .collect()
}

const SEEDS: u64 = 6;

#[test]
fn deformity_drives_how_many_and_how_strong() {
    for s in all() {
        assert!(
            !s.malformations.kinds.is_empty(),
            "{}: no malformation vocabulary",
            s.id
        );
        for seed in 0..40 {
            assert!(malform::choose(&s.malformations, seed, 0.0).is_empty());
            let full = malform::choose(&s.malformations, seed, 1.0);
            assert!(!full.is_empty(), "{} seed {seed}: none at 1", s.id);
            for (_, a, _) in &full {
                assert_eq!(a.strength, a.full_strength, "{} seed {seed}", s.id);
            }
            // Strength never falls as deformity rises, and the picks are deterministic.
            let half = malform::choose(&s.malformations, seed, 0.5);
            assert_eq!(half, malform::choose(&s.malformations, seed, 0.5));
            for (k, a, _) in &half {
                let f = full.iter().find(|(j, _, _)| j == k).expect("same picks");
                assert!(a.strength.abs() <= f.1.strength.abs());
            }
        }
    }
}

#[test]
fn every_deformity_one_item_of_a_growth_species_has_its_growth() {
    let mut checked = 0;
    for s in all() {
        let required: Vec<&malform::KindSpec> = s
            .malformations
            .kinds
            .iter()
            .filter(|k| {
                k.required && matches!(k.kind, MalformationKind::Growth | MalformationKind::Branch)
            })
            .collect();
        if required.is_empty() {
            continue;
        }
        checked += 1;
        let layout = ripe::stages::shape::atlas_layout(&s).expect("layout");
        for seed in 0..SEEDS {
            let v = generate(&s, seed, 1.0).expect("generate");
            for k in &required {
                assert!(
                    v.malformations.iter().any(|m| m.name == k.name),
                    "{} seed {seed}: no {}",
                    s.id,
                    k.name
                );
            }
            // The growth is real geometry: LOD 0 has texels in a branch chart.
            let in_branch = v.lods[0]
                .uvs
                .iter()
                .filter(|uv| {
                    layout
                        .chart_at(**uv)
                        .is_some_and(|c| c >= 1 && !atlas::CAP_CHARTS.contains(&c))
                })
                .count();
            assert!(
                in_branch > 20,
                "{} seed {seed}: {in_branch} branch vertices",
                s.id
            );
        }
        // The same seed at deformity 0 is a standard item: no growth.
        let v0 = generate(&s, 0, 0.0).expect("generate");
        assert!(v0.malformations.is_empty(), "{}", s.id);
    }
    assert!(checked >= 2, "growth species found: {checked}");
}

#[test]
fn deviation_rises_with_deformity_for_every_preset() {
    for s in all() {
        let mean = |d: f32| {
            (0..SEEDS)
                .map(|seed| generate(&s, seed, d).expect("generate").deviation)
                .sum::<f32>()
                / SEEDS as f32
        };
        let (d0, d5, d1) = (mean(0.0), mean(0.5), mean(1.0));
        eprintln!("{}: mean deviation {d0:.4} / {d5:.4} / {d1:.4}", s.id);
        assert!(
            d0 < d5 && d5 < d1 && d1 > 2.0 * d0,
            "{}: mean deviation {d0} / {d5} / {d1} at deformity 0 / 0.5 / 1",
            s.id
        );
    }
}

#[test]
fn bad_sections_are_refused_by_path() {
    let text = presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "granny_smith")
        .map(|(_, t)| *t)
        .expect("json");
    let mut doc: serde_json::Value = serde_json::from_str(text).expect("parse");
    doc["malformations"]["kinds"][0]["strength"] = serde_json::json!({"min": 0.5, "max": 0.1});
    doc["malformations"]["kinds"][1]["name"] = serde_json::json!("Bad Name");
    doc["malformations"]["onset"] = serde_json::json!({"min": 0, "max": 1.5});
    doc["malformations"]["kinds"][2]["root_radius"] = serde_json::json!(0.1);
    let e = Species::from_json(&doc.to_string()).unwrap_err();
    let Error::Invalid(errs) = e else {
        panic!("{e}")
    };
    let paths: Vec<&str> = errs.iter().map(|e| e.path.as_str()).collect();
    for p in [
        "malformations.kinds[0].strength.max",
        "malformations.kinds[1].name",
        "malformations.onset.max",
        "malformations.kinds[2].root_radius",
    ] {
        assert!(paths.contains(&p), "{p} not in {paths:?}");
    }
    // A tube that starts wider than its lump, or no number at all.
    for bad in [serde_json::json!(1.5), serde_json::json!("wide")] {
        let mut doc = doc.clone();
        doc["malformations"]["kinds"][0] = serde_json::json!({"name": "lump", "kind": "growth"});
        doc["malformations"]["kinds"][0]["root_radius"] = bad.clone();
        let e = Species::from_json(&doc.to_string())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("malformations.kinds[0].root_radius"),
            "{bad}: {e}"
        );
    }
    doc["malformations"]["kinds"][0]["kind"] = serde_json::json!("wobbly");
    let e = Species::from_json(&doc.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("malformations.kinds[0].kind"), "{e}");
}

/// `flattened` squashes each node's offset jitter with its offset: the range of every axis of
/// `variation.offset` is `1 − a` times the preset's on the nodes its `at` range selects (their
/// offsets `1 − a` times closer), and the nodes outside it (fuji's ends: the calyx node and the
/// shoulders under the stalk) keep both; every body node's radius is `1 + a/2` times wider, in
/// the range or not (widened only in it, the ends stepped in and creased the shoulders:
/// `shape_outline`'s `a_flattened_fuji_has_no_rim_crease`). (Kept whole, the jitter bent the
/// squat apple's centre curve tighter than its tube's radius.)
#[test]
fn flattening_squashes_the_offset_jitter_too() {
    let fuji = presets::builtin("fuji").expect("fuji");
    let mut spec = fuji.malformations.clone();
    spec.kinds.retain(|k| k.kind == MalformationKind::Flattened);
    assert_eq!(spec.kinds.len(), 1, "fuji has one flattened kind");
    spec.onset = ripe::stages::shape::spec::Interval { min: 0.0, max: 0.0 };
    let (out, applied) = malform::apply(&fuji.shape, &spec, 3, 1.0);
    let a = applied[0].strength;
    assert!(a > 0.2, "strength {a}");
    // Which nodes it squashes follows from its `at` rule, not from the output: the body chain
    // from the root through each node's first child, node j of n at fraction j / (n − 1).
    let nodes = &fuji.shape.nodes;
    let mut chain = vec![0usize];
    while let Some(c) = (chain[chain.len() - 1] + 1..nodes.len())
        .find(|&c| nodes[c].parent == Some(chain[chain.len() - 1]))
    {
        chain.push(c);
    }
    let at = &spec.kinds[0].at;
    let squashed_nodes: Vec<usize> = chain
        .iter()
        .enumerate()
        .filter(|&(j, _)| {
            let f = j as f32 / (chain.len() - 1) as f32;
            f >= at.min - 1e-6 && f <= at.max + 1e-6
        })
        .map(|(_, &i)| i)
        .collect();
    assert!(
        !squashed_nodes.is_empty() && squashed_nodes.len() < chain.len(),
        "fuji's `at` {at:?} selects {squashed_nodes:?} of the chain {chain:?}"
    );
    let (mut jittered, mut kept) = (0, 0);
    for (i, (before, after)) in fuji.shape.nodes.iter().zip(&out.nodes).enumerate() {
        let squashed = squashed_nodes.contains(&i);
        let factor = if squashed { 1.0 - a } else { 1.0 };
        let widen = if chain.contains(&i) {
            1.0 + 0.5 * a
        } else {
            1.0
        };
        let (r0, r1) = (before.cross_section.radius, after.cross_section.radius);
        assert!(
            (r1 - r0 * widen).abs() < 1e-6 * r0.max(1.0),
            "node {i} radius {r0} became {r1} at strength {a} (squashed: {squashed})"
        );
        for k in 0..3 {
            assert!(
                (after.position[k] - before.position[k] * factor).abs() < 1e-7,
                "node {i} position[{k}]: {} became {} at strength {a} (squashed: {squashed})",
                before.position[k],
                after.position[k]
            );
        }
        kept += usize::from(!squashed && before.position != [0.0; 3]);
        let (b, f) = (&before.variation.offset, &after.variation.offset);
        for (axis, x, y) in [("x", b.x, f.x), ("y", b.y, f.y), ("z", b.z, f.z)] {
            jittered += usize::from(squashed && (x.min != 0.0 || x.max != 0.0));
            for (lo, hi) in [(x.min, y.min), (x.max, y.max)] {
                assert!(
                    (hi - lo * factor).abs() < 1e-7,
                    "node {i} offset.{axis}: {lo} became {hi} at strength {a} (squashed: {squashed})"
                );
            }
        }
    }
    // Zero ranges would pass the check above trivially: the preset must have some to squash,
    // and some nodes past its `at` range to keep.
    assert!(
        jittered >= 3,
        "only {jittered} non-zero offset ranges on fuji's flattened nodes"
    );
    assert!(kept >= 1, "every fuji node was flattened");
}

/// Four of the five deformity-1 items `generate` refused on 2026-12-15 (every one flattened)
/// now give closed, outward, 2-manifold skins of sphere topology on every LOD, with their
/// flattening (the fifth, fuji 44, is a valid skin but too large: a known defect in
/// shape_pipeline.rs).
#[test]
fn the_flattened_items_once_refused_generate() {
    use ripe::stages::shape::check::check_mesh;
    for (id, seed) in [
        ("granny_smith", 16),
        ("granny_smith_growth", 16),
        ("fuji", 39),
        ("fuji", 41),
    ] {
        let s = presets::builtin(id).expect("preset");
        let v = generate(&s, seed, 1.0).unwrap_or_else(|e| panic!("{id} seed {seed}: {e}"));
        assert!(
            v.malformations
                .iter()
                .any(|m| m.kind == MalformationKind::Flattened),
            "{id} seed {seed} is flattened"
        );
        for (k, lod) in v.lods.iter().enumerate() {
            let r = check_mesh(&lod.sub_mesh(0, lod.skin_index_count()));
            assert!(r.is_watertight_sphere(), "{id} seed {seed} LOD{k}: {r:?}");
        }
    }
}

/// The items' largest skin extent in millimetres (LOD 0, parts left out).
fn extent_mm(v: &ripe::Variant) -> f32 {
    let lod = &v.lods[0];
    let s = lod.sub_mesh(0, lod.skin_index_count()).bounds().size();
    s[0].max(s[1]).max(s[2]) * 1e3
}

/// A growth is made on the body as the body's own malformations left it: granny_smith_growth
/// seed 32 picked its growth first and flattening second, so the lump was placed by the
/// unflattened radius and then swallowed by the 1 + a/2 wider body (2.8 mm out of 39.6 mm, a
/// ragged seam in the render). Every deformity-1 item's side growth now stands out of its body
/// node by at least a fifth of that node's radius.
#[test]
fn a_growth_stands_out_of_the_body_it_is_made_on() {
    let s = presets::builtin("granny_smith_growth").expect("preset");
    let mut flattened_first = 0;
    for seed in 0..200u64 {
        let (out, applied) = malform::apply(&s.shape, &s.malformations, seed, 1.0);
        flattened_first += usize::from(
            applied
                .iter()
                .any(|m| m.kind == MalformationKind::Flattened),
        );
        // The required growth is picked first, so its node is the first one added.
        let lump = &out.nodes[s.shape.nodes.len()];
        let body = &out.nodes[lump.parent.expect("growth has a parent")];
        let reach = glam::Vec3::from(lump.position).length() + lump.cross_section.radius;
        let out_by = (reach - body.cross_section.radius) / body.cross_section.radius;
        assert!(
            out_by >= 0.2,
            "seed {seed}: the growth stands {out_by:.3} of the body radius out ({applied:?})"
        );
    }
    assert!(flattened_first > 10, "{flattened_first} flattened items");
}

/// A growth at an end node is sized by the body near that end, not by the end node (issue 10:
/// refitted to nine nodes on its ellipse, the orange's root node is 12.5 mm against a 34 mm
/// body, and its navel, sized by that node, was a thin nipple 5-7.5 mm out by deformity 0.5 that
/// tipped the fruit over). Over seeds 0-39 at deformity 1, every orange with its navel has the
/// lump's radius at least a quarter of the body's widest radius (size 0.3-0.35 of it at full
/// strength; sized by the root node it was 0.11-0.13) and made on a body node whose radius
/// reaches the root, its centre on the body's axis below that node.
#[test]
fn an_orange_navel_is_sized_by_the_body_at_its_end() {
    let s = presets::builtin("orange").expect("preset");
    let n = s.shape.nodes.len();
    let widest = s.shape.nodes[..n]
        .iter()
        .map(|b| b.cross_section.radius)
        .fold(0.0f32, f32::max);
    let mut navels = 0;
    for seed in 0..40u64 {
        let (out, applied) = malform::apply(&s.shape, &s.malformations, seed, 1.0);
        if !applied.iter().any(|m| m.name == "protruding_navel") {
            continue;
        }
        navels += 1;
        let lump = out.nodes[n..]
            .iter()
            .find(|x| x.parent.is_some_and(|p| p < n))
            .expect("the navel's node");
        let rel = lump.cross_section.radius / widest;
        let body = &out.nodes[lump.parent.expect("parent")];
        assert!(
            rel >= 0.25 && body.cross_section.radius >= 0.9 * widest,
            "seed {seed}: the navel's radius is {rel:.3} of the body's widest, made on a node of {:.1} mm ({applied:?})",
            body.cross_section.radius * 1e3
        );
        assert!(
            lump.position[1] < 0.0 && lump.position[0].abs() < 1e-6,
            "seed {seed}: the navel points {:?}",
            lump.position
        );
    }
    assert!(navels >= 10, "{navels} oranges with a navel");
}

/// Conical tapers without swelling: the body keeps its widest radius, so fuji seed 44 at
/// deformity 1 (conical and flattened: its wide end 1 + a and then 1 + a/2 times wider, 140.2 mm
/// across against the 138 mm allowed) stays inside 1.5 × the stated size.
#[test]
fn a_conical_body_tapers_without_swelling() {
    let widest = |nodes: &[ripe::stages::shape::spec::Node]| {
        nodes
            .iter()
            .map(|n| n.cross_section.radius)
            .fold(0.0f32, f32::max)
    };
    for id in ["fuji", "granny_smith", "bell_pepper"] {
        let s = presets::builtin(id).expect("preset");
        let mut spec = s.malformations.clone();
        spec.kinds.retain(|k| k.kind == MalformationKind::Conical);
        assert_eq!(spec.kinds.len(), 1, "{id} has one conical kind");
        spec.onset = ripe::stages::shape::spec::Interval { min: 0.0, max: 0.0 };
        let (out, applied) = malform::apply(&s.shape, &spec, 5, 1.0);
        assert!(applied[0].strength > 0.2, "{id}: {applied:?}");
        let (first, last) = (0, s.shape.nodes.len() - 1);
        let taper = |n: &[ripe::stages::shape::spec::Node]| {
            n[first].cross_section.radius / n[last].cross_section.radius
        };
        assert!(
            widest(&out.nodes) <= widest(&s.shape.nodes) * (1.0 + 1e-6),
            "{id}: widest radius {} -> {}",
            widest(&s.shape.nodes),
            widest(&out.nodes)
        );
        assert!(
            taper(&out.nodes) < 0.8 * taper(&s.shape.nodes),
            "{id}: no taper"
        );
    }
    let fuji = presets::builtin("fuji").expect("fuji");
    let v = generate(&fuji, 44, 1.0).expect("fuji 44");
    let e = extent_mm(&v);
    assert!(
        e <= 1.5 * fuji.shape.size_mm.max,
        "fuji 44 at deformity 1: {e:.1} mm across"
    );
}

/// Abnormal curvature and an irregular bend turn the banana without resizing it: the length of
/// its nominal body along its curve (root to last body node through every body node) stays the
/// preset's whether over-curved or straightened, as a banana's length is measured along the
/// finger (EU 1333/2011). Its chord follows: shorter when over-curved, longer when straightened.
/// (Scaled to keep the chord instead, a curled finger was longer than the atlas rectangle its
/// species is sized for: metres per atlas unit along it +17 % at deformity 0.5 and +47 % at 1
/// on seed 0, and its texels stretched.)
#[test]
fn abnormal_curvature_keeps_the_banana_long() {
    use ripe::stages::shape::sample::nominal_skeleton;
    let banana = presets::builtin("banana").expect("banana");
    let measure = |spec: &ripe::ShapeSpec| {
        let skel = nominal_skeleton(spec).expect("skeleton");
        let body = &skel.branches[0];
        let at = |k: usize| skel.nodes[body[k]].position;
        let along: f32 = (1..body.len()).map(|k| at(k - 1).distance(at(k))).sum();
        (along, at(0).distance(at(body.len() - 1)))
    };
    let (base, base_chord) = measure(&banana.shape);
    for kind in [MalformationKind::Curvature, MalformationKind::Bend] {
        let mut spec = banana.malformations.clone();
        spec.kinds.retain(|k| k.kind == kind);
        spec.onset = ripe::stages::shape::spec::Interval { min: 0.0, max: 0.0 };
        let (mut over, mut straight) = (0, 0);
        for seed in 0..16u64 {
            let (out, _) = malform::apply(&banana.shape, &spec, seed, 1.0);
            let (along, chord) = measure(&out);
            over += usize::from(chord < base_chord - 1e-4);
            straight += usize::from(chord > base_chord + 1e-4);
            assert!(
                (along - base).abs() < 1e-4 * base,
                "{kind:?} seed {seed}: {:.2} mm along the body, {:.2} mm in the preset",
                along * 1e3,
                base * 1e3
            );
        }
        if kind == MalformationKind::Curvature {
            assert!(
                over > 2 && straight > 2,
                "{over} over-curved, {straight} straightened"
            );
        } else {
            assert!(over > 2, "{over} bent");
        }
    }
}

/// Quantile `p` of `v` (nearest rank).
fn quantile(v: &mut [f32], p: f32) -> f32 {
    v.sort_by(f32::total_cmp);
    v[((v.len() - 1) as f32 * p).round() as usize]
}

/// The deformity levels a study shows must look apart (issue 10: the bell pepper at 0 and 0.5
/// was hard to tell apart). Over 16 seeds of every preset, the least deformed tenth of the
/// deformity-0.5 items deviates at least 1.4 times as much as the most deformed tenth of the
/// standard ones, and the median deformity-1 item at least 1.4 times as much as the median
/// deformity-0.5 one. (Before: pepper 1.29, granny_smith_growth 1.32, beefsteak tomato 1.38,
/// carrot 1.39 for the first figure: a lopsided body only moved its sections sideways, and
/// malformations starting as late as deformity 0.4 had a sixth of their strength at 0.5.)
#[test]
fn deformity_levels_are_visibly_apart_on_every_preset() {
    const N: u64 = 16;
    let mut failures = Vec::new();
    for s in all() {
        let devs = |d: f32| -> Vec<f32> {
            (0..N)
                .map(|seed| generate(&s, seed, d).expect("generate").deviation)
                .collect()
        };
        let (mut d0, mut d5, mut d1) = (devs(0.0), devs(0.5), devs(1.0));
        let floor = quantile(&mut d5, 0.1) / quantile(&mut d0, 0.9);
        let step = quantile(&mut d1, 0.5) / quantile(&mut d5, 0.5);
        eprintln!(
            "{}: p10(0.5) / p90(0) {floor:.2}, median(1) / median(0.5) {step:.2}",
            s.id
        );
        if floor < 1.4 || step < 1.4 {
            failures.push(format!(
                "{}: p10(0.5) / p90(0) = {floor:.2}, median(1) / median(0.5) = {step:.2} (both >= 1.4)",
                s.id
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A lopsided body swells on one side between its ends, which keep their sections: the same
/// factor on every node only moved the sections sideways (by about `a R`), and the lopsided
/// pepper looked like the standard one.
#[test]
fn a_lopsided_body_keeps_its_ends_and_swells_between() {
    let s = presets::builtin("bell_pepper").expect("preset");
    let only = malform::MalformationSpec {
        count: ripe::stages::shape::spec::Interval::point(1.0),
        kinds: s
            .malformations
            .kinds
            .iter()
            .filter(|k| k.kind == MalformationKind::Lopsided)
            .cloned()
            .collect(),
        ..s.malformations.clone()
    };
    assert_eq!(only.kinds.len(), 1);
    let (out, applied) = malform::apply(&s.shape, &only, 3, 1.0);
    assert_eq!(applied.len(), 1);
    let n = s.shape.nodes.len();
    let (first, last) = (0, n - 1);
    for end in [first, last] {
        let before = &s.shape.nodes[end].cross_section;
        let after = &out.nodes[end].cross_section;
        let spread = |p: &[f32]| {
            let (lo, hi) = p
                .iter()
                .fold((f32::MAX, f32::MIN), |(a, b), &x| (a.min(x), b.max(x)));
            hi / lo
        };
        // Resampled, not reshaped: the same extremes of the profile.
        assert!(
            (spread(&after.profile) - spread(&before.profile)).abs() < 0.02,
            "end node {end} reshaped: {:?} -> {:?}",
            before.profile,
            after.profile
        );
    }
    // A middle node: one side at least 1 + a/2 times the other, relative to its old profile.
    let mid = &out.nodes[n / 2].cross_section.profile;
    let k = mid.len();
    let old = &s.shape.nodes[n / 2].cross_section;
    // At the old profile's own sample angles (the resampled profile passes through them).
    let m = old.profile.len();
    let ratio: Vec<f32> = (0..k)
        .filter(|i| (i * m) % k == 0)
        .map(|i| mid[i] / old.profile[i * m / k])
        .collect();
    assert_eq!(ratio.len(), m);
    let (lo, hi) = ratio
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    let a = applied[0].strength;
    assert!(
        hi / lo >= 1.0 + a,
        "middle swells {:.3} (a {a:.3})",
        hi / lo
    );
}

/// Widths of a mesh's horizontal slice at `frac` of its height: the smallest and largest over
/// 16 directions (reach one way plus the other), in metres.
fn slice_widths(mesh: &ripe::Mesh, frac: f32) -> (f32, f32) {
    let b = mesh.bounds();
    let y = b.min[1] + frac * (b.max[1] - b.min[1]);
    let dirs: Vec<[f32; 2]> = (0..16)
        .map(|k| {
            let a = k as f32 * std::f32::consts::TAU / 16.0;
            [libm::cosf(a), libm::sinf(a)]
        })
        .collect();
    let mut reach = [f32::NEG_INFINITY; 16];
    for t in mesh.indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
        for e in 0..3 {
            let (a, c) = (p[e], p[(e + 1) % 3]);
            if (a[1] - y) * (c[1] - y) > 0.0 || a[1] == c[1] {
                continue;
            }
            let s = (y - a[1]) / (c[1] - a[1]);
            let (x, z) = (a[0] + (c[0] - a[0]) * s, a[2] + (c[2] - a[2]) * s);
            for (r, d) in reach.iter_mut().zip(&dirs) {
                *r = r.max(x * d[0] + z * d[1]);
            }
        }
    }
    let w: Vec<f32> = (0..8).map(|k| reach[k] + reach[k + 8]).collect();
    (
        w.iter().copied().fold(f32::MAX, f32::min),
        w.iter().copied().fold(0.0, f32::max),
    )
}

/// Deformity makes an ugly pear, never an apple (issue 10): at every deformity the pear keeps its
/// neck, a slice at three quarters of its height at most 0.6 of its widest slice across (about
/// 0.5 at deformity 0; a round apple's is about 0.85), and its height at least 1.35 times its
/// width, over 24 seeds.
#[test]
fn a_pear_keeps_its_neck_at_every_deformity() {
    let s = presets::builtin("pear").expect("preset");
    let mut worst = (0.0f32, f32::MAX);
    for d in [0.0, 0.5, 0.8, 1.0] {
        for seed in 0..24u64 {
            let v = generate(&s, seed, d).expect("generate");
            let lod = &v.lods[0];
            let skin = lod.sub_mesh(0, lod.skin_index_count());
            let widest = (1..40)
                .map(|i| slice_widths(&skin, i as f32 / 40.0).1)
                .fold(0.0, f32::max);
            let neck = slice_widths(&skin, 0.75).0 / widest;
            let b = skin.bounds();
            let hw = (b.max[1] - b.min[1]) / widest;
            worst = (worst.0.max(neck), worst.1.min(hw));
            assert!(
                neck <= 0.6 && hw >= 1.35,
                "pear seed {seed} deformity {d}: neck {neck:.3} of the widest slice, H/W {hw:.3} ({:?})",
                v.malformations
            );
        }
    }
    eprintln!(
        "pear: widest neck {:.3} of the body, lowest H/W {:.3}",
        worst.0, worst.1
    );
}

/// The skin of an item's LOD 0 (its parts left out) as its own closed surface.
fn skin_of(v: &ripe::Variant) -> ripe::Mesh {
    let m = &v.lods[0];
    m.sub_mesh(0, m.skin_index_count())
}

/// The RMS surface distance of `b` from `a` after the similarity alignment of
/// `shape::deviation`, relative to `a`'s size.
fn apart(a: &ripe::Mesh, b: &ripe::Mesh) -> f32 {
    use ripe::stages::shape::deviation::{Reference, surface_deviation};
    let r = Reference::new(&a.positions, &a.indices).expect("reference");
    surface_deviation(&r, &b.positions, &b.indices)
        .expect("deviation")
        .rms
}

fn median(mut v: Vec<f32>) -> f32 {
    v.sort_by(f32::total_cmp);
    v[v.len() / 2]
}

/// Half deformity reads between none and full (issue 10: the tomatoes at deformity 0 and 0.5
/// looked the same on the render sheets, while apples, pear and carrot read). A participant
/// tells two items apart when they differ by more than two standard items of the species do.
/// So per seed, the item at deformity 0.5 is measured against the same seed's standard item
/// and the item at 1 against the one at 0.5 (the same seed keeps its natural variation, so
/// only what the deformity adds is measured), and each step's median over 8 seeds must be at
/// least 2.1 times the median distance between two standard items (seed `s` against seed
/// `s + 100`). Before: beefsteak tomato 1.91 / 1.96, the misshapen one 1.89 / 2.36 (its lobe
/// stayed buried until deformity 0.75); the other species 2.2-3.3 for the first step.
#[test]
fn each_half_of_the_deformity_range_makes_a_clear_step_on_every_preset() {
    const N: u64 = 8;
    const STEP: f32 = 2.1;
    let mut failures = Vec::new();
    for s in all() {
        let (mut first, mut second, mut natural) = (Vec::new(), Vec::new(), Vec::new());
        for seed in 0..N {
            let [m0, m5, m1] =
                [0.0f32, 0.5, 1.0].map(|d| skin_of(&generate(&s, seed, d).expect("generate")));
            let other = skin_of(&generate(&s, seed + 100, 0.0).expect("generate"));
            first.push(apart(&m0, &m5));
            second.push(apart(&m5, &m1));
            natural.push(apart(&m0, &other));
        }
        let nat = median(natural);
        let (a, b) = (median(first) / nat, median(second) / nat);
        eprintln!(
            "{}: steps 0 -> 0.5 {a:.2}, 0.5 -> 1 {b:.2} (x natural)",
            s.id
        );
        if a < STEP || b < STEP {
            failures.push(format!(
                "{}: 0 -> 0.5 is {a:.2}, 0.5 -> 1 is {b:.2} times the distance between two standard items (both >= {STEP})",
                s.id
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The sagitta of a long item's centre line relative to its chord: the skin cut in 20 slices
/// along its principal axis, each slice's centroid, and the farthest of them from the line
/// through the second and the second-last (the end slices are the caps).
fn sagitta(m: &ripe::Mesh) -> f32 {
    use glam::Vec3;
    let p: Vec<Vec3> = m.positions.iter().map(|&q| Vec3::from(q)).collect();
    let mean = p.iter().copied().sum::<Vec3>() / p.len() as f32;
    let mut cov = glam::Mat3::ZERO;
    for &q in &p {
        let d = q - mean;
        cov += glam::Mat3::from_cols(d * d.x, d * d.y, d * d.z);
    }
    let mut axis = Vec3::ONE.normalize();
    for _ in 0..50 {
        axis = (cov * axis).normalize();
    }
    let t: Vec<f32> = p.iter().map(|&q| (q - mean).dot(axis)).collect();
    let (lo, hi) = t
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    const BINS: usize = 20;
    let mut sum = [Vec3::ZERO; BINS];
    let mut count = [0usize; BINS];
    for (&q, &x) in p.iter().zip(&t) {
        let b = (((x - lo) / (hi - lo) * BINS as f32) as usize).min(BINS - 1);
        sum[b] += q;
        count[b] += 1;
    }
    let line: Vec<Vec3> = sum
        .iter()
        .zip(&count)
        .filter(|(_, n)| **n > 0)
        .map(|(s, n)| *s / *n as f32)
        .collect();
    let (a, e) = (line[1], line[line.len() - 2]);
    let dir = (e - a).normalize();
    let far = line
        .iter()
        .map(|&c| (c - a).reject_from_normalized(dir).length())
        .fold(0.0f32, f32::max);
    far / (e - a).length()
}

/// The banana's own figure, its bend (issue 10: deformity 0.5 looked like 0). Real defects are
/// excess or irregular curvature and straight, short or twisted fingers (Codex CXS 205-1997:
/// every class "free of malformation or abnormal curvature of the fingers"). Over 8 seeds, the
/// median change of the centre line's sagitta (relative to the chord) from the same seed's
/// standard item must be at least 0.035 at deformity 0.5 and 0.07 at 1, and the change at 0.5
/// at least a third of the change at 1. Before: 0.030 at 0.5 and 0.074 at 1 (one malformation,
/// starting as late as deformity 0.2, at most 0.9 times the bend and half the time a
/// straightening, which reads as a normal banana); after: 0.038 and 0.085.
#[test]
fn the_banana_bends_away_from_its_standard_shape_by_half_deformity() {
    let banana = presets::builtin("banana").expect("banana");
    let (mut half, mut full) = (Vec::new(), Vec::new());
    for seed in 0..8u64 {
        let [s0, s5, s1] = [0.0f32, 0.5, 1.0]
            .map(|d| sagitta(&skin_of(&generate(&banana, seed, d).expect("banana"))));
        half.push((s5 - s0).abs());
        full.push((s1 - s0).abs());
    }
    let (h, f) = (median(half), median(full));
    eprintln!("banana: sagitta change {h:.3} at deformity 0.5, {f:.3} at 1");
    assert!(
        h >= 0.035 && f >= 0.07 && h >= f / 3.0,
        "banana: the sagitta changes by {h:.3} at deformity 0.5 and {f:.3} at 1 (>= 0.035, >= 0.07, and the first >= a third of the second)"
    );
}

/// Every item reads by half deformity, not only the median (issue 10: a study's participant
/// must tell the levels apart on each item; on the side sheets seeds 0 and 2 of the tomatoes and
/// the banana read mildly at 0.5). For seeds 0-9 of the beefsteak tomatoes, each item at
/// deformity 0.5 lies at least 2.0 times the median distance between two standard items (seed
/// `s` against `s + 100`) from its own standard item; each banana's sagitta moves by at least
/// 0.025 of its chord (its own figure: a bend that hides out of the curve's plane, or that
/// unbends an over-curved finger, moves it little). Before: beefsteak seeds 7 and 8 at 1.17 and
/// 1.64 (a catface drawn on the bottom ring with zippering), the misshapen one's seed 2 at 1.36
/// (its lobe a small sphere among deep ribs); banana seed 0 at 0.002 (the tip bend undoing the
/// over-curvature) and seed 2 at 0.020 (bent towards the viewer).
#[test]
fn every_item_steps_clearly_by_half_deformity_on_the_tomatoes_and_banana() {
    const SEEDS: u64 = 10;
    const STEP: f32 = 2.0;
    const BEND: f32 = 0.025;
    let mut failures = Vec::new();
    for id in ["beefsteak_tomato", "beefsteak_tomato_misshapen"] {
        let s = presets::builtin(id).expect("preset");
        let (mut step, mut natural) = (Vec::new(), Vec::new());
        for seed in 0..SEEDS {
            let [m0, m5] =
                [0.0f32, 0.5].map(|d| skin_of(&generate(&s, seed, d).expect("generate")));
            let other = skin_of(&generate(&s, seed + 100, 0.0).expect("generate"));
            step.push(apart(&m0, &m5));
            natural.push(apart(&m0, &other));
        }
        let nat = median(natural);
        let ratios: Vec<f32> = step.iter().map(|x| x / nat).collect();
        eprintln!("{id}: steps 0 -> 0.5 per seed {ratios:.2?} (x natural)");
        for (seed, r) in ratios.iter().enumerate() {
            if *r < STEP {
                failures.push(format!(
                    "{id} seed {seed}: 0 -> 0.5 is {r:.2} times the distance between two standard items (>= {STEP})"
                ));
            }
        }
    }
    let banana = presets::builtin("banana").expect("banana");
    let mut moves = Vec::new();
    for seed in 0..SEEDS {
        let [s0, s5] =
            [0.0f32, 0.5].map(|d| sagitta(&skin_of(&generate(&banana, seed, d).expect("banana"))));
        moves.push((s5 - s0).abs());
    }
    eprintln!("banana: sagitta change at 0.5 per seed {moves:.3?}");
    for (seed, m) in moves.iter().enumerate() {
        if *m < BEND {
            failures.push(format!(
                "banana seed {seed}: the sagitta moves by {m:.3} of the chord at deformity 0.5 (>= {BEND})"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The widest radius of the skin's lowest `band` of its height (the blossom end), about the
/// vertical line through its vertices' mean, and the widest radius of the whole skin.
fn blossom_band_width(m: &ripe::Mesh, band: f32) -> (f32, f32) {
    let used: std::collections::BTreeSet<u32> = m.indices.iter().copied().collect();
    let p: Vec<[f32; 3]> = used.iter().map(|&i| m.positions[i as usize]).collect();
    let n = p.len() as f32;
    let (cx, cz) = (
        p.iter().map(|q| q[0]).sum::<f32>() / n,
        p.iter().map(|q| q[2]).sum::<f32>() / n,
    );
    let (lo, hi) = p
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), q| (a.min(q[1]), b.max(q[1])));
    let cut = lo + band * (hi - lo);
    let r = |q: &[f32; 3]| libm::hypotf(q[0] - cx, q[2] - cz);
    let low = p
        .iter()
        .filter(|q| q[1] < cut)
        .map(r)
        .fold(0.0f32, f32::max);
    let all = p.iter().map(r).fold(0.0f32, f32::max);
    (low, all)
}

/// A catfaced tomato's blossom end is puckered and furrowed, not flared (issue 10: at deformity
/// 1 the tomatoes' lower lobes flared into a flat star-like skirt). A catface is scarring with
/// channels at the blossom end (US 7 CFR 51.1877 table II: "scars are rough or deep, channels
/// are very deep or wide", damage over a 13 mm circle, serious over 19 mm; California CCR 3
/// § 1472.2: it "generally affect[s] the blossom end"), and a misshapen tomato is "kidney-shaped,
/// lop-sided, elongated, angular" (7 CFR 51.1875), none of which widens the blossom end past the
/// fruit. Measured per seed 0-9 at deformity 1: the widest radius of the lowest 35 % of the
/// skin's height over the same seed's standard item's widest radius (0.91-0.95 at deformity 0)
/// must stay at most 1.2. Before (seeds 0-5): 1.22-1.39 on every seed with a catface (bumps
/// 0.5-0.75 of the radius on the bottom ring and the widest one, 12-19 mm out), up to 1.15 on
/// the others; after (catface channels, lower extra lobes and lopsided swell): at most 1.11 on
/// the beefsteak and 1.17 on the misshapen one (seed 5, a lopsided swell).
#[test]
fn a_catfaced_blossom_end_puckers_rather_than_flares() {
    const SEEDS: u64 = 10;
    const BAND: f32 = 0.35;
    const MOST: f32 = 1.2;
    let mut failures = Vec::new();
    for id in ["beefsteak_tomato", "beefsteak_tomato_misshapen"] {
        let s = presets::builtin(id).expect("preset");
        let mut flare = Vec::new();
        for seed in 0..SEEDS {
            let [m0, m1] =
                [0.0f32, 1.0].map(|d| skin_of(&generate(&s, seed, d).expect("generate")));
            let (_, standard) = blossom_band_width(&m0, BAND);
            let (low, _) = blossom_band_width(&m1, BAND);
            flare.push(low / standard);
        }
        eprintln!("{id}: blossom band / standard width at deformity 1 per seed {flare:.2?}");
        for (seed, f) in flare.iter().enumerate() {
            if *f > MOST {
                failures.push(format!(
                    "{id} seed {seed}: the lowest {BAND} of the height is {f:.2} times as wide as the standard item (<= {MOST})"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The skin's blossom end in polar bins: its vertices between 5 % and `band` of its height from
/// the bottom, in 6 height slices (fractions of the height) and 72 azimuth bins about the
/// vertical line through their mean, each bin's widest radius (0 where a bin is empty).
fn blossom_radii(m: &ripe::Mesh, band: f32) -> Vec<[f32; 72]> {
    const SLICES: usize = 6;
    const BINS: usize = 72;
    let used: std::collections::BTreeSet<u32> = m.indices.iter().copied().collect();
    let p: Vec<[f32; 3]> = used.iter().map(|&i| m.positions[i as usize]).collect();
    let n = p.len() as f32;
    let (cx, cz) = (
        p.iter().map(|q| q[0]).sum::<f32>() / n,
        p.iter().map(|q| q[2]).sum::<f32>() / n,
    );
    let (lo, hi) = p
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), q| (a.min(q[1]), b.max(q[1])));
    let mut widest = vec![[0.0f32; BINS]; SLICES];
    for q in &p {
        let h = (q[1] - lo) / (hi - lo);
        if !(0.05..band).contains(&h) {
            continue;
        }
        let slice = (((h - 0.05) / (band - 0.05) * SLICES as f32) as usize).min(SLICES - 1);
        let (dx, dz) = (q[0] - cx, q[2] - cz);
        let th = libm::atan2f(dz, dx).rem_euclid(std::f32::consts::TAU);
        let bin = ((th / std::f32::consts::TAU * BINS as f32) as usize).min(BINS - 1);
        let w = &mut widest[slice][bin];
        *w = w.max(libm::hypotf(dx, dz));
    }
    widest
}

/// How deep the channels of `with` run against the same item `without` them, in metres: per
/// height slice of the blossom end ([`blossom_radii`]), each azimuth bin's radius lost from
/// `without` to `with`, less the slice's median loss (a channel, not an even shrink); the
/// largest over the slices and bins.
fn channel_depth(with: &ripe::Mesh, without: &ripe::Mesh, band: f32) -> f32 {
    let (a, b) = (blossom_radii(with, band), blossom_radii(without, band));
    let mut deepest = 0.0f32;
    for (ra, rb) in a.iter().zip(&b) {
        let mut lost: Vec<f32> = ra
            .iter()
            .zip(rb)
            .filter(|(x, y)| **x > 0.0 && **y > 0.0)
            .map(|(x, y)| y - x)
            .collect();
        if lost.len() < 36 {
            continue;
        }
        let most = lost.iter().copied().fold(f32::MIN, f32::max);
        deepest = deepest.max(most - median(std::mem::take(&mut lost)));
    }
    deepest
}

/// A catfaced blossom end is furrowed (review of c5f2604: the test above bounds the flare only
/// and would pass with the catface deleted). For seeds 0-9 at deformity 1 of both beefsteak
/// tomatoes, every item with its catface has channels at least `DEEPER_MM` deep across the
/// lowest 35 % of the height against the same item with the catface's strength set to 0 (the
/// other malformations are the same: picks come before strengths), by [`channel_depth`].
/// Measured on the catfaced seeds (0, 1, 3, 4, 7, 8 of both): beefsteak 9.29 9.18 10.63 8.29
/// 9.86 7.44 mm, misshapen 9.22 5.82 6.94 6.27 6.36 7.63 mm; with the catface deleted from the
/// preset or doing nothing the test fails (no catface kind, no catfaced item, or 0 mm). A plain
/// deepest trough between ridges did not do: the misshapen tomato's own deep ribs make 11-16 mm
/// troughs with or without its shallower catface.
#[test]
fn a_catfaced_blossom_end_has_its_channels() {
    const SEEDS: u64 = 10;
    const BAND: f32 = 0.35;
    const DEEPER_MM: f32 = 4.0;
    let mut failures = Vec::new();
    for id in ["beefsteak_tomato", "beefsteak_tomato_misshapen"] {
        let s = presets::builtin(id).expect("preset");
        let mut plain = s.clone();
        let k = plain
            .malformations
            .kinds
            .iter()
            .position(|k| k.name == "catface")
            .expect("a catface kind");
        plain.malformations.kinds[k].strength = ripe::stages::shape::spec::Interval::point(0.0);
        let mut seen = Vec::new();
        for seed in 0..SEEDS {
            let v = generate(&s, seed, 1.0).expect("generate");
            if !v.malformations.iter().any(|m| m.name == "catface") {
                continue;
            }
            let w = generate(&plain, seed, 1.0).expect("generate");
            assert!(
                !w.malformations.iter().any(|m| m.name == "catface"),
                "{id} seed {seed}: the catface is still there at strength 0"
            );
            let depth = channel_depth(&skin_of(&v), &skin_of(&w), BAND) * 1e3;
            seen.push((seed, depth));
            if depth < DEEPER_MM {
                failures.push(format!(
                    "{id} seed {seed}: the catface's channels are {depth:.2} mm deep (>= {DEEPER_MM} mm)"
                ));
            }
        }
        eprintln!("{id}: (seed, catface channel depth mm) {seen:.2?}");
        if seen.len() < 3 {
            failures.push(format!(
                "{id}: only {} catfaced items in seeds 0-{}",
                seen.len(),
                SEEDS - 1
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A lump rises through the skin without a jump at its onset (issue 10: the misshapen tomato's
/// surface jumped 3.1-3.9 mm between deformity onset - 0.001 and onset + 0.001 of its lobe on
/// seeds 0-4, Granny Smith's with its growth 0.24-0.44 mm). Held at its floor of a tenth of the
/// body node's radius, the lump's outer point sat on the node's radius from the first
/// deformity, out of the ribs' troughs, and the field summed its balls into a bump. Per seed
/// 0-4 of both growth species, the largest surface distance (after the deviation's similarity
/// alignment) between the items at the required growth's onset -/+ 0.001 must stay under
/// `MOST_MM`. Before: misshapen tomato 3.52 3.11 3.13 3.90 3.96 mm, Granny Smith 0.31 0.44
/// 0.37 0.36 0.40 mm; after (the lump rising from a metaball radius inside the section's
/// shallowest point): 0.14-0.17 mm and 0.05-0.11 mm.
#[test]
fn a_lump_rises_through_the_skin_without_a_jump_at_its_onset() {
    use ripe::stages::shape::deviation::{Reference, surface_deviation};
    const SEEDS: u64 = 5;
    const MOST_MM: f32 = 0.22;
    let mut failures = Vec::new();
    for id in ["beefsteak_tomato_misshapen", "granny_smith_growth"] {
        let s = presets::builtin(id).expect("preset");
        let mut jumps = Vec::new();
        for seed in 0..SEEDS {
            let (_, growth, _) = malform::choose(&s.malformations, seed, 1.0)
                .into_iter()
                .find(|(k, _, _)| s.malformations.kinds[*k].required)
                .expect("a required growth");
            let onset = growth.onset;
            let [before, after] = [(onset - 0.001).max(0.0), onset + 0.001]
                .map(|d| skin_of(&generate(&s, seed, d).expect("generate")));
            let r = Reference::new(&before.positions, &before.indices).expect("reference");
            let d = surface_deviation(&r, &after.positions, &after.indices).expect("deviation");
            jumps.push(1000.0 * d.max * r.size());
        }
        eprintln!("{id}: surface jump at the growth's onset per seed {jumps:.2?} mm");
        for (seed, j) in jumps.iter().enumerate() {
            if *j > MOST_MM {
                failures.push(format!(
                    "{id} seed {seed}: the surface jumps {j:.2} mm at the growth's onset (<= {MOST_MM} mm)"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The misshapen tomato's fused lobe does not fold into the body under it: at deformity 0.5 and
/// 1, seeds 0-31, at most 3 lobes in 32 are left in a branch slot of the atlas. A lobe's skin
/// takes the body's charts when it projects onto the body without folding (`shape_uv`'s
/// `a_lump_lies_in_its_body_charts_so_lesions_cross_its_join`); one left in its slot is a lobe
/// whose skin turned over itself where it joins the body. Set level at the widest ring (polar
/// 90°) the lobe's underside hung below the body's flatter underside, and the folds lay there
/// (mesh-b's sharpest concave creases within 0.9-1.5 lobe radii of its centre faced down, 0.6-1.1
/// radii below it): 10 of 32 folded at deformity 1 (seeds 1, 8, 10, 12, 15, 16, 18, 23, 29,
/// 30), 4 at 0.5; creases sharper than a 0.5 mm radius round the join on 13 of 32 at 1.
/// Tilted 18° up (polar 72°): 2 and 2 (at 70° 4 and 2, at 75° 6 and 2; at 65° the lobe's top
/// folds into the shoulder instead, 10; at 100° 9 of 16); the creases on 8 of 32. Changing the
/// lobe's size and reach (8 variants), rounding its caps or limiting the catface left 5-16 of
/// 16 folded. Fails on the level lobe (10 and 4).
#[test]
fn the_misshapen_tomatos_lobe_does_not_fold_into_its_body() {
    let sp = presets::builtin("beefsteak_tomato_misshapen").expect("built-in preset");
    let layout = ripe::stages::shape::atlas_layout(&sp).expect("layout");
    for deformity in [0.5, 1.0] {
        let mut folded = Vec::new();
        for seed in 0..32 {
            let v = generate(&sp, seed, deformity).expect("generates");
            assert!(
                v.malformations.iter().any(|m| m.name == "lobe_growth"),
                "seed {seed}: the lobe is required"
            );
            let in_slot = v.lods.iter().any(|lod| {
                lod.indices[..lod.skin_index_count()].iter().any(|&i| {
                    let uv = lod.uvs[i as usize];
                    (1..=layout.slots).any(|c| layout.chart_rect(c).contains(uv))
                })
            });
            if in_slot {
                folded.push(seed);
            }
        }
        assert!(
            folded.len() <= 3,
            "deformity {deformity}: {} of 32 lobes folded into the body (seeds {folded:?})",
            folded.len()
        );
    }
}

/// Counts the misshapen tomato's lobes that keep their own chart (any skin corner of any LOD in
/// one of the species' branch slots) over seeds 0-127 and 128-255 at deformity 0.5 and 1, and
/// prints the seeds (issue 10; a measurement, not a bar: `shape_uv`'s `LEAST_05` and `LEAST_1`
/// hold the bar on seeds 0-15). With the lobe's tube started at 0.65 of its radius
/// (`root_radius`, 2026-12-25): 0 / 4 of seeds 0-127 at 0.5 / 1 (at full radius 2 / 11; 0.5: 0 /
/// 5; 0.8: 2 / 5).
/// `cargo test --release -p ripe --test shape_malform -- --ignored --nocapture unmerged`
#[test]
#[ignore = "a measurement over 512 items: run by hand"]
fn unmerged_lobes_over_seeds_0_to_255() {
    let sp = presets::builtin("beefsteak_tomato_misshapen").expect("preset");
    let layout = ripe::stages::shape::atlas_layout(&sp).expect("layout");
    for first in [0u64, 128] {
        for deformity in [0.5f32, 1.0] {
            let unmerged: Vec<u64> = std::thread::scope(|sc| {
                let jobs: Vec<_> = (0..2u64)
                    .map(|half| {
                        let (sp, layout) = (&sp, &layout);
                        sc.spawn(move || {
                            (first + half * 64..first + half * 64 + 64)
                                .filter(|&seed| {
                                    let v = generate(sp, seed, deformity).expect("generate");
                                    v.malformations.iter().any(|m| m.name == "lobe_growth")
                                        && v.lods.iter().any(|lod| {
                                            lod.indices[..lod.skin_index_count()].iter().any(|&i| {
                                                let uv = lod.uvs[i as usize];
                                                (1..=layout.slots)
                                                    .any(|c| layout.chart_rect(c).contains(uv))
                                            })
                                        })
                                })
                                .collect::<Vec<_>>()
                        })
                    })
                    .collect();
                jobs.into_iter()
                    .flat_map(|j| j.join().expect("thread"))
                    .collect()
            });
            println!(
                "deformity {deformity}: {} of seeds {first}-{} keep their own chart: {unmerged:?}",
                unmerged.len(),
                first + 127
            );
        }
    }
}
