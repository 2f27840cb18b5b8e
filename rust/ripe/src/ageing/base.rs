//! # The base texture: a gradient along `v` with masked colour layers, or an embedded PNG
//!
//! Procedural: per texel, the gradient's colour at body-local `v` ([`Grid::local_uv`]: from the
//! root, 0, to the tip, 1, wherever the texel lies in the atlas; piecewise linear between keys),
//! then each layer blended over it with `opacity × mask(u, v)` (the usual "over" operator on
//! sRGB values). PNG: the image covers the whole atlas and is sampled nearest at each
//! texel centre. Noise in base layers is keyed by the field's `salt` only, so every item of a
//! species shares its base texture (and a shader can share one base map).
//!
//! A layer's `surface` pattern ([`super::surface`]) multiplies its mask: it is evaluated at the
//! texel's place on the surface in mm (turn around, distance along, radius), not at `(u, v)`,
//! so lenticels, pores, streaks and rings keep their real size wherever the chart stretches;
//! pole masks (stem scars, shoulders, russet, a banana's tips) are caps measured in mm from the
//! body's axis ([`super::spec::SurfaceField::Pole`]). No paint reads a body texel's atlas
//! position or a chart's rectangle, so it holds for any chart layout.
//!
//! **Branches.** A spawned branch (a growth, a twin fruit, a tomato's lobe, a carrot's fork) is
//! the body's own skin. Its slot's texels take the gradient and the masks at the body-local `v`
//! where branches join (the base's `branch_v`), not at their own `v` from the branch's root,
//! which painted an apple's growth with its stem end's green and no blush. Their surface
//! patterns are evaluated at the slot's own place, so noise and lenticels keep their size in mm.
//! Streaks are spaced and faded for the body's radius at that `v`: as many a mm around as the
//! body has, and as strong, not merged and faded as at a pole of the slot's small radius. This
//! shared base is one texture per species, and an item's branch joins its body at its own place
//! (which node, which azimuth): the slot shows the body's skin at the species' join `v`.
//!
//! **An item's own base** ([`render_item`], issue 10): where an item's branch joins its body
//! far from the species' join `v` (a growth at the stem or calyx end), its slot is repainted
//! with the body's paint where it meets the body, read off its mesh ([`branch_joins`]: the
//! seam's body texels turn by turn): the gradient and masks there, and the patch patterns
//! (blush, streaks under it) continued from the body's points along the branch, blended
//! smoothly between the seam's points in mm on the branch; its fine patterns (lenticels) at
//! their size in mm on the mesh.
//! Items without a branch keep the species' maps themselves.
//!
//! The gutters (texels outside every chart and part region) are not painted: each copies the
//! painted texel nearest to it in the atlas (a breadth-first flood from the painted texels, 4
//! neighbours, in index order), which is what filtering and mipmaps bleed into them.
//!
//! The material rides along: the skin's relief (`Σ height_mm × mask` over the layers: pores,
//! lenticels, rings) becomes the day-0 height map, and its perceptual roughness (the base
//! texture's `roughness`, each layer's blended over it with its mask) is stored as smoothness
//! `round((1 − roughness) · 255)` in the albedo's alpha: the channel Unity's Standard and URP Lit
//! shaders read with "Smoothness Source: Albedo Alpha", so every path that carries the albedo
//! (live tiles, bakes, the C ABI) carries the gloss too. Exporters turn it back into glTF's
//! `metallicRoughnessTexture` ([`smoothness_to_roughness`]) and write the albedo opaque.
//!
//! The parts' regions of the atlas ([`crate::stages::atlas::part_rect`]: stalks, sepals) take
//! their own paint ([`super::spec::PartPaints`]): a gradient from the part's base to its tip
//! with fibres along it (a value noise with 24 cells around the part and 3 along it), and the
//! part's own roughness and relief. Parts age through p-systems of their own
//! ([`super::spec::PSystemSpec::part`]: a stalk drying from its cut, sepals wilting), composited
//! over this paint like the skin's.

use crate::Limits;

use super::composite::encode_height;
use super::embedded::decode_png;
use super::field::Compiled;
use super::grid::Grid;
use super::spec::{BaseLayer, BaseTexture, Field, PartPaint};
use super::surface::{CompiledSurface, SurfacePoint};
use crate::stages::atlas;

/// Default base colour (sRGB) when a gradient has no keys.
pub const DEFAULT_RGB: [f32; 3] = [0.5, 0.5, 0.5];

/// The base maps of a species at one size: what every item starts from.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseMaps {
    /// RGBA8, sRGB colour, alpha = smoothness `round((1 − roughness) · 255)`.
    pub albedo: Vec<u8>,
    /// The skin's relief, encoded as the manager's height map (32768 = undisplaced).
    pub height: Vec<u16>,
}

/// Smoothness (albedo alpha) to glTF perceptual roughness, as a byte: `255 − alpha`.
#[inline]
pub fn smoothness_to_roughness(alpha: u8) -> u8 {
    255 - alpha
}

/// Perceptual roughness in `[0, 1]` to the smoothness byte stored in the albedo's alpha.
#[inline]
pub fn roughness_to_smoothness(roughness: f32) -> u8 {
    ((1.0 - roughness.clamp(0.0, 1.0)) * 255.0 + 0.5) as u8
}

/// Renders the base maps for `grid`; `height_units_per_mm` converts the layers' relief to
/// height-map units (`32767 / height_scale_mm`).
pub fn render(
    base: &BaseTexture,
    grid: &Grid,
    height_units_per_mm: f32,
    limits: &Limits,
) -> Result<BaseMaps, String> {
    let n = grid.len();
    let mut out = vec![0u8; n * 4];
    let mut height = vec![super::composite::HEIGHT_ZERO; n];
    match base {
        BaseTexture::Procedural { .. } => {
            let p = Painter::new(base, grid, limits)?;
            let s = grid.size as usize;
            let mut gutter = vec![false; n];
            for i in 0..n {
                if grid.chart[i] == super::grid::NO_CHART {
                    let uv = [
                        ((i % s) as f32 + 0.5) / s as f32,
                        ((i / s) as f32 + 0.5) / s as f32,
                    ];
                    if let Some(pp) = p.parts.iter().find(|pp| pp.rect.contains(uv)) {
                        let (rgba, h) = pp.paint(uv);
                        out[i * 4..i * 4 + 4].copy_from_slice(&rgba);
                        height[i] = encode_height(h * height_units_per_mm);
                        continue;
                    }
                    // A gutter: filled below with a copy of its nearest painted texel.
                    gutter[i] = true;
                    continue;
                }
                let (u, v) = grid.local_uv(i);
                // A branch slot's texel wears the body's skin where the branch joins it.
                let branch = is_branch(grid, i);
                let v = if branch { p.branch_v } else { v };
                let pt = if !p.on_surface {
                    SurfacePoint::new(0.0, 0.0, 0.0, 0)
                } else if branch && p.join_r > 0.0 {
                    SurfacePoint::at_texel(grid, i).on_branch(p.join_r)
                } else {
                    SurfacePoint::at_texel(grid, i)
                };
                let (rgba, h) = p.texel(grid, i, (u, v), &pt, None);
                out[i * 4..i * 4 + 4].copy_from_slice(&rgba);
                height[i] = encode_height(h * height_units_per_mm);
            }
            fill_gutters(&mut out, &mut height, s, &gutter);
        }
        BaseTexture::Png {
            png_base64,
            roughness,
        } => {
            let img = decode_png(png_base64, limits)?;
            let s = grid.size as usize;
            let alpha = roughness_to_smoothness(*roughness);
            for i in 0..n {
                let (x, y) = (i % s, i / s);
                let p = img.sample((x as f32 + 0.5) / s as f32, (y as f32 + 0.5) / s as f32);
                out[i * 4..i * 4 + 3].copy_from_slice(&p[..3]);
                out[i * 4 + 3] = alpha;
            }
        }
    }
    Ok(BaseMaps {
        albedo: out,
        height,
    })
}

/// Where one item's spawned branch meets its body, read off the item's mesh
/// ([`branch_joins`]): the branch slot and the body point at the join.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchJoin {
    /// The branch's chart (a slot, `1..=`[`atlas::BRANCH_SLOTS`]).
    pub slot: u8,
    /// Body-local turn `u` of the join (circular mean over the join's body vertices).
    pub u: f32,
    /// Body-local `v` of the join (median over the join's body vertices).
    pub v: f32,
    /// The body texel at the join: of the join's body vertices' texels, the one nearest
    /// `(u, v)`.
    pub texel: u32,
    /// The body's radius there in mm ([`Grid::radius`] of `texel`).
    pub radius_mm: f32,
    /// The branch's radius where it joins, in mm, measured on the mesh: the mean distance of
    /// the slot's root-ring vertices from their centroid (0 when unknown).
    pub root_mm: f32,
    /// The branch's profile on the mesh, root first: per band of the slot's local `v`
    /// ([`PROFILE_BANDS`] bands, those the mesh uses), `[v, radius_mm, along_mm]`: the band's
    /// mean local `v`, the mean distance of its vertices from their centroid, and the length
    /// of the polyline through the bands' centroids from the root's. Empty: the slot's own
    /// radii scaled to `root_mm`.
    pub profile: Vec<[f32; 3]>,
    /// Where the branch meets the body, around it: `(turn, texel, v)` for each slot vertex on
    /// the seam (a body vertex within [`SEAM_MM`] of it; the root ring's, paired with their
    /// nearest body vertices, where none is): its slot-local turn, the body texel there and its
    /// slot-local `v`; sorted by turn. Empty: the whole root meets the body at
    /// [`BranchJoin::texel`].
    pub around: Vec<(f32, u32, f32)>,
    /// Whether the branch grows on another branch (Fuji s31's small growth on its large one):
    /// fewer of its vertices lie on the body's seam than share a position (within
    /// [`SEAM_MM`]) with another slot's. [`render_item`] keeps the species' paint for its slot.
    pub on_branch: bool,
    /// How many mm on the mesh a mm of the profile's surface ([`BranchJoin::surface_mm`])
    /// spans: the median over the slot's skin edges of their length on the mesh over their
    /// length there (1 when the profile fits; Granny Smith s25's growth, 6 vertices in 3 bands,
    /// is no surface of revolution).
    pub scale: f32,
}

impl BranchJoin {
    /// The branch's radius and distance from its root in mm at the slot's local `v`, linear
    /// between the profile's bands, clamped before the first; past the last band, the radius
    /// runs on along the last two bands' slope down to 0 at most (a branch's chart closes at
    /// its tip, `v = 1`, where the profile's last band still has a ring of some radius) and
    /// the distance along with it. `None` with no profile.
    pub fn at(&self, v: f32) -> Option<(f32, f32)> {
        let p = &self.profile;
        let (first, last) = (p.first()?, p.last()?);
        if v <= first[0] {
            return Some((first[1], first[2]));
        }
        if v >= last[0] {
            let prev = p.len().checked_sub(2).map(|k| p[k]);
            return Some(match prev {
                Some(a) if last[0] - a[0] > 1e-4 => {
                    let dv = v - last[0];
                    let s = dv / (last[0] - a[0]);
                    (
                        (last[1] + (last[1] - a[1]) * s).clamp(0.0, last[1]),
                        last[2] + (last[2] - a[2]).max(0.0) * s,
                    )
                }
                _ => (last[1], last[2]),
            });
        }
        let k = p.windows(2).position(|w| v <= w[1][0])?;
        let (a, b) = (p[k], p[k + 1]);
        let t = if b[0] > a[0] {
            (v - a[0]) / (b[0] - a[0])
        } else {
            0.0
        };
        Some((a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t))
    }

    /// The branch's radius and distance along in mm at slot-local `v`: [`BranchJoin::at`], or
    /// with no profile a round lump of the root's radius (`r sin πv`, `π r v` along).
    fn ring_at(&self, v: f32) -> (f32, f32) {
        self.at(v).unwrap_or_else(|| {
            let r = self.root_mm.max(1.0);
            let v = v.clamp(0.0, 1.0);
            (
                r * libm::sinf(std::f32::consts::PI * v),
                std::f32::consts::PI * r * v,
            )
        })
    }

    /// Where slot-local `(turn, v)` lies on this item's branch, in mm: on the surface of
    /// revolution of its measured profile ([`BranchJoin::at`]), `(r cos θ, r sin θ, along)`
    /// with `θ = 2π turn`, times [`BranchJoin::scale`]. Texels on the chart's `u` seam (turns 0 and 1) and along its closed
    /// tip (radius 0) land on one point, as they do on the mesh; distances between points are
    /// about those on the branch's skin. What an item's own base paints its fine patterns
    /// (lenticels, grain) at and measures its distances to the seam in ([`render_item`]).
    pub fn surface_mm(&self, turn: f32, v: f32) -> [f32; 3] {
        let (r, along) = self.ring_at(v);
        let (s, c) = libm::sincosf(std::f32::consts::TAU * turn);
        [r * c, r * s, along].map(|x| x * self.scale)
    }
}

/// One point of a join's seam, ready for [`blend_seam`]: where it lies on the branch
/// ([`BranchJoin::surface_mm`]), the body's turn (as a unit vector) and `v` there, the body's
/// point in mm ([`SurfacePoint::p`]) and the direction away from the body's axis there.
#[derive(Debug, Clone, Copy)]
struct SeamPoint {
    at: [f32; 3],
    turn: [f32; 2],
    v: f32,
    p: [f32; 3],
    away: [f32; 2],
}

/// The seam point at branch point `at` (mm) whose body texel is `t`.
fn seam_point(grid: &Grid, t: usize, at: [f32; 3]) -> SeamPoint {
    let t = t.min(grid.len().saturating_sub(1));
    let (u, v) = grid.local_uv(t);
    let p = SurfacePoint::at_texel(grid, t).p;
    let l = (p[0] * p[0] + p[1] * p[1]).sqrt();
    let (s, c) = libm::sincosf(std::f32::consts::TAU * u);
    SeamPoint {
        at,
        turn: [c, s],
        v,
        p,
        // Away from the body: outwards from its axis there.
        away: if l > 1e-3 {
            [p[0] / l, p[1] / l]
        } else {
            [1.0, 0.0]
        },
    }
}

/// The fewest bands a [`BranchJoin::profile`] has for [`render_item`] to paint a branch's fine
/// patterns on it.
const MIN_PROFILE_BANDS: usize = 5;

/// How many seam points paint a branch texel ([`blend_seam`]).
const SEAM_NEIGHBOURS: usize = 8;

/// The body's paint inputs at branch point `e` (mm, [`BranchJoin::surface_mm`]), from the seam
/// points nearest it: body-local `(u, v)` and the body's point carried away from the body by the
/// distance from each seam point (so that a blush goes on varying over the branch as over the
/// body). Modified Shepard interpolation: the [`SEAM_NEIGHBOURS`] nearest weigh
/// `(1/d − 1/d₊)²`, `d₊` the distance of the next nearest, which is continuous wherever the
/// nearest set changes (a plain k-nearest blend steps there: the edges the old paint drew
/// across a twin) and exact on the seam. With no more points than that, all of them weigh
/// `1/d²`.
fn blend_seam(seam: &[SeamPoint], e: [f32; 3]) -> ((f32, f32), [f32; 3]) {
    const K: usize = SEAM_NEIGHBOURS;
    let mut best = [(f32::INFINITY, usize::MAX); K + 1];
    for (k, s) in seam.iter().enumerate() {
        let d2 = (0..3)
            .map(|a| (s.at[a] - e[a]) * (s.at[a] - e[a]))
            .sum::<f32>();
        if d2 < best[K].0 {
            let mut j = K;
            while j > 0 && best[j - 1].0 > d2 {
                best[j] = best[j - 1];
                j -= 1;
            }
            best[j] = (d2, k);
        }
    }
    let cut = if best[K].1 == usize::MAX {
        0.0
    } else {
        1.0 / best[K].0.sqrt().max(1e-6)
    };
    // Each neighbour's weight and distance.
    let mut wd = [(0.0f32, 0.0f32); K];
    let mut on_seam = None;
    for (slot, &(d2, k)) in wd.iter_mut().zip(best.iter().take(K)) {
        if k == usize::MAX {
            continue;
        }
        let d = d2.sqrt();
        if d < 1e-4 {
            on_seam = Some(k);
            break;
        }
        let wk = if cut > 0.0 {
            let x = (1.0 / d - cut).max(0.0);
            x * x
        } else {
            1.0 / d2
        };
        *slot = (wk, d);
    }
    if let Some(k) = on_seam {
        // On a seam point: its paint.
        wd = [(0.0, 0.0); K];
        wd[0] = (1.0, 0.0);
        best[0] = (0.0, k);
    } else if wd.iter().all(|x| x.0 <= 0.0) {
        // Every neighbour as far as the next (a tie): equal weights.
        for (x, b) in wd.iter_mut().zip(&best) {
            if b.1 != usize::MAX {
                *x = (1.0, b.0.sqrt());
            }
        }
    }
    let (mut w, mut tc, mut ts, mut v, mut p) = (0.0f32, 0.0f32, 0.0f32, 0.0f32, [0.0f32; 3]);
    for (&(wk, d), &(_, k)) in wd.iter().zip(&best) {
        if wk <= 0.0 {
            continue;
        }
        let s = &seam[k];
        w += wk;
        tc += wk * s.turn[0];
        ts += wk * s.turn[1];
        v += wk * s.v;
        p[0] += wk * (s.p[0] + d * s.away[0]);
        p[1] += wk * (s.p[1] + d * s.away[1]);
        p[2] += wk * s.p[2];
    }
    let w = w.max(1e-12);
    let u = (libm::atan2f(ts, tc) / std::f32::consts::TAU).rem_euclid(1.0);
    ((u, v / w), p.map(|x| x / w))
}

/// How near (mm) a body vertex must be to a slot vertex for both to lie on the seam.
pub const SEAM_MM: f32 = 0.05;

/// Bands of a slot's local `v` a [`BranchJoin::profile`] is measured in.
pub const PROFILE_BANDS: usize = 20;

/// How far above its lowest skin vertex, in the slot's local `v`, a branch slot's vertex counts
/// as lying on the branch's root ring (where it meets the body).
const ROOT_RING_V: f32 = 0.04;

/// The joins of an item's spawned branches, one per branch slot its skin uses, in slot order
/// (none for an item without a branch). Read off the item's mesh, LOD 0 (the finest, whose
/// UVs and positions the others are cut from): the skin vertices of slot `k` on its root ring
/// (local `v` within [`ROOT_RING_V`] of the slot's lowest), each paired with the nearest body
/// vertex (band or cap chart) in 3D; the body-local `(u, v)` of those vertices' texels give
/// the join. The mesh's UVs must be in `grid`'s atlas (the same species and layout); vertices
/// whose UVs fall outside every chart are skipped.
///
/// Why the mesh and not the skeleton: the mesh is what the texture is drawn on, so the join
/// read off it is where the two charts really meet, wherever the shape stage placed, bent and
/// welded the branch (a skeleton's node and azimuth say where the branch starts inside the
/// body, not which body texels its skin meets), and every caller that shows an item holds its
/// mesh (Unity's spawn, the CLI, a `RipeMesh` handle).
pub fn branch_joins(grid: &Grid, mesh: &crate::Mesh) -> Vec<BranchJoin> {
    let skin = &mesh.indices[..mesh.skin_index_count().min(mesh.indices.len())];
    let nv = mesh.positions.len().min(mesh.uvs.len());
    let mut used = vec![false; nv];
    for &k in skin {
        if let Some(u) = used.get_mut(k as usize) {
            *u = true;
        }
    }
    // Per skin vertex: its texel and chart.
    let mut body: Vec<(usize, usize)> = Vec::new();
    let mut slots: Vec<Vec<(usize, usize)>> = vec![Vec::new(); super::grid::CAP_INDEX];
    for k in (0..nv).filter(|&k| used[k]) {
        let [u, v] = mesh.uvs[k];
        if !(u.is_finite() && v.is_finite() && mesh.positions[k].iter().all(|x| x.is_finite())) {
            continue;
        }
        let Some(t) = grid.texel_at(u.clamp(0.0, 1.0), v.clamp(0.0, 1.0)) else {
            continue;
        };
        if is_branch(grid, t) {
            slots[usize::from(grid.chart[t])].push((k, t));
        } else {
            body.push((k, t));
        }
    }
    let mut joins = Vec::new();
    // No skin in a branch slot (most items): nothing to hash.
    if body.is_empty() || slots.iter().all(Vec::is_empty) {
        return joins;
    }
    let mut slot_of = vec![0u8; nv];
    for (slot, verts) in slots.iter().enumerate().skip(1) {
        for &(k, _) in verts {
            slot_of[k] = slot as u8;
        }
    }
    // The body's vertices hashed into cells of SEAM_MM: a slot vertex with a body vertex within
    // SEAM_MM lies on the seam where the charts meet (the mesh splits its vertices there).
    let cell = |p: [f32; 3]| p.map(|x| (x * 1000.0 / SEAM_MM).floor() as i32);
    let mut cells: std::collections::HashMap<[i32; 3], Vec<usize>> =
        std::collections::HashMap::new();
    for (b, &(k, _)) in body.iter().enumerate() {
        cells.entry(cell(mesh.positions[k])).or_default().push(b);
    }
    let on_seam = |p: [f32; 3]| -> Option<usize> {
        let c = cell(p);
        let mut best: Option<(f32, usize)> = None;
        for d in 0..27 {
            let q = [c[0] + d % 3 - 1, c[1] + d / 3 % 3 - 1, c[2] + d / 9 - 1];
            for &b in cells.get(&q).into_iter().flatten() {
                let o = mesh.positions[body[b].0];
                let d2: f32 = (0..3).map(|a| (o[a] - p[a]) * (o[a] - p[a])).sum();
                if d2 * 1e6 <= SEAM_MM * SEAM_MM && best.is_none_or(|(e, _)| d2 < e) {
                    best = Some((d2, body[b].1));
                }
            }
        }
        best.map(|b| b.1)
    };
    // Every slot's vertices, hashed the same way: a slot vertex another slot's vertex lies on
    // is where one branch grows on another.
    let mut slot_cells: std::collections::HashMap<[i32; 3], Vec<(usize, usize)>> =
        std::collections::HashMap::new();
    for (slot, verts) in slots.iter().enumerate().skip(1) {
        for &(k, _) in verts {
            slot_cells
                .entry(cell(mesh.positions[k]))
                .or_default()
                .push((slot, k));
        }
    }
    let on_other_slot = |slot: usize, p: [f32; 3]| -> bool {
        let c = cell(p);
        (0..27).any(|d| {
            let q = [c[0] + d % 3 - 1, c[1] + d / 3 % 3 - 1, c[2] + d / 9 - 1];
            slot_cells.get(&q).into_iter().flatten().any(|&(s, k)| {
                let o = mesh.positions[k];
                let d2: f32 = (0..3).map(|a| (o[a] - p[a]) * (o[a] - p[a])).sum();
                s != slot && d2 * 1e6 <= SEAM_MM * SEAM_MM
            })
        })
    };
    for (slot, verts) in slots.iter().enumerate().skip(1) {
        let Some(low) = verts
            .iter()
            .map(|&(_, t)| grid.local_uv(t).1)
            .min_by(f32::total_cmp)
        else {
            continue;
        };
        let ring: Vec<(usize, usize)> = verts
            .iter()
            .filter(|&&(_, t)| grid.local_uv(t).1 <= low + ROOT_RING_V)
            .copied()
            .collect();
        let centre = ring.iter().fold([0.0f64; 3], |c, &(k, _)| {
            [0, 1, 2].map(|a| c[a] + f64::from(mesh.positions[k][a]) / ring.len() as f64)
        });
        let root_m = ring
            .iter()
            .map(|&(k, _)| {
                let d = [0, 1, 2].map(|a| f64::from(mesh.positions[k][a]) - centre[a]);
                (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
            })
            .sum::<f64>()
            / ring.len().max(1) as f64;
        // The body texel nearest (in 3D) each root-ring vertex of the slot, by the vertex's turn
        // around the slot.
        // The seam: the slot's vertices with a body vertex on them, wherever the cut runs
        // along the slot's v; a slot whose seam is not welded so falls back on its root ring,
        // each vertex paired with the body vertex nearest it.
        let mut around: Vec<(f32, u32, f32)> = verts
            .iter()
            .filter_map(|&(k, t)| {
                on_seam(mesh.positions[k])
                    .map(|b| (grid.local_uv(t).0, b as u32, grid.local_uv(t).1))
            })
            .collect();
        let shared_with_slot = verts
            .iter()
            .filter(|&&(k, _)| on_other_slot(slot, mesh.positions[k]))
            .count();
        let on_branch = around.len() < shared_with_slot;
        if around.len() < 3 {
            around = ring
                .iter()
                .map(|&(k, t)| {
                    let p = mesh.positions[k];
                    let d2 =
                        |q: [f32; 3]| (0..3).map(|a| (q[a] - p[a]) * (q[a] - p[a])).sum::<f32>();
                    let b = body
                        .iter()
                        .min_by(|a, b| d2(mesh.positions[a.0]).total_cmp(&d2(mesh.positions[b.0])))
                        .map_or(0, |b| b.1);
                    (grid.local_uv(t).0, b as u32, grid.local_uv(t).1)
                })
                .collect();
        }
        around.sort_by(|a, b| {
            a.0.total_cmp(&b.0)
                .then(a.1.cmp(&b.1))
                .then(a.2.total_cmp(&b.2))
        });
        around.dedup();
        let mut at: Vec<usize> = around.iter().map(|a| a.1 as usize).collect();
        at.sort_unstable();
        at.dedup();
        let (mut sx, mut sy) = (0.0f64, 0.0f64);
        let mut vs: Vec<f32> = Vec::with_capacity(at.len());
        for &t in &at {
            let (u, v) = grid.local_uv(t);
            let (s, c) = libm::sincos(std::f64::consts::TAU * f64::from(u));
            sx += c;
            sy += s;
            vs.push(v);
        }
        vs.sort_by(f32::total_cmp);
        let v = vs[vs.len() / 2];
        let u = (libm::atan2(sy, sx) / std::f64::consts::TAU).rem_euclid(1.0) as f32;
        let near = |t: usize| {
            let (tu, tv) = grid.local_uv(t);
            let du = (tu - u).abs();
            let du = du.min(1.0 - du);
            du * du + (tv - v) * (tv - v)
        };
        let Some(&texel) = at.iter().min_by(|&&a, &&b| near(a).total_cmp(&near(b))) else {
            continue;
        };
        // The profile: per band of local v, the centroid and mean radius of its vertices.
        let mut bands = vec![(0usize, 0.0f64, [0.0f64; 3]); PROFILE_BANDS];
        for &(k, t) in verts {
            let b = ((grid.local_uv(t).1 * PROFILE_BANDS as f32) as usize).min(PROFILE_BANDS - 1);
            let e = &mut bands[b];
            e.0 += 1;
            e.1 += f64::from(grid.local_uv(t).1);
            for a in 0..3 {
                e.2[a] += f64::from(mesh.positions[k][a]) * 1000.0;
            }
        }
        // Each band's mean distance of its vertices from its centroid: one more pass.
        let band_of = |t: usize| {
            ((grid.local_uv(t).1 * PROFILE_BANDS as f32) as usize).min(PROFILE_BANDS - 1)
        };
        let centres: Vec<[f64; 3]> = bands
            .iter()
            .map(|&(n, _, sp)| sp.map(|x| x / n.max(1) as f64))
            .collect();
        let mut spread = [0.0f64; PROFILE_BANDS];
        for &(k, t) in verts {
            let b = band_of(t);
            let c = centres[b];
            let d = [0, 1, 2].map(|a| f64::from(mesh.positions[k][a]) * 1000.0 - c[a]);
            spread[b] += (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        }
        let mut profile: Vec<[f32; 3]> = Vec::new();
        let mut last: Option<[f64; 3]> = None;
        let mut along = 0.0f64;
        for (b, &(n, sv, _)) in bands.iter().enumerate() {
            if n == 0 {
                continue;
            }
            let c = centres[b];
            let r = spread[b] / n as f64;
            if let Some(l) = last {
                along += (0..3)
                    .map(|a| (c[a] - l[a]) * (c[a] - l[a]))
                    .sum::<f64>()
                    .sqrt();
            }
            last = Some(c);
            profile.push([(sv / n as f64) as f32, r as f32, along as f32]);
        }
        joins.push(BranchJoin {
            around,
            on_branch,
            profile,
            slot: slot as u8,
            u,
            v,
            texel: texel as u32,
            radius_mm: grid.radius[texel],
            // Branches sharing a slot (a carrot's forks) merge into one ring about a centroid
            // between them (carrot s19 slot 1: 43.1 mm on a 10.6 mm body radius): a branch is
            // never wider than the body where it joins.
            root_mm: ((root_m * 1000.0) as f32).min(grid.radius[texel]),
            scale: 1.0,
        });
        // The profile's surface against the mesh, edge by edge: its scale.
        let j = joins.last_mut().expect("just pushed");
        j.scale = surface_scale(grid, mesh, skin, &slot_of, j);
    }
    joins
}

/// The median, over the skin's edges inside slot `j.slot`, of an edge's length on the mesh over
/// its length on `j`'s profile surface ([`BranchJoin::surface_mm`] at scale 1), clamped to
/// `[0.1, 10]`; 1 with no such edge. `slot_of`: each vertex's slot (0: none).
fn surface_scale(
    grid: &Grid,
    mesh: &crate::Mesh,
    skin: &[u32],
    slot_of: &[u8],
    j: &BranchJoin,
) -> f32 {
    let rect = grid.layout.chart_rect(u16::from(j.slot));
    let unit = BranchJoin {
        scale: 1.0,
        ..j.clone()
    };
    let mut ratios: Vec<f32> = Vec::new();
    for t in skin.chunks_exact(3) {
        if !t.iter().all(|&k| slot_of.get(k as usize) == Some(&j.slot)) {
            continue;
        }
        for e in 0..3 {
            let (a, b) = (t[e] as usize, t[(e + 1) % 3] as usize);
            // Each edge once (it has two triangles).
            if a > b {
                continue;
            }
            let (la, lb) = (rect.to_local(mesh.uvs[a]), rect.to_local(mesh.uvs[b]));
            let (pa, pb) = (unit.surface_mm(la[0], la[1]), unit.surface_mm(lb[0], lb[1]));
            let on_profile = (0..3)
                .map(|c| (pa[c] - pb[c]) * (pa[c] - pb[c]))
                .sum::<f32>()
                .sqrt();
            let (qa, qb) = (mesh.positions[a], mesh.positions[b]);
            let on_mesh = (0..3)
                .map(|c| (qa[c] - qb[c]) * (qa[c] - qb[c]))
                .sum::<f32>()
                .sqrt()
                * 1000.0;
            if on_profile > 1e-3 && on_mesh > 1e-3 {
                ratios.push(on_mesh / on_profile);
            }
        }
    }
    if ratios.is_empty() {
        return 1.0;
    }
    let mid = ratios.len() / 2;
    let (_, m, _) = ratios.select_nth_unstable_by(mid, f32::total_cmp);
    m.clamp(0.1, 10.0)
}

/// One item's base maps: the species' `shared` maps ([`render`]) with the branch slots of
/// `joins` repainted at the item's own joins, the gutters refilled. Each slot texel is placed
/// on the item's branch in mm ([`BranchJoin::surface_mm`]: the surface of revolution of its
/// profile on the mesh, so the chart's `u` seam and its closed tip are one point each, as on
/// the mesh) and takes the body's paint from the seam points nearest it there, blended smoothly
/// ([`blend_seam`]: continuous wherever the nearest points change, exact on the seam): the
/// gradient and masks at the body's `(u, v)`, and the patch patterns (blush, streaks under it)
/// at the body's points carried outwards by the texel's distance from them, so at the seam the
/// branch is the body's paint point by point and a blush runs on into it and varies over it
/// as over the body. Finer patterns (grain, lenticels) are painted at the texel's place on the
/// branch, at their size in mm on the mesh (on the slot's nominal surface they were 2.3 times
/// it near a twin's tip, a starburst; a profile of fewer than [`MIN_PROFILE_BANDS`] bands keeps
/// the nominal surface). Streaks are the branch's meridians: as many as keep the body's
/// spacing at the branch's widest ring, converging and fading towards its ends as the body's
/// do at its poles. Pole caps stay the body's (a branch's end is no pole). Slots the
/// item does not use, every body texel, the parts and an embedded PNG base keep `shared`'s
/// bytes; with no join, the result is `shared`. A branch that grows on another branch
/// ([`BranchJoin::on_branch`]: Fuji s31's small growth on its large one, 17 seam points on the
/// body and 41 on the other slot) keeps `shared`'s bytes too: the species' paint at its join `v`
/// (Fuji s31's join ΔE 6.5 -> 5.4 with it before the per-species slots, 3.3 after; 0.5 on the
/// species' base).
pub fn render_item(
    base: &BaseTexture,
    grid: &Grid,
    height_units_per_mm: f32,
    limits: &Limits,
    shared: &BaseMaps,
    joins: &[BranchJoin],
) -> Result<BaseMaps, String> {
    if joins.is_empty() || !matches!(base, BaseTexture::Procedural { .. }) {
        return Ok(shared.clone());
    }
    let cache = ItemPaint::new(base, grid);
    render_item_with(
        base,
        grid,
        height_units_per_mm,
        limits,
        shared,
        joins,
        &cache,
    )
}

/// What every item's own base ([`render_item`]) of one species at one size needs and the
/// species' base already knew: the body's radius at the species' join `v` (which patterns are
/// patches), each branch slot's texels, and each gutter texel's nearest painted texel (what
/// [`fill_gutters`] copies into it, for the gutters beside a slot). Built once per species ([`ItemPaint::new`]: one pass over
/// the grid and the gutters' flood; the ageing's preparation keeps one, built on its first
/// item with a branch), then [`render_item_with`] touches only the slots' texels and their
/// gutters.
#[derive(Debug, Clone, PartialEq)]
pub struct ItemPaint {
    join_r: f32,
    /// Per chart id below [`super::grid::CAP_INDEX`] (slot `k` at `k`; 0, the body, empty):
    /// its texels in index order.
    slot_texels: Vec<Vec<u32>>,
    /// `[gutter, source]` for every gutter texel the flood fills from a slot texel, in index
    /// order.
    gutter_from: Vec<[u32; 2]>,
}

impl ItemPaint {
    /// The cache for `base` on `grid` (empty for an embedded PNG base, which [`render_item`]
    /// does not repaint).
    pub fn new(base: &BaseTexture, grid: &Grid) -> ItemPaint {
        let BaseTexture::Procedural { branch_v, .. } = base else {
            return ItemPaint {
                join_r: 0.0,
                slot_texels: Vec::new(),
                gutter_from: Vec::new(),
            };
        };
        let n = grid.len();
        let s = grid.size as usize;
        let mut slot_texels = vec![Vec::new(); super::grid::CAP_INDEX];
        let rects = [crate::PartKind::Stalk, crate::PartKind::Calyx].map(atlas::part_rect);
        let mut gutter = vec![false; n];
        for (i, g) in gutter.iter_mut().enumerate() {
            let c = grid.chart[i];
            if c == super::grid::NO_CHART {
                let uv = [
                    ((i % s) as f32 + 0.5) / s as f32,
                    ((i / s) as f32 + 0.5) / s as f32,
                ];
                *g = !rects.iter().any(|r| r.contains(uv));
            } else if is_branch(grid, i) {
                slot_texels[usize::from(c)].push(i as u32);
            }
        }
        // Only the gutters a slot bleeds into can change with an item.
        let mut gutter_from: Vec<[u32; 2]> = gutter_sources(s, &gutter);
        gutter_from.retain(|&[_, from]| is_branch(grid, from as usize));
        gutter_from.shrink_to_fit();
        ItemPaint {
            join_r: body_radius_at(grid, branch_v.unwrap_or(super::spec::DEFAULT_BRANCH_V)),
            slot_texels,
            gutter_from,
        }
    }

    /// The bytes it holds on the heap.
    pub fn heap_bytes(&self) -> usize {
        self.slot_texels
            .iter()
            .map(|t| t.capacity() * 4 + std::mem::size_of::<Vec<u32>>())
            .sum::<usize>()
            + self.gutter_from.capacity() * 8
    }
}

/// [`render_item`] with the species' [`ItemPaint`] (built for the same `base` and `grid`): the
/// same bytes.
pub fn render_item_with(
    base: &BaseTexture,
    grid: &Grid,
    height_units_per_mm: f32,
    limits: &Limits,
    shared: &BaseMaps,
    joins: &[BranchJoin],
    cache: &ItemPaint,
) -> Result<BaseMaps, String> {
    if joins.is_empty() || !matches!(base, BaseTexture::Procedural { .. }) {
        return Ok(shared.clone());
    }
    let n = grid.len();
    if shared.albedo.len() != n * 4 || shared.height.len() != n {
        return Err(format!(
            "the shared base maps are for {} texels, the grid has {n}",
            shared.height.len()
        ));
    }
    if cache.slot_texels.len() != super::grid::CAP_INDEX
        || cache.slot_texels.iter().flatten().any(|&i| i as usize >= n)
        || cache
            .gutter_from
            .iter()
            .any(|&[g, f]| g as usize >= n || !is_branch(grid, f as usize))
    {
        return Err("the item paint cache is for another grid".into());
    }
    let mut out = shared.clone();
    let p = Painter::for_items(base, cache.join_r, limits)?;
    let mut repainted = [false; super::grid::CAP_INDEX];
    for j in joins {
        if !(1..super::grid::CAP_INDEX).contains(&usize::from(j.slot))
            || j.texel as usize >= n
            || !(j.u.is_finite() && j.v.is_finite() && j.root_mm.is_finite())
            || !(j.scale.is_finite() && j.scale > 0.0)
            || j.profile.iter().flatten().any(|x| !x.is_finite())
            || j.around
                .iter()
                .any(|a| !(a.0.is_finite() && a.2.is_finite()) || a.1 as usize >= n)
        {
            return Err(format!(
                "branch join {j:?}: slot must be in 1..={}, texel below {n}, scale above 0",
                atlas::BRANCH_SLOTS
            ));
        }
        if j.on_branch {
            continue;
        }
        repainted[usize::from(j.slot)] = true;
        // The body where the branch meets it, point by point around the seam.
        let seam: Vec<SeamPoint> = if j.around.is_empty() {
            vec![seam_point(grid, j.texel as usize, j.surface_mm(0.0, 0.0))]
        } else {
            j.around
                .iter()
                .map(|&(turn, t, v)| seam_point(grid, t as usize, j.surface_mm(turn, v)))
                .collect()
        };
        // Streaks: as many around the branch's widest ring as keep the body's spacing there.
        let widest = j.profile.iter().map(|b| b[1]).fold(0.0f32, f32::max) * j.scale;
        let widest = if widest > 0.0 { widest } else { j.root_mm };
        let meridians = if j.radius_mm > 0.0 && widest > 0.0 {
            (widest / j.radius_mm).clamp(1e-3, 1e3)
        } else {
            1.0
        };
        let offset = f32::from(j.slot) * 1000.0;
        for &i in &cache.slot_texels[usize::from(j.slot)] {
            let i = i as usize;
            let (turn, lv) = grid.local_uv(i);
            // Where the texel lies on this item's branch (in mm, on its measured profile):
            // what its fine patterns are painted at, at their size on the mesh.
            let e = j.surface_mm(turn, lv);
            let (r, along) = j.ring_at(lv);
            let (r, along) = (r * j.scale, along * j.scale);
            let own = SurfacePoint {
                p: [e[0] + offset, e[1], e[2]],
                turn,
                z: along,
                r,
                body_r: r,
                branch: true,
                meridians: Some(meridians),
            };
            // A profile of a few bands is no surface (Granny Smith s25's growth: 6 vertices
            // in 3): its fine patterns are painted where the species' base paints them.
            let fine = if j.profile.len() >= MIN_PROFILE_BANDS {
                own
            } else {
                SurfacePoint::at_texel(grid, i).on_branch(p.join_r)
            };
            // The body's paint where the seam is nearest, blended smoothly between its points,
            // and its patches carried on from there.
            let ((bu, bv), carried) = blend_seam(&seam, e);
            let pt = SurfacePoint {
                p: carried,
                body_r: j.radius_mm,
                ..own
            };
            let (rgba, h) = p.texel(grid, i, (bu, bv), &fine, Some(&pt));
            out.albedo[i * 4..i * 4 + 4].copy_from_slice(&rgba);
            out.height[i] = encode_height(h * height_units_per_mm);
        }
    }
    // The gutters the repainted slots bleed into take their sources' new paint (the rest
    // already hold the shared maps' copies of unchanged texels).
    for &[g, from] in &cache.gutter_from {
        let (g, from) = (g as usize, from as usize);
        if repainted[usize::from(grid.chart[from])] {
            out.albedo.copy_within(from * 4..from * 4 + 4, g * 4);
            out.height[g] = out.height[from];
        }
    }
    Ok(out)
}

/// A procedural base texture compiled for one grid: what paints each texel.
struct Painter<'a> {
    parts: [PartPainter<'a>; 2],
    /// Per layer: its mask, its surface pattern for the shared path (lattice noise, a branch's
    /// blush at its ring mean) and exact (for an item's own join, [`render_item`]), the layer.
    layers: Vec<Layer<'a>>,
    chans: Vec<Vec<[f32; 2]>>,
    gradient_empty: bool,
    roughness: f32,
    on_surface: bool,
    branch_v: f32,
    join_r: f32,
}

/// One compiled base layer of a [`Painter`]: its mask, its surface pattern for the shared path
/// and exact with whether it is a patch pattern ([`is_patch`]), the layer.
type Layer<'a> = (
    Compiled,
    Option<CompiledSurface>,
    Option<(CompiledSurface, bool)>,
    &'a BaseLayer,
);

impl<'a> Painter<'a> {
    /// Compiles a procedural `base` (an embedded PNG paints nothing here) for `grid`.
    fn new(base: &'a BaseTexture, grid: &Grid, limits: &Limits) -> Result<Painter<'a>, String> {
        let BaseTexture::Procedural {
            gradient,
            layers,
            roughness,
            parts,
            branch_v,
        } = base
        else {
            return Err("an embedded PNG base has no procedural paint".into());
        };
        let n = grid.len();
        let branch_v = branch_v.unwrap_or(super::spec::DEFAULT_BRANCH_V);
        let join_r = body_radius_at(grid, branch_v);
        let painters = [
            PartPainter::new(crate::PartKind::Stalk, &parts.stalk, 11, limits)?,
            PartPainter::new(crate::PartKind::Calyx, &parts.calyx, 12, limits)?,
        ];
        // The mean of each chart texel's longer side: which noises a lattice samples.
        let (sum, count) = (0..n)
            .filter(|&i| grid.chart[i] != super::grid::NO_CHART)
            .fold((0.0f64, 0usize), |(s, c), i| {
                (s + f64::from(grid.edge[i][0].max(grid.edge[i][1])), c + 1)
            });
        let texel_mm = (sum / count.max(1) as f64) as f32;
        let around = join_ring(grid, branch_v);
        let compiled: Vec<Layer<'a>> = layers
            .iter()
            .map(|l| {
                Ok((
                    Compiled::new(&l.mask, 0, limits)?,
                    l.surface.as_ref().map(|f| {
                        let mut c = CompiledSurface::for_grid(f, texel_mm, n);
                        c.for_branches(grid, &around, BRANCH_PATCH * join_r);
                        c
                    }),
                    l.surface
                        .as_ref()
                        .map(|f| (CompiledSurface::new(f), is_patch(f, BRANCH_PATCH * join_r))),
                    l,
                ))
            })
            .collect::<Result<_, String>>()?;
        Ok(Painter {
            parts: painters,
            on_surface: compiled.iter().any(|c| c.1.is_some()),
            layers: compiled,
            chans: (0..3)
                .map(|c| gradient.iter().map(|k| [k.at, k.rgb[c]]).collect())
                .collect(),
            gradient_empty: gradient.is_empty(),
            roughness: *roughness,
            branch_v,
            join_r,
        })
    }

    /// A painter for items' own branches only ([`render_item_with`]: `texel` with a join point):
    /// the masks, the gradient and every layer's exact surface pattern, none of the shared
    /// path's lattices and ring means; `join_r` the body's radius at the species' join `v`
    /// ([`ItemPaint`]), which patterns are patches.
    fn for_items(
        base: &'a BaseTexture,
        join_r: f32,
        limits: &Limits,
    ) -> Result<Painter<'a>, String> {
        let BaseTexture::Procedural {
            gradient,
            layers,
            roughness,
            parts,
            branch_v,
        } = base
        else {
            return Err("an embedded PNG base has no procedural paint".into());
        };
        let compiled: Vec<Layer<'a>> = layers
            .iter()
            .map(|l| {
                Ok((
                    Compiled::new(&l.mask, 0, limits)?,
                    None,
                    l.surface
                        .as_ref()
                        .map(|f| (CompiledSurface::new(f), is_patch(f, BRANCH_PATCH * join_r))),
                    l,
                ))
            })
            .collect::<Result<_, String>>()?;
        Ok(Painter {
            parts: [
                PartPainter::new(crate::PartKind::Stalk, &parts.stalk, 11, limits)?,
                PartPainter::new(crate::PartKind::Calyx, &parts.calyx, 12, limits)?,
            ],
            on_surface: compiled.iter().any(|c| c.2.is_some()),
            layers: compiled,
            chans: (0..3)
                .map(|c| gradient.iter().map(|k| [k.at, k.rgb[c]]).collect())
                .collect(),
            gradient_empty: gradient.is_empty(),
            roughness: *roughness,
            branch_v: branch_v.unwrap_or(super::spec::DEFAULT_BRANCH_V),
            join_r,
        })
    }

    /// The albedo (alpha = smoothness) and relief in mm of chart texel `i`, painted with the
    /// gradient and masks at body-local `(u, v)` and the surface patterns at `own_pt` (the
    /// shared path's point); with `join_pt` (an item's own join, [`render_item`]), every
    /// pattern is evaluated exactly (no lattice, no ring mean): the patch patterns
    /// ([`is_patch`]) at `join_pt`, the finer ones at `own_pt`.
    fn texel(
        &self,
        grid: &Grid,
        i: usize,
        (u, v): (f32, f32),
        own_pt: &SurfacePoint,
        join_pt: Option<&SurfacePoint>,
    ) -> ([u8; 4], f32) {
        let (exact, pt) = match join_pt {
            Some(p) => (true, p),
            None => (false, own_pt),
        };
        let mut c = [0.0f32; 3];
        for (ch, c) in c.iter_mut().enumerate() {
            *c = if self.gradient_empty {
                DEFAULT_RGB[ch]
            } else {
                super::field::piecewise(&self.chans[ch], v)
            };
        }
        let (mut r, mut h) = (self.roughness, 0.0f32);
        for (mask, shared, own, layer) in &self.layers {
            let mut m = mask.eval(u, v);
            if m <= 0.0 {
                continue;
            }
            let sf = match (exact, own) {
                (true, Some((own, true))) => Some((own, pt)),
                (true, Some((own, false))) => Some((own, own_pt)),
                _ => shared.as_ref().map(|s| (s, own_pt)),
            };
            if let Some((sf, pt)) = sf {
                m *= sf.eval_texel(grid, i, pt, v);
                if m <= 0.0 {
                    continue;
                }
            }
            let a = layer.opacity * m;
            if a > 0.0 {
                for (c, l) in c.iter_mut().zip(layer.rgb) {
                    *c += (l - *c) * a;
                }
            }
            h += layer.height_mm * m;
            if let Some(lr) = layer.roughness {
                r += (lr - r) * m;
            }
        }
        let mut o = [0u8; 4];
        for ch in 0..3 {
            o[ch] = (c[ch].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        }
        o[3] = roughness_to_smoothness(r);
        (o, h)
    }
}

/// Whether a layer's surface pattern holds a patch pattern (a noise of cells at least
/// `min_cell_mm` wide, a blush, or streaks under one): what an item's branch continues from the
/// body around its join ([`render_item`]); finer patterns (grain, lenticels) are painted as on
/// the species' base.
fn is_patch(f: &super::spec::SurfaceField, min_cell_mm: f32) -> bool {
    use super::spec::SurfaceField as F;
    match f {
        F::Noise { cell_mm, .. } => *cell_mm >= min_cell_mm,
        F::Product { of } | F::Max { of } => of.iter().any(|f| is_patch(f, min_cell_mm)),
        F::Invert { of } => is_patch(of, min_cell_mm),
        _ => false,
    }
}

/// Whether texel `i` lies in a branch slot (a spawned branch's chart).
fn is_branch(grid: &Grid, i: usize) -> bool {
    let c = grid.chart[i];
    c != super::grid::NO_CHART && (1..super::grid::CAP_INDEX).contains(&usize::from(c))
}

/// A noise of cells at least this many times the body's radius at the join wide is a patch
/// pattern (a blush): a branch takes its mean around the join ([`CompiledSurface::for_branches`]).
const BRANCH_PATCH: f32 = 0.25;

/// The body texels (owned, band or caps) within 0.05 of body-local `v` (the whole body's if none
/// lies there): the ring where branches join.
fn join_ring(grid: &Grid, v: f32) -> Vec<usize> {
    let on_body = |i: usize| {
        let c = grid.chart[i];
        c != super::grid::NO_CHART && !is_branch(grid, i) && grid.is_owned(i)
    };
    let near: Vec<usize> = (0..grid.len())
        .filter(|&i| on_body(i) && (grid.local_uv(i).1 - v).abs() <= 0.05)
        .collect();
    if near.is_empty() {
        (0..grid.len()).filter(|&i| on_body(i)).collect()
    } else {
        near
    }
}

/// The body's median radius in mm ([`Grid::radius`]) over the ring [`join_ring`] gives: what a
/// branch joining it there has around it.
fn body_radius_at(grid: &Grid, v: f32) -> f32 {
    let mut near: Vec<f32> = join_ring(grid, v).iter().map(|&i| grid.radius[i]).collect();
    near.sort_by(f32::total_cmp);
    near.get(near.len() / 2).copied().unwrap_or(0.0)
}

/// Gives every gutter texel (`gutter[i]`) the albedo and height of the painted texel nearest to
/// it: a breadth-first flood over the atlas (`size`² texels, 4 neighbours) from the painted
/// texels that touch a gutter, in index order, so the result is deterministic. It needs no
/// chart rectangle: whatever lies beside a gutter is what it repeats.
fn fill_gutters(out: &mut [u8], height: &mut [u16], size: usize, gutter: &[bool]) {
    for [i, j] in gutter_sources(size, gutter) {
        let (i, j) = (i as usize, j as usize);
        out.copy_within(j * 4..j * 4 + 4, i * 4);
        height[i] = height[j];
    }
}

/// `[gutter, source]` for every gutter texel the flood of [`fill_gutters`] reaches, in index
/// order: the painted texel it copies.
fn gutter_sources(size: usize, gutter: &[bool]) -> Vec<[u32; 2]> {
    let n = gutter.len();
    let mut from = vec![u32::MAX; n];
    let near = |i: usize, f: &mut dyn FnMut(usize)| {
        let (x, y) = (i % size, i / size);
        if x > 0 {
            f(i - 1);
        }
        if x + 1 < size {
            f(i + 1);
        }
        if y > 0 {
            f(i - size);
        }
        if y + 1 < size {
            f(i + size);
        }
    };
    let mut queue = std::collections::VecDeque::new();
    for i in (0..n).filter(|&i| !gutter[i]) {
        let mut touches = false;
        near(i, &mut |j| touches |= gutter[j]);
        if touches {
            from[i] = i as u32;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        let src = from[i];
        near(i, &mut |j| {
            if gutter[j] && from[j] == u32::MAX {
                from[j] = src;
                queue.push_back(j);
            }
        });
    }
    (0..n)
        .filter(|&i| gutter[i] && from[i] != u32::MAX)
        .map(|i| [i as u32, from[i]])
        .collect()
}

/// The fibre noise of a part region (24 cells around the part, 3 along): what its paint streaks
/// along ([`PartPainter`]) and what staggers its ageing onsets
/// ([`super::psystem::part_onsets`]), each with its own key.
pub(crate) fn part_fibres(salt: u32) -> Field {
    Field::Noise {
        cells_u: 24,
        cells_v: 3,
        octaves: 2,
        low: 0.0,
        high: 1.0,
        salt,
    }
}

/// Paints one part kind's atlas region.
struct PartPainter<'a> {
    rect: atlas::ChartRect,
    paint: &'a PartPaint,
    chans: [Vec<[f32; 2]>; 3],
    fibres: Compiled,
}

impl<'a> PartPainter<'a> {
    fn new(
        kind: crate::PartKind,
        paint: &'a PartPaint,
        salt: u32,
        limits: &Limits,
    ) -> Result<Self, String> {
        let fibres = part_fibres(salt);
        Ok(PartPainter {
            rect: atlas::part_rect(kind),
            paint,
            chans: [0, 1, 2].map(|c| paint.gradient.iter().map(|k| [k.at, k.rgb[c]]).collect()),
            fibres: Compiled::new(&fibres, 0, limits)?,
        })
    }

    /// The albedo (alpha = smoothness) and relief in mm at atlas point `uv` of the region.
    fn paint(&self, uv: [f32; 2]) -> ([u8; 4], f32) {
        let [u, v] = self.rect.to_local(uv).map(|x| x.clamp(0.0, 1.0));
        let f = self.fibres.eval(u, v) - 0.5;
        let shade = 1.0 + self.paint.fibres * f;
        let mut o = [0u8; 4];
        for (ch, o) in o.iter_mut().take(3).enumerate() {
            let c = if self.chans[ch].is_empty() {
                DEFAULT_RGB[ch]
            } else {
                super::field::piecewise(&self.chans[ch], v)
            };
            *o = ((c * shade).clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        }
        o[3] = roughness_to_smoothness(self.paint.roughness);
        (o, self.paint.height_mm * 2.0 * f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gutters_copy_their_nearest_painted_texel() {
        // A 6 × 3 atlas: painted columns 0 and 5 (values 10 + y and 50 + y), gutters between.
        let (size, n) = (6usize, 36usize);
        let mut gutter = vec![false; n];
        let (mut out, mut height) = (vec![0u8; n * 4], vec![0u16; n]);
        for i in 0..n {
            let (x, y) = (i % size, i / size);
            match x {
                0 => height[i] = 10 + y as u16,
                5 => height[i] = 50 + y as u16,
                _ => gutter[i] = true,
            }
            out[i * 4] = height[i] as u8;
        }
        fill_gutters(&mut out, &mut height, size, &gutter);
        for i in 0..n {
            let (x, y) = (i % size, i / size);
            let want = if x <= 2 { 10 + y } else { 50 + y } as u16;
            assert_eq!(
                (height[i], u16::from(out[i * 4])),
                (want, want),
                "texel ({x}, {y})"
            );
        }
    }
}
