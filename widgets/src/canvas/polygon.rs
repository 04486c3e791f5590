//! Small filled polygons with an outline ring (pose glyphs, landmark
//! diamonds), rasterized here rather than by tiny-skia: w15.1 draws one per
//! pose and landmark every frame, and tiny-skia's stroke (the ring) plus
//! fill cost a fifth of a 1916 × 914 frame in Chromium (profiled). With
//! the signed distance `s` from a pixel centre to the outline (negative
//! inside: the nearest edge's distance, signed by a crossing test), the box
//! filter gives
//!
//! ```text
//! fill coverage  = clamp(½ − s, 0, 1)
//! ring coverage  = clamp(r + ½ − |s|, 0, min(1, 2r))   (a stroke r each side)
//! ```
//!
//! blended ring first, then fill, source-over in premultiplied bytes with
//! integer rounding, as `segment.rs` blends capsules (only `+ − × ÷ √`, so
//! native and wasm32 agree bit for bit). Corners come out slightly rounded,
//! as a round-joined stroke's do.
//!
//! ```
//! use springs_widgets::canvas::{Canvas, Dpr, LIGHT};
//! let mut c = Canvas::new(30, 30, Dpr::ONE);
//! c.clear(LIGHT.background);
//! let square = [(5.0, 5.0), (25.0, 5.0), (25.0, 25.0), (5.0, 25.0)];
//! c.outlined_polygon(&square, LIGHT.text, LIGHT.halo, 1.0);
//! let px = |x: u32, y: u32| c.pixmap().pixel(x, y).unwrap().red();
//! assert_eq!(px(15, 15), LIGHT.text.red()); // inside: full ink
//! assert_eq!(px(1, 1), 255); // far outside: untouched
//! ```

use tiny_skia::{ColorU8, Pixmap};

use super::segment::blend;

/// The most corners a polygon here has (glyphs are 3–4).
const MAX_CORNERS: usize = 8;

/// Blends the polygon `points` (device pixels, either winding) filled with
/// `fill` and ringed by an outline `ring` device pixels wide each side in
/// `outline`. Non-finite points, fewer than 3 or more than 8 draw nothing.
pub(crate) fn fill_outlined_polygon(
    pixmap: &mut Pixmap,
    points: &[(f32, f32)],
    fill: ColorU8,
    outline: ColorU8,
    ring: f32,
) {
    let n = points.len();
    let finite = points.iter().all(|p| p.0.is_finite() && p.1.is_finite());
    if !(3..=MAX_CORNERS).contains(&n) || !finite || !ring.is_finite() {
        return;
    }
    let ring = ring.max(0.0);
    let reach = ring + 0.5;
    let ring_peak = (2.0 * ring).min(1.0);
    // Each edge: its start, unit direction and length.
    let mut edges = [((0.0f32, 0.0f32), (0.0f32, 0.0f32), 0.0f32); MAX_CORNERS];
    for (k, e) in edges.iter_mut().enumerate().take(n) {
        let (p, q) = (points[k], points[(k + 1) % n]);
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let len = (dx * dx + dy * dy).sqrt();
        let u = if len > 1e-6 {
            (dx / len, dy / len)
        } else {
            (1.0, 0.0)
        };
        *e = (p, u, len);
    }
    let (mut lo, mut hi) = (points[0], points[0]);
    for p in &points[1..] {
        lo = (lo.0.min(p.0), lo.1.min(p.1));
        hi = (hi.0.max(p.0), hi.1.max(p.1));
    }
    let (w, h) = (pixmap.width() as i64, pixmap.height() as i64);
    let x0 = ((lo.0 - reach - 1.0).floor() as i64).max(0);
    let x1 = ((hi.0 + reach + 1.0).ceil() as i64).min(w - 1);
    let y0 = ((lo.1 - reach - 1.0).floor() as i64).max(0);
    let y1 = ((hi.1 + reach + 1.0).ceil() as i64).min(h - 1);
    let rgba = |c: ColorU8| {
        [
            u32::from(c.red()),
            u32::from(c.green()),
            u32::from(c.blue()),
            u32::from(c.alpha()),
        ]
    };
    let (fill_src, ring_src) = (rgba(fill), rgba(outline));
    let stride = w as usize * 4;
    let data = pixmap.data_mut();
    for y in y0..=y1 {
        let cy = y as f32 + 0.5;
        // Where the row crosses the outline, once a row (crossing test).
        let mut crossings = [0.0f32; MAX_CORNERS];
        let mut m = 0;
        for &(p, u, len) in &edges[..n] {
            let qy = p.1 + len * u.1;
            if (p.1 > cy) != (qy > cy) {
                crossings[m] = p.0 + (cy - p.1) / (qy - p.1) * (len * u.0);
                m += 1;
            }
        }
        for x in x0..=x1 {
            let cx = x as f32 + 0.5;
            let mut d2 = f32::INFINITY;
            for &(p, u, len) in &edges[..n] {
                let (px, py) = (cx - p.0, cy - p.1);
                let mut t = px * u.0 + py * u.1;
                if t < 0.0 {
                    t = 0.0;
                } else if t > len {
                    t = len;
                }
                let (ex, ey) = (px - t * u.0, py - t * u.1);
                let e2 = ex * ex + ey * ey;
                if e2 < d2 {
                    d2 = e2;
                }
            }
            let mut inside = false;
            for &at in &crossings[..m] {
                if cx < at {
                    inside = !inside;
                }
            }
            let d = d2.sqrt();
            if !inside && d >= reach {
                continue;
            }
            let s = if inside { -d } else { d };
            let i = y as usize * stride + x as usize * 4;
            if ring > 0.0 {
                let mut cov = reach - d;
                if cov > ring_peak {
                    cov = ring_peak;
                }
                if cov > 0.0 {
                    blend(&mut data[i..i + 4], ring_src, (cov * 255.0 + 0.5) as u32);
                }
            }
            let mut cov = 0.5 - s;
            if cov > 1.0 {
                cov = 1.0;
            }
            if cov > 0.0 {
                blend(&mut data[i..i + 4], fill_src, (cov * 255.0 + 0.5) as u32);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::canvas::{draw_outlined, polygon_path, Canvas, Dpr, LIGHT};

    /// Within a third of full ink of tiny-skia's stroke-then-fill of the
    /// same glyph everywhere, and the same ink in total within 5 %.
    #[test]
    fn matches_tiny_skias_outlined_fill_closely() {
        let glyph = [(30.0, 8.0), (12.5, 40.1), (22.0, 30.0), (40.3, 44.0)];
        for ring in [0.0, 1.0, 2.0] {
            let mut ours = Canvas::new(56, 56, Dpr::ONE);
            ours.clear(LIGHT.background);
            ours.outlined_polygon(&glyph, LIGHT.estimate, LIGHT.text, ring);
            let mut theirs = Canvas::new(56, 56, Dpr::ONE);
            theirs.clear(LIGHT.background);
            let path = polygon_path(&glyph).unwrap();
            draw_outlined(&mut theirs, &path, LIGHT.estimate, LIGHT.text, ring);
            let ink =
                |c: &Canvas| -> f64 { c.pixmap().data().iter().map(|&b| f64::from(255 - b)).sum() };
            let (i, j) = (ink(&ours), ink(&theirs));
            assert!(
                (i - j).abs() <= 0.05 * j,
                "ring {ring}: ink {i} against {j}"
            );
            let worst = ours
                .pixmap()
                .data()
                .iter()
                .zip(theirs.pixmap().data())
                .map(|(p, q)| p.abs_diff(*q))
                .max()
                .unwrap();
            assert!(worst <= 85, "ring {ring}: a pixel off by {worst}");
        }
    }

    #[test]
    fn bad_polygons_draw_nothing() {
        let mut c = Canvas::new(8, 8, Dpr::ONE);
        c.outlined_polygon(&[(0.0, 0.0), (4.0, 4.0)], LIGHT.text, LIGHT.halo, 1.0);
        c.outlined_polygon(
            &[(0.0, 0.0), (f32::NAN, 4.0), (4.0, 0.0)],
            LIGHT.text,
            LIGHT.halo,
            1.0,
        );
        assert!(c.pixmap().data().iter().all(|&b| b == 0));
        // Huge coordinates: clamped to the pixmap, no panic.
        let huge = [(-1e30, 0.0), (1e30, 4.0), (4.0, 1e30)];
        c.outlined_polygon(&huge, LIGHT.text, LIGHT.halo, 1.0);
    }
}
