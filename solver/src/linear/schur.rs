//! `schur_marginalize` — eliminating the map block (Thrun's EIF_reduce):
//!
//! ```text
//! Ω̃ = Ω_xx − Ω_xm Ω_mm⁻¹ Ω_mx,    b̃ = b_x − Ω_xm Ω_mm⁻¹ b_m,
//! Δ_m = −Ω_mm⁻¹ (b_m + Ω_mx Δ_x)             (EIF_solve's back-substitution)
//! ```
//!
//! When the eliminated variables never share a factor (landmarks: no factor
//! touches two of them), Ω_mm is block diagonal and the update is local: a
//! landmark seen from poses i, j, k adds a block to every pair among
//! {i, j, k} — it clique-connects its observers. That is the only case
//! supported here; it costs O(Σ_{m ∈ M} deg(m)²).

use std::collections::BTreeMap;

use nalgebra::DMatrix;

use super::{FactorizeError, NormalEquations, OmegaPattern, ScalarOrdering, SparseCholesky};
use crate::error::SolverError;
use crate::ordering::{scalar_permutation, Ordering};
use crate::symbolic::GraphStructure;
use crate::variables::{BlockIndex, Key};

/// Dense blocks keyed by (row variable, column variable).
pub type BlockMap = BTreeMap<(usize, usize), DMatrix<f64>>;

/// The reduced system over the kept variables, and what is needed to
/// recover the eliminated ones.
#[derive(Clone, Debug)]
pub struct SchurComplement {
    /// Kept variable ids, increasing; reduced blocks follow this order.
    pub keep: Vec<usize>,
    /// Their keys, in the same order.
    pub keep_keys: Vec<Key>,
    /// Eliminated variable ids, increasing.
    pub eliminated: Vec<usize>,
    /// Offsets of the kept variables inside the reduced vector.
    pub reduced_index: BlockIndex,
    /// Upper blocks `Ω̃[a][c]` (a ≤ c, positions in `keep`).
    pub omega: BlockMap,
    pub b: Vec<f64>,
    /// For each eliminated variable: Ω_mm⁻¹, b_m and its blocks Ω_mx.
    pub(crate) victims: Vec<Victim>,
}

#[derive(Clone, Debug)]
pub(crate) struct Victim {
    var: usize,
    inv: DMatrix<f64>,
    b: DMatrix<f64>,
    /// (kept position, Ω_mx block: dim(m) × dim(x)).
    links: Vec<(usize, DMatrix<f64>)>,
}

/// Block view of Ω: `block(a, c)` for variable ids, read from the pattern.
fn blocks(pattern: &OmegaPattern, normal: &NormalEquations) -> BlockMap {
    let index = pattern.index();
    let n = pattern.dim();
    let mut owner = vec![0usize; n];
    for v in 0..index.num_variables() {
        for k in 0..index.dim(v) {
            owner[index.offset(v) + k] = v;
        }
    }
    let mut out = BlockMap::new();
    for c in 0..n {
        for s in pattern.col_ptr()[c]..pattern.col_ptr()[c + 1] {
            let r = pattern.row_idx()[s];
            let (va, vc) = (owner[r], owner[c]);
            let (pa, pc) = (r - index.offset(va), c - index.offset(vc));
            let block = out
                .entry((va, vc))
                .or_insert_with(|| DMatrix::zeros(index.dim(va), index.dim(vc)));
            block[(pa, pc)] = normal.omega[s];
            if va == vc {
                block[(pc, pa)] = normal.omega[s];
            }
        }
    }
    out
}

/// Eliminates the variables `eliminate` (ids) from `Ω Δ = −b`.
pub fn schur_marginalize(
    structure: &GraphStructure,
    pattern: &OmegaPattern,
    normal: &NormalEquations,
    eliminate: &[usize],
) -> Result<SchurComplement, SolverError> {
    let n_vars = structure.num_variables();
    let mut gone = vec![false; n_vars];
    for &m in eliminate {
        gone[m] = true;
    }
    let keep: Vec<usize> = (0..n_vars).filter(|&v| !gone[v]).collect();
    let eliminated: Vec<usize> = (0..n_vars).filter(|&v| gone[v]).collect();
    let mut position = vec![usize::MAX; n_vars];
    for (p, &v) in keep.iter().enumerate() {
        position[v] = p;
    }
    let keep_keys: Vec<_> = keep.iter().map(|&v| structure.keys[v]).collect();
    let reduced_index = BlockIndex::natural(&keep_keys);
    let index = pattern.index();
    let all = blocks(pattern, normal);

    let mut omega = BlockMap::new();
    let mut victims: Vec<Victim> = eliminated
        .iter()
        .map(|&m| Victim {
            var: m,
            inv: DMatrix::zeros(0, 0),
            b: DMatrix::from_fn(index.dim(m), 1, |r, _| normal.b[index.offset(m) + r]),
            links: Vec::new(),
        })
        .collect();
    // Inserted one by one: `collect` into a BTreeMap sorts first, one more
    // copy of the stable sort in the figures' wasm (crate::sort).
    let mut victim_of: BTreeMap<usize, usize> = BTreeMap::new();
    for (i, &m) in eliminated.iter().enumerate() {
        victim_of.insert(m, i);
    }
    for (&(a, c), block) in &all {
        match (gone[a], gone[c]) {
            (false, false) => {
                omega.insert((position[a], position[c]), block.clone());
            }
            (true, true) if a != c => {
                return Err(SolverError::Ordering {
                    message: format!(
                        "{} and {} share a factor, so Ω_mm is not block diagonal; \
                         eliminate variables that never meet",
                        structure.keys[a], structure.keys[c]
                    ),
                });
            }
            (true, true) => {
                let v = &mut victims[victim_of[&a]];
                v.inv = block
                    .clone()
                    .cholesky()
                    .ok_or(SolverError::Singular {
                        key: structure.keys[a],
                        component: 0,
                    })?
                    .inverse();
            }
            (true, false) => victims[victim_of[&a]]
                .links
                .push((position[c], block.clone())),
            (false, true) => victims[victim_of[&c]]
                .links
                .push((position[a], block.transpose())),
        }
    }

    let mut b: Vec<f64> = keep
        .iter()
        .flat_map(|&v| (0..index.dim(v)).map(move |k| (v, k)))
        .map(|(v, k)| normal.b[index.offset(v) + k])
        .collect();
    for v in &victims {
        // K_x = Ω_xm Ω_mm⁻¹ for each observer x.
        let ks: Vec<(usize, DMatrix<f64>)> = v
            .links
            .iter()
            .map(|(p, omx)| (*p, omx.transpose() * &v.inv))
            .collect();
        for (i, (pi, ki)) in ks.iter().enumerate() {
            let db = ki * &v.b;
            let o = reduced_index.offset(*pi);
            for r in 0..db.nrows() {
                b[o + r] -= db[(r, 0)];
            }
            for (j, (pj, kj)) in ks.iter().enumerate().skip(i) {
                let update = if pi <= pj {
                    ki * &v.links[j].1
                } else {
                    kj * &v.links[i].1
                };
                let key = ((*pi).min(*pj), (*pi).max(*pj));
                let entry = omega.entry(key).or_insert_with(|| {
                    DMatrix::zeros(reduced_index.dim(key.0), reduced_index.dim(key.1))
                });
                *entry -= update;
            }
        }
    }
    Ok(SchurComplement {
        keep,
        keep_keys,
        eliminated,
        reduced_index,
        omega,
        b,
        victims,
    })
}

impl SchurComplement {
    /// Ω̃ as a dense symmetric matrix.
    pub fn omega_dense(&self) -> DMatrix<f64> {
        let n = self.reduced_index.total();
        let mut m = DMatrix::zeros(n, n);
        for (&(a, c), block) in &self.omega {
            let (oa, oc) = (self.reduced_index.offset(a), self.reduced_index.offset(c));
            m.view_mut((oa, oc), block.shape()).copy_from(block);
            if a != c {
                m.view_mut((oc, oa), (block.ncols(), block.nrows()))
                    .copy_from(&block.transpose());
            }
        }
        m
    }

    /// Solves the reduced system `Ω̃ Δ_x = −b̃` with the same sparse
    /// Cholesky as the full system: Ω̃'s blocks become a pattern (one binary
    /// factor per off-diagonal block), ordered by approximate minimum degree.
    pub fn solve_reduced(&self) -> Result<Vec<f64>, SolverError> {
        let mut factors: Vec<Vec<usize>> = (0..self.keep.len()).map(|p| vec![p]).collect();
        factors.extend(
            self.omega
                .keys()
                .filter(|(a, c)| a != c)
                .map(|&(a, c)| vec![a, c]),
        );
        let structure = GraphStructure {
            keys: self.keep_keys.clone(),
            factors,
        };
        let pattern = OmegaPattern::new(&structure);
        let order =
            Ordering::Amd
                .variable_order(&structure)
                .map_err(|e| SolverError::Ordering {
                    message: e.to_string(),
                })?;
        let ordering = ScalarOrdering::Custom(scalar_permutation(&order, &structure));
        let mut cholesky =
            SparseCholesky::analyze(&pattern, &ordering).map_err(|e| self.singular(e))?;

        // Ω̃'s upper triangle into the pattern's slots (a block Ω̃ lacks,
        // only ever a diagonal one, stays zero and fails the factorization).
        let owner = self.reduced_index.owners();
        let (col_ptr, row_idx) = (pattern.col_ptr(), pattern.row_idx());
        let mut values = vec![0.0; pattern.nnz()];
        for (gc, &c) in owner.iter().enumerate() {
            let col = gc - self.reduced_index.offset(c);
            for k in col_ptr[gc]..col_ptr[gc + 1] {
                let (gr, a) = (row_idx[k], owner[row_idx[k]]);
                if let Some(block) = self.omega.get(&(a, c)) {
                    values[k] = block[(gr - self.reduced_index.offset(a), col)];
                }
            }
        }
        cholesky
            .factorize(&pattern, &values)
            .map_err(|e| self.singular(e))?;
        let mut x: Vec<f64> = self.b.iter().map(|v| -v).collect();
        cholesky.solve_in_place(&mut x);
        Ok(x)
    }

    /// A factorization failure of Ω̃, named by the kept variable it hit.
    fn singular(&self, e: FactorizeError) -> SolverError {
        match e {
            FactorizeError::OutOfMemory => SolverError::OutOfMemory,
            FactorizeError::NotPositiveDefinite { scalar } => {
                let p = self.reduced_index.owners()[scalar];
                SolverError::Singular {
                    key: self.keep_keys[p],
                    component: scalar - self.reduced_index.offset(p),
                }
            }
        }
    }

    /// Full step in the natural layout of `index`: Δ_x from the reduced
    /// solve, Δ_m by back-substitution.
    pub fn back_substitute(&self, delta_x: &[f64], index: &BlockIndex) -> Vec<f64> {
        let mut delta = vec![0.0; index.total()];
        for (p, &v) in self.keep.iter().enumerate() {
            let (o, d) = (self.reduced_index.offset(p), self.reduced_index.dim(p));
            delta[index.offset(v)..index.offset(v) + d].copy_from_slice(&delta_x[o..o + d]);
        }
        for v in &self.victims {
            let mut rhs = v.b.clone();
            for (p, omx) in &v.links {
                let o = self.reduced_index.offset(*p);
                let dx = DMatrix::from_column_slice(omx.ncols(), 1, &delta_x[o..o + omx.ncols()]);
                rhs += omx * dx;
            }
            let dm = -(&v.inv * rhs);
            let o = index.offset(v.var);
            for r in 0..dm.nrows() {
                delta[o + r] = dm[(r, 0)];
            }
        }
        delta
    }

    /// Reduce, solve and back-substitute: the whole EIF_reduce + EIF_solve.
    pub fn solve(&self, index: &BlockIndex) -> Result<Vec<f64>, SolverError> {
        Ok(self.back_substitute(&self.solve_reduced()?, index))
    }
}
