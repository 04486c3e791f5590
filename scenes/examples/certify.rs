//! Times the certificate of global optimality on the benchmark graphs,
//! single thread, against a Gauss–Newton solve of the same graph measured
//! in the same run (SE-Sync itself is C++ and not here to run).
//!
//! ```text
//! cargo run --release -p springs-scenes --example certify [-- NAME.g2o …]
//! ```
//! (default: M3500, city10000, MITb from tests/datasets/). For each graph:
//! Gauss–Newton from the file's values, then `certify` under both
//! weightings (refinement to a critical point of the chordal objective,
//! multipliers, S, the Cholesky test, and for a refused estimate the
//! Lanczos eigenpair), the median of 5 runs.

use std::time::Instant;

use springs_scenes::g2o;
use springs_solver::certify::{certify, escape, ChordalProblem, Weighting};
use springs_solver::optimizer::{gauss_newton, GnConfig};

fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/datasets");
    let names: Vec<String> = std::env::args().skip(1).collect();
    let paths: Vec<std::path::PathBuf> = if names.is_empty() {
        ["M3500.g2o", "city10000.g2o", "MITb.g2o"]
            .iter()
            .map(|n| dir.join(n))
            .collect()
    } else {
        names.iter().map(std::path::PathBuf::from).collect()
    };
    println!("| graph | J (GN) | weights | F(x̂) | dual bound | verdict | refine it | certify ms | GN ms | ratio |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for path in paths {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let file = match g2o::read_file(&path) {
            Ok(f) => f,
            Err(e) => {
                eprintln!("{}: {e}", path.display());
                continue;
            }
        };
        let converted = g2o::to_factor_graph(&file).expect("a pose graph");
        let (graph, values) = (&converted.graph, &converted.values);
        let config = GnConfig {
            relative_tolerance: 1e-10,
            ..GnConfig::default()
        };
        let mut solved = None;
        let gn_ms = median_ms(5, || {
            solved = Some(gauss_newton(graph, values.clone(), &config).expect("solves"));
        });
        let solved = solved.unwrap();
        let j = solved.report.final_cost();
        for weighting in [Weighting::SeSync, Weighting::Bound] {
            let mut cert = None;
            let ms = median_ms(5, || {
                cert = Some(certify(graph, &solved.values, weighting).expect("certifiable"));
            });
            let c = cert.unwrap();
            if std::env::var("CERTIFY_PHASES").is_ok() {
                let n = solved.values.poses.len();
                let mut problem = None;
                let build = median_ms(5, || {
                    problem = Some(ChordalProblem::from_graph(graph, n, weighting).unwrap());
                });
                let problem = problem.unwrap();
                let one = median_ms(5, || {
                    springs_solver::certify::refine(&problem, &solved.values.poses, 1).unwrap();
                });
                let all = median_ms(5, || {
                    springs_solver::certify::refine(&problem, &solved.values.poses, 100).unwrap();
                });
                eprintln!("  phases: problem {build:.1} ms, refine 1 it {one:.1} ms, refine all {all:.1} ms");
            }
            let verdict = if c.certified {
                match c.geodesic_gap() {
                    Some(gap) => format!("certified, J within {:.2e} of J*", gap),
                    None => "certified".to_string(),
                }
            } else {
                let (l, _) = c.escape.as_ref().unwrap();
                let problem =
                    ChordalProblem::from_graph(graph, solved.values.poses.len(), weighting)
                        .unwrap();
                let out = escape(&problem, &c).unwrap();
                format!(
                    "not certified (λ_min {l:.3e}); escape → F {}",
                    out.map(|e| format!(
                        "{:.6e} (α {}, rank 3 {:.6e})",
                        e.cost, e.step, e.lifted_cost
                    ))
                    .unwrap_or("-".into())
                )
            };
            println!(
                "| {name} | {j:.7} | {} | {:.10e} | {:.10e} | {verdict} | {} | {ms:.1} | {gn_ms:.1} | {:.2} |",
                weighting.name(),
                c.objective,
                c.lower_bound,
                c.refinement.iterations,
                ms / gn_ms
            );
            eprintln!(
                "  {name} {}: initial F {:.10e}, gradient {:.2e}, translation gradient {:.2e}, trΛ {:.10e}, η {:.2e}",
                weighting.name(),
                c.refinement.initial_objective,
                c.refinement.gradient,
                c.refinement.translation_gradient,
                c.multipliers_trace,
                c.eta
            );
        }
    }
}
