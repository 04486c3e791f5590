//! The view transform: world metres (x east, y north) to CSS pixels (x right,
//! y down), and CSS pixels to device pixels by the device-pixel ratio.
//!
//! ```text
//! u = ox + s·x        (CSS px)        device = dpr · (u, v)
//! v = oy − s·y
//! ```
//!
//! One scale `s` for both axes, so a metre is as long north as east and
//! angles on screen are angles in the world. [`ViewTransform::fit`] picks `s`
//! and the offsets that put given world bounds, centred, inside a frame less
//! a margin. Figures lay out in CSS pixels and let the [`Canvas`] scale by
//! `dpr`, so a figure at dpr 2 is the same drawing at twice the resolution.
//!
//! ```
//! use springs_widgets::canvas::{Bounds, Area, ViewTransform};
//! let world = Bounds::from_points([[0.0, 0.0], [4.0, 2.0]]).unwrap();
//! let view = ViewTransform::fit(world, Area::new(0.0, 0.0, 220.0, 120.0), 10.0);
//! assert_eq!(view.scale(), 50.0); // CSS px per metre
//! assert_eq!(view.to_css([0.0, 0.0]), (10.0, 110.0)); // bottom left, y up
//! assert_eq!(view.to_css([4.0, 2.0]), (210.0, 10.0));
//! assert_eq!(view.to_world(10.0, 110.0), [0.0, 0.0]);
//! ```
//!
//! [`Canvas`]: super::Canvas

use super::Dpr;

/// Axis-aligned world bounds in metres. Never holds a non-finite number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    min: [f64; 2],
    max: [f64; 2],
}

impl Bounds {
    /// Bounds from corners; `None` unless all four numbers are finite and
    /// `min ≤ max` on both axes.
    pub fn new(min: [f64; 2], max: [f64; 2]) -> Option<Self> {
        let finite = min.iter().chain(max.iter()).all(|v| v.is_finite());
        (finite && min[0] <= max[0] && min[1] <= max[1]).then_some(Bounds { min, max })
    }

    /// The smallest bounds holding every finite point; `None` if there is none.
    pub fn from_points<I: IntoIterator<Item = [f64; 2]>>(points: I) -> Option<Self> {
        let mut bounds: Option<Bounds> = None;
        for p in points {
            bounds = match bounds {
                Some(b) => Some(b.including(p)),
                None => Bounds::new(p, p),
            };
        }
        bounds
    }

    /// These bounds grown to hold `p`; unchanged if `p` is not finite.
    pub fn including(self, p: [f64; 2]) -> Self {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return self;
        }
        Bounds {
            min: [self.min[0].min(p[0]), self.min[1].min(p[1])],
            max: [self.max[0].max(p[0]), self.max[1].max(p[1])],
        }
    }

    /// Grown by `metres` on every side (a negative or non-finite pad is 0).
    pub fn padded(self, metres: f64) -> Self {
        let d = if metres.is_finite() {
            metres.max(0.0)
        } else {
            0.0
        };
        Bounds {
            min: [self.min[0] - d, self.min[1] - d],
            max: [self.max[0] + d, self.max[1] + d],
        }
    }

    pub fn min(&self) -> [f64; 2] {
        self.min
    }

    pub fn max(&self) -> [f64; 2] {
        self.max
    }

    pub fn width(&self) -> f64 {
        self.max[0] - self.min[0]
    }

    pub fn height(&self) -> f64 {
        self.max[1] - self.min[1]
    }

    pub fn center(&self) -> [f64; 2] {
        [
            0.5 * (self.min[0] + self.max[0]),
            0.5 * (self.min[1] + self.max[1]),
        ]
    }
}

/// A rectangle in CSS pixels, y down. Negative sizes are clamped to 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Area {
    pub x: f32,
    pub y: f32,
    pub w: f32,
    pub h: f32,
}

impl Area {
    pub fn new(x: f32, y: f32, w: f32, h: f32) -> Self {
        let clean = |v: f32| if v.is_finite() { v } else { 0.0 };
        Area {
            x: clean(x),
            y: clean(y),
            w: clean(w).max(0.0),
            h: clean(h).max(0.0),
        }
    }

    /// This frame less `d` on every side (never below zero size).
    pub fn inset(&self, d: f32) -> Area {
        Area::new(self.x + d, self.y + d, self.w - 2.0 * d, self.h - 2.0 * d)
    }

    pub fn right(&self) -> f32 {
        self.x + self.w
    }

    pub fn bottom(&self) -> f32 {
        self.y + self.h
    }

    pub fn contains(&self, x: f32, y: f32) -> bool {
        x >= self.x && x <= self.right() && y >= self.y && y <= self.bottom()
    }
}

/// World metres → CSS pixels, uniform scale, y up, and on to device pixels
/// by the device-pixel ratio. See the module docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// CSS pixels per metre; always finite and > 0.
    scale: f64,
    offset: [f64; 2],
    dpr: Dpr,
}

impl ViewTransform {
    /// The largest uniform scale that fits `world` inside `frame` less
    /// `margin` CSS pixels on every side, centred. Degenerate bounds (a single
    /// point, a line) get a scale as if they were a 1 m square, centred.
    pub fn fit(world: Bounds, area: Area, margin: f32) -> Self {
        let inner = area.inset(if margin.is_finite() { margin } else { 0.0 });
        let (w, h) = (f64::from(inner.w).max(1.0), f64::from(inner.h).max(1.0));
        let (bw, bh) = (world.width(), world.height());
        let sx = if bw > 1e-12 { w / bw } else { f64::INFINITY };
        let sy = if bh > 1e-12 { h / bh } else { f64::INFINITY };
        let mut scale = sx.min(sy);
        if !scale.is_finite() || scale <= 0.0 {
            scale = w.min(h);
        }
        let c = world.center();
        let cx = f64::from(inner.x) + 0.5 * f64::from(inner.w);
        let cy = f64::from(inner.y) + 0.5 * f64::from(inner.h);
        ViewTransform {
            scale,
            offset: [cx - scale * c[0], cy + scale * c[1]],
            dpr: Dpr::ONE,
        }
    }

    /// The same view on a surface with `dpr` device pixels per CSS pixel.
    pub fn with_dpr(self, dpr: Dpr) -> Self {
        ViewTransform { dpr, ..self }
    }

    pub fn dpr(&self) -> Dpr {
        self.dpr
    }

    /// World point → device pixels (CSS pixels times the dpr).
    pub fn to_device(&self, p: [f64; 2]) -> (f32, f32) {
        let (x, y) = self.to_css(p);
        (x * self.dpr.get(), y * self.dpr.get())
    }

    /// Device pixels → world point.
    pub fn device_to_world(&self, x: f32, y: f32) -> [f64; 2] {
        self.to_world(x / self.dpr.get(), y / self.dpr.get())
    }

    /// CSS pixels per metre.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// World point → CSS pixels.
    pub fn to_css(&self, p: [f64; 2]) -> (f32, f32) {
        (
            (self.offset[0] + self.scale * p[0]) as f32,
            (self.offset[1] - self.scale * p[1]) as f32,
        )
    }

    /// CSS pixels → world point (the inverse of [`to_css`](Self::to_css)).
    pub fn to_world(&self, x: f32, y: f32) -> [f64; 2] {
        [
            (f64::from(x) - self.offset[0]) / self.scale,
            (self.offset[1] - f64::from(y)) / self.scale,
        ]
    }

    /// A world length in CSS pixels.
    pub fn length_to_css(&self, metres: f64) -> f32 {
        (self.scale * metres) as f32
    }

    /// The screen direction (CSS px, y down) of a world heading θ, using
    /// `libm` so it is the same number on every platform.
    pub fn heading_to_css(&self, theta: f64) -> (f32, f32) {
        (libm::cos(theta) as f32, -libm::sin(theta) as f32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_skip_non_finite_points() {
        let b = Bounds::from_points([[1.0, 2.0], [f64::NAN, 0.0], [3.0, -1.0]]).unwrap();
        assert_eq!((b.min(), b.max()), ([1.0, -1.0], [3.0, 2.0]));
        assert!(Bounds::from_points([[f64::INFINITY, 0.0]]).is_none());
        assert!(Bounds::new([1.0, 0.0], [0.0, 0.0]).is_none());
    }

    #[test]
    fn fit_is_uniform_centred_and_y_up() {
        let b = Bounds::new([0.0, 0.0], [2.0, 1.0]).unwrap();
        let v = ViewTransform::fit(b, Area::new(0.0, 0.0, 100.0, 100.0), 0.0);
        assert_eq!(v.scale(), 50.0);
        assert_eq!(v.to_css([0.0, 0.0]), (0.0, 75.0));
        assert_eq!(v.to_css([2.0, 1.0]), (100.0, 25.0));
        let w = v.to_world(50.0, 50.0);
        assert_eq!(w, [1.0, 0.5]);
        let d = v.with_dpr(Dpr::new(2.0).unwrap());
        assert_eq!(d.to_device([2.0, 1.0]), (200.0, 50.0));
        assert_eq!(d.device_to_world(100.0, 100.0), [1.0, 0.5]);
    }

    #[test]
    fn degenerate_bounds_still_give_a_finite_view() {
        let p = Bounds::new([3.0, 3.0], [3.0, 3.0]).unwrap();
        let v = ViewTransform::fit(p, Area::new(0.0, 0.0, 0.0, 0.0), 50.0);
        assert!(v.scale().is_finite() && v.scale() > 0.0);
        let (x, y) = v.to_css([3.0, 3.0]);
        assert!(x.is_finite() && y.is_finite());
    }
}
