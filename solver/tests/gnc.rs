//! Graduated non-convexity over Levenberg–Marquardt: the schedule it runs,
//! where it stops, what it refuses, and an SE(2) loop with a false closure
//! where GNC finds the map that plain Geman–McClure from a bad start misses.

use springs_solver::factors::{Between, LinearFactor, PosePrior};
use springs_solver::kernels::{GncFamily, Kernel, KernelError};
use springs_solver::optimizer::{
    graduated_non_convexity, levenberg_marquardt, BackEnd, GncConfig, GncError, GncTermination,
    GraduatedNonConvexity, LmConfig,
};
use springs_solver::{Factor, FactorGraph, LieGroup, Noise, Se2, Values};

/// One scalar read at `readings` with σ = 1, every reading under `kernel`.
fn scalar_graph(readings: &[f64], kernel: Kernel) -> FactorGraph {
    let mut g = FactorGraph::new();
    for &z in readings {
        g.add(Factor::from(LinearFactor::new(&[0], &[1.0], z, 1.0).unwrap()).with_kernel(kernel));
    }
    g
}

const READINGS: [f64; 6] = [-1.2, -0.5, 0.1, 0.6, 1.0, 12.0];

#[test]
fn gm_schedule_runs_from_mu0_down_to_one() {
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let g = scalar_graph(&READINGS, gm);
    let s = graduated_non_convexity(&g, Values::from_scalars(vec![9.0]), &GncConfig::default())
        .unwrap();
    let r = &s.report;
    assert_eq!(r.family, Some(GncFamily::GemanMcClure));
    assert_eq!(r.targets, vec![0, 1, 2, 3, 4, 5]);
    assert_eq!(r.termination, GncTermination::MuFinal);
    assert_eq!(r.iterations[0].mu, None, "least squares first");
    // Least squares puts x at the mean, 2, so the outlier's residual is 10σ:
    // μ₀ = 2·10²/1² = 200, then ÷1.4 to 1.
    assert!((r.iterations[0].lm.final_cost() - g_ls_cost()).abs() < 1e-9);
    let mus = r.mu_schedule();
    assert!((mus[0] - 200.0).abs() < 1e-6, "{mus:?}");
    for w in mus.windows(2) {
        assert!(w[1] == 1.0 || (w[0] / w[1] - 1.4).abs() < 1e-12, "{w:?}");
    }
    assert_eq!(mus.last(), Some(&1.0));
    assert_eq!(mus.len(), 17, "⌈log 200 / log 1.4⌉ + 1");
    let good = gm_from(0.0, &g);
    assert!(
        (s.values.scalars[0] - good).abs() < 1e-3,
        "{} vs {good}",
        s.values.scalars[0]
    );
    // The outlier ends switched off, the inliers on.
    assert!(s.weights[5] < 1e-3 && s.weights[..5].iter().all(|&w| w > 0.05));
    assert_eq!(
        r.lm_trials(),
        r.iterations.iter().map(|i| i.lm.iterations()).sum()
    );
    // Plain GM from the same start stays with the outlier.
    let plain =
        levenberg_marquardt(&g, Values::from_scalars(vec![9.0]), &LmConfig::default()).unwrap();
    assert!((plain.values.scalars[0] - 12.0).abs() < 0.2);
}

/// Plain LM on `g` from `x0`.
fn gm_from(x0: f64, g: &FactorGraph) -> f64 {
    levenberg_marquardt(g, Values::from_scalars(vec![x0]), &LmConfig::default())
        .unwrap()
        .values
        .scalars[0]
}

fn g_ls_cost() -> f64 {
    let mean = READINGS.iter().sum::<f64>() / 6.0;
    READINGS.iter().map(|z| 0.5 * (mean - z) * (mean - z)).sum()
}

#[test]
fn tls_ends_with_binary_weights() {
    let tls = Kernel::truncated_least_squares(2.0).unwrap();
    let g = scalar_graph(&READINGS, tls);
    let s = graduated_non_convexity(&g, Values::from_scalars(vec![11.0]), &GncConfig::default())
        .unwrap();
    assert!(matches!(
        s.report.termination,
        GncTermination::WeightsConverged | GncTermination::CostConverged
    ));
    let mus = s.report.mu_schedule();
    assert!(mus.windows(2).all(|w| (w[1] / w[0] - 1.4).abs() < 1e-12));
    let w = &s.report.iterations.last().unwrap().weights;
    assert!(w[..5].iter().all(|&x| x > 0.999) && w[5] < 1e-3, "{w:?}");
    assert!(s.values.scalars[0].abs() < 0.05);
}

#[test]
fn stepping_is_the_same_as_running() {
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let g = scalar_graph(&READINGS, gm);
    let start = Values::from_scalars(vec![9.0]);
    let all = graduated_non_convexity(&g, start.clone(), &GncConfig::default()).unwrap();
    let mut gnc = GraduatedNonConvexity::new(&g, start, GncConfig::default()).unwrap();
    assert_eq!(gnc.mu(), None);
    let mut steps = 0;
    while let Some(it) = gnc.step().unwrap() {
        assert!(it.cost.is_finite());
        steps += 1;
        if steps == 1 {
            assert!((gnc.mu().unwrap() - 200.0).abs() < 1e-6);
            assert_eq!(gnc.graph().factors()[5].kernel, Kernel::L2);
        }
    }
    assert!(gnc.is_done() && gnc.step().unwrap().is_none());
    assert_eq!(steps, all.report.iterations.len());
    assert_eq!(gnc.finish(), all);
}

#[test]
fn nothing_to_anneal_is_one_lm_solve() {
    let g = scalar_graph(&READINGS, Kernel::huber(1.0).unwrap());
    let s = graduated_non_convexity(&g, Values::from_scalars(vec![9.0]), &GncConfig::default())
        .unwrap();
    assert_eq!(s.report.termination, GncTermination::NothingToAnneal);
    assert_eq!(s.report.iterations.len(), 1);
    let lm =
        levenberg_marquardt(&g, Values::from_scalars(vec![9.0]), &LmConfig::default()).unwrap();
    assert_eq!(s.values, lm.values);
}

#[test]
fn tls_with_every_residual_inside_is_least_squares() {
    let tls = Kernel::truncated_least_squares(3.0).unwrap();
    let g = scalar_graph(&[0.0, 0.5, -0.4, 0.2], tls);
    let s = graduated_non_convexity(&g, Values::from_scalars(vec![4.0]), &GncConfig::default())
        .unwrap();
    assert_eq!(s.report.termination, GncTermination::AllInliers);
    assert!((s.values.scalars[0] - 0.075).abs() < 1e-9);
}

#[test]
fn refusals() {
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let mut g = scalar_graph(&READINGS, gm);
    let start = Values::from_scalars(vec![0.0]);
    for (mu_step, what) in [(1.0, "mu_step"), (f64::NAN, "mu_step")] {
        let cfg = GncConfig {
            mu_step,
            ..GncConfig::default()
        };
        assert!(matches!(
            GraduatedNonConvexity::new(&g, start.clone(), cfg),
            Err(GncError::BadConfig { what: w, .. }) if w == what
        ));
    }
    let bad_tol = GncConfig {
        weight_tolerance: -1.0,
        ..GncConfig::default()
    };
    assert!(GraduatedNonConvexity::new(&g, start.clone(), bad_tol).is_err());
    if let Some(f) = g.factor_mut(3) {
        f.kernel = Kernel::truncated_least_squares(1.0).unwrap();
    }
    assert_eq!(
        GraduatedNonConvexity::new(&g, start.clone(), GncConfig::default()).err(),
        Some(GncError::MixedFamilies {
            first: 0,
            second: 3
        })
    );
    assert!(matches!(
        graduated_non_convexity(&FactorGraph::new(), start, &GncConfig::default()),
        Err(GncError::Solver(_))
    ));
    assert!(!GncError::MixedFamilies {
        first: 0,
        second: 1
    }
    .to_string()
    .is_empty());
}

#[test]
fn back_ends_by_name() {
    for name in BackEnd::NAMES {
        let b = BackEnd::from_name(name, 1.0).unwrap();
        assert_eq!(b.name(), name);
        assert_eq!(b.is_gnc(), name.starts_with("gnc-"));
    }
    assert_eq!(
        BackEnd::from_name("gnc-gm", 2.0).unwrap().kernel(),
        Kernel::geman_mcclure(2.0).unwrap()
    );
    assert!(matches!(
        BackEnd::from_name("gnc-gm", 0.0),
        Err(KernelError::BadScale { .. })
    ));
    assert!(BackEnd::from_name("tukey", 1.0).is_err());
    // Solving by name: the graph carries the back end's kernel.
    let b = BackEnd::from_name("gnc-gm", 1.0).unwrap();
    let g = scalar_graph(&READINGS, b.kernel());
    let s = b
        .solve(&g, Values::from_scalars(vec![9.0]), &GncConfig::default())
        .unwrap();
    assert!((s.values.scalars[0] - gm_from(0.0, &g)).abs() < 1e-3 && s.gnc.is_some());
    let plain = BackEnd::from_name("gm", 1.0).unwrap();
    let s = plain
        .solve(&g, Values::from_scalars(vec![9.0]), &GncConfig::default())
        .unwrap();
    assert!((s.values.scalars[0] - gm_from(9.0, &g)).abs() < 1e-12 && s.gnc.is_none());
    assert!(
        s.values.scalars[0] > 11.0,
        "plain GM stays with the outlier"
    );
}

/// A pose loop of 16 poses with exact odometry, a true closure x15–x0 and a
/// false one x2–x9 two metres out, Geman–McClure on both closures. The bad
/// start is the map that believes the lie (least squares without the true
/// closure). GNC starts from least squares with both closures, whatever the
/// start, and ends on the clean map with the lie switched off — the same
/// answer plain GM gives from the truth.
#[test]
fn se2_loop_with_a_false_closure() {
    let n = 16;
    let truth: Vec<Se2> = (0..n)
        .map(|i| {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            Se2::new(
                4.0 * a.cos(),
                4.0 * a.sin(),
                a + std::f64::consts::FRAC_PI_2,
            )
        })
        .collect();
    let rel = |i: usize, j: usize| {
        let d = truth[i].inverse().compose(&truth[j]);
        [d.x(), d.y(), d.theta()]
    };
    let odo = Noise::isotropic(0.05).unwrap();
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let mut g = FactorGraph::new();
    let x0 = [truth[0].x(), truth[0].y(), truth[0].theta()];
    g.add(PosePrior::new(0, x0, Noise::isotropic(0.01).unwrap()).unwrap());
    for i in 0..n - 1 {
        g.add(Between::new(i, i + 1, rel(i, i + 1), odo).unwrap());
    }
    let closure =
        g.add(Factor::from(Between::new(n - 1, 0, rel(n - 1, 0), odo).unwrap()).with_kernel(gm));
    let [x, y, t] = rel(2, 9);
    let lie =
        g.add(Factor::from(Between::new(2, 9, [x + 2.0, y, t], odo).unwrap()).with_kernel(gm));

    let values = |poses: Vec<Se2>| Values {
        poses,
        ..Values::new()
    };
    let rmse = |v: &Values| {
        let s: f64 = v
            .poses
            .iter()
            .zip(&truth)
            .map(|(a, b)| (a.translation() - b.translation()).norm_squared())
            .sum();
        (s / n as f64).sqrt()
    };
    // The map that believes the lie: no true closure, the lie under L2.
    let mut believer = g.clone();
    if let Some(f) = believer.factor_mut(closure) {
        f.kernel = Kernel::truncated_least_squares(1e-3).unwrap();
    }
    if let Some(f) = believer.factor_mut(lie) {
        f.kernel = Kernel::L2;
    }
    let bad = levenberg_marquardt(&believer, values(truth.clone()), &LmConfig::default())
        .unwrap()
        .values;

    let gm_truth = levenberg_marquardt(&g, values(truth.clone()), &LmConfig::default()).unwrap();
    let gnc = graduated_non_convexity(&g, bad.clone(), &GncConfig::default()).unwrap();
    let (e_start, e_gnc) = (rmse(&bad), rmse(&gnc.values));
    println!("SE(2) loop: start {e_start:.3} m, GNC {e_gnc:.6} m");
    assert!(e_start > 0.5, "the start believes the lie: {e_start}");
    assert!(e_gnc < 1e-3, "GNC: {e_gnc}");
    assert!((e_gnc - rmse(&gm_truth.values)).abs() < 1e-4);
    assert!(gnc.weights[lie] < 1e-3 && gnc.weights[closure] > 0.99);
}
