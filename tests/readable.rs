//! What a student reads must be true: listing numbers, numbers shown, rounding ties.
//!
//! Every lesson, in every variant its drop-downs offer, on its defaults and on practice inputs:
//! - the listing's line numbers are unique and increasing (comment lines, numbered 0, aside),
//!   and every step stops at a line of the listing;
//! - no number on screen (variables, the sentence under the canvas, the canvas's labels) is
//!   floating-point noise: a value below 1e-12 in magnitude reads 0;
//! - wherever a value rounded to a pixel by ⌊v + ½⌋ lies within 1e-9 of a half, the step's
//!   sentence says that it is a tie (and, when it is not exactly one, that round-off decided),
//!   in the lessons that round the float itself (forward-diff, ndc); the lessons that decide
//!   exactly say where the floats would have decided otherwise (tests/ties.rs).

use pixelstep::lessons::{self, describe, Lesson, Mark, ParamValue};
use pixelstep::trace::{fmt_value, Step, Trace, Value};

/// Every lesson once per value of each of its drop-downs (the others at their defaults), each
/// with a name for messages.
fn variants() -> Vec<(String, Box<dyn Lesson>)> {
    let mut out = Vec::new();
    for lesson in lessons::all() {
        let id = lesson.id();
        out.push((id.to_owned(), lessons::by_id(id).expect("registered")));
        for p in lesson.params() {
            if let ParamValue::Choice { value, options } = p.value {
                for &o in options.iter().filter(|&&o| o != value) {
                    let mut l = lessons::by_id(id).expect("registered");
                    l.set_param(p.name, o)
                        .expect("an offered choice is accepted");
                    out.push((format!("{id} {}={o}", p.name), l));
                }
            }
        }
    }
    out
}

/// The inputs each variant is tried on: its defaults, then three practice inputs.
fn runs(lesson: Box<dyn Lesson>, name: &str) -> Vec<(String, Box<dyn Lesson>, Trace)> {
    let mut out = Vec::new();
    let trace = lesson.trace();
    let params: Vec<(String, String)> = lesson
        .params()
        .iter()
        .map(|p| (p.name.to_owned(), p.value.to_text()))
        .collect();
    out.push((format!("{name} (defaults)"), lesson, trace));
    for seed in 1..=3 {
        let id = out[0].1.id();
        let mut l = lessons::by_id(id).expect("registered");
        for (k, v) in &params {
            l.set_param(k, v).expect("its own value is accepted");
        }
        // `practise` resets first; put the variant's choices back after it.
        l.practise(seed);
        for (k, v) in &params {
            if matches!(
                out[0]
                    .1
                    .params()
                    .iter()
                    .find(|p| p.name == k)
                    .map(|p| &p.value),
                Some(ParamValue::Choice { .. })
            ) {
                l.set_param(k, v).expect("its own value is accepted");
            }
        }
        let t = l.trace();
        out.push((format!("{name} (practice {seed})"), l, t));
    }
    out
}

#[test]
fn every_listing_numbers_its_lines_once_and_in_order() {
    for (name, lesson) in variants() {
        let numbers: Vec<u32> = lesson
            .listing()
            .iter()
            .map(|l| l.number)
            .filter(|&n| n != 0)
            .collect();
        assert!(
            !numbers.is_empty(),
            "{name}: a listing with no numbered line"
        );
        for pair in numbers.windows(2) {
            assert!(
                pair[0] < pair[1],
                "{name}: listing numbers {} then {} ({numbers:?})",
                pair[0],
                pair[1]
            );
        }
        let trace = lesson.trace();
        for (k, s) in trace.steps.iter().enumerate() {
            assert!(
                numbers.contains(&s.line),
                "{name}: step {k} stops at line {}, which the listing does not number",
                s.line
            );
        }
    }
}

/// The numbers written in `text` (decimal, with an optional exponent; "−" as a minus sign).
fn numbers_in(text: &str) -> Vec<(String, f64)> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut k = 0;
    while k < chars.len() {
        if chars[k].is_ascii_digit() {
            let start = k;
            while k < chars.len() && (chars[k].is_ascii_digit() || chars[k] == '.') {
                k += 1;
            }
            if k + 1 < chars.len()
                && chars[k] == 'e'
                && (chars[k + 1].is_ascii_digit() || chars[k + 1] == '-' || chars[k + 1] == '−')
            {
                k += 2;
                while k < chars.len() && chars[k].is_ascii_digit() {
                    k += 1;
                }
            }
            let word: String = chars[start..k].iter().collect();
            if let Ok(v) = word.replace('−', "-").parse::<f64>() {
                out.push((word, v));
            }
        } else {
            k += 1;
        }
    }
    out
}

/// Everything the student reads at `step`: its variables, its sentence, the canvas's labels.
fn shown(lesson: &dyn Lesson, trace: &Trace, k: usize, step: &Step) -> Vec<String> {
    let mut out: Vec<String> = step
        .vars
        .iter()
        .map(|(n, v)| format!("{n} = {}", fmt_value(v)))
        .collect();
    out.push(describe(lesson, trace, k));
    for m in lesson.marks(step) {
        match m {
            Mark::Label { text, .. } | Mark::Tag { text, .. } => out.push(text.into_owned()),
            Mark::Point { label, .. } | Mark::Arrow { label, .. } => out.push(label.to_owned()),
            _ => {}
        }
    }
    out
}

#[test]
fn no_number_shown_is_floating_point_noise() {
    let mut checked = 0usize;
    for (name, lesson) in variants() {
        for (run, lesson, trace) in runs(lesson, &name) {
            // The first and last steps and a spread between (every step of a short run).
            let n = trace.len();
            let every = (n / 200).max(1);
            for k in (0..n).step_by(every).chain([n.saturating_sub(1)]) {
                let step = &trace.steps[k];
                for text in shown(lesson.as_ref(), &trace, k, step) {
                    for (word, v) in numbers_in(&text) {
                        checked += 1;
                        assert!(
                            v == 0.0 || v.abs() >= 1e-12,
                            "{run}, step {k}: {word} is noise, shown in «{text}»"
                        );
                    }
                }
            }
        }
    }
    assert!(checked > 10_000, "only {checked} numbers looked at");
}

#[test]
fn the_formatter_shows_noise_as_zero() {
    use pixelstep::trace::fmt_num;
    assert_eq!(fmt_num(-2.498e-16), "0");
    assert_eq!(fmt_num(2.2204e-16), "0");
    assert_eq!(fmt_num(1e-12), "1.0000e-12");
    assert_eq!(fmt_num(-3.0e-5), "−3.0000e-5");
    let v = Value::Vector {
        labels: &["x", "y"],
        values: [1.3846, 2.2204e-16].into(),
    };
    assert_eq!(fmt_value(&v), "(1.3846, 0)");
}

/// How far `v`'s fraction lies from a half.
fn from_half(v: f64) -> f64 {
    ((v - v.floor()) - 0.5).abs()
}

/// The values step `s` of lesson `id` rounds to a pixel with ⌊v + ½⌋, read from its variables
/// as the listing names them (the test's own reading, not the lesson's tie check).
fn rounded_values(id: &str, s: &Step) -> Vec<f64> {
    let num = |name: &str| match s.var(name) {
        Some(Value::Num(v)) => Some(*v),
        _ => None,
    };
    // (dda-line, clipping and perspective round exactly: their steps say where the floats
    // would round otherwise, which tests/ties.rs checks against whole-number arithmetic.)
    match (id, s.line) {
        // §1.6.2's line 7: plot (x, round(y_0)).
        ("forward-diff", 7) => num("y0").into_iter().collect(),
        // §1.2's line 3: the pixel of (xs, ys).
        ("ndc", 3) => [num("xs"), num("ys")].into_iter().flatten().collect(),
        _ => Vec::new(),
    }
}

#[test]
fn a_rounding_tie_is_said_in_the_steps_sentence() {
    let mut ties = 0;
    for (name, lesson) in variants() {
        for (run, lesson, trace) in runs(lesson, &name) {
            for (k, s) in trace.steps.iter().enumerate() {
                for v in rounded_values(lesson.id(), s) {
                    if from_half(v) >= 1e-9 {
                        continue;
                    }
                    ties += 1;
                    let sentence = describe(lesson.as_ref(), &trace, k);
                    let says = if v == v.floor() + 0.5 {
                        sentence.contains("exactly halfway")
                    } else {
                        sentence.contains("round-off")
                    };
                    assert!(says, "{run}, step {k}: {v:?} is a tie, but: {sentence}");
                }
            }
        }
    }
    assert!(ties > 0, "no tie met: the check above checked nothing");
}

#[test]
fn forward_differences_on_the_old_default_say_that_round_off_decided_column_15() {
    // y = 0.01x³ − 0.33x² + 3x + 1: y(15) = 33.75 − 74.25 + 45 + 1 = 5.5 exactly, a tie; the
    // difference table reaches it as 5.4999…, so the pixel is (15, 5), not ⌊5.5 + ½⌋ = 6.
    let mut l = lessons::by_id("forward-diff").expect("registered");
    l.set_param("d", "1").expect("a number");
    let trace = l.trace();
    let k = trace
        .steps
        .iter()
        .position(|s| s.line == 7 && s.var("pixel") == Some(&Value::Pixel(15, 5)))
        .expect("column 15 is plotted at row 5");
    let sentence = describe(l.as_ref(), &trace, k);
    assert!(
        sentence.contains("5.5")
            && sentence.contains("round-off")
            && sentence.contains("would round to 6"),
        "{sentence}"
    );
    // The new default has no tie in any column.
    let l = lessons::by_id("forward-diff").expect("registered");
    for s in l.trace().steps.iter().filter(|s| s.line == 7) {
        let Some(Value::Num(y0)) = s.var("y0") else {
            panic!("line 7 shows y0");
        };
        assert!(from_half(*y0) > 0.09, "y0 = {y0} is near a tie");
    }
}

#[test]
fn a_step_that_names_its_pixel_writes_that_pixel() {
    // A step showing `pixel = (x, y)` that writes one pixel writes (x, y), not its neighbour:
    // a pixel plotted before its step's record would be counted to the step before.
    let mut checked = 0;
    let mut wrong = Vec::new();
    for (name, lesson) in variants() {
        for (run, _lesson, trace) in runs(lesson, &name) {
            for (k, s) in trace.steps.iter().enumerate() {
                let Some(Value::Pixel(x, y)) = s.var("pixel") else {
                    continue;
                };
                let before = k.checked_sub(1).map_or(0, |j| trace.steps[j].pixels());
                if let [f] = &trace.pixels[before.min(s.pixels())..s.pixels()] {
                    checked += 1;
                    if (f.x, f.y) != (*x, *y) {
                        wrong.push(format!(
                            "{run}, step {k} (line {}) shows pixel ({x}, {y}) but writes ({}, {})",
                            s.line, f.x, f.y
                        ));
                    }
                }
            }
        }
    }
    wrong.dedup_by_key(|w| w.split(',').next().unwrap_or_default().to_owned());
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(checked > 1000, "only {checked} steps checked");
}
