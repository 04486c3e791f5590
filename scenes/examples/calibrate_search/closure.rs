//! Which two poses the false closure should join, and which way it lies.

use springs_scenes::apartment::{ApartmentConfig, DEFAULT_SEED};
use springs_scenes::chapter::apartment_numbers;
use springs_scenes::outliers::{FalseClosure, KernelScope};

use crate::claims::w15_1_failures;
use crate::noise::row_loss;

/// Directions tried per pair in the first pass (15° apart), and in the
/// second, over the thirty best pairs (1° apart). The lie's magnitude
/// stays the chapter's 1.6 m.
const COARSE: usize = 24;
const FINE: usize = 360;
const REFINED: usize = 30;

/// One candidate false closure, scored.
struct Scored {
    /// The robustness rows' excess over 3 % (ln of the ratio).
    excess: f64,
    /// Rows `springs chapter` would flag.
    flagged: usize,
    closure: FalseClosure,
}

/// The false closure's robustness rows under `config`: excess and flags.
fn score(config: &ApartmentConfig, closure: FalseClosure) -> Option<Scored> {
    let rows = apartment_numbers(config, DEFAULT_SEED, &closure, KernelScope::LoopClosures).ok()?;
    let robust = || {
        rows.iter()
            .filter(|r| r.name.starts_with("robustness") && r.note.is_none())
    };
    Some(Scored {
        excess: robust()
            .map(|r| (row_loss(r) - 1.03f64.ln()).max(0.0))
            .sum(),
        flagged: robust().filter(|r| !r.agrees()).count(),
        closure,
    })
}

/// `pairs` at `turns` directions each, best first.
fn scan(config: &ApartmentConfig, pairs: &[(usize, usize)], turns: usize) -> Vec<Scored> {
    let mut scored: Vec<Scored> = Vec::new();
    for &(from, to) in pairs {
        for d in 0..turns {
            let direction = std::f64::consts::TAU * d as f64 / turns as f64;
            let closure = FalseClosure {
                from,
                to,
                direction,
                ..FalseClosure::default()
            };
            scored.extend(score(config, closure));
        }
    }
    scored.sort_by(|a, b| a.excess.total_cmp(&b.excess));
    scored
}

/// Every pair of poses at least five apart, each way round (the lie is
/// built in the first pose's frame), at every direction: scored on the
/// robustness rows of the chapter's table alone; the best twenty printed,
/// each with how many of w15.1's claims it breaks (they depend on the
/// false closure too: where GM is trapped, where Huber doubles).
pub fn closure_scan(config: &ApartmentConfig) {
    let n = config.route.poses;
    let all: Vec<(usize, usize)> = (0..n)
        .flat_map(|from| {
            (0..n)
                .filter(move |to| to.abs_diff(from) >= 5)
                .map(move |to| (from, to))
        })
        .collect();
    let mut best: Vec<(usize, usize)> = Vec::new();
    for s in scan(config, &all, COARSE) {
        let pair = (s.closure.from, s.closure.to);
        if !best.contains(&pair) && best.len() < REFINED {
            best.push(pair);
        }
    }
    let scored = scan(config, &best, FINE);
    for s in scored.iter().take(20) {
        let c = &s.closure;
        println!(
            "  x{}–x{} towards {:.4} rad: excess {:.4}, {} flagged, {} of w15.1's claims fail",
            c.from,
            c.to,
            c.direction,
            s.excess,
            s.flagged,
            w15_1_failures(config, c)
        );
    }
}
