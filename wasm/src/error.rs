//! What the facade refuses, and why, in words a reader of the page can act on.

use std::fmt;

use wasm_bindgen::JsError;

/// A refused input or a failed solve. Its `Display` is the message of the
/// JavaScript exception the page sees.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureError(String);

impl FigureError {
    pub fn new(message: impl Into<String>) -> Self {
        FigureError(message.into())
    }

    pub fn message(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for FigureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FigureError {}

/// Any error of the crates below becomes a `FigureError` with its message.
macro_rules! from_display {
    ($($t:ty),* $(,)?) => {$(
        impl From<$t> for FigureError {
            fn from(e: $t) -> Self {
                FigureError(e.to_string())
            }
        }
    )*};
}

from_display!(
    springs_solver::SolverError,
    springs_solver::kernels::KernelError,
    springs_scenes::scene::SceneError,
    springs_scenes::outliers::OutlierError,
    springs_scenes::apartment::ApartmentError,
    springs_scenes::apartment::StartError,
    springs_widgets::smoother::SmootherError,
);

/// Only for the `#[wasm_bindgen]` methods: building a `JsError` calls into
/// JavaScript, which native tests cannot do.
pub(crate) fn js(e: FigureError) -> JsError {
    JsError::new(&e.0)
}

/// `value` when it is a finite number within `[lo, hi]`, else the message
/// the page shows: "lie must be between 0 and 5 m, got 12".
pub(crate) fn in_range(
    what: &str,
    value: f64,
    lo: f64,
    hi: f64,
    unit: &str,
) -> Result<f64, FigureError> {
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        Err(FigureError(format!(
            "{what} must be between {lo} and {hi}{unit}, got {value}"
        )))
    }
}
