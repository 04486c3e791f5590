//! Every number the chapter cites, beside ours; then the bad start and the
//! time an Apartment solve takes.
//!
//! ```text
//! cargo run --release -p springs-scenes --example calibrate
//! ```
//!
//! `ratio` is ours / chapter; `✓` marks an exact match or a calibrated one
//! within its tolerance (3 %; the flops at the printed digits), `✗` one
//! outside, `!` one that cannot match (the note at the end says why).
//! `examples/calibrate_search/` is the search that calibrated them.

use std::time::{Duration, Instant};

use springs_scenes::apartment::{apartment, initial_estimate, Start, DEFAULT_SEED};
use springs_scenes::chapter::{chapter_numbers, smooth, table_kernels};
use springs_scenes::outliers::{with_false_closure, FalseClosure, KernelScope};
use springs_solver::Kernel;

fn main() {
    let numbers = match chapter_numbers() {
        Ok(n) => n,
        Err(e) => {
            eprintln!("calibrate: {e}");
            std::process::exit(1);
        }
    };
    println!(
        "{:<52} {:>11} {:>11} {:>7}",
        "number", "chapter", "ours", "ratio"
    );
    for n in &numbers {
        let ratio = n.ratio().map_or("—".to_string(), |r| format!("{r:.3}"));
        let mark = if n.note.is_some() {
            "!"
        } else if n.agrees() {
            "✓"
        } else {
            "✗"
        };
        println!(
            "{:<52} {:>11} {:>11} {:>7} {mark}{}",
            n.name,
            fmt(n.chapter),
            fmt(n.ours),
            ratio,
            if n.exact { " exact" } else { "" }
        );
    }
    for n in numbers.iter().filter(|n| n.note.is_some()) {
        println!("! {}: {}", n.name, n.note.unwrap_or_default());
    }
    if let Err(e) = bad_start() {
        eprintln!("bad start: {e}");
    }
    timing();
}

/// The stat tiles' bad-init row: RMSE with the false closure present and
/// the kernel on every factor, from dead reckoning and from the bad start
/// (relocalized through the false closure; `examples/robustness.rs` has the
/// lie-by-lie table).
fn bad_start() -> Result<(), Box<dyn std::error::Error>> {
    let clean = apartment(DEFAULT_SEED);
    let (lied, _) = with_false_closure(
        &clean,
        &FalseClosure::default(),
        Kernel::L2,
        KernelScope::All,
    )?;
    let bad_start = initial_estimate(&lied, Start::Relocalized)?;
    println!();
    println!(
        "bad start (relocalized through the false closure, kernel on every factor): initial RMSE {:.3} m (dead reckoning {:.3} m)",
        clean.trajectory_rmse(&bad_start)?,
        clean.trajectory_rmse(&clean.initial)?
    );
    println!(
        "{:<16} {:>16} {:>16}",
        "kernel", "from DR (m)", "from bad (m)"
    );
    for (name, kernel) in table_kernels() {
        let (s, _) =
            with_false_closure(&clean, &FalseClosure::default(), kernel, KernelScope::All)?;
        let a = s.trajectory_rmse(&smooth(&s, &s.initial)?.values)?;
        let b = s.trajectory_rmse(&smooth(&s, &bad_start)?.values)?;
        println!("{name:<16} {a:>16.3} {b:>16.3}");
    }
    Ok(())
}

/// Median wall time of the clean Apartment solve, next to the time it takes
/// just to evaluate J once per accepted step (the least any solver must do).
fn timing() {
    let scene = apartment(DEFAULT_SEED);
    let runs = 200;
    let mut solve = Vec::with_capacity(runs);
    let mut steps = 0;
    for _ in 0..runs {
        let t = Instant::now();
        match smooth(&scene, &scene.initial) {
            Ok(s) => steps = s.report.trials.len(),
            Err(e) => {
                eprintln!("timing: {e}");
                return;
            }
        }
        solve.push(t.elapsed());
    }
    let mut cost = Vec::with_capacity(runs);
    for _ in 0..runs {
        let t = Instant::now();
        let mut j = 0.0;
        for _ in 0..steps {
            j += scene.graph().cost(&scene.initial);
        }
        std::hint::black_box(j);
        cost.push(t.elapsed());
    }
    let (a, b) = (median(&mut solve), median(&mut cost));
    println!();
    println!(
        "Apartment solve (LM, {steps} trials): median {:.1} µs; {steps} cost evaluations alone: {:.1} µs (ratio {:.1}×)",
        a.as_secs_f64() * 1e6,
        b.as_secs_f64() * 1e6,
        a.as_secs_f64() / b.as_secs_f64().max(1e-12)
    );
}

fn median(v: &mut [Duration]) -> Duration {
    v.sort();
    v[v.len() / 2]
}

fn fmt(v: f64) -> String {
    if v != 0.0 && (v.abs() < 0.01 || v.abs() >= 1e5) {
        format!("{v:.3e}")
    } else {
        format!("{v:.4}")
    }
}
