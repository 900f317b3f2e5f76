//! What one frame of a drag costs natively, lesson by lesson, split into its parts: the
//! lesson's own work when its first handle moves (the trace around the last step, the full view)
//! and the marks the canvas draws. `cargo run --release --example drag_speed [lesson [size]]`:
//! with a size, a resizable lesson is measured on a size × size screen.
//!
//! A profile to read before optimising, not a test: the browser test prints the frame times
//! the student sees.

use std::time::Instant;

use pixelstep::lessons::refine::Part;
use pixelstep::lessons::{all, Lesson};

/// Milliseconds `f` takes.
fn ms<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed().as_secs_f64() * 1e3)
}

/// The median of `v`.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

fn profile(lesson: &mut dyn Lesson) {
    let Some(first) = lesson.handles().first().cloned() else {
        println!("{:<22} no handle", lesson.id());
        return;
    };
    let (mut trace_ms, mut view_ms, mut part_ms, mut marks_ms) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut steps = lesson.trace_around(0).len();
    for k in 0..12 {
        // Twelve moves a few cells each way, as a student drags, at the last step: the app
        // records around the step shown, and again if the new run ends sooner.
        let d = [(k % 4) as f64 - 1.5, ((k / 4) % 3) as f64 - 1.0];
        lesson.drag(0, [first.at[0] + d[0], first.at[1] + d[1]]);
        let ((trace, last), t_around) = ms(|| {
            let mut trace = lesson.trace_around(steps.saturating_sub(1));
            let last = trace.len().saturating_sub(1);
            lesson.show_step(&mut trace, last);
            (trace, last)
        });
        steps = trace.len();
        trace_ms.push(t_around);
        let (view, v) = ms(|| lesson.full_view());
        view_ms.push(v);
        // One of the 64 parts the app makes a frame at a time (a finer pass's band).
        if let Some(view) = view.filter(|_| lesson.full_view_refines()) {
            let parts = Part::all(view.height as i64);
            let (_, p) = ms(|| lesson.full_view_part(&parts[parts.len() / 2]));
            part_ms.push(p);
        }
        let (_, m) = ms(|| {
            let step = &trace.steps[last];
            (lesson.marks(step), lesson.input_marks())
        });
        marks_ms.push(m);
    }
    println!(
        "{:<22} {steps:>7} steps: trace around the last step {:>7.2} ms, full view {:>7.2} ms (a part {:>6.2} ms), marks {:>6.2} ms",
        lesson.id(),
        median(trace_ms),
        median(view_ms),
        median(part_ms),
        median(marks_ms)
    );
}

fn main() {
    let only = std::env::args().nth(1);
    let size = std::env::args().nth(2);
    for mut lesson in all() {
        if only.as_deref().is_some_and(|id| id != lesson.id()) {
            continue;
        }
        if let Some(size) = &size {
            for side in ["width", "height"] {
                if let Err(e) = lesson.set_param(side, size) {
                    println!("{:<22} {e}", lesson.id());
                    return;
                }
            }
        }
        profile(lesson.as_mut());
    }
}
