//! The golden table: the sha256 of every output buffer of every built-in preset at a few
//! `(seed, deformity, day)`, compared with the committed table `tests/golden.txt` on every run.
//!
//! It pins "the same bytes on every machine": the table was made on one machine, so a run on
//! another platform, compiler, CPU (with or without FMA) or opt-level that gives other bytes
//! fails here, naming each drifted preset, seed, deformity and buffer.
//!
//! Rows: for each preset and each `(seed, deformity)` of [`CASES`], every LOD's positions,
//! normals, tangents, UVs and indices (little-endian bytes, as in the glTF buffers); then, for
//! each seed, the live ageing manager's albedo (RGBA8) and height (u16) at [`SIZE`]² texels on
//! the middle day of the preset's ageing, and the bake's composite of the same day; and each
//! variant's grade under its species' standard on the ageing's first day and on that middle day
//! (size in mm, size, shape, skin and overall class, as values), so that a change to grading (such as `grading::centre_line_mm`)
//! changes the table, and with it `ripe::output_version()`, as a study's records would. And
//! the own base of items with a spawned branch ([`ITEM_BASES`]: the day-0 albedo and height an
//! item ages from, its branch slots repainted at its joins), which no species' row covers; and
//! the ageing of items made from their meshes ([`ITEM_AGEING`]: `Manager::new_for_item` and
//! `Bake::new_for_item`, whose spots land on the item's own skin), live and baked, on the middle
//! day.
//!
//! A change that alters output bytes on purpose regenerates the table, in its own commit that
//! says why:
//!
//! ```text
//! RIPE_BLESS=1 cargo test --release -p ripe --test golden
//! ```

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;

use ripe::{AgeingManager as Manager, Bake, Species, presets};
use sha2::{Digest, Sha256};

/// `(seed, deformity)` of each variant in the table: standard, middling, most misshapen.
const CASES: &[(u64, f32)] = &[(1, 0.0), (7, 0.5), (42, 1.0)];

/// `(preset, seed, deformity)` of the items whose own base (`PreparedAgeing::item_base_for_mesh`
/// of their LOD 0) has rows: Fuji s18 at deformity 1, a growth at its calyx end.
const ITEM_BASES: &[(&str, u64, f32)] = &[("fuji", 18, 1.0)];

/// `(preset, seed, deformity)` of the items aged from their own LOD 0 (base and landing,
/// `PreparedAgeing::item_skin`), which the species' rows (`Manager::new`, no mesh) do not cover:
/// Fuji s18 at deformity 1 (a growth) and s1 at deformity 0 (no branch: its spots still land
/// only where its skin is).
const ITEM_AGEING: &[(&str, u64, f32)] = &[("fuji", 18, 1.0), ("fuji", 1, 0.0)];

/// Texture edge of the ageing rows: small, so the whole table takes a few seconds.
const SIZE: u32 = 64;

/// The command that regenerates the table.
const BLESS: &str = "RIPE_BLESS=1 cargo test --release -p ripe --test golden";

fn table_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden.txt")
}

fn sha(bytes: impl IntoIterator<Item = u8>) -> String {
    let mut h = Sha256::new();
    let buf: Vec<u8> = bytes.into_iter().collect();
    h.update(&buf);
    h.finalize()
        .iter()
        .fold(String::with_capacity(64), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

fn f32_bytes<const N: usize>(v: &[[f32; N]]) -> impl Iterator<Item = u8> + '_ {
    v.iter().flatten().flat_map(|x| x.to_le_bytes())
}

/// The middle day of a preset's ageing.
fn middle_day(m: &Manager) -> f32 {
    0.5 * (m.start_time() + m.end_time())
}

/// A grade row's value: the number or class name itself (readable in a diff), spaces as `_`.
fn value(text: impl std::fmt::Display) -> String {
    text.to_string().replace(' ', "_")
}

/// Every row of the table for one preset: key (`preset seed deformity day item`) → sha256 (or,
/// for the grade rows, the value).
fn rows(id: &str, species: &Species, out: &mut BTreeMap<String, String>) {
    // The species' own standard, where one grades it: every built-in preset has one.
    let standard = ripe::grading::standard_for(species, None).ok();
    let mut variants = Vec::new();
    for &(seed, deformity) in CASES {
        let v = ripe::generate(species, seed, deformity)
            .unwrap_or_else(|e| panic!("{id} seed {seed} deformity {deformity}: {e}"));
        for (k, lod) in v.lods.iter().enumerate() {
            let key = |item: &str| format!("{id} {seed} {deformity:.2} - lod{k}.{item}");
            out.insert(key("positions"), sha(f32_bytes(&lod.positions)));
            out.insert(key("normals"), sha(f32_bytes(&lod.normals)));
            out.insert(key("tangents"), sha(f32_bytes(&lod.tangents)));
            out.insert(key("uvs"), sha(f32_bytes(&lod.uvs)));
            out.insert(
                key("indices"),
                sha(lod.indices.iter().flat_map(|i| i.to_le_bytes())),
            );
        }
        out.insert(
            format!("{id} {seed} {deformity:.2} - deviation"),
            sha(v.deviation.to_le_bytes()),
        );
        variants.push((seed, deformity, v));
    }
    // Ageing depends on the seed only (not the deformity).
    let mut seeds: Vec<u64> = CASES.iter().map(|c| c.0).collect();
    seeds.dedup();
    for seed in seeds {
        let mut m = Manager::new(species, seed, SIZE)
            .unwrap_or_else(|e| panic!("{id} seed {seed} manager: {e}"));
        let day = middle_day(&m);
        m.seek(day)
            .unwrap_or_else(|e| panic!("{id} seed {seed} seek {day}: {e}"));
        let key = |item: &str| format!("{id} {seed} - {day:.2} {item}");
        out.insert(key("live.albedo"), sha(m.albedo().iter().copied()));
        out.insert(
            key("live.height"),
            sha(m.height().iter().flat_map(|h| h.to_le_bytes())),
        );
        let bake =
            Bake::new(species, seed, SIZE).unwrap_or_else(|e| panic!("{id} seed {seed} bake: {e}"));
        let n = (SIZE * SIZE) as usize;
        let (mut albedo, mut height) = (vec![0u8; 4 * n], vec![0u16; n]);
        bake.composite(day, &mut albedo, &mut height)
            .unwrap_or_else(|e| panic!("{id} seed {seed} composite {day}: {e}"));
        out.insert(key("bake.albedo"), sha(albedo));
        out.insert(
            key("bake.height"),
            sha(height.iter().flat_map(|h| h.to_le_bytes())),
        );
        // What a study records of each variant of this seed: its grade under the species'
        // standard on the first day of its ageing (fresh: the classes tell the deformities
        // apart) and on the middle day (most skins out of grade by then), the size
        // (`grading::size_mm`: a long species' centre line) and every class, so that a change to
        // grading fails here even when no buffer changes.
        let Some(standard) = &standard else { continue };
        let days = [m.start_time(), day];
        for (_, deformity, v) in variants.iter().filter(|c| c.0 == seed) {
            let grades = ripe::grading::grade(species, v, &bake, standard, &days)
                .unwrap_or_else(|e| panic!("{id} seed {seed} deformity {deformity} grade: {e}"));
            assert_eq!(
                grades.len(),
                days.len(),
                "{id} seed {seed}: one grade a day"
            );
            for (g, when) in grades.iter().zip(days) {
                let key = |item: &str| {
                    format!(
                        "{id} {seed} {deformity:.2} {when:.2} grade.{}.{item}",
                        standard.id
                    )
                };
                out.insert(key("size_mm"), value(g.size_mm));
                out.insert(key("size_class"), value(g.size_class.name()));
                out.insert(key("shape_class"), value(g.shape_class.name()));
                out.insert(key("skin_class"), value(g.skin_class.name()));
                out.insert(key("class"), value(g.class.name()));
            }
        }
    }
}

fn compute() -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    for id in presets::ids() {
        let species = presets::builtin(id).unwrap();
        rows(id, &species, &mut out);
    }
    for &(id, seed, deformity) in ITEM_BASES {
        let species = presets::builtin(id).unwrap();
        let v = ripe::generate(&species, seed, deformity).unwrap();
        let metric = ripe::stages::shape::surface_metric(&species, SIZE).unwrap();
        let prep = ripe::PreparedAgeing::new(&species.ageing, &metric, &ripe::Limits::default())
            .unwrap_or_else(|e| panic!("{id} prep: {e}"));
        let base = prep
            .item_base_for_mesh(&v.lods[0])
            .unwrap_or_else(|e| panic!("{id} seed {seed} item base: {e}"));
        assert_ne!(
            base.albedo,
            prep.base().albedo,
            "{id} s{seed} d{deformity}: its own base is the species'"
        );
        let key = |item: &str| format!("{id} {seed} {deformity:.2} - item.base.{item}");
        out.insert(key("albedo"), sha(base.albedo.iter().copied()));
        out.insert(
            key("height"),
            sha(base.height.iter().flat_map(|h| h.to_le_bytes())),
        );
    }
    for &(id, seed, deformity) in ITEM_AGEING {
        let species = presets::builtin(id).unwrap();
        let v = ripe::generate(&species, seed, deformity).unwrap();
        let mut m = Manager::new_for_item(&species, seed, SIZE, &v.lods[0])
            .unwrap_or_else(|e| panic!("{id} seed {seed} item manager: {e}"));
        let day = middle_day(&m);
        m.seek(day)
            .unwrap_or_else(|e| panic!("{id} seed {seed} item seek {day}: {e}"));
        let bake = Bake::new_for_item(&species, seed, SIZE, &v.lods[0])
            .unwrap_or_else(|e| panic!("{id} seed {seed} item bake: {e}"));
        let n = (SIZE * SIZE) as usize;
        let (mut albedo, mut height) = (vec![0u8; 4 * n], vec![0u16; n]);
        bake.composite(day, &mut albedo, &mut height)
            .unwrap_or_else(|e| panic!("{id} seed {seed} item composite {day}: {e}"));
        let species_live = Manager::new(&species, seed, SIZE)
            .and_then(|mut s| s.seek(day).map(|()| s.albedo().to_vec()))
            .unwrap_or_else(|e| panic!("{id} seed {seed} manager: {e}"));
        assert_ne!(
            m.albedo(),
            &species_live[..],
            "{id} s{seed} d{deformity}: its ageing is the species'"
        );
        let key = |item: &str| format!("{id} {seed} {deformity:.2} {day:.2} item.{item}");
        out.insert(key("live.albedo"), sha(m.albedo().iter().copied()));
        out.insert(
            key("live.height"),
            sha(m.height().iter().flat_map(|h| h.to_le_bytes())),
        );
        out.insert(key("bake.albedo"), sha(albedo));
        out.insert(
            key("bake.height"),
            sha(height.iter().flat_map(|h| h.to_le_bytes())),
        );
    }
    out
}

fn render(table: &BTreeMap<String, String>) -> String {
    let mut s = String::new();
    s.push_str(
        "# Golden table of Ripe's output bytes (rust/ripe/tests/golden.rs): the sha256 of each\n",
    );
    s.push_str(
        "# buffer of every built-in preset. Columns: preset seed deformity day item sha256\n",
    );
    s.push_str(
        "# ('-' where a column does not apply; grade rows hold the value, not its sha256).\n",
    );
    s.push_str("# Regenerate, in its own commit that says why:\n");
    let _ = writeln!(s, "#   {BLESS}");
    for (k, v) in table {
        let _ = writeln!(s, "{k} {v}");
    }
    s
}

fn parse(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| l.rsplit_once(' '))
        .map(|(k, v)| (k.to_owned(), v.to_owned()))
        .collect()
}

#[test]
fn output_bytes_match_the_golden_table() {
    let got = compute();
    let path = table_path();
    if std::env::var_os("RIPE_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, render(&got)).unwrap();
        eprintln!(
            "golden table regenerated: {} ({} rows)",
            path.display(),
            got.len()
        );
        return;
    }
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e}; make it with `{BLESS}`", path.display()));
    let want = parse(&text);
    let mut drift = Vec::new();
    for (k, v) in &got {
        match want.get(k) {
            Some(w) if w == v => {}
            Some(w) => drift.push(format!("  drifted  {k}: table {w}, now {v}")),
            None => drift.push(format!("  new      {k}: not in the table")),
        }
    }
    for k in want.keys().filter(|k| !got.contains_key(*k)) {
        drift.push(format!("  missing  {k}: in the table, not made any more"));
    }
    assert!(
        drift.is_empty(),
        "{} of {} golden rows differ (columns: preset seed deformity day item):\n{}\n\
         Same inputs must give the same bytes on every machine. If this change alters output on \
         purpose, regenerate the table in its own commit that says why:\n  {BLESS}\n\
         If it does not (another platform, compiler, CPU or opt-level), something reached the \
         platform's maths or fused a multiply-add: see clippy.toml and .cargo/config.toml.",
        drift.len(),
        got.len().max(want.len()),
        drift.join("\n"),
    );
}
