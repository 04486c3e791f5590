//! `springs solve FILE.g2o`: read a g2o or TORO file, solve it, report.

use std::time::Instant;

use springs_solver::initialize::Init;
use springs_solver::optimizer::{solve, LmConfig, Method, SolveConfig, Trial};
use springs_solver::ordering::Ordering;
use springs_solver::Kernel;

use crate::args::{Args, Spec, UsageError};
use crate::{escape, Failure};

pub const SPEC: Spec = Spec {
    options: &[
        "method",
        "init",
        "kernel",
        "ordering",
        "out",
        "max-iterations",
        "tolerance",
        "lambda0",
        "memory-limit",
    ],
    switches: &["json", "help", "force", "certify"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs solve FILE [options]

Reads a g2o (VERTEX_SE2, VERTEX_XY, EDGE_SE2, EDGE_SE2_XY, EDGE_PRIOR_SE2, FIX)
or TORO (VERTEX2, EDGE2) file, or a JSON graph (FILE.json; README's 'JSON
graph format'), starts it and solves it.
A file with no prior or FIX gets a prior of sigma = 1e-3 on its first pose.

Options:
  --init chordal|odometry|file
                              the start: headings from the chordal relaxation
                              then linear positions (default), chained
                              odometry, or the file's own values; landmarks
                              start from their first sighting
  --method dogleg|lm|gn       Powell's dogleg (default), the chapter's
                              Levenberg-Marquardt, or Gauss-Newton
  --kernel l2|huber:K|cauchy:C|gm:C
                              robust kernel on every factor (default l2)
  --ordering NAME             amd (default), min-degree, chronological,
                              poses-first, landmarks-first
  --max-iterations N          cap on linear solves (default 100)
  --tolerance T               relative decrease of J that stops (default 1e-10)
  --lambda0 L                 LM's initial damping, relative to diag(Omega)
                              (default 1e-3, the chapter's; 1e-5 is GTSAM's and
                              takes M3500 from 30 trials to 12)
  --out RESULT.g2o            write the solved estimate into a copy of FILE
                              (only vertex lines change; comments and unknown
                              lines stay); RESULT.json, or a JSON FILE, is
                              written anew. Refuses FILE itself without --force
  --force                     let --out overwrite FILE
  --memory-limit SIZE         refuse a solve whose estimated memory is over
                              SIZE (4G, 512M, bytes); default: the least of
                              MemAvailable, half of MemTotal, a cgroup limit
  --certify                   test the certificate of global optimality at the
                              result (as springs certify, bound weights)
  --json                      print the report as JSON

Files over 268435456 bytes (256 MiB) and lines over 1048576 bytes are refused.

Costs are J = sum of rho(e); for l2 that is 1/2 sum |r|^2 with r whitened.
Exit status: 0 solved, 1 bad input (file and line named), 2 bad arguments.";

pub fn parse_kernel(text: &str) -> Result<Kernel, UsageError> {
    let (name, param) = match text.split_once(':') {
        Some((n, p)) => {
            let v: f64 = p
                .parse()
                .map_err(|_| UsageError(format!("--kernel {text}: '{p}' is not a number")))?;
            (n, v)
        }
        None => (text, 1.0),
    };
    Kernel::from_name(name, param).map_err(|e| UsageError(format!("--kernel {text}: {e}")))
}

pub fn parse_ordering(text: &str) -> Result<Ordering, UsageError> {
    text.parse()
        .map_err(|_| UsageError(format!("--ordering: unknown ordering '{text}'")))
}

/// `--init` and `--method`, defaulting to the chordal start and the dogleg.
pub fn parse_start(args: &Args) -> Result<(Init, Method), UsageError> {
    let init: Init = args
        .option("init")
        .unwrap_or(Init::Chordal.name())
        .parse()
        .map_err(|e| UsageError(format!("--init: {e}")))?;
    let name = args.option("method").unwrap_or(Method::Dogleg.name());
    let method = Method::from_name(name)
        .ok_or_else(|| UsageError(format!("--method must be dogleg, lm or gn, got '{name}'")))?;
    Ok((init, method))
}

pub fn run(args: &Args) -> Result<String, Failure> {
    let mut out = String::new();
    let [path] = args.positionals.as_slice() else {
        return Err(Failure::Usage(UsageError("solve needs one FILE".into())));
    };
    let (init, method) = parse_start(args).map_err(Failure::Usage)?;
    let kernel = parse_kernel(args.option("kernel").unwrap_or("l2")).map_err(Failure::Usage)?;
    let ordering =
        parse_ordering(args.option("ordering").unwrap_or("amd")).map_err(Failure::Usage)?;
    let max_iterations = args
        .number("max-iterations", 100usize, 1, 100_000)
        .map_err(Failure::Usage)?;
    let tolerance = args
        .number("tolerance", 1e-10f64, 0.0, 1.0)
        .map_err(Failure::Usage)?;

    let lambda0 = args
        .number("lambda0", LmConfig::default().lambda_initial, 1e-12, 1e6)
        .map_err(Failure::Usage)?;

    let memory_limit = crate::budget::memory_limit(args).map_err(Failure::Usage)?;
    crate::out_file::check_target(args, path)?;

    let started = Instant::now();
    let (file, mut converted) = crate::source::read_graph(path)?;
    let read_ms = started.elapsed().as_secs_f64() * 1e3;
    converted.graph.set_kernel(kernel);
    let graph = &converted.graph;
    crate::budget::guard(memory_limit, path, graph, &converted.values, &ordering)?;

    let started = Instant::now();
    let config = SolveConfig {
        method,
        init,
        max_iterations,
        relative_tolerance: tolerance,
        lambda_initial: lambda0,
        ordering,
    };
    let solved = solve(graph, &converted.values, &config).map_err(|e| {
        // Name the file's vertex id beside the solver's key, and keep the
        // conversion's notes (they often say what is missing).
        let vertex = e
            .key()
            .and_then(|k| converted.conversion.ids.id(k))
            .map(|id| {
                format!(
                    " ({} is vertex {id} in the file)",
                    e.key().map(|k| k.to_string()).unwrap_or_default()
                )
            })
            .unwrap_or_default();
        let notes: String = converted
            .conversion
            .notes
            .iter()
            .map(|n| format!("\nnote: {n}"))
            .collect();
        Failure::Input(format!("{path}: {e}{vertex}{notes}"))
    })?;
    let solve_ms = started.elapsed().as_secs_f64() * 1e3;
    let solution = &solved.solution;
    let report = &solution.report;

    if let Some(out) = args.option("out") {
        let (c, v) = (&converted.conversion, &solution.values);
        crate::out_file::write_result(out, path, &file, c, v)?;
    }

    let certificate = args
        .switch("certify")
        .then(|| crate::certify::verdict_line(graph, &solution.values));

    if args.switch("json") {
        out.push_str(&escape::json(&Summary {
            file: path,
            method: method.name(),
            init: init.name(),
            start_cost: solved.start_cost,
            kernel: kernel.name(),
            ordering: ordering_name(args),
            poses: solution.values.poses.len(),
            landmarks: solution.values.landmarks.len(),
            factors: graph.len(),
            initial_cost: report.initial_cost,
            final_cost: report.final_cost(),
            iterations: report.iterations(),
            termination: report.termination.describe(),
            converged: solved.converged,
            reason: solved.verdict(),
            gradient_norm: solved.gradient_norm,
            predicted_decrease: solved.predicted_decrease,
            certificate: certificate.as_deref(),
            nnz_omega: report.nnz_omega,
            nnz_l: report.nnz_l,
            read_ms,
            solve_ms,
            notes: &converted.conversion.notes,
            trials: &report.trials,
        }));
    } else {
        for n in &converted.conversion.notes {
            outln!(out, "note: {n}");
        }
        outln!(
            out,
            "{path}: {} poses, {} landmarks, {} factors",
            solution.values.poses.len(),
            solution.values.landmarks.len(),
            graph.len()
        );
        outln!(
            out,
            "{:>4}  {:>18}  {:>8}  {:>10}  {:>10}  {:>8}",
            "iter",
            "J",
            "",
            if method == Method::Dogleg {
                "radius"
            } else {
                "lambda"
            },
            "|step|",
            "gain"
        );
        outln!(
            out,
            "start: {init}, J = {:.9}; method: {}",
            solved.start_cost,
            method.name()
        );
        outln!(out, "{:>4}  {:>18.9}", 0, report.initial_cost);
        for t in &report.trials {
            outln!(
                out,
                "{:>4}  {:>18.9}  {:>8}  {:>10.3e}  {:>10.3e}  {:>8.3}",
                t.iteration,
                t.cost,
                if t.accepted { "accepted" } else { "rejected" },
                t.lambda,
                t.step_norm,
                t.gain_ratio
            );
        }
        outln!(
            out,
            "J = {:.9} after {} iterations ({}); nnz(Ω) = {}, nnz(L) = {}",
            report.final_cost(),
            report.iterations(),
            report.termination.describe(),
            report.nnz_omega,
            report.nnz_l
        );
        outln!(
            out,
            "{}; |g| = {:.3e}",
            solved.verdict(),
            solved.gradient_norm
        );
        if let Some(line) = &certificate {
            outln!(out, "{line}");
        }
        outln!(out, "read {read_ms:.1} ms, solve {solve_ms:.1} ms");
    }
    Ok(out)
}

fn ordering_name(args: &Args) -> &str {
    args.option("ordering").unwrap_or("amd")
}

/// `--json`: the run's settings, the costs, the verdict and every trial
/// (the solver's [`Trial`], serialized as it is).
#[derive(serde::Serialize)]
struct Summary<'a> {
    file: &'a str,
    method: &'a str,
    init: &'a str,
    start_cost: f64,
    kernel: &'a str,
    ordering: &'a str,
    poses: usize,
    landmarks: usize,
    factors: usize,
    initial_cost: f64,
    final_cost: f64,
    iterations: usize,
    termination: &'a str,
    converged: bool,
    reason: String,
    gradient_norm: f64,
    predicted_decrease: f64,
    certificate: Option<&'a str>,
    nnz_omega: usize,
    nnz_l: usize,
    read_ms: f64,
    solve_ms: f64,
    notes: &'a [String],
    trials: &'a [Trial],
}
