//! # Decimation for VR with meshoptimizer (Kapoulkine, `meshopt` crate)
//!
//! Each LOD is simplified from the previous one with meshoptimizer's edge-collapse simplifier
//! (quadric error metrics, Garland & Heckbert 1997) on positions alone: `WEIGH_NORMALS` is
//! off, because mesh-b's normals are smooth and positions alone keep them well, at less cost
//! (switching it on weighs the normals as attributes, `NORMAL_WEIGHT` each).
//! meshoptimizer treats vertices with equal positions and different attributes as seams and
//! only collapses along them, so UV seams stay closed and the welded mesh stays watertight.
//! Collapses can close a UV seam into a "fin" (two triangles on the same three welded
//! vertices, opposite windings); those are removed so every LOD stays 2-manifold.
//! Then the triangles are reordered for the post-transform vertex cache (meshoptimizer's
//! FIFO cache optimiser, `meshopt_optimizeVertexCacheFifo`, the Tipsify algorithm of Sander,
//! Nehab and Barczak 2007) and the vertices by first use for fetch locality, dropping unused
//! ones.

use super::fasthash::FastMap;
use crate::{Error, Mesh, Result};

/// Whether the simplifier weighs normals next to positions (slower; mesh-b's normals are
/// smooth, so positions alone keep them well).
const WEIGH_NORMALS: bool = false;

/// Weight of each normal component next to positions in the simplifier's error metric.
const NORMAL_WEIGHT: f32 = 0.5;

/// Entries of the FIFO vertex cache the triangle order is made for. meshoptimizer's FIFO
/// optimiser (Tipsify) costs about a fifth of its table-driven one (Forsyth) here, for a
/// slightly worse order (see `performance.md`: ACMR of the LODs under both); LODs are made at
/// every spawn, drawn every frame.
const VERTEX_CACHE_FIFO: u32 = 16;

/// How far over its target a LOD's source may be and still be kept whole: a fraction of the
/// target. The LOD targets allow 10 % either way (the simplifier's retries go to 8 %), and
/// simplifying a mesh that is only a little over its target costs as much as a large reduction
/// (meshoptimizer's cost is set by the input's size): for granny_smith, mesh-b is about 6,300
/// triangles against LOD 0's 6,000, so LOD 0 is mesh-b (about 5 % more triangles drawn) and the
/// spawn saves a simplification (see `performance.md`).
const KEEP_WITHIN: f64 = 0.1;

/// Whether a source of `triangles` triangles is kept whole for `target`: at most
/// [`KEEP_WITHIN`] over it.
fn kept_whole(triangles: usize, target: u32) -> bool {
    triangles as f64 <= f64::from(target) * (1.0 + KEEP_WITHIN)
}

/// The LOD chain: one simplified mesh per triangle target (descending), LOD 0 first.
/// Each LOD stays watertight and keeps UV seams; vertex cache and fetch order are optimised.
///
/// A target that the previous LOD (for LOD 0, the mesh) exceeds by at most [`KEEP_WITHIN`]
/// (10 %), or that is at or above its triangle count, keeps every triangle (only reordered). The
/// simplifier stops short of a target when a collapse would break the topology, so a LOD may
/// keep more triangles than asked for on very small targets.
///
/// Fails with [`Error::Argument`] when the mesh has no triangle, its attribute arrays do not match
/// its positions, an index is out of range, or the targets are empty, zero or not descending.
pub fn lod_chain(mesh: &Mesh, triangle_targets: &[u32]) -> Result<Vec<Mesh>> {
    chain(
        mesh,
        triangle_targets,
        None,
        &mut DecimateScratch::default(),
    )
}

/// Buffers the LOD chain reuses from one item to the next on a worker thread (part of
/// [`crate::shape::pipeline::Scratch`]): the weld of the positions, the topology count's
/// buckets, the fin removal's triangles and counts, and the reorder's maps. meshoptimizer's own
/// working memory is not in it. Each keeps the largest size an item has needed; the results do
/// not depend on what an earlier item left.
#[derive(Debug, Default)]
pub struct DecimateScratch {
    weld: FastMap<[u32; 3], u32>,
    welded: Vec<u32>,
    edges: Vec<u64>,
    starts: Vec<u32>,
    fill: Vec<u32>,
    used: Vec<bool>,
    tris: Vec<[u32; 3]>,
    count: FastMap<[u32; 3], u32>,
    remap: Vec<u32>,
    original: Vec<u32>,
    local: Vec<u32>,
    in_mesh: Vec<u32>,
}

impl DecimateScratch {
    /// Bytes of heap the buffers hold (their capacities; a hash map's entries counted, not
    /// its control bytes).
    pub fn heap_bytes(&self) -> usize {
        (self.weld.capacity() + self.count.capacity()) * 16
            + (self.welded.capacity()
                + self.starts.capacity()
                + self.fill.capacity()
                + self.remap.capacity()
                + self.original.capacity()
                + self.local.capacity()
                + self.in_mesh.capacity())
                * 4
            + self.edges.capacity() * 8
            + self.used.capacity()
            + self.tris.capacity() * 12
    }
}

/// [`lod_chain`] for a caller that rejects every LOD that is not of sphere topology (the
/// pipeline's checks; crate-private, since a caller that does not check would get such LODs
/// without an error): a LOD kept whole from the mesh is taken to have the welded Euler
/// characteristic 2 that the simplified LODs after it must keep, so the mesh's topology is not
/// counted for it (about a fifth of the chain's work besides the simplifier on a Granny Smith).
/// Where the mesh is not of sphere topology, that LOD is rejected whatever the LODs after it are;
/// otherwise the LODs are [`lod_chain`]'s, byte for byte.
pub(crate) fn lod_chain_of_sphere(
    mesh: &Mesh,
    triangle_targets: &[u32],
    scratch: &mut DecimateScratch,
) -> Result<Vec<Mesh>> {
    chain(mesh, triangle_targets, Some(2), scratch)
}

/// The chain; `kept_euler` is the Euler characteristic a LOD kept whole from the mesh is taken to
/// have (counted when `None`).
fn chain(
    mesh: &Mesh,
    triangle_targets: &[u32],
    kept_euler: Option<i64>,
    scratch: &mut DecimateScratch,
) -> Result<Vec<Mesh>> {
    validate(mesh, triangle_targets)?;
    let mut lods: Vec<Mesh> = Vec::with_capacity(triangle_targets.len());
    // The Euler characteristic of the welded input mesh, then of the last LOD (reordering and
    // compacting a LOD keeps its welded topology), so no LOD's is counted twice.
    let mut mesh_euler = None;
    let mut current_euler = None;
    for &target in triangle_targets {
        let current = lods.last().unwrap_or(mesh);
        let next = if !kept_whole(current.triangle_count(), target) {
            // From the previous LOD (cheaper); from the full mesh if that cannot stay manifold.
            let from_mesh = std::ptr::eq(current, mesh);
            let (bad, indices, euler) =
                simplify_manifold(current, target as usize, current_euler, scratch);
            if from_mesh {
                mesh_euler = Some(euler.0);
            }
            if bad > 0 && !from_mesh {
                let (bad_full, full, euler_full) =
                    simplify_manifold(mesh, target as usize, mesh_euler, scratch);
                mesh_euler = Some(euler_full.0);
                if bad_full < bad {
                    current_euler = Some(euler_full.1);
                    optimise(mesh, &full, scratch)
                } else {
                    current_euler = Some(euler.1);
                    optimise(current, &indices, scratch)
                }
            } else {
                current_euler = Some(euler.1);
                optimise(current, &indices, scratch)
            }
        } else {
            if std::ptr::eq(current, mesh) {
                mesh_euler = mesh_euler.or(kept_euler);
                current_euler = current_euler.or(kept_euler);
            }
            optimise(current, &current.indices, scratch)
        };
        lods.push(next);
    }
    Ok(lods)
}

fn validate(mesh: &Mesh, targets: &[u32]) -> Result<()> {
    if mesh.indices.is_empty() || mesh.indices.len() % 3 != 0 {
        return Err(Error::argument(
            "mesh",
            format!(
                "needs a non-empty triangle list (got {} indices)",
                mesh.indices.len()
            ),
        ));
    }
    let n = mesh.positions.len();
    for (name, len) in [
        ("mesh.normals", mesh.normals.len()),
        ("mesh.tangents", mesh.tangents.len()),
        ("mesh.uvs", mesh.uvs.len()),
    ] {
        if len != n {
            return Err(Error::argument(
                name,
                format!("{len} entries for {n} vertices"),
            ));
        }
    }
    if let Some(i) = mesh.indices.iter().position(|&i| i as usize >= n) {
        return Err(Error::argument(
            "mesh.indices",
            format!(
                "index {i} refers to vertex {} past the {n} vertices",
                mesh.indices[i]
            ),
        ));
    }
    if triangle_targets_bad(targets) {
        return Err(Error::argument(
            "triangle_targets",
            format!("must be non-empty, positive and strictly descending (got {targets:?})"),
        ));
    }
    Ok(())
}

fn triangle_targets_bad(targets: &[u32]) -> bool {
    targets.is_empty() || targets.contains(&0) || targets.windows(2).any(|w| w[1] >= w[0])
}

/// Target factors tried in turn until a LOD comes out 2-manifold (all within the 10 % the LOD
/// targets allow).
const RETRY_FACTORS: [f32; 11] = [
    1.0, 0.97, 1.03, 0.94, 1.06, 0.99, 1.01, 0.95, 1.05, 0.92, 1.08,
];

/// [`simplify`], retried at nearby targets when the result is not a closed 2-manifold of the
/// input's Euler characteristic (the simplifier does not check the link condition, so rarely a
/// collapse pinches two sheets).
/// Keeps the attempt with the fewest defects; returns their number, indices into `mesh`'s
/// vertices and the Euler characteristics of the welded `mesh` and of the result. `euler` is
/// the welded `mesh`'s when the caller knows it (it is counted here otherwise).
fn simplify_manifold(
    mesh: &Mesh,
    target: usize,
    euler: Option<i64>,
    scratch: &mut DecimateScratch,
) -> (usize, Vec<u32>, (i64, i64)) {
    let mut welded = std::mem::take(&mut scratch.welded);
    weld_positions(&mesh.positions, &mut scratch.weld, &mut welded);
    let euler = euler.unwrap_or_else(|| topology(&welded, &mesh.indices, scratch).1);
    let mut best: Option<(usize, Vec<u32>, i64)> = None;
    let mut found = None;
    for f in RETRY_FACTORS {
        let t = ((target as f32 * f).round() as usize).max(1);
        let indices = remove_fins(&welded, &simplify(mesh, t), scratch);
        // A pinched vertex keeps every edge manifold but changes the topology: count it too.
        let (bad_edges, e) = topology(&welded, &indices, scratch);
        let bad = bad_edges + usize::from(e != euler);
        if bad == 0 {
            found = Some((0, indices, (euler, e)));
            break;
        }
        if best.as_ref().is_none_or(|(b, _, _)| bad < *b) {
            best = Some((bad, indices, e));
        }
    }
    scratch.welded = welded;
    found.unwrap_or_else(|| match best {
        Some((bad, indices, e)) => (bad, indices, (euler, e)),
        None => (0, mesh.indices.clone(), (euler, euler)),
    })
}

/// Per vertex, the id of its position (vertices with bit-identical positions share it), ids in
/// order of first appearance, into `out` (`weld` is working space; both are cleared first).
fn weld_positions(positions: &[[f32; 3]], weld: &mut FastMap<[u32; 3], u32>, out: &mut Vec<u32>) {
    weld.clear();
    weld.reserve(positions.len());
    out.clear();
    out.extend(positions.iter().map(|p| {
        let next = weld.len() as u32;
        *weld
            .entry(p.map(|c| if c == 0.0 { 0 } else { c.to_bits() }))
            .or_insert(next)
    }));
}

/// The welded triangles' bad directed edges (those not matched by exactly one reverse edge: a
/// repeat of an earlier equal directed edge, or one whose reverse is missing) and their Euler
/// characteristic V − E + F, in the buffers of `scratch`.
///
/// The directed edges are bucketed by their lower vertex (a counting sort), each bucket's few
/// entries sorted by the higher vertex, then each undirected edge's run is counted: with `n`
/// uses one way and `m` the other, the `n` count `n − 1` repeats plus one more when `m = 0`
/// (and likewise the `m`); an edge from a vertex to itself is its own reverse, so only its
/// repeats count.
fn topology(welded: &[u32], indices: &[u32], buffers: &mut DecimateScratch) -> (usize, i64) {
    let vertices = welded.iter().copied().max().map_or(0, |m| m as usize + 1);
    let edge = |t: &[u32], k: usize| (welded[t[k] as usize], welded[t[(k + 1) % 3] as usize]);
    let DecimateScratch {
        edges: scratch,
        starts,
        fill,
        used,
        ..
    } = buffers;
    starts.clear();
    starts.resize(vertices + 1, 0);
    let starts = &mut starts[..];
    used.clear();
    used.resize(vertices, false);
    let used = &mut used[..];
    for t in indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = edge(t, k);
            used[a as usize] = true;
            starts[a.min(b) as usize + 1] += 1;
        }
    }
    for i in 0..vertices {
        starts[i + 1] += starts[i];
    }
    // Per bucket: the higher vertex, then the direction (a > b) in the lowest bit.
    scratch.clear();
    scratch.resize(indices.len() / 3 * 3, 0);
    fill.clear();
    fill.extend_from_slice(starts);
    let fill = &mut fill[..];
    for t in indices.chunks_exact(3) {
        for k in 0..3 {
            let (a, b) = edge(t, k);
            let slot = &mut fill[a.min(b) as usize];
            scratch[*slot as usize] = u64::from(a.max(b)) << 1 | u64::from(a > b);
            *slot += 1;
        }
    }
    let (mut bad, mut e) = (0usize, 0i64);
    for lo in 0..vertices {
        let bucket = &mut scratch[starts[lo] as usize..starts[lo + 1] as usize];
        bucket.sort_unstable();
        let mut i = 0;
        while i < bucket.len() {
            let hi = bucket[i] >> 1;
            let (mut n, mut m, mut j) = (0usize, 0usize, i);
            while j < bucket.len() && bucket[j] >> 1 == hi {
                if bucket[j] & 1 == 0 {
                    n += 1;
                } else {
                    m += 1;
                }
                j += 1;
            }
            e += 1;
            if hi == lo as u64 {
                bad += n + m - 1;
            } else {
                let side = |n: usize, m: usize| {
                    if n == 0 {
                        0
                    } else {
                        n - 1 + usize::from(m == 0)
                    }
                };
                bad += side(n, m) + side(m, n);
            }
            i = j;
        }
    }
    let v = used.iter().filter(|&&u| u).count() as i64;
    (bad, v - e + (indices.len() / 3) as i64)
}

/// The pairwise definition [`topology`] implements: the directed edges sorted, a binary search
/// for each one's reverse, the undirected ones deduplicated.
#[cfg(test)]
fn topology_pairwise(welded: &[u32], indices: &[u32], v: i64) -> (usize, i64) {
    let mut edges: Vec<(u32, u32)> = Vec::with_capacity(indices.len());
    for t in indices.chunks_exact(3) {
        let w = [t[0], t[1], t[2]].map(|i| welded[i as usize]);
        for k in 0..3 {
            edges.push((w[k], w[(k + 1) % 3]));
        }
    }
    edges.sort_unstable();
    let mut bad = 0;
    for (i, &(a, b)) in edges.iter().enumerate() {
        let dup = i > 0 && edges[i - 1] == (a, b);
        let reverse = edges.binary_search(&(b, a)).is_ok();
        bad += usize::from(dup || !reverse);
    }
    let mut undirected: Vec<(u32, u32)> =
        edges.iter().map(|&(a, b)| (a.min(b), a.max(b))).collect();
    undirected.sort_unstable();
    undirected.dedup();
    (
        bad,
        v - undirected.len() as i64 + (indices.len() / 3) as i64,
    )
}

/// Simplifies towards `target` triangles; returns indices into `mesh`'s vertices.
fn simplify(mesh: &Mesh, target: usize) -> Vec<u32> {
    if WEIGH_NORMALS {
        let attributes: Vec<f32> = mesh.normals.iter().flatten().copied().collect();
        let weights = [NORMAL_WEIGHT; 3];
        let locks = vec![false; mesh.positions.len()];
        meshopt::simplify_with_attributes_and_locks_decoder(
            &mesh.indices,
            &mesh.positions,
            &attributes,
            &weights,
            3 * std::mem::size_of::<f32>(),
            &locks,
            target * 3,
            f32::MAX,
            meshopt::SimplifyOptions::None,
            None,
        )
    } else {
        meshopt::simplify_decoder(
            &mesh.indices,
            &mesh.positions,
            target * 3,
            f32::MAX,
            meshopt::SimplifyOptions::None,
            None,
        )
    }
}

/// Drops the "fins" edge collapses can leave where a UV seam closes up: triangles whose corners
/// weld (by position) onto the same three vertices as another triangle, typically a pair with
/// opposite windings, which makes their edges non-manifold. Triangles whose welded corners
/// repeat go too. Repeats until none is left (a removal can expose another).
fn remove_fins(welded: &[u32], indices: &[u32], scratch: &mut DecimateScratch) -> Vec<u32> {
    let DecimateScratch { tris, count, .. } = scratch;
    tris.clear();
    tris.extend(indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]));
    loop {
        let key = |t: &[u32; 3]| {
            let mut k = t.map(|i| welded[i as usize]);
            k.sort_unstable();
            k
        };
        count.clear();
        count.reserve(tris.len());
        for t in tris.iter() {
            *count.entry(key(t)).or_default() += 1;
        }
        let before = tris.len();
        tris.retain(|t| {
            let k = key(t);
            k[0] != k[1] && k[1] != k[2] && count[&k] == 1
        });
        if tris.len() == before {
            break;
        }
    }
    tris.iter().flatten().copied().collect()
}

/// The vertices `indices` use, renumbered by first use, as a new mesh.
fn compact(mesh: &Mesh, indices: &[u32], remap: &mut Vec<u32>, firsts: &mut Vec<u32>) -> Mesh {
    // The used vertices in order of first use (`firsts`), then each attribute copied once into
    // a buffer made with room for the parts the pipeline appends (pushed one by one, they grew
    // by copies).
    remap.clear();
    remap.resize(mesh.positions.len(), u32::MAX);
    firsts.clear();
    // With room for the parts' triangles the pipeline appends, as the attributes below.
    let mut new_indices = Vec::with_capacity(indices.len() + indices.len() / 4 + 64);
    for &i in indices {
        let r = &mut remap[i as usize];
        if *r == u32::MAX {
            *r = firsts.len() as u32;
            firsts.push(i);
        }
        new_indices.push(*r);
    }
    fn gather<T: Copy>(values: &[T], at: &[u32]) -> Vec<T> {
        let mut out = Vec::with_capacity(at.len() + at.len() / 4 + 64);
        out.extend(at.iter().map(|&i| values[i as usize]));
        out
    }
    Mesh {
        positions: gather(&mesh.positions, firsts),
        normals: gather(&mesh.normals, firsts),
        tangents: gather(&mesh.tangents, firsts),
        uvs: gather(&mesh.uvs, firsts),
        indices: new_indices,
        ..Mesh::default()
    }
}

/// Drops unused vertices, orders the triangles for the vertex cache, then the vertices by first
/// use for fetch locality (what `meshopt_optimizeVertexFetchRemap` does; the crate's wrapper
/// truncates its remap table, so it is done here).
///
/// The cache optimiser sees the used vertices renumbered by first use (as a compacted mesh would
/// give them); its order is mapped back to `mesh`'s vertices and compacted once, the same mesh as
/// compacting before and after but copying the attributes once.
fn optimise(mesh: &Mesh, indices: &[u32], scratch: &mut DecimateScratch) -> Mesh {
    let DecimateScratch {
        remap,
        original,
        local,
        in_mesh,
        ..
    } = scratch;
    remap.clear();
    remap.resize(mesh.positions.len(), u32::MAX);
    original.clear();
    original.reserve(mesh.positions.len());
    local.clear();
    local.extend(indices.iter().map(|&i| {
        let r = &mut remap[i as usize];
        if *r == u32::MAX {
            *r = original.len() as u32;
            original.push(i);
        }
        *r
    }));
    let ordered = meshopt::optimize_vertex_cache_fifo(local, original.len(), VERTEX_CACHE_FIFO);
    in_mesh.clear();
    in_mesh.extend(ordered.iter().map(|&i| original[i as usize]));
    compact(mesh, in_mesh, remap, original)
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::Limits;
    use crate::shape::check::check_mesh;
    use crate::shape::surface::{build_surface, synthetic::ellipsoid};
    use crate::shape::{SmoothingMode, StageTimings, SurfaceSettings};

    fn apple_surface() -> Mesh {
        let a = ellipsoid(Vec3::ZERO, Vec3::splat(0.04), 84, 42, 0);
        let s = SurfaceSettings {
            metaball_radius: 0.004,
            cell_size: 0.0015,
            smoothing_iterations: 4,
            smoothing: SmoothingMode::Taubin,
        };
        build_surface(&a, &s, &Limits::default(), &mut StageTimings::default()).unwrap()
    }

    #[test]
    fn lods_hit_targets_and_stay_watertight() {
        let mesh = apple_surface();
        let n = mesh.triangle_count() as u32;
        let targets = [n * 2, n / 3, n / 10, 800];
        let lods = lod_chain(&mesh, &targets).unwrap();
        assert_eq!(lods.len(), targets.len());
        assert_eq!(lods[0].triangle_count(), mesh.triangle_count());
        for (lod, &target) in lods.iter().zip(&targets).skip(1) {
            let got = lod.triangle_count() as f64;
            assert!(
                (got / f64::from(target) - 1.0).abs() <= 0.1,
                "{got} triangles for {target}"
            );
            let r = check_mesh(lod);
            assert!(r.is_watertight_sphere(), "target {target}: {r:?}");
            // Vertex fetch order drops unused vertices.
            let mut used = vec![false; lod.vertex_count()];
            lod.indices.iter().for_each(|&i| used[i as usize] = true);
            assert!(used.iter().all(|&u| u));
        }
        // Deterministic.
        assert_eq!(lods, lod_chain(&mesh, &targets).unwrap());
    }

    /// A source at most 10 % over its target is kept whole (every triangle, only reordered); one
    /// just past that is simplified to within 10 % of the target.
    #[test]
    fn a_source_within_a_tenth_of_its_target_is_kept_whole() {
        let mesh = apple_surface();
        let n = mesh.triangle_count();
        let within = (n as f64 / 1.1).ceil() as u32;
        let lods = lod_chain(&mesh, &[within]).unwrap();
        assert_eq!(lods[0].triangle_count(), n, "target {within} for {n}");
        let sorted = |m: &Mesh| {
            let mut t: Vec<[[u32; 3]; 3]> = m
                .indices
                .chunks_exact(3)
                .map(|t| {
                    t.iter()
                        .map(|&i| m.positions[i as usize].map(f32::to_bits))
                        .collect::<Vec<_>>()
                        .try_into()
                        .unwrap()
                })
                .collect();
            t.sort_unstable();
            t
        };
        assert_eq!(sorted(&lods[0]), sorted(&mesh), "the same triangles");
        let over = within - 2;
        let lods = lod_chain(&mesh, &[over]).unwrap();
        let got = lods[0].triangle_count();
        assert!(got < n, "{got} triangles for target {over} from {n}");
        assert!((got as f64 / f64::from(over) - 1.0).abs() <= 0.1);
        assert!(check_mesh(&lods[0]).is_watertight_sphere());
    }

    /// On a sphere, the chain that takes a LOD kept whole to be one gives the same LODs as the
    /// chain that counts its topology, byte for byte: with LOD 0 kept whole and simplified.
    #[test]
    fn the_sphere_chain_is_the_counted_chain_on_a_sphere() {
        let mesh = apple_surface();
        assert!(check_mesh(&mesh).is_watertight_sphere());
        let n = mesh.triangle_count() as u32;
        for targets in [[n, n / 3, n / 10], [n / 2, n / 5, n / 12]] {
            assert_eq!(
                lod_chain_of_sphere(&mesh, &targets, &mut DecimateScratch::default()).unwrap(),
                lod_chain(&mesh, &targets).unwrap(),
                "{targets:?}"
            );
        }
    }

    fn welded(positions: &[[f32; 3]]) -> Vec<u32> {
        let mut out = Vec::new();
        weld_positions(positions, &mut FastMap::default(), &mut out);
        out
    }

    fn bad(mesh: &Mesh) -> usize {
        topology(
            &welded(&mesh.positions),
            &mesh.indices,
            &mut DecimateScratch::default(),
        )
        .0
    }

    /// The one-sort edge count agrees with the pairwise definition (sorted directed edges, a
    /// binary search for each reverse) on closed meshes, fins, repeated and flipped triangles,
    /// triangles with a repeated corner and random triangle soups.
    #[test]
    fn topology_equals_pairwise_definition() {
        use rand::Rng;
        let cube = crate::shape::check::tests::cube([0.0; 3]);
        let welded = welded(&cube.positions);
        let mut cases: Vec<Vec<u32>> = vec![cube.indices.clone()];
        let mut fin = cube.indices.clone();
        fin.extend_from_slice(&[0, 1, 2, 2, 1, 0, 0, 1, 2]);
        cases.push(fin);
        let mut flipped = cube.indices.clone();
        flipped.swap(0, 1);
        cases.push(flipped);
        let mut loops = cube.indices.clone();
        loops.extend_from_slice(&[3, 3, 4, 3, 3, 3, 5, 6, 5]);
        cases.push(loops);
        cases.push(cube.indices[..27].to_vec());
        let mut rng = crate::rng::stream(3, "test.decimate", 0);
        for _ in 0..200 {
            let n = rng.random_range(1..40usize);
            cases.push((0..3 * n).map(|_| rng.random_range(0..8u32)).collect());
        }
        for (k, indices) in cases.iter().enumerate() {
            let v = {
                let mut u: Vec<u32> = indices.iter().map(|&i| welded[i as usize]).collect();
                u.sort_unstable();
                u.dedup();
                u.len() as i64
            };
            assert_eq!(
                topology(&welded, indices, &mut DecimateScratch::default()),
                topology_pairwise(&welded, indices, v),
                "case {k}: {indices:?}"
            );
        }
        assert_eq!(
            topology(&welded, &cube.indices, &mut DecimateScratch::default()),
            (0, 2)
        );
    }

    /// Regression: the simplifier closed a UV seam into two triangles on the same welded corners
    /// (beefsteak tomato, seed 0, deformity 0.5, LOD1); they must go.
    #[test]
    fn fins_are_removed() {
        let mut cube = crate::shape::check::tests::cube([0.0; 3]);
        assert_eq!(bad(&cube), 0);
        // A fin hanging off edge 0–1: vertex 8, a copy of 9 (same position, another UV).
        cube.positions.push([0.5, -0.5, 0.0]);
        cube.positions.push([0.5, -0.5, 0.0]);
        cube.indices.extend_from_slice(&[0, 1, 8, 1, 0, 9]);
        assert!(bad(&cube) > 0);
        let cleaned = remove_fins(
            &welded(&cube.positions),
            &cube.indices,
            &mut DecimateScratch::default(),
        );
        assert_eq!(cleaned.len(), 36);
        let fixed = Mesh {
            indices: cleaned,
            ..cube
        };
        assert_eq!(bad(&fixed), 0);
        assert!(check_mesh(&fixed).is_closed_manifold());
    }

    #[test]
    fn bad_inputs_are_errors() {
        let mesh = apple_surface();
        for targets in [&[][..], &[100, 200], &[100, 100], &[0]] {
            assert!(matches!(
                lod_chain(&mesh, targets),
                Err(Error::Argument {
                    name: "triangle_targets",
                    ..
                })
            ));
        }
        assert!(matches!(
            lod_chain(&Mesh::default(), &[10]),
            Err(Error::Argument { name: "mesh", .. })
        ));
        let mut short = mesh.clone();
        short.uvs.pop();
        assert!(matches!(
            lod_chain(&short, &[10]),
            Err(Error::Argument {
                name: "mesh.uvs",
                ..
            })
        ));
        let mut bad = mesh;
        bad.indices[0] = u32::MAX;
        assert!(matches!(
            lod_chain(&bad, &[10]),
            Err(Error::Argument {
                name: "mesh.indices",
                ..
            })
        ));
    }
}
