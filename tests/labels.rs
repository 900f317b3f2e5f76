//! Labels never cover each other, a handle, an axis number or the step's pixel (and the half
//! cell around it, where its arrows start), and are never cut by the figure's edge: for every
//! lesson, at its first and last step, on its defaults and after random drags (`practise`), with
//! the boxes the figure export places (its own text metrics); and at the steps the review found
//! a label on what the step draws, at a phone's, a desktop's and a projector's cell sizes.

use pixelstep::export::{label_boxes, LabelBoxes};
use pixelstep::labels::Bbox;
use pixelstep::lessons::{self, Lesson};

/// The random drags checked.
const SEEDS: std::ops::RangeInclusive<u32> = 1..=40;

/// The figure scales checked, units a pixel: the command line's default, and a small one.
const CELLS: [f64; 2] = [24.0, 16.0];

/// Two boxes may touch: an overlap of up to half a unit either way is not one.
const TOUCH: f64 = 0.5;

/// Where two boxes overlap by more than [`TOUCH`] in both directions.
fn overlap(a: &Bbox, b: &Bbox) -> bool {
    let w = a.x1.min(b.x1) - a.x0.max(b.x0);
    let h = a.y1.min(b.y1) - a.y0.max(b.y0);
    w > TOUCH && h > TOUCH
}

/// Every way `boxes` breaks the rules, as sentences naming the lesson, the step and the texts.
fn problems(what: &str, boxes: &LabelBoxes) -> Vec<String> {
    let mut out = Vec::new();
    for (i, (text, b)) in boxes.labels.iter().enumerate() {
        if !b.inside(&boxes.bounds) {
            out.push(format!(
                "{what}: \"{text}\" {b:?} is cut by the figure's edge {:?}",
                boxes.bounds
            ));
        }
        for (other, c) in &boxes.labels[i + 1..] {
            if overlap(b, c) {
                out.push(format!(
                    "{what}: \"{text}\" {b:?} overlaps \"{other}\" {c:?}"
                ));
            }
        }
        for (name, c) in &boxes.handles {
            if overlap(b, c) {
                out.push(format!(
                    "{what}: \"{text}\" {b:?} covers handle {name} {c:?}"
                ));
            }
        }
        for c in &boxes.kept_clear {
            if overlap(b, c) {
                out.push(format!(
                    "{what}: \"{text}\" {b:?} covers the step's pixel {c:?}"
                ));
            }
        }
        for (number, c) in &boxes.axes {
            if overlap(b, c) {
                out.push(format!(
                    "{what}: \"{text}\" {b:?} covers axis number {number}"
                ));
            }
        }
    }
    out
}

/// The lesson's first and last steps, checked at `cell` units a pixel; the number of figures.
fn check(lesson: &dyn Lesson, seed: Option<u32>, cell: f64, found: &mut Vec<String>) -> usize {
    let trace = lesson.trace();
    let last = trace.len().saturating_sub(1);
    let mut figures = 0;
    for step in [0, last] {
        let boxes = label_boxes(lesson, &trace, step, cell);
        figures += 1;
        let inputs = seed.map_or("defaults".to_owned(), |s| format!("practise({s})"));
        let what = format!(
            "{} ({inputs}, cell {cell}) step {} of {}",
            lesson.id(),
            step + 1,
            trace.len()
        );
        found.extend(problems(&what, &boxes));
    }
    figures
}

/// Fails with every problem found, one a line.
fn assert_no_problems(found: &[String]) {
    assert!(
        found.is_empty(),
        "{} problems:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn no_label_overlaps_a_label_a_handle_an_axis_number_or_the_edge() {
    let mut found = Vec::new();
    let mut figures = 0;
    let mut lessons_seen = 0;
    for mut lesson in lessons::all() {
        lessons_seen += 1;
        for cell in CELLS {
            lesson.reset();
            figures += check(lesson.as_ref(), None, cell, &mut found);
            for seed in SEEDS {
                lesson.practise(seed);
                figures += check(lesson.as_ref(), Some(seed), cell, &mut found);
            }
        }
    }
    // 28 lessons × 2 cells × (defaults + 40 seeds) × 2 steps = 4592 figures.
    println!("{lessons_seen} lessons, {figures} figures checked");
    assert!(lessons_seen >= 28, "{lessons_seen}");
    assert_no_problems(&found);
}

#[test]
fn on_the_defaults_no_step_crowds_its_labels() {
    // Every step of the short runs, about 150 spread over the long ones (ray-aabb's "x" slab
    // label met the handle "min" in the middle of its run).
    let mut found = Vec::new();
    let mut figures = 0;
    for lesson in lessons::all() {
        let trace = lesson.trace();
        let every = trace.len().div_ceil(150).max(1);
        for step in (0..trace.len()).step_by(every) {
            let boxes = label_boxes(lesson.as_ref(), &trace, step, 24.0);
            figures += 1;
            let what = format!("{} step {} of {}", lesson.id(), step + 1, trace.len());
            found.extend(problems(&what, &boxes));
        }
    }
    println!("{figures} figures checked");
    assert_no_problems(&found);
}

#[test]
fn the_labels_the_review_saw_crowded_now_have_room() {
    // circle, first step: the current point (x, y) starts on the handle (−r, 0).
    let lesson = lessons::by_id("circle").expect("registered");
    let trace = lesson.trace();
    let boxes = label_boxes(lesson.as_ref(), &trace, 0, 24.0);
    let find = |b: &LabelBoxes, text: &str| {
        b.labels
            .iter()
            .find(|(t, _)| t == text)
            .map(|(_, b)| *b)
            .unwrap_or_else(|| panic!("no label {text}: {:?}", b.labels))
    };
    let (xy, handle) = (find(&boxes, "(x, y)"), find(&boxes, "(−r, 0)"));
    assert!(!overlap(&xy, &handle), "{xy:?} {handle:?}");
    // Both are still near their point: within three label heights.
    let h = boxes.handles[1].1.centre();
    for b in [xy, handle] {
        let c = b.centre();
        assert!(
            (c[0] - h[0]).hypot(c[1] - h[1]) < 3.0 * 19.0 + b.width(),
            "{b:?}"
        );
    }
    // zbuffer: every corner's depth is shown whole (none is cut to a shorter number).
    let lesson = lessons::by_id("zbuffer").expect("registered");
    let trace = lesson.trace();
    let boxes = label_boxes(lesson.as_ref(), &trace, 0, 24.0);
    let depths: Vec<&str> = boxes
        .labels
        .iter()
        .filter(|(t, _)| t.starts_with("z "))
        .map(|(t, _)| t.as_str())
        .collect();
    assert_eq!(depths.len(), 9, "{depths:?}");
    assert!(depths.contains(&"z 0.2"), "{depths:?}");
    for (_, b) in &boxes.labels {
        assert!(b.inside(&boxes.bounds), "{b:?}");
    }
}

#[test]
fn the_svg_draws_each_label_once_with_a_halo() {
    let lesson = lessons::by_id("circle").expect("registered");
    let trace = lesson.trace();
    let doc = pixelstep::export::svg(lesson.as_ref(), &trace, 0, 24.0);
    let boxes = label_boxes(lesson.as_ref(), &trace, 0, 24.0);
    let halos = doc.matches(r#"paint-order="stroke""#).count();
    assert_eq!(halos, boxes.labels.len(), "{:?}", boxes.labels);
    // "(x, y)" is written once, at the left of its box (plus the padding), on a halo.
    let hits: Vec<&str> = doc
        .lines()
        .filter(|l| l.contains(">(x, y)</text>"))
        .collect();
    assert_eq!(hits.len(), 1, "{hits:?}");
    let xy = boxes
        .labels
        .iter()
        .find(|(t, _)| t == "(x, y)")
        .expect("placed")
        .1;
    assert!(
        hits[0].contains(&format!(r#"x="{:.2}""#, xy.x0 + 2.0)),
        "{} vs {xy:?}",
        hits[0]
    );
}

#[test]
fn the_labels_the_review_found_on_the_subject_keep_off_it() {
    // gouraud-phong step 585: "light (right)" lay on the fragment and its n, l, r arrows;
    // sampling's first steps: the chosen pixel's rays; lighting: "light" on the highlight.
    let mut found = Vec::new();
    for (id, set, steps) in [
        ("gouraud-phong", &[][..], &[584_usize, 583][..]),
        ("sampling", &[("method", "super")][..], &[0, 4][..]),
        ("lighting", &[][..], &[0, 12][..]),
        ("implicit-curve", &[][..], &[29, 362][..]),
    ] {
        let mut lesson = lessons::by_id(id).expect("registered");
        for (k, v) in set {
            lesson.set_param(k, v).expect("valid");
        }
        let trace = lesson.trace();
        for &step in steps {
            for cell in [8.0, 24.0, 40.0] {
                let boxes = label_boxes(lesson.as_ref(), &trace, step, cell);
                assert!(
                    !boxes.kept_clear.is_empty() || id == "implicit-curve",
                    "{id} step {}: no step pixel",
                    step + 1
                );
                found.extend(problems(
                    &format!("{id} step {} cell {cell}", step + 1),
                    &boxes,
                ));
            }
        }
    }
    assert_no_problems(&found);
}
