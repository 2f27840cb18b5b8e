//! Path-aware validation of parsed presets.
//!
//! Parsing (serde, through `serde_path_to_error`) catches wrong types and missing fields and
//! names the first one by its JSON path. This module then checks the rules serde cannot express
//! (ranges, finiteness, references between nodes and p-systems) and collects *every* broken rule
//! with its path, e.g. `shape.nodes[3].cross_section.scale.min: must be > 0`.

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

    /// Records an error at the current path.
    pub fn error(&mut self, message: impl Into<String>) {
        let path = self.path();
        self.errors.push(SpecError {
            path,
            message: message.into(),
        });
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

    /// The errors so far.
    pub fn errors(&self) -> &[SpecError] {
        &self.errors
    }

    /// `Ok(())` when no rule was broken, else [`crate::Error::Invalid`] with every error.
    pub fn finish(self) -> crate::Result<()> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(crate::Error::Invalid(self.errors))
        }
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
