//! Round-capped straight lines ("capsules"), rasterized here rather than
//! by tiny-skia: w15.1 draws a few hundred thin springs a frame, and
//! tiny-skia's general pipeline spends most of a frame on them (three or
//! four coverage runs per scanline of a thin line, each a pipeline call;
//! 60 % of a 1916 × 914 frame in Chromium, profiled). A capsule's coverage
//! has a closed form instead. For a pixel centre `p`, the distance to the
//! segment `ab` is
//!
//! ```text
//! t = clamp((p − a)·u, 0, L),   d = ‖p − (a + t·u)‖     (u = (b − a)/L)
//! ```
//!
//! and the coverage of a line of half-width `r` is the box filter's
//! `clamp(r + ½ − d, 0, min(1, 2r))` (so a line thinner than a pixel is
//! drawn fainter, not wider). Each row is visited only over the span where
//! `d ≤ r + ½` — the capsule is convex, so that span is the hull of its two
//! end discs and its middle band on the row — and blended source-over in
//! premultiplied bytes with integer rounding, so native and wasm32 agree
//! bit for bit (only `+ − × ÷ √`, each correctly rounded in IEEE f32).
//!
//! ```
//! use springs_widgets::canvas::{Canvas, Dpr, LIGHT};
//! let mut c = Canvas::new(40, 20, Dpr::ONE);
//! c.clear(LIGHT.background);
//! c.segment((5.0, 10.0), (35.0, 10.0), 2.0, LIGHT.text);
//! let px = |x: u32, y: u32| c.pixmap().pixel(x, y).unwrap().red();
//! assert_eq!(px(20, 9), LIGHT.text.red()); // on the line: full ink
//! assert_eq!(px(20, 2), 255); // far off it: untouched
//! ```

use tiny_skia::{ColorU8, Pixmap};

/// Blends a round-capped segment from `a` to `b` (device pixels) of width
/// `width` (device pixels) in `color` into `pixmap`. Non-finite input or a
/// non-positive width draws nothing.
pub(crate) fn fill_capsule(
    pixmap: &mut Pixmap,
    a: (f32, f32),
    b: (f32, f32),
    width: f32,
    color: ColorU8,
) {
    let rows = (0, i64::from(pixmap.height()));
    fill_capsule_rows(pixmap, Capsule { a, b, width, color }, rows);
}

/// A capsule to blend: ends `a`, `b` and `width` in device pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Capsule {
    pub a: (f32, f32),
    pub b: (f32, f32),
    pub width: f32,
    pub color: ColorU8,
}

/// Rows a band of [`fill_capsules`] spans: 32 rows of a 1916-pixel frame
/// are 245 KB, which stay in a core's cache (and its TLB's reach) while
/// every capsule crossing them is blended.
const BAND_ROWS: i64 = 32;

/// [`fill_capsule`] for each capsule in turn, blended band of rows by band
/// of rows: every capsule's part in rows 0–31, then in rows 32–63, and so
/// on. A pixel sees the same capsules in the same order, each blended from
/// the same per-row arithmetic, so the bytes equal drawing the capsules one
/// after another (tested); but a long capsule drawn whole touches one row of
/// a 7 MB frame after another, each a fresh cache line and page (a steep
/// spring at 1916 px is 7.5 KB per row), and loads of the destination were
/// a third of the capsules' samples (perf, natively). Banded, each band is
/// fetched once. Measured on w15.1's 231 springs at 1916 × 914: a few per
/// cent in wasm (Node and Chromium, interleaved with the unbanded build),
/// within the noise natively.
pub(crate) fn fill_capsules(pixmap: &mut Pixmap, capsules: &[Capsule]) {
    let h = i64::from(pixmap.height());
    // Each capsule's rows, once (what `fill_capsule_rows` would visit).
    let mut lo = i64::MAX;
    let mut hi = i64::MIN;
    for c in capsules {
        let reach = 0.5 * c.width + 0.5;
        let y0 = (c.a.1.min(c.b.1) - reach).floor();
        let y1 = (c.a.1.max(c.b.1) + reach).ceil();
        if y0.is_finite() && y1.is_finite() {
            lo = lo.min((y0 as i64).max(0));
            hi = hi.max((y1 as i64).saturating_add(1).min(h));
        }
    }
    let mut top = lo.max(0);
    while top < hi {
        let band = (top, (top + BAND_ROWS).min(h));
        for &c in capsules {
            fill_capsule_rows(pixmap, c, band);
        }
        top = band.1;
    }
}

/// [`fill_capsule`]'s rows `y` with `rows.0 ≤ y < rows.1` only.
fn fill_capsule_rows(pixmap: &mut Pixmap, c: Capsule, rows: (i64, i64)) {
    let Capsule { a, b, width, color } = c;
    let finite = [a.0, a.1, b.0, b.1, width].iter().all(|v| v.is_finite());
    if !finite || width <= 0.0 || color.alpha() == 0 {
        return;
    }
    let r = 0.5 * width;
    let reach = r + 0.5;
    let peak = width.min(1.0);
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = (dx * dx + dy * dy).sqrt();
    let (ux, uy) = if len > 1e-6 {
        (dx / len, dy / len)
    } else {
        (1.0, 0.0)
    };
    let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
    let y0 = ((a.1.min(b.1) - reach).floor() as i64).max(0).max(rows.0);
    let y1 = ((a.1.max(b.1) + reach).ceil() as i64)
        .min(h - 1)
        .min(rows.1 - 1);
    let stride = w as usize * 4;
    let src = [
        u32::from(color.red()),
        u32::from(color.green()),
        u32::from(color.blue()),
        u32::from(color.alpha()),
    ];
    let g = Geometry {
        a,
        u: (ux, uy),
        len,
        reach,
    };
    let data = pixmap.data_mut();
    for y in y0..=y1 {
        let cy = y as f32 + 0.5;
        let Some((xl, xr)) = row_span(a, b, (ux, uy), len, reach, cy) else {
            continue;
        };
        let x0 = ((xl - 0.5).floor() as i64).max(0);
        let x1 = ((xr - 0.5).ceil() as i64).min(w - 1);
        if x0 > x1 {
            continue;
        }
        let row = y as usize * stride;
        let span = &mut data[row + x0 as usize * 4..row + (x1 as usize + 1) * 4];
        // Every pixel of the span is blended, with no branch on its
        // coverage (at a line's edges such branches go either way and
        // mispredict): coverage 0 blends to the same bytes (div255 of
        // 255·c is c), and full coverage of an opaque colour to the
        // colour. Plain comparisons rather than clamp(): the figures' wasm
        // is built at opt-level "z", where clamp stays a call in this loop.
        let py = cy - a.1;
        for (k, px) in span.chunks_exact_mut(4).enumerate() {
            let cov = g.coverage(x0 + k as i64, py);
            let cov = if cov > peak { peak } else { cov };
            let cov = if cov > 0.0 { cov } else { 0.0 };
            blend(px, src, (cov * 255.0 + 0.5) as u32);
        }
    }
}

/// A capsule's geometry, for its coverage pixel by pixel.
#[derive(Clone, Copy)]
struct Geometry {
    a: (f32, f32),
    u: (f32, f32),
    len: f32,
    reach: f32,
}

impl Geometry {
    /// The coverage before clamping, `reach − d`, of the pixel in column
    /// `x` of the row `py` below the first end.
    #[inline(always)]
    fn coverage(&self, x: i64, py: f32) -> f32 {
        let Geometry {
            a,
            u: (ux, uy),
            len,
            reach,
        } = *self;
        let px = x as f32 + 0.5 - a.0;
        let t = px * ux + py * uy;
        // Beside the segment the distance is the perpendicular one,
        // linear in x; only past an end is it a square root.
        let d = if t > 0.0 && t < len {
            let cross = px * uy - py * ux;
            if cross < 0.0 {
                -cross
            } else {
                cross
            }
        } else {
            let t = if t > 0.0 { len } else { 0.0 };
            let (ex, ey) = (px - t * ux, py - t * uy);
            (ex * ex + ey * ey).sqrt()
        };
        reach - d
    }
}

/// Premultiplied source-over of the straight colour `src` at coverage
/// `cov8` (0–255): `dst = src·α + dst·(1 − α)`, α = alpha·coverage, each
/// product rounded as [`div255`] rounds it. Two channels per multiply
/// (red and blue, green and alpha, in 16-bit lanes of a `u32`): the same
/// bytes as channel by channel, with half the multiplies.
#[inline(always)]
pub(super) fn blend(dst: &mut [u8], src: [u32; 4], cov8: u32) {
    let alpha = div255(src[3] * cov8);
    let keep = 255 - alpha;
    if let [r, g, b, a] = dst {
        let ink = div255_lanes((src[0] | (src[2] << 16)) * alpha)
            + div255_lanes((u32::from(*r) | (u32::from(*b) << 16)) * keep);
        let rest = div255_lanes((src[1] | (255 << 16)) * alpha)
            + div255_lanes((u32::from(*g) | (u32::from(*a) << 16)) * keep);
        (*r, *b) = (ink as u8, (ink >> 16) as u8);
        (*g, *a) = (rest as u8, (rest >> 16) as u8);
    }
}

/// [`div255`] in each 16-bit lane of `v` (each lane ≤ 255²).
#[inline(always)]
fn div255_lanes(v: u32) -> u32 {
    let t = v + 0x0080_0080;
    ((t + ((t >> 8) & 0x00FF_00FF)) >> 8) & 0x00FF_00FF
}

/// `round(v / 255)` for `v ≤ 255²`.
#[inline(always)]
pub(super) fn div255(v: u32) -> u32 {
    (v + 128 + ((v + 128) >> 8)) >> 8
}

/// The x-interval of pixel centres on the row `cy` within `reach` of the
/// segment: the hull of the two end discs' chords and the middle band's.
fn row_span(
    a: (f32, f32),
    b: (f32, f32),
    (ux, uy): (f32, f32),
    len: f32,
    reach: f32,
    cy: f32,
) -> Option<(f32, f32)> {
    let mut lo = f32::INFINITY;
    let mut hi = f32::NEG_INFINITY;
    for c in [a, b] {
        let h = cy - c.1;
        if h.abs() <= reach {
            let half = (reach * reach - h * h).sqrt();
            lo = lo.min(c.0 - half);
            hi = hi.max(c.0 + half);
        }
    }
    // The band: 0 ≤ (p − a)·u ≤ len and |(p − a)×u| ≤ reach, both linear in x.
    let h = cy - a.1;
    let mut band = (f32::NEG_INFINITY, f32::INFINITY);
    for (k, c, lo_v, hi_v) in [(ux, uy * h, 0.0, len), (-uy, ux * h, -reach, reach)] {
        // lo_v ≤ k·(x − a.x) + c ≤ hi_v
        if k.abs() < 1e-6 {
            if c < lo_v || c > hi_v {
                band = (1.0, 0.0);
                break;
            }
        } else {
            let (p, q) = ((lo_v - c) / k, (hi_v - c) / k);
            band = (band.0.max(p.min(q) + a.0), band.1.min(p.max(q) + a.0));
        }
    }
    if band.0 <= band.1 {
        lo = lo.min(band.0);
        hi = hi.max(band.1);
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::{line_path, Canvas, Dpr, Pen, LIGHT};

    fn ink(p: &Pixmap) -> u64 {
        p.data()
            .chunks_exact(4)
            .map(|px| u64::from(255 - px[0]))
            .sum()
    }

    /// The ink laid down is the capsule's area, `w·L + π(w/2)²`, within 3 %
    /// (tiny-skia's own stroke, for comparison, is printed: it draws lines
    /// under a pixel wide as hairlines, fainter), and no pixel differs from
    /// tiny-skia's stroke of the same segment by more than a third of full
    /// ink, at several widths and angles.
    #[test]
    fn lays_down_the_capsules_area_and_matches_tiny_skia_closely() {
        let segments = [
            ((4.3, 5.1), (57.8, 41.6)),
            ((10.0, 30.0), (60.0, 30.0)),
            ((30.5, 3.0), (31.0, 60.0)),
        ];
        for (a, b) in segments {
            for width in [0.6_f32, 1.5, 3.0, 6.0] {
                let mut ours = Canvas::new(64, 64, Dpr::ONE);
                ours.clear(LIGHT.background);
                ours.segment(a, b, width, crate::canvas::okabe_ito::BLACK);
                let mut theirs = Canvas::new(64, 64, Dpr::ONE);
                theirs.clear(LIGHT.background);
                let pen = Pen::new(crate::canvas::okabe_ito::BLACK, width);
                theirs.stroke(&line_path(a, b).unwrap(), &pen);
                let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
                let r = 0.5 * width;
                let area = f64::from(width * len + std::f32::consts::PI * r * r) * 255.0;
                let (i, j) = (ink(ours.pixmap()) as f64, ink(theirs.pixmap()) as f64);
                println!("{a:?}–{b:?} w {width}: ink {i} (area {area:.0}, tiny-skia {j})");
                assert!(
                    (i - area).abs() <= 0.03 * area,
                    "{a:?}–{b:?} w {width}: ink {i}, area {area:.0}"
                );
                if width >= 1.0 {
                    let worst = ours
                        .pixmap()
                        .data()
                        .iter()
                        .zip(theirs.pixmap().data())
                        .map(|(p, q)| p.abs_diff(*q))
                        .max()
                        .unwrap();
                    assert!(worst <= 85, "{a:?}–{b:?} w {width}: a pixel off by {worst}");
                }
            }
        }
    }

    /// Capsules of every width, angle, opacity and length, some past the
    /// pixmap's edges, on a background with some texture (so that a blend
    /// out of order would show).
    fn capsules() -> Vec<Capsule> {
        let mut out = Vec::new();
        let mut k = 0u32;
        let mut next = || {
            // A fixed sequence (Weyl), not a random one: the test is the same every run.
            k = k.wrapping_add(0x9E37_79B9);
            (k >> 8) as f32 / (1u32 << 24) as f32
        };
        for i in 0..120 {
            let a = (next() * 340.0 - 20.0, next() * 240.0 - 20.0);
            let b = if i % 5 == 0 {
                (a.0 + next() * 6.0, a.1 + 150.0 * next())
            } else {
                (next() * 340.0 - 20.0, next() * 240.0 - 20.0)
            };
            let width = 0.3 + 9.0 * next() * next();
            let alpha = if i % 3 == 0 {
                255
            } else {
                (40.0 + 215.0 * next()) as u8
            };
            let color =
                ColorU8::from_rgba((255.0 * next()) as u8, 90, (255.0 * next()) as u8, alpha);
            out.push(Capsule { a, b, width, color });
        }
        out
    }

    fn textured(w: u32, h: u32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        for (i, px) in p.data_mut().chunks_exact_mut(4).enumerate() {
            let v = (i * 7 % 251) as u8;
            px.copy_from_slice(&[v, 255 - v, v / 2, 255]);
        }
        p
    }

    /// Bands change the order in which rows are visited, never what a
    /// pixel receives: the bytes equal one capsule after another.
    #[test]
    fn banded_capsules_equal_one_by_one() {
        let list = capsules();
        let (mut banded, mut one_by_one) = (textured(300, 200), textured(300, 200));
        fill_capsules(&mut banded, &list);
        for c in &list {
            fill_capsule(&mut one_by_one, c.a, c.b, c.width, c.color);
        }
        assert!(banded == one_by_one);
    }

    /// The coverage of every pixel measured with the branches on coverage
    /// that the branch-free loop leaves out: the same bytes.
    fn reference(pixmap: &mut Pixmap, c: Capsule) {
        let Capsule { a, b, width, color } = c;
        let (r, peak) = (0.5 * width, width.min(1.0));
        let reach = r + 0.5;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let (ux, uy) = if len > 1e-6 {
            (dx / len, dy / len)
        } else {
            (1.0, 0.0)
        };
        let src = [color.red(), color.green(), color.blue(), color.alpha()].map(u32::from);
        let w = pixmap.width() as usize;
        for (i, px) in pixmap.data_mut().chunks_exact_mut(4).enumerate() {
            let (x, y) = ((i % w) as f32 + 0.5 - a.0, (i / w) as f32 + 0.5 - a.1);
            let t = x * ux + y * uy;
            let d = if t > 0.0 && t < len {
                (x * uy - y * ux).abs()
            } else {
                let t = if t > 0.0 { len } else { 0.0 };
                let (ex, ey) = (x - t * ux, y - t * uy);
                (ex * ex + ey * ey).sqrt()
            };
            let cov = (reach - d).min(peak);
            if cov > 0.0 {
                blend(px, src, (cov * 255.0 + 0.5) as u32);
            }
        }
    }

    #[test]
    fn blending_every_pixel_of_a_span_equals_skipping_uncovered_ones() {
        for c in capsules() {
            let (mut ours, mut theirs) = (textured(300, 200), textured(300, 200));
            fill_capsule(&mut ours, c.a, c.b, c.width, c.color);
            reference(&mut theirs, c);
            assert!(ours == theirs, "{c:?}");
        }
    }

    #[test]
    fn degenerate_and_outside_segments_do_not_panic() {
        let mut c = Canvas::new(8, 8, Dpr::ONE);
        c.clear(LIGHT.background);
        c.segment((3.0, 3.0), (3.0, 3.0), 2.0, LIGHT.text); // a dot
        c.segment((-50.0, -50.0), (-40.0, 90.0), 4.0, LIGHT.text);
        c.segment((f32::NAN, 0.0), (4.0, 4.0), 1.0, LIGHT.text);
        c.segment((0.0, 0.0), (4.0, 4.0), -1.0, LIGHT.text);
        c.segment((1e30, 0.0), (-1e30, 4.0), 1.0, LIGHT.text);
        assert!(c.pixmap().pixel(3, 3).unwrap().red() < 128);
    }

    #[test]
    fn translucent_ink_blends_over_what_is_there() {
        let mut c = Canvas::new(20, 5, Dpr::ONE);
        c.clear(LIGHT.background);
        let half = crate::canvas::with_opacity(ColorU8::from_rgba(0, 0, 0, 255), 0.5);
        c.segment((0.0, 2.5), (20.0, 2.5), 5.0, half);
        let p = c.pixmap().pixel(10, 2).unwrap();
        assert_eq!((p.red(), p.alpha()), (127, 255));
    }
}
