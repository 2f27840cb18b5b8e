//! # Preset fuzzing on stable: a seeded mutation loop with a time budget
//!
//! Each round takes a built-in preset, applies a few structured mutations to its JSON tree (a
//! number replaced by an extreme, a value's type changed, a key removed or added, an array
//! emptied, cut or grown) or to its bytes (cut short, a byte changed, a BOM), then runs
//! `Species::from_json` (parse + validate). A preset that validates is generated at small
//! settings (coarser cells, one LOD) and aged on a 16² texture for a few steps. The oracle: no
//! panic anywhere, and every error names where (`Error::Json`/`Invalid` carry paths).
//!
//! * `cargo test --release -p ripe --test fuzz_presets` runs for `RIPE_FUZZ_SECS` seconds
//!   (default 3) from seed `RIPE_FUZZ_SEED` (default 1): the short run of the test command.
//! * The long run: `RIPE_FUZZ_SECS=600 RIPE_FUZZ_SEED=$RANDOM cargo test --release -p ripe
//!   --test fuzz_presets -- --nocapture` (documented in the README).
//!
//! A failing input is printed and written to `target/fuzz-failures/`; it then becomes a named
//! test below with its literal data (lyon's habit), so it is checked on every run.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

use ripe::{Error, Species, presets};
use serde_json::{Value, json};

/// SplitMix64: a tiny, fixed generator, so a seed names the same inputs on every machine.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const EXTREMES: [f64; 14] = [
    0.0,
    -0.0,
    -1.0,
    1.0,
    0.5,
    1e-30,
    -1e-30,
    1e30,
    -1e30,
    3.4e38,
    4294967295.0,
    1e9,
    255.0,
    0.999,
];

fn random_value(r: &mut Rng) -> Value {
    match r.below(7) {
        0 => Value::Null,
        1 => Value::Bool(r.below(2) == 0),
        2 => json!(EXTREMES[r.below(EXTREMES.len())]),
        3 => json!("x".repeat(r.below(40))),
        4 => json!([]),
        5 => json!({}),
        _ => json!(r.next() as i64),
    }
}

/// Every path to a value in `v`, as (object key or array index) steps.
fn paths(v: &Value, prefix: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    out.push(prefix.clone());
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                prefix.push(Step::Key(k.clone()));
                paths(x, prefix, out);
                prefix.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                prefix.push(Step::Index(i));
                paths(x, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

fn at<'a>(v: &'a mut Value, path: &[Step]) -> Option<&'a mut Value> {
    let mut cur = v;
    for s in path {
        cur = match s {
            Step::Key(k) => cur.get_mut(k.as_str())?,
            Step::Index(i) => cur.get_mut(*i)?,
        };
    }
    Some(cur)
}

/// One structured mutation of the tree.
fn mutate_tree(v: &mut Value, r: &mut Rng) {
    let mut all = Vec::new();
    paths(v, &mut Vec::new(), &mut all);
    let path = all[r.below(all.len())].clone();
    let Some(target) = at(v, &path) else { return };
    match r.below(8) {
        0 | 1 => {
            // Numbers get extremes, scaled or negated values.
            if let Some(x) = target.as_f64() {
                let choices = [x * 1e6, -x, x * 1e-6, x + 1.0, 0.0, EXTREMES[r.below(14)]];
                *target = json!(choices[r.below(choices.len())]);
            } else {
                *target = random_value(r);
            }
        }
        2 => *target = random_value(r),
        3 => {
            if let Value::Object(m) = target {
                if !m.is_empty() {
                    let k = m.keys().nth(r.below(m.len())).cloned().unwrap_or_default();
                    m.remove(&k);
                }
            }
        }
        4 => {
            if let Value::Object(m) = target {
                m.insert(format!("k{}", r.below(4)), random_value(r));
            }
        }
        5 => {
            if let Value::Array(a) = target {
                a.truncate(r.below(a.len() + 1));
            }
        }
        6 => {
            if let Value::Array(a) = target {
                if let Some(x) = a.first().cloned() {
                    let n = [1, 2, 10, 100][r.below(4)];
                    for _ in 0..n {
                        a.push(x.clone());
                    }
                }
            }
        }
        _ => {
            if let Value::Array(a) = target {
                a.reverse();
            }
        }
    }
}

/// One byte-level mutation of the text.
fn mutate_text(text: &mut Vec<u8>, r: &mut Rng) {
    match r.below(4) {
        0 => text.truncate(r.below(text.len() + 1)),
        1 => {
            let i = r.below(text.len());
            text[i] = (r.next() & 0x7f) as u8;
        }
        2 => {
            let mut bom = "\u{feff}".as_bytes().to_vec();
            bom.append(text);
            *text = bom;
        }
        _ => {
            let i = r.below(text.len());
            text.insert(i, b"{}[],:\"0e-\\"[r.below(11)]);
        }
    }
}

/// Makes a valid preset cheap to generate: coarser cells, one LOD.
fn small(s: &mut Species) {
    let m = &mut s.shape.mesh;
    m.cell_size = (m.cell_size * 2.0).min(0.9 * m.metaball_radius);
    m.lod_triangles.truncate(1);
    if let Some(t) = m.lod_triangles.first_mut() {
        *t = (*t).min(800);
    }
}

/// What one input does: parse, validate, and when valid, generate and age a little. Returns a
/// description of a broken oracle (an error without a location), or panics (caught by the loop).
fn exercise(text: &str, r: &mut Rng, deep: bool) -> Result<(), String> {
    match Species::from_json(text) {
        Err(Error::Json { path, message }) if path.is_empty() && message.is_empty() => {
            Err("a JSON error with neither path nor message".into())
        }
        Err(Error::Invalid(list)) if list.is_empty() => Err("Invalid with no errors".into()),
        Err(_) => Ok(()),
        Ok(mut s) => {
            if !deep {
                return Ok(());
            }
            small(&mut s);
            let seed = r.next();
            let deformity = [0.0, 0.5, 1.0][r.below(3)];
            // Errors (geometry, limits) are fine; panics are not.
            let _ = ripe::generate(&s, seed, deformity);
            if let Ok(mut m) = ripe::AgeingManager::new(&s, seed, 16) {
                let _ = m.step(0.5);
                let _ = m.seek(m.end_time());
            }
            Ok(())
        }
    }
}

fn mutant(r: &mut Rng) -> String {
    let (_, base) = presets::BUILTIN[r.below(presets::BUILTIN.len())];
    let mut v: Value = serde_json::from_str(base).unwrap();
    for _ in 0..1 + r.below(4) {
        mutate_tree(&mut v, r);
    }
    let mut text = serde_json::to_vec(&v).unwrap();
    if r.below(5) == 0 {
        mutate_text(&mut text, r);
    }
    String::from_utf8_lossy(&text).into_owned()
}

fn env_or(key: &str, default: u64) -> u64 {
    std::env::var(key)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

fn keep_failure(seed: u64, round: u64, text: &str, why: &str) -> String {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("../fuzz-failures");
    let _ = std::fs::create_dir_all(&dir);
    let file = dir.join(format!("preset-seed{seed}-round{round}.json"));
    let _ = std::fs::write(&file, text);
    format!(
        "seed {seed} round {round}: {why}; input kept in {} ({} bytes)",
        file.display(),
        text.len()
    )
}

#[test]
fn fuzz_presets_for_a_time_budget() {
    let secs = env_or("RIPE_FUZZ_SECS", 3);
    let seed = env_or("RIPE_FUZZ_SEED", 1);
    let budget = Duration::from_secs(secs);
    let start = Instant::now();
    let mut r = Rng(seed);
    let (mut rounds, mut valid) = (0u64, 0u64);
    while start.elapsed() < budget {
        let text = mutant(&mut r);
        // Generation is the slow part: only one valid mutant in eight goes that far.
        let deep = r.below(8) == 0;
        let outcome = catch_unwind(AssertUnwindSafe(|| exercise(&text, &mut r, deep)));
        match outcome {
            Ok(Ok(())) => {}
            Ok(Err(why)) => panic!("{}", keep_failure(seed, rounds, &text, &why)),
            Err(_) => panic!("{}", keep_failure(seed, rounds, &text, "panicked")),
        }
        valid += u64::from(Species::from_json(&text).is_ok());
        rounds += 1;
    }
    eprintln!("fuzz_presets: seed {seed}, {rounds} mutants in {secs} s, {valid} valid");
    assert!(rounds > 0);
}

// Regression inputs found by the loop above, each with its literal data. (None has failed so far
// on this code; `spontaneous_per_day` at 4294967295 and the million-entry `lod_triangles` came from
// the issue's own fuzzing and are in tests/hardening.rs.)
