//! Where an LM solve's time goes: the full solve (with and without building
//! the workspace), and one iteration's phases — linearize, factorize, solve,
//! retract, cost — on the Apartment scene and the g2o datasets.
//!
//! ```text
//! cargo run --release -p springs-bench --bin breakdown [-- OPTIONS]
//!   --only NAME      apartment | m3500 | city10000 | a g2o path (default: all three)
//!   --runs N         timed repetitions per measurement (default 9)
//!   --solve-only     run N LM solves reusing one workspace and nothing else (for callgrind / dhat)
//!   --full-only      run N LM solves, each building its workspace, and nothing else
//!   --setup          the workspace's setup, phase by phase (medians)
//!   --lambda0 X      LM's initial damping (default: the chapter's 1e-3)
//!   --ordering NAME  amd | min-degree (default: amd, the solver's default)
//! ```

use springs_bench::median_ms;
use springs_scenes::apartment::{apartment, DEFAULT_SEED};
use springs_scenes::g2o;
use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{LevenbergMarquardt, LmConfig, Workspace};
use springs_solver::{FactorGraph, Ordering, Values};

struct Problem {
    name: String,
    graph: FactorGraph,
    values: Values,
}

fn load(name: &str) -> Problem {
    let path = match name {
        "apartment" => {
            let s = apartment(DEFAULT_SEED);
            return Problem {
                name: name.into(),
                graph: s.graph().clone(),
                values: s.initial.clone(),
            };
        }
        "m3500" => dataset("M3500.g2o"),
        "city10000" => dataset("city10000.g2o"),
        other => other.to_string(),
    };
    let file = g2o::read_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let c = g2o::to_factor_graph(&file).unwrap_or_else(|e| panic!("{path}: {e}"));
    Problem {
        name: name.into(),
        graph: c.graph,
        values: c.values,
    }
}

/// `tests/datasets/NAME` in the repository.
fn dataset(name: &str) -> String {
    format!("{}/../tests/datasets/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn arg<T: std::str::FromStr>(args: &[String], flag: &str) -> Option<T> {
    args.iter()
        .position(|a| a == flag)
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = arg(&args, "--runs").unwrap_or(9);
    let lambda0: f64 = arg(&args, "--lambda0").unwrap_or(LmConfig::default().lambda_initial);
    let ordering = match arg::<String>(&args, "--ordering").as_deref() {
        Some("min-degree") => Ordering::MinimumDegree,
        _ => Ordering::Amd,
    };
    let names: Vec<String> = match arg::<String>(&args, "--only") {
        Some(n) => vec![n],
        None => ["apartment", "m3500", "city10000"]
            .map(String::from)
            .to_vec(),
    };
    let config = LmConfig {
        lambda_initial: lambda0,
        ordering: ordering.clone(),
        ..LmConfig::default()
    };
    let solve_only = args.iter().any(|a| a == "--solve-only");
    let full_only = args.iter().any(|a| a == "--full-only");
    let setup = args.iter().any(|a| a == "--setup");

    for name in &names {
        let p = load(name);
        if setup {
            setup_phases(&p, &ordering, runs);
            continue;
        }
        if full_only {
            for _ in 0..runs {
                let mut ws = Workspace::new(&p.graph, &p.values, &ordering).expect("workspace");
                let lm =
                    LevenbergMarquardt::new(&p.graph, &mut ws, p.values.clone(), config.clone())
                        .expect("lm");
                std::hint::black_box(lm.run(&p.graph, &mut ws).expect("solve"));
            }
            continue;
        }
        if solve_only {
            let mut ws = Workspace::new(&p.graph, &p.values, &ordering).expect("workspace");
            for _ in 0..runs {
                let lm =
                    LevenbergMarquardt::new(&p.graph, &mut ws, p.values.clone(), config.clone())
                        .expect("lm");
                let s = lm.run(&p.graph, &mut ws).expect("solve");
                std::hint::black_box(s);
            }
            continue;
        }
        report(&p, &ordering, &config, runs);
    }
}

fn report(p: &Problem, ordering: &Ordering, config: &LmConfig, runs: usize) {
    let (graph, values) = (&p.graph, &p.values);
    let t_ws = median_ms(runs, || {
        std::hint::black_box(Workspace::new(graph, values, ordering).expect("workspace"));
    });
    let mut ws = Workspace::new(graph, values, ordering).expect("workspace");
    let mut solution = None;
    let t_full = median_ms(runs, || {
        let mut ws = Workspace::new(graph, values, ordering).expect("workspace");
        let lm =
            LevenbergMarquardt::new(graph, &mut ws, values.clone(), config.clone()).expect("lm");
        solution = Some(lm.run(graph, &mut ws).expect("solve"));
    });
    let t_reuse = median_ms(runs, || {
        let lm =
            LevenbergMarquardt::new(graph, &mut ws, values.clone(), config.clone()).expect("lm");
        std::hint::black_box(lm.run(graph, &mut ws).expect("solve"));
    });
    let s = solution.expect("at least one run");
    let trials = s.report.trials.len();
    let accepted = s.report.trials.iter().filter(|t| t.accepted).count();
    let t_lin = median_ms(runs, || ws.linearize(graph, values).expect("linearize"));
    let t_fac = median_ms(runs, || ws.factorize().expect("factorize"));
    let t_cost = median_ms(runs, || {
        std::hint::black_box(graph.cost(values));
    });
    let t_retract = median_ms(runs, || {
        let delta = vec![0.0; ws.pattern().dim()];
        std::hint::black_box(values.retract(&delta, ws.pattern().index()));
    });
    println!(
        "{} ({} unknowns, {} factors, {}, λ₀ = {:e}): J = {:.9}, {trials} trials ({accepted} accepted)",
        p.name,
        ws.pattern().dim(),
        graph.len(),
        ordering.name(),
        config.lambda_initial,
        graph.cost(&s.values),
    );
    println!(
        "  full solve {t_full:.3} ms (workspace {t_ws:.3} ms; solve reusing it {t_reuse:.3} ms, {:.3} ms/trial)",
        t_reuse / trials.max(1) as f64
    );
    println!(
        "  one of each: linearize {t_lin:.3} ms, factorize {t_fac:.3} ms, cost {t_cost:.3} ms, retract {t_retract:.3} ms"
    );
    println!(
        "  nnz(Ω) {}, nnz(L) {}, factorization {}",
        ws.pattern().nnz(),
        ws.cholesky().nnz_l(),
        ws.cholesky().method()
    );
}

/// Workspace::new, phase by phase: validation (the graph's structure),
/// the variable ordering, its scalar permutation, Ω's pattern, the
/// symbolic factorization, and the whole constructor.
fn setup_phases(p: &Problem, ordering: &Ordering, runs: usize) {
    use springs_solver::linear::{OmegaPattern, ScalarOrdering, SparseCholesky};
    use springs_solver::scalar_permutation;
    let (graph, values) = (&p.graph, &p.values);
    let structure = graph.validate(values).expect("valid");
    let order = ordering.variable_order(&structure).expect("ordering");
    let scalar = ScalarOrdering::Custom(scalar_permutation(&order, &structure));
    let pattern = OmegaPattern::new(&structure);
    let t_validate = median_ms(runs, || {
        std::hint::black_box(graph.validate(values).expect("valid"));
    });
    let t_order = median_ms(runs, || {
        std::hint::black_box(ordering.variable_order(&structure).expect("ordering"));
    });
    let t_scalar = median_ms(runs, || {
        std::hint::black_box(scalar_permutation(&order, &structure));
    });
    let t_pattern = median_ms(runs, || {
        std::hint::black_box(OmegaPattern::new(&structure));
    });
    let t_symbolic = median_ms(runs, || {
        std::hint::black_box(SparseCholesky::analyze(&pattern, &scalar).expect("symbolic"));
    });
    let t_all = median_ms(runs, || {
        std::hint::black_box(Workspace::new(graph, values, ordering).expect("workspace"));
    });
    println!(
        "{}: setup {t_all:.3} ms = validate {t_validate:.3} + order ({}) {t_order:.3} + scalar permutation {t_scalar:.3} + pattern {t_pattern:.3} + symbolic {t_symbolic:.3} + buffers",
        p.name,
        ordering.name()
    );
}
