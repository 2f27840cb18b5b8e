//! Per-seed deformity figures: for each seed, the deviation (`Variant::deviation`), the RMS and
//! maximum surface distance from the same seed's standard item (mm and relative), the banana's
//! sagitta, and the malformations applied, at deformity 0, 0.5 and 1.
//!
//! ```text
//! cargo run --release -p ripe --example deform_seeds -- PRESET [SEEDS]
//! ```

use ripe::stages::shape::deviation::{Reference, surface_deviation};
use ripe::{Mesh, generate, presets};

fn skin(v: &ripe::Variant) -> Mesh {
    let m = &v.lods[0];
    m.sub_mesh(0, m.skin_index_count())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let id = args.first().expect("preset").clone();
    let seeds: Vec<u64> = match args.get(1) {
        Some(a) if a.contains(',') => a.split(',').map(|x| x.parse().expect("seed")).collect(),
        Some(a) => (0..a.parse::<u64>().expect("seeds")).collect(),
        None => (0..10).collect(),
    };
    let s = if id.ends_with(".json") {
        ripe::Species::from_json(&std::fs::read_to_string(&id).expect("read")).expect("preset")
    } else {
        presets::builtin(&id).expect("preset")
    };
    println!(
        "{id}: seed | dev d0 d.5 d1 | rms(0,.5) rms(0,1) nat | max(0,.5) mm | malformations at 0.5"
    );
    let mut nats = Vec::new();
    let mut rows = Vec::new();
    for seed in seeds {
        let v: Vec<ripe::Variant> = [0.0f32, 0.5, 1.0]
            .iter()
            .map(|&d| generate(&s, seed, d).expect("generate"))
            .collect();
        let m: Vec<Mesh> = v.iter().map(skin).collect();
        let other = skin(&generate(&s, seed + 100, 0.0).expect("generate"));
        let r0 = Reference::new(&m[0].positions, &m[0].indices).expect("ref");
        let d5 = surface_deviation(&r0, &m[1].positions, &m[1].indices).expect("dev");
        let d1 = surface_deviation(&r0, &m[2].positions, &m[2].indices).expect("dev");
        let dn = surface_deviation(&r0, &other.positions, &other.indices).expect("dev");
        nats.push(dn.rms);
        let sag: Vec<f32> = m.iter().map(sagitta).collect();
        let mal: Vec<String> = v[1]
            .malformations
            .iter()
            .map(|a| format!("{}:{:.2}", a.name, a.strength))
            .chain(std::iter::once({
                let b = m[2].bounds().size();
                format!("extent d1 {:.1} mm", b[0].max(b[1]).max(b[2]) * 1e3)
            }))
            .collect();
        rows.push((
            seed,
            v[0].deviation,
            v[1].deviation,
            v[2].deviation,
            d5,
            d1,
            dn,
            r0.size(),
            mal,
            sag,
        ));
    }
    let mut sorted = nats.clone();
    sorted.sort_by(f32::total_cmp);
    let nat = sorted[sorted.len() / 2];
    for (seed, a, b, c, d5, d1, dn, size, mal, sag) in rows {
        println!(
            "{seed:2} | {a:.4} {b:.4} {c:.4} | {:.4} ({:.2}x) {:.4} ({:.2}x) {:.4} | max {:.4} = {:.2} mm, d1 {:.2} mm | sag {:.3} {:.3} {:.3} ({:+.3}) | {}",
            d5.rms,
            d5.rms / nat,
            d1.rms,
            d1.rms / nat,
            dn.rms,
            d5.max,
            d5.max * size * 1000.0,
            d1.max * size * 1000.0,
            sag[0],
            sag[1],
            sag[2],
            sag[1] - sag[0],
            mal.join(" ")
        );
    }
    println!("median natural {nat:.4}");
}

fn sagitta(m: &Mesh) -> f32 {
    use glam::Vec3;
    let p: Vec<Vec3> = m.positions.iter().map(|&q| Vec3::from(q)).collect();
    let mean = p.iter().copied().sum::<Vec3>() / p.len() as f32;
    let mut cov = glam::Mat3::ZERO;
    for &q in &p {
        let d = q - mean;
        cov += glam::Mat3::from_cols(d * d.x, d * d.y, d * d.z);
    }
    let mut axis = Vec3::ONE.normalize();
    for _ in 0..50 {
        axis = (cov * axis).normalize();
    }
    let t: Vec<f32> = p.iter().map(|&q| (q - mean).dot(axis)).collect();
    let (lo, hi) = t
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), &x| (a.min(x), b.max(x)));
    const BINS: usize = 20;
    let mut sum = [Vec3::ZERO; BINS];
    let mut count = [0usize; BINS];
    for (&q, &x) in p.iter().zip(&t) {
        let b = (((x - lo) / (hi - lo) * BINS as f32) as usize).min(BINS - 1);
        sum[b] += q;
        count[b] += 1;
    }
    let line: Vec<Vec3> = sum
        .iter()
        .zip(&count)
        .filter(|(_, n)| **n > 0)
        .map(|(s, n)| *s / *n as f32)
        .collect();
    let (a, e) = (line[1], line[line.len() - 2]);
    let dir = (e - a).normalize();
    let far = line
        .iter()
        .map(|&c| (c - a).reject_from_normalized(dir).length())
        .fold(0.0f32, f32::max);
    far / (e - a).length()
}
