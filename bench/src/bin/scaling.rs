//! Exercise 7, measured: synthetic loops with landmarks from 100 to 10,000
//! poses; nnz(L), fill, flops and numeric factorization time per ordering,
//! and the fitted log–log exponents.
//!
//! `cargo run --release -p springs-bench --bin scaling [-- --max 10000]`

use springs_bench::{loglog_slope, median_ms};
use springs_scenes::synthetic::synthetic_loop;
use springs_solver::optimizer::Workspace;
use springs_solver::{eliminate, Ordering};

/// Orderings whose factor would need more flops than this are not timed.
const FLOP_BUDGET: u64 = 20_000_000_000;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let max: usize = args
        .iter()
        .position(|a| a == "--max")
        .and_then(|i| args.get(i + 1))
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let sizes: Vec<usize> = [100, 200, 500, 1000, 2000, 5000, 10_000]
        .into_iter()
        .filter(|&n| n <= max)
        .collect();
    let orderings = [
        Ordering::MinimumDegree,
        Ordering::Amd,
        Ordering::Chronological,
        Ordering::LandmarksFirst,
    ];
    println!(
        "{:>6} {:>7} {:>16} {:>12} {:>10} {:>16} {:>10} {:>10}",
        "poses", "unknowns", "ordering", "nnz(L)", "fill", "flops", "order ms", "factor ms"
    );
    let mut series: Vec<Vec<(f64, f64, f64)>> = vec![Vec::new(); orderings.len()];
    for &n in &sizes {
        let scene = synthetic_loop(n, 7);
        let graph = scene.graph();
        let structure = graph
            .validate(&scene.initial)
            .expect("synthetic loops are well posed");
        for (k, o) in orderings.iter().enumerate() {
            let started = std::time::Instant::now();
            let order = o
                .variable_order(&structure)
                .expect("orderings succeed on valid graphs");
            let order_ms = started.elapsed().as_secs_f64() * 1e3;
            let e = eliminate(&structure, &order);
            let factor_ms = if e.flops <= FLOP_BUDGET {
                let mut ws = Workspace::new(graph, &scene.initial, o).expect("workspace");
                ws.linearize(graph, &scene.initial).expect("linearize");
                Some(median_ms(5, || ws.factorize().expect("positive definite")))
            } else {
                None
            };
            println!(
                "{:>6} {:>7} {:>16} {:>12} {:>10} {:>16} {:>10.2} {:>10}",
                n,
                structure.total_dim(),
                o.name(),
                e.nnz_l,
                e.fill_edges,
                e.flops,
                order_ms,
                factor_ms.map_or("—".to_string(), |t| format!("{t:.2}"))
            );
            series[k].push((n as f64, e.nnz_l as f64, factor_ms.unwrap_or(0.0)));
        }
    }
    println!("\nfitted exponents (nnz(L) ∝ n^a, factorization time ∝ n^b):");
    for (o, s) in orderings.iter().zip(&series) {
        let a = loglog_slope(&s.iter().map(|p| (p.0, p.1)).collect::<Vec<_>>());
        let b = loglog_slope(&s.iter().map(|p| (p.0, p.2)).collect::<Vec<_>>());
        println!(
            "{:>16}: a = {}, b = {}",
            o.name(),
            a.map_or("—".into(), |v| format!("{v:.2}")),
            b.map_or("—".into(), |v| format!("{v:.2}"))
        );
    }
}
