//! Test meshes for the export tests: a UV sphere laid out like the core's meshes (u around,
//! v from bottom pole to top, seam duplicated, tangents along +u, bitangent sign towards +v).
#![allow(dead_code)]

use ripe::Mesh;

/// A UV sphere of `radius` metres with `segments` around and `rings` from pole to pole.
pub fn uv_sphere(radius: f32, segments: u32, rings: u32) -> Mesh {
    let mut m = Mesh::default();
    let pi = std::f32::consts::PI;
    for j in 0..=rings {
        let v = j as f32 / rings as f32;
        let theta = pi * v;
        for i in 0..=segments {
            let u = i as f32 / segments as f32;
            let phi = 2.0 * pi * u;
            let n = [
                libm::sinf(theta) * libm::cosf(phi),
                -libm::cosf(theta),
                -libm::sinf(theta) * libm::sinf(phi),
            ];
            m.positions
                .push([radius * n[0], radius * n[1], radius * n[2]]);
            m.normals.push(n);
            let t = [-libm::sinf(phi), 0.0, -libm::cosf(phi)];
            // d position / d v points along [cosθ cosφ, sinθ, -cosθ sinφ].
            let dv = [
                libm::cosf(theta) * libm::cosf(phi),
                libm::sinf(theta),
                -libm::cosf(theta) * libm::sinf(phi),
            ];
            let b = cross(n, t);
            let w = if dot(b, dv) >= 0.0 { 1.0 } else { -1.0 };
            m.tangents.push([t[0], t[1], t[2], w]);
            m.uvs.push([u, v]);
        }
    }
    let row = segments + 1;
    for j in 0..rings {
        for i in 0..segments {
            let a = j * row + i;
            let quad = [a, a + 1, a + row + 1, a + row];
            for tri in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                let p = tri.map(|k| m.positions[k as usize]);
                let e1 = sub(p[1], p[0]);
                let e2 = sub(p[2], p[0]);
                let c = [
                    (p[0][0] + p[1][0] + p[2][0]) / 3.0,
                    (p[0][1] + p[1][1] + p[2][1]) / 3.0,
                    (p[0][2] + p[1][2] + p[2][2]) / 3.0,
                ];
                let area = cross(e1, e2);
                if dot(area, area) < 1e-20 {
                    continue; // degenerate at a pole
                }
                if dot(area, c) >= 0.0 {
                    m.indices.extend_from_slice(&tri);
                } else {
                    m.indices.extend_from_slice(&[tri[0], tri[2], tri[1]]);
                }
            }
        }
    }
    compact(m)
}

/// Drops vertices no triangle uses (the poles' seam copies), as the core's meshes have none.
fn compact(m: Mesh) -> Mesh {
    let mut remap = vec![u32::MAX; m.positions.len()];
    let mut out = Mesh::default();
    for &i in &m.indices {
        let i = i as usize;
        if remap[i] == u32::MAX {
            remap[i] = out.positions.len() as u32;
            out.positions.push(m.positions[i]);
            out.normals.push(m.normals[i]);
            out.tangents.push(m.tangents[i]);
            out.uvs.push(m.uvs[i]);
        }
        out.indices.push(remap[i]);
    }
    out
}

/// A square RGBA8 test texture: a checker of two colours.
pub fn checker(size: u32) -> Vec<u8> {
    let mut px = Vec::with_capacity((size * size * 4) as usize);
    for y in 0..size {
        for x in 0..size {
            let on = ((x / 4) + (y / 4)) % 2 == 0;
            px.extend_from_slice(if on {
                &[200, 40, 30, 255]
            } else {
                &[240, 220, 60, 255]
            });
        }
    }
    px
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
