//! WCAG 2 contrast: relative luminance `L` of an sRGB colour (linearized
//! channels, Rec. 709 weights) and the ratio `(L₁ + 0.05)/(L₂ + 0.05)`,
//! lighter over darker — 4.5:1 for body text, 3:1 for lines and glyphs.
//!
//! ```
//! use springs_widgets::canvas::{contrast_ratio, okabe_ito};
//! let white = tiny_skia::ColorU8::from_rgba(255, 255, 255, 255);
//! assert_eq!(contrast_ratio(okabe_ito::BLACK, white), 21.0);
//! ```

use tiny_skia::ColorU8;

/// Relative luminance in `[0, 1]` (alpha ignored).
pub fn relative_luminance(c: ColorU8) -> f64 {
    let lin = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.red()) + 0.7152 * lin(c.green()) + 0.0722 * lin(c.blue())
}

/// The contrast ratio of two colours, in `[1, 21]`, whichever is lighter.
pub fn contrast_ratio(a: ColorU8, b: ColorU8) -> f64 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}
