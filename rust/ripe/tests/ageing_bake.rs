//! Live and baked agree at many times for every shipped species; the baked maps and ramps for
//! a shader; the dirty rectangle bounds every change.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use ripe::Error;
use ripe::stages::ageing::{Bake, Manager, RAMP_LEN};
use ripe::stages::rng::{self, Rng};

#[test]
fn live_equals_baked_at_many_times() {
    for (id, json) in fixtures::all() {
        let spec = fixtures::spec(&json);
        let size = 64;
        let metric = if id == "banana" {
            fixtures::banana_metric(size)
        } else {
            fixtures::round_metric(size)
        };
        let bake = Bake::from_spec(&spec, 21, size, &metric).unwrap();
        let mut m = Manager::from_spec(&spec, 21, size, &metric).unwrap();
        let mut r = rng::stream(21, "test.times", 0);
        let n = (size * size) as usize;
        let (mut al, mut h, mut de) = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
        let mut times: Vec<f32> = (0..12)
            .map(|_| r.random_range(m.start_time()..m.end_time()))
            .collect();
        times.push(m.end_time());
        times.push(m.start_time());
        let mut differing = 0;
        for &t in &times {
            m.seek(t).unwrap();
            bake.composite_threads(m.sim_time(), &mut al, &mut h, Some(&mut de), 1)
                .unwrap();
            assert!(al == m.albedo(), "{id}: albedo differs at t = {t}");
            assert!(h == m.height(), "{id}: height differs at t = {t}");
            assert!(
                de == m.defect_mask(),
                "{id}: defect mask differs at t = {t}"
            );
            if al != bake.base_albedo() {
                differing += 1;
            }
        }
        assert!(differing > 3, "{id}: the texture changes over time");
    }
}

/// Stepped frame by frame (every step blends only the texels it touched, a 64-texel word of the
/// bitmap at a time), live equals the bake at every step, at a size whose texel count is a
/// multiple of 64 and at one whose is not (the last word runs past the texture's end, and rows
/// are not whole words), with a bruise seeded mid-run (a session layer); then after seeks back
/// and forward, which blend every texel.
#[test]
fn live_frames_equal_baked_at_every_step_at_any_size() {
    for (id, json) in fixtures::all() {
        let spec = fixtures::spec(&json);
        for size in [36u32, 64] {
            let metric = if id == "banana" {
                fixtures::banana_metric(size)
            } else {
                fixtures::round_metric(size)
            };
            let mut bake = Bake::from_spec(&spec, 5, size, &metric).unwrap();
            let mut m = Manager::from_spec(&spec, 5, size, &metric).unwrap();
            let n = (size * size) as usize;
            let (mut al, mut h, mut de) = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
            let mut changed = 0;
            let mut steps = 0;
            let mut seeded = false;
            while m.sim_time() < m.end_time() && steps < 400 {
                let before = m.albedo().to_vec();
                m.step(m.time_step()).unwrap();
                steps += 1;
                changed += usize::from(before != m.albedo());
                if steps == 15 {
                    // A bruise mid-run: from here the session layer blends word by word too;
                    // the bake made from the manager replays it.
                    let name = m.psystem_names()[0].to_string();
                    seeded = [(0.5, 0.5), (0.3, 0.3), (0.6, 0.45), (0.001, 0.4)]
                        .iter()
                        .any(|&(u, v)| m.seed_particles(&name, u, v, 0.004).is_ok());
                    bake = Bake::from_manager(&m).unwrap();
                }
                bake.composite_threads(m.sim_time(), &mut al, &mut h, Some(&mut de), 1)
                    .unwrap();
                let t = m.sim_time();
                assert!(al == m.albedo(), "{id} {size}²: albedo differs at t = {t}");
                assert!(h == m.height(), "{id} {size}²: height differs at t = {t}");
                assert!(
                    de == m.defect_mask(),
                    "{id} {size}²: defect differs at t = {t}"
                );
            }
            assert!(seeded, "{id} {size}²: no seed point on a chart");
            assert!(
                changed > 10,
                "{id} {size}²: only {changed} of {steps} frames changed"
            );
            // Jumps back (a replay) and forward by more than a few steps blend every texel.
            let span = m.end_time() - m.start_time();
            for f in [0.37, 0.81, 0.3] {
                let t = m.start_time() + f * span;
                m.seek(t).unwrap();
                bake.composite_threads(m.sim_time(), &mut al, &mut h, Some(&mut de), 1)
                    .unwrap();
                assert!(
                    al == m.albedo(),
                    "{id} {size}²: albedo differs after a seek to {t}"
                );
                assert!(
                    h == m.height(),
                    "{id} {size}²: height differs after a seek to {t}"
                );
                assert!(
                    de == m.defect_mask(),
                    "{id} {size}²: defect differs after a seek to {t}"
                );
            }
        }
    }
}

#[test]
fn baked_maps_and_ramps_for_a_shader() {
    let spec = fixtures::spec(fixtures::BANANA);
    let size = 64;
    let bake = Bake::from_spec(&spec, 22, size, &fixtures::banana_metric(size)).unwrap();
    assert_eq!(bake.psystem_count(), 4);
    assert_eq!(bake.psystem_names(), ["stripe", "dot", "decay", "bruise"]);
    let q = bake.time_quantum();
    assert!((q - 10.0 / 65534.0).abs() < 1e-9);
    for k in 0..bake.psystem_count() {
        let a = bake.arrival_map(k).unwrap();
        let a16 = bake.arrival_map_u16(k).unwrap();
        for (x, y) in a.iter().zip(&a16) {
            if x.is_finite() {
                let back = bake.start_time() + f32::from(*y) * q;
                assert!((back - x).abs() <= 0.5 * q + 1e-5);
            } else {
                assert_eq!(*y, u16::MAX);
            }
        }
        let d16 = bake.departure_map_u16(k).unwrap();
        assert_eq!(d16.len(), (size * size) as usize);
    }
    let dots = bake
        .arrival_map(1)
        .unwrap()
        .iter()
        .filter(|a| a.is_finite())
        .count();
    let passed = bake
        .departure_map(1)
        .unwrap()
        .iter()
        .filter(|a| a.is_finite())
        .count();
    assert!(
        dots > 50 && passed > 0 && passed < dots,
        "some dots mature into decay"
    );
    assert_eq!(bake.ramps().len(), 4);
    assert_eq!(bake.ramps()[1].rgba8.len(), RAMP_LEN);
    assert_eq!(bake.ramps()[1].duration_days, 2.5);
    assert_eq!(bake.ramps()[1].rgba8[0][3], 0);
    assert_eq!(bake.ramps()[1].rgba8[RAMP_LEN - 1][3], 255);
    assert!(bake.arrival_map(9).is_none());
}

#[test]
fn composite_checks_its_buffers() {
    let spec = fixtures::spec(fixtures::ORANGE);
    let bake = Bake::from_spec(&spec, 23, 32, &fixtures::round_metric(32)).unwrap();
    let mut al = vec![0u8; 32 * 32 * 4];
    let mut h = vec![0u16; 32 * 32];
    let mut short = vec![0u8; 10];
    assert!(matches!(
        bake.composite(1.0, &mut short, &mut h),
        Err(Error::Argument { name: "albedo", .. })
    ));
    assert!(matches!(
        bake.composite(1.0, &mut al, &mut h[..5]),
        Err(Error::Argument { name: "height", .. })
    ));
    assert!(matches!(
        bake.composite(f32::NAN, &mut al, &mut h),
        Err(Error::Argument { name: "t_days", .. })
    ));
    bake.composite(3.0, &mut al, &mut h).unwrap();
    let again = al.clone();
    bake.composite(20.0, &mut al, &mut h).unwrap();
    bake.composite(3.0, &mut al, &mut h).unwrap();
    assert_eq!(al, again, "a pure function of t");
}

#[test]
fn dirty_rect_bounds_every_change() {
    let spec = fixtures::spec(fixtures::GRANNY_SMITH);
    let size = 96u32;
    let mut m = Manager::from_spec(&spec, 24, size, &fixtures::round_metric(size)).unwrap();
    m.seek(12.0).unwrap();
    m.take_dirty();
    let mut saw_partial = false;
    for _ in 0..60 {
        let before = m.albedo().to_vec();
        m.step(0.1).unwrap();
        let dirty = m.take_dirty();
        for (i, (a, b)) in before
            .chunks_exact(4)
            .zip(m.albedo().chunks_exact(4))
            .enumerate()
        {
            if a != b {
                let r = dirty.expect("a change without a dirty rect");
                let (x, y) = (i as u32 % size, i as u32 / size);
                assert!(x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h);
            }
        }
        if let Some(r) = dirty
            && (r.w as u64 * r.h as u64) < (size as u64 * size as u64) / 2
        {
            saw_partial = true;
        }
    }
    assert!(saw_partial, "small changes give small rectangles");
    assert!(m.take_dirty().is_none());
}

#[test]
fn a_bake_reports_its_progress_and_can_be_cancelled() {
    use std::cell::{Cell, RefCell};
    let spec = fixtures::spec(fixtures::BANANA);
    let size = 32;
    let prep = ripe::stages::ageing::Prepared::new(
        &spec,
        &fixtures::banana_metric(size),
        &ripe::Limits::default(),
    )
    .unwrap();
    let total = prep.total_steps();
    assert!(total > 10, "the banana runs many steps ({total})");
    let plain = Bake::from_prepared(&prep, 7).unwrap();

    // Every step is reported, in order, with the same total; the result is the plain bake's.
    let seen = RefCell::new(Vec::new());
    let reported = Bake::from_prepared_with_progress(&prep, 7, &|done, of| {
        seen.borrow_mut().push((done, of));
        true
    })
    .unwrap();
    let seen = seen.into_inner();
    assert_eq!(seen.len() as u64, total + 1);
    assert!(
        seen.iter()
            .enumerate()
            .all(|(i, &(d, of))| d == i as u64 && of == total)
    );
    let n = (size * size) as usize;
    let t = plain.end_time() * 0.7;
    let (mut a, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
    let (mut b, mut g) = (vec![0u8; n * 4], vec![0u16; n]);
    plain.composite_threads(t, &mut a, &mut h, None, 1).unwrap();
    reported
        .composite_threads(t, &mut b, &mut g, None, 1)
        .unwrap();
    assert!(a == b && h == g, "progress reporting changes no byte");

    // A `false` stops it at once with `Cancelled`, before the first step too.
    let calls = Cell::new(0u64);
    let r = Bake::from_prepared_with_progress(&prep, 7, &|done, _| {
        calls.set(calls.get() + 1);
        done < total / 2
    });
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
    assert_eq!(calls.get(), total / 2 + 1, "no step runs after the cancel");
    let r = Bake::from_prepared_with_progress(&prep, 7, &|_, _| false);
    assert!(matches!(r, Err(Error::Cancelled)), "{r:?}");
}
