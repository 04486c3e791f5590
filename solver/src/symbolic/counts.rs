//! What an order costs, without storing L: nnz(L), fill edges and flops in
//! O(nnz(L)) time and O(n + nnz(Ω)) memory.
//!
//! [`eliminate`](super::eliminate) keeps every column of
//! L and the creator of every fill edge — what the Sparsity Scope needs to
//! animate the game, but 30 million block entries for the 5,000-pose loop
//! under a poses-first order. The size sweep of exercise 7 only needs the
//! counts, so it walks the elimination tree instead (Liu's row-subtree
//! method): row i of L is the union of the etree paths from each j < i
//! adjacent to i up to i, so marking those paths visits each nonzero once.
//!
//! ```text
//! w_j      = Σ dim(i) over the rows i of block column j
//! nnz(L)   = Σ_j  d_j(d_j+1)/2 + d_j·w_j
//! flops    = Σ_j  Σ_{t=1..d_j} (t + w_j)²
//! fill     = (off-diagonal blocks of L) − (edges of Ω)
//! ```
//!
//! The same conventions as `eliminate`; the tests check that both agree
//! (here on random graphs, in springs-widgets on every preset).

use super::GraphStructure;
use crate::ordering::{validate_permutation, OrderingError};

/// The cost of eliminating in one order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct EliminationCounts {
    pub nnz_omega: usize,
    pub nnz_l: usize,
    pub fill_edges: usize,
    pub flops: u64,
    /// N, the total scalar dimension.
    pub total_dim: usize,
}

impl EliminationCounts {
    /// nnz(L) over a dense lower triangle, N(N+1)/2 (0 with no scalars).
    pub fn density(&self) -> f64 {
        let n = self.total_dim as f64;
        if self.total_dim == 0 {
            0.0
        } else {
            self.nnz_l as f64 / (n * (n + 1.0) / 2.0)
        }
    }
}

/// The counts of eliminating `s` in `order` (variable ids, first first).
pub fn count_elimination(
    s: &GraphStructure,
    order: &[usize],
) -> Result<EliminationCounts, OrderingError> {
    s.validate()?;
    let n = s.num_variables();
    validate_permutation(order, n)?;
    let mut position = vec![0usize; n];
    for (k, &v) in order.iter().enumerate() {
        position[v] = k;
    }
    let dim: Vec<usize> = order.iter().map(|&v| s.dim(v)).collect();

    // Lower adjacency by position: for each i, the j < i joined to it.
    let mut lower: Vec<Vec<usize>> = vec![Vec::new(); n];
    for ids in &s.factors {
        for (a, &u) in ids.iter().enumerate() {
            for &v in &ids[a + 1..] {
                let (pu, pv) = (position[u], position[v]);
                if pu != pv {
                    lower[pu.max(pv)].push(pu.min(pv));
                }
            }
        }
    }
    let mut edges = 0usize;
    let mut nnz_omega: usize = dim.iter().map(|d| d * (d + 1) / 2).sum();
    for (i, list) in lower.iter_mut().enumerate() {
        list.sort_unstable();
        list.dedup();
        edges += list.len();
        nnz_omega += list.iter().map(|&j| dim[i] * dim[j]).sum::<usize>();
    }

    // Elimination tree, with path compression through `ancestor`.
    const NONE: usize = usize::MAX;
    let mut parent = vec![NONE; n];
    let mut ancestor = vec![NONE; n];
    for (i, list) in lower.iter().enumerate() {
        for &j in list {
            let mut k = j;
            while ancestor[k] != NONE && ancestor[k] != i {
                let next = ancestor[k];
                ancestor[k] = i;
                k = next;
            }
            if ancestor[k] == NONE {
                ancestor[k] = i;
                parent[k] = i;
            }
        }
    }

    // Row subtrees: each nonzero L(i, k), k < i, is visited once.
    let mut mark = vec![NONE; n];
    let mut width = vec![0usize; n];
    let mut blocks = 0usize;
    for (i, list) in lower.iter().enumerate() {
        mark[i] = i;
        for &j in list {
            let mut k = j;
            while k != NONE && mark[k] != i {
                mark[k] = i;
                width[k] += dim[i];
                blocks += 1;
                k = parent[k];
            }
        }
    }

    let mut nnz_l = 0usize;
    let mut flops = 0u64;
    for (&d, &w) in dim.iter().zip(&width) {
        nnz_l += d * (d + 1) / 2 + d * w;
        flops += (1..=d).map(|t| ((t + w) as u64).pow(2)).sum::<u64>();
    }
    Ok(EliminationCounts {
        nnz_omega,
        nnz_l,
        fill_edges: blocks - edges,
        flops,
        total_dim: s.total_dim(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Key;

    /// The chapter's hub, by hand: an 8-pose ring (odometry and the closing
    /// edge x₇–x₀, a prior on x₀) and one landmark seen by every pose.
    fn hub() -> GraphStructure {
        let mut keys: Vec<Key> = (0..8).map(Key::Pose).collect();
        keys.push(Key::Landmark(0));
        let mut factors = vec![vec![0]];
        factors.extend((0..8).map(|i| vec![i, (i + 1) % 8]));
        factors.extend((0..8).map(|i| vec![i, 8]));
        GraphStructure { keys, factors }
    }

    #[test]
    fn the_hub_on_paper() {
        let s = hub();
        // Landmark first: the eight poses become a clique — L is dense,
        // 26·27/2 = 351, and the 28 pose pairs less the 8 ring edges are fill.
        let first = count_elimination(&s, &[8, 0, 1, 2, 3, 4, 5, 6, 7]).unwrap();
        assert_eq!(
            (first.nnz_l, first.fill_edges, first.total_dim),
            (351, 20, 26)
        );
        assert_eq!(first.density(), 1.0);
        // Landmark last: eliminating x₀ … x₄ joins each to x₇ (5 fill edges);
        // x₅'s neighbours x₆, x₇ are already joined.
        let last = count_elimination(&s, &[0, 1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        assert_eq!((last.nnz_l, last.fill_edges), (216, 5));
        // nnz(Ω): 9 diagonal blocks (8·6 + 3) and 16 off-diagonal (8·9 + 8·6).
        assert_eq!(last.nnz_omega, 48 + 3 + 72 + 48);
    }

    #[test]
    fn refuses_what_is_not_a_permutation() {
        let s = hub();
        assert!(count_elimination(&s, &[0, 1]).is_err());
        assert!(count_elimination(&s, &[0, 0, 1, 2, 3, 4, 5, 6, 7]).is_err());
        let bad = GraphStructure {
            keys: vec![Key::Pose(0)],
            factors: vec![vec![0, 3]],
        };
        assert!(count_elimination(&bad, &[0]).is_err());
        let empty = GraphStructure::default();
        assert_eq!(
            count_elimination(&empty, &[]).unwrap(),
            EliminationCounts::default()
        );
    }
}
