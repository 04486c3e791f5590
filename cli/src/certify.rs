//! `springs certify FILE`: solve a pose graph, then test SE-Sync's
//! certificate of global optimality at the solution.

use std::time::Instant;

use springs_solver::certify::{
    certify, escape, verdict, Certificate, ChordalProblem, Verdict, Weighting,
};
use springs_solver::optimizer::{solve, SolveConfig};

use crate::args::{Args, Spec, UsageError};
use crate::Failure;

pub const SPEC: Spec = Spec {
    options: &["weights", "init", "method"],
    switches: &["json", "help"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs certify FILE [--weights sesync|bound] [--init I] [--method M] [--json]

Reads a g2o or TORO pose graph, solves it as `springs solve` does (by default
from the chordal start with Powell's dogleg; `--init file --method gn` is
Gauss-Newton from the file's values), refines the solution to a critical point of the chordal objective
F = sum kappa |Rj - Ri Rij|_F^2 + tau |tj - ti - Ri tij|^2 (SE-Sync's) and
tests the certificate S = M - diag(0, Lambda) by a sparse Cholesky of
S + eta I. Certified: F's global minimum is at least the dual bound
tr(Lambda) - 2 n eta, so the solution is within the printed suboptimality of
the best possible. Not certified: S has a negative eigenvalue, a lower
minimum may exist, and its eigenvector is the way out.

Options:
  --weights sesync|bound  sesync: kappa = Omega_thth, tau = 2 / tr(Omega_tt^-1),
                          SE-Sync's objective values. bound (default): weights
                          under which F <= J edge by edge, so the bound holds
                          for the chapter's cost J too
  --json                  print the verdict as JSON

Landmarks seen as points or by range and bearing are minimised out of the
chordal problem exactly (pairs of sightings become pose-pose terms); graphs
with bearing-only sightings, landmark priors, robust kernels or several
priors are reported as not certifiable (exit 0). Exit status: 0 verdict printed, 1 bad input, 2 bad
arguments.";

pub fn run(args: &Args) -> Result<String, Failure> {
    let [path] = args.positionals.as_slice() else {
        return Err(Failure::Usage(UsageError("certify needs one FILE".into())));
    };
    let name = args.option("weights").unwrap_or("bound");
    let weighting = Weighting::from_name(name).ok_or_else(|| {
        Failure::Usage(UsageError(format!(
            "--weights must be sesync or bound, got '{name}'"
        )))
    })?;
    let (init, method) = crate::solve::parse_start(args).map_err(Failure::Usage)?;
    let (_, converted) = crate::source::read_graph(path)?;
    let graph = &converted.graph;
    let started = Instant::now();
    let config = SolveConfig {
        init,
        method,
        ..SolveConfig::default()
    };
    let solution = solve(graph, &converted.values, &config)
        .map_err(|e| Failure::Input(format!("{path}: {e}")))?
        .solution;
    let solve_ms = started.elapsed().as_secs_f64() * 1e3;
    let j = solution.report.final_cost();

    let started = Instant::now();
    let verdict = certify(graph, &solution.values, weighting);
    let certify_ms = started.elapsed().as_secs_f64() * 1e3;
    let certificate = match verdict {
        Ok(c) => c,
        Err(e) if e.about_the_graph() => {
            return Ok(if args.switch("json") {
                crate::escape::json(&NotCertifiable {
                    file: path,
                    certifiable: false,
                    reason: e.to_string(),
                    cost: j,
                })
            } else {
                format!("{path}: J = {j:.9}; {e}\n")
            });
        }
        Err(e) => return Err(Failure::Input(format!("{path}: {e}"))),
    };
    // The way out, for a refused estimate.
    let out = if certificate.certified {
        None
    } else {
        let problem = ChordalProblem::from_graph(graph, solution.values.poses.len(), weighting)
            .map_err(|e| Failure::Input(format!("{path}: {e}")))?;
        escape(&problem, &certificate).map_err(|e| Failure::Input(format!("{path}: {e}")))?
    };
    let c = &certificate;
    // The bound holds only for a certified estimate.
    let when = |v: f64| c.certified.then_some(v);
    if args.switch("json") {
        let eigenvalue = c.escape.as_ref().map(|(l, _)| *l);
        return Ok(crate::escape::json(&VerdictJson {
            file: path,
            certifiable: true,
            weights: weighting.name(),
            poses: solution.values.poses.len(),
            cost: j,
            certified: c.certified,
            objective: c.objective,
            dual_bound: when(c.lower_bound),
            trace_lambda: c.multipliers_trace,
            eta: c.eta,
            suboptimality: when(c.suboptimality()),
            relative_suboptimality: when(c.relative_suboptimality()),
            cost_gap: c.geodesic_gap(),
            min_eigenvalue: eigenvalue,
            escape_objective: out.as_ref().map(|e| e.lifted_cost),
            refine_iterations: c.refinement.iterations,
            solve_ms,
            certify_ms,
        }));
    }
    let escape_objective = out.as_ref().map(|e| e.lifted_cost);
    let poses = solution.values.poses.len();
    let how = format!("the {init} start and {}", method.name());
    Ok(report(
        path,
        &how,
        poses,
        j,
        c,
        escape_objective,
        solve_ms,
        certify_ms,
    ))
}

#[allow(clippy::too_many_arguments)]
fn report(
    path: &str,
    how: &str,
    poses: usize,
    j: f64,
    c: &Certificate,
    escape_objective: Option<f64>,
    solve_ms: f64,
    certify_ms: f64,
) -> String {
    let mut out = String::new();
    outln!(out, "{path}: {poses} poses; solved from {how}: J = {j:.9}");
    outln!(
        out,
        "chordal objective ({} weights): F = {:.4e} at the critical point reached in {} iterations",
        c.weighting.name(),
        c.objective,
        c.refinement.iterations
    );
    if c.certified {
        outln!(
            out,
            "certified: F's global minimum is at least tr(Lambda) - 2n eta = {:.10e} (eta = {:.2e})",
            c.lower_bound,
            c.eta
        );
        outln!(
            out,
            "suboptimality F - bound = {:.3e} ({:.2e} relative)",
            c.suboptimality(),
            c.relative_suboptimality()
        );
        if let Some(gap) = c.geodesic_gap() {
            outln!(
                out,
                "no map has J below {:.9}, and this one has J = {j:.9} ({:.4} % above that bound)",
                c.lower_bound,
                100.0 * gap
            );
        }
    } else {
        let eigenvalue = c.escape.as_ref().map(|(l, _)| *l).unwrap_or(f64::NAN);
        outln!(
            out,
            "not certified: a lower minimum may exist (S has eigenvalue {eigenvalue:.4e} < -eta = {:.2e})",
            -c.eta
        );
        if let Some(f) = escape_objective {
            outln!(
                out,
                "the escape direction leads lower: F = {f:.4e} in rank 3 (the relaxation), from {:.4e}",
                c.objective
            );
        }
    }
    outln!(out, "solve {solve_ms:.1} ms, certify {certify_ms:.1} ms");
    out
}

/// The certificate of a solved estimate in one line, for `solve --certify`
/// (the lower-bound weighting, so it speaks of J itself; the way out of a
/// refused one is `springs certify FILE`).
pub fn verdict_line(
    graph: &springs_solver::FactorGraph,
    values: &springs_solver::Values,
) -> String {
    match verdict(graph, values) {
        v @ Verdict::NotCertified { .. } => format!("{v}; springs certify FILE shows the way out"),
        v => v.to_string(),
    }
}

/// `--json` for a graph the certificate does not apply to.
#[derive(serde::Serialize)]
struct NotCertifiable<'a> {
    file: &'a str,
    certifiable: bool,
    reason: String,
    cost: f64,
}

/// `--json` for a verdict; the bounds are null unless certified.
#[derive(serde::Serialize)]
struct VerdictJson<'a> {
    file: &'a str,
    certifiable: bool,
    weights: &'a str,
    poses: usize,
    cost: f64,
    certified: bool,
    objective: f64,
    dual_bound: Option<f64>,
    trace_lambda: f64,
    eta: f64,
    suboptimality: Option<f64>,
    relative_suboptimality: Option<f64>,
    cost_gap: Option<f64>,
    min_eigenvalue: Option<f64>,
    escape_objective: Option<f64>,
    refine_iterations: usize,
    solve_ms: f64,
    certify_ms: f64,
}
