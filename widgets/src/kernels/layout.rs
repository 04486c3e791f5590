//! Where everything goes, shared by rendering and hit testing.
//!
//! Wide figures (≥ 600 CSS px): the three kernel panels ρ, ρ′, w side by
//! side, the legend (with the readouts at the marker) in two rows of three
//! beneath them, the location problem across the bottom. Narrow ones put ρ
//! and ρ′ in the first row, w and the legend (one entry a line) in the
//! second, the location problem below.

use crate::canvas::{Area, Dpr, MAX_SIDE_PX};

use super::axes::AxisMap;
use super::view::{Axis, KernelsView, PlotKernel, E_MAX, E_MIN_LOG, X_RANGE};

pub(crate) const PAD: f32 = 14.0;
const GAP: f32 = 18.0;
const WIDE: f32 = 600.0;
/// Title row above a plot.
pub(crate) const TITLE_H: f32 = 22.0;
/// The location panel's two title lines.
pub(crate) const LOCATION_TITLE_H: f32 = 36.0;
/// Room for y tick labels, left of a plot.
const Y_LABELS: f32 = 36.0;
/// Room for x tick labels and the axis name, under a plot.
const X_LABELS: f32 = 30.0;

/// Which of the three kernel panels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Quantity {
    Rho,
    Influence,
    Weight,
}

impl Quantity {
    pub const ALL: [Quantity; 3] = [Quantity::Rho, Quantity::Influence, Quantity::Weight];
}

/// A kernel panel: its frame, plot area and axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Panel {
    pub quantity: Quantity,
    pub area: Area,
    pub plot: Area,
    pub x: AxisMap,
}

/// The figure's regions in CSS pixels.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct KernelsLayout {
    pub width: f32,
    pub height: f32,
    pub panels: [Panel; 3],
    /// One entry per [`PlotKernel::ALL`], with its clickable area.
    pub legend: [(PlotKernel, Area); 6],
    pub location: Area,
    /// The location problem's plot area and its estimate axis.
    pub location_plot: Area,
    pub lx: AxisMap,
}

/// Lays the figure out on a `width_px × height_px` device-pixel surface
/// (sizes and `dpr` clamped as the canvas clamps them).
pub(crate) fn layout(
    state: &KernelsView,
    width_px: u32,
    height_px: u32,
    dpr: f32,
) -> KernelsLayout {
    let dpr = Dpr::clamped(dpr);
    let w = width_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let h = height_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let inner_w = (w - 2.0 * PAD).max(1.0);

    let (frames, legend, location) = if w >= WIDE {
        let top = (0.42 * h).clamp(150.0, 280.0);
        let pw = ((inner_w - 2.0 * GAP) / 3.0).max(1.0);
        let frames = [0.0, 1.0, 2.0].map(|i| Area::new(PAD + i * (pw + GAP), PAD, pw, top));
        let ly = PAD + top + 10.0;
        let ew = inner_w / 3.0;
        let legend: [Area; 6] = std::array::from_fn(|i| {
            let (row, col) = ((i / 3) as f32, (i % 3) as f32);
            Area::new(PAD + col * ew, ly + row * 38.0, ew - 8.0, 36.0)
        });
        let loc_y = ly + 2.0 * 38.0 + 6.0;
        let location = Area::new(PAD, loc_y, inner_w, h - loc_y - PAD);
        (frames, legend, location)
    } else {
        let pw = ((inner_w - GAP) / 2.0).max(1.0);
        let ph = (0.3 * h).clamp(130.0, 230.0);
        let a = Area::new(PAD, PAD, pw, ph);
        let b = Area::new(PAD + pw + GAP, PAD, pw, ph);
        let c = Area::new(PAD, PAD + ph + 8.0, pw, ph);
        let lx = PAD + pw + GAP;
        let entry_h = ((ph - TITLE_H) / 6.0).clamp(16.0, 36.0);
        let legend: [Area; 6] =
            std::array::from_fn(|i| Area::new(lx, c.y + TITLE_H + i as f32 * entry_h, pw, entry_h));
        let loc_y = c.bottom() + 10.0;
        let location = Area::new(PAD, loc_y, inner_w, h - loc_y - PAD);
        ([a, b, c], legend, location)
    };

    let (e_lo, log) = match state.axis() {
        Axis::Linear => (0.0, false),
        Axis::Log => (E_MIN_LOG, true),
    };
    let quantities = Quantity::ALL;
    let panels = std::array::from_fn(|i| {
        let area = frames[i];
        let plot = plot_area(area);
        Panel {
            quantity: quantities[i],
            area,
            plot,
            x: AxisMap::new(e_lo, E_MAX, log, plot.x, plot.right()),
        }
    });
    // Two title lines: the title and estimate, then the note or GNC's state.
    let location_plot = Area::new(
        location.x + Y_LABELS,
        location.y + LOCATION_TITLE_H + 6.0,
        location.w - Y_LABELS - 6.0,
        location.h - LOCATION_TITLE_H - 6.0 - X_LABELS,
    );
    let lx = AxisMap::new(
        X_RANGE.0,
        X_RANGE.1,
        false,
        location_plot.x,
        location_plot.right(),
    );
    KernelsLayout {
        width: w,
        height: h,
        panels,
        legend: std::array::from_fn(|i| (PlotKernel::ALL[i], legend[i])),
        location,
        location_plot,
        lx,
    }
}

/// A panel less its title row and tick-label margins.
fn plot_area(area: Area) -> Area {
    Area::new(
        area.x + Y_LABELS,
        area.y + TITLE_H + 6.0,
        area.w - Y_LABELS - 6.0,
        area.h - TITLE_H - 6.0 - X_LABELS,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_do_not_overlap() {
        let s = KernelsView::new();
        for (w, h) in [(760, 600), (360, 640)] {
            let l = layout(&s, w, h, 1.0);
            for p in &l.panels {
                assert!(p.plot.w > 20.0 && p.plot.h > 20.0, "{w}×{h}");
                assert!(p.area.bottom() <= l.location.y);
            }
            assert!(l
                .legend
                .iter()
                .all(|(_, f)| f.bottom() <= l.location.y + 0.5));
            assert!(l.location_plot.h > 40.0, "{w}×{h}");
        }
    }

    #[test]
    fn hostile_sizes_still_lay_out() {
        let s = KernelsView::new();
        let l = layout(&s, 0, u32::MAX, f32::NAN);
        assert!(l.width >= 1.0 && l.lx.px(0.0).is_finite());
    }
}
