//! The structure of L from the elimination tree, without playing the game.
//!
//! Work in *position space* (variable ids relabelled by when they are
//! eliminated). The rows of column k of L — the clique of the k-th
//! eliminated variable — are
//!
//! ```text
//! rows(k) = { u > k : u ~ k in Ω }  ∪  ⋃_{c child of k} rows(c) \ {k}
//! parent(k) = min rows(k)              (the elimination tree)
//! ```
//!
//! because eliminating c hands its whole clique, minus its parent k, on to
//! k. Each column's list is merged into its parent's exactly once, so this
//! costs O(nnz(L) log) in blocks instead of the game's O(Σ_k |rows(k)|²).

/// Column structures of L, in position space.
#[derive(Clone, Debug)]
pub(crate) struct ColumnStructure {
    /// `rows[k]`: positions `> k` of column k's off-diagonal blocks, ascending.
    pub rows: Vec<Vec<usize>>,
    /// The child of k with the most rows (k's clique contains that child's
    /// clique minus k, already complete), or `None` for a leaf.
    pub heir: Vec<Option<usize>>,
}

/// `adj[k]`: positions of k's neighbours in the variable graph (any order,
/// no duplicates needed, no self loops needed).
pub(crate) fn column_structure(adj: &[Vec<usize>]) -> ColumnStructure {
    let n = adj.len();
    let mut rows: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut heir = vec![None; n];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut mark = vec![usize::MAX; n];
    for k in 0..n {
        mark[k] = k;
        let mut col = Vec::new();
        for &u in adj[k].iter().filter(|&&u| u > k) {
            if mark[u] != k {
                mark[u] = k;
                col.push(u);
            }
        }
        let kids = std::mem::take(&mut children[k]);
        for &c in &kids {
            for &u in &rows[c] {
                if mark[u] != k {
                    mark[u] = k;
                    col.push(u);
                }
            }
        }
        col.sort_unstable();
        heir[k] = kids.iter().copied().max_by_key(|&c| rows[c].len());
        if let Some(&parent) = col.first() {
            children[parent].push(k);
        }
        rows[k] = col;
    }
    ColumnStructure { rows, heir }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn star_centre_first_makes_a_dense_factor() {
        // Position 0 is the centre of a star over 1, 2, 3.
        let adj = vec![vec![1, 2, 3], vec![0], vec![0], vec![0]];
        let cs = column_structure(&adj);
        assert_eq!(cs.rows, vec![vec![1, 2, 3], vec![2, 3], vec![3], vec![]]);
        assert_eq!(cs.heir, vec![None, Some(0), Some(1), Some(2)]);
    }

    #[test]
    fn star_centre_last_fills_nothing() {
        let adj = vec![vec![3], vec![3], vec![3], vec![0, 1, 2]];
        let cs = column_structure(&adj);
        assert_eq!(cs.rows, vec![vec![3], vec![3], vec![3], vec![]]);
        // Three children with one row each: any of them is an heir.
        assert!(cs.heir[3].is_some());
    }
}
