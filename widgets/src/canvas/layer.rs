//! A layer kept between frames: the pixels of what did not change, with
//! the inputs they were drawn from. A figure composes each frame over a
//! copy of its layer and redraws the layer only when its key differs, so a
//! frame drawn over a kept layer has the pixels of one drawn over a fresh
//! one by construction (each figure's `cached_frames_equal_full_renders`
//! test drags over one to check the key misses nothing).
//!
//! ```
//! use springs_widgets::canvas::{Dpr, Layer, Surface, Theme};
//! use tiny_skia::Pixmap;
//! let mut layer = Layer::default();
//! let surface = Surface::new(4, 4, Dpr::ONE, Theme::Light);
//! let mut draws = 0;
//! for key in [1, 1, 2] {
//!     layer.get(surface, key, || {
//!         draws += 1;
//!         Pixmap::new(4, 4).unwrap()
//!     });
//! }
//! assert_eq!(draws, 2); // the second frame reused the first's
//! ```

use tiny_skia::Pixmap;

use super::{Dpr, Theme};

/// What every layer is drawn on: the pixmap's size in device pixels, the
/// device pixels per CSS pixel and the palette.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    pub size: (u32, u32),
    pub dpr: Dpr,
    pub theme: Theme,
}

impl Surface {
    pub fn new(width_px: u32, height_px: u32, dpr: Dpr, theme: Theme) -> Surface {
        Surface {
            size: (width_px, height_px),
            dpr,
            theme,
        }
    }
}

/// The kept layer and what it was drawn from (its surface and a figure's
/// own key), if any.
#[derive(Clone, Debug)]
pub struct Layer<K> {
    kept: Option<(Surface, K, Pixmap)>,
}

impl<K> Default for Layer<K> {
    fn default() -> Self {
        Layer { kept: None }
    }
}

impl<K: PartialEq> Layer<K> {
    /// The layer for `surface` and `key`: the kept one if it was drawn from
    /// equal ones, else `draw()`'s, which is kept in its place.
    pub fn get(&mut self, surface: Surface, key: K, draw: impl FnOnce() -> Pixmap) -> &Pixmap {
        let same = |(s, k, _): &(Surface, K, Pixmap)| *s == surface && *k == key;
        if !self.kept.as_ref().is_some_and(same) {
            self.kept = None;
        }
        &self.kept.get_or_insert_with(|| (surface, key, draw())).2
    }
}
