//! # Propagation (paper §III-B step 4): particles cover nearby texels along the surface
//!
//! Each particle covers the texels around it as a front moving at `rate_mm_per_day` over the
//! surface, up to `distance_mm` walked from its origin: a multi-source Dijkstra over the texel
//! graph of [`super::grid`] (8 neighbours, edge lengths in mm from the surface metric, wrapping
//! across the `u` seam), keyed by arrival time. Entering texel `j` over an edge of `len` mm costs
//! `len / (rate · p_j · (1 − roughness · h_j))` days, with `p_j` the propagation mask ×
//! probability map and `h_j ∈ [0, 1)` a fixed per-texel hash (the front's roughness); `p_j = 0`
//! blocks. The paper's "m pixels per step" is whatever the front reaches in the step: every
//! queued texel whose arrival falls in `(t0, t1]` is covered, in arrival order, so the covered set
//! at a step boundary does not depend on how time was cut into frames. Cost: `O(m log m)` for the
//! `m` texels reached, independent of the texture size.

use std::cmp::Reverse;

use crate::rng::mix64;

use super::grid::Grid;
use super::psystem::{PSystem, key_time, ord_key};

/// A texel leaving a p-system for its transition target.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Departure {
    pub texel: usize,
    pub time: f32,
    pub origin: u32,
    pub is_origin: bool,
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
        }
    }

    fn cover(&mut self, i: usize, t: f32) {
        self.set_done(i);
        self.arrival[i] = t;
        self.covered += 1;
        self.maturing.push_back((t, i as u32));
        if let Some(tr) = self.transition
            && self.passes(self.origin_of(i))
        {
            self.pending.push(Reverse(ord_key(t + tr.after, i)));
        }
    }

    fn spread_from(&mut self, grid: &Grid, i: usize, t: f32) {
        let (d0, origin) = (self.cells[i].dist, self.cells[i].origin);
        let inv_rate = 1.0 / self.prop_rate;
        let end = self.end;
        let max_d = self.prop_distance;
        let rough = self.roughness;
        let jk = self.jitter_key;
        // Collect first: the map's cache needs `&mut self`.
        let mut nb = [(0usize, 0f32); 8];
        let mut n = 0;
        grid.neighbours(i, |j, len| {
            nb[n] = (j, len);
            n += 1;
        });
        for &(j, len) in &nb[..n] {
            let d = d0 + len;
            if d > max_d || self.is_done(j) {
                continue;
            }
            let p = self.prop_weight(grid, j);
            if p <= 0.0 {
                continue;
            }
            let h = (mix64(jk ^ j as u64) >> 40) as f32 * (1.0 / 16_777_216.0);
            let tj = t + len * inv_rate / (p * (1.0 - rough * h));
            // The front stops at the p-system's end.
            if tj < self.cells[j].t && tj < end {
                let pushed = self.front.push(tj, j);
                let c = &mut self.cells[j];
                c.t = pushed;
                c.dist = d;
                c.origin = origin;
            }
        }
    }

    /// Texels whose transition time is `≤ limit` leave this p-system (departure recorded).
    pub fn depart(&mut self, limit: f32, out: &mut Vec<Departure>) {
        while let Some(&Reverse(k)) = self.pending.peek() {
            let (t, i) = key_time(k);
            if t > limit {
                break;
            }
            self.pending.pop();
            self.departure[i] = t;
            out.push(Departure {
                texel: i,
                time: t,
                origin: self.origin_of(i),
                is_origin: self.cells[i].dist == 0.0,
            });
        }
    }

    /// Takes over a texel leaving another p-system: it is queued here at its departure time as
    /// the start of a new front (and, if it was a particle's origin, as a particle).
    pub fn arrive_from(&mut self, source: usize, d: &Departure) {
        let id = (mix64((source as u64) << 32 | u64::from(d.origin)) >> 32) as u32;
        if self.queue(d.texel, d.time, 0.0, id) && d.is_origin {
            self.particles.push(d.texel as u32);
        }
    }

    /// Starts a particle at `centre` at time `t` covering at once every texel within
    /// `radius_mm` (measured with the centre's metric, wrapping around `u`).
    pub fn seed_disc(&mut self, grid: &Grid, centre: usize, radius_mm: f32, t: f32) {
        let (mu, mv) = (grid.mm_u(centre), grid.mm_v(centre));
        let c = grid.charts[usize::from(grid.chart[centre])];
        let rx = ((radius_mm / mu).ceil() as i64).min(i64::from(c.x1 - c.x0) / 2);
        let ry = ((radius_mm / mv).ceil() as i64).min(i64::from(grid.size));
        let id = self.new_id();
        if self.queue(centre, t, 0.0, id) {
            self.particles.push(centre as u32);
        }
        for dy in -ry..=ry {
            for dx in -rx..=rx {
                let (eu, ev) = (dx as f32 * mu, dy as f32 * mv);
                let d = (eu * eu + ev * ev).sqrt();
                if d > radius_mm {
                    continue;
                }
                if let Some(j) = grid.offset(centre, dx, dy) {
                    self.queue(j, t, d, id);
                }
            }
        }
    }
}
