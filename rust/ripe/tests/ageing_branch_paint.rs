//! A spawned branch's skin (a growth, a twin fruit, a tomato's lobe, a carrot's fork) wears the
//! body's paint where it joins the body: measured on generated items, their day-0 base albedo
//! sampled at the LOD 0 skin's UVs on each side of the join.

use ripe::presets;
use ripe::stages::atlas;

/// The texture edge the join is measured at.
const SIZE: u32 = 256;
/// How far from the join (mm, to the other side's nearest vertex) a triangle counts.
const BAND_MM: f32 = 3.0;

/// One side of a join: area-weighted mean sRGB (0–1, each triangle's mean over 10 points inside
/// it) and the standard deviation of the luma at the triangles' centroids.
#[derive(Debug, Clone, Copy)]
struct Side {
    rgb: [f64; 3],
    luma_sd: f64,
    area_mm2: f64,
}

/// The join of one item: the body side and the branch side within [`BAND_MM`] of it.
#[derive(Debug, Clone, Copy)]
struct Join {
    body: Side,
    branch: Side,
}

impl Join {
    /// Largest difference of the sides' mean sRGB channels, in 0–255 steps.
    fn rgb_gap(&self) -> f64 {
        (0..3)
            .map(|c| (self.body.rgb[c] - self.branch.rgb[c]).abs() * 255.0)
            .fold(0.0, f64::max)
    }

    /// CIE76 ΔE between the sides' mean colours.
    fn delta_e(&self) -> f64 {
        let (a, b) = (lab(self.body.rgb), lab(self.branch.rgb));
        let d = [0, 1, 2].map(|k| a[k] - b[k]);
        (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
    }
}

/// CIE L*a*b* (D65) of an sRGB colour in `[0, 1]`.
fn lab(rgb: [f64; 3]) -> [f64; 3] {
    let lin = rgb.map(|c| {
        if c <= 0.04045 {
            c / 12.92
        } else {
            libm::pow((c + 0.055) / 1.055, 2.4)
        }
    });
    let x = (0.4124 * lin[0] + 0.3576 * lin[1] + 0.1805 * lin[2]) / 0.95047;
    let y = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
    let z = (0.0193 * lin[0] + 0.1192 * lin[1] + 0.9505 * lin[2]) / 1.08883;
    let f = |t: f64| {
        if t > 0.008856 {
            libm::cbrt(t)
        } else {
            7.787 * t + 16.0 / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// Bilinear sample of an RGBA8 `SIZE²` albedo at atlas `uv` (texel centres at `(k + ½) / SIZE`).
fn sample(albedo: &[u8], uv: [f32; 2]) -> [f64; 3] {
    let s = SIZE as usize;
    let x = (f64::from(uv[0]) * s as f64 - 0.5).clamp(0.0, s as f64 - 1.0);
    let y = (f64::from(uv[1]) * s as f64 - 0.5).clamp(0.0, s as f64 - 1.0);
    let (x0, y0) = (x.floor() as usize, y.floor() as usize);
    let (x1, y1) = ((x0 + 1).min(s - 1), (y0 + 1).min(s - 1));
    let (fx, fy) = (x - x0 as f64, y - y0 as f64);
    let at = |x: usize, y: usize, c: usize| f64::from(albedo[(y * s + x) * 4 + c]) / 255.0;
    [0, 1, 2].map(|c| {
        let lo = at(x0, y0, c) * (1.0 - fx) + at(x1, y0, c) * fx;
        let hi = at(x0, y1, c) * (1.0 - fx) + at(x1, y1, c) * fx;
        lo * (1.0 - fy) + hi * fy
    })
}

/// A skin triangle: in a branch slot or not, its centroid (mm), UV centroid, area (mm²) and
/// corners.
type Tri = (bool, [f32; 3], [f32; 2], f32, [u32; 3]);

/// Whether an atlas point lies in one of `layout`'s branch slots.
fn in_slot(layout: &atlas::Layout, uv: [f32; 2]) -> bool {
    (1..=layout.slots).any(|c| layout.chart_rect(c).contains(uv))
}

/// The join of item `seed` of `id` at `deformity`, or `None` when it has no branch skin.
fn join(id: &str, seed: u64, deformity: f32, albedo: &[u8]) -> Option<Join> {
    let sp = presets::builtin(id).unwrap();
    let v = ripe::generate(&sp, seed, deformity).unwrap();
    join_on(
        &ripe::stages::shape::atlas_layout(&sp).unwrap(),
        &v.lods[0],
        albedo,
    )
}

/// The join of an item's LOD 0 mesh `lod` painted with `albedo`.
fn join_on(layout: &atlas::Layout, lod: &ripe::Mesh, albedo: &[u8]) -> Option<Join> {
    let skin = &lod.indices[..lod.skin_index_count()];
    // Per triangle: branch or body, centroid (mm), UV centroid, area (mm²), corners.
    let tris: Vec<Tri> = skin
        .chunks_exact(3)
        .map(|t| {
            let p = [0, 1, 2].map(|k| lod.positions[t[k] as usize].map(|x| x * 1e3));
            let q = [0, 1, 2].map(|k| lod.uvs[t[k] as usize]);
            let c = [0, 1, 2].map(|a| (p[0][a] + p[1][a] + p[2][a]) / 3.0);
            let m = [0, 1].map(|a| (q[0][a] + q[1][a] + q[2][a]) / 3.0);
            let e1 = [0, 1, 2].map(|a| p[1][a] - p[0][a]);
            let e2 = [0, 1, 2].map(|a| p[2][a] - p[0][a]);
            let cr = [
                e1[1] * e2[2] - e1[2] * e2[1],
                e1[2] * e2[0] - e1[0] * e2[2],
                e1[0] * e2[1] - e1[1] * e2[0],
            ];
            let area = 0.5 * (cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]).sqrt();
            (in_slot(layout, m), c, m, area, [t[0], t[1], t[2]])
        })
        .collect();
    if !tris.iter().any(|t| t.0) {
        return None;
    }
    // Each side's vertices (mm), hashed into cells of BAND_MM.
    let key = |p: [f32; 3]| p.map(|x| (x / BAND_MM).floor() as i32);
    let mut cells: [std::collections::HashMap<[i32; 3], Vec<[f32; 3]>>; 2] = Default::default();
    for t in &tris {
        for &k in &t.4 {
            let p = lod.positions[k as usize].map(|x| x * 1e3);
            cells[usize::from(t.0)].entry(key(p)).or_default().push(p);
        }
    }
    let near = |side: usize, c: [f32; 3]| -> bool {
        let k = key(c);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(ps) = cells[side].get(&[k[0] + dx, k[1] + dy, k[2] + dz]) {
                        if ps.iter().any(|p| {
                            let d = [0, 1, 2].map(|a| p[a] - c[a]);
                            d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < BAND_MM * BAND_MM
                        }) {
                            return true;
                        }
                    }
                }
            }
        }
        false
    };
    let side = |branch: bool| -> Side {
        let (mut sum, mut sq, mut luma, mut w) = ([0.0f64; 3], 0.0f64, 0.0f64, 0.0f64);
        for t in tris.iter().filter(|t| t.0 == branch) {
            if !near(usize::from(!branch), t.1) {
                continue;
            }
            let c = sample(albedo, t.2);
            let a = f64::from(t.3);
            let y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
            // The mean over the triangle: 10 points of a barycentric lattice inside it (a few
            // centroids alone on a small branch are a few lenticels, hit or missed).
            let q = t.4.map(|k| lod.uvs[k as usize]);
            let mut m = [0.0f64; 3];
            for (b0, b1) in (0..4).flat_map(|i| (0..4 - i).map(move |j| (i, j))) {
                let (w0, w1) = ((b0 as f32 + 0.5) / 4.5, (b1 as f32 + 0.5) / 4.5);
                let w2 = 1.0 - w0 - w1;
                let uv = [0, 1].map(|x| w0 * q[0][x] + w1 * q[1][x] + w2 * q[2][x]);
                let c = sample(albedo, uv);
                for k in 0..3 {
                    m[k] += c[k] / 10.0;
                }
            }
            for k in 0..3 {
                sum[k] += a * m[k];
            }
            luma += a * y;
            sq += a * y * y;
            w += a;
        }
        let w1 = w.max(1e-12);
        let mean = luma / w1;
        Side {
            rgb: sum.map(|s| s / w1),
            luma_sd: (sq / w1 - mean * mean).max(0.0).sqrt(),
            area_mm2: w,
        }
    };
    Some(Join {
        body: side(false),
        branch: side(true),
    })
}

fn base_albedo(id: &str) -> Vec<u8> {
    prepared(id).base().albedo.clone()
}

fn prepared(id: &str) -> std::sync::Arc<ripe::PreparedAgeing> {
    let sp = presets::builtin(id).unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    ripe::PreparedAgeing::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap()
}

/// Item `seed` of `id` at `deformity`: its join painted with the species' base and with its own
/// ([`ripe::PreparedAgeing::item_base`]), and its branch joins.
fn both_joins(
    prep: &ripe::PreparedAgeing,
    id: &str,
    seed: u64,
    deformity: f32,
) -> (
    Option<Join>,
    Option<Join>,
    Vec<ripe::stages::ageing::base::BranchJoin>,
) {
    let sp = presets::builtin(id).unwrap();
    let v = ripe::generate(&sp, seed, deformity).unwrap();
    let joins = prep.branch_joins(&v.lods[0]);
    let own = prep.item_base(&joins).unwrap();
    let layout = ripe::stages::shape::atlas_layout(&sp).unwrap();
    (
        join_on(&layout, &v.lods[0], &prep.base().albedo),
        join_on(&layout, &v.lods[0], &own.albedo),
        joins,
    )
}

/// The items the join is measured on: every species with spawned branches, seeds 11–13 and 21
/// at deformity 1.
const ITEMS: [&str; 5] = [
    "fuji",
    "granny_smith",
    "granny_smith_growth",
    "beefsteak_tomato_misshapen",
    "carrot",
];

/// The items whose branch lies in a slot at deformity 1 among seeds 11-13 and 21 (Fuji s21, its
/// twin fruit; Granny Smith s21; carrot s11-s13) and the other such seeds of Fuji and Granny
/// Smith among 0-31 whose branch joins near the species' join `v` (Fuji s31, ΔE 3.3 on its own
/// base, 0.5 on the species': its small growth grows on its large one and keeps the species'
/// paint, [`ripe::stages::ageing::base::BranchJoin::on_branch`]; Granny Smith s14, s18, s25), the
/// growth variety's s25 (ΔE 9.1 on its own base at 7fea72d, 0.6 at 4c49186), and an orange's
/// navel (s11). Fuji s7 and s18, whose growths join at body `v` 0.97
/// and 0.06 (past the species' join `v` 0.5, where the body's paint is another), are held to
/// ceilings of their own ([`KNOWN_JOINS`]).
const JOINS: [(&str, u64); 10] = [
    ("fuji", 21),
    ("fuji", 31),
    ("granny_smith", 14),
    ("granny_smith", 18),
    ("granny_smith", 21),
    ("granny_smith", 25),
    ("granny_smith_growth", 25),
    ("orange", 11),
    ("carrot", 11),
    ("carrot", 13),
];

/// Joins the species' one base texture cannot match, each with the most ΔE its own base
/// ([`ripe::PreparedAgeing::item_base`]) may show (measured 2026-12-25 plus 0.5): Fuji s7 (0.6;
/// 9.8 on the species' base, 21.0 before the branch slots took the body's paint) and s18 (1.0;
/// 23.8 on the species' base: its growth joins at the calyx end, body `v` 0.04, where the body
/// is yellower than at the species' join `v`).
const KNOWN_JOINS: [(&str, u64, f64); 2] = [("fuji", 7, 1.1), ("fuji", 18, 1.5)];

#[test]
fn a_branch_wears_the_bodys_colour_where_it_joins() {
    // Before the branch slots took the body's paint at its join: Fuji s21 ΔE 16.9, s31 13.8,
    // Granny Smith 5.1-6.4 (the slot's gradient from the stem end's green and yellow, no
    // stripes, a blush of its own). The species' base still holds them (within 5); each item's
    // own base holds them and the joins it alone can match.
    let mut preps = std::collections::HashMap::new();
    for (id, seed) in JOINS {
        let prep = preps.entry(id).or_insert_with(|| prepared(id));
        let (shared, own, _) = both_joins(prep, id, seed, 1.0);
        // The species' base within 5.0, but for Fuji s21's twin, held at its own 5.2 (measured
        // 5.1; 4.9 before the species' slots widened 2.1 times, a17685c: its slot's texels, the
        // body's median size, now span about its girth, and its noise is sampled on that). Its
        // own base shows 0.5.
        let species_most = if (id, seed) == ("fuji", 21) { 5.2 } else { 5.0 };
        for (which, j, most) in [("species'", shared, species_most), ("own", own, 5.0)] {
            let j = j.expect("the item has a branch in a slot");
            assert!(
                j.delta_e() <= most && j.body.area_mm2 > 10.0 && j.branch.area_mm2 > 10.0,
                "{id} s{seed}, {which} base: ΔE {:.1} across the join ({} body side {:?}, branch side {:?})",
                j.delta_e(),
                BAND_MM,
                j.body,
                j.branch
            );
        }
    }
    for (id, seed, most) in KNOWN_JOINS {
        let prep = preps.entry(id).or_insert_with(|| prepared(id));
        let (shared, own, joins) = both_joins(prep, id, seed, 1.0);
        let (shared, own) = (shared.unwrap(), own.unwrap());
        assert!(
            // Against twice its own ΔE (not twice the ceiling): in the species' wider slots
            // (2026-12-25) s7's join on the species' base fell from 9.8 to 3.5.
            own.delta_e() <= most && shared.delta_e() > 2.0 * own.delta_e(),
            "{id} s{seed}: ΔE {:.1} across the join on its own base (at most {most}), {:.1} on \
             the species' ({joins:?})",
            own.delta_e(),
            shared.delta_e()
        );
    }
}

#[test]
fn a_twin_keeps_the_bodys_spread_of_luma() {
    // Fuji s21's twin fruit at its join: luma sd 0.068 on its own base against the body's 0.066
    // there (the species' base: 0.015, a flat salmon patch, its blush at its ring mean and its
    // streaks' noise at their mean), and ΔE 0.2.
    let prep = prepared("fuji");
    let (_, own, _) = both_joins(&prep, "fuji", 21, 1.0);
    let own = own.unwrap();
    assert!(
        own.branch.luma_sd >= 0.75 * own.body.luma_sd,
        "Fuji s21's twin on its own base: luma sd {:.3} against the body's {:.3}",
        own.branch.luma_sd,
        own.body.luma_sd
    );
    assert!(own.delta_e() <= 1.0, "ΔE {:.1}", own.delta_e());
}

#[test]
fn an_item_without_a_branch_keeps_the_species_base() {
    // Deformity 0: no spawned branch, so no join and the shared maps themselves (the same
    // allocation: same bytes, no copy); and an item with one repaints its slots only.
    let prep = prepared("fuji");
    let sp = presets::builtin("fuji").unwrap();
    let plain = ripe::generate(&sp, 7, 0.0).unwrap();
    assert!(prep.branch_joins(&plain.lods[0]).is_empty());
    let shared = prep.item_base_for_mesh(&plain.lods[0]).unwrap();
    assert!(std::ptr::eq(&*shared, prep.base()));
    let grown = ripe::generate(&sp, 18, 1.0).unwrap();
    let joins = prep.branch_joins(&grown.lods[0]);
    assert_eq!(joins.iter().map(|j| j.slot).collect::<Vec<_>>(), [1]);
    let own = prep.item_base(&joins).unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
    let grid = ripe::stages::ageing::grid::Grid::new(&metric).unwrap();
    let mut changed = 0;
    for i in 0..grid.len() {
        if own.albedo[i * 4..i * 4 + 4] != prep.base().albedo[i * 4..i * 4 + 4] {
            changed += 1;
            let c = grid.chart[i];
            assert!(
                c == 1 || c == ripe::stages::ageing::grid::NO_CHART,
                "texel {i} of chart {c} changed"
            );
        }
    }
    assert!(changed > 500, "{changed} texels repainted");
    // The preparation's cached paint (built on its first item) paints the same bytes as a
    // fresh render.
    let direct = ripe::stages::ageing::base::render_item(
        &sp.ageing.base,
        &grid,
        32767.0 / sp.ageing.height_scale_mm,
        &ripe::Limits::default(),
        prep.base(),
        &joins,
    )
    .unwrap();
    assert!(
        direct == *own,
        "the cached item paint differs from a fresh one"
    );
    // Bad joins: a slot or texel the grid lacks.
    let mut bad = joins.clone();
    bad[0].slot = 0;
    assert!(prep.item_base(&bad).is_err());
    let mut bad = joins.clone();
    bad[0].texel = u32::MAX;
    let err = prep.item_base(&bad).unwrap_err().to_string();
    assert!(err.contains("joins"), "{err}");
}

#[test]
fn an_items_own_base_ages_live_as_baked() {
    let sp = presets::builtin("fuji").unwrap();
    let v = ripe::generate(&sp, 18, 1.0).unwrap();
    let size = 64;
    let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
    let prep = ripe::PreparedAgeing::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap();
    let base = prep.item_base_for_mesh(&v.lods[0]).unwrap();
    assert!(!std::ptr::eq(&*base, prep.base()));
    let bake = ripe::Bake::from_prepared_with_base(&prep, 18, base.clone()).unwrap();
    let mut live = ripe::AgeingManager::from_prepared_with_base(&prep, 18, base.clone()).unwrap();
    assert_eq!(live.albedo(), &base.albedo[..], "day 0 is the item's base");
    let n = (size * size) as usize;
    let (mut a, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
    for t in [0.0f32, 3.0, 9.5] {
        live.seek(t).unwrap();
        bake.composite(live.sim_time(), &mut a, &mut h).unwrap();
        assert_eq!(live.albedo(), &a[..], "albedo at day {t}");
        assert_eq!(live.height(), &h[..], "height at day {t}");
    }
    // The same through the species-level constructors.
    let b2 = ripe::Bake::new_for_item(&sp, 18, size, &v.lods[0]).unwrap();
    assert_eq!(b2.base_albedo(), &base.albedo[..]);
    let m2 = ripe::AgeingManager::new_for_item(&sp, 18, size, &v.lods[0]).unwrap();
    assert_eq!(m2.base().albedo, base.albedo);
    // A base of another size is refused.
    let err = ripe::Bake::from_prepared_with_base(&prep, 18, prep_base_of(&sp, 128)).unwrap_err();
    assert!(err.to_string().contains("base"), "{err}");
}

fn prep_base_of(
    sp: &ripe::Species,
    size: u32,
) -> std::sync::Arc<ripe::stages::ageing::base::BaseMaps> {
    let metric = ripe::stages::shape::surface_metric(sp, size).unwrap();
    let prep = ripe::PreparedAgeing::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap();
    std::sync::Arc::new(prep.base().clone())
}

#[test]
fn every_branch_slot_has_the_bodys_mean_colour_at_the_join() {
    // Per species, each branch slot's mean base colour against the body's around its join `v`
    // (texels within 0.05 of it): a slot is the body's skin there, not a gradient of its own.
    use ripe::stages::ageing::grid::{Grid, NO_CHART};
    use ripe::stages::ageing::spec::{BaseTexture, DEFAULT_BRANCH_V};
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let BaseTexture::Procedural { branch_v, .. } = &sp.ageing.base else {
            continue;
        };
        let at = branch_v.unwrap_or(DEFAULT_BRANCH_V);
        let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
        let grid = Grid::new(&metric).unwrap();
        let albedo = base_albedo(id);
        let mean = |keep: &dyn Fn(usize) -> bool| {
            let (mut sum, mut n) = ([0.0f64; 3], 0usize);
            for i in (0..grid.len()).filter(|&i| keep(i)) {
                for c in 0..3 {
                    sum[c] += f64::from(albedo[i * 4 + c]) / 255.0;
                }
                n += 1;
            }
            sum.map(|s| s / n.max(1) as f64)
        };
        let slots = 1..=atlas::BRANCH_SLOTS as u8;
        let ring = mean(&|i| {
            let c = grid.chart[i];
            c != NO_CHART
                && !slots.contains(&c)
                && grid.is_owned(i)
                && (grid.local_uv(i).1 - at).abs() <= 0.05
        });
        // The species' own slots (the rest of the strip is no chart).
        for c in 1..=metric.layout.slots as u8 {
            let slot = mean(&|i| grid.chart[i] == c);
            let j = Join {
                body: Side {
                    rgb: ring,
                    luma_sd: 0.0,
                    area_mm2: 0.0,
                },
                branch: Side {
                    rgb: slot,
                    luma_sd: 0.0,
                    area_mm2: 0.0,
                },
            };
            assert!(
                j.delta_e() <= 3.0,
                "{id} slot {c}: ΔE {:.1} from the body at v {at} (body {ring:?}, slot {slot:?})",
                j.delta_e()
            );
        }
    }
}

#[test]
#[ignore = "prints the join colours of every branch item; run with --ignored --nocapture"]
fn print_join_colours() {
    let seeds: Vec<u64> = match std::env::var("JOIN_SEEDS") {
        Ok(n) => (0..n.parse().unwrap()).collect(),
        Err(_) => vec![11, 12, 13, 21],
    };
    let all: Vec<&str> = presets::ids().collect();
    let ids: Vec<&str> = if std::env::var("JOIN_ALL").is_ok() {
        all
    } else {
        ITEMS.to_vec()
    };
    for id in ids {
        let albedo = base_albedo(id);
        if let Ok(dir) = std::env::var("JOIN_PPM") {
            let mut f = format!("P6 {SIZE} {SIZE} 255\n").into_bytes();
            // Rows top-down as v decreases, so the body's root sits at the bottom.
            for y in (0..SIZE as usize).rev() {
                for x in 0..SIZE as usize {
                    let i = y * SIZE as usize + x;
                    f.extend_from_slice(&albedo[i * 4..i * 4 + 3]);
                }
            }
            std::fs::write(format!("{dir}/{id}.ppm"), f).unwrap();
        }
        for &seed in &seeds {
            match join(id, seed, 1.0, &albedo) {
                None => println!("{id} s{seed}: no branch"),
                Some(j) => println!(
                    "{id} s{seed}: dE {:.1} gap {:.0}/255 body {:?} sd {:.3} ({:.0} mm2) branch {:?} sd {:.3} ({:.0} mm2)",
                    j.delta_e(),
                    j.rgb_gap(),
                    j.body.rgb.map(|c| (c * 255.0).round()),
                    j.body.luma_sd,
                    j.body.area_mm2,
                    j.branch.rgb.map(|c| (c * 255.0).round()),
                    j.branch.luma_sd,
                    j.branch.area_mm2,
                ),
            }
        }
    }
}

#[test]
#[ignore = "prints each item's join with the species' base and its own; run with --ignored --nocapture"]
fn print_item_joins() {
    let n: u64 = std::env::var("JOIN_SEEDS").map_or(32, |n| n.parse().unwrap());
    let d: f32 = std::env::var("JOIN_DEFORMITY").map_or(1.0, |d| d.parse().unwrap());
    let ids: Vec<String> = std::env::var("JOIN_IDS").map_or_else(
        |_| ITEMS.iter().map(|s| s.to_string()).collect(),
        |s| s.split(',').map(str::to_string).collect(),
    );
    for id in &ids {
        let prep = prepared(id);
        for seed in 0..n {
            let (shared, own, joins) = both_joins(&prep, id, seed, d);
            let (Some(a), Some(b)) = (shared, own) else {
                continue;
            };
            let js: Vec<String> = joins
                .iter()
                .map(|j| {
                    format!(
                        "slot {} u {:.2} v {:.2} r {:.1} root {:.1}{}",
                        j.slot,
                        j.u,
                        j.v,
                        j.radius_mm,
                        j.root_mm,
                        if j.on_branch { " on a branch" } else { "" }
                    )
                })
                .collect();
            println!(
                "{id} s{seed}: dE {:.1} -> {:.1}  luma sd body {:.3} branch {:.3} -> {:.3}  [{}]",
                a.delta_e(),
                b.delta_e(),
                b.body.luma_sd,
                a.branch.luma_sd,
                b.branch.luma_sd,
                js.join("; ")
            );
        }
    }
}

#[test]
fn the_join_v_is_validated_by_json_path() {
    use ripe::stages::ageing::spec::BaseTexture;
    for bad in [-0.1f32, 1.5, f32::NAN] {
        let mut spec = presets::builtin("fuji").unwrap().ageing;
        if let BaseTexture::Procedural { branch_v, .. } = &mut spec.base {
            *branch_v = Some(bad);
        }
        let mut v = ripe::stages::validate::Validator::new();
        v.field("ageing", |v| spec.validate(v, &ripe::Limits::default()));
        let errs: Vec<String> = v.errors().iter().map(|e| e.to_string()).collect();
        assert!(
            errs.iter().any(|e| e.starts_with("ageing.base.branch_v:")),
            "{bad}: {errs:?}"
        );
    }
    // And from the JSON text, with its path.
    let text = presets::BUILTIN
        .iter()
        .find(|(id, _)| *id == "granny_smith")
        .unwrap()
        .1
        .replace("\"branch_v\": 0.93", "\"branch_v\": 2");
    assert!(text.contains("\"branch_v\": 2"));
    let err = ripe::Species::from_json(&text).unwrap_err().to_string();
    assert!(err.contains("ageing.base.branch_v"), "{err}");
}

#[test]
#[ignore = "times an item's own base against the species' base render; run with --ignored --nocapture"]
fn time_item_base() {
    use ripe::stages::ageing::{base, grid::Grid};
    for (id, seed) in [("fuji", 18u64), ("fuji", 21), ("carrot", 13)] {
        let sp = presets::builtin(id).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
        let grid = Grid::new(&metric).unwrap();
        let prep = prepared(id);
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        let units = 32767.0 / sp.ageing.height_scale_mm;
        let lim = ripe::Limits::default();
        let median = |f: &dyn Fn()| {
            let mut t: Vec<f64> = (0..7)
                .map(|_| {
                    let s = std::time::Instant::now();
                    f();
                    s.elapsed().as_secs_f64() * 1e3
                })
                .collect();
            t.sort_by(f64::total_cmp);
            t[3]
        };
        let shared = median(&|| {
            base::render(&sp.ageing.base, &grid, units, &lim).unwrap();
        });
        let joins = median(&|| {
            prep.branch_joins(&v.lods[0]);
        });
        let j = prep.branch_joins(&v.lods[0]);
        let own = median(&|| {
            prep.item_base(&j).unwrap();
        });
        println!(
            "{id} s{seed} {SIZE}²: species' base {shared:.1} ms, joins {joins:.1} ms, item's base {own:.1} ms ({} slots); the species' item paint cache {} KiB",
            j.len(),
            base::ItemPaint::new(&sp.ageing.base, &grid).heap_bytes() / 1024
        );
    }
}

/// Steps in a branch's paint between texels that are neighbours on the item's surface, measured
/// on its LOD 0 mesh: pairs of skin vertices at one position (within 0.05 mm) with UVs apart,
/// each side's colour the per-channel median of the texels within 2 of its UV in its own chart.
#[derive(Debug, Default, Clone, Copy)]
struct Steps {
    /// Mean and largest ΔE across the branch chart's own `u` seam (turn 0 against turn 1):
    /// pairs whose texels lie in the chart's first and last two columns (copies of the closed
    /// tip's point, in other columns of its last row, are what `tip` measures).
    u_seam: (f64, f64, usize),
    /// Largest excess, over those pairs, of a pair's step past the 95th percentile of the
    /// same measure at the chart's interior columns on the pair's rows ([`virtual_seams`]).
    u_seam_excess: f64,
    /// Mean and largest ΔE across the seam where the branch meets the body.
    join: (f64, f64, usize),
    /// Mean and largest ΔE between texels on the branch's last rows (its tip, within 3 mm of
    /// its end on the mesh) and the tip's mean.
    tip: (f64, f64, usize),
}

fn steps_on(grid: &ripe::stages::ageing::grid::Grid, lod: &ripe::Mesh, albedo: &[u8]) -> Steps {
    use ripe::stages::ageing::grid::NO_CHART;
    let s = grid.size as usize;
    let slot = |c: u8| (1..=atlas::BRANCH_SLOTS as u8).contains(&c);
    // The colour (Lab) of the texels within 2 of atlas `uv` in the chart there.
    let patch = |uv: [f32; 2]| -> Option<([f64; 3], u8)> {
        let t = grid.texel_at(uv[0].clamp(0.0, 1.0), uv[1].clamp(0.0, 1.0))?;
        let c = grid.chart[t];
        let body = |k: u8| k != NO_CHART && !slot(k);
        let same = |k: u8| if slot(c) { k == c } else { body(k) };
        let (x, y) = ((t % s) as i64, (t / s) as i64);
        // Per channel, the median of those texels: a lenticel or two in the patch (a dot
        // here and none across the seam) does not move it.
        let mut ch: [Vec<f64>; 3] = Default::default();
        for dy in -2..=2i64 {
            for dx in -2..=2i64 {
                let (xx, yy) = (x + dx, y + dy);
                if xx < 0 || yy < 0 || xx >= s as i64 || yy >= s as i64 {
                    continue;
                }
                let i = yy as usize * s + xx as usize;
                if !same(grid.chart[i]) {
                    continue;
                }
                for (k, c) in ch.iter_mut().enumerate() {
                    c.push(f64::from(albedo[i * 4 + k]) / 255.0);
                }
            }
        }
        if ch[0].is_empty() {
            return None;
        }
        let rgb = ch.map(|mut c| {
            c.sort_by(f64::total_cmp);
            c[c.len() / 2]
        });
        Some((lab(rgb), c))
    };
    let de = |a: [f64; 3], b: [f64; 3]| {
        ((a[0] - b[0]) * (a[0] - b[0])
            + (a[1] - b[1]) * (a[1] - b[1])
            + (a[2] - b[2]) * (a[2] - b[2]))
            .sqrt()
    };
    let skin = &lod.indices[..lod.skin_index_count()];
    let mut used = vec![false; lod.positions.len()];
    for &k in skin {
        used[k as usize] = true;
    }
    let verts: Vec<usize> = (0..lod.positions.len()).filter(|&k| used[k]).collect();
    let cell = |p: [f32; 3]| p.map(|x| (x * 1e3 / 0.05).floor() as i64);
    let mut cells: std::collections::HashMap<[i64; 3], Vec<usize>> = Default::default();
    for &k in &verts {
        cells.entry(cell(lod.positions[k])).or_default().push(k);
    }
    let mut out = Steps {
        u_seam_excess: f64::NEG_INFINITY,
        ..Steps::default()
    };
    let add = |acc: &mut (f64, f64, usize), d: f64| {
        acc.0 += d;
        acc.1 = acc.1.max(d);
        acc.2 += 1;
    };
    for &a in &verts {
        let pa = lod.positions[a];
        let Some((la, ca)) = patch(lod.uvs[a]) else {
            continue;
        };
        if !slot(ca) {
            continue;
        }
        let c = cell(pa);
        let mut seen = std::collections::HashSet::new();
        for d in 0..27i64 {
            let q = [c[0] + d % 3 - 1, c[1] + d / 3 % 3 - 1, c[2] + d / 9 - 1];
            for &b in cells.get(&q).into_iter().flatten() {
                let pb = lod.positions[b];
                let d2: f32 = (0..3).map(|k| (pa[k] - pb[k]) * (pa[k] - pb[k])).sum();
                if b == a || d2 * 1e6 > 0.05 * 0.05 || !seen.insert(b) {
                    continue;
                }
                let (ua, ub) = (lod.uvs[a], lod.uvs[b]);
                if (ua[0] - ub[0]).abs() + (ua[1] - ub[1]).abs() < 2.0 / s as f32 {
                    continue;
                }
                let Some((lb, cb)) = patch(ub) else {
                    continue;
                };
                if cb == ca {
                    // The chart's own u seam (once a pair), when the two texels lie at its
                    // two ends.
                    let ct = grid.charts[usize::from(ca)];
                    let col = |uv: [f32; 2]| {
                        grid.texel_at(uv[0].clamp(0.0, 1.0), uv[1].clamp(0.0, 1.0))
                            .map_or(0, |t| (t % s) as u32)
                    };
                    let (xa, xb) = (col(ua), col(ub));
                    let first = |x: u32| x <= ct.x0 + 1;
                    let last = |x: u32| x + 2 >= ct.x1;
                    let across = (first(xa) && last(xb)) || (first(xb) && last(xa));
                    if a < b && across {
                        let d = de(la, lb);
                        add(&mut out.u_seam, d);
                        let row =
                            |uv: [f32; 2]| ((uv[1].clamp(0.0, 1.0) * s as f32) as usize).min(s - 1);
                        let p95 = virtual_seams(grid, albedo, ca, &[row(ua), row(ub)]);
                        out.u_seam_excess = out.u_seam_excess.max(d - p95);
                    }
                } else if !slot(cb) {
                    add(&mut out.join, de(la, lb));
                }
            }
        }
    }
    // The tip: slot vertices within 3 mm of the slot's farthest-v vertex.
    let mut by_slot: std::collections::HashMap<u8, Vec<usize>> = Default::default();
    for &k in &verts {
        if let Some(t) = grid.texel_at(lod.uvs[k][0].clamp(0.0, 1.0), lod.uvs[k][1].clamp(0.0, 1.0))
        {
            if slot(grid.chart[t]) {
                by_slot.entry(grid.chart[t]).or_default().push(k);
            }
        }
    }
    for ks in by_slot.values() {
        let end = *ks
            .iter()
            .max_by(|&&a, &&b| lod.uvs[a][1].total_cmp(&lod.uvs[b][1]))
            .unwrap();
        let pe = lod.positions[end];
        let near: Vec<[f64; 3]> = ks
            .iter()
            .filter(|&&k| {
                let p = lod.positions[k];
                (0..3).map(|a| (p[a] - pe[a]) * (p[a] - pe[a])).sum::<f32>() * 1e6 < 9.0
            })
            .filter_map(|&k| patch(lod.uvs[k]).map(|x| x.0))
            .collect();
        if near.len() < 2 {
            continue;
        }
        let mean = [0, 1, 2].map(|c| near.iter().map(|x| x[c]).sum::<f64>() / near.len() as f64);
        for x in &near {
            add(&mut out.tip, de(*x, mean));
        }
    }
    for acc in [&mut out.u_seam, &mut out.join, &mut out.tip] {
        acc.0 /= acc.2.max(1) as f64;
    }
    out
}

/// The 95th percentile, over the interior columns of slot chart `c` on `rows`, of the step
/// [`steps_on`] measures across the chart's `u` seam, taken at each cut between neighbouring
/// columns instead: ΔE between the per-channel medians of the 3 columns left of the cut and
/// the 3 right of it, over 5 rows (clipped to the chart), as the seam's two 5×5 patches see
/// them (each its chart's edge column and the two inside it). What a seam step is compared to:
/// the paint's own variation over the same texels' distance, not a fixed number.
fn virtual_seams(
    grid: &ripe::stages::ageing::grid::Grid,
    albedo: &[u8],
    c: u8,
    rows: &[usize],
) -> f64 {
    let s = grid.size as usize;
    let ct = grid.charts[usize::from(c)];
    let (y0, y1) = (ct.y0 as usize, ct.y1 as usize);
    let side = |y: usize, xs: std::ops::Range<usize>| -> Option<[f64; 3]> {
        let mut ch: [Vec<f64>; 3] = Default::default();
        for yy in y.saturating_sub(2).max(y0)..(y + 3).min(y1) {
            for x in xs.clone() {
                let i = yy * s + x;
                if grid.chart[i] != c {
                    continue;
                }
                for (k, ch) in ch.iter_mut().enumerate() {
                    ch.push(f64::from(albedo[i * 4 + k]) / 255.0);
                }
            }
        }
        if ch[0].is_empty() {
            return None;
        }
        Some(lab(ch.map(|mut c| {
            c.sort_by(f64::total_cmp);
            c[c.len() / 2]
        })))
    };
    let mut steps = Vec::new();
    for &y in rows {
        for k in ct.x0 as usize + 2..(ct.x1 as usize).saturating_sub(3) {
            if let (Some(a), Some(b)) = (side(y, k - 2..k + 1), side(y, k + 1..k + 4)) {
                steps.push(
                    (0..3)
                        .map(|j| (a[j] - b[j]) * (a[j] - b[j]))
                        .sum::<f64>()
                        .sqrt(),
                );
            }
        }
    }
    if steps.is_empty() {
        return 0.0;
    }
    steps.sort_by(f64::total_cmp);
    steps[((steps.len() - 1) as f64 * 0.95).round() as usize]
}

#[test]
#[ignore = "prints the steps across each branch's seams; run with --ignored --nocapture"]
fn print_branch_steps() {
    let items: Vec<(String, u64)> = match std::env::var("STEP_ITEMS") {
        Ok(s) => s
            .split(',')
            .map(|x| {
                let (id, seed) = x.split_once(':').unwrap();
                (id.to_string(), seed.parse().unwrap())
            })
            .collect(),
        Err(_) => JOINS
            .iter()
            .chain(
                KNOWN_JOINS
                    .iter()
                    .map(|(id, s, _)| (id, s))
                    .collect::<Vec<_>>()
                    .iter()
                    .map(|x| (*x.0, *x.1))
                    .collect::<Vec<_>>()
                    .iter(),
            )
            .map(|(id, s)| (id.to_string(), *s))
            .collect(),
    };
    for (id, seed) in items {
        let sp = presets::builtin(&id).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
        let grid = ripe::stages::ageing::grid::Grid::new(&metric).unwrap();
        let prep = prepared(&id);
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        let own = prep.item_base_for_mesh(&v.lods[0]).unwrap();
        let a = steps_on(&grid, &v.lods[0], &prep.base().albedo);
        let b = steps_on(&grid, &v.lods[0], &own.albedo);
        let f = |x: (f64, f64, usize)| format!("{:.1}/{:.1} ({})", x.0, x.1, x.2);
        println!(
            "{id} s{seed}: u seam {} -> {}  join {} -> {}  tip {} -> {}",
            f(a.u_seam),
            f(b.u_seam),
            f(a.join),
            f(b.join),
            f(a.tip),
            f(b.tip)
        );
    }
}

/// The median ratio, over the LOD 0 skin's edges in slot `j.slot` near the branch's tip (local
/// `v` above 0.8), of an edge's length where the item's own base paints it
/// ([`ripe::stages::ageing::base::BranchJoin::surface_mm`]) to its length on the mesh; and the
/// same ratio for the slot's nominal surface ([`ripe::stages::ageing::grid::Grid::pos`]), what
/// the species' base paints at.
fn tip_scale(
    grid: &ripe::stages::ageing::grid::Grid,
    lod: &ripe::Mesh,
    j: &ripe::stages::ageing::base::BranchJoin,
) -> (f64, f64, usize) {
    let rect = grid.layout.chart_rect(u16::from(j.slot));
    let skin = &lod.indices[..lod.skin_index_count()];
    let (mut own, mut nominal) = (Vec::new(), Vec::new());
    let len = |a: [f32; 3], b: [f32; 3]| {
        f64::from(
            (0..3)
                .map(|k| (a[k] - b[k]) * (a[k] - b[k]))
                .sum::<f32>()
                .sqrt(),
        )
    };
    for t in skin.chunks_exact(3) {
        for e in 0..3 {
            let (a, b) = (t[e] as usize, t[(e + 1) % 3] as usize);
            let (la, lb) = (rect.to_local(lod.uvs[a]), rect.to_local(lod.uvs[b]));
            let inside = |l: [f32; 2]| (0.0..=1.0).contains(&l[0]) && (0.0..=1.0).contains(&l[1]);
            if !(inside(la) && inside(lb)) || la[1] + lb[1] < 1.6 {
                continue;
            }
            let mesh = len(lod.positions[a], lod.positions[b]) * 1e3;
            if mesh < 1e-3 {
                continue;
            }
            own.push(len(j.surface_mm(la[0], la[1]), j.surface_mm(lb[0], lb[1])) / mesh);
            let texel = |uv: [f32; 2]| grid.texel_at(uv[0], uv[1]);
            if let (Some(ta), Some(tb)) = (texel(lod.uvs[a]), texel(lod.uvs[b])) {
                let pos =
                    |t: usize| ripe::stages::ageing::surface::SurfacePoint::at_texel(grid, t).p;
                nominal.push(len(pos(ta), pos(tb)) / mesh);
            }
        }
    }
    let median = |mut x: Vec<f64>| {
        x.sort_by(f64::total_cmp);
        x.get(x.len() / 2).copied().unwrap_or(f64::NAN)
    };
    let n = own.len();
    (median(own), median(nominal), n)
}

/// The items a branch's own seams are measured on ([`steps_on`]): Fuji s21's twin, the growth
/// variety's s25 growth and two carrots' forks, at deformity 1; with the fewest pairs across
/// each one's branch `u` seam that its mesh must give (22, 1, 2 and 5 now).
const SEAM_ITEMS: [(&str, u64, usize); 4] = [
    ("fuji", 21, 16),
    ("granny_smith_growth", 25, 1),
    ("carrot", 11, 2),
    ("carrot", 13, 4),
];

/// How far (CIE76 ΔE) a step across a branch chart's `u` seam may lie past the paint's own
/// steps over the same distance inside the chart ([`virtual_seams`]).
const SEAM_MARGIN: f64 = 0.5;

#[test]
fn a_branch_is_one_skin_across_its_own_seams_and_at_its_tip() {
    // On each item's own base, texels that are neighbours on the mesh: across the branch
    // chart's u seam (turn 0 against 1) and around its tip (largest ΔE), and across the join
    // (mean). Before the seam's paint was blended smoothly in mm on the branch (3 nearest seam
    // points by chart (turn, v), which stepped wherever the three changed, and painted each
    // turn of the closed tip another colour): u seam / tip at most Fuji s21 5.0 / 4.1 (after
    // it, in the strip slot, 0.0 / 0.4, where the 0.0 compared no real seam pair: see below),
    // the growth 1.0 / 1.6 (1.9 / 1.4), carrot s11 2.1 / 2.1 (0.0 / 0.9), carrot s13 2.1 /
    // 2.2 (0.8 / 1.3); Fuji s21's join 1.8 on average (1.1).
    // The u seam is judged against the paint itself ([`virtual_seams`]): in a packed slot
    // (Fuji s21's, 22 pairs across its seam) the seam's two edge texels hold the same colour,
    // yet the one-sided patches step up to 4.0 where a lenticel or a streak falls in one of
    // them, as they do at any interior cut of those rows (p95 up to 10.6). Worst excess now
    // -0.45 (carrot s13; Fuji s21 -0.72); with one side's turn shifted by 0.1 (a broken seam)
    // Fuji s21's is +2.44. (The strip slot's seam gave no pair at all: its left edge's
    // texels lie in the gutter, and its 6 "seam" pairs were copies of the tip's point.)
    for (id, seed, min_pairs) in SEAM_ITEMS {
        let sp = presets::builtin(id).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, SIZE).unwrap();
        let grid = ripe::stages::ageing::grid::Grid::new(&metric).unwrap();
        let prep = prepared(id);
        let v = ripe::generate(&sp, seed, 1.0).unwrap();
        let joins = prep.branch_joins(&v.lods[0]);
        let own = prep.item_base(&joins).unwrap();
        let st = steps_on(&grid, &v.lods[0], &own.albedo);
        println!("{id} s{seed}: {st:?}");
        assert!(
            st.u_seam.2 >= min_pairs
                && st.u_seam_excess <= SEAM_MARGIN
                && st.tip.2 >= 5
                && st.tip.1 <= 1.5,
            "{id} s{seed}: {st:?}"
        );
        if (id, seed) == ("fuji", 21) {
            assert!(st.join.0 <= 1.4, "{id} s{seed}: {st:?}");
        }
        // Lenticels and grain at their size on the mesh near the tip: the paint's lengths there
        // against the mesh's, 0.88-1.01 (0.8..=1.1 leaves 0.08 either side; the slot's
        // nominal surface, which the species' base and the old own base painted them at,
        // printed for comparison: Fuji s21 and the growth 0.44, so dots 2.3 times their size,
        // stretched into a starburst at the tip).
        for j in joins.iter().filter(|j| !j.on_branch) {
            let (own, nominal, n) = tip_scale(&grid, &v.lods[0], j);
            println!(
                "{id} s{seed} slot {}: tip scale {own:.2} (nominal {nominal:.2}, {n} edges)",
                j.slot
            );
            assert!(
                n >= 10 && (0.8..=1.1).contains(&own),
                "{id} s{seed} slot {}: tip scale {own:.2} over {n} edges",
                j.slot
            );
        }
    }
}
