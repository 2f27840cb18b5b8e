//! Issue 15's CLI findings, one test each: stdout that cannot be written, error text that grew
//! without bound, interrupted and disk-full `ripe generate`, unbounded reads, `ripe age`
//! defaults, a UTF-8 byte order mark and invalid UTF-8.

mod support;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use support::*;

fn ripe_cmd(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_ripe"));
    c.args(args).env_remove("RIPE_PROGRESS");
    c
}

/// The first built-in preset as JSON, edited by `f`, written to `dir/name`.
fn edited_preset(dir: &Path, name: &str, f: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(ripe::presets::BUILTIN[0].1).unwrap();
    f(&mut v);
    let p = dir.join(name);
    std::fs::write(&p, serde_json::to_string(&v).unwrap()).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
#[cfg(target_os = "linux")]
fn a_full_stdout_is_one_error_line_and_a_closed_pipe_a_quiet_exit() {
    for args in [&["presets"][..], &["schema"], &["schema", "--markdown"]] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let o = ripe_cmd(args).stdout(full).output().unwrap();
        assert_fails(&o, 1, "cannot write to standard output");

        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = ripe_cmd(args).stdout(writer).output().unwrap();
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {err}");
        assert!(err.is_empty(), "{args:?}: {err}");
    }
    // `ripe validate` writes its report to stdout too.
    let dir = scratch("robust-stdout");
    let good = dir.join("good.json");
    std::fs::write(&good, ripe::presets::BUILTIN[0].1).unwrap();
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let o = ripe_cmd(&["validate", good.to_str().unwrap()])
        .stdout(full)
        .output()
        .unwrap();
    assert_fails(&o, 1, "cannot write to standard output");
}

#[test]
fn a_million_entry_array_is_one_error_and_echoed_names_are_cut() {
    let dir = scratch("robust-caps");
    let big = edited_preset(&dir, "big.json", |v| {
        v["shape"]["mesh"]["lod_triangles"] =
            serde_json::Value::Array((0..1_000_000).map(|_| serde_json::Value::from(9)).collect());
    });
    assert!(std::fs::metadata(&big).unwrap().len() > 2_000_000);
    let start = Instant::now();
    let o = ripe(&["validate", &big]);
    let (out, _) = text(&o);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
    assert!(
        out.len() < 2_000,
        "{} bytes: {}",
        out.len(),
        &out[..out.len().min(500)]
    );
    assert!(out.contains("lod_triangles: must hold 1 to"), "{out}");

    // An unknown preset name is echoed cut, not whole.
    let name = "x".repeat(100_000);
    let o = ripe(&["generate", &name, "--out", dir.to_str().unwrap()]);
    let err = assert_fails(&o, 1, "unknown preset");
    assert!(err.len() < 1_000, "{} bytes", err.len());
}

#[test]
fn reads_stop_after_the_preset_limit() {
    // /dev/zero never ends: the read must stop at the limit plus one byte.
    #[cfg(unix)]
    {
        let start = Instant::now();
        let o = ripe(&["validate", "/dev/zero"]);
        assert_fails(&o, 1, "larger than 4194304 bytes");
        assert!(start.elapsed() < Duration::from_secs(10));
    }
    let dir = scratch("robust-limit");
    let p = dir.join("huge.json");
    std::fs::write(&p, vec![b' '; ripe::MAX_PRESET_BYTES + 1]).unwrap();
    let o = ripe(&["validate", p.to_str().unwrap()]);
    assert_fails(&o, 1, "larger than");
    let o = ripe(&[
        "generate",
        p.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_fails(&o, 1, "larger than");
}

#[test]
fn a_byte_order_mark_is_accepted_and_bad_utf8_is_located() {
    let dir = scratch("robust-utf8");
    let bom = dir.join("bom.json");
    let mut bytes = "\u{feff}".as_bytes().to_vec();
    bytes.extend_from_slice(ripe::presets::BUILTIN[0].1.as_bytes());
    std::fs::write(&bom, &bytes).unwrap();
    let o = ripe(&["validate", bom.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{out}{err}");

    let bad = dir.join("bad.json");
    std::fs::write(&bad, b"{\n  \"id\": \"a\xffb\"\n}\n").unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    assert_fails(&o, 1, "not valid UTF-8 at byte 12 (line 2, column 11)");
}

#[test]
fn age_defaults_work_for_presets_starting_before_day_0() {
    let dir = scratch("robust-age");
    let p = edited_preset(&dir, "early.json", |v| {
        v["ageing"]["start_days"] = (-1.0).into();
        v["ageing"]["end_days"] = 2.5.into();
    });
    let out = dir.join("out");
    let o = ripe(&["age", &p, "--size", "16", "--out", out.to_str().unwrap()]);
    let (_, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
    let days: Vec<f64> = m["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["day"].as_f64().unwrap())
        .collect();
    assert_eq!(days, [-1.0, 0.0, 1.0, 2.0, 2.5]);
}

/// Waits until `dir` holds a file whose name ends with `ext`, or fails after `limit`.
fn wait_for_file(dir: &Path, ext: &str, limit: Duration) {
    let start = Instant::now();
    while start.elapsed() < limit {
        if files(dir).iter().any(|f| f.ends_with(ext)) {
            return;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    panic!("no `{ext}` file appeared in {}", dir.display());
}

#[test]
#[cfg(unix)]
fn an_interrupted_generate_is_marked_unfinished_and_a_rerun_replaces_it() {
    let dir = scratch("robust-interrupt");
    let out = dir.join("out");
    let out_s = out.to_str().unwrap();
    let args = [
        "generate",
        first_preset(),
        "--count",
        "300",
        "--size",
        "16",
        "--threads",
        "1",
        "--out",
        out_s,
    ];
    for signal in ["-INT", "-TERM"] {
        let _ = std::fs::remove_dir_all(&out);
        let child = ripe_cmd(&args)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::fs::create_dir_all(&out).unwrap();
        // The marker is written before the first item: stop the run while it generates.
        wait_for_file(&out, "manifest.unfinished.json", Duration::from_secs(60));
        let killed = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let o = child.wait_with_output().unwrap();
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(130), "{signal}: {err}");
        assert!(err.contains("interrupted"), "{err}");
        assert_no_temporaries(&out);
        let names = files(&out);
        assert!(!names.contains(&"manifest.json".to_string()), "{names:?}");
        assert!(
            names.contains(&"manifest.unfinished.json".to_string()),
            "{names:?}"
        );
        assert!(
            names.len() < 300,
            "the run went to its end: {}",
            names.len()
        );
    }
    // The rerun (fewer items, no --force) replaces the unfinished run's files and finishes.
    let mut rerun = args;
    rerun[3] = "3";
    let o = ripe(&rerun);
    let (_, err) = text(&o);
    assert!(o.status.success(), "{err}");
    let names = files(&out);
    assert!(names.contains(&"manifest.json".to_string()), "{names:?}");
    assert!(
        !names.contains(&"manifest.unfinished.json".to_string()),
        "{names:?}"
    );
    // A finished run is protected again.
    let o = ripe(&rerun);
    assert_fails(&o, 1, "already exists");
}

#[test]
#[cfg(target_os = "linux")]
fn a_full_disk_leaves_no_temporaries_and_an_unfinished_marker() {
    // A file size limit stands in for a full disk: writes past it fail with EFBIG.
    let dir = scratch("robust-full");
    let out = dir.join("out");
    let script = format!(
        "trap '' XFSZ; ulimit -f 16; exec '{}' generate {} --count 4 --size 64 --out '{}'",
        env!("CARGO_BIN_EXE_ripe"),
        first_preset(),
        out.display()
    );
    let o = Command::new("sh").args(["-c", &script]).output().unwrap();
    assert_fails(&o, 1, "too large");
    assert_no_temporaries(&out);
    let names = files(&out);
    assert!(
        names.contains(&"manifest.unfinished.json".to_string()),
        "{names:?}"
    );
    assert!(!names.contains(&"manifest.json".to_string()), "{names:?}");
}
