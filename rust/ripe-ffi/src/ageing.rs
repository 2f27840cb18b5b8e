//! Ageing: live p-system managers (paper §III-B) stepped by the host, and bakes (one run
//! recorded as per-texel arrival times) copied out for a shader or composited at any time.
//!
//! A manager mutates as it steps, so it is [`Exclusive`]: one thread at a time, and a call that
//! finds it in use returns `RIPE_STATUS_BUSY`. A bake never changes after it is made and may be
//! read from any number of threads at once.

use libc::c_char;
use std::borrow::Cow;
use std::sync::Arc;

use ripe::stages::ageing::manager::ItemSkin;
use ripe::stages::ageing::{Shelf, ShelfTile};
use ripe::{AgeingManager as Manager, Bake, PreparedAgeing as Prepared};

use crate::args;
use crate::boundary::{Failure, FfiResult, guard};
use crate::handle::{Exclusive, Registry};
use crate::preset::{RipePreset, preset};
use crate::status::RipeStatus;

/// Entries in every maturation ramp (`ripe_bake_copy_ramp`).
pub const RIPE_RAMP_LEN: u32 = 256;

/// A live ageing manager for one item. Opaque id; zero is the null handle. Made by
/// `ripe_ageing_new`, released by `ripe_ageing_free`. One thread at a time: concurrent calls get
/// `RIPE_STATUS_BUSY`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeAgeing {
    /// The id; treat as opaque.
    pub id: u64,
}

/// A baked ageing run. Opaque id; zero is the null handle. Made by `ripe_bake_new` or
/// `ripe_bake_from_ageing`, released by `ripe_bake_free`. Immutable: any number of threads.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeBake {
    /// The id; treat as opaque.
    pub id: u64,
}

/// The per-species ageing data shared by every item (grid, surface metric, base texture,
/// ramps) at one texture size. Opaque id; zero is the null handle. Made by
/// `ripe_ageing_prep_new`, released by `ripe_ageing_prep_free`; managers and bakes made from it
/// keep what they need, so it may be freed at any time. Immutable: any number of threads.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeAgeingPrep {
    /// The id; treat as opaque.
    pub id: u64,
}

/// A texel rectangle: columns `x .. x + w`, rows `y .. y + h` (row 0 = atlas `v = 0`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeRect {
    /// First column.
    pub x: u32,
    /// First row.
    pub y: u32,
    /// Width in texels.
    pub w: u32,
    /// Height in texels.
    pub h: u32,
}

/// The clock and sizes of a manager or bake.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeAgeingInfo {
    /// Texture edge in texels (textures are `size × size`).
    pub size: u32,
    /// Number of p-systems (layers), bottom first.
    pub psystem_count: u32,
    /// Requested time in days (managers; the run's end for bakes).
    pub time_days: f32,
    /// Time of the displayed state, the last completed fixed step, in days (managers; the
    /// run's end for bakes).
    pub sim_time_days: f32,
    /// Run start in days.
    pub start_days: f32,
    /// Run end in days.
    pub end_days: f32,
    /// Fixed simulation step in days.
    pub time_step_days: f32,
    /// Millimetres of displacement at height value 65535 (see `ripe_ageing_copy_height`).
    pub height_scale_mm: f32,
    /// Days per step of the 16-bit arrival maps (bakes; 0 for managers).
    pub time_quantum_days: f32,
}

type Live = Exclusive<Manager>;

pub(crate) static MANAGERS: Registry<Live> = Registry::new(3, "ageing manager");
pub(crate) static BAKES: Registry<Bake> = Registry::new(4, "bake");
pub(crate) static PREPS: Registry<PrepEntry> = Registry::new(5, "ageing prep");

/// A registered prep and the content hash of the preset it was made from (which an item's mesh
/// must share, `ripe_bake_new_for_item`).
pub(crate) struct PrepEntry {
    pub prep: Arc<Prepared>,
    pub preset_hash: String,
}

/// The prep of `handle`.
fn prep_of(handle: RipeAgeingPrep) -> FfiResult<Arc<Prepared>> {
    Ok(Arc::clone(&PREPS.get(handle.id)?.prep))
}

/// The prep of `prep` and the skin of the item whose mesh is `mesh` (its base maps, its own
/// where a spawned branch joins its body, else the prep's shared maps; and where its particles
/// land): the shared step of the calls that make a manager or bake for an item.
fn item_skin(
    prep: RipeAgeingPrep,
    mesh: crate::mesh::RipeMesh,
) -> FfiResult<(Arc<Prepared>, ItemSkin)> {
    let entry = PREPS.get(prep.id)?;
    let m = crate::mesh::entry(mesh)?;
    if *m.preset_hash != *entry.preset_hash {
        return Err(Failure::argument(
            "mesh",
            format!(
                "the mesh is of another preset (content hash {}…) than the prep's ({}…)",
                m.preset_hash.get(..12).unwrap_or(&m.preset_hash),
                entry.preset_hash.get(..12).unwrap_or(&entry.preset_hash)
            ),
        ));
    }
    // A coarser LOD finds other joins than LOD 0 (fewer vertices on each seam), so a manager
    // and a bake of one item made from different LODs would paint other branch slots.
    if m.info.lod != 0 {
        return Err(Failure::argument(
            "mesh",
            format!(
                "the mesh is LOD {} of its item; the item's base is read off LOD 0 (pass the \
                 handle of LOD 0)",
                m.info.lod
            ),
        ));
    }
    let item = entry.prep.item_skin(&m.mesh)?;
    Ok((Arc::clone(&entry.prep), item))
}

/// A bake made by `run` with `progress` (and `user_data`) reporting its steps on this thread
/// as `ripe_bake_new_from_prep_with_progress` documents: the shared body of the calls that
/// bake with progress.
fn bake_with_progress(
    prep: &Prepared,
    progress: crate::batch::RipeProgressFn,
    user_data: *mut libc::c_void,
    run: impl FnOnce(&dyn Fn(u64, u64) -> bool) -> ripe::Result<Bake> + Send,
) -> FfiResult<Bake> {
    let total = u32::try_from(prep.total_steps()).unwrap_or(u32::MAX);
    let bake = crate::batch::with_progress(total, progress, user_data, |report| {
        run(&|done, _| report(usize::try_from(done).unwrap_or(usize::MAX)))
    })?;
    Ok(bake)
}

fn manager(handle: RipeAgeing) -> FfiResult<Arc<Live>> {
    MANAGERS.get(handle.id)
}

fn bake(handle: RipeBake) -> FfiResult<Arc<Bake>> {
    BAKES.get(handle.id)
}

/// Checks `out_ageing`, makes the manager, registers it and writes its handle: the shared body
/// of the calls that create managers.
fn new_manager(
    out_ageing: *mut RipeAgeing,
    make: impl FnOnce() -> FfiResult<Manager>,
) -> FfiResult {
    let out = args::out_ptr(out_ageing, "out_ageing")?;
    let id = MANAGERS.insert(Exclusive::new("ageing manager", make()?))?;
    // SAFETY: checked by `out_ptr`.
    unsafe { args::write(out, RipeAgeing { id }) };
    Ok(())
}

/// Checks `out_bake`, makes the bake, registers it and writes its handle: the shared body of
/// the calls that create bakes.
fn new_bake(out_bake: *mut RipeBake, make: impl FnOnce() -> FfiResult<Bake>) -> FfiResult {
    let out = args::out_ptr(out_bake, "out_bake")?;
    let id = BAKES.insert(make()?)?;
    // SAFETY: checked by `out_ptr`.
    unsafe { args::write(out, RipeBake { id }) };
    Ok(())
}

fn count_u32(n: usize) -> u32 {
    u32::try_from(n).unwrap_or(u32::MAX)
}

/// Creates a live ageing manager for item `seed` of `preset` with `size × size` textures at the
/// preset's start time, and writes its handle to `*out_ageing`. The caller owns the handle and
/// releases it with `ripe_ageing_free`. Costs one surface-metric computation on the species'
/// base shape.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`preset`); `INVALID_ARGUMENT` (`size`
/// outside `[8, 4096]`); `LIMIT`; `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `out_ageing` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_new(
    preset: RipePreset,
    seed: u64,
    size: u32,
    out_ageing: *mut RipeAgeing,
) -> RipeStatus {
    guard(|| {
        new_manager(out_ageing, || {
            let species = self::preset(preset)?;
            Ok(Manager::new(&species, seed, size)?)
        })
    })
}

/// Builds the ageing data every item of `preset` shares at `size × size` texels (the surface
/// metric of the species' base shape, the grid, the base texture, the ramps) and writes its
/// handle to `*out_prep`; the caller owns it and releases it with `ripe_ageing_prep_free`.
/// Making managers and bakes from it (`ripe_ageing_new_from_prep`, `ripe_bake_new_from_prep`)
/// skips that work for each item of a shelf; the results are the same bytes as
/// `ripe_ageing_new` and `ripe_bake_new` give.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`size` outside
/// `[8, 4096]`); `INVALID_PRESET`; `LIMIT`; `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `out_prep` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_prep_new(
    preset: RipePreset,
    size: u32,
    out_prep: *mut RipeAgeingPrep,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_prep, "out_prep")?;
        let species = self::preset(preset)?;
        let limits = ripe::Limits::default();
        if size > limits.max_texture_size {
            return Err(Failure::argument(
                "size",
                format!("must be at most {} (got {size})", limits.max_texture_size),
            ));
        }
        let metric = ripe::stages::shape::surface_metric(&species, size)?;
        let prep = Prepared::new(&species.ageing, &metric, &limits)?;
        let id = PREPS.insert(PrepEntry {
            prep,
            preset_hash: species.content_hash(),
        })?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, RipeAgeingPrep { id }) };
        Ok(())
    })
}

/// Creates a live ageing manager for item `seed` from shared ageing data (see
/// `ripe_ageing_prep_new`) and writes its handle to `*out_ageing`; the caller owns it.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`prep`); `LIMIT`.
///
/// Thread safety: may be called from any number of threads at once, on the same prep too.
///
/// # Safety
/// `out_ageing` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_new_from_prep(
    prep: RipeAgeingPrep,
    seed: u64,
    out_ageing: *mut RipeAgeing,
) -> RipeStatus {
    guard(|| {
        new_manager(out_ageing, || {
            let prep = prep_of(prep)?;
            Ok(Manager::from_prepared(&prep, seed)?)
        })
    })
}

/// Bakes item `seed` from shared ageing data (see `ripe_ageing_prep_new`) and writes the
/// handle to `*out_bake`; the caller owns it.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`prep`); `LIMIT`.
///
/// Thread safety: may be called from any number of threads at once, on the same prep too.
///
/// # Safety
/// `out_bake` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_new_from_prep(
    prep: RipeAgeingPrep,
    seed: u64,
    out_bake: *mut RipeBake,
) -> RipeStatus {
    guard(|| {
        new_bake(out_bake, || {
            let prep = prep_of(prep)?;
            Ok(Bake::from_prepared(&prep, seed)?)
        })
    })
}

/// As `ripe_bake_new_from_prep`, with progress and cancellation: the bake runs on a worker
/// thread while this thread calls `progress(user_data, done, total)` with `done` simulation
/// steps finished of `total` (first `done == 0`, last `done == total`; reports may be merged),
/// exactly as `ripe_mesh_generate_batch` calls its `RipeProgressFn`: always on this thread,
/// never on the worker. Returning 0 stops the bake soon after (within one simulation step) with
/// `CANCELLED` and no handle. `progress` NULL: the same as `ripe_bake_new_from_prep`. The bake's
/// bytes do not depend on `progress`.
///
/// Cost: the steps are nearly all of a bake's time (the prep is made before) and cost about the
/// same each, so `done / total` is an even measure: tens of milliseconds in all at 512², about
/// 90 s at 4096² for a 10-day run of 100 steps on one core, so a host can show a bar and let the
/// user stop a large bake.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`prep`); `CANCELLED`; `LIMIT`.
///
/// Thread safety: may be called from any number of threads at once, on the same prep too.
///
/// # Safety
/// `out_bake` must be NULL or writable; `progress`, when not NULL, must be a function of that
/// signature, which must not unwind or `longjmp` out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_new_from_prep_with_progress(
    prep: RipeAgeingPrep,
    seed: u64,
    progress: crate::batch::RipeProgressFn,
    user_data: *mut libc::c_void,
    out_bake: *mut RipeBake,
) -> RipeStatus {
    guard(|| {
        new_bake(out_bake, || {
            let prep = prep_of(prep)?;
            bake_with_progress(&prep, progress, user_data, |p| {
                Bake::from_prepared_with_progress(&prep, seed, p)
            })
        })
    })
}

/// Creates a live ageing manager for one generated item, `mesh` (the `RipeMesh` of its LOD 0,
/// the finest: a coarser LOD finds other joins, so it is refused), from shared ageing data, and writes its handle to `*out_ageing`; the
/// caller owns it. Where the item's spawned branches (a growth, a twin, a tomato's lobe, a
/// carrot's fork) join its body, their slots of the base texture wear the body's skin at that
/// place, read off the mesh (`ripe::PreparedAgeing::item_base`; an item without a branch has
/// the prep's base). Its spots land on its own skin only, by the mesh's area (the texels its
/// UVs cover, not the branch slots it leaves empty), at the spec's rate for its body plus its
/// branches' share by area (`ripe::stages::ageing::emission::Landing`), so its bytes differ
/// from `ripe_ageing_new_from_prep`'s, a species' run that has no mesh. The manager keeps what
/// it needs: `mesh` may be freed after. Costs a repaint of the branch slots (a few ms at 256²)
/// for an item with branches, and a pass over its LOD 0's triangles.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`prep`, `mesh`); `INVALID_ARGUMENT`
/// (`mesh` generated from another preset than the prep, or not LOD 0 of its item); `LIMIT`.
///
/// Thread safety: may be called from any number of threads at once, on the same prep and mesh
/// too.
///
/// # Safety
/// `out_ageing` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_new_for_item(
    prep: RipeAgeingPrep,
    mesh: crate::mesh::RipeMesh,
    seed: u64,
    out_ageing: *mut RipeAgeing,
) -> RipeStatus {
    guard(|| {
        new_manager(out_ageing, || {
            let (prep, item) = item_skin(prep, mesh)?;
            Ok(Manager::from_prepared_for_item(&prep, seed, &item)?)
        })
    })
}

/// Bakes one generated item, `mesh` (its LOD 0, see `ripe_ageing_new_for_item`: its branch
/// slots wear the body's skin where they join it), from shared ageing data, with progress and cancellation as
/// `ripe_bake_new_from_prep_with_progress` (`progress` NULL: none), and writes the handle to
/// `*out_bake`; the caller owns it. Its spots land on the item's own skin, as the live
/// manager's. The bake equals the live manager of `ripe_ageing_new_for_item` (same prep, mesh
/// and seed) composited at the same time, byte for byte, and a shelf over it
/// (`ripe_shelf_new`) lands its seeds' children on the item's skin as that manager does.
/// `mesh` may be freed after.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (`prep`, `mesh`); `INVALID_ARGUMENT`
/// (`mesh` generated from another preset than the prep, or not LOD 0 of its item); `CANCELLED`;
/// `LIMIT`.
///
/// Thread safety: may be called from any number of threads at once, on the same prep and mesh
/// too.
///
/// # Safety
/// `out_bake` must be NULL or writable; `progress`, when not NULL, must be a function of that
/// signature, which must not unwind or `longjmp` out.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_new_for_item(
    prep: RipeAgeingPrep,
    mesh: crate::mesh::RipeMesh,
    seed: u64,
    progress: crate::batch::RipeProgressFn,
    user_data: *mut libc::c_void,
    out_bake: *mut RipeBake,
) -> RipeStatus {
    guard(|| {
        new_bake(out_bake, || {
            let (prep, item) = item_skin(prep, mesh)?;
            bake_with_progress(&prep, progress, user_data, |p| {
                Bake::from_prepared_for_item_with_progress(&prep, seed, &item, p)
            })
        })
    })
}

/// Releases shared ageing data. A null, already freed or stale handle is ignored; managers and
/// bakes made from it stay valid.
///
/// Statuses: `OK` always.
///
/// Thread safety: any thread; calls running on the prep in other threads finish normally.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_ageing_prep_free(prep: RipeAgeingPrep) -> RipeStatus {
    guard(|| {
        PREPS.remove(prep.id);
        Ok(())
    })
}

/// Advances the manager by `dt_days` days (finite, `>= 0`) in fixed simulation steps, whatever
/// `dt_days` is, so the result does not depend on the frame rate.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (NaN, infinite or negative); `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_ageing_step(ageing: RipeAgeing, dt_days: f32) -> RipeStatus {
    guard(|| {
        let dt = args::float_in(dt_days, 0.0, f32::MAX, "dt_days")?;
        manager(ageing)?.with(|m| Ok(m.step(dt)?))
    })
}

/// Moves the manager to time `t_days` (finite): forwards by stepping, backwards by replaying
/// from the start with the recorded seeds, so a seek to `t` gives the same texture as stepping
/// to `t`.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (NaN or infinite); `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_ageing_seek(ageing: RipeAgeing, t_days: f32) -> RipeStatus {
    guard(|| {
        let t = args::float_in(t_days, -f32::MAX, f32::MAX, "t_days")?;
        manager(ageing)?.with(|m| Ok(m.seek(t)?))
    })
}

/// Writes the manager's requested time in days to `*out_time_days`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_time_days` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_time(
    ageing: RipeAgeing,
    out_time_days: *mut f32,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_time_days, "out_time_days")?;
        let t = manager(ageing)?.with(|m| Ok(m.time()))?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, t) };
        Ok(())
    })
}

/// Writes the manager's clock and sizes to `*out_info`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_info` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_info(
    ageing: RipeAgeing,
    out_info: *mut RipeAgeingInfo,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_info, "out_info")?;
        let info = manager(ageing)?.with(|m| {
            Ok(RipeAgeingInfo {
                size: m.size(),
                psystem_count: count_u32(m.psystem_names().len()),
                time_days: m.time(),
                sim_time_days: m.sim_time(),
                start_days: m.start_time(),
                end_days: m.end_time(),
                time_step_days: m.time_step(),
                height_scale_mm: m.height_scale_mm(),
                time_quantum_days: 0.0,
            })
        })?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, info) };
        Ok(())
    })
}

/// The rectangle to copy: the whole texture for NULL, else the checked caller rectangle.
///
/// # Safety
/// `rect` must be NULL or readable.
unsafe fn pick_rect(rect: *const RipeRect, size: u32) -> FfiResult<RipeRect> {
    if rect.is_null() {
        return Ok(RipeRect {
            x: 0,
            y: 0,
            w: size,
            h: size,
        });
    }
    // SAFETY: non-null and readable per the caller; read unaligned to be lenient.
    let r = unsafe { rect.read_unaligned() };
    let fits = |a: u32, b: u32| u64::from(a) + u64::from(b) <= u64::from(size);
    if !fits(r.x, r.w) || !fits(r.y, r.h) {
        return Err(Failure::argument(
            "rect",
            format!(
                "{}x{} at ({}, {}) passes the {size}x{size} texture",
                r.w, r.h, r.x, r.y
            ),
        ));
    }
    Ok(r)
}

/// Copies `rect` of a `size × size` texture with `channels` values per texel into `out`, rows
/// tightly packed.
///
/// # Safety
/// `rect` must be NULL or readable; `out` must be NULL or point to `out_len` writable `T`.
unsafe fn copy_rect<T: Copy>(
    src: &[T],
    size: u32,
    channels: usize,
    rect: *const RipeRect,
    out: *mut T,
    out_len: usize,
) -> FfiResult {
    // SAFETY: forwarded contract.
    let r = unsafe { pick_rect(rect, size)? };
    let row = r.w as usize * channels;
    let needed = row * r.h as usize;
    let dst = args::out_array(out, out_len, needed, "out")?;
    let stride = size as usize * channels;
    if src.len() != stride * size as usize {
        return Err(Failure::new(
            RipeStatus::Internal,
            "texture length does not match its size",
        ));
    }
    for y in 0..r.h as usize {
        let start = (r.y as usize + y) * stride + r.x as usize * channels;
        // SAFETY: `(y + 1) * row <= needed <= out_len` (checked); the source range lies inside
        // the texture because the rectangle does (checked by `pick_rect`).
        unsafe { args::copy_out(&src[start..start + row], dst.add(y * row)) };
    }
    Ok(())
}

/// Copies the albedo (RGBA8, 4 bytes per texel, row 0 = atlas `v = 0`) of the whole texture
/// (`rect == NULL`) or of `*rect` into `out`, rows tightly packed (`rect.w * 4` bytes each);
/// `out` holds `out_len` bytes and needs `w * h * 4`.
///
/// Statuses: `OK`; `NULL_POINTER` (`out`); `INVALID_HANDLE`; `INVALID_ARGUMENT` (`rect` outside
/// the texture); `BUFFER_TOO_SMALL`; `BUSY`. Nothing is written on failure.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `rect` must be NULL or readable; `out` must be NULL or point to `out_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_copy_albedo(
    ageing: RipeAgeing,
    rect: *const RipeRect,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        // SAFETY: forwarded contract.
        manager(ageing)?.with(|m| unsafe { copy_rect(m.albedo(), m.size(), 4, rect, out, out_len) })
    })
}

/// Copies the height map (one `uint16_t` per texel, the core's encoding: 32768 is the
/// undisplaced surface, 65535 is `+height_scale_mm`, 1 is `-height_scale_mm`) of the whole
/// texture or of `*rect` into `out`, rows tightly packed; `out` holds `out_len` values and
/// needs `w * h`.
///
/// Statuses: as `ripe_ageing_copy_albedo`, plus `INVALID_ARGUMENT` for a misaligned `out`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `rect` must be NULL or readable; `out` must be NULL or point to `out_len` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_copy_height(
    ageing: RipeAgeing,
    rect: *const RipeRect,
    out: *mut u16,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        // SAFETY: forwarded contract.
        manager(ageing)?.with(|m| unsafe { copy_rect(m.height(), m.size(), 1, rect, out, out_len) })
    })
}

/// Copies the defect mask (one byte per texel: 0 unaffected, `k` = p-system `k - 1` on top) of
/// the whole texture or of `*rect` into `out`, rows tightly packed; needs `w * h` bytes.
///
/// Statuses: as `ripe_ageing_copy_albedo`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `rect` must be NULL or readable; `out` must be NULL or point to `out_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_copy_defect_mask(
    ageing: RipeAgeing,
    rect: *const RipeRect,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        manager(ageing)?.with(|m| {
            // SAFETY: forwarded contract.
            unsafe { copy_rect(m.defect_mask(), m.size(), 1, rect, out, out_len) }
        })
    })
}

/// Takes the union of the texels rewritten since the last call: writes 1 to `*out_changed` and
/// the rectangle to `*out_rect` when something changed, else 0 and a zero rectangle. The
/// manager forgets the rectangle, so copy it out (`ripe_ageing_copy_albedo` with that `rect`)
/// before the next step.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`. On failure the manager keeps its
/// rectangle.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_rect` and `out_changed` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_take_dirty(
    ageing: RipeAgeing,
    out_rect: *mut RipeRect,
    out_changed: *mut u8,
) -> RipeStatus {
    guard(|| {
        let rect_out = args::out_ptr(out_rect, "out_rect")?;
        let changed_out = args::out_ptr(out_changed, "out_changed")?;
        let dirty = manager(ageing)?.with(|m| Ok(m.take_dirty()))?;
        let (rect, changed) = match dirty {
            Some(r) => (
                RipeRect {
                    x: r.x,
                    y: r.y,
                    w: r.w,
                    h: r.h,
                },
                1,
            ),
            None => (RipeRect::default(), 0),
        };
        // SAFETY: both checked by `out_ptr`.
        unsafe {
            args::write(rect_out, rect);
            args::write(changed_out, changed);
        }
        Ok(())
    })
}

/// Writes to `*out_count` the most rectangles `ripe_ageing_take_dirty_rects` can return for this
/// manager (two for each atlas chart, the sides of a wrapping chart's seam, and one for texels
/// outside them): the length to give its
/// `out_rects`. The same for every manager of a preset and size.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_count` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_max_dirty_rects(
    ageing: RipeAgeing,
    out_count: *mut usize,
) -> RipeStatus {
    guard(|| {
        let count_out = args::out_ptr(out_count, "out_count")?;
        let n = manager(ageing)?.with(|m| Ok(m.max_dirty_rects()))?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(count_out, n) };
        Ok(())
    })
}

/// Takes the texels rewritten since the last take as disjoint rectangles, one per atlas chart
/// with changes, or two where a chart that wraps around (the band) changed on both sides of its
/// u = 0 / 1 seam (in chart order, then one for texels outside every chart), or the whole texture
/// alone after a full recomposite (a seek backwards, a long step): writes them to the start of
/// `out_rects` and their number (0 when nothing changed) to `*out_count`. Upload each: a change
/// near a cap cut also rewrites the twin texels of the cap beside it, and
/// `ripe_ageing_take_dirty`'s one rectangle around both spans the atlas between them. A take by
/// either call forgets the changes for both.
///
/// `out_rects` holds `out_len` rectangles, at least `ripe_ageing_max_dirty_rects` (whatever the
/// number this call finds), else `BUFFER_TOO_SMALL`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUFFER_TOO_SMALL`; `BUSY`. On failure
/// nothing is written and the manager keeps its rectangles.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_rects` must be NULL or point to `out_len` writable `RipeRect`s; `out_count` must be NULL
/// or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_take_dirty_rects(
    ageing: RipeAgeing,
    out_rects: *mut RipeRect,
    out_len: usize,
    out_count: *mut usize,
) -> RipeStatus {
    guard(|| {
        let count_out = args::out_ptr(out_count, "out_count")?;
        manager(ageing)?.with(|m| {
            let rects = args::out_array(out_rects, out_len, m.max_dirty_rects(), "out_rects")?;
            let mut n = 0;
            for r in m.dirty_rects() {
                // SAFETY: `out_array` checked room for `max_dirty_rects` ≥ the rectangles here.
                unsafe {
                    args::write(
                        rects.add(n),
                        RipeRect {
                            x: r.x,
                            y: r.y,
                            w: r.w,
                            h: r.h,
                        },
                    )
                };
                n += 1;
            }
            m.forget_dirty();
            // SAFETY: checked by `out_ptr`.
            unsafe { args::write(count_out, n) };
            Ok(())
        })
    })
}

/// Copies the name of p-system `index` (layer order, bottom first; `index < psystem_count` of
/// `ripe_ageing_info`) as a NUL-terminated string, count-then-fill as
/// `ripe_last_error_message` describes.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`index`);
/// `BUFFER_TOO_SMALL`; `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes; `out_len` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_psystem_name(
    ageing: RipeAgeing,
    index: usize,
    buf: *mut c_char,
    len: usize,
    out_len: *mut usize,
) -> RipeStatus {
    guard(|| {
        manager(ageing)?.with(|m| {
            let names = m.psystem_names();
            let name = names.get(index).ok_or_else(|| {
                Failure::argument(
                    "index",
                    format!("{index} is out of range: {} p-systems", names.len()),
                )
            })?;
            // SAFETY: forwarded contract.
            unsafe { args::write_str(name, buf, len, out_len) }
        })
    })
}

/// Starts particles of the p-system named by the `name_len` bytes of UTF-8 at `name` at atlas
/// point `(u, v)` (each in `[0, 1]`) now: every texel within `radius_m` metres on the surface
/// (`[0, 0.1]`) is covered at once and the p-system goes on from there. The seed is recorded,
/// so later seeks and `ripe_bake_from_ageing` replay it.
///
/// Statuses: `OK`; `NULL_POINTER` (`name`); `INVALID_HANDLE`; `INVALID_ARGUMENT` (not UTF-8,
/// NaN, out of range, outside every chart); `UNKNOWN_NAME` (no such p-system; the message lists
/// them); `BUSY`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `name` must point to `name_len` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_ageing_seed(
    ageing: RipeAgeing,
    name: *const c_char,
    name_len: usize,
    u: f32,
    v: f32,
    radius_m: f32,
) -> RipeStatus {
    guard(|| {
        // SAFETY: forwarded contract.
        let name = unsafe { args::in_str(name, name_len, "name")? };
        let u = args::float_in(u, 0.0, 1.0, "u")?;
        let v = args::float_in(v, 0.0, 1.0, "v")?;
        let max_r = ripe::stages::ageing::manager::MAX_SEED_RADIUS_M;
        let r = args::float_in(radius_m, 0.0, max_r, "radius_m")?;
        manager(ageing)?.with(|m| Ok(m.seed_particles(name, u, v, r)?))
    })
}

/// Releases an ageing manager. A null, already freed or stale handle is ignored.
///
/// Statuses: `OK` always.
///
/// Thread safety: any thread; a call running on the manager in another thread finishes
/// normally, later calls get `INVALID_HANDLE`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_ageing_free(ageing: RipeAgeing) -> RipeStatus {
    guard(|| {
        MANAGERS.remove(ageing.id);
        Ok(())
    })
}

/// Bakes item `seed` of `preset` at `size × size` texels: runs the ageing once to its end and
/// keeps per-texel arrival and departure times, the ramps and the base texture. Writes the
/// handle to `*out_bake`; the caller owns it and releases it with `ripe_bake_free`. This is the
/// costly call (a whole run); compositing afterwards is cheap.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`size`); `LIMIT`;
/// `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `out_bake` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_new(
    preset: RipePreset,
    seed: u64,
    size: u32,
    out_bake: *mut RipeBake,
) -> RipeStatus {
    guard(|| {
        new_bake(out_bake, || {
            let species = self::preset(preset)?;
            Ok(Bake::new(&species, seed, size)?)
        })
    })
}

/// Bakes the run of a live manager (same preset, seed, size and recorded seeds) and writes the
/// handle to `*out_bake`; the caller owns it. The manager is not changed.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`; `LIMIT`.
///
/// Thread safety: one thread at a time per manager; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_bake` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_from_ageing(
    ageing: RipeAgeing,
    out_bake: *mut RipeBake,
) -> RipeStatus {
    guard(|| {
        new_bake(out_bake, || {
            manager(ageing)?.with(|m| Ok(Bake::from_manager(m)?))
        })
    })
}

/// Writes the bake's clock and sizes to `*out_info` (`time_days` and `sim_time_days` are the
/// run's end; `time_quantum_days` is the step of the 16-bit maps).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out_info` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_info(
    bake: RipeBake,
    out_info: *mut RipeAgeingInfo,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_info, "out_info")?;
        let b = self::bake(bake)?;
        let info = RipeAgeingInfo {
            size: b.size(),
            psystem_count: count_u32(b.psystem_count()),
            time_days: b.end_time(),
            sim_time_days: b.end_time(),
            start_days: b.start_time(),
            end_days: b.end_time(),
            time_step_days: b.time_step(),
            height_scale_mm: b.height_scale_mm(),
            time_quantum_days: b.time_quantum(),
        };
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, info) };
        Ok(())
    })
}

/// Copies the name of the bake's p-system `index` (layer order, as `ripe_ageing_psystem_name`)
/// as a NUL-terminated string, count-then-fill as `ripe_last_error_message` describes.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`index`);
/// `BUFFER_TOO_SMALL`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes; `out_len` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_psystem_name(
    bake: RipeBake,
    index: usize,
    buf: *mut c_char,
    len: usize,
    out_len: *mut usize,
) -> RipeStatus {
    guard(|| {
        let b = self::bake(bake)?;
        let names = b.psystem_names();
        let name = names.get(index).ok_or_else(|| {
            Failure::argument(
                "index",
                format!("{index} is out of range: {} p-systems", names.len()),
            )
        })?;
        // SAFETY: forwarded contract.
        unsafe { args::write_str(name, buf, len, out_len) }
    })
}

fn psystem_index(b: &Bake, psystem: u32) -> FfiResult<usize> {
    let k = psystem as usize;
    if k >= b.psystem_count() {
        return Err(Failure::argument(
            "psystem",
            format!("{psystem} is out of range: {} p-systems", b.psystem_count()),
        ));
    }
    Ok(k)
}

/// Copies the map that `pick` gives for p-system `psystem` of `bake` into `out`: the shared body
/// of the `ripe_bake_copy_{arrival,departure}_{u16,f32}` calls.
fn copy_bake_map<T: Copy>(
    bake: RipeBake,
    psystem: u32,
    out: *mut T,
    out_len: usize,
    pick: impl FnOnce(&Bake, usize) -> Option<Cow<'_, [T]>>,
) -> FfiResult {
    let b = self::bake(bake)?;
    let k = psystem_index(&b, psystem)?;
    let src = pick(&b, k).ok_or_else(|| Failure::argument("psystem", "is out of range"))?;
    args::copy_all(&src, out, out_len, "out")
}

/// Copies p-system `psystem`'s arrival times quantised for a shader (`size * size` values, row 0
/// = atlas `v = 0`): `q = round((t - start) / (end - start) * 65534)`, 65535 = never.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`psystem`, misaligned);
/// `BUFFER_TOO_SMALL`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_arrival_u16(
    bake: RipeBake,
    psystem: u32,
    out: *mut u16,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        copy_bake_map(bake, psystem, out, out_len, |b, k| {
            b.arrival_map_u16(k).map(Cow::Owned)
        })
    })
}

/// Copies p-system `psystem`'s departure (transition) times, quantised as
/// `ripe_bake_copy_arrival_u16` (all 65535 = never for a p-system without a transition).
///
/// Statuses: as `ripe_bake_copy_arrival_u16`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_departure_u16(
    bake: RipeBake,
    psystem: u32,
    out: *mut u16,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        copy_bake_map(bake, psystem, out, out_len, |b, k| {
            b.departure_map_u16(k).map(Cow::Owned)
        })
    })
}

/// Copies p-system `psystem`'s arrival times in days (`size * size` floats, `+INFINITY` =
/// never).
///
/// Statuses: as `ripe_bake_copy_arrival_u16`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_arrival_f32(
    bake: RipeBake,
    psystem: u32,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        copy_bake_map(bake, psystem, out, out_len, |b, k| {
            b.arrival_map(k).map(Cow::Borrowed)
        })
    })
}

/// Copies p-system `psystem`'s departure times in days (`size * size` floats, `+INFINITY` =
/// never; all `+INFINITY` for a p-system without a transition).
///
/// Statuses: as `ripe_bake_copy_arrival_u16`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_departure_f32(
    bake: RipeBake,
    psystem: u32,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        copy_bake_map(bake, psystem, out, out_len, |b, k| {
            // The core keeps no map for a p-system without a transition: every texel is never.
            let n = b.size() as usize * b.size() as usize;
            b.departure_map(k).map(|d| match d {
                [] => Cow::Owned(vec![f32::INFINITY; n]),
                d => Cow::Borrowed(d),
            })
        })
    })
}

/// Copies p-system `psystem`'s coverage (`size * size` bytes, row 0 = atlas `v = 0`): the share
/// of each texel its region takes up, 0–255, which multiplies the ramp's opacity where the
/// p-system covers the texel (anti-aliased outlines; `c ← c + (c_k − c)·α·cov/255`). All 255 for
/// a p-system that keeps no coverage map (every covered texel is covered whole). A shader that
/// composites the bake must apply it to match `ripe_bake_composite`.
///
/// Statuses: as `ripe_bake_copy_arrival_u16`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_coverage_u8(
    bake: RipeBake,
    psystem: u32,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        copy_bake_map(bake, psystem, out, out_len, |b, k| {
            let n = b.size() as usize * b.size() as usize;
            b.coverage_map(k).map(|c| match c {
                [] => Cow::Owned(vec![255u8; n]),
                c => Cow::Borrowed(c),
            })
        })
    })
}

/// Copies the base texture (RGBA8, `size * size * 4` bytes) that the p-systems blend over.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUFFER_TOO_SMALL`.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_base_albedo(
    bake: RipeBake,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| args::copy_all(self::bake(bake)?.base_albedo(), out, out_len, "out"))
}

/// Copies the skin's relief before any ageing (`size * size` values, encoded as
/// `ripe_ageing_copy_height`: pores, lenticels, rings): what the baked shaders start from where
/// no p-system covers a texel, and the height a composite shows there.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (misaligned `out`);
/// `BUFFER_TOO_SMALL`. Nothing is written on failure.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_base_height(
    bake: RipeBake,
    out: *mut u16,
    out_len: usize,
) -> RipeStatus {
    guard(|| args::copy_all(self::bake(bake)?.base_height(), out, out_len, "out"))
}

/// Writes p-system `psystem`'s roughness into `*out_roughness`: the perceptual roughness
/// (`[0, 1]`) it gives a covered texel, blended with the same weight as its colour (the ramp's
/// opacity times the coverage), or `-1` when the p-system leaves the gloss as it is. The base
/// roughness is in the base albedo's alpha as smoothness (`255 - alpha` = roughness × 255).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`psystem`).
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `out_roughness` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_ramp_roughness(
    bake: RipeBake,
    psystem: u32,
    out_roughness: *mut f32,
) -> RipeStatus {
    guard(|| {
        let b = self::bake(bake)?;
        let k = psystem_index(&b, psystem)?;
        let out = args::out_ptr(out_roughness, "out_roughness")?;
        let r = b.ramps().get(k).and_then(|r| r.roughness).unwrap_or(-1.0);
        // SAFETY: checked by `out_ptr`; writable per the caller's contract.
        unsafe { args::write(out, r) };
        Ok(())
    })
}

/// Copies p-system `psystem`'s maturation ramp for a shader: `RIPE_RAMP_LEN` RGBA8 entries
/// (`4 * RIPE_RAMP_LEN` bytes into `rgba8`), `RIPE_RAMP_LEN` heights in mm (into `height_mm`),
/// and the age in days the ramp spans into `*out_duration_days`. A texel of age `a` reads entry
/// `round(a / duration * (RIPE_RAMP_LEN - 1))`, clamped to the last.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`psystem`,
/// misaligned); `BUFFER_TOO_SMALL`. Nothing is written on failure.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `rgba8` must be NULL or point to `rgba8_len` writable bytes, `height_mm` to `height_len`
/// writable floats; `out_duration_days` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_copy_ramp(
    bake: RipeBake,
    psystem: u32,
    rgba8: *mut u8,
    rgba8_len: usize,
    height_mm: *mut f32,
    height_len: usize,
    out_duration_days: *mut f32,
) -> RipeStatus {
    guard(|| {
        let b = self::bake(bake)?;
        let k = psystem_index(&b, psystem)?;
        let ramp = b
            .ramps()
            .get(k)
            .ok_or_else(|| Failure::argument("psystem", "has no ramp"))?;
        let colours = ramp.rgba8.as_flattened();
        let rgba_dst = args::out_array(rgba8, rgba8_len, colours.len(), "rgba8")?;
        let height_dst = args::out_array(height_mm, height_len, ramp.height_mm.len(), "height_mm")?;
        let duration_out = args::out_ptr(out_duration_days, "out_duration_days")?;
        // SAFETY: each destination was checked to hold its source.
        unsafe {
            args::copy_out(colours, rgba_dst);
            args::copy_out(&ramp.height_mm, height_dst);
            args::write(duration_out, ramp.duration_days);
        }
        Ok(())
    })
}

/// Composites the bake at `t_days` (finite; clamped to the run) into caller buffers: the albedo
/// (`size * size * 4` bytes), the height map (`size * size` values, encoded as
/// `ripe_ageing_copy_height`) and, when `defect` is not NULL, the defect mask (`size * size`
/// bytes). A pure function of `t_days`: equal, byte for byte, to a live manager whose displayed
/// time (`sim_time_days`) is `t_days`. Every argument is checked before anything is written.
///
/// Statuses: `OK`; `NULL_POINTER` (`albedo`, `height`); `INVALID_HANDLE`; `INVALID_ARGUMENT`
/// (NaN or infinite `t_days`, misaligned `height`); `BUFFER_TOO_SMALL`.
///
/// Thread safety: any number of threads at once, into distinct buffers.
///
/// # Safety
/// `albedo` must be NULL or point to `albedo_len` writable bytes, `height` to `height_len`
/// writable values, `defect` (if not NULL) to `defect_len` writable bytes; none may overlap.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_bake_composite(
    bake: RipeBake,
    t_days: f32,
    albedo: *mut u8,
    albedo_len: usize,
    height: *mut u16,
    height_len: usize,
    defect: *mut u8,
    defect_len: usize,
) -> RipeStatus {
    guard(|| {
        let t = args::float_in(t_days, -f32::MAX, f32::MAX, "t_days")?;
        let b = self::bake(bake)?;
        let n = (b.size() as usize) * (b.size() as usize);
        let albedo = args::out_array(albedo, albedo_len, 4 * n, "albedo")?;
        let height = args::out_array(height, height_len, n, "height")?;
        let defect = if defect.is_null() {
            None
        } else {
            Some(args::out_array(defect, defect_len, n, "defect")?)
        };
        // The core composites into slices; zero the caller's memory through raw pointers first
        // so the slices never cover uninitialised bytes.
        // SAFETY: each buffer holds at least the length used (checked); the caller promises
        // they do not overlap each other.
        let (albedo, height, defect) = unsafe {
            albedo.write_bytes(0, 4 * n);
            height.write_bytes(0, n);
            (
                std::slice::from_raw_parts_mut(albedo, 4 * n),
                std::slice::from_raw_parts_mut(height, n),
                defect.map(|d| {
                    d.write_bytes(0, n);
                    std::slice::from_raw_parts_mut(d, n)
                }),
            )
        };
        Ok(b.composite_threads(t, albedo, height, defect, 1)?)
    })
}

/// Releases a bake. A null, already freed or stale handle is ignored.
///
/// Statuses: `OK` always.
///
/// Thread safety: any thread; calls running on the bake in other threads finish normally.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_bake_free(bake: RipeBake) -> RipeStatus {
    guard(|| {
        BAKES.remove(bake.id);
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------------
// Shelves: baked base, live events, on worker threads (ripe::stages::ageing::shelf).

/// A shelf of items shown from their bakes, whose session events (runtime seeds) run on worker
/// threads the shelf owns; finished tiles are collected under a per-frame byte budget. Opaque
/// id; zero is the null handle. Made by `ripe_shelf_new`, released by `ripe_shelf_free` (which
/// stops and joins the workers). One thread at a time: concurrent calls get `RIPE_STATUS_BUSY`;
/// the workers never touch what a call reads or writes (no data race).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeShelf {
    /// The id; treat as opaque.
    pub id: u64,
}

/// One collected tile of a shelf (`ripe_shelf_tile_info`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeShelfTile {
    /// The item (index into the bakes given to `ripe_shelf_new`).
    pub item: u32,
    /// Tile index in the item's texture, row-major over tiles of 32 × 32 texels.
    pub tile: u32,
    /// The texels it covers (`w · h` texels; edge tiles may be smaller than 32).
    pub rect: RipeRect,
    /// Simulation time of its bytes, in days.
    pub sim_time_days: f32,
    /// Frames it waited before `ripe_shelf_collect` handed it out.
    pub waited_frames: u32,
}

/// A shelf's counters (`ripe_shelf_stats`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeShelfStats {
    /// Items.
    pub items: u32,
    /// Worker threads.
    pub threads: u32,
    /// Frames handed over (`ripe_shelf_advance` calls).
    pub frame: u64,
    /// Finished tiles waiting to be collected.
    pub backlog: u32,
    /// Tiles the last `ripe_shelf_collect` handed out.
    pub collected: u32,
    /// Nanoseconds the workers have spent stepping and compositing, in total.
    pub worker_ns: u64,
}

/// A shelf and the tiles its last collect handed out (the front buffer the caller copies from).
#[derive(Debug)]
pub(crate) struct ShelfEntry {
    shelf: Shelf,
    front: Vec<ShelfTile>,
}

type LiveShelf = Exclusive<ShelfEntry>;

pub(crate) static SHELVES: Registry<LiveShelf> = Registry::new(6, "shelf");

fn shelf(handle: RipeShelf) -> FfiResult<Arc<LiveShelf>> {
    SHELVES.get(handle.id)
}

/// Makes a shelf of `count` items, item `i` shown from `bakes[i]` (bakes of the scheduled ageing
/// alone, e.g. `ripe_bake_new_from_prep`; items may share a bake), at the bakes' start time, with
/// `threads` worker threads (1 to 16), and writes its handle to `*out_shelf`; the caller owns it.
/// The shelf keeps what it needs of the bakes, which may be freed at any time.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE` (a bake; the message names its index);
/// `INVALID_ARGUMENT` (`count` 0, `threads` out of range, a bake made by
/// `ripe_bake_from_ageing` after seeds).
///
/// Thread safety: may be called from any number of threads at once.
///
/// # Safety
/// `bakes` must point to `count` readable handles; `out_shelf` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_new(
    bakes: *const RipeBake,
    count: usize,
    threads: u32,
    out_shelf: *mut RipeShelf,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_shelf, "out_shelf")?;
        // SAFETY: forwarded contract.
        let handles = unsafe { args::in_slice(bakes, count, "bakes")? };
        let mut list = Vec::with_capacity(handles.len());
        for (i, h) in handles.iter().enumerate() {
            let b = self::bake(*h).map_err(|f| {
                Failure::new(f.status, format!("argument `bakes[{i}]`: {}", f.message))
            })?;
            list.push(b);
        }
        let shelf = Shelf::new(list, threads as usize)?;
        let id = SHELVES.insert(Exclusive::new(
            "shelf",
            ShelfEntry {
                shelf,
                front: Vec::new(),
            },
        ))?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, RipeShelf { id }) };
        Ok(())
    })
}

/// Sets item `item`'s share of the screen, `priority` ≥ 0 (0 = out of view: its tiles upload
/// last and it steps every 8th frame). Default value: 1.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`item`, `priority` negative or not
/// finite); `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_shelf_set_priority(
    shelf: RipeShelf,
    item: u32,
    priority: f32,
) -> RipeStatus {
    guard(|| self::shelf(shelf)?.with(|s| Ok(s.shelf.set_priority(item as usize, priority)?)))
}

/// Sets item `item`'s day offset: it shows `t + offset_days` when the scene's time is `t` (its
/// age at scene time 0), so items of different start days share one shelf. Default value: 0.
/// Takes effect at the next `ripe_shelf_advance`; seeds keep the item time they were made at.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`item`, `offset_days` not finite);
/// `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_shelf_set_day_offset(
    shelf: RipeShelf,
    item: u32,
    offset_days: f32,
) -> RipeStatus {
    guard(|| {
        self::shelf(shelf)?.with(|s| Ok(s.shelf.set_day_offset(item as usize, offset_days)?))
    })
}

/// One frame: hands the scene time `t_days` (any finite time, forwards or backwards; each item
/// shows it plus its day offset) to the workers and returns at once; items with session events
/// are brought there on the workers.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`t_days` not finite); `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_shelf_advance(shelf: RipeShelf, t_days: f32) -> RipeStatus {
    guard(|| self::shelf(shelf)?.with(|s| Ok(s.shelf.advance(t_days)?)))
}

/// Seeds the p-system named by the `name_len` bytes of UTF-8 at `name` on item `item` at atlas
/// `(u, v)` within `radius_m` metres, at the time of the last `ripe_shelf_advance` plus the
/// item's day offset (as
/// `ripe_ageing_seed` does in a live manager; recorded, so seeks replay it). Checked here,
/// applied by a worker: its tiles come with a later `ripe_shelf_collect`.
///
/// Statuses: `OK`; `NULL_POINTER` (`name`); `INVALID_HANDLE`; `INVALID_ARGUMENT` (`item`, not
/// UTF-8, NaN, out of range, outside every chart); `UNKNOWN_NAME`; `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
///
/// # Safety
/// `name` must point to `name_len` readable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_seed(
    shelf: RipeShelf,
    item: u32,
    name: *const c_char,
    name_len: usize,
    u: f32,
    v: f32,
    radius_m: f32,
) -> RipeStatus {
    guard(|| {
        // SAFETY: forwarded contract.
        let name = unsafe { args::in_str(name, name_len, "name")? };
        self::shelf(shelf)?.with(|s| Ok(s.shelf.seed(item as usize, name, u, v, radius_m)?))
    })
}

/// Collects the tiles the workers finished and hands out those that fit in `max_bytes` of upload
/// (albedo + height; at least 6144, one full tile), in this order: the tile that waited longest
/// if it waited 36 frames or more (so none starves); tiles of a seed not shown yet (a bruise
/// shows at once); other tiles that waited 36 frames; the rest larger items first, waiting
/// raising a tile's score. A seed made in an earlier frame that no worker has started yet is
/// applied by this call on the calling thread (one item per call), so it shows by the next
/// frame even when every worker is busy.
/// Writes how many were handed out to `*out_count`; read them with `ripe_shelf_tile_info` and
/// `ripe_shelf_copy_tile` (indices `0 .. count`) until the next collect replaces them.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`max_bytes`); `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_count` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_collect(
    shelf: RipeShelf,
    max_bytes: usize,
    out_count: *mut u32,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_count, "out_count")?;
        self::shelf(shelf)?.with(|s| {
            // Collect into a new list so that a failed call leaves the handed-out tiles readable.
            let mut next = Vec::with_capacity(s.front.capacity());
            s.shelf.collect(max_bytes, &mut next)?;
            s.front = next;
            // SAFETY: checked by `out_ptr`.
            unsafe { args::write(out, count_u32(s.front.len())) };
            Ok(())
        })
    })
}

fn front_tile(s: &ShelfEntry, index: u32) -> FfiResult<&ShelfTile> {
    s.front.get(index as usize).ok_or_else(|| {
        Failure::argument(
            "index",
            format!(
                "{index} is out of range: the last collect handed out {} tiles",
                s.front.len()
            ),
        )
    })
}

/// Writes collected tile `index`'s item, tile, rectangle and time to `*out_tile`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`index`); `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_tile` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_tile_info(
    shelf: RipeShelf,
    index: u32,
    out_tile: *mut RipeShelfTile,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_tile, "out_tile")?;
        self::shelf(shelf)?.with(|s| {
            let t = front_tile(s, index)?;
            let info = RipeShelfTile {
                item: t.item,
                tile: t.tile,
                rect: RipeRect {
                    x: t.rect.x,
                    y: t.rect.y,
                    w: t.rect.w,
                    h: t.rect.h,
                },
                sim_time_days: t.sim_time,
                waited_frames: u32::try_from(t.waited_frames).unwrap_or(u32::MAX),
            };
            // SAFETY: checked by `out_ptr`.
            unsafe { args::write(out, info) };
            Ok(())
        })
    })
}

/// Copies collected tile `index`: RGBA8 albedo (`w · h · 4` bytes, rows of `w` texels) to
/// `albedo` and the height map (`w · h` values) to `height`; either may be NULL with length 0 to
/// skip it. Nothing is written on failure.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`index`);
/// `BUFFER_TOO_SMALL`; `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
///
/// # Safety
/// `albedo` must be NULL or point to `albedo_len` writable bytes, `height` NULL or to
/// `height_len` writable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_copy_tile(
    shelf: RipeShelf,
    index: u32,
    albedo: *mut u8,
    albedo_len: usize,
    height: *mut u16,
    height_len: usize,
) -> RipeStatus {
    guard(|| {
        self::shelf(shelf)?.with(|s| {
            let t = front_tile(s, index)?;
            let skip_a = albedo.is_null() && albedo_len == 0;
            let skip_h = height.is_null() && height_len == 0;
            // Check both before writing either.
            let a = if skip_a {
                None
            } else {
                Some(args::out_array(
                    albedo,
                    albedo_len,
                    t.albedo.len(),
                    "albedo",
                )?)
            };
            let h = if skip_h {
                None
            } else {
                Some(args::out_array(
                    height,
                    height_len,
                    t.height.len(),
                    "height",
                )?)
            };
            if let Some(a) = a {
                // SAFETY: checked by `out_array`; writable per the caller.
                unsafe { args::copy_out(&t.albedo, a) };
            }
            if let Some(h) = h {
                // SAFETY: checked by `out_array`; writable per the caller.
                unsafe { args::copy_out(&t.height, h) };
            }
            Ok(())
        })
    })
}

/// Brings every item with events to the last handed-over time (out-of-view ones too) and waits
/// for the workers: for seeks that must show at once, tests and the end of a session.
///
/// Statuses: `OK`; `INVALID_HANDLE`; `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_shelf_wait_idle(shelf: RipeShelf) -> RipeStatus {
    guard(|| {
        self::shelf(shelf)?.with(|s| {
            s.shelf.wait_idle();
            Ok(())
        })
    })
}

/// Writes the shelf's counters to `*out_stats`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUSY`.
///
/// Thread safety: one thread at a time per shelf; concurrent use gives `BUSY`.
///
/// # Safety
/// `out_stats` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_shelf_stats(
    shelf: RipeShelf,
    out_stats: *mut RipeShelfStats,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_stats, "out_stats")?;
        self::shelf(shelf)?.with(|s| {
            let st = RipeShelfStats {
                items: count_u32(s.shelf.len()),
                threads: count_u32(s.shelf.threads()),
                frame: s.shelf.frame(),
                backlog: count_u32(s.shelf.backlog_len()),
                collected: count_u32(s.front.len()),
                worker_ns: s.shelf.worker_ns(),
            };
            // SAFETY: checked by `out_ptr`.
            unsafe { args::write(out, st) };
            Ok(())
        })
    })
}

/// Releases a shelf, stopping and joining its workers. A null, already freed or stale handle
/// is ignored.
///
/// Statuses: `OK` always.
///
/// Thread safety: any thread; a call running on the shelf in another thread finishes
/// normally, later calls get `INVALID_HANDLE`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_shelf_free(shelf: RipeShelf) -> RipeStatus {
    guard(|| {
        SHELVES.remove(shelf.id);
        Ok(())
    })
}
