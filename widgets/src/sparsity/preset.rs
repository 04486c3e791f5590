//! The graphs the two figures offer, by their stable names.
//!
//! | name        | title                       | graph |
//! |-------------|-----------------------------|-------|
//! | `loop`      | Loop graph                  | 20-pose ring, 10 landmarks seen by 2–3 consecutive poses |
//! | `hub`       | One landmark, seen by all   | 8-pose ring, one landmark seen by every pose |
//! | `apartment` | The Apartment               | the chapter's opening scene, 55 poses, 12 reflectors |
//! | `chain`     | Chain                       | 10 poses, odometry only |

use std::fmt;
use std::str::FromStr;

use springs_scenes::apartment::{apartment, DEFAULT_SEED};
use springs_scenes::presets::{self, DEFAULT_CHAIN};
use springs_scenes::scene::Scene;

/// A preset graph of the Sparsity Scope and the ordering comparer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    Loop,
    Hub,
    Apartment,
    Chain,
}

impl Preset {
    /// Every preset, in menu order.
    pub const ALL: [Preset; 4] = [Preset::Loop, Preset::Hub, Preset::Apartment, Preset::Chain];

    /// The stable name: `loop`, `hub`, `apartment`, `chain`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Loop => "loop",
            Preset::Hub => "hub",
            Preset::Apartment => "apartment",
            Preset::Chain => "chain",
        }
    }

    /// The title the chapter uses.
    pub fn title(self) -> &'static str {
        match self {
            Preset::Loop => "Loop graph",
            Preset::Hub => "One landmark, seen by all",
            Preset::Apartment => "The Apartment",
            Preset::Chain => "Chain",
        }
    }

    /// The scene: deterministic, the same on every platform (the Apartment
    /// with the book's seed, the chain with its default length).
    pub fn scene(self) -> Scene {
        match self {
            Preset::Loop => presets::loop_graph(),
            Preset::Hub => presets::hub(),
            Preset::Apartment => apartment(DEFAULT_SEED),
            Preset::Chain => presets::chain(DEFAULT_CHAIN),
        }
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not a preset's.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParsePresetError {
    pub name: String,
}

impl fmt::Display for ParsePresetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown preset {:?}; expected one of loop, hub, apartment, chain",
            self.name
        )
    }
}

impl std::error::Error for ParsePresetError {}

impl FromStr for Preset {
    type Err = ParsePresetError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let text = text.trim();
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == text)
            .ok_or_else(|| ParsePresetError {
                name: text.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_strangers_are_refused() {
        for p in Preset::ALL {
            assert_eq!(p.name().parse::<Preset>(), Ok(p));
        }
        assert_eq!(
            "metis".parse::<Preset>(),
            Err(ParsePresetError {
                name: "metis".into()
            })
        );
    }
}
