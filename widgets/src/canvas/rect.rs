//! Axis-aligned rectangles, rasterized here rather than by tiny-skia: the
//! matrices of w15.2 are a thousand small blocks a frame, the bars of w15.3
//! and every legend swatch are rectangles, and tiny-skia fills a rectangle
//! at a fractional position through its general path pipeline (a fifth of
//! a w15.2 frame, profiled). A rectangle's coverage has a closed form: a
//! pixel `[i, i+1) × [j, j+1)` is covered by the rectangle
//! `[x0, x1) × [y0, y1)` over the area
//!
//! ```text
//! cov = overlap(i) · overlap(j),   overlap(i) = clamp(min(x1, i+1) − max(x0, i), 0, 1)
//! ```
//!
//! (the box filter, exact), blended source-over in premultiplied bytes with
//! the capsules' integer rounding, so native and wasm32 agree bit for bit.
//!
//! ```
//! use springs_widgets::canvas::{Area, Canvas, Dpr, LIGHT};
//! let mut c = Canvas::new(20, 10, Dpr::ONE);
//! c.clear(LIGHT.background);
//! c.fill_rect(Area::new(2.0, 2.0, 10.5, 4.0), LIGHT.text);
//! let px = |x: u32, y: u32| c.pixmap().pixel(x, y).unwrap().red();
//! assert_eq!(px(5, 3), LIGHT.text.red()); // inside: full ink
//! assert!(px(12, 3) > LIGHT.text.red() && px(12, 3) < 255); // half a pixel
//! assert_eq!(px(15, 3), 255); // outside: untouched
//! ```

use tiny_skia::{ColorU8, Pixmap};

use super::segment::blend;

/// Blends the rectangle `[x0, x1) × [y0, y1)` (device pixels) in `color`
/// into `pixmap`, clipped to it (an infinite side reaches the edge). NaN
/// or empty rectangles draw nothing.
pub(crate) fn fill_rect_px(
    pixmap: &mut Pixmap,
    (x0, y0, x1, y1): (f32, f32, f32, f32),
    color: ColorU8,
) {
    // (`max` and `min` pass NaN over, so it is refused first.)
    if [x0, y0, x1, y1].iter().any(|v| v.is_nan()) || color.alpha() == 0 {
        return;
    }
    let (w, h) = (pixmap.width() as f32, pixmap.height() as f32);
    let (x0, x1) = (x0.max(0.0), x1.min(w));
    let (y0, y1) = (y0.max(0.0), y1.min(h));
    if !(x0 < x1 && y0 < y1) {
        return;
    }
    let src = [
        u32::from(color.red()),
        u32::from(color.green()),
        u32::from(color.blue()),
        u32::from(color.alpha()),
    ];
    let overlap = |lo: f32, hi: f32, i: usize| {
        let i = i as f32;
        let o = hi.min(i + 1.0) - lo.max(i);
        if o > 1.0 {
            1.0
        } else if o > 0.0 {
            o
        } else {
            0.0
        }
    };
    let cov8 = |cov: f32| (cov * 255.0 + 0.5) as u32;
    // Columns: a partial one each side, whole ones between (which a row
    // fully inside fills with the colour's bytes when it is opaque).
    let (i0, i1) = (x0.floor() as usize, x1.ceil() as usize);
    let (inner0, inner1) = ((x0.ceil() as usize).min(i1), (x1.floor() as usize).max(i0));
    let (j0, j1) = (y0.floor() as usize, y1.ceil() as usize);
    let bytes = [color.red(), color.green(), color.blue(), color.alpha()];
    let stride = pixmap.width() as usize * 4;
    let data = pixmap.data_mut();
    for j in j0..j1 {
        let cy = overlap(y0, y1, j);
        let row = &mut data[j * stride..(j + 1) * stride];
        let edge_columns = (i0..inner0).chain(inner1.max(inner0)..i1);
        for i in edge_columns {
            let cov = overlap(x0, x1, i) * cy;
            blend(&mut row[i * 4..i * 4 + 4], src, cov8(cov));
        }
        let inner = &mut row[inner0 * 4..inner1.max(inner0) * 4];
        if cy >= 1.0 && color.alpha() == 255 {
            for px in inner.chunks_exact_mut(4) {
                px.copy_from_slice(&bytes);
            }
        } else {
            let c = cov8(cy);
            for px in inner.chunks_exact_mut(4) {
                blend(px, src, c);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn white(w: u32, h: u32) -> Pixmap {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(tiny_skia::Color::WHITE);
        p
    }

    #[test]
    fn whole_pixels_are_filled_exactly_and_edges_by_their_area() {
        let mut p = white(8, 4);
        let black = ColorU8::from_rgba(0, 0, 0, 255);
        fill_rect_px(&mut p, (1.0, 1.0, 3.0, 2.0), black);
        assert_eq!(p.pixel(1, 1).unwrap().red(), 0);
        assert_eq!(p.pixel(2, 1).unwrap().red(), 0);
        assert_eq!(p.pixel(3, 1).unwrap().red(), 255);
        assert_eq!(p.pixel(1, 2).unwrap().red(), 255);
        // A quarter of a pixel: three quarters of the white stays.
        fill_rect_px(&mut p, (5.5, 2.5, 6.0, 3.0), black);
        assert_eq!(p.pixel(5, 2).unwrap().red(), 191);
    }

    #[test]
    fn bad_rectangles_draw_nothing_and_do_not_panic() {
        let mut p = white(4, 4);
        let before = p.clone();
        let c = ColorU8::from_rgba(0, 0, 0, 255);
        for r in [
            (f32::NAN, 0.0, 2.0, 2.0),
            (0.0, 0.0, f32::INFINITY, f32::NAN),
            (3.0, 0.0, 1.0, 2.0),
            (-9.0, -9.0, -1.0, -1.0),
            (5.0, 5.0, 9.0, 9.0),
        ] {
            fill_rect_px(&mut p, r, c);
        }
        assert!(p == before);
        // Infinite extents are clipped, not refused.
        fill_rect_px(&mut p, (f32::NEG_INFINITY, 0.0, f32::INFINITY, 1.0), c);
        assert_eq!(p.pixel(3, 0).unwrap().red(), 0);
    }
}
