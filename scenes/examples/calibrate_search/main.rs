//! The search that calibrated the Apartment to the chapter's printed digits
//! (`ApartmentConfig::default`); rerun it to reproduce or redo the
//! calibration.
//!
//! ```text
//! cargo run --release -p springs-scenes --example calibrate_search -- structure|noise|joint|fit|closure|poses|show [ITERATIONS [SEED]]
//! ```
//!
//! A random local search (each step moves one to three parameters by a
//! normal step, snapped to a 1 cm / 0.01 rad grid for the geometry and a
//! 0.1 mm / 0.0001 grid for the noise; a step is kept when it does not make
//! the loss worse), in two stages, both from the current defaults, and a
//! third that descends where the second can only wander:
//!
//! 1. **Structure** — floor plan, route, sensor and where each reflector
//!    hangs (its wall, how far along, which side it faces, its aperture:
//!    [`Mount`](springs_scenes::apartment::Mount); a step slides a
//!    reflector along the walls laid end to end, flips its side, or now and
//!    then drops it anywhere). Which pose sees which reflector is geometry
//!    alone, so these numbers need no solve, only the symbolic elimination
//!    (microseconds). The loss is how far each is outside its tolerance:
//!    sightings 176 and landmarks 12 exactly; nnz(L) and fill edges under
//!    chronological, poses-first and landmarks-first exactly (4821 / 480,
//!    4821 / 480, 10935 / 1002); minimum degree's nnz(L) within 2 % of
//!    2563 and its fill within 3 % of 91; the naive orderings' flops at
//!    the printed digits (130 k, 130 k, 743 k: ours rounded to the nearest
//!    thousand) — not minimum degree's or the ratio, which cannot be met:
//!    beside nnz(L) = 2563, flops = Σⱼ cⱼ² ≥ nnz(L)²/189 = 34 757 for any
//!    order (Cauchy–Schwarz over the 189 columns), "35 k", and then
//!    743 k / 34 757 ≤ 21.4, not "22×" (`springs chapter` notes both);
//!    dead reckoning's RMSE and drift within 3 % (no solve, and the route
//!    is this stage's); plus the metres by which any two reflectors hang
//!    closer than 0.6 m.
//!    `CALIBRATE_SENSOR=1` keeps the walls and the route (and with them
//!    dead reckoning) and moves the reflectors and the sensor only;
//!    `CALIBRATE_BLIND=1` also asks that every pose see a reflector (a
//!    blind pose is dead reckoning's alone, and the smoother cannot move
//!    it by the evidence).
//! 2. **Noise** — every parameter again, the noise ones too (actual σ's
//!    — the turn bias stays the chapter's 3.5 %, and the factors' assumed
//!    σ's its factrs listing), but only steps that keep the graph's
//!    integers at least as close to the chapter's as they were are
//!    evaluated (which pose sees which reflector may change where they
//!    hold; `joint` lets the structure move too, its loss added). The
//!    loss sums, over every calibrated row of [`apartment_numbers`] (what
//!    `springs chapter` prints, robustness rows with the kernel on the loop
//!    closures as the chapter's listing does), how far |ln(ours /
//!    chapter)| is past ln 1.03; plus 0.02 for each row so flagged and a
//!    tenth of the worst row's; plus 1 for each LM step away from 7, and 1
//!    for each of w15.1's own claims that fails (kernel on every factor,
//!    bad start relocalized through the lie: Huber's two starts within 1 %,
//!    GM within 10 % of clean from dead reckoning and ≥ 2× from the bad
//!    start, DCS within 10 % of its clean map from both, at 1.6 m; GNC-GM
//!    within 10 % of its clean map from both starts at 1, 1.6, 3 and 5 m).
//! 3. **Fit** (`fit`) — Levenberg–Marquardt on the calibration itself:
//!    the rows' log-ratios past ±2 % (`CALIBRATE_BAND`) as residuals, their
//!    derivatives by finite differences over the parameters they depend on
//!    smoothly (walls, route, where each reflector hangs, the actual σ's;
//!    `CALIBRATE_FIT=noise`: the σ's alone), taking only steps that keep
//!    every sighting, stage 2's box and w15.1's claims
//!    (`CALIBRATE_CLAIMS=0` drops them). `CALIBRATE_ROWS=a,b` fits only
//!    the rows whose names start so, which asks whether a few rows can
//!    hold at once. It prints first, for each parameter, how strongly the
//!    rows answer to it (0 when it cannot move either way without changing
//!    a sighting) and how far it can move alone, each way, before one
//!    changes.
//!
//! Seed 42 is fixed throughout: the same unit draws, scaled by the σ's.
//!
//! `CALIBRATE_HOT=T` makes stage 2 anneal instead of descend: a step that
//! raises the loss by d is kept with probability e^(−d/T), T falling a
//! hundredfold over the run (the best is kept and printed as before).
//!
//! `CALIBRATE_FROM=file` starts from a configuration as a run's end prints
//! it ("name value" lines; `CALIBRATE_TO=file` keeps a run's best there as
//! it goes). `closure` scores which two poses the false closure should
//! join and which way its lie points (every pair at 24 directions, then
//! the thirty best at 1°, on the robustness rows; with how many of w15.1's
//! claims each breaks); `poses` prints each pose's
//! errors and move. `CALIBRATE_STEP=k` takes steps k times as long.
//! Every improvement is printed; the end prints the parameters and every
//! row.

mod claims;
mod closure;
mod fit;
mod noise;
mod params;
mod structure;

use springs_scenes::apartment::{ApartmentConfig, DEFAULT_SEED};
use springs_scenes::chapter::apartment_numbers;
use springs_scenes::outliers::{FalseClosure, KernelScope};
use springs_scenes::rng::Rng;

use params::{config_text, read_config};

/// Keeps the best so far where CALIBRATE_TO says, so a run can be stopped
/// any time (and continued with CALIBRATE_FROM).
pub fn save(c: &ApartmentConfig) {
    if let Ok(path) = std::env::var("CALIBRATE_TO") {
        if let Err(e) = std::fs::write(&path, config_text(c)) {
            eprintln!("{path}: {e}");
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map(String::as_str).unwrap_or("show");
    let iterations: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(5_000);
    let seed: u64 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(1);
    let mut rng = Rng::stream(seed, 99);
    // A run can start where another ended: CALIBRATE_FROM names a file of
    // "name value" lines as the end of a run prints them.
    let mut start = ApartmentConfig::default();
    if let Ok(path) = std::env::var("CALIBRATE_FROM") {
        match std::fs::read_to_string(&path) {
            Ok(text) => start = read_config(start, &text),
            Err(e) => {
                eprintln!("CALIBRATE_FROM {path}: {e}");
                std::process::exit(2);
            }
        }
    }
    // A reflector hung on a wall is seen from the side it faces only: an
    // aperture over π/2 (a corner's π, the defaults) would let the sensor
    // see it through its wall.
    for m in start.layout.reflectors.iter_mut() {
        m.acceptance = m.acceptance.min(std::f64::consts::FRAC_PI_2);
    }
    let best = match mode {
        "structure" => structure::structure_stage(start, 100 * iterations, &mut rng),
        "noise" => noise::noise_stage(start, iterations, &mut rng, false),
        "joint" => noise::noise_stage(start, iterations, &mut rng, true),
        "fit" => fit::fit_stage(start, iterations),
        "closure" => {
            closure::closure_scan(&start);
            return;
        }
        "poses" => {
            structure::print_poses(&start);
            return;
        }
        "show" => start,
        _ => {
            eprintln!("usage: calibrate_search structure|noise|joint|fit|closure|poses|show [ITERATIONS [SEED]]");
            std::process::exit(2);
        }
    };
    print!("{}", config_text(&best));
    structure::print_structure(&best);
    let (loss, why) = noise::noise_loss(&best, true);
    println!(
        "stage 2's loss {loss:.5} (worst: {why}); w15.1's claims failing: {}",
        claims::w15_1_failures(&best, &FalseClosure::default())
    );
    if let Ok(rows) = apartment_numbers(
        &best,
        DEFAULT_SEED,
        &FalseClosure::default(),
        KernelScope::LoopClosures,
    ) {
        for n in rows.iter().filter(|n| !n.exact) {
            let mark = if n.agrees() {
                "✓"
            } else if n.note.is_some() {
                "!"
            } else {
                "✗"
            };
            println!(
                "  {:<64} {:>12.5} {:>12.5} {mark}",
                n.name, n.chapter, n.ours
            );
        }
    }
}
