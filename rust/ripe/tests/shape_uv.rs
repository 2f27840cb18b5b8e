//! UV quality of the exported meshes ([`ripe::stages::shape::uv_stats`]): every species' body is
//! a band and two cap charts sized to the base shape (issue 10 item 4), so its texels are about
//! as long as wide and no pole is a twisted fan.

use ripe::presets;
use ripe::stages::atlas;
use ripe::stages::shape::uv_stats::{tangent_faults, uv_stats, weighted_quantile};
use ripe::stages::shape::{atlas_layout, surface_metric};

/// Issue 10's goals for the skin's UV Jacobian: median anisotropy, its 90th percentile, and
/// p99 / median texel density.
const GOAL: (f64, f64, f64) = (1.25, 1.6, 3.0);

/// The seeds every row of this file is measured on (each preset at deformity 0, 0.5 and 1):
/// the rows below are the worst of these 30 seeds plus about 0.03. The CI checks the rows on
/// [`CI_SEEDS`]; `cargo test --release -p ripe --test shape_uv -- --ignored` checks them on
/// all of these (the UV figures, the folds and the tangents: 244-319 s wall for the three
/// sweeps on the shared 2-core machine, against 31-44 s for the whole file on the CI's seeds,
/// 2026-12-24; every test over all 30 seeds at once was 178 s). The same figures for any seed
/// range, every LOD, per chart and for the tangents: `target/release/examples/uv_stats --seeds
/// 30 [--first S] --tangents [--charts] [PRESET]`.
const SEEDS: std::ops::Range<u64> = 0..30;

/// The seeds the CI checks the rows on, a part of [`SEEDS`] (which the `--ignored` sweep
/// checks whole).
const CI_SEEDS: std::ops::Range<u64> = 0..5;

/// Where the band-and-caps layout does not reach [`GOAL`] yet at deformity 0 and 0.5, the figures
/// it does reach: the worst over [`SEEDS`] (LOD 0 skin, 2026-12-25; median / p90 / density p99 over
/// median, seed) plus about 0.03. Misshapen 1.26 (s23) / 1.60 (s23) / 1.92 at 0.5 (its merged
/// lobe's walls spread out square, `shape::uv::conform`; at 0 1.23 / 1.50 / 1.80, within the goal);
/// carrot 1.26 / 1.70 / 1.95 (s25, at 0.5; at 0 1.21 / 1.58 / 1.84, within the goal). Every
/// other preset meets the goal on every seed: worst beefsteak 1.22 (s7) / 1.57 (s7) / 1.79 at
/// 0.5 (1.26 / 1.62 / 2.00 before each item's turn followed its rings, `caps::ItemArcs::turn`;
/// at 0 1.13 / 1.34), Granny Smith 1.12 / 1.29 / 1.89, with its growth 1.12 / 1.32 / 2.24 (1.75
/// before its lumps' slot widened, a17685c), Fuji 1.16 / 1.32 / 1.85, orange 1.12 / 1.26 /
/// 1.74, pear 1.14 / 1.36 / 1.75, banana 1.17 / 1.46 / 1.80, bell pepper 1.15 / 1.36 / 1.64.
///
/// Why (per chart, LOD 0, seeds 0-29): at 0.5 the misshapen's band and tip cap (1.28 / 1.62
/// and 1.28 / 1.64, s21 / s1 / s13 / s21), which hold the malformations' lobes (0.16-0.25 of the
/// radius; with each lobe in a chart of its own instead, seed 21's skin left is 1.25 / 1.59, its
/// band stretched along on one side and around on the other, out / around 0.88-1.18); the
/// band's shear across the ribs' flanks, where its rings (the sweep's scaled copies of the
/// ribbed section) crossed its `u` rays, is taken half-way out by `u` lines that turn towards
/// the rings' normals (`atlas::Caps::band_u`; band at 0: misshapen 1.33 / 1.69 -> 1.25 / 1.58,
/// beefsteak 1.18 / 1.39 -> 1.14 / 1.38; at 0.5 1.39 / 2.15 -> 1.32 / 2.08 and 1.28 / 1.65 ->
/// 1.27 / 1.63; whole skin: misshapen 1.32 / 1.92 -> 1.30 / 1.90, beefsteak 1.26 / 1.62 -> 1.26
/// / 1.62; the pepper's band 1.10 / 1.23 -> 1.08 / 1.21 at 0, the banana's 1.18 / 1.45 -> 1.18
/// / 1.44 at 0.5). The carrot at 0.5: its forks' slots (charts 1-4, worst 1.38-3.27 /
/// 2.50-6.04) and its tip cap (1.30 / 2.04, s15, where forks join it). Where the beefsteak's
/// row was (`uv_stats --where`): seed 7's band next to the root cut and its root cap at every
/// radius, stretched around the rings (outward / around 0.83-0.96) and sheared 8-13°, on one
/// half of the turn; its root cap is still 1.30 / 1.66 (s7, s27), the shear left. History,
/// worst of 0 and 0.5: each cap ray's radius became its own meridian arc
/// ([`atlas::Caps::ray`]; misshapen 1.50 / 2.02 -> 1.34 / 1.82); a sector cap's blunt point
/// opened out ([`atlas::Caps::warp`]; carrot 1.29 / 1.79 -> 1.27 / 1.72); the caps' rings
/// followed the item's own meridians (misshapen 1.34 / 1.80 -> 1.30 / 1.77, Fuji 1.20 / 1.57
/// -> 1.17 / 1.37); so did the band's, half each ray's own and half the rays' mean
/// (`caps::BAND_OWN`; misshapen 1.27 / 1.63 -> 1.25 / 1.58 at 0, carrot 1.27 / 1.73 / 2.09 ->
/// 1.26 / 1.70 / 1.93, Fuji 1.17 / 1.37 -> 1.16 / 1.32, pear 1.14 / 1.42 / 2.03 -> 1.14 / 1.36
/// / 1.76); the band's `u` lines turned half-way square to its rings (misshapen 1.32 / 1.92 /
/// 2.44 -> 1.30 / 1.90 / 2.37); each item's turn became its share of its rings' arc in every
/// body chart (`caps::ItemArcs::turn`; beefsteak 1.26 / 1.62 / 2.00 -> 1.22 / 1.57 / 1.79, its
/// row dropped; misshapen, its lobe's tube from 0.65 of its radius (8bfef5f), 1.30 / 1.93 /
/// 2.29 -> 1.28 / 1.76 / 1.97; band at 0.5: beefsteak 1.27 / 1.63 / 2.14 -> 1.24 / 1.62 /
/// 1.83); a merged lobe's coordinates, the nearest points on the body's tube below it (its walls
/// squeezed into its foot, texels stretched down them), spread conformally over that foot
/// (`shape::uv::conform`; misshapen 1.28 / 1.76 / 1.97 -> 1.26 / 1.60 / 1.92, its band 1.31 /
/// 1.89 -> 1.28 / 1.62, its tip cap p90 1.91 -> 1.64).
const KNOWN_GAPS: [(&str, (f64, f64, f64)); 2] = [
    ("beefsteak_tomato_misshapen", (1.29, 1.63, 3.0)),
    ("carrot", (1.29, 1.73, 3.0)),
];

/// At deformity 1, what each species reaches: the worst over [`SEEDS`] plus about 0.03 (LOD 0 skin,
/// 2026-12-25; median / p90 / density, seed): Fuji 1.27 (s6) / 1.47 (s6) / 2.14, beefsteak 1.29
/// (s7) / 1.94 (s7) / 2.38 (s13), misshapen 1.38 (s21) / 2.09 (s25) / 2.48 (s25), banana 1.23 /
/// 1.65 (s5) / 1.97, carrot 1.31 (s25) / 1.92 (s28) / 2.99 (s19, at the goal's 3), bell pepper
/// 1.24 / 1.61 (s24) / 1.83; Granny Smith (1.16 / 1.44 / 2.00; 1.17 / 1.63 / 2.07 before each
/// item's turn followed its rings), the growth (1.14 / 1.52 / 2.15, 2.03 before its slot
/// widened), the orange (1.19 / 1.48 / 1.95) and the pear (1.17 / 1.43 / 1.98) meet [`GOAL`] on
/// all 30 seeds. Where the worst items miss it (per chart, LOD 0, worst of the 30 seeds;
/// median / p90 / density): the band, whose rings follow the item's meridians only between the
/// species' cuts (Fuji's 1.30 / 1.54, s6 / s10; the beefsteak's 1.35 / 1.98 / 2.70, s7; the
/// misshapen's 1.44 / 2.07 / 2.89, s21/s25, where its lobe merged); the caps, whose rings follow the item's
/// meridians inside the same cuts (the beefsteak's root cap 1.45 / 2.11, s7, sheared 15-18° at
/// every radius on its sweep's `u` rays, `uv_stats --where`; the misshapen's 1.34-1.38 / 2.02-2.15,
/// Fuji's root cap 1.35 / 1.55, the banana's p90 1.85-2.07); the spawned branches, each in a
/// slot of one size taking as much of its height as makes the median texel square
/// ([`a_branch_takes_its_slot_with_square_texels`]), so what is left is the spread along it
/// (the tip's shrinking rings, the join): Fuji's chart 1 1.26 / 2.76 (s21), the banana's 1.64 /
/// 2.57, Granny Smith's 1.44 / 2.07, the carrot's forks 1.51-1.76 / 3.56-5.12; the carrot's tip
/// cap where a fork joins it (1.56 / 5.32, s14). History (p90 unless said): every branch filled
/// its slot's height until it took what makes its texels square (Fuji 2.38 -> 2.11, banana
/// 2.01 -> 1.65, carrot 2.12 -> 1.94); each cap's rings followed the item's own meridians
/// (`caps::ItemArcs`; Fuji 1.35 / 2.10 / 3.39 -> 1.26 / 1.94 / 2.16, orange 1.30 / 1.88 / 3.59
/// -> 1.20 / 1.52 / 1.95); so did the band's, half each ray's own and half the rays' mean
/// (`caps::BAND_OWN`; band: Granny Smith 1.30 / 1.68 / 2.31 -> 1.25 / 1.65 / 1.58, Fuji 1.32 /
/// 2.04 -> 1.30 / 1.93, misshapen 1.62 / 2.80 / 4.61 -> 1.56 / 2.72 / 4.54, carrot 1.30 / 1.85
/// / 2.51 -> 1.30 / 1.70 / 2.06; each ray's own arc alone tilted a bent tube's rings, banana
/// 1.25 -> 1.28, carrot 1.30 -> 1.37); the band's `u` lines turned half-way square to its rings
/// (`atlas::Caps::band_u`; whole skin: misshapen 1.45 / 2.49 / 3.17 -> 1.44 / 2.47 / 3.12, bell
/// pepper p90 1.62 -> 1.61; band: misshapen 1.56 / 2.72 -> 1.53 / 2.68, beefsteak 1.39 / 1.99 /
/// 3.22 -> 1.40 / 1.98 / 3.09); each item's turn became its share of its rings' arc in every body
/// chart, where a bulge or lobe had stretched the rings on one side (`caps::ItemArcs::turn`;
/// whole skin: Granny Smith 1.17 / 1.63 -> 1.16 / 1.59, its row dropped; Fuji 1.26 / 1.90 ->
/// 1.26 / 1.75; beefsteak 1.35 / 1.97 / 2.77 -> 1.29 / 1.94 / 2.38; misshapen (its lobe's
/// tube from 0.65 of its radius, 8bfef5f) 1.44 / 2.45 / 2.82 -> 1.38 / 2.09 / 2.48; band: Fuji
/// p90 1.93 -> 1.72, beefsteak 1.40 / 1.98 / 3.09 -> 1.35 / 1.98 / 2.70; caps: Fuji's root p90
/// 1.97 -> 1.84, the banana's p90
/// 1.88-2.11 -> 1.85-2.07; the beefsteak's root cap, whose fault is the shear, 1.45 / 2.11 ->
/// 1.45 / 2.11); a merged lump's coordinates spread conformally over its foot
/// (`shape::uv::conform`; whole skin: Fuji 1.26 / 1.75 / 2.15 -> 1.27 / 1.47 / 2.14, Granny
/// Smith 1.16 / 1.59 -> 1.16 / 1.44, the growth 1.16 / 1.52 -> 1.14 / 1.52, the misshapen 1.38 /
/// 2.09 unchanged; band: Fuji 1.30 / 1.72 -> 1.30 / 1.54, misshapen 1.45 / 2.24 -> 1.44 / 2.07;
/// Fuji's root cap p90 1.84 -> 1.55, its tip cap's 1.74 -> 1.47).
const KNOWN_GAPS_DEFORMITY_1: [(&str, (f64, f64, f64)); 6] = [
    ("fuji", (1.29, 1.50, 3.0)),
    ("beefsteak_tomato", (1.32, 1.97, 3.0)),
    ("beefsteak_tomato_misshapen", (1.41, 2.12, 3.0)),
    ("banana", (1.27, 1.68, 3.0)),
    ("carrot", (1.34, 1.95, 3.03)),
    ("bell_pepper", (1.27, 1.64, 3.0)),
];

#[test]
fn every_species_skin_has_isotropic_texels_and_no_pinched_pole() {
    check_uv_figures(CI_SEEDS);
}

/// The test above on every seed of [`SEEDS`] (run with `--ignored`).
#[test]
#[ignore = "sweep over 30 seeds, minutes: run with --ignored"]
fn every_species_skin_has_isotropic_texels_and_no_pinched_pole_over_30_seeds() {
    check_uv_figures(SEEDS);
}

/// Each preset's LOD 0 skin at deformity 0, 0.5 and 1 on `seeds` within [`GOAL`] or its row.
fn check_uv_figures(seeds: std::ops::Range<u64>) {
    // Before the caps (one rectangle per body, `u` around and `v` along): Granny Smith 1.38 /
    // 1.82 / 5.5, beefsteak tomato 1.61 / 2.45 / 5.9, orange 1.35 / 1.73 / 5.2, bell pepper
    // 1.34 / 1.87 / 4.7 at deformity 0 (median, p90, density p99 / median).
    let mut report = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        assert!(layout.caps.is_some(), "{id}: no cap charts in {layout:?}");
        for seed in seeds.clone() {
            for deformity in [0.0, 0.5, 1.0] {
                let gaps: &[_] = if deformity < 1.0 {
                    &KNOWN_GAPS
                } else {
                    &KNOWN_GAPS_DEFORMITY_1
                };
                let limit = gaps.iter().find(|g| g.0 == id).map_or(GOAL, |g| g.1);
                let v = ripe::generate(&sp, seed, deformity).unwrap();
                let lod = &v.lods[0];
                let skin = &lod.indices[..lod.skin_index_count()];
                let s = uv_stats(lod, skin).unwrap();
                let line = format!(
                    "{id} seed {seed} deformity {deformity}: anisotropy {:.2} / p90 {:.2}, \
                     density p99/median {:.2}, flipped {:.2} %",
                    s.anisotropy_median,
                    s.anisotropy_p90,
                    s.density_p99_over_median,
                    100.0 * s.flipped
                );
                println!("{line}");
                if s.anisotropy_median > limit.0
                    || s.anisotropy_p90 > limit.1
                    || s.density_p99_over_median > limit.2
                    || s.flipped > 0.01
                {
                    report.push(line);
                }
            }
        }
    }
    assert!(
        report.is_empty(),
        "UV figures past their limits: {report:#?}"
    );
}

/// Most of the LOD 0 skin (by area) whose UVs may be flipped, per preset, where
/// [`FLIPPED_MAX`] is not reached: the carrot (over [`SEEDS`] 0.265 % at deformity 1, seed 16,
/// 2026-12-25 review; 0.33 % at seed 4 before the band rings followed the item's meridians;
/// 0.17 % at 0.5, seed 26; 0.41 % before the untangling, 0.30 %
/// while a join's copies were held in its forks' slots), whose folds left lie in its forks'
/// slots (branch charts 1-4) next to their joins, most of them zero-area triangles on a slot's
/// `u` seam (copies that move only along it) or made of join copies in the body's charts.
const FLIPPED_GAPS: [(&str, f64); 1] = [("carrot", 0.0030)];

/// Most of the LOD 0 skin (by area) whose UVs may be flipped (worst measured over [`SEEDS`]
/// 0.146 %, the orange seed 23 at deformity 1, then the pear 0.138 %, seed 1 at 0; 0.154 %, the
/// pear seed 8 at 0.5, before each item's turn followed its rings, `caps::ItemArcs::turn`; on
/// seeds 0-2 0.11 %; before the untangling 0.03-0.41 %, over 0.15 % on Granny Smith, the
/// orange, the beefsteak and the carrot).
const FLIPPED_MAX: f64 = 0.0018;

#[test]
fn every_preset_skin_has_its_uv_folds_opened() {
    check_folds(CI_SEEDS);
}

/// The test above on every seed of [`SEEDS`] (run with `--ignored`).
#[test]
#[ignore = "sweep over 30 seeds, minutes: run with --ignored"]
fn every_preset_skin_has_its_uv_folds_opened_over_30_seeds() {
    check_folds(SEEDS);
}

/// Each preset's LOD 0 skin at deformity 0, 0.5 and 1 on `seeds` within its flipped share.
fn check_folds(seeds: std::ops::Range<u64>) {
    // The folds were: next to the cap charts' poles, where each fan piece's centre (the mean of
    // the piece, [`ripe::stages::shape::uv`]) lay off the pole at its own place; on a cavity's
    // wall, where the skin turns back on the sweep; along a chart's `u` seam. Each is opened by
    // relaxing the flipped triangles' vertices (`caps::untangle`).
    let mut report = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let bar = FLIPPED_GAPS
            .iter()
            .find(|g| g.0 == id)
            .map_or(FLIPPED_MAX, |g| g.1);
        for deformity in [0.0, 0.5, 1.0] {
            for seed in seeds.clone() {
                let v = ripe::generate(&sp, seed, deformity).unwrap();
                let lod = &v.lods[0];
                let skin = &lod.indices[..lod.skin_index_count()];
                let s = uv_stats(lod, skin).unwrap();
                if s.flipped > bar {
                    report.push(format!(
                        "{id} seed {seed} deformity {deformity}: {:.3} % flipped (at most {:.3} %)",
                        100.0 * s.flipped,
                        100.0 * bar
                    ));
                }
            }
        }
    }
    assert!(report.is_empty(), "flipped UVs: {report:#?}");
}

#[test]
fn every_variant_uses_its_species_layout_and_the_metric_agrees() {
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        // The ageing texture is measured in the same layout the meshes use.
        let metric = surface_metric(&sp, 64).unwrap();
        assert_eq!(metric.layout, layout, "{id}");
        let v = ripe::generate(&sp, 3, 1.0).unwrap();
        for lod in &v.lods {
            let skin = &lod.indices[..lod.skin_index_count()];
            for &i in skin {
                let uv = lod.uvs[i as usize];
                let chart = layout.chart_at(uv);
                assert!(
                    chart.is_some_and(|c| c <= layout.slots || atlas::CAP_CHARTS.contains(&c)),
                    "{id}: skin UV {uv:?} outside the body and branch charts of {layout:?}"
                );
            }
        }
    }
}

/// Each species' slots (count, width between the gutters) as its layout has them
/// (`atlas::Layout::with_branches`): as many as its items can have branches (at most 4), where
/// the atlas has room for them at square texels for its nominal branch and no more than the
/// body's density (the apples' second strip above their caps, the orange's and the misshapen
/// tomato's taller slot there, the corner above the banana's caps), else the strip's: half the
/// strip each at most where they are all lumps, the default quarter where one can be a tube; a
/// species without branches keeps the default four.
const SPECIES_SLOTS: [(&str, u16, f32); 10] = [
    ("granny_smith", 2, 0.375),
    ("granny_smith_growth", 2, 0.34),
    ("fuji", 2, 0.375),
    ("beefsteak_tomato", 4, 0.16),
    ("beefsteak_tomato_misshapen", 1, 0.437),
    ("orange", 1, 0.570),
    ("pear", 1, 0.34),
    ("banana", 1, 0.203),
    ("carrot", 4, 0.16),
    ("bell_pepper", 4, 0.16),
];

#[test]
fn a_packed_slots_u_seam_lies_in_its_own_texels_at_power_of_two_sizes() {
    // A slot laid where the atlas has room (not the strip's) has its `u` edges just inside
    // LAYOUT_STEP lines: at every power-of-two size from 128 to 4096 the texel a UV on either
    // side of its seam falls in has its centre inside the slot, so the ageing grid's chart (the
    // columns whose centres lie in its rectangle) holds both sides. Fuji's slot 1 ended at u
    // 0.387 before, past the centre of its last column at 256 (0.3887 is texel 99's), so the
    // seam's right side read the gutter.
    let mut packed = 0;
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        let n = layout.slots;
        let strips = [layout.strip_slots(n, true), layout.strip_slots(n, false)];
        for c in 1..=n {
            let r = layout.chart_rect(c);
            if strips.iter().any(|s| s[usize::from(c - 1)] == r) {
                continue;
            }
            packed += 1;
            for size in [128u32, 256, 512, 1024, 2048, 4096] {
                let s = size as f32;
                let columns = ripe::stages::ageing::grid::ChartTexels {
                    x0: (r.u0 * s - 0.5).ceil() as u32,
                    x1: (r.u1 * s - 0.5).floor() as u32 + 1,
                    y0: 0,
                    y1: 0,
                    wraps: true,
                };
                let (left, right) = ((r.u0 * s) as u32, (r.u1 * s) as u32);
                assert!(
                    left >= columns.x0 && right < columns.x1,
                    "{id} slot {c} {r:?} at {size}: seam texels {left}, {right} outside \
                     columns {}..{}",
                    columns.x0,
                    columns.x1
                );
            }
        }
    }
    // The apples' two, the orange's, the misshapen tomato's and the banana's.
    assert!(packed >= 6, "{packed}");
}

#[test]
fn every_species_has_a_slot_for_each_branch_its_items_can_have() {
    // The bound holds on every item (seeds 0-199 at deformity 0.5 and 1, sampled skeletons),
    // and the slots are what it gives; only the carrot's items can have more branches than its
    // four slots (up to 12: two spawning nodes down to depth 4, and four legs), and share them.
    let limits = ripe::Limits::default();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let bound = ripe::stages::shape::branch_bound(&sp);
        let layout = atlas_layout(&sp).unwrap();
        let want = SPECIES_SLOTS
            .iter()
            .find(|r| r.0 == id)
            .expect("a row per preset");
        assert_eq!(layout.slots, want.1, "{id}: bound {bound}");
        let r = layout.chart_rect(1);
        assert!((r.u1 - r.u0 - want.2).abs() < 1e-3, "{id}: {layout:?}");
        let (mut most, mut over) = (0usize, 0usize);
        for seed in 0..200u64 {
            for deformity in [0.5f32, 1.0] {
                let (shape, _) = ripe::stages::shape::malform::apply(
                    &sp.shape,
                    &sp.malformations,
                    seed,
                    deformity,
                );
                let skel =
                    ripe::stages::shape::sample::sample(&shape, seed, deformity, &limits).unwrap();
                let branches = skel.branches.len() - 1;
                assert!(
                    branches <= bound,
                    "{id} seed {seed} at {deformity}: {branches} branches past the bound {bound}"
                );
                most = most.max(branches);
                over += usize::from(branches > usize::from(layout.slots));
            }
        }
        println!(
            "{id}: bound {bound}, {} slots of {:?}; most {most} branches, {over} of 400 items \
             with more than the slots",
            layout.slots, r
        );
        if id != "carrot" {
            assert_eq!(over, 0, "{id}");
        }
    }
}

/// Most a spawned branch's median anisotropy in its slot may be, on the items of
/// [`a_branch_takes_its_slot_with_square_texels`]: worst 1.63 (the orange seed 24's chart 1);
/// 1.86-3.09 on the same slots when every branch's sweep `v` filled its slot's height.
const SLOT_ANISOTROPY_MAX: f64 = 1.66;

/// The same for the carrot's forks (seeds 0-7 at deformity 1, up to four forks each): worst
/// 1.758 (seed 1's chart 1), the next 1.594 (seed 7's chart 1). A fork's scale is also capped
/// by what fits its slot's height (`atlas::slot_scale`'s `fits`; the review of 2026-12-25 found
/// lengthened forks pinned at the slot's top), so a long fork keeps texels longer along it; not
/// traced per slot. Open (issue 10).
const CARROT_SLOT_ANISOTROPY_MAX: f64 = 1.79;

#[test]
fn a_branch_takes_its_slot_with_square_texels() {
    // A slot is one size whatever the branch: a short, thick growth once had texels 2-3 times
    // as long around as along. Each branch now takes as much of its slot's height as makes
    // its median texel square (`caps::place_branch_slots`). (The ageing metric's nominal
    // branch takes its slot by the same rule, `shape::surface_metric`; among the built-in
    // presets only the carrot's metric has one,
    // [`the_carrot_metric_measures_its_forks_as_the_skin_maps_them`], and every other slot
    // takes the body's median texel, square.)
    for (id, seed) in [
        ("fuji", 21u64),
        ("granny_smith_growth", 25),
        ("banana", 23),
        ("beefsteak_tomato_misshapen", 37),
        ("orange", 24),
        ("carrot", 0),
        ("carrot", 1),
        ("carrot", 2),
        ("carrot", 3),
        ("carrot", 4),
        ("carrot", 5),
        ("carrot", 6),
        ("carrot", 7),
    ] {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        let lod = &v.lods[0];
        let skin = &lod.indices[..lod.skin_index_count()];
        let mut slots = 0;
        for c in 1..=layout.slots {
            let rect = layout.chart_rect(c);
            let tris: Vec<u32> = skin
                .chunks_exact(3)
                .filter(|t| {
                    let m = t.iter().fold([0.0f32; 2], |m, &i| {
                        let uv = lod.uvs[i as usize];
                        [m[0] + uv[0] / 3.0, m[1] + uv[1] / 3.0]
                    });
                    rect.contains(m)
                })
                .flatten()
                .copied()
                .collect();
            if tris.len() < 3 * 40 {
                continue;
            }
            slots += 1;
            let s = uv_stats(lod, &tris).unwrap();
            let (lo, hi) = tris.iter().fold((f32::MAX, f32::MIN), |(lo, hi), &i| {
                let u = lod.uvs[i as usize][0];
                (lo.min(u), hi.max(u))
            });
            println!("{id} seed {seed} slot {c}: u {lo:.4}..{hi:.4} {s:?}");
            // The slot's full width, which the ageing grid wraps `u` across.
            assert!(
                lo <= rect.u0 + 1e-3 && hi >= rect.u1 - 1e-3,
                "{id} seed {seed} slot {c}: u {lo}..{hi} of {}..{}",
                rect.u0,
                rect.u1
            );
            let most = if id == "carrot" {
                CARROT_SLOT_ANISOTROPY_MAX
            } else {
                SLOT_ANISOTROPY_MAX
            };
            assert!(
                s.anisotropy_median <= most,
                "{id} seed {seed} slot {c}: {s:?}"
            );
        }
        assert!(slots > 0, "{id} seed {seed}: no branch in a slot");
    }
}

#[test]
fn branch_joins_keep_their_uv_triangles_open() {
    // Where a spawned branch (growth, fork, lobe) meets the body, a triangle's corners lie on
    // two charts. Its corners of the other chart once took the mean of the rest, folding over
    // 1 % of a forked carrot's skin onto zero UV area (p99 / median texel density infinite); now
    // each gets its coordinates on its chart's own tube. (What still folds, up to 0.25 %, are
    // triangles along a chart's u seam whose corners clamp onto its edge.)
    for (id, seed) in [
        ("carrot", 0u64),
        ("carrot", 1),
        ("carrot", 2),
        ("granny_smith_growth", 1),
        ("beefsteak_tomato_misshapen", 2),
    ] {
        let sp = presets::builtin(id).unwrap();
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        let lod = &v.lods[0];
        let skin = &lod.indices[..lod.skin_index_count()];
        let (mut folded, mut total) = (0.0f64, 0.0f64);
        for t in skin.chunks_exact(3) {
            let p = [0, 1, 2].map(|k| glam::Vec3::from(lod.positions[t[k] as usize]));
            let q = [0, 1, 2].map(|k| glam::Vec2::from(lod.uvs[t[k] as usize]));
            let area = f64::from((p[1] - p[0]).cross(p[2] - p[0]).length());
            total += area;
            if ((q[1] - q[0]).perp_dot(q[2] - q[0])).abs() < 1e-12 {
                folded += area;
            }
        }
        let s = uv_stats(lod, skin).unwrap();
        println!(
            "{id} seed {seed}: {:.4} % folded, {s:?}",
            100.0 * folded / total
        );
        assert!(
            folded / total < 5e-3,
            "{id} seed {seed}: {folded} of {total}"
        );
        assert!(
            s.density_p99_over_median.is_finite(),
            "{id} seed {seed}: {s:?}"
        );
    }
}

/// Least number of the misshapen tomato's lobes, of seeds 0-15 (every one has a lobe), that
/// must lie in the body's charts at deformity 0.5
/// ([`a_lump_lies_in_its_body_charts_so_lesions_cross_its_join`]): all 16 since `merge_lumps`
/// tries a patch again with more relaxed rings or about the pole when its first try leaves a few
/// triangles flipped (seed 14 kept 1 of 655 flipped and folded before; over seeds 0-63, 0 fold
/// now, 4 did: 14, 16, 46, 52).
const LEAST_05: usize = 16;

/// The same at deformity 1: 16 of 16 (16 before too). Over seeds 0-63, 5 still fold (16, 37,
/// 50, 52, 59; 8 before, 23, 49 and 51 now merge). Each of their lobes' charts spans nearly the
/// item's height (533-948 vertices; 16: y −3 to 55.5 mm of the skin's −11 to 55.5, 52: all of
/// −11 to 49): the branch's tube starts at its body node on the axis with the lobe's radius, so
/// its buried start cap is the nearest sweep surface for skin close to the axis in the stem
/// scar and at the blossom end (islands of its chart lie there). What misfits
/// (each try of `merge_lumps`, 2026-12-25): 16 misfits 1-4 triangles in every try, 1-3 of them
/// flipped (the first try's 2 within 11 mm of the axis in the stem scar, y 51-52 mm); 52 1-232
/// (best: 1 flipped, 3 mm from the axis at the blossom end, polar plane, 2 rings); 37 keeps 2-4
/// triangles past the density limit in every try; 50 and 59 miss by more than `RETRY_MOST` on
/// the first try and get no other: 44 and 11 flipped (at the blossom end, y −11 to −9 mm; in
/// the stem scar, 8 mm from the axis), and 19 and 3 touch islands of the lobe's own chart (18
/// vertices at the blossom end, within 8 mm of the axis; 4 in the stem scar), which count as
/// off its parent's chart (these were the
/// "triangles reaching the pole" of the older note: none of the misfits is a pole triangle).
/// Left in its own slot such a lobe shows at day 20 (512², the item's own base or the
/// species'; seeds 16 and 59): a jagged colour step along its triangle-stepped join, where the
/// merged seed 15 shows none; at day 0 none shows. A lead, not taken
/// (it moves every growth item's skin: 10 golden rows of 6 species): the tube's first section at
/// 0.9 of the lobe's radius (the lobe itself as before) left 3 of seeds 0-127 folded at 1
/// instead of 11, and 0 instead of 2 at 0.5; at 0.3 of it, 14 of seeds 0-63 folded.
const LEAST_1: usize = 16;

#[test]
fn a_lump_lies_in_its_body_charts_so_lesions_cross_its_join() {
    // The misshapen tomato's lobe is a growth, a spawned branch whose join with the body lies
    // somewhere else on every variant, while the ageing texture is the species' own: a lesion
    // on the body stopped dead at the join, and one in the branch's slot at the slot's edges.
    // A lump that projects onto the body without folding now takes the body's charts (the
    // band and caps, whose cuts the ageing grid ties across), so no triangle of it is left in
    // a branch slot. Seed 7 at deformity 1: before, 960 of its LOD 0 skin's corners lay in slot
    // 0. The larger lobe that reads at deformity 0.5 on every seed (size 0.45-0.5, reach 0.85,
    // was 0.36-0.42 and 0.78) folded on 23 of seeds 0-23 at deformity 1 (seed 7: 1764 corners
    // in its slot) while only flips were relaxed out; relaxing the too-dense triangles too
    // (measured on the older lobe) took seeds 100-115 from 2 to 13 of 16 merged at deformity 1
    // and from 11 to 16 at 0.5. Seeds 0-15 before c5f2604's catface: 12 of 16 merged at 0.5,
    // 7 of 16 at 1 (15 and 10 after it). Why the others folded (after the 400 relaxing sweeps,
    // merge_lumps' check on the patch and its two rings): at 1, 1-33 flipped triangles of the 1,400-2,200 around the lobe
    // (seeds 1, 3, 10, 12, 13, 15) and 1-11 triangles past 12x the body's median density
    // (seeds 2, 3, 5, 7, 13, 15; worst 16-1,211x) where the lobe's crease is deeper than the
    // two held rings of body around it can open; at 0.5 one flip (seeds 1, 3, 7) or 13-23x
    // density (seeds 1, 7, 14). Accepting the crease as it is would put flipped or collapsed
    // texels into the body's chart; opening it needs a larger relaxed region (more rings) or
    // the untangling after the charts are placed (`caps::untangle`) to take the few flips left.
    let sp = presets::builtin("beefsteak_tomato_misshapen").unwrap();
    let layout = atlas_layout(&sp).unwrap();
    for (deformity, least) in [(0.5, LEAST_05), (1.0, LEAST_1)] {
        let (mut merged, mut lumps) = (Vec::new(), 0);
        for seed in 0..16 {
            let v = ripe::generate(&sp, seed, deformity).unwrap();
            if !v.malformations.iter().any(|m| m.name == "lobe_growth") {
                continue;
            }
            lumps += 1;
            let in_slot: usize = v
                .lods
                .iter()
                .map(|lod| {
                    lod.indices[..lod.skin_index_count()]
                        .iter()
                        .filter(|&&i| {
                            let uv = lod.uvs[i as usize];
                            (1..=layout.slots).any(|c| layout.chart_rect(c).contains(uv))
                        })
                        .count()
                })
                .sum();
            println!("deformity {deformity} seed {seed}: {in_slot} skin corners in a branch slot");
            if in_slot == 0 {
                merged.push(seed);
            }
        }
        println!("deformity {deformity}: merged {merged:?} of {lumps} lumps");
        assert!(
            merged.len() >= least,
            "deformity {deformity}: {} of {lumps} lumps merged ({merged:?}), at least {least}",
            merged.len()
        );
    }
}

/// Most degrees between a skin tangent and the area-weighted mean `∂p/∂u` of its point's
/// unflipped triangles (each on the vertex's tangent plane), where they agree
/// ([`tangent_faults`]): worst measured 11.2° (the carrot seed 6 at deformity 1, LOD 0; over
/// [`SEEDS`], every preset at 0, 0.5 and 1, every LOD; a `u` seam's two sides share one frame
/// within about 11°, `caps::skin_tangents`), most under 2°; for vertices without UV area, off
/// the frame standing in for theirs, 12.8° (the banana seed 18 at 0). The bar was 90° (only the
/// tangent's side of the triangle's `∂p/∂u`), which every tangent turned 60° about its normal
/// still passed on 16 of 30 preset rows (the review's count); turned 30°, every LOD of every
/// row now fails (14,483-20,981 corners of each LOD 0 skin). At such points a corner must also
/// lie on its own triangle's side of `∂p/∂u`, as the 90° bar asked. Before (seeds 0-29,
/// 2026-12-24): 42.4° (carrot seed 17 at 1, LOD 0), 21.2° (orange seed 9 at 1, LOD 2) and
/// 21.1° (beefsteak seed 22 at 1, LOD 2), each at a vertex with a triangle standing steep to
/// its normal (a fork's crease with the tip cap; a coarse LOD's fold), whose `∂p/∂u`, mostly
/// along the normal, the frame summed before projecting it onto the tangent plane; now each
/// triangle's is projected first (MikkTSpace's order). Six items had one corner past its own
/// sliver's `∂p/∂u` (Fuji seed 17, orange 4 and 10, banana 20, carrot 19, misshapen 28; a
/// `u` seam's sliver square to its neighbours, tipped past 90° by the seam's shared frame),
/// and 58 vertices without UV area lay 20-165° off (the orange seed 4 at 0.5: a fork slot's
/// seam between folds, whose frame came from the flipped triangles; carrot seed 0 at 1: 14
/// with no neighbour frame, which kept the UV transfer's tangent); a seam now shares its frame
/// only where it stays on every triangle's side, and such vertices take the unflipped frames of
/// their chart, the nearest one's where no neighbour has one. A vertex left with no frame at
/// all fails the test.
const TANGENT_ANGLE_MAX: f32 = 20.0;

/// Most corners of unflipped LOD skin triangles, as a share of them, whose tangent frame
/// disagrees with the triangle's UV directions, in one item (every LOD), all at points whose
/// triangles do not agree ([`tangent_faults`]): worst over [`SEEDS`] 0.17 % (the misshapen
/// tomato seed 10 at 1); the carrot has its own rows, [`TANGENT_FAULTS_CARROT`] and
/// [`TANGENT_FAULTS_CARROT_1`]. Before the frames followed the
/// final UVs, per preset and deformity over seeds 0-2 0.02-1.2 % (pear 0.60-0.65 %, carrot at
/// 1 1.2 %), most of them at points whose triangles agree; the bar was then over all of a
/// preset's seeds at one deformity (0.19 % on seeds 0-2, 0.16 % on 0-29 for the carrot at 1).
const TANGENT_FAULTS_MAX: f64 = 0.0020;

/// [`TANGENT_FAULTS_MAX`] for the carrot at deformity 0 and 0.5: worst over [`SEEDS`] 0.30 %
/// (seed 27 at 0.5; 0.23 % before the caps followed each item's own meridians, 0.25 % after
/// them, 0.30 % with the pointed tips of 822bba1), at 0 0.20 % (seed 11).
const TANGENT_FAULTS_CARROT: f64 = 0.0033;

/// [`TANGENT_FAULTS_MAX`] for the carrot at deformity 1: its forks' poles (a fan in a branch's
/// rectangle chart) and clamped seams; worst over [`SEEDS`] 0.49 % (seed 4).
const TANGENT_FAULTS_CARROT_1: f64 = 0.0054;

#[test]
fn every_skin_tangent_runs_along_its_uvs() {
    check_tangents(CI_SEEDS);
}

/// The test above on every seed of [`SEEDS`] (run with `--ignored`).
#[test]
#[ignore = "sweep over 30 seeds, minutes: run with --ignored"]
fn every_skin_tangent_runs_along_its_uvs_over_30_seeds() {
    check_tangents(SEEDS);
}

/// Every LOD skin's tangents of each preset at deformity 0, 0.5 and 1 on `seeds`
/// ([`tangent_faults`]).
fn check_tangents(seeds: std::ops::Range<u64>) {
    // Before: the cap tangents were summed per position, so a cap sector's two edges (one seam
    // whose sides run at the sector's gap angle) shared a frame that pointed off both; LODs
    // simplified from mesh-b kept mesh-b's tangents; vertices `caps::untangle` moved kept the
    // tangents of their folded UVs; at a crease the bitangent sign followed a vertex normal
    // facing away from some of its triangles. Counted the review's way (tangent · ∂p/∂u ≤ 0 on
    // unflipped LOD 0 triangles, seeds 0-2): Granny Smith at 0 121 corners, the carrot at 0.5
    // 123 (59 and 89 before the untangling). Vertices none of whose triangles has UV area (0-57
    // per preset row over 9 items x 3 LODs, 277 in all) kept the UV transfer's tangent, which
    // does not follow the final UVs: 84 of them, in 39 LOD rows, more than 20° off their
    // neighbours' mean (worst 177.5°, the carrot at 1); then they took their neighbours' frame
    // (`caps::skin_tangents`; worst 6.0° on seeds 0-2), and now their chart's nearest
    // unflipped one where no neighbour has one ([`TANGENT_ANGLE_MAX`]).
    let mut report = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        for deformity in [0.0, 0.5, 1.0] {
            let (mut corners, mut faults, mut lonely) = (0usize, 0usize, 0usize);
            let (mut worst, mut lonely_worst, mut worst_share) = (0.0f32, 0.0f32, (0.0f64, 0));
            for seed in seeds.clone() {
                let v = ripe::generate(&sp, seed, deformity).unwrap();
                let (mut item_corners, mut item_faults) = (0usize, 0usize);
                for (l, lod) in v.lods.iter().enumerate() {
                    let r = tangent_faults(lod, &layout, TANGENT_ANGLE_MAX);
                    corners += r.corners;
                    faults += r.faults;
                    item_corners += r.corners;
                    item_faults += r.faults;
                    worst = worst.max(r.worst);
                    lonely += r.lonely;
                    lonely_worst = lonely_worst.max(r.lonely_worst);
                    if r.strict > 0 || r.lonely_strict > 0 || r.unframed > 0 {
                        report.push(format!(
                            "{id} seed {seed} deformity {deformity} LOD {l}: {} corners more \
                             than {TANGENT_ANGLE_MAX}° off their point's mean ∂p/∂u (or with \
                             the wrong w) where its triangles agree, worst {:.1}°; {} of {} \
                             vertices without UV area off the frame standing in for theirs, \
                             worst {:.1}°; {} of them unframed",
                            r.strict,
                            r.worst,
                            r.lonely_strict,
                            r.lonely,
                            r.lonely_worst,
                            r.unframed
                        ));
                    }
                }
                let share = item_faults as f64 / item_corners as f64;
                if share > worst_share.0 {
                    worst_share = (share, seed);
                }
                let bar = match (id, deformity == 1.0) {
                    ("carrot", true) => TANGENT_FAULTS_CARROT_1,
                    ("carrot", false) => TANGENT_FAULTS_CARROT,
                    _ => TANGENT_FAULTS_MAX,
                };
                if share > bar {
                    report.push(format!(
                        "{id} seed {seed} deformity {deformity}: {item_faults} of \
                         {item_corners} corners ({:.3} %)",
                        100.0 * share
                    ));
                }
            }
            println!(
                "{id} deformity {deformity}: {faults} of {corners} corners ({:.3} %; worst item \
                 {:.3} %, seed {}) against their triangle's UV directions; worst {worst:.1}° \
                 off the mean where a point's triangles agree; {lonely} vertices without UV \
                 area, worst {lonely_worst:.1}° off the frame standing in for theirs",
                100.0 * faults as f64 / corners as f64,
                100.0 * worst_share.0,
                worst_share.1
            );
        }
    }
    assert!(report.is_empty(), "tangents off their UVs: {report:#?}");
}

/// Per branch slot of `lod`'s skin with triangles in it: the slot and the median mm per texel
/// along `u` and along `v` at a `size²` texture, weighted by atlas area.
fn slot_texels(lod: &ripe::Mesh, layout: &atlas::Layout, size: u32) -> Vec<(u16, f64, f64)> {
    let skin = &lod.indices[..lod.skin_index_count()];
    let mut out = Vec::new();
    for c in 1..=layout.slots {
        let rect = layout.chart_rect(c);
        let (mut us, mut vs) = (Vec::new(), Vec::new());
        for t in skin.chunks_exact(3) {
            let q = [0, 1, 2].map(|k| glam::Vec2::from(lod.uvs[t[k] as usize]));
            if !rect.contains(((q[0] + q[1] + q[2]) / 3.0).into()) {
                continue;
            }
            let p = [0, 1, 2].map(|k| glam::Vec3::from(lod.positions[t[k] as usize]));
            let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
            let (d1, d2) = (q[1] - q[0], q[2] - q[0]);
            let det = d1.perp_dot(d2);
            let area = f64::from(e1.cross(e2).length());
            if det.abs() < 1e-12 || area <= 0.0 {
                continue;
            }
            let du = (e1 * d2.y - e2 * d1.y) / det;
            let dv = (e2 * d1.x - e1 * d2.x) / det;
            let mm = |d: glam::Vec3| f64::from(d.length()) * 1e3 / f64::from(size);
            // Weighted by atlas area, as the metric's texels are.
            let w = f64::from(det.abs());
            us.push((mm(du), w));
            vs.push((mm(dv), w));
        }
        if us.is_empty() {
            continue;
        }
        out.push((
            c,
            weighted_quantile(&mut us, 0.5),
            weighted_quantile(&mut vs, 0.5),
        ));
    }
    out
}

/// Most the carrot's ageing metric may differ from its skin's forks in mm per texel along a
/// fork (`v`), per slot, as a share of the skin's: worst measured 0.116 (the metric 1.196 mm
/// against the skin's 1.072-1.250 in slots 1-4 at 256², seeds 0-7 at deformity 1). Before the
/// metric took its nominal fork's slot by the skin's rule (what shows of it, from where it leaves
/// the body, lengthened as far as its texels are square or it fills the slot), 1.463 (0.36 off
/// slot 4's): spots on a fork came out 20-25 % short along it.
const CARROT_FORK_V_GAP: f64 = 0.15;

/// The same around a fork (`u`), over every slot's forks at once: worst measured 0.37 (bound 0.40; the
/// metric 1.196 mm against the skin's 0.872; per slot 0.794-1.177). The rule does not set it (a
/// slot's width is its fork's whole turn): the metric's nominal fork (mid radius) is thicker
/// than the median fork at deformity 1, 4 % of it the pointed tips (`shape.tip_taper`, after the
/// UVs: 0.906 without), the rest not traced. Open (issue 10).
const CARROT_FORK_U_GAP: f64 = 0.40;

#[test]
fn the_carrot_metric_measures_its_forks_as_the_skin_maps_them() {
    // Per slot, the skin's forks' median mm per texel (by atlas area, as the metric's texels
    // count) over seeds 0-7 at deformity 1 against the metric's median over the slot.
    let sp = presets::builtin("carrot").unwrap();
    let layout = atlas_layout(&sp).unwrap();
    assert_eq!(
        layout.slots,
        atlas::BRANCH_SLOTS,
        "up to 12 forks: every slot"
    );
    let size = 256;
    let metric = surface_metric(&sp, size).unwrap();
    let mut skin: Vec<(Vec<f64>, Vec<f64>)> = vec![(Vec::new(), Vec::new()); 4];
    for seed in 0..8u64 {
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        for (c, u, w) in slot_texels(&v.lods[0], &layout, size) {
            skin[usize::from(c) - 1].0.push(u);
            skin[usize::from(c) - 1].1.push(w);
        }
    }
    let med = |s: &mut Vec<f64>| {
        s.sort_by(f64::total_cmp);
        s[s.len() / 2]
    };
    let (mut all_u, mut metric_u) = (Vec::new(), 0.0);
    for c in 1..=layout.slots {
        let (su, sv) = &mut skin[usize::from(c) - 1];
        assert!(su.len() >= 3, "slot {c}: {} forks", su.len());
        all_u.extend_from_slice(su);
        let (su, sv) = (med(su), med(sv));
        let rect = layout.chart_rect(c);
        let (mut mu, mut mv) = (Vec::new(), Vec::new());
        for y in 0..size {
            for x in 0..size {
                let uv = [
                    (x as f32 + 0.5) / size as f32,
                    (y as f32 + 0.5) / size as f32,
                ];
                if rect.contains(uv) {
                    let k = (y * size + x) as usize;
                    mu.push(f64::from(metric.mm_per_texel_u[k]));
                    mv.push(f64::from(metric.mm_per_texel_v[k]));
                }
            }
        }
        let (mu, mv) = (med(&mut mu), med(&mut mv));
        metric_u = mu;
        println!("slot {c}: metric {mu:.3} / {mv:.3}, skin {su:.3} / {sv:.3} mm per texel");
        assert!(
            (mv - sv).abs() <= CARROT_FORK_V_GAP * sv,
            "slot {c} along: metric {mv} against the skin's {sv}"
        );
    }
    let su = med(&mut all_u);
    assert!(
        (metric_u - su).abs() <= CARROT_FORK_U_GAP * su,
        "around: metric {metric_u} against the skin's {su}"
    );
}

/// Area-weighted median texel density (UV area over surface area) of `lod`'s skin triangles
/// whose UV centroid lies in `rect`, or `None` where none has both areas.
fn median_density(lod: &ripe::Mesh, rect: &atlas::ChartRect) -> Option<f64> {
    median_density_where(lod, |m| rect.contains(m))
}

/// [`median_density`] over the triangles whose UV centroid passes `keep`.
fn median_density_where(lod: &ripe::Mesh, keep: impl Fn([f32; 2]) -> bool) -> Option<f64> {
    let skin = &lod.indices[..lod.skin_index_count()];
    let mut s: Vec<(f64, f64)> = Vec::new();
    for t in skin.chunks_exact(3) {
        let q = [0, 1, 2].map(|k| glam::Vec2::from(lod.uvs[t[k] as usize]));
        if !keep(((q[0] + q[1] + q[2]) / 3.0).into()) {
            continue;
        }
        let p = [0, 1, 2].map(|k| glam::Vec3::from(lod.positions[t[k] as usize]));
        let area = f64::from((p[1] - p[0]).cross(p[2] - p[0]).length());
        let uv_area = f64::from((q[1] - q[0]).perp_dot(q[2] - q[0]).abs());
        if area > 0.0 && uv_area > 0.0 {
            s.push((uv_area / area, area));
        }
    }
    (!s.is_empty()).then(|| weighted_quantile(&mut s, 0.5))
}

/// Least a spawned branch's median texel density in its slot may be, as a share of the body's
/// (LOD 0 skin at deformity 1): issue 10's p99 / median density of 3 read both ways.
const BRANCH_DENSITY_GOAL: f64 = 1.0 / 3.0;

/// Where branches miss [`BRANCH_DENSITY_GOAL`]: the least share over [`SEEDS`] at deformity 1
/// (2026-12-25, seed and chart) less about a tenth. Banana 0.424 (s25; its twin finger in a
/// slot 0.20 by 0.59 of the atlas above its caps, `atlas::Layout::with_branches`, against
/// 0.216 in the strip's quarter, 0.16 by 0.2), carrot 0.255 (s2; its four slots keep the
/// strip's quarters: at its nominal fork's 1.59 times as long as round no room of the atlas
/// gives four of them wider square slots). Granny Smith (1.000, s21: the piece its merged
/// growth left in its slot, scaled up the same both ways, `caps::place_branch_slots`; 0.257
/// before), Fuji (0.378, s21's twin fruit in a slot 0.375 wide against 0.34; 0.310 before),
/// Granny Smith's growth (0.391, s25), the orange and the misshapen tomato (1.39 and 1.06: a
/// slot the width of their lumps' girth at the body's scale above their caps) meet the goal.
/// Before the per-species slots (4 of 0.18 of the strip each): Granny Smith 0.057, its growth
/// 0.087, Fuji 0.069, orange 0.115, misshapen 0.152. Open for the carrot (issue 10).
const BRANCH_DENSITY_GAPS: [(&str, f64); 2] = [("banana", 0.39), ("carrot", 0.229)];

/// Items the CI's density check adds to [`CI_SEEDS`] (deformity 1): the worst branches of
/// [`SEEDS`] where they are not among the CI's seeds (each fails its row on the strip's slots:
/// banana 0.216, Fuji 0.310, Granny Smith 0.257).
const CI_BRANCH_ITEMS: [(&str, u64); 3] = [("banana", 25), ("fuji", 21), ("granny_smith", 21)];

#[test]
fn a_branch_keeps_its_texel_density_near_the_bodys() {
    check_branch_density(CI_SEEDS, &CI_BRANCH_ITEMS);
}

/// The test above on every seed of [`SEEDS`] (run with `--ignored`).
#[test]
#[ignore = "sweep over 30 seeds, minutes: run with --ignored"]
fn a_branch_keeps_its_texel_density_near_the_bodys_over_30_seeds() {
    check_branch_density(SEEDS, &[]);
}

/// Every preset's branch slots at deformity 1 on `seeds` and the `extra` items: each slot's
/// median density at least [`BRANCH_DENSITY_GOAL`] of the body's (the band and caps), or its
/// species' row.
fn check_branch_density(seeds: std::ops::Range<u64>, extra: &[(&str, u64)]) {
    let mut report = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let layout = atlas_layout(&sp).unwrap();
        let least = BRANCH_DENSITY_GAPS
            .iter()
            .find(|g| g.0 == id)
            .map_or(BRANCH_DENSITY_GOAL, |g| g.1);
        let more = extra.iter().filter(|e| e.0 == id).map(|e| e.1);
        for seed in seeds.clone().chain(more) {
            let v = ripe::generate(&sp, seed, 1.0).unwrap();
            let lod = &v.lods[0];
            let b = median_density_where(lod, |m| {
                layout
                    .chart_at(m)
                    .is_some_and(|c| c == 0 || atlas::CAP_CHARTS.contains(&c))
            })
            .unwrap();
            for c in 1..=layout.slots {
                let Some(d) = median_density(lod, &layout.chart_rect(c)) else {
                    continue;
                };
                println!(
                    "{id} seed {seed} slot {c}: density {:.4} of the body's",
                    d / b
                );
                if d / b < least {
                    report.push(format!(
                        "{id} seed {seed} slot {c}: {:.4} of the body's density (at least {least})",
                        d / b
                    ));
                }
            }
        }
    }
    assert!(report.is_empty(), "sparse branch texels: {report:#?}");
}
