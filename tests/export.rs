//! The SVG figure of a step: one rectangle per pixel written so far, only finite numbers, the
//! step's sentence in it; and `pixelstep render` writing it.

use pixelstep::cli::{run, Command};
use pixelstep::export::{pixmap, png, svg};
use pixelstep::lessons::{self, Lesson};
use pixelstep::trace::Trace;

/// Lesson `id` on its defaults, its trace, and the trace's last step.
fn at_the_end(id: &str) -> (Box<dyn Lesson>, Trace, usize) {
    let lesson = lessons::by_id(id).expect("registered");
    let trace = lesson.trace();
    let last = trace.len() - 1;
    (lesson, trace, last)
}

fn count(haystack: &str, needle: &str) -> usize {
    haystack.matches(needle).count()
}

#[test]
fn every_lesson_draws_its_written_pixels_and_nothing_infinite() {
    for lesson in lessons::all() {
        let trace = lesson.trace();
        let screen = lesson.screen();
        for step in [0, trace.len() / 2, trace.len().saturating_sub(1)] {
            let doc = svg(lesson.as_ref(), &trace, step, 20.0);
            let id = lesson.id();
            assert!(
                doc.starts_with("<svg ") && doc.ends_with("</svg>\n"),
                "{id}"
            );
            assert_eq!(count(&doc, "<svg"), 1, "{id}");
            for bad in ["NaN", "inf", "<script"] {
                assert!(!doc.contains(bad), "{id} step {step}: {bad}");
            }
            let on_screen = |p: &&pixelstep::trace::Fragment| screen.contains(p.x, p.y);
            let written = trace.pixels_at(step).iter().filter(on_screen).count();
            let faint = if lesson.backdrop() {
                let last = trace.pixels_at(trace.len().saturating_sub(1));
                last[trace.pixels_at(step).len().min(last.len())..]
                    .iter()
                    .filter(on_screen)
                    .count()
            } else {
                0
            };
            assert_eq!(
                count(&doc, r#"class="px""#),
                written + faint,
                "{id} step {step}"
            );
            // Balanced groups, and the caption carries the step.
            assert_eq!(count(&doc, "<g "), count(&doc, "</g>"), "{id}");
            assert!(
                doc.contains(&format!("Step {} of {}", step + 1, trace.len())),
                "{id}"
            );
        }
    }
}

#[test]
fn a_written_pixel_keeps_its_colour() {
    let (lesson, trace, last) = at_the_end("dda-line");
    let doc = svg(lesson.as_ref(), &trace, last, 24.0);
    let p = trace.pixels[0];
    let hex = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    let colour = format!(
        "#{:02x}{:02x}{:02x}",
        hex(p.rgba[0]),
        hex(p.rgba[1]),
        hex(p.rgba[2])
    );
    assert!(
        doc.contains(&format!(r#"fill="{colour}" fill-opacity="1.000""#)),
        "{colour}"
    );
    // Text from a lesson is escaped.
    assert!(!doc.contains("< "), "raw < in the document");
}

#[test]
fn render_writes_a_figure_and_refuses_bad_arguments() {
    let args = |a: &[&str]| a.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>();
    let Ok(Command::Write {
        path,
        contents,
        note,
    }) = run(&args(&[
        "render", "circle", "--set", "r=5", "--step", "9999", "--out", "fig.svg",
    ]))
    else {
        panic!("render should succeed");
    };
    assert_eq!(path, "fig.svg");
    assert!(contents.starts_with(b"<svg"));
    assert!(note.contains("circle step"), "{note}");
    // Steps count from 1, as on the screen and in `why`: --step 5 is the screen's "Step 5".
    let Ok(Command::Write { contents, note, .. }) = run(&args(&[
        "render", "circle", "--set", "r=5", "--step", "5", "--out", "fig.svg",
    ])) else {
        panic!("render should succeed");
    };
    assert!(note.contains("circle step 5 of"), "{note}");
    let svg = String::from_utf8(contents).expect("text");
    assert!(svg.contains("Step 5 of"), "the caption is the screen's");
    for bad in [
        &["render"][..],
        &["render", "nope", "--out", "a.svg"],
        &["render", "circle"],
        &["render", "circle", "--out", "a.gif"],
        &["render", "circle", "--scale", "0", "--out", "a.png"],
        &["render", "circle", "--scale", "inf", "--out", "a.png"],
        &["render", "circle", "--out"],
        &["render", "circle", "--step", "-1", "--out", "a.svg"],
        &["render", "circle", "--step", "0", "--out", "a.svg"],
        &["render", "circle", "--cell", "NaN", "--out", "a.svg"],
        &["render", "circle", "--cell", "1e9", "--out", "a.svg"],
        &["render", "circle", "--set", "r=NaN", "--out", "a.svg"],
        &["render", "circle", "--bogus", "--out", "a.svg"],
    ] {
        assert!(run(&args(bad)).is_err(), "{bad:?}");
    }
}

/// The figure-unit point of device point `p` for a grid `h` rows high, as the export lays it
/// out: 36 units of room, then `cell` units a pixel, y down.
fn figure_at(p: [f64; 2], cell: f64, h: f64) -> (f64, f64) {
    (36.0 + (p[0] + 0.5) * cell, 36.0 + (h - 0.5 - p[1]) * cell)
}

#[test]
fn a_png_has_the_size_asked_for_and_the_colours_of_its_pixels() {
    let (lesson, trace, last) = at_the_end("dda-line");
    let (cell, scale) = (24.0, 2.0);
    let bytes = png(lesson.as_ref(), &trace, last, cell, scale).expect("encodes");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let image = tiny_skia::Pixmap::decode_png(&bytes).expect("decodes");
    // 24 × 16 pixels of 24 units and 36 units of room each side, at 2 image pixels a unit.
    assert_eq!(image.width(), ((2.0 * 36.0 + 24.0 * cell) * scale) as u32);
    assert!(image.height() as f64 > (2.0 * 36.0 + 16.0 * cell) * scale);
    let at = |(x, y): (f64, f64)| {
        let c = image
            .pixel((x * scale) as u32, (y * scale) as u32)
            .expect("inside")
            .demultiply();
        [c.red(), c.green(), c.blue()]
    };
    // The room around the grid is white; an unwritten pixel is the grid's near-white.
    assert_eq!(at((4.0, 4.0)), [255, 255, 255]);
    let corner = figure_at([22.0, 0.0], cell, 16.0);
    assert_eq!(at((corner.0 + 6.0, corner.1 + 6.0)), [250, 250, 250]);
    // Written pixels keep their exact colour, sampled 0.3 of a pixel away from the ideal line
    // (on the side away from it) so the line's stroke is not in the way.
    let (p0, p1) = ([1.5, 2.25], [17.5, 9.0]);
    let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
    let len = f64::hypot(dx, dy);
    let n = [-dy / len, dx / len];
    for f in &trace.pixels[3..trace.pixels.len() - 3] {
        let c = [f.x as f64, f.y as f64];
        let side = n[0] * (c[0] - p0[0]) + n[1] * (c[1] - p0[1]);
        let away = if side >= 0.0 { 0.3 } else { -0.3 };
        let sample = [c[0] + away * n[0], c[1] + away * n[1]];
        let want = f.rgba.map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8);
        assert_eq!(
            at(figure_at(sample, cell, 16.0)),
            [want[0], want[1], want[2]],
            "pixel ({}, {})",
            f.x,
            f.y
        );
    }
}

#[test]
fn every_lesson_paints_a_png_with_text_and_huge_figures_are_cut_down() {
    for lesson in lessons::all() {
        let trace = lesson.trace();
        let step = trace.len() / 2;
        let image = pixmap(lesson.as_ref(), &trace, step, 12.0, 1.0).expect("paints");
        // The caption's glyphs are drawn: dark ink in the strip under the grid.
        let h = lesson.screen().height as f64;
        let margin = lesson.margin().clamp(0.0, 64.0);
        let top = (36.0 + (h + 2.0 * margin) * 12.0 + 26.0) as u32;
        let dark = (top..image.height())
            .flat_map(|y| (0..image.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| image.pixel(x, y).is_some_and(|c| c.red() < 60))
            .count();
        assert!(dark > 50, "{}: {dark} dark caption pixels", lesson.id());
    }
    let (lesson, trace, _) = at_the_end("dda-line");
    let big = pixmap(lesson.as_ref(), &trace, 0, 200.0, 8.0).expect("paints");
    let pixels = big.width() as f64 * big.height() as f64;
    assert!(
        pixels <= pixelstep::export::MAX_RASTER_PIXELS * 1.01,
        "{pixels}"
    );
}

#[test]
fn labels_sit_on_a_light_backing_even_over_dark_pixels() {
    // raytrace's chosen pixel sits among dark (shadowed) pixels: its name used to be black
    // on black. Every label's box is now mostly light: the backing is the figure's white at
    // 85 %, and the glyphs cover only part of it.
    let (lesson, trace, last) = at_the_end("raytrace");
    let image = pixmap(lesson.as_ref(), &trace, last, 24.0, 1.0).expect("paints");
    let boxes = pixelstep::export::label_boxes(lesson.as_ref(), &trace, last, 24.0);
    assert!(boxes.labels.iter().any(|(t, _)| t == "pixel"), "{boxes:?}");
    for (text, b) in &boxes.labels {
        let (mut light, mut all) = (0, 0);
        for y in b.y0.ceil() as u32..b.y1.floor() as u32 {
            for x in b.x0.ceil() as u32..b.x1.floor() as u32 {
                let c = image.pixel(x, y).expect("inside").demultiply();
                all += 1;
                if u32::from(c.red()) + u32::from(c.green()) + u32::from(c.blue()) > 3 * 170 {
                    light += 1;
                }
            }
        }
        assert!(light * 10 > all * 6, "{text}: {light} of {all} light");
    }
}

#[test]
fn pixels_written_twice_are_counted_in_the_figure() {
    // circle, r = 7 about (12, 8), the whole run: the mirror images coincide at the octant's
    // ends — (±7, 0) and (0, ±7) at its start (y = 0), (±5, ±5) at its end (x = −y; 25 + 25 =
    // 50 is the point nearest r² = 49) — so 8 pixels are written twice, each labelled "×2".
    let (lesson, trace, last) = at_the_end("circle");
    let mut seen = std::collections::HashMap::new();
    for f in trace.pixels_at(last) {
        *seen.entry((f.x, f.y)).or_insert(0) += 1;
    }
    let twice: Vec<_> = seen.iter().filter(|(_, &n)| n > 1).collect();
    assert_eq!(twice.len(), 8, "{twice:?}");
    for (x, y) in [
        (5, 8),
        (19, 8),
        (12, 1),
        (12, 15),
        (7, 13),
        (17, 13),
        (7, 3),
        (17, 3),
    ] {
        assert_eq!(seen.get(&(x, y)), Some(&2), "({x}, {y})");
    }
    let boxes = pixelstep::export::label_boxes(lesson.as_ref(), &trace, last, 24.0);
    let counts = boxes.labels.iter().filter(|(t, _)| t == "×2").count();
    assert_eq!(counts, 8, "{:?}", boxes.labels);
    // Small figures leave them out (as the canvas does below 20 points a pixel).
    let small = pixelstep::export::label_boxes(lesson.as_ref(), &trace, last, 12.0);
    assert!(small.labels.iter().all(|(t, _)| !t.starts_with('×')));
}
