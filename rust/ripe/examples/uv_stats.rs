//! UV quality of every built-in preset ([`ripe::stages::shape::uv_stats`]): per species and
//! deformity, over a range of seeds, the LOD0 skin's (parts excluded) median and p90 anisotropy
//! of the UV Jacobian, p99 / median texel density, the share of the surface stretched above 2:1
//! and the share whose UVs are flipped; each figure is the worst over the seeds, with the seed
//! that gave it. `--lods` gives the same per LOD; `--charts` adds the figures per atlas chart,
//! and the layout's cuts and cap sectors; `--tangents` adds, per LOD, how the skin's tangent
//! frames follow its UVs ([`ripe::stages::shape::uv_stats::tangent_faults`] at a bar of
//! `--bar` degrees, 20 unless given): the worst angle where a point's triangles agree (with its
//! seed), the corners past the bar, the vertices without UV area and how far they lie off the
//! frame standing in for theirs, and those left without a frame. `--where` adds, per item (each
//! seed and deformity; `--deformity D` keeps one), where on each body chart its texels are
//! stretched ([`ripe::stages::shape::uv_stats::chart_points`]): binned by how far out they lie
//! (a cap's UV radius over its radius at the cut on that turn, past 1 its ghosts; the band's arc
//! share from the root cut to the tip cut; a branch slot's local `v`, root 0 to tip 1, `v` rows)
//! and, separately, by turn around the body (a slot: around its branch), the area
//! share, the share of the skin's texels stretched past 1.6:1 that lie there (`bad`), the
//! median and p90 anisotropy, the median ratio of the millimetres an atlas unit covers outwards
//! to around (`out/ar`: above 1 stretched along the meridians), the median of the shear's size
//! (degrees off square between those two directions on the surface) and the median density
//! over the skin's. `--overlaps` adds, per item whose LOD 0 skin covers a texel centre of a
//! 512² atlas twice within one chart (a fold the flipped share can miss,
//! [`ripe::stages::shape::uv_stats::texel_overlaps`]), the count per chart.
//!
//! ```text
//! cargo run --release -p ripe --example uv_stats -- [--seeds N] [--first S] [--lods]
//!     [--charts] [--tangents] [--bar DEG] [--where] [--overlaps] [--deformity D] [PRESET_ID...]
//! ```

use ripe::stages::shape::uv_stats::{
    ChartPoint, TangentFaults, UvStats, chart_points, tangent_faults, texel_overlaps, uv_stats,
    weighted_quantile,
};

fn main() {
    let (mut seeds, mut first, mut charts, mut lods, mut tangents, mut bar) =
        (3u64, 0u64, false, false, false, 20.0f32);
    let (mut wheres, mut only_deformity, mut overlaps) = (false, None::<f32>, false);
    let mut only = Vec::new();
    let mut args = std::env::args().skip(1);
    let usage = "usage: uv_stats [--seeds N (1..=1000)] [--first S] [--lods] [--charts] \
                 [--tangents] [--bar DEG] [--where] [--overlaps] [--deformity D] [PRESET_ID...]";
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
            "--deformity" => match args.next().map(|s| s.parse::<f32>()) {
                Some(Ok(d)) if (0.0..=1.0).contains(&d) => only_deformity = Some(d),
                _ => fail("--deformity needs a number from 0 to 1", None),
            },
            "--where" => wheres = true,
            "--overlaps" => overlaps = true,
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
        for deformity in [0.0f32, 0.5, 1.0]
            .into_iter()
            .filter(|d| only_deformity.is_none_or(|o| o == *d))
        {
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
                if overlaps {
                    let lod = &v.lods[0];
                    let skin = &lod.indices[..lod.skin_index_count()];
                    let o = texel_overlaps(lod, skin, &layout, 512);
                    if !o.is_empty() {
                        println!("{id} s{seed} d{deformity}: texel centres covered twice {o:?}");
                    }
                }
                if wheres {
                    let lod = &v.lods[0];
                    let skin = &lod.indices[..lod.skin_index_count()];
                    let s = uv_stats(lod, skin).expect("skin has area");
                    print_where(id, seed, deformity, &s, &chart_points(lod, skin, &layout));
                }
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

/// Texels stretched past this count as `bad` in the `--where` table (issue 10's p90 goal).
const WHERE_BAD: f64 = 1.6;

/// The `--where` table of one item: per body chart, its points binned by how far out they lie
/// and by turn.
fn print_where(id: &str, seed: u64, deformity: f32, s: &UvStats, points: &[ChartPoint]) {
    println!(
        "{id} s{seed} d{deformity}: skin {:.3} / {:.3} / {:.3}; where (chart, bin: area %, \
         bad % of the skin's > {WHERE_BAD}:1, aniso 50 / 90, out/ar 50, |shear| 50 deg, \
         density / skin's 50)",
        s.anisotropy_median, s.anisotropy_p90, s.density_p99_over_median
    );
    let total: f64 = points.iter().map(|p| p.area).sum();
    let bad_total: f64 = points
        .iter()
        .filter(|p| p.anisotropy > WHERE_BAD)
        .map(|p| p.area)
        .sum();
    let mut charts: Vec<u16> = points.iter().map(|p| p.chart).collect();
    charts.sort_unstable();
    charts.dedup();
    let radii = [0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0, f64::INFINITY];
    const TURNS: usize = 8;
    for chart in charts {
        let slot = !(chart == 0 || ripe::stages::atlas::CAP_CHARTS.contains(&chart));
        let name = match chart {
            0 => "band".to_owned(),
            c if slot => format!("slot {c}"),
            c => format!(
                "cap {}",
                if c == ripe::stages::atlas::CAP_CHARTS[0] {
                    "root"
                } else {
                    "tip"
                }
            ),
        };
        let of: Vec<&ChartPoint> = points.iter().filter(|p| p.chart == chart).collect();
        let row = |label: String, bin: Vec<&ChartPoint>| {
            if bin.is_empty() {
                return;
            }
            let area: f64 = bin.iter().map(|p| p.area).sum();
            let bad: f64 = bin
                .iter()
                .filter(|p| p.anisotropy > WHERE_BAD)
                .map(|p| p.area)
                .sum();
            let q = |f: &dyn Fn(&ChartPoint) -> f64, at: f64| {
                let mut v: Vec<(f64, f64)> = bin.iter().map(|p| (f(p), p.area)).collect();
                weighted_quantile(&mut v, at)
            };
            println!(
                "  {name:<8} {label:<11} {:>5.1} {:>5.1}  {:>5.3} {:>5.3}  {:>5.3} {:>5.1}  {:>5.3}",
                100.0 * area / total,
                if bad_total > 0.0 {
                    100.0 * bad / bad_total
                } else {
                    0.0
                },
                q(&|p| p.anisotropy, 0.5),
                q(&|p| p.anisotropy, 0.9),
                libm::exp(q(&|p| libm::log(p.out_over_around), 0.5)),
                q(&|p| p.shear_deg.abs(), 0.5),
                q(&|p| p.density, 0.5) / s.density_median,
            );
        };
        for w in radii.windows(2) {
            let bin = of
                .iter()
                .copied()
                .filter(|p| p.radius >= w[0] && p.radius < w[1])
                .collect();
            let r = if slot { "v" } else { "r" };
            let label = if w[1].is_finite() {
                format!("{r} {:.1}-{:.1}", w[0], w[1])
            } else {
                format!("{r} {:.1}+", w[0])
            };
            row(label, bin);
        }
        for t in 0..TURNS {
            let (lo, hi) = (t as f64 / TURNS as f64, (t + 1) as f64 / TURNS as f64);
            let bin = of
                .iter()
                .copied()
                .filter(|p| p.turn >= lo && p.turn < hi)
                .collect();
            row(format!("u {lo:.3}-{hi:.3}"), bin);
        }
    }
}
