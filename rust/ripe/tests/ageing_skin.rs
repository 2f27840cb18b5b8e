//! Skin: lesion outlines show no grid directions, every species' body changes over its ageing.

use ripe::presets;
use ripe::stages::ageing::{Bake, RAMP_LEN};
use ripe::stages::atlas::{self, SurfaceMetric};

/// Share of the squared-gradient energy of `img` whose orientation lies within ±5° of a
/// multiple of 45° (the grid's directions), over the rows `rows` and columns `cols` of the body. The image is first
/// resampled (bilinear) to square cells in mm — rows stretched by the band's median
/// `mm_v / mm_u` — so that a round spot on a stretched chart is round where it is measured.
/// Gradients by the Scharr operator (the 3×3 derivative with the least orientation error): a
/// round soft blob scores about the 80° / 360° = 0.222 of a random orientation.
fn grid_share(
    img: &[f32],
    metric: &SurfaceMetric,
    rows: std::ops::Range<usize>,
    cols: std::ops::Range<usize>,
) -> (f64, f64) {
    let size = metric.size as usize;
    let stride = size;
    let c0 = cols.start;
    let size = cols.len();
    let mut ratio: Vec<f32> = rows
        .clone()
        .flat_map(|y| (c0..c0 + size).map(move |x| y * stride + x))
        .map(|i| metric.mm_per_texel_v[i] / metric.mm_per_texel_u[i].max(1e-6))
        .collect();
    ratio.sort_by(f32::total_cmp);
    let k = ratio[ratio.len() / 2].clamp(0.25, 8.0);
    // Resampled image: `w` columns, `h` rows.
    let (sx, sy) = if k >= 1.0 { (1.0, k) } else { (1.0 / k, 1.0) };
    let w = (size as f32 * sx) as usize;
    let h = (rows.len() as f32 * sy) as usize;
    let src = |x: f32, y: f32| {
        let (x, y) = (
            x.clamp(0.0, size as f32 - 1.0),
            y.clamp(0.0, rows.len() as f32 - 1.0),
        );
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(size - 1), (y0 + 1).min(rows.len() - 1));
        let (fx, fy) = (x - x0 as f32, y - y0 as f32);
        let at = |x: usize, y: usize| img[(rows.start + y) * stride + c0 + x];
        let top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        let bot = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        top + (bot - top) * fy
    };
    let r: Vec<f32> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| src((x as f32 + 0.5) / sx - 0.5, (y as f32 + 0.5) / sy - 0.5))
        .collect();
    let at = |x: usize, y: usize| r[y * w + x];
    let (mut near, mut total) = (0.0f64, 0.0f64);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let gx = 3.0 * (at(x + 1, y - 1) - at(x - 1, y - 1))
                + 10.0 * (at(x + 1, y) - at(x - 1, y))
                + 3.0 * (at(x + 1, y + 1) - at(x - 1, y + 1));
            let gy = 3.0 * (at(x - 1, y + 1) - at(x - 1, y - 1))
                + 10.0 * (at(x, y + 1) - at(x, y - 1))
                + 3.0 * (at(x + 1, y + 1) - at(x + 1, y - 1));
            let e = f64::from(gx * gx + gy * gy);
            if e <= 0.0 {
                continue;
            }
            let deg = f64::from(libm::atan2f(gy, gx))
                .to_degrees()
                .rem_euclid(45.0);
            if !(5.0..=40.0).contains(&deg) {
                near += e;
            }
            total += e;
        }
    }
    (near / total.max(1e-30), total)
}

/// The opacity of p-system `name` per texel at `t` (its ramp at the texel's age): the lesions
/// alone, without the base texture's detail or other p-systems.
fn lesion_signal(bake: &Bake, names: &[&str], t: f32) -> Vec<f32> {
    let n = (bake.size() * bake.size()) as usize;
    let mut out = vec![0.0f32; n];
    for name in names {
        let k = bake.psystem_names().iter().position(|n| n == name).unwrap();
        let ramp = &bake.ramps()[k];
        let arr = bake.arrival_map(k).unwrap();
        println!(
            "layers {:?} ({} maps), session {}, first arrival {}",
            bake.psystem_names(),
            bake.psystem_count(),
            bake.has_session_layers(),
            arr.iter().copied().fold(f32::INFINITY, f32::min)
        );
        let dep = bake.departure_map(k).unwrap();
        let cov = bake.coverage_map(k).unwrap();
        let scale = if ramp.duration_days > 0.0 {
            (RAMP_LEN - 1) as f32 / ramp.duration_days
        } else {
            0.0
        };
        for (i, o) in out.iter_mut().enumerate() {
            if arr[i] > t || (!dep.is_empty() && dep[i] <= t) {
                continue;
            }
            let e = (((t - arr[i]) * scale + 0.5) as usize).min(RAMP_LEN - 1);
            let a = f32::from(ramp.rgba8[e][3]) / 255.0 * f32::from(cov[i]) / 255.0;
            *o = o.max(a);
        }
    }
    out
}

/// The lesions measured by the outline tests: preset, p-systems, seed, texture size, days.
type Lesions = (&'static str, &'static [&'static str], u64, u32, [f32; 2]);

const LESIONS: [Lesions; 3] = [
    // The banana's chart is 2.5 times coarser along its length than around: 1024² gives
    // its sugar spots (1–3 mm) enough texels along `v` to have an outline at all.
    ("banana", &["dot", "decay"], 1, 1024, [5.0, 7.0]),
    ("granny_smith", &["blotch", "pit"], 3, 512, [20.0, 40.0]),
    (
        "beefsteak_tomato",
        &["lesion", "sporulation"],
        2,
        512,
        [8.0, 16.0],
    ),
];

/// Items pooled per measurement: one item holds a handful of lesions, whose outline energy
/// alone swings the share by a few hundredths either way (4 items still swung it by 0.02 when
/// the measured region changed with the cap charts). The tomato's day-8 lesions are few and
/// small (about 6e4 of outline energy over 8 items, a tenth of its day 16's): over 8 items
/// their share moved between 0.24 and 0.29 with the length of the fronts' exact start (2, 1.5
/// and 3 texels) while every larger sample moved by 0.02 at most, so the tomato pools 16.
fn items(preset: &str) -> u64 {
    if preset == "beefsteak_tomato" { 16 } else { 8 }
}

/// The grid share of the lesions of `lesion` baked on `metric` (the species' own or a square
/// one) for [`items`] items from its seed on, energy pooled, per day; `tag` names the metric in
/// the printed lines and PNG names.
fn lesion_shares(lesion: &Lesions, metric: &SurfaceMetric, tag: &str) -> Vec<(f32, f64, f64)> {
    let &(id, names, seed, size, days) = lesion;
    let sp = presets::builtin(id).unwrap();
    // The body's middle band, away from its cuts and the atlas edges, and each cap's square
    // inscribed in the disc it owns (every chart is a lattice whose directions a front could
    // favour; pooled, the lesions on the whole body count).
    let body = metric.layout.body;
    // Rows of the band it owns (inside its cuts), the outer 15 % of them left out.
    let ghost = if metric.layout.caps.is_some() {
        atlas::GHOST
    } else {
        0.0
    };
    let (v0, v1) = (body.v0 + ghost, body.v1 - ghost);
    let row = |v: f32| ((v0 + v * (v1 - v0)) * size as f32) as usize;
    let mut regions = vec![(row(0.15)..row(0.85), 0..(body.u1 * size as f32) as usize)];
    if let Some(caps) = &metric.layout.caps {
        for k in 0..2 {
            let rim = caps.length
                * if k == 0 {
                    caps.cut[0]
                } else {
                    1.0 - caps.cut[1]
                };
            let half = rim * std::f32::consts::FRAC_1_SQRT_2;
            let [cx, cy] = caps.centre[k];
            let px = |a: f32| (a * size as f32).round().max(0.0) as usize;
            regions.push((px(cy - half)..px(cy + half), px(cx - half)..px(cx + half)));
        }
    }
    let mut pooled = [(0.0f64, 0.0f64); 2];
    for item in seed..seed + items(id) {
        let bake = Bake::with_metric(&sp, item, size, metric.clone()).unwrap();
        for (d, t) in days.into_iter().enumerate() {
            let img = lesion_signal(&bake, names, t);
            if let Ok(dir) = std::env::var("RIPE_SKIN_PNG") {
                let px: Vec<u8> = img.iter().map(|a| (a * 255.0) as u8).collect();
                image::GrayImage::from_raw(size, size, px)
                    .unwrap()
                    .save(format!("{dir}/{id}_{}_{tag}_{item}_{t}.png", names[0]))
                    .unwrap();
            }
            for (rows, cols) in &regions {
                if rows.len() < 8 || cols.len() < 8 {
                    continue;
                }
                let (share, energy) = grid_share(&img, metric, rows.clone(), cols.clone());
                pooled[d].0 += share * energy;
                pooled[d].1 += energy;
            }
        }
    }
    let mut out = Vec::new();
    for (d, t) in days.into_iter().enumerate() {
        let (near, energy) = pooled[d];
        let share = near / energy.max(1e-30);
        println!(
            "{id} {} ({tag} texels, {} items) day {t}: grid share {share:.3} (random {:.3}), \
             energy {energy:.3e}",
            names[0],
            items(id),
            RANDOM_SHARE
        );
        out.push((t, share, energy));
    }
    out
}

/// The share [`grid_share`] gives a random orientation: 8 × 10° of 360°.
const RANDOM_SHARE: f64 = 80.0 / 360.0;

/// Issue 12's goal: the outline energy within ±5° of the grid's directions is within 1.2 times
/// a random orientation's.
const GOAL: f64 = 1.2;

#[test]
fn lesion_outlines_have_no_grid_directions() {
    for lesion in &LESIONS {
        let sp = presets::builtin(lesion.0).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, lesion.3).unwrap();
        for (t, share, energy) in lesion_shares(lesion, &metric, "species") {
            assert!(energy > 0.0, "{}: lesions at day {t}", lesion.0);
            assert!(
                share < GOAL * RANDOM_SHARE,
                "{} day {t}: {share:.3} of the outline energy lies along grid directions",
                lesion.0
            );
        }
    }
}

/// A cylinder of square texels in the species' layout: every texel as wide around as the
/// median texel of the body's middle band is, and as long (the band and caps are about that
/// already; the old single chart stretched texels along `v`, which hid a grid bias).
fn square_metric(sp: &ripe::Species, size: u32) -> SurfaceMetric {
    let metric = ripe::stages::shape::surface_metric(sp, size).unwrap();
    let body = metric.layout.body;
    let s = size as usize;
    let (y0, y1) = (
        (0.15 * body.v1 * size as f32) as usize,
        (0.85 * body.v1 * size as f32) as usize,
    );
    let x1 = (body.u1 * size as f32) as usize;
    let mut mu: Vec<f32> = (y0..y1)
        .flat_map(|y| (0..x1).map(move |x| y * s + x))
        .map(|i| metric.mm_per_texel_u[i])
        .collect();
    mu.sort_by(f32::total_cmp);
    let m = mu[mu.len() / 2];
    let mut sq = SurfaceMetric::uniform(size, m, m);
    sq.layout = metric.layout;
    // The same places on the surface (what the fronts' roughness noise is evaluated at).
    sq.body_positions = metric.body_positions;
    sq
}

#[test]
fn lesion_outlines_on_square_texels_have_no_grid_directions() {
    // The same lesions on square texels (mm per texel equal around and along), where a
    // first-order front's octagonal bias is not hidden by the stretch along `v`.
    let mut biased = Vec::new();
    for lesion in &LESIONS {
        let sp = presets::builtin(lesion.0).unwrap();
        let metric = square_metric(&sp, lesion.3);
        for (t, share, energy) in lesion_shares(lesion, &metric, "square") {
            assert!(energy > 0.0, "{}: lesions at day {t}", lesion.0);
            if share >= GOAL * RANDOM_SHARE {
                biased.push(format!("{} day {t}: {share:.3}", lesion.0));
            }
        }
    }
    assert!(
        biased.is_empty(),
        "outline energy along grid directions on square texels: {biased:?}"
    );
}

#[test]
fn a_front_from_a_point_is_round_in_mm() {
    // One p-system spreading 1 mm/day without roughness on a chart whose texels are 0.5 mm
    // around and 0.8 mm along: arrival times must be the Euclidean distance in every direction
    // (an 8-neighbour Dijkstra is 8 % long between its directions).
    let spec: ripe::stages::ageing::AgeingSpec = serde_json::from_str(
        r#"{ "start_days": 0, "end_days": 30, "time_step_days": 0.5,
             "psystems": [ { "name": "spot",
               "propagation": { "rate_mm_per_day": 1, "distance_mm": 100, "roughness": 0 },
               "maturation": { "keys": [ { "age_days": 0, "rgba": [0, 0, 0, 1] } ] } } ] }"#,
    )
    .unwrap();
    let size = 128u32;
    let (mu, mv) = (0.5f32, 0.8f32);
    let metric = SurfaceMetric::uniform(size, mu, mv);
    let mut m = ripe::stages::ageing::Manager::from_spec(&spec, 1, size, &metric).unwrap();
    let (cx, cy) = (64usize, 50usize);
    let (u, v) = (
        (cx as f32 + 0.5) / size as f32,
        (cy as f32 + 0.5) / size as f32,
    );
    m.seed_particles("spot", u, v, 0.0).unwrap();
    m.seek(30.0).unwrap();
    // A seed is the session's: its front is in the session layer, not the scheduled one.
    let arr = m.session_arrival_map(0).unwrap();
    let t0 = arr[cy * size as usize + cx];
    assert_eq!(t0, 0.0, "the seeded texel is reached at once");
    let mut worst = 0.0f32;
    for deg in (0..360).step_by(5) {
        let th = (deg as f32).to_radians();
        let r = 15.0; // mm
        let x = (cx as f32 + r * libm::cosf(th) / mu).round() as usize;
        let y = (cy as f32 + r * libm::sinf(th) / mv).round() as usize;
        let d = libm::hypotf((x as f32 - cx as f32) * mu, (y as f32 - cy as f32) * mv);
        let t = arr[y * size as usize + x] - t0;
        assert!(t.is_finite(), "the front reached {deg}°");
        worst = worst.max((t - d).abs() / d);
    }
    assert!(
        worst < 0.03,
        "arrival off the Euclidean distance by {worst:.3}"
    );
}

/// Arrival times (days) on a flat `size²` grid of square texels `h` mm wide of one p-system
/// spreading 1 mm/day × `probability` without roughness, from a point particle seeded at texel
/// coordinates `at` (sub-texel).
fn point_front(size: u32, h: f32, probability: &str, at: [f32; 2]) -> (SurfaceMetric, Vec<f32>) {
    let spec: ripe::stages::ageing::AgeingSpec = serde_json::from_str(&format!(
        r#"{{ "start_days": 0, "end_days": 60, "time_step_days": 0.5,
             "psystems": [ {{ "name": "spot",
               "propagation": {{ "rate_mm_per_day": 1, "distance_mm": 100, "roughness": 0,
                                 "probability": {probability} }},
               "maturation": {{ "keys": [ {{ "age_days": 0, "rgba": [0, 0, 0, 1] }} ] }} }} ] }}"#
    ))
    .unwrap();
    let metric = SurfaceMetric::uniform(size, h, h);
    let mut m = ripe::stages::ageing::Manager::from_spec(&spec, 1, size, &metric).unwrap();
    let s = size as f32;
    m.seed_particles("spot", at[0] / s, at[1] / s, 0.0).unwrap();
    m.seek(60.0).unwrap();
    let arr = m.session_arrival_map(0).unwrap().to_vec();
    (metric, arr)
}

/// Per 5° of direction (folded into 0°–45°: the grid's symmetry), the largest and the mean
/// relative error of `arrival` against `exact(dx, dy)` (mm from the source) over texels `range`
/// mm from the source at texel coordinates `at`.
fn error_by_direction(
    size: u32,
    h: f32,
    at: [f32; 2],
    range: std::ops::RangeInclusive<f32>,
    arrival: &[f32],
    exact: impl Fn(f32, f32) -> f32,
) -> Vec<(f64, f64)> {
    let s = size as usize;
    let mut bins = vec![(0.0f64, 0.0f64, 0usize); 9];
    for (i, &t) in arrival.iter().enumerate() {
        let (dx, dy) = (
            ((i % s) as f32 + 0.5 - at[0]) * h,
            ((i / s) as f32 + 0.5 - at[1]) * h,
        );
        let d = libm::hypotf(dx, dy);
        if !range.contains(&d) {
            continue;
        }
        let want = exact(dx, dy);
        assert!(t.is_finite(), "the front reached ({dx}, {dy}) mm");
        let a = libm::atan2f(dy.abs(), dx.abs()).to_degrees();
        let a = if a > 45.0 { 90.0 - a } else { a };
        let b = &mut bins[((a / 5.0) as usize).min(8)];
        let e = f64::from((t - want) / want);
        b.0 = b.0.max(e.abs());
        b.1 += e;
        b.2 += 1;
    }
    bins.iter()
        .map(|b| (b.0, b.1 / b.2.max(1) as f64))
        .collect()
}

/// Where [`point_front`] seeds its particle: a texel centre (a seed starts at its texel's
/// centre) in the middle of the body chart of a 256² uniform grid, whose `v` spans 200 rows.
const SOURCE: [f32; 2] = [128.5, 100.5];

#[test]
fn fronts_keep_the_euclidean_distance_in_every_direction() {
    // Constant speed on square texels 0.2 mm wide: arrival = distance, 20–90 texels out. A
    // first-order update is exact along the grid's 8 directions and late between them
    // (interpolating a curved front along a triangle's edge), least so at 22.5°.
    let at = SOURCE;
    let (_, arr) = point_front(256, 0.2, r#"{ "kind": "constant", "value": 1 }"#, at);
    let bins = error_by_direction(256, 0.2, at, 4.0..=18.0, &arr, libm::hypotf);
    for (k, (max, mean)) in bins.iter().enumerate() {
        println!(
            "constant speed, {}–{}°: max |error| {max:.4}, mean {mean:+.4}",
            k * 5,
            k * 5 + 5
        );
        assert!(
            *max < 0.015 && mean.abs() < 0.008,
            "{}°: {max:.4} / {mean:+.4}",
            k * 5
        );
    }
}

#[test]
fn fronts_in_a_speed_gradient_keep_the_exact_travel_times() {
    // Speed rising linearly along `v` (the probability field) from 0.1 to 1 mm/day across 20
    // rows around the source, so that it changes by half within a few texels of it: rays bend,
    // and the travel time from a point is known in closed form, T = acosh(1 + g² r² /
    // (2 c_s c)) / g for the speed c = c_s + g·Δy (Červený 2001, "Seismic ray theory", §3.6).
    // A front reaching a texel along grid steps charged only for their part along the straight
    // ray from the source (a long exact start) arrives early where the speed changes most, by
    // how much depending on the direction.
    let prob = r#"{ "kind": "gradient", "axis": "v", "keys": [[0.45, 0.1], [0.55, 1]] }"#;
    let at = SOURCE;
    let (metric, arr) = point_front(256, 0.2, prob, at);
    let body = metric.layout.body;
    let rows = (body.v1 - body.v0) * 256.0;
    // Speed (mm/day) at texel row `y` (fractional), from the body's `v`.
    let speed = |y: f32| {
        let v = (y / 256.0 - body.v0) / (body.v1 - body.v0);
        0.1 + 0.9 * ((v - 0.45) / 0.1).clamp(0.0, 1.0)
    };
    let g = 0.9 / (0.1 * rows * 0.2);
    let cs = speed(at[1]);
    // Within 1.6 mm (8 rows) of the source, where the speed is linear.
    let bins = error_by_direction(256, 0.2, at, 0.5..=1.6, &arr, |dx, dy| {
        let c = cs + g * dy;
        libm::acoshf(1.0 + g * g * (dx * dx + dy * dy) / (2.0 * cs * c)) / g
    });
    for (k, (max, mean)) in bins.iter().enumerate() {
        println!(
            "speed gradient, {}–{}°: max |error| {max:.4}, mean {mean:+.4}",
            k * 5,
            k * 5 + 5
        );
    }
    for (k, (max, mean)) in bins.iter().enumerate() {
        assert!(
            *max < 0.08 && mean.abs() < 0.03,
            "{}°: arrival off the exact travel time by {max:.4} (mean {mean:+.4})",
            k * 5
        );
    }
}

#[test]
fn every_species_body_changes_over_its_ageing() {
    // Over its whole run, at least 10 % of the body's texels change by more than 10/255 in some
    // channel (the carrot's drying once changed only an unused strip of the atlas).
    let size = 128u32;
    let s = size as usize;
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let body = body_texels(&sp, size);
        let bake = Bake::new(&sp, 5, size).unwrap();
        let base = bake.base_albedo().to_vec();
        let n = s * s;
        let mut changed = vec![false; n];
        let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
        let (t0, t1) = (bake.start_time(), bake.end_time());
        for q in 1..=4 {
            bake.composite(t0 + (t1 - t0) * q as f32 / 4.0, &mut al, &mut h)
                .unwrap();
            for &i in &body {
                changed[i] |= (0..3).any(|ch| al[i * 4 + ch].abs_diff(base[i * 4 + ch]) > 10);
            }
        }
        let share = body.iter().filter(|&&i| changed[i]).count() as f32 / body.len() as f32;
        assert!(
            share >= 0.10,
            "{id}: only {share:.3} of the body changes over its ageing"
        );
    }
}

/// Hue in degrees of an sRGB colour (0–255 channels).
fn hue(c: [f32; 3]) -> f32 {
    let (r, g, b) = (c[0], c[1], c[2]);
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    if max - min < 1e-6 {
        return 0.0;
    }
    let h = if max == r {
        (g - b) / (max - min)
    } else if max == g {
        2.0 + (b - r) / (max - min)
    } else {
        4.0 + (r - g) / (max - min)
    };
    (h * 60.0).rem_euclid(360.0)
}

#[test]
fn the_orange_is_orange_at_day_zero() {
    let sp = presets::builtin("orange").unwrap();
    let size = 64u32;
    let bake = Bake::new(&sp, 1, size).unwrap();
    let n = (size * size) as usize;
    let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
    bake.composite(bake.start_time(), &mut al, &mut h).unwrap();
    let body = body_texels(&sp, size);
    let mut sum = [0.0f32; 3];
    for &i in &body {
        for (c, s) in sum.iter_mut().enumerate() {
            *s += f32::from(al[i * 4 + c]);
        }
    }
    let mean = sum.map(|s| s / body.len() as f32);
    let hue = hue(mean);
    // Orange lies between red-orange (15°) and amber (45°); a lime is near 80°.
    assert!(
        (15.0..45.0).contains(&hue),
        "day-0 orange has hue {hue:.1}° ({mean:?})"
    );
}

/// Species that are a variant of another preset (same skin): left out where species are
/// compared with each other.
const VARIANTS: [&str; 2] = ["granny_smith_growth", "beefsteak_tomato_misshapen"];

/// The body chart's texels of a `size²` atlas in the species' layout (those whose centre lies in
/// its rectangle).
fn body_texels(sp: &ripe::Species, size: u32) -> Vec<usize> {
    // The band and both caps, where they own the surface (not a cut's ghosts).
    let layout = ripe::stages::shape::atlas_layout(sp).unwrap();
    let s = size as usize;
    (0..s * s)
        .filter(|i| {
            let uv = [
                ((i % s) as f32 + 0.5) / size as f32,
                ((i / s) as f32 + 0.5) / size as f32,
            ];
            layout
                .chart_at(uv)
                .and_then(|c| layout.atlas_to_body(c, uv))
                .is_some_and(|(_, _, owned)| owned)
        })
        .collect()
}

#[test]
fn day_zero_normal_maps_are_not_flat_for_every_species() {
    // The normal map exported at day 0 (generate's, from the start of the ageing) shows the
    // skin's relief: pores, lenticels, ridges, rings. At least a fifth of the body's texels lean
    // 1° or more away from (128, 128, 255), and the mean tilt is at least 1°; a flat map
    // fails both. (A day-0 manager or bake shows exactly this relief: `ageing_bake`.)
    // At generate's default size, 512².
    let size = 512u32;
    let mut flat = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
        let prep =
            ripe::PreparedAgeing::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap();
        let h = prep.base().height.clone();
        // Texel size as the exporters take it: the body's median step in mm.
        let body = body_texels(&sp, size);
        let mut mm: Vec<f32> = body
            .iter()
            .map(|&i| 0.5 * (metric.mm_per_texel_u[i] + metric.mm_per_texel_v[i]))
            .collect();
        mm.sort_by(f32::total_cmp);
        let relief = 2.0 * sp.ageing.height_scale_mm / mm[mm.len() / 2];
        let nm = ripe::export::png::normal_map_from_height(&h, size, relief).unwrap();
        // Tilt of each texel's normal from the red and green channels (the blue one rounds
        // every tilt under 5° to 255): `asin |(x, y)|`.
        let tilts: Vec<f64> = body
            .iter()
            .map(|&i| &nm[i * 3..i * 3 + 3])
            .map(|c| {
                let (x, y) = (f64::from(c[0]) / 127.5 - 1.0, f64::from(c[1]) / 127.5 - 1.0);
                libm::asin((x * x + y * y).sqrt().min(1.0)).to_degrees()
            })
            .collect();
        let tilted = tilts.iter().filter(|&&t| t >= 1.0).count();
        let mean_tilt = tilts.iter().sum::<f64>() / body.len() as f64;
        let share = tilted as f64 / body.len() as f64;
        let line = format!("{id}: {share:.3} of the body tilted, mean {mean_tilt:.2}°");
        println!("{line}");
        if share < 0.2 || mean_tilt < 1.0 {
            flat.push(line);
        }
    }
    assert!(flat.is_empty(), "day-0 normal maps nearly flat: {flat:?}");
}

/// The RGBA8 pixels of `texels` from an albedo, in order.
fn pick(albedo: &[u8], texels: &[usize]) -> Vec<u8> {
    texels
        .iter()
        .flat_map(|&i| albedo[i * 4..i * 4 + 4].iter().copied())
        .collect()
}

/// Perceptual roughness per texel of an ageing albedo (alpha is the smoothness).
fn roughness(albedo: &[u8]) -> Vec<f32> {
    albedo
        .chunks_exact(4)
        .map(|p| f32::from(255 - p[3]) / 255.0)
        .collect()
}

#[test]
fn material_parameters_differ_between_species() {
    // Each species' day-0 skin has its own gloss: mean roughness at least 0.02 from every other
    // species' (a tomato is glossier than a pear, a carrot is matt), the spread across species
    // at least 0.3; and where a species has lenticels, pores or a scar, its roughness varies
    // over the skin (a roughness map, not one value).
    let size = 64u32;
    let mut means: Vec<(&str, f32)> = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let body = body_texels(&sp, size);
        let bake = Bake::new(&sp, 1, size).unwrap();
        let r = roughness(&pick(bake.base_albedo(), &body));
        let mean = r.iter().sum::<f32>() / body.len() as f32;
        let (lo, hi) = r
            .iter()
            .fold((1.0f32, 0.0f32), |(a, b), &x| (a.min(x), b.max(x)));
        println!("{id}: roughness mean {mean:.3}, {lo:.3}..{hi:.3}");
        assert!(hi - lo >= 0.1, "{id}: roughness {lo}..{hi} is one value");
        if !VARIANTS.contains(&id) {
            means.push((id, mean));
        }
    }
    for (i, a) in means.iter().enumerate() {
        for b in &means[i + 1..] {
            assert!(
                (a.1 - b.1).abs() >= 0.02,
                "{} and {} have the same gloss ({:.3}, {:.3})",
                a.0,
                b.0,
                a.1,
                b.1
            );
        }
    }
    let (lo, hi) = means
        .iter()
        .fold((1.0f32, 0.0f32), |(a, b), m| (a.min(m.1), b.max(m.1)));
    assert!(
        hi - lo >= 0.3,
        "species' roughness spans only {lo:.3}..{hi:.3}"
    );
}

#[test]
fn ageing_dulls_the_skin() {
    // Over its run each species' skin loses gloss where it ages (rot, mould, drying, shrivel):
    // at the end, at least 5 % of the body is rougher than at day 0 by more than 0.05 (the
    // median of seeds 5-7: the beefsteak's lesions cover 0.05-0.18 of it over seeds 1-10), and
    // on seed 5 it is nowhere glossier by more than 0.05 (no p-system polishes a fruit).
    let size = 96u32;
    let mut bad = Vec::new();
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let body = body_texels(&sp, size);
        let n = (size * size) as usize;
        let mut shares = Vec::new();
        let mut glossier = 0;
        for seed in 5..=7 {
            let bake = Bake::new(&sp, seed, size).unwrap();
            let r0 = roughness(&pick(bake.base_albedo(), &body));
            let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
            bake.composite(bake.end_time(), &mut al, &mut h).unwrap();
            let r1 = roughness(&pick(&al, &body));
            let duller = r0.iter().zip(&r1).filter(|(a, b)| **b > **a + 0.05).count();
            if seed == 5 {
                glossier = r0.iter().zip(&r1).filter(|(a, b)| **b < **a - 0.05).count();
            }
            shares.push(duller as f32 / body.len() as f32);
        }
        shares.sort_by(f32::total_cmp);
        let share = shares[1];
        let line = format!(
            "{id}: {share:.3} of the body dulls (median of seeds 5-7), {glossier} texels glossier (seed 5)"
        );
        println!("{line}");
        if share < 0.05 || glossier > 0 {
            bad.push(line);
        }
    }
    assert!(bad.is_empty(), "{bad:?}");
}

/// Mean sRGB colour (0–255) and mean smoothness byte over the texels of a part's atlas region.
fn part_region_mean(albedo: &[u8], size: u32, kind: ripe::PartKind) -> ([f32; 3], f32) {
    let rect = ripe::stages::atlas::part_rect(kind);
    let s = size as usize;
    let (mut sum, mut alpha, mut n) = ([0.0f32; 3], 0.0f32, 0usize);
    for i in 0..s * s {
        let uv = [
            ((i % s) as f32 + 0.5) / s as f32,
            ((i / s) as f32 + 0.5) / s as f32,
        ];
        if !rect.contains(uv) {
            continue;
        }
        for (c, v) in sum.iter_mut().enumerate() {
            *v += f32::from(albedo[i * 4 + c]);
        }
        alpha += f32::from(albedo[i * 4 + 3]);
        n += 1;
    }
    assert!(n > 0, "the {kind:?} region holds texels");
    (sum.map(|v| v / n as f32), alpha / n as f32)
}

#[test]
fn parts_wear_their_own_paint() {
    // Woody stalks on apples, pear and orange; green stalks on tomatoes, pepper and the
    // carrot's leaf stubs; the banana's neck yellow-green to olive; green sepals on tomatoes and
    // the pepper, dried olive-brown ones in the apple's and pear's eye.
    let size = 128u32;
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let bake = Bake::new(&sp, 1, size).unwrap();
        let base = bake.base_albedo();
        let body = {
            let texels = body_texels(&sp, size);
            let mut sum = [0.0f32; 3];
            for &i in &texels {
                for (c, v) in sum.iter_mut().enumerate() {
                    *v += f32::from(base[i * 4 + c]);
                }
            }
            sum.map(|v| v / texels.len() as f32)
        };
        let (stalk, stalk_alpha) = part_region_mean(base, size, ripe::PartKind::Stalk);
        let (calyx, _) = part_region_mean(base, size, ripe::PartKind::Calyx);
        let (lo, hi) = match id {
            "granny_smith" | "granny_smith_growth" | "fuji" | "pear" | "orange" => (15.0, 50.0),
            "beefsteak_tomato" | "beefsteak_tomato_misshapen" | "bell_pepper" | "carrot" => {
                (70.0, 130.0)
            }
            "banana" => (40.0, 80.0),
            other => panic!("no expectation for preset {other}"),
        };
        let h = hue(stalk);
        assert!(
            (lo..hi).contains(&h),
            "{id}: stalk hue {h:.1}° outside {lo}–{hi}° ({stalk:?})"
        );
        let ch = hue(calyx);
        let (clo, chi) = match id {
            "granny_smith" | "granny_smith_growth" | "fuji" | "pear" => (20.0, 70.0),
            _ => (65.0, 140.0),
        };
        assert!(
            (clo..chi).contains(&ch),
            "{id}: calyx hue {ch:.1}° outside {clo}–{chi}° ({calyx:?})"
        );
        // Parts have the gloss of their own paint, not the skin's.
        let (want, skin) = match &sp.ageing.base {
            ripe::stages::ageing::spec::BaseTexture::Procedural {
                parts, roughness, ..
            } => (
                (1.0 - parts.stalk.roughness) * 255.0,
                (1.0 - roughness) * 255.0,
            ),
            _ => continue,
        };
        assert!(
            (stalk_alpha - want).abs() < 1.0,
            "{id}: stalk smoothness {stalk_alpha} against {want}"
        );
        // And are not painted with the skin's colours: a clear colour difference, or (the
        // pepper's green stalk on a green fruit) a clearly different gloss.
        let diff = (0..3)
            .map(|c| (stalk[c] - body[c]).abs())
            .fold(0.0, f32::max);
        assert!(
            diff > 30.0 || (diff > 15.0 && (want - skin).abs() > 50.0),
            "{id}: stalk {stalk:?} (smoothness {want}) looks like the body {body:?} ({skin})"
        );
    }
}

#[test]
fn part_paints_are_validated_by_json_path() {
    let sp = presets::builtin("granny_smith").unwrap();
    let mut spec = sp.ageing.clone();
    if let ripe::stages::ageing::spec::BaseTexture::Procedural { parts, .. } = &mut spec.base {
        parts.stalk.gradient.clear();
        parts.calyx.fibres = 2.0;
        parts.calyx.gradient[0].at = 0.9;
    }
    let mut v = ripe::stages::validate::Validator::new();
    v.field("ageing", |v| spec.validate(v, &ripe::Limits::default()));
    let errs: Vec<String> = v.errors().iter().map(|e| e.to_string()).collect();
    for path in [
        "ageing.base.parts.stalk.gradient:",
        "ageing.base.parts.calyx.fibres:",
        "ageing.base.parts.calyx.gradient[1].at:",
    ] {
        assert!(
            errs.iter().any(|e| e.starts_with(path)),
            "{path} in {errs:?}"
        );
    }
}

/// The atlas texels of a part kind's region (its rectangle, as the base paints it).
fn part_texels(size: u32, kind: ripe::PartKind) -> Vec<usize> {
    let rect = ripe::stages::atlas::part_rect(kind);
    let s = size as usize;
    (0..s * s)
        .filter(|&i| {
            rect.contains([
                ((i % s) as f32 + 0.5) / s as f32,
                ((i / s) as f32 + 0.5) / s as f32,
            ])
        })
        .collect()
}

#[test]
fn every_part_region_ages_with_its_species() {
    // Stalks dry and darken, sepals wilt and brown: over its species' run, at least 10 % of each
    // region an item's parts use changes by more than 10/255 in some channel (before part
    // p-systems, no p-system reached these regions and a stalk stayed fresh on a rotten fruit).
    let size = 128u32;
    let n = (size * size) as usize;
    for id in presets::ids() {
        let sp = presets::builtin(id).unwrap();
        let mut kinds: Vec<ripe::PartKind> = sp
            .shape
            .parts
            .iter()
            .filter_map(|p| match p {
                ripe::stages::shape::partspec::PartSpec::Stalk(_) => Some(ripe::PartKind::Stalk),
                ripe::stages::shape::partspec::PartSpec::Calyx(_) => Some(ripe::PartKind::Calyx),
                _ => None,
            })
            .collect();
        kinds.dedup();
        assert!(!kinds.is_empty(), "{id} has parts");
        let bake = Bake::new(&sp, 3, size).unwrap();
        let base = bake.base_albedo().to_vec();
        let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
        let (t0, t1) = (bake.start_time(), bake.end_time());
        for kind in kinds {
            let texels = part_texels(size, kind);
            let mut changed = vec![false; n];
            for q in 1..=4 {
                bake.composite(t0 + (t1 - t0) * q as f32 / 4.0, &mut al, &mut h)
                    .unwrap();
                for &i in &texels {
                    changed[i] |= (0..3).any(|ch| al[i * 4 + ch].abs_diff(base[i * 4 + ch]) > 10);
                }
            }
            let share = texels.iter().filter(|&&i| changed[i]).count() as f32 / texels.len() as f32;
            assert!(
                share >= 0.10,
                "{id}: only {share:.3} of the {kind:?} region changes over its ageing"
            );
        }
    }
}

#[test]
fn part_ageing_is_validated_by_json_path_and_not_seeded() {
    let sp = presets::builtin("beefsteak_tomato").unwrap();
    let k = sp
        .ageing
        .psystems
        .iter()
        .position(|p| p.part.is_some())
        .expect("the tomato has a part p-system");
    let mut spec = sp.ageing.clone();
    {
        let p = &mut spec.psystems[k];
        let part = p.part.as_mut().unwrap();
        part.spread_days = -1.0;
        part.jitter_days = f32::NAN;
        p.initial_particles = 3;
        p.emission.spontaneous_per_day = 2.0;
    }
    let mut v = ripe::stages::validate::Validator::new();
    v.field("ageing", |v| spec.validate(v, &ripe::Limits::default()));
    let errs: Vec<String> = v.errors().iter().map(|e| e.to_string()).collect();
    for path in [
        format!("ageing.psystems[{k}].part.spread_days:"),
        format!("ageing.psystems[{k}].part.jitter_days:"),
        format!("ageing.psystems[{k}].initial_particles:"),
        format!("ageing.psystems[{k}].emission.spontaneous_per_day:"),
    ] {
        assert!(
            errs.iter().any(|e| e.starts_with(&path)),
            "{path} in {errs:?}"
        );
    }
    // A part p-system ages its region on its own schedule: a runtime seed of it is refused,
    // naming the argument, and changes nothing.
    let mut m = ripe::stages::ageing::Manager::new(&sp, 1, 64).unwrap();
    let name = sp.ageing.psystems[k].name.clone();
    let before = m.albedo().to_vec();
    let err = m.seed_particles(&name, 0.5, 0.3, 0.01).unwrap_err();
    assert!(
        matches!(
            err,
            ripe::Error::Argument {
                name: "psystem",
                ..
            }
        ),
        "{err:?}"
    );
    assert_eq!(m.albedo(), &before[..]);
}

#[test]
fn parts_age_the_same_live_step_by_step_and_baked() {
    // Step by step the live manager composites only the texels a step touched: a part region's
    // texels must be among them while they mature, or live and baked part ways.
    let size = 48u32;
    let n = (size * size) as usize;
    for id in ["beefsteak_tomato", "banana", "carrot", "fuji"] {
        let sp = presets::builtin(id).unwrap();
        let bake = Bake::new(&sp, 4, size).unwrap();
        let mut m = ripe::stages::ageing::Manager::new(&sp, 4, size).unwrap();
        let (mut al, mut h) = (vec![0u8; n * 4], vec![0u16; n]);
        let mut checked = 0;
        let mut step = 0u32;
        while m.sim_time() < m.end_time() {
            m.step(m.time_step()).unwrap();
            step += 1;
            if step % 23 == 0 || m.sim_time() >= m.end_time() {
                bake.composite(m.sim_time(), &mut al, &mut h).unwrap();
                assert!(al == m.albedo(), "{id}: albedo differs at {}", m.sim_time());
                assert!(h == m.height(), "{id}: height differs at {}", m.sim_time());
                checked += 1;
            }
        }
        assert!(checked > 5, "{id}: {checked} checks");
    }
}

#[test]
fn surface_patterns_are_validated_by_json_path() {
    use ripe::stages::ageing::spec::{BaseTexture, PoleEnd, SurfaceField};
    let sp = presets::builtin("granny_smith").unwrap();
    let mut spec = sp.ageing.clone();
    let BaseTexture::Procedural { layers, .. } = &mut spec.base else {
        panic!("granny_smith has a procedural base");
    };
    layers[0].surface = Some(SurfaceField::Noise {
        cell_mm: 0.0,
        octaves: 9,
        low: 0.6,
        high: 0.5,
        salt: 0,
    });
    layers[1].surface = Some(SurfaceField::Speckles {
        spacing_mm: 2.0,
        density: 0.5,
        radius_mm: 1.5,
        salt: 0,
    });
    layers[2].surface = Some(SurfaceField::Product {
        of: vec![SurfaceField::Streaks {
            count: 0,
            width_mm: f32::NAN,
            jitter: 0.5,
            breaks: 1.0,
            fade_mm: -1.0,
            salt: 0,
        }],
    });
    layers[3].surface = Some(SurfaceField::Max {
        of: vec![
            SurfaceField::Ribs {
                count: 4,
                phase: 1.5,
                width_mm: 0.0,
                vary: 0.5,
                cell_mm: -2.0,
                fade_mm: 0.0,
                salt: 0,
            },
            SurfaceField::Pole {
                end: PoleEnd::Tip,
                keys: vec![[3.0, 1.0], [2.0, 0.5], [4.0, 1.5]],
            },
        ],
    });
    let mut v = ripe::stages::validate::Validator::new();
    v.field("ageing", |v| spec.validate(v, &ripe::Limits::default()));
    let errs: Vec<String> = v.errors().iter().map(|e| e.to_string()).collect();
    for path in [
        "ageing.base.layers[3].surface.of[0].phase:",
        "ageing.base.layers[3].surface.of[0].width_mm:",
        "ageing.base.layers[3].surface.of[0].cell_mm:",
        "ageing.base.layers[3].surface.of[1].keys[1]:",
        "ageing.base.layers[3].surface.of[1].keys[2][1]:",
        "ageing.base.layers[0].surface.cell_mm:",
        "ageing.base.layers[0].surface.octaves:",
        "ageing.base.layers[0].surface.high:",
        "ageing.base.layers[1].surface.radius_mm:",
        "ageing.base.layers[2].surface.of[0].count:",
        "ageing.base.layers[2].surface.of[0].width_mm:",
        "ageing.base.layers[2].surface.of[0].breaks:",
        "ageing.base.layers[2].surface.of[0].fade_mm:",
    ] {
        assert!(
            errs.iter().any(|e| e.starts_with(path)),
            "{path} in {errs:?}"
        );
    }
}

#[test]
fn a_part_p_system_covers_nothing_after_its_end() {
    // Part texels are queued at their own onsets; one whose onset falls at or after the
    // p-system's end is never covered, as a front stops at the end (before: every onset was
    // covered, however late).
    let mut sp = presets::builtin("beefsteak_tomato").unwrap();
    let k = sp
        .ageing
        .psystems
        .iter()
        .position(|p| p.part.is_some())
        .expect("the tomato has a part p-system");
    let start = sp.ageing.psystems[k]
        .start_days
        .unwrap_or(sp.ageing.start_days);
    {
        let p = &mut sp.ageing.psystems[k];
        let part = p.part.as_mut().unwrap();
        part.spread_days = 10.0;
        part.jitter_days = 0.0;
        p.end_days = Some(start + 5.0);
    }
    let size = 64u32;
    let bake = Bake::new(&sp, 3, size).unwrap();
    let arrival = bake
        .arrival_map(k)
        .expect("the part layer has an arrival map");
    let covered: Vec<f32> = arrival.iter().copied().filter(|a| a.is_finite()).collect();
    assert!(!covered.is_empty(), "the region's first half is covered");
    let end = start + 5.0;
    assert!(
        covered.iter().all(|&a| a < end),
        "a part texel covered at {} after the end {end}",
        covered.iter().cloned().fold(f32::MIN, f32::max)
    );
    let region = part_texels(
        size,
        sp.ageing.psystems[k].part.as_ref().unwrap().region.kind(),
    );
    assert!(
        covered.len() < region.len() * 3 / 4,
        "about half the region's onsets fall before the end: {} of {}",
        covered.len(),
        region.len()
    );
}

/// A species' day-0 base albedo at `size`² with each body texel's place on the surface: its
/// point ([`SurfacePoint::at_texel`], radius from the axis and turn around in mm) and its
/// body-local `v` ([`Grid::local_uv`]). Only those two accessors place a texel, so the measure
/// holds for any chart layout (band and caps alike); branch slots are left out.
struct SkinSample {
    albedo: Vec<u8>,
    /// Per body texel: its index, turn, radius in mm, local `v`.
    texels: Vec<(usize, f32, f32, f32)>,
}

fn skin_sample(id: &str, size: u32) -> SkinSample {
    use ripe::stages::ageing::grid::{Grid, NO_CHART};
    use ripe::stages::ageing::surface::SurfacePoint;
    let sp = presets::builtin(id).unwrap();
    let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
    let prep = ripe::PreparedAgeing::new(&sp.ageing, &metric, &ripe::Limits::default()).unwrap();
    let grid = Grid::new(&metric).unwrap();
    let body =
        |c: u8| c == 0 || (c != NO_CHART && u16::from(c) > ripe::stages::atlas::BRANCH_SLOTS);
    let texels = (0..grid.len())
        .filter(|&i| body(grid.chart[i]))
        .map(|i| {
            let p = SurfacePoint::at_texel(&grid, i);
            (i, p.turn, p.r, grid.local_uv(i).1)
        })
        .collect();
    SkinSample {
        albedo: prep.base().albedo.clone(),
        texels,
    }
}

impl SkinSample {
    fn rgb(&self, i: usize) -> [f32; 3] {
        [0, 1, 2].map(|c| f32::from(self.albedo[i * 4 + c]) / 255.0)
    }

    fn luma(&self, i: usize) -> f32 {
        let [r, g, b] = self.rgb(i);
        0.2126 * r + 0.7152 * g + 0.0722 * b
    }

    /// Mean of `f` over the body texels that `keep(turn, r, v)` selects, and their count.
    fn mean(&self, keep: impl Fn(f32, f32, f32) -> bool, f: impl Fn(usize) -> f32) -> (f32, usize) {
        let (mut sum, mut n) = (0.0f64, 0usize);
        for &(i, t, r, v) in &self.texels {
            if keep(t, r, v) {
                sum += f64::from(f(i));
                n += 1;
            }
        }
        ((sum / n.max(1) as f64) as f32, n)
    }
}

/// Distance in mm around the body from turn `t` at radius `r` to the nearest of `count` meridians
/// at turns `(k + phase) / count`.
fn to_meridian_mm(t: f32, r: f32, count: f32, phase: f32) -> f32 {
    let x = t * count - phase;
    (x - x.round()).abs() * std::f32::consts::TAU * r / count
}

#[test]
fn banana_ridges_are_faint_lighter_and_darker_bands_and_both_tips_are_dark() {
    // A Cavendish's ridges (its section's 5 angles, at turns k / 5) show as faint bands that are
    // lighter in places and darker in others along their length, not one continuous dark line
    // (the chart paint drew them darker everywhere): on the mid body, texels within 0.5 mm of a
    // ridge are lighter than the faces' median by more than 4/255 for at least 10 % of them and
    // darker for at least 10 %. Both ends are green-brown or dark within 4 mm of the axis
    // (measured on the surface), the middle yellow.
    let s = skin_sample("banana", 512);
    let mid = |v: f32| (0.25..0.75).contains(&v);
    let mut faces: Vec<f32> = s
        .texels
        .iter()
        .filter(|&&(_, t, r, v)| mid(v) && to_meridian_mm(t, r, 5.0, 0.5) < 3.0)
        .map(|&(i, ..)| s.luma(i))
        .collect();
    faces.sort_by(f32::total_cmp);
    let face = faces[faces.len() / 2];
    let ridge: Vec<f32> = s
        .texels
        .iter()
        .filter(|&&(_, t, r, v)| mid(v) && to_meridian_mm(t, r, 5.0, 0.0) < 0.5)
        .map(|&(i, ..)| s.luma(i) - face)
        .collect();
    let share = |f: &dyn Fn(f32) -> bool| {
        ridge.iter().filter(|&&d| f(d)).count() as f32 / ridge.len() as f32
    };
    let (lighter, darker) = (share(&|d| d > 4.0 / 255.0), share(&|d| d < -4.0 / 255.0));
    println!(
        "banana ridges: {} texels, {lighter:.2} lighter, {darker:.2} darker than the faces",
        ridge.len()
    );
    assert!(ridge.len() > 500 && faces.len() > 500);
    assert!(
        lighter >= 0.1,
        "ridges lighter on only {lighter:.2} of their length"
    );
    assert!(
        darker >= 0.1,
        "ridges darker on only {darker:.2} of their length"
    );
    let (body, _) = s.mean(|_, _, v| mid(v), |i| s.luma(i));
    for (end, root) in [("stem end", true), ("flower end", false)] {
        let (tip, n) = s.mean(|_, r, v| r < 4.0 && (v < 0.5) == root, |i| s.luma(i));
        println!("banana {end}: luma {tip:.3} over {n} texels (body {body:.3})");
        assert!(
            n > 0 && tip < body - 0.15,
            "{end}: luma {tip} against the body's {body}"
        );
    }
}

#[test]
fn tomato_shoulders_are_tinted_only_around_the_stem_scar() {
    // A beefsteak tomato's stem end (local v = 1) keeps a darker, greener tint around the scar,
    // strongest in the grooves between the lobes (8 lobes at turns k / 8), fading out by about
    // 35 mm from the axis; the blossom end at the same radii is evenly red. Measured on the
    // surface: the green-to-red ratio 12-25 mm from the axis is higher at the stem end than at
    // the blossom end, and there the grooves are greener than the lobes (the chart paint had
    // no groove tint at all); the scar itself (within 3 mm of the axis) is tan, not red.
    for id in ["beefsteak_tomato", "beefsteak_tomato_misshapen"] {
        let s = skin_sample(id, 512);
        let gr = |i: usize| {
            let c = s.rgb(i);
            c[1] / c[0].max(1e-3)
        };
        let ring = |r: f32| (12.0..25.0).contains(&r);
        let (stem, _) = s.mean(|_, r, v| ring(r) && v >= 0.5, gr);
        let (blossom, _) = s.mean(|_, r, v| ring(r) && v < 0.5, gr);
        let groove = |t: f32, r: f32| to_meridian_mm(t, r, 8.0, 0.5) < 1.5;
        let lobe = |t: f32, r: f32| to_meridian_mm(t, r, 8.0, 0.0) < 1.5;
        let (stem_groove, n) = s.mean(|t, r, v| ring(r) && v >= 0.5 && groove(t, r), gr);
        let (stem_lobe, _) = s.mean(|t, r, v| ring(r) && v >= 0.5 && lobe(t, r), gr);
        let (blossom_groove, _) = s.mean(|t, r, v| ring(r) && v < 0.5 && groove(t, r), gr);
        let (blossom_lobe, _) = s.mean(|t, r, v| ring(r) && v < 0.5 && lobe(t, r), gr);
        println!(
            "{id}: g/r stem ring {stem:.3}, blossom ring {blossom:.3}; grooves {stem_groove:.3} \
             lobes {stem_lobe:.3} at the stem ({n} texels), {blossom_groove:.3} {blossom_lobe:.3} at the blossom end"
        );
        assert!(
            stem > blossom + 0.04,
            "{id}: shoulders {stem} against {blossom}"
        );
        assert!(
            stem_groove > stem_lobe + 0.03,
            "{id}: stem-end grooves {stem_groove} against lobes {stem_lobe}"
        );
        assert!(
            (blossom_groove - blossom_lobe).abs() < 0.015,
            "{id}: blossom-end grooves {blossom_groove} against lobes {blossom_lobe}"
        );
        let (scar, n) = s.mean(|_, r, v| r < 3.0 && v >= 0.5, gr);
        assert!(n > 0 && scar > 0.6, "{id}: scar g/r {scar} over {n} texels");
    }
}

#[test]
fn pepper_grooves_keep_their_width_in_mm_from_pole_to_pole() {
    // A bell pepper's grooves (between its 4 lobes, at turns (k + ½) / 4) are darker, and the
    // darkening is as wide in mm where the body is narrow as where it is widest: the half-depth
    // width of the luminance dip on the shoulders (local v 0.14-0.2 and 0.83-0.87, about 22-25
    // mm from the axis) is within 25 % of that at the widest (v 0.5-0.6, about 40 mm); a band
    // of chart `u` is proportionally narrower in mm where the radius is smaller.
    let s = skin_sample("bell_pepper", 512);
    let width = |band: &dyn Fn(f32) -> bool| {
        // Mean luma in 0.5 mm bins of distance from the nearest groove, out to 12 mm.
        let bins: Vec<f32> = (0..24)
            .map(|b| {
                let (lo, hi) = (b as f32 * 0.5, b as f32 * 0.5 + 0.5);
                s.mean(
                    |t, r, v| band(v) && (lo..hi).contains(&to_meridian_mm(t, r, 4.0, 0.5)),
                    |i| s.luma(i),
                )
                .0
            })
            .collect();
        let far = bins[18..].iter().sum::<f32>() / 6.0;
        let depth = far - bins[0];
        let half = bins
            .iter()
            .position(|&l| far - l < depth * 0.5)
            .unwrap_or(24);
        (half as f32 * 0.5, depth)
    };
    let (narrow, d0) = width(&|v| (0.14..0.2).contains(&v) || (0.83..0.87).contains(&v));
    let (wide, d1) = width(&|v| (0.5..0.6).contains(&v));
    println!(
        "pepper grooves: half-depth at {narrow} mm near the poles (dip {d0:.3}), {wide} mm at \
         the widest (dip {d1:.3})"
    );
    assert!(d0 > 0.01 && d1 > 0.01, "grooves are not darker: {d0} {d1}");
    assert!(
        (narrow / wide - 1.0).abs() <= 0.25,
        "groove half-width {narrow} mm near the poles, {wide} mm at the widest"
    );
}
#[test]
fn fronts_cross_the_cap_cuts() {
    // Near each cut the band and the cap both hold the surface (the cut's ghosts); a texel and
    // its twin are the same surface point, so a lesion's arrival there must agree: covered in
    // one chart means covered in the other, within the time a front needs for the texel or so
    // that separates their centres. Before twinning (a chart's ghosts computed alone) a lesion
    // stopped dead at a cut and the ghost texels stayed bare.
    for (id, names, seed, size, day) in [
        (
            "granny_smith",
            &["blotch", "pit"][..],
            3u64,
            256u32,
            40.0f32,
        ),
        (
            "beefsteak_tomato",
            &["lesion", "sporulation"][..],
            2,
            256,
            16.0,
        ),
    ] {
        let sp = presets::builtin(id).unwrap();
        let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
        let grid = ripe::stages::ageing::grid::Grid::new(&metric).unwrap();
        let (mut pairs, mut both, mut one) = (0usize, 0usize, 0usize);
        for item in seed..seed + 12 {
            let bake = Bake::with_metric(&sp, item, size, metric.clone()).unwrap();
            for name in names {
                let k = bake.psystem_names().iter().position(|n| n == name).unwrap();
                let arr = bake.arrival_map(k).unwrap();
                println!(
                    "layers {:?} ({} maps), session {}, first arrival {}",
                    bake.psystem_names(),
                    bake.psystem_count(),
                    bake.has_session_layers(),
                    arr.iter().copied().fold(f32::INFINITY, f32::min)
                );
                for i in 0..grid.len() {
                    let Some(j) = grid.twin_of(i) else { continue };
                    pairs += 1;
                    let (a, b) = (arr[i] <= day, arr[j] <= day);
                    if a && b {
                        both += 1;
                    } else if a != b {
                        one += 1;
                    }
                }
            }
        }
        println!("{id}: {pairs} twin pairs, {both} covered on both sides, {one} on one side");
        assert!(pairs > 1000, "{id}: {pairs} twin pairs");
        assert!(
            both > 20,
            "{id}: lesions reach the cuts ({both} pairs covered)"
        );
        // Covered on one side only: the outline passing between the two centres (a ghost
        // the lesion ended short of, its owned twin covered). With the sector caps (larger caps,
        // longer cuts) Granny Smith gives 3,452 such pairs against 12,104 on both sides; with
        // disc caps 3,334 against 13,756; with the twins disabled 13,570 against 470 (all on
        // items 3-6). The share swings with where the lesions land: when Granny Smith's branch
        // slots widened (2026-12-25; the particles land by area, slots included) items 3-6 gave
        // 3,912 against 8,534 (item 3 alone 1,524 against 2,274) and items 3-14 9,860 against
        // 31,944; so twelve items.
        assert!(
            one * 3 <= both,
            "{id}: {one} twin pairs covered on one side only against {both} on both"
        );
    }
}

#[test]
fn a_squeeze_next_to_a_cut_covers_both_charts_at_once() {
    // A bruise seeded on the band 1 mm inside its cut, 8 mm in radius: the cap beside it is
    // covered at once beyond the cut's ghost margin too (the twins alone reach only that
    // margin, so before the disc was laid in every body chart the cap side stopped there).
    let sp = presets::builtin("granny_smith").unwrap();
    let size = 256u32;
    let metric = ripe::stages::shape::surface_metric(&sp, size).unwrap();
    let grid = ripe::stages::ageing::grid::Grid::new(&metric).unwrap();
    let caps = metric.layout.caps.expect("caps");
    let ghost = atlas::GHOST / caps.length;
    let s = size as usize;
    let centre = (0..grid.len())
        .find(|&i| {
            grid.chart[i] == 0 && grid.is_owned(i) && {
                let a = caps.arc_at(grid.local[i][1]);
                a > caps.cut[0] && a < caps.cut[0] + 0.3 * ghost
            }
        })
        .expect("a band texel next to the root cut");
    let uv = [
        ((centre % s) as f32 + 0.5) / size as f32,
        ((centre / s) as f32 + 0.5) / size as f32,
    ];
    let mut m = ripe::AgeingManager::new(&sp, 1, size).unwrap();
    m.seek(1.0).unwrap();
    m.seed_particles("bruise", uv[0], uv[1], 0.008).unwrap();
    let now = m.sim_time();
    // The seeded bruise is a session layer: the bake holds its maps after the scheduled ones.
    let bake = Bake::from_manager(&m).unwrap();
    let k = bake
        .psystem_names()
        .iter()
        .rposition(|n| *n == "bruise")
        .unwrap();
    let arr = bake.arrival_map(k).unwrap();
    let deep_in_cap = (0..grid.len())
        .filter(|&i| {
            usize::from(grid.chart[i]) == ripe::stages::ageing::grid::CAP_INDEX
                && grid.is_owned(i)
                && caps.arc_at(grid.local[i][1]) < caps.cut[0] - ghost
                && arr[i] <= now
        })
        .count();
    let band = (0..grid.len())
        .filter(|&i| grid.chart[i] == 0 && grid.is_owned(i) && arr[i] <= now)
        .count();
    println!(
        "bruise at {uv:?}: {band} band texels, {deep_in_cap} cap texels past the ghost margin"
    );
    assert!(band > 10, "{band} band texels covered");
    assert!(
        deep_in_cap > 0,
        "the cap past the ghost margin is bare at the squeeze"
    );
}
