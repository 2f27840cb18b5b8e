//! What identifies a stimulus, and which Ripe made it.
//!
//! A stimulus is `(preset content hash, seed, deformity, day)`; the same four give the same bytes
//! on every machine. Across Ripe versions they need not: a change to an algorithm changes the
//! bytes on purpose. So every saved identity (manifests, glTF extras, layouts, bakes) also
//! carries:
//!
//! * [`GENERATOR`] — `ripe X.Y.Z`, the crate version;
//! * [`output_version`] — a fingerprint of the golden table (`tests/golden.txt`: the sha256 of
//!   every mesh and texture buffer of every built-in preset at a few seeds, deformities and days).
//!   Any change to output bytes must regenerate that table (the golden test fails otherwise), so
//!   this changes with it, without anyone having to remember to bump a number;
//! * [`preset_format_version`] — a fingerprint of the preset JSON Schema with its prose (titles,
//!   descriptions, examples) removed: it changes when a field, type, default or bound of the preset
//!   format does, not when documentation does.
//!
//! Two identities with equal fingerprints were made by a Ripe that gives the same bytes for the
//! built-in presets; unequal ones say that a saved layout or bake comes from another Ripe and
//! should be regenerated (or the matching Ripe used) before it is compared byte for byte.

use std::sync::OnceLock;

use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::{Species, Variant};

/// The generator: `ripe` and the crate version.
pub const GENERATOR: &str = concat!("ripe ", env!("CARGO_PKG_VERSION"));

/// The golden table this library was built with (the rows, not the comments, are hashed).
const GOLDEN_TABLE: &str = include_str!("../tests/golden.txt");

/// Hex digits kept of each fingerprint (64 bits: collisions are not a concern here).
const FINGERPRINT_HEX: usize = 16;

fn fingerprint(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .take(FINGERPRINT_HEX / 2)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The output version: 16 hex digits that change whenever the bytes Ripe makes for the built-in
/// presets change (see the module docs).
pub fn output_version() -> &'static str {
    static V: OnceLock<String> = OnceLock::new();
    V.get_or_init(|| {
        let rows: String = GOLDEN_TABLE
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .flat_map(|l| [l, "\n"])
            .collect();
        fingerprint(rows.as_bytes())
    })
}

/// The preset-format version: 16 hex digits of the preset JSON Schema without its prose.
pub fn preset_format_version() -> &'static str {
    static V: OnceLock<String> = OnceLock::new();
    V.get_or_init(|| {
        let mut schema = schemars::schema_for!(Species).to_value();
        strip_prose(&mut schema);
        // serde_json's maps are sorted, so this text is canonical.
        fingerprint(schema.to_string().as_bytes())
    })
}

fn strip_prose(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Object(m) => {
            for k in ["title", "description", "examples", "$comment"] {
                m.remove(k);
            }
            m.values_mut().for_each(strip_prose);
        }
        serde_json::Value::Array(a) => a.iter_mut().for_each(strip_prose),
        _ => {}
    }
}

/// The identity of one generated item: what made it and what defines it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Identity {
    /// [`GENERATOR`].
    pub generator: &'static str,
    /// [`output_version`].
    pub output_version: &'static str,
    /// [`preset_format_version`].
    pub preset_format: &'static str,
    /// Species id of the preset.
    pub species: String,
    /// Content hash of the preset ([`Species::content_hash`]).
    pub preset_hash: String,
    /// Seed.
    pub seed: u64,
    /// Deformity in `[0, 1]`.
    pub deformity: f32,
}

impl Identity {
    /// Whether an identity saved earlier was made by a Ripe that gives this one's bytes: same
    /// output version and preset format (the generator text may differ).
    pub fn same_output_as_this_ripe(&self) -> bool {
        self.output_version == output_version() && self.preset_format == preset_format_version()
    }
}

impl Variant {
    /// The identity of this variant, with this library's versions.
    pub fn identity(&self) -> Identity {
        Identity {
            generator: GENERATOR,
            output_version: output_version(),
            preset_format: preset_format_version(),
            species: self.species_id.clone(),
            preset_hash: self.preset_hash.clone(),
            seed: self.seed,
            deformity: self.deformity,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_are_fingerprints_and_prose_does_not_count() {
        for v in [output_version(), preset_format_version()] {
            assert_eq!(v.len(), FINGERPRINT_HEX, "{v}");
            assert!(v.bytes().all(|b| b.is_ascii_hexdigit()), "{v}");
        }
        assert_ne!(output_version(), preset_format_version());
        let mut a = serde_json::json!({"type": "number", "description": "metres", "minimum": 0});
        let mut b = serde_json::json!({"type": "number", "description": "in metres", "minimum": 0});
        let mut c = serde_json::json!({"type": "number", "description": "metres", "minimum": 1});
        for v in [&mut a, &mut b, &mut c] {
            strip_prose(v);
        }
        assert_eq!(a, b);
        assert_ne!(a, c);
    }

    #[test]
    fn a_variant_carries_this_ripes_versions() {
        let s = crate::presets::builtin("orange").unwrap();
        let id = crate::generate(&s, 5, 0.25).unwrap().identity();
        assert_eq!(id.generator, GENERATOR);
        assert!(id.same_output_as_this_ripe());
        assert_eq!((id.seed, id.deformity), (5, 0.25));
        assert_eq!(id.preset_hash, s.content_hash());
        let older = Identity {
            output_version: "0000000000000000",
            ..id
        };
        assert!(!older.same_output_as_this_ripe());
    }
}
