//! Console and input for every command: stdout that never panics, notes on stderr, bounded
//! reads of input files, and the interrupt flag.
//!
//! * stdout: a closed pipe (`ripe presets | head -1`) ends the command quietly with exit 0; any
//!   other write error (`> /dev/full`) is one error line and exit 1. `println!` would panic.
//! * stderr: notes are best effort; when stderr itself cannot be written there is nobody to tell.
//! * input files are read up to [`ripe::MAX_PRESET_BYTES`] + 1 bytes, so `/dev/zero` or a huge
//!   file is refused after 4 MiB instead of filling memory; bad UTF-8 is reported with its byte
//!   offset, line and column.
//! * SIGINT and SIGTERM (Ctrl-C and Ctrl-Break on Windows) set a flag that long commands poll
//!   between items and files; they then stop, remove what they had half-made and exit 130. A
//!   second signal ends the process at once. The handler comes from the `ctrlc` crate because
//!   this crate, like the core, has no `unsafe` code of its own, and installing a signal handler
//!   needs it.

use std::io::{Read, Write};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::Failure;

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Exit code of a command stopped by SIGINT or SIGTERM (128 + SIGINT, the shells' convention).
pub const INTERRUPTED_EXIT: u8 = 130;

/// Installs the SIGINT/SIGTERM handler (once, at start-up). Failing to install it only loses
/// the clean stop, so the error is ignored.
pub fn install_interrupt_handler() {
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            // The second signal: the user means it.
            std::process::exit(i32::from(INTERRUPTED_EXIT));
        }
    });
}

/// Whether SIGINT or SIGTERM arrived.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// `Err` (exit 130) once SIGINT or SIGTERM arrived; long commands call it between steps.
pub fn check_interrupt() -> Result<(), Failure> {
    if interrupted() {
        Err(Failure {
            message: "interrupted".into(),
            code: INTERRUPTED_EXIT,
        })
    } else {
        Ok(())
    }
}

fn stdout_failure(e: &std::io::Error) -> Failure {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        Failure::quiet()
    } else {
        Failure::new(format!("cannot write to standard output: {e}"))
    }
}

/// Writes text to stdout (see the module doc for what a failure means).
pub fn out(text: &str) -> Result<(), Failure> {
    let mut o = std::io::stdout().lock();
    o.write_all(text.as_bytes()).map_err(|e| stdout_failure(&e))
}

/// Flushes stdout; `main` calls it before a successful exit, so a failed last write is seen.
pub fn flush() -> Result<(), Failure> {
    std::io::stdout().flush().map_err(|e| stdout_failure(&e))
}

/// Writes one line to stderr, ignoring failure.
pub fn note(text: &str) {
    let mut e = std::io::stderr().lock();
    let _ = writeln!(e, "{text}");
}

/// Reads a preset file: at most [`ripe::MAX_PRESET_BYTES`] + 1 bytes, as UTF-8.
pub fn read_preset(path: &Path) -> Result<String, Failure> {
    let at = |what: String| Failure::new(format!("{}: {what}", path.display()));
    let file = std::fs::File::open(path).map_err(|e| at(e.to_string()))?;
    let limit = ripe::MAX_PRESET_BYTES;
    let mut bytes = Vec::new();
    file.take(limit as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| at(e.to_string()))?;
    if bytes.len() > limit {
        return Err(at(format!(
            "larger than {limit} bytes, the largest preset accepted"
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at_byte = e.utf8_error().valid_up_to();
        let before = &e.as_bytes()[..at_byte];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |i| i + 1);
        // Columns count characters, as editors do.
        let column = String::from_utf8_lossy(&before[line_start..]).chars().count() + 1;
        at(format!(
            "not valid UTF-8 at byte {at_byte} (line {line}, column {column}); save the file as UTF-8"
        ))
    })
}
