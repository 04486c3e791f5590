//! Stable names for orderings, for command lines, URLs and widget menus.
//!
//! `min-degree`, `amd`, `chronological`, `poses-first`, `landmarks-first`,
//! `custom`. A custom order is written with its ids: `custom:2,0,1`
//! (`Display` writes that form, so `to_string` and `parse` round-trip).

use std::fmt;
use std::str::FromStr;

use super::Ordering;

impl Ordering {
    /// The five orderings that need no data, in the chapter's table order
    /// (then AMD).
    pub const PRESETS: [Ordering; 5] = [
        Ordering::MinimumDegree,
        Ordering::Chronological,
        Ordering::PosesFirst,
        Ordering::LandmarksFirst,
        Ordering::Amd,
    ];

    /// A short stable name: `min-degree`, `amd`, `chronological`,
    /// `poses-first`, `landmarks-first` or `custom`.
    pub fn name(&self) -> &'static str {
        match self {
            Ordering::MinimumDegree => "min-degree",
            Ordering::Amd => "amd",
            Ordering::Chronological => "chronological",
            Ordering::PosesFirst => "poses-first",
            Ordering::LandmarksFirst => "landmarks-first",
            Ordering::Custom(_) => "custom",
        }
    }
}

impl fmt::Display for Ordering {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())?;
        if let Ordering::Custom(perm) = self {
            f.write_str(":")?;
            for (k, v) in perm.iter().enumerate() {
                if k > 0 {
                    f.write_str(",")?;
                }
                write!(f, "{v}")?;
            }
        }
        Ok(())
    }
}

/// Why a string does not name an ordering.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ParseOrderingError {
    /// Not one of the stable names.
    Unknown { name: String },
    /// `custom` without its ids; write `custom:2,0,1`.
    MissingPermutation,
    /// An entry of `custom:…` is not a variable id.
    BadId { token: String },
}

impl fmt::Display for ParseOrderingError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseOrderingError::Unknown { name } => write!(
                f,
                "unknown ordering {name:?}; expected one of min-degree, amd, \
                 chronological, poses-first, landmarks-first, custom:<ids>"
            ),
            ParseOrderingError::MissingPermutation => {
                f.write_str("a custom ordering needs its ids, e.g. custom:2,0,1")
            }
            ParseOrderingError::BadId { token } => {
                write!(f, "{token:?} in a custom ordering is not a variable id")
            }
        }
    }
}

impl std::error::Error for ParseOrderingError {}

impl FromStr for Ordering {
    type Err = ParseOrderingError;

    /// Parses a stable name, or `custom:<comma-separated ids>`. The ids are
    /// checked against a graph only by [`Ordering::variable_order`].
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let text = text.trim();
        let ordering = match text {
            "min-degree" => Ordering::MinimumDegree,
            "amd" => Ordering::Amd,
            "chronological" => Ordering::Chronological,
            "poses-first" => Ordering::PosesFirst,
            "landmarks-first" => Ordering::LandmarksFirst,
            "custom" => return Err(ParseOrderingError::MissingPermutation),
            _ => match text.strip_prefix("custom:") {
                Some(ids) => Ordering::Custom(parse_ids(ids)?),
                None => {
                    return Err(ParseOrderingError::Unknown {
                        name: text.to_string(),
                    })
                }
            },
        };
        Ok(ordering)
    }
}

fn parse_ids(ids: &str) -> Result<Vec<usize>, ParseOrderingError> {
    if ids.trim().is_empty() {
        return Ok(Vec::new());
    }
    ids.split(',')
        .map(|token| {
            token.trim().parse().map_err(|_| ParseOrderingError::BadId {
                token: token.trim().to_string(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for o in Ordering::PRESETS {
            assert_eq!(o.to_string().parse::<Ordering>(), Ok(o.clone()));
            assert_eq!(o.name().parse::<Ordering>(), Ok(o));
        }
        let custom = Ordering::Custom(vec![2, 0, 1]);
        assert_eq!(custom.to_string(), "custom:2,0,1");
        assert_eq!(custom.name(), "custom");
        assert_eq!("custom:2, 0,1".parse::<Ordering>(), Ok(custom));
        assert_eq!("custom:".parse(), Ok(Ordering::Custom(vec![])));
    }

    #[test]
    fn bad_names_say_why() {
        assert_eq!(
            "metis".parse::<Ordering>(),
            Err(ParseOrderingError::Unknown {
                name: "metis".into()
            })
        );
        assert_eq!(
            "custom".parse::<Ordering>(),
            Err(ParseOrderingError::MissingPermutation)
        );
        assert_eq!(
            "custom:1,x".parse::<Ordering>(),
            Err(ParseOrderingError::BadId { token: "x".into() })
        );
    }
}
