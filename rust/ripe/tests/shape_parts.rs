//! Parts measured on the generated meshes: stalk length, cavity depth and sepal count lie in the
//! preset's ranges; parts are one closed sphere each, in their atlas regions, kept or dropped per
//! LOD as documented; bad parts get validation errors at their JSON paths.
//!
//! Measurements use the skeleton only for the end's axis line; the figures come from the mesh:
//! * cavity depth: the highest skin point (the rim's crest) within 1.5 rim radii of the axis,
//!   down to where the axis line meets the skin (its outermost crossing), on LOD 0's skin; the
//!   rim radius is that crest's distance from the axis;
//! * stalk length: the farthest stalk vertex from that crossing (a chord, so a bent stalk measures
//!   a little short; the tolerance says how much); stalk root: how far its deepest vertex lies
//!   below that crossing along the axis, and whether those vertices are inside the skin (ray
//!   parity);
//! * sepal count: connected components of the calyx ranges.

use glam::Vec3;
use ripe::stages::atlas;
use ripe::stages::shape::check::check_mesh;
use ripe::stages::shape::malform;
use ripe::stages::shape::partspec::PartSpec;
use ripe::stages::shape::sample::{CAVITY_ROUNDING, SampledPart, sample};
use ripe::stages::shape::sweep::Tube;
use ripe::{Error, Limits, Mesh, PartKind, Species, generate, presets};

fn v3(p: [f32; 3]) -> Vec3 {
    Vec3::from(p)
}

/// Every crossing of the line `o + t·dir` (both directions) with the triangles of `m`, as `t`
/// (Möller–Trumbore).
fn line_crossings(m: &Mesh, o: Vec3, dir: Vec3) -> impl Iterator<Item = f32> + '_ {
    m.indices.chunks_exact(3).filter_map(move |t| {
        let (a, b, c) = (
            v3(m.positions[t[0] as usize]),
            v3(m.positions[t[1] as usize]),
            v3(m.positions[t[2] as usize]),
        );
        let (e1, e2) = (b - a, c - a);
        let p = dir.cross(e2);
        let det = e1.dot(p);
        if det.abs() < 1e-14 {
            return None;
        }
        let s = o - a;
        let u = s.dot(p) / det;
        let q = s.cross(e1);
        let v = dir.dot(q) / det;
        if u < 0.0 || v < 0.0 || u + v > 1.0 {
            return None;
        }
        Some(e2.dot(q) / det)
    })
}

/// Outermost crossing of the line `o + t·axis` with the triangles of `m`, as `t`.
fn axis_crossing(m: &Mesh, o: Vec3, axis: Vec3) -> Option<f32> {
    line_crossings(m, o, axis).reduce(f32::max)
}

struct Measured {
    /// Per cavity: its part index, measured depth and rim radius, and the depth drawn for
    /// this item (mm).
    cavity_depth_mm: Vec<(usize, f32, f32, f32)>,
    stalk_length_mm: Vec<f32>,
    /// Per single stalk: how deep its deepest vertex lies below where the end's axis meets the
    /// skin (the cavity's bottom), the preset's `embed_mm` and largest radius, and whether its
    /// deepest vertices lie inside the skin (mm).
    stalk_root: Vec<(f32, f32, f32, bool)>,
    sepals: usize,
}

/// Whether `p` lies inside the closed surface `m`: an odd number of crossings of a ray.
fn inside(m: &Mesh, p: Vec3) -> bool {
    let d = Vec3::new(0.289, 0.913, 0.287).normalize();
    line_crossings(m, p, d).filter(|&t| t > 0.0).count() % 2 == 1
}

fn measure(species: &Species, seed: u64, deformity: f32) -> (Measured, ripe::Variant) {
    let v = generate(species, seed, deformity).expect("generates");
    // The skeleton the pipeline sweeps: the preset's with the item's malformations made (a
    // banana's irregular curvature turns its tip end, and the unbent tube's axis missed it).
    let (malformed, _) = malform::apply(&species.shape, &species.malformations, seed, deformity);
    let skel = sample(&malformed, seed, deformity, &Limits::default()).expect("samples");
    let body = Tube::new(&skel, 0).expect("body tube");
    let lod = &v.lods[0];
    let skin = lod.sub_mesh(0, lod.skin_index_count());
    let mut out = Measured {
        cavity_depth_mm: Vec::new(),
        stalk_length_mm: Vec::new(),
        stalk_root: Vec::new(),
        sepals: 0,
    };
    let ends = |node: usize| usize::from(node != 0);
    let mut bottoms = [None; 2];
    let mut axes = [Vec3::ZERO; 2];
    let mut single_stalk = [None; 2];
    for (i, p) in species.shape.parts.iter().enumerate() {
        let end = ends(p.node());
        let (pole, axis) = body.end_pole(end);
        let o = pole - axis * 0.05;
        let bottom = axis_crossing(&skin, o, axis).map(|t| o + axis * t);
        bottoms[end] = bottom;
        axes[end] = axis;
        if let PartSpec::Stalk(st) = p {
            if st.count.max <= 1 {
                single_stalk[end] = Some((st.embed_mm, st.radius_mm.max));
            }
        }
        if let PartSpec::Cavity(c) = p {
            let bottom = bottom.expect("the axis meets the skin");
            let reach = 1.5 * c.radius_mm.max * 1e-3;
            // The rim: the highest skin point near the axis; its distance from the axis is the
            // rim radius.
            let (rim, width) = skin
                .positions
                .iter()
                .map(|&q| v3(q) - bottom)
                .map(|d| (d.dot(axis), (d - axis * d.dot(axis)).length()))
                .filter(|&(_, r)| r < reach)
                .fold(
                    (f32::NEG_INFINITY, 0.0),
                    |a, b| if b.0 > a.0 { b } else { a },
                );
            let SampledPart::Cavity { depth, .. } = skel.parts[i] else {
                unreachable!("parts are sampled in preset order")
            };
            let drawn = depth - CAVITY_ROUNDING * species.shape.mesh.metaball_radius;
            out.cavity_depth_mm
                .push((i, rim * 1e3, width * 1e3, drawn * 1e3));
        }
    }
    for r in &lod.parts {
        let part = lod.sub_mesh(r.first_index as usize, r.index_count as usize);
        match r.kind {
            PartKind::Stalk => {
                // Which end: the nearer crossing.
                let c = part.positions.iter().map(|&q| v3(q)).sum::<Vec3>()
                    / part.positions.len() as f32;
                let (end, base) = bottoms
                    .iter()
                    .enumerate()
                    .filter_map(|(e, b)| b.map(|b| (e, b)))
                    .min_by(|a, b| a.1.distance(c).total_cmp(&b.1.distance(c)))
                    .expect("a stalk at a measured end");
                if let Some((embed, radius)) = single_stalk[end] {
                    // The root: the stalk's vertices deepest below the bottom along the axis.
                    let depth = |q: Vec3| (base - q).dot(axes[end]);
                    let deepest = part
                        .positions
                        .iter()
                        .map(|&q| depth(v3(q)))
                        .fold(f32::NEG_INFINITY, f32::max);
                    let root_inside = part
                        .positions
                        .iter()
                        .map(|&q| v3(q))
                        .filter(|&q| depth(q) > deepest - 1e-4)
                        .all(|q| inside(&skin, q));
                    out.stalk_root
                        .push((deepest * 1e3, embed, radius, root_inside));
                }
                let far = part
                    .positions
                    .iter()
                    .map(|&q| v3(q).distance(base))
                    .fold(0.0f32, f32::max);
                out.stalk_length_mm.push(far * 1e3);
            }
            PartKind::Calyx => {}
        }
    }
    let calyx: Vec<_> = lod
        .parts
        .iter()
        .filter(|r| r.kind == PartKind::Calyx)
        .collect();
    if let (Some(first), Some(last)) = (calyx.first(), calyx.last()) {
        let all = lod.sub_mesh(
            first.first_index as usize,
            (last.first_index + last.index_count - first.first_index) as usize,
        );
        out.sepals = check_mesh(&all).components;
    }
    (out, v)
}

#[test]
fn parts_measure_within_their_ranges() {
    let mut failures = Vec::new();
    for id in presets::ids() {
        let species = presets::builtin(id).expect("built-in preset");
        if species.shape.parts.is_empty() {
            continue;
        }
        for (seed, deformity) in [(0, 0.0), (1, 0.0), (2, 0.5), (3, 1.0)] {
            let (m, v) = measure(&species, seed, deformity);
            let what = format!("{id} seed {seed} deformity {deformity}");
            // Malformations (issue 11) reshape the ends at deformity > 0 on purpose (an orange's
            // protruding navel fills its cavity, a pear's bent neck deepens the stem cavity):
            // depths are judged on standard items.
            for &(i, d, w, drawn) in m.cavity_depth_mm.iter().filter(|_| deformity == 0.0) {
                let PartSpec::Cavity(c) = species.shape.parts[i] else {
                    unreachable!()
                };
                // The rim-to-bottom depth on the skin is the one drawn for this item (the field
                // carves the bowl back out of the metaballs) within 0.6 mm (it was up to 1.5 mm
                // short before the carve), and in the preset's range widened by the item's
                // natural size; the rim's crest lies within the preset's rim radii, 15% less to
                // 35% more (a tomato's shoulders rise past the rim and read as its crest). The
                // pear's 3-5 mm stem dimple is under two cells wide: its depth is judged on the
                // range only. Measured, seeds 0-3, drawn 1.96 / 1.08 / 1.18 / 1.55 mm: 1.74 /
                // 0.61 / 1.19 / 1.50 as shipped (2.5 mm cells, 2 Taubin passes); 1.79 / 1.14 /
                // 1.44 / 1.49 with no smoothing; 1.94 / 1.49 / 1.53 / 1.73 at 1.25 mm cells. So
                // the smoothing takes most of what is lost (seed 1: 0.53 of its 1.08 mm), the
                // lattice the rest (seed 0: 0.17 mm), and at finer cells the carve's smooth
                // minimum digs up to 0.4 mm past the drawn depth.
                eprintln!("{what}: cavity {i} depth {d:.2} mm (drawn {drawn:.2}), rim {w:.2} mm");
                let small = c.radius_mm.min < 2.0 * species.shape.mesh.cell_size * 1e3;
                let exact = small || (d - drawn).abs() <= 0.6;
                let in_range = d >= 0.85 * c.depth_mm.min - 0.5 && d <= 1.15 * c.depth_mm.max;
                let rim = w >= 0.85 * c.radius_mm.min && w <= 1.35 * c.radius_mm.max;
                if !(exact && in_range && rim) {
                    failures.push(format!(
                        "{what}: cavity {i} {d:.2} mm deep (drawn {drawn:.2}, preset {:?}), \
                         rim radius {w:.2} mm (preset {:?})",
                        c.depth_mm, c.radius_mm
                    ));
                }
            }
            let stalks: Vec<_> = species
                .shape
                .parts
                .iter()
                .filter_map(|p| match p {
                    PartSpec::Stalk(s) => Some(*s),
                    _ => None,
                })
                .collect();
            let (lo, hi) = stalks.iter().fold((f32::INFINITY, 0.0f32), |(lo, hi), s| {
                (
                    lo.min(s.length_mm.min),
                    hi.max(s.length_mm.max + s.radius_mm.max * s.tip_scale.max + 1.0),
                )
            });
            // At deformity 1 the end's nodes turn far enough that the axis line can meet the
            // cavity's wall instead of its bottom; lengths are judged below that.
            for l in m.stalk_length_mm.iter().filter(|_| deformity < 1.0) {
                // A chord of the bent stalk from where the axis meets the skin, which a deformed
                // end tilts: up to 15% short.
                if *l < 0.85 * lo || *l > hi {
                    failures.push(format!("{what}: stalk {l:.1} mm long, preset {lo}..{hi}"));
                }
            }
            // The stalk is rooted on the carved bottom: its root ring lies `embed_mm` below
            // where the axis meets the skin and its domed end 0.3 radii further, within 0.3 mm
            // (on the tube's pole the root lay 2.6-3.6 mm deeper: Granny Smith 4.97 mm for an
            // embed of 2, the pear 6.08 for 3), and inside the skin.
            for &(depth, embed, radius, root_inside) in
                m.stalk_root.iter().filter(|_| deformity < 1.0)
            {
                eprintln!("{what}: stalk root {depth:.2} mm below the bottom (embed {embed})");
                if depth < embed - 0.3 || depth > embed + 0.3 * radius + 0.3 || !root_inside {
                    failures.push(format!(
                        "{what}: stalk root {depth:.2} mm below the skin on the axis (embed_mm \
                         {embed}), inside the skin: {root_inside}"
                    ));
                }
            }
            let sepals: Option<(u32, u32)> = species.shape.parts.iter().find_map(|p| match p {
                PartSpec::Calyx(c) => Some((c.count.min, c.count.max)),
                _ => None,
            });
            if let Some((lo, hi)) = sepals {
                if !(lo as usize..=hi as usize).contains(&m.sepals) {
                    failures.push(format!("{what}: {} sepals, preset {lo}..{hi}", m.sepals));
                }
            }
            // Parts in their own atlas regions.
            let lod = &v.lods[0];
            for r in &lod.parts {
                let rect = atlas::part_rect(r.kind);
                let idx =
                    &lod.indices[r.first_index as usize..(r.first_index + r.index_count) as usize];
                if idx.iter().any(|&i| !rect.contains(lod.uvs[i as usize])) {
                    failures.push(format!("{what}: a {:?} UV outside its region", r.kind));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn lods_keep_the_parts_that_matter() {
    let species = presets::builtin("beefsteak_tomato").expect("preset");
    let v = generate(&species, 4, 0.0).expect("generates");
    let targets = &species.shape.mesh.lod_triangles;
    for (lod, &target) in v.lods.iter().zip(targets) {
        let stalks = lod
            .parts
            .iter()
            .filter(|p| p.kind == PartKind::Stalk)
            .count();
        let sepals = lod
            .parts
            .iter()
            .filter(|p| p.kind == PartKind::Calyx)
            .count();
        assert_eq!(stalks, 1, "every LOD keeps the stalk");
        if target >= ripe::stages::shape::parts::CALYX_MIN_LOD_TRIANGLES {
            assert!(sepals >= 5, "LOD for {target} keeps the sepals");
        } else {
            assert_eq!(sepals, 0, "LOD for {target} drops the sepals");
        }
    }
    // Ranges tile the index list after the skin, in order.
    let lod = &v.lods[0];
    let mut next = lod.skin_index_count() as u32;
    for p in &lod.parts {
        assert_eq!(p.first_index, next);
        next += p.index_count;
    }
    assert_eq!(next as usize, lod.indices.len());
}

fn with_parts(id: &str, edit: impl FnOnce(&mut serde_json::Value)) -> Result<Species, Error> {
    let text = presets::BUILTIN
        .iter()
        .find(|(i, _)| *i == id)
        .map(|(_, t)| *t)
        .expect("preset");
    let mut json: serde_json::Value = serde_json::from_str(text).expect("json");
    edit(&mut json["shape"]["parts"]);
    Species::from_json(&json.to_string())
}

fn error_paths(r: Result<Species, Error>) -> String {
    match r {
        Err(e) => e.to_string(),
        Ok(_) => panic!("a bad part was accepted"),
    }
}

#[test]
fn bad_parts_are_rejected_at_their_paths() {
    // Cavity deeper than the body.
    let msg = error_paths(with_parts("granny_smith", |p| {
        p[0]["depth_mm"] = serde_json::json!({"min": 30, "max": 40});
    }));
    assert!(msg.contains("shape.parts[0].depth_mm.max"), "{msg}");
    assert!(msg.contains("deeper than the body"), "{msg}");
    // Stalk turning back into the skin.
    let msg = error_paths(with_parts("granny_smith", |p| {
        p[1]["bend_deg"] = serde_json::json!({"min": 60, "max": 80});
    }));
    assert!(msg.contains("shape.parts[1].bend_deg.max"), "{msg}");
    // Stalk that never leaves its cavity.
    let msg = error_paths(with_parts("granny_smith", |p| {
        p[1]["length_mm"] = serde_json::json!({"min": 3, "max": 4});
    }));
    assert!(msg.contains("shape.parts[1].length_mm.min"), "{msg}");
    // Counts past the limit, and a part on a middle node.
    let msg = error_paths(with_parts("granny_smith", |p| {
        p[3]["count"] = serde_json::json!({"min": 5, "max": 40});
        p[3]["node"] = serde_json::json!(1);
    }));
    assert!(msg.contains("shape.parts[3].count.max"), "{msg}");
    assert!(msg.contains("shape.parts[3].node"), "{msg}");
    // A rim wider than the end.
    let msg = error_paths(with_parts("granny_smith", |p| {
        p[0]["radius_mm"] = serde_json::json!({"min": 20, "max": 60});
    }));
    assert!(msg.contains("shape.parts[0].radius_mm.max"), "{msg}");
}

/// Signed height of `p` above the skin of `lod`: along the normal of the nearest skin vertex.
fn height_above_skin(lod: &Mesh, skin_vertices: &[usize], p: Vec3) -> f32 {
    let nearest = skin_vertices
        .iter()
        .copied()
        .min_by(|&a, &b| {
            p.distance_squared(v3(lod.positions[a]))
                .total_cmp(&p.distance_squared(v3(lod.positions[b])))
        })
        .expect("a skin");
    (p - v3(lod.positions[nearest])).dot(v3(lod.normals[nearest]))
}

/// Sepals lie on the skin, not on the swept tube under it: the metaball skin stands 2-4 mm off
/// the tube (most at the bottom of a basin), which buried the apples' and the pear's 3-5 mm
/// sepals whole (issue 10: invisible in the pole close-ups). On LOD 0 of every species with a
/// calyx, at least 60 % of each sepal's vertices (its underside lies on the curved skin) are
/// above the skin and each sepal's tip
/// stands at least 1 mm out of it.
#[test]
fn sepals_stand_on_the_skin() {
    for id in presets::ids() {
        let species = presets::builtin(id).expect("preset");
        if !species
            .shape
            .parts
            .iter()
            .any(|p| matches!(p, PartSpec::Calyx(_)))
        {
            continue;
        }
        for seed in [0u64, 1] {
            let v = generate(&species, seed, 0.0).expect("generate");
            let lod = &v.lods[0];
            let mut skin: Vec<usize> = lod.indices[..lod.skin_index_count()]
                .iter()
                .map(|&i| i as usize)
                .collect();
            skin.sort_unstable();
            skin.dedup();
            for p in lod.parts.iter().filter(|p| p.kind == PartKind::Calyx) {
                let range =
                    &lod.indices[p.first_index as usize..(p.first_index + p.index_count) as usize];
                let mut verts: Vec<usize> = range.iter().map(|&i| i as usize).collect();
                verts.sort_unstable();
                verts.dedup();
                let h: Vec<f32> = verts
                    .iter()
                    .map(|&i| height_above_skin(lod, &skin, v3(lod.positions[i])))
                    .collect();
                let above = h.iter().filter(|&&x| x > 0.0).count();
                let top = h.iter().copied().fold(f32::MIN, f32::max);
                assert!(
                    above * 5 >= verts.len() * 3 && top >= 1e-3,
                    "{id} seed {seed}: {above} of {} sepal vertices above the skin, tip {:.2} mm",
                    verts.len(),
                    top * 1e3
                );
            }
        }
    }
}

/// An apple's or a pear's eye is closed (issue 10): its short dried sepals, rooted on the
/// basin's rim, converge over the eye, while a tomato's green star spreads outward. Measured on
/// LOD 0 at deformity 0: per sepal, its tip (the vertices in the last sixth of its length, by the
/// part chart's `v`, which runs from base 0 to tip 1) lies nearer the end's axis than its base
/// (the first sixth) for the converging calyxes (apples, pear), farther for the spreading ones
/// (tomatoes; the apples' tips stood outward too before, and the pear's until its preset said
/// `converge`).
#[test]
fn apple_and_pear_sepals_converge_over_the_eye() {
    let rect = atlas::part_rect(PartKind::Calyx);
    let local_v = |uv: [f32; 2]| (uv[1] - rect.v0) / (rect.v1 - rect.v0);
    for id in [
        "granny_smith",
        "fuji",
        "granny_smith_growth",
        "pear",
        "beefsteak_tomato",
    ] {
        let species = presets::builtin(id).expect("preset");
        let calyx = species
            .shape
            .parts
            .iter()
            .find_map(|p| match p {
                PartSpec::Calyx(c) => Some(*c),
                _ => None,
            })
            .expect("calyx");
        assert_eq!(calyx.converge, id != "beefsteak_tomato", "{id}");
        for seed in [0u64, 1, 2] {
            let v = generate(&species, seed, 0.0).expect("generate");
            let lod = &v.lods[0];
            let sk = sample(&species.shape, seed, 0.0, &Limits::default()).expect("sample");
            let tube = Tube::new(&sk, 0).expect("tube");
            let (pole, axis) = tube.end_pole(usize::from(calyx.node != 0));
            let radial = |q: Vec3| {
                let d = q - pole;
                (d - axis * d.dot(axis)).length()
            };
            for p in lod.parts.iter().filter(|p| p.kind == PartKind::Calyx) {
                let range =
                    &lod.indices[p.first_index as usize..(p.first_index + p.index_count) as usize];
                let mut verts: Vec<usize> = range.iter().map(|&i| i as usize).collect();
                verts.sort_unstable();
                verts.dedup();
                let mean_r = |keep: &dyn Fn(f32) -> bool| {
                    let r: Vec<f32> = verts
                        .iter()
                        .filter(|&&i| keep(local_v(lod.uvs[i])))
                        .map(|&i| radial(v3(lod.positions[i])))
                        .collect();
                    assert!(
                        !r.is_empty(),
                        "{id} seed {seed}: a sepal end has no vertices"
                    );
                    r.iter().sum::<f32>() / r.len() as f32
                };
                let base = mean_r(&|t| t <= 1.0 / 6.0);
                let tip = mean_r(&|t| t >= 5.0 / 6.0);
                assert!(
                    (tip < base) == calyx.converge,
                    "{id} seed {seed}: tip {:.2} mm from the axis, base {:.2} mm",
                    tip * 1e3,
                    base * 1e3
                );
            }
        }
    }
}

/// The field carve (`field::carve`) only removes solid, and only within its rim: on the solid
/// field of a 40 mm ball, a bowl carved 6 mm into its top pole raises no corner's value, leaves every corner at or past the rim radius exactly as it was, and turns the
/// solid corner on the axis 2.5 mm under the pole (inside mesh-a) into empty space.
#[test]
fn the_field_carve_only_removes_solid_within_its_rim() {
    use ripe::stages::shape::field::{self, BLOCK, BLOCK_CORNERS, CARVE_SAMPLES, Carve};
    use ripe::stages::shape::surface::synthetic::ellipsoid;
    use ripe::stages::shape::{SmoothingMode, SurfaceSettings};
    let settings = SurfaceSettings {
        metaball_radius: 0.0056,
        cell_size: 0.0025,
        smoothing_iterations: 0,
        smoothing: SmoothingMode::Taubin,
    };
    let ball = ellipsoid(Vec3::ZERO, Vec3::splat(0.04), 96, 48, 0);
    let r = settings.metaball_radius;
    let before = field::evaluate_solid(
        &ball.positions,
        &field::ball_weights(&ball, r),
        &field::ball_normals(&ball),
        r,
        settings.cell_size,
        field::ISO_LEVEL,
        &Limits::default(),
    )
    .expect("field");
    let (depth, rim) = (0.006f32, 0.012f32);
    let carve = Carve {
        bottom: Vec3::new(0.0, 0.04 - depth, 0.0),
        axis: Vec3::Y,
        radius: rim,
        profile: (0..CARVE_SAMPLES)
            .map(|k| {
                let x = k as f32 / (CARVE_SAMPLES - 1) as f32;
                depth * (1.0 - (1.0 - x * x) * (1.0 - x * x))
            })
            .collect(),
    };
    let mut after = before.clone();
    field::carve(
        &mut after,
        std::slice::from_ref(&carve),
        r,
        field::surface_offset(&settings),
        field::ISO_LEVEL,
    );
    assert_eq!(
        after.blocks, before.blocks,
        "the carve adds or drops no block"
    );
    for (id, b) in before.blocks.iter().enumerate() {
        for local in 0..BLOCK_CORNERS {
            let c = [
                local % BLOCK,
                (local / BLOCK) % BLOCK,
                local / (BLOCK * BLOCK),
            ];
            let p = Vec3::new(
                (b[0] * BLOCK as i32 + c[0] as i32) as f32,
                (b[1] * BLOCK as i32 + c[1] as i32) as f32,
                (b[2] * BLOCK as i32 + c[2] as i32) as f32,
            ) * settings.cell_size;
            let (v0, v1) = (
                before.values[id * BLOCK_CORNERS + local],
                after.values[id * BLOCK_CORNERS + local],
            );
            assert!(v1 <= v0 + 1e-6, "corner {p:?} raised from {v0} to {v1}");
            if Vec3::new(p.x, 0.0, p.z).length() >= rim {
                assert_eq!(v1, v0, "corner {p:?} past the rim changed");
            }
        }
    }
    let axis_corner = [0, 15, 0]; // 37.5 mm up: inside mesh-a, above the carved bottom
    assert!(before.value(axis_corner) > field::ISO_LEVEL, "solid before");
    assert!(
        after.value(axis_corner) < field::ISO_LEVEL,
        "carved: {}",
        after.value(axis_corner)
    );
}
