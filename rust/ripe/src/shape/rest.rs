//! # Rest pose: how an item lies on a flat shelf
//!
//! A rigid body resting on a horizontal plane under gravity touches it with its convex hull; it
//! is in equilibrium when its centre of mass lies above the contact, and the pose a shaken or
//! dropped item ends in is, for a body this simple, the one with the lowest centre of mass (the
//! global minimum of the potential energy over orientations; see Goldberg, *Orienting polygonal
//! parts without sensors*, Algorithmica 10, 1993, and the "stable poses" of Kriegman, 1997).
//!
//! With `c` the volume centroid (uniform density) and `d` a unit direction, the height of `c`
//! above the plane when the body rests with `d` pointing down is the support function of the
//! vertices about `c`:
//!
//! ```text
//!     h(d) = max_v (v − c) · d
//! ```
//!
//! The vertices of calyx parts (sepals) are left out of the maximum: they bend under the fruit's
//! weight, so a fruit rests on its skin and stalks (an apple whose dried sepals stand a little
//! out of its eye still stands on its calyx ring).
//!
//! Equilibria are the local minima of `h` on the sphere. Two poses are offered:
//!
//! * [`rest_pose`], **placed**: the item is set down upright (its generated frame, stalk end up)
//!   and let go; it rolls to the local minimum of `h` reached by descent from `d = −Y`. An apple
//!   that stands on its calyx ring stays upright; a banana or a carrot, whose ends are points,
//!   falls onto its side. This is what a shelf-stacker's item does, and what the market layout
//!   and the Unity spawner use before turning items about +Y.
//! * [`lowest_rest_pose`], **dropped**: the global minimum of `h` (sampled on a Fibonacci sphere
//!   of [`SAMPLES`] directions, then refined), the pose a tumbled item most often ends in.
//!
//! The descent is a shrinking pattern search on the sphere (tilts about two axes normal to `d`).
//! The result is the rotation (shortest arc, so an item that stays upright keeps its yaw) that
//! turns `d` to −Y, and the centre-of-mass height. Deterministic: fixed steps, `glam` with
//! `libm`.

use glam::{DQuat, DVec3};

use crate::{Error, Mesh, Result};

/// Directions sampled before refinement.
pub const SAMPLES: usize = 1024;

/// How an item rests on a flat shelf.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestPose {
    /// Rotation (x, y, z, w) that turns the item from its generated frame to its rest pose,
    /// about its centre of mass: the resting direction `down` goes to −Y.
    pub rotation: [f32; 4],
    /// The direction, in the generated frame, that points down when the item rests.
    pub down: [f32; 3],
    /// Height of the centre of mass above the shelf at rest, in metres.
    pub com_height_m: f32,
    /// The item's volume centroid in its generated frame, in metres.
    pub centroid: [f32; 3],
}

/// The placed rest pose of a closed, outward-wound mesh: set down upright and let go (see the
/// module doc).
///
/// Errors: [`Error::Geometry`] when the mesh encloses no volume.
pub fn rest_pose(mesh: &Mesh) -> Result<RestPose> {
    let body = Body::new(mesh)?;
    let start = (body.h(-DVec3::Y), -DVec3::Y);
    Ok(body.pose(descend(&body, start, 0.02)))
}

/// The dropped rest pose: the lowest centre of mass over every orientation (see the module
/// doc).
///
/// Errors: [`Error::Geometry`] when the mesh encloses no volume.
pub fn lowest_rest_pose(mesh: &Mesh) -> Result<RestPose> {
    let body = Body::new(mesh)?;
    // Fibonacci sphere, the upright direction first: an item lowest upright is found exactly.
    let mut best = (body.h(-DVec3::Y), -DVec3::Y);
    let golden = std::f64::consts::PI * (3.0 - libm::sqrt(5.0));
    for i in 0..SAMPLES {
        let y = 1.0 - 2.0 * (i as f64 + 0.5) / SAMPLES as f64;
        let r = libm::sqrt((1.0 - y * y).max(0.0));
        let phi = golden * i as f64;
        let d = DVec3::new(r * libm::cos(phi), y, r * libm::sin(phi));
        let hd = body.h(d);
        if hd < best.0 {
            best = (hd, d);
        }
    }
    let dropped = descend(&body, best, 0.12);
    // The placed pose is an equilibrium too: never report one higher than it.
    let placed = descend(&body, (body.h(-DVec3::Y), -DVec3::Y), 0.02);
    Ok(body.pose(if placed.0 < dropped.0 {
        placed
    } else {
        dropped
    }))
}

/// Footprint elongation (ratio of the principal axes' RMS spreads across +Y) from which a rested
/// item counts as lying along its length ([`ShelfFacts::lying`]). The one copy of the rule: the
/// market of `ripe-cli` and the Unity layer (`ripe_mesh_shelf_facts`) take it from
/// [`shelf_facts`]; the C# `ShelfPlanner.LyingElongation` only states the same number.
pub const LYING_ELONGATION: f32 = 1.5;

/// What a shelf needs of an item's LOD 0, from one read of the mesh (see [`shelf_facts`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShelfFacts {
    /// Rotation (x, y, z, w) of the placed rest pose ([`rest_pose`]), normalised, then, for a
    /// lying item, turned about +Y so that its length lies along +X.
    pub rotation: [f32; 4],
    /// The rest pose's resting direction in the generated frame ([`RestPose::down`]): what
    /// points down when the item rests, before the turn about +Y.
    pub down: [f32; 3],
    /// The rested item lies along its length (footprint at least [`LYING_ELONGATION`] times
    /// longer than wide): `rotation` includes the turn onto +X.
    pub lying: bool,
    /// Smallest corner of the vertices turned by `rotation` (about the origin), metres.
    pub rested_min: [f32; 3],
    /// Largest corner of the vertices turned by `rotation`, metres.
    pub rested_max: [f32; 3],
    /// Volume the mesh encloses, cubic metres (divergence theorem, the magnitude).
    pub volume_m3: f64,
}

/// The rest rotation, footprint, rested bounds and volume of a closed, outward-wound mesh: what a
/// shelf spawner needs of an item's LOD 0 beside its meshes.
///
/// The Unity layer made these in C# (`ProduceItem.FactsOf`, 0.53-0.57 ms an item on one quiet
/// Mono thread, of which the rest pose 0.18 ms; the spawn bench's 2.2 ms was a worker's wall
/// time on a loaded machine); this is the same arithmetic, operation for operation, so the same
/// floats as that C# against the Unity stand-in (`tests/csharp/lifecycle/ShelfFactsTests.cs`
/// keeps the old C# as its reference and compares): it works in Unity's frame (z mirrored, a
/// quaternion's x and y negated) as that code did and mirrors the results back into the
/// library's frame, exactly (only signs change). The steps: [`rest_pose`], normalised; the
/// second moments across +Y of the vertices it turns (f32 turn, f64 sums); the lying rule
/// (`lying_yaw`, the one copy of it) and, for a lying item, `Quaternion.Euler(0, yaw, 0) * rest`
/// in the stand-in's product order (Unity's own `Euler` is native, `Internal_FromEulerRad`: a
/// player's last bits are not checked here), normalised; the bounds of the vertices turned by
/// the result (the mesh's own bounds for the identity); the volume as `MeshVolume.Of` sums it
/// (f64, one tetrahedron a triangle).
///
/// Errors: [`Error::Geometry`] when the mesh encloses no volume or an index is past the
/// vertices.
pub fn shelf_facts(mesh: &Mesh) -> Result<ShelfFacts> {
    let pose = rest_pose(mesh)?;
    let rest = pose.rotation;
    // The rest rotation in Unity's frame, normalised (ProduceItem.RestRotationOf).
    let rest = normalised([-rest[0], -rest[1], rest[2], rest[3]]);
    let p = &mesh.positions;
    let (rotation, lying) = match lying_yaw(&Turn::mirrored(rest), p) {
        Some(yaw) => {
            // Quaternion.Euler(0, yaw, 0) (the stand-in's Axis products reduce to this exactly).
            let h = f64::from(yaw) * std::f64::consts::PI / 360.0;
            let (s, c) = (libm::sin(h) as f32, libm::cos(h) as f32);
            let [a, b, z, w] = rest;
            let e = [0.0f32, s, 0.0, c];
            let turned = [
                e[3] * a + e[0] * w + e[1] * z - e[2] * b,
                e[3] * b + e[1] * w + e[2] * a - e[0] * z,
                e[3] * z + e[2] * w + e[0] * b - e[1] * a,
                e[3] * w - e[0] * a - e[1] * b - e[2] * z,
            ];
            (normalised(turned), true)
        }
        None => (rest, false),
    };
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    if rotation == [0.0, 0.0, 0.0, 1.0] {
        // The mesh's own bounds (ripe_mesh_bounds), z mirrored into Unity's frame.
        let b = mesh.bounds();
        (lo, hi) = (
            [b.min[0], b.min[1], -b.max[2]],
            [b.max[0], b.max[1], -b.min[2]],
        );
    } else {
        let m = Turn::mirrored(rotation);
        for q in p {
            let t = [m.x(q), m.y(q), m.z(q)];
            for k in 0..3 {
                lo[k] = lo[k].min(t[k]);
                hi[k] = hi[k].max(t[k]);
            }
        }
    }
    if p.is_empty() {
        (lo, hi) = ([0.0; 3], [0.0; 3]);
    }
    let mut six = 0.0f64;
    for t in mesh.indices.chunks_exact(3) {
        let corner = |i: u32| {
            p.get(i as usize).map(|q| q.map(f64::from)).ok_or_else(|| {
                Error::Geometry(format!(
                    "shelf facts: index {i} is past the {} vertices",
                    p.len()
                ))
            })
        };
        let ([ax, ay, az], [bx, by, bz], [cx, cy, cz]) =
            (corner(t[0])?, corner(t[1])?, corner(t[2])?);
        six += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }
    // Back into the library's frame: the mirror again (x and y of the quaternion, z of the box).
    Ok(ShelfFacts {
        rotation: [-rotation[0], -rotation[1], rotation[2], rotation[3]],
        down: pose.down,
        lying,
        rested_min: [lo[0], lo[1], -hi[2]],
        rested_max: [hi[0], hi[1], -lo[2]],
        volume_m3: six.abs() / 6.0,
    })
}

/// `q / |q|` in f32 as the Unity layer forms it (the sum of squares in f32, its root).
fn normalised(q: [f32; 4]) -> [f32; 4] {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    q.map(|c| c / n)
}

/// The yaw in degrees about +Y (Unity's frame) that lays a lying item's length along +X, or
/// `None` when it stands or is round: the principal spreads of the vertices turned by `m`
/// across +Y (the only copy of the rule: the market's `shelf_rotation` adds its jitter to
/// [`shelf_facts`], and the Unity layer calls it through `ripe_mesh_shelf_facts`).
fn lying_yaw(m: &Turn, p: &[[f32; 3]]) -> Option<f32> {
    let (mut mx, mut mz) = (0.0f64, 0.0f64);
    for q in p {
        mx += f64::from(m.x(q));
        mz += f64::from(m.z(q));
    }
    let count = p.len().max(1) as f64;
    mx /= count;
    mz /= count;
    let (mut sxx, mut szz, mut sxz) = (0.0f64, 0.0f64, 0.0f64);
    for q in p {
        let (x, w) = (f64::from(m.x(q)) - mx, f64::from(m.z(q)) - mz);
        sxx += x * x;
        szz += w * w;
        sxz += x * w;
    }
    let (sxx, szz, sxz) = (sxx / count, szz / count, sxz / count);
    let half_trace = 0.5 * (sxx + szz);
    let disc = (0.25 * (sxx - szz) * (sxx - szz) + sxz * sxz)
        .max(0.0)
        .sqrt();
    let (l1, l2) = (half_trace + disc, (half_trace - disc).max(0.0));
    let e = f64::from(LYING_ELONGATION);
    let yaw = (0.5 * libm::atan2(2.0 * sxz, sxx - szz) * (180.0 / std::f64::consts::PI)) as f32;
    (l1 > 0.0 && l1 >= e * e * l2).then_some(yaw)
}

/// A rotation as the 3 × 3 matrix Unity's `Quaternion * Vector3` forms (the same products and
/// sums in the same order), its third column negated: it turns the library's positions, read
/// mirrored in z, in Unity's frame.
struct Turn {
    m: [[f32; 3]; 3],
}

impl Turn {
    fn mirrored(r: [f32; 4]) -> Turn {
        let (x, y, z) = (r[0] * 2.0, r[1] * 2.0, r[2] * 2.0);
        let (xx, yy, zz) = (r[0] * x, r[1] * y, r[2] * z);
        let (xy, xz, yz) = (r[0] * y, r[0] * z, r[1] * z);
        let (wx, wy, wz) = (r[3] * x, r[3] * y, r[3] * z);
        Turn {
            m: [
                [1.0 - (yy + zz), xy - wz, -(xz + wy)],
                [xy + wz, 1.0 - (xx + zz), -(yz - wx)],
                [xz - wy, yz + wx, -(1.0 - (xx + yy))],
            ],
        }
    }

    fn x(&self, p: &[f32; 3]) -> f32 {
        let r = &self.m[0];
        r[0] * p[0] + r[1] * p[1] + r[2] * p[2]
    }

    fn y(&self, p: &[f32; 3]) -> f32 {
        let r = &self.m[1];
        r[0] * p[0] + r[1] * p[1] + r[2] * p[2]
    }

    fn z(&self, p: &[f32; 3]) -> f32 {
        let r = &self.m[2];
        r[0] * p[0] + r[1] * p[1] + r[2] * p[2]
    }
}

/// Vertices about the volume centroid, their coordinates in three arrays (so that the support
/// function's loop runs over two vertices an instruction).
struct Body {
    centroid: DVec3,
    rel: [Vec<f64>; 3],
}

/// Vertices [`Body::h`] takes at once: its maximum in four running lanes.
const LANES: usize = 4;

impl Body {
    fn new(mesh: &Mesh) -> Result<Body> {
        let p: Vec<DVec3> = mesh
            .positions
            .iter()
            .map(|&q| DVec3::new(f64::from(q[0]), f64::from(q[1]), f64::from(q[2])))
            .collect();
        let (mut volume, mut moment) = (0.0f64, DVec3::ZERO);
        for t in mesh.indices.chunks_exact(3) {
            let [a, b, c] =
                [t[0], t[1], t[2]].map(|i| p.get(i as usize).copied().unwrap_or_default());
            let v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += v * (a + b + c) / 4.0;
        }
        // Written so that NaN fails too.
        if volume.is_nan() || volume <= 1e-12 {
            return Err(Error::Geometry(format!(
                "rest pose: the mesh encloses no volume ({volume} m³; closed and outward-wound \
                 needed)"
            )));
        }
        let centroid = moment / volume;
        // Sepals (dried in an apple's eye, leafy on a tomato) bend under the fruit's weight: the
        // fruit rests on its skin and stalks, so calyx vertices are no support points.
        let mut soft = vec![false; p.len()];
        for part in mesh
            .parts
            .iter()
            .filter(|q| q.kind == crate::PartKind::Calyx)
        {
            let (a, n) = (part.first_index as usize, part.index_count as usize);
            for &i in mesh.indices.get(a..a + n).unwrap_or(&[]) {
                if let Some(s) = soft.get_mut(i as usize) {
                    *s = true;
                }
            }
        }
        let mut rel: [Vec<f64>; 3] = Default::default();
        for (&v, _) in p.iter().zip(&soft).filter(|(_, s)| !**s) {
            let r = v - centroid;
            rel[0].push(r.x);
            rel[1].push(r.y);
            rel[2].push(r.z);
        }
        Ok(Body { centroid, rel })
    }

    /// Height of the centroid above the plane when `d` points down: the largest `v · d`, each
    /// product formed as `DVec3::dot` forms it (`x·dx + y·dy + z·dz`, in that order), so the
    /// maximum is the same number whatever order the vertices are taken in.
    fn h(&self, d: DVec3) -> f64 {
        let [xs, ys, zs] = &self.rel;
        let dot = |i: usize| (xs[i] * d.x) + (ys[i] * d.y) + (zs[i] * d.z);
        let mut lanes = [f64::NEG_INFINITY; LANES];
        let whole = xs.len() / LANES * LANES;
        for ((x, y), z) in xs[..whole]
            .chunks_exact(LANES)
            .zip(ys[..whole].chunks_exact(LANES))
            .zip(zs[..whole].chunks_exact(LANES))
        {
            for k in 0..LANES {
                // `f64::max` of a number and NaN is the number, as here (a NaN product is never
                // greater); written as a comparison, the lanes compile to the CPU's max.
                let p = (x[k] * d.x) + (y[k] * d.y) + (z[k] * d.z);
                if p > lanes[k] {
                    lanes[k] = p;
                }
            }
        }
        (whole..xs.len())
            .map(dot)
            .chain(lanes)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    fn pose(&self, (height, down): (f64, DVec3)) -> RestPose {
        let rot = DQuat::from_rotation_arc(down, -DVec3::Y);
        let c = self.centroid;
        RestPose {
            rotation: [rot.x as f32, rot.y as f32, rot.z as f32, rot.w as f32],
            down: [down.x as f32, down.y as f32, down.z as f32],
            com_height_m: height as f32,
            centroid: [c.x as f32, c.y as f32, c.z as f32],
        }
    }
}

/// Pattern search from `start` (height, direction) with a first tilt of `step` radians, halved
/// until 10⁻⁴ rad whenever no tilt lowers the centroid.
fn descend(body: &Body, start: (f64, DVec3), mut step: f64) -> (f64, DVec3) {
    let mut best = start;
    while step > 1e-4 {
        let d = best.1;
        let a = d.any_orthonormal_vector();
        let b = d.cross(a);
        let mut moved = false;
        for axis in [a, b, -a, -b] {
            let e = (DQuat::from_axis_angle(axis, step) * d).normalize();
            let he = body.h(e);
            if he < best.0 - 1e-12 {
                best = (he, e);
                moved = true;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed box `sx × sy × sz` centred at `o`, outward-wound.
    fn cuboid(sx: f32, sy: f32, sz: f32, o: [f32; 3]) -> Mesh {
        let mut m = Mesh::default();
        for i in 0..8u32 {
            let s = |bit: u32, e: f32| if i & bit != 0 { e / 2.0 } else { -e / 2.0 };
            m.positions
                .push([o[0] + s(1, sx), o[1] + s(2, sy), o[2] + s(4, sz)]);
        }
        // Faces as quads of corner indices (outward by the right-hand rule).
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        for q in quads {
            m.indices.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
        }
        m
    }

    #[test]
    fn a_box_lies_on_its_largest_face_with_its_centre_lowest() {
        // Tall along Y: it must be laid down, on the face normal to the shortest axis (Z).
        let m = cuboid(0.04, 0.20, 0.02, [0.3, -1.0, 2.0]);
        let r = lowest_rest_pose(&m).unwrap();
        assert!((r.com_height_m - 0.01).abs() < 1e-4, "{r:?}");
        assert!(r.down[2].abs() > 0.999, "rests on a ±Z face: {r:?}");
        let c = r.centroid;
        assert!(
            (c[0] - 0.3).abs() < 1e-5 && (c[1] + 1.0).abs() < 1e-5 && (c[2] - 2.0).abs() < 1e-5
        );
        let q = DQuat::from_xyzw(
            f64::from(r.rotation[0]),
            f64::from(r.rotation[1]),
            f64::from(r.rotation[2]),
            f64::from(r.rotation[3]),
        );
        let d = DVec3::new(
            f64::from(r.down[0]),
            f64::from(r.down[1]),
            f64::from(r.down[2]),
        );
        assert!((q * d + DVec3::Y).length() < 1e-5, "down turns to −Y");
    }

    #[test]
    fn a_placed_box_stays_on_the_face_it_was_set_on() {
        // Standing on its small face is an equilibrium (flat face, centre above it): placed, it
        // stays; dropped, it lies down.
        let m = cuboid(0.04, 0.20, 0.02, [0.0; 3]);
        let placed = rest_pose(&m).unwrap();
        assert_eq!(placed.down, [0.0, -1.0, 0.0]);
        assert!((placed.com_height_m - 0.10).abs() < 1e-6);
        assert!(lowest_rest_pose(&m).unwrap().com_height_m < 0.011);
    }

    #[test]
    fn an_upright_item_keeps_its_frame() {
        // Wider than tall: it already rests on its bottom face.
        let m = cuboid(0.1, 0.05, 0.08, [0.0; 3]);
        let r = rest_pose(&m).unwrap();
        assert_eq!(r.down, [0.0, -1.0, 0.0]);
        assert_eq!(r.rotation, [0.0, 0.0, 0.0, 1.0]);
        assert!((r.com_height_m - 0.025).abs() < 1e-6);
    }

    /// Bounds of `m`'s vertices turned by `q` (glam, f64): an independent reckoning.
    fn turned_bounds(m: &Mesh, q: [f32; 4]) -> ([f64; 3], [f64; 3]) {
        let q = DQuat::from_xyzw(
            f64::from(q[0]),
            f64::from(q[1]),
            f64::from(q[2]),
            f64::from(q[3]),
        );
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for p in &m.positions {
            let t = q * DVec3::new(f64::from(p[0]), f64::from(p[1]), f64::from(p[2]));
            for (k, c) in [t.x, t.y, t.z].into_iter().enumerate() {
                lo[k] = lo[k].min(c);
                hi[k] = hi[k].max(c);
            }
        }
        (lo, hi)
    }

    #[test]
    fn a_lying_box_is_laid_along_x_and_its_facts_are_its_own() {
        // Long along Z, on its widest face already: it lies, and the turn lays it along X.
        let m = cuboid(0.04, 0.02, 0.20, [0.01, 0.0, -0.02]);
        let f = shelf_facts(&m).unwrap();
        assert!(f.lying, "{f:?}");
        let size: Vec<f32> = (0..3).map(|k| f.rested_max[k] - f.rested_min[k]).collect();
        assert!(
            (size[0] - 0.20).abs() < 1e-5 && (size[2] - 0.04).abs() < 1e-5,
            "{size:?}"
        );
        assert!(
            (size[1] - 0.02).abs() < 1e-5,
            "it stays on its widest face: {size:?}"
        );
        let (lo, hi) = turned_bounds(&m, f.rotation);
        for k in 0..3 {
            assert!(
                (f64::from(f.rested_min[k]) - lo[k]).abs() < 1e-6,
                "{k}: {f:?} {lo:?}"
            );
            assert!(
                (f64::from(f.rested_max[k]) - hi[k]).abs() < 1e-6,
                "{k}: {f:?} {hi:?}"
            );
        }
        assert!(
            (f.volume_m3 - 0.04 * 0.02 * 0.20).abs() < 1e-9,
            "{}",
            f.volume_m3
        );
        let n: f32 = f.rotation.iter().map(|c| c * c).sum();
        assert!((n - 1.0).abs() < 1e-6);
        assert_eq!(
            f.down,
            rest_pose(&m).unwrap().down,
            "the rest pose's own down"
        );
    }

    #[test]
    fn a_squat_box_stands_as_it_was_set_down() {
        let m = cuboid(0.1, 0.05, 0.08, [0.0, 0.5, 0.0]);
        let f = shelf_facts(&m).unwrap();
        assert!(!f.lying, "1.25 : 1 is no lying footprint: {f:?}");
        assert_eq!(f.rotation, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(
            (f.rested_min, f.rested_max),
            (m.bounds().min, m.bounds().max)
        );
        assert!((f.volume_m3 - 0.1 * 0.05 * 0.08).abs() < 1e-9);
        assert_eq!(f.down, rest_pose(&m).unwrap().down);
        assert!(f.down[1] < -0.999, "set down on its base: {:?}", f.down);
        // Wound inward, the volume's magnitude is the same, but no rest pose exists: an error.
        let mut inward = m.clone();
        inward.indices.reverse();
        assert!(matches!(shelf_facts(&inward), Err(Error::Geometry(_))));
    }

    #[test]
    fn no_volume_is_an_error() {
        // Wound inward: negative volume.
        let mut m = cuboid(0.1, 0.1, 0.1, [0.0; 3]);
        m.indices.reverse();
        assert!(matches!(rest_pose(&m), Err(Error::Geometry(_))));
        assert!(matches!(lowest_rest_pose(&m), Err(Error::Geometry(_))));
        assert!(matches!(
            rest_pose(&Mesh::default()),
            Err(Error::Geometry(_))
        ));
    }
}
