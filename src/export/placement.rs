//! Where the figure's labels go: the handles' names, the overdraw counts and the marks'
//! labels, measured with the bundled fonts and placed by [`crate::labels`] among the handles,
//! the points' dots and the axis numbers (the same boxes for the SVG and the picture), then
//! drawn last, each on a backing.

use super::figure::{axis_numbers, handle_radius, marks_clip, overdrawn, point_radius};
use super::figure::{layout, Layout, AXIS_SIZE, PAD};
use super::fonts::{label_ascent, text_metrics, text_width};
use super::painter::{ink, Anchor, Painter, Pen, Rgb};
use crate::labels::{
    dot_box, finite, handle_side, leader, mark_label, place, ArrowSide, Bbox, Label, Tone,
};
use crate::labels::{NAME_SIZE, PADDING};
use crate::lessons::{Lesson, Mark};
use crate::trace::{Fragment, Trace};

/// The overdraw counts' size (13 at least, as on the canvas).
const COUNT_SIZE: f64 = 13.0;

/// The box of a label's text at `size`, with its backing's padding: `[w, h]`.
fn label_size(text: &str, size: f64) -> [f64; 2] {
    let (ascent, descent) = text_metrics();
    [
        text_width(text, size) + 2.0 * PADDING[0],
        (ascent + descent) * size + 2.0 * PADDING[1],
    ]
}

/// A label's colour in the figure.
fn rgb(tone: Tone) -> Rgb {
    match tone {
        Tone::Ink => ink::INK,
        Tone::StartOffset => ink::START_OFFSET,
        Tone::Increment => ink::INCREMENT,
        Tone::Boundary => ink::BOUNDARY,
        Tone::Current => ink::CURRENT,
    }
}

/// A label the figure draws: its text, size and colour, and the box the placer chose.
pub(super) struct PlacedLabel {
    text: String,
    size: f64,
    rgb: Rgb,
    bbox: Bbox,
    /// A line to what it names, when it was moved away from it ([`leader`]).
    leader: Option<([f64; 2], [f64; 2])>,
}

/// The step's labels placed, and what they were placed among.
pub(super) struct Placed {
    labels: Vec<PlacedLabel>,
    handles: Vec<(String, Bbox)>,
    axes: Vec<(String, Bbox)>,
    /// The step's pixel and the half cell around it (see [`crate::labels::mark_label`]).
    kept_clear: Vec<Bbox>,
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
pub(super) fn place_labels(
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
    // Coloured dots: tags keep off them.
    let mut dots: Vec<Bbox> = Vec::new();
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
            let size = label_size(h.name, NAME_SIZE);
            let side = handle_side(c, h.away_from.map(|a| pt(f.at(a))));
            labels.push((
                Label::beside(circle, size, 2.0, side),
                h.name.to_owned(),
                NAME_SIZE,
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
    // The marks' labels, and the points' dots and the step's pixel as obstacles.
    let mut kept_clear = Vec::new();
    for mark in marks {
        let screen = |p| pt(f.at(p));
        let shown = |p| clip.contains(p);
        let (label, dot) = mark_label(mark, screen, shown, point_radius(cell), ArrowSide::Right);
        obstacles.extend(dot);
        if matches!(mark, Mark::PixelOutline { .. }) {
            kept_clear.extend(dot);
        }
        dots.extend(dot_box(mark, screen, cell));
        if let Some(m) = label {
            let size = label_size(m.text, m.size);
            labels.push((m.request(size), m.text.to_owned(), m.size, rgb(m.tone)));
        }
    }
    let requests: Vec<Label> = labels.iter().map(|(r, ..)| *r).collect();
    let boxes = place(&requests, &obstacles, &dots, bounds);
    Placed {
        labels: labels
            .into_iter()
            .zip(boxes)
            // (A tag with no room beside its point is left out.)
            .filter_map(|((request, text, size, rgb), bbox)| {
                bbox.map(|bbox| PlacedLabel {
                    text,
                    size,
                    rgb,
                    bbox,
                    leader: leader(&request, &bbox),
                })
            })
            .collect(),
        handles: handle_boxes,
        axes,
        kept_clear,
        bounds,
    }
}

/// Draws the placed labels over everything else, each with its leader (if it has one) and on
/// a backing (or halo) so that it reads on any pixel's colour.
pub(super) fn draw_labels(p: &mut dyn Painter, placed: &Placed) {
    for label in &placed.labels {
        if let Some((from, to)) = label.leader {
            p.segments(
                &[[(from[0], from[1]), (to[0], to[1])]],
                Pen::solid(label.rgb, 1.0),
            );
        }
        let b = label.bbox;
        let baseline = b.y0 + PADDING[1] + label.size * label_ascent();
        p.label(
            [b.x0, b.y0, b.width(), b.height()],
            (b.x0 + PADDING[0], baseline),
            label.size,
            label.rgb,
            &label.text,
        );
    }
}

/// The label boxes of a figure, in figure units (y down), for tests: computed exactly as
/// [`svg`](super::svg()) and [`pixmap`](super::pixmap) place them.
#[derive(Clone, Debug, PartialEq)]
pub struct LabelBoxes {
    /// Each label's text and the box it was given (its text and backing), in placing order:
    /// the handles' names, the overdraw counts, then the marks' labels.
    pub labels: Vec<(String, Bbox)>,
    /// Each handle's name and its circle's box.
    pub handles: Vec<(String, Bbox)>,
    /// Each axis number and its box.
    pub axes: Vec<(String, Bbox)>,
    /// What no label may cover besides: each outlined pixel (the step's) and the half cell
    /// around it, where its arrows start.
    pub kept_clear: Vec<Bbox>,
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
        kept_clear: placed.kept_clear,
        bounds: placed.bounds,
    }
}
