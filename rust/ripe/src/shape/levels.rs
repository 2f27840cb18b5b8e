//! # Calibrated deformity levels: level k of N as a band of deviation
//!
//! A study shows a few levels of misshapenness that participants must tell apart (Verhulst et
//! al. 2017: four). Deformity alone does not make separable levels: two seeds at the same
//! deformity can deviate very differently. So a level is a band of [`Variant::deviation`] and
//! an item of that level is *searched for*:
//!
//! ```text
//! band(k, N)   the pooled deviation distribution of the species over deformity 0–1 (its
//!              quantiles Q(p), from the committed table `rust/ripe/data/level_bands.json`),
//!              cut at p = j/N; each inner cut widened by a guard gap of GUARD/N in p, so
//!              level k = [Q((k−1)/N + GUARD/2N), Q(k/N − GUARD/2N)] (level 1 from 0, level N
//!              to +∞)
//! find(seed)   for redraw r = 0, 1, … MAX_REDRAWS−1: item seed s_r (s_0 = seed), bisect the
//!              deformity in [0, 1] from (k − ½)/N for at most BISECT_STEPS measurements
//!              (deviation rises with deformity); the first (s_r, δ) whose deviation is in the
//!              band is the item
//! ```
//!
//! Each item records `(seed, redraw, item seed, deformity, deviation)`: `generate(species,
//! item_seed, deformity)` replays it without this module. A band no item reaches within the
//! redraw limit is an error naming the species and the band, never a hang.
//!
//! **The table** holds, per species, 101 quantiles of the deviation of seeds
//! `0..TABLE_SEEDS` × deformities `0, 0.2, …, 1` and a hash of the shape and malformation
//! sections it was made from. Regenerate it with
//! `cargo run --release -p ripe --example level_table -- write` after changing a shape; a
//! species whose sections no longer match (or a user preset) gets its quantiles computed on
//! first use (the same numbers, a few seconds), so levels stay right while the table is stale.

use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use super::pipeline;
use crate::{Error, Result, Species, Variant, rng};

/// Most levels a study may ask for.
pub const MAX_LEVELS: u32 = 10;
/// Share of each level's probability width given to the guard gaps between levels.
pub const GUARD: f32 = 0.3;
/// Most item seeds tried per item.
pub const MAX_REDRAWS: u32 = 16;
/// Most deviation measurements per item seed.
pub const BISECT_STEPS: u32 = 7;
/// Seeds per deformity in the band table.
pub const TABLE_SEEDS: u64 = 16;
/// Deformities of the band table: `0, 0.2, …, 1`.
pub const TABLE_DEFORMITIES: usize = 6;

/// The committed band table (see the module doc).
pub const TABLE_JSON: &str = include_str!("../../data/level_bands.json");

/// A level `k` of `n` (both from 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Level {
    /// Which level, `1..=n`, 1 the most standard.
    pub k: u32,
    /// How many levels, `1..=MAX_LEVELS`.
    pub n: u32,
}

impl Level {
    /// Checks `1 <= k <= n <= MAX_LEVELS`, naming the argument otherwise.
    pub fn new(k: u32, n: u32) -> Result<Level> {
        if !(1..=MAX_LEVELS).contains(&n) {
            return Err(Error::argument(
                "levels",
                format!("the number of levels must be in 1..={MAX_LEVELS} (got {n})"),
            ));
        }
        if !(1..=n).contains(&k) {
            return Err(Error::argument(
                "level",
                format!("must be in 1..={n} (got {k})"),
            ));
        }
        Ok(Level { k, n })
    }

    /// Parses `"k/n"` (`"2/4"`).
    pub fn parse(text: &str) -> Result<Level> {
        let bad = || {
            Error::argument(
                "level",
                format!("must be K/N with whole numbers, like 2/4 (got `{text}`)"),
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let k = k.trim().parse::<u32>().map_err(|_| bad())?;
        let n = n.trim().parse::<u32>().map_err(|_| bad())?;
        Level::new(k, n)
    }
}

/// A band of deviation `[lo, hi]` (`hi` may be `f32::INFINITY`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// Lowest deviation in the band.
    pub lo: f32,
    /// Highest deviation in the band.
    pub hi: f32,
}

impl Band {
    /// Whether `deviation` lies in the band.
    pub fn contains(&self, deviation: f32) -> bool {
        (self.lo..=self.hi).contains(&deviation)
    }
}

impl std::fmt::Display for Band {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.hi.is_finite() {
            write!(f, "[{:.5}, {:.5}]", self.lo, self.hi)
        } else {
            write!(f, "[{:.5}, +inf)", self.lo)
        }
    }
}

/// One item found for a level: what replays it without the level machinery.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevelItem {
    /// The seed asked for.
    pub seed: u64,
    /// Which redraw gave the item (0: the seed itself).
    pub redraw: u32,
    /// The seed the item was generated with (`generate(species, item_seed, deformity)`).
    pub item_seed: u64,
    /// The effective deformity.
    pub deformity: f32,
    /// Its deviation (as [`Variant::deviation`]).
    pub deviation: f32,
    /// The level asked for, if any (`None` for a plain band).
    pub level: Option<Level>,
    /// The band it lies in.
    pub band: Band,
}

/// A species' row of the band table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableRow {
    /// Species id.
    pub species: String,
    /// [`sections_hash`] of the species the row was made from.
    pub sections_hash: String,
    /// Deviation quantiles at p = 0, 0.01, …, 1 (101 values, ascending).
    pub quantiles: Vec<f32>,
    /// The 95th percentile of the deviation at deformity 0 (standard items).
    pub standard_p95: f32,
    /// The 5th percentile of the deviation at deformity 1.
    pub full_p05: f32,
}

/// Hash of the shape and malformation sections (what the deviation depends on), FNV-1a over
/// their canonical JSON, 16 hex digits.
pub fn sections_hash(species: &Species) -> String {
    let text = format!(
        "{}|{}",
        serde_json::to_string(&species.shape).unwrap_or_default(),
        serde_json::to_string(&species.malformations).unwrap_or_default()
    );
    format!("{:016x}", rng::fnv1a(text.as_bytes()))
}

/// Computes a species' table row: the deviation of seeds `0..seeds` at the table's
/// deformities, pooled, as 101 quantiles.
pub fn compute_row(species: &Species, seeds: u64) -> Result<TableRow> {
    let mut devs = Vec::new();
    let (mut first, mut last) = (Vec::new(), Vec::new());
    for j in 0..TABLE_DEFORMITIES {
        let d = j as f32 / (TABLE_DEFORMITIES - 1) as f32;
        for seed in 0..seeds.max(1) {
            let dev = pipeline::measure(species, seed, d)?.rms;
            devs.push(dev);
            if j == 0 {
                first.push(dev);
            }
            if j + 1 == TABLE_DEFORMITIES {
                last.push(dev);
            }
        }
    }
    for v in [&mut devs, &mut first, &mut last] {
        v.sort_by(f32::total_cmp);
    }
    let at = |v: &[f32], p: f32| {
        let x = p * (v.len() - 1) as f32;
        let (a, b) = (x.floor() as usize, x.ceil() as usize);
        v[a] + (v[b] - v[a]) * (x - a as f32)
    };
    Ok(TableRow {
        species: species.id.clone(),
        sections_hash: sections_hash(species),
        quantiles: (0..=100).map(|i| at(&devs, i as f32 / 100.0)).collect(),
        standard_p95: at(&first, 0.95),
        full_p05: at(&last, 0.05),
    })
}

/// The committed rows.
pub fn committed_table() -> Result<Vec<TableRow>> {
    serde_json::from_str(TABLE_JSON).map_err(|e| Error::Geometry(format!("level_bands.json: {e}")))
}

/// The species' row: the committed one when its sections hash matches, else computed (and
/// kept for the process).
pub fn row(species: &Species) -> Result<TableRow> {
    static COMPUTED: Mutex<Vec<TableRow>> = Mutex::new(Vec::new());
    let hash = sections_hash(species);
    let fresh = |r: &TableRow| r.species == species.id && r.sections_hash == hash;
    if let Some(r) = committed_table()?.into_iter().find(fresh) {
        return Ok(r);
    }
    if let Ok(c) = COMPUTED.lock() {
        if let Some(r) = c.iter().find(|r| fresh(r)) {
            return Ok(r.clone());
        }
    }
    let r = compute_row(species, TABLE_SEEDS)?;
    if let Ok(mut c) = COMPUTED.lock() {
        c.push(r.clone());
    }
    Ok(r)
}

fn quantile(q: &[f32], p: f32) -> f32 {
    let x = p.clamp(0.0, 1.0) * (q.len() - 1) as f32;
    let (a, b) = (x.floor() as usize, x.ceil() as usize);
    q[a] + (q[b] - q[a]) * (x - a as f32)
}

/// The deviation band of `level` for `species` (see the module doc).
pub fn band(species: &Species, level: Level) -> Result<Band> {
    let r = row(species)?;
    Ok(band_of(&r.quantiles, level))
}

/// The band of `level` from a row's quantiles.
pub fn band_of(quantiles: &[f32], level: Level) -> Band {
    let (k, n) = (level.k as f32, level.n as f32);
    let g = 0.5 * GUARD / n;
    let lo = if level.k == 1 {
        0.0
    } else {
        quantile(quantiles, (k - 1.0) / n + g)
    };
    let hi = if level.k == level.n {
        f32::INFINITY
    } else {
        quantile(quantiles, k / n - g)
    };
    Band { lo, hi }
}

/// The item seed of redraw `r` of `seed` (`seed` itself for `r = 0`).
pub fn item_seed(seed: u64, redraw: u32) -> u64 {
    if redraw == 0 {
        seed
    } else {
        rng::mix64(seed ^ rng::mix64(0x4c45_5645_4c00_0000 | u64::from(redraw)))
    }
}

/// Finds the item of `level` for `seed` (see the module doc); only measures, generates nothing.
pub fn find(species: &Species, seed: u64, level: Level) -> Result<LevelItem> {
    let b = band(species, level)?;
    let start = (level.k as f32 - 0.5) / level.n as f32;
    let mut item = search(species, seed, b, start)?;
    item.level = Some(level);
    Ok(item)
}

/// Finds an item whose deviation lies in `band` for `seed`, bisecting from deformity 0.5.
pub fn find_in_band(species: &Species, seed: u64, band: Band) -> Result<LevelItem> {
    if !(band.lo.is_finite() && band.lo >= 0.0 && band.lo <= band.hi && !band.hi.is_nan()) {
        return Err(Error::argument(
            "band",
            format!("must be 0 <= lo <= hi (got {band})"),
        ));
    }
    search(species, seed, band, 0.5)
}

fn search(species: &Species, seed: u64, band: Band, start: f32) -> Result<LevelItem> {
    for redraw in 0..MAX_REDRAWS {
        let s = item_seed(seed, redraw);
        let (mut lo, mut hi) = (0.0f32, 1.0f32);
        let mut d = start.clamp(0.0, 1.0);
        for _ in 0..BISECT_STEPS {
            let dev = pipeline::measure(species, s, d)?.rms;
            if band.contains(dev) {
                return Ok(LevelItem {
                    seed,
                    redraw,
                    item_seed: s,
                    deformity: d,
                    deviation: dev,
                    level: None,
                    band,
                });
            }
            if dev < band.lo {
                lo = d;
            } else {
                hi = d;
            }
            // Past either end of the deformity range there is nothing left to try.
            if (dev < band.lo && d >= 1.0) || (dev > band.hi && d <= 0.0) {
                break;
            }
            d = if dev < band.lo && hi >= 1.0 && lo >= 0.75 {
                1.0
            } else if dev > band.hi && lo <= 0.0 && hi <= 0.25 {
                0.0
            } else {
                0.5 * (lo + hi)
            };
        }
    }
    Err(Error::argument(
        "band",
        format!(
            "species `{}`: no item with a deviation in {band} within {MAX_REDRAWS} redraws of \
             seed {seed} ({BISECT_STEPS} deformities each)",
            species.id
        ),
    ))
}

/// Finds and generates the item of `level` for `seed`: the variant (its `seed` is the item
/// seed) and what replays it.
pub fn generate_level(species: &Species, seed: u64, level: Level) -> Result<(Variant, LevelItem)> {
    let item = find(species, seed, level)?;
    let v = pipeline::generate(species, item.item_seed, item.deformity)?;
    Ok((v, item))
}
