//! # C ABI call-sequence fuzzing on stable: a seeded loop with a time budget
//!
//! Random sequences of preset, mesh, ageing (live managers, shared preps) and bake calls over a
//! small pool of handles that are live, freed, zero or made up (a handle of one kind passed as
//! another too); managers and bakes of one item (`ripe_ageing_new_for_item`,
//! `ripe_bake_new_for_item`) from a prep and a mesh that match, are of other species, are a
//! coarser LOD, or are null or stale, bakes cancelled part-way; buffers that are right, one short, empty or NULL; seeds, deformities (NaN,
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
use crate::ageing::*;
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

#[derive(Default)]
struct State {
    presets: Vec<RipePreset>,
    meshes: Vec<RipeMesh>,
    preps: Vec<RipeAgeingPrep>,
    ageings: Vec<RipeAgeing>,
    bakes: Vec<RipeBake>,
    /// Preps made once for the whole run (making one costs a base-shape generation): in `preps`
    /// of every sequence, never freed by one.
    warm: Vec<RipeAgeingPrep>,
    /// Meshes made once for the whole run, never freed by a sequence: LOD 0 of each warm prep's
    /// preset (in its order), then a LOD 1 of the first.
    warm_meshes: Vec<RipeMesh>,
    log: Vec<String>,
}

/// A live handle of the pool, zero, made up, or another kind's id (`other`).
fn pick(r: &mut Rng, pool: &[u64], other: &[u64]) -> u64 {
    match r.below(7) {
        0 => 0,
        1 => r.next(),
        2 if !other.is_empty() => other[r.below(other.len())],
        _ if !pool.is_empty() => pool[r.below(pool.len())],
        _ => 0,
    }
}

/// A time or step in days: ordinary, negative, huge, NaN or infinite.
fn days(r: &mut Rng) -> f32 {
    match r.below(8) {
        0 => f32::NAN,
        1 => -1.5,
        2 => f32::INFINITY,
        3 => 1.0e30,
        _ => (r.below(2000) as f32) / 100.0,
    }
}

/// A texture size: valid small ones mostly, below the minimum, zero or huge.
fn tex_size(r: &mut Rng) -> u32 {
    match r.below(8) {
        0 => 0,
        1 => 7,
        2 => u32::MAX,
        3 => 1 << 20,
        _ => 8 << r.below(2),
    }
}

unsafe extern "C" fn cancel_sometimes(user_data: *mut libc::c_void, done: u32, _total: u32) -> u8 {
    // `user_data` carries the step at which to cancel, by value.
    u8::from(u64::from(done) < user_data as u64)
}

impl State {
    fn prep(&self, r: &mut Rng) -> RipeAgeingPrep {
        let other: Vec<u64> = self.bakes.iter().map(|h| h.id).collect();
        let pool: Vec<u64> = self.preps.iter().map(|h| h.id).collect();
        RipeAgeingPrep {
            id: pick(r, &pool, &other),
        }
    }
    fn ageing(&self, r: &mut Rng) -> RipeAgeing {
        let other: Vec<u64> = self.meshes.iter().map(|h| h.id).collect();
        let pool: Vec<u64> = self.ageings.iter().map(|h| h.id).collect();
        RipeAgeing {
            id: pick(r, &pool, &other),
        }
    }
    fn bake(&self, r: &mut Rng) -> RipeBake {
        let other: Vec<u64> = self.ageings.iter().map(|h| h.id).collect();
        let pool: Vec<u64> = self.bakes.iter().map(|h| h.id).collect();
        RipeBake {
            id: pick(r, &pool, &other),
        }
    }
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
    match r.below(8) {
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
        match r.below(28) {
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
            12 => {
                let p = s.preset(r);
                let size = tex_size(r);
                let mut out = RipeAgeingPrep { id: SENTINEL };
                let st = ripe_ageing_prep_new(p, size, &mut out);
                s.log.push(format!("prep_new({}, {size}) -> {st:?}", p.id));
                if st == RipeStatus::Ok {
                    s.preps.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            13 | 14 => {
                let prep = s.prep(r);
                let seed = r.next() % 4;
                let mut out = RipeAgeing { id: SENTINEL };
                let st = ripe_ageing_new_from_prep(prep, seed, &mut out);
                s.log.push(format!(
                    "ageing_new_from_prep({}, {seed}) -> {st:?}",
                    prep.id
                ));
                if st == RipeStatus::Ok {
                    s.ageings.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            15 => {
                let a = s.ageing(r);
                let dt = days(r);
                let st = if r.below(2) == 0 {
                    ripe_ageing_step(a, dt)
                } else {
                    ripe_ageing_seek(a, dt)
                };
                s.log.push(format!("step/seek({}, {dt}) -> {st:?}", a.id));
                check(st, true)
            }
            16 | 17 => {
                let a = s.ageing(r);
                let mut info = RipeAgeingInfo::default();
                let _ = ripe_ageing_info(a, &mut info);
                let size = info.size as usize;
                let rect = if r.below(4) == 0 {
                    RipeRect {
                        x: r.below(20) as u32,
                        y: r.below(20) as u32,
                        w: r.below(20) as u32,
                        h: r.below(20) as u32,
                    }
                } else {
                    let (x, y) = (r.below(size.max(1)), r.below(size.max(1)));
                    let (w, h) = (
                        1 + r.below((size - x).max(1)),
                        1 + r.below((size - y).max(1)),
                    );
                    RipeRect {
                        x: x as u32,
                        y: y as u32,
                        w: w as u32,
                        h: h as u32,
                    }
                };
                let rp = if r.below(2) == 0 {
                    std::ptr::null()
                } else {
                    &raw const rect
                };
                let texels = if rp.is_null() {
                    size * size
                } else {
                    (rect.w * rect.h) as usize
                };
                let len = len_near(r, 4 * texels);
                let mut buf = vec![0xa5u8; len];
                let st = ripe_ageing_copy_albedo(a, rp, buf.as_mut_ptr(), len);
                s.log.push(format!(
                    "copy_albedo({}, rect {:?}, len {len}) -> {st:?}",
                    a.id,
                    (!rp.is_null()).then_some(rect)
                ));
                check(st, buf.iter().all(|&x| x == 0xa5))
            }
            18 => {
                let a = s.ageing(r);
                let name = ["bruise", "no_such_psystem", ""][r.below(3)];
                let (u, v, rad) = (days(r) / 20.0, days(r) / 20.0, days(r) / 100.0);
                let st = ripe_ageing_seed(a, name.as_ptr().cast(), name.len(), u, v, rad);
                s.log.push(format!(
                    "seed({}, {name:?}, {u}, {v}, {rad}) -> {st:?}",
                    a.id
                ));
                check(st, true)
            }
            19 => {
                let prep = s.prep(r);
                let seed = r.next() % 4;
                let mut out = RipeBake { id: SENTINEL };
                let st = if r.below(2) == 0 {
                    ripe_bake_new_from_prep(prep, seed, &mut out)
                } else {
                    let at = r.below(40);
                    ripe_bake_new_from_prep_with_progress(
                        prep,
                        seed,
                        Some(cancel_sometimes),
                        at as *mut libc::c_void,
                        &mut out,
                    )
                };
                s.log
                    .push(format!("bake_new_from_prep({}, {seed}) -> {st:?}", prep.id));
                if st == RipeStatus::Ok {
                    s.bakes.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            20 => {
                let a = s.ageing(r);
                let mut out = RipeBake { id: SENTINEL };
                let st = ripe_bake_from_ageing(a, &mut out);
                s.log.push(format!("bake_from_ageing({}) -> {st:?}", a.id));
                if st == RipeStatus::Ok {
                    s.bakes.push(out);
                }
                check(st, out.id == SENTINEL)
            }
            21 | 22 => {
                let b = s.bake(r);
                let mut info = RipeAgeingInfo::default();
                let _ = ripe_bake_info(b, &mut info);
                let n = info.size as usize * info.size as usize;
                let (la, lh) = (len_near(r, 4 * n), len_near(r, n));
                let mut alb = vec![0x5au8; la];
                let mut hei = vec![0x5a5au16; lh];
                let t = days(r);
                let st = ripe_bake_composite(
                    b,
                    t,
                    alb.as_mut_ptr(),
                    la,
                    hei.as_mut_ptr(),
                    lh,
                    std::ptr::null_mut(),
                    0,
                );
                s.log.push(format!(
                    "bake_composite({}, {t}, {la}, {lh}) -> {st:?}",
                    b.id
                ));
                check(
                    st,
                    alb.iter().all(|&x| x == 0x5a) && hei.iter().all(|&x| x == 0x5a5a),
                )
            }
            23 => {
                let b = s.bake(r);
                let mut info = RipeAgeingInfo::default();
                let _ = ripe_bake_info(b, &mut info);
                let n = info.size as usize * info.size as usize;
                let k = r.below(6) as u32;
                let len = len_near(r, n);
                let mut buf = vec![0x1234u16; len];
                let st = ripe_bake_copy_arrival_u16(b, k, buf.as_mut_ptr(), len);
                s.log.push(format!(
                    "copy_arrival_u16({}, {k}, len {len}) -> {st:?}",
                    b.id
                ));
                check(st, buf.iter().all(|&x| x == 0x1234))
            }
            24 => {
                let (a, b, mut prep) = (s.ageing(r), s.bake(r), s.prep(r));
                if s.warm.contains(&prep) {
                    prep.id ^= 1 << 40; // a made-up id in its place
                }
                let sts = [
                    ripe_ageing_free(a),
                    ripe_bake_free(b),
                    ripe_ageing_prep_free(prep),
                ];
                s.log.push(format!(
                    "ageing_free({}), bake_free({}), prep_free({}) -> {sts:?}",
                    a.id, b.id, prep.id
                ));
                sts.iter().try_for_each(|&st| check(st, true))
            }
            25 | 26 => {
                // Half the time a warm prep and a warm mesh (of its species at LOD 0, of the
                // other species, or its LOD 1), else whatever the pools give (null, stale, made
                // up, another kind's).
                let (prep, mesh) = if r.below(2) == 0 && !s.warm_meshes.is_empty() {
                    let prep = s.warm[r.below(s.warm.len())];
                    (prep, s.warm_meshes[r.below(s.warm_meshes.len())])
                } else {
                    (s.prep(r), s.mesh(r))
                };
                let seed = r.next() % 4;
                if r.below(2) == 0 {
                    let mut out = RipeAgeing { id: SENTINEL };
                    let st = ripe_ageing_new_for_item(prep, mesh, seed, &mut out);
                    s.log.push(format!(
                        "ageing_new_for_item({}, {}, {seed}) -> {st:?}",
                        prep.id, mesh.id
                    ));
                    if st == RipeStatus::Ok {
                        s.ageings.push(out);
                    }
                    check(st, out.id == SENTINEL)
                } else {
                    let mut out = RipeBake { id: SENTINEL };
                    let at = r.below(40);
                    let progress = (r.below(2) == 0).then_some(cancel_sometimes as _);
                    let st = ripe_bake_new_for_item(
                        prep,
                        mesh,
                        seed,
                        progress,
                        at as *mut libc::c_void,
                        &mut out,
                    );
                    s.log.push(format!(
                        "bake_new_for_item({}, {}, {seed}, cancel at {:?}) -> {st:?}",
                        prep.id,
                        mesh.id,
                        progress.map(|_| at)
                    ));
                    if st == RipeStatus::Ok {
                        s.bakes.push(out);
                    }
                    check(st, out.id == SENTINEL)
                }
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
    let mut warm_meshes = Vec::new();
    let warm: Vec<RipeAgeingPrep> = ["banana", "orange"]
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let mut p = RipePreset::default();
            let mut prep = RipeAgeingPrep::default();
            // SAFETY: live text, writable outputs.
            unsafe {
                assert_eq!(
                    ripe_preset_load_builtin(name.as_ptr().cast(), name.len(), &mut p),
                    RipeStatus::Ok
                );
                assert_eq!(
                    ripe_ageing_prep_new(p, 8, &mut prep),
                    RipeStatus::Ok,
                    "{}",
                    last_error()
                );
                for lod in 0..=u32::from(k == 0) {
                    let mut m = RipeMesh::default();
                    assert_eq!(ripe_mesh_generate(p, 3, 1.0, lod, &mut m), RipeStatus::Ok);
                    warm_meshes.push(m);
                }
            }
            ripe_preset_free(p);
            prep
        })
        .collect();
    // LOD 0 of each prep's preset first, then the banana's LOD 1 (made second above).
    warm_meshes.swap(1, 2);
    // Calls that succeeded, by name: the run must reach the live paths, not only the refusals.
    let mut ok: std::collections::BTreeMap<String, u64> = std::collections::BTreeMap::new();
    while start.elapsed() < Duration::from_secs(secs) {
        // Sequences of up to 60 calls, each on a fresh pool (whatever is live is freed after).
        let mut s = State {
            preps: warm.clone(),
            warm: warm.clone(),
            warm_meshes: warm_meshes.clone(),
            ..State::default()
        };
        for _ in 0..1 + r.below(60) {
            if let Err(why) = step(&mut s, &mut r) {
                panic!(
                    "seed {seed}, sequence {sequences}, call {}: {why}\ncalls:\n{}",
                    s.log.len(),
                    s.log.join("\n")
                );
            }
            calls += 1;
        }
        for line in &s.log {
            if line.ends_with("-> Ok") {
                let name = line.split('(').next().unwrap_or("").to_string();
                *ok.entry(name).or_default() += 1;
            }
        }
        for m in s.meshes {
            let _ = ripe_mesh_free(m);
        }
        for p in s.presets {
            let _ = ripe_preset_free(p);
        }
        for a in s.ageings {
            let _ = ripe_ageing_free(a);
        }
        for b in s.bakes {
            let _ = ripe_bake_free(b);
        }
        for p in s.preps.into_iter().filter(|p| !warm.contains(p)) {
            let _ = ripe_ageing_prep_free(p);
        }
        sequences += 1;
    }
    eprintln!("fuzz_call_sequences: seed {seed}, {calls} calls in {sequences} sequences, {secs} s");
    eprintln!("fuzz_call_sequences: succeeded {ok:?}");
    for p in warm {
        ripe_ageing_prep_free(p);
    }
    for m in warm_meshes {
        ripe_mesh_free(m);
    }
    assert!(calls > 0);
    // With enough calls every kind of work has succeeded at least once (a short run on a loaded
    // machine may make too few calls to say).
    if calls >= 1500 {
        for name in [
            "prep_new",
            "ageing_new_from_prep",
            "copy_albedo",
            "bake_new_from_prep",
            "bake_composite",
            "generate",
            "ageing_new_for_item",
            "bake_new_for_item",
        ] {
            assert!(
                ok.contains_key(name),
                "no successful {name} in {calls} calls: {ok:?}"
            );
        }
    }
}

// Regression sequences found by the loop above, each with its literal calls. (None has failed
// on this code so far.)
