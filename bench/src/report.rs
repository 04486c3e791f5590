//! Rows of the side-by-side bench, as plain text, as tab-separated values
//! (what the wasm run hands to the native one) and as the Markdown of
//! BENCHMARKS.md, with the targets marked met or missed.

use std::fmt::Write as _;

/// One solver on one problem with one method: medians over the runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub problem: String,
    pub method: String,
    pub solver: String,
    /// Linear solves of the last run.
    pub iterations: usize,
    /// ½Σ‖r̃‖² of the final estimate, by our cost function.
    pub cost: f64,
    /// The solver's own final ½Σ‖r̃‖², where its definition differs.
    pub own_cost: Option<f64>,
    /// Median wall time of a whole solve, ms.
    pub total_ms: f64,
    /// Fastest of the runs, ms: the least disturbed by other work.
    pub min_ms: f64,
    /// Runs behind the median.
    pub runs: usize,
}

impl Row {
    pub fn per_iteration_ms(&self) -> f64 {
        self.total_ms / self.iterations.max(1) as f64
    }

    /// The row as one tab-separated line.
    pub fn to_tsv(&self) -> String {
        format!(
            "{}\t{}\t{}\t{}\t{:e}\t{}\t{:e}\t{:e}\t{}",
            self.problem,
            self.method,
            self.solver,
            self.iterations,
            self.cost,
            self.own_cost.map_or("-".to_string(), |c| format!("{c:e}")),
            self.total_ms,
            self.min_ms,
            self.runs
        )
    }

    /// Reads a line written by [`to_tsv`](Self::to_tsv); `None` if it is
    /// not one.
    pub fn from_tsv(line: &str) -> Option<Row> {
        let f: Vec<&str> = line.trim_end().split('\t').collect();
        if f.len() != 9 {
            return None;
        }
        Some(Row {
            problem: f[0].to_string(),
            method: f[1].to_string(),
            solver: f[2].to_string(),
            iterations: f[3].parse().ok()?,
            cost: f[4].parse().ok()?,
            own_cost: if f[5] == "-" {
                None
            } else {
                Some(f[5].parse().ok()?)
            },
            total_ms: f[6].parse().ok()?,
            min_ms: f[7].parse().ok()?,
            runs: f[8].parse().ok()?,
        })
    }
}

/// Peak resident memory of one solver solving one problem in a process of
/// its own, kB.
#[derive(Clone, Debug, PartialEq)]
pub struct Peak {
    pub solver: String,
    pub problem: String,
    /// VmHWM once the problem is loaded and translated, before the solve.
    pub before_kb: u64,
    /// VmHWM after the solve.
    pub after_kb: u64,
}

/// `|a − b| / |b|`.
pub fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Milliseconds with three significant digits.
pub fn ms(t: f64) -> String {
    if t >= 100.0 {
        format!("{t:.0}")
    } else if t >= 10.0 {
        format!("{t:.1}")
    } else if t >= 1.0 {
        format!("{t:.2}")
    } else {
        format!("{t:.3}")
    }
}

fn ours<'r>(rows: &'r [Row], problem: &str, method: &str) -> Option<&'r Row> {
    rows.iter()
        .find(|r| r.problem == problem && r.method == method && r.solver == "springs")
}

/// The main table: one line per (problem, method, solver), with ours/peer
/// ratios and the agreement against ours.
pub fn markdown_table(rows: &[Row]) -> String {
    let mut s = String::new();
    s.push_str(
        "| problem | method | solver | iterations | final ½Σ‖r̃‖² | own ½Σ‖r̃‖² | total ms | ms / iteration | fastest run ms | runs | ours/peer total | ours/peer per iteration | \\|ΔJ\\|/J |\n\
         |---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let base = ours(rows, &r.problem, &r.method);
        let (ratio, ratio_it, agree) = match base {
            Some(o) if r.solver != "springs" => (
                format!("{:.3}", o.total_ms / r.total_ms),
                format!("{:.3}", o.per_iteration_ms() / r.per_iteration_ms()),
                format!("{:.1e}", relative(r.cost, o.cost)),
            ),
            _ => ("—".into(), "—".into(), "—".into()),
        };
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {:.9} | {} | {} | {} | {} | {} | {} | {} | {} |",
            r.problem,
            r.method,
            r.solver,
            r.iterations,
            r.cost,
            r.own_cost.map_or("".into(), |c| format!("{c:.9}")),
            ms(r.total_ms),
            ms(r.per_iteration_ms()),
            ms(r.min_ms),
            r.runs,
            ratio,
            ratio_it,
            agree
        );
    }
    s
}

/// Ours with another label (e.g. `LM λ₀=1e-10`) against one peer's row
/// with method `against` on the same problem.
pub fn markdown_versus(rows: &[Row], label: &str, peer: &str, against: &str) -> String {
    let mut s = String::new();
    s.push_str(
        "| problem | ours: iterations | ours: final ½Σ‖r̃‖² | ours: total ms | ours: ms / iteration | peer: iterations | ours/peer total | ours/peer per iteration | \\|ΔJ\\|/J |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for o in rows
        .iter()
        .filter(|r| r.method == label && r.solver == "springs")
    {
        let Some(p) = rows
            .iter()
            .find(|r| r.problem == o.problem && r.method == against && r.solver == peer)
        else {
            continue;
        };
        let _ = writeln!(
            s,
            "| {} | {} | {:.9} | {} | {} | {} | {:.3} | {:.3} | {:.1e} |",
            o.problem,
            o.iterations,
            o.cost,
            ms(o.total_ms),
            ms(o.per_iteration_ms()),
            p.iterations,
            o.total_ms / p.total_ms,
            o.per_iteration_ms() / p.per_iteration_ms(),
            relative(o.cost, p.cost)
        );
    }
    s
}

/// Ours at two iteration counts (labels `a`, `b`): the marginal cost of an
/// iteration, `(T_a − T_b)/(n_a − n_b)`, and what is left, the one-time
/// setup (ordering, symbolic analysis, workspace). An estimate: the two
/// runs' iterations are not all alike (rejected LM trials skip the
/// relinearization).
pub fn markdown_setup(rows: &[Row], a: &str, b: &str) -> String {
    let mut s = String::from(
        "| problem | iterations | total ms | iterations | total ms | ≈ ms per extra iteration | ≈ setup ms |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for ra in rows
        .iter()
        .filter(|r| r.method == a && r.solver == "springs")
    {
        let Some(rb) = ours(rows, &ra.problem, b) else {
            continue;
        };
        if ra.iterations == rb.iterations {
            continue;
        }
        let marginal = (ra.total_ms - rb.total_ms) / (ra.iterations as f64 - rb.iterations as f64);
        let setup = rb.total_ms - rb.iterations as f64 * marginal;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            ra.problem,
            ra.iterations,
            ms(ra.total_ms),
            rb.iterations,
            ms(rb.total_ms),
            ms(marginal),
            ms(setup)
        );
    }
    s
}

/// Our solver natively and in wasm, side by side.
pub fn markdown_wasm(native: &[Row], wasm: &[Row]) -> String {
    let mut s = String::new();
    s.push_str(
        "| problem | method | iterations native / wasm | native ms | wasm ms | wasm / native | ≤ 1.5 |\n\
         |---|---|---:|---:|---:|---:|---|\n",
    );
    for w in wasm {
        if let Some(n) = ours(native, &w.problem, &w.method) {
            let ratio = w.total_ms / n.total_ms;
            let _ = writeln!(
                s,
                "| {} | {} | {} / {} | {} | {} | {:.2} | {} |",
                w.problem,
                w.method,
                n.iterations,
                w.iterations,
                ms(n.total_ms),
                ms(w.total_ms),
                ratio,
                verdict(ratio <= 1.5)
            );
        }
    }
    s
}

/// Ours on the Apartment from scratch against a re-solve with the
/// workspace kept (method `kept`), native and, when measured, wasm.
pub fn markdown_kept(native: &[Row], wasm: &[Row], kept: &str) -> String {
    let mut s = String::from(
        "| build | iterations | from scratch ms | workspace kept ms | kept / scratch | same J |\n|---|---:|---:|---:|---:|---|\n",
    );
    for (label, rows) in [("native", native), ("wasm32", wasm)] {
        if let (Some(full), Some(k)) =
            (ours(rows, "Apartment", "LM"), ours(rows, "Apartment", kept))
        {
            let _ = writeln!(
                s,
                "| {label} | {} | {} | {} | {:.2} | {} |",
                k.iterations,
                ms(full.total_ms),
                ms(k.total_ms),
                k.total_ms / full.total_ms,
                if k.cost == full.cost { "yes" } else { "**no**" }
            );
        }
    }
    s
}

/// Peak memory per solver.
pub fn markdown_peaks(peaks: &[Peak]) -> String {
    let mut s = String::new();
    s.push_str(
        "| problem | solver | VmHWM before the solve (MB) | VmHWM after the solve (MB) |\n|---|---|---:|---:|\n",
    );
    for p in peaks {
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {:.1} |",
            p.problem,
            p.solver,
            p.before_kb as f64 / 1024.0,
            p.after_kb as f64 / 1024.0
        );
    }
    s
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "**met**"
    } else {
        "**missed**"
    }
}

/// The targets, each with the measured figure and met / missed.
pub fn markdown_targets(native: &[Row], wasm: &[Row], peaks: &[Peak], kept: &str) -> String {
    let mut s = String::from("| target | measured | verdict |\n|---|---|---|\n");
    let mut line = |target: String, measured: String, ok: Option<bool>| {
        let v = ok.map_or("not measured", verdict);
        let _ = writeln!(s, "| {target} | {measured} | {v} |");
    };
    for (peer, factor) in [("factrs", 2.0), ("tiny-solver", 5.0)] {
        for r in native.iter().filter(|r| {
            r.solver == peer
                && (r.problem.starts_with("synthetic")
                    || r.problem == "M3500"
                    || r.problem == "city10000")
        }) {
            if let Some(o) = ours(native, &r.problem, &r.method) {
                let speedup = r.per_iteration_ms() / o.per_iteration_ms();
                line(
                    format!(
                        "{} {}: per iteration ≥ {factor}× faster than {peer}",
                        r.problem, r.method
                    ),
                    format!(
                        "{speedup:.2}× ({} vs {} ms)",
                        ms(o.per_iteration_ms()),
                        ms(r.per_iteration_ms())
                    ),
                    Some(speedup >= factor),
                );
            }
        }
    }
    let total = |rows: &[Row], problem: &str| ours(rows, problem, "LM").map(|r| r.total_ms);
    for (problem, limit, rows, label) in [
        ("M3500", 50.0, native, "native"),
        ("city10000", 300.0, native, "native"),
        ("Apartment", 0.2, native, "native"),
        ("Apartment", 1.0, wasm, "wasm"),
    ] {
        let t = total(rows, problem);
        line(
            format!("{problem} LM total ≤ {} ms ({label})", ms(limit)),
            t.map_or("—".into(), |t| format!("{} ms", ms(t))),
            t.map(|t| t <= limit),
        );
    }
    for (limit, rows, label) in [(0.2, native, "native"), (1.0, wasm, "wasm")] {
        let t = ours(rows, "Apartment", kept).map(|r| r.total_ms);
        line(
            format!(
                "Apartment LM re-solve, workspace kept (w15.1 per input) ≤ {} ms ({label})",
                ms(limit)
            ),
            t.map_or("—".into(), |t| format!("{} ms", ms(t))),
            t.map(|t| t <= limit),
        );
    }
    let peak = peaks
        .iter()
        .find(|p| p.solver == "springs" && p.problem == "city10000");
    line(
        "city10000 peak memory ≤ 60 MB (ours)".into(),
        peak.map_or("—".into(), |p| {
            format!("{:.1} MB", p.after_kb as f64 / 1024.0)
        }),
        peak.map(|p| p.after_kb as f64 / 1024.0 <= 60.0),
    );
    let worst = wasm
        .iter()
        .filter_map(|w| ours(native, &w.problem, &w.method).map(|n| (w, w.total_ms / n.total_ms)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    line(
        "wasm / native ≤ 1.5 on every row".into(),
        worst.map_or("—".into(), |(w, r)| {
            format!("worst {r:.2} ({} {})", w.problem, w.method)
        }),
        worst.map(|(_, r)| r <= 1.5),
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tsv_round_trip() {
        let r = Row {
            problem: "M3500".into(),
            method: "LM".into(),
            solver: "springs".into(),
            iterations: 12,
            cost: 68.957_439_124,
            own_cost: Some(68.9),
            total_ms: 41.25,
            min_ms: 40.5,
            runs: 5,
        };
        assert_eq!(Row::from_tsv(&r.to_tsv()), Some(r.clone()));
        let none = Row {
            own_cost: None,
            ..r
        };
        assert_eq!(Row::from_tsv(&none.to_tsv()), Some(none));
        assert_eq!(Row::from_tsv("not a row"), None);
    }
}
