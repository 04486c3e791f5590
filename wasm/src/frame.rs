//! The last picture a figure drew, as JavaScript reads it: the size it was
//! drawn at (hit tests map CSS pixels through it) and its straight-alpha
//! RGBA pixels, which `ImageData` views in wasm memory.
//!
//! Every figure struct holds a [`Frame`], checks its canvas with
//! [`FrameSize::new`] (or lets its widget check it: w15.1 and a reader's
//! file), and gets its exported `render`, `pixels_ptr` and `pixels_len`
//! from [`canvas_api!`].

use springs_widgets::canvas::MAX_SIDE_PX;
use springs_widgets::into_straight_rgba;
use tiny_skia::Pixmap;

use crate::error::{in_range, FigureError};

/// A canvas a renderer accepts: `1..=4096` device pixels a side, and a
/// device-pixel ratio within `[0.25, 8]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FrameSize {
    pub width: u32,
    pub height: u32,
    pub dpr: f32,
}

impl FrameSize {
    pub fn new(width: u32, height: u32, dpr: f64) -> Result<FrameSize, FigureError> {
        if !(1..=MAX_SIDE_PX).contains(&width) || !(1..=MAX_SIDE_PX).contains(&height) {
            return Err(FigureError::new(format!(
                "canvas must be between 1 and {MAX_SIDE_PX} device pixels on each side, got {width} × {height}"
            )));
        }
        let dpr = in_range("devicePixelRatio", dpr, 0.25, 8.0, "")? as f32;
        Ok(FrameSize { width, height, dpr })
    }
}

/// The pixels of the last render and the size they were drawn at.
#[derive(Clone, Debug)]
pub(crate) struct Frame {
    size: FrameSize,
    pixels: Vec<u8>,
}

impl Default for Frame {
    /// Nothing drawn yet: no pixels, and hit tests see a 1 × 1 canvas.
    fn default() -> Frame {
        Frame {
            size: FrameSize {
                width: 1,
                height: 1,
                dpr: 1.0,
            },
            pixels: Vec::new(),
        }
    }
}

impl Frame {
    /// Keeps `pixmap` (premultiplied, drawn at a checked `dpr`) as straight
    /// alpha, in its own buffer; its size is the pixmap's.
    pub fn store(&mut self, pixmap: Pixmap, dpr: f32) {
        self.size = FrameSize {
            width: pixmap.width(),
            height: pixmap.height(),
            dpr,
        };
        self.pixels = into_straight_rgba(pixmap);
    }

    pub fn size(&self) -> FrameSize {
        self.size
    }

    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }
}

/// The exported `render`, `pixels_ptr` and `pixels_len` of a figure struct
/// that has a `frame: Frame` field and a
/// `try_render(&mut self, u32, u32, f64) -> Result<(), FigureError>`.
macro_rules! canvas_api {
    ($figure:ident) => {
        #[wasm_bindgen::prelude::wasm_bindgen]
        impl $figure {
            /// Draws into the pixel buffer: `width × height` device pixels
            /// at `dpr` (whole numbers of pixels; a bad size throws).
            pub fn render(
                &mut self,
                width: f64,
                height: f64,
                dpr: f64,
            ) -> Result<(), wasm_bindgen::JsError> {
                let width = $crate::error::side("width", width).map_err($crate::error::js)?;
                let height = $crate::error::side("height", height).map_err($crate::error::js)?;
                self.try_render(width, height, dpr)
                    .map_err($crate::error::js)
            }

            /// Where the straight-alpha RGBA pixels of the last render start
            /// in wasm memory.
            pub fn pixels_ptr(&self) -> *const u8 {
                self.frame.pixels().as_ptr()
            }

            /// The pixels' length in bytes: 4 × width × height of the last
            /// render.
            pub fn pixels_len(&self) -> usize {
                self.frame.pixels().len()
            }
        }
    };
}
pub(crate) use canvas_api;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_size_outside_the_canvas_limits_is_refused_with_both_sides() {
        let e = FrameSize::new(5000, 10, 1.0).unwrap_err();
        assert_eq!(
            e.message(),
            "canvas must be between 1 and 4096 device pixels on each side, got 5000 × 10"
        );
        assert!(FrameSize::new(10, 0, 1.0).is_err());
        assert!(FrameSize::new(4096, 4096, 8.0).is_ok());
    }

    #[test]
    fn a_pixel_ratio_must_be_finite_and_sane() {
        for dpr in [f64::NAN, f64::INFINITY, 0.0, 9.0] {
            let e = FrameSize::new(10, 10, dpr).unwrap_err();
            assert!(e
                .message()
                .starts_with("devicePixelRatio must be between 0.25 and 8"));
        }
    }

    #[test]
    fn a_stored_frame_is_straight_alpha_at_its_size() {
        let mut pixmap = Pixmap::new(2, 1).unwrap();
        pixmap.fill(tiny_skia::Color::from_rgba8(255, 255, 255, 128));
        let mut frame = Frame::default();
        assert!(frame.pixels().is_empty());
        frame.store(pixmap, 2.0);
        assert_eq!(frame.pixels(), &[255, 255, 255, 128, 255, 255, 255, 128]);
        assert_eq!(frame.size(), FrameSize::new(2, 1, 2.0).unwrap());
    }
}
