//! Path-aware validation of parsed presets.
//!
//! Parsing (serde, through `serde_path_to_error`) catches wrong types and missing fields and
//! names the first one by its JSON path. This module then checks the rules serde cannot express
//! (ranges, finiteness, references between nodes and p-systems) and collects *every* broken rule
//! with its path, e.g. `shape.nodes[3].cross_section.scale.min: must be > 0`.
//!
//! The report stays small whatever the input: at most [`MAX_ERRORS`] errors are kept (the rest
//! are counted in one closing line), every path and message is cut at [`MAX_TEXT_BYTES`], and an
//! array whose length is out of bounds ([`Validator::length_in`]) gets one error, not one per
//! element.

use std::fmt;

/// One broken rule in a preset: where (a JSON path) and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SpecError {
    /// JSON path of the offending value, e.g. `shape.nodes[3].cross_section.scale.min`.
    pub path: String,
    /// What is wrong, phrased as the rule: `must be > 0`.
    pub message: String,
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// Most errors one validation lists; any more are counted in a closing line.
pub const MAX_ERRORS: usize = 64;

/// Longest path or message kept in a [`SpecError`], in bytes; longer text (an echoed name, a
/// deep path) is cut at a character boundary and marked with how much was left out.
pub const MAX_TEXT_BYTES: usize = 240;

/// `text` cut to at most `max` bytes (at a character boundary) plus a marker saying how many
/// bytes were left out; unchanged when it fits. For error text that echoes input.
pub fn clip(text: &str, max: usize) -> String {
    if text.len() <= max {
        return text.to_owned();
    }
    let mut end = max;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}… ({} more bytes)", &text[..end], text.len() - end)
}

/// Marks an error message raised inside an internally tagged enum ([`tagged`]) with the JSON
/// path below the enum at which it was raised: `MARK path MARK message`. The parser that tracks
/// the outer path (`Species::from_json`) joins the two with [`unmark`].
const MARK: char = '\u{1}';

/// `path` followed by `sub` (a path below it: `key…` or `[i]…`), either may be empty.
fn join_path(path: &str, sub: &str) -> String {
    if path.is_empty() {
        sub.to_owned()
    } else if sub.is_empty() {
        path.to_owned()
    } else if sub.starts_with('[') {
        format!("{path}{sub}")
    } else {
        format!("{path}.{sub}")
    }
}

/// Splits a parse error raised at `path` into the full path of the offending value and its
/// message: a message from inside a tagged enum carries the path below the enum (see [`tagged`]);
/// any other message is returned as it is.
pub(crate) fn unmark(path: &str, message: &str) -> (String, String) {
    match message
        .strip_prefix(MARK)
        .and_then(|rest| rest.split_once(MARK))
    {
        Some((sub, message)) => (join_path(path, sub), message.to_owned()),
        None => (path.to_owned(), message.to_owned()),
    }
}

/// Deserialises an internally tagged enum (`{"kind": "noise", "cells_u": 4, …}`) through `S`,
/// its externally tagged twin (`{"noise": {"cells_u": 4, …}}`, see [`tagged_enum`]), so that an
/// error inside the variant names the field it is at.
///
/// Serde's derived code for `#[serde(tag = "kind")]` buffers the object, then reads the chosen
/// variant from the buffer, out of sight of `serde_path_to_error`: a wrong type two levels inside
/// was reported at the enum's own path. Here the object is buffered as `(key, value)` pairs
/// (duplicate keys kept, so a repeated field is still an error), the tag taken out, and the
/// variant read from the pairs under a path tracker of its own; an error comes back as a custom
/// error whose message carries the path below the enum ([`unmark`] joins it to the outer path).
/// An unknown or mistyped tag is reported at `…kind`.
pub(crate) fn tagged<'de, D, S>(deserializer: D, tag: &'static str) -> Result<S, D::Error>
where
    D: serde::Deserializer<'de>,
    S: serde::de::DeserializeOwned,
{
    use serde::de::Error as _;
    let mut entries = deserializer.deserialize_map(Entries)?;
    let mut tags = entries.iter().enumerate().filter(|(_, (k, _))| k == tag);
    let Some((at, _)) = tags.next() else {
        // Marked (with no path below) so that the parser's position, the object's end, is dropped.
        return Err(D::Error::custom(format!(
            "{MARK}{MARK}missing field `{tag}`"
        )));
    };
    if tags.next().is_some() {
        return Err(D::Error::custom(format!(
            "{MARK}{tag}{MARK}duplicate field `{tag}`"
        )));
    }
    let kind = entries.remove(at).1;
    let mut track = serde_path_to_error::Track::new();
    let content = serde_path_to_error::Deserializer::new(Tagged { kind, entries }, &mut track);
    S::deserialize(content).map_err(|e| {
        let path = track.path();
        let mut segments = path.iter().peekable();
        // The twin's variant segment stands for the tag's value, not a key: drop it. An error
        // before it (no segment at all) is the tag's own: an unknown or mistyped kind.
        let sub = match segments.next() {
            None => tag.to_owned(),
            Some(_) => {
                let mut sub = String::new();
                for s in segments {
                    use serde_path_to_error::Segment as P;
                    match s {
                        P::Seq { index } => sub.push_str(&format!("[{index}]")),
                        P::Map { key } => {
                            if !sub.is_empty() {
                                sub.push('.');
                            }
                            sub.push_str(key);
                        }
                        P::Enum { .. } | P::Unknown => {}
                    }
                }
                sub
            }
        };
        let (sub, message) = unmark(&sub, &e.to_string());
        D::Error::custom(format!("{MARK}{sub}{MARK}{message}"))
    })
}

/// Collects an object's members in order.
struct Entries;

impl<'de> serde::de::Visitor<'de> for Entries {
    type Value = Vec<(String, serde_json::Value)>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an object with a `kind`")
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut out = Vec::with_capacity(map.size_hint().unwrap_or(0).min(64));
        while let Some(entry) = map.next_entry::<String, serde_json::Value>()? {
            out.push(entry);
        }
        Ok(out)
    }
}

/// A buffered tagged object seen as an externally tagged enum: the tag's value names the
/// variant, the other members are its fields.
struct Tagged {
    kind: serde_json::Value,
    entries: Vec<(String, serde_json::Value)>,
}

impl<'de> serde::Deserializer<'de> for Tagged {
    type Error = serde_json::Error;

    fn deserialize_any<V: serde::de::Visitor<'de>>(self, v: V) -> Result<V::Value, Self::Error> {
        v.visit_enum(self)
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map struct enum
        identifier ignored_any
    }
}

impl<'de> serde::de::EnumAccess<'de> for Tagged {
    type Error = serde_json::Error;
    type Variant = Fields;

    fn variant_seed<V: serde::de::DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, Fields), Self::Error> {
        let variant = seed.deserialize(self.kind)?;
        Ok((variant, Fields(self.entries)))
    }
}

/// The fields of a [`Tagged`] object's variant.
struct Fields(Vec<(String, serde_json::Value)>);

impl Fields {
    fn map<'de>(self) -> serde::de::value::MapDeserializer<'de, FieldIter, serde_json::Error> {
        serde::de::value::MapDeserializer::new(self.0.into_iter())
    }
}

type FieldIter = std::vec::IntoIter<(String, serde_json::Value)>;

impl<'de> serde::de::VariantAccess<'de> for Fields {
    type Error = serde_json::Error;

    fn unit_variant(self) -> Result<(), Self::Error> {
        // Every member left after the tag is a field the variant does not have.
        match self.0.first() {
            None => Ok(()),
            Some((k, _)) => Err(serde::de::Error::unknown_field(k, &[])),
        }
    }

    fn newtype_variant_seed<T: serde::de::DeserializeSeed<'de>>(
        self,
        seed: T,
    ) -> Result<T::Value, Self::Error> {
        seed.deserialize(self.map())
    }

    fn tuple_variant<V: serde::de::Visitor<'de>>(
        self,
        _len: usize,
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        serde::Deserializer::deserialize_any(self.map(), visitor)
    }

    fn struct_variant<V: serde::de::Visitor<'de>>(
        self,
        _fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, Self::Error> {
        serde::Deserializer::deserialize_any(self.map(), visitor)
    }
}

/// Defines an internally tagged enum (`#[serde(tag = "kind")]`, given in its attributes with
/// `rename_all = "snake_case"`) whose `Deserialize` goes through [`tagged`], so that errors inside
/// a variant keep their JSON path. Struct variants (`struct { … }`, the enum denying unknown
/// fields) or newtype variants (`newtype { … }`) only; the attributes must not derive
/// `Deserialize` themselves. The macro writes the enum as given and a private externally tagged
/// twin with the same variants, fields and field attributes, which serde derives.
macro_rules! tagged_enum {
    (
        struct {
            $(#[$meta:meta])*
            $vis:vis enum $name:ident {
                $(
                    $(#[$vmeta:meta])*
                    $variant:ident {
                        $( $(#[$fmeta:meta])* $field:ident : $fty:ty ),* $(,)?
                    }
                ),* $(,)?
            }
        }
    ) => {
        $(#[$meta])*
        $vis enum $name {
            $(
                $(#[$vmeta])*
                $variant { $( $(#[$fmeta])* $field : $fty ),* }
            ),*
        }

        const _: () = {
            #[derive(serde::Deserialize)]
            #[serde(rename_all = "snake_case", deny_unknown_fields)]
            enum Twin {
                $( $variant { $( $(#[$fmeta])* $field : $fty ),* } ),*
            }

            impl<'de> serde::Deserialize<'de> for $name {
                fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                    Ok(match $crate::stages::validate::tagged::<D, Twin>(d, "kind")? {
                        $( Twin::$variant { $($field),* } => $name::$variant { $($field),* } ),*
                    })
                }
            }
        };
    };
    (
        newtype {
            $(#[$meta:meta])*
            $vis:vis enum $name:ident {
                $( $(#[$vmeta:meta])* $variant:ident ( $ty:ty ) ),* $(,)?
            }
        }
    ) => {
        $(#[$meta])*
        $vis enum $name {
            $( $(#[$vmeta])* $variant ( $ty ) ),*
        }

        const _: () = {
            #[derive(serde::Deserialize)]
            #[serde(rename_all = "snake_case")]
            enum Twin {
                $( $variant ( $ty ) ),*
            }

            impl<'de> serde::Deserialize<'de> for $name {
                fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                    Ok(match $crate::stages::validate::tagged::<D, Twin>(d, "kind")? {
                        $( Twin::$variant(x) => $name::$variant(x) ),*
                    })
                }
            }
        };
    };
}
pub(crate) use tagged_enum;

#[derive(Debug, Clone)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Collects [`SpecError`]s while walking a parsed preset.
///
/// ```
/// use ripe::stages::validate::Validator;
/// let mut v = Validator::new();
/// v.field("shape", |v| v.field("edge_length", |v| v.positive(-1.0)));
/// assert_eq!(v.errors()[0].to_string(), "shape.edge_length: must be > 0 (got -1)");
/// ```
#[derive(Debug, Default)]
pub struct Validator {
    path: Vec<Segment>,
    errors: Vec<SpecError>,
    /// Errors found beyond [`MAX_ERRORS`], counted but not kept.
    dropped: usize,
}

impl Validator {
    /// A validator at the document root.
    pub fn new() -> Self {
        Self::default()
    }

    /// The current JSON path as text.
    pub fn path(&self) -> String {
        let mut s = String::new();
        for seg in &self.path {
            match seg {
                Segment::Key(k) => {
                    if !s.is_empty() {
                        s.push('.');
                    }
                    s.push_str(k);
                }
                Segment::Index(i) => {
                    s.push('[');
                    s.push_str(&i.to_string());
                    s.push(']');
                }
            }
        }
        s
    }

    /// Runs `f` with `key` appended to the path.
    pub fn field<R>(&mut self, key: &str, f: impl FnOnce(&mut Self) -> R) -> R {
        self.path.push(Segment::Key(key.to_owned()));
        let r = f(self);
        self.path.pop();
        r
    }

    /// Runs `f` with `[index]` appended to the path.
    pub fn index<R>(&mut self, index: usize, f: impl FnOnce(&mut Self) -> R) -> R {
        self.path.push(Segment::Index(index));
        let r = f(self);
        self.path.pop();
        r
    }

    /// Records an error at the current path (counted only, once [`MAX_ERRORS`] are kept).
    pub fn error(&mut self, message: impl Into<String>) {
        if self.errors.len() >= MAX_ERRORS {
            self.dropped += 1;
            return;
        }
        let path = clip(&self.path(), MAX_TEXT_BYTES);
        self.errors.push(SpecError {
            path,
            message: clip(&message.into(), MAX_TEXT_BYTES),
        });
    }

    /// Every error found so far, kept or only counted.
    pub fn error_count(&self) -> usize {
        self.errors.len() + self.dropped
    }

    /// Requires a finite number. Returns whether it was.
    pub fn finite(&mut self, x: f64) -> bool {
        if x.is_finite() {
            true
        } else {
            self.error(format!("must be a finite number (got {x})"));
            false
        }
    }

    /// Requires a finite number `> 0`.
    pub fn positive(&mut self, x: f64) {
        if self.finite(x) && x <= 0.0 {
            self.error(format!("must be > 0 (got {x})"));
        }
    }

    /// Requires a finite number `>= 0`.
    pub fn non_negative(&mut self, x: f64) {
        if self.finite(x) && x < 0.0 {
            self.error(format!("must be >= 0 (got {x})"));
        }
    }

    /// Requires a finite number in `[lo, hi]`.
    pub fn in_range(&mut self, x: f64, lo: f64, hi: f64) {
        if self.finite(x) && !(lo..=hi).contains(&x) {
            self.error(format!("must be in [{lo}, {hi}] (got {x})"));
        }
    }

    /// Requires an integer count in `[lo, hi]`.
    pub fn count_in(&mut self, n: u64, lo: u64, hi: u64) {
        if !(lo..=hi).contains(&n) {
            self.error(format!("must be in [{lo}, {hi}] (got {n})"));
        }
    }

    /// Requires an array length in `[lo, hi]`; returns whether it was, so that the caller checks
    /// the elements only of an array of sound length (a million-entry array is one error).
    pub fn length_in(&mut self, len: usize, lo: usize, hi: usize) -> bool {
        if (lo..=hi).contains(&len) {
            true
        } else {
            self.error(format!("must hold {lo} to {hi} entries (got {len})"));
            false
        }
    }

    /// The errors kept so far (at most [`MAX_ERRORS`]; see [`Validator::error_count`]).
    pub fn errors(&self) -> &[SpecError] {
        &self.errors
    }

    /// `Ok(())` when no rule was broken, else [`crate::Error::Invalid`] with the errors kept and,
    /// when more were found, a last one (empty path) saying how many more.
    pub fn finish(mut self) -> crate::Result<()> {
        if self.errors.is_empty() {
            return Ok(());
        }
        if self.dropped > 0 {
            self.errors.push(SpecError {
                path: String::new(),
                message: format!(
                    "… and {} more errors (only the first {MAX_ERRORS} are listed)",
                    self.dropped
                ),
            });
        }
        Err(crate::Error::Invalid(self.errors))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_nest_keys_and_indices() {
        let mut v = Validator::new();
        v.field("shape", |v| {
            v.field("nodes", |v| {
                v.index(3, |v| {
                    v.field("cross_section", |v| {
                        v.field("scale", |v| v.field("min", |v| v.positive(0.0)))
                    })
                })
            })
        });
        v.field("x", |v| v.in_range(f64::NAN, 0.0, 1.0));
        let errs = v.errors();
        assert_eq!(errs.len(), 2);
        assert_eq!(
            errs[0].to_string(),
            "shape.nodes[3].cross_section.scale.min: must be > 0 (got 0)"
        );
        assert_eq!(errs[1].path, "x");
        assert!(errs[1].message.contains("finite"));
    }

    #[test]
    fn errors_are_capped_and_clipped() {
        let mut v = Validator::new();
        let long = "é".repeat(10_000);
        v.field(&long, |v| v.error(long.clone()));
        for i in 0..10_000 {
            v.index(i, |v| v.positive(-1.0));
        }
        assert_eq!(v.error_count(), 10_001);
        match v.finish() {
            Err(crate::Error::Invalid(e)) => {
                assert_eq!(e.len(), MAX_ERRORS + 1);
                assert!(e[0].path.len() < MAX_TEXT_BYTES + 32, "{}", e[0].path.len());
                assert!(
                    e[0].message.ends_with("(19760 more bytes)"),
                    "{}",
                    e[0].message
                );
                assert!(e[MAX_ERRORS].message.contains("9937 more errors"));
            }
            other => panic!("expected Invalid, got {other:?}"),
        }
        assert_eq!(clip("abc", 3), "abc");
    }

    #[test]
    fn finish_reports_all() {
        let mut v = Validator::new();
        assert!(Validator::new().finish().is_ok());
        v.field("a", |v| v.non_negative(-1.0));
        v.field("b", |v| v.count_in(7, 0, 3));
        match v.finish() {
            Err(crate::Error::Invalid(e)) => assert_eq!(e.len(), 2),
            other => panic!("expected Invalid, got {other:?}"),
        }
    }
}
