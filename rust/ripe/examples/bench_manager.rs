//! What a live manager costs to make and to keep: creation time and memory of managers made from
//! one shared preparation, as a spawn makes a live shelf's.
//!
//! `cargo run --release -p ripe --example bench_manager [-- PRESET [SIZE...]]`
//! (default `granny_smith 256 512`; each size runs in a process of its own).
//!
//! Per size: `N` managers are made from one [`Prepared`] and kept alive (as a shelf keeps them);
//! printed are the median on-CPU time of one `Manager::from_prepared`, the median
//! [`Manager::heap_bytes`] (capacities of its vectors), and the growth of the process's resident
//! memory per manager (`/proc/self/statm`, Linux; pages the kernel really handed out, which is
//! less than the capacities where a vector is zeroed memory nobody wrote yet). Then every manager
//! is sought to day 8 (the spawn benchmark's day) and the same is printed again, with the median
//! CPU of the seek, and the median heap bytes at the run's end; then the median CPU of a make-and-drop loop (memory reused, no fresh pages).

use std::sync::Arc;

use ripe::stages::ageing::{Manager, Prepared};
use ripe::stages::shape::pipeline::surface_metric;
use ripe::{Limits, Species};

/// Nanoseconds this thread has spent on a CPU (`cpu-time`), or 0 where there is no such clock.
fn cpu_ns() -> u64 {
    cpu_time::ThreadTime::try_now().ok().map_or(0, |t| {
        u64::try_from(t.as_duration().as_nanos()).unwrap_or(u64::MAX)
    })
}

/// The process's resident bytes (`/proc/self/statm` field 2 times the page size), or 0.
fn rss_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .nth(1)
                .and_then(|v| v.parse::<u64>().ok())
        })
        .map_or(0, |pages| pages * 4096)
}

fn median<T: Copy + Ord>(mut v: Vec<T>) -> T {
    v.sort_unstable();
    v[v.len() / 2]
}

fn mib(b: f64) -> f64 {
    b / (1024.0 * 1024.0)
}

fn bench(species: &Species, size: u32) -> ripe::Result<()> {
    let metric = surface_metric(species, size)?;
    let prep: Arc<Prepared> = Prepared::new(&species.ageing, &metric, &Limits::default())?;
    let n = (20 * 256 * 256 / (size as usize * size as usize)).clamp(4, 40);
    // Warm-up (allocator, caches).
    drop(Manager::from_prepared(&prep, 1)?);
    let rss0 = rss_bytes();
    let mut made = Vec::with_capacity(n);
    let mut cpu = Vec::with_capacity(n);
    for s in 0..n as u64 {
        let c = cpu_ns();
        let m = Manager::from_prepared(&prep, 100 + s)?;
        cpu.push(cpu_ns() - c);
        made.push(m);
    }
    let rss1 = rss_bytes();
    let heap = median(made.iter().map(Manager::heap_bytes).collect());
    println!(
        "{size}²: {n} managers made: CPU median {:.2} ms; heap_bytes median {:.2} MiB; RSS +{:.2} MiB a manager",
        median(cpu) as f64 / 1e6,
        mib(heap as f64),
        mib(rss1.saturating_sub(rss0) as f64 / n as f64)
    );
    let mut seek = Vec::with_capacity(n);
    for m in &mut made {
        let c = cpu_ns();
        m.seek(8.0)?;
        seek.push(cpu_ns() - c);
    }
    let rss2 = rss_bytes();
    let heap = median(made.iter().map(Manager::heap_bytes).collect());
    println!(
        "{size}²: sought to day 8: CPU median {:.2} ms; heap_bytes median {:.2} MiB; RSS +{:.2} MiB a manager (from before the first was made)",
        median(seek) as f64 / 1e6,
        mib(heap as f64),
        mib(rss2.saturating_sub(rss0) as f64 / n as f64)
    );
    for m in &mut made {
        m.seek(m.end_time())?;
    }
    let heap = median(made.iter().map(Manager::heap_bytes).collect());
    println!(
        "{size}²: sought to the end (day {}): heap_bytes median {:.2} MiB",
        made[0].end_time(),
        mib(heap as f64)
    );
    drop(made);
    let mut cpu = Vec::with_capacity(n);
    for s in 0..n as u64 {
        let c = cpu_ns();
        let m = Manager::from_prepared(&prep, 100 + s)?;
        cpu.push(cpu_ns() - c);
        drop(std::hint::black_box(m));
    }
    println!(
        "{size}²: made and dropped in a loop: CPU median {:.2} ms",
        median(cpu) as f64 / 1e6
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let id = args.next().unwrap_or_else(|| "granny_smith".to_string());
    let mut sizes = Vec::new();
    for a in args {
        sizes.push(
            a.parse::<u32>()
                .map_err(|_| format!("SIZE must be a number, got {a:?}"))?,
        );
    }
    if sizes.is_empty() {
        sizes = vec![256, 512];
    }
    if sizes.len() > 1 {
        // One process a size: memory freed by one size's managers would be reused by the next
        // one's, hiding their fresh pages from both the RSS and the CPU figures.
        let exe = std::env::current_exe()?;
        for size in sizes {
            let status = std::process::Command::new(&exe)
                .arg(&id)
                .arg(size.to_string())
                .status()?;
            if !status.success() {
                return Err(format!("size {size}: {status}").into());
            }
        }
        return Ok(());
    }
    let species = ripe::presets::builtin(&id)?;
    println!("{id}: {} p-systems", species.ageing.psystems.len());
    bench(&species, sizes[0])?;
    Ok(())
}
