//! # UVs, normals and tangents for mesh-b, carried over from the sweep (paper §III-A, Fig. 2)
//!
//! 1. **Transfer.** Each mesh-b vertex takes the sweep coordinates of its nearest point on
//!    mesh-a: the nearest mesh-a vertex is found in a uniform grid (ring search with an exact
//!    stopping bound), then the closest point on each triangle around it (Ericson, *Real-Time
//!    Collision Detection*, §5.1.5) gives barycentric weights. `u` is unwrapped across the seam
//!    before it is interpolated; pole vertices (`v` exactly 0 or 1, whose `u` means nothing)
//!    take no part in the `u` average.
//! 2. **Seam cut.** A mesh-b edge whose ends lie on one chart with `|Δu| > ½` crosses the seam
//!    `u ≡ 0`; it gets a cut vertex where the unwrapped `u` passes the integer. The decision and
//!    the cut point depend on the edge alone, so both triangles of the edge agree and the welded
//!    topology stays watertight. A triangle with two cut edges splits into two pieces, one on each
//!    side (the cut vertex appears with `u = 1` on one side and `u = 0` on the other, at the same
//!    position). A triangle with an odd number of cut edges winds around a pole: it is fanned
//!    from its centroid, the centroid taking each fan piece's mean `u`, as a UV sphere's pole
//!    does, so no UV triangle spans the whole texture.
//! 3. **Charts.** Each piece takes its corners' majority chart; a corner of another chart (where a
//!    branch's tube meets the body) gets its coordinates in the piece's chart from its nearest
//!    point on that chart's own tube (a duplicate vertex), so the piece keeps its shape in the
//!    atlas instead of collapsing onto a line; a cut point of another chart takes the mean of
//!    the piece's other points. Chart coordinates go to the atlas with
//!    [`crate::atlas::chart_rect`] (the default layout: the pipeline moves the body into its
//!    species' charts and each branch into its species' slot, `caps::place_body_charts`), so
//!    every UV lies in `[0, 1]`. A branch that is a lump on
//!    its parent (a growth) and projects onto it without folding is first moved into the
//!    parent's chart ([`merge_lumps`]), so lesions run across its join.
//! 4. **Normals and tangents** are accumulated on the welded topology (area-weighted face
//!    normals; per-face `∂p/∂u` and `∂p/∂v` from the UVs, Lengyel 2001), so seam duplicates
//!    share them and no seam shows. Tangents point along `+u` with the bitangent sign in `w`
//!    (glTF: `bitangent = cross(normal, tangent.xyz) · w`).

use std::cell::OnceCell;
use std::collections::{BTreeMap, BTreeSet};

use glam::{Vec2, Vec3};

use super::fasthash::FastMap;
use super::{SweepCoord, SweepMesh};
use crate::atlas::chart_rect;
use crate::{Error, Mesh, Result};

/// Most points in a piece: a triangle with its three edges cut has six.
const MAX_PIECE: usize = 6;

/// Cut points stay this far (as an edge fraction) from the edge's ends, so no piece is degenerate.
const CUT_MARGIN: f32 = 0.01;

/// Whether a mesh-a coordinate is a closed end's pole (its `u` is meaningless).
fn is_pole(c: &SweepCoord) -> bool {
    c.v == 0.0 || c.v == 1.0
}

/// `u` shifted by a whole number of turns to lie within ½ of `reference`.
#[inline]
fn unwrap(u: f32, reference: f32) -> f32 {
    u + round(reference - u)
}

/// `x.round()` (half away from zero) bit for bit, signed zeros included, without the library
/// call x86-64's baseline makes of it (about 0.7 M instructions an item in the UV transfer):
/// truncated after adding the largest float below ½ with x's sign (½ itself would carry
/// 0.49999997 up to 1). Checked against `f32::round` on every one of the 2^32 floats once
/// (2026-12-25): the same bits on every float but the signalling NaNs, which this returns as
/// they are where `f32::round` quiets them (no UV is NaN); [`tests::round_matches_std`] keeps a
/// sample.
#[inline]
fn round(x: f32) -> f32 {
    if x.is_nan() || x.abs() >= 8_388_608.0 {
        // Already integral (2^23 and above), or NaN.
        return x;
    }
    let r = (x + 0.499_999_97f32.copysign(x)) as i32 as f32;
    r.copysign(x)
}

/// Triangles whose edges set a lookup's grid cell (a strided sample of mesh-a's).
const EDGE_SAMPLE: usize = 1024;

/// Nearest-point queries on mesh-a returning interpolated sweep coordinates.
#[derive(Debug, Clone)]
pub struct SweepLookup<'a> {
    mesh: &'a SweepMesh,
    origin: Vec3,
    cell: f32,
    dims: [usize; 3],
    /// Vertices per grid cell (compressed rows).
    cell_start: Vec<u32>,
    /// `(position, vertex)` per grid cell entry, so the search reads memory in order.
    cell_points: Vec<(Vec3, u32)>,
    /// Triangles per vertex (compressed rows).
    vert_start: Vec<u32>,
    vert_triangles: Vec<u32>,
}

impl<'a> SweepLookup<'a> {
    /// Indexes mesh-a. Fails with [`Error::Geometry`] when it has no vertex.
    pub fn new(mesh: &'a SweepMesh) -> Result<Self> {
        let n = mesh.positions.len();
        if n == 0 {
            return Err(Error::Geometry("uv: mesh-a has no vertex".into()));
        }
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for p in &mesh.positions {
            lo = lo.min(*p);
            hi = hi.max(*p);
        }
        // Cell edge: the mean edge length (of at most `EDGE_SAMPLE` triangles spread over the
        // mesh), grown if needed so there are at most ~6 cells a vertex (fewer made the search
        // scan more points: callgrind on Granny Smith, 2 -> 6 is -0.8 M an item, 16 is no better;
        // 4 bytes a cell of `cell_start`). The cell sets only how
        // fast the search is: `nearest_vertex` is exact whatever it is.
        let stride = mesh.triangles.len().div_ceil(EDGE_SAMPLE).max(1);
        let mut edge_sum = 0.0f64;
        let mut sampled = 0usize;
        for t in mesh.triangles.iter().step_by(stride) {
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            edge_sum += f64::from(a.distance(b) + b.distance(c) + c.distance(a));
            sampled += 1;
        }
        let extent = (hi - lo).max(Vec3::splat(1e-6));
        let mut cell = if sampled == 0 {
            extent.max_element() / 8.0
        } else {
            (edge_sum / (3.0 * sampled as f64)) as f32
        }
        .max(extent.max_element() * 1e-3);
        let count = |cell: f32| -> [usize; 3] {
            let d = (extent / cell).floor();
            [d.x as usize + 1, d.y as usize + 1, d.z as usize + 1]
        };
        while count(cell).iter().product::<usize>() > 6 * n + 64 {
            cell *= 1.25;
        }
        let dims = count(cell);
        let cells = dims.iter().product::<usize>();
        // `as usize` truncates and saturates at 0 (NaN too), so on the clamped values it is
        // `floor` (a library call on x86-64's baseline) bit for bit.
        let key = |p: Vec3| -> usize {
            let c = (p - lo) / cell;
            let ix = (c.x.max(0.0) as usize).min(dims[0] - 1);
            let iy = (c.y.max(0.0) as usize).min(dims[1] - 1);
            let iz = (c.z.max(0.0) as usize).min(dims[2] - 1);
            ix + dims[0] * (iy + dims[1] * iz)
        };
        let keys: Vec<usize> = mesh.positions.iter().map(|&p| key(p)).collect();
        let (cell_start, cell_vertices) =
            compressed_rows(cells, keys.iter().enumerate().map(|(i, &k)| (k, i as u32)));
        let (vert_start, vert_triangles) = compressed_rows(
            n,
            mesh.triangles
                .iter()
                .enumerate()
                .flat_map(|(t, tri)| tri.iter().map(move |&v| (v as usize, t as u32))),
        );
        Ok(SweepLookup {
            mesh,
            origin: lo,
            cell,
            dims,
            cell_points: cell_vertices
                .iter()
                .map(|&v| (mesh.positions[v as usize], v))
                .collect(),
            cell_start,
            vert_start,
            vert_triangles,
        })
    }

    /// The mesh-a vertex nearest to `p` (lowest index on ties).
    pub fn nearest_vertex(&self, p: Vec3) -> u32 {
        let rel = (p - self.origin) / self.cell;
        // Truncation is `floor` here: the values it differs on (negative ones) clamp to 0 both ways.
        let c: [i64; 3] =
            std::array::from_fn(|k| (rel[k] as i64).clamp(0, self.dims[k] as i64 - 1));
        let mut best = (f32::INFINITY, u32::MAX);
        // Ring 0 is the 3×3×3 block around p's cell; ring r > 0 adds the shell at distance r + 1.
        for ring in 0i64.. {
            let reach = ring + 1;
            let lo: [i64; 3] = std::array::from_fn(|k| (c[k] - reach).max(0));
            let hi: [i64; 3] = std::array::from_fn(|k| (c[k] + reach).min(self.dims[k] as i64 - 1));
            // A row's cells are consecutive in `cell_points`, so each run of cells is one slice:
            // the whole row, or in the rows through the searched block, the shell's two ends.
            let mut scan = |row: usize, x0: i64, x1: i64| {
                let points = self.cell_start[row + x0 as usize] as usize
                    ..self.cell_start[row + x1 as usize + 1] as usize;
                for &(q, v) in &self.cell_points[points] {
                    let d = q.distance_squared(p);
                    if d < best.0 || (d == best.0 && v < best.1) {
                        best = (d, v);
                    }
                }
            };
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    let inner_row =
                        ring > 0 && (z - c[2]).abs() < reach && (y - c[1]).abs() < reach;
                    let row = self.dims[0] * (y as usize + self.dims[1] * z as usize);
                    if !inner_row {
                        scan(row, lo[0], hi[0]);
                        continue;
                    }
                    // Already searched between the ends.
                    if c[0] - reach >= lo[0] {
                        scan(row, c[0] - reach, c[0] - reach);
                    }
                    if c[0] + reach <= hi[0] {
                        scan(row, c[0] + reach, c[0] + reach);
                    }
                }
            }
            // Distance from p to the unexplored space (sides that reached the grid's edge are closed).
            let mut bound = f32::INFINITY;
            let mut all_closed = true;
            for k in 0..3 {
                if lo[k] > 0 {
                    bound = bound.min(rel[k] - lo[k] as f32);
                    all_closed = false;
                }
                if hi[k] < self.dims[k] as i64 - 1 {
                    bound = bound.min(hi[k] as f32 + 1.0 - rel[k]);
                    all_closed = false;
                }
            }
            if all_closed || (best.1 != u32::MAX && best.0.sqrt() <= bound * self.cell) {
                break;
            }
        }
        best.1
    }

    /// The sweep coordinates of `p` carried from mesh-a: among the triangles around the nearest
    /// mesh-a vertex, the one whose plane projection of `p` lies deepest inside it (largest
    /// smallest barycentric weight), interpolated with those plane weights. Unlike the clamped
    /// closest point, this does not snap the points above a convex edge onto the edge, so `u`
    /// and `v` vary smoothly over mesh-b, which sits a little outside mesh-a.
    pub fn coord_at(&self, p: Vec3) -> SweepCoord {
        let v = self.nearest_vertex(p);
        let rows = self.vert_start[v as usize] as usize..self.vert_start[v as usize + 1] as usize;
        let mut best: Option<(f32, u32, [f32; 3])> = None;
        for &t in &self.vert_triangles[rows] {
            let tri = self.mesh.triangles[t as usize];
            let [a, b, c] = tri.map(|i| self.mesh.positions[i as usize]);
            let plane = plane_barycentric(p, a, b, c);
            let inside = plane[0].min(plane[1]).min(plane[2]);
            if best.is_none_or(|(bi, _, _)| inside > bi) {
                best = Some((inside, t, plane));
            }
        }
        match best {
            Some((inside, t, plane)) => {
                let tri = self.mesh.triangles[t as usize];
                let w = if inside >= -0.5 {
                    plane
                } else {
                    let [a, b, c] = tri.map(|i| self.mesh.positions[i as usize]);
                    closest_barycentric(p, a, b, c)
                };
                self.interpolate(tri, w)
            }
            None => self.mesh.sweep[v as usize],
        }
    }

    /// Interpolates a triangle's sweep coordinates, over the corners of its dominant chart,
    /// unwrapping `u` and leaving poles out of the `u` average.
    ///
    /// `u` uses the weights of the non-pole corners only, clamped at 0, so next to a pole it
    /// follows the direction of the query point around the pole.
    fn interpolate(&self, tri: [u32; 3], w: [f32; 3]) -> SweepCoord {
        let s = tri.map(|i| self.mesh.sweep[i as usize]);
        let lead = (0..3)
            .max_by(|&a, &b| w[a].total_cmp(&w[b]).then(b.cmp(&a)))
            .unwrap_or(0);
        let chart = s[lead].chart;
        let reference = (0..3)
            .filter(|&k| s[k].chart == chart && !is_pole(&s[k]))
            .max_by(|&a, &b| w[a].total_cmp(&w[b]).then(b.cmp(&a)))
            .map(|k| s[k].u);
        let (mut wu, mut su, mut wv, mut sv) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
        for k in 0..3 {
            if s[k].chart != chart {
                continue;
            }
            wv += w[k];
            sv += w[k] * s[k].v;
            if let Some(r) = reference {
                if !is_pole(&s[k]) {
                    let wk = w[k].max(0.0);
                    wu += wk;
                    su += wk * unwrap(s[k].u, r);
                }
            }
        }
        let u = if wu > 0.0 {
            su / wu
        } else {
            reference.unwrap_or(s[lead].u)
        };
        let v = if wv > 0.0 { sv / wv } else { s[lead].v };
        SweepCoord {
            chart,
            u: u.rem_euclid(1.0).min(1.0 - f32::EPSILON),
            v: v.clamp(0.0, 1.0),
        }
    }
}

/// Groups `(row, value)` pairs into compressed rows (values in input order within a row).
fn compressed_rows(
    rows: usize,
    pairs: impl Iterator<Item = (usize, u32)> + Clone,
) -> (Vec<u32>, Vec<u32>) {
    // Counted one slot further on, so that after the sums `start[r + 1]` is where row `r`
    // begins and serves as its fill cursor, ending where row `r + 1` begins: no copy of the
    // starts (a grid's are about 6 a vertex).
    let mut start = vec![0u32; rows + 2];
    for (r, _) in pairs.clone() {
        start[r + 2] += 1;
    }
    for r in 2..rows + 2 {
        start[r] += start[r - 1];
    }
    let mut values = vec![0u32; start[rows + 1] as usize];
    for (r, v) in pairs {
        let slot = &mut start[r + 1];
        values[*slot as usize] = v;
        *slot += 1;
    }
    start.pop();
    (start, values)
}

/// Barycentric weights of the point of triangle `abc` nearest to `p` (Ericson §5.1.5).
fn closest_barycentric(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> [f32; 3] {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return [1.0, 0.0, 0.0];
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return [0.0, 1.0, 0.0];
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let t = d1 / (d1 - d3);
        return [1.0 - t, t, 0.0];
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return [0.0, 0.0, 1.0];
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let t = d2 / (d2 - d6);
        return [1.0 - t, 0.0, t];
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return [0.0, 1.0 - t, t];
    }
    let denom = va + vb + vc;
    if !(denom.is_finite() && denom > 0.0) {
        // Degenerate triangle: fall back to its first corner.
        return [1.0, 0.0, 0.0];
    }
    let v = vb / denom;
    let w = vc / denom;
    [1.0 - v - w, v, w]
}

/// Barycentric weights of the projection of `p` on the plane of `abc` (may be negative).
fn plane_barycentric(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> [f32; 3] {
    let (v0, v1, v2) = (b - a, c - a, p - a);
    let (d00, d01, d11) = (v0.dot(v0), v0.dot(v1), v1.dot(v1));
    let (d20, d21) = (v2.dot(v0), v2.dot(v1));
    let den = d00 * d11 - d01 * d01;
    if !(den.is_finite() && den > 0.0) {
        return [1.0, 0.0, 0.0];
    }
    let v = (d11 * d20 - d01 * d21) / den;
    let w = (d00 * d21 - d01 * d20) / den;
    [1.0 - v - w, v, w]
}

/// Area-weighted vertex normals of a closed triangle mesh (unit length; +Z where undefined).
pub fn vertex_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut n = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let f = (b - a).cross(c - a);
        for &i in t {
            n[i as usize] += f;
        }
    }
    n.iter()
        .map(|v| v.try_normalize().unwrap_or(Vec3::Z))
        .collect()
}

/// A point of a triangle's boundary polygon (a corner or a seam cut), or a pole centroid.
#[derive(Debug, Clone, Copy)]
struct PolyPoint {
    /// Index into the source vertices (mesh-b vertices, then cuts, then centroids).
    src: u32,
    chart: u16,
    u: f32,
    v: f32,
    kind: PointKind,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PointKind {
    Corner,
    Cut,
    Centroid,
}

/// Builds the output mesh from mesh-b (`positions`, `triangles`, closed and outward) and the
/// mesh-a it came from: transfers sweep coordinates, cuts the seam, maps to the atlas, and fills
/// normals and tangents.
///
/// Fails with [`Error::Geometry`] when mesh-a or mesh-b is empty.
pub fn build_uv_mesh(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    mesh_a: &SweepMesh,
) -> Result<Mesh> {
    if triangles.is_empty() {
        return Err(Error::Geometry("uv: mesh-b has no triangle".into()));
    }
    // Transfer the sweep coordinates.
    let lookup = SweepLookup::new(mesh_a)?;
    let mut coords: Vec<SweepCoord> = positions.iter().map(|&p| lookup.coord_at(p)).collect();
    let parts = ChartLookups::cells(mesh_a);
    let charts = ChartLookups::new(mesh_a, &parts);
    merge_lumps(positions, triangles, &mut coords, &charts)?;
    let normals = vertex_normals(positions, triangles);
    let foreign = foreign_coords(positions, triangles, &coords, &charts)?;

    // Source vertices: mesh-b's, then seam cuts (keyed by edge), then pole centroids. Room
    // for them and for the output's seam and chart-border duplicates is made up front (the
    // capacities change no output; a growth past them is a copy, as before).
    let extra = positions.len() / 16 + 64;
    let mut src_pos: Vec<Vec3> = Vec::with_capacity(positions.len() + extra);
    src_pos.extend_from_slice(positions);
    let mut src_nrm: Vec<Vec3> = normals;
    src_nrm.reserve(extra);
    let mut cuts: FastMap<(u32, u32), PolyPoint> = FastMap::default();
    let mut out = Builder {
        foreign,
        primary: vec![u32::MAX; positions.len()],
        src: Vec::with_capacity(positions.len() + 2 * extra),
        uvs: Vec::with_capacity(positions.len() + 2 * extra),
        indices: Vec::with_capacity(3 * triangles.len() + 6 * extra),
        ..Builder::default()
    };
    let mut poly: Vec<PolyPoint> = Vec::with_capacity(8);
    for tri in triangles {
        poly.clear();
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let ca = coords[a as usize];
            poly.push(PolyPoint {
                src: a,
                chart: ca.chart,
                u: ca.u,
                v: ca.v,
                kind: PointKind::Corner,
            });
            let cb = coords[b as usize];
            if ca.chart == cb.chart && (ca.u - cb.u).abs() >= 0.5 {
                let key = (a.min(b), a.max(b));
                let cut = *cuts.entry(key).or_insert_with(|| {
                    // Computed from the edge in canonical order, so both triangles agree bit for bit.
                    let (lo, hi) = (coords[key.0 as usize], coords[key.1 as usize]);
                    let u_hi = unwrap(hi.u, lo.u);
                    let seam = if u_hi > lo.u { 1.0 } else { 0.0 };
                    let t = ((seam - lo.u) / (u_hi - lo.u)).clamp(CUT_MARGIN, 1.0 - CUT_MARGIN);
                    let (p0, p1) = (src_pos[key.0 as usize], src_pos[key.1 as usize]);
                    let (n0, n1) = (src_nrm[key.0 as usize], src_nrm[key.1 as usize]);
                    src_pos.push(p0 + (p1 - p0) * t);
                    src_nrm.push((n0 + (n1 - n0) * t).try_normalize().unwrap_or(n0));
                    PolyPoint {
                        src: src_pos.len() as u32 - 1,
                        chart: lo.chart,
                        u: 0.0,
                        v: lo.v + (hi.v - lo.v) * t,
                        kind: PointKind::Cut,
                    }
                });
                poly.push(cut);
            }
        }
        let mut cut_at = [0usize; 3];
        let mut cuts_n = 0;
        for (i, p) in poly.iter().enumerate() {
            if p.kind == PointKind::Cut {
                cut_at[cuts_n] = i;
                cuts_n += 1;
            }
        }
        match cuts_n {
            0 => out.piece(&poly),
            2 => {
                let (i, j) = (cut_at[0], cut_at[1]);
                out.piece(&poly[i..=j]);
                let mut other = [poly[0]; MAX_PIECE];
                let mut n = 0;
                for &p in poly[j..].iter().chain(&poly[..=i]) {
                    other[n] = p;
                    n += 1;
                }
                out.piece(&other[..n]);
            }
            _ => {
                // Winds around a pole: fan from the centroid.
                let centre: Vec3 =
                    poly.iter().map(|p| src_pos[p.src as usize]).sum::<Vec3>() / poly.len() as f32;
                let normal: Vec3 = poly.iter().map(|p| src_nrm[p.src as usize]).sum::<Vec3>();
                src_pos.push(centre);
                src_nrm.push(normal.try_normalize().unwrap_or(Vec3::Z));
                let c = PolyPoint {
                    src: src_pos.len() as u32 - 1,
                    chart: poly[0].chart,
                    u: 0.0,
                    v: 0.0,
                    kind: PointKind::Centroid,
                };
                for k in 0..poly.len() {
                    out.piece(&[c, poly[k], poly[(k + 1) % poly.len()]]);
                }
            }
        }
    }
    Ok(out.finish(&src_pos, &src_nrm))
}

/// Most a merged lump's triangle may be denser (3D area over UV area) than its parent chart's
/// median triangle ([`merge_lumps`]): a guard against a projection that collapses, far above
/// the few triangles at a crease that come out 3–8 times as dense.
const LUMP_DENSITY: f32 = 12.0;

/// Each chart's part of mesh-a ([`chart_part`]) and its [`SweepLookup`], built when first asked
/// for and shared by [`merge_lumps`] and [`foreign_coords`] (a part and its grid are built at
/// most once an item, whatever the number of patches and joins that need them).
struct ChartLookups<'a> {
    mesh_a: &'a SweepMesh,
    parts: &'a [OnceCell<SweepMesh>],
    lookups: Vec<OnceCell<Option<SweepLookup<'a>>>>,
}

impl<'a> ChartLookups<'a> {
    /// One empty cell per chart of `mesh_a`, for [`ChartLookups::new`].
    fn cells(mesh_a: &SweepMesh) -> Vec<OnceCell<SweepMesh>> {
        let charts = mesh_a.sweep.iter().map(|c| c.chart as usize + 1).max();
        (0..charts.unwrap_or(0)).map(|_| OnceCell::new()).collect()
    }

    fn new(mesh_a: &'a SweepMesh, parts: &'a [OnceCell<SweepMesh>]) -> Self {
        ChartLookups {
            mesh_a,
            parts,
            lookups: (0..parts.len()).map(|_| OnceCell::new()).collect(),
        }
    }

    /// The lookup over `chart`'s own triangles of mesh-a, or `None` when it has none.
    fn get(&self, chart: u16) -> Result<Option<&SweepLookup<'a>>> {
        let Some(cell) = self.lookups.get(chart as usize) else {
            return Ok(None);
        };
        if let Some(lookup) = cell.get() {
            return Ok(lookup.as_ref());
        }
        let parts: &'a [OnceCell<SweepMesh>] = self.parts;
        let part = parts[chart as usize].get_or_init(|| chart_part(self.mesh_a, chart));
        let lookup = if part.triangles.is_empty() {
            None
        } else {
            Some(SweepLookup::new(part)?)
        };
        Ok(cell.get_or_init(|| lookup).as_ref())
    }
}

/// No index: a mesh-b vertex outside the region [`merge_lumps`] works on. Its per-vertex marks
/// (the vertex's index in the region) are reset after each patch, so they cost no pass over the
/// mesh.
const NONE: u32 = u32::MAX;

/// Moves the skin of each branch that is a *lump* on its parent (a growth: a dome standing out of
/// the body) into the parent's chart, so that the parent's texels cover it and a lesion on the
/// parent runs on over the lump instead of stopping at the join (the species' ageing texture is
/// shared by every variant, and the join's place differs from variant to variant, so a cut there
/// could never be tied across in the ageing grid). Each connected patch of a branch's chart is
/// taken alone (a buried tube's chart also wins small islands where the body dips below it): its
/// vertices start from their nearest point on the parent's own tube, as a join's foreign
/// corners do ([`foreign_coords`]), and are relaxed with the parent's vertices around them
/// ([`relax`], tried again with a larger region or about the pole where it nearly fits,
/// [`RELAX_TRIES`]). A patch is merged only when every triangle touching what moved keeps its
/// orientation in the parent's chart (`u` unwrapped), none reaches a pole, and none is more than
/// [`LUMP_DENSITY`] times as dense as the parent's median; otherwise (a leg or fork, a carrot's,
/// folds onto its join) it keeps its own chart. Charts and patches in ascending order (a lump on
/// a merged lump follows it into the body).
///
/// Cost: a patch visits only the triangles around it (per-vertex triangle rows), the parent's
/// lookup is built once ([`ChartLookups`]), the parent's median density is computed again
/// only after a merge has changed the coordinates, and a patch whose first try misses by more
/// than [`RETRY_MOST`] triangles (a fork) gets no other.
fn merge_lumps(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    coords: &mut [SweepCoord],
    lookups: &ChartLookups,
) -> Result<()> {
    let charts: BTreeSet<u16> = coords.iter().map(|c| c.chart).filter(|&c| c != 0).collect();
    if charts.is_empty() {
        return Ok(());
    }
    let (tri_start, tri_of) = compressed_rows(
        positions.len(),
        triangles
            .iter()
            .enumerate()
            .flat_map(|(t, tri)| tri.iter().map(move |&v| (v as usize, t as u32))),
    );
    // The triangles around `ids`, ascending (the order the whole-mesh scans had).
    let around = |ids: &mut dyn Iterator<Item = u32>, out: &mut Vec<u32>| {
        out.clear();
        for i in ids {
            out.extend_from_slice(
                &tri_of[tri_start[i as usize] as usize..tri_start[i as usize + 1] as usize],
            );
        }
        out.sort_unstable();
        out.dedup();
    };
    let mut local = vec![NONE; positions.len()];
    let mut tris: Vec<u32> = Vec::new();
    let mut stats: BTreeMap<u16, Option<ChartStats>> = BTreeMap::new();
    for chart in charts {
        for patch in patches(triangles, coords, chart) {
            // The parent: the chart most of its foreign neighbours lie on.
            around(&mut patch.iter().copied(), &mut tris);
            let mut votes: BTreeMap<u16, usize> = BTreeMap::new();
            for &t in &tris {
                for o in triangles[t as usize].map(|i| coords[i as usize].chart) {
                    if o != chart {
                        *votes.entry(o).or_default() += 1;
                    }
                }
            }
            let Some((&parent, _)) = votes
                .iter()
                .max_by_key(|&(c, n)| (*n, std::cmp::Reverse(*c)))
            else {
                continue;
            };
            let Some(lookup) = lookups.get(parent)? else {
                continue;
            };
            let start: Vec<(u32, SweepCoord)> = patch
                .iter()
                .map(|&i| (i, lookup.coord_at(positions[i as usize])))
                .collect();
            let parent_stats = *stats
                .entry(parent)
                .or_insert_with(|| chart_stats(positions, triangles, coords, parent));
            let mut merged = false;
            let mut moved = Vec::new();
            // The first fit whose conformal spread did not fit, kept while larger regions try.
            let mut fallback: Option<Vec<(u32, SweepCoord)>> = None;
            let mean_v = start.iter().map(|m| m.1.v).sum::<f32>() / start.len().max(1) as f32;
            for (n, &(rings, polar)) in RELAX_TRIES.iter().enumerate() {
                if polar && fallback.is_some() {
                    break;
                }
                let plane = if polar {
                    Plane::Polar(mean_v > 0.5)
                } else {
                    Plane::Chart
                };
                moved.clear();
                moved.extend_from_slice(&start);
                for &(i, _) in &moved {
                    local[i as usize] = 0;
                }
                // The parent's vertices within `rings` edges of the patch move too: next to
                // the crease their own coordinates fold as well.
                for _ in 0..rings {
                    around(&mut moved.iter().map(|m| m.0), &mut tris);
                    let mut ring: Vec<u32> = Vec::new();
                    for &t in &tris {
                        for i in triangles[t as usize] {
                            let c = &coords[i as usize];
                            if local[i as usize] == NONE && c.chart == parent && !is_pole(c) {
                                ring.push(i);
                            }
                        }
                    }
                    ring.sort_unstable();
                    ring.dedup();
                    for i in ring {
                        local[i as usize] = 0;
                        moved.push((i, coords[i as usize]));
                    }
                }
                moved.sort_unstable_by_key(|m| m.0);
                for (k, &(i, _)) in moved.iter().enumerate() {
                    local[i as usize] = k as u32;
                }
                around(&mut moved.iter().map(|m| m.0), &mut tris);
                relax(
                    positions, triangles, &tris, coords, &mut moved, &mut local, plane,
                );
                let bad = parent_stats.map_or(usize::MAX, |s| {
                    misfits(
                        positions, triangles, &tris, coords, &moved, &local, parent, s,
                    )
                });
                merged = bad == 0;
                // The projection squeezes a lump's walls towards its foot: spread out
                // conformally ([`conform`]), kept where it still fits; where it does not, the
                // next try's larger region gets the chance, this fit kept in case none does.
                if let (true, Plane::Chart, Some(s)) = (merged, plane, parent_stats) {
                    let mut spread = moved.clone();
                    if conform(positions, triangles, &tris, coords, &mut spread, &local)
                        && misfits(
                            positions, triangles, &tris, coords, &spread, &local, parent, s,
                        ) == 0
                    {
                        moved = spread;
                    } else {
                        if fallback.is_none() {
                            fallback = Some(moved.clone());
                        }
                        merged = false;
                    }
                }
                for &t in &tris {
                    for i in triangles[t as usize] {
                        local[i as usize] = NONE;
                    }
                }
                if merged || (n == 0 && bad > RETRY_MOST) {
                    break;
                }
            }
            if let (false, Some(f)) = (merged, fallback) {
                moved = f;
                merged = true;
            }
            if merged {
                for (i, c) in moved {
                    coords[i as usize] = c;
                }
                // Every chart's triangles may have changed (the patch's and the parent's).
                stats.clear();
            }
        }
    }
    Ok(())
}

/// The connected patches of `chart`'s vertices (joined by triangle edges), each sorted, in
/// order of their first vertex.
fn patches(triangles: &[[u32; 3]], coords: &[SweepCoord], chart: u16) -> Vec<Vec<u32>> {
    let mut root: Vec<u32> = (0..coords.len() as u32).collect();
    fn find(root: &mut [u32], mut i: u32) -> u32 {
        while root[i as usize] != i {
            root[i as usize] = root[root[i as usize] as usize];
            i = root[i as usize];
        }
        i
    }
    for t in triangles {
        for e in 0..3 {
            let (a, b) = (t[e], t[(e + 1) % 3]);
            if coords[a as usize].chart == chart && coords[b as usize].chart == chart {
                let (ra, rb) = (find(&mut root, a), find(&mut root, b));
                root[ra.max(rb) as usize] = ra.min(rb);
            }
        }
    }
    let mut out: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for i in 0..coords.len() as u32 {
        if coords[i as usize].chart == chart {
            let r = find(&mut root, i);
            out.entry(r).or_default().push(i);
        }
    }
    out.into_values().collect()
}

/// A chart's orientation and density over mesh-b's triangles in it, for [`misfits`].
#[derive(Debug, Clone, Copy)]
struct ChartStats {
    /// The sign most of the chart's triangles have in UV (`u` unwrapped).
    sign: f32,
    /// [`LUMP_DENSITY`] times the median triangle's density (3D area over UV area).
    limit: f32,
}

/// Signed UV area (`u` unwrapped to the first corner) and 3D area of triangle `t` with corner
/// coordinates `c`, or `None` when a corner is off `chart` or on a pole.
fn signed_area(
    positions: &[Vec3],
    c: [SweepCoord; 3],
    t: &[u32; 3],
    chart: u16,
) -> Option<(f32, f32)> {
    if c.iter().any(|c| c.chart != chart || is_pole(c)) {
        return None;
    }
    let u0 = c[0].u;
    let q = c.map(|c| Vec2::new(unwrap(c.u, u0), c.v));
    let p = t.map(|i| positions[i as usize]);
    Some((
        0.5 * (q[1] - q[0]).perp_dot(q[2] - q[0]),
        0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length(),
    ))
}

/// [`ChartStats`] of `chart` over its triangles off the poles, or `None` when it has none (or
/// as many of each orientation).
fn chart_stats(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    coords: &[SweepCoord],
    chart: u16,
) -> Option<ChartStats> {
    let mut density: Vec<f32> = Vec::new();
    let mut sign = 0.0f32;
    for t in triangles {
        if let Some((uv, area)) = signed_area(positions, t.map(|i| coords[i as usize]), t, chart)
            && uv != 0.0
        {
            sign += uv.signum();
            density.push(area / uv.abs());
        }
    }
    if density.is_empty() || sign == 0.0 {
        return None;
    }
    let mid = density.len() / 2;
    let (_, median, _) = density.select_nth_unstable_by(mid, f32::total_cmp);
    Some(ChartStats {
        sign: sign.signum(),
        limit: LUMP_DENSITY * *median,
    })
}

/// How many triangles of `tris` (those touching the `moved` coordinates, in chart `parent`;
/// `local` gives each moved vertex's index in `moved`) the moved coordinates leave flipped
/// against the parent's own triangles, on a pole or more than [`LUMP_DENSITY`] times as dense
/// as the parent's median triangle (0: the patch fits).
#[allow(clippy::too_many_arguments)]
fn misfits(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    tris: &[u32],
    coords: &[SweepCoord],
    moved: &[(u32, SweepCoord)],
    local: &[u32],
    parent: u16,
    stats: ChartStats,
) -> usize {
    let at = |i: u32| match moved.get(local[i as usize] as usize) {
        Some(&(_, c)) => c,
        None => coords[i as usize],
    };
    tris.iter()
        .filter(|&&t| {
            let t = &triangles[t as usize];
            !signed_area(positions, t.map(at), t, parent)
                .is_some_and(|(uv, area)| uv * stats.sign > 0.0 && area / uv.abs() <= stats.limit)
        })
        .count()
}

/// Gauss–Seidel sweeps of [`relax`] (a lump has a few hundred vertices, about 15 across).
const RELAX_SWEEPS: usize = 400;

/// The tries [`merge_lumps`] relaxes a patch in, in order, until one fits: how many rings of
/// the parent's vertices around it move with it, and whether [`relax`] averages in the
/// azimuthal [`Plane`] about the nearer pole instead of the chart's `(u, v)`. Only a patch the
/// first try leaves with at most [`RETRY_MOST`] misfit triangles gets the others. The first
/// alone left the misshapen tomato's lobe in its own chart on 4 of seeds 0-63 at deformity
/// 0.5 and 8 at 1, each with 1-5 triangles still flipped where the fixed ring ran too close to
/// the crease (more rings open them: seeds 14, 16, 46, 52 at 0.5, 49, 51 at 1), or near a pole
/// where a row of `u` is a few millimetres around (the polar plane: seed 23 at 1).
const RELAX_TRIES: [(usize, bool); 6] = [
    (2, false),
    (4, false),
    (6, false),
    (2, true),
    (4, true),
    (6, true),
];

/// Most triangles that may misfit after [`merge_lumps`]' first try for it to try again with
/// more rings or in the polar plane ([`RELAX_TRIES`]): a lobe that nearly fits leaves 1-5, a
/// carrot's fork folding onto its join hundreds (which keeps its own chart at the cost of one
/// try, as before).
const RETRY_MOST: usize = 8;

/// The plane [`relax`] averages in: the chart's own `(u, v)` (`u` unwrapped), or an azimuthal
/// one about a pole (`v`'s distance from it as the radius, `u` a turn around it), where rings
/// close to the pole are short instead of a whole row of `u` wide.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Plane {
    /// `(u, v)` as they are.
    Chart,
    /// About the pole at `v` = 0 (`false`) or 1 (`true`).
    Polar(bool),
}

impl Plane {
    /// `(u, v)` (`u` unwrapped) to the plane.
    fn to(self, u: f32, v: f32) -> Vec2 {
        match self {
            Plane::Chart => Vec2::new(u, v),
            Plane::Polar(top) => {
                let r = if top { 1.0 - v } else { v };
                let (s, c) = libm::sincosf(std::f32::consts::TAU * u);
                Vec2::new(r * c, r * s)
            }
        }
    }

    /// The plane back to `(u, v)` (`u` in any turn).
    fn from(self, q: Vec2) -> Vec2 {
        match self {
            Plane::Chart => q,
            Plane::Polar(top) => {
                let r = q.length();
                let u = libm::atan2f(q.y, q.x) / std::f32::consts::TAU;
                Vec2::new(u, if top { 1.0 - r } else { r })
            }
        }
    }
}

/// Untangles a lump's nearest-point projection into its parent's chart with the local
/// averaging of Tutte's embedding (Tutte 1963; Floater 1997): the parent's vertices around the
/// moved ones stay where they are, and a moved vertex goes to the mean of its neighbours (`u`
/// unwrapped to the first moved vertex), so that the projection's folds at the crease open out
/// (a fixed ring that is convex in the chart admits an embedding without a flipped triangle;
/// [`merge_lumps`] checks the result). Only where the projection went wrong: each sweep moves
/// the free corners of the triangles that are flipped or more than half [`LUMP_DENSITY`] times
/// as dense as the region's median, with two rings of free neighbours around them, until none
/// is left or [`RELAX_SWEEPS`] have run. The averaging is in `plane` (the chart's `(u, v)`, or
/// the azimuthal plane about a pole, where a vertex near it has neighbours on every side
/// instead of across a whole row of `u`).
///
/// `moved` is sorted by vertex, `local` holds each moved vertex's index in it, and `tris` are
/// the triangles touching them in ascending order; the fixed corners get the next indices in
/// `local`, in the order of `tris` (the caller resets them).
fn relax(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    tris: &[u32],
    coords: &[SweepCoord],
    moved: &mut [(u32, SweepCoord)],
    local: &mut [u32],
    plane: Plane,
) {
    let Some(&(_, first)) = moved.first() else {
        return;
    };
    let to_plane = |c: &SweepCoord| plane.to(unwrap(c.u, first.u), c.v);
    // Free vertices (the lump's) first, then the fixed ring, each with its neighbours.
    let mut uv: Vec<Vec2> = moved.iter().map(|(_, c)| to_plane(c)).collect();
    let free = uv.len();
    let mut edges: Vec<(usize, usize)> = Vec::with_capacity(3 * tris.len());
    let mut region: Vec<[usize; 3]> = Vec::with_capacity(tris.len());
    let mut areas: Vec<f32> = Vec::with_capacity(tris.len());
    for &t in tris {
        let t = triangles[t as usize];
        let k = t.map(|i| {
            if local[i as usize] == NONE {
                let c = coords[i as usize];
                local[i as usize] = uv.len() as u32;
                uv.push(to_plane(&c));
            }
            local[i as usize] as usize
        });
        for e in 0..3 {
            let (a, b) = (k[e], k[(e + 1) % 3]);
            edges.push((a.min(b), a.max(b)));
        }
        region.push(k);
        let p = t.map(|i| positions[i as usize]);
        areas.push((p[1] - p[0]).cross(p[2] - p[0]).length());
    }
    edges.sort_unstable();
    edges.dedup();
    let mut nb: Vec<Vec<usize>> = vec![Vec::new(); free];
    for &(a, b) in &edges {
        if a < free {
            nb[a].push(b);
        }
        if b < free {
            nb[b].push(a);
        }
    }
    let area = |uv: &[Vec2], t: &[usize; 3]| (uv[t[1]] - uv[t[0]]).perp_dot(uv[t[2]] - uv[t[0]]);
    let sign: f32 = region
        .iter()
        .map(|t| area(&uv, t).signum())
        .sum::<f32>()
        .signum();
    // Too dense: past half the limit [`misfits`] holds a merged lump to, against the median here.
    let mut density: Vec<f32> = region
        .iter()
        .zip(&areas)
        .map(|(t, a)| a / area(&uv, t).abs().max(f32::MIN_POSITIVE))
        .collect();
    let dense = if density.is_empty() {
        0.0
    } else {
        let mid = density.len() / 2;
        0.5 * LUMP_DENSITY * *density.select_nth_unstable_by(mid, f32::total_cmp).1
    };
    let mut bad = vec![false; free];
    let mut grown = vec![false; free];
    for _ in 0..RELAX_SWEEPS {
        bad.iter_mut().for_each(|b| *b = false);
        let mut any = false;
        for (t, a) in region.iter().zip(&areas) {
            let uv_area = area(&uv, t);
            if uv_area * sign <= 0.0 || *a > dense * uv_area.abs() {
                for &k in t.iter().filter(|&&k| k < free) {
                    bad[k] = true;
                    any = true;
                }
            }
        }
        if !any {
            break;
        }
        // The flipped triangles' free corners and their free neighbours move to their
        // neighbours' mean.
        for _ in 0..2 {
            for a in 0..free {
                grown[a] = bad[a] || nb[a].iter().any(|&b| b < free && bad[b]);
            }
            std::mem::swap(&mut bad, &mut grown);
        }
        for a in 0..free {
            if bad[a] {
                uv[a] = nb[a].iter().map(|&b| uv[b]).sum::<Vec2>() / nb[a].len().max(1) as f32;
            }
        }
    }
    for ((_, c), q) in moved.iter_mut().zip(&uv) {
        let q = plane.from(*q);
        c.u = q.x.rem_euclid(1.0).min(1.0 - f32::EPSILON);
        c.v = q.y.clamp(0.0, 1.0);
    }
}

/// Gauss–Seidel sweeps of [`conform`] at most (it stops earlier once no vertex moves by
/// [`CONFORM_TOLERANCE`]).
const CONFORM_SWEEPS: usize = 300;

/// A sweep of [`conform`] whose largest move is below this share of the region's mean edge
/// (in the plane) ends it.
const CONFORM_TOLERANCE: f32 = 1e-4;

/// Spreads a merged lump's coordinates (`moved`, sorted by vertex; `local` holds each one's
/// index in it) over the region they span as a discrete harmonic map with Floater's
/// mean-value weights (Floater 2003, from the skin's 3D angles and edges), the corners of
/// `tris` outside `moved` fixed: in a plane where the parent's chart is scaled to millimetres
/// (the mean first fundamental form of the parent's own triangles in `tris`, `u` unwrapped),
/// so the map is near conformal on the skin. The nearest-point projection [`merge_lumps`]
/// starts from squeezes a lump's walls into its foot (texels stretched down the wall: the
/// misshapen tomato's band p90 at deformity 0.5, seed 25, 1.88 merged, 1.57 with its lobe in a
/// chart of its own, 1.53 spread); a harmonic map of a rotationally symmetric dome on its foot
/// is the conformal one, its texels square (its density falls towards the crest instead).
/// `false` (nothing changed) where the parent's scale cannot be measured.
fn conform(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    tris: &[u32],
    coords: &[SweepCoord],
    moved: &mut [(u32, SweepCoord)],
    local: &[u32],
) -> bool {
    let Some(&(_, first)) = moved.first() else {
        return false;
    };
    let free = moved.len();
    let index = |i: u32| -> Option<usize> {
        let k = local[i as usize] as usize;
        (k < free && moved[k].0 == i).then_some(k)
    };
    let parent = moved
        .iter()
        .find(|m| coords[m.0 as usize].chart == m.1.chart)
        .map(|m| m.1.chart);
    // The fixed corners, after the free ones.
    let mut fixed: Vec<u32> = tris
        .iter()
        .flat_map(|&t| triangles[t as usize])
        .filter(|&i| index(i).is_none())
        .collect();
    fixed.sort_unstable();
    fixed.dedup();
    let at = |i: u32| -> usize {
        index(i).unwrap_or_else(|| free + fixed.binary_search(&i).expect("a corner of tris"))
    };
    let coord = |k: usize| -> SweepCoord {
        if k < free {
            moved[k].1
        } else {
            coords[fixed[k - free] as usize]
        }
    };
    let plain = |c: SweepCoord| Vec2::new(unwrap(c.u, first.u), c.v);
    // The parent's metric: mean of `JᵀJ` over its own triangles, weighted by 3D area.
    let (mut g, mut weight) = ([0.0f64; 3], 0.0f64);
    for &t in tris {
        let tri = triangles[t as usize];
        let c = tri.map(|i| coords[i as usize]);
        if parent.is_none_or(|p| c.iter().any(|c| c.chart != p || is_pole(c))) {
            continue;
        }
        let q = c.map(plain);
        let p = tri.map(|i| positions[i as usize]);
        let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
        let det = d1.perp_dot(d2);
        if det.abs() < 1e-12 {
            continue;
        }
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let pu = (e1 * d2.y - e2 * d1.y) / det;
        let pv = (e2 * d1.x - e1 * d2.x) / det;
        let a = f64::from(e1.cross(e2).length());
        if !(pu.is_finite() && pv.is_finite() && a > 0.0) {
            continue;
        }
        g[0] += a * f64::from(pu.dot(pu));
        g[1] += a * f64::from(pu.dot(pv));
        g[2] += a * f64::from(pv.dot(pv));
        weight += a;
    }
    if weight <= 0.0 {
        return false;
    }
    let g = g.map(|x| x / weight);
    // Cholesky `G = RᵀR`, R = [[a, b], [0, c]]: the plane point is `R (u, v)`.
    let ra = g[0].sqrt();
    let rb = g[1] / ra;
    let rc2 = g[2] - rb * rb;
    if !(ra.is_finite() && ra > 0.0 && rc2.is_finite() && rc2 > 0.0) {
        return false;
    }
    let (ra, rb, rc) = (ra as f32, rb as f32, rc2.sqrt() as f32);
    let to = |q: Vec2| Vec2::new(ra * q.x + rb * q.y, rc * q.y);
    let from = |x: Vec2| {
        let v = x.y / rc;
        Vec2::new((x.x - rb * v) / ra, v)
    };
    let mut uv: Vec<Vec2> = (0..free + fixed.len())
        .map(|k| to(plain(coord(k))))
        .collect();
    // Mean-value weights: per triangle corner, `tan(θ/2) / |edge|` onto its two edges.
    let mut nb: Vec<Vec<(usize, f32)>> = vec![Vec::new(); free];
    for &t in tris {
        let tri = triangles[t as usize];
        let k = tri.map(at);
        let p = tri.map(|i| positions[i as usize]);
        for c in 0..3 {
            if k[c] >= free {
                continue;
            }
            let (a, b) = ((c + 1) % 3, (c + 2) % 3);
            let (e1, e2) = (p[a] - p[c], p[b] - p[c]);
            let (l1, l2) = (e1.length(), e2.length());
            let half = e1.cross(e2).length() / (l1 * l2 + e1.dot(e2)).max(f32::MIN_POSITIVE);
            if !(half.is_finite() && l1 > 0.0 && l2 > 0.0) {
                return false;
            }
            nb[k[c]].push((k[a], half / l1));
            nb[k[c]].push((k[b], half / l2));
        }
    }
    let edge = {
        let (mut sum, mut count) = (0.0f32, 0usize);
        for (a, row) in nb.iter().enumerate() {
            for &(b, _) in row {
                sum += (uv[a] - uv[b]).length();
                count += 1;
            }
        }
        sum / count.max(1) as f32
    };
    for _ in 0..CONFORM_SWEEPS {
        let mut most = 0.0f32;
        for a in 0..free {
            let (mut sum, mut w) = (Vec2::ZERO, 0.0f32);
            for &(b, x) in &nb[a] {
                sum += uv[b] * x;
                w += x;
            }
            if w > 0.0 {
                let q = sum / w;
                most = most.max((q - uv[a]).length());
                uv[a] = q;
            }
        }
        if most < CONFORM_TOLERANCE * edge {
            break;
        }
    }
    for ((_, c), x) in moved.iter_mut().zip(&uv) {
        let q = from(*x);
        c.u = q.x.rem_euclid(1.0).min(1.0 - f32::EPSILON);
        c.v = q.y.clamp(0.0, 1.0);
    }
    true
}

/// For every mesh-b vertex that shares a triangle with a vertex of another chart, its sweep
/// coordinates in that other chart: from the nearest point on the chart's own part of mesh-a (a
/// lookup over that chart's triangles alone, built for the charts that need one). Keyed by
/// (vertex, chart); a `BTreeMap` so nothing depends on hash order.
fn foreign_coords(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    coords: &[SweepCoord],
    lookups: &ChartLookups,
) -> Result<BTreeMap<(u32, u16), SweepCoord>> {
    let mut wanted: BTreeSet<(u16, u32)> = BTreeSet::new();
    for t in triangles {
        for &a in t {
            for &b in t {
                let (ca, cb) = (coords[a as usize].chart, coords[b as usize].chart);
                if ca != cb {
                    wanted.insert((cb, a));
                }
            }
        }
    }
    let mut out = BTreeMap::new();
    for (chart, v) in wanted {
        if let Some(lookup) = lookups.get(chart)? {
            out.insert((v, chart), lookup.coord_at(positions[v as usize]));
        }
    }
    Ok(out)
}

/// The vertices and triangles of mesh-a on one chart (its tubes are separate components).
fn chart_part(mesh_a: &SweepMesh, chart: u16) -> SweepMesh {
    let mut map = vec![u32::MAX; mesh_a.positions.len()];
    let mut part = SweepMesh::default();
    for t in &mesh_a.triangles {
        if t.iter().any(|&i| mesh_a.sweep[i as usize].chart != chart) {
            continue;
        }
        let tri = t.map(|i| {
            if map[i as usize] == u32::MAX {
                map[i as usize] = part.positions.len() as u32;
                part.positions.push(mesh_a.positions[i as usize]);
                part.sweep.push(mesh_a.sweep[i as usize]);
            }
            map[i as usize]
        });
        part.triangles.push(tri);
    }
    part
}

/// Output vertices deduplicated by (source vertex, UV), and the triangle list.
#[derive(Default)]
struct Builder {
    /// Coordinates of vertices in the charts of their foreign neighbours ([`foreign_coords`]).
    foreign: BTreeMap<(u32, u16), SweepCoord>,
    /// Per source vertex, its first output vertex (most have only one).
    primary: Vec<u32>,
    /// The other (source, UV) duplicates: seams, chart borders, poles.
    keys: FastMap<(u32, [u32; 2]), u32>,
    src: Vec<u32>,
    uvs: Vec<[f32; 2]>,
    indices: Vec<u32>,
}

impl Builder {
    /// Adds a convex polygon that does not cross the seam, fanned from its first point.
    fn piece(&mut self, pts: &[PolyPoint]) {
        if pts
            .iter()
            .all(|p| p.kind == PointKind::Corner && p.chart == pts[0].chart)
        {
            // Most pieces: corners of one chart (what the general case below gives them).
            self.plain_piece(pts);
            return;
        }
        // Majority chart among corners and cuts (ties: the smaller id).
        let mut chart = pts[0].chart;
        let mut best = 0usize;
        for p in pts.iter().filter(|p| p.kind != PointKind::Centroid) {
            let n = pts
                .iter()
                .filter(|q| q.kind != PointKind::Centroid && q.chart == p.chart)
                .count();
            if n > best || (n == best && p.chart < chart) {
                best = n;
                chart = p.chart;
            }
        }
        let reference = pts
            .iter()
            .find(|p| p.kind == PointKind::Corner && p.chart == chart)
            .map(|p| p.u)
            .unwrap_or(0.5);
        // A cut takes the side of the seam where the piece's corners lie on average.
        let (sum, n) = pts
            .iter()
            .filter(|p| p.kind == PointKind::Corner && p.chart == chart)
            .fold((0.0f32, 0u32), |(s, n), p| {
                (s + unwrap(p.u, reference), n + 1)
            });
        let cut_u = if n > 0 && sum / n as f32 > 0.5 {
            1.0
        } else {
            0.0
        };
        // Chart coordinates of the points of this chart; the others take their mean.
        let mut local = [Vec2::ZERO; MAX_PIECE];
        let mut known = [false; MAX_PIECE];
        let (mut sum, mut n) = (Vec2::ZERO, 0u32);
        for (k, p) in pts.iter().enumerate() {
            let l = match p.kind {
                PointKind::Corner if p.chart != chart => match self.foreign.get(&(p.src, chart)) {
                    Some(c) => {
                        Vec2::new(unwrap(c.u, reference).clamp(0.0, 1.0), c.v.clamp(0.0, 1.0))
                    }
                    None => continue,
                },
                _ if p.chart != chart => continue,
                PointKind::Corner => Vec2::new(unwrap(p.u, reference).clamp(0.0, 1.0), p.v),
                PointKind::Cut => Vec2::new(cut_u, p.v),
                PointKind::Centroid => continue,
            };
            local[k] = l;
            known[k] = true;
            sum += l;
            n += 1;
        }
        let mean = if n == 0 {
            Vec2::new(reference, pts[0].v)
        } else {
            sum / n as f32
        };
        let rect = chart_rect(chart);
        let mut ids = [0u32; MAX_PIECE];
        for (k, p) in pts.iter().enumerate() {
            let l = if known[k] { local[k] } else { mean };
            ids[k] = self.vertex(p.src, rect.to_atlas(l.x, l.y));
        }
        let ids = &ids[..pts.len()];
        for i in 1..ids.len() - 1 {
            self.indices
                .extend_from_slice(&[ids[0], ids[i], ids[i + 1]]);
        }
    }

    /// [`Self::piece`] of corners all on one chart: the chart is theirs, the first corner's `u`
    /// the reference, no point takes the mean.
    fn plain_piece(&mut self, pts: &[PolyPoint]) {
        let rect = chart_rect(pts[0].chart);
        let reference = pts[0].u;
        let mut ids = [0u32; MAX_PIECE];
        for (id, p) in ids.iter_mut().zip(pts) {
            let l = Vec2::new(unwrap(p.u, reference).clamp(0.0, 1.0), p.v);
            *id = self.vertex(p.src, rect.to_atlas(l.x, l.y));
        }
        let ids = &ids[..pts.len()];
        for i in 1..ids.len() - 1 {
            self.indices
                .extend_from_slice(&[ids[0], ids[i], ids[i + 1]]);
        }
    }

    fn vertex(&mut self, src: u32, uv: [f32; 2]) -> u32 {
        let next = self.src.len() as u32;
        if self.primary.len() <= src as usize {
            self.primary.resize(src as usize + 1, u32::MAX);
        }
        let p = self.primary[src as usize];
        if p == u32::MAX {
            self.primary[src as usize] = next;
            self.src.push(src);
            self.uvs.push(uv);
            return next;
        }
        if self.uvs[p as usize].map(f32::to_bits) == uv.map(f32::to_bits) {
            return p;
        }
        let id = *self.keys.entry((src, uv.map(f32::to_bits))).or_insert(next);
        if id == next {
            self.src.push(src);
            self.uvs.push(uv);
        }
        id
    }

    /// Positions, normals and tangents from the source vertices; tangents accumulated per source
    /// vertex so seam duplicates share them.
    fn finish(self, src_pos: &[Vec3], src_nrm: &[Vec3]) -> Mesh {
        let mut tan = vec![Vec3::ZERO; src_pos.len()];
        let mut bit = vec![Vec3::ZERO; src_pos.len()];
        for t in self.indices.chunks_exact(3) {
            let s = [t[0], t[1], t[2]].map(|i| self.src[i as usize] as usize);
            let uv = [t[0], t[1], t[2]].map(|i| Vec2::from(self.uvs[i as usize]));
            let Some((tu, tv)) = face_tangents(s.map(|k| src_pos[k]), uv) else {
                continue;
            };
            for &k in &s {
                tan[k] += tu;
                bit[k] += tv;
            }
        }
        let frames: Vec<[f32; 4]> = (0..src_pos.len())
            .map(|k| tangent_frame(src_nrm[k], tan[k], bit[k]))
            .collect();
        Mesh {
            positions: self
                .src
                .iter()
                .map(|&s| src_pos[s as usize].to_array())
                .collect(),
            normals: self
                .src
                .iter()
                .map(|&s| src_nrm[s as usize].to_array())
                .collect(),
            tangents: self.src.iter().map(|&s| frames[s as usize]).collect(),
            uvs: self.uvs,
            indices: self.indices,
            parts: Vec::new(),
        }
    }
}

/// A triangle's `∂p/∂u` and `∂p/∂v` directions from its corners and UVs (Lengyel 2001), each
/// scaled by its area for accumulating at its vertices; `None` when its UVs are degenerate.
///
/// Inlined into its loops: called, its corners went through the stack as 12-byte stores read
/// back by 16-byte loads, which stall store forwarding (5 % of a spawn's worker samples for 2 %
/// of its instructions).
#[inline(always)]
pub(super) fn face_tangents(p: [Vec3; 3], uv: [Vec2; 3]) -> Option<(Vec3, Vec3)> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det.abs() < 1e-20 {
        return None;
    }
    let area = e1.cross(e2).length();
    let tu = ((e1 * d2.y - e2 * d1.y) / det).normalize_or_zero() * area;
    let tv = ((e2 * d1.x - e1 * d2.x) / det).normalize_or_zero() * area;
    Some((tu, tv))
}

/// A vertex's glTF tangent from its normal and accumulated `∂p/∂u`, `∂p/∂v`: `∂p/∂u` made
/// orthogonal to the normal (any orthonormal vector when it vanishes), the bitangent's sign in
/// `w`.
#[inline]
pub(super) fn tangent_frame(n: Vec3, tan: Vec3, bit: Vec3) -> [f32; 4] {
    let t = (tan - n * n.dot(tan))
        .try_normalize()
        .unwrap_or_else(|| n.any_orthonormal_vector());
    let w = if n.cross(t).dot(bit) < 0.0 { -1.0 } else { 1.0 };
    [t.x, t.y, t.z, w]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::surface::synthetic::ellipsoid;

    /// Points a little outside a UV sphere get the analytic `u` (the sweep's φ) and `v`.
    #[test]
    fn transfer_matches_the_sphere_parametrisation() {
        let a = ellipsoid(Vec3::ZERO, Vec3::splat(0.04), 84, 42, 0);
        let l = SweepLookup::new(&a).unwrap();
        for i in 0..5000 {
            let phi = i as f32 * 0.0087;
            let theta = 0.3 + (i as f32 * 0.00051) % 2.5;
            let p = Vec3::new(
                libm::sinf(theta) * libm::cosf(phi),
                -libm::cosf(theta),
                -libm::sinf(theta) * libm::sinf(phi),
            ) * 0.0416;
            let c = l.coord_at(p);
            let u = (phi / std::f32::consts::TAU).rem_euclid(1.0);
            let du = (c.u - u).abs().min(1.0 - (c.u - u).abs());
            assert!(du < 0.002, "u {} for {u} at {p}", c.u);
            assert!(
                (c.v - theta / std::f32::consts::PI).abs() < 0.01,
                "v {} at {p}",
                c.v
            );
            assert!((0.0..1.0).contains(&c.u));
        }
        // Above a pole, u follows the direction around it.
        let near = |phi: f32| {
            l.coord_at(Vec3::new(
                0.0005 * libm::cosf(phi),
                -0.042,
                -0.0005 * libm::sinf(phi),
            ))
        };
        for k in 0..8 {
            let phi = 0.1 + k as f32 * 0.7;
            let u = near(phi).u;
            let want = phi / std::f32::consts::TAU;
            assert!(
                (u - want).abs() < 0.02,
                "u {u} around the pole, want {want}"
            );
        }
    }

    /// A dome standing out of a flat parent chart (a lump merged into its body), its coordinates
    /// the nearest-point projection [`merge_lumps`] starts from: [`conform`] spreads them so its
    /// texels are near square (median anisotropy over the dome 1.17 projected, 1.05 after), in a
    /// chart scaled unevenly (`u` 100 mm a turn, `v` 50 mm), none flipped.
    #[test]
    fn a_merged_lumps_walls_spread_out_square() {
        let (n, h) = (41usize, 0.001f32);
        let (foot, sphere) = (0.010f32, 0.0125f32);
        let (girth, length) = (0.1f32, 0.05f32);
        let mut positions = Vec::new();
        let mut coords = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let (x, y) = ((j as f32 - 20.0) * h, (i as f32 - 20.0) * h);
                let r2 = x * x + y * y;
                let dome = r2 < foot * foot;
                let z = if dome {
                    (sphere * sphere - r2).sqrt() - (sphere * sphere - foot * foot).sqrt()
                } else {
                    0.0
                };
                positions.push(Vec3::new(x, y, z));
                coords.push(SweepCoord {
                    chart: if dome { 1 } else { 0 },
                    u: 0.5 + x / girth,
                    v: 0.5 + y / length,
                });
            }
        }
        let mut triangles = Vec::new();
        for i in 0..n - 1 {
            for j in 0..n - 1 {
                let a = (i * n + j) as u32;
                let (b, c, d) = (a + 1, a + n as u32, a + n as u32 + 1);
                triangles.push([a, b, d]);
                triangles.push([a, d, c]);
            }
        }
        // The dome and two rings of the parent around it move (as `merge_lumps` takes them).
        let reach = foot + 2.5 * h;
        let mut moved: Vec<(u32, SweepCoord)> = (0..positions.len())
            .filter(|&k| positions[k].truncate().length() < reach)
            .map(|k| {
                (
                    k as u32,
                    SweepCoord {
                        chart: 0,
                        ..coords[k]
                    },
                )
            })
            .collect();
        moved.sort_unstable_by_key(|m| m.0);
        let mut local = vec![NONE; positions.len()];
        for (k, m) in moved.iter().enumerate() {
            local[m.0 as usize] = k as u32;
        }
        let tris: Vec<u32> = (0..triangles.len() as u32)
            .filter(|&t| {
                triangles[t as usize]
                    .iter()
                    .any(|&i| local[i as usize] != NONE)
            })
            .collect();
        // Median anisotropy (and the least signed UV area) over the dome's triangles.
        let measure = |moved: &[(u32, SweepCoord)]| -> (f32, f32) {
            let at = |i: u32| match local[i as usize] {
                NONE => coords[i as usize],
                k => moved[k as usize].1,
            };
            let (mut aniso, mut least) = (Vec::new(), f32::INFINITY);
            for t in &triangles {
                let p = t.map(|i| positions[i as usize]);
                let q = t.map(|i| {
                    let c = at(i);
                    Vec2::new(c.u * girth, c.v * length)
                });
                let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
                least = least.min(d1.perp_dot(d2));
                if !t.iter().all(|&i| coords[i as usize].chart == 1) {
                    continue;
                }
                // The surface's edges in the triangle's own plane, against the UV's.
                let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
                let x = e1.normalize();
                let y = e1.cross(e2).cross(e1).normalize();
                let s = [
                    Vec2::new(e1.dot(x), e1.dot(y)),
                    Vec2::new(e2.dot(x), e2.dot(y)),
                ];
                // J maps the surface's frame to UV: J s_k = d_k.
                let det = s[0].perp_dot(s[1]);
                let inv = [
                    Vec2::new(s[1].y, -s[0].y) / det,
                    Vec2::new(-s[1].x, s[0].x) / det,
                ];
                let col0 = d1 * inv[0].x + d2 * inv[0].y;
                let col1 = d1 * inv[1].x + d2 * inv[1].y;
                let (a, b, c) = (col0.dot(col0), col0.dot(col1), col1.dot(col1));
                let disc = (0.25 * (a - c) * (a - c) + b * b).sqrt();
                let (hi, lo) = (0.5 * (a + c) + disc, 0.5 * (a + c) - disc);
                aniso.push((hi / lo).sqrt());
            }
            aniso.sort_by(f32::total_cmp);
            (aniso[aniso.len() / 2], least)
        };
        let (before, _) = measure(&moved);
        assert!(before > 1.15, "the projection's median anisotropy {before}");
        assert!(conform(
            &positions, &triangles, &tris, &coords, &mut moved, &local
        ));
        let (after, least) = measure(&moved);
        assert!(after < 1.07, "median anisotropy {before} -> {after}");
        assert!(least > 0.0, "a triangle flipped ({least})");
    }

    /// The grid search finds the vertex a scan of every vertex finds (lowest index on ties), for
    /// points on, near, inside, outside and far from mesh-a, with repeated positions (as seams
    /// have) so that ties occur.
    #[test]
    fn nearest_vertex_is_the_brute_force_nearest() {
        use rand::{Rng, SeedableRng};
        let mut a = ellipsoid(
            Vec3::new(0.01, 0.0, -0.02),
            Vec3::new(0.04, 0.05, 0.03),
            36,
            18,
            0,
        );
        for i in (0..a.positions.len()).step_by(7) {
            a.positions.push(a.positions[i]);
            a.sweep.push(a.sweep[i]);
        }
        let l = SweepLookup::new(&a).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for i in 0..4000 {
            let q = a.positions[rng.random_range(0..a.positions.len())];
            let scale = [0.0, 0.002, 0.01, 0.05][rng.random_range(0..4)];
            let jitter = Vec3::new(rng.random(), rng.random(), rng.random()) - Vec3::splat(0.5);
            let p = if i % 2 == 0 {
                q + jitter * scale * 2.0
            } else {
                q * rng.random_range(0.2..3.0f32)
            };
            let want = (0..a.positions.len() as u32)
                .min_by(|&x, &y| {
                    let d = |v: u32| a.positions[v as usize].distance_squared(p);
                    d(x).total_cmp(&d(y)).then(x.cmp(&y))
                })
                .unwrap();
            assert_eq!(l.nearest_vertex(p), want, "point {i} {p}");
        }
    }

    /// [`round`] is `f32::round` bit for bit: halves both ways, values either side of them,
    /// signed zeros, tiny and huge values, infinities and NaN.
    #[test]
    fn the_polar_plane_maps_back_to_its_coordinates() {
        for top in [false, true] {
            let plane = Plane::Polar(top);
            for (u, v) in [(0.1f32, 0.05f32), (0.6, 0.3), (-0.2, 0.97), (0.95, 0.5)] {
                let q = plane.to(u, v);
                let r = if top { 1.0 - v } else { v };
                assert!((q.length() - r).abs() < 1e-6, "{u} {v} {top}: {q}");
                let back = plane.from(q);
                let du = (back.x - u).rem_euclid(1.0);
                assert!(du.min(1.0 - du) < 1e-5, "{u} {v} {top}: {back}");
                assert!((back.y - v).abs() < 1e-6, "{u} {v} {top}: {back}");
            }
        }
        assert_eq!(
            Plane::Chart.from(Plane::Chart.to(0.3, 0.4)),
            Vec2::new(0.3, 0.4)
        );
    }

    #[test]
    fn round_matches_std() {
        let mut xs: Vec<f32> = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1e-30,
            -1e-30,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            4_194_303.5,
            1e30,
            -1e30,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        // One unit in the last place larger or smaller in magnitude.
        let ulp = |x: f32, k: i32| f32::from_bits(x.to_bits().wrapping_add_signed(k));
        for i in -4000..4000 {
            let h = i as f32 + 0.5;
            xs.extend([
                h,
                ulp(h, 1),
                ulp(h, -1),
                i as f32 * 0.0137,
                i as f32 * 977.3,
            ]);
        }
        for x in xs {
            assert_eq!(round(x).to_bits(), x.round().to_bits(), "round of {x:e}");
        }
    }

    #[test]
    fn normals_of_a_tetrahedron_point_outwards() {
        let p = [
            Vec3::new(1.0, 1.0, 1.0),
            Vec3::new(-1.0, -1.0, 1.0),
            Vec3::new(-1.0, 1.0, -1.0),
            Vec3::new(1.0, -1.0, -1.0),
        ];
        let t = [[0, 1, 3], [0, 2, 1], [0, 3, 2], [1, 2, 3]];
        for (n, q) in vertex_normals(&p, &t).iter().zip(&p) {
            assert!(n.dot(q.normalize()) > 0.99, "{n} at {q}");
        }
    }
}
