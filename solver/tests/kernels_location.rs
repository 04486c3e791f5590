//! w15.4's 1-D location problem: convex kernels have one minimum, a
//! redescending one grows a second on the outlier, IRLS stays in the basin
//! it starts in, and GNC lands among the inliers from a bad start.

use springs_solver::kernels::{
    GncFamily, IrlsConfig, Kernel, Location, LocationError, Scale, DEMO_INLIERS,
};

fn kernels() -> [Kernel; 4] {
    [
        Kernel::L2,
        Kernel::huber(1.0).unwrap(),
        Kernel::cauchy(1.0).unwrap(),
        Kernel::geman_mcclure(1.0).unwrap(),
    ]
}

fn last(path: &[f64]) -> f64 {
    path.last().copied().unwrap_or(f64::NAN)
}

#[test]
fn convex_kernels_have_one_minimum_and_gm_grows_a_second() {
    let p = Location::demo(12.0).unwrap();
    let [l2, huber, cauchy, gm] = kernels();
    for k in [l2, huber] {
        let m = p.local_minima(&k, -5.0, 20.0, 2001);
        assert_eq!(m.len(), 1, "{k:?}: {m:?}");
    }
    assert!((p.local_minima(&l2, -5.0, 20.0, 2001)[0] - 2.0).abs() < 1e-9);
    let m = p.local_minima(&gm, -5.0, 20.0, 2001);
    assert_eq!(m.len(), 2, "{m:?}");
    // GM(1) weighs the inliers unevenly, so its inlier minimum is not quite
    // their mean.
    assert!(m[0].abs() < 0.5 && (m[1] - 12.0).abs() < 0.1, "{m:?}");
    // The inlier basin is the deeper one.
    assert!(p.cost(&gm, m[0]) < p.cost(&gm, m[1]));
    // Cauchy at 12σ also grows a second minimum, but a shallower one.
    let m = p.local_minima(&cauchy, -5.0, 20.0, 2001);
    assert_eq!(m.len(), 2, "{m:?}");
    // An outlier close in is not separated: one minimum for GM too.
    let near = Location::demo(2.5).unwrap();
    assert_eq!(near.local_minima(&gm, -5.0, 10.0, 2001).len(), 1);
}

#[test]
fn irls_descends_into_the_basin_it_starts_in() {
    let p = Location::demo(12.0).unwrap();
    let cfg = IrlsConfig::default();
    for k in kernels() {
        for start in [-3.0, 0.5, 9.0, 15.0] {
            let path = p.irls(&k, start, &cfg);
            assert_eq!(path[0], start);
            // Majorize–minimize: the cost never goes up.
            for w in path.windows(2) {
                assert!(
                    p.cost(&k, w[1]) <= p.cost(&k, w[0]) + 1e-12,
                    "{k:?} from {start}"
                );
            }
            // And it ends where the slope vanishes.
            assert!(p.slope(&k, last(&path)).abs() < 1e-6, "{k:?} from {start}");
        }
    }
    let [l2, huber, _, gm] = kernels();
    assert!((last(&p.irls(&l2, 9.0, &cfg)) - 2.0).abs() < 1e-12);
    let h = last(&p.irls(&huber, 9.0, &cfg));
    assert!(
        (h - last(&p.irls(&huber, -3.0, &cfg))).abs() < 1e-8,
        "convex: start-free"
    );
    assert!((last(&p.irls(&gm, 0.5, &cfg))).abs() < 0.5);
    assert!(
        (last(&p.irls(&gm, 9.0, &cfg)) - 12.0).abs() < 0.1,
        "stuck on the outlier"
    );
}

#[test]
fn gnc_reaches_the_inlier_basin_from_the_bad_start() {
    let cfg = IrlsConfig::default();
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let c = Scale::new(1.0).unwrap();
    for outlier in [6.0, 12.0, 25.0, 40.0] {
        let p = Location::demo(outlier).unwrap();
        let bad = outlier - 1.0;
        assert!(
            (last(&p.irls(&gm, bad, &cfg)) - outlier).abs() < 0.5,
            "plain GM from {bad} stays with the outlier at {outlier}"
        );
        let frames = p.gnc(GncFamily::GemanMcClure, c, bad, &cfg);
        let end = frames.last().unwrap();
        let inlier_basin = last(&p.irls(&gm, 0.0, &cfg));
        assert!(inlier_basin.abs() < 0.5);
        assert!(
            (end.estimate - inlier_basin).abs() < 1e-6,
            "GNC from {bad}: {} vs {inlier_basin}",
            end.estimate
        );
        // Frames: the start, the least-squares mean, then μ₀ … 1.
        assert_eq!((frames[0].estimate, frames[0].mu), (bad, None));
        assert_eq!(frames[1].estimate, p.mean());
        let mus: Vec<f64> = frames.iter().filter_map(|f| f.mu).collect();
        assert!(mus.windows(2).all(|w| w[1] < w[0]));
        assert_eq!(mus.last(), Some(&1.0));
        assert_eq!(
            end.kernel,
            GncFamily::GemanMcClure.surrogate(c, 1.0).unwrap()
        );
        // The outlier ends switched off, the inliers on.
        let w = &end.weights;
        assert!(w[w.len() - 1] < 0.01 && w[..w.len() - 1].iter().all(|&x| x > 0.05));
        // Each frame's path starts where the last one ended.
        for pair in frames.windows(2).skip(1) {
            assert_eq!(pair[1].path[0], pair[0].estimate);
        }
    }
}

#[test]
fn gnc_tls_ends_with_binary_weights() {
    let p = Location::demo(12.0).unwrap();
    let c = Scale::new(2.0).unwrap();
    let frames = p.gnc(
        GncFamily::TruncatedLeastSquares,
        c,
        11.0,
        &IrlsConfig::default(),
    );
    let end = frames.last().unwrap();
    assert!(
        end.weights.iter().all(|w| *w == 0.0 || *w == 1.0),
        "{:?}",
        end.weights
    );
    assert_eq!(end.weights.last(), Some(&0.0));
    assert!(
        (end.estimate - 0.0).abs() < 1e-9,
        "the inliers' mean: {}",
        end.estimate
    );
    let mus: Vec<f64> = frames.iter().filter_map(|f| f.mu).collect();
    assert!(mus.windows(2).all(|w| w[1] > w[0]));
    // Nothing to anneal when every residual is inside c/√2 at the mean.
    let tight = Location::new(&[0.0, 0.1], 0.2).unwrap();
    assert_eq!(
        tight
            .gnc(
                GncFamily::TruncatedLeastSquares,
                c,
                5.0,
                &IrlsConfig::default()
            )
            .len(),
        2
    );
}

#[test]
fn bad_problems_are_refused_and_bad_starts_survive() {
    assert_eq!(
        Location::new(&[], 1.0),
        Err(LocationError::Count { points: 1 })
    );
    assert_eq!(
        Location::new(&[0.0; 64], 1.0),
        Err(LocationError::Count { points: 65 })
    );
    assert!(matches!(
        Location::demo(f64::NAN),
        Err(LocationError::BadValue { index: 5, .. })
    ));
    assert!(Location::new(&[1e7], 0.0).is_err());
    assert!(!LocationError::Count { points: 0 }.to_string().is_empty());
    let p = Location::demo(12.0).unwrap();
    assert_eq!(p.inliers(), DEMO_INLIERS);
    assert_eq!(p.outlier(), 12.0);
    let gm = Kernel::geman_mcclure(1.0).unwrap();
    let path = p.irls(&gm, f64::NAN, &IrlsConfig::default());
    assert_eq!(path[0], p.mean());
    // TLS with every residual outside its threshold has no step to take.
    let tls = Kernel::truncated_least_squares(0.5).unwrap();
    assert_eq!(p.irls_step(&tls, 100.0), None);
    assert_eq!(p.irls(&tls, 100.0, &IrlsConfig::default()), vec![100.0]);
    assert!(p.local_minima(&gm, 3.0, f64::NAN, 10).is_empty());
    let c = Scale::new(1.0).unwrap();
    assert!(!p
        .gnc(
            GncFamily::GemanMcClure,
            c,
            f64::INFINITY,
            &IrlsConfig::default()
        )
        .is_empty());
}
