//! Levels and grades through the C ABI: the same items and classes as the Rust API, every bad
//! argument a status naming it, and no work before a too-small output array is refused.

use super::last_error;
use crate::grade::*;
use crate::preset::*;
use crate::status::RipeStatus;

fn builtin(name: &str) -> (RipePreset, ripe::Species) {
    let mut p = RipePreset::default();
    // SAFETY: live name, writable output.
    let st = unsafe { ripe_preset_load_builtin(name.as_ptr().cast(), name.len(), &mut p) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    (p, ripe::presets::builtin(name).expect("built-in"))
}

fn find(p: RipePreset, seed: u64, k: u32, n: u32) -> (RipeStatus, RipeLevelItem) {
    let mut item = RipeLevelItem {
        seed: 0xdead,
        ..RipeLevelItem::default()
    };
    // SAFETY: writable output.
    let st = unsafe { ripe_level_find(p, seed, k, n, &mut item) };
    (st, item)
}

#[test]
fn level_items_replay_and_lie_in_disjoint_rising_bands() {
    let (p, species) = builtin("bell_pepper");
    let mut last_hi = f32::NEG_INFINITY;
    for k in 1..=3 {
        let (st, item) = find(p, 11, k, 3);
        assert_eq!(st, RipeStatus::Ok, "{}", last_error());
        assert_eq!((item.seed, item.level, item.levels), (11, k, 3));
        assert!(
            item.band_lo <= item.deviation && item.deviation <= item.band_hi,
            "{item:?}"
        );
        assert!(
            item.band_lo > last_hi,
            "bands of neighbouring levels are disjoint: {item:?}"
        );
        last_hi = item.band_hi;
        let rust = ripe::stages::shape::levels::find(
            &species,
            11,
            ripe::stages::shape::levels::Level::new(k, 3).unwrap(),
        )
        .unwrap();
        assert_eq!(
            (item.item_seed, item.redraw, item.deformity, item.deviation),
            (rust.item_seed, rust.redraw, rust.deformity, rust.deviation)
        );
        // It replays without the level machinery.
        let v = ripe::generate(&species, item.item_seed, item.deformity).unwrap();
        assert_eq!(v.deviation, item.deviation);
        assert_eq!(find(p, 11, k, 3), (RipeStatus::Ok, item), "deterministic");
    }
    assert!(last_hi.is_infinite(), "the top level is open above");
    ripe_preset_free(p);
}

#[test]
fn level_arguments_are_checked() {
    let (p, _) = builtin("bell_pepper");
    for (k, n, word) in [
        (1, 0, "levels"),
        (1, 11, "levels"),
        (0, 4, "level"),
        (5, 4, "level"),
    ] {
        let (st, item) = find(p, 1, k, n);
        assert_eq!(st, RipeStatus::InvalidArgument, "{k}/{n}");
        assert!(
            last_error().contains(&format!("`{word}`")),
            "{}",
            last_error()
        );
        assert_eq!(item.seed, 0xdead, "nothing written");
    }
    // SAFETY: NULL output is refused before use.
    assert_eq!(
        unsafe { ripe_level_find(p, 1, 1, 4, std::ptr::null_mut()) },
        RipeStatus::NullPointer
    );
    assert_eq!(
        find(RipePreset { id: 12345 }, 1, 1, 4).0,
        RipeStatus::InvalidHandle
    );
    ripe_preset_free(p);
}

fn grade(
    p: RipePreset,
    deformity: f32,
    size: u32,
    standard: Option<&str>,
    days: &[f32],
    out_len: usize,
) -> (RipeStatus, Vec<RipeGrade>) {
    let mut out = vec![
        RipeGrade {
            day: -7.0,
            ..RipeGrade::default()
        };
        out_len
    ];
    let (sp, sl) = standard.map_or((std::ptr::null(), 0), |s| (s.as_ptr().cast(), s.len()));
    // SAFETY: every buffer holds the length passed.
    let st = unsafe {
        ripe_grade(
            p,
            3,
            deformity,
            size,
            sp,
            sl,
            days.as_ptr(),
            days.len(),
            out.as_mut_ptr(),
            out_len,
        )
    };
    (st, out)
}

#[test]
fn grades_equal_the_rust_grading_and_never_improve() {
    let (p, species) = builtin("banana");
    let (a, b) = (species.ageing.start_days, species.ageing.end_days);
    let days: Vec<f32> = (0..6).map(|i| a + (b - a) * i as f32 / 5.0).collect();
    let (st, out) = grade(p, 0.3, 32, None, &days, days.len());
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    let standard = ripe::grading::standard_for(&species, None).unwrap();
    let variant = ripe::generate(&species, 3, 0.3).unwrap();
    let bake = ripe::Bake::new(&species, 3, 32).unwrap();
    let rust = ripe::grading::grade(&species, &variant, &bake, &standard, &days).unwrap();
    for (g, r) in out.iter().zip(&rust) {
        assert_eq!(g.day, r.day);
        assert_eq!(g.class_, r.class as u32);
        assert_eq!(g.skin_class, r.skin_class as u32);
        assert_eq!(g.defect_count as usize, r.defects.len());
        assert_eq!(g.size_mm, r.size_mm);
        assert!(g.class_ >= g.skin_class.max(g.size_class).max(g.shape_class));
    }
    assert!(
        out.windows(2).all(|w| w[0].class_ <= w[1].class_),
        "{out:?}"
    );
    assert!(
        out.last().unwrap().class_ > out[0].class_,
        "a banana drops a class over its ageing: {out:?}"
    );
    assert!(out.last().unwrap().total_defect_cm2 > 0.0);
    // A named standard gives the same; the same call gives the same bytes.
    let (st, named) = grade(p, 0.3, 32, Some(&standard.id), &days, days.len());
    assert_eq!((st, &named), (RipeStatus::Ok, &out));
    ripe_preset_free(p);
}

/// A bad call: deformity, size, standard, days, out_len, the status and a word of its message.
type Case<'a> = (
    f32,
    u32,
    Option<&'a str>,
    Vec<f32>,
    usize,
    RipeStatus,
    &'a str,
);

#[test]
fn grade_arguments_are_checked_before_work() {
    let (p, species) = builtin("banana");
    let day = species.ageing.start_days;
    let untouched = |out: &[RipeGrade]| out.iter().all(|g| g.day == -7.0);
    let cases: [Case; 7] = [
        (
            0.3,
            32,
            None,
            vec![day, day],
            1,
            RipeStatus::BufferTooSmall,
            "out_grades",
        ),
        (
            f32::NAN,
            32,
            None,
            vec![day],
            1,
            RipeStatus::InvalidArgument,
            "deformity",
        ),
        (
            0.3,
            7,
            None,
            vec![day],
            1,
            RipeStatus::InvalidArgument,
            "size",
        ),
        (
            0.3,
            32,
            None,
            vec![day, f32::NAN],
            2,
            RipeStatus::InvalidArgument,
            "days[1]",
        ),
        (
            0.3,
            32,
            None,
            vec![species.ageing.end_days + 1.0],
            1,
            RipeStatus::InvalidArgument,
            "days[0]",
        ),
        (
            0.3,
            32,
            Some("no_such_standard"),
            vec![day],
            1,
            RipeStatus::UnknownName,
            "no_such_standard",
        ),
        (
            0.3,
            32,
            None,
            vec![day; RIPE_MAX_GRADE_DAYS as usize + 1],
            RIPE_MAX_GRADE_DAYS as usize + 1,
            RipeStatus::InvalidArgument,
            "count",
        ),
    ];
    for (d, size, standard, days, out_len, want, word) in cases {
        let (st, out) = grade(p, d, size, standard, &days, out_len);
        assert_eq!(st, want, "{word}: {}", last_error());
        assert!(last_error().contains(word), "{word}: {}", last_error());
        assert!(untouched(&out), "{word}: nothing written");
    }
    let bad = [0xffu8, 0xfe];
    let mut out = [RipeGrade::default()];
    // SAFETY: buffers of the lengths passed.
    unsafe {
        assert_eq!(
            ripe_grade(
                p,
                3,
                0.3,
                32,
                bad.as_ptr().cast(),
                2,
                &day,
                1,
                out.as_mut_ptr(),
                1
            ),
            RipeStatus::InvalidArgument
        );
        assert!(last_error().contains("UTF-8"));
        assert_eq!(
            ripe_grade(
                p,
                3,
                0.3,
                32,
                std::ptr::null(),
                0,
                std::ptr::null(),
                1,
                out.as_mut_ptr(),
                1
            ),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_grade(
                p,
                3,
                0.3,
                32,
                std::ptr::null(),
                0,
                &day,
                1,
                std::ptr::null_mut(),
                1
            ),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_grade(
                RipePreset { id: 9 },
                3,
                0.3,
                32,
                std::ptr::null(),
                0,
                &day,
                1,
                out.as_mut_ptr(),
                1
            ),
            RipeStatus::InvalidHandle
        );
        // No days: nothing to do, OK.
        assert_eq!(
            ripe_grade(
                p,
                3,
                0.3,
                32,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::Ok
        );
    }
    ripe_preset_free(p);
}
