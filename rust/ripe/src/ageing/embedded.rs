//! # Embedded images: standard base64 (RFC 4648 §4) and PNG (ISO/IEC 15948) decoding
//!
//! The one place where a preset's `png_base64` text becomes pixels. Validation
//! ([`super::spec`]) calls it to check an image before a preset is accepted; the texture sources
//! ([`super::field`], [`super::base`]) call it to use one. It depends on nothing else of the
//! ageing stage, so the spec and the fields both point here and never at each other.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use sha2::{Digest, Sha256};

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

/// Most decoded images kept by [`decode_png`]'s cache.
const CACHE_IMAGES: usize = 8;
/// Most decoded bytes kept by [`decode_png`]'s cache (a 4096² image alone is 64 MiB and is not
/// kept).
const CACHE_BYTES: usize = 48 << 20;

/// Decoded images by the SHA-256 of their base64 text, most recently used last.
type Cache = Vec<([u8; 32], Arc<Image>)>;

fn cache() -> &'static Mutex<Cache> {
    static CACHE: OnceLock<Mutex<Cache>> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(Vec::new()))
}

/// Images actually decoded (cache misses), for the tests.
static DECODES: AtomicUsize = AtomicUsize::new(0);

/// Decodes an embedded base64 PNG, checking its size against `limits.max_texture_size`.
///
/// A preset's images are decoded when it is validated and used again by every ageing
/// preparation made from it, so decoded images are kept in a small process-wide cache keyed by
/// the SHA-256 of the text (at most [`CACHE_IMAGES`] images and [`CACHE_BYTES`] bytes, least
/// recently used dropped first): the same text is inflated once, and the result is the same
/// image whether it came from the cache or not. The size check runs on every call, against the
/// caller's limits.
pub fn decode_png(text: &str, limits: &Limits) -> Result<Arc<Image>, String> {
    let key: [u8; 32] = Sha256::digest(text.as_bytes()).into();
    let hit = {
        let mut c = cache().lock().unwrap_or_else(|e| e.into_inner());
        c.iter().position(|(k, _)| *k == key).map(|i| {
            let e = c.remove(i);
            let img = Arc::clone(&e.1);
            c.push(e);
            img
        })
    };
    if let Some(img) = hit {
        check_size(img.width, img.height, limits)?;
        return Ok(img);
    }
    let img = Arc::new(decode_uncached(text, limits)?);
    DECODES.fetch_add(1, Ordering::Relaxed);
    if img.rgba.len() <= CACHE_BYTES {
        let mut c = cache().lock().unwrap_or_else(|e| e.into_inner());
        if !c.iter().any(|(k, _)| *k == key) {
            c.push((key, Arc::clone(&img)));
        }
        while c.len() > CACHE_IMAGES
            || c.iter().map(|(_, i)| i.rgba.len()).sum::<usize>() > CACHE_BYTES
        {
            c.remove(0);
        }
    }
    Ok(img)
}

fn check_size(w: u32, h: u32, limits: &Limits) -> Result<(), String> {
    let max = limits.max_texture_size;
    if w == 0 || h == 0 || w > max || h > max {
        return Err(format!("image is {w}×{h}; each side must be in [1, {max}]"));
    }
    Ok(())
}

fn decode_uncached(text: &str, limits: &Limits) -> Result<Image, String> {
    let bytes = decode_base64(text)?;
    let mut reader = image::ImageReader::new(std::io::Cursor::new(&bytes[..]));
    reader.set_format(image::ImageFormat::Png);
    let (w, h) = reader
        .into_dimensions()
        .map_err(|e| format!("not a PNG: {e}"))?;
    check_size(w, h, limits)?;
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

    fn base64(bytes: &[u8]) -> String {
        const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        let mut out = String::new();
        for c in bytes.chunks(3) {
            let n = (u32::from(c[0]) << 16)
                | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
                | u32::from(*c.get(2).unwrap_or(&0));
            for k in 0..4 {
                if k <= c.len() {
                    out.push(A[(n >> (18 - 6 * k)) as usize & 63] as char);
                } else {
                    out.push('=');
                }
            }
        }
        out
    }

    fn png_text(w: u32, h: u32, salt: u8) -> String {
        let img = image::RgbaImage::from_fn(w, h, |x, y| {
            image::Rgba([x as u8, y as u8, salt, 255 - salt])
        });
        let mut bytes = Vec::new();
        img.write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .unwrap();
        base64(&bytes)
    }

    #[test]
    fn an_image_is_decoded_once_and_checked_on_every_call() {
        let text = png_text(5, 3, 201);
        let limits = Limits::default();
        let a = decode_png(&text, &limits).unwrap();
        let b = decode_png(&text, &limits).unwrap();
        assert!(Arc::ptr_eq(&a, &b), "the second call is the cached image");
        assert_eq!((a.width, a.height), (5, 3));
        assert_eq!(a.sample(0.99, 0.99), [4, 2, 201, 54]);
        assert_eq!(
            *a,
            decode_uncached(&text, &limits).unwrap(),
            "cached = decoded"
        );
        // The caller's limits apply to a cached image too.
        let small = Limits::default().with_max_texture_size(4);
        let e = decode_png(&text, &small).unwrap_err();
        assert!(e.contains("5×3") && e.contains("[1, 4]"), "{e}");
        // Broken text is an error every time, never cached.
        for _ in 0..2 {
            assert!(
                decode_png("aGVsbG8=", &limits)
                    .unwrap_err()
                    .contains("not a PNG")
            );
        }
        // The cache stays bounded: after more images than it keeps, the first is decoded again.
        let before = DECODES.load(Ordering::Relaxed);
        for salt in 0..(CACHE_IMAGES as u8 + 2) {
            decode_png(&png_text(2, 2, salt), &limits).unwrap();
        }
        assert!(DECODES.load(Ordering::Relaxed) - before >= CACHE_IMAGES + 2);
        assert!(cache().lock().unwrap().len() <= CACHE_IMAGES);
        let c = decode_png(&text, &limits).unwrap();
        assert_eq!(*c, *a);
    }
}
