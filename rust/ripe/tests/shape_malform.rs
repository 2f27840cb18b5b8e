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
                .filter(|uv| atlas::chart_at(**uv).is_some_and(|c| c >= 1))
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
    let e = Species::from_json(&doc.to_string()).unwrap_err();
    let Error::Invalid(errs) = e else {
        panic!("{e}")
    };
    let paths: Vec<&str> = errs.iter().map(|e| e.path.as_str()).collect();
    for p in [
        "malformations.kinds[0].strength.max",
        "malformations.kinds[1].name",
        "malformations.onset.max",
    ] {
        assert!(paths.contains(&p), "{p} not in {paths:?}");
    }
    doc["malformations"]["kinds"][0]["kind"] = serde_json::json!("wobbly");
    let e = Species::from_json(&doc.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.contains("malformations.kinds[0].kind"), "{e}");
}

/// `flattened` squashes each node's offset jitter with its offset: the range of every axis of
/// `variation.offset` is `1 − a` times the preset's on the nodes it brings closer. (Kept whole,
/// the jitter bent the squat apple's centre curve tighter than its tube's radius.)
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
    let mut jittered = 0;
    for (i, (before, after)) in fuji.shape.nodes.iter().zip(&out.nodes).enumerate() {
        let (b, f) = (&before.variation.offset, &after.variation.offset);
        for (axis, x, y) in [("x", b.x, f.x), ("y", b.y, f.y), ("z", b.z, f.z)] {
            jittered += usize::from(x.min != 0.0 || x.max != 0.0);
            for (lo, hi) in [(x.min, y.min), (x.max, y.max)] {
                assert!(
                    (hi - lo * (1.0 - a)).abs() < 1e-7,
                    "node {i} offset.{axis}: {lo} became {hi} at strength {a}"
                );
            }
        }
    }
    // Zero ranges would pass the check above trivially: the preset must have some to squash.
    assert!(
        jittered >= 3,
        "only {jittered} non-zero offset ranges in fuji's nodes"
    );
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

/// Abnormal curvature bends the banana without resizing it: its nominal chord keeps its
/// length whether over-curved or straightened, and banana seeds 59, 111 and 127 at deformity 1
/// (over-curved, 167.5-169.7 mm long against the stated 170 mm minimum) are back in range.
#[test]
fn abnormal_curvature_keeps_the_banana_long() {
    use ripe::stages::shape::sample::nominal_skeleton;
    let banana = presets::builtin("banana").expect("banana");
    let chord = |spec: &ripe::ShapeSpec| {
        let skel = nominal_skeleton(spec).expect("skeleton");
        let body = &skel.branches[0];
        skel.nodes[body[0]]
            .position
            .distance(skel.nodes[body[body.len() - 1]].position)
    };
    let base = chord(&banana.shape);
    let mut spec = banana.malformations.clone();
    spec.kinds.retain(|k| k.kind == MalformationKind::Curvature);
    spec.onset = ripe::stages::shape::spec::Interval { min: 0.0, max: 0.0 };
    let (mut over, mut straight) = (0, 0);
    for seed in 0..16u64 {
        let (out, _) = malform::apply(&banana.shape, &spec, seed, 1.0);
        let (was, now) = (
            banana.shape.nodes[1].orientation_deg[2].abs(),
            out.nodes[1].orientation_deg[2].abs(),
        );
        over += usize::from(now > was + 1e-3);
        straight += usize::from(now < was - 1e-3);
        let c = chord(&out);
        assert!(
            (c - base).abs() < 0.002 * base,
            "seed {seed}: chord {:.1} mm, base {:.1} mm",
            c * 1e3,
            base * 1e3
        );
    }
    assert!(
        over > 2 && straight > 2,
        "{over} over-curved, {straight} straightened"
    );
    for seed in [59u64, 111, 127] {
        let v = generate(&banana, seed, 1.0).expect("banana");
        let e = extent_mm(&v);
        assert!(
            e >= banana.shape.size_mm.min,
            "banana {seed} at deformity 1: {e:.1} mm long"
        );
    }
}
