//! # Patterns painted on the surface in millimetres (base layers' [`SurfaceField`]s)
//!
//! Each texel of a chart stands for a point of the surface of revolution recovered from the
//! metric ([`super::grid::Grid::pos`]): its angle `θ = 2π · local u` around the body, its
//! distance `z` in mm from the chart's start along `v`, and its radius `r` in mm (the chart's
//! width in texels times the texel's size around, over 2π). Patterns are functions of that
//! point, so they keep their size in mm wherever the chart stretches and close around the body:
//!
//! * **noise**: fractal 3D lattice value noise (Perlin 1985, smoothstep interpolant) at
//!   `(r cos θ, r sin θ, z) / cell`;
//! * **speckles**: balls on a jittered cubic lattice (Worley 1996's cell scattering, one ball a
//!   cell at most), seen where the skin cuts them; a ball's centre lies in the middle 60 % of its
//!   cell and its radius is at most 0.65 cells, so only the 8 cells on the point's side can reach
//!   it; a neighbour whose shared face lies farther than the largest ball can reach is skipped unhashed;
//! * **streaks**: meridians at jittered angles, wavy and broken along `z` by 1D value noise,
//!   `width_mm` wide across (their angular width grows as `r` shrinks, so they merge and fade at
//!   the poles, as an apple's do);
//! * **rings**: parallels at jittered `z`, wavy by 3D noise, broken around by noise;
//! * **ribs**: meridians at fixed turns (where the shape has its angles or grooves), a smooth
//!   bump `width_mm` wide across, each rib's strength varying along `z` by 1D value noise of its
//!   own, fading at the poles like the streaks;
//! * **pole**: a cap around one end, piecewise linear in the radius `r` from the body's axis
//!   (on a rounded end, the distance from the pole), on the half of the body at that end (body-
//!   local `v` below or above ½, from [`Grid::local_uv`]), on body charts only (a branch's end
//!   is no pole); no chart edge is involved.
//!
//! Every lattice value is a fixed integer hash ([`crate::rng::mix64`]) of the key and the cell.

use crate::rng::mix64;

use super::field::{piecewise, value_noise3};
use super::grid::Grid;
use super::spec::{PoleEnd, SurfaceField};

/// A texel's place on the surface: its point in mm (charts set 1 m apart along `x`), its angle
/// around the body, its distance along it and its radius, in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// `(r cos θ + chart offset, r sin θ, z)` in mm.
    pub p: [f32; 3],
    /// Angle around the body in turns, `[0, 1)`.
    pub turn: f32,
    /// Distance along the body from the chart's start, in mm.
    pub z: f32,
    /// Radius of the body at the texel, in mm.
    pub r: f32,
    /// The radius in mm that meridian patterns (streaks) are spaced and faded for: `r` on the
    /// body; on a branch slot's texel, the body's radius where the branch joins
    /// ([`SurfacePoint::on_branch`]), so a branch has the body's streaks, as many a mm around
    /// and as strong, not the faded, merged ones of a pole of radius `r`.
    pub body_r: f32,
    /// Whether the texel lies in a branch slot ([`SurfacePoint::on_branch`]).
    pub branch: bool,
    /// On an item's own branch ([`super::base::render_item`]): the factor its streaks' count
    /// is scaled by (the branch's widest radius over the body's at the join, so that they are
    /// as many a mm around there as the body's), spaced at `r` and faded for `r` as the body's
    /// are at its poles: meridians of the branch converging at its tip. `None`: the count
    /// follows `r / body_r` and fades for `body_r` ([`SurfacePoint::body_r`]).
    pub meridians: Option<f32>,
}

impl SurfacePoint {
    /// Where texel `i` of `grid` lies on the surface of revolution recovered from the metric
    /// ([`Grid::pos`]): its turn (chart-local `u`) around the body, its radius
    /// ([`Grid::radius`]: the chart's width in texels times the texel's size around, over 2π,
    /// or the metric's body positions' where the layout has caps) and its distance along the
    /// body. A texel outside every chart (a gutter) takes the body chart's width.
    pub fn at_texel(grid: &Grid, i: usize) -> SurfacePoint {
        let (u, _) = grid.local_uv(i);
        let c = grid.chart[i];
        // Gutters and caps are the body's.
        let chart = if c == super::grid::NO_CHART || usize::from(c) >= super::grid::CAP_INDEX {
            0
        } else {
            c
        };
        SurfacePoint::new(u, grid.radius[i], grid.pos[i][2], chart)
    }

    /// The point at `turn` (local `u`) with radius `r` and distance `z` on chart `chart`.
    pub fn new(turn: f32, r: f32, z: f32, chart: u8) -> SurfacePoint {
        let (s, c) = libm::sincosf(std::f32::consts::TAU * turn);
        SurfacePoint {
            p: [r * c + f32::from(chart) * 1000.0, r * s, z],
            turn,
            z,
            r,
            body_r: r,
            branch: false,
            meridians: None,
        }
    }

    /// This point as a spawned branch's, whose body has radius `body_r` mm where the branch
    /// joins it ([`SurfacePoint::body_r`]).
    pub fn on_branch(self, body_r: f32) -> SurfacePoint {
        SurfacePoint {
            body_r,
            branch: true,
            ..self
        }
    }
}

/// A surface field ready to evaluate: keyed by its salts.
#[derive(Debug, Clone)]
pub struct CompiledSurface {
    node: Node,
    /// Where the field can be non-zero, when a pole cap bounds it ([`support`]): the cap's end
    /// (`true` for the tip) and the radius in mm from which it is 0. Texels outside skip the
    /// evaluation.
    support: Option<(bool, f32)>,
}

#[derive(Debug, Clone)]
enum Node {
    Noise {
        inv_cell: f32,
        keys: Vec<u64>,
        low: f32,
        high: f32,
        /// Where the noise is smooth over many texels: sampled on a lattice (see [`Lattice`]).
        lattice: Option<Lattice>,
        /// The value a branch's texels take ([`CompiledSurface::for_branches`]): the noise's
        /// mean around the body where branches join, for a noise of patches (a blush) wider
        /// than a branch's join; `None`: evaluated at the branch's own place.
        on_branch: Option<f32>,
    },
    Speckles {
        inv_spacing: f32,
        density: f32,
        radius: f32,
        key: u64,
    },
    Streaks {
        count: u32,
        width_mm: f32,
        jitter: f32,
        breaks: f32,
        fade_mm: f32,
        key: u64,
    },
    Rings {
        spacing_mm: f32,
        width_mm: f32,
        jitter: f32,
        breaks: f32,
        key: u64,
    },
    Ribs {
        count: u32,
        phase: f32,
        half_width_mm: f32,
        vary: f32,
        inv_cell: f32,
        fade_mm: f32,
        key: u64,
    },
    Pole {
        tip: bool,
        keys: Vec<[f32; 2]>,
    },
    Product(Vec<Node>),
    Max(Vec<Node>),
    Invert(Box<Node>),
}

/// A noise of cells at least [`LATTICE_MIN_CELLS`] texels wide, evaluated exactly at the texels
/// of a lattice `step` texels apart within each chart (the last block of a row closes on the
/// chart's first column, as `u` wraps) and bilinearly interpolated between them, as the fronts'
/// roughness noise is ([`super::field::SharedNoise`]): a blush 45 mm across costs a 64th of its
/// noise evaluations. The lattice values are filled on first use.
#[derive(Debug, Clone)]
struct Lattice {
    step: u32,
    values: std::cell::RefCell<Vec<f32>>,
}

/// A noise cell at least this many texels wide is sampled on a [`Lattice`].
pub const LATTICE_MIN_CELLS: f32 = 24.0;

impl CompiledSurface {
    /// Compiles a validated surface field, evaluated exactly everywhere.
    pub fn new(field: &SurfaceField) -> CompiledSurface {
        let node = compile(field, None);
        CompiledSurface {
            support: support(&node),
            node,
        }
    }

    /// Compiles a validated surface field for the texels of a grid of `texels` texels about
    /// `texel_mm` wide: noise cells of at least [`LATTICE_MIN_CELLS`] texels are sampled on a
    /// lattice of about 8 samples a cell (at most 8 texels apart) when evaluated with
    /// [`CompiledSurface::eval_texel`].
    pub fn for_grid(field: &SurfaceField, texel_mm: f32, texels: usize) -> CompiledSurface {
        let node = compile(field, Some((texel_mm, texels)));
        CompiledSurface {
            support: support(&node),
            node,
        }
    }

    /// Sets what a branch slot's texels ([`SurfacePoint::on_branch`]) take from each noise of
    /// cells at least `min_cell_mm` wide (a blush's patches, wider than a branch's join): its
    /// mean over the body texels `around` (those where branches join), evaluated exactly there.
    /// Which part of that ring an item's branch joins is the item's, and the base is the
    /// species': the ring's mean is the value nearest the body's at every join, on average.
    /// Finer noise (grain, pores) stays evaluated at the branch's own place.
    pub fn for_branches(&mut self, grid: &Grid, around: &[usize], min_cell_mm: f32) {
        fn set(node: &mut Node, grid: &Grid, around: &[usize], min_cell_mm: f32) {
            match node {
                Node::Noise {
                    inv_cell,
                    keys,
                    low,
                    high,
                    on_branch,
                    ..
                } if *inv_cell * min_cell_mm <= 1.0 && !around.is_empty() => {
                    let sum: f64 = around
                        .iter()
                        .map(|&i| {
                            let p = SurfacePoint::at_texel(grid, i).p;
                            f64::from(noise(*inv_cell, keys, *low, *high, p))
                        })
                        .sum();
                    *on_branch = Some((sum / around.len() as f64) as f32);
                }
                Node::Product(of) | Node::Max(of) => {
                    for n in of {
                        set(n, grid, around, min_cell_mm);
                    }
                }
                Node::Invert(of) => set(of, grid, around, min_cell_mm),
                _ => {}
            }
        }
        set(&mut self.node, grid, around, min_cell_mm);
    }

    /// The value at `pt`, whose body-local `v` is `v` (which end a pole cap is on), in
    /// `[0, 1]`.
    pub fn eval(&self, pt: &SurfacePoint, v: f32) -> f32 {
        eval(&self.node, pt, v, None).clamp(0.0, 1.0)
    }

    /// The value at texel `i` of `grid`, whose point is `pt` ([`SurfacePoint::at_texel`]) and
    /// body-local `v` is `v` ([`Grid::local_uv`]), in `[0, 1]`: lattice noises interpolated,
    /// everything else exact.
    pub fn eval_texel(&self, grid: &Grid, i: usize, pt: &SurfacePoint, v: f32) -> f32 {
        if let Some((tip, r)) = self.support {
            if (v >= 0.5) != tip || pt.r >= r {
                return 0.0;
            }
        }
        eval(&self.node, pt, v, Some((grid, i))).clamp(0.0, 1.0)
    }
}

/// The support of a field bounded by a pole cap: a [`Node::Pole`] whose last key is 0 (0 from the
/// first radius after which every key is 0), or a product with such a factor.
fn support(node: &Node) -> Option<(bool, f32)> {
    match node {
        Node::Pole { tip, keys } => {
            let last = keys.iter().rposition(|k| k[1] > 0.0);
            match last {
                None => Some((*tip, 0.0)),
                Some(j) => keys.get(j + 1).map(|k| (*tip, k[0])),
            }
        }
        Node::Product(of) => of.iter().find_map(support),
        _ => None,
    }
}

fn key_of(salt: u32, purpose: u64) -> u64 {
    mix64(mix64(u64::from(salt) ^ purpose) ^ 0x7375_7266)
}

fn compile(f: &SurfaceField, grid: Option<(f32, usize)>) -> Node {
    match f {
        SurfaceField::Noise {
            cell_mm,
            octaves,
            low,
            high,
            salt,
        } => {
            let key = key_of(*salt, 1);
            let lattice = grid.and_then(|(texel_mm, texels)| {
                let cells = cell_mm / texel_mm.max(1e-6);
                (cells >= LATTICE_MIN_CELLS).then(|| Lattice {
                    step: ((cells / 8.0) as u32).clamp(1, 8),
                    values: std::cell::RefCell::new(vec![f32::NAN; texels]),
                })
            });
            Node::Noise {
                inv_cell: 1.0 / cell_mm,
                keys: (0..*octaves).map(|o| mix64(key ^ u64::from(o))).collect(),
                low: *low,
                high: *high,
                lattice,
                on_branch: None,
            }
        }
        SurfaceField::Speckles {
            spacing_mm,
            density,
            radius_mm,
            salt,
        } => Node::Speckles {
            inv_spacing: 1.0 / spacing_mm,
            density: *density,
            radius: radius_mm / spacing_mm,
            key: key_of(*salt, 2),
        },
        SurfaceField::Streaks {
            count,
            width_mm,
            jitter,
            breaks,
            fade_mm,
            salt,
        } => Node::Streaks {
            count: (*count).max(1),
            width_mm: *width_mm,
            jitter: *jitter,
            breaks: *breaks,
            fade_mm: *fade_mm,
            key: key_of(*salt, 3),
        },
        SurfaceField::Rings {
            spacing_mm,
            width_mm,
            jitter,
            breaks,
            salt,
        } => Node::Rings {
            spacing_mm: *spacing_mm,
            width_mm: *width_mm,
            jitter: *jitter,
            breaks: *breaks,
            key: key_of(*salt, 4),
        },
        SurfaceField::Ribs {
            count,
            phase,
            width_mm,
            vary,
            cell_mm,
            fade_mm,
            salt,
        } => Node::Ribs {
            count: (*count).max(1),
            phase: *phase,
            half_width_mm: width_mm * 0.5,
            vary: *vary,
            inv_cell: 1.0 / cell_mm,
            fade_mm: *fade_mm,
            key: key_of(*salt, 5),
        },
        SurfaceField::Pole { end, keys } => Node::Pole {
            tip: *end == PoleEnd::Tip,
            keys: keys.clone(),
        },
        SurfaceField::Product { of } => {
            Node::Product(of.iter().map(|f| compile(f, grid)).collect())
        }
        SurfaceField::Max { of } => Node::Max(of.iter().map(|f| compile(f, grid)).collect()),
        SurfaceField::Invert { of } => Node::Invert(Box::new(compile(of, grid))),
    }
}

fn smooth(t: f32) -> f32 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The top 24 bits of a hash as a value in `[0, 1)`.
fn unit24(h: u64) -> f32 {
    ((h >> 40) as i32) as f32 * (1.0 / 16_777_216.0)
}

/// A lattice value in `[0, 1)` for 1D cell `(k, i)` (`k` a streak or ring, `i` along it).
fn hash2(key: u64, k: i64, i: i64) -> f32 {
    unit24(mix64(key ^ mix64((k as u64) << 32 ^ i as u64)))
}

/// 1D value noise along `t` of lattice `(key, k)`, in `[0, 1)`.
fn noise1(key: u64, k: i64, t: f32) -> f32 {
    let i = t.floor();
    let f = smooth(t - i);
    let a = hash2(key, k, i as i64);
    let b = hash2(key, k, i as i64 + 1);
    a + (b - a) * f
}

/// The fractal noise at `p`, remapped.
fn noise(inv_cell: f32, keys: &[u64], low: f32, high: f32, p: [f32; 3]) -> f32 {
    let (mut sum, mut amp, mut norm, mut scale) = (0.0f32, 1.0f32, 0.0f32, inv_cell);
    for (o, &key) in keys.iter().enumerate() {
        let off = 17.0 * o as f32;
        let q = p.map(|x| x * scale + off);
        sum += amp * value_noise3(key, q);
        norm += amp;
        amp *= 0.5;
        scale *= 2.0;
    }
    smooth((sum / norm - low) / (high - low))
}

/// A lattice noise at texel `i`: exact at lattice texels, bilinear between (see [`Lattice`]).
fn lattice_noise(l: &Lattice, grid: &Grid, i: usize, exact: impl Fn(&SurfacePoint) -> f32) -> f32 {
    let c = grid.chart[i];
    let b = l.step;
    let mut values = l.values.borrow_mut();
    let mut at = |k: usize| {
        let v = values[k];
        if v.is_nan() {
            let v = exact(&SurfacePoint::at_texel(grid, k));
            values[k] = v;
            v
        } else {
            v
        }
    };
    if b == 1 || c == super::grid::NO_CHART {
        return at(i);
    }
    let t = grid.charts[usize::from(c)];
    let s = grid.size as usize;
    let (x, y) = ((i % s) as u32, (i / s) as u32);
    let (x0, y0) = (x - (x - t.x0) % b, y - (y - t.y0) % b);
    // A wrapping chart's last block ends on its first column; a cap's, on its last.
    let bw = if t.wraps {
        b.min(t.x1 - x0)
    } else {
        b.min(t.x1 - 1 - x0)
    };
    let bh = b.min(t.y1 - 1 - y0);
    let x1 = if x0 + bw >= t.x1 { t.x0 } else { x0 + bw };
    let i00 = y0 as usize * s + x0 as usize;
    let i10 = y0 as usize * s + x1 as usize;
    let fx = if bw == 0 {
        0.0
    } else {
        (x - x0) as f32 / bw as f32
    };
    let lo = {
        let a = at(i00);
        a + (at(i10) - a) * fx
    };
    if bh == 0 || y == y0 {
        return lo;
    }
    let fy = (y - y0) as f32 / bh as f32;
    let (i01, i11) = (i00 + bh as usize * s, i10 + bh as usize * s);
    let a = at(i01);
    let hi = a + (at(i11) - a) * fx;
    lo + (hi - lo) * fy
}

fn eval(node: &Node, pt: &SurfacePoint, v: f32, texel: Option<(&Grid, usize)>) -> f32 {
    match node {
        Node::Noise {
            on_branch: Some(m), ..
        } if pt.branch => *m,
        Node::Noise {
            inv_cell,
            keys,
            low,
            high,
            lattice,
            ..
        } => match (lattice, texel) {
            (Some(l), Some((grid, i))) => {
                lattice_noise(l, grid, i, |q| noise(*inv_cell, keys, *low, *high, q.p))
            }
            _ => noise(*inv_cell, keys, *low, *high, pt.p),
        },
        Node::Speckles {
            inv_spacing,
            density,
            radius,
            key,
        } => speckles(pt, *inv_spacing, *density, *radius, *key),
        Node::Streaks {
            count,
            width_mm,
            jitter,
            breaks,
            fade_mm,
            key,
        } => {
            // On a branch, as many streaks around as keep the body's spacing in mm, as strong
            // as the body's where the branch joins; on an item's own branch, its meridians.
            let (count, fade_r) = match pt.meridians {
                Some(k) => (((*count as f32 * k).round() as u32).max(1), pt.r),
                None if pt.branch => (
                    ((*count as f32 * pt.r / pt.body_r).round() as u32).max(1),
                    pt.body_r,
                ),
                None => (*count, pt.body_r),
            };
            let s = streaks(pt, count, *width_mm, *jitter, *breaks, *key);
            if *fade_mm > 0.0 {
                s * smooth(fade_r / fade_mm)
            } else {
                s
            }
        }
        Node::Rings {
            spacing_mm,
            width_mm,
            jitter,
            breaks,
            key,
        } => rings(pt, *spacing_mm, *width_mm, *jitter, *breaks, *key),
        Node::Ribs {
            count,
            phase,
            half_width_mm,
            vary,
            inv_cell,
            fade_mm,
            key,
        } => {
            let s = ribs(pt, *count, *phase, *half_width_mm, *vary, *inv_cell, *key);
            if *fade_mm > 0.0 && s > 0.0 {
                s * smooth(pt.r / fade_mm)
            } else {
                s
            }
        }
        Node::Pole { tip, keys } => {
            // Only the body has poles: a branch's (a lobe's) end is no stem end.
            let on_body = !matches!(texel, Some((g, i)) if !is_body(g, i));
            if on_body && (v >= 0.5) == *tip {
                piecewise(keys, pt.r)
            } else {
                0.0
            }
        }
        Node::Product(of) => {
            // Factors after a zero cannot change the product (they are in `[0, 1]`): skipping
            // them saves the noise under a streak pattern's gaps.
            let mut x = 1.0f32;
            for n in of {
                x *= eval(n, pt, v, texel);
                if x <= 0.0 {
                    return 0.0;
                }
            }
            x
        }
        Node::Max(of) => of.iter().map(|n| eval(n, pt, v, texel)).fold(0.0, f32::max),
        Node::Invert(of) => 1.0 - eval(of, pt, v, texel).clamp(0.0, 1.0),
    }
}

/// The ball of lattice cell `g`, if it has one: its centre and radius in cells (`radius` is the
/// mean). One hash a cell: 12 bits for the draw against `density`, 12 for each coordinate of
/// the centre (in the middle 60 % of the cell) and 12 for the radius (0.7–1.3 times the mean).
#[inline]
fn cell_dot(key: u64, g: [i32; 3], density: f32, radius: f32) -> Option<([f32; 3], f32)> {
    let h = mix64(
        key ^ mix64((g[0] as u32 as u64) << 32 | u64::from(g[1] as u32))
            ^ u64::from(g[2] as u32) << 17,
    );
    let part = |k: u32| ((h >> (52 - 12 * k)) & 0xfff) as f32 * (1.0 / 4096.0);
    if part(0) >= density {
        return None;
    }
    let centre = [0, 1, 2].map(|a| g[a] as f32 + 0.2 + 0.6 * part(a as u32 + 1));
    Some((centre, radius * (0.7 + 0.6 * part(4))))
}

/// Balls on a jittered lattice of unit cells (`radius` in cells), at `pt.p · inv_spacing`.
fn speckles(pt: &SurfacePoint, inv_spacing: f32, density: f32, radius: f32, key: u64) -> f32 {
    let q = pt.p.map(|x| x * inv_spacing);
    let c = q.map(|x| x.floor());
    // The neighbour on the point's side along each axis (the other side is out of reach).
    let side = [0, 1, 2].map(|a| if q[a] - c[a] < 0.5 { -1 } else { 1 });
    // How near a ball of the neighbour along each axis can come: the shared face's distance
    // plus the 0.2 cell its centre keeps from the face.
    let gap = [0, 1, 2].map(|a| {
        let f = q[a] - c[a];
        (if side[a] < 0 { f } else { 1.0 - f }) + 0.2
    });
    let reach = radius * 1.3;
    let c = c.map(|x| x as i32);
    let mut best = 0.0f32;
    for m in 0..8u32 {
        let near: f32 = (0..3)
            .filter(|&a| m >> a & 1 == 1)
            .map(|a| gap[a] * gap[a])
            .sum();
        if near >= reach * reach {
            continue;
        }
        let g = [0, 1, 2].map(|a| c[a] + if m >> a & 1 == 1 { side[a] } else { 0 });
        let Some((centre, r)) = cell_dot(key, g, density, radius) else {
            continue;
        };
        let d2: f32 = (0..3)
            .map(|a| (q[a] - centre[a]) * (q[a] - centre[a]))
            .sum();
        if d2 >= r * r {
            continue;
        }
        best = best.max(((r - d2.sqrt()) / (r * 0.33)).clamp(0.0, 1.0));
    }
    best
}

/// Meridional streaks (see the module doc).
fn streaks(
    pt: &SurfacePoint,
    count: u32,
    width_mm: f32,
    jitter: f32,
    breaks: f32,
    key: u64,
) -> f32 {
    let n = i64::from(count);
    let x = pt.turn * count as f32;
    let k0 = x.floor() as i64;
    // Millimetres per period around at this radius.
    let period_mm = std::f32::consts::TAU * pt.r.max(1e-3) / count as f32;
    let mut best = 0.0f32;
    for dk in -1..=1i64 {
        let kk = k0 + dk;
        let k = kk.rem_euclid(n);
        let h = |s: u64| hash2(key ^ s, k, 0x5eed);
        let w = width_mm * (1.0 + (h(2) - 0.5) * 1.6 * jitter) * 0.5;
        let straight = kk as f32 + 0.5 + (h(1) - 0.5) * jitter;
        // The wave moves a streak by at most half the jitter: farther, it cannot reach.
        if ((x - straight).abs() - 0.5 * jitter) * period_mm >= w {
            continue;
        }
        // Waviness over 15–40 mm of length, in periods (so streaks still meet at the poles).
        let wave = (noise1(key ^ 11, k, pt.z / (15.0 + 25.0 * h(4))) - 0.5) * jitter;
        let centre = straight + wave;
        let d = (x - centre).abs() * period_mm;
        let across = smooth(1.0 - d / w.max(1e-4));
        if across <= 0.0 {
            continue;
        }
        // Breaks every 8–20 mm of length.
        let gap = noise1(key ^ 13, k, pt.z / (8.0 + 12.0 * h(3)) + 7.0 * h(5));
        let along = smooth((gap - breaks) / 0.15 + 0.5);
        best = best.max(across * along * (0.6 + 0.4 * h(6)));
    }
    best
}

/// Whether texel `i` lies on the body (its band chart or a cap chart, not a branch slot): by its
/// chart's kind, never by its place in the atlas.
fn is_body(grid: &Grid, i: usize) -> bool {
    let c = grid.chart[i];
    c == 0 || (c != super::grid::NO_CHART && usize::from(c) >= super::grid::CAP_INDEX)
}

/// Ribs at fixed turns around the body (see the module doc): the nearest rib's bump, `half_width_mm`
/// to each side of its centre, times its strength along it.
fn ribs(
    pt: &SurfacePoint,
    count: u32,
    phase: f32,
    half_width_mm: f32,
    vary: f32,
    inv_cell: f32,
    key: u64,
) -> f32 {
    let x = pt.turn * count as f32 - phase;
    let k = x.round();
    let d = (x - k).abs() * std::f32::consts::TAU * pt.r / count as f32;
    if d >= half_width_mm {
        return 0.0;
    }
    let across = smooth(1.0 - d / half_width_mm.max(1e-4));
    if vary <= 0.0 {
        return across;
    }
    let k = (k as i64).rem_euclid(i64::from(count));
    let along = noise1(key, k, pt.z * inv_cell + 3.0 * hash2(key ^ 1, k, 0x7269));
    across * (1.0 - vary * along)
}

/// Rings around the body along its length (see the module doc).
fn rings(
    pt: &SurfacePoint,
    spacing_mm: f32,
    width_mm: f32,
    jitter: f32,
    breaks: f32,
    key: u64,
) -> f32 {
    let wob_cell = 1.0 / (3.0 * spacing_mm);
    let wobble = (value_noise3(key ^ 7, pt.p.map(|x| x * wob_cell)) - 0.5) * jitter * spacing_mm;
    let y = (pt.z + wobble) / spacing_mm;
    let k0 = y.floor() as i64;
    let around = pt.p.map(|x| x / (2.0 * spacing_mm).max(2.0));
    let mut best = 0.0f32;
    for dk in -1..=1i64 {
        let k = k0 + dk;
        let h = |s: u64| hash2(key ^ s, k, 0x7269);
        let centre = k as f32 + 0.5 + (h(1) - 0.5) * jitter * 0.8;
        let w = width_mm * (1.0 + (h(2) - 0.5) * jitter) * 0.5 / spacing_mm;
        let across = smooth(1.0 - (y - centre).abs() / w.max(1e-4));
        if across <= 0.0 {
            continue;
        }
        let gap = value_noise3(key ^ (k as u64).wrapping_mul(0x9e37_79b9), around);
        let along = smooth((gap - breaks) / 0.15 + 0.5);
        best = best.max(across * along * (0.6 + 0.4 * h(3)));
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn speck(spacing: f32, radius: f32) -> CompiledSurface {
        CompiledSurface::new(&SurfaceField::Speckles {
            spacing_mm: spacing,
            density: 1.0,
            radius_mm: radius,
            salt: 3,
        })
    }

    #[test]
    fn speckles_keep_their_size_in_mm_whatever_the_radius_of_the_body() {
        // Dots 0.4 mm across on a 2 mm lattice: the lit share of a band of skin is the same on
        // a body of radius 10 mm and of 40 mm (a chart pattern would shrink or grow with it).
        let f = speck(2.0, 0.4);
        let share = |r: f32| {
            let (mut lit, mut n) = (0, 0);
            for i in 0..400 {
                for j in 0..400 {
                    let pt = SurfacePoint::new(i as f32 / 400.0, r, j as f32 * 0.05, 0);
                    lit += usize::from(f.eval(&pt, 0.5) > 0.5);
                    n += 1;
                }
            }
            lit as f32 / n as f32
        };
        let (a, b) = (share(10.0), share(40.0));
        assert!(a > 0.01 && b > 0.01, "{a} {b}");
        assert!(
            (a / b - 1.0).abs() < 0.25,
            "share {a} at r 10 mm, {b} at r 40 mm"
        );
    }

    #[test]
    fn the_8_cell_search_finds_every_dot() {
        // Against a search of all 27 cells around the point.
        let (spacing, radius) = (1.0, 0.5);
        let f = speck(spacing, radius);
        let key = match &f.node {
            Node::Speckles { key, .. } => *key,
            _ => unreachable!(),
        };
        for i in 0..5000 {
            let t = i as f32 * 0.618_034;
            let pt = SurfacePoint::new(t.fract(), 5.0 + (t * 0.37).fract(), t * 0.011, 0);
            let q = pt.p;
            let c = q.map(|x| x.floor() as i32);
            let mut best = 0.0f32;
            for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let g = [c[0] + dx, c[1] + dy, c[2] + dz];
                        if let Some((centre, r)) = cell_dot(key, g, 1.0, radius) {
                            let d2: f32 = (0..3)
                                .map(|a| (q[a] - centre[a]) * (q[a] - centre[a]))
                                .sum();
                            best = best.max(((r - d2.sqrt()) / (r * 0.33)).clamp(0.0, 1.0));
                        }
                    }
                }
            }
            assert_eq!(f.eval(&pt, 0.5), best, "at {q:?}");
        }
    }

    #[test]
    fn streaks_run_along_the_body_and_fade_at_the_poles() {
        let f = CompiledSurface::new(&SurfaceField::Streaks {
            count: 40,
            width_mm: 1.5,
            jitter: 0.6,
            breaks: 0.0,
            fade_mm: 10.0,
            salt: 1,
        });
        // Along a meridian the value changes slowly; around a parallel it alternates.
        let around: Vec<f32> = (0..2000)
            .map(|i| f.eval(&SurfacePoint::new(i as f32 / 2000.0, 35.0, 40.0, 0), 0.5))
            .collect();
        let crossings = around
            .windows(2)
            .filter(|w| (w[0] > 0.5) != (w[1] > 0.5))
            .count();
        assert!(crossings >= 40, "{crossings} edges around");
        let pole = (0..2000)
            .map(|i| f.eval(&SurfacePoint::new(i as f32 / 2000.0, 0.5, 1.0, 0), 0.5))
            .fold(0.0f32, f32::max);
        assert!(pole < 0.01, "streaks fade at the pole: {pole}");
    }

    #[test]
    fn a_lattice_noise_stays_close_to_the_exact_one() {
        // A 40 mm noise on 0.5 mm texels: 80 texels a cell, sampled every 8 and interpolated,
        // across the u seam and to the charts' last rows.
        let grid = Grid::new(&crate::atlas::SurfaceMetric::uniform(128, 0.5, 0.5)).unwrap();
        let field = SurfaceField::Noise {
            cell_mm: 40.0,
            octaves: 2,
            low: 0.0,
            high: 1.0,
            salt: 9,
        };
        let exact = CompiledSurface::new(&field);
        let fast = CompiledSurface::for_grid(&field, 0.5, grid.len());
        assert!(matches!(&fast.node, Node::Noise { lattice: Some(l), .. } if l.step == 8));
        let mut worst = 0.0f32;
        for i in (0..grid.len()).filter(|&i| grid.chart[i] != crate::stages::ageing::grid::NO_CHART)
        {
            let pt = SurfacePoint::at_texel(&grid, i);
            worst = worst.max((fast.eval_texel(&grid, i, &pt, 0.5) - exact.eval(&pt, 0.5)).abs());
        }
        assert!(worst < 0.03, "lattice error {worst}");
    }

    #[test]
    fn ribs_keep_their_width_in_mm_and_pole_caps_keep_to_their_end() {
        // 4 ribs 6 mm wide: at radius 20 mm and at 40 mm the lit arc around is 4 × 6 mm
        // (a band of chart u would be twice as wide in mm at 40 mm as at 20 mm).
        let f = CompiledSurface::new(&SurfaceField::Ribs {
            count: 4,
            phase: 0.5,
            width_mm: 6.0,
            vary: 0.0,
            cell_mm: 20.0,
            fade_mm: 0.0,
            salt: 1,
        });
        let lit_mm = |r: f32| {
            let n = 20_000;
            let lit = (0..n)
                .filter(|&i| f.eval(&SurfacePoint::new(i as f32 / n as f32, r, 50.0, 0), 0.5) > 0.5)
                .count();
            lit as f32 / n as f32 * std::f32::consts::TAU * r
        };
        let (a, b) = (lit_mm(20.0), lit_mm(40.0));
        assert!(
            (a / b - 1.0).abs() < 0.03,
            "{a} mm lit at r 20, {b} mm at r 40"
        );
        // The smooth bump is lit over about half its width.
        assert!((a / (4.0 * 6.0) - 0.5).abs() < 0.1, "{a} mm");
        // A rib's centre is at turn (k + phase) / count.
        let at = |t: f32| f.eval(&SurfacePoint::new(t, 30.0, 50.0, 0), 0.5);
        assert!(
            at(0.125) > 0.99 && at(0.0) < 0.01,
            "{} {}",
            at(0.125),
            at(0.0)
        );
        let cap = CompiledSurface::new(&SurfaceField::Pole {
            end: PoleEnd::Tip,
            keys: vec![[0.0, 1.0], [4.0, 1.0], [6.0, 0.0]],
        });
        let pole = |r: f32, v: f32| cap.eval(&SurfacePoint::new(0.3, r, 0.0, 0), v);
        assert_eq!(
            (pole(3.0, 0.9), pole(5.0, 0.9), pole(8.0, 0.9)),
            (1.0, 0.5, 0.0)
        );
        assert_eq!(pole(3.0, 0.1), 0.0, "the root end has no tip cap");
        // Texels beyond a cap skip it: where it is non-zero is known from its keys alone.
        assert_eq!(cap.support, Some((true, 6.0)));
        let open = CompiledSurface::new(&SurfaceField::Pole {
            end: PoleEnd::Root,
            keys: vec![[0.0, 0.0], [4.0, 1.0]],
        });
        assert_eq!(
            open.support, None,
            "a cap whose last key is not 0 reaches everywhere"
        );
    }

    #[test]
    fn rings_run_around_the_body() {
        let f = CompiledSurface::new(&SurfaceField::Rings {
            spacing_mm: 3.0,
            width_mm: 0.8,
            jitter: 0.3,
            breaks: 0.0,
            salt: 2,
        });
        let along: Vec<f32> = (0..3000)
            .map(|i| f.eval(&SurfacePoint::new(0.3, 12.0, i as f32 * 0.05, 0), 0.5))
            .collect();
        let crossings = along
            .windows(2)
            .filter(|w| (w[0] > 0.5) != (w[1] > 0.5))
            .count();
        // 150 mm at about 3 mm: some 50 rings, two edges each.
        assert!((60..=140).contains(&crossings), "{crossings} edges along");
    }
}
