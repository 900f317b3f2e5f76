//! The shown step as a figure for slides and handouts: what the canvas draws (the grid, the
//! pixels written so far, the marks, the handles, the axes) and the step's sentence as a
//! caption. No egui: the command line's `render` and the app's export share it.
//!
//! One layout, several back ends behind [`Painter`]: [`svg`] writes an SVG document; natively
//! `pixmap` paints a picture with tiny-skia (its text drawn from the glyph outlines of the
//! fonts egui ships, read with skrifa) and `png` encodes it; the web page paints the same
//! figure on a browser canvas ([`paint_figure`]).
//!
//! Labels (handles' names, marks' labels, overdraw counts) are placed by [`crate::labels`]
//! with the bundled fonts' metrics, the same boxes for the SVG and the picture ([`label_boxes`]
//! gives them to the tests), and drawn last on a backing (the SVG: a halo).
//!
//! Colours are the canvas's light theme (the Okabe–Ito palette of `ui/canvas.rs`).

use std::fmt::Write as _;

use crate::labels::{leader, place, side_box, Bbox, Label, Side};
use crate::lessons::{describe, Lesson, Mark, Role};
use crate::trace::{Fragment, Trace};

/// A colour, 8 bits a channel.
pub type Rgb = [u8; 3];

/// The light theme's colours, as the canvas has them.
mod ink {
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

/// Room around the grid for the axes' numbers, in figure units, and a caption line's height.
const PAD: f64 = 36.0;
const LINE: f64 = 19.0;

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
    fn solid(rgb: Rgb, width: f64) -> Self {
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

/// `text` broken at spaces into lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Maps device coordinates to the figure's.
struct Frame {
    cell: f64,
    margin: f64,
    height: f64,
}

impl Frame {
    fn at(&self, p: [f64; 2]) -> (f64, f64) {
        (
            PAD + (p[0] + 0.5 + self.margin) * self.cell,
            PAD + (self.height - 0.5 - p[1] + self.margin) * self.cell,
        )
    }
}

fn rgb8(c: [f64; 3]) -> Rgb {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)
}

fn hex(c: Rgb) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Text made safe for XML.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Finite coordinates only: a mark far off (or at infinity) is not drawn.
fn finite(p: [f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite() && p[0].abs() < 1e7 && p[1].abs() < 1e7
}

/// The figure's size and what goes in it.
struct Layout {
    frame: Frame,
    step: usize,
    width: f64,
    height: f64,
    sentence: String,
    caption: Vec<String>,
}

fn layout(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> Layout {
    let cell = if cell.is_finite() {
        cell.clamp(2.0, 200.0)
    } else {
        24.0
    };
    let screen = lesson.screen();
    let (w, h) = (screen.width as f64, screen.height as f64);
    let margin = lesson.margin().clamp(0.0, 64.0);
    let step = step.min(trace.len().saturating_sub(1));
    let width = 2.0 * PAD + (w + 2.0 * margin) * cell;
    let sentence = describe(lesson, trace, step);
    let caption = wrap(
        &format!("§{} {} · {}", lesson.section(), lesson.title(), sentence),
        (((width - 2.0 * PAD) / 7.4) as usize).max(30),
    );
    let height = 2.0 * PAD + (h + 2.0 * margin) * cell + LINE * caption.len() as f64 + 8.0;
    Layout {
        frame: Frame {
            cell,
            margin,
            height: h,
        },
        step,
        width,
        height,
        sentence,
        caption,
    }
}

/// Draws the figure `l` of `lesson`'s `trace` with `p`.
fn paint(lesson: &dyn Lesson, trace: &Trace, l: &Layout, p: &mut dyn Painter) {
    let f = &l.frame;
    let cell = f.cell;
    let screen = lesson.screen();
    let (w, h) = (screen.width as f64, screen.height as f64);
    let margin = f.margin;
    p.rect([0.0, 0.0, l.width, l.height], ink::WHITE, 1.0, false);
    let (x0, y0) = f.at([-0.5, h - 0.5]);
    p.rect([x0, y0, w * cell, h * cell], ink::GRID_FILL, 1.0, false);
    let pixels = trace.pixels_at(l.step);
    let pixel = |p: &mut dyn Painter, px: &Fragment, opacity: f64| {
        if !screen.contains(px.x, px.y) {
            return;
        }
        let (x, y) = f.at([px.x as f64 - 0.5, px.y as f64 + 0.5]);
        let a = px.rgba[3].clamp(0.0, 1.0) * opacity;
        p.rect(
            [x, y, cell, cell],
            rgb8([px.rgba[0], px.rgba[1], px.rgba[2]]),
            a,
            true,
        );
    };
    if lesson.backdrop() {
        let last = trace.pixels_at(trace.len().saturating_sub(1));
        for px in &last[pixels.len().min(last.len())..] {
            pixel(p, px, 0.5);
        }
    }
    for px in pixels {
        pixel(p, px, 1.0);
    }
    // Pixel borders, centres, axis numbers.
    let mut grid = Vec::new();
    for x in 0..=screen.width {
        grid.push([
            f.at([x as f64 - 0.5, -0.5]),
            f.at([x as f64 - 0.5, h - 0.5]),
        ]);
    }
    for y in 0..=screen.height {
        grid.push([
            f.at([-0.5, y as f64 - 0.5]),
            f.at([w - 0.5, y as f64 - 0.5]),
        ]);
    }
    p.segments(&grid, Pen::solid(ink::FAINT, 1.0));
    if cell >= 6.0 && screen.width * screen.height <= 65_536 {
        let r = (cell * 0.06).clamp(1.0, 3.0);
        let centres: Vec<(f64, f64)> = (0..screen.height)
            .flat_map(|y| (0..screen.width).map(move |x| (x, y)))
            .map(|(x, y)| f.at([x as f64, y as f64]))
            .collect();
        p.dots(&centres, r, ink::DOT);
    }
    for n in axis_numbers(screen, lesson.grid_columns(), f) {
        p.text(n.at, AXIS_SIZE, n.anchor, ink::INK, &n.text);
    }
    // Pixels written more than once.
    if lesson.outline_overdraw() {
        for &((x, y), _) in &overdrawn(lesson, pixels) {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            p.rect_outline(
                [px + 1.0, py + 1.0, cell - 2.0, cell - 2.0],
                Pen::solid(ink::BOUNDARY, 2.0),
            );
        }
    }
    // The marks, clipped to the grid and its margin; their labels come last, unclipped.
    let clip = marks_clip(lesson, f);
    p.clip(Some([clip.x0, clip.y0, clip.width(), clip.height()]));
    let wide = (cell * 0.08).clamp(2.0, 4.0);
    let marks = trace
        .steps
        .get(l.step)
        .map(|s| lesson.marks(s))
        .unwrap_or_default();
    for mark in &marks {
        draw_mark(p, f, wide, mark);
    }
    p.clip(None);
    let radius = handle_radius(cell);
    let handles = lesson.handles();
    for handle in &handles {
        if !finite(handle.at) {
            continue;
        }
        let (x, y) = f.at(handle.at);
        p.circle(
            (x, y),
            radius,
            Some(rgb8(handle.rgb)),
            Some(Pen::solid(ink::INK, 2.0)),
        );
    }
    // Every label over everything else, each on a backing (or halo) so that it reads on any
    // pixel's colour.
    let placed = place_labels(lesson, l, pixels, &marks, &handles);
    for label in &placed.labels {
        if let Some((from, to)) = label.leader {
            p.segments(
                &[[(from[0], from[1]), (to[0], to[1])]],
                Pen::solid(label.rgb, 1.0),
            );
        }
        let b = label.bbox;
        let baseline = b.y0 + LABEL_PAD[1] + label.size * label_ascent();
        p.label(
            [b.x0, b.y0, b.width(), b.height()],
            (b.x0 + LABEL_PAD[0], baseline),
            label.size,
            label.rgb,
            &label.text,
        );
    }
    let top = PAD + (h + 2.0 * margin) * cell + 40.0;
    for (k, text) in l.caption.iter().enumerate() {
        p.text(
            (PAD, top + LINE * k as f64),
            13.0,
            Anchor::Start,
            ink::INK,
            text,
        );
    }
}

/// The axis numbers' size, in figure units.
const AXIS_SIZE: f64 = 13.0;
/// The size of handles' names and of the labels of arrows and points.
const LABEL_SIZE: f64 = 15.0;
/// The size of free captions on the grid (`Mark::Label`).
const CAPTION_SIZE: f64 = 14.0;
/// The overdraw counts' size (13 at least, as on the canvas).
const COUNT_SIZE: f64 = 13.0;
/// Room between a label's text and the edge of its backing, x and y, in figure units.
const LABEL_PAD: [f64; 2] = [2.0, 1.0];

/// One axis number: where its baseline is, and how it is anchored there.
struct AxisNumber {
    text: String,
    at: (f64, f64),
    anchor: Anchor,
}

/// The numbers along the bottom and the left of the grid, every 1, 2, 5, … pixels so that
/// they stay 26 units apart.
/// The axis numbers along the bottom (of the pixel grid's `columns` only: a lesson's own panel
/// right of them has its own axes) and the left.
fn axis_numbers(screen: crate::algo::Screen, columns: i64, f: &Frame) -> Vec<AxisNumber> {
    let every = [1, 2, 5, 10, 20, 50, 100, 200]
        .into_iter()
        .find(|&n| n as f64 * f.cell >= 26.0)
        .unwrap_or(500);
    let mut out = Vec::new();
    for x in (0..screen.width.min(columns)).filter(|x| x % every == 0) {
        let (px, py) = f.at([x as f64, -0.5]);
        out.push(AxisNumber {
            text: x.to_string(),
            at: (px, py + 16.0),
            anchor: Anchor::Middle,
        });
    }
    for y in (0..screen.height).filter(|y| y % every == 0) {
        let (px, py) = f.at([-0.5, y as f64]);
        out.push(AxisNumber {
            text: y.to_string(),
            at: (px - 5.0, py + 4.5),
            anchor: Anchor::End,
        });
    }
    out
}

/// The pixels written more than once by the step (on the screen), with their counts, in
/// order; none for a lesson that does not outline overdraw.
fn overdrawn(lesson: &dyn Lesson, pixels: &[Fragment]) -> Vec<((i64, i64), u32)> {
    if !lesson.outline_overdraw() {
        return Vec::new();
    }
    let screen = lesson.screen();
    let mut count: std::collections::BTreeMap<(i64, i64), u32> = Default::default();
    for px in pixels.iter().filter(|px| screen.contains(px.x, px.y)) {
        *count.entry((px.x, px.y)).or_default() += 1;
    }
    count.into_iter().filter(|&(_, n)| n > 1).collect()
}

/// What the marks are clipped to: the grid, its margin and one pixel more on each side.
fn marks_clip(lesson: &dyn Lesson, f: &Frame) -> Bbox {
    let screen = lesson.screen();
    let (w, h) = (screen.width as f64, screen.height as f64);
    let m = f.margin;
    let (a, b) = (f.at([-1.5 - m, h + 0.5 + m]), f.at([w + 0.5 + m, -1.5 - m]));
    Bbox {
        x0: a.0,
        y0: a.1,
        x1: b.0,
        y1: b.1,
    }
}

/// A handle's radius on a grid of `cell` units a pixel.
fn handle_radius(cell: f64) -> f64 {
    (cell * 0.28).clamp(7.0, 14.0)
}

/// A point mark's radius (its dot's, or half its cross's side).
fn point_radius(cell: f64) -> f64 {
    (cell * 0.14).clamp(4.0, 8.0)
}

/// The bundled fonts the raster figure draws its text with (egui's Ubuntu Light, then Hack for
/// the symbols it lacks).
#[cfg(not(target_arch = "wasm32"))]
fn label_fonts() -> Option<[skrifa::FontRef<'static>; 2]> {
    Some([
        skrifa::FontRef::new(epaint_default_fonts::UBUNTU_LIGHT).ok()?,
        skrifa::FontRef::new(epaint_default_fonts::HACK_REGULAR).ok()?,
    ])
}

/// How far text rises above its baseline, per unit of size: Ubuntu Light's ascent.
fn label_ascent() -> f64 {
    text_metrics().0
}

/// Ubuntu Light's ascent and descent (both positive), per unit of size. Natively read from
/// the font (skrifa); the web page, which draws with the browser's sans-serif, uses the same
/// numbers (0.932 and 0.189 of the size) written out.
fn text_metrics() -> (f64, f64) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use skrifa::prelude::{LocationRef, Size};
        use skrifa::MetadataProvider as _;
        if let Some([ubuntu, _]) = label_fonts() {
            let m = ubuntu.metrics(Size::new(1.0), LocationRef::default());
            return (f64::from(m.ascent), f64::from(-m.descent));
        }
    }
    (0.932, 0.189)
}

/// The advance width of `text` at `size`, in the units of `size`: natively the sum of the
/// bundled fonts' advances (what the raster figure lays out; a character neither font has
/// adds nothing), on the web an estimate of 0.55 of the size a character.
pub fn text_width(text: &str, size: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    {
        use skrifa::prelude::{LocationRef, Size};
        use skrifa::MetadataProvider as _;
        if let Some(fonts) = label_fonts() {
            let mut width = 0.0_f64;
            for ch in text.chars() {
                let Some((font, gid)) = fonts
                    .iter()
                    .find_map(|f| f.charmap().map(ch).map(|g| (f, g)))
                else {
                    continue;
                };
                let size = Size::new(size as f32);
                width += f64::from(
                    font.glyph_metrics(size, LocationRef::default())
                        .advance_width(gid)
                        .unwrap_or(size.ppem().unwrap_or(0.0) * 0.5),
                );
            }
            return width;
        }
    }
    0.55 * size * text.chars().count() as f64
}

/// The box of a label's text at `size`, with its backing's padding: `[w, h]`.
fn label_size(text: &str, size: f64) -> [f64; 2] {
    let (ascent, descent) = text_metrics();
    [
        text_width(text, size) + 2.0 * LABEL_PAD[0],
        (ascent + descent) * size + 2.0 * LABEL_PAD[1],
    ]
}

/// A label the figure draws: its text, size and colour, and the box the placer chose.
struct PlacedLabel {
    text: String,
    size: f64,
    rgb: Rgb,
    bbox: Bbox,
    /// A line to what it names, when it was moved away from it ([`leader`]).
    leader: Option<([f64; 2], [f64; 2])>,
}

/// The step's labels placed, and what they were placed among.
struct Placed {
    labels: Vec<PlacedLabel>,
    handles: Vec<(String, Bbox)>,
    axes: Vec<(String, Bbox)>,
    bounds: Bbox,
}

/// Where the labels may go: the figure above the caption, 2 units in from its edges.
fn label_bounds(l: &Layout) -> Bbox {
    let f = &l.frame;
    let bottom = PAD + (f.height + 2.0 * f.margin) * f.cell + 26.0;
    Bbox {
        x0: 2.0,
        y0: 2.0,
        x1: l.width - 2.0,
        y1: bottom,
    }
}

/// Collects the step's labels — the handles' names, the overdraw counts, then the marks'
/// labels in order — and places them ([`crate::labels::place`]) among the handles, the points'
/// dots and the axis numbers, inside the figure.
fn place_labels(
    lesson: &dyn Lesson,
    l: &Layout,
    pixels: &[Fragment],
    marks: &[Mark],
    handles: &[crate::lessons::Handle],
) -> Placed {
    let f = &l.frame;
    let cell = f.cell;
    let bounds = label_bounds(l);
    let clip = marks_clip(lesson, f);
    let pt = |p: (f64, f64)| [p.0, p.1];
    let mut labels: Vec<(Label, String, f64, Rgb)> = Vec::new();
    let mut obstacles: Vec<Bbox> = Vec::new();
    // The axis numbers, measured as the raster figure draws them.
    let axes: Vec<(String, Bbox)> = axis_numbers(lesson.screen(), lesson.grid_columns(), f)
        .into_iter()
        .map(|n| {
            let w = text_width(&n.text, AXIS_SIZE);
            let x = match n.anchor {
                Anchor::Start => n.at.0,
                Anchor::Middle => n.at.0 - w / 2.0,
                Anchor::End => n.at.0 - w,
            };
            let (a, d) = text_metrics();
            let b = Bbox::new(x, n.at.1 - a * AXIS_SIZE, w, (a + d) * AXIS_SIZE);
            (n.text, b)
        })
        .collect();
    obstacles.extend(axes.iter().map(|(_, b)| *b));
    // Handles: their circles are obstacles; their names go first, right below them.
    let radius = handle_radius(cell);
    let mut handle_boxes = Vec::new();
    for h in handles.iter().filter(|h| finite(h.at)) {
        let c = pt(f.at(h.at));
        let circle = Bbox::around(c, radius + 1.0);
        handle_boxes.push((h.name.to_owned(), circle));
        obstacles.push(circle);
        if !h.name.is_empty() && bounds.contains(c) {
            let size = label_size(h.name, LABEL_SIZE);
            labels.push((
                Label::beside(circle, size, 2.0, Side::RightBelow),
                h.name.to_owned(),
                LABEL_SIZE,
                ink::INK,
            ));
        }
    }
    // Overdraw counts: in their pixel's top right corner, where there is room for them.
    if cell >= 20.0 {
        for ((x, y), n) in overdrawn(lesson, pixels) {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            let text = format!("×{n}");
            let size = label_size(&text, COUNT_SIZE);
            let pixel = Bbox::new(px, py, cell, cell);
            let first = Bbox::new(px + cell - 2.0 - size[0], py + 2.0, size[0], size[1]);
            labels.push((
                Label::at(pixel, size, 1.0, first),
                text,
                COUNT_SIZE,
                ink::BOUNDARY,
            ));
        }
    }
    // The marks' labels, and the points' dots as obstacles.
    for mark in marks {
        match *mark {
            Mark::Arrow {
                from,
                to,
                label,
                role,
            } => {
                let (a, b) = (f.at(from), f.at(to));
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let len = dx.hypot(dy);
                let mid = [a.0 + dx / 2.0, a.1 + dy / 2.0];
                if label.is_empty() || !(finite(from) && finite(to)) || len < 1.0 {
                    continue;
                }
                if !clip.contains(mid) {
                    continue;
                }
                let (ux, uy) = (dx / len, dy / len);
                let size = label_size(label, LABEL_SIZE);
                let at = [mid[0] - uy * 14.0, mid[1] + ux * 14.0];
                let colour = match role {
                    Role::StartOffset => ink::START_OFFSET,
                    Role::Increment => ink::INCREMENT,
                    _ => ink::INK,
                };
                labels.push((
                    Label::at(
                        Bbox::around(mid, 0.0),
                        size,
                        6.0,
                        Bbox::centred(at, size[0], size[1]),
                    ),
                    label.to_owned(),
                    LABEL_SIZE,
                    colour,
                ));
            }
            Mark::Point { at, label, role } => {
                if !finite(at) {
                    continue;
                }
                let c = pt(f.at(at));
                if !clip.contains(c) {
                    continue;
                }
                let dot = Bbox::around(c, point_radius(cell));
                obstacles.push(dot);
                if label.is_empty() {
                    continue;
                }
                let size = label_size(label, LABEL_SIZE);
                let (side, colour) = if role == Role::Boundary {
                    (Side::RightAbove, ink::BOUNDARY)
                } else {
                    (Side::RightBelow, ink::CURRENT)
                };
                labels.push((
                    Label::beside(dot, size, 2.0, side),
                    label.to_owned(),
                    LABEL_SIZE,
                    colour,
                ));
            }
            Mark::Label { at, ref text } => {
                if !finite(at) || text.is_empty() {
                    continue;
                }
                let c = pt(f.at(at));
                if !clip.contains(c) {
                    continue;
                }
                // Left-aligned at the point, centred on it vertically (where it always was).
                let size = label_size(text, CAPTION_SIZE);
                let anchor = Bbox::around(c, 0.0);
                labels.push((
                    Label::at(anchor, size, 2.0, side_box(&anchor, size, 0.0, Side::Right)),
                    text.to_string(),
                    CAPTION_SIZE,
                    ink::INK,
                ));
            }
            _ => {}
        }
    }
    let requests: Vec<Label> = labels.iter().map(|(r, ..)| *r).collect();
    let boxes = place(&requests, &obstacles, bounds);
    Placed {
        labels: labels
            .into_iter()
            .zip(boxes)
            .map(|((request, text, size, rgb), bbox)| PlacedLabel {
                text,
                size,
                rgb,
                bbox,
                leader: leader(&request, &bbox),
            })
            .collect(),
        handles: handle_boxes,
        axes,
        bounds,
    }
}

/// The label boxes of a figure, in figure units (y down), for tests: computed exactly as
/// [`svg`] and [`pixmap`] place them.
#[derive(Clone, Debug, PartialEq)]
pub struct LabelBoxes {
    /// Each label's text and the box it was given (its text and backing), in placing order:
    /// the handles' names, the overdraw counts, then the marks' labels.
    pub labels: Vec<(String, Bbox)>,
    /// Each handle's name and its circle's box.
    pub handles: Vec<(String, Bbox)>,
    /// Each axis number and its box.
    pub axes: Vec<(String, Bbox)>,
    /// Where labels may go: the figure above its caption.
    pub bounds: Bbox,
}

/// The placed label boxes of the figure of step `step` (clamped to the last), `cell` units a
/// pixel, with the handles' and axis numbers' boxes and the figure's bounds.
pub fn label_boxes(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> LabelBoxes {
    let l = layout(lesson, trace, step, cell);
    let marks = trace
        .steps
        .get(l.step)
        .map(|s| lesson.marks(s))
        .unwrap_or_default();
    let placed = place_labels(
        lesson,
        &l,
        trace.pixels_at(l.step),
        &marks,
        &lesson.handles(),
    );
    LabelBoxes {
        labels: placed
            .labels
            .into_iter()
            .map(|p| (p.text, p.bbox))
            .collect(),
        handles: placed.handles,
        axes: placed.axes,
        bounds: placed.bounds,
    }
}

fn pen_of(role: Role, wide: f64) -> Pen {
    let (rgb, dash) = match role {
        Role::Extension => (ink::DOT, Some([6.0, 5.0])),
        Role::Boundary => (ink::BOUNDARY, Some([5.0, 4.0])),
        Role::StartOffset => (ink::START_OFFSET, None),
        Role::Increment => (ink::INCREMENT, None),
        Role::Focus => (ink::FOCUS, None),
        _ => (ink::INK, None),
    };
    let width = match role {
        Role::Extension => 1.0,
        Role::Boundary => 2.0,
        Role::Focus => wide * 3.0,
        _ => wide,
    };
    Pen {
        rgb,
        width,
        opacity: if role == Role::Focus { 0.67 } else { 1.0 },
        dash,
    }
}

fn draw_mark(p: &mut dyn Painter, f: &Frame, wide: f64, mark: &Mark) {
    match *mark {
        Mark::Segment { from, to, role } => {
            if finite(from) && finite(to) {
                p.segments(&[[f.at(from), f.at(to)]], pen_of(role, wide));
            }
        }
        Mark::Arrow { from, to, role, .. } => {
            if !(finite(from) && finite(to)) {
                return;
            }
            let colour = match role {
                Role::StartOffset => ink::START_OFFSET,
                Role::Increment => ink::INCREMENT,
                _ => ink::INK,
            };
            let (a, b) = (f.at(from), f.at(to));
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len = dx.hypot(dy);
            if len < 1.0 {
                return;
            }
            let (ux, uy) = (dx / len, dy / len);
            let head = (len * 0.25).min(10.0);
            let left = (b.0 - head * (ux - 0.5 * uy), b.1 - head * (uy + 0.5 * ux));
            let right = (b.0 - head * (ux + 0.5 * uy), b.1 - head * (uy - 0.5 * ux));
            p.segments(&[[a, b], [left, b], [b, right]], Pen::solid(colour, wide));
        }
        Mark::Point { at, role, .. } => {
            if !finite(at) {
                return;
            }
            let (x, y) = f.at(at);
            let r = point_radius(f.cell);
            if role == Role::Boundary {
                p.segments(
                    &[
                        [(x - r, y - r), (x + r, y + r)],
                        [(x - r, y + r), (x + r, y - r)],
                    ],
                    Pen::solid(ink::BOUNDARY, 2.5),
                );
            } else {
                p.circle(
                    (x, y),
                    r,
                    Some(ink::CURRENT),
                    Some(Pen::solid(ink::INK, 1.5)),
                );
            }
        }
        Mark::Polyline { ref points, role } => {
            let segments: Vec<[(f64, f64); 2]> = points
                .windows(2)
                .filter(|w| finite(w[0]) && finite(w[1]))
                .map(|w| [f.at(w[0]), f.at(w[1])])
                .collect();
            p.segments(&segments, pen_of(role, wide));
        }
        Mark::Circle {
            center,
            radius,
            role,
        } => {
            let r = radius * f.cell;
            if !(finite(center) && r.is_finite() && r > 0.0 && r < 1e6) {
                return;
            }
            let colour = if role == Role::Ideal {
                ink::INK
            } else {
                ink::DOT
            };
            p.circle(f.at(center), r, None, Some(Pen::solid(colour, wide * 0.75)));
        }
        Mark::PixelFill { x, y, rgb } => {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            p.rect([px, py, f.cell, f.cell], rgb8(rgb), 1.0, false);
        }
        Mark::Dot { at, radius, rgb } => {
            if finite(at) {
                p.circle(
                    f.at(at),
                    (radius * f.cell).max(2.0),
                    Some(rgb8(rgb)),
                    Some(Pen::solid(ink::FAINT, 1.0)),
                );
            }
        }
        // Drawn with the other labels, once placed.
        Mark::Label { .. } => {}
        Mark::PixelOutline { x, y } => {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            p.rect_outline(
                [
                    px + wide / 2.0,
                    py + wide / 2.0,
                    f.cell - wide,
                    f.cell - wide,
                ],
                Pen::solid(ink::OUTLINE, wide),
            );
        }
    }
}

/// Writes SVG elements.
struct Svg {
    out: String,
    clips: usize,
}

impl Svg {
    fn stroke(pen: Pen) -> String {
        let mut out = format!(
            r#"stroke="{}" stroke-width="{:.1}""#,
            hex(pen.rgb),
            pen.width
        );
        if pen.opacity < 1.0 {
            let _ = write!(out, r#" stroke-opacity="{}""#, pen.opacity);
        }
        if let Some([on, off]) = pen.dash {
            let _ = write!(out, r#" stroke-dasharray="{on} {off}""#);
        }
        out
    }
}

impl Painter for Svg {
    fn rect(&mut self, r: [f64; 4], fill: Rgb, opacity: f64, pixel: bool) {
        let class = if pixel { r#"class="px" "# } else { "" };
        let alpha = if pixel || opacity < 1.0 {
            format!(r#" fill-opacity="{opacity:.3}""#)
        } else {
            String::new()
        };
        let _ = writeln!(
            self.out,
            r#"<rect {class}x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="{}"{alpha}/>"#,
            r[0],
            r[1],
            r[2],
            r[3],
            hex(fill)
        );
    }
    fn rect_outline(&mut self, r: [f64; 4], pen: Pen) {
        let _ = writeln!(
            self.out,
            r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" {}/>"#,
            r[0],
            r[1],
            r[2],
            r[3],
            Self::stroke(pen)
        );
    }
    fn segments(&mut self, segments: &[[(f64, f64); 2]], pen: Pen) {
        if segments.is_empty() {
            return;
        }
        let mut d = String::new();
        for [a, b] in segments {
            let _ = write!(d, "M{:.2} {:.2}L{:.2} {:.2}", a.0, a.1, b.0, b.1);
        }
        let _ = writeln!(
            self.out,
            r#"<path d="{d}" fill="none" {}/>"#,
            Self::stroke(pen)
        );
    }
    fn circle(&mut self, c: (f64, f64), r: f64, fill: Option<Rgb>, outline: Option<Pen>) {
        let fill = fill.map_or("none".to_owned(), hex);
        let stroke = outline.map(Self::stroke).unwrap_or_default();
        let _ = writeln!(
            self.out,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{r:.2}" fill="{fill}" {stroke}/>"#,
            c.0, c.1
        );
    }
    fn dots(&mut self, centres: &[(f64, f64)], r: f64, fill: Rgb) {
        let mut d = String::new();
        for (cx, cy) in centres {
            let _ = write!(
                d,
                "M{:.2} {cy:.2}a{r} {r} 0 1 0 {:.2} 0a{r} {r} 0 1 0 {:.2} 0",
                cx - r,
                2.0 * r,
                -2.0 * r
            );
        }
        let _ = writeln!(self.out, r#"<path d="{d}" fill="{}"/>"#, hex(fill));
    }
    fn text(&mut self, at: (f64, f64), size: f64, anchor: Anchor, fill: Rgb, text: &str) {
        let anchor = match anchor {
            Anchor::Start => "",
            Anchor::Middle => r#" text-anchor="middle""#,
            Anchor::End => r#" text-anchor="end""#,
        };
        let _ = writeln!(
            self.out,
            r#"<text x="{:.2}" y="{:.2}" font-size="{size}"{anchor} fill="{}">{}</text>"#,
            at.0,
            at.1,
            hex(fill),
            escape(text)
        );
    }
    fn label(&mut self, _r: [f64; 4], at: (f64, f64), size: f64, fill: Rgb, text: &str) {
        // A halo of the figure's white around the glyphs (the stroke painted under the fill),
        // whatever font the viewer picks for sans-serif.
        let _ = writeln!(
            self.out,
            r#"<text x="{:.2}" y="{:.2}" font-size="{size}" fill="{}" stroke="{}" stroke-width="3" stroke-opacity="0.85" stroke-linejoin="round" paint-order="stroke">{}</text>"#,
            at.0,
            at.1,
            hex(fill),
            hex(ink::WHITE),
            escape(text)
        );
    }
    fn clip(&mut self, r: Option<[f64; 4]>) {
        match r {
            Some(r) => {
                self.clips += 1;
                let _ = writeln!(
                    self.out,
                    r#"<clipPath id="clip{0}"><rect x="{1:.2}" y="{2:.2}" width="{3:.2}" height="{4:.2}"/></clipPath><g clip-path="url(#clip{0})">"#,
                    self.clips, r[0], r[1], r[2], r[3]
                );
            }
            None => self.out.push_str("</g>\n"),
        }
    }
}

/// The figure of step `step` of `trace` (clamped to the last) as an SVG document, `cell` SVG
/// units per pixel.
pub fn svg(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> String {
    let l = layout(lesson, trace, step, cell);
    let mut p = Svg {
        out: String::new(),
        clips: 0,
    };
    let (width, height) = (l.width, l.height);
    let _ = writeln!(
        p.out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.1} {height:.1}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        p.out,
        "<title>§{} {} — step {} of {}</title>\n<desc>{}</desc>",
        escape(lesson.section()),
        escape(lesson.title()),
        l.step + 1,
        trace.len(),
        escape(&l.sentence)
    );
    paint(lesson, trace, &l, &mut p);
    p.out.push_str("</svg>\n");
    p.out
}

/// The size of the figure of step `step`, in figure units: what [`paint_figure`] covers.
pub fn figure_size(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> [f64; 2] {
    let l = layout(lesson, trace, step, cell);
    [l.width, l.height]
}

/// Paints the figure of step `step` with any [`Painter`] (the web page's canvas).
pub fn paint_figure(
    lesson: &dyn Lesson,
    trace: &Trace,
    step: usize,
    cell: f64,
    p: &mut dyn Painter,
) {
    let l = layout(lesson, trace, step, cell);
    paint(lesson, trace, &l, p);
}

/// The most pixels a raster figure may have (about 8192 × 8192): beyond it the scale is cut.
pub const MAX_RASTER_PIXELS: f64 = 67_108_864.0;

#[cfg(not(target_arch = "wasm32"))]
/// Paints with tiny-skia, `scale` device pixels per figure unit.
struct Raster {
    pixmap: tiny_skia::Pixmap,
    scale: f32,
    mask: Option<tiny_skia::Mask>,
    fonts: [skrifa::FontRef<'static>; 2],
}

#[cfg(not(target_arch = "wasm32"))]
fn colour(c: Rgb, opacity: f64) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(
        c[0],
        c[1],
        c[2],
        (opacity.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
    )
}

#[cfg(not(target_arch = "wasm32"))]
fn paint_of(c: Rgb, opacity: f64) -> tiny_skia::Paint<'static> {
    let mut paint = tiny_skia::Paint::default();
    paint.set_color(colour(c, opacity));
    paint.anti_alias = true;
    paint
}

#[cfg(not(target_arch = "wasm32"))]
/// Turns glyph outlines into a tiny-skia path, at `size` pixels from the baseline `origin`.
struct GlyphPen<'a> {
    path: &'a mut tiny_skia::PathBuilder,
    origin: (f32, f32),
}

#[cfg(not(target_arch = "wasm32"))]
impl skrifa::outline::OutlinePen for GlyphPen<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        self.path.move_to(self.origin.0 + x, self.origin.1 - y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.path.line_to(self.origin.0 + x, self.origin.1 - y);
    }
    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        let o = self.origin;
        self.path.quad_to(o.0 + cx0, o.1 - cy0, o.0 + x, o.1 - y);
    }
    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        let o = self.origin;
        self.path
            .cubic_to(o.0 + cx0, o.1 - cy0, o.0 + cx1, o.1 - cy1, o.0 + x, o.1 - y);
    }
    fn close(&mut self) {
        self.path.close();
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Raster {
    fn rect_path(&self, r: [f64; 4]) -> Option<tiny_skia::Path> {
        let s = self.scale;
        tiny_skia::Rect::from_xywh(
            r[0] as f32 * s,
            r[1] as f32 * s,
            r[2] as f32 * s,
            r[3] as f32 * s,
        )
        .map(tiny_skia::PathBuilder::from_rect)
    }

    fn stroke_of(&self, pen: Pen) -> tiny_skia::Stroke {
        let mut stroke = tiny_skia::Stroke {
            width: (pen.width as f32 * self.scale).max(0.5),
            ..Default::default()
        };
        if let Some([on, off]) = pen.dash {
            stroke.dash = tiny_skia::StrokeDash::new(
                vec![on as f32 * self.scale, off as f32 * self.scale],
                0.0,
            );
        }
        stroke
    }

    /// The glyphs of `text` laid out from `x` on the baseline `y` (device pixels), as one path,
    /// and its advance width. A character neither font has is left out.
    fn glyphs(&self, text: &str, size: f32, x: f32, y: f32) -> (Option<tiny_skia::Path>, f32) {
        use skrifa::prelude::{LocationRef, Size};
        use skrifa::MetadataProvider as _;
        let mut path = tiny_skia::PathBuilder::new();
        let mut pen_x = x;
        for ch in text.chars() {
            let Some((font, gid)) = self
                .fonts
                .iter()
                .find_map(|f| f.charmap().map(ch).map(|g| (f, g)))
            else {
                continue;
            };
            let size = Size::new(size);
            let advance = font
                .glyph_metrics(size, LocationRef::default())
                .advance_width(gid)
                .unwrap_or(size.ppem().unwrap_or(0.0) * 0.5);
            if let Some(glyph) = font.outline_glyphs().get(gid) {
                let mut pen = GlyphPen {
                    path: &mut path,
                    origin: (pen_x, y),
                };
                let settings =
                    skrifa::outline::DrawSettings::unhinted(size, LocationRef::default());
                let _ = glyph.draw(settings, &mut pen);
            }
            pen_x += advance;
        }
        (path.finish(), pen_x - x)
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Raster {
    /// Fills `path` (moved by `shift` device pixels) with `paint`, inside the clip.
    fn fill(&mut self, path: &tiny_skia::Path, paint: &tiny_skia::Paint, shift: (f32, f32)) {
        self.pixmap.fill_path(
            path,
            paint,
            tiny_skia::FillRule::Winding,
            tiny_skia::Transform::from_translate(shift.0, shift.1),
            self.mask.as_ref(),
        );
    }

    /// Strokes `path` with `pen`, inside the clip.
    fn stroke(&mut self, path: &tiny_skia::Path, pen: Pen) {
        let stroke = self.stroke_of(pen);
        self.pixmap.stroke_path(
            path,
            &paint_of(pen.rgb, pen.opacity),
            &stroke,
            tiny_skia::Transform::identity(),
            self.mask.as_ref(),
        );
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Painter for Raster {
    fn rect(&mut self, r: [f64; 4], fill: Rgb, opacity: f64, _pixel: bool) {
        if let Some(path) = self.rect_path(r) {
            let mut paint = paint_of(fill, opacity);
            // Pixels are squares on a whole-unit grid: no soft edges between neighbours.
            paint.anti_alias = false;
            self.fill(&path, &paint, (0.0, 0.0));
        }
    }
    fn rect_outline(&mut self, r: [f64; 4], pen: Pen) {
        if let Some(path) = self.rect_path(r) {
            self.stroke(&path, pen);
        }
    }
    fn segments(&mut self, segments: &[[(f64, f64); 2]], pen: Pen) {
        let s = self.scale;
        let mut path = tiny_skia::PathBuilder::new();
        for [a, b] in segments {
            path.move_to(a.0 as f32 * s, a.1 as f32 * s);
            path.line_to(b.0 as f32 * s, b.1 as f32 * s);
        }
        if let Some(path) = path.finish() {
            self.stroke(&path, pen);
        }
    }
    fn circle(&mut self, c: (f64, f64), r: f64, fill: Option<Rgb>, outline: Option<Pen>) {
        let s = self.scale;
        let Some(path) =
            tiny_skia::PathBuilder::from_circle(c.0 as f32 * s, c.1 as f32 * s, r as f32 * s)
        else {
            return;
        };
        if let Some(fill) = fill {
            self.fill(&path, &paint_of(fill, 1.0), (0.0, 0.0));
        }
        if let Some(pen) = outline {
            self.stroke(&path, pen);
        }
    }
    fn dots(&mut self, centres: &[(f64, f64)], r: f64, fill: Rgb) {
        let s = self.scale;
        let mut path = tiny_skia::PathBuilder::new();
        for (x, y) in centres {
            path.push_circle(*x as f32 * s, *y as f32 * s, r as f32 * s);
        }
        if let Some(path) = path.finish() {
            self.fill(&path, &paint_of(fill, 1.0), (0.0, 0.0));
        }
    }
    fn text(&mut self, at: (f64, f64), size: f64, anchor: Anchor, fill: Rgb, text: &str) {
        let s = self.scale;
        let (x, y) = (at.0 as f32 * s, at.1 as f32 * s);
        // Laid out once from x = 0 on the baseline, then moved to where the anchor puts it.
        let (path, width) = self.glyphs(text, size as f32 * s, 0.0, y);
        let start = match anchor {
            Anchor::Start => x,
            Anchor::Middle => x - width / 2.0,
            Anchor::End => x - width,
        };
        if let Some(path) = path {
            self.fill(&path, &paint_of(fill, 1.0), (start, 0.0));
        }
    }
    fn clip(&mut self, r: Option<[f64; 4]>) {
        self.mask = r.and_then(|r| {
            let path = self.rect_path(r)?;
            let mut mask = tiny_skia::Mask::new(self.pixmap.width(), self.pixmap.height())?;
            mask.fill_path(
                &path,
                tiny_skia::FillRule::Winding,
                false,
                tiny_skia::Transform::identity(),
            );
            Some(mask)
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// The figure of step `step` as a raster image: the same layout as [`svg`], `scale` device
/// pixels per figure unit (2 for slides on a high-density screen), cut down so the image
/// stays under [`MAX_RASTER_PIXELS`]. The fonts are egui's own (Ubuntu Light, with Hack for
/// the listing's symbols).
pub fn pixmap(
    lesson: &dyn Lesson,
    trace: &Trace,
    step: usize,
    cell: f64,
    scale: f64,
) -> Result<tiny_skia::Pixmap, String> {
    let l = layout(lesson, trace, step, cell);
    let scale = if scale.is_finite() {
        scale.clamp(0.25, 8.0)
    } else {
        1.0
    };
    let fit = (MAX_RASTER_PIXELS / (l.width * l.height)).sqrt();
    let scale = scale.min(fit);
    let (w, h) = (
        (l.width * scale).ceil() as u32,
        (l.height * scale).ceil() as u32,
    );
    let pixmap = tiny_skia::Pixmap::new(w.max(1), h.max(1))
        .ok_or_else(|| format!("cannot make a {w} × {h} image"))?;
    let font = |bytes: &'static [u8]| {
        skrifa::FontRef::new(bytes).map_err(|e| format!("the bundled font cannot be read: {e}"))
    };
    let mut p = Raster {
        pixmap,
        scale: scale as f32,
        mask: None,
        fonts: [
            font(epaint_default_fonts::UBUNTU_LIGHT)?,
            font(epaint_default_fonts::HACK_REGULAR)?,
        ],
    };
    paint(lesson, trace, &l, &mut p);
    Ok(p.pixmap)
}

/// [`pixmap`] encoded as a PNG file (natively; the web page lets the browser encode it).
#[cfg(not(target_arch = "wasm32"))]
pub fn png(
    lesson: &dyn Lesson,
    trace: &Trace,
    step: usize,
    cell: f64,
    scale: f64,
) -> Result<Vec<u8>, String> {
    pixmap(lesson, trace, step, cell, scale)?
        .encode_png()
        .map_err(|e| format!("cannot encode the PNG: {e}"))
}
