//! Bakes of the benchmark's banana at 512², for an instruction profile (callgrind counts
//! instructions: repeatable on a shared machine).
//!
//! `valgrind --tool=callgrind target/release/examples/profile_bake [N] [PRESET]`: N bakes
//! (seeds 1..=N, default 1) over one preparation; compare the inclusive counts of
//! `Bake::from_prepared` for N = 1 and 2 to separate what the first item pays from what every
//! later one does. With a built-in `PRESET` id, that preset's whole ageing (part p-systems
//! included) on its own surface metric instead of the frozen benchmark banana (the metric's
//! shape work then shows outside `Bake::from_prepared`).

#[path = "../tests/support/ageing_fixtures.rs"]
mod fixtures;

use ripe::stages::ageing::{Bake, Prepared};

fn main() -> ripe::Result<()> {
    let size = 512;
    let args: Vec<String> = std::env::args().collect();
    let n: u64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1);
    let (spec, metric) = match args.get(2) {
        Some(id) => {
            let sp = ripe::presets::builtin(id)?;
            let metric = ripe::stages::shape::surface_metric(&sp, size)?;
            (sp.ageing, metric)
        }
        None => (
            fixtures::spec(fixtures::BANANA),
            fixtures::banana_metric(size),
        ),
    };
    let prep = Prepared::new(&spec, &metric, &ripe::Limits::default())?;
    for seed in 1..=n {
        let bake = Bake::from_prepared(&prep, seed)?;
        println!("seed {seed}: {} layers", bake.psystem_names().len());
    }
    Ok(())
}
