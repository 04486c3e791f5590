//! How every figure writes names and numbers, so one number prints one way
//! on the canvas, in the tiles and hovers, and in the CLI: the chapter's
//! `x₇` and `m₃`, exponents `10⁻⁶`, scientific notation `1.23×10⁻⁶`, counts
//! grouped by thin spaces (`10 440`), flops in k/M/G, durations in
//! µs/ms/s, weights and σ multiples. Minus signs are the typographic `−`.
//!
//! ```
//! use springs_solver::Key;
//! use springs_widgets::format::{count, flops, key_name, percent, scientific, weight};
//! assert_eq!(key_name(Key::Pose(17)), "x₁₇");
//! assert_eq!(count(10440), "10\u{2009}440");
//! assert_eq!(flops(739_820), "740\u{2009}k");
//! assert_eq!(percent(0.615), "61.5\u{2009}%");
//! assert_eq!(scientific(1.0 / (901.0 * 901.0), 3), "1.23×10⁻⁶");
//! assert_eq!(weight(0.052), "0.052");
//! assert_eq!(weight(2e-5), "2×10⁻⁵"); // the false closure's weight, everywhere
//! ```

use springs_solver::Key;

const THIN: char = '\u{2009}';

/// `n` in subscript digits: 12 → `₁₂`.
pub fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .filter_map(|c| c.to_digit(10))
        .filter_map(|d| char::from_u32(0x2080 + d))
        .collect()
}

/// `n` in superscript digits, for exponents: −12 → `⁻¹²`.
pub fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        if let Some(d) = c.to_digit(10) {
            s.push(DIGITS[d as usize]);
        }
    }
    s
}

/// The decade `10ᵏ` as an axis labels it: `10⁻³`, `10⁴`.
pub fn decade(k: i32) -> String {
    format!("10{}", superscript(k))
}

/// The chapter's name of a variable: `x₇`, `m₃`, `y₂`.
pub fn key_name(key: Key) -> String {
    format!("{}{}", key_letter(key), subscript(key.index()))
}

/// [`key_name`] in the figures' text markup, the letter in italics:
/// `$x$₁₂`.
pub fn key_markup(key: Key) -> String {
    format!("${}${}", key_letter(key), subscript(key.index()))
}

fn key_letter(key: Key) -> char {
    match key {
        Key::Pose(_) => 'x',
        Key::Landmark(_) => 'm',
        Key::Scalar(_) => 'y',
    }
}

/// An integer with its thousands grouped by thin spaces.
pub fn count(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(THIN);
        }
        out.push(c);
    }
    out
}

/// A flop count in three significant figures: `707`, `39.1 k`, `740 k`,
/// `68.7 G`.
pub fn flops(n: u64) -> String {
    let v = n as f64;
    let (scaled, unit) = if v < 1e3 {
        return count(n);
    } else if v < 1e6 {
        (v / 1e3, "k")
    } else if v < 1e9 {
        (v / 1e6, "M")
    } else if v < 1e12 {
        (v / 1e9, "G")
    } else {
        (v / 1e12, "T")
    };
    format!("{}{THIN}{unit}", three_figures(scaled))
}

/// A fraction as a percentage with one decimal: `0.615` → `61.5 %`.
pub fn percent(fraction: f64) -> String {
    if fraction.is_finite() {
        format!("{:.1}{THIN}%", 100.0 * fraction)
    } else {
        "–".to_string()
    }
}

/// A duration in milliseconds with three significant figures.
pub fn millis(ms: f64) -> String {
    if !(ms.is_finite() && ms >= 0.0) {
        return "–".to_string();
    }
    if ms >= 1000.0 {
        format!("{}{THIN}s", three_figures(ms / 1000.0))
    } else if ms >= 1.0 {
        format!("{}{THIN}ms", three_figures(ms))
    } else {
        format!(
            "{}{THIN}µs",
            three_figures(ms * 1000.0).trim_end_matches(".0")
        )
    }
}

/// `v` (≥ 1, < 1000) to three significant figures.
fn three_figures(v: f64) -> String {
    if v >= 99.95 {
        format!("{v:.0}")
    } else if v >= 9.995 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// The mantissa (to `figures` significant figures, trailing zeros
/// dropped, unsigned) and the exponent of a finite nonzero `v`. std's
/// exponent formatting is exact for every double, subnormals included
/// (dividing by 10ᵏ overflows to ∞ below 1e−308), and rounds 9.999e5 up to
/// 1.00e6 by itself.
fn mantissa_exponent(v: f64, figures: usize) -> (String, i32) {
    let decimals = figures.max(1) - 1;
    let text = format!("{:.decimals$e}", v.abs());
    let (m, k) = text.split_once('e').unwrap_or((text.as_str(), "0"));
    let m = if m.contains('.') {
        m.trim_end_matches('0').trim_end_matches('.')
    } else {
        m
    };
    (m.to_string(), k.parse().unwrap_or(0))
}

fn sign(v: f64) -> &'static str {
    if v < 0.0 {
        "−"
    } else {
        ""
    }
}

/// `v` in scientific notation to `figures` significant figures, trailing
/// zeros dropped: `1.23×10⁻⁶`, `2×10⁻⁵`, `−2.5×10⁻⁷`; `0`, `∞`, `—` (NaN).
pub fn scientific(v: f64, figures: usize) -> String {
    if let Some(s) = special(v) {
        return s;
    }
    let (m, k) = mantissa_exponent(v, figures);
    format!("{}{m}×{}", sign(v), decade(k))
}

/// [`scientific`] set in running text, thin spaces around the `×`:
/// `4.4 × 10⁻¹⁶` (w15.3's agreement sentence and its readout).
pub fn scientific_in_text(v: f64, figures: usize) -> String {
    if let Some(s) = special(v) {
        return s;
    }
    let (m, k) = mantissa_exponent(v, figures);
    format!("{}{m}{THIN}×{THIN}{}", sign(v), decade(k))
}

fn special(v: f64) -> Option<String> {
    if v.is_nan() {
        Some("—".into())
    } else if v.is_infinite() {
        Some(if v > 0.0 {
            "∞".into()
        } else {
            "−∞".into()
        })
    } else if v == 0.0 {
        Some("0".into())
    } else {
        None
    }
}

/// A readout number: three significant figures, no exponent from 10⁻³ to
/// 10⁵, [`scientific`] beyond: `0.0333`, `29.5`, `450`, `1.23×10⁻⁶`.
pub fn value(v: f64) -> String {
    if let Some(s) = special(v) {
        return s;
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let decimals = (2 - libm::floor(libm::log10(a)) as i32).clamp(0, 5) as usize;
        let s = format!("{a:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        return format!("{}{s}", sign(v));
    }
    scientific(v, 3)
}

/// A kernel weight `w = ρ′(e)/e` in [0, 1]: three decimals, or two
/// significant figures in [`scientific`] notation below 0.01:
/// `0.052`, `9×10⁻⁴`, `2×10⁻⁵`, `0`.
pub fn weight(w: f64) -> String {
    if w >= 0.01 || !w.is_finite() {
        format!("{w:.3}")
    } else if w <= 0.0 {
        "0".to_string()
    } else {
        scientific(w, 2)
    }
}

/// A whitened residual in σ: `e = 35σ`, `e = 6.6σ`, `e = 0.31σ`.
pub fn sigma(e: f64) -> String {
    format!("e = {}σ", sigma_number(e))
}

/// The number of [`sigma`], unsigned: two significant figures below 10,
/// whole σ above; `∞` for nonsense.
pub fn sigma_number(e: f64) -> String {
    if !e.is_finite() {
        return "∞".to_string();
    }
    let a = e.abs();
    if a >= 9.95 {
        format!("{a:.0}")
    } else if a >= 0.995 {
        format!("{a:.1}")
    } else {
        format!("{a:.2}")
    }
}

/// A fitted exponent p of nnz(L) ∝ nᵖ: two decimals (w15.3's legend,
/// hover and table).
pub fn exponent(p: f64) -> String {
    format!("{p:.2}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_like_the_chapter() {
        assert_eq!(count(0), "0");
        assert_eq!(count(999), "999");
        assert_eq!(count(1917), "1\u{2009}917");
        assert_eq!(count(1_000_000), "1\u{2009}000\u{2009}000");
        assert_eq!(flops(707), "707");
        assert_eq!(flops(39_104), "39.1\u{2009}k");
        assert_eq!(flops(68_707_508_895), "68.7\u{2009}G");
        assert_eq!(superscript(-15), "⁻¹⁵");
        assert_eq!(superscript(3), "³");
        assert_eq!(subscript(12), "₁₂");
        assert_eq!(decade(-3), "10⁻³");
        assert_eq!(millis(0.25), "250\u{2009}µs");
        assert_eq!(millis(12.345), "12.3\u{2009}ms");
        assert_eq!(millis(f64::NAN), "–");
        assert_eq!(key_name(Key::Landmark(3)), "m₃");
        assert_eq!(key_markup(Key::Pose(12)), "$x$₁₂");
    }

    #[test]
    fn scientific_notation_is_one_spelling() {
        assert_eq!(scientific(2.2e-15, 2), "2.2×10⁻¹⁵");
        assert_eq!(scientific_in_text(2.2e-15, 2), "2.2\u{2009}×\u{2009}10⁻¹⁵");
        assert_eq!(scientific(2.0e-5, 2), "2×10⁻⁵");
        assert_eq!(scientific(9.96e-4, 2), "1×10⁻³", "rounding carries");
        assert_eq!(scientific(5e-324, 3), "4.94×10⁻³²⁴");
        assert_eq!(scientific(-2.5e-7, 3), "−2.5×10⁻⁷");
        assert_eq!(scientific(f64::MAX, 2), "1.8×10³⁰⁸");
        assert_eq!(scientific(0.0, 2), "0");
    }

    #[test]
    fn values_weights_and_sigmas() {
        assert_eq!(value(1.0 / 30.0), "0.0333");
        assert_eq!(value(1.0 / 901.0), "0.00111");
        assert_eq!(value(1.0 / (901.0 * 901.0)), "1.23×10⁻⁶");
        assert_eq!(value(9.999e5), "1×10⁶");
        assert_eq!(value(9.999e-4), "1×10⁻³");
        assert_eq!(value(450.0), "450");
        assert_eq!(value(-29.5), "−29.5");
        assert_eq!(value(f64::NAN), "—");
        assert_eq!(weight(1.0), "1.000");
        assert_eq!(weight(0.052), "0.052");
        assert_eq!(weight(0.0009), "9×10⁻⁴");
        assert_eq!(weight(0.00002), "2×10⁻⁵");
        assert_eq!(weight(0.0), "0");
        assert_eq!(sigma(35.2), "e = 35σ");
        assert_eq!(sigma(6.6), "e = 6.6σ");
        assert_eq!(sigma(0.31), "e = 0.31σ");
        assert_eq!(sigma(f64::NAN), "e = ∞σ");
    }
}
