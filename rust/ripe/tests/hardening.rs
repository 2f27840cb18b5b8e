//! Issue 15's findings in the core: bounded error reports, a bounded emission rate, a byte
//! order mark. Each test failed on the code the issue was filed against.

use ripe::stages::ageing::spec::MAX_SPONTANEOUS_PER_DAY;
use ripe::stages::validate::{MAX_ERRORS, MAX_TEXT_BYTES};
use ripe::{Error, Species, presets};

fn first() -> serde_json::Value {
    serde_json::from_str(presets::BUILTIN[0].1).unwrap()
}

fn errors_of(v: &serde_json::Value) -> Vec<ripe::SpecError> {
    match Species::from_json(&v.to_string()) {
        Err(Error::Invalid(e)) => e,
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn a_million_entry_array_gives_one_error() {
    let mut v = first();
    v["shape"]["mesh"]["lod_triangles"] = (0..1_000_000).map(|_| 9).collect();
    let e = errors_of(&v);
    assert_eq!(e.len(), 1, "{:?}", &e[..e.len().min(3)]);
    assert_eq!(e[0].path, "shape.mesh.lod_triangles");
    assert!(e[0].message.contains("1000000"), "{}", e[0].message);
}

#[test]
fn errors_are_capped_and_the_rest_counted() {
    // 200 nodes × 3 broken coordinates each: 600 errors found, MAX_ERRORS listed, one summary.
    let mut v = first();
    let node = serde_json::json!({ "parent": 0, "position": [100.0, 100.0, 100.0] });
    let nodes = v["shape"]["nodes"].as_array_mut().unwrap();
    let template = nodes.last().unwrap().clone();
    for _ in 0..200 {
        let mut n = template.clone();
        n["parent"] = node["parent"].clone();
        n["position"] = node["position"].clone();
        nodes.push(n);
    }
    let e = errors_of(&v);
    assert_eq!(e.len(), MAX_ERRORS + 1);
    let last = &e[MAX_ERRORS];
    assert!(
        last.path.is_empty() && last.message.contains("more errors"),
        "{last}"
    );
    let text = Error::Invalid(e).to_string();
    assert!(
        text.len() < MAX_ERRORS * 2 * MAX_TEXT_BYTES,
        "{}",
        text.len()
    );
}

#[test]
fn echoed_input_is_cut() {
    let name = "n".repeat(1 << 20);
    let e = presets::builtin(&name).unwrap_err().to_string();
    assert!(e.len() < 2 * MAX_TEXT_BYTES + 400, "{} bytes", e.len());
    assert!(e.contains("more bytes"), "{e}");
    // An unknown variant echoed by the JSON parser.
    let mut v = first();
    v["shape"]["mesh"]["smoothing"] = "s".repeat(1 << 20).into();
    let e = Species::from_json(&v.to_string()).unwrap_err().to_string();
    assert!(e.len() < 2 * MAX_TEXT_BYTES + 100, "{} bytes", e.len());
}

#[test]
fn spontaneous_emission_is_bounded() {
    let mut v = first();
    let ps = v["ageing"]["psystems"].as_array_mut().unwrap();
    assert!(!ps.is_empty(), "the first preset has p-systems");
    ps[0]["emission"]["spontaneous_per_day"] = 4_294_967_295.0f64.into();
    let e = errors_of(&v);
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].path, "ageing.psystems[0].emission.spontaneous_per_day");
    assert!(e[0].message.contains("10000"), "{}", e[0].message);
    v["ageing"]["psystems"][0]["emission"]["spontaneous_per_day"] = MAX_SPONTANEOUS_PER_DAY.into();
    Species::from_json(&v.to_string()).expect("the bound itself is allowed");
}

#[test]
fn a_byte_order_mark_is_not_part_of_the_document() {
    let text = format!("\u{feff}{}", presets::BUILTIN[0].1);
    let s = Species::from_json(&text).expect("a BOM is accepted");
    assert_eq!(s, presets::builtin(presets::BUILTIN[0].0).unwrap());
    // Only one, and only at the start.
    assert!(Species::from_json(&format!("\u{feff}{text}")).is_err());
}
