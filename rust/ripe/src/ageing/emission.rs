//! # Emission (paper §III-B steps 1–3): how many new particles, and where
//!
//! In a step `(t0, t1]` overlapping the p-system's active window by `(a, b]`:
//! `n_s ~ Poisson(spontaneous_per_day · (b − a))` particles appear anywhere the emission mask ×
//! probability map allows, uniformly per unit *area*: each try draws an owned texel with
//! probability its area over the owned surface's ([`Grid::texel_by_area`], so neither the atlas
//! size nor a texel far larger than the rest loses a particle) and keeps it with the map's
//! probability; `n_p ~ Poisson(rate_per_day · particles · (b − a))`
//! are emitted by existing particles chosen uniformly, landing uniformly in a disc of
//! `distance_mm` on the surface around the parent (converted to texels with the parent's metric,
//! wrapping around `u` within the chart) and kept with the map's probability. Each new particle is
//! born at a uniform time in `(a, b]` and queued on the front. Initial particles are placed at
//! the p-system's start. A landing rejected by the map is lost (that is what the map means);
//! a spontaneous particle gets [`SPONTANEOUS_TRIES`] tries to find an allowed, free texel.
//!
//! An item's p-systems land on its own skin ([`Landing`]: the texels its LOD 0 covers, by the
//! mesh's area there), at the body's rate plus its branches' share by area; a species' run
//! without an item (no mesh) lands on every owned texel by the grid's area.

use crate::rng::{RngCore, unit_f32};

use super::grid::Grid;
use super::psystem::PSystem;

/// Tries a spontaneous or initial particle gets to land on an allowed texel.
pub const SPONTANEOUS_TRIES: u32 = 64;
/// Most particles of each kind (spontaneous, from parents) one p-system emits in one step;
/// a rate asking for more is held at this (a guard against absurd presets).
pub const MAX_EMISSIONS_PER_STEP: u32 = 65_536;

/// A Poisson draw (Knuth's product method; a normal approximation above λ = 30).
pub fn poisson(rng: &mut impl RngCore, lambda: f32) -> u32 {
    if lambda <= 0.0 || !lambda.is_finite() {
        return 0;
    }
    if lambda > 30.0 {
        // Box–Muller.
        let u1 = unit_f32(rng).max(1e-7);
        let u2 = unit_f32(rng);
        let z = (-2.0 * libm::logf(u1)).sqrt() * libm::cosf(std::f32::consts::TAU * u2);
        return (lambda + lambda.sqrt() * z).round().max(0.0) as u32;
    }
    let l = libm::expf(-lambda);
    let mut k = 0u32;
    let mut p = 1.0f32;
    loop {
        p *= unit_f32(rng);
        if p <= l {
            return k;
        }
        k += 1;
    }
}

/// Where one item's particles land, and how much of its skin each texel is.
///
/// The species' grid owns every branch slot's texels, whether an item fills the slot or not,
/// and measures a slot's texels on the species' nominal branch, not the item's: by the grid's
/// area a Fuji without a growth lost the slots' share of its spots (16 % of the owned area),
/// and a Fuji whose twin is a quarter of its skin gave the twin 5 % of them. An item's
/// `Landing` holds, per owned texel ([`Grid::is_owned`]) whose centre one of its LOD 0 skin
/// triangles covers in UV, the real area of skin there: the texel's UV area times the
/// triangle's mm² per unit of UV. A spontaneous or initial particle lands by that area
/// ([`Landing::texel_by_area`]), so anywhere on the item's skin alike and never on a texel
/// the item does not show; a child that lands past the item's texels is lost, as one the
/// emission map rejects.
///
/// The rate is the body's: an item's spontaneous rate (and its initial particles) is the
/// spec's times `1 +` [`Landing::branch_share`], the area of its branches over its body's, so
/// spots per cm² of skin do not depend on whether an item has a branch.
///
/// Areas are kept quantised to 16 bits against the largest texel's (`size²` × 2 bytes, 128 KiB
/// at 256², and one `f64` a row).
#[derive(Debug, Clone, PartialEq)]
pub struct Landing {
    size: u32,
    /// Per texel: its area as a share of the largest texel's, in 1/65535 (0: not the item's).
    weight: Vec<u16>,
    /// Per row: the sum of [`Landing::weight`] over the rows up to and including it.
    row_cum: Vec<f64>,
    texels: usize,
    area_mm2: f64,
    branch_share: f32,
}

/// An item's rate is at most this many times the spec's (a body that is a sliver of a branch's
/// size is not an apple; the bound keeps a broken mesh from asking for absurd rates).
pub const MAX_BRANCH_SHARE: f32 = 4.0;

impl Landing {
    /// The landing of item `mesh` (its LOD 0, its UVs in `grid`'s atlas) on `grid`. Triangles
    /// with an index past the vertices, a non-finite UV or position, or no area in UV are
    /// skipped; parts add nothing (their regions lie outside every chart).
    pub fn new(grid: &Grid, mesh: &crate::Mesh) -> Landing {
        let n = grid.len();
        let s = grid.size as usize;
        let sz = grid.size as f32;
        // Per vertex: its UV in texel units and its position in mm (NaN where either is not
        // finite: its triangles are skipped).
        let nv = mesh.uvs.len().min(mesh.positions.len());
        let verts: Vec<([f32; 2], [f32; 3])> = (0..nv)
            .map(|k| {
                let (uv, x) = (mesh.uvs[k], mesh.positions[k]);
                if uv.iter().chain(&x).all(|c| c.is_finite()) {
                    ([uv[0] * sz, uv[1] * sz], x.map(|c| c * 1000.0))
                } else {
                    ([f32::NAN; 2], [f32::NAN; 3])
                }
            })
            .collect();
        let mut area = vec![0.0f32; n];
        let mut max = 0.0f32;
        let skin = &mesh.indices[..mesh.skin_index_count().min(mesh.indices.len())];
        for t in skin.chunks_exact(3) {
            let (Some(a), Some(b), Some(c)) = (
                verts.get(t[0] as usize),
                verts.get(t[1] as usize),
                verts.get(t[2] as usize),
            ) else {
                continue;
            };
            let p = [a.0, b.0, c.0];
            let twice = uv_area(p);
            // No area in UV, or a NaN vertex.
            if twice.is_nan() || twice.abs() <= 1e-12 {
                continue;
            }
            // Texel centres x + 0.5 within the triangle's bounds.
            let lo = |k: usize| p[0][k].min(p[1][k]).min(p[2][k]) - 0.5;
            let hi = |k: usize| p[0][k].max(p[1][k]).max(p[2][k]) - 0.5;
            let (x0, x1) = (ceil_index(lo(0), s), floor_index(hi(0), s));
            let (y0, y1) = (ceil_index(lo(1), s), floor_index(hi(1), s));
            if x0 >= x1 || y0 >= y1 {
                continue;
            }
            let per_texel = 2.0 * mm2(a.1, b.1, c.1) / twice.abs();
            if !(per_texel.is_finite() && per_texel > 0.0) {
                continue;
            }
            // Counter-clockwise: inside is where every edge function is positive.
            let p = if twice > 0.0 { p } else { [p[0], p[2], p[1]] };
            for y in y0..y1 {
                let cy = y as f32 + 0.5;
                for x in x0..x1 {
                    let cx = x as f32 + 0.5;
                    if inside(p[0], p[1], cx, cy)
                        && inside(p[1], p[2], cx, cy)
                        && inside(p[2], p[0], cx, cy)
                    {
                        let i = y * s + x;
                        if grid.is_owned(i) {
                            area[i] += per_texel;
                            max = max.max(area[i]);
                        }
                    }
                }
            }
        }
        let (mut body, mut branch) = (0.0f64, 0.0f64);
        let mut weight = vec![0u16; n];
        let mut texels = 0;
        let scale = if max > 0.0 { 65535.0 / max } else { 0.0 };
        for (i, &a) in area.iter().enumerate() {
            if a > 0.0 {
                texels += 1;
                weight[i] = ((a * scale + 0.5) as u16).max(1);
                let c = usize::from(grid.chart[i]);
                if (1..super::grid::CAP_INDEX).contains(&c) {
                    branch += f64::from(a);
                } else {
                    body += f64::from(a);
                }
            }
        }
        let mut row_cum = Vec::with_capacity(s);
        let mut sum = 0u64;
        for row in weight.chunks(s.max(1)) {
            sum += row.iter().map(|&w| u64::from(w)).sum::<u64>();
            row_cum.push(sum as f64);
        }
        let branch_share = if body > 0.0 {
            ((branch / body) as f32).min(MAX_BRANCH_SHARE)
        } else {
            0.0
        };
        Landing {
            size: grid.size,
            weight,
            row_cum,
            texels,
            area_mm2: body + branch,
            branch_share,
        }
    }

    /// Whether texel `i` is the item's skin (false past the grid).
    #[inline]
    pub fn contains(&self, i: usize) -> bool {
        self.weight.get(i).is_some_and(|&w| w > 0)
    }

    /// The item's texel at fraction `x ∈ [0, 1)` of its skin's area, in texel order: for `x`
    /// uniform, each of its texels with probability its area over the skin's. `None` when the
    /// item has no texel or `x` is out of range.
    pub fn texel_by_area(&self, x: f64) -> Option<usize> {
        let total = self.row_cum.last().copied().unwrap_or(0.0);
        if !(0.0..1.0).contains(&x) || total <= 0.0 {
            return None;
        }
        let at = x * total;
        let row = self.row_cum.partition_point(|&c| c <= at);
        let s = self.size as usize;
        let mut sum = if row == 0 { 0.0 } else { self.row_cum[row - 1] };
        let texels = self.weight.get(row * s..(row + 1) * s)?;
        let mut last = None;
        for (x, &w) in texels.iter().enumerate() {
            if w == 0 {
                continue;
            }
            sum += f64::from(w);
            last = Some(row * s + x);
            if sum > at {
                return last;
            }
        }
        // Rounding at the row's end: its last texel.
        last
    }

    /// Number of the item's texels.
    pub fn texels(&self) -> usize {
        self.texels
    }

    /// The item's skin area over its texels, in mm² (the mesh's, as its texels sample it).
    pub fn area_mm2(&self) -> f64 {
        self.area_mm2
    }

    /// The area of the item's skin in branch slots over its body's (0 without a branch), at
    /// most [`MAX_BRANCH_SHARE`]: the item's spontaneous rate is the spec's times one plus it.
    pub fn branch_share(&self) -> f32 {
        self.branch_share
    }

    /// Bytes held on the heap.
    pub fn heap_bytes(&self) -> usize {
        self.weight.capacity() * std::mem::size_of::<u16>()
            + self.row_cum.capacity() * std::mem::size_of::<f64>()
    }
}

/// The area in mm² of the triangle of corners `a`, `b`, `c`.
fn mm2(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> f32 {
    let (e, f) = (
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
    );
    let x = [
        e[1] * f[2] - e[2] * f[1],
        e[2] * f[0] - e[0] * f[2],
        e[0] * f[1] - e[1] * f[0],
    ];
    0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

/// Twice the signed area of triangle `p`.
fn uv_area(p: [[f32; 2]; 3]) -> f32 {
    (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
}

/// The first index `>= y` in `0..=s` (`y` finite).
#[inline]
fn ceil_index(y: f32, s: usize) -> usize {
    if y <= 0.0 {
        return 0;
    }
    let t = (y as usize).min(s);
    if (t as f32) < y { (t + 1).min(s) } else { t }
}

/// One past the last index `<= y` in `0..=s` (`y` finite).
#[inline]
fn floor_index(y: f32, s: usize) -> usize {
    if y < 0.0 {
        return 0;
    }
    ((y as usize) + 1).min(s)
}

/// Whether point `(x, y)` lies inside edge `a → b` of a counter-clockwise triangle. A point on
/// the edge counts for one side only (the edge's direction breaks the tie), so a texel centre
/// on an edge that two triangles share counts once.
#[inline]
fn inside(a: [f32; 2], b: [f32; 2], x: f32, y: f32) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let e = dx * (y - a[1]) - dy * (x - a[0]);
    e > 0.0 || (e == 0.0 && (dy > 0.0 || (dy == 0.0 && dx < 0.0)))
}

impl PSystem {
    /// Emits this step's particles (spontaneous, from parents, initial) for `(t0, t1]`.
    pub fn emit(&mut self, grid: &Grid, t0: f32, t1: f32) {
        // Initial particles at the start.
        if !self.initial_done && self.start <= t1 {
            self.initial_done = true;
            // An item's branches add their share by area (none: no draw).
            let extra = match &self.land {
                Some(l) if self.initial > 0 => {
                    poisson(&mut self.rng, self.initial as f32 * l.branch_share())
                }
                _ => 0,
            };
            for _ in 0..self.initial.saturating_add(extra) {
                self.spawn_anywhere(grid, self.start);
            }
            // A part p-system's region: every texel at its own onset, no particle (nothing
            // emits from them, and their region has no neighbours to spread to).
            for k in 0..self.part_onsets.len() {
                let (t, i) = self.part_onsets[k];
                self.queue(i as usize, t, 0.0, [0.0; 2], 0, 255);
            }
        }
        let a = t0.max(self.start);
        let b = t1.min(self.end);
        if b <= a {
            return;
        }
        let span = b - a;
        // How many (step 2).
        let rate = match &self.land {
            Some(l) => self.spontaneous * (1.0 + l.branch_share()),
            None => self.spontaneous,
        };
        let n_s = poisson(&mut self.rng, rate * span).min(MAX_EMISSIONS_PER_STEP);
        let parents = self.particles.len();
        let n_p = if parents > 0 && self.emit_rate > 0.0 {
            poisson(&mut self.rng, self.emit_rate * parents as f32 * span)
                .min(MAX_EMISSIONS_PER_STEP)
        } else {
            0
        };
        // Emit (step 3).
        for _ in 0..n_s {
            let birth = b - span * unit_f32(&mut self.rng);
            self.spawn_anywhere(grid, birth);
        }
        for _ in 0..n_p {
            let birth = b - span * unit_f32(&mut self.rng);
            let parent = self.particles[(self.rng.next_u32() as usize) % parents] as usize;
            self.spawn_near(grid, parent, birth);
        }
    }

    fn spawn_anywhere(&mut self, grid: &Grid, birth: f32) {
        for _ in 0..SPONTANEOUS_TRIES {
            // 53 bits: a uniform fraction of the owned area.
            let x = (self.rng.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0);
            let r = unit_f32(&mut self.rng);
            // Only where a chart owns the surface (a cut's ghosts are the other chart's texels),
            // by area: the item's skin where there is an item.
            let at = match &self.land {
                Some(l) => l.texel_by_area(x),
                None => grid.texel_by_area(x),
            };
            let Some(i) = at else {
                continue;
            };
            if r < self.emit_weight(grid, i) {
                let id = self.new_id();
                let ray = self.landing_ray(grid, i, id);
                if self.queue(i, birth, 0.0, ray, id, 255) {
                    self.particles.push(i as u32);
                    return;
                }
                // Taken already: try another texel.
            }
        }
    }

    fn spawn_near(&mut self, grid: &Grid, parent: usize, birth: f32) {
        let r = self.emit_distance * unit_f32(&mut self.rng).sqrt();
        let th = std::f32::consts::TAU * unit_f32(&mut self.rng);
        let keep = unit_f32(&mut self.rng);
        let (eu, ev) = (r * libm::cosf(th), r * libm::sinf(th));
        let (mu, mv) = (grid.mm_u(parent), grid.mm_v(parent));
        let dx = (eu / mu).round() as i64;
        let dy = (ev / mv).round() as i64;
        let Some(mut i) = grid.offset(parent, dx, dy) else {
            return;
        };
        // Past a cap chart's cut the texel is a ghost: the particle lands on its twin, the
        // texel of the chart that owns that surface (at the twin's centre).
        let mut at_centre = false;
        if !grid.is_owned(i)
            && let Some(t) = grid.twin_of(i)
        {
            i = t;
            at_centre = true;
        }
        // Past the item's skin: lost, as a landing the map rejects.
        if self.land.as_ref().is_some_and(|l| !l.contains(i)) {
            return;
        }
        if keep < self.emit_weight(grid, i) {
            let id = self.new_id();
            // The front starts from the landing point, not the texel's centre.
            let ray = if at_centre {
                [0.0; 2]
            } else {
                [dx as f32 * mu - eu, dy as f32 * mv - ev]
            };
            if self.queue(i, birth, 0.0, ray, id, 255) {
                self.particles.push(i as u32);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::stream;
    use std::sync::Arc;

    use super::super::grid::{CAP_INDEX, NO_CHART};
    use super::super::manager::{Manager, Prepared};

    /// Whether texel `i` lies in a branch slot.
    fn in_slot(grid: &Grid, i: usize) -> bool {
        let c = grid.chart[i];
        c != NO_CHART && (1..CAP_INDEX).contains(&usize::from(c))
    }

    /// The real area in mm² of `mesh`'s skin triangles, body and branches apart (by the chart at
    /// each triangle's UV centroid): measured on the mesh, not through [`Landing`].
    fn skin_areas(grid: &Grid, mesh: &crate::Mesh) -> [f64; 2] {
        let mut out = [0.0; 2];
        for t in mesh.indices[..mesh.skin_index_count()].chunks_exact(3) {
            let x = |k: usize| mesh.positions[t[k] as usize].map(|c| c * 1000.0);
            let mm2 = f64::from(mm2(x(0), x(1), x(2)));
            let c = |a: usize| t.iter().map(|&k| mesh.uvs[k as usize][a]).sum::<f32>() / 3.0;
            let branch = grid.texel_at(c(0), c(1)).is_some_and(|i| in_slot(grid, i));
            out[usize::from(branch)] += mm2;
        }
        out
    }

    /// Spots of item `seed` of `id` at `deformity` over ageing seeds `0..seeds`, run to the end
    /// at 64²: of the p-systems whose particles all appear spontaneously or at the start, with
    /// no mask (`[0]` on its body, `[1]` on its branches), and of every skin p-system that
    /// nothing passes into (children too), `[2]` on no skin of its own; with the skin's real
    /// areas. `own`: the item's own landing; otherwise a species' landing over the item's base
    /// (what an item got before it had one).
    fn spots(id: &str, seed: u64, deformity: f32, seeds: u64, own: bool) -> ([u64; 3], [f64; 2]) {
        let sp = crate::presets::builtin(id).unwrap();
        let v = crate::generate(&sp, seed, deformity).unwrap();
        let metric = crate::shape::surface_metric(&sp, 64).unwrap();
        let prep = Prepared::new(&sp.ageing, &metric, &crate::Limits::default()).unwrap();
        let item = prep.item_skin(&v.lods[0]).unwrap();
        let grid = &prep.grid;
        let targets: Vec<usize> = sp
            .ageing
            .psystems
            .iter()
            .filter_map(|p| p.transition.as_ref())
            .filter_map(|t| sp.ageing.psystem_index(&t.to))
            .collect();
        let mut n = [0u64; 3];
        for s in 0..seeds {
            let mut m = if own {
                Manager::from_prepared_for_item(&prep, s, &item).unwrap()
            } else {
                Manager::from_prepared_with_base(&prep, s, Arc::clone(&item.base)).unwrap()
            };
            m.seek(m.end_time()).unwrap();
            for (k, p) in sp.ageing.psystems.iter().enumerate() {
                if p.part.is_some() || targets.contains(&k) {
                    continue;
                }
                let plain = p.emission.rate_per_day == 0.0
                    && p.emission.mask == super::super::spec::EmissionSpec::default().mask;
                for &i in &m.sched.get(k).unwrap().particles {
                    let i = i as usize;
                    if !item.landing.contains(i) {
                        n[2] += 1;
                    } else if plain {
                        n[usize::from(in_slot(grid, i))] += 1;
                    }
                }
            }
        }
        (n, skin_areas(grid, &v.lods[0]))
    }

    #[test]
    fn an_items_spots_land_on_its_own_skin_at_one_density() {
        // Fuji s7 at deformity 0 has no branch; s21's twin is a quarter of its skin, s31's
        // growth grows on a growth; Granny Smith growth s25's blotches have children (in a mask
        // whose `v` on a branch is the branch's own).
        let (plain, _) = spots("fuji", 7, 0.0, 300, true);
        assert_eq!(plain[1] + plain[2], 0, "a branch-less Fuji: {plain:?}");
        for (id, seed) in [("fuji", 21), ("fuji", 31), ("granny_smith_growth", 25)] {
            let (n, area) = spots(id, seed, 1.0, 300, true);
            // Every spot on the item's skin (a species' landing put 16–27 % elsewhere).
            assert_eq!(n[2], 0, "{id} s{seed}: {n:?} spots off its skin");
            // Its branch as dense in spots as its body (a species' landing: a fifth on Fuji
            // s21's twin, whose slot the grid measures on the species' nominal branch).
            let ratio = (n[1] as f64 / area[1]) / (n[0] as f64 / area[0]);
            assert!(
                (0.8..1.25).contains(&ratio),
                "{id} s{seed}: branch / body spots per mm² {ratio:.3} ({n:?} on {area:?} mm²)"
            );
            if id == "fuji" {
                // The body keeps the spec's rate, branch or not (a species' landing: 0.82×).
                let body = n[0] as f64 / plain[0] as f64;
                assert!(
                    (0.9..1.1).contains(&body),
                    "{id} s{seed}: body spots {} against a branch-less Fuji's {}",
                    n[0],
                    plain[0]
                );
            }
        }
    }

    /// The figures of the test above, with an item's own landing and with a species' landing
    /// over the item's base (what items got before): `cargo test --release -p ripe --lib
    /// print_spot_density -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn print_spot_density() {
        for (id, seed, d) in [
            ("fuji", 7, 0.0),
            ("fuji", 18, 1.0),
            ("fuji", 21, 1.0),
            ("fuji", 31, 1.0),
            ("granny_smith_growth", 25, 1.0),
        ] {
            for own in [false, true] {
                let (n, a) = spots(id, seed, d, 300, own);
                let cm2 = |k: usize| n[k] as f64 / 300.0 / (a[k] / 100.0).max(1e-9);
                println!(
                    "{id} s{seed} d{d} own {own}: body {} branch {} off {}; per item per cm² body {:.4} branch {:.4}; visible {:.3} (area {:.0} + {:.0} mm²)",
                    n[0],
                    n[1],
                    n[2],
                    cm2(0),
                    cm2(1),
                    (n[0] + n[1]) as f64 / (n[0] + n[1] + n[2]) as f64,
                    a[0],
                    a[1]
                );
            }
        }
    }

    #[test]
    fn poisson_mean_matches_lambda() {
        for &lambda in &[0.5f32, 4.0, 80.0] {
            let mut r = stream(3, "poisson", 0);
            let n = 4000;
            let sum: u64 = (0..n).map(|_| u64::from(poisson(&mut r, lambda))).sum();
            let mean = sum as f32 / n as f32;
            assert!(
                (mean - lambda).abs() < 0.08 * lambda + 0.05,
                "λ {lambda}: mean {mean}"
            );
        }
        assert_eq!(poisson(&mut stream(3, "p", 0), 0.0), 0);
    }
}
