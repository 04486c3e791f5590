//! What `springs` prints is safe for a terminal: a file's control
//! characters (ESC sequences that retitle or clear the screen, NUL, …)
//! are shown escaped as `\u{1b}`, never sent raw.
//!
//! The reader already escapes what it quotes ([`g2o::printable`]); this is
//! the last step before the terminal, over every report and message, so
//! nothing echoed from a file — a path, a note, an error — gets through
//! raw. Newlines and tabs are the report's own layout and stay.
//!
//! [`json`] prints a report through serde_json with every such character
//! written as a JSON escape (`\u001b`, `\u202e`), so the last pass finds
//! nothing to change inside a JSON string (where `\u{1b}` would not parse).

use std::io;

use serde::Serialize;
use serde_json::ser::Formatter;
use springs_scenes::g2o;

/// `value` as one line of compact JSON, then a newline. Non-finite numbers
/// are `null` (serde_json's rule), and every character [`for_terminal`]
/// would change is a `\uXXXX` escape.
pub fn json(value: &impl Serialize) -> String {
    let mut bytes = Vec::new();
    let mut serializer = serde_json::Serializer::with_formatter(&mut bytes, TerminalSafe);
    // Our reports are plain structs of strings, numbers and lists: writing
    // them into a Vec cannot fail, but say so rather than unwrap.
    if let Err(e) = value.serialize(&mut serializer) {
        return format!(
            "{{\"error\":{}}}\n",
            serde_json::Value::String(e.to_string())
        );
    }
    let mut text = String::from_utf8(bytes).unwrap_or_default();
    text.push('\n');
    text
}

/// serde_json's compact layout (the trait's default methods), with control and bidi characters escaped
/// (serde_json itself escapes only C0).
struct TerminalSafe;

impl Formatter for TerminalSafe {
    fn write_string_fragment<W: ?Sized + io::Write>(
        &mut self,
        writer: &mut W,
        fragment: &str,
    ) -> io::Result<()> {
        let mut start = 0;
        for (at, c) in fragment.char_indices() {
            if g2o::needs_escape(c) {
                writer.write_all(&fragment.as_bytes()[start..at])?;
                let mut units = [0u16; 2];
                for unit in c.encode_utf16(&mut units) {
                    write!(writer, "\\u{unit:04x}")?;
                }
                start = at + c.len_utf8();
            }
        }
        writer.write_all(&fragment.as_bytes()[start..])
    }
}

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

    #[test]
    fn json_escapes_what_the_terminal_pass_would_change() {
        let text = json(&(
            "a\"b\\c\n",
            "\u{1b}\u{9b}\u{7f}\u{202e}",
            f64::NAN,
            0.5,
            3usize,
        ));
        assert_eq!(
            text,
            "[\"a\\\"b\\\\c\\n\",\"\\u001b\\u009b\\u007f\\u202e\",null,0.5,3]\n"
        );
        assert_eq!(for_terminal(&text), text);
    }
}
