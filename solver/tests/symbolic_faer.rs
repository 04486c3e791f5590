//! nnz(L) agrees with faer's simplicial symbolic Cholesky under the same
//! scalar permutation.

mod symbolic_support;

use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::SymbolicSparseColMatRef;
use faer::Side;
use springs_solver::ordering::{inverse_permutation, scalar_permutation, Ordering};
use springs_solver::symbolic::{eliminate, variable_graph, GraphStructure};
use symbolic_support::{chain, hub, landmark_loop, random_graph};

/// The upper triangle of Ω's scalar pattern in the natural layout, blocks
/// dense, built independently of the crate's elimination code.
fn scalar_upper(s: &GraphStructure) -> (Vec<usize>, Vec<usize>) {
    let offsets = s.offsets();
    let graph = variable_graph(s);
    let mut col_ptr = vec![0];
    let mut row_idx = Vec::new();
    for v in 0..s.num_variables() {
        for t in 0..s.dim(v) {
            for &u in graph[v].iter().filter(|&&u| u < v) {
                row_idx.extend(offsets[u]..offsets[u] + s.dim(u));
            }
            row_idx.extend(offsets[v]..=offsets[v] + t);
            col_ptr.push(row_idx.len());
        }
    }
    (col_ptr, row_idx)
}

fn faer_nnz_l(s: &GraphStructure, order: &[usize]) -> usize {
    let n = s.total_dim();
    let (col_ptr, row_idx) = scalar_upper(s);
    let pattern = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
    let fwd = scalar_permutation(order, s);
    let inv = inverse_permutation(&fwd);
    let perm = PermRef::new_checked(&fwd, &inv, n);
    let symbolic = factorize_symbolic_cholesky(
        pattern,
        Side::Upper,
        SymmetricOrdering::Custom(perm),
        CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        },
    )
    .unwrap();
    symbolic.len_val()
}

#[test]
fn nnz_l_matches_faer() {
    let mut graphs = vec![hub(), chain(12), landmark_loop(60, 5, 4)];
    graphs.extend((0..8).map(|seed| random_graph(seed, 30, 10)));
    for s in &graphs {
        let mut orders: Vec<(String, Vec<usize>)> = Ordering::PRESETS
            .iter()
            .map(|o| (o.name().to_string(), o.variable_order(s).unwrap()))
            .collect();
        let mut reversed = orders[0].1.clone();
        reversed.reverse();
        orders.push(("reverse min-degree".into(), reversed));
        for (label, order) in orders {
            let e = eliminate(s, &order);
            assert_eq!(e.nnz_l, faer_nnz_l(s, &order), "{label}");
        }
    }
}

#[test]
fn hub_counts_match_faer() {
    let s = hub();
    let mut landmark_first = vec![8];
    landmark_first.extend(0..8);
    assert_eq!(faer_nnz_l(&s, &landmark_first), 351);
    assert_eq!(faer_nnz_l(&s, &(0..9).collect::<Vec<_>>()), 216);
}
