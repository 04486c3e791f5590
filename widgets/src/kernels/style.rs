//! How each kernel is drawn: an Okabe–Ito hue *and* a dash pattern, so the
//! curves stay apart in greyscale and for every colour-vision deficiency.

use tiny_skia::ColorU8;

use crate::canvas::{with_opacity, Palette, Pen};

use super::view::PlotKernel;

/// Least squares is the reference, in the palette's neutral grey; the
/// others take an Okabe–Ito hue each. GNC's surrogate has a hue of its own
/// ([`surrogate_pen`]).
pub(crate) fn color(pal: &Palette, k: PlotKernel) -> ColorU8 {
    let h = pal.hue;
    match k {
        PlotKernel::L2 => pal.reference,
        PlotKernel::Huber => h.blue,
        PlotKernel::Cauchy => h.bluish_green,
        PlotKernel::GemanMcClure => h.vermillion,
        PlotKernel::Dcs => h.reddish_purple,
        PlotKernel::Tls => h.orange,
    }
}

/// GNC's surrogate at the frame's μ: its own hue (olive on white, yellow on
/// the dark ground) and a dash–dot no kernel uses, so it stays apart from
/// L2 and from Geman–McClure, which it anneals between.
pub(crate) fn surrogate_pen(pal: &Palette, width: f32) -> Pen {
    Pen::new(pal.surrogate, width).dashed(10.0, 2.5)
}

/// The curve pen; `opacity` fades it (GNC running, a hidden kernel's swatch).
pub(crate) fn pen(pal: &Palette, k: PlotKernel, opacity: f32) -> Pen {
    let c = with_opacity(color(pal, k), opacity);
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
