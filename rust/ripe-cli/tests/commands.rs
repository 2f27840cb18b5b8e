//! `ripe generate`, `age` and `market` end to end on small inputs: files and manifests written,
//! the same bytes on 1 and 2 threads, OBJ read back by tobj, glb structure, no overwrite without
//! --force, no temporaries left, clear errors.

mod support;

use std::path::Path;

use support::*;

fn read_all(dir: &Path) -> Vec<(String, Vec<u8>)> {
    files(dir)
        .into_iter()
        .map(|f| {
            let b = std::fs::read(dir.join(&f)).unwrap();
            (f, b)
        })
        .collect()
}

/// The manifest's two sizes say what they are: `shape.extent_mm` (CSV `extent_mm`) is the
/// largest side of LOD 0's bounding box, `grade.size_mm` (CSV `grade_size_mm`) the grading size,
/// for a banana its length along the skin's centre line (`size_measure` "length"), which a
/// bounding box does not give (the finger is curved, and the box holds the stalk too).
#[test]
fn generate_manifest_names_the_extent_and_the_grading_size() {
    let d = scratch("gen-sizes");
    let o = ripe(&[
        "generate",
        "banana",
        "--seed",
        "3",
        "--size",
        "16",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    let species = ripe::presets::builtin("banana").unwrap();
    let lod = &ripe::generate(&species, 3, 0.0).unwrap().lods[0];
    let s = lod.bounds().size();
    let extent = s[0].max(s[1]).max(s[2]) * 1e3;
    let along = ripe::grading::size_mm(lod, "length").expect("a known measure");
    let item = &m["items"][0];
    assert!(item["shape"].get("size_mm").is_none(), "{}", item["shape"]);
    assert_eq!(item["shape"]["extent_mm"].as_f64().unwrap() as f32, extent);
    assert_eq!(item["grade"]["size_mm"].as_f64().unwrap() as f32, along);
    assert_eq!(item["grade"]["size_measure"], "length");
    // They differ for a long species (seed 3: 224.7 mm of box, the stalk included, and 203.8 mm
    // of skin along its curve): two names, two meanings.
    assert!(
        (along - extent).abs() > 5.0,
        "along its curve {along} mm, its box {extent} mm"
    );
    let csv = String::from_utf8(std::fs::read(d.join("manifest.csv")).unwrap()).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name);
    assert_eq!(col("size_mm"), None, "{header:?}");
    assert_eq!(
        row[col("extent_mm").unwrap()].parse::<f32>().unwrap(),
        extent
    );
    assert_eq!(
        row[col("grade_size_mm").unwrap()].parse::<f32>().unwrap(),
        along
    );
}

#[test]
fn generate_glb_is_the_same_on_any_thread_count() {
    let preset = first_preset();
    let (d1, d2) = (scratch("gen-t1"), scratch("gen-t2"));
    for (d, t) in [(&d1, "1"), (&d2, "2")] {
        let o = ripe(&[
            "generate",
            preset,
            "--seed",
            "5",
            "--count",
            "3",
            "--deformity",
            "0.5",
            "--size",
            "32",
            "--threads",
            t,
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{:?}", text(&o));
    }
    let (a, b) = (read_all(&d1), read_all(&d2));
    // A progress bar on stderr for a batch (forced on, as stderr is not a terminal here).
    let d3 = scratch("gen-progress");
    let o = ripe_env(
        &[
            "generate",
            preset,
            "--count",
            "2",
            "--size",
            "16",
            "--out",
            d3.to_str().unwrap(),
        ],
        "RIPE_PROGRESS",
        "1",
    );
    let (_, err) = text(&o);
    assert!(
        o.status.success() && err.contains("2/2") && err.contains("[####"),
        "{err}"
    );
    let names: Vec<String> = a.iter().map(|(n, _)| n.clone()).collect();
    let mut want: Vec<String> = (5..8).map(|s| format!("{preset}_s{s}.glb")).collect();
    want.extend(["manifest.csv".to_string(), "manifest.json".to_string()]);
    want.sort();
    assert_eq!(names, want);
    assert!(a == b, "--threads 1 and 2 differ");

    // The manifest describes each variant; the CSV has a row per variant.
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d1.join("manifest.json")).unwrap()).unwrap();
    let species = ripe::presets::builtin(preset).unwrap();
    assert_eq!(m["preset_hash"], species.content_hash());
    assert_eq!(m["items"].as_array().unwrap().len(), 3);
    assert_eq!(m["items"][1]["seed"], 6);
    assert_eq!(m["items"][1]["deformity"], 0.5);
    assert!(m["items"][0]["triangles"].as_u64().unwrap() > 100);
    let csv = String::from_utf8(std::fs::read(d1.join("manifest.csv")).unwrap()).unwrap();
    assert_eq!(csv.lines().count(), 4);
    assert!(csv.lines().nth(3).unwrap().starts_with(&format!(
        "{preset}_s7.glb,{preset},{}",
        species.content_hash()
    )));
    // Every item is graded at the day its textures show (the start of its ageing), as the
    // library grades it, in the JSON and in the CSV's columns.
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let standard = ripe::grading::standard_for(&species, None).unwrap();
    for (k, seed) in (5u64..8).enumerate() {
        let g = &m["items"][k]["grade"];
        let v = ripe::generate(&species, seed, 0.5).unwrap();
        let bake = ripe::Bake::new(&species, seed, 32).unwrap();
        let want = ripe::grading::grade(&species, &v, &bake, &standard, &[bake.start_time()])
            .unwrap()
            .remove(0);
        assert_eq!(g["standard"], standard.id.as_str(), "{g}");
        assert_eq!(g["day"].as_f64().unwrap() as f32, bake.start_time(), "{g}");
        assert_eq!(g["class"], want.class.name(), "{g}");
        assert_eq!(g["shape_class"], want.shape_class.name(), "{g}");
        assert_eq!(g["defects"].as_array().unwrap().len(), want.defects.len());
        assert!((g["size_mm"].as_f64().unwrap() as f32 - want.size_mm).abs() < 1e-3);
        let row: Vec<&str> = csv.lines().nth(k + 1).unwrap().split(',').collect();
        assert_eq!(row.len(), header.len(), "{row:?}");
        assert_eq!(row[col("class")], want.class.name());
        assert_eq!(row[col("standard")], standard.id.as_str());
        assert_eq!(
            row[col("defect_cm2")].parse::<f64>().unwrap(),
            g["defect_cm2"]
        );
    }

    // glb structure: one node, textured material with albedo and normal map, triangles as listed.
    let j = glb_json(&d1.join(format!("{preset}_s5.glb")));
    assert_eq!(j["nodes"].as_array().unwrap().len(), 1);
    assert_eq!(j["nodes"][0]["extras"]["seed"], 5);
    assert!(j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].is_object());
    assert!(j["materials"][0]["normalTexture"].is_object());
    let pbr = &j["materials"][0]["pbrMetallicRoughness"];
    assert!(pbr["metallicRoughnessTexture"].is_object());
    assert_eq!(
        (
            pbr["metallicFactor"].as_f64(),
            pbr["roughnessFactor"].as_f64()
        ),
        (Some(0.0), Some(1.0))
    );
    assert_eq!(j["images"].as_array().unwrap().len(), 3);
    // The exported textures at day 0: an opaque albedo, a normal map that is not flat (the
    // skin's relief), roughness in green that varies over the skin and metalness 0 in blue.
    let glb =
        ripe::export::gltf::read_glb(&std::fs::read(d1.join(format!("{preset}_s5.glb"))).unwrap())
            .unwrap();
    let image = |tex: &serde_json::Value| {
        let src = j["textures"][tex["index"].as_u64().unwrap() as usize]["source"]
            .as_u64()
            .unwrap() as usize;
        let view = &j["bufferViews"][j["images"][src]["bufferView"].as_u64().unwrap() as usize];
        let at = view["byteOffset"].as_u64().unwrap() as usize;
        let len = view["byteLength"].as_u64().unwrap() as usize;
        image::load_from_memory(&glb.bin[at..at + len])
            .unwrap()
            .to_rgba8()
    };
    let albedo = image(&pbr["baseColorTexture"]);
    assert!(albedo.pixels().all(|p| p[3] == 255));
    let normal = image(&j["materials"][0]["normalTexture"]);
    let tilted = normal
        .pixels()
        .filter(|p| p[0] != 128 || p[1] != 128)
        .count();
    assert!(
        tilted * 10 >= normal.pixels().count(),
        "day-0 normal map nearly flat: {tilted} texels tilted"
    );
    let mr = image(&pbr["metallicRoughnessTexture"]);
    assert!(mr.pixels().all(|p| p[2] == 0));
    let (lo, hi) = mr
        .pixels()
        .fold((255u8, 0u8), |(a, b), p| (a.min(p[1]), b.max(p[1])));
    assert!(hi > lo + 20, "roughness {lo}..{hi} is one value");
    let idx = j["meshes"][0]["primitives"][0]["indices"].as_u64().unwrap() as usize;
    assert_eq!(
        j["accessors"][idx]["count"].as_u64().unwrap(),
        3 * m["items"][0]["triangles"].as_u64().unwrap()
    );
    assert!(j["meshes"][0]["primitives"][0]["attributes"]["TANGENT"].is_u64());

    // Existing files are never overwritten without --force.
    let before = std::fs::read(d1.join("manifest.json")).unwrap();
    let o = ripe(&[
        "generate",
        preset,
        "--seed",
        "5",
        "--count",
        "1",
        "--out",
        d1.to_str().unwrap(),
    ]);
    assert_fails(&o, 1, "already exists (use --force");
    assert_eq!(std::fs::read(d1.join("manifest.json")).unwrap(), before);
    let o = ripe(&[
        "generate",
        preset,
        "--seed",
        "5",
        "--count",
        "1",
        "--size",
        "16",
        "--force",
        "--out",
        d1.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_ne!(std::fs::read(d1.join("manifest.json")).unwrap(), before);
    assert_no_temporaries(&d1);
    assert_no_temporaries(&d2);
}

#[test]
fn generate_batches_past_one_chunk_keep_their_order() {
    // 66 variants: more than one round of 64; every file and manifest row in seed order.
    let preset = first_preset();
    let d = scratch("gen-chunks");
    let o = ripe(&[
        "generate",
        preset,
        "--seed",
        "10",
        "--count",
        "66",
        "--size",
        "16",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_eq!(files(&d).len(), 66 + 2);
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    for (k, item) in m["items"].as_array().unwrap().iter().enumerate() {
        let seed = 10 + k as u64;
        assert_eq!(item["seed"], seed);
        assert_eq!(item["files"][0], format!("{preset}_s{seed}.glb"));
        let j = glb_json(&d.join(format!("{preset}_s{seed}.glb")));
        assert_eq!(j["nodes"][0]["extras"]["seed"], seed);
    }
}

#[test]
fn generate_obj_reads_back_with_tobj() {
    let preset = first_preset();
    let d = scratch("gen-obj");
    let o = ripe(&[
        "generate",
        preset,
        "--seed",
        "2",
        "--count",
        "1",
        "--format",
        "obj",
        "--size",
        "32",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let stem = format!("{preset}_s2");
    for ext in [".obj", ".mtl", "_albedo.png", "_normal.png"] {
        assert!(d.join(format!("{stem}{ext}")).is_file(), "{ext}");
    }
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    let (models, mats) =
        tobj::load_obj(d.join(format!("{stem}.obj")), &tobj::GPU_LOAD_OPTIONS).unwrap();
    let mesh = &models[0].mesh;
    assert_eq!(
        mesh.indices.len() as u64 / 3,
        m["items"][0]["triangles"].as_u64().unwrap()
    );
    assert_eq!(
        mesh.positions.len() as u64 / 3,
        m["items"][0]["vertices"].as_u64().unwrap()
    );
    assert_eq!(mesh.texcoords.len(), mesh.positions.len() / 3 * 2);
    let mats = mats.unwrap();
    assert_eq!(
        mats[0].diffuse_texture.as_deref(),
        Some(format!("{stem}_albedo.png").as_str())
    );
    let albedo = image::open(d.join(format!("{stem}_albedo.png"))).unwrap();
    assert_eq!((albedo.width(), albedo.height()), (32, 32));
}

#[test]
fn generate_errors() {
    let preset = first_preset();
    let d = scratch("gen-err");
    let out = d.to_str().unwrap();
    let e = assert_fails(
        &ripe(&["generate", "durian", "--out", out]),
        1,
        "unknown preset `durian`",
    );
    assert!(e.contains(preset), "lists the known presets: {e}");
    assert_fails(
        &ripe(&["generate", preset, "--count", "0", "--out", out]),
        1,
        "--count",
    );
    assert_fails(
        &ripe(&[
            "generate", preset, "--lod", "99", "--size", "16", "--out", out,
        ]),
        1,
        "--lod 99",
    );
    assert_fails(
        &ripe(&[
            "generate",
            preset,
            "--seed",
            "18446744073709551615",
            "--count",
            "2",
            "--out",
            out,
        ]),
        1,
        "--seed",
    );
    let file = d.join("a-file");
    std::fs::write(&file, b"x").unwrap();
    assert_fails(
        &ripe(&["generate", preset, "--out", file.to_str().unwrap()]),
        1,
        "must be a folder",
    );
    // An output folder that cannot be made.
    assert_fails(
        &ripe(&["generate", preset, "--out", "/proc/ripe-cannot-write"]),
        1,
        "cannot create the output folder",
    );
    assert_eq!(
        files(&d),
        vec!["a-file".to_string()],
        "nothing written on errors"
    );
}

/// The library's bake of item `seed` whose LOD 0 mesh is `mesh`, on its own skin at `size`.
fn item_bake(species: &ripe::Species, seed: u64, mesh: &ripe::Mesh, size: u32) -> ripe::Bake {
    let metric = ripe::stages::shape::surface_metric(species, size).unwrap();
    let prepared =
        ripe::PreparedAgeing::new(&species.ageing, &metric, &ripe::Limits::default()).unwrap();
    let item = prepared.item_skin(mesh).unwrap();
    ripe::Bake::from_prepared_for_item(&prepared, seed, &item).unwrap()
}

#[test]
fn age_shows_the_item_generate_makes_at_its_deformity() {
    // Fuji s18 at deformity 1 has a growth (the golden's item ageing row): `ripe age` ages that
    // item, branch and all, on its own skin, as `generate`, `market` and the Unity spawner do;
    // before, it aged the species' texture and showed the standard shape whatever was asked.
    let species = ripe::presets::builtin("fuji").unwrap();
    let v = ripe::generate(&species, 18, 1.0).unwrap();
    let d = scratch("age-deformity");
    let o = ripe(&[
        "age",
        "fuji",
        "--seed",
        "18",
        "--deformity",
        "1",
        "--days",
        "0:12:12",
        "--size",
        "32",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["deformity"], 1.0);
    let bake = item_bake(&species, 18, &v.lods[0], 32);
    let species_bake = ripe::Bake::new(&species, 18, 32).unwrap();
    let albedo_at = |b: &ripe::Bake, day: f32| {
        let (mut albedo, mut height) = (vec![0u8; 32 * 32 * 4], vec![0u16; 32 * 32]);
        b.composite(day, &mut albedo, &mut height).unwrap();
        ripe::export::png::opaque_albedo(&albedo)
    };
    for day in [0.0f32, 12.0] {
        let png = image::open(d.join(format!("albedo_day{day:06.2}.png")))
            .unwrap()
            .to_rgba8();
        assert!(
            png.as_raw() == &albedo_at(&bake, day),
            "day {day}: the item's own ageing"
        );
        assert!(
            png.as_raw() != &albedo_at(&species_bake, day),
            "day {day}: not the species' ageing"
        );
    }
    assert_fails(
        &ripe(&[
            "age",
            "fuji",
            "--deformity",
            "1.5",
            "--out",
            d.to_str().unwrap(),
        ]),
        2,
        "must be in [0, 1]",
    );
}

#[test]
fn age_writes_days_heights_and_a_strip() {
    let preset = first_preset();
    let d = scratch("age");
    let o = ripe(&[
        "age",
        preset,
        "--seed",
        "3",
        "--days",
        "0:2:1",
        "--size",
        "32",
        "--out",
        d.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let f = files(&d);
    for day in ["000.00", "001.00", "002.00"] {
        assert!(f.contains(&format!("albedo_day{day}.png")), "{f:?}");
        assert!(f.contains(&format!("height_day{day}.png")), "{f:?}");
    }
    let h = image::open(d.join("height_day001.00.png")).unwrap();
    assert_eq!(h.color(), image::ColorType::L16, "16-bit height");
    let a = image::open(d.join("albedo_day002.00.png")).unwrap();
    assert_eq!((a.width(), a.height()), (32, 32));
    let strip = image::open(d.join("strip.png")).unwrap();
    assert!(
        strip.width() >= 3 * 32 && strip.width() > strip.height(),
        "one row per day"
    );
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(m["frames"].as_array().unwrap().len(), 3);
    assert_no_temporaries(&d);

    // Each day is graded as the library grades the item (standard shape) with its bake, the
    // item's own (its spots on its own skin), as `generate` ages it.
    let d2 = scratch("age-grade");
    let o = ripe(&[
        "age",
        "banana",
        "--seed",
        "3",
        "--days",
        "0:10:5",
        "--size",
        "32",
        "--out",
        d2.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d2.join("manifest.json")).unwrap()).unwrap();
    let species = ripe::presets::builtin("banana").unwrap();
    let standard = ripe::grading::standard_for(&species, None).unwrap();
    let v = ripe::generate(&species, 3, 0.0).unwrap();
    let bake = item_bake(&species, 3, &v.lods[0], 32);
    let frames = m["frames"].as_array().unwrap();
    let days: Vec<f32> = frames
        .iter()
        .map(|f| f["day"].as_f64().unwrap() as f32)
        .collect();
    let want = ripe::grading::grade(&species, &v, &bake, &standard, &days).unwrap();
    for (f, w) in frames.iter().zip(&want) {
        let g = &f["grade"];
        assert_eq!(g["class"], w.class.name(), "{f}");
        assert_eq!(
            g["defects"].as_array().unwrap().len(),
            w.defects.len(),
            "{f}"
        );
    }
    assert_eq!(frames[0]["grade"]["class"], "Extra");
    assert_eq!(
        frames[2]["grade"]["class"], "out of grade",
        "decay by day 10"
    );

    assert_fails(
        &ripe(&[
            "age",
            preset,
            "--days",
            "0:2:1",
            "--size",
            "32",
            "--out",
            d.to_str().unwrap(),
        ]),
        1,
        "already exists",
    );
    assert_fails(
        &ripe(&[
            "age",
            preset,
            "--days",
            "0:10000:1000",
            "--out",
            d.to_str().unwrap(),
        ]),
        1,
        "stops ageing",
    );
    for bad in ["2:0:1", "0:2:0", "0:x:1", "0:2"] {
        assert_fails(
            &ripe(&["age", preset, "--days", bad, "--out", d.to_str().unwrap()]),
            1,
            "--days",
        );
    }
}

#[test]
fn market_small_end_to_end() {
    let d = scratch("market");
    let o = ripe(&["market", "--small", "--out", d.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert_eq!(
        files(&d),
        [
            "manifest.csv",
            "manifest.json",
            "market.glb",
            "preview.png",
            "shelf.png"
        ]
    );
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("manifest.json")).unwrap()).unwrap();
    let items = m["items"].as_array().unwrap();
    let species = m["species"].as_array().unwrap().len();
    assert!(species >= 1);
    assert_eq!(
        items.len(),
        species * 6,
        "standard and misshapen at three ages"
    );
    assert!(
        items.iter().any(|i| i["deformity"] == 0.0)
            && items.iter().any(|i| i["deformity"].as_f64().unwrap() > 0.5)
    );
    let days: std::collections::BTreeSet<String> =
        items.iter().map(|i| i["day"].to_string()).collect();
    assert!(days.len() >= 2, "several ages: {days:?}");
    // The CSV carries each item's grade at its day, as the JSON does.
    let csv = String::from_utf8(std::fs::read(d.join("manifest.csv")).unwrap()).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let class = header.iter().position(|h| *h == "class").unwrap();
    let day = header.iter().position(|h| *h == "grade_day").unwrap();
    assert_eq!(csv.lines().count(), items.len() + 1);
    for (row, i) in csv.lines().skip(1).zip(items) {
        let row: Vec<&str> = row.split(',').collect();
        assert_eq!(row.len(), header.len(), "{row:?}");
        let g = &i["grade"];
        if g.is_null() {
            assert_eq!(row[class], "", "{row:?}");
        } else {
            assert_eq!(row[class], g["class"].as_str().unwrap(), "{row:?}");
            assert_eq!(row[day].parse::<f64>().unwrap(), i["day"].as_f64().unwrap());
        }
    }
    // Every item records its rest pose and, where a standard grades its species, its grade.
    for i in items {
        let q: Vec<f64> = i["rotation_xyzw"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(
            (q.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-4,
            "{i}"
        );
        let g = &i["grade"];
        assert!(
            g.is_null()
                || ["Extra", "I", "II", "out of grade"].contains(&g["class"].as_str().unwrap()),
            "{i}"
        );
        if !g.is_null() {
            assert!(
                g["defect_cm2"].as_f64().unwrap() >= 0.0 && g["size_mm"].as_f64().unwrap() > 10.0,
                "{i}"
            );
        }
    }

    let j = glb_json(&d.join("market.glb"));
    let nodes = j["nodes"].as_array().unwrap();
    let fixtures = nodes
        .iter()
        .filter(|n| n["extras"]["fixture"] == true)
        .count();
    assert_eq!(nodes.len() - fixtures, items.len(), "one node per item");
    assert!(
        fixtures >= species + 2,
        "a board per species and uprights: {fixtures}"
    );
    assert_eq!(
        j["scenes"][0]["nodes"].as_array().unwrap().len(),
        nodes.len()
    );
    // Items rest on their board: translations differ, every item textured.
    let xs: std::collections::BTreeSet<String> =
        nodes.iter().map(|n| n["translation"].to_string()).collect();
    assert_eq!(xs.len(), nodes.len());
    let glb = ripe::export::gltf::read_glb(&std::fs::read(d.join("market.glb")).unwrap()).unwrap();
    assert_items_clear_each_other_and_the_uprights(&glb);
    // Every item has its own textured material (identical images are stored once).
    let mats = j["materials"].as_array().unwrap();
    assert_eq!(mats.len(), items.len() + 1, "one per item and the shelf's");
    let textured = mats
        .iter()
        .filter(|m| m["pbrMetallicRoughness"]["baseColorTexture"].is_object());
    assert_eq!(textured.count(), items.len());
    let preview = image::open(d.join("preview.png")).unwrap();
    assert!(preview.width() >= 6 * 96);
    assert_no_temporaries(&d);
    assert_fails(
        &ripe(&["market", "--small", "--out", d.to_str().unwrap()]),
        1,
        "already exists",
    );
    // The same bytes on one thread.
    let d1 = scratch("market-t1");
    let o = ripe(&[
        "market",
        "--small",
        "--threads",
        "1",
        "--out",
        d1.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    assert!(
        read_all(&d) == read_all(&d1),
        "market differs between thread counts"
    );
}

/// The x interval an item node covers on its board (its mesh's vertices turned by the node's
/// rotation, which is the rest pose and a yaw, and moved by its translation), and the height of
/// its lowest point.
fn x_extent(glb: &ripe::export::gltf::Glb, node: &serde_json::Value) -> (f64, f64, f64) {
    let j = &glb.json;
    let mesh = node["mesh"].as_u64().unwrap() as usize;
    let acc = &j["accessors"][j["meshes"][mesh]["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .unwrap() as usize];
    let view = &j["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
    let start = view["byteOffset"].as_u64().unwrap_or(0) as usize
        + acc["byteOffset"].as_u64().unwrap_or(0) as usize;
    let stride = view["byteStride"].as_u64().unwrap_or(12) as usize;
    let count = acc["count"].as_u64().unwrap() as usize;
    let f = |v: &serde_json::Value, k: usize| v[k].as_f64().unwrap();
    // glTF omits an identity rotation and a zero translation.
    let identity = serde_json::json!([0.0, 0.0, 0.0, 1.0]);
    let q = node.get("rotation").unwrap_or(&identity);
    let (x, y, z, w) = (f(q, 0), f(q, 1), f(q, 2), f(q, 3));
    let zero = serde_json::json!([0.0, 0.0, 0.0]);
    let t = node.get("translation").unwrap_or(&zero);
    let (mut lo, mut hi, mut bottom) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..count {
        let at = start + i * stride;
        let c = |k: usize| {
            let b = &glb.bin[at + 4 * k..at + 4 * k + 4];
            f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        };
        let p = [c(0), c(1), c(2)];
        // q · p · q⁻¹
        let tv = [
            2.0 * (y * p[2] - z * p[1]),
            2.0 * (z * p[0] - x * p[2]),
            2.0 * (x * p[1] - y * p[0]),
        ];
        let rx = p[0] + w * tv[0] + (y * tv[2] - z * tv[1]) + f(t, 0);
        let ry = p[1] + w * tv[1] + (z * tv[0] - x * tv[2]) + f(t, 1);
        lo = lo.min(rx);
        hi = hi.max(rx);
        bottom = bottom.min(ry);
    }
    (lo, hi, bottom)
}

/// On every board the items' turned boxes do not overlap, and stay between the bay's uprights.
fn assert_items_clear_each_other_and_the_uprights(glb: &ripe::export::gltf::Glb) {
    let nodes = glb.json["nodes"].as_array().unwrap();
    let uprights: Vec<(f64, f64, f64)> = nodes
        .iter()
        .filter(|n| {
            n["name"]
                .as_str()
                .unwrap_or("")
                .starts_with("shelf upright")
        })
        .map(|n| x_extent(glb, n))
        .collect();
    assert!(uprights.len() >= 2);
    let mut boards: std::collections::BTreeMap<i64, Vec<(f64, f64, f64)>> = Default::default();
    for n in nodes.iter().filter(|n| n["extras"]["fixture"] != true) {
        // Items of one board rest on it: their bottoms share its height (to the millimetre).
        let e = x_extent(glb, n);
        boards
            .entry((e.2 * 1000.0).round() as i64)
            .or_default()
            .push(e);
    }
    let board_nodes = nodes
        .iter()
        .filter(|n| n["name"].as_str().unwrap_or("").starts_with("shelf board"))
        .count();
    assert_eq!(boards.len(), board_nodes, "every item rests on a board");
    for (_, mut row) in boards {
        row.sort_by(|a, b| a.0.total_cmp(&b.0));
        for w in row.windows(2) {
            assert!(w[0].1 <= w[1].0 + 1e-6, "items overlap on a board: {w:?}");
        }
        for item in &row {
            for u in &uprights {
                assert!(
                    item.1 <= u.0 + 1e-6 || item.0 >= u.1 - 1e-6,
                    "item {item:?} reaches into upright {u:?}"
                );
            }
        }
    }
}
