//! Drawing primitives shared by every figure: the view transform, the
//! palette, pens and paths, glyphs, covariance ellipses and text.
//!
//! Figures lay out in CSS pixels; a [`Canvas`] scales to device pixels by the
//! [`Dpr`]. World geometry goes through a [`ViewTransform`] (metres, y up).

mod ellipse;
mod layer;
mod palette;
mod polygon;
mod rect;
mod segment;
mod shapes;
mod surface;
mod text;
mod view;

pub use ellipse::{body_to_world, ellipse_path, Covariance2};
pub use layer::{Layer, Surface};
pub use palette::{
    contrast_ratio, mix, okabe_ito, relative_luminance, residual_width, with_opacity, Hues,
    Palette, Theme, ThemeError, DARK, LIGHT, PALETTE,
};
pub(crate) use rect::fill_rect_px;
pub use shapes::{
    arrow_head, cross, diamond, diamond_points, draw_arrow, draw_outlined, pose_glyph,
    pose_glyph_points, square,
};
pub use surface::{
    circle_path, line_path, polygon_path, polyline_path, rect_path, Canvas, Dpr, Pen, Segment,
    MAX_SIDE_PX,
};
pub use text::{
    draw_text, smallest_text_drawn, text_width, Align, Baseline, Font, TextStyle, MIN_TEXT_PX,
};
pub use view::{Area, Bounds, ViewTransform};
