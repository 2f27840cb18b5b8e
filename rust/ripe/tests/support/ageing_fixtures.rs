//! Shared by the ageing tests and benchmarks (`#[path]`-included; not a test target itself, so
//! its checks live once, in `tests/ageing_fixtures.rs`).
//!
//! Frozen ageing specs for structural tests and the benchmark (banana, Granny Smith, orange as
//! they shipped on 2026-12-15), the shipped presets' own sections ([`all`]); plus helpers the ageing tests and the benchmark share. Time axis in days.
#![allow(dead_code)]

use ripe::stages::ageing::AgeingSpec;
use ripe::stages::atlas::SurfaceMetric;
use ripe::stages::validate::Validator;

/// A bruise every species carries, inactive until `Manager::seed_particles` starts it: spreads
/// 1.5 mm/day up to 8 mm, browning and sinking over two days.
pub const BRUISE: &str = r#"{
  "name": "bruise",
  "propagation": { "rate_mm_per_day": 1.5, "distance_mm": 8, "roughness": 0.4 },
  "maturation": { "keys": [
    { "age_days": 0, "rgba": [0.45, 0.32, 0.18, 0.25], "height_mm": 0 },
    { "age_days": 0.5, "rgba": [0.38, 0.25, 0.14, 0.55], "height_mm": -0.2 },
    { "age_days": 2, "rgba": [0.25, 0.16, 0.09, 0.8], "height_mm": -0.5 }
  ] }
}"#;

/// Banana ripening (paper Fig. 5, 13, 14): stripes along the five ridges, dots appearing from
/// day 2 (a third of them maturing into decay after 3 days), decay regions from day 5.
pub const BANANA: &str = r#"{
  "start_days": 0, "end_days": 10, "time_step_days": 0.05, "height_scale_mm": 1.5,
  "base": { "kind": "procedural",
    "gradient": [
      { "at": 0.0, "rgb": [0.42, 0.55, 0.16] }, { "at": 0.08, "rgb": [0.78, 0.76, 0.2] },
      { "at": 0.5, "rgb": [0.95, 0.83, 0.25] }, { "at": 0.93, "rgb": [0.9, 0.78, 0.22] },
      { "at": 1.0, "rgb": [0.3, 0.24, 0.12] } ],
    "layers": [
      { "rgb": [0.8, 0.68, 0.18], "opacity": 0.5,
        "mask": { "kind": "bands", "count": 5, "width": 0.06, "feather": 0.04 } },
      { "rgb": [0.85, 0.8, 0.3], "opacity": 0.4,
        "mask": { "kind": "noise", "cells_u": 6, "cells_v": 10, "low": 0.5, "high": 0.9, "salt": 1 } } ] },
  "psystems": [
    { "name": "stripe", "start_days": 3, "end_days": 9,
      "emission": { "spontaneous_per_day": 40,
        "mask": { "kind": "product", "of": [
          { "kind": "bands", "count": 5, "width": 0.05 },
          { "kind": "region", "v": [0.1, 0.9] } ] } },
      "propagation": { "rate_mm_per_day": 6, "distance_mm": 10, "roughness": 0.6,
        "mask": { "kind": "bands", "count": 5, "width": 0.06 } },
      "maturation": { "keys": [
        { "age_days": 0, "rgba": [0.4, 0.3, 0.12, 0.0] },
        { "age_days": 1.5, "rgba": [0.3, 0.22, 0.1, 0.7] } ] } },
    { "name": "dot", "start_days": 2, "end_days": 9.5, "initial_particles": 20,
      "emission": { "spontaneous_per_day": 350, "rate_per_day": 0.05, "distance_mm": 6,
        "probability": { "kind": "noise", "cells_u": 4, "cells_v": 6, "low": 0.2, "high": 0.8, "salt": 2 },
        "mask": { "kind": "region", "v": [0.04, 0.96] } },
      "propagation": { "rate_mm_per_day": 0.5, "distance_mm": 0.9, "roughness": 0.5 },
      "maturation": { "keys": [
        { "age_days": 0, "rgba": [0.45, 0.32, 0.12, 0.0] },
        { "age_days": 0.6, "rgba": [0.3, 0.2, 0.08, 0.85] },
        { "age_days": 2.5, "rgba": [0.14, 0.09, 0.05, 1.0], "height_mm": -0.05 } ] },
      "transition": { "to": "decay", "after_days": 3, "probability": 0.35 } },
    { "name": "decay", "start_days": 5,
      "emission": { "spontaneous_per_day": 3,
        "mask": { "kind": "max", "of": [
          { "kind": "noise", "cells_u": 3, "cells_v": 4, "low": 0.55, "high": 0.75, "salt": 3 },
          { "kind": "region", "v": [0.9, 1.0] } ] } },
      "propagation": { "rate_mm_per_day": 2.5, "distance_mm": 22, "roughness": 0.7,
        "probability": { "kind": "noise", "cells_u": 8, "cells_v": 12, "low": 0.1, "high": 0.9, "salt": 4 } },
      "maturation": { "keys": [
        { "age_days": 0, "rgba": [0.16, 0.1, 0.05, 0.85], "height_mm": -0.05 },
        { "age_days": 1, "rgba": [0.2, 0.13, 0.07, 0.8], "height_mm": -0.15 },
        { "age_days": 3, "rgba": [0.1, 0.07, 0.04, 0.97], "height_mm": -0.4 } ] } },
    BRUISE
  ]
}"#;

/// Granny Smith with lenticel blotch pit (paper Fig. 15): P1 emits and spreads small blotches
/// from day 6; after 4 days its texels mature into P2, which neither emits nor spreads but
/// darkens from light to dark brown and sinks.
pub const GRANNY_SMITH: &str = r#"{
  "start_days": 0, "end_days": 40, "time_step_days": 0.1, "height_scale_mm": 2,
  "base": { "kind": "procedural",
    "gradient": [
      { "at": 0.0, "rgb": [0.45, 0.62, 0.22] }, { "at": 0.15, "rgb": [0.55, 0.74, 0.3] },
      { "at": 0.85, "rgb": [0.56, 0.75, 0.31] }, { "at": 1.0, "rgb": [0.42, 0.58, 0.2] } ],
    "layers": [
      { "rgb": [0.66, 0.78, 0.36], "opacity": 0.5,
        "mask": { "kind": "noise", "cells_u": 5, "cells_v": 4, "low": 0.45, "high": 0.85, "salt": 1 } },
      { "rgb": [0.85, 0.88, 0.65], "opacity": 0.8,
        "mask": { "kind": "speckles", "cells_u": 90, "cells_v": 70, "density": 0.35, "radius": 0.12, "salt": 2 } } ] },
  "psystems": [
    { "name": "blotch", "start_days": 6, "end_days": 36, "initial_particles": 2,
      "emission": { "spontaneous_per_day": 0.8, "rate_per_day": 0.08, "distance_mm": 18,
        "mask": { "kind": "region", "v": [0.1, 0.9], "feather": 0.05 } },
      "propagation": { "rate_mm_per_day": 0.8, "distance_mm": 2.5, "roughness": 0.5 },
      "maturation": { "keys": [
        { "age_days": 0, "rgba": [0.62, 0.5, 0.28, 0.0] },
        { "age_days": 2, "rgba": [0.6, 0.45, 0.25, 0.85], "height_mm": -0.2 } ] },
      "transition": { "to": "pit", "after_days": 4 } },
    { "name": "pit",
      "maturation": { "keys": [
        { "age_days": 0, "rgba": [0.6, 0.45, 0.25, 0.85], "height_mm": -0.2 },
        { "age_days": 6, "rgba": [0.26, 0.16, 0.08, 1.0], "height_mm": -0.6 } ] } },
    BRUISE
  ]
}"#;

/// Orange: plain ripening colour shift, green to orange spreading from the blossom end.
pub const ORANGE: &str = r#"{
  "start_days": 0, "end_days": 30, "time_step_days": 0.1,
  "base": { "kind": "procedural",
    "gradient": [ { "at": 0.0, "rgb": [0.35, 0.5, 0.12] }, { "at": 1.0, "rgb": [0.45, 0.58, 0.15] } ],
    "layers": [ { "rgb": [0.5, 0.62, 0.2], "opacity": 0.6,
      "mask": { "kind": "speckles", "cells_u": 160, "cells_v": 120, "density": 0.6, "radius": 0.3, "salt": 1 } } ] },
  "psystems": [
    { "name": "ripening", "initial_particles": 4,
      "emission": { "mask": { "kind": "region", "v": [0.8, 1.0] } },
      "propagation": { "rate_mm_per_day": 8, "distance_mm": 400, "roughness": 0.3 },
      "maturation": { "keys": [ { "age_days": 0, "rgba": [0.6, 0.55, 0.1, 0.3] },
                                { "age_days": 5, "rgba": [0.93, 0.55, 0.1, 1.0] } ] } },
    BRUISE
  ]
}"#;

/// `(species id, ageing JSON)` for every shipped preset, read from the preset itself (the
/// constants above are frozen test data for the structural tests and the benchmark).
pub fn all() -> Vec<(&'static str, String)> {
    ripe::presets::ids()
        .map(|id| {
            let sp = ripe::presets::builtin(id).expect("shipped preset loads");
            (
                id,
                serde_json::to_string(&sp.ageing).expect("ageing serialises"),
            )
        })
        .collect()
}

/// Substitutes the shared `BRUISE` p-system into a fixture.
pub fn expand(json: &str) -> String {
    json.replace("BRUISE", BRUISE)
}

/// Parses and validates a fixture (panics with the errors: test data).
pub fn spec(json: &str) -> AgeingSpec {
    let s: AgeingSpec = serde_json::from_str(&expand(json)).expect("fixture parses");
    let mut v = Validator::new();
    s.validate(&mut v, &ripe::Limits::default());
    assert!(v.errors().is_empty(), "fixture invalid: {:?}", v.errors());
    s
}

/// A banana-like metric: 11 cm around, 19 cm along the body chart.
pub fn banana_metric(size: u32) -> SurfaceMetric {
    let s = size as f32;
    SurfaceMetric::uniform(size, 110.0 / s, 190.0 / (0.78 * s))
}

/// An apple/tomato-like metric: 24 cm around, 12 cm from pole to pole.
pub fn round_metric(size: u32) -> SurfaceMetric {
    let s = size as f32;
    SurfaceMetric::uniform(size, 240.0 / s, 120.0 / (0.78 * s))
}
