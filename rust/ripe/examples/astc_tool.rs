//! ASTC tool for the reference check (`tests/astc/run.sh`) and the encoder's benchmark.
//!
//! ```text
//! astc_tool encode IN.png OUT.astc [WxH]   our encoder (default 6x6); prints the encode time
//! astc_tool decode IN.astc OUT.png         our decoder of the subset we write
//! astc_tool compare A.png B.png            PSNR (RGB, A, RGBA) and the largest channel difference
//! astc_tool bench IN.png [WxH] [RUNS]      median thread-CPU and wall ms of encoding IN, per Mtexel
//! astc_tool smooth ALBEDO.png MR.png OUT.png the base as the Unity layer holds it: RGB albedo,
//!                                          alpha smoothness = 255 − the glTF roughness (G channel)
//! ```

use std::time::Instant;

use ripe::export::astc;

fn footprint(arg: Option<&String>) -> (u32, u32) {
    let s = arg.map_or("6x6", |s| s.as_str());
    let (w, h) = s.split_once('x').unwrap_or(("6", "6"));
    (w.parse().unwrap_or(6), h.parse().unwrap_or(6))
}

fn load(path: &str) -> (Vec<u8>, u32, u32) {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .to_rgba8();
    let (w, h) = img.dimensions();
    (img.into_raw(), w, h)
}

fn read_astc(path: &str) -> (Vec<u8>, u32, u32, (u32, u32)) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    assert!(
        bytes.len() >= 16 && bytes[..4] == [0x13, 0xAB, 0xA1, 0x5C],
        "{path}: not .astc"
    );
    let dim = |o: usize| u32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], 0]);
    (
        bytes[16..].to_vec(),
        dim(7),
        dim(10),
        (u32::from(bytes[4]), u32::from(bytes[5])),
    )
}

fn thread_cpu_ms() -> f64 {
    cpu_time::ThreadTime::try_now().map_or(f64::NAN, |t| t.as_duration().as_secs_f64() * 1e3)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("encode") => {
            let (px, w, h) = load(&args[2]);
            let fp = footprint(args.get(4));
            let t = Instant::now();
            let blocks = astc::encode_rgba8(&px, w, h, fp).unwrap_or_else(|e| panic!("{e}"));
            println!(
                "encoded {w}x{h} at {}x{} in {:.1} ms",
                fp.0,
                fp.1,
                t.elapsed().as_secs_f64() * 1e3
            );
            std::fs::write(&args[3], astc::astc_file(&blocks, w, h, fp)).expect("write");
        }
        Some("decode") => {
            let (blocks, w, h, fp) = read_astc(&args[2]);
            let px = astc::decode_rgba8(&blocks, w, h, fp).unwrap_or_else(|e| panic!("{e}"));
            image::RgbaImage::from_raw(w, h, px)
                .expect("size")
                .save(&args[3])
                .expect("write png");
        }
        Some("compare") => {
            let (a, w, h) = load(&args[2]);
            let (b, w2, h2) = load(&args[3]);
            assert_eq!((w, h), (w2, h2), "sizes differ");
            let mut se = [0.0f64; 4];
            let mut max = 0u8;
            for (pa, pb) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
                for c in 0..4 {
                    let d = pa[c].abs_diff(pb[c]);
                    max = max.max(d);
                    se[c] += f64::from(d) * f64::from(d);
                }
            }
            let n = f64::from(w * h);
            let psnr = |mse: f64| 10.0 * libm::log10(65025.0 / mse.max(1e-9));
            println!(
                "psnr_rgb {:.2} psnr_a {:.2} psnr_rgba {:.2} max_diff {max}",
                psnr((se[0] + se[1] + se[2]) / (3.0 * n)),
                psnr(se[3] / n),
                psnr(se.iter().sum::<f64>() / (4.0 * n)),
            );
        }
        Some("bench") => {
            let (px, w, h) = load(&args[2]);
            let fp = footprint(args.get(3));
            let runs: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(5);
            let enc = astc::Encoder::new(fp).expect("footprint");
            let mut cpu = Vec::new();
            let mut wall = Vec::new();
            for _ in 0..runs {
                let (c0, t0) = (thread_cpu_ms(), Instant::now());
                let out = enc.encode_image(&px, w, h).expect("encode");
                std::hint::black_box(out);
                cpu.push(thread_cpu_ms() - c0);
                wall.push(t0.elapsed().as_secs_f64() * 1e3);
            }
            cpu.sort_by(f64::total_cmp);
            wall.sort_by(f64::total_cmp);
            let mt = f64::from(w * h) / 1e6;
            println!(
                "astc {}x{} {w}x{h}: median cpu {:.1} ms, wall {:.1} ms ({:.1} ms cpu per Mtexel, {runs} runs)",
                fp.0,
                fp.1,
                cpu[runs / 2],
                wall[runs / 2],
                cpu[runs / 2] / mt
            );
        }
        Some("smooth") => {
            let (mut a, w, h) = load(&args[2]);
            let (mr, w2, h2) = load(&args[3]);
            assert_eq!((w, h), (w2, h2), "sizes differ");
            for (p, m) in a.chunks_exact_mut(4).zip(mr.chunks_exact(4)) {
                p[3] = 255 - m[1];
            }
            image::RgbaImage::from_raw(w, h, a)
                .expect("size")
                .save(&args[4])
                .expect("write png");
        }
        _ => {
            eprintln!("usage: astc_tool encode|decode|compare|bench ... (see the file's header)");
            std::process::exit(2);
        }
    }
}
