//! # ripe-ffi — the C ABI of Ripe
//!
//! A C interface over the `ripe` core, shaped after rustls-ffi and meshoptimizer (see
//! `shared/STYLE.md`): every name is `ripe_<type>_<verb>`; objects are opaque *id handles*
//! (a type tag, a generation and a slot index packed in a `u64`, see [`handle`]) so a freed or
//! stale handle is reported as `RIPE_STATUS_INVALID_HANDLE` rather than being undefined
//! behaviour; every call returns a [`RipeStatus`] with fixed numbers; outputs are written only on
//! success into buffers the caller allocates after asking for counts; every body runs inside a
//! panic boundary ([`boundary`]).
//!
//! This crate converts and checks, nothing else: the algorithms live in `ripe`.
//!
//! The C header `bindings/ripe.h` (cbindgen) and the C# declarations
//! `bindings/csharp/NativeMethods.g.cs` (csbindgen) are generated from this source by
//! `cargo test -p ripe-ffi bindings` (set `RIPE_BLESS=1` to rewrite them).
#![warn(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod ageing;
pub mod args;
pub mod batch;
pub mod boundary;
pub mod grade;
pub mod handle;
pub mod mesh;
pub mod preset;
pub mod status;
pub mod texture;

pub use ageing::*;
pub use batch::*;
pub use boundary::*;
pub use grade::*;
pub use handle::RIPE_MAX_LIVE_HANDLES;
pub use mesh::*;
pub use preset::*;
pub use status::*;
pub use texture::*;

use libc::c_char;

/// Version of the C ABI described by `ripe.h`. It changes whenever a function, type or status
/// number changes incompatibly; a host compares it with `ripe_abi_version()` at start-up.
pub const RIPE_ABI_VERSION: u32 = 1;

/// NUL-terminated library version, the `version` of the workspace `Cargo.toml`.
static VERSION_C: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// The library version (`"0.1.0"`), as in `Cargo.toml`.
///
/// Returns a pointer to a static NUL-terminated string, never NULL; the caller must not free it.
///
/// Thread safety: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_version() -> *const c_char {
    boundary::guard_value(VERSION_C.as_ptr().cast(), || VERSION_C.as_ptr().cast())
}

/// The ABI version of the loaded library; equal to `RIPE_ABI_VERSION` of the header it was built
/// with. A host should refuse to run when the two differ.
///
/// Thread safety: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_abi_version() -> u32 {
    boundary::guard_value(RIPE_ABI_VERSION, || RIPE_ABI_VERSION)
}

/// NUL-terminated copies of the core's identity fingerprints, made once.
fn identity_c(
    which: fn() -> &'static str,
    cell: &'static std::sync::OnceLock<Vec<u8>>,
) -> *const c_char {
    cell.get_or_init(|| {
        let mut v = which().as_bytes().to_vec();
        v.push(0);
        v
    })
    .as_ptr()
    .cast()
}

static OUTPUT_VERSION_C: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
static PRESET_FORMAT_C: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();

/// The output version: 16 lowercase hex digits that change whenever the bytes this library makes
/// for the built-in presets change (a fingerprint of the golden table its tests check; see
/// `ripe::output_version`). A study saves it with each stimulus (the Unity package's stimulus
/// log and layouts do) and compares it later: a different value means another Ripe made the
/// saved item and its bytes may differ.
///
/// Returns a pointer to a static NUL-terminated string, never NULL; the caller must not free it.
///
/// Thread safety: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_output_version() -> *const c_char {
    boundary::guard_value(c"".as_ptr(), || {
        identity_c(ripe::output_version, &OUTPUT_VERSION_C)
    })
}

/// The preset-format version: 16 lowercase hex digits of the preset JSON Schema without its
/// prose (see `ripe::preset_format_version`); it changes when a field, type, default or bound
/// of the preset format does.
///
/// Returns a pointer to a static NUL-terminated string, never NULL; the caller must not free it.
///
/// Thread safety: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_preset_format_version() -> *const c_char {
    boundary::guard_value(c"".as_ptr(), || {
        identity_c(ripe::preset_format_version, &PRESET_FORMAT_C)
    })
}

#[cfg(test)]
mod tests;
