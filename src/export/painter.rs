//! What a figure is drawn with: its colours, pens and anchors, and the [`Painter`] every back
//! end (the SVG writer, the tiny-skia picture, the web page's canvas) implements.

/// A colour, 8 bits a channel.
pub type Rgb = [u8; 3];

/// The light theme's colours, as the canvas has them.
pub(super) mod ink {
    use super::Rgb;
    pub const INK: Rgb = [0x14, 0x14, 0x14];
    pub const FAINT: Rgb = [0xcd, 0xcd, 0xcd];
    pub const GRID_FILL: Rgb = [0xfa, 0xfa, 0xfa];
    pub const DOT: Rgb = [0x78, 0x78, 0x78];
    pub const START_OFFSET: Rgb = [0x00, 0x9e, 0x73];
    pub const INCREMENT: Rgb = [0xcc, 0x79, 0xa7];
    pub const CURRENT: Rgb = [0xd5, 0x5e, 0x00];
    pub const FOCUS: Rgb = [0xe6, 0x9f, 0x00];
    pub const BOUNDARY: Rgb = [0x00, 0x72, 0xb2];
    pub const OUTLINE: Rgb = [0x14, 0x14, 0x14];
    pub const WHITE: Rgb = [0xff, 0xff, 0xff];
}

/// Where a text's `x` is: its start, middle or end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// `x` is where the text starts.
    Start,
    /// `x` is the text's middle.
    Middle,
    /// `x` is where the text ends.
    End,
}

/// How a line is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pen {
    /// Its colour.
    pub rgb: Rgb,
    /// Its width, in figure units.
    pub width: f64,
    /// Its opacity, 0..1.
    pub opacity: f64,
    /// Dashes: on and off lengths.
    pub dash: Option<[f64; 2]>,
}

impl Pen {
    /// An opaque, undashed pen.
    pub(super) fn solid(rgb: Rgb, width: f64) -> Self {
        Self {
            rgb,
            width,
            opacity: 1.0,
            dash: None,
        }
    }
}

/// What a figure is drawn with. Coordinates are figure units, y down, (0, 0) top left.
pub trait Painter {
    /// A filled rectangle; `pixel` marks a written pixel (SVG gives it `class="px"`).
    fn rect(&mut self, r: [f64; 4], fill: Rgb, opacity: f64, pixel: bool);
    /// A rectangle's outline.
    fn rect_outline(&mut self, r: [f64; 4], pen: Pen);
    /// Line segments, all with one pen.
    fn segments(&mut self, segments: &[[(f64, f64); 2]], pen: Pen);
    /// A circle, filled and/or outlined.
    fn circle(&mut self, c: (f64, f64), r: f64, fill: Option<Rgb>, outline: Option<Pen>);
    /// Many small filled circles of one size and colour (the pixel centres).
    fn dots(&mut self, centres: &[(f64, f64)], r: f64, fill: Rgb);
    /// A line of text, its baseline at `y`.
    fn text(&mut self, at: (f64, f64), size: f64, anchor: Anchor, fill: Rgb, text: &str);
    /// Clips what follows to `r`, or ends the clip with `None`.
    fn clip(&mut self, r: Option<[f64; 4]>);
    /// A label: text starting at `at` (its baseline) over a backing `r` of the figure's white,
    /// 85 % opaque, so that it reads on any pixel's colour.
    fn label(&mut self, r: [f64; 4], at: (f64, f64), size: f64, fill: Rgb, text: &str) {
        self.rect(r, ink::WHITE, 0.85, false);
        self.text(at, size, Anchor::Start, fill, text);
    }
}
