//! The symbolic half of re-eliminating the top of the tree: a constrained
//! minimum-degree ordering of the affected variables, and the cliques that
//! ordering makes.
//!
//! The graph ordered here is the removed top's: its factors and, for every
//! orphaned subtree, a clique over the orphan's separator (its cached
//! separator factor joins all of them). Each variable carries a *group*;
//! the ordering eliminates every variable of a lower group before any of a
//! higher one, and within a group the least scalar degree first (ties by
//! lowest local id) — the exact game of
//! [`Ordering::MinimumDegree`](crate::ordering::Ordering::MinimumDegree)
//! with the newest variables held back, so they end in the root.
//!
//! Cliques: in reverse elimination order, a variable j whose column of L is
//! exactly its parent p's column plus p (`col(j) = {p} ∪ col(p)`, p the
//! first of col(j) to be eliminated) joins p's clique as its new first
//! frontal, provided no other variable has joined it there already;
//! otherwise it starts a clique whose separator is col(j). Each clique's
//! frontal triangle and separator block are then structurally full, so the
//! cliques hold exactly nnz(L).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::symbolic::elimination_graph::merge_clique;

/// One clique of the new top: local ids.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct NewClique {
    /// Frontal variables in elimination order.
    pub frontals: Vec<usize>,
    /// Separator variables, in elimination order.
    pub separator: Vec<usize>,
    /// Index of the parent among the new cliques.
    pub parent: Option<usize>,
}

/// The ordering and the cliques of the re-eliminated part.
#[derive(Clone, Debug)]
pub(crate) struct TopElimination {
    /// `position[local]` in `order`.
    pub position: Vec<usize>,
    /// Parents before children (children are created after their parent).
    pub cliques: Vec<NewClique>,
    /// The new clique holding each local variable as a frontal.
    pub clique_of: Vec<usize>,
}

/// Orders and groups `n` local variables joined by `factors` (each a list
/// of local ids; a factor joins all of its ids pairwise), `weight` their
/// dimensions, `group` their constraint groups.
pub(crate) fn eliminate_top(
    n: usize,
    factors: &[&[usize]],
    weight: &[usize],
    group: &[u8],
) -> TopElimination {
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for ids in factors {
        for (a, &u) in ids.iter().enumerate() {
            for &v in &ids[a + 1..] {
                if u != v {
                    adj[u].push(v);
                    adj[v].push(u);
                }
            }
        }
    }
    for list in &mut adj {
        list.sort_unstable();
        list.dedup();
    }
    let mut game = Game::new(adj, weight);
    let mut heap: BinaryHeap<Reverse<(u8, usize, usize)>> = (0..n)
        .map(|v| Reverse((group[v], game.weighted_degree(v), v)))
        .collect();
    let mut order = Vec::with_capacity(n);
    let mut columns: Vec<Vec<usize>> = vec![Vec::new(); n];
    while let Some(Reverse((_, degree, v))) = heap.pop() {
        if game.is_eliminated(v) || game.weighted_degree(v) != degree {
            continue;
        }
        let column = game.eliminate(v);
        for &u in &column {
            heap.push(Reverse((group[u], game.weighted_degree(u), u)));
        }
        columns[v] = column;
        order.push(v);
    }
    let mut position = vec![0; n];
    for (k, &v) in order.iter().enumerate() {
        position[v] = k;
    }
    for col in &mut columns {
        col.sort_unstable_by_key(|&u| position[u]);
    }

    let mut cliques: Vec<NewClique> = Vec::new();
    let mut clique_of = vec![usize::MAX; n];
    // Frontals are gathered last-eliminated first and reversed at the end.
    for &j in order.iter().rev() {
        let col = &columns[j];
        let joined = col.first().and_then(|&p| {
            let c = clique_of[p];
            let first_frontal = *cliques[c].frontals.last()?;
            let fits = first_frontal == p
                && col.len() == columns[p].len() + 1
                && col[1..] == columns[p][..];
            fits.then_some(c)
        });
        match joined {
            Some(c) => {
                cliques[c].frontals.push(j);
                clique_of[j] = c;
            }
            None => {
                let parent = col.first().map(|&p| clique_of[p]);
                clique_of[j] = cliques.len();
                cliques.push(NewClique {
                    frontals: vec![j],
                    separator: col.clone(),
                    parent,
                });
            }
        }
    }
    for c in &mut cliques {
        c.frontals.reverse();
    }
    TopElimination {
        position,
        cliques,
        clique_of,
    }
}

/// The elimination game on sorted neighbour lists, keeping each vertex's
/// degree in scalars: [`EliminationGraph`](crate::symbolic) without the fill
/// bookkeeping, which the top's re-elimination never reads.
struct Game<'a> {
    adj: Vec<Vec<usize>>,
    weight: &'a [usize],
    weighted_degree: Vec<usize>,
    eliminated: Vec<bool>,
    scratch: Vec<usize>,
}

impl<'a> Game<'a> {
    fn new(adj: Vec<Vec<usize>>, weight: &'a [usize]) -> Self {
        let weighted_degree = adj
            .iter()
            .map(|list| list.iter().map(|&u| weight[u]).sum())
            .collect();
        let eliminated = vec![false; adj.len()];
        Game {
            adj,
            weight,
            weighted_degree,
            eliminated,
            scratch: Vec::new(),
        }
    }

    fn weighted_degree(&self, v: usize) -> usize {
        self.weighted_degree[v]
    }

    fn is_eliminated(&self, v: usize) -> bool {
        self.eliminated[v]
    }

    /// Eliminates `v`, making its live neighbours a clique; returns them
    /// (sorted by id): the rows of v's column of L.
    fn eliminate(&mut self, v: usize) -> Vec<usize> {
        self.eliminated[v] = true;
        let column = std::mem::take(&mut self.adj[v]);
        for &u in &column {
            let old = std::mem::take(&mut self.adj[u]);
            self.weighted_degree[u] -= self.weight[v];
            let (weight, degree) = (self.weight, &mut self.weighted_degree[u]);
            merge_clique(
                &old,
                &column,
                (v, u),
                |&x| x,
                &mut self.scratch,
                |w| {
                    *degree += weight[w];
                    w
                },
            );
            self.adj[u] = std::mem::replace(&mut self.scratch, old);
        }
        column
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chain_is_a_path_of_cliques_and_groups_hold_the_newest_back() {
        // 0 – 1 – 2 – 3, all dimension 3: eliminating from the ends fills
        // nothing. 2's column {3} is 3's plus 3, so 2 joins the root; 1's
        // column {2} is not the root's {2, 3}, so 1 (and then 0) hang below.
        let f: Vec<Vec<usize>> = vec![vec![0, 1], vec![1, 2], vec![2, 3]];
        let refs: Vec<&[usize]> = f.iter().map(Vec::as_slice).collect();
        let top = eliminate_top(4, &refs, &[3; 4], &[0, 0, 0, 1]);
        // Min degree takes the end 0 first, then 1, 2 (ties by id); the
        // held-back 3 is last.
        assert_eq!(top.position, vec![0, 1, 2, 3]);
        let shape: Vec<(Vec<usize>, Vec<usize>, Option<usize>)> = top
            .cliques
            .iter()
            .map(|c| (c.frontals.clone(), c.separator.clone(), c.parent))
            .collect();
        assert_eq!(
            shape,
            vec![
                (vec![2, 3], vec![], None),
                (vec![1], vec![2], Some(0)),
                (vec![0], vec![1], Some(1)),
            ]
        );
    }

    #[test]
    fn a_star_branches() {
        // Hub 0 with leaves 1, 2, 3: each leaf is its own clique on {0}.
        let f: Vec<Vec<usize>> = vec![vec![0, 1], vec![0, 2], vec![0, 3]];
        let refs: Vec<&[usize]> = f.iter().map(Vec::as_slice).collect();
        let top = eliminate_top(4, &refs, &[3; 4], &[1, 0, 0, 0]);
        assert_eq!(top.position[0], 3);
        // The root takes the last leaf eliminated (its column is {0}).
        assert_eq!(top.cliques.len(), 3);
        assert_eq!(top.cliques[0].frontals, vec![3, 0]);
        for c in &top.cliques[1..] {
            assert_eq!(c.separator, vec![0]);
            assert_eq!(c.parent, Some(0));
        }
    }
}
