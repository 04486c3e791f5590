//! The two palettes, side by side, role for role. The light one is the
//! Okabe–Ito set on white; the dark one keeps the same hues on a near-black
//! ground (blue lifted to read there), turns the neutrals over, and runs the
//! spring ramp from a dim blue-grey up to a bright coral, so tension still
//! means "stands out more".

use tiny_skia::ColorU8;

use super::{okabe_ito, Hues, Palette};

const fn rgb(r: u8, g: u8, b: u8) -> ColorU8 {
    ColorU8::from_rgba(r, g, b, 0xFF)
}

const WHITE: ColorU8 = rgb(0xFF, 0xFF, 0xFF);

/// Yellow on white is 1.2:1; this olive of the same hue family is 5:1.
const OLIVE: ColorU8 = rgb(0x7D, 0x70, 0x00);

/// The light palette: the page's default.
pub const LIGHT: Palette = Palette {
    background: WHITE,
    wall: rgb(0xE4, 0xE1, 0xDA),
    truth: rgb(0xC4, 0xC4, 0xC4),
    dead_reckoning: okabe_ito::REDDISH_PURPLE,
    estimate: okabe_ito::BLUE,
    landmark: okabe_ito::BLUISH_GREEN,
    landmark_truth: rgb(0x9A, 0x9A, 0x9A),
    spring_calm: rgb(0x7F, 0x9D, 0xB8),
    spring_tense: rgb(0xC0, 0x84, 0x28),
    spring_strained: okabe_ito::VERMILLION,
    spring_bad: rgb(0x9C, 0x2A, 0x00),
    false_closure: okabe_ito::VERMILLION,
    fill_in: okabe_ito::ORANGE,
    nonzero: rgb(0x33, 0x33, 0x33),
    text: rgb(0x22, 0x22, 0x22),
    text_muted: rgb(0x6B, 0x6B, 0x6B),
    rule: rgb(0xB4, 0xB4, 0xB4),
    wash: rgb(0xF3, 0xF3, 0xF1),
    halo: WHITE,
    shade: okabe_ito::BLACK,
    hue: Hues {
        blue: okabe_ito::BLUE,
        orange: okabe_ito::ORANGE,
        bluish_green: okabe_ito::BLUISH_GREEN,
        vermillion: okabe_ito::VERMILLION,
        reddish_purple: okabe_ito::REDDISH_PURPLE,
        yellow: OLIVE,
    },
    reference: rgb(0x55, 0x55, 0x55),
    surrogate: OLIVE,
    sample: rgb(0x44, 0x44, 0x44),
    cursor: rgb(0x22, 0x22, 0x22),
    empty_tint: rgb(0xF1, 0xF4, 0xF2),
    empty_hatch: rgb(0xC9, 0xD6, 0xCF),
    pending_tint: rgb(0xF6, 0xF5, 0xF1),
};

const GROUND: ColorU8 = rgb(0x17, 0x19, 0x1C);
/// Okabe–Ito blue lifted to 5.8:1 on the dark ground (the published one is 3.4:1).
const LIFTED_BLUE: ColorU8 = rgb(0x3D, 0x9B, 0xE0);

/// The dark palette: `prefers-color-scheme: dark` or `theme="dark"`.
pub const DARK: Palette = Palette {
    background: GROUND,
    wall: rgb(0x2C, 0x2F, 0x33),
    truth: rgb(0x5A, 0x5E, 0x63),
    dead_reckoning: okabe_ito::REDDISH_PURPLE,
    estimate: LIFTED_BLUE,
    landmark: okabe_ito::BLUISH_GREEN,
    landmark_truth: rgb(0x7C, 0x80, 0x86),
    spring_calm: rgb(0x56, 0x68, 0x7A),
    spring_tense: rgb(0xB0, 0x7C, 0x2A),
    spring_strained: rgb(0xEE, 0x77, 0x33),
    spring_bad: rgb(0xFF, 0xA0, 0x7A),
    false_closure: okabe_ito::VERMILLION,
    fill_in: okabe_ito::ORANGE,
    nonzero: rgb(0xD0, 0xD0, 0xD0),
    text: rgb(0xE8, 0xE6, 0xE1),
    text_muted: rgb(0xA9, 0xA9, 0xA6),
    rule: rgb(0x5C, 0x60, 0x66),
    wash: rgb(0x22, 0x25, 0x2A),
    halo: GROUND,
    shade: WHITE,
    hue: Hues {
        blue: LIFTED_BLUE,
        orange: okabe_ito::ORANGE,
        bluish_green: okabe_ito::BLUISH_GREEN,
        vermillion: okabe_ito::VERMILLION,
        reddish_purple: okabe_ito::REDDISH_PURPLE,
        yellow: okabe_ito::YELLOW,
    },
    reference: rgb(0xA0, 0xA0, 0xA0),
    surrogate: okabe_ito::YELLOW,
    sample: rgb(0xB8, 0xB8, 0xB8),
    cursor: rgb(0xEE, 0xEE, 0xEE),
    empty_tint: rgb(0x1D, 0x25, 0x21),
    empty_hatch: rgb(0x3A, 0x4A, 0x42),
    pending_tint: rgb(0x21, 0x21, 0x1E),
};
