//! The memory a trace takes is bounded: the step cap (100,000) and the byte cap
//! ([`pixelstep::trace::DEFAULT_BYTE_CAP`], 96 MiB by the trace's own count) keep every
//! lesson's trace under twice the byte cap, the vectors' spare room included. Measured here on
//! the largest inputs each lesson allows, from the trace's vectors' capacities (not from the
//! trace's running count).

use pixelstep::lessons::{self, Lesson, ParamValue};
use pixelstep::trace::{Fragment, Step, Trace, Value, Var, DEFAULT_BYTE_CAP};

/// The heap bytes a trace holds: the steps, each step's variables and what they hold, and the
/// pixels, by capacity.
fn held(trace: &Trace) -> usize {
    use std::mem::size_of;
    // A vector's components are held inline, in the `Value` itself: nothing on the heap.
    let value = |v: &Value| match v {
        Value::Pixels(p) => p.capacity() * 16,
        Value::Numbers(n) => n.capacity() * 8,
        Value::Table { rows, .. } => {
            rows.capacity() * size_of::<Vec<f64>>()
                + rows.iter().map(|r| r.capacity() * 8).sum::<usize>()
        }
        _ => 0,
    };
    let steps: usize = trace
        .steps
        .iter()
        .map(|s| {
            // A step's list is boxed, and absent when it is empty.
            let list = if s.vars.is_empty() {
                0
            } else {
                size_of::<Vec<Var>>() + s.vars.capacity() * size_of::<Var>()
            };
            list + s.vars.iter().map(|(_, v)| value(v)).sum::<usize>()
        })
        .sum();
    trace.steps.capacity() * size_of::<Step>()
        + steps
        + trace.pixels.capacity() * size_of::<Fragment>()
}

/// The lesson with its inputs pushed to what makes the longest, widest trace: the largest
/// screen (512 × 512) with the default figure scaled up to fill it (each handle dragged as
/// far), the counts at their largest, and for the polygon 64 vertices around the screen.
fn largest(id: &str) -> Box<dyn Lesson> {
    let mut lesson = lessons::by_id(id).expect("registered");
    let (w0, h0) = (lesson.screen().width as f64, lesson.screen().height as f64);
    let _ = lesson.set_param("width", "512");
    let _ = lesson.set_param("height", "512");
    let (w, h) = (lesson.screen().width as f64, lesson.screen().height as f64);
    for (k, handle) in lesson.handles().into_iter().enumerate() {
        lesson.drag(k, [handle.at[0] * w / w0, handle.at[1] * h / h0]);
    }
    for p in lesson.params() {
        if !matches!(
            p.name,
            "samples" | "photons" | "rings" | "segments" | "bounces"
        ) {
            continue;
        }
        if let ParamValue::Int(_) | ParamValue::Choice { .. } = p.value {
            for c in [
                "1000000", "100000", "10000", "4096", "1024", "512", "256", "64", "2",
            ] {
                if lesson.set_param(p.name, c).is_ok() {
                    break;
                }
            }
        }
    }
    if id == "polygon-fill" {
        let points: Vec<String> = (0..64)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 64.0;
                let r = if k % 2 == 0 { 255.0 } else { 120.0 };
                format!("{:.2},{:.2}", 256.0 + r * a.cos(), 256.0 + r * a.sin())
            })
            .collect();
        lesson
            .set_param("points", &points.join(";"))
            .expect("64 vertices");
    }
    lesson
}

#[test]
fn every_trace_stays_under_twice_the_byte_cap() {
    let mut worst = (0, "");
    for lesson in lessons::all() {
        let id = lesson.id();
        let trace = largest(id).trace();
        let bytes = held(&trace);
        assert!(
            trace.bytes <= DEFAULT_BYTE_CAP,
            "{id}: {} counted",
            trace.bytes
        );
        assert!(
            bytes <= 2 * DEFAULT_BYTE_CAP,
            "{id}: {} MiB held ({} steps, {} pixels)",
            bytes >> 20,
            trace.len(),
            trace.pixels.len()
        );
        println!(
            "{id:22} {:>6.1} MiB held, {:>6.1} MiB counted, {:>6} steps, {:>6} pixels{}",
            bytes as f64 / (1 << 20) as f64,
            trace.bytes as f64 / (1 << 20) as f64,
            trace.len(),
            trace.pixels.len(),
            if trace.capped { ", capped" } else { "" }
        );
        if bytes > worst.0 {
            worst = (bytes, id);
        }
    }
    println!(
        "largest: {} at {:.1} MiB",
        worst.1,
        worst.0 as f64 / (1 << 20) as f64
    );
    // Something reached the cap: the bound is exercised, not vacuous.
    assert!(worst.0 > DEFAULT_BYTE_CAP / 2, "{worst:?}");
}

/// What the app holds: a trace with the variables of a window of steps only (around the step
/// shown, at the start, the middle and the end), on the same largest inputs. Its steps cost a
/// line and a count each, so it stays under the byte cap itself.
#[test]
fn a_windowed_trace_stays_under_the_byte_cap() {
    let mut worst = (0, "");
    for lesson in lessons::all() {
        let id = lesson.id();
        let lesson = largest(id);
        let len = lesson.trace_around(0).len();
        for k in [0, len / 2, len.saturating_sub(1)] {
            let trace = lesson.trace_around(k);
            let bytes = held(&trace);
            assert!(
                bytes <= DEFAULT_BYTE_CAP,
                "{id} around step {k}: {} MiB held ({} steps, {} pixels)",
                bytes >> 20,
                trace.len(),
                trace.pixels.len()
            );
            if bytes > worst.0 {
                worst = (bytes, id);
            }
        }
        println!(
            "{id:22} windowed: {:>6} steps{}",
            len,
            if lesson.trace_around(0).capped {
                ", capped"
            } else {
                ""
            }
        );
    }
    println!(
        "largest windowed: {} at {:.1} MiB",
        worst.1,
        worst.0 as f64 / (1 << 20) as f64
    );
}
