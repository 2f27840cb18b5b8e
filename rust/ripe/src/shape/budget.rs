//! # Resource budget of a shape spec: reject absurd resolutions before any memory is taken
//!
//! Estimates the sizes of mesh-a, the marching-cubes grid and mesh-b from the bounding box of the
//! nominal skeleton (sampled at deformity 0, see [`super::sample::nominal_skeleton`]) inflated by
//! its radii, the edge length `d` and the cell size, and checks them against [`Limits`]. It sits
//! above both the spec and the sampler (the spec never calls the sampler), and
//! [`crate::Species::validate`] runs it after [`ShapeSpec::validate`] found the numbers sound.

use super::spec::ShapeSpec;
use crate::Limits;
use crate::validate::Validator;

/// Rough resource estimates of a spec, used to reject absurd resolutions before any memory is
/// taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResourceEstimate {
    /// Surface area of the shape's bounding box in m² (an upper bound for convex produce).
    pub area_m2: f64,
    /// Mesh-a triangles after edge splitting.
    pub sweep_triangles: f64,
    /// Marching-cubes cells inside the metaball shell.
    pub grid_cells: f64,
    /// Mesh-b triangles (outer and inner shell surfaces).
    pub surface_triangles: f64,
}

/// The bounding-box extent of the nominal skeleton inflated by its radii, or the stated
/// `size_mm.max`, whichever is larger, in metres (×1.5 for variation).
fn nominal_extent(spec: &ShapeSpec) -> [f64; 3] {
    let stated = f64::from(spec.size_mm.max) * 1e-3;
    let mut ext = [stated; 3];
    if let Ok(skel) = super::sample::nominal_skeleton(spec) {
        let (lo, hi) = skel.bounds();
        for k in 0..3 {
            ext[k] = ext[k].max(f64::from(hi[k] - lo[k]));
        }
    }
    let grow = f64::from(spec.size_variation.max).max(1.0) * 1.5;
    ext.map(|e| e * grow)
}

/// Estimates mesh sizes from the spec's size, `d` and cell size.
pub fn estimate(spec: &ShapeSpec) -> ResourceEstimate {
    let [x, y, z] = nominal_extent(spec);
    let area = 2.0 * (x * y + y * z + z * x);
    let d = f64::from(spec.mesh.edge_length).max(1e-9);
    let cell = f64::from(spec.mesh.cell_size).max(1e-9);
    let r = f64::from(spec.mesh.metaball_radius).max(0.0);
    ResourceEstimate {
        area_m2: area,
        sweep_triangles: area / (0.433 * d * d),
        grid_cells: area * (2.0 * r + cell) / (cell * cell * cell),
        surface_triangles: 2.0 * 2.0 * area / (cell * cell),
    }
}

/// Records an error at `mesh.edge_length` or `mesh.cell_size` (relative to the validator's
/// current path, the shape section) when the estimate exceeds `limits.max_triangles` or
/// `limits.max_grid_cells`.
pub fn validate(spec: &ShapeSpec, v: &mut Validator, limits: &Limits) {
    let est = estimate(spec);
    v.field("mesh", |v| {
        v.field("edge_length", |v| {
            if est.sweep_triangles > limits.max_triangles as f64 {
                v.error(format!(
                    "too fine: mesh-a would have about {:.3e} triangles, the limit is {} \
                     (raise edge_length)",
                    est.sweep_triangles, limits.max_triangles
                ));
            }
        });
        v.field("cell_size", |v| {
            if est.grid_cells > limits.max_grid_cells as f64 {
                v.error(format!(
                    "too fine: the field would touch about {:.3e} grid cells, the limit is {} \
                     (raise cell_size)",
                    est.grid_cells, limits.max_grid_cells
                ));
            } else if est.surface_triangles > limits.max_triangles as f64 {
                v.error(format!(
                    "too fine: mesh-b would have about {:.3e} triangles, the limit is {} \
                     (raise cell_size)",
                    est.surface_triangles, limits.max_triangles
                ));
            }
        });
    });
}
