//! UV quality of every built-in preset ([`ripe::stages::shape::uv_stats`]): per species and
//! deformity, over a few seeds, the LOD0 skin's (parts excluded) median and p90 anisotropy of the
//! UV Jacobian, p99 / median texel density, the share of the surface stretched above 2:1 and the
//! share whose UVs are flipped; each figure is the worst over the seeds. `--charts` adds the same
//! figures per atlas chart, and the layout's cuts and cap sectors.
//!
//! ```text
//! cargo run --release -p ripe --example uv_stats -- [--seeds N] [--charts] [PRESET_ID...]
//! ```

use ripe::stages::shape::uv_stats::{UvStats, uv_stats};

fn main() {
    let (mut seeds, mut charts, mut only) = (3u64, false, Vec::new());
    let mut args = std::env::args().skip(1);
    let usage = "usage: uv_stats [--seeds N (1..=1000)] [--charts] [PRESET_ID...]";
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seeds" => match args.next().map(|s| s.parse::<u64>()) {
                Some(Ok(n)) if (1..=1000).contains(&n) => seeds = n,
                other => {
                    eprintln!(
                        "uv_stats: --seeds needs a whole number from 1 to 1000 (got {other:?})\n{usage}"
                    );
                    std::process::exit(2);
                }
            },
            "--charts" => charts = true,
            id if ripe::presets::ids().any(|k| k == id) => only.push(a),
            other => {
                let known: Vec<&str> = ripe::presets::ids().collect();
                eprintln!(
                    "uv_stats: unknown argument or preset {other:?} (presets: {})\n{usage}",
                    known.join(", ")
                );
                std::process::exit(2);
            }
        }
    }
    println!(
        "{:<28} {:>4}  {:>7} {:>7} {:>7} {:>7} {:>7}",
        "species", "def", "aniso50", "aniso90", ">2:1", "d99/50", "flipped"
    );
    for id in ripe::presets::ids().filter(|id| only.is_empty() || only.iter().any(|o| o == id)) {
        let species = ripe::presets::builtin(id).expect("built-in preset");
        let layout = ripe::stages::shape::atlas_layout(&species.shape).expect("layout");
        if charts && let Some(c) = layout.caps {
            println!(
                "{id}: cuts at arc shares {:.3} / {:.3}, cap sectors {:.3} / {:.3} of a turn",
                c.cut[0], c.cut[1], c.sector[0], c.sector[1]
            );
        }
        for deformity in [0.0f32, 0.5, 1.0] {
            let mut worst: Option<UvStats> = None;
            let mut per_chart: Vec<(u16, UvStats)> = Vec::new();
            for seed in 0..seeds {
                let v = match ripe::generate(&species, seed, deformity) {
                    Ok(v) => v,
                    Err(e) => {
                        println!("{id:<28} {deformity:>4} seed {seed}: {e}");
                        continue;
                    }
                };
                let lod = &v.lods[0];
                let skin = &lod.indices[..lod.skin_index_count()];
                let s = uv_stats(lod, skin).expect("skin has area");
                worst = Some(worst.map_or(s, |w| max_stats(w, s)));
                if charts {
                    let mut by: std::collections::BTreeMap<u16, Vec<u32>> = Default::default();
                    for t in skin.chunks_exact(3) {
                        let c = t
                            .iter()
                            .map(|&i| lod.uvs[i as usize])
                            .fold([0.0f32; 2], |a, b| [a[0] + b[0] / 3.0, a[1] + b[1] / 3.0]);
                        let chart = layout.chart_at(c).unwrap_or(u16::MAX);
                        by.entry(chart).or_default().extend_from_slice(t);
                    }
                    for (c, idx) in by {
                        if let Ok(s) = uv_stats(lod, &idx) {
                            match per_chart.iter_mut().find(|e| e.0 == c) {
                                Some(e) => e.1 = max_stats(e.1, s),
                                None => per_chart.push((c, s)),
                            }
                        }
                    }
                }
            }
            if let Some(s) = worst {
                print_row(id, deformity, "", &s);
            }
            per_chart.sort_by_key(|e| e.0);
            for (c, s) in per_chart {
                print_row(id, deformity, &format!("  chart {c}"), &s);
            }
        }
    }
}

/// The worse of two figures each (larger anisotropy, density ratio, stretched and flipped share).
fn max_stats(a: UvStats, b: UvStats) -> UvStats {
    UvStats {
        area_m2: a.area_m2.max(b.area_m2),
        anisotropy_median: a.anisotropy_median.max(b.anisotropy_median),
        anisotropy_p90: a.anisotropy_p90.max(b.anisotropy_p90),
        above_2_to_1: a.above_2_to_1.max(b.above_2_to_1),
        density_median: a.density_median.max(b.density_median),
        density_p99_over_median: a.density_p99_over_median.max(b.density_p99_over_median),
        density_median_over_p1: a.density_median_over_p1.max(b.density_median_over_p1),
        flipped: a.flipped.max(b.flipped),
    }
}

fn print_row(id: &str, deformity: f32, tag: &str, s: &UvStats) {
    println!(
        "{:<28} {deformity:>4}  {:>7.2} {:>7.2} {:>6.1}% {:>7.1} {:>6.2}%",
        format!("{id}{tag}"),
        s.anisotropy_median,
        s.anisotropy_p90,
        100.0 * s.above_2_to_1,
        s.density_p99_over_median,
        100.0 * s.flipped,
    );
}
