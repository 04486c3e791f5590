//! Greedy minimum degree, simulating fill exactly (exercise 7).
//!
//! Repeat until every variable is gone: pick the live variable of least
//! *scalar* degree — Σ dim over its live neighbours in the filled graph —
//! ties by lowest id; eliminate it (its neighbours become a clique, so their
//! degrees change); append it to the order. Degrees are exact, never
//! approximated; a lazy binary heap keyed by (degree, id) holds a fresh
//! entry for every live variable (entries whose degree has since changed
//! are skipped when popped). Cost: the elimination game itself,
//! O(Σ_v Σ_{u∈C(v)} (deg u + |C(v)|)), plus O(log n) per degree change.
//! Why scalars rather than a count of neighbours: see the
//! [module doc](super).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::symbolic::elimination_graph::EliminationGraph;
use crate::symbolic::GraphStructure;

pub(crate) fn minimum_degree(s: &GraphStructure) -> Vec<usize> {
    let n = s.num_variables();
    let mut game = EliminationGraph::new(s);
    let mut heap: BinaryHeap<Reverse<(usize, usize)>> = (0..n)
        .map(|v| Reverse((game.weighted_degree(v), v)))
        .collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse((degree, v))) = heap.pop() {
        if game.is_eliminated(v) || game.weighted_degree(v) != degree {
            continue;
        }
        let out = game.eliminate(v);
        for e in &out.column {
            heap.push(Reverse((game.weighted_degree(e.to), e.to)));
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

    #[test]
    fn degree_is_counted_in_scalars() {
        // x0 (id 0) has two scalar neighbours: 2 neighbours, 2 scalars.
        // m0 (id 1) has one pose neighbour: 1 neighbour, but 3 scalars.
        // A neighbour count would take m0 first; the scalar degree takes x0.
        let s = GraphStructure {
            keys: vec![
                Key::Pose(0),
                Key::Landmark(0),
                Key::Scalar(0),
                Key::Scalar(1),
                Key::Pose(1),
            ],
            factors: vec![vec![0, 2], vec![0, 3], vec![2, 3], vec![1, 4]],
        };
        assert_eq!(minimum_degree(&s)[0], 0);
    }
}
