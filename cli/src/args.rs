//! A small, strict argument parser: `--flag value`, `--switch`, positionals.
//! Anything unknown is an error (exit 2), never silently ignored.

use std::collections::BTreeMap;
use std::fmt;

#[derive(Debug, PartialEq)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// What a command accepts.
pub struct Spec {
    /// Flags that take a value.
    pub options: &'static [&'static str],
    /// Flags that take none.
    pub switches: &'static [&'static str],
    /// How many positionals, at most.
    pub max_positionals: usize,
}

#[derive(Debug, Default)]
pub struct Args {
    pub positionals: Vec<String>,
    options: BTreeMap<String, String>,
    switches: Vec<String>,
}

impl Args {
    pub fn parse(raw: &[String], spec: &Spec) -> Result<Self, UsageError> {
        let mut out = Args::default();
        let mut it = raw.iter();
        while let Some(a) = it.next() {
            if let Some(name) = a.strip_prefix("--") {
                let (name, inline) = match name.split_once('=') {
                    Some((n, v)) => (n, Some(v.to_string())),
                    None => (name, None),
                };
                if spec.switches.contains(&name) {
                    if inline.is_some() {
                        return Err(UsageError(format!("--{name} takes no value")));
                    }
                    out.switches.push(name.to_string());
                } else if spec.options.contains(&name) {
                    let value = match inline {
                        Some(v) => v,
                        None => it
                            .next()
                            .cloned()
                            .ok_or_else(|| UsageError(format!("--{name} needs a value")))?,
                    };
                    if out.options.insert(name.to_string(), value).is_some() {
                        return Err(UsageError(format!("--{name} given twice")));
                    }
                } else {
                    return Err(UsageError(format!("unknown option --{name}")));
                }
            } else {
                if out.positionals.len() == spec.max_positionals {
                    return Err(UsageError(format!("unexpected argument '{a}'")));
                }
                out.positionals.push(a.clone());
            }
        }
        Ok(out)
    }

    pub fn option(&self, name: &str) -> Option<&str> {
        self.options.get(name).map(String::as_str)
    }

    pub fn switch(&self, name: &str) -> bool {
        self.switches.iter().any(|s| s == name)
    }

    /// A numeric option within `[lo, hi]`, or its default. NaN and ±∞ are
    /// refused by name (a plain `v < lo || v > hi` would let NaN through).
    pub fn number<T: Number>(&self, name: &str, default: T, lo: T, hi: T) -> Result<T, UsageError> {
        match self.option(name) {
            None => Ok(default),
            Some(text) => {
                let v: T = text
                    .parse()
                    .map_err(|_| UsageError(format!("--{name}: '{text}' is not a number")))?;
                if !v.is_finite() {
                    return Err(UsageError(format!(
                        "--{name} must be a finite number, got {v}"
                    )));
                }
                // Written so that anything unordered (NaN) fails too.
                if !(v >= lo && v <= hi) {
                    return Err(UsageError(format!(
                        "--{name} must be between {lo} and {hi}, got {v}"
                    )));
                }
                Ok(v)
            }
        }
    }
}

/// What [`Args::number`] reads: a number that may or may not be finite.
pub trait Number: std::str::FromStr + PartialOrd + Copy + fmt::Display {
    fn is_finite(self) -> bool;
}

macro_rules! whole_numbers {
    ($($t:ty),*) => {$(
        impl Number for $t {
            fn is_finite(self) -> bool {
                true
            }
        }
    )*};
}
whole_numbers!(u32, u64, usize);

impl Number for f32 {
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
}

impl Number for f64 {
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: Spec = Spec {
        options: &["seed", "out"],
        switches: &["json"],
        max_positionals: 1,
    };

    fn parse(a: &[&str]) -> Result<Args, UsageError> {
        Args::parse(&a.iter().map(|s| s.to_string()).collect::<Vec<_>>(), &SPEC)
    }

    #[test]
    fn parses_and_refuses() {
        let a = parse(&["file.g2o", "--seed", "7", "--json", "--out=x.png"]).unwrap();
        assert_eq!(a.positionals, ["file.g2o"]);
        assert_eq!(a.number("seed", 0u64, 0, 100).unwrap(), 7);
        assert!(a.switch("json"));
        assert_eq!(a.option("out"), Some("x.png"));
        assert!(parse(&["--bogus"]).is_err());
        assert!(parse(&["--seed"]).is_err());
        assert!(parse(&["a", "b"]).is_err());
        assert!(parse(&["--json=1"]).is_err());
        assert!(parse(&["--seed", "x"])
            .unwrap()
            .number("seed", 0u64, 0, 9)
            .is_err());
        assert!(parse(&["--seed", "70"])
            .unwrap()
            .number("seed", 0u64, 0, 9)
            .is_err());
    }

    #[test]
    fn nan_and_infinities_are_refused_by_name() {
        const FLOATS: Spec = Spec {
            options: &["tolerance"],
            switches: &[],
            max_positionals: 0,
        };
        for text in ["nan", "NaN", "inf", "-inf", "infinity"] {
            let a = Args::parse(&["--tolerance".into(), text.into()], &FLOATS).unwrap();
            let e = a
                .number("tolerance", 0.5f64, 0.0, f64::INFINITY)
                .unwrap_err();
            assert!(e.0.starts_with("--tolerance must be"), "{text}: {e}");
            let e = a.number("tolerance", 0.5f32, 0.0, 1.0).unwrap_err();
            assert!(e.0.starts_with("--tolerance must be"), "{text}: {e}");
        }
    }
}
