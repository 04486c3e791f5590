//! w15.3 state: the four orderings' costs, one timed factorization each,
//! the solutions' agreement, and exercise 7's exponents.

use springs_scenes::apartment::{apartment, DEFAULT_SEED};
use springs_solver::ordering::Ordering;
use springs_solver::symbolic::eliminate;
use springs_widgets::orderings::{
    count_elimination, render_orderings, OrderingsView, Problem, COMPARED,
};
use springs_widgets::sparsity::Preset;

fn nnz(s: &OrderingsView, name: &str) -> usize {
    s.row(name).unwrap().counts.nnz_l
}

#[test]
fn hub_loop_and_apartment_rank_as_the_chapter_says() {
    let hub = OrderingsView::new(Problem::Preset(Preset::Hub)).unwrap();
    let lf = hub.row("landmarks-first").unwrap().counts;
    let pf = hub.row("poses-first").unwrap().counts;
    assert_eq!((lf.nnz_l, lf.fill_edges), (351, 20));
    assert_eq!((pf.nnz_l, pf.fill_edges), (216, 5));

    let lp = OrderingsView::new(Problem::Preset(Preset::Loop)).unwrap();
    assert!(nnz(&lp, "landmarks-first") < nnz(&lp, "chronological"));

    let apt = OrderingsView::new(Problem::Preset(Preset::Apartment)).unwrap();
    let (md, ch, pf, lf) = (
        nnz(&apt, "min-degree"),
        nnz(&apt, "chronological"),
        nnz(&apt, "poses-first"),
        nnz(&apt, "landmarks-first"),
    );
    assert!(md < ch && ch == pf && pf < lf, "{md} {ch} {pf} {lf}");
    let flops: Vec<u64> = apt.rows().iter().map(|r| r.counts.flops).collect();
    let (best, worst) = (flops.iter().min().unwrap(), flops.iter().max().unwrap());
    eprintln!(
        "apartment flops {flops:?}: {:.1}× best to worst",
        *worst as f64 / *best as f64
    );
    assert!(*worst >= 10 * best);
}

/// The counting walk and the elimination game agree on the Apartment.
#[test]
fn counts_agree_with_the_game_on_the_apartment() {
    let scene = apartment(DEFAULT_SEED);
    let s = scene.graph().structure(&scene.initial).unwrap();
    for o in COMPARED.iter().chain([&Ordering::Amd]) {
        let order = o.variable_order(&s).unwrap();
        let e = eliminate(&s, &order);
        let c = count_elimination(&s, &order).unwrap();
        assert_eq!(
            (c.nnz_omega, c.nnz_l, c.fill_edges, c.flops),
            (e.nnz_omega, e.nnz_l, e.fill_edges, e.flops),
            "{}",
            o.name()
        );
    }
}

/// The factor faer builds is the one counted, and it factors.
#[test]
fn each_ordering_factors_once_with_the_counted_nnz() {
    for preset in Preset::ALL {
        let s = OrderingsView::new(Problem::Preset(preset)).unwrap();
        for (k, row) in s.rows().iter().enumerate() {
            let mut f = s.factorization(k).unwrap();
            assert_eq!(
                f.nnz_l(),
                row.counts.nnz_l,
                "{preset} {}",
                row.ordering.name()
            );
            f.factorize_once().unwrap();
            f.factorize_once().unwrap();
        }
    }
}

/// "Every ordering produces the same ŷ to machine precision."
#[test]
fn ordering_never_changes_the_answer() {
    for preset in [Preset::Hub, Preset::Loop, Preset::Apartment, Preset::Chain] {
        let mut s = OrderingsView::new(Problem::Preset(preset)).unwrap();
        let d = s.compute_agreement().unwrap();
        let a = s.agreement().unwrap();
        eprintln!("{preset}: max |Δ| {d:.2e}, iterations {:?}", a.iterations);
        assert_eq!(a.num_solved(), 4);
        assert!(d < 1e-9, "{preset}: {d:e}");
        assert_eq!(s.max_diff(), Some(d));
    }
}

/// Exercise 7: local orderings grow linearly, poses-first (dragging every
/// landmark along to the end) close to quadratically.
#[test]
fn fitted_exponents_on_the_synthetic_loop() {
    let mut s = OrderingsView::new(Problem::synthetic(500)).unwrap();
    s.complete_series().unwrap();
    let p: Vec<f64> = (0..4).map(|k| s.series().exponent(k).unwrap()).collect();
    eprintln!("exponents {p:?}");
    for point in s.series().points() {
        let n: Vec<usize> = point.counts.iter().map(|c| c.nnz_l).collect();
        eprintln!("{:>5} poses: nnz(L) {n:?}", point.poses);
    }
    assert!((p[0] - 1.0).abs() < 0.1, "min-degree {}", p[0]);
    assert!((p[3] - 1.0).abs() < 0.1, "landmarks-first {}", p[3]);
    assert!(p[1] > 1.7 && p[2] > 1.7, "{p:?}");
    // Larger problems cost more under every ordering.
    for k in 0..4 {
        let pts = s.series().points();
        assert!(pts
            .windows(2)
            .all(|w| w[1].counts[k].nnz_l > w[0].counts[k].nnz_l));
    }
    assert!(!s.advance_series().unwrap());
}

#[test]
fn the_size_control_rebuilds_only_the_synthetic_loop() {
    let mut s = OrderingsView::new(Problem::Preset(Preset::Loop)).unwrap();
    let before = nnz(&s, "min-degree");
    s.set_size(2000).unwrap();
    assert_eq!(nnz(&s, "min-degree"), before);
    assert_eq!(s.size(), 2000);
    s.set_problem("synthetic").unwrap();
    assert_eq!(s.problem(), Problem::Synthetic { poses: 2000 });
    // Poses-first on 2,000 poses is too big to time live; min-degree is not.
    assert!(s.rows()[0].timeable());
    assert!(!s.row("poses-first").unwrap().timeable());
    s.set_size(1_000_000).unwrap();
    assert_eq!(s.problem(), Problem::Synthetic { poses: 5000 });
    assert!(s.set_problem("mall").is_err());
}

#[test]
fn hostile_sizes_render_without_panicking() {
    let mut s = OrderingsView::new(Problem::Preset(Preset::Chain)).unwrap();
    s.set_times(&[f64::INFINITY, -3.0, f64::NAN, 1e300]);
    for (w, h, dpr) in [
        (0, 0, 0.0),
        (1, 1, f32::NAN),
        (50, 30, 9.0),
        (9000, 10, 1.0),
        (300, 900, 2.0),
    ] {
        let p = render_orderings(&s, w, h, dpr);
        assert!(p.width() >= 1 && p.height() >= 1);
    }
}

/// springs-solver's `count_elimination` (no L stored) against the game it
/// replaces for the sweep, on every preset and a synthetic loop.
#[test]
fn counts_agree_with_the_elimination_game_on_the_presets() {
    use springs_scenes::presets;
    use springs_scenes::synthetic::synthetic_loop;
    let scenes = [
        presets::hub(),
        presets::loop_graph(),
        presets::chain(7),
        apartment(DEFAULT_SEED),
        synthetic_loop(120, 3),
    ];
    for scene in &scenes {
        let s = scene.graph().structure(&scene.initial).unwrap();
        for o in Ordering::PRESETS {
            let order = o.variable_order(&s).unwrap();
            let e = eliminate(&s, &order);
            let c = count_elimination(&s, &order).unwrap();
            assert_eq!(
                (c.nnz_omega, c.nnz_l, c.fill_edges, c.flops),
                (e.nnz_omega, e.nnz_l, e.fill_edges, e.flops),
                "{} under {}",
                scene.name,
                o.name()
            );
            assert_eq!(c.density(), e.density());
        }
    }
}
