//! OBJ + MTL export read back by `tobj`: same vertex and triangle counts, positions, normals,
//! UVs (with OBJ's flipped v undone) and the material's texture names.

#[path = "support/export_support.rs"]
mod support;

use ripe::export::obj::{mtl_text, obj_text};

#[test]
fn tobj_reads_back_the_same_mesh() {
    let mesh = support::uv_sphere(0.04, 16, 8);
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("export_obj");
    std::fs::create_dir_all(&dir).unwrap();
    let obj = obj_text(&mesh, "granny smith 0", "item.mtl", "item").unwrap();
    let mtl = mtl_text(
        "item",
        "item_albedo.png",
        Some("item_normal.png"),
        Some((0.4, "item_roughness.png")),
    );
    ripe::export::write_file(&dir.join("item.obj"), obj.as_bytes()).unwrap();
    ripe::export::write_file(&dir.join("item.mtl"), mtl.as_bytes()).unwrap();

    let (models, materials) =
        tobj::load_obj(dir.join("item.obj"), &tobj::GPU_LOAD_OPTIONS).unwrap();
    let materials = materials.unwrap();
    assert_eq!(models.len(), 1);
    assert_eq!(models[0].name, "granny_smith_0");
    let m = &models[0].mesh;
    assert_eq!(m.positions.len() / 3, mesh.vertex_count());
    assert_eq!(m.indices.len() / 3, mesh.triangle_count());
    // Corner by corner, the same position, normal and (flipped back) UV.
    for (&a, &b) in m.indices.iter().zip(&mesh.indices) {
        let (a, b) = (a as usize, b as usize);
        for k in 0..3 {
            assert_eq!(m.positions[3 * a + k], mesh.positions[b][k]);
            assert!((m.normals[3 * a + k] - mesh.normals[b][k]).abs() < 1e-6);
        }
        assert_eq!(m.texcoords[2 * a], mesh.uvs[b][0]);
        assert!(
            (1.0 - m.texcoords[2 * a + 1] - mesh.uvs[b][1]).abs() < 1e-6,
            "v flipped back"
        );
    }
    assert_eq!(m.material_id, Some(0));
    assert_eq!(materials[0].name, "item");
    assert_eq!(
        materials[0].diffuse_texture.as_deref(),
        Some("item_albedo.png")
    );
    assert_eq!(
        materials[0].normal_texture.as_deref(),
        Some("item_normal.png")
    );
    // The PBR extension's roughness, which tobj keeps as unknown parameters.
    let unknown = &materials[0].unknown_param;
    assert_eq!(
        unknown.get("map_Pr").map(String::as_str),
        Some("item_roughness.png")
    );
    assert_eq!(unknown.get("Pr").map(String::as_str), Some("0.4"));
}

#[test]
fn bad_meshes_are_errors() {
    let mut mesh = support::uv_sphere(0.04, 6, 3);
    mesh.indices[0] = 999;
    let e = obj_text(&mesh, "x", "x.mtl", "x").unwrap_err().to_string();
    assert!(e.contains("999"), "{e}");
    let mut mesh = support::uv_sphere(0.04, 6, 3);
    mesh.normals.clear();
    assert!(obj_text(&mesh, "x", "x.mtl", "x").is_err());
}
