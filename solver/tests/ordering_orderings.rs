//! Every ordering is a permutation, and each follows its own rule.

mod symbolic_support;

use springs_solver::ordering::{Ordering, OrderingError};
use springs_solver::symbolic::{eliminate, try_eliminate, GraphStructure, StructureError};
use springs_solver::Key;
use symbolic_support::{hub, landmark_loop, random_graph};

fn is_permutation(order: &[usize], n: usize) -> bool {
    let mut seen = vec![false; n];
    order.len() == n
        && order
            .iter()
            .all(|&v| v < n && !std::mem::replace(&mut seen[v], true))
}

#[test]
fn every_ordering_is_a_permutation() {
    let mut graphs = vec![hub(), landmark_loop(30, 3, 2), GraphStructure::default()];
    graphs.extend((0..10).map(|seed| random_graph(seed, 20, 7)));
    for s in &graphs {
        for o in Ordering::PRESETS {
            let order = o.variable_order(s).unwrap();
            assert!(is_permutation(&order, s.num_variables()), "{o}");
        }
    }
}

#[test]
fn kind_orders_follow_their_keys() {
    // ids: 0 m1, 1 x1, 2 y0, 3 m0, 4 x0
    let s = GraphStructure {
        keys: vec![
            Key::Landmark(1),
            Key::Pose(1),
            Key::Scalar(0),
            Key::Landmark(0),
            Key::Pose(0),
        ],
        factors: vec![vec![4, 1], vec![1, 3], vec![4, 0]],
    };
    assert_eq!(
        Ordering::PosesFirst.variable_order(&s).unwrap(),
        vec![4, 1, 3, 0, 2]
    );
    assert_eq!(
        Ordering::LandmarksFirst.variable_order(&s).unwrap(),
        vec![3, 0, 4, 1, 2]
    );
}

#[test]
fn chronological_puts_landmarks_in_sighting_order() {
    // Poses x0..x3 (ids 0..=3), landmarks m0..m2 (ids 4..=6) first seen in
    // the order m2 (from x0), m0 (from x1), m1 (from x3).
    let mut keys: Vec<Key> = (0..4).map(Key::Pose).collect();
    keys.extend((0..3).map(Key::Landmark));
    let factors = vec![
        vec![0],
        vec![0, 1],
        vec![0, 6],
        vec![1, 2],
        vec![1, 4],
        vec![2, 3],
        vec![6, 2],
        vec![3, 5],
        vec![3, 4],
    ];
    let s = GraphStructure { keys, factors };
    assert_eq!(
        Ordering::Chronological.variable_order(&s).unwrap(),
        vec![0, 1, 2, 3, 6, 4, 5]
    );
}

#[test]
fn custom_is_validated() {
    let s = hub();
    let good: Vec<usize> = (0..9).rev().collect();
    assert_eq!(Ordering::Custom(good.clone()).variable_order(&s), Ok(good));
    assert_eq!(
        Ordering::Custom(vec![0, 1]).variable_order(&s),
        Err(OrderingError::WrongLength {
            expected: 9,
            got: 2
        })
    );
    assert_eq!(
        Ordering::Custom(vec![0, 1, 2, 3, 4, 5, 6, 7, 9]).variable_order(&s),
        Err(OrderingError::OutOfRange {
            position: 8,
            variable: 9,
            num_variables: 9
        })
    );
    let err = Ordering::Custom(vec![0, 1, 2, 3, 4, 5, 6, 3, 8])
        .variable_order(&s)
        .unwrap_err();
    assert_eq!(
        err,
        OrderingError::Duplicate {
            variable: 3,
            first: 3,
            second: 7
        }
    );
    assert_eq!(
        err.to_string(),
        "variable 3 appears twice in the order, at entries 3 and 7"
    );
    assert_eq!(
        try_eliminate(&s, &[0, 1]).unwrap_err(),
        OrderingError::WrongLength {
            expected: 9,
            got: 2
        }
    );
}

#[test]
fn malformed_structures_are_errors_not_panics() {
    let s = GraphStructure {
        keys: vec![Key::Pose(0), Key::Pose(1)],
        factors: vec![vec![0, 1], vec![1, 5]],
    };
    let expected = OrderingError::Structure(StructureError::FactorOutOfRange {
        factor: 1,
        variable: 5,
        num_variables: 2,
    });
    for o in Ordering::PRESETS {
        assert_eq!(o.variable_order(&s), Err(expected));
    }
    assert_eq!(try_eliminate(&s, &[0, 1]).unwrap_err(), expected);
}

/// Exercise 4, second half: on the hub, landmarks-first is the worst of the
/// lot; minimum degree and AMD find the 216-entry factor.
#[test]
fn hub_ordering_league_table() {
    let s = hub();
    let nnz = |o: Ordering| eliminate(&s, &o.variable_order(&s).unwrap()).nnz_l;
    assert_eq!(nnz(Ordering::LandmarksFirst), 351);
    assert_eq!(nnz(Ordering::PosesFirst), 216);
    assert_eq!(nnz(Ordering::Chronological), 216);
    assert_eq!(nnz(Ordering::MinimumDegree), 216);
    assert!(nnz(Ordering::Amd) <= 216);
}
