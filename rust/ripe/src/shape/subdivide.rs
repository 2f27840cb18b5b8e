//! # Mesh-a refinement (paper §III-A, Fig. 1 steps 3–4)
//!
//! 1. Optional Catmull–Clark subdivision (Catmull and Clark, *Recursively generated B-spline
//!    surfaces on arbitrary topological meshes*, CAD 10(6), 1978) of the mixed quad/triangle
//!    mesh: face points, edge points `(a + b + f₀ + f₁) / 4`, vertex points
//!    `(F + 2R + (n − 3)P) / n`; every face of `k` corners becomes `k` quads.
//! 2. Triangulation of the quads along their shorter diagonal.
//! 3. Edge splitting: every edge longer than `d` is bisected, pass after pass, with red–green
//!    refinement patterns (1, 2 or 3 split edges per triangle). The decision belongs to the edge
//!    (its length), so the two triangles sharing it split it identically and the mesh stays
//!    conforming; midpoints are shared through an edge map (lookups only, so its hasher cannot
//!    change the result).
//!
//! Sweep coordinates follow the vertices: `u` is periodic, so averages unwrap it around the
//! first corner's value; pole vertices (`v` exactly 0 or 1) carry no `u` and are left out of
//! `u` averages.

use glam::Vec3;

use super::fasthash::{FastMap, map_with_capacity};
use super::sweep::QuadMesh;
use super::{SweepCoord, SweepMesh};
use crate::{Error, Limits, Result};

/// Most edge-splitting passes (each halves the longest edges).
const MAX_SPLIT_PASSES: usize = 40;

fn is_pole(c: &SweepCoord) -> bool {
    c.v <= 0.0 || c.v >= 1.0
}

/// The sweep coordinate of a weighted average of corners, unwrapping periodic `u`.
fn average_coord(coords: &[SweepCoord]) -> SweepCoord {
    let chart = coords[0].chart;
    let v = coords.iter().map(|c| c.v).sum::<f32>() / coords.len() as f32;
    let mut reference = None;
    let mut sum = 0.0f32;
    let mut n = 0usize;
    for c in coords.iter().filter(|c| !is_pole(c)) {
        let r = *reference.get_or_insert(c.u);
        let mut u = c.u;
        if u - r > 0.5 {
            u -= 1.0;
        } else if r - u > 0.5 {
            u += 1.0;
        }
        sum += u;
        n += 1;
    }
    let u = if n == 0 {
        0.0
    } else {
        (sum / n as f32).rem_euclid(1.0)
    };
    // rem_euclid can round to exactly 1.0 for tiny negative values.
    let u = if u >= 1.0 { 0.0 } else { u };
    // A face or edge average never sits exactly on a pole.
    let v = if n > 0 {
        v.clamp(f32::MIN_POSITIVE, 1.0 - f32::EPSILON)
    } else {
        v
    };
    SweepCoord { chart, u, v }
}

fn edge_key(a: u32, b: u32) -> (u32, u32) {
    if a < b { (a, b) } else { (b, a) }
}

/// One Catmull–Clark step on a closed mixed mesh; returns quads only.
fn catmull_clark(mesh: &QuadMesh) -> Result<QuadMesh> {
    let faces: Vec<&[u32]> = mesh
        .triangles
        .iter()
        .map(|t| t.as_slice())
        .chain(mesh.quads.iter().map(|q| q.as_slice()))
        .collect();
    let nv = mesh.positions.len();
    for f in &faces {
        if f.iter().any(|&i| i as usize >= nv) {
            return Err(Error::Geometry(
                "subdivide: a face names a missing vertex".into(),
            ));
        }
    }

    // Edges in first-encounter order, with their (up to two) faces.
    let mut edge_id: FastMap<(u32, u32), u32> = map_with_capacity(faces.len() * 2);
    let mut edges: Vec<(u32, u32)> = Vec::new();
    let mut edge_faces: Vec<[u32; 2]> = Vec::new();
    let mut face_edges: Vec<u32> = Vec::with_capacity(faces.len() * 4);
    for (fi, f) in faces.iter().enumerate() {
        for k in 0..f.len() {
            let key = edge_key(f[k], f[(k + 1) % f.len()]);
            let id = *edge_id.entry(key).or_insert_with(|| {
                edges.push(key);
                edge_faces.push([u32::MAX; 2]);
                (edges.len() - 1) as u32
            });
            let slot = &mut edge_faces[id as usize];
            if slot[0] == u32::MAX {
                slot[0] = fi as u32;
            } else {
                slot[1] = fi as u32;
            }
            face_edges.push(id);
        }
    }

    // Face points.
    let face_pts: Vec<Vec3> = faces
        .iter()
        .map(|f| f.iter().map(|&i| mesh.positions[i as usize]).sum::<Vec3>() / f.len() as f32)
        .collect();
    // Edge points.
    let edge_pts: Vec<Vec3> = edges
        .iter()
        .zip(&edge_faces)
        .map(|(&(a, b), fs)| {
            let m = mesh.positions[a as usize] + mesh.positions[b as usize];
            if fs[1] == u32::MAX {
                m * 0.5
            } else {
                (m + face_pts[fs[0] as usize] + face_pts[fs[1] as usize]) * 0.25
            }
        })
        .collect();
    // Vertex points: F (mean adjacent face point), R (mean adjacent edge midpoint).
    let mut f_sum = vec![Vec3::ZERO; nv];
    let mut f_count = vec![0u32; nv];
    for (fi, f) in faces.iter().enumerate() {
        for &i in f.iter() {
            f_sum[i as usize] += face_pts[fi];
            f_count[i as usize] += 1;
        }
    }
    let mut r_sum = vec![Vec3::ZERO; nv];
    let mut valence = vec![0u32; nv];
    for &(a, b) in &edges {
        let mid = (mesh.positions[a as usize] + mesh.positions[b as usize]) * 0.5;
        for i in [a, b] {
            r_sum[i as usize] += mid;
            valence[i as usize] += 1;
        }
    }
    let mut out = QuadMesh {
        positions: Vec::with_capacity(nv + edges.len() + faces.len()),
        sweep: Vec::with_capacity(nv + edges.len() + faces.len()),
        quads: Vec::with_capacity(face_edges.len()),
        triangles: Vec::new(),
        carves: Vec::new(),
    };
    for i in 0..nv {
        let n = valence[i] as f32;
        let p = mesh.positions[i];
        let pos = if valence[i] >= 3 && f_count[i] > 0 {
            let f = f_sum[i] / f_count[i] as f32;
            let r = r_sum[i] / n;
            (f + 2.0 * r + (n - 3.0) * p) / n
        } else {
            p
        };
        out.positions.push(pos);
        out.sweep.push(mesh.sweep[i]);
    }
    for (e, &(a, b)) in edges.iter().enumerate() {
        out.positions.push(edge_pts[e]);
        out.sweep.push(average_coord(&[
            mesh.sweep[a as usize],
            mesh.sweep[b as usize],
        ]));
    }
    let mut corner_coords = Vec::with_capacity(4);
    for (fi, f) in faces.iter().enumerate() {
        out.positions.push(face_pts[fi]);
        corner_coords.clear();
        corner_coords.extend(f.iter().map(|&i| mesh.sweep[i as usize]));
        out.sweep.push(average_coord(&corner_coords));
    }
    let edge_base = nv as u32;
    let face_base = (nv + edges.len()) as u32;
    let mut offset = 0usize;
    for (fi, f) in faces.iter().enumerate() {
        let k = f.len();
        for c in 0..k {
            let e_next = face_edges[offset + c];
            let e_prev = face_edges[offset + (c + k - 1) % k];
            out.quads.push([
                f[c],
                edge_base + e_next,
                face_base + fi as u32,
                edge_base + e_prev,
            ]);
        }
        offset += k;
    }
    Ok(out)
}

/// Splits each quad along its shorter diagonal.
fn triangulate(mesh: &QuadMesh) -> Vec<[u32; 3]> {
    let mut tris = Vec::with_capacity(mesh.triangles.len() + 2 * mesh.quads.len());
    tris.extend_from_slice(&mesh.triangles);
    let p = |i: u32| mesh.positions[i as usize];
    for &[a, b, c, d] in &mesh.quads {
        if p(a).distance_squared(p(c)) <= p(b).distance_squared(p(d)) {
            tris.push([a, b, c]);
            tris.push([a, c, d]);
        } else {
            tris.push([a, b, d]);
            tris.push([b, c, d]);
        }
    }
    tris
}

/// Bisects every edge longer than `d` until none is left.
fn split_long_edges(mut out: SweepMesh, d: f32, limits: &Limits) -> Result<SweepMesh> {
    let d2 = d * d;
    for _ in 0..MAX_SPLIT_PASSES {
        let long = |out: &SweepMesh, a: u32, b: u32| {
            out.positions[a as usize].distance_squared(out.positions[b as usize]) > d2
        };
        if !out
            .triangles
            .iter()
            .any(|t| (0..3).any(|k| long(&out, t[k], t[(k + 1) % 3])))
        {
            return Ok(out);
        }
        let mut mids: FastMap<(u32, u32), u32> = map_with_capacity(out.triangles.len());
        let mut next: Vec<[u32; 3]> = Vec::with_capacity(out.triangles.len() * 2);
        let triangles = std::mem::take(&mut out.triangles);
        for t in triangles {
            let marked = [0, 1, 2].map(|k| long(&out, t[k], t[(k + 1) % 3]));
            let count = marked.iter().filter(|&&m| m).count();
            if count == 0 {
                next.push(t);
                continue;
            }
            match count {
                3 => {
                    let [a, b, c] = t;
                    let ab = midpoint(&mut out, &mut mids, a, b);
                    let bc = midpoint(&mut out, &mut mids, b, c);
                    let ca = midpoint(&mut out, &mut mids, c, a);
                    next.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
                }
                1 => {
                    // Rotate so the split edge is (a, b).
                    let k = marked.iter().position(|&m| m).unwrap_or(0);
                    let [a, b, c] = [t[k], t[(k + 1) % 3], t[(k + 2) % 3]];
                    let ab = midpoint(&mut out, &mut mids, a, b);
                    next.extend([[a, ab, c], [ab, b, c]]);
                }
                _ => {
                    // Rotate so the unsplit edge is (c, a); the quad (a, ab, bc, c) left after
                    // cutting the corner at b is split along its shorter diagonal.
                    let k = (marked.iter().position(|&m| !m).unwrap_or(2) + 1) % 3;
                    let [a, b, c] = [t[k], t[(k + 1) % 3], t[(k + 2) % 3]];
                    let ab = midpoint(&mut out, &mut mids, a, b);
                    let bc = midpoint(&mut out, &mut mids, b, c);
                    next.push([ab, b, bc]);
                    let p = |i: u32| out.positions[i as usize];
                    if p(a).distance_squared(p(bc)) <= p(ab).distance_squared(p(c)) {
                        next.extend([[a, ab, bc], [a, bc, c]]);
                    } else {
                        next.extend([[a, ab, c], [ab, bc, c]]);
                    }
                }
            }
        }
        out.triangles = next;
        Error::check_limit(
            "mesh-a triangles",
            out.triangles.len() as u64,
            limits.max_triangles,
        )?;
    }
    Err(Error::Geometry(format!(
        "subdivide: edges still longer than d = {d} after {MAX_SPLIT_PASSES} passes"
    )))
}

/// The shared midpoint vertex of edge `(a, b)`, created on first use.
fn midpoint(out: &mut SweepMesh, mids: &mut FastMap<(u32, u32), u32>, a: u32, b: u32) -> u32 {
    *mids.entry(edge_key(a, b)).or_insert_with(|| {
        let p = (out.positions[a as usize] + out.positions[b as usize]) * 0.5;
        let c = average_coord(&[out.sweep[a as usize], out.sweep[b as usize]]);
        out.positions.push(p);
        out.sweep.push(c);
        (out.positions.len() - 1) as u32
    })
}

/// Mesh-a refinement: optional Catmull–Clark, triangulation, then every edge longer than `d`
/// split. The result's edges are all at most `d` long.
pub fn subdivide(
    mesh: &QuadMesh,
    catmull_clark_on: bool,
    d: f32,
    limits: &Limits,
) -> Result<SweepMesh> {
    if !(d.is_finite() && d > 0.0) {
        return Err(Error::argument(
            "d",
            format!("must be a finite number > 0 (got {d})"),
        ));
    }
    if mesh.sweep.len() != mesh.positions.len() {
        return Err(Error::Geometry(
            "subdivide: sweep coordinates and positions differ in count".into(),
        ));
    }
    let subdivided;
    let src = if catmull_clark_on {
        Error::check_limit(
            "mesh-a triangles",
            (mesh.quads.len() as u64 * 4 + mesh.triangles.len() as u64 * 3) * 2,
            limits.max_triangles,
        )?;
        subdivided = catmull_clark(mesh)?;
        &subdivided
    } else {
        mesh
    };
    let out = SweepMesh {
        positions: src.positions.clone(),
        sweep: src.sweep.clone(),
        triangles: triangulate(src),
        carves: mesh.carves.clone(),
    };
    split_long_edges(out, d, limits)
}
