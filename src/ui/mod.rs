//! The egui app: the shell, the pixel-grid canvas, the listing and variables, the timeline.

pub mod app;
pub mod canvas;
pub mod clock;
pub mod controls;
mod debugger;
pub mod fonts;
pub mod kept;
pub mod layout;
mod marks;
mod menus;
pub mod panels;
pub mod permalink;
mod pixel_image;
pub mod quiz;
mod runner;
mod shell;
pub mod side;
pub mod timeline;
pub mod view;
#[cfg(target_arch = "wasm32")]
pub mod web;
pub mod your_code;

pub use app::PixelstepApp;
