//! The search that calibrated the Apartment to the chapter's printed digits
//! (`ApartmentConfig::default`); rerun it to reproduce or redo the
//! calibration.
//!
//! ```text
//! cargo run --release -p springs-scenes --example calibrate_search -- structure|noise|joint|show [ITERATIONS [SEED]]
//! ```
//!
//! A random local search (each step moves one to three parameters by a
//! normal step, snapped to a 1 cm / 0.01 rad grid for the geometry and a
//! 0.1 mm / 0.0001 grid for the noise; a step is kept when it does not make
//! the loss worse), in two stages, both from the current defaults:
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
//!    dead reckoning) and moves the reflectors and the sensor only.
//! 2. **Noise** — every parameter again, the noise ones too (actual σ's
//!    — the turn bias stays the chapter's 3.5 %, and the factors' assumed
//!    σ's its factrs listing), but only steps that leave every structural
//!    number as it was are evaluated (`joint` lets the structure move too,
//!    its loss added). The loss is the largest |ln(ours / chapter)| over
//!    every calibrated row of [`apartment_numbers`] (what `springs chapter`
//!    prints, robustness rows with the kernel on the loop closures as the
//!    chapter's listing does), plus 1 for each LM step away from 7, plus 1
//!    for each of w15.1's own claims that fails (kernel on every factor,
//!    bad start relocalized through the 1.6 m lie: Huber's two starts
//!    within 1 %; GM within 10 % of clean from dead reckoning and ≥ 2×
//!    from the bad start; GNC-GM within 10 % of clean from the bad start).
//!
//! Seed 42 is fixed throughout: the same unit draws, scaled by the σ's.
//!
//! `CALIBRATE_FROM=file` starts from a configuration as a run's end prints
//! it ("name value" lines; `CALIBRATE_TO=file` keeps a run's best there as
//! it goes). `closure` scores which two poses the false closure should
//! join (every pair, on the robustness rows).
//! Every improvement is printed; the end prints the parameters and every
//! row.

use std::time::Instant;

use springs_scenes::apartment::{
    initial_estimate, ApartmentConfig, FloorPlan, Start, DEFAULT_SEED,
};
use springs_scenes::chapter::{apartment_numbers, ChapterNumber, ORDERING_TABLE, TABLE_ORDERINGS};
use springs_scenes::ordering_identities::LoopIncidence;
use springs_scenes::outliers::{with_false_closure, FalseClosure, KernelScope, DEFAULT_LIE};
use springs_scenes::rng::Rng;
use springs_scenes::robustness::{rmse, SolveFrom};
use springs_scenes::scene::{pose_shifts, FactorKind};
use springs_solver::optimizer::{graduated_non_convexity, GncConfig};
use springs_solver::symbolic::column_counts;
use springs_solver::Kernel;

/// One searched number of the configuration.
struct Param {
    name: &'static str,
    get: fn(&ApartmentConfig) -> f64,
    set: fn(&mut ApartmentConfig, f64),
    /// Grid the value is snapped to.
    grid: f64,
    /// Standard deviation of one step.
    step: f64,
    /// True for a noise parameter (searched in stage 2 only).
    noise: bool,
}

macro_rules! param {
    ($name:expr, $c:ident => $place:expr, $grid:expr, $step:expr, $noise:expr) => {
        Param {
            name: $name,
            get: |$c| $place,
            set: |$c, v| $place = v,
            grid: $grid,
            step: $step,
            noise: $noise,
        }
    };
}

/// Reflector `j`'s place as metres along `c`'s walls laid end to end
/// (in [`FloorPlan::walls`]'s order): one number, so a step can slide a
/// reflector off one wall onto the next.
fn outline_at(c: &ApartmentConfig, j: usize) -> f64 {
    let walls = FloorPlan::new(&c.layout).walls;
    let m = c.layout.reflectors[j];
    let before: f64 = walls[..m.wall].iter().map(|w| w.length()).sum();
    before + m.along * walls[m.wall].length()
}

/// Hangs reflector `j` `at` metres along `c`'s walls (modulo their length).
fn hang_at(c: &mut ApartmentConfig, j: usize, at: f64) {
    let walls = FloorPlan::new(&c.layout).walls;
    let total: f64 = walls.iter().map(|w| w.length()).sum();
    let mut s = at.rem_euclid(total);
    for (k, w) in walls.iter().enumerate() {
        let len = w.length();
        if s <= len || k + 1 == walls.len() {
            c.layout.reflectors[j].wall = k;
            c.layout.reflectors[j].along = (s / len).clamp(0.0, 1.0);
            return;
        }
        s -= len;
    }
}

fn params() -> Vec<Param> {
    vec![
        param!("corridor_length", c => c.layout.corridor_length, 0.01, 0.2, false),
        param!("corridor_width", c => c.layout.corridor_width, 0.01, 0.05, false),
        param!("room_west", c => c.layout.room_west, 0.01, 0.15, false),
        param!("room_east", c => c.layout.room_east, 0.01, 0.15, false),
        param!("room_depth", c => c.layout.room_depth, 0.01, 0.15, false),
        param!("door_c", c => c.layout.door_c, 0.01, 0.1, false),
        param!("door_c_width", c => c.layout.door_c_width, 0.01, 0.05, false),
        param!("door_a", c => c.layout.door_a, 0.01, 0.15, false),
        param!("door_a_width", c => c.layout.door_a_width, 0.01, 0.05, false),
        param!("lane", c => c.route.lane, 0.01, 0.03, false),
        param!("home", c => c.route.home, 0.01, 0.05, false),
        param!("door_offset", c => c.route.door_offset, 0.01, 0.03, false),
        param!("room_margin", c => c.route.room_margin, 0.01, 0.05, false),
        param!("corner_radius", c => c.route.corner_radius, 0.01, 0.03, false),
        param!("max_range", c => c.sensor.max_range, 0.01, 0.15, false),
        param!("half_fov", c => c.sensor.half_fov, 0.01, 0.03, false),
        param!("reach 0", c => c.sensor.reach[0], 0.01, 0.04, false),
        param!("reach 1", c => c.sensor.reach[1], 0.01, 0.04, false),
        param!("reach 2", c => c.sensor.reach[2], 0.01, 0.04, false),
        param!("reach 3", c => c.sensor.reach[3], 0.01, 0.04, false),
        param!("reach 4", c => c.sensor.reach[4], 0.01, 0.04, false),
        param!("reach 5", c => c.sensor.reach[5], 0.01, 0.04, false),
        param!("reach 6", c => c.sensor.reach[6], 0.01, 0.04, false),
        param!("reach 7", c => c.sensor.reach[7], 0.01, 0.04, false),
        param!("reach 8", c => c.sensor.reach[8], 0.01, 0.04, false),
        param!("reach 9", c => c.sensor.reach[9], 0.01, 0.04, false),
        param!("reach 10", c => c.sensor.reach[10], 0.01, 0.04, false),
        param!("reach 11", c => c.sensor.reach[11], 0.01, 0.04, false),
        Param {
            name: "at 0",
            get: |c| outline_at(c, 0),
            set: |c, v| hang_at(c, 0, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 0", c => c.layout.reflectors[0].side, 1.0, 0.0, false),
        param!("accept 0", c => c.layout.reflectors[0].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 1",
            get: |c| outline_at(c, 1),
            set: |c, v| hang_at(c, 1, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 1", c => c.layout.reflectors[1].side, 1.0, 0.0, false),
        param!("accept 1", c => c.layout.reflectors[1].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 2",
            get: |c| outline_at(c, 2),
            set: |c, v| hang_at(c, 2, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 2", c => c.layout.reflectors[2].side, 1.0, 0.0, false),
        param!("accept 2", c => c.layout.reflectors[2].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 3",
            get: |c| outline_at(c, 3),
            set: |c, v| hang_at(c, 3, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 3", c => c.layout.reflectors[3].side, 1.0, 0.0, false),
        param!("accept 3", c => c.layout.reflectors[3].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 4",
            get: |c| outline_at(c, 4),
            set: |c, v| hang_at(c, 4, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 4", c => c.layout.reflectors[4].side, 1.0, 0.0, false),
        param!("accept 4", c => c.layout.reflectors[4].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 5",
            get: |c| outline_at(c, 5),
            set: |c, v| hang_at(c, 5, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 5", c => c.layout.reflectors[5].side, 1.0, 0.0, false),
        param!("accept 5", c => c.layout.reflectors[5].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 6",
            get: |c| outline_at(c, 6),
            set: |c, v| hang_at(c, 6, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 6", c => c.layout.reflectors[6].side, 1.0, 0.0, false),
        param!("accept 6", c => c.layout.reflectors[6].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 7",
            get: |c| outline_at(c, 7),
            set: |c, v| hang_at(c, 7, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 7", c => c.layout.reflectors[7].side, 1.0, 0.0, false),
        param!("accept 7", c => c.layout.reflectors[7].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 8",
            get: |c| outline_at(c, 8),
            set: |c, v| hang_at(c, 8, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 8", c => c.layout.reflectors[8].side, 1.0, 0.0, false),
        param!("accept 8", c => c.layout.reflectors[8].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 9",
            get: |c| outline_at(c, 9),
            set: |c, v| hang_at(c, 9, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 9", c => c.layout.reflectors[9].side, 1.0, 0.0, false),
        param!("accept 9", c => c.layout.reflectors[9].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 10",
            get: |c| outline_at(c, 10),
            set: |c, v| hang_at(c, 10, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 10", c => c.layout.reflectors[10].side, 1.0, 0.0, false),
        param!("accept 10", c => c.layout.reflectors[10].acceptance, 0.01, 0.1, false),
        Param {
            name: "at 11",
            get: |c| outline_at(c, 11),
            set: |c, v| hang_at(c, 11, v),
            grid: 0.01,
            step: 0.8,
            noise: false,
        },
        param!("side 11", c => c.layout.reflectors[11].side, 1.0, 0.0, false),
        param!("accept 11", c => c.layout.reflectors[11].acceptance, 0.01, 0.1, false),
        param!("odometry σx", c => c.noise.actual.odometry[0], 1e-4, 0.001, true),
        param!("odometry σy", c => c.noise.actual.odometry[1], 1e-4, 0.001, true),
        param!("odometry σθ", c => c.noise.actual.odometry[2], 1e-4, 0.0005, true),
        param!("loop σ", c => c.noise.actual.loop_closure, 1e-4, 0.002, true),
        param!("range σ", c => c.noise.actual.range, 1e-4, 0.005, true),
        param!("bearing σ", c => c.noise.actual.bearing, 1e-4, 0.003, true),
    ]
}

/// How far `ours` is outside `[lo, hi]`, relative to the target.
fn outside(ours: f64, lo: f64, hi: f64, target: f64) -> f64 {
    (lo - ours).max(ours - hi).max(0.0) / target
}

/// One structural number: ours, the interval it must land in, and the
/// scale of its miss (the miss is how far outside, over `scale`).
struct Target {
    name: String,
    ours: f64,
    lo: f64,
    hi: f64,
    scale: f64,
}

impl Target {
    fn miss(&self) -> f64 {
        outside(self.ours, self.lo, self.hi, self.scale)
    }
}

/// Every structural number of `c` against the chapter's.
fn structure_targets(config: &ApartmentConfig) -> Option<Vec<Target>> {
    let scene = config.build(DEFAULT_SEED).ok()?;
    // An exact integer costs 0.01 per unit off (a fill edge, a sighting; 9
    // entries of L, a landmark–landmark or pose–pose block); the
    // tolerances below, their relative miss.
    let exact = |name: &str, ours: f64, target: f64, unit: f64| Target {
        name: name.to_string(),
        ours,
        lo: target,
        hi: target,
        scale: 100.0 * unit,
    };
    let mut out = vec![
        exact(
            "sightings",
            scene.count(FactorKind::Sighting) as f64,
            176.0,
            1.0,
        ),
        exact("landmarks", scene.initial.landmarks.len() as f64, 12.0, 0.1),
    ];
    let s = scene.graph().structure(&scene.initial).ok()?;
    for (k, o) in TABLE_ORDERINGS.iter().enumerate() {
        let c = o
            .variable_order(&s)
            .and_then(|order| column_counts(&s, &order))
            .ok()?;
        let (nnz, fill) = (c.counts.nnz_l as f64, c.counts.fill_edges as f64);
        let row = &ORDERING_TABLE[k];
        let (nnz_t, fill_t, flops_t) = (row.nnz_l, row.fill, row.flops);
        let name = o.name();
        if k == 0 {
            let within = |what: &str, ours: f64, t: f64, f: f64| Target {
                name: format!("{name} {what}"),
                ours,
                lo: (1.0 - f) * t,
                hi: (1.0 + f) * t,
                scale: t,
            };
            out.push(within("nnz(L)", nnz, nnz_t, 0.02));
            out.push(within("fill", fill, fill_t, 0.03));
        } else {
            out.push(exact(&format!("{name} nnz(L)"), nnz, nnz_t, 9.0));
            out.push(exact(&format!("{name} fill"), fill, fill_t, 1.0));
        }
        // Printed to the thousand: ours must round to the chapter's. Not
        // minimum degree's "34 k", which cannot beside its 2 563 (flops =
        // Σ c² ≥ nnz(L)² / 189 = 34 757 for any order, Cauchy–Schwarz),
        // and with it the ratio (≤ 743 499 / 34 757 = 21.4, not "22×"):
        // `springs chapter` notes both, and they are not searched.
        if k > 0 {
            out.push(Target {
                name: format!("{name} flops"),
                ours: c.counts.flops as f64,
                lo: flops_t - 500.0,
                hi: flops_t + 499.0,
                scale: flops_t,
            });
        }
    }
    // Dead reckoning needs no solve either, and it is the route's: within
    // 3 % of the chapter's 0.581 m RMSE and 1.66 m drift (the noise stage
    // could not move the route far without changing the structure).
    let dr = scene.dead_reckoning.as_ref()?;
    let within = |name: &str, ours: f64, t: f64| Target {
        name: name.into(),
        ours,
        lo: 0.97 * t,
        hi: 1.03 * t,
        scale: t,
    };
    out.push(within(
        "dead reckoning RMSE",
        scene.trajectory_rmse(dr).ok()?,
        0.581,
    ));
    out.push(within(
        "dead reckoning drift",
        scene.final_drift(dr).ok()?,
        1.66,
    ));
    // And how far off it is in room C: the smoother moves those poses
    // about that far (the chapter's "about 0.4 m").
    let truth = scene.truth.as_ref()?;
    let off = pose_shifts(dr, truth).ok()?;
    out.push(within(
        "dead reckoning room C",
        config.room_c_mean(&off, truth),
        0.4,
    ));
    Some(out)
}

/// How close two reflectors may hang, metres: nearer, the map would draw
/// one on top of the other.
const APART: f64 = 0.6;

/// How far the reflectors crowd closer than [`APART`], summed over pairs.
fn crowding(config: &ApartmentConfig) -> f64 {
    let m = FloorPlan::new(&config.layout).reflectors;
    let mut sum = 0.0;
    for (i, a) in m.iter().enumerate() {
        for b in &m[i + 1..] {
            sum += (APART - (a - b).norm()).max(0.0);
        }
    }
    sum
}

/// Stage 1's loss (0: every structural number of the chapter holds, and
/// no two reflectors crowd).
fn structure_loss(config: &ApartmentConfig) -> f64 {
    structure_targets(config).map_or(f64::INFINITY, |t| {
        t.iter().map(Target::miss).sum::<f64>() + crowding(config)
    })
}

/// ln(ours / chapter) for a calibrated row, and how much of it the row's
/// tolerance does not forgive.
fn row_loss(n: &ChapterNumber) -> f64 {
    if n.exact || n.note.is_some() {
        return 0.0;
    }
    match n.ratio() {
        Some(r) if r > 0.0 && r.is_finite() => r.ln().abs(),
        Some(_) => 10.0,
        None => n.ours.abs(),
    }
}

/// w15.1's claims that fail (each counts 1): what the Chromium tests
/// assert at the chapter's lie, every factor guarded, the bad start
/// relocalized through the lie — Huber's two starts within 1 %; GM within
/// 10 % of its clean map from dead reckoning and at least twice it from
/// the bad start; GNC-GM and DCS within 10 % of their own clean maps from
/// both starts.
fn w15_1_failures(config: &ApartmentConfig) -> f64 {
    let Ok(scene) = config.build(DEFAULT_SEED) else {
        return 10.0;
    };
    let (Ok(huber), Ok(gm), Ok(dcs)) = (
        Kernel::huber(1.0),
        Kernel::geman_mcclure(1.0),
        Kernel::dcs(1.0),
    ) else {
        return 10.0;
    };
    let lie = Some(DEFAULT_LIE);
    let run = |k, lie, from| rmse(&scene, k, lie, from).unwrap_or(f64::NAN);
    let mut fails = 0.0;
    // NaN (a failed solve) counts as a failure: `holds` is false for it.
    let holds = |ok: bool| if ok { 0.0 } else { 1.0 };
    let near = |a: f64, clean: f64| (a - clean).abs() <= 0.1 * clean;
    let (a, b) = (
        run(huber, lie, SolveFrom::DeadReckoning),
        run(huber, lie, SolveFrom::BadStart),
    );
    fails += holds((a - b).abs() < 0.01 * a);
    let clean = run(gm, None, SolveFrom::DeadReckoning);
    let a = run(gm, lie, SolveFrom::DeadReckoning);
    let b = run(gm, lie, SolveFrom::BadStart);
    fails += holds(near(a, clean));
    fails += holds(b >= 2.0 * clean);
    let clean = run(dcs, None, SolveFrom::DeadReckoning);
    fails += holds(near(run(dcs, lie, SolveFrom::DeadReckoning), clean));
    fails += holds(near(run(dcs, lie, SolveFrom::BadStart), clean));
    let gnc = |s: &springs_scenes::scene::Scene, start| {
        graduated_non_convexity(s.graph(), start, &GncConfig::default())
            .ok()
            .and_then(|y| s.trajectory_rmse(&y.values).ok())
            .unwrap_or(f64::NAN)
    };
    let mut clean_scene = scene.clone();
    clean_scene.set_kernel(gm);
    let gnc_clean = gnc(&clean_scene, clean_scene.initial.clone());
    let (a, b) = with_false_closure(&scene, &FalseClosure::default(), gm, KernelScope::All)
        .ok()
        .map_or((f64::NAN, f64::NAN), |(s, _)| {
            let bad = initial_estimate(&s, Start::Relocalized).ok();
            (
                gnc(&s, s.initial.clone()),
                bad.map_or(f64::NAN, |bad| gnc(&s, bad)),
            )
        });
    fails + holds(near(a, gnc_clean)) + holds(near(b, gnc_clean))
}

/// Stage 2's loss, and the row that sets it.
fn noise_loss(config: &ApartmentConfig, check_w15_1: bool) -> (f64, String) {
    let Ok(rows) = apartment_numbers(
        config,
        DEFAULT_SEED,
        &FalseClosure::default(),
        KernelScope::LoopClosures,
    ) else {
        return (f64::INFINITY, "no solve".into());
    };
    let mut worst = (0.0, String::new());
    let (mut steps_off, mut excess) = (0.0, 0.0);
    for n in &rows {
        if n.name == "LM steps" {
            steps_off = (n.ours - n.chapter).abs();
            continue;
        }
        // The structural rows are stage 1's.
        if n.name.contains("nnz") || n.name.contains("fill") || n.name.contains("flops") {
            continue;
        }
        let l = row_loss(n);
        excess += (l - 1.03f64.ln()).max(0.0);
        if l > worst.0 {
            worst = (l, n.name.clone());
        }
    }
    // What `springs chapter` flags: every row's excess over 3 %, and a
    // little of the worst row's ratio to keep pulling inside.
    let mut loss = excess + 0.1 * worst.0 + steps_off;
    // w15.1's claims are worth checking only near the goal (they cost a
    // few solves more).
    if check_w15_1 {
        loss += w15_1_failures(config);
    }
    (loss, worst.1)
}

fn snap(v: f64, grid: f64) -> f64 {
    (v / grid).round() * grid
}

/// One random step from `c`: 1–3 parameters of `which` moved, each kept
/// within ±35 % of the chapter-era defaults (so the Apartment stays the
/// apartment the figures draw).
fn propose(c: &ApartmentConfig, ps: &[&Param], rng: &mut Rng) -> ApartmentConfig {
    let base = ApartmentConfig::default();
    let mut next = c.clone();
    let moves = 1 + (rng.uniform() * 3.0) as usize;
    for _ in 0..moves {
        let p = ps[((rng.uniform() * ps.len() as f64) as usize).min(ps.len() - 1)];
        let here = (p.get)(&next);
        // A reflector changes sides by a flip, and now and then hangs
        // anywhere on the walls (its place is taken modulo the outline).
        if p.name.starts_with("side") {
            (p.set)(&mut next, -here);
            continue;
        }
        if p.name.starts_with("at ") && rng.uniform() < 0.1 {
            let outline: f64 = FloorPlan::new(&next.layout)
                .walls
                .iter()
                .map(|w| w.length())
                .sum();
            (p.set)(&mut next, snap(rng.uniform() * outline, p.grid));
            continue;
        }
        let v = snap(here + rng.normal(p.step), p.grid);
        let b = (p.get)(&base);
        // A reflector's reach stays in [0.5, 1] (the sensor's range is the
        // largest reflector's), its aperture in [0.2, π/2] (seen from the
        // side of the wall it faces only), its place anywhere.
        let ok = if p.name.starts_with("reach") {
            (0.5..=1.0).contains(&v)
        } else if p.name.starts_with("accept") {
            (0.2..=std::f64::consts::FRAC_PI_2).contains(&v)
        } else if p.name.starts_with("at ") {
            true
        } else {
            (v - b).abs() <= 0.35 * b
        };
        if (v > 0.0 || p.name.starts_with("at ")) && ok {
            (p.set)(&mut next, v);
        }
    }
    next
}

/// The structural numbers of `c`, as stage 1 sees them.
fn print_structure(c: &ApartmentConfig) {
    for t in structure_targets(c).unwrap_or_default() {
        let mark = if t.miss() > 0.0 { "✗" } else { "✓" };
        println!(
            "  {:<24} {:>10.2}   [{}, {}] {mark}",
            t.name, t.ours, t.lo, t.hi
        );
    }
    if let Some(inc) = c
        .build(DEFAULT_SEED)
        .ok()
        .as_ref()
        .and_then(LoopIncidence::of)
    {
        println!(
            "  sightings {}, Σ first sighting {} (122), Σ m_j {} (428); first {:?}",
            inc.sightings,
            inc.first_sum(),
            inc.lowest_sum(),
            inc.first
        );
    }
    for (j, m) in c.layout.reflectors.iter().enumerate() {
        println!(
            "  mount {j}: wall {} along {:.6} side {} acceptance {:.2}",
            m.wall, m.along, m.side, m.acceptance
        );
    }
    if let Ok(sim) = springs_scenes::apartment::simulate(c, DEFAULT_SEED) {
        for (l, m) in sim.landmarks.iter().enumerate() {
            let seen: Vec<usize> = sim
                .sightings
                .iter()
                .filter(|z| z.landmark == l)
                .map(|z| z.pose)
                .collect();
            // How far off its wall's normal the reflector is seen: the
            // aperture the structure actually uses.
            let plan = FloorPlan::new(&c.layout);
            let widest = (0..plan.reflectors.len())
                .find(|&j| (plan.reflectors[j] - m).norm() < 1e-12)
                .map_or(f64::NAN, |j| {
                    let normal = plan.facing[j].0;
                    seen.iter()
                        .map(|&t| {
                            let d = sim.poses[t].translation() - m;
                            (d.dot(&normal) / d.norm()).clamp(-1.0, 1.0).acos()
                        })
                        .fold(0.0, f64::max)
                });
            println!(
                "  m{l} at ({:.2}, {:.2}): {} poses {seen:?}, widest {widest:.2} rad off its wall's normal",
                m.x,
                m.y,
                seen.len()
            );
        }
    }
}

fn config_text(c: &ApartmentConfig) -> String {
    params()
        .iter()
        .map(|p| format!("  {:<16} {:.4}\n", p.name, (p.get)(c)))
        .collect()
}

fn print_config(c: &ApartmentConfig) {
    print!("{}", config_text(c));
}

/// Keeps the best so far where CALIBRATE_TO says, so a run can be stopped
/// any time (and continued with CALIBRATE_FROM).
fn save(c: &ApartmentConfig) {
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
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        for line in text.lines() {
            let Some((name, value)) = line.trim().rsplit_once(' ') else {
                continue;
            };
            let (name, value) = (name.trim(), value.parse::<f64>());
            if let (Some(p), Ok(v)) = (params().into_iter().find(|p| p.name == name), value) {
                (p.set)(&mut start, v);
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
        "structure" => structure_stage(start, 100 * iterations, &mut rng),
        "noise" => noise_stage(start, iterations, &mut rng, false),
        "joint" => noise_stage(start, iterations, &mut rng, true),
        "closure" => {
            closure_scan(&start);
            return;
        }
        "show" => start,
        _ => {
            eprintln!("usage: calibrate_search structure|noise|joint|show [ITERATIONS [SEED]]");
            std::process::exit(2);
        }
    };
    print_config(&best);
    print_structure(&best);
    let (loss, why) = noise_loss(&best, true);
    println!(
        "stage 2's loss {loss:.5} (worst: {why}); w15.1's claims failing: {}",
        w15_1_failures(&best)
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

/// Stage 1: simulated annealing on the structure alone, from `start`.
fn structure_stage(start: ApartmentConfig, budget: usize, rng: &mut Rng) -> ApartmentConfig {
    let all = params();
    // CALIBRATE_SENSOR=1 keeps the floor plan's walls and the route (and
    // with them dead reckoning's drift) and moves the reflectors and the
    // sensor only.
    let sensor_only = std::env::var_os("CALIBRATE_SENSOR").is_some();
    let sensor_param = |p: &&Param| {
        ["at ", "side", "accept", "reach", "max_range", "half_fov"]
            .iter()
            .any(|k| p.name.starts_with(k))
    };
    let geometry: Vec<&Param> = all
        .iter()
        .filter(|p| !p.noise && (!sensor_only || sensor_param(p)))
        .collect();
    let t = Instant::now();
    let mut best = start;
    let mut loss = structure_loss(&best);
    println!("stage 1 (structure): start loss {loss:.5}");
    let (mut here, mut here_loss) = (best.clone(), loss);
    let mut tried = 0;
    while loss > 0.0 && tried < budget {
        tried += 1;
        // A worse step is taken with probability exp(−Δ / T), T falling
        // from 0.003 to 0; back to the best every 20 000 steps.
        let temperature = 0.003 * (1.0 - tried as f64 / budget as f64);
        if tried % 20_000 == 0 {
            (here, here_loss) = (best.clone(), loss);
        }
        let next = propose(&here, &geometry, rng);
        let l = structure_loss(&next);
        if l <= here_loss || rng.uniform() < (-(l - here_loss) / temperature).exp() {
            (here, here_loss) = (next, l);
            if l < loss {
                best = here.clone();
                loss = l;
                save(&best);
                let off: Vec<String> = structure_targets(&best)
                    .unwrap_or_default()
                    .iter()
                    .filter(|t| t.miss() > 0.0)
                    .map(|t| format!("{} {:.0}", t.name, t.ours))
                    .collect();
                println!("  {tried:>8}: {l:.5}; off: {}", off.join(", "));
            }
        }
    }
    println!(
        "stage 1: loss {loss:.5} after {tried} candidates, {:.1} s",
        t.elapsed().as_secs_f64()
    );
    best
}

/// The structural numbers alone, to compare two configurations' structure.
fn structure_key(c: &ApartmentConfig) -> Vec<f64> {
    structure_targets(c)
        .unwrap_or_default()
        .iter()
        .map(|t| t.ours)
        .collect()
}

/// Stage 2: every parameter, keeping the structure exactly that of
/// `start` (`joint`: the structure may change, its loss added).
fn noise_stage(
    start: ApartmentConfig,
    iterations: usize,
    rng: &mut Rng,
    joint: bool,
) -> ApartmentConfig {
    let all = params();
    let every: Vec<&Param> = all.iter().collect();
    let key = structure_key(&start);
    let loss_of = |c: &ApartmentConfig, w15_1: bool| {
        let (l, w) = noise_loss(c, w15_1);
        (l + if joint { structure_loss(c) } else { 0.0 }, w)
    };
    let t = Instant::now();
    let mut best = start;
    let (mut loss, mut why) = loss_of(&best, true);
    println!("stage 2 (noise): start loss {loss:.5} ({why})");
    for i in 1..=iterations {
        let next = propose(&best, &every, rng);
        if (!joint && structure_key(&next) != key) || crowding(&next) > 0.0 {
            continue;
        }
        // w15.1's claims cost six solves more: only for a step that
        // would be kept without them.
        if loss_of(&next, false).0 > loss {
            continue;
        }
        let (l, w) = loss_of(&next, true);
        if l <= loss {
            if l < loss {
                println!("  {i:>8}: {l:.5} (worst: {w})");
                save(&next);
            }
            best = next;
            (loss, why) = (l, w);
        }
    }
    println!(
        "stage 2: loss {loss:.5} (worst: {why}) after {iterations} candidates, {:.1} s",
        t.elapsed().as_secs_f64()
    );
    best
}

/// Which poses the false closure should join: every pair `from < to` at
/// least five apart, scored on the robustness rows alone (the sum of each
/// row's excess over 3 %), the best twenty printed.
fn closure_scan(config: &ApartmentConfig) {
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
