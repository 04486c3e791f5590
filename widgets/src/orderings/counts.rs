//! What an order costs, without storing L: nnz(L), fill edges and flops in
//! O(nnz(L)) time and O(n + nnz(Ω)) memory.
//!
//! [`eliminate`](springs_solver::symbolic::eliminate) keeps every column of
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
//! The same conventions as `eliminate`; the tests check that both agree.

use springs_solver::ordering::validate_permutation;
use springs_solver::symbolic::GraphStructure;
use springs_solver::OrderingError;

/// The cost of eliminating in one order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    pub nnz_omega: usize,
    pub nnz_l: usize,
    pub fill_edges: usize,
    pub flops: u64,
    /// N, the total scalar dimension.
    pub total_dim: usize,
}

impl Counts {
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
pub fn count_elimination(s: &GraphStructure, order: &[usize]) -> Result<Counts, OrderingError> {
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
    Ok(Counts {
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
    use springs_scenes::presets;
    use springs_scenes::synthetic::synthetic_loop;
    use springs_solver::ordering::Ordering;
    use springs_solver::symbolic::eliminate;

    #[test]
    fn agrees_with_the_elimination_game() {
        let scenes = [
            presets::hub(),
            presets::loop_graph(),
            presets::chain(7),
            synthetic_loop(120, 3),
        ];
        for scene in &scenes {
            let s = scene.graph().structure(&scene.initial).unwrap();
            for o in Ordering::PRESETS {
                let order = o.variable_order(&s).unwrap();
                let e = eliminate(&s, &order);
                let c = count_elimination(&s, &order).unwrap();
                assert_eq!(
                    (c.nnz_omega, c.nnz_l, c.fill_edges, c.flops),
                    (e.nnz_omega, e.nnz_l, e.fill_edges, e.flops),
                    "{} under {}",
                    scene.name,
                    o.name()
                );
                assert_eq!(c.density(), e.density());
            }
        }
    }

    #[test]
    fn refuses_what_is_not_a_permutation() {
        let scene = presets::hub();
        let s = scene.graph().structure(&scene.initial).unwrap();
        assert!(count_elimination(&s, &[0, 1]).is_err());
        let empty = GraphStructure::default();
        assert_eq!(count_elimination(&empty, &[]).unwrap(), Counts::default());
    }
}
