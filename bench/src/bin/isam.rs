//! Issue 20, side by side: our incremental smoother (iSAM2 on a Bayes tree,
//! `springs incremental`'s drive) against GTSAM 4.3's ISAM2 with its
//! defaults, on M3500 and city10000, in one run: the same steps (one pose
//! each, with every factor whose newest pose it is), the same parameters
//! (relinearize threshold 0.1, skip 10, wildfire 0.001), the same clock
//! around each step (the update, the newest pose's estimate and its
//! marginal covariance). GTSAM runs in a child process
//! (`bench/gtsam_isam2.py`); its final estimate is scored by our cost
//! function, beside the batch minimum of the same graph (Gauss–Newton from
//! the file's values) measured in the same run.
//!
//! ```text
//! cargo run --release -p springs-bench --bin isam            # Markdown tables
//! isam --only M3500 --python python3 --runs 3
//! ```
//! `bash scripts/bench-incremental.sh` installs the wheel when missing, runs
//! this and puts the tables in BENCHMARKS.md.

use std::path::PathBuf;
use std::process::{Command, ExitCode};
use std::time::Instant;

use springs_bench::incremental::{read_gtsam, write_drive, StepTimes};
use springs_bench::problems::{datasets_dir, g2o_problem, Problem};
use springs_solver::incremental::{Drive, IncrementalParams};
use springs_solver::optimizer::{gauss_newton, GnConfig};

/// The targets of issue 20.
const J_TOLERANCE: f64 = 1e-3;
const TIME_RATIO: f64 = 0.2;

struct Options {
    python: String,
    only: Option<String>,
    runs: usize,
    /// Ours again with these (threshold, skip): by default
    /// `IncrementalParams::thorough`, `springs incremental`'s default.
    tight: (f64, usize),
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        python: "python3".into(),
        only: None,
        runs: 1,
        tight: {
            let t = IncrementalParams::thorough();
            (t.relinearize_threshold, t.relinearize_skip)
        },
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match a.as_str() {
            "--python" => o.python = value("--python")?,
            "--only" => o.only = Some(value("--only")?),
            "--tight" => {
                let v = value("--tight")?;
                o.tight.0 = v
                    .parse()
                    .ok()
                    .filter(|t: &f64| t.is_finite() && *t >= 0.0)
                    .ok_or_else(|| format!("--tight must be a number ≥ 0, got {v:?}"))?;
            }
            "--tight-skip" => {
                let v = value("--tight-skip")?;
                o.tight.1 =
                    v.parse().ok().filter(|&r| r >= 1).ok_or_else(|| {
                        format!("--tight-skip must be a whole number ≥ 1, got {v:?}")
                    })?;
            }
            "--runs" => {
                let v = value("--runs")?;
                o.runs = v
                    .parse()
                    .ok()
                    .filter(|&r| r >= 1)
                    .ok_or_else(|| format!("--runs must be a whole number ≥ 1, got {v:?}"))?;
            }
            other => return Err(format!("unknown option {other:?} (see the module docs)")),
        }
    }
    Ok(o)
}

/// One smoother's drive of one problem.
struct Run {
    times: StepTimes,
    /// J at the estimate after the last step, and at the best estimate (δ
    /// back-substituted through every clique).
    cost: f64,
    best_cost: f64,
    /// Ours only: J after one final relinearization of everything, and its ms.
    relinearized: Option<(f64, f64)>,
    reeliminated_mean: Option<f64>,
}

fn ours(problem: &Problem, params: IncrementalParams) -> Result<Run, String> {
    let mut drive = Drive::new(
        problem.graph.factors().to_vec(),
        problem.initial.clone(),
        params,
    )
    .map_err(|e| e.to_string())?;
    let mut step_ms = Vec::with_capacity(drive.schedule().len());
    let mut reeliminated = 0usize;
    loop {
        let start = Instant::now();
        let Some(step) = drive.step().map_err(|e| e.to_string())? else {
            break;
        };
        step_ms.push(start.elapsed().as_secs_f64() * 1e3);
        reeliminated += step.update.reeliminated;
    }
    // The best estimate is what the drive reports, so its pass over the
    // tree is counted in the drive's time (as the last step's).
    let cost = drive.cost();
    let start = Instant::now();
    let best = drive.smoother().best_estimate();
    if let Some(last) = step_ms.last_mut() {
        *last += start.elapsed().as_secs_f64() * 1e3;
    }
    let best_cost = drive.cost_at(&best);
    let start = Instant::now();
    drive
        .smoother_mut()
        .relinearize_all()
        .map_err(|e| e.to_string())?;
    let final_ms = start.elapsed().as_secs_f64() * 1e3;
    Ok(Run {
        reeliminated_mean: Some(reeliminated as f64 / step_ms.len().max(1) as f64),
        times: StepTimes::new(&step_ms),
        cost,
        best_cost,
        relinearized: Some((drive.cost(), final_ms)),
    })
}

fn gtsam(problem: &Problem, python: &str) -> Result<Run, String> {
    let drive = Drive::new(
        problem.graph.factors().to_vec(),
        problem.initial.clone(),
        IncrementalParams::default(),
    )
    .map_err(|e| e.to_string())?;
    let text = write_drive(drive.factors(), drive.initial(), drive.schedule())
        .map_err(|e| e.to_string())?;
    let dir = std::env::temp_dir().join(format!("springs-isam-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let input = dir.join(format!("{}.drive", problem.name));
    let output = dir.join(format!("{}.gtsam", problem.name));
    std::fs::write(&input, text).map_err(|e| format!("{}: {e}", input.display()))?;
    let script = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/gtsam_isam2.py"));
    let status = Command::new(python)
        .arg(&script)
        .arg(&input)
        .arg(&output)
        .status()
        .map_err(|e| format!("{python} {}: {e}", script.display()))?;
    if !status.success() {
        return Err(format!("{python} {}: {status}", script.display()));
    }
    let back =
        std::fs::read_to_string(&output).map_err(|e| format!("{}: {e}", output.display()))?;
    let _ = std::fs::remove_dir_all(&dir);
    let g = read_gtsam(&back, &problem.initial).map_err(|e| e.to_string())?;
    Ok(Run {
        times: StepTimes::new(&g.step_ms),
        cost: problem.graph.cost(&g.estimate),
        best_cost: problem.graph.cost(&g.best),
        relinearized: None,
        reeliminated_mean: None,
    })
}

/// The run with the median total of `runs`.
fn median_run(runs: usize, mut f: impl FnMut() -> Result<Run, String>) -> Result<Run, String> {
    let mut all = (0..runs).map(|_| f()).collect::<Result<Vec<_>, _>>()?;
    all.sort_by(|a, b| a.times.total_ms.total_cmp(&b.times.total_ms));
    Ok(all.swap_remove(all.len() / 2))
}

fn ms(t: f64) -> String {
    if t >= 100.0 {
        format!("{t:.0}")
    } else if t >= 1.0 {
        format!("{t:.2}")
    } else {
        format!("{t:.3}")
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let o = match parse(&args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("isam: {e}");
            return ExitCode::from(2);
        }
    };
    let mut rows = String::new();
    let mut targets = String::new();
    for name in ["M3500", "city10000"] {
        if o.only.as_deref().is_some_and(|only| !name.contains(only)) {
            continue;
        }
        let result = (|| -> Result<(), String> {
            let problem = g2o_problem(&datasets_dir().join(format!("{name}.g2o")))
                .map_err(|e| e.to_string())?;
            eprintln!("[isam] {name}: batch minimum (Gauss–Newton)");
            let batch = gauss_newton(
                &problem.graph,
                problem.initial.clone(),
                &GnConfig::default(),
            )
            .map_err(|e| e.to_string())?;
            let j_star = problem.graph.cost(&batch.values);
            let defaults = IncrementalParams::default();
            let tight = IncrementalParams {
                relinearize_threshold: o.tight.0,
                relinearize_skip: o.tight.1,
                ..defaults
            };
            let tight_name = format!("{} / {}", o.tight.0, o.tight.1);
            let default_name = format!(
                "{} / {}",
                defaults.relinearize_threshold, defaults.relinearize_skip
            );
            eprintln!("[isam] {name}: ours, GTSAM's defaults ({} run(s))", o.runs);
            let us = median_run(o.runs, || ours(&problem, defaults))?;
            eprintln!("[isam] {name}: ours, {tight_name} ({} run(s))", o.runs);
            let us_tight = median_run(o.runs, || ours(&problem, tight))?;
            eprintln!("[isam] {name}: GTSAM ISAM2 ({} run(s))", o.runs);
            let them = median_run(o.runs, || gtsam(&problem, &o.python))?;
            let runs = [
                ("springs", &default_name, &us),
                ("springs", &tight_name, &us_tight),
                ("GTSAM 4.3 ISAM2", &default_name, &them),
            ];
            for (who, threshold, r) in runs {
                let (after, after_ms) = match r.relinearized {
                    Some((j, t)) => (format!("{j:.7}"), ms(t)),
                    None => (String::new(), String::new()),
                };
                let mine = r.relinearized.is_some();
                let ratio = |a: f64, b: f64| {
                    if mine {
                        format!("{:.3}", a / b)
                    } else {
                        "—".into()
                    }
                };
                rows.push_str(&format!(
                    "| {name} | {who} | {threshold} | {} | {} | {} | {} | {} | {} | {:.7} | {:.7} | {:.1e} | {} | {} | {} | {} |\n",
                    r.times.steps,
                    ms(r.times.total_ms),
                    ms(r.times.p50_ms),
                    ms(r.times.p99_ms),
                    ms(r.times.max_ms),
                    r.reeliminated_mean.map_or(String::new(), |m| format!("{m:.1}")),
                    r.cost,
                    r.best_cost,
                    r.best_cost - j_star,
                    after,
                    after_ms,
                    ratio(r.times.total_ms, them.times.total_ms),
                    ratio(r.times.p99_ms, them.times.p99_ms),
                ));
            }
            let verdict = |ok: bool| if ok { "**met**" } else { "**missed**" };
            for (threshold, r) in [(&default_name, &us), (&tight_name, &us_tight)] {
                targets.push_str(&format!(
                    "| {name}, ours at {threshold}: J at the end of the drive (best estimate, no final relinearization) within {J_TOLERANCE:.0e} of the batch minimum {j_star:.7} | {:.7} (Δ {:.1e}; GTSAM's {:.1e}) | {} |\n",
                    r.best_cost,
                    r.best_cost - j_star,
                    them.best_cost - j_star,
                    verdict((r.best_cost - j_star).abs() <= J_TOLERANCE)
                ));
                let ratio = r.times.total_ms / them.times.total_ms;
                targets.push_str(&format!(
                    "| {name}, ours at {threshold}: whole drive ≤ {TIME_RATIO}× GTSAM's (defaults) | {ratio:.3} ({} vs {} ms) | {} |\n",
                    ms(r.times.total_ms),
                    ms(them.times.total_ms),
                    verdict(ratio <= TIME_RATIO)
                ));
            }
            Ok(())
        })();
        if let Err(e) = result {
            eprintln!("isam: {name}: {e}");
            return ExitCode::FAILURE;
        }
    }
    println!("| problem | smoother | relinearize threshold / skip | steps | total ms | p50 ms | p99 ms | max ms | re-eliminated / step | J, estimate | J, best estimate | best − J* | J after relinearizing all | its ms | ours/GTSAM total | ours/GTSAM p99 |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    print!("{rows}");
    println!();
    println!("| target | measured | verdict |");
    println!("|---|---|---|");
    print!("{targets}");
    ExitCode::SUCCESS
}
