//! Variant sampling: determinism, independent per-node streams, deformity scaling, spawn
//! statistics and the spawn limits.

use ripe::stages::shape::sample::{Skeleton, nominal_skeleton, sample};
use ripe::{Limits, Species, presets};

fn preset(nodes: &str) -> Species {
    let json = format!(
        r#"{{"id": "t", "name": "test", "shape": {{
            "size_mm": {{"min": 1, "max": 100}},
            "mesh": {{"edge_length": 0.004, "metaball_radius": 0.003, "cell_size": 0.0016,
                      "lod_triangles": [1000]}},
            "nodes": {nodes}}}}}"#
    );
    Species::from_json(&json).unwrap_or_else(|e| panic!("test preset: {e}"))
}

/// Three nodes; node 1 spawns with probability `p`; every node varies.
fn spawning(p: f32) -> Species {
    let var = r#""variation": {"offset": {"x": {"min": -0.002, "max": 0.002}},
                 "rotation_deg": {"z": {"min": -10, "max": 10}},
                 "scale": {"min": 0.9, "max": 1.1}, "shape": {"min": 0, "max": 0.1}}"#;
    preset(&format!(
        r#"[{{"parent": null, "position": [0, 0, 0], "cross_section": {{"radius": 0.02}}, {var}}},
            {{"parent": 0, "position": [0, 0.02, 0], "cross_section": {{"radius": 0.03}}, {var},
              "spawn": {{"probability": {p}, "radius": {{"min": 0.02, "max": 0.03}},
                         "weight": {{"min": 0.3, "max": 0.5}}}}}},
            {{"parent": 1, "position": [0, 0.02, 0], "cross_section": {{"radius": 0.02}}, {var}}}]"#
    ))
}

fn has_spawn(s: &Skeleton) -> bool {
    s.spawned_nodes > 0
}

/// Asserts `hits` out of `n` is within 4 binomial standard deviations of `n p`.
fn assert_binomial(hits: usize, n: usize, p: f64, what: &str) {
    let mean = n as f64 * p;
    let sigma = (n as f64 * p * (1.0 - p)).sqrt();
    assert!(
        (hits as f64 - mean).abs() <= 4.0 * sigma + 1e-9,
        "{what}: {hits} of {n}, expected {mean:.1} ± {:.1} (4σ)",
        4.0 * sigma
    );
}

#[test]
fn spawn_probability_gives_that_fraction() {
    let limits = Limits::default();
    let n = 2000;
    for p in [0.1f32, 0.3, 0.8] {
        let s = spawning(p);
        for deformity in [0.5f32, 1.0] {
            let hits = (0..n as u64)
                .filter(|&seed| {
                    has_spawn(&sample(&s.shape, seed, deformity, &limits).expect("sample"))
                })
                .count();
            // The spawned child may spawn again (probability × weight), but "has a spawned node"
            // happens exactly when node 1 spawns.
            assert_binomial(
                hits,
                n,
                f64::from(p * deformity),
                &format!("p {p} deformity {deformity}"),
            );
        }
        let none = (0..200u64)
            .filter(|&seed| has_spawn(&sample(&s.shape, seed, 0.0, &limits).expect("sample")))
            .count();
        assert_eq!(none, 0, "deformity 0 never spawns");
    }
}

#[test]
fn carrot_spawn_fraction_matches_its_nodes() {
    let carrot = presets::builtin("carrot").expect("preset");
    let ps: Vec<f64> = carrot
        .shape
        .nodes
        .iter()
        .map(|n| f64::from(n.spawn.probability))
        .collect();
    let expected = 1.0 - ps.iter().map(|p| 1.0 - p).product::<f64>();
    assert!(expected > 0.3, "the carrot must fork often");
    let limits = Limits::default();
    let n = 2000;
    let hits = (0..n as u64)
        .filter(|&seed| has_spawn(&sample(&carrot.shape, seed, 1.0, &limits).expect("sample")))
        .count();
    assert_binomial(hits, n, expected, "carrot at deformity 1");
}

#[test]
fn sampling_is_deterministic_and_seed_dependent() {
    let s = spawning(0.5);
    let limits = Limits::default();
    let a = sample(&s.shape, 42, 0.7, &limits).expect("sample");
    let b = sample(&s.shape, 42, 0.7, &limits).expect("sample");
    assert_eq!(a, b);
    let c = sample(&s.shape, 43, 0.7, &limits).expect("sample");
    assert_ne!(a.nodes[1].position, c.nodes[1].position);
}

#[test]
fn spawning_does_not_shift_other_nodes_numbers() {
    // Same seed, one preset never spawns and one always does: the preset nodes are identical.
    let never = spawning(0.0);
    let always = spawning(1.0);
    let limits = Limits::default();
    for seed in 0..50u64 {
        let a = sample(&never.shape, seed, 1.0, &limits).expect("sample");
        let b = sample(&always.shape, seed, 1.0, &limits).expect("sample");
        assert_eq!(a.spawned_nodes, 0);
        assert!(b.spawned_nodes >= 1);
        for i in 0..3 {
            assert_eq!(a.nodes[i], b.nodes[i], "seed {seed} node {i}");
        }
        assert_eq!(
            b.branches.len(),
            1 + b.spawned_nodes,
            "each spawn is its own branch"
        );
    }
}

#[test]
fn deformity_scales_the_variation() {
    let s = spawning(0.0);
    let limits = Limits::default();
    let base = nominal_skeleton(&s.shape).expect("base");
    let spread = |d: f32| {
        (0..300u64)
            .map(|seed| {
                let k = sample(&s.shape, seed, d, &limits).expect("sample");
                k.nodes[2].position.distance(base.nodes[2].position)
            })
            .sum::<f32>()
            / 300.0
    };
    let (s0, s5, s1) = (spread(0.0), spread(0.5), spread(1.0));
    // natural_fraction 0.25: the ranges at 0, 0.5, 1 are 0.25, 0.625 and 1 of the full range.
    assert!(s0 > 0.0, "standard produce still varies");
    assert!(s5 > 1.8 * s0 && s1 > 1.3 * s5, "{s0} {s5} {s1}");
    let ratio = s1 / s0;
    assert!(
        (3.0..5.0).contains(&ratio),
        "spread ratio {ratio}, expected about 4"
    );
}

#[test]
fn spawn_depth_and_node_limits_hold() {
    // Weight 1 and probability 1: each spawned node spawns again, until the depth limit.
    let s = preset(
        r#"[{"parent": null, "position": [0, 0, 0], "cross_section": {"radius": 0.02},
             "spawn": {"probability": 1, "radius": {"min": 0.01, "max": 0.01},
                       "weight": {"min": 1, "max": 1}}}]"#,
    );
    let limits = Limits::default();
    let k = sample(&s.shape, 1, 1.0, &limits).expect("sample");
    assert_eq!(k.spawned_nodes, limits.max_spawn_depth);
    assert!(k.nodes.iter().all(|n| n.depth <= limits.max_spawn_depth));
    let mut small = Limits::default();
    small.max_nodes = 3;
    let k = sample(&s.shape, 1, 1.0, &small).expect("sample");
    assert_eq!(k.nodes.len(), 3);
}

#[test]
fn sizes_spread_across_seeds_within_the_size_variation() {
    let limits = Limits::default();
    for id in presets::ids() {
        let s = presets::builtin(id).expect("preset");
        let extents: Vec<f32> = (0..100u64)
            .map(|seed| {
                let k = sample(&s.shape, seed, 0.0, &limits).expect("sample");
                let (lo, hi) = k.bounds();
                (hi - lo).max_element()
            })
            .collect();
        let mean = extents.iter().sum::<f32>() / extents.len() as f32;
        let var =
            extents.iter().map(|e| (e - mean) * (e - mean)).sum::<f32>() / extents.len() as f32;
        let rel = var.sqrt() / mean;
        let sv = s.shape.size_variation;
        // A uniform factor on [a, b] has relative spread about (b - a) / (√12 × mid).
        let expected = (sv.max - sv.min) / (12f32.sqrt() * sv.mid());
        assert!(
            rel > 0.5 * expected && rel < 3.0 * expected + 0.02,
            "{id}: relative size spread {rel}, size_variation suggests {expected}"
        );
    }
}
