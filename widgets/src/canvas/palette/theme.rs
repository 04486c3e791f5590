//! Which palette a figure is drawn in. The theme is part of a figure's
//! state like any control: the page reads `prefers-color-scheme` or a
//! `theme` attribute and hands the name in; rendering stays a pure function
//! of the state.
//!
//! ```
//! use springs_widgets::canvas::{Theme, DARK};
//! let t: Theme = "dark".parse().unwrap();
//! assert_eq!((t.name(), t.palette()), ("dark", &DARK));
//! assert_eq!(
//!     "sepia".parse::<Theme>().unwrap_err().to_string(),
//!     "theme must be light or dark, got \"sepia\""
//! );
//! ```

use std::fmt;
use std::str::FromStr;

use super::{Palette, DARK, LIGHT};

/// Light (the default) or dark.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Theme {
    #[default]
    Light,
    Dark,
}

impl Theme {
    /// Every theme, in menu order.
    pub const ALL: [Theme; 2] = [Theme::Light, Theme::Dark];

    pub fn palette(self) -> &'static Palette {
        match self {
            Theme::Light => &LIGHT,
            Theme::Dark => &DARK,
        }
    }

    /// The name the page and the CLI use.
    pub fn name(self) -> &'static str {
        match self {
            Theme::Light => "light",
            Theme::Dark => "dark",
        }
    }
}

/// A theme name that is neither `light` nor `dark`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ThemeError {
    pub got: String,
}

impl fmt::Display for ThemeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "theme must be light or dark, got {:?}", self.got)
    }
}

impl std::error::Error for ThemeError {}

impl FromStr for Theme {
    type Err = ThemeError;

    fn from_str(s: &str) -> Result<Theme, ThemeError> {
        Theme::ALL
            .into_iter()
            .find(|t| t.name() == s)
            .ok_or_else(|| ThemeError { got: s.to_string() })
    }
}
