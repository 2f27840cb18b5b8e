//! # UV quality figures: anisotropy and texel density from the UV Jacobian
//!
//! For each triangle, the Jacobian `J` of the map from atlas UV to the surface (3 × 2, metres per
//! unit of `u` and `v`) is `[e₁ e₂] · [d₁ d₂]⁻¹` with `eₖ` the triangle's 3D edges and `dₖ` its
//! UV edges (the same per-face derivatives as the tangent frames of Lengyel 2001). Its singular
//! values `σ₁ ≥ σ₂` are the lengths one UV unit covers along the most and least stretched
//! directions (Sander, Snyder, Gortler and Hoppe, *Texture mapping progressive meshes*,
//! SIGGRAPH 2001, §3: the stretch metric): a square texel (the atlas is square) becomes a
//! `σ₁ × σ₂` rectangle. **Anisotropy** is `σ₁ / σ₂` (1 for a conformal map); **texel density** is
//! `1 / (σ₁σ₂)`, UV area per surface area. Both are weighted by the triangle's surface area, so a
//! percentile is the share of the *surface* at or below a value, whatever the tessellation.
//! A triangle whose UV area is zero counts as infinitely anisotropic; one whose UV orientation
//! disagrees with most of the surface's counts as **flipped** (a UV fold, as around a twisted pole).

use glam::{DVec2, DVec3};

use crate::{Error, Mesh, Result};

/// Area-weighted UV figures of a set of triangles ([`uv_stats`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UvStats {
    /// Surface area of the triangles in m².
    pub area_m2: f64,
    /// Median anisotropy `σ₁ / σ₂` (area-weighted).
    pub anisotropy_median: f64,
    /// 90th percentile of the anisotropy.
    pub anisotropy_p90: f64,
    /// Share of the surface whose anisotropy exceeds 2 (texels stretched more than 2:1).
    pub above_2_to_1: f64,
    /// Median texel density `1 / (σ₁σ₂)` (UV area per m² of surface).
    pub density_median: f64,
    /// 99th percentile over median of the texel density (how much denser the densest 1 % is).
    pub density_p99_over_median: f64,
    /// Median over 1st percentile of the texel density (how much sparser the sparsest 1 % is).
    pub density_median_over_p1: f64,
    /// Share of the surface whose UV orientation is the minority one (folded or mirrored UVs).
    pub flipped: f64,
}

/// Where on a body chart or a branch slot one skin triangle lies and how its texels are
/// stretched there ([`chart_points`]): what the `--where` table of the `uv_stats` example bins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartPoint {
    /// The skin chart its UV centroid lies in: 0 the band, a branch slot (`1..=`
    /// [`crate::atlas::Layout::slots`]), else a cap's id ([`crate::atlas::CAP_CHARTS`]).
    pub chart: u16,
    /// How far out it lies: on a cap, its UV distance from the pole over the cap's radius at
    /// the cut on its turn (0 the pole, 1 the cut ring, past 1 the cap's ghosts); on the band,
    /// its arc share from the root cut (0) to the tip cut (1); in a slot, its local `v` (the
    /// branch's root 0, its tip 1).
    pub radius: f64,
    /// Its turn around the body in the atlas, `[0, 1)` (a cap's sector unrolled): the item's
    /// own turn, which differs from the sweep's `u` where `caps::ItemArcs::turn` spreads it by
    /// the item's rings; in a slot, its local `u` (around its branch).
    pub turn: f64,
    /// Surface area in m².
    pub area: f64,
    /// Anisotropy `σ₁ / σ₂` (as [`uv_stats`]).
    pub anisotropy: f64,
    /// Millimetres one atlas unit covers outwards (a cap's radial direction in the atlas, the
    /// band's `v`) over those it covers around (square to it): above 1 the texels are
    /// stretched outwards on the surface (along the meridians), below 1 around the rings.
    pub out_over_around: f64,
    /// How far from square (degrees, signed) the surface images of the atlas's outward and
    /// around directions meet: the shear part of the anisotropy.
    pub shear_deg: f64,
    /// Texel density `1 / (σ₁σ₂)` (as [`uv_stats`]).
    pub density: f64,
}

/// Per skin triangle of `indices` whose UV centroid lies in a body chart of `layout` (the band
/// or a cap) or one of its branch slots (parts skipped) with surface and UV area: where it lies
/// on that chart and how its texels are stretched there ([`ChartPoint`]). Empty without cap
/// charts or when an index is out of range or the count is not a multiple of 3.
pub fn chart_points(
    mesh: &Mesh,
    indices: &[u32],
    layout: &crate::atlas::Layout,
) -> Vec<ChartPoint> {
    use crate::atlas::CAP_CHARTS;
    let Some(caps) = &layout.caps else {
        return Vec::new();
    };
    let n = mesh.positions.len().min(mesh.uvs.len());
    if indices.len() % 3 != 0 || indices.iter().any(|&i| i as usize >= n) {
        return Vec::new();
    }
    let cut_v = caps.cut.map(|a| caps.v_at(a));
    let body = layout.body;
    let mut out = Vec::with_capacity(indices.len() / 3);
    for t in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| DVec3::from(mesh.positions[t[k] as usize].map(f64::from)));
        let q = [0, 1, 2].map(|k| DVec2::from(mesh.uvs[t[k] as usize].map(f64::from)));
        let c = (q[0] + q[1] + q[2]) / 3.0;
        let cf = [c.x as f32, c.y as f32];
        let Some(chart) = layout.chart_at(cf) else {
            continue;
        };
        let (radius, turn, out_dir) = if chart == 0 {
            let l = body.to_local(cf);
            let a = caps.band_arc[0] + (caps.band_arc[1] - caps.band_arc[0]) * l[1];
            let share = (a - caps.cut[0]) / (caps.cut[1] - caps.cut[0]);
            (f64::from(share), f64::from(l[0]), DVec2::Y)
        } else if let Some(k) = CAP_CHARTS.iter().position(|&id| id == chart) {
            let d = c - DVec2::from(caps.centre[k].map(f64::from));
            let rho = d.length();
            let (u, _) = caps.cap_from_atlas(k, cf);
            let rim = f64::from(caps.cap_radius(k, u, cut_v[k]));
            if rho <= 0.0 || rim <= 0.0 {
                continue;
            }
            (rho / rim, f64::from(u), d / rho)
        } else if (1..=layout.slots).contains(&chart) {
            // A branch slot: its local `v` from the root (0) to the tip (1), its turn `u`.
            let l = layout.chart_rect(chart).to_local(cf);
            (f64::from(l[1]), f64::from(l[0]), DVec2::Y)
        } else {
            continue;
        };
        let (area, anisotropy, density, signed) = triangle_figures(p, q);
        if area.is_nan() || area <= 0.0 || signed == 0.0 {
            continue;
        }
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
        let det = d1.perp_dot(d2);
        let ju = (e1 * d2.y - e2 * d1.y) / det;
        let jv = (e2 * d1.x - e1 * d2.x) / det;
        let around_dir = out_dir.perp();
        let along = ju * out_dir.x + jv * out_dir.y;
        let around = ju * around_dir.x + jv * around_dir.y;
        let (lo, la) = (along.length(), around.length());
        if lo * la <= 0.0 {
            continue;
        }
        let cos = (along.dot(around) / (lo * la)).clamp(-1.0, 1.0);
        out.push(ChartPoint {
            chart,
            radius,
            turn,
            area,
            anisotropy,
            out_over_around: lo / la,
            shear_deg: 90.0 - libm::acos(cos).to_degrees(),
            density,
        });
    }
    out
}

/// Per-triangle figures: `(surface area m², anisotropy, density, signed UV area)`.
fn triangle_figures(p: [DVec3; 3], q: [DVec2; 3]) -> (f64, f64, f64, f64) {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
    let area = 0.5 * e1.cross(e2).length();
    let det = d1.perp_dot(d2);
    if det.abs() < 1e-18 * (d1.length_squared() + d2.length_squared()).max(1e-300) || det == 0.0 {
        return (area, f64::INFINITY, f64::INFINITY, 0.0);
    }
    // J = [e1 e2] · inverse([d1 d2]); columns ∂p/∂u and ∂p/∂v.
    let ju = (e1 * d2.y - e2 * d1.y) / det;
    let jv = (e2 * d1.x - e1 * d2.x) / det;
    // Singular values from the 2 × 2 first fundamental form JᵀJ = [[a, b], [b, c]].
    let (a, b, c) = (ju.dot(ju), ju.dot(jv), jv.dot(jv));
    let mean = 0.5 * (a + c);
    let diff = (0.25 * (a - c) * (a - c) + b * b).sqrt();
    let s1 = (mean + diff).max(0.0).sqrt();
    let s2 = (mean - diff).max(0.0).sqrt();
    let aniso = if s2 > 0.0 { s1 / s2 } else { f64::INFINITY };
    let density = if s1 * s2 > 0.0 {
        1.0 / (s1 * s2)
    } else {
        f64::INFINITY
    };
    (area, aniso, density, 0.5 * det)
}

/// The area-weighted `q`-quantile of `(value, weight)` pairs (sorted here): the smallest value
/// at which the cumulative weight reaches `q` of the total; NaN when there are none.
pub fn weighted_quantile(pairs: &mut [(f64, f64)], q: f64) -> f64 {
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    let total: f64 = pairs.iter().map(|p| p.1).sum();
    let goal = q * total;
    let mut acc = 0.0;
    for &(v, w) in pairs.iter() {
        acc += w;
        if acc >= goal {
            return v;
        }
    }
    pairs.last().map_or(f64::NAN, |p| p.0)
}

/// The UV figures of the triangles `indices` of `mesh` (see the module doc), e.g. a LOD's skin
/// `&mesh.indices[..mesh.skin_index_count()]`. Triangles of zero surface area carry no weight.
///
/// Fails with [`Error::Argument`] when the index count is not a multiple of 3, an index is past
/// the mesh's vertices or UVs, or the triangles have no surface area.
pub fn uv_stats(mesh: &Mesh, indices: &[u32]) -> Result<UvStats> {
    if indices.len() % 3 != 0 {
        return Err(Error::argument(
            "indices",
            format!(
                "{} indices are not whole triangles (a multiple of 3)",
                indices.len()
            ),
        ));
    }
    let n = mesh.positions.len().min(mesh.uvs.len());
    if let Some(&i) = indices.iter().find(|&&i| i as usize >= n) {
        return Err(Error::argument(
            "indices",
            format!("index {i} is past the mesh's {n} vertices with UVs"),
        ));
    }
    let mut aniso = Vec::with_capacity(indices.len() / 3);
    let mut density = Vec::with_capacity(indices.len() / 3);
    let (mut area, mut above, mut pos, mut neg) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for t in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| DVec3::from(mesh.positions[t[k] as usize].map(f64::from)));
        let q = [0, 1, 2].map(|k| DVec2::from(mesh.uvs[t[k] as usize].map(f64::from)));
        let (a, an, d, signed) = triangle_figures(p, q);
        if a.is_nan() || a <= 0.0 {
            continue;
        }
        area += a;
        if an > 2.0 {
            above += a;
        }
        if signed > 0.0 {
            pos += a;
        } else if signed < 0.0 {
            neg += a;
        }
        aniso.push((an, a));
        density.push((d, a));
    }
    if area.is_nan() || area <= 0.0 {
        return Err(Error::argument(
            "indices",
            "the triangles have no surface area",
        ));
    }
    let d50 = weighted_quantile(&mut density, 0.5);
    let d99 = weighted_quantile(&mut density, 0.99);
    let d01 = weighted_quantile(&mut density, 0.01);
    Ok(UvStats {
        area_m2: area,
        anisotropy_median: weighted_quantile(&mut aniso, 0.5),
        anisotropy_p90: weighted_quantile(&mut aniso, 0.9),
        above_2_to_1: above / area,
        density_median: d50,
        density_p99_over_median: d99 / d50,
        density_median_over_p1: d50 / d01,
        flipped: pos.min(neg) / area,
    })
}

/// Per chart of `layout` (the chart of each triangle's UV centroid, [`Layout::chart_at`];
/// triangles outside every chart skipped), how many texel centres of a `size × size` atlas two
/// or more of the triangles `indices` of `mesh` cover (strictly inside each): a fold or an
/// overlap inside one chart, which the flipped share ([`UvStats::flipped`]) misses where the
/// folded triangles' orientations agree (one region laid over another, both facing up) or
/// carry little area. Charts with none are left out; sorted by chart. Empty when an index is
/// out of range or the count is not a multiple of 3.
///
/// [`Layout::chart_at`]: crate::atlas::Layout::chart_at
pub fn texel_overlaps(
    mesh: &Mesh,
    indices: &[u32],
    layout: &crate::atlas::Layout,
    size: u32,
) -> Vec<(u16, usize)> {
    let n = mesh.uvs.len();
    if indices.len() % 3 != 0 || indices.iter().any(|&i| i as usize >= n) || size == 0 {
        return Vec::new();
    }
    let side = size as usize;
    let mut cover: std::collections::BTreeMap<u16, Vec<u8>> = std::collections::BTreeMap::new();
    for t in indices.chunks_exact(3) {
        let q = [0, 1, 2].map(|k| DVec2::from(mesh.uvs[t[k] as usize].map(f64::from)));
        let c = (q[0] + q[1] + q[2]) / 3.0;
        let Some(chart) = layout.chart_at([c.x as f32, c.y as f32]) else {
            continue;
        };
        let det = (q[1] - q[0]).perp_dot(q[2] - q[0]);
        if det.is_nan() || det == 0.0 {
            continue;
        }
        let grid = cover.entry(chart).or_insert_with(|| vec![0u8; side * side]);
        let lo = q[0].min(q[1]).min(q[2]) * size as f64 - 0.5;
        let hi = q[0].max(q[1]).max(q[2]) * size as f64 - 0.5;
        let (x0, y0) = (lo.x.ceil().max(0.0) as usize, lo.y.ceil().max(0.0) as usize);
        let (x1, y1) = (
            (hi.x.floor().min(size as f64 - 1.0)).max(-1.0),
            (hi.y.floor().min(size as f64 - 1.0)).max(-1.0),
        );
        if x1 < 0.0 || y1 < 0.0 {
            continue;
        }
        for y in y0..=y1 as usize {
            for x in x0..=x1 as usize {
                let at = DVec2::new(
                    (x as f64 + 0.5) / size as f64,
                    (y as f64 + 0.5) / size as f64,
                );
                let b1 = (at - q[0]).perp_dot(q[2] - q[0]) / det;
                let b2 = (q[1] - q[0]).perp_dot(at - q[0]) / det;
                let eps = 1e-9;
                if b1 > eps && b2 > eps && b1 + b2 < 1.0 - eps {
                    let cell = &mut grid[y * side + x];
                    *cell = cell.saturating_add(1);
                }
            }
        }
    }
    cover
        .into_iter()
        .map(|(chart, g)| (chart, g.iter().filter(|&&c| c >= 2).count()))
        .filter(|&(_, count)| count > 0)
        .collect()
}

/// The area-weighted median over the triangles of `indices` whose UV centroid lies in `rect` of
/// `|∂p/∂u| / |∂p/∂v|`, the millimetres one atlas unit covers along `u` over those along `v` (1:
/// texels as long as wide on the median of that surface); `None` when no triangle with a
/// non-degenerate UV lies there, an index is out of range or the index count is not a multiple
/// of 3.
pub fn stretch_ratio(mesh: &Mesh, indices: &[u32], rect: &crate::atlas::ChartRect) -> Option<f64> {
    if indices.len() % 3 != 0 {
        return None;
    }
    let n = mesh.positions.len().min(mesh.uvs.len());
    let mut logs: Vec<(f64, f64)> = Vec::new();
    for t in indices.chunks_exact(3) {
        if t.iter().any(|&i| i as usize >= n) {
            return None;
        }
        let p = [0, 1, 2].map(|k| DVec3::from(mesh.positions[t[k] as usize].map(f64::from)));
        let q = [0, 1, 2].map(|k| DVec2::from(mesh.uvs[t[k] as usize].map(f64::from)));
        let c = (q[0] + q[1] + q[2]) / 3.0;
        if !rect.contains([c.x as f32, c.y as f32]) {
            continue;
        }
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
        let det = d1.perp_dot(d2);
        let area = 0.5 * e1.cross(e2).length();
        if det == 0.0 || area.is_nan() || area <= 0.0 {
            continue;
        }
        let ju = (e1 * d2.y - e2 * d1.y) / det;
        let jv = (e2 * d1.x - e1 * d2.x) / det;
        let r = libm::log(ju.length() / jv.length());
        if r.is_finite() {
            logs.push((r, area));
        }
    }
    if logs.is_empty() {
        return None;
    }
    Some(libm::exp(weighted_quantile(&mut logs, 0.5)))
}

/// What [`tangent_faults`] finds on one LOD's skin: how its tangent frames follow its UVs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TangentFaults {
    /// Corners of unflipped triangles (UV orientation the majority one, by surface area).
    pub corners: usize,
    /// Those whose tangent points against the triangle's `∂p/∂u` or whose bitangent sign `w`
    /// disagrees with its UV orientation.
    pub faults: usize,
    /// Corners at a point whose unflipped triangles agree on the way `u` runs whose tangent is
    /// more than the bar from their mean `∂p/∂u`, points against their own triangle's
    /// `∂p/∂u`, or has the wrong `w`.
    pub strict: usize,
    /// The vertex of the first such corner (0 when there is none).
    pub strict_vertex: u32,
    /// The largest angle (degrees) between a tangent and its point's mean `∂p/∂u`, over points
    /// whose triangles agree.
    pub worst: f32,
    /// Where [`Self::worst`] is: the vertex.
    pub worst_vertex: u32,
    /// Skin vertices none of whose triangles has UV area (no `∂p/∂u` of their own).
    pub lonely: usize,
    /// Those more than the bar from the frame that stands in for theirs (where the frames it
    /// is made of agree): the mean `∂p/∂u` of their point's unflipped triangles (its copies'),
    /// else of their neighbours' points (the other corners of their triangles, in their chart),
    /// else of the nearest point in their chart that has unflipped triangles.
    pub lonely_strict: usize,
    /// The largest such angle (degrees).
    pub lonely_worst: f32,
    /// Where [`Self::lonely_worst`] is: the vertex.
    pub lonely_worst_vertex: u32,
    /// Lonely vertices with no point of their chart's to take a frame from, or whose tangent is
    /// not a unit vector square to its normal: a frame left unset.
    pub unframed: usize,
}

/// How the tangent frames of one LOD's skin follow its UVs ([`TangentFaults`]), with `bar` the
/// most degrees a tangent may lie off the mean `∂p/∂u` where a point's triangles agree.
///
/// A point is a position at one UV (one texel there, so one frame); its triangles agree when
/// their `∂p/∂u`, projected on the tangent plane, are pairwise less than 90° apart: then their
/// area-weighted mean (what the tangent is) is less than 90° from each, so every corner can be
/// right. Where they do not (a fan around a branch's pole in its rectangle chart, a sliver whose
/// UVs were clamped onto a chart's edge, a fold left), no one tangent fits all their corners. A
/// vertex whose triangles all have zero UV area has no `∂p/∂u` of its own; its frame should
/// follow its neighbours', or where none has one, the nearest point's of its chart that has.
/// Runs in `O(n log n)` plus, per vertex with no framed neighbour, a scan of the skin.
pub fn tangent_faults(mesh: &Mesh, layout: &crate::atlas::Layout, bar: f32) -> TangentFaults {
    use glam::{Vec2, Vec3};
    let skin = &mesh.indices[..mesh.skin_index_count()];
    let mut faces = Vec::with_capacity(skin.len() / 3);
    let (mut pos, mut neg) = (0.0f64, 0.0f64);
    for t in skin.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| Vec3::from(mesh.positions[t[k] as usize]));
        let q = [0, 1, 2].map(|k| Vec2::from(mesh.uvs[t[k] as usize]));
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
        let det = d1.perp_dot(d2);
        let area = f64::from(e1.cross(e2).length());
        if det > 0.0 {
            pos += area;
        } else if det < 0.0 {
            neg += area;
        }
        let ju = (e1 * d2.y - e2 * d1.y) / det;
        let jv = (e2 * d1.x - e1 * d2.x) / det;
        faces.push((det, ju, jv, area));
    }
    let sign = if pos >= neg { 1.0 } else { -1.0 };
    let good = |f: &(f32, Vec3, Vec3, f64)| {
        f.0 * sign > 0.0 && f.3 > 0.0 && f.1.is_finite() && f.2.is_finite()
    };
    // Per point of the surface and the atlas (the copies of one position at one UV, which one
    // texel covers), its unflipped triangles' unit ∂p/∂u on the tangent plane, with their area.
    let mut point_of = std::collections::BTreeMap::new();
    let point: Vec<usize> = (0..mesh.positions.len())
        .map(|i| {
            let k = (
                mesh.positions[i].map(f32::to_bits),
                mesh.uvs[i].map(f32::to_bits),
            );
            let next = point_of.len();
            *point_of.entry(k).or_insert(next)
        })
        .collect();
    let mut around: Vec<Vec<(Vec3, f32)>> = vec![Vec::new(); point_of.len()];
    for (t, f) in skin.chunks_exact(3).zip(&faces) {
        if !good(f) {
            continue;
        }
        for &i in t {
            let n = Vec3::from(mesh.normals[i as usize]);
            let d = (f.1 - n * n.dot(f.1)).normalize_or_zero();
            around[point[i as usize]].push((d, f.3 as f32));
        }
    }
    let agrees = |a: &[(Vec3, f32)]| {
        a.iter()
            .enumerate()
            .all(|(k, x)| a[k + 1..].iter().all(|y| x.0.dot(y.0) > 0.0))
    };
    let mean = |a: &[(Vec3, f32)]| {
        a.iter()
            .map(|x| x.0 * x.1)
            .sum::<Vec3>()
            .normalize_or_zero()
    };
    let angle = |g: [f32; 4], m: Vec3| {
        let t = Vec3::new(g[0], g[1], g[2]).normalize_or_zero();
        libm::acosf(t.dot(m).clamp(-1.0, 1.0)).to_degrees()
    };
    let agree: Vec<bool> = around.iter().map(|a| agrees(a)).collect();
    let mut r = TangentFaults::default();
    for (t, f) in skin.chunks_exact(3).zip(&faces) {
        if !good(f) {
            continue;
        }
        for &i in t {
            r.corners += 1;
            let g = mesh.tangents[i as usize];
            let tan = Vec3::new(g[0], g[1], g[2]);
            // glTF: bitangent = cross(normal, tangent) · w, so `w` is the side of the tangent
            // that `v` runs to: the UV orientation of the (unflipped) triangle.
            let wrong_w = g[3] * sign <= 0.0;
            if tan.dot(f.1) <= 0.0 || wrong_w {
                r.faults += 1;
            }
            let at = point[i as usize];
            if agree[at] {
                let a = angle(g, mean(&around[at]));
                if a > r.worst {
                    r.worst = a;
                    r.worst_vertex = i;
                }
                if a > bar || wrong_w || tan.dot(f.1) <= 0.0 {
                    if r.strict == 0 {
                        r.strict_vertex = i;
                    }
                    r.strict += 1;
                }
            }
        }
    }
    // Vertices none of whose triangles has UV area: their point's unflipped triangles (those of
    // its copies) stand in, or where it has none, their neighbours' (the other corners of their
    // triangles in their chart), or where none has any, the nearest point's of their chart.
    // A vertex has UV area of its own where any triangle of its point (its position at its UV,
    // one frame in `caps::skin_tangents`) has: a copy whose triangles are all slivers shares the
    // frame of its point's others (orange seed 28 at deformity 1: a sliver's corner at the point
    // of a flipped triangle's, which took that triangle's frame, 132° off the neighbours').
    let mut point_has = vec![false; point_of.len()];
    let mut in_skin = vec![false; mesh.positions.len()];
    for (t, f) in skin.chunks_exact(3).zip(&faces) {
        for &i in t {
            in_skin[i as usize] = true;
            point_has[point[i as usize]] |= f.0 != 0.0 && f.3 > 0.0;
        }
    }
    let has_own: Vec<bool> = point.iter().map(|&p| point_has[p]).collect();
    let chart: Vec<Option<u16>> = mesh.uvs.iter().map(|&uv| layout.chart_at(uv)).collect();
    let mut near: Vec<Vec<(Vec3, f32)>> = (0..mesh.positions.len())
        .map(|i| match has_own[i] {
            true => Vec::new(),
            false => around[point[i]].clone(),
        })
        .collect();
    for t in skin.chunks_exact(3) {
        for &i in t.iter().filter(|&&i| !has_own[i as usize]) {
            if !around[point[i as usize]].is_empty() {
                continue;
            }
            let n = Vec3::from(mesh.normals[i as usize]);
            for &j in t
                .iter()
                .filter(|&&j| chart[j as usize] == chart[i as usize])
            {
                for &(d, a) in &around[point[j as usize]] {
                    near[i as usize].push(((d - n * n.dot(d)).normalize_or_zero(), a));
                }
            }
        }
    }
    for i in (0..mesh.positions.len()).filter(|&i| in_skin[i] && !has_own[i]) {
        r.lonely += 1;
        let g = mesh.tangents[i];
        let n = Vec3::from(mesh.normals[i]);
        let tan = Vec3::new(g[0], g[1], g[2]);
        if (tan.length() - 1.0).abs() > 1e-3 || tan.dot(n).abs() > 1e-3 || g[3].abs() != 1.0 {
            r.unframed += 1;
            continue;
        }
        if near[i].is_empty() {
            // The nearest skin vertex of the chart whose point has unflipped triangles.
            let p = Vec3::from(mesh.positions[i]);
            let best = (0..mesh.positions.len())
                .filter(|&j| in_skin[j] && chart[j] == chart[i] && !around[point[j]].is_empty())
                .min_by(|&a, &b| {
                    let d = |j: usize| Vec3::from(mesh.positions[j]).distance_squared(p);
                    d(a).total_cmp(&d(b)).then(a.cmp(&b))
                });
            let Some(j) = best else {
                r.unframed += 1;
                continue;
            };
            for &(d, a) in &around[point[j]] {
                near[i].push(((d - n * n.dot(d)).normalize_or_zero(), a));
            }
        }
        if agrees(&near[i]) {
            let a = angle(g, mean(&near[i]));
            if a > r.lonely_worst {
                r.lonely_worst = a;
                r.lonely_worst_vertex = i as u32;
            }
            if a > bar {
                r.lonely_strict += 1;
            }
        }
    }
    r
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A flat `w × h` m rectangle split in two triangles, CCW seen from +Z, with the given UVs of
    /// its corners (0,0) (w,0) (w,h) (0,h), appended to `mesh`.
    fn rect(mesh: &mut Mesh, origin: [f32; 2], w: f32, h: f32, uv: [[f32; 2]; 4]) {
        let b = mesh.positions.len() as u32;
        let [x, y] = origin;
        mesh.positions.extend([
            [x, y, 0.0],
            [x + w, y, 0.0],
            [x + w, y + h, 0.0],
            [x, y + h, 0.0],
        ]);
        mesh.uvs.extend(uv);
        mesh.indices.extend([b, b + 1, b + 2, b, b + 2, b + 3]);
    }

    #[test]
    fn a_region_laid_over_another_in_one_chart_is_counted_and_a_strip_is_not() {
        // Two 0.1 m squares side by side on the surface, mapped side by side in the body
        // rectangle: nothing covers a texel centre twice.
        let layout = crate::atlas::Layout::default();
        let b = layout.body;
        let at = |u: f32, v: f32| b.to_atlas(u, v);
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            0.1,
            0.1,
            [at(0.0, 0.0), at(0.5, 0.0), at(0.5, 1.0), at(0.0, 1.0)],
        );
        rect(
            &mut m,
            [0.1, 0.0],
            0.1,
            0.1,
            [at(0.5, 0.0), at(1.0, 0.0), at(1.0, 1.0), at(0.5, 1.0)],
        );
        assert!(texel_overlaps(&m, &m.indices, &layout, 128).is_empty());
        // The second square laid over the first's right half, facing the same way (no
        // triangle flipped): the shared quarter of the body is counted, in the body's chart.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            0.1,
            0.1,
            [at(0.0, 0.0), at(0.5, 0.0), at(0.5, 1.0), at(0.0, 1.0)],
        );
        rect(
            &mut m,
            [0.1, 0.0],
            0.1,
            0.1,
            [at(0.25, 0.0), at(0.75, 0.0), at(0.75, 1.0), at(0.25, 1.0)],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert_eq!(s.flipped, 0.0, "{s:?}");
        let o = texel_overlaps(&m, &m.indices, &layout, 128);
        let chart = layout.chart_at(at(0.4, 0.5)).unwrap();
        let texels = (0.25 * (b.u1 - b.u0) * 128.0) * ((b.v1 - b.v0) * 128.0);
        assert_eq!(o.len(), 1, "{o:?}");
        assert_eq!(o[0].0, chart, "{o:?}");
        assert!(
            (o[0].1 as f32 - texels).abs() <= 0.1 * texels,
            "{o:?} against {texels}"
        );
    }

    #[test]
    fn stretched_rectangle_has_its_aspect_as_anisotropy() {
        // 0.3 × 0.1 m on the unit UV square: σ = 0.3 and 0.1, anisotropy 3, density 1/0.03.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            0.3,
            0.1,
            [[0., 0.], [1., 0.], [1., 1.], [0., 1.]],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert!((s.anisotropy_median - 3.0).abs() < 1e-5, "{s:?}");
        assert!((s.anisotropy_p90 - 3.0).abs() < 1e-5);
        assert!((s.density_median - 1.0 / 0.03).abs() < 1e-3);
        assert!((s.density_p99_over_median - 1.0).abs() < 1e-9);
        assert_eq!(s.above_2_to_1, 1.0);
        assert_eq!(s.flipped, 0.0);
        assert!((s.area_m2 - 0.03).abs() < 1e-7);
        // Indices that are not whole triangles are an error naming them, not silently cut.
        let e = uv_stats(&m, &m.indices[..m.indices.len() - 1]).unwrap_err();
        assert!(e.to_string().contains("indices"), "{e}");
    }

    #[test]
    fn rotated_and_sheared_maps_give_their_singular_values() {
        // UVs of a square rotated by 30° and scaled 2:1 along the rotated axes: the singular values
        // do not depend on the rotation, so anisotropy is 2 exactly.
        let (c, s) = (
            libm::cosf(30f32.to_radians()),
            libm::sinf(30f32.to_radians()),
        );
        let map = |x: f32, y: f32| [0.5 + 0.2 * (c * x - s * y), 0.5 + 0.1 * (s * x + c * y)];
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            1.0,
            1.0,
            [map(0., 0.), map(1., 0.), map(1., 1.), map(0., 1.)],
        );
        let st = uv_stats(&m, &m.indices).unwrap();
        assert!((st.anisotropy_median - 2.0).abs() < 1e-4, "{st:?}");
        // A shear u = x + y, v = y on a unit square: JᵀJ of the inverse map has singular values
        // φ and 1/φ (φ the golden ratio), anisotropy φ².
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            1.0,
            1.0,
            [[0., 0.], [1., 0.], [2., 1.], [1., 1.]],
        );
        let st = uv_stats(&m, &m.indices).unwrap();
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        assert!((st.anisotropy_median - phi * phi).abs() < 1e-4, "{st:?}");
        assert!((st.density_median - 1.0).abs() < 1e-6);
    }

    #[test]
    fn percentiles_are_weighted_by_surface_area() {
        // A 3 m² part at density 1 and a 1 m² part at density 16 (UVs 4× denser each way):
        // 75 % of the surface has the median density, the densest 25 % sets the p99.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            3.0,
            1.0,
            [[0., 0.], [3., 0.], [3., 1.], [0., 1.]],
        );
        rect(
            &mut m,
            [5.0, 0.0],
            1.0,
            1.0,
            [[10., 0.], [14., 0.], [14., 4.], [10., 4.]],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert!((s.density_median - 1.0).abs() < 1e-9, "{s:?}");
        assert!((s.density_p99_over_median - 16.0).abs() < 1e-6);
        assert!((s.density_median_over_p1 - 1.0).abs() < 1e-9);
        assert!((s.anisotropy_median - 1.0).abs() < 1e-9);
        assert_eq!(s.above_2_to_1, 0.0);
        // Weighted the other way (the dense part 3× larger), the median moves to it.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            1.0,
            1.0,
            [[0., 0.], [1., 0.], [1., 1.], [0., 1.]],
        );
        rect(
            &mut m,
            [5.0, 0.0],
            3.0,
            1.0,
            [[10., 0.], [22., 0.], [22., 4.], [10., 4.]],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert!((s.density_median - 16.0).abs() < 1e-6, "{s:?}");
        assert!((s.density_median_over_p1 - 16.0).abs() < 1e-6);
    }

    #[test]
    fn mirrored_and_collapsed_triangles_are_counted() {
        // A mirrored quad (u = −x) beside a normal one of 3× its area: a quarter is flipped.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            3.0,
            1.0,
            [[0., 0.], [3., 0.], [3., 1.], [0., 1.]],
        );
        rect(
            &mut m,
            [5.0, 0.0],
            1.0,
            1.0,
            [[1., 0.], [0., 0.], [0., 1.], [1., 1.]],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert!((s.flipped - 0.25).abs() < 1e-9, "{s:?}");
        assert!((s.anisotropy_p90 - 1.0).abs() < 1e-9);
        // A quad whose UVs collapse onto a line (a pole mapped to one row) is infinitely stretched.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            1.0,
            1.0,
            [[0., 0.], [1., 0.], [1., 0.], [0., 0.]],
        );
        rect(
            &mut m,
            [5.0, 0.0],
            1.0,
            1.0,
            [[0., 0.], [1., 0.], [1., 1.], [0., 1.]],
        );
        let s = uv_stats(&m, &m.indices).unwrap();
        assert!(s.anisotropy_p90.is_infinite(), "{s:?}");
        assert_eq!(s.above_2_to_1, 0.5);
    }

    #[test]
    fn stretch_ratio_is_the_median_of_the_chart() {
        // 0.3 × 0.1 m on the unit square: 0.3 mm per unit along u, 0.1 along v, ratio 3; a
        // second rectangle outside the rectangle asked for is ignored.
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            0.3,
            0.1,
            [[0., 0.], [1., 0.], [1., 1.], [0., 1.]],
        );
        rect(
            &mut m,
            [5.0, 0.0],
            1.0,
            9.0,
            [[2., 2.], [3., 2.], [3., 3.], [2., 3.]],
        );
        let r = crate::atlas::ChartRect {
            u0: 0.0,
            v0: 0.0,
            u1: 1.0,
            v1: 1.0,
        };
        let s = stretch_ratio(&m, &m.indices, &r).unwrap();
        assert!((s - 3.0).abs() < 1e-5, "{s}");
        let empty = crate::atlas::ChartRect {
            u0: 7.0,
            v0: 7.0,
            u1: 8.0,
            v1: 8.0,
        };
        assert_eq!(stretch_ratio(&m, &m.indices, &empty), None);
    }

    /// A flat 3 × 3 grid (normal +z, `u` along +x, `v` along +y, in the default layout's body
    /// chart) with its tangents along +x, a vertex beside it whose triangles have no UV area
    /// (it shares its neighbour's UV), and a sliver of three such vertices apart from the grid.
    pub(crate) fn framed_grid(tangent: [f32; 4]) -> Mesh {
        let mut m = Mesh::default();
        for j in 0..3 {
            for i in 0..3 {
                let (x, y) = (0.01 * i as f32, 0.01 * j as f32);
                m.positions.push([x, y, 0.0]);
                m.uvs.push([0.1 + 20.0 * x, 0.1 + 20.0 * y]);
            }
        }
        for j in 0..2u32 {
            for i in 0..2u32 {
                let a = 3 * j + i;
                m.indices.extend([a, a + 1, a + 4, a, a + 4, a + 3]);
            }
        }
        // Vertex 9 right of the grid's middle right vertex (5), at its UV: its two triangles
        // (with 2 and 5, with 5 and 8) have no UV area.
        m.positions.push([0.03, 0.01, 0.0]);
        m.uvs.push(m.uvs[5]);
        m.indices.extend([2, 9, 5, 5, 9, 8]);
        // Vertices 10-12 at one UV, a sliver with no framed neighbour.
        for k in 0..3 {
            m.positions
                .push([0.1 + 0.01 * (k % 2) as f32, 0.01 * (k / 2) as f32, 0.0]);
            m.uvs.push([0.7, 0.5]);
        }
        m.indices.extend([10, 11, 12]);
        m.normals = vec![[0.0, 0.0, 1.0]; m.positions.len()];
        m.tangents = vec![tangent; m.positions.len()];
        m
    }

    #[test]
    fn tangent_faults_find_turned_mirrored_and_unframed_tangents() {
        let layout = crate::atlas::Layout::default();
        let r = tangent_faults(&framed_grid([1.0, 0.0, 0.0, 1.0]), &layout, 20.0);
        assert_eq!((r.corners, r.faults, r.strict), (24, 0, 0), "{r:?}");
        assert!(r.worst < 1e-3, "{r:?}");
        // Vertex 9 and the sliver's three have no UV area; 9 takes its neighbours' frame, the
        // sliver the nearest framed vertex's (2 or 5, along +x).
        assert_eq!((r.lonely, r.lonely_strict, r.unframed), (4, 0, 0), "{r:?}");
        // Turned 30° about the normal: within 90° of ∂p/∂u, but past the 20° bar everywhere.
        let turn = std::f32::consts::FRAC_PI_6;
        let (c, s) = (libm::cosf(turn), libm::sinf(turn));
        let r = tangent_faults(&framed_grid([c, s, 0.0, 1.0]), &layout, 20.0);
        assert_eq!((r.faults, r.strict, r.lonely_strict), (0, 24, 4), "{r:?}");
        assert!((r.worst - 30.0).abs() < 0.01, "{r:?}");
        // The bitangent's sign mirrored: every corner is a fault.
        let r = tangent_faults(&framed_grid([1.0, 0.0, 0.0, -1.0]), &layout, 20.0);
        assert_eq!((r.faults, r.strict), (24, 24), "{r:?}");
        // One vertex without UV area turned across, one left without a frame.
        let mut m = framed_grid([1.0, 0.0, 0.0, 1.0]);
        m.tangents[9] = [0.0, 1.0, 0.0, 1.0];
        m.tangents[11] = [0.0; 4];
        let r = tangent_faults(&m, &layout, 20.0);
        assert_eq!((r.strict, r.lonely_strict, r.unframed), (0, 1, 1), "{r:?}");
        assert_eq!(r.lonely_worst_vertex, 9, "{r:?}");
        assert!((r.lonely_worst - 90.0).abs() < 0.01, "{r:?}");
    }

    #[test]
    fn bad_input_is_an_argument_error() {
        let mut m = Mesh::default();
        rect(
            &mut m,
            [0.0, 0.0],
            1.0,
            1.0,
            [[0., 0.], [1., 0.], [1., 1.], [0., 1.]],
        );
        assert!(matches!(
            uv_stats(&m, &[0, 1, 9]),
            Err(Error::Argument {
                name: "indices",
                ..
            })
        ));
        assert!(matches!(
            uv_stats(&m, &[0, 0, 1]),
            Err(Error::Argument {
                name: "indices",
                ..
            })
        ));
    }
}
