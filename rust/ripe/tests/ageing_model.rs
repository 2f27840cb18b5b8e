//! Emission, propagation, maturation and transitions each do what their parameters say; the
//! seam; physical speed on stretched UVs.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use ripe::stages::ageing::{AgeingSpec, Manager};
use ripe::stages::atlas::{self, SurfaceMetric};

fn parse(json: &str) -> AgeingSpec {
    fixtures::spec(json)
}

/// Texels p-system `k` covers, in its scheduled or (runtime seeds) session layer.
fn covered(m: &Manager, k: usize) -> Vec<usize> {
    let session = m.session_arrival_map(k);
    m.arrival_map(k)
        .unwrap()
        .iter()
        .enumerate()
        .filter(|&(i, a)| a.is_finite() || session.is_some_and(|s| s[i].is_finite()))
        .map(|(i, _)| i)
        .collect()
}

/// Chart-local v of a texel (body or branch slot).
fn body_v(i: usize, size: u32) -> f32 {
    let s = size as usize;
    let uv = [
        ((i % s) as f32 + 0.5) / size as f32,
        ((i / s) as f32 + 0.5) / size as f32,
    ];
    let chart = atlas::chart_at(uv).expect("covered texels lie in a chart");
    atlas::chart_rect(chart).to_local(uv)[1]
}

const DOTS: &str = r#"{
  "start_days": 0, "end_days": 5, "time_step_days": 0.05,
  "base": { "kind": "procedural", "gradient": [ { "at": 0, "rgb": [0, 0, 0] } ] },
  "psystems": [ { "name": "dot", "start_days": 1, "end_days": 3,
    "emission": { "spontaneous_per_day": 200 },
    "maturation": { "keys": [ { "age_days": 0, "rgba": [1, 1, 1, 1] } ] } } ]
}"#;

#[test]
fn spontaneous_emission_counts_follow_the_rate_and_window() {
    let spec = parse(DOTS);
    let metric = SurfaceMetric::uniform(128, 0.5, 0.5);
    let mut m = Manager::from_spec(&spec, 1, 128, &metric).unwrap();
    m.seek(0.99).unwrap();
    assert_eq!(m.covered_texels(0), 0, "nothing before start");
    assert!(m.defect_mask().iter().all(|&d| d == 0));
    m.seek(3.0).unwrap();
    let n = m.covered_texels(0);
    // 200/day × 2 days = 400, Poisson σ = 20.
    assert!(
        (320..=480).contains(&n),
        "{n} particles, expected about 400"
    );
    m.seek(5.0).unwrap();
    assert_eq!(m.covered_texels(0), n, "nothing after end");
    // Without propagation a particle covers its texel only, and it shows white on black.
    let white = m
        .albedo()
        .chunks_exact(4)
        .filter(|p| p[0] == 255 && p[1] == 255)
        .count();
    assert_eq!(white as u64, n);
}

/// Spontaneous particles land at their rate with none lost, whatever the atlas size: on a
/// species' own charts (the carrot's and the apple's caps, whose pole texels measure up to 44×
/// the median texel at 256² and 324× at 512²) the particles landed over the window are the
/// Poisson mean at 64² and at 512² alike (a texel accepted with probability its area over the
/// largest texel's lost 85 % of the carrot's at 512², 30 % at 256²).
#[test]
fn spontaneous_particles_land_at_their_rate_at_any_atlas_size() {
    let spec = parse(DOTS);
    for id in ["carrot", "granny_smith"] {
        let sp = ripe::presets::builtin(id).unwrap();
        for size in [64u32, 512] {
            let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
            let mut n = 0usize;
            for seed in 1..=2u64 {
                let mut m = Manager::from_spec(&spec, seed, size, &metric).unwrap();
                m.seek(3.0).unwrap();
                n += m.particle_count(0);
            }
            // 200 a day over 2 days, 2 seeds: Poisson mean 800, σ 28; 4 σ.
            assert!(
                n.abs_diff(800) <= 113,
                "{id} at {size}²: {n} spontaneous particles landed, expected 800 ± 113"
            );
        }
    }
}

#[test]
fn emission_and_propagation_masks_are_respected() {
    let json = r#"{
      "end_days": 6,
      "psystems": [ { "name": "p",
        "emission": { "spontaneous_per_day": 30, "mask": { "kind": "region", "v": [0.0, 0.3] } },
        "propagation": { "rate_mm_per_day": 3, "distance_mm": 40,
          "mask": { "kind": "region", "v": [0.0, 0.5] } },
        "maturation": { "keys": [ { "age_days": 0, "rgba": [1, 0, 0, 1] } ] } } ]
    }"#;
    let spec = parse(json);
    let size = 96;
    let mut m =
        Manager::from_spec(&spec, 2, size, &SurfaceMetric::uniform(size, 0.5, 0.5)).unwrap();
    m.seek(6.0).unwrap();
    let cov = covered(&m, 0);
    assert!(cov.len() > 500, "it spreads ({} texels)", cov.len());
    let texel_v = 1.0 / (atlas::BODY_V_MAX * size as f32);
    for &i in &cov {
        assert!(
            body_v(i, size) <= 0.5 + texel_v,
            "texel {i} outside the propagation mask"
        );
    }
    // It did spread beyond the emission region (so the test above means something)...
    assert!(cov.iter().any(|&i| body_v(i, size) > 0.35));
    // Without propagation, every particle lies inside the emission mask.
    let no_spread = json.replace("\"rate_mm_per_day\": 3", "\"rate_mm_per_day\": 0");
    let spec = parse(&no_spread);
    let mut m =
        Manager::from_spec(&spec, 2, size, &SurfaceMetric::uniform(size, 0.5, 0.5)).unwrap();
    m.seek(6.0).unwrap();
    let cov = covered(&m, 0);
    assert!(cov.len() > 100, "{} particles", cov.len());
    for &i in &cov {
        assert!(
            body_v(i, size) <= 0.3 + texel_v,
            "particle {i} outside the emission mask"
        );
    }
}

#[test]
fn emission_from_parents_grows_at_its_rate_within_its_distance() {
    let json = r#"{
      "end_days": 2, "time_step_days": 0.02,
      "psystems": [ { "name": "p", "initial_particles": 100,
        "emission": { "rate_per_day": 0.5, "distance_mm": 4 },
        "maturation": { "keys": [ { "age_days": 0, "rgba": [1, 0, 0, 1] } ] } } ]
    }"#;
    let spec = parse(json);
    let size = 128;
    let mut m =
        Manager::from_spec(&spec, 3, size, &SurfaceMetric::uniform(size, 0.5, 0.5)).unwrap();
    assert_eq!(m.particle_count(0), 100, "initial particles at the start");
    m.seek(2.0).unwrap();
    let n = m.particle_count(0) as f32;
    let expected = 100.0 * libm::expf(0.5f32 * 2.0);
    assert!(
        (n - expected).abs() < 0.25 * expected,
        "{n} particles, expected about {expected}"
    );
    // Every particle but the first hundred lies within 4 mm (+ a texel) of another one.
    let cov = covered(&m, 0);
    let s = size as usize;
    let pos = |i: usize| ((i % s) as f32 * 0.5, (i / s) as f32 * 0.5);
    let mut isolated = 0;
    for &a in &cov {
        let pa = pos(a);
        let near = cov.iter().any(|&b| {
            let pb = pos(b);
            let dx = (pa.0 - pb.0).abs();
            let dx = dx.min(s as f32 * 0.5 - dx);
            b != a && (dx * dx + (pa.1 - pb.1) * (pa.1 - pb.1)).sqrt() <= 4.0 + 0.75
        });
        if !near {
            isolated += 1;
        }
    }
    assert!(isolated <= 100, "{isolated} particles far from every other");
}

fn blotch_radius_mm(
    m: &Manager,
    k: usize,
    metric: &SurfaceMetric,
    rows: std::ops::Range<usize>,
) -> f32 {
    let s = metric.size as usize;
    let area: f32 = covered(m, k)
        .into_iter()
        .filter(|i| rows.contains(&(i / s)))
        .map(|i| metric.mm_per_texel_u[i] * metric.mm_per_texel_v[i])
        .sum();
    (area / std::f32::consts::PI).sqrt()
}

const BLOTCH: &str = r#"{
  "end_days": 10, "time_step_days": 0.05,
  "psystems": [ { "name": "blotch",
    "propagation": { "rate_mm_per_day": 1.5, "distance_mm": 6, "roughness": 0 },
    "maturation": { "keys": [ { "age_days": 0, "rgba": [0.3, 0.2, 0.1, 1] } ] } } ]
}"#;

#[test]
fn propagation_follows_its_rate_and_distance() {
    let spec = parse(BLOTCH);
    let size = 128;
    let metric = SurfaceMetric::uniform(size, 0.25, 0.25);
    let mut m = Manager::from_spec(&spec, 4, size, &metric).unwrap();
    m.seed_particles("blotch", 0.5, 0.4, 0.0).unwrap();
    assert_eq!(m.covered_texels(0), 1);
    m.seek(2.0).unwrap();
    let r = blotch_radius_mm(&m, 0, &metric, 0..size as usize);
    assert!(
        (r - 3.0).abs() < 0.15 * 3.0,
        "radius {r} mm after 2 days at 1.5 mm/day"
    );
    m.seek(10.0).unwrap();
    let r = blotch_radius_mm(&m, 0, &metric, 0..size as usize);
    assert!(
        (r - 6.0).abs() < 0.15 * 6.0,
        "radius {r} mm, capped at 6 mm"
    );
}

#[test]
fn same_physical_speed_where_uvs_are_stretched() {
    let spec = parse(BLOTCH);
    let size = 128usize;
    // Lower half: 0.2 mm per texel around; upper half: 0.6 mm (3× stretched).
    let mut metric = SurfaceMetric::uniform(size as u32, 0.2, 0.3);
    for y in size / 2..size {
        for x in 0..size {
            metric.mm_per_texel_u[y * size + x] = 0.6;
        }
    }
    let mut m = Manager::from_spec(&spec, 5, size as u32, &metric).unwrap();
    m.seed_particles("blotch", 0.3, 0.2, 0.0).unwrap(); // row 25
    m.seed_particles("blotch", 0.7, 0.6, 0.0).unwrap(); // row 76
    m.seek(2.0).unwrap();
    let low = blotch_radius_mm(&m, 0, &metric, 0..size / 2);
    let high = blotch_radius_mm(&m, 0, &metric, size / 2..size);
    for r in [low, high] {
        assert!(
            (r - 3.0).abs() <= 0.25 * 3.0,
            "radius {r} mm, expected 3 mm"
        );
    }
    assert!((low - high).abs() <= 0.25 * low, "{low} mm vs {high} mm");
}

#[test]
fn a_blotch_on_the_seam_grows_on_both_sides() {
    let spec = parse(BLOTCH);
    let size = 128usize;
    let metric = SurfaceMetric::uniform(size as u32, 0.25, 0.25);
    let mut m = Manager::from_spec(&spec, 6, size as u32, &metric).unwrap();
    m.seed_particles("blotch", 0.0, 0.4, 0.0005).unwrap();
    m.seek(3.0).unwrap();
    let cov = covered(&m, 0);
    let left = cov.iter().filter(|&&i| i % size < size / 2).count();
    let right = cov.len() - left;
    assert!(left > 50 && right > 50, "left {left}, right {right}");
    assert!(
        (left as f32 - right as f32).abs() < 0.3 * left as f32,
        "left {left}, right {right}"
    );
    // It wraps: texels at both x = 0 and x = size − 1 in the seed's row.
    let row = (0.4 * size as f32) as usize;
    assert!(cov.contains(&(row * size)) && cov.contains(&(row * size + size - 1)));
}

#[test]
fn maturation_colour_and_height_follow_the_ramp() {
    let json = r#"{
      "end_days": 5, "time_step_days": 0.05, "height_scale_mm": 2,
      "base": { "kind": "procedural", "gradient": [ { "at": 0, "rgb": [0, 0, 0] } ] },
      "psystems": [ { "name": "p",
        "maturation": { "keys": [
          { "age_days": 0, "rgba": [1, 0, 0, 0], "height_mm": 0 },
          { "age_days": 2, "rgba": [0, 0, 1, 1], "height_mm": -1 } ] } } ]
    }"#;
    let spec = parse(json);
    let size = 64;
    let mut m =
        Manager::from_spec(&spec, 7, size, &SurfaceMetric::uniform(size, 0.5, 0.5)).unwrap();
    m.seek(1.0).unwrap();
    m.seed_particles("p", 0.5, 0.5, 0.0).unwrap();
    let i = m
        .session_arrival_map(0)
        .unwrap()
        .iter()
        .position(|a| a.is_finite())
        .unwrap();
    // Age 0: transparent.
    assert_eq!(&m.albedo()[i * 4..i * 4 + 3], &[0, 0, 0]);
    assert_eq!(m.defect_mask()[i], 1);
    assert_eq!(m.height()[i], 32768);
    m.seek(2.0).unwrap(); // age 1: (0.5, 0, 0.5) at opacity 0.5 over black, −0.5 mm × 0.5
    let p = &m.albedo()[i * 4..i * 4 + 4];
    assert!(
        (i32::from(p[0]) - 64).abs() <= 2 && p[1] == 0 && (i32::from(p[2]) - 64).abs() <= 2,
        "{p:?}"
    );
    let h_mm = (f32::from(m.height()[i]) - 32768.0) / 32767.0 * 2.0;
    assert!((h_mm + 0.25).abs() < 0.01, "height {h_mm} mm");
    m.seek(4.5).unwrap(); // past the ramp: the last key
    assert_eq!(&m.albedo()[i * 4..i * 4 + 3], &[0, 0, 255]);
    let h_mm = (f32::from(m.height()[i]) - 32768.0) / 32767.0 * 2.0;
    assert!((h_mm + 1.0).abs() < 0.001);
    // Untouched texels keep the base: black, alpha the default smoothness (roughness 0.5).
    assert_eq!(&m.albedo()[0..4], &[0, 0, 0, 128]);
}

#[test]
fn transitions_pass_texels_over_after_their_time() {
    let json = r#"{
      "end_days": 6, "time_step_days": 0.05,
      "psystems": [
        { "name": "a", "end_days": 2, "emission": { "spontaneous_per_day": 300 },
          "maturation": { "keys": [ { "age_days": 0, "rgba": [1, 1, 0, 1] } ] },
          "transition": { "to": "b", "after_days": 1.5, "probability": 0.5 } },
        { "name": "b", "maturation": { "keys": [ { "age_days": 0, "rgba": [0, 0, 1, 1] } ] } } ]
    }"#;
    let spec = parse(json);
    let size = 128;
    let mut m =
        Manager::from_spec(&spec, 8, size, &SurfaceMetric::uniform(size, 0.5, 0.5)).unwrap();
    m.seek(6.0).unwrap();
    let a = m.arrival_map(0).unwrap().to_vec();
    let d = m.departure_map(0).unwrap().to_vec();
    let b = m.arrival_map(1).unwrap().to_vec();
    let mut passed = 0;
    let mut total = 0;
    for i in 0..a.len() {
        if !a[i].is_finite() {
            assert!(!b[i].is_finite(), "b has only what a passed over");
            continue;
        }
        total += 1;
        if d[i].is_finite() {
            passed += 1;
            assert!((d[i] - a[i] - 1.5).abs() < 1e-4, "passes after 1.5 days");
            assert_eq!(b[i], d[i], "b takes over when a lets go");
            assert_eq!(m.defect_mask()[i], 2);
            assert_eq!(&m.albedo()[i * 4..i * 4 + 3], &[0, 0, 255]);
        } else {
            assert!(!b[i].is_finite());
            assert_eq!(m.defect_mask()[i], 1);
        }
    }
    let frac = passed as f32 / total as f32;
    assert!(
        total > 400 && (frac - 0.5).abs() < 0.12,
        "{passed}/{total} passed"
    );
    // B neither emits nor spreads: it holds exactly what passed over.
    assert_eq!(m.covered_texels(1), passed);
    // Before 1.5 days after the first arrival, nothing has passed.
    m.seek(1.5).unwrap();
    assert_eq!(m.covered_texels(1), 0);
}

#[test]
fn shipped_species_age_visibly() {
    for (id, json) in fixtures::all() {
        let spec = fixtures::spec(&json);
        let size = 64;
        let mut m = Manager::from_spec(&spec, 9, size, &fixtures::round_metric(size)).unwrap();
        let before = m.albedo().to_vec();
        m.seek(m.end_time()).unwrap();
        let changed = before
            .chunks_exact(4)
            .zip(m.albedo().chunks_exact(4))
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            changed > 20,
            "{id}: only {changed} texels changed over the run"
        );
        let bruise = m
            .psystem_names()
            .iter()
            .position(|n| *n == "bruise")
            .unwrap();
        assert_eq!(
            m.covered_texels(bruise),
            0,
            "{id}: the bruise waits to be seeded"
        );
    }
}
