//! The elimination game, as a mutable graph: remove a vertex, clique-connect
//! its surviving neighbours, remember which edges were fill.
//!
//! The greedy minimum-degree ordering plays it (it must see every degree as
//! the fill changes it); [`eliminate`](super::eliminate) gets the same
//! cliques faster from the elimination tree, and its tests replay this game
//! to check it. Neighbour lists stay sorted by id and only ever hold live
//! (not yet eliminated) vertices, so eliminating `v` with clique `C` costs
//! O(Σ_{u∈C} (deg u + |C|)) — a few operations per step on a chain.

use super::pattern::BlockOrigin;
use super::trace::FillEdge;
use super::variable_graph::variable_graph;
use super::GraphStructure;

/// One live neighbour and how the edge to it came to exist.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Edge {
    pub to: usize,
    pub origin: BlockOrigin,
}

/// What eliminating one vertex produced.
#[derive(Clone, Debug)]
pub(crate) struct Eliminated {
    /// The live neighbours at the moment of elimination, sorted by id: the
    /// off-diagonal rows of this variable's column of L.
    pub column: Vec<Edge>,
    /// Edges between clique members that did not exist before, `a < b`,
    /// sorted. Minimum degree needs only the degrees; the cross-check test
    /// of [`eliminate`](super::eliminate) reads this.
    #[cfg_attr(not(test), allow(dead_code))]
    pub fill: Vec<FillEdge>,
}

#[derive(Clone, Debug)]
pub(crate) struct EliminationGraph {
    adj: Vec<Vec<Edge>>,
    /// Each vertex's weight (its scalar dimension).
    weight: Vec<usize>,
    /// Σ weight over each vertex's live neighbours, kept current.
    weighted_degree: Vec<usize>,
    eliminated: Vec<bool>,
    /// Spare buffer swapped with neighbour lists while merging.
    scratch: Vec<Edge>,
}

impl EliminationGraph {
    /// The variable graph of `s` (all edges original), weighted by
    /// dimension.
    pub fn new(s: &GraphStructure) -> Self {
        let weight = (0..s.num_variables()).map(|v| s.dim(v)).collect();
        Self::from_graph(&variable_graph(s), weight)
    }

    /// `graph`: sorted neighbour lists; `weight`: one per vertex.
    pub fn from_graph(graph: &[Vec<usize>], weight: Vec<usize>) -> Self {
        assert_eq!(graph.len(), weight.len(), "one weight per vertex");
        let weighted_degree = graph
            .iter()
            .map(|list| list.iter().map(|&u| weight[u]).sum())
            .collect();
        let adj = graph
            .iter()
            .map(|list| {
                list.iter()
                    .map(|&to| Edge {
                        to,
                        origin: BlockOrigin::Original,
                    })
                    .collect()
            })
            .collect();
        Self {
            adj,
            weight,
            weighted_degree,
            eliminated: vec![false; graph.len()],
            scratch: Vec::new(),
        }
    }

    /// Current degree in variables (live neighbours).
    #[cfg(test)]
    pub fn degree(&self, v: usize) -> usize {
        self.adj[v].len()
    }

    /// Current degree in scalars: Σ dim over live neighbours.
    pub fn weighted_degree(&self, v: usize) -> usize {
        self.weighted_degree[v]
    }

    pub fn is_eliminated(&self, v: usize) -> bool {
        self.eliminated[v]
    }

    /// Eliminates `v`: its live neighbours become a clique.
    ///
    /// # Panics
    /// If `v` was already eliminated (a bug in the caller).
    pub fn eliminate(&mut self, v: usize) -> Eliminated {
        assert!(!self.eliminated[v], "variable {v} eliminated twice");
        self.eliminated[v] = true;
        let column = std::mem::take(&mut self.adj[v]);
        let mut fill = Vec::new();
        for &Edge { to: u, .. } in &column {
            let old = std::mem::take(&mut self.adj[u]);
            self.weighted_degree[u] -= self.weight[v];
            let (weight, degree) = (&self.weight, &mut self.weighted_degree[u]);
            merge_clique(
                &old,
                &column,
                (v, u),
                |e| e.to,
                &mut self.scratch,
                |w| {
                    *degree += weight[w];
                    if u < w {
                        fill.push(FillEdge {
                            a: u,
                            b: w,
                            created_by: v,
                        });
                    }
                    Edge {
                        to: w,
                        origin: BlockOrigin::Fill { created_by: v },
                    }
                },
            );
            self.adj[u] = std::mem::replace(&mut self.scratch, old);
        }
        Eliminated { column, fill }
    }
}

/// One neighbour's step of the game: when `v` is eliminated, its neighbour
/// `u` gains every other member of `v`'s clique. Merges `column` (v's live
/// neighbours) into `old` (u's), both sorted by `id`, into `merged`, leaving
/// out `v` and `u` themselves; `gained(w)` is called, in id order, for each
/// neighbour `w` that `u` did not have, and gives the entry to keep for it.
/// Shared by [`EliminationGraph`] and the incremental top's lean game.
pub(crate) fn merge_clique<T: Copy>(
    old: &[T],
    column: &[T],
    (v, u): (usize, usize),
    id: impl Fn(&T) -> usize,
    merged: &mut Vec<T>,
    mut gained: impl FnMut(usize) -> T,
) {
    merged.clear();
    merged.reserve(old.len() + column.len());
    let (mut i, mut j) = (0, 0);
    loop {
        // Skip v in u's list and u in the clique.
        if i < old.len() && id(&old[i]) == v {
            i += 1;
            continue;
        }
        if j < column.len() && id(&column[j]) == u {
            j += 1;
            continue;
        }
        match (old.get(i), column.get(j)) {
            (None, None) => break,
            (Some(&e), None) => {
                merged.push(e);
                i += 1;
            }
            (Some(&e), Some(c)) if id(&e) <= id(c) => {
                merged.push(e);
                i += 1;
                if id(&e) == id(c) {
                    j += 1;
                }
            }
            (_, Some(c)) => {
                merged.push(gained(id(c)));
                j += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(column: &[Edge]) -> Vec<usize> {
        column.iter().map(|e| e.to).collect()
    }

    #[test]
    fn star_centre_welds_its_leaves() {
        // 0 is the centre of a star with leaves 1, 2, 3.
        let graph = vec![vec![1, 2, 3], vec![0], vec![0], vec![0]];
        let mut g = EliminationGraph::from_graph(&graph, vec![3, 1, 2, 5]);
        assert_eq!(g.weighted_degree(0), 8);
        let out = g.eliminate(0);
        assert_eq!(ids(&out.column), vec![1, 2, 3]);
        let pairs: Vec<_> = out.fill.iter().map(|f| (f.a, f.b)).collect();
        assert_eq!(pairs, vec![(1, 2), (1, 3), (2, 3)]);
        assert!(out.fill.iter().all(|f| f.created_by == 0));
        assert_eq!(g.degree(1), 2);
        assert_eq!(g.weighted_degree(1), 7);
        assert_eq!(g.weighted_degree(3), 3);
        let out = g.eliminate(1);
        assert_eq!(ids(&out.column), vec![2, 3]);
        assert!(out
            .column
            .iter()
            .all(|e| e.origin == BlockOrigin::Fill { created_by: 0 }));
        assert!(out.fill.is_empty());
    }

    #[test]
    fn leaf_first_creates_nothing() {
        let graph = vec![vec![1, 2, 3], vec![0], vec![0], vec![0]];
        let mut g = EliminationGraph::from_graph(&graph, vec![1; 4]);
        let out = g.eliminate(3);
        assert_eq!(ids(&out.column), vec![0]);
        assert!(out.fill.is_empty());
        assert_eq!(g.degree(0), 2);
    }
}
