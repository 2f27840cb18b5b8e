//! A species preset: one JSON document with the shape (§III-A) and the ageing (§III-B) of a kind
//! of produce, parsed with every type error located by its JSON path and every broken rule listed.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::ageing::AgeingSpec;
use crate::shape::ShapeSpec;
use crate::shape::malform::MalformationSpec;
use crate::validate::{self, MAX_TEXT_BYTES, Validator, clip};
use crate::{Error, Limits, Result};

/// Largest preset document accepted, in bytes.
pub const MAX_PRESET_BYTES: usize = 4 << 20;

/// A species preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Species {
    /// Short identifier, lowercase with underscores (`granny_smith`).
    pub id: String,
    /// Human name (`Granny Smith apple`).
    pub name: String,
    /// One line on what the preset models.
    #[serde(default)]
    pub description: String,
    /// The skeleton, cross-sections, variation intervals and mesh settings.
    pub shape: ShapeSpec,
    /// The species' malformations, made as the deformity rises (`stages::shape::malform`).
    /// Absent: none (only the variation intervals and spawns vary with deformity).
    #[serde(default, skip_serializing_if = "MalformationSpec::is_empty")]
    pub malformations: MalformationSpec,
    /// Base texture and p-systems. Absent: a plain base texture that never changes.
    #[serde(default)]
    pub ageing: AgeingSpec,
}

impl Species {
    /// Parses and validates a preset with the default [`Limits`].
    pub fn from_json(text: &str) -> Result<Species> {
        Self::from_json_with_limits(text, &Limits::default())
    }

    /// Parses and validates a preset; the limits bound node counts, resolutions and texture sizes.
    pub fn from_json_with_limits(text: &str, limits: &Limits) -> Result<Species> {
        if text.len() > MAX_PRESET_BYTES {
            return Err(Error::Limit {
                what: "preset bytes",
                requested: text.len() as u64,
                limit: MAX_PRESET_BYTES as u64,
            });
        }
        // A UTF-8 byte order mark (Windows editors write one) is not part of the document.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut de = serde_json::Deserializer::from_str(text);
        let species: Species = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let path = if path == "." { String::new() } else { path };
            let e = e.into_inner();
            let text = e.to_string();
            // An error inside a tagged enum carries the path below it (`validate::tagged`); the
            // parser's position is then the end of the enum's object, not the value's: dropped.
            let (path, message) = validate::unmark(&path, &text);
            let message = if message.len() < text.len() && e.line() > 0 {
                let at = format!(" at line {} column {}", e.line(), e.column());
                message.strip_suffix(&at).unwrap_or(&message).to_owned()
            } else {
                message
            };
            // Both may echo the input (a key, an unknown variant): keep them short.
            Error::Json {
                path: clip(&path, MAX_TEXT_BYTES),
                message: clip(&message, MAX_TEXT_BYTES),
            }
        })?;
        de.end().map_err(|e| Error::Json {
            path: String::new(),
            message: clip(&e.to_string(), MAX_TEXT_BYTES),
        })?;
        species.validate(limits)?;
        Ok(species)
    }

    /// Checks every rule of the preset and lists every broken one by its JSON path.
    pub fn validate(&self, limits: &Limits) -> Result<()> {
        let mut v = Validator::new();
        v.field("id", |v| {
            let ok = !self.id.is_empty()
                && self.id.len() <= 64
                && self
                    .id
                    .bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'_');
            if !ok {
                v.error("must be 1-64 characters of a-z, 0-9 and _");
            }
        });
        v.field("name", |v| {
            if self.name.trim().is_empty() {
                v.error("must not be empty");
            }
        });
        let mut shape_ok = false;
        v.field("shape", |v| {
            if self.shape.validate(v, limits) {
                shape_ok = true;
                crate::shape::budget::validate(&self.shape, v, limits);
            }
        });
        v.field("malformations", |v| {
            self.malformations.validate(v);
            if shape_ok {
                self.malformations.validate_on(&self.shape, v);
            }
        });
        v.field("ageing", |v| self.ageing.validate(v, limits));
        v.finish()
    }

    /// The preset's content hash: SHA-256 of its canonical JSON (fields in declaration order,
    /// numbers as serde_json prints them), as 64 lowercase hex digits. Two presets with the same
    /// hash generate the same stimuli; a study reports it next to seed and deformity.
    pub fn content_hash(&self) -> String {
        let canonical = self.to_canonical_json();
        let digest = Sha256::digest(canonical.as_bytes());
        digest.iter().map(|b| format!("{b:02x}")).collect()
    }

    /// The canonical JSON text of the preset (what [`Species::content_hash`] hashes).
    pub fn to_canonical_json(&self) -> String {
        // Serialising plain data structs to a String cannot fail.
        serde_json::to_string(self).unwrap_or_default()
    }
}
