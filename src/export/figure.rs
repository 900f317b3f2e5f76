//! The figure's layout, shared by every back end: its size (the grid, its margin, room for
//! the axes' numbers, the caption wrapped below), and what is drawn where, in order: the
//! grid, the pixels written so far, the axis numbers, the overdraw outlines, the marks, the
//! handles, the labels and the caption.

use super::painter::{ink, Anchor, Painter, Pen, Rgb};
use super::placement::{draw_labels, place_labels};
use crate::labels::{finite, Bbox};
use crate::lessons::{describe, Lesson, Mark, Role};
use crate::trace::{Fragment, Trace};

/// Room around the grid for the axes' numbers, in figure units, and a caption line's height.
pub(super) const PAD: f64 = 36.0;
const LINE: f64 = 19.0;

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
pub(super) struct Frame {
    pub(super) cell: f64,
    pub(super) margin: f64,
    pub(super) height: f64,
}

impl Frame {
    pub(super) fn at(&self, p: [f64; 2]) -> (f64, f64) {
        (
            PAD + (p[0] + 0.5 + self.margin) * self.cell,
            PAD + (self.height - 0.5 - p[1] + self.margin) * self.cell,
        )
    }
}

fn rgb8(c: [f64; 3]) -> Rgb {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)
}

/// The figure's size and what goes in it.
pub(super) struct Layout {
    pub(super) frame: Frame,
    pub(super) step: usize,
    pub(super) width: f64,
    pub(super) height: f64,
    pub(super) sentence: String,
    caption: Vec<String>,
}

pub(super) fn layout(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> Layout {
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
pub(super) fn paint(lesson: &dyn Lesson, trace: &Trace, l: &Layout, p: &mut dyn Painter) {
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
        if handle.hollow {
            // A ring in its colour, ink either side: what is inside the pixel shows.
            p.circle((x, y), radius, None, Some(Pen::solid(ink::INK, 5.0)));
            p.circle(
                (x, y),
                radius,
                None,
                Some(Pen::solid(rgb8(handle.rgb), 3.0)),
            );
        } else {
            p.circle(
                (x, y),
                radius,
                Some(rgb8(handle.rgb)),
                Some(Pen::solid(ink::INK, 2.0)),
            );
        }
    }
    // Every label over everything else, each on a backing (or halo) so that it reads on any
    // pixel's colour.
    let placed = place_labels(lesson, l, pixels, &marks, &handles);
    draw_labels(p, &placed);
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
pub(super) const AXIS_SIZE: f64 = 13.0;

/// One axis number: where its baseline is, and how it is anchored there.
pub(super) struct AxisNumber {
    pub(super) text: String,
    pub(super) at: (f64, f64),
    pub(super) anchor: Anchor,
}

/// The axis numbers along the bottom (of the pixel grid's `columns` only: a lesson's own panel
/// right of them has its own axes) and the left of the grid, every 1, 2, 5, … pixels so that
/// they stay 26 units apart.
pub(super) fn axis_numbers(
    screen: crate::algo::Screen,
    columns: i64,
    f: &Frame,
) -> Vec<AxisNumber> {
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
pub(super) fn overdrawn(lesson: &dyn Lesson, pixels: &[Fragment]) -> Vec<((i64, i64), u32)> {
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
pub(super) fn marks_clip(lesson: &dyn Lesson, f: &Frame) -> Bbox {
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
pub(super) fn handle_radius(cell: f64) -> f64 {
    (cell * 0.28).clamp(7.0, 14.0)
}

/// A point mark's radius (its dot's, or half its cross's side).
pub(super) fn point_radius(cell: f64) -> f64 {
    (cell * 0.14).clamp(4.0, 8.0)
}

/// The pen of a line of `role`; the focus is three times `wide` but at most a third of a cell
/// (`cell`), as on the canvas.
fn pen_of(role: Role, wide: f64, cell: f64) -> Pen {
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
        Role::Focus => (wide * 3.0).min((cell / 3.0).max(1.5)),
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
                p.segments(&[[f.at(from), f.at(to)]], pen_of(role, wide, f.cell));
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
            p.segments(&segments, pen_of(role, wide, f.cell));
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
        Mark::Label { .. } | Mark::Tag { .. } => {}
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
