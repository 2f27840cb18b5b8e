//! # Cap charts on the skin: the body profile and the cut into band and caps (issue 10 item 4)
//!
//! The uv stage writes the body chart as one rectangle, `u` around and the sweep's `v` along
//! ([`super::uv`]); next to each pole that rectangle squeezes a whole row of texels into a point
//! (a "dartboard with a twisted centre"). [`crate::atlas::Layout::for_profile`] lays out a band
//! and two caps instead (an azimuthal equidistant projection of each end, Snyder, *Map
//! Projections: A Working Manual*, USGS 1987, §25); this module measures what that layout needs
//! on the species' base skin ([`measure_profile`]) and moves a skin's body triangles into it
//! ([`place_body_charts`]):
//!
//! 1. each body triangle goes to the chart of the mean arc share of its corners, so the cut is a
//!    closed loop of mesh edges near the layout's cut (the charts' [`crate::atlas::GHOST`]
//!    margins cover the few millimetres the loop strays from it);
//! 2. a vertex used by triangles of two charts is duplicated, one copy per chart, at the same
//!    position and normal: the welded surface stays watertight and the cut is one more UV seam
//!    (the decimator already keeps seams, [`super::decimate`]);
//! 3. cap vertices get tangents from their cap UVs (Lengyel 2001, as [`super::uv`] does),
//!    accumulated over the cap's triangles on the welded positions, so the `u ≡ 0` seam's
//!    duplicates inside a cap share one frame. Band vertices keep theirs (the band's `v` is a
//!    monotone function of the sweep's, so `∂p/∂u` keeps its direction).

use glam::{Vec2, Vec3};

use crate::Mesh;
use crate::atlas::{BodyChart, BodyProfile, Layout};

/// Bins of the sweep's `v` in a measured [`BodyProfile`].
pub const PROFILE_BINS: usize = 64;

/// The base skin's girth and meridian speed per bin of the sweep's `v`, from its body triangles
/// (UVs in the default layout, as the uv stage writes them): per triangle, `∂p/∂u` and `∂p/∂v`
/// solved from its edges and UV differences, into the bin of its centroid; per bin the medians
/// weighted by UV area (over `u` at that `v`). Bins no triangle reached, and the two bins at
/// the poles, take the nearest filled bin's values. `None` when no body triangle has a usable
/// parametrisation.
pub fn measure_profile(skin: &Mesh) -> Option<BodyProfile> {
    let body = Layout::default().body;
    let n = PROFILE_BINS;
    // Per bin: (girth, speed, weight) samples, reduced to weighted medians (a pole's fan
    // triangles, squeezed to slivers in UV, give wild derivatives that a mean would keep).
    let mut bins: Vec<Vec<(f32, f32, f64)>> = vec![Vec::new(); n];
    let skin_end = skin.skin_index_count();
    for t in skin.indices[..skin_end].chunks_exact(3) {
        let uv = [t[0], t[1], t[2]].map(|i| skin.uvs[i as usize]);
        if !uv.iter().all(|p| body.contains(*p)) {
            continue;
        }
        let l = uv.map(|p| {
            let l = body.to_local(p);
            Vec2::new(l[0], l[1])
        });
        // A pole's fan (its centre at `v` 0 or 1, whose `u` means nothing) says nothing.
        if l.iter().any(|l| l.y <= 0.0 || l.y >= 1.0) {
            continue;
        }
        let p = [t[0], t[1], t[2]].map(|i| Vec3::from(skin.positions[i as usize]));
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
    let median = |s: &mut Vec<(f32, f64)>| -> f32 {
        s.sort_by(|a, b| a.0.total_cmp(&b.0));
        let half = s.iter().map(|x| x.1).sum::<f64>() * 0.5;
        let mut acc = 0.0;
        for &(x, w) in s.iter() {
            acc += w;
            if acc >= half {
                return x;
            }
        }
        s.last().map_or(0.0, |x| x.0)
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
        girth[b] = median(&mut samples.iter().map(|s| (s.0, s.2)).collect());
        speed[b] = median(&mut samples.iter().map(|s| (s.1, s.2)).collect());
    }
    let filled: Vec<usize> = (0..n).filter(|&b| girth[b].is_finite()).collect();
    if filled.is_empty() {
        return None;
    }
    let mut out = BodyProfile {
        girth: vec![0.0; n],
        speed: vec![0.0; n],
    };
    for b in 0..n {
        let src = *filled
            .iter()
            .min_by_key(|&&f| (f as i64 - b as i64).unsigned_abs())
            .expect("not empty");
        out.girth[b] = girth[src];
        out.speed[b] = speed[src];
    }
    Some(out)
}

/// Moves the body triangles of `mesh` (a skin with UVs in the default layout) into `layout`'s
/// band and caps, duplicating the vertices on the cut (module doc). A layout without caps maps
/// the body rectangle affinely ([`Layout::place_body`]). Other charts' UVs are left as they are.
/// The mesh has no parts yet (the copies are appended after its last vertex; parts come later
/// in the pipeline).
pub fn place_body_charts(mesh: &mut Mesh, layout: &Layout) {
    debug_assert!(
        mesh.parts.is_empty(),
        "parts are added after the body charts"
    );
    let Some(caps) = layout.caps else {
        layout.place_body(&mut mesh.uvs);
        return;
    };
    let from = Layout::default().body;
    let skin_end = mesh.skin_index_count();
    let n = mesh.positions.len();
    // Per original vertex, its copies: [band, root cap, tip cap].
    let mut copies = vec![[u32::MAX; 3]; n];
    let mut chart_of_vertex = vec![u8::MAX; mesh.positions.len()];
    let slot = |c: BodyChart| match c {
        BodyChart::Band => 0usize,
        BodyChart::Cap(k) => 1 + k,
    };
    let mut in_cap: Vec<bool> = Vec::new();
    let mut cap_triangles: Vec<usize> = Vec::new();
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
        if chart != BodyChart::Band {
            cap_triangles.push(t);
        }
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
                mesh.uvs[id as usize] = layout.body_to_atlas(chart, l[0], l[1]);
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
            mesh.uvs[v] = layout.body_to_atlas(chart, l[0], l[1]);
            chart_of_vertex[v] = slot(chart) as u8;
        }
    }
    in_cap.resize(mesh.positions.len(), false);
    for (v, &c) in chart_of_vertex.iter().enumerate() {
        in_cap[v] = c == 1 || c == 2;
    }
    cap_tangents(mesh, &cap_triangles, &in_cap);
}

/// Tangents of the cap vertices from their cap UVs, accumulated on welded positions.
fn cap_tangents(mesh: &mut Mesh, triangles: &[usize], in_cap: &[bool]) {
    // Keyed by position: the two caps lie at opposite ends and never share one, and only cap
    // triangles are accumulated and only cap copies read. Lookups only (never iterated), so the
    // fixed hasher cannot change a result; it saves SipHash's ~2 M instructions an item.
    let mut acc: super::fasthash::FastMap<[u32; 3], (Vec3, Vec3)> =
        super::fasthash::map_with_capacity(triangles.len());
    let key = |mesh: &Mesh, i: usize| mesh.positions[i].map(f32::to_bits);
    for &t in triangles {
        let idx = [0, 1, 2].map(|k| mesh.indices[3 * t + k] as usize);
        let p = idx.map(|i| Vec3::from(mesh.positions[i]));
        let uv = idx.map(|i| Vec2::from(mesh.uvs[i]));
        let Some((tu, tv)) = super::uv::face_tangents(p, uv) else {
            continue;
        };
        for &i in &idx {
            let e = acc.entry(key(mesh, i)).or_insert((Vec3::ZERO, Vec3::ZERO));
            e.0 += tu;
            e.1 += tv;
        }
    }
    for (i, _) in in_cap.iter().enumerate().filter(|(_, c)| **c) {
        let Some(&(tan, bit)) = acc.get(&key(mesh, i)) else {
            continue;
        };
        mesh.tangents[i] = super::uv::tangent_frame(Vec3::from(mesh.normals[i]), tan, bit);
    }
}
