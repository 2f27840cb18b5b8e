//! Bad parameters give errors naming the field (JSON path) or the argument.

#[path = "support/ageing_fixtures.rs"]
mod fixtures;

use ripe::stages::ageing::{AgeingSpec, Bake, Manager};
use ripe::stages::atlas::SurfaceMetric;
use ripe::stages::validate::Validator;
use ripe::{Error, Limits};

fn errors(spec: &AgeingSpec) -> Vec<String> {
    let mut v = Validator::new();
    v.field("ageing", |v| spec.validate(v, &Limits::default()));
    v.errors().iter().map(|e| e.to_string()).collect()
}

fn has(errs: &[String], path: &str, words: &str) -> bool {
    errs.iter()
        .any(|e| e.starts_with(&format!("{path}:")) && e.contains(words))
}

#[test]
fn negative_rates_and_nan_name_their_fields() {
    let mut s = fixtures::spec(fixtures::BANANA);
    s.psystems[1].emission.rate_per_day = -1.0;
    s.psystems[0].propagation.rate_mm_per_day = f32::NAN;
    s.psystems[2].emission.spontaneous_per_day = f32::INFINITY;
    s.time_step_days = 0.0;
    s.psystems[1].maturation.keys[1].rgba[3] = 1.5;
    let e = errors(&s);
    assert!(
        has(&e, "ageing.psystems[1].emission.rate_per_day", ">= 0"),
        "{e:?}"
    );
    assert!(
        has(
            &e,
            "ageing.psystems[0].propagation.rate_mm_per_day",
            "finite"
        ),
        "{e:?}"
    );
    assert!(
        has(
            &e,
            "ageing.psystems[2].emission.spontaneous_per_day",
            "finite"
        ),
        "{e:?}"
    );
    assert!(has(&e, "ageing.time_step_days", "> 0"), "{e:?}");
    assert!(
        has(
            &e,
            "ageing.psystems[1].maturation.keys[1].rgba[3]",
            "[0, 1]"
        ),
        "{e:?}"
    );
    // Every one is listed, and Manager refuses the spec with all of them.
    let r = Manager::from_spec(&s, 1, 32, &SurfaceMetric::uniform(32, 1.0, 1.0));
    match r {
        Err(Error::Invalid(list)) => assert!(list.len() >= 5, "{list:?}"),
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn unknown_transition_target_and_cycles() {
    let mut s = fixtures::spec(fixtures::BANANA);
    s.psystems[1].transition.as_mut().unwrap().to = "rot".into();
    let e = errors(&s);
    assert!(
        has(
            &e,
            "ageing.psystems[1].transition.to",
            "unknown p-system `rot`"
        ),
        "{e:?}"
    );

    let json = r#"{ "psystems": [
        { "name": "a", "transition": { "to": "b", "after_days": 1 } },
        { "name": "b", "transition": { "to": "c", "after_days": 1 } },
        { "name": "c", "transition": { "to": "a", "after_days": 1 } } ] }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    let e = errors(&s);
    assert!(
        has(&e, "ageing.psystems[0].transition.to", "cycle"),
        "{e:?}"
    );
    let json =
        r#"{ "psystems": [ { "name": "a", "transition": { "to": "a", "after_days": 1 } } ] }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    assert!(has(
        &errors(&s),
        "ageing.psystems[0].transition.to",
        "itself"
    ));
    let json = r#"{ "psystems": [ { "name": "a" }, { "name": "a" } ] }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    assert!(has(&errors(&s), "ageing.psystems[1].name", "duplicate"));
}

#[test]
fn sizes_out_of_range() {
    let s = fixtures::spec(fixtures::ORANGE);
    for size in [0u32, 1_000_000] {
        let m = Manager::from_spec(&s, 1, size, &SurfaceMetric::uniform(0, 1.0, 1.0));
        assert!(
            matches!(
                m,
                Err(Error::Argument { name: "size", .. })
                    | Err(Error::Argument { name: "metric", .. })
            ),
            "{m:?}"
        );
    }
    let m = Manager::from_spec(&s, 1, 0, &SurfaceMetric::uniform(0, 1.0, 1.0));
    assert!(
        matches!(m, Err(Error::Argument { name: "size", .. })),
        "{m:?}"
    );
    // The metric for the wrong size.
    let m = Manager::from_spec(&s, 1, 32, &SurfaceMetric::uniform(16, 1.0, 1.0));
    assert!(matches!(m, Err(Error::Argument { name: "metric", .. })));
    // Lattice sizes inside fields are bounded by the texture-size limit.
    let json = r#"{ "psystems": [ { "name": "a", "emission": { "mask":
        { "kind": "noise", "cells_u": 1000000, "cells_v": 0 } } } ] }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    let e = errors(&s);
    assert!(
        has(&e, "ageing.psystems[0].emission.mask.cells_u", "4096"),
        "{e:?}"
    );
    assert!(
        has(&e, "ageing.psystems[0].emission.mask.cells_v", "[1,"),
        "{e:?}"
    );
}

#[test]
fn unknown_fields_and_bad_images_are_rejected() {
    let r: Result<AgeingSpec, _> = serde_json::from_str(r#"{ "psystem": [] }"#);
    assert!(
        r.unwrap_err()
            .to_string()
            .contains("unknown field `psystem`")
    );
    let json = r#"{ "base": { "kind": "png", "png_base64": "bm90IGEgcG5n" } }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    assert!(has(&errors(&s), "ageing.base.png_base64", "not a PNG"));
}

#[test]
fn runtime_calls_check_their_arguments() {
    let s = fixtures::spec(fixtures::GRANNY_SMITH);
    let mut m = Manager::from_spec(&s, 1, 32, &fixtures::round_metric(32)).unwrap();
    assert!(matches!(
        m.seed_particles("rot", 0.5, 0.5, 0.01),
        Err(Error::Unknown {
            kind: "p-system",
            ..
        })
    ));
    assert!(matches!(
        m.seed_particles("bruise", f32::NAN, 0.5, 0.01),
        Err(Error::Argument { name: "u", .. })
    ));
    assert!(matches!(
        m.seed_particles("bruise", 0.5, 1.5, 0.01),
        Err(Error::Argument { name: "v", .. })
    ));
    assert!(matches!(
        m.seed_particles("bruise", 0.5, 0.5, -0.01),
        Err(Error::Argument {
            name: "radius_m",
            ..
        })
    ));
    // The gap between the body chart and the branch strip is no surface.
    assert!(matches!(
        m.seed_particles("bruise", 0.5, 0.79, 0.01),
        Err(Error::Argument { name: "v", .. })
    ));
    assert!(matches!(
        m.step(-1.0),
        Err(Error::Argument {
            name: "dt_days",
            ..
        })
    ));
    assert!(matches!(
        m.step(f32::NAN),
        Err(Error::Argument {
            name: "dt_days",
            ..
        })
    ));
    assert!(matches!(
        m.seek(f32::INFINITY),
        Err(Error::Argument { name: "t_days", .. })
    ));
    assert!(m.take_dirty().is_some());
    let b = Bake::from_spec(&s, 1, 32, &fixtures::round_metric(32));
    assert!(b.is_ok());
}

#[test]
fn embedded_png_base_texture() {
    // A 2×2 PNG: red, green / blue, white; row 0 at v = 0.
    let img = image::RgbaImage::from_raw(
        2,
        2,
        vec![
            255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
        ],
    )
    .unwrap();
    let mut png = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    let json = format!(
        r#"{{ "base": {{ "kind": "png", "png_base64": "{}", "roughness": 0.6 }} }}"#,
        base64(&png)
    );
    let s: AgeingSpec = serde_json::from_str(&json).unwrap();
    assert!(errors(&s).is_empty(), "{:?}", errors(&s));
    let m = Manager::from_spec(&s, 1, 16, &SurfaceMetric::uniform(16, 1.0, 1.0)).unwrap();
    let px = |x: usize, y: usize| &m.albedo()[(y * 16 + x) * 4..(y * 16 + x) * 4 + 4];
    // The alpha is the smoothness: round((1 − 0.6) · 255) = 102, whatever the PNG's alpha.
    assert_eq!(px(0, 0), &[255, 0, 0, 102]);
    assert_eq!(px(15, 0), &[0, 255, 0, 102]);
    assert_eq!(px(0, 15), &[0, 0, 255, 102]);
    assert_eq!(px(15, 15), &[255, 255, 255, 102]);
    // A roughness outside [0, 1] is an error at its path.
    let bad: AgeingSpec = serde_json::from_str(&json.replace("0.6", "1.5")).unwrap();
    let e = errors(&bad);
    assert!(
        e.iter().any(|e| e.contains("ageing.base.roughness")),
        "{e:?}"
    );
}

fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = (u32::from(c[0]) << 16)
            | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
            | u32::from(*c.get(2).unwrap_or(&0));
        for i in 0..4 {
            if i <= c.len() {
                s.push(A[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

#[test]
fn species_presets_name_ageing_paths() {
    let text = ripe::presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "banana")
        .map(|(_, t)| *t)
        .unwrap();
    let bad_key = text.replacen("\"spontaneous_per_day\"", "\"spontaneous_per_dya\"", 1);
    match ripe::Species::from_json(&bad_key) {
        Err(Error::Json { path, message }) => {
            assert!(path.starts_with("ageing.psystems[0].emission"), "{path}");
            assert!(message.contains("spontaneous_per_dya"), "{message}");
        }
        other => panic!("expected a JSON error, got {other:?}"),
    }
    let negative = text.replacen("\"rate_mm_per_day\": 6", "\"rate_mm_per_day\": -6", 1);
    match ripe::Species::from_json(&negative) {
        Err(Error::Invalid(list)) => assert!(
            list.iter()
                .any(|e| e.path == "ageing.psystems[0].propagation.rate_mm_per_day"),
            "{list:?}"
        ),
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn absurd_rates_are_held_not_hung() {
    // `spontaneous_per_day` is bounded by validation (issue 15); it sits at its bound here.
    let json = r#"{ "end_days": 0.2, "psystems": [ { "name": "a", "initial_particles": 5,
        "emission": { "spontaneous_per_day": 1e4, "rate_per_day": 1e30, "distance_mm": 1e30 },
        "propagation": { "rate_mm_per_day": 1e30, "distance_mm": 1e30 },
        "maturation": { "keys": [ { "age_days": 0, "rgba": [0, 0, 0, 1] } ] } } ] }"#;
    let s: AgeingSpec = serde_json::from_str(json).unwrap();
    let mut m = Manager::from_spec(&s, 1, 32, &SurfaceMetric::uniform(32, 1.0, 1.0)).unwrap();
    m.seek(0.2).unwrap();
    // Everything reachable is covered at once, and the call returned.
    assert!(m.covered_texels(0) > 32 * 24);
}

#[test]
fn material_values_out_of_range_are_errors() {
    let s: AgeingSpec = serde_json::from_str(
        r#"{ "base": { "kind": "procedural", "roughness": -0.1,
               "layers": [ { "rgb": [1, 1, 1], "height_mm": 3, "roughness": 2 } ] },
             "psystems": [ { "name": "rot", "maturation": { "roughness": 1.2, "keys": [] } } ] }"#,
    )
    .unwrap();
    let e = errors(&s);
    assert!(has(&e, "ageing.base.roughness", "[0, 1]"), "{e:?}");
    assert!(
        has(&e, "ageing.base.layers[0].height_mm", "[-1, 1]"),
        "{e:?}"
    );
    assert!(
        has(&e, "ageing.base.layers[0].roughness", "[0, 1]"),
        "{e:?}"
    );
    assert!(
        has(&e, "ageing.psystems[0].maturation.roughness", "[0, 1]"),
        "{e:?}"
    );
}
