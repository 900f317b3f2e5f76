//! The SVG figure of a step: one rectangle per pixel written so far, only finite numbers, the
//! step's sentence in it; and `pixelstep render` writing it.

use pixelstep::cli::{run, Command};
use pixelstep::export::svg;
use pixelstep::lessons;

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
    let lesson = lessons::by_id("dda-line").expect("registered");
    let trace = lesson.trace();
    let last = trace.len() - 1;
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
    assert!(contents.starts_with("<svg"));
    assert!(note.contains("circle step"), "{note}");
    for bad in [
        &["render"][..],
        &["render", "nope", "--out", "a.svg"],
        &["render", "circle"],
        &["render", "circle", "--out", "a.png"],
        &["render", "circle", "--out"],
        &["render", "circle", "--step", "-1", "--out", "a.svg"],
        &["render", "circle", "--cell", "NaN", "--out", "a.svg"],
        &["render", "circle", "--cell", "1e9", "--out", "a.svg"],
        &["render", "circle", "--set", "r=NaN", "--out", "a.svg"],
        &["render", "circle", "--bogus", "--out", "a.svg"],
    ] {
        assert!(run(&args(bad)).is_err(), "{bad:?}");
    }
}
