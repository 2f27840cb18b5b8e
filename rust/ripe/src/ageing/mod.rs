//! # Ageing (paper §III-B, Fig. 5–7, 13–16)
//!
//! P-systems (emission, propagation, maturation, transitions) stepped by a manager that blends
//! their textures over the species' base texture, live or baked.
//!
//! ```text
//! AgeingSpec ──► Prepared (grid + metric, base texture, ramps; shared by a shelf)
//!   ──► Manager   live: step(dt) / seek(t) in fixed steps; emission → propagation → maturation,
//!                 transitions; albedo RGBA8, height u16, defect mask, dirty rect
//!   ──► Bake      the same run recorded as per-texel arrival/departure times: composite(t)
//!   ──► Session   baked base, live events: runtime seeds in session layers over a bake, 32² tiles
//!   ──► Shelf     sessions of a shelf on worker threads; finished tiles under a per-frame budget
//! ```
//!
//! One file per algorithm: [`embedded`] (base64 and PNG decoding), [`field`] (procedural and
//! image sources), [`base`] (base texture), [`surface`] (base patterns in mm on the surface),
//! [`grid`] (texel graph over the atlas, seams, metric), [`emission`], [`propagation`],
//! [`maturation`] (ramps), [`composite`] (the blend), [`manager`], [`bake`].

pub mod bake;
pub mod base;
pub mod composite;
pub mod embedded;
pub mod emission;
pub mod field;
pub mod grid;
mod group;
pub mod manager;
pub mod maturation;
pub mod propagation;
mod psystem;
pub mod queue;
pub mod session;
pub mod shelf;
pub mod spec;
pub mod surface;

pub use bake::Bake;
pub use manager::{Manager, Prepared, Rect};
pub use maturation::{RAMP_LEN, Ramp};
pub use session::Session;
pub use shelf::{Shelf, ShelfTile};
pub use spec::AgeingSpec;
