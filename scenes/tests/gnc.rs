//! The escalation ladder on the Apartment with the chapter's 1.6 m lie:
//! graduated non-convexity from the bad start reaches the clean map where
//! plain Geman–McClure from the same start does not; GNC does not care where
//! it starts; TLS and DCS reject the lie too.
//!
//! Scope: the chapter's factrs listing puts the kernel on the loop closures
//! (`KernelScope::LoopClosures`, the true and the false one); the scene's bad
//! start is built to trap Geman–McClure when the kernel is on every factor
//! (`KernelScope::All`). GNC anneals whichever factors carry the kernel, so
//! both are tested.
//!
//! Every test prints its numbers (`cargo test -p springs-scenes --test gnc
//! -- --nocapture`).

use springs_scenes::apartment::{
    apartment, apartment_bad_start, initial_estimate, Start, DEFAULT_SEED,
};
use springs_scenes::chapter::{smooth, with_false_closure, KernelScope};
use springs_scenes::outliers::FalseClosure;
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::kernels::GncFamily;
use springs_solver::optimizer::{
    graduated_non_convexity, levenberg_marquardt, BackEnd, GncConfig, GncSolution, GncTermination,
    LmConfig, Termination,
};
use springs_solver::{Kernel, Values};

fn clean_rmse() -> f64 {
    let clean = apartment(DEFAULT_SEED);
    let y = smooth(&clean, &clean.initial).unwrap().values;
    clean.trajectory_rmse(&y).unwrap()
}

/// The Apartment with the false closure and `kernel` on both loop closures.
fn lied_to(kernel: Kernel) -> (Scene, usize) {
    with_false_closure(
        &apartment(DEFAULT_SEED),
        &FalseClosure::default(),
        kernel,
        KernelScope::LoopClosures,
    )
    .unwrap()
}

fn turn_biased(scene: &Scene, extra_turn_bias: f64) -> Values {
    initial_estimate(scene, Start::BadOdometry { extra_turn_bias }).unwrap()
}

fn rmse_gm(scene: &Scene, start: &Values) -> f64 {
    scene
        .trajectory_rmse(&smooth(scene, start).unwrap().values)
        .unwrap()
}

fn rmse_gnc(scene: &Scene, start: &Values) -> (f64, GncSolution) {
    let s = graduated_non_convexity(scene.graph(), start.clone(), &GncConfig::default()).unwrap();
    (scene.trajectory_rmse(&s.values).unwrap(), s)
}

/// The contrast the scene's bad start is built for: Geman–McClure(1) on
/// *every* factor (`KernelScope::All`), where plain GM from the bad start
/// settles on a self-consistent wrong map. The clean graph is solved with
/// the same kernel on every factor, from dead reckoning — GM(1) also
/// down-weights honest 1σ residuals, so its clean map is not the L2 one.
#[test]
fn gnc_from_the_bad_start_reaches_the_clean_map_where_plain_gm_does_not() {
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let mut clean = apartment(DEFAULT_SEED);
    let l2_clean = rmse_gm(&clean, &clean.initial.clone());
    clean.set_kernel(gm);
    let clean_rmse = rmse_gm(&clean, &clean.initial.clone());
    let (scene, k) = with_false_closure(
        &apartment(DEFAULT_SEED),
        &FalseClosure::default(),
        gm,
        KernelScope::All,
    )
    .unwrap();
    // w15.1's bad start: the front end that believed the lie (the merely
    // bad start, turns +80 %, does not trap plain GM on this Apartment).
    let bad = initial_estimate(&scene, Start::Relocalized).unwrap();
    // Plain GM gets all the LM trials it wants, so that the worse map is
    // where it converges and not where a cap stopped it (on this Apartment
    // it converges in 35, inside the default 100; an earlier one needed more).
    let patient = LmConfig {
        max_iterations: 2000,
        ..LmConfig::default()
    };
    let plain = levenberg_marquardt(scene.graph(), bad.clone(), &patient).unwrap();
    assert_ne!(plain.report.termination, Termination::MaxIterations);
    let plain_rmse = scene.trajectory_rmse(&plain.values).unwrap();
    let (gnc, s) = rmse_gnc(&scene, &bad);
    let r = &s.report;
    println!(
        "GM(1) on every factor, from the relocalized bad start: \
         clean graph {clean_rmse:.4} m (L2: {l2_clean:.4} m) | plain GM {plain_rmse:.4} m \
         (J {:.2}, {} LM trials) | GNC-GM {gnc:.4} m (J {:.2}, {} outer iterations, {} LM \
         trials, μ₀ = {:.1}); false closure e = {:.1}σ, w = {:.1e}",
        plain.report.final_cost(),
        plain.report.iterations(),
        scene.graph().cost(&s.values),
        r.iterations.len(),
        r.lm_trials(),
        r.mu_schedule().first().copied().unwrap_or(f64::NAN),
        scene.graph().factors()[k].error(&s.values),
        s.weights[k],
    );
    assert_eq!(r.family, Some(GncFamily::GemanMcClure));
    assert_eq!(
        r.targets.len(),
        scene.graph().len(),
        "every factor is annealed"
    );
    assert_eq!(r.termination, GncTermination::MuFinal);
    assert!(gnc <= 1.1 * clean_rmse, "GNC {gnc} vs clean {clean_rmse}");
    assert!(
        plain_rmse > 1.1 * clean_rmse,
        "plain GM {plain_rmse} vs clean {clean_rmse}"
    );
    assert!(s.weights[k] < 1e-4, "the false closure is switched off");
    // A lower minimum of the same objective, not just a different one.
    assert!(scene.graph().cost(&s.values) < plain.report.final_cost());
}

/// The chapter's listing: GM(1) on the loop closures only. GNC from the bad
/// start lands within 10 % of the clean least-squares map.
#[test]
fn on_the_loop_closures_gnc_from_the_bad_start_matches_the_clean_map() {
    let clean = clean_rmse();
    let (scene, k) = lied_to(Kernel::geman_mcclure(1.0).unwrap());
    let bad = apartment_bad_start(DEFAULT_SEED);
    let (gnc, s) = rmse_gnc(&scene, &bad);
    println!(
        "GM(1) on the loop closures, from the bad start: clean {clean:.4} m | plain GM {:.4} m | \
         GNC-GM {gnc:.4} m ({} outer iterations, {} LM trials)",
        rmse_gm(&scene, &bad),
        s.report.iterations.len(),
        s.report.lm_trials()
    );
    assert_eq!(
        s.report.targets.len(),
        2,
        "the true and the false loop closure"
    );
    assert!(gnc <= 1.1 * clean, "GNC {gnc} vs clean {clean}");
    assert!(s.weights[k] < 1e-4);
}

/// GNC's first solve is least squares, so where it starts does not matter
/// (as long as least squares converges): from dead reckoning, from the
/// scene's bad start and from a worse one it lands on one map, and never on
/// a worse one than plain GM.
#[test]
fn gnc_does_not_care_where_it_starts() {
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let (scene, k) = lied_to(gm);
    let starts = [
        ("dead reckoning", scene.initial.clone()),
        ("bad start", apartment_bad_start(DEFAULT_SEED)),
        ("worse start", turn_biased(&scene, 0.8)),
    ];
    let (reference, _) = rmse_gnc(&scene, &scene.initial);
    for (name, start) in &starts {
        let plain = rmse_gm(&scene, start);
        let (gnc, s) = rmse_gnc(&scene, start);
        println!(
            "GM(1) from {name}: plain {plain:.4} m, GNC {gnc:.4} m ({} outer, {} LM trials), \
             false closure e = {:.1}σ w = {:.1e}",
            s.report.iterations.len(),
            s.report.lm_trials(),
            scene.graph().factors()[k].error(&s.values),
            s.weights[k]
        );
        assert!(
            (gnc - reference).abs() < 1e-3,
            "{name}: {gnc} vs {reference}"
        );
        assert!(gnc <= plain + 1e-3, "{name}: GNC {gnc} vs plain {plain}");
        assert!(s.weights[k] < 1e-4);
    }
}

#[test]
fn gnc_by_name_is_what_w15_1_calls() {
    let b = BackEnd::from_name("gnc-gm", 1.0).unwrap();
    let (scene, _) = lied_to(b.kernel());
    let s = b
        .solve(
            scene.graph(),
            apartment_bad_start(DEFAULT_SEED),
            &GncConfig::default(),
        )
        .unwrap();
    assert!(scene.trajectory_rmse(&s.values).unwrap() <= 1.1 * clean_rmse());
    assert!(s.gnc.is_some());
}

#[test]
fn gnc_tls_rejects_the_lie_from_the_bad_start() {
    let clean = clean_rmse();
    // TLS's threshold at 3σ on the loop closures.
    let (scene, k) = lied_to(Kernel::truncated_least_squares(3.0).unwrap());
    let (rmse, s) = rmse_gnc(&scene, &apartment_bad_start(DEFAULT_SEED));
    println!(
        "GNC-TLS(3) from the bad start {rmse:.4} m ({} outer iterations, {:?}); \
         false closure w = {}",
        s.report.iterations.len(),
        s.report.termination,
        s.weights[k]
    );
    assert!(rmse <= 1.1 * clean, "{rmse} vs {clean}");
    assert_eq!(s.weights[k], 0.0);
    let true_closure = scene.indices_of(FactorKind::LoopClosure)[0];
    assert_eq!(s.weights[true_closure], 1.0);
}

#[test]
fn dcs_on_the_loop_closures() {
    let clean = clean_rmse();
    let (scene, k) = lied_to(Kernel::dcs(1.0).unwrap());
    let dr = smooth(&scene, &scene.initial).unwrap();
    let (a, b) = (
        scene.trajectory_rmse(&dr.values).unwrap(),
        rmse_gm(&scene, &apartment_bad_start(DEFAULT_SEED)),
    );
    println!(
        "DCS(Φ = 1): from dead reckoning {a:.4} m (false closure e = {:.1}σ, w = {:.1e}), \
         from the bad start {b:.4} m; clean {clean:.4} m",
        scene.graph().factors()[k].error(&dr.values),
        scene.weight(k, &dr.values).unwrap()
    );
    assert!(a <= 1.1 * clean, "{a} vs {clean}");
    assert!(scene.weight(k, &dr.values).unwrap() < 1e-4);
}
