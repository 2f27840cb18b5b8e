//! The carrot's ends measured on its meshes: the taproot and every forked leg end in a thin
//! point (`shape.tip_taper`), not the round knob metaballs leave; the taper keeps every part one
//! closed, outward 2-manifold; bad taper settings get errors at their JSON paths.
//!
//! **Tip radius.** For each tube end (the body's tip end and every branch's outer end), the
//! skin's end is its farthest LOD 0 skin vertex along the end's axis (the tube's outward axis
//! at mesh-a's pole) within [`NEAR_AXIS`] of the axis line; the skin is cut by the plane
//! normal to the axis 2 mm and 5 mm back from it, and the tip radius there is the mean distance
//! of the cut's points from their centroid. The tube's own radius (mesh-a, the preset's node
//! profile with its end cap, before the metaballs add their offset) is read at the same plane.
//!
//! **Bounds.** A real carrot's taproot narrows to a point a few millimetres across, often
//! running on into a thin root tail (produce.md, carrot; the USDA grade's 19–38 mm is the
//! shoulder's). So 2 mm from the end the skin is at most [`TIP_2MM_MAX`] in radius (4 mm
//! across) and at least [`TIP_2MM_MIN`] (still a point, not a needle); 5 mm from the end it is no
//! wider than the tube the preset's nodes describe there (the metaballs' knob adds their whole
//! surface offset, about 2.2 mm, everywhere at the end) plus [`TUBE_SLACK`]. Without the taper
//! every end breaks the first bound (the knob: 3.4–3.9 mm in radius at 2 mm, 4.5–4.9 mm at 5 mm,
//! body ends of seeds 0–2).

use glam::Vec3;
use ripe::stages::shape::check::check_sub_mesh;
use ripe::stages::shape::malform;
use ripe::stages::shape::sample::{Skeleton, sample};
use ripe::stages::shape::sweep::Tube;
use ripe::{Error, Limits, Mesh, Species, generate, presets};

/// Skin points farther than this from an end's axis line are not that end's (metres).
const NEAR_AXIS: f32 = 0.012;
/// Largest tip radius 2 mm from the end (metres): 4 mm across, "a few millimetres".
const TIP_2MM_MAX: f32 = 0.002;
/// Smallest tip radius 2 mm from the end (metres).
const TIP_2MM_MIN: f32 = 0.0002;
/// The skin's end lies at most this far past a free end's pole (metres): the metaballs' surface
/// offset (2.2 mm) and some slack. Past that, the skin's end along the axis is another tube's
/// (a spur whose end the body's skin engulfs) and the end is not measured.
const FREE_END: f32 = 0.004;
/// A free end's last [`CLEAR_LENGTH`] keeps this far (metres) from every other tube's surface
/// (mesh-a): two surface offsets and the taper's reach. A leg lying against the body or another
/// leg, or a stub barely out of the body, may keep its round end (the taper leaves it).
const CLEAR: f32 = 0.009;
/// How far back from its pole an end must be clear (metres): half the preset's taper.
const CLEAR_LENGTH: f32 = 0.016;
/// How much wider than its tube the skin may be 5 mm from the end (metres).
const TUBE_SLACK: f32 = 0.0005;

fn v3(p: [f32; 3]) -> Vec3 {
    Vec3::from(p)
}

/// One end as measured.
#[derive(Debug, Clone, Copy)]
struct TipFigures {
    /// Branch (0: the body).
    branch: usize,
    /// Whether the skin's end is this tube's own (within [`FREE_END`] past mesh-a's pole).
    free: bool,
    /// Skin radius 2 mm and 5 mm back from the skin's end (metres).
    skin: [f32; 2],
    /// The tube's mean radius at the same planes (metres).
    tube: [f32; 2],
}

/// The mean radius of tube `t`'s ring whose centre lies at axial position `at` from `pole`
/// along `axis` (0 past the pole), by bisection on the sweep's `v`.
fn tube_radius_at(t: &Tube, pole: Vec3, axis: Vec3, at: f32) -> f32 {
    if at >= 0.0 {
        return 0.0;
    }
    let us: Vec<f32> = (0..16).map(|j| j as f32 / 16.0).collect();
    let mut ring = vec![Vec3::ZERO; 16];
    let centre_t = |v: f32, ring: &mut Vec<Vec3>| {
        t.ring_points(v, &us, ring);
        let c = ring.iter().copied().sum::<Vec3>() / 16.0;
        ((c - pole).dot(axis), c)
    };
    let (mut lo, mut hi) = (0.0f32, 1.0f32);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if centre_t(mid, &mut ring).0 < at {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, c) = centre_t(0.5 * (lo + hi), &mut ring);
    ring.iter().map(|p| p.distance(c)).sum::<f32>() / 16.0
}

/// The skin of `m` cut by the plane `(p − pole) · axis = at`: the mean radius of the cut's loop
/// around the axis, by rays in the plane from the axis point (the nearest crossing of each of
/// 64 directions), then again from the centroid of those crossings; NaN where the axis point is
/// not inside the skin there. Other tubes' cuts in the plane are hidden behind the loop.
fn skin_radius_at(m: &Mesh, pole: Vec3, axis: Vec3, at: f32) -> f32 {
    let n = m.skin_index_count();
    let mut segs = Vec::new();
    for t in m.indices[..n].chunks_exact(3) {
        let c = [0, 1, 2].map(|k| v3(m.positions[t[k] as usize]));
        let h = c.map(|p| (p - pole).dot(axis) - at);
        let mut ends = Vec::with_capacity(2);
        for k in 0..3 {
            let (a, b) = (k, (k + 1) % 3);
            if (h[a] < 0.0) != (h[b] < 0.0) {
                ends.push(c[a] + (c[b] - c[a]) * (h[a] / (h[a] - h[b])));
            }
        }
        if let [a, b] = ends[..] {
            segs.push((a, b));
        }
    }
    let e1 = axis.any_orthonormal_vector();
    let e2 = axis.cross(e1);
    let cast = |o: Vec3| -> Option<Vec<Vec3>> {
        (0..64)
            .map(|k| {
                let th = std::f32::consts::TAU * k as f32 / 64.0;
                let d = e1 * libm::cosf(th) + e2 * libm::sinf(th);
                segs.iter()
                    .filter_map(|&(a, b)| {
                        // o + s d = a + u (b − a), in the plane's coordinates.
                        let (a2, b2) = ((a - o).dot(e1), (a - o).dot(e2));
                        let (ab1, ab2) = ((b - a).dot(e1), (b - a).dot(e2));
                        let (d1, d2) = (d.dot(e1), d.dot(e2));
                        let det = d1 * -ab2 - d2 * -ab1;
                        if det.abs() < 1e-14 {
                            return None;
                        }
                        let s = (a2 * -ab2 - b2 * -ab1) / det;
                        let u = (d1 * b2 - d2 * a2) / det;
                        (s > 0.0 && (0.0..=1.0).contains(&u)).then_some(s)
                    })
                    .reduce(f32::min)
                    .map(|s| o + d * s)
            })
            .collect()
    };
    let o = pole + axis * at;
    let Some(first) = cast(o) else {
        return f32::NAN;
    };
    let c = first.iter().copied().sum::<Vec3>() / first.len() as f32;
    let Some(pts) = cast(c) else {
        return f32::NAN;
    };
    pts.iter().map(|p| p.distance(c)).sum::<f32>() / pts.len() as f32
}

/// Whether no other tube's surface comes within [`CLEAR`] of tube `b`'s surface over its last
/// [`CLEAR_LENGTH`] (sampled: 48 rings of 16 points on each other tube, 16 centre points here).
fn clear_of_others(skel: &Skeleton, b: usize, tube: &Tube, pole: Vec3, axis: Vec3) -> bool {
    let us: Vec<f32> = (0..16).map(|j| j as f32 / 16.0).collect();
    let mut ring = vec![Vec3::ZERO; 16];
    let mut others = Vec::new();
    for o in (0..skel.branches.len()).filter(|&o| o != b) {
        let t = Tube::new(skel, o).expect("tube");
        for i in 0..=48 {
            t.ring_points(i as f32 / 48.0, &us, &mut ring);
            others.extend_from_slice(&ring);
        }
    }
    (0..16).all(|i| {
        let at = -CLEAR_LENGTH * i as f32 / 15.0;
        let r = tube_radius_at(tube, pole, axis, at);
        let c = pole + axis * at;
        others.iter().all(|p| p.distance(c) > r + CLEAR)
    })
}

/// Every end of item `(seed, deformity)` of `species`, measured on LOD 0.
fn tip_figures(species: &Species, seed: u64, deformity: f32) -> Vec<TipFigures> {
    let v = generate(species, seed, deformity).expect("generates");
    let (malformed, _) = malform::apply(&species.shape, &species.malformations, seed, deformity);
    let skel = sample(&malformed, seed, deformity, &Limits::default()).expect("samples");
    let m = &v.lods[0];
    let n = m.skin_index_count();
    (0..skel.branches.len())
        .map(|b| {
            let tube = Tube::new(&skel, b).expect("tube");
            let (pole, axis) = tube.end_pole(1);
            let end = m.indices[..n]
                .iter()
                .map(|&i| v3(m.positions[i as usize]) - pole)
                .filter(|d| (*d - axis * d.dot(axis)).length() < NEAR_AXIS)
                .map(|d| d.dot(axis))
                .fold(f32::NEG_INFINITY, f32::max);
            // An end buried in, or lying against, another tube's skin is not a free end.
            let free = end < FREE_END && clear_of_others(&skel, b, &tube, pole, axis);
            let at = [end - 0.002, end - 0.005];
            TipFigures {
                branch: b,
                free,
                skin: at.map(|t| skin_radius_at(m, pole, axis, t)),
                tube: at.map(|t| tube_radius_at(&tube, pole, axis, t)),
            }
        })
        .collect()
}

fn carrot() -> Species {
    presets::builtin("carrot").expect("carrot")
}

/// The carrot without its taper (the metaballs' round ends).
fn blunt_carrot() -> Species {
    let mut doc: serde_json::Value =
        serde_json::from_str(&carrot().to_canonical_json()).expect("JSON");
    doc["shape"]
        .as_object_mut()
        .expect("shape")
        .remove("tip_taper")
        .expect("the carrot preset has a tip_taper");
    Species::from_json(&doc.to_string()).expect("blunt carrot")
}

fn within_bounds(f: &TipFigures) -> bool {
    !f.free
        || (TIP_2MM_MIN..=TIP_2MM_MAX).contains(&f.skin[0]) && f.skin[1] <= f.tube[1] + TUBE_SLACK
}

/// Taproot and forked legs end in a thin point on seeds 0–7 at deformity 0, 0.5 and 1 (every
/// fork the seeds make included), and the untapered carrot breaks the bounds at every end.
#[test]
fn carrot_tips_are_pointed() {
    let (pointed, blunt) = (carrot(), blunt_carrot());
    let mut ends = 0;
    for deformity in [0.0, 0.5, 1.0] {
        for seed in 0..8 {
            for f in tip_figures(&pointed, seed, deformity) {
                println!(
                    "seed {seed} d{deformity} branch {} (free {}): skin {:.2} / {:.2} mm, tube {:.2} / {:.2} mm",
                    f.branch,
                    f.free,
                    f.skin[0] * 1e3,
                    f.skin[1] * 1e3,
                    f.tube[0] * 1e3,
                    f.tube[1] * 1e3
                );
                assert!(
                    within_bounds(&f),
                    "seed {seed} deformity {deformity} branch {}: tip radius {:.2} mm at 2 mm \
                     (allowed {:.2}-{:.2}), {:.2} mm at 5 mm where the tube is {:.2} mm",
                    f.branch,
                    f.skin[0] * 1e3,
                    TIP_2MM_MIN * 1e3,
                    TIP_2MM_MAX * 1e3,
                    f.skin[1] * 1e3,
                    f.tube[1] * 1e3
                );
                ends += usize::from(f.free);
            }
            if seed < 3 {
                for f in tip_figures(&blunt, seed, deformity) {
                    println!(
                        "  blunt seed {seed} d{deformity} branch {}: skin {:.2} / {:.2} mm, tube {:.2} / {:.2} mm",
                        f.branch,
                        f.skin[0] * 1e3,
                        f.skin[1] * 1e3,
                        f.tube[0] * 1e3,
                        f.tube[1] * 1e3
                    );
                    assert!(!f.free || !within_bounds(&f), "the blunt end passes: {f:?}");
                }
            }
        }
    }
    assert!(
        ends > 24,
        "only {ends} ends measured: no forks at deformity 1?"
    );
}

/// Every LOD's skin and parts stay closed 2-manifolds of sphere topology, outward, with the
/// taper (seeds 0–19 at deformity 0, 0.5 and 1; `generate` checks this too and would fail).
#[test]
fn tapered_carrot_stays_closed_and_outward() {
    let species = carrot();
    for deformity in [0.0, 0.5, 1.0] {
        for seed in 0..20 {
            let v = generate(&species, seed, deformity).expect("generates");
            for (k, lod) in v.lods.iter().enumerate() {
                let skin = check_sub_mesh(lod, 0, lod.skin_index_count());
                assert!(
                    skin.is_watertight_sphere() && skin.signed_volume > 0.0,
                    "seed {seed} d{deformity} LOD{k} skin: {skin:?}"
                );
                for p in &lod.parts {
                    let r = check_sub_mesh(lod, p.first_index as usize, p.index_count as usize);
                    assert!(
                        r.is_watertight_sphere() && r.signed_volume > 0.0,
                        "seed {seed} d{deformity} LOD{k} part {:?}: {r:?}",
                        p.kind
                    );
                }
            }
        }
    }
}

/// A taper out of range, or of the wrong type, is an error at its JSON path.
#[test]
fn bad_tip_taper_is_an_error_at_its_path() {
    for (field, value) in [
        ("length_mm", serde_json::json!(0.5)),
        ("length_mm", serde_json::json!(250)),
        ("end_scale", serde_json::json!(0.0)),
        ("end_scale", serde_json::json!(1.5)),
    ] {
        let mut doc: serde_json::Value =
            serde_json::from_str(&carrot().to_canonical_json()).expect("JSON");
        doc["shape"]["tip_taper"][field] = value.clone();
        let Err(Error::Invalid(errors)) = Species::from_json(&doc.to_string()) else {
            panic!("tip_taper.{field} = {value} accepted");
        };
        let path = format!("shape.tip_taper.{field}");
        assert!(
            errors.iter().any(|e| e.path == path),
            "{field} {value}: no error at {path}: {errors:?}"
        );
    }
    for bad in [
        serde_json::json!({"length_mm": 20}),
        serde_json::json!({"length_mm": "long", "end_scale": 0.2}),
        serde_json::json!({"length_mm": 20, "end_scale": 0.2, "sharpness": 1}),
    ] {
        let mut doc: serde_json::Value =
            serde_json::from_str(&carrot().to_canonical_json()).expect("JSON");
        doc["shape"]["tip_taper"] = bad.clone();
        match Species::from_json(&doc.to_string()) {
            Err(Error::Json { path, .. }) => assert!(
                path.starts_with("shape.tip_taper"),
                "{bad}: error at {path:?}, not under shape.tip_taper"
            ),
            other => panic!("{bad}: {other:?}"),
        }
    }
}
