//! How the two figures write names and numbers: the chapter's `x₇`, `m₃`,
//! counts grouped by thin spaces (`10 440`), flops in k/M/G.
//!
//! ```
//! use springs_solver::Key;
//! use springs_widgets::sparsity::format::{count, flops, key_name, percent};
//! assert_eq!(key_name(Key::Pose(17)), "x₁₇");
//! assert_eq!(count(10440), "10\u{2009}440");
//! assert_eq!(flops(739_820), "740\u{2009}k");
//! assert_eq!(percent(0.615), "61.5\u{2009}%");
//! ```

use springs_solver::Key;

const THIN: char = '\u{2009}';

/// `n` in subscript digits.
pub fn subscript(n: usize) -> String {
    n.to_string()
        .chars()
        .map(|c| match c.to_digit(10) {
            Some(d) => char::from_u32(0x2080 + d).unwrap_or(c),
            None => c,
        })
        .collect()
}

/// `n` in superscript digits (for `10³`).
pub fn superscript(n: i32) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            _ => match c.to_digit(10) {
                Some(d) => char::from_u32(0x2070 + d).unwrap_or(c),
                None => c,
            },
        })
        .collect()
}

/// The chapter's name of a variable: `x₇`, `m₃`, `y₂`.
pub fn key_name(key: Key) -> String {
    let (letter, i) = match key {
        Key::Pose(i) => ('x', i),
        Key::Landmark(i) => ('m', i),
        Key::Scalar(i) => ('y', i),
    };
    format!("{letter}{}", subscript(i))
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

/// A small positive number in scientific notation: `2.2 × 10⁻¹⁵`.
pub fn scientific(v: f64) -> String {
    if !v.is_finite() {
        return "–".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let exponent = libm::floor(libm::log10(v.abs())) as i32;
    let mantissa = v / libm::pow(10.0, f64::from(exponent));
    format!("{mantissa:.1}{THIN}×{THIN}10{}", superscript(exponent))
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
        assert_eq!(scientific(2.2e-15), "2.2\u{2009}×\u{2009}10⁻¹⁵");
        assert_eq!(millis(0.25), "250\u{2009}µs");
        assert_eq!(millis(12.345), "12.3\u{2009}ms");
        assert_eq!(millis(f64::NAN), "–");
        assert_eq!(key_name(Key::Landmark(3)), "m₃");
    }
}
