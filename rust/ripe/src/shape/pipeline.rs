//! # The shape pipeline end to end (paper §III-A, Fig. 1–2)
//!
//! ```text
//! sample → sweep → subdivide → surface::build_surface → decimate::lod_chain_of_sphere
//! ```
//!
//! **Deviation** (what [`Variant::deviation`], [`Variant::deviation_max`] and [`Variant::scale`]
//! hold): mesh-b of the variant (the skin with its growths, forks and lobes, before decimation;
//! parts are not in it) against mesh-b of the species' base shape (every variation neutral, no
//! spawns, no malformations; built once per shape spec and cached), by
//! [`deviation::surface_deviation`]: volume scale factored out, rigidly aligned by ICP, then the
//! area-weighted RMS and the maximum of the symmetric surface distance divided by the base's
//! largest extent. [`deviation()`] is the older skeleton-level figure (swept tubes on a fixed
//! grid, size included), kept for cheap checks of the sampler.
//!
//! **Batches** run items on `threads` scoped worker threads that take items in input order; every
//! item depends only on its own `(seed, deformity)`, so the results are byte-identical to a
//! sequential run.
//!
//! **Scratch.** The stages' large working buffers (the field's blocks, marching cubes' tables
//! and surfaces, smoothing's one-rings, the LOD chain's welds and maps, the checks' buckets) live
//! in a [`Scratch`] that a worker keeps from one item to the next, so its second item reuses the
//! pages of its first instead of faulting in and zeroing fresh ones. Each of its buffers keeps
//! the largest size any item it has made needed, so the whole can exceed what one item needs
//! ([`Scratch::heap_bytes`], which counts hash maps by capacity and so reads a little low:
//! a Granny Smith alone 1.9–2.3 MiB, a worker after a few of them 3.0–3.8 MiB, a banana 3.3, a
//! beefsteak 3.6, one scratch kept over seven items of six presets 4.4–5.2 MiB by order, up to
//! 1.42 times its largest item); the results are the same bytes whatever it held before.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use glam::Vec3;

use super::deviation::{self, Reference, SurfaceDeviation};
use super::malform;
use super::sample::{self, Skeleton};
use super::subdivide::subdivide;
use super::sweep::{self, Tube};
use super::{
    ShapeSpec, StageTimings, SurfaceSettings, SweepMesh, check, decimate, parts, smooth, surface,
};
use super::{check::CheckScratch, decimate::DecimateScratch, surface::SurfaceScratch};
use crate::atlas::{self, SurfaceMetric};
use crate::{Error, Limits, Result, Species, Variant};
use std::sync::Arc;

/// The working buffers one thread reuses from item to item (see the module notes): pass the same
/// scratch to every [`generate_unmeasured_with`] or [`generate_batch_unmeasured`] call a thread
/// makes. Each buffer keeps the largest size an item has needed; the variants are the same bytes
/// as with a fresh scratch.
#[derive(Debug, Default)]
pub struct Scratch {
    surface: SurfaceScratch,
    decimate: DecimateScratch,
    check: CheckScratch,
    /// The parts' checks, apart from the skins' so that each small part's check clears small
    /// buffers (the weld's table and the buckets) instead of ones sized for LOD 0's skin.
    check_parts: CheckScratch,
}

impl Scratch {
    /// An empty scratch (it allocates as the first item needs).
    pub fn new() -> Self {
        Self::default()
    }

    /// Bytes of heap the buffers hold now (their capacities): what a worker keeps between items.
    /// Hash maps count their entries' bytes only, not their spare buckets and control bytes, so
    /// this reads roughly a fifth low for the maps' share (an estimate from hashbrown's layout:
    /// buckets about 8/7 of the capacity, one control byte each).
    pub fn heap_bytes(&self) -> usize {
        self.surface.heap_bytes()
            + self.decimate.heap_bytes()
            + self.check.heap_bytes()
            + self.check_parts.heap_bytes()
    }
}

/// Points around the body in the deviation grid.
pub const DEVIATION_GRID_U: usize = 32;
/// Points along the body in the deviation grid.
pub const DEVIATION_GRID_V: usize = 31;

/// Generates the variant `(species, seed, deformity)` under the default [`Limits`]: the
/// species' malformations for that seed and deformity are made on the preset skeleton
/// ([`malform::apply`]), then it is sampled, swept and meshed. Deterministic: the same inputs
/// give the same bytes on every run, thread count and machine.
pub fn generate(species: &Species, seed: u64, deformity: f32) -> Result<Variant> {
    generate_with_limits(species, seed, deformity, &Limits::default())
}

/// [`generate`] under the caller's `limits`, which bound every stage: spawned nodes and spawn
/// depth (the sampler stops spawning there, deterministically), marching-cubes cells and
/// triangles ([`Error::Limit`] when the shape would need more). Pass the limits the preset was
/// parsed with ([`Species::from_json_with_limits`]) so that parsing and generating agree.
pub fn generate_with_limits(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
) -> Result<Variant> {
    generate_timed(
        species,
        seed,
        deformity,
        limits,
        &mut StageTimings::default(),
    )
}

/// [`generate_with_limits`], recording each stage's duration in `timings` (stages `malform`, `sample`,
/// `sweep`,
/// `subdivide`, then those of [`surface::build_surface`], then `tips` (the pointed ends'
/// centre lines), `deviation`, `taper`, `decimate`, `parts` and `verify`).
///
/// Every LOD is checked before it is returned ([`check::check_mesh`]): a preset whose settings
/// give a mesh that is not one closed, outward, 2-manifold surface of sphere topology with UVs in
/// range (typically a metaball radius below about 1.25 × the edge length, which perforates the
/// shell, or a cell size too coarse for the shape's folds) gets [`Error::Geometry`] naming the
/// LOD and what was wrong, never a broken mesh.
pub fn generate_timed(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
    timings: &mut StageTimings,
) -> Result<Variant> {
    generate_impl(
        species,
        seed,
        deformity,
        limits,
        timings,
        true,
        None,
        &mut Scratch::default(),
    )
}

/// [`generate_with_limits`] without measuring the deviation, which is about a third of the work:
/// the same LODs, byte for byte, with [`Variant::deviation`], [`Variant::deviation_max`] and
/// [`Variant::scale`] NaN (not measured). [`measure`] gives those figures later from
/// `(species, seed, deformity)` alone, the same numbers [`generate`] puts in the variant. For
/// callers that show items and measure few of them (spawning a shelf).
pub fn generate_unmeasured(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
) -> Result<Variant> {
    generate_unmeasured_with(species, seed, deformity, limits, &mut Scratch::default())
}

/// [`generate_unmeasured`] in the buffers of `scratch` (see [`Scratch`]): the same variant,
/// byte for byte.
pub fn generate_unmeasured_with(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
    scratch: &mut Scratch,
) -> Result<Variant> {
    generate_impl(
        species,
        seed,
        deformity,
        limits,
        &mut StageTimings::default(),
        false,
        None,
        scratch,
    )
}

/// One item; `preset_hash` is `species.content_hash()` when the caller has it already (a batch
/// hashes its preset once, not once an item).
#[allow(clippy::too_many_arguments)]
fn generate_impl(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
    timings: &mut StageTimings,
    measured: bool,
    preset_hash: Option<&str>,
    scratch: &mut Scratch,
) -> Result<Variant> {
    check_deformity(deformity)?;
    let spec = &species.shape;
    let Skin {
        mut mesh_b,
        skel,
        malformations,
        tips,
        tubes,
    } = skin(species, seed, deformity, limits, timings, scratch)?;
    // Measured before the body charts are cut: the figures do not depend on the UV layout
    // (the cut's duplicate vertices would shift the ICP's vertex samples).
    let measure = if measured {
        timings.time("deviation", || measure_skin(spec, &mesh_b))?
    } else {
        SurfaceDeviation {
            rms: f32::NAN,
            max: f32::NAN,
            scale: f32::NAN,
        }
    };
    // The body chart goes where the species' layout puts it: a band and two caps; its branches
    // into the species' slots.
    let layout = atlas_layout(species)?;
    super::caps::place_body_charts(&mut mesh_b, &layout);
    // Pointed ends (`tip_taper`), drawn in after the UVs are laid out on the metaballs' round
    // ends, so that the charts, their folds and the deviation are those of the round skin and
    // only the positions and normals move.
    timings.time("taper", || smooth::taper_mesh(&mut mesh_b, &tips));
    let mut lods = timings.time("decimate", || {
        // Every LOD must be of sphere topology (verify_lods).
        decimate::lod_chain_of_sphere(&mesh_b, &spec.mesh.lod_triangles, &mut scratch.decimate)
    })?;
    // A simplified LOD keeps mesh-b's vertices but not its triangles: its tangents follow its
    // own triangles' `∂p/∂u`.
    for lod in &mut lods {
        super::caps::skin_tangents(lod, &layout);
    }
    timings.time("parts", || add_parts(&mut lods, spec, &skel, tubes.first()))?;
    timings.time("verify", || {
        verify_lods(&lods, spec, &mut scratch.check, &mut scratch.check_parts)
    })?;
    Ok(Variant {
        species_id: species.id.clone(),
        preset_hash: preset_hash.map_or_else(|| species.content_hash(), str::to_owned),
        seed,
        deformity,
        lods,
        deviation: measure.rms,
        deviation_max: measure.max,
        scale: measure.scale,
        spawned_nodes: skel.spawned_nodes,
        malformations,
    })
}

/// The skin (mesh-b, before decimation; its body still one chart in the default layout, as the
/// uv stage writes it) of item `(seed, deformity)`, with its sampled skeleton and its
/// malformations.
fn skin(
    species: &Species,
    seed: u64,
    deformity: f32,
    limits: &Limits,
    timings: &mut StageTimings,
    scratch: &mut Scratch,
) -> Result<Skin> {
    let (malformed, malformations) = timings.time("malform", || {
        malform::apply(&species.shape, &species.malformations, seed, deformity)
    });
    let skel = timings.time("sample", || {
        sample::sample(&malformed, seed, deformity, limits)
    })?;
    let mesh_a = build_mesh_a(&malformed, &skel, limits, timings)?;
    let settings = surface_settings(&species.shape);
    let mesh_b =
        surface::build_surface_with(&mesh_a, &settings, limits, timings, &mut scratch.surface)?;
    // The tapers read every tube's end and the parts the body's: made once for both.
    let (tubes, tips) = timings.time("tips", || -> Result<_> {
        if malformed.tip_taper.is_none() {
            return Ok((Vec::new(), Vec::new()));
        }
        let tubes = sweep::tubes(&skel)?;
        let tips = tip_tapers(&malformed, &skel, &tubes, &mesh_a)?;
        Ok((tubes, tips))
    })?;
    Ok(Skin {
        mesh_b,
        skel,
        malformations,
        tips,
        tubes,
    })
}

/// What [`skin`] makes: mesh-b, the skeleton it was swept from, the malformations made, the
/// pointed ends to draw in once the UVs are laid out, and the skeleton's tubes where the tapers
/// made them (body first; empty without `tip_taper`).
struct Skin {
    mesh_b: crate::Mesh,
    skel: Skeleton,
    malformations: Vec<malform::Applied>,
    tips: Vec<smooth::Taper>,
    tubes: Vec<Tube>,
}

/// The deviation figures of item `(seed, deformity)` without decimating or checking its LODs:
/// the same numbers [`generate`] puts in the variant, in about half the time (what the level
/// search measures).
pub fn measure(species: &Species, seed: u64, deformity: f32) -> Result<SurfaceDeviation> {
    check_deformity(deformity)?;
    let limits = Limits::default();
    let Skin { mesh_b, .. } = skin(
        species,
        seed,
        deformity,
        &limits,
        &mut StageTimings::default(),
        &mut Scratch::default(),
    )?;
    measure_skin(&species.shape, &mesh_b)
}

/// Appends the skeleton's stalks and sepals to every LOD that keeps them ([`parts`]); `body` is
/// the skeleton's body tube where the caller has it (made here otherwise).
fn add_parts(
    lods: &mut [crate::Mesh],
    spec: &ShapeSpec,
    skel: &Skeleton,
    body: Option<&Tube>,
) -> Result<()> {
    if skel.parts.is_empty() {
        return Ok(());
    }
    let made;
    let body = match body {
        Some(b) => b,
        None => {
            made = Tube::new(skel, 0)?;
            &made
        }
    };
    // The sepals' points on the body tube are made for the first LOD and kept for the others.
    let mut memo = parts::PartsMemo::default();
    for (k, lod) in lods.iter_mut().enumerate() {
        let target = spec.mesh.lod_triangles.get(k).copied().unwrap_or(0);
        let skin = (lod.positions.as_slice(), lod.indices.as_slice());
        let detail = parts::Detail::for_lod(k, target);
        let meshes = parts::build_parts_with(skel, body, detail, skin, &mut memo)?;
        parts::append_parts(lod, &meshes);
    }
    Ok(())
}

/// Fails when the skin of a LOD, or one of its parts, is not a watertight surface of sphere
/// topology (see [`generate_timed`]).
/// `scratch` is for the skins, `parts_scratch` for the parts.
fn verify_lods(
    lods: &[crate::Mesh],
    spec: &ShapeSpec,
    scratch: &mut CheckScratch,
    parts_scratch: &mut CheckScratch,
) -> Result<()> {
    for (k, lod) in lods.iter().enumerate() {
        for (i, p) in lod.parts.iter().enumerate() {
            let r = check::check_sub_mesh_with(
                lod,
                p.first_index as usize,
                p.index_count as usize,
                parts_scratch,
            );
            if !r.is_watertight_sphere() {
                return Err(Error::Geometry(format!(
                    "LOD{k} part {i} ({}) is not a closed 2-manifold of sphere topology ({}                      boundary edges, {} non-manifold edges, {} inconsistent edges, {} degenerate                      triangles, Euler characteristic {}, volume {:.3e} m³, {} UVs out of range):                      check the sizes in shape.parts",
                    p.kind.name(),
                    r.boundary_edges,
                    r.non_manifold_edges,
                    r.inconsistent_edges,
                    r.degenerate_triangles,
                    r.euler_characteristic,
                    r.signed_volume,
                    r.uvs_out_of_range,
                )));
            }
        }
        let r = if lod.parts.is_empty() {
            check::check_mesh_with(lod, scratch)
        } else {
            check::check_sub_mesh_with(lod, 0, lod.skin_index_count(), scratch)
        };
        if !r.is_watertight_sphere() {
            return Err(Error::Geometry(format!(
                "LOD{k} is not a closed 2-manifold of sphere topology ({} boundary edges, {} \
                 non-manifold edges, {} inconsistent edges, {} degenerate triangles, {} \
                 components, Euler characteristic {}, {} UVs out of range); with \
                 mesh.edge_length {} m try mesh.metaball_radius >= {:.4} m (1.25 d) or a finer \
                 mesh.cell_size (now {} m)",
                r.boundary_edges,
                r.non_manifold_edges,
                r.inconsistent_edges,
                r.degenerate_triangles,
                r.components,
                r.euler_characteristic,
                r.uvs_out_of_range,
                spec.mesh.edge_length,
                1.25 * spec.mesh.edge_length,
                spec.mesh.cell_size,
            )));
        }
    }
    Ok(())
}

fn check_deformity(deformity: f32) -> Result<()> {
    if (0.0..=1.0).contains(&deformity) {
        Ok(())
    } else {
        Err(Error::argument(
            "deformity",
            format!("must be in [0, 1] (got {deformity})"),
        ))
    }
}

/// The metaball / marching-cubes / smoothing settings of a spec.
pub fn surface_settings(spec: &ShapeSpec) -> SurfaceSettings {
    SurfaceSettings {
        metaball_radius: spec.mesh.metaball_radius,
        cell_size: spec.mesh.cell_size,
        smoothing_iterations: spec.mesh.smoothing_iterations,
        smoothing: spec.mesh.smoothing,
    }
}

/// The sweep spacing for a spec: `d`, or `2d` when Catmull–Clark will halve the edges.
pub fn sweep_spacing(spec: &ShapeSpec) -> f32 {
    if spec.mesh.catmull_clark {
        2.0 * spec.mesh.edge_length
    } else {
        spec.mesh.edge_length
    }
}

/// Sweep and subdivide a sampled skeleton: mesh-a, every edge at most `d` long.
pub fn build_mesh_a(
    spec: &ShapeSpec,
    skel: &Skeleton,
    limits: &Limits,
    timings: &mut StageTimings,
) -> Result<SweepMesh> {
    let quads = timings.time("sweep", || sweep::sweep(skel, sweep_spacing(spec), limits))?;
    timings.time("subdivide", || {
        subdivide(
            &quads,
            spec.mesh.catmull_clark,
            spec.mesh.edge_length,
            limits,
        )
    })
}

/// Rings sampled along a tube's end for its [`smooth::Taper`]'s centre line.
const TAPER_RINGS: usize = 32;
/// Points a ring for the centre line.
const TAPER_RING_POINTS: usize = 12;

/// The pointed ends of `spec.tip_taper` (none without it): the body's tip end and every
/// branch's outer end, each with its tube's centre line over the tapered length and the
/// surface offset's margin behind it. An end tapers only over its free length: back from its
/// pole as far as no other tube's mesh-a comes within the taper's reach (its reach, its fade
/// of one surface offset, and that tube's own surface offset, beyond the tube), so the skin of a leg lying against the body, or of a
/// spur buried in it, is not pulled; an end free for less than half the taper's length (a
/// stub against the body, which would end in a nipple) is left round.
fn tip_tapers(
    spec: &ShapeSpec,
    skel: &Skeleton,
    tubes: &[Tube],
    mesh_a: &SweepMesh,
) -> Result<Vec<smooth::Taper>> {
    let Some(tt) = spec.tip_taper else {
        return Ok(Vec::new());
    };
    let offset = super::field::surface_offset(&surface_settings(spec));
    let length = tt.length_mm * 1e-3;
    let us: Vec<f32> = (0..TAPER_RING_POINTS)
        .map(|j| j as f32 / TAPER_RING_POINTS as f32)
        .collect();
    let mut ring = vec![Vec3::ZERO; TAPER_RING_POINTS];
    let mut tips = Vec::with_capacity(skel.branches.len());
    for (b, tube) in tubes.iter().enumerate() {
        let (pole, axis) = tube.end_pole(1);
        let m = tube.meridian_length().max(1e-6);
        let v0 = (1.0 - (length + 2.0 * offset) / m).max(0.0);
        let mut centre: Vec<(f32, Vec3, f32)> = (0..=TAPER_RINGS)
            .map(|i| {
                let v = v0 + (1.0 - v0) * i as f32 / TAPER_RINGS as f32;
                tube.ring_points(v, &us, &mut ring);
                let c = ring.iter().copied().sum::<Vec3>() / TAPER_RING_POINTS as f32;
                let r = ring.iter().map(|p| p.distance(c)).sum::<f32>() / TAPER_RING_POINTS as f32;
                ((c - pole).dot(axis), c, r)
            })
            .collect();
        centre.sort_by(|a, b| a.0.total_cmp(&b.0));
        centre.dedup_by(|a, b| a.0 <= b.0 + 1e-7);
        // The skin near an axial position is the offset of the tube within one surface offset
        // of it: each row's radius becomes the largest within that, so a blunt end's dome, wider
        // than the tube's cap at the same place, is within the pull's reach.
        let radii: Vec<f32> = centre
            .iter()
            .map(|&(t, _, _)| {
                centre
                    .iter()
                    .filter(|e| (e.0 - t).abs() <= offset)
                    .map(|e| e.2)
                    .fold(0.0, f32::max)
            })
            .collect();
        for (e, r) in centre.iter_mut().zip(radii) {
            e.2 = r;
        }
        let reach = 1.25 * offset;
        // Free length: the rings from the pole (and the skin's end past it) back, until another
        // chart's mesh-a vertex comes within the pull's reach of one.
        let chart = u16::try_from(b).unwrap_or(u16::MAX);
        // Only other charts' vertices near the end can matter: within the farthest a ring's
        // test reaches of the pole, and of the axis line (the rings' centres lie within `bend`
        // of it).
        let r_max = centre.iter().map(|e| e.2).fold(0.0, f32::max);
        let lateral = |p: Vec3| {
            let d = p - pole;
            (d - axis * d.dot(axis)).length()
        };
        let bend = centre.iter().map(|e| lateral(e.1)).fold(0.0, f32::max);
        let side = r_max + reach + 2.0 * offset + bend;
        let near = (length + 2.0 * offset) + side;
        let others: Vec<Vec3> = mesh_a
            .positions
            .iter()
            .zip(&mesh_a.sweep)
            .filter(|(p, w)| {
                w.chart != chart && p.distance_squared(pole) < near * near && lateral(**p) < side
            })
            .map(|(p, _)| *p)
            .collect();
        let clear = |c: Vec3, r: f32| {
            let d = r + reach + 2.0 * offset;
            let d2 = d * d;
            !others.iter().any(|p| p.distance_squared(c) < d2)
        };
        if !clear(pole + axis * (2.0 * offset), 0.0) {
            continue;
        }
        let free = centre
            .iter()
            .rev()
            .take_while(|&&(_, c, r)| clear(c, r))
            .last()
            .map_or(0.0, |e| -e.0);
        let length = length.min(free + offset);
        if length < 0.5 * tt.length_mm * 1e-3 {
            continue;
        }
        tips.push(smooth::Taper {
            pole,
            axis,
            centre,
            length,
            end_scale: tt.end_scale,
            reach,
            fade: offset,
        });
    }
    Ok(tips)
}

/// The surface deviation of a skin (mesh-b, no parts) from the base skin of `spec` (see the
/// module doc).
pub fn measure_skin(spec: &ShapeSpec, skin: &crate::Mesh) -> Result<SurfaceDeviation> {
    let base = base_reference(spec)?;
    deviation::surface_deviation(&base, &skin.positions, &skin.indices)
}

/// Most base shapes kept by [`base_shape`].
const BASE_CACHE: usize = 32;

/// What every variant of a shape spec measures itself against, built once per distinct spec:
/// the base skin (nominal skeleton through the surface stages, UVs in the default layout), the
/// species' atlas layout measured on it, and (on first request) the skin prepared as a deviation
/// reference.
struct BaseShape {
    spec: ShapeSpec,
    skin: crate::Mesh,
    layout: atlas::Layout,
    reference: OnceLock<Arc<Reference>>,
}

/// The [`BaseShape`] of `spec` from a small process-wide cache (keyed by the spec itself,
/// compared field by field, so two specs share an entry only when they are equal; a spec that
/// is not equal to itself, with a NaN, is rebuilt each time). The result does not depend on the
/// cache.
fn base_shape(spec: &ShapeSpec) -> Result<Arc<BaseShape>> {
    static CACHE: Mutex<Vec<Arc<BaseShape>>> = Mutex::new(Vec::new());
    if let Ok(cache) = CACHE.lock() {
        if let Some(b) = cache.iter().find(|b| b.spec == *spec) {
            return Ok(Arc::clone(b));
        }
    }
    let limits = Limits::default();
    let mut timings = StageTimings::default();
    let skel = sample::nominal_skeleton(spec)?;
    let mesh_a = build_mesh_a(spec, &skel, &limits, &mut timings)?;
    let skin = surface::build_surface(&mesh_a, &surface_settings(spec), &limits, &mut timings)?;
    let layout = measure_layout(&skin, &skel);
    let base = Arc::new(BaseShape {
        spec: spec.clone(),
        skin,
        layout,
        reference: OnceLock::new(),
    });
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() >= BASE_CACHE {
            cache.remove(0);
        }
        cache.push(Arc::clone(&base));
    }
    Ok(base)
}

/// The base skin of `spec` (nominal skeleton through the surface stages) prepared as a
/// deviation reference. Built once per distinct shape spec and kept in a small process-wide
/// cache with the spec's [`atlas_layout`] (one base skin serves both); the result does not
/// depend on the cache.
pub fn base_reference(spec: &ShapeSpec) -> Result<Arc<Reference>> {
    let base = base_shape(spec)?;
    if let Some(r) = base.reference.get() {
        return Ok(Arc::clone(r));
    }
    let r = Arc::new(Reference::new(&base.skin.positions, &base.skin.indices)?);
    // Another thread may have set it meanwhile: both are built from the same skin.
    Ok(Arc::clone(base.reference.get_or_init(|| r)))
}

/// The body tube's points on the fixed deviation grid.
fn deviation_grid(tube: &Tube) -> Vec<Vec3> {
    let us: Vec<f32> = (0..DEVIATION_GRID_U)
        .map(|i| i as f32 / DEVIATION_GRID_U as f32)
        .collect();
    let mut pts = vec![Vec3::ZERO; DEVIATION_GRID_U * DEVIATION_GRID_V];
    for (j, row) in pts.chunks_exact_mut(DEVIATION_GRID_U).enumerate() {
        let v = (j as f32 + 1.0) / (DEVIATION_GRID_V as f32 + 1.0);
        tube.ring_points(v, &us, row);
    }
    pts
}

/// The skeleton-level deviation of a sampled skeleton from the species' base shape: the RMS of
/// the distances between the body tubes' points on a fixed sweep grid over the base's largest
/// extent (size changes included; spawned branches and the surface stages not seen).
pub fn deviation(spec: &ShapeSpec, skel: &Skeleton) -> Result<f32> {
    let base = sample::nominal_skeleton(spec)?;
    let a = deviation_grid(&Tube::new(&base, 0)?);
    let b = deviation_grid(&Tube::new(skel, 0)?);
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for p in &a {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let size = (hi - lo).max_element().max(1e-9);
    let sq: f64 = a
        .iter()
        .zip(&b)
        .map(|(p, q)| f64::from(p.distance_squared(*q)))
        .sum();
    Ok(((sq / a.len() as f64).sqrt() / f64::from(size)) as f32)
}

/// Generates many variants of one species on `threads` worker threads; `items` are
/// `(seed, deformity)` pairs and the results come back in input order, byte-identical to calling
/// [`generate`] on each in turn. `progress(done, total)` is called after each item (from a worker
/// thread); returning `false` cancels the batch with [`Error::Cancelled`] (even after the last
/// item). When items fail, the error of the first failing item in input order is returned.
pub fn generate_batch(
    species: &Species,
    items: &[(u64, f32)],
    threads: usize,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<Vec<Variant>> {
    generate_batch_with_limits(species, items, threads, &Limits::default(), progress)
}

/// [`generate_batch`] under the caller's `limits` (see [`generate_with_limits`]).
pub fn generate_batch_with_limits(
    species: &Species,
    items: &[(u64, f32)],
    threads: usize,
    limits: &Limits,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
) -> Result<Vec<Variant>> {
    let hash = species.content_hash();
    let generate = |seed, deformity, scratch: &mut Scratch| {
        let timings = &mut StageTimings::default();
        generate_impl(
            species,
            seed,
            deformity,
            limits,
            timings,
            true,
            Some(&hash),
            scratch,
        )
    };
    run_batch(items, threads, progress, &mut Scratch::default(), &generate)
}

/// A species with its content hash ([`Species::content_hash`]), made only by hashing it, so that
/// the hash a batch writes into every variant's identity is that species' own: a caller that
/// keeps one (the C ABI keeps one per preset handle: a spawn makes its items two at a time, and
/// the hash is about 0.9 M instructions) cannot hand a batch a wrong one.
#[derive(Debug, Clone)]
pub struct HashedSpecies {
    species: Arc<Species>,
    hash: String,
}

impl HashedSpecies {
    /// Hashes `species` (serialises it canonically and takes its SHA-256).
    pub fn new(species: Arc<Species>) -> Self {
        let hash = species.content_hash();
        Self { species, hash }
    }

    /// The species.
    pub fn species(&self) -> &Arc<Species> {
        &self.species
    }

    /// Its content hash, 64 lowercase hex digits.
    pub fn hash(&self) -> &str {
        &self.hash
    }
}

/// [`generate_batch_with_limits`] of [`generate_unmeasured`] variants of `species` (its hash
/// goes into every variant): the same LODs, the deviation figures NaN (measure them with
/// [`measure`] where needed). The calling thread works in `scratch` (keep one per thread across
/// calls: see [`Scratch`]); every other worker in a scratch of its own for the batch.
pub fn generate_batch_unmeasured(
    species: &HashedSpecies,
    items: &[(u64, f32)],
    threads: usize,
    limits: &Limits,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
    scratch: &mut Scratch,
) -> Result<Vec<Variant>> {
    let (hash, species) = (species.hash(), &**species.species());
    let generate = |seed, deformity, scratch: &mut Scratch| {
        let timings = &mut StageTimings::default();
        generate_impl(
            species,
            seed,
            deformity,
            limits,
            timings,
            false,
            Some(hash),
            scratch,
        )
    };
    run_batch(items, threads, progress, scratch, &generate)
}

/// The batch scheduler of [`generate_batch_with_limits`]: `generate` for every item on
/// `threads` workers, results in input order; the calling thread's worker in `scratch`, each
/// other worker in one of its own, kept over its items.
fn run_batch(
    items: &[(u64, f32)],
    threads: usize,
    progress: &(dyn Fn(usize, usize) -> bool + Sync),
    scratch: &mut Scratch,
    generate: &(dyn Fn(u64, f32, &mut Scratch) -> Result<Variant> + Sync),
) -> Result<Vec<Variant>> {
    if threads == 0 {
        return Err(Error::argument("threads", "must be at least 1"));
    }
    for &(_, d) in items {
        check_deformity(d)?;
    }
    let total = items.len();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let cancelled = AtomicBool::new(false);
    let caller_cancelled = AtomicBool::new(false);
    let results: Mutex<Vec<Option<Result<Variant>>>> = Mutex::new(vec![None; total]);
    let worker = |scratch: &mut Scratch| {
        loop {
            if cancelled.load(Ordering::SeqCst) {
                return;
            }
            let i = next.fetch_add(1, Ordering::SeqCst);
            if i >= total {
                return;
            }
            let (seed, deformity) = items[i];
            let r = generate(seed, deformity, scratch);
            let failed = r.is_err();
            if let Ok(mut slots) = results.lock() {
                slots[i] = Some(r);
            }
            let n = done.fetch_add(1, Ordering::SeqCst) + 1;
            if failed {
                cancelled.store(true, Ordering::SeqCst);
            } else if !progress(n, total) {
                caller_cancelled.store(true, Ordering::SeqCst);
                cancelled.store(true, Ordering::SeqCst);
            }
        }
    };
    let workers = threads.min(total.max(1));
    std::thread::scope(|s| {
        for _ in 1..workers {
            s.spawn(|| worker(&mut Scratch::default()));
        }
        worker(scratch);
    });
    // A worker that panicked has made `scope` panic already, and none panics while holding the
    // lock, so the slots are never poisoned.
    let slots = results
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if caller_cancelled.load(Ordering::SeqCst) {
        return Err(Error::Cancelled);
    }
    // Items are taken in input order and each is finished before its worker looks at
    // `cancelled`, so every item before the first failure has a result and empty slots come only
    // after it: the first error met here is the first in input order.
    let out = slots.into_iter().flatten().collect::<Result<Vec<_>>>()?;
    debug_assert_eq!(out.len(), total, "every item has a result when none failed");
    Ok(out)
}

/// The species' atlas layout ([`atlas::Layout::for_body`]) from its base shape (every variation
/// neutral, no spawned nodes), with as many branch slots as a variant can have branches
/// ([`branch_bound`], [`atlas::Layout::with_branches`]): the same for every variant, so one
/// ageing texture fits them all.
///
/// The proportions are measured on the base skin (mesh-b) with its UVs in the default layout:
/// the area-weighted median of `ln(|∂p/∂u| / |∂p/∂v|)` over the body chart's triangles says how
/// much wider than tall the rectangle must be for that median to be 0 (as many millimetres per
/// texel around as along). Built once per distinct shape spec, on the same cached base skin as
/// [`base_reference`]; the result does not depend on the cache.
pub fn atlas_layout(species: &Species) -> Result<atlas::Layout> {
    let bound = branch_bound(species);
    let (aspect, girth) = if bound == 0 {
        (1.0, f32::INFINITY)
    } else {
        branch_proportions(species)?
    };
    Ok(base_shape(&species.shape)?
        .layout
        .clone()
        .with_branches(bound, aspect, girth))
}

/// The species' nominal branch's proportions, what [`atlas::Layout::with_branches`] sizes its
/// slots by: how many times as long as round it shows, and its girth as a share of the body's
/// (each tube's median circumference over the body's, [`Tube::chart_proportions`]), both the
/// geometric mean over its branches (the preset's side branches, the nominal spawned branch,
/// [`sample::nominal_spawned_skeleton`], and each malformation that adds branches made alone
/// at the middle of its intervals on the base shape; `(1, ∞)` where none can be measured).
/// The aspect is [`atlas::LUMP_ASPECT`] where every branch is a lump ([`branches_are_lumps`]);
/// else the geometric mean of what shows of each out of its parent (from where it comes out,
/// `visible_from`) along over around: the
/// share of the sweep's `v` that shows times the area-weighted median of `|∂S/∂v| / |∂S/∂u|`
/// over the rows that show (as a slot's skin is measured). Measured once
/// per distinct shape and malformation spec (a small process-wide cache).
pub fn branch_proportions(species: &Species) -> Result<(f32, f32)> {
    type Entry = (super::ShapeSpec, malform::MalformationSpec, (f32, f32));
    static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());
    if let Ok(cache) = CACHE.lock()
        && let Some(e) = cache
            .iter()
            .find(|e| e.0 == species.shape && e.1 == species.malformations)
    {
        return Ok(e.2);
    }
    let mut skels: Vec<(Skeleton, usize)> = Vec::new();
    let base = sample::nominal_skeleton(&species.shape)?;
    let first = base.branches.len();
    if first > 1 {
        skels.push((base, 1));
    }
    if let Some(s) = sample::nominal_spawned_skeleton(&species.shape)? {
        skels.push((s, first));
    }
    let mid = |i: &super::spec::Interval| {
        let m = 0.5 * (i.min + i.max);
        super::spec::Interval { min: m, max: m }
    };
    for k in &species.malformations.kinds {
        if k.kind != malform::MalformationKind::Branch
            && k.kind != malform::MalformationKind::Growth
        {
            continue;
        }
        let mut one = k.clone();
        one.required = true;
        for i in [
            &mut one.strength,
            &mut one.at,
            &mut one.size,
            &mut one.angle_deg,
            &mut one.polar_deg,
            &mut one.azimuth_deg,
            &mut one.count,
        ] {
            *i = mid(i);
        }
        let spec = malform::MalformationSpec {
            count: super::spec::Interval { min: 1.0, max: 1.0 },
            onset: super::spec::Interval { min: 0.0, max: 0.0 },
            kinds: vec![one],
        };
        let (shape, _) = malform::apply(&species.shape, &spec, 0, 1.0);
        skels.push((sample::nominal_skeleton(&shape)?, first));
    }
    let mut logs: Vec<f64> = Vec::new();
    let mut girths: Vec<f64> = Vec::new();
    for (skel, from) in &skels {
        let tubes = sweep::tubes(skel)?;
        let body = tubes[0].chart_proportions().0;
        for b in *from..tubes.len() {
            let Some(p) = parent_branch(&skel.branches, b) else {
                continue;
            };
            let from = visible_from(&tubes[b], &tubes[p]);
            if from >= 1.0 {
                continue;
            }
            let girth = f64::from(tubes[b].chart_proportions().0 / body);
            if girth.is_finite() && girth > 0.0 {
                girths.push(libm::log(girth));
            }
            // As the skin's slot is measured (`caps::place_branch_slots`): the area-weighted
            // median of mm along over mm around per unit of the sweep's `v` and `u`, over the
            // rows that show.
            let g = METRIC_GRID;
            let mut cells: Vec<(f64, f64)> = derivative_grid(&tubes[b])
                .iter()
                .enumerate()
                .filter(|&(k, c)| (k / g) as f32 + 0.5 >= from * g as f32 && c.0 > 0.0 && c.1 > 0.0)
                .map(|(_, c)| (libm::log(f64::from(c.1 / c.0)), f64::from(c.0 * c.1)))
                .collect();
            if cells.is_empty() {
                continue;
            }
            let ratio = super::uv_stats::weighted_quantile(&mut cells, 0.5);
            let a = f64::from(1.0 - from) * libm::exp(ratio);
            if a.is_finite() && a > 0.0 {
                logs.push(libm::log(a));
            }
        }
    }
    let mean = |l: &[f64], none: f32| {
        if l.is_empty() {
            none
        } else {
            libm::exp(l.iter().sum::<f64>() / l.len() as f64) as f32
        }
    };
    let aspect = if branches_are_lumps(species) {
        atlas::LUMP_ASPECT
    } else {
        mean(&logs, 1.0)
    };
    let girth = mean(&girths, f32::INFINITY);
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() >= BASE_CACHE {
            cache.remove(0);
        }
        cache.push((
            species.shape.clone(),
            species.malformations.clone(),
            (aspect, girth),
        ));
    }
    Ok((aspect, girth))
}

/// Whether every spawned branch a variant of `species` can have is a lump (a growth
/// malformation), none a tube (a preset side branch, a spawn, a leg): what
/// [`atlas::Layout::with_branches`] sizes its slots by.
pub fn branches_are_lumps(species: &Species) -> bool {
    let nodes = &species.shape.nodes;
    let mut seen = vec![false; nodes.len()];
    for n in nodes {
        if let Some(p) = n.parent.filter(|&p| p < nodes.len()) {
            if seen[p] {
                return false;
            }
            seen[p] = true;
        }
    }
    !nodes.iter().any(|n| n.spawn.probability > 0.0)
        && !species
            .malformations
            .kinds
            .iter()
            .any(|k| k.kind == malform::MalformationKind::Branch)
}

/// The most spawned branches (charts of their own in the atlas's branch strip) a variant of
/// `species` can have at any seed and deformity: the preset's own side branches (a node that is
/// not its parent's first child); per node that can spawn, one a spawn down to
/// [`Limits::DEFAULT_MAX_SPAWN_DEPTH`] (every spawned node starts a branch, and its child inherits
/// the chance); and the malformations that add nodes (`shape::malform`: a growth one branch, legs
/// `count` rounded up to its bound, each at most 8), the required kinds with the rest of as many
/// as an item picks, the largest first. A growth merged into its parent's charts
/// (`shape::uv`'s lumps) still counts. A caller's larger `max_spawn_depth` can give an item more
/// branches than this; they share slots ([`atlas::Layout::slot_from_default`]).
pub fn branch_bound(species: &Species) -> usize {
    let nodes = &species.shape.nodes;
    let mut seen = vec![false; nodes.len()];
    let mut side = 0usize;
    for n in nodes {
        if let Some(p) = n.parent.filter(|&p| p < nodes.len()) {
            if seen[p] {
                side += 1;
            }
            seen[p] = true;
        }
    }
    let spawning = nodes.iter().filter(|n| n.spawn.probability > 0.0).count();
    let spawned = spawning * Limits::DEFAULT_MAX_SPAWN_DEPTH;
    let m = &species.malformations;
    let adds = |k: &malform::KindSpec| match k.kind {
        malform::MalformationKind::Growth => 1usize,
        malform::MalformationKind::Branch => {
            libm::roundf(k.count.max.max(k.count.min)).clamp(1.0, 8.0) as usize
        }
        _ => 0,
    };
    let required: Vec<usize> = m.kinds.iter().filter(|k| k.required).map(adds).collect();
    let picks = (libm::roundf(m.count.max.max(m.count.min)).max(0.0) as usize)
        .max(required.len())
        .min(m.kinds.len());
    let mut rest: Vec<usize> = m.kinds.iter().filter(|k| !k.required).map(adds).collect();
    rest.sort_unstable_by(|a, b| b.cmp(a));
    let malformed: usize =
        required.iter().sum::<usize>() + rest.iter().take(picks - required.len()).sum::<usize>();
    side + spawned + malformed
}

/// [`atlas_layout`] measured on a base skin (default-layout UVs) and its skeleton: the band and
/// caps of [`atlas::Layout::for_profile`] from the skin's profile ([`super::caps`]), or, where
/// that gives none, one body rectangle with the skin's proportions.
fn measure_layout(skin: &crate::Mesh, skel: &Skeleton) -> atlas::Layout {
    if let Some(l) = super::caps::measure_profile(skin).and_then(|p| atlas::Layout::for_profile(&p))
    {
        return l;
    }
    let from = atlas::Layout::default().body;
    let ratio = super::uv_stats::stretch_ratio(skin, &skin.indices, &from).unwrap_or_else(|| {
        let (around, along) = Tube::new(skel, 0).map_or((1.0, 1.0), |t| t.chart_proportions());
        f64::from(around / along * (from.v1 - from.v0) / (from.u1 - from.u0))
    });
    // In the default rectangle, mm per atlas unit around over along is `ratio`: the body's
    // circumference over its meridian length is `ratio × width / height` of that rectangle.
    atlas::Layout::for_body(
        (ratio * f64::from(from.u1 - from.u0)) as f32,
        from.v1 - from.v0,
    )
}

/// Coarse grid per chart on which the tube's derivatives are sampled.
const METRIC_GRID: usize = 48;

/// Physical texel sizes of a `size × size` atlas texture on the species' base shape (deformity 0,
/// no spawned nodes), so ageing spreads at the same speed in mm per day wherever UVs stretch.
///
/// Chart 0 is the base body; branch slot `i` is the base's `i`-th preset branch if it has one,
/// else a nominal spawned branch (mid radius, weight and angle at the first node that can spawn),
/// else the body's median. Texels outside every chart get the body's median. Values are at least
/// 0.001 mm (the poles' `u` step would be 0).
pub fn surface_metric(species: &Species, size: u32) -> Result<SurfaceMetric> {
    surface_metric_with_limits(species, size, &Limits::default())
}

/// [`surface_metric`] with `size` bounded by the caller's `limits.max_texture_size`.
pub fn surface_metric_with_limits(
    species: &Species,
    size: u32,
    limits: &Limits,
) -> Result<SurfaceMetric> {
    let shape = &species.shape;
    if size == 0 || size > limits.max_texture_size {
        return Err(Error::argument(
            "size",
            format!(
                "must be in [1, {}] texels (got {size})",
                limits.max_texture_size
            ),
        ));
    }
    let base = sample::nominal_skeleton(shape)?;
    let mut tubes: Vec<Tube> = sweep::tubes(&base)?;
    // Per tube, its parent's (the body has none).
    let mut parents: Vec<Option<usize>> = (0..tubes.len())
        .map(|b| parent_branch(&base.branches, b))
        .collect();
    let layout = atlas_layout(species)?;
    if let Some(spawned) = sample::nominal_spawned_skeleton(shape)? {
        if let Some(b) = spawned.branches.len().checked_sub(1) {
            tubes.push(Tube::new(&spawned, b)?);
            parents.push(parent_branch(&spawned.branches, b));
        }
    }
    // Metres per unit of chart-local u and v, on a coarse grid per tube.
    let grids: Vec<Vec<(f32, f32)>> = tubes.iter().map(derivative_grid).collect();
    let body = &grids[0];
    let mut sorted: Vec<f32> = body.iter().map(|g| 0.5 * (g.0 + g.1)).collect();
    sorted.sort_by(f32::total_cmp);
    let median = sorted[sorted.len() / 2];

    let n = size as usize * size as usize;
    let mut mm_u = vec![0.0f32; n];
    let mut mm_v = vec![0.0f32; n];
    let texel = 1.0 / size as f32;
    let heights = meridian_heights(body);
    // Every slot of the species has one size ([`atlas::Layout::chart_rect`]), so one placing a
    // tube.
    let slot = layout.chart_rect(1);
    // The body's density only where a branch needs it (most species have none).
    let body_density = if tubes.len() > 1 {
        body_density(&layout, size, body)
    } else {
        f64::INFINITY
    };
    let places: Vec<SlotPlace> = (0..tubes.len())
        .map(|t| match parents[t] {
            Some(p) => {
                let from = visible_from(&tubes[t], &tubes[p]);
                slot_place(&grids[t], &slot, from, body_density)
            }
            None => SlotPlace::WHOLE,
        })
        .collect();
    let mut positions = vec![[0.0f32; 3]; if layout.caps.is_some() { n } else { 0 }];
    for y in 0..size as usize {
        for x in 0..size as usize {
            let uv = [(x as f32 + 0.5) * texel, (y as f32 + 0.5) * texel];
            let k = y * size as usize + x;
            let Some(chart) = layout
                .chart_at(uv)
                .filter(|&c| c <= atlas::BRANCH_SLOTS || atlas::CAP_CHARTS.contains(&c))
            else {
                // Outside every chart, or in a part region (parts do not age).
                mm_u[k] = median * texel * 1e3;
                mm_v[k] = median * texel * 1e3;
                continue;
            };
            let rect = layout.chart_rect(chart);
            if layout.caps.is_some() && (chart == 0 || atlas::CAP_CHARTS.contains(&chart)) {
                let (du, dv) = body_steps(&layout, chart, uv, texel, body);
                mm_u[k] = (du * 1e3).max(1e-3);
                mm_v[k] = (dv * 1e3).max(1e-3);
                positions[k] = body_position(&heights, body, uv_of(&layout, chart, uv));
                continue;
            }
            // Slot `c` shows branch `c` when there is one, else the last known branch.
            let tube = match usize::from(chart) {
                0 => Some(0),
                c if c < grids.len() => Some(c),
                _ if grids.len() > 1 => Some(grids.len() - 1),
                _ => None,
            };
            let Some(tube) = tube else {
                mm_u[k] = median * texel * 1e3;
                mm_v[k] = median * texel * 1e3;
                continue;
            };
            let grid = &grids[tube];
            let local = rect.to_local(uv);
            // A branch takes its slot's height as the skin's do ([`SlotPlace`]).
            let place = if chart == 0 {
                SlotPlace::WHOLE
            } else {
                places[tube]
            };
            let scale = place.scale;
            let (du, dv) = bilinear(grid, local[0], place.v_at(local[1]));
            // One texel step in the atlas is `texel / chart width` in chart-local units.
            mm_u[k] = (du * texel / (rect.u1 - rect.u0) * 1e3).max(1e-3);
            mm_v[k] = (dv * texel / ((rect.v1 - rect.v0) * scale) * 1e3).max(1e-3);
        }
    }
    Ok(SurfaceMetric {
        size,
        layout,
        mm_per_texel_u: mm_u,
        mm_per_texel_v: mm_v,
        body_positions: (!positions.is_empty()).then_some(positions),
    })
}

/// The body point `(u, v)` of atlas point `uv` on body chart `chart`.
fn uv_of(layout: &atlas::Layout, chart: u16, uv: [f32; 2]) -> (f32, f32) {
    layout
        .atlas_to_body(chart, uv)
        .map_or((0.0, 0.0), |(u, v, _)| (u, v))
}

/// Metres of surface per texel step along the atlas's `x` and `y` at `uv` on body chart `chart`
/// of a layout with caps: the layout's map differentiated over the texel (central differences
/// of `(u, v)`, `u` unwrapped), times the tube's `|∂S/∂u|` and `|∂S/∂v|` there (the two taken
/// as orthogonal, as the sweep's frames make them).
fn body_steps(
    layout: &atlas::Layout,
    chart: u16,
    uv: [f32; 2],
    texel: f32,
    grid: &[(f32, f32)],
) -> (f32, f32) {
    let (u, v) = uv_of(layout, chart, uv);
    let (gu, gv) = bilinear(grid, u, v);
    let h = 0.5 * texel;
    let step = |d: [f32; 2]| -> f32 {
        let a = uv_of(layout, chart, [uv[0] - d[0], uv[1] - d[1]]);
        let b = uv_of(layout, chart, [uv[0] + d[0], uv[1] + d[1]]);
        let mut du = b.0 - a.0;
        du -= du.round();
        let dv = b.1 - a.1;
        let (a, b) = (gu * du, gv * dv);
        (a * a + b * b).sqrt()
    };
    (step([h, 0.0]), step([0.0, h]))
}

/// Per column of the derivative grid, the meridian length in metres from the root pole to each
/// row boundary (`METRIC_GRID + 1` values a column): what [`body_position`] interpolates.
fn meridian_heights(grid: &[(f32, f32)]) -> Vec<f32> {
    let g = METRIC_GRID;
    let mut out = vec![0.0f32; g * (g + 1)];
    for x in 0..g {
        let mut z = 0.0f32;
        for y in 0..g {
            z += grid[y * g + x].1 / g as f32;
            out[x * (g + 1) + y + 1] = z;
        }
    }
    out
}

/// A body point's place in mm on the surface of revolution recovered from the tube: radius
/// `|∂S/∂u| / 2π` and height the meridian length from the root pole, both interpolated
/// bilinearly and wrapping around `u` (no step along the `u ≡ 0` meridian), at angle `2π u`.
fn body_position(heights: &[f32], grid: &[(f32, f32)], (u, v): (f32, f32)) -> [f32; 3] {
    let g = METRIC_GRID;
    // Both linear between the two nearest columns, wrapping around `u`; the radius between the
    // two nearest cell rows, the height along its column's row boundaries.
    let fx = u.rem_euclid(1.0) * g as f32 - 0.5;
    let x0 = fx.floor();
    let tx = fx - x0;
    let col = |x: i64| x.rem_euclid(g as i64) as usize;
    let (c0, c1) = (col(x0 as i64), col(x0 as i64 + 1));
    let gy = (v.clamp(0.0, 1.0) * g as f32 - 0.5).clamp(0.0, (g - 1) as f32);
    let (r0, r1) = (gy.floor() as usize, (gy.floor() as usize + 1).min(g - 1));
    let ry = gy - r0 as f32;
    let girth = |c: usize| grid[r0 * g + c].0 + (grid[r1 * g + c].0 - grid[r0 * g + c].0) * ry;
    let r = (girth(c0) * (1.0 - tx) + girth(c1) * tx) / std::f32::consts::TAU;
    let fy = v.clamp(0.0, 1.0) * g as f32;
    let y0 = (fy.floor() as usize).min(g - 1);
    let ty = fy - y0 as f32;
    let h = |c: usize| {
        let a = heights[c * (g + 1) + y0];
        a + (heights[c * (g + 1) + y0 + 1] - a) * ty
    };
    let z = h(c0) * (1.0 - tx) + h(c1) * tx;
    let (s, c) = libm::sincosf(std::f32::consts::TAU * u);
    [r * c * 1e3, r * s * 1e3, z * 1e3]
}

/// `(|∂S/∂u|, |∂S/∂v|)` in metres per unit on a `METRIC_GRID²` grid of cell centres (central
/// differences, one ring evaluation per row).
fn derivative_grid(tube: &Tube) -> Vec<(f32, f32)> {
    let g = METRIC_GRID;
    let h = 0.5 / g as f32;
    let us: Vec<f32> = (0..g).map(|i| (i as f32 + 0.5) / g as f32).collect();
    let us_lo: Vec<f32> = us.iter().map(|u| u - h).collect();
    let us_hi: Vec<f32> = us.iter().map(|u| u + h).collect();
    let (mut lo, mut hi) = (vec![Vec3::ZERO; g], vec![Vec3::ZERO; g]);
    let (mut below, mut above) = (vec![Vec3::ZERO; g], vec![Vec3::ZERO; g]);
    let mut out = Vec::with_capacity(g * g);
    for j in 0..g {
        let v = (j as f32 + 0.5) / g as f32;
        tube.ring_points(v, &us_lo, &mut lo);
        tube.ring_points(v, &us_hi, &mut hi);
        tube.ring_points(v - h, &us, &mut below);
        tube.ring_points(v + h, &us, &mut above);
        for i in 0..g {
            let du = hi[i].distance(lo[i]) / (2.0 * h);
            let dv = above[i].distance(below[i]) / (2.0 * h);
            out.push((du, dv));
        }
    }
    out
}

/// Where a branch's sweep `v` lies in its slot, in slot-local `v` (`0` the slot's bottom, `1`
/// its top): `v` is `from` at `base`, and runs at `scale` slot heights per unit.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SlotPlace {
    /// The sweep `v` where the branch comes out of its parent.
    from: f32,
    /// The slot-local `v` at which `from` lies.
    base: f32,
    /// Slot heights per unit of the sweep's `v`.
    scale: f32,
}

impl SlotPlace {
    /// The whole tube over the whole height (the body's rectangle without caps).
    const WHOLE: SlotPlace = SlotPlace {
        from: 0.0,
        base: 0.0,
        scale: 1.0,
    };

    /// The sweep `v` at slot-local `v` `local`.
    fn v_at(&self, local: f32) -> f32 {
        self.from + (local - self.base) / self.scale
    }
}

/// The body charts' area-weighted median texel density, in atlas units² per m² (as the skin's
/// is measured, `caps::place_branch_slots`), from the body's derivative grid: the body's texel
/// sizes at a `size²` texture over its charts' texels.
fn body_density(layout: &atlas::Layout, size: u32, body: &[(f32, f32)]) -> f64 {
    let texel = 1.0 / size as f32;
    let mut pairs: Vec<(f64, f64)> = Vec::new();
    // About 64 texels of each axis are enough for a median.
    let step = (size as usize / 64).max(1);
    for y in (0..size as usize).step_by(step) {
        for x in (0..size as usize).step_by(step) {
            let uv = [(x as f32 + 0.5) * texel, (y as f32 + 0.5) * texel];
            let Some(chart) = layout
                .chart_at(uv)
                .filter(|&c| c == 0 || atlas::CAP_CHARTS.contains(&c))
            else {
                continue;
            };
            let area = if layout.caps.is_some() {
                let (du, dv) = body_steps(layout, chart, uv, texel, body);
                f64::from(du) * f64::from(dv)
            } else {
                let rect = layout.chart_rect(0);
                let local = rect.to_local(uv);
                let (du, dv) = bilinear(body, local[0], local[1]);
                f64::from(du * texel / (rect.u1 - rect.u0))
                    * f64::from(dv * texel / (rect.v1 - rect.v0))
            };
            if area > 0.0 && area.is_finite() {
                pairs.push((f64::from(texel * texel) / area, area));
            }
        }
    }
    if pairs.is_empty() {
        return f64::INFINITY;
    }
    super::uv_stats::weighted_quantile(&mut pairs, 0.5)
}

/// The sweep `v` at which branch tube `tube` comes out of its parent tube `parent`: the least
/// `v` (to 1/128) at which a point of its ring lies outside the parent's surface
/// (beyond the nearest of the parent's sample points along that point's outward direction
/// from its ring's centre), where the skin's lowest `v` in the slot lies (the transfer gives
/// a point the branch's coordinates once the branch's tube is the nearer). 0 if the ring starts
/// outside, 1 if it never leaves.
fn visible_from(tube: &Tube, parent: &Tube) -> f32 {
    const RING: usize = 16;
    let g = METRIC_GRID;
    let us: Vec<f32> = (0..g).map(|i| (i as f32 + 0.5) / g as f32).collect();
    // The parent's points with their outward directions (from each ring's centre).
    let mut samples: Vec<(Vec3, Vec3)> = Vec::with_capacity(g * g);
    let mut ring = vec![Vec3::ZERO; g];
    for j in 0..g {
        parent.ring_points((j as f32 + 0.5) / g as f32, &us, &mut ring);
        let centre = ring.iter().copied().sum::<Vec3>() / g as f32;
        samples.extend(ring.iter().map(|&p| (p, (p - centre).normalize_or_zero())));
    }
    let ring_us: Vec<f32> = (0..RING).map(|i| (i as f32 + 0.5) / RING as f32).collect();
    let mut out = vec![Vec3::ZERO; RING];
    let mut outside = |v: f32| {
        tube.ring_points(v, &ring_us, &mut out);
        out.iter().any(|&x| {
            samples
                .iter()
                .min_by(|a, b| a.0.distance_squared(x).total_cmp(&b.0.distance_squared(x)))
                .is_some_and(|(s, n)| (x - *s).dot(*n) > 0.0)
        })
    };
    // The first of 32 steps outside, then two halvings of the step before it (a ring a quarter
    // step apart lies within a few tenths of a millimetre of the next on a 50 mm fork).
    const STEPS: usize = 32;
    let Some(k) = (0..=STEPS).find(|&k| outside(k as f32 / STEPS as f32)) else {
        return 1.0;
    };
    if k == 0 {
        return 0.0;
    }
    let (mut lo, mut hi) = ((k - 1) as f32 / STEPS as f32, k as f32 / STEPS as f32);
    for _ in 0..2 {
        let mid = 0.5 * (lo + hi);
        if outside(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The branch (other than `b`) whose chain holds the node branch `b` starts at: its parent.
fn parent_branch(branches: &[Vec<usize>], b: usize) -> Option<usize> {
    let first = *branches.get(b)?.first()?;
    (b > 0).then(|| {
        branches
            .iter()
            .position(|c| c.contains(&first))
            .filter(|&p| p != b)
            .unwrap_or(0)
    })
}

/// The nominal branch's place in a slot of `rect`'s size, by the skin's rule
/// (`caps::place_branch_slots`): what shows of it (sweep `v` from `from`, where it comes out
/// of its parent, to 1) runs from `from`'s place in the slot (the uv stage writes `v` over the
/// whole height) at [`atlas::slot_scale`]'s scale, from the median over the grid's shown rows
/// (weighted by area, `|∂S/∂u| · |∂S/∂v|`) of its mm per atlas unit around over along, at most
/// what fits the slot's height and keeps its median texel density within
/// [`super::caps::BRANCH_DENSITY_MAX`] of the body's (`body_density`); lower in the slot only as far as it
/// needs to stay in it.
fn slot_place(
    grid: &[(f32, f32)],
    rect: &atlas::ChartRect,
    from: f32,
    body_density: f64,
) -> SlotPlace {
    let g = METRIC_GRID;
    let (w, h) = (f64::from(rect.u1 - rect.u0), f64::from(rect.v1 - rect.v0));
    let shown = |k: usize| (k / g) as f32 + 0.5 >= from * g as f32;
    let cells = || {
        grid.iter()
            .enumerate()
            .filter(|&(k, c)| shown(k) && c.0 > 0.0 && c.1 > 0.0)
            .map(|(_, c)| (f64::from(c.0), f64::from(c.1)))
    };
    let mut logs: Vec<(f64, f64)> = cells()
        .map(|(du, dv)| (libm::log((du / w) / (dv / h)), du * dv))
        .collect();
    let mut density: Vec<(f64, f64)> = cells()
        .map(|(du, dv)| (w * h / (du * dv), du * dv))
        .collect();
    if logs.is_empty() || from >= 1.0 {
        return SlotPlace::WHOLE;
    }
    let stretch = libm::exp(super::uv_stats::weighted_quantile(&mut logs, 0.5));
    let density = super::uv_stats::weighted_quantile(&mut density, 0.5);
    let fits = 1.0 / f64::from(1.0 - from);
    let scale = atlas::slot_scale(stretch, fits)
        .min(super::caps::BRANCH_DENSITY_MAX * body_density / density) as f32;
    if !(scale.is_finite() && scale > 0.0) {
        return SlotPlace::WHOLE;
    }
    SlotPlace {
        from,
        base: from.min(1.0 - (1.0 - from) * scale).max(0.0),
        scale,
    }
}

fn bilinear(grid: &[(f32, f32)], u: f32, v: f32) -> (f32, f32) {
    let g = METRIC_GRID;
    let fx = (u.clamp(0.0, 1.0) * g as f32 - 0.5).clamp(0.0, (g - 1) as f32);
    let fy = (v.clamp(0.0, 1.0) * g as f32 - 0.5).clamp(0.0, (g - 1) as f32);
    let (x0, y0) = (fx.floor() as usize, fy.floor() as usize);
    let (x1, y1) = ((x0 + 1).min(g - 1), (y0 + 1).min(g - 1));
    let (tx, ty) = (fx - x0 as f32, fy - y0 as f32);
    let at = |x: usize, y: usize| grid[y * g + x];
    let mix = |a: (f32, f32), b: (f32, f32), t: f32| (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
    mix(
        mix(at(x0, y0), at(x1, y0), tx),
        mix(at(x0, y1), at(x1, y1), tx),
        ty,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Skipping the measure changes no LOD byte, leaves the figures NaN, and `measure` gives
    /// exactly the figures `generate` computes; a batch of unmeasured items equals them in order.
    #[test]
    fn unmeasured_variants_are_the_same_meshes_and_measure_later_to_the_same_figures() {
        let species = crate::presets::builtin("granny_smith").expect("built-in");
        let items = [(5u64, 0.4f32), (6, 0.9)];
        let limits = Limits::default();
        let scratch = &mut Scratch::new();
        let hashed = HashedSpecies::new(Arc::new(species.clone()));
        let batch = generate_batch_unmeasured(&hashed, &items, 2, &limits, &|_, _| true, scratch)
            .expect("batch");
        let hash = species.content_hash();
        for v in &batch {
            assert_eq!(v.preset_hash, hash);
        }
        for (&(seed, d), lazy) in items.iter().zip(&batch) {
            let full = generate(&species, seed, d).expect("generates");
            let alone = generate_unmeasured(&species, seed, d, &limits).expect("generates");
            assert_eq!(alone.lods, full.lods, "seed {seed}: same LODs");
            assert_eq!(
                lazy.lods, full.lods,
                "seed {seed}: same LODs from the batch"
            );
            assert!(
                alone.deviation.is_nan() && alone.deviation_max.is_nan() && alone.scale.is_nan()
            );
            assert_eq!(alone.spawned_nodes, full.spawned_nodes);
            assert!(full.deviation.is_finite() && full.deviation > 0.0);
            let m = measure(&species, seed, d).expect("measures");
            assert_eq!(
                (m.rms.to_bits(), m.max.to_bits(), m.scale.to_bits()),
                (
                    full.deviation.to_bits(),
                    full.deviation_max.to_bits(),
                    full.scale.to_bits()
                )
            );
        }
    }

    /// One scratch kept over items of other species, sizes and deformities (a large misshapen
    /// tomato before a small Granny Smith, a banana's long field after it) gives every item the
    /// bytes a fresh scratch gives; it holds at most the sum of what each item needed (each buffer
    /// keeps its own largest size).
    #[test]
    fn a_kept_scratch_gives_the_same_bytes_as_a_fresh_one() {
        let limits = Limits::default();
        let scratch = &mut Scratch::new();
        let mut largest = 0;
        for (id, seed, d) in [
            ("beefsteak_tomato_misshapen", 3u64, 1.0f32),
            ("granny_smith", 7, 0.25),
            ("banana", 2, 0.5),
            ("granny_smith", 8, 0.0),
        ] {
            let species = crate::presets::builtin(id).expect("built-in");
            let kept =
                generate_unmeasured_with(&species, seed, d, &limits, scratch).expect("generates");
            let fresh = generate_unmeasured(&species, seed, d, &limits).expect("generates");
            assert_eq!(kept.lods, fresh.lods, "{id} seed {seed}: same LODs");
            let alone = {
                let s = &mut Scratch::new();
                generate_unmeasured_with(&species, seed, d, &limits, s).expect("generates");
                s.heap_bytes()
            };
            largest = largest.max(alone);
            assert!(scratch.heap_bytes() > 0);
            // Each buffer grows to the largest item's need, so the kept one holds at most the
            // sum of the items' own needs and at least the largest of them.
            assert!(
                scratch.heap_bytes() >= alone,
                "{id}: {} < {alone}",
                scratch.heap_bytes()
            );
        }
        assert!(
            scratch.heap_bytes() < 4 * largest,
            "{} vs {largest}",
            scratch.heap_bytes()
        );
    }

    /// A batch writes the hash of the species it generates, whichever species: a kept
    /// [`HashedSpecies`] is made only by hashing, so two species' batches carry their own hashes
    /// (which differ), the same as [`generate`] gives each item.
    #[test]
    fn a_batch_carries_its_own_species_hash() {
        let limits = Limits::default();
        let a = crate::presets::builtin("granny_smith").expect("built-in");
        let mut b = a.clone();
        b.id = "granny_smith_renamed".into();
        let (ha, hb) = (
            HashedSpecies::new(Arc::new(a.clone())),
            HashedSpecies::new(Arc::new(b.clone())),
        );
        assert_ne!(ha.hash(), hb.hash());
        let scratch = &mut Scratch::new();
        for (h, s) in [(&ha, &a), (&hb, &b)] {
            assert_eq!(h.hash(), s.content_hash());
            let v = generate_batch_unmeasured(h, &[(7, 0.25)], 1, &limits, &|_, _| true, scratch)
                .expect("batch");
            let alone = generate(s, 7, 0.25).expect("generates");
            assert_eq!(v[0].preset_hash, alone.preset_hash);
            assert_eq!(v[0].preset_hash, s.content_hash());
            assert_eq!(v[0].lods, alone.lods);
        }
    }
}
