//! Dirty rectangles per chart: a bruise at a cap cut rewrites texels of the band and of the cap
//! beside it (the twins), and the manager reports one rectangle per chart, not one around both;
//! a bruise on the band's u = 0 / 1 seam rewrites both ends of its rows, and the manager reports
//! the two sides, not a rectangle the band's width.

use ripe::presets;
use ripe::stages::ageing::grid::{Grid, NO_CHART};
use ripe::stages::ageing::{Manager, Rect};

fn area(r: &Rect) -> u64 {
    u64::from(r.w) * u64::from(r.h)
}

fn inside(r: &Rect, x: u32, y: u32) -> bool {
    x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h
}

#[test]
fn a_bruise_at_a_cut_reports_a_rectangle_per_chart() {
    const SIZE: u32 = 128;
    let sp = presets::builtin("granny_smith").unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let grid = Grid::new(&metric).unwrap();
    let mut m = Manager::new(&sp, 3, SIZE).unwrap();
    assert_eq!(m.max_dirty_rects(), 2 * grid.charts.len() + 1);
    let whole = m.take_dirty_rects();
    assert_eq!(
        whole,
        vec![Rect {
            x: 0,
            y: 0,
            w: SIZE,
            h: SIZE
        }],
        "a new manager's texture is new everywhere: one whole rectangle"
    );
    assert!(m.take_dirty_rects().is_empty(), "taken once");
    m.seek(8.0).unwrap();
    m.forget_dirty();
    assert_eq!(m.take_dirty(), None, "forgotten for both takes");

    // A band texel with a twin in a cap: the bruise's centre sits at the cut (away from the
    // band's seam at u = 0, where a bruise wraps to the other side of the band's rectangle).
    let s = SIZE as usize;
    let at = (0..grid.len())
        .find(|&i| {
            (s / 4..3 * s / 4).contains(&(i % s))
                && grid.chart[i] == 0
                && grid.owned[i]
                && grid
                    .twin_of(i)
                    .is_some_and(|j| usize::from(grid.chart[j]) >= 1)
        })
        .expect("granny_smith's band meets a cap");
    let (u, v) = (
        ((at % s) as f32 + 0.5) / SIZE as f32,
        ((at / s) as f32 + 0.5) / SIZE as f32,
    );
    let (albedo, height) = (m.albedo().to_vec(), m.height().to_vec());
    m.seed_particles("bruise", u, v, 0.008).unwrap();
    let rects: Vec<Rect> = m.dirty_rects().collect();
    let union = m.take_dirty().unwrap();
    assert!(
        m.take_dirty_rects().is_empty(),
        "take_dirty forgot them too"
    );
    println!("bruise at texel {at} (u {u:.3}, v {v:.3}): rects {rects:?}, union {union:?}");

    // Every rewritten texel lies in a rectangle; the rectangles are disjoint, each within one
    // chart (or outside every chart), and their union is the old single rectangle.
    let mut changed = 0;
    for i in 0..grid.len() {
        if albedo[4 * i..4 * i + 4] == m.albedo()[4 * i..4 * i + 4] && height[i] == m.height()[i] {
            continue;
        }
        changed += 1;
        let (x, y) = ((i % s) as u32, (i / s) as u32);
        let holders = rects.iter().filter(|r| inside(r, x, y)).count();
        assert_eq!(
            holders, 1,
            "texel ({x}, {y}) changed, in {holders} rectangles"
        );
    }
    assert!(changed > 0, "the bruise shows");
    let mut charts_hit = Vec::new();
    for r in &rects {
        let mut seen: Vec<u8> = (r.y..r.y + r.h)
            .flat_map(|y| (r.x..r.x + r.w).map(move |x| (y * SIZE + x) as usize))
            .map(|i| grid.chart[i])
            .filter(|&c| c != NO_CHART)
            .collect();
        seen.sort_unstable();
        seen.dedup();
        assert!(seen.len() <= 1, "{r:?} spans charts {seen:?}");
        charts_hit.extend(seen);
    }
    assert!(
        charts_hit.len() >= 2,
        "a bruise at the cut rewrites the band and the cap: {rects:?}"
    );
    assert_eq!(rects.iter().copied().reduce(|a, b| a.union(b)), Some(union));
    let sum: u64 = rects.iter().map(area).sum();
    println!(
        "texels to upload: {sum} per chart against {} in one rectangle",
        area(&union)
    );
    assert!(
        sum * 2 < area(&union),
        "per chart {sum} texels, one rectangle {}",
        area(&union)
    );
}

#[test]
fn a_bruise_on_the_bands_seam_reports_its_two_sides() {
    const SIZE: u32 = 128;
    let sp = presets::builtin("granny_smith").unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let grid = Grid::new(&metric).unwrap();
    let band = grid.charts[0];
    assert!(band.wraps, "the band wraps around u");
    let mut m = Manager::new(&sp, 3, SIZE).unwrap();
    m.seek(8.0).unwrap();
    m.forget_dirty();
    // The band's first column, half way up it: u = 0 of the sweep, the seam.
    let s = SIZE as usize;
    let y = (band.y0 + band.y1) / 2;
    let at = y as usize * s + band.x0 as usize;
    assert_eq!(grid.chart[at], 0);
    let (u, v) = (
        (band.x0 as f32 + 0.5) / SIZE as f32,
        (y as f32 + 0.5) / SIZE as f32,
    );
    let (albedo, height) = (m.albedo().to_vec(), m.height().to_vec());
    m.seed_particles("bruise", u, v, 0.008).unwrap();
    let rects: Vec<Rect> = m.take_dirty_rects();
    println!("bruise on the seam at (u {u:.3}, v {v:.3}), band {band:?}: rects {rects:?}");

    let mut changed = 0;
    let (mut left, mut right) = (false, false);
    for i in 0..grid.len() {
        if albedo[4 * i..4 * i + 4] == m.albedo()[4 * i..4 * i + 4] && height[i] == m.height()[i] {
            continue;
        }
        changed += 1;
        let (x, y) = ((i % s) as u32, (i / s) as u32);
        if grid.chart[i] == 0 {
            left |= x < band.x0 + 16;
            right |= x + 16 >= band.x1;
        }
        let holders = rects.iter().filter(|r| inside(r, x, y)).count();
        assert_eq!(
            holders, 1,
            "texel ({x}, {y}) changed, in {holders} rectangles"
        );
    }
    assert!(
        changed > 0 && left && right,
        "the bruise wraps across the seam"
    );
    let in_band: Vec<&Rect> = rects
        .iter()
        .filter(|r| grid.chart[(r.y * SIZE + r.x) as usize] == 0)
        .collect();
    assert_eq!(
        in_band.len(),
        2,
        "the band's change as its two sides: {rects:?}"
    );
    let width = band.x1 - band.x0;
    for r in &in_band {
        assert!(
            r.w * 4 < width,
            "{r:?} spans a quarter of the band's {width} columns or more"
        );
    }
    let sum: u64 = rects.iter().map(area).sum();
    let union = rects.iter().copied().reduce(|a, b| a.union(b)).unwrap();
    println!(
        "texels to upload: {sum} in the sides against {} in one rectangle",
        area(&union)
    );
    assert!(sum * 4 < area(&union), "sides {sum}, one {}", area(&union));
}
