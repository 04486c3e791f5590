//! The chapter's worked example, checkable by hand: three scalars on a line,
//! a prior y₀ = 0, odometry +1 and +1, and an absolute fix y₂ = 1.5.

use springs_solver::factors::LinearFactor;
use springs_solver::linear::{linearize_graph, NormalEquations, OmegaPattern};
use springs_solver::optimizer::{gauss_newton, levenberg_marquardt, GnConfig, LmConfig};
use springs_solver::{FactorGraph, Key, Marginals, Values};

fn micro_chain() -> FactorGraph {
    let mut g = FactorGraph::new();
    g.add(LinearFactor::new(&[0], &[1.0], 0.0, 1.0).unwrap());
    g.add(LinearFactor::new(&[0, 1], &[-1.0, 1.0], 1.0, 1.0).unwrap());
    g.add(LinearFactor::new(&[1, 2], &[-1.0, 1.0], 1.0, 1.0).unwrap());
    g.add(LinearFactor::new(&[2], &[1.0], 1.5, 1.0).unwrap());
    g
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9
}

#[test]
fn omega_and_b_match_the_hand_calculation() {
    let g = micro_chain();
    let y0 = Values::from_scalars(vec![0.0; 3]);
    let structure = g.validate(&y0).unwrap();
    let pattern = OmegaPattern::new(&structure);
    let mut sys = NormalEquations::zeros(&pattern);
    linearize_graph(&g, &y0, &pattern, &mut sys);
    assert!(close(sys.cost, 2.125));
    let omega = sys.omega_dense(&pattern);
    let expect = [[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 2.0]];
    for (r, row) in expect.iter().enumerate() {
        for (c, &v) in row.iter().enumerate() {
            assert!(close(omega[(r, c)], v), "Ω[{r}][{c}] = {}", omega[(r, c)]);
        }
    }
    // Tridiagonal: y₀ and y₂ share no factor, so Ω[0][2] is not even stored.
    assert_eq!(pattern.nnz(), 5);
    for (got, want) in sys.b.iter().zip([1.0, 0.0, -2.5]) {
        assert!(close(*got, want), "b = {:?}", sys.b);
    }
}

#[test]
fn gauss_newton_solves_the_linear_problem_in_one_step() {
    let g = micro_chain();
    let s = gauss_newton(&g, Values::from_scalars(vec![0.0; 3]), &GnConfig::default()).unwrap();
    let y = &s.values.scalars;
    for (got, want) in y.iter().zip([-0.125, 0.75, 1.625]) {
        assert!(close(*got, want), "ŷ = {y:?}");
    }
    // Both odometry intervals are shortened equally: equal stiffness, equal share.
    assert!(close(y[1] - y[0], 0.875));
    assert!(close(y[2] - y[1], 0.875));
    let steps = s.report.steps();
    assert!(steps[0].step_norm > 1.0);
    assert!(steps.last().unwrap().step_norm < 1e-12);
    assert!(steps.len() >= 2);
    assert!((s.report.final_cost() - 1.0 / 32.0).abs() < 1e-12);
    assert!(close(s.report.initial_cost, 2.125));
    // Every residual ends at ±0.125.
    for f in g.factors() {
        assert!(close(f.error(&s.values), 0.125));
    }
}

#[test]
fn both_intervals_are_0_875_with_equal_marginal_spread() {
    let g = micro_chain();
    let s = gauss_newton(&g, Values::from_scalars(vec![0.0; 3]), &GnConfig::default()).unwrap();
    let mut m = Marginals::new(&g, &s.values).unwrap();
    // Ω⁻¹ for tridiag(−1, 2, −1): [[3, 2, 1], [2, 4, 2], [1, 2, 3]] / 4.
    let dense = [[0.75, 0.5, 0.25], [0.5, 1.0, 0.5], [0.25, 0.5, 0.75]];
    for (a, row) in dense.iter().enumerate() {
        for (b, &v) in row.iter().enumerate() {
            let block = m.joint(Key::Scalar(a), Key::Scalar(b)).unwrap();
            assert!(close(block[(0, 0)], v), "Σ[{a}][{b}] = {}", block[(0, 0)]);
        }
    }
}

#[test]
fn levenberg_marquardt_reaches_the_same_minimum() {
    let g = micro_chain();
    let s = levenberg_marquardt(
        &g,
        Values::from_scalars(vec![0.0; 3]),
        &LmConfig {
            relative_tolerance: 1e-12,
            ..LmConfig::default()
        },
    )
    .unwrap();
    for (got, want) in s.values.scalars.iter().zip([-0.125, 0.75, 1.625]) {
        assert!((got - want).abs() < 1e-8, "{:?}", s.values.scalars);
    }
    assert!((s.report.final_cost() - 1.0 / 32.0).abs() < 1e-12);
    assert!(s.report.final_cost() <= s.report.initial_cost);
}

#[test]
fn a_stiffer_prior_moves_the_tension_to_the_fix() {
    // Exercise 1: σ₀ = 0.1 (information 100) — the fix's residual grows.
    let mut g = FactorGraph::new();
    g.add(LinearFactor::new(&[0], &[1.0], 0.0, 100.0).unwrap());
    for f in &micro_chain().factors()[1..] {
        g.add(f.clone());
    }
    let s = gauss_newton(&g, Values::from_scalars(vec![0.0; 3]), &GnConfig::default()).unwrap();
    let prior = g.factors()[0].error(&s.values);
    let fix = g.factors()[3].error(&s.values);
    assert!(fix > 0.125 && prior < 0.125, "prior {prior}, fix {fix}");
}
