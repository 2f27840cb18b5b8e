//! # Side outlines of a mesh: proportions and waists, measured on the triangles
//!
//! The mesh is cut by horizontal planes (normal +Y, the skeleton's up) every [`SLICE_M`]; each
//! plane meets every triangle it crosses in a segment, and the largest `p · d` over those segments
//! is the outline's reach in direction `d` at that height (the support function of the slice, so
//! the figure is exact for the mesh, not for its vertices). For a convex body the reach is a
//! concave function of height in every direction, so the gap between the reach and its upper
//! concave envelope (Andrew's monotone chain) is the depth of a waist: the "stacked gourd" dent a
//! kink or a bulging cap leaves in a side view.

use crate::Mesh;

/// Spacing of the cutting planes, in metres.
pub const SLICE_M: f32 = 5e-4;
/// Directions around +Y in which the outline is read.
pub const DIRECTIONS: usize = 16;

/// Proportions and the deepest waist of a mesh's side outlines.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outline {
    /// Extent along +Y in metres.
    pub height_m: f32,
    /// Largest width across +Y (reach in a direction plus reach in the opposite one) in metres.
    pub width_m: f32,
    /// Height of the widest slice above the lowest point, as a fraction of `height_m`.
    pub widest_at: f32,
    /// Deepest gap between an outline and its concave envelope, in metres, over the heights
    /// that are not excluded.
    pub waist_m: f32,
    /// Height of that deepest gap above the lowest point, as a fraction of `height_m`.
    pub waist_at: f32,
}

/// Measures `mesh`'s outlines about +Y. Waists within `exclude_m[0]` of the lowest point or
/// `exclude_m[1]` of the highest (the stem cavity and the calyx basin, say) are not counted.
pub fn outline(mesh: &Mesh, exclude_m: [f32; 2]) -> Outline {
    let b = mesh.bounds();
    let (y0, y1) = (b.min[1], b.max[1]);
    let height = y1 - y0;
    if mesh.indices.len() < 3 || height.is_nan() || height <= 0.0 {
        return Outline::default();
    }
    let slices = ((height / SLICE_M) as usize).max(1);
    let dirs: Vec<[f32; 2]> = (0..DIRECTIONS)
        .map(|k| {
            let a = k as f32 * std::f32::consts::TAU / DIRECTIONS as f32;
            [libm::cosf(a), libm::sinf(a)]
        })
        .collect();
    // reach[slice * DIRECTIONS + k]
    let mut reach = vec![f32::NEG_INFINITY; slices * DIRECTIONS];
    let level = |i: usize| y0 + (i as f32 + 0.5) * height / slices as f32;
    for t in mesh.indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| mesh.positions[t[k] as usize]);
        let lo = p.iter().map(|q| q[1]).fold(f32::INFINITY, f32::min);
        let hi = p.iter().map(|q| q[1]).fold(f32::NEG_INFINITY, f32::max);
        let first = (((lo - y0) / height * slices as f32 - 0.5).ceil().max(0.0)) as usize;
        let mut i = first;
        while i < slices && level(i) <= hi {
            let y = level(i);
            for e in 0..3 {
                let (a, c) = (p[e], p[(e + 1) % 3]);
                if (a[1] - y) * (c[1] - y) > 0.0 || a[1] == c[1] {
                    continue;
                }
                let s = (y - a[1]) / (c[1] - a[1]);
                let x = a[0] + (c[0] - a[0]) * s;
                let z = a[2] + (c[2] - a[2]) * s;
                for (k, d) in dirs.iter().enumerate() {
                    let r = &mut reach[i * DIRECTIONS + k];
                    *r = r.max(x * d[0] + z * d[1]);
                }
            }
            i += 1;
        }
    }
    let mut out = Outline {
        height_m: height,
        ..Outline::default()
    };
    for i in 0..slices {
        for k in 0..DIRECTIONS / 2 {
            let w = reach[i * DIRECTIONS + k] + reach[i * DIRECTIONS + k + DIRECTIONS / 2];
            if w > out.width_m {
                out.width_m = w;
                out.widest_at = (level(i) - y0) / height;
            }
        }
    }
    for k in 0..DIRECTIONS {
        let pts: Vec<(f32, f32)> = (0..slices)
            .filter_map(|i| {
                let r = reach[i * DIRECTIONS + k];
                r.is_finite().then(|| (level(i), r))
            })
            .collect();
        let hull = upper_hull(&pts);
        let mut h = 0;
        for &(y, r) in &pts {
            while h + 1 < hull.len() && hull[h + 1].0 < y {
                h += 1;
            }
            if y - y0 < exclude_m[0] || y1 - y < exclude_m[1] || h + 1 >= hull.len() {
                continue;
            }
            let (a, c) = (hull[h], hull[h + 1]);
            let env = a.1 + (c.1 - a.1) * (y - a.0) / (c.0 - a.0).max(1e-12);
            if env - r > out.waist_m {
                out.waist_m = env - r;
                out.waist_at = (y - y0) / height;
            }
        }
    }
    out
}

/// The upper concave envelope of points sorted by their first coordinate.
fn upper_hull(pts: &[(f32, f32)]) -> Vec<(f32, f32)> {
    let mut h: Vec<(f32, f32)> = Vec::with_capacity(pts.len());
    for &p in pts {
        while h.len() >= 2 {
            let (a, b) = (h[h.len() - 2], h[h.len() - 1]);
            // Drop b while it lies on or below the chord a → p.
            if (b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0) >= 0.0 {
                h.pop();
            } else {
                break;
            }
        }
        h.push(p);
    }
    h
}
