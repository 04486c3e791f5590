//! Approximate minimum degree, by faer, on the variable graph.
//!
//! We hand faer's AMD (`faer::sparse::linalg::amd::order`) the *block*
//! pattern — one row and column per variable, the upper triangle of the
//! variable graph's adjacency plus the diagonal — rather than the scalar
//! pattern of Ω. Two reasons: the block graph is 4–9× smaller (a pose–pose
//! block is nine scalars), and blocks are dense, so every ordering worth
//! having keeps a variable's scalars together anyway; ordering the block
//! graph guarantees it instead of hoping AMD's supervariable detection
//! rediscovers the blocks. Degrees are then counted in variables, as in
//! [`MinimumDegree`](super::Ordering::MinimumDegree), so the two are
//! directly comparable: AMD differs only by approximating degrees (and by
//! sending variables with more than 10·√n neighbours to the end, faer's
//! default "dense" control).
//!
//! faer returns `perm` with `perm[k]` = the variable eliminated k-th, the
//! same convention as [`scalar_permutation`](super::scalar_permutation).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::amd;
use faer::sparse::{FaerError, SymbolicSparseColMatRef};

use super::OrderingError;
use crate::symbolic::{variable_graph, GraphStructure};

pub(crate) fn approximate_minimum_degree(s: &GraphStructure) -> Result<Vec<usize>, OrderingError> {
    let n = s.num_variables();
    if n == 0 {
        return Ok(Vec::new());
    }
    let graph = variable_graph(s);
    let mut col_ptr = Vec::with_capacity(n + 1);
    let mut row_idx = Vec::new();
    col_ptr.push(0);
    for (j, neighbours) in graph.iter().enumerate() {
        // Neighbour lists are sorted, so each column's rows come out sorted.
        row_idx.extend(neighbours.iter().copied().filter(|&i| i < j));
        row_idx.push(j);
        col_ptr.push(row_idx.len());
    }
    let pattern = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
    let mut perm = vec![0usize; n];
    let mut perm_inv = vec![0usize; n];
    let mut buffer = MemBuffer::try_new(amd::order_scratch::<usize>(n, row_idx.len()))
        .map_err(|_| OrderingError::Amd(FaerError::OutOfMemory))?;
    amd::order(
        &mut perm,
        &mut perm_inv,
        pattern,
        amd::Control::default(),
        MemStack::new(&mut buffer),
    )
    .map_err(OrderingError::Amd)?;
    Ok(perm)
}
