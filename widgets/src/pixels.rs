//! Premultiplied → straight alpha, for `ImageData`.

use tiny_skia::Pixmap;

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
    let mut out = Vec::with_capacity(pixmap.data().len());
    for px in pixmap.pixels() {
        let c = px.demultiply();
        out.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    out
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
