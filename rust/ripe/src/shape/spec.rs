//! # The shape part of a species preset (paper §III-A-1, "Input generation details")
//!
//! A rooted tree of skeleton nodes. Each node has a position relative to its parent, an
//! orientation, a closed periodic cross-section (non-convex allowed) and the paper's attributes as
//! variation intervals: position and orientation variation, cross-section modification (scale,
//! aspect, shape), the probability of spawning a child node, the spawn radius and the spawn weight.
//! Global mesh settings follow (Catmull–Clark, edge length `d`, metaball radius, grid cell size,
//! smoothing, LOD targets) and the real size range of the result.
//!
//! Every type here derives `serde` and `schemars::JsonSchema` with `deny_unknown_fields`; the doc
//! comments are the preset format reference (unit and default on every field).
//!
//! Skeleton conventions (see `shape::sample`): node 0 is the root; every other node names an
//! earlier node as its parent. A node's world rotation is its parent's rotation times its own
//! `orientation_deg`; its world position is its parent's position plus its own world rotation
//! applied to `position` (so a node's orientation is a joint at its parent that bends everything
//! below it). The body is the chain from the root through each node's first child; every other
//! child starts a branch swept from its parent node outward.

use serde::{Deserialize, Serialize};

use super::SmoothingMode;
use super::partspec::{BodyEnds, PartSpec, body_chain, validate_parts};
use crate::Limits;
use crate::validate::Validator;

/// Most samples in a cross-section profile.
pub const MAX_PROFILE_SAMPLES: usize = 64;
/// Most smoothing iterations.
pub const MAX_SMOOTHING_ITERATIONS: u32 = 200;
/// Most LOD levels.
pub const MAX_LODS: usize = 8;
/// Largest absolute coordinate or offset accepted, in metres.
pub const MAX_COORDINATE_M: f32 = 10.0;

/// A closed interval `[min, max]` from which a value is drawn uniformly.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Interval {
    /// Lower bound (unit as the field that holds the interval).
    pub min: f32,
    /// Upper bound, `>= min`.
    pub max: f32,
}

impl Interval {
    /// The interval `[x, x]`.
    pub const fn point(x: f32) -> Self {
        Interval { min: x, max: x }
    }

    /// The midpoint.
    pub fn mid(&self) -> f32 {
        0.5 * (self.min + self.max)
    }

    fn zero() -> Self {
        Self::point(0.0)
    }

    fn one() -> Self {
        Self::point(1.0)
    }

    /// Checks finiteness and order, and that both bounds are in `[lo, hi]`.
    fn check(&self, v: &mut Validator, lo: f64, hi: f64) {
        let min_ok = v.field("min", |v| {
            v.in_range(f64::from(self.min), lo, hi);
            self.min.is_finite()
        });
        let max_ok = v.field("max", |v| {
            v.in_range(f64::from(self.max), lo, hi);
            self.max.is_finite()
        });
        if min_ok && max_ok && self.min > self.max {
            v.field("max", |v| {
                v.error(format!("must be >= min (got {} < {})", self.max, self.min))
            });
        }
    }

    /// Like [`Interval::check`] but requires `min > lo` (strictly positive quantities).
    fn check_positive(&self, v: &mut Validator, hi: f64) {
        v.field("min", |v| v.positive(f64::from(self.min)));
        self.check(v, f64::MIN, hi);
    }
}

/// One interval per axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Interval3 {
    /// Along x. Default `{min: 0, max: 0}`.
    #[serde(default = "Interval::zero")]
    pub x: Interval,
    /// Along y. Default `{min: 0, max: 0}`.
    #[serde(default = "Interval::zero")]
    pub y: Interval,
    /// Along z. Default `{min: 0, max: 0}`.
    #[serde(default = "Interval::zero")]
    pub z: Interval,
}

impl Default for Interval3 {
    fn default() -> Self {
        Interval3 {
            x: Interval::zero(),
            y: Interval::zero(),
            z: Interval::zero(),
        }
    }
}

impl Interval3 {
    fn check(&self, v: &mut Validator, lo: f64, hi: f64) {
        v.field("x", |v| self.x.check(v, lo, hi));
        v.field("y", |v| self.y.check(v, lo, hi));
        v.field("z", |v| self.z.check(v, lo, hi));
    }
}

/// A closed cross-section: a periodic radius profile around the skeleton curve.
///
/// The radius at angle `θ` (counter-clockwise about the curve tangent, from the frame normal) is
/// `radius × profile(θ)`, where `profile` holds relative radii at evenly spaced angles
/// (`profile[k]` at `θ = 2πk / n`) interpolated by a periodic Catmull–Rom spline. The profile
/// may be non-convex (tomato lobes, pepper shoulders, banana ridges). The interpolated value is
/// kept at or above 5% of the profile's mean so overshoot never turns the curve inside out.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CrossSection {
    /// Mean radius in metres, `> 0`. Required.
    pub radius: f32,
    /// Relative radii at evenly spaced angles, each `> 0`, at most 64 values. Default `[]`: a
    /// circle.
    #[serde(default)]
    pub profile: Vec<f32>,
    /// Stretch of the section: the normal axis is multiplied by `aspect`, the binormal axis
    /// divided by it (1: no stretch), `> 0`. Default 1.
    #[serde(default = "one_f32")]
    pub aspect: f32,
}

fn one_f32() -> f32 {
    1.0
}

fn default_natural_fraction() -> f32 {
    0.25
}

fn default_end_cap() -> f32 {
    1.0
}

/// The paper's variation intervals of a node. Each interval is the range at deformity 1; at
/// deformity `δ` it shrinks towards its neutral value (0 for offsets, rotations and shape noise,
/// 1 for scale and aspect) by the factor `lerp(natural_fraction, 1, δ)` (see `shape::sample`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Variation {
    /// Position variation: an offset in metres per axis of the node's frame, added to
    /// `position`. The interval width is its range, deformity sets its intensity. Each bound in
    /// `[-10, 10]`. Default: no offset.
    #[serde(default)]
    pub offset: Interval3,
    /// Orientation variation: degrees per axis added to `orientation_deg`, bounds in
    /// `[-180, 180]`. Default: none.
    #[serde(default)]
    pub rotation_deg: Interval3,
    /// Cross-section scale factor (multiplies `radius`), `min > 0`, at most 10. Default
    /// `{min: 1, max: 1}`.
    #[serde(default = "Interval::one")]
    pub scale: Interval,
    /// Cross-section aspect factor (multiplies `aspect`), `min > 0`, at most 10. Default
    /// `{min: 1, max: 1}`.
    #[serde(default = "Interval::one")]
    pub aspect: Interval,
    /// Cross-section shape modification: the relative amplitude of a random low-frequency
    /// (harmonics 2–4) wobble of the profile, bounds in `[0, 0.5]`. Default `{min: 0, max: 0}`.
    #[serde(default = "Interval::zero")]
    pub shape: Interval,
}

impl Default for Variation {
    fn default() -> Self {
        Variation {
            offset: Interval3::default(),
            rotation_deg: Interval3::default(),
            scale: Interval::one(),
            aspect: Interval::one(),
            shape: Interval::zero(),
        }
    }
}

/// How a node spawns a new child node (a growth, a carrot's fork).
///
/// With probability `probability × deformity` the node instantiates a child at a distance drawn
/// from `radius`, in a direction at a polar angle drawn from `angle_deg` from the chain's
/// direction at the node (azimuth uniform). The child inherits the node's attributes and
/// cross-section, all scaled by a weight drawn from `weight`; it starts its own branch (its own
/// atlas chart) and may spawn in turn, down to `Limits::max_spawn_depth`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spawn {
    /// Probability in `[0, 1]` at deformity 1 of spawning one child. Default 0.
    #[serde(default)]
    pub probability: f32,
    /// Distance of the child from the node in metres, bounds in `[0, 10]`. Default
    /// `{min: 0, max: 0}`.
    #[serde(default = "Interval::zero")]
    pub radius: Interval,
    /// Weight scaling the inherited cross-section and attributes, bounds in `(0, 1]`. Default
    /// `{min: 0.5, max: 0.5}`.
    #[serde(default = "default_weight")]
    pub weight: Interval,
    /// Polar angle in degrees between the chain's direction at the node and the child's
    /// direction, bounds in `[0, 180]`. Default `{min: 90, max: 90}` (sideways).
    #[serde(default = "default_spawn_angle")]
    pub angle_deg: Interval,
}

fn default_weight() -> Interval {
    Interval::point(0.5)
}

fn default_spawn_angle() -> Interval {
    Interval::point(90.0)
}

impl Default for Spawn {
    fn default() -> Self {
        Spawn {
            probability: 0.0,
            radius: Interval::zero(),
            weight: default_weight(),
            angle_deg: default_spawn_angle(),
        }
    }
}

/// One skeleton node with its cross-section and variation attributes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Node {
    /// Index of the parent node, or `null` for the root. Node 0 is the root and every other node
    /// names an earlier node (which rules out cycles). Required.
    pub parent: Option<usize>,
    /// Position in metres relative to the parent, in the node's own frame (for the root: in the
    /// world). Each coordinate in `[-10, 10]`. Required.
    pub position: [f32; 3],
    /// Rotation relative to the parent's frame, as x, y, z Euler angles in degrees applied in
    /// that order (glam `EulerRot::XYZ`). Each in `[-360, 360]`. Default `[0, 0, 0]`.
    #[serde(default)]
    pub orientation_deg: [f32; 3],
    /// The node's cross-section. Required.
    pub cross_section: CrossSection,
    /// Variation intervals. Default: none (the node never varies).
    #[serde(default)]
    pub variation: Variation,
    /// Spawning of a child node. Default: never.
    #[serde(default)]
    pub spawn: Spawn,
}

/// Settings of the mesh stages (paper Fig. 1 steps 3–6, and decimation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshSettings {
    /// Apply one Catmull–Clark subdivision to mesh-a (the sweep is then built at spacing `2d`
    /// so the subdivided edges are about `d`). Default false.
    #[serde(default)]
    pub catmull_clark: bool,
    /// The edge length `d` in metres: mesh-a's rings and segments are spaced about `d` apart
    /// and every longer edge is split. `> 0`. Required.
    pub edge_length: f32,
    /// Radius of the metaball at each mesh-a vertex in metres, `> edge_length / 2`. Required.
    pub metaball_radius: f32,
    /// Marching-cubes cell size in metres, `> 0` and `< metaball_radius`. Required.
    pub cell_size: f32,
    /// Smoothing iterations on mesh-b, at most 200. Default 2.
    #[serde(default = "default_smoothing_iterations")]
    pub smoothing_iterations: u32,
    /// Smoothing kind: `"running_average"` (the paper's) or `"taubin"` (keeps the volume).
    /// Default `"taubin"`.
    #[serde(default = "default_smoothing")]
    pub smoothing: SmoothingMode,
    /// Triangle targets of the LOD chain, strictly descending, each in `[4, max_triangles]`,
    /// 1 to 8 levels. A level whose source is at most 10 % over its target is kept whole, so a
    /// level may have up to 10 % more triangles than asked. Required.
    pub lod_triangles: Vec<u32>,
}

fn default_smoothing_iterations() -> u32 {
    2
}

fn default_smoothing() -> SmoothingMode {
    SmoothingMode::Taubin
}

/// A pointed end ([`ShapeSpec::tip_taper`]): over the skin's last `length_mm` before its end,
/// every point's distance from the tube's centre line is scaled by a factor that falls smoothly
/// (a smoothstep in the distance along the end's axis) from 1 to `end_scale` at the end, so the
/// outline stays C¹ where the taper starts and the end keeps a rounded point `end_scale` times
/// the metaballs' end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TipTaper {
    /// Length of the tapered end along its axis in millimetres, in `[1, 200]`. Required.
    pub length_mm: f32,
    /// The radius factor at the very end, in `[0.05, 1]` (1: no taper). Required.
    pub end_scale: f32,
}

/// The shape part of a species preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShapeSpec {
    /// The stated real size of the result, in millimetres, at any seed and deformity 0: the
    /// largest bounding-box extent of a generated skin (its parts, such as a stalk, left out),
    /// or for a long species (a body chain at least twice as long as it is wide, such as a
    /// banana or a carrot: `grading::is_long`) the skin's length along its centre line, as the
    /// standards measure a curved banana (`grading::centre_line_mm`). Malformations may exceed
    /// the maximum by up to half; the tests check both. `min > 0`, `max >= min`.
    /// Required.
    pub size_mm: Interval,
    /// Natural size variation: a factor drawn per variant that scales the whole skeleton
    /// (positions about the root and every cross-section), `min > 0`, at most 10. Unlike the
    /// node intervals it is *not* scaled by deformity: standard produce spans its size class.
    /// Default `{min: 1, max: 1}`.
    #[serde(default = "Interval::one")]
    pub size_variation: Interval,
    /// Fraction of each variation interval still applied at deformity 0, so standard produce
    /// varies a little, in `[0, 1]`. Default 0.25.
    #[serde(default = "default_natural_fraction")]
    pub natural_fraction: f32,
    /// Length of the rounded closed ends, as a multiple of the end cross-section's mean radius
    /// (1: a hemisphere; smaller: flatter), in `[0.05, 4]`. Default 1.
    #[serde(default = "default_end_cap")]
    pub end_cap: f32,
    /// The body's root end (the end at node 0) with a cap of its own, as a multiple of that
    /// end's mean radius, in `[0.05, 4]`: for a fruit whose two ends differ, such as a tomato
    /// whose blossom end is flatter than the rounded shoulder at its stem. Absent: `end_cap`.
    /// Branches (growths, forks) keep `end_cap` at both ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub root_end_cap: Option<f32>,
    /// The body's tip end (the body chain's last node) with a cap of its own, as
    /// `root_end_cap`. Absent: `end_cap`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_end_cap: Option<f32>,
    /// Pointed ends: the skin's last `length_mm` at the body's tip end and at every branch's
    /// outer end (a carrot's taproot and its forked legs) drawn in towards the tube's centre
    /// line, down to `end_scale` of its radius at the end, where the metaballs alone leave a
    /// round knob about a ball radius across. The UVs are laid out on the round ends first and
    /// only positions and normals move. An end tapers over the length it is free of other
    /// tubes, at least half the taper's: a leg lying against the body, or a stub barely out of
    /// it, keeps its round end. Absent: rounded ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_taper: Option<TipTaper>,
    /// Mesh stage settings. Required.
    pub mesh: MeshSettings,
    /// The skeleton: node 0 is the root, then every node after its parent. Required, 1 to
    /// `Limits::max_nodes` nodes.
    pub nodes: Vec<Node>,
    /// Cavities, stalks and calyxes attached to the body's ends, at most 8 (see
    /// `shape::partspec`). Default `[]`.
    #[serde(default)]
    pub parts: Vec<PartSpec>,
}

impl ShapeSpec {
    /// The body's cap lengths at its root end and its tip end, as multiples of each end's mean
    /// radius: `root_end_cap` and `tip_end_cap` where given, `end_cap` otherwise.
    pub fn body_end_caps(&self) -> [f32; 2] {
        [
            self.root_end_cap.unwrap_or(self.end_cap),
            self.tip_end_cap.unwrap_or(self.end_cap),
        ]
    }

    /// Checks every rule of the spec itself, recording broken ones at their paths. Returns
    /// whether the mesh settings and the skeleton are sound enough for the resource estimate of
    /// [`super::budget`], which [`crate::Species::validate`] runs next (it needs the sampler, which
    /// depends on this module, so it cannot run from here).
    pub fn validate(&self, v: &mut Validator, limits: &Limits) -> bool {
        v.field("size_mm", |v| self.size_mm.check_positive(v, 10_000.0));
        v.field("size_variation", |v| {
            self.size_variation.check_positive(v, 10.0)
        });
        v.field("natural_fraction", |v| {
            v.in_range(f64::from(self.natural_fraction), 0.0, 1.0)
        });
        v.field("end_cap", |v| {
            v.in_range(f64::from(self.end_cap), 0.05, 4.0)
        });
        for (name, cap) in [
            ("root_end_cap", self.root_end_cap),
            ("tip_end_cap", self.tip_end_cap),
        ] {
            if let Some(cap) = cap {
                v.field(name, |v| v.in_range(f64::from(cap), 0.05, 4.0));
            }
        }
        if let Some(t) = &self.tip_taper {
            v.field("tip_taper", |v| {
                v.field("length_mm", |v| {
                    v.in_range(f64::from(t.length_mm), 1.0, 200.0)
                });
                v.field("end_scale", |v| {
                    v.in_range(f64::from(t.end_scale), 0.05, 1.0)
                });
            });
        }
        let mesh_ok = v.field("mesh", |v| self.validate_mesh(v, limits));
        let nodes_ok = v.field("nodes", |v| self.validate_nodes(v, limits));
        let ends = nodes_ok.then(|| self.body_ends());
        v.field("parts", |v| validate_parts(&self.parts, ends, v));
        mesh_ok && nodes_ok
    }

    /// The body's end nodes, their nominal radii and the body's length, for the part checks.
    fn body_ends(&self) -> BodyEnds {
        let chain = body_chain(&self.nodes);
        let (first, last) = (chain[0], chain[chain.len() - 1]);
        let length: f64 = chain[1..]
            .iter()
            .map(|&i| {
                let p = self.nodes[i].position;
                f64::from((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
            })
            .sum();
        let r = |i: usize| f64::from(self.nodes[i].cross_section.radius) * 1e3;
        let [root_cap, tip_cap] = self.body_end_caps().map(f64::from);
        BodyEnds {
            node: [first, last],
            radius_mm: [r(first), r(last)],
            length_mm: length * 1e3 + root_cap * r(first) + tip_cap * r(last),
        }
    }

    /// Mesh settings; returns whether the numbers are usable for the resource estimate.
    fn validate_mesh(&self, v: &mut Validator, limits: &Limits) -> bool {
        let m = &self.mesh;
        let before = v.error_count();
        v.field("edge_length", |v| v.positive(f64::from(m.edge_length)));
        v.field("metaball_radius", |v| {
            v.positive(f64::from(m.metaball_radius));
            if m.edge_length.is_finite()
                && m.metaball_radius.is_finite()
                && m.metaball_radius <= 0.5 * m.edge_length
            {
                v.error(format!(
                    "must be > edge_length / 2 = {} (got {})",
                    0.5 * m.edge_length,
                    m.metaball_radius
                ));
            }
        });
        v.field("cell_size", |v| {
            v.positive(f64::from(m.cell_size));
            if m.cell_size.is_finite()
                && m.metaball_radius.is_finite()
                && m.cell_size >= m.metaball_radius
            {
                v.error(format!(
                    "must be < metaball_radius = {} (got {})",
                    m.metaball_radius, m.cell_size
                ));
            }
        });
        v.field("smoothing_iterations", |v| {
            v.count_in(
                u64::from(m.smoothing_iterations),
                0,
                u64::from(MAX_SMOOTHING_ITERATIONS),
            )
        });
        v.field("lod_triangles", |v| {
            if !v.length_in(m.lod_triangles.len(), 1, MAX_LODS) {
                return;
            }
            for (i, &t) in m.lod_triangles.iter().enumerate() {
                v.index(i, |v| {
                    v.count_in(u64::from(t), 4, limits.max_triangles);
                    if i > 0 && t >= m.lod_triangles[i - 1] {
                        v.error(format!(
                            "must be < the previous target {} (targets descend)",
                            m.lod_triangles[i - 1]
                        ));
                    }
                });
            }
        });
        v.error_count() == before
    }

    /// The skeleton tree and every node; returns whether the tree is well formed.
    fn validate_nodes(&self, v: &mut Validator, limits: &Limits) -> bool {
        let before = v.error_count();
        if self.nodes.is_empty() {
            v.error("must hold at least one node (the root)");
            return false;
        }
        if self.nodes.len() > limits.max_nodes {
            v.error(format!(
                "has {} nodes, the limit is {}",
                self.nodes.len(),
                limits.max_nodes
            ));
            return false;
        }
        for (i, node) in self.nodes.iter().enumerate() {
            v.index(i, |v| validate_node(node, i, self.nodes.len(), v));
        }
        v.error_count() == before
    }
}

fn validate_node(node: &Node, i: usize, count: usize, v: &mut Validator) {
    v.field("parent", |v| match (i, node.parent) {
        (0, None) => {}
        (0, Some(p)) => v.error(format!(
            "node 0 is the root and must have parent null (got {p})"
        )),
        (_, None) => v.error("only node 0 may be the root (exactly one root): give a parent"),
        (_, Some(p)) if p >= count => v.error(format!(
            "dangling parent: node {p} does not exist ({count} nodes)"
        )),
        (_, Some(p)) if p >= i => v.error(format!(
            "must name an earlier node (got {p}); parents come before their children, \
             so a cycle cannot form"
        )),
        _ => {}
    });
    v.field("position", |v| {
        for (k, &x) in node.position.iter().enumerate() {
            v.index(k, |v| {
                v.in_range(f64::from(x), -f64::from(MAX_COORDINATE_M), 10.0)
            });
        }
    });
    v.field("orientation_deg", |v| {
        for (k, &x) in node.orientation_deg.iter().enumerate() {
            v.index(k, |v| v.in_range(f64::from(x), -360.0, 360.0));
        }
    });
    v.field("cross_section", |v| {
        let cs = &node.cross_section;
        v.field("radius", |v| {
            v.positive(f64::from(cs.radius));
            if cs.radius.is_finite() && cs.radius > MAX_COORDINATE_M {
                v.error(format!(
                    "must be <= {MAX_COORDINATE_M} m (got {})",
                    cs.radius
                ));
            }
        });
        v.field("profile", |v| {
            if !v.length_in(cs.profile.len(), 0, MAX_PROFILE_SAMPLES) {
                return;
            }
            for (k, &x) in cs.profile.iter().enumerate() {
                v.index(k, |v| {
                    v.positive(f64::from(x));
                    if x.is_finite() && x > 100.0 {
                        v.error(format!("must be <= 100 (got {x})"));
                    }
                });
            }
        });
        v.field("aspect", |v| {
            v.positive(f64::from(cs.aspect));
            if cs.aspect.is_finite() && cs.aspect > 10.0 {
                v.error(format!("must be <= 10 (got {})", cs.aspect));
            }
        });
    });
    v.field("variation", |v| {
        let var = &node.variation;
        v.field("offset", |v| var.offset.check(v, -10.0, 10.0));
        v.field("rotation_deg", |v| var.rotation_deg.check(v, -180.0, 180.0));
        v.field("scale", |v| var.scale.check_positive(v, 10.0));
        v.field("aspect", |v| var.aspect.check_positive(v, 10.0));
        v.field("shape", |v| var.shape.check(v, 0.0, 0.5));
    });
    v.field("spawn", |v| {
        let s = &node.spawn;
        v.field("probability", |v| {
            v.in_range(f64::from(s.probability), 0.0, 1.0)
        });
        v.field("radius", |v| s.radius.check(v, 0.0, 10.0));
        v.field("weight", |v| s.weight.check_positive(v, 1.0));
        v.field("angle_deg", |v| s.angle_deg.check(v, 0.0, 180.0));
    });
}
