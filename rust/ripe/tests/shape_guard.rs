//! A preset that passes validation but whose settings cannot give a watertight surface gets a
//! clear error from `generate`, never a broken mesh.

use ripe::stages::shape;
use ripe::{Error, Species, presets};

fn granny_with(edit: impl FnOnce(&mut serde_json::Value)) -> Species {
    let (_, json) = presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "granny_smith")
        .expect("granny_smith ships");
    let mut v: serde_json::Value = serde_json::from_str(json).expect("preset is JSON");
    edit(&mut v);
    Species::from_json(&v.to_string()).expect("edited preset still validates")
}

#[test]
fn perforating_metaball_radius_is_an_error_naming_the_setting() {
    // 0.51 d is allowed by the paper's rule (> d/2), but balls that barely overlap leave a
    // surface with non-manifold pinches (measured: 6 of 6 seeds on granny_smith, tomato, carrot).
    let species = granny_with(|v| {
        let d = v["shape"]["mesh"]["edge_length"]
            .as_f64()
            .expect("edge_length");
        v["shape"]["mesh"]["metaball_radius"] = serde_json::json!(0.51 * d);
        v["shape"]["mesh"]["cell_size"] = serde_json::json!(0.9 * 0.51 * d);
    });
    match shape::generate(&species, 1, 1.0) {
        Err(Error::Geometry(msg)) => {
            assert!(msg.contains("LOD0"), "{msg}");
            assert!(msg.contains("mesh.metaball_radius"), "{msg}");
        }
        Err(other) => panic!("expected a geometry error, got {other}"),
        Ok(_) => panic!("a perforated shell was returned as a valid mesh"),
    }
}

#[test]
fn shipped_settings_pass_the_guard() {
    let species = granny_with(|_| {});
    let variant = shape::generate(&species, 1, 1.0).expect("shipped preset generates");
    for lod in &variant.lods {
        let skin = lod.sub_mesh(0, lod.skin_index_count());
        assert!(shape::check::check_mesh(&skin).is_watertight_sphere());
        for p in &lod.parts {
            let part = lod.sub_mesh(p.first_index as usize, p.index_count as usize);
            assert!(shape::check::check_mesh(&part).is_watertight_sphere());
        }
    }
}
