//! Fill on graphs small enough to count on paper.

mod symbolic_support;

use springs_solver::ordering::Ordering;
use springs_solver::symbolic::{eliminate, BlockOrigin, GraphStructure};
use springs_solver::Key;
use symbolic_support::{chain, hub};

/// By hand: 8 pose diagonal blocks of 6 and one landmark block of 3 (51),
/// 8 pose–pose edges (cycle) of 9 (72), 8 pose–landmark edges of 6 (48).
#[test]
fn hub_omega_by_hand() {
    let e = eliminate(&hub(), &(0..9).collect::<Vec<_>>());
    assert_eq!(e.nnz_omega, 51 + 72 + 48);
    assert_eq!(e.total_dim, 26);
}

/// Eliminating m0 first welds all 8 poses into a clique: C(8,2) = 28 pairs,
/// of which the 8 cycle edges exist, so 20 fill edges — and the rest of L is
/// then dense: 26·27/2 = 351.
#[test]
fn hub_landmark_first() {
    let s = hub();
    let mut order = vec![8];
    order.extend(0..8);
    let e = eliminate(&s, &order);
    assert_eq!(e.nnz_l, 351);
    assert_eq!(e.fill_edges, 20);
    assert_eq!(e.density(), 1.0);
    // Dense L: columns of 26, 25, …, 1 scalars.
    assert_eq!(e.flops, (1..=26u64).map(|c| c * c).sum::<u64>());
    assert!(e.fills().all(|f| f.created_by == 8));
    assert_eq!(e.steps()[0].fill.len(), 20);
    assert!(e.steps()[1..].iter().all(|step| step.fill.is_empty()));
}

/// Eliminating around the cycle, x_i's live neighbours are x_{i+1}, x7 and
/// m0, so x0..x4 each add one edge x_{i+1}–x7 (5 fill), x5 finds x6–x7
/// already there. L's off-diagonal blocks: 8 + 5 pose–pose (13·9 = 117)
/// and 8 pose–landmark (48); with the diagonal (51), 216.
#[test]
fn hub_landmark_last() {
    let e = eliminate(&hub(), &(0..9).collect::<Vec<_>>());
    assert_eq!(e.nnz_l, 216);
    assert_eq!(e.fill_edges, 5);
    let fills: Vec<_> = e.fills().map(|f| (f.a, f.b, f.created_by)).collect();
    assert_eq!(
        fills,
        vec![(1, 7, 0), (2, 7, 1), (3, 7, 2), (4, 7, 3), (5, 7, 4)]
    );
    assert_eq!(
        e.block_origin(7, 3),
        Some(BlockOrigin::Fill { created_by: 2 })
    );
    assert_eq!(e.block_origin(0, 8), Some(BlockOrigin::Original));
    assert_eq!(e.block_origin(0, 3), None);
}

/// Every pose has degree 3 and m0 degree 8, so minimum degree walks the
/// cycle from x0 (lowest id) and leaves the hub for last.
#[test]
fn hub_minimum_degree_keeps_the_hub_for_last() {
    let s = hub();
    let order = Ordering::MinimumDegree.variable_order(&s).unwrap();
    assert_eq!(*order.last().unwrap(), 8);
    let e = eliminate(&s, &order);
    assert_eq!((e.nnz_l, e.fill_edges), (216, 5));
}

#[test]
fn chronological_chain_has_no_fill() {
    let s = chain(50);
    let e = eliminate(&s, &Ordering::Chronological.variable_order(&s).unwrap());
    assert_eq!(e.fill_edges, 0);
    assert_eq!(e.nnz_l, e.nnz_omega);
    assert_eq!(e.nnz_omega, 50 * 6 + 49 * 9);
}

/// The chapter's 1-D worked example: Ω is tridiagonal, 3 + 2 entries in
/// its lower triangle, and eliminating y0, y1, y2 fills nothing.
#[test]
fn one_d_worked_example_is_tridiagonal() {
    let s = GraphStructure {
        keys: (0..3).map(Key::Scalar).collect(),
        factors: vec![vec![0], vec![0, 1], vec![1, 2], vec![2]],
    };
    let e = eliminate(&s, &[0, 1, 2]);
    assert_eq!(e.nnz_omega, 5);
    assert_eq!(e.nnz_l, 5);
    assert_eq!(e.fill_edges, 0);
    let blocks: Vec<_> = e.blocks().map(|b| (b.row, b.col)).collect();
    assert_eq!(blocks, vec![(0, 0), (1, 0), (1, 1), (2, 1), (2, 2)]);
    // Columns of 2, 2, 1 scalars.
    assert_eq!(e.flops, 4 + 4 + 1);
}

/// Exercise 2: five chained poses, landmark m1 seen from x0, x2, x4.
/// Schur-eliminating m1 makes (0,2), (0,4), (2,4) nonzero: p = 3 poses
/// with no edge among them give p(p−1)/2 = 3 fill edges.
#[test]
fn exercise_2_landmark_clique() {
    let mut keys: Vec<Key> = (0..5).map(Key::Pose).collect();
    keys.extend([Key::Landmark(0), Key::Landmark(1)]);
    let mut factors = vec![vec![0]];
    factors.extend((0..4).map(|i| vec![i, i + 1]));
    factors.extend([vec![1, 5], vec![3, 5], vec![0, 6], vec![2, 6], vec![4, 6]]);
    let s = GraphStructure { keys, factors };
    let e = eliminate(&s, &[6, 5, 0, 1, 2, 3, 4]);
    let first = &e.steps()[0];
    assert_eq!(first.variable, 6);
    assert_eq!(first.clique, vec![0, 2, 4]);
    let pairs: Vec<_> = first.fill.iter().map(|f| (f.a, f.b)).collect();
    assert_eq!(pairs, vec![(0, 2), (0, 4), (2, 4)]);
    // m0 then joins x1–x3, which is not yet an edge.
    assert_eq!(e.steps()[1].fill.len(), 1);
}

#[test]
fn untouched_variables_still_have_a_diagonal_block() {
    let s = GraphStructure {
        keys: vec![Key::Pose(0), Key::Landmark(0)],
        factors: vec![vec![0]],
    };
    let e = eliminate(&s, &[1, 0]);
    assert_eq!((e.nnz_omega, e.nnz_l, e.fill_edges), (9, 9, 0));
}

#[test]
fn empty_graph() {
    let e = eliminate(&GraphStructure::default(), &[]);
    assert_eq!((e.nnz_l, e.fill_edges, e.flops, e.total_dim), (0, 0, 0, 0));
    assert_eq!(e.density(), 0.0);
}
