//! Gaussian noise models, validated once where a factor is built.
//!
//! `Σ⁻¹ = Sᵀ S` with `S` upper triangular (Cholesky of the information
//! matrix); the whitened residual is `r̃ = S r`, measured in sigmas, so
//! `‖r‖²_Σ = ‖r̃‖²`.
//!
//! ```
//! use springs_solver::noise::Noise;
//! let n = Noise::<2>::from_sigmas([0.18, 0.085]).unwrap();
//! let r = nalgebra::Vector2::new(0.18, 0.0);
//! assert!((n.whiten(&r).norm() - 1.0).abs() < 1e-12);
//! ```

use std::fmt;

use nalgebra::{SMatrix, SVector};

/// Why a noise model was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum NoiseError {
    /// An entry is NaN or infinite.
    NonFinite { row: usize, col: usize },
    /// `M[row][col] ≠ M[col][row]` beyond rounding.
    NotSymmetric { row: usize, col: usize },
    /// Zero, negative, or indefinite: Cholesky failed at this pivot.
    NotPositiveDefinite { pivot: usize },
    /// A standard deviation that is zero, negative or not finite.
    BadSigma { index: usize, value: f64 },
}

impl fmt::Display for NoiseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NoiseError::NonFinite { row, col } => {
                write!(
                    f,
                    "noise matrix entry ({row}, {col}) is not a finite number"
                )
            }
            NoiseError::NotSymmetric { row, col } => write!(
                f,
                "noise matrix is not symmetric: entries ({row}, {col}) and ({col}, {row}) differ"
            ),
            NoiseError::NotPositiveDefinite { pivot } => write!(
                f,
                "noise matrix is not positive definite (Cholesky fails at pivot {pivot}): \
                 information must be > 0 in every direction"
            ),
            NoiseError::BadSigma { index, value } => {
                write!(
                    f,
                    "standard deviation {index} is {value}; it must be finite and > 0"
                )
            }
        }
    }
}

impl std::error::Error for NoiseError {}

/// The square-root information `S` of an N-dimensional Gaussian.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise<const N: usize> {
    sqrt_info: SMatrix<f64, N, N>,
}

fn validate_symmetric<const N: usize>(m: &SMatrix<f64, N, N>) -> Result<(), NoiseError> {
    let scale = m.amax();
    for r in 0..N {
        for c in 0..N {
            if !m[(r, c)].is_finite() {
                return Err(NoiseError::NonFinite { row: r, col: c });
            }
        }
    }
    for r in 0..N {
        for c in r + 1..N {
            if (m[(r, c)] - m[(c, r)]).abs() > 1e-9 * scale {
                return Err(NoiseError::NotSymmetric { row: r, col: c });
            }
        }
    }
    Ok(())
}

/// Lower Cholesky factor of a symmetric matrix, reading the lower triangle;
/// refuses any pivot that is not strictly positive and finite.
fn cholesky_lower<const N: usize>(
    m: &SMatrix<f64, N, N>,
) -> Result<SMatrix<f64, N, N>, NoiseError> {
    let mut l = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if !(d > 0.0 && d.is_finite()) {
            return Err(NoiseError::NotPositiveDefinite { pivot: j });
        }
        let djj = d.sqrt();
        l[(j, j)] = djj;
        for i in j + 1..N {
            let mut s = m[(i, j)];
            for k in 0..j {
                s -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = s / djj;
        }
    }
    Ok(l)
}

impl<const N: usize> Noise<N> {
    /// From an information matrix `Λ = Σ⁻¹` (what g2o files store).
    pub fn from_information(info: SMatrix<f64, N, N>) -> Result<Self, NoiseError> {
        validate_symmetric(&info)?;
        let l = cholesky_lower(&info)?;
        Ok(Noise {
            sqrt_info: l.transpose(),
        })
    }

    /// From a covariance `Σ`: with `Σ = L Lᵀ`, `S = L⁻¹`.
    pub fn from_covariance(cov: SMatrix<f64, N, N>) -> Result<Self, NoiseError> {
        validate_symmetric(&cov)?;
        let l = cholesky_lower(&cov)?;
        let s = l
            .try_inverse()
            .ok_or(NoiseError::NotPositiveDefinite { pivot: 0 })?;
        if s.iter().any(|v| !v.is_finite()) {
            return Err(NoiseError::NotPositiveDefinite { pivot: 0 });
        }
        // S = L⁻¹ is lower triangular; any S with SᵀS = Σ⁻¹ whitens equally.
        Ok(Noise { sqrt_info: s })
    }

    /// Independent axes with the given standard deviations.
    pub fn from_sigmas(sigmas: [f64; N]) -> Result<Self, NoiseError> {
        let mut s = SMatrix::<f64, N, N>::zeros();
        for (i, &sigma) in sigmas.iter().enumerate() {
            if !(sigma > 0.0 && sigma.is_finite() && (1.0 / sigma).is_finite()) {
                return Err(NoiseError::BadSigma {
                    index: i,
                    value: sigma,
                });
            }
            s[(i, i)] = 1.0 / sigma;
        }
        Ok(Noise { sqrt_info: s })
    }

    /// The same σ on every axis.
    pub fn isotropic(sigma: f64) -> Result<Self, NoiseError> {
        Self::from_sigmas([sigma; N])
    }

    /// Unit information: residuals are already in sigmas.
    pub fn unit() -> Self {
        Noise {
            sqrt_info: SMatrix::identity(),
        }
    }

    pub fn sqrt_information(&self) -> &SMatrix<f64, N, N> {
        &self.sqrt_info
    }

    /// `Λ = Sᵀ S`.
    pub fn information(&self) -> SMatrix<f64, N, N> {
        self.sqrt_info.transpose() * self.sqrt_info
    }

    /// `r̃ = S r`.
    pub fn whiten(&self, r: &SVector<f64, N>) -> SVector<f64, N> {
        self.sqrt_info * r
    }

    /// `S J` for a Jacobian block with `C` columns.
    pub fn whiten_jacobian<const C: usize>(&self, j: &SMatrix<f64, N, C>) -> SMatrix<f64, N, C> {
        self.sqrt_info * j
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3, Vector3};

    #[test]
    fn information_and_covariance_whiten_alike() {
        let cov = Matrix3::new(0.04, 0.01, 0.0, 0.01, 0.09, 0.002, 0.0, 0.002, 0.01);
        let a = Noise::from_covariance(cov).unwrap();
        let b = Noise::from_information(cov.try_inverse().unwrap()).unwrap();
        let r = Vector3::new(0.3, -0.2, 0.05);
        let expect = (r.transpose() * cov.try_inverse().unwrap() * r)[0];
        assert!((a.whiten(&r).norm_squared() - expect).abs() < 1e-9 * expect);
        assert!((b.whiten(&r).norm_squared() - expect).abs() < 1e-9 * expect);
        assert!((b.information() - cov.try_inverse().unwrap()).norm() < 1e-9);
    }

    #[test]
    fn bad_matrices_are_refused_with_the_reason() {
        let nan = Matrix2::new(1.0, 0.0, 0.0, f64::NAN);
        assert_eq!(
            Noise::from_information(nan),
            Err(NoiseError::NonFinite { row: 1, col: 1 })
        );
        let skew = Matrix2::new(1.0, 0.5, 0.0, 1.0);
        assert_eq!(
            Noise::from_information(skew),
            Err(NoiseError::NotSymmetric { row: 0, col: 1 })
        );
        let zero = Matrix2::zeros();
        assert_eq!(
            Noise::from_information(zero),
            Err(NoiseError::NotPositiveDefinite { pivot: 0 })
        );
        let indefinite = Matrix2::new(1.0, 2.0, 2.0, 1.0);
        assert_eq!(
            Noise::from_information(indefinite),
            Err(NoiseError::NotPositiveDefinite { pivot: 1 })
        );
        assert!(matches!(
            Noise::<2>::from_sigmas([0.1, -1.0]),
            Err(NoiseError::BadSigma { index: 1, .. })
        ));
        assert!(Noise::<1>::from_sigmas([0.0]).is_err());
        assert!(Noise::<1>::from_sigmas([1e-320]).is_err());
        assert!(!NoiseError::NotPositiveDefinite { pivot: 0 }
            .to_string()
            .is_empty());
    }
}
