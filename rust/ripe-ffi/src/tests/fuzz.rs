//! # C ABI call-sequence fuzzing on stable: a seeded loop with a time budget
//!
//! Random sequences of preset and mesh calls over a small pool of handles that are live, freed,
//! zero or made up; buffers that are right, one short, empty or NULL; seeds, deformities (NaN,
//! infinities, out of range) and LODs at random. The oracle, after every call: no panic crossed
//! the boundary (never `RIPE_STATUS_PANIC`), every status is a known one, a failed call left its
//! output untouched, and the last error message is set exactly when the call failed.
//!
//! * `cargo test --release -p ripe-ffi fuzz` runs for `RIPE_FUZZ_SECS` seconds (default 3) from
//!   seed `RIPE_FUZZ_SEED` (default 1): the short run of the test command.
//! * The long run: `RIPE_FUZZ_SECS=600 RIPE_FUZZ_SEED=$RANDOM cargo test --release -p ripe-ffi
//!   fuzz -- --nocapture` (documented in the README).
//!
//! A failing sequence is printed (seed, call number, the calls so far); it then becomes a named
//! test below with its literal calls.

use std::time::{Duration, Instant};

use super::last_error;
use crate::mesh::*;
use crate::preset::*;
use crate::status::RipeStatus;

/// SplitMix64, as in the preset fuzzer: a seed names the same calls on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const SENTINEL: u64 = 0x5eed_5eed_5eed_5eed;

struct State {
    presets: Vec<RipePreset>,
    meshes: Vec<RipeMesh>,
    log: Vec<String>,
}

impl State {
    fn preset(&self, r: &mut Rng) -> RipePreset {
        match r.below(6) {
            0 => RipePreset { id: 0 },
            1 => RipePreset { id: r.next() },
            _ if !self.presets.is_empty() => self.presets[r.below(self.presets.len())],
            _ => RipePreset { id: 0 },
        }
    }
    fn mesh(&self, r: &mut Rng) -> RipeMesh {
        match r.below(6) {
            0 => RipeMesh { id: 0 },
            1 => RipeMesh { id: r.next() },
            _ if !self.meshes.is_empty() => self.meshes[r.below(self.meshes.len())],
            _ => RipeMesh { id: 0 },
        }
    }
}

fn deformity(r: &mut Rng) -> f32 {
    [0.0, 0.3, 1.0, -0.1, 1.5, f32::NAN, f32::INFINITY][r.below(7)]
}

/// A length near `need`: exact, one short, zero, or much larger.
fn len_near(r: &mut Rng, need: usize) -> usize {
    match r.below(5) {
        0 => need.saturating_sub(1),
        1 => 0,
        2 => need + 3,
        _ => need,
    }
}

/// Checks the oracle for one call; `Err` describes what broke.
fn check(st: RipeStatus, untouched: bool) -> Result<(), String> {
    if st == RipeStatus::Panic {
        return Err(format!("panic crossed into a status: {}", last_error()));
    }
    if !RipeStatus::ALL.contains(&st) {
        return Err(format!("unknown status {}", st as u32));
    }
    let message = last_error();
    if st == RipeStatus::Ok && !message.is_empty() {
        return Err(format!("OK left an error message: {message}"));
    }
    if st != RipeStatus::Ok {
        if message.is_empty() {
            return Err(format!("{st:?} without a message"));
        }
        if !untouched {
            return Err(format!("{st:?} wrote its output"));
        }
    }
    Ok(())
}

/// One random call; returns the oracle's verdict.
fn step(s: &mut State, r: &mut Rng) -> Result<(), String> {
    // SAFETY (every call below): each buffer is a live Vec or local of at least the length
    // passed, NULL only with the lengths the header allows or tests; handles are plain values.
    unsafe {
        match r.below(12) {
            0 => {
                let ids: Vec<&str> = ripe::presets::ids().collect();
                let name = match r.below(4) {
                    0 => "no_such_fruit".to_string(),
                    1 => "\u{feff}granny_smith".to_string(),
                    _ => ids[r.below(ids.len())].to_string(),
                };
                let mut out = RipePreset { id: SENTINEL };
                let st = ripe_preset_load_builtin(name.as_ptr().cast(), name.len(), &mut out);
                s.log.push(format!("load_builtin({name:?}) -> {st:?}"));
                if st == RipeStatus::Ok {
                    s.presets.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            1 => {
                let (_, json) = ripe::presets::BUILTIN[r.below(ripe::presets::BUILTIN.len())];
                let mut bytes = json.as_bytes().to_vec();
                if r.below(2) == 0 {
                    bytes.truncate(r.below(bytes.len()));
                }
                if r.below(4) == 0 && !bytes.is_empty() {
                    let i = r.below(bytes.len());
                    bytes[i] = 0xff; // not UTF-8
                }
                let mut out = RipePreset { id: SENTINEL };
                let st = ripe_preset_load_json(bytes.as_ptr().cast(), bytes.len(), &mut out);
                s.log
                    .push(format!("load_json({} bytes) -> {st:?}", bytes.len()));
                if st == RipeStatus::Ok {
                    s.presets.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            2 | 3 => {
                let p = s.preset(r);
                let (seed, d, lod) = (r.next() % 4, deformity(r), r.below(5) as u32);
                let mut out = RipeMesh { id: SENTINEL };
                let st = ripe_mesh_generate(p, seed, d, lod, &mut out);
                s.log
                    .push(format!("generate({}, {seed}, {d}, {lod}) -> {st:?}", p.id));
                if st == RipeStatus::Ok {
                    s.meshes.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            4 => {
                let m = s.mesh(r);
                let mut n = SENTINEL as usize;
                let st = ripe_mesh_vertex_count(m, &mut n);
                s.log.push(format!("vertex_count({}) -> {st:?}", m.id));
                check(st, n == SENTINEL as usize)
            }
            5 | 6 => {
                let m = s.mesh(r);
                let mut n = 0;
                let _ = ripe_mesh_vertex_count(m, &mut n);
                let len = len_near(r, 3 * n);
                let mut buf = vec![f32::from_bits(0x7fc0_dead); len];
                let ptr = if len == 0 && r.below(2) == 0 {
                    std::ptr::null_mut()
                } else {
                    buf.as_mut_ptr()
                };
                let st = ripe_mesh_copy_positions(m, ptr, len);
                s.log
                    .push(format!("copy_positions({}, len {len}) -> {st:?}", m.id));
                check(st, buf.iter().all(|x| x.to_bits() == 0x7fc0_dead))
            }
            7 => {
                let m = s.mesh(r);
                let mut n = 0;
                let _ = ripe_mesh_index_count(m, &mut n);
                let len = len_near(r, n);
                let mut buf = vec![0xbeefu16; len];
                let st = ripe_mesh_copy_indices_u16(m, buf.as_mut_ptr(), len);
                s.log
                    .push(format!("copy_indices_u16({}, len {len}) -> {st:?}", m.id));
                check(st, buf.iter().all(|&x| x == 0xbeef))
            }
            8 => {
                let p = s.preset(r);
                let mut needed = SENTINEL as usize;
                let st = ripe_preset_id(p, std::ptr::null_mut(), 0, &mut needed);
                s.log.push(format!("preset_id({}, count) -> {st:?}", p.id));
                check(st, needed == SENTINEL as usize)?;
                if st == RipeStatus::Ok {
                    let len = len_near(r, needed);
                    let mut buf = vec![0x55u8; len.max(1)];
                    let mut written = SENTINEL as usize;
                    let st = ripe_preset_id(p, buf.as_mut_ptr().cast(), len, &mut written);
                    s.log
                        .push(format!("preset_id({}, len {len}) -> {st:?}", p.id));
                    check(st, written == SENTINEL as usize)?;
                }
                Ok(())
            }
            9 => {
                let p = s.preset(r);
                let mut count = 0xdead_u32;
                let st = ripe_preset_lod_count(p, &mut count);
                s.log.push(format!("lod_count({}) -> {st:?}", p.id));
                check(st, count == 0xdead)
            }
            10 => {
                let m = s.mesh(r);
                let st = ripe_mesh_free(m);
                s.log.push(format!("mesh_free({}) -> {st:?}", m.id));
                check(st, true)
            }
            _ => {
                let p = s.preset(r);
                let st = ripe_preset_free(p);
                s.log.push(format!("preset_free({}) -> {st:?}", p.id));
                check(st, true)
            }
        }
    }
}

fn env_or(key: &str, default: u64) -> u64 {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

#[test]
fn fuzz_call_sequences_for_a_time_budget() {
    let secs = env_or("RIPE_FUZZ_SECS", 3);
    let seed = env_or("RIPE_FUZZ_SEED", 1);
    let start = Instant::now();
    let mut r = Rng(seed);
    let mut calls = 0u64;
    let mut sequences = 0u64;
    while start.elapsed() < Duration::from_secs(secs) {
        // Sequences of up to 40 calls, each on a fresh pool (whatever is live is freed after).
        let mut s = State {
            presets: Vec::new(),
            meshes: Vec::new(),
            log: Vec::new(),
        };
        for _ in 0..1 + r.below(40) {
            if let Err(why) = step(&mut s, &mut r) {
                panic!(
                    "seed {seed}, sequence {sequences}, call {}: {why}\ncalls:\n{}",
                    s.log.len(),
                    s.log.join("\n")
                );
            }
            calls += 1;
        }
        for m in s.meshes {
            let _ = ripe_mesh_free(m);
        }
        for p in s.presets {
            let _ = ripe_preset_free(p);
        }
        sequences += 1;
    }
    eprintln!("fuzz_call_sequences: seed {seed}, {calls} calls in {sequences} sequences, {secs} s");
    assert!(calls > 0);
}

// Regression sequences found by the loop above, each with its literal calls. (None has failed
// on this code so far.)
