//! The shown step as a figure for slides and handouts: an SVG document with what the canvas
//! draws (the grid, the pixels written so far, the marks, the handles, the axes) and the step's
//! sentence as a caption. No egui: the command line's `render` and the app's export share it.
//!
//! Colours are the canvas's light theme (the Okabe–Ito palette of `ui/canvas.rs`).

use std::fmt::Write as _;

use crate::lessons::{describe, Lesson, Mark, Role};
use crate::trace::{Fragment, Trace};

/// The light theme's colours, as the canvas has them.
mod ink {
    pub const INK: &str = "#141414";
    pub const FAINT: &str = "#cdcdcd";
    pub const GRID_FILL: &str = "#fafafa";
    pub const DOT: &str = "#787878";
    pub const START_OFFSET: &str = "#009e73";
    pub const INCREMENT: &str = "#cc79a7";
    pub const CURRENT: &str = "#d55e00";
    pub const FOCUS: &str = "#e69f00";
    pub const BOUNDARY: &str = "#0072b2";
    pub const OUTLINE: &str = "#141414";
}

/// Room around the grid for the axes' numbers, in SVG units, and a caption line's height.
const PAD: f64 = 36.0;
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

/// Maps device coordinates to the SVG's.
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

fn rgb(c: [f64; 3]) -> String {
    let b = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    format!("#{:02x}{:02x}{:02x}", b(c[0]), b(c[1]), b(c[2]))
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

/// The figure of step `step` of `trace` (clamped to the last), `cell` SVG units per pixel.
pub fn svg(lesson: &dyn Lesson, trace: &Trace, step: usize, cell: f64) -> String {
    let cell = if cell.is_finite() {
        cell.clamp(2.0, 200.0)
    } else {
        24.0
    };
    let screen = lesson.screen();
    let (w, h) = (screen.width as f64, screen.height as f64);
    let margin = lesson.margin().clamp(0.0, 64.0);
    let f = Frame {
        cell,
        margin,
        height: h,
    };
    let step = step.min(trace.len().saturating_sub(1));
    let width = 2.0 * PAD + (w + 2.0 * margin) * cell;
    let sentence = describe(lesson, trace, step);
    let caption = wrap(
        &format!("§{} {} · {}", lesson.section(), lesson.title(), sentence),
        (((width - 2.0 * PAD) / 7.4) as usize).max(30),
    );
    let height = 2.0 * PAD + (h + 2.0 * margin) * cell + LINE * caption.len() as f64 + 8.0;
    let mut out = String::new();
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.1} {height:.1}" font-family="sans-serif">"#
    );
    let _ = writeln!(
        out,
        "<title>§{} {} — step {} of {}</title>\n<desc>{}</desc>",
        escape(lesson.section()),
        escape(lesson.title()),
        step + 1,
        trace.len(),
        escape(&sentence)
    );
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let (x0, y0) = f.at([-0.5, h - 0.5]);
    let _ = writeln!(
        out,
        r#"<rect x="{x0:.2}" y="{y0:.2}" width="{:.2}" height="{:.2}" fill="{}"/>"#,
        w * cell,
        h * cell,
        ink::GRID_FILL
    );
    let pixels = trace.pixels_at(step);
    let pixel = |out: &mut String, p: &Fragment, opacity: f64| {
        if !screen.contains(p.x, p.y) {
            return;
        }
        let (x, y) = f.at([p.x as f64 - 0.5, p.y as f64 + 0.5]);
        let a = p.rgba[3].clamp(0.0, 1.0) * opacity;
        let _ = writeln!(
            out,
            r#"<rect class="px" x="{x:.2}" y="{y:.2}" width="{cell:.2}" height="{cell:.2}" fill="{}" fill-opacity="{a:.3}"/>"#,
            rgb([p.rgba[0], p.rgba[1], p.rgba[2]])
        );
    };
    if lesson.backdrop() {
        let last = trace.pixels_at(trace.len().saturating_sub(1));
        for p in &last[pixels.len().min(last.len())..] {
            pixel(&mut out, p, 0.5);
        }
    }
    for p in pixels {
        pixel(&mut out, p, 1.0);
    }
    // Pixel borders, centres, axis numbers.
    let mut grid = String::new();
    for x in 0..=screen.width {
        let (a, b) = (
            f.at([x as f64 - 0.5, -0.5]),
            f.at([x as f64 - 0.5, h - 0.5]),
        );
        let _ = write!(grid, "M{:.2} {:.2}V{:.2}", a.0, a.1, b.1);
    }
    for y in 0..=screen.height {
        let (a, b) = (
            f.at([-0.5, y as f64 - 0.5]),
            f.at([w - 0.5, y as f64 - 0.5]),
        );
        let _ = write!(grid, "M{:.2} {:.2}H{:.2}", a.0, a.1, b.0);
    }
    let _ = writeln!(
        out,
        r#"<path d="{grid}" stroke="{}" stroke-width="1" fill="none"/>"#,
        ink::FAINT
    );
    if cell >= 6.0 && screen.width * screen.height <= 65_536 {
        let r = (cell * 0.06).clamp(1.0, 3.0);
        let mut dots = String::new();
        for y in 0..screen.height {
            for x in 0..screen.width {
                let (cx, cy) = f.at([x as f64, y as f64]);
                let _ = write!(
                    dots,
                    "M{:.2} {cy:.2}a{r} {r} 0 1 0 {:.2} 0a{r} {r} 0 1 0 {:.2} 0",
                    cx - r,
                    2.0 * r,
                    -2.0 * r
                );
            }
        }
        let _ = writeln!(out, r#"<path d="{dots}" fill="{}"/>"#, ink::DOT);
    }
    let every = [1, 2, 5, 10, 20, 50, 100, 200]
        .into_iter()
        .find(|&n| n as f64 * cell >= 26.0)
        .unwrap_or(500);
    for x in (0..screen.width).filter(|x| x % every == 0) {
        let (px, py) = f.at([x as f64, -0.5]);
        let _ = writeln!(
            out,
            r#"<text x="{px:.2}" y="{:.2}" font-size="13" text-anchor="middle" fill="{}">{x}</text>"#,
            py + 16.0,
            ink::INK
        );
    }
    for y in (0..screen.height).filter(|y| y % every == 0) {
        let (px, py) = f.at([-0.5, y as f64]);
        let _ = writeln!(
            out,
            r#"<text x="{:.2}" y="{:.2}" font-size="13" text-anchor="end" fill="{}">{y}</text>"#,
            px - 5.0,
            py + 4.5,
            ink::INK
        );
    }
    // Pixels written more than once.
    if lesson.outline_overdraw() {
        let mut count: std::collections::BTreeMap<(i64, i64), u32> = Default::default();
        for p in pixels {
            *count.entry((p.x, p.y)).or_default() += 1;
        }
        for (&(x, y), _) in count.iter().filter(|(_, &n)| n > 1) {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            let _ = writeln!(
                out,
                r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="{}" stroke-width="2"/>"#,
                px + 1.0,
                py + 1.0,
                cell - 2.0,
                cell - 2.0,
                ink::BOUNDARY
            );
        }
    }
    // The marks, clipped to the grid and its margin.
    let (c0, c1) = (
        f.at([-1.5 - margin, h + 0.5 + margin]),
        f.at([w + 0.5 + margin, -1.5 - margin]),
    );
    let _ = writeln!(
        out,
        r#"<clipPath id="grid"><rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}"/></clipPath><g clip-path="url(#grid)">"#,
        c0.0,
        c0.1,
        c1.0 - c0.0,
        c1.1 - c0.1
    );
    let wide = (cell * 0.08).clamp(2.0, 4.0);
    if let Some(s) = trace.steps.get(step) {
        for mark in lesson.marks(s) {
            mark_svg(&mut out, &f, wide, &mark);
        }
    }
    let _ = writeln!(out, "</g>");
    let radius = (cell * 0.28).clamp(7.0, 14.0);
    for handle in lesson.handles() {
        if !finite(handle.at) {
            continue;
        }
        let (x, y) = f.at(handle.at);
        let _ = writeln!(
            out,
            r#"<circle cx="{x:.2}" cy="{y:.2}" r="{radius:.1}" fill="{}" stroke="{}" stroke-width="2"/><text x="{:.2}" y="{:.2}" font-size="15" fill="{}">{}</text>"#,
            rgb(handle.rgb),
            ink::INK,
            x + radius + 2.0,
            y + radius + 14.0,
            ink::INK,
            escape(handle.name)
        );
    }
    let top = PAD + (h + 2.0 * margin) * cell + 40.0;
    for (k, text) in caption.iter().enumerate() {
        let _ = writeln!(
            out,
            r#"<text x="{PAD}" y="{:.2}" font-size="13" fill="{}">{}</text>"#,
            top + LINE * k as f64,
            ink::INK,
            escape(text)
        );
    }
    out.push_str("</svg>\n");
    out
}

fn stroke_of(role: Role) -> (&'static str, &'static str) {
    match role {
        Role::Extension => (ink::DOT, r#" stroke-dasharray="6 5""#),
        Role::Boundary => (ink::BOUNDARY, r#" stroke-dasharray="5 4""#),
        Role::StartOffset => (ink::START_OFFSET, ""),
        Role::Increment => (ink::INCREMENT, ""),
        Role::Focus => (ink::FOCUS, ""),
        _ => (ink::INK, ""),
    }
}

fn mark_svg(out: &mut String, f: &Frame, wide: f64, mark: &Mark) {
    match *mark {
        Mark::Segment { from, to, role } => {
            if !(finite(from) && finite(to)) {
                return;
            }
            let (a, b) = (f.at(from), f.at(to));
            let (colour, dash) = stroke_of(role);
            let width = match role {
                Role::Extension => 1.0,
                Role::Boundary => 2.0,
                Role::Focus => wide * 3.0,
                _ => wide,
            };
            let opacity = if role == Role::Focus { 0.67 } else { 1.0 };
            let _ = writeln!(
                out,
                r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{colour}" stroke-width="{width:.1}" stroke-opacity="{opacity}"{dash}/>"#,
                a.0, a.1, b.0, b.1
            );
        }
        Mark::Arrow {
            from,
            to,
            label,
            role,
        } => {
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
            let (lx, ly) = (b.0 - head * (ux - 0.5 * uy), b.1 - head * (uy + 0.5 * ux));
            let (rx, ry) = (b.0 - head * (ux + 0.5 * uy), b.1 - head * (uy - 0.5 * ux));
            let _ = writeln!(
                out,
                r#"<path d="M{:.2} {:.2}L{:.2} {:.2}M{lx:.2} {ly:.2}L{:.2} {:.2}L{rx:.2} {ry:.2}" stroke="{colour}" stroke-width="{wide:.1}" fill="none"/>"#,
                a.0, a.1, b.0, b.1, b.0, b.1
            );
            if !label.is_empty() {
                let (mx, my) = (a.0 + dx / 2.0 - uy * 14.0, a.1 + dy / 2.0 + ux * 14.0);
                let _ = writeln!(
                    out,
                    r#"<text x="{mx:.2}" y="{:.2}" font-size="15" text-anchor="middle" fill="{colour}">{}</text>"#,
                    my + 5.0,
                    escape(label)
                );
            }
        }
        Mark::Point { at, label, role } => {
            if !finite(at) {
                return;
            }
            let (x, y) = f.at(at);
            let r = (f.cell * 0.14).clamp(4.0, 8.0);
            if role == Role::Boundary {
                let _ = writeln!(
                    out,
                    r#"<path d="M{:.2} {:.2}l{:.2} {:.2}M{:.2} {:.2}l{:.2} {:.2}" stroke="{}" stroke-width="2.5"/><text x="{:.2}" y="{:.2}" font-size="15" fill="{}">{}</text>"#,
                    x - r,
                    y - r,
                    2.0 * r,
                    2.0 * r,
                    x - r,
                    y + r,
                    2.0 * r,
                    -2.0 * r,
                    ink::BOUNDARY,
                    x + r + 2.0,
                    y - r - 2.0,
                    ink::BOUNDARY,
                    escape(label)
                );
            } else {
                let _ = writeln!(
                    out,
                    r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.1}" fill="{}" stroke="{}" stroke-width="1.5"/><text x="{:.2}" y="{:.2}" font-size="15" fill="{}">{}</text>"#,
                    ink::CURRENT,
                    ink::INK,
                    x + r + 2.0,
                    y + r + 14.0,
                    ink::CURRENT,
                    escape(label)
                );
            }
        }
        Mark::Polyline { ref points, role } => {
            for pair in points.windows(2) {
                mark_svg(
                    out,
                    f,
                    wide,
                    &Mark::Segment {
                        from: pair[0],
                        to: pair[1],
                        role,
                    },
                );
            }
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
            let (x, y) = f.at(center);
            let colour = if role == Role::Ideal {
                ink::INK
            } else {
                ink::DOT
            };
            let _ = writeln!(
                out,
                r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.2}" fill="none" stroke="{colour}" stroke-width="{:.1}"/>"#,
                wide * 0.75
            );
        }
        Mark::PixelFill { x, y, rgb: c } => {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            let _ = writeln!(
                out,
                r#"<rect x="{px:.2}" y="{py:.2}" width="{0:.2}" height="{0:.2}" fill="{1}"/>"#,
                f.cell,
                rgb(c)
            );
        }
        Mark::Dot { at, radius, rgb: c } => {
            if !finite(at) {
                return;
            }
            let (x, y) = f.at(at);
            let _ = writeln!(
                out,
                r#"<circle cx="{x:.2}" cy="{y:.2}" r="{:.2}" fill="{}" stroke="{}" stroke-width="1"/>"#,
                (radius * f.cell).max(2.0),
                rgb(c),
                ink::FAINT
            );
        }
        Mark::Label { at, ref text } => {
            if !finite(at) {
                return;
            }
            let (x, y) = f.at(at);
            let _ = writeln!(
                out,
                r#"<text x="{x:.2}" y="{:.2}" font-size="14" fill="{}">{}</text>"#,
                y + 5.0,
                ink::INK,
                escape(text)
            );
        }
        Mark::PixelOutline { x, y } => {
            let (px, py) = f.at([x as f64 - 0.5, y as f64 + 0.5]);
            let _ = writeln!(
                out,
                r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="{}" stroke-width="{wide:.1}"/>"#,
                px + wide / 2.0,
                py + wide / 2.0,
                f.cell - wide,
                f.cell - wide,
                ink::OUTLINE
            );
        }
    }
}
