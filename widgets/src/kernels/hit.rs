//! What the pointer is on: the e-marker's panels, the start or the outlier
//! of the location problem, or a legend entry — measured under exactly the
//! layout the renderer used.

use super::layout::{layout, KernelsLayout};
use super::view::{KernelsView, Target};

/// How near the outlier's diamond (CSS px) a press grabs it rather than
/// moving the start.
pub const OUTLIER_SLOP: f32 = 9.0;

/// What a press at the pointer grabs, and the value it points at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub target: Target,
    /// e in σ for [`Target::E`], the estimate axis' x in σ for
    /// [`Target::Start`] and [`Target::Outlier`]; NaN for a legend entry.
    pub value: f64,
    /// Which kernel panel (0 ρ, 1 ρ′, 2 w) a [`Target::E`] press was in.
    pub panel: Option<usize>,
}

/// The target under the pointer, if any.
///
/// `width_px`, `height_px` and `dpr` are what [`render_kernels`] was given;
/// `(x_css, y_css)` is the pointer in CSS pixels from the canvas' top-left
/// corner (a `PointerEvent`'s `offsetX`/`offsetY`). Anywhere in a kernel
/// panel grabs the e-marker; in the location plot, near the outlier grabs
/// the outlier and anywhere else places the start; a legend entry toggles
/// its kernel. Apply it with [`KernelsView::set`].
///
/// [`render_kernels`]: super::render_kernels
pub fn hit_test(
    state: &KernelsView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    x_css: f32,
    y_css: f32,
) -> Option<Hit> {
    if !(x_css.is_finite() && y_css.is_finite()) {
        return None;
    }
    let lay = layout(state, width_px, height_px, dpr);
    for (i, p) in lay.panels.iter().enumerate() {
        let grab = p.plot;
        if x_css >= grab.x - 4.0
            && x_css <= grab.right() + 4.0
            && y_css >= p.area.y
            && y_css <= p.area.bottom()
        {
            return Some(Hit {
                target: Target::E,
                value: p.x.value(x_css),
                panel: Some(i),
            });
        }
    }
    for &(k, f) in &lay.legend {
        if f.contains(x_css, y_css) {
            return Some(Hit {
                target: Target::Kernel(k),
                value: f64::NAN,
                panel: None,
            });
        }
    }
    let plot = lay.location_plot;
    let grab = crate::canvas::Area::new(plot.x - 6.0, plot.y, plot.w + 12.0, plot.h + 14.0);
    if grab.contains(x_css, y_css) {
        let ox = lay.lx.px(state.outlier());
        let near_axis = (y_css - plot.bottom()).abs() <= OUTLIER_SLOP + 4.0;
        let target = if near_axis && (x_css - ox).abs() <= OUTLIER_SLOP {
            Target::Outlier
        } else {
            Target::Start
        };
        return Some(Hit {
            target,
            value: lay.lx.value(x_css),
            panel: None,
        });
    }
    None
}

/// While dragging what `grabbed` (the press's [`hit_test`]) took: the value
/// at pointer x on the same axis, clamped to it, wherever the pointer has
/// wandered. `None` for a legend entry.
pub fn drag_value(
    state: &KernelsView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
    grabbed: &Hit,
    x_css: f32,
) -> Option<f64> {
    if !x_css.is_finite() {
        return None;
    }
    let lay: KernelsLayout = layout(state, width_px, height_px, dpr);
    match grabbed.target {
        Target::E => {
            let i = grabbed.panel.unwrap_or(0).min(lay.panels.len() - 1);
            Some(lay.panels[i].x.value(x_css))
        }
        Target::Start | Target::Outlier => Some(lay.lx.value(x_css)),
        Target::Kernel(_) => None,
    }
}
