//! # Ripe — procedural fruits and vegetables with variability in shape, aspect and time
//!
//! Implements Verhulst, Normand and Moreau, *Generation of variability in shape, aspect and time
//! of 3D Fruits and Vegetables* (VSMM 2017):
//!
//! * shape — §III-A: a skeleton with cross-sections and variation intervals, generalized
//!   cylinders swept along it, metaballs at every vertex, marching cubes, smoothing, decimation
//!   ([`stages::shape`]).
//! * ageing — §III-B: p-systems (emission, propagation, maturation, transitions) stepped by a
//!   manager that blends their textures over a base texture, live or baked ([`stages::ageing`]).
//!
//! A stimulus is defined by `(species preset, seed, deformity, time)`; the same inputs give the
//! same bytes on every run, thread count and frame rate (see [`stages::rng`]).
//!
//! Units: metres, +Y up, right-handed, counter-clockwise front faces (the glTF convention).
//!
//! ## The API
//!
//! ```text
//! Species::from_json / presets::builtin ──► generate / generate_batch ──► Variant { lods: [Mesh] }
//!                                       ──► AgeingManager (live) / Bake (recorded) ──► textures
//! export::{gltf, obj, png}              ──► bytes; export::write_file writes them atomically
//! ```
//!
//! Errors are one [`Error`] enum (every preset rule broken is a [`SpecError`] with its JSON path);
//! [`Limits`] bound what a preset or a call may ask for. The stages those calls are made of live
//! under [`stages`], for benchmarks, tools and callers who want one stage alone.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod error;
pub mod export;
pub mod grading;
mod identity;
mod limits;
mod mesh;
pub mod presets;
mod species;
pub mod stages;

// The stages keep their old crate-internal paths (`crate::shape::…`).
use stages::{ageing, atlas, rng, shape, validate};

pub use error::{Error, Result};
pub use identity::{GENERATOR, Identity, output_version, preset_format_version};
pub use limits::Limits;
pub use mesh::{Aabb, Mesh, PartKind, PartRange, Variant};
pub use species::{MAX_PRESET_BYTES, Species};
#[doc(inline)]
pub use stages::ageing::{
    AgeingSpec, Bake, Manager as AgeingManager, Prepared as PreparedAgeing, Rect,
};
#[doc(inline)]
pub use stages::shape::{
    ShapeSpec, generate, generate_batch, generate_batch_with_limits, generate_with_limits,
};
#[doc(inline)]
pub use stages::validate::SpecError;

/// The library version, as in `Cargo.toml`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
