//! Premultiplied → straight alpha, for `ImageData`.

use tiny_skia::{Pixmap, PremultipliedColorU8};

/// The pixmap's RGBA bytes with alpha *divided out*, ready for
/// `new ImageData(new Uint8ClampedArray(bytes), width, height)`.
///
/// tiny-skia stores premultiplied RGBA (a half-transparent white is
/// `(128, 128, 128, 128)`); a canvas `ImageData` holds straight RGBA (the same
/// pixel is `(255, 255, 255, 128)`). Each channel becomes
/// `round(255 · c / a)` and a fully transparent pixel becomes `(0, 0, 0, 0)`;
/// opaque pixels are copied unchanged, so an opaque figure round-trips
/// exactly.
///
/// ```
/// use springs_widgets::to_straight_rgba;
/// use tiny_skia::{Color, Pixmap};
/// let mut p = Pixmap::new(1, 1).unwrap();
/// p.fill(Color::from_rgba8(255, 255, 255, 128));
/// assert_eq!(p.data(), &[128, 128, 128, 128]);
/// assert_eq!(to_straight_rgba(&p), vec![255, 255, 255, 128]);
/// ```
pub fn to_straight_rgba(pixmap: &Pixmap) -> Vec<u8> {
    let mut out = pixmap.data().to_vec();
    demultiply_in_place(&mut out);
    out
}

/// [`to_straight_rgba`] without the copy: the pixmap's own buffer, with
/// alpha divided out in place. A figure's frame is several megabytes, and
/// in wasm a second buffer is fresh memory the first frame has to fault in.
///
/// ```
/// use springs_widgets::{into_straight_rgba, to_straight_rgba};
/// use tiny_skia::{Color, Pixmap};
/// let mut p = Pixmap::new(3, 1).unwrap();
/// p.fill(Color::from_rgba8(255, 255, 255, 128));
/// assert_eq!(into_straight_rgba(p.clone()), to_straight_rgba(&p));
/// ```
pub fn into_straight_rgba(pixmap: Pixmap) -> Vec<u8> {
    let mut data = pixmap.take();
    demultiply_in_place(&mut data);
    data
}

/// Premultiplied RGBA bytes → straight, in place. A figure is opaque almost
/// everywhere, and opaque pixels are already straight, so eight pixels are
/// tested at once by their alpha bytes and only a pixel with alpha below
/// 255 is divided. The 32-byte chunks have a length the compiler knows, so
/// the test reads them without bounds checks (the wasm is built at
/// opt-level "z", where every check stays in the loop): an opaque
/// 1916 × 914 frame, 7 MB, is one pass of loads and ANDs.
fn demultiply_in_place(bytes: &mut [u8]) {
    let mut chunks = bytes.chunks_exact_mut(32);
    for c in &mut chunks {
        let a = c[3] & c[7] & c[11] & c[15] & c[19] & c[23] & c[27] & c[31];
        if a != 255 {
            for px in c.chunks_exact_mut(4) {
                demultiply_pixel(px);
            }
        }
    }
    // A pixel count that is not a multiple of eight leaves up to seven.
    for px in chunks.into_remainder().chunks_exact_mut(4) {
        demultiply_pixel(px);
    }
}

/// One pixel (4 bytes), as tiny-skia demultiplies it; opaque ones stay.
fn demultiply_pixel(px: &mut [u8]) {
    if let [r, g, b, a] = px {
        if *a != 255 {
            // Pixmap bytes are valid premultiplied colour (each channel ≤ alpha).
            if let Some(c) = PremultipliedColorU8::from_rgba(*r, *g, *b, *a) {
                let c = c.demultiply();
                (*r, *g, *b) = (c.red(), c.green(), c.blue());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tiny_skia::Color;

    #[test]
    fn opaque_pixels_are_unchanged_and_clear_ones_are_zero() {
        let mut p = Pixmap::new(2, 1).unwrap();
        p.fill(Color::from_rgba8(12, 34, 56, 255));
        assert_eq!(to_straight_rgba(&p), p.data().to_vec());
        let clear = Pixmap::new(1, 1).unwrap();
        assert_eq!(to_straight_rgba(&clear), vec![0, 0, 0, 0]);
    }

    /// The per-pixel definition the fast path must match byte for byte.
    fn reference(pixmap: &Pixmap) -> Vec<u8> {
        let mut out = Vec::new();
        for px in pixmap.pixels() {
            let c = px.demultiply();
            out.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
        out
    }

    #[test]
    fn mixed_alpha_matches_the_per_pixel_definition() {
        // Pixel counts 1, 3, 15, 16 and 49 leave 1 to 3 pixels after the
        // groups of four; alphas vary so that opaque and translucent pixels
        // share a group in every combination.
        for (w, h) in [(1, 1), (3, 1), (5, 3), (8, 2), (7, 7)] {
            let mut p = Pixmap::new(w, h).unwrap();
            for (i, px) in p.data_mut().chunks_exact_mut(4).enumerate() {
                let a = match i % 5 {
                    0 | 3 => 255,
                    1 => 0,
                    2 => 128,
                    _ => (i * 37 % 256) as u8,
                };
                let c = (i * 53 % 256) as u8;
                px.copy_from_slice(&[c.min(a), (c / 2).min(a), (255 - c).min(a), a]);
            }
            assert_eq!(to_straight_rgba(&p), reference(&p), "{w}×{h}");
            assert_eq!(into_straight_rgba(p.clone()), reference(&p), "{w}×{h}");
        }
    }

    #[test]
    fn every_premultiplied_value_demultiplies_within_rounding() {
        for a in 1..=255u16 {
            for c in (0..=a).step_by(7) {
                let mut p = Pixmap::new(1, 1).unwrap();
                p.data_mut().copy_from_slice(&[c as u8, 0, 0, a as u8]);
                let s = to_straight_rgba(&p);
                let back = (f64::from(s[0]) * f64::from(a) / 255.0).round() as u16;
                assert!(back.abs_diff(c) <= 1, "a = {a}, c = {c}: {s:?}");
            }
        }
    }
}
