//! Converge from any start: the default solve (`optimizer::solve`: the
//! chordal start, Powell's dogleg) reaches the lowest known minimum of
//! every benchmark graph in tests/datasets, from the file's values and from
//! chained odometry, and says honestly when it did not converge; the
//! chapter's Levenberg–Marquardt is still the chapter's (it still stalls on
//! INTEL from the file, as the issue measured).

mod common;

use common::dataset;
use springs_scenes::g2o;
use springs_solver::initialize::{initialize, Init};
use springs_solver::optimizer::{solve, Method, SolveConfig, Solved, Termination};
use springs_solver::{FactorGraph, Values};

fn load(name: &str) -> (FactorGraph, Values) {
    let file = g2o::read_file(dataset(name)).expect("the dataset reads");
    let c = g2o::to_factor_graph(&file).expect("the dataset converts");
    (c.graph, c.values)
}

fn run(graph: &FactorGraph, values: &Values, config: &SolveConfig) -> Solved {
    let s = solve(graph, values, config).expect("the solve runs");
    let r = &s.solution.report;
    println!(
        "{:?}/{:?}: start J {:.9}, J {:.9} after {} trials ({:?}), |g| {:.3e}, predicted {:.3e}",
        config.init,
        config.method,
        s.start_cost,
        r.final_cost(),
        r.iterations(),
        r.termination,
        s.gradient_norm,
        s.predicted_decrease
    );
    s
}

/// The default solve from the file's values and from chained odometry.
fn from_both_starts(name: &str) -> Vec<Solved> {
    let (graph, file) = load(name);
    let odometry = initialize(&graph, &file, Init::Odometry).expect("odometry chains");
    [file, odometry]
        .iter()
        .map(|v| run(&graph, v, &SolveConfig::default()))
        .collect()
}

fn assert_reaches(name: &str, lowest: f64) {
    for s in from_both_starts(name) {
        let j = s.solution.report.final_cost();
        assert!(
            j <= lowest * (1.0 + 1e-9),
            "{name}: J = {j:.9}, lowest known {lowest}"
        );
        assert!(s.converged, "{name}: {}", s.verdict());
    }
}

#[test]
fn intel_reaches_the_lowest_known_minimum_from_both_starts() {
    assert_reaches("INTEL.g2o", 107.919060574);
}

#[test]
fn mitb_escapes_the_local_minimum_from_both_starts() {
    assert_reaches("MITb.g2o", 262.663969);
}

#[test]
fn m3500_and_city10000_keep_their_minima() {
    for (name, minimum) in [("M3500.g2o", 68.9574391), ("city10000.g2o", 255.993725)] {
        for s in from_both_starts(name) {
            let j = s.solution.report.final_cost();
            assert!(
                (j - minimum).abs() <= 1e-8 * minimum.max(1.0) + 5e-8,
                "{name}: J = {j:.10}, pinned {minimum}"
            );
            assert!(s.converged, "{name}: {}", s.verdict());
        }
    }
}

#[test]
fn the_chapters_lm_from_the_file_still_stalls_on_intel_and_says_so() {
    let (graph, file) = load("INTEL.g2o");
    let config = SolveConfig {
        method: Method::LevenbergMarquardt,
        init: Init::File,
        relative_tolerance: 1e-10,
        ..SolveConfig::default()
    };
    let s = run(&graph, &file, &config);
    assert_eq!(s.solution.report.termination, Termination::MaxIterations);
    assert!(s.solution.report.final_cost() > 1000.0);
    assert!(!s.converged);
    assert!(
        s.verdict()
            .starts_with("not converged: stopped on the cap of 100 trials"),
        "{}",
        s.verdict()
    );
}

/// A random pose graph: a drive of 10–60 poses with odometry between
/// consecutive ones, a loop closure for every fifth pose on average, and a
/// prior on pose 0; the start is the odometry chained with a heading drift
/// of 0.01–0.05 rad per step.
fn random_pose_graph(seed: u64) -> (FactorGraph, Values) {
    use springs_scenes::rng::Rng;
    use springs_solver::factors::{Between, PosePrior};
    use springs_solver::{LieGroup, Noise, Se2};

    let mut rng = Rng::new(seed);
    let n = 10 + (rng.next_u64() % 51) as usize;
    let mut truth = vec![Se2::new(0.0, 0.0, 0.0)];
    for _ in 1..n {
        let last = truth[truth.len() - 1];
        truth.push(last.compose(&Se2::new(
            rng.uniform_in(0.5, 1.5),
            rng.normal(0.1),
            rng.uniform_in(-0.8, 0.8),
        )));
    }
    let (st, sr) = (rng.uniform_in(0.01, 0.2), rng.uniform_in(0.005, 0.1));
    let noise = Noise::from_sigmas([st, st, sr]).expect("positive sigmas");
    let measure = |rng: &mut Rng, i: usize, j: usize| {
        let d = truth[i].inverse().compose(&truth[j]);
        [
            d.x() + rng.normal(st),
            d.y() + rng.normal(st),
            d.theta() + rng.normal(sr),
        ]
    };
    let mut graph = FactorGraph::new();
    graph.add(PosePrior::new(0, [0.0, 0.0, 0.0], Noise::isotropic(1e-3).unwrap()).unwrap());
    let mut odometry = Vec::new();
    for i in 0..n - 1 {
        let d = measure(&mut rng, i, i + 1);
        odometry.push(d);
        graph.add(Between::new(i, i + 1, d, noise).unwrap());
    }
    for _ in 0..n / 5 {
        let i = (rng.next_u64() % n as u64) as usize;
        let j = (rng.next_u64() % n as u64) as usize;
        if i.abs_diff(j) > 1 {
            let d = measure(&mut rng, i, j);
            graph.add(Between::new(i, j, d, noise).unwrap());
        }
    }
    let drift = rng.uniform_in(0.01, 0.05);
    let mut start = Values::new();
    start.poses.push(Se2::new(0.0, 0.0, 0.0));
    for d in &odometry {
        let last = start.poses[start.poses.len() - 1];
        start
            .poses
            .push(last.compose(&Se2::new(d[0], d[1], d[2] + drift)));
    }
    (graph, start)
}

#[test]
fn random_pose_graphs_from_a_drifting_start_reach_gauss_newtons_minimum() {
    use springs_solver::optimizer::{gauss_newton, GnConfig};
    let (mut gn_converged, mut lower, mut dogleg_elsewhere) = (0, 0, Vec::new());
    for seed in 0..300 {
        let (graph, start) = random_pose_graph(seed);
        let gn = gauss_newton(&graph, start.clone(), &GnConfig::default()).expect("GN runs");
        if gn.report.termination != Termination::Converged {
            continue;
        }
        gn_converged += 1;
        let j_gn = gn.report.final_cost();
        // The default: the chordal start, then the dogleg.
        let s = solve(&graph, &start, &SolveConfig::default()).expect("the default solve runs");
        let j = s.solution.report.final_cost();
        assert!(
            j <= j_gn * (1.0 + 1e-6) + 1e-9,
            "seed {seed}: J = {j:.12} above GN's {j_gn:.12} ({})",
            s.verdict()
        );
        assert!(s.converged, "seed {seed}: {}", s.verdict());
        if j < j_gn * (1.0 - 1e-6) {
            lower += 1;
        }
        // The dogleg alone, from GN's own start: a trust region may settle
        // in another basin than Gauss–Newton's undamped steps, but rarely.
        let from_start = SolveConfig {
            init: Init::File,
            ..SolveConfig::default()
        };
        let d = solve(&graph, &start, &from_start).expect("the dogleg runs");
        assert!(
            d.converged,
            "seed {seed}, dogleg from the start: {}",
            d.verdict()
        );
        let jd = d.solution.report.final_cost();
        if jd > j_gn * (1.0 + 1e-6) + 1e-9 {
            dogleg_elsewhere.push((seed, jd, j_gn));
        }
    }
    println!(
        "GN converged on {gn_converged} of 300; the default went lower on {lower}; \
         the dogleg from GN's start stopped in another minimum on {:?}",
        dogleg_elsewhere
    );
    assert!(gn_converged >= 150, "GN converged on only {gn_converged}");
    assert!(
        dogleg_elsewhere.len() * 50 <= gn_converged,
        "the dogleg from GN's start missed GN's minimum on {} of {gn_converged}",
        dogleg_elsewhere.len()
    );
}
