//! A sparse symmetric system over 3-scalar blocks, with the solver's own
//! pattern and sparse Cholesky: the Gauss–Newton steps of the refinement
//! and the certificate matrix are both assembled into one.

use crate::linear::{FactorizeError, OmegaPattern, ScalarOrdering, SparseCholesky};
use crate::ordering::{scalar_permutation, Ordering};
use crate::symbolic::GraphStructure;
use crate::variables::Key;

use super::CertifyError;

pub(crate) struct SparseSystem {
    pattern: OmegaPattern,
    cholesky: SparseCholesky,
    /// Ω's values in the pattern's slots (upper triangle).
    pub values: Vec<f64>,
}

impl SparseSystem {
    /// `blocks` variables of 3 scalars; `pairs[k]` are the blocks factor k
    /// couples (its local 6×6 lands through [`add_pair`](Self::add_pair)).
    pub fn new(
        blocks: usize,
        pairs: impl Iterator<Item = [usize; 2]>,
    ) -> Result<Self, CertifyError> {
        let structure = GraphStructure {
            keys: (0..blocks).map(Key::Pose).collect(),
            factors: pairs.map(|p| p.to_vec()).collect(),
        };
        let order = Ordering::Amd
            .variable_order(&structure)
            .map_err(|_| CertifyError::OutOfMemory)?;
        let perm = ScalarOrdering::Custom(scalar_permutation(&order, &structure));
        let pattern = OmegaPattern::new(&structure);
        let cholesky =
            SparseCholesky::analyze(&pattern, &perm).map_err(|_| CertifyError::OutOfMemory)?;
        Ok(SparseSystem {
            values: vec![0.0; pattern.nnz()],
            pattern,
            cholesky,
        })
    }

    pub fn dim(&self) -> usize {
        self.pattern.dim()
    }

    pub fn clear(&mut self) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
    }

    /// Adds factor k's local symmetric 6×6 `h` (scalars of `pairs[k][0]`
    /// first), upper triangle through the pattern's precomputed slots.
    #[inline]
    pub fn add_pair(&mut self, k: usize, h: &[[f64; 6]; 6]) {
        let layout = self.pattern.layout(k);
        let swapped = layout.block[0] == 1;
        let local = |p: usize| if swapped { (p + 3) % 6 } else { p };
        let slots = self.pattern.factor_slots(k);
        let mut s = 0;
        for l2 in 0..6 {
            for l1 in 0..=l2 {
                self.values[slots[s] as usize] += h[local(l1)][local(l2)];
                s += 1;
            }
        }
    }

    /// The slot of entry (r, c) of the upper triangle (either order);
    /// `None` outside the pattern.
    pub fn slot(&self, r: usize, c: usize) -> Option<usize> {
        let (r, c) = if r <= c { (r, c) } else { (c, r) };
        let (start, end) = (self.pattern.col_ptr()[c], self.pattern.col_ptr()[c + 1]);
        let rows = &self.pattern.row_idx()[start..end];
        rows.binary_search(&r).ok().map(|k| start + k)
    }

    /// Adds `v` at (r, c) and, implicitly, (c, r): call once per pair.
    pub fn add(&mut self, r: usize, c: usize, v: f64) {
        if let Some(s) = self.slot(r, c) {
            self.values[s] += v;
        }
    }

    pub fn add_diagonal(&mut self, scalar: usize, v: f64) {
        self.values[self.pattern.diagonal_slots()[scalar]] += v;
    }

    pub fn diagonal(&self, scalar: usize) -> f64 {
        self.values[self.pattern.diagonal_slots()[scalar]]
    }

    pub fn max_diagonal(&self) -> f64 {
        self.pattern
            .diagonal_slots()
            .iter()
            .map(|&s| self.values[s])
            .fold(0.0, f64::max)
    }

    pub fn factorize(&mut self) -> Result<(), FactorizeError> {
        self.cholesky.factorize(&self.pattern, &self.values)
    }

    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        self.cholesky.solve_in_place(rhs);
    }

    /// `y = A x` with the stored symmetric matrix.
    pub fn multiply(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        let (col_ptr, row_idx) = (self.pattern.col_ptr(), self.pattern.row_idx());
        for c in 0..self.dim() {
            let slots = col_ptr[c]..col_ptr[c + 1];
            for (&r, &v) in row_idx[slots.clone()].iter().zip(&self.values[slots]) {
                y[r] += v * x[c];
                if r != c {
                    y[c] += v * x[r];
                }
            }
        }
    }
}
