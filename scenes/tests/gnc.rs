//! The escalation ladder on the Apartment with the chapter's 1.6 m lie, the
//! robust kernel on both loop closures (the factrs listing's scope):
//! graduated non-convexity from a bad start reaches the clean map where plain
//! Geman–McClure from the same start does not; GNC does not care where it
//! starts; TLS and DCS reject the lie too.
//!
//! Every test prints its numbers (`cargo test -p springs-scenes --test gnc
//! -- --nocapture`).

use springs_scenes::apartment::{
    apartment, apartment_bad_start, initial_estimate, Start, BAD_START_TURN_BIAS, DEFAULT_SEED,
};
use springs_scenes::chapter::{smooth, with_false_closure, KernelScope};
use springs_scenes::outliers::FalseClosure;
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::kernels::GncFamily;
use springs_solver::optimizer::{graduated_non_convexity, BackEnd, GncConfig, GncTermination};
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

fn rmse_gnc(scene: &Scene, start: &Values) -> (f64, springs_solver::optimizer::GncSolution) {
    let s = graduated_non_convexity(scene.graph(), start.clone(), &GncConfig::default()).unwrap();
    (scene.trajectory_rmse(&s.values).unwrap(), s)
}

/// The least over-reported turns (searched in steps of 0.05 from the
/// scene's own bad start) from which plain GM lands on a map at least twice
/// as bad as the one it finds from dead reckoning, while least squares from
/// there still finds its dead-reckoning answer (so the start is bad for the
/// redescending kernel, not for least squares).
fn trapping_start(scene: &Scene, l2: &Scene) -> Option<(f64, Values)> {
    let gm_dr = rmse_gm(scene, &scene.initial);
    let l2_dr = rmse_gm(l2, &l2.initial);
    (0..=20)
        .map(|i| BAD_START_TURN_BIAS + 0.05 * f64::from(i))
        .map(|b| (b, turn_biased(scene, b)))
        .find(|(_, start)| {
            rmse_gm(scene, start) > 2.0 * gm_dr && (rmse_gm(l2, start) - l2_dr).abs() < 1e-3
        })
}

#[test]
fn gnc_reaches_the_clean_map_where_gm_from_the_same_bad_start_does_not() {
    let clean = clean_rmse();
    // GM(2): at the time of writing GM(1)'s own optimum is 0.219 m against a
    // clean 0.160 m (the true closure sits at 0.53σ and GM(1) weighs it 0.3);
    // from c = 2 on the redescending optimum is within 10 % of clean.
    let gm = Kernel::geman_mcclure(2.0).unwrap();
    let (scene, k) = lied_to(gm);
    let (l2, _) = lied_to(Kernel::L2);
    let (bias, start) = trapping_start(&scene, &l2)
        .expect("some turn bias traps plain GM while least squares survives it");
    let plain = rmse_gm(&scene, &start);
    let (gnc, s) = rmse_gnc(&scene, &start);
    let r = &s.report;
    println!(
        "GM(2) on the loop closures, every turn over-reported by a further {bias:.2}: \
         clean {clean:.4} m | plain GM {plain:.4} m | GNC-GM {gnc:.4} m \
         ({} outer iterations, {} LM trials, μ₀ = {:.1}); false closure w = {:.1e}",
        r.iterations.len(),
        r.lm_trials(),
        r.mu_schedule().first().copied().unwrap_or(f64::NAN),
        s.weights[k],
    );
    assert_eq!(r.family, Some(GncFamily::GemanMcClure));
    assert_eq!(r.targets.len(), 2, "the true and the false loop closure");
    assert_eq!(r.termination, GncTermination::MuFinal);
    assert!(gnc <= 1.1 * clean, "GNC {gnc} vs clean {clean}");
    assert!(plain > 1.1 * clean, "plain GM {plain} vs clean {clean}");
    assert!(s.weights[k] < 1e-3, "the false closure is switched off");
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
    let b = BackEnd::from_name("gnc-gm", 2.0).unwrap();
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
