//! Texture compression at the boundary: ASTC LDR blocks for devices that sample ASTC (the
//! encoder is `ripe::export::astc`; Khronos Data Format Specification 1.3, chapter 23), so a
//! headset's baked base textures are compressed at run time as BC is on desktop.

use crate::args;
use crate::boundary::{guard, guard_value};
use crate::status::{Failure, RipeStatus};

/// Bytes the ASTC blocks of a `width` × `height` image take with a `block_width` ×
/// `block_height` footprint (16 bytes a block, partial blocks at the right and bottom edges
/// included), or 0 when the footprint is not one `ripe_astc_encode_rgba8` writes (4×4, 5×5,
/// 6×6, 8×8) or a side is 0 or above 16384.
///
/// Thread safety: any number of threads at once.
#[unsafe(no_mangle)]
pub extern "C" fn ripe_astc_encoded_len(
    width: u32,
    height: u32,
    block_width: u32,
    block_height: u32,
) -> usize {
    guard_value(0, || {
        let fp = (block_width, block_height);
        let n = (width as usize)
            .saturating_mul(height as usize)
            .saturating_mul(4);
        if ripe::export::astc::check_args(n, width, height, fp).is_err() {
            return 0;
        }
        ripe::export::astc::encoded_len(width, height, fp)
    })
}

/// Encodes an RGBA8 image (`width * height * 4` bytes, rows from the first, as a texture level
/// is stored) as ASTC LDR blocks of `block_width` × `block_height` texels into `out`
/// (`ripe_astc_encoded_len` bytes): void-extent blocks where a block is one colour, otherwise
/// one partition with direct RGB or RGBA endpoints and a weight grid chosen per block by the
/// decoded error. Deterministic: the same pixels give the same bytes on every platform. About
/// 80 ms of one core for 512² at 6×6 on a 2-core x86-64 development machine.
///
/// Statuses: `OK`; `NULL_POINTER` (`pixels` or `out`); `INVALID_ARGUMENT` (a footprint other than
/// 4×4, 5×5, 6×6, 8×8; a side of 0 or above 16384; `pixels_len` other than `width * height * 4`);
/// `BUFFER_TOO_SMALL` (`out_len` under `ripe_astc_encoded_len`). Nothing is written on failure.
///
/// Thread safety: any number of threads at once.
///
/// # Safety
/// `pixels` must be NULL or point to `pixels_len` readable bytes; `out` must be NULL or point to
/// `out_len` writable bytes, not overlapping `pixels`.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ripe_astc_encode_rgba8(
    pixels: *const u8,
    pixels_len: usize,
    width: u32,
    height: u32,
    block_width: u32,
    block_height: u32,
    out: *mut u8,
    out_len: usize,
) -> RipeStatus {
    guard(|| {
        if pixels.is_null() {
            return Err(Failure::null("pixels"));
        }
        // SAFETY: `pixels` points to `pixels_len` readable bytes per the caller's contract.
        let src = unsafe { args::in_slice(pixels, pixels_len, "pixels")? };
        ripe::export::astc::check_args(src.len(), width, height, (block_width, block_height))?;
        let encoder = ripe::export::astc::Encoder::shared((block_width, block_height))?;
        let needed = ripe::export::astc::encoded_len(width, height, (block_width, block_height));
        let dst = args::out_array(out, out_len, needed, "out")?;
        let blocks = encoder.encode_image(src, width, height)?;
        // SAFETY: `dst` holds at least `needed == blocks.len()` bytes (checked by `out_array`)
        // and is writable per the caller's contract.
        unsafe { args::copy_out(&blocks, dst) };
        Ok(())
    })
}
