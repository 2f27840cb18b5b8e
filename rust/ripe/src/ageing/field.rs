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
            Node::Noise {
                cells: [*cells_u, *cells_v],
                keys: (0..*octaves).map(|o| mix64(key ^ u64::from(o))).collect(),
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
    let h = mix64(key ^ (u64::from(x) << 32 | u64::from(y)));
    (h >> 40) as f32 * (1.0 / 16_777_216.0)
}

fn value_noise(key: u64, cu: u32, cv: u32, u: f32, v: f32) -> f32 {
    let x = u.rem_euclid(1.0) * cu as f32;
    let y = v.clamp(0.0, 1.0) * cv as f32;
    let x0 = (x as u32).min(cu - 1);
    let y0 = (y as u32).min(cv);
    let fx = smooth(x - x0 as f32);
    let fy = smooth((y - y0 as f32).clamp(0.0, 1.0));
    let x1 = (x0 + 1) % cu;
    let y1 = y0 + 1;
    let a = hash01(key, x0, y0);
    let b = hash01(key, x1, y0);
    let c = hash01(key, x0, y1);
    let d = hash01(key, x1, y1);
    let top = a + (b - a) * fx;
    let bot = c + (d - c) * fx;
    top + (bot - top) * fy
}

fn hash3(key: u64, x: i32, y: i32, z: i32) -> f32 {
    let h = mix64(
        key ^ mix64((x as u32 as u64) << 32 | u64::from(y as u32)) ^ u64::from(z as u32) << 17,
    );
    (h >> 40) as f32 * (1.0 / 16_777_216.0)
}

/// 3D lattice value noise (unit cells, smoothstep interpolant) at `p`, in `[0, 1)`: a pure
/// function of `(key, p)`, for fields on texel positions ([`super::grid::Grid::pos`]).
pub fn value_noise3(key: u64, p: [f32; 3]) -> f32 {
    let f = p.map(f32::floor);
    let c = [f[0] as i32, f[1] as i32, f[2] as i32];
    let w = [
        smooth(p[0] - f[0]),
        smooth(p[1] - f[1]),
        smooth(p[2] - f[2]),
    ];
    let mut plane = [0.0f32; 2];
    for (dz, pl) in plane.iter_mut().enumerate() {
        let z = c[2] + dz as i32;
        let a = hash3(key, c[0], c[1], z);
        let b = hash3(key, c[0] + 1, c[1], z);
        let cc = hash3(key, c[0], c[1] + 1, z);
        let d = hash3(key, c[0] + 1, c[1] + 1, z);
        let lo = a + (b - a) * w[0];
        let hi = cc + (d - cc) * w[0];
        *pl = lo + (hi - lo) * w[1];
    }
    plane[0] + (plane[1] - plane[0]) * w[2]
}

/// Two octaves of [`value_noise3`] with cells of `cell_mm` (and half that), in `[0, 1)`.
pub fn fractal3(key: u64, p: [f32; 3], cell_mm: f32) -> f32 {
    let inv = 1.0 / cell_mm;
    let a = value_noise3(key, p.map(|x| x * inv));
    let b = value_noise3(key ^ 0x5bd1_e995, p.map(|x| x * 2.0 * inv + 17.0));
    (a * 2.0 + b) * (1.0 / 3.0)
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
            low,
            high,
        } => {
            let mut sum = 0.0;
            let mut amp = 1.0;
            let mut norm = 0.0;
            for (o, &key) in keys.iter().enumerate() {
                let m = 1u32 << o;
                sum += amp
                    * value_noise(
                        key,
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
            let x = u.rem_euclid(1.0) * cells[0] as f32;
            let y = v.clamp(0.0, 1.0) * cells[1] as f32;
            let cx = x.floor() as i64;
            let cy = y.floor() as i64;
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
    let x = u.rem_euclid(1.0) * n as f32;
    let k0 = x.floor() as i64;
    let noise1 = |salt: u64, k: u32, t: f32| {
        let i = t.floor();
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
