//! The calibrated levels' band table: regenerate it, or check how well the levels separate.
//!
//! ```text
//! cargo run --release -p ripe --example level_table -- write            # rust/ripe/data/level_bands.json
//! cargo run --release -p ripe --example level_table -- check [SEEDS [N [PRESET...]]]
//! ```
//!
//! `write` measures every built-in preset at seeds `0..levels::TABLE_SEEDS` × deformity
//! `0, 0.1, …, 1` and writes the 101 deviation quantiles per species. `check` (default 50 seeds,
//! 4 levels, every preset) finds the item of each level for each seed, then prints per species
//! each level's band and the range of the items found, the share of items that sorting by
//! deviation puts in their own level (goal ≥ 95 %), whether adjacent levels' items overlap, the
//! mean redraws, and the wall time of the search (single thread, items found only, no meshes
//! decimated).

use std::time::Instant;

use ripe::stages::shape::levels::{self, Level};
use ripe::{Species, presets};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("write") => write(),
        Some("check") => check(&args[1..]),
        _ => {
            eprintln!("usage: level_table write | check [SEEDS [N [PRESET...]]]");
            std::process::exit(2);
        }
    }
}

fn write() {
    let mut rows = Vec::new();
    for id in presets::ids() {
        let s = presets::builtin(id).expect("preset");
        let t = Instant::now();
        let r = levels::compute_row(&s, levels::TABLE_SEEDS).expect("row");
        eprintln!(
            "{id}: q0 {:.5} q50 {:.5} q100 {:.5} ({:.1} s)",
            r.quantiles[0],
            r.quantiles[50],
            r.quantiles[100],
            t.elapsed().as_secs_f64()
        );
        rows.push(r);
    }
    let mut text = String::from("[\n");
    for (i, r) in rows.iter().enumerate() {
        text.push_str("  ");
        text.push_str(&serde_json::to_string(r).expect("json"));
        text.push_str(if i + 1 < rows.len() { ",\n" } else { "\n" });
    }
    text.push_str("]\n");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/level_bands.json");
    std::fs::write(path, text).expect("write");
    eprintln!("wrote {path}");
}

fn check(args: &[String]) {
    let seeds: u64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(50);
    let n: u32 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(4);
    let ids: Vec<String> = if args.len() > 2 {
        args[2..].to_vec()
    } else {
        presets::ids().map(String::from).collect()
    };
    println!("calibrated levels: {n} levels x {seeds} seeds per species (single thread)");
    for id in ids {
        let s: Species = presets::builtin(&id).expect("preset");
        let t = Instant::now();
        let mut items = Vec::new();
        for k in 1..=n {
            let level = Level::new(k, n).expect("level");
            for seed in 0..seeds {
                match levels::find(&s, seed, level) {
                    Ok(item) => items.push((k, item)),
                    Err(e) => println!("  {id} level {k}/{n} seed {seed}: {e}"),
                }
            }
        }
        let secs = t.elapsed().as_secs_f64();
        let (own, overlap) = separation(&items, n);
        println!(
            "{id}: {:.1} % in their own level after sorting, adjacent levels overlap: {}, mean \
             redraws {:.2}, {:.2} s per item",
            100.0 * own,
            if overlap { "YES" } else { "no" },
            items.iter().map(|(_, i)| f64::from(i.redraw)).sum::<f64>() / items.len().max(1) as f64,
            secs / items.len().max(1) as f64
        );
        for k in 1..=n {
            let devs: Vec<f32> = items
                .iter()
                .filter(|(l, _)| *l == k)
                .map(|(_, i)| i.deviation)
                .collect();
            let deformities: Vec<f32> = items
                .iter()
                .filter(|(l, _)| *l == k)
                .map(|(_, i)| i.deformity)
                .collect();
            let band = levels::band(&s, Level::new(k, n).expect("level")).expect("band");
            let (lo, hi) = range(&devs);
            let (dlo, dhi) = range(&deformities);
            println!(
                "  level {k}/{n}: band {band}, items {lo:.5}..{hi:.5} ({} found), deformity \
                 {dlo:.2}..{dhi:.2}",
                devs.len()
            );
        }
    }
}

fn range(v: &[f32]) -> (f32, f32) {
    v.iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        })
}

/// The share of items that land in their own level when all are sorted by deviation and cut
/// into `n` groups of the levels' sizes, and whether any two adjacent levels' ranges overlap.
fn separation(items: &[(u32, levels::LevelItem)], n: u32) -> (f64, bool) {
    let mut sorted: Vec<(f32, u32)> = items.iter().map(|(k, i)| (i.deviation, *k)).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut own = 0;
    let mut start = 0;
    for k in 1..=n {
        let count = items.iter().filter(|(l, _)| *l == k).count();
        own += sorted[start..start + count]
            .iter()
            .filter(|(_, l)| *l == k)
            .count();
        start += count;
    }
    let mut overlap = false;
    for k in 1..n {
        let max_k = items
            .iter()
            .filter(|(l, _)| *l == k)
            .map(|(_, i)| i.deviation)
            .fold(f32::NEG_INFINITY, f32::max);
        let min_next = items
            .iter()
            .filter(|(l, _)| *l == k + 1)
            .map(|(_, i)| i.deviation)
            .fold(f32::INFINITY, f32::min);
        overlap |= max_k >= min_next;
    }
    (own as f64 / items.len().max(1) as f64, overlap)
}
