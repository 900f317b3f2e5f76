//! The canvas: the enlarged pixel grid, the pixels written so far, the lesson's marks, and the
//! draggable handles.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, StrokeKind, Ui, Vec2};

use super::marks::{bbox, draw_mark, label_of_mark, padded, Palette, PendingLabel, LABEL_PAD};
use super::view::keeps;
pub use super::view::{View, Zoom, MAX_POINTS_PER_PIXEL};
use crate::labels::{handle_side, leader, place, Bbox, Label};
use crate::lessons::marks::Mark;
use crate::lessons::{Lesson, Param};
use crate::trace::{Fragment, Step};

pub use crate::algo::clip_segment;

mod full_view;
mod pixels;

pub use full_view::RefineBudget;
use full_view::{draw_full_view, full_view_texture};
use pixels::{fragment_color, pixels_count, pixels_texture};
pub use pixels::{TEXTURE_ABOVE_PIXELS, TEXTURE_BELOW_SCALE};

/// The lesson's marks at `step`, made again only when its inputs or the step change: some
/// lessons' marks trace rays (`global-illumination`'s reference estimate is 4096 of them),
/// which every frame would pay for though nothing moved. A lesson's marks depend on its inputs
/// and the step alone (`tests/permalink.rs` checks this for every lesson).
fn marks_of(ui: &Ui, lesson: &dyn Lesson, step: &Step) -> std::sync::Arc<Vec<Mark>> {
    type Memo = Option<(&'static str, Vec<Param>, Step, std::sync::Arc<Vec<Mark>>)>;
    let (id, params) = (lesson.id(), lesson.params());
    // One per canvas, as the full view's.
    let slot = ui.scope_id().with("pixelstep-marks");
    let kept = ui.data(|d| d.get_temp::<Memo>(slot)).flatten();
    if let Some((i, p, s, marks)) = kept {
        // (A NaN among the values is never equal to itself: such marks are made each frame.)
        if i == id && p == params && s == *step {
            return marks;
        }
    }
    let marks = std::sync::Arc::new(lesson.marks(step));
    ui.data_mut(|d| d.insert_temp::<Memo>(slot, Some((id, params, step.clone(), marks.clone()))));
    marks
}

/// Spacing of axis labels: every `n` pixels so that labels stay at least `min_px` apart.
fn label_every(scale: f32, min_px: f32) -> i64 {
    [1, 2, 5, 10, 20, 50, 100, 200]
        .into_iter()
        .find(|&n| n as f32 * scale >= min_px)
        .unwrap_or(500)
}

/// How the canvas draws and what a click does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasOptions {
    /// Dragged handles land on pixel centres.
    pub snap: bool,
    /// Line widths times this (thicker in lecture mode).
    pub thick: f32,
    /// A click on the grid is a quiz answer, reported back, not a pick.
    pub answering: bool,
    /// How far the grid is zoomed in, and on what.
    pub zoom: Zoom,
    /// A pixel to ring: where a student's code first differs from the lesson's.
    pub ring: Option<(i64, i64)>,
    /// The pixel whose steps are listed (*why is this pixel as it is?*), outlined.
    pub asked: Option<(i64, i64)>,
    /// The pixels the step shown wrote, marked for a moment: how many of the last pixels,
    /// and how strongly (1 just shown, fading to 0).
    pub flash: Option<(usize, f32)>,
    /// Whether the lesson's full view (its finished picture, finer) may be shown: not beside
    /// a student's run, whose picture is only the pixels it plotted.
    pub full_view: bool,
    /// How much of each frame the full view may spend refining.
    pub refine: RefineBudget,
}

/// What the user did on the canvas this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CanvasEvents {
    /// An input moved (the caller re-runs the algorithm).
    pub changed: bool,
    /// The zoom after this frame's wheel, pinch and drag (made to fit the canvas), or as it
    /// was asked for when there were none.
    pub zoom: Zoom,
    /// Where a click landed on the grid, device coordinates, when the caller asked for clicks
    /// (a quiz answer) instead of the lesson's pick.
    pub clicked: Option<[f64; 2]>,
    /// The pixel of the grid a click (or a long press) asked about, when it was not a quiz
    /// answer: *why is this pixel as it is?*
    pub why: Option<(i64, i64)>,
    /// The height (points) at which the canvas, as wide as it is, would show the grid (and
    /// the full view, when there is one) as large as its width allows: more is left empty.
    pub wants_height: f32,
}

/// Draws the grid, the pixels visible at `step`, the marks and the handles; lets the user drag
/// the handles. With `answering`, a click on the grid is reported instead of picking a pixel.
pub fn canvas_ui(
    ui: &mut Ui,
    lesson: &mut dyn Lesson,
    pixels: &[Fragment],
    last: &[Fragment],
    step: Option<&Step>,
    options: CanvasOptions,
) -> CanvasEvents {
    let CanvasOptions {
        snap,
        thick,
        answering,
        mut zoom,
        ring,
        asked: asked_pixel,
        flash,
        full_view,
        refine,
    } = options;
    let screen = lesson.screen();
    // Clicks pick, answer or ask why a pixel is as it is; zoomed in, a drag on the grid, away
    // from the handles, pans it. (At the fit there is nothing to pan, and the canvas senses
    // no drag, so that nothing under the handles competes for theirs.)
    let sense = if zoom.is_fit() {
        Sense::click()
    } else {
        Sense::click_and_drag()
    };
    let (response, painter) = ui.allocate_painter(ui.available_size(), sense);
    super::controls::note_canvas(ui.ctx(), response.rect);
    // A lesson with a full-resolution picture gets a column on the right or a strip on top
    // for it, whichever leaves the grid bigger.
    let mut grid_area = response.rect;
    let m = 2.0 * lesson.margin().clamp(0.0, 64.0) as f32;
    // As grid_scale below: 44 points for the axis numbers across, 48 down.
    let natural = (response.rect.width() - 44.0) / (screen.width as f32 + m)
        * (screen.height as f32 + m)
        + 48.0;
    let mut wants_height = natural;
    let picture = if full_view {
        full_view_texture(ui, lesson, refine)
    } else {
        None
    };
    if let Some((texture, size, factor, made)) = picture {
        // The full view on top takes up to 0.3 of the height, at most 320 points.
        wants_height = (natural / 0.7).min(natural + 320.0);
        let r = response.rect;
        let grid_scale = |a: Rect| {
            ((a.width() - 44.0) / (screen.width as f32 + m))
                .min((a.height() - 48.0) / (screen.height as f32 + m))
        };
        let column = (r.width() * 0.34).min(480.0);
        let strip = (r.height() * 0.3).min(320.0);
        let beside = Rect::from_min_max(r.min, egui::pos2(r.max.x - column, r.max.y));
        let below = Rect::from_min_max(egui::pos2(r.min.x, r.min.y + strip), r.max);
        let area = if grid_scale(beside) >= grid_scale(below) {
            grid_area = beside;
            Rect::from_min_max(
                egui::pos2(beside.max.x + 8.0, r.min.y + 30.0),
                r.max - Vec2::new(6.0, 30.0),
            )
        } else {
            grid_area = below;
            Rect::from_min_max(
                r.min + Vec2::new(40.0, 8.0),
                egui::pos2(r.max.x - 10.0, below.min.y),
            )
        };
        let mut caption = lesson.full_view_caption(factor);
        if made < 1.0 {
            // Said, so that nobody reads the blocks as the algorithm's.
            caption.push_str(&format!(
                " (preview: {:.0} % of its pixels so far)",
                (made * 100.0).floor()
            ));
        }
        draw_full_view(&painter, area, &texture, size, caption, ui.visuals());
    }
    let fit = View::fit(grid_area, screen.width, screen.height, lesson.margin());
    // The view keeps the zoom asked for inside the grid; the zoom itself changes only when the
    // user zooms or pans, so that a re-layout (a phone turned) keeps it as it was.
    let asked = zoom;
    let mut moved = false;
    let mut view = fit.zoomed(&mut zoom);
    // The wheel (or a pinch) zooms about the pointer; a drag pans.
    // Two fingers zoom about the point between them (the pointer is not "hovering" then).
    let pinch_centre = ui
        .input(egui::InputState::multi_touch)
        .map(|touch| touch.center_pos)
        .filter(|&c| response.rect.contains(c));
    if let Some(pointer) = pinch_centre.or_else(|| response.hover_pos()) {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let by = pinch * (scroll / 240.0).exp();
        if (by - 1.0).abs() > 1e-4 && view.frame.contains(pointer) {
            zoom = view.zoom_about(&fit, zoom, by, pointer);
            view = fit.zoomed(&mut zoom);
            moved = true;
            ui.input_mut(|i| i.smooth_scroll_delta = Vec2::ZERO);
        }
    }
    if response.dragged() && !zoom.is_fit() {
        let d = response.drag_delta();
        zoom.centre[0] -= f64::from(d.x / view.scale);
        zoom.centre[1] += f64::from(d.y / view.scale);
        view = fit.zoomed(&mut zoom);
        moved = true;
        ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
    } else if response.hovered() && !zoom.is_fit() {
        ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
    }
    let pal = Palette::new(ui.visuals().dark_mode);
    let (lo, hi) = view.device_box();
    let grid_rect = Rect::from_two_pos(view.to_screen(lo), view.to_screen(hi));
    // What is shown of the grid; zoomed in, everything on it is clipped to the frame.
    let shown = view.visible();
    let (columns, rows) = view.visible_cells();
    // The axis labels and the lines of text above the grid go outside the frame.
    // (`with_clip_rect` intersects with the painter's own clip rectangle.)
    let labels_painter = painter.clone();
    let painter = painter.with_clip_rect(if zoom.is_fit() {
        response.rect
    } else {
        view.frame
    });
    let painter = &painter;

    painter.rect_filled(grid_rect, 0.0, pal.grid_fill);
    let backdrop = if lesson.backdrop() {
        &last[pixels.len().min(last.len())..]
    } else {
        &[][..]
    };
    // Zoomed out, or with many pixels written, the pixels are one texture (one shape, made
    // again only when the step changes); zoomed in, a rectangle each.
    let as_texture = view.scale < TEXTURE_BELOW_SCALE || pixels.len() > TEXTURE_ABOVE_PIXELS;
    let mut writes: std::collections::HashMap<(i64, i64), u32> = std::collections::HashMap::new();
    let mut overdrawn = 0;
    if as_texture {
        let (texture, twice) = pixels_texture(ui, screen, pixels, last, lesson.backdrop());
        overdrawn = twice;
        painter.image(
            texture.id(),
            grid_rect,
            Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
            Color32::WHITE,
        );
    } else {
        let seen = |f: &Fragment| columns.contains(&f.x) && rows.contains(&f.y);
        // The finished picture, faint, under what is written so far.
        for f in backdrop.iter().filter(|f| seen(f)) {
            painter.rect_filled(
                view.pixel_rect(f.x, f.y),
                0.0,
                fragment_color(f).gamma_multiply(0.5),
            );
        }
        for f in pixels {
            if seen(f) {
                painter.rect_filled(view.pixel_rect(f.x, f.y), 0.0, fragment_color(f));
            }
            // Counted whether shown or not: the count is the whole grid's.
            *writes.entry((f.x, f.y)).or_default() += 1;
        }
    }
    // Pixel borders at half-integers (not when they would be closer than a few screen points),
    // centres as dots, integer coordinates on the axes.
    let thin = Stroke::new(thick, pal.faint);
    // Only the lines, dots and labels of the cells shown: zoomed in on a large grid, that is
    // a few dozen, not thousands.
    if view.scale >= 3.0 {
        for x in columns.start..=columns.end {
            let a = view.to_screen([x as f64 - 0.5, rows.start as f64 - 0.5]);
            let b = view.to_screen([x as f64 - 0.5, rows.end as f64 - 0.5]);
            painter.line_segment([a, b], thin);
        }
        for y in rows.start..=rows.end {
            let a = view.to_screen([columns.start as f64 - 0.5, y as f64 - 0.5]);
            let b = view.to_screen([columns.end as f64 - 0.5, y as f64 - 0.5]);
            painter.line_segment([a, b], thin);
        }
    } else {
        painter.rect_stroke(grid_rect, 0.0, thin, StrokeKind::Outside);
    }
    let dot_radius = (view.scale * 0.06).clamp(1.0, 3.0);
    if view.scale >= 6.0 {
        for y in rows.clone() {
            for x in columns.clone() {
                painter.circle_filled(view.to_screen([x as f64, y as f64]), dot_radius, pal.dot);
            }
        }
    }
    // What the lesson's labels must not cover, and the labels themselves (placed together
    // once the handles are known; see `crate::labels`).
    let mut obstacles: Vec<Bbox> = Vec::new();
    let mut counts: Vec<PendingLabel> = Vec::new();
    // The labels sit along the bottom and left of what is shown of the grid.
    let font = FontId::proportional(13.0);
    let every = label_every(view.scale, 26.0);
    // (Zoomed in, a cell cut by the frame's edge has no label: its centre may be off it.)
    let inner = shown.shrink(4.0);
    // Only the pixel grid's columns: a lesson's own panel right of it has its own axes.
    let grid_columns = lesson.grid_columns();
    for x in columns
        .clone()
        .filter(|x| x % every == 0 && *x < grid_columns)
    {
        let at = view.to_screen([x as f64, 0.0]).x;
        if zoom.is_fit() || (inner.left()..=inner.right()).contains(&at) {
            let p = Pos2::new(at, shown.bottom() + 4.0);
            let r = labels_painter.text(p, Align2::CENTER_TOP, x, font.clone(), pal.ink);
            obstacles.push(bbox(r));
        }
    }
    for y in rows.clone().filter(|y| y % every == 0) {
        let at = view.to_screen([0.0, y as f64]).y;
        if zoom.is_fit() || (inner.top()..=inner.bottom()).contains(&at) {
            let p = Pos2::new(shown.left() - 5.0, at);
            let r = labels_painter.text(p, Align2::RIGHT_CENTER, y, font.clone(), pal.ink);
            obstacles.push(bbox(r));
        }
    }

    // Pixels written more than once: outlined and counted, since overdraw is what the
    // booklet's conventions exist to avoid (and what the circle's mirror images do on purpose).
    let mut twice: Vec<((i64, i64), u32)> = if lesson.outline_overdraw() {
        writes.into_iter().filter(|(_, n)| *n > 1).collect()
    } else {
        Vec::new()
    };
    twice.sort_unstable();
    for &((x, y), n) in twice
        .iter()
        .filter(|((x, y), _)| columns.contains(x) && rows.contains(y))
    {
        let rect = view.pixel_rect(x, y);
        painter.rect_stroke(
            rect.shrink(1.0),
            0.0,
            Stroke::new(2.0, pal.boundary),
            StrokeKind::Inside,
        );
        if view.scale >= 20.0 {
            // Big enough to read from the back of the room in lecture mode; in the pixel's top
            // right corner, where there is room.
            let galley = painter.layout_no_wrap(
                format!("×{n}"),
                FontId::proportional(13.0 * thick.max(1.0)),
                pal.boundary,
            );
            let size = padded(galley.size());
            let first = Bbox::new(
                f64::from(rect.right()) - 2.0 - size[0],
                f64::from(rect.top()) + 1.0,
                size[0],
                size[1],
            );
            counts.push(PendingLabel {
                label: Label::at(bbox(rect), size, 1.0, first),
                galley,
                color: pal.boundary,
            });
        }
    }
    if as_texture && lesson.outline_overdraw() && overdrawn > 0 {
        let r = labels_painter.text(
            shown.right_top() + Vec2::new(0.0, -4.0),
            Align2::RIGHT_BOTTOM,
            if view.scale < TEXTURE_BELOW_SCALE {
                format!(
                    "{} written more than once (zoom in to see them outlined)",
                    pixels_count(overdrawn)
                )
            } else {
                format!("{} written more than once", pixels_count(overdrawn))
            },
            FontId::proportional(13.0),
            pal.boundary,
        );
        obstacles.push(bbox(r));
    }
    if !twice.is_empty() {
        let r = labels_painter.text(
            shown.right_top() + Vec2::new(0.0, -4.0),
            Align2::RIGHT_BOTTOM,
            format!(
                "{} written more than once (outlined)",
                pixels_count(twice.len())
            ),
            FontId::proportional(13.0),
            pal.boundary,
        );
        obstacles.push(bbox(r));
    }

    // The lesson's marks, clipped to the grid.
    let around = grid_rect.expand(2.0 + view.margin as f32 * view.scale);
    let clipped = painter.with_clip_rect(painter.clip_rect().intersect(around));
    let wide = (view.scale * 0.08).clamp(2.0, 4.0) * thick;
    let mut mark_labels: Vec<PendingLabel> = Vec::new();
    let mut dots = Vec::new();
    if let Some(step) = step {
        for mark in marks_of(ui, lesson, step).iter() {
            draw_mark(&clipped, &view, &pal, wide, mark);
            label_of_mark(
                &clipped,
                &view,
                &pal,
                mark,
                &mut mark_labels,
                &mut obstacles,
                &mut dots,
            );
        }
    } else {
        for mark in lesson.input_marks() {
            draw_mark(&clipped, &view, &pal, wide, &mark);
        }
    }

    // The first difference from the lesson, ringed (over the marks, under the handles).
    if let Some((x, y)) = ring {
        // As wide as a line mark, but never so wide that it hides a small pixel.
        let width = (view.scale * 0.12).clamp(1.5, 4.0) * thick.min(1.4);
        let r = view.pixel_rect(x, y).expand(1.0);
        clipped.rect_stroke(
            r,
            0.0,
            egui::Stroke::new(width, pal.differs),
            egui::StrokeKind::Outside,
        );
    }

    // The pixel asked about, in the selection's colour, dashed so that it reads over any mark.
    if let Some((x, y)) = asked_pixel {
        let r = view.pixel_rect(x, y).expand(3.0);
        let width = (view.scale * 0.12).clamp(2.0, 4.0) * thick.min(1.4);
        let colour = ui.visuals().selection.stroke.color;
        let corners = [
            r.left_top(),
            r.right_top(),
            r.right_bottom(),
            r.left_bottom(),
        ];
        for k in 0..4 {
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            let dash = (r.width() / 5.0).max(3.0);
            clipped.extend(egui::Shape::dashed_line(
                &[a, b],
                egui::Stroke::new(width, colour),
                dash,
                dash * 0.6,
            ));
        }
    }

    // Where the grid's first and last pixels are, for the browser test to find a pixel.
    let last = (screen.width - 1, screen.height - 1);
    for (x, y) in [(0, 0), last] {
        super::controls::note_place(
            ui.ctx(),
            &format!("grid pixel {x} {y}"),
            view.pixel_rect(x, y),
        );
    }

    // The pixels the step wrote, outlined for a moment after it is shown.
    if let Some((wrote, strength)) = flash {
        let width = (view.scale * 0.16).clamp(2.0, 5.0) * thick.min(1.4);
        let colour = pal.ink.gamma_multiply(strength.clamp(0.0, 1.0));
        for f in pixels.iter().rev().take(wrote.min(256)) {
            clipped.rect_stroke(
                view.pixel_rect(f.x, f.y).expand(2.0),
                0.0,
                egui::Stroke::new(width, colour),
                egui::StrokeKind::Outside,
            );
        }
    }

    // Handles last, so they sit on top and win the pointer.
    let mut changed = false;
    let mut handle_labels: Vec<PendingLabel> = Vec::new();
    let radius = (view.scale * 0.28).clamp(7.0, 14.0);
    let touch_target = super::controls::layout(ui.ctx()).target;
    #[cfg(target_arch = "wasm32")]
    let ui_zoom = ui.ctx().zoom_factor();
    for (k, handle) in lesson.handles().into_iter().enumerate() {
        let [x, y] = handle.at;
        let inside =
            (lo[0] - 1.0..=hi[0] + 1.0).contains(&x) && (lo[1] - 1.0..=hi[1] + 1.0).contains(&y);
        if !inside {
            continue;
        }
        let center = view.to_screen(handle.at);
        // Zoomed in, a handle off the frame is not drawn (nor grabbed).
        if !clipped.clip_rect().contains(center) {
            continue;
        }
        #[cfg(target_arch = "wasm32")]
        super::web::note_handle(center * ui_zoom);
        let id = response.id.with(("handle", k));
        // On touch a handle's hit area is a finger wide, however small its dot.
        let reach = (radius * 2.0 + 8.0).max(touch_target);
        let hit = ui.interact(
            Rect::from_center_size(center, Vec2::splat(reach)),
            id,
            Sense::drag(),
        );
        hit.widget_info(|| {
            egui::WidgetInfo::labeled(egui::Role::Button, true, format!("Drag {}", handle.name))
        });
        let hot = hit.hovered() || hit.dragged();
        if hot {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
        if hit.dragged() {
            if let Some(pointer) = hit.interact_pointer_pos() {
                let mut p = view.to_device(pointer);
                p = if snap || ui.input(|i| i.modifiers.shift) {
                    [p[0].round(), p[1].round()]
                } else {
                    // Hundredths: fractional, but readable in the variables and the link.
                    [
                        (p[0] * 100.0).round() / 100.0,
                        (p[1] * 100.0).round() / 100.0,
                    ]
                };
                let p = [p[0].clamp(lo[0], hi[0]), p[1].clamp(lo[1], hi[1])];
                if p != handle.at {
                    lesson.drag(k, p);
                    changed = true;
                }
            }
        }
        let c = |v: f64| (v.clamp(0.0, 1.0) * 255.0) as u8;
        let fill = Color32::from_rgb(c(handle.rgb[0]), c(handle.rgb[1]), c(handle.rgb[2]));
        let ink = Stroke::new(if hot { 3.5 } else { 2.0 }, pal.ink);
        if handle.hollow {
            // A ring in its colour, ink either side: what is inside the pixel shows.
            painter.circle_stroke(center, radius, Stroke::new(ink.width + 3.0, pal.ink));
            painter.circle_stroke(center, radius, Stroke::new(3.0, fill));
        } else {
            painter.circle_filled(center, radius, fill);
            painter.circle_stroke(center, radius, ink);
        }
        // The circle (with its thickest outline) is an obstacle; its name goes right below
        // it, as the export puts it.
        let circle = Bbox::around(
            [f64::from(center.x), f64::from(center.y)],
            f64::from(radius) + 2.0,
        );
        obstacles.push(circle);
        if !handle.name.is_empty() {
            let galley =
                painter.layout_no_wrap(handle.name.to_owned(), FontId::proportional(15.0), pal.ink);
            let size = padded(galley.size());
            let away = handle.away_from.map(|a| {
                let a = view.to_screen(a);
                [f64::from(a.x), f64::from(a.y)]
            });
            let at = [f64::from(center.x), f64::from(center.y)];
            handle_labels.push(PendingLabel {
                label: Label::beside(circle, size, 2.0, handle_side(at, away)),
                galley,
                color: pal.ink,
            });
        }
    }

    // Every label, placed so that none covers another, a handle, a point or an axis number,
    // nor is cut by the canvas's edge: the handles' names first, the overdraw counts, then the
    // marks' labels in order. Each sits on a backing of the grid's colour so that it reads on
    // any pixel.
    let bounds = bbox(painter.clip_rect().intersect(grid_area));
    // The lines of text above the grid (the pointer's position, the overdraw count): the
    // pointer's is reserved whether shown or not, so that labels do not jump under a hover.
    let sample = painter.layout_no_wrap(
        "(00.00, 00.00) · pixel (00, 00)".to_owned(),
        FontId::monospace(13.0),
        pal.ink,
    );
    obstacles.push(bbox(Rect::from_min_size(
        shown.left_top() - Vec2::new(0.0, 4.0 + sample.size().y),
        sample.size(),
    )));
    let pending: Vec<PendingLabel> = handle_labels
        .into_iter()
        .chain(counts)
        .chain(mark_labels)
        .collect();
    let requests: Vec<Label> = pending.iter().map(|p| p.label).collect();
    let boxes = place(&requests, &obstacles, &dots, bounds);
    for ((p, b), request) in pending.into_iter().zip(boxes).zip(&requests) {
        // (A tag with no room beside its point is left out.)
        let Some(b) = b else { continue };
        if let Some((from, to)) = leader(request, &b) {
            let at = |q: [f64; 2]| Pos2::new(q[0] as f32, q[1] as f32);
            painter.line_segment([at(from), at(to)], Stroke::new(1.0, p.color));
        }
        let r = Rect::from_min_max(
            Pos2::new(b.x0 as f32, b.y0 as f32),
            Pos2::new(b.x1 as f32, b.y1 as f32),
        );
        painter.rect_filled(r, 3.0, pal.grid_fill.gamma_multiply(0.85));
        painter.galley(
            r.min + Vec2::new(LABEL_PAD.x, LABEL_PAD.y),
            p.galley,
            p.color,
        );
    }

    // A click away from the handles answers the quiz; otherwise it asks why the pixel is as
    // it is (and moves the lesson's pick handle there, where it has one). A long press asks
    // too, on a touch screen.
    let mut clicked = None;
    let mut why = None;
    if response.clicked() || response.long_touched() {
        if let Some(pointer) = response.interact_pointer_pos() {
            let p = view.to_device(pointer);
            let on_grid = (lo[0]..=hi[0]).contains(&p[0]) && (lo[1]..=hi[1]).contains(&p[1]);
            if on_grid && shown.contains(pointer) {
                if answering {
                    clicked = Some(p);
                } else {
                    if let Some(k) = lesson.pick().filter(|_| response.clicked()) {
                        lesson.drag(k, p);
                        changed = true;
                    }
                    // (Not on a panel the lesson draws beside its grid: a plot, a top view.)
                    let screen = lesson.screen();
                    let (x, y) = crate::lessons::nearest_pixel(p, 1e6);
                    why = (x >= 0 && y >= 0 && x < lesson.grid_columns() && y < screen.height)
                        .then_some((x, y));
                }
            }
        }
    }

    // Where the pointer is, in device coordinates and as a pixel.
    if let Some(pointer) = response.hover_pos() {
        let [x, y] = view.to_device(pointer);
        // Not over a panel the lesson draws beside its grid, where a "pixel" means nothing.
        let grid_right = (lesson.grid_columns() as f64 - 0.5).min(hi[0]);
        let on_grid = (lo[0]..grid_right).contains(&x) && (lo[1]..hi[1]).contains(&y);
        if on_grid && shown.contains(pointer) {
            let text = format!(
                "({x:.2}, {y:.2}) · pixel ({}, {})",
                (x + 0.5).floor(),
                (y + 0.5).floor()
            );
            labels_painter.text(
                shown.left_top() + Vec2::new(0.0, -4.0),
                Align2::LEFT_BOTTOM,
                text,
                FontId::monospace(13.0),
                pal.ink,
            );
        }
    }
    CanvasEvents {
        changed,
        clicked,
        why,
        wants_height,
        zoom: if moved || !keeps(asked, zoom, screen) {
            zoom
        } else {
            asked
        },
    }
}
