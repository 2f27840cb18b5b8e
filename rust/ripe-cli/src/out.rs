//! Output folders and files: every target is claimed before any work starts (so an existing file
//! stops the command before anything is written, unless `--force`), and every file is written
//! through [`ripe::export::write_file`] (temporary name, then rename), so nothing half-written is
//! ever left behind.

use std::path::{Path, PathBuf};

use crate::Failure;

/// An output folder and the files claimed in it.
#[derive(Debug)]
pub struct OutDir {
    root: PathBuf,
    force: bool,
    /// Names that may be replaced without `--force`: the files of an unfinished earlier run.
    replaceable: std::collections::BTreeSet<String>,
}

/// The marker a command writes before its first output file and removes after its manifest:
/// while it exists, the folder holds a run that did not finish (stopped by a signal, a full disk,
/// an error), and it lists that run's files so that running the command again replaces them.
pub const UNFINISHED: &str = "manifest.unfinished.json";

fn check_writable(dir: &Path) -> Result<(), Failure> {
    let probe = dir.join(format!(".ripe-probe.{}.tmp", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| {
        Failure::new(format!(
            "{}: output folder is not writable ({e})",
            dir.display()
        ))
    })?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

impl OutDir {
    /// Creates the folder (and its parents) when missing and checks that it is writable.
    pub fn create(root: &Path, force: bool) -> Result<OutDir, Failure> {
        if root.exists() && !root.is_dir() {
            return Err(Failure::new(format!(
                "{}: --out must be a folder, and this is a file",
                root.display()
            )));
        }
        std::fs::create_dir_all(root).map_err(|e| {
            Failure::new(format!(
                "{}: cannot create the output folder ({e})",
                root.display()
            ))
        })?;
        check_writable(root)?;
        Ok(OutDir {
            root: root.to_path_buf(),
            force,
            replaceable: Default::default(),
        })
    }

    /// The folder.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// Claims a file name in the folder: fails when it exists and `--force` was not given,
    /// unless an unfinished run made it (see [`OutDir::adopt_unfinished`]).
    pub fn claim(&self, name: &str) -> Result<PathBuf, Failure> {
        let p = self.root.join(name);
        claim_file(&p, self.force || self.replaceable.contains(name))?;
        Ok(p)
    }

    /// Reads the [`UNFINISHED`] marker of an earlier run, when there is one, and lets its files
    /// (and the marker) be replaced without `--force`. Returns how many files it listed.
    pub fn adopt_unfinished(&mut self) -> usize {
        let Ok(text) = std::fs::read_to_string(self.root.join(UNFINISHED)) else {
            return 0;
        };
        let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) else {
            return 0;
        };
        let files: Vec<String> = v["files"]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|f| f.as_str().map(String::from))
                    .collect()
            })
            .unwrap_or_default();
        // Only plain names in this folder: a marker cannot open up files elsewhere.
        let n = files.len();
        self.replaceable.extend(
            files
                .into_iter()
                .filter(|f| !f.contains(['/', '\\']) && !f.starts_with('.')),
        );
        self.replaceable.insert(UNFINISHED.to_owned());
        n
    }

    /// Writes the [`UNFINISHED`] marker listing `files` (the run's outputs) and what made them.
    pub fn mark_unfinished(&self, command: &str, files: &[String]) -> Result<(), Failure> {
        let marker = serde_json::json!({
            "status": "unfinished",
            "generator": format!("ripe {}", ripe::VERSION),
            "command": command,
            "note": "this run did not finish: its files may be missing or from an older run; \
                     run the command again to replace them (no --force needed)",
            "files": files,
        });
        write(
            &self.root.join(UNFINISHED),
            &crate::common::json_text(&marker),
        )
    }

    /// Removes the [`UNFINISHED`] marker: the run's manifest is written.
    pub fn mark_finished(&self) -> Result<(), Failure> {
        let p = self.root.join(UNFINISHED);
        match std::fs::remove_file(&p) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
            Err(e) => Err(Failure::new(format!("{}: {e}", p.display()))),
        }
    }

    /// Claims every name, failing on the first that exists (before anything is written).
    pub fn claim_all(&self, names: &[String]) -> Result<Vec<PathBuf>, Failure> {
        names.iter().map(|n| self.claim(n)).collect()
    }
}

/// Checks that a single output file may be written: its folder exists and is writable, and the
/// file does not exist unless `force`.
pub fn claim_file(path: &Path, force: bool) -> Result<(), Failure> {
    if path.is_dir() {
        return Err(Failure::new(format!(
            "{}: is a folder, expected a file name",
            path.display()
        )));
    }
    if path.exists() && !force {
        return Err(Failure::new(format!(
            "{}: already exists (use --force to overwrite)",
            path.display()
        )));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !parent.is_dir() {
        return Err(Failure::new(format!(
            "{}: folder does not exist",
            parent.display()
        )));
    }
    check_writable(parent)
}

/// Writes a file atomically (see the module doc).
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    ripe::export::write_file(path, bytes).map_err(Failure::from)
}
