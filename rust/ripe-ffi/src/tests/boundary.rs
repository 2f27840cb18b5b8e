use std::ffi::CStr;

use super::last_error;
use crate::boundary::{Failure, guard};
use crate::status::RipeStatus;

#[test]
fn panics_become_a_status_and_a_message() {
    let st = guard(|| panic!("forced panic for the test"));
    assert_eq!(st, RipeStatus::Panic);
    let msg = last_error();
    assert!(
        msg.contains("internal panic") && msg.contains("forced panic"),
        "{msg}"
    );
    // The boundary keeps working afterwards, and success clears the message.
    assert_eq!(guard(|| Ok(())), RipeStatus::Ok);
    assert_eq!(last_error(), "");
    let st = guard(|| std::panic::panic_any(42u32));
    assert_eq!(st, RipeStatus::Panic);
    assert!(last_error().contains("unknown panic payload"));
}

#[test]
fn a_panic_in_a_worker_thread_is_contained_too() {
    let st = guard(|| {
        std::thread::scope(|s| {
            s.spawn(|| panic!("worker panic"));
        });
        Ok(())
    });
    assert_eq!(st, RipeStatus::Panic);
}

#[test]
fn last_error_is_per_thread_and_count_then_fill() {
    let st = guard(|| Err(Failure::argument("seed", "is odd")));
    assert_eq!(st, RipeStatus::InvalidArgument);
    assert_eq!(last_error(), "argument `seed`: is odd");
    // Another thread has its own (empty) message.
    let other = std::thread::spawn(last_error).join().expect("thread");
    assert_eq!(other, "");
    // Too small: nothing written, status says so, message kept.
    let mut buf = [0x55u8; 4];
    let mut len = 777usize;
    // SAFETY: `buf` holds 4 bytes.
    let st = unsafe { crate::ripe_last_error_message(buf.as_mut_ptr().cast(), 4, &mut len) };
    assert_eq!(st, RipeStatus::BufferTooSmall);
    assert_eq!(buf, [0x55; 4]);
    assert_eq!(len, 777);
    // NULL out_len, NULL buffer with a length.
    // SAFETY: NULL pointers are what is being tested.
    unsafe {
        assert_eq!(
            crate::ripe_last_error_message(buf.as_mut_ptr().cast(), 4, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(
            crate::ripe_last_error_message(std::ptr::null_mut(), 4, &mut len),
            RipeStatus::NullPointer
        );
    }
    assert!(
        last_error().contains("seed"),
        "the message survives reading it"
    );
}

#[test]
fn a_nul_inside_a_message_is_escaped() {
    guard(|| Err(Failure::argument("name", "has a \0 inside")));
    assert_eq!(last_error(), "argument `name`: has a \\0 inside");
}

#[test]
fn every_status_has_a_distinct_message_and_a_fixed_number() {
    let mut seen = Vec::new();
    for (n, s) in RipeStatus::ALL.iter().enumerate() {
        assert_eq!(*s as u32, n as u32, "{s:?} must keep number {n}");
        // SAFETY: static NUL-terminated string.
        let text = unsafe { CStr::from_ptr(crate::ripe_status_message(*s as u32)) };
        let text = text.to_str().expect("UTF-8").to_owned();
        assert!(!text.is_empty());
        assert!(!seen.contains(&text), "duplicate message {text}");
        seen.push(text);
    }
    // SAFETY: static NUL-terminated string.
    let unknown = unsafe { CStr::from_ptr(crate::ripe_status_message(9999)) };
    assert_eq!(unknown.to_str().expect("UTF-8"), "unknown status");
    assert_eq!(RipeStatus::Busy as u32, 12);
    assert_eq!(RipeStatus::Panic as u32, 14);
}

#[test]
fn core_errors_map_to_their_statuses() {
    use ripe::Error as E;
    let cases = [
        (
            E::Json {
                path: "a".into(),
                message: "b".into(),
            },
            RipeStatus::Json,
        ),
        (E::Invalid(vec![]), RipeStatus::InvalidPreset),
        (E::argument("x", "y"), RipeStatus::InvalidArgument),
        (
            E::Limit {
                what: "w",
                requested: 2,
                limit: 1,
            },
            RipeStatus::Limit,
        ),
        (
            E::Unknown {
                kind: "preset",
                name: "n".into(),
                hint: String::new(),
            },
            RipeStatus::UnknownName,
        ),
        (E::Geometry("g".into()), RipeStatus::Geometry),
        (E::Cancelled, RipeStatus::Cancelled),
        (
            E::Io {
                path: "p".into(),
                message: "m".into(),
            },
            RipeStatus::Io,
        ),
    ];
    for (e, s) in cases {
        let f = Failure::from(e.clone());
        assert_eq!(f.status, s, "{e:?}");
        assert_eq!(f.message, e.to_string());
    }
}

#[test]
fn versions_are_consistent() {
    // SAFETY: static NUL-terminated string.
    let v = unsafe { CStr::from_ptr(crate::ripe_version()) };
    assert_eq!(v.to_str().expect("UTF-8"), env!("CARGO_PKG_VERSION"));
    assert_eq!(crate::ripe_abi_version(), crate::RIPE_ABI_VERSION);
    // SAFETY: static NUL-terminated strings.
    let (o, f) = unsafe {
        (
            CStr::from_ptr(crate::ripe_output_version()),
            CStr::from_ptr(crate::ripe_preset_format_version()),
        )
    };
    assert_eq!(o.to_str().expect("UTF-8"), ripe::output_version());
    assert_eq!(f.to_str().expect("UTF-8"), ripe::preset_format_version());
    assert_eq!(
        crate::ripe_output_version(),
        crate::ripe_output_version(),
        "made once"
    );
}

#[test]
fn a_panic_inside_an_exported_call_leaves_outputs_untouched() {
    use crate::mesh::{RipeMesh, ripe_mesh_vertex_count};
    let mut n = 4242usize;
    crate::boundary::PANIC_NEXT.with(|p| p.set(true));
    // SAFETY: `n` is writable.
    let st = unsafe { ripe_mesh_vertex_count(RipeMesh { id: 0 }, &mut n) };
    assert_eq!(st, RipeStatus::Panic);
    assert_eq!(n, 4242);
    assert!(last_error().contains("forced by a test"));
    // The next call is normal again.
    // SAFETY: as above.
    let st = unsafe { ripe_mesh_vertex_count(RipeMesh { id: 0 }, &mut n) };
    assert_eq!(st, RipeStatus::InvalidHandle);
}

#[test]
fn every_exported_body_runs_inside_the_boundary() {
    // Each `#[unsafe(no_mangle)]` function's body goes through `guard`, `guard_value` or (the
    // last-error reader, which must not touch the message) its own `catch_unwind`.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut checked = 0;
    for entry in std::fs::read_dir(dir).expect("src") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|x| x != "rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("source");
        for chunk in text.split("#[unsafe(no_mangle)]").skip(1) {
            let name = chunk
                .split("fn ")
                .nth(1)
                .and_then(|s| s.split('(').next())
                .expect("fn name");
            let body_start = chunk.find(") -> ").expect("returns a value");
            let body = &chunk[body_start..];
            let body = &body[body.find('{').expect("body")..];
            let first_fn_end = body.find("\n}\n").unwrap_or(body.len());
            let body = &body[..first_fn_end];
            assert!(
                body.contains("guard(")
                    || body.contains("guard_value(")
                    || body.contains("catch_unwind("),
                "{name} has no panic boundary"
            );
            checked += 1;
        }
    }
    assert!(checked > 40, "only {checked} functions checked");
}
