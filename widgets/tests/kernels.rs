//! w15.4, the kernel influence plot: hit tests, purity and hostile states
//! (its golden PNGs are `golden/cases/kernels.rs`).

use springs_widgets::kernels::{
    drag_value, hit_test, render_kernels, Axis, KernelsView, PlotKernel, Target,
};

#[test]
fn hits_name_what_is_under_the_pointer() {
    let s = KernelsView::new();
    let (w, h) = (760, 600);
    // In a kernel panel: the marker, at the e under the pointer.
    let hit = hit_test(&s, w, h, 1.0, 350.0, 120.0).unwrap();
    assert_eq!(hit.target, Target::E);
    assert!(hit.value > 0.0 && hit.value < 40.0);
    // Same CSS point at dpr 2, same answer.
    assert_eq!(hit_test(&s, 2 * w, 2 * h, 2.0, 350.0, 120.0), Some(hit));
    // Dragging on past the panel clamps to the axis.
    assert_eq!(drag_value(&s, w, h, 1.0, &hit, 10_000.0), Some(40.0));
    assert_eq!(drag_value(&s, w, h, 1.0, &hit, f32::NAN), None);
    // Garbage and empty margins hit nothing.
    assert_eq!(hit_test(&s, w, h, 1.0, f32::NAN, 3.0), None);
    assert_eq!(hit_test(&s, w, h, 1.0, 2.0, 2.0), None);
}

#[test]
fn the_outlier_and_the_start_are_grabbed_on_the_location_axis() {
    let mut s = KernelsView::new();
    let (w, h) = (760, 600);
    // Scan the bottom band for the outlier's diamond.
    let y = (300..600)
        .rev()
        .map(|y| y as f32)
        .find(|&y| {
            (14..746).any(|x| {
                hit_test(&s, w, h, 1.0, x as f32, y).map(|h| h.target) == Some(Target::Outlier)
            })
        })
        .expect("the outlier can be grabbed");
    let x = (14..746)
        .map(|x| x as f32)
        .find(|&x| hit_test(&s, w, h, 1.0, x, y).map(|h| h.target) == Some(Target::Outlier))
        .unwrap();
    let hit = hit_test(&s, w, h, 1.0, x, y).unwrap();
    assert!(
        (hit.value - s.outlier()).abs() < 1.0,
        "{} vs {}",
        hit.value,
        s.outlier()
    );
    // Drag it out to 30σ.
    let grabbed = hit;
    let to = drag_value(&s, w, h, 1.0, &grabbed, x + 200.0).unwrap();
    s.set(Target::Outlier, to);
    assert!(s.outlier() > 20.0);
    // Higher up in the location plot: the start.
    let hit = hit_test(&s, w, h, 1.0, x, y - 60.0).unwrap();
    assert_eq!(hit.target, Target::Start);
}

#[test]
fn legend_entries_toggle() {
    let mut s = KernelsView::new();
    let (w, h) = (760, 600);
    let mut found = None;
    'scan: for y in 200..360 {
        for x in 14..746 {
            if let Some(hit) = hit_test(&s, w, h, 1.0, x as f32, y as f32) {
                if hit.target == Target::Kernel(PlotKernel::Dcs) {
                    found = Some(hit);
                    break 'scan;
                }
            }
        }
    }
    let hit = found.expect("DCS has a legend entry");
    assert!(!s.is_shown(PlotKernel::Dcs));
    s.set(hit.target, hit.value);
    assert!(s.is_shown(PlotKernel::Dcs));
}

#[test]
fn rendering_is_a_pure_function_of_state() {
    let s = KernelsView::new();
    let a = render_kernels(&s, 500, 420, 1.5);
    let b = render_kernels(&s.clone(), 500, 420, 1.5);
    assert_eq!(a.data(), b.data());
}

#[test]
fn hostile_states_render_without_panicking() {
    let mut s = KernelsView::new();
    s.set_param(f64::NAN);
    s.set_e(f64::INFINITY);
    s.set_outlier(-1e300);
    s.set_start(f64::NEG_INFINITY);
    s.set_gnc(Some(usize::MAX));
    for k in PlotKernel::ALL {
        s.set_shown(k, false);
    }
    for (w, h, dpr) in [
        (0, 0, 0.0),
        (1, 1, f32::NAN),
        (50, 30, 9.0),
        (9000, 10, 1.0),
    ] {
        let p = render_kernels(&s, w, h, dpr);
        assert!(p.width() >= 1 && p.height() >= 1);
    }
    for axis in [Axis::Linear, Axis::Log] {
        s.set_axis(axis);
        for k in PlotKernel::ALL {
            s.set_shown(k, true);
        }
        for p in [0.1, 10.0] {
            s.set_param(p);
            s.set_e(0.0);
            s.set_outlier(2.0);
            s.set_start(42.0);
            let _ = render_kernels(&s, 760, 600, 1.0);
            let _ = render_kernels(&s, 200, 150, 1.0);
        }
        s.set_gnc(Some(0));
        let _ = render_kernels(&s, 760, 600, 1.0);
    }
}
