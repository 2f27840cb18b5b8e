//! # The base texture: a gradient along `v` with masked colour layers, or an embedded PNG
//!
//! Procedural: per texel, the gradient's colour at body-local `v` ([`Grid::local_uv`]: from the
//! root, 0, to the tip, 1, wherever the texel lies in the atlas; piecewise linear between keys),
//! then each layer blended over it with `opacity × mask(u, v)` (the usual "over" operator on
//! sRGB values). PNG: the image covers the whole atlas and is sampled nearest at each
//! texel centre. Noise in base layers is keyed by the field's `salt` only, so every item of a
//! species shares its base texture (and a shader can share one base map).
//!
//! A layer's `surface` pattern ([`super::surface`]) multiplies its mask: it is evaluated at the
//! texel's place on the surface in mm (turn around, distance along, radius), not at `(u, v)`,
//! so lenticels, pores, streaks and rings keep their real size wherever the chart stretches;
//! pole masks (stem scars, shoulders, russet, a banana's tips) are caps measured in mm from the
//! body's axis ([`super::spec::SurfaceField::Pole`]). No paint reads a body texel's atlas
//! position or a chart's rectangle, so it holds for any chart layout.
//!
//! **Branches.** A spawned branch (a growth, a twin fruit, a tomato's lobe, a carrot's fork) is
//! the body's own skin. Its slot's texels take the gradient and the masks at the body-local `v`
//! where branches join (the base's `branch_v`), not at their own `v` from the branch's root,
//! which painted an apple's growth with its stem end's green and no blush. Their surface
//! patterns are evaluated at the slot's own place, so noise and lenticels keep their size in mm.
//! Streaks are spaced and faded for the body's radius at that `v`: as many a mm around as the
//! body has, and as strong, not merged and faded as at a pole of the slot's small radius. The
//! base stays one texture per species: an item's branch joins its body at its own place (which
//! node, which azimuth), and the slot shows the body's skin at the species' join `v`, the same
//! blush, stripes and lenticels, not the very stripe that runs into the join.
//!
//! The gutters (texels outside every chart and part region) are not painted: each copies the
//! painted texel nearest to it in the atlas (a breadth-first flood from the painted texels, 4
//! neighbours, in index order), which is what filtering and mipmaps bleed into them.
//!
//! The material rides along: the skin's relief (`Σ height_mm × mask` over the layers: pores,
//! lenticels, rings) becomes the day-0 height map, and its perceptual roughness (the base
//! texture's `roughness`, each layer's blended over it with its mask) is stored as smoothness
//! `round((1 − roughness) · 255)` in the albedo's alpha: the channel Unity's Standard and URP Lit
//! shaders read with "Smoothness Source: Albedo Alpha", so every path that carries the albedo
//! (live tiles, bakes, the C ABI) carries the gloss too. Exporters turn it back into glTF's
//! `metallicRoughnessTexture` ([`smoothness_to_roughness`]) and write the albedo opaque.
//!
//! The parts' regions of the atlas ([`crate::stages::atlas::part_rect`]: stalks, sepals) take
//! their own paint ([`super::spec::PartPaints`]): a gradient from the part's base to its tip
//! with fibres along it (a value noise with 24 cells around the part and 3 along it), and the
//! part's own roughness and relief. Parts age through p-systems of their own
//! ([`super::spec::PSystemSpec::part`]: a stalk drying from its cut, sepals wilting), composited
//! over this paint like the skin's.

use crate::Limits;

use super::composite::encode_height;
use super::embedded::decode_png;
use super::field::Compiled;
use super::grid::Grid;
use super::spec::{BaseLayer, BaseTexture, Field, PartPaint};
use super::surface::{CompiledSurface, SurfacePoint};
use crate::stages::atlas;

/// Default base colour (sRGB) when a gradient has no keys.
pub const DEFAULT_RGB: [f32; 3] = [0.5, 0.5, 0.5];

/// The base maps of a species at one size: what every item starts from.
#[derive(Debug, Clone, PartialEq)]
pub struct BaseMaps {
    /// RGBA8, sRGB colour, alpha = smoothness `round((1 − roughness) · 255)`.
    pub albedo: Vec<u8>,
    /// The skin's relief, encoded as the manager's height map (32768 = undisplaced).
    pub height: Vec<u16>,
}

/// Smoothness (albedo alpha) to glTF perceptual roughness, as a byte: `255 − alpha`.
#[inline]
pub fn smoothness_to_roughness(alpha: u8) -> u8 {
    255 - alpha
}

/// Perceptual roughness in `[0, 1]` to the smoothness byte stored in the albedo's alpha.
#[inline]
pub fn roughness_to_smoothness(roughness: f32) -> u8 {
    ((1.0 - roughness.clamp(0.0, 1.0)) * 255.0 + 0.5) as u8
}

/// Renders the base maps for `grid`; `height_units_per_mm` converts the layers' relief to
/// height-map units (`32767 / height_scale_mm`).
pub fn render(
    base: &BaseTexture,
    grid: &Grid,
    height_units_per_mm: f32,
    limits: &Limits,
) -> Result<BaseMaps, String> {
    let n = grid.len();
    let mut out = vec![0u8; n * 4];
    let mut height = vec![super::composite::HEIGHT_ZERO; n];
    match base {
        BaseTexture::Procedural {
            gradient,
            layers,
            roughness,
            parts,
            branch_v,
        } => {
            let branch_v = branch_v.unwrap_or(super::spec::DEFAULT_BRANCH_V);
            let join_r = body_radius_at(grid, branch_v);
            let painters = [
                PartPainter::new(crate::PartKind::Stalk, &parts.stalk, 11, limits)?,
                PartPainter::new(crate::PartKind::Calyx, &parts.calyx, 12, limits)?,
            ];
            // The mean of each chart texel's longer side: which noises a lattice samples.
            let (sum, count) = (0..n)
                .filter(|&i| grid.chart[i] != super::grid::NO_CHART)
                .fold((0.0f64, 0usize), |(s, c), i| {
                    (s + f64::from(grid.edge[i][0].max(grid.edge[i][1])), c + 1)
                });
            let texel_mm = (sum / count.max(1) as f64) as f32;
            let around = join_ring(grid, branch_v);
            let compiled: Vec<(Compiled, Option<CompiledSurface>, &BaseLayer)> = layers
                .iter()
                .map(|l| {
                    Ok((
                        Compiled::new(&l.mask, 0, limits)?,
                        l.surface.as_ref().map(|f| {
                            let mut c = CompiledSurface::for_grid(f, texel_mm, n);
                            c.for_branches(grid, &around, BRANCH_PATCH * join_r);
                            c
                        }),
                        l,
                    ))
                })
                .collect::<Result<_, String>>()?;
            let on_surface = compiled.iter().any(|c| c.1.is_some());
            let chans: Vec<Vec<[f32; 2]>> = (0..3)
                .map(|c| gradient.iter().map(|k| [k.at, k.rgb[c]]).collect())
                .collect();
            let s = grid.size as usize;
            let mut gutter = vec![false; n];
            for i in 0..n {
                if grid.chart[i] == super::grid::NO_CHART {
                    let uv = [
                        ((i % s) as f32 + 0.5) / s as f32,
                        ((i / s) as f32 + 0.5) / s as f32,
                    ];
                    if let Some(p) = painters.iter().find(|p| p.rect.contains(uv)) {
                        let (rgba, h) = p.paint(uv);
                        out[i * 4..i * 4 + 4].copy_from_slice(&rgba);
                        height[i] = encode_height(h * height_units_per_mm);
                        continue;
                    }
                    // A gutter: filled below with a copy of its nearest painted texel.
                    gutter[i] = true;
                    continue;
                }
                let (u, v) = grid.local_uv(i);
                // A branch slot's texel wears the body's skin where the branch joins it.
                let branch = is_branch(grid, i);
                let v = if branch { branch_v } else { v };
                let pt = if !on_surface {
                    SurfacePoint::new(0.0, 0.0, 0.0, 0)
                } else if branch && join_r > 0.0 {
                    SurfacePoint::at_texel(grid, i).on_branch(join_r)
                } else {
                    SurfacePoint::at_texel(grid, i)
                };
                let mut c = [0.0f32; 3];
                for (ch, c) in c.iter_mut().enumerate() {
                    *c = if gradient.is_empty() {
                        DEFAULT_RGB[ch]
                    } else {
                        super::field::piecewise(&chans[ch], v)
                    };
                }
                let (mut r, mut h) = (*roughness, 0.0f32);
                for (mask, surface, layer) in &compiled {
                    let mut m = mask.eval(u, v);
                    if m <= 0.0 {
                        continue;
                    }
                    if let Some(sf) = surface {
                        m *= sf.eval_texel(grid, i, &pt, v);
                        if m <= 0.0 {
                            continue;
                        }
                    }
                    let a = layer.opacity * m;
                    if a > 0.0 {
                        for (c, l) in c.iter_mut().zip(layer.rgb) {
                            *c += (l - *c) * a;
                        }
                    }
                    h += layer.height_mm * m;
                    if let Some(lr) = layer.roughness {
                        r += (lr - r) * m;
                    }
                }
                let o = &mut out[i * 4..i * 4 + 4];
                for ch in 0..3 {
                    o[ch] = (c[ch].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
                }
                o[3] = roughness_to_smoothness(r);
                height[i] = encode_height(h * height_units_per_mm);
            }
            fill_gutters(&mut out, &mut height, s, &gutter);
        }
        BaseTexture::Png {
            png_base64,
            roughness,
        } => {
            let img = decode_png(png_base64, limits)?;
            let s = grid.size as usize;
            let alpha = roughness_to_smoothness(*roughness);
            for i in 0..n {
                let (x, y) = (i % s, i / s);
                let p = img.sample((x as f32 + 0.5) / s as f32, (y as f32 + 0.5) / s as f32);
                out[i * 4..i * 4 + 3].copy_from_slice(&p[..3]);
                out[i * 4 + 3] = alpha;
            }
        }
    }
    Ok(BaseMaps {
        albedo: out,
        height,
    })
}

/// Whether texel `i` lies in a branch slot (a spawned branch's chart).
fn is_branch(grid: &Grid, i: usize) -> bool {
    let c = grid.chart[i];
    c != super::grid::NO_CHART && (1..super::grid::CAP_INDEX).contains(&usize::from(c))
}

/// A noise of cells at least this many times the body's radius at the join wide is a patch
/// pattern (a blush): a branch takes its mean around the join ([`CompiledSurface::for_branches`]).
const BRANCH_PATCH: f32 = 0.25;

/// The body texels (owned, band or caps) within 0.05 of body-local `v` (the whole body's if none
/// lies there): the ring where branches join.
fn join_ring(grid: &Grid, v: f32) -> Vec<usize> {
    let on_body = |i: usize| {
        let c = grid.chart[i];
        c != super::grid::NO_CHART && !is_branch(grid, i) && grid.is_owned(i)
    };
    let near: Vec<usize> = (0..grid.len())
        .filter(|&i| on_body(i) && (grid.local_uv(i).1 - v).abs() <= 0.05)
        .collect();
    if near.is_empty() {
        (0..grid.len()).filter(|&i| on_body(i)).collect()
    } else {
        near
    }
}

/// The body's median radius in mm ([`Grid::radius`]) over the ring [`join_ring`] gives: what a
/// branch joining it there has around it.
fn body_radius_at(grid: &Grid, v: f32) -> f32 {
    let mut near: Vec<f32> = join_ring(grid, v).iter().map(|&i| grid.radius[i]).collect();
    near.sort_by(f32::total_cmp);
    near.get(near.len() / 2).copied().unwrap_or(0.0)
}

/// Gives every gutter texel (`gutter[i]`) the albedo and height of the painted texel nearest to
/// it: a breadth-first flood over the atlas (`size`² texels, 4 neighbours) from the painted
/// texels that touch a gutter, in index order, so the result is deterministic. It needs no
/// chart rectangle: whatever lies beside a gutter is what it repeats.
fn fill_gutters(out: &mut [u8], height: &mut [u16], size: usize, gutter: &[bool]) {
    let n = gutter.len();
    let mut from = vec![u32::MAX; n];
    let near = |i: usize, f: &mut dyn FnMut(usize)| {
        let (x, y) = (i % size, i / size);
        if x > 0 {
            f(i - 1);
        }
        if x + 1 < size {
            f(i + 1);
        }
        if y > 0 {
            f(i - size);
        }
        if y + 1 < size {
            f(i + size);
        }
    };
    let mut queue = std::collections::VecDeque::new();
    for i in (0..n).filter(|&i| !gutter[i]) {
        let mut touches = false;
        near(i, &mut |j| touches |= gutter[j]);
        if touches {
            from[i] = i as u32;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        let src = from[i];
        near(i, &mut |j| {
            if gutter[j] && from[j] == u32::MAX {
                from[j] = src;
                queue.push_back(j);
            }
        });
    }
    for i in (0..n).filter(|&i| gutter[i] && from[i] != u32::MAX) {
        let j = from[i] as usize;
        out.copy_within(j * 4..j * 4 + 4, i * 4);
        height[i] = height[j];
    }
}

/// The fibre noise of a part region (24 cells around the part, 3 along): what its paint streaks
/// along ([`PartPainter`]) and what staggers its ageing onsets
/// ([`super::psystem::part_onsets`]), each with its own key.
pub(crate) fn part_fibres(salt: u32) -> Field {
    Field::Noise {
        cells_u: 24,
        cells_v: 3,
        octaves: 2,
        low: 0.0,
        high: 1.0,
        salt,
    }
}

/// Paints one part kind's atlas region.
struct PartPainter<'a> {
    rect: atlas::ChartRect,
    paint: &'a PartPaint,
    chans: [Vec<[f32; 2]>; 3],
    fibres: Compiled,
}

impl<'a> PartPainter<'a> {
    fn new(
        kind: crate::PartKind,
        paint: &'a PartPaint,
        salt: u32,
        limits: &Limits,
    ) -> Result<Self, String> {
        let fibres = part_fibres(salt);
        Ok(PartPainter {
            rect: atlas::part_rect(kind),
            paint,
            chans: [0, 1, 2].map(|c| paint.gradient.iter().map(|k| [k.at, k.rgb[c]]).collect()),
            fibres: Compiled::new(&fibres, 0, limits)?,
        })
    }

    /// The albedo (alpha = smoothness) and relief in mm at atlas point `uv` of the region.
    fn paint(&self, uv: [f32; 2]) -> ([u8; 4], f32) {
        let [u, v] = self.rect.to_local(uv).map(|x| x.clamp(0.0, 1.0));
        let f = self.fibres.eval(u, v) - 0.5;
        let shade = 1.0 + self.paint.fibres * f;
        let mut o = [0u8; 4];
        for (ch, o) in o.iter_mut().take(3).enumerate() {
            let c = if self.chans[ch].is_empty() {
                DEFAULT_RGB[ch]
            } else {
                super::field::piecewise(&self.chans[ch], v)
            };
            *o = ((c * shade).clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
        }
        o[3] = roughness_to_smoothness(self.paint.roughness);
        (o, self.paint.height_mm * 2.0 * f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gutters_copy_their_nearest_painted_texel() {
        // A 6 × 3 atlas: painted columns 0 and 5 (values 10 + y and 50 + y), gutters between.
        let (size, n) = (6usize, 36usize);
        let mut gutter = vec![false; n];
        let (mut out, mut height) = (vec![0u8; n * 4], vec![0u16; n]);
        for i in 0..n {
            let (x, y) = (i % size, i / size);
            match x {
                0 => height[i] = 10 + y as u16,
                5 => height[i] = 50 + y as u16,
                _ => gutter[i] = true,
            }
            out[i * 4] = height[i] as u8;
        }
        fill_gutters(&mut out, &mut height, size, &gutter);
        for i in 0..n {
            let (x, y) = (i % size, i / size);
            let want = if x <= 2 { 10 + y } else { 50 + y } as u16;
            assert_eq!(
                (height[i], u16::from(out[i * 4])),
                (want, want),
                "texel ({x}, {y})"
            );
        }
    }
}
