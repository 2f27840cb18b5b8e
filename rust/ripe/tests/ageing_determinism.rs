//! Same seed and times give the same bytes whatever the frame dt sequence and thread count;
//! seek equals stepping, forwards and backwards, runtime seeds included.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use ripe::stages::ageing::{AgeingSpec, Manager};
use ripe::stages::rng::{self, unit_f32};

const SIZE: u32 = 96;
const T: f32 = 6.02;

fn banana() -> AgeingSpec {
    fixtures::spec(fixtures::BANANA)
}

fn manager(seed: u64) -> Manager {
    Manager::from_spec(&banana(), seed, SIZE, &fixtures::banana_metric(SIZE)).unwrap()
}

fn snapshot(m: &Manager) -> (Vec<u8>, Vec<u16>, Vec<u8>) {
    (
        m.albedo().to_vec(),
        m.height().to_vec(),
        m.defect_mask().to_vec(),
    )
}

/// Steps frames of `frame_dt` days until `t`, the last frame cut to land on `t`.
fn run_frames(m: &mut Manager, frame_dt: f32, t: f32) {
    while m.time() < t {
        let dt = frame_dt.min(t - m.time());
        m.step(dt).unwrap();
        if dt <= 0.0 {
            break;
        }
    }
}

#[test]
fn frame_rate_does_not_change_the_texture() {
    let mut reference = manager(11);
    reference.seek(T).unwrap();
    let want = snapshot(&reference);
    assert!(
        reference.covered_texels(1) > 100,
        "the banana has dots by day 6"
    );
    // A quarter of a day per second of VR at 30, 72 and 90 frames per second.
    for fps in [30.0f32, 72.0, 90.0] {
        let mut m = manager(11);
        run_frames(&mut m, 0.25 / fps, T);
        assert_eq!(m.sim_time(), reference.sim_time());
        assert!(snapshot(&m) == want, "{fps} fps differs");
    }
    // Random frame lengths, zeros and long hitches included.
    let mut r = rng::stream(5, "test.dt", 0);
    let mut m = manager(11);
    while m.time() < T {
        let u = unit_f32(&mut r);
        let dt = if u < 0.1 {
            0.0
        } else if u > 0.95 {
            0.7
        } else {
            u * 0.06
        };
        m.step(dt.min(T - m.time())).unwrap();
        if T - m.time() < 1e-6 {
            break;
        }
    }
    assert!(snapshot(&m) == want, "random dts differ");
}

#[test]
fn seek_equals_stepping_both_ways() {
    let mut stepped = manager(12);
    run_frames(&mut stepped, 0.01, 3.03);
    let at3 = snapshot(&stepped);
    run_frames(&mut stepped, 0.01, 7.51);
    let at7 = snapshot(&stepped);

    let mut m = manager(12);
    m.seek(9.0).unwrap();
    m.seek(3.03).unwrap(); // backwards
    assert!(snapshot(&m) == at3, "backward seek differs from stepping");
    m.seek(7.51).unwrap(); // forwards
    assert!(snapshot(&m) == at7, "forward seek differs from stepping");
    assert!(at3 != at7);
}

#[test]
fn seeds_give_identical_bytes_and_others_differ() {
    let mut a = manager(13);
    let mut b = manager(13);
    let mut c = manager(14);
    for m in [&mut a, &mut b, &mut c] {
        m.seek(T).unwrap();
    }
    assert!(snapshot(&a) == snapshot(&b));
    assert!(snapshot(&a) != snapshot(&c));
}

#[test]
fn thread_count_does_not_matter() {
    let mut here = manager(15);
    here.seek(T).unwrap();
    let want = snapshot(&here);
    let got: Vec<_> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..3)
            .map(|_| {
                s.spawn(|| {
                    let mut m = manager(15);
                    m.seek(T).unwrap();
                    snapshot(&m)
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for g in got {
        assert!(g == want);
    }
    let bake =
        ripe::stages::ageing::Bake::from_spec(&banana(), 15, SIZE, &fixtures::banana_metric(SIZE))
            .unwrap();
    let n = (SIZE * SIZE) as usize;
    let mut one = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    let mut three = one.clone();
    bake.composite_threads(T, &mut one.0, &mut one.1, Some(&mut one.2), 1)
        .unwrap();
    bake.composite_threads(T, &mut three.0, &mut three.1, Some(&mut three.2), 3)
        .unwrap();
    assert!(one == three);
}

#[test]
fn runtime_seeds_replay_on_seek_and_bake() {
    let mut m = manager(16);
    m.seek(2.0).unwrap();
    let bruise = m
        .psystem_names()
        .iter()
        .position(|n| *n == "bruise")
        .unwrap();
    m.seed_particles("bruise", 0.25, 0.4, 0.004).unwrap();
    assert!(m.covered_texels(bruise) > 10, "the squeeze shows at once");
    let d = m
        .defect_mask()
        .iter()
        .filter(|&&d| d as usize == bruise + 1)
        .count();
    assert!(d > 10, "{d} bruised texels in the defect mask");
    m.seek(5.0).unwrap();
    let at5 = snapshot(&m);
    m.seek(1.0).unwrap();
    assert_eq!(m.covered_texels(bruise), 0);
    m.seek(5.0).unwrap();
    assert!(snapshot(&m) == at5, "the recorded seed replays");
    let bake = ripe::stages::ageing::Bake::from_manager(&m).unwrap();
    let n = (SIZE * SIZE) as usize;
    let (mut al, mut h, mut de) = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    bake.composite_threads(m.sim_time(), &mut al, &mut h, Some(&mut de), 1)
        .unwrap();
    assert!((al, h, de) == at5, "the bake holds the seed");
}
