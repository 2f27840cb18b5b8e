//! A lopsided malformation whose `at` range holds only the body nodes at its two ends changes
//! nothing (its swell `sin(π t)` is zero at both ends of the range): validation refuses it by
//! path instead of letting it pass silently.

use ripe::{Error, Species, presets};

/// Granny Smith's preset with one lopsided kind acting on `at`, always picked.
fn with_lopsided(at: serde_json::Value) -> String {
    let text = presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "granny_smith")
        .map(|(_, t)| *t)
        .expect("json");
    let mut doc: serde_json::Value = serde_json::from_str(text).expect("parse");
    doc["malformations"]["kinds"] = serde_json::json!([{
        "name": "lopsided",
        "kind": "lopsided",
        "required": true,
        "strength": {"min": 0.4, "max": 0.4},
        "at": at,
    }]);
    doc.to_string()
}

/// Body nodes of the granny_smith preset (the root, then each node's first child).
fn body_nodes() -> usize {
    let sp = presets::builtin("granny_smith").unwrap();
    let mut chain = vec![0usize];
    loop {
        let last = chain[chain.len() - 1];
        match (last + 1..sp.shape.nodes.len()).find(|&c| sp.shape.nodes[c].parent == Some(last)) {
            Some(c) => chain.push(c),
            None => return chain.len(),
        }
    }
}

#[test]
fn a_lopsided_range_of_only_its_two_end_nodes_is_refused_by_path() {
    let n = body_nodes();
    assert!(n >= 3, "granny_smith's body has {n} nodes");
    let step = 1.0 / (n - 1) as f64;
    // Nodes 0 and 1 only: t = 0 and t = 1, both fades zero.
    let e = Species::from_json(&with_lopsided(serde_json::json!({"min": 0.0, "max": step})))
        .unwrap_err();
    let Error::Invalid(errs) = e else {
        panic!("{e}")
    };
    let hit = errs
        .iter()
        .find(|e| e.path == "malformations.kinds[0].at")
        .unwrap_or_else(|| panic!("no error at malformations.kinds[0].at in {errs:?}"));
    assert!(hit.to_string().contains("would change nothing"), "{hit}");
    // Three nodes: the middle one swells, accepted; so is the whole body and a single node.
    for at in [
        serde_json::json!({"min": 0.0, "max": 2.0 * step}),
        serde_json::json!({"min": 0.0, "max": 1.0}),
        serde_json::json!({"min": step, "max": step}),
    ] {
        Species::from_json(&with_lopsided(at.clone())).unwrap_or_else(|e| panic!("at {at}: {e}"));
    }
}

#[test]
fn every_builtin_preset_still_validates() {
    for (id, text) in presets::BUILTIN {
        Species::from_json(text).unwrap_or_else(|e| panic!("{id}: {e}"));
    }
}
