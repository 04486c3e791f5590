//! Property tests on random graphs from our own seeded generator
//! ([`springs_scenes::rng::Rng`], xoshiro256**): across hundreds of graphs —
//! poses, landmarks, every measurement kind, robust kernels, information
//! from isotropic to anisotropic, starts from near to wildly wrong —
//!
//! 1. Levenberg–Marquardt never accepts a step that raises the cost, and
//!    the cost it reports is the cost of the estimate it holds;
//! 2. no NaN or infinity leaves the solver: every `Ok` estimate is finite,
//!    every failure is a typed error;
//! 3. a graph with no prior (a free gauge) is refused with
//!    `SolverError::MissingPrior` naming a variable, by both optimizers.

use nalgebra::{Matrix3, Vector2, Vector3};
use springs_scenes::rng::Rng;
use springs_solver::factors::{Bearing, Between, PointObservation, PosePrior, RangeBearing};
use springs_solver::optimizer::TrialMethod;
use springs_solver::optimizer::{
    gauss_newton, levenberg_marquardt, GnConfig, LevenbergMarquardt, LmConfig, Workspace,
};
use springs_solver::{
    Factor, FactorGraph, Kernel, LieGroup, Noise, Ordering, Se2, SolverError, Values,
};

const GRAPHS: u64 = 300;

struct Random {
    graph: FactorGraph,
    initial: Values,
}

fn noise3(rng: &mut Rng) -> Noise<3> {
    // Information over up to eight decades, sometimes correlated.
    let d = Vector3::from_fn(|_, _| libm::pow(10.0, rng.uniform_in(-2.0, 6.0)));
    let mut m = Matrix3::from_diagonal(&d);
    if rng.uniform() < 0.3 {
        let c = rng.uniform_in(-0.9, 0.9) * (d.x * d.y).sqrt();
        m[(0, 1)] = c;
        m[(1, 0)] = c;
    }
    Noise::from_information(m).expect("a positive-definite information")
}

fn noise2(rng: &mut Rng) -> Noise<2> {
    Noise::from_sigmas([rng.uniform_in(0.01, 1.0), rng.uniform_in(0.005, 0.5)])
        .expect("positive sigmas")
}

fn kernel(rng: &mut Rng) -> Kernel {
    let names = ["l2", "l2", "huber", "cauchy", "gm", "dcs", "tls"];
    let name = names[(rng.next_u64() % names.len() as u64) as usize];
    Kernel::from_name(name, rng.uniform_in(0.5, 3.0)).expect("a valid kernel")
}

/// A random 2-D SLAM problem; `prior` decides whether pose 0 is anchored.
fn random_graph(seed: u64, prior: bool) -> Random {
    let mut rng = Rng::new(seed);
    let n = 3 + (rng.next_u64() % 25) as usize;
    let m = (rng.next_u64() % 6) as usize;
    let mut truth = Values::new();
    let mut x = Se2::new(0.0, 0.0, 0.0);
    for _ in 0..n {
        truth.poses.push(x);
        x = x.compose(&Se2::new(
            rng.uniform_in(0.5, 1.5),
            rng.normal(0.2),
            rng.uniform_in(-1.0, 1.0),
        ));
    }
    for _ in 0..m {
        truth.landmarks.push(Vector2::new(
            rng.uniform_in(-8.0, 8.0),
            rng.uniform_in(-8.0, 8.0),
        ));
    }
    let noisy = |rng: &mut Rng, v: f64, s: f64| v + rng.normal(s);
    let mut graph = FactorGraph::new();
    let mut add = |rng: &mut Rng, f: Factor| {
        let k = if rng.uniform() < 0.25 {
            kernel(rng)
        } else {
            Kernel::L2
        };
        graph.add(f.with_kernel(k));
    };
    if prior {
        let p = truth.poses[0].to_vector();
        let f = PosePrior::new(0, [p.x, p.y, p.z], noise3(&mut rng)).expect("a prior");
        add(&mut rng, f.into());
    }
    let between = |rng: &mut Rng, i: usize, j: usize| {
        let d = truth.poses[i].inverse().compose(&truth.poses[j]);
        let z = [
            noisy(rng, d.x(), 0.05),
            noisy(rng, d.y(), 0.05),
            noisy(rng, d.theta(), 0.02),
        ];
        Between::new(i, j, z, noise3(rng)).expect("a between factor")
    };
    for i in 1..n {
        let f = between(&mut rng, i - 1, i);
        add(&mut rng, f.into());
    }
    for _ in 0..rng.next_u64() % 5 {
        let i = (rng.next_u64() % n as u64) as usize;
        let j = (rng.next_u64() % n as u64) as usize;
        if i != j {
            let f = between(&mut rng, i, j);
            add(&mut rng, f.into());
        }
    }
    for l in 0..m {
        // Two or more sightings of each landmark, from different poses.
        for _ in 0..2 + rng.next_u64() % 3 {
            let i = (rng.next_u64() % n as u64) as usize;
            let d = truth.poses[i].inverse_transform_point(&truth.landmarks[l]);
            let f: Factor = match rng.next_u64() % 3 {
                0 => RangeBearing::new(
                    i,
                    l,
                    noisy(&mut rng, d.norm(), 0.05),
                    noisy(&mut rng, libm::atan2(d.y, d.x), 0.01),
                    noise2(&mut rng),
                )
                .expect("a range-bearing factor")
                .into(),
                1 => PointObservation::new(
                    i,
                    l,
                    [noisy(&mut rng, d.x, 0.05), noisy(&mut rng, d.y, 0.05)],
                    noise2(&mut rng),
                )
                .expect("a point factor")
                .into(),
                _ => Bearing::new(
                    i,
                    l,
                    noisy(&mut rng, libm::atan2(d.y, d.x), 0.01),
                    Noise::isotropic(0.02).expect("a sigma"),
                )
                .expect("a bearing factor")
                .into(),
            };
            add(&mut rng, f);
        }
    }
    // Starts from close to hopeless: up to 10 m and π off.
    let spread = [0.05, 0.5, 3.0, 10.0][(rng.next_u64() % 4) as usize];
    let mut initial = truth.clone();
    for p in &mut initial.poses {
        *p = p.retract(&Vector3::new(
            rng.normal(spread),
            rng.normal(spread),
            rng.normal(spread.min(std::f64::consts::PI)),
        ));
    }
    for l in &mut initial.landmarks {
        *l += Vector2::new(rng.normal(spread), rng.normal(spread));
    }
    Random { graph, initial }
}

fn ordering(seed: u64) -> Ordering {
    [
        Ordering::Amd,
        Ordering::MinimumDegree,
        Ordering::Chronological,
        Ordering::LandmarksFirst,
    ][(seed % 4) as usize]
        .clone()
}

/// An error the solver may legitimately give a random graph (bearings can
/// leave a landmark undetermined); anything else is a bug here.
fn expected_refusal(e: &SolverError) -> bool {
    matches!(
        e,
        SolverError::Singular { .. } | SolverError::NonFinite { .. }
    )
}

#[test]
fn lm_never_accepts_a_step_that_raises_the_cost() {
    let (mut solved, mut accepted) = (0, 0);
    for seed in 0..GRAPHS {
        let r = random_graph(seed, true);
        let config = LmConfig {
            ordering: ordering(seed),
            schur: seed % 5 == 0,
            ..LmConfig::default()
        };
        let mut ws = match Workspace::new(&r.graph, &r.initial, &config.ordering) {
            Ok(ws) => ws,
            Err(e) => panic!("seed {seed}: {e}"),
        };
        ws.set_schur(config.schur);
        let mut lm = LevenbergMarquardt::new(&r.graph, &mut ws, r.initial.clone(), config)
            .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        loop {
            let before = lm.cost();
            match lm.step(&r.graph, &mut ws) {
                Ok(Some(t)) => {
                    assert_eq!(t.cost_before, before, "seed {seed}");
                    if t.accepted {
                        accepted += 1;
                        assert!(t.cost < before, "seed {seed}: {before} → {}", t.cost);
                        assert_eq!(lm.cost(), t.cost, "seed {seed}");
                    } else {
                        assert_eq!(lm.cost(), before, "seed {seed}: a rejected step moved");
                    }
                    assert_eq!(r.graph.cost(lm.values()), lm.cost(), "seed {seed}");
                    assert!(lm.values().all_finite(), "seed {seed}");
                }
                Ok(None) => {
                    solved += 1;
                    break;
                }
                Err(e) => {
                    assert!(expected_refusal(&e), "seed {seed}: {e:?}");
                    break;
                }
            }
        }
    }
    println!("{solved} of {GRAPHS} graphs solved, {accepted} accepted steps checked");
    assert!(
        solved >= GRAPHS * 8 / 10,
        "only {solved} of {GRAPHS} solved"
    );
}

#[test]
fn no_nan_ever_leaves_the_solver() {
    let mut outcomes = [0usize; 2];
    for seed in 0..GRAPHS {
        let mut r = random_graph(seed + 10_000, true);
        if seed % 3 == 0 {
            // Make the start absurd: 1e6 m out, headings anywhere.
            for p in &mut r.initial.poses {
                *p = Se2::new(p.x() * 1e6, -p.y() * 1e6, p.theta() + 3.0);
            }
        }
        let lm = levenberg_marquardt(&r.graph, r.initial.clone(), &LmConfig::default());
        let gn = gauss_newton(&r.graph, r.initial.clone(), &GnConfig::default());
        for (name, result) in [("LM", lm), ("GN", gn)] {
            match result {
                Ok(s) => {
                    outcomes[0] += 1;
                    assert!(s.values.all_finite(), "seed {seed} {name}");
                    let j = s.report.final_cost();
                    assert!(j.is_finite(), "seed {seed} {name}: J = {j}");
                    assert!(s
                        .report
                        .trials
                        .iter()
                        .all(|t| t.cost.is_finite() || (!t.accepted && t.cost == f64::INFINITY)));
                }
                Err(e) => {
                    outcomes[1] += 1;
                    assert!(expected_refusal(&e), "seed {seed} {name}: {e:?}");
                    assert!(!e.to_string().is_empty());
                }
            }
        }
    }
    println!("ok {} / refused {}", outcomes[0], outcomes[1]);
    assert!(outcomes[0] > outcomes[1]);
}

#[test]
fn a_graph_without_a_prior_is_refused_with_the_missing_prior_error() {
    for seed in 0..GRAPHS / 3 {
        let r = random_graph(seed + 20_000, false);
        let lm = levenberg_marquardt(&r.graph, r.initial.clone(), &LmConfig::default());
        let gn = gauss_newton(&r.graph, r.initial.clone(), &GnConfig::default());
        for (name, result) in [("LM", lm), ("GN", gn)] {
            match result {
                Err(SolverError::MissingPrior { key }) => {
                    assert!(r.initial.contains(key), "seed {seed} {name}: {key}");
                }
                other => panic!("seed {seed} {name}: expected MissingPrior, got {other:?}"),
            }
        }
    }
}
