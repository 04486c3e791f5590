//! Factors: each one knows its keys and, from one call, returns its whitened
//! residual and one whitened Jacobian block per variable it touches.
//!
//! Jacobians are with respect to the right perturbation `x ⊞ τ = x·Exp(τ)`
//! of each variable, evaluated at `τ = 0`; every one is checked against
//! central differences through `retract` by [`check_jacobians`] (in
//! `tests/jacobians.rs`, and inside wasm by the figures' self-checks).

mod bearing;
mod between;
pub mod jacobian_check;
mod landmark_prior;
mod linear;
mod point;
mod prior;
mod range_bearing;

use std::fmt;

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

pub use bearing::Bearing;
pub use between::Between;
pub use jacobian_check::{check_jacobians, JacobianMismatch};
pub use landmark_prior::LandmarkPrior;
pub use linear::LinearFactor;
pub use point::PointObservation;
pub use prior::PosePrior;
pub use range_bearing::RangeBearing;

use crate::kernels::Kernel;
use crate::noise::NoiseError;
use crate::variables::{Key, Values};

/// The largest residual and variable dimension of any factor here.
pub const MAX_DIM: usize = 3;

/// A whitened residual and its Jacobian blocks, zero-padded to 3×3 so that
/// no factor allocates: rows past `dim` and columns past a variable's
/// dimension are zero.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearization {
    pub dim: usize,
    pub residual: Vector3<f64>,
    pub jacobians: [Matrix3<f64>; 2],
}

impl Linearization {
    pub(crate) fn new<const M: usize>(residual: SVector<f64, M>) -> Self {
        let mut r = Vector3::zeros();
        r.fixed_rows_mut::<M>(0).copy_from(&residual);
        Linearization {
            dim: M,
            residual: r,
            jacobians: [Matrix3::zeros(); 2],
        }
    }

    pub(crate) fn set_jacobian<const M: usize, const C: usize>(
        &mut self,
        slot: usize,
        j: &SMatrix<f64, M, C>,
    ) {
        self.jacobians[slot]
            .fixed_view_mut::<M, C>(0, 0)
            .copy_from(j);
    }

    /// `e = ‖r̃‖`, the residual in sigmas.
    pub fn error(&self) -> f64 {
        self.residual.norm()
    }
}

/// Why a factor could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum FactorError {
    /// A measurement component is NaN or infinite.
    NonFinite { field: &'static str, value: f64 },
    /// The noise model was refused.
    Noise(NoiseError),
    /// A factor that would join a variable to itself.
    SelfLoop { key: Key },
    /// A linear factor needs one or two keys, one coefficient each.
    LinearShape { keys: usize, coefficients: usize },
}

impl fmt::Display for FactorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FactorError::NonFinite { field, value } => {
                write!(
                    f,
                    "measurement field '{field}' is {value}, not a finite number"
                )
            }
            FactorError::Noise(e) => write!(f, "{e}"),
            FactorError::SelfLoop { key } => {
                write!(f, "a factor cannot join {key} to itself")
            }
            FactorError::LinearShape { keys, coefficients } => write!(
                f,
                "a linear factor takes one or two keys with one coefficient each \
                 (got {keys} keys and {coefficients} coefficients)"
            ),
        }
    }
}

impl std::error::Error for FactorError {}

impl From<NoiseError> for FactorError {
    fn from(e: NoiseError) -> Self {
        FactorError::Noise(e)
    }
}

pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64, FactorError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FactorError::NonFinite { field, value })
    }
}

/// The measurement models a factor graph can hold.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(
        try_from = "crate::serialize::ModelData",
        into = "crate::serialize::ModelData"
    )
)]
pub enum FactorModel {
    PosePrior(PosePrior),
    Between(Between),
    RangeBearing(RangeBearing),
    Bearing(Bearing),
    PointObservation(PointObservation),
    LandmarkPrior(LandmarkPrior),
    Linear(LinearFactor),
}

/// A factor: a measurement model and the robust kernel applied to its
/// whitened error.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Factor {
    pub model: FactorModel,
    pub kernel: Kernel,
}

impl Factor {
    pub fn with_kernel(mut self, kernel: Kernel) -> Self {
        self.kernel = kernel;
        self
    }

    /// The variables this factor touches, in Jacobian-block order.
    pub fn keys(&self) -> &[Key] {
        match &self.model {
            FactorModel::PosePrior(f) => f.keys(),
            FactorModel::Between(f) => f.keys(),
            FactorModel::RangeBearing(f) => f.keys(),
            FactorModel::Bearing(f) => f.keys(),
            FactorModel::PointObservation(f) => f.keys(),
            FactorModel::LandmarkPrior(f) => f.keys(),
            FactorModel::Linear(f) => f.keys(),
        }
    }

    /// Residual dimension.
    pub fn dim(&self) -> usize {
        match &self.model {
            FactorModel::PosePrior(_) | FactorModel::Between(_) => 3,
            FactorModel::RangeBearing(_)
            | FactorModel::PointObservation(_)
            | FactorModel::LandmarkPrior(_) => 2,
            FactorModel::Bearing(_) | FactorModel::Linear(_) => 1,
        }
    }

    /// Whitened residual and, when `jacobians` is true, its Jacobian blocks.
    /// The variables must exist in `values` (the graph checks this once).
    #[inline]
    pub fn linearize(&self, values: &Values, jacobians: bool) -> Linearization {
        match &self.model {
            FactorModel::PosePrior(f) => f.linearize(values, jacobians),
            FactorModel::Between(f) => f.linearize(values, jacobians),
            FactorModel::RangeBearing(f) => f.linearize(values, jacobians),
            FactorModel::Bearing(f) => f.linearize(values, jacobians),
            FactorModel::PointObservation(f) => f.linearize(values, jacobians),
            FactorModel::LandmarkPrior(f) => f.linearize(values, jacobians),
            FactorModel::Linear(f) => f.linearize(values, jacobians),
        }
    }

    /// `e = ‖r̃‖` at `values`.
    pub fn error(&self, values: &Values) -> f64 {
        self.linearize(values, false).error()
    }

    /// This factor's share of the cost, `ρ(e)`.
    pub fn cost(&self, values: &Values) -> f64 {
        self.kernel.rho(self.error(values))
    }

    /// True for factors that tie the graph to the world frame (priors).
    pub fn is_anchor(&self) -> bool {
        match &self.model {
            FactorModel::PosePrior(_) | FactorModel::LandmarkPrior(_) => true,
            FactorModel::Linear(f) => f.is_anchor(),
            _ => false,
        }
    }
}

macro_rules! into_factor {
    ($($t:ident => $v:ident),*) => {$(
        impl From<$t> for Factor {
            fn from(f: $t) -> Self {
                Factor { model: FactorModel::$v(f), kernel: Kernel::L2 }
            }
        }
    )*};
}

into_factor!(
    PosePrior => PosePrior,
    Between => Between,
    RangeBearing => RangeBearing,
    Bearing => Bearing,
    PointObservation => PointObservation,
    LandmarkPrior => LandmarkPrior,
    LinearFactor => Linear
);
