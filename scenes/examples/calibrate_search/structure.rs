//! Stage 1: the graph's structure (which pose sees which reflector), scored
//! without a solve.

use std::time::Instant;

use springs_scenes::apartment::{ApartmentConfig, FloorPlan, DEFAULT_SEED};
use springs_scenes::chapter::{Tolerance, FLOPS_PRINTED, ORDERING_TABLE, TABLE_ORDERINGS};
use springs_scenes::ordering_identities::LoopIncidence;
use springs_scenes::rng::Rng;
use springs_scenes::scene::{pose_shifts, FactorKind, Scene};
use springs_solver::symbolic::column_counts;

use crate::params::{params, propose, Kind, Param};
use crate::save;

/// How far `ours` is outside `[lo, hi]`, relative to the target.
pub fn outside(ours: f64, lo: f64, hi: f64, target: f64) -> f64 {
    (lo - ours).max(ours - hi).max(0.0) / target
}

/// One structural number: ours, the interval it must land in, and the
/// scale of its miss (the miss is how far outside, over `scale`).
pub struct Target {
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
pub fn structure_targets(config: &ApartmentConfig) -> Option<Vec<Target>> {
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
    // A pose that sees no reflector is dead reckoning's alone: the
    // smoother cannot move it by the evidence, and room C's poses would
    // not move "about 0.4 m" (CALIBRATE_BLIND=1 asks for none; 0.2 each).
    if std::env::var_os("CALIBRATE_BLIND").is_some() {
        let blind = sightings_by_pose(&scene)
            .iter()
            .filter(|&&n| n == 0)
            .count() as f64;
        out.push(exact("blind poses", blind, 0.0, 0.05));
    }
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
        // Each as the table's own tolerance says (an exact one misses by
        // the unit given; a tolerance, relatively).
        let target = |what: &str, ours: f64, t: f64, tolerance: Option<Tolerance>, unit: f64| {
            let name = format!("{name} {what}");
            match tolerance {
                Some(tol) => {
                    let (lo, hi) = tol.interval(t);
                    Target {
                        name,
                        ours,
                        lo,
                        hi,
                        scale: t,
                    }
                }
                None => exact(&name, ours, t, unit),
            }
        };
        out.push(target("nnz(L)", nnz, nnz_t, row.nnz_tolerance, 9.0));
        out.push(target("fill", fill, fill_t, row.fill_tolerance, 1.0));
        // Printed to the thousand: ours must round to the chapter's. Not
        // minimum degree's "34 k", which cannot beside its 2 563 (flops =
        // Σ c² ≥ nnz(L)² / 189 = 34 757 for any order, Cauchy–Schwarz),
        // and with it the ratio (≤ 743 499 / 34 757 = 21.4, not "22×"):
        // `springs chapter` notes both, and they are not searched.
        if k > 0 {
            let (lo, hi) = FLOPS_PRINTED.interval(flops_t);
            out.push(Target {
                name: format!("{name} flops"),
                ours: c.counts.flops as f64,
                lo,
                hi,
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
pub const APART: f64 = 0.6;

/// How far the reflectors crowd closer than [`APART`], summed over pairs.
pub fn crowding(config: &ApartmentConfig) -> f64 {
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
pub fn structure_loss(config: &ApartmentConfig) -> f64 {
    structure_targets(config).map_or(f64::INFINITY, |t| {
        t.iter().map(Target::miss).sum::<f64>() + crowding(config)
    })
}

/// How far the graph's own integers (not dead reckoning's metres, which
/// the noise stage scores among `springs chapter`'s rows) miss their
/// targets, plus crowding: stage 2 keeps this from growing.
pub fn graph_loss(c: &ApartmentConfig) -> f64 {
    structure_targets(c).map_or(f64::INFINITY, |t| {
        t.iter()
            .filter(|t| !t.name.starts_with("dead reckoning"))
            .map(Target::miss)
            .sum::<f64>()
            + crowding(c)
    })
}

/// The structural numbers of `c`, as stage 1 sees them.
pub fn print_structure(c: &ApartmentConfig) {
    for t in structure_targets(c).unwrap_or_default() {
        let mark = if t.miss() > 0.0 { "✗" } else { "✓" };
        // To 0.1 mm of a metre: a printed interval's end, 1e-9 short of
        // the next rounding, prints as that rounding.
        let short = |x: f64| (x * 1e4).round() / 1e4;
        println!(
            "  {:<24} {:>10.2}   [{}, {}] {mark}",
            t.name,
            t.ours,
            short(t.lo),
            short(t.hi)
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

/// Stage 1: simulated annealing on the structure alone, from `start`.
pub fn structure_stage(start: ApartmentConfig, budget: usize, rng: &mut Rng) -> ApartmentConfig {
    let all = params();
    // CALIBRATE_SENSOR=1 keeps the floor plan's walls and the route (and
    // with them dead reckoning's drift) and moves the reflectors and the
    // sensor only.
    let sensor_only = std::env::var_os("CALIBRATE_SENSOR").is_some();
    let sensor_param = |p: &&Param| {
        matches!(
            p.kind,
            Kind::Place | Kind::Side | Kind::Aperture | Kind::Reach
        ) || ["max_range", "half_fov"].contains(&p.name.as_str())
    };
    let geometry: Vec<&Param> = all
        .iter()
        .filter(|p| p.kind != Kind::Noise && (!sensor_only || sensor_param(p)))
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

/// Pose by pose: where it truly is, whether it is in room C, how many
/// reflectors it sees, and how far dead reckoning and the smoothed map are
/// from the truth and from each other (what "room C poses move" averages).
pub fn print_poses(c: &ApartmentConfig) {
    let Ok(scene) = c.build(DEFAULT_SEED) else {
        println!("  the configuration does not build");
        return;
    };
    let Ok(smoothed) = springs_scenes::chapter::smooth(&scene, &scene.initial) else {
        println!("  the smoother fails");
        return;
    };
    let (dr, y) = (&scene.initial, &smoothed.values);
    let Some(truth) = scene.truth.as_ref() else {
        return;
    };
    let (Ok(moved), Ok(dr_off), Ok(off)) = (
        pose_shifts(dr, y),
        pose_shifts(dr, truth),
        pose_shifts(y, truth),
    ) else {
        return;
    };
    let sees = sightings_by_pose(&scene);
    println!("  pose  true (x, y)     room C  sees  dead reckoning off  smoothed off  moves");
    for (t, x) in truth.poses.iter().enumerate() {
        let p = x.translation();
        println!(
            "  x{t:<3} ({:6.2}, {:5.2})  {:^6}  {:>4}  {:>18.3}  {:>12.3}  {:>5.3}",
            p.x,
            p.y,
            if c.in_room_c(&p) { "C" } else { "" },
            sees[t],
            dr_off[t],
            off[t],
            moved[t]
        );
    }
}

/// How many reflectors each pose of `scene` sights.
fn sightings_by_pose(scene: &Scene) -> Vec<usize> {
    let mut sees = vec![0; scene.initial.poses.len()];
    for k in scene.indices_of(FactorKind::Sighting) {
        if let Some(t) = scene.info(k).and_then(|i| i.poses().next()) {
            sees[t] += 1;
        }
    }
    sees
}
