//! The data's serde forms (feature `serde`): every factor model, values,
//! kernels and reports survive JSON, and what a constructor refuses is
//! refused on the way in.
#![cfg(feature = "serde")]

use nalgebra::{Matrix2, Matrix3, Vector2};
use springs_solver::factors::{
    Bearing, Between, LandmarkPrior, LinearFactor, PointObservation, PosePrior, RangeBearing,
};
use springs_solver::optimizer::{solve, SolveConfig};
use springs_solver::symbolic::EliminationCounts;
use springs_solver::{FactorGraph, Kernel, Key, Noise, Se2, Values};

fn every_model() -> (FactorGraph, Values) {
    let mut g = FactorGraph::new();
    let info3 = Matrix3::new(100.0, 1.0, 0.5, 1.0, 90.0, 0.25, 0.5, 0.25, 400.0);
    let n3 = Noise::from_information(info3).unwrap();
    g.add(PosePrior::new(0, [0.0, 0.0, 0.0], Noise::isotropic(1e-3).unwrap()).unwrap());
    g.add(Between::new(0, 1, [1.0, 0.1, 0.3], n3).unwrap());
    let n2 = Noise::from_information(Matrix2::new(20.0, 2.0, 2.0, 30.0)).unwrap();
    g.add(RangeBearing::new(0, 0, 2.0, 0.7, n2).unwrap());
    g.add(Bearing::new(1, 0, 0.4, Noise::isotropic(0.05).unwrap()).unwrap());
    g.add(PointObservation::new(1, 1, [0.5, -1.0], n2).unwrap());
    let l2 = g.add(LandmarkPrior::new(1, [1.4, -0.9], n2).unwrap());
    g.factor_mut(l2).unwrap().kernel = Kernel::huber(1.5).unwrap();
    g.add(LinearFactor::new(&[0, 1], &[1.0, -1.0], 0.5, 4.0).unwrap());
    let values = Values {
        poses: vec![Se2::new(0.01, -0.02, 0.05), Se2::new(1.1, 0.2, 0.25)],
        landmarks: vec![Vector2::new(1.5, 1.2), Vector2::new(1.6, -0.8)],
        scalars: vec![0.1, -0.3],
    };
    (g, values)
}

#[test]
fn a_graph_with_every_model_survives_json() {
    let (g, values) = every_model();
    let text = serde_json::to_string(&g).unwrap();
    for tag in [
        "pose_prior",
        "between",
        "range_bearing",
        "bearing",
        "point_observation",
        "landmark_prior",
        "linear",
    ] {
        assert!(
            text.contains(&format!("\"type\":\"{tag}\"")),
            "{tag}: {text}"
        );
    }
    let back: FactorGraph = serde_json::from_str(&text).unwrap();
    assert_eq!(back.len(), g.len());
    let v_text = serde_json::to_string(&values).unwrap();
    let v_back: Values = serde_json::from_str(&v_text).unwrap();
    assert_eq!(v_back.landmarks, values.landmarks);
    assert_eq!(v_back.scalars, values.scalars);
    // θ crosses as an angle: the pose agrees to the rounding of atan2.
    for (a, b) in v_back.poses.iter().zip(&values.poses) {
        assert!((a.theta() - b.theta()).abs() < 1e-15 && a.x() == b.x());
    }
    let (j, j_back) = (g.cost(&values), back.cost(&v_back));
    assert!((j - j_back).abs() <= 1e-12 * j, "{j} vs {j_back}");
    assert_eq!(back.factors()[5].kernel, Kernel::huber(1.5).unwrap());
    // And once more through JSON: the text is now a fixed point.
    assert_eq!(serde_json::to_string(&back).unwrap(), text);
}

#[test]
fn refusals_on_the_way_in() {
    let (g, _) = every_model();
    let text = serde_json::to_string(&g).unwrap();
    // A between joining pose 0 to itself.
    let looped = text.replacen("\"from\":0,\"to\":1", "\"from\":0,\"to\":0", 1);
    assert_ne!(looped, text);
    let e = serde_json::from_str::<FactorGraph>(&looped).unwrap_err();
    assert!(e.to_string().contains("itself"), "{e}");
    // A kernel parameter that is not positive.
    let bad_kernel = text.replace("{\"Huber\":1.5}", "{\"Huber\":-1.0}");
    assert_ne!(bad_kernel, text);
    assert!(serde_json::from_str::<FactorGraph>(&bad_kernel).is_err());
    // An information matrix with a negative direction, and a wrong shape.
    let noise = |s: &str| serde_json::from_str::<Noise<2>>(s);
    assert!(noise(r#"{"information":[[1.0,0.0],[0.0,2.0]]}"#).is_ok());
    let e = noise(r#"{"information":[[1.0,0.0],[0.0,-2.0]]}"#).unwrap_err();
    assert!(e.to_string().contains("information"), "{e}");
    let e = noise(r#"{"information":[[1.0,0.0]]}"#).unwrap_err();
    assert!(e.to_string().contains("2×2"), "{e}");
    assert!(serde_json::from_str::<Key>(r#"{"Pose":3}"#).unwrap() == Key::Pose(3));
}

#[test]
fn reports_and_counts_serialize() {
    let (every, values) = every_model();
    // The scalars' linear factor alone leaves their sum free: solve the rest.
    let mut g = FactorGraph::new();
    for f in &every.factors()[..6] {
        g.add(f.clone());
    }
    let values = Values {
        scalars: Vec::new(),
        ..values
    };
    let solved = solve(&g, &values, &SolveConfig::default()).unwrap();
    let report = &solved.solution.report;
    let text = serde_json::to_string(report).unwrap();
    let back: springs_solver::optimizer::Report = serde_json::from_str(&text).unwrap();
    assert_eq!(&back, report);
    assert!(!report.trials.is_empty());
    let counts = EliminationCounts {
        nnz_omega: 3,
        nnz_l: 4,
        fill_edges: 1,
        flops: 9,
        total_dim: 2,
    };
    let text = serde_json::to_string(&counts).unwrap();
    assert_eq!(
        text,
        r#"{"nnz_omega":3,"nnz_l":4,"fill_edges":1,"flops":9,"total_dim":2}"#
    );
    assert_eq!(
        serde_json::from_str::<EliminationCounts>(&text).unwrap(),
        counts
    );
}
