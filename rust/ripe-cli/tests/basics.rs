//! `ripe presets`, `validate`, `schema` and `render`, and argument errors: exit codes, messages,
//! files written, no overwrite without --force, no temporaries left.

mod support;

use ripe::export::gltf::{Material, Node, Scene, to_glb};
use ripe::export::png;
use support::*;

#[test]
fn presets_lists_every_builtin() {
    let o = ripe(&["presets"]);
    let (out, _) = text(&o);
    assert!(o.status.success());
    assert_eq!(out.lines().count(), ripe::presets::BUILTIN.len());
    for id in ripe::presets::ids() {
        assert!(
            out.lines().any(|l| l.starts_with(id)),
            "{id} missing from:\n{out}"
        );
    }
}

#[test]
fn validate_accepts_a_builtin_and_lists_every_error() {
    let dir = scratch("validate");
    let good = dir.join("good.json");
    std::fs::write(&good, ripe::presets::BUILTIN[0].1).unwrap();
    let o = ripe(&["validate", good.to_str().unwrap()]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{out}{err}");
    assert!(out.contains("ok") && out.contains(first_preset()), "{out}");

    // Two broken rules: both listed, each with its path and a hint from the schema.
    let mut doc: serde_json::Value = serde_json::from_str(ripe::presets::BUILTIN[0].1).unwrap();
    doc["id"] = "Not An Id".into();
    doc["name"] = "  ".into();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, serde_json::to_string(&doc).unwrap()).unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    let (out, _) = text(&o);
    assert_fails(&o, 1, "2 errors");
    let errors: Vec<&str> = out.lines().filter(|l| l.contains(": error: ")).collect();
    assert_eq!(errors.len(), 2, "{out}");
    assert!(errors[0].contains("id: must be"), "{out}");
    assert!(errors[1].contains("name: must not be empty"), "{out}");
    assert_eq!(
        out.lines()
            .filter(|l| l.trim_start().starts_with("hint: `"))
            .count(),
        2,
        "{out}"
    );

    // A type error names its path; an unknown field gets a spelling hint.
    doc["id"] = "ok_id".into();
    doc["name"] = serde_json::json!(5);
    std::fs::write(&bad, serde_json::to_string(&doc).unwrap()).unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    assert!(
        text(&o).0.contains("error: name: invalid type"),
        "{}",
        text(&o).0
    );
    assert_eq!(o.status.code(), Some(1));
    doc["name"] = "Fine".into();
    doc["colour"] = "red".into();
    std::fs::write(&bad, serde_json::to_string(&doc).unwrap()).unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    let (out, _) = text(&o);
    assert!(
        out.contains("unknown field `colour`") && out.contains("hint:"),
        "{out}"
    );

    std::fs::write(&bad, "{ not json").unwrap();
    assert_eq!(
        ripe(&["validate", bad.to_str().unwrap()]).status.code(),
        Some(1)
    );
    assert_fails(
        &ripe(&["validate", dir.join("missing.json").to_str().unwrap()]),
        1,
        "missing.json",
    );
}

/// An error inside a tagged object (`"kind"`) names the field and gives that field's hint, not
/// the object's: `"branch_v": "half"` in Fuji's base was `ageing.base: invalid type … at line
/// 865 column 3` with the hint of `ageing.base`.
#[test]
fn validate_names_a_field_inside_a_tagged_object() {
    let dir = scratch("validate_tagged");
    let (_, fuji) = ripe::presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "fuji")
        .unwrap();
    let mut doc: serde_json::Value = serde_json::from_str(fuji).unwrap();
    doc["ageing"]["base"]["branch_v"] = "half".into();
    doc["shape"]["parts"][1]["radius_mm"]["min"] = "thin".into();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, serde_json::to_string_pretty(&doc).unwrap()).unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    let (out, _) = text(&o);
    assert_fails(&o, 1, "1 error");
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        format!(
            "{}: error: ageing.base.branch_v: invalid type: string \"half\", expected f32",
            bad.display()
        ),
        "{out}"
    );
    let hint = lines.next().unwrap();
    assert!(
        hint.starts_with("  hint: `ageing.base.branch_v` expects number or null: Body-local `v`"),
        "{out}"
    );

    // The next error, once the first is fixed: inside a part (a tagged enum of newtypes).
    doc["ageing"]["base"]["branch_v"] = 0.5.into();
    std::fs::write(&bad, serde_json::to_string_pretty(&doc).unwrap()).unwrap();
    let o = ripe(&["validate", bad.to_str().unwrap()]);
    let (out, _) = text(&o);
    assert!(
        out.contains(
            "error: shape.parts[1].radius_mm.min: invalid type: string \"thin\", expected f32\n"
        ),
        "{out}"
    );
    assert!(
        out.contains("  hint: `shape.parts[1].radius_mm.min` expects number"),
        "{out}"
    );
}

#[test]
fn schema_is_json_schema_of_species() {
    let o = ripe(&["schema"]);
    assert!(o.status.success());
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(s["title"], "Species");
    assert!(s["properties"]["shape"].is_object());
    let md = ripe(&["schema", "--markdown"]);
    assert!(text(&md).0.starts_with("# Species preset format"));
}

/// A textured UV sphere scene of `n` items, written to `path`.
fn sphere_glb(path: &std::path::Path, n: usize) {
    let mut m = ripe::Mesh::default();
    let (seg, rings) = (24u32, 12u32);
    for j in 0..=rings {
        let th = std::f32::consts::PI * j as f32 / rings as f32;
        for i in 0..=seg {
            let ph = std::f32::consts::TAU * i as f32 / seg as f32;
            let nrm = [
                libm::sinf(th) * libm::cosf(ph),
                -libm::cosf(th),
                -libm::sinf(th) * libm::sinf(ph),
            ];
            m.positions.push(nrm.map(|x| x * 0.04));
            m.normals.push(nrm);
            m.uvs.push([i as f32 / seg as f32, j as f32 / rings as f32]);
        }
    }
    for j in 0..rings {
        for i in 0..seg {
            let a = j * (seg + 1) + i;
            let b = a + seg + 1;
            m.indices.extend_from_slice(&[a, b + 1, a + 1, a, b, b + 1]);
        }
    }
    // Red top half, green bottom half of the texture.
    let px: Vec<u8> = (0..16 * 16)
        .flat_map(|i| {
            if i < 128 {
                [0, 200, 0, 255]
            } else {
                [200, 0, 0, 255]
            }
        })
        .collect();
    let mat = Material {
        name: "m".into(),
        base_color_factor: [1.0; 4],
        base_color_png: Some(png::rgba8(16, 16, &px).unwrap()),
        normal_png: None,
        metallic_roughness_png: None,
        metallic: 0.0,
        roughness: 0.5,
    };
    let nodes = (0..n)
        .map(|k| Node {
            name: format!("ball {k}"),
            mesh: &m,
            material: 0,
            translation: [k as f32 * 0.1, 0.0, 0.0],
            rotation: [0.0, 0.0, 0.0, 1.0],
            extras: None,
        })
        .collect();
    let bytes = to_glb(&Scene {
        name: "t".into(),
        nodes,
        materials: vec![mat],
        extras: None,
    })
    .unwrap();
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn render_draws_a_contact_sheet_and_never_overwrites() {
    let dir = scratch("render");
    let glb = dir.join("balls.glb");
    sphere_glb(&glb, 3);
    let out = dir.join("sheet.png");
    let o = ripe(&[
        "render",
        glb.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--cell",
        "64",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.width(), 2 * 64, "two columns for three items");
    assert!(img.height() > 2 * 64);
    // The centre of the first cell shows the ball: textured (red or green), not background.
    let c = img.get_pixel(32, 32).0;
    assert!(
        c[0].abs_diff(c[1]) > 40 && c[2] < 60,
        "textured centre: {c:?}"
    );
    let before = std::fs::read(&out).unwrap();

    // No overwrite without --force; the file is untouched.
    let o = ripe(&[
        "render",
        glb.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--cell",
        "32",
    ]);
    assert_fails(&o, 1, "already exists (use --force");
    assert_eq!(std::fs::read(&out).unwrap(), before);
    let o = ripe(&[
        "render",
        dir.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--cell",
        "32",
        "--force",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_eq!(
        image::open(&out).unwrap().width(),
        64,
        "folder input, --force rewrote it"
    );
    assert_no_temporaries(&dir);

    // Bad inputs: one line each.
    let junk = dir.join("junk.glb");
    std::fs::write(&junk, b"not a glb at all").unwrap();
    assert_fails(
        &ripe(&[
            "render",
            junk.to_str().unwrap(),
            "--out",
            dir.join("x.png").to_str().unwrap(),
        ]),
        1,
        "junk.glb",
    );
    let empty = scratch("render-empty");
    assert_fails(
        &ripe(&[
            "render",
            empty.to_str().unwrap(),
            "--out",
            dir.join("y.png").to_str().unwrap(),
        ]),
        1,
        "no meshes",
    );
    let nowhere = dir.join("no-such-folder").join("z.png");
    assert_fails(
        &ripe(&[
            "render",
            glb.to_str().unwrap(),
            "--out",
            nowhere.to_str().unwrap(),
        ]),
        1,
        "does not exist",
    );
    assert!(!dir.join("x.png").exists() && !dir.join("y.png").exists());
}

#[test]
fn argument_errors_are_one_line() {
    assert_fails(
        &ripe(&["generate", "no_such_fruit", "--out", "/tmp/ripe-never"]),
        1,
        "unknown preset `no_such_fruit`",
    );
    assert_fails(
        &ripe(&[
            "generate",
            "x",
            "--deformity",
            "1.5",
            "--out",
            "/tmp/ripe-never",
        ]),
        2,
        "must be in [0, 1]",
    );
    assert_fails(
        &ripe(&["generate", "x", "--size", "5", "--out", "/tmp/ripe-never"]),
        2,
        "--size",
    );
    assert_fails(&ripe(&["frobnicate"]), 2, "frobnicate");
    assert!(!std::path::Path::new("/tmp/ripe-never").exists());
    assert!(ripe(&["--version"]).status.success());
}
