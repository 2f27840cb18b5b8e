//! Front half of the shape pipeline on its own: sampling, sweep, subdivision (mesh-a).
//!
//! Mesh-a is one closed tube per chain, so every chart's triangles must form a closed, oriented
//! 2-manifold sphere (Euler characteristic 2) with outward winding, and every edge must be at
//! most `d` long. These tests need none of the back-end stages.

use std::collections::BTreeMap;

use glam::Vec3;
use ripe::stages::shape::pipeline::{build_mesh_a, deviation, sweep_spacing};
use ripe::stages::shape::sample::{nominal_skeleton, sample};
use ripe::stages::shape::subdivide::subdivide;
use ripe::stages::shape::sweep::{Tube, sweep};
use ripe::stages::shape::{StageTimings, SweepMesh};
use ripe::{Limits, Species, presets};

/// Topology of one chart of mesh-a.
#[derive(Debug)]
struct ChartTopology {
    vertices: usize,
    edges: usize,
    faces: usize,
    boundary_or_nonmanifold: usize,
    same_direction: usize,
    volume: f64,
}

fn chart_topology(m: &SweepMesh, chart: u16) -> ChartTopology {
    let tris: Vec<[u32; 3]> = m
        .triangles
        .iter()
        .copied()
        .filter(|t| m.sweep[t[0] as usize].chart == chart)
        .collect();
    let mut edges: BTreeMap<(u32, u32), (u32, u32)> = BTreeMap::new();
    let mut verts = std::collections::BTreeSet::new();
    let mut volume = 0.0f64;
    for t in &tris {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            verts.insert(a);
            let e = edges.entry((a.min(b), a.max(b))).or_insert((0, 0));
            if a < b {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
        let p = t.map(|i| m.positions[i as usize].as_dvec3());
        volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    }
    ChartTopology {
        vertices: verts.len(),
        edges: edges.len(),
        faces: tris.len(),
        boundary_or_nonmanifold: edges.values().filter(|(f, b)| f + b != 2).count(),
        same_direction: edges.values().filter(|(f, b)| *f == 2 || *b == 2).count(),
        volume,
    }
}

fn charts(m: &SweepMesh) -> Vec<u16> {
    let mut c: Vec<u16> = m.sweep.iter().map(|s| s.chart).collect();
    c.sort_unstable();
    c.dedup();
    c
}

fn assert_closed_tubes(m: &SweepMesh, d: f32, what: &str) {
    for t in &m.triangles {
        let c = m.sweep[t[0] as usize].chart;
        assert!(
            t.iter().all(|&i| m.sweep[i as usize].chart == c),
            "{what}: a triangle spans charts"
        );
        for k in 0..3 {
            let len = m.positions[t[k] as usize].distance(m.positions[t[(k + 1) % 3] as usize]);
            assert!(len <= d * 1.0001, "{what}: edge {len} longer than d = {d}");
        }
    }
    for s in &m.sweep {
        assert!(
            (0.0..1.0).contains(&s.u),
            "{what}: u = {} outside [0, 1)",
            s.u
        );
        assert!(
            (0.0..=1.0).contains(&s.v),
            "{what}: v = {} outside [0, 1]",
            s.v
        );
    }
    assert!(m.positions.iter().all(|p| p.is_finite()));
    for c in charts(m) {
        let t = chart_topology(m, c);
        let euler = t.vertices as i64 - t.edges as i64 + t.faces as i64;
        assert_eq!(
            t.boundary_or_nonmanifold, 0,
            "{what} chart {c}: open or non-manifold"
        );
        assert_eq!(
            t.same_direction, 0,
            "{what} chart {c}: inconsistent winding"
        );
        assert_eq!(euler, 2, "{what} chart {c}: Euler characteristic {euler}");
        assert!(
            t.volume > 0.0,
            "{what} chart {c}: inward winding ({})",
            t.volume
        );
    }
}

fn all_presets() -> Vec<Species> {
    presets::ids()
        .map(|id| presets::builtin(id).expect("built-in preset"))
        .collect()
}

#[test]
fn mesh_a_is_closed_outward_tubes_for_every_preset() {
    let limits = Limits::default();
    for species in all_presets() {
        for seed in 0..6u64 {
            for deformity in [0.0, 0.5, 1.0] {
                let skel = sample(&species.shape, seed, deformity, &limits).expect("sample");
                let m = build_mesh_a(&species.shape, &skel, &limits, &mut StageTimings::default())
                    .expect("mesh-a");
                let what = format!("{} seed {seed} deformity {deformity}", species.id);
                assert_closed_tubes(&m, species.shape.mesh.edge_length, &what);
                assert_eq!(charts(&m).len(), skel.branches.len(), "{what}");
            }
        }
    }
}

#[test]
fn catmull_clark_and_plain_both_close() {
    let species = presets::builtin("granny_smith").expect("preset");
    let limits = Limits::default();
    let skel = sample(&species.shape, 3, 1.0, &limits).expect("sample");
    let d = species.shape.mesh.edge_length;
    for cc in [false, true] {
        let spacing = if cc { 2.0 * d } else { d };
        let q = sweep(&skel, spacing, &limits).expect("sweep");
        let m = subdivide(&q, cc, d, &limits).expect("subdivide");
        assert_closed_tubes(&m, d, &format!("catmull_clark {cc}"));
        if cc {
            // Catmull–Clark pulls the control mesh inwards a little; it must not collapse it.
            let (lo, hi) = bounds(&q.positions);
            let (lo2, hi2) = bounds(&m.positions);
            let (a, b) = ((hi - lo).max_element(), (hi2 - lo2).max_element());
            assert!(b < a && b > 0.9 * a, "extent {a} -> {b}");
        }
    }
}

fn bounds(p: &[Vec3]) -> (Vec3, Vec3) {
    p.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), q| (lo.min(*q), hi.max(*q)),
    )
}

#[test]
fn frames_do_not_twist_along_a_straight_chain() {
    // A straight chain: the rotation-minimizing normal must stay constant.
    let json = preset_with_nodes(
        r#"[{"parent": null, "position": [0, 0, 0], "cross_section": {"radius": 0.01}},
            {"parent": 0, "position": [0, 0.03, 0], "cross_section": {"radius": 0.01}},
            {"parent": 1, "position": [0, 0.03, 0], "cross_section": {"radius": 0.01}}]"#,
    );
    let species = Species::from_json(&json).expect("valid");
    let skel = nominal_skeleton(&species.shape).expect("skeleton");
    let tube = Tube::new(&skel, 0).expect("tube");
    let lo = tube.point(0.0, 0.3);
    let hi = tube.point(0.0, 0.7);
    // u = 0 stays on the same line parallel to the axis: no twist.
    assert!(
        (lo.x - hi.x).abs() < 1e-5 && (lo.z - hi.z).abs() < 1e-5,
        "{lo} {hi}"
    );
    assert!((libm::hypotf(lo.x, lo.z) - 0.01).abs() < 1e-4);
}

#[test]
fn frames_follow_a_curved_chain_without_flips() {
    // A banana-like bend: consecutive rings' u = 0 points stay close (no flip of the frame).
    let species = presets::builtin("banana").expect("preset");
    let skel = nominal_skeleton(&species.shape).expect("skeleton");
    let tube = Tube::new(&skel, 0).expect("tube");
    let n = 200;
    let r = 0.02;
    for k in 1..n {
        let a = tube.point(0.0, k as f32 / n as f32);
        let b = tube.point(0.0, (k + 1) as f32 / n as f32);
        let step = tube.meridian_length() / n as f32;
        assert!(
            a.distance(b) < step + 2.0 * r * 0.2,
            "jump at {k}: {}",
            a.distance(b)
        );
    }
}

fn preset_with_nodes(nodes: &str) -> String {
    format!(
        r#"{{"id": "t", "name": "test", "shape": {{
            "size_mm": {{"min": 1, "max": 100}},
            "mesh": {{"edge_length": 0.004, "metaball_radius": 0.003, "cell_size": 0.0016,
                      "lod_triangles": [1000]}},
            "nodes": {nodes}}}}}"#
    )
}

#[test]
fn deviation_grows_with_deformity_on_the_skeleton() {
    let limits = Limits::default();
    for species in all_presets() {
        let spec = &species.shape;
        let mean = |d: f32| {
            (0..40u64)
                .map(|s| {
                    deviation(spec, &sample(spec, s, d, &limits).expect("sample")).expect("dev")
                })
                .sum::<f32>()
                / 40.0
        };
        let (d0, d1) = (mean(0.0), mean(1.0));
        assert!(
            d1 > 1.5 * d0,
            "{}: deviation {d0} at 0, {d1} at 1",
            species.id
        );
        let base = nominal_skeleton(spec).expect("base");
        assert!(deviation(spec, &base).expect("dev") < 1e-6);
    }
}

#[test]
fn sweep_spacing_follows_catmull_clark() {
    let mut species = presets::builtin("orange").expect("preset");
    let d = species.shape.mesh.edge_length;
    species.shape.mesh.catmull_clark = false;
    assert_eq!(sweep_spacing(&species.shape), d);
    species.shape.mesh.catmull_clark = true;
    assert_eq!(sweep_spacing(&species.shape), 2.0 * d);
}

/// How many of ring `k + 1`'s points lie on the far side of ring `k`'s plane while others lie
/// on the near side, over `n` rings of `tube` (rings that cross their neighbour; 0 on a sound
/// tube). A ring's plane passes through its centroid, normal to its area vector.
fn crossing_rings(tube: &Tube, n: usize) -> usize {
    let around = 64;
    let us: Vec<f32> = (0..around).map(|j| j as f32 / around as f32).collect();
    let ring = |v: f32| {
        let mut out = vec![Vec3::ZERO; around];
        tube.ring_points(v, &us, &mut out);
        out
    };
    let mut crossed = 0;
    let mut a = ring(1.0 / n as f32);
    for k in 1..n - 1 {
        let b = ring((k + 1) as f32 / n as f32);
        let c = a.iter().copied().sum::<Vec3>() / around as f32;
        let area: Vec3 = (0..around)
            .map(|j| (a[j] - c).cross(a[(j + 1) % around] - c))
            .sum();
        if let Some(normal) = area.try_normalize() {
            let (lo, hi) = b.iter().fold((f32::MAX, f32::MIN), |(lo, hi), p| {
                let d = (*p - c).dot(normal);
                (lo.min(d), hi.max(d))
            });
            if lo < -1e-6 && hi > 1e-6 {
                crossed += 1;
            }
        }
        a = b;
    }
    crossed
}

/// The short, wide bodies of flattened apples (issue 10's known defects: granny_smith_growth
/// seeds 32 and 95 and fuji seed 95 at deformity 1, whose skins had Euler characteristic −2, 0
/// and −2): their nodes' ordinary turns bent the centre curve tighter than the tube's radius, so
/// perpendicular rings crossed on the bend's inner side and the skin folded into handles. The
/// sections now tilt so that no ring crosses its neighbour, and the items generate.
#[test]
fn rings_of_short_wide_bodies_do_not_cross() {
    let limits = Limits::default();
    for (id, seed) in [
        ("granny_smith_growth", 32u64),
        ("granny_smith_growth", 95),
        ("fuji", 95),
    ] {
        let species = presets::builtin(id).expect("preset");
        let (spec, _) =
            ripe::stages::shape::malform::apply(&species.shape, &species.malformations, seed, 1.0);
        let skel = sample(&spec, seed, 1.0, &limits).expect("sample");
        let body = Tube::new(&skel, 0).expect("tube");
        assert_eq!(crossing_rings(&body, 600), 0, "{id} seed {seed}");
        ripe::generate(&species, seed, 1.0)
            .unwrap_or_else(|e| panic!("{id} seed {seed} deformity 1: {e}"));
    }
    // And no preset's body crosses its rings at any deformity.
    for species in all_presets() {
        for seed in 0..12u64 {
            for d in [0.0, 0.5, 1.0] {
                let (spec, _) = ripe::stages::shape::malform::apply(
                    &species.shape,
                    &species.malformations,
                    seed,
                    d,
                );
                let skel = sample(&spec, seed, d, &limits).expect("sample");
                let body = Tube::new(&skel, 0).expect("tube");
                assert_eq!(
                    crossing_rings(&body, 400),
                    0,
                    "{} seed {seed} deformity {d}",
                    species.id
                );
            }
        }
    }
}

#[test]
fn u_follows_arc_length_around_a_ribbed_section() {
    // The misshapen tomato's sections have eight uneven ribs: read by angle, a ring's steps
    // ran from 0.71 to 1.49 times their mean (longest on the ribs' flanks, `|dp/dθ| =
    // √(r² + r'²)`), which stretched its texels around. Read at equal arc length around the
    // tube's mean section they stay within 0.82–1.2 of it (not exactly equal: the end node's
    // ribs are even, the others' not, and one map serves all), and the seam's point stays.
    let species = presets::builtin("beefsteak_tomato_misshapen").expect("preset");
    let skel = nominal_skeleton(&species.shape).expect("skeleton");
    let tube = Tube::new(&skel, 0).expect("tube");
    let around = 256;
    let us: Vec<f32> = (0..around).map(|j| j as f32 / around as f32).collect();
    let mut ring = vec![Vec3::ZERO; around];
    for v in [0.3f32, 0.5, 0.7] {
        tube.ring_points(v, &us, &mut ring);
        let steps: Vec<f32> = (0..around)
            .map(|j| ring[j].distance(ring[(j + 1) % around]))
            .collect();
        let mean = steps.iter().sum::<f32>() / around as f32;
        let (lo, hi) = steps
            .iter()
            .fold((f32::MAX, 0.0f32), |(lo, hi), &s| (lo.min(s), hi.max(s)));
        assert!(
            hi / mean < 1.25 && lo / mean > 0.8,
            "v {v}: ring steps {lo} .. {hi} m around a mean of {mean} m"
        );
    }
    // `u = 0` is still the section's angle-0 point: straight ahead along the frame's normal.
    let (a, b) = (tube.point(0.0, 0.5), tube.point(0.5, 0.5));
    let c = (0..around).map(|j| ring[j]).sum::<Vec3>() / around as f32;
    assert!(
        (a - c).dot(b - c) < 0.0,
        "u = 0 and u = ½ on one side: {a} {b} {c}"
    );
}
