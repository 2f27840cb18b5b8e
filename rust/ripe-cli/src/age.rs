//! `ripe age`: the texture of one item at each day of a range (paper §III-B, the live manager
//! stepping its p-systems in fixed steps), as RGBA8 albedo PNGs and 16-bit height PNGs, and one
//! strip image that shows the whole ripening at a glance: the item rendered with each day's
//! texture above the flat texture atlas of that day. The item is `ripe generate`'s item of the
//! same seed and deformity (standard shape by default), aged as `generate`, `market` and the Unity
//! spawner age it: over its own base where a spawned branch joins its body, with its spots
//! landing on its own skin ([`crate::produce::Prep::start`]). The manifest grades the item at
//! each day under its species' standard, as `ripe generate` and `market` do.

use std::path::PathBuf;

use ripe::export::png;
use serde_json::json;

use crate::common::{Progress, json_text, load_species};
use crate::out::{OutDir, write};
use crate::{Failure, font, produce, render};

/// The arguments of `ripe age`.
pub struct Args {
    /// Preset id or file.
    pub preset: String,
    /// Seed of the item (shape and ageing).
    pub seed: u64,
    /// Deformity of the item's shape in `[0, 1]` (0: the standard shape; the command line's
    /// `common::parse_unit` refuses any other, as `ripe::generate` does).
    pub deformity: f32,
    /// `START:END:STEP` in days, or `None` for the preset's whole range in steps of one day.
    pub days: Option<String>,
    /// Texture edge in texels.
    pub size: u32,
    /// Output folder.
    pub out: PathBuf,
    /// Overwrite existing files.
    pub force: bool,
}

/// Most frames one `ripe age` may write.
pub const MAX_FRAMES: usize = 2000;

/// Parses `START:END:STEP` (days) into the list of days, `END` included when the steps land on it.
pub fn parse_days(s: &str) -> Result<Vec<f32>, Failure> {
    let bad = |why: &str| {
        Failure::new(format!(
            "--days {s}: {why} (expected START:END:STEP in days, e.g. 0:14:0.5)"
        ))
    };
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("needs three numbers"));
    }
    let mut v = [0f64; 3];
    for (k, p) in parts.iter().enumerate() {
        v[k] = p
            .trim()
            .parse::<f64>()
            .map_err(|_| bad(&format!("`{p}` is not a number")))?;
        if !v[k].is_finite() {
            return Err(bad(&format!("`{p}` is not finite")));
        }
    }
    let [a, b, step] = v;
    if b < a {
        return Err(bad("END must be >= START"));
    }
    if step <= 0.0 {
        return Err(bad("STEP must be > 0"));
    }
    let n = ((b - a) / step + 1e-6).floor() as u64 + 1;
    if n as usize > MAX_FRAMES {
        return Err(bad(&format!("{n} frames, at most {MAX_FRAMES}")));
    }
    Ok((0..n).map(|i| (a + i as f64 * step) as f32).collect())
}

/// The days `ripe age` shows without `--days`: the preset's whole ageing `[t0, t1]`, one day
/// apart, or every few whole days when that would be more than [`MAX_FRAMES`] frames; the last
/// frame is `t1` itself. Any valid preset gets at least one frame and at most [`MAX_FRAMES`].
pub fn default_days(t0: f32, t1: f32) -> Vec<f32> {
    let (t0, t1) = (f64::from(t0), f64::from(t1).max(f64::from(t0)));
    let span = t1 - t0;
    let step = (span / (MAX_FRAMES - 1) as f64).ceil().max(1.0);
    let n = (span / step).floor() as usize + 1;
    let mut days: Vec<f32> = (0..n).map(|i| (t0 + i as f64 * step) as f32).collect();
    if days.last().is_some_and(|&d| f64::from(d) < t1 - 1e-4) {
        if days.len() == MAX_FRAMES {
            days.pop();
        }
        days.push(t1 as f32);
    }
    days
}

/// The label-friendly text of a day (`7.5`, `14`).
pub fn day_text(t: f32) -> String {
    let r = (t * 100.0).round() / 100.0;
    if r.fract() == 0.0 {
        format!("{r:.0}")
    } else {
        format!("{r}")
    }
}

/// Runs `ripe age`.
pub fn run(a: &Args) -> Result<(), Failure> {
    let species = load_species(&a.preset)?;
    // The item whose ripening the strip shows, aged on its own skin as `generate` ages it.
    let variant = produce::variants(&species, &[(a.seed, a.deformity)], 1, &|_, _| true)?.remove(0);
    let mesh = variant
        .lods
        .first()
        .ok_or_else(|| Failure::new("the shape pipeline returned no mesh"))?;
    let mut manager = produce::Prep::new(&species, a.size)?.start(a.seed, mesh)?;
    let (t0, t1) = (manager.start_time(), manager.end_time());
    let days = match &a.days {
        Some(d) => parse_days(d)?,
        None => default_days(t0, t1),
    };
    if let Some(&first) = days.first() {
        if first < t0 {
            return Err(Failure::new(format!(
                "--days starts at day {}, before preset `{}` starts ageing (day {})",
                day_text(first),
                species.id,
                day_text(t0)
            )));
        }
    }
    if let Some(&last) = days.last() {
        if last > t1 + 1e-4 {
            return Err(Failure::new(format!(
                "--days ends at day {}, after preset `{}` stops ageing (day {})",
                day_text(last),
                species.id,
                day_text(t1)
            )));
        }
    }

    let out = OutDir::create(&a.out, a.force)?;
    let stamp = |t: f32| format!("{t:06.2}");
    let mut names = Vec::new();
    for &t in &days {
        names.push(format!("albedo_day{}.png", stamp(t)));
        names.push(format!("height_day{}.png", stamp(t)));
        names.push(format!("roughness_day{}.png", stamp(t)));
    }
    names.push("strip.png".into());
    names.push("manifest.json".into());
    out.claim_all(&names)?;

    let mm = produce::mm_per_texel(mesh, a.size);
    let thumb = (4096 / days.len() as u32).clamp(32, 160);
    let label_h = font::LINE_H + 4;
    let (w, h) = (thumb * days.len() as u32, 2 * thumb + label_h);
    let mut strip = vec![0u8; (w * h * 3) as usize];
    for px in strip.chunks_exact_mut(3) {
        px.copy_from_slice(&render::BACKGROUND);
    }
    let bar = Progress::new("days", days.len());
    let mut frames = Vec::new();
    for (k, &t) in days.iter().enumerate() {
        let look = manager.seek(t)?;
        let grade = manager.grade(&species, &variant)?;
        let normals =
            png::normal_map_from_height(&look.height, a.size, produce::relief(&look, mm))?;
        let (albedo, height) = (look.albedo, look.height);
        let (an, hn, rn) = (
            format!("albedo_day{}.png", stamp(t)),
            format!("height_day{}.png", stamp(t)),
            format!("roughness_day{}.png", stamp(t)),
        );
        let opaque = png::opaque_albedo(&albedo);
        write(&out.root().join(&an), &png::rgba8(a.size, a.size, &opaque)?)?;
        write(
            &out.root().join(&hn),
            &png::gray16(a.size, a.size, &height)?,
        )?;
        let rough = png::roughness_from_albedo(&albedo);
        write(&out.root().join(&rn), &png::gray8(a.size, a.size, &rough)?)?;
        frames.push(json!({
            "day": t, "albedo": an, "height": hn, "roughness": rn,
            "grade": crate::common::grade_json(&grade),
        }));

        // Strip cell: the rendered item, its label, the atlas below.
        let x0 = k as u32 * thumb;
        let item =
            render::Item::from_mesh("", mesh, &albedo, a.size).with_normal_map(&normals, a.size);
        let pic = render::render_item(&item, thumb);
        blit(&mut strip, w, x0, 0, &pic, thumb, thumb);
        let label = format!("DAY {}", day_text(t));
        let tx = x0 as i32 + (thumb.saturating_sub(font::text_width(&label, 1)) / 2) as i32;
        font::draw_text(
            &mut strip,
            w,
            tx,
            (thumb + 2) as i32,
            &label,
            1,
            [40, 40, 40],
        );
        let atlas = downscale_rgba(&albedo, a.size, thumb);
        blit(&mut strip, w, x0, thumb + label_h, &atlas, thumb, thumb);
        bar.tick(k + 1, days.len());
    }
    write(&out.root().join("strip.png"), &png::rgb8(w, h, &strip)?)?;
    let manifest = json!({
        "generator": ripe::GENERATOR,
        "output_version": ripe::output_version(),
        "preset_format": ripe::preset_format_version(),
        "species": species.id,
        "preset_hash": species.content_hash(),
        "seed": a.seed,
        "deformity": a.deformity,
        "texture_size": a.size,
        "ageing_days": [t0, t1],
        "height_encoding": "16-bit PNG, ripe::ageing encoding (32768 = no relief)",
        "frames": frames,
        "strip": "strip.png",
    });
    write(&out.root().join("manifest.json"), &json_text(&manifest))?;
    crate::console::note(&format!(
        "wrote {} days of {} to {}",
        days.len(),
        species.id,
        out.root().display()
    ));
    Ok(())
}

/// Copies an RGB8 picture `pw × ph` into an RGB8 image `w` wide at `(x0, y0)`.
pub fn blit(dst: &mut [u8], w: u32, x0: u32, y0: u32, src: &[u8], pw: u32, ph: u32) {
    for y in 0..ph {
        let d = (((y0 + y) * w + x0) * 3) as usize;
        let s = (y * pw * 3) as usize;
        if d + (pw * 3) as usize <= dst.len() {
            dst[d..d + (pw * 3) as usize].copy_from_slice(&src[s..s + (pw * 3) as usize]);
        }
    }
}

/// Box-filters a square RGBA8 texture of `size` to an RGB8 picture of `to` (nearest when enlarging).
pub fn downscale_rgba(rgba: &[u8], size: u32, to: u32) -> Vec<u8> {
    let mut out = Vec::with_capacity((to * to * 3) as usize);
    for y in 0..to {
        let (ya, yb) = (y * size / to, ((y + 1) * size / to).max(y * size / to + 1));
        for x in 0..to {
            let (xa, xb) = (x * size / to, ((x + 1) * size / to).max(x * size / to + 1));
            let mut acc = [0u32; 3];
            for sy in ya..yb {
                for sx in xa..xb {
                    let i = ((sy * size + sx) * 4) as usize;
                    for c in 0..3 {
                        acc[c] += u32::from(rgba[i + c]);
                    }
                }
            }
            let n = (yb - ya) * (xb - xa);
            out.extend(acc.iter().map(|&c| (c / n) as u8));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn day_ranges() {
        assert_eq!(
            parse_days("0:2:0.5").unwrap(),
            vec![0.0, 0.5, 1.0, 1.5, 2.0]
        );
        assert_eq!(parse_days("3:3:1").unwrap(), vec![3.0]);
        assert_eq!(parse_days("-1:1:1").unwrap(), vec![-1.0, 0.0, 1.0]);
        assert_eq!(parse_days("0:1:0.3").unwrap().len(), 4);
        for bad in [
            "0:14",
            "a:1:1",
            "5:1:1",
            "0:1:0",
            "0:1:-1",
            "0:1e9:0.001",
            "0:inf:1",
        ] {
            let e = parse_days(bad).unwrap_err();
            assert!(e.message.contains("--days"), "{bad}: {}", e.message);
        }
        assert_eq!(day_text(7.5), "7.5");
        assert_eq!(day_text(14.0), "14");
    }

    #[test]
    fn downscale_averages() {
        let rgba = [
            10, 20, 30, 255, 30, 40, 50, 255, 10, 20, 30, 255, 30, 40, 50, 255,
        ];
        assert_eq!(downscale_rgba(&rgba, 2, 1), vec![20, 30, 40]);
        assert_eq!(downscale_rgba(&rgba, 2, 4).len(), 48);
    }

    #[test]
    fn default_days_fit_any_valid_preset() {
        // Issue 15: `end_days: 4000` once asked for 4001 frames; `start_days: -1` was refused.
        for (t0, t1) in [
            (0.0, 40.0),
            (-1.0, 40.0),
            (0.0, 4000.0),
            (-5.0, 1e5),
            (3.0, 3.0),
        ] {
            let d = default_days(t0, t1);
            assert!(
                !d.is_empty() && d.len() <= MAX_FRAMES,
                "{t0}..{t1}: {}",
                d.len()
            );
            assert_eq!(d[0], t0);
            assert_eq!(*d.last().unwrap(), t1);
            assert!(d.windows(2).all(|w| w[1] > w[0]), "{t0}..{t1}");
        }
        assert_eq!(default_days(0.0, 3.0), [0.0, 1.0, 2.0, 3.0]);
        assert_eq!(default_days(-1.0, 40.0).len(), 42);
    }
}
