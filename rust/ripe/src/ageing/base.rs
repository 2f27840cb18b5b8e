//! # The base texture: a gradient along `v` with masked colour layers, or an embedded PNG
//!
//! Procedural: per texel, the gradient's colour at chart-local `v` (piecewise linear between
//! keys), then each layer blended over it with `opacity × mask(u, v)` (the usual "over"
//! operator on sRGB values). PNG: the image covers the whole atlas and is sampled nearest at each
//! texel centre. Noise in base layers is keyed by the field's `salt` only, so every item of a
//! species shares its base texture (and a shader can share one base map).

use crate::Limits;

use super::embedded::decode_png;
use super::field::Compiled;
use super::grid::Grid;
use super::spec::BaseTexture;

/// Default base colour (sRGB) when a gradient has no keys.
pub const DEFAULT_RGB: [f32; 3] = [0.5, 0.5, 0.5];

/// Renders the base texture as RGBA8 (alpha 255) for `grid`.
pub fn render(base: &BaseTexture, grid: &Grid, limits: &Limits) -> Result<Vec<u8>, String> {
    let n = grid.len();
    let mut out = vec![0u8; n * 4];
    match base {
        BaseTexture::Procedural { gradient, layers } => {
            let compiled: Vec<(Compiled, [f32; 3], f32)> = layers
                .iter()
                .map(|l| Ok((Compiled::new(&l.mask, 0, limits)?, l.rgb, l.opacity)))
                .collect::<Result<_, String>>()?;
            let chans: Vec<Vec<[f32; 2]>> = (0..3)
                .map(|c| gradient.iter().map(|k| [k.at, k.rgb[c]]).collect())
                .collect();
            for i in 0..n {
                let (u, v) = grid.local_uv(i);
                let mut c = [0.0f32; 3];
                for (ch, c) in c.iter_mut().enumerate() {
                    *c = if gradient.is_empty() {
                        DEFAULT_RGB[ch]
                    } else {
                        super::field::piecewise(&chans[ch], v)
                    };
                }
                for (mask, rgb, opacity) in &compiled {
                    let a = opacity * mask.eval(u, v);
                    if a > 0.0 {
                        for ch in 0..3 {
                            c[ch] += (rgb[ch] - c[ch]) * a;
                        }
                    }
                }
                let o = &mut out[i * 4..i * 4 + 4];
                for ch in 0..3 {
                    o[ch] = (c[ch].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
                }
                o[3] = 255;
            }
        }
        BaseTexture::Png { png_base64 } => {
            let img = decode_png(png_base64, limits)?;
            let s = grid.size as usize;
            for i in 0..n {
                let (x, y) = (i % s, i / s);
                let p = img.sample((x as f32 + 0.5) / s as f32, (y as f32 + 0.5) / s as f32);
                out[i * 4..i * 4 + 4].copy_from_slice(&p);
            }
        }
    }
    Ok(out)
}
