//! Stage 2: every parameter, scored on what `springs chapter` prints.

use std::time::Instant;

use springs_scenes::apartment::{ApartmentConfig, DEFAULT_SEED};
use springs_scenes::chapter::{apartment_numbers, ChapterNumber};
use springs_scenes::outliers::{FalseClosure, KernelScope};
use springs_scenes::rng::Rng;

use crate::claims::w15_1_failures;
use crate::params::{params, propose, Param};
use crate::save;
use crate::structure::{crowding, graph_loss, structure_loss};

/// ln(ours / chapter) for a calibrated row, and how much of it the row's
/// tolerance does not forgive.
pub fn row_loss(n: &ChapterNumber) -> f64 {
    if n.exact || n.note.is_some() {
        return 0.0;
    }
    match n.ratio() {
        Some(r) if r > 0.0 && r.is_finite() => r.ln().abs(),
        Some(_) => 10.0,
        None => n.ours.abs(),
    }
}

/// A row of the ordering table: stage 1's, scored without a solve.
pub fn structural(n: &ChapterNumber) -> bool {
    n.name.contains("nnz") || n.name.contains("fill") || n.name.contains("flops")
}

/// Stage 2's loss, and the row that sets it.
pub fn noise_loss(config: &ApartmentConfig, check_w15_1: bool) -> (f64, String) {
    let Ok(rows) = apartment_numbers(
        config,
        DEFAULT_SEED,
        &FalseClosure::default(),
        KernelScope::LoopClosures,
    ) else {
        return (f64::INFINITY, "no solve".into());
    };
    let mut worst = (0.0, String::new());
    let (mut steps_off, mut excess, mut flagged) = (0.0, 0.0, 0.0);
    for n in &rows {
        if n.name == "LM steps" {
            steps_off = (n.ours - n.chapter).abs();
            continue;
        }
        if structural(n) {
            continue;
        }
        let l = row_loss(n);
        excess += (l - 1.03f64.ln()).max(0.0);
        if l > 1.03f64.ln() {
            flagged += 1.0;
        }
        if l > worst.0 {
            worst = (l, n.name.clone());
        }
    }
    // What `springs chapter` flags: every row's excess over 3 %, 0.02 for
    // each row flagged (fewer flags for the same excess), and a little of
    // the worst row's ratio to keep pulling inside.
    let mut loss = excess + 0.02 * flagged + 0.1 * worst.0 + steps_off;
    // w15.1's claims are worth checking only near the goal (they cost a
    // few solves more).
    if check_w15_1 {
        loss += w15_1_failures(config, &FalseClosure::default());
    }
    (loss, worst.1)
}

/// Stage 2: every parameter, keeping the graph's integers at least as
/// close to the chapter's as `start`'s (the structure may change where
/// they hold: another reflector may see another pose); `joint` lets them
/// go, the structure's loss added.
pub fn noise_stage(
    start: ApartmentConfig,
    iterations: usize,
    rng: &mut Rng,
    joint: bool,
) -> ApartmentConfig {
    let all = params();
    let every: Vec<&Param> = all.iter().collect();
    let bound = graph_loss(&start);
    let loss_of = |c: &ApartmentConfig, w15_1: bool| {
        let (l, w) = noise_loss(c, w15_1);
        (l + if joint { structure_loss(c) } else { 0.0 }, w)
    };
    let t = Instant::now();
    let hot = hot();
    let mut here = start;
    let (mut loss, mut why) = loss_of(&here, true);
    let (mut best, mut best_loss) = (here.clone(), loss);
    println!("stage 2 (noise): start loss {loss:.5} ({why})");
    for i in 1..=iterations {
        let next = propose(&here, &every, rng);
        if (!joint && graph_loss(&next) > bound) || crowding(&next) > 0.0 {
            continue;
        }
        // The loss a step may reach and still be kept: `loss` itself
        // when greedy; with CALIBRATE_HOT, the Metropolis rule at a
        // temperature falling from it a hundredfold over the run.
        let threshold = if hot > 0.0 {
            let temperature = hot * 0.01f64.powf(i as f64 / iterations as f64);
            loss - temperature * rng.uniform().max(1e-300).ln()
        } else {
            loss
        };
        // w15.1's claims cost six solves more: only for a step that
        // would be kept without them.
        if loss_of(&next, false).0 > threshold {
            continue;
        }
        let (l, w) = loss_of(&next, true);
        if l <= threshold {
            if l < best_loss {
                println!("  {i:>8}: {l:.5} (worst: {w})");
                save(&next);
                (best, best_loss) = (next.clone(), l);
            }
            here = next;
            (loss, why) = (l, w);
        }
    }
    println!(
        "stage 2: loss {best_loss:.5} after {iterations} candidates, {:.1} s (last kept: {loss:.5}, worst: {why})",
        t.elapsed().as_secs_f64()
    );
    best
}

/// `CALIBRATE_HOT=T`: anneal from temperature T (a step that raises the
/// loss by d is kept with probability e^(−d/T)); 0, the default, is greedy.
fn hot() -> f64 {
    std::env::var("CALIBRATE_HOT")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|t: &f64| t.is_finite() && *t >= 0.0)
        .unwrap_or(0.0)
}
