//! `springs incremental FILE`: drive a graph through the Bayes tree one
//! pose at a time, as a robot would produce it, and time every update.

use std::time::Instant;

use springs_solver::incremental::{self, IncrementalParams};
use springs_solver::{Factor, Values};

use crate::args::{Args, Spec, UsageError};
use crate::{escape, source, Failure};

pub const SPEC: Spec = Spec {
    options: &["threshold", "skip", "wildfire"],
    switches: &["json", "help"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs incremental FILE [options]

Drives a g2o or TORO file through incremental smoothing (iSAM2 on a Bayes
tree), one pose per step: step k adds pose k, started at the current
estimate of pose k-1 composed with the odometry edge k-1 -> k (the file's
value when there is none), with every factor whose newest pose is k; a
landmark enters with its first sighting, at the file's value.

Options:
  --threshold T     relinearize a variable whose delta exceeds T in some
                    component (default 0.01; GTSAM's is 0.1)
  --skip N          check for relinearization every N-th step (default 50;
                    GTSAM's is 10)
  --wildfire W      stop back-substitution below changes of at most W
                    (default 0.001, GTSAM's)
  --json            print the report as JSON

The defaults relinearize rarely but thoroughly: on M3500 they end the drive
within 1e-4 of the batch minimum in about the time GTSAM's 0.1 / 10 take
(which end 1.2e-2 above it; BENCHMARKS.md). Each step's time covers the
update, the estimate of the newest pose and its marginal covariance.
J = sum of rho(e), reported at the end of the drive with no relinearization:
final_cost at the best estimate (delta back-substituted through every
clique, as GTSAM's calculateBestEstimate; its time, best_ms, is counted in
total_ms), drive_cost at the estimate the wildfire left. Then one update
relinearizes every variable and re-eliminates the whole tree (one
Gauss-Newton step), timed on its own: relinearized_cost, relinearized_ms.
Exit status: 0 driven, 1 bad input, 2 bad arguments.";

/// What the drive measured.
struct Measured {
    step_ms: Vec<f64>,
    reeliminated: Vec<usize>,
    relinearized: usize,
    /// J when the last pose is in (at the estimate, and at the best
    /// estimate: δ back-substituted through every clique, and that pass's
    /// time), and after the final relinearization of everything.
    drive_cost: f64,
    best_cost: f64,
    best_ms: f64,
    relinearized_cost: f64,
    relinearized_ms: f64,
}

pub fn run(args: &Args) -> Result<String, Failure> {
    let [path] = args.positionals.as_slice() else {
        return Err(Failure::Usage(UsageError(
            "incremental needs one FILE".into(),
        )));
    };
    // IncrementalParams::thorough: the drive ends near the batch minimum
    // without a final relinearization, in about the time of GTSAM's defaults.
    let defaults = IncrementalParams::thorough();
    let params = IncrementalParams {
        relinearize_threshold: args
            .number("threshold", defaults.relinearize_threshold, 0.0, 1e6)
            .map_err(Failure::Usage)?,
        relinearize_skip: args
            .number("skip", defaults.relinearize_skip, 1, 1_000_000)
            .map_err(Failure::Usage)?,
        wildfire_threshold: args
            .number("wildfire", defaults.wildfire_threshold, 0.0, 1e6)
            .map_err(Failure::Usage)?,
    };
    let problem = source::from_file(path)?;
    let d = drive(problem.graph.factors(), &problem.values, params)
        .map_err(|e| Failure::Input(format!("{path}: {e}")))?;

    let steps = d.step_ms.len();
    let total: f64 = d.step_ms.iter().sum::<f64>() + d.best_ms;
    let mut sorted = d.step_ms.clone();
    sorted.sort_by(f64::total_cmp);
    let pct = |p: f64| sorted[((p * steps as f64).ceil() as usize).clamp(1, steps) - 1];
    let (p50, p99, max) = (pct(0.5), pct(0.99), sorted[steps - 1]);
    let mean = total / steps as f64;
    let re_total: usize = d.reeliminated.iter().sum();
    let re_mean = re_total as f64 / steps as f64;
    let re_max = d.reeliminated.iter().copied().max().unwrap_or(0);

    if args.switch("json") {
        return Ok(escape::json(&Report {
            file: path,
            steps,
            final_cost: d.best_cost,
            drive_cost: d.drive_cost,
            best_cost: d.best_cost,
            best_ms: d.best_ms,
            relinearized_cost: d.relinearized_cost,
            relinearized_ms: d.relinearized_ms,
            total_ms: total,
            mean_ms: mean,
            p50_ms: p50,
            p99_ms: p99,
            max_ms: max,
            reeliminated_mean: re_mean,
            reeliminated_max: re_max,
            relinearized: d.relinearized,
            threshold: params.relinearize_threshold,
            skip: params.relinearize_skip,
            wildfire: params.wildfire_threshold,
        }));
    }
    let mut out = String::new();
    outln!(
        out,
        "{path}: {steps} steps (one pose each), iSAM2 on a Bayes tree"
    );
    outln!(
        out,
        "  relinearize threshold {}, skip {}, wildfire {}",
        params.relinearize_threshold,
        params.relinearize_skip,
        params.wildfire_threshold
    );
    outln!(
        out,
        "  time per step   mean {mean:.3} ms   p50 {p50:.3} ms   p99 {p99:.3} ms   max {max:.3} ms"
    );
    outln!(out, "  total           {total:.1} ms");
    outln!(
        out,
        "  re-eliminated   mean {re_mean:.1} variables per step, max {re_max}"
    );
    outln!(out, "  relinearized    {} variables in all", d.relinearized);
    outln!(
        out,
        "  final J         {:.7} (best estimate: delta through every clique, {:.1} ms; no relinearization)",
        d.best_cost,
        d.best_ms
    );
    outln!(
        out,
        "  J, estimate     {:.7} (as the wildfire left it)",
        d.drive_cost
    );
    outln!(
        out,
        "  J relinearized  {:.7} (after relinearizing everything once, {:.1} ms)",
        d.relinearized_cost,
        d.relinearized_ms
    );
    Ok(out)
}

fn drive(
    factors: &[Factor],
    initial: &Values,
    params: IncrementalParams,
) -> Result<Measured, springs_solver::incremental::IncrementalError> {
    let mut drive = incremental::Drive::new(factors.to_vec(), initial.clone(), params)?;
    let steps = drive.schedule().len();
    let mut d = Measured {
        step_ms: Vec::with_capacity(steps),
        reeliminated: Vec::with_capacity(steps),
        relinearized: 0,
        drive_cost: f64::NAN,
        best_cost: f64::NAN,
        best_ms: f64::NAN,
        relinearized_cost: f64::NAN,
        relinearized_ms: f64::NAN,
    };
    loop {
        let start = Instant::now();
        let Some(step) = drive.step()? else { break };
        d.step_ms.push(start.elapsed().as_secs_f64() * 1e3);
        d.reeliminated.push(step.update.reeliminated);
        d.relinearized += step.update.relinearized;
    }
    d.drive_cost = drive.cost();
    let start = Instant::now();
    let best = drive.smoother().best_estimate();
    d.best_ms = start.elapsed().as_secs_f64() * 1e3;
    d.best_cost = drive.cost_at(&best);
    let start = Instant::now();
    drive.smoother_mut().relinearize_all()?;
    d.relinearized_ms = start.elapsed().as_secs_f64() * 1e3;
    d.relinearized_cost = drive.cost();
    Ok(d)
}

/// `--json`: the drive's timings and re-elimination counts.
#[derive(serde::Serialize)]
struct Report<'a> {
    file: &'a str,
    steps: usize,
    /// J at the end of the drive (the best estimate), no relinearization.
    final_cost: f64,
    drive_cost: f64,
    best_cost: f64,
    best_ms: f64,
    relinearized_cost: f64,
    relinearized_ms: f64,
    total_ms: f64,
    mean_ms: f64,
    p50_ms: f64,
    p99_ms: f64,
    max_ms: f64,
    reeliminated_mean: f64,
    reeliminated_max: usize,
    relinearized: usize,
    threshold: f64,
    skip: usize,
    wildfire: f64,
}
