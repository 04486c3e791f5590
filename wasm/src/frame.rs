//! The last picture a figure drew, as JavaScript reads it: straight-alpha
//! RGBA pixels, which `ImageData` views in wasm memory. The figure in
//! springs-widgets checks the canvas and keeps its size for hit tests; the
//! skin keeps only the pixels.
//!
//! Every figure struct holds a [`Frame`] beside its `figure` and gets its
//! exported `render`, `pixels_ptr` and `pixels_len` from [`canvas_api!`].

use springs_widgets::into_straight_rgba;
use tiny_skia::Pixmap;

/// The pixels of the last render: empty until the first.
#[derive(Clone, Debug, Default)]
pub(crate) struct Frame {
    pixels: Vec<u8>,
}

impl Frame {
    /// Keeps `pixmap` (premultiplied) as straight alpha, in its own buffer.
    pub fn store(&mut self, pixmap: Pixmap) {
        self.pixels = into_straight_rgba(pixmap);
    }

    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }
}

/// The exported `render`, `set_theme`, `pixels_ptr` and `pixels_len` of a
/// figure struct with a `frame: Frame` field and a `figure` whose
/// `render(u32, u32, f64) -> Result<Pixmap, impl Display>` checks the size
/// and whose `set_theme(Theme)` picks the palette.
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
                let pixmap = self
                    .figure
                    .render(width, height, dpr)
                    .map_err($crate::error::js)?;
                self.frame.store(pixmap);
                Ok(())
            }

            /// The palette the next renders use: `"light"` or `"dark"`
            /// (the page's colour scheme; anything else throws).
            pub fn set_theme(&mut self, name: &str) -> Result<(), wasm_bindgen::JsError> {
                let theme: springs_widgets::canvas::Theme =
                    name.parse().map_err($crate::error::js)?;
                self.figure.set_theme(theme);
                Ok(())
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
    fn a_stored_frame_is_straight_alpha() {
        let mut pixmap = Pixmap::new(2, 1).unwrap();
        pixmap.fill(tiny_skia::Color::from_rgba8(255, 255, 255, 128));
        let mut frame = Frame::default();
        assert!(frame.pixels().is_empty());
        frame.store(pixmap);
        assert_eq!(frame.pixels(), &[255, 255, 255, 128, 255, 255, 255, 128]);
    }
}
