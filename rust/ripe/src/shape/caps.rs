//! # Cap charts on the skin: the body profile and the cut into band and caps (issue 10 item 4)
//!
//! The uv stage writes the body chart as one rectangle, `u` around and the sweep's `v` along
//! ([`super::uv`]); next to each pole that rectangle squeezes a whole row of texels into a point
//! (a "dartboard with a twisted centre"). [`crate::atlas::Layout::for_profile`] lays out a band
//! and two caps instead (an azimuthal equidistant projection of each end, Snyder, *Map
//! Projections: A Working Manual*, USGS 1987, §25, whose radius is each ray's own meridian arc
//! from the pole, so a ribbed end's rings stay square to its rays); this module measures what that layout needs
//! on the species' base skin ([`measure_profile`]) and moves a skin's body triangles into it
//! ([`place_body_charts`]):
//!
//! 1. each body triangle goes to the chart of the mean arc share of its corners, so the cut is
//!    a closed loop of mesh edges near the layout's cut (the charts' [`crate::atlas::GHOST`]
//!    margins cover the few millimetres the loop strays from it); in a cap, a point lies at the
//!    share of its ray's pole-to-cut arc that the item's own skin has there (`ItemArcs`: the
//!    layout's arcs are the base skin's, a deformed item's meridians are not), so the cut stays
//!    where the layout and the ageing grid have it; in the band, a point lies at the share of
//!    the cut-to-cut arc that the item's skin has there, along a blend of its ray's own
//!    meridian and the mean of the item's rays (`ItemArcs::band_arc`), so the band's rings too
//!    lie where the item's meridians put them, not the base skin's; in every body chart, a
//!    point's turn is its share of the item's rings' arc round the body (`ItemArcs::turn`), so
//!    a side a deformity bulged out gets more of the turn;
//! 2. a vertex used by triangles of two charts is duplicated, one copy per chart, at the same
//!    position and normal: the welded surface stays watertight and the cut is one more UV seam
//!    (the decimator already keeps seams, [`super::decimate`]);
//! 3. after [`untangle`] has opened the UV folds, every skin vertex gets its tangent from the
//!    final UVs (Lengyel 2001, as [`super::uv`] does), summed per frame: one position at one
//!    UV in one chart, a `u` seam's two sides shared where they agree ([`skin_tangents`]; the
//!    pipeline runs it again on every LOD).

use glam::{Vec2, Vec3};

use crate::Mesh;
use crate::atlas::{self, BodyChart, BodyProfile, Layout, RAYS, TURNS};

/// Bins of the sweep's `v` in a measured [`BodyProfile`].
pub const PROFILE_BINS: usize = 64;

/// The base skin's girth and meridian speed per bin of the sweep's `v`, from its body triangles
/// (UVs in the default layout, as the uv stage writes them): per triangle, `∂p/∂u` and `∂p/∂v`
/// solved from its edges and UV differences, into the bin of its centroid; per bin the medians
/// weighted by UV area (over `u` at that `v`). Bins no triangle reached, and the two bins at
/// the poles, take the nearest filled bin's values. Per ray of `u` ([`RAYS`]; ray `j` at
/// `u = (j + 0.5) / RAYS`), the meridian speed per bin is the chord between the skin's points
/// at the bin's two `v` edges on that ray (found in the body triangles' UVs), as its ratio to
/// the mean of those chords over every ray, times the bin's median speed: the per-triangle
/// derivatives scatter by a tenth from one triangle to the next, the points hardly at all. A
/// bin whose ends are not both found on every ray (the pole bins, whose ends are the fans'
/// centres) keeps the median speed on every ray. `None` when no body triangle has a usable
/// parametrisation.
pub fn measure_profile(skin: &Mesh) -> Option<BodyProfile> {
    let body = Layout::default().body;
    let n = PROFILE_BINS;
    // Per bin: (girth, speed, weight) samples, reduced to weighted medians (a pole's fan
    // triangles, squeezed to slivers in UV, give wild derivatives that a mean would keep).
    let mut bins: Vec<Vec<(f32, f32, f64)>> = vec![Vec::new(); n];
    // The body triangles in local (u, v), bucketed for finding the rays' points.
    let mut locate = Locate::new(n);
    let skin_end = skin.skin_index_count();
    for (t, l) in body_triangles(skin, &body, &skin.indices[..skin_end]) {
        let p = [t[0], t[1], t[2]].map(|i| Vec3::from(skin.positions[i as usize]));
        locate.insert(l, p);
        let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
        let (d1, d2) = (l[1] - l[0], l[2] - l[0]);
        let det = d1.x * d2.y - d2.x * d1.y;
        if det.abs() < 1e-12 {
            continue;
        }
        let du = (e1 * d2.y - e2 * d1.y) / det;
        let dv = (e2 * d1.x - e1 * d2.x) / det;
        if !(du.is_finite() && dv.is_finite()) {
            continue;
        }
        // Weighted by UV area: the median over `u` at a given `v`.
        let v = (l[0].y + l[1].y + l[2].y) / 3.0;
        let b = ((v.clamp(0.0, 1.0) * n as f32) as usize).min(n - 1);
        bins[b].push((du.length(), dv.length(), f64::from(det.abs())));
    }
    // The UV-area-weighted median (exact for f32 values carried as f64).
    let median = |s: Vec<(f64, f64)>| -> f32 {
        let mut s = s;
        super::uv_stats::weighted_quantile(&mut s, 0.5) as f32
    };
    let mut girth = vec![f32::NAN; n];
    let mut speed = vec![f32::NAN; n];
    for (b, samples) in bins.iter().enumerate() {
        // The bins at the poles hold the poles' fans and the slivers around them, whose
        // derivatives are wild (an orange's root bin measured 60 km around): they take their
        // neighbours' values.
        if samples.is_empty() || b == 0 || b == n - 1 {
            continue;
        }
        girth[b] = median(samples.iter().map(|s| (f64::from(s.0), s.2)).collect());
        speed[b] = median(samples.iter().map(|s| (f64::from(s.1), s.2)).collect());
    }
    let filled: Vec<usize> = (0..n).filter(|&b| girth[b].is_finite()).collect();
    if filled.is_empty() {
        return None;
    }
    let mut out = BodyProfile {
        girth: vec![0.0; n],
        speed: vec![0.0; n],
        rays: Vec::with_capacity(RAYS),
        turn: Vec::new(),
    };
    let grid = turn_grid(&locate, n);
    out.turn = ring_square_slopes(&grid, n);
    for b in 0..n {
        let src = *filled
            .iter()
            .min_by_key(|&&f| (f as i64 - b as i64).unsigned_abs())
            .expect("not empty");
        out.girth[b] = girth[src];
        out.speed[b] = speed[src];
    }
    // Per ray, its points at the bins' edges; per bin, each ray's chord over their mean.
    let points = ray_grid(&locate, n);
    out.rays = vec![out.speed.clone(); RAYS];
    for b in 0..n {
        let chords: Option<Vec<f32>> = points
            .iter()
            .map(|r| Some((r[b + 1]? - r[b]?).length()))
            .collect();
        let Some(chords) = chords else {
            continue;
        };
        let mean = chords.iter().sum::<f32>() / RAYS as f32;
        if mean.is_nan() || mean <= 0.0 {
            continue;
        }
        for (ray, c) in out.rays.iter_mut().zip(&chords) {
            ray[b] = out.speed[b] * c / mean;
        }
    }
    // The band's `u` lines stay only where they make the base skin's band squarer.
    if let Some(layout) = Layout::for_profile(&out) {
        if !band_lines_pay(&grid, &layout) {
            out.turn.clear();
        }
    }
    Some(out)
}

/// The skin's points along each ray, at `u = (j + 0.5) / RAYS`, `v = i / n` (`grid[j][i]`,
/// `None` where no body triangle of `locate` holds the point).
fn ray_grid(locate: &Locate, n: usize) -> Vec<Vec<Option<Vec3>>> {
    (0..RAYS)
        .map(|j| {
            let u = (j as f32 + 0.5) / RAYS as f32;
            (0..=n)
                .map(|i| locate.point(Vec2::new(u, i as f32 / n as f32)))
                .collect()
        })
        .collect()
}

/// The skin's points at `u = j / TURNS`, `v = i / n` (`grid[i][j]`, `None` where no body
/// triangle of `locate` holds the point).
fn turn_grid(locate: &Locate, n: usize) -> Vec<Vec<Option<Vec3>>> {
    (0..=n)
        .map(|i| {
            (0..TURNS)
                .map(|j| locate.point(Vec2::new(j as f32 / TURNS as f32, i as f32 / n as f32)))
                .collect()
        })
        .collect()
}

/// Whether `layout`'s band `u` lines ([`atlas::Caps::band_u`]) make the base skin's band texels
/// squarer than the sweep's rays would: the area-weighted mean of `ln(anisotropy)²` over the
/// band's owned cells of `grid` ([`turn_grid`]), each cell's map from the skin to the atlas
/// from central differences, at most [`BAND_LINES_GAIN`] of what it is without them.
fn band_lines_pay(grid: &[Vec<Option<Vec3>>], layout: &Layout) -> bool {
    let Some(caps) = &layout.caps else {
        return false;
    };
    if caps.band_u.is_empty() {
        return false;
    }
    let (n, t) = (grid.len() - 1, TURNS);
    let width = layout.body.u1 - layout.body.u0;
    let height = (layout.body.v1 - layout.body.v0) / (caps.band_arc[1] - caps.band_arc[0]);
    let (mut with, mut without, mut area) = (0.0f64, 0.0f64, 0.0f64);
    for i in 1..n {
        let v = |i: usize| i as f32 / n as f32;
        let a = caps.arc_at(v(i));
        if a < caps.cut[0] || a > caps.cut[1] {
            continue;
        }
        let dv = 2.0 / n as f32;
        let da = (caps.arc_at(v(i + 1)) - caps.arc_at(v(i - 1))) / dv * height;
        for j in 0..t {
            let (jm, jp) = ((j + t - 1) % t, (j + 1) % t);
            let around = (grid[i][jm], grid[i][jp]);
            let along = (grid[i - 1][j], grid[i + 1][j]);
            let ((Some(p0), Some(p1)), (Some(q0), Some(q1))) = (around, along) else {
                continue;
            };
            let du = 2.0 / t as f32;
            let (pu, pv) = ((p1 - p0) / du, (q1 - q0) / dv);
            let g = [pu.dot(pu), pu.dot(pv), pv.dot(pv)];
            let det = g[0] * g[2] - g[1] * g[1];
            if det.is_nan() || det <= 0.0 {
                continue;
            }
            let cell = f64::from(det.sqrt());
            let u = |j: usize| j as f32 / t as f32;
            // The band turn's derivatives, `u` unwrapped across the seam.
            let w = |j: usize, i: usize| caps.band_turn(u(j), v(i));
            let mut wu = w(jp, i) - w(jm, i);
            wu -= wu.round();
            let wv = (w(j, i + 1) - w(j, i - 1)) / dv;
            let aniso = |wu: f32, wv: f32| -> f64 {
                // J = [[wu, wv], [0, da]] (atlas per sweep unit), M = J G⁻¹ Jᵀ.
                let (j00, j01, j11) = (wu * width, wv * width, da);
                let gi = [g[2] / det, -g[1] / det, g[0] / det];
                let m00 = j00 * j00 * gi[0] + 2.0 * j00 * j01 * gi[1] + j01 * j01 * gi[2];
                let m01 = j00 * j11 * gi[1] + j01 * j11 * gi[2];
                let m11 = j11 * j11 * gi[2];
                let (tr, dt) = (f64::from(m00 + m11), f64::from(m00 * m11 - m01 * m01));
                let disc = (0.25 * tr * tr - dt).max(0.0).sqrt();
                let (hi, lo) = (0.5 * tr + disc, 0.5 * tr - disc);
                if lo > 0.0 {
                    0.5 * libm::log(hi / lo)
                } else {
                    0.0
                }
            };
            let l1 = aniso(wu / du, wv);
            let l0 = aniso(1.0, 0.0);
            with += cell * l1 * l1;
            without += cell * l0 * l0;
            area += cell;
        }
    }
    area > 0.0 && with < BAND_LINES_GAIN * without
}

/// How much of the base band's mean `ln(anisotropy)²` its `u` lines must keep at most to stay
/// ([`band_lines_pay`]): the misshapen tomato's 0.50 (0.030 against 0.060 along the sweep's
/// rays), the beefsteak's 0.60, the pepper's 0.65, the banana's 0.94; the carrot's 0.98 is
/// its thin tube's facets, not its shape (its band's p90 went 1.70 -> 1.71 at deformity 1 with
/// the lines).
const BAND_LINES_GAIN: f64 = 0.95;

/// Per bin edge `i` of `n` (`v = i / n`) and turn `j` of [`TURNS`] (`u = j / TURNS`), the slope
/// `du/dv` of the line square to the skin's ring `v` there, `-(∂p/∂u · ∂p/∂v) / |∂p/∂u|²`
/// ([`BodyProfile::turn`]), from central differences of the skin's points on that grid
/// ([`turn_grid`]; 0 on the poles' rows and where a point is not found), smoothed.
fn ring_square_slopes(grid: &[Vec<Option<Vec3>>], n: usize) -> Vec<Vec<f32>> {
    let t = TURNS;
    let raw: Vec<Vec<f32>> = (0..=n)
        .map(|i| {
            (0..t)
                .map(|j| {
                    if i == 0 || i == n {
                        return 0.0;
                    }
                    let around = (grid[i][(j + t - 1) % t], grid[i][(j + 1) % t]);
                    let along = (grid[i - 1][j], grid[i + 1][j]);
                    let ((Some(a), Some(b)), (Some(c), Some(d))) = (around, along) else {
                        return 0.0;
                    };
                    let pu = (b - a) * (0.5 * t as f32);
                    let pv = (d - c) * (0.5 * n as f32);
                    let q = pu.length_squared();
                    if q > 0.0 { -pu.dot(pv) / q } else { 0.0 }
                })
                .collect()
        })
        .collect();
    // The differences of a piecewise-flat skin scatter from one grid point to the next (a
    // round body's slopes are mostly that): smoothed by [1, 2, 1] / 4 twice around (a rib of
    // the beefsteak's eight keeps 93 % of its slope) and once along.
    let around = |r: &[f32]| -> Vec<f32> {
        (0..t)
            .map(|j| 0.25 * (r[(j + t - 1) % t] + 2.0 * r[j] + r[(j + 1) % t]))
            .collect()
    };
    let rows: Vec<Vec<f32>> = raw.iter().map(|r| around(&around(r))).collect();
    (0..=n)
        .map(|i| {
            if i == 0 || i == n {
                return rows[i].clone();
            }
            (0..t)
                .map(|j| 0.25 * (rows[i - 1][j] + 2.0 * rows[i][j] + rows[i + 1][j]))
                .collect()
        })
        .collect()
}

/// The triangles of `indices` whose three UVs lie in the `body` chart, each with its corners in
/// the chart's local `(u, v)`; a pole's fan (a corner at local `v` 0 or 1, the fan's centre,
/// whose `u` means nothing) is left out. [`measure_profile`] and `ItemArcs::measure` read the
/// body through it.
fn body_triangles<'a>(
    skin: &'a Mesh,
    body: &'a atlas::ChartRect,
    indices: &'a [u32],
) -> impl Iterator<Item = (&'a [u32], [Vec2; 3])> + 'a {
    indices.chunks_exact(3).filter_map(move |t| {
        let uv = [t[0], t[1], t[2]].map(|i| skin.uvs[i as usize]);
        if !uv.iter().all(|p| body.contains(*p)) {
            return None;
        }
        let l = uv.map(|p| {
            let l = body.to_local(p);
            Vec2::new(l[0], l[1])
        });
        (!l.iter().any(|l| l.y <= 0.0 || l.y >= 1.0)).then_some((t, l))
    })
}

/// Body triangles in the default layout's local `(u, v)`, bucketed on a square grid for
/// finding the skin's point at a body point ([`measure_profile`]'s rays).
struct Locate {
    /// Buckets per side.
    n: usize,
    /// Per bucket, the triangles (indices into `tris`) whose UV box touches it.
    cells: Vec<Vec<u32>>,
    /// Local UVs and positions of each triangle.
    tris: Vec<([Vec2; 3], [Vec3; 3])>,
}

impl Locate {
    fn new(n: usize) -> Self {
        Locate {
            n,
            cells: vec![Vec::new(); n * n],
            tris: Vec::new(),
        }
    }

    fn cell(&self, x: f32) -> usize {
        ((x.clamp(0.0, 1.0) * self.n as f32) as usize).min(self.n - 1)
    }

    fn insert(&mut self, l: [Vec2; 3], p: [Vec3; 3]) {
        let id = self.tris.len() as u32;
        self.tris.push((l, p));
        let (lo, hi) = (l[0].min(l[1]).min(l[2]), l[0].max(l[1]).max(l[2]));
        for y in self.cell(lo.y)..=self.cell(hi.y) {
            for x in self.cell(lo.x)..=self.cell(hi.x) {
                self.cells[y * self.n + x].push(id);
            }
        }
    }

    /// The skin's point at local body point `at`: barycentric in the first triangle (of
    /// positive UV area) that holds it; `None` where none does.
    fn point(&self, at: Vec2) -> Option<Vec3> {
        let cell = self.cell(at.y) * self.n + self.cell(at.x);
        self.cells[cell].iter().find_map(|&t| {
            let (l, p) = &self.tris[t as usize];
            let det = (l[1] - l[0]).perp_dot(l[2] - l[0]);
            if det.abs() < 1e-12 {
                return None;
            }
            let b1 = (at - l[0]).perp_dot(l[2] - l[0]) / det;
            let b2 = (l[1] - l[0]).perp_dot(at - l[0]) / det;
            let eps = -1e-6;
            (b1 >= eps && b2 >= eps && b1 + b2 <= 1.0 - eps)
                .then(|| p[0] + (p[1] - p[0]) * b1 + (p[2] - p[0]) * b2)
        })
    }
}

/// Moves the body triangles of `mesh` (a skin with UVs in the default layout) into `layout`'s
/// band and caps, duplicating the vertices on the cut (module doc). A layout without caps maps
/// the body rectangle affinely ([`Layout::place_body`]). Other charts' UVs are left as they are.
/// The mesh has no parts yet (the copies are appended after its last vertex; parts come later
/// in the pipeline). Its tangents are left from the default layout's UVs: the pipeline makes
/// them from the final UVs on each LOD ([`skin_tangents`]), which a simplified LOD needs anyway.
pub fn place_body_charts(mesh: &mut Mesh, layout: &Layout) {
    debug_assert!(
        mesh.parts.is_empty(),
        "parts are added after the body charts"
    );
    let Some(caps) = &layout.caps else {
        layout.place_body(&mut mesh.uvs);
        place_branch_slots(mesh, layout);
        untangle(mesh, layout);
        return;
    };
    let from = Layout::default().body;
    // The item's own meridians, for where its caps' rings lie inside each cut.
    let own = ItemArcs::measure(mesh, caps);
    let place = |chart: BodyChart, u: f32, v: f32| -> [f32; 2] {
        match (chart, &own) {
            (BodyChart::Cap(k), Some(own)) => {
                let (w, v) = own.cap_v(caps, k, u, v);
                layout.body_to_atlas(chart, w, v)
            }
            (BodyChart::Band, Some(own)) => {
                layout.band_at_arc(own.turn(u), own.band_arc(caps, u, v))
            }
            _ => layout.body_to_atlas(chart, u, v),
        }
    };
    let skin_end = mesh.skin_index_count();
    let n = mesh.positions.len();
    // Per original vertex, its copies: [band, root cap, tip cap].
    let mut copies = vec![[u32::MAX; 3]; n];
    let mut chart_of_vertex = vec![u8::MAX; mesh.positions.len()];
    let slot = |c: BodyChart| match c {
        BodyChart::Band => 0usize,
        BodyChart::Cap(k) => 1 + k,
    };
    let original_uvs = mesh.uvs.clone();
    for t in 0..skin_end / 3 {
        let tri = [
            mesh.indices[3 * t],
            mesh.indices[3 * t + 1],
            mesh.indices[3 * t + 2],
        ];
        let uv = tri.map(|i| original_uvs[i as usize]);
        if !uv.iter().all(|p| from.contains(*p)) {
            continue;
        }
        let local = uv.map(|p| from.to_local(p));
        let a = local.map(|l| caps.arc_at(l[1]));
        let chart = caps.chart_of((a[0] + a[1] + a[2]) / 3.0);
        let s = slot(chart);
        for (k, &i) in tri.iter().enumerate() {
            let i = i as usize;
            let id = if copies[i][s] != u32::MAX {
                copies[i][s]
            } else {
                // The first chart to claim a vertex keeps it; another gets a copy.
                let id = if chart_of_vertex[i] == u8::MAX {
                    chart_of_vertex[i] = s as u8;
                    i as u32
                } else {
                    let id = mesh.positions.len() as u32;
                    mesh.positions.push(mesh.positions[i]);
                    mesh.normals.push(mesh.normals[i]);
                    mesh.tangents.push(mesh.tangents[i]);
                    mesh.uvs.push(original_uvs[i]);
                    chart_of_vertex.push(s as u8);
                    id
                };
                copies[i][s] = id;
                let l = local[k];
                mesh.uvs[id as usize] = place(chart, l[0], l[1]);
                id
            };
            mesh.indices[3 * t + k] = id;
        }
    }
    // A vertex in the body rectangle that no body triangle claimed (one used only by triangles
    // where a branch meets the body) goes to the chart of its own arc share.
    for v in 0..n {
        if chart_of_vertex[v] == u8::MAX && from.contains(original_uvs[v]) {
            let l = from.to_local(original_uvs[v]);
            let chart = caps.chart_of(caps.arc_at(l[1]));
            mesh.uvs[v] = place(chart, l[0], l[1]);
            chart_of_vertex[v] = slot(chart) as u8;
        }
    }
    place_branch_slots(mesh, layout);
    untangle(mesh, layout);
}

/// Most a spawned branch's median texel density may exceed the body's ([`place_branch_slots`];
/// the ageing metric's nominal branch takes its slot by the same rule, `shape::surface_metric`).
pub(crate) const BRANCH_DENSITY_MAX: f64 = 1.5;

/// A slot's skin spanning less than this share of the slot's width in `u` is a piece of its
/// branch that does not go round it ([`place_branch_slots`]).
const PIECE_SHARE: f32 = 0.5;

/// Each spawned branch into its species' slot and its use of it. The uv stage writes branch `i`
/// into default slot `i % BRANCH_SLOTS` ([`atlas::chart_rect`], a quarter of the strip); the
/// species' layout has [`Layout::slots`] slots, as many as its items can have branches, in the
/// strip or where the body's charts leave room ([`Layout::with_branches`]), so the default
/// slot's skin is first mapped affinely onto the species' slot ([`Layout::slot_from_default`]:
/// for the apples, two slots 0.375 of the atlas wide, one in the strip and one above the caps,
/// against a quarter's 0.16, 2.3 times). The uv stage fills the slot's height with the branch's whole sweep
/// `v` (`0` at its root, inside its parent, to `1` at its tip), so a short, thick growth had
/// texels 2-4 times as long around as along. Here each slot's skin keeps its full width (the
/// ageing grid wraps `u` across it) and its `v` is mapped affinely: the skin's lowest `v` (where
/// the branch comes out of its parent) stays where it is, so the join keeps the texels it had
/// (lower only as far as a lengthened branch needs to stay in the slot), and the scale makes the median texel as long along as around
/// ([`super::uv_stats::stretch_ratio`]), as far as the slot's height holds the branch and its
/// median density stays within [`BRANCH_DENSITY_MAX`] of the body's. The map is affine and
/// increasing, so no triangle flips and a join's copies move with their chart.
fn place_branch_slots(mesh: &mut Mesh, layout: &Layout) {
    // Most items have no branch in a slot: nothing to measure.
    let strip = atlas::BRANCH_V_MIN;
    if !mesh
        .uvs
        .iter()
        .any(|uv| uv[1] >= strip && uv[0] <= atlas::BRANCH_U_MAX)
    {
        return;
    }
    // The body's density while every branch still lies in the strip (a species' slot may lie
    // in the body area, above its caps).
    let body = atlas::ChartRect {
        u0: 0.0,
        v0: 0.0,
        u1: 1.0,
        v1: atlas::BODY_V_MAX,
    };
    let Some(body_density) = median_density(mesh, &mesh.indices[..mesh.skin_index_count()], &body)
    else {
        return;
    };
    // From the default slots into the species' (the parts, which lie right of the strip, come
    // later; every branch UV lies inside its default slot). A slot that stays where it was is
    // not touched (the round trip would move its UVs by an ulp).
    let moves: Vec<(atlas::ChartRect, atlas::ChartRect)> = (1..=atlas::BRANCH_SLOTS)
        .map(|c| {
            (
                atlas::chart_rect(c),
                layout.chart_rect(layout.slot_from_default(c)),
            )
        })
        .collect();
    if moves.iter().any(|(from, to)| from != to) {
        for uv in mesh.uvs.iter_mut().filter(|uv| uv[1] >= strip) {
            if let Some((from, to)) = moves.iter().find(|(from, _)| from.contains(*uv))
                && from != to
            {
                let l = from.to_local(*uv);
                *uv = to.to_atlas(l[0], l[1]);
            }
        }
    }
    let skin_end = mesh.skin_index_count();
    let skin = &mesh.indices[..skin_end];
    for c in 1..=layout.slots {
        let rect = layout.chart_rect(c);
        let Some(ratio) = super::uv_stats::stretch_ratio(mesh, skin, &rect) else {
            continue;
        };
        let Some(density) = median_density(mesh, skin, &rect) else {
            continue;
        };
        let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
        for uv in mesh.uvs.iter().filter(|uv| rect.contains(**uv)) {
            lo = lo.min(uv[1]);
            hi = hi.max(uv[1]);
        }
        if hi <= lo {
            continue;
        }
        let fits = f64::from((rect.v1 - rect.v0) / (hi - lo));
        let scale =
            atlas::slot_scale(ratio, fits).min(BRANCH_DENSITY_MAX * body_density / density) as f32;
        if !(scale.is_finite() && scale > 0.0) {
            continue;
        }
        // A piece that does not go round its branch (what merging a lump into its parent's
        // charts left in the slot, `super::uv`'s lumps) has no `u` seam to keep at the slot's
        // edges: it is scaled the same both ways about its middle, up to the body's density
        // as far as the slot holds it (its tube's girth there, the lump's root inside the
        // body, left it below a third of the body's: Granny Smith seed 21 at deformity 1).
        let (mut ulo, mut uhi) = (f32::INFINITY, f32::NEG_INFINITY);
        for uv in mesh.uvs.iter().filter(|uv| rect.contains(**uv)) {
            ulo = ulo.min(uv[0]);
            uhi = uhi.max(uv[0]);
        }
        let w = rect.u1 - rect.u0;
        let k = if uhi - ulo < PIECE_SHARE * w {
            let scaled = density * f64::from(scale);
            (libm::sqrt(body_density / scaled) as f32)
                .min(w / (uhi - ulo).max(1e-6))
                .min((rect.v1 - rect.v0) / ((hi - lo) * scale))
                .max(1.0)
        } else {
            1.0
        };
        let mid = 0.5 * (ulo + uhi);
        let half = 0.5 * (uhi - ulo) * k;
        let centre = mid.clamp(rect.u0 + half, (rect.u1 - half).max(rect.u0 + half));
        let scale = scale * k;
        // Where the join lay, unless the stretched branch would run past the slot's top.
        let base = lo.min(rect.v1 - (hi - lo) * scale).max(rect.v0);
        for uv in mesh.uvs.iter_mut().filter(|uv| rect.contains(**uv)) {
            if k > 1.0 {
                uv[0] = (centre + (uv[0] - mid) * k).clamp(rect.u0, rect.u1);
            }
            uv[1] = (base + (uv[1] - lo) * scale).clamp(rect.v0, rect.v1);
        }
    }
}

/// The area-weighted median texel density (UV area over surface area) of the triangles of
/// `indices` whose UV centroid lies in `rect`; `None` when none has both areas.
fn median_density(mesh: &Mesh, indices: &[u32], rect: &atlas::ChartRect) -> Option<f64> {
    let mut pairs: Vec<(f64, f64)> = Vec::new();
    for t in indices.chunks_exact(3) {
        let p = [0, 1, 2].map(|k| Vec3::from(mesh.positions[t[k] as usize]));
        let q = [0, 1, 2].map(|k| Vec2::from(mesh.uvs[t[k] as usize]));
        let c = (q[0] + q[1] + q[2]) / 3.0;
        if !rect.contains(c.into()) {
            continue;
        }
        let area = f64::from((p[1] - p[0]).cross(p[2] - p[0]).length());
        let uv_area = f64::from((q[1] - q[0]).perp_dot(q[2] - q[0]).abs());
        if area > 0.0 && uv_area > 0.0 {
            pairs.push((uv_area / area, area));
        }
    }
    (!pairs.is_empty()).then(|| super::uv_stats::weighted_quantile(&mut pairs, 0.5))
}

/// How much of the band's rings follows each ray's own arc, against the mean of the item's
/// rays ([`ItemArcs::band`]). Each ray's own (1) makes a deformed round item's band squarest
/// but tilts the rings of a bent tube, which the sweep's rings already cut square; the mean (0)
/// keeps the sweep's rings and only spaces them by the item's meridians. Worst of seeds 0-29
/// at deformity 1, band median / p90 (the species' rings, own, mean, half): Granny Smith
/// 1.30 / 1.68, 1.25 / 1.63, 1.25 / 1.68, 1.25 / 1.65; Fuji p90 2.04, 1.87, 1.99, 1.93; banana
/// 1.25 / 1.57, 1.28 / 1.60, 1.25 / 1.58, 1.25 / 1.56; carrot 1.30 / 1.85, 1.37 / 1.86,
/// 1.30 / 1.85, 1.30 / 1.70.
const BAND_OWN: f32 = 0.5;

/// An item's own meridian arcs from its root pole, per ray of `u` ([`RAYS`]) at the edges of
/// [`PROFILE_BINS`] bins of the sweep's `v`, measured on the item's skin ([`ItemArcs::measure`];
/// the species' [`crate::atlas::Caps::ray`] are measured once, on the base skin).
struct ItemArcs {
    /// `arc[j][b]`: ray `j`'s arc from the root pole to the edge `v = b / PROFILE_BINS`.
    arc: Vec<Vec<f32>>,
    /// Each ray's arc over each bin (`arc[j][b + 1] - arc[j][b]`).
    speed: Vec<Vec<f32>>,
    /// `band[j][b]`: the band's arc along ray `j` to the edge `v = b / PROFILE_BINS`, a blend of
    /// the ray's own and the mean over the rays ([`BAND_OWN`]).
    band: Vec<Vec<f32>>,
    /// Each ray's `band` arc at the species' two cuts (sweep `v` of
    /// [`crate::atlas::Caps::cut`]).
    cuts: Vec<[f32; 2]>,
    /// `ring[j]`: the item's rings' arc from `u = 0` to ray `j` as a share of the whole ring, the
    /// mean over the rings at the bins' edges ([`ring_shares`]; increasing in `j`, in `(0, 1)`).
    ring: [f32; RAYS],
}

impl ItemArcs {
    /// The arcs of `skin` (UVs in the default layout): per ray and bin, the chord between the
    /// skin's points at the bin's two `v` edges on that ray (as [`measure_profile`] finds
    /// them); a bin whose points are not both found (next to a pole, where the fans' centres
    /// are) takes the species' own increment there ([`crate::atlas::Caps::ray`]) times the
    /// ray's found chords over the species' increments in those bins. `None` when a ray has
    /// no chord at all.
    fn measure(skin: &Mesh, caps: &crate::atlas::Caps) -> Option<Self> {
        let body = Layout::default().body;
        let n = PROFILE_BINS;
        let mut locate = Locate::new(n);
        for (t, l) in body_triangles(skin, &body, &skin.indices[..skin.skin_index_count()]) {
            // Only the rays' points are looked up: a triangle whose `u` span (widened by far
            // more than the lookup's tolerance) holds no ray's `u` holds none of them.
            let (lo, hi) = (
                l[0].x.min(l[1].x).min(l[2].x),
                l[0].x.max(l[1].x).max(l[2].x),
            );
            let next_ray = ((lo - 1e-4) * RAYS as f32 - 0.5).ceil();
            if (next_ray + 0.5) / RAYS as f32 > hi + 1e-4 {
                continue;
            }
            locate.insert(
                l,
                [t[0], t[1], t[2]].map(|i| Vec3::from(skin.positions[i as usize])),
            );
        }
        let mut speed = Vec::with_capacity(RAYS);
        let mut arc = Vec::with_capacity(RAYS);
        let grid = ray_grid(&locate, n);
        let ring = ring_shares(&grid, n);
        for (j, points) in grid.iter().enumerate() {
            let u = (j as f32 + 0.5) / RAYS as f32;
            let base = |b: usize| {
                let v = |i: usize| i as f32 / n as f32;
                caps.ray_arc(u, v(b + 1)) - caps.ray_arc(u, v(b))
            };
            let chords: Vec<Option<f32>> = (0..n)
                .map(|b| Some((points[b + 1]? - points[b]?).length()))
                .collect();
            let (mut found, mut of_base) = (0.0f32, 0.0f32);
            for (b, c) in chords.iter().enumerate() {
                if let Some(c) = c {
                    found += c;
                    of_base += base(b);
                }
            }
            if !(found > 0.0 && of_base > 0.0) {
                return None;
            }
            let scale = found / of_base;
            let seg: Vec<f32> = (0..n)
                .map(|b| chords[b].unwrap_or(base(b) * scale).max(1e-9))
                .collect();
            let mut at = Vec::with_capacity(n + 1);
            at.push(0.0f32);
            for s in &seg {
                at.push(at.last().copied().unwrap_or(0.0) + s);
            }
            speed.push(seg);
            arc.push(at);
        }
        // The band's rings: per bin, half the ray's own arc and half the mean over the rays
        // (module doc, step 1).
        let band: Vec<Vec<f32>> = (0..RAYS)
            .map(|j| {
                let mut at = Vec::with_capacity(n + 1);
                at.push(0.0f32);
                for b in 0..n {
                    let mean = speed.iter().map(|s| s[b]).sum::<f32>() / RAYS as f32;
                    at.push(at[b] + BAND_OWN * speed[j][b] + (1.0 - BAND_OWN) * mean);
                }
                at
            })
            .collect();
        let mut out = ItemArcs {
            arc,
            speed,
            band,
            cuts: Vec::new(),
            ring,
        };
        let cut_v = caps.cut.map(|a| caps.v_at(a));
        out.cuts = (0..RAYS)
            .map(|j| cut_v.map(|v| out.band_at(j, v)))
            .collect();
        Some(out)
    }

    /// The turn at which the charts place the item's points at turn `u` (any sweep `v`): `u`
    /// moved [`RING_OWN`] of its way to its share of the item's ring ([`ItemArcs::ring`],
    /// linear between the rays, 0 and 1 at the `u` seam), so where a deformed item's rings are
    /// longer on one side than the sweep's even turns give them (a bulge, a lopsided lobe), that
    /// side gets more of the turn in every chart. One map for every `v`: the band's and the
    /// caps' copies of a cut vertex stay at the one turn the ageing grid ties them at, and the
    /// charts' `u` lines stay the item's meridians (a map that changed along `v` would tilt
    /// them: per ring, Granny Smith's worst median at deformity 1 rose 1.17 -> 1.22).
    fn turn(&self, u: f32) -> f32 {
        let r = &self.ring;
        let y = u.clamp(0.0, 1.0) * RAYS as f32 - 0.5;
        let share = if y < 0.0 {
            r[0] * (y + 0.5) * 2.0
        } else if y >= (RAYS - 1) as f32 {
            r[RAYS - 1] + (1.0 - r[RAYS - 1]) * (y - (RAYS - 1) as f32) * 2.0
        } else {
            let j = y as usize;
            r[j] + (r[j + 1] - r[j]) * (y - j as f32)
        };
        (u + RING_OWN * (share - u)).clamp(0.0, 1.0)
    }

    /// Ray `j`'s band arc ([`ItemArcs::band`]) at sweep `v`.
    fn band_at(&self, j: usize, v: f32) -> f32 {
        let t = &self.band[j];
        let n = t.len() - 1;
        let x = v.clamp(0.0, 1.0) * n as f32;
        let b = (x as usize).min(n - 1);
        t[b] + (t[b + 1] - t[b]) * (x - b as f32)
    }

    /// The arc share at which the band places the item's point at turn `u` and sweep `v`: its
    /// share of the way from the root cut to the tip cut along each of the two nearest rays'
    /// band arcs ([`ItemArcs::band`]; linear between them in `u`), as a share of the species'
    /// cut-to-cut arc. The cuts stay where the species' layout and the ageing grid have them;
    /// between them, rings lie where the item's meridians put them. Each ray's share increases
    /// with `v`, and so does their blend, so no band triangle flips along `v`.
    fn band_arc(&self, caps: &crate::atlas::Caps, u: f32, v: f32) -> f32 {
        let x = u.rem_euclid(1.0) * RAYS as f32 - 0.5;
        let j0 = x.floor();
        let f = x - j0;
        let j0 = (j0 as i64).rem_euclid(RAYS as i64) as usize;
        let j1 = (j0 + 1) % RAYS;
        let share = |j: usize| {
            let [a, b] = self.cuts[j];
            (self.band_at(j, v) - a) / (b - a)
        };
        let s = share(j0) + (share(j1) - share(j0)) * f;
        if !s.is_finite() {
            return caps.arc_at(v);
        }
        caps.cut[0] + (caps.cut[1] - caps.cut[0]) * s
    }

    /// Ray `j`'s arc from the root pole at sweep `v`.
    fn ray_at(&self, j: usize, v: f32) -> f32 {
        let n = self.speed[j].len();
        let x = v.clamp(0.0, 1.0) * n as f32;
        let b = (x as usize).min(n - 1);
        self.arc[j][b] + self.speed[j][b] * (x - b as f32)
    }

    /// The arc at turn `u` and sweep `v`, linear between the two nearest rays (`u` wraps).
    fn at(&self, u: f32, v: f32) -> f32 {
        let x = u.rem_euclid(1.0) * RAYS as f32 - 0.5;
        let j0 = x.floor();
        let f = x - j0;
        let j0 = (j0 as i64).rem_euclid(RAYS as i64) as usize;
        let j1 = (j0 + 1) % RAYS;
        self.ray_at(j0, v) + (self.ray_at(j1, v) - self.ray_at(j0, v)) * f
    }

    /// The sweep `v` at which cap `k` of `caps` (the species' layout) places the item's point
    /// at turn `u` and sweep `v`: the same share of the way from the pole to the cut along its
    /// ray as the item's own arc has there (the cut stays where the species' layout and the
    /// ageing grid have it; inside it, rings lie where the item's meridians put them, not where
    /// the base skin's did).
    fn cap_v(&self, caps: &crate::atlas::Caps, k: usize, u: f32, v: f32) -> (f32, f32) {
        let w = self.turn(u);
        let cut = caps.v_at(caps.cut[k]);
        let (own, own_cut, base_cut) = if k == 0 {
            (self.at(u, v), self.at(u, cut), caps.ray_arc(u, cut))
        } else {
            let end = self.at(u, 1.0);
            (
                end - self.at(u, v),
                end - self.at(u, cut),
                caps.ray_arc(u, 1.0) - caps.ray_arc(u, cut),
            )
        };
        if !(own_cut > 0.0 && base_cut > 0.0 && own.is_finite()) {
            return (w, v);
        }
        let base_cut = if k == 0 {
            caps.ray_arc(w, cut)
        } else {
            caps.ray_arc(w, 1.0) - caps.ray_arc(w, cut)
        };
        let r = base_cut * own / own_cut;
        (w, caps.v_on_ray(k, w, caps.length * caps.warp_of(k, r)))
    }
}

/// How far each point's turn moves from the sweep's towards its share of its item's ring
/// ([`ItemArcs::turn`]). Worst of seeds 0-29 at deformity 1 (whole skin, median / p90) for
/// 0, 0.5, 0.75, 1: Granny Smith 1.169 / 1.631, 1.165 / 1.599, 1.164 / 1.589, 1.163 / 1.594;
/// Fuji 1.262 / 1.896, 1.262 / 1.816, 1.263 / 1.780, 1.261 / 1.753; beefsteak 1.347 / 1.969,
/// 1.310 / 1.949, 1.294 / 1.939, 1.285 / 1.940 (at 0.5: 1.256 / 1.616, 1.235 / 1.581, 1.227 /
/// 1.576, 1.219 / 1.570); misshapen 1.441 / 2.468, 1.380 / 2.245, 1.372 / 2.155, 1.371 /
/// 2.082; banana 1.239 / 1.648, 1.234 / 1.644, 1.230 / 1.643, 1.228 / 1.648; the rest within
/// 0.005. Each ring's own shares (at 0.5) tilted the `u` lines instead: Granny Smith 1.217 /
/// 1.664, bell pepper 1.272 / 1.645.
const RING_OWN: f32 = 1.0;

/// The mean over the rings of `grid` (`grid[j][b]`: ray `j`'s point at `v = b / n`) of each
/// ray's arc from `u = 0` as a share of its ring ([`ItemArcs::ring`]): per ring, the chords
/// between the rays' points, half the seam's chord before ray 0; rings with a point not found
/// (next to a pole) or no length left out. With none left, the rays' own turns.
fn ring_shares(grid: &[Vec<Option<Vec3>>], n: usize) -> [f32; RAYS] {
    let mut sum = [0.0f64; RAYS];
    let mut rings = 0usize;
    for b in 0..=n {
        let Some(p) = grid.iter().map(|r| r[b]).collect::<Option<Vec<Vec3>>>() else {
            continue;
        };
        let chord = |j: usize| (p[(j + 1) % RAYS] - p[j]).length();
        let total: f32 = (0..RAYS).map(chord).sum();
        if total.is_nan() || total <= 0.0 {
            continue;
        }
        let mut acc = 0.5 * chord(RAYS - 1);
        for (j, s) in sum.iter_mut().enumerate() {
            *s += f64::from(acc / total);
            acc += chord(j);
        }
        rings += 1;
    }
    if rings == 0 {
        return std::array::from_fn(|j| (j as f32 + 0.5) / RAYS as f32);
    }
    sum.map(|s| (s / rings as f64) as f32)
}

/// Most sweeps of [`untangle`] (the folds it meets span a few triangles and open in a handful).
const UNTANGLE_SWEEPS: usize = 64;

/// Opens the skin's UV folds: triangles whose UV orientation is the minority one (weighted by
/// surface area, as [`super::uv_stats`] counts them). The nearest-point transfer folds where
/// the skin turns back on the sweep (a cavity's wall; next to a pole, where a small error in
/// `u` is a large one in angle; a fork folding onto its join). Each sweep moves the corners of
/// the flipped triangles, and the ring of vertices around them, to the mean of their neighbours'
/// UVs (Gauss–Seidel steps of Tutte's embedding, Tutte 1963; Floater 1997: with the vertices
/// around a region held, the region's harmonic map has no fold where their polygon is convex),
/// until none is flipped or [`UNTANGLE_SWEEPS`] have run.
///
/// The copies of one position move together: copies with one UV (a pole's fan pieces) as one
/// vertex with all their neighbours, and the two sides of a `u` seam (two UVs a chart's width
/// apart in `u` in one chart, [`seam_pair`]) by one shift along the seam (in `v`), so the seam
/// still meets itself and stays on the chart's edges, and the two edges of a cap's sector each
/// along its radius by one amount ([`Move`]). Any
/// other copies in the body's charts (a cut between band and cap, a cap's sector edges) stay,
/// so both sides keep meeting where the ageing grid ties them; a fold made only of them stays
/// too. A branch's slot ties nothing across its edges, so a position's copies there move apart
/// from its copies in the body or another slot: a join's triangles, whose corners' nearest
/// points on the branch's own tube collapse onto one of its edges (one `u` for the three), open
/// too. UVs move only inside the
/// convex hull of their neighbours (shifted alike across a seam), so they stay in their chart.
fn untangle(mesh: &mut Mesh, layout: &Layout) {
    let skin: Vec<[u32; 3]> = mesh.indices[..mesh.skin_index_count()]
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let n = mesh.positions.len();
    let p = |i: u32| Vec3::from(mesh.positions[i as usize]);
    let signed = |uvs: &[[f32; 2]], t: &[u32; 3]| {
        let q = t.map(|i| Vec2::from(uvs[i as usize]));
        (q[1] - q[0]).perp_dot(q[2] - q[0])
    };
    let areas: Vec<f32> = skin
        .iter()
        .map(|t| (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0])).length())
        .collect();
    let (mut pos, mut neg) = (0.0f64, 0.0f64);
    for (t, a) in skin.iter().zip(&areas) {
        let s = signed(&mesh.uvs, t);
        if s > 0.0 {
            pos += f64::from(*a);
        } else if s < 0.0 {
            neg += f64::from(*a);
        }
    }
    let sign = if pos >= neg { 1.0f32 } else { -1.0 };
    let flipped = |uvs: &[[f32; 2]], t: &[u32; 3], a: f32| a > 0.0 && signed(uvs, t) * sign <= 0.0;
    if !skin
        .iter()
        .zip(&areas)
        .any(|(t, &a)| flipped(&mesh.uvs, t, a))
    {
        return;
    }
    // A neighbour counts only from the vertex's own chart (a join's triangle may span two).
    let chart: Vec<Option<u16>> = mesh.uvs.iter().map(|&uv| layout.chart_at(uv)).collect();
    // A branch's slot is a chart of its own with nothing tied across its edges (the ageing
    // grid twins only the body's cuts, [`crate::ageing::grid`]), so a position's copies in a
    // slot form a node of their own, apart from its copies in the body's charts or another
    // slot: a join's copies then move in each chart instead of being held.
    let class = |i: u32| match chart[i as usize] {
        Some(c) if (1..=crate::atlas::BRANCH_SLOTS).contains(&c) => c,
        _ => 0,
    };
    let keys: Vec<([u32; 3], u16)> = (0..n as u32)
        .map(|i| (mesh.positions[i as usize].map(f32::to_bits), class(i)))
        .collect();
    let node_key = |i: u32| keys[i as usize];
    // Nodes: the runs of vertices at one position in one slot or in the body (sorted keys, so
    // nothing hangs on hash order), each movable or held.
    // Sorted as one `u128` a key (x, y, z bits then the class, so in the order of the
    // `([u32; 3], u16)` tuples; the vertex breaks ties as before): the same order, in about
    // half the instructions of comparing tuples.
    let packed = |(p, c): ([u32; 3], u16)| {
        u128::from(p[0]) << 80 | u128::from(p[1]) << 48 | u128::from(p[2]) << 16 | u128::from(c)
    };
    let mut sorted: Vec<(u128, u32)> = (0..n as u32)
        .map(|i| (packed(keys[i as usize]), i))
        .collect();
    sorted.sort_unstable();
    let order: Vec<u32> = sorted.iter().map(|s| s.1).collect();
    let mut nodes: Vec<(usize, usize, Move)> = Vec::new();
    let mut node_of = vec![0usize; n];
    let mut k = 0;
    while k < n {
        let key = node_key(order[k]);
        let end = k + order[k..]
            .iter()
            .take_while(|&&i| node_key(i) == key)
            .count();
        let members = &order[k..end];
        let mut uvs: Vec<[u32; 2]> = members
            .iter()
            .map(|&i| mesh.uvs[i as usize].map(f32::to_bits))
            .collect();
        uvs.sort_unstable();
        uvs.dedup();
        let uvs: Vec<[f32; 2]> = uvs.iter().map(|a| a.map(f32::from_bits)).collect();
        let movable = node_move(layout, &uvs);
        for &i in members {
            node_of[i as usize] = nodes.len();
        }
        nodes.push((k, end, movable));
        k = end;
    }
    // Nodes sharing their position with another node (a join's copies, split by chart): these
    // move only as corners of a flipped triangle, not as the ring around one, so the join
    // stays where it was except where it folds.
    let split: Vec<bool> = (0..nodes.len())
        .map(|j| {
            let at = |j: usize| mesh.positions[order[nodes[j].0] as usize].map(f32::to_bits);
            (j > 0 && at(j - 1) == at(j)) || (j + 1 < nodes.len() && at(j + 1) == at(j))
        })
        .collect();
    // Neighbours by triangle edges: `(a, b)` sorted and unique, in rows per `a` (each vertex's
    // few neighbours sorted in its own row rather than every edge in one sort).
    let mut start = vec![0usize; n + 1];
    for t in &skin {
        for &a in t {
            start[a as usize + 1] += 2;
        }
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    // Each entry `a << 32 | b`: a row's entries share `a`, so one integer compare orders them
    // as the `(a, b)` pairs they stand for.
    let mut rows = vec![0u64; start[n]];
    let mut fill = start.clone();
    for t in &skin {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            rows[fill[a as usize]] = u64::from(a) << 32 | u64::from(b);
            fill[a as usize] += 1;
            rows[fill[b as usize]] = u64::from(b) << 32 | u64::from(a);
            fill[b as usize] += 1;
        }
    }
    let mut edges: Vec<(u32, u32)> = Vec::with_capacity(rows.len());
    for i in 0..n {
        let row = &mut rows[start[i]..start[i + 1]];
        row.sort_unstable();
        start[i] = edges.len();
        for (k, &e) in row.iter().enumerate() {
            if k == 0 || row[k - 1] != e {
                edges.push(((e >> 32) as u32, e as u32));
            }
        }
    }
    start[n] = edges.len();
    // Triangles per vertex (rows), so a sweep re-checks only the triangles whose corners moved.
    let mut tri_start = vec![0usize; n + 1];
    for t in &skin {
        for &i in t {
            tri_start[i as usize + 1] += 1;
        }
    }
    for i in 0..n {
        tri_start[i + 1] += tri_start[i];
    }
    let mut tri_of = vec![0u32; tri_start[n]];
    let mut fill = tri_start.clone();
    for (k, t) in skin.iter().enumerate() {
        for &i in t {
            tri_of[fill[i as usize]] = k as u32;
            fill[i as usize] += 1;
        }
    }
    let mut bad = vec![false; nodes.len()];
    let mut grown = vec![false; nodes.len()];
    let mut bad_nodes: Vec<usize> = Vec::new();
    let mut grown_nodes: Vec<usize> = Vec::new();
    // The triangles that may be flipped: at first the flipped ones; after a sweep those and
    // every triangle with a moved corner (no other triangle's orientation can change).
    let mut work: Vec<u32> = (0..skin.len() as u32)
        .filter(|&t| flipped(&mesh.uvs, &skin[t as usize], areas[t as usize]))
        .collect();
    let mut in_work = vec![false; skin.len()];
    let mut moved: Vec<u32> = Vec::new();
    for _ in 0..UNTANGLE_SWEEPS {
        for &node in &bad_nodes {
            bad[node] = false;
        }
        for &node in &grown_nodes {
            grown[node] = false;
        }
        bad_nodes.clear();
        grown_nodes.clear();
        work.retain(|&t| flipped(&mesh.uvs, &skin[t as usize], areas[t as usize]));
        for &t in &work {
            for &i in &skin[t as usize] {
                let node = node_of[i as usize];
                if !bad[node] {
                    bad[node] = true;
                    bad_nodes.push(node);
                }
            }
        }
        if bad_nodes.is_empty() {
            break;
        }
        // The flipped triangles' nodes and the ring around them.
        for &node in &bad_nodes {
            if !grown[node] {
                grown[node] = true;
                grown_nodes.push(node);
            }
            let (k0, k1, _) = nodes[node];
            for &a in &order[k0..k1] {
                for &(_, b) in &edges[start[a as usize]..start[a as usize + 1]] {
                    let g = node_of[b as usize];
                    if !grown[g] {
                        grown[g] = true;
                        grown_nodes.push(g);
                    }
                }
            }
        }
        // In node order, as a sweep over every node would take them (Gauss–Seidel: a node
        // reads the UVs its predecessors in the sweep have moved).
        grown_nodes.sort_unstable();
        moved.clear();
        for &node in &grown_nodes {
            let (k0, k1, movable) = nodes[node];
            if movable == Move::Held || (split[node] && !bad[node]) {
                continue;
            }
            // Each copy's direction of motion (a cap seam's: away from the pole).
            let axis = |uv: Vec2| match movable {
                Move::Radial(c) => (uv - c).normalize_or_zero(),
                _ => Vec2::ZERO,
            };
            // One shift for every copy: the mean over their neighbours of (neighbour − copy),
            // in `v` along a band's seam, along each copy's radius across a cap's seam.
            let (mut shift, mut along, mut count) = (Vec2::ZERO, 0.0f32, 0usize);
            let mut target = Vec2::ZERO;
            for &i in &order[k0..k1] {
                let at = Vec2::from(mesh.uvs[i as usize]);
                for e in &edges[start[i as usize]..start[i as usize + 1]] {
                    if chart[e.1 as usize] != chart[i as usize] {
                        continue;
                    }
                    let d = Vec2::from(mesh.uvs[e.1 as usize]) - at;
                    target += Vec2::from(mesh.uvs[e.1 as usize]);
                    shift += d;
                    along += d.dot(axis(at));
                    count += 1;
                }
            }
            if count == 0 {
                continue;
            }
            let (shift, along) = (shift / count as f32, along / count as f32);
            let merged = target / count as f32;
            for &i in &order[k0..k1] {
                let at = Vec2::from(mesh.uvs[i as usize]);
                let to = match movable {
                    Move::Free => at + shift,
                    Move::Merge => merged,
                    Move::AlongV => at + Vec2::new(0.0, shift.y),
                    Move::Radial(_) => at + axis(at) * along,
                    Move::Held => at,
                };
                mesh.uvs[i as usize] = to.to_array();
                moved.push(i);
            }
        }
        // Next sweep's work: this one's flipped triangles and those around a moved copy.
        for &t in &work {
            in_work[t as usize] = true;
        }
        for &i in &moved {
            for &t in &tri_of[tri_start[i as usize]..tri_start[i as usize + 1]] {
                if !in_work[t as usize] {
                    in_work[t as usize] = true;
                    work.push(t);
                }
            }
        }
        for &t in &work {
            in_work[t as usize] = false;
        }
    }
}

/// How [`untangle`] may move the copies of one position.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Move {
    /// One UV (copies made for other reasons, such as a pole's fan pieces): anywhere.
    Free,
    /// The two sides of a band's `u` seam ([`seam_pair`]): both alike, in `v` only.
    AlongV,
    /// The two edges of a cap's sector (both at one distance from its pole, the centre given):
    /// each along its own radius, by one amount, so both stay at one arc share.
    Radial(Vec2),
    /// Copies in one cap at different distances from its pole: all to one UV, the mean of
    /// their neighbours.
    Merge,
    /// Anything else (a cut between charts, a branch's join): not at all.
    Held,
}

/// How the copies of one position with these distinct UVs may move.
fn node_move(layout: &Layout, uvs: &[[f32; 2]]) -> Move {
    match uvs {
        [_] => Move::Free,
        [a, b] if seam_pair(layout, *a, *b) => Move::AlongV,
        _ => {
            let Some(caps) = &layout.caps else {
                return Move::Held;
            };
            let chart = layout.chart_at(uvs[0]);
            let Some(k) = crate::atlas::CAP_CHARTS
                .iter()
                .position(|&c| Some(c) == chart)
            else {
                return Move::Held;
            };
            if uvs.iter().any(|&uv| layout.chart_at(uv) != chart) {
                return Move::Held;
            }
            let c = Vec2::from(caps.centre[k]);
            let r: Vec<f32> = uvs
                .iter()
                .map(|&uv| (Vec2::from(uv) - c).length())
                .collect();
            let (lo, hi) = r
                .iter()
                .fold((f32::MAX, 0.0f32), |(l, h), &x| (l.min(x), h.max(x)));
            match uvs.len() {
                2 if hi - lo <= 1e-5 * hi + 1e-7 => Move::Radial(c),
                // Copies inside one cap at different distances from its pole: the centres of a
                // triangle's fan pieces around the pole (each piece's mean, [`super::uv`]),
                // one point of the surface that the cap maps to one point.
                _ if hi - lo > 1e-5 * hi + 1e-7 => Move::Merge,
                _ => Move::Held,
            }
        }
    }
}

/// Whether two UVs of one position are the two sides of a `u` seam: in one chart, at one `v`,
/// and at least half the chart's width apart in `u` (the seam's copies sit at its two edges).
fn seam_pair(layout: &Layout, a: [f32; 2], b: [f32; 2]) -> bool {
    let Some(chart) = layout.chart_at(a) else {
        return false;
    };
    if layout.chart_at(b) != Some(chart) || (a[1] - b[1]).abs() > 1e-6 {
        return false;
    }
    let r = layout.chart_rect(chart);
    (a[0] - b[0]).abs() >= 0.5 * (r.u1 - r.u0)
}

/// The skin's tangents from their final UVs (Lengyel 2001, as [`super::uv`] makes them): after
/// the charts are placed and [`untangle`] has moved UVs, and again on every LOD (a simplified
/// LOD keeps mesh-b's vertices, not its triangles). `∂p/∂u` and `∂p/∂v` of each skin triangle
/// are summed per *frame*, the copies of one position at one UV in one chart, and
/// [`super::uv::tangent_frame`] makes each vertex's tangent from its frame's sums. The two sides
/// of a `u` seam in the band or a branch's chart ([`seam_pair`]: a chart's width apart, running
/// the same way) share their sums where those agree (within about 11°), so the seam does not
/// show; where they do not (next to a branch's pole, or where a corner was clamped onto the
/// seam) each side keeps its own. Copies at other UVs keep their own frames: a cap sector's two
/// edges (one seam whose sides run at the sector's gap angle to each other), a cut between band
/// and cap, a branch's join, the fan pieces around a branch's pole. A frame shared across them,
/// as mesh-b's per source vertex was, points off every side's `∂p/∂u`. Flipped triangles (the
/// minority orientation, what [`untangle`] could not open) add to a frame only where no other
/// triangle does, so a fold left does not turn its neighbours' frames. A vertex whose frame has
/// no UV area at all takes its neighbours' sums ([`borrowed_sums`]).
pub(crate) fn skin_tangents(mesh: &mut Mesh, layout: &Layout) {
    let skin_end = mesh.skin_index_count();
    let n = mesh.positions.len();
    // Frames: runs of one position, chart and UV (sorted keys, so frame ids follow the keys and
    // no hash order reaches an output).
    let chart: Vec<Option<u16>> = mesh.uvs.iter().map(|&uv| layout.chart_at(uv)).collect();
    let key = |i: u32| {
        (
            mesh.positions[i as usize].map(f32::to_bits),
            chart[i as usize],
            mesh.uvs[i as usize].map(f32::to_bits),
        )
    };
    let mut sorted: Vec<(FrameKey, u32)> = (0..n as u32).map(|i| (key(i), i)).collect();
    sorted.sort_unstable();
    let order: Vec<u32> = sorted.iter().map(|s| s.1).collect();
    let mut frame = vec![0u32; n];
    // Per frame, one of its vertices.
    let mut first: Vec<u32> = Vec::new();
    for (k, &i) in order.iter().enumerate() {
        if k == 0 || sorted[k - 1].0 != sorted[k].0 {
            first.push(i);
        }
        frame[i as usize] = first.len() as u32 - 1;
    }
    // Seam pairs: consecutive frames of one position and chart (not a cap) across a `u` seam.
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for f in 1..first.len() {
        let (a, b) = (first[f - 1] as usize, first[f] as usize);
        let in_cap = chart[a].is_none_or(|c| crate::atlas::CAP_CHARTS.contains(&c));
        if mesh.positions[a] == mesh.positions[b]
            && chart[a] == chart[b]
            && !in_cap
            && seam_pair(layout, mesh.uvs[a], mesh.uvs[b])
        {
            pairs.push((f - 1, f));
        }
    }
    let signed = |t: &[u32]| {
        let q = [0, 1, 2].map(|k| Vec2::from(mesh.uvs[t[k] as usize]));
        let p = [0, 1, 2].map(|k| Vec3::from(mesh.positions[t[k] as usize]));
        let area = (p[1] - p[0]).cross(p[2] - p[0]).length();
        f64::from((q[1] - q[0]).perp_dot(q[2] - q[0]).signum() * area)
    };
    let (pos, neg) = mesh.indices[..skin_end]
        .chunks_exact(3)
        .map(signed)
        .fold((0.0, 0.0), |(p, q), s| (p + s.max(0.0), q - s.min(0.0)));
    let sign = if pos >= neg { 1.0 } else { -1.0 };
    // Per frame: sums over its unflipped triangles, and over its flipped ones.
    // Triangles without UV (or surface) area, whose corners may have no sums of their own, and
    // the skin's vertices.
    let mut sums = vec![[Vec3::ZERO; 4]; first.len()];
    // The frames of a seam pair, and their triangles' in-plane `∂p/∂u` per orientation slot
    // (frame, slot, direction): whether the pair may share its sums.
    let mut in_pair = vec![false; first.len()];
    for &(a, b) in &pairs {
        in_pair[a] = true;
        in_pair[b] = true;
    }
    let mut seam_dirs: Vec<(u32, usize, Vec3)> = Vec::new();
    let mut used = vec![false; n];
    let mut slivers: Vec<[u32; 3]> = Vec::new();
    for t in mesh.indices[..skin_end].chunks_exact(3) {
        let idx = [0, 1, 2].map(|k| t[k] as usize);
        let p = idx.map(|i| Vec3::from(mesh.positions[i]));
        let uv = idx.map(|i| Vec2::from(mesh.uvs[i]));
        let Some((tu, tv)) =
            super::uv::face_tangents(p, uv).filter(|f| *f != (Vec3::ZERO, Vec3::ZERO))
        else {
            slivers.push([t[0], t[1], t[2]]);
            for &i in &idx {
                used[i] = true;
            }
            continue;
        };
        let at = if (uv[1] - uv[0]).perp_dot(uv[2] - uv[0]) * sign > 0.0 {
            0
        } else {
            2
        };
        // Each corner's `∂p/∂u` on its own tangent plane, of the triangle's weight (MikkTSpace's
        // projection before the sum, Mikkelsen 2008): a triangle standing steep to the vertex
        // normal (a fork's crease with the body, a coarse LOD's fold) has a `∂p/∂u` mostly along
        // the normal, whose small in-plane part would otherwise count for little against the
        // others' while the shader's frame is the in-plane one (carrot seed 17 at deformity 1:
        // 42° off the corners' mean there).
        let weight = tu.length();
        for &i in &idx {
            let n = Vec3::from(mesh.normals[i]);
            let d = (tu - n * n.dot(tu)).normalize_or_zero();
            if in_pair[frame[i] as usize] {
                seam_dirs.push((frame[i], at, d));
            }
            let f = &mut sums[frame[i] as usize];
            f[at] += d * weight;
            f[at + 1] += tv;
            used[i] = true;
        }
    }
    // Per frame: its sums, and its UV orientation (the bitangent's sign `w`).
    let pick = |f: [Vec3; 4]| {
        if f[0] != Vec3::ZERO || f[1] != Vec3::ZERO {
            (f[0], f[1], sign)
        } else {
            (f[2], f[3], -sign)
        }
    };
    let mut sums: Vec<(Vec3, Vec3, f32)> = sums.into_iter().map(pick).collect();
    seam_dirs.sort_unstable_by_key(|d| (d.0, d.1));
    let dirs_of = |f: usize, at: usize| {
        let lo = seam_dirs.partition_point(|d| (d.0 as usize, d.1) < (f, at));
        let hi = seam_dirs.partition_point(|d| (d.0 as usize, d.1) <= (f, at));
        &seam_dirs[lo..hi]
    };
    for (a, b) in pairs {
        let (sa, sb) = (sums[a], sums[b]);
        // Shared only where the shared `∂p/∂u` stays on the side of every triangle's of both
        // frames (of the orientation they keep): a sliver on the seam whose `∂p/∂u` lies
        // nearly square to the others' (its third corner a hair off the seam in `u`) would
        // otherwise be tipped past 90° by the other side's few degrees (one corner in about
        // 540,000 of LOD 0 over seeds 0-29 of a preset: Fuji seed 17, orange seeds 4 and 10,
        // the banana, the carrot, the misshapen tomato).
        let at = if sa.2 == sign { 0 } else { 2 };
        let both = sa.0 + sb.0;
        let keeps_sides = || {
            dirs_of(a, at)
                .iter()
                .chain(dirs_of(b, at))
                .all(|d| d.2.dot(both) > 0.0)
        };
        if sa.2 == sb.2
            && sa.0.normalize_or_zero().dot(sb.0.normalize_or_zero()) > SEAM_SHARED_COS
            && keeps_sides()
        {
            let both = (sa.0 + sb.0, sa.1 + sb.1, sa.2);
            sums[a] = both;
            sums[b] = both;
        }
    }
    // Skin vertices whose frame has sums keep them; a sliver's corner whose frame has none
    // borrows its neighbours'.
    let has = |i: u32| {
        let s = sums[frame[i as usize] as usize];
        s.0 != Vec3::ZERO || s.1 != Vec3::ZERO
    };
    let framed: Vec<bool> = (0..n as u32).map(|i| used[i as usize] && has(i)).collect();
    let borrowed = borrowed_sums(
        &slivers,
        &mesh.positions,
        &framed,
        &chart,
        &frame,
        &has,
        &sums,
        sign,
    );
    let own = (0..n)
        .filter(|&i| framed[i])
        .map(|i| (i, sums[frame[i] as usize]));
    for (i, (tan, bit, w)) in own.chain(borrowed) {
        let mut t = super::uv::tangent_frame(Vec3::from(mesh.normals[i]), tan, bit);
        // `w` from the triangles' UV orientation, not from the vertex normal, which at a crease
        // (a cavity's rim, a simplified LOD's fold) can face away from some of its triangles
        // and would mirror the bitangent.
        t[3] = w;
        mesh.tangents[i] = t;
    }
}

/// Per skin vertex whose frame has no sums (`has` false: every triangle of its position, UV
/// and chart one of the `slivers` without UV area, as a simplified LOD keeps them or a join's
/// corners clamped onto one `u` make them), the sums it takes instead in [`skin_tangents`], as
/// `(vertex, (∂p/∂u, ∂p/∂v, w))`, every such vertex once:
///
/// 1. the unflipped frame sums (orientation `sign`) of the other corners of its triangles in
///    its own chart, or what those borrowed in an earlier pass, over as many passes as a run of
///    such slivers needs;
/// 2. where none of its chart reaches it so, the unflipped sums of the nearest vertex of its
///    chart (in space) that has them (carrot seed 0 at deformity 1: 14 vertices over LODs 0-2,
///    on a fork slot's `u` seam between triangles that fold, which kept the UV transfer's
///    tangent up to 124° off before);
/// 3. where its chart has no unflipped frame at all, any neighbour's sums, of any chart or
///    orientation, over passes as in 1;
/// 4. where nothing reaches it either, no sums: a frame square to its normal in some
///    direction, with `w` of `sign` ([`super::uv::tangent_frame`]), which
///    [`super::uv_stats::tangent_faults`] counts as unframed.
///
/// `framed` says which vertices have sums of their own (a skin vertex whose frame `has`).
#[allow(clippy::too_many_arguments)]
fn borrowed_sums(
    slivers: &[[u32; 3]],
    positions: &[[f32; 3]],
    framed: &[bool],
    chart: &[Option<u16>],
    frame: &[u32],
    has: &dyn Fn(u32) -> bool,
    sums: &[(Vec3, Vec3, f32)],
    sign: f32,
) -> Vec<(usize, (Vec3, Vec3, f32))> {
    // The slivers' corners without sums (sorted, so a binary search finds each); every
    // triangle of such a vertex is a sliver.
    let mut lonely: Vec<u32> = slivers
        .iter()
        .flatten()
        .copied()
        .filter(|&i| !has(i))
        .collect();
    if lonely.is_empty() {
        return Vec::new();
    }
    lonely.sort_unstable();
    lonely.dedup();
    let tris: Vec<&[u32; 3]> = slivers
        .iter()
        .filter(|t| t.iter().any(|&i| !has(i)))
        .collect();
    let at = |i: u32| lonely.binary_search(&i).ok();
    let mut got: Vec<Option<(Vec3, Vec3, f32)>> = vec![None; lonely.len()];
    // Passes over the slivers until no vertex gains sums: `open` says whether a neighbour's
    // sums may be taken (its chart, its orientation), `rank` which of a vertex's sums to
    // prefer (the lowest present).
    let passes = |got: &mut Vec<Option<(Vec3, Vec3, f32)>>,
                  open: &dyn Fn(u32, u32, f32) -> bool,
                  rank: &dyn Fn(u32, u32, f32) -> usize| {
        loop {
            let mut acc = vec![[(Vec3::ZERO, Vec3::ZERO, 0.0f32); 4]; lonely.len()];
            for t in &tris {
                for (&i, k) in t.iter().filter_map(|i| Some(i).zip(at(*i))) {
                    if got[k].is_some() {
                        continue;
                    }
                    for &j in t.iter().filter(|&&j| j != i) {
                        let from = match has(j) {
                            true => Some(sums[frame[j as usize] as usize]),
                            false => at(j).and_then(|m| got[m]),
                        };
                        let Some((tu, tv, w)) = from.filter(|f| open(i, j, f.2)) else {
                            continue;
                        };
                        let slot = &mut acc[k][rank(i, j, w)];
                        slot.0 += tu;
                        slot.1 += tv;
                        slot.2 = w;
                    }
                }
            }
            let mut grew = false;
            for (g, a) in got.iter_mut().zip(&acc).filter(|(g, _)| g.is_none()) {
                *g = a
                    .iter()
                    .find(|s| s.0 != Vec3::ZERO || s.1 != Vec3::ZERO)
                    .copied();
                grew |= g.is_some();
            }
            if !grew {
                break;
            }
        }
    };
    let same = |i: u32, j: u32| chart[i as usize] == chart[j as usize];
    // 1. Unflipped sums of the vertex's own chart, along runs of slivers.
    passes(&mut got, &|i, j, w| same(i, j) && w == sign, &|_, _, _| 0);
    // 2. The nearest vertex of the chart with unflipped sums of its own.
    if got.iter().any(Option::is_none) {
        let with: Vec<u32> = (0..positions.len() as u32)
            .filter(|&j| framed[j as usize] && sums[frame[j as usize] as usize].2 == sign)
            .collect();
        for (&i, g) in lonely
            .iter()
            .zip(got.iter_mut())
            .filter(|(_, g)| g.is_none())
        {
            let p = Vec3::from(positions[i as usize]);
            let d = |j: u32| Vec3::from(positions[j as usize]).distance_squared(p);
            *g = with
                .iter()
                .copied()
                .filter(|&j| same(i, j))
                .min_by(|&a, &b| d(a).total_cmp(&d(b)).then(a.cmp(&b)))
                .map(|j| sums[frame[j as usize] as usize]);
        }
    }
    // 3. Any neighbour's: its own chart first, then unflipped first.
    passes(&mut got, &|_, _, _| true, &|i, j, w| {
        usize::from(!same(i, j)) * 2 + usize::from(w != sign)
    });
    // 4. Nothing: a frame in some direction square to the normal.
    lonely
        .iter()
        .zip(got)
        .map(|(&i, g)| (i as usize, g.unwrap_or((Vec3::ZERO, Vec3::ZERO, sign))))
        .collect()
}

/// A vertex's frame in [`skin_tangents`]: its position's bits, its chart and its UV's bits.
type FrameKey = ([u32; 3], Option<u16>, [u32; 2]);

/// Least cosine between the two sides' `∂p/∂u` sums at which a `u` seam's copies share one
/// tangent frame ([`skin_tangents`]; about 11°).
const SEAM_SHARED_COS: f32 = 0.98;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::uv_stats::tangent_faults;
    use crate::shape::uv_stats::tests::framed_grid;

    /// The band's `u` lines ([`atlas::Caps::band_u`]) where a section has ribs, lobes or ridges
    /// (the tomatoes, the pepper, the banana) and the sweep's rays on the round species and the
    /// carrot ([`band_lines_pay`]); on the misshapen tomato at deformity 0, seeds 0-2, its band
    /// (chart 0) at worst 1.246 / 1.582 (median / p90 anisotropy, seed 1) against 1.325 /
    /// 1.686 along the rays.
    #[test]
    fn ribbed_bands_run_their_u_lines_square_to_their_rings() {
        for (id, lines) in [
            ("beefsteak_tomato", true),
            ("beefsteak_tomato_misshapen", true),
            ("bell_pepper", true),
            ("banana", true),
            ("granny_smith", false),
            ("orange", false),
            ("carrot", false),
        ] {
            let sp = crate::presets::builtin(id).unwrap();
            let layout = crate::shape::atlas_layout(&sp).unwrap();
            let caps = layout.caps.as_ref().unwrap();
            assert_eq!(!caps.band_u.is_empty(), lines, "{id}");
        }
        let sp = crate::presets::builtin("beefsteak_tomato_misshapen").unwrap();
        let layout = crate::shape::atlas_layout(&sp).unwrap();
        for seed in 0..3 {
            let v = crate::generate(&sp, seed, 0.0).unwrap();
            let lod = &v.lods[0];
            let band: Vec<u32> = lod.indices[..lod.skin_index_count()]
                .chunks_exact(3)
                .filter(|t| {
                    let c = t
                        .iter()
                        .map(|&i| Vec2::from(lod.uvs[i as usize]))
                        .sum::<Vec2>()
                        / 3.0;
                    layout.chart_at(c.into()) == Some(0)
                })
                .flatten()
                .copied()
                .collect();
            let s = crate::shape::uv_stats::uv_stats(lod, &band).unwrap();
            assert!(
                s.anisotropy_median <= 1.28 && s.anisotropy_p90 <= 1.61,
                "seed {seed}: {s:?}"
            );
        }
    }

    /// A sphere of radius 40 mm in the default layout's body chart, `rings` × `cols` quads
    /// (`v` from the root pole at `-y`, the pole rows collapsed onto the poles), whose sweep `u`
    /// runs unevenly round it: the azimuth at `u` is `2πu + a sin 2πu`, so its rings are
    /// `1 + a` times longer per unit of `u` on one side than the even sphere's and `1 - a` on
    /// the other (a deformed item's lopsided bulge).
    fn uneven_sphere(rings: u32, cols: u32, a: f32) -> Mesh {
        use std::f32::consts::{PI, TAU};
        let body = Layout::default().body;
        let mut m = Mesh::default();
        for i in 0..=rings {
            let v = i as f32 / rings as f32;
            let (st, ct) = libm::sincosf(PI * v);
            for j in 0..=cols {
                let u = j as f32 / cols as f32;
                let (sp, cp) = libm::sincosf(TAU * u + a * libm::sinf(TAU * u));
                let n = [st * cp, -ct, -st * sp];
                m.positions.push(n.map(|x| 0.04 * x));
                m.normals.push(n);
                m.tangents.push([0.0, 0.0, 0.0, 1.0]);
                m.uvs.push(body.to_atlas(u, v));
            }
        }
        for i in 0..rings {
            for j in 0..cols {
                let a = i * (cols + 1) + j;
                let (b, c) = (a + 1, a + cols + 1);
                m.indices.extend([a, b, c + 1, a, c + 1, c]);
            }
        }
        m
    }

    /// A deformed item whose rings are longer on one side than its sweep's even turns give them
    /// gets more of the turn there ([`ItemArcs::turn`]): on a sphere whose `u` runs 1.3 times
    /// as fast round it on one side as on the other, laid out in the even sphere's charts, the
    /// skin's texels stay square and even (median / p90 anisotropy 1.03 / 1.08, density p99 /
    /// median 1.11; before, at the sweep's turns, 1.23 / 1.37 and 1.66), in the body's charts
    /// and unfolded; the even sphere keeps its own figures (p90 1.08).
    #[test]
    fn a_lopsided_item_spreads_its_turn_by_its_rings() {
        let base = uneven_sphere(48, 96, 0.0);
        let layout = Layout::for_profile(&measure_profile(&base).unwrap()).unwrap();
        let mut m = uneven_sphere(48, 96, 0.3);
        place_body_charts(&mut m, &layout);
        let s = crate::shape::uv_stats::uv_stats(&m, &m.indices).unwrap();
        assert!(
            s.anisotropy_median <= 1.06
                && s.anisotropy_p90 <= 1.12
                && s.density_p99_over_median <= 1.25
                && s.flipped < 1e-3,
            "{s:?}"
        );
        for (i, &uv) in m.uvs.iter().enumerate() {
            assert!(
                matches!(layout.chart_at(uv), Some(c) if c == 0 || atlas::CAP_CHARTS.contains(&c)),
                "vertex {i} at {uv:?}"
            );
        }
        // The even sphere stays where the sweep puts it.
        let mut e = base.clone();
        place_body_charts(&mut e, &layout);
        let s = crate::shape::uv_stats::uv_stats(&e, &e.indices).unwrap();
        assert!(s.anisotropy_p90 <= 1.1, "{s:?}");
    }

    /// From tangents turned every way, [`skin_tangents`] gives every vertex the frame of its UVs:
    /// the grid's own, the vertex without UV area beside it its neighbours', and the sliver of
    /// such vertices with no framed neighbour the nearest framed vertex's of its chart (before,
    /// it kept whatever tangent it had).
    #[test]
    fn skin_tangents_frame_every_vertex_even_without_uv_area() {
        let layout = Layout::default();
        for start in [[0.0, 1.0, 0.0, -1.0], [-1.0, 0.0, 0.0, 1.0], [0.0; 4]] {
            let mut m = framed_grid(start);
            skin_tangents(&mut m, &layout);
            let r = tangent_faults(&m, &layout, 1.0);
            assert_eq!(
                (r.faults, r.strict, r.lonely, r.lonely_strict, r.unframed),
                (0, 0, 4, 0, 0),
                "from {start:?}: {r:?}"
            );
            for (i, t) in m.tangents.iter().enumerate() {
                assert!(
                    Vec3::from_slice(&t[..3]).distance(Vec3::X) < 1e-5 && t[3] == 1.0,
                    "vertex {i} from {start:?}: {t:?}"
                );
            }
        }
    }
}
