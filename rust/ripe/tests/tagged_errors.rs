//! Errors inside the preset format's internally tagged enums (`"kind"` naming the variant:
//! `BaseTexture`, `Field`, `SurfaceField`, `PartSpec`) name the JSON path of the offending value,
//! not the enum's own path (serde buffers a tagged object and read the variant out of sight of
//! the path tracker: `"branch_v": "half"` was reported at `ageing.base`).

use ripe::{Error, Species, presets};
use serde_json::{Value, json};

fn fuji() -> Value {
    let (_, text) = presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "fuji")
        .expect("fuji is built in");
    serde_json::from_str(text).expect("preset is JSON")
}

fn at<'a>(doc: &'a mut Value, pointer: &str) -> &'a mut serde_json::Map<String, Value> {
    doc.pointer_mut(pointer)
        .and_then(Value::as_object_mut)
        .unwrap_or_else(|| panic!("{pointer} is an object"))
}

/// The parse error of `doc` as `(path, message)`.
fn parse_error(doc: &Value) -> (String, String) {
    match Species::from_json(&doc.to_string()) {
        Err(Error::Json { path, message }) => (path, message),
        other => panic!("expected a parse error, got {other:?}"),
    }
}

/// Applies `edit` to Fuji and checks the parse error's exact path and that its message holds
/// `words` (and no parser position, which would be the end of the enum's object).
fn expect(edit: impl FnOnce(&mut Value), path: &str, words: &str) {
    let mut doc = fuji();
    edit(&mut doc);
    let (p, m) = parse_error(&doc);
    assert_eq!(p, path, "{m}");
    assert!(m.contains(words), "{path}: {m:?} lacks {words:?}");
    assert!(!m.contains(" at line "), "{path}: {m:?}");
    assert!(!m.contains('\u{1}'), "{path}: {m:?}");
}

#[test]
fn fuji_parses_and_round_trips() {
    // The twin enums read every variant the presets use, and what serde writes reads back.
    for id in presets::ids() {
        let s = presets::builtin(id).unwrap_or_else(|e| panic!("{id}: {e}"));
        let again = Species::from_json(&s.to_canonical_json()).expect("canonical JSON parses");
        assert_eq!(again, s, "{id}");
    }
}

#[test]
fn base_texture_errors_name_the_field() {
    // The case of the review: a wrong type one level inside.
    expect(
        |d| {
            at(d, "/ageing/base").insert("branch_v".into(), "half".into());
        },
        "ageing.base.branch_v",
        "invalid type: string \"half\", expected f32",
    );
    // Two levels inside (through a plain struct).
    expect(
        |d| *d.pointer_mut("/ageing/base/gradient/1/at").unwrap() = json!([0.5]),
        "ageing.base.gradient[1].at",
        "invalid type: sequence, expected f32",
    );
    expect(
        |d| *d.pointer_mut("/ageing/base/parts/calyx/fibres").unwrap() = json!("many"),
        "ageing.base.parts.calyx.fibres",
        "invalid type",
    );
    expect(
        |d| {
            at(d, "/ageing/base").insert("roughnes".into(), json!(0.4));
        },
        "ageing.base.roughnes",
        "unknown field `roughnes`",
    );
    expect(
        |d| {
            at(d, "/ageing/base/parts/calyx").insert("colour".into(), json!(1));
        },
        "ageing.base.parts.calyx.colour",
        "unknown field `colour`",
    );
    // A missing field is reported at the object lacking it, as everywhere in the format.
    expect(
        |d| *d.pointer_mut("/ageing/base").unwrap() = json!({"kind": "png"}),
        "ageing.base",
        "missing field `png_base64`",
    );
    expect(
        |d| {
            at(d, "/ageing/base/parts/calyx").remove("gradient");
        },
        "ageing.base.parts.calyx",
        "missing field `gradient`",
    );
    // The tag itself: an unknown, a mistyped, a missing and a repeated kind.
    expect(
        |d| *d.pointer_mut("/ageing/base/kind").unwrap() = json!("painted"),
        "ageing.base.kind",
        "unknown variant `painted`, expected `procedural` or `png`",
    );
    expect(
        |d| *d.pointer_mut("/ageing/base/kind").unwrap() = json!(3),
        "ageing.base.kind",
        "invalid type: integer `3`",
    );
    expect(
        |d| {
            at(d, "/ageing/base").remove("kind");
        },
        "ageing.base",
        "missing field `kind`",
    );
    // A base that is no object at all (the parser's position is the value's: kept).
    let mut doc = fuji();
    *doc.pointer_mut("/ageing/base").unwrap() = json!("procedural");
    let (p, m) = parse_error(&doc);
    assert_eq!(p, "ageing.base");
    assert!(
        m.starts_with("invalid type: string \"procedural\", expected an object with a `kind` at"),
        "{m}"
    );
}

/// A repeated field is reported at its object, as serde does everywhere (the derived code finds
/// it between key and value, where the tracker has no path for it); a repeated tag at the tag.
#[test]
fn a_repeated_field_or_kind_is_still_an_error() {
    let text = serde_json::to_string(&fuji()).unwrap();
    let needle = "\"kind\":\"procedural\"";
    assert!(text.contains(needle));
    for (extra, path, words) in [
        (
            ",\"roughness\":0.1,\"roughness\":0.2",
            "ageing.base",
            "duplicate field `roughness`",
        ),
        (
            ",\"kind\":\"png\"",
            "ageing.base.kind",
            "duplicate field `kind`",
        ),
    ] {
        let bad = text.replacen(needle, &format!("{needle}{extra}"), 1);
        match Species::from_json(&bad) {
            Err(Error::Json { path: p, message }) => {
                assert_eq!(p, path, "{message}");
                assert!(message.contains(words), "{message}");
            }
            other => panic!("{extra}: {other:?}"),
        }
    }
}

#[test]
fn field_errors_name_the_field() {
    // A mask (`Field`) inside a base layer inside the base (`BaseTexture`): two tagged enums.
    expect(
        |d| {
            *d.pointer_mut("/ageing/base/layers/0/mask/keys/2/1")
                .unwrap() = json!("high")
        },
        "ageing.base.layers[0].mask.keys[2][1]",
        "invalid type: string \"high\", expected f32",
    );
    expect(
        |d| *d.pointer_mut("/ageing/base/layers/0/mask/axis").unwrap() = json!("w"),
        "ageing.base.layers[0].mask.axis",
        "unknown variant `w`",
    );
    expect(
        |d| {
            at(d, "/ageing/base/layers/0/mask").insert("feather".into(), json!(0.1));
        },
        "ageing.base.layers[0].mask.feather",
        "unknown field `feather`",
    );
    expect(
        |d| {
            at(d, "/ageing/base/layers/1/mask").remove("keys");
        },
        "ageing.base.layers[1].mask",
        "missing field `keys`",
    );
    // Fields nested in fields, in a p-system's emission mask (no tagged enum above it).
    let nested = json!({"kind": "product", "of": [
        {"kind": "constant", "value": 1},
        {"kind": "invert", "of": {"kind": "noise", "cells_u": 4, "cells_v": "four"}}
    ]});
    expect(
        |d| {
            at(d, "/ageing/psystems/1/emission").insert("mask".into(), nested);
        },
        "ageing.psystems[1].emission.mask.of[1].of.cells_v",
        "invalid type: string \"four\", expected u32",
    );
    let missing = json!({"kind": "max", "of": [{"kind": "speckles", "cells_u": 3, "cells_v": 3}]});
    expect(
        |d| {
            at(d, "/ageing/psystems/0/propagation").insert("probability".into(), missing);
        },
        "ageing.psystems[0].propagation.probability.of[0]",
        "missing field `density`",
    );
    let unknown = json!({"kind": "max", "of": [{"kind": "constant", "value": 1, "salt": 2}]});
    expect(
        |d| {
            at(d, "/ageing/psystems/0/propagation").insert("mask".into(), unknown);
        },
        "ageing.psystems[0].propagation.mask.of[0].salt",
        "unknown field `salt`",
    );
    let kind = json!({"kind": "max", "of": [{"kind": "circle"}]});
    expect(
        |d| {
            at(d, "/ageing/psystems/0/propagation").insert("mask".into(), kind);
        },
        "ageing.psystems[0].propagation.mask.of[0].kind",
        "unknown variant `circle`",
    );
}

#[test]
fn surface_field_errors_name_the_field() {
    // Fuji's layer 1 surface: a product of streaks and more.
    expect(
        |d| {
            *d.pointer_mut("/ageing/base/layers/1/surface/of/0/count")
                .unwrap() = json!(6.5)
        },
        "ageing.base.layers[1].surface.of[0].count",
        "invalid type: floating point `6.5`, expected u32",
    );
    expect(
        |d| {
            *d.pointer_mut("/ageing/base/layers/0/surface/octaves")
                .unwrap() = json!(null)
        },
        "ageing.base.layers[0].surface.octaves",
        "invalid type: null, expected u32",
    );
    expect(
        |d| {
            at(d, "/ageing/base/layers/2/surface").insert("radius".into(), json!(0.3));
        },
        "ageing.base.layers[2].surface.radius",
        "unknown field `radius`",
    );
    expect(
        |d| {
            at(d, "/ageing/base/layers/2/surface").remove("density");
        },
        "ageing.base.layers[2].surface",
        "missing field `density`",
    );
    let pole = json!({"kind": "invert", "of": {"kind": "pole", "end": "top", "keys": [[0, 1]]}});
    expect(
        |d| {
            at(d, "/ageing/base/layers/3").insert("surface".into(), pole);
        },
        "ageing.base.layers[3].surface.of.end",
        "unknown variant `top`, expected `root` or `tip`",
    );
}

#[test]
fn part_errors_name_the_field() {
    // Fuji's parts: [0] cavity, [1] stalk, [2] cavity, [3] calyx.
    expect(
        |d| *d.pointer_mut("/shape/parts/1/radius_mm/min").unwrap() = json!("thin"),
        "shape.parts[1].radius_mm.min",
        "invalid type: string \"thin\", expected f32",
    );
    expect(
        |d| *d.pointer_mut("/shape/parts/3/converge").unwrap() = json!(1),
        "shape.parts[3].converge",
        "invalid type: integer `1`, expected a boolean",
    );
    expect(
        |d| {
            at(d, "/shape/parts/3").insert("sepals".into(), json!(5));
        },
        "shape.parts[3].sepals",
        "unknown field `sepals`",
    );
    expect(
        |d| {
            at(d, "/shape/parts/0/depth_mm").insert("mean".into(), json!(5));
        },
        "shape.parts[0].depth_mm.mean",
        "unknown field `mean`",
    );
    expect(
        |d| {
            at(d, "/shape/parts/3").remove("count");
        },
        "shape.parts[3]",
        "missing field `count`",
    );
    expect(
        |d| {
            at(d, "/shape/parts/1/length_mm").remove("max");
        },
        "shape.parts[1].length_mm",
        "missing field `max`",
    );
    expect(
        |d| *d.pointer_mut("/shape/parts/2/kind").unwrap() = json!("stem"),
        "shape.parts[2].kind",
        "unknown variant `stem`, expected one of `cavity`, `stalk`, `calyx`",
    );
}
