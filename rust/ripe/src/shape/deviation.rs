//! # Shape deviation: surface distance after a similarity alignment
//!
//! How far an item's skin (growths, forks and lobes included; parts such as stalks and calyxes
//! are never passed in) is from the species' base skin, with uniform scale factored out:
//!
//! ```text
//! 1. scale        s = ∛(V_base / V_item): enclosed volumes by the divergence theorem; the item's
//!                 linear size relative to the base, 1/s, is reported on its own (`scale`)
//! 2. translate    volume centroids on each other
//! 3. rotate       ICP (Besl & McKay 1992), item vertices → closest points on the base surface,
//!                 rotation and translation by Horn's unit-quaternion method (Horn 1987),
//!                 `ICP_ITERATIONS` rounds on at most `ICP_SAMPLES` vertices
//! 4. measure      the vertices of each surface (every one up to `MEASURE_SAMPLES`, else an even
//!                 stride) to the closest point of the other (Ericson 2005, §5.1.5, through a
//!                 uniform grid of triangles whose cells and triangles are skipped when their
//!                 bounding box is farther than the best so far: the exhaustive answer, about
//!                 ten times faster), weighted by the vertex's area (a third of its
//!                 triangles'): RMS and maximum of both directions together, each divided by
//!                 the base's largest bounding-box extent
//! ```
//!
//! So a base sphere of diameter `D` with one round bump of height `h` gives `max ≈ h / D` and
//! an RMS of `h / D` times the square root of the bump's share of the area-weighted squared
//! profile; an item that is only larger, turned or moved gives 0 (up to the meshing noise, about
//! a tenth of the cell size). The alignment is rigid plus volume scale: a growth's own volume
//! shrinks the rest a little, which the figures include.

use glam::{DQuat, DVec3, Vec3};

use crate::{Error, Result};

/// Rounds of ICP rotation and translation refinement.
pub const ICP_ITERATIONS: usize = 4;
/// Most item vertices used by each ICP round (an even stride through the vertex list).
pub const ICP_SAMPLES: usize = 600;
/// Most vertices of each surface measured (an even stride through the vertex list).
pub const MEASURE_SAMPLES: usize = 10_000;

/// The figures of [`surface_deviation`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SurfaceDeviation {
    /// Area-weighted RMS surface distance after alignment, divided by the base size.
    pub rms: f32,
    /// Largest surface distance after alignment, divided by the base size.
    pub max: f32,
    /// The item's linear size relative to the base (`∛(V_item / V_base)`).
    pub scale: f32,
}

/// A closed triangle surface prepared as the reference of [`surface_deviation`]: the species'
/// base skin, built once and reused for every item.
#[derive(Debug, Clone)]
pub struct Reference {
    surface: Prepared,
    grid: TriGrid,
    /// Largest bounding-box extent in metres (the normaliser).
    size: f32,
}

impl Reference {
    /// Prepares `positions` / `triangles` (a closed, outward-wound surface; indices into
    /// `positions`, three per triangle).
    ///
    /// Fails with [`Error::Geometry`] when the surface has no triangles, an index past the
    /// vertices, non-finite coordinates or no enclosed volume.
    pub fn new(positions: &[[f32; 3]], triangles: &[u32]) -> Result<Self> {
        let surface = Prepared::new(positions, triangles, "reference")?;
        let (lo, hi) = bounds(&surface.positions);
        let size = (hi - lo).max_element();
        let grid = TriGrid::new(&surface.positions, &surface.triangles);
        Ok(Reference {
            surface,
            grid,
            size,
        })
    }

    /// The reference's largest bounding-box extent in metres.
    pub fn size(&self) -> f32 {
        self.size
    }
}

/// The deviation of the surface `positions` / `triangles` (closed, outward-wound) from
/// `reference` (see the module doc for the exact definition).
///
/// Fails with [`Error::Geometry`] under the same conditions as [`Reference::new`].
pub fn surface_deviation(
    reference: &Reference,
    positions: &[[f32; 3]],
    triangles: &[u32],
) -> Result<SurfaceDeviation> {
    let item = Prepared::new(positions, triangles, "item")?;
    let base = &reference.surface;
    // 1–2. Volume scale and centroids.
    let s = libm::cbrt(base.volume / item.volume);
    let mut rot = DQuat::IDENTITY;
    let mut t = base.centroid;
    let place = |rot: DQuat, t: DVec3, p: Vec3| -> Vec3 {
        (rot * ((p.as_dvec3() - item.centroid) * s) + t).as_vec3()
    };
    // 3. ICP: rotation and translation towards the closest base points.
    let stride = item.positions.len().div_ceil(ICP_SAMPLES).max(1);
    for _ in 0..ICP_ITERATIONS {
        let pairs: Vec<(DVec3, DVec3, f64)> = (0..item.positions.len())
            .step_by(stride)
            .map(|i| {
                let x = place(rot, t, item.positions[i]);
                let (_, y) = reference.grid.closest(x, &base.positions, &base.triangles);
                (x.as_dvec3(), y.as_dvec3(), item.weights[i])
            })
            .collect();
        let (dr, dt) = horn(&pairs);
        rot = (dr * rot).normalize();
        t = dr * t + dt;
    }
    // 4. Symmetric distances, area-weighted.
    let placed: Vec<Vec3> = item.positions.iter().map(|&p| place(rot, t, p)).collect();
    let item_grid = TriGrid::new(&placed, &item.triangles);
    let (mut sum, mut wsum, mut max) = (0.0f64, 0.0f64, 0.0f64);
    let s2 = s * s;
    let step = |n: usize| n.div_ceil(MEASURE_SAMPLES).max(1);
    let (si, sb) = (step(placed.len()), step(base.positions.len()));
    for (p, w) in placed.iter().zip(&item.weights).step_by(si) {
        let (d2, _) = reference.grid.closest(*p, &base.positions, &base.triangles);
        sum += w * s2 * f64::from(d2);
        wsum += w * s2;
        max = max.max(f64::from(d2));
    }
    for (p, w) in base.positions.iter().zip(&base.weights).step_by(sb) {
        let (d2, _) = item_grid.closest(*p, &placed, &item.triangles);
        sum += w * f64::from(d2);
        wsum += w;
        max = max.max(f64::from(d2));
    }
    let size = f64::from(reference.size.max(1e-9));
    Ok(SurfaceDeviation {
        rms: ((sum / wsum.max(1e-30)).sqrt() / size) as f32,
        max: (max.sqrt() / size) as f32,
        scale: (1.0 / s) as f32,
    })
}

/// A surface with what the measure needs: positions, triangles, vertex areas, volume, centroid.
#[derive(Debug, Clone)]
struct Prepared {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    /// A third of the area of the triangles around each vertex, in m².
    weights: Vec<f64>,
    /// Enclosed volume in m³ (> 0).
    volume: f64,
    /// Volume centroid.
    centroid: DVec3,
}

impl Prepared {
    fn new(positions: &[[f32; 3]], indices: &[u32], what: &str) -> Result<Self> {
        let n = positions.len();
        if indices.is_empty() || indices.len() % 3 != 0 {
            return Err(Error::Geometry(format!(
                "deviation: the {what} surface has {} indices (a non-empty multiple of 3 needed)",
                indices.len()
            )));
        }
        if let Some(i) = indices.iter().position(|&i| i as usize >= n) {
            return Err(Error::Geometry(format!(
                "deviation: index {i} of the {what} surface is past its {n} vertices"
            )));
        }
        if positions.iter().flatten().any(|c| !c.is_finite()) {
            return Err(Error::Geometry(format!(
                "deviation: the {what} surface has a non-finite coordinate"
            )));
        }
        let positions: Vec<Vec3> = positions.iter().map(|p| Vec3::from(*p)).collect();
        let triangles: Vec<[u32; 3]> = indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect();
        let mut weights = vec![0.0f64; n];
        let (mut volume, mut moment) = (0.0f64, DVec3::ZERO);
        for t in &triangles {
            let [a, b, c] = t.map(|i| positions[i as usize].as_dvec3());
            let area = 0.5 * (b - a).cross(c - a).length();
            for &i in t {
                weights[i as usize] += area / 3.0;
            }
            let v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += v * (a + b + c) / 4.0;
        }
        if volume.is_nan() || volume <= 1e-15 {
            return Err(Error::Geometry(format!(
                "deviation: the {what} surface encloses no volume ({volume} m³; closed and \
                 outward-wound needed)"
            )));
        }
        Ok(Prepared {
            positions,
            triangles,
            weights,
            volume,
            centroid: moment / volume,
        })
    }
}

fn bounds(points: &[Vec3]) -> (Vec3, Vec3) {
    points.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// Horn's closed-form absolute orientation (unit quaternions, no scale): the rotation `r` and
/// translation `t` minimising `Σ w |r x + t − y|²` over weighted pairs `(x, y, w)`. The
/// quaternion is the dominant eigenvector of Horn's 4 × 4 matrix, by shifted power iteration
/// from the identity (the rotations ICP asks for are small).
fn horn(pairs: &[(DVec3, DVec3, f64)]) -> (DQuat, DVec3) {
    let wsum: f64 = pairs.iter().map(|p| p.2).sum::<f64>().max(1e-30);
    let cx = pairs.iter().map(|p| p.0 * p.2).sum::<DVec3>() / wsum;
    let cy = pairs.iter().map(|p| p.1 * p.2).sum::<DVec3>() / wsum;
    let mut m = [[0.0f64; 3]; 3];
    for (x, y, w) in pairs {
        let (a, b) = ((*x - cx).to_array(), (*y - cy).to_array());
        for (i, row) in m.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e += w * a[i] * b[j];
            }
        }
    }
    let [[sxx, sxy, sxz], [syx, syy, syz], [szx, szy, szz]] = m;
    let n = [
        [sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
        [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
        [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
        [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz],
    ];
    // Shift by the largest absolute row sum so every eigenvalue is >= 0.
    let shift = n
        .iter()
        .map(|r| r.iter().map(|e| e.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let mut q = [1.0f64, 0.0, 0.0, 0.0];
    for _ in 0..64 {
        let mut next = [0.0f64; 4];
        for (i, e) in next.iter_mut().enumerate() {
            *e = shift * q[i] + (0..4).map(|j| n[i][j] * q[j]).sum::<f64>();
        }
        let len = next.iter().map(|e| e * e).sum::<f64>().sqrt();
        if len.is_nan() || len <= 1e-300 {
            break;
        }
        q = next.map(|e| e / len);
    }
    let r = DQuat::from_xyzw(q[1], q[2], q[3], q[0]).normalize();
    (r, cy - r * cx)
}

/// A uniform grid of triangles (each listed in every cell its bounding box touches) for
/// closest-point queries by growing shells of cells.
#[derive(Debug, Clone)]
struct TriGrid {
    origin: Vec3,
    cell: f32,
    dims: [i32; 3],
    /// Start of each cell's run in `items` (CSR), `cells + 1` entries.
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Each triangle's bounding box (low and high corners).
    boxes: Vec<(Vec3, Vec3)>,
}

/// Most cells along one axis of a [`TriGrid`].
const GRID_MAX_DIM: i32 = 96;

impl TriGrid {
    fn new(positions: &[Vec3], triangles: &[[u32; 3]]) -> Self {
        let (lo, hi) = bounds(positions);
        let ext = (hi - lo).max(Vec3::splat(1e-9));
        let edge = triangles
            .iter()
            .map(|t| positions[t[0] as usize].distance(positions[t[1] as usize]))
            .sum::<f32>()
            / triangles.len().max(1) as f32;
        let cell = (2.0 * edge)
            .max(ext.max_element() / GRID_MAX_DIM as f32)
            .max(1e-9);
        let dims = ((ext / cell).floor().as_ivec3() + 1)
            .min(glam::IVec3::splat(GRID_MAX_DIM))
            .to_array();
        let cells = (dims[0] * dims[1] * dims[2]) as usize;
        let cell_range = |t: &[u32; 3]| {
            let [a, b, c] = t.map(|i| positions[i as usize]);
            let (tl, th) = (a.min(b).min(c), a.max(b).max(c));
            let clamp = |p: Vec3| {
                let q = ((p - lo) / cell).floor().as_ivec3();
                [
                    q.x.clamp(0, dims[0] - 1),
                    q.y.clamp(0, dims[1] - 1),
                    q.z.clamp(0, dims[2] - 1),
                ]
            };
            (clamp(tl), clamp(th))
        };
        let index = |x: i32, y: i32, z: i32| ((z * dims[1] + y) * dims[0] + x) as usize;
        let mut counts = vec![0u32; cells + 1];
        for t in triangles {
            let (a, b) = cell_range(t);
            for z in a[2]..=b[2] {
                for y in a[1]..=b[1] {
                    for x in a[0]..=b[0] {
                        counts[index(x, y, z) + 1] += 1;
                    }
                }
            }
        }
        for i in 0..cells {
            counts[i + 1] += counts[i];
        }
        let mut fill = counts.clone();
        let mut items = vec![0u32; counts[cells] as usize];
        for (k, t) in triangles.iter().enumerate() {
            let (a, b) = cell_range(t);
            for z in a[2]..=b[2] {
                for y in a[1]..=b[1] {
                    for x in a[0]..=b[0] {
                        let c = index(x, y, z);
                        items[fill[c] as usize] = k as u32;
                        fill[c] += 1;
                    }
                }
            }
        }
        let boxes = triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| positions[i as usize]);
                (a.min(b).min(c), a.max(b).max(c))
            })
            .collect();
        TriGrid {
            origin: lo,
            cell,
            dims,
            starts: counts,
            items,
            boxes,
        }
    }

    /// The squared distance from `p` to the closest point of the surface, and that point.
    ///
    /// Cells are visited in shells of growing Chebyshev distance from `p`'s cell, triangles in
    /// each cell in list order, keeping the first strictly closer point; a cell or triangle whose
    /// bounding box is farther than the best distance so far plus [`TriGrid::slack`] cannot hold
    /// a closer point and is skipped, so the answer is the one an exhaustive visit in that order
    /// gives.
    fn closest(&self, p: Vec3, positions: &[Vec3], triangles: &[[u32; 3]]) -> (f32, Vec3) {
        let q = ((p - self.origin) / self.cell)
            .floor()
            .as_ivec3()
            .to_array();
        let d = self.dims;
        // Shells closer than `r0` lie wholly outside the grid.
        let r0 = (0..3)
            .map(|a| (-q[a]).max(q[a] - (d[a] - 1)).max(0))
            .max()
            .unwrap_or(0);
        let r_end = r0 + d[0].max(d[1]).max(d[2]) + 1;
        let (mut best, mut best_p) = (f32::INFINITY, p);
        // Squared distance beyond which a box cannot hold a point closer than `best`.
        let mut reach = f32::INFINITY;
        for r in r0..=r_end {
            self.shell(q, r, |c| {
                if self.cell_distance2(p, c) > reach {
                    return;
                }
                let (s, e) = (self.starts[c] as usize, self.starts[c + 1] as usize);
                for &k in &self.items[s..e] {
                    let (lo, hi) = self.boxes[k as usize];
                    if box_distance2(p, lo, hi) > reach {
                        continue;
                    }
                    let [a, b, cc] = triangles[k as usize].map(|i| positions[i as usize]);
                    let x = closest_on_triangle(p, a, b, cc);
                    let d2 = p.distance_squared(x);
                    if d2 < best {
                        best = d2;
                        best_p = x;
                        let r = d2.sqrt() + self.slack();
                        reach = r * r;
                    }
                }
            });
            // Every cell not yet visited lies outside the block of cells within Chebyshev
            // distance r of q, so it is at least as far from p as the nearest face of that
            // block (and every triangle whose closest point is nearer is listed in a visited
            // cell). At r = 0 that is the distance to p's own cell walls.
            let clear = self.block_clearance(p, q, r);
            if best <= clear * clear {
                break;
            }
        }
        (best, best_p)
    }

    /// The margin added to the best distance before a box is ruled out: a thousandth of a cell,
    /// far above the rounding of `f32` distances at these sizes, so pruning never drops a
    /// triangle whose computed distance could have won.
    fn slack(&self) -> f32 {
        1e-3 * self.cell
    }

    /// The squared distance from `p` to grid cell `c` (a flat index).
    fn cell_distance2(&self, p: Vec3, c: usize) -> f32 {
        let [nx, ny, _] = self.dims.map(|n| n as usize);
        let (x, y, z) = (c % nx, (c / nx) % ny, c / (nx * ny));
        let lo = self.origin + Vec3::new(x as f32, y as f32, z as f32) * self.cell;
        box_distance2(p, lo, lo + Vec3::splat(self.cell))
    }

    /// The distance from `p` (in cell `q`) to the nearest face of the block of cells within
    /// Chebyshev distance `r` of `q` (at least `r` cells: `p` lies inside cell `q`); faces on
    /// the grid's outside count too, though nothing lies past them, which keeps the bound
    /// simple and only errs towards visiting more.
    fn block_clearance(&self, p: Vec3, q: [i32; 3], r: i32) -> f32 {
        let local = (p - self.origin) / self.cell;
        let mut clear = f32::INFINITY;
        for a in 0..3 {
            let lo = local[a] - (q[a] - r) as f32;
            let hi = (q[a] + r + 1) as f32 - local[a];
            clear = clear.min(lo.min(hi));
        }
        // A thousandth of a cell less, for the rounding of `local`; never below r whole cells
        // (the bound this replaces, exact since p lies inside cell q).
        (clear - 1e-3).max(r as f32) * self.cell
    }

    /// Calls `f` with the index of every in-grid cell at Chebyshev distance exactly `r` from `q`.
    fn shell(&self, q: [i32; 3], r: i32, mut f: impl FnMut(usize)) {
        let d = self.dims;
        let inside = |a: usize, v: i32| (0..d[a]).contains(&v);
        for dz in -r..=r {
            let z = q[2] + dz;
            if !inside(2, z) {
                continue;
            }
            for dy in -r..=r {
                let y = q[1] + dy;
                if !inside(1, y) {
                    continue;
                }
                let face = dz.abs() == r || dy.abs() == r;
                let step = if face || r == 0 { 1 } else { 2 * r };
                let mut dx = -r;
                while dx <= r {
                    let x = q[0] + dx;
                    if inside(0, x) {
                        f(((z * d[1] + y) * d[0] + x) as usize);
                    }
                    dx += step.max(1);
                }
            }
        }
    }
}

/// The squared distance from `p` to the box `[lo, hi]` (0 inside).
fn box_distance2(p: Vec3, lo: Vec3, hi: Vec3) -> f32 {
    let d = (lo - p).max(p - hi).max(Vec3::ZERO);
    d.length_squared()
}

/// The closest point to `p` on triangle `abc` (Ericson, *Real-Time Collision Detection*,
/// §5.1.5: Voronoi regions of the vertices, edges and face).
pub fn closest_on_triangle(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = va + vb + vc;
    if denom.abs() < 1e-30 {
        return a;
    }
    let (v, w) = (vb / denom, vc / denom);
    a + ab * v + ac * w
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Limits;
    use crate::shape::{field, polygonize};
    use rand::Rng;

    /// A marching-cubes blob of two overlapping balls, with radial noise (an uneven surface
    /// whose triangles vary in size, like a real skin).
    fn blob() -> (Vec<Vec3>, Vec<[u32; 3]>) {
        let centres = [Vec3::ZERO, Vec3::new(0.6, 0.2, 0.0)];
        let f = field::evaluate(&centres, &[1.0, 0.7], 1.6, 0.09, &Limits::default()).unwrap();
        let b = 1.0f32 - 1.0 / (1.6 * 1.6);
        let m = polygonize::marching_cubes(&f, b * b * b, &Limits::default()).unwrap();
        let mut rng = crate::rng::stream(5, "test.deviation", 0);
        let positions = m
            .positions
            .iter()
            .map(|p| *p * (1.0 + rng.random_range(-0.02..0.02f32)))
            .collect();
        (positions, m.triangles)
    }

    /// The grid's answer is the exhaustive minimum over every triangle, to the bit, for points
    /// on, near, inside and far outside the surface and the grid (the pruning may skip work,
    /// never the closest triangle).
    #[test]
    fn grid_query_equals_exhaustive_search() {
        let (positions, triangles) = blob();
        let grid = TriGrid::new(&positions, &triangles);
        let mut rng = crate::rng::stream(6, "test.deviation", 1);
        let mut far = 0;
        for i in 0..3000 {
            let v = positions[rng.random_range(0..positions.len())];
            // Offsets from a hundredth of a cell to several grid extents.
            let scale = [0.0, 0.001, 0.02, 0.2, 1.0, 8.0][i % 6];
            let dir = Vec3::new(
                rng.random_range(-1.0..1.0f32),
                rng.random_range(-1.0..1.0f32),
                rng.random_range(-1.0..1.0f32),
            );
            let p = v + dir * scale;
            let (d2, x) = grid.closest(p, &positions, &triangles);
            let exhaustive = triangles
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|k| positions[k as usize]);
                    p.distance_squared(closest_on_triangle(p, a, b, c))
                })
                .fold(f32::INFINITY, f32::min);
            assert_eq!(
                d2.to_bits(),
                exhaustive.to_bits(),
                "point {p} (offset {scale})"
            );
            assert_eq!(p.distance_squared(x).to_bits(), d2.to_bits(), "point {p}");
            far += usize::from(d2 > 1.0);
        }
        assert!(far > 100, "the far points left the grid ({far})");
    }
}
