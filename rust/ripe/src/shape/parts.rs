//! # Parts: stalks and sepals as closed swept tubes beside the skin
//!
//! ```text
//! sampled parts + body tube ──► centre lines and sections per part instance
//!                           ──► closed tubes (rings, seam column, end fans) in the part's atlas region
//!                           ──► appended to every LOD that keeps them, one index range each
//! ```
//!
//! * **Stalks** are generalized cylinders (Bloomenthal's swept tubes, as the body) along a
//!   circular arc: they start `embed` below where the end's axis meets the LOD's skin (a carved
//!   cavity's bottom; Möller–Trumbore as below; less where the skin's far side is within twice
//!   that), inside the flesh so they look attached, leave along the end's axis leaned by
//!   `tilt`, bend by `bend` in the lean's plane,
//!   and flare (or narrow) to `tip_scale` over the last fifth. Several stalks (a carrot's crown)
//!   stand on a ring of radius `spread`, each leaning outward.
//! * **Sepals** follow the skin: the centre line walks the body tube's meridian from the pole at
//!   the sepal's azimuth (through the cavity when there is one), is shifted along the end's axis
//!   onto the skin itself (the median over its rings of the first crossing of that axis with the
//!   LOD's skin triangles, Möller and Trumbore's ray–triangle test, 1997: the metaball skin
//!   stands 2–4 mm off the tube, most at the bottom of a basin, which buried an apple's 3–5 mm
//!   sepals whole), lies half a thickness above it and curls away from it by `curl` towards the tip. A
//!   converging calyx (an apple's closed eye) runs the other way: rooted on the basin's rim, its
//!   tips point to the pole, so the curl raises them over the eye's centre. The section is a flat
//!   ellipse, widest at a third of the length and closing to a point.
//! * Every instance is one closed, outward, 2-manifold tube of sphere topology: `m` vertices a
//!   ring plus a duplicated seam column, a fan at each end. UVs: `u` around the section, `v` from
//!   base (0) to tip (1), inside the kind's atlas region ([`crate::atlas::part_rect`]).
//! * LODs keep the parts that matter at their size: stalks on every LOD (fewer vertices a ring
//!   further down the chain), sepals while the LOD's triangle target is at least
//!   [`CALYX_MIN_LOD_TRIANGLES`].

use glam::Vec3;

use super::sample::{SampledPart, Skeleton};
use super::sweep::Tube;
use crate::atlas::{ChartRect, part_rect};
use crate::mesh::{Mesh, PartKind, PartRange};
use crate::{Error, Result};

/// Smallest LOD triangle target that still gets sepals.
pub const CALYX_MIN_LOD_TRIANGLES: u32 = 1000;

/// Radius (m) around a stalk's foot of the skin triangles searched for where it roots.
const STALK_PATCH: f32 = 0.015;
/// Crossings nearer than this (m) below a stalk's root point are the skin it roots on, not its
/// far side.
const STALK_FAR_SIDE: f32 = 1e-4;

/// One part instance ready to append: vertex attributes and local triangle indices.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PartMesh {
    /// What it is (its atlas region).
    pub kind: Option<PartKind>,
    /// Positions in metres.
    pub positions: Vec<[f32; 3]>,
    /// Unit outward normals.
    pub normals: Vec<[f32; 3]>,
    /// Tangents along `+u`, bitangent sign in `w`.
    pub tangents: Vec<[f32; 4]>,
    /// Atlas UVs.
    pub uvs: Vec<[f32; 2]>,
    /// Triangles (indices into this part's vertices), counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

/// One ring of a part's tube.
#[derive(Debug, Clone, Copy)]
struct Ring {
    centre: Vec3,
    t: Vec3,
    n: Vec3,
    b: Vec3,
    rx: f32,
    ry: f32,
}

/// Tessellation of a part at one LOD.
#[derive(Debug, Clone, Copy)]
pub struct Detail {
    /// Vertices around a stalk.
    pub stalk_ring: usize,
    /// Rings along a stalk.
    pub stalk_rings: usize,
    /// Whether sepals are kept.
    pub sepals: bool,
}

impl Detail {
    /// The detail for LOD `level` whose triangle target is `target`.
    pub fn for_lod(level: usize, target: u32) -> Detail {
        let (stalk_ring, stalk_rings) = match level {
            0 => (10, 10),
            1 => (8, 6),
            _ => (6, 4),
        };
        Detail {
            stalk_ring,
            stalk_rings,
            sepals: target >= CALYX_MIN_LOD_TRIANGLES,
        }
    }
}

/// Builds every part instance of the skeleton at `detail`, in preset order (a part with `count`
/// instances gives `count` meshes).
///
/// `skin` is the LOD's skin (positions and triangle indices) that sepals lie on; an empty one
/// leaves them on the body tube.
pub fn build_parts(
    skel: &Skeleton,
    body: &Tube,
    detail: Detail,
    skin: (&[[f32; 3]], &[u32]),
) -> Result<Vec<PartMesh>> {
    let mut out = Vec::new();
    for part in &skel.parts {
        match *part {
            SampledPart::Cavity { .. } => {}
            SampledPart::Stalk {
                end,
                count,
                length,
                radius,
                bend,
                tilt,
                tip_scale,
                spread,
                embed,
                azimuth,
            } => {
                let (pole, axis) = body.end_pole(end);
                let (e1, e2) = axis.any_orthonormal_pair();
                let near = SkinPatch::around(skin, pole, spread + STALK_PATCH);
                for k in 0..count {
                    let az = azimuth + k as f32 * std::f32::consts::TAU / count as f32;
                    let side = e1 * libm::cosf(az) + e2 * libm::sinf(az);
                    let on_tube = if count > 1 {
                        pole + side * spread
                    } else {
                        pole
                    };
                    // Rooted on the skin, not on the tube: where the end's axis through the
                    // stalk's foot meets the LOD's skin (a carved cavity's bottom lies about
                    // 2 mm above the tube's pole, so the stalk sank that much deeper than
                    // `embed` and stood that much shorter than `length`).
                    let base = on_tube + axis * near.height(on_tube, axis);
                    let embed = near.embed_within(base, axis, embed);
                    let rings = stalk_rings(
                        base, axis, side, length, radius, bend, tilt, tip_scale, embed, detail,
                    );
                    out.push(tube_mesh(&rings, detail.stalk_ring, PartKind::Stalk)?);
                }
            }
            SampledPart::Calyx {
                end,
                count,
                length,
                width,
                thickness,
                curl,
                start,
                phase,
                converge,
            } => {
                if !detail.sepals {
                    continue;
                }
                let near = SkinPatch::around(skin, body.end_pole(end).0, start + length + 0.02);
                for k in 0..count {
                    let u = (phase / std::f32::consts::TAU + k as f32 / count as f32).fract();
                    let shape = SepalShape {
                        length,
                        width,
                        thickness,
                        curl,
                        start,
                        converge,
                    };
                    let rings = sepal_rings(body, &near, end, u, &shape);
                    out.push(tube_mesh(&rings, 6, PartKind::Calyx)?);
                }
            }
        }
    }
    Ok(out)
}

/// Rings of a stalk along its arc (see the module doc).
#[allow(clippy::too_many_arguments)]
fn stalk_rings(
    base: Vec3,
    axis: Vec3,
    side: Vec3,
    length: f32,
    radius: f32,
    bend: f32,
    tilt: f32,
    tip_scale: f32,
    embed: f32,
    detail: Detail,
) -> Vec<Ring> {
    // The lean and the bend turn the direction from `axis` towards `side`.
    let dir_at = |angle: f32| axis * libm::cosf(angle) + side * libm::sinf(angle);
    let binormal = axis.cross(side).normalize_or(axis.any_orthonormal_vector());
    let total = embed + length;
    let n = detail.stalk_rings.max(3);
    let mut rings = Vec::with_capacity(n + 1);
    let mut p = base - axis * embed;
    let steps = 8 * n;
    let ds = total / steps as f32;
    let mut s = 0.0f32;
    for i in 0..=steps {
        // Straight along the axis inside the flesh, then the lean eases in and the bend grows.
        let out = ((s - embed) / length.max(1e-9)).clamp(0.0, 1.0);
        let t = dir_at(tilt * smoothstep(0.0, 0.2, out) + bend * out);
        if i % 8 == 0 {
            let f = s / total;
            let flare = smoothstep(0.8, 1.0, f);
            let r = radius * (1.0 + (tip_scale - 1.0) * flare);
            let nrm = binormal.cross(t).normalize_or(side);
            rings.push(Ring {
                centre: p,
                t,
                n: nrm,
                b: t.cross(nrm),
                rx: r,
                ry: r,
            });
        }
        p += t * ds;
        s += ds;
    }
    rings
}

/// The sampled sizes of a calyx's sepals.
struct SepalShape {
    length: f32,
    width: f32,
    thickness: f32,
    curl: f32,
    start: f32,
    converge: bool,
}

/// Rings of one sepal on the skin at azimuth `u` (see the module doc).
fn sepal_rings(body: &Tube, skin: &SkinPatch, end: usize, u: f32, s: &SepalShape) -> Vec<Ring> {
    let SepalShape {
        length,
        width,
        thickness,
        curl,
        start,
        converge,
    } = *s;
    let total = body.meridian_length().max(1e-6);
    let v_at = |d: f32| {
        let f = (d / total).clamp(0.0, 0.49);
        if end == 0 { f } else { 1.0 - f }
    };
    let n = 8usize;
    let du = 1e-3f32;
    // The point on the tube, the meridian direction and the outward normal at fraction `f`.
    let place = |f: f32| {
        // Base to tip: away from the pole, or (converging) from the rim towards it.
        let d = if converge {
            start + length * (1.0 - f)
        } else {
            start + length * f
        };
        let v = v_at(d);
        let p = body.point(u, v);
        let outward = (body.point(u, v_at(d + 5e-4)) - body.point(u, v_at((d - 5e-4).max(0.0))))
            .normalize_or(Vec3::Y);
        let around = body.point(u + du, v) - body.point(u - du, v);
        // The sweep's e_u × e_v points outwards; `outward` (away from the pole) runs with v at
        // the start, against it at the end.
        let e_v = if end == 0 { outward } else { -outward };
        let along = if converge { -outward } else { outward };
        (p, along, around, around.cross(e_v).normalize_or(Vec3::Y))
    };
    // One shift for the whole sepal, along the end's axis: the median over its rings of how far
    // the skin lies above the tube that way. A rigid shift keeps the sepal's tube as regular as
    // on the tube; offsets along the normals of a basin narrower than the offset crossed and
    // turned sepals inside out.
    let axis = body.end_pole(end).1;
    let mut heights: Vec<f32> = (0..=n)
        .map(|i| {
            let (p, _, _, _) = place(i as f32 / n as f32);
            skin.height(p, axis)
        })
        .collect();
    heights.sort_by(f32::total_cmp);
    let shift = axis * heights[n / 2];
    (0..=n)
        .map(|i| {
            let f = i as f32 / n as f32;
            let (p, along, around, normal) = place(f);
            let lift = 0.5 * thickness + 1e-4 + 0.5 * length * libm::sinf(curl) * f * f * f;
            // Widest at a third, closing to a narrow tip.
            let w = width
                * 0.5
                * (0.35 + 0.65 * libm::sinf(std::f32::consts::PI * (0.25 + 0.75 * f)).max(0.0));
            let w = w.max(0.12 * width);
            let t = (along + normal * (1.5 * libm::sinf(curl) * f * f)).normalize_or(along);
            let side = normal.cross(t).normalize_or(around.normalize_or(Vec3::X));
            Ring {
                centre: p + shift + normal * lift,
                t,
                n: side,
                b: t.cross(side),
                rx: w,
                ry: 0.5 * thickness,
            }
        })
        .collect()
}

/// The skin triangles near a part, for finding where the skin lies above the body tube.
struct SkinPatch {
    triangles: Vec<[Vec3; 3]>,
}

impl SkinPatch {
    /// The triangles of `skin` with a corner within `radius` of `centre`.
    fn around(skin: (&[[f32; 3]], &[u32]), centre: Vec3, radius: f32) -> SkinPatch {
        let (positions, indices) = skin;
        let at = |i: u32| {
            positions
                .get(i as usize)
                .map_or(Vec3::splat(f32::INFINITY), |p| Vec3::from(*p))
        };
        let triangles = indices
            .chunks_exact(3)
            .map(|t| [at(t[0]), at(t[1]), at(t[2])])
            .filter(|t| t.iter().any(|p| p.distance(centre) <= radius))
            .collect();
        SkinPatch { triangles }
    }

    /// How deep below `base`, a point on the skin, a stalk may reach along `-axis`: `embed`,
    /// or less where the skin's far side lies within twice that (the stalk's root stays in the
    /// flesh, half-way through at most).
    fn embed_within(&self, base: Vec3, axis: Vec3, embed: f32) -> f32 {
        let far = self
            .triangles
            .iter()
            .filter_map(|t| ray_triangle(base, -axis, t))
            .filter(|&h| h > STALK_FAR_SIDE)
            .fold(f32::INFINITY, f32::min);
        embed.min(0.5 * far)
    }

    /// How far along the unit `normal` from `p` the skin lies: the nearest crossing of the ray
    /// with a patch triangle, in either direction, preferring the outward one (0 when there is
    /// none).
    fn height(&self, p: Vec3, normal: Vec3) -> f32 {
        let (mut out, mut back) = (f32::INFINITY, f32::NEG_INFINITY);
        for t in &self.triangles {
            if let Some(h) = ray_triangle(p, normal, t) {
                if h >= 0.0 {
                    out = out.min(h);
                } else {
                    back = back.max(h);
                }
            }
        }
        if out.is_finite() {
            out
        } else if back.is_finite() {
            back
        } else {
            0.0
        }
    }
}

/// Möller–Trumbore: the signed distance along `d` from `o` to triangle `t`, if the line meets it.
fn ray_triangle(o: Vec3, d: Vec3, t: &[Vec3; 3]) -> Option<f32> {
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let q = d.cross(e2);
    let det = e1.dot(q);
    if det.abs() < 1e-14 {
        return None;
    }
    let inv = 1.0 / det;
    let s = o - t[0];
    let u = s.dot(q) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let r = s.cross(e1);
    let v = d.dot(r) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    Some(e2.dot(r) * inv)
}

fn smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// A closed tube through `rings` with `m` vertices a ring, a seam column and end fans.
fn tube_mesh(rings: &[Ring], m: usize, kind: PartKind) -> Result<PartMesh> {
    if rings.len() < 2 || m < 3 {
        return Err(Error::Geometry(
            "parts: a part needs 2 rings of 3 vertices".into(),
        ));
    }
    let rect: ChartRect = part_rect(kind);
    let mut out = PartMesh {
        kind: Some(kind),
        ..PartMesh::default()
    };
    let last = rings.len() - 1;
    let v_of = |i: usize| 0.05 + 0.9 * i as f32 / last as f32;
    let first = rings[0];
    let tip = rings[last];
    // Start fan centre, slightly domed.
    push(
        &mut out,
        first.centre - first.t * 0.3 * first.rx.min(first.ry),
        -first.t,
        first.n,
        rect.to_atlas(0.5, 0.0),
    );
    for (i, r) in rings.iter().enumerate() {
        let mut seam = Vec3::ZERO;
        for j in 0..=m {
            let th = (j % m) as f32 * std::f32::consts::TAU / m as f32;
            let (c, s) = (libm::cosf(th), libm::sinf(th));
            let p = if j == m {
                seam
            } else {
                r.centre + r.n * (r.rx * c) + r.b * (r.ry * s)
            };
            if j == 0 {
                seam = p;
            }
            let normal =
                (r.n * (c / r.rx.max(1e-9)) + r.b * (s / r.ry.max(1e-9))).normalize_or(r.n);
            let tangent = (r.b * (r.ry * c) - r.n * (r.rx * s)).normalize_or(r.b);
            out.positions.push(p.to_array());
            out.normals.push(normal.to_array());
            out.tangents.push([tangent.x, tangent.y, tangent.z, 1.0]);
            out.uvs.push(rect.to_atlas(j as f32 / m as f32, v_of(i)));
        }
    }
    push(
        &mut out,
        tip.centre + tip.t * 0.3 * tip.rx.min(tip.ry),
        tip.t,
        tip.n,
        rect.to_atlas(0.5, 1.0),
    );
    let cols = (m + 1) as u32;
    let at = |i: usize, j: usize| 1 + i as u32 * cols + j as u32;
    let end = out.positions.len() as u32 - 1;
    for j in 0..m {
        out.indices.extend([0, at(0, j + 1), at(0, j)]);
    }
    for i in 0..last {
        for j in 0..m {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            out.indices.extend([a, b, c, a, c, d]);
        }
    }
    for j in 0..m {
        out.indices.extend([at(last, j), at(last, j + 1), end]);
    }
    if out.positions.iter().flatten().any(|x| !x.is_finite()) {
        return Err(Error::Geometry(
            "parts: a part has a non-finite vertex".into(),
        ));
    }
    Ok(out)
}

fn push(out: &mut PartMesh, p: Vec3, n: Vec3, t: Vec3, uv: [f32; 2]) {
    out.positions.push(p.to_array());
    out.normals.push(n.normalize_or(Vec3::Y).to_array());
    out.tangents.push([t.x, t.y, t.z, 1.0]);
    out.uvs.push(uv);
}

/// Appends `parts` to `mesh` after its skin, one [`PartRange`] each.
pub fn append_parts(mesh: &mut Mesh, parts: &[PartMesh]) {
    for p in parts {
        let base = mesh.positions.len() as u32;
        let first = mesh.indices.len() as u32;
        mesh.positions.extend_from_slice(&p.positions);
        mesh.normals.extend_from_slice(&p.normals);
        mesh.tangents.extend_from_slice(&p.tangents);
        mesh.uvs.extend_from_slice(&p.uvs);
        mesh.indices.extend(p.indices.iter().map(|i| base + i));
        mesh.parts.push(PartRange {
            kind: p.kind.unwrap_or(PartKind::Stalk),
            first_index: first,
            index_count: p.indices.len() as u32,
        });
    }
}
