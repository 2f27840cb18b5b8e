//! # Texture sources: procedural scalar fields and embedded images
//!
//! Evaluates a [`Field`] at a chart-local `(u, v)`: regions, bands, gradients, fractal value noise
//! (Perlin 1985's lattice value noise with a smoothstep interpolant, periodic around `u`),
//! jittered-lattice speckles (Worley 1996's cell scattering, one dot per cell), embedded PNGs and
//! their products, maxima and inverses. Every random lattice value comes from a fixed integer hash
//! ([`crate::rng::mix64`]) of `(seed, salt, cell)`, so a field is a pure function of its inputs.

use crate::Limits;
use crate::rng::mix64;

use super::embedded::{Image, decode_png};
use super::spec::{Axis, Field};

/// A field ready to evaluate: its images decoded, its noise keyed by a seed.
#[derive(Debug, Clone)]
pub struct Compiled {
    node: Node,
}

#[derive(Debug, Clone)]
enum Node {
    Constant(f32),
    Region {
        u: [f32; 2],
        v: [f32; 2],
        feather: f32,
    },
    Bands {
        count: f32,
        width: f32,
        phase: f32,
        feather: f32,
    },
    Gradient {
        axis: Axis,
        keys: Vec<[f32; 2]>,
    },
    Noise {
        cells: [u32; 2],
        /// Per octave: its lattice key.
        keys: Vec<u64>,
        /// Per octave: its lattice values, row by row (`cells_u · 2^o` columns, `cells_v · 2^o + 2`
        /// rows), where that many fit in [`NOISE_TABLE_MAX`]; empty for an octave hashed at
        /// each evaluation.
        tables: Vec<Vec<f32>>,
        low: f32,
        high: f32,
    },
    Speckles {
        cells: [u32; 2],
        density: f32,
        radius: f32,
        key: u64,
    },
    Streaks {
        count: u32,
        width: f32,
        jitter: f32,
        breaks: f32,
        key: u64,
    },
    Image {
        image: std::sync::Arc<Image>,
        channel: usize,
    },
    Product(Vec<Node>),
    Max(Vec<Node>),
    Invert(Box<Node>),
}

impl Compiled {
    /// Compiles a validated field; `seed` keys its noise and speckles.
    pub fn new(field: &Field, seed: u64, limits: &Limits) -> Result<Compiled, String> {
        Ok(Compiled {
            node: compile(field, seed, limits)?,
        })
    }

    /// Whether the field is 1 everywhere (lets callers skip per-texel work).
    pub fn is_one(&self) -> bool {
        matches!(self.node, Node::Constant(x) if x >= 1.0)
    }

    /// The value at chart-local `(u, v)`, in `[0, 1]`.
    pub fn eval(&self, u: f32, v: f32) -> f32 {
        eval(&self.node, u, v).clamp(0.0, 1.0)
    }
}

fn compile(field: &Field, seed: u64, limits: &Limits) -> Result<Node, String> {
    Ok(match field {
        Field::Constant { value } => Node::Constant(*value),
        Field::Region { u, v, feather } => Node::Region {
            u: *u,
            v: *v,
            feather: *feather,
        },
        Field::Bands {
            count,
            width,
            phase,
            feather,
        } => Node::Bands {
            count: *count as f32,
            width: *width,
            phase: *phase,
            feather: *feather,
        },
        Field::Gradient { axis, keys } => Node::Gradient {
            axis: *axis,
            keys: keys.clone(),
        },
        Field::Noise {
            cells_u,
            cells_v,
            octaves,
            low,
            high,
            salt,
        } => {
            let key = mix64(seed ^ mix64(u64::from(*salt) ^ 0x006e_6f69_7365));
            let keys: Vec<u64> = (0..*octaves).map(|o| mix64(key ^ u64::from(o))).collect();
            let tables = keys
                .iter()
                .enumerate()
                .map(|(o, &k)| {
                    let m = 1u32 << o;
                    noise_table(k, cells_u.saturating_mul(m), cells_v.saturating_mul(m))
                })
                .collect();
            Node::Noise {
                cells: [*cells_u, *cells_v],
                keys,
                tables,
                low: *low,
                high: *high,
            }
        }
        Field::Speckles {
            cells_u,
            cells_v,
            density,
            radius,
            salt,
        } => Node::Speckles {
            cells: [*cells_u, *cells_v],
            density: *density,
            radius: *radius,
            key: mix64(seed ^ mix64(u64::from(*salt) ^ 0x0073_7065_636b)),
        },
        Field::Streaks {
            count,
            width,
            jitter,
            breaks,
            salt,
        } => Node::Streaks {
            count: *count,
            width: *width,
            jitter: *jitter,
            breaks: *breaks,
            key: mix64(seed ^ mix64(u64::from(*salt) ^ 0x0073_7472_6561)),
        },
        Field::Image {
            png_base64,
            channel,
        } => Node::Image {
            image: decode_png(png_base64, limits)?,
            channel: usize::from((*channel).min(3)),
        },
        Field::Product { of } => Node::Product(
            of.iter()
                .map(|f| compile(f, seed, limits))
                .collect::<Result<_, _>>()?,
        ),
        Field::Max { of } => Node::Max(
            of.iter()
                .map(|f| compile(f, seed, limits))
                .collect::<Result<_, _>>()?,
        ),
        Field::Invert { of } => Node::Invert(Box::new(compile(of, seed, limits)?)),
    })
}

/// 1 inside `[a, b]`, falling linearly to 0 over `feather` outside.
fn window(x: f32, a: f32, b: f32, feather: f32) -> f32 {
    if x >= a && x <= b {
        1.0
    } else if feather <= 0.0 {
        0.0
    } else {
        let d = if x < a { a - x } else { x - b };
        (1.0 - d / feather).max(0.0)
    }
}

fn smooth(t: f32) -> f32 {
    t * t * (3.0 - 2.0 * t)
}

fn hash01(key: u64, x: u32, y: u32) -> f32 {
    unit24(mix64(key ^ (u64::from(x) << 32 | u64::from(y))))
}

/// Most lattice values one noise octave keeps in a table (64 KiB of `f32`); a finer octave is
/// hashed at each evaluation.
pub const NOISE_TABLE_MAX: usize = 16_384;

/// The lattice values [`value_noise`] reads for `cu × cv` cells (every column, rows `0..=cv + 1`),
/// or nothing where they are more than [`NOISE_TABLE_MAX`]. A table holds exactly the hashes,
/// so a field evaluates to the same bits with or without one; it saves the four hashes of each
/// evaluation where a map is evaluated at many texels.
fn noise_table(key: u64, cu: u32, cv: u32) -> Vec<f32> {
    let rows = cv as usize + 2;
    if cu as usize * rows > NOISE_TABLE_MAX {
        return Vec::new();
    }
    (0..rows as u32)
        .flat_map(|y| (0..cu).map(move |x| hash01(key, x, y)))
        .collect()
}

fn value_noise(key: u64, table: &[f32], cu: u32, cv: u32, u: f32, v: f32) -> f32 {
    let x = wrap01(u) * cu as f32;
    let y = v.clamp(0.0, 1.0) * cv as f32;
    let x0 = (x as u32).min(cu - 1);
    let y0 = (y as u32).min(cv);
    let fx = smooth(x - x0 as f32);
    let fy = smooth((y - y0 as f32).clamp(0.0, 1.0));
    let x1 = (x0 + 1) % cu;
    let y1 = y0 + 1;
    let (a, b, c, d) = if table.is_empty() {
        (
            hash01(key, x0, y0),
            hash01(key, x1, y0),
            hash01(key, x0, y1),
            hash01(key, x1, y1),
        )
    } else {
        let (r0, r1) = ((y0 * cu) as usize, (y1 * cu) as usize);
        (
            table[r0 + x0 as usize],
            table[r0 + x1 as usize],
            table[r1 + x0 as usize],
            table[r1 + x1 as usize],
        )
    };
    let top = a + (b - a) * fx;
    let bot = c + (d - c) * fx;
    top + (bot - top) * fy
}

/// A lattice hash as a value in `[0, 1)`: its top 24 bits (through `i32`, a single
/// conversion instruction; the value is the same as converting the `u64`).
#[inline]
fn unit24(h: u64) -> f32 {
    ((h >> 40) as i32) as f32 * (1.0 / 16_777_216.0)
}

/// The hash of lattice column `(x, y)`; the value at `(x, y, z)` is
/// `mix64(key ^ column(x, y) ^ z << 17)`.
#[inline]
fn column(x: i32, y: i32) -> u64 {
    mix64((x as u32 as u64) << 32 | u64::from(y as u32))
}

/// The lattice value at `(x, y, z)` from its column's hash, in `[0, 1)`.
#[inline]
fn hash3_column(key: u64, xy: u64, z: i32) -> f32 {
    unit24(mix64(key ^ xy ^ u64::from(z as u32) << 17))
}

/// `x.floor()` without the library call (x86-64's baseline has no rounding instruction, so
/// `f32::floor` is a call to `floorf`): the same bits for every `x`, since a float of
/// magnitude `≥ 2²³` is already an integer.
#[inline]
fn floor_fast(x: f32) -> f32 {
    if x.is_nan() || x.abs() >= 8_388_608.0 {
        return x.floor();
    }
    let t = x as i32 as f32;
    // `copysign` keeps `⌊−0⌋ = −0` (any other negative `x` floors to a negative number).
    (if t > x { t - 1.0 } else { t }).copysign(x)
}

/// `u` wrapped into `[0, 1)`: the same value as `u.rem_euclid(1.0)` (both round the exact
/// `u − ⌊u⌋` once) without `fmodf`.
#[inline]
fn wrap01(u: f32) -> f32 {
    u - floor_fast(u)
}

/// The eight lattice values around cell `c` (`x` fastest, then `y`, then `z`).
#[inline]
fn corners3(key: u64, c: [i32; 3]) -> [f32; 8] {
    let cols = [
        column(c[0], c[1]),
        column(c[0].wrapping_add(1), c[1]),
        column(c[0], c[1].wrapping_add(1)),
        column(c[0].wrapping_add(1), c[1].wrapping_add(1)),
    ];
    let z1 = c[2].wrapping_add(1);
    [
        hash3_column(key, cols[0], c[2]),
        hash3_column(key, cols[1], c[2]),
        hash3_column(key, cols[2], c[2]),
        hash3_column(key, cols[3], c[2]),
        hash3_column(key, cols[0], z1),
        hash3_column(key, cols[1], z1),
        hash3_column(key, cols[2], z1),
        hash3_column(key, cols[3], z1),
    ]
}

/// Trilinear interpolation of `k` (as [`corners3`] orders them) with weights `w`.
#[inline]
fn blend3(k: &[f32; 8], w: [f32; 3]) -> f32 {
    let lo0 = k[0] + (k[1] - k[0]) * w[0];
    let hi0 = k[2] + (k[3] - k[2]) * w[0];
    let p0 = lo0 + (hi0 - lo0) * w[1];
    let lo1 = k[4] + (k[5] - k[4]) * w[0];
    let hi1 = k[6] + (k[7] - k[6]) * w[0];
    let p1 = lo1 + (hi1 - lo1) * w[1];
    p0 + (p1 - p0) * w[2]
}

/// The cell of `p` and the smoothstep weights inside it.
#[inline]
fn cell3(p: [f32; 3]) -> ([i32; 3], [f32; 3]) {
    let f = [floor_fast(p[0]), floor_fast(p[1]), floor_fast(p[2])];
    (
        [f[0] as i32, f[1] as i32, f[2] as i32],
        [
            smooth(p[0] - f[0]),
            smooth(p[1] - f[1]),
            smooth(p[2] - f[2]),
        ],
    )
}

/// 3D lattice value noise (unit cells, smoothstep interpolant) at `p`, in `[0, 1)`: a pure
/// function of `(key, p)`, for fields on texel positions ([`super::grid::Grid::pos`]).
/// The lattice value at `(x, y, z)` is `mix64(key ^ mix64(x << 32 | y) ^ z << 17)`.
pub fn value_noise3(key: u64, p: [f32; 3]) -> f32 {
    let (c, w) = cell3(p);
    blend3(&corners3(key, c), w)
}

/// Two octaves of [`value_noise3`] with cells of `cell_mm` (and half that), in `[0, 1)`.
pub fn fractal3(key: u64, p: [f32; 3], cell_mm: f32) -> f32 {
    let inv = 1.0 / cell_mm;
    let a = value_noise3(key, p.map(|x| x * inv));
    let b = value_noise3(key ^ FRACTAL3_SALT, p.map(|x| x * 2.0 * inv + 17.0));
    (a * 2.0 + b) * (1.0 / 3.0)
}

/// The key of [`fractal3`]'s second octave is its key xor this.
const FRACTAL3_SALT: u64 = 0x5bd1_e995;

/// Texels per lazily allocated chunk of a [`SharedNoise`].
const NOISE_CHUNK: usize = 4096;

/// A p-system's front-roughness noise ([`fractal3`] over the texel positions), shared by every
/// item of a species through its [`super::Prepared`].
///
/// * **Sampled on a block lattice.** The noise is evaluated exactly at texels on a lattice of
///   `step × step` texels within each chart (the last block of a row closes on the chart's first
///   column, as `u` wraps) and bilinearly interpolated between them; `step` keeps at least 4
///   samples per noise cell on a typical texel ([`SharedNoise::step_for`]), so the interpolant follows the noise's
///   smoothstep shape closely. A species with small cells (the banana's dots) has `step = 1`:
///   every texel exact.
/// * **Filled lazily, shared.** The first item whose front reaches a lattice texel evaluates it
///   and every later item reads it. Values are quantized to 16 bits before anyone reads them, so
///   which item filled a texel, and in which thread, changes nothing. The noise is keyed by the
///   p-system alone, not the item's seed: items' lesions start at different places, so their
///   outlines still differ. Chunks of [`NOISE_CHUNK`] texels are allocated when first touched.
#[derive(Debug)]
pub struct SharedNoise {
    key: u64,
    cell_mm: f32,
    step: u32,
    /// Whether the second octave (cells of `cell_mm / 2`) is at least a texel wide; finer
    /// than that it would only add per-texel jitter, so it is left out.
    fine_octave: bool,
    chunks: Vec<std::sync::OnceLock<Box<[std::sync::atomic::AtomicU16]>>>,
}

impl SharedNoise {
    /// Noise keyed by `key` with cells of `cell_mm`, sampled every `step` texels, over
    /// `texels` texels `texel_mm` wide (which decides [`SharedNoise::fine_octave`]).
    pub fn new(key: u64, cell_mm: f32, step: u32, texel_mm: f32, texels: usize) -> Self {
        SharedNoise {
            key,
            cell_mm,
            step: step.max(1),
            fine_octave: cell_mm * 0.5 >= texel_mm,
            chunks: (0..texels.div_ceil(NOISE_CHUNK))
                .map(|_| std::sync::OnceLock::new())
                .collect(),
        }
    }

    /// The lattice step for noise cells of `cell_mm` on texels `texel_mm` wide: about 4 samples
    /// per cell (at least 1 texel, at most 8).
    pub fn step_for(cell_mm: f32, texel_mm: f32) -> u32 {
        if texel_mm <= 0.0 || texel_mm.is_nan() {
            return 1;
        }
        ((cell_mm / (4.0 * texel_mm)).floor() as u32).clamp(1, 8)
    }

    /// The lattice step in texels.
    pub fn step(&self) -> u32 {
        self.step
    }

    /// Whether both octaves of [`fractal3`] are used (the finer one is dropped when its cells
    /// would be narrower than a texel; the value is then the coarse octave alone).
    pub fn fine_octave(&self) -> bool {
        self.fine_octave
    }

    /// The noise at texel `i` of `grid`, in `[0, 1]`: exact at lattice texels, bilinear between.
    #[inline]
    pub fn at(&self, grid: &super::grid::Grid, i: usize) -> f32 {
        let b = self.step;
        let c = grid.chart[i];
        if b == 1 || c == super::grid::NO_CHART {
            return self.exact(i, grid.pos[i]);
        }
        let t = grid.charts[usize::from(c)];
        let s = grid.size as usize;
        let (x, y) = ((i % s) as u32, (i / s) as u32);
        let (lx, ly) = (x - t.x0, y - t.y0);
        let (x0, y0) = (x - lx % b, y - ly % b);
        // Block width: `b`, or what is left of the row (its right corner is the chart's first
        // column); block height: `b`, or up to the chart's last row.
        // A cap does not wrap: its last block ends on its last column.
        let bw = if t.wraps {
            b.min(t.x1 - x0)
        } else {
            b.min(t.x1 - 1 - x0)
        };
        let bh = b.min(t.y1 - 1 - y0);
        let i00 = y0 as usize * s + x0 as usize;
        let x1 = if x0 + bw >= t.x1 { t.x0 } else { x0 + bw };
        let i10 = y0 as usize * s + x1 as usize;
        let (i01, i11) = (i00 + bh as usize * s, i10 + bh as usize * s);
        let fx = if bw == 0 {
            0.0
        } else {
            (x - x0) as f32 / bw as f32
        };
        let fy = if bh == 0 {
            0.0
        } else {
            (y - y0) as f32 / bh as f32
        };
        let n = |k: usize| self.exact(k, grid.pos[k]);
        let (a, bb) = (n(i00), n(i10));
        let lo = a + (bb - a) * fx;
        if fy == 0.0 {
            return lo;
        }
        let (cc, d) = (n(i01), n(i11));
        let hi = cc + (d - cc) * fx;
        lo + (hi - lo) * fy
    }

    /// The exact (quantized) noise at texel `i` whose position is `pos` (mm), in `[0, 1]`.
    #[inline]
    fn exact(&self, i: usize, pos: [f32; 3]) -> f32 {
        use std::sync::atomic::{AtomicU16, Ordering};
        let chunk = self.chunks[i / NOISE_CHUNK]
            .get_or_init(|| (0..NOISE_CHUNK).map(|_| AtomicU16::new(0)).collect());
        let slot = &chunk[i % NOISE_CHUNK];
        let mut q = slot.load(Ordering::Relaxed);
        if q == 0 {
            // 0 marks "not yet evaluated"; values take 1..=65535.
            let h = if self.fine_octave {
                fractal3(self.key, pos, self.cell_mm)
            } else {
                value_noise3(self.key, pos.map(|x| x / self.cell_mm))
            }
            .clamp(0.0, 1.0);
            q = (h * 65534.0 + 0.5) as u16 + 1;
            slot.store(q, Ordering::Relaxed);
        }
        f32::from(q - 1) * (1.0 / 65534.0)
    }
}

fn eval(node: &Node, u: f32, v: f32) -> f32 {
    match node {
        Node::Constant(x) => *x,
        Node::Region {
            u: ur,
            v: vr,
            feather,
        } => {
            let wu = if ur[0] <= ur[1] {
                window(u, ur[0], ur[1], *feather)
            } else {
                // Wraps across the seam: [from, 1] ∪ [0, to].
                window(u, ur[0], 1.0 + ur[1], *feather)
                    .max(window(u + 1.0, ur[0], 1.0 + ur[1], *feather))
                    .max(window(u - 1.0, ur[0], 1.0 + ur[1], *feather))
            };
            wu * window(v, vr[0], vr[1], *feather)
        }
        Node::Bands {
            count,
            width,
            phase,
            feather,
        } => {
            // Distance to the nearest band centre, in periods.
            let p = (u - phase) * count;
            let d = (p - p.round()).abs();
            window(d, 0.0, width * 0.5, *feather)
        }
        Node::Gradient { axis, keys } => {
            let x = match axis {
                Axis::U => u,
                Axis::V => v,
            };
            piecewise(keys, x)
        }
        Node::Noise {
            cells,
            keys,
            tables,
            low,
            high,
        } => {
            let mut sum = 0.0;
            let mut amp = 1.0;
            let mut norm = 0.0;
            for (o, (&key, table)) in keys.iter().zip(tables).enumerate() {
                let m = 1u32 << o;
                sum += amp
                    * value_noise(
                        key,
                        table,
                        cells[0].saturating_mul(m),
                        cells[1].saturating_mul(m),
                        u,
                        v,
                    );
                norm += amp;
                amp *= 0.5;
            }
            let n = sum / norm;
            smooth(((n - low) / (high - low)).clamp(0.0, 1.0))
        }
        Node::Speckles {
            cells,
            density,
            radius,
            key,
        } => {
            let x = wrap01(u) * cells[0] as f32;
            let y = v.clamp(0.0, 1.0) * cells[1] as f32;
            let cx = floor_fast(x) as i64;
            let cy = floor_fast(y) as i64;
            let mut best = 0.0f32;
            for dy in -1..=1i64 {
                for dx in -1..=1i64 {
                    let gx = (cx + dx).rem_euclid(i64::from(cells[0])) as u32;
                    let gy = cy + dy;
                    if gy < 0 {
                        continue;
                    }
                    let gy = gy as u32;
                    if hash01(*key, gx, gy) >= *density {
                        continue;
                    }
                    // Dot centre jittered within its cell.
                    let px = (cx + dx) as f32 + 0.1 + 0.8 * hash01(key ^ 1, gx, gy);
                    let py = gy as f32 + 0.1 + 0.8 * hash01(key ^ 2, gx, gy);
                    let r = radius * (0.6 + 0.8 * hash01(key ^ 3, gx, gy));
                    let (ex, ey) = (x - px, y - py);
                    let d = (ex * ex + ey * ey).sqrt();
                    // Soft edge over the outer third of the dot.
                    let s = ((r - d) / (r * 0.33)).clamp(0.0, 1.0);
                    best = best.max(s);
                }
            }
            best
        }
        Node::Streaks {
            count,
            width,
            jitter,
            breaks,
            key,
        } => streaks(*count, *width, *jitter, *breaks, *key, u, v),
        Node::Image { image, channel } => f32::from(image.sample(u, v)[*channel]) / 255.0,
        Node::Product(of) => of.iter().map(|n| eval(n, u, v)).product(),
        Node::Max(of) => of.iter().map(|n| eval(n, u, v)).fold(0.0, f32::max),
        Node::Invert(of) => 1.0 - eval(of, u, v).clamp(0.0, 1.0),
    }
}

/// Jittered streaks along `v` (see [`Field::Streaks`]): streak `k` has its own centre, width,
/// waviness (a 1D value noise along `v`) and breaks (another, thresholded smoothly).
fn streaks(count: u32, width: f32, jitter: f32, breaks: f32, key: u64, u: f32, v: f32) -> f32 {
    let n = count.max(1);
    let x = wrap01(u) * n as f32;
    let k0 = floor_fast(x) as i64;
    let noise1 = |salt: u64, k: u32, t: f32| {
        let i = floor_fast(t);
        let f = smooth(t - i);
        let a = hash01(key ^ salt, k, i as u32);
        let b = hash01(key ^ salt, k, i as u32 + 1);
        a + (b - a) * f
    };
    let mut best = 0.0f32;
    for dk in -1..=1i64 {
        let kk = k0 + dk;
        let k = kk.rem_euclid(i64::from(n)) as u32;
        let h = |s: u64| hash01(key ^ s, k, 0x5eed);
        let wave = (noise1(11, k, v * (3.0 + 4.0 * h(4))) - 0.5) * jitter;
        let centre = kk as f32 + 0.5 + (h(1) - 0.5) * jitter + wave;
        let w = width * (1.0 + (h(2) - 0.5) * 1.6 * jitter) * 0.5;
        let d = (x - centre).abs();
        let across = smooth((1.0 - d / w.max(1e-4)).clamp(0.0, 1.0));
        if across <= 0.0 {
            continue;
        }
        let gap = noise1(13, k, v * (4.0 + 6.0 * h(3)) + 7.0 * h(5));
        let along = smooth(((gap - breaks) / 0.15 + 0.5).clamp(0.0, 1.0));
        best = best.max(across * along * (0.6 + 0.4 * h(6)));
    }
    best
}

/// Piecewise-linear interpolation of sorted `(position, value)` keys, held at the ends.
pub fn piecewise(keys: &[[f32; 2]], x: f32) -> f32 {
    let Some(first) = keys.first() else {
        return 0.0;
    };
    if x <= first[0] {
        return first[1];
    }
    for w in keys.windows(2) {
        if x <= w[1][0] {
            let span = w[1][0] - w[0][0];
            let t = if span > 0.0 {
                (x - w[0][0]) / span
            } else {
                1.0
            };
            return w[0][1] + (w[1][1] - w[0][1]) * t;
        }
    }
    keys[keys.len() - 1][1]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The old lattice hash, kept here as the reference for the split one.
    fn hash3_reference(key: u64, x: i32, y: i32, z: i32) -> f32 {
        let h = mix64(
            key ^ mix64((x as u32 as u64) << 32 | u64::from(y as u32)) ^ u64::from(z as u32) << 17,
        );
        (h >> 40) as f32 * (1.0 / 16_777_216.0)
    }

    #[test]
    fn fast_floor_and_wrap_match_the_library_bit_for_bit() {
        let mut vals = vec![
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            0.5,
            -0.5,
            1e-10,
            -1e-10,
            2.0,
            -2.0,
            0.999_999_94,
            -0.999_999_94,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            3e9,
            -3e9,
            1e30,
            -1e30,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ];
        let mut r = crate::rng::stream(3, "floor", 0);
        for _ in 0..20_000 {
            let x = crate::rng::unit_f32(&mut r);
            let e = (crate::rng::unit_f32(&mut r) * 40.0) as i32 - 20;
            vals.push((x - 0.5) * f32::from_bits(((127 + e) as u32) << 23));
        }
        for &x in &vals {
            assert_eq!(floor_fast(x).to_bits(), x.floor().to_bits(), "floor({x:e})");
            if x.is_finite() {
                let (a, b) = (wrap01(x), x.rem_euclid(1.0));
                // -0.0 and 0.0 are the same lattice position (and the same cell).
                assert!(a == b, "wrap01({x:e}) = {a:e}, rem_euclid = {b:e}");
            }
        }
        assert!(floor_fast(f32::NAN).is_nan());
    }

    #[test]
    fn shared_noise_is_the_quantized_noise_whoever_fills_it() {
        let pos = |i: usize| [i as f32 * 0.37, (i % 17) as f32 * 0.5, 3.0];
        let a = SharedNoise::new(5, 2.5, 1, 0.5, 10_000);
        let b = SharedNoise::new(5, 2.5, 1, 0.5, 10_000);
        assert!(a.fine_octave());
        // Filled in opposite orders, from two threads for `b`.
        let fwd: Vec<f32> = (0..10_000).map(|i| a.exact(i, pos(i))).collect();
        std::thread::scope(|s| {
            s.spawn(|| (0..5_000).rev().for_each(|i| _ = b.exact(i, pos(i))));
            s.spawn(|| (5_000..10_000).rev().for_each(|i| _ = b.exact(i, pos(i))));
        });
        for (i, &x) in fwd.iter().enumerate() {
            assert_eq!(x.to_bits(), b.exact(i, pos(i)).to_bits());
            assert_eq!(
                x.to_bits(),
                a.exact(i, pos(i)).to_bits(),
                "stable on re-read"
            );
            let exact = fractal3(5, pos(i), 2.5);
            assert!((x - exact).abs() <= 1.0 / 65534.0, "{x} vs {exact}");
        }
        let spread = fwd
            .iter()
            .fold((1.0f32, 0.0f32), |m, &x| (m.0.min(x), m.1.max(x)));
        assert!(spread.1 - spread.0 > 0.5, "noise varies: {spread:?}");
    }

    #[test]
    fn split_lattice_hash_equals_the_reference() {
        for (x, y, z) in [
            (0, 0, 0),
            (-1, 5, 7),
            (123, -456, -789),
            (i32::MAX, i32::MIN, 3),
        ] {
            for key in [0u64, 1, 0xdead_beef_cafe] {
                assert_eq!(
                    hash3_column(key, column(x, y), z).to_bits(),
                    hash3_reference(key, x, y, z).to_bits()
                );
                let c = corners3(key, [x, y, z]);
                assert_eq!(c[0].to_bits(), hash3_reference(key, x, y, z).to_bits());
                let (x1, y1, z1) = (x.wrapping_add(1), y.wrapping_add(1), z.wrapping_add(1));
                assert_eq!(c[7].to_bits(), hash3_reference(key, x1, y1, z1).to_bits());
                assert_eq!(c[5].to_bits(), hash3_reference(key, x1, y, z1).to_bits());
            }
        }
    }

    fn c(f: Field) -> Compiled {
        Compiled::new(&f, 7, &Limits::default()).expect("compiles")
    }

    #[test]
    fn regions_bands_and_wrap() {
        let r = c(Field::Region {
            u: [0.9, 0.1],
            v: [0.0, 0.2],
            feather: 0.0,
        });
        assert_eq!(r.eval(0.95, 0.1), 1.0);
        assert_eq!(r.eval(0.05, 0.1), 1.0);
        assert_eq!(r.eval(0.5, 0.1), 0.0);
        assert_eq!(r.eval(0.95, 0.5), 0.0);
        let b = c(Field::Bands {
            count: 4,
            width: 0.2,
            phase: 0.0,
            feather: 0.0,
        });
        assert_eq!(b.eval(0.25, 0.5), 1.0);
        assert_eq!(b.eval(0.125, 0.5), 0.0);
    }

    #[test]
    fn noise_tables_hold_exactly_the_hashes() {
        // Every octave of a 5 × 3 noise fits a table; the table's reads are the hashes bit for
        // bit, at lattice points, cell interiors, the seam and both `v` ends.
        let Node::Noise {
            cells,
            keys,
            tables,
            ..
        } = compile(
            &Field::Noise {
                cells_u: 5,
                cells_v: 3,
                octaves: 4,
                low: 0.0,
                high: 1.0,
                salt: 9,
            },
            7,
            &Limits::default(),
        )
        .unwrap()
        else {
            panic!("a noise node");
        };
        assert!(tables.iter().all(|t| !t.is_empty()));
        let mut r = crate::rng::stream(3, "noise-table", 0);
        let mut pts: Vec<(f32, f32)> = vec![(0.0, 0.0), (1.0, 1.0), (0.999_999, 0.5), (0.2, 1.0)];
        pts.extend((0..500).map(|_| {
            let u = crate::rng::unit_f32(&mut r) * 1.2 - 0.1;
            (u, crate::rng::unit_f32(&mut r) * 1.2 - 0.1)
        }));
        for (o, (&key, table)) in keys.iter().zip(&tables).enumerate() {
            let (cu, cv) = (cells[0] << o, cells[1] << o);
            for &(u, v) in &pts {
                let with = value_noise(key, table, cu, cv, u, v);
                let without = value_noise(key, &[], cu, cv, u, v);
                assert_eq!(
                    with.to_bits(),
                    without.to_bits(),
                    "octave {o} at ({u}, {v})"
                );
            }
        }
        // Past the cap an octave is hashed.
        assert!(noise_table(1, 1024, 1024).is_empty());
    }

    #[test]
    fn noise_is_periodic_in_u_and_seeded() {
        let f = Field::Noise {
            cells_u: 5,
            cells_v: 3,
            octaves: 3,
            low: 0.0,
            high: 1.0,
            salt: 1,
        };
        let n = c(f.clone());
        for i in 0..20 {
            let v = i as f32 / 20.0;
            assert!((n.eval(0.0, v) - n.eval(1.0, v)).abs() < 1e-5);
        }
        let other = Compiled::new(&f, 8, &Limits::default()).unwrap();
        let differs = (0..50).any(|i| {
            let x = i as f32 / 50.0;
            (n.eval(x, 0.37) - other.eval(x, 0.37)).abs() > 1e-3
        });
        assert!(differs, "another seed gives another noise");
    }

    #[test]
    fn speckles_cover_about_their_density() {
        let s = c(Field::Speckles {
            cells_u: 40,
            cells_v: 40,
            density: 0.5,
            radius: 0.3,
            salt: 0,
        });
        let mut lit = 0;
        let n = 400;
        for y in 0..n {
            for x in 0..n {
                if s.eval((x as f32 + 0.5) / n as f32, (y as f32 + 0.5) / n as f32) > 0.5 {
                    lit += 1;
                }
            }
        }
        let frac = lit as f32 / (n * n) as f32;
        // Expected about density · π r² (≈ 0.14 with radius jitter), within a broad band.
        assert!(frac > 0.05 && frac < 0.3, "lit fraction {frac}");
    }
}
