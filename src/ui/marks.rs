//! What the canvas draws for a lesson's marks (points, segments, vectors, boxes, text) and
//! where their labels go, in the colours of the Okabe–Ito palette.

use egui::{Color32, FontId, Pos2, Rect, Shape, Stroke, StrokeKind, Vec2};

use super::view::View;
use crate::algo::clip_segment;
use crate::labels::{dot_box, mark_label, ArrowSide, Bbox, Label, Tone, PADDING};
use crate::lessons::{Mark, Role};

/// Colours for the marks, chosen from the Okabe–Ito palette (safe for colour-blind viewers).
pub(super) struct Palette {
    pub(super) ink: Color32,
    pub(super) faint: Color32,
    pub(super) grid_fill: Color32,
    pub(super) dot: Color32,
    pub(super) start_offset: Color32,
    pub(super) increment: Color32,
    pub(super) current: Color32,
    pub(super) focus: Color32,
    pub(super) boundary: Color32,
    pub(super) outline: Color32,
    /// The ring around the pixel where a student's code first differs from the lesson's.
    pub(super) differs: Color32,
}

impl Palette {
    pub(super) fn new(dark: bool) -> Self {
        if dark {
            Self {
                ink: Color32::from_gray(235),
                faint: Color32::from_gray(80),
                grid_fill: Color32::from_gray(28),
                dot: Color32::from_gray(140),
                start_offset: Color32::from_rgb(0, 200, 150),
                increment: Color32::from_rgb(230, 140, 200),
                current: Color32::from_rgb(240, 170, 0),
                focus: Color32::from_rgba_unmultiplied(240, 170, 0, 150),
                boundary: Color32::from_rgb(86, 180, 233),
                outline: Color32::from_rgb(255, 220, 0),
                differs: Color32::from_rgb(255, 95, 110),
            }
        } else {
            Self {
                ink: Color32::from_gray(20),
                faint: Color32::from_gray(205),
                grid_fill: Color32::from_gray(250),
                dot: Color32::from_gray(120),
                start_offset: Color32::from_rgb(0, 158, 115),
                increment: Color32::from_rgb(204, 121, 167),
                current: Color32::from_rgb(213, 94, 0),
                focus: Color32::from_rgba_unmultiplied(230, 159, 0, 170),
                boundary: Color32::from_rgb(0, 114, 178),
                outline: Color32::from_rgb(20, 20, 20),
                differs: Color32::from_rgb(200, 0, 60),
            }
        }
    }

    /// The colour of a mark's label.
    pub(super) fn tone(&self, tone: Tone) -> Color32 {
        match tone {
            Tone::Ink => self.ink,
            Tone::StartOffset => self.start_offset,
            Tone::Increment => self.increment,
            Tone::Boundary => self.boundary,
            Tone::Current => self.current,
        }
    }
}

/// Room between a label's text and the edge of its backing, as in the export.
pub(super) const LABEL_PAD: Vec2 = Vec2::new(PADDING[0] as f32, PADDING[1] as f32);

/// A label waiting for its place: what [`place`] is asked, and the text to draw there.
pub(super) struct PendingLabel {
    pub(super) label: Label,
    pub(super) galley: std::sync::Arc<egui::Galley>,
    pub(super) color: Color32,
}

/// A screen rectangle as the placer's box.
pub(super) fn bbox(r: Rect) -> Bbox {
    Bbox {
        x0: f64::from(r.min.x),
        y0: f64::from(r.min.y),
        x1: f64::from(r.max.x),
        y1: f64::from(r.max.y),
    }
}

/// A text's size with its backing's padding, `[w, h]`.
pub(super) fn padded(size: Vec2) -> [f64; 2] {
    [
        f64::from(size.x + 2.0 * LABEL_PAD.x),
        f64::from(size.y + 2.0 * LABEL_PAD.y),
    ]
}

/// A point mark's radius (its dot's, or half its cross's side).
pub(super) fn point_radius(view: &View) -> f32 {
    (view.scale * 0.14).clamp(4.0, 8.0)
}

/// The label `mark` carries (if it is shown), laid out, with the candidates the export uses
/// ([`mark_label`]); a point's dot becomes an obstacle, a coloured dot one for tags.
pub(super) fn label_of_mark(
    painter: &egui::Painter,
    view: &View,
    pal: &Palette,
    mark: &Mark,
    labels: &mut Vec<PendingLabel>,
    obstacles: &mut Vec<Bbox>,
    dots: &mut Vec<Bbox>,
) {
    let screen = |p: [f64; 2]| {
        let p = view.to_screen(p);
        [f64::from(p.x), f64::from(p.y)]
    };
    let shown = |p: [f64; 2]| {
        let p = Pos2::new(p[0] as f32, p[1] as f32);
        p.is_finite() && painter.clip_rect().contains(p)
    };
    let radius = f64::from(point_radius(view));
    let (label, dot) = mark_label(mark, screen, shown, radius, ArrowSide::Left);
    obstacles.extend(dot);
    dots.extend(dot_box(mark, screen, f64::from(view.scale)));
    let Some(label) = label else {
        return;
    };
    let color = pal.tone(label.tone);
    let font = FontId::proportional(label.size as f32);
    let galley = painter.layout_no_wrap(label.text.to_owned(), font, color);
    labels.push(PendingLabel {
        label: label.request(padded(galley.size())),
        galley,
        color,
    });
}

/// A line through `path` (screen points) in the style of `role`: dashed for an extension or a
/// boundary, thick for the focus, plain ink otherwise.
///
/// The focus is three times `wide`, but at most a third of a cell (`cell`, in points): on small
/// cells (a projector's lecture text, a texture's texels) a thicker line hid what it outlined.
fn stroke_path(
    painter: &egui::Painter,
    path: &[egui::Pos2],
    role: Role,
    pal: &Palette,
    wide: f32,
    cell: f32,
) {
    // The dashed roles: stroke, dash and gap.
    let dashed = match role {
        Role::Extension => Some((Stroke::new(1.0, pal.dot), 6.0, 5.0)),
        Role::Boundary => Some((Stroke::new(2.0, pal.boundary), 5.0, 4.0)),
        _ => None,
    };
    if let Some((stroke, dash, gap)) = dashed {
        painter.extend(Shape::dashed_line(path, stroke, dash, gap));
        return;
    }
    match role {
        Role::Focus => {
            painter.add(Shape::line(
                path.to_vec(),
                Stroke::new((wide * 3.0).min((cell / 3.0).max(1.5)), pal.focus),
            ));
        }
        _ => {
            painter.add(Shape::line(path.to_vec(), Stroke::new(wide, pal.ink)));
        }
    }
}

pub(super) fn draw_mark(
    painter: &egui::Painter,
    view: &View,
    pal: &Palette,
    wide: f32,
    mark: &Mark,
) {
    let (lo, hi) = view.device_box();
    let room = 1.0 + view.margin;
    let (lo, hi) = ([lo[0] - room, lo[1] - room], [hi[0] + room, hi[1] + room]);
    let inside = |p: [f64; 2]| (lo[0]..=hi[0]).contains(&p[0]) && (lo[1]..=hi[1]).contains(&p[1]);
    // Lines are clipped to what is shown too, so that zoomed in a dashed line is dashed only
    // where it can be seen.
    let shown = view.visible();
    let (s0, s1) = (
        view.to_device(shown.left_bottom()),
        view.to_device(shown.right_top()),
    );
    let line_box = (
        [lo[0].max(s0[0] - 1.0), lo[1].max(s0[1] - 1.0)],
        [hi[0].min(s1[0] + 1.0), hi[1].min(s1[1] + 1.0)],
    );
    match *mark {
        Mark::Segment { from, to, role } => {
            if let Some((a, b)) = clip_segment(from, to, line_box.0, line_box.1) {
                stroke_path(
                    painter,
                    &[view.to_screen(a), view.to_screen(b)],
                    role,
                    pal,
                    wide,
                    view.scale,
                );
            }
        }
        Mark::Arrow { from, to, role, .. } => {
            if !(inside(from) && inside(to)) {
                return;
            }
            let color = match role {
                Role::StartOffset => pal.start_offset,
                Role::Increment => pal.increment,
                _ => pal.ink,
            };
            let (a, b) = (view.to_screen(from), view.to_screen(to));
            if (b - a).length() < 1.0 {
                return;
            }
            painter.arrow(a, b - a, Stroke::new(wide, color));
        }
        Mark::Point { at, role, .. } => {
            if !inside(at) {
                return;
            }
            let p = view.to_screen(at);
            let color = if role == Role::Boundary {
                pal.boundary
            } else {
                pal.current
            };
            let r = point_radius(view);
            if role == Role::Boundary {
                let s = Stroke::new(2.5, color);
                painter.line_segment([p - Vec2::splat(r), p + Vec2::splat(r)], s);
                painter.line_segment([p + Vec2::new(-r, r), p + Vec2::new(r, -r)], s);
            } else {
                painter.circle_filled(p, r, color);
                painter.circle_stroke(p, r, Stroke::new(1.5, pal.ink));
            }
        }
        Mark::Polyline { ref points, role } => {
            // One path per run of visible segments, so that a dashed curve is dashed along its
            // length (drawn a segment at a time, its many short segments looked solid).
            let mut runs: Vec<Vec<[f64; 2]>> = Vec::new();
            for pair in points.windows(2) {
                let Some((a, b)) = clip_segment(pair[0], pair[1], line_box.0, line_box.1) else {
                    continue;
                };
                match runs.last_mut() {
                    Some(run) if run.last() == Some(&a) => run.push(b),
                    _ => runs.push(vec![a, b]),
                }
            }
            for run in runs {
                let path: Vec<egui::Pos2> = run.into_iter().map(|p| view.to_screen(p)).collect();
                stroke_path(painter, &path, role, pal, wide, view.scale);
            }
        }
        Mark::Circle {
            center,
            radius,
            role,
        } => {
            let r = radius as f32 * view.scale;
            if !(r.is_finite() && r > 0.0 && r < 1e6) {
                return;
            }
            let color = if role == Role::Ideal {
                pal.ink
            } else {
                pal.dot
            };
            painter.circle_stroke(view.to_screen(center), r, Stroke::new(wide * 0.75, color));
        }
        Mark::PixelFill { x, y, rgb } => {
            if !(inside([x as f64, y as f64])) {
                return;
            }
            let c = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            let fill = Color32::from_rgb(c(rgb[0]), c(rgb[1]), c(rgb[2]));
            painter.rect_filled(view.pixel_rect(x, y), 0.0, fill);
        }
        Mark::Dot { at, radius, rgb } => {
            let r = radius as f32 * view.scale;
            if !(inside(at) && r.is_finite() && r > 0.0) {
                return;
            }
            let c = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            let fill = Color32::from_rgb(c(rgb[0]), c(rgb[1]), c(rgb[2]));
            let p = view.to_screen(at);
            let r = r.max(2.0);
            painter.circle_filled(p, r, fill);
            painter.circle_stroke(p, r, Stroke::new(1.0, pal.faint));
        }
        // Drawn with the other labels, once placed.
        Mark::Label { .. } | Mark::Tag { .. } => {}
        Mark::PixelOutline { x, y } => {
            if !(inside([x as f64, y as f64])) {
                return;
            }
            painter.rect_stroke(
                view.pixel_rect(x, y),
                0.0,
                Stroke::new(wide, pal.outline),
                StrokeKind::Inside,
            );
        }
    }
}
