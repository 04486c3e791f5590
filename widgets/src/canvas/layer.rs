//! A layer kept between frames: the pixels of what did not change, with
//! the inputs they were drawn from. A figure composes each frame over a
//! copy of its layer and redraws the layer only when its key differs, so a
//! frame drawn over a kept layer has the pixels of one drawn over a fresh
//! one by construction (each figure's `cached_frames_equal_full_renders`
//! test drags over one to check the key misses nothing).
//!
//! ```
//! use springs_widgets::canvas::Layer;
//! use tiny_skia::Pixmap;
//! let mut layer = Layer::default();
//! let mut draws = 0;
//! for key in [1, 1, 2] {
//!     layer.get(key, || {
//!         draws += 1;
//!         Pixmap::new(4, 4).unwrap()
//!     });
//! }
//! assert_eq!(draws, 2); // the second frame reused the first's
//! ```

use tiny_skia::Pixmap;

/// The kept layer and the key it was drawn from, if any.
#[derive(Clone, Debug)]
pub struct Layer<K> {
    kept: Option<(K, Pixmap)>,
}

impl<K> Default for Layer<K> {
    fn default() -> Self {
        Layer { kept: None }
    }
}

impl<K: PartialEq> Layer<K> {
    /// The layer for `key`: the kept one if it was drawn from an equal key,
    /// else `draw()`'s, which is kept in its place.
    pub fn get(&mut self, key: K, draw: impl FnOnce() -> Pixmap) -> &Pixmap {
        if !self.kept.as_ref().is_some_and(|(k, _)| *k == key) {
            self.kept = None;
        }
        &self.kept.get_or_insert_with(|| (key, draw())).1
    }
}
