//! # The ageing part of a species preset (paper §III-B1, "Implementation details")
//!
//! The manager's start, end and time step; the base texture; and one [`PSystemSpec`] per visual
//! characteristic, each with the paper's parameters: start and end time, emission rate, distance,
//! probability map and mask, propagation rate, distance, probability map and mask, a maturation
//! model (colour and height over the time since a texel was covered) and a transition into another
//! p-system. Time is in days, distances on the surface in millimetres, colours are sRGB in `[0, 1]`.
//!
//! Masks, probability maps and base-texture layers are [`Field`]s: scalar functions of the
//! chart-local `(u, v)` (see [`crate::atlas`]; `u` around, `v` from the root of the chart at 0 to
//! its tip at 1), procedural or from an embedded PNG, so a preset needs no image files.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::Limits;
use crate::validate::Validator;

/// Deepest nesting of combined [`Field`]s.
pub const MAX_FIELD_DEPTH: usize = 8;
/// Most p-systems in one species.
pub const MAX_PSYSTEMS: usize = 16;
/// Most simulation steps in one run (`(end − start) / time_step`).
pub const MAX_STEPS: u64 = 1_000_000;
/// Perceptual roughness (glTF §3.9.2) of a skin whose preset names none: a satin dielectric.
pub const DEFAULT_ROUGHNESS: f32 = 0.5;
/// Body-local `v` where spawned branches join, when a procedural base names none
/// ([`BaseTexture::Procedural`]'s `branch_v`).
pub const DEFAULT_BRANCH_V: f32 = 0.5;
/// Largest base-layer relief, in mm either way (a lenticel bump, a pore, a ridge): finer detail
/// than the lesions' `height_mm`, which the height map's full scale also bounds.
pub const MAX_RELIEF_MM: f32 = 1.0;
/// Most keys in a gradient or maturation ramp.
pub const MAX_KEYS: usize = 64;
/// Most particles a p-system may place at its start.
pub const MAX_INITIAL_PARTICLES: u32 = 100_000;
/// Largest `emission.spontaneous_per_day`: ten thousand new particles a day (the built-in presets
/// use at most 350). Beyond it every step would be spent on particles that find no free texel.
pub const MAX_SPONTANEOUS_PER_DAY: f64 = 10_000.0;

fn default_end() -> f32 {
    10.0
}
fn default_step() -> f32 {
    0.05
}
fn default_height_scale() -> f32 {
    2.0
}
fn one() -> f32 {
    1.0
}
fn full_range() -> [f32; 2] {
    [0.0, 1.0]
}
fn default_octaves() -> u32 {
    3
}
fn default_roughness() -> f32 {
    0.5
}
fn default_jitter() -> f32 {
    0.6
}
fn default_breaks() -> f32 {
    0.3
}
fn default_skin_roughness() -> f32 {
    DEFAULT_ROUGHNESS
}
fn field_one() -> Field {
    Field::Constant { value: 1.0 }
}

/// The ageing part of a species preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AgeingSpec {
    /// Time at which the manager starts, in days. Default value: 0.
    #[serde(default)]
    pub start_days: f32,
    /// Time at which the manager stops, in days (must be ≥ `start_days`). Default value: 10.
    #[serde(default = "default_end")]
    pub end_days: f32,
    /// The fixed simulation step, in days (> 0). Frames of any length advance whole steps.
    /// Default value: 0.05 (72 minutes).
    #[serde(default = "default_step")]
    pub time_step_days: f32,
    /// Displacement in millimetres encoded by the height map's extremes (> 0): height value
    /// 32768 is undisplaced, 65535 is `+height_scale_mm` (outwards), 1 is `−height_scale_mm`.
    /// Default value: 2.
    #[serde(default = "default_height_scale")]
    pub height_scale_mm: f32,
    /// The species' base texture. Default value: a flat mid grey.
    #[serde(default)]
    pub base: BaseTexture,
    /// The p-systems, bottom layer first (later ones blend on top). Default value: none.
    #[serde(default)]
    pub psystems: Vec<PSystemSpec>,
}

impl Default for AgeingSpec {
    fn default() -> Self {
        AgeingSpec {
            start_days: 0.0,
            end_days: default_end(),
            time_step_days: default_step(),
            height_scale_mm: default_height_scale(),
            base: BaseTexture::default(),
            psystems: Vec::new(),
        }
    }
}

// Deserialize: `tagged_enum!` (errors inside a variant keep their JSON path).
crate::validate::tagged_enum! { struct {
/// The base texture under the p-systems.
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BaseTexture {
    /// A colour gradient along `v`, with layers of colour blended through [`Field`] masks
    /// (blush, stripes, speckles, noise).
    Procedural {
        /// Colour keys along chart-local `v`, sorted by `at`. Default value: one mid-grey key.
        #[serde(default)]
        gradient: Vec<ColourKey>,
        /// Layers blended on top in order. Default value: none.
        #[serde(default)]
        layers: Vec<BaseLayer>,
        /// Perceptual roughness of the skin under the layers (glTF's `roughness`, `[0, 1]`:
        /// 0 a mirror, 1 chalk); layers with a `roughness` blend over it. Default value: 0.5.
        #[serde(default = "default_skin_roughness")]
        roughness: f32,
        /// The parts' own colours and gloss in their atlas regions (stalk wood, calyx green).
        /// Default value: a woody stalk and a green calyx (see [`PartPaints`]).
        #[serde(default)]
        parts: PartPaints,
        /// Body-local `v` (`[0, 1]`, root to tip) where spawned branches (growths, twin
        /// fruits, lobes, forks) join the body: a branch slot's texels take the gradient's and
        /// the masks' values there, so a branch wears the body's skin instead of the gradient
        /// from the root's colour that its own `v` would give; its surface patterns keep their
        /// size in mm, and streaks their spacing and strength from the body's radius at that
        /// `v` (the base texture's rules for branches). Default value: 0.5, the body's middle
        /// (Granny Smith sets 0.93 and the orange 0.2, where their branches join).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        branch_v: Option<f32>,
    },
    /// An embedded PNG in the species' atlas layout, resampled (nearest) to the texture size:
    /// since the cap charts that layout is measured per species (a band and two caps, see
    /// `crate::atlas`), so a PNG painted for the old single body rectangle no longer lines up;
    /// export a generated item's base albedo (`ripe generate`) to see the layout. Its alpha
    /// channel is not used: the albedo's alpha carries the smoothness (see [`super::base`]).
    Png {
        /// The PNG file, base64 (standard alphabet, padding optional).
        png_base64: String,
        /// Perceptual roughness of the whole skin, `[0, 1]`. Default value: 0.5.
        #[serde(default = "default_skin_roughness")]
        roughness: f32,
    },
}
} }

impl Default for BaseTexture {
    fn default() -> Self {
        BaseTexture::Procedural {
            gradient: Vec::new(),
            layers: Vec::new(),
            roughness: DEFAULT_ROUGHNESS,
            parts: PartPaints::default(),
            branch_v: None,
        }
    }
}

/// How a procedural base paints the parts' atlas regions ([`crate::stages::atlas::part_rect`]):
/// every stalk of an item shares the stalk region, every sepal the calyx region.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PartPaints {
    /// Stalks (apple and pear stalks, the banana's neck and blossom tip, pepper and tomato
    /// stalks, the carrot's leaf stubs). Default value: green at the base to woody brown, a dark
    /// cut tip, fibres, roughness 0.7.
    #[serde(default = "default_stalk_paint")]
    pub stalk: PartPaint,
    /// Sepals (tomato and pepper calyx, the dried sepals in an apple's eye). Default value: leaf
    /// green, darker at the tip, veins, roughness 0.55.
    #[serde(default = "default_calyx_paint")]
    pub calyx: PartPaint,
}

impl Default for PartPaints {
    fn default() -> Self {
        PartPaints {
            stalk: default_stalk_paint(),
            calyx: default_calyx_paint(),
        }
    }
}

/// The paint of one part kind: a gradient from the part's base (`at` 0, where it meets the
/// skin) to its tip (`at` 1), with fibres along it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PartPaint {
    /// Colour keys from base to tip, sorted by `at`; 1 to 64 keys.
    pub gradient: Vec<ColourKey>,
    /// Strength of the fibres (stalk) or veins (sepals): fine streaks along the part that
    /// lighten and darken the colour by up to half this, in `[0, 1]`. Default value: 0.
    #[serde(default)]
    pub fibres: f32,
    /// Relief of the fibres in mm, in `[−1, 1]` (ridges where they are light). Default value: 0.
    #[serde(default)]
    pub height_mm: f32,
    /// Perceptual roughness of the part, `[0, 1]`. Default value: 0.5.
    #[serde(default = "default_skin_roughness")]
    pub roughness: f32,
}

fn default_stalk_paint() -> PartPaint {
    PartPaint {
        gradient: vec![
            ColourKey {
                at: 0.0,
                rgb: [0.42, 0.45, 0.2],
            },
            ColourKey {
                at: 0.35,
                rgb: [0.4, 0.3, 0.15],
            },
            ColourKey {
                at: 0.9,
                rgb: [0.33, 0.22, 0.11],
            },
            ColourKey {
                at: 1.0,
                rgb: [0.2, 0.13, 0.07],
            },
        ],
        fibres: 0.3,
        height_mm: 0.03,
        roughness: 0.7,
    }
}

fn default_calyx_paint() -> PartPaint {
    PartPaint {
        gradient: vec![
            ColourKey {
                at: 0.0,
                rgb: [0.22, 0.38, 0.12],
            },
            ColourKey {
                at: 0.8,
                rgb: [0.26, 0.42, 0.14],
            },
            ColourKey {
                at: 1.0,
                rgb: [0.3, 0.33, 0.12],
            },
        ],
        fibres: 0.2,
        height_mm: 0.0,
        roughness: 0.55,
    }
}

impl PartPaint {
    fn validate(&self, v: &mut Validator) {
        v.field("gradient", |v| gradient(v, &self.gradient, 1));
        v.field("fibres", |v| unit(v, self.fibres));
        v.field("height_mm", |v| {
            v.in_range(
                f64::from(self.height_mm),
                -f64::from(MAX_RELIEF_MM),
                f64::from(MAX_RELIEF_MM),
            )
        });
        v.field("roughness", |v| unit(v, self.roughness));
    }
}

/// Checks colour keys: `min..=MAX_KEYS` of them, `at` in `[0, 1]` and sorted, colours in range.
fn gradient(v: &mut Validator, keys: &[ColourKey], min: usize) {
    if !v.length_in(keys.len(), min, MAX_KEYS) {
        return;
    }
    let mut last = 0.0f32;
    for (i, k) in keys.iter().enumerate() {
        v.index(i, |v| {
            v.field("at", |v| {
                unit(v, k.at);
                if k.at < last {
                    v.error("keys must be sorted by `at`");
                }
            });
            last = k.at;
            v.field("rgb", |v| rgb(v, &k.rgb));
        });
    }
}

/// A colour at a position of a gradient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ColourKey {
    /// Position in `[0, 1]` (chart-local `v` for the base gradient).
    pub at: f32,
    /// sRGB colour, each channel in `[0, 1]`.
    pub rgb: [f32; 3],
}

/// One colour layer of a procedural base texture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BaseLayer {
    /// sRGB colour, each channel in `[0, 1]`.
    pub rgb: [f32; 3],
    /// Opacity multiplied with the mask, in `[0, 1]`. Default value: 1.
    #[serde(default = "one")]
    pub opacity: f32,
    /// Where the layer shows (0 none, 1 full). Default value: everywhere.
    #[serde(default = "field_one")]
    pub mask: Field,
    /// Relief in mm added where the mask is 1 (times the mask elsewhere; the opacity does not
    /// scale it): + a bump (lenticel, ridge), − a pit (pore), in `[−1, 1]`. Default value: 0.
    #[serde(default)]
    pub height_mm: f32,
    /// Perceptual roughness blended over the skin's with the mask (not the opacity): dull
    /// lenticels, a matt scar, a waxy patch; `[0, 1]`. Default value: none (gloss unchanged).
    #[serde(default)]
    pub roughness: Option<f32>,
    /// A pattern painted on the surface in millimetres ([`SurfaceField`]), multiplying `mask`:
    /// lenticels, pores, streaks and rings keep their real size and shape wherever the chart
    /// stretches, and do not follow the chart's seams. Default value: none (the mask alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub surface: Option<SurfaceField>,
}

/// Largest length of a [`SurfaceField`] (a cell, a spacing, a width), in mm.
pub const MAX_SURFACE_MM: f32 = 1000.0;

// Deserialize: `tagged_enum!` (errors inside a variant keep their JSON path).
crate::validate::tagged_enum! { struct {
/// A scalar pattern on the skin in millimetres, values in `[0, 1]`, for base layers
/// ([`BaseLayer::surface`]). Each texel is placed on the surface of revolution recovered from
/// the metric ([`super::grid::Grid::pos`]): its angle `θ` around the body, its distance `z` in
/// mm along it from the chart's start (pole) and its radius `r` in mm, so a pattern has the same
/// size in mm everywhere and closes around the body. Keyed by `salt` only (every item of a
/// species shares its base texture).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SurfaceField {
    /// Fractal value noise over the surface (blush patches, mottling, fine relief), remapped by
    /// a smooth step from `low` to `high`.
    Noise {
        /// Cell of the first octave in mm, `(0, MAX_SURFACE_MM]`.
        cell_mm: f32,
        /// Octaves, each twice as fine and half as strong, 1 to 4. Default value: 2.
        #[serde(default = "two_octaves")]
        octaves: u32,
        /// Noise value mapped to 0, `[0, 1]`. Default value: 0.
        #[serde(default)]
        low: f32,
        /// Noise value mapped to 1, `[0, 1]`, > `low`. Default value: 1.
        #[serde(default = "one")]
        high: f32,
        /// Distinguishes surface fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Round dots scattered over the surface (lenticels, oil-gland pores, rootlet scars): balls
    /// on a jittered cubic lattice of `spacing_mm`, seen where the skin cuts them, with a soft
    /// edge over their outer third.
    Speckles {
        /// Lattice spacing in mm, `(0, MAX_SURFACE_MM]`.
        spacing_mm: f32,
        /// Share of lattice cells holding a dot, `[0, 1]`.
        density: f32,
        /// Mean dot radius in mm (each dot 0.7–1.3 times it), `(0, spacing_mm / 2]`.
        radius_mm: f32,
        /// Distinguishes surface fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Streaks running from pole to pole around the body (apple blush streaks): `count` of them
    /// around, each `width_mm` wide on average, its position, width and waviness jittered and
    /// its length broken by noise along `z`; they converge at the poles and fade there over
    /// `fade_mm` of radius.
    Streaks {
        /// Number of streaks around, 1 to the texture-size limit.
        count: u32,
        /// Mean width in mm, `(0, MAX_SURFACE_MM]`.
        width_mm: f32,
        /// How far a streak's centre, width and waviness vary, `[0, 1]`. Default value: 0.6.
        #[serde(default = "default_jitter")]
        jitter: f32,
        /// Share of each streak's length missing, `[0, 1)`. Default value: 0.3.
        #[serde(default = "default_breaks")]
        breaks: f32,
        /// Radius in mm below which the streaks fade to nothing at the poles,
        /// `[0, MAX_SURFACE_MM]` (0: no fade). Default value: 0.
        #[serde(default)]
        fade_mm: f32,
        /// Distinguishes surface fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Rings running around the body along its length (a carrot's annular rings), about
    /// `spacing_mm` apart, each `width_mm` wide on average, jittered and wavy, broken around
    /// by noise.
    Rings {
        /// Mean distance between rings in mm, `(0, MAX_SURFACE_MM]`.
        spacing_mm: f32,
        /// Mean width in mm, `(0, MAX_SURFACE_MM]`.
        width_mm: f32,
        /// How far a ring's position, width and waviness vary, `[0, 1]`. Default value: 0.6.
        #[serde(default = "default_jitter")]
        jitter: f32,
        /// Share of each ring's circumference missing, `[0, 1)`. Default value: 0.3.
        #[serde(default = "default_breaks")]
        breaks: f32,
        /// Distinguishes surface fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Ribs running from pole to pole at fixed turns around the body, where the shape has its
    /// angles or grooves (a banana's ridges, a pepper's grooves): `count` of them, centred at
    /// turns `(k + phase) / count`, each a smooth bump `width_mm` wide across at its fullest,
    /// its strength varying along its length between `1 − vary` and 1 by a 1D noise of
    /// `cell_mm` of its own (so no rib is one continuous line); they converge at the poles and
    /// fade there over `fade_mm` of radius.
    Ribs {
        /// Number of ribs around, 1 to the texture-size limit.
        count: u32,
        /// Turn of the first rib's centre as a fraction of a period, `[0, 1]`. Default value: 0.
        #[serde(default)]
        phase: f32,
        /// Width across in mm, `(0, MAX_SURFACE_MM]`.
        width_mm: f32,
        /// How much a rib's strength varies along its length, `[0, 1]` (0: the same
        /// everywhere). Default value: 0.
        #[serde(default)]
        vary: f32,
        /// Length in mm over which a rib's strength varies, `(0, MAX_SURFACE_MM]`. Default
        /// value: 20.
        #[serde(default = "default_rib_cell")]
        cell_mm: f32,
        /// Radius in mm below which the ribs fade to nothing at the poles,
        /// `[0, MAX_SURFACE_MM]` (0: no fade). Default value: 0.
        #[serde(default)]
        fade_mm: f32,
        /// Distinguishes surface fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// A cap around one pole, by the texel's radius from the body's axis in mm (its distance
    /// from the pole on a rounded end: a stem scar, tinted shoulders, russet around a stalk, a
    /// banana's tips): piecewise-linear `(radius_mm, value)` keys on the half of the body at
    /// `end` (local `v` below ½ for the root, from ½ for the tip), 0 on the other half.
    Pole {
        /// Which pole: `root` (local `v` = 0, where the skeleton starts) or `tip` (`v` = 1).
        end: PoleEnd,
        /// `(radius_mm, value)` keys, radii in `[0, MAX_SURFACE_MM]` ascending, values in
        /// `[0, 1]`; the first key's value holds nearer the axis, the last one's farther out.
        keys: Vec<[f32; 2]>,
    },
    /// The product of surface fields (a mask intersection).
    Product {
        /// The factors (at least one).
        of: Vec<SurfaceField>,
    },
    /// The maximum of surface fields (a mask union).
    Max {
        /// The operands (at least one).
        of: Vec<SurfaceField>,
    },
    /// `1 − field`.
    Invert {
        /// The field inverted.
        of: Box<SurfaceField>,
    },
}
} }

fn two_octaves() -> u32 {
    2
}

fn default_rib_cell() -> f32 {
    20.0
}

/// One end of the body: where a [`SurfaceField::Pole`] cap lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PoleEnd {
    /// The skeleton's start (local `v` = 0).
    Root,
    /// The skeleton's end (local `v` = 1).
    Tip,
}

impl SurfaceField {
    /// Checks the field's rules at the current path; `depth` is its nesting level.
    pub fn validate(&self, v: &mut Validator, limits: &Limits, depth: usize) {
        if depth > MAX_FIELD_DEPTH {
            v.error(format!("fields nest deeper than {MAX_FIELD_DEPTH}"));
            return;
        }
        let mm = |v: &mut Validator, x: f32| {
            if v.finite(f64::from(x)) && !(x > 0.0 && x <= MAX_SURFACE_MM) {
                v.error(format!("must be in (0, {MAX_SURFACE_MM}] mm (got {x})"));
            }
        };
        match self {
            SurfaceField::Noise {
                cell_mm,
                octaves,
                low,
                high,
                ..
            } => {
                v.field("cell_mm", |v| mm(v, *cell_mm));
                v.field("octaves", |v| v.count_in(u64::from(*octaves), 1, 4));
                v.field("low", |v| unit(v, *low));
                v.field("high", |v| {
                    unit(v, *high);
                    if high <= low {
                        v.error(format!("must be > low ({low}) (got {high})"));
                    }
                });
            }
            SurfaceField::Speckles {
                spacing_mm,
                density,
                radius_mm,
                ..
            } => {
                v.field("spacing_mm", |v| mm(v, *spacing_mm));
                v.field("density", |v| unit(v, *density));
                v.field("radius_mm", |v| {
                    if v.finite(f64::from(*radius_mm))
                        && !(*radius_mm > 0.0 && *radius_mm <= spacing_mm * 0.5)
                    {
                        v.error(format!(
                            "must be in (0, spacing_mm / 2 = {}] mm (got {radius_mm})",
                            spacing_mm * 0.5
                        ));
                    }
                });
            }
            SurfaceField::Streaks {
                count,
                width_mm,
                jitter,
                breaks,
                fade_mm,
                ..
            } => {
                v.field("count", |v| lattice(v, *count, limits));
                v.field("width_mm", |v| mm(v, *width_mm));
                v.field("jitter", |v| unit(v, *jitter));
                v.field("breaks", |v| v.in_range(f64::from(*breaks), 0.0, 0.999));
                v.field("fade_mm", |v| {
                    v.in_range(f64::from(*fade_mm), 0.0, f64::from(MAX_SURFACE_MM))
                });
            }
            SurfaceField::Rings {
                spacing_mm,
                width_mm,
                jitter,
                breaks,
                ..
            } => {
                v.field("spacing_mm", |v| mm(v, *spacing_mm));
                v.field("width_mm", |v| mm(v, *width_mm));
                v.field("jitter", |v| unit(v, *jitter));
                v.field("breaks", |v| v.in_range(f64::from(*breaks), 0.0, 0.999));
            }
            SurfaceField::Ribs {
                count,
                phase,
                width_mm,
                vary,
                cell_mm,
                fade_mm,
                ..
            } => {
                v.field("count", |v| lattice(v, *count, limits));
                v.field("phase", |v| unit(v, *phase));
                v.field("width_mm", |v| mm(v, *width_mm));
                v.field("vary", |v| unit(v, *vary));
                v.field("cell_mm", |v| mm(v, *cell_mm));
                v.field("fade_mm", |v| {
                    v.in_range(f64::from(*fade_mm), 0.0, f64::from(MAX_SURFACE_MM))
                });
            }
            SurfaceField::Pole { keys, .. } => v.field("keys", |v| {
                if !v.length_in(keys.len(), 1, MAX_KEYS) {
                    return;
                }
                let mut last = 0.0f32;
                for (i, k) in keys.iter().enumerate() {
                    v.index(i, |v| {
                        v.index(0, |v| {
                            v.in_range(f64::from(k[0]), 0.0, f64::from(MAX_SURFACE_MM))
                        });
                        v.index(1, |v| unit(v, k[1]));
                        if k[0] < last {
                            v.error("keys must be sorted by radius");
                        }
                        last = k[0];
                    });
                }
            }),
            SurfaceField::Product { of } | SurfaceField::Max { of } => v.field("of", |v| {
                if !v.length_in(of.len(), 1, MAX_KEYS) {
                    return;
                }
                for (i, f) in of.iter().enumerate() {
                    v.index(i, |v| f.validate(v, limits, depth + 1));
                }
            }),
            SurfaceField::Invert { of } => v.field("of", |v| of.validate(v, limits, depth + 1)),
        }
    }
}

// Deserialize: `tagged_enum!` (errors inside a variant keep their JSON path).
crate::validate::tagged_enum! { struct {
/// A scalar function of chart-local `(u, v)` with values in `[0, 1]`: a mask, a probability map
/// or a base-texture layer. Noise in p-system maps is seeded by the item's seed (every item
/// differs); noise in the base texture only by `salt` (the species' look).
#[derive(Debug, Clone, PartialEq, Serialize, schemars::JsonSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Field {
    /// The same value everywhere.
    Constant {
        /// Value in `[0, 1]`.
        value: f32,
    },
    /// 1 inside a `u × v` box, 0 outside, with a soft edge.
    Region {
        /// `[from, to]` in `u`; `from > to` wraps across the seam. Default value: `[0, 1]`.
        #[serde(default = "full_range")]
        u: [f32; 2],
        /// `[from, to]` in `v` (`from ≤ to`). Default value: `[0, 1]`.
        #[serde(default = "full_range")]
        v: [f32; 2],
        /// Width of the soft edge in chart units, `[0, 0.5]`. Default value: 0.
        #[serde(default)]
        feather: f32,
    },
    /// Bands running along `v`, evenly spaced around `u` (banana ridges, melon stripes).
    Bands {
        /// Number of bands around, 1 to the texture-size limit.
        count: u32,
        /// Lit fraction of each period, `[0, 1]`.
        width: f32,
        /// Offset of the first band's centre in `u`, `[0, 1]`. Default value: 0.
        #[serde(default)]
        phase: f32,
        /// Soft edge as a fraction of a period, `[0, 0.5]`. Default value: 0.
        #[serde(default)]
        feather: f32,
    },
    /// Piecewise-linear values along one axis.
    Gradient {
        /// `u` or `v`.
        axis: Axis,
        /// `(position, value)` keys, positions in `[0, 1]` ascending, values in `[0, 1]`.
        keys: Vec<[f32; 2]>,
    },
    /// Fractal value noise, periodic around `u`, remapped by a smooth step from `low` to `high`.
    Noise {
        /// Lattice cells around `u` for the first octave, 1 to the texture-size limit.
        cells_u: u32,
        /// Lattice cells along `v` for the first octave, 1 to the texture-size limit.
        cells_v: u32,
        /// Octaves, each twice as fine and half as strong, 1 to 8. Default value: 3.
        #[serde(default = "default_octaves")]
        octaves: u32,
        /// Noise value mapped to 0, `[0, 1]`. Default value: 0.
        #[serde(default)]
        low: f32,
        /// Noise value mapped to 1, `[0, 1]`, > `low`. Default value: 1.
        #[serde(default = "one")]
        high: f32,
        /// Distinguishes noise fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Round dots scattered on a jittered lattice (lenticels, speckles).
    Speckles {
        /// Lattice cells around `u`, 1 to the texture-size limit.
        cells_u: u32,
        /// Lattice cells along `v`, 1 to the texture-size limit.
        cells_v: u32,
        /// Probability that a cell holds a dot, `[0, 1]`.
        density: f32,
        /// Dot radius as a fraction of a cell, `(0, 0.5]`.
        radius: f32,
        /// Distinguishes speckle fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// Streaks running along `v` around `u` (apple blush streaks): each streak's position,
    /// width and waviness jittered, broken along its length by noise, so no two are alike.
    Streaks {
        /// Number of streaks around, 1 to the texture-size limit.
        count: u32,
        /// Mean lit fraction of each streak's share of `u`, `(0, 1]`.
        width: f32,
        /// How far a streak's centre, width and waviness vary, `[0, 1]`. Default value: 0.6.
        #[serde(default = "default_jitter")]
        jitter: f32,
        /// Share of each streak's length missing (broken by noise along `v`), `[0, 1)`.
        /// Default value: 0.3.
        #[serde(default = "default_breaks")]
        breaks: f32,
        /// Distinguishes streak fields of one preset. Default value: 0.
        #[serde(default)]
        salt: u32,
    },
    /// One channel of an embedded PNG over the chart, sampled nearest.
    Image {
        /// The PNG file, base64 (standard alphabet, padding optional).
        png_base64: String,
        /// Channel 0–3 (R, G, B, A). Default value: 0.
        #[serde(default)]
        channel: u8,
    },
    /// The product of fields (a mask intersection).
    Product {
        /// The factors (at least one).
        of: Vec<Field>,
    },
    /// The maximum of fields (a mask union).
    Max {
        /// The operands (at least one).
        of: Vec<Field>,
    },
    /// `1 − field`.
    Invert {
        /// The field inverted.
        of: Box<Field>,
    },
}
} }

/// A texture axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    /// Around the cross-section.
    U,
    /// Along the skeleton.
    V,
}

/// One p-system: a visual characteristic (dot, stripe, decay, blotch, bruise).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PSystemSpec {
    /// Unique name (`dot`, `decay`, `bruise`).
    pub name: String,
    /// When the p-system starts emitting and spreading, in days. Default value: the manager's
    /// start.
    #[serde(default)]
    pub start_days: Option<f32>,
    /// When it stops emitting and spreading, in days (covered texels keep maturing and
    /// transitioning). Default value: the manager's end.
    #[serde(default)]
    pub end_days: Option<f32>,
    /// Particles placed at the start (by the emission mask × probability map, per unit area).
    /// Default value: 0.
    #[serde(default)]
    pub initial_particles: u32,
    /// How new particles appear.
    #[serde(default)]
    pub emission: EmissionSpec,
    /// How particles cover nearby texels.
    #[serde(default)]
    pub propagation: PropagationSpec,
    /// Colour and height of a covered texel over the time since it was covered.
    #[serde(default)]
    pub maturation: MaturationSpec,
    /// Passing to another p-system after a while. Default value: none.
    #[serde(default)]
    pub transition: Option<TransitionSpec>,
    /// Ages a part's atlas region instead of the skin (a stalk drying, sepals wilting): every
    /// texel of the region is covered at its own onset ([`PartAgeing`]) and matures by
    /// `maturation` like a lesion's, in the same layers, bakes and sessions as the skin's
    /// p-systems. Such a p-system takes no particles (`initial_particles` and
    /// `emission.spontaneous_per_day` must be 0) and cannot be seeded at run time.
    /// Default value: none (the p-system ages the skin).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub part: Option<PartAgeing>,
}

/// Longest `spread_days` or `jitter_days` of a [`PartAgeing`].
pub const MAX_PART_DAYS: f32 = 1000.0;

/// How a part p-system's texels start ([`PSystemSpec::part`]): texel at part-local `(u, v)`
/// (`v` 0 at the part's base, 1 at its tip) starts at the p-system's start plus
/// `spread_days × d + jitter_days × n(u, v)`, where `d` is its distance from the `from` end
/// (`1 − v` from the tip, `v` from the base) and `n` a value noise in `[0, 1]` with 24 cells
/// around the part and 3 along it, seeded by the item (so the change runs along the fibres,
/// unevenly, and differs between items).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PartAgeing {
    /// The region aged: `stalk` (every stalk of the item) or `calyx` (every sepal).
    pub region: PartRegion,
    /// The end the change starts from: `tip` (a cut stalk dries from its cut, sepals from their
    /// tips) or `base`. Default value: `tip`.
    #[serde(default)]
    pub from: PartEnd,
    /// Days from the onset at the `from` end to the onset at the other end, in
    /// `[0, 1000]` ([`MAX_PART_DAYS`]). Default value: 0 (the whole region at once).
    #[serde(default)]
    pub spread_days: f32,
    /// Most days by which the fibre noise delays a texel's onset, in `[0, 1000]` ([`MAX_PART_DAYS`]).
    /// Default value: 0.
    #[serde(default)]
    pub jitter_days: f32,
}

/// A part region of the atlas ([`crate::stages::atlas::part_rect`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PartRegion {
    /// The stalks' region.
    Stalk,
    /// The sepals' region.
    Calyx,
}

impl PartRegion {
    /// The part kind whose atlas region this is.
    pub fn kind(self) -> crate::PartKind {
        match self {
            PartRegion::Stalk => crate::PartKind::Stalk,
            PartRegion::Calyx => crate::PartKind::Calyx,
        }
    }
}

/// Which end of a part a [`PartAgeing`] starts from.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum PartEnd {
    /// The tip (part-local `v = 1`).
    #[default]
    Tip,
    /// The base, where the part meets the skin (`v = 0`).
    Base,
}

/// Emission: the paper's emission rate, distance and probability map, plus a mask.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EmissionSpec {
    /// New particles per day appearing anywhere the mask allows, in `[0, 10000]`. Default value: 0.
    #[serde(default)]
    pub spontaneous_per_day: f32,
    /// New particles per day emitted by each existing particle (≥ 0). Default value: 0.
    #[serde(default)]
    pub rate_per_day: f32,
    /// Farthest a particle lands from its parent, in mm on the surface (≥ 0). Default value: 0.
    #[serde(default)]
    pub distance_mm: f32,
    /// Probability that a particle landing on a texel is kept. Default value: 1 everywhere.
    #[serde(default = "field_one")]
    pub probability: Field,
    /// Where particles may appear (0 never). Default value: everywhere.
    #[serde(default = "field_one")]
    pub mask: Field,
}

impl Default for EmissionSpec {
    fn default() -> Self {
        EmissionSpec {
            spontaneous_per_day: 0.0,
            rate_per_day: 0.0,
            distance_mm: 0.0,
            probability: field_one(),
            mask: field_one(),
        }
    }
}

/// Propagation: the paper's propagation rate, distance and probability map, plus a mask.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PropagationSpec {
    /// Speed of the covered region's front, in mm of surface per day (≥ 0; 0: particles cover
    /// only their own texel). Default value: 0.
    #[serde(default)]
    pub rate_mm_per_day: f32,
    /// Farthest a particle covers from where it started, in mm along the surface (≥ 0); the
    /// roughness slow-down counts as distance, so a stopped spot keeps its lobed outline.
    /// Default value: 0.
    #[serde(default)]
    pub distance_mm: f32,
    /// Local speed factor in `[0, 1]`: a texel entered with probability p per try takes 1/p as
    /// long to cover; 0 never. Default value: 1 everywhere.
    #[serde(default = "field_one")]
    pub probability: Field,
    /// Where particles may spread (0 never). Default value: everywhere.
    #[serde(default = "field_one")]
    pub mask: Field,
    /// Slow-down of the front by smooth noise over the surface (cells of half `distance_mm`,
    /// held to 0.4–8 mm), in `[0, 0.95]`: lobed, irregular outlines. Default value: 0.5.
    #[serde(default = "default_roughness")]
    pub roughness: f32,
}

impl Default for PropagationSpec {
    fn default() -> Self {
        PropagationSpec {
            rate_mm_per_day: 0.0,
            distance_mm: 0.0,
            probability: field_one(),
            mask: field_one(),
            roughness: default_roughness(),
        }
    }
}

/// Maturation: a ramp of keys over the age of a covered texel (days since it was covered).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema, Default)]
#[serde(deny_unknown_fields)]
pub struct MaturationSpec {
    /// Keys sorted by `age_days`; before the first and after the last the end keys hold.
    /// Default value: none (the p-system is invisible).
    #[serde(default)]
    pub keys: Vec<MaturationKey>,
    /// Perceptual roughness of a covered texel (`[0, 1]`), blended over the skin's with the
    /// ramp's opacity times the coverage, as the colour: a rotting spot dulls (0.8–0.9), a
    /// sugar spot barely. Default value: none (the layer leaves the gloss as it is).
    #[serde(default)]
    pub roughness: Option<f32>,
}

/// The look of a covered texel at one age.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MaturationKey {
    /// Days since the texel was covered (≥ 0).
    pub age_days: f32,
    /// sRGB colour and opacity over the layers below, each in `[0, 1]`.
    pub rgba: [f32; 4],
    /// Displacement along the normal in mm (negative: a pit), blended with the opacity.
    /// Default value: 0.
    #[serde(default)]
    pub height_mm: f32,
}

/// A transition: covered texels pass to another p-system, which takes them over.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TransitionSpec {
    /// Name of the p-system taking over (not this one; no cycles).
    pub to: String,
    /// Days after a texel was covered when it passes over (> 0).
    pub after_days: f32,
    /// Probability, per particle, that its texels pass over at all, `[0, 1]`. Default value: 1.
    #[serde(default = "one")]
    pub probability: f32,
}

impl AgeingSpec {
    /// Checks every rule, recording broken ones at their paths.
    pub fn validate(&self, v: &mut Validator, limits: &Limits) {
        v.field("start_days", |v| {
            v.finite(f64::from(self.start_days));
        });
        v.field("end_days", |v| {
            if v.finite(f64::from(self.end_days)) && self.end_days < self.start_days {
                v.error(format!(
                    "must be >= start_days ({}) (got {})",
                    self.start_days, self.end_days
                ));
            }
        });
        v.field("time_step_days", |v| {
            v.positive(f64::from(self.time_step_days));
            let steps = f64::from(self.end_days - self.start_days) / f64::from(self.time_step_days);
            if self.time_step_days > 0.0 && steps.is_finite() && steps > MAX_STEPS as f64 {
                v.error(format!(
                    "gives {steps:.0} steps from start_days to end_days; at most {MAX_STEPS}"
                ));
            }
        });
        v.field("height_scale_mm", |v| {
            v.positive(f64::from(self.height_scale_mm))
        });
        v.field("base", |v| self.base.validate(v, limits));
        v.field("psystems", |v| {
            if !v.length_in(self.psystems.len(), 0, MAX_PSYSTEMS) {
                return;
            }
            let mut names: BTreeMap<&str, usize> = BTreeMap::new();
            for (i, p) in self.psystems.iter().enumerate() {
                v.index(i, |v| {
                    p.validate(v, limits, self);
                    if names.insert(p.name.as_str(), i).is_some() {
                        v.field("name", |v| {
                            v.error(format!("duplicate p-system name `{}`", p.name))
                        });
                    }
                });
            }
            // Transition cycles (each p-system has at most one outgoing edge).
            for (i, _) in self.psystems.iter().enumerate() {
                let mut seen = vec![false; self.psystems.len()];
                let mut cur = i;
                loop {
                    seen[cur] = true;
                    let Some(next) = self.psystems[cur]
                        .transition
                        .as_ref()
                        .and_then(|t| names.get(t.to.as_str()).copied())
                    else {
                        break;
                    };
                    if next == i {
                        v.index(i, |v| {
                            v.field("transition", |v| {
                                v.field("to", |v| {
                                    v.error(format!(
                                        "transitions from `{}` form a cycle",
                                        self.psystems[i].name
                                    ))
                                })
                            })
                        });
                        break;
                    }
                    if seen[next] {
                        break;
                    }
                    cur = next;
                }
            }
        });
    }

    /// Index of the p-system called `name`.
    pub fn psystem_index(&self, name: &str) -> Option<usize> {
        self.psystems.iter().position(|p| p.name == name)
    }
}

fn unit(v: &mut Validator, x: f32) {
    v.in_range(f64::from(x), 0.0, 1.0);
}

fn rgb(v: &mut Validator, c: &[f32]) {
    for (i, &x) in c.iter().enumerate() {
        v.index(i, |v| unit(v, x));
    }
}

fn lattice(v: &mut Validator, n: u32, limits: &Limits) {
    v.count_in(u64::from(n), 1, u64::from(limits.max_texture_size));
}

impl BaseTexture {
    fn validate(&self, v: &mut Validator, limits: &Limits) {
        match self {
            BaseTexture::Procedural {
                gradient: keys,
                layers,
                roughness,
                parts,
                branch_v,
            } => {
                v.field("roughness", |v| unit(v, *roughness));
                if let Some(b) = branch_v {
                    v.field("branch_v", |v| unit(v, *b));
                }
                v.field("gradient", |v| gradient(v, keys, 0));
                v.field("parts", |v| {
                    v.field("stalk", |v| parts.stalk.validate(v));
                    v.field("calyx", |v| parts.calyx.validate(v));
                });
                v.field("layers", |v| {
                    if !v.length_in(layers.len(), 0, MAX_KEYS) {
                        return;
                    }
                    for (i, l) in layers.iter().enumerate() {
                        v.index(i, |v| {
                            v.field("rgb", |v| rgb(v, &l.rgb));
                            v.field("opacity", |v| unit(v, l.opacity));
                            v.field("mask", |v| l.mask.validate(v, limits, 0));
                            v.field("height_mm", |v| {
                                v.in_range(
                                    f64::from(l.height_mm),
                                    -f64::from(MAX_RELIEF_MM),
                                    f64::from(MAX_RELIEF_MM),
                                )
                            });
                            if let Some(r) = l.roughness {
                                v.field("roughness", |v| unit(v, r));
                            }
                            if let Some(f) = &l.surface {
                                v.field("surface", |v| f.validate(v, limits, 0));
                            }
                        });
                    }
                });
            }
            BaseTexture::Png {
                png_base64,
                roughness,
            } => {
                v.field("roughness", |v| unit(v, *roughness));
                v.field("png_base64", |v| {
                    if let Err(e) = super::embedded::decode_png(png_base64, limits) {
                        v.error(e);
                    }
                });
            }
        }
    }
}

impl Field {
    /// Checks the field's rules at the current path; `depth` is its nesting level.
    pub fn validate(&self, v: &mut Validator, limits: &Limits, depth: usize) {
        if depth > MAX_FIELD_DEPTH {
            v.error(format!("fields nest deeper than {MAX_FIELD_DEPTH}"));
            return;
        }
        match self {
            Field::Constant { value } => v.field("value", |v| unit(v, *value)),
            Field::Region { u, v: vr, feather } => {
                v.field("u", |v| rgb(v, u));
                v.field("v", |v| {
                    rgb(v, vr);
                    if vr[0] > vr[1] {
                        v.error("from must be <= to");
                    }
                });
                v.field("feather", |v| v.in_range(f64::from(*feather), 0.0, 0.5));
            }
            Field::Bands {
                count,
                width,
                phase,
                feather,
            } => {
                v.field("count", |v| lattice(v, *count, limits));
                v.field("width", |v| unit(v, *width));
                v.field("phase", |v| unit(v, *phase));
                v.field("feather", |v| v.in_range(f64::from(*feather), 0.0, 0.5));
            }
            Field::Gradient { keys, .. } => v.field("keys", |v| {
                if !v.length_in(keys.len(), 1, MAX_KEYS) {
                    return;
                }
                let mut last = 0.0f32;
                for (i, k) in keys.iter().enumerate() {
                    v.index(i, |v| {
                        rgb(v, k);
                        if k[0] < last {
                            v.error("keys must be sorted by position");
                        }
                        last = k[0];
                    });
                }
            }),
            Field::Noise {
                cells_u,
                cells_v,
                octaves,
                low,
                high,
                ..
            } => {
                v.field("cells_u", |v| lattice(v, *cells_u, limits));
                v.field("cells_v", |v| lattice(v, *cells_v, limits));
                v.field("octaves", |v| v.count_in(u64::from(*octaves), 1, 8));
                v.field("low", |v| unit(v, *low));
                v.field("high", |v| {
                    unit(v, *high);
                    if high <= low {
                        v.error(format!("must be > low ({low})"));
                    }
                });
            }
            Field::Speckles {
                cells_u,
                cells_v,
                density,
                radius,
                ..
            } => {
                v.field("cells_u", |v| lattice(v, *cells_u, limits));
                v.field("cells_v", |v| lattice(v, *cells_v, limits));
                v.field("density", |v| unit(v, *density));
                v.field("radius", |v| {
                    if v.finite(f64::from(*radius)) && !(*radius > 0.0 && *radius <= 0.5) {
                        v.error(format!("must be in (0, 0.5] (got {radius})"));
                    }
                });
            }
            Field::Streaks {
                count,
                width,
                jitter,
                breaks,
                ..
            } => {
                v.field("count", |v| lattice(v, *count, limits));
                v.field("width", |v| {
                    if v.finite(f64::from(*width)) && !(*width > 0.0 && *width <= 1.0) {
                        v.error(format!("must be in (0, 1] (got {width})"));
                    }
                });
                v.field("jitter", |v| unit(v, *jitter));
                v.field("breaks", |v| {
                    if v.finite(f64::from(*breaks)) && !(*breaks >= 0.0 && *breaks < 1.0) {
                        v.error(format!("must be in [0, 1) (got {breaks})"));
                    }
                });
            }
            Field::Image {
                png_base64,
                channel,
            } => {
                v.field("png_base64", |v| {
                    if let Err(e) = super::embedded::decode_png(png_base64, limits) {
                        v.error(e);
                    }
                });
                v.field("channel", |v| v.count_in(u64::from(*channel), 0, 3));
            }
            Field::Product { of } | Field::Max { of } => v.field("of", |v| {
                if !v.length_in(of.len(), 1, MAX_KEYS) {
                    return;
                }
                for (i, f) in of.iter().enumerate() {
                    v.index(i, |v| f.validate(v, limits, depth + 1));
                }
            }),
            Field::Invert { of } => v.field("of", |v| of.validate(v, limits, depth + 1)),
        }
    }
}

impl PSystemSpec {
    fn validate(&self, v: &mut Validator, limits: &Limits, spec: &AgeingSpec) {
        v.field("name", |v| {
            let ok = !self.name.is_empty()
                && self.name.len() <= 64
                && self
                    .name
                    .bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
            if !ok {
                v.error("must be 1-64 characters of a-z, A-Z, 0-9, _ and -");
            }
        });
        if let Some(s) = self.start_days {
            v.field("start_days", |v| {
                v.finite(f64::from(s));
            });
        }
        if let Some(e) = self.end_days {
            v.field("end_days", |v| {
                let s = self.start_days.unwrap_or(spec.start_days);
                if v.finite(f64::from(e)) && e < s {
                    v.error(format!("must be >= the p-system's start ({s}) (got {e})"));
                }
            });
        }
        v.field("initial_particles", |v| {
            v.count_in(
                u64::from(self.initial_particles),
                0,
                u64::from(MAX_INITIAL_PARTICLES),
            )
        });
        v.field("emission", |v| {
            let e = &self.emission;
            v.field("spontaneous_per_day", |v| {
                v.in_range(
                    f64::from(e.spontaneous_per_day),
                    0.0,
                    MAX_SPONTANEOUS_PER_DAY,
                )
            });
            v.field("rate_per_day", |v| {
                v.non_negative(f64::from(e.rate_per_day))
            });
            v.field("distance_mm", |v| v.non_negative(f64::from(e.distance_mm)));
            v.field("probability", |v| e.probability.validate(v, limits, 0));
            v.field("mask", |v| e.mask.validate(v, limits, 0));
        });
        v.field("propagation", |v| {
            let p = &self.propagation;
            v.field("rate_mm_per_day", |v| {
                v.non_negative(f64::from(p.rate_mm_per_day))
            });
            v.field("distance_mm", |v| v.non_negative(f64::from(p.distance_mm)));
            v.field("probability", |v| p.probability.validate(v, limits, 0));
            v.field("mask", |v| p.mask.validate(v, limits, 0));
            v.field("roughness", |v| {
                v.in_range(f64::from(p.roughness), 0.0, 0.95)
            });
        });
        v.field("maturation", |v| {
            v.field("keys", |v| {
                let keys = &self.maturation.keys;
                if !v.length_in(keys.len(), 0, MAX_KEYS) {
                    return;
                }
                let mut last = 0.0f32;
                for (i, k) in keys.iter().enumerate() {
                    v.index(i, |v| {
                        v.field("age_days", |v| {
                            v.non_negative(f64::from(k.age_days));
                            if k.age_days < last {
                                v.error("keys must be sorted by age_days");
                            }
                            last = k.age_days;
                        });
                        v.field("rgba", |v| rgb(v, &k.rgba));
                        v.field("height_mm", |v| {
                            if v.finite(f64::from(k.height_mm))
                                && k.height_mm.abs() > spec.height_scale_mm
                            {
                                v.error(format!(
                                    "must be within ±height_scale_mm ({}) (got {})",
                                    spec.height_scale_mm, k.height_mm
                                ));
                            }
                        });
                    });
                }
            });
            if let Some(r) = self.maturation.roughness {
                v.field("roughness", |v| unit(v, r));
            }
        });
        if let Some(part) = &self.part {
            v.field("part", |v| {
                for (name, x) in [
                    ("spread_days", part.spread_days),
                    ("jitter_days", part.jitter_days),
                ] {
                    v.field(name, |v| {
                        v.in_range(f64::from(x), 0.0, f64::from(MAX_PART_DAYS))
                    });
                }
            });
            if self.initial_particles != 0 {
                v.field("initial_particles", |v| {
                    v.error("must be 0 for a part p-system (its texels start by `part`)")
                });
            }
            if self.emission.spontaneous_per_day != 0.0 {
                v.field("emission", |v| {
                    v.field("spontaneous_per_day", |v| {
                        v.error("must be 0 for a part p-system (its texels start by `part`)")
                    })
                });
            }
        }
        if let Some(t) = &self.transition {
            v.field("transition", |v| {
                v.field("to", |v| {
                    if t.to == self.name {
                        v.error("a p-system cannot pass to itself");
                    } else if spec.psystem_index(&t.to).is_none() {
                        let known: Vec<&str> =
                            spec.psystems.iter().map(|p| p.name.as_str()).collect();
                        v.error(format!(
                            "unknown p-system `{}` (known: {})",
                            t.to,
                            known.join(", ")
                        ));
                    }
                });
                v.field("after_days", |v| v.positive(f64::from(t.after_days)));
                v.field("probability", |v| unit(v, t.probability));
            });
        }
    }
}
