//! From a variable order to a permutation of the stacked tangent vector.
//!
//! In the natural layout variable v's scalars sit at
//! `offset(v) .. offset(v) + dim(v)` with `offset(v) = Σ_{u<v} dim(u)`
//! ([`GraphStructure::offsets`]). Expanding an order keeps each variable's
//! scalars together and in their own order.
//!
//! **Convention (faer's "forward" array).** `perm[k]` is the natural scalar
//! index eliminated k-th, i.e. the permuted matrix is
//! `A'[k][l] = A[perm[k]][perm[l]]`. That is what faer expects as the
//! forward array of `SymmetricOrdering::Custom(PermRef)`: its symbolic
//! Cholesky copies `(fwd, inv)` verbatim and permutes with
//! `new_index = inv[old_index]` (`permute_self_adjoint_to_unsorted` in
//! faer 0.24's `sparse/utils.rs`), so `fwd[new] = old`. Build the `PermRef`
//! with `PermRef::new_checked(&perm, &inverse_permutation(&perm), n)`.

use crate::symbolic::GraphStructure;

/// Expands a variable order (first eliminated first) to a scalar
/// permutation: `perm[k]` = natural scalar index eliminated k-th.
///
/// # Panics
/// If `order` names an id `≥ n` — orders from
/// [`Ordering::variable_order`](super::Ordering::variable_order) never do.
pub fn scalar_permutation(order: &[usize], s: &GraphStructure) -> Vec<usize> {
    let offsets = s.offsets();
    let mut perm = Vec::with_capacity(s.total_dim());
    for &v in order {
        let at = offsets[v];
        perm.extend(at..at + s.dim(v));
    }
    perm
}

/// The inverse of a permutation: `inv[perm[k]] = k`.
///
/// # Panics
/// If `perm` is not a permutation of `0..perm.len()`.
pub fn inverse_permutation(perm: &[usize]) -> Vec<usize> {
    let mut inv = vec![usize::MAX; perm.len()];
    for (k, &p) in perm.iter().enumerate() {
        assert!(inv[p] == usize::MAX, "{p} appears twice in the permutation");
        inv[p] = k;
    }
    inv
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Key;

    #[test]
    fn expands_blocks_at_their_natural_offsets() {
        // x0 (3), m0 (2), y0 (1): offsets 0, 3, 5.
        let s = GraphStructure {
            keys: vec![Key::Pose(0), Key::Landmark(0), Key::Scalar(0)],
            factors: vec![],
        };
        assert_eq!(scalar_permutation(&[1, 2, 0], &s), vec![3, 4, 5, 0, 1, 2]);
        let perm = scalar_permutation(&[2, 0, 1], &s);
        assert_eq!(perm, vec![5, 0, 1, 2, 3, 4]);
        assert_eq!(inverse_permutation(&perm), vec![1, 2, 3, 4, 5, 0]);
    }
}
