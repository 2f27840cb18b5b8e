use super::last_error;
use crate::status::RipeStatus;
use crate::{ripe_astc_encode_rgba8, ripe_astc_encoded_len};

fn gradient(w: u32, h: u32) -> Vec<u8> {
    let mut px = Vec::new();
    for y in 0..h {
        for x in 0..w {
            px.extend_from_slice(&[(x * 7) as u8, (y * 5) as u8, 128, (255 - x) as u8]);
        }
    }
    px
}

#[test]
fn astc_encodes_what_the_library_decodes() {
    let (w, h) = (20u32, 14u32);
    let px = gradient(w, h);
    let n = ripe_astc_encoded_len(w, h, 6, 6);
    assert_eq!(n, 4 * 3 * 16);
    let mut out = vec![0u8; n];
    // SAFETY: both buffers have the lengths passed.
    let st =
        unsafe { ripe_astc_encode_rgba8(px.as_ptr(), px.len(), w, h, 6, 6, out.as_mut_ptr(), n) };
    assert_eq!(st, RipeStatus::Ok, "{}", last_error());
    assert_eq!(
        out,
        ripe::export::astc::encode_rgba8(&px, w, h, (6, 6)).unwrap()
    );
    let back = ripe::export::astc::decode_rgba8(&out, w, h, (6, 6)).unwrap();
    let worst = px
        .iter()
        .zip(&back)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap();
    // A steep two-axis gradient with alpha is hard for one partition at 6×6: close on average.
    let mean = px
        .iter()
        .zip(&back)
        .map(|(a, b)| f64::from(a.abs_diff(*b)))
        .sum::<f64>()
        / px.len() as f64;
    assert!(
        worst <= 24 && mean <= 3.0,
        "channel error largest {worst}, mean {mean:.2}"
    );
}

#[test]
fn astc_bad_input_is_named_and_nothing_is_written() {
    let (w, h) = (8u32, 8u32);
    let px = gradient(w, h);
    let n = ripe_astc_encoded_len(w, h, 6, 6);
    let mut out = vec![0xAAu8; n];
    assert_eq!(ripe_astc_encoded_len(w, h, 7, 7), 0);
    assert_eq!(ripe_astc_encoded_len(0, h, 6, 6), 0);
    assert_eq!(ripe_astc_encoded_len(16385, h, 6, 6), 0);
    type Call<'a> = Box<dyn Fn(&mut [u8]) -> RipeStatus + 'a>;
    let cases: [(RipeStatus, &str, Call); 6] = [
        (
            RipeStatus::NullPointer,
            "pixels",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: NULL input is what is tested; `o` holds its length.
                ripe_astc_encode_rgba8(
                    std::ptr::null(),
                    px.len(),
                    w,
                    h,
                    6,
                    6,
                    o.as_mut_ptr(),
                    o.len(),
                )
            }),
        ),
        (
            RipeStatus::NullPointer,
            "out",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: NULL output is what is tested.
                ripe_astc_encode_rgba8(
                    px.as_ptr(),
                    px.len(),
                    w,
                    h,
                    6,
                    6,
                    std::ptr::null_mut(),
                    o.len(),
                )
            }),
        ),
        (
            RipeStatus::InvalidArgument,
            "footprint",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: valid buffers; the footprint is wrong.
                ripe_astc_encode_rgba8(px.as_ptr(), px.len(), w, h, 7, 7, o.as_mut_ptr(), o.len())
            }),
        ),
        (
            RipeStatus::InvalidArgument,
            "pixels",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: a shorter length than the buffer holds is safe to read.
                ripe_astc_encode_rgba8(
                    px.as_ptr(),
                    px.len() - 4,
                    w,
                    h,
                    6,
                    6,
                    o.as_mut_ptr(),
                    o.len(),
                )
            }),
        ),
        (
            RipeStatus::InvalidArgument,
            "width/height",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: the length passed is the buffer's; the sizes are wrong.
                ripe_astc_encode_rgba8(px.as_ptr(), 0, 0, 0, 6, 6, o.as_mut_ptr(), o.len())
            }),
        ),
        (
            RipeStatus::BufferTooSmall,
            "out",
            Box::new(|o: &mut [u8]| unsafe {
                // SAFETY: a shorter length than the buffer holds is safe to write.
                ripe_astc_encode_rgba8(
                    px.as_ptr(),
                    px.len(),
                    w,
                    h,
                    6,
                    6,
                    o.as_mut_ptr(),
                    o.len() - 1,
                )
            }),
        ),
    ];
    for (want, names, call) in &cases {
        let st = call(&mut out);
        assert_eq!(st, *want, "{names}: {}", last_error());
        assert!(last_error().contains(names), "{names}: {}", last_error());
        assert!(
            out.iter().all(|&b| b == 0xAA),
            "{names}: bytes written on failure"
        );
    }
}
