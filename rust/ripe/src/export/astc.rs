//! # ASTC LDR block compression (Khronos Data Format Specification 1.3, chapter 23, "ASTC")
//!
//! A small, deterministic encoder for the base albedo of baked items on devices that sample
//! ASTC (Android and iOS headsets), where Unity's runtime `Texture2D.Compress` only produces
//! DXT/BC or ETC. It writes the 2-D LDR subset every ASTC decoder reads:
//!
//! * **void-extent blocks** (§23.23) for blocks of one colour (atlas gutters, flat regions);
//! * **one partition, one plane** blocks with direct endpoints: colour endpoint mode 8 (LDR RGB
//!   direct) when every texel of the block is opaque, mode 12 (LDR RGBA direct) otherwise, the
//!   endpoints at the full 8-bit range (`QUANT_256`, so their integer sequence is plain bits);
//! * a **weight grid** chosen per block among every grid size and bits-only weight range
//!   (2, 4, 8, 16 or 32 levels) that leaves the endpoints their 8 bits (§23.10, block mode
//!   table 23.17), by the exact decoded error.
//!
//! Per block and grid: endpoints from the texels' principal axis (power iteration on the 4×4
//! covariance), ideal texel weights by projection, grid weights by the least-squares inverse of
//! the decoder's bilinear weight infill (§23.19, precomputed per footprint and grid), quantised,
//! then endpoints refitted by least squares to the decoded weights, twice. The error is measured
//! with the decoder's integer arithmetic (the same infill and interpolation [`decode_rgba8`]
//! uses), so the choice between the fitted grids is by their exact decoded error.
//!
//! Multiple partitions, dual planes, trit and quint ranges and the other endpoint modes are not
//! written: they would buy quality at a bit rate this encoder does not need to reach. The
//! decoder here reads exactly what the encoder writes and refuses anything else by block index;
//! tests compare it with Arm's reference decoder (`astcenc -dl`).

use std::sync::OnceLock;

use crate::{Error, Result};

/// Block footprints the encoder writes (texels per block, width × height).
pub const FOOTPRINTS: [(u32, u32); 4] = [(4, 4), (5, 5), (6, 6), (8, 8)];

/// Bytes of one ASTC block.
pub const BLOCK_BYTES: usize = 16;

/// Bits-only weight ranges: (quant index of the block mode table, bits per weight).
const WEIGHT_RANGES: [(u32, u32); 5] = [(0, 1), (2, 2), (5, 3), (8, 4), (11, 5)];

/// Number of bytes the ASTC data of a `width` × `height` image takes with `footprint`.
pub fn encoded_len(width: u32, height: u32, footprint: (u32, u32)) -> usize {
    let bx = width.div_ceil(footprint.0.max(1)) as usize;
    let by = height.div_ceil(footprint.1.max(1)) as usize;
    bx * by * BLOCK_BYTES
}

/// The `.astc` file header (Arm's container: magic, block size, image size) followed by the
/// blocks, as Arm's `astcenc` reads it.
pub fn astc_file(blocks: &[u8], width: u32, height: u32, footprint: (u32, u32)) -> Vec<u8> {
    let mut out = Vec::with_capacity(16 + blocks.len());
    out.extend_from_slice(&[0x13, 0xAB, 0xA1, 0x5C]);
    out.extend_from_slice(&[footprint.0 as u8, footprint.1 as u8, 1]);
    for d in [width, height, 1] {
        out.extend_from_slice(&d.to_le_bytes()[..3]);
    }
    out.extend_from_slice(blocks);
    out
}

/// Checks an image for the encoder: `footprint` one of [`FOOTPRINTS`], each side in 1..=16384,
/// `len` exactly `width × height × 4` bytes. Errors name the argument (`footprint`,
/// `width/height`, `pixels`).
pub fn check_args(len: usize, width: u32, height: u32, footprint: (u32, u32)) -> Result<()> {
    if !FOOTPRINTS.contains(&footprint) {
        return Err(Error::Argument {
            name: "footprint",
            message: format!(
                "{}x{} is not a footprint this encoder writes (one of 4x4, 5x5, 6x6, 8x8)",
                footprint.0, footprint.1
            ),
        });
    }
    if width == 0 || height == 0 || width > 16384 || height > 16384 {
        return Err(Error::Argument {
            name: "width/height",
            message: format!("{width}x{height} is outside 1..=16384 texels a side"),
        });
    }
    let want = width as usize * height as usize * 4;
    if len != want {
        return Err(Error::Argument {
            name: "pixels",
            message: format!("{len} bytes for a {width}x{height} RGBA8 image, which needs {want}"),
        });
    }
    Ok(())
}

/// One weight grid an encoder may use for a footprint: its size, weight range, the block mode
/// bits and the least-squares inverse of the infill.
struct Grid {
    w: usize,
    h: usize,
    bits: u32,
    mode: u16,
    /// Per texel, the four (grid index, factor in sixteenths) of the decoder's infill.
    infill: Vec<[(u16, u8); 4]>,
    /// The least-squares inverse stored texel-major (`pinv[i * grid + k]`: texel `i`'s share of
    /// grid weight `k`), so the product accumulates every grid weight at once (vectorises).
    pinv: Vec<f32>,
    /// Unquantised weight (0..=64) of each level.
    table: [u32; 32],
}

/// The block mode bits (§23.10, table 23.17) for a `gw` × `gh` grid, one plane, weight quant
/// index `q` (bits-only ranges), or `None` where the table has no such layout.
fn block_mode(gw: usize, gh: usize, q: u32) -> Option<u16> {
    let h = u32::from(q >= 6);
    let r = q - 6 * h + 2;
    let (r_lo, r_hi) = (r >> 1 & 3, r & 1);
    let (gw, gh) = (gw as u32, gh as u32);
    let top = |layout: u32, a: u32, b: u32| -> u16 {
        (r_lo | layout << 2 | r_hi << 4 | a << 5 | b << 7 | h << 9) as u16
    };
    if (4..=7).contains(&gw) && (2..=5).contains(&gh) {
        return Some(top(0, gh - 2, gw - 4));
    }
    if (8..=11).contains(&gw) && (2..=5).contains(&gh) {
        return Some(top(1, gh - 2, gw - 8));
    }
    if (2..=5).contains(&gw) && (8..=11).contains(&gh) {
        return Some(top(2, gw - 2, gh - 8));
    }
    if (2..=5).contains(&gw) && (6..=7).contains(&gh) {
        return Some(top(3, gw - 2, gh - 6));
    }
    if (2..=3).contains(&gw) && (2..=5).contains(&gh) {
        return Some(top(3, gh - 2, (gw - 2) | 2));
    }
    if h == 0 && (6..=9).contains(&gw) && (6..=9).contains(&gh) {
        return Some((r_lo << 2 | r_hi << 4 | (gw - 6) << 5 | 2 << 7 | (gh - 6) << 9) as u16);
    }
    None
}

/// Decodes the block mode bits this codec writes: (grid width, height, bits per weight).
fn decode_mode(mode: u32) -> Option<(usize, usize, u32)> {
    if mode >> 10 & 1 == 1 && mode & 3 != 0 {
        return None; // dual plane
    }
    let a = mode >> 5 & 3;
    let (r, h, gw, gh);
    if mode & 3 != 0 {
        r = (mode & 3) << 1 | (mode >> 4 & 1);
        h = mode >> 9 & 1;
        let b = mode >> 7 & 3;
        (gw, gh) = match mode >> 2 & 3 {
            0 => (b + 4, a + 2),
            1 => (b + 8, a + 2),
            2 => (a + 2, b + 8),
            _ if mode & 0x100 != 0 => ((b & 1) + 2, a + 2),
            _ => (a + 2, (b & 1) + 6),
        };
    } else {
        r = (mode >> 2 & 3) << 1 | (mode >> 4 & 1);
        if mode >> 7 & 3 != 2 || r < 2 {
            return None;
        }
        h = 0;
        (gw, gh) = (a + 6, (mode >> 9 & 3) + 6);
    }
    let q = r - 2 + 6 * h;
    let bits = WEIGHT_RANGES.iter().find(|w| w.0 == q)?.1;
    Some((gw as usize, gh as usize, bits))
}

/// The decoder's weight infill (§23.19) for texel (`s`, `t`) of a `bw` × `bh` footprint from a
/// `gw` × `gh` grid: four grid indices and their factors in sixteenths.
fn infill_at(s: usize, t: usize, bw: usize, bh: usize, gw: usize, gh: usize) -> [(u16, u8); 4] {
    let ds = (1024 + bw / 2) / (bw - 1);
    let dt = (1024 + bh / 2) / (bh - 1);
    let gs = (ds * s * (gw - 1) + 32) >> 6;
    let gt = (dt * t * (gh - 1) + 32) >> 6;
    let (js, fs) = (gs >> 4, gs & 15);
    let (jt, ft) = (gt >> 4, gt & 15);
    let w11 = (fs * ft + 8) >> 4;
    let w10 = ft - w11;
    let w01 = fs - w11;
    let w00 = 16 - fs - ft + w11;
    let at = |x: usize, y: usize| (x.min(gw - 1) + y.min(gh - 1) * gw) as u16;
    [
        (at(js, jt), w00 as u8),
        (at(js + 1, jt), w01 as u8),
        (at(js, jt + 1), w10 as u8),
        (at(js + 1, jt + 1), w11 as u8),
    ]
}

/// Unquantised weight (0..=64) of level `v` of a bits-only range of `bits` bits (§23.18).
fn unquant_weight(v: u32, bits: u32) -> u32 {
    let mut r = 0u32;
    let mut filled = 0;
    while filled < 6 {
        r = r << bits | v;
        filled += bits;
    }
    let r = r >> (filled - 6);
    if r > 32 { r + 1 } else { r }
}

/// Solves the symmetric positive semi-definite system `a · x = b` (n × n, row-major) by
/// Gauss–Jordan elimination with a small ridge, in place; `b` gets `x`.
fn solve_ridge(a: &mut [f64], b: &mut [f64], n: usize, cols: usize) {
    for i in 0..n {
        a[i * n + i] += 1e-6;
    }
    for i in 0..n {
        let p = a[i * n + i];
        for j in 0..n {
            a[i * n + j] /= p;
        }
        for c in 0..cols {
            b[i * cols + c] /= p;
        }
        for k in 0..n {
            if k != i {
                let f = a[k * n + i];
                if f != 0.0 {
                    for j in 0..n {
                        a[k * n + j] -= f * a[i * n + j];
                    }
                    for c in 0..cols {
                        b[k * cols + c] -= f * b[i * cols + c];
                    }
                }
            }
        }
    }
}

impl Grid {
    fn new(bw: usize, bh: usize, gw: usize, gh: usize, bits: u32, mode: u16) -> Grid {
        let texels = bw * bh;
        let g = gw * gh;
        let infill: Vec<_> = (0..texels)
            .map(|i| infill_at(i % bw, i / bw, bw, bh, gw, gh))
            .collect();
        // F: texels × grid (factors / 16); pinv = (FᵀF)⁻¹ Fᵀ.
        let mut f = vec![0.0f64; texels * g];
        for (i, taps) in infill.iter().enumerate() {
            for &(k, w) in taps {
                f[i * g + usize::from(k)] += f64::from(w) / 16.0;
            }
        }
        let mut ata = vec![0.0f64; g * g];
        for i in 0..texels {
            for j in 0..g {
                let fj = f[i * g + j];
                if fj != 0.0 {
                    for k in 0..g {
                        ata[j * g + k] += fj * f[i * g + k];
                    }
                }
            }
        }
        let mut rhs = vec![0.0f64; g * texels];
        for i in 0..texels {
            for j in 0..g {
                rhs[j * texels + i] = f[i * g + j];
            }
        }
        solve_ridge(&mut ata, &mut rhs, g, texels);
        Grid {
            w: gw,
            h: gh,
            bits,
            mode,
            infill,
            pinv: (0..texels * g)
                .map(|j| rhs[(j % g) * texels + j / g] as f32)
                .collect(),
            table: std::array::from_fn(|v| unquant_weight((v as u32).min((1 << bits) - 1), bits)),
        }
    }
}

/// The grids allowed for a footprint with `values` endpoint values of 8 bits each: for every
/// grid size, the finest bits-only weight range whose block still leaves the endpoints 8 bits.
fn grids_for(bw: usize, bh: usize, values: u32) -> Vec<Grid> {
    let mut out = Vec::new();
    for gh in 2..=bh {
        for gw in 2..=bw {
            let best = WEIGHT_RANGES.iter().rev().find_map(|&(q, bits)| {
                let wbits = (gw * gh) as u32 * bits;
                let fits =
                    gw * gh <= 64 && (24..=96).contains(&wbits) && 128 - 17 - wbits >= 8 * values;
                fits.then(|| block_mode(gw, gh, q).map(|m| (bits, m)))
                    .flatten()
            });
            if let Some((bits, mode)) = best {
                out.push((gw, gh, bits, mode));
            }
        }
    }
    // A grid no larger in either direction and with no more weight levels than another adds
    // nothing the screening would prefer often enough to pay for: keep the Pareto front.
    let dominated = |a: &(usize, usize, u32, u16)| {
        out.iter()
            .any(|b| b != a && b.0 >= a.0 && b.1 >= a.1 && b.2 >= a.2)
    };
    out.iter()
        .filter(|a| !dominated(a))
        .map(|&(gw, gh, bits, mode)| Grid::new(bw, bh, gw, gh, bits, mode))
        .collect()
}

/// A reusable encoder for one footprint: the grids' inverses are computed once.
pub struct Encoder {
    bw: usize,
    bh: usize,
    rgb: Vec<Grid>,
    rgba: Vec<Grid>,
}

/// Texel colour on the 16-bit interpolation scale, as the decoder computes it (§23.20, LDR,
/// linear): endpoints expanded by `e · 257`, weight `w` of 64.
#[inline]
fn interpolate(e0: u32, e1: u32, w: u32) -> u32 {
    let (c0, c1) = (e0 * 257, e1 * 257);
    ((c0 * (64 - w) + c1 * w + 32) >> 6) >> 8
}

impl Encoder {
    /// An encoder for `footprint` (one of [`FOOTPRINTS`]).
    pub fn new(footprint: (u32, u32)) -> Result<Encoder> {
        check_args(4, 1, 1, footprint)?;
        Ok(Encoder::build(footprint))
    }

    fn build(footprint: (u32, u32)) -> Encoder {
        let (bw, bh) = (footprint.0 as usize, footprint.1 as usize);
        Encoder {
            bw,
            bh,
            rgb: grids_for(bw, bh, 6),
            rgba: grids_for(bw, bh, 8),
        }
    }

    /// The process-wide encoder of `footprint`, built on first use (its grids' inverses take
    /// about a millisecond) and shared by every thread: what a caller encoding many textures,
    /// such as the C ABI, uses.
    pub fn shared(footprint: (u32, u32)) -> Result<&'static Encoder> {
        static SHARED: [OnceLock<Encoder>; FOOTPRINTS.len()] = [const { OnceLock::new() }; 4];
        check_args(4, 1, 1, footprint)?;
        let k = FOOTPRINTS
            .iter()
            .position(|f| *f == footprint)
            .unwrap_or_default();
        Ok(SHARED[k].get_or_init(|| Encoder::build(footprint)))
    }

    /// Encodes one block of texels (RGBA8, `bw × bh`, row-major; `valid` marks texels inside the
    /// image, the others do not count).
    fn block(&self, texels: &[[u8; 4]], valid: &[bool]) -> [u8; 16] {
        let first = texels
            .iter()
            .zip(valid)
            .find(|(_, v)| **v)
            .map_or([0; 4], |(t, _)| *t);
        if texels.iter().zip(valid).all(|(t, v)| !*v || *t == first) {
            return void_extent(first);
        }
        let opaque = texels.iter().zip(valid).all(|(t, v)| !*v || t[3] == 255);
        let channels = if opaque { 3 } else { 4 };
        let grids = if opaque { &self.rgb } else { &self.rgba };
        let px: Vec<[f32; 4]> = texels.iter().map(|t| t.map(f32::from)).collect();
        let (mean, axis) = principal_axis(&px, valid, channels);
        // Endpoints from the extent of the texels along the axis, and each texel's ideal weight.
        let (mut lo, mut hi) = (f32::MAX, f32::MIN);
        for (p, _) in px.iter().zip(valid).filter(|(_, v)| **v) {
            let t = dot(sub(*p, mean), axis, channels);
            lo = lo.min(t);
            hi = hi.max(t);
        }
        let e0 = quantise(add(mean, scale(axis, lo)), channels);
        let e1 = quantise(add(mean, scale(axis, hi)), channels);
        let ideal = ideal_weights(&px, valid, channels, e0, e1);
        // Screening: every grid's weight error on those endpoints (what the grid and its range
        // lose); the best few are then fitted in full and judged by their decoded error.
        let mut screened: Vec<(f32, usize)> = grids
            .iter()
            .enumerate()
            .map(|(k, g)| {
                let (gw, _) = grid_weights(g, &ideal);
                let dec = decoded_weights(g, &gw);
                let e: f32 = (0..px.len())
                    .filter(|&i| valid[i])
                    .map(|i| {
                        let d = dec[i] as f32 - ideal[i];
                        d * d
                    })
                    .sum();
                (e, k)
            })
            .collect();
        screened.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut best: Option<(u64, [u8; 16])> = None;
        for &(_, k) in screened.iter().take(SCREEN_KEEP) {
            let (err, block) = fit(&grids[k], &px, texels, valid, channels, e0, e1);
            if best.as_ref().is_none_or(|b| err < b.0) {
                best = Some((err, block));
            }
        }
        best.map_or_else(|| void_extent(first), |b| b.1)
    }
}

/// Grids fitted in full per block after the screening.
const SCREEN_KEEP: usize = 2;

/// Ideal texel weights (0..=64) for endpoints `e0`, `e1`; NaN for texels outside the image.
fn ideal_weights(
    px: &[[f32; 4]],
    valid: &[bool],
    channels: usize,
    e0: [u8; 4],
    e1: [u8; 4],
) -> [f32; 64] {
    let d: [f32; 4] = std::array::from_fn(|c| f32::from(e1[c]) - f32::from(e0[c]));
    let dd = dot(d, d, channels).max(1e-6);
    let mut out = [f32::NAN; 64];
    let mut sum = 0.0;
    let mut count = 0.0;
    for (i, p) in px.iter().enumerate() {
        if valid[i] {
            let t = dot(sub(*p, e0.map(f32::from)), d, channels) / dd;
            out[i] = 64.0 * t.clamp(0.0, 1.0);
            sum += out[i];
            count += 1.0;
        }
    }
    // Texels outside the image take the mean so they do not pull the grid.
    let fill = sum / f32::max(count, 1.0);
    for x in out.iter_mut().take(px.len()) {
        if x.is_nan() {
            *x = fill;
        }
    }
    out
}

/// Quantised grid weights (levels) by the infill's least-squares inverse, and their table.
fn grid_weights(grid: &Grid, ideal: &[f32; 64]) -> ([u32; 64], u32) {
    let g = grid.w * grid.h;
    let levels = (1u32 << grid.bits) - 1;
    let mut acc = [0.0f32; 64];
    for (x, row) in ideal.iter().zip(grid.pinv.chunks_exact(g)) {
        for (a, p) in acc[..g].iter_mut().zip(row) {
            *a += p * x;
        }
    }
    let mut out = [0u32; 64];
    for (w, v) in out[..g].iter_mut().zip(&acc) {
        *w = nearest_level(v.clamp(0.0, 64.0), &grid.table, levels);
    }
    (out, levels)
}

/// Each texel's weight (0..=64) as the decoder infills it from grid levels.
fn decoded_weights(grid: &Grid, levels: &[u32; 64]) -> [u32; 64] {
    let mut out = [0u32; 64];
    for (i, taps) in grid.infill.iter().enumerate() {
        let s: u32 = taps
            .iter()
            .map(|&(k, f)| grid.table[levels[usize::from(k)] as usize] * u32::from(f))
            .sum();
        out[i] = (s + 8) >> 4;
    }
    out
}

/// Fits one grid from endpoints `e0`, `e1`: weights, then endpoints refitted by least squares
/// to the decoded weights, twice. Returns the exact decoded squared error and the block.
fn fit(
    grid: &Grid,
    px: &[[f32; 4]],
    texels: &[[u8; 4]],
    valid: &[bool],
    channels: usize,
    mut e0: [u8; 4],
    mut e1: [u8; 4],
) -> (u64, [u8; 16]) {
    let n = px.len();
    for _ in 0..2 {
        let ideal = ideal_weights(px, valid, channels, e0, e1);
        let (gweights, _) = grid_weights(grid, &ideal);
        let decoded_w = decoded_weights(grid, &gweights);
        // Endpoints by least squares on the decoded weights.
        let (mut a00, mut a01, mut a11) = (0.0f64, 0.0f64, 0.0f64);
        let mut b0 = [0.0f64; 4];
        let mut b1 = [0.0f64; 4];
        for i in (0..n).filter(|&i| valid[i]) {
            let a = f64::from(decoded_w[i]) / 64.0;
            a00 += (1.0 - a) * (1.0 - a);
            a01 += (1.0 - a) * a;
            a11 += a * a;
            for c in 0..channels {
                b0[c] += (1.0 - a) * f64::from(px[i][c]);
                b1[c] += a * f64::from(px[i][c]);
            }
        }
        let det = a00 * a11 - a01 * a01;
        if det.abs() > 1e-9 {
            for c in 0..channels {
                let x0 = (a11 * b0[c] - a01 * b1[c]) / det;
                let x1 = (a00 * b1[c] - a01 * b0[c]) / det;
                e0[c] = x0.round().clamp(0.0, 255.0) as u8;
                e1[c] = x1.round().clamp(0.0, 255.0) as u8;
            }
        }
    }
    // The endpoints moved after the last weights: weights once more for the final endpoints.
    let ideal = ideal_weights(px, valid, channels, e0, e1);
    let (mut gweights, levels) = grid_weights(grid, &ideal);
    let mut decoded_w = decoded_weights(grid, &gweights);
    // The decoder contracts blue when the second endpoint's RGB sum is the smaller: swap the
    // endpoints and mirror the weights (bits-only ranges are symmetric) instead.
    let s0: u32 = e0[..3].iter().map(|&x| u32::from(x)).sum();
    let s1: u32 = e1[..3].iter().map(|&x| u32::from(x)).sum();
    if s1 < s0 {
        std::mem::swap(&mut e0, &mut e1);
        for w in gweights.iter_mut().take(grid.w * grid.h) {
            *w = levels - *w;
        }
        // The infill's rounding is not symmetric ((1024 − s + 8) >> 4 ≠ 64 − ((s + 8) >> 4)
        // when s ≡ 8 mod 16): decode the mirrored grid again so the error is the decoder's.
        decoded_w = decoded_weights(grid, &gweights);
    }
    if channels == 3 {
        e0[3] = 255;
        e1[3] = 255;
    }
    let mut err = 0u64;
    for i in (0..n).filter(|&i| valid[i]) {
        for c in 0..4 {
            let v = interpolate(u32::from(e0[c]), u32::from(e1[c]), decoded_w[i]);
            let dv = i64::from(v) - i64::from(texels[i][c]);
            err += (dv * dv) as u64;
        }
    }
    (
        err,
        pack(grid, channels, e0, e1, &gweights[..grid.w * grid.h]),
    )
}

fn dot(a: [f32; 4], b: [f32; 4], channels: usize) -> f32 {
    (0..channels).map(|c| a[c] * b[c]).sum()
}
fn sub(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|c| a[c] - b[c])
}
fn add(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|c| a[c] + b[c])
}
fn scale(a: [f32; 4], s: f32) -> [f32; 4] {
    a.map(|x| x * s)
}
fn quantise(a: [f32; 4], channels: usize) -> [u8; 4] {
    std::array::from_fn(|c| {
        if c < channels {
            a[c].round().clamp(0.0, 255.0) as u8
        } else {
            255
        }
    })
}

/// The level of a bits-only range whose unquantised weight is nearest `v` (0..=64).
fn nearest_level(v: f32, table: &[u32; 32], levels: u32) -> u32 {
    let guess = ((v * levels as f32 / 64.0) as u32).min(levels);
    let mut best = guess;
    let mut d = f32::MAX;
    for l in guess.saturating_sub(1)..=(guess + 1).min(levels) {
        let e = (table[l as usize] as f32 - v).abs();
        if e < d {
            d = e;
            best = l;
        }
    }
    best
}

/// Mean and principal axis (unit, by power iteration on the covariance) of the valid texels.
fn principal_axis(px: &[[f32; 4]], valid: &[bool], channels: usize) -> ([f32; 4], [f32; 4]) {
    let mut mean = [0.0f32; 4];
    let mut count = 0.0f32;
    for (p, _) in px.iter().zip(valid).filter(|(_, v)| **v) {
        mean = add(mean, *p);
        count += 1.0;
    }
    mean = scale(mean, 1.0 / count.max(1.0));
    let mut cov = [[0.0f32; 4]; 4];
    for (p, _) in px.iter().zip(valid).filter(|(_, v)| **v) {
        let d = sub(*p, mean);
        for (i, row) in cov.iter_mut().enumerate().take(channels) {
            for (j, c) in row.iter_mut().enumerate().take(channels) {
                *c += d[i] * d[j];
            }
        }
    }
    // Start from the channel of largest variance so the iteration is deterministic and never
    // starts orthogonal to the answer by construction.
    let start = (0..channels)
        .max_by(|&a, &b| cov[a][a].total_cmp(&cov[b][b]))
        .unwrap_or(0);
    let mut v = [0.0f32; 4];
    v[start] = 1.0;
    for _ in 0..8 {
        let mut w = [0.0f32; 4];
        for (i, wi) in w.iter_mut().enumerate().take(channels) {
            *wi = (0..channels).map(|j| cov[i][j] * v[j]).sum();
        }
        let len = dot(w, w, channels).sqrt();
        if len < 1e-12 {
            break;
        }
        v = scale(w, 1.0 / len);
    }
    (mean, v)
}

/// A void-extent block (§23.23): one LDR colour for the whole block, extents "all".
fn void_extent(c: [u8; 4]) -> [u8; 16] {
    let mut b = [0u8; 16];
    // Bits 0..8 = 0x1FC (void extent), bit 9 = 0 (LDR), bits 10..11 = 11, bits 12..63 all ones.
    let head: u64 = 0x1FC | 3 << 10 | ((1u64 << 52) - 1) << 12;
    b[..8].copy_from_slice(&head.to_le_bytes());
    for (k, &v) in c.iter().enumerate() {
        let v16 = u16::from(v) * 257;
        b[8 + 2 * k..10 + 2 * k].copy_from_slice(&v16.to_le_bytes());
    }
    b
}

/// Writes `count` bits of `value` at bit `at` (LSB first) into a 128-bit block.
fn put(block: &mut u128, at: u32, count: u32, value: u32) {
    *block |= (u128::from(value) & ((1u128 << count) - 1)) << at;
}

fn get(block: u128, at: u32, count: u32) -> u32 {
    ((block >> at) & ((1u128 << count) - 1)) as u32
}

fn pack(grid: &Grid, channels: usize, e0: [u8; 4], e1: [u8; 4], weights: &[u32]) -> [u8; 16] {
    let mut b = 0u128;
    put(&mut b, 0, 11, u32::from(grid.mode));
    // Bits 11..12: one partition (0). Bits 13..16: colour endpoint mode.
    put(&mut b, 13, 4, if channels == 3 { 8 } else { 12 });
    let mut at = 17;
    for c in 0..channels {
        put(&mut b, at, 8, u32::from(e0[c]));
        put(&mut b, at + 8, 8, u32::from(e1[c]));
        at += 16;
    }
    let mut w = 0u128;
    for (i, &v) in weights.iter().enumerate() {
        put(&mut w, i as u32 * grid.bits, grid.bits, v);
    }
    b |= w.reverse_bits();
    b.to_le_bytes()
}

/// Encodes a `width` × `height` RGBA8 image (row-major, top row first as stored) as ASTC blocks
/// of `footprint`, rows of blocks from the first image row; the encoder's grids are built once.
/// Errors name the argument that is wrong (footprint, sizes, pixel buffer length).
pub fn encode_rgba8(
    pixels: &[u8],
    width: u32,
    height: u32,
    footprint: (u32, u32),
) -> Result<Vec<u8>> {
    check_args(pixels.len(), width, height, footprint)?;
    Ok(Encoder::shared(footprint)?.encode(pixels, width, height))
}

impl Encoder {
    /// As [`encode_rgba8`] with this encoder's footprint; `pixels` must hold `width × height × 4`
    /// bytes (checked by [`encode_rgba8`]; here it panics on a short buffer, so call that).
    fn encode(&self, pixels: &[u8], width: u32, height: u32) -> Vec<u8> {
        let (w, h) = (width as usize, height as usize);
        let (bx, by) = (w.div_ceil(self.bw), h.div_ceil(self.bh));
        let mut out = Vec::with_capacity(bx * by * BLOCK_BYTES);
        let mut texels = vec![[0u8; 4]; self.bw * self.bh];
        let mut valid = vec![false; self.bw * self.bh];
        for yb in 0..by {
            for xb in 0..bx {
                for t in 0..self.bh {
                    for s in 0..self.bw {
                        let (x, y) = (xb * self.bw + s, yb * self.bh + t);
                        let i = s + t * self.bw;
                        valid[i] = x < w && y < h;
                        let (cx, cy) = (x.min(w - 1), y.min(h - 1));
                        let o = (cx + cy * w) * 4;
                        texels[i] = [pixels[o], pixels[o + 1], pixels[o + 2], pixels[o + 3]];
                    }
                }
                out.extend_from_slice(&self.block(&texels, &valid));
            }
        }
        out
    }

    /// Encodes one image with this encoder (see [`encode_rgba8`]).
    pub fn encode_image(&self, pixels: &[u8], width: u32, height: u32) -> Result<Vec<u8>> {
        check_args(
            pixels.len(),
            width,
            height,
            (self.bw as u32, self.bh as u32),
        )?;
        Ok(self.encode(pixels, width, height))
    }
}

/// Decodes ASTC blocks of the subset [`encode_rgba8`] writes (void-extent LDR blocks; one
/// partition, one plane, endpoint modes 8 and 12 at 8 bits, bits-only weights) to RGBA8, using
/// the decoder's integer arithmetic (§23.19–23.20; each channel the top byte of the 16-bit
/// interpolation). A block outside that subset is an error naming its index.
pub fn decode_rgba8(
    blocks: &[u8],
    width: u32,
    height: u32,
    footprint: (u32, u32),
) -> Result<Vec<u8>> {
    check_args(
        width as usize * height as usize * 4,
        width,
        height,
        footprint,
    )?;
    let want = encoded_len(width, height, footprint);
    if blocks.len() != want {
        return Err(Error::Argument {
            name: "blocks",
            message: format!(
                "{} bytes, a {width}x{height} image needs {want}",
                blocks.len()
            ),
        });
    }
    let (bw, bh) = (footprint.0 as usize, footprint.1 as usize);
    let (w, h) = (width as usize, height as usize);
    let bx = w.div_ceil(bw);
    let mut out = vec![0u8; w * h * 4];
    for (index, chunk) in blocks.chunks_exact(BLOCK_BYTES).enumerate() {
        let b = u128::from_le_bytes(chunk.try_into().unwrap_or([0; 16]));
        let texels = decode_block(b, bw, bh).ok_or_else(|| Error::Argument {
            name: "blocks",
            message: format!("block {index} uses a mode this decoder does not read"),
        })?;
        let (xb, yb) = (index % bx, index / bx);
        for t in 0..bh {
            for s in 0..bw {
                let (x, y) = (xb * bw + s, yb * bh + t);
                if x < w && y < h {
                    let o = (x + y * w) * 4;
                    out[o..o + 4].copy_from_slice(&texels[s + t * bw]);
                }
            }
        }
    }
    Ok(out)
}

fn decode_block(b: u128, bw: usize, bh: usize) -> Option<Vec<[u8; 4]>> {
    let mode = get(b, 0, 11);
    if mode & 0x1FF == 0x1FC {
        if mode >> 9 & 1 != 0 {
            return None; // HDR void extent
        }
        let c: [u8; 4] = std::array::from_fn(|k| (get(b, 64 + 16 * k as u32, 16) >> 8) as u8);
        return Some(vec![c; bw * bh]);
    }
    let (gw, gh, bits) = decode_mode(mode)?;
    let wbits = (gw * gh) as u32 * bits;
    if gw > bw || gh > bh || gw * gh > 64 || !(24..=96).contains(&wbits) || get(b, 11, 2) != 0 {
        return None;
    }
    let channels = match get(b, 13, 4) {
        8 => 3,
        12 => 4,
        _ => return None,
    };
    if 128 - 17 - wbits < 8 * channels as u32 * 2 {
        return None;
    }
    let mut e0 = [255u32; 4];
    let mut e1 = [255u32; 4];
    for c in 0..channels {
        e0[c] = get(b, 17 + 16 * c as u32, 8);
        e1[c] = get(b, 25 + 16 * c as u32, 8);
    }
    let s0 = e0[0] + e0[1] + e0[2];
    let s1 = e1[0] + e1[1] + e1[2];
    if s1 < s0 {
        // Blue contraction (§23.13, modes 8 and 12), then the endpoints swap.
        let bc = |e: [u32; 4]| [(e[0] + e[2]) >> 1, (e[1] + e[2]) >> 1, e[2], e[3]];
        let (a, c) = (bc(e1), bc(e0));
        e0 = a;
        e1 = c;
    }
    let wstream = b.reverse_bits();
    let table: Vec<u32> = (0..1u32 << bits).map(|v| unquant_weight(v, bits)).collect();
    let gweights: Vec<u32> = (0..gw * gh)
        .map(|i| table[get(wstream, i as u32 * bits, bits) as usize])
        .collect();
    Some(
        (0..bw * bh)
            .map(|i| {
                let s: u32 = infill_at(i % bw, i / bw, bw, bh, gw, gh)
                    .iter()
                    .map(|&(k, f)| gweights[usize::from(k)] * u32::from(f))
                    .sum();
                let wt = (s + 8) >> 4;
                std::array::from_fn(|c| interpolate(e0[c], e1[c], wt) as u8)
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(w: u32, h: u32, f: impl Fn(u32, u32) -> [u8; 4]) -> Vec<u8> {
        let mut out = Vec::new();
        for y in 0..h {
            for x in 0..w {
                out.extend_from_slice(&f(x, y));
            }
        }
        out
    }

    fn psnr(a: &[u8], b: &[u8]) -> f64 {
        let mse = a
            .iter()
            .zip(b)
            .map(|(&x, &y)| {
                let d = f64::from(x) - f64::from(y);
                d * d
            })
            .sum::<f64>()
            / a.len() as f64;
        10.0 * libm::log10(255.0f64 * 255.0 / mse.max(1e-12))
    }

    #[test]
    fn block_modes_round_trip_for_every_grid_the_encoder_uses() {
        for &(bw, bh) in &FOOTPRINTS {
            let e = Encoder::new((bw, bh)).unwrap();
            assert!(
                !e.rgb.is_empty() && !e.rgba.is_empty(),
                "{bw}x{bh}: no grids"
            );
            for g in e.rgb.iter().chain(&e.rgba) {
                assert_eq!(
                    decode_mode(u32::from(g.mode)),
                    Some((g.w, g.h, g.bits)),
                    "{bw}x{bh} grid {}x{} at {} bits: mode {:#013b}",
                    g.w,
                    g.h,
                    g.bits,
                    g.mode
                );
            }
        }
        // The 6x6 footprint can use its full-resolution grid for opaque blocks (1-bit weights).
        let e = Encoder::new((6, 6)).unwrap();
        assert!(e.rgb.iter().any(|g| g.w == 6 && g.h == 6));
    }

    #[test]
    fn infill_is_the_identity_when_the_grid_matches_the_footprint() {
        for (bw, bh) in [(4usize, 4usize), (6, 6), (8, 8)] {
            for t in 0..bh {
                for s in 0..bw {
                    let taps = infill_at(s, t, bw, bh, bw, bh);
                    assert_eq!(taps[0], ((s + t * bw) as u16, 16), "{bw}x{bh} at {s},{t}");
                }
            }
        }
    }

    #[test]
    fn weight_ranges_unquantise_symmetrically() {
        for &(_, bits) in &WEIGHT_RANGES {
            let top = (1u32 << bits) - 1;
            assert_eq!(unquant_weight(0, bits), 0);
            assert_eq!(unquant_weight(top, bits), 64);
            for v in 0..=top {
                assert_eq!(
                    unquant_weight(v, bits) + unquant_weight(top - v, bits),
                    64,
                    "{bits} bits, {v}"
                );
            }
        }
        assert_eq!(
            (0..4).map(|v| unquant_weight(v, 2)).collect::<Vec<_>>(),
            [0, 21, 43, 64]
        );
    }

    #[test]
    fn flat_blocks_are_exact_and_gradients_are_close() {
        let flat = image(12, 12, |_, _| [200, 100, 50, 255]);
        let enc = encode_rgba8(&flat, 12, 12, (6, 6)).unwrap();
        assert_eq!(enc.len(), 4 * 16);
        assert_eq!(decode_rgba8(&enc, 12, 12, (6, 6)).unwrap(), flat);
        // A smooth two-colour gradient with a varying alpha, sizes not multiples of the block.
        let grad = image(37, 23, |x, y| {
            [
                (x * 6) as u8,
                (200 - y * 5) as u8,
                (x * 3 + y * 2) as u8,
                (255 - x * 2) as u8,
            ]
        });
        for &fp in &FOOTPRINTS {
            let enc = encode_rgba8(&grad, 37, 23, fp).unwrap();
            assert_eq!(enc.len(), encoded_len(37, 23, fp));
            let dec = decode_rgba8(&enc, 37, 23, fp).unwrap();
            let p = psnr(&grad, &dec);
            println!("{fp:?}: {p:.2} dB");
            assert!(p > 30.0, "{fp:?}: PSNR {p:.1} dB on a smooth gradient");
        }
    }

    #[test]
    fn endpoints_never_trigger_blue_contraction_and_bytes_repeat() {
        // Colours whose best axis runs from bright to dark: the encoder must swap, not contract.
        let img = image(24, 24, |x, y| {
            let t = ((x + y) * 5) as u8;
            [255 - t, 240 - t / 2, 200 - t / 3, 255]
        });
        let a = encode_rgba8(&img, 24, 24, (6, 6)).unwrap();
        let b = encode_rgba8(&img, 24, 24, (6, 6)).unwrap();
        assert_eq!(a, b);
        for chunk in a.chunks_exact(16) {
            let blk = u128::from_le_bytes(chunk.try_into().unwrap());
            if get(blk, 0, 9) == 0x1FC {
                continue;
            }
            let s0: u32 = (0..3).map(|c| get(blk, 17 + 16 * c, 8)).sum();
            let s1: u32 = (0..3).map(|c| get(blk, 25 + 16 * c, 8)).sum();
            assert!(s1 >= s0, "block contracts blue: {s0} > {s1}");
        }
        let dec = decode_rgba8(&a, 24, 24, (6, 6)).unwrap();
        assert!(psnr(&img, &dec) > 40.0);
    }

    #[test]
    fn bad_arguments_are_named() {
        let px = vec![0u8; 16 * 16 * 4];
        let e = encode_rgba8(&px, 16, 16, (7, 7)).unwrap_err().to_string();
        assert!(e.contains("footprint"), "{e}");
        let e = encode_rgba8(&px[..100], 16, 16, (6, 6))
            .unwrap_err()
            .to_string();
        assert!(e.contains("pixels") && e.contains("1024"), "{e}");
        let e = encode_rgba8(&px, 0, 16, (6, 6)).unwrap_err().to_string();
        assert!(e.contains("width/height"), "{e}");
        let e = decode_rgba8(&[0u8; 15], 4, 4, (4, 4))
            .unwrap_err()
            .to_string();
        assert!(e.contains("blocks"), "{e}");
        // A reserved block mode (all zero) is refused by index, not decoded as garbage.
        let e = decode_rgba8(&[0u8; 16], 4, 4, (4, 4))
            .unwrap_err()
            .to_string();
        assert!(e.contains("block 0"), "{e}");
    }
}
