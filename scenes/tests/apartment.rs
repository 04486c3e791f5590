//! The Apartment loop: structure, determinism, the initial estimate, the
//! bad start, and configurations that must be refused.

use std::collections::HashSet;

use springs_scenes::apartment::{
    apartment, apartment_bad_start, initial_estimate, simulate, ApartmentConfig, ApartmentError,
    LayoutError, RouteError, SimulationError, Start, StartError, BAD_START_TURN_BIAS, DEFAULT_SEED,
};
use springs_scenes::chapter::smooth;
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::noise::NoiseError;
use springs_solver::{FactorModel, Key, LieGroup};

fn pairs(scene: &Scene) -> Vec<(usize, usize)> {
    scene
        .graph()
        .factors()
        .iter()
        .filter_map(|f| match &f.model {
            FactorModel::RangeBearing(z) => Some(z.ends()),
            _ => None,
        })
        .collect()
}

#[test]
fn the_chapter_counts_hold_for_every_seed() {
    for seed in [0, 1, 7, DEFAULT_SEED, 1234, u64::MAX] {
        let s = apartment(seed);
        assert_eq!(s.graph().len(), 232, "seed {seed}");
        assert_eq!(s.factors().len(), 232);
        assert_eq!(s.initial.poses.len(), 55);
        assert_eq!(s.initial.landmarks.len(), 12);
        assert_eq!(s.num_unknowns(), 189);
        assert_eq!(s.count(FactorKind::Prior), 1);
        assert_eq!(s.count(FactorKind::Odometry), 54);
        assert_eq!(s.count(FactorKind::LoopClosure), 1);
        assert_eq!(s.count(FactorKind::Sighting), 176);
        let p = pairs(&s);
        let distinct: HashSet<_> = p.iter().collect();
        assert_eq!(
            distinct.len(),
            176,
            "every sighting is a distinct pose–landmark pair"
        );
        // Every landmark is seen, and numbered in order of first sighting.
        let mut first = vec![usize::MAX; 12];
        for &(t, j) in &p {
            first[j] = first[j].min(t);
        }
        assert!(first.windows(2).all(|w| w[0] <= w[1]), "{first:?}");
    }
}

#[test]
fn the_structure_does_not_depend_on_the_seed() {
    let a = apartment(1);
    let b = apartment(2);
    assert_eq!(
        a.graph().structure(&a.initial).unwrap(),
        b.graph().structure(&b.initial).unwrap()
    );
    assert_eq!(a.truth, b.truth);
    assert_ne!(a.graph(), b.graph(), "the noise differs");
}

#[test]
fn same_seed_same_scene() {
    assert_eq!(apartment(DEFAULT_SEED), apartment(DEFAULT_SEED));
}

#[test]
fn the_ledger_names_every_factor() {
    let s = apartment(DEFAULT_SEED);
    let info = s.factors();
    assert_eq!(info[0].label, "prior x0");
    assert_eq!(info[1].label, "odometry x0–x1");
    assert_eq!(info[13].label, "odometry x12–x13");
    assert_eq!(info[55].kind, FactorKind::LoopClosure);
    assert_eq!(info[55].label, "loop closure x54–x0");
    for (info, f) in info.iter().zip(s.graph().factors()) {
        assert_eq!(info.keys, f.keys());
    }
    let sighting = &info[56];
    assert_eq!(sighting.kind, FactorKind::Sighting);
    assert!(sighting.label.starts_with("sighting x0–m"));
    assert!(matches!(sighting.keys[1], Key::Landmark(_)));
}

#[test]
fn he_comes_home() {
    let s = apartment(DEFAULT_SEED);
    let truth = s.truth.as_ref().unwrap();
    let (first, last) = (truth.poses[0], truth.poses[54]);
    // Home: the same spot along the corridor, the other lane, facing west.
    assert!((first.x() - last.x()).abs() < 1e-9);
    assert!((first.translation() - last.translation()).norm() < 1.5);
    assert!((last.theta().abs() - std::f64::consts::PI).abs() < 1e-9);
    // Room C is visited.
    let config = ApartmentConfig::default();
    let in_room = truth
        .poses
        .iter()
        .filter(|x| config.in_room_c(&x.translation()))
        .count();
    assert!(in_room > 15, "{in_room} poses in room C");
}

#[test]
fn the_initial_estimate_is_dead_reckoning() {
    let s = apartment(DEFAULT_SEED);
    let dr = s.dead_reckoning.as_ref().unwrap();
    assert_eq!(&s.initial, dr);
    assert_eq!(initial_estimate(&s, Start::DeadReckoning).unwrap(), *dr);
    // Odometry factors are satisfied exactly along the chain.
    for k in s.indices_of(FactorKind::Odometry) {
        assert!(s.graph().factors()[k].error(dr) < 1e-9, "factor {k}");
    }
    // Each landmark's first sighting is satisfied exactly.
    let mut seen = [false; 12];
    for (k, (_, j)) in pairs(&s).into_iter().enumerate() {
        if !seen[j] {
            seen[j] = true;
            assert!(s.graph().factors()[56 + k].error(dr) < 1e-9);
        }
    }
    // The prior starts dead reckoning at the truth.
    let truth = s.truth.as_ref().unwrap();
    assert!(dr.poses[0].local(&truth.poses[0]).norm() < 1e-12);
}

#[test]
fn the_drift_is_in_the_turns() {
    // Without noise, dead reckoning drifts from the 3.5 % turn bias alone;
    // without the bias and the noise, it is the truth.
    let mut config = ApartmentConfig::default();
    config.noise.actual.odometry = [1e-300; 3];
    let biased = config.build(DEFAULT_SEED).unwrap();
    let drift = biased.final_drift(&biased.initial).unwrap();
    assert!(drift > 1.0, "{drift}");
    config.noise.turn_bias = 0.0;
    let exact = config.build(DEFAULT_SEED).unwrap();
    assert!(exact.final_drift(&exact.initial).unwrap() < 1e-9);
}

#[test]
fn the_bad_start_is_worse_than_dead_reckoning() {
    let s = apartment(DEFAULT_SEED);
    let bad = apartment_bad_start(DEFAULT_SEED);
    let dr = s.trajectory_rmse(&s.initial).unwrap();
    let worse = s.trajectory_rmse(&bad).unwrap();
    assert!(
        worse > 2.0 * dr,
        "bad start RMSE {worse} vs dead reckoning {dr}"
    );
    // Same measurements: the straight steps agree, the turns do not.
    assert_eq!(bad.poses[0], s.initial.poses[0]);
    assert_eq!(
        initial_estimate(
            &s,
            Start::BadOdometry {
                extra_turn_bias: BAD_START_TURN_BIAS
            }
        )
        .unwrap(),
        bad
    );
    // The clean graph is convex enough to recover from it anyway.
    let from_bad = smooth(&s, &bad).unwrap();
    let from_dr = smooth(&s, &s.initial).unwrap();
    let (a, b) = (
        s.trajectory_rmse(&from_bad.values).unwrap(),
        s.trajectory_rmse(&from_dr.values).unwrap(),
    );
    assert!((a - b).abs() < 1e-3, "{a} vs {b}");
}

#[test]
fn bad_configurations_are_refused() {
    let mut c = ApartmentConfig::default();
    c.route.poses = 1;
    assert_eq!(
        c.build(0),
        Err(ApartmentError::Simulation(SimulationError::TooFewPoses {
            poses: 1
        }))
    );

    // Room C flush with the corridor's end would merge two corners.
    let mut c = ApartmentConfig::default();
    c.layout.room_east = c.layout.corridor_length;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Simulation(SimulationError::Layout(
            LayoutError::Overlap { .. }
        )))
    ));
    let mut c = ApartmentConfig::default();
    c.layout.corridor_width = f64::NAN;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Simulation(SimulationError::Layout(
            LayoutError::NotPositive { .. }
        )))
    ));

    let mut c = ApartmentConfig::default();
    c.noise.assumed.range = 0.0;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Noise(NoiseError::BadSigma { .. }))
    ));

    let mut c = ApartmentConfig::default();
    c.route.corner_radius = 50.0;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Simulation(SimulationError::Route(
            RouteError::FilletTooLarge { .. }
        )))
    ));

    let mut c = ApartmentConfig::default();
    c.route.lane = 2.0;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Simulation(
            SimulationError::OffTheFloor { .. }
        ))
    ));
    let mut c = ApartmentConfig::default();
    c.route.corner_radius = f64::NAN;
    assert!(matches!(
        c.build(0),
        Err(ApartmentError::Simulation(SimulationError::Route(
            RouteError::NotFinite
        )))
    ));

    // A sensor that sees nothing leaves landmarks without a sighting: the
    // scene simply has none.
    let mut c = ApartmentConfig::default();
    c.sensor.max_range = 0.0;
    let s = c.build(0).unwrap();
    assert_eq!(s.initial.landmarks.len(), 0);
    assert_eq!(s.count(FactorKind::Sighting), 0);

    let s = apartment(0);
    let nan = Start::BadOdometry {
        extra_turn_bias: f64::NAN,
    };
    assert!(matches!(
        initial_estimate(&s, nan),
        Err(StartError::BadBias { value }) if value.is_nan()
    ));
    let e = ApartmentError::Simulation(SimulationError::TooFewPoses { poses: 0 });
    assert!(e.to_string().contains("2 poses"));
}

#[test]
fn the_simulation_is_plain_data() {
    let sim = simulate(&ApartmentConfig::default(), DEFAULT_SEED).unwrap();
    assert_eq!(sim.poses.len(), 55);
    assert_eq!(sim.odometry.len(), 54);
    assert_eq!(sim.sightings.len(), 176);
    // Every range is inside what the sensor can see (plus a few σ of noise).
    let c = ApartmentConfig::default();
    let reach = c.sensor.max_range + 4.0 * c.noise.actual.range;
    assert!(sim
        .sightings
        .iter()
        .all(|z| z.range > 0.0 && z.range < reach));
}
