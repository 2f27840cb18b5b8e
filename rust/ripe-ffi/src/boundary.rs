//! The panic boundary and the per-thread last error message.
//!
//! Every exported body runs in [`guard`]: a Rust panic becomes `RIPE_STATUS_PANIC`, a core error
//! its status, and the text of either is kept for [`ripe_last_error_message`] on the calling
//! thread. Success clears that text. The two calls that turn a status into text
//! ([`ripe_status_message`], [`ripe_last_error_message`]) live here too.

use libc::c_char;
use std::cell::RefCell;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::args;
use crate::status::RipeStatus;
// Re-exported so the exports can take the boundary's whole vocabulary from one place.
pub use crate::status::{Failure, FfiResult};

thread_local! {
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

fn set_last_error(message: &str) {
    // `try_with`: during thread teardown the slot may be gone; then there is nobody to tell.
    let _ = LAST_ERROR.try_with(|slot| {
        if let Ok(mut s) = slot.try_borrow_mut() {
            s.clear();
            // A NUL inside would cut the C string short: show it instead.
            s.push_str(&message.replace('\0', "\\0"));
        }
    });
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

#[cfg(test)]
thread_local! {
    /// Tests set this to make the next guarded body on this thread panic inside the boundary.
    pub(crate) static PANIC_NEXT: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs a checked body inside the panic boundary and turns its outcome into a status.
pub fn guard(body: impl FnOnce() -> FfiResult) -> RipeStatus {
    let body = || {
        #[cfg(test)]
        if PANIC_NEXT.with(|p| p.replace(false)) {
            panic!("forced by a test");
        }
        body()
    };
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            set_last_error("");
            RipeStatus::Ok
        }
        Ok(Err(failure)) => {
            set_last_error(&failure.message);
            failure.status
        }
        Err(payload) => {
            // Dropping the payload could itself panic; keep it from unwinding out of here.
            let text = catch_unwind(AssertUnwindSafe(|| panic_text(&*payload)))
                .unwrap_or_else(|_| "unprintable panic".to_owned());
            std::mem::forget(payload);
            set_last_error(&format!("internal panic: {text}"));
            RipeStatus::Panic
        }
    }
}

/// Runs an infallible body that returns a value inside the panic boundary; `fallback` on panic.
pub fn guard_value<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
}

/// Copies the last error message of the calling thread (empty when the last call succeeded)
/// as a NUL-terminated UTF-8 string. Count-then-fill:
///
/// * `buf == NULL && len == 0`: writes the needed size in bytes, NUL included, to `*out_len`.
/// * otherwise `buf` must hold `len >= needed` bytes; the message and its NUL are copied and
///   `*out_len` receives the size written, NUL included.
///
/// This call does not change the stored message. The message is the one of the most recent
/// `ripe_*` call on this thread that returns a status (each successful call clears it).
///
/// Statuses: `RIPE_STATUS_OK`; `RIPE_STATUS_NULL_POINTER` (`out_len` NULL, or `buf` NULL with
/// `len > 0`); `RIPE_STATUS_BUFFER_TOO_SMALL` (nothing written).
///
/// Thread safety: may be called from any thread; each thread has its own message.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes; `out_len` must be NULL or point to a
/// writable `size_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_last_error_message(
    buf: *mut c_char,
    len: usize,
    out_len: *mut usize,
) -> RipeStatus {
    let copy = LAST_ERROR
        .try_with(|slot| slot.try_borrow().map(|s| s.clone()).unwrap_or_default())
        .unwrap_or_default();
    match catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract above is the one `write_str` requires.
        unsafe { args::write_str(&copy, buf, len, out_len) }
    })) {
        Ok(Ok(())) => RipeStatus::Ok,
        Ok(Err(failure)) => failure.status,
        Err(_) => RipeStatus::Panic,
    }
}

/// A static English description of a status number (a `RipeStatus` value).
///
/// Returns a pointer to a static NUL-terminated string, never NULL; the caller must not free
/// it. An unknown number gives `"unknown status"`.
///
/// Thread safety: may be called from any thread at any time.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_status_message(status: u32) -> *const c_char {
    let unknown = c"unknown status".as_ptr();
    guard_value(unknown, || {
        let known = RipeStatus::ALL.iter().find(|s| **s as u32 == status);
        known.map_or(unknown, |s| s.message().as_ptr())
    })
}
