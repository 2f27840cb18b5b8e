//! UV quality of every built-in preset ([`ripe::stages::shape::uv_stats`]): per species and
//! deformity, over a range of seeds, the LOD0 skin's (parts excluded) median and p90 anisotropy
//! of the UV Jacobian, p99 / median texel density, the share of the surface stretched above 2:1
//! and the share whose UVs are flipped; each figure is the worst over the seeds, with the seed
//! that gave it. `--lods` gives the same per LOD; `--charts` adds the figures per atlas chart,
//! and the layout's cuts and cap sectors; `--tangents` adds, per LOD, how the skin's tangent
//! frames follow its UVs ([`ripe::stages::shape::uv_stats::tangent_faults`] at a bar of
//! `--bar` degrees, 20 unless given): the worst angle where a point's triangles agree (with its
//! seed), the corners past the bar, the vertices without UV area and how far they lie off the
//! frame standing in for theirs, and those left without a frame.
//!
//! ```text
//! cargo run --release -p ripe --example uv_stats -- [--seeds N] [--first S] [--lods]
//!     [--charts] [--tangents] [--bar DEG] [PRESET_ID...]
//! ```

use ripe::stages::shape::uv_stats::{TangentFaults, UvStats, tangent_faults, uv_stats};

fn main() {
    let (mut seeds, mut first, mut charts, mut lods, mut tangents, mut bar) =
        (3u64, 0u64, false, false, false, 20.0f32);
    let mut only = Vec::new();
    let mut args = std::env::args().skip(1);
    let usage = "usage: uv_stats [--seeds N (1..=1000)] [--first S] [--lods] [--charts] \
                 [--tangents] [--bar DEG] [PRESET_ID...]";
    let fail = |what: &str, got: Option<String>| -> ! {
        eprintln!("uv_stats: {what} (got {got:?})\n{usage}");
        std::process::exit(2);
    };
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seeds" => match args.next().map(|s| s.parse::<u64>()) {
                Some(Ok(n)) if (1..=1000).contains(&n) => seeds = n,
                _ => fail("--seeds needs a whole number from 1 to 1000", None),
            },
            "--first" => match args.next().map(|s| s.parse::<u64>()) {
                Some(Ok(n)) if n <= 1 << 40 => first = n,
                _ => fail("--first needs a whole number from 0 to 2^40", None),
            },
            "--bar" => match args.next().map(|s| s.parse::<f32>()) {
                Some(Ok(d)) if (0.0..=180.0).contains(&d) => bar = d,
                _ => fail("--bar needs degrees from 0 to 180", None),
            },
            "--charts" => charts = true,
            "--lods" => lods = true,
            "--tangents" => tangents = true,
            id if ripe::presets::ids().any(|k| k == id) => only.push(a),
            other => {
                let known: Vec<&str> = ripe::presets::ids().collect();
                fail(
                    &format!("unknown argument or preset (presets: {})", known.join(", ")),
                    Some(other.to_owned()),
                );
            }
        }
    }
    println!(
        "seeds {first}..{} (worst of each figure over them; `sN` the seed that gave it)",
        first + seeds - 1
    );
    println!(
        "{:<34} {:>4}  {:>7} {:>7} {:>7} {:>7} {:>7}",
        "species", "def", "aniso50", "aniso90", ">2:1", "d99/50", "flipped"
    );
    for id in ripe::presets::ids().filter(|id| only.is_empty() || only.iter().any(|o| o == id)) {
        let species = ripe::presets::builtin(id).expect("built-in preset");
        let layout = ripe::stages::shape::atlas_layout(&species).expect("layout");
        if charts && let Some(c) = &layout.caps {
            println!(
                "{id}: cuts at arc shares {:.3} / {:.3}, cap sectors {:.3} / {:.3} of a turn",
                c.cut[0], c.cut[1], c.sector[0], c.sector[1]
            );
        }
        for deformity in [0.0f32, 0.5, 1.0] {
            // Per LOD: the worst figures (with seeds), per chart, and the tangent figures.
            let mut worst: Vec<Option<Worst>> = Vec::new();
            let mut per_chart: Vec<(u16, Worst)> = Vec::new();
            let mut tan: Vec<TangentRow> = Vec::new();
            for seed in first..first + seeds {
                let v = match ripe::generate(&species, seed, deformity) {
                    Ok(v) => v,
                    Err(e) => {
                        println!("{id:<34} {deformity:>4} seed {seed}: {e}");
                        continue;
                    }
                };
                let count = if lods || tangents { v.lods.len() } else { 1 };
                worst.resize(worst.len().max(count), None);
                tan.resize(tan.len().max(count), TangentRow::default());
                for (l, lod) in v.lods.iter().take(count).enumerate() {
                    let skin = &lod.indices[..lod.skin_index_count()];
                    let s = uv_stats(lod, skin).expect("skin has area");
                    worst[l] = Some(worst[l].map_or(Worst::of(s, seed), |w| w.max(s, seed)));
                    if tangents {
                        tan[l].add(tangent_faults(lod, &layout, bar), seed, bar);
                    }
                    if charts && l == 0 {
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
                                    Some(e) => e.1 = e.1.max(s, seed),
                                    None => per_chart.push((c, Worst::of(s, seed))),
                                }
                            }
                        }
                    }
                }
            }
            for (l, w) in worst.iter().enumerate() {
                if let Some(w) = w {
                    let tag = if lods || tangents {
                        format!(" LOD {l}")
                    } else {
                        String::new()
                    };
                    print_row(id, deformity, &tag, w);
                }
                if tangents {
                    let t = &tan[l];
                    println!(
                        "{:<34} {deformity:>4}  tangents: worst {:.1}° (s{}), {} items with \
                         corners past {bar}° ({} corners), {} faults of {} corners; {} without \
                         UV area, worst {:.1}° (s{}), {} past the bar, {} unframed",
                        format!("{id} LOD {l}"),
                        t.worst,
                        t.worst_seed,
                        t.items_past,
                        t.strict,
                        t.faults,
                        t.corners,
                        t.lonely,
                        t.lonely_worst,
                        t.lonely_seed,
                        t.lonely_strict,
                        t.unframed
                    );
                }
            }
            per_chart.sort_by_key(|e| e.0);
            for (c, w) in per_chart {
                print_row(id, deformity, &format!("  chart {c}"), &w);
            }
        }
    }
}

/// The worst of each figure over the seeds, with the seed that gave it.
#[derive(Clone, Copy)]
struct Worst {
    median: (f64, u64),
    p90: (f64, u64),
    above_2_to_1: (f64, u64),
    density: (f64, u64),
    flipped: (f64, u64),
}

impl Worst {
    fn of(s: UvStats, seed: u64) -> Self {
        Worst {
            median: (s.anisotropy_median, seed),
            p90: (s.anisotropy_p90, seed),
            above_2_to_1: (s.above_2_to_1, seed),
            density: (s.density_p99_over_median, seed),
            flipped: (s.flipped, seed),
        }
    }

    fn max(self, s: UvStats, seed: u64) -> Self {
        let pick = |a: (f64, u64), b: f64| if b > a.0 { (b, seed) } else { a };
        Worst {
            median: pick(self.median, s.anisotropy_median),
            p90: pick(self.p90, s.anisotropy_p90),
            above_2_to_1: pick(self.above_2_to_1, s.above_2_to_1),
            density: pick(self.density, s.density_p99_over_median),
            flipped: pick(self.flipped, s.flipped),
        }
    }
}

/// Tangent figures of one LOD over the seeds.
#[derive(Clone, Default)]
struct TangentRow {
    worst: f32,
    worst_seed: u64,
    items_past: usize,
    strict: usize,
    faults: usize,
    corners: usize,
    lonely: usize,
    lonely_worst: f32,
    lonely_seed: u64,
    lonely_strict: usize,
    unframed: usize,
}

impl TangentRow {
    fn add(&mut self, r: TangentFaults, seed: u64, bar: f32) {
        if r.worst > self.worst {
            (self.worst, self.worst_seed) = (r.worst, seed);
        }
        if r.lonely_worst > self.lonely_worst {
            (self.lonely_worst, self.lonely_seed) = (r.lonely_worst, seed);
        }
        self.items_past += usize::from(r.strict > 0 || r.worst > bar);
        self.strict += r.strict;
        self.faults += r.faults;
        self.corners += r.corners;
        self.lonely += r.lonely;
        self.lonely_strict += r.lonely_strict;
        self.unframed += r.unframed;
    }
}

fn print_row(id: &str, deformity: f32, tag: &str, w: &Worst) {
    println!(
        "{:<34} {deformity:>4}  {:>5.3} s{:<2} {:>5.3} s{:<2} {:>5.1}% s{:<2} {:>5.3} s{:<2} \
         {:>5.3}% s{}",
        format!("{id}{tag}"),
        w.median.0,
        w.median.1,
        w.p90.0,
        w.p90.1,
        100.0 * w.above_2_to_1.0,
        w.above_2_to_1.1,
        w.density.0,
        w.density.1,
        100.0 * w.flipped.0,
        w.flipped.1,
    );
}
