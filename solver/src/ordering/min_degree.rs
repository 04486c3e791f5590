//! Greedy minimum degree, simulating fill exactly (exercise 7).
//!
//! Repeat until every variable is gone: pick the live variable with the
//! fewest live neighbours (ties: lowest id), eliminate it — its neighbours
//! become a clique, so their degrees change — and append it to the order.
//! Degrees are read off the *filled* graph, never approximated; a lazy
//! binary heap keyed by (degree, id) holds one fresh entry per live variable
//! (entries whose degree has since changed are skipped when popped). Cost:
//! the elimination game itself, O(Σ_v Σ_{u∈C(v)} (deg u + |C(v)|)), plus
//! O(log n) per degree change.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::symbolic::elimination_graph::EliminationGraph;
use crate::symbolic::GraphStructure;

pub(crate) fn minimum_degree(s: &GraphStructure) -> Vec<usize> {
    let n = s.num_variables();
    let mut game = EliminationGraph::new(s);
    let mut heap: BinaryHeap<Reverse<(usize, usize)>> =
        (0..n).map(|v| Reverse((game.degree(v), v))).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse((degree, v))) = heap.pop() {
        if game.is_eliminated(v) || game.degree(v) != degree {
            continue;
        }
        let out = game.eliminate(v);
        for e in &out.column {
            heap.push(Reverse((game.degree(e.to), e.to)));
        }
        order.push(v);
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Key;

    #[test]
    fn star_leaves_go_before_the_centre() {
        // 0 is a hub joined to 1..=4; 1–2 also share a factor.
        let s = GraphStructure {
            keys: (0..5).map(Key::Scalar).collect(),
            factors: vec![vec![0, 1], vec![0, 2], vec![0, 3], vec![0, 4], vec![1, 2]],
        };
        assert_eq!(minimum_degree(&s), vec![3, 4, 0, 1, 2]);
    }
}
