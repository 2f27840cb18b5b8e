//! Benchmark of the shape back end (metaballs, marching cubes, smoothing, UVs, decimation).
//!
//! ```text
//! cargo run --release -p ripe --example bench_surface [-- --balls PATH] [--runs N]
//! ```
//!
//! 1. **Blender peer**: 5,000 balls on a sphere, the grid 128 cells across, same kernel
//!    `s·(1 − r²/R²)³` and threshold as Blender's defaults (stiffness 2, threshold 0.6). The balls
//!    are written to `PATH` (default `target/bench/balls.txt`) for
//!    `samples/bench/blender_metaballs.py`. Prints the median of field + polygonize (both sides
//!    of the shell, as Blender does) and the triangle count.
//! 2. **Apple**: an apple-sized mesh-a (UV sphere 80 mm across, edges ≈ 3 mm, ≈ 3.5k balls)
//!    through every stage of `build_surface` (solid field, marching cubes, Taubin, UVs) and a LOD chain (a quarter, a sixteenth, 500
//!    triangles): CPU-time medians per stage, and the wall-time median of the whole.
//!
//! Single thread, `N` runs (default 15): wall-time medians, CPU-time means.

use std::time::{Duration, Instant};

use glam::Vec3;
use ripe::Limits;
use ripe::stages::shape::surface::synthetic::ellipsoid;
use ripe::stages::shape::{
    SmoothingMode, StageTimings, SurfaceSettings, decimate, field, polygonize, smooth, surface, uv,
};

/// Balls in the Blender comparison.
const PEER_BALLS: usize = 5000;
/// Grid cells across the peer's bounding box.
const PEER_GRID: f32 = 128.0;
/// Blender's default metaball stiffness and threshold.
const STIFFNESS: f32 = 2.0;
const THRESHOLD: f32 = 0.6;

/// CPU time of this thread (Linux `/proc/thread-self/schedstat`), to see through a busy machine;
/// zero where unavailable. The kernel updates it at scheduler ticks, so single readings are
/// coarse: CPU times are reported as means over the runs, which averages the tick phase out.
fn cpu_time() -> Duration {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<u64>().ok())
        .map_or(Duration::ZERO, Duration::from_nanos)
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn mean(v: &[Duration]) -> Duration {
    v.iter().sum::<Duration>() / v.len().max(1) as u32
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// 5,000 balls on a Fibonacci sphere; the box around the balls (plus their radius) is 1 m, so
/// the cell size is 1/128 m.
fn peer_balls() -> (Vec<Vec3>, f32, f32) {
    let radius = 0.04;
    let sphere = 0.5 - radius;
    let golden = std::f32::consts::PI * (3.0 - 5.0f32.sqrt());
    let balls = (0..PEER_BALLS)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f32 + 0.5) / PEER_BALLS as f32;
            let r = (1.0 - z * z).sqrt();
            let phi = golden * i as f32;
            Vec3::new(r * libm::cosf(phi), r * libm::sinf(phi), z) * sphere
        })
        .collect();
    (balls, radius, 1.0 / PEER_GRID)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let runs: usize = arg("--runs")
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(15)
        .max(1);
    let path = arg("--balls").unwrap_or_else(|| "target/bench/balls.txt".into());
    let limits = Limits::default();

    // 1. The Blender peer.
    let (balls, radius, cell) = peer_balls();
    if let Some(dir) = std::path::Path::new(&path).parent() {
        std::fs::create_dir_all(dir)?;
    }
    let mut text = format!("{cell} {radius} {STIFFNESS} {THRESHOLD}\n");
    for b in &balls {
        text.push_str(&format!("{} {} {}\n", b.x, b.y, b.z));
    }
    std::fs::write(&path, text)?;
    let weights = vec![STIFFNESS; balls.len()];
    let (mut t_field, mut t_mc, mut t_outer) = (Vec::new(), Vec::new(), Vec::new());
    let mut tris = 0;
    let mut outer_tris = 0;
    let mut touched = 0;
    let mut cpu = Vec::new();
    for _ in 0..runs {
        let c0 = cpu_time();
        let t0 = Instant::now();
        let f = field::evaluate(&balls, &weights, radius, cell, &limits)?;
        let t1 = Instant::now();
        let raw = polygonize::marching_cubes(&f, THRESHOLD, &limits)?;
        let t2 = Instant::now();
        cpu.push(cpu_time() - c0);
        let outer = polygonize::keep_outer_component(&raw)?;
        let t3 = Instant::now();
        t_field.push(t1 - t0);
        t_mc.push(t2 - t1);
        t_outer.push(t3 - t2);
        tris = raw.triangles.len();
        outer_tris = outer.triangles.len();
        touched = f.touched_corners();
    }
    let (f, m) = (median(t_field.clone()), median(t_mc.clone()));
    let both: Vec<Duration> = t_field.iter().zip(&t_mc).map(|(a, b)| *a + *b).collect();
    println!(
        "peer: {PEER_BALLS} balls, grid {PEER_GRID}^3 (cell {cell:.6} m, radius {radius} m), balls in {path}"
    );
    println!(
        "peer: touched corners {touched} of {} dense ({:.1} %)",
        (PEER_GRID as u64 + 1).pow(3),
        100.0 * touched as f64 / (PEER_GRID as u64 + 1).pow(3) as f64
    );
    println!(
        "peer: field median {:.2} ms, polygonize median {:.2} ms",
        ms(f),
        ms(m)
    );
    println!(
        "peer: field+polygonize median {:.2} ms, {tris} triangles (both sides of the shell)",
        ms(median(both.clone()))
    );
    println!(
        "peer: keep outer side median {:.2} ms, {outer_tris} triangles",
        ms(median(t_outer))
    );
    let cpu_ms = ms(mean(&cpu));
    println!("peer: field+polygonize CPU time mean {cpu_ms:.2} ms (this thread)");
    println!("RIPE_PEER_MS {:.3}", ms(median(both)));
    println!("RIPE_PEER_CPU_MS {cpu_ms:.3}");

    // 2. The apple.
    let apple = ellipsoid(Vec3::ZERO, Vec3::splat(0.04), 84, 42, 0);
    let settings = SurfaceSettings {
        metaball_radius: 0.004,
        cell_size: 0.0015,
        smoothing_iterations: 4,
        smoothing: SmoothingMode::Taubin,
    };
    // Each stage by hand (the same calls as `build_surface`), timed by this thread's CPU time,
    // so a busy machine does not blur the split; then `build_surface` as a whole, wall time.
    let names = ["field", "polygonize", "smooth", "uv", "decimate"];
    let mut per_stage: Vec<Vec<Duration>> = vec![Vec::new(); names.len()];
    let mut total = Vec::new();
    let mut total_cpu = Vec::new();
    let mut counts = Vec::new();
    for _ in 0..runs {
        let mut stamps = vec![cpu_time()];
        let weights = field::ball_weights(&apple, settings.metaball_radius);
        let f = field::evaluate(
            &apple.positions,
            &weights,
            settings.metaball_radius,
            settings.cell_size,
            &limits,
        )?;
        stamps.push(cpu_time());
        let raw = polygonize::marching_cubes(&f, field::ISO_LEVEL, &limits)?;
        let mut b = polygonize::keep_outer_component(&raw)?;
        stamps.push(cpu_time());
        smooth::smooth(
            &mut b.positions,
            &b.triangles,
            settings.smoothing,
            settings.smoothing_iterations,
        );
        stamps.push(cpu_time());
        let mesh = uv::build_uv_mesh(&b.positions, &b.triangles, &apple)?;
        stamps.push(cpu_time());
        let n = mesh.triangle_count() as u32;
        let lods = decimate::lod_chain(&mesh, &[n / 4, n / 16, 500])?;
        stamps.push(cpu_time());
        for (k, w) in stamps.windows(2).enumerate() {
            per_stage[k].push(w[1] - w[0]);
        }
        total_cpu.push(stamps[stamps.len() - 1] - stamps[0]);
        counts = std::iter::once(mesh.triangle_count())
            .chain(lods.iter().map(|l| l.triangle_count()))
            .collect();

        let mut timings = StageTimings::default();
        let t0 = Instant::now();
        let mesh = surface::build_surface(&apple, &settings, &limits, &mut timings)?;
        let _ = decimate::lod_chain(&mesh, &[n / 4, n / 16, 500])?;
        total.push(t0.elapsed());
    }
    println!(
        "apple: {} balls (mesh-a {} triangles), R {} mm, cell {} mm, mesh-b and LODs {counts:?} triangles",
        apple.positions.len(),
        apple.triangles.len(),
        settings.metaball_radius * 1e3,
        settings.cell_size * 1e3
    );
    for (name, v) in names.iter().zip(per_stage) {
        println!("apple: {name:<10} CPU mean {:.2} ms", ms(mean(&v)));
    }
    println!("apple: all stages CPU mean {:.2} ms", ms(mean(&total_cpu)));
    println!(
        "apple: build_surface + lod_chain wall median {:.2} ms",
        ms(median(total))
    );
    Ok(())
}
