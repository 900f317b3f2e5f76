//! The shown step as a figure for slides and handouts: what the canvas draws (the grid, the
//! pixels written so far, the marks, the handles, the axes) and the step's sentence as a
//! caption. No egui: the command line's `render` and the app's export share it.
//!
//! One layout (`figure`), several back ends behind [`Painter`] (`painter`): [`svg()`] writes an
//! SVG document (`svg`); natively [`pixmap`] paints a picture with tiny-skia and [`png`]
//! encodes it (`raster`), its text drawn from the glyph outlines of the fonts egui ships, read
//! with skrifa (`fonts`); the web page paints the same figure on a browser canvas
//! ([`paint_figure`]).
//!
//! Labels (handles' names, marks' labels, overdraw counts) are placed by [`crate::labels`]
//! with the bundled fonts' metrics, the same boxes for the SVG and the picture ([`label_boxes`]
//! gives them to the tests), and drawn last on a backing (the SVG: a halo) (`placement`).
//!
//! Colours are the canvas's light theme (the Okabe–Ito palette of `ui/marks.rs`).

mod figure;
mod fonts;
mod painter;
mod placement;
#[cfg(not(target_arch = "wasm32"))]
mod raster;
mod svg;

pub use figure::{figure_size, paint_figure};
pub use fonts::text_width;
pub use painter::{Anchor, Painter, Pen, Rgb};
pub use placement::{label_boxes, LabelBoxes};
#[cfg(not(target_arch = "wasm32"))]
pub use raster::{pixmap, png};
pub use svg::svg;

/// The most pixels a raster figure may have (about 8192 × 8192): beyond it the scale is cut.
pub const MAX_RASTER_PIXELS: f64 = 67_108_864.0;
