//! A slider value outside its range (the bad-input table's row), through
//! w15.1's figure — the `SmootherFigure` methods the `#[wasm_bindgen]`
//! setters forward to (each `Err` becomes a JS exception): the value is refused
//! with a message naming the slider, its range and the value, and nothing
//! is lost — settings and readouts are what they were, and the figure keeps
//! working. Runs natively and inside wasm (Node).

use springs_widgets::smoother::SmootherFigure as Smoother;
use wasm_bindgen_test::wasm_bindgen_test;

fn figure() -> Smoother {
    Smoother::apartment().unwrap_or_else(|e| panic!("{e}"))
}

/// Settings and readouts, to show a refused value changed neither.
fn state(s: &Smoother) -> String {
    format!("{:?} {:?}", s.settings(), s.readouts())
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn out_of_range_slider_values_are_refused_and_nothing_is_lost() {
    let mut s = figure();
    let before = state(&s);
    for v in [
        12.0,
        -0.1,
        1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let e = s.try_set_lie(v).expect_err("an out-of-range lie");
        let m = e.to_string();
        assert!(m.starts_with("lie must be between 0 and 5 m, got "), "{m}");
        assert_eq!(state(&s), before, "lie {v}");
    }
    for v in [0.0, 0.05, 11.0, -3.0, f64::NAN, 1e300] {
        let e = s
            .try_set_kernel_param(v)
            .expect_err("an out-of-range parameter");
        let m = e.to_string();
        assert!(m.starts_with("kernel parameter must be between"), "{m}");
        assert_eq!(state(&s), before, "kernel parameter {v}");
    }
    let e = s.try_set_kernel("tukey").expect_err("an unknown kernel");
    assert!(e.to_string().contains("'tukey'"), "{e}");
    let e = s.try_set_init("teleport").expect_err("an unknown start");
    assert!(e.to_string().contains("teleport"), "{e}");
    for (w, h) in [(0, 10), (10, 0), (100_000, 10)] {
        assert!(s.render(w, h, 1.0).is_err(), "{w}×{h}");
    }
    assert!(s.render(100, 80, f64::NAN).is_err());
    assert_eq!(state(&s), before);
    // Still alive: a good value after the bad ones is taken.
    s.try_set_lie(2.5).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.settings().lie, 2.5);
    let pixmap = s.render(120, 90, 2.0).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((pixmap.width(), pixmap.height()), (120, 90));
}

#[wasm_bindgen_test]
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn a_bad_seed_or_scene_is_refused() {
    for seed in [-1.0, 0.5, f64::NAN, 1e300] {
        let e = Smoother::try_new("apartment", seed)
            .err()
            .expect("a refused seed");
        assert!(!e.to_string().is_empty(), "{seed}");
    }
    let e = Smoother::try_new("moon", 42.0)
        .err()
        .expect("a refused scene");
    assert!(e.to_string().contains("moon"), "{e}");
}
