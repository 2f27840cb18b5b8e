//! # Embedded images: standard base64 (RFC 4648 §4) and PNG (ISO/IEC 15948) decoding
//!
//! The one place where a preset's `png_base64` text becomes pixels. Validation
//! ([`super::spec`]) calls it to check an image before a preset is accepted; the texture sources
//! ([`super::field`], [`super::base`]) call it to use one. It depends on nothing else of the
//! ageing stage, so the spec and the fields both point here and never at each other.

use crate::Limits;

/// A decoded embedded image: 8-bit RGBA, row 0 at chart `v = 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA8 pixels, row-major.
    pub rgba: Vec<u8>,
}

impl Image {
    /// The pixel nearest `(u, v) ∈ [0, 1]²`.
    pub fn sample(&self, u: f32, v: f32) -> [u8; 4] {
        let x = ((u * self.width as f32) as u32).min(self.width - 1);
        let y = ((v * self.height as f32) as u32).min(self.height - 1);
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }
}

/// Decodes standard base64 (padding optional, ASCII whitespace ignored).
pub fn decode_base64(text: &str) -> Result<Vec<u8>, String> {
    let mut out = Vec::with_capacity(text.len() / 4 * 3);
    let mut acc: u32 = 0;
    let mut bits = 0u32;
    for (i, b) in text.bytes().enumerate() {
        let val = match b {
            b'A'..=b'Z' => b - b'A',
            b'a'..=b'z' => b - b'a' + 26,
            b'0'..=b'9' => b - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' => break,
            b' ' | b'\n' | b'\r' | b'\t' => continue,
            _ => return Err(format!("not base64: byte {i} is {b:#04x}")),
        };
        acc = (acc << 6) | u32::from(val);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Ok(out)
}

/// Decodes an embedded base64 PNG, checking its size against `limits.max_texture_size`.
pub fn decode_png(text: &str, limits: &Limits) -> Result<Image, String> {
    let bytes = decode_base64(text)?;
    let mut reader = image::ImageReader::new(std::io::Cursor::new(&bytes[..]));
    reader.set_format(image::ImageFormat::Png);
    let (w, h) = reader
        .into_dimensions()
        .map_err(|e| format!("not a PNG: {e}"))?;
    let max = limits.max_texture_size;
    if w == 0 || h == 0 || w > max || h > max {
        return Err(format!("image is {w}×{h}; each side must be in [1, {max}]"));
    }
    let img = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .map_err(|e| format!("not a PNG: {e}"))?;
    let rgba = img.to_rgba8();
    Ok(Image {
        width: w,
        height: h,
        rgba: rgba.into_raw(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_known_text() {
        assert_eq!(decode_base64("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(decode_base64("aGVsbG8").unwrap(), b"hello");
        assert!(decode_base64("a$b").is_err());
    }
}
