//! # Shape (paper §III-A, Fig. 1–2)
//!
//! ```text
//! ShapeSpec + seed + deformity
//!   ──► sample      skeleton instance: variation intervals applied, child nodes spawned
//!   ──► sweep       generalized cylinders along the skeleton → mesh-a (quads, sweep (u,v))
//!   ──► subdivide   optional Catmull–Clark; triangulate; split edges longer than d
//!   ──► field       one metaball per mesh-a vertex (radius > d/2), sparse field
//!   ──► polygonize  marching cubes → mesh-b (watertight, 2-manifold)
//!   ──► smooth      running average / Taubin λ|μ
//!   ──► uv          sweep (u,v) carried onto mesh-b; seams split; normals, tangents
//!   ──► decimate    meshoptimizer LOD chain
//! ```
//!
//! The types in this file are the hand-over points between the stages.

use glam::Vec3;

pub mod budget;
pub mod caps;
pub mod check;
pub mod decimate;
pub mod deviation;
mod fasthash;
pub mod field;
pub mod levels;
pub mod malform;
pub mod outline;
pub mod parts;
pub mod partspec;
pub mod pipeline;
pub mod polygonize;
pub mod rest;
pub mod sample;
pub mod smooth;
pub mod spec;
pub mod subdivide;
pub mod surface;
pub mod sweep;
pub mod uv;
pub mod uv_stats;

pub use pipeline::{
    atlas_layout, branch_bound, branches_are_lumps, generate, generate_batch,
    generate_batch_with_limits, generate_timed, generate_with_limits, surface_metric,
    surface_metric_with_limits,
};
pub use spec::ShapeSpec;

/// Where a mesh-a vertex sits in sweep space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepCoord {
    /// Atlas chart: 0 for the body, `1 + i` for the i-th spawned branch ([`crate::atlas`]).
    pub chart: u16,
    /// Around the cross-section, periodic in `[0, 1)`. Meaningless at a closed end's pole.
    pub u: f32,
    /// Along the chart's skeleton chain, `[0, 1]` from root to tip.
    pub v: f32,
}

/// Mesh-a after subdivision and edge splitting: the swept generalized cylinders as triangles
/// whose edges are all at most `d` long. Not necessarily manifold (branch tubes overlap their
/// parent); it only carries the metaball centres and the sweep coordinates for the UV transfer.
///
/// Seam vertices are *not* duplicated: a triangle crossing `u = 0` has corners with `u` near 1
/// and near 0, and whoever interpolates must unwrap (`u` is periodic).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SweepMesh {
    /// Vertex positions in metres.
    pub positions: Vec<Vec3>,
    /// Sweep coordinates, one per vertex.
    pub sweep: Vec<SweepCoord>,
    /// Triangles, counter-clockwise seen from outside the tube.
    pub triangles: Vec<[u32; 3]>,
    /// The cavities of the body's end caps, which the field stage carves ([`field::carve`]).
    pub carves: Vec<field::Carve>,
}

/// How mesh-b is smoothed.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum SmoothingMode {
    /// The paper's running average of neighbours (shrinks the shape a little per iteration).
    RunningAverage,
    /// Taubin's λ|μ smoothing (Taubin 1995), which keeps the volume.
    Taubin,
}

/// Settings of the stages after the sweep (metaballs, marching cubes, smoothing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceSettings {
    /// Metaball radius in metres; must exceed half the edge length `d`.
    pub metaball_radius: f32,
    /// Marching-cubes cell size in metres.
    pub cell_size: f32,
    /// Smoothing iterations (0: none).
    pub smoothing_iterations: u32,
    /// Smoothing kind.
    pub smoothing: SmoothingMode,
}

/// Wall-clock time spent in each named stage, for the benchmarks. Stages push in pipeline order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StageTimings {
    /// `(stage name, duration)` in the order the stages ran.
    pub stages: Vec<(&'static str, std::time::Duration)>,
}

impl StageTimings {
    /// Runs `f`, recording its duration under `stage`.
    pub fn time<R>(&mut self, stage: &'static str, f: impl FnOnce() -> R) -> R {
        let start = std::time::Instant::now();
        let r = f();
        self.stages.push((stage, start.elapsed()));
        r
    }
}
