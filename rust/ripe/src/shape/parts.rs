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
    build_parts_with(skel, body, detail, skin, &mut PartsMemo::default())
}

/// What [`build_parts_with`] keeps from one LOD of an item to the next: each sepal's points on
/// the body tube, which do not depend on the LOD (only their shift onto the LOD's skin does).
#[derive(Debug, Default)]
pub struct PartsMemo {
    /// Per calyx (by its index in the skeleton's parts) and sepal, [`sepal_points`].
    sepals: Vec<(usize, Vec<Vec<Placed>>)>,
}

/// [`build_parts`] for one LOD of an item whose other LODs pass the same `memo` (made empty
/// for the item, with the same skeleton and body): the same meshes.
pub fn build_parts_with(
    skel: &Skeleton,
    body: &Tube,
    detail: Detail,
    skin: (&[[f32; 3]], &[u32]),
    memo: &mut PartsMemo,
) -> Result<Vec<PartMesh>> {
    // Every part's skin patch on this LOD, found in one pass over the skin.
    let mut specs = Vec::new();
    let patch_of: Vec<usize> = skel
        .parts
        .iter()
        .map(|part| {
            let spec = match *part {
                SampledPart::Cavity { .. } => None,
                SampledPart::Stalk {
                    end, count, spread, ..
                } => {
                    let (pole, axis) = body.end_pole(end);
                    // Two lines a stalk: testing them against every patch triangle costs less
                    // than gridding the patch, unless there are many stalks.
                    let gridded = 2 * count as usize >= GRID_MIN_LINES;
                    Some((pole, spread + STALK_PATCH, axis, gridded))
                }
                SampledPart::Calyx {
                    end,
                    count,
                    length,
                    start,
                    ..
                } => detail.sepals.then(|| {
                    let (pole, axis) = body.end_pole(end);
                    let gridded = SEPAL_RINGS * count as usize >= GRID_MIN_LINES;
                    (pole, start + length + 0.02, axis, gridded)
                }),
            };
            spec.map_or(usize::MAX, |spec| {
                specs.push(spec);
                specs.len() - 1
            })
        })
        .collect();
    let mut patches = SkinPatch::around_all(skin, &specs);
    let mut out = Vec::new();
    for (index, part) in skel.parts.iter().enumerate() {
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
                let near = std::mem::take(&mut patches[patch_of[index]]);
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
                let near = std::mem::take(&mut patches[patch_of[index]]);
                let shape = SepalShape {
                    length,
                    width,
                    thickness,
                    curl,
                    start,
                    converge,
                };
                let at = match memo.sepals.iter().position(|(i, _)| *i == index) {
                    Some(at) => at,
                    None => {
                        let points = (0..count)
                            .map(|k| {
                                let u = (phase / std::f32::consts::TAU + k as f32 / count as f32)
                                    .fract();
                                sepal_points(body, end, u, &shape)
                            })
                            .collect();
                        memo.sepals.push((index, points));
                        memo.sepals.len() - 1
                    }
                };
                for placed in &memo.sepals[at].1 {
                    let rings = sepal_rings(body, &near, end, placed, &shape);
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

/// Rings a sepal has (its base, its tip and the points between).
const SEPAL_RINGS: usize = 9;

/// A sepal's ring on the body tube: the point, the direction base to tip, the tube's direction
/// around and the outward normal.
type Placed = (Vec3, Vec3, Vec3, Vec3);

/// The points of one sepal at azimuth `u` on the body tube, base to tip ([`SEPAL_RINGS`]).
fn sepal_points(body: &Tube, end: usize, u: f32, s: &SepalShape) -> Vec<Placed> {
    let SepalShape {
        length,
        start,
        converge,
        ..
    } = *s;
    let total = body.meridian_length().max(1e-6);
    let v_at = |d: f32| {
        let f = (d / total).clamp(0.0, 0.49);
        if end == 0 { f } else { 1.0 - f }
    };
    let n = SEPAL_RINGS - 1;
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
    (0..=n).map(|i| place(i as f32 / n as f32)).collect()
}

/// Rings of one sepal on the skin, from its points on the body tube ([`sepal_points`]; see the
/// module doc).
fn sepal_rings(
    body: &Tube,
    skin: &SkinPatch,
    end: usize,
    placed: &[Placed],
    s: &SepalShape,
) -> Vec<Ring> {
    let SepalShape {
        length,
        width,
        thickness,
        curl,
        ..
    } = *s;
    let n = placed.len() - 1;
    // One shift for the whole sepal, along the end's axis: the median over its rings of how far
    // the skin lies above the tube that way. A rigid shift keeps the sepal's tube as regular as
    // on the tube; offsets along the normals of a basin narrower than the offset crossed and
    // turned sepals inside out.
    let axis = body.end_pole(end).1;
    let mut heights: Vec<f32> = placed.iter().map(|&(p, ..)| skin.height(p, axis)).collect();
    heights.sort_by(f32::total_cmp);
    let shift = axis * heights[n / 2];
    placed
        .iter()
        .enumerate()
        .map(|(i, &(p, along, around, normal))| {
            let f = i as f32 / n as f32;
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

/// The skin triangles near a part, for finding where the skin lies above the body tube along
/// the end's axis.
#[derive(Default)]
struct SkinPatch {
    triangles: Vec<[Vec3; 3]>,
    /// The axis every ray of this part runs along (either way).
    axis: Vec3,
    /// The triangles gridded across `axis` (none: every line tests every triangle).
    grid: Option<LineGrid>,
}

/// Lines along a patch's axis from which gridding the patch ([`LineGrid`], about as much work
/// as testing four lines against every triangle) costs less than testing each against every
/// triangle: a stalk casts two, a calyx [`SEPAL_RINGS`] a sepal.
const GRID_MIN_LINES: usize = 8;

impl SkinPatch {
    /// The triangles of `skin` with a corner within `radius` of `centre`, gridded across `axis`
    /// when `gridded` (the crossings are the same either way).
    #[cfg(test)]
    fn around(
        skin: (&[[f32; 3]], &[u32]),
        centre: Vec3,
        radius: f32,
        axis: Vec3,
        gridded: bool,
    ) -> SkinPatch {
        let mut patches = Self::around_all(skin, &[(centre, radius, axis, gridded)]);
        patches.pop().unwrap_or_default()
    }

    /// [`Self::around`] for each `(centre, radius, axis, gridded)` of `specs`, in one pass over
    /// the skin's vertices and one over its triangles (each patch's triangles in the skin's
    /// order).
    fn around_all(
        skin: (&[[f32; 3]], &[u32]),
        specs: &[(Vec3, f32, Vec3, bool)],
    ) -> Vec<SkinPatch> {
        let (positions, indices) = skin;
        let at = |i: u32| {
            positions
                .get(i as usize)
                .map_or(Vec3::splat(f32::INFINITY), |p| Vec3::from(*p))
        };
        // Room for an eighth of the skin each (a patch grows by copies past that).
        let room = indices.len() / 24;
        let mut triangles: Vec<Vec<[Vec3; 3]>> =
            specs.iter().map(|_| Vec::with_capacity(room)).collect();
        // Up to 32 patches a pass: per vertex, a bit for each patch it lies within (each
        // vertex's distances once; a vertex has about six triangles).
        let mut near: Vec<u32> = Vec::new();
        for (group, specs) in specs.chunks(32).enumerate() {
            near.clear();
            near.extend(positions.iter().map(|&p| {
                let p = Vec3::from(p);
                specs
                    .iter()
                    .enumerate()
                    .fold(0u32, |m, (j, &(centre, radius, ..))| {
                        m | u32::from(p.distance(centre) <= radius) << j
                    })
            }));
            let near_of = |i: u32| near.get(i as usize).copied().unwrap_or(0);
            for t in indices.chunks_exact(3) {
                let mut m = near_of(t[0]) | near_of(t[1]) | near_of(t[2]);
                while m != 0 {
                    let j = m.trailing_zeros() as usize;
                    m &= m - 1;
                    triangles[32 * group + j].push([at(t[0]), at(t[1]), at(t[2])]);
                }
            }
        }
        triangles
            .into_iter()
            .zip(specs)
            .map(|(triangles, &(_, _, axis, gridded))| {
                let grid = gridded.then(|| LineGrid::new(&triangles, axis));
                SkinPatch {
                    triangles,
                    axis,
                    grid,
                }
            })
            .collect()
    }

    /// Calls `hit` with the signed distance along `d` from `o` of every crossing of that line
    /// with a patch triangle ([`ray_triangle`]). A line along the axis of a gridded patch tests
    /// only the triangles [`LineGrid`] keeps at its foot (the same crossings: the others miss
    /// it); any other line tests every triangle. Callers fold the crossings with `min` / `max`, so their
    /// order does not matter.
    fn crossings(&self, o: Vec3, d: Vec3, mut hit: impl FnMut(f32)) {
        let mut test = |t: &[Vec3; 3]| {
            if let Some(h) = ray_triangle(o, d, t) {
                hit(h);
            }
        };
        match &self.grid {
            Some(grid) if d == self.axis || d == -self.axis => {
                grid.candidates(o, |i| test(&self.triangles[i as usize]));
            }
            _ => self.triangles.iter().for_each(test),
        }
    }

    /// How deep below `base`, a point on the skin, a stalk may reach along `-axis`: `embed`,
    /// or less where the skin's far side lies within twice that (the stalk's root stays in the
    /// flesh, half-way through at most).
    fn embed_within(&self, base: Vec3, axis: Vec3, embed: f32) -> f32 {
        let mut far = f32::INFINITY;
        self.crossings(base, -axis, |h| {
            if h > STALK_FAR_SIDE {
                far = far.min(h);
            }
        });
        embed.min(0.5 * far)
    }

    /// How far along the unit `normal` from `p` the skin lies: the nearest crossing of the ray
    /// with a patch triangle, in either direction, preferring the outward one (0 when there is
    /// none).
    fn height(&self, p: Vec3, normal: Vec3) -> f32 {
        let (mut out, mut back) = (f32::INFINITY, f32::NEG_INFINITY);
        self.crossings(p, normal, |h| {
            if h >= 0.0 {
                out = out.min(h);
            } else {
                back = back.max(h);
            }
        });
        if out.is_finite() {
            out
        } else if back.is_finite() {
            back
        } else {
            0.0
        }
    }
}

/// How far (m) each triangle's projected bounds are widened in [`LineGrid`]: far more than the
/// rounding of [`ray_triangle`]'s barycentric coordinates moves a crossing on a triangle that is
/// not nearly edge-on (about 1e-6 m at a part's scale), so no crossing is lost.
const GRID_MARGIN: f32 = 1e-4;

/// Triangles whose area seen along the axis is below this fraction of `|e1| |e2|` (nearly
/// edge-on to the axis, where the barycentric coordinates' rounding is large) are tested by
/// every line.
const GRID_EDGE_ON: f32 = 0.05;

/// A uniform grid over the plane across an axis, holding each triangle in the cells its
/// projected bounds (widened by [`GRID_MARGIN`]) touch, so that a line along the axis is tested
/// only against the triangles whose bounds hold its foot: a line misses a triangle whose
/// projection does not hold its foot. Nearly edge-on and non-finite triangles are tested by
/// every line.
struct LineGrid {
    across: (Vec3, Vec3),
    min: [f32; 2],
    inv_cell: f32,
    dims: [usize; 2],
    /// Per cell, where its triangles start in `items` (one more entry than cells).
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Triangles every line is tested against.
    always: Vec<u32>,
}

impl LineGrid {
    fn new(triangles: &[[Vec3; 3]], axis: Vec3) -> LineGrid {
        let across = axis.any_orthonormal_pair();
        let project = |p: Vec3| [p.dot(across.0), p.dot(across.1)];
        let mut always = Vec::new();
        let mut boxes: Vec<(u32, [f32; 2], [f32; 2])> = Vec::with_capacity(triangles.len());
        let (mut lo, mut hi) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
        for (i, t) in triangles.iter().enumerate() {
            let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
            let seen = axis.dot(e1.cross(e2)).abs();
            let finite = t.iter().all(|p| p.is_finite());
            if !finite || seen.is_nan() || seen < GRID_EDGE_ON * e1.length() * e2.length() {
                always.push(i as u32);
                continue;
            }
            let (mut a, mut b) = ([f32::INFINITY; 2], [f32::NEG_INFINITY; 2]);
            for p in t.iter().map(|&p| project(p)) {
                for k in 0..2 {
                    a[k] = a[k].min(p[k] - GRID_MARGIN);
                    b[k] = b[k].max(p[k] + GRID_MARGIN);
                    lo[k] = lo[k].min(a[k]);
                    hi[k] = hi[k].max(b[k]);
                }
            }
            boxes.push((i as u32, a, b));
        }
        let mut grid = LineGrid {
            across,
            min: lo,
            inv_cell: 0.0,
            dims: [0, 0],
            starts: vec![0],
            items: Vec::new(),
            always,
        };
        if boxes.is_empty() {
            return grid;
        }
        // About two triangles a cell.
        let (w, h) = ((hi[0] - lo[0]).max(1e-9), (hi[1] - lo[1]).max(1e-9));
        let cell = (w * h / (boxes.len() as f32 / 2.0).max(1.0)).sqrt();
        let dims = [
            ((w / cell).ceil() as usize).clamp(1, 256),
            ((h / cell).ceil() as usize).clamp(1, 256),
        ];
        grid.inv_cell = (dims[0] as f32 / w).min(dims[1] as f32 / h);
        grid.dims = dims;
        let range = |grid: &LineGrid, a: [f32; 2], b: [f32; 2]| {
            let (x0, y0) = grid.cell_of(a);
            let (x1, y1) = grid.cell_of(b);
            (x0..=x1, y0..=y1)
        };
        let mut counts = vec![0u32; dims[0] * dims[1] + 1];
        for &(_, a, b) in &boxes {
            let (xs, ys) = range(&grid, a, b);
            for y in ys {
                for x in xs.clone() {
                    counts[y * dims[0] + x + 1] += 1;
                }
            }
        }
        for c in 1..counts.len() {
            counts[c] += counts[c - 1];
        }
        let mut fill = counts.clone();
        let mut items = vec![0u32; *counts.last().unwrap_or(&0) as usize];
        for &(i, a, b) in &boxes {
            let (xs, ys) = range(&grid, a, b);
            for y in ys {
                for x in xs.clone() {
                    let slot = &mut fill[y * dims[0] + x];
                    items[*slot as usize] = i;
                    *slot += 1;
                }
            }
        }
        grid.starts = counts;
        grid.items = items;
        grid
    }

    /// The cell holding the projected point `q`, clamped into the grid.
    fn cell_of(&self, q: [f32; 2]) -> (usize, usize) {
        // Truncation is `floor` on what is kept (the negative values clamp to 0 both ways), and
        // costs no library call.
        let at = |k: usize| {
            let c = (q[k] - self.min[k]) * self.inv_cell;
            (c.max(0.0) as usize).min(self.dims[k] - 1)
        };
        (at(0), at(1))
    }

    /// Calls `f` with every triangle a line along the axis through `o` may cross.
    fn candidates(&self, o: Vec3, mut f: impl FnMut(u32)) {
        self.always.iter().for_each(|&i| f(i));
        if self.dims[0] == 0 {
            return;
        }
        let q = [o.dot(self.across.0), o.dot(self.across.1)];
        let inside = (0..2).all(|k| {
            q[k] >= self.min[k] && q[k] <= self.min[k] + self.dims[k] as f32 / self.inv_cell
        });
        if !inside {
            // Past every gridded triangle's bounds (or not finite).
            return;
        }
        let (x, y) = self.cell_of(q);
        let c = y * self.dims[0] + x;
        for &i in &self.items[self.starts[c] as usize..self.starts[c + 1] as usize] {
            f(i);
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
    let last = rings.len() - 1;
    // Sized exactly: two fan centres and `m + 1` vertices a ring (the seam twice); `m` fan
    // triangles at each end and two a quad between rings (pushed one by one, the buffers grew
    // by copies).
    let vertices = 2 + rings.len() * (m + 1);
    let mut out = PartMesh {
        kind: Some(kind),
        positions: Vec::with_capacity(vertices),
        normals: Vec::with_capacity(vertices),
        tangents: Vec::with_capacity(vertices),
        uvs: Vec::with_capacity(vertices),
        indices: Vec::with_capacity(6 * m * (last + 1)),
    };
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

#[cfg(test)]
mod tests {
    use glam::Vec3;
    use rand::Rng;

    use super::*;
    use crate::Limits;
    use crate::shape::surface::{build_surface, synthetic::ellipsoid};
    use crate::shape::{SmoothingMode, StageTimings, SurfaceSettings};

    /// Every crossing of `d`'s line through `o` with `patch`'s triangles, tested one by one,
    /// as sorted bit patterns.
    fn every(patch: &SkinPatch, o: Vec3, d: Vec3) -> Vec<u32> {
        let mut h: Vec<u32> = patch
            .triangles
            .iter()
            .filter_map(|t| ray_triangle(o, d, t))
            .map(f32::to_bits)
            .collect();
        h.sort_unstable();
        h
    }

    fn gridded(patch: &SkinPatch, o: Vec3, d: Vec3) -> Vec<u32> {
        let mut h = Vec::new();
        patch.crossings(o, d, |x| h.push(x.to_bits()));
        h.sort_unstable();
        h
    }

    /// Lines along the patch's axis (either way) cross the same triangles at the same distances
    /// through the grid as when every triangle is tested: on a metaball skin, whose sides are
    /// edge-on to the axis, with feet on vertices, on edges and scattered; and on triangle soups
    /// with slivers, repeated corners and non-finite corners.
    #[test]
    fn gridded_crossings_are_every_triangles_crossings() {
        let a = ellipsoid(Vec3::ZERO, Vec3::new(0.03, 0.04, 0.03), 48, 24, 0);
        let s = SurfaceSettings {
            metaball_radius: 0.004,
            cell_size: 0.003,
            smoothing_iterations: 2,
            smoothing: SmoothingMode::Taubin,
        };
        let skin = build_surface(&a, &s, &Limits::default(), &mut StageTimings::default())
            .expect("a skin");
        let mut rng = crate::rng::stream(5, "test.parts.grid", 0);
        let axes = [Vec3::Y, -Vec3::Y, Vec3::new(0.3, 0.9, -0.2).normalize()];
        let mut crossed = 0;
        for axis in axes {
            let patch = SkinPatch::around(
                (&skin.positions, &skin.indices),
                axis * 0.04,
                0.03,
                axis,
                true,
            );
            assert!(patch.triangles.len() > 50, "{}", patch.triangles.len());
            let grid = patch.grid.as_ref().expect("gridded");
            assert!(!grid.always.is_empty(), "some triangles edge-on");
            let mut feet: Vec<Vec3> = skin.positions.iter().map(|&p| Vec3::from(p)).collect();
            for t in skin.indices.chunks_exact(3) {
                let (p, q) = (
                    Vec3::from(skin.positions[t[0] as usize]),
                    Vec3::from(skin.positions[t[1] as usize]),
                );
                feet.push(p.lerp(q, rng.random_range(0.0..1.0)));
            }
            for _ in 0..2000 {
                feet.push(Vec3::new(
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                ));
            }
            for o in feet {
                for d in [axis, -axis] {
                    let want = every(&patch, o, d);
                    crossed += usize::from(!want.is_empty());
                    assert_eq!(gridded(&patch, o, d), want, "axis {axis}, foot {o}");
                }
            }
            // Another direction tests every triangle.
            let o = Vec3::new(0.001, 0.0, 0.002);
            assert_eq!(gridded(&patch, o, Vec3::X), every(&patch, o, Vec3::X));
        }
        assert!(crossed > 1000, "{crossed} lines crossed the skin");

        for case in 0..200 {
            let n = rng.random_range(1..30usize);
            let mut corners: Vec<Vec3> = (0..8)
                .map(|_| {
                    Vec3::new(
                        rng.random_range(-0.01..0.01),
                        rng.random_range(-0.01..0.01),
                        rng.random_range(-0.01..0.01),
                    )
                })
                .collect();
            // A sliver along the axis and a repeated point.
            corners.push(corners[0] + Vec3::Y * 0.005);
            corners.push(corners[0] + Vec3::new(1e-7, 0.003, 0.0));
            let mut positions: Vec<[f32; 3]> = corners.iter().map(|p| p.to_array()).collect();
            if case % 10 == 0 {
                positions.push([f32::NAN, 0.0, 0.0]);
            }
            let indices: Vec<u32> = (0..3 * n)
                .map(|_| rng.random_range(0..positions.len() as u32))
                .chain([0, 8, 9])
                .collect();
            let patch = SkinPatch::around((&positions, &indices), Vec3::ZERO, 1.0, Vec3::Y, true);
            for _ in 0..200 {
                let o = Vec3::new(
                    rng.random_range(-0.012..0.012),
                    rng.random_range(-0.012..0.012),
                    rng.random_range(-0.012..0.012),
                );
                for d in [Vec3::Y, -Vec3::Y] {
                    assert_eq!(gridded(&patch, o, d), every(&patch, o, d), "case {case}");
                }
            }
        }
    }
}
