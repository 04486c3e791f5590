//! w15.4: the kernel influence plot.

use springs_widgets::canvas::Theme;
use springs_widgets::kernels::{render_kernels, Axis, KernelsView, PlotKernel};
use tiny_skia::Pixmap;

use super::Case;

pub const CASES: &[Case] = &[
    Case::new("kernels/default_dpr1", || {
        render_kernels(&KernelsView::new(), 760, 600, 1.0)
    }),
    Case::new("kernels/default_dpr2", || {
        render_kernels(&KernelsView::new(), 1520, 1200, 2.0)
    }),
    Case::new("kernels/log_all", log_axes_all_kernels),
    Case::new("kernels/gnc_mid", gnc_mid_anneal),
    Case::new("kernels/gnc_end", gnc_end),
    Case::new("kernels/narrow", narrow),
    Case::new("kernels/default_dark", || {
        let mut s = KernelsView::new();
        s.set_theme(Theme::Dark);
        render_kernels(&s, 760, 600, 1.0)
    }),
    Case::new("kernels/gnc_mid_dark_dpr2", gnc_mid_dark_dpr2),
];

/// GNC half way in the dark palette, all six kernels: the surrogate's hue
/// against every kernel's.
fn gnc_mid_dark_dpr2() -> Pixmap {
    let mut s = KernelsView::new();
    s.set_theme(Theme::Dark);
    for k in PlotKernel::ALL {
        s.set_shown(k, true);
    }
    let mid = s.gnc_stage_count() / 2;
    s.set_gnc(Some(mid));
    render_kernels(&s, 1520, 1200, 2.0)
}

/// Log–log axes show the power laws; all six kernels on.
fn log_axes_all_kernels() -> Pixmap {
    let mut s = KernelsView::new();
    s.set_axis(Axis::Log);
    for k in PlotKernel::ALL {
        s.set_shown(k, true);
    }
    render_kernels(&s, 760, 600, 1.0)
}

/// GNC half way: the surrogate between least squares and Geman–McClure.
fn gnc_mid_anneal() -> Pixmap {
    let mut s = KernelsView::new();
    let mid = s.gnc_stage_count() / 2;
    s.set_gnc(Some(mid));
    render_kernels(&s, 760, 600, 1.0)
}

/// GNC's last frame: Geman–McClure itself, the estimate among the inliers.
fn gnc_end() -> Pixmap {
    let mut s = KernelsView::new();
    while s.gnc_step() {}
    render_kernels(&s, 760, 600, 1.0)
}

/// Phone width: two columns, the legend beside the weight panel.
fn narrow() -> Pixmap {
    let mut s = KernelsView::new();
    s.set_e(3.0);
    s.set_param(2.0);
    render_kernels(&s, 360, 640, 1.0)
}
