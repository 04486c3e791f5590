//! `springs order FILE|--preset P`: the chapter's ordering table for any graph.

use springs_solver::{eliminate, Ordering};

use crate::args::{Args, Spec, UsageError};
use crate::{json, source, Failure};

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
        let items: Vec<String> = rows
            .iter()
            .map(|(name, e)| {
                json::object(&[
                    ("ordering", json::string(name)),
                    ("nnz_omega", json::number(e.nnz_omega as f64)),
                    ("nnz_l", json::number(e.nnz_l as f64)),
                    ("density", json::number(e.density())),
                    ("fill_edges", json::number(e.fill_edges as f64)),
                    ("flops", json::number(e.flops as f64)),
                ])
            })
            .collect();
        outln!(out, "[{}]", items.join(","));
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
