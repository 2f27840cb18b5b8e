//! Helpers shared by the commands: loading a preset by id or file, argument checks, work spread
//! over threads with results in input order, the progress bar, manifests.

use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::Failure;

/// Loads a built-in preset by id, or a preset file when the argument names one (ends in `.json`
/// or contains a path separator).
pub fn load_species(preset: &str) -> Result<ripe::Species, Failure> {
    if preset.ends_with(".json") || preset.contains('/') || preset.contains('\\') {
        let text = crate::console::read_preset(Path::new(preset))?;
        return ripe::Species::from_json(&text).map_err(|e| {
            Failure::new(format!(
                "{preset}: {e} (run `ripe validate {preset}` for every error)"
            ))
        });
    }
    Ok(ripe::presets::builtin(preset)?)
}

/// clap parser for a deformity in `[0, 1]`.
pub fn parse_unit(s: &str) -> Result<f32, String> {
    let x: f32 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    if (0.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        Err(format!("must be in [0, 1] (got {s})"))
    }
}

/// clap parser for a texture edge: 16 to 4096 texels.
pub fn parse_size(s: &str) -> Result<u32, String> {
    let x: u32 = s
        .parse()
        .map_err(|_| format!("`{s}` is not a whole number"))?;
    let max = ripe::Limits::DEFAULT_MAX_TEXTURE_SIZE;
    if (16..=max).contains(&x) {
        Ok(x)
    } else {
        Err(format!("must be in [16, {max}] texels (got {x})"))
    }
}

/// The thread count: the argument, or the machine's cores.
pub fn threads(arg: Option<usize>) -> usize {
    arg.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    })
    .max(1)
}

/// Maps `f` over `items` on `threads` workers; results come back in input order, so the output
/// does not depend on the thread count. The first error in input order is returned.
pub fn parallel_map<T: Sync, R: Send>(
    items: &[T],
    threads: usize,
    f: impl Fn(usize, &T) -> Result<R, Failure> + Sync,
) -> Result<Vec<R>, Failure> {
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Result<R, Failure>>>> =
        Mutex::new((0..items.len()).map(|_| None).collect());
    let worker = || {
        loop {
            let i = next.fetch_add(1, Ordering::SeqCst);
            if i >= items.len() {
                return;
            }
            let r = f(i, &items[i]);
            let failed = r.is_err();
            if let Ok(mut s) = slots.lock() {
                s[i] = Some(r);
            }
            if failed {
                next.store(items.len(), Ordering::SeqCst);
            }
        }
    };
    std::thread::scope(|s| {
        for _ in 1..threads.min(items.len()).max(1) {
            s.spawn(worker);
        }
        worker();
    });
    let slots = slots
        .into_inner()
        .map_err(|_| Failure::new("a worker thread panicked"))?;
    let mut out = Vec::with_capacity(items.len());
    for (i, s) in slots.into_iter().enumerate() {
        match s {
            Some(Ok(r)) => out.push(r),
            Some(Err(e)) => return Err(e),
            None => {
                return Err(Failure::new(format!(
                    "item {i} was not processed (an earlier item failed)"
                )));
            }
        }
    }
    Ok(out)
}

/// A progress bar on stderr, drawn when stderr is a terminal (or `RIPE_PROGRESS=1`) and the
/// batch has more than one item.
pub struct Progress {
    label: &'static str,
    enabled: bool,
    drawn: Mutex<usize>,
}

impl Progress {
    /// A bar for `total` items.
    pub fn new(label: &'static str, total: usize) -> Self {
        let forced = std::env::var("RIPE_PROGRESS").is_ok_and(|v| v == "1");
        Progress {
            label,
            enabled: total > 1 && (forced || std::io::stderr().is_terminal()),
            drawn: Mutex::new(0),
        }
    }

    /// Records `done` of `total` items; draws when the bar moved.
    pub fn tick(&self, done: usize, total: usize) {
        if !self.enabled || total == 0 {
            return;
        }
        let Ok(mut drawn) = self.drawn.lock() else {
            return;
        };
        if done <= *drawn {
            return;
        }
        *drawn = done;
        let width = 30;
        let filled = done * width / total;
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r{:<10} [{}{}] {done}/{total}",
            self.label,
            "#".repeat(filled),
            " ".repeat(width - filled)
        );
        if done == total {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}

/// Formats a manifest as pretty JSON with a final newline.
pub fn json_text(v: &serde_json::Value) -> Vec<u8> {
    let mut s = serde_json::to_string_pretty(v).unwrap_or_default();
    s.push('\n');
    s.into_bytes()
}

/// The file name of a path, for manifests.
pub fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}
