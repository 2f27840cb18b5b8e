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
