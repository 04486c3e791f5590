//! `springs order FILE|--preset P`: the chapter's ordering table for any graph.

use serde::Serialize;
use springs_solver::symbolic::EliminationCounts;
use springs_solver::{eliminate, Ordering};

use crate::args::{Args, Spec, UsageError};
use crate::{escape, source, Failure};

pub const SPEC: Spec = Spec {
    options: &["preset", "seed"],
    switches: &["json", "help"],
    max_positionals: 1,
};

pub const HELP: &str = "\
springs order FILE.g2o | --preset SCENE [--seed N] [--json]

Symbolic elimination of the graph under every ordering: nnz(Omega) and nnz(L)
(lower triangle, scalar entries, diagonal included), L as % of dense, fill
edges (variable pairs joined by elimination that no factor joins) and
factorization flops (sum of squared column counts of L).

SCENE is one of: apartment, hub, loop, chain, chain:N, synthetic:N.";

pub fn run(args: &Args) -> Result<String, Failure> {
    let seed = args
        .number("seed", 42u64, 0, u64::MAX)
        .map_err(Failure::Usage)?;
    let problem = match (args.positionals.as_slice(), args.option("preset")) {
        ([path], None) => source::from_file(path)?,
        ([], Some(p)) => source::from_scene(source::scene(p, seed)?),
        _ => {
            return Err(Failure::Usage(UsageError(
                "order needs one FILE or --preset SCENE".into(),
            )))
        }
    };
    let structure = problem
        .graph
        .validate(&problem.values)
        .map_err(|e| Failure::Input(format!("{}: {e}", problem.name)))?;
    let mut rows = Vec::new();
    for o in [
        Ordering::MinimumDegree,
        Ordering::Amd,
        Ordering::Chronological,
        Ordering::PosesFirst,
        Ordering::LandmarksFirst,
    ] {
        let order = o
            .variable_order(&structure)
            .map_err(|e| Failure::Input(format!("{}: {e}", problem.name)))?;
        rows.push((o.name(), eliminate(&structure, &order)));
    }
    let mut out = String::new();
    for n in &problem.notes {
        if !args.switch("json") {
            outln!(out, "note: {n}");
        }
    }
    if args.switch("json") {
        let items: Vec<Row> = rows
            .iter()
            .map(|(name, e)| Row {
                ordering: name,
                counts: EliminationCounts {
                    nnz_omega: e.nnz_omega,
                    nnz_l: e.nnz_l,
                    fill_edges: e.fill_edges,
                    flops: e.flops,
                    total_dim: e.total_dim,
                },
                density: e.density(),
            })
            .collect();
        out.push_str(&escape::json(&items));
        return Ok(out);
    }
    outln!(
        out,
        "{}: {} unknowns, {} factors, nnz(Ω) = {}",
        problem.name,
        structure.total_dim(),
        problem.graph.len(),
        rows.first().map_or(0, |r| r.1.nnz_omega)
    );
    outln!(
        out,
        "{:<16} {:>10} {:>10} {:>10} {:>14}",
        "ordering",
        "nnz(L)",
        "% dense",
        "fill",
        "flops"
    );
    for (name, e) in &rows {
        outln!(
            out,
            "{:<16} {:>10} {:>9.1}% {:>10} {:>14}",
            name,
            e.nnz_l,
            100.0 * e.density(),
            e.fill_edges,
            e.flops
        );
    }
    Ok(out)
}

/// One ordering's row of `--json`: its name, the counts (nnz_omega, nnz_l,
/// fill_edges, flops, total_dim) and nnz(L) as a fraction of dense.
#[derive(Serialize)]
struct Row<'a> {
    ordering: &'a str,
    #[serde(flatten)]
    counts: EliminationCounts,
    density: f64,
}
