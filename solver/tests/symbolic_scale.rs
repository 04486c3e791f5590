//! Ten thousand poses, quickly: the symbolic pass follows nnz(L), so good
//! orderings on long trajectories cost next to nothing.

mod symbolic_support;

use springs_solver::ordering::Ordering;
use springs_solver::symbolic::{eliminate, GraphStructure};
use springs_solver::Key;
use symbolic_support::landmark_loop;

/// A bare loop x0 … x9999 plus the closure back to x0. Chronologically,
/// eliminating x_i joins x_{i+1} to x9999: one fill edge per step until
/// x9997, where x9998–x9999 is already odometry — n − 3 in all.
#[test]
fn chronological_pose_loop_fills_one_edge_per_step() {
    let n = 10_000;
    let mut factors = vec![vec![0]];
    factors.extend((1..n).map(|i| vec![i - 1, i]));
    factors.push(vec![n - 1, 0]);
    let s = GraphStructure {
        keys: (0..n).map(Key::Pose).collect(),
        factors,
    };
    let e = eliminate(&s, &Ordering::Chronological.variable_order(&s).unwrap());
    assert_eq!(e.fill_edges, n - 3);
    assert_eq!(e.nnz_l, e.nnz_omega + 9 * (n - 3));
    assert!(e.steps()[..n - 3]
        .iter()
        .all(|st| st.fill.len() == 1 && st.fill[0].b == n - 1));
}

#[test]
fn ten_thousand_poses_with_landmarks() {
    let s = landmark_loop(10_000, 5, 4);
    assert_eq!(s.num_variables(), 12_000);
    for o in [
        Ordering::MinimumDegree,
        Ordering::Amd,
        Ordering::LandmarksFirst,
    ] {
        let order = o.variable_order(&s).unwrap();
        let e = eliminate(&s, &order);
        let traced: usize = e.steps().iter().map(|st| st.fill.len()).sum();
        assert_eq!(traced, e.fill_edges, "{o}");
        // A fill-reducing order keeps L within a small multiple of Ω here.
        assert!(e.nnz_l < 5 * e.nnz_omega, "{o}: nnz(L) = {}", e.nnz_l);
    }
}
