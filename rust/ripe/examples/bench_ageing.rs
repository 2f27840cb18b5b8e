//! Ageing benchmark: banana ripening at 512² and 1024², single thread.
//!
//! `cargo run --release -p ripe --example bench_ageing [-- --png DIR]`
//!
//! Prints medians of: a live step per simulation step (simulation + blend of the touched
//! texels), the blend of the changed region, a full bake of the run, a composite from the bake
//! at a random t, and the peer: a naive full-texture blend of four RGBA8 layers. Then what a
//! shelf of 200 items costs per frame in each mode. `--png DIR` writes the banana at a few days.
//!
//! Measured against issue 12's budget (within 1.5× of 2026-12-15: live step 0.53 ms, bake
//! 41 ms, composite from the bake 1.06 ms at 512², banana) on 2026-12-24 at main 1265218 against
//! 39c699c (the last commit of 2026-12-15), each built in its own target, alternated old, new ×
//! 3 in one script at 512² (`RIPE_BENCH_SIZES=512`) on the 2-core machine, two series (load
//! 5–6, then 4–5). On-CPU means per run, median of each series' 3 (39c699c reads the thread's
//! CPU time from `/proc/thread-self/schedstat`, main through `cpu-time`):
//!
//! | 512² banana | 39c699c | 1265218 | ratio |
//! |---|---|---|---|
//! | live step | 3.27, 2.85 ms | 5.22, 3.99 ms | 1.60, 1.40 |
//! | full bake | 153.8, 150.1 ms | 227.2, 223.7 ms | 1.48, 1.49 |
//! | composite from bake | 2.39, 1.64 ms | 1.77, 1.97 ms | 0.74, 1.20 |
//!
//! At that load every figure is 3–6× the quiet machine's of 2026-12-15, so the ratios are the
//! reading, and the bake stands at the budget's edge. Instructions (callgrind,
//! `examples/profile_bake`, one bake of this banana at 512², `Bake::from_prepared` inclusive):
//! 466.9 M at 39c699c, 538.8 M at 1265218 (1.15×; the whole process with the preparation
//! 735.4 M → 844.5 M), so most of the bake's CPU ratio is time per instruction (memory), not
//! work; 1265218's fronts with the old 4-texel exact start: 542.5 M, so the shorter start costs
//! nothing.
//!
//! The live step by instructions (callgrind `--toggle-collect='*Manager::step*'`, the 200 steps
//! of this run at 512², same binary arguments, main 3e00d8b against 39c699c): 7.41 M → 10.04 M
//! a step (1.35×, inside the budget; the 1.40–1.60 by CPU is time per instruction under load).
//! The simulation (`Group::run_phase`, `end_step`) 2.32 → 2.70 M (1.16×); the blend of the
//! touched texels 5.09 → 7.34 M (1.44×) = 1.19× more texels touched (23.5 k → 27.9 k a step,
//! the simulation's own output) × 1.21× instructions a texel (217 → 262). Of the 45 more a
//! texel, the per-chart dirty bounds take 11 (measured: one shared bound instead runs 9.73 M a
//! step, so they cost 3 % of the step); the rest is the blend's smoothness channel and base relief.

#[path = "../tests/support/ageing_fixtures.rs"]
mod fixtures;

use std::time::{Duration, Instant};

use ripe::stages::ageing::{Bake, Manager, Prepared, Rect};
use ripe::stages::rng::{self, RngCore, unit_f32};

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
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

/// Mean CPU milliseconds per repetition between two readings, as text.
fn cpu_note(before: Option<u64>, after: Option<u64>, reps: usize) -> String {
    match (before, after) {
        (Some(a), Some(b)) => format!(", on-CPU mean {:.3} ms", (b - a) as f64 / 1e6 / reps as f64),
        _ => String::new(),
    }
}

/// The peer: every texel blends four full RGBA8 layers over the base, alpha from each layer.
fn naive_blend(base: &[u8], layers: &[Vec<u8>], out: &mut [u8]) {
    for i in 0..base.len() / 4 {
        let mut c = [
            f32::from(base[i * 4]),
            f32::from(base[i * 4 + 1]),
            f32::from(base[i * 4 + 2]),
        ];
        for l in layers {
            let a = f32::from(l[i * 4 + 3]) / 255.0;
            for (ch, c) in c.iter_mut().enumerate() {
                *c += (f32::from(l[i * 4 + ch]) - *c) * a;
            }
        }
        for ch in 0..3 {
            out[i * 4 + ch] = (c[ch] + 0.5) as u8;
        }
        out[i * 4 + 3] = 255;
    }
}

fn write_png(dir: &str, name: &str, size: u32, rgba: &[u8]) {
    let path = format!("{dir}/{name}.png");
    match image::RgbaImage::from_raw(size, size, rgba.to_vec()) {
        Some(img) => {
            if let Err(e) = img.save(&path) {
                eprintln!("{path}: {e}");
            }
        }
        None => eprintln!("{path}: buffer size mismatch"),
    }
}

fn main() -> ripe::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let png_dir = args
        .iter()
        .position(|a| a == "--png")
        .and_then(|i| args.get(i + 1).cloned());
    let spec = fixtures::spec(fixtures::BANANA);
    println!(
        "banana ripening: {} p-systems, {}–{} days, step {} days ({} steps); single thread",
        spec.psystems.len(),
        spec.start_days,
        spec.end_days,
        spec.time_step_days,
        ((spec.end_days - spec.start_days) / spec.time_step_days).round()
    );
    let mut live_step_512 = Duration::ZERO;
    let mut composite_512 = Duration::ZERO;
    let mut dirty_512 = Duration::ZERO;
    // `RIPE_BENCH_SIZES=512` limits the sizes (for profiling).
    let sizes: Vec<u32> = std::env::var("RIPE_BENCH_SIZES")
        .ok()
        .map(|v| v.split(',').filter_map(|x| x.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![512, 1024]);
    for size in sizes {
        let n = (size * size) as usize;
        let t0 = Instant::now();
        let prep = Prepared::new(
            &spec,
            &fixtures::banana_metric(size),
            &ripe::Limits::default(),
        )?;
        let prep_time = t0.elapsed();

        // Live: one simulation step per call.
        let mut m = Manager::from_prepared(&prep, 1)?;
        m.take_dirty();
        let mut steps = Vec::new();
        let cpu0 = cpu_ns();
        let mut rects: Vec<(f32, Rect)> = Vec::new();
        while m.sim_time() < m.end_time() {
            let t = Instant::now();
            m.step(m.time_step())?;
            steps.push(t.elapsed());
            if let Some(r) = m.take_dirty() {
                rects.push((m.sim_time(), r));
            }
        }
        let step_cpu = cpu_note(cpu0, cpu_ns(), steps.len());
        let step_med = median(steps.clone());
        let step_max = steps.iter().max().copied().unwrap_or_default();
        let mean_area: f64 = rects
            .iter()
            .map(|(_, r)| f64::from(r.w) * f64::from(r.h))
            .sum::<f64>()
            / rects.len().max(1) as f64;

        // Full bake.
        let reps = if size == 512 { 7 } else { 3 };
        let mut bakes = Vec::new();
        let mut bake = None;
        let cpu0 = cpu_ns();
        for _ in 0..reps {
            let t = Instant::now();
            let b = Bake::from_prepared(&prep, 1)?;
            bakes.push(t.elapsed());
            bake = Some(b);
        }
        let Some(bake) = bake else {
            unreachable!("reps > 0")
        };
        let bake_med = median(bakes);
        let bake_cpu = cpu_note(cpu0, cpu_ns(), reps);

        // Composite from the bake at random t.
        let mut al = vec![0u8; n * 4];
        let mut h = vec![0u16; n];
        let mut r = rng::stream(9, "bench.t", 0);
        let mut comps = Vec::new();
        let cpu0 = cpu_ns();
        for _ in 0..41 {
            let t = bake.start_time() + unit_f32(&mut r) * (bake.end_time() - bake.start_time());
            let s = Instant::now();
            bake.composite(t, &mut al, &mut h)?;
            comps.push(s.elapsed());
        }
        let comp_med = median(comps);
        let comp_cpu = cpu_note(cpu0, cpu_ns(), 41);

        // Composite of the changed region (each live step's dirty rect) from the bake.
        let mut parts = Vec::new();
        for &(t, rect) in &rects {
            let s = Instant::now();
            bake.composite_rect(t, rect, &mut al, &mut h)?;
            parts.push(s.elapsed());
        }
        let part_med = median(parts);

        // Peer: naive four-layer full blend.
        let layers: Vec<Vec<u8>> = (0..4)
            .map(|k| {
                let mut l = vec![0u8; n * 4];
                let mut r = rng::stream(k, "bench.layer", 0);
                for p in l.chunks_exact_mut(4) {
                    let x = r.next_u32();
                    p.copy_from_slice(&x.to_le_bytes());
                }
                l
            })
            .collect();
        let mut out = vec![0u8; n * 4];
        let mut naive = Vec::new();
        let cpu0 = cpu_ns();
        for _ in 0..11 {
            let s = Instant::now();
            naive_blend(bake.base_albedo(), &layers, &mut out);
            naive.push(s.elapsed());
        }
        let naive_med = median(naive);
        let naive_cpu = cpu_note(cpu0, cpu_ns(), 11);
        std::hint::black_box(&out);

        println!(
            "\n{size}²  (prepare: grid, metric, base texture {:.1} ms)",
            ms(prep_time)
        );
        println!(
            "  live step per simulation step   median {:.3} ms  (max {:.3} ms, {} steps{step_cpu})",
            ms(step_med),
            ms(step_max),
            steps.len()
        );
        println!(
            "  composite of the changed region median {:.3} ms  (mean dirty rect {:.0} texels = {:.1}% of the texture)",
            ms(part_med),
            mean_area,
            100.0 * mean_area / n as f64
        );
        println!(
            "  full bake of the run            median {:.2} ms  ({reps} runs{bake_cpu})",
            ms(bake_med)
        );
        println!(
            "  composite from bake, random t   median {:.3} ms  (41 times{comp_cpu})",
            ms(comp_med)
        );
        println!(
            "  peer: naive 4-layer full blend  median {:.3} ms  (11 times{naive_cpu})",
            ms(naive_med)
        );
        if size == 512 {
            live_step_512 = step_med;
            composite_512 = comp_med;
            dirty_512 = part_med;
        }
        if let Some(dir) = &png_dir {
            for day in [0.0f32, 3.0, 5.0, 7.0, 10.0] {
                bake.composite(day, &mut al, &mut h)?;
                write_png(dir, &format!("banana_{size}_day{day}"), size, &al);
            }
        }
    }

    // A shelf of 200 items at 512², a 10-day run shown over 2 minutes at 72 frames per second.
    let items = 200.0;
    let days_per_frame = 10.0 / (120.0 * 72.0);
    let steps_per_frame = days_per_frame / f64::from(spec.time_step_days);
    println!(
        "\nshelf of 200 items at 512², 10 days in 2 minutes at 72 Hz ({steps_per_frame:.3} simulation steps per frame):"
    );
    println!(
        "  live:  {:.2} ms per frame on average (all 200 stepping in one frame: {:.1} ms)",
        items * steps_per_frame * ms(live_step_512),
        items * ms(live_step_512)
    );
    println!(
        "  baked, CPU partial updates: {:.2} ms per frame on average",
        items * steps_per_frame * ms(dirty_512)
    );
    println!(
        "  baked, CPU full composite when the shown step changes: {:.2} ms per frame on average",
        items * steps_per_frame * ms(composite_512)
    );
    println!(
        "  baked, shader over the arrival maps and ramps: 0 ms CPU per frame (one uniform: t)"
    );
    Ok(())
}
