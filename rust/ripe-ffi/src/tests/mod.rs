//! Rust tests of the C ABI: bindings freshness, handles, argument checks, panics, threads,
//! and the equality of what a C caller gets with what the Rust API returns.

mod ageing;
mod bindings;
mod boundary;
mod fuzz;
mod generation;
mod grade;
mod handles;
mod meshes;
mod presets;

use std::ffi::CStr;

use crate::status::RipeStatus;

thread_local! {
    /// Makes the worker of this thread's next batch panic (the boundary across threads).
    pub(crate) static PANIC_IN_BATCH_WORKER: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// The calling thread's last error message, read through the C ABI (count, then fill).
pub(crate) fn last_error() -> String {
    let mut needed = 0usize;
    // SAFETY: count query: NULL buffer with length 0 and a valid `out_len`.
    let st = unsafe { crate::ripe_last_error_message(std::ptr::null_mut(), 0, &mut needed) };
    assert_eq!(st, RipeStatus::Ok);
    let mut buf = vec![0x55u8; needed];
    let mut written = 0usize;
    // SAFETY: `buf` holds `needed` bytes.
    let st =
        unsafe { crate::ripe_last_error_message(buf.as_mut_ptr().cast(), buf.len(), &mut written) };
    assert_eq!(st, RipeStatus::Ok);
    assert_eq!(written, needed);
    CStr::from_bytes_with_nul(&buf)
        .expect("one NUL, at the end")
        .to_str()
        .expect("UTF-8")
        .to_owned()
}

/// A preset that loads: the first built-in one when there is one.
pub(crate) fn preset_json() -> &'static str {
    ripe::presets::BUILTIN
        .first()
        .map(|(_, json)| *json)
        .unwrap_or(r#"{"id":"test_fruit","name":"Test fruit","shape":{}}"#)
}
mod texture;
