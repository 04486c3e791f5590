//! w15.1: the loop-closure smoother.

use springs_widgets::smoother::{demo, render_smoother, SmootherView, SpringKind, Trial};

use crate::harness::check;

#[test]
fn small_loop_dpr1() {
    check(
        "smoother/small_loop_dpr1",
        &render_smoother(&demo::small_loop(), 720, 440, 1.0),
    );
}

#[test]
fn small_loop_dpr2() {
    check(
        "smoother/small_loop_dpr2",
        &render_smoother(&demo::small_loop(), 1440, 880, 2.0),
    );
}

/// Phone width: the panel becomes a strip under the map; a hovered odometry
/// spring is highlighted and named; ellipses off.
#[test]
fn narrow_with_hover() {
    let mut s = demo::small_loop();
    s.layers.ellipses = false;
    s.hovered = s
        .springs
        .iter()
        .position(|k| k.kind == SpringKind::Odometry && k.e > 2.0);
    check("smoother/narrow_hover", &render_smoother(&s, 360, 420, 1.0));
}

/// The robust ending: under Geman–McClure the map is back on the truth, and
/// the false closure still screams at 34.7σ with weight 0.00002 — drawn
/// faded, because nobody is listening.
#[test]
fn robust_kernel_switches_the_false_closure_off() {
    let mut s = demo::small_loop();
    for (est, truth) in s.estimate.iter_mut().zip(&demo::small_loop().truth) {
        est.position = [
            0.985 * truth.position[0] + 0.015 * est.position[0],
            0.985 * truth.position[1] + 0.015 * est.position[1],
        ];
    }
    let positions: Vec<[f64; 2]> = s.estimate.iter().map(|p| p.position).collect();
    let landmarks = s.landmarks.clone();
    for sp in &mut s.springs {
        // Re-attach the springs to the moved poses.
        let snap = |p: [f64; 2]| {
            let near = |q: &[f64; 2]| (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2);
            positions
                .iter()
                .chain(&landmarks)
                .copied()
                .min_by(|a, b| near(a).total_cmp(&near(b)))
                .unwrap_or(p)
        };
        sp.from = snap(sp.from);
        sp.to = snap(sp.to);
        match sp.kind {
            SpringKind::FalseClosure => {
                sp.e = 34.7;
                sp.weight = 0.00002;
            }
            _ => sp.e *= 0.45,
        }
    }
    s.trials.extend(
        [(112.0, true), (96.4, true), (95.9, true)]
            .map(|(cost, accepted)| Trial { cost, accepted }),
    );
    check("smoother/robust_faded", &render_smoother(&s, 720, 440, 1.0));
}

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
