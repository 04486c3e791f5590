//! Hard graphs: information spanning twelve orders of magnitude. Our LM
//! (Marquardt's diagonal, clamped to [1e-6, 1e32]) reaches the minimum
//! Gauss–Newton reaches, and takes the same steps whatever the overall
//! scale of the information; the same LM with an unscaled λI (both clamps
//! at 1) slows down, then stops on the cap, as the information shrinks
//! beside λ.
//!
//! Measured (seeds 1 / 7 / 42, dead-reckoning start): ours 31 / 58 / 28
//! trials at every scale; λI 5 / 6 trials at scale 1 but 27 / 55 at 1e-12.
//! From a start whose headings drift 0.01 rad per step, the chapter's LM
//! needs 57 / 92 trials and stops on the 100-trial cap for seed 42 (1.3e-6
//! above the minimum); at 0.03 rad GN and λI converge in 6 while it stops
//! on the cap 98× above the minimum (seed 1) with λ stuck near 0.3 — the
//! Marquardt diagonal over-damps the valley. The default solve (Powell's
//! dogleg, from that start or from the chordal one) converges there: the
//! last test.

use springs_scenes::ill_conditioned::{ill_conditioned, information_range, IllConditioned};
use springs_scenes::scene::Scene;
use springs_solver::initialize::Init;
use springs_solver::optimizer::{
    gauss_newton, levenberg_marquardt, solve, GnConfig, LmConfig, Solution, SolveConfig,
    Termination,
};

const SEEDS: [u64; 3] = [1, 7, 42];

/// Information in [1, 1e12] (INTEL-like), or the same graph scaled into
/// [1e-6, 1e6]: the same minimizer, the cost times 1e-6.
fn scene(seed: u64, information_scale: f64) -> Scene {
    scene_from(seed, information_scale, 0.0)
}

fn scene_from(seed: u64, information_scale: f64, start_turn_bias: f64) -> Scene {
    let cfg = IllConditioned {
        information_scale,
        start_turn_bias,
        ..IllConditioned::default()
    };
    ill_conditioned(&cfg, seed)
}

fn lm(s: &Scene, config: &LmConfig) -> Solution {
    levenberg_marquardt(s.graph(), s.initial.clone(), config).expect("LM solves")
}

fn gn(s: &Scene) -> Solution {
    let config = GnConfig {
        max_iterations: 200,
        ..GnConfig::default()
    };
    gauss_newton(s.graph(), s.initial.clone(), &config).expect("GN solves")
}

fn plain_lambda_identity() -> LmConfig {
    LmConfig {
        min_diagonal: 1.0,
        max_diagonal: 1.0,
        ..LmConfig::default()
    }
}

#[test]
fn the_information_spans_twelve_orders_of_magnitude() {
    for seed in SEEDS {
        let (lo, hi) = information_range(&scene(seed, 1.0));
        assert!(lo >= 1.0 && hi <= 1e12, "{lo:e} … {hi:e}");
        assert!(hi / lo > 1e11, "seed {seed}: only {lo:e} … {hi:e}");
    }
}

#[test]
fn lm_with_the_clamped_marquardt_diagonal_reaches_the_gauss_newton_minimum() {
    for (scale, bias) in [(1.0, 0.0), (1e-6, 0.0), (1e-12, 0.0)] {
        for seed in SEEDS {
            let s = scene_from(seed, scale, bias);
            let g = gn(&s);
            let ours = lm(&s, &LmConfig::default());
            let (j_gn, j_lm) = (g.report.final_cost(), ours.report.final_cost());
            println!(
                "scale {scale:e} seed {seed}: J0 = {:.6e}, GN {j_gn:.12e} in {}, \
                 LM {j_lm:.12e} in {} ({:?})",
                g.report.initial_cost,
                g.report.iterations(),
                ours.report.iterations(),
                ours.report.termination
            );
            assert_eq!(g.report.termination, Termination::Converged);
            assert!(
                !matches!(
                    ours.report.termination,
                    Termination::MaxIterations | Termination::LambdaTooLarge
                ),
                "scale {scale:e} seed {seed}: LM stopped on {:?}",
                ours.report.termination
            );
            assert!(
                (j_lm - j_gn).abs() <= 1e-6 * j_gn,
                "scale {scale:e} seed {seed}: LM {j_lm:e} vs GN {j_gn:e}"
            );
            assert!(
                j_gn < 1e-3 * g.report.initial_cost,
                "the start is far from the minimum"
            );
        }
    }
}

#[test]
fn lm_takes_the_same_steps_whatever_the_scale_of_the_information() {
    for seed in SEEDS {
        let a = lm(&scene(seed, 1.0), &LmConfig::default()).report;
        let b = lm(&scene(seed, 1e-6), &LmConfig::default()).report;
        println!("seed {seed}: {} trials at scale 1 and 1e-6", a.iterations());
        assert_eq!(a.iterations(), b.iterations(), "seed {seed}");
        for (x, y) in a.trials.iter().zip(&b.trials) {
            assert_eq!(x.accepted, y.accepted, "seed {seed} trial {}", x.iteration);
            let dl = (x.lambda - y.lambda).abs() / x.lambda;
            let dj = (x.cost * 1e-6 - y.cost).abs() / y.cost;
            assert!(
                dl <= 1e-4 && dj <= 1e-9,
                "seed {seed} trial {}: λ {dl:e}, J {dj:e}",
                x.iteration
            );
        }
    }
}

#[test]
fn an_unscaled_lambda_identity_slows_down_as_the_information_shrinks() {
    // The control: λI damps a direction by λ / (its information), so the
    // same graph scaled into [1e-12, 1] costs it several times the trials.
    for seed in SEEDS {
        let natural = lm(&scene(seed, 1.0), &plain_lambda_identity()).report;
        let small = lm(&scene(seed, 1e-12), &plain_lambda_identity()).report;
        println!(
            "seed {seed}: λI {} trials at scale 1, {} at 1e-12 ({:?})",
            natural.iterations(),
            small.iterations(),
            small.termination
        );
        assert!(
            small.iterations() >= 4 * natural.iterations(),
            "seed {seed}: λI took {} then {} trials",
            natural.iterations(),
            small.iterations()
        );
    }
    // With a little heading drift in the start it runs out of trials.
    let s = scene_from(7, 1e-12, 0.01);
    let stalled = lm(&s, &plain_lambda_identity()).report;
    assert_eq!(stalled.termination, Termination::MaxIterations);
    let ours = lm(&s, &LmConfig::default()).report;
    assert_eq!(ours.termination, Termination::Converged);
}

#[test]
fn the_default_solve_converges_from_a_drifting_start() {
    for bias in [0.01, 0.02, 0.03] {
        for seed in SEEDS {
            let s = scene_from(seed, 1.0, bias);
            let j_gn = gn(&s).report.final_cost();
            for init in [Init::File, Init::Chordal] {
                let config = SolveConfig {
                    init,
                    ..SolveConfig::default()
                };
                let solved = solve(s.graph(), &s.initial, &config).expect("the solve runs");
                let j = solved.solution.report.final_cost();
                println!(
                    "bias {bias} seed {seed} {init}: J {j:.12e} (GN {j_gn:.12e}) in {} trials",
                    solved.solution.report.iterations()
                );
                assert!(
                    solved.converged,
                    "bias {bias} seed {seed} {init}: {}",
                    solved.verdict()
                );
                assert!(
                    j <= j_gn * (1.0 + 1e-6),
                    "bias {bias} seed {seed} {init}: J {j:e} vs GN {j_gn:e}"
                );
            }
        }
    }
}
