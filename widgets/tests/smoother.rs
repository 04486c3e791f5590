//! w15.1, the loop-closure smoother: purity and hostile states (its golden
//! PNGs are `golden/cases/smoother.rs`).

use springs_widgets::smoother::{demo, render_smoother, SmootherView, Trial};

#[test]
fn rendering_is_a_pure_function_of_state() {
    let s = demo::small_loop();
    let a = render_smoother(&s, 500, 300, 1.5);
    let b = render_smoother(&s.clone(), 500, 300, 1.5);
    assert_eq!(a.data(), b.data());
}

#[test]
fn hostile_states_render_without_panicking() {
    let empty = SmootherView::default();
    let p = render_smoother(&empty, 720, 440, 1.0);
    assert_eq!((p.width(), p.height()), (720, 440));

    let mut s = demo::small_loop();
    s.estimate[3].position = [f64::NAN, 1.0];
    s.estimate[4].heading = f64::INFINITY;
    s.springs[2].e = f64::NAN;
    s.springs[5].to = [f64::INFINITY, 0.0];
    s.springs[6].weight = f64::NAN;
    s.pose_covariances[1] = Some([[1.0, 5.0], [5.0, 1.0]]);
    s.pose_covariances.truncate(2);
    s.landmark_covariances[0] = Some([[f64::NAN, 0.0], [0.0, 1.0]]);
    s.ellipse_sigma = f64::NAN;
    s.initial_cost = Some(-1.0);
    s.trials.push(Trial {
        cost: f64::NAN,
        accepted: true,
    });
    s.hovered = Some(10_000);
    s.world = Some([[1.0, 1.0], [0.0, 0.0]]);
    for (w, h, dpr) in [
        (0, 0, 0.0),
        (1, 1, f32::NAN),
        (50, 30, 9.0),
        (9000, 10, 1.0),
    ] {
        let p = render_smoother(&s, w, h, dpr);
        assert!(p.width() >= 1 && p.height() >= 1);
    }
}
