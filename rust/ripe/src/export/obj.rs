//! Wavefront OBJ and MTL text (Wavefront *Advanced Visualizer* manual, appendices B1 and B2).
//!
//! One object, one group, one material; every vertex written once as `v`, `vt` and `vn` with
//! the same index, so `f a/a/a` corners keep the mesh's vertex sharing and a reader that merges
//! by index triple (Blender, `tobj` with `single_index`) gets the same vertex and triangle counts.
//!
//! OBJ puts the texture origin at the bottom-left (`vt` 0 = last image row) while the core and
//! glTF put `v = 0` on the first image row, so `vt` is written as `(u, 1 − v)`. Positions stay in
//! metres, +Y up, counter-clockwise faces (what Blender's importer expects with its default
//! "Y up" setting).

use std::fmt::Write;

use crate::{Error, Mesh, Result};

/// Names in OBJ/MTL statements end at whitespace: keep them on one word.
fn one_word(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect();
    if s.is_empty() { "unnamed".into() } else { s }
}

/// The OBJ text of one mesh as object `name`, using material `material` from `mtl_file`
/// (a file name relative to the OBJ). Fails with [`Error::Geometry`] for an empty mesh,
/// mismatched attribute counts or indices out of range.
pub fn obj_text(mesh: &Mesh, name: &str, mtl_file: &str, material: &str) -> Result<String> {
    let n = mesh.positions.len();
    let geo = |m: String| Error::Geometry(format!("OBJ export of `{name}`: {m}"));
    if n == 0 || mesh.indices.is_empty() || mesh.indices.len() % 3 != 0 {
        return Err(geo(format!(
            "{n} vertices and {} indices is not a triangle mesh",
            mesh.indices.len()
        )));
    }
    for (what, len) in [("normals", mesh.normals.len()), ("uvs", mesh.uvs.len())] {
        if len != n {
            return Err(geo(format!("{len} {what} for {n} positions")));
        }
    }
    if let Some(&bad) = mesh.indices.iter().find(|&&i| i as usize >= n) {
        return Err(geo(format!("index {bad} is out of range for {n} vertices")));
    }
    let mut s = String::with_capacity(n * 96 + mesh.indices.len() * 12);
    // Writing into a String cannot fail.
    let _ = writeln!(
        s,
        "# ripe {}: {} vertices, {} triangles",
        crate::VERSION,
        n,
        mesh.triangle_count()
    );
    let _ = writeln!(s, "mtllib {}", one_word(mtl_file));
    let _ = writeln!(s, "o {}", one_word(name));
    for p in &mesh.positions {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    for t in &mesh.uvs {
        let _ = writeln!(s, "vt {} {}", t[0], 1.0 - t[1]);
    }
    for v in &mesh.normals {
        let _ = writeln!(s, "vn {} {} {}", v[0], v[1], v[2]);
    }
    let _ = writeln!(s, "usemtl {}", one_word(material));
    let _ = writeln!(s, "s 1");
    for t in mesh.indices.chunks_exact(3) {
        let (a, b, c) = (t[0] + 1, t[1] + 1, t[2] + 1);
        let _ = writeln!(s, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}");
    }
    Ok(s)
}

/// The MTL text of one material: a rough dielectric whose diffuse colour is the albedo PNG
/// `albedo_file`, with an optional tangent-space normal map as `map_Bump` (read as a normal map
/// by Blender's importer and as `normal_texture` by `tobj`) and an optional roughness (mean,
/// grey map) as the PBR extension's `Pr` / `map_Pr` (read by Blender's OBJ importer since 3.x;
/// readers without the extension ignore both).
pub fn mtl_text(
    material: &str,
    albedo_file: &str,
    normal_file: Option<&str>,
    roughness: Option<(f32, &str)>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# ripe {}", crate::VERSION);
    let _ = writeln!(s, "newmtl {}", one_word(material));
    let _ = writeln!(s, "Ka 1 1 1");
    let _ = writeln!(s, "Kd 1 1 1");
    let _ = writeln!(s, "Ks 0.04 0.04 0.04");
    let _ = writeln!(s, "Ns 40");
    let _ = writeln!(s, "d 1");
    let _ = writeln!(s, "illum 2");
    let _ = writeln!(s, "map_Kd {}", one_word(albedo_file));
    if let Some(n) = normal_file {
        let _ = writeln!(s, "map_Bump {}", one_word(n));
    }
    if let Some((r, file)) = roughness {
        let _ = writeln!(s, "Pr {}", r.clamp(0.0, 1.0));
        let _ = writeln!(s, "map_Pr {}", one_word(file));
    }
    s
}
