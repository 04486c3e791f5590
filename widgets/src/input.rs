//! What every figure refuses the same way: a number outside its control's
//! range, and a canvas outside the renderers' limits. Each figure's error
//! enum wraps these, so "lie must be between 0 and 5 m, got 12" and
//! "canvas must be between 1 and 4096 device pixels on each side, got
//! 5000 × 10" are written once, here.
//!
//! ```
//! use springs_widgets::input::{in_range, CanvasSize};
//! assert_eq!(in_range("lie", 2.5, 0.0, 5.0, "m"), Ok(2.5));
//! assert_eq!(
//!     in_range("lie", 12.0, 0.0, 5.0, "m").unwrap_err().to_string(),
//!     "lie must be between 0 and 5 m, got 12"
//! );
//! let size = CanvasSize::new(720, 440, 2.0).unwrap();
//! assert_eq!((size.width, size.height, size.dpr), (720, 440, 2.0));
//! assert!(CanvasSize::new(5000, 10, 1.0).is_err());
//! ```

use std::fmt;

use crate::canvas::MAX_SIDE_PX;

/// The device-pixel ratios a figure draws at.
pub const DPR_RANGE: (f64, f64) = (0.25, 8.0);

/// A number outside its control's range (or not a number at all).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutOfRange {
    pub what: &'static str,
    pub value: f64,
    pub lo: f64,
    pub hi: f64,
    /// `""` for a pure number.
    pub unit: &'static str,
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let OutOfRange {
            what,
            value,
            lo,
            hi,
            unit,
        } = self;
        let space = if unit.is_empty() { "" } else { " " };
        write!(
            f,
            "{what} must be between {lo} and {hi}{space}{unit}, got {value}"
        )
    }
}

impl std::error::Error for OutOfRange {}

/// `value` when it is a finite number within `[lo, hi]`.
pub fn in_range(
    what: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &'static str,
) -> Result<f64, OutOfRange> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(OutOfRange {
            what,
            value,
            lo,
            hi,
            unit,
        })
    }
}

/// A canvas a figure draws on: `1..=`[`MAX_SIDE_PX`] device pixels a side
/// and a device-pixel ratio within [`DPR_RANGE`]. A figure keeps the size of
/// its last render, because hit tests map CSS pixels through it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasSize {
    pub width: u32,
    pub height: u32,
    pub dpr: f32,
}

impl CanvasSize {
    /// Nothing drawn yet: hit tests see a 1 × 1 canvas and find nothing.
    pub const UNDRAWN: CanvasSize = CanvasSize {
        width: 1,
        height: 1,
        dpr: 1.0,
    };

    pub fn new(width: u32, height: u32, dpr: f64) -> Result<CanvasSize, CanvasError> {
        if !(1..=MAX_SIDE_PX).contains(&width) || !(1..=MAX_SIDE_PX).contains(&height) {
            return Err(CanvasError::Sides { width, height });
        }
        let dpr = in_range("devicePixelRatio", dpr, DPR_RANGE.0, DPR_RANGE.1, "")
            .map_err(CanvasError::Ratio)?;
        Ok(CanvasSize {
            width,
            height,
            dpr: dpr as f32,
        })
    }
}

impl Default for CanvasSize {
    fn default() -> Self {
        CanvasSize::UNDRAWN
    }
}

/// A canvas no figure draws on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CanvasError {
    /// A side of 0 or past [`MAX_SIDE_PX`].
    Sides {
        width: u32,
        height: u32,
    },
    Ratio(OutOfRange),
}

impl fmt::Display for CanvasError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CanvasError::Sides { width, height } => write!(
                f,
                "canvas must be between 1 and {MAX_SIDE_PX} device pixels on each side, got {width} × {height}"
            ),
            CanvasError::Ratio(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for CanvasError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_size_outside_the_canvas_limits_is_refused_with_both_sides() {
        let e = CanvasSize::new(5000, 10, 1.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "canvas must be between 1 and 4096 device pixels on each side, got 5000 × 10"
        );
        assert!(CanvasSize::new(10, 0, 1.0).is_err());
        assert!(CanvasSize::new(4096, 4096, 8.0).is_ok());
    }

    #[test]
    fn a_pixel_ratio_must_be_finite_and_sane() {
        for dpr in [f64::NAN, f64::INFINITY, 0.0, 9.0] {
            let e = CanvasSize::new(10, 10, dpr).unwrap_err().to_string();
            assert!(
                e.starts_with("devicePixelRatio must be between 0.25 and 8, got"),
                "{e}"
            );
        }
    }
}
