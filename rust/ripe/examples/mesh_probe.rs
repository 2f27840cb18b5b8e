//! What a coarser or finer marching-cubes cell does to a preset's items: mesh-b's size, LOD 0
//! against the preset's own LOD 0 (symmetric point-to-surface distance over every skin
//! triangle's corners and centroid, brute force over a 4 mm bucket grid), and the LODs' ACMR
//! under meshoptimizer's table-driven and FIFO vertex-cache orders (`meshopt_analyzeVertexCache`
//! with a 16-entry FIFO, an NV-like (32, 32, 32) and an AMD-like (14, 64, 128) model).
//!
//! ```text
//! cargo run --release -p ripe --example mesh_probe -- [PRESET [CELL_MM [N]]]
//! ```
//!
//! Seeds 7.. (`N`, default 4) at deformity 0.25, as `profile_spawn`; the preset as built in
//! against the same preset with `shape.mesh.cell_size` set to `CELL_MM` (default 2.8). Used to
//! choose granny_smith's 2.8 mm cell (performance.md, the spawn row).

use glam::Vec3;
use ripe::stages::shape::pipeline::{build_mesh_a, generate_unmeasured, surface_settings};
use ripe::stages::shape::{StageTimings, malform, sample, surface};
use ripe::{Limits, Mesh};

/// The point of triangle `abc` nearest to `p` (Ericson, Real-Time Collision Detection §5.1.5).
fn closest_on_tri(p: Vec3, a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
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
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// A LOD's skin (parts left out): every triangle's corners and centroid, and its triangles.
fn skin(m: &Mesh) -> (Vec<Vec3>, Vec<[Vec3; 3]>) {
    let n = m.skin_index_count();
    let tris: Vec<[Vec3; 3]> = m.indices[..n]
        .chunks(3)
        .map(|t| [0, 1, 2].map(|k| Vec3::from(m.positions[t[k] as usize])))
        .collect();
    let mut pts = Vec::new();
    for t in &tris {
        pts.extend_from_slice(t);
        pts.push((t[0] + t[1] + t[2]) / 3.0);
    }
    (pts, tris)
}

/// Each point's distance to the nearest triangle (triangles bucketed by their bounding boxes
/// in 4 mm cells, rings searched outwards until no nearer cell can remain).
fn dists(pts: &[Vec3], tris: &[[Vec3; 3]]) -> Vec<f32> {
    let h = 0.004f32;
    let mut map: std::collections::BTreeMap<(i32, i32, i32), Vec<usize>> = Default::default();
    for (i, t) in tris.iter().enumerate() {
        let lo = t[0].min(t[1]).min(t[2]);
        let hi = t[0].max(t[1]).max(t[2]);
        let l = (lo / h).floor();
        let u = (hi / h).floor();
        for x in l.x as i32..=u.x as i32 {
            for y in l.y as i32..=u.y as i32 {
                for z in l.z as i32..=u.z as i32 {
                    map.entry((x, y, z)).or_default().push(i);
                }
            }
        }
    }
    pts.iter()
        .map(|&p| {
            let c = (p / h).floor();
            let mut best = f32::INFINITY;
            for r in 0i32..20 {
                for x in -r..=r {
                    for y in -r..=r {
                        for z in -r..=r {
                            if x.abs().max(y.abs()).max(z.abs()) != r {
                                continue;
                            }
                            if let Some(v) =
                                map.get(&(c.x as i32 + x, c.y as i32 + y, c.z as i32 + z))
                            {
                                for &i in v {
                                    let t = tris[i];
                                    best =
                                        best.min(p.distance(closest_on_tri(p, t[0], t[1], t[2])));
                                }
                            }
                        }
                    }
                }
                if best < (r as f32) * h {
                    break;
                }
            }
            best
        })
        .collect()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let id = args.next().unwrap_or_else(|| "granny_smith".into());
    let cell: f32 = match args.next() {
        Some(a) => a
            .parse()
            .map_err(|_| format!("CELL_MM must be a number, got {a:?}"))?,
        None => 2.8,
    };
    let n: u64 = match args.next() {
        Some(a) => a
            .parse()
            .map_err(|_| format!("N must be a number, got {a:?}"))?,
        None => 4,
    };
    if n == 0 {
        return Err("N must be at least 1 (items to compare), got 0".into());
    }
    let base = ripe::presets::builtin(&id)?;
    let mut alt = base.clone();
    alt.shape.mesh.cell_size = cell * 1e-3;
    let limits = Limits::default();
    let (mut sm, mut sx, mut sb, mut sa) = (0.0f64, 0.0f32, 0usize, 0usize);
    for seed in 7..7 + n {
        let mut tb = Vec::new();
        let mut mb = Vec::new();
        for sp in [&base, &alt] {
            let (m, _) = malform::apply(&sp.shape, &sp.malformations, seed, 0.25);
            let sk = sample::sample(&m, seed, 0.25, &limits)?;
            let mut t = StageTimings::default();
            let a = build_mesh_a(&m, &sk, &limits, &mut t)?;
            let b = surface::build_surface(&a, &surface_settings(&sp.shape), &limits, &mut t)?;
            tb.push(b.triangle_count());
            mb.push(b);
        }
        let v0 = generate_unmeasured(&base, seed, 0.25, &limits)?;
        let v1 = generate_unmeasured(&alt, seed, 0.25, &limits)?;
        let (p0, t0) = skin(&v0.lods[0]);
        let (p1, t1) = skin(&v1.lods[0]);
        let d01 = dists(&p0, &t1);
        let d10 = dists(&p1, &t0);
        let (pb, tb0) = skin(&mb[0]);
        let e0 = dists(&p0, &tb0);
        let e1 = dists(&pb, &t0);
        let ea: Vec<f32> = e0.iter().chain(&e1).copied().collect();
        let emean = ea.iter().map(|&d| d as f64).sum::<f64>() / ea.len() as f64;
        let emax = ea.iter().copied().fold(0.0f32, f32::max);
        println!(
            "  base LOD0 vs base mesh-b: mean {:.3} mm, Hausdorff {:.3} mm",
            emean * 1e3,
            emax * 1e3
        );
        let all: Vec<f32> = d01.iter().chain(&d10).copied().collect();
        let mean = all.iter().map(|&d| d as f64).sum::<f64>() / all.len() as f64;
        let max = all.iter().copied().fold(0.0f32, f32::max);
        let lods0: Vec<usize> = v0.lods.iter().map(|l| l.skin_index_count() / 3).collect();
        let lods1: Vec<usize> = v1.lods.iter().map(|l| l.skin_index_count() / 3).collect();
        println!(
            "{id} seed {seed}: mesh-b tris {} -> {}  skin LOD tris {lods0:?} -> {lods1:?}  LOD0 vs base LOD0: mean {:.3} mm, Hausdorff {:.3} mm",
            tb[0],
            tb[1],
            mean * 1e3,
            max * 1e3
        );
        for (k, l) in v1.lods.iter().enumerate() {
            let idx = &l.indices[..l.skin_index_count()];
            let vc = l.positions.len();
            let table = meshopt::optimize_vertex_cache(idx, vc);
            let fifo = meshopt::optimize_vertex_cache_fifo(idx, vc, 16);
            let a = |i: &[u32], c, w, g| meshopt::analyze_vertex_cache(i, vc, c, w, g).acmr;
            println!(
                "  LOD{k} ACMR table/fifo: fifo16 {:.3}/{:.3}  nv(32,32,32) {:.3}/{:.3}  amd(14,64,128) {:.3}/{:.3}",
                a(&table, 16, 0, 0),
                a(&fifo, 16, 0, 0),
                a(&table, 32, 32, 32),
                a(&fifo, 32, 32, 32),
                a(&table, 14, 64, 128),
                a(&fifo, 14, 64, 128)
            );
        }
        sm += mean;
        sx = sx.max(max);
        sb += tb[0];
        sa += tb[1];
    }
    println!(
        "{id} cell {cell} mm: mesh-b {} -> {} tris (mean), LOD0 mean dev {:.3} mm, max Hausdorff {:.3} mm",
        sb / n as usize,
        sa / n as usize,
        sm / n as f64 * 1e3,
        sx * 1e3
    );
    Ok(())
}
