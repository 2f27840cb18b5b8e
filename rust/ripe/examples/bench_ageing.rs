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
//! 41 ms, composite from the bake 1.06 ms at 512², banana) on 2026-12-24, 07:48–08:00, with the
//! machine otherwise idle (load 0.9–1.5): 39c699c (the last commit of 2026-12-15) and main,
//! each built in its own target, alternated old, new × 5 in one script at 512²
//! (`RIPE_BENCH_SIZES=512`), two series (main at 40bf19f, then a9b4421, each against its own
//! 39c699c runs: the second series' are given after "vs"). Medians of the 5 runs' figures;
//! "mean" is the on-CPU mean a step:
//!
//! | 512² banana | 39c699c | 40bf19f | a9b4421 |
//! |---|---|---|---|
//! | live step, median of the steps | 0.94 ms | 1.57 ms (1.67×) | 1.97 ms (vs 1.07 ms: 1.84×) |
//! | live step, on-CPU mean | 1.70 ms | 1.71 ms (1.00×) | 1.93 ms (vs 2.00 ms: 0.96×) |
//! | live step, max | 5.2–13.2 ms; 7.6–9.3 ms | 4.5–5.9 ms | 5.0–6.8 ms |
//! | full bake | 97.5 ms | 125.3 ms (1.29×) | 158.2 ms (vs 116.7 ms: 1.36×) |
//! | composite from bake | 1.41 ms | 1.59 ms (1.13×) | 1.53 ms (vs 1.47 ms: 1.04×) |
//!
//! This machine ran 39c699c's figures 1.3–2.4× slower than the quiet machine of 2026-12-15, so
//! the ratios are the reading. The bake and the composite are within the budget. The live
//! step's cost over a run is the same as 39c699c's (on-CPU mean a step 0.96–1.00×; a shelf of 200
//! live items, 8.36 → 8.94 ms a frame on average, 1.07×), and its worst step is shorter, but the
//! median step is 1.7–1.8× 39c699c's: the steps now cost nearly the same each (median ≈ mean),
//! where 39c699c's median step was a light one and its mean carried heavy steps (max up to
//! 13 ms). By the median of the steps the budget is not met.
//!
//! Instructions (callgrind, same binary arguments): the live step (`--toggle-collect=
//! '*Manager::step*'`, the 200 steps of this run) 7.41 M at 39c699c; 10.04 M at 3e00d8b;
//! 9.78 M after the touched texels were blended in texel order from a bitmap (0528b79: the same
//! instructions, D1 read misses 51.7 M → 12.0 M and write misses 16.9 M → 3.6 M over the 200
//! steps, `--cache-sim=yes`) and the fronts read a neighbour's cell once (98a9fad); 10.22 M
//! with the band's seam split into two dirty bounds (632e64c); 9.21 M with a bound widened
//! once a word of texels (a9b4421): 1.24× 39c699c. The blend of the touched texels is most of
//! it: about 26 k texels a step (23.5 k at 39c699c, the simulation's own output) at about 270
//! instructions each (217). The bake (`examples/profile_bake`, `Bake::from_prepared`
//! inclusive): 466.9 M at 39c699c, 538.8 M at 1265218, 493.6 M at 98a9fad (1.06×).
//!
//! Later the same day (0d0503a, 915851c, cb14c3e, all same bytes): the live blend goes a 64-texel
//! word of the touched bitmap at a time with every layer's maps cut to the word once, ramp
//! tables are fixed-size arrays read by a saturating `u8` index, colour and smoothness blend
//! 4-wide, and p-systems with no arrival yet are left out. Callgrind: the live step 9.21 →
//! 7.93 M a step (1.07× 39c699c), the composite from the bake −9 % (588 → 535 M over its 41
//! composites), the bake unchanged (493.6 M). **By time this did not show**: 39c699c, main
//! before (c665516) and after (c39bf95) alternated × 10 at 10:53 (load 1.0–1.7): live step
//! median of the steps 1.36 / 1.80 / 1.95 ms (medians of the 10 runs), on-CPU mean a step
//! 2.34 / 1.88 / 1.87 ms. The step is bound by its scattered reads of the layers' maps, not by
//! its instructions. Against 39c699c the median step reads 1.43× in this series (1.53× by the
//! fastest run of each, 1.02 against 1.56 ms; 39c699c's own runs spread 1.02–2.20 ms), 1.67–1.84×
//! in the morning's: at the budget's edge, not clearly within it. What the same changes bought
//! elsewhere: a spawned item's ageing (manager made from the shared preparation, sought to day
//! 10, Granny Smith at 256²) 22.5 → 10.0 M instructions, 5.7–6.4 → 4.5–4.7 ms on the spawn
//! bench's workers.
//!
//! 2026-12-24, 13:23–13:24, machine otherwise idle (load 0.9–1.1): 39c699c and main (a77b40c)
//! alternated × 10 in one script, twice; this benchmark now also prints each step's on-CPU
//! median (thread CPU time a step, which a preemption does not lengthen). Live step, medians of
//! the 10 runs: 39c699c 0.99 / 0.94 ms, main 1.41 / 1.35 ms, **1.43× in both series** by the
//! clock and by the on-CPU median (fastest runs 0.88 → 1.26 and 0.83 → 1.23 ms: 1.43×, 1.48×);
//! full bake 100.2 → 128.5 ms (1.28×), composite from the bake 1.31 → 1.37 ms (1.05×), × 5. So
//! every figure of issue 12's budget is within 1.5× on the quiet machine. Why the median step
//! costs more than 39c699c's while the run costs no more: the steps of the median's region
//! (steps 60–130 of 200) blend 1.25–1.4× as many texels (step 100: 15.6 k → 19.9 k touched;
//! at the end 88 k → 95 k), because issue 12 item 1's anti-aliased rim (1.5 texels) and exact
//! start make every spot cover more texels; per touched texel the step runs fewer instructions
//! (about 284 against 316), and over the run a step costs no more (on-CPU mean 1.38–1.53 ms here;
//! 39c699c's was 1.70–2.34 ms in the series above). Measured with
//! temporary counters in `Manager::run_step`, not committed; the simulation's part is about
//! 60 % of a step's time and 31 % of its instructions (its reads of the fronts' cells and the
//! grid's edge lengths miss the cache), the blend's 40 % and 69 %.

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
        // The thread's CPU time of each step: on a shared machine a step the scheduler
        // preempts reads a whole time slice longer by the clock, not by this.
        let mut step_cpus = Vec::new();
        let cpu0 = cpu_ns();
        let mut rects: Vec<(f32, Rect)> = Vec::new();
        while m.sim_time() < m.end_time() {
            // The CPU clock's reads stay outside the wall timer.
            let c = cpu_ns();
            let t = Instant::now();
            m.step(m.time_step())?;
            steps.push(t.elapsed());
            if let (Some(c0), Some(c1)) = (c, cpu_ns()) {
                step_cpus.push(Duration::from_nanos(c1.saturating_sub(c0)));
            }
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
        if step_cpus.len() == steps.len() {
            println!(
                "  live step, on-CPU median of the steps {:.3} ms  (thread CPU time a step)",
                ms(median(step_cpus))
            );
        }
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
