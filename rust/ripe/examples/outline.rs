//! Side-outline figures of presets, read from JSON files so a preset's node profile can be refit
//! without rebuilding: height, width, H/W, where the widest slice sits and the deepest waist.
//!
//! ```text
//! cargo run --release -p ripe --example outline -- PRESET.json... [--seeds N] [--deformity D]
//! ```

use ripe::Species;
use ripe::generate;
use ripe::stages::shape::outline::outline;

fn main() {
    let mut files = Vec::new();
    let (mut seeds, mut deformity) = (4u64, 0.0f32);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seeds" => seeds = args.next().and_then(|s| s.parse().ok()).unwrap_or(4),
            "--deformity" => deformity = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.0),
            _ => files.push(a),
        }
    }
    for f in files {
        let species = match std::fs::read_to_string(&f)
            .map_err(|e| e.to_string())
            .and_then(|t| Species::from_json(&t).map_err(|e| e.to_string()))
        {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{f}: {e}");
                continue;
            }
        };
        for seed in 0..seeds {
            match generate(&species, seed, deformity) {
                Ok(v) => {
                    let lod = &v.lods[0];
                    let o = outline(&lod.sub_mesh(0, lod.skin_index_count()), [0.0, 0.0]);
                    println!(
                        "{:<28} seed {seed:>2}  H {:6.1} mm  W {:6.1} mm  H/W {:.3}  widest at {:.2}  \
                         waist {:.2} mm at {:.2}",
                        species.id,
                        o.height_m * 1e3,
                        o.width_m * 1e3,
                        o.height_m / o.width_m,
                        o.widest_at,
                        o.waist_m * 1e3,
                        o.waist_at
                    );
                }
                Err(e) => println!("{:<28} seed {seed:>2}  error: {e}", species.id),
            }
        }
    }
}
