//! Colours by role, from the Okabe–Ito set (Okabe & Ito, *Color Universal
//! Design*, 2008), which stays distinguishable under the common colour-vision
//! deficiencies, and a tension ramp for springs.
//!
//! The ramp encodes the whitened residual `e` (in σ) twice: by colour, from a
//! quiet blue-grey at ≤ 1σ through orange to a dark vermillion at ≥ 5σ, with
//! lightness falling monotonically so it reads in greyscale and to every
//! colour-blind reader; and by line width ([`residual_width`]), so a tense
//! spring is also a thicker one.
//!
//! ```
//! use springs_widgets::canvas::{residual_color, PALETTE};
//! assert_eq!(residual_color(0.3), PALETTE.spring_calm);
//! assert_eq!(residual_color(35.0), PALETTE.spring_bad);
//! ```

use tiny_skia::ColorU8;

/// The eight Okabe–Ito colours.
pub mod okabe_ito {
    use tiny_skia::ColorU8;
    pub const BLACK: ColorU8 = ColorU8::from_rgba(0x00, 0x00, 0x00, 0xFF);
    pub const ORANGE: ColorU8 = ColorU8::from_rgba(0xE6, 0x9F, 0x00, 0xFF);
    pub const SKY_BLUE: ColorU8 = ColorU8::from_rgba(0x56, 0xB4, 0xE9, 0xFF);
    pub const BLUISH_GREEN: ColorU8 = ColorU8::from_rgba(0x00, 0x9E, 0x73, 0xFF);
    pub const YELLOW: ColorU8 = ColorU8::from_rgba(0xF0, 0xE4, 0x42, 0xFF);
    pub const BLUE: ColorU8 = ColorU8::from_rgba(0x00, 0x72, 0xB2, 0xFF);
    pub const VERMILLION: ColorU8 = ColorU8::from_rgba(0xD5, 0x5E, 0x00, 0xFF);
    pub const REDDISH_PURPLE: ColorU8 = ColorU8::from_rgba(0xCC, 0x79, 0xA7, 0xFF);
}

/// Named roles. Figures ask for a role, never for a hue.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    pub background: ColorU8,
    /// Floor-plan walls: a backdrop, lighter than anything measured.
    pub wall: ColorU8,
    /// Ground truth: drawn faint, behind everything.
    pub truth: ColorU8,
    /// The odometry-only trajectory.
    pub dead_reckoning: ColorU8,
    /// The current estimate's poses.
    pub estimate: ColorU8,
    /// Estimated landmarks.
    pub landmark: ColorU8,
    /// True landmark positions (hollow, faint).
    pub landmark_truth: ColorU8,
    /// Spring at ≤ 1σ.
    pub spring_calm: ColorU8,
    /// Spring at 2σ.
    pub spring_tense: ColorU8,
    /// Spring at 3σ.
    pub spring_strained: ColorU8,
    /// Spring at ≥ 5σ.
    pub spring_bad: ColorU8,
    /// The halo behind a false loop closure.
    pub false_closure: ColorU8,
    /// Fill-in entries in sparsity pictures.
    pub fill_in: ColorU8,
    /// Structural nonzeros in sparsity pictures.
    pub nonzero: ColorU8,
    pub text: ColorU8,
    pub text_muted: ColorU8,
    /// Axes, ticks and frames.
    pub rule: ColorU8,
    /// Light panel backgrounds and grid lines.
    pub wash: ColorU8,
    /// Behind text drawn over lines.
    pub halo: ColorU8,
}

/// The Springs palette.
pub const PALETTE: Palette = Palette {
    background: ColorU8::from_rgba(0xFF, 0xFF, 0xFF, 0xFF),
    wall: ColorU8::from_rgba(0xE4, 0xE1, 0xDA, 0xFF),
    truth: ColorU8::from_rgba(0xC4, 0xC4, 0xC4, 0xFF),
    dead_reckoning: okabe_ito::REDDISH_PURPLE,
    estimate: okabe_ito::BLUE,
    landmark: okabe_ito::BLUISH_GREEN,
    landmark_truth: ColorU8::from_rgba(0x9A, 0x9A, 0x9A, 0xFF),
    spring_calm: ColorU8::from_rgba(0x7F, 0x9D, 0xB8, 0xFF),
    spring_tense: ColorU8::from_rgba(0xC0, 0x84, 0x28, 0xFF),
    spring_strained: okabe_ito::VERMILLION,
    spring_bad: ColorU8::from_rgba(0x9C, 0x2A, 0x00, 0xFF),
    false_closure: okabe_ito::VERMILLION,
    fill_in: okabe_ito::ORANGE,
    nonzero: ColorU8::from_rgba(0x33, 0x33, 0x33, 0xFF),
    text: ColorU8::from_rgba(0x22, 0x22, 0x22, 0xFF),
    text_muted: ColorU8::from_rgba(0x6B, 0x6B, 0x6B, 0xFF),
    rule: ColorU8::from_rgba(0xB4, 0xB4, 0xB4, 0xFF),
    wash: ColorU8::from_rgba(0xF3, 0xF3, 0xF1, 0xFF),
    halo: ColorU8::from_rgba(0xFF, 0xFF, 0xFF, 0xFF),
};

/// The ramp's stops: (e in σ, colour).
pub const RESIDUAL_STOPS: [(f64, ColorU8); 4] = [
    (1.0, PALETTE.spring_calm),
    (2.0, PALETTE.spring_tense),
    (3.0, PALETTE.spring_strained),
    (5.0, PALETTE.spring_bad),
];

/// The spring colour for a whitened residual of `e` σ; NaN counts as
/// alarming (a residual that cannot be computed is not a calm one).
pub fn residual_color(e: f64) -> ColorU8 {
    let e = if e.is_nan() { f64::INFINITY } else { e.abs() };
    let (first, last) = (RESIDUAL_STOPS[0], RESIDUAL_STOPS[RESIDUAL_STOPS.len() - 1]);
    if e <= first.0 {
        return first.1;
    }
    if e >= last.0 {
        return last.1;
    }
    for pair in RESIDUAL_STOPS.windows(2) {
        let ((e0, c0), (e1, c1)) = (pair[0], pair[1]);
        if e <= e1 {
            return mix(c0, c1, ((e - e0) / (e1 - e0)) as f32);
        }
    }
    last.1
}

/// Spring line width in CSS pixels for a residual of `e` σ: 1.25 px at ≤ 1σ
/// growing linearly to 2.75 px at ≥ 5σ.
pub fn residual_width(e: f64) -> f32 {
    let e = if e.is_nan() {
        5.0
    } else {
        e.abs().clamp(1.0, 5.0)
    };
    (1.25 + (e - 1.0) * 0.375) as f32
}

/// Linear blend of two colours in sRGB bytes, `t` clamped to `[0, 1]`.
pub fn mix(a: ColorU8, b: ColorU8, t: f32) -> ColorU8 {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let ch = |x: u8, y: u8| -> u8 {
        let v = f32::from(x) + (f32::from(y) - f32::from(x)) * t;
        v.round().clamp(0.0, 255.0) as u8
    };
    ColorU8::from_rgba(
        ch(a.red(), b.red()),
        ch(a.green(), b.green()),
        ch(a.blue(), b.blue()),
        ch(a.alpha(), b.alpha()),
    )
}

/// The colour with its alpha scaled by `opacity` (clamped to `[0, 1]`).
pub fn with_opacity(c: ColorU8, opacity: f32) -> ColorU8 {
    let o = if opacity.is_finite() {
        opacity.clamp(0.0, 1.0)
    } else {
        1.0
    };
    let a = (f32::from(c.alpha()) * o).round() as u8;
    ColorU8::from_rgba(c.red(), c.green(), c.blue(), a)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Relative luminance (sRGB → linear, Rec. 709 weights).
    fn luminance(c: ColorU8) -> f64 {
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

    #[test]
    fn ramp_hits_its_stops_and_clamps() {
        for (e, c) in RESIDUAL_STOPS {
            assert_eq!(residual_color(e), c);
        }
        assert_eq!(residual_color(-40.0), PALETTE.spring_bad);
        assert_eq!(residual_color(f64::NAN), PALETTE.spring_bad);
        assert_eq!(residual_color(f64::INFINITY), PALETTE.spring_bad);
    }

    /// Every stop is darker than the one before, and between stops the
    /// blend never lightens by more than byte rounding and sRGB mixing allow
    /// (0.005 in luminance, far below a visible step).
    #[test]
    fn ramp_darkens_monotonically_so_it_reads_without_hue() {
        for pair in RESIDUAL_STOPS.windows(2) {
            assert!(luminance(pair[1].1) < luminance(pair[0].1) - 0.02);
        }
        let mut darkest = f64::INFINITY;
        for i in 0..=60 {
            let l = luminance(residual_color(f64::from(i) * 0.1));
            assert!(
                l <= darkest + 0.005,
                "lighter at e = {}σ",
                f64::from(i) * 0.1
            );
            darkest = darkest.min(l);
        }
    }

    #[test]
    fn width_grows_with_tension() {
        assert_eq!(residual_width(0.0), 1.25);
        assert_eq!(residual_width(5.0), 2.75);
        assert_eq!(residual_width(50.0), 2.75);
        assert!(residual_width(2.0) < residual_width(3.0));
    }
}
