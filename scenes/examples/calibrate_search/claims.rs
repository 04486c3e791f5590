//! w15.1's own claims, as the Chromium tests assert them.

use springs_scenes::apartment::{initial_estimate, ApartmentConfig, Start, DEFAULT_SEED};
use springs_scenes::outliers::{with_false_closure, FalseClosure, KernelScope, DEFAULT_LIE};
use springs_scenes::robustness::{rmse, SolveFrom};
use springs_solver::optimizer::{graduated_non_convexity, GncConfig};
use springs_solver::Kernel;

/// w15.1's claims that fail (each counts 1): what the Chromium tests
/// assert at the chapter's lie, every factor guarded, the bad start
/// relocalized through the lie — Huber's two starts within 1 %; GM within
/// 10 % of its clean map from dead reckoning and at least twice it from
/// the bad start; GNC-GM and DCS within 10 % of their own clean maps from
/// both starts (GNC-GM at every outlying lie of exercise 5's table).
///
/// `closure` is the false closure w15.1 injects (its lie is dialled).
pub fn w15_1_failures(config: &ApartmentConfig, closure: &FalseClosure) -> f64 {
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
    let lie = Some(&FalseClosure {
        error: DEFAULT_LIE,
        ..closure.clone()
    });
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
    // GNC escapes at every lie of exercise 5's table that is an outlier
    // (from 1 m, 20σ), not only the chapter's: a reader sweeps the slider.
    for error in GNC_LIES {
        let closure = FalseClosure {
            error,
            ..closure.clone()
        };
        let (a, b) = with_false_closure(&scene, &closure, gm, KernelScope::All)
            .ok()
            .map_or((f64::NAN, f64::NAN), |(s, _)| {
                let bad = initial_estimate(&s, Start::Relocalized).ok();
                (
                    gnc(&s, s.initial.clone()),
                    bad.map_or(f64::NAN, |bad| gnc(&s, bad)),
                )
            });
        fails += holds(near(a, gnc_clean)) + holds(near(b, gnc_clean));
    }
    fails
}

/// The lies (metres) of exercise 5's table at which GNC-GM must land
/// within 10 % of its clean map from both starts: every one that is an
/// outlier (the 0.2 m lie, 4σ, is not, and pulls as an inlier does).
const GNC_LIES: [f64; 4] = [1.0, DEFAULT_LIE, 3.0, 5.0];
