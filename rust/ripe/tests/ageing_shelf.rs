//! The shelf's worker pool: results independent of the thread count and equal to a session run
//! on the calling thread; the upload budget is held every frame and never starves a tile.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use std::collections::BTreeMap;
use std::sync::Arc;

use ripe::Limits;
use ripe::stages::ageing::shelf::{MAX_WAIT_FRAMES, TILE_BYTES};
use ripe::stages::ageing::{Bake, Prepared, Session, Shelf, ShelfTile};

const SIZE: u32 = 64;

fn bakes(n: usize) -> Vec<Arc<Bake>> {
    let spec = fixtures::spec(fixtures::BANANA);
    let prep = Prepared::new(&spec, &fixtures::banana_metric(SIZE), &Limits::default()).unwrap();
    let distinct: Vec<Arc<Bake>> = (0..2)
        .map(|s| Arc::new(Bake::from_prepared(&prep, 40 + s).unwrap()))
        .collect();
    (0..n).map(|i| Arc::clone(&distinct[i % 2])).collect()
}

/// (frame, item, p-system, u, v, radius m)
const EVENTS: [(u32, usize, &str, f32, f32, f32); 5] = [
    (3, 1, "bruise", 0.5, 0.5, 0.004),
    (10, 3, "dot", 0.0, 0.4, 0.002),
    (10, 1, "bruise", 0.9, 0.3, 0.003),
    (40, 0, "bruise", 0.2, 0.6, 0.005),
    (41, 2, "bruise", 0.999, 0.5, 0.004),
];

type Shown = Vec<(Vec<u8>, Vec<u16>, Vec<u8>)>;

/// Runs 90 frames of 0.05 days (with a jump back at frame 60), collecting every frame; returns
/// the last collected version of every tile and every item as shown.
fn run(threads: usize) -> (BTreeMap<(u32, u32), ShelfTile>, Shown) {
    let mut shelf = Shelf::new(bakes(4), threads).unwrap();
    shelf.set_priority(2, 0.0).unwrap();
    let mut latest = BTreeMap::new();
    let mut out = Vec::new();
    for f in 0..90u32 {
        let t = if f < 60 {
            f as f32 * 0.05
        } else {
            1.0 + (f - 60) as f32 * 0.05
        };
        shelf.advance(t).unwrap();
        for &(fe, item, p, u, v, r) in &EVENTS {
            if fe == f {
                shelf.seed(item, p, u, v, r).unwrap();
            }
        }
        out.clear();
        let bytes = shelf.collect(8 * TILE_BYTES, &mut out).unwrap();
        assert!(bytes <= 8 * TILE_BYTES);
        for t in out.drain(..) {
            latest.insert((t.item, t.tile), t);
        }
    }
    shelf.wait_idle();
    loop {
        let n = shelf.collect(1 << 24, &mut out).unwrap();
        for t in out.drain(..) {
            latest.insert((t.item, t.tile), t);
        }
        if n == 0 {
            break;
        }
    }
    let n = (SIZE * SIZE) as usize;
    let shown = (0..4)
        .map(|i| {
            let mut s = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
            shelf.render(i, &mut s.0, &mut s.1, &mut s.2).unwrap();
            s
        })
        .collect();
    for t in latest.values_mut() {
        t.waited_frames = 0;
    }
    (latest, shown)
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let (tiles1, shown1) = run(1);
    assert!(
        tiles1.keys().any(|k| k.0 == 2),
        "the out-of-view item caught up"
    );
    for threads in [2, 3] {
        let (tiles, shown) = run(threads);
        assert!(tiles == tiles1, "{threads} threads publish other tiles");
        assert!(shown == shown1, "{threads} threads show other textures");
    }
    // The same history in a session on this thread: item 1's bruises at frames 3 and 10
    // (days 0.15 and 0.5), then days 2.95 → back to 1.0 → 2.45.
    let mut s = Session::new(Arc::clone(&bakes(4)[1])).unwrap();
    s.seek(0.15).unwrap();
    s.seed_particles("bruise", 0.5, 0.5, 0.004).unwrap();
    s.seek(0.5).unwrap();
    s.seed_particles("bruise", 0.9, 0.3, 0.003).unwrap();
    s.seek(2.95).unwrap();
    s.seek(2.45).unwrap();
    let n = (SIZE * SIZE) as usize;
    let mut want = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    s.render(&mut want.0, &mut want.1, &mut want.2).unwrap();
    assert!(
        shown1[1] == want,
        "the shelf's item equals its session run here"
    );
    // The last published version of every tile is the session's tile.
    for idx in s.session_tiles() {
        let v = s.tile(idx).unwrap();
        let t = &tiles1[&(1, idx)];
        assert!(t.albedo == v.albedo && t.height == v.height, "tile {idx}");
    }
}

#[test]
fn the_budget_holds_and_no_tile_starves() {
    let mut shelf = Shelf::new(bakes(3), 2).unwrap();
    shelf.set_priority(0, 1.0).unwrap();
    shelf.set_priority(1, 0.0).unwrap();
    shelf.set_priority(2, 0.25).unwrap();
    shelf.advance(2.0).unwrap();
    shelf.seed(0, "bruise", 0.5, 0.5, 0.02).unwrap(); // many tiles, every frame
    shelf.seed(1, "bruise", 0.2, 0.3, 0.003).unwrap();
    shelf.seed(2, "bruise", 0.7, 0.7, 0.003).unwrap();
    let mut out = Vec::new();
    let mut served = [0usize; 3];
    let mut worst = 0;
    for f in 0..400u32 {
        shelf.advance(2.0 + f as f32 * 0.02).unwrap();
        shelf.wait_idle();
        out.clear();
        let bytes = shelf.collect(TILE_BYTES, &mut out).unwrap();
        assert!(bytes <= TILE_BYTES && out.len() <= 1, "one tile per frame");
        for t in &out {
            served[t.item as usize] += 1;
            worst = worst.max(t.waited_frames);
        }
    }
    assert!(served.iter().all(|&n| n > 0), "served per item: {served:?}");
    assert!(
        served[0] > served[2] && served[2] >= served[1],
        "{served:?}"
    );
    // Overdue tiles go first, and at most 3 items × 4 tiles wait at once.
    let bound = MAX_WAIT_FRAMES + 3 * 4;
    assert!(
        worst <= bound,
        "a tile waited {worst} frames (bound {bound})"
    );
    // Bad input.
    assert!(shelf.collect(TILE_BYTES - 1, &mut out).is_err());
    assert!(shelf.seed(3, "bruise", 0.5, 0.5, 0.0).is_err());
    assert!(shelf.seed(0, "nope", 0.5, 0.5, 0.0).is_err());
    assert!(shelf.set_priority(0, f32::NAN).is_err() && shelf.set_priority(9, 1.0).is_err());
    assert!(shelf.advance(f32::NAN).is_err());
    assert!(Shelf::new(bakes(1), 0).is_err() && Shelf::new(Vec::new(), 1).is_err());
}

#[test]
fn a_new_seed_goes_before_older_waiting_tiles() {
    let mut shelf = Shelf::new(bakes(3), 2).unwrap();
    shelf.set_priority(0, 1.0).unwrap();
    shelf.set_priority(1, 0.1).unwrap(); // small on screen: its tiles would rank last by score
    shelf.advance(2.0).unwrap();
    shelf.seed(0, "bruise", 0.5, 0.5, 0.02).unwrap(); // many tiles
    let mut out = Vec::new();
    // Item 0's first tiles go out; the rest wait (and gain rank) for a few frames.
    for f in 1..6u32 {
        shelf.wait_idle();
        out.clear();
        shelf.collect(TILE_BYTES, &mut out).unwrap();
        assert_eq!(out.len(), 1);
        shelf.advance(2.0 + f as f32 * 0.05).unwrap();
    }
    shelf.wait_idle();
    assert!(shelf.backlog_len() > 1, "item 0 has tiles waiting");
    shelf.seed(1, "bruise", 0.3, 0.4, 0.003).unwrap();
    shelf.wait_idle();
    out.clear();
    shelf.collect(TILE_BYTES, &mut out).unwrap();
    assert_eq!(out.len(), 1);
    assert_eq!(
        (out[0].item, out[0].events),
        (1, 1),
        "the bruise's tile goes first, before tiles that waited longer"
    );
    // Once shown, item 1's later tiles rank by score again: item 0's waiting tiles come next.
    out.clear();
    shelf.collect(TILE_BYTES, &mut out).unwrap();
    assert_eq!(out[0].item, 0);
}

#[test]
fn a_day_offset_shows_the_item_at_its_own_age() {
    let mut shelf = Shelf::new(bakes(2), 2).unwrap();
    shelf.set_day_offset(1, 1.5).unwrap();
    shelf.advance(1.0).unwrap();
    shelf.seed(1, "bruise", 0.4, 0.5, 0.004).unwrap();
    shelf.advance(2.0).unwrap();
    let n = (SIZE * SIZE) as usize;
    let mut got = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    shelf.render(1, &mut got.0, &mut got.1, &mut got.2).unwrap();
    // The same history on item 1's own clock: seeded at day 2.5, shown at day 3.5.
    let mut s = Session::new(Arc::clone(&bakes(2)[1])).unwrap();
    s.seek(2.5).unwrap();
    s.seed_particles("bruise", 0.4, 0.5, 0.004).unwrap();
    s.seek(3.5).unwrap();
    let mut want = (vec![0u8; n * 4], vec![0u16; n], vec![0u8; n]);
    s.render(&mut want.0, &mut want.1, &mut want.2).unwrap();
    assert!(got == want, "item 1 is 1.5 days older than the scene");
    assert!(shelf.set_day_offset(2, 0.0).is_err());
    assert!(shelf.set_day_offset(0, f32::INFINITY).is_err());
}
