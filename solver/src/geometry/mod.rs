//! Geometry: SO(2) and SE(2) as Lie groups, and the angle conventions.

mod lie;
mod scalar;
mod se2;
mod so2;

pub use lie::LieGroup;
pub use scalar::{atan2, ln_1p, sin_cos, wrap_angle};
pub use se2::{Se2, SMALL_ANGLE};
pub use so2::So2;

#[cfg(test)]
mod laws;
