//! A written pixel ([`Fragment`]), and the line point ([`LinePoint`]) whose colour it takes:
//! what [`Recorder::plot_span`](super::Recorder::plot_span) walks a span with.

use super::pvec::PVec;

/// One pixel written by an algorithm: its device coordinates and its colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Column, device coordinates (pixel centres at integers).
    pub x: i64,
    /// Row, device coordinates, y up.
    pub y: i64,
    /// Colour and opacity, each in `[0, 1]`.
    pub rgba: [f64; 4],
}

/// The names of a line point's components: position, then colour.
pub const LINE_LABELS: &[&str] = &["x", "y", "r", "g", "b"];

/// A point on a line: `(x, y, r, g, b)`, the booklet's big vector cut down to what a line needs.
pub type LinePoint = PVec<5>;

/// A line point at `(x, y)` with colour `rgb` (each in `[0, 1]`).
pub fn line_point(x: f64, y: f64, rgb: [f64; 3]) -> LinePoint {
    PVec([x, y, rgb[0], rgb[1], rgb[2]])
}

/// The fragment for pixel `(x, y)` with `q`'s colour (clamped to `[0, 1]`), opaque.
pub fn fragment(x: i64, y: i64, q: &LinePoint) -> Fragment {
    let c = |k: usize| {
        let v = q.get(k);
        if v.is_nan() {
            0.0
        } else {
            v.clamp(0.0, 1.0)
        }
    };
    Fragment {
        x,
        y,
        rgba: [c(2), c(3), c(4), 1.0],
    }
}
