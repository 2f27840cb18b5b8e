//! Ageing through the C ABI: clock, copies whole and by rectangle, dirty rectangles, seeding,
//! BUSY detection, bakes and their agreement with the live manager.

use super::last_error;
use crate::ageing::*;
use crate::preset::*;
use crate::status::RipeStatus;

const SIZE: u32 = 32;

/// The test fruit with p-systems that the C suite uses too (no built-in carries ageing yet).
pub(crate) const AGED_FRUIT: &str = include_str!("../../../../tests/c/aged_fruit.json");

fn aged_preset() -> RipePreset {
    let mut p = RipePreset::default();
    // SAFETY: live text, writable output.
    let st = unsafe { ripe_preset_load_json(AGED_FRUIT.as_ptr().cast(), AGED_FRUIT.len(), &mut p) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    p
}

fn new_manager(p: RipePreset) -> RipeAgeing {
    let mut a = RipeAgeing::default();
    // SAFETY: writable output.
    let st = unsafe { ripe_ageing_new(p, 9, SIZE, &mut a) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    a
}

fn info(a: RipeAgeing) -> RipeAgeingInfo {
    let mut i = RipeAgeingInfo::default();
    // SAFETY: writable output.
    assert_eq!(unsafe { ripe_ageing_info(a, &mut i) }, RipeStatus::Ok);
    i
}

fn albedo(a: RipeAgeing) -> Vec<u8> {
    let mut buf = vec![0u8; (SIZE * SIZE * 4) as usize];
    // SAFETY: `buf` holds the length passed.
    let st = unsafe { ripe_ageing_copy_albedo(a, std::ptr::null(), buf.as_mut_ptr(), buf.len()) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    buf
}

#[test]
fn the_clock_steps_seeks_and_checks_its_floats() {
    let p = aged_preset();
    let a = new_manager(p);
    let i0 = info(a);
    assert_eq!(i0.size, SIZE);
    assert!(i0.psystem_count > 0 && i0.end_days > i0.start_days && i0.time_step_days > 0.0);
    assert_eq!(ripe_ageing_step(a, 0.5), RipeStatus::Ok, "{}", last_error());
    let mut t = 0.0;
    // SAFETY: writable output.
    assert_eq!(unsafe { ripe_ageing_time(a, &mut t) }, RipeStatus::Ok);
    assert!((t - (i0.start_days + 0.5)).abs() < 1e-4, "{t}");
    for bad in [f32::NAN, f32::INFINITY, -1.0] {
        assert_eq!(
            ripe_ageing_step(a, bad),
            RipeStatus::InvalidArgument,
            "{bad}"
        );
    }
    assert_eq!(ripe_ageing_seek(a, f32::NAN), RipeStatus::InvalidArgument);
    assert!(last_error().contains("t_days"));
    // Seeking back and forth lands on the same bytes as stepping.
    let mid = i0.start_days + 2.0;
    assert_eq!(ripe_ageing_seek(a, mid), RipeStatus::Ok);
    let forward = albedo(a);
    assert_eq!(ripe_ageing_seek(a, i0.start_days), RipeStatus::Ok);
    assert_eq!(ripe_ageing_seek(a, mid), RipeStatus::Ok);
    assert_eq!(albedo(a), forward);
    // SAFETY: NULL is what is tested.
    assert_eq!(
        unsafe { ripe_ageing_time(a, std::ptr::null_mut()) },
        RipeStatus::NullPointer
    );
    assert_eq!(ripe_ageing_free(a), RipeStatus::Ok);
    assert_eq!(ripe_ageing_free(a), RipeStatus::Ok);
    assert_eq!(ripe_ageing_step(a, 0.1), RipeStatus::InvalidHandle);
    ripe_preset_free(p);
}

#[test]
fn rectangles_copy_the_same_texels_as_the_whole() {
    let p = aged_preset();
    let a = new_manager(p);
    assert_eq!(ripe_ageing_step(a, 3.0), RipeStatus::Ok);
    let whole = albedo(a);
    let r = RipeRect {
        x: 5,
        y: 7,
        w: 9,
        h: 4,
    };
    let mut part = vec![0u8; 9 * 4 * 4];
    let mut h_whole = vec![0u16; (SIZE * SIZE) as usize];
    let mut h_part = vec![0u16; 36];
    let mut d_part = vec![0u8; 36];
    // SAFETY: buffers hold the lengths passed.
    unsafe {
        assert_eq!(
            ripe_ageing_copy_albedo(a, &r, part.as_mut_ptr(), part.len()),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_ageing_copy_height(a, std::ptr::null(), h_whole.as_mut_ptr(), h_whole.len()),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_ageing_copy_height(a, &r, h_part.as_mut_ptr(), 36),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_ageing_copy_defect_mask(a, &r, d_part.as_mut_ptr(), 36),
            RipeStatus::Ok
        );
        // Too small, outside, NULL, misaligned.
        assert_eq!(
            ripe_ageing_copy_albedo(a, &r, part.as_mut_ptr(), part.len() - 1),
            RipeStatus::BufferTooSmall
        );
        let outside = RipeRect {
            x: SIZE - 2,
            y: 0,
            w: 3,
            h: 1,
        };
        assert_eq!(
            ripe_ageing_copy_albedo(a, &outside, part.as_mut_ptr(), part.len()),
            RipeStatus::InvalidArgument
        );
        assert!(last_error().contains("rect"));
        let huge = RipeRect {
            x: u32::MAX,
            y: 0,
            w: 2,
            h: 1,
        };
        assert_eq!(
            ripe_ageing_copy_albedo(a, &huge, part.as_mut_ptr(), part.len()),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_ageing_copy_height(a, &r, std::ptr::null_mut(), 36),
            RipeStatus::NullPointer
        );
        let odd = h_part.as_mut_ptr().cast::<u8>().add(1).cast::<u16>();
        assert_eq!(
            ripe_ageing_copy_height(a, &r, odd, 30),
            RipeStatus::InvalidArgument
        );
    }
    for y in 0..4usize {
        let src = ((7 + y) * SIZE as usize + 5) * 4;
        assert_eq!(
            &part[y * 36..(y + 1) * 36],
            &whole[src..src + 36],
            "row {y}"
        );
        let hs = (7 + y) * SIZE as usize + 5;
        assert_eq!(&h_part[y * 9..(y + 1) * 9], &h_whole[hs..hs + 9]);
    }
    ripe_ageing_free(a);
    ripe_preset_free(p);
}

#[test]
fn dirty_rectangles_are_taken_once() {
    let p = aged_preset();
    let a = new_manager(p);
    let (mut r, mut changed) = (RipeRect::default(), 9u8);
    // SAFETY: writable outputs; NULL is what is tested.
    unsafe {
        assert_eq!(
            ripe_ageing_take_dirty(a, &mut r, &mut changed),
            RipeStatus::Ok
        );
        assert_eq!(ripe_ageing_seek(a, info(a).end_days), RipeStatus::Ok);
        assert_eq!(
            ripe_ageing_take_dirty(a, &mut r, &mut changed),
            RipeStatus::Ok
        );
        assert_eq!(changed, 1, "a whole run changes something");
        assert!(r.w > 0 && r.h > 0 && r.x + r.w <= SIZE && r.y + r.h <= SIZE);
        assert_eq!(
            ripe_ageing_take_dirty(a, &mut r, &mut changed),
            RipeStatus::Ok
        );
        assert_eq!((changed, r), (0, RipeRect::default()));
        assert_eq!(
            ripe_ageing_take_dirty(a, std::ptr::null_mut(), &mut changed),
            RipeStatus::NullPointer
        );
    }
    ripe_ageing_free(a);
    ripe_preset_free(p);
}

#[test]
fn dirty_rectangles_per_chart_are_taken_once_and_bad_input_is_reported() {
    let p = aged_preset();
    let a = new_manager(p);
    let mut max = 0usize;
    // SAFETY: writable outputs and buffers of the lengths passed; NULL is what is tested.
    unsafe {
        assert_eq!(ripe_ageing_max_dirty_rects(a, &mut max), RipeStatus::Ok);
        assert!(max >= 2, "a chart and the outside at least: {max}");
        assert_eq!(
            ripe_ageing_max_dirty_rects(a, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        let mut rects = vec![RipeRect::default(); max];
        let mut n = 77usize;
        // Too small a buffer, NULL buffer, NULL count: nothing written, nothing forgotten.
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), max - 1, &mut n),
            RipeStatus::BufferTooSmall
        );
        assert!(last_error().contains("out_rects"), "{}", last_error());
        assert_eq!(n, 77);
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, std::ptr::null_mut(), max, &mut n),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, std::ptr::null_mut(), 0, &mut n),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), max, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(n, 77);
        // A new manager is composited whole: one rectangle, the texture.
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), max, &mut n),
            RipeStatus::Ok
        );
        assert_eq!(n, 1);
        assert_eq!(
            rects[0],
            RipeRect {
                x: 0,
                y: 0,
                w: SIZE,
                h: SIZE
            }
        );
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), max, &mut n),
            RipeStatus::Ok
        );
        assert_eq!(n, 0, "taken once");
        // Single steps composite the touched texels: rectangles inside the texture, disjoint,
        // whose union is what ripe_ageing_take_dirty reports for the same changes.
        let mut seen = 0;
        for _ in 0..40 {
            assert_eq!(ripe_ageing_step(a, info(a).time_step_days), RipeStatus::Ok);
            assert_eq!(
                ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), max, &mut n),
                RipeStatus::Ok
            );
            assert!(n <= max);
            let got = &rects[..n];
            for (k, r) in got.iter().enumerate() {
                assert!(
                    r.w > 0 && r.h > 0 && r.x + r.w <= SIZE && r.y + r.h <= SIZE,
                    "{r:?}"
                );
                for o in &got[k + 1..] {
                    let apart = r.x + r.w <= o.x
                        || o.x + o.w <= r.x
                        || r.y + r.h <= o.y
                        || o.y + o.h <= r.y;
                    assert!(apart, "{r:?} overlaps {o:?}");
                }
            }
            seen += n;
            let (mut r, mut changed) = (RipeRect::default(), 9u8);
            assert_eq!(
                ripe_ageing_take_dirty(a, &mut r, &mut changed),
                RipeStatus::Ok
            );
            assert_eq!(changed, 0, "the rectangles' take forgot the union too");
        }
        assert!(seen > 0, "40 steps changed something");
    }
    ripe_ageing_free(a);
    let mut n = 0usize;
    let mut rects = [RipeRect::default(); 8];
    // SAFETY: writable outputs.
    unsafe {
        assert_eq!(
            ripe_ageing_max_dirty_rects(a, &mut n),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_ageing_take_dirty_rects(a, rects.as_mut_ptr(), 8, &mut n),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_ageing_take_dirty_rects(RipeAgeing::default(), rects.as_mut_ptr(), 8, &mut n),
            RipeStatus::InvalidHandle
        );
    }
    ripe_preset_free(p);
}

#[test]
fn psystems_are_named_and_seeded_by_name() {
    let p = aged_preset();
    let a = new_manager(p);
    let mut n = 0;
    // SAFETY: count query.
    assert_eq!(
        unsafe { ripe_ageing_psystem_name(a, 0, std::ptr::null_mut(), 0, &mut n) },
        RipeStatus::Ok
    );
    let mut name = vec![0u8; n];
    // SAFETY: `name` holds `n` bytes.
    assert_eq!(
        unsafe { ripe_ageing_psystem_name(a, 0, name.as_mut_ptr().cast(), n, &mut n) },
        RipeStatus::Ok
    );
    name.pop();
    let count = info(a).psystem_count as usize;
    // SAFETY: live inputs.
    unsafe {
        assert_eq!(
            ripe_ageing_psystem_name(a, count, std::ptr::null_mut(), 0, &mut n),
            RipeStatus::InvalidArgument
        );
        let before = albedo(a);
        let st = ripe_ageing_seed(a, name.as_ptr().cast(), name.len(), 0.5, 0.5, 0.02);
        assert_eq!(st, RipeStatus::Ok, "{}", last_error());
        assert_eq!(ripe_ageing_step(a, 0.01), RipeStatus::Ok);
        assert_ne!(albedo(a), before, "seeding shows at once");
        assert_eq!(
            ripe_ageing_seed(a, b"nope".as_ptr().cast(), 4, 0.5, 0.5, 0.01),
            RipeStatus::UnknownName
        );
        assert!(last_error().contains("nope"));
        for (u, v, r) in [
            (f32::NAN, 0.5, 0.01),
            (0.5, 1.5, 0.01),
            (0.5, 0.5, -1.0),
            (0.5, 0.5, 1.0),
        ] {
            assert_eq!(
                ripe_ageing_seed(a, name.as_ptr().cast(), name.len(), u, v, r),
                RipeStatus::InvalidArgument
            );
        }
        assert_eq!(
            ripe_ageing_seed(a, std::ptr::null(), 3, 0.5, 0.5, 0.01),
            RipeStatus::NullPointer
        );
    }
    ripe_ageing_free(a);
    ripe_preset_free(p);
}

#[test]
fn a_manager_in_use_by_another_thread_is_busy() {
    let p = aged_preset();
    let a = new_manager(p);
    let entry = MANAGERS.get(a.id).expect("live");
    let inside = std::sync::Barrier::new(2);
    let release = std::sync::Barrier::new(2);
    std::thread::scope(|s| {
        s.spawn(|| {
            entry
                .with(|_| {
                    inside.wait();
                    release.wait();
                    Ok(())
                })
                .expect("holder");
        });
        inside.wait();
        assert_eq!(ripe_ageing_step(a, 0.1), RipeStatus::Busy);
        assert!(last_error().contains("another thread"));
        let mut t = 0.0;
        // SAFETY: writable output.
        assert_eq!(unsafe { ripe_ageing_time(a, &mut t) }, RipeStatus::Busy);
        let mut buf = vec![0u8; 16];
        // SAFETY: `buf` holds 16 bytes.
        assert_eq!(
            unsafe { ripe_ageing_copy_defect_mask(a, std::ptr::null(), buf.as_mut_ptr(), 16) },
            RipeStatus::Busy
        );
        release.wait();
    });
    assert_eq!(ripe_ageing_step(a, 0.1), RipeStatus::Ok);
    ripe_ageing_free(a);
    ripe_preset_free(p);
}

#[test]
fn a_bake_composites_what_the_live_manager_shows() {
    let p = aged_preset();
    let a = new_manager(p);
    let mut b = RipeBake::default();
    // SAFETY: writable outputs.
    unsafe {
        assert_eq!(
            ripe_bake_new(p, 9, SIZE, &mut b),
            RipeStatus::Ok,
            "{}",
            last_error()
        );
    }
    let bi = {
        let mut i = RipeAgeingInfo::default();
        // SAFETY: writable output.
        assert_eq!(unsafe { ripe_bake_info(b, &mut i) }, RipeStatus::Ok);
        i
    };
    assert_eq!(bi.size, SIZE);
    assert!(bi.time_quantum_days > 0.0);
    let t = bi.start_days + 0.6 * (bi.end_days - bi.start_days);
    assert_eq!(ripe_ageing_seek(a, t), RipeStatus::Ok);
    let live = albedo(a);
    let sim = info(a).sim_time_days;
    let n = (SIZE * SIZE) as usize;
    let (mut alb, mut hei, mut def) = (vec![1u8; 4 * n], vec![1u16; n], vec![1u8; n]);
    // SAFETY: buffers hold the lengths passed; NULL is what is tested.
    unsafe {
        let st = ripe_bake_composite(
            b,
            sim,
            alb.as_mut_ptr(),
            alb.len(),
            hei.as_mut_ptr(),
            n,
            def.as_mut_ptr(),
            n,
        );
        assert_eq!(st, RipeStatus::Ok, "{}", last_error());
        assert_eq!(alb, live, "baked and live agree byte for byte");
        let before = alb.clone();
        assert_eq!(
            ripe_bake_composite(
                b,
                f32::NAN,
                alb.as_mut_ptr(),
                alb.len(),
                hei.as_mut_ptr(),
                n,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_bake_composite(
                b,
                sim,
                alb.as_mut_ptr(),
                alb.len() - 1,
                hei.as_mut_ptr(),
                n,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_bake_composite(
                b,
                sim,
                alb.as_mut_ptr(),
                alb.len(),
                std::ptr::null_mut(),
                n,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::NullPointer
        );
        assert_eq!(alb, before, "nothing written on failure");
        // Maps and ramps for a shader.
        let mut arr16 = vec![0u16; n];
        let mut arr32 = vec![0f32; n];
        let mut dep16 = vec![0u16; n];
        let mut dep32 = vec![0f32; n];
        assert_eq!(
            ripe_bake_copy_arrival_u16(b, 0, arr16.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_bake_copy_arrival_f32(b, 0, arr32.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_bake_copy_departure_u16(b, 0, dep16.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_bake_copy_departure_f32(b, 0, dep32.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        for k in 0..n {
            assert_eq!(arr16[k] == u16::MAX, arr32[k].is_infinite(), "texel {k}");
        }
        assert!(
            arr32.iter().any(|t| t.is_finite()),
            "the first p-system covers something"
        );
        // "pit" (index 1) has no transition: its departure maps are written, all "never".
        dep16.fill(0);
        dep32.fill(0.0);
        assert_eq!(
            ripe_bake_copy_departure_u16(b, 1, dep16.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert_eq!(
            ripe_bake_copy_departure_f32(b, 1, dep32.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert!(
            dep16.iter().all(|&q| q == u16::MAX),
            "u16 departures of pit"
        );
        assert!(
            dep32.iter().all(|t| *t == f32::INFINITY),
            "f32 departures of pit"
        );
        assert_eq!(
            ripe_bake_copy_departure_f32(b, 1, dep32.as_mut_ptr(), n - 1),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_bake_copy_arrival_u16(b, bi.psystem_count, arr16.as_mut_ptr(), n),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_bake_copy_arrival_f32(b, 0, arr32.as_mut_ptr(), n - 1),
            RipeStatus::BufferTooSmall
        );
        // Coverage: what the shader multiplies the ramp's opacity by; the core's own map.
        let mut cov = vec![7u8; n];
        assert_eq!(
            ripe_bake_copy_coverage_u8(b, 0, cov.as_mut_ptr(), n),
            RipeStatus::Ok
        );
        assert!(
            arr32.iter().zip(&cov).any(|(t, c)| t.is_finite() && *c > 0),
            "covered texels have coverage"
        );
        let before_cov = cov.clone();
        assert_eq!(
            ripe_bake_copy_coverage_u8(b, 0, cov.as_mut_ptr(), n - 1),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_bake_copy_coverage_u8(b, bi.psystem_count, cov.as_mut_ptr(), n),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_bake_copy_coverage_u8(b, 0, std::ptr::null_mut(), n),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_bake_copy_coverage_u8(RipeBake { id: 12345 }, 0, cov.as_mut_ptr(), n),
            RipeStatus::InvalidHandle
        );
        assert_eq!(cov, before_cov, "nothing written on failure");
        let mut rgba = vec![0u8; 4 * RIPE_RAMP_LEN as usize];
        let mut hmm = vec![0f32; RIPE_RAMP_LEN as usize];
        let mut dur = -1.0;
        assert_eq!(
            ripe_bake_copy_ramp(
                b,
                0,
                rgba.as_mut_ptr(),
                rgba.len(),
                hmm.as_mut_ptr(),
                hmm.len(),
                &mut dur
            ),
            RipeStatus::Ok
        );
        assert!(dur >= 0.0);
        assert_eq!(
            ripe_bake_copy_ramp(
                b,
                0,
                rgba.as_mut_ptr(),
                rgba.len(),
                hmm.as_mut_ptr(),
                hmm.len() - 1,
                &mut dur
            ),
            RipeStatus::BufferTooSmall
        );
        let mut len = 0;
        assert_eq!(
            ripe_bake_psystem_name(b, 0, std::ptr::null_mut(), 0, &mut len),
            RipeStatus::Ok
        );
        let mut name = vec![0u8; len];
        assert_eq!(
            ripe_bake_psystem_name(b, 0, name.as_mut_ptr().cast(), len, &mut len),
            RipeStatus::Ok
        );
        assert_eq!(name, b"blotch\0");
        assert_eq!(
            ripe_bake_psystem_name(
                b,
                bi.psystem_count as usize,
                std::ptr::null_mut(),
                0,
                &mut len
            ),
            RipeStatus::InvalidArgument
        );
        let mut base = vec![0u8; 4 * n];
        assert_eq!(
            ripe_bake_copy_base_albedo(b, base.as_mut_ptr(), base.len()),
            RipeStatus::Ok
        );
        // A bake of the live run (with its seeds) agrees too.
        let mut b2 = RipeBake::default();
        assert_eq!(ripe_bake_from_ageing(a, &mut b2), RipeStatus::Ok);
        let mut alb2 = vec![0u8; 4 * n];
        assert_eq!(
            ripe_bake_composite(
                b2,
                sim,
                alb2.as_mut_ptr(),
                alb2.len(),
                hei.as_mut_ptr(),
                n,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::Ok
        );
        assert_eq!(alb2, live);
        ripe_bake_free(b2);
    }
    assert_eq!(ripe_bake_free(b), RipeStatus::Ok);
    assert_eq!(ripe_bake_free(b), RipeStatus::Ok);
    let mut i = RipeAgeingInfo::default();
    // SAFETY: writable output.
    assert_eq!(
        unsafe { ripe_bake_info(b, &mut i) },
        RipeStatus::InvalidHandle
    );
    ripe_ageing_free(a);
    ripe_preset_free(p);
}

#[test]
fn ramp_len_matches_the_core() {
    assert_eq!(RIPE_RAMP_LEN as usize, ripe::stages::ageing::RAMP_LEN);
}

#[test]
fn bad_sizes_and_handles_are_reported() {
    let p = aged_preset();
    let mut a = RipeAgeing { id: 3 };
    let mut b = RipeBake { id: 4 };
    // SAFETY: writable outputs; NULL is what is tested.
    unsafe {
        assert_eq!(
            ripe_ageing_new(p, 1, 0, &mut a),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_ageing_new(p, 1, 1 << 20, &mut a),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_ageing_new(p, 1, SIZE, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(ripe_bake_new(p, 1, 3, &mut b), RipeStatus::InvalidArgument);
        assert_eq!(
            ripe_ageing_new(RipePreset { id: 0 }, 1, SIZE, &mut a),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_bake_from_ageing(RipeAgeing { id: p.id }, &mut b),
            RipeStatus::InvalidHandle
        );
    }
    assert_eq!((a.id, b.id), (3, 4));
    ripe_preset_free(p);
}

#[test]
fn items_from_shared_prep_equal_items_from_the_preset() {
    let p = aged_preset();
    let mut prep = RipeAgeingPrep::default();
    // SAFETY: writable outputs; buffers sized as passed.
    unsafe {
        assert_eq!(
            ripe_ageing_prep_new(p, SIZE, &mut prep),
            RipeStatus::Ok,
            "{}",
            last_error()
        );
        assert_eq!(
            ripe_ageing_prep_new(p, 3, &mut RipeAgeingPrep::default()),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_ageing_prep_new(p, 1 << 20, &mut RipeAgeingPrep::default()),
            RipeStatus::InvalidArgument
        );
        let mut shared = RipeAgeing::default();
        assert_eq!(
            ripe_ageing_new_from_prep(prep, 9, &mut shared),
            RipeStatus::Ok
        );
        let mut b = RipeBake::default();
        assert_eq!(ripe_bake_new_from_prep(prep, 9, &mut b), RipeStatus::Ok);
        // Freeing the prep leaves what was made from it working.
        assert_eq!(ripe_ageing_prep_free(prep), RipeStatus::Ok);
        assert_eq!(ripe_ageing_prep_free(prep), RipeStatus::Ok);
        assert_eq!(
            ripe_ageing_new_from_prep(prep, 9, &mut shared),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_bake_new_from_prep(prep, 9, &mut b),
            RipeStatus::InvalidHandle
        );
        let own = new_manager(p);
        for a in [shared, own] {
            assert_eq!(ripe_ageing_seek(a, 4.0), RipeStatus::Ok);
        }
        assert_eq!(albedo(shared), albedo(own));
        let n = (SIZE * SIZE) as usize;
        let (mut alb, mut hei) = (vec![0u8; 4 * n], vec![0u16; n]);
        let sim = info(own).sim_time_days;
        assert_eq!(
            ripe_bake_composite(
                b,
                sim,
                alb.as_mut_ptr(),
                alb.len(),
                hei.as_mut_ptr(),
                n,
                std::ptr::null_mut(),
                0
            ),
            RipeStatus::Ok
        );
        assert_eq!(alb, albedo(own));
        ripe_bake_free(b);
        ripe_ageing_free(shared);
        ripe_ageing_free(own);
    }
    ripe_preset_free(p);
}

fn shelf_of_two() -> (RipeShelf, [RipeBake; 2]) {
    let p = aged_preset();
    let mut prep = RipeAgeingPrep::default();
    // SAFETY: writable outputs.
    unsafe {
        assert_eq!(ripe_ageing_prep_new(p, SIZE * 2, &mut prep), RipeStatus::Ok);
    }
    let mut bakes = [RipeBake::default(); 2];
    for (i, b) in bakes.iter_mut().enumerate() {
        // SAFETY: writable output.
        let st = unsafe { ripe_bake_new_from_prep(prep, 5 + i as u64, b) };
        assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    }
    assert_eq!(ripe_ageing_prep_free(prep), RipeStatus::Ok);
    let mut s = RipeShelf::default();
    // SAFETY: two live handles, writable output.
    let st = unsafe { ripe_shelf_new(bakes.as_ptr(), 2, 2, &mut s) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    (s, bakes)
}

#[test]
fn a_shelf_seeds_on_its_workers_and_hands_out_tiles() {
    let (s, bakes) = shelf_of_two();
    for b in bakes {
        assert_eq!(
            ripe_bake_free(b),
            RipeStatus::Ok,
            "the shelf keeps what it needs"
        );
    }
    let name = "bruise";
    assert_eq!(ripe_shelf_advance(s, 2.0), RipeStatus::Ok);
    // SAFETY: live text.
    let st = unsafe { ripe_shelf_seed(s, 1, name.as_ptr().cast(), name.len(), 0.5, 0.5, 0.01) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    assert_eq!(ripe_shelf_set_priority(s, 0, 0.0), RipeStatus::Ok);
    assert_eq!(ripe_shelf_wait_idle(s), RipeStatus::Ok);
    let mut n = 0u32;
    // SAFETY: writable output.
    assert_eq!(
        unsafe { ripe_shelf_collect(s, 1 << 20, &mut n) },
        RipeStatus::Ok
    );
    assert!(n > 0, "the bruise's tiles");
    let mut t = RipeShelfTile::default();
    // SAFETY: writable output.
    assert_eq!(
        unsafe { ripe_shelf_tile_info(s, 0, &mut t) },
        RipeStatus::Ok
    );
    assert_eq!(t.item, 1);
    assert!(t.rect.w > 0 && t.rect.h > 0 && t.sim_time_days <= 2.0 + 1e-4);
    let texels = (t.rect.w * t.rect.h) as usize;
    let (mut a, mut h) = (vec![0u8; texels * 4], vec![0u16; texels]);
    // SAFETY: buffers of the lengths passed.
    let st =
        unsafe { ripe_shelf_copy_tile(s, 0, a.as_mut_ptr(), a.len(), h.as_mut_ptr(), h.len()) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    assert!(h.iter().any(|&v| v != 32768), "the bruise sinks");
    // Either output may be skipped.
    // SAFETY: NULL with length 0 skips.
    let st =
        unsafe { ripe_shelf_copy_tile(s, 0, a.as_mut_ptr(), a.len(), std::ptr::null_mut(), 0) };
    assert_eq!(st, RipeStatus::Ok);
    let mut stats = RipeShelfStats::default();
    // SAFETY: writable output.
    assert_eq!(unsafe { ripe_shelf_stats(s, &mut stats) }, RipeStatus::Ok);
    assert_eq!((stats.items, stats.threads, stats.collected), (2, 2, n));
    assert!(stats.frame == 1 && stats.worker_ns > 0);
    assert_eq!(ripe_shelf_free(s), RipeStatus::Ok);
    assert_eq!(ripe_shelf_free(s), RipeStatus::Ok, "twice is fine");
}

#[test]
fn every_shelf_call_reports_bad_input() {
    let (s, bakes) = shelf_of_two();
    let null = std::ptr::null_mut();
    let mut out = RipeShelf::default();
    // SAFETY: each call gets NULL or live memory of the length passed.
    unsafe {
        assert_eq!(
            ripe_shelf_new(bakes.as_ptr(), 2, 2, null),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_shelf_new(std::ptr::null(), 2, 2, &mut out),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_shelf_new(bakes.as_ptr(), 0, 2, &mut out),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_new(bakes.as_ptr(), 2, 0, &mut out),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_new(bakes.as_ptr(), 2, 17, &mut out),
            RipeStatus::InvalidArgument
        );
        let stale = [bakes[0], RipeBake { id: 12345 }];
        assert_eq!(
            ripe_shelf_new(stale.as_ptr(), 2, 1, &mut out),
            RipeStatus::InvalidHandle
        );
        assert!(last_error().contains("bakes[1]"), "{}", last_error());
    }
    assert_eq!(out, RipeShelf::default(), "nothing written on failure");
    assert_eq!(
        ripe_shelf_set_priority(s, 2, 1.0),
        RipeStatus::InvalidArgument
    );
    assert_eq!(
        ripe_shelf_set_priority(s, 0, -1.0),
        RipeStatus::InvalidArgument
    );
    assert_eq!(
        ripe_shelf_set_priority(s, 0, f32::NAN),
        RipeStatus::InvalidArgument
    );
    assert_eq!(
        ripe_shelf_set_day_offset(s, 2, 1.0),
        RipeStatus::InvalidArgument
    );
    assert!(last_error().contains("item"), "{}", last_error());
    assert_eq!(
        ripe_shelf_set_day_offset(s, 0, f32::NAN),
        RipeStatus::InvalidArgument
    );
    assert!(last_error().contains("offset_days"), "{}", last_error());
    assert_eq!(ripe_shelf_set_day_offset(s, 0, 0.0), RipeStatus::Ok);
    assert_eq!(
        ripe_shelf_advance(s, f32::INFINITY),
        RipeStatus::InvalidArgument
    );
    let name = "bruise";
    let nope = "nope";
    // SAFETY: NULL or live text of the length passed.
    unsafe {
        assert_eq!(
            ripe_shelf_seed(s, 0, std::ptr::null(), 3, 0.5, 0.5, 0.0),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_shelf_seed(s, 9, name.as_ptr().cast(), 6, 0.5, 0.5, 0.0),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_seed(s, 0, nope.as_ptr().cast(), 4, 0.5, 0.5, 0.0),
            RipeStatus::UnknownName
        );
        assert_eq!(
            ripe_shelf_seed(s, 0, name.as_ptr().cast(), 6, f32::NAN, 0.5, 0.0),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_seed(s, 0, name.as_ptr().cast(), 6, 0.5, 0.5, 1.0),
            RipeStatus::InvalidArgument
        );
        let bad_utf8 = [0xffu8, 0xfe];
        assert_eq!(
            ripe_shelf_seed(s, 0, bad_utf8.as_ptr().cast(), 2, 0.5, 0.5, 0.0),
            RipeStatus::InvalidArgument
        );
    }
    let mut n = 7u32;
    let mut t = RipeShelfTile::default();
    let mut st = RipeShelfStats::default();
    let mut a = [0u8; 8];
    // SAFETY: NULL or live memory of the length passed.
    unsafe {
        assert_eq!(
            ripe_shelf_collect(s, 1 << 20, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_shelf_collect(s, 100, &mut n),
            RipeStatus::InvalidArgument
        );
        assert_eq!(n, 7, "nothing written on failure");
        assert_eq!(ripe_shelf_collect(s, 1 << 20, &mut n), RipeStatus::Ok);
        assert_eq!(n, 0, "no events, no tiles");
        assert_eq!(
            ripe_shelf_tile_info(s, 0, &mut t),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_tile_info(s, 0, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
        assert_eq!(
            ripe_shelf_copy_tile(s, 0, a.as_mut_ptr(), 8, std::ptr::null_mut(), 0),
            RipeStatus::InvalidArgument
        );
        assert_eq!(
            ripe_shelf_stats(s, std::ptr::null_mut()),
            RipeStatus::NullPointer
        );
    }
    // A tile too big for the buffers.
    assert_eq!(ripe_shelf_advance(s, 1.0), RipeStatus::Ok);
    // SAFETY: live text; writable outputs of the lengths passed.
    unsafe {
        assert_eq!(
            ripe_shelf_seed(s, 0, name.as_ptr().cast(), 6, 0.2, 0.5, 0.005),
            RipeStatus::Ok
        );
        assert_eq!(ripe_shelf_wait_idle(s), RipeStatus::Ok);
        assert_eq!(ripe_shelf_collect(s, 1 << 20, &mut n), RipeStatus::Ok);
        assert!(n > 0);
        let mut h = [0u16; 2];
        assert_eq!(
            ripe_shelf_copy_tile(s, 0, a.as_mut_ptr(), 8, std::ptr::null_mut(), 0),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_shelf_copy_tile(s, 0, std::ptr::null_mut(), 0, h.as_mut_ptr(), 2),
            RipeStatus::BufferTooSmall
        );
        assert_eq!(
            ripe_shelf_copy_tile(s, 0, std::ptr::null_mut(), 8, std::ptr::null_mut(), 0),
            RipeStatus::NullPointer
        );
    }
    assert_eq!(ripe_shelf_free(s), RipeStatus::Ok);
    let gone = s;
    assert_eq!(ripe_shelf_advance(gone, 1.0), RipeStatus::InvalidHandle);
    assert_eq!(ripe_shelf_wait_idle(gone), RipeStatus::InvalidHandle);
    assert_eq!(
        ripe_shelf_set_priority(gone, 0, 1.0),
        RipeStatus::InvalidHandle
    );
    // SAFETY: writable outputs.
    unsafe {
        assert_eq!(
            ripe_shelf_collect(gone, 1 << 20, &mut n),
            RipeStatus::InvalidHandle
        );
        assert_eq!(ripe_shelf_stats(gone, &mut st), RipeStatus::InvalidHandle);
        assert_eq!(
            ripe_shelf_tile_info(gone, 0, &mut t),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_shelf_copy_tile(gone, 0, a.as_mut_ptr(), 8, std::ptr::null_mut(), 0),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_shelf_seed(gone, 0, name.as_ptr().cast(), 6, 0.5, 0.5, 0.0),
            RipeStatus::InvalidHandle
        );
    }
    assert_eq!(ripe_shelf_free(RipeShelf::default()), RipeStatus::Ok);
    for b in bakes {
        ripe_bake_free(b);
    }
}

struct BakeLog {
    caller: std::thread::ThreadId,
    calls: Vec<(u32, u32)>,
    off_thread: bool,
    /// Answer 0 once `done` reaches this.
    cancel_at: u32,
}

unsafe extern "C" fn bake_progress(user_data: *mut libc::c_void, done: u32, total: u32) -> u8 {
    // SAFETY: the test passes a `*mut BakeLog` that outlives the bake call.
    let log = unsafe { &mut *user_data.cast::<BakeLog>() };
    log.off_thread |= std::thread::current().id() != log.caller;
    log.calls.push((done, total));
    u8::from(done < log.cancel_at)
}

fn bake_bytes(b: RipeBake, t: f32) -> Vec<u8> {
    let n = (SIZE * SIZE) as usize;
    let (mut alb, mut hei) = (vec![0u8; 4 * n], vec![0u16; n]);
    // SAFETY: buffers of the lengths passed.
    let st = unsafe {
        ripe_bake_composite(
            b,
            t,
            alb.as_mut_ptr(),
            alb.len(),
            hei.as_mut_ptr(),
            n,
            std::ptr::null_mut(),
            0,
        )
    };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    alb.extend(hei.iter().flat_map(|h| h.to_le_bytes()));
    alb
}

#[test]
fn a_bake_with_progress_reports_on_the_callers_thread_and_cancels() {
    let p = aged_preset();
    let mut prep = RipeAgeingPrep::default();
    // SAFETY: writable outputs; `log` outlives each call that gets it.
    unsafe {
        assert_eq!(ripe_ageing_prep_new(p, SIZE, &mut prep), RipeStatus::Ok);
        let mut plain = RipeBake::default();
        assert_eq!(ripe_bake_new_from_prep(prep, 9, &mut plain), RipeStatus::Ok);
        let mut log = BakeLog {
            caller: std::thread::current().id(),
            calls: Vec::new(),
            off_thread: false,
            cancel_at: u32::MAX,
        };
        let mut b = RipeBake::default();
        let st = ripe_bake_new_from_prep_with_progress(
            prep,
            9,
            Some(bake_progress),
            (&raw mut log).cast(),
            &mut b,
        );
        assert_eq!(st, RipeStatus::Ok, "{}", last_error());
        assert!(!log.off_thread, "progress must come on the caller's thread");
        let total = log.calls[0].1;
        assert!(total > 10, "{:?}", log.calls);
        assert_eq!(log.calls.first(), Some(&(0, total)));
        assert_eq!(log.calls.last(), Some(&(total, total)));
        assert!(
            log.calls
                .windows(2)
                .all(|w| w[0].0 < w[1].0 && w[1].1 == total)
        );
        for t in [0.0f32, 2.5, 9.0] {
            assert_eq!(bake_bytes(b, t), bake_bytes(plain, t), "t = {t}");
        }
        // NULL progress: a plain bake.
        let mut quiet = RipeBake::default();
        assert_eq!(
            ripe_bake_new_from_prep_with_progress(prep, 9, None, std::ptr::null_mut(), &mut quiet),
            RipeStatus::Ok
        );
        assert_eq!(bake_bytes(quiet, 4.0), bake_bytes(plain, 4.0));
        // Cancelled half-way: CANCELLED, no handle written, soon after the answer.
        let mut log = BakeLog {
            caller: std::thread::current().id(),
            calls: Vec::new(),
            off_thread: false,
            cancel_at: total / 2,
        };
        let mut none = RipeBake { id: 77 };
        let st = ripe_bake_new_from_prep_with_progress(
            prep,
            9,
            Some(bake_progress),
            (&raw mut log).cast(),
            &mut none,
        );
        assert_eq!(st, RipeStatus::Cancelled, "{}", last_error());
        assert_eq!(none.id, 77, "no handle on cancel");
        // (How far the worker got before the answer is a race here; the core test shows no
        // step runs after a cancel.) Cancelled at the first report: no work at all.
        let mut log = BakeLog {
            caller: std::thread::current().id(),
            calls: Vec::new(),
            off_thread: false,
            cancel_at: 0,
        };
        let st = ripe_bake_new_from_prep_with_progress(
            prep,
            9,
            Some(bake_progress),
            (&raw mut log).cast(),
            &mut none,
        );
        assert_eq!(st, RipeStatus::Cancelled, "{}", last_error());
        assert_eq!((none.id, log.calls.as_slice()), (77, &[(0, total)][..]));
        // Bad input.
        assert_eq!(
            ripe_bake_new_from_prep_with_progress(
                RipeAgeingPrep { id: 999_999 },
                9,
                None,
                std::ptr::null_mut(),
                &mut none
            ),
            RipeStatus::InvalidHandle
        );
        assert_eq!(
            ripe_bake_new_from_prep_with_progress(
                prep,
                9,
                None,
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            RipeStatus::NullPointer
        );
        for h in [plain, b, quiet] {
            ripe_bake_free(h);
        }
        ripe_ageing_prep_free(prep);
    }
    ripe_preset_free(p);
}
