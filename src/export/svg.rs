//! The SVG writer: the figure as an SVG document, each written pixel a `<rect class="px">`,
//! the labels on a halo of the figure's white.

use std::fmt::Write as _;

use super::figure::{layout, paint};
use super::painter::{ink, Anchor, Painter, Pen, Rgb};
use crate::lessons::Lesson;
use crate::trace::Trace;

/// A colour as `#rrggbb`.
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
        // Segments that join go on as one subpath, so that a dashed curve stays dashed.
        let mut d = String::new();
        let mut end = None;
        for [a, b] in segments {
            if end != Some(*a) {
                let _ = write!(d, "M{:.2} {:.2}", a.0, a.1);
            }
            let _ = write!(d, "L{:.2} {:.2}", b.0, b.1);
            end = Some(*b);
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
