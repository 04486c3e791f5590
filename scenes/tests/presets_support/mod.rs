//! Helpers shared by the preset and synthetic-world tests.
#![allow(dead_code)]

use springs_scenes::scene::Scene;
use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig, Solution};
use springs_solver::ordering::Ordering;
use springs_solver::symbolic::{eliminate, Elimination, GraphStructure};
use springs_solver::Values;

pub fn structure(scene: &Scene) -> GraphStructure {
    scene.graph().structure(&scene.initial).unwrap()
}

pub fn elimination(scene: &Scene, ordering: &Ordering) -> Elimination {
    let s = structure(scene);
    eliminate(&s, &ordering.variable_order(&s).unwrap())
}

/// An LM config that factors Ω in `ordering`, with a tight relative
/// tolerance.
pub fn lm_config(ordering: &Ordering) -> LmConfig {
    LmConfig {
        relative_tolerance: 1e-12,
        ordering: ordering.clone(),
        ..LmConfig::default()
    }
}

pub fn solve(scene: &Scene, config: &LmConfig) -> Solution {
    levenberg_marquardt(scene.graph(), scene.initial.clone(), config).unwrap()
}

/// LM to its tolerance, then three undamped Gauss–Newton steps in the same
/// ordering. LM accepts a step only if the cost drops, and near the minimum
/// the cost stops resolving moves below ~√ε along weak directions, so LM
/// alone leaves the estimate ~1e-8 from the minimum; Gauss–Newton steps
/// regardless and converges quadratically, to ~κ(Ω)·ε.
pub fn solve_polished(scene: &Scene, ordering: &Ordering) -> Solution {
    let lm = solve(scene, &lm_config(ordering));
    let gn = GnConfig {
        relative_tolerance: 0.0,
        max_iterations: 3,
        ordering: ordering.clone(),
        ..GnConfig::default()
    };
    let mut s = gauss_newton(scene.graph(), lm.values, &gn).unwrap();
    let mut report = lm.report;
    report.trials.append(&mut s.report.trials);
    s.report = report;
    s
}

/// Largest coordinate difference between two estimates (x, y, θ of every
/// pose, x, y of every landmark; headings compared through their
/// difference wrapped to (−π, π]).
pub fn max_difference(a: &Values, b: &Values) -> f64 {
    assert_eq!(a.poses.len(), b.poses.len());
    assert_eq!(a.landmarks.len(), b.landmarks.len());
    let poses = a.poses.iter().zip(&b.poses).flat_map(|(p, q)| {
        let dt = springs_solver::geometry::wrap_angle(p.theta() - q.theta());
        [(p.x() - q.x()).abs(), (p.y() - q.y()).abs(), dt.abs()]
    });
    let points = a
        .landmarks
        .iter()
        .zip(&b.landmarks)
        .flat_map(|(m, n)| [(m.x - n.x).abs(), (m.y - n.y).abs()]);
    poses.chain(points).fold(0.0, f64::max)
}

/// Solves `scene` under every preset ordering and checks that all reach the
/// same estimate to `tol`. Returns the AMD solution.
pub fn same_solution_under_every_ordering(scene: &Scene, tol: f64) -> Solution {
    let reference = solve_polished(scene, &Ordering::Amd);
    for ordering in Ordering::PRESETS {
        let s = solve_polished(scene, &ordering);
        let d = max_difference(&s.values, &reference.values);
        eprintln!(
            "{}: {:<15} {} trials, J {:.10e}, nnz(L) {}, max |Δ| vs AMD {d:.1e}",
            scene.name,
            ordering.name(),
            s.report.iterations(),
            s.report.final_cost(),
            s.report.nnz_l
        );
        // The factorization really ran in this ordering.
        assert_eq!(s.report.nnz_l, elimination(scene, &ordering).nnz_l);
        assert!(
            d < tol,
            "{}: {} differs by {d:e}",
            scene.name,
            ordering.name()
        );
        // Costs agree to rounding (a chain's minimum is 0: compare absolutely).
        let (a, b) = (s.report.final_cost(), reference.report.final_cost());
        assert!(
            (a - b).abs() <= 1e-12 * b.max(1e-9),
            "{}: costs {a:e} and {b:e}",
            scene.name
        );
    }
    reference
}
