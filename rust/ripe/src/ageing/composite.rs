//! # The manager's blend (paper §III-B, Fig. 6): p-system layers over the base texture
//!
//! One texel at time `t`: start from the base colour, smoothness (the albedo's alpha) and relief
//! (the base height map); for each p-system in order, bottom first, if the texel is covered
//! (`arrival ≤ t < departure`) read its maturation ramp at age `t − arrival` and blend colour and
//! height over what is below with the ramp's opacity times the texel's coverage
//! (`c ← c + (c_k − c)·α_k·cov_k`), and the smoothness likewise where the p-system sets a
//! roughness. A lesion's height replaces the pores under it as its opacity grows. The defect
//! mask is the topmost covering p-system + 1.
//!
//! This one function serves the live manager (texels the step touched) and the baked composite
//! (every texel, rows with no covered texel copied from the base), which is why the two agree
//! byte for byte.

use super::base::BaseMaps;
use super::maturation::Ramp;

/// Height value of an undisplaced texel.
pub const HEIGHT_ZERO: u16 = 32768;

/// A p-system's maps and ramp, as the blend reads them.
#[derive(Clone, Copy)]
pub struct LayerView<'a> {
    /// Arrival time per texel in days (`f32::INFINITY`: never covered).
    pub arrival: &'a [f32],
    /// Departure time per texel (`f32::INFINITY`: never leaves); empty when nothing ever
    /// departs (the p-system has no transition).
    pub departure: &'a [f32],
    /// The maturation ramp.
    pub ramp: &'a Ramp,
    /// Coverage per texel, 0–255, multiplying the ramp's opacity (anti-aliased outlines);
    /// empty: 255 everywhere.
    pub coverage: &'a [u8],
    /// What the defect mask says where this layer is the topmost covering one: its p-system's
    /// index + 1 (a session layer reports the p-system it is a copy of).
    pub defect: u8,
}

/// Blends texel `i` at time `t`: writes RGBA8 to `rgba`, returns `(height, defect)`.
#[inline(always)]
pub fn texel(
    base: &BaseMaps,
    layers: &[LayerView<'_>],
    i: usize,
    t: f32,
    rgba: &mut [u8],
) -> (u16, u8) {
    let b = &base.albedo[i * 4..i * 4 + 4];
    let mut c = [
        f32::from(b[0]),
        f32::from(b[1]),
        f32::from(b[2]),
        f32::from(b[3]),
    ];
    let mut h = f32::from(base.height[i]) - f32::from(HEIGHT_ZERO);
    let mut defect = 0u8;
    let mut any = false;
    for l in layers {
        let a = l.arrival[i];
        if a <= t && (l.departure.is_empty() || t < l.departure[i]) {
            defect = l.defect;
            let e = l.ramp.sample(t - a);
            let al = if l.coverage.is_empty() {
                e[3]
            } else {
                e[3] * f32::from(l.coverage[i]) * (1.0 / 255.0)
            };
            if al > 0.0 {
                any = true;
                c[0] += (e[0] - c[0]) * al;
                c[1] += (e[1] - c[1]) * al;
                c[2] += (e[2] - c[2]) * al;
                h += (e[4] - h) * al;
                if let Some(sm) = l.ramp.smoothness() {
                    c[3] += (sm - c[3]) * al;
                }
            }
        }
    }
    if any {
        rgba[0] = (c[0] + 0.5) as u8;
        rgba[1] = (c[1] + 0.5) as u8;
        rgba[2] = (c[2] + 0.5) as u8;
        rgba[3] = (c[3] + 0.5) as u8;
        (encode_height(h), defect)
    } else {
        rgba.copy_from_slice(b);
        (base.height[i], defect)
    }
}

/// Height-map units (−32767…32767) to the stored `u16`.
#[inline]
pub fn encode_height(h: f32) -> u16 {
    // Round half up; the clamp keeps the sum positive so truncation is a floor.
    ((f32::from(HEIGHT_ZERO) + h).clamp(1.0, 65535.0) + 0.5) as u16
}

/// Columns per tile of the earliest-arrival index ([`tile_min`]).
pub const TILE: usize = 32;

/// Earliest arrival of a layer per tile of [`TILE`] columns in each row, row-major
/// (`size.div_ceil(TILE)` tiles per row): where it is later than `t`, the layer is skipped.
pub fn tile_min(arrival: &[f32], size: usize) -> Vec<f32> {
    arrival
        .chunks_exact(size)
        .flat_map(|row| {
            row.chunks(TILE)
                .map(|c| c.iter().copied().fold(f32::INFINITY, f32::min))
        })
        .collect()
}

/// Composites rows `y0..y1` of a `size`-wide texture into the row-sliced outputs (which start at
/// row `y0`). `tiles[k]` (when given, see [`tile_min`]) bounds layer `k`'s earliest arrival per
/// tile: tiles where no layer has arrived by `t` are copied from the base.
#[allow(clippy::too_many_arguments)]
pub fn rows(
    base: &BaseMaps,
    layers: &[LayerView<'_>],
    tiles: Option<&[Vec<f32>]>,
    size: usize,
    y0: usize,
    y1: usize,
    t: f32,
    albedo: &mut [u8],
    height: &mut [u16],
    mut defect: Option<&mut [u8]>,
) {
    let mut active: Vec<LayerView<'_>> = Vec::with_capacity(layers.len());
    let per_row = size.div_ceil(TILE);
    for y in y0..y1 {
        let r = y - y0;
        for tx in 0..per_row {
            let (x0, x1) = (tx * TILE, ((tx + 1) * TILE).min(size));
            active.clear();
            for (k, l) in layers.iter().enumerate() {
                if tiles.is_none_or(|m| m[k][y * per_row + tx] <= t) {
                    active.push(*l);
                }
            }
            let (o0, o1) = (r * size + x0, r * size + x1);
            if active.is_empty() {
                albedo[o0 * 4..o1 * 4]
                    .copy_from_slice(&base.albedo[(y * size + x0) * 4..(y * size + x1) * 4]);
                height[o0..o1].copy_from_slice(&base.height[y * size + x0..y * size + x1]);
                if let Some(d) = defect.as_deref_mut() {
                    d[o0..o1].fill(0);
                }
                continue;
            }
            for x in x0..x1 {
                let i = y * size + x;
                let o = r * size + x;
                let (h, d) = texel(base, &active, i, t, &mut albedo[o * 4..o * 4 + 4]);
                height[o] = h;
                if let Some(dm) = defect.as_deref_mut() {
                    dm[o] = d;
                }
            }
        }
    }
}
