//! `springs chapter`: every number the chapter cites, beside ours.

use springs_scenes::apartment::DEFAULT_SEED;
use springs_scenes::chapter::chapter_numbers;
use springs_scenes::robustness::exercise_5;
use springs_widgets::format;

use crate::args::{Args, Spec};
use serde::Serialize;
use springs_scenes::chapter::ChapterNumber;

use crate::{escape, Failure};

pub const SPEC: Spec = Spec {
    options: &[],
    switches: &["json", "help"],
    max_positionals: 0,
};

pub const HELP: &str = "\
springs chapter [--json]

Every number chapter 15 cites, beside the value Springs computes on the
default scenes (the Apartment loop, seed 42; the hub preset; the worked
example), with the ratio. Exact numbers must match to 1e-9; the Apartment's
come from a generator the book did not publish, so ours is calibrated to land
within 3% (minimum degree's nnz(L) within 2%; the flops at the digits the
chapter prints, 34 k and 22×). The robustness rows use the chapter's setup:
the kernel on the loop closures only. A note says why a number cannot match,
when it cannot.
The last line answers exercise 5 on w15.1 (the figure does not give it away):
the first lie on its slider at which Huber(1)'s RMSE has doubled, and the first
at which Geman–McClure(1)'s from the bad start has (twice its clean RMSE).";

pub fn run(args: &Args) -> Result<String, Failure> {
    let numbers = chapter_numbers().map_err(|e| Failure::Input(format!("chapter: {e}")))?;
    let mut out = String::new();
    if args.switch("json") {
        let items: Vec<Row> = numbers
            .iter()
            .map(|n| Row {
                number: n,
                ratio: n.ratio(),
                agrees: n.agrees(),
            })
            .collect();
        out.push_str(&escape::json(&items));
        return Ok(out);
    }
    let width = numbers
        .iter()
        .map(|n| n.name.chars().count())
        .max()
        .unwrap_or(10);
    outln!(
        out,
        "{:<width$}  {:>14}  {:>14}  {:>8}  {}",
        "number",
        "chapter",
        "ours",
        "ratio",
        "kind"
    );
    for n in &numbers {
        let kind = match (n.exact, n.agrees()) {
            (true, true) => "exact",
            (true, false) => "EXACT — MISMATCH",
            (false, true) => "calibrated",
            (false, false) if n.note.is_some() => "calibrated, cannot match",
            (false, false) => "CALIBRATED — OUTSIDE TOLERANCE",
        };
        outln!(
            out,
            "{:<width$}  {:>14}  {:>14}  {:>8}  {kind}{}",
            n.name,
            format_number(n.chapter),
            format_number(n.ours),
            n.ratio().map_or("—".into(), |r| format!("{r:.3}")),
            n.note.map_or(String::new(), |w| format!(" ({w})"))
        );
    }
    let answers =
        exercise_5(DEFAULT_SEED).map_err(|e| Failure::Input(format!("exercise 5: {e}")))?;
    outln!(out, "exercise 5: {answers}");
    Ok(out)
}

fn format_number(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e12 {
        format!("{v:.0}")
    } else if v.abs() >= 0.01 {
        format!("{v:.4}")
    } else {
        // As the figures write small numbers: the false closure's weight
        // reads 2×10⁻⁵ here as on the canvas and in the tiles.
        format::scientific(v, 4)
    }
}

/// One row of `--json`: the number (name, chapter, ours, exact, note) with
/// the ratio and whether it agrees.
#[derive(Serialize)]
struct Row<'a> {
    #[serde(flatten)]
    number: &'a ChapterNumber,
    ratio: Option<f64>,
    agrees: bool,
}
