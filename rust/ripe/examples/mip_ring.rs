//! # The live mip chain at the cap cuts: is there a ring at far mips?
//!
//! Each body chart (band, caps) holds a ghost margin of 3/128 atlas units past its cut, so a
//! texture sample at the cut reads the chart's own colours. At mip level `k` a texel averages a
//! `2^k`-texel block; once the block is wider than the ghost margin, a block at the cut also
//! averages texels outside every chart (the gutter: the base colour, never aged). This prints,
//! per level, how far such blocks' colour lies from the colour of their chart's texels alone
//! (box filter in linear light, as the Unity layer's `MipFilter`), for a fresh and an aged item,
//! beside the typical colour step between neighbouring texels of that level inside the band.
//!
//! `cargo run --release -p ripe --example mip_ring -- [species=granny_smith] [size=256] [day=40]`

use ripe::presets;
use ripe::stages::ageing::Manager;
use ripe::stages::ageing::grid::{CAP_INDEX, Grid, NO_CHART};

fn to_linear(c: u8) -> f64 {
    let v = f64::from(c) / 255.0;
    if v <= 0.04045 {
        v / 12.92
    } else {
        libm::pow((v + 0.055) / 1.055, 2.4)
    }
}

fn to_srgb255(l: f64) -> f64 {
    let v = if l <= 0.003_130_8 {
        12.92 * l
    } else {
        1.055 * libm::pow(l, 1.0 / 2.4) - 0.055
    };
    255.0 * v.clamp(0.0, 1.0)
}

/// Linear-light mean colour of the texels `ids`.
fn mean(albedo: &[u8], ids: &[usize]) -> [f64; 3] {
    let mut s = [0.0; 3];
    for &i in ids {
        for c in 0..3 {
            s[c] += to_linear(albedo[4 * i + c]);
        }
    }
    s.map(|x| x / ids.len().max(1) as f64)
}

fn step(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3)
        .map(|c| (to_srgb255(a[c]) - to_srgb255(b[c])).abs())
        .fold(0.0, f64::max)
}

fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn report(label: &str, grid: &Grid, albedo: &[u8]) {
    let s = grid.size as usize;
    let mut k = 1;
    while (1usize << k) <= s / 4 {
        let b = 1usize << k;
        let (mut ring, mut inner) = (Vec::new(), Vec::new());
        let blocks = s / b;
        let block_ids = |bx: usize, by: usize| -> Vec<usize> {
            (0..b)
                .flat_map(|j| (0..b).map(move |i| (by * b + j) * s + bx * b + i))
                .collect()
        };
        for by in 0..blocks {
            for bx in 0..blocks {
                let ids = block_ids(bx, by);
                // Body charts: the band (0) and the caps (past the branch slots).
                let owned: Vec<usize> = ids
                    .iter()
                    .copied()
                    .filter(|&i| {
                        let c = usize::from(grid.chart[i]);
                        grid.owned[i] && (c == 0 || c == CAP_INDEX || c == CAP_INDEX + 1)
                    })
                    .collect();
                if owned.is_empty() {
                    continue;
                }
                let c = grid.chart[owned[0]];
                let gutter = ids.iter().any(|&i| grid.chart[i] == NO_CHART);
                let own_chart: Vec<usize> = ids
                    .iter()
                    .copied()
                    .filter(|&i| grid.chart[i] == c)
                    .collect();
                let all = mean(albedo, &ids);
                if gutter {
                    ring.push(step(all, mean(albedo, &own_chart)));
                } else if c == 0 && bx + 1 < blocks {
                    // The natural step to the next block along u inside the band.
                    let next = block_ids(bx + 1, by);
                    if next.iter().all(|&i| grid.chart[i] == 0) {
                        inner.push(step(all, mean(albedo, &next)));
                    }
                }
            }
        }
        let n = ring.len();
        let (p50, p95, max) = (
            quantile(&mut ring, 0.5),
            quantile(&mut ring, 0.95),
            quantile(&mut ring, 1.0),
        );
        let (i50, i95) = (quantile(&mut inner, 0.5), quantile(&mut inner, 0.95));
        let ghost = 3.0 * s as f64 / 128.0 / b as f64;
        println!(
            "{label} level {k} ({}², ghost {ghost:.2} texels): {n} blocks at a chart rim meet the gutter, colour off their chart's own by p50 {p50:.1} p95 {p95:.1} max {max:.1} (sRGB units of 255); neighbouring band texels differ by p50 {i50:.1} p95 {i95:.1}",
            s / b
        );
        k += 1;
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let id = args.first().map_or("granny_smith", String::as_str);
    let size: u32 = args.get(1).map_or(256, |a| a.parse().expect("size"));
    let day: f32 = args.get(2).map_or(40.0, |a| a.parse().expect("day"));
    let sp = presets::builtin(id).expect("a built-in species");
    let metric = ripe::stages::shape::surface_metric(&sp, size).expect("metric");
    let grid = Grid::new(&metric).expect("grid");
    let mut m = Manager::new(&sp, 3, size).expect("manager");
    report(&format!("{id} {size}² day 0"), &grid, m.albedo());
    m.seek(day).expect("seek");
    report(&format!("{id} {size}² day {day}"), &grid, m.albedo());
}
