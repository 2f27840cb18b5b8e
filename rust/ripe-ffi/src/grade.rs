//! Calibrated deformity levels and grading classes through the C ABI: the item of level k of N
//! for a seed (`ripe::stages::shape::levels`), and an item's class under its species' marketing
//! standard at given days (`ripe::grading`), so a host can show "level 3 of 4" or "bananas at the
//! first day of Class II" reproducibly.

use libc::c_char;

use crate::args;
use crate::boundary::guard;
use crate::mesh::check_deformity;
use crate::preset::{RipePreset, preset};
use crate::status::{Failure, FfiResult, RipeStatus};

/// `RipeGrade` class: "Extra" Class.
pub const RIPE_CLASS_EXTRA: u32 = 0;
/// `RipeGrade` class: Class I.
pub const RIPE_CLASS_I: u32 = 1;
/// `RipeGrade` class: Class II.
pub const RIPE_CLASS_II: u32 = 2;
/// `RipeGrade` class: meets none of the classes.
pub const RIPE_CLASS_OUT_OF_GRADE: u32 = 3;

/// Most days one `ripe_grade` call grades.
pub const RIPE_MAX_GRADE_DAYS: u32 = 4096;

/// The item found for a calibrated level: what replays it without the level machinery
/// (`ripe_mesh_generate(preset, item_seed, deformity, ...)` gives its meshes).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeLevelItem {
    /// The seed asked for.
    pub seed: u64,
    /// The seed the item is generated with (the asked seed redrawn `redraw` times).
    pub item_seed: u64,
    /// Which redraw gave the item (0: the seed itself).
    pub redraw: u32,
    /// The level asked for, `1..=levels` (1 the most standard).
    pub level: u32,
    /// How many levels.
    pub levels: u32,
    /// The effective deformity, in `[0, 1]`.
    pub deformity: f32,
    /// The item's shape deviation (as `RipeMeshInfo`'s; scale-free, see `ripe.h` of meshes).
    pub deviation: f32,
    /// The level's deviation band, lowest value.
    pub band_lo: f32,
    /// The level's deviation band, highest value (`INFINITY` for the top level).
    pub band_hi: f32,
}

/// An item's grade at one day under its species' standard.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeGrade {
    /// The day graded.
    pub day: f32,
    /// The item's size in mm under the standard's measure (diameter or length).
    pub size_mm: f32,
    /// The class (`RIPE_CLASS_*`): the worst of the skin, size and shape classes (the stalk is
    /// taken as intact).
    pub class_: u32,
    /// The class from the skin defects alone.
    pub skin_class: u32,
    /// The class from the size alone.
    pub size_class: u32,
    /// The class from the shape deviation (Ripe's own mapping; the standards grade shape only in
    /// words).
    pub shape_class: u32,
    /// Number of separate defects on the skin.
    pub defect_count: u32,
    /// Area of the largest single defect, cm² on the surface.
    pub largest_defect_cm2: f32,
    /// Total area of every defect, cm².
    pub total_defect_cm2: f32,
    /// Length of the longest elongated defect, cm (0 when none).
    pub longest_elongated_cm: f32,
}

fn class_number(c: ripe::grading::Class) -> u32 {
    match c {
        ripe::grading::Class::Extra => RIPE_CLASS_EXTRA,
        ripe::grading::Class::I => RIPE_CLASS_I,
        ripe::grading::Class::II => RIPE_CLASS_II,
        ripe::grading::Class::OutOfGrade => RIPE_CLASS_OUT_OF_GRADE,
    }
}

/// Finds the item of calibrated deformity level `level` of `levels` for `seed` and writes what
/// replays it to `*out_item`: the item seed (the seed, or a redraw of it) and the effective
/// deformity whose deviation lies in the level's band of the species' committed band table
/// (bands of neighbouring levels are disjoint). Deterministic: the same arguments give the same
/// item everywhere. It costs a few generations (each redraw bisects the deformity).
///
/// Statuses: `OK`; `NULL_POINTER` (`out_item`); `INVALID_HANDLE`; `INVALID_ARGUMENT` (`levels`
/// outside `1..=10`, `level` outside `1..=levels`, or no item within the redraw limit: the
/// message names the species and band); `LIMIT`; `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `out_item` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_level_find(
    preset: RipePreset,
    seed: u64,
    level: u32,
    levels: u32,
    out_item: *mut RipeLevelItem,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_item, "out_item")?;
        let species = self::preset(preset)?;
        let lv = ripe::stages::shape::levels::Level::new(level, levels)?;
        let item = ripe::stages::shape::levels::find(&species, seed, lv)?;
        // SAFETY: checked by `out_ptr`.
        unsafe {
            args::write(
                out,
                RipeLevelItem {
                    seed: item.seed,
                    item_seed: item.item_seed,
                    redraw: item.redraw,
                    level,
                    levels,
                    deformity: item.deformity,
                    deviation: item.deviation,
                    band_lo: item.band.lo,
                    band_hi: item.band.hi,
                },
            )
        };
        Ok(())
    })
}

/// Grades item `(seed, deformity)` of `preset` at each of `days[0..count]` and writes one
/// `RipeGrade` per day, in order, to `out_grades[0..count]`: its defects measured in cm² on the
/// 3D surface from a `size × size` bake of its ageing, its size, and its class under the
/// marketing standard `standard` (`standard_len` bytes of UTF-8, for example
/// `unece_ffv50_apples`), or the species' own standard when `standard` is NULL with
/// `standard_len` 0. The class never improves as days pass for the shipped species. The same as
/// `ripe grade PRESET --seed S --deformity D`. It costs one generation and one bake.
///
/// Statuses: `OK`; `NULL_POINTER` (`days` with `count > 0`, `out_grades`); `INVALID_HANDLE`;
/// `INVALID_ARGUMENT` (deformity NaN or outside `[0, 1]`, `size` outside `[8, 4096]`, `count`
/// above `RIPE_MAX_GRADE_DAYS`, a day NaN or outside the ageing's start and end: the message
/// names `days[i]`; `standard` not UTF-8); `UNKNOWN_NAME` (no such standard, or none for this
/// species when `standard` is NULL; the message lists the known ones); `BUFFER_TOO_SMALL`
/// (`out_len < count`, checked before any work); `LIMIT`; `GEOMETRY`. With `count` 0 the arguments are checked and nothing is made.
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `standard` must be NULL or point to `standard_len` readable bytes; `days` to `count` floats;
/// `out_grades` to `out_len` writable `RipeGrade`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_grade(
    preset: RipePreset,
    seed: u64,
    deformity: f32,
    size: u32,
    standard: *const c_char,
    standard_len: usize,
    days: *const f32,
    count: usize,
    out_grades: *mut RipeGrade,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        // SAFETY: forwarded contract.
        let days = unsafe { args::in_slice(days, count, "days")? };
        if count > RIPE_MAX_GRADE_DAYS as usize {
            return Err(Failure::argument(
                "count",
                format!("must be at most {RIPE_MAX_GRADE_DAYS} days (got {count})"),
            ));
        }
        let out = args::out_array(out_grades, out_len, count, "out_grades")?;
        let standard = if standard.is_null() && standard_len == 0 {
            None
        } else {
            // SAFETY: forwarded contract.
            Some(unsafe { args::in_str(standard, standard_len, "standard")? })
        };
        let species = self::preset(preset)?;
        let deformity = check_deformity(deformity, "deformity")?;
        ripe::stages::ageing::manager::check_size(size, &ripe::Limits::default())?;
        let standard = ripe::grading::standard_for(&species, standard)?;
        let (start, end) = (species.ageing.start_days, species.ageing.end_days);
        for (i, &d) in days.iter().enumerate() {
            if !(d.is_finite() && d >= start && d <= end) {
                return Err(Failure::argument(
                    &format!("days[{i}]"),
                    format!("must be within the ageing's [{start}, {end}] days (got {d})"),
                ));
            }
        }
        if days.is_empty() {
            return Ok(());
        }
        let bake = ripe::Bake::new(&species, seed, size)?;
        let variant = ripe::generate(&species, seed, deformity)?;
        let grades = ripe::grading::grade(&species, &variant, &bake, &standard, days)?;
        let rows: FfiResult<Vec<RipeGrade>> = grades
            .iter()
            .map(|g| {
                let total = g.defects.iter().fold(0.0f32, |a, d| a + d.area_cm2);
                Ok(RipeGrade {
                    day: g.day,
                    size_mm: g.size_mm,
                    class_: class_number(g.class),
                    skin_class: class_number(g.skin_class),
                    size_class: class_number(g.size_class),
                    shape_class: class_number(g.shape_class),
                    defect_count: u32::try_from(g.defects.len()).unwrap_or(u32::MAX),
                    largest_defect_cm2: g.defects.first().map_or(0.0, |d| d.area_cm2),
                    total_defect_cm2: total,
                    longest_elongated_cm: g
                        .defects
                        .iter()
                        .filter(|d| d.elongated)
                        .map(|d| d.length_cm)
                        .fold(0.0, f32::max),
                })
            })
            .collect();
        let rows = rows?;
        // SAFETY: `out` holds at least `count == rows.len()` elements (checked by `out_array`).
        unsafe { args::copy_out(&rows, out) };
        Ok(())
    })
}
