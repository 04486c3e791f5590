//! The trace and the L pattern tell the same story as the counts.

mod symbolic_support;

use std::collections::HashSet;

use springs_solver::ordering::Ordering;
use springs_solver::symbolic::{eliminate, variable_graph, BlockOrigin, GraphStructure};
use symbolic_support::{hub, landmark_loop, random_graph};

fn graphs() -> Vec<GraphStructure> {
    let mut gs = vec![hub(), landmark_loop(40, 4, 3)];
    gs.extend((0..6).map(|seed| random_graph(seed, 25, 8)));
    gs
}

fn unordered(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

#[test]
fn trace_fill_sums_to_fill_edges_and_blocks_match() {
    for s in graphs() {
        let graph = variable_graph(&s);
        let omega: HashSet<_> = graph
            .iter()
            .enumerate()
            .flat_map(|(a, ns)| ns.iter().map(move |&b| unordered(a, b)))
            .collect();
        for ordering in Ordering::PRESETS {
            let order = ordering.variable_order(&s).unwrap();
            let e = eliminate(&s, &order);
            let label = ordering.name();

            let traced: usize = e.steps().iter().map(|st| st.fill.len()).sum();
            assert_eq!(traced, e.fill_edges, "{label}");

            let fill: HashSet<_> = e.fills().map(|f| (f.a, f.b)).collect();
            assert_eq!(fill.len(), e.fill_edges, "{label}: a fill edge twice");
            assert!(fill.is_disjoint(&omega), "{label}: fill already in Ω");

            let mut original = HashSet::new();
            let mut filled = HashSet::new();
            let mut nnz = 0;
            for b in e.blocks() {
                assert!(
                    e.position(b.col) <= e.position(b.row),
                    "{label}: upper block"
                );
                nnz += s.dim(b.row) * s.dim(b.col);
                if b.is_diagonal() {
                    nnz -= s.dim(b.row) * (s.dim(b.row) - 1) / 2;
                    continue;
                }
                let pair = unordered(b.row, b.col);
                match b.origin {
                    BlockOrigin::Original => assert!(original.insert(pair)),
                    BlockOrigin::Fill { created_by } => {
                        assert!(filled.insert(pair));
                        // The creator was eliminated before both ends, and
                        // the trace agrees on who it was.
                        assert!(e.position(created_by) < e.position(b.col));
                        assert!(e
                            .fills()
                            .any(|f| (f.a, f.b) == pair && f.created_by == created_by));
                    }
                }
                assert_eq!(e.block_origin(b.row, b.col), Some(b.origin));
            }
            assert_eq!(original, omega, "{label}: original blocks are Ω");
            assert_eq!(filled, fill, "{label}: fill blocks are the traced fill");
            assert_eq!(nnz, e.nnz_l, "{label}: blocks add up to nnz(L)");

            // Each clique is the live neighbourhood: all members later.
            for (k, step) in e.steps().iter().enumerate() {
                assert_eq!(e.position(step.variable), k);
                assert!(step.clique.iter().all(|&u| e.position(u) > k));
                assert!(step
                    .clique
                    .windows(2)
                    .all(|w| e.position(w[0]) < e.position(w[1])));
            }
        }
    }
}
