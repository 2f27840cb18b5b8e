//! The assembled shape pipeline on every shipped preset.
//!
//! `RIPE_TEST_SEEDS` (default 50, to keep the test command within its budget now that `generate`
//! measures every item's skin deviation, about 0.1 s of CPU an item; `RIPE_TEST_SEEDS=200` for
//! the long sweep) seeds per preset × deformity {0, 0.5, 1}, run with
//! `generate` on two threads: every LOD of every variant is watertight, 2-manifold,
//! consistently and outwardly wound, finite, of sphere topology with UVs in `[0, 1]`; LOD 0's
//! size lies in the preset's stated `size_mm` (its largest extent; for a long species, a banana
//! or a carrot, its length along the skin's centre line, as the standards measure a banana);
//! each LOD is within 10% of its target.
//! Then variation, spawning, forks and determinism.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use ripe::stages::shape::check::check_mesh;
use ripe::stages::shape::sample::sample;
use ripe::stages::shape::{generate, generate_batch, surface_metric};
use ripe::{Error, Limits, Mesh, Species, Variant, grading, presets};

fn seeds() -> u64 {
    std::env::var("RIPE_TEST_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50)
}

const DEFORMITIES: [f32; 3] = [0.0, 0.5, 1.0];

fn all_presets() -> Vec<Species> {
    presets::ids()
        .map(|id| presets::builtin(id).expect("built-in preset"))
        .collect()
}

/// The skin of a LOD (its indices before the first part).
fn skin(m: &Mesh) -> Mesh {
    m.sub_mesh(0, m.skin_index_count())
}

fn extent_mm(m: &Mesh) -> f32 {
    let s = skin(m).bounds().size();
    s[0].max(s[1]).max(s[2]) * 1e3
}

/// The size `size_mm` states: the skin's length along its centre line for a long species
/// (`grading::is_long`: the banana and the carrot), else its largest extent.
fn stated_size_mm(long: bool, m: &Mesh) -> f32 {
    if long {
        grading::centre_line_mm(&skin(m)).expect("the centre line converges")
    } else {
        extent_mm(m)
    }
}

/// The big sweep, generated once and shared by the tests that read it.
fn sweep() -> &'static BTreeMap<String, Vec<Variant>> {
    static SWEEP: OnceLock<BTreeMap<String, Vec<Variant>>> = OnceLock::new();
    SWEEP.get_or_init(|| {
        let n = seeds();
        let items: Vec<(u64, f32)> = (0..n).flat_map(|s| DEFORMITIES.map(|d| (s, d))).collect();
        let mut refused = Vec::new();
        let map = all_presets()
            .into_iter()
            .map(|s| {
                let (v, r) = generate_each(&s, &items);
                refused.extend(r);
                (s.id.clone(), v)
            })
            .collect();
        // Safe: set once, before the map is returned.
        let _ = REFUSED.set(refused);
        map
    })
}

/// Items `generate` refused with `Error::Geometry` (its final check: never a broken mesh),
/// as `(preset, seed, deformity, message)`; any other error fails the sweep.
static REFUSED: OnceLock<Vec<Refused>> = OnceLock::new();

/// One refused item: preset, seed, deformity, the geometry error's message.
type Refused = (String, u64, f32, String);

/// Generates every item on two threads; geometry refusals are collected, not fatal, so that
/// the sweep reports how many items of each preset cannot be made.
fn generate_each(s: &Species, items: &[(u64, f32)]) -> (Vec<Variant>, Vec<Refused>) {
    let half = items.len().div_ceil(2).max(1);
    let results: Vec<(u64, f32, ripe::Result<Variant>)> = std::thread::scope(|scope| {
        let workers: Vec<_> = items
            .chunks(half)
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|&(seed, d)| (seed, d, generate(s, seed, d)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().expect("worker"))
            .collect()
    });
    let (mut ok, mut refused) = (Vec::new(), Vec::new());
    for (seed, d, r) in results {
        match r {
            Ok(v) => ok.push(v),
            Err(Error::Geometry(m)) => refused.push((s.id.clone(), seed, d, m)),
            Err(e) => panic!("{} seed {seed} deformity {d}: {e}", s.id),
        }
    }
    (ok, refused)
}

/// Known defects, by name, so that every other item stays held to the full check; a new entry
/// needs its cause named. The five of 2026-12-15 were all `flattened` at deformity 1: it brought
/// the nodes `1 − a` closer but kept their offset jitter whole, so the centre curve bent tighter
/// than the (1 + a/2 times wider) tube's radius, its rings crossed and the solidified skin
/// folded into handles; the jitter now squashes with the offsets (`malform.rs`), which fixed
/// granny_smith and granny_smith_growth seed 16 and fuji 39 and 41. Granny_smith_growth 32 and
/// 95 and fuji 95 (handles, Euler characteristic −2 / 0 / −2, in the long sweep of 200 seeds)
/// were the same pleat by another road: a flattened body's ordinary node turns of a few degrees
/// bent its centre curve tighter than its radius (curvature × reach up to 2), so perpendicular
/// rings crossed on the inner side; the sections now tilt where they would cross (`sweep.rs`,
/// `Tube::build_frames`). The last four, valid skins out of the stated size at deformity 1, were
/// malformations that resized the item: fuji 44 (conical + flattened, 140.2 mm across against
/// 138) widened its wide end 1 + a times, and bananas 59, 111 and 127 (over-curved, 167.5–169.7
/// mm against the 170 mm minimum) kept their arc length while the chord shortened, which is right
/// (a banana is measured along its curve, and so are they now); conical now keeps the body's
/// widest radius (`malform.rs`), and a
/// growth is placed on the body its own malformations made (granny_smith_growth 32's growth
/// was swallowed by the flattening made after it). None left (2026-12-23, 200 seeds).
const KNOWN_DEFECTS: &[(&str, u64, f32)] = &[];

fn known_defect(id: &str, seed: u64, deformity: f32) -> bool {
    KNOWN_DEFECTS
        .iter()
        .any(|&(k, s, d)| k == id && s == seed && d == deformity)
}

/// Every item `generate` refuses is printed; any outside [`KNOWN_DEFECTS`] fails the test.
#[test]
fn generate_refuses_no_item_but_the_known_defects() {
    let _ = sweep();
    let refused = REFUSED.get().expect("sweep ran");
    for (id, seed, d, m) in refused {
        eprintln!("refused: {id} seed {seed} deformity {d}: {m}");
    }
    let unknown: Vec<_> = refused
        .iter()
        .filter(|(id, seed, d, _)| !known_defect(id, *seed, *d))
        .map(|(id, seed, d, _)| format!("{id} seed {seed} deformity {d}"))
        .collect();
    assert!(
        unknown.is_empty(),
        "refused outside the known defects: {unknown:?}"
    );
}

#[test]
fn every_preset_seed_and_deformity_is_a_valid_mesh() {
    let mut failures = Vec::new();
    for species in all_presets() {
        let variants = &sweep()[&species.id];
        let targets = &species.shape.mesh.lod_triangles;
        let size = species.shape.size_mm;
        let long = grading::is_long(&species.shape).expect("nominal skeleton");
        for v in variants {
            let what = format!("{} seed {} deformity {}", v.species_id, v.seed, v.deformity);
            assert_eq!(v.species_id, species.id);
            assert_eq!(v.preset_hash, species.content_hash());
            assert_eq!(v.lods.len(), targets.len(), "{what}");
            for (k, (lod, &target)) in v.lods.iter().zip(targets).enumerate() {
                // The skin with its cavities, then every part, each a closed sphere.
                let skin = skin(lod);
                let r = check_mesh(&skin);
                if !r.is_watertight_sphere() {
                    failures.push(format!("{what} LOD{k}: {r:?}"));
                }
                for (i, p) in lod.parts.iter().enumerate() {
                    let part = lod.sub_mesh(p.first_index as usize, p.index_count as usize);
                    let r = check_mesh(&part);
                    if !r.is_watertight_sphere() {
                        failures.push(format!("{what} LOD{k} part {i} {:?}: {r:?}", p.kind));
                    }
                }
                let t = skin.triangle_count() as f64;
                if (t - f64::from(target)).abs() > 0.1 * f64::from(target) {
                    failures.push(format!("{what} LOD{k}: {t} triangles for target {target}"));
                }
            }
            // The stated size is that of standard items; malformations (a twin fruit, a
            // growth, a straightened banana, a carrot's long fork) may exceed its maximum by up
            // to half, and none may make an item smaller. A curled banana keeps its length along
            // its curve, where it is measured (its bounding extent fell to 135-150 mm on 8 of 50
            // seeds at deformity 1, against the 170 mm minimum).
            let e = stated_size_mm(long, &v.lods[0]);
            let (min, max) = if v.deformity == 0.0 {
                (size.min, size.max)
            } else {
                (size.min, 1.5 * size.max)
            };
            if !(min..=max).contains(&e) && !known_defect(&v.species_id, v.seed, v.deformity) {
                failures.push(format!(
                    "{what}: size {e:.1} mm (long {long}) outside {min}..{max} mm"
                ));
            }
        }
    }
    // Summarise by preset and kind before listing the first few.
    let mut kinds: BTreeMap<String, usize> = BTreeMap::new();
    for f in &failures {
        let preset = f.split(' ').next().unwrap_or("?");
        let kind = if f.contains("MeshReport") {
            "topology"
        } else if f.contains("target") {
            "lod target"
        } else {
            "size"
        };
        *kinds.entry(format!("{preset} {kind}")).or_default() += 1;
    }
    assert!(
        failures.is_empty(),
        "{} failures {kinds:?}, first: {:#?}",
        failures.len(),
        &failures[..failures.len().min(10)]
    );
}

#[test]
fn variation_is_real() {
    for species in all_presets() {
        let variants = &sweep()[&species.id];
        let at = |d: f32| variants.iter().filter(move |v| v.deformity == d);
        // Sizes spread across seeds.
        let sizes: Vec<f32> = at(0.5).map(|v| extent_mm(&v.lods[0])).collect();
        let mean = sizes.iter().sum::<f32>() / sizes.len() as f32;
        let sd = (sizes.iter().map(|s| (s - mean) * (s - mean)).sum::<f32>() / sizes.len() as f32)
            .sqrt();
        assert!(
            sd > 0.005 * mean,
            "{}: sizes barely vary (sd {sd} mm)",
            species.id
        );
        // Shapes spread: the deviation from the base differs between seeds.
        let devs: Vec<f32> = at(0.0).map(|v| v.deviation).collect();
        let (lo, hi) = devs
            .iter()
            .fold((f32::MAX, 0.0f32), |(a, b), &d| (a.min(d), b.max(d)));
        // (Scale is factored out of the deviation, so at deformity 0 what spreads is the
        // natural shape variation over a meshing noise floor of about 0.002.)
        assert!(hi > 1.2 * lo, "{}: deviations {lo}..{hi}", species.id);
        // Deformity 1 is clearly further from the base shape than deformity 0.
        let mean_dev = |d: f32| at(d).map(|v| v.deviation).sum::<f32>() / at(d).count() as f32;
        let (d0, d5, d1) = (mean_dev(0.0), mean_dev(0.5), mean_dev(1.0));
        assert!(
            d1 > 1.5 * d0 && d5 > d0 && d1 > d5,
            "{}: mean deviation {d0} / {d5} / {d1} at deformity 0 / 0.5 / 1",
            species.id
        );
    }
}

#[test]
fn spawned_nodes_follow_the_sampled_skeleton() {
    let limits = Limits::default();
    for species in all_presets() {
        for v in &sweep()[&species.id] {
            let k = sample(&species.shape, v.seed, v.deformity, &limits).expect("sample");
            assert_eq!(
                v.spawned_nodes, k.spawned_nodes,
                "{} seed {}",
                species.id, v.seed
            );
            if v.deformity == 0.0 {
                assert_eq!(v.spawned_nodes, 0, "deformity 0 never spawns");
            }
        }
    }
    // The spawn fraction at deformity 1 is within 4 binomial σ of 1 − Π(1 − p).
    for id in ["carrot", "beefsteak_tomato_misshapen"] {
        let s = presets::builtin(id).expect("preset");
        let p = 1.0
            - s.shape
                .nodes
                .iter()
                .map(|n| 1.0 - f64::from(n.spawn.probability))
                .product::<f64>();
        let v: Vec<&Variant> = sweep()[id].iter().filter(|v| v.deformity == 1.0).collect();
        let hits = v.iter().filter(|v| v.spawned_nodes > 0).count() as f64;
        let n = v.len() as f64;
        let sigma = (n * p * (1.0 - p)).sqrt();
        assert!(
            (hits - n * p).abs() <= 4.0 * sigma,
            "{id}: {hits} of {n} spawned, expected {:.1} ± {:.1}",
            n * p,
            4.0 * sigma
        );
    }
}

/// Number of separate pieces in which the plane `y = level` cuts the mesh: the cut segments
/// are clustered by proximity (endpoints closer than `tol` metres join), so the count does not
/// depend on how the mesh is split at UV seams.
fn pieces_at(m: &Mesh, level: f32, tol: f32) -> usize {
    let mut segs: Vec<[[f32; 2]; 2]> = Vec::new();
    for t in m.indices.chunks_exact(3) {
        let mut pts = Vec::with_capacity(2);
        for k in 0..3 {
            let (a, b) = (
                m.positions[t[k] as usize],
                m.positions[t[(k + 1) % 3] as usize],
            );
            if (a[1] < level) != (b[1] < level) {
                let f = (level - a[1]) / (b[1] - a[1]);
                pts.push([a[0] + (b[0] - a[0]) * f, a[2] + (b[2] - a[2]) * f]);
            }
        }
        if let [p, q] = pts[..] {
            segs.push([p, q]);
        }
    }
    let mut parent: Vec<usize> = (0..segs.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let near = |a: [f32; 2], b: [f32; 2]| libm::hypotf(a[0] - b[0], a[1] - b[1]) < tol;
    for i in 0..segs.len() {
        for j in i + 1..segs.len() {
            let close = segs[i].iter().any(|&a| segs[j].iter().any(|&b| near(a, b)));
            if close {
                let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                parent[ri] = rj;
            }
        }
    }
    (0..segs.len())
        .filter(|&i| find(&mut parent, i) == i)
        .count()
}

#[test]
fn the_forked_carrot_forks() {
    let variants = &sweep()["carrot"];
    let forks = |v: &Variant| {
        let m = &v.lods[0];
        let b = m.bounds();
        // Scan the lower two thirds (the crown is at the top).
        (1..40).any(|k| {
            let y = b.min[1] + (b.max[1] - b.min[1]) * (k as f32 / 60.0);
            pieces_at(m, y, 1.5e-3) >= 2
        })
    };
    let spawned: Vec<&Variant> = variants.iter().filter(|v| v.spawned_nodes > 0).collect();
    assert!(spawned.len() >= 10, "too few forked carrots to judge");
    let forked = spawned.iter().filter(|v| forks(v)).count();
    assert!(
        forked as f32 >= 0.8 * spawned.len() as f32,
        "only {forked} of {} spawned carrots show two legs",
        spawned.len()
    );
    let plain: Vec<&Variant> = variants.iter().filter(|v| v.deformity == 0.0).collect();
    let false_forks = plain.iter().filter(|v| forks(v)).count();
    assert_eq!(false_forks, 0, "standard carrots must have one leg");
}

fn mesh_bytes(v: &Variant) -> Vec<u8> {
    let mut out = Vec::new();
    for m in &v.lods {
        for p in &m.positions {
            out.extend(p.iter().flat_map(|x| x.to_le_bytes()));
        }
        for n in &m.normals {
            out.extend(n.iter().flat_map(|x| x.to_le_bytes()));
        }
        for t in &m.tangents {
            out.extend(t.iter().flat_map(|x| x.to_le_bytes()));
        }
        for uv in &m.uvs {
            out.extend(uv.iter().flat_map(|x| x.to_le_bytes()));
        }
        out.extend(m.indices.iter().flat_map(|i| i.to_le_bytes()));
    }
    out.extend(v.deviation.to_le_bytes());
    out
}

#[test]
fn identical_bytes_across_runs_and_thread_counts() {
    let go = |_: usize, _: usize| true;
    for id in ["granny_smith", "carrot", "beefsteak_tomato_misshapen"] {
        let s = presets::builtin(id).expect("preset");
        let items: Vec<(u64, f32)> = (0..6u64).map(|k| (1000 + k, k as f32 / 5.0)).collect();
        let one = generate_batch(&s, &items, 1, &go).expect("batch 1");
        let two = generate_batch(&s, &items, 2, &go).expect("batch 2");
        for (k, &(seed, d)) in items.iter().enumerate() {
            let a = generate(&s, seed, d).expect("generate");
            let b = generate(&s, seed, d).expect("generate");
            let bytes = mesh_bytes(&a);
            assert_eq!(bytes, mesh_bytes(&b), "{id} item {k}: two runs differ");
            assert_eq!(bytes, mesh_bytes(&one[k]), "{id} item {k}: batch 1 differs");
            assert_eq!(bytes, mesh_bytes(&two[k]), "{id} item {k}: batch 2 differs");
            assert_eq!((one[k].seed, one[k].deformity), (seed, d));
        }
        assert_ne!(
            mesh_bytes(&one[0]),
            mesh_bytes(&one[1]),
            "{id}: seeds differ"
        );
    }
}

#[test]
fn batch_progress_and_cancel() {
    let s = presets::builtin("orange").expect("preset");
    let items: Vec<(u64, f32)> = (0..8u64).map(|k| (k, 0.5)).collect();
    let calls = std::sync::Mutex::new(Vec::new());
    let record = |done: usize, total: usize| {
        calls.lock().expect("lock").push((done, total));
        true
    };
    let out = generate_batch(&s, &items, 2, &record).expect("batch");
    assert_eq!(out.len(), 8);
    let mut c = calls.into_inner().expect("lock");
    c.sort_unstable();
    assert_eq!(c, (1..=8).map(|d| (d, 8)).collect::<Vec<_>>());
    let seen = std::sync::atomic::AtomicUsize::new(0);
    let stop = |done: usize, _: usize| {
        seen.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        done < 2
    };
    assert!(matches!(
        generate_batch(&s, &items, 2, &stop),
        Err(Error::Cancelled)
    ));
    // Workers stop after the item in hand: at most one more per thread.
    assert!(
        seen.load(std::sync::atomic::Ordering::SeqCst) <= 4,
        "cancel did not stop the batch"
    );
    let last = |done: usize, total: usize| done < total;
    assert!(matches!(
        generate_batch(&s, &items, 1, &last),
        Err(Error::Cancelled)
    ));
    assert!(generate_batch(&s, &[], 2, &stop).expect("empty").is_empty());
}

#[test]
fn surface_metric_measures_the_base_shape() {
    for species in all_presets() {
        let size = 128u32;
        let m = surface_metric(&species, size).expect("metric");
        assert_eq!(m.mm_per_texel_u.len(), (size * size) as usize);
        assert!(
            m.mm_per_texel_u
                .iter()
                .chain(&m.mm_per_texel_v)
                .all(|x| x.is_finite() && *x > 0.0),
            "{}",
            species.id
        );
        // Summing the u steps around the body at its middle gives about the circumference of
        // the base shape's widest node there; summing the v steps gives the meridian length.
        let body = m.layout.body;
        let row = ((body.v0 + body.v1) * 0.5 * size as f32) as usize;
        let around: f32 = (0..(body.u1 * size as f32) as usize)
            .map(|x| m.mm_per_texel_u[row * size as usize + x])
            .sum();
        let widest = species
            .shape
            .nodes
            .iter()
            .map(|n| n.cross_section.radius)
            .fold(0.0f32, f32::max)
            * 1e3;
        assert!(
            around > 0.3 * std::f32::consts::TAU * widest
                && around < 1.4 * std::f32::consts::TAU * widest,
            "{}: {around} mm around, widest radius {widest} mm",
            species.id
        );
        let rows = (body.v1 * size as f32) as usize;
        let band: f32 = (0..rows)
            .map(|y| m.mm_per_texel_v[y * size as usize + 3])
            .sum();
        // The band holds its share of the meridian (the caps the rest).
        let share = m.layout.caps.map_or(1.0, |c| c.band_arc[1] - c.band_arc[0]);
        let along = band / share;
        let extent = species.shape.size_mm.max;
        assert!(
            along > 0.5 * extent && along < 3.0 * extent,
            "{}: {along} mm along",
            species.id
        );
    }
    let s = presets::builtin("orange").expect("preset");
    assert!(matches!(
        surface_metric(&s, 0),
        Err(Error::Argument { name: "size", .. })
    ));
}
