//! # The texel grid: charts, neighbours across the seam, physical edge lengths
//!
//! The atlas texture of [`crate::atlas`], in the species' layout that the metric carries, as a
//! graph for the front propagation: each texel belongs to at most one chart; its 8 neighbours wrap
//! around `u` *within its chart* (the body chart wraps across its rectangle's width, branch charts
//! inside their slot) and stop at the chart's ends in `v`. Edge lengths are in millimetres of surface from a [`SurfaceMetric`], so a front
//! moving at a speed in mm per day moves at that speed wherever the UVs are stretched. Near a pole
//! the texel width around `u` tends to 0; it is clamped to [`POLE_CLAMP`] times the width along `v`
//! so that the graph keeps meaningful distances there.
//!
//! Each texel also gets a position in millimetres on a *surface of revolution recovered from the
//! metric* ([`Grid::pos`]): per chart column, `z` is the running sum of the texel lengths along
//! `v`, the radius is the chart's circumference at that row (texels around × mm per texel) over
//! 2π, and the angle is 2π·local `u`. Noise evaluated there is seamless around `u`, has the same
//! scale in mm everywhere and degrades gracefully at the poles, whatever the atlas layout
//! (it needs only each chart's rectangle and the metric).
//!
//! **Cap charts.** With a layout that has caps ([`atlas::Caps`]) the body is three charts: the
//! band (wrapping around `u`) and two caps (squares that do not wrap). A body texel knows its
//! body point ([`Grid::local_uv`]: turn and sweep `v`, wherever the texel lies), whether its
//! chart owns it or holds it as a ghost past the cut ([`Grid::owned`]), and, near a cut, its
//! twin: the texel of the other chart at the same surface point ([`Grid::twin`]); a cap that is
//! a sector ([`atlas::Caps::sector`]) also twins the texels along its seam with their copies in
//! the wedge past the other edge. Positions come
//! from the metric (`body_positions`: the same surface of revolution for band and caps, so noise
//! is continuous across the cut). Fronts cross a cut through the twins (see
//! [`super::propagation`]); spontaneous particles land only on owned texels, and a child
//! whose landing texel is a ghost lands on its twin.
//!
//! [`Grid::ring`] lists the 8 neighbours in counter-clockwise order (E, NE, N, NW, W, SW, S, SE;
//! "N" is `+v`) for the fast-marching updates of [`super::propagation`].

use crate::atlas::{self, SurfaceMetric};
use crate::{Error, Result};

/// Smallest `mm_per_texel_u / mm_per_texel_v` ratio kept near poles.
pub const POLE_CLAMP: f32 = 0.05;
/// Marks a texel outside every chart.
pub const NO_CHART: u8 = u8::MAX;

/// Texel rectangle of one chart: columns `x0..x1`, rows `y0..y1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChartTexels {
    /// First column.
    pub x0: u32,
    /// One past the last column.
    pub x1: u32,
    /// First row.
    pub y0: u32,
    /// One past the last row.
    pub y1: u32,
    /// Whether the chart wraps around in `x` (the band and branch slots; caps do not).
    pub wraps: bool,
}

/// The texel graph of one texture size on one surface.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Texture edge in texels.
    pub size: u32,
    /// Chart of each texel ([`NO_CHART`] outside every chart).
    pub chart: Vec<u8>,
    /// Texel rectangles of the charts, indexed by chart id.
    pub charts: Vec<ChartTexels>,
    /// Per texel: mm per step around `u` (clamped near poles) and along `v`, side by side (one
    /// load serves a texel's whole neighbourhood).
    pub edge: Vec<[f32; 2]>,
    /// Per texel, in texel order: the running sum in mm² (`f64`, added one texel after the
    /// other) of the areas ([`Grid::area`]) of the owned texels up to and including it, for
    /// area-uniform sampling ([`Grid::texel_by_area`]); a texel that is not owned adds nothing.
    pub area_cum: Vec<f64>,
    /// Per texel: its position in mm on the surface of revolution recovered from the metric
    /// (see the module doc); charts are set 1 m apart so that their noise differs.
    pub pos: Vec<[f32; 3]>,
    /// The atlas layout the charts come from (the metric's).
    pub layout: atlas::Layout,
    /// Per texel: chart-local `(u, v)` of its centre; for body texels (band or cap) the body
    /// point, turn around and sweep `v` along ([`Grid::local_uv`]).
    pub local: Vec<[f32; 2]>,
    /// Per texel: whether its chart owns it (the mesh maps that surface there) rather than
    /// holding it as a ghost past a cut; false outside every chart.
    pub owned: Vec<bool>,
    /// Per texel: the texel of the other body chart at the same surface point, near a cut
    /// ([`NO_TWIN`] elsewhere).
    pub twin: Vec<u32>,
    /// Per texel: the body's radius there in mm ([`super::surface::SurfacePoint::r`]).
    pub radius: Vec<f32>,
}

/// Marks a texel without a twin.
pub const NO_TWIN: u32 = u32::MAX;
/// Index in [`Grid::charts`] of the root cap's chart (the tip cap's follows), when the layout
/// has caps.
pub const CAP_INDEX: usize = atlas::BRANCH_SLOTS as usize + 1;

/// Texel offsets `(dx, dy)` of [`Grid::ring`]'s entries, counter-clockwise from `+u`.
pub const RING: [(i8, i8); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];
/// A missing [`Grid::ring`] entry (past a chart's `v` end).
pub const NONE: usize = usize::MAX;

impl Grid {
    /// Builds the grid for `metric` (whose `size` is the texture edge).
    pub fn new(metric: &SurfaceMetric) -> Result<Grid> {
        let size = metric.size;
        let n = size as usize * size as usize;
        if metric.mm_per_texel_u.len() != n || metric.mm_per_texel_v.len() != n {
            return Err(Error::argument(
                "metric",
                format!(
                    "needs {n} texels per array for size {size} (got {} and {})",
                    metric.mm_per_texel_u.len(),
                    metric.mm_per_texel_v.len()
                ),
            ));
        }
        let layout = metric.layout.clone();
        let mut ids: Vec<u16> = (0..=atlas::BRANCH_SLOTS).collect();
        if layout.caps.is_some() {
            ids.extend(atlas::CAP_CHARTS);
        }
        let mut charts = Vec::new();
        for &c in &ids {
            let r = layout.chart_rect(c);
            let lo = |a: f32| ((a * size as f32 - 0.5).ceil().max(0.0)) as u32;
            let hi = |a: f32| (((a * size as f32 - 0.5).floor() + 1.0).max(0.0) as u32).min(size);
            charts.push(ChartTexels {
                x0: lo(r.u0),
                x1: hi(r.u1),
                y0: lo(r.v0),
                y1: hi(r.v1),
                wraps: c <= atlas::BRANCH_SLOTS,
            });
        }
        if let Some(p) = &metric.body_positions
            && p.len() != n
        {
            return Err(Error::argument(
                "metric.body_positions",
                format!("needs {n} texels for size {size} (got {})", p.len()),
            ));
        }
        if layout.caps.is_some() && metric.body_positions.is_none() {
            return Err(Error::argument(
                "metric.body_positions",
                "a layout with cap charts needs the body's positions (surface_metric gives them)",
            ));
        }
        let mut chart = vec![NO_CHART; n];
        for (c, t) in charts.iter().enumerate() {
            for y in t.y0..t.y1 {
                for x in t.x0..t.x1 {
                    // At small sizes the gap between two charts can fall inside one texel: the
                    // first chart keeps it.
                    let k = &mut chart[y as usize * size as usize + x as usize];
                    if *k == NO_CHART {
                        *k = c as u8;
                    }
                }
            }
        }
        let mut edge = Vec::with_capacity(n);
        let sizes = metric.mm_per_texel_u.iter().zip(&metric.mm_per_texel_v);
        for (i, (&u, &v)) in sizes.enumerate() {
            if !(u.is_finite() && v.is_finite() && u >= 0.0 && v > 0.0) {
                return Err(Error::argument(
                    "metric",
                    format!("texel {i} has sizes ({u}, {v}) mm; need finite, u >= 0, v > 0"),
                ));
            }
            let u = u.max(POLE_CLAMP * v);
            edge.push([u, v]);
        }
        let (mut pos, mut radius) = positions(metric, &charts, &chart);
        let s = size as usize;
        let mut local = vec![[0.0f32; 2]; n];
        let mut owned = vec![false; n];
        let mut area_cum = Vec::with_capacity(n);
        let mut total = 0.0f64;
        for i in 0..n {
            let uv = [
                ((i % s) as f32 + 0.5) / s as f32,
                ((i / s) as f32 + 0.5) / s as f32,
            ];
            let c = chart[i];
            let id = if c == NO_CHART {
                0
            } else {
                ids[usize::from(c)]
            };
            let at = if c == NO_CHART {
                // Outside every chart: the nearest point of the body rectangle.
                let b = layout.body;
                [uv[0].clamp(b.u0, b.u1), uv[1].clamp(b.v0, b.v1)]
            } else {
                uv
            };
            let (l, own) = match layout.atlas_to_body(id, at) {
                Some((u, v, own)) => ([u, v], own),
                None => {
                    let l = layout.chart_rect(id).to_local(at);
                    ([l[0].clamp(0.0, 1.0), l[1].clamp(0.0, 1.0)], true)
                }
            };
            local[i] = l;
            owned[i] = own && c != NO_CHART;
            // Over the texels particles land on: a ghost's sizes can be wild (the midline of a
            // sector cap's wedge, where the turn jumps), and it never takes a particle.
            if owned[i] {
                total += f64::from(edge[i][0] * edge[i][1]);
            }
            area_cum.push(total);
        }
        if let Some(body) = &metric.body_positions {
            for i in 0..n {
                let c = chart[i];
                if c == 0 || (c != NO_CHART && usize::from(c) >= CAP_INDEX) {
                    pos[i] = body[i];
                    radius[i] = (body[i][0] * body[i][0] + body[i][1] * body[i][1]).sqrt();
                }
            }
        }
        let twin = twins(&layout, size, &chart, &local);
        Ok(Grid {
            size,
            chart,
            charts,
            edge,
            area_cum,
            pos,
            layout,
            local,
            owned,
            twin,
            radius,
        })
    }

    /// The texels of the other body charts (band, caps) at body texel `i`'s body point, where
    /// their rectangles hold it (none without caps, or for a texel off the body).
    pub fn body_counterparts(&self, i: usize) -> Vec<usize> {
        let c = self.chart[i];
        let on_body = c == 0 || (c != NO_CHART && usize::from(c) >= CAP_INDEX);
        if self.layout.caps.is_none() || !on_body {
            return Vec::new();
        }
        let [u, v] = self.local[i];
        let charts = [
            (0u8, atlas::BodyChart::Band),
            (CAP_INDEX as u8, atlas::BodyChart::Cap(0)),
            (CAP_INDEX as u8 + 1, atlas::BodyChart::Cap(1)),
        ];
        let s = self.size as f32;
        charts
            .iter()
            .filter(|&&(k, _)| k != c)
            .filter_map(|&(k, chart)| {
                let uv = self.layout.body_to_atlas(chart, u, v);
                if !(uv[0] >= 0.0 && uv[1] >= 0.0 && uv[0] < 1.0 && uv[1] < 1.0) {
                    return None;
                }
                let x = ((uv[0] * s) as u32).min(self.size - 1) as usize;
                let y = ((uv[1] * s) as u32).min(self.size - 1) as usize;
                let j = y * self.size as usize + x;
                (self.chart[j] == k).then_some(j)
            })
            .collect()
    }

    /// The twin of texel `i` ([`Grid::twin`]), if it has one.
    #[inline]
    pub fn twin_of(&self, i: usize) -> Option<usize> {
        let t = self.twin[i];
        (t != NO_TWIN).then_some(t as usize)
    }

    /// The 8 neighbours of texel `i` in [`RING`] order ([`NONE`] past a chart's `v` end, all
    /// [`NONE`] outside every chart).
    #[inline]
    pub fn ring(&self, i: usize) -> [usize; 8] {
        let mut r = [NONE; 8];
        let c = self.chart[i];
        if c == NO_CHART {
            return r;
        }
        let t = self.charts[usize::from(c)];
        let s = self.size as usize;
        let (x, y) = (i % s, i / s);
        // Past a non-wrapping chart's side there is no neighbour.
        let left = if x as u32 == t.x0 {
            if t.wraps { t.x1 as usize - 1 } else { NONE }
        } else {
            x - 1
        };
        let right = if x as u32 + 1 == t.x1 {
            if t.wraps { t.x0 as usize } else { NONE }
        } else {
            x + 1
        };
        let row = y * s;
        let at = |row: usize, x: usize| if x == NONE { NONE } else { row + x };
        r[0] = at(row, right);
        r[4] = at(row, left);
        if (y as u32) + 1 < t.y1 {
            let up = row + s;
            r[1] = at(up, right);
            r[2] = up + x;
            r[3] = at(up, left);
        }
        if y as u32 > t.y0 {
            let dn = row - s;
            r[5] = at(dn, left);
            r[6] = dn + x;
            r[7] = at(dn, right);
        }
        r
    }

    /// mm per texel step around `u` at texel `i`.
    #[inline]
    pub fn mm_u(&self, i: usize) -> f32 {
        self.edge[i][0]
    }

    /// mm per texel step along `v` at texel `i`.
    #[inline]
    pub fn mm_v(&self, i: usize) -> f32 {
        self.edge[i][1]
    }

    /// Area of texel `i` in mm².
    #[inline]
    pub fn area(&self, i: usize) -> f32 {
        self.edge[i][0] * self.edge[i][1]
    }

    /// Total area in mm² of the owned texels (the last of [`Grid::area_cum`]).
    pub fn owned_area(&self) -> f64 {
        self.area_cum.last().copied().unwrap_or(0.0)
    }

    /// The owned texel at fraction `x ∈ [0, 1)` of the owned texels' area in texel order: for
    /// `x` uniform, every owned texel with probability its area over the owned area (area-uniform
    /// sampling of the surface, whatever the texels' sizes), by binary search in
    /// [`Grid::area_cum`]. `None` when no texel is owned, or `x` is out of range.
    #[inline]
    pub fn texel_by_area(&self, x: f64) -> Option<usize> {
        let at = x * self.owned_area();
        // The first texel whose running sum passes `at`: a texel that adds nothing repeats the
        // sum before it, so it is never the first to pass.
        let k = self.area_cum.partition_point(|&c| c <= at);
        (k < self.area_cum.len() && x >= 0.0).then_some(k)
    }

    /// Number of texels.
    pub fn len(&self) -> usize {
        self.chart.len()
    }

    /// Whether the grid has no texels.
    pub fn is_empty(&self) -> bool {
        self.chart.is_empty()
    }

    /// Chart-local `(u, v)` of a texel's centre; for a body texel, band or cap, the body point
    /// (turn around, sweep `v` along) wherever the texel lies. Outside every chart, the nearest
    /// point of the body rectangle's (which repeats the body's edge into the gutters).
    #[inline]
    pub fn local_uv(&self, i: usize) -> (f32, f32) {
        let l = self.local[i];
        (l[0], l[1])
    }

    /// Whether texel `i` is owned by its chart ([`Grid::owned`]).
    #[inline]
    pub fn is_owned(&self, i: usize) -> bool {
        self.owned[i]
    }

    /// The texel at atlas `(u, v)`, if it lies in a chart.
    pub fn texel_at(&self, u: f32, v: f32) -> Option<usize> {
        let s = self.size as f32;
        let x = ((u * s) as u32).min(self.size - 1);
        let y = ((v * s) as u32).min(self.size - 1);
        let i = y as usize * self.size as usize + x as usize;
        (self.chart[i] != NO_CHART).then_some(i)
    }

    /// Texel `(x + dx, y + dy)` in the same chart, wrapping around `u`; `None` past a `v` end.
    #[inline]
    pub fn offset(&self, i: usize, dx: i64, dy: i64) -> Option<usize> {
        let c = self.chart[i];
        if c == NO_CHART {
            return None;
        }
        let t = self.charts[usize::from(c)];
        let s = self.size as usize;
        let (x, y) = ((i % s) as i64, (i / s) as i64);
        // Offsets beyond the texture mean the same as the texture's size (no overflow).
        let lim = i64::from(self.size);
        let (dx, dy) = (dx.clamp(-lim, lim), dy.clamp(-lim - 1, lim + 1));
        let ny = y + dy;
        if ny < i64::from(t.y0) || ny >= i64::from(t.y1) {
            return None;
        }
        let w = i64::from(t.x1 - t.x0);
        let nx = if t.wraps {
            i64::from(t.x0) + (x + dx - i64::from(t.x0)).rem_euclid(w)
        } else {
            let nx = x + dx;
            if nx < i64::from(t.x0) || nx >= i64::from(t.x1) {
                return None;
            }
            nx
        };
        Some(ny as usize * s + nx as usize)
    }

    /// Calls `f(neighbour, mm)` for the 8 neighbours of texel `i` within its chart.
    #[inline]
    pub fn neighbours(&self, i: usize, mut f: impl FnMut(usize, f32)) {
        let c = self.chart[i];
        if c == NO_CHART {
            return;
        }
        let t = self.charts[usize::from(c)];
        let s = self.size as usize;
        let (x, y) = (i % s, i / s);
        let left = if x as u32 == t.x0 {
            t.x1 - 1
        } else {
            x as u32 - 1
        } as usize;
        let right = if x as u32 + 1 == t.x1 {
            t.x0
        } else {
            x as u32 + 1
        } as usize;
        let [mu, mv] = self.edge[i];
        let md = (mu * mu + mv * mv).sqrt();
        // A non-wrapping chart has no neighbour past its sides.
        let has_left = t.wraps || x as u32 > t.x0;
        let has_right = t.wraps || x as u32 + 1 < t.x1;
        let mut row = |r: usize, straight: f32, diagonal: f32| {
            if has_left {
                f(r + left, diagonal);
            }
            if has_right {
                f(r + right, diagonal);
            }
            if straight > 0.0 {
                f(r + x, straight);
            }
        };
        row(y * s, 0.0, mu);
        if y as u32 > t.y0 {
            row((y - 1) * s, mv, md);
        }
        if (y as u32) + 1 < t.y1 {
            row((y + 1) * s, mv, md);
        }
    }
}

/// The twins of the body texels near a cut: a band texel within [`atlas::GHOST`] of a cut (on
/// either side) is tied to the cap texel at its body point, a cap texel within it to the band
/// texel at its body point (when the band's rectangle holds that point). A texel in the wedge
/// past a sector cap ([`atlas::Caps::sector`]) is tied to the cap's own texel at its body point,
/// across the sector's nearer edge.
fn twins(layout: &atlas::Layout, size: u32, chart: &[u8], local: &[[f32; 2]]) -> Vec<u32> {
    let n = chart.len();
    let mut twin = vec![NO_TWIN; n];
    let Some(caps) = &layout.caps else {
        return twin;
    };
    let ghost = atlas::GHOST / caps.length;
    let texel_at = |uv: [f32; 2]| -> Option<usize> {
        let s = size as f32;
        if !(uv[0] >= 0.0 && uv[1] >= 0.0 && uv[0] < 1.0 && uv[1] < 1.0) {
            return None;
        }
        let x = ((uv[0] * s) as u32).min(size - 1);
        let y = ((uv[1] * s) as u32).min(size - 1);
        Some(y as usize * size as usize + x as usize)
    };
    for i in 0..n {
        let c = chart[i];
        if c == NO_CHART || (c != 0 && usize::from(c) < CAP_INDEX) {
            continue;
        }
        let [u, v] = local[i];
        let a = caps.arc_at(v);
        let target = if c == 0 {
            let k = if a < caps.cut[0] + ghost {
                0
            } else if a > caps.cut[1] - ghost {
                1
            } else {
                continue;
            };
            // Past a pole the band's ghost rows repeat it: no twin there.
            if v <= 0.0 || v >= 1.0 {
                continue;
            }
            (texel_at(caps.cap_to_atlas(k, u, v)), CAP_INDEX + k)
        } else {
            let k = usize::from(c) - CAP_INDEX;
            let s = size as usize;
            let at = [
                ((i % s) as f32 + 0.5) / size as f32,
                ((i / s) as f32 + 0.5) / size as f32,
            ];
            let near = if k == 0 {
                a > caps.cut[0] - ghost
            } else {
                a < caps.cut[1] + ghost
            };
            let inside = if k == 0 {
                a < caps.cut[0]
            } else {
                a > caps.cut[1]
            };
            // Next to a sector cap's seam (and not at its cut, whose twins are the band's): the
            // same surface point across the seam, in the same chart.
            let seam = if !inside || (near && caps.in_sector(k, at)) {
                None
            } else {
                caps.across_seam(k, at)
            };
            if let Some(to) = seam {
                if let Some(j) = texel_at(to).filter(|&j| chart[j] == c && j != i) {
                    twin[i] = j as u32;
                }
                continue;
            }
            if !near || a < caps.band_arc[0] || a > caps.band_arc[1] {
                continue;
            }
            (
                texel_at(layout.body_to_atlas(atlas::BodyChart::Band, u, v)),
                0,
            )
        };
        if let (Some(j), want) = target
            && usize::from(chart[j]) == want
            && chart[j] != NO_CHART
        {
            twin[i] = j as u32;
        }
    }
    twin
}

/// Positions on the surface of revolution recovered from the metric (module doc), and the
/// radius at each.
fn positions(
    metric: &SurfaceMetric,
    charts: &[ChartTexels],
    chart: &[u8],
) -> (Vec<[f32; 3]>, Vec<f32>) {
    let s = metric.size as usize;
    let mut pos = vec![[0.0f32; 3]; s * s];
    let mut radius = vec![0.0f32; s * s];
    for (c, t) in charts.iter().enumerate() {
        let w = (t.x1 - t.x0) as usize;
        if w == 0 {
            continue;
        }
        // Caps are the body's: no offset.
        let off = if c >= CAP_INDEX {
            0.0
        } else {
            c as f32 * 1000.0
        };
        for x in t.x0 as usize..t.x1 as usize {
            let th = std::f32::consts::TAU * ((x - t.x0 as usize) as f32 + 0.5) / w as f32;
            let (sn, cs) = libm::sincosf(th);
            let mut z = 0.0f32;
            for y in t.y0 as usize..t.y1 as usize {
                let i = y * s + x;
                if chart[i] != c as u8 {
                    continue;
                }
                let mv = metric.mm_per_texel_v[i];
                z += 0.5 * mv;
                let r = w as f32 * metric.mm_per_texel_u[i] / std::f32::consts::TAU;
                pos[i] = [r * cs + off, r * sn, z];
                radius[i] = r;
                z += 0.5 * mv;
            }
        }
    }
    // Outside every chart: the body's width (what a gutter's surface point takes).
    let w = charts.first().map_or(0, |t| t.x1 - t.x0) as f32;
    for (i, &c) in chart.iter().enumerate() {
        if c == NO_CHART {
            radius[i] = w * metric.mm_per_texel_u[i] / std::f32::consts::TAU;
        }
    }
    (pos, radius)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_wraps_around_u_and_stops_at_v_ends() {
        let g = Grid::new(&SurfaceMetric::uniform(64, 1.0, 1.0)).unwrap();
        let body = g.charts[0];
        assert_eq!((body.x0, body.x1, body.y0), (0, 64, 0));
        // Texel (0, 5): its left neighbour is (63, 5).
        let i = 5 * 64;
        let mut nb = Vec::new();
        g.neighbours(i, |j, _| nb.push(j));
        assert!(nb.contains(&(5 * 64 + 63)));
        assert_eq!(nb.len(), 8);
        // Row 0 has no row below.
        let mut nb0 = Vec::new();
        g.neighbours(3, |j, _| nb0.push(j));
        assert_eq!(nb0.len(), 5);
        // Branch slots wrap within their slot.
        let b = g.charts[1];
        let i = b.y0 as usize * 64 + b.x0 as usize;
        assert_eq!(
            g.offset(i, -1, 0),
            Some(b.y0 as usize * 64 + b.x1 as usize - 1)
        );
    }

    #[test]
    fn a_species_layout_wraps_within_its_body_rectangle() {
        // A banana-like layout: the body is 46 texels wide at 128², so its u seam joins column 45
        // to column 0 and the columns right of it belong to no chart.
        let mut m = SurfaceMetric::uniform(128, 1.0, 1.0);
        m.layout = atlas::Layout::for_body(0.11, 0.22);
        let g = Grid::new(&m).unwrap();
        let body = g.charts[0];
        let w = (m.layout.body.u1 * 128.0) as u32;
        assert_eq!((body.x0, body.x1, body.y0), (0, w, 0));
        let full = Grid::new(&SurfaceMetric::uniform(128, 1.0, 1.0)).unwrap();
        assert_eq!(body.y1, full.charts[0].y1);
        let i = 7 * 128;
        assert_eq!(g.ring(i)[4], 7 * 128 + w as usize - 1);
        assert_eq!(g.ring(7 * 128 + w as usize - 1)[0], i);
        assert_eq!(g.chart[7 * 128 + w as usize], NO_CHART);
        // Chart-local coordinates span the body rectangle.
        let (u, v) = g.local_uv(7 * 128 + w as usize - 1);
        assert!(u > 0.98 && v > 0.0 && v < 0.1, "{u} {v}");
        // The recovered circumference is the rectangle's width in texels times their size.
        let p = g.pos[i];
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        assert!((r - w as f32 / std::f32::consts::TAU).abs() < 1e-3, "{r}");
    }

    #[test]
    fn texels_by_area_follow_their_areas_whatever_the_largest() {
        // One texel 500 times the others' area (a cap's pole at 512²), in an atlas whose
        // texels outside every chart and ghosts add nothing.
        let mut m = SurfaceMetric::uniform(32, 1.0, 1.0);
        let big = 20 * 32 + 7;
        m.mm_per_texel_u[big] = 500.0;
        let g = Grid::new(&m).unwrap();
        assert!(g.is_owned(big));
        let owned: Vec<usize> = (0..g.len()).filter(|&i| g.is_owned(i)).collect();
        let total: f64 = owned.iter().map(|&i| f64::from(g.area(i))).sum();
        assert!((g.owned_area() - total).abs() < 1e-9 * total);
        // Evenly spread fractions: each owned texel takes its share of them, none is lost.
        let n = 1_000_000usize;
        let mut hits = vec![0usize; g.len()];
        for k in 0..n {
            let i = g.texel_by_area((k as f64 + 0.5) / n as f64).unwrap();
            assert!(g.is_owned(i), "texel {i} is not owned");
            hits[i] += 1;
        }
        for &i in &owned {
            let want = n as f64 * f64::from(g.area(i)) / total;
            assert!(
                (hits[i] as f64 - want).abs() <= 1.0,
                "texel {i}: {} of {n}, want {want}",
                hits[i]
            );
        }
        assert_eq!(g.texel_by_area(1.0), None);
        assert_eq!(g.texel_by_area(-0.1), None);
    }

    #[test]
    fn bad_metric_is_an_argument_error() {
        let mut m = SurfaceMetric::uniform(8, 1.0, 1.0);
        m.mm_per_texel_v[3] = f32::NAN;
        assert!(matches!(
            Grid::new(&m),
            Err(Error::Argument { name: "metric", .. })
        ));
        m.mm_per_texel_v.pop();
        assert!(Grid::new(&m).is_err());
    }
}
