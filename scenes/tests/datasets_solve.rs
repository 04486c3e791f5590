//! The shared benchmark files, converted and solved: from the file's initial
//! values our Levenberg–Marquardt must reach the minimum GTSAM 4.3 and
//! tiny-solver 0.18 reach, ½Σ‖r̃‖² with the σ = 1e-3 anchor on pose 0
//! included, to 1e-7 relative. The files are in `tests/datasets/`.
//!
//! Times printed are of this build profile; the report quotes release.

mod common;

use std::time::Instant;

use common::dataset;

use springs_scenes::g2o::{self, FactorSource, ANCHOR_SIGMA};
use springs_solver::optimizer::{levenberg_marquardt, LmConfig, Termination};

/// The config the test pins: the defaults, with a relative tolerance tight
/// enough that the last accepted step is at the noise floor of the cost.
fn config() -> LmConfig {
    LmConfig {
        relative_tolerance: 1e-10,
        ..LmConfig::default()
    }
}

fn solve(name: &str, poses: usize, reference: f64) {
    let path = dataset(name);
    let start = Instant::now();
    let file = g2o::read_file(&path).unwrap();
    let read = start.elapsed();
    let c = g2o::to_factor_graph(&file).unwrap();
    let converted = start.elapsed() - read;
    assert_eq!(c.values.poses.len(), poses);
    assert_eq!(c.graph.len(), file.edges.len() + 1);
    assert_eq!(c.conversion.anchored, Some(0));
    assert_eq!(
        c.conversion.sources.last(),
        Some(&FactorSource::Anchor { id: 0 })
    );
    assert!(
        c.conversion.notes[0].contains("anchored"),
        "{:?}",
        c.conversion.notes
    );
    assert_eq!(ANCHOR_SIGMA, 1e-3);

    let t = Instant::now();
    let s = levenberg_marquardt(&c.graph, c.values.clone(), &config()).unwrap();
    let solve = t.elapsed();
    let r = &s.report;
    let cost = c.graph.cost(&s.values);
    eprintln!(
        "{name}: read {read:?}, convert {converted:?}, LM {solve:?} (this profile): \
         {} trials, {} accepted, J {:.10e} → {:.10e} (reference {reference}), {:?}, nnz(L) {}",
        r.iterations(),
        r.steps().len(),
        r.initial_cost,
        cost,
        r.termination,
        r.nnz_l
    );
    for t in &r.trials {
        eprintln!(
            "  trial {:>2}: J {:.12e} → {:.12e} λ {:.1e} ‖Δ‖ {:.2e} ϱ {:.3} {}",
            t.iteration,
            t.cost_before,
            t.cost,
            t.lambda,
            t.step_norm,
            t.gain_ratio,
            if t.accepted { "accepted" } else { "rejected" }
        );
    }
    assert!(
        matches!(
            r.termination,
            Termination::Converged | Termination::SmallStep
        ),
        "{:?}",
        r.termination
    );
    assert!((cost - r.final_cost()).abs() <= 1e-12 * cost);
    assert!(
        ((cost - reference) / reference).abs() < 1e-7,
        "{name}: J = {cost:.10e}, reference {reference}"
    );

    // The solver's default config (relative tolerance 1e-6) stops a few
    // iterations earlier, still within 1e-7 of the reference.
    let t = Instant::now();
    let d = levenberg_marquardt(&c.graph, c.values.clone(), &LmConfig::default()).unwrap();
    let default_cost = d.report.final_cost();
    eprintln!(
        "{name}: default LmConfig: {} trials in {:?}, J {default_cost:.10e}",
        d.report.iterations(),
        t.elapsed()
    );
    assert!(((default_cost - reference) / reference).abs() < 1e-7);

    // The estimate goes back into the file under the original ids and
    // reads back to the same cost.
    let out = g2o::write_back(&file, &c.conversion, &s.values).unwrap();
    let again = g2o::to_factor_graph(&g2o::read(&g2o::write_g2o(&out)).unwrap()).unwrap();
    let cost_again = c.graph.cost(&again.values);
    assert!(
        ((cost_again - cost) / cost).abs() < 1e-9,
        "{cost_again} vs {cost}"
    );
}

#[test]
fn m3500_reaches_the_reference_minimum() {
    solve("M3500.g2o", 3500, 68.957_439_1);
}

#[test]
fn city10000_reaches_the_reference_minimum() {
    solve("city10000.g2o", 10000, 255.993_725);
}
