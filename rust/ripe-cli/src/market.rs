//! `ripe market`: the main job. A small virtual market with no arguments: several species, each
//! standard (deformity 0) and misshapen, at the start, middle and end of their ageing, laid out
//! on a shelf (one shelf board per species, items side by side, each in its rest pose, set down
//! upright and let go, so bananas and carrots lie on their sides, then turned about +Y: a lying
//! item along the board, the others by a seeded yaw); written as one glTF scene with one node per item and their textures, a manifest (JSON, CSV),
//! and a contact-sheet preview drawn by `ripe render`'s rasterizer.

use std::path::PathBuf;

use ripe::Mesh;
use ripe::export::gltf::{Material, Node, Scene, to_glb};
use ripe::stages::rng;
use serde_json::json;

use crate::common::{GRADE_CSV_HEADER, Progress, grade_csv, grade_json, json_text, parallel_map};
use crate::out::{OutDir, write};
use crate::{Failure, produce, render};

/// Texture edge of a market's items: 512², as `ripe generate` (0.3–0.4 mm per texel on an
/// apple: it reads at arm's length in a headset; 256² pixelated, 0.6–0.8 mm).
pub const DEFAULT_SIZE: u32 = 512;
/// Texture edge of `--small` markets (the tests').
pub const SMALL_SIZE: u32 = 64;

/// The arguments of `ripe market`.
pub struct Args {
    /// Output folder.
    pub out: PathBuf,
    /// A reduced market (for the tests): two species, small textures.
    pub small: bool,
    /// Texture edge in texels of every item.
    pub size: u32,
    /// First seed.
    pub seed: u64,
    /// Worker threads.
    pub threads: usize,
    /// Overwrite existing files.
    pub force: bool,
}

/// Species of the full market, in shelf order (those the library ships; others are skipped).
pub const SPECIES: &[&str] = &[
    "granny_smith",
    "granny_smith_growth",
    "fuji",
    "beefsteak_tomato",
    "beefsteak_tomato_misshapen",
    "orange",
    "pear",
    "banana",
    "carrot",
    "bell_pepper",
];
/// Deformities of the standard and the misshapen items.
pub const DEFORMITIES: [f32; 2] = [0.0, 0.8];
/// Ages, as fractions of each species' ageing range.
pub const AGES: [f32; 3] = [0.0, 0.5, 1.0];

/// Gap between items on a board, metres.
const GAP: f32 = 0.03;
/// Vertical distance between boards, metres.
const BOARD_PITCH: f32 = 0.32;
/// Boards per bay of shelving.
const LEVELS: usize = 5;
/// Board thickness and depth, and upright thickness, metres.
const BOARD_T: f32 = 0.02;
const UPRIGHT_T: f32 = 0.02;
const BOARD_D: f32 = 0.32;

struct Planned {
    species: usize,
    seed: u64,
    deformity: f32,
    day: f32,
}

/// An axis-aligned box mesh (shelf board) with outward normals.
fn board(w: f32, t: f32, d: f32) -> Mesh {
    let mut m = Mesh::default();
    let (x, y, z) = (w / 2.0, t / 2.0, d / 2.0);
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    for (n, u, v) in faces {
        let base = m.positions.len() as u32;
        for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            let p: [f32; 3] =
                std::array::from_fn(|k| (n[k] + su * u[k] + sv * v[k]) * [x, y, z][k]);
            m.positions.push(p);
            m.normals.push(n);
        }
        m.indices
            .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    m
}

/// Runs `ripe market`.
pub fn run(a: &Args) -> Result<(), Failure> {
    let known: Vec<&str> = ripe::presets::ids().collect();
    let mut ids: Vec<&str> = SPECIES
        .iter()
        .copied()
        .filter(|s| known.contains(s))
        .collect();
    if ids.is_empty() {
        ids = known.clone();
    }
    if a.small {
        ids.truncate(2);
    }
    if ids.is_empty() {
        return Err(Failure::new(
            "the library ships no presets to fill a market with",
        ));
    }
    let size = a.size;
    let species: Vec<ripe::Species> = ids
        .iter()
        .map(|id| ripe::presets::builtin(id))
        .collect::<Result<_, _>>()?;

    let out = OutDir::create(&a.out, a.force)?;
    let names = [
        "market.glb",
        "manifest.json",
        "manifest.csv",
        "preview.png",
        "shelf.png",
    ]
    .map(String::from);
    out.claim_all(&names)?;

    // The plan: per species, standard and misshapen at each age, each item its own seed.
    let mut plan = Vec::new();
    for (si, s) in species.iter().enumerate() {
        let (t0, t1) = produce::time_range(s, a.seed)?;
        for &deformity in &DEFORMITIES {
            for &age in &AGES {
                let seed = a.seed + plan.len() as u64;
                plan.push(Planned {
                    species: si,
                    seed,
                    deformity,
                    day: t0 + age * (t1 - t0),
                });
            }
        }
    }

    // Shapes, species by species (each batch over the cores).
    let bar = Progress::new("shapes", plan.len());
    let mut variants = Vec::with_capacity(plan.len());
    for (si, s) in species.iter().enumerate() {
        let items: Vec<(u64, f32)> = plan
            .iter()
            .filter(|p| p.species == si)
            .map(|p| (p.seed, p.deformity))
            .collect();
        let offset = variants.len();
        variants.extend(produce::variants(s, &items, a.threads, &|done, _| {
            bar.tick(offset + done, plan.len());
            true
        })?);
    }

    // Textures at each item's age, over the cores.
    let preps: Vec<produce::Prep> = species
        .iter()
        .map(|s| produce::Prep::new(s, size))
        .collect::<Result<_, _>>()?;
    let bar = Progress::new("textures", plan.len());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let materials = parallel_map(&plan, a.threads, |i, p| {
        let baked = preps[p.species].baked(p.seed, &variants[i].lods[0])?;
        let look = baked.at(p.day)?;
        let grade = baked.grade(&species[p.species], &variants[i], p.day)?;
        let mm = produce::mm_per_texel(&variants[i].lods[0], size);
        let m = produce::material(&label(&species[p.species], p), &look, mm)?;
        bar.tick(
            done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1,
            plan.len(),
        );
        Ok((m, grade))
    })?;
    let (materials, grades): (Vec<_>, Vec<_>) = materials.into_iter().unzip();

    // Layout: bays of LEVELS boards, one board per species (first species top left), items
    // left to right resting on their board, every board as wide as the widest row.
    let idx_of: Vec<Vec<usize>> = (0..species.len())
        .map(|si| (0..plan.len()).filter(|&i| plan[i].species == si).collect())
        .collect();
    // Each item as it rests: set down upright and let go (bananas and carrots fall onto their
    // sides, the others stand), then turned about +Y (`shelf_rotation`: a lying item along the
    // board, by the library's rule, `rest::shelf_facts`); the bounds of its LOD 0 so placed, so
    // no item reaches into its neighbour or the uprights.
    let facts = variants
        .iter()
        .map(|v| ripe::stages::shape::rest::shelf_facts(&v.lods[0]))
        .collect::<Result<Vec<_>, _>>()?;
    let placed: Vec<([f32; 4], [f32; 3], [f32; 3])> = (0..plan.len())
        .map(|i| {
            let q = shelf_rotation(&facts[i], plan[i].seed);
            let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
            for &p in &variants[i].lods[0].positions {
                let r = quat_rotate(q, p);
                for k in 0..3 {
                    lo[k] = lo[k].min(r[k]);
                    hi[k] = hi[k].max(r[k]);
                }
            }
            (q, lo, hi)
        })
        .collect();
    let footprint = |i: usize| placed[i].2[0] - placed[i].1[0];
    let board_w = idx_of
        .iter()
        .map(|idx| idx.iter().map(|&i| footprint(i)).sum::<f32>() + GAP * (idx.len() as f32 + 1.0))
        .fold(0.0f32, f32::max);
    let bays = species.len().div_ceil(LEVELS);
    let bay_x =
        |bay: usize| (bay as f32 - (bays as f32 - 1.0) / 2.0) * (board_w + 2.0 * UPRIGHT_T + GAP);
    let board_y = |si: usize| (LEVELS - 1 - si % LEVELS) as f32 * BOARD_PITCH;
    let mut nodes = Vec::new();
    let mut rows = Vec::new();
    let mut csv = format!(
        "node,species,preset_hash,seed,deformity,day,size_x_m,size_y_m,size_z_m,deviation,triangles,x_m,y_m,z_m,generator,output_version,preset_format,{GRADE_CSV_HEADER}\n",
    );
    for (si, sp) in species.iter().enumerate() {
        let idx = &idx_of[si];
        let widths: Vec<f32> = idx.iter().map(|&i| footprint(i)).collect();
        let total: f32 = widths.iter().sum::<f32>() + GAP * (widths.len() as f32 + 1.0);
        let top = board_y(si) + BOARD_T / 2.0;
        let mut x = bay_x(si / LEVELS) - total / 2.0 + GAP;
        for (k, &i) in idx.iter().enumerate() {
            let mesh = &variants[i].lods[0];
            let b = mesh.bounds();
            let (rotation, lo, hi) = placed[i];
            // Rested and turned, its lowest point on the board and its box centred in its slot.
            let translation = [
                x + widths[k] / 2.0 - (lo[0] + hi[0]) / 2.0,
                top - lo[1],
                -(lo[2] + hi[2]) / 2.0,
            ];
            x += widths[k] + GAP;
            let p = &plan[i];
            let name = label(sp, p);
            let v = &variants[i];
            let size_m = b.size();
            csv.push_str(&format!(
                "{name},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                sp.id,
                v.preset_hash,
                p.seed,
                p.deformity,
                p.day,
                size_m[0],
                size_m[1],
                size_m[2],
                v.deviation,
                mesh.triangle_count(),
                translation[0],
                translation[1],
                translation[2],
                ripe::GENERATOR,
                ripe::output_version(),
                ripe::preset_format_version(),
                grade_csv(&grades[i]),
            ));
            rows.push(json!({
                "node": name, "species": sp.id, "preset_hash": v.preset_hash, "seed": p.seed,
                "deformity": p.deformity, "day": p.day, "size_m": size_m, "deviation": v.deviation,
                "triangles": mesh.triangle_count(), "translation_m": translation,
                "rotation_xyzw": rotation, "rest_down": facts[i].down,
                "grade": grade_json(&grades[i]),
            }));
            let mut extras = crate::generate::item_extras(sp, v, 0);
            extras["day"] = json!(p.day);
            nodes.push(Node {
                name,
                mesh,
                material: i,
                translation,
                rotation,
                extras: Some(extras),
            });
        }
    }
    // The shelving: one board mesh shared by every board, two uprights per bay.
    let board_mesh = board(board_w, BOARD_T, BOARD_D);
    let upright_h = LEVELS as f32 * BOARD_PITCH;
    let upright_mesh = board(UPRIGHT_T, upright_h, BOARD_D);
    let wood = materials.len();
    let mut all_materials: Vec<Material> = materials;
    all_materials.push(Material::plain("shelf", [0.42, 0.3, 0.2, 1.0], 0.8));
    for si in 0..species.len() {
        nodes.push(Node {
            name: format!("shelf board {}", si + 1),
            mesh: &board_mesh,
            material: wood,
            translation: [bay_x(si / LEVELS), board_y(si), 0.0],
            rotation: [0.0, 0.0, 0.0, 1.0],
            extras: Some(json!({ "fixture": true })),
        });
    }
    for bay in 0..bays {
        for side in [-1.0f32, 1.0] {
            nodes.push(Node {
                name: format!(
                    "shelf upright {}{}",
                    bay + 1,
                    if side < 0.0 { "L" } else { "R" }
                ),
                mesh: &upright_mesh,
                material: wood,
                translation: [
                    bay_x(bay) + side * (board_w + UPRIGHT_T) / 2.0,
                    upright_h / 2.0 - BOARD_T / 2.0 - BOARD_PITCH * 0.25,
                    0.0,
                ],
                rotation: [0.0, 0.0, 0.0, 1.0],
                extras: Some(json!({ "fixture": true })),
            });
        }
    }
    let scene = Scene {
        name: "ripe market".into(),
        nodes,
        materials: all_materials,
        extras: Some(json!({
            "generator": ripe::GENERATOR,
            "output_version": ripe::output_version(),
            "preset_format": ripe::preset_format_version(),
            "seed": a.seed,
        })),
    };
    let glb = to_glb(&scene)?;

    // Preview: a contact sheet of the items read back from the written scene, each upright in its
    // generated frame (the shelf view below shows them in their rest pose and yaw).
    let items = render::load_glb_upright(&glb).map_err(Failure::new)?;
    let (w, h, rgb) = render::contact_sheet(
        &items,
        if a.small { 96 } else { 160 },
        (DEFORMITIES.len() * AGES.len()) as u32,
    );
    let preview = ripe::export::png::rgb8(w, h, &rgb)?;
    // And the whole shelf, from a little above.
    let placed = render::load_glb_scene(&glb).map_err(Failure::new)?;
    let (sw, sh) = if a.small { (480, 320) } else { (1280, 860) };
    let refs: Vec<&render::Item> = placed.iter().collect();
    let shelf = ripe::export::png::rgb8(sw, sh, &render::render_view(&refs, sw, sh, 18.0, 20.0))?;

    write(&out.root().join("market.glb"), &glb)?;
    write(&out.root().join("preview.png"), &preview)?;
    write(&out.root().join("shelf.png"), &shelf)?;
    let manifest = json!({
        "generator": ripe::GENERATOR,
        "output_version": ripe::output_version(),
        "preset_format": ripe::preset_format_version(),
        "seed": a.seed,
        "texture_size": size,
        "units": "metres, +Y up",
        "scene": "market.glb",
        "preview": "preview.png",
        "shelf_view": "shelf.png",
        "species": species.iter().map(|s| json!({ "id": s.id, "name": s.name, "preset_hash": s.content_hash() })).collect::<Vec<_>>(),
        "items": rows,
    });
    write(&out.root().join("manifest.json"), &json_text(&manifest))?;
    write(&out.root().join("manifest.csv"), csv.as_bytes())?;
    crate::console::note(&format!(
        "wrote a market of {} items ({} species) to {}",
        plan.len(),
        species.len(),
        out.root().display()
    ));
    Ok(())
}

fn label(s: &ripe::Species, p: &Planned) -> String {
    format!(
        "{} d{:.1} day{}",
        s.id,
        p.deformity,
        crate::age::day_text(p.day)
    )
}

/// Largest turn, in degrees, of a lying item away from the board's length.
pub const LYING_JITTER_DEG: f32 = 12.0;

/// The rotation of an item on the shelf: its shelf facts' rotation (the placed rest pose, and
/// for a lying item the turn that lays its length along +X: `rest::shelf_facts`, the rule the
/// Unity layer takes from the same code through `ripe_mesh_shelf_facts`), then a turn about +Y
/// drawn from the stream `market.yaw` of its seed. A round or upright item (its rested
/// footprint less than `rest::LYING_ELONGATION` times longer than wide) gets any yaw; a lying
/// one (a banana, a carrot, a pear that fell over) stays along the board, its long axis within
/// [`LYING_JITTER_DEG`] of +X and its ends either way round, as a shelf-stacker lays them side
/// by side. (A random yaw left carrot seed 50 and a fallen pear, seed 42, pointing at the
/// shopper: seen end-on, a carrot was a disc and the pear a round apple.)
fn shelf_rotation(facts: &ripe::stages::shape::rest::ShelfFacts, seed: u64) -> [f32; 4] {
    let u = rng::unit_f32(&mut rng::stream(seed, "market.yaw", 0));
    let yaw = if facts.lying {
        let flip = if u < 0.5 { 0.0 } else { std::f32::consts::PI };
        let jitter = ((2.0 * u).fract() - 0.5) * 2.0 * LYING_JITTER_DEG.to_radians();
        flip + jitter
    } else {
        u * std::f32::consts::TAU
    };
    quat_mul(
        [0.0, libm::sinf(yaw / 2.0), 0.0, libm::cosf(yaw / 2.0)],
        facts.rotation,
    )
}

/// Hamilton product `a · b` of quaternions (x, y, z, w): `b` applied first.
fn quat_mul(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// `q · p · q⁻¹` for a unit quaternion.
fn quat_rotate(q: [f32; 4], p: [f32; 3]) -> [f32; 3] {
    let [x, y, z, w] = q;
    let t = [
        2.0 * (y * p[2] - z * p[1]),
        2.0 * (z * p[0] - x * p[2]),
        2.0 * (x * p[1] - y * p[0]),
    ];
    [
        p[0] + w * t[0] + (y * t[2] - z * t[1]),
        p[1] + w * t[1] + (z * t[0] - x * t[2]),
        p[2] + w * t[2] + (x * t[1] - y * t[0]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// How much of a placed item's longest horizontal extent a shopper in front of the board
    /// (looking along −Z) sees: its extent along +X over its longest extent across +Y.
    fn seen_length(mesh: &Mesh, q: [f32; 4]) -> f32 {
        let pts: Vec<[f32; 3]> = mesh.positions.iter().map(|&p| quat_rotate(q, p)).collect();
        let extent = |a: f32| {
            let (c, s) = (libm::cosf(a), libm::sinf(a));
            let proj = |p: &[f32; 3]| p[0] * c + p[2] * s;
            let lo = pts.iter().map(proj).fold(f32::MAX, f32::min);
            let hi = pts.iter().map(proj).fold(f32::MIN, f32::max);
            hi - lo
        };
        let longest = (0..360)
            .map(|k| extent((k as f32 * 0.5).to_radians()))
            .fold(0.0f32, f32::max);
        extent(0.0) / longest
    }

    #[test]
    fn lying_items_are_laid_along_the_board() {
        // The market's own items that lay end-on to the shopper (carrot seed 50 at deformity 0,
        // banana seed 46 and pear seed 42 at 0.8), and more lying carrots and bananas.
        let mut cases = vec![("carrot", 50, 0.0), ("banana", 46, 0.8), ("pear", 42, 0.8)];
        for seed in 0..6 {
            cases.push(("carrot", seed, 0.8));
            cases.push(("banana", seed, 0.0));
        }
        for (id, seed, deformity) in cases {
            let s = ripe::presets::builtin(id).unwrap();
            let v = ripe::generate(&s, seed, deformity).unwrap();
            let m = &v.lods[0];
            let rest = ripe::stages::shape::rest::rest_pose(m).unwrap();
            assert!(rest.down[1] > -0.9, "{id} {seed} lies: {rest:?}");
            let facts = ripe::stages::shape::rest::shelf_facts(m).unwrap();
            assert!(facts.lying, "{id} {seed} counts as lying: {facts:?}");
            let seen = seen_length(m, shelf_rotation(&facts, seed));
            assert!(
                seen >= 0.9,
                "{id} seed {seed} d {deformity}: the shopper sees {:.0} % of its length",
                seen * 100.0
            );
        }
    }

    #[test]
    fn upright_items_keep_a_seeded_yaw() {
        // Round items keep any yaw: over seeds the turn is spread, not all along +X.
        let s = ripe::presets::builtin("granny_smith").unwrap();
        let mut yaws = Vec::new();
        for seed in 0..6u64 {
            let v = ripe::generate(&s, seed, 0.0).unwrap();
            let m = &v.lods[0];
            let rest = ripe::stages::shape::rest::rest_pose(m).unwrap();
            let facts = ripe::stages::shape::rest::shelf_facts(m).unwrap();
            assert!(!facts.lying, "granny_smith {seed} stands: {facts:?}");
            let q = shelf_rotation(&facts, seed);
            let expect =
                rng::unit_f32(&mut rng::stream(seed, "market.yaw", 0)) * std::f32::consts::TAU;
            let turn = quat_mul(
                q,
                [
                    -rest.rotation[0],
                    -rest.rotation[1],
                    -rest.rotation[2],
                    rest.rotation[3],
                ],
            );
            yaws.push(2.0 * libm::atan2f(turn[1], turn[3]));
            let got = yaws[yaws.len() - 1].rem_euclid(std::f32::consts::TAU);
            assert!(
                (got - expect).abs() < 1e-3,
                "seed {seed}: yaw {got} != {expect}"
            );
        }
    }
}
