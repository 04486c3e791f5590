//! What `springs` prints is safe for a terminal: a file's control
//! characters (ESC sequences that retitle or clear the screen, NUL, …)
//! are shown escaped as `\u{1b}`, never sent raw.
//!
//! The reader already escapes what it quotes ([`g2o::printable`]); this is
//! the last step before the terminal, over every report and message, so
//! nothing echoed from a file — a path, a note, an error — gets through
//! raw. Newlines and tabs are the report's own layout and stay.

use springs_scenes::g2o;

/// `text` with every control character but `\n` and `\t` escaped.
pub fn for_terminal(text: &str) -> String {
    if !text.chars().any(shown_escaped) {
        return text.to_owned();
    }
    let mut out = String::with_capacity(text.len() + 16);
    let mut buf = [0u8; 4];
    for c in text.chars() {
        if shown_escaped(c) {
            out.push_str(&g2o::printable(c.encode_utf8(&mut buf)));
        } else {
            out.push(c);
        }
    }
    out
}

fn shown_escaped(c: char) -> bool {
    c != '\n' && c != '\t' && g2o::needs_escape(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_all_but_the_layout() {
        assert_eq!(for_terminal("a\tb\nc"), "a\tb\nc");
        assert_eq!(for_terminal("\u{1b}]0;x\u{7}\0"), "\\u{1b}]0;x\\u{7}\\u{0}");
        assert_eq!(for_terminal("\r"), "\\u{d}");
    }
}
