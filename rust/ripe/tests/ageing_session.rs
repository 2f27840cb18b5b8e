//! Baked base, live events: a bake with a session's tiles pasted over it equals a full live run of
//! the same history byte for byte (albedo, height, defect mask), at several times, with seeds on
//! both sides of the u seam and seeds that emit and transition; seeks either way stay exact; a
//! seed never changes the scheduled ageing; the session stays inside the tiles it touched.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use std::sync::Arc;

use ripe::Limits;
use ripe::stages::ageing::{Bake, Manager, Prepared, Session};

const SIZE: u32 = 96;

type Snap = (Vec<u8>, Vec<u16>, Vec<u8>);

fn prepared() -> Arc<Prepared> {
    let spec = fixtures::spec(fixtures::BANANA);
    Prepared::new(&spec, &fixtures::banana_metric(SIZE), &Limits::default()).unwrap()
}

fn live(m: &Manager) -> Snap {
    (
        m.albedo().to_vec(),
        m.height().to_vec(),
        m.defect_mask().to_vec(),
    )
}

fn shown(s: &Session) -> Snap {
    let n = (SIZE * SIZE) as usize;
    let mut out = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    s.render(&mut out.0, &mut out.1, &mut out.2).unwrap();
    out
}

/// (time, p-system, u, v, radius in m): a bruise and a dot (which emits and decays) on either
/// side of the u seam, and two away from it.
const EVENTS: [(f32, &str, f32, f32, f32); 5] = [
    (0.0, "bruise", 0.6, 0.5, 0.003),
    (1.0, "bruise", 0.001, 0.4, 0.004),
    (2.6, "dot", 0.999, 0.6, 0.002),
    (4.05, "bruise", 0.3, 0.3, 0.005),
    (4.05, "dot", 0.0, 0.7, 0.003),
];
const CHECKS: [f32; 7] = [0.5, 1.0, 2.0, 3.5, 5.02, 7.5, 10.0];

#[test]
fn bake_plus_session_tiles_equals_full_live() {
    let prep = prepared();
    let bake = Arc::new(Bake::from_prepared(&prep, 21).unwrap());
    let mut m = Manager::from_prepared(&prep, 21).unwrap();
    let mut s = Session::new(Arc::clone(&bake)).unwrap();
    let mut next = 0;
    let mut last = 0.0f32;
    for &t in &CHECKS {
        // Seeds due by `t`, each made when both are at its time; the manager seeks, the session
        // steps in frames of 1/72 s at a quarter day per second.
        while next < EVENTS.len() && EVENTS[next].0 <= t {
            let (te, p, u, v, r) = EVENTS[next];
            m.seek(te).unwrap();
            while s.time() < te {
                s.step((0.25f32 / 72.0).min(te - s.time())).unwrap();
            }
            s.seek(te).unwrap();
            m.seed_particles(p, u, v, r).unwrap();
            s.seed_particles(p, u, v, r).unwrap();
            next += 1;
        }
        m.seek(t).unwrap();
        s.seek(t).unwrap();
        assert_eq!(m.sim_time(), s.sim_time());
        assert!(live(&m) == shown(&s), "hybrid differs from live at day {t}");
        last = t;
    }
    assert_eq!(last, 10.0);
    // The session stayed in its tiles, and covered something in each of the seeded places.
    let tiles = s.session_tiles().count();
    let all = (s.tiles_per_row() * s.tiles_per_row()) as usize;
    assert!(tiles >= 3 && tiles < all, "{tiles} of {all} tiles");
    let seam_left = s.session_tiles().any(|i| i % s.tiles_per_row() == 0);
    let seam_right = s
        .session_tiles()
        .any(|i| i % s.tiles_per_row() == s.tiles_per_row() - 1);
    assert!(seam_left && seam_right, "the seam seeds reach both edges");
    let decay = m
        .psystem_names()
        .iter()
        .position(|n| *n == "decay")
        .unwrap();
    let session_decay = m.session_arrival_map(decay).unwrap();
    assert!(
        session_decay.iter().any(|a| a.is_finite()),
        "the seeded dots decayed in the session layer"
    );
    // The scheduled ageing did not change: the live manager's scheduled maps are the bake's.
    for k in 0..prep.spec().psystems.len() {
        assert!(
            m.arrival_map(k).unwrap() == bake.arrival_map(k).unwrap(),
            "seeds changed scheduled layer {k}"
        );
    }
    // Seeks backwards and forwards replay the events exactly.
    for t in [3.0f32, 0.0, 9.0, 4.05, 1.5] {
        m.seek(t).unwrap();
        s.seek(t).unwrap();
        assert!(live(&m) == shown(&s), "after seeking to day {t}");
    }
}

#[test]
fn changed_tiles_are_what_moved() {
    let prep = prepared();
    let bake = Arc::new(Bake::from_prepared(&prep, 3).unwrap());
    let mut s = Session::new(Arc::clone(&bake)).unwrap();
    s.seek(2.0).unwrap();
    assert!(
        !s.is_active() && s.take_changed().is_empty(),
        "no events, no tiles"
    );
    s.seed_particles("bruise", 0.5, 0.5, 0.004).unwrap();
    let first = s.take_changed();
    assert!(!first.is_empty(), "a bruise shows in the same call");
    assert!(first.iter().all(|&i| s.tile(i).is_some()));
    let before = shown(&s);
    s.step(0.0).unwrap();
    assert!(s.take_changed().is_empty(), "nothing moves without time");
    s.seek(3.0).unwrap();
    let moved = s.take_changed();
    assert!(!moved.is_empty(), "the bruise matures");
    // Every texel that differs lies in a changed tile.
    let after = shown(&s);
    let n = s.tiles_per_row();
    let session: Vec<u32> = s.session_tiles().collect();
    for i in 0..(SIZE * SIZE) as usize {
        let tile = (i as u32 / SIZE / 32) * n + (i as u32 % SIZE) / 32;
        let differs =
            before.0[i * 4..i * 4 + 4] != after.0[i * 4..i * 4 + 4] || before.1[i] != after.1[i];
        if differs && session.contains(&tile) {
            assert!(
                moved.contains(&tile),
                "texel {i} changed in an unmarked tile"
            );
        }
    }
    // A bake that holds a manager's session layers cannot take a session.
    let mut m = Manager::from_prepared(&prep, 3).unwrap();
    m.seed_particles("bruise", 0.5, 0.5, 0.004).unwrap();
    let seeded = Arc::new(Bake::from_manager(&m).unwrap());
    assert!(seeded.has_session_layers());
    assert!(Session::new(seeded).is_err());
    assert!(s.seed_particles("nope", 0.5, 0.5, 0.0).is_err());
    assert!(s.step(f32::NAN).is_err() && s.seek(f32::INFINITY).is_err());
    assert!(s.tile_rect(n * n).is_none());
}
