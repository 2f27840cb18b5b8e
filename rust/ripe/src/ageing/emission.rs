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

impl PSystem {
    /// Emits this step's particles (spontaneous, from parents, initial) for `(t0, t1]`.
    pub fn emit(&mut self, grid: &Grid, t0: f32, t1: f32) {
        // Initial particles at the start.
        if !self.initial_done && self.start <= t1 {
            self.initial_done = true;
            for _ in 0..self.initial {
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
        let n_s = poisson(&mut self.rng, self.spontaneous * span).min(MAX_EMISSIONS_PER_STEP);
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
            // by area.
            let Some(i) = grid.texel_by_area(x) else {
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
