//! glTF binary export: structure read back from the JSON chunk, exact accessor bounds, alignment,
//! embedded PNGs, index widths, determinism and error cases.

#[path = "support/export_support.rs"]
mod support;

use ripe::Mesh;
use ripe::export::gltf::{Material, Node, Scene, read_glb, to_glb};
use ripe::export::png;
use serde_json::Value;

fn textured_material(name: &str) -> Material {
    let albedo = png::rgba8(16, 16, &support::checker(16)).unwrap();
    let height: Vec<u16> = (0..256).map(|i| ((i * 977) % 65536) as u16).collect();
    let normal = png::normal_map_from_height(&height, 16, 2.0).unwrap();
    Material {
        name: name.into(),
        base_color_factor: [1.0; 4],
        base_color_png: Some(albedo),
        normal_png: Some(png::rgb8(16, 16, &normal).unwrap()),
        metallic_roughness_png: Some(
            png::rgb8(
                16,
                16,
                &png::metallic_roughness_from_albedo(&support::checker(16)).unwrap(),
            )
            .unwrap(),
        ),
        metallic: 0.0,
        roughness: 1.0,
    }
}

fn node<'a>(name: &str, mesh: &'a Mesh, material: usize, x: f32) -> Node<'a> {
    Node {
        name: name.into(),
        mesh,
        material,
        translation: [x, 0.5, 0.0],
        rotation: [0.0, 0.0, 0.0, 1.0],
        extras: Some(serde_json::json!({ "seed": 7 })),
    }
}

fn accessor_bytes<'a>(json: &Value, bin: &'a [u8], accessor: usize) -> &'a [u8] {
    let a = &json["accessors"][accessor];
    let view = &json["bufferViews"][a["bufferView"].as_u64().unwrap() as usize];
    let off = view["byteOffset"].as_u64().unwrap() as usize;
    let len = view["byteLength"].as_u64().unwrap() as usize;
    &bin[off..off + len]
}

fn floats(bytes: &[u8]) -> Vec<f32> {
    bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

#[test]
fn structure_reads_back() {
    let sphere = support::uv_sphere(0.04, 24, 12);
    let small = support::uv_sphere(0.02, 8, 4);
    let scene = Scene {
        name: "shelf".into(),
        nodes: vec![
            node("apple-0", &sphere, 0, 0.0),
            node("apple-1", &small, 1, 0.1),
            node("apple-2", &sphere, 0, 0.2),
        ],
        materials: vec![
            textured_material("a"),
            Material::plain("wood", [0.5, 0.35, 0.2, 1.0], 0.8),
        ],
        extras: None,
    };
    let bytes = to_glb(&scene).unwrap();
    assert_eq!(bytes, to_glb(&scene).unwrap(), "same scene, same bytes");
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(bytes.len() % 4, 0);
    let glb = read_glb(&bytes).unwrap();
    let j = &glb.json;
    assert_eq!(j["asset"]["version"], "2.0");
    assert_eq!(
        j["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
        glb.bin.len()
    );
    assert_eq!(j["scenes"][0]["nodes"].as_array().unwrap().len(), 3);
    assert_eq!(j["nodes"].as_array().unwrap().len(), 3);
    // The repeated (mesh, material) pair is stored once.
    assert_eq!(j["meshes"].as_array().unwrap().len(), 2);
    assert_eq!(j["nodes"][0]["mesh"], j["nodes"][2]["mesh"]);
    assert_eq!(
        j["nodes"][1]["translation"][0].as_f64().unwrap() as f32,
        0.1
    );
    assert_eq!(j["nodes"][1]["extras"]["seed"], 7);

    for view in j["bufferViews"].as_array().unwrap() {
        let off = view["byteOffset"].as_u64().unwrap();
        assert_eq!(off % 4, 0, "bufferView alignment");
        assert!(off + view["byteLength"].as_u64().unwrap() <= glb.bin.len() as u64);
    }

    let prim = &j["meshes"][0]["primitives"][0];
    let attrs = &prim["attributes"];
    let pos = attrs["POSITION"].as_u64().unwrap() as usize;
    let data = floats(accessor_bytes(j, &glb.bin, pos));
    let flat: Vec<f32> = sphere.positions.iter().flatten().copied().collect();
    assert_eq!(data, flat);
    let b = sphere.bounds();
    let min: Vec<f32> = j["accessors"][pos]["min"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() as f32)
        .collect();
    let max: Vec<f32> = j["accessors"][pos]["max"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() as f32)
        .collect();
    assert_eq!(min, b.min.to_vec());
    assert_eq!(max, b.max.to_vec());
    let tan = attrs["TANGENT"].as_u64().unwrap() as usize;
    assert_eq!(j["accessors"][tan]["type"], "VEC4");
    for t in floats(accessor_bytes(j, &glb.bin, tan)).chunks_exact(4) {
        assert!(t[3] == 1.0 || t[3] == -1.0);
        assert!(((t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt() - 1.0).abs() < 1e-5);
    }
    let idx = prim["indices"].as_u64().unwrap() as usize;
    assert_eq!(
        j["accessors"][idx]["componentType"], 5123,
        "u16 indices for a small mesh"
    );
    assert_eq!(
        j["accessors"][idx]["count"].as_u64().unwrap() as usize,
        sphere.indices.len()
    );
    assert_eq!(
        j["accessors"][idx]["max"][0].as_u64().unwrap(),
        u64::from(*sphere.indices.iter().max().unwrap())
    );

    // Material 0: both textures are PNGs of the right size; material 1 has none.
    let m0 = &j["materials"][0];
    for tex in [
        &m0["pbrMetallicRoughness"]["baseColorTexture"]["index"],
        &m0["normalTexture"]["index"],
    ] {
        let image = &j["images"][j["textures"][tex.as_u64().unwrap() as usize]["source"]
            .as_u64()
            .unwrap() as usize];
        assert_eq!(image["mimeType"], "image/png");
        let view = &j["bufferViews"][image["bufferView"].as_u64().unwrap() as usize];
        assert!(view.get("target").is_none());
        let off = view["byteOffset"].as_u64().unwrap() as usize;
        let len = view["byteLength"].as_u64().unwrap() as usize;
        let img = image::load_from_memory(&glb.bin[off..off + len]).unwrap();
        assert_eq!((img.width(), img.height()), (16, 16));
    }
    assert!(
        j["materials"][1]["pbrMetallicRoughness"]
            .get("baseColorTexture")
            .is_none()
    );

    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("export_gltf_structure.glb");
    ripe::export::write_file(&out, &bytes).unwrap();
    assert_eq!(std::fs::read(&out).unwrap(), bytes);
}

#[test]
fn large_meshes_use_u32_indices() {
    let big = support::uv_sphere(0.05, 300, 250);
    assert!(!big.fits_u16());
    let scene = Scene {
        name: "big".into(),
        nodes: vec![node("big", &big, 0, 0.0)],
        materials: vec![Material::plain("m", [1.0; 4], 0.5)],
        extras: None,
    };
    let glb = read_glb(&to_glb(&scene).unwrap()).unwrap();
    let idx = glb.json["meshes"][0]["primitives"][0]["indices"]
        .as_u64()
        .unwrap() as usize;
    assert_eq!(glb.json["accessors"][idx]["componentType"], 5125);
    let bytes = accessor_bytes(&glb.json, &glb.bin, idx);
    let back: Vec<u32> = bytes
        .chunks_exact(4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    assert_eq!(back, big.indices);
}

#[test]
fn bad_meshes_and_materials_are_errors() {
    let sphere = support::uv_sphere(0.04, 8, 4);
    let one = |mesh: &Mesh, material: usize| {
        to_glb(&Scene {
            name: "s".into(),
            nodes: vec![node("item-3", mesh, material, 0.0)],
            materials: vec![Material::plain("m", [1.0; 4], 0.5)],
            extras: None,
        })
    };
    let mut bad = sphere.clone();
    bad.indices[5] = 10_000;
    let e = one(&bad, 0).unwrap_err().to_string();
    assert!(e.contains("item-3") && e.contains("10000"), "{e}");
    let mut bad = sphere.clone();
    bad.normals[2] = [0.0; 3];
    let e = one(&bad, 0).unwrap_err().to_string();
    assert!(e.contains("normal 2"), "{e}");
    let mut bad = sphere.clone();
    bad.positions[1][0] = f32::NAN;
    assert!(one(&bad, 0).is_err());
    let mut bad = sphere.clone();
    bad.uvs.pop();
    assert!(one(&bad, 0).unwrap_err().to_string().contains("uvs"));
    assert!(one(&Mesh::default(), 0).is_err());
    let e = one(&sphere, 3).unwrap_err().to_string();
    assert!(e.contains("material 3"), "{e}");
    assert!(read_glb(b"glTF\x01\0\0\0").is_err());
    assert!(read_glb(&[0; 40]).is_err());
}

#[test]
fn parts_are_named_index_ranges_in_the_mesh_extras() {
    let species = ripe::presets::builtin("granny_smith").expect("preset");
    let v = ripe::generate(&species, 2, 0.0).expect("generates");
    let lod = &v.lods[0];
    assert!(!lod.parts.is_empty());
    let scene = Scene {
        name: "one".into(),
        nodes: vec![node("apple", lod, 0, 0.0)],
        materials: vec![textured_material("skin")],
        extras: None,
    };
    let glb = read_glb(&to_glb(&scene).expect("exports")).expect("reads");
    let mesh = &glb.json["meshes"][0];
    // One primitive, one material: one draw call for skin and parts.
    assert_eq!(mesh["primitives"].as_array().map(Vec::len), Some(1));
    let extras = &mesh["extras"];
    assert_eq!(
        extras["ripe_skin_index_count"].as_u64(),
        Some(lod.skin_index_count() as u64)
    );
    let parts = extras["ripe_parts"].as_array().expect("ranges");
    assert_eq!(parts.len(), lod.parts.len());
    for (j, r) in parts.iter().zip(&lod.parts) {
        assert_eq!(j["kind"].as_str(), Some(r.kind.name()));
        assert_eq!(j["first_index"].as_u64(), Some(u64::from(r.first_index)));
        assert_eq!(j["index_count"].as_u64(), Some(u64::from(r.index_count)));
    }
}
