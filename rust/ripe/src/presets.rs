//! The species presets that ship with the library (the JSON files of `samples/presets/`,
//! compiled in with `include_str!`): the paper's produce (Granny Smith standard and with a growth,
//! Fuji, beefsteak tomato standard and misshapen, orange, pear, banana) plus a carrot whose
//! spawning makes forked carrots and a bell pepper.

use crate::{Error, Result, Species};

/// `(id, JSON text)` of every built-in preset, in a fixed order.
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "granny_smith",
        include_str!("../../../samples/presets/granny_smith.json"),
    ),
    (
        "granny_smith_growth",
        include_str!("../../../samples/presets/granny_smith_growth.json"),
    ),
    ("fuji", include_str!("../../../samples/presets/fuji.json")),
    (
        "beefsteak_tomato",
        include_str!("../../../samples/presets/beefsteak_tomato.json"),
    ),
    (
        "beefsteak_tomato_misshapen",
        include_str!("../../../samples/presets/beefsteak_tomato_misshapen.json"),
    ),
    (
        "orange",
        include_str!("../../../samples/presets/orange.json"),
    ),
    ("pear", include_str!("../../../samples/presets/pear.json")),
    (
        "banana",
        include_str!("../../../samples/presets/banana.json"),
    ),
    (
        "carrot",
        include_str!("../../../samples/presets/carrot.json"),
    ),
    (
        "bell_pepper",
        include_str!("../../../samples/presets/bell_pepper.json"),
    ),
];

/// The ids of the built-in presets, in a fixed order.
pub fn ids() -> impl Iterator<Item = &'static str> {
    BUILTIN.iter().map(|(id, _)| *id)
}

/// Loads a built-in preset by id.
pub fn builtin(id: &str) -> Result<Species> {
    match BUILTIN.iter().find(|(i, _)| *i == id) {
        Some((_, json)) => Species::from_json(json),
        None => Err(Error::Unknown {
            kind: "preset",
            name: crate::validate::clip(id, crate::validate::MAX_TEXT_BYTES),
            hint: format!("built-in presets: {}", ids().collect::<Vec<_>>().join(", ")),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses_and_matches_its_id() {
        for (id, _) in BUILTIN {
            let s = builtin(id).unwrap_or_else(|e| panic!("{id}: {e}"));
            assert_eq!(&s.id, id);
        }
        assert!(matches!(builtin("durian"), Err(Error::Unknown { .. })));
    }
}
