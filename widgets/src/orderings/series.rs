//! Exercise 7, measured: nnz(L) against problem size for each ordering, on
//! the synthetic loop, with the fitted exponent of each — the slope of the
//! least-squares line through (ln n, ln nnz(L)).
//!
//! The sweep is computed one size at a time ([`ScalingSeries::advance`]),
//! so a page can fill the plot over a few frames instead of blocking on the
//! largest size; the points are kept, so it is computed once per state.

use springs_scenes::synthetic::synthetic_loop;
use springs_solver::ordering::Ordering;
use springs_solver::OrderingError;

use super::problem::SYNTHETIC_SEED;
use super::{count_elimination, Counts};

/// The sizes of the sweep, in poses.
pub const SERIES_SIZES: [usize; 7] = [50, 100, 200, 500, 1000, 2000, 5000];

/// One size of the sweep: the counts under each compared ordering.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesPoint {
    pub poses: usize,
    /// Parallel to the orderings the series was made with.
    pub counts: Vec<Counts>,
}

/// nnz(L) against size, per ordering.
#[derive(Clone, Debug, PartialEq)]
pub struct ScalingSeries {
    orderings: Vec<Ordering>,
    sizes: Vec<usize>,
    points: Vec<SeriesPoint>,
}

impl ScalingSeries {
    /// An empty sweep over `sizes` (poses, ascending) for `orderings`.
    pub fn new(orderings: &[Ordering], sizes: &[usize]) -> Self {
        let mut sizes = sizes.to_vec();
        sizes.sort_unstable();
        sizes.dedup();
        ScalingSeries {
            orderings: orderings.to_vec(),
            sizes,
            points: Vec::new(),
        }
    }

    pub fn orderings(&self) -> &[Ordering] {
        &self.orderings
    }

    /// Every size of the sweep, computed or not.
    pub fn sizes(&self) -> &[usize] {
        &self.sizes
    }

    /// The sizes computed so far, smallest first.
    pub fn points(&self) -> &[SeriesPoint] {
        &self.points
    }

    pub fn is_complete(&self) -> bool {
        self.points.len() == self.sizes.len()
    }

    /// Computes the next size; `Ok(false)` once complete.
    pub fn advance(&mut self) -> Result<bool, OrderingError> {
        let Some(&poses) = self.sizes.get(self.points.len()) else {
            return Ok(false);
        };
        let scene = synthetic_loop(poses, SYNTHETIC_SEED);
        // A synthetic loop's graph always matches its values.
        let s = scene.graph().structure(&scene.initial).unwrap_or_default();
        let counts = self
            .orderings
            .iter()
            .map(|o| count_elimination(&s, &o.variable_order(&s)?))
            .collect::<Result<Vec<_>, _>>()?;
        self.points.push(SeriesPoint { poses, counts });
        Ok(true)
    }

    /// Computes every remaining size.
    pub fn complete(&mut self) -> Result<(), OrderingError> {
        while self.advance()? {}
        Ok(())
    }

    /// The fitted exponent `p` of nnz(L) ∝ nᵖ for ordering `k`, over the
    /// points computed so far (`None` with fewer than two).
    pub fn exponent(&self, k: usize) -> Option<f64> {
        let xy: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter_map(|p| {
                let nnz = p.counts.get(k)?.nnz_l;
                (nnz > 0 && p.poses > 0).then(|| (libm::log(p.poses as f64), libm::log(nnz as f64)))
            })
            .collect();
        fit_slope(&xy)
    }
}

/// Least-squares slope through `(x, y)` points; `None` for fewer than two
/// distinct x.
pub fn fit_slope(xy: &[(f64, f64)]) -> Option<f64> {
    if xy.len() < 2 {
        return None;
    }
    let n = xy.len() as f64;
    let mx = xy.iter().map(|p| p.0).sum::<f64>() / n;
    let my = xy.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = xy.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 1e-12).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slopes_of_power_laws() {
        let pts: Vec<(f64, f64)> = [10.0f64, 100.0, 1000.0]
            .iter()
            .map(|&n| (n.ln(), (3.0 * n * n).ln()))
            .collect();
        assert!((fit_slope(&pts).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(fit_slope(&pts[..1]), None);
        assert_eq!(fit_slope(&[(1.0, 1.0), (1.0, 2.0)]), None);
    }

    #[test]
    fn a_small_sweep_advances_one_size_at_a_time() {
        let mut s =
            ScalingSeries::new(&[Ordering::MinimumDegree, Ordering::PosesFirst], &[100, 50]);
        assert_eq!(s.sizes(), &[50, 100]);
        assert_eq!(s.exponent(0), None);
        assert!(s.advance().unwrap());
        assert!(s.advance().unwrap());
        assert!(!s.advance().unwrap());
        assert!(s.is_complete());
        let md = s.exponent(0).unwrap();
        let pf = s.exponent(1).unwrap();
        assert!(md > 0.8 && md < 1.3, "{md}");
        assert!(pf > md, "{pf} vs {md}");
        assert_eq!(s.exponent(7), None);
    }
}
