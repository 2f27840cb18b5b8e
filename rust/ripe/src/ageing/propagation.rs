//! # Propagation (paper §III-B step 4): particles cover nearby texels along the surface
//!
//! Each particle covers the texels around it as a front moving at `rate_mm_per_day` over the
//! surface, up to `distance_mm` from its origin: the fast marching method (Sethian 1996) for the
//! eikonal equation `|∇T| = 1 / (rate · p · g)` on the texel grid of [`super::grid`] (edge
//! lengths in mm from the surface metric, wrapping across the `u` seam), multi-source, keyed by
//! arrival time. A texel's arrival is the least of the edge updates from its frozen neighbours
//! and the first-order updates over the 8 triangles around it (orthogonal + diagonal neighbour,
//! Kimmel and Sethian 1998's triangle update on a regular grid), so fronts are round to within
//! a few per cent in every direction, not the octagons of an 8-neighbour Dijkstra.
//!
//! A first-order scheme is least accurate next to a point source, where the front's curvature
//! is largest (its error there is `O(h log h)` and depends on the direction; Fomel, Luo and Zhao
//! 2009, "Fast sweeping method for the factored eikonal equation", J. Comput. Phys. 228); the
//! usual cure, taken here, starts the front exactly in a neighbourhood of the source. A
//! particle lands at a point inside its texel ([`PSystem::landing_ray`], or where a parent's
//! emission fell), not at the texel's centre: within [`NEAR_TEXELS`] texel widths of that point
//! each texel carries the ray from it ([`super::psystem::Cell::ray`]) and is reached along the
//! straight ray, each step adding its length times the slowness where it lands, so a young
//! spot is a disc of the right radius at any sub-texel position (spots centred on texel centres
//! all share the grid's 8-fold aliasing: banana sugar spots on square texels scored 0.34 of
//! their outline energy along grid directions, against 0.222 for a random orientation); beyond,
//! the triangle updates take over from that exact start. The exact start is kept short
//! ([`NEAR_TEXELS`]): a step along the ray is charged only for its part along the ray, so
//! where the speed varies (roughness, probability) a texel can be reached early through
//! neighbours beside the ray, by an amount that depends on the direction against the grid. On
//! a speed rising from 0.1 to 1 mm/day across 20 texels, 4 texels of exact start arrived up to
//! 15.6 % early (mean −5 %, worst at 30–35° from the grid), 2 texels within 6.2 % (mean within
//! ±2 %); lesion outlines on square texels lost most of their grid bias with it (Granny Smith's
//! day-40 blotches 0.259 → 0.247 of their outline energy within 5° of the grid's directions,
//! the tomato's day-16 lesions 0.274 → 0.263 as the test pools them, against 0.222 for a random orientation). With a
//! constant speed the triangle updates from 2 texels on leave arrivals within 1.2 % of the
//! Euclidean distance 20–90 texels out (4 texels: 0.8 %). A transition starts a front at every
//! texel it hands over, each with its own exact start. `p` is the
//! propagation mask × probability map (`p = 0` blocks) and `g = 1 − roughness · n` with `n` smooth
//! fractal value noise over the texel positions of [`super::grid::Grid::pos`] (cells of
//! [`roughness_cell_mm`]), which makes fronts lobed and irregular like real lesions. The noise
//! is keyed by the p-system's index, not the item's seed ([`super::field::SharedNoise`]): the first
//! item to reach a texel evaluates it and every later item reads it (the banana fixture's bake
//! at 512²: 475 M instructions for the first item of a species, about 453 M for the next ones,
//! callgrind; 232 M for 4ab69c5's 8-neighbour Dijkstra with a per-texel hash). The distance
//! a front has gone is measured the same way with `g` as its only slow-down, so a spot stopped
//! by `distance_mm` keeps its irregular outline. The paper's "m pixels per step" is whatever the front reaches in the step: every
//! queued texel whose arrival falls in `(t0, t1]` is covered, in arrival order, so the covered set
//! at a step boundary does not depend on how time was cut into frames. Cost: `O(m log m)` for the
//! `m` texels reached, independent of the texture size.
//!
//! Where the atlas cuts the body into a band and two caps ([`crate::atlas::Caps`]), each chart
//! extends past its cut and a texel there is twinned with the other chart's texel at the same
//! surface point ([`super::grid::Grid::twin`]): covering one reaches the other at the same time,
//! with the same walked distance, and the front goes on in that chart's lattice.

use std::cmp::Reverse;

use crate::rng::mix64;

use super::grid::{Grid, NONE, RING};
use super::psystem::{PSystem, key_time, ord_key};

/// A texel leaving a p-system for its transition target.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Departure {
    pub texel: usize,
    pub time: f32,
    pub origin: u32,
    pub is_origin: bool,
    /// The texel's coverage, carried to the target p-system.
    pub cov: u8,
}

/// Cell of the front's roughness noise for a p-system spreading up to `distance_mm`: half that
/// distance, held to `[0.4, 8]` mm (lobes a few per spot, not texel noise).
pub fn roughness_cell_mm(distance_mm: f32) -> f32 {
    (distance_mm * 0.5).clamp(0.4, 8.0)
}

/// Width of the anti-aliased rim at a region's edge, in texel widths: a box filter's footprint
/// across an edge is 1 texel for an edge along the grid and √2 for a diagonal one; a ramp one
/// texel wide left diagonal outlines stair-stepped (on square texels their share of grid
/// directions rose from 0.23 to 0.27–0.29 in the skin test), 1.5 serves every orientation.
pub const RIM_TEXELS: f32 = 1.5;

/// Coverage (0–255) of a texel `texel_mm` wide whose centre lies `d` mm from an origin, by a
/// region reaching `max_d` mm: linear across a rim [`RIM_TEXELS`] wide centred on the edge
/// (about the texel's share inside, a box filter of the edge), so outlines are anti-aliased
/// instead of stair-stepped.
#[inline]
pub fn edge_coverage(max_d: f32, d: f32, texel_mm: f32) -> u8 {
    if d <= 0.0 {
        return 255;
    }
    let c = ((max_d - d) / (RIM_TEXELS * texel_mm).max(1e-6) + 0.5).clamp(0.0, 1.0);
    (c * 255.0 + 0.5) as u8
}

/// Radius of the exact start around a particle's landing point, in texel widths: texels that
/// close are reached along straight rays from the point (see the module doc: enough for a
/// young spot's sub-texel position, short enough that a varying speed cannot bend it along
/// the grid).
pub const NEAR_TEXELS: f32 = 2.0;
/// A [`super::psystem::Cell::ray`] that is no longer followed (the texel was reached by the
/// triangle updates, beyond the exact start).
pub const FAR: [f32; 2] = [f32::INFINITY, 0.0];

/// The first-order eikonal update of a texel at the origin from a triangle with vertices at
/// `a` and `b` (mm) reached at `ta` and `tb`, with slowness `slow` (days per mm): the least
/// `ta + λ(tb − ta) + slow·|a + λ(b − a)|` over `λ ∈ (0, 1)`, as `(time, λ, length)`; `None`
/// when the least lies at a vertex (the edge updates cover those).
#[inline]
pub fn triangle(a: [f32; 2], b: [f32; 2], ta: f32, tb: f32, slow: f32) -> Option<(f32, f32, f32)> {
    let e = [b[0] - a[0], b[1] - a[1]];
    let ee = e[0] * e[0] + e[1] * e[1];
    if ee <= 0.0 || slow <= 0.0 {
        return None;
    }
    let le = ee.sqrt();
    let ae = a[0] * e[0] + a[1] * e[1];
    let lam0 = -ae / ee;
    let h2 = (a[0] * a[0] + a[1] * a[1] - ae * ae / ee).max(0.0);
    let c = -(tb - ta) / (slow * le);
    if c.abs() >= 1.0 {
        return None;
    }
    let s = c * h2.sqrt() / (1.0 - c * c).sqrt();
    let lam = lam0 + s / le;
    if lam <= 0.0 || lam >= 1.0 {
        return None;
    }
    let len = (h2 + s * s).sqrt();
    Some((ta + lam * (tb - ta) + slow * len, lam, len))
}

impl PSystem {
    /// Covers every queued texel whose arrival is `≤ limit`, spreading as it goes.
    /// Newly covered texels are appended to the maturing band.
    pub fn propagate(&mut self, grid: &Grid, limit: f32) {
        while let Some((t, i)) = self.front.pop_until(limit) {
            if self.is_done(i) || self.cells[i].t != t {
                continue; // covered already, or a stale entry
            }
            self.cover(i, t);
            if self.prop_rate > 0.0 && t >= self.start && t < self.end {
                self.spread_from(grid, i, t);
            }
            self.reach_twin(grid, i, t);
        }
    }

    /// Across a cap chart's cut ([`super::grid`]): the texel of the other chart at the same
    /// surface point is reached when `i` is, with `i`'s walked distance and coverage; the front
    /// then goes on from there in that chart's lattice (its exact start is not carried over:
    /// the other lattice is turned against this one).
    #[inline]
    fn reach_twin(&mut self, grid: &Grid, i: usize, t: f32) {
        let Some(j) = grid.twin_of(i) else {
            return;
        };
        if self.is_done(j) || self.cells[j].t <= t || self.prop_weight(grid, j) <= 0.0 {
            return;
        }
        let c = self.cells[i];
        let pushed = self.front.push(t, j);
        let cj = &mut self.cells[j];
        cj.t = pushed;
        cj.dist = c.dist;
        cj.ray = FAR;
        cj.origin = c.origin;
        // `i` was queued, so its coverage map is made.
        let cov = self.cov[i];
        self.set_cov(j, cov);
    }

    fn cover(&mut self, i: usize, t: f32) {
        self.set_done(i);
        self.set_arrival(i, t);
        self.covered += 1;
        self.maturing.push_back((t, i as u32));
        if let Some(tr) = self.transition
            && self.passes(self.origin_of(i))
        {
            self.pending.push(Reverse(ord_key(t + tr.after, i)));
        }
    }

    fn spread_from(&mut self, grid: &Grid, i: usize, t: f32) {
        let c = self.cells[i];
        let (d0, origin, ray) = (c.dist, c.origin, c.ray);
        // A particle's own texel (walked 0) stands for its landing point: what it reaches is
        // timed and measured from that point, so a spot's extent does not depend on where in
        // the texel it landed.
        let r0 = if d0 == 0.0 {
            0.0
        } else {
            (ray[0] * ray[0] + ray[1] * ray[1]).sqrt()
        };
        let inv_rate = 1.0 / self.prop_rate;
        let end = self.end;
        let max_d = self.prop_distance;
        let ring = grid.ring(i);
        for (q, &j) in ring.iter().enumerate() {
            if j == NONE || self.is_done(j) {
                continue;
            }
            // One read of `j`'s cell serves the visit: the map caches written below leave its
            // tentative arrival as read.
            let cj = self.cells[j];
            // Nothing reaches `j` before `t`: a texel queued by then cannot be lowered.
            if cj.t <= t {
                continue;
            }
            let p = self.prop_weight_cached(grid, j, cj.prop);
            if p <= 0.0 {
                continue;
            }
            let g = self.rough_weight(grid, j, cj.rough);
            let [mu, mv] = grid.edge[j];
            let (ox, oy) = RING[q];
            let slow = inv_rate / (p * g);
            // From `i` to `j`, in mm of `j`'s metric.
            let step = [f32::from(ox) * mu, f32::from(oy) * mv];
            let to = [ray[0] + step[0], ray[1] + step[1]];
            let r1 = (to[0] * to[0] + to[1] * to[1]).sqrt();
            let (tj, dj, to) = if r1 <= NEAR_TEXELS * mu.max(mv) {
                // The exact start: along the straight ray from the landing point.
                let run = r1 - r0;
                (t + run * slow, d0 + run / g, to)
            } else {
                let (tj, dj) = self.triangle_update(ring, q, t, d0, [mu, mv], slow, g);
                (tj, dj, FAR)
            };
            // Never earlier than the texel that reached it (the queue is monotone).
            let tj = tj.max(t);
            let cov = edge_coverage(max_d, dj, mu.max(mv));
            if cov == 0 {
                continue;
            }
            // The front stops at the p-system's end.
            if tj < cj.t && tj < end {
                let pushed = self.front.push(tj, j);
                let c = &mut self.cells[j];
                c.t = pushed;
                c.dist = dj;
                c.ray = to;
                c.origin = origin;
                self.set_cov(j, cov);
            }
        }
    }

    /// The arrival and walked distance at the texel `ring[q]` from the texel `i` just covered
    /// at `t` (walked `d0`): the edge update and the two triangles at `ring[q]` that have `i`
    /// as a vertex, with `edge` the target's mm per step and `slow`, `g` its slowness and
    /// roughness factor.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn triangle_update(
        &self,
        ring: [usize; 8],
        q: usize,
        t: f32,
        d0: f32,
        edge: [f32; 2],
        slow: f32,
        g: f32,
    ) -> (f32, f32) {
        let [mu, mv] = edge;
        let (ox, oy) = RING[q];
        // From the target to `i`.
        let a = [-f32::from(ox) * mu, -f32::from(oy) * mv];
        let la = (a[0] * a[0] + a[1] * a[1]).sqrt();
        let mut tj = t + la * slow;
        let mut dj = d0 + la / g;
        // An orthogonal step pairs with the diagonals beside it, a diagonal with the
        // orthogonals beside it.
        let pair = if q % 2 == 0 {
            [(q + 6) % 8, (q + 2) % 8]
        } else {
            [(q + 7) % 8, (q + 1) % 8]
        };
        for r in pair {
            let k = ring[r];
            if k == NONE || !self.is_done(k) {
                continue;
            }
            let (kx, ky) = RING[r];
            let b = [f32::from(kx - ox) * mu, f32::from(ky - oy) * mv];
            let ck = self.cells[k];
            if let Some((tt, lam, len)) = triangle(a, b, t, ck.t, slow)
                && tt < tj
            {
                tj = tt;
                dj = d0 + lam * (ck.dist - d0) + len / g;
            }
        }
        (tj, dj)
    }

    /// Texels whose transition time is `≤ limit` leave this p-system (departure recorded).
    pub fn depart(&mut self, limit: f32, out: &mut Vec<Departure>) {
        while let Some(&Reverse(k)) = self.pending.peek() {
            let (t, i) = key_time(k);
            if t > limit {
                break;
            }
            self.pending.pop();
            self.set_departure(i, t);
            out.push(Departure {
                texel: i,
                time: t,
                origin: self.origin_of(i),
                is_origin: self.cells[i].dist == 0.0,
                cov: self.cov[i],
            });
        }
    }

    /// Takes over a texel leaving another p-system: it is queued here at its departure time as
    /// the start of a new front (and, if it was a particle's origin, as a particle).
    pub fn arrive_from(&mut self, source: usize, d: &Departure) {
        let id = (mix64((source as u64) << 32 | u64::from(d.origin)) >> 32) as u32;
        if self.queue(d.texel, d.time, 0.0, [0.0; 2], id, d.cov) && d.is_origin {
            self.particles.push(d.texel as u32);
        }
    }

    /// Starts a particle at `centre` at time `t` covering at once every texel within
    /// `radius_mm` (measured with the centre's metric, wrapping around `u`). With cap charts the
    /// same disc is laid in each body chart around the centre's body point there, so a squeeze
    /// next to a cut covers both sides of it at once (the twins alone reach only the cut's
    /// ghost margin).
    pub fn seed_disc(&mut self, grid: &Grid, centre: usize, radius_mm: f32, t: f32) {
        let id = self.new_id();
        if self.queue(centre, t, 0.0, [0.0; 2], id, 255) {
            self.particles.push(centre as u32);
        }
        self.disc(grid, centre, radius_mm, t, id);
        for other in grid.body_counterparts(centre) {
            self.disc(grid, other, radius_mm, t, id);
        }
    }

    /// Queues every texel of `centre`'s chart within `radius_mm` of it at `t` ([`Self::seed_disc`]).
    fn disc(&mut self, grid: &Grid, centre: usize, radius_mm: f32, t: f32, id: u32) {
        let (mu, mv) = (grid.mm_u(centre), grid.mm_v(centre));
        let c = grid.charts[usize::from(grid.chart[centre])];
        let rx = ((radius_mm / mu).ceil() as i64).min(i64::from(c.x1 - c.x0) / 2);
        let ry = ((radius_mm / mv).ceil() as i64).min(i64::from(grid.size));
        for dy in -ry..=ry {
            for dx in -rx..=rx {
                let (eu, ev) = (dx as f32 * mu, dy as f32 * mv);
                let d = (eu * eu + ev * ev).sqrt();
                let cov = edge_coverage(radius_mm, d, mu.max(mv));
                if cov == 0 {
                    continue;
                }
                if let Some(j) = grid.offset(centre, dx, dy) {
                    self.queue(j, t, d.min(radius_mm), [eu, ev], id, cov);
                }
            }
        }
    }
}
