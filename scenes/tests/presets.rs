//! The presets: their fill on paper, their ledgers, and that every ordering
//! solves them to the same estimate.

mod presets_support;

use presets_support::{elimination, lm_config, same_solution_under_every_ordering, solve};
use springs_scenes::presets::{self, loop_observers, LOOP_LANDMARKS, LOOP_POSES};
use springs_scenes::scene::{FactorKind, Scene};
use springs_solver::optimizer::{LmConfig, Termination};
use springs_solver::ordering::Ordering;

fn counts(s: &Scene) -> [usize; 4] {
    [
        s.count(FactorKind::Prior),
        s.count(FactorKind::Odometry),
        s.count(FactorKind::LoopClosure),
        s.count(FactorKind::Sighting),
    ]
}

#[test]
fn hub_fill_matches_the_chapter() {
    let hub = presets::hub();
    assert_eq!(hub.initial.poses.len(), 8);
    assert_eq!(hub.initial.landmarks.len(), 1);
    assert_eq!(counts(&hub), [1, 7, 1, 8]);
    assert_eq!(hub.num_unknowns(), 26);

    let first = elimination(&hub, &Ordering::LandmarksFirst);
    assert_eq!((first.nnz_l, first.fill_edges), (351, 20));
    assert_eq!(first.nnz_l, 26 * 27 / 2, "landmark first leaves L dense");
    for ordering in [
        Ordering::PosesFirst,
        Ordering::Chronological,
        Ordering::MinimumDegree,
    ] {
        let e = elimination(&hub, &ordering);
        assert_eq!((e.nnz_l, e.fill_edges), (216, 5), "{}", ordering.name());
    }
    // The landmark really is last under minimum degree: it has degree 8.
    let md = elimination(&hub, &Ordering::MinimumDegree);
    assert_eq!(md.position(8), 8);
}

#[test]
fn loop_graph_favours_landmarks_first() {
    let g = presets::loop_graph();
    assert_eq!(g.initial.poses.len(), LOOP_POSES);
    assert_eq!(g.initial.landmarks.len(), LOOP_LANDMARKS);
    let sightings = (0..LOOP_LANDMARKS).map(|j| loop_observers(j).len()).sum();
    assert_eq!(counts(&g), [1, LOOP_POSES - 1, 1, sightings]);
    for j in 0..LOOP_LANDMARKS {
        let seen = loop_observers(j);
        assert!((2..=3).contains(&seen.len()));
        for w in seen.windows(2) {
            assert_eq!((w[0] + 1) % LOOP_POSES, w[1], "consecutive observers");
        }
    }
    let landmarks_first = elimination(&g, &Ordering::LandmarksFirst);
    let chronological = elimination(&g, &Ordering::Chronological);
    let min_degree = elimination(&g, &Ordering::MinimumDegree);
    eprintln!(
        "loop graph nnz(L) / fill: landmarks-first {} / {}, chronological {} / {}, \
         min-degree {} / {}, nnz(Ω) {}",
        landmarks_first.nnz_l,
        landmarks_first.fill_edges,
        chronological.nnz_l,
        chronological.fill_edges,
        min_degree.nnz_l,
        min_degree.fill_edges,
        chronological.nnz_omega
    );
    assert!(landmarks_first.nnz_l < chronological.nnz_l);
    // Why: eliminating the poses in time drags every landmark along, so when
    // the first landmark goes, all the others are already its neighbours.
    let first_landmark = &chronological.steps()[LOOP_POSES];
    assert_eq!(first_landmark.clique.len(), LOOP_LANDMARKS - 1);
    // Landmarks-first creates at most one fill edge per landmark (x₂ⱼ–x₂ⱼ₊₂);
    // the rest is the pose loop's own.
    let from_landmarks = landmarks_first.steps()[..LOOP_LANDMARKS]
        .iter()
        .map(|step| step.fill.len())
        .sum::<usize>();
    assert_eq!(from_landmarks, LOOP_LANDMARKS / 2);
    assert!(min_degree.nnz_l <= landmarks_first.nnz_l);

    // …and on the hub the same rule of thumb fails.
    let hub = presets::hub();
    assert!(
        elimination(&hub, &Ordering::LandmarksFirst).nnz_l
            > elimination(&hub, &Ordering::Chronological).nnz_l
    );
}

#[test]
fn chain_has_no_fill_chronologically() {
    for n in [1, 2, 5, 40] {
        let c = presets::chain(n);
        assert_eq!(counts(&c), [1, n - 1, 0, 0]);
        let e = elimination(&c, &Ordering::Chronological);
        assert_eq!(e.fill_edges, 0);
        assert_eq!(e.nnz_l, e.nnz_omega);
        assert_eq!(e.nnz_l, 6 * n + 9 * (n - 1));
    }
    let empty = presets::chain(0);
    assert!(empty.graph().is_empty() && empty.initial.poses.is_empty());
}

#[test]
fn ledgers_label_every_factor() {
    for scene in [presets::hub(), presets::loop_graph(), presets::chain(6)] {
        assert_eq!(scene.factors().len(), scene.graph().len());
        for (info, f) in scene.factors().iter().zip(scene.graph().factors()) {
            assert_eq!(info.keys, f.keys());
            assert!(info.label.starts_with(info.kind.name()), "{}", info.label);
        }
    }
    let hub = presets::hub();
    let closure = hub.indices_of(FactorKind::LoopClosure);
    assert_eq!(hub.factors()[closure[0]].label, "loop closure x7–x0");
    assert_eq!(hub.factors()[0].label, "prior x0");
    assert!(hub.factors().iter().any(|f| f.label == "sighting x3–m0"));
}

#[test]
fn presets_are_deterministic_and_named() {
    assert_eq!(presets::hub(), presets::hub());
    assert_eq!(presets::loop_graph(), presets::loop_graph());
    for (name, title) in presets::NAMES {
        let scene = presets::by_name(name).unwrap();
        assert_eq!(scene.name, title);
        assert!(scene.truth.is_some() && scene.dead_reckoning.is_some());
    }
    assert!(presets::by_name("nope").is_none());
}

#[test]
fn every_preset_converges_and_every_ordering_agrees() {
    for scene in [presets::hub(), presets::loop_graph(), presets::chain(12)] {
        let s = solve(&scene, &LmConfig::default());
        assert!(
            matches!(
                s.report.termination,
                Termination::Converged | Termination::SmallStep | Termination::ZeroCost
            ),
            "{}: {:?}",
            scene.name,
            s.report.termination
        );
        assert!(s.report.final_cost() < s.report.initial_cost);
        // The initial values are noisy; the solution is near the truth.
        let truth = scene.truth.as_ref().unwrap();
        let before = scene.trajectory_rmse(&scene.initial).unwrap();
        let after = scene.trajectory_rmse(&s.values).unwrap();
        eprintln!(
            "{}: {} trials, J {:.10e} → {:.10e}, RMSE {before:.3} → {after:.3} m",
            scene.name,
            s.report.iterations(),
            s.report.initial_cost,
            s.report.final_cost()
        );
        assert_eq!(truth.poses.len(), s.values.poses.len());
        if scene.count(FactorKind::Odometry) + 1 == scene.graph().len() {
            // A chain: no redundancy, so the optimum is dead reckoning.
            let dead = scene.dead_reckoning.as_ref().unwrap();
            assert!(presets_support::max_difference(&s.values, dead) < 1e-6);
        } else {
            assert!(after < 0.5 * before, "{before} → {after}");
        }
        same_solution_under_every_ordering(&scene, 1e-9);
    }
}

#[test]
fn custom_ordering_reaches_the_factorization() {
    // The hub, landmark first, through LM: L is dense.
    let hub = presets::hub();
    let s = solve(&hub, &lm_config(&Ordering::LandmarksFirst));
    assert_eq!(s.report.nnz_l, 351);
}
