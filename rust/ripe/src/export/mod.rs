//! # Exports: glTF 2.0 binary, Wavefront OBJ + MTL, PNG
//!
//! * [`astc`] — ASTC LDR block compression (Khronos Data Format Specification 1.3, ch. 23) of
//!   RGBA8 images for devices that sample ASTC, with the decoder of the subset it writes.
//! * [`gltf`] — a glTF 2.0 binary (`.glb`, Khronos glTF 2.0 specification §4.4) writer: one node
//!   per item in one scene, embedded PNG textures, metallic-roughness materials.
//! * [`obj`] — Wavefront OBJ + MTL text (the Wavefront *Advanced Visualizer* appendix B1/B2
//!   formats), with `v` flipped to OBJ's bottom-left texture origin.
//! * [`png`] — PNG (ISO/IEC 15948) encoding through the `image` crate: RGBA8 albedo, 16-bit grey
//!   height maps, and tangent-space normal maps derived from height maps.
//!
//! Every exporter is a pure function that returns bytes or text; the only I/O is
//! [`write_file`], which writes to a temporary name beside the target and renames it, so a reader
//! never sees a half-written file.

use std::io::Write;
use std::path::Path;

use crate::{Error, Result};

pub mod astc;
pub mod gltf;
pub mod obj;
pub mod png;

/// Writes `bytes` to `path` atomically: first to a hidden temporary file in the same folder
/// (`.<name>.<pid>.tmp`), then renamed over `path`. An existing file at `path` is replaced; the
/// caller decides whether that is allowed. On failure the temporary file is removed and the
/// error names `path`.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |e: std::io::Error| Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let name = path.file_name().ok_or_else(|| Error::Io {
        path: path.display().to_string(),
        message: "not a file name".into(),
    })?;
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(io(e));
    }
    Ok(())
}

/// Whether a path is one of [`write_file`]'s temporary names (for tests and cleanup tools).
pub fn is_temporary_name(file_name: &str) -> bool {
    file_name.starts_with('.') && file_name.ends_with(".tmp")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_file_replaces_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("ripe-export-write-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.bin");
        write_file(&p, b"one").unwrap();
        write_file(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, vec!["a.bin".to_string()]);
        let missing = dir.join("no-such-folder").join("b.bin");
        let err = write_file(&missing, b"x").unwrap_err();
        assert!(err.to_string().contains("no-such-folder"), "{err}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
