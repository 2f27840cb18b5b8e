//! Checks and copies at the boundary: every pointer is tested for NULL and alignment, every
//! length against what the call needs, every float for NaN and range, before anything is read or
//! written. Writes go through raw copies, so no Rust reference to caller memory is ever formed
//! over bytes the caller may not have initialised.

use libc::c_char;
use std::mem::size_of;

use crate::status::{Failure, FfiResult, RipeStatus};

/// Checks that an output pointer is non-NULL and aligned for `T`.
pub fn out_ptr<T>(p: *mut T, name: &str) -> FfiResult<*mut T> {
    if p.is_null() {
        return Err(Failure::null(name));
    }
    if !p.is_aligned() {
        return Err(Failure::argument(
            name,
            format!("is not aligned to {} bytes", align_of::<T>()),
        ));
    }
    Ok(p)
}

/// Writes `value` through a checked output pointer.
///
/// # Safety
/// `p` must have passed [`out_ptr`] and point to writable memory for one `T`.
pub unsafe fn write<T>(p: *mut T, value: T) {
    // SAFETY: non-null and aligned (checked by `out_ptr`), writable per the caller.
    unsafe { p.write(value) }
}

/// Borrows an input slice of `len` elements after checking NULL, alignment and size. NULL with
/// `len == 0` is the empty slice (C# passes NULL for an empty pinned array).
///
/// # Safety
/// `p` must be NULL or point to `len` initialised `T`s that stay valid and unmodified for `'a`.
pub unsafe fn in_slice<'a, T>(p: *const T, len: usize, name: &str) -> FfiResult<&'a [T]> {
    if p.is_null() {
        if len == 0 {
            return Ok(&[]);
        }
        return Err(Failure::null(name));
    }
    if !p.is_aligned() {
        return Err(Failure::argument(
            name,
            format!("is not aligned to {} bytes", align_of::<T>()),
        ));
    }
    if len
        .checked_mul(size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(Failure::argument(
            name,
            format!("length {len} is too large"),
        ));
    }
    // SAFETY: non-null, aligned, size within isize::MAX; validity per the caller.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// Borrows `len` bytes of UTF-8 text (not NUL-terminated).
///
/// # Safety
/// As [`in_slice`] for bytes.
pub unsafe fn in_str<'a>(p: *const c_char, len: usize, name: &str) -> FfiResult<&'a str> {
    // SAFETY: forwarded contract.
    let bytes = unsafe { in_slice(p.cast::<u8>(), len, name)? };
    std::str::from_utf8(bytes)
        .map_err(|e| Failure::argument(name, format!("is not valid UTF-8: {e}")))
}

/// Checks an output array of `len` elements that must hold at least `needed`; returns it.
/// NULL is accepted when nothing is to be written (`len == 0 && needed == 0`); the returned
/// pointer is then dangling but never written through.
pub fn out_array<T>(p: *mut T, len: usize, needed: usize, name: &str) -> FfiResult<*mut T> {
    if p.is_null() && len == 0 && needed == 0 {
        return Ok(std::ptr::NonNull::dangling().as_ptr());
    }
    let p = out_ptr(p, name)?;
    if len < needed {
        return Err(Failure::new(
            RipeStatus::BufferTooSmall,
            format!("argument `{name}`: holds {len} elements, {needed} are needed"),
        ));
    }
    if needed
        .checked_mul(size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(Failure::argument(
            name,
            format!("length {needed} is too large"),
        ));
    }
    Ok(p)
}

/// Copies `src` to the start of a checked output array.
///
/// # Safety
/// `dst` must have passed [`out_array`] with `needed >= src.len()` and be writable for that many
/// elements, and must not overlap `src`.
pub unsafe fn copy_out<T: Copy>(src: &[T], dst: *mut T) {
    // SAFETY: per the caller; `src` is a live Rust slice so it cannot overlap caller memory
    // unless the caller passed our own buffer, which the API never exposes.
    unsafe { std::ptr::copy_nonoverlapping(src.as_ptr(), dst, src.len()) }
}

/// Checks the output array `out` of `out_len` elements against `src` (see [`out_array`]) and
/// copies `src` to its start: the body of every whole-array copy call. Nothing is written on
/// failure.
///
/// The extern caller's contract applies: `out` is NULL or points to `out_len` writable elements.
pub fn copy_all<T: Copy>(src: &[T], out: *mut T, out_len: usize, name: &str) -> FfiResult {
    let dst = out_array(out, out_len, src.len(), name)?;
    // SAFETY: `dst` holds at least `src.len()` elements (checked by `out_array`) and is
    // writable per the extern caller's contract.
    unsafe { copy_out(src, dst) };
    Ok(())
}

/// Count-then-fill for a string: see `ripe_last_error_message` for the contract.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes; `out_len` must be NULL or point to a
/// writable `usize`.
pub unsafe fn write_str(s: &str, buf: *mut c_char, len: usize, out_len: *mut usize) -> FfiResult {
    let out_len = out_ptr(out_len, "out_len")?;
    let needed = s.len() + 1;
    if buf.is_null() {
        if len != 0 {
            return Err(Failure::null("buf"));
        }
        // SAFETY: checked by `out_ptr`.
        unsafe { write(out_len, needed) };
        return Ok(());
    }
    let dst = out_array(buf.cast::<u8>(), len, needed, "buf")?;
    // SAFETY: `dst` holds at least `needed` bytes (checked); `s` is our own string.
    unsafe {
        copy_out(s.as_bytes(), dst);
        dst.add(s.len()).write(0);
        write(out_len, needed);
    }
    Ok(())
}

/// Checks that a float is finite and inside `[lo, hi]`.
pub fn float_in(x: f32, lo: f32, hi: f32, name: &str) -> FfiResult<f32> {
    if !x.is_finite() {
        return Err(Failure::argument(name, format!("must be finite (got {x})")));
    }
    if !(lo..=hi).contains(&x) {
        return Err(Failure::argument(
            name,
            format!("must be in [{lo}, {hi}] (got {x})"),
        ));
    }
    Ok(x)
}
