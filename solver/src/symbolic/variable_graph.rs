//! The variable graph: the block sparsity pattern of Ω, read off the factors.
//!
//! From the assembly rule Ω = Σ_k J_kᵀ J_k, factor k writes into block
//! (a, c) only when it touches both a and c, so
//!
//! ```text
//! Ω[a][c] ≠ 0  ⇔  some factor touches both a and c     (a ≠ c)
//! ```
//!
//! — the adjacency matrix of the graph, with blocks instead of bits (the
//! chapter's "Ω is a picture of the graph"; exercise 2 asks for the proof).
//! A factor touching k variables contributes the k(k−1)/2 pairs among them;
//! unary factors (priors) add only to diagonal blocks.
//!
//! Counting scalar entries of Ω's lower triangle with every block dense:
//!
//! ```text
//! nnz(Ω) = Σ_v d_v(d_v+1)/2  +  Σ_{edges a–c} d_a·d_c
//! ```
//!
//! Every variable's diagonal block is counted, touched or not: it is stored
//! by a Cholesky factorization either way.

use super::GraphStructure;

/// Sorted, duplicate-free neighbour lists of the variable graph (no self
/// loops), one per variable id.
///
/// # Panics
/// If a factor names an id `≥ n`; call [`GraphStructure::validate`] first on
/// structures that come from outside.
pub fn variable_graph(s: &GraphStructure) -> Vec<Vec<usize>> {
    let n = s.num_variables();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut ids: Vec<usize> = Vec::new();
    for factor in &s.factors {
        ids.clear();
        ids.extend_from_slice(factor);
        ids.sort_unstable();
        ids.dedup();
        for (i, &a) in ids.iter().enumerate() {
            for &c in &ids[i + 1..] {
                adj[a].push(c);
                adj[c].push(a);
            }
        }
    }
    for list in &mut adj {
        list.sort_unstable();
        list.dedup();
    }
    adj
}

/// Nonzeros of Ω's lower triangle in scalar entries, diagonal included,
/// blocks dense, given the variable graph of `s`.
pub(crate) fn nnz_omega_of(s: &GraphStructure, graph: &[Vec<usize>]) -> usize {
    let mut nnz = 0;
    for (a, neighbours) in graph.iter().enumerate() {
        let da = s.dim(a);
        nnz += da * (da + 1) / 2;
        nnz += neighbours
            .iter()
            .filter(|&&c| c < a)
            .map(|&c| da * s.dim(c))
            .sum::<usize>();
    }
    nnz
}

/// Nonzeros of Ω's lower triangle in scalar entries (see the module doc).
///
/// # Panics
/// If a factor names an id `≥ n` (see [`variable_graph`]).
pub fn nnz_omega(s: &GraphStructure) -> usize {
    nnz_omega_of(s, &variable_graph(s))
}
