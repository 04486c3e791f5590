//! Just enough JSON for reports: objects, strings, numbers.

pub fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            // Every control character (C0, DEL, C1) and bidi override, so
            // the terminal pass (`escape`) finds nothing left to change.
            c if springs_scenes::g2o::needs_escape(c) => {
                out.push_str(&format!("\\u{:04x}", c as u32))
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Finite numbers as shortest round-trip decimals; NaN and ±∞ as null.
pub fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        "null".into()
    }
}

pub fn object(fields: &[(&str, String)]) -> String {
    let body: Vec<String> = fields
        .iter()
        .map(|(k, v)| format!("{}:{}", string(k), v))
        .collect();
    format!("{{{}}}", body.join(","))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_nulls() {
        assert_eq!(string("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"");
        assert_eq!(string("\u{1b}\u{9b}\u{7f}"), "\"\\u001b\\u009b\\u007f\"");
        assert_eq!(number(f64::NAN), "null");
        assert_eq!(number(0.5), "0.5");
        assert_eq!(object(&[("x", number(1.0))]), "{\"x\":1.0}");
    }
}
