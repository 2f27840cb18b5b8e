//! # Parts of a species preset: cavities, stalks and calyxes (the `shape.parts` array)
//!
//! A part is attached to an end of the body chain (`node`: the body's first node, the root, or
//! its last node) and has variation intervals drawn per variant from the seed
//! (`rng::stream(seed, "shape.part", index)`, a fixed number of draws per part). Unlike the node
//! intervals they are natural variation, not scaled by deformity: every standard apple has a
//! stalk of some length.
//!
//! * `cavity` — a smooth bowl pressed into the end cap of mesh-a (stem cavity, calyx basin,
//!   stem scar, navel) and carved back out of the metaball field where the balls fill its
//!   bottom (`field::carve`): part of the skin, which stays one closed surface.
//! * `stalk` — thin swept tubes (stalk, banana neck, pepper stalk, carrot crown stubs, banana
//!   blossom tip): closed meshes of their own in the item, in the atlas's stalk region.
//! * `calyx` — sepals lying on the skin around the end (tomato star, dried apple sepals, pepper
//!   cap): each sepal a closed flattened tube, in the atlas's calyx region.

use serde::{Deserialize, Serialize};

use super::spec::{Interval, Node};
use crate::validate::Validator;

/// Most parts in a preset.
pub const MAX_PARTS: usize = 8;
/// Most stalks or sepals one part may make.
pub const MAX_PART_COUNT: u32 = 12;
/// Largest part dimension accepted, in millimetres.
pub const MAX_PART_MM: f64 = 300.0;

/// An inclusive range of counts, drawn uniformly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CountRange {
    /// Fewest, at least 1.
    pub min: u32,
    /// Most, `>= min`, at most 12.
    pub max: u32,
}

fn one_count() -> CountRange {
    CountRange { min: 1, max: 1 }
}

fn zero() -> Interval {
    Interval::point(0.0)
}

fn one() -> Interval {
    Interval::point(1.0)
}

fn default_embed() -> f32 {
    2.0
}

fn default_thickness() -> Interval {
    Interval::point(0.8)
}

/// A bowl pressed into the skin's end cap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CavitySpec {
    /// The body node whose end carries it: the root (0) or the body chain's last node. Required.
    pub node: usize,
    /// Depth in millimetres from the highest point of the rim to the bottom, measured along the
    /// end's axis, `min > 0`. Required.
    pub depth_mm: Interval,
    /// Radius of the rim in millimetres, `min > 0`, below 90% of the end's radius. Required.
    pub radius_mm: Interval,
}

/// Thin swept tubes standing out of an end (from the cavity's bottom when it has one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StalkSpec {
    /// The body node whose end carries it: the root (0) or the body chain's last node. Required.
    pub node: usize,
    /// How many tubes, in `[1, 12]` (a carrot's crown has several). Default `{min: 1, max: 1}`.
    #[serde(default = "one_count")]
    pub count: CountRange,
    /// Length outside the skin in millimetres, `min > 0`. Required.
    pub length_mm: Interval,
    /// Radius in millimetres, `min > 0`. Required.
    pub radius_mm: Interval,
    /// Total bend along the length in degrees, `[0, 120]`. Default 0.
    #[serde(default = "zero")]
    pub bend_deg: Interval,
    /// Lean from the end's axis in degrees, `[0, 80]`; lean plus bend must stay below 90 so the
    /// tube cannot turn back into the skin. Default 0.
    #[serde(default = "zero")]
    pub tilt_deg: Interval,
    /// Radius of the tip relative to the tube (the woody, cut end: > 1 flares), `[0.3, 3]`.
    /// Default 1.
    #[serde(default = "one")]
    pub tip_scale: Interval,
    /// Distance of the tubes from the end's pole in millimetres when `count > 1` (they stand
    /// on a ring), `[0, 100]`. Default 0.
    #[serde(default = "zero")]
    pub spread_mm: Interval,
    /// How far the tube reaches into the skin below where the end's axis meets it (a cavity's
    /// bottom), in millimetres, `[0, 20]`, so it looks attached. Default 2.
    #[serde(default = "default_embed")]
    pub embed_mm: f32,
}

/// Sepals lying on the skin around an end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CalyxSpec {
    /// The body node whose end carries it: the root (0) or the body chain's last node. Required.
    pub node: usize,
    /// Number of sepals, in `[1, 12]`. Required.
    pub count: CountRange,
    /// Sepal length along the skin in millimetres, `min > 0`. Required.
    pub length_mm: Interval,
    /// Sepal width at its widest in millimetres, `min > 0`. Required.
    pub width_mm: Interval,
    /// Sepal thickness in millimetres, `min > 0`. Default 0.8.
    #[serde(default = "default_thickness")]
    pub thickness_mm: Interval,
    /// How far the tips curl away from the skin, in degrees, `[0, 90]`. Default 0.
    #[serde(default = "zero")]
    pub curl_deg: Interval,
    /// Distance along the skin from the pole to the sepals' bases, in millimetres, `[0, 100]`
    /// (around the stalk). Default 0.
    #[serde(default = "zero")]
    pub start_mm: Interval,
    /// Whether the sepals converge over the pole (an apple's closed eye: dried sepals rooted on
    /// the basin's rim, `start + length` from the pole, their tips pointing inward and stopping
    /// `start` short of it) instead of spreading outward from `start` (a tomato's star).
    /// Default false.
    #[serde(default)]
    pub converge: bool,
}

// Deserialize: `tagged_enum!` (errors inside a variant keep their JSON path).
crate::validate::tagged_enum! { newtype {
/// One part of a preset (`"kind"` names which).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PartSpec {
    /// A bowl in the skin.
    Cavity(CavitySpec),
    /// Thin tubes standing out of an end.
    Stalk(StalkSpec),
    /// Sepals on the skin around an end.
    Calyx(CalyxSpec),
}
} }

impl PartSpec {
    /// The body node the part attaches to.
    pub fn node(&self) -> usize {
        match self {
            PartSpec::Cavity(c) => c.node,
            PartSpec::Stalk(s) => s.node,
            PartSpec::Calyx(c) => c.node,
        }
    }
}

/// The body chain of a preset's nodes: the root, then first children.
pub fn body_chain(nodes: &[Node]) -> Vec<usize> {
    let mut chain = vec![0];
    while let Some(c) = nodes
        .iter()
        .enumerate()
        .find(|(i, n)| n.parent == Some(chain[chain.len() - 1]) && *i > chain[chain.len() - 1])
        .map(|(i, _)| i)
    {
        chain.push(c);
        if chain.len() > nodes.len() {
            break;
        }
    }
    chain
}

fn check_count(c: &CountRange, v: &mut Validator) {
    v.field("min", |v| {
        v.count_in(u64::from(c.min), 1, u64::from(MAX_PART_COUNT))
    });
    v.field("max", |v| {
        v.count_in(u64::from(c.max), 1, u64::from(MAX_PART_COUNT));
        if c.max < c.min {
            v.error(format!("must be >= min (got {} < {})", c.max, c.min));
        }
    });
}

fn check_mm(i: &Interval, v: &mut Validator, lo: f64, hi: f64, positive: bool) {
    v.field("min", |v| {
        v.in_range(f64::from(i.min), lo, hi);
        if positive {
            v.positive(f64::from(i.min));
        }
    });
    v.field("max", |v| {
        v.in_range(f64::from(i.max), lo, hi);
        if i.max < i.min {
            v.error(format!("must be >= min (got {} < {})", i.max, i.min));
        }
    });
}

/// What the body looks like at its ends, for the checks that compare parts with it: per end
/// (0 start, 1 end) the end node's index, its radius and the body's length, in millimetres.
#[derive(Debug, Clone, Copy)]
pub struct BodyEnds {
    /// Node index at each end.
    pub node: [usize; 2],
    /// Nominal cross-section radius at each end, mm.
    pub radius_mm: [f64; 2],
    /// Distance between the end nodes plus the two caps, mm (the body's thickness along its axis).
    pub length_mm: f64,
}

/// Checks `parts` (recording errors at their paths below the caller's `parts` field).
pub fn validate_parts(parts: &[PartSpec], ends: Option<BodyEnds>, v: &mut Validator) {
    if parts.len() > MAX_PARTS {
        v.error(format!(
            "has {} parts, the limit is {MAX_PARTS}",
            parts.len()
        ));
    }
    let mut cavity_depth = [0.0f64; 2];
    for p in parts {
        if let (PartSpec::Cavity(c), Some(e)) = (p, ends) {
            if let Some(k) = e.node.iter().position(|&n| n == c.node) {
                cavity_depth[k] = cavity_depth[k].max(f64::from(c.depth_mm.max));
            }
        }
    }
    for (i, p) in parts.iter().enumerate() {
        v.index(i, |v| {
            let end = ends.and_then(|e| e.node.iter().position(|&n| n == p.node()));
            v.field("node", |v| match ends {
                Some(e) if end.is_none() => v.error(format!(
                    "parts attach to an end of the body: node {} (the root) or node {} (the \
                     body's last node), got {}",
                    e.node[0],
                    e.node[1],
                    p.node()
                )),
                _ => {}
            });
            let radius = match (ends, end) {
                (Some(e), Some(k)) => Some(e.radius_mm[k]),
                _ => None,
            };
            match p {
                PartSpec::Cavity(c) => {
                    v.field("depth_mm", |v| {
                        check_mm(&c.depth_mm, v, 0.0, MAX_PART_MM, true)
                    });
                    v.field("radius_mm", |v| {
                        check_mm(&c.radius_mm, v, 0.0, MAX_PART_MM, true)
                    });
                    if let (Some(e), Some(r)) = (ends, radius) {
                        if f64::from(c.depth_mm.max) > 0.4 * e.length_mm {
                            v.field("depth_mm", |v| {
                                v.field("max", |v| {
                                    v.error(format!(
                                        "a cavity {} mm deep is deeper than the body allows: \
                                         at most 40% of its {:.1} mm length",
                                        c.depth_mm.max, e.length_mm
                                    ))
                                })
                            });
                        }
                        if f64::from(c.radius_mm.max) > 0.9 * r {
                            v.field("radius_mm", |v| {
                                v.field("max", |v| {
                                    v.error(format!(
                                        "must be below 90% of the end's radius {:.1} mm (got {})",
                                        r, c.radius_mm.max
                                    ))
                                })
                            });
                        }
                    }
                }
                PartSpec::Stalk(s) => {
                    v.field("count", |v| check_count(&s.count, v));
                    v.field("length_mm", |v| {
                        check_mm(&s.length_mm, v, 0.0, MAX_PART_MM, true)
                    });
                    v.field("radius_mm", |v| check_mm(&s.radius_mm, v, 0.0, 50.0, true));
                    v.field("bend_deg", |v| check_mm(&s.bend_deg, v, 0.0, 120.0, false));
                    v.field("tilt_deg", |v| check_mm(&s.tilt_deg, v, 0.0, 80.0, false));
                    v.field("tip_scale", |v| check_mm(&s.tip_scale, v, 0.3, 3.0, true));
                    v.field("spread_mm", |v| {
                        check_mm(&s.spread_mm, v, 0.0, 100.0, false)
                    });
                    v.field("embed_mm", |v| v.in_range(f64::from(s.embed_mm), 0.0, 20.0));
                    if s.tilt_deg.max + s.bend_deg.max >= 90.0 {
                        v.field("bend_deg", |v| {
                            v.field("max", |v| {
                                v.error(format!(
                                    "tilt_deg.max + bend_deg.max = {} turns the stalk back into \
                                     the skin: keep it below 90",
                                    s.tilt_deg.max + s.bend_deg.max
                                ))
                            })
                        });
                    }
                    if let (Some(r), Some(k)) = (radius, end) {
                        let depth = cavity_depth[k];
                        if f64::from(s.length_mm.min) <= depth {
                            v.field("length_mm", |v| {
                                v.field("min", |v| {
                                    v.error(format!(
                                        "a stalk {} mm long stays inside its {} mm cavity: \
                                         make it longer than the cavity is deep",
                                        s.length_mm.min, depth
                                    ))
                                })
                            });
                        }
                        if f64::from(s.spread_mm.max + s.radius_mm.max) > 0.9 * r {
                            v.field("spread_mm", |v| {
                                v.field("max", |v| {
                                    v.error(format!(
                                        "spread_mm.max + radius_mm.max must stay within 90% of \
                                         the end's radius {r:.1} mm"
                                    ))
                                })
                            });
                        }
                    }
                }
                PartSpec::Calyx(c) => {
                    v.field("count", |v| check_count(&c.count, v));
                    v.field("length_mm", |v| {
                        check_mm(&c.length_mm, v, 0.0, MAX_PART_MM, true)
                    });
                    v.field("width_mm", |v| check_mm(&c.width_mm, v, 0.0, 100.0, true));
                    v.field("thickness_mm", |v| {
                        check_mm(&c.thickness_mm, v, 0.0, 20.0, true)
                    });
                    v.field("curl_deg", |v| check_mm(&c.curl_deg, v, 0.0, 90.0, false));
                    v.field("start_mm", |v| check_mm(&c.start_mm, v, 0.0, 100.0, false));
                    if let Some(e) = ends {
                        let reach = f64::from(c.start_mm.max + c.length_mm.max);
                        if reach
                            > 0.5 * e.length_mm
                                + 0.5 * std::f64::consts::PI * e.radius_mm[0].max(e.radius_mm[1])
                        {
                            v.field("length_mm", |v| {
                                v.field("max", |v| {
                                    v.error(format!(
                                        "sepals reaching {reach} mm from the pole would wrap \
                                         past the middle of the body"
                                    ))
                                })
                            });
                        }
                    }
                }
            }
        });
    }
}
