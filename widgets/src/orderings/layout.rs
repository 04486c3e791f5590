//! Where things go: the bar table and the log–log plot side by side (wide,
//! ≥ 640 CSS px) or stacked, a title above.
//! Shared by rendering and by anyone who needs to know where a bar is.

use crate::canvas::{text_width, Area, Dpr, MAX_SIDE_PX};

use super::OrderingsView;

const PAD: f32 = 12.0;
const WIDE: f32 = 640.0;
pub(crate) const TITLE: f32 = 22.0;
/// Label size of the table and the plot.
pub(crate) const LABEL: f32 = 12.0;

/// The figure's regions in CSS pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderingsLayout {
    pub width: f32,
    pub height: f32,
    pub title: Area,
    /// The bar table: a name column, then one column per metric.
    pub table: Area,
    /// The width of the name column, inside `table`.
    pub names: f32,
    /// The log–log plot's axes box (ticks and labels outside it).
    pub plot: Area,
}

/// Lays the figure out on a `width_px × height_px` device-pixel surface,
/// clamped as the canvas clamps, at `dpr` clamped as [`Dpr::clamped`].
pub fn layout(_state: &OrderingsView, width_px: u32, height_px: u32, dpr: f32) -> OrderingsLayout {
    let dpr = Dpr::clamped(dpr);
    let w = width_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let h = height_px.clamp(1, MAX_SIDE_PX) as f32 / dpr.get();
    let title = Area::new(PAD, PAD, w - 2.0 * PAD, TITLE);
    let top = title.bottom() + 6.0;
    let bottom = h - PAD;
    let names = text_width("landmarks-first", LABEL) + 22.0;
    // Plot margins: tick labels left, axis title below, legend inside.
    let (left, below, above) = (40.0, 34.0, 20.0);
    let (table, plot) = if w >= WIDE {
        let tw = (0.56 * w).min(w - 2.0 * PAD - 260.0).max(200.0);
        let table = Area::new(PAD, top, tw, bottom - top);
        let px = table.right() + PAD + left;
        let plot = Area::new(
            px,
            top + above,
            (w - PAD - px).max(10.0),
            (bottom - top - above - below).max(10.0),
        );
        (table, plot)
    } else {
        let th = (0.45 * (bottom - top)).clamp(120.0, 230.0);
        let table = Area::new(PAD, top, w - 2.0 * PAD, th);
        let py = table.bottom() + PAD + above;
        let plot = Area::new(
            PAD + left,
            py,
            (w - 2.0 * PAD - left).max(10.0),
            (bottom - py - below).max(10.0),
        );
        (table, plot)
    };
    OrderingsLayout {
        width: w,
        height: h,
        title,
        table,
        names,
        plot,
    }
}
