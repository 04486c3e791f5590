//! Which two poses the false closure should join.

use springs_scenes::apartment::{ApartmentConfig, DEFAULT_SEED};
use springs_scenes::chapter::apartment_numbers;
use springs_scenes::outliers::{FalseClosure, KernelScope};

use crate::noise::row_loss;

/// Which poses the false closure should join: every pair `from < to` at
/// least five apart, scored on the robustness rows alone (the sum of each
/// row's excess over 3 %), the best twenty printed.
pub fn closure_scan(config: &ApartmentConfig) {
    let n = config.route.poses;
    let mut scored: Vec<(f64, usize, usize)> = Vec::new();
    for from in 0..n {
        for to in from + 5..n {
            let closure = FalseClosure {
                from,
                to,
                ..FalseClosure::default()
            };
            let Ok(rows) =
                apartment_numbers(config, DEFAULT_SEED, &closure, KernelScope::LoopClosures)
            else {
                continue;
            };
            let excess: f64 = rows
                .iter()
                .filter(|r| r.name.starts_with("robustness"))
                .map(|r| (row_loss(r) - 1.03f64.ln()).max(0.0))
                .sum();
            scored.push((excess, from, to));
        }
    }
    scored.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (excess, from, to) in scored.iter().take(20) {
        println!("  x{from}–x{to}: {excess:.4}");
    }
}
