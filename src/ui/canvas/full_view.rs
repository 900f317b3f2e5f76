//! The canvas's full view: the lesson's whole picture (a finer render, or every pixel's
//! estimate), refined a part at a time within the frame's budget, shown as a texture beside or
//! behind the grid.

use egui::{Color32, FontId, Rect, Stroke, StrokeKind, Ui, Vec2};

use crate::lessons::refine::Refining;
use crate::lessons::{FullView, Lesson};

/// How much of a frame the full view may spend refining (see [`crate::lessons::refine`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RefineBudget {
    /// The whole picture in the frame that asks for it (tests that want a settled frame).
    Whole,
    /// Parts until the frame has likely taken this many milliseconds of CPU in all: what the
    /// frame before spent on everything but refining is counted against it (see
    /// [`crate::ui::clock::refine_allowance_ms`]). One part at least, so that the picture always
    /// moves on: during a drag whose re-recording fills the frame, one part a frame.
    Millis(f64),
    /// This many parts a frame (tests of the refining itself: the same on any machine).
    Parts(usize),
}

impl Default for RefineBudget {
    /// Seven milliseconds for the whole frame: under half of a 60 Hz frame, with room for the
    /// browser's own work.
    fn default() -> Self {
        Self::Millis(7.0)
    }
}

/// A full view on its way to the screen: the inputs it is for, how far it has come, and its
/// texture.
#[derive(Default)]
pub(super) struct Shown {
    key: String,
    refining: Refining,
    texture: Option<egui::TextureHandle>,
}

/// The full view's pixels as an image for a texture.
fn full_view_image(v: &FullView) -> egui::ColorImage {
    let c = |x: f64| (x.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    let bytes: Vec<u8> = v
        .rgb
        .iter()
        .flat_map(|p| [c(p[0]), c(p[1]), c(p[2]), 255])
        .collect();
    egui::ColorImage::from_rgba_unmultiplied([v.width, v.height], &bytes)
}

/// The lesson's full view as a texture, its size and factor, and how much of it is made
/// (`0..=1`; under 1 it is a preview). When the lesson's inputs change the picture is made
/// again, a part at a time within `budget` each frame, coarse parts first; until it is
/// finished the frame asks for the next one.
pub(super) fn full_view_texture(
    ui: &Ui,
    lesson: &dyn Lesson,
    budget: RefineBudget,
) -> Option<(egui::TextureHandle, [usize; 2], i64, f64)> {
    let key = lesson.full_view_key();
    // One per canvas: side by side, each keeps its own picture. (Shared, not copied each
    // frame: the picture can be a megabyte.)
    let id = ui.scope_id().with("pixelstep-full-view");
    let slot = ui.data_mut(|d| {
        d.get_temp_mut_or_default::<std::sync::Arc<std::sync::Mutex<Shown>>>(id)
            .clone()
    });
    let Ok(mut shown) = slot.lock() else {
        return None;
    };
    if shown.key != key {
        *shown = Shown {
            key,
            // The texture stays until the new picture's first part replaces its pixels.
            texture: shown.texture.take(),
            ..Shown::default()
        };
    }
    if !shown.refining.done() {
        let start = crate::ui::clock::seconds();
        let allowed = match budget {
            RefineBudget::Millis(ms) => crate::ui::clock::refine_allowance_ms(ui.ctx(), ms),
            _ => f64::INFINITY,
        };
        let mut parts = 0;
        while shown.refining.advance(lesson) {
            parts += 1;
            let more = match budget {
                RefineBudget::Whole => true,
                RefineBudget::Millis(_) => (crate::ui::clock::seconds() - start) * 1e3 < allowed,
                RefineBudget::Parts(n) => parts < n,
            };
            if !more {
                break;
            }
        }
        crate::ui::clock::note_refining(ui.ctx(), (crate::ui::clock::seconds() - start) * 1e3);
        let shown = &mut *shown;
        if let Some(v) = shown.refining.view() {
            let image = full_view_image(v);
            match &mut shown.texture {
                // The same texture, new pixels: no new texture each frame of a drag.
                Some(t) if t.size() == [v.width, v.height] => {
                    t.set(image, egui::TextureOptions::LINEAR);
                }
                t => {
                    *t = Some(ui.ctx().load_texture(
                        "full view",
                        image,
                        egui::TextureOptions::LINEAR,
                    ));
                }
            }
        } else {
            shown.texture = None;
        }
        if !shown.refining.done() {
            ui.ctx().request_repaint();
        }
    }
    match (&shown.texture, shown.refining.view()) {
        (Some(t), Some(v)) => Some((
            t.clone(),
            [v.width, v.height],
            v.factor,
            shown.refining.progress(),
        )),
        _ => None,
    }
}

/// The full view, fitted into `area` with its `caption` above.
pub(super) fn draw_full_view(
    painter: &egui::Painter,
    area: Rect,
    texture: &egui::TextureHandle,
    size: [usize; 2],
    caption: String,
    visuals: &egui::Visuals,
) {
    let (w, h) = (size[0] as f32, size[1] as f32);
    // Wrapped to the area: on a phone the caption is wider than the screen, and its end (the
    // preview's share made so far) must not be cut off.
    let caption = painter.layout(
        caption,
        FontId::proportional(13.0),
        visuals.text_color(),
        area.width().max(40.0),
    );
    let top = caption.size().y + 4.0;
    let scale = (area.width() / w).min((area.height() - top) / h).max(0.05);
    let rect = Rect::from_min_size(
        area.min + Vec2::new(0.0, top),
        Vec2::new(w * scale, h * scale),
    );
    painter.galley(area.min, caption, visuals.text_color());
    painter.image(
        texture.id(),
        rect,
        Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
        Color32::WHITE,
    );
    painter.rect_stroke(
        rect,
        0.0,
        Stroke::new(1.0, visuals.weak_text_color()),
        StrokeKind::Outside,
    );
}
