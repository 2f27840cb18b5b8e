//! Status codes of the C ABI: fixed numbers, never reused, each with a static message; and the
//! [`Failure`] (a status with a detailed message) that every checked body returns. This module
//! depends on nothing else of the crate: [`crate::args`] and [`crate::boundary`] build on it.

use std::ffi::CStr;

/// The result of every `ripe_*` call that can fail. The numbers are part of the ABI: they never
/// change and a retired number is never reused.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RipeStatus {
    /// The call succeeded and wrote its outputs.
    Ok = 0,
    /// A required pointer argument was NULL.
    NullPointer = 1,
    /// A handle was zero, freed, stale (its slot was reused) or of another type.
    InvalidHandle = 2,
    /// An output buffer is shorter than the call needs; nothing was written.
    BufferTooSmall = 3,
    /// An argument is out of its domain: NaN or infinite float, value out of range, bad UTF-8,
    /// misaligned pointer, inconsistent layout. The last error message names the argument.
    InvalidArgument = 4,
    /// The preset text is not JSON, or a value has the wrong type (the message has its JSON path).
    Json = 5,
    /// The preset parsed but breaks rules (the message lists each one with its JSON path).
    InvalidPreset = 6,
    /// A resource guard stopped the work (too many nodes, cells, triangles, texels, handles...).
    Limit = 7,
    /// A named thing (built-in preset, p-system) does not exist.
    UnknownName = 8,
    /// Geometry processing failed in a way the input should not have allowed.
    Geometry = 9,
    /// The caller's progress callback asked to stop.
    Cancelled = 10,
    /// An I/O error.
    Io = 11,
    /// The object is in use by another thread (an ageing manager or bake is single-threaded).
    Busy = 12,
    /// The mesh has more vertices than 16-bit indices can address; use the 32-bit call.
    IndexOverflow = 13,
    /// A bug inside the library was caught at the boundary (a Rust panic); please report it.
    Panic = 14,
    /// An error the library does not classify more precisely (a newer core error kind).
    Internal = 15,
}

impl RipeStatus {
    /// Every status, in number order.
    pub const ALL: [RipeStatus; 16] = [
        RipeStatus::Ok,
        RipeStatus::NullPointer,
        RipeStatus::InvalidHandle,
        RipeStatus::BufferTooSmall,
        RipeStatus::InvalidArgument,
        RipeStatus::Json,
        RipeStatus::InvalidPreset,
        RipeStatus::Limit,
        RipeStatus::UnknownName,
        RipeStatus::Geometry,
        RipeStatus::Cancelled,
        RipeStatus::Io,
        RipeStatus::Busy,
        RipeStatus::IndexOverflow,
        RipeStatus::Panic,
        RipeStatus::Internal,
    ];

    /// The status of a core error.
    pub fn of(error: &ripe::Error) -> RipeStatus {
        use ripe::Error as E;
        match error {
            E::Json { .. } => RipeStatus::Json,
            E::Invalid(_) => RipeStatus::InvalidPreset,
            E::Argument { .. } => RipeStatus::InvalidArgument,
            E::Limit { .. } => RipeStatus::Limit,
            E::Unknown { .. } => RipeStatus::UnknownName,
            E::Geometry(_) => RipeStatus::Geometry,
            E::Cancelled => RipeStatus::Cancelled,
            E::Io { .. } => RipeStatus::Io,
            _ => RipeStatus::Internal,
        }
    }

    /// The static message of this status.
    pub fn message(self) -> &'static CStr {
        match self {
            RipeStatus::Ok => c"ok",
            RipeStatus::NullPointer => c"a required pointer argument was NULL",
            RipeStatus::InvalidHandle => c"the handle is null, freed, stale or of another type",
            RipeStatus::BufferTooSmall => c"an output buffer is too small; nothing was written",
            RipeStatus::InvalidArgument => c"an argument is out of its domain",
            RipeStatus::Json => c"the preset is not valid JSON or a value has the wrong type",
            RipeStatus::InvalidPreset => c"the preset breaks one or more rules",
            RipeStatus::Limit => c"a resource limit was exceeded",
            RipeStatus::UnknownName => c"no such name",
            RipeStatus::Geometry => c"geometry processing failed",
            RipeStatus::Cancelled => c"cancelled by the caller",
            RipeStatus::Io => c"input/output error",
            RipeStatus::Busy => c"the object is in use by another thread",
            RipeStatus::IndexOverflow => c"the mesh does not fit 16-bit indices",
            RipeStatus::Panic => c"internal error (a caught panic); please report it",
            RipeStatus::Internal => c"internal error",
        }
    }
}

/// A failed call: its status and a message naming what and where.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// The status returned to the caller.
    pub status: RipeStatus,
    /// The last error message stored for the calling thread.
    pub message: String,
}

impl Failure {
    /// A failure with a status and a message.
    pub fn new(status: RipeStatus, message: impl Into<String>) -> Self {
        Failure {
            status,
            message: message.into(),
        }
    }

    /// `RIPE_STATUS_INVALID_ARGUMENT` naming the argument.
    pub fn argument(name: &str, message: impl std::fmt::Display) -> Self {
        Failure::new(
            RipeStatus::InvalidArgument,
            format!("argument `{name}`: {message}"),
        )
    }

    /// `RIPE_STATUS_NULL_POINTER` naming the argument.
    pub fn null(name: &str) -> Self {
        Failure::new(
            RipeStatus::NullPointer,
            format!("argument `{name}` is NULL"),
        )
    }
}

impl From<ripe::Error> for Failure {
    fn from(e: ripe::Error) -> Self {
        Failure::new(RipeStatus::of(&e), e.to_string())
    }
}

/// Result type of the checked bodies.
pub type FfiResult<T = ()> = Result<T, Failure>;
