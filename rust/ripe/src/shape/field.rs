//! # Metaball field, evaluated sparsely (paper §III-A step 5; Blinn 1982, Wyvill et al. 1986)
//!
//! One metaball sits at every mesh-a vertex. Each ball adds `w · (1 − r²/R²)³` inside its radius
//! `R` (the Wyvill "soft object" kernel, the same one Blender's metaballs use) and nothing
//! outside, so the field is compactly supported and only lattice corners within `R` of a ball are
//! ever evaluated.
//!
//! **Sparse layout.** Lattice corner `(i, j, k)` sits at `(i, j, k) · cell_size` in world space.
//! Corners are grouped in blocks of [`BLOCK`]³; a block exists only when some ball reaches one of
//! its corners (or the corner one step above it, so that every marching-cubes cell with a
//! non-zero corner has its lowest corner in a stored block). Blocks are numbered in raster order
//! of their block coordinates, which makes every later loop deterministic. Only a small index of
//! `u32`s covers the bounding box of the blocks (one entry per 512 corners); the field values
//! themselves exist for touched blocks only, and their number is checked against
//! [`Limits::max_grid_cells`] before anything is allocated.
//!
//! **Weights and iso level.** A ball's weight is its vertex's share of mesh-a's area (a third of
//! the adjacent triangles' areas) times `4 / (π R²)`. A dense sheet of such balls then has the
//! field `(1 − z²/R²)⁴` at a distance `z` from the sheet (integrate the kernel over the plane), so
//! the field is about 1 on mesh-a whatever its sampling density (poles, where fans crowd
//! vertices, included). The iso level is [`ISO_LEVEL`] = 0.5, which puts the surface
//! `R·√(1 − 0.5^¼) ≈ 0.399 R` outside mesh-a ([`surface_offset`]).
//!
//! **Shell → solid.** Because the balls sit *on* mesh-a, the set `field > iso` is a thick shell
//! around it, only about `0.8 R` thick: marching cubes would find its outer and its inner side,
//! and where the shell is barely thicker than a cell, tunnels between them. [`evaluate_solid`]
//! (used by the pipeline) therefore also sums, per corner, each ball's kernel times the offset
//! along the ball's outward normal; a negative sum means the corner lies on mesh-a's inner side
//! and it is made solid. [`fill_interior`] then floods the outside from the lattice's border and
//! makes everything it cannot reach solid (the deep inside, away from every ball). Marching cubes
//! then sees one solid and finds only its outer surface. As a last guard
//! [`crate::shape::polygonize::keep_outer_component`] keeps the largest component of positive
//! volume, which also drops small disconnected fragments.
//!
//! **Cavities carved in the field.** Metaballs of radius `R` cannot follow a bowl whose bottom
//! bends tighter than `R`: summed over a stem cavity, they fill its bottom by about a third of a
//! ball radius. [`carve`] therefore cuts each cavity's solid out of the field after the solid is
//! made, as a signed-distance subtraction (Ricci 1973's constructive solids, blended by a
//! polynomial smooth minimum, Quílez 2013): the carved surface is mesh-a's cavity profile (a
//! surface of revolution about the end's axis, [`Carve`]) lifted by [`surface_offset`], turned
//! into a field that crosses [`ISO_LEVEL`] there with the slope the balls have at the skin, and
//! the field becomes the smooth minimum of the two. It acts only within the rim and fades out
//! towards it, so the rim stays the balls' rounded one; it only removes solid, so the skin stays
//! one closed surface; and it visits only the stored blocks in the cavity's bounding box.

use glam::Vec3;

use super::{SurfaceSettings, SweepMesh};
use crate::{Error, Limits, Result};

/// Edge of a field block in lattice corners.
pub const BLOCK: usize = 8;
/// Corners in one block.
pub const BLOCK_CORNERS: usize = BLOCK * BLOCK * BLOCK;
/// The iso level of the surface, on the normalised field (about 1 on mesh-a).
pub const ISO_LEVEL: f32 = 0.5;

/// Absent entry in [`SparseField::block_index`]: no ball reaches it, the field is 0.
pub const NO_BLOCK: u32 = u32::MAX;
/// Absent entry that [`fill_interior`] found inside the surface: its field is
/// [`SparseField::fill`].
pub const INTERIOR_BLOCK: u32 = u32::MAX - 1;

/// The metaball field on the lattice corners near the balls.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseField {
    /// Lattice spacing in metres.
    pub cell_size: f32,
    /// Block coordinate of `block_index[0]`.
    pub block_origin: [i32; 3],
    /// Extent of the block index along x, y, z (in blocks).
    pub block_dims: [usize; 3],
    /// Dense index over the blocks' bounding box: the stored block's number, [`NO_BLOCK`] or
    /// [`INTERIOR_BLOCK`].
    pub block_index: Vec<u32>,
    /// Block coordinates of the stored blocks, in raster (z, y, x) order.
    pub blocks: Vec<[i32; 3]>,
    /// Field values, [`BLOCK_CORNERS`] per stored block, x fastest.
    pub values: Vec<f32>,
    /// The field of [`INTERIOR_BLOCK`] entries (0 until [`fill_interior`] runs).
    pub fill: f32,
}

impl SparseField {
    /// Lattice corners held in memory (the touched cells).
    pub fn touched_corners(&self) -> u64 {
        self.values.len() as u64
    }

    /// The index entry at block coordinate `b` ([`NO_BLOCK`] outside the index).
    pub fn entry(&self, b: [i32; 3]) -> u32 {
        self.index_of(b).map_or(NO_BLOCK, |i| self.block_index[i])
    }

    /// Where block coordinate `b` sits in [`Self::block_index`] (`None` outside the index).
    #[inline]
    fn index_of(&self, b: [i32; 3]) -> Option<usize> {
        let mut idx = 0usize;
        for k in (0..3).rev() {
            let rel = b[k] - self.block_origin[k];
            if rel < 0 || rel as usize >= self.block_dims[k] {
                return None;
            }
            idx = idx * self.block_dims[k] + rel as usize;
        }
        Some(idx)
    }

    /// The block coordinate of entry `i` of [`Self::block_index`] (x fastest, then y, then z).
    #[inline]
    fn coord_of(&self, i: usize) -> [i32; 3] {
        let d = self.block_dims;
        [
            self.block_origin[0] + (i % d[0]) as i32,
            self.block_origin[1] + ((i / d[0]) % d[1]) as i32,
            self.block_origin[2] + (i / (d[0] * d[1])) as i32,
        ]
    }

    /// The stored block at block coordinate `b`, if any.
    pub fn block_at(&self, b: [i32; 3]) -> Option<u32> {
        let id = self.entry(b);
        (id < INTERIOR_BLOCK).then_some(id)
    }

    /// The field over an absent block at `b`: 0, or [`Self::fill`] inside the surface.
    pub fn absent_value(&self, b: [i32; 3]) -> f32 {
        if self.entry(b) == INTERIOR_BLOCK {
            self.fill
        } else {
            0.0
        }
    }

    /// The field at lattice corner `c` (0 outside the stored blocks).
    pub fn value(&self, c: [i32; 3]) -> f32 {
        let b = c.map(|x| x.div_euclid(BLOCK as i32));
        match self.block_at(b) {
            Some(id) => {
                let l = c.map(|x| x.rem_euclid(BLOCK as i32) as usize);
                self.values[id as usize * BLOCK_CORNERS + l[0] + BLOCK * (l[1] + BLOCK * l[2])]
            }
            None => self.absent_value(b),
        }
    }
}

/// How far (metres) the iso-surface sits outside mesh-a for these settings: the distance at
/// which a dense sheet of balls drops to [`ISO_LEVEL`], `R·√(1 − ISO_LEVEL^¼)` ≈ `0.399 R`.
/// Curvature and smoothing move it a little (convex parts sit slightly closer, the running
/// average shrinks it). The shape front end uses it to make the sweep that much smaller.
pub fn surface_offset(settings: &SurfaceSettings) -> f32 {
    settings.metaball_radius * (1.0 - libm::powf(ISO_LEVEL, 0.25)).sqrt()
}

/// Ball weights for mesh-a: each vertex's share of the area (a third of each adjacent triangle)
/// times `4 / (π R²)`, so a dense sheet has the field 1 on the sheet. Vertices in no triangle
/// get the mean weight.
pub fn ball_weights(mesh_a: &SweepMesh, radius: f32) -> Vec<f32> {
    let mut out = Vec::new();
    ball_weights_into(mesh_a, radius, &mut Vec::new(), &mut out);
    out
}

/// [`ball_weights`] into `out`, with `area` as working space (both cleared first).
fn ball_weights_into(mesh_a: &SweepMesh, radius: f32, area: &mut Vec<f64>, out: &mut Vec<f32>) {
    let n = mesh_a.positions.len();
    area.clear();
    area.resize(n, 0.0);
    for t in &mesh_a.triangles {
        let [a, b, c] = t.map(|i| mesh_a.positions[i as usize].as_dvec3());
        let third = (b - a).cross(c - a).length() / 6.0;
        for &i in t {
            area[i as usize] += third;
        }
    }
    weights_of_areas(area, radius, out);
}

/// [`ball_weights_into`] and [`ball_normals_into`] in one pass over mesh-a's triangles (the
/// same sums in the same order: the same weights and normals).
fn ball_weights_and_normals_into(
    mesh_a: &SweepMesh,
    radius: f32,
    area: &mut Vec<f64>,
    weights: &mut Vec<f32>,
    normals: &mut Vec<Vec3>,
) {
    let n = mesh_a.positions.len();
    area.clear();
    area.resize(n, 0.0);
    normals.clear();
    normals.resize(n, Vec3::ZERO);
    for t in &mesh_a.triangles {
        let [a, b, c] = t.map(|i| mesh_a.positions[i as usize]);
        let f = (b - a).cross(c - a);
        let [ad, bd, cd] = [a, b, c].map(|p| p.as_dvec3());
        let third = (bd - ad).cross(cd - ad).length() / 6.0;
        for &i in t {
            area[i as usize] += third;
            normals[i as usize] += f;
        }
    }
    for v in normals.iter_mut() {
        *v = v.try_normalize().unwrap_or(Vec3::Y);
    }
    weights_of_areas(area, radius, weights);
}

/// The ball weights from each vertex's share of the area (see [`ball_weights`]).
fn weights_of_areas(area: &[f64], radius: f32, out: &mut Vec<f32>) {
    // The used vertices' areas summed in vertex order (as a collected list would be).
    let (mut sum, mut used) = (0.0f64, 0usize);
    for &a in area.iter().filter(|&&a| a > 0.0) {
        sum += a;
        used += 1;
    }
    let mean = if used == 0 {
        // No triangles: assume the balls are spaced one radius apart.
        f64::from(radius) * f64::from(radius)
    } else {
        sum / used as f64
    };
    let scale = 4.0 / (std::f64::consts::PI * f64::from(radius) * f64::from(radius));
    out.clear();
    out.extend(
        area.iter()
            .map(|&a| ((if a > 0.0 { a } else { mean }) * scale) as f32),
    );
}

/// Evaluates the field of balls at `centres` with `weights`, all of radius `radius`, on the
/// lattice of spacing `cell_size`, at the corners near the balls only.
///
/// Fails with [`Error::Argument`] on a non-positive or non-finite radius or cell size, a
/// non-finite centre or weight, or mismatched lengths; with [`Error::Limit`] when the touched
/// corners (or the block index over their bounding box) would exceed
/// [`Limits::max_grid_cells`]; with [`Error::Geometry`] when there is no ball.
pub fn evaluate(
    centres: &[Vec3],
    weights: &[f32],
    radius: f32,
    cell_size: f32,
    limits: &Limits,
) -> Result<SparseField> {
    let scratch = &mut FieldScratch::default();
    evaluate_impl(centres, weights, None, radius, cell_size, limits, scratch)
}

/// [`evaluate`] for a surface's balls with outward `normals`: the solid is the iso-level shell
/// *and* everything on the inner side of the balls' sheet. Besides the field, each corner sums
/// `w·k(r)·(p − c)·n` over the balls; where that is negative the corner lies inside mesh-a
/// and is raised to [`SparseField::fill`]. [`fill_interior`] then fills what lies deeper. The
/// solid no longer depends on the shell being thicker than a cell, so marching cubes finds the
/// outer surface only, with no tunnels to a hollow.
///
/// Fails like [`evaluate`], and with [`Error::Argument`] when `normals` has the wrong length.
pub fn evaluate_solid(
    centres: &[Vec3],
    weights: &[f32],
    normals: &[Vec3],
    radius: f32,
    cell_size: f32,
    iso: f32,
    limits: &Limits,
) -> Result<SparseField> {
    let scratch = &mut FieldScratch::default();
    evaluate_solid_with(
        centres, weights, normals, radius, cell_size, iso, limits, scratch,
    )
}

/// The balls of mesh-a made solid ([`ball_weights`], [`ball_normals`], [`evaluate_solid`]) in
/// the buffers of `scratch`: the same field, byte for byte. Hand it back with
/// [`FieldScratch::recycle`] when done.
pub(crate) fn solid_of_mesh_a(
    mesh_a: &SweepMesh,
    radius: f32,
    cell_size: f32,
    iso: f32,
    limits: &Limits,
    scratch: &mut FieldScratch,
) -> Result<SparseField> {
    let (mut weights, mut normals) = (
        std::mem::take(&mut scratch.weights),
        std::mem::take(&mut scratch.normals),
    );
    ball_weights_and_normals_into(
        mesh_a,
        radius,
        &mut scratch.area,
        &mut weights,
        &mut normals,
    );
    let f = evaluate_solid_with(
        &mesh_a.positions,
        &weights,
        &normals,
        radius,
        cell_size,
        iso,
        limits,
        scratch,
    );
    (scratch.weights, scratch.normals) = (weights, normals);
    f
}

/// [`evaluate_solid`] in the buffers of `scratch`.
#[allow(clippy::too_many_arguments)]
fn evaluate_solid_with(
    centres: &[Vec3],
    weights: &[f32],
    normals: &[Vec3],
    radius: f32,
    cell_size: f32,
    iso: f32,
    limits: &Limits,
    scratch: &mut FieldScratch,
) -> Result<SparseField> {
    if normals.len() != centres.len() {
        return Err(Error::argument(
            "normals",
            format!("{} normals for {} balls", normals.len(), centres.len()),
        ));
    }
    let mut f = evaluate_impl(
        centres,
        weights,
        Some(normals),
        radius,
        cell_size,
        limits,
        scratch,
    )?;
    let fill = 2.0 * iso.abs() + 1.0;
    f.fill = fill;
    for (v, s) in f.values.iter_mut().zip(&scratch.side) {
        if *s < 0.0 && *v <= iso {
            *v = fill;
        }
    }
    fill_interior_with(&mut f, iso, scratch);
    Ok(f)
}

/// Buffers the field stage reuses from one item to the next on a worker thread (part of
/// [`crate::shape::pipeline::Scratch`]): the ball weights and normals, the block index, the
/// stored blocks and their values, the side sums and the interior fill's flood. Each keeps the
/// largest size an item has needed; the results do not depend on what an earlier item left.
#[derive(Debug, Default)]
pub struct FieldScratch {
    area: Vec<f64>,
    weights: Vec<f32>,
    normals: Vec<Vec3>,
    block_index: Vec<u32>,
    blocks: Vec<[i32; 3]>,
    values: Vec<f32>,
    side: Vec<f32>,
    terms: [Vec<f32>; 4],
    low: Vec<u8>,
    reached: Vec<u8>,
    exterior: Vec<bool>,
    all_low: Vec<bool>,
    queue: Vec<u64>,
}

impl FieldScratch {
    /// Takes back the buffers of a field made with this scratch, for the next item.
    pub fn recycle(&mut self, field: SparseField) {
        self.block_index = field.block_index;
        self.blocks = field.blocks;
        self.values = field.values;
    }

    /// Bytes of heap the buffers hold (their capacities).
    pub fn heap_bytes(&self) -> usize {
        self.area.capacity() * 8
            + self.weights.capacity() * 4
            + self.normals.capacity() * std::mem::size_of::<Vec3>()
            + self.block_index.capacity() * 4
            + self.blocks.capacity() * 12
            + self.values.capacity() * 4
            + self.side.capacity() * 4
            + self.terms.iter().map(|t| t.capacity() * 4).sum::<usize>()
            + self.low.capacity()
            + self.reached.capacity()
            + self.exterior.capacity()
            + self.all_low.capacity()
            + self.queue.capacity() * 8
    }
}

/// Samples of a [`Carve`] profile, from the axis (index 0) to the rim.
pub const CARVE_SAMPLES: usize = 33;
/// Fraction of the rim radius where a carve starts fading out (fully gone at the rim).
pub const CARVE_FADE: f32 = 0.75;
/// Blend width of the carve's smooth minimum, in field units (about a fifth of a ball radius
/// in distance at the skin), which rounds the line where the carve meets the balls' surface.
pub const CARVE_BLEND: f32 = 0.2;

/// A cavity to cut out of the solid: the surface of revolution about `axis` through `bottom`
/// whose height above `bottom` at distance `ρ` from the axis is `profile` (linear between
/// [`CARVE_SAMPLES`] samples evenly spaced over `[0, radius]`). Everything above it, within
/// `radius` of the axis, is removed (see the module notes); heights are mesh-a's, and [`carve`]
/// lifts them by the skin's offset from mesh-a.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Carve {
    /// The cavity's bottom on mesh-a (the end's pole), metres.
    pub bottom: Vec3,
    /// The end's outward axis (unit).
    pub axis: Vec3,
    /// Rim radius, metres: nothing farther from the axis is carved.
    pub radius: f32,
    /// Heights above `bottom` along `axis`, metres, [`CARVE_SAMPLES`] of them.
    pub profile: Vec<f32>,
}

impl Carve {
    /// `(height of the carved surface above the bottom, its slope dh/dρ)` at distance `rho`
    /// from the axis, before the skin's offset.
    fn surface_at(&self, rho: f32) -> (f32, f32) {
        let n = self.profile.len();
        let step = self.radius / (n - 1) as f32;
        let x = (rho / step).max(0.0);
        let i = (x as usize).min(n - 2);
        let t = (x - i as f32).min(1.0);
        let (a, b) = (self.profile[i], self.profile[i + 1]);
        (a + (b - a) * t, (b - a) / step)
    }

    /// The corner range `(lo, hi)` (inclusive, in lattice units of `cell_size`) of the box
    /// around everything this carve may change, `margin` metres wide on every side.
    fn corner_box(&self, offset: f32, margin: f32, cell_size: f32) -> ([i32; 3], [i32; 3]) {
        let top = self.profile.iter().copied().fold(0.0f32, f32::max) + offset + margin;
        let (a, b) = (
            self.bottom - self.axis * margin,
            self.bottom + self.axis * top,
        );
        let reach = self.radius + margin;
        let (mut lo, mut hi) = ([0i32; 3], [0i32; 3]);
        for k in 0..3 {
            let e = reach * (1.0 - self.axis[k] * self.axis[k]).max(0.0).sqrt();
            lo[k] = ((a[k].min(b[k]) - e) / cell_size).floor() as i32;
            hi[k] = ((a[k].max(b[k]) + e) / cell_size).ceil() as i32;
        }
        (lo, hi)
    }
}

/// `x.floor() as i64`, bit for bit (saturating; NaN gives 0), without a library call: `as`
/// truncates toward zero, one less where that rounded up.
#[inline]
fn floor_i64(x: f32) -> i64 {
    let t = x as i64;
    if (t as f32) > x {
        t.saturating_sub(1)
    } else {
        t
    }
}

/// `x.ceil() as i64`, bit for bit (saturating; NaN gives 0), as [`floor_i64`].
#[inline]
fn ceil_i64(x: f32) -> i64 {
    let t = x as i64;
    if (t as f32) < x {
        t.saturating_add(1)
    } else {
        t
    }
}

/// The field's slope (per metre) across the skin of a dense sheet of balls of radius `radius`:
/// the derivative of `(1 − z²/R²)⁴` at the skin's distance `z = offset` from the sheet.
fn skin_gradient(radius: f32, offset: f32) -> f32 {
    let q = 1.0 - offset * offset / (radius * radius);
    8.0 * offset / (radius * radius) * q * q * q
}

/// Polynomial smooth minimum of `a` and `b` with blend width `k` (Quílez 2013): `min(a, b)`
/// once they differ by `k` or more, and C¹ across.
fn smooth_min(a: f32, b: f32, k: f32) -> f32 {
    let h = (0.5 + 0.5 * (b - a) / k).clamp(0.0, 1.0);
    b + (a - b) * h - k * h * (1.0 - h)
}

/// Cuts `carves` out of the solid `field` of balls of radius `radius` whose skin sits `offset`
/// outside mesh-a (the pipeline passes [`surface_offset`]), at iso level `iso`: within each
/// carve's rim, the field becomes the smooth minimum of itself and a field that crosses `iso`
/// on the carve's surface lifted by `offset`, with the balls' slope there, fading back to the
/// balls' own field between [`CARVE_FADE`] of the rim radius and the rim. Only stored blocks
/// in each carve's bounding box are visited; absent blocks are left as they are (outside
/// ones are empty already, and the deep inside lies below every carve, which follows
/// mesh-a's own cavity).
pub fn carve(field: &mut SparseField, carves: &[Carve], radius: f32, offset: f32, iso: f32) {
    let grad = skin_gradient(radius, offset).max(1e-6);
    let h = field.cell_size;
    let margin = CARVE_BLEND / grad + h;
    let b = BLOCK as i32;
    for c in carves {
        if c.radius.is_nan() || c.radius <= 0.0 || c.profile.len() < 2 {
            continue;
        }
        let (lo, hi) = c.corner_box(offset, margin, h);
        let (blo, bhi) = (lo.map(|x| x.div_euclid(b)), hi.map(|x| x.div_euclid(b)));
        for bz in blo[2]..=bhi[2] {
            for by in blo[1]..=bhi[1] {
                for bx in blo[0]..=bhi[0] {
                    let Some(id) = field.block_at([bx, by, bz]) else {
                        continue;
                    };
                    let base = id as usize * BLOCK_CORNERS;
                    let origin = [bx * b, by * b, bz * b];
                    carve_block(
                        &mut field.values[base..base + BLOCK_CORNERS],
                        origin,
                        (lo, hi),
                        c,
                        (h, grad, offset, iso),
                    );
                }
            }
        }
    }
}

/// [`carve`] over the corners of one block (lattice origin `origin`) inside `range`.
fn carve_block(
    values: &mut [f32],
    origin: [i32; 3],
    range: ([i32; 3], [i32; 3]),
    c: &Carve,
    (h, grad, offset, iso): (f32, f32, f32, f32),
) {
    let b = BLOCK as i32;
    let (lo, hi) = range;
    let span = |k: usize| (lo[k].max(origin[k]), hi[k].min(origin[k] + b - 1));
    let ((x0, x1), (y0, y1), (z0, z1)) = (span(0), span(1), span(2));
    for z in z0..=z1 {
        for y in y0..=y1 {
            for x in x0..=x1 {
                let p = Vec3::new(x as f32, y as f32, z as f32) * h - c.bottom;
                let up = p.dot(c.axis);
                let rho = (p - c.axis * up).length();
                if rho >= c.radius {
                    continue;
                }
                let (top, slope) = c.surface_at(rho);
                // Signed distance below the carved surface, to first order.
                let depth = (top + offset - up) / (1.0 + slope * slope).sqrt();
                let k = ((z - origin[2]) * b * b + (y - origin[1]) * b + (x - origin[0])) as usize;
                let v = values[k];
                let carved = smooth_min(v, iso + grad * depth, CARVE_BLEND);
                let f = ((rho / c.radius - CARVE_FADE) / (1.0 - CARVE_FADE)).clamp(0.0, 1.0);
                let fade = f * f * (3.0 - 2.0 * f);
                values[k] = carved + (v - carved) * fade;
            }
        }
    }
}

/// Area-weighted outward vertex normals of mesh-a (unit; +Y where undefined).
pub fn ball_normals(mesh_a: &SweepMesh) -> Vec<Vec3> {
    let mut n = Vec::new();
    ball_normals_into(mesh_a, &mut n);
    n
}

/// [`ball_normals`] into `n` (cleared first).
fn ball_normals_into(mesh_a: &SweepMesh, n: &mut Vec<Vec3>) {
    n.clear();
    n.resize(mesh_a.positions.len(), Vec3::ZERO);
    for t in &mesh_a.triangles {
        let [a, b, c] = t.map(|i| mesh_a.positions[i as usize]);
        let f = (b - a).cross(c - a);
        for &i in t {
            n[i as usize] += f;
        }
    }
    for v in n.iter_mut() {
        *v = v.try_normalize().unwrap_or(Vec3::Y);
    }
}

/// The field in the buffers of `scratch`, and with `normals` the per-corner side sums in
/// `scratch.side` (empty without).
fn evaluate_impl(
    centres: &[Vec3],
    weights: &[f32],
    normals: Option<&[Vec3]>,
    radius: f32,
    cell_size: f32,
    limits: &Limits,
    scratch: &mut FieldScratch,
) -> Result<SparseField> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(Error::argument(
            "metaball_radius",
            format!("must be a positive finite length in metres (got {radius})"),
        ));
    }
    if !(cell_size.is_finite() && cell_size > 0.0) {
        return Err(Error::argument(
            "cell_size",
            format!("must be a positive finite length in metres (got {cell_size})"),
        ));
    }
    if centres.len() != weights.len() {
        return Err(Error::argument(
            "weights",
            format!("{} weights for {} balls", weights.len(), centres.len()),
        ));
    }
    if centres.is_empty() {
        return Err(Error::Geometry(
            "field: no metaballs (mesh-a has no vertex)".into(),
        ));
    }
    if let Some(i) = centres.iter().position(|c| !c.is_finite()) {
        return Err(Error::argument(
            "mesh_a.positions",
            format!("vertex {i} is not finite"),
        ));
    }
    if let Some(i) = weights.iter().position(|w| !w.is_finite()) {
        return Err(Error::argument(
            "weights",
            format!("weight {i} is not finite"),
        ));
    }
    let inv_h = 1.0 / cell_size;
    // Corner range of each ball, extended one corner downwards (see the module notes).
    // `ceil_i64` / `floor_i64`: `ceil() as i64` and `floor() as i64` without glam's libm calls
    // (three a ball and bound each, about 1 M instructions an item).
    let range = |c: Vec3| -> ([i64; 3], [i64; 3]) {
        let lo = ((c - Vec3::splat(radius)) * inv_h).to_array().map(ceil_i64);
        let hi = ((c + Vec3::splat(radius)) * inv_h)
            .to_array()
            .map(floor_i64);
        ([lo[0] - 1, lo[1] - 1, lo[2] - 1], hi)
    };
    let bdiv = |x: i64| x.div_euclid(BLOCK as i64);
    let mut bmin = [i64::MAX; 3];
    let mut bmax = [i64::MIN; 3];
    for &c in centres {
        let (lo, hi) = range(c);
        for k in 0..3 {
            bmin[k] = bmin[k].min(bdiv(lo[k]));
            bmax[k] = bmax[k].max(bdiv(hi[k]));
        }
    }
    let dims: [u64; 3] = std::array::from_fn(|k| (bmax[k] - bmin[k] + 1) as u64);
    let index_len = dims[0].saturating_mul(dims[1]).saturating_mul(dims[2]);
    Error::check_limit(
        "field block index entries (grid cells / 512)",
        index_len,
        limits.max_grid_cells,
    )?;
    if bmin
        .iter()
        .chain(&bmax)
        .any(|&b| b.unsigned_abs() > (i32::MAX as u64) / (BLOCK as u64 * 2))
    {
        return Err(Error::Limit {
            what: "field lattice coordinate",
            requested: bmin
                .iter()
                .chain(&bmax)
                .map(|b| b.unsigned_abs())
                .max()
                .unwrap_or(0),
            limit: (i32::MAX as u64) / (BLOCK as u64 * 2),
        });
    }
    let dims_us = dims.map(|d| d as usize);
    let flat = |b: [i64; 3]| -> usize {
        ((b[2] - bmin[2]) as usize * dims_us[1] + (b[1] - bmin[1]) as usize) * dims_us[0]
            + (b[0] - bmin[0]) as usize
    };

    // Mark the touched blocks.
    let mut block_index = std::mem::take(&mut scratch.block_index);
    block_index.clear();
    block_index.resize(index_len as usize, 0);
    for &c in centres {
        let (lo, hi) = range(c);
        for bz in bdiv(lo[2])..=bdiv(hi[2]) {
            for by in bdiv(lo[1])..=bdiv(hi[1]) {
                let row = flat([bdiv(lo[0]), by, bz]);
                let n = (bdiv(hi[0]) - bdiv(lo[0]) + 1) as usize;
                block_index[row..row + n].fill(1);
            }
        }
    }
    let touched = block_index.iter().filter(|&&m| m != 0).count() as u64;
    Error::check_limit(
        "touched grid cells",
        touched * BLOCK_CORNERS as u64,
        limits.max_grid_cells,
    )?;

    // Number the blocks in raster order.
    let mut blocks = std::mem::take(&mut scratch.blocks);
    blocks.clear();
    blocks.reserve(touched as usize);
    for (i, slot) in block_index.iter_mut().enumerate() {
        if *slot != 0 {
            *slot = blocks.len() as u32;
            let x = i % dims_us[0];
            let y = (i / dims_us[0]) % dims_us[1];
            let z = i / (dims_us[0] * dims_us[1]);
            blocks.push([
                (bmin[0] + x as i64) as i32,
                (bmin[1] + y as i64) as i32,
                (bmin[2] + z as i64) as i32,
            ]);
        } else {
            *slot = NO_BLOCK;
        }
    }

    // Accumulate every ball, block by block, over the corners of its box; the kernel is
    // clamped at 0 outside the radius, so the inner loop has no branch.
    let mut values = std::mem::take(&mut scratch.values);
    values.clear();
    values.resize(blocks.len() * BLOCK_CORNERS, 0.0);
    let side = &mut scratch.side;
    side.clear();
    if normals.is_some() {
        side.resize(blocks.len() * BLOCK_CORNERS, 0.0);
    }
    let side = &mut side[..];
    let inv_r2 = 1.0 / (radius * radius);
    let [fx, fy, fz, dxn] = &mut scratch.terms;
    let axis_terms = |out: &mut Vec<f32>, lo: i64, hi: i64, c: f32| {
        out.clear();
        out.extend((lo..=hi).map(|i| {
            let d = i as f32 * cell_size - c;
            d * d * inv_r2
        }));
    };
    let b = BLOCK as i64;
    for (ball, (&c, &w)) in centres.iter().zip(weights).enumerate() {
        let normal = normals.map(|n| n[ball]);
        let (lo, hi) = range(c);
        let lo = [lo[0] + 1, lo[1] + 1, lo[2] + 1];
        axis_terms(fx, lo[0], hi[0], c.x);
        axis_terms(fy, lo[1], hi[1], c.y);
        axis_terms(fz, lo[2], hi[2], c.z);
        if let Some(n) = normal {
            // The x offsets along the normal, `dx · n.x`, once a ball.
            dxn.clear();
            dxn.extend((lo[0]..=hi[0]).map(|i| (i as f32 * cell_size - c.x) * n.x));
        }
        for bz in bdiv(lo[2])..=bdiv(hi[2]) {
            let (z0, z1) = (lo[2].max(bz * b), hi[2].min(bz * b + b - 1));
            for by in bdiv(lo[1])..=bdiv(hi[1]) {
                let (y0, y1) = (lo[1].max(by * b), hi[1].min(by * b + b - 1));
                for bx in bdiv(lo[0])..=bdiv(hi[0]) {
                    let (x0, x1) = (lo[0].max(bx * b), hi[0].min(bx * b + b - 1));
                    let id = block_index[flat([bx, by, bz])] as usize;
                    let xs = &fx[(x0 - lo[0]) as usize..=(x1 - lo[0]) as usize];
                    for z in z0..=z1 {
                        let tz = fz[(z - lo[2]) as usize];
                        if tz >= 1.0 {
                            continue;
                        }
                        for y in y0..=y1 {
                            let tyz = tz + fy[(y - lo[1]) as usize];
                            if tyz >= 1.0 {
                                continue;
                            }
                            let base = id * BLOCK_CORNERS
                                + BLOCK * ((y - by * b) as usize + BLOCK * (z - bz * b) as usize)
                                + (x0 - bx * b) as usize;
                            let len = xs.len();
                            let row = &mut values[base..base + len];
                            let Some(n) = normal else {
                                for (v, &tx) in row.iter_mut().zip(xs) {
                                    let t = (1.0 - tyz - tx).max(0.0);
                                    *v += w * t * t * t;
                                }
                                continue;
                            };
                            // With the side sum (the kernel times the offset along the
                            // normal) in the same pass, over equal-length slices so that the
                            // loop has no bounds check and vectorises.
                            let dyz = (y as f32 * cell_size - c.y) * n.y
                                + (z as f32 * cell_size - c.z) * n.z;
                            let srow = &mut side[base..base + len];
                            let dxs = &dxn[(x0 - lo[0]) as usize..][..len];
                            let terms = xs.iter().zip(dxs);
                            for ((v, sv), (&tx, &dx)) in row.iter_mut().zip(srow).zip(terms) {
                                let t = (1.0 - tyz - tx).max(0.0);
                                let k = w * t * t * t;
                                *v += k;
                                *sv += k * (dx + dyz);
                            }
                        }
                    }
                }
            }
        }
    }
    Ok(SparseField {
        cell_size,
        block_origin: [bmin[0] as i32, bmin[1] as i32, bmin[2] as i32],
        block_dims: dims_us,
        block_index,
        blocks,
        values,
        fill: 0.0,
    })
}

/// Marks everything the outside cannot reach as solid: a flood fill from the index's border over
/// the corners at or below `iso` (6-connected) and the absent blocks. Corners it does not reach
/// are raised to [`SparseField::fill`] (above `iso`), absent blocks it does not reach become
/// [`INTERIOR_BLOCK`]. The shell of balls around mesh-a then becomes a solid, so marching cubes
/// finds only the outer surface, however thin the shell is next to the cell size.
///
/// When the shell leaks (balls too sparse for their radius) the fill reaches the hollow too and
/// nothing changes; [`crate::shape::polygonize::keep_outer_component`] then still keeps the
/// outer side.
pub fn fill_interior(field: &mut SparseField, iso: f32) {
    fill_interior_with(field, iso, &mut FieldScratch::default());
}

/// [`fill_interior`] with the flood's buffers from `scratch`.
///
/// The flood runs over rows of corners: each stored block's 512 corners are 64 rows along x
/// (row `y + 8 z`), each row a byte of bits (bit `x`), one byte for the corners at or below
/// `iso` and one for those reached. A row taken from the work list spreads along x within its
/// low bits, then hands its reached bits to the four rows beside it (y ± 1, z ± 1, in this
/// block or the next) and its end bits to the rows across the x faces; a neighbour that is
/// absent or low everywhere is flooded whole, as a single node. The corners reached are those a
/// corner-by-corner flood reaches (the low corners 6-connected to the border), in about a
/// quarter of the work.
fn fill_interior_with(field: &mut SparseField, iso: f32, scratch: &mut FieldScratch) {
    const B: usize = BLOCK;
    const ROWS: usize = B * B;
    let dims = field.block_dims;
    let nb = field.blocks.len();
    // Per stored block, per row: the low corners' bits.
    let low = &mut scratch.low;
    low.clear();
    low.extend(field.values.chunks_exact(B).map(|row| {
        row.iter()
            .enumerate()
            .fold(0u8, |m, (x, &v)| m | (u8::from(v <= iso) << x))
    }));
    let low = &low[..];
    let reached = &mut scratch.reached;
    reached.clear();
    reached.resize(nb * ROWS, 0);
    let reached = &mut reached[..];
    let exterior = &mut scratch.exterior;
    exterior.clear();
    exterior.resize(field.block_index.len(), false);
    let exterior = &mut exterior[..];
    // Queue entries: a stored block's row (id * 64 + row), or an absent block's index entry with
    // the top bit set.
    const ABSENT: u64 = 1 << 63;
    let queue = &mut scratch.queue;
    queue.clear();
    let coord_of = |i: usize| field.coord_of(i);
    let index_of = |b: [i32; 3]| field.index_of(b);
    // Absent blocks and stored blocks with every corner low are flooded whole ("super" nodes):
    // their corners are 6-connected, so reaching one reaches all.
    let all_low = &mut scratch.all_low;
    all_low.clear();
    all_low.extend(low.chunks_exact(ROWS).map(|b| b.iter().all(|&r| r == 0xFF)));
    let all_low = &all_low[..];
    let is_super = |j: usize| {
        let id = field.block_index[j];
        id == NO_BLOCK || all_low[id as usize]
    };
    // Adds `bits` (those that are low) to row `row` of stored block `id`; queues it if it grew.
    let spread = |id: usize, row: usize, bits: u8, reached: &mut [u8], queue: &mut Vec<u64>| {
        let k = id * ROWS + row;
        let new = bits & low[k] & !reached[k];
        if new != 0 {
            reached[k] |= new;
            queue.push(k as u64);
        }
    };
    // Reaches the low corners of stored block `id` on its face `(axis, side)` (side 0: low face).
    let push_face =
        |id: usize, axis: usize, side: usize, reached: &mut [u8], queue: &mut Vec<u64>| {
            let edge = side * (B - 1);
            match axis {
                // Every row's end corner at x = edge.
                0 => (0..ROWS).for_each(|row| spread(id, row, 1 << edge, reached, queue)),
                // The rows at y = edge, whole.
                1 => (0..B).for_each(|z| spread(id, edge + B * z, 0xFF, reached, queue)),
                // The rows at z = edge, whole.
                _ => (0..B).for_each(|y| spread(id, y + B * edge, 0xFF, reached, queue)),
            }
        };
    // Reaches the neighbour of stored block `b` along `axis` in direction `dir`: a super node
    // whole, or `bits` of row `row` of a stored one.
    let across = |b: [i32; 3],
                  axis: usize,
                  dir: i32,
                  row: usize,
                  bits: u8,
                  reached: &mut [u8],
                  exterior: &mut [bool],
                  queue: &mut Vec<u64>| {
        let mut nb_c = b;
        nb_c[axis] += dir;
        let Some(j) = index_of(nb_c) else { return };
        if is_super(j) {
            if !exterior[j] {
                exterior[j] = true;
                queue.push(ABSENT | j as u64);
            }
        } else {
            spread(field.block_index[j] as usize, row, bits, reached, queue);
        }
    };

    // Seeds: the index's border.
    for (i, ext) in exterior.iter_mut().enumerate() {
        let c = [
            i % dims[0],
            (i / dims[0]) % dims[1],
            i / (dims[0] * dims[1]),
        ];
        let on_border = (0..3).any(|k| c[k] == 0 || c[k] == dims[k] - 1);
        if !on_border {
            continue;
        }
        if is_super(i) {
            *ext = true;
            queue.push(ABSENT | i as u64);
            continue;
        }
        let id = field.block_index[i] as usize;
        for k in 0..3 {
            if c[k] == 0 {
                push_face(id, k, 0, reached, queue);
            }
            if c[k] == dims[k] - 1 {
                push_face(id, k, 1, reached, queue);
            }
        }
    }

    // Flood.
    while let Some(node) = queue.pop() {
        if node & ABSENT != 0 {
            let i = (node & !ABSENT) as usize;
            let b = coord_of(i);
            for axis in 0..3 {
                for (dir, side) in [(-1i32, 1usize), (1, 0)] {
                    let mut nb_c = b;
                    nb_c[axis] += dir;
                    let Some(j) = index_of(nb_c) else { continue };
                    if is_super(j) {
                        if !exterior[j] {
                            exterior[j] = true;
                            queue.push(ABSENT | j as u64);
                        }
                    } else {
                        // The neighbour's face towards this block.
                        push_face(field.block_index[j] as usize, axis, side, reached, queue);
                    }
                }
            }
            continue;
        }
        let k = node as usize;
        let (id, row) = (k / ROWS, k % ROWS);
        // Along x within the row's low corners.
        let l = low[k];
        let mut m = reached[k];
        loop {
            let grown = (m | (m << 1) | (m >> 1)) & l;
            if grown == m {
                break;
            }
            m = grown;
        }
        reached[k] = m;
        let b = field.blocks[id];
        let (y, z) = (row % B, row / B);
        // Across the x faces: the row's end corners.
        if m & 1 != 0 {
            across(b, 0, -1, row, 1 << (B - 1), reached, exterior, queue);
        }
        if m & (1 << (B - 1)) != 0 {
            across(b, 0, 1, row, 1, reached, exterior, queue);
        }
        // The rows beside it along y and z.
        if y > 0 {
            spread(id, row - 1, m, reached, queue);
        } else {
            across(b, 1, -1, row + B - 1, m, reached, exterior, queue);
        }
        if y < B - 1 {
            spread(id, row + 1, m, reached, queue);
        } else {
            across(b, 1, 1, row - (B - 1), m, reached, exterior, queue);
        }
        if z > 0 {
            spread(id, row - B, m, reached, queue);
        } else {
            across(b, 2, -1, row + B * (B - 1), m, reached, exterior, queue);
        }
        if z < B - 1 {
            spread(id, row + B, m, reached, queue);
        } else {
            across(b, 2, 1, row - B * (B - 1), m, reached, exterior, queue);
        }
    }

    // Stored super blocks the flood reached are outside as a whole.
    for (j, &ext) in exterior.iter().enumerate() {
        let id = field.block_index[j];
        if ext && id != NO_BLOCK {
            let id = id as usize;
            reached[id * ROWS..(id + 1) * ROWS].fill(0xFF);
        }
    }
    // Everything not reached is inside.
    let fill = 2.0 * iso.abs() + 1.0;
    field.fill = fill;
    for (row, &r) in field.values.chunks_exact_mut(B).zip(&*reached) {
        for (x, v) in row.iter_mut().enumerate() {
            if r & (1 << x) == 0 && *v <= iso {
                *v = fill;
            }
        }
    }
    for (entry, ext) in field.block_index.iter_mut().zip(&*exterior) {
        if *entry == NO_BLOCK && !ext {
            *entry = INTERIOR_BLOCK;
        }
    }
}

#[cfg(test)]
mod tests {
    /// The one pass over mesh-a's triangles gives [`super::ball_weights`] and
    /// [`super::ball_normals`] bit for bit, on an ellipsoid's sweep and on one with a vertex in
    /// no triangle (the mean weight, the +Y normal).
    #[test]
    fn one_pass_weights_and_normals_are_the_separate_ones() {
        use super::{ball_normals, ball_weights, ball_weights_and_normals_into};
        use crate::shape::surface::synthetic::ellipsoid;
        use glam::Vec3;
        let mut a = ellipsoid(Vec3::ZERO, Vec3::new(0.03, 0.04, 0.035), 40, 20, 0);
        for lonely in [false, true] {
            if lonely {
                a.positions.push(Vec3::new(0.1, 0.0, 0.0));
                a.sweep.push(a.sweep[0]);
            }
            let (mut area, mut w, mut n) = (Vec::new(), Vec::new(), Vec::new());
            ball_weights_and_normals_into(&a, 0.005, &mut area, &mut w, &mut n);
            let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&w), bits(&ball_weights(&a, 0.005)), "lonely {lonely}");
            let flat = |v: &[Vec3]| v.iter().flat_map(|p| p.to_array()).collect::<Vec<_>>();
            assert_eq!(
                bits(&flat(&n)),
                bits(&flat(&ball_normals(&a))),
                "lonely {lonely}"
            );
        }
    }

    /// The lattice bounds without libm agree with `floor` / `ceil` then `as i64` everywhere:
    /// integers, halves, values a bit either side of an integer, both signs, zeros, beyond
    /// 2^23 (already integral) and past `i64`'s range (saturated), infinities and NaN.
    #[test]
    fn lattice_bounds_match_floor_and_ceil() {
        use super::{ceil_i64, floor_i64};
        let mut xs: Vec<f32> = vec![
            0.0,
            -0.0,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            1e-30,
            -1e-30,
            8388607.5,
            -8388607.5,
            8388608.0,
            1.0e19,
            -1.0e19,
            f32::MAX,
            f32::MIN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        // One unit in the last place larger or smaller in magnitude.
        let ulp = |x: f32, k: i32| f32::from_bits(x.to_bits().wrapping_add_signed(k));
        for i in -3000..3000 {
            for x in [
                i as f32 * 0.37,
                i as f32,
                i as f32 + 0.5,
                i as f32 * 1234.567,
            ] {
                xs.extend([x, ulp(x, 1), ulp(x, -1)]);
            }
        }
        for x in xs {
            assert_eq!(floor_i64(x), x.floor() as i64, "floor of {x:e}");
            assert_eq!(ceil_i64(x), x.ceil() as i64, "ceil of {x:e}");
        }
    }

    use super::*;
    use rand::Rng;

    /// The corner-by-corner flood [`fill_interior`] replaced (2026-12-24), kept to check the row
    /// flood against.
    fn fill_interior_by_corners(field: &mut SparseField, iso: f32) {
        const B: usize = BLOCK;
        let dims = field.block_dims;
        let nb = field.blocks.len();
        let mut reached = vec![false; nb * BLOCK_CORNERS];
        let mut exterior = vec![false; field.block_index.len()];
        // Queue entries: a stored block's corner (id * 512 + local), or an absent block's index
        // entry with the top bit set.
        const ABSENT: u64 = 1 << 63;
        let mut queue: Vec<u64> = Vec::new();
        let coord_of = |i: usize| field.coord_of(i);
        let index_of = |b: [i32; 3]| field.index_of(b);
        let low = |id: usize, local: usize| field.values[id * BLOCK_CORNERS + local] <= iso;
        // Absent blocks and stored blocks with every corner low are flooded whole ("super" nodes):
        // their corners are 6-connected, so reaching one reaches all.
        let all_low: Vec<bool> = field
            .values
            .chunks_exact(BLOCK_CORNERS)
            .map(|c| c.iter().all(|&v| v <= iso))
            .collect();
        let is_super = |j: usize| {
            let id = field.block_index[j];
            id == NO_BLOCK || all_low[id as usize]
        };
        // Pushes the low corners of stored block `id` on its face `(axis, side)` (side 0: low face).
        let push_face =
            |id: usize, axis: usize, side: usize, reached: &mut [bool], queue: &mut Vec<u64>| {
                for a in 0..B {
                    for b in 0..B {
                        let mut l = [0usize; 3];
                        l[axis] = side * (B - 1);
                        l[(axis + 1) % 3] = a;
                        l[(axis + 2) % 3] = b;
                        let local = l[0] + B * (l[1] + B * l[2]);
                        let k = id * BLOCK_CORNERS + local;
                        if !reached[k] && low(id, local) {
                            reached[k] = true;
                            queue.push(k as u64);
                        }
                    }
                }
            };

        // Seeds: the index's border.
        for (i, ext) in exterior.iter_mut().enumerate() {
            let c = [
                i % dims[0],
                (i / dims[0]) % dims[1],
                i / (dims[0] * dims[1]),
            ];
            let border: Vec<(usize, usize)> = (0..3)
                .flat_map(|k| {
                    let mut v = Vec::new();
                    if c[k] == 0 {
                        v.push((k, 0));
                    }
                    if c[k] == dims[k] - 1 {
                        v.push((k, 1));
                    }
                    v
                })
                .collect();
            if border.is_empty() {
                continue;
            }
            let id = field.block_index[i];
            if is_super(i) {
                *ext = true;
                queue.push(ABSENT | i as u64);
            } else {
                for (axis, side) in border {
                    push_face(id as usize, axis, side, &mut reached, &mut queue);
                }
            }
        }

        // Flood.
        while let Some(node) = queue.pop() {
            if node & ABSENT != 0 {
                let i = (node & !ABSENT) as usize;
                let b = coord_of(i);
                for axis in 0..3 {
                    for (dir, side) in [(-1i32, 1usize), (1, 0)] {
                        let mut nb_c = b;
                        nb_c[axis] += dir;
                        let Some(j) = index_of(nb_c) else { continue };
                        let id = field.block_index[j];
                        if is_super(j) {
                            if !exterior[j] {
                                exterior[j] = true;
                                queue.push(ABSENT | j as u64);
                            }
                        } else {
                            // The neighbour's face towards this block.
                            push_face(id as usize, axis, side, &mut reached, &mut queue);
                        }
                    }
                }
                continue;
            }
            let id = node as usize / BLOCK_CORNERS;
            let local = node as usize % BLOCK_CORNERS;
            let l = [local % B, (local / B) % B, local / (B * B)];
            let b = field.blocks[id];
            for axis in 0..3 {
                for dir in [-1i32, 1] {
                    let n = l[axis] as i32 + dir;
                    if (0..B as i32).contains(&n) {
                        let mut m = l;
                        m[axis] = n as usize;
                        let nl = m[0] + B * (m[1] + B * m[2]);
                        let k = id * BLOCK_CORNERS + nl;
                        if !reached[k] && low(id, nl) {
                            reached[k] = true;
                            queue.push(k as u64);
                        }
                        continue;
                    }
                    let mut nb_c = b;
                    nb_c[axis] += dir;
                    let Some(j) = index_of(nb_c) else { continue };
                    let nid = field.block_index[j];
                    if is_super(j) {
                        if !exterior[j] {
                            exterior[j] = true;
                            queue.push(ABSENT | j as u64);
                        }
                    } else {
                        let mut m = l;
                        m[axis] = if dir < 0 { B - 1 } else { 0 };
                        let nl = m[0] + B * (m[1] + B * m[2]);
                        let k = nid as usize * BLOCK_CORNERS + nl;
                        if !reached[k] && low(nid as usize, nl) {
                            reached[k] = true;
                            queue.push(k as u64);
                        }
                    }
                }
            }
        }

        // Stored super blocks the flood reached are outside as a whole.
        for (j, &ext) in exterior.iter().enumerate() {
            let id = field.block_index[j];
            if ext && id != NO_BLOCK {
                let id = id as usize;
                reached[id * BLOCK_CORNERS..(id + 1) * BLOCK_CORNERS].fill(true);
            }
        }
        // Everything not reached is inside.
        let fill = 2.0 * iso.abs() + 1.0;
        field.fill = fill;
        for (v, r) in field.values.iter_mut().zip(&reached) {
            if !r && *v <= iso {
                *v = fill;
            }
        }
        for (entry, ext) in field.block_index.iter_mut().zip(&exterior) {
            if *entry == NO_BLOCK && !ext {
                *entry = INTERIOR_BLOCK;
            }
        }
    }

    /// A field over a `n³` block index with each block stored with probability `stored` and each
    /// stored corner's value low (0.2) with probability `low`, else high (0.8).
    fn random_field(rng: &mut impl Rng, n: usize, stored: f64, low: f64) -> SparseField {
        let mut f = SparseField {
            cell_size: 0.01,
            block_origin: [-1, 2, -3],
            block_dims: [n, n, n],
            block_index: vec![NO_BLOCK; n * n * n],
            blocks: Vec::new(),
            values: Vec::new(),
            fill: 0.0,
        };
        for (i, entry) in f.block_index.iter_mut().enumerate() {
            if rng.random_bool(stored) {
                *entry = f.blocks.len() as u32;
                let c = [i % n, (i / n) % n, i / (n * n)];
                f.blocks
                    .push(std::array::from_fn(|k| f.block_origin[k] + c[k] as i32));
                let all_low = rng.random_bool(0.1);
                f.values.extend((0..BLOCK_CORNERS).map(|_| {
                    if all_low || rng.random_bool(low) {
                        0.2
                    } else {
                        0.8
                    }
                }));
            }
        }
        f
    }

    /// The row flood leaves every value, index entry and the fill as the corner flood does: on
    /// random fields (sparse to full, mostly low to mostly high, blocks low everywhere among
    /// them, indices one block wide) and on the solid of a sphere's balls.
    #[test]
    fn the_row_flood_is_the_corner_flood() {
        let mut rng = crate::rng::stream(5, "test.field.flood", 0);
        let mut cases = Vec::new();
        for n in [1usize, 2, 3, 5] {
            for stored in [0.3, 0.7, 1.0] {
                for low in [0.3, 0.6, 0.75, 0.9] {
                    cases.push(random_field(&mut rng, n, stored, low));
                }
            }
        }
        let ball =
            crate::shape::surface::synthetic::ellipsoid(Vec3::ZERO, Vec3::splat(0.04), 84, 42, 0);
        let w = ball_weights(&ball, 0.004);
        cases.push(evaluate(&ball.positions, &w, 0.004, 0.0015, &Limits::default()).unwrap());
        let scratch = &mut FieldScratch::default();
        for (k, case) in cases.into_iter().enumerate() {
            let (mut rows, mut corners) = (case.clone(), case);
            fill_interior_with(&mut rows, ISO_LEVEL, scratch);
            fill_interior_by_corners(&mut corners, ISO_LEVEL);
            assert_eq!(rows, corners, "case {k}");
        }
    }
}
