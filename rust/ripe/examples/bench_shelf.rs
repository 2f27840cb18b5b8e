//! Shelf benchmark: live ageing of a whole shelf inside a VR frame (issue 14).
//!
//! `cargo run --release -p ripe --example bench_shelf [-- --seconds S --live-items N --bakes B --threads T --bruise-every E --hybrid-only]`
//!
//! 200 banana items at 512², 10 days shown in `S` seconds (default 120) at 72 Hz, one bruise
//! every `E` seconds (default 12) on a random item at a random place (`--hybrid-only` skips the
//! all-live peer, for a quick look at the hybrid side). Two modes in one run:
//!
//! * **hybrid** (baked base, live events): a [`Shelf`] with `T` worker threads (default 2); the
//!   items' scheduled ageing is their bake (evaluated by a shader: no CPU here), `B` distinct
//!   bakes (default 8) shared round-robin by the 200 items. Each frame the main thread calls
//!   `advance(t)`, `seed` when a bruise is due, `collect(64 KiB)` and copies every collected
//!   tile into a staging buffer (the upload). The loop is paced at 72 Hz (the main thread sleeps
//!   until the next frame, the workers run meanwhile).
//! * **all-live** (today's mode): `N` live managers (default 50) step every frame and the dirty
//!   rectangle of each is copied out (the upload); not paced. Per-frame times and bytes are
//!   scaled by `200 / N` to stand for 200 items (items are independent; memory keeps `N` small).
//!
//! Timers: "main" surrounds everything the main thread does in a frame (the calls above and the
//! copies), not the sleep; "worker" is the workers' busy time (stepping, compositing, copying
//! tiles out) per frame; "bytes" what the upload copied; "bruise → visible" the frames from the
//! `seed` call to the first collected tile of that item at or after the bruise's time (0 = the
//! same frame's collect), with how many collects ran a late seed's pass on the main thread
//! (`Shelf::helped`: no worker had started it by the next frame). Prints the machine's load
//! average before and after, and the main thread's on-CPU share.

#[path = "../tests/support/ageing_fixtures.rs"]
mod fixtures;

use std::sync::Arc;
use std::time::{Duration, Instant};

use ripe::stages::ageing::{Bake, Manager, Prepared, Shelf, ShelfTile};
use ripe::stages::rng::{self, RngCore, unit_f32};

const ITEMS: usize = 200;
const SIZE: u32 = 512;
const HZ: f64 = 72.0;
const UPLOAD_BUDGET: usize = 64 * 1024;

fn arg(args: &[String], name: &str, default: f64) -> f64 {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// Nanoseconds this thread has spent on a CPU (`clock_gettime(CLOCK_THREAD_CPUTIME_ID)` or the
/// platform's equivalent, through the `cpu-time` crate, as `bench_shape` and `bench_surface`
/// read it), to show how much of a wall-clock time went to other processes on a shared machine;
/// `None` where the platform has no such clock. (`/proc/thread-self/schedstat`, read before, lags
/// the running thread by up to a scheduler tick and read 0 for short stages.)
fn cpu_ns() -> Option<u64> {
    cpu_time::ThreadTime::try_now()
        .ok()
        .map(|t| u64::try_from(t.as_duration().as_nanos()).unwrap_or(u64::MAX))
}

struct Stats(Vec<f64>);

impl Stats {
    fn line(&self, unit: &str, scale: f64) -> String {
        let mut v = self.0.clone();
        v.sort_by(f64::total_cmp);
        if v.is_empty() {
            return "n/a".into();
        }
        let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize] * scale;
        let mean = v.iter().sum::<f64>() / v.len() as f64 * scale;
        format!(
            "mean {mean:.3} {unit}, p50 {:.3}, p99 {:.3}, max {:.3}",
            q(0.5),
            q(0.99),
            q(1.0)
        )
    }
}

/// The bruise schedule: (frame, item, u, v, radius m), the same for both modes.
fn bruises(frames: usize, every_s: f64) -> Vec<(usize, usize, f32, f32, f32)> {
    let mut r = rng::stream(14, "bench.bruise", 0);
    let every = ((every_s * HZ).round() as usize).max(1);
    (1..)
        .map(|k| k * every)
        .take_while(|&f| f < frames)
        .map(|f| {
            let item = (r.next_u32() as usize) % ITEMS;
            let u = unit_f32(&mut r);
            let v = 0.15 + 0.7 * unit_f32(&mut r);
            let radius = 0.004 + 0.006 * unit_f32(&mut r);
            (f, item, u, v, radius)
        })
        .collect()
}

fn main() -> ripe::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let seconds = arg(&args, "--seconds", 120.0);
    let live_items = (arg(&args, "--live-items", 50.0) as usize).clamp(1, ITEMS);
    let n_bakes = (arg(&args, "--bakes", 8.0) as usize).clamp(1, ITEMS);
    let threads = (arg(&args, "--threads", 2.0) as usize).clamp(1, 16);
    let bruise_every = arg(&args, "--bruise-every", 12.0).max(1.0 / HZ);
    let hybrid_only = args.iter().any(|a| a == "--hybrid-only");
    let frames = (seconds * HZ).round() as usize;
    let spec = fixtures::spec(fixtures::BANANA);
    let days = f64::from(spec.end_days - spec.start_days);
    let dt = days / frames as f64;
    let schedule = bruises(frames, bruise_every);
    println!(
        "shelf: {ITEMS} items at {SIZE}², {days} days in {seconds} s at {HZ} Hz ({frames} frames), \
         {} bruises (one every {bruise_every} s); load average before: {}",
        schedule.len(),
        loadavg()
    );
    let prep = Prepared::new(
        &spec,
        &fixtures::banana_metric(SIZE),
        &ripe::Limits::default(),
    )?;

    // ---- hybrid ----
    let t0 = Instant::now();
    let distinct: Vec<Arc<Bake>> = (0..n_bakes)
        .map(|s| Bake::from_prepared(&prep, 100 + s as u64).map(Arc::new))
        .collect::<ripe::Result<_>>()?;
    println!(
        "hybrid: {n_bakes} bakes in {:.1} s (before the run, not timed below), {threads} worker threads, upload budget {} KiB/frame",
        t0.elapsed().as_secs_f64(),
        UPLOAD_BUDGET / 1024
    );
    let bakes: Vec<Arc<Bake>> = (0..ITEMS)
        .map(|i| Arc::clone(&distinct[i % n_bakes]))
        .collect();
    let mut shelf = Shelf::new(bakes, threads)?;
    let mut out: Vec<ShelfTile> = Vec::with_capacity(64);
    let mut staging = vec![0u8; UPLOAD_BUDGET];
    let mut staging_h = vec![0u16; UPLOAD_BUDGET / 2];
    let (mut main_ms, mut worker_ms, mut bytes) = (Vec::new(), Vec::new(), Vec::new());
    let mut main_cpu_ms = Vec::new();
    let mut pending: Vec<(usize, usize, u32)> = Vec::new(); // (item, frame, events on it)
    let mut seeded = vec![0u32; ITEMS];
    let mut latency = Vec::new();
    let mut off_chart = 0;
    let mut next = 0;
    // What one schedstat read adds to an on-CPU difference (subtracted below).
    let read_cost = {
        let mut v: Vec<u64> = (0..201)
            .filter_map(|_| Some(cpu_ns()?.wrapping_neg().wrapping_add(cpu_ns()?)))
            .collect();
        v.sort_unstable();
        v.get(v.len() / 2).copied().unwrap_or(0)
    };
    let mut worker_before = shelf.worker_ns();
    let cpu_before = cpu_ns();
    let start = Instant::now();
    let frame_len = Duration::from_secs_f64(1.0 / HZ);
    let mut late_frames = 0usize;
    for f in 0..frames {
        let deadline = start + frame_len * f as u32;
        let now = Instant::now();
        if now < deadline {
            std::thread::sleep(deadline - now);
        } else if now > deadline + frame_len {
            late_frames += 1;
        }
        let t = (f64::from(spec.start_days) + (f + 1) as f64 * dt) as f32;
        let c = cpu_ns();
        let a = Instant::now();
        shelf.advance(t)?;
        while next < schedule.len() && schedule[next].0 == f {
            let (_, item, u, v, r) = schedule[next];
            next += 1;
            match shelf.seed(item, "bruise", u, v, r) {
                // A point off the atlas's charts (between them): no bruise, in both modes.
                Err(ripe::Error::Argument { .. }) => {
                    off_chart += 1;
                    continue;
                }
                other => other?,
            }
            seeded[item] += 1;
            pending.push((item, f, seeded[item]));
        }
        out.clear();
        let (mut b, mut bh) = (0, 0);
        shelf.collect(UPLOAD_BUDGET, &mut out)?;
        for tile in &out {
            // The upload: albedo and height into staging buffers.
            staging[b..b + tile.albedo.len()].copy_from_slice(&tile.albedo);
            staging_h[bh..bh + tile.height.len()].copy_from_slice(&tile.height);
            b += tile.albedo.len();
            bh += tile.height.len();
        }
        let b = b + 2 * bh;
        pending.retain(|&(item, sf, n)| {
            let seen = out.iter().any(|x| x.item as usize == item && x.events >= n);
            if seen {
                latency.push((f - sf) as f64);
            }
            !seen
        });
        main_ms.push(a.elapsed().as_secs_f64() * 1e3);
        if let (Some(c0), Some(c1)) = (c, cpu_ns()) {
            main_cpu_ms.push(c1.saturating_sub(c0 + read_cost) as f64 / 1e6);
        }
        let w = shelf.worker_ns();
        worker_ms.push((w - worker_before) as f64 / 1e6);
        worker_before = w;
        bytes.push(b as f64);
    }
    let wall = start.elapsed().as_secs_f64();
    let cpu = match (cpu_before, cpu_ns()) {
        (Some(a), Some(b)) => format!("{:.1} ms", (b - a) as f64 / 1e6),
        _ => "?".into(),
    };
    println!(
        "hybrid ({wall:.1} s wall, {late_frames} frames started over a frame late, main thread on-CPU {cpu} in all):"
    );
    let mean_hybrid = main_ms.iter().sum::<f64>() / main_ms.len() as f64;
    println!(
        "  main thread per frame:  {}",
        Stats(main_ms).line("ms", 1.0)
    );
    println!(
        "  on-CPU (indicative):   {} (schedstat is tick-granular; one read's {:.3} ms taken off)",
        Stats(main_cpu_ms).line("ms", 1.0),
        read_cost as f64 / 1e6
    );
    println!(
        "  worker time per frame:  {}",
        Stats(worker_ms).line("ms", 1.0)
    );
    println!("  bytes uploaded / frame: {}", Stats(bytes).line("B", 1.0));
    let mut histogram = std::collections::BTreeMap::new();
    for &l in &latency {
        *histogram.entry(l as u64).or_insert(0usize) += 1;
    }
    let histogram: Vec<String> = histogram.iter().map(|(k, n)| format!("{k}: {n}")).collect();
    println!(
        "  bruise → visible:       {} (frames; {} bruises ({off_chart} off the charts, skipped), {} never seen; bruises by frames {{{}}}; {} late seeds run by collect on the main thread)",
        Stats(latency.clone()).line("frames", 1.0),
        schedule.len(),
        schedule.len() - off_chart - latency.len(),
        histogram.join(", "),
        shelf.helped()
    );
    drop(shelf);
    if hybrid_only {
        println!("load average after: {}", loadavg());
        return Ok(());
    }

    // ---- all-live (today's mode) ----
    let scale = ITEMS as f64 / live_items as f64;
    let mut managers: Vec<Manager> = (0..live_items)
        .map(|i| Manager::from_prepared(&prep, 100 + (i % n_bakes) as u64))
        .collect::<ripe::Result<_>>()?;
    for m in &mut managers {
        m.take_dirty();
    }
    let mut staging = vec![0u8; (SIZE * SIZE * 4) as usize];
    let mut staging_h = vec![0u16; (SIZE * SIZE) as usize];
    let (mut main_ms, mut bytes) = (Vec::new(), Vec::new());
    let mut next = 0;
    let start = Instant::now();
    let s = SIZE as usize;
    for f in 0..frames {
        let a = Instant::now();
        let mut b = 0usize;
        while next < schedule.len() && schedule[next].0 == f {
            let (_, item, u, v, r) = schedule[next];
            match managers[item % live_items].seed_particles("bruise", u, v, r) {
                Err(ripe::Error::Argument { .. }) => {}
                other => other?,
            }
            next += 1;
        }
        for m in &mut managers {
            m.step(dt as f32)?;
            if let Some(r) = m.take_dirty() {
                // The upload of the dirty rectangle: albedo rows, then height rows.
                let (x0, y0, w, h) = (r.x as usize, r.y as usize, r.w as usize, r.h as usize);
                for (r, y) in (y0..y0 + h).enumerate() {
                    let i = y * s + x0;
                    staging[r * w * 4..(r + 1) * w * 4]
                        .copy_from_slice(&m.albedo()[i * 4..(i + w) * 4]);
                    staging_h[r * w..(r + 1) * w].copy_from_slice(&m.height()[i..i + w]);
                }
                b += w * h * 6;
            }
        }
        main_ms.push(a.elapsed().as_secs_f64() * 1e3);
        bytes.push(b as f64);
    }
    println!(
        "all-live ({live_items} managers measured, per-frame numbers ×{scale:.0} for {ITEMS}; {:.1} s wall, not paced):",
        start.elapsed().as_secs_f64()
    );
    let mean_live = main_ms.iter().sum::<f64>() / main_ms.len() as f64 * scale;
    println!(
        "  main thread per frame:  {}",
        Stats(main_ms).line("ms", scale)
    );
    println!("  worker time per frame:  none (everything on the main thread)");
    println!(
        "  bytes uploaded / frame: {}",
        Stats(bytes).line("B", scale)
    );
    println!("  bruise → visible:       0 frames (seeded and composited in the same call)");
    println!(
        "main thread, all-live mean / hybrid mean: {:.0}×; load average after: {}",
        mean_live / mean_hybrid.max(1e-9),
        loadavg()
    );
    Ok(())
}
