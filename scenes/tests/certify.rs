//! The certificate of global optimality on the benchmark graphs (issue 21):
//! SE-Sync's optimal objective on city10000 under its weighting, M3500
//! certified, MITb's Gauss–Newton local minimum refused with a way out,
//! and a perturbed optimum refused.
//!
//! city10000 takes about 10 s here (tests compile our crates at opt-level
//! 1); run just these with `cargo test -p springs-scenes --test certify`.

mod common;

use common::dataset;
use springs_scenes::g2o;
use springs_solver::certify::{certify, escape, verify, ChordalProblem, Weighting};
use springs_solver::optimizer::{gauss_newton, GnConfig};
use springs_solver::{FactorGraph, Se2, Values};

/// The file's graph, solved by Gauss–Newton from the file's values.
fn solved(name: &str) -> (FactorGraph, Values, f64) {
    let file = g2o::read_file(dataset(name)).unwrap();
    let converted = g2o::to_factor_graph(&file).unwrap();
    let config = GnConfig {
        relative_tolerance: 1e-10,
        ..GnConfig::default()
    };
    let solution = gauss_newton(&converted.graph, converted.values, &config).unwrap();
    let cost = solution.report.final_cost();
    (converted.graph, solution.values, cost)
}

#[test]
fn city10000_reproduces_se_syncs_optimum_and_is_certified() {
    let (graph, values, j) = solved("city10000.g2o");
    assert!((j - 255.993725).abs() < 1e-5, "J = {j}");
    let c = certify(&graph, &values, Weighting::SeSync).unwrap();
    // SE-Sync, IJRR 2019, Table 1: 6.386e2 (their objective has no ½).
    assert_eq!(format!("{:.3e}", c.objective), "6.386e2");
    assert!(c.certified, "{c:?}");
    assert!(c.lower_bound <= c.objective);
    assert!(
        c.relative_suboptimality() < 1e-4,
        "{}",
        c.relative_suboptimality()
    );
    // Under the lower-bound weighting, our own cost is within 0.02 % of J*.
    let b = certify(&graph, &values, Weighting::Bound).unwrap();
    assert!(b.certified);
    let gap = b.geodesic_gap().unwrap();
    assert!(gap > 0.0 && gap < 2e-4, "gap {gap}");
}

#[test]
fn m3500_is_certified_under_both_weightings() {
    let (graph, values, j) = solved("M3500.g2o");
    assert!((j - 68.9574391).abs() < 1e-6, "J = {j}");
    for weighting in [Weighting::SeSync, Weighting::Bound] {
        let c = certify(&graph, &values, weighting).unwrap();
        assert!(c.certified, "{weighting:?}: {c:?}");
        assert!(c.lower_bound <= c.objective);
        assert!(c.relative_suboptimality() < 1e-4, "{weighting:?}");
    }
    let b = certify(&graph, &values, Weighting::Bound).unwrap();
    let gap = b.geodesic_gap().unwrap();
    assert!(gap > 0.0 && gap < 2e-4, "gap {gap}");
    // The chordal optimum under the bound weighting is below J* indeed.
    assert!(b.objective < j);
}

#[test]
fn mitb_local_minimum_is_not_certified_and_the_escape_direction_leads_lower() {
    let (graph, values, j) = solved("MITb.g2o");
    assert!((j - 385.1195).abs() < 1e-3, "J = {j}");
    for weighting in [Weighting::SeSync, Weighting::Bound] {
        let c = certify(&graph, &values, weighting).unwrap();
        assert!(!c.certified, "{weighting:?}");
        assert!(c.geodesic_gap().is_none());
        let (eigenvalue, _) = c.escape.as_ref().unwrap();
        assert!(*eigenvalue < -c.eta, "{eigenvalue}");
        // A step along the eigenvector, refined in rank 3, goes lower.
        let problem = ChordalProblem::from_graph(&graph, values.poses.len(), weighting).unwrap();
        let out = escape(&problem, &c).unwrap().expect("a step that lowers F");
        assert!(
            out.lifted_cost < 0.9 * c.objective,
            "{} vs {}",
            out.lifted_cost,
            c.objective
        );
    }
}

#[test]
fn a_perturbed_optimum_is_refused_and_certified_again_once_refined() {
    let (graph, values, _) = solved("M3500.g2o");
    let exact = verify(&graph, &values, Weighting::Bound).unwrap();
    // The Gauss–Newton optimum of J is not a critical point of F either,
    // but close: within the certificate's η? Whatever it is, a clear
    // perturbation must be refused.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut perturbed = values.clone();
    perturbed.poses = values
        .poses
        .iter()
        .map(|x| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            Se2::new(x.x(), x.y(), x.theta() + 0.1 * u)
        })
        .collect();
    let refused = verify(&graph, &perturbed, Weighting::Bound).unwrap();
    assert!(!refused.certified, "{refused:?}");
    assert!(refused.objective > exact.objective);
    let again = certify(&graph, &perturbed, Weighting::Bound).unwrap();
    assert!(again.certified);
    assert!((again.objective - exact.objective).abs() < 1e-6 * exact.objective);
}

#[test]
fn the_apartment_with_its_sightings_is_certified_and_a_wrong_map_is_not() {
    use springs_scenes::apartment::apartment;
    use springs_solver::certify::{verdict, Verdict};
    use springs_solver::optimizer::{levenberg_marquardt, LmConfig};
    let scene = apartment(42);
    let graph = scene.graph();
    let solved = levenberg_marquardt(graph, scene.initial.clone(), &LmConfig::default())
        .unwrap()
        .values;
    let j = graph.cost(&solved);
    for weighting in [Weighting::Bound, Weighting::SeSync] {
        let c = certify(graph, &solved, weighting).unwrap();
        assert!(c.certified, "{weighting:?}: {c:?}");
        assert!(c.lower_bound <= c.objective, "{weighting:?}");
        assert!(
            c.relative_suboptimality() < 1e-5,
            "{weighting:?}: {}",
            c.relative_suboptimality()
        );
    }
    // Under the bound weights the certified bound is below J*, so below J.
    match verdict(graph, &solved) {
        Verdict::Certified {
            lower_bound, cost, ..
        } => {
            assert!(
                lower_bound > 0.3 * j && lower_bound < j,
                "{lower_bound} vs J {j}"
            );
            assert_eq!(cost, j);
        }
        v => panic!("{v}"),
    }
    // The map with every pose turned a quarter turn about its own centre
    // (sightings now point the wrong way) is a critical point nowhere near
    // the optimum: refined from there it must either reach the optimum's F
    // or be refused.
    let mut wrong = solved.clone();
    for p in wrong.poses.iter_mut() {
        *p = Se2::new(p.x(), p.y(), p.theta() + std::f64::consts::FRAC_PI_2);
    }
    let best = certify(graph, &solved, Weighting::Bound).unwrap();
    let c = certify(graph, &wrong, Weighting::Bound).unwrap();
    assert!(
        !c.certified || (c.objective - best.objective).abs() <= 1e-6 * best.objective,
        "a wrong map certified at F {} against the optimum's {}",
        c.objective,
        best.objective
    );
}
