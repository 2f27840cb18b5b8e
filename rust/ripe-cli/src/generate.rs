//! `ripe generate`: N variants of one species (seeds S, S+1, …) at one deformity, each exported
//! with its textures (base albedo at the start of ageing, normal map from the height), plus a
//! manifest in JSON and CSV that grades each item at that day under its species' standard
//! (defects in cm², classes; the same fields as `ripe market`'s, from `common::grade_json`). Shapes are generated over the cores by
//! `ripe::generate_batch`, textures and files by [`parallel_map`]; both keep
//! input order, so the bytes do not depend on `--threads`.

use std::path::PathBuf;

use ripe::export::gltf::{Node, Scene, to_glb};
use ripe::export::{obj, png};
use ripe::stages::shape::levels::{self, Level, LevelItem};
use serde_json::json;

use crate::common::{
    GRADE_CSV_HEADER, Progress, file_name, grade_csv, grade_json, json_text, load_species,
    parallel_map,
};
use crate::console::{check_interrupt, interrupted};
use crate::out::{OutDir, UNFINISHED, write};
use crate::{Failure, produce};

/// Output format of `ripe generate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// glTF 2.0 binary with embedded PNG textures.
    Glb,
    /// Wavefront OBJ + MTL with PNG textures beside it.
    Obj,
}

/// Variants generated, textured and written per round (bounds the memory of large batches).
pub const CHUNK: usize = 64;

/// The arguments of `ripe generate`.
pub struct Args {
    /// Preset id or file.
    pub preset: String,
    /// First seed.
    pub seed: u64,
    /// Number of variants.
    pub count: u32,
    /// Deformity in `[0, 1]`.
    pub deformity: f32,
    /// Calibrated level `K/N` instead of the deformity.
    pub level: Option<String>,
    /// Output folder.
    pub out: PathBuf,
    /// Export format.
    pub format: Format,
    /// LOD to export.
    pub lod: usize,
    /// Worker threads.
    pub threads: usize,
    /// Texture edge in texels.
    pub size: u32,
    /// Overwrite existing files.
    pub force: bool,
}

fn item_files(stem: &str, format: Format) -> Vec<String> {
    match format {
        Format::Glb => vec![format!("{stem}.glb")],
        Format::Obj => vec![
            format!("{stem}.obj"),
            format!("{stem}.mtl"),
            format!("{stem}_albedo.png"),
            format!("{stem}_normal.png"),
            format!("{stem}_roughness.png"),
        ],
    }
}

/// Runs `ripe generate`.
pub fn run(a: &Args) -> Result<(), Failure> {
    let species = load_species(&a.preset)?;
    if a.count == 0 || a.count > 10_000 {
        return Err(Failure::new(format!(
            "--count must be in [1, 10000] (got {})",
            a.count
        )));
    }
    let last = a.seed.checked_add(u64::from(a.count) - 1).ok_or_else(|| {
        Failure::new(format!(
            "--seed {} + --count {} runs past the largest seed",
            a.seed, a.count
        ))
    })?;
    let lods = species.shape.mesh.lod_triangles.len();
    if a.lod >= lods {
        return Err(lod_error(a.lod, &species.id, lods));
    }
    let seeds: Vec<u64> = (a.seed..=last).collect();
    let found = match &a.level {
        None => Vec::new(),
        Some(text) => {
            let level = Level::parse(text).map_err(|e| Failure::new(format!("--level: {e}")))?;
            parallel_map(&seeds, a.threads, |_, &s| {
                levels::find(&species, s, level).map_err(|e| Failure::new(format!("--level: {e}")))
            })?
        }
    };
    let items: Vec<(u64, f32)> = if found.is_empty() {
        seeds.iter().map(|&s| (s, a.deformity)).collect()
    } else {
        found.iter().map(|i| (i.item_seed, i.deformity)).collect()
    };
    let stems: Vec<String> = items
        .iter()
        .zip(&seeds)
        .map(|(_, s)| format!("{}_s{s}", species.id))
        .collect();

    // Claim every output before any work, so an existing file stops us before anything is written.
    let mut out = OutDir::create(&a.out, a.force)?;
    out.adopt_unfinished();
    let mut names: Vec<String> = stems.iter().flat_map(|s| item_files(s, a.format)).collect();
    names.push("manifest.json".into());
    names.push("manifest.csv".into());
    out.claim_all(&names)?;
    out.claim(UNFINISHED)?;
    // From here until the manifest is written the folder says that this run is unfinished.
    out.mark_unfinished("generate", &names)?;

    // In chunks, so that memory stays bounded on large batches: shapes over the cores, then
    // textures and file bytes over the cores, then the files, all in input order.
    let prep = produce::Prep::new(&species, a.size)?;
    let bar = Progress::new("variants", items.len());
    let done = std::sync::atomic::AtomicUsize::new(0);
    let mut rows = Vec::new();
    let mut csv = format!(
        "file,species,preset_hash,seed,deformity,size_x_m,size_y_m,size_z_m,deviation,spawned_nodes,lod,triangles,vertices,triangles_per_lod,generator,output_version,preset_format,deviation_max,scale,extent_mm,malformations,level,levels,requested_seed,redraw,{GRADE_CSV_HEADER}\n",
    );
    for (c, chunk) in items.chunks(CHUNK).enumerate() {
        let base = c * CHUNK;
        // SIGINT/SIGTERM stop the batch between items (see `console`).
        let variants = produce::variants(&species, chunk, a.threads, &|_, _| !interrupted());
        check_interrupt()?;
        let variants = variants?;
        for v in &variants {
            if a.lod >= v.lods.len() {
                return Err(lod_error(a.lod, &species.id, v.lods.len()));
            }
        }
        let files = parallel_map(&variants, a.threads, |k, v| {
            check_interrupt()?;
            // Over the item's own base: its spawned branches wear the body's skin where they
            // join it.
            let live = prep.start(v.seed, &v.lods[0])?;
            let look = live.look();
            // The item's grade at the day its textures show (the start of its ageing), measured
            // on the LOD 0 skin at the texture's size.
            let grade = live.grade(&species, v)?;
            let mesh = &v.lods[a.lod];
            let stem = &stems[base + k];
            let mut files: Vec<(String, Vec<u8>)> = Vec::new();
            match a.format {
                Format::Glb => {
                    let scene = Scene {
                        name: stem.clone(),
                        nodes: vec![Node {
                            name: stem.clone(),
                            mesh,
                            material: 0,
                            translation: [0.0; 3],
                            rotation: [0.0, 0.0, 0.0, 1.0],
                            extras: Some(item_extras(&species, v, a.lod)),
                        }],
                        materials: vec![produce::material(
                            stem,
                            &look,
                            produce::mm_per_texel(mesh, a.size),
                        )?],
                        extras: None,
                    };
                    files.push((format!("{stem}.glb"), to_glb(&scene)?));
                }
                Format::Obj => {
                    let (mtl, albedo, normal, rough) = (
                        format!("{stem}.mtl"),
                        format!("{stem}_albedo.png"),
                        format!("{stem}_normal.png"),
                        format!("{stem}_roughness.png"),
                    );
                    files.push((
                        format!("{stem}.obj"),
                        obj::obj_text(mesh, stem, &mtl, stem)?.into_bytes(),
                    ));
                    files.push((
                        mtl,
                        obj::mtl_text(
                            stem,
                            &albedo,
                            Some(&normal),
                            Some((produce::mean_roughness(&look), &rough)),
                        )
                        .into_bytes(),
                    ));
                    let opaque = png::opaque_albedo(&look.albedo);
                    files.push((albedo, png::rgba8(look.size, look.size, &opaque)?));
                    let relief = produce::relief(&look, produce::mm_per_texel(mesh, a.size));
                    let nm = png::normal_map_from_height(&look.height, look.size, relief)?;
                    files.push((normal, png::rgb8(look.size, look.size, &nm)?));
                    let r = png::roughness_from_albedo(&look.albedo);
                    files.push((rough, png::gray8(look.size, look.size, &r)?));
                }
            }
            bar.tick(
                done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1,
                items.len(),
            );
            Ok((files, grade))
        })?;
        for (k, ((v, (item_files, grade)), stem)) in
            variants.iter().zip(&files).zip(&stems[base..]).enumerate()
        {
            let found = found.get(base + k);
            for (name, bytes) in item_files {
                check_interrupt()?;
                write(&out.root().join(name), bytes)?;
            }
            let mesh = &v.lods[a.lod];
            let size = mesh.bounds().size();
            let tris: Vec<usize> = v.lods.iter().map(|m| m.triangle_count()).collect();
            let main = &item_files[0].0;
            csv.push_str(&format!(
                "{main},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                species.id,
                v.preset_hash,
                v.seed,
                v.deformity,
                size[0],
                size[1],
                size[2],
                v.deviation,
                v.spawned_nodes,
                a.lod,
                mesh.triangle_count(),
                mesh.vertex_count(),
                tris.iter()
                    .map(|t| t.to_string())
                    .collect::<Vec<_>>()
                    .join(";"),
                ripe::GENERATOR,
                ripe::output_version(),
                ripe::preset_format_version(),
            ));
            let shape = shape_fields(v, found);
            csv.pop();
            csv.push_str(&format!(
                ",{},{},{},{},{},{},{},{},{}\n",
                v.deviation_max,
                v.scale,
                extent_mm(&v.lods[0]),
                v.malformations
                    .iter()
                    .map(|m| format!("{}:{:.3}", m.name, m.strength))
                    .collect::<Vec<_>>()
                    .join(";"),
                found
                    .and_then(|f| f.level)
                    .map_or(String::new(), |l| l.k.to_string()),
                found
                    .and_then(|f| f.level)
                    .map_or(String::new(), |l| l.n.to_string()),
                found.map_or(String::new(), |f| f.seed.to_string()),
                found.map_or(String::new(), |f| f.redraw.to_string()),
                grade_csv(grade),
            ));
            rows.push(json!({
                "name": stem,
                "files": item_files.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
                "seed": v.seed,
                "deformity": v.deformity,
                "size_m": size,
                "deviation": v.deviation,
                "spawned_nodes": v.spawned_nodes,
                "triangles": mesh.triangle_count(),
                "vertices": mesh.vertex_count(),
                "triangles_per_lod": tris,
                "shape": shape,
                "grade": grade_json(grade),
            }));
        }
    }
    let manifest = json!({
        "generator": ripe::GENERATOR,
        "output_version": ripe::output_version(),
        "preset_format": ripe::preset_format_version(),
        "species": species.id,
        "species_name": species.name,
        "preset_hash": species.content_hash(),
        "format": match a.format { Format::Glb => "glb", Format::Obj => "obj" },
        "lod": a.lod,
        "texture_size": a.size,
        "units": "metres, +Y up",
        "items": rows,
    });
    let mpath = out.root().join("manifest.json");
    write(&mpath, &json_text(&manifest))?;
    write(&out.root().join("manifest.csv"), csv.as_bytes())?;
    out.mark_finished()?;
    crate::console::note(&format!(
        "wrote {} variants of {} to {} ({})",
        items.len(),
        species.id,
        out.root().display(),
        file_name(&mpath)
    ));
    Ok(())
}

fn lod_error(lod: usize, species: &str, lods: usize) -> Failure {
    Failure::new(format!(
        "--lod {lod}: preset `{species}` makes {lods} levels of detail (0 to {})",
        lods.saturating_sub(1)
    ))
}

/// The `extras` of an item node: what defines the stimulus.
pub fn item_extras(species: &ripe::Species, v: &ripe::Variant, lod: usize) -> serde_json::Value {
    json!({
        "generator": ripe::GENERATOR,
        "output_version": ripe::output_version(),
        "preset_format": ripe::preset_format_version(),
        "species": species.id,
        "preset_hash": v.preset_hash,
        "seed": v.seed,
        "deformity": v.deformity,
        "lod": lod,
        "deviation": v.deviation,
    })
}

/// The largest side of a mesh's bounding box in millimetres, parts included: the manifests'
/// `extent_mm`. Not the grading size (`grade.size_mm`, CSV `grade_size_mm`: a long species'
/// length along its skin's centre line, a round one's diameter across +Y), nor, for a long
/// species, what a preset's `size_mm` states (that same centre-line length).
fn extent_mm(m: &ripe::Mesh) -> f32 {
    let s = m.bounds().size();
    s[0].max(s[1]).max(s[2]) * 1e3
}

/// The manifest's `shape` object of an item: deviation figures, bounding extent
/// ([`extent_mm`]), malformations and, for a calibrated level, what replays it.
pub fn shape_fields(v: &ripe::Variant, level: Option<&LevelItem>) -> serde_json::Value {
    json!({
        "deviation": v.deviation,
        "deviation_max": v.deviation_max,
        "scale": v.scale,
        "extent_mm": extent_mm(&v.lods[0]),
        "malformations": v.malformations.iter().map(|m| json!({
            "name": m.name,
            "kind": format!("{:?}", m.kind).to_lowercase(),
            "strength": m.strength,
            "onset": m.onset,
        })).collect::<Vec<_>>(),
        "level": level.map(|l| json!({
            "level": l.level.map(|x| x.k),
            "levels": l.level.map(|x| x.n),
            "requested_seed": l.seed,
            "redraw": l.redraw,
            "item_seed": l.item_seed,
            "deformity": l.deformity,
            "band": [l.band.lo, if l.band.hi.is_finite() { Some(l.band.hi) } else { None }],
        })),
    })
}
