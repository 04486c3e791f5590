//! Information matrices as the files store them: symmetric and finite by
//! construction.
//!
//! A file stores only the upper triangle (g2o row-major, TORO in its own
//! order, see [`super::toro`]); the lower triangle is mirrored from it, so an
//! [`Information`] can never be asymmetric. Positive-definiteness is *not* an
//! invariant here — the solver's noise model decides what to do with a
//! singular or indefinite matrix — but [`Information::is_positive_definite`]
//! answers the question for anyone who wants to ask early.

// Index loops over (row, column) read as the matrix algebra they implement.
#![allow(clippy::needless_range_loop)]

/// A symmetric, finite `N × N` information matrix (inverse covariance).
///
/// ```
/// use springs_scenes::g2o::Information3;
/// let info = Information3::from_upper(&[100.0, 0.0, 0.0, 100.0, 0.0, 1000.0]).unwrap();
/// assert_eq!(info.matrix()[2][2], 1000.0);
/// assert!(info.is_positive_definite());
/// assert!(Information3::from_upper(&[1.0, f64::NAN, 0.0, 1.0, 0.0, 1.0]).is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Information<const N: usize> {
    m: [[f64; N]; N],
}

/// The information of a 2-D point measurement (`EDGE_SE2_XY`).
pub type Information2 = Information<2>;
/// The information of an SE(2) measurement (`EDGE_SE2`, `EDGE_PRIOR_SE2`),
/// ordered `x, y, θ`.
pub type Information3 = Information<3>;

impl<const N: usize> Information<N> {
    /// How many numbers the upper triangle holds: `N(N+1)/2`.
    pub const UPPER_LEN: usize = N * (N + 1) / 2;

    /// The identity matrix.
    pub fn identity() -> Self {
        let mut m = [[0.0; N]; N];
        for (r, row) in m.iter_mut().enumerate() {
            row[r] = 1.0;
        }
        Self { m }
    }

    /// A diagonal matrix; `None` if any entry is not finite.
    pub fn diagonal(d: [f64; N]) -> Option<Self> {
        let mut m = [[0.0; N]; N];
        for (r, row) in m.iter_mut().enumerate() {
            row[r] = d[r];
        }
        Self::new(m)
    }

    /// From a full matrix; `None` unless it is exactly symmetric and finite.
    ///
    /// The lower triangle is then copied from the upper one, so that even the
    /// sign of a zero is the same on both sides.
    pub fn new(m: [[f64; N]; N]) -> Option<Self> {
        for r in 0..N {
            for c in 0..N {
                if !m[r][c].is_finite() || m[r][c] != m[c][r] {
                    return None;
                }
            }
        }
        Some(Self::mirrored(m))
    }

    /// From the upper triangle, row-major (`I11 I12 … I1N I22 … INN`, the g2o
    /// order); `None` unless there are exactly [`Self::UPPER_LEN`] finite
    /// numbers.
    pub fn from_upper(upper: &[f64]) -> Option<Self> {
        if upper.len() != Self::UPPER_LEN || upper.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut m = [[0.0; N]; N];
        let mut values = upper.iter();
        for r in 0..N {
            for c in r..N {
                m[r][c] = *values.next()?;
            }
        }
        Some(Self::mirrored(m))
    }

    /// From a matrix whose upper triangle the caller has already checked to
    /// be finite (the reader does, field by field, to name the bad field).
    pub(crate) fn from_checked_upper(m: [[f64; N]; N]) -> Self {
        debug_assert!(m.iter().flatten().all(|v| v.is_finite()));
        Self::mirrored(m)
    }

    fn mirrored(mut m: [[f64; N]; N]) -> Self {
        for r in 0..N {
            for c in 0..r {
                m[r][c] = m[c][r];
            }
        }
        Self { m }
    }

    /// The full symmetric matrix.
    pub fn matrix(&self) -> &[[f64; N]; N] {
        &self.m
    }

    /// The upper triangle, row-major (the g2o order).
    pub fn upper(&self) -> impl Iterator<Item = f64> + '_ {
        (0..N).flat_map(move |r| (r..N).map(move |c| self.m[r][c]))
    }

    /// Whether a Cholesky factorisation `LLᵀ` exists with a strictly positive
    /// diagonal, i.e. whether the matrix is symmetric positive-definite.
    pub fn is_positive_definite(&self) -> bool {
        let mut l = [[0.0; N]; N];
        for j in 0..N {
            let mut d = self.m[j][j];
            for k in 0..j {
                d -= l[j][k] * l[j][k];
            }
            if !d.is_finite() || d <= 0.0 {
                return false;
            }
            let d = d.sqrt();
            l[j][j] = d;
            for i in j + 1..N {
                let mut s = self.m[i][j];
                for k in 0..j {
                    s -= l[i][k] * l[j][k];
                }
                l[i][j] = s / d;
            }
        }
        true
    }
}

impl<const N: usize> Default for Information<N> {
    fn default() -> Self {
        Self::identity()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn upper_is_mirrored_and_read_back_in_order() {
        let info = Information3::from_upper(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
        assert_eq!(
            *info.matrix(),
            [[1.0, 2.0, 3.0], [2.0, 4.0, 5.0], [3.0, 5.0, 6.0]]
        );
        assert_eq!(
            info.upper().collect::<Vec<_>>(),
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
        );
    }

    #[test]
    fn refuses_wrong_length_asymmetry_and_non_finite() {
        assert!(Information3::from_upper(&[1.0; 5]).is_none());
        assert!(Information2::from_upper(&[1.0, f64::INFINITY, 1.0]).is_none());
        assert!(Information2::new([[1.0, 0.5], [0.4, 1.0]]).is_none());
        assert!(Information2::new([[1.0, 0.5], [0.5, 1.0]]).is_some());
        assert!(Information2::diagonal([1.0, f64::NAN]).is_none());
    }

    #[test]
    fn positive_definiteness() {
        assert!(Information3::identity().is_positive_definite());
        assert!(!Information2::diagonal([1.0, 0.0])
            .unwrap()
            .is_positive_definite());
        // Eigenvalues 3 and −1.
        assert!(!Information2::new([[1.0, 2.0], [2.0, 1.0]])
            .unwrap()
            .is_positive_definite());
    }
}
