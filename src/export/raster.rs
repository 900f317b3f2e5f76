//! The figure as a picture (natively): tiny-skia paints the same layout as the SVG writer,
//! its text filled from the bundled fonts' glyph outlines, and encodes it as a PNG file.

use super::figure::{layout, paint};
use super::fonts::{bundled_fonts, outline};
use super::painter::{Anchor, Painter, Pen, Rgb};
use super::MAX_RASTER_PIXELS;
use crate::lessons::Lesson;
use crate::trace::Trace;

/// Paints with tiny-skia, `scale` device pixels per figure unit.
struct Raster {
    pixmap: tiny_skia::Pixmap,
    scale: f32,
    mask: Option<tiny_skia::Mask>,
    fonts: [skrifa::FontRef<'static>; 2],
}

fn colour(c: Rgb, opacity: f64) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(
        c[0],
        c[1],
        c[2],
        (opacity.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
    )
}

fn paint_of(c: Rgb, opacity: f64) -> tiny_skia::Paint<'static> {
    let mut paint = tiny_skia::Paint::default();
    paint.set_color(colour(c, opacity));
    paint.anti_alias = true;
    paint
}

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
        // Segments that join go on as one contour, so that a dashed curve stays dashed.
        let mut path = tiny_skia::PathBuilder::new();
        let mut end = None;
        for [a, b] in segments {
            if end != Some(*a) {
                path.move_to(a.0 as f32 * s, a.1 as f32 * s);
            }
            path.line_to(b.0 as f32 * s, b.1 as f32 * s);
            end = Some(*b);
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
        let (path, width) = outline(&self.fonts, text, size as f32 * s, 0.0, y);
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

/// The figure of step `step` as a raster image: the same layout as [`svg`](super::svg()),
/// `scale` device pixels per figure unit (2 for slides on a high-density screen), cut down so
/// the image stays under [`MAX_RASTER_PIXELS`]. The fonts are egui's own (Ubuntu Light, with
/// Hack for the listing's symbols).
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
    let mut p = Raster {
        pixmap,
        scale: scale as f32,
        mask: None,
        fonts: bundled_fonts()?,
    };
    paint(lesson, trace, &l, &mut p);
    Ok(p.pixmap)
}

/// [`pixmap`] encoded as a PNG file (natively; the web page lets the browser encode it).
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
