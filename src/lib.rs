//! pixelstep: the classic rasterization and ray-tracing algorithms of Tychonievich's booklet,
//! run step by step so that every intermediate value can be seen.
//!
//! - [`trace`]: the trace model (recorders, steps, variables, fragments).
//! - [`export`]: a step as an SVG figure.
//! - [`compare`]: two lessons side by side on one timeline.
//! - [`algo`]: the algorithms themselves, free of any UI; they build with
//!   `--no-default-features`.
//! - [`lessons`]: one lesson per booklet section — inputs, listing, trace, canvas marks.
//! - [`stepping`]: stepping like a debugger — breakpoints, over and out, why a pixel is as it
//!   is.
//! - [`student`]: students' own code — what a script is given and must produce, and the verdict
//!   that compares it with the lesson's algorithm; `script` (feature `script`) runs it (Rhai).
//! - `ui` (feature `app`): the egui app that draws and steps a lesson.

pub mod algo;
pub mod cli;
pub mod compare;
pub mod export;
pub mod labels;
pub mod lessons;
#[cfg(feature = "script")]
pub mod script;
pub mod stepping;
pub mod student;
pub mod trace;
#[cfg(feature = "app")]
pub mod ui;
