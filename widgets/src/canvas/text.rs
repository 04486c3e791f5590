//! Text drawn in Rust, so a PNG shows the same labels as the page.
//!
//! Glyph outlines come from an embedded subset of DejaVu Sans
//! (`assets/DejaVuSans-Springs.ttf`, 65 KB: Latin-1, Greek, super- and
//! subscripts, arrows, the mathematical operators the chapter uses) read by
//! `ttf-parser`, and are filled by tiny-skia like any other path: the same
//! anti-aliasing as the lines they label, no second rasterizer, no `unsafe`.
//! TrueType outlines are quadratic, so no cubic (and no platform `cos`) is
//! ever involved. Layout is a single line: advances plus the font's `kern`
//! pairs, no shaping (none of the chapter's labels needs it). Outlines are
//! unhinted; the baseline snaps to the device-pixel grid so horizontal stems
//! stay crisp.
//!
//! **Math italics.** Text between `$` signs is set as the chapter's math is:
//! letters slanted (Latin, and lowercase Greek), digits, operators and
//! capital Greek upright, so `"$e$ = 35$σ$"` reads like KaTeX's `e = 35\sigma`.
//! The slant is a 11° shear of the upright outline — DejaVu Sans Oblique is
//! itself an oblique, so this costs no second font file.
//!
//! ```
//! use springs_widgets::canvas::{text_width, Font};
//! assert!(Font::embedded().is_some());
//! let w = text_width("e = 35σ", 12.0);
//! assert!(w > 30.0 && w < 60.0);
//! // Every symbol the chapter's labels use is in the font.
//! assert!(Font::embedded().unwrap().covers("σ ρ ρ′ λ Ω ‖ × ≈ → ₀₁₂₃₄₅₆₇₈₉ ⊞ ≤ ≥ −"));
//! ```

use std::cell::Cell;
use std::sync::OnceLock;

use tiny_skia::{
    ColorU8, FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform,
};
use ttf_parser::{Face, GlyphId, OutlineBuilder};

use super::Canvas;

const FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans-Springs.ttf");

/// A parsed font. The embedded one is parsed once per process.
pub struct Font {
    face: Face<'static>,
    upem: f32,
}

impl Font {
    /// Parses a TrueType font; `None` if the data is not one.
    pub fn from_static(data: &'static [u8]) -> Option<Font> {
        let face = Face::parse(data, 0).ok()?;
        let upem = f32::from(face.units_per_em());
        (upem > 0.0).then_some(Font { face, upem })
    }

    /// The embedded DejaVu Sans subset.
    pub fn embedded() -> Option<&'static Font> {
        static FONT: OnceLock<Option<Font>> = OnceLock::new();
        FONT.get_or_init(|| Font::from_static(FONT_BYTES)).as_ref()
    }

    /// Whether every character of `text` has a glyph of its own.
    pub fn covers(&self, text: &str) -> bool {
        text.chars().all(|c| self.face.glyph_index(c).is_some())
    }

    /// Ascender height above the baseline, in pixels at `size`.
    pub fn ascent(&self, size: f32) -> f32 {
        f32::from(self.face.ascender()) * size / self.upem
    }

    /// Descender depth below the baseline (positive), in pixels at `size`.
    pub fn descent(&self, size: f32) -> f32 {
        -f32::from(self.face.descender()) * size / self.upem
    }

    /// Height of a capital letter, in pixels at `size`.
    pub fn cap_height(&self, size: f32) -> f32 {
        let units = self.face.capital_height().unwrap_or(1493);
        f32::from(units) * size / self.upem
    }

    fn glyph(&self, c: char) -> GlyphId {
        self.face
            .glyph_index(c)
            .or_else(|| self.face.glyph_index('\u{FFFD}'))
            .unwrap_or(GlyphId(0))
    }

    fn kerning(&self, left: GlyphId, right: GlyphId) -> i16 {
        let Some(kern) = self.face.tables().kern else {
            return 0;
        };
        kern.subtables
            .into_iter()
            .filter(|s| s.horizontal && !s.variable && !s.has_cross_stream)
            .find_map(|s| s.glyphs_kerning(left, right))
            .unwrap_or(0)
    }

    /// Each glyph of `text` (markup applied) with its pen position in font
    /// units and whether it is slanted, and the total advance.
    fn layout(&self, text: &str) -> (Vec<(GlyphId, f32, bool)>, f32) {
        let mut x = 0.0f32;
        let mut out = Vec::with_capacity(text.len());
        let mut prev: Option<GlyphId> = None;
        for (c, slanted) in spans(text) {
            let g = self.glyph(c);
            if let Some(p) = prev {
                x += f32::from(self.kerning(p, g));
            }
            out.push((g, x, slanted));
            x += f32::from(self.face.glyph_hor_advance(g).unwrap_or(0));
            prev = Some(g);
        }
        (out, x)
    }

    /// Advance width of `text` in pixels at `size`.
    pub fn width(&self, text: &str, size: f32) -> f32 {
        self.layout(text).1 * size / self.upem
    }

    /// The outline of `text` at `size` pixels with its baseline's left end
    /// at `origin`; `None` for text with no ink (e.g. spaces only).
    pub fn path(&self, text: &str, size: f32, origin: (f32, f32)) -> Option<Path> {
        if !(size.is_finite() && size > 0.0 && origin.0.is_finite() && origin.1.is_finite()) {
            return None;
        }
        let k = size / self.upem;
        let mut sink = Sink {
            pb: PathBuilder::new(),
            k,
            x0: origin.0,
            y0: origin.1,
            slant: 0.0,
        };
        for (g, x, slanted) in self.layout(text).0 {
            sink.x0 = origin.0 + x * k;
            sink.slant = if slanted { SLANT } else { 0.0 };
            self.face.outline_glyph(g, &mut sink);
        }
        sink.pb.finish()
    }
}

/// tan 11°: the shear of math italics.
const SLANT: f32 = 0.194;

/// The characters of `text` with `$` markup removed, each flagged if it is
/// set slanted: a letter inside `$…$` that is not a capital Greek letter.
/// A combining mark (U+0300–U+036F) takes its base letter's slant.
fn spans(text: &str) -> impl Iterator<Item = (char, bool)> + '_ {
    let mut math = false;
    let mut last = false;
    text.chars().filter_map(move |c| {
        if c == '$' {
            math = !math;
            return None;
        }
        let capital_greek = ('\u{0391}'..='\u{03A9}').contains(&c);
        let combining = ('\u{0300}'..='\u{036F}').contains(&c);
        let slanted = if combining {
            last
        } else {
            math && c.is_alphabetic() && !capital_greek
        };
        last = slanted;
        Some((c, slanted))
    })
}

/// Glyph outline → tiny-skia path: font units to pixels, y flipped,
/// optionally sheared.
struct Sink {
    pb: PathBuilder,
    k: f32,
    x0: f32,
    y0: f32,
    slant: f32,
}

impl Sink {
    fn p(&self, x: f32, y: f32) -> (f32, f32) {
        (
            self.x0 + (x + self.slant * y) * self.k,
            self.y0 - y * self.k,
        )
    }
}

impl OutlineBuilder for Sink {
    fn move_to(&mut self, x: f32, y: f32) {
        let (x, y) = self.p(x, y);
        self.pb.move_to(x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        let (x, y) = self.p(x, y);
        self.pb.line_to(x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (a, b) = (self.p(x1, y1), self.p(x, y));
        self.pb.quad_to(a.0, a.1, b.0, b.1);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        // Only CFF fonts have cubics; the embedded TrueType font never does.
        let (a, b, c) = (self.p(x1, y1), self.p(x2, y2), self.p(x, y));
        self.pb.cubic_to(a.0, a.1, b.0, b.1, c.0, c.1);
    }
    fn close(&mut self) {
        self.pb.close();
    }
}

/// Horizontal placement of a label relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    Left,
    Center,
    Right,
}

/// Vertical placement of a label relative to its anchor point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Baseline {
    /// The anchor is on the baseline.
    Alphabetic,
    /// The anchor is at half the cap height: centres a label on a line.
    Middle,
    /// The anchor is at the cap height: the label hangs below it.
    Top,
}

/// How a label looks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextStyle {
    /// Font size in CSS pixels.
    pub size: f32,
    /// `None`: the canvas palette's text colour.
    pub color: Option<ColorU8>,
    pub align: Align,
    pub baseline: Baseline,
    /// Width of a background-coloured ring around the glyphs, so a label
    /// stays legible over lines (0 for none).
    pub halo: f32,
}

impl TextStyle {
    /// The palette's text colour, left-aligned on the baseline, no halo.
    pub fn new(size: f32) -> TextStyle {
        TextStyle {
            size,
            color: None,
            align: Align::Left,
            baseline: Baseline::Alphabetic,
            halo: 0.0,
        }
    }

    pub fn color(self, color: ColorU8) -> TextStyle {
        TextStyle {
            color: Some(color),
            ..self
        }
    }

    pub fn align(self, align: Align) -> TextStyle {
        TextStyle { align, ..self }
    }

    pub fn baseline(self, baseline: Baseline) -> TextStyle {
        TextStyle { baseline, ..self }
    }

    pub fn halo(self, halo: f32) -> TextStyle {
        TextStyle { halo, ..self }
    }
}

/// Advance width of `text` at `size` CSS pixels in the embedded font
/// (0 if the font could not be read).
pub fn text_width(text: &str, size: f32) -> f32 {
    Font::embedded().map_or(0.0, |f| f.width(text, size))
}

/// The smallest label a page shows, in CSS pixels: every figure's text is
/// at least this large (checked over every golden case by
/// [`smallest_text_drawn`]).
pub const MIN_TEXT_PX: f32 = 12.0;

thread_local! {
    /// While [`smallest_text_drawn`] runs: the smallest size drawn so far.
    static SMALLEST: Cell<Option<f32>> = const { Cell::new(None) };
}

/// Runs `draw` and returns its result with the smallest font size (CSS
/// pixels) [`draw_text`] drew on this thread meanwhile, `None` if it drew
/// no text. For tests that hold every label to [`MIN_TEXT_PX`]; calls nest.
///
/// ```
/// use springs_widgets::canvas::{draw_text, smallest_text_drawn, Canvas, Dpr, TextStyle};
/// let mut c = Canvas::new(80, 30, Dpr::ONE);
/// let ((), smallest) = smallest_text_drawn(|| {
///     draw_text(&mut c, "big", (2.0, 20.0), &TextStyle::new(14.0));
///     draw_text(&mut c, "small", (40.0, 20.0), &TextStyle::new(9.0));
/// });
/// assert_eq!(smallest, Some(9.0));
/// ```
pub fn smallest_text_drawn<R>(draw: impl FnOnce() -> R) -> (R, Option<f32>) {
    let outer = SMALLEST.replace(Some(f32::INFINITY));
    let r = draw();
    let inner = SMALLEST.replace(outer).filter(|s| s.is_finite());
    if let (Some(o), Some(i)) = (outer, inner) {
        SMALLEST.set(Some(o.min(i)));
    }
    (r, inner)
}

/// Draws one line of text at `at` (CSS pixels) and returns the area it
/// covers, as `(left, top, width, height)` around the cap height and
/// descent; `None` if nothing was drawn.
pub fn draw_text(
    canvas: &mut Canvas,
    text: &str,
    at: (f32, f32),
    style: &TextStyle,
) -> Option<(f32, f32, f32, f32)> {
    let font = Font::embedded()?;
    let width = font.width(text, style.size);
    let x = match style.align {
        Align::Left => at.0,
        Align::Center => at.0 - 0.5 * width,
        Align::Right => at.0 - width,
    };
    let cap = font.cap_height(style.size);
    let y = match style.baseline {
        Baseline::Alphabetic => at.1,
        Baseline::Middle => at.1 + 0.5 * cap,
        Baseline::Top => at.1 + cap,
    };
    // Snap the origin to a device pixel: crisper stems, the same on all
    // targets, and the same pixels wherever a label is drawn.
    let d = canvas.dpr().get();
    let (ox, oy) = ((x * d).round(), (y * d).round());
    let (x, y) = (ox / d, oy / d);
    let color = style.color.unwrap_or(canvas.palette().text);
    // Drawn afresh each time: a memo of drawn labels (tried) made frames
    // faster but let wasm memory creep up under the random-operations test,
    // which holds it flat after warm-up.
    let sprite = draw_sprite(font, text, style, color, canvas.palette().halo, d)?;
    blend_sprite(
        canvas.pixmap_mut(),
        &sprite.pixmap,
        (ox as i64 + sprite.left, oy as i64 + sprite.top),
    );
    if let Some(s) = SMALLEST.get() {
        SMALLEST.set(Some(s.min(style.size)));
    }
    let cap = font.cap_height(style.size);
    let descent = font.descent(style.size);
    Some((x, y - cap, width, cap + descent))
}

/// A label drawn once: its pixels (premultiplied, on transparent) and
/// where their top-left corner sits from the origin, in device pixels.
struct Sprite {
    pixmap: Pixmap,
    left: i64,
    top: i64,
}

/// The label at origin (0, 0), halo first, on a transparent pixmap just
/// large enough.
fn draw_sprite(
    font: &Font,
    text: &str,
    style: &TextStyle,
    color: ColorU8,
    halo_color: ColorU8,
    d: f32,
) -> Option<Sprite> {
    let path = font.path(text, style.size, (0.0, 0.0))?;
    let b = path.bounds();
    let margin = style.halo.max(0.0) + 1.0;
    let left = ((b.left() - margin) * d).floor();
    let top = ((b.top() - margin) * d).floor();
    let w = ((b.right() + margin) * d).ceil() - left;
    let h = ((b.bottom() + margin) * d).ceil() - top;
    let mut pixmap = Pixmap::new(w as u32, h as u32)?;
    let ts = Transform::from_row(d, 0.0, 0.0, d, -left, -top);
    if style.halo > 0.0 {
        let stroke = Stroke {
            width: 2.0 * style.halo,
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        pixmap.stroke_path(&path, &paint(halo_color), &stroke, ts, None);
    }
    pixmap.fill_path(&path, &paint(color), FillRule::Winding, ts, None);
    Some(Sprite {
        pixmap,
        left: left as i64,
        top: top as i64,
    })
}

fn paint(c: ColorU8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(c.red(), c.green(), c.blue(), c.alpha());
    p.anti_alias = true;
    p
}

/// Premultiplied source-over of `src` onto `dst` with its top-left corner
/// at `at` (device pixels), clipped to `dst`: `out = s + d·(1 − αₛ)`.
fn blend_sprite(dst: &mut Pixmap, src: &Pixmap, at: (i64, i64)) {
    let (dw, dh) = (i64::from(dst.width()), i64::from(dst.height()));
    let (sw, sh) = (i64::from(src.width()), i64::from(src.height()));
    let (x0, x1) = (at.0.max(0), (at.0 + sw).min(dw));
    let (y0, y1) = (at.1.max(0), (at.1 + sh).min(dh));
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let (s, dd) = (src.data(), dst.data_mut());
    for y in y0..y1 {
        let srow = ((y - at.1) * sw + (x0 - at.0)) as usize * 4;
        let drow = (y * dw + x0) as usize * 4;
        let n = (x1 - x0) as usize * 4;
        for (p, q) in s[srow..srow + n]
            .chunks_exact(4)
            .zip(dd[drow..drow + n].chunks_exact_mut(4))
        {
            let a = u32::from(p[3]);
            if a == 0 {
                continue;
            }
            let keep = 255 - a;
            for c in 0..4 {
                q[c] = (u32::from(p[c]) + super::segment::div255(u32::from(q[c]) * keep)) as u8;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chapter_symbols_are_covered() {
        let f = Font::embedded().expect("embedded font parses");
        let greek: String = ('α'..='ω').chain('Α'..='Ρ').chain('Σ'..='Ω').collect();
        assert!(f.covers(&greek));
        assert!(f.covers("σρ′λΩ‖×≈→ ₀₁₂₃₄₅₆₇₈₉ ⁰¹²³⁴⁵⁶⁷⁸⁹⁻ ᵀ ᵢ ⱼ r̄ ŷ x̂ ⊞ ⊟ Δ ≤ ≥ − · …"));
        assert!(!f.covers("漢"));
    }

    #[test]
    fn math_markup_slants_letters_only_and_takes_no_room() {
        let f = Font::embedded().unwrap();
        assert_eq!(f.width("$e$ = 35$σ$", 12.0), f.width("e = 35σ", 12.0));
        let flags: Vec<bool> = spans("$eΩ2σ$x").map(|(_, s)| s).collect();
        assert_eq!(flags, [true, false, false, true, false]);
        let upright = f.path("e", 100.0, (0.0, 0.0)).unwrap().bounds();
        let slanted = f.path("$e$", 100.0, (0.0, 0.0)).unwrap().bounds();
        assert!(slanted.right() > upright.right() + 5.0);
    }

    #[test]
    fn kerning_tightens_known_pairs() {
        let f = Font::embedded().unwrap();
        let sum = f.width("A", 100.0) + f.width("V", 100.0);
        assert!(f.width("AV", 100.0) < sum);
    }

    #[test]
    fn missing_glyphs_and_bad_sizes_do_not_panic() {
        let f = Font::embedded().unwrap();
        assert!(f.path("漢字", 12.0, (0.0, 0.0)).is_some()); // replacement glyphs
        assert!(f.path("abc", f32::NAN, (0.0, 0.0)).is_none());
        assert!(f.path("   ", 12.0, (0.0, 0.0)).is_none());
        assert_eq!(f.width("", 12.0), 0.0);
    }
}
