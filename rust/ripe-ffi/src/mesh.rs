//! Meshes: one LOD of a generated variant, copied out count-then-fill, as separate attribute
//! arrays or one interleaved vertex buffer whose layout the caller names (for Unity's
//! `Mesh.MeshData`).

use std::sync::{Arc, OnceLock};

use ripe::{Mesh, Species};

use crate::args;
use crate::boundary::{Failure, FfiResult, guard};
use crate::handle::Registry;
use crate::preset::{RipePreset, check_lod, lod_count, preset};
use crate::status::RipeStatus;

/// One LOD of a generated variant. Opaque id; zero is the null handle. Made by
/// `ripe_mesh_generate` or `ripe_mesh_generate_batch`, released by `ripe_mesh_free`.
/// Immutable: may be read from any number of threads at once.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeMesh {
    /// The id; treat as opaque.
    pub id: u64,
}

/// An axis-aligned box in metres.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeAabb {
    /// Smallest corner (x, y, z).
    pub min: [f32; 3],
    /// Largest corner (x, y, z).
    pub max: [f32; 3],
}

/// What defines a mesh and where it sits in its variant's LOD chain.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeMeshInfo {
    /// The seed the variant was sampled with.
    pub seed: u64,
    /// The deformity in `[0, 1]` it was sampled with.
    pub deformity: f32,
    /// This mesh's level of detail (0: most detailed).
    pub lod: u32,
    /// Number of LODs the variant has (valid `lod` arguments are `0..lod_count`).
    pub lod_count: u32,
    /// Skeleton nodes spawned at random (growths, forks) in the variant.
    pub spawned_nodes: u32,
    /// The variant's shape deviation from the species' base shape (see `ripe_mesh_deviation`;
    /// measured when first asked for).
    pub deviation: f32,
}

/// Where each attribute goes in one interleaved vertex: every vertex occupies `stride` bytes;
/// each attribute is written as little-endian/native `float`s at its byte offset inside the
/// vertex, or not at all when the offset is `-1`. Attributes must lie inside the stride and not
/// overlap; no alignment is required. Bytes the layout does not name are left untouched.
///
/// Sizes: position 12 bytes (x, y, z), normal 12, tangent 16 (x, y, z, w = bitangent sign),
/// uv 8 (u, v).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RipeVertexLayout {
    /// Bytes from one vertex to the next; `> 0`.
    pub stride: u32,
    /// Byte offset of the position, or -1 for none.
    pub position_offset: i32,
    /// Byte offset of the normal, or -1 for none.
    pub normal_offset: i32,
    /// Byte offset of the tangent, or -1 for none.
    pub tangent_offset: i32,
    /// Byte offset of the uv, or -1 for none.
    pub uv_offset: i32,
}

/// Kind of a part range: a stalk-like tube (stalk, banana neck and tip, carrot crown stub).
pub const RIPE_PART_STALK: u32 = 1;
/// Kind of a part range: one sepal of a calyx.
pub const RIPE_PART_CALYX: u32 = 2;

/// One part of a mesh (a stalk, a sepal): its triangles are the `index_count` indices from
/// `first_index` of the mesh's index list, and its vertices are used by it alone. The skin is the
/// indices before the first part. Every part is a closed surface, in its own region of the
/// species' atlas, so the item stays one material and one draw call (or one submesh per part).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RipeMeshPart {
    /// `RIPE_PART_STALK` or `RIPE_PART_CALYX`.
    pub kind: u32,
    /// First index of the part in the index list (a multiple of 3).
    pub first_index: u32,
    /// Number of indices (a multiple of 3).
    pub index_count: u32,
}

/// A registered mesh: one LOD and the facts of its variant (`info.deviation` is NaN: the
/// variant's `deviation` holds it).
pub(crate) struct MeshEntry {
    pub mesh: Mesh,
    pub info: RipeMeshInfo,
    pub deviation: Arc<Deviation>,
    /// The content hash of the preset the variant was generated from (what
    /// `ripe_bake_new_for_item` checks the prep's against).
    pub preset_hash: Arc<str>,
}

/// A variant's shape deviation, shared by its LODs and measured when first asked for
/// (`ripe_mesh_deviation`, `ripe_mesh_info`): generation skips the measure, about a third of its
/// work, which a caller that only shows items (a Unity shelf) never needs. The measure
/// (`ripe::stages::shape::pipeline::measure`) rebuilds the skin from `(preset, seed,
/// deformity)` and gives the same figure a measured generation would, bit for bit.
pub(crate) struct Deviation {
    value: OnceLock<Result<f32, (RipeStatus, String)>>,
    /// What the measure needs: the preset, seed and deformity (none when the value is known).
    source: Option<(Arc<Species>, u64, f32)>,
}

impl Deviation {
    /// The deviation of `variant`'s item: its figure when it was measured, else measured on
    /// first use.
    pub(crate) fn of(variant: &ripe::Variant, species: Arc<Species>) -> Arc<Self> {
        if variant.deviation.is_finite() {
            return Self::known(variant.deviation);
        }
        Arc::new(Deviation {
            value: OnceLock::new(),
            source: Some((species, variant.seed, variant.deformity)),
        })
    }

    /// A figure known already.
    pub(crate) fn known(value: f32) -> Arc<Self> {
        let cell = OnceLock::new();
        let _ = cell.set(Ok(value));
        Arc::new(Deviation {
            value: cell,
            source: None,
        })
    }

    /// The figure, measuring it the first time (concurrent first calls measure once).
    pub(crate) fn get(&self) -> FfiResult<f32> {
        let r = self.value.get_or_init(|| match &self.source {
            Some((species, seed, deformity)) => {
                ripe::stages::shape::pipeline::measure(species, *seed, *deformity)
                    .map(|m| m.rms)
                    .map_err(|e| (RipeStatus::of(&e), e.to_string()))
            }
            None => Err((
                RipeStatus::Internal,
                "a mesh without its deviation or what measures it".to_string(),
            )),
        });
        match r {
            Ok(v) => Ok(*v),
            Err((status, message)) => Err(Failure::new(*status, message.clone())),
        }
    }
}

pub(crate) static MESHES: Registry<MeshEntry> = Registry::new(2, "mesh");

pub(crate) fn entry(handle: RipeMesh) -> FfiResult<Arc<MeshEntry>> {
    MESHES.get(handle.id)
}

/// Checks a deformity argument.
pub(crate) fn check_deformity(deformity: f32, name: &str) -> FfiResult<f32> {
    args::float_in(deformity, 0.0, 1.0, name)
}

/// In `ripe_mesh_generate_batch`, asks for every LOD of each item instead of one.
pub const RIPE_ALL_LODS: u32 = 0xFFFF_FFFF;

/// The registered meshes of a variant of `species`: its LOD `lod`, or all of them (LOD 0 first)
/// for [`RIPE_ALL_LODS`], sharing one [`Deviation`].
pub(crate) fn split_lods(
    variant: ripe::Variant,
    lod: u32,
    species: Arc<Species>,
) -> FfiResult<Vec<MeshEntry>> {
    let lod_count = variant.lods.len();
    if lod != RIPE_ALL_LODS && lod as usize >= lod_count {
        return Err(Failure::argument(
            "lod",
            format!("{lod} is out of range: the variant has {lod_count} LODs"),
        ));
    }
    let info = |k: usize| RipeMeshInfo {
        seed: variant.seed,
        deformity: variant.deformity,
        lod: k as u32,
        lod_count: u32::try_from(lod_count).unwrap_or(u32::MAX),
        spawned_nodes: u32::try_from(variant.spawned_nodes).unwrap_or(u32::MAX),
        deviation: f32::NAN,
    };
    let deviation = Deviation::of(&variant, species);
    let preset_hash: Arc<str> = Arc::from(variant.preset_hash.as_str());
    let infos: Vec<RipeMeshInfo> = (0..lod_count).map(info).collect();
    Ok(variant
        .lods
        .into_iter()
        .zip(infos)
        .filter(|(_, i)| lod == RIPE_ALL_LODS || i.lod == lod)
        .map(|(mesh, info)| MeshEntry {
            mesh,
            info,
            deviation: Arc::clone(&deviation),
            preset_hash: Arc::clone(&preset_hash),
        })
        .collect())
}

/// Registers meshes and writes their handles to a checked output array.
///
/// # Safety
/// `out` must have passed `args::out_array` for at least `entries.len()` handles.
pub(crate) unsafe fn register_into(entries: Vec<MeshEntry>, out: *mut RipeMesh) -> FfiResult {
    let handles: Vec<RipeMesh> = MESHES
        .insert_all(entries)?
        .into_iter()
        .map(|id| RipeMesh { id })
        .collect();
    // SAFETY: per the caller, `out` holds at least `handles.len()` handles.
    unsafe { args::copy_out(&handles, out) };
    Ok(())
}

/// Generates the variant `(preset, seed, deformity)` and writes a handle to its LOD `lod` to
/// `*out_mesh`. The same inputs give the same bytes on every run, machine and thread count. The
/// caller owns the handle and releases it with `ripe_mesh_free`.
///
/// Statuses: `OK`; `NULL_POINTER` (`out_mesh`); `INVALID_HANDLE` (`preset`);
/// `INVALID_ARGUMENT` (`deformity` NaN or outside `[0, 1]`, `lod` beyond the chain); `LIMIT`;
/// `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once, on the same preset too.
///
/// # Safety
/// `out_mesh` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_generate(
    preset: RipePreset,
    seed: u64,
    deformity: f32,
    lod: u32,
    out_mesh: *mut RipeMesh,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_mesh, "out_mesh")?;
        let deformity = check_deformity(deformity, "deformity")?;
        let species = self::preset(preset)?;
        check_lod(&species, lod)?;
        let variant = unmeasured(&species, seed, deformity)?;
        // SAFETY: `out` holds one handle (checked by `out_ptr`) and one entry is made.
        unsafe { register_into(split_lods(variant, lod, species)?, out) }
    })
}

/// Generates the variant `(preset, seed, deformity)` once and writes a handle to each of its
/// LODs, LOD 0 (most detailed) first, to `out_meshes[0 .. lod_count]`, where `lod_count` is
/// what `ripe_preset_lod_count` gives; `out_meshes` holds `out_len` handles. The caller owns
/// the handles and releases each with `ripe_mesh_free`. All or nothing.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`deformity`,
/// misaligned `out_meshes`); `BUFFER_TOO_SMALL` (`out_len < lod_count`, checked before any
/// work); `LIMIT`; `GEOMETRY`.
///
/// Thread safety: may be called from any number of threads at once, on the same preset too.
///
/// # Safety
/// `out_meshes` must be NULL or point to `out_len` writable `RipeMesh`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_generate_lods(
    preset: RipePreset,
    seed: u64,
    deformity: f32,
    out_meshes: *mut RipeMesh,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        let species = self::preset(preset)?;
        // The room for the handles first, as the header promises.
        let out = args::out_array(out_meshes, out_len, lod_count(&species), "out_meshes")?;
        let deformity = check_deformity(deformity, "deformity")?;
        let variant = unmeasured(&species, seed, deformity)?;
        let entries = split_lods(variant, RIPE_ALL_LODS, species)?;
        if entries.len() > out_len {
            return Err(Failure::new(
                RipeStatus::Internal,
                "the variant has more LODs than its preset names",
            ));
        }
        // SAFETY: `out` holds `out_len >= entries.len()` handles (checked).
        unsafe { register_into(entries, out) }
    })
}

/// The variant under the default limits, its deviation left to [`Deviation`].
fn unmeasured(species: &Species, seed: u64, deformity: f32) -> ripe::Result<ripe::Variant> {
    ripe::stages::shape::pipeline::generate_unmeasured(
        species,
        seed,
        deformity,
        &ripe::Limits::default(),
    )
}

/// Writes the count `pick` gives for `mesh` to `*out_count` (checked first): the body of the
/// count calls.
fn write_count(mesh: RipeMesh, out_count: *mut usize, pick: fn(&Mesh) -> usize) -> FfiResult {
    let out = args::out_ptr(out_count, "out_count")?;
    let n = pick(&entry(mesh)?.mesh);
    // SAFETY: checked by `out_ptr`.
    unsafe { args::write(out, n) };
    Ok(())
}

/// Writes the mesh's number of vertices to `*out_count` (each attribute array has that many
/// elements).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_count` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_vertex_count(
    mesh: RipeMesh,
    out_count: *mut usize,
) -> RipeStatus {
    guard(|| write_count(mesh, out_count, |m| m.positions.len()))
}

/// Writes the mesh's number of indices (three per triangle) to `*out_count`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_count` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_index_count(
    mesh: RipeMesh,
    out_count: *mut usize,
) -> RipeStatus {
    guard(|| write_count(mesh, out_count, |m| m.indices.len()))
}

fn copy_floats(
    mesh: RipeMesh,
    out: *mut f32,
    out_len: usize,
    pick: fn(&Mesh) -> &[f32],
) -> FfiResult {
    args::copy_all(pick(&entry(mesh)?.mesh), out, out_len, "out")
}

/// Copies the positions (metres; x, y, z per vertex, `3 * vertex_count` floats) into `out`,
/// which holds `out_len` floats.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`out` misaligned);
/// `BUFFER_TOO_SMALL` (nothing written).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_positions(
    mesh: RipeMesh,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| copy_floats(mesh, out, out_len, |m| m.positions.as_flattened()))
}

/// Copies the unit outward normals (`3 * vertex_count` floats) into `out`, which holds
/// `out_len` floats.
///
/// Statuses: as `ripe_mesh_copy_positions`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_normals(
    mesh: RipeMesh,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| copy_floats(mesh, out, out_len, |m| m.normals.as_flattened()))
}

/// Copies the tangents (`4 * vertex_count` floats: unit x, y, z along +u and the bitangent sign
/// w = ±1, as glTF) into `out`, which holds `out_len` floats.
///
/// Statuses: as `ripe_mesh_copy_positions`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_tangents(
    mesh: RipeMesh,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| copy_floats(mesh, out, out_len, |m| m.tangents.as_flattened()))
}

/// Copies the texture coordinates in the species' canonical atlas (`2 * vertex_count` floats,
/// u, v in `[0, 1]`, glTF convention: v = 0 at the top of the image) into `out`, which holds
/// `out_len` floats.
///
/// Statuses: as `ripe_mesh_copy_positions`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_uvs(
    mesh: RipeMesh,
    out: *mut f32,
    out_len: usize,
) -> RipeStatus {
    guard(|| copy_floats(mesh, out, out_len, |m| m.uvs.as_flattened()))
}

/// Writes 1 to `*out_fits` when 16-bit indices can address every vertex, else 0.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_fits` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_fits_u16(mesh: RipeMesh, out_fits: *mut u8) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_fits, "out_fits")?;
        let e = entry(mesh)?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, u8::from(e.mesh.fits_u16())) };
        Ok(())
    })
}

/// Copies the triangle list (`index_count` indices, counter-clockwise seen from outside) as
/// 16-bit indices into `out`, which holds `out_len` of them.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (misaligned);
/// `BUFFER_TOO_SMALL`; `INDEX_OVERFLOW` (more than 65536 vertices: use
/// `ripe_mesh_copy_indices_u32`). Nothing is written on failure.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable `uint16_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_indices_u16(
    mesh: RipeMesh,
    out: *mut u16,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        let e = entry(mesh)?;
        let src = &e.mesh.indices;
        let dst = args::out_array(out, out_len, src.len(), "out")?;
        if !e.mesh.fits_u16() || src.iter().any(|&i| i > u32::from(u16::MAX)) {
            return Err(Failure::new(
                RipeStatus::IndexOverflow,
                format!(
                    "mesh has {} vertices, more than 16-bit indices address",
                    e.mesh.positions.len()
                ),
            ));
        }
        for (k, &i) in src.iter().enumerate() {
            // SAFETY: `k < src.len() <= out_len` (checked); the value fits (checked above).
            unsafe { dst.add(k).write(i as u16) };
        }
        Ok(())
    })
}

/// Copies the triangle list as 32-bit indices into `out`, which holds `out_len` of them.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (misaligned);
/// `BUFFER_TOO_SMALL` (nothing written).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable `uint32_t`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_indices_u32(
    mesh: RipeMesh,
    out: *mut u32,
    out_len: usize,
) -> RipeStatus {
    guard(|| args::copy_all(&entry(mesh)?.mesh.indices, out, out_len, "out"))
}

/// The byte ranges of the named attributes of a layout, checked.
fn layout_ranges(layout: &RipeVertexLayout) -> FfiResult<Vec<(&'static str, usize, usize)>> {
    if layout.stride == 0 {
        return Err(Failure::argument("layout.stride", "must be > 0"));
    }
    let stride = layout.stride as usize;
    let named = [
        ("layout.position_offset", layout.position_offset, 12),
        ("layout.normal_offset", layout.normal_offset, 12),
        ("layout.tangent_offset", layout.tangent_offset, 16),
        ("layout.uv_offset", layout.uv_offset, 8),
    ];
    let mut ranges = Vec::new();
    for (name, offset, size) in named {
        if offset == -1 {
            continue;
        }
        let start = usize::try_from(offset)
            .map_err(|_| Failure::argument(name, format!("must be >= 0 or -1 (got {offset})")))?;
        if start + size > stride {
            return Err(Failure::argument(
                name,
                format!("{size} bytes at {start} pass the stride of {stride}"),
            ));
        }
        for &(other, s, n) in &ranges {
            if start < s + n && s < start + size {
                return Err(Failure::argument(name, format!("overlaps `{other}`")));
            }
        }
        ranges.push((name, start, size));
    }
    Ok(ranges)
}

/// Writes the vertices into one interleaved buffer of `out_len` bytes whose layout `*layout`
/// names (stride and one byte offset per attribute, -1 for absent), as Unity's
/// `Mesh.MeshData.GetVertexData<byte>(stream)` expects for `VertexAttributeFormat.Float32`
/// attributes. Needs `stride * vertex_count` bytes. Call once per stream when the attributes
/// are split over several streams.
///
/// Statuses: `OK`; `NULL_POINTER` (`layout`, `out`); `INVALID_HANDLE`; `INVALID_ARGUMENT`
/// (stride 0, an offset below -1, an attribute past the stride, two attributes overlapping);
/// `BUFFER_TOO_SMALL`. Nothing is written on failure.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `layout` must be NULL or point to a readable `RipeVertexLayout`; `out` must be NULL or point
/// to `out_len` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_interleaved(
    mesh: RipeMesh,
    layout: *const RipeVertexLayout,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        if layout.is_null() {
            return Err(Failure::null("layout"));
        }
        // SAFETY: non-null; the caller guarantees it is readable. Read unaligned to be lenient.
        let layout = unsafe { layout.read_unaligned() };
        let ranges = layout_ranges(&layout)?;
        let e = entry(mesh)?;
        let m = &e.mesh;
        let n = m.positions.len();
        let needed = (layout.stride as usize)
            .checked_mul(n)
            .ok_or_else(|| Failure::argument("layout.stride", "stride * vertex_count overflows"))?;
        let dst = args::out_array(out, out_len, needed, "out")?;
        for (name, offset, size) in ranges {
            let src: &[f32] = match name {
                "layout.position_offset" => m.positions.as_flattened(),
                "layout.normal_offset" => m.normals.as_flattened(),
                "layout.tangent_offset" => m.tangents.as_flattened(),
                _ => m.uvs.as_flattened(),
            };
            let width = size / 4;
            if src.len() != width * n {
                return Err(Failure::new(
                    RipeStatus::Internal,
                    format!("{name}: attribute length does not match the vertex count"),
                ));
            }
            for v in 0..n {
                let bytes = &src[v * width..(v + 1) * width];
                // SAFETY: `v * stride + offset + 4 * width <= stride * n <= out_len` (the
                // layout check keeps `offset + size <= stride`); byte copies need no alignment.
                unsafe {
                    std::ptr::copy_nonoverlapping(
                        bytes.as_ptr().cast::<u8>(),
                        dst.add(v * layout.stride as usize + offset),
                        4 * width,
                    );
                }
            }
        }
        Ok(())
    })
}

/// Writes the number of parts of the mesh (stalks, sepals; 0 for a skin alone) to `*out_count`.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_count` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_part_count(mesh: RipeMesh, out_count: *mut usize) -> RipeStatus {
    guard(|| write_count(mesh, out_count, |m| m.parts.len()))
}

/// Copies the mesh's parts, in index order, into `out`, which holds `out_len` elements (ask
/// `ripe_mesh_part_count` first; a mesh with no part accepts NULL with `out_len` 0).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `BUFFER_TOO_SMALL` (nothing written).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out` must be NULL or point to `out_len` writable `RipeMeshPart`s.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_copy_parts(
    mesh: RipeMesh,
    out: *mut RipeMeshPart,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        let parts: Vec<RipeMeshPart> = entry(mesh)?
            .mesh
            .parts
            .iter()
            .map(|p| RipeMeshPart {
                kind: match p.kind {
                    ripe::PartKind::Stalk => RIPE_PART_STALK,
                    ripe::PartKind::Calyx => RIPE_PART_CALYX,
                },
                first_index: p.first_index,
                index_count: p.index_count,
            })
            .collect();
        args::copy_all(&parts, out, out_len, "out")
    })
}

/// Writes the bounding box of the positions to `*out_bounds` (a zero box for an empty mesh).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`.
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_bounds` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_bounds(mesh: RipeMesh, out_bounds: *mut RipeAabb) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_bounds, "out_bounds")?;
        let b = entry(mesh)?.mesh.bounds();
        // SAFETY: checked by `out_ptr`.
        unsafe {
            args::write(
                out,
                RipeAabb {
                    min: b.min,
                    max: b.max,
                },
            )
        };
        Ok(())
    })
}

/// Writes the variant's shape deviation from the species' base shape to `*out_deviation`: the
/// RMS distance between the variant's skeleton-swept surface and the base's, normalised by the
/// base's size (0 for the base shape itself). The same for every LOD of a variant.
///
/// Generation does not measure it (about a third of its work): the first call for a variant's
/// meshes (this or `ripe_mesh_info`) rebuilds its skin and measures it, about as long as
/// generating it again; later calls return the stored figure. The figure is the same either way.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `LIMIT`, `GEOMETRY` (the measure failed;
/// not expected for a mesh that was generated).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_deviation` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_deviation(
    mesh: RipeMesh,
    out_deviation: *mut f32,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_deviation, "out_deviation")?;
        let e = entry(mesh)?;
        let d = e.deviation.get()?;
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, d) };
        Ok(())
    })
}

/// Writes what defines the mesh (seed, deformity, LOD, LOD count, spawned nodes, deviation) to
/// `*out_info`. The deviation is measured by the first call that asks for it (see
/// `ripe_mesh_deviation`): a caller that needs only the other facts finds them in its own
/// arguments (a batch's meshes are item-major, LOD 0 first).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `LIMIT`, `GEOMETRY` (the measure failed).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_info` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_info(mesh: RipeMesh, out_info: *mut RipeMeshInfo) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_info, "out_info")?;
        let e = entry(mesh)?;
        let info = RipeMeshInfo {
            deviation: e.deviation.get()?,
            ..e.info
        };
        // SAFETY: checked by `out_ptr`.
        unsafe { args::write(out, info) };
        Ok(())
    })
}

/// `ripe_mesh_rest_pose` mode: set down upright (stalk end up) and let go.
pub const RIPE_REST_PLACED: u32 = 0;
/// `ripe_mesh_rest_pose` mode: the lowest centre of mass over every orientation (tumbled).
pub const RIPE_REST_DROPPED: u32 = 1;

/// How an item rests on a flat shelf (see `ripe_mesh_rest_pose`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeRestPose {
    /// Rotation quaternion (x, y, z, w), in the library's right-handed +Y-up frame, that turns
    /// the item from its generated frame into its rest pose about `centroid`.
    pub rotation: [f32; 4],
    /// The direction, in the generated frame, that points down at rest.
    pub down: [f32; 3],
    /// The item's volume centroid in its generated frame, metres.
    pub centroid: [f32; 3],
    /// Height of the centroid above the shelf at rest, metres: after rotating about the centroid,
    /// put the centroid this high above the shelf.
    pub com_height_m: f32,
}

/// Writes how the item of `mesh` rests on a flat, horizontal shelf to `*out_pose`: the rotation
/// about its centre of mass (uniform density) and the height of that centre above the shelf.
/// `mode` `RIPE_REST_PLACED`: the item is set down in its generated frame (upright) and let go;
/// it rolls to the nearest equilibrium, so apples, tomatoes, pears and peppers stand and bananas
/// and carrots lie on their sides. `RIPE_REST_DROPPED`: the lowest equilibrium over every
/// orientation (how a tumbled item most often ends). Compute it on LOD 0 and apply the same pose
/// to every LOD of the item. Deterministic; it costs about a millisecond (`ripe::stages::shape::
/// rest` samples the support function).
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `INVALID_ARGUMENT` (`mode` unknown);
/// `GEOMETRY` (the mesh encloses no volume).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_pose` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_rest_pose(
    mesh: RipeMesh,
    mode: u32,
    out_pose: *mut RipeRestPose,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_pose, "out_pose")?;
        let e = entry(mesh)?;
        let r = match mode {
            RIPE_REST_PLACED => ripe::stages::shape::rest::rest_pose(&e.mesh)?,
            RIPE_REST_DROPPED => ripe::stages::shape::rest::lowest_rest_pose(&e.mesh)?,
            m => {
                return Err(Failure::argument(
                    "mode",
                    format!("must be RIPE_REST_PLACED (0) or RIPE_REST_DROPPED (1) (got {m})"),
                ));
            }
        };
        // SAFETY: checked by `out_ptr`.
        unsafe {
            args::write(
                out,
                RipeRestPose {
                    rotation: r.rotation,
                    down: r.down,
                    centroid: r.centroid,
                    com_height_m: r.com_height_m,
                },
            )
        };
        Ok(())
    })
}

/// What a shelf needs of an item's LOD 0 (see `ripe_mesh_shelf_facts`), in the library's
/// right-handed +Y-up frame.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RipeShelfFacts {
    /// Rotation quaternion (x, y, z, w): the placed rest pose (`ripe_mesh_rest_pose`,
    /// `RIPE_REST_PLACED`), normalised, then, for a lying item, turned about +Y so that its
    /// length lies along the x axis.
    pub rotation: [f32; 4],
    /// Smallest corner of the vertices turned by `rotation` about the origin, metres.
    pub rested_min: [f32; 3],
    /// Largest corner of the vertices turned by `rotation` about the origin, metres.
    pub rested_max: [f32; 3],
    /// Volume the mesh encloses, cubic metres.
    pub volume_m3: f64,
    /// 1 when the rested item lies along its length (its footprint across +Y at least 1.5 times
    /// longer than wide) and `rotation` includes the turn onto the x axis, else 0.
    pub lying: u32,
}

/// Writes what a shelf needs of the item of `mesh` (its LOD 0) to `*out_facts`, from one read
/// of the mesh: the placed rest rotation, turned about +Y to lay a lying item along the x axis;
/// the bounds of the vertices so turned; the enclosed volume (for a mass from a density). The
/// Unity layer's spawn workers call it instead of copying LOD 0 out and looping over it in C#.
/// The arithmetic is the Unity layer's (in its z-mirrored frame, mirrored back exactly), so the
/// Unity layer's own loops over a built mesh give the same floats. Deterministic.
///
/// Statuses: `OK`; `NULL_POINTER`; `INVALID_HANDLE`; `GEOMETRY` (the mesh encloses no volume).
///
/// Thread safety: any thread, concurrently with every other mesh read.
///
/// # Safety
/// `out_facts` must be NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_mesh_shelf_facts(
    mesh: RipeMesh,
    out_facts: *mut RipeShelfFacts,
) -> RipeStatus {
    guard(|| {
        let out = args::out_ptr(out_facts, "out_facts")?;
        let f = ripe::stages::shape::rest::shelf_facts(&entry(mesh)?.mesh)?;
        // SAFETY: checked by `out_ptr`.
        unsafe {
            args::write(
                out,
                RipeShelfFacts {
                    rotation: f.rotation,
                    rested_min: f.rested_min,
                    rested_max: f.rested_max,
                    volume_m3: f.volume_m3,
                    lying: u32::from(f.lying),
                },
            )
        };
        Ok(())
    })
}

/// Releases a mesh handle. A null, already freed or stale handle is ignored.
///
/// Statuses: `OK` always.
///
/// Thread safety: any thread; reads running on the mesh in other threads finish normally, later
/// calls get `INVALID_HANDLE`.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_mesh_free(mesh: RipeMesh) -> RipeStatus {
    guard(|| {
        MESHES.remove(mesh.id);
        Ok(())
    })
}
