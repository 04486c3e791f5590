//! Text from a file made safe to show: control characters escaped.
//!
//! A tag, a token or a comment may hold any bytes. Echoed raw, an ESC
//! sequence retitles or clears the reader's terminal and a NUL cuts a
//! message short, so everything a message quotes from a file goes through
//! [`printable`] first: C0 and C1 controls, DEL, and the bidirectional
//! overrides that reorder what is shown are written as `\u{…}`; everything
//! else (accents, `θ`, `σ`) is left alone. The escaping is idempotent —
//! its output holds no control characters — so a caller may apply it again
//! on the way out.
//!
//! ```
//! use springs_scenes::g2o::printable;
//!
//! assert_eq!(printable("EDGE\u{1b}]0;pwned\u{7}"), "EDGE\\u{1b}]0;pwned\\u{7}");
//! assert_eq!(printable("θ NUL:\0"), "θ NUL:\\u{0}");
//! assert_eq!(printable(&printable("\u{1b}")), printable("\u{1b}"));
//! ```

use std::fmt::Write as _;

/// `text` with every character [`needs_escape`] says is unsafe written as
/// `\u{hex}`.
pub fn printable(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if needs_escape(c) {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        } else {
            out.push(c);
        }
    }
    out
}

/// Control characters (C0, DEL, C1 — `char::is_control`) and the
/// bidirectional embeddings, overrides and isolates (U+202A–U+202E,
/// U+2066–U+2069), which reorder the text around them.
pub fn needs_escape(c: char) -> bool {
    c.is_control()
        || ('\u{202a}'..='\u{202e}').contains(&c)
        || ('\u{2066}'..='\u{2069}').contains(&c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_controls_and_keeps_the_rest() {
        assert_eq!(
            printable("a\tb\nc\u{7f}\u{9b}"),
            "a\\u{9}b\\u{a}c\\u{7f}\\u{9b}"
        );
        assert_eq!(printable("x\u{202e}y"), "x\\u{202e}y");
        assert_eq!(printable("σ = 1e-3, ±∞"), "σ = 1e-3, ±∞");
        assert_eq!(printable(""), "");
    }
}
