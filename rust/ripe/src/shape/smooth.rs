//! # Smoothing of mesh-b: the paper's running average, and Taubin's λ|μ (Taubin 1995)
//!
//! Both move every vertex towards the mean of its one-ring neighbours (umbrella Laplacian
//! `L(p) = mean(neighbours) − p`), all vertices at once from the previous iteration's positions
//! (Jacobi order, so the result does not depend on vertex order).
//!
//! * **Running average** (paper §III-A): `p ← p + λ L(p)` with λ = [`RUNNING_AVERAGE_LAMBDA`].
//!   It shrinks the shape a little at each iteration.
//! * **Taubin**: each iteration is a shrinking step `p ← p + λ L(p)` then an inflating step
//!   `p ← p + μ L(p)` with μ < −λ ([`TAUBIN_LAMBDA`], [`TAUBIN_MU`]); a low-pass filter that keeps
//!   the volume.

use glam::Vec3;

use super::SmoothingMode;

/// Step of the running average. Default value: 0.5.
pub const RUNNING_AVERAGE_LAMBDA: f32 = 0.5;
/// Taubin's shrinking factor λ. Default value: 0.5.
pub const TAUBIN_LAMBDA: f32 = 0.5;
/// Taubin's inflating factor μ (negative, `|μ| > λ`). Default value: −0.53.
pub const TAUBIN_MU: f32 = -0.53;

/// Vertex neighbourhoods in compressed rows: the neighbours of `v` are
/// `neighbours[offsets[v]..offsets[v + 1]]`, sorted and unique.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Adjacency {
    /// Row starts, one more than the vertex count.
    pub offsets: Vec<u32>,
    /// Neighbour vertex ids.
    pub neighbours: Vec<u32>,
}

impl Adjacency {
    /// The one-rings of a triangle mesh with `vertex_count` vertices.
    pub fn new(vertex_count: usize, triangles: &[[u32; 3]]) -> Self {
        Self::new_in(vertex_count, triangles, &mut SmoothScratch::default())
    }

    /// [`Self::new`] in the buffers of `scratch` (its `adjacency`'s, taken; give them back
    /// with [`SmoothScratch::recycle`]).
    fn new_in(vertex_count: usize, triangles: &[[u32; 3]], scratch: &mut SmoothScratch) -> Self {
        let SmoothScratch {
            degree,
            offsets,
            fill,
            raw,
            seen,
            adjacency,
            ..
        } = scratch;
        degree.clear();
        degree.resize(vertex_count + 1, 0);
        let degree = &mut degree[..];
        for t in triangles {
            for &v in t {
                degree[v as usize] += 2;
            }
        }
        offsets.clear();
        offsets.resize(vertex_count + 1, 0);
        let offsets = &mut offsets[..];
        for v in 0..vertex_count {
            offsets[v + 1] = offsets[v] + degree[v];
        }
        fill.clear();
        fill.extend_from_slice(offsets);
        let fill = &mut fill[..];
        raw.clear();
        raw.resize(offsets[vertex_count] as usize, 0);
        let raw = &mut raw[..];
        for t in triangles {
            for k in 0..3 {
                let v = t[k] as usize;
                raw[fill[v] as usize] = t[(k + 1) % 3];
                raw[fill[v] as usize + 1] = t[(k + 2) % 3];
                fill[v] += 2;
            }
        }
        // Deduplicate each row (a closed mesh names every neighbour twice; `seen[n] == v` marks
        // one already kept), then sort what is kept.
        let mut neighbours = std::mem::take(&mut adjacency.neighbours);
        neighbours.clear();
        neighbours.reserve(raw.len() / 2);
        let mut out_offsets = std::mem::take(&mut adjacency.offsets);
        out_offsets.clear();
        out_offsets.resize(vertex_count + 1, 0);
        seen.clear();
        seen.resize(vertex_count, u32::MAX);
        let seen = &mut seen[..];
        for v in 0..vertex_count {
            let start = neighbours.len();
            for &n in &raw[offsets[v] as usize..offsets[v + 1] as usize] {
                let mark = &mut seen[n as usize];
                if *mark != v as u32 {
                    *mark = v as u32;
                    neighbours.push(n);
                }
            }
            neighbours[start..].sort_unstable();
            out_offsets[v + 1] = neighbours.len() as u32;
        }
        Adjacency {
            offsets: out_offsets,
            neighbours,
        }
    }

    /// Neighbours of vertex `v`.
    pub fn of(&self, v: usize) -> &[u32] {
        &self.neighbours[self.offsets[v] as usize..self.offsets[v + 1] as usize]
    }
}

/// One Laplacian step `p ← p + factor · (mean(neighbours) − p)` from `src` into `dst`.
fn laplacian_step(adj: &Adjacency, factor: f32, src: &[Vec3], dst: &mut [Vec3]) {
    for (v, out) in dst.iter_mut().enumerate() {
        let ring = adj.of(v);
        let p = src[v];
        if ring.is_empty() {
            *out = p;
            continue;
        }
        let mut sum = Vec3::ZERO;
        for &n in ring {
            sum += src[n as usize];
        }
        let mean = sum / ring.len() as f32;
        *out = p + factor * (mean - p);
    }
}

/// Smooths `positions` in place over the triangles' one-rings, `iterations` times.
pub fn smooth(
    positions: &mut [Vec3],
    triangles: &[[u32; 3]],
    mode: SmoothingMode,
    iterations: u32,
) {
    if iterations == 0 || positions.is_empty() {
        return;
    }
    smooth_with(
        positions,
        triangles,
        mode,
        iterations,
        &mut SmoothScratch::default(),
    );
}

/// Buffers smoothing reuses from one item to the next on a worker thread (part of
/// [`crate::shape::pipeline::Scratch`]): the one-rings and the positions of the previous
/// step. Each keeps the largest size an item has needed; the results do not depend on what an
/// earlier item left.
#[derive(Debug)]
pub struct SmoothScratch {
    degree: Vec<u32>,
    offsets: Vec<u32>,
    fill: Vec<u32>,
    raw: Vec<u32>,
    seen: Vec<u32>,
    adjacency: Adjacency,
    positions: Vec<Vec3>,
}

impl Default for SmoothScratch {
    fn default() -> Self {
        Self {
            degree: Vec::new(),
            offsets: Vec::new(),
            fill: Vec::new(),
            raw: Vec::new(),
            seen: Vec::new(),
            adjacency: Adjacency {
                offsets: Vec::new(),
                neighbours: Vec::new(),
            },
            positions: Vec::new(),
        }
    }
}

impl SmoothScratch {
    /// Takes back the arrays of an adjacency made in this scratch.
    fn recycle(&mut self, adjacency: Adjacency) {
        self.adjacency = adjacency;
    }

    /// Bytes of heap the buffers hold (their capacities).
    pub fn heap_bytes(&self) -> usize {
        (self.degree.capacity()
            + self.offsets.capacity()
            + self.fill.capacity()
            + self.raw.capacity()
            + self.seen.capacity()
            + self.adjacency.offsets.capacity()
            + self.adjacency.neighbours.capacity())
            * 4
            + self.positions.capacity() * std::mem::size_of::<Vec3>()
    }
}

/// [`smooth`] in the buffers of `scratch`: the same positions, bit for bit.
pub fn smooth_with(
    positions: &mut [Vec3],
    triangles: &[[u32; 3]],
    mode: SmoothingMode,
    iterations: u32,
    scratch: &mut SmoothScratch,
) {
    if iterations == 0 || positions.is_empty() {
        return;
    }
    let adj = Adjacency::new_in(positions.len(), triangles, scratch);
    let mut previous = std::mem::take(&mut scratch.positions);
    previous.clear();
    previous.extend_from_slice(positions);
    for _ in 0..iterations {
        match mode {
            SmoothingMode::RunningAverage => {
                laplacian_step(&adj, RUNNING_AVERAGE_LAMBDA, positions, &mut previous);
                positions.copy_from_slice(&previous);
            }
            SmoothingMode::Taubin => {
                laplacian_step(&adj, TAUBIN_LAMBDA, positions, &mut previous);
                laplacian_step(&adj, TAUBIN_MU, &previous, positions);
            }
        }
    }
    scratch.positions = previous;
    scratch.recycle(adj);
}

/// A pointed end of one tube ([`crate::shape::spec::TipTaper`]), drawn in by [`taper_mesh`] once
/// the skin's UVs are laid out. Marching cubes over metaballs of radius `R` cannot make a point:
/// a tube's end comes out as a round knob about `0.4 R` (the surface offset) wider than mesh-a's
/// end. The taper moves the skin's points near the end towards the tube's centre line, which
/// keeps the surface one closed, outward 2-manifold (see [`taper_mesh`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Taper {
    /// Mesh-a's pole at the end.
    pub pole: Vec3,
    /// The end's outward axis (unit).
    pub axis: Vec3,
    /// The tube's centre line near the end, as `(axial position, centre, mean tube radius)` with
    /// the axial position `(centre − pole) · axis` ascending (0 at the pole): the points are
    /// drawn towards the centre at their own axial position, so a bent end tapers about its own
    /// line.
    pub centre: Vec<(f32, Vec3, f32)>,
    /// Length of the tapered end along the axis, back from the skin's end (metres).
    pub length: f32,
    /// The radius factor at the skin's end, in `(0, 1]`.
    pub end_scale: f32,
    /// How far (metres) outside the tube a skin point may lie and still be fully this end's.
    pub reach: f32,
    /// Over how much farther (metres) the pull fades out, so that another branch's skin that
    /// runs past the end is left alone: the pipeline gives one surface offset.
    pub fade: f32,
}

impl Taper {
    /// The centre line's point and the tube's mean radius at axial position `t` (linear between
    /// the table's rows; past its ends straight on along the axis).
    fn centre_at(&self, t: f32) -> (Vec3, f32) {
        let c = &self.centre;
        let (Some(first), Some(last)) = (c.first(), c.last()) else {
            return (self.pole + self.axis * t, 0.0);
        };
        if t >= last.0 {
            return (last.1 + self.axis * (t - last.0), last.2);
        }
        if t <= first.0 {
            return (first.1 + self.axis * (t - first.0), first.2);
        }
        let i = c.partition_point(|e| e.0 <= t).clamp(1, c.len() - 1);
        let (a, b) = (c[i - 1], c[i]);
        let f = if b.0 > a.0 {
            (t - a.0) / (b.0 - a.0)
        } else {
            0.0
        };
        (a.1.lerp(b.1, f), a.2 + (b.2 - a.2) * f)
    }

    /// Farthest axial position the skin's end is looked for at: the metaballs' skin ends about
    /// one surface offset (`fade`) past mesh-a's pole.
    fn end_limit(&self) -> f32 {
        2.0 * self.fade
    }

    /// `(axial position, radial offset from the centre line, tube radius)` of point `p`.
    fn place(&self, p: Vec3) -> (f32, Vec3, f32) {
        let t = (p - self.pole).dot(self.axis);
        let (c, r) = self.centre_at(t);
        let d = p - c;
        (t, d - self.axis * d.dot(self.axis), r)
    }

    /// How much of the pull a point at distance `r` from the centre line gets where the tube's
    /// radius is `tube`: 1 within `tube + reach`, falling smoothly to 0 at `tube + reach + fade`.
    fn weight(&self, r: f32, tube: f32) -> f32 {
        let x = (r - tube - self.reach) / self.fade.max(1e-9);
        if x <= 0.0 {
            1.0
        } else if x >= 1.0 {
            0.0
        } else {
            1.0 - x * x * (3.0 - 2.0 * x)
        }
    }
}

impl Taper {
    /// The skin's end along the axis: the farthest of `positions` within the end's reach, up to
    /// [`Self::end_limit`] past the pole (`None` when none is).
    fn skin_end(&self, positions: &[[f32; 3]]) -> Option<f32> {
        let t_min = self.centre.first().map_or(0.0, |c| c.0);
        let mut end = f32::NEG_INFINITY;
        for &p in positions {
            let p = Vec3::from(p);
            let t = (p - self.pole).dot(self.axis);
            if t < t_min || t <= end || t > self.end_limit() {
                continue;
            }
            let (_, rho, tube) = self.place(p);
            if rho.length() <= tube + self.reach {
                end = t;
            }
        }
        end.is_finite().then_some(end)
    }

    /// Where point `p` goes for a skin ending at axial position `end` (see [`taper_mesh`]).
    fn map(&self, end: f32, p: Vec3) -> Vec3 {
        let t = (p - self.pole).dot(self.axis);
        let t0 = end - self.length;
        if t <= t0 || self.length <= 0.0 {
            return p;
        }
        let (_, rho, tube) = self.place(p);
        let w = self.weight(rho.length(), tube);
        if w <= 0.0 {
            return p;
        }
        let x = ((t - t0) / self.length).min(1.0);
        let pull = (1.0 - self.end_scale.clamp(0.0, 1.0)) * x * x * (3.0 - 2.0 * x);
        p - rho * (w * pull)
    }
}

/// Step of the central differences that carry a normal through [`Taper::map`] (metres).
const TAPER_NORMAL_STEP: f32 = 1e-5;

/// Draws the skin of `mesh` in at every end of `tips` ([`Taper`]), one end after the other,
/// moving positions and normals only (the UVs and triangles stay as laid out).
///
/// Each end's skin end is the farthest vertex along its axis within the end's reach; over the
/// `length` before it a point at axial position `t` keeps its axial position and has its
/// offset `ρ` from the centre line scaled by `1 − w(|ρ|) (1 − s(t))`, where `s` falls from 1 to
/// `end_scale` as a smoothstep over the length (C¹ where it starts) and `w` is [`Taper`]'s
/// radial fade. The map keeps the axial position and scales each plane's offsets by a factor
/// whose radial profile `|ρ| (1 − w (1 − s))` rises with `|ρ|` (its slope is at least `s > 0`
/// since `w` only falls), so it is one-to-one and orientation-preserving: the skin stays one
/// closed, outward 2-manifold of the same topology, and a vertex's copies along a seam stay
/// together (the map is a function of the position). Each normal is carried through the map's
/// Jacobian `J` (central differences) as `J⁻ᵀ n`. Points farther back than the length, or
/// beyond the fade, do not move.
pub fn taper_mesh(mesh: &mut crate::Mesh, tips: &[Taper]) {
    for tip in tips {
        let Some(end) = tip.skin_end(&mesh.positions) else {
            continue;
        };
        for (p, n) in mesh.positions.iter_mut().zip(mesh.normals.iter_mut()) {
            let x = Vec3::from(*p);
            let y = tip.map(end, x);
            if y == x {
                continue;
            }
            let h = TAPER_NORMAL_STEP;
            let col = |e: Vec3| (tip.map(end, x + e * h) - tip.map(end, x - e * h)) / (2.0 * h);
            let j = glam::Mat3::from_cols(col(Vec3::X), col(Vec3::Y), col(Vec3::Z));
            let m = Vec3::from(*n);
            let carried = if j.determinant().abs() > 1e-12 {
                (j.inverse().transpose() * m).normalize_or(m)
            } else {
                m
            };
            *p = y.to_array();
            *n = carried.to_array();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Limits;
    use crate::shape::{field, polygonize};

    /// A marching-cubes sphere of radius 1 (blocky, so smoothing has work to do).
    fn blocky_sphere() -> polygonize::TriMesh {
        let centres = [Vec3::ZERO];
        let f = field::evaluate(&centres, &[1.0], 1.6, 0.08, &Limits::default()).unwrap();
        // (1 − r²/R²)³ = t at r = 1.
        let b = 1.0f32 - 1.0 / (1.6 * 1.6);
        let t = b * b * b;
        polygonize::marching_cubes(&f, t, &Limits::default()).unwrap()
    }

    #[test]
    fn taubin_keeps_volume_where_averaging_shrinks() {
        use rand::Rng;
        let mut base = blocky_sphere();
        // Radial noise of ±1.5 %, so smoothing has something to remove.
        let mut rng = crate::rng::stream(3, "test.smooth", 0);
        for p in &mut base.positions {
            *p *= 1.0 + rng.random_range(-0.015..0.015f32);
        }
        let v0 = base.signed_volume();
        assert!((v0 - 4.18879).abs() < 0.05, "sphere volume {v0}");
        let mut avg = base.clone();
        smooth(
            &mut avg.positions,
            &avg.triangles,
            SmoothingMode::RunningAverage,
            30,
        );
        let mut tau = base.clone();
        smooth(
            &mut tau.positions,
            &tau.triangles,
            SmoothingMode::Taubin,
            30,
        );
        let (va, vt) = (avg.signed_volume(), tau.signed_volume());
        assert!(
            (vt / v0 - 1.0).abs() < 0.03,
            "Taubin changed the volume {v0} → {vt}"
        );
        assert!(va / v0 < 0.97, "running average should shrink: {v0} → {va}");
        // Both smooth: face normals get closer to the sphere's radial direction.
        let roughness = |m: &polygonize::TriMesh| {
            let sum: f32 = m
                .triangles
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| m.positions[i as usize]);
                    1.0 - (b - a)
                        .cross(c - a)
                        .normalize()
                        .dot(((a + b + c) / 3.0).normalize())
                })
                .sum();
            sum / m.triangles.len() as f32
        };
        let (r0, rt, ra) = (roughness(&base), roughness(&tau), roughness(&avg));
        assert!(
            rt < r0 * 0.7 && ra < r0 * 0.7,
            "roughness {r0} → Taubin {rt}, average {ra}"
        );
    }

    #[test]
    fn adjacency_is_sorted_unique_and_zero_iterations_is_identity() {
        let tris = [[0, 1, 2], [0, 2, 3]];
        let adj = Adjacency::new(4, &tris);
        assert_eq!(adj.of(0), &[1, 2, 3]);
        assert_eq!(adj.of(1), &[0, 2]);
        let mut p = vec![Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE];
        let before = p.clone();
        smooth(&mut p, &tris, SmoothingMode::Taubin, 0);
        assert_eq!(p, before);
    }
}
