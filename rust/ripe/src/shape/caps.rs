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
//! 1. each body triangle goes to the chart of the mean arc share of its corners, so the cut is
//!    a closed loop of mesh edges near the layout's cut (the charts' [`crate::atlas::GHOST`]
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
        untangle(mesh, layout);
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
    untangle(mesh, layout);
    cap_tangents(mesh, &cap_triangles, &in_cap);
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
/// other copies (a cut between band and cap, a cap's sector edges, a branch's join) stay, so
/// both sides keep meeting; a fold made only of them stays too. UVs move only inside the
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
    // Nodes: the runs of vertices at one position (sorted keys, so nothing hangs on hash
    // order), each movable or held.
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_unstable_by_key(|&i| (mesh.positions[i as usize].map(f32::to_bits), i));
    let mut nodes: Vec<(usize, usize, Move)> = Vec::new();
    let mut node_of = vec![0usize; n];
    let mut k = 0;
    while k < n {
        let key = mesh.positions[order[k] as usize].map(f32::to_bits);
        let end = k + order[k..]
            .iter()
            .take_while(|&&i| mesh.positions[i as usize].map(f32::to_bits) == key)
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
    // Neighbours by triangle edges.
    let mut edges: Vec<(u32, u32)> = Vec::with_capacity(6 * skin.len());
    for t in &skin {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.push((a, b));
            edges.push((b, a));
        }
    }
    edges.sort_unstable();
    edges.dedup();
    let mut start = vec![0usize; n + 1];
    for &(a, _) in &edges {
        start[a as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    // A neighbour counts only from the vertex's own chart (a join's triangle may span two).
    let chart: Vec<Option<u16>> = mesh.uvs.iter().map(|&uv| layout.chart_at(uv)).collect();
    let mut bad = vec![false; nodes.len()];
    let mut grown = vec![false; nodes.len()];
    for _ in 0..UNTANGLE_SWEEPS {
        bad.iter_mut().for_each(|b| *b = false);
        let mut any = false;
        for (t, &a) in skin.iter().zip(&areas) {
            if flipped(&mesh.uvs, t, a) {
                for &i in t {
                    bad[node_of[i as usize]] = true;
                    any = true;
                }
            }
        }
        if !any {
            break;
        }
        // The flipped triangles' nodes and the ring around them.
        grown.copy_from_slice(&bad);
        for &(a, b) in &edges {
            if bad[node_of[a as usize]] {
                grown[node_of[b as usize]] = true;
            }
        }
        for (node, &(k0, k1, movable)) in nodes.iter().enumerate() {
            if !grown[node] || movable == Move::Held {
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
            }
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
            let Some(caps) = layout.caps else {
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
