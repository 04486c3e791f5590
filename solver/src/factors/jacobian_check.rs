//! A factor's analytic Jacobians against central differences of its
//! whitened residual through `retract`:
//! `∂r̃/∂τ ≈ (r̃(x ⊞ hε) − r̃(x ⊞ −hε)) / 2h`, one variable and one tangent
//! direction at a time. The solver's own factors are checked with it (the
//! tests under `tests/`, natively and inside wasm); a factor written for a
//! figure or a file format should be too.

use std::fmt;

use super::Factor;
use crate::variables::{BlockIndex, Key, Values};

/// The step `h` of the central differences.
pub const STEP: f64 = 1e-6;
/// Allowed `|analytic − numeric|`, relative to `1 + max(|analytic|, |numeric|)`.
pub const TOLERANCE: f64 = 1e-6;

/// Where an analytic Jacobian disagrees with its central difference.
#[derive(Clone, Debug, PartialEq)]
pub enum JacobianMismatch {
    /// The factor touches a variable `values` does not hold.
    MissingVariable { variable: Key },
    /// `∂r̃[row]/∂variable[direction]` differs from the central difference.
    Entry {
        factor: &'static str,
        variable: Key,
        row: usize,
        direction: usize,
        analytic: f64,
        numeric: f64,
    },
    /// A padding entry of the zero-padded 3×3 block is not zero.
    Padding {
        factor: &'static str,
        variable: Key,
        row: usize,
        column: usize,
        value: f64,
    },
}

impl fmt::Display for JacobianMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JacobianMismatch::MissingVariable { variable } => {
                write!(f, "the values hold no {variable}")
            }
            JacobianMismatch::Entry {
                factor,
                variable,
                row,
                direction,
                analytic,
                numeric,
            } => write!(
                f,
                "{factor}: ∂r[{row}]/∂{variable}[{direction}] is {analytic} analytically \
                 but {numeric} by central differences"
            ),
            JacobianMismatch::Padding {
                factor,
                variable,
                row,
                column,
                value,
            } => write!(
                f,
                "{factor}: the padding entry ({row}, {column}) of ∂r/∂{variable} is {value}, not 0"
            ),
        }
    }
}

impl std::error::Error for JacobianMismatch {}

/// Checks every Jacobian block of `factor` at `values`: each entry within
/// [`TOLERANCE`] of its central difference with step [`STEP`], and the
/// padding rows and columns exactly zero. A difference of more than 6
/// whitened units between the two sides is an angle crossing the ±π cut
/// (the residual wraps by 2π), not a derivative, and is skipped.
pub fn check_jacobians(factor: &Factor, values: &Values) -> Result<(), JacobianMismatch> {
    let name = kind(factor);
    let mut ids = [0; 2];
    for (id, &variable) in ids.iter_mut().zip(factor.keys()) {
        *id = values
            .id(variable)
            .ok_or(JacobianMismatch::MissingVariable { variable })?;
    }
    let lin = factor.linearize(values, true);
    let index = BlockIndex::natural(&values.keys());
    for ((slot, &variable), &id) in factor.keys().iter().enumerate().zip(&ids) {
        let moved = |direction: usize, h: f64| {
            let mut delta = vec![0.0; index.total()];
            delta[index.offset(id) + direction] = h;
            factor.linearize(&values.retract(&delta, &index), false)
        };
        for direction in 0..variable.dim() {
            let (plus, minus) = (moved(direction, STEP), moved(direction, -STEP));
            for row in 0..lin.dim {
                let diff = plus.residual[row] - minus.residual[row];
                if diff.abs() > 6.0 {
                    continue;
                }
                let numeric = diff / (2.0 * STEP);
                let analytic = lin.jacobians[slot][(row, direction)];
                let scale = 1.0 + analytic.abs().max(numeric.abs());
                // False for a NaN on either side, so NaN fails.
                let agrees = (analytic - numeric).abs() <= TOLERANCE * scale;
                if !agrees {
                    return Err(JacobianMismatch::Entry {
                        factor: name,
                        variable,
                        row,
                        direction,
                        analytic,
                        numeric,
                    });
                }
            }
        }
        let block = &lin.jacobians[slot];
        for row in 0..3 {
            for column in 0..3 {
                let value = block[(row, column)];
                if (row >= lin.dim || column >= variable.dim()) && value != 0.0 {
                    return Err(JacobianMismatch::Padding {
                        factor: name,
                        variable,
                        row,
                        column,
                        value,
                    });
                }
            }
        }
    }
    Ok(())
}

fn kind(factor: &Factor) -> &'static str {
    use super::FactorModel as M;
    match factor.model {
        M::PosePrior(_) => "pose prior",
        M::Between(_) => "between",
        M::RangeBearing(_) => "range–bearing",
        M::Bearing(_) => "bearing",
        M::PointObservation(_) => "point observation",
        M::LandmarkPrior(_) => "landmark prior",
        M::Linear(_) => "linear",
    }
}
