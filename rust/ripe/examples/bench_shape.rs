//! Shape pipeline benchmark: per preset, the median wall time of every stage and of the whole
//! (preset → decimated LOD chain), single thread.
//!
//! ```text
//! cargo run --release -p ripe --example bench_shape [-- RUNS [PRESET...]]
//! ```
//!
//! `RUNS` (default 25) variants per preset, seeds 0.. at deformity 0.5, after two warm-up runs.
//! Columns: `to LOD0` (preset to the decimated LOD 0 alone, the speed goal: `granny_smith` in at
//! most 15 ms on the 2-core development machine), `all LODs` (`generate_timed`, the whole chain
//! plus the deviation), then the median of each stage of `generate_timed`. `cpu` is the mean of
//! the thread's CPU time for `to LOD0` (Linux), which a busy machine inflates less than wall time.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use ripe::presets;
use ripe::stages::shape::pipeline::{build_mesh_a, surface_settings};
use ripe::stages::shape::sample::sample;
use ripe::stages::shape::{StageTimings, decimate, generate_timed, surface};
use ripe::{Limits, Species};

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort_unstable();
    v.get(v.len() / 2).copied().unwrap_or_default()
}

/// The mean: the kernel may count thread CPU time in scheduler ticks (4 ms here), so a median of
/// such samples is quantised while their mean is not.
fn mean(v: &[Duration]) -> Duration {
    if v.is_empty() {
        return Duration::ZERO;
    }
    v.iter().sum::<Duration>() / v.len() as u32
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// CPU time this thread has run, from Linux's `/proc/thread-self/schedstat` (nanoseconds);
/// `None` elsewhere. On a loaded machine it excludes the time spent waiting for a core.
fn thread_cpu() -> Option<Duration> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = text.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

/// Preset to decimated LOD 0 only (the speed goal): every stage up to the first LOD target.
/// Returns wall time and thread CPU time.
fn to_lod0(species: &Species, seed: u64) -> ripe::Result<(Duration, Option<Duration>)> {
    let cpu = thread_cpu();
    let start = Instant::now();
    let limits = Limits::default();
    let spec = &species.shape;
    let mut t = StageTimings::default();
    let skel = sample(spec, seed, 0.5, &limits)?;
    let mesh_a = build_mesh_a(spec, &skel, &limits, &mut t)?;
    let mesh_b = surface::build_surface(&mesh_a, &surface_settings(spec), &limits, &mut t)?;
    let lod0 = decimate::lod_chain(&mesh_b, &spec.mesh.lod_triangles[..1])?;
    std::hint::black_box(lod0);
    let wall = start.elapsed();
    let cpu = cpu.zip(thread_cpu()).map(|(a, b)| b.saturating_sub(a));
    Ok((wall, cpu))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let runs: u64 = match args.next() {
        Some(a) => a
            .parse()
            .map_err(|_| format!("RUNS must be a number, got {a:?}"))?,
        None => 25,
    };
    let wanted: Vec<String> = args.collect();
    let ids: Vec<&str> = presets::ids()
        .filter(|id| wanted.is_empty() || wanted.iter().any(|w| w == id))
        .collect();
    if ids.is_empty() {
        return Err(format!("no preset among {wanted:?}").into());
    }
    println!("shape pipeline, single thread, median of {runs} runs (deformity 0.5), ms");
    for id in ids {
        let species = presets::builtin(id)?;
        for seed in 0..2 {
            generate_timed(
                &species,
                10_000 + seed,
                0.5,
                &Limits::default(),
                &mut StageTimings::default(),
            )?;
        }
        let mut stages: BTreeMap<&'static str, Vec<Duration>> = BTreeMap::new();
        let mut order: Vec<&'static str> = Vec::new();
        let mut totals = Vec::new();
        let mut tris = (0usize, 0usize);
        let mut lod0 = Vec::new();
        let mut lod0_cpu = Vec::new();
        for seed in 0..runs {
            let (wall, cpu) = to_lod0(&species, seed)?;
            lod0.push(wall);
            lod0_cpu.extend(cpu);
            let mut t = StageTimings::default();
            let start = Instant::now();
            let v = generate_timed(&species, seed, 0.5, &Limits::default(), &mut t)?;
            totals.push(start.elapsed());
            tris = (v.lods[0].triangle_count(), v.lods[0].vertex_count());
            for (name, d) in t.stages {
                if !order.contains(&name) {
                    order.push(name);
                }
                stages.entry(name).or_default().push(d);
            }
        }
        let parts: Vec<String> = order
            .iter()
            .map(|n| format!("{n} {:.2}", ms(median(stages[n].clone()))))
            .collect();
        println!(
            "{id:28} to LOD0 {:6.2} (cpu {:6.2})  all LODs {:6.2}  | {}  | LOD0 {} tris {} verts",
            ms(median(lod0)),
            ms(mean(&lod0_cpu)),
            ms(median(totals)),
            parts.join("  "),
            tris.0,
            tris.1
        );
    }
    Ok(())
}
