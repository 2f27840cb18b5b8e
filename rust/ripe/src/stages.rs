//! # The pipeline's stages, for callers who need more than the top-level API
//!
//! Everything a study needs is at the crate root ([`crate::Species`], [`crate::generate`],
//! [`crate::AgeingManager`], [`crate::Bake`], [`crate::export`] …). The modules here are the
//! stages those calls are made of, public for benchmarks, tests, tools and anyone who wants to
//! run one stage alone (sample a skeleton, polygonize a field, step one p-system):
//!
//! * [`shape`] — §III-A: sample → sweep → subdivide → field → polygonize → smooth → uv → decimate.
//! * [`ageing`] — §III-B: p-systems (emission, propagation, maturation) stepped by a manager.
//! * [`atlas`] — the canonical UV atlas (charts, slots) and its surface metric.
//! * [`rng`] — the named, seeded random streams every stage draws from.
//! * [`validate`] — the rule checker that locates each broken rule by its JSON path.
//!
//! Their signatures may change between minor versions more freely than the crate root's.
//!
//! The source files stay where they were (`src/shape/`, `src/ageing/`, `src/atlas.rs` …; the
//! `#[path]` attributes below point at them), so the module tree, not the folder tree, says
//! which items are stages.

#[path = "ageing/mod.rs"]
pub mod ageing;
#[path = "atlas.rs"]
pub mod atlas;
#[path = "rng.rs"]
pub mod rng;
#[path = "shape/mod.rs"]
pub mod shape;
#[path = "validate.rs"]
pub mod validate;
