//! How each kernel is drawn: an Okabe–Ito hue *and* a dash pattern, so the
//! curves stay apart in greyscale and for every colour-vision deficiency.

use tiny_skia::ColorU8;

use crate::canvas::{okabe_ito, with_opacity, Pen};

use super::view::PlotKernel;

/// Least squares is the reference: a neutral dark grey.
const L2_GREY: ColorU8 = ColorU8::from_rgba(0x55, 0x55, 0x55, 0xFF);
/// GNC's surrogate: black, the strongest line in the location panel.
pub(crate) const GNC_INK: ColorU8 = ColorU8::from_rgba(0x11, 0x11, 0x11, 0xFF);

pub(crate) fn color(k: PlotKernel) -> ColorU8 {
    match k {
        PlotKernel::L2 => L2_GREY,
        PlotKernel::Huber => okabe_ito::BLUE,
        PlotKernel::Cauchy => okabe_ito::BLUISH_GREEN,
        PlotKernel::GemanMcClure => okabe_ito::VERMILLION,
        PlotKernel::Dcs => okabe_ito::REDDISH_PURPLE,
        PlotKernel::Tls => okabe_ito::ORANGE,
    }
}

/// The curve pen; `opacity` fades it (GNC running, a hidden kernel's swatch).
pub(crate) fn pen(k: PlotKernel, opacity: f32) -> Pen {
    let c = with_opacity(color(k), opacity);
    match k {
        PlotKernel::L2 => Pen::new(c, 1.6),
        PlotKernel::Huber => Pen::new(c, 2.0),
        PlotKernel::Cauchy => Pen::new(c, 2.0).dashed(6.0, 3.0),
        PlotKernel::GemanMcClure => Pen::new(c, 2.4),
        PlotKernel::Dcs => Pen::new(c, 2.0).dashed(2.0, 2.5),
        PlotKernel::Tls => Pen::new(c, 2.0).dashed(9.0, 3.0),
    }
}

/// The parameter's symbol and value as the legend prints it:
/// `$k$ = 1`, `$c$ = 2.5`, `Φ = 1` (DCS's Φ = p²).
pub(crate) fn parameter(k: PlotKernel, p: f64) -> Option<String> {
    let v = |x: f64| crate::format::value(x);
    match k {
        PlotKernel::L2 => None,
        PlotKernel::Huber => Some(format!("$k$ = {}", v(p))),
        PlotKernel::Cauchy | PlotKernel::GemanMcClure | PlotKernel::Tls => {
            Some(format!("$c$ = {}", v(p)))
        }
        PlotKernel::Dcs => Some(format!("Φ = {}", v(p * p))),
    }
}
