//! Side outlines of the round species (apples, orange, tomatoes, pepper): no "stacked gourd"
//! waist. Between its ends the outline of a real apple, orange, tomato or pepper is convex, so
//! the reach of the mesh in every direction around +Y stays within 0.5 mm of its concave envelope
//! (`shape::outline`), at deformity 0 (standard produce), over several seeds. (At deformity 0.5
//! node offsets and per-node wobble may dent an outline by up to about 1.5 mm; that is deformity,
//! not a profile artefact.) The zones excluded at the ends
//! are each preset's pole zone (`POLE_ZONE_M`): where the metaball surface closes over a pole.
//! The proportions the presets cite are checked too (height over width, where the widest slice
//! sits).

use ripe::generate;
use ripe::presets;
use ripe::stages::shape::outline::outline;

/// Height excluded at each end, in metres: the rounded pole.
const POLE_ZONE_M: f32 = 3e-3;
/// Deepest waist allowed, in metres.
const MAX_WAIST_M: f32 = 5e-4;

#[test]
fn round_species_have_no_waist() {
    let mut failures = Vec::new();
    for id in [
        "granny_smith",
        "fuji",
        "orange",
        "beefsteak_tomato",
        "bell_pepper",
    ] {
        let species = presets::builtin(id).expect("built-in preset");
        for deformity in [0.0] {
            for seed in 0..8 {
                let v = generate(&species, seed, deformity).expect("generates");
                let lod = &v.lods[0];
                let skin = lod.sub_mesh(0, lod.skin_index_count());
                let o = outline(&skin, [POLE_ZONE_M; 2]);
                if o.waist_m > MAX_WAIST_M {
                    failures.push(format!(
                        "{id} seed {seed} deformity {deformity}: waist {:.2} mm at {:.2} of the height",
                        o.waist_m * 1e3,
                        o.waist_at
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn proportions_match_the_cited_outlines() {
    // (preset, H/W range, widest-slice height range as a fraction from the bottom).
    let cases = [
        ("granny_smith", (0.93, 0.99), (0.45, 0.68)),
        ("fuji", (0.88, 0.97), (0.38, 0.58)),
        ("orange", (1.0, 1.1), (0.4, 0.6)),
        ("beefsteak_tomato", (0.5, 0.75), (0.35, 0.6)),
        ("pear", (1.4, 1.9), (0.2, 0.42)),
    ];
    for (id, hw, widest) in cases {
        let species = presets::builtin(id).expect("built-in preset");
        let (mut sum_hw, mut sum_at) = (0.0, 0.0);
        let n = 4;
        for seed in 0..n {
            let v = generate(&species, seed, 0.0).expect("generates");
            let lod = &v.lods[0];
            let o = outline(&lod.sub_mesh(0, lod.skin_index_count()), [0.0; 2]);
            sum_hw += o.height_m / o.width_m;
            sum_at += o.widest_at;
        }
        let (r, at) = (sum_hw / n as f32, sum_at / n as f32);
        assert!(
            (hw.0..=hw.1).contains(&r),
            "{id}: mean H/W {r:.3} outside {hw:?}"
        );
        assert!(
            (widest.0..=widest.1).contains(&at),
            "{id}: widest slice at {at:.2} of the height, outside {widest:?}"
        );
    }
}
