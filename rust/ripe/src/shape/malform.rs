//! # Malformations: a species' vocabulary of misshapes, driven by deformity
//!
//! The preset section `malformations` lists the kinds of misshape a species shows (a lopsided or
//! conical apple, a growth, a twin fruit, a forked carrot, a straight or over-curved banana, a
//! catfaced tomato, a protruding navel…). Each kind is one of a few edits of the preset skeleton
//! ([`MalformationKind`]), made *before* sampling, so the paper's variation intervals and spawns
//! still apply on top and the sampler's random streams are not shifted (added nodes come after
//! the preset's).
//!
//! **Which and how strong** is a deterministic function of `(seed, deformity)`, not a coin flip
//! per node. From the stream `rng::stream(seed, "shape.malform", 0)`:
//!
//! ```text
//! n      = round(lerp(count.min, count.max, u))      malformations at deformity 1 (≥ the required)
//! kinds  = the required kinds, then weighted draws without replacement, n in all
//! per malformation j (its own stream "shape.malform.kind", j; 8 draws, always all taken):
//!   onset_j  = lerp(onset.min, onset.max, u0)        deformity at which it starts
//!   full_j   = lerp(strength.min, strength.max, u1)   its strength at deformity 1
//!   a_j(δ)   = full_j × clamp((δ − onset_j) / (1 − onset_j), 0, 1)^response_k
//! ```
//!
//! So deformity 0 has none (a standard item), every malformation grows continuously with the
//! deformity (which the calibrated levels rely on), and at deformity 1 every item has its `n`
//! malformations at full strength; a `required` kind (a growth species' growth) is in every item.
//!
//! The body's own edits are made first and the growths and legs, which read the body's radii
//! and directions, after them, whatever the pick order.
//!
//! "Body" below is the chain from the root through each node's first child; `at` selects the
//! body nodes whose fraction along it (0 at the root, 1 at the last body node) lies in the range.

use glam::{EulerRot, Quat, Vec3};
use serde::{Deserialize, Serialize};

use super::sample::{SECTION_POINTS, catmull_rom};
use super::spec::{CrossSection, Interval, Node, ShapeSpec, Spawn, Variation};
use super::sweep::cap_length;
use crate::rng::{self, ChaCha8Rng};
use crate::validate::Validator;

/// Most malformation kinds in a preset.
pub const MAX_KINDS: usize = 16;

/// The smallest radius of a growth's lump relative to its body node's radius (see
/// [`MalformationKind::Growth`]).
pub const LUMP_FLOOR: f32 = 0.1;

/// What a malformation does to the skeleton. `a` is its strength at the item's deformity.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum MalformationKind {
    /// One side swells, the other shrinks: the profile of the `at` nodes times
    /// `1 + a sin(π t) cos(θ − φ)` (φ drawn, `t` the node's fraction across the range), so the
    /// ends of the range keep their sections. (The same factor on every node moved each
    /// section sideways by about `a R` and left the body's shape nearly as it was: a lopsided
    /// pepper at deformity 0.5 looked like the standard one.)
    Lopsided,
    /// Squashed along the body: the `at` nodes' offsets and the ranges of their offset
    /// variation times `1 − a`, every body node's radius times `1 + a / 2` (a negative strength
    /// elongates).
    Flattened,
    /// Tapers: radii times `1 + a (2t − 1)` across the `at` range (narrow at its start, wide at
    /// its end; a negative strength reverses), then scaled so that the body's widest radius
    /// does not grow; offsets times `1 + a / 2`.
    Conical,
    /// A rounded lump (growth, twin fruit, navel): a new branch node at a body node in `at`,
    /// radius `r = R max(a size, 0.1)` (`R` the body node's radius), at `polar_deg` from the
    /// body's outward direction (90: sideways; at the root or the last body node 0 points out
    /// of that end), azimuth drawn. A lump that stands out at full strength (`reach + size >
    /// 1`) lies at `R (1 + a (reach + size − 1)) − r` from the node (at least the inner path's
    /// distance), so its outer point leaves the surface evenly with `a`; one that stays inside
    /// lies at `R (0.5 + a (reach − 0.5))`. Both reach `R reach` at full strength. While `a
    /// size < 0.1` (the radius held at its floor) a standing-out lump rises from inside: at its
    /// onset its outer point lies one metaball radius inside the node's shallowest section
    /// point, and it joins the path above as the floor lets go, so the surface moves
    /// continuously through the onset. A growth at an end node (an orange's navel) is made on
    /// the widest body node whose radius reaches that end node, pointing out through the end,
    /// with `R` that node's radius and the distances measured from the end's pole (the end
    /// cap's length past the end node) as they are from the surface at a side: an end node
    /// that follows a narrowing outline is much smaller than the body there.
    Growth,
    /// Legs (forked, multi-legged roots): `count` three-node branches from body nodes in `at`,
    /// at `angle_deg` from the body's direction, `a × reach` of the remaining body length long,
    /// radius `size × R` tapering to a third.
    Branch,
    /// A corkscrew: each `at` node's offset gains a sideways part `a |offset|` turning 90° per
    /// node.
    Twist,
    /// A bent neck: each `at` node turns `a × angle_deg` about one axis across the body, at an
    /// azimuth drawn in `azimuth_deg`, so the bends add up. Turning offsets keeps their
    /// lengths, so the body keeps its length along its curve, as for `Curvature`.
    Bend,
    /// Abnormal curvature: the `at` nodes' preset orientations times `1 − a` (straightened,
    /// with probability `chance`) or `1 + a` (over-curved). The offsets only turn, so the body
    /// keeps its length along its curve (a banana's length is measured along the finger, EU
    /// 1333/2011) and its chord shortens as it curls.
    Curvature,
    /// Extra lobes, ridges or wrinkles (extra lobes, a zippering scar, a catfaced blossom end):
    /// `count` bumps of full width `angle_deg` and relative height `a` in the profile of the
    /// `at` nodes, fading towards the range's ends; a negative strength cuts channels instead
    /// (a catface's furrows, which pucker a blossom end rather than flare from it).
    Lobes,
}

/// One kind of malformation a species shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct KindSpec {
    /// The label reported for it (`twin_fruit`, `catface`), lowercase with underscores.
    /// Required.
    pub name: String,
    /// What it does to the skeleton. Required.
    pub kind: MalformationKind,
    /// Relative chance of being picked among the non-required kinds, `>= 0`. Default 1.
    #[serde(default = "one")]
    pub weight: f32,
    /// Whether every item has it (a growth species' growth). Default false.
    #[serde(default)]
    pub required: bool,
    /// Strength at deformity 1 (meaning per kind), bounds in `[-1, 2]`. Default
    /// `{min: 0.5, max: 1}`.
    #[serde(default = "default_strength")]
    pub strength: Interval,
    /// Body fraction range it acts on, bounds in `[0, 1]`. Default `{min: 0, max: 1}`.
    #[serde(default = "default_at")]
    pub at: Interval,
    /// Relative radius of a growth or leg, bounds in `(0, 2]`. Default `{min: 0.3, max: 0.45}`.
    #[serde(default = "default_size")]
    pub size: Interval,
    /// Growth: distance of the lump's centre at full strength relative to the body radius; leg:
    /// its length relative to the remaining body length. In `[0, 3]`. Default 0.95.
    #[serde(default = "default_reach")]
    pub reach: f32,
    /// Leg angle, bend per node, or lobe width in degrees, bounds in `[0, 180]`. Default
    /// `{min: 20, max: 35}`.
    #[serde(default = "default_angle")]
    pub angle_deg: Interval,
    /// Growth direction from the body's outward direction, degrees, bounds in `[0, 180]`.
    /// Default `{min: 90, max: 90}`.
    #[serde(default = "default_polar")]
    pub polar_deg: Interval,
    /// Bend: the azimuth `φ` of its turn, degrees, bounds in `[0, 360]`: each node's rotation
    /// gains `b cos φ` about its x axis and `b sin φ` about its z axis, so 90 and 270 bend in
    /// the body's xy plane (a banana's own curve is about z: 270 adds to it, 90 unbends it).
    /// Default `{min: 0, max: 360}` (any direction).
    #[serde(default = "default_azimuth")]
    pub azimuth_deg: Interval,
    /// How many legs or lobes, bounds in `[1, 8]` (rounded). Default `{min: 1, max: 1}`.
    #[serde(default = "default_count")]
    pub count: Interval,
    /// Curvature: the probability of straightening rather than over-curving, in `[0, 1]`.
    /// Default 0.5.
    #[serde(default = "half")]
    pub chance: f32,
    /// The exponent `γ` of its response to the deformity, in `[0.25, 4]`: its strength is
    /// `full × ramp^γ` (`ramp` rising from 0 at its onset to 1 at deformity 1), so below 1 it
    /// shows more by half deformity and still ends at `full` (a lump drawn as a small sphere
    /// stays lost among a tomato's ribs at half its full strength). Default 1 (linear).
    #[serde(default = "one")]
    pub response: f32,
    /// Growth: the radius its tube starts with at the body node it grows from, relative to the
    /// lump's own, in `[0.3, 1]`. Default 1: one radius from the body's axis out. Below 1 the
    /// tube narrows towards the axis, so its buried start stays clear of the skin near the body's
    /// poles (a flattened body is thin along its axis): the misshapen tomato's lobe, started at
    /// full radius on the axis, was the nearest tube for pieces of the stem scar and the blossom
    /// end, which then took the lobe's chart and left it unmerged from the body's (11 of seeds
    /// 0-127 at deformity 1). A lump whose start shows at the surface (an end node's navel) gets a
    /// neck from it, so only a side growth buried deep in its body wants it.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub root_radius: f32,
}

/// Whether `x` is the default 1 (fields left out of a preset's canonical JSON, so the hashes of
/// presets that don't set them stay as they were).
fn is_one(x: &f32) -> bool {
    *x == 1.0
}

/// The preset section `malformations`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MalformationSpec {
    /// How many malformations an item has at deformity 1 (rounded), bounds in `[0, 16]`.
    /// Default `{min: 1, max: 1}`.
    #[serde(default = "default_count")]
    pub count: Interval,
    /// The deformity at which each malformation starts, bounds in `[0, 0.95]`. Default
    /// `{min: 0, max: 0.5}`.
    #[serde(default = "default_onset")]
    pub onset: Interval,
    /// The species' kinds, at most 16. Default none (no malformations).
    #[serde(default)]
    pub kinds: Vec<KindSpec>,
}

fn one() -> f32 {
    1.0
}
fn half() -> f32 {
    0.5
}
fn default_strength() -> Interval {
    Interval { min: 0.5, max: 1.0 }
}
fn default_at() -> Interval {
    Interval { min: 0.0, max: 1.0 }
}
fn default_size() -> Interval {
    Interval {
        min: 0.3,
        max: 0.45,
    }
}
fn default_reach() -> f32 {
    0.95
}
fn default_angle() -> Interval {
    Interval {
        min: 20.0,
        max: 35.0,
    }
}
fn default_polar() -> Interval {
    Interval::point(90.0)
}
fn default_azimuth() -> Interval {
    Interval {
        min: 0.0,
        max: 360.0,
    }
}
fn default_count() -> Interval {
    Interval::point(1.0)
}
fn default_onset() -> Interval {
    Interval { min: 0.0, max: 0.5 }
}

/// One malformation of an item as generated: which, and how strong at the item's deformity.
#[derive(Debug, Clone, PartialEq)]
pub struct Applied {
    /// The kind's label from the preset.
    pub name: String,
    /// What it did.
    pub kind: MalformationKind,
    /// Its strength `a` at the item's deformity (0 at or below its onset).
    pub strength: f32,
    /// Its strength at deformity 1.
    pub full_strength: f32,
    /// The deformity at which it starts.
    pub onset: f32,
}

impl Default for MalformationSpec {
    fn default() -> Self {
        MalformationSpec {
            count: default_count(),
            onset: default_onset(),
            kinds: Vec::new(),
        }
    }
}

impl MalformationSpec {
    /// Whether the section lists no kinds.
    pub fn is_empty(&self) -> bool {
        self.kinds.is_empty()
    }

    /// Checks every rule, recording broken ones at their paths.
    pub fn validate(&self, v: &mut Validator) {
        v.field("count", |v| interval(v, &self.count, 0.0, 16.0));
        v.field("onset", |v| interval(v, &self.onset, 0.0, 0.95));
        v.field("kinds", |v| {
            if self.kinds.len() > MAX_KINDS {
                v.error(format!(
                    "has {} kinds, at most {MAX_KINDS}",
                    self.kinds.len()
                ));
            }
            for (i, k) in self.kinds.iter().enumerate() {
                v.index(i, |v| k.validate(v));
            }
        });
    }
}

impl MalformationSpec {
    /// Checks the rules that need the skeleton the kinds edit (a valid `shape`), recording
    /// broken ones at their paths under `kinds`: a lopsided kind whose `at` range selects only
    /// the body nodes at its two ends would change nothing (its swell `sin(π t)` is zero at both
    /// ends of the range, which keep their sections), so it is an error rather than silence.
    pub fn validate_on(&self, shape: &ShapeSpec, v: &mut Validator) {
        if shape.nodes.is_empty() {
            return;
        }
        let chain = body(shape);
        v.field("kinds", |v| {
            for (i, k) in self.kinds.iter().enumerate() {
                if k.kind != MalformationKind::Lopsided {
                    continue;
                }
                let sel = selected(&chain, &k.at);
                let ends_only = sel.len() > 1 && sel.iter().all(|&(_, t)| t <= 1e-6 || t >= 1.0 - 1e-6);
                if ends_only {
                    v.index(i, |v| {
                        v.field("at", |v| {
                            v.error(format!(
                                "[{}, {}] selects only the body nodes at its ends ({} of the body's {}): a lopsided swell keeps the sections at the ends of its range, so it would change nothing; widen `at` so a body node lies inside it, or give the body a node between",
                                k.at.min,
                                k.at.max,
                                sel.len(),
                                chain.len()
                            ))
                        })
                    });
                }
            }
        });
    }
}

impl KindSpec {
    fn validate(&self, v: &mut Validator) {
        v.field("name", |v| {
            let ok = !self.name.is_empty()
                && self.name.len() <= 64
                && self
                    .name
                    .bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_');
            if !ok {
                v.error("must be 1-64 characters of a-z, 0-9 and _");
            }
        });
        v.field("weight", |v| {
            v.in_range(f64::from(self.weight), 0.0, 1000.0)
        });
        v.field("strength", |v| interval(v, &self.strength, -1.0, 2.0));
        v.field("at", |v| interval(v, &self.at, 0.0, 1.0));
        v.field("size", |v| {
            interval(v, &self.size, 0.0, 2.0);
            if self.size.min <= 0.0 {
                v.field("min", |v| v.positive(f64::from(self.size.min)));
            }
        });
        v.field("reach", |v| v.in_range(f64::from(self.reach), 0.0, 3.0));
        v.field("angle_deg", |v| interval(v, &self.angle_deg, 0.0, 180.0));
        v.field("polar_deg", |v| interval(v, &self.polar_deg, 0.0, 180.0));
        v.field("azimuth_deg", |v| {
            interval(v, &self.azimuth_deg, 0.0, 360.0)
        });
        v.field("count", |v| interval(v, &self.count, 1.0, 8.0));
        v.field("chance", |v| v.in_range(f64::from(self.chance), 0.0, 1.0));
        v.field("response", |v| {
            v.in_range(f64::from(self.response), 0.25, 4.0)
        });
        v.field("root_radius", |v| {
            v.in_range(f64::from(self.root_radius), 0.3, 1.0)
        });
    }
}

fn interval(v: &mut Validator, i: &Interval, lo: f64, hi: f64) {
    v.field("min", |v| v.in_range(f64::from(i.min), lo, hi));
    v.field("max", |v| v.in_range(f64::from(i.max), lo, hi));
    if i.min > i.max {
        v.field("max", |v| {
            v.error(format!("must be >= min (got {} < {})", i.max, i.min))
        });
    }
}

fn lerp(i: &Interval, t: f32) -> f32 {
    i.min + (i.max - i.min) * t
}

/// The malformations of item `(seed, deformity)`: which kinds, their onsets and strengths, in
/// pick order (see the module doc). Only the kinds whose strength at `deformity` is non-zero
/// are listed, each with its index in `spec.kinds` and the 8 uniform numbers of its own stream.
pub fn choose(
    spec: &MalformationSpec,
    seed: u64,
    deformity: f32,
) -> Vec<(usize, Applied, [f32; 8])> {
    if spec.kinds.is_empty() {
        return Vec::new();
    }
    let mut r = rng::stream(seed, "shape.malform", 0);
    let required: Vec<usize> = (0..spec.kinds.len())
        .filter(|&k| spec.kinds[k].required)
        .collect();
    let n = (lerp(&spec.count, rng::unit_f32(&mut r)).round().max(0.0) as usize)
        .max(required.len())
        .min(spec.kinds.len());
    let mut picked = required;
    // Weighted draws without replacement: a fixed number of draws whatever they pick.
    let draws: Vec<f32> = (0..MAX_KINDS).map(|_| rng::unit_f32(&mut r)).collect();
    for &u in &draws {
        if picked.len() >= n {
            break;
        }
        let free: Vec<usize> = (0..spec.kinds.len())
            .filter(|k| !picked.contains(k))
            .collect();
        let total: f32 = free.iter().map(|&k| spec.kinds[k].weight).sum();
        if total <= 0.0 {
            break;
        }
        let mut x = u * total;
        let mut choice = free[free.len() - 1];
        for &k in &free {
            x -= spec.kinds[k].weight;
            if x < 0.0 {
                choice = k;
                break;
            }
        }
        picked.push(choice);
    }
    picked
        .into_iter()
        .enumerate()
        .filter_map(|(j, k)| {
            let ks = &spec.kinds[k];
            let mut r: ChaCha8Rng = rng::stream(seed, "shape.malform.kind", j as u64);
            let d: [f32; 8] = std::array::from_fn(|_| rng::unit_f32(&mut r));
            let onset = lerp(&spec.onset, d[0]).min(0.95);
            let full = lerp(&ks.strength, d[1]);
            let ramp = ((deformity - onset) / (1.0 - onset)).clamp(0.0, 1.0);
            // Linear unless asked (the same bytes as before the exponent existed).
            let shaped = if ks.response == 1.0 {
                ramp
            } else {
                libm::powf(ramp, ks.response)
            };
            let a = full * shaped;
            (a != 0.0).then(|| {
                (
                    k,
                    Applied {
                        name: ks.name.clone(),
                        kind: ks.kind,
                        strength: a,
                        full_strength: full,
                        onset,
                    },
                    d,
                )
            })
        })
        .collect()
}

/// The shape spec of item `(seed, deformity)` with its malformations made, and what they were.
/// The input is not changed; with no malformations the result equals it.
pub fn apply(
    shape: &ShapeSpec,
    spec: &MalformationSpec,
    seed: u64,
    deformity: f32,
) -> (ShapeSpec, Vec<Applied>) {
    let chosen = choose(spec, seed, deformity);
    let mut out = shape.clone();
    // The body's own edits first, then the lumps and legs that read its radii and directions:
    // a growth placed on the unflattened radius was swallowed by the 1 + a/2 wider body that
    // flattening made after it (granny_smith_growth seed 32: 2.8 mm out of a 39.6 mm body).
    let (attached, own): (Vec<_>, Vec<_>) = chosen
        .iter()
        .partition(|(k, _, _)| spec.kinds[*k].kind.attaches());
    for (k, a, d) in own.into_iter().chain(attached) {
        edit(&mut out, &spec.kinds[*k], a.strength, d);
    }
    (out, chosen.into_iter().map(|(_, a, _)| a).collect())
}

impl MalformationKind {
    /// Whether it adds nodes placed by the body's radius and direction (growths and legs),
    /// which [`apply`] makes after the edits of the body itself.
    pub fn attaches(self) -> bool {
        matches!(self, MalformationKind::Growth | MalformationKind::Branch)
    }
}

/// The body chain: the root, then each node's first child.
fn body(shape: &ShapeSpec) -> Vec<usize> {
    let mut chain = vec![0usize];
    loop {
        let last = chain[chain.len() - 1];
        match (last + 1..shape.nodes.len()).find(|&c| shape.nodes[c].parent == Some(last)) {
            Some(c) => chain.push(c),
            None => return chain,
        }
    }
}

/// The body nodes (positions in the chain) whose fraction lies in `at`, with that fraction
/// rescaled to `[0, 1]` across the range.
fn selected(chain: &[usize], at: &Interval) -> Vec<(usize, f32)> {
    let n = chain.len();
    let frac = |j: usize| {
        if n > 1 {
            j as f32 / (n - 1) as f32
        } else {
            0.0
        }
    };
    let mut out: Vec<(usize, f32)> = (0..n)
        .filter(|&j| (at.min - 1e-6..=at.max + 1e-6).contains(&frac(j)))
        .map(|j| {
            let w = at.max - at.min;
            let t = if w > 1e-6 {
                (frac(j) - at.min) / w
            } else {
                0.5
            };
            (j, t.clamp(0.0, 1.0))
        })
        .collect();
    if out.is_empty() {
        // A range between nodes: the nearest node.
        let mid = 0.5 * (at.min + at.max);
        let j = ((mid * (n - 1).max(1) as f32).round() as usize).min(n - 1);
        out.push((j, 0.5));
    }
    out
}

/// The relative profile of a cross-section at the section's sample angles.
fn profile_samples(cs: &CrossSection) -> Vec<f32> {
    let prof: &[f32] = if cs.profile.is_empty() {
        &[1.0]
    } else {
        &cs.profile
    };
    let n = prof.len();
    (0..SECTION_POINTS)
        .map(|k| {
            let x = k as f32 * n as f32 / SECTION_POINTS as f32;
            let j = x.floor() as usize;
            let t = x - j as f32;
            let at = |o: isize| prof[((j as isize + o).rem_euclid(n as isize)) as usize];
            catmull_rom(at(-1), at(0), at(1), at(2), t)
        })
        .collect()
}

/// Multiplies a node's profile by `f(θ)` (kept above 5% of the old mean).
fn reshape(node: &mut Node, f: impl Fn(f32) -> f32) {
    let old = profile_samples(&node.cross_section);
    let mean = old.iter().sum::<f32>() / old.len() as f32;
    node.cross_section.profile = old
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let th = k as f32 * std::f32::consts::TAU / SECTION_POINTS as f32;
            (p * f(th)).max(0.05 * mean)
        })
        .collect();
}

/// The body's direction at chain position `j`, in node `chain[j]`'s frame (towards the next
/// body node, or along its own offset at the last one), and whether it points out of an end.
fn body_direction(shape: &ShapeSpec, chain: &[usize], j: usize) -> Vec3 {
    let own = |i: usize| Vec3::from(shape.nodes[i].position);
    let d = if j + 1 < chain.len() {
        own(chain[j + 1])
    } else {
        own(chain[j])
    };
    d.try_normalize().unwrap_or(Vec3::Y)
}

/// A perpendicular unit vector to `d` at azimuth `u` (a unit draw).
fn across(d: Vec3, u: f32) -> Vec3 {
    let (e1, e2) = d.any_orthonormal_pair();
    let az = u * std::f32::consts::TAU;
    e1 * libm::cosf(az) + e2 * libm::sinf(az)
}

fn plain_node(parent: usize, position: Vec3, radius: f32) -> Node {
    Node {
        parent: Some(parent),
        position: position.to_array(),
        orientation_deg: [0.0; 3],
        cross_section: CrossSection {
            radius,
            profile: Vec::new(),
            aspect: 1.0,
        },
        variation: Variation::default(),
        spawn: Spawn::default(),
    }
}

/// Bump of full width `w` (radians) at `phi`: `cos²` over the width, 0 outside.
fn bump(th: f32, phi: f32, w: f32) -> f32 {
    let d =
        (th - phi + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI;
    if d.abs() < 0.5 * w {
        {
            let c = libm::cosf(std::f32::consts::PI * d / w);
            c * c
        }
    } else {
        0.0
    }
}

/// The body node a growth at the end node `chain[j]` is made on, the direction out through that
/// end in its frame, and how much farther the end's pole lies along it than that node's radius.
/// The node is the widest body node whose radius reaches the end node (nominal positions,
/// the offsets turned by their orientations composed down the chain, as the sampler composes
/// them with every variation neutral); the pole lies the end cap's length past the end node
/// (the sweep's cap, its slope from the end node's neighbour). So the lump is sized by the
/// body's radius near that end and placed from the pole outward, as a side growth is sized by
/// its node's radius and placed from its surface, and its tube runs outward from inside the
/// body. With no wider node there, the end node itself, `end_axis` and no shift.
fn anchor_at_end(
    shape: &ShapeSpec,
    chain: &[usize],
    j: usize,
    end_axis: Vec3,
) -> (usize, Vec3, f32) {
    let mut rot = Quat::IDENTITY;
    let mut pos = Vec3::ZERO;
    let mut frames = Vec::with_capacity(chain.len());
    for (k, &i) in chain.iter().enumerate() {
        if k > 0 {
            let n = &shape.nodes[i];
            let e = Vec3::from(n.orientation_deg) * (std::f32::consts::PI / 180.0);
            rot *= Quat::from_euler(EulerRot::XYZ, e.x, e.y, e.z);
            pos += rot * Vec3::from(n.position);
        }
        frames.push((pos, rot));
    }
    let radius = |k: usize| shape.nodes[chain[k]].cross_section.radius;
    let end = frames[j].0;
    let mut best = j;
    for (k, (p, _)) in frames.iter().enumerate() {
        if radius(k) > radius(best) && p.distance(end) <= radius(k) {
            best = k;
        }
    }
    if best == j {
        return (chain[j], end_axis, 0.0);
    }
    let next = if j == 0 { 1 } else { j - 1 };
    let gap = frames[next].0.distance(end);
    let slope = if gap > 0.0 {
        (radius(next) - radius(j)) / gap
    } else {
        0.0
    };
    let pole = cap_length(radius(j), slope, shape.body_end_caps()[usize::from(j != 0)]);
    let (p, q) = frames[best];
    let out = (q.inverse() * (end - p))
        .try_normalize()
        .unwrap_or(end_axis);
    (chain[best], out, end.distance(p) + pole - radius(best))
}

/// Makes one malformation of strength `a` with its draws `d` (d[0], d[1] went to onset and
/// strength).
fn edit(shape: &mut ShapeSpec, ks: &KindSpec, a: f32, d: &[f32; 8]) {
    let chain = body(shape);
    let sel = selected(&chain, &ks.at);
    let min_r = 0.5 * shape.mesh.edge_length;
    match ks.kind {
        MalformationKind::Lopsided => {
            let phi = d[2] * std::f32::consts::TAU;
            for &(j, t) in &sel {
                let fade = if sel.len() > 1 {
                    libm::sinf(std::f32::consts::PI * t)
                } else {
                    1.0
                };
                reshape(&mut shape.nodes[chain[j]], |th| {
                    1.0 + a * fade * libm::cosf(th - phi)
                });
            }
        }
        MalformationKind::Flattened => {
            let squash = (1.0 - a).max(0.1);
            for &(j, _) in &sel {
                let n = &mut shape.nodes[chain[j]];
                n.position = (Vec3::from(n.position) * squash).to_array();
                // The offset jitter squashes with the offset: kept whole on nodes `squash` times
                // closer (and 1 + a/2 times wider), it bent the centre curve tighter than the
                // tube's radius, its rings crossed and the skin folded into handles.
                let o = &mut n.variation.offset;
                for i in [&mut o.x, &mut o.y, &mut o.z] {
                    *i = Interval {
                        min: i.min * squash,
                        max: i.max * squash,
                    };
                }
            }
            // Every body node widens, not only the squashed ones: a fruit flattened in its
            // middle is wider all round. Widened only in the `at` range, the unwidened nodes
            // beyond it stepped in from their widened neighbours and creased the skin round
            // both shoulders (Fuji with `at` 0.2-0.8, flattened alone at deformity 1: waists of
            // 0.6-2.2 mm, seeds 0-15, near 0.1 and 0.8 of the height).
            for &i in &chain {
                shape.nodes[i].cross_section.radius *= (1.0 + 0.5 * a).max(0.1);
            }
        }
        MalformationKind::Conical => {
            let widest = |shape: &ShapeSpec| {
                chain
                    .iter()
                    .map(|&i| shape.nodes[i].cross_section.radius)
                    .fold(0.0f32, f32::max)
            };
            let before = widest(shape);
            for &(j, t) in &sel {
                let n = &mut shape.nodes[chain[j]];
                n.cross_section.radius *= (1.0 + a * (2.0 * t - 1.0)).max(0.1);
                n.position = (Vec3::from(n.position) * (1.0 + 0.5 * a).max(0.1)).to_array();
            }
            // A taper, not a swelling: the body keeps its widest radius (the wide end widened
            // 1 + a times made fuji seed 44, flattened too, 140 mm across).
            let after = widest(shape);
            if after > before && before > 0.0 {
                for &(j, _) in &sel {
                    shape.nodes[chain[j]].cross_section.radius *= before / after;
                }
            }
        }
        MalformationKind::Growth => {
            let j = sel[((d[2] * sel.len() as f32) as usize).min(sel.len() - 1)].0;
            let end_axis = if j == 0 && chain.len() > 1 {
                -body_direction(shape, &chain, 0)
            } else {
                body_direction(shape, &chain, j)
            };
            // At an end node the lump is made on the body node whose round spans that end (see
            // `anchor_at_end`), pointing out through the end: sized by the end node's own
            // radius, a navel on a body whose end nodes follow its narrowing outline (the
            // orange's 12.5 mm root node of a 34 mm body) was a thin nipple 5-7.5 mm out.
            let (at, axis, shift) = if chain.len() > 1 && (j == 0 || j + 1 == chain.len()) {
                anchor_at_end(shape, &chain, j, end_axis)
            } else {
                (chain[j], end_axis, 0.0)
            };
            let r = shape.nodes[at].cross_section.radius;
            let polar = lerp(&ks.polar_deg, d[3]).to_radians();
            let dir = axis * libm::cosf(polar) + across(axis, d[4]) * libm::sinf(polar);
            let size = lerp(&ks.size, d[5]);
            let radius = (r * (a * size).max(LUMP_FLOOR)).max(min_r);
            // A lump that stands out of the body at full strength (reach + size > 1) has its
            // outer point move evenly from the body's surface, `R`, to `R (reach + size)`: on
            // the old path, `R (0.5 + a (reach − 0.5))` from the node, it stayed buried until
            // `a = 0.5 / (reach + size − 0.5)` (the misshapen tomato's lobe, reach 0.78 and size
            // 0.39, until a = 0.75: nothing showed at deformity 0.5). Either path ends at
            // `R reach` at full strength; a lump inside the body keeps the old one.
            let old = r * (0.5 + a * (ks.reach - 0.5));
            let dist = if ks.reach + size > 1.0 {
                let dist = (r * (1.0 + a.max(0.0) * (ks.reach + size - 1.0)) - radius).max(old);
                // While the radius is held at its floor the lump rises from inside: at its onset
                // its outer point lies a metaball radius inside the section's shallowest point
                // and it reaches the path above when the floor lets go, so the surface moves
                // continuously through the onset. (Held at the floor on that path, the lump's
                // outer point sat on `R` from the first deformity, out of the ribs' troughs, and
                // the field summed its balls into a bump: the misshapen tomato's surface jumped
                // 3.1-3.9 mm at its lobe's onset, Granny Smith's 0.24-0.44 mm.)
                let held = ((LUMP_FLOOR - a.max(0.0) * size) / LUMP_FLOOR).clamp(0.0, 1.0);
                let cs = &shape.nodes[at].cross_section;
                let shallowest = profile_samples(cs).into_iter().fold(f32::MAX, f32::min)
                    * cs.aspect.min(1.0 / cs.aspect);
                let start = r * shallowest - shape.mesh.metaball_radius;
                (dist - held * (dist + radius - start).max(0.0)).max(0.0)
            } else {
                old
            };
            // Measured from the surface as on a node of radius `r` (0 but at an end).
            let dist = dist + shift;
            if ks.root_radius < 1.0 {
                // A node on the body node itself, narrower: the sweep merges the coincident
                // pair into the tube's start with this section (see `root_radius`).
                shape
                    .nodes
                    .push(plain_node(at, Vec3::ZERO, radius * ks.root_radius));
                let root = shape.nodes.len() - 1;
                shape.nodes.push(plain_node(root, dir * dist, radius));
            } else {
                shape.nodes.push(plain_node(at, dir * dist, radius));
            }
        }
        MalformationKind::Branch => {
            let legs = lerp(&ks.count, d[2]).round().clamp(1.0, 8.0) as usize;
            for leg in 0..legs {
                // Legs share the draws, spread in azimuth and along the range.
                let pick = (d[3] + leg as f32 * 0.618_034).fract();
                let j = sel[((pick * sel.len() as f32) as usize).min(sel.len() - 1)].0;
                let j = j.min(chain.len().saturating_sub(2));
                let at = chain[j];
                let dir = body_direction(shape, &chain, j);
                let rest: f32 = chain[j + 1..]
                    .iter()
                    .map(|&i| Vec3::from(shape.nodes[i].position).length())
                    .sum();
                let angle = lerp(&ks.angle_deg, d[4]).to_radians();
                let side = across(dir, d[5] + leg as f32 / legs as f32);
                let first = dir * libm::cosf(angle) + side * libm::sinf(angle);
                let later =
                    (dir * libm::cosf(0.5 * angle) + side * libm::sinf(0.5 * angle)).normalize();
                let seg = a.max(0.0) * ks.reach * rest / 3.0;
                let r0 = shape.nodes[at].cross_section.radius * lerp(&ks.size, d[6]);
                let mut parent = at;
                for (dir, taper) in [(first, 1.0), (later, 0.7), (later, 0.35)] {
                    let r = (r0 * taper * (0.5 + 0.5 * a.clamp(0.0, 1.0))).max(min_r);
                    shape.nodes.push(plain_node(parent, dir * seg.max(1e-4), r));
                    parent = shape.nodes.len() - 1;
                }
            }
        }
        MalformationKind::Twist => {
            let phi = d[2] * std::f32::consts::TAU;
            for (k, &(j, _)) in sel.iter().enumerate() {
                if j == 0 {
                    continue;
                }
                let n = &mut shape.nodes[chain[j]];
                let p = Vec3::from(n.position);
                let side = across(p.try_normalize().unwrap_or(Vec3::Y), 0.0);
                let (e1, e2) = (side, p.normalize_or_zero().cross(side));
                let th = phi + k as f32 * std::f32::consts::FRAC_PI_2;
                n.position =
                    (p + (e1 * libm::cosf(th) + e2 * libm::sinf(th)) * (a * p.length())).to_array();
            }
        }
        MalformationKind::Bend => {
            // In turns, so the default [0, 360] gives exactly `d[2]` turns (the bytes of the
            // draws before the range existed).
            let turns = ks.azimuth_deg.min / 360.0
                + (ks.azimuth_deg.max - ks.azimuth_deg.min) / 360.0 * d[2];
            let az = turns * std::f32::consts::TAU;
            for &(j, _) in &sel {
                if j == 0 {
                    continue;
                }
                let n = &mut shape.nodes[chain[j]];
                let b = a * lerp(&ks.angle_deg, d[3]);
                n.orientation_deg[0] += b * libm::cosf(az);
                n.orientation_deg[2] += b * libm::sinf(az);
            }
            // As for curvature, the length along the body is kept, not its chord.
        }
        MalformationKind::Curvature => {
            let f = if d[2] < ks.chance {
                (1.0 - a).max(0.0)
            } else {
                1.0 + a
            };
            for &(j, _) in &sel {
                let n = &mut shape.nodes[chain[j]];
                n.orientation_deg = n.orientation_deg.map(|x| x * f);
            }
            // The bend changes, the length along the body does not: the offsets only turn.
            // (Scaled to keep the chord instead, a curled finger grew longer than the atlas
            // rectangle its species is sized for: metres per atlas unit along it +17 % at
            // deformity 0.5 and +47 % at 1 on banana seed 0, and its texels stretched.)
        }
        MalformationKind::Lobes => {
            let count = lerp(&ks.count, d[2]).round().clamp(1.0, 8.0) as usize;
            let w = lerp(&ks.angle_deg, d[3]).to_radians().max(1e-3);
            let phi0 = d[4] * std::f32::consts::TAU;
            // Lobes spread around the section with jitter from the remaining draws.
            let phis: Vec<f32> = (0..count)
                .map(|i| {
                    let jitter = (d[5 + i % 3] - 0.5) * 0.5;
                    phi0 + (i as f32 + jitter) * std::f32::consts::TAU / count as f32
                })
                .collect();
            for &(j, t) in &sel {
                let fade = if sel.len() > 1 {
                    libm::sinf(std::f32::consts::PI * t).max(0.35)
                } else {
                    1.0
                };
                reshape(&mut shape.nodes[chain[j]], |th| {
                    1.0 + a * fade * phis.iter().map(|&p| bump(th, p, w)).sum::<f32>()
                });
            }
        }
    }
}
