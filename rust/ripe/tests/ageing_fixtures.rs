//! The shared ageing fixtures themselves: every frozen spec validates and every shipped species
//! ages on its own surface (these checks ran in every binary that included the fixtures before;
//! now once).

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use fixtures::all;
use ripe::stages::ageing::AgeingSpec;
use ripe::stages::validate::Validator;

#[test]
fn every_fixture_parses_and_validates() {
    for (id, json) in all() {
        let s: AgeingSpec = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{id}: {e}"));
        let mut v = Validator::new();
        s.validate(&mut v, &ripe::Limits::default());
        assert!(v.errors().is_empty(), "{id}: {:?}", v.errors());
        assert!(
            s.psystems.iter().any(|p| p.name == "bruise"),
            "{id} needs a bruise"
        );
    }
}

#[test]
fn every_shipped_species_ages_on_its_own_surface() {
    for (id, _) in all() {
        let species = ripe::presets::builtin(id).unwrap();
        let mut m = ripe::stages::ageing::Manager::new(&species, 5, 32)
            .unwrap_or_else(|e| panic!("{id}: {e}"));
        let b = ripe::stages::ageing::Bake::new(&species, 5, 32)
            .unwrap_or_else(|e| panic!("{id}: {e}"));
        let (mut al, mut h) = (vec![0u8; 32 * 32 * 4], vec![0u16; 32 * 32]);
        // Colour, smoothness (alpha) and relief, at the start, midway and at the end.
        let (t0, t1) = (m.start_time(), m.end_time());
        for t in [t0, 0.5 * (t0 + t1), t1] {
            m.seek(t).unwrap();
            b.composite(m.sim_time(), &mut al, &mut h).unwrap();
            assert!(
                al == m.albedo() && h == m.height(),
                "{id}: live and baked differ on the real surface at day {t}"
            );
        }
    }
}

#[test]
fn manager_and_bake_run_on_the_real_surface_metric() {
    let species = ripe::presets::builtin("banana").unwrap();
    let size = 64;
    let metric = ripe::stages::shape::surface_metric(&species, size).unwrap();
    let mut m = ripe::stages::ageing::Manager::new(&species, 3, size).unwrap();
    m.seek(8.0).unwrap();
    let bake = ripe::stages::ageing::Bake::new(&species, 3, size).unwrap();
    let n = (size * size) as usize;
    let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
    bake.composite(m.sim_time(), &mut al, &mut h).unwrap();
    assert!(al == m.albedo() && h == m.height());
    assert!(m.covered_texels(1) > 20, "dots on the real banana");
    // The metric is not uniform (UVs stretch), and the manager used it.
    let (lo, hi) = metric
        .mm_per_texel_u
        .iter()
        .fold((f32::MAX, 0.0f32), |(a, b), &x| (a.min(x), b.max(x)));
    assert!(hi > lo, "a real surface stretches");
}
