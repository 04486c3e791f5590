//! What the ordering comparer compares on: a preset, or the synthetic loop
//! of exercise 7 at a chosen size.

use std::fmt;
use std::str::FromStr;

use springs_scenes::scene::Scene;
use springs_scenes::synthetic::synthetic_loop;

use crate::sparsity::Preset;

/// The size control's range, in poses.
pub const MIN_POSES: usize = 50;
pub const MAX_POSES: usize = 5000;
/// The synthetic loop's seed (its structure does not depend on it).
pub const SYNTHETIC_SEED: u64 = 15;

/// A graph to compare orderings on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Problem {
    Preset(Preset),
    /// [`synthetic_loop`]`(poses, SYNTHETIC_SEED)`; `poses` within
    /// [`MIN_POSES`]`..=`[`MAX_POSES`].
    Synthetic {
        poses: usize,
    },
}

impl Problem {
    /// The synthetic loop, its size clamped into the control's range.
    pub fn synthetic(poses: usize) -> Problem {
        Problem::Synthetic {
            poses: poses.clamp(MIN_POSES, MAX_POSES),
        }
    }

    /// `loop`, `hub`, `apartment`, `chain` or `synthetic`.
    pub fn name(self) -> &'static str {
        match self {
            Problem::Preset(p) => p.name(),
            Problem::Synthetic { .. } => "synthetic",
        }
    }

    pub fn title(self) -> String {
        match self {
            Problem::Preset(p) => p.title().to_string(),
            Problem::Synthetic { poses } => format!("Synthetic loop, {poses} poses"),
        }
    }

    pub fn scene(self) -> Scene {
        match self {
            Problem::Preset(p) => p.scene(),
            Problem::Synthetic { poses } => synthetic_loop(poses, SYNTHETIC_SEED),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::Preset(p) => p.fmt(f),
            Problem::Synthetic { poses } => write!(f, "synthetic:{poses}"),
        }
    }
}

/// A name that is not a problem's.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseProblemError {
    pub name: String,
}

impl fmt::Display for ParseProblemError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown problem {:?}; expected loop, hub, apartment, chain, synthetic or synthetic:<poses>",
            self.name
        )
    }
}

impl std::error::Error for ParseProblemError {}

impl FromStr for Problem {
    type Err = ParseProblemError;

    /// A preset name, `synthetic` (500 poses, exercise 7's size) or
    /// `synthetic:<poses>` (clamped into range).
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let text = text.trim();
        let err = || ParseProblemError {
            name: text.to_string(),
        };
        if text == "synthetic" {
            return Ok(Problem::synthetic(500));
        }
        if let Some(n) = text.strip_prefix("synthetic:") {
            return n.trim().parse().map(Problem::synthetic).map_err(|_| err());
        }
        text.parse().map(Problem::Preset).map_err(|_| err())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_and_sizes_clamp() {
        assert_eq!("hub".parse(), Ok(Problem::Preset(Preset::Hub)));
        assert_eq!("synthetic".parse(), Ok(Problem::Synthetic { poses: 500 }));
        assert_eq!(
            "synthetic:9".parse(),
            Ok(Problem::Synthetic { poses: MIN_POSES })
        );
        assert!("synthetic:x".parse::<Problem>().is_err());
        assert!("metis".parse::<Problem>().is_err());
        assert_eq!(Problem::synthetic(1 << 40).to_string(), "synthetic:5000");
    }
}
