//! PNG encoding (ISO/IEC 15948) through the `image` crate, and tangent-space normal maps derived
//! from height maps by central differences (the Sobel-free form used by most texture tools).
//!
//! Row 0 of every buffer is the first PNG row, which is atlas `v = 0` ([`crate::atlas`]) and glTF's
//! first image row: no flip anywhere. Encoder settings are fixed (default deflate level, adaptive
//! filters), so the same pixels always give the same bytes.

use image::ExtendedColorType;
use image::ImageEncoder;
use image::codecs::png::{CompressionType, FilterType, PngEncoder};

use crate::{Error, Result};

fn check_len(
    name: &'static str,
    got: usize,
    width: u32,
    height: u32,
    channels: usize,
) -> Result<()> {
    let want = width as usize * height as usize * channels;
    if width == 0 || height == 0 {
        return Err(Error::argument(
            name,
            format!("image is {width}×{height}: both sides must be > 0"),
        ));
    }
    if got != want {
        return Err(Error::argument(
            name,
            format!(
                "has {got} values, a {width}×{height} image with {channels} channels needs {want}"
            ),
        ));
    }
    Ok(())
}

fn encode(width: u32, height: u32, bytes: &[u8], color: ExtendedColorType) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    PngEncoder::new_with_quality(&mut out, CompressionType::Default, FilterType::Adaptive)
        .write_image(bytes, width, height, color)
        .map_err(|e| Error::argument("image", e.to_string()))?;
    Ok(out)
}

/// Encodes an RGBA8 image (`width · height · 4` bytes, row-major, row 0 first) as PNG.
pub fn rgba8(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>> {
    check_len("rgba", rgba.len(), width, height, 4)?;
    encode(width, height, rgba, ExtendedColorType::Rgba8)
}

/// Encodes an RGB8 image (`width · height · 3` bytes) as PNG.
pub fn rgb8(width: u32, height: u32, rgb: &[u8]) -> Result<Vec<u8>> {
    check_len("rgb", rgb.len(), width, height, 3)?;
    encode(width, height, rgb, ExtendedColorType::Rgb8)
}

/// Encodes a 16-bit greyscale image (`width · height` values) as PNG (big-endian samples, as
/// PNG requires; the encoder reorders).
pub fn gray16(width: u32, height: u32, values: &[u16]) -> Result<Vec<u8>> {
    check_len("values", values.len(), width, height, 1)?;
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    encode(width, height, &bytes, ExtendedColorType::L16)
}

/// The albedo as shown in a file or a glTF base colour: RGBA8 with alpha 255. The ageing
/// textures keep the skin's smoothness in the alpha channel (see [`crate::stages::ageing::base`]);
/// [`metallic_roughness_from_albedo`] turns that into its own map.
pub fn opaque_albedo(rgba: &[u8]) -> Vec<u8> {
    let mut out = rgba.to_vec();
    for px in out.chunks_exact_mut(4) {
        px[3] = 255;
    }
    out
}

/// A glTF `metallicRoughnessTexture` (RGB8, glTF §3.9.2: roughness in green, metalness in blue)
/// from an ageing albedo whose alpha is the smoothness: G = 255 − alpha, B = 0 (produce is not
/// metal), R = 255 (the channel glTF leaves to occlusion maps packed alongside: none here).
/// Errors: [`Error::Argument`] `rgba` not a whole number of texels.
pub fn metallic_roughness_from_albedo(rgba: &[u8]) -> Result<Vec<u8>> {
    if rgba.len() % 4 != 0 {
        return Err(Error::argument(
            "rgba",
            format!(
                "has {} bytes, not a whole number of RGBA8 texels",
                rgba.len()
            ),
        ));
    }
    Ok(rgba
        .chunks_exact(4)
        .flat_map(|px| [255, 255 - px[3], 0])
        .collect())
}

/// The roughness alone as 8-bit grey (`255 − alpha` of an ageing albedo), for OBJ's `map_Pr`.
pub fn roughness_from_albedo(rgba: &[u8]) -> Vec<u8> {
    rgba.chunks_exact(4).map(|px| 255 - px[3]).collect()
}

/// Encodes an 8-bit greyscale image (`width · height` values) as PNG.
pub fn gray8(width: u32, height: u32, values: &[u8]) -> Result<Vec<u8>> {
    check_len("values", values.len(), width, height, 1)?;
    encode(width, height, values, ExtendedColorType::L8)
}

/// A tangent-space normal map (RGB8, `size²·3` bytes) from a square 16-bit height map.
///
/// `relief` is the height, in texels, that the full 16-bit range stands for: the slope along `u`
/// is `relief · Δh / 2` per texel by central differences (clamped at the edges). The normal is
/// `normalize(−∂h/∂u, −∂h/∂v, 1)` with red along the mesh tangent (+u) and green along the mesh
/// bitangent (+v, atlas rows increasing), encoded as `(n + 1) / 2 · 255` (glTF §3.9.3). A flat
/// height map gives (128, 128, 255) everywhere.
pub fn normal_map_from_height(height: &[u16], size: u32, relief: f32) -> Result<Vec<u8>> {
    check_len("height", height.len(), size, size, 1)?;
    if !relief.is_finite() || relief < 0.0 {
        return Err(Error::argument(
            "relief",
            format!("must be a finite number >= 0 (got {relief})"),
        ));
    }
    let n = size as usize;
    let h = |x: usize, y: usize| f32::from(height[y * n + x]) / 65535.0;
    let mut out = Vec::with_capacity(n * n * 3);
    for y in 0..n {
        let (y0, y1) = (y.saturating_sub(1), (y + 1).min(n - 1));
        for x in 0..n {
            let (x0, x1) = (x.saturating_sub(1), (x + 1).min(n - 1));
            let du = (h(x1, y) - h(x0, y)) * relief / (x1 - x0).max(1) as f32;
            let dv = (h(x, y1) - h(x, y0)) * relief / (y1 - y0).max(1) as f32;
            let len = (du * du + dv * dv + 1.0).sqrt();
            for c in [-du / len, -dv / len, 1.0 / len] {
                out.push(((c + 1.0) * 0.5 * 255.0).round().clamp(0.0, 255.0) as u8);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encodes_and_decodes_back() {
        let rgba: Vec<u8> = (0..4 * 3 * 4).map(|i| (i * 7) as u8).collect();
        let png = rgba8(4, 3, &rgba).unwrap();
        let img = image::load_from_memory(&png).unwrap().to_rgba8();
        assert_eq!((img.width(), img.height()), (4, 3));
        assert_eq!(img.into_raw(), rgba);

        let values: Vec<u16> = (0..6).map(|i| i * 10_000 + 1).collect();
        let png = gray16(3, 2, &values).unwrap();
        let img = image::load_from_memory(&png).unwrap().to_luma16();
        assert_eq!(img.into_raw(), values);
        assert_eq!(
            gray16(3, 2, &values).unwrap(),
            png,
            "same pixels, same bytes"
        );
    }

    #[test]
    fn roughness_comes_from_the_albedo_alpha() {
        let rgba = [10, 20, 30, 255, 40, 50, 60, 0, 1, 2, 3, 128];
        assert_eq!(
            metallic_roughness_from_albedo(&rgba).unwrap(),
            vec![255, 0, 0, 255, 255, 0, 255, 127, 0]
        );
        assert_eq!(roughness_from_albedo(&rgba), vec![0, 255, 127]);
        let o = opaque_albedo(&rgba);
        assert!(o.chunks(4).all(|p| p[3] == 255) && o[..3] == rgba[..3]);
        assert!(metallic_roughness_from_albedo(&rgba[..5]).is_err());
    }

    #[test]
    fn rejects_wrong_lengths() {
        let err = rgba8(2, 2, &[0; 15]).unwrap_err().to_string();
        assert!(err.contains("rgba") && err.contains("16"), "{err}");
        assert!(rgb8(0, 2, &[]).is_err());
        assert!(normal_map_from_height(&[0; 4], 2, f32::NAN).is_err());
    }

    #[test]
    fn normal_map_tilts_against_the_slope() {
        let flat = normal_map_from_height(&[1000; 16], 4, 8.0).unwrap();
        assert!(flat.chunks(3).all(|c| c == [128, 128, 255]));
        // Height rising along +u (x): the normal leans towards −u (red < 128), green stays 128.
        let ramp: Vec<u16> = (0..16).map(|i| (i % 4) as u16 * 20_000).collect();
        let nm = normal_map_from_height(&ramp, 4, 4.0).unwrap();
        let px = &nm[(4 + 1) * 3..(4 + 1) * 3 + 3];
        assert!(px[0] < 100 && px[1] == 128 && px[2] < 255, "{px:?}");
        // Height rising along +v (later rows): green < 128 (the normal leans towards −v, the
        // mesh bitangent's negative), red stays 128.
        let ramp: Vec<u16> = (0..16).map(|i| (i / 4) as u16 * 20_000).collect();
        let nm = normal_map_from_height(&ramp, 4, 4.0).unwrap();
        let px = &nm[(4 + 1) * 3..(4 + 1) * 3 + 3];
        assert!(px[0] == 128 && px[1] < 100 && px[2] < 255, "{px:?}");
        // More relief, steeper normals.
        let steep = normal_map_from_height(&ramp, 4, 16.0).unwrap();
        assert!(steep[(4 + 1) * 3 + 1] < px[1]);
    }
}
