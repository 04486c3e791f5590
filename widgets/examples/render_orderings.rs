//! Renders the ordering comparer to a PNG, timing each factorization here.
//!
//! `cargo run --release -p springs-widgets --example render_orderings -- OUT.png [PROBLEM [SIZE [WIDTH HEIGHT DPR]]]`
//!
//! PROBLEM is `loop`, `hub`, `apartment`, `chain` or `synthetic`; SIZE the
//! size control (poses). Prints the table it draws.

use std::time::Instant;

use springs_widgets::orderings::{render_orderings, OrderingsView, Problem};
use springs_widgets::sparsity::Preset;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(out) = args.first() else {
        eprintln!("usage: render_orderings OUT.png [PROBLEM [SIZE [W H DPR]]]");
        std::process::exit(2);
    };
    let mut state = OrderingsView::new(Problem::Preset(Preset::Apartment)).unwrap_or_else(fail);
    if let Some(size) = args.get(2).and_then(|s| s.parse().ok()) {
        state.set_size(size).unwrap_or_else(fail);
    }
    if let Some(p) = args.get(1) {
        state.set_problem(p).unwrap_or_else(fail);
    }
    let t0 = Instant::now();
    state.complete_series().unwrap_or_else(fail);
    eprintln!("size sweep: {:.0} ms", t0.elapsed().as_secs_f64() * 1e3);
    let t0 = Instant::now();
    let d = state.compute_agreement().unwrap_or_else(fail);
    eprintln!(
        "agreement: {d:e} ({:.0} ms)",
        t0.elapsed().as_secs_f64() * 1e3
    );
    let mut times = [f64::NAN; 4];
    for (k, t) in times.iter_mut().enumerate() {
        if !state.rows()[k].timeable() {
            continue;
        }
        let mut f = state.factorization(k).unwrap_or_else(fail);
        // Best of a few runs, after a warm-up.
        f.factorize_once().unwrap_or_else(fail);
        let runs = 5;
        let mut best = f64::INFINITY;
        for _ in 0..runs {
            let t0 = Instant::now();
            f.factorize_once().unwrap_or_else(fail);
            best = best.min(t0.elapsed().as_secs_f64() * 1e3);
        }
        *t = best;
    }
    state.set_times(&times);
    for (row, t) in state.rows().iter().zip(times) {
        let c = row.counts;
        eprintln!(
            "{:<16} nnz(L) {:>9} ({:5.1}%)  fill {:>8}  flops {:>13}  {:.3} ms",
            row.ordering.name(),
            c.nnz_l,
            100.0 * c.density(),
            c.fill_edges,
            c.flops,
            t
        );
    }
    for k in 0..4 {
        if let Some(p) = state.series().exponent(k) {
            eprintln!("exponent {}: {p:.3}", state.rows()[k].ordering.name());
        }
    }
    let num = |i: usize, d: f32| args.get(i).and_then(|s| s.parse::<f32>().ok()).unwrap_or(d);
    let (w, h, dpr) = (num(3, 960.0), num(4, 420.0), num(5, 1.0));
    let pixmap = render_orderings(&state, (w * dpr) as u32, (h * dpr) as u32, dpr);
    if let Err(e) = pixmap.save_png(out) {
        eprintln!("{out}: {e}");
        std::process::exit(1);
    }
}

fn fail<T, E: std::fmt::Display>(e: E) -> T {
    eprintln!("{e}");
    std::process::exit(2);
}
