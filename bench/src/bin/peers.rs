//! Issue 8, side by side: our LM and GN against factrs 0.3 and tiny-solver
//! 0.18 on the Apartment scene, synthetic loops of 500, 2,000 and 10,000
//! poses with landmarks, M3500 and city10000 — the same factors, whitening,
//! σ = 1e-3 prior on pose 0 and stopping rule, one thread, ours and the
//! peers interleaved in every round; then peak memory on city10000, each
//! solver in a child process of its own.
//!
//! ```text
//! cargo run --release -p springs-bench --bin peers                 # everything, Markdown
//! cargo run --release -p springs-bench --bin peers -- --quick      # small problems only
//! peers --ours-only --tsv            # rows as TSV (what the wasm32-wasip1 build runs)
//! peers --wasm wasm.tsv              # adds the wasm-vs-native table and targets
//! ```
//! Options: `--runs N` (timed rounds, at least 5; small problems get more),
//! `--no-memory`, `--only TEXT` (problems whose name contains it). `bash scripts/bench.sh` runs both builds and rewrites
//! BENCHMARKS.md.

use std::process::ExitCode;
use std::time::Instant;

use springs_bench::peers::springs::Springs;
use springs_bench::peers::{Method, Outcome, PeerError, Prepared, Rule};
use springs_bench::problems::{all_problems, Problem};
use springs_bench::report::{
    markdown_kept, markdown_peaks, markdown_setup, markdown_table, markdown_targets,
    markdown_versus, markdown_wasm, Peak, Row,
};

/// Wall-time budget per (problem, method) that decides how many rounds
/// beyond the minimum the small problems get.
const ROUND_BUDGET_MS: f64 = 1500.0;
const MAX_ROUNDS: usize = 200;
/// factrs's initial LM damping (a private constant of its `LevenMarquardt`).
const FACTRS_LAMBDA: f64 = 1e-10;
const LM_FACTRS_LAMBDA: &str = "LM λ₀=1e-10";
/// Ours on the Apartment, LM re-run with the first solve's workspace kept.
const LM_KEPT: &str = "LM, workspace kept";
/// Warm-up per solver: this many milliseconds or solves, whichever first.
const WARM_MS: f64 = 300.0;
const WARM_MAX: usize = 100;

struct Options {
    runs: usize,
    quick: bool,
    tsv: bool,
    ours_only: bool,
    memory: bool,
    wasm: Option<String>,
    peak: Option<(String, String)>,
    only: Option<String>,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        runs: 5,
        quick: false,
        tsv: false,
        ours_only: false,
        memory: true,
        wasm: None,
        peak: None,
        only: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value"))
        };
        match a.as_str() {
            "--runs" => {
                let v = value("--runs")?;
                o.runs = v
                    .parse()
                    .map_err(|_| format!("--runs must be a whole number, got {v:?}"))?;
                o.runs = o.runs.max(5);
            }
            "--quick" => o.quick = true,
            "--tsv" => o.tsv = true,
            "--ours-only" => o.ours_only = true,
            "--no-memory" => o.memory = false,
            "--wasm" => o.wasm = Some(value("--wasm")?),
            "--only" => o.only = Some(value("--only")?),
            "--peak" => {
                let solver = value("--peak")?;
                let problem = value("--peak")?;
                o.peak = Some((solver, problem));
            }
            other => return Err(format!("unknown option {other:?} (see the module docs)")),
        }
    }
    Ok(o)
}

/// One thread for everyone: rayon's global pool (tiny-solver evaluates its
/// residual blocks on it) and faer 0.23's global parallelism (both peers'
/// Cholesky). Ours never threads.
#[cfg(not(target_family = "wasm"))]
fn pin_threads() {
    // Fails only if the pool already exists, which nothing here builds first.
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global();
    faer_peers::set_global_parallelism(faer_peers::Par::Seq);
}

#[cfg(target_family = "wasm")]
fn pin_threads() {}

type Ready<'p> = Result<Box<dyn Prepared + 'p>, PeerError>;

/// The peers, translated (native builds only: they are not built for wasm).
#[cfg(not(target_family = "wasm"))]
fn peers(problem: &Problem) -> Vec<Ready<'_>> {
    use springs_bench::peers::{factrs::Factrs, tiny_solver::TinySolver};
    vec![
        Factrs::new(problem).map(|p| Box::new(p) as Box<dyn Prepared + '_>),
        TinySolver::new(problem).map(|p| Box::new(p) as Box<dyn Prepared + '_>),
    ]
}

#[cfg(target_family = "wasm")]
fn peers(_: &Problem) -> Vec<Ready<'_>> {
    Vec::new()
}

fn prepare(problem: &Problem, ours_only: bool, keep_workspace: bool) -> Vec<Ready<'_>> {
    let ours = if keep_workspace {
        Springs::keeping_workspace(problem)
    } else {
        Springs::new(problem)
    };
    let mut v: Vec<Ready<'_>> = vec![Ok(Box::new(ours))];
    if !ours_only {
        v.extend(peers(problem));
    }
    v
}

fn timed(s: &mut dyn Prepared, method: Method, rule: &Rule) -> (Result<Outcome, PeerError>, f64) {
    s.reset();
    let start = Instant::now();
    let out = s.solve(method, rule);
    (out, start.elapsed().as_secs_f64() * 1e3)
}

fn median(mut t: Vec<f64>) -> f64 {
    t.sort_by(f64::total_cmp);
    t.get(t.len() / 2).copied().unwrap_or(f64::NAN)
}

/// Every solver on one problem with one method: a warm-up solve each, then
/// interleaved timed rounds.
fn bench(
    problem: &Problem,
    method: Method,
    opts: &Options,
    rule: &Rule,
    label: &str,
    ours_only: bool,
) -> Vec<Row> {
    let mut solvers: Vec<Box<dyn Prepared + '_>> = Vec::new();
    for s in prepare(problem, ours_only, label == LM_KEPT) {
        match s {
            Ok(s) => solvers.push(s),
            Err(e) => eprintln!("{}: skipped: {e}", problem.name),
        }
    }
    // Warm-up: each solver solves until it has spent WARM_MS or WARM_MAX
    // solves (at least one), so a JIT (V8 for wasm) has tiered the code up
    // before any timed round; the last warm-up time sizes the rounds.
    let mut outcomes: Vec<Option<Outcome>> = Vec::new();
    let mut warm = 0.0;
    for s in solvers.iter_mut() {
        let (mut spent, mut n, mut last) = (0.0, 0, 0.0);
        let mut outcome = None;
        while n == 0 || (spent < WARM_MS && n < WARM_MAX && outcome.is_some()) {
            let (out, t) = timed(s.as_mut(), method, rule);
            (spent, n, last) = (spent + t, n + 1, t);
            match out {
                Ok(o) => outcome = Some(o),
                Err(e) => {
                    eprintln!("{} {}: {e}", problem.name, method.name());
                    outcome = None;
                    break;
                }
            }
        }
        warm += last;
        outcomes.push(outcome);
    }
    let rounds = ((ROUND_BUDGET_MS / warm.max(1e-3)) as usize).clamp(opts.runs, MAX_ROUNDS);
    let mut times = vec![Vec::with_capacity(rounds); solvers.len()];
    for _ in 0..rounds {
        for (k, s) in solvers.iter_mut().enumerate() {
            if outcomes[k].is_some() {
                let (out, t) = timed(s.as_mut(), method, rule);
                if let Ok(o) = out {
                    outcomes[k] = Some(o);
                }
                times[k].push(t);
            }
        }
    }
    solvers
        .iter()
        .zip(outcomes)
        .zip(times)
        .filter_map(|((s, o), t)| {
            let o = o?;
            Some(Row {
                problem: problem.name.clone(),
                method: label.to_string(),
                solver: s.name().to_string(),
                iterations: o.iterations,
                cost: problem.graph.cost(&o.values),
                own_cost: o.own_cost,
                total_ms: median(t.clone()),
                min_ms: t.iter().copied().fold(f64::INFINITY, f64::min),
                runs: t.len(),
            })
        })
        .collect()
}

/// VmHWM of this process, kB (Linux only).
fn vm_hwm_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

/// The child side of the memory measurement: one LM solve, then VmHWM.
fn peak_child(solver: &str, problem: &str) -> Result<(), String> {
    let p = springs_bench::problems::problem_by_name(problem)
        .ok_or_else(|| format!("unknown problem {problem:?}"))?
        .map_err(|e| e.to_string())?;
    let mut prepared = prepare(&p, false, false)
        .into_iter()
        .filter_map(Result::ok)
        .find(|s| s.name() == solver)
        .ok_or_else(|| format!("unknown or unavailable solver {solver:?}"))?;
    let before = vm_hwm_kb().ok_or("no VmHWM in /proc/self/status")?;
    prepared
        .solve(Method::LevenbergMarquardt, &Rule::default())
        .map_err(|e| e.to_string())?;
    let after = vm_hwm_kb().ok_or("no VmHWM in /proc/self/status")?;
    println!("peak\t{before}\t{after}");
    Ok(())
}

/// Peak memory of each solver on `problem`, each in a fresh child process.
fn peaks(problem: &str, solvers: &[&str]) -> Vec<Peak> {
    let Ok(exe) = std::env::current_exe() else {
        eprintln!("memory: cannot find this executable to re-run it");
        return Vec::new();
    };
    solvers
        .iter()
        .filter_map(|&solver| {
            let out = std::process::Command::new(&exe)
                .args(["--peak", solver, problem])
                .output()
                .map_err(|e| eprintln!("memory {solver}: {e}"))
                .ok()?;
            let text = String::from_utf8_lossy(&out.stdout);
            let line = text.lines().find_map(|l| l.strip_prefix("peak\t"));
            let Some((b, a)) = line.and_then(|l| l.split_once('\t')) else {
                eprintln!(
                    "memory {solver}: no reading ({})",
                    String::from_utf8_lossy(&out.stderr).trim()
                );
                return None;
            };
            Some(Peak {
                solver: solver.to_string(),
                problem: problem.to_string(),
                before_kb: b.trim().parse().ok()?,
                after_kb: a.trim().parse().ok()?,
            })
        })
        .collect()
}

fn run(opts: &Options) -> Result<(), String> {
    if let Some((solver, problem)) = &opts.peak {
        return peak_child(solver, problem);
    }
    let rule = Rule::default();
    let mut rows = Vec::new();
    for p in all_problems(opts.quick) {
        let p = match p {
            Ok(p) => p,
            Err(e) => {
                eprintln!("skipped: {e}");
                continue;
            }
        };
        if opts
            .only
            .as_ref()
            .is_some_and(|o| !p.name.contains(o.as_str()))
        {
            continue;
        }
        eprintln!("{}: {}", p.name, p.size());
        // Ours again with factrs's fixed λ₀ = 1e-10 (beside the shared 1e-3).
        let factrs_lambda = Rule {
            lambda_initial: FACTRS_LAMBDA,
            ..rule
        };
        let mut runs = vec![
            (Method::LevenbergMarquardt, rule, "LM", opts.ours_only),
            (Method::GaussNewton, rule, "GN", opts.ours_only),
            (
                Method::LevenbergMarquardt,
                factrs_lambda,
                LM_FACTRS_LAMBDA,
                true,
            ),
        ];
        if p.name == "Apartment" {
            runs.push((Method::LevenbergMarquardt, rule, LM_KEPT, true));
        }
        for (method, rule, label, ours_only) in runs {
            let r = bench(&p, method, opts, &rule, label, ours_only);
            for row in &r {
                eprintln!(
                    "  {} {:<12} {:>4} it  J = {:.9}  {} ms",
                    row.method,
                    row.solver,
                    row.iterations,
                    row.cost,
                    springs_bench::report::ms(row.total_ms)
                );
                if opts.tsv {
                    println!("{}", row.to_tsv());
                }
            }
            rows.extend(r);
        }
    }
    if opts.tsv {
        // Tells scripts/bench.sh the run is complete (Node's WASI may still
        // crash at exit).
        println!("# end");
        return Ok(());
    }
    let wasm: Vec<Row> = match &opts.wasm {
        Some(path) => std::fs::read_to_string(path)
            .map_err(|e| format!("{path}: {e}"))?
            .lines()
            .filter_map(Row::from_tsv)
            .collect(),
        None => Vec::new(),
    };
    let memory = if opts.memory && !opts.quick && cfg!(not(target_family = "wasm")) {
        let solvers: &[&str] = if opts.ours_only {
            &["springs"]
        } else {
            &["springs", "factrs", "tiny-solver"]
        };
        peaks("city10000", solvers)
    } else {
        Vec::new()
    };
    println!(
        "Stopping rule (every solver): relative decrease < {:e}, at most {} iterations; LM λ₀ = {:e} (ours, tiny-solver; factrs fixes its own at 1e-10). Times are medians over the timed runs (at least 5, after a warm-up), ours and the peers interleaved.\n",
        rule.relative_tolerance, rule.max_iterations, rule.lambda_initial
    );
    println!("### Ours against the peers (native, one thread)\n");
    let main: Vec<Row> = rows
        .iter()
        .filter(|r| r.method != LM_FACTRS_LAMBDA && r.method != LM_KEPT)
        .cloned()
        .collect();
    println!("{}", markdown_table(&main));
    println!(
        "### Ours with factrs's λ₀ = 1e-10 against factrs's LM\n\nfactrs fixes its initial damping at 1e-10 (it cannot be set), so this is ours run the way factrs runs; not interleaved with factrs (the factrs column is its row above).\n"
    );
    println!(
        "{}",
        markdown_versus(&rows, LM_FACTRS_LAMBDA, "factrs", "LM")
    );
    println!(
        "### Where our time goes: setup against iterations\n\nOurs LM at λ₀ = 1e-3 and at λ₀ = 1e-10 reach the same minimum in different numbers of iterations; the difference in time per difference in iterations estimates one iteration, the rest of the total is the one-time setup (ordering, symbolic factorization, workspace). Per-iteration figures above include that setup, spread over the iterations, as they do for the peers.\n"
    );
    println!("{}", markdown_setup(&rows, "LM", LM_FACTRS_LAMBDA));
    println!(
        "### w15.1's path: the Apartment re-solved with its workspace kept\n\nThe figure re-solves on every input; a slider or a kernel change keeps the graph's topology, so it keeps the ordering, Ω's pattern and the symbolic factorization of the last solve (widgets/src/smoother/model/workspaces.rs) and each input costs an LM run without the setup. The same LM from the same start, bit for bit the same estimate.\n"
    );
    println!("{}", markdown_kept(&rows, &wasm, LM_KEPT));
    if !wasm.is_empty() {
        println!("### Ours in wasm32-wasip1 (Node's WASI) against ours native\n");
        println!("{}", markdown_wasm(&rows, &wasm));
    }
    if !memory.is_empty() {
        println!("### Peak memory, city10000 LM (each solver in a process of its own)\n");
        println!("{}", markdown_peaks(&memory));
    }
    println!("### Targets (issue 8)\n");
    println!("{}", markdown_targets(&rows, &wasm, &memory, LM_KEPT));
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let opts = match parse(&args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("peers: {e}");
            return ExitCode::from(2);
        }
    };
    pin_threads();
    match run(&opts) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("peers: {e}");
            ExitCode::FAILURE
        }
    }
}
