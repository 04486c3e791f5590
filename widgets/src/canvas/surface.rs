//! The drawing surface: a [`Pixmap`] in device pixels that figures draw on in
//! CSS pixels, like a 2-D canvas after `ctx.scale(dpr, dpr)`.
//!
//! Every call is a pure function of its arguments, and only lines, quadratic
//! curves and conics ever reach tiny-skia (no cubics, no `Transform::from_rotate`),
//! so no platform-dependent transcendental function sits between a state and
//! its pixels: the same state renders bit-identically natively and in wasm32.

use tiny_skia::{
    ColorU8, FillRule, IntSize, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Rect, Stroke,
    StrokeDash, Transform,
};

use super::segment::Capsule;
use super::{Area, Palette, Theme};

/// The largest pixmap side a figure renders, in device pixels. Larger requests
/// are clamped, so a bad size from the page cannot exhaust wasm memory.
pub const MAX_SIDE_PX: u32 = 4096;

/// Device pixels per CSS pixel: finite, within `[0.25, 8]`.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Dpr(f32);

impl Dpr {
    pub const ONE: Dpr = Dpr(1.0);

    /// `None` unless `v` is finite and within `[0.25, 8]`.
    pub fn new(v: f32) -> Option<Dpr> {
        (v.is_finite() && (0.25..=8.0).contains(&v)).then_some(Dpr(v))
    }

    /// For numbers straight from the page: out-of-range values are clamped
    /// into `[0.25, 8]`, a non-finite one becomes 1.
    pub fn clamped(v: f32) -> Dpr {
        if v.is_finite() {
            Dpr(v.clamp(0.25, 8.0))
        } else {
            Dpr::ONE
        }
    }

    pub fn get(self) -> f32 {
        self.0
    }
}

/// How a line is drawn, in CSS pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pen {
    pub color: ColorU8,
    pub width: f32,
    /// Dash and gap lengths, if dashed.
    pub dash: Option<(f32, f32)>,
    pub cap: LineCap,
    pub join: LineJoin,
}

impl Pen {
    /// A solid pen with round caps and joins.
    pub fn new(color: ColorU8, width: f32) -> Pen {
        Pen {
            color,
            width,
            dash: None,
            cap: LineCap::Round,
            join: LineJoin::Round,
        }
    }

    pub fn dashed(self, on: f32, off: f32) -> Pen {
        Pen {
            dash: Some((on, off)),
            cap: LineCap::Butt,
            ..self
        }
    }

    pub fn with_cap(self, cap: LineCap) -> Pen {
        Pen { cap, ..self }
    }
}

/// A solid round-capped segment for [`Canvas::segments`]: its ends, width
/// and colour, in CSS pixels.
pub type Segment = ((f32, f32), (f32, f32), f32, ColorU8);

/// A pixmap plus the scale from CSS to device pixels, and the palette of
/// the theme it is drawn in (figures take every colour from it).
pub struct Canvas {
    pixmap: Pixmap,
    dpr: Dpr,
    palette: &'static Palette,
}

impl Canvas {
    /// A transparent canvas of `width_px × height_px` device pixels, each side
    /// clamped to `1..=MAX_SIDE_PX`.
    pub fn new(width_px: u32, height_px: u32, dpr: Dpr) -> Canvas {
        let w = width_px.clamp(1, MAX_SIDE_PX);
        let h = height_px.clamp(1, MAX_SIDE_PX);
        let pixmap = match Pixmap::new(w, h) {
            Some(p) => p,
            // Unreachable: both sides are in 1..=4096, far from overflow.
            None => Pixmap::new(1, 1).expect("a 1×1 pixmap always fits"),
        };
        Canvas {
            pixmap,
            dpr,
            palette: Theme::Light.palette(),
        }
    }

    /// A figure's canvas: filled with the background of `theme`, whose
    /// palette [`Canvas::palette`] then hands to every drawing call.
    pub fn themed(width_px: u32, height_px: u32, dpr: Dpr, theme: Theme) -> Canvas {
        let palette = theme.palette();
        Canvas {
            palette,
            ..Canvas::filled(width_px, height_px, dpr, palette.background)
        }
    }

    /// A canvas over an existing pixmap (a cached layer to draw on), in
    /// `theme`'s palette.
    pub fn on(pixmap: Pixmap, dpr: Dpr, theme: Theme) -> Canvas {
        Canvas {
            pixmap,
            dpr,
            palette: theme.palette(),
        }
    }

    /// The pixmap, for copying whole regions in (cached layers).
    pub fn pixmap_mut(&mut self) -> &mut Pixmap {
        &mut self.pixmap
    }

    /// The palette this canvas is drawn in (light unless made [`Canvas::themed`]).
    pub fn palette(&self) -> &'static Palette {
        self.palette
    }

    /// [`Canvas::new`] then [`Canvas::clear`] with `color`, the same pixels
    /// made in one pass: the colour's four bytes repeated (a few doubling
    /// memcpys) instead of zeroing the whole buffer and then painting it
    /// pixel by pixel — a figure's background costs next to nothing, even in
    /// wasm before the engine optimizes the painting code.
    pub fn filled(width_px: u32, height_px: u32, dpr: Dpr, color: ColorU8) -> Canvas {
        let w = width_px.clamp(1, MAX_SIDE_PX);
        let h = height_px.clamp(1, MAX_SIDE_PX);
        let c =
            tiny_skia::Color::from_rgba8(color.red(), color.green(), color.blue(), color.alpha())
                .premultiply()
                .to_color_u8();
        let data = [c.red(), c.green(), c.blue(), c.alpha()].repeat(w as usize * h as usize);
        match IntSize::from_wh(w, h).and_then(|size| Pixmap::from_vec(data, size)) {
            Some(pixmap) => Canvas {
                pixmap,
                dpr,
                palette: Theme::Light.palette(),
            },
            // Unreachable: both sides are in 1..=4096 and the buffer fits them.
            None => {
                let mut canvas = Canvas::new(w, h, dpr);
                canvas.clear(color);
                canvas
            }
        }
    }

    pub fn dpr(&self) -> Dpr {
        self.dpr
    }

    /// The canvas size in CSS pixels.
    pub fn css_size(&self) -> (f32, f32) {
        let d = self.dpr.get();
        (
            self.pixmap.width() as f32 / d,
            self.pixmap.height() as f32 / d,
        )
    }

    pub fn pixmap(&self) -> &Pixmap {
        &self.pixmap
    }

    pub fn into_pixmap(self) -> Pixmap {
        self.pixmap
    }

    fn transform(&self) -> Transform {
        Transform::from_scale(self.dpr.get(), self.dpr.get())
    }

    /// Fills the whole canvas with one colour (no blending).
    pub fn clear(&mut self, color: ColorU8) {
        let c =
            tiny_skia::Color::from_rgba8(color.red(), color.green(), color.blue(), color.alpha());
        self.pixmap.fill(c);
    }

    /// Strokes a path given in CSS pixels. Zero-width, transparent or
    /// non-finite pens draw nothing.
    pub fn stroke(&mut self, path: &Path, pen: &Pen) {
        if !(pen.width.is_finite() && pen.width > 0.0) || pen.color.alpha() == 0 {
            return;
        }
        let dash = match pen.dash {
            Some((on, off)) => match StrokeDash::new(vec![on, off], 0.0) {
                Some(d) => Some(d),
                None => return,
            },
            None => None,
        };
        let stroke = Stroke {
            width: pen.width,
            line_cap: pen.cap,
            line_join: pen.join,
            dash,
            ..Stroke::default()
        };
        let paint = solid(pen.color);
        let ts = self.transform();
        self.pixmap.stroke_path(path, &paint, &stroke, ts, None);
    }

    /// A straight round-capped line from `a` to `b` (CSS pixels), `width`
    /// CSS pixels wide: what `stroke` draws for a two-point path with a
    /// solid round-capped pen, through a rasterizer of its own many times
    /// faster for thin lines (see `segment.rs`); within a few percent of
    /// tiny-skia's pixels. Non-finite ends or width draw nothing.
    pub fn segment(&mut self, a: (f32, f32), b: (f32, f32), width: f32, color: ColorU8) {
        let d = self.dpr.get();
        super::segment::fill_capsule(
            &mut self.pixmap,
            (a.0 * d, a.1 * d),
            (b.0 * d, b.1 * d),
            width * d,
            color,
        );
    }

    /// Solid round-capped segments `(a, b, width, color)` in CSS pixels,
    /// each as [`Canvas::segment`] draws it and in the order given: the
    /// same pixels as one `segment` call after another, blended band of
    /// rows by band of rows so that a frame's hundreds of long springs read
    /// and write each part of the pixmap once (see `segment.rs`). A segment
    /// with a non-finite end or width draws nothing, as `segment`'s does.
    pub fn segments<I>(&mut self, list: I)
    where
        I: IntoIterator<Item = Segment>,
    {
        let d = self.dpr.get();
        let capsules: Vec<Capsule> = list
            .into_iter()
            .map(|(a, b, width, color)| Capsule {
                a: (a.0 * d, a.1 * d),
                b: (b.0 * d, b.1 * d),
                width: width * d,
                color,
            })
            .collect();
        super::segment::fill_capsules(&mut self.pixmap, &capsules);
    }

    /// A small polygon (CSS pixels, at most 8 corners) filled with `fill`
    /// and ringed `ring` CSS pixels each side in `outline`: what
    /// [`draw_outlined`](super::draw_outlined) draws for its path, through a
    /// rasterizer of its own many times faster for glyphs (see
    /// `polygon.rs`); within a few percent of tiny-skia's pixels.
    pub fn outlined_polygon(
        &mut self,
        points: &[(f32, f32)],
        fill: ColorU8,
        outline: ColorU8,
        ring: f32,
    ) {
        let d = self.dpr.get();
        let mut device = [(0.0, 0.0); 8];
        let n = points.len().min(device.len());
        for (to, p) in device.iter_mut().zip(points) {
            *to = (p.0 * d, p.1 * d);
        }
        if points.len() <= device.len() {
            super::polygon::fill_outlined_polygon(
                &mut self.pixmap,
                &device[..n],
                fill,
                outline,
                ring * d,
            );
        }
    }

    /// A straight dashed line from `a` to `b` (CSS pixels), `width` wide,
    /// dashes `on` long with `off` between, butt-capped, starting with a
    /// dash at `a`: what `stroke` draws for a two-point path with a dashed
    /// pen, each dash a quad through [`Canvas::outlined_polygon`]'s
    /// rasterizer.
    pub fn dashed_segment(
        &mut self,
        (a, b): ((f32, f32), (f32, f32)),
        width: f32,
        (on, off): (f32, f32),
        color: ColorU8,
    ) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let sane = [a.0, a.1, b.0, b.1, width, on, off]
            .iter()
            .all(|v| v.is_finite());
        if !sane || len < 1e-6 || width <= 0.0 || on <= 0.0 || off < 0.0 {
            return;
        }
        let (ux, uy) = (dx / len, dy / len);
        let (nx, ny) = (-uy * 0.5 * width, ux * 0.5 * width);
        let mut t = 0.0;
        while t < len {
            let end = (t + on).min(len);
            let (p, q) = (
                (a.0 + ux * t, a.1 + uy * t),
                (a.0 + ux * end, a.1 + uy * end),
            );
            let quad = [
                (p.0 + nx, p.1 + ny),
                (q.0 + nx, q.1 + ny),
                (q.0 - nx, q.1 - ny),
                (p.0 - nx, p.1 - ny),
            ];
            self.outlined_polygon(&quad, color, color, 0.0);
            t += on + off;
        }
    }

    /// Fills a path given in CSS pixels (non-zero winding).
    pub fn fill(&mut self, path: &Path, color: ColorU8) {
        if color.alpha() == 0 {
            return;
        }
        let paint = solid(color);
        let ts = self.transform();
        self.pixmap
            .fill_path(path, &paint, FillRule::Winding, ts, None);
    }

    /// Fills a rectangle given in CSS pixels, anti-aliased by the area each
    /// pixel has inside it (see `rect.rs`: many times faster than
    /// tiny-skia's path pipeline for the matrices' small blocks).
    pub fn fill_rect(&mut self, area: Area, color: ColorU8) {
        let d = self.dpr.get();
        let (x0, y0) = (area.x * d, area.y * d);
        let (x1, y1) = ((area.x + area.w) * d, (area.y + area.h) * d);
        super::rect::fill_rect_px(&mut self.pixmap, (x0, y0, x1, y1), color);
    }
}

fn solid(color: ColorU8) -> Paint<'static> {
    let mut paint = Paint::default();
    paint.set_color_rgba8(color.red(), color.green(), color.blue(), color.alpha());
    paint.anti_alias = true;
    paint
}

/// A straight segment, or `None` if an endpoint is not finite.
pub fn line_path(a: (f32, f32), b: (f32, f32)) -> Option<Path> {
    let mut pb = PathBuilder::new();
    pb.move_to(a.0, a.1);
    pb.line_to(b.0, b.1);
    pb.finish()
}

/// An open polyline through the points; non-finite points break the line.
pub fn polyline_path<I: IntoIterator<Item = (f32, f32)>>(points: I) -> Option<Path> {
    let mut pb = PathBuilder::new();
    let mut pen_down = false;
    for (x, y) in points {
        if !(x.is_finite() && y.is_finite()) {
            pen_down = false;
            continue;
        }
        if pen_down {
            pb.line_to(x, y);
        } else {
            pb.move_to(x, y);
            pen_down = true;
        }
    }
    pb.finish()
}

/// A closed polygon, or `None` if any point is not finite or there are < 3.
pub fn polygon_path(points: &[(f32, f32)]) -> Option<Path> {
    if points.len() < 3 || points.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
        return None;
    }
    let mut pb = PathBuilder::new();
    pb.move_to(points[0].0, points[0].1);
    for p in &points[1..] {
        pb.line_to(p.0, p.1);
    }
    pb.close();
    pb.finish()
}

/// A circle of radius `r` (drawn with conics, no trigonometry).
pub fn circle_path(center: (f32, f32), r: f32) -> Option<Path> {
    PathBuilder::from_circle(center.0, center.1, r)
}

/// A rectangle outline or fill area.
pub fn rect_path(area: Area) -> Option<Path> {
    Rect::from_xywh(area.x, area.y, area.w, area.h).map(PathBuilder::from_rect)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dpr_is_validated_or_clamped() {
        assert!(Dpr::new(0.0).is_none());
        assert!(Dpr::new(f32::NAN).is_none());
        assert_eq!(Dpr::new(2.0).map(Dpr::get), Some(2.0));
        assert_eq!(Dpr::clamped(100.0).get(), 8.0);
        assert_eq!(Dpr::clamped(f32::INFINITY).get(), 1.0);
    }

    #[test]
    fn canvas_sizes_are_clamped_not_refused() {
        let c = Canvas::new(0, 1_000_000, Dpr::ONE);
        assert_eq!((c.pixmap().width(), c.pixmap().height()), (1, MAX_SIDE_PX));
        let c = Canvas::new(300, 200, Dpr::new(2.0).unwrap());
        assert_eq!(c.css_size(), (150.0, 100.0));
    }

    #[test]
    fn filled_is_new_then_clear() {
        for color in [
            ColorU8::from_rgba(252, 251, 248, 255),
            ColorU8::from_rgba(10, 120, 200, 77),
            ColorU8::from_rgba(0, 0, 0, 0),
        ] {
            for (w, h) in [(1, 1), (7, 3), (0, 5000)] {
                let mut a = Canvas::new(w, h, Dpr::ONE);
                a.clear(color);
                let b = Canvas::filled(w, h, Dpr::ONE, color);
                assert_eq!(a.pixmap().data(), b.pixmap().data(), "{w}×{h} {color:?}");
                assert_eq!(
                    (a.pixmap().width(), a.pixmap().height()),
                    (b.pixmap().width(), b.pixmap().height())
                );
            }
        }
    }

    #[test]
    fn bad_geometry_draws_nothing_and_does_not_panic() {
        let mut c = Canvas::new(20, 20, Dpr::ONE);
        assert!(line_path((0.0, 0.0), (f32::NAN, 1.0)).is_none());
        assert!(polygon_path(&[(0.0, 0.0), (1.0, 1.0)]).is_none());
        let p = line_path((1.0, 1.0), (10.0, 10.0)).unwrap();
        c.stroke(&p, &Pen::new(ColorU8::from_rgba(0, 0, 0, 255), f32::NAN));
        c.stroke(
            &p,
            &Pen::new(ColorU8::from_rgba(0, 0, 0, 255), 1.0).dashed(-1.0, 0.0),
        );
        let ink = ColorU8::from_rgba(0, 0, 0, 255);
        c.segments([
            ((f32::NAN, 1.0), (10.0, 10.0), 2.0, ink),
            ((1.0, 1.0), (f32::INFINITY, 10.0), 2.0, ink),
            ((1.0, 1.0), (10.0, 10.0), f32::NAN, ink),
        ]);
        c.segment((1.0, 1.0), (1.0, f32::NEG_INFINITY), 2.0, ink);
        assert!(c.pixmap().data().iter().all(|&b| b == 0));
        let broken = polyline_path([
            (0.0, 0.0),
            (5.0, 5.0),
            (f32::NAN, 0.0),
            (9.0, 9.0),
            (9.0, 1.0),
        ]);
        assert!(broken.is_some());
    }
}
