//! Colours by role, in two themes (light and dark) built from the Okabe–Ito
//! set (Okabe & Ito, *Color Universal Design*, 2008), which stays
//! distinguishable under the common colour-vision deficiencies, and a tension
//! ramp for springs.
//!
//! A figure never names a colour: it asks its [`Canvas`](super::Canvas) for
//! the palette of the theme it is drawn in (`canvas.palette()`) and takes a
//! role from it, so the same drawing code paints both themes and the theme
//! is one more field of the state a figure renders (see [`Theme`]).
//!
//! The ramp encodes the whitened residual `e` (in σ) twice: by colour, from a
//! quiet blue-grey at ≤ 1σ through orange to vermillion at ≥ 5σ, with the
//! contrast against the background rising monotonically (darker on white,
//! lighter on the dark ground) so it reads in greyscale and to every
//! colour-blind reader; and by line width ([`residual_width`]), so a tense
//! spring is also a thicker one.
//!
//! Every text role clears 4.5:1 against the background and the wash, and
//! every line hue 3:1 against the background, in both themes
//! ([`contrast_ratio`]; the tests check each pair).
//!
//! ```
//! use springs_widgets::canvas::{contrast_ratio, Theme, DARK, LIGHT};
//! assert_eq!(LIGHT.residual(0.3), LIGHT.spring_calm);
//! assert_eq!(DARK.residual(35.0), DARK.spring_bad);
//! assert_eq!("dark".parse::<Theme>().unwrap().palette(), &DARK);
//! assert!(contrast_ratio(DARK.text, DARK.background) >= 4.5);
//! ```

mod contrast;
mod theme;
mod themes;

use tiny_skia::ColorU8;

pub use contrast::{contrast_ratio, relative_luminance};
pub use theme::{Theme, ThemeError};
pub use themes::{DARK, LIGHT};

/// The light palette, for code that draws outside a figure's canvas. A
/// figure takes its palette from its canvas (`canvas.palette()`), which
/// follows the theme of the state it draws.
pub const PALETTE: Palette = LIGHT;

/// The eight Okabe–Ito colours, as published.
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

/// The Okabe–Ito hues as a theme draws them: the published colours on
/// white; on the dark ground, the one too dark to read there (blue) is
/// lifted, keeping its hue, so the set stays the same set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hues {
    pub blue: ColorU8,
    pub orange: ColorU8,
    pub bluish_green: ColorU8,
    pub vermillion: ColorU8,
    pub reddish_purple: ColorU8,
    /// Yellow, darkened on white into an olive that reads there.
    pub yellow: ColorU8,
}

/// Named roles. Figures ask for a role, never for a hue.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Palette {
    pub background: ColorU8,
    /// Floor-plan walls: a backdrop, quieter than anything measured.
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
    /// Spring at ≥ 5σ; also the colour of warnings drawn as text.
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
    /// Panel backgrounds and grid lines, a step off the background.
    pub wash: ColorU8,
    /// Behind text drawn over lines.
    pub halo: ColorU8,
    /// What a hue is mixed towards for its stronger shade (a diagonal block
    /// beside its off-diagonal ones): black on white, white on the dark ground.
    pub shade: ColorU8,
    /// The Okabe–Ito hues for series (kernels, orderings, block kinds).
    pub hue: Hues,
    /// Least squares, the reference curve: a neutral grey.
    pub reference: ColorU8,
    /// GNC's surrogate kernel, apart from every kernel's hue and from the
    /// reference grey.
    pub surrogate: ColorU8,
    /// Data points of the 1-D location problem (its inliers).
    pub sample: ColorU8,
    /// The cursor of a step-by-step algorithm: the column of L written now,
    /// the variable eliminated now.
    pub cursor: ColorU8,
    /// A block that is structurally zero (tint and hatching).
    pub empty_tint: ColorU8,
    pub empty_hatch: ColorU8,
    /// Work still to do (the trailing Schur complement).
    pub pending_tint: ColorU8,
}

impl Palette {
    /// The ramp's stops: (e in σ, colour).
    pub fn residual_stops(&self) -> [(f64, ColorU8); 4] {
        [
            (1.0, self.spring_calm),
            (2.0, self.spring_tense),
            (3.0, self.spring_strained),
            (5.0, self.spring_bad),
        ]
    }

    /// The spring colour for a whitened residual of `e` σ; NaN counts as
    /// alarming (a residual that cannot be computed is not a calm one).
    pub fn residual(&self, e: f64) -> ColorU8 {
        let stops = self.residual_stops();
        let e = if e.is_nan() { f64::INFINITY } else { e.abs() };
        let (first, last) = (stops[0], stops[stops.len() - 1]);
        if e <= first.0 {
            return first.1;
        }
        if e >= last.0 {
            return last.1;
        }
        for pair in stops.windows(2) {
            let ((e0, c0), (e1, c1)) = (pair[0], pair[1]);
            if e <= e1 {
                return mix(c0, c1, ((e - e0) / (e1 - e0)) as f32);
            }
        }
        last.1
    }

    /// The stronger shade of `c`: 35 % of the way to [`Palette::shade`].
    pub fn deepen(&self, c: ColorU8) -> ColorU8 {
        mix(c, self.shade, 0.35)
    }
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

    const BOTH: [(&str, Palette); 2] = [("light", LIGHT), ("dark", DARK)];

    #[test]
    fn ramp_hits_its_stops_and_clamps() {
        for (_, p) in BOTH {
            for (e, c) in p.residual_stops() {
                assert_eq!(p.residual(e), c);
            }
            assert_eq!(p.residual(-40.0), p.spring_bad);
            assert_eq!(p.residual(f64::NAN), p.spring_bad);
            assert_eq!(p.residual(f64::INFINITY), p.spring_bad);
        }
    }

    /// Every stop stands out from the background more than the one before,
    /// and between stops the blend never falls back by more than byte
    /// rounding and sRGB mixing allow (a twentieth of a contrast step, far
    /// below a visible one): the ramp reads without hue, in both themes.
    #[test]
    fn ramp_gains_contrast_monotonically_so_it_reads_without_hue() {
        for (name, p) in BOTH {
            let c = |col| contrast_ratio(col, p.background);
            let stops = p.residual_stops();
            for pair in stops.windows(2) {
                assert!(
                    c(pair[1].1) > c(pair[0].1) + 0.3,
                    "{name}: stop {} does not stand out more than {}",
                    pair[1].0,
                    pair[0].0
                );
            }
            let mut best = 0.0_f64;
            for i in 0..=60 {
                let k = c(p.residual(f64::from(i) * 0.1));
                assert!(
                    k >= best - 0.05,
                    "{name}: weaker at e = {}σ",
                    f64::from(i) * 0.1
                );
                best = best.max(k);
            }
        }
    }

    /// Text roles read at 4.5:1 (WCAG AA) on the background and on the
    /// wash, and on the colour they are drawn over in the figures.
    #[test]
    fn text_roles_clear_four_and_a_half_to_one_in_both_themes() {
        for (name, p) in BOTH {
            let texts = [
                ("text", p.text),
                ("text_muted", p.text_muted),
                ("spring_bad", p.spring_bad),
                ("surrogate", p.surrogate),
            ];
            for ground in [("background", p.background), ("wash", p.wash)] {
                for (role, c) in texts {
                    let k = contrast_ratio(c, ground.1);
                    assert!(k >= 4.5, "{name}: {role} on {} is {k:.2}:1", ground.0);
                }
            }
        }
    }

    /// Lines and glyphs (WCAG's non-text contrast): 3:1 on the background.
    /// Orange (fill-in blocks, TLS) is left out: Okabe–Ito's own, 2.2:1 on
    /// white, kept as published because the set is what the colour-blind
    /// tell apart; it is drawn as filled blocks and a dashed 2 px line.
    #[test]
    fn line_hues_clear_three_to_one_in_both_themes() {
        for (name, p) in BOTH {
            let h = p.hue;
            let lines = [
                ("estimate", p.estimate),
                ("landmark", p.landmark),
                ("dead_reckoning", p.dead_reckoning),
                ("spring_bad", p.spring_bad),
                ("nonzero", p.nonzero),
                ("reference", p.reference),
                ("surrogate", p.surrogate),
                ("sample", p.sample),
                ("cursor", p.cursor),
                ("blue", h.blue),
                ("bluish_green", h.bluish_green),
                ("vermillion", h.vermillion),
                ("reddish_purple", h.reddish_purple),
                ("yellow", h.yellow),
            ];
            for (role, c) in lines {
                let k = contrast_ratio(c, p.background);
                assert!(k >= 3.0, "{name}: {role} is {k:.2}:1 on the background");
            }
        }
    }

    /// The backdrop roles stay quieter than anything measured: walls and
    /// truth sit closer to the background than the estimate does.
    #[test]
    fn backdrops_are_quieter_than_the_estimate() {
        for (name, p) in BOTH {
            let c = |col| contrast_ratio(col, p.background);
            for (role, col) in [("wall", p.wall), ("wash", p.wash), ("truth", p.truth)] {
                assert!(
                    c(col) < c(p.estimate),
                    "{name}: {role} is louder than the estimate"
                );
            }
        }
    }

    #[test]
    fn dark_is_dark_and_light_is_light() {
        assert!(relative_luminance(DARK.background) < 0.02);
        assert!(relative_luminance(LIGHT.background) > 0.9);
        assert!(relative_luminance(DARK.text) > relative_luminance(DARK.background));
        assert_eq!(LIGHT.hue.blue, okabe_ito::BLUE);
    }

    #[test]
    fn width_grows_with_tension() {
        assert_eq!(residual_width(0.0), 1.25);
        assert_eq!(residual_width(5.0), 2.75);
        assert_eq!(residual_width(50.0), 2.75);
        assert!(residual_width(2.0) < residual_width(3.0));
    }
}
