//! Generated items as a spawn makes them (`generate_unmeasured`, every LOD, no deviation), for an
//! instruction profile of one item end to end (callgrind counts instructions: repeatable on a
//! shared machine).
//!
//! ```text
//! valgrind --tool=callgrind --toggle-collect='profile_spawn::items' \
//!     target/release/examples/profile_spawn [PRESET] [N]
//! ```
//!
//! One warm-up item (seed 6) fills the per-spec caches (atlas layout) outside `items`; then `N`
//! items (seeds 7.., default 4) at deformity 0.25, as the spawn benchmark's native sample, in one
//! single-thread batch (`generate_batch_unmeasured`, what the C ABI's batch calls) inside
//! `items`, so the collected counts divided by `N` are one item's; then each item's shelf facts
//! from its LOD 0 (`rest_poses`: the placed rest pose, the turn along the board, the rested
//! bounds and the volume, `ripe_mesh_shelf_facts`, which the Unity spawner asks for; collect it
//! with `--toggle-collect='profile_spawn::rest_poses'`); then each item's live ageing as a spawn's
//! worker makes it at 256² (a manager from the species' shared preparation over the item's own
//! base and landing, `item_skin` of its LOD 0, as the Unity spawn now does, sought to day 8, the
//! spawn benchmark's day; `--toggle-collect='profile_spawn::ageing'`). `RIPE_PROFILE_SPECIES_BASE=1`
//! ages every item over the species' base instead (the spawn before issue 10's item base), for
//! comparison.
//!
//! `profile_spawn PRESET N --spawn-like M` then also makes `M` items (seeds 1000..) as a spawn's
//! two workers do (each takes the next two items and makes them in one single-thread batch; the
//! meshes are dropped after, as the C# layer frees them once copied), three times with each
//! worker keeping its [`Scratch`] over its batches and three times with a fresh one a batch,
//! alternated, and prints the minor page faults and the workers' CPU time an item of each
//! (timings on a shared machine are noise; the faults are not).

use std::sync::Arc;

use ripe::stages::ageing::{Manager, Prepared};
use ripe::stages::shape::pipeline::{
    HashedSpecies, Scratch, generate_batch_unmeasured, generate_unmeasured, surface_metric,
};
use ripe::stages::shape::rest::{ShelfFacts, shelf_facts};
use ripe::{Limits, Species, Variant};

#[inline(never)]
fn items(species: &Arc<Species>, seeds: &[(u64, f32)]) -> ripe::Result<Vec<Variant>> {
    // Hashed here, once for the items, as the batch did before the C ABI kept its hashes.
    let species = HashedSpecies::new(Arc::clone(species));
    let scratch = &mut Scratch::new();
    let out = generate_batch_unmeasured(
        &species,
        seeds,
        1,
        &Limits::default(),
        &|_, _| true,
        scratch,
    );
    eprintln!(
        "{} items: the scratch holds {:.2} MiB",
        seeds.len(),
        scratch.heap_bytes() as f64 / (1024.0 * 1024.0)
    );
    out
}

/// Each item's shelf facts (rest pose, rested bounds, volume) from its LOD 0, as the Unity
/// spawner asks for them.
#[inline(never)]
fn rest_poses(variants: &[Variant]) -> ripe::Result<Vec<ShelfFacts>> {
    variants.iter().map(|v| shelf_facts(&v.lods[0])).collect()
}

/// Each item's live manager made from the shared preparation over the item's own base (the
/// species' with `species_base`) and sought to day 8, as a spawn's worker does
/// (`AgeingSurface.Initialise` with the item's LOD 0, then `SeekToFirstDay` for an item that
/// starts at day 0).
#[inline(never)]
fn ageing(
    prep: &Arc<Prepared>,
    seeds: &[(u64, f32)],
    variants: &[Variant],
    species_base: bool,
) -> ripe::Result<Vec<Manager>> {
    seeds
        .iter()
        .zip(variants)
        .map(|(&(seed, _), v)| {
            let mut m = if species_base {
                Manager::from_prepared(prep, seed)?
            } else {
                let item = prep.item_skin(&v.lods[0])?;
                Manager::from_prepared_for_item(prep, seed, &item)?
            };
            m.seek(8.0)?;
            Ok(m)
        })
        .collect()
}

/// The process's minor page faults so far (`/proc/self/stat`, field 10), where Linux gives them.
fn minor_faults() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The command name (field 2) is in parentheses and may hold spaces: count after it.
    let rest = &stat[stat.rfind(')')? + 1..];
    rest.split_whitespace().nth(7)?.parse().ok()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    // PRESET and N, then the options.
    let id = args.next().unwrap_or_else(|| "granny_smith".to_string());
    let n: u64 = match args.next() {
        Some(a) => a
            .parse()
            .map_err(|_| format!("N must be a number, got {a:?}"))?,
        None => 4,
    };
    let species = Arc::new(ripe::presets::builtin(&id)?);
    generate_unmeasured(&species, 6, 0.25, &Limits::default())?;
    let seeds: Vec<(u64, f32)> = (7..7 + n).map(|s| (s, 0.25)).collect();
    let faults = minor_faults();
    let variants = std::hint::black_box(items(&species, &seeds)?);
    if let (Some(a), Some(b)) = (faults, minor_faults()) {
        eprintln!(
            "{id}: {} minor page faults in the {n} items ({:.0} an item)",
            b - a,
            (b - a) as f64 / n.max(1) as f64
        );
    }
    let rests = std::hint::black_box(rest_poses(&variants)?);
    for (r, (seed, _)) in rests.iter().zip(&seeds) {
        let bits = |v: &[f32]| {
            v.iter()
                .map(|x| format!("{:08x}", x.to_bits()))
                .collect::<Vec<_>>()
        };
        println!(
            "{id} seed {seed}: shelf rotation {:?} rested {:?} {:?} volume {:016x}",
            bits(&r.rotation),
            bits(&r.rested_min),
            bits(&r.rested_max),
            r.volume_m3.to_bits()
        );
    }
    let metric = surface_metric(&species, 256)?;
    let prep = Prepared::new(&species.ageing, &metric, &Limits::default())?;
    drop(Manager::from_prepared(&prep, 6)?);
    let species_base = std::env::var_os("RIPE_PROFILE_SPECIES_BASE").is_some();
    let managers = std::hint::black_box(ageing(&prep, &seeds, &variants, species_base)?);
    let albedo: u64 = managers
        .iter()
        .flat_map(|m| m.albedo().iter().map(|&b| u64::from(b)))
        .sum();
    println!("{id} ageing at day 8: albedo byte sum {albedo}");
    for (v, (seed, _)) in variants.iter().zip(&seeds) {
        let tris: Vec<usize> = v.lods.iter().map(|l| l.triangle_count()).collect();
        println!("{id} seed {seed}: LOD triangles {tris:?}");
    }
    if args.next().as_deref() == Some("--spawn-like") {
        let m: u64 = args
            .next()
            .and_then(|a| a.parse().ok())
            .ok_or("--spawn-like needs an item count")?;
        drop((variants, managers));
        spawn_like(&species, m)?;
    }
    Ok(())
}

/// `m` items made as a spawn's two workers make them (see the module notes), kept scratches and
/// fresh ones alternated three times each; prints faults and CPU an item.
fn spawn_like(species: &Arc<Species>, m: u64) -> ripe::Result<()> {
    let hashed = HashedSpecies::new(Arc::clone(species));
    let seeds: Vec<(u64, f32)> = (1000..1000 + m).map(|s| (s, 0.25)).collect();
    let run = |keep: bool| -> ripe::Result<(f64, f64)> {
        let next = std::sync::atomic::AtomicUsize::new(0);
        let before = minor_faults().unwrap_or(0);
        let cpu = std::thread::scope(|s| {
            let workers: Vec<_> = (0..2)
                .map(|_| {
                    s.spawn(|| -> ripe::Result<f64> {
                        let t0 = cpu_time::ThreadTime::now();
                        let mut kept = Scratch::new();
                        loop {
                            let i = next.fetch_add(2, std::sync::atomic::Ordering::SeqCst);
                            if i >= seeds.len() {
                                return Ok(t0.elapsed().as_secs_f64());
                            }
                            let batch = &seeds[i..(i + 2).min(seeds.len())];
                            let fresh = &mut Scratch::new();
                            let scratch = if keep { &mut kept } else { fresh };
                            let limits = Limits::default();
                            let v = generate_batch_unmeasured(
                                &hashed,
                                batch,
                                1,
                                &limits,
                                &|_, _| true,
                                scratch,
                            )?;
                            drop(std::hint::black_box(v));
                        }
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().expect("a worker panicked"))
                .sum::<ripe::Result<f64>>()
        })?;
        let faults = minor_faults().unwrap_or(0) - before;
        Ok((faults as f64 / m as f64, cpu * 1e3 / m as f64))
    };
    let (mut kept, mut fresh) = (Vec::new(), Vec::new());
    for _ in 0..3 {
        kept.push(run(true)?);
        fresh.push(run(false)?);
    }
    let show = |v: &[(f64, f64)]| {
        v.iter()
            .map(|(f, c)| format!("{f:.0} faults, {c:.2} ms"))
            .collect::<Vec<_>>()
            .join("; ")
    };
    println!(
        "spawn-like, {m} items on 2 workers in batches of 2, per item: kept scratch {}; fresh scratch a batch {}",
        show(&kept),
        show(&fresh)
    );
    Ok(())
}
