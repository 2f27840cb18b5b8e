//! Bakes of the benchmark's banana at 512², for an instruction profile (callgrind counts
//! instructions: repeatable on a shared machine).
//!
//! `valgrind --tool=callgrind target/release/examples/profile_bake [N]`: N bakes (seeds 1..=N,
//! default 1) over one preparation; compare the inclusive counts of `Bake::from_prepared` for
//! N = 1 and 2 to separate what the first item pays from what every later one does.

#[path = "../tests/support/ageing_fixtures.rs"]
mod fixtures;

use ripe::stages::ageing::{Bake, Prepared};

fn main() -> ripe::Result<()> {
    let spec = fixtures::spec(fixtures::BANANA);
    let size = 512;
    let metric = fixtures::banana_metric(size);
    let prep = Prepared::new(&spec, &metric, &ripe::Limits::default())?;
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1);
    for seed in 1..=n {
        let bake = Bake::from_prepared(&prep, seed)?;
        println!("seed {seed}: {} layers", bake.psystem_names().len());
    }
    Ok(())
}
