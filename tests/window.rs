//! A trace keeps the variables of a window of steps only when asked (the app records that
//! way): every window over the same input must give the same steps and pixels as the full
//! trace, the full trace's variables inside the window, and none outside it. Also: the same
//! input always gives the same trace.

use pixelstep::lessons::{self, Lesson};
use pixelstep::trace::{Trace, WINDOW_AFTER, WINDOW_BEFORE};

/// The inputs tried for each lesson: its defaults and a few practice inputs.
fn inputs(id: &str) -> Vec<Box<dyn Lesson>> {
    let mut out = vec![lessons::by_id(id).expect("registered")];
    for seed in [1, 7, 42] {
        let mut l = lessons::by_id(id).expect("registered");
        l.practise(seed);
        out.push(l);
    }
    out
}

/// `windowed` against `full` for the window it kept.
fn check(id: &str, full: &Trace, windowed: &Trace) {
    // A full trace can stop early at its byte cap (its snapshots count); a windowed one goes
    // on. Up to where the full one stops, they agree.
    let n = full.len();
    if full.capped && n < full.step_cap {
        assert!(windowed.len() >= n, "{id}: {} < {n}", windowed.len());
    } else {
        assert_eq!(windowed.len(), n, "{id}: step count");
        assert_eq!(windowed.capped, full.capped, "{id}: capped");
        assert_eq!(windowed.pixels, full.pixels, "{id}: pixels");
    }
    assert_eq!(
        &windowed.pixels[..full.pixels.len().min(windowed.pixels.len())],
        &full.pixels[..],
        "{id}: pixels in order"
    );
    for (k, (w, f)) in windowed.steps.iter().zip(&full.steps).enumerate() {
        assert_eq!(w.line, f.line, "{id}: line of step {k}");
        assert_eq!(w.pixels(), f.pixels(), "{id}: pixel count of step {k}");
        if windowed.keep.contains(&k) {
            assert_eq!(w.vars, f.vars, "{id}: variables of step {k}");
        } else {
            assert!(w.vars.is_empty(), "{id}: step {k} is outside the window");
        }
    }
}

#[test]
fn every_window_agrees_with_the_full_trace() {
    for lesson in lessons::all() {
        let id = lesson.id();
        for l in inputs(id) {
            let full = l.trace();
            let last = full.len().saturating_sub(1);
            for k in [
                0,
                1,
                last / 3,
                last / 2,
                last.saturating_sub(1),
                last,
                last + 5,
            ] {
                let windowed = l.trace_around(k);
                assert_eq!(
                    windowed.keep,
                    k.saturating_sub(WINDOW_BEFORE)..k + WINDOW_AFTER,
                    "{id}"
                );
                check(id, &full, &windowed);
                if k <= last {
                    assert!(windowed.shows(k), "{id}: step {k} shown");
                }
                // Moving a window by running only up to its end gives the same.
                let mut moved = l.trace_around(0);
                moved.refill(l.record(Trace::part(windowed.keep.clone())));
                assert_eq!(moved.steps, windowed.steps, "{id}: moved to step {k}");
                assert_eq!(moved.pixels, windowed.pixels, "{id}");
                assert_eq!(moved.keep, windowed.keep, "{id}");
            }
        }
    }
}

#[test]
fn the_same_input_gives_the_same_trace() {
    for lesson in lessons::all() {
        let id = lesson.id();
        for l in inputs(id) {
            let (a, b) = (l.trace(), l.trace());
            assert_eq!(a, b, "{id}: two runs differ");
            // And a lesson made afresh with the same inputs (through its link values).
            let mut again = lessons::by_id(id).expect("registered");
            // Twice, as the link does: an input whose range depends on another lands once
            // the other has.
            for _ in 0..2 {
                for p in l.params() {
                    let _ = again.set_param(p.name, &p.value.to_text());
                }
            }
            assert_eq!(again.params(), l.params(), "{id}: inputs set again");
            assert_eq!(again.trace(), a, "{id}: the same inputs, set again, differ");
        }
    }
}

#[test]
fn a_window_past_the_end_keeps_nothing_and_shows_the_last_step() {
    let lesson = lessons::by_id("dda-line").expect("registered");
    let full = lesson.trace();
    let far = Trace::window(full.len() + 10..full.len() + 20);
    let windowed = lesson.record(far);
    assert!(windowed.steps.iter().all(|s| s.vars.is_empty()));
    assert_eq!(windowed.pixels, full.pixels);
    assert!(
        !windowed.shows(full.len() + 15),
        "the last step has no variables here"
    );
}
