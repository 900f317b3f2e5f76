//! Stepping like a debugger: over and out against hand-worked step numbers, breakpoints with
//! and without conditions, what each step changed against a brute-force diff of consecutive
//! snapshots, and why a pixel is as it is against a scan of the full trace, for every lesson.

use pixelstep::lessons::{self, Lesson};
use pixelstep::stepping::{self, Breakpoints, Nesting, Role};
use pixelstep::trace::{Trace, Value};

fn lesson(id: &str) -> Box<dyn Lesson> {
    lessons::by_id(id).expect("registered")
}

fn nesting(l: &dyn Lesson) -> (Nesting, Trace) {
    let trace = l.trace_around(0);
    (Nesting::of(l.listing(), &trace), trace)
}

/// The DDA at its defaults, by step (0-based) and line:
/// 0:1 1:2 2:3 3:4 4:8 5:11 6:12 7:13 8:14 9:16 10:17 11:14 … 53:14 54:16 55:17 56:14.
#[test]
fn dda_over_and_out_by_hand() {
    let l = lesson("dda-line");
    let (n, t) = nesting(l.as_ref());
    let lines: Vec<u32> = t.steps.iter().map(|s| s.line).collect();
    assert_eq!(&lines[..12], &[1, 2, 3, 4, 8, 11, 12, 13, 14, 16, 17, 14]);
    assert_eq!(t.len(), 57);
    // Inside the first branch (line 3) over goes to line 4, then out of the branch to line 8.
    assert_eq!(n.over(2), Some(3));
    assert_eq!(n.over(3), Some(4));
    // Over the loop's test: its next test, past the body.
    assert_eq!(n.over(8), Some(11));
    assert_eq!(n.over(9), Some(10));
    assert_eq!(n.over(56), None, "nothing after the last step");
    // Out of the loop from its body or its test: its last (failing) test is the last step.
    assert_eq!(n.out(9), Some(56));
    assert_eq!(n.out(8), Some(56));
    // A step in no loop (the set-up, a top-level branch) has nowhere to step out to.
    assert_eq!(n.out(2), None);
    assert_eq!(n.out(5), None);
    assert_eq!(n.out(56), None);
}

/// The triangle fill at its defaults: 0:1 1:2 2:3 3:4 4:5 5:11 6:12 7:13 8:14 9:15 10:16
/// 11:14 12:15 13:16 14:14 15:6 16:4 17:5 … 72:4 73:7.
#[test]
fn triangle_over_and_out_by_hand_rows_and_spans() {
    let l = lesson("triangle-fill");
    let (n, t) = nesting(l.as_ref());
    let lines: Vec<u32> = t.steps.iter().map(|s| s.line).collect();
    assert_eq!(
        &lines[..18],
        &[1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 16, 14, 15, 16, 14, 6, 4, 5]
    );
    assert_eq!((lines[72], lines[73]), (4, 7));
    // The span (lines 11–16) is nested under the call on line 5.
    assert_eq!(
        (n.depth(4), n.depth(5), n.depth(9), n.depth(15)),
        (1, 2, 3, 1)
    );
    // Out from inside a span: the next row (line 6 steps qa, qc up).
    assert_eq!(n.out(9), Some(15));
    assert_eq!(n.out(10), Some(15));
    // Out from the span's set-up (no loop of its own): out of the call, the same.
    assert_eq!(n.out(6), Some(15));
    // Over the call: past the whole span.
    assert_eq!(n.over(4), Some(15));
    // Over the row loop's test: the next row's test.
    assert_eq!(n.over(3), Some(16));
    // Out of the row loop: past its failing test, to the upper half's edge (line 7).
    assert_eq!(n.out(15), Some(73));
    assert_eq!(n.out(3), Some(73));
}

/// The polygon fill at its defaults: 0:1 1:2 2:3 3:4 4:5 5:6 6:7 7:7 8:9 9:3 10:4 11:5 12:6
/// 13:7 14:8 15:8 16:7 17:8 18:8 19:9 20:3.
#[test]
fn polygon_over_and_out_by_hand() {
    let l = lesson("polygon-fill");
    let (n, t) = nesting(l.as_ref());
    let lines: Vec<u32> = t.steps.iter().map(|s| s.line).collect();
    assert_eq!(
        &lines[..21],
        &[1, 2, 3, 4, 5, 6, 7, 7, 9, 3, 4, 5, 6, 7, 8, 8, 7, 8, 8, 9, 3]
    );
    // Out of a span (line 8, in the loop over pairs): to line 9, the next row's Y.
    assert_eq!(n.out(14), Some(19));
    // Over a pair: the next pair.
    assert_eq!(n.over(13), Some(16));
    assert_eq!(n.over(3), Some(4));
    // Out of the pairs from their heading: past the last pair.
    assert_eq!(n.out(13), Some(19));
    // Over the row loop's test: the next row's.
    assert_eq!(n.over(9), Some(20));
    // Out of the row loop from inside it: its last step, the failing test.
    let last = t.len() - 1;
    assert_eq!(lines[last], 3);
    assert_eq!(n.out(10), Some(last));
}

/// The ray tree of the default pixel: the primary ray (line 1), its shadow ray and lighting
/// (2, 3), the reflection ray it casts (4) with that ray's own shadow ray and lighting (2, 3,
/// one level in), the pixel's colour (6), then every other pixel (7).
#[test]
fn ray_tree_over_and_out_by_hand() {
    let l = lesson("raytrace");
    let (n, t) = nesting(l.as_ref());
    let lines: Vec<u32> = t.steps.iter().map(|s| s.line).collect();
    assert_eq!(&lines[..8], &[1, 2, 3, 4, 2, 3, 6, 7]);
    let depths: Vec<u16> = (0..7).map(|k| n.depth(k)).collect();
    assert_eq!(depths, [0, 1, 1, 1, 2, 2, 0]);
    // Over the primary ray: past its whole tree.
    assert_eq!(n.over(0), Some(6));
    // Over the reflection ray: past that ray's own shadow ray and lighting.
    assert_eq!(n.over(3), Some(6));
    assert_eq!(n.over(1), Some(2));
    // Out of the reflection ray's shadow ray: back to the pixel's colour.
    assert_eq!(n.out(4), Some(6));
    assert_eq!(n.out(1), Some(6));
    // Out of "every other pixel": the last of them.
    assert_eq!(n.out(7), Some(t.len() - 1));
}

#[test]
fn nesting_is_the_same_whatever_the_window() {
    for l in lessons::all() {
        let full = l.trace();
        let windowed = l.trace_around(40);
        if full.len() != windowed.len() {
            continue;
        }
        let (a, b) = (
            Nesting::of(l.listing(), &full),
            Nesting::of(l.listing(), &windowed),
        );
        assert_eq!(a, b, "{}", l.id());
        for k in 0..full.len() {
            assert!(a.over(k).is_none_or(|j| j > k && a.depth(j) <= a.depth(k)));
            if let Some(j) = a.out(k) {
                assert!(j > k, "{} out({k}) = {j}", l.id());
            }
        }
    }
}

/// Every lesson's defaults and three practice inputs.
fn every_input() -> Vec<Box<dyn Lesson>> {
    let mut out = Vec::new();
    for l in lessons::all() {
        for seed in [None, Some(3), Some(17), Some(40)] {
            let mut l = lesson(l.id());
            if let Some(seed) = seed {
                l.practise(seed);
            }
            out.push(l);
        }
    }
    out
}

#[test]
fn changed_is_the_difference_of_consecutive_snapshots() {
    for l in every_input() {
        let trace = l.trace();
        let doc = lessons::trace_json(l.as_ref(), &trace);
        let steps = doc["steps"].as_array().expect("steps");
        for (k, s) in steps.iter().enumerate() {
            let vars = s["vars"].as_object().expect("vars");
            let before = k
                .checked_sub(1)
                .map(|j| steps[j]["vars"].as_object().expect("vars"));
            // Brute force: every name whose JSON value is new or differs from the step before.
            let mut brute: Vec<&str> = vars
                .iter()
                .filter(|(name, v)| before.and_then(|b| b.get(name.as_str())) != Some(v))
                .map(|(name, _)| name.as_str())
                .collect();
            let listed: Vec<&str> = s["changed"]
                .as_array()
                .expect("changed")
                .iter()
                .map(|n| n.as_str().expect("a name"))
                .collect();
            let mut sorted = listed.clone();
            brute.sort();
            sorted.sort();
            assert_eq!(sorted, brute, "{} step {k}", l.id());
            assert_eq!(
                listed,
                trace.changed(k),
                "{} step {k}: the trace's order",
                l.id()
            );
        }
    }
}

/// What a scan of the full trace says of pixel (x, y): each step that wrote it or names it.
fn brute_why(trace: &Trace, x: i64, y: i64) -> Vec<(usize, bool)> {
    let mut out = Vec::new();
    for (k, s) in trace.steps.iter().enumerate() {
        let from = k.checked_sub(1).map_or(0, |j| trace.steps[j].pixels());
        let wrote = trace.pixels[from..s.pixels()]
            .iter()
            .any(|f| (f.x, f.y) == (x, y));
        // (A texel's indices look like a pixel's but are not one.)
        let named = s.vars.iter().any(|(name, v)| match v {
            _ if name.contains("texel") => false,
            Value::Pixel(a, b) => (*a, *b) == (x, y),
            Value::Pixels(p) => p.contains(&(x, y)),
            _ => false,
        });
        if wrote || named {
            out.push((k, wrote));
        }
    }
    out
}

#[test]
fn why_agrees_with_a_scan_of_the_full_trace() {
    let mut checked = 0;
    for (n, l) in every_input().into_iter().enumerate() {
        let full = l.trace();
        // The app's trace keeps the variables of a few steps only: why reads the rest.
        let windowed = l.trace_around(0);
        let screen = l.screen();
        let mut pixels: Vec<(i64, i64)> =
            full.pixels.iter().map(|f| (f.x, f.y)).step_by(7).collect();
        for k in 0..6 {
            let h = |axis| pixelstep::algo::hash01(n as i64, k, axis, 99);
            pixels.push((
                (h(0) * screen.width as f64) as i64,
                (h(1) * screen.height as f64) as i64,
            ));
        }
        pixels.truncate(40);
        for (x, y) in pixels {
            let got: Vec<(usize, bool)> = stepping::why(l.as_ref(), &windowed, x, y)
                .into_iter()
                .filter(|c| c.step < full.len())
                .map(|c| (c.step, c.role == Role::Wrote))
                .collect();
            assert_eq!(got, brute_why(&full, x, y), "{} pixel ({x}, {y})", l.id());
            checked += 1;
        }
    }
    assert!(checked > 1000, "{checked}");
}

#[test]
fn a_scan_in_small_windows_sees_every_step_as_the_full_trace_has_it() {
    for l in lessons::all() {
        let full = l.trace();
        let windowed = l.trace_around(0);
        if full.len() != windowed.len() || full.len() > 5000 {
            continue;
        }
        let mut seen = 0;
        stepping::each_step_in(l.as_ref(), &windowed, 7, |k, s, before| {
            // (A window's run keeps no pixels: only the line and the variables are compared.)
            let same = |a: &pixelstep::trace::Step, b: &pixelstep::trace::Step| {
                a.line == b.line && a.vars == b.vars
            };
            assert!(same(s, &full.steps[k]), "{} step {k}", l.id());
            let prev = k.checked_sub(1).map(|j| &full.steps[j]);
            assert_eq!(before.is_some(), prev.is_some());
            assert!(before.zip(prev).is_none_or(|(a, b)| same(a, b)));
            assert_eq!(k, seen);
            seen += 1;
        });
        assert_eq!(seen, full.len(), "{}", l.id());
    }
}

#[test]
fn no_step_names_a_pixel_that_is_done_with() {
    // "Why this pixel?" lists the steps that name a pixel. A step that still shows the pixel
    // a step since the variable was set has written, when it writes nothing there itself (the
    // span's q has moved on, the loop test after it), is not about that pixel: the lesson
    // drops it. (A pixel met again later, a second triangle's fragment there, is set anew.)
    let mut stale = Vec::new();
    for l in every_input() {
        let trace = l.trace();
        let mut last_written = std::collections::HashMap::new();
        let mut set_at = std::collections::HashMap::new();
        for (k, s) in trace.steps.iter().enumerate() {
            let from = k.checked_sub(1).map_or(0, |j| trace.steps[j].pixels());
            let now: Vec<(i64, i64)> = trace.pixels[from..s.pixels()]
                .iter()
                .map(|f| (f.x, f.y))
                .collect();
            let prev = k.checked_sub(1).map(|j| &trace.steps[j]);
            for (name, v) in &s.vars {
                let Value::Pixel(x, y) = v else { continue };
                if prev.and_then(|p| p.var(name)) != Some(v) {
                    set_at.insert(*name, k);
                }
                let done = last_written
                    .get(&(*x, *y))
                    .is_some_and(|&w| w >= set_at[name]);
                if done && !now.contains(&(*x, *y)) {
                    stale.push(format!(
                        "{} step {} (line {}): {name} = ({x}, {y}), written before",
                        l.id(),
                        k + 1,
                        s.line
                    ));
                }
            }
            for p in now {
                last_written.insert(p, k);
            }
        }
    }
    stale.dedup_by_key(|s| s.split(' ').next().unwrap_or_default().to_owned());
    assert!(stale.is_empty(), "{}", stale.join("\n"));
}

/// The first step of `trace` that writes or names a pixel other than `pixel`.
fn brute_first_other(trace: &Trace, pixel: (i64, i64)) -> usize {
    (0..trace.len())
        .find(|&k| {
            let from = k.checked_sub(1).map_or(0, |j| trace.steps[j].pixels());
            let writes = trace.pixels[from..trace.steps[k].pixels()]
                .iter()
                .any(|f| (f.x, f.y) != pixel);
            let names = trace.steps[k].vars.iter().any(|(_, v)| match v {
                Value::Pixel(a, b) => (*a, *b) != pixel,
                _ => false,
            });
            writes || names
        })
        .unwrap_or(trace.len())
}

#[test]
fn the_chosen_pixel_lists_its_rays() {
    // The ray tree of raytrace's chosen pixel, and global illumination's secondary rays, are
    // the pixel's steps: each names it.
    for id in [
        "raytrace",
        "global-illumination",
        "lighting",
        "ray-generation",
        "sampling",
    ] {
        let l = lesson(id);
        let trace = l.trace();
        let at = l.handles()[l.pick().expect("a chosen pixel")].at;
        let (x, y) = (at[0].round() as i64, at[1].round() as i64);
        let why: Vec<usize> = stepping::why(l.as_ref(), &trace, x, y)
            .iter()
            .map(|c| c.step)
            .collect();
        // The pixel's own steps come first: up to the first step about another pixel.
        let other = brute_first_other(&trace, (x, y));
        assert!(other > 1, "{id}: {other}");
        assert_eq!(&why[..other], (0..other).collect::<Vec<_>>(), "{id}");
    }
}

#[test]
fn breakpoints_stop_on_their_lines_and_conditions() {
    let l = lesson("circle");
    let trace = l.trace();
    let mut bp = Breakpoints::default();
    bp.toggle(10);
    let plain = bp.hits(l.as_ref(), &trace);
    let at_10: Vec<usize> = (0..trace.len())
        .filter(|&k| trace.steps[k].line == 10)
        .collect();
    assert_eq!(plain, at_10);
    assert!(!plain.is_empty());
    bp.set_condition(10, "P > 0").expect("reads");
    let windowed = l.trace_around(0);
    let with = bp.hits(l.as_ref(), &windowed);
    let brute: Vec<usize> = at_10
        .iter()
        .copied()
        .filter(|&k| matches!(trace.steps[k].var("P"), Some(Value::Int(p)) if *p > 0))
        .collect();
    assert_eq!(with, brute);
    assert!(!brute.is_empty() && brute.len() < at_10.len(), "{brute:?}");
    // Another line without a condition stops at every one of its steps as well.
    bp.toggle(6);
    let both = bp.hits(l.as_ref(), &windowed);
    let mut want: Vec<usize> = (0..trace.len())
        .filter(|&k| trace.steps[k].line == 6)
        .collect();
    want.extend(&brute);
    want.sort();
    assert_eq!(both, want);
    assert_eq!(stepping::next_hit(&both, 0, true), want.first().copied());
    assert_eq!(stepping::next_hit(&both, want[1], false), Some(want[0]));
    assert_eq!(
        stepping::next_hit(&both, *want.last().expect("some"), true),
        None
    );
    // A condition on a variable no step at its line has is named, with those it has.
    bp.set_condition(6, "Q = 1").expect("reads");
    let unknown = bp.unknown_names(l.as_ref(), &windowed);
    assert_eq!(unknown.len(), 1, "{unknown:?}");
    assert!(
        unknown[0].1.contains("'Q'") && unknown[0].1.contains("P"),
        "{unknown:?}"
    );
    assert!(bp
        .hits(l.as_ref(), &windowed)
        .iter()
        .all(|&k| trace.steps[k].line == 10));
}

#[test]
fn a_pixel_condition_stops_where_the_pixel_is_tested() {
    let l = lesson("zbuffer");
    let trace = l.trace();
    let mut bp = Breakpoints::default();
    bp.toggle(4);
    bp.set_condition(4, "pixel = (10, 8)").expect("reads");
    let hits = bp.hits(l.as_ref(), &l.trace_around(0));
    let brute: Vec<usize> = (0..trace.len())
        .filter(|&k| {
            trace.steps[k].line == 4 && trace.steps[k].var("pixel") == Some(&Value::Pixel(10, 8))
        })
        .collect();
    assert_eq!(hits, brute);
    assert_eq!(hits.len(), 3, "one test per triangle that covers it");
}

#[test]
fn breakpoints_round_trip_through_the_link_and_garbage_is_named() {
    let lines = [1, 2, 5, 6, 10, 14, 16];
    let (bp, problems) = Breakpoints::from_link("16,14[P > 0],5[pixel = (5, 3)]", &lines);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(bp.to_link(), "5[pixel = (5, 3)],14[P > 0],16");
    let (again, _) = Breakpoints::from_link(&bp.to_link(), &lines);
    assert_eq!(again, bp);
    let (bp, problems) = Breakpoints::from_link("99,x,14[P >],,6,6[Y=1]", &lines);
    assert_eq!(bp.to_link(), "6,14");
    assert_eq!(problems.len(), 3, "{problems:?}");
    assert!(problems.iter().any(|p| p.contains("'99'")));
    assert!(problems
        .iter()
        .any(|p| p.contains("line 14") && p.contains("no value")));
}
