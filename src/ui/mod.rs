//! The egui app: the shell, the pixel-grid canvas, the listing and variables, the timeline.

pub mod app;
pub mod canvas;
pub mod fonts;
pub mod panels;
pub mod permalink;
pub mod timeline;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::PixelstepApp;
