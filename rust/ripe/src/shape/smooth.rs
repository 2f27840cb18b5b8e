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
        let mut degree = vec![0u32; vertex_count + 1];
        for t in triangles {
            for &v in t {
                degree[v as usize] += 2;
            }
        }
        let mut offsets = vec![0u32; vertex_count + 1];
        for v in 0..vertex_count {
            offsets[v + 1] = offsets[v] + degree[v];
        }
        let mut fill = offsets.clone();
        let mut raw = vec![0u32; offsets[vertex_count] as usize];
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
        let mut neighbours = Vec::with_capacity(raw.len() / 2);
        let mut out_offsets = vec![0u32; vertex_count + 1];
        let mut seen = vec![u32::MAX; vertex_count];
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
    let adj = Adjacency::new(positions.len(), triangles);
    let mut scratch = positions.to_vec();
    for _ in 0..iterations {
        match mode {
            SmoothingMode::RunningAverage => {
                laplacian_step(&adj, RUNNING_AVERAGE_LAMBDA, positions, &mut scratch);
                positions.copy_from_slice(&scratch);
            }
            SmoothingMode::Taubin => {
                laplacian_step(&adj, TAUBIN_LAMBDA, positions, &mut scratch);
                laplacian_step(&adj, TAUBIN_MU, &scratch, positions);
            }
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
