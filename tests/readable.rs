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

/// [`runs`], and each of the lesson's actions (the ray lessons' presets) on its defaults.
fn runs_and_presets(lesson: Box<dyn Lesson>, name: &str) -> Vec<(String, Box<dyn Lesson>, Trace)> {
    let id = lesson.id();
    let mut out = runs(lesson, name);
    for &action in out[0].1.actions() {
        let mut l = lessons::by_id(id).expect("registered");
        if l.act(action) {
            let t = l.trace();
            out.push((format!("{name} (preset {action})"), l, t));
        }
    }
    out
}

#[test]
fn each_pixel_is_written_by_its_own_step_at_a_line_that_writes() {
    // Every pixel is written by a step at a line its listing marks as writing pixels (the
    // plot, the blend, the "every other pixel" loop): a pixel plotted before its step's record
    // would be counted to the step before, on another line ("f ⇐ fog factor" writing the
    // colour the next line computes). And a step showing `pixel = (x, y)` that writes one pixel
    // writes (x, y), not its neighbour.
    let mut checked = 0;
    let mut wrong = Vec::new();
    let mut off_line = Vec::new();
    for (name, lesson) in variants() {
        for (run, lesson, trace) in runs_and_presets(lesson, &name) {
            let writes = |line: u32| {
                lesson
                    .listing()
                    .iter()
                    .any(|l| l.number == line && l.writes)
            };
            for (k, s) in trace.steps.iter().enumerate() {
                let before = k.checked_sub(1).map_or(0, |j| trace.steps[j].pixels());
                if s.pixels() > before && !writes(s.line) {
                    let text = lesson
                        .listing()
                        .iter()
                        .find(|l| l.number == s.line)
                        .map_or("", |l| l.text);
                    off_line.push(format!(
                        "{run}: step {} writes {} pixel(s) at line {} («{text}»), which the \
                         listing does not mark as writing",
                        k + 1,
                        s.pixels() - before,
                        s.line
                    ));
                }
                let Some(Value::Pixel(x, y)) = s.var("pixel") else {
                    continue;
                };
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
    off_line.dedup_by_key(|w| w.split(':').next().unwrap_or_default().to_owned());
    assert!(off_line.is_empty(), "{}", off_line.join("\n"));
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(checked > 1000, "only {checked} steps checked");
}

/// The numbers of a colour or vector variable, or of a number.
fn numbers_of(v: &Value) -> Vec<f64> {
    match v {
        Value::Vector { values, .. } => values.iter().copied().collect(),
        Value::Num(x) | Value::Tie(x) => vec![*x],
        _ => Vec::new(),
    }
}

/// A lesson's input `name` as numbers (`0.85,0.4,0.25`).
fn input(lesson: &dyn Lesson, name: &str) -> Vec<f64> {
    lesson
        .params()
        .iter()
        .find(|p| p.name == name)
        .map(|p| {
            p.value
                .to_text()
                .split(',')
                .filter_map(|t| t.trim().parse().ok())
                .collect()
        })
        .unwrap_or_default()
}

/// What line's formula gives, before any clamp, for the steps whose formula a test can redo
/// from the step's own variables and the lesson's inputs: gouraud-phong's ambient + diffuse +
/// specular, lighting's c·(la + ld) + ls, fog's linear law (end − z) / (end − start).
fn by_formula(lesson: &dyn Lesson, s: &Step) -> Option<(&'static str, Vec<f64>)> {
    let num = |name: &str| s.var(name).map(numbers_of);
    match lesson.id() {
        "gouraud-phong" if s.line == 5 => {
            let (a, d, sp) = (num("ambient")?, num("diffuse")?, num("specular")?);
            Some(("colour", (0..3).map(|k| a[k] + d[k] + sp[0]).collect()))
        }
        "lighting" if s.line == 13 || s.line == 14 => {
            let c = input(lesson, "colour");
            let la = num("la")?[0];
            let ld = num("ld (toon)").or_else(|| num("ld"))?[0];
            let ls = num("ls")?[0];
            Some(("colour", c.iter().map(|c| c * (la + ld) + ls).collect()))
        }
        "fog" if s.line == 5 && input(lesson, "start").len() == 1 => {
            let law = lesson
                .params()
                .iter()
                .find(|p| p.name == "law")?
                .value
                .to_text();
            let (start, end) = (input(lesson, "start")[0], input(lesson, "end")[0]);
            let z = num("z")?[0];
            (law == "linear" && end > start).then(|| ("f", vec![(end - z) / (end - start)]))
        }
        _ => None,
    }
}

#[test]
fn a_clamp_is_said_wherever_it_changes_what_the_formula_gives() {
    // A value shown clamped (a colour channel past 1, a fog factor past 1) without a word would
    // read as a wrong sum to a student who adds the terms by hand: the step records the clamp,
    // its sentence says it, and the clamped variable shows the clamped values.
    let mut redone = 0;
    let mut wrong = Vec::new();
    for (name, lesson) in variants() {
        for (run, lesson, trace) in runs(lesson, &name) {
            for (k, s) in trace.steps.iter().enumerate() {
                if !trace.shows(k) {
                    continue;
                }
                let said = describe(lesson.as_ref(), &trace, k);
                let clamps: Vec<&pixelstep::trace::Clamp> = s
                    .vars
                    .iter()
                    .filter_map(|(_, v)| match v {
                        Value::Clamped(c) => Some(&**c),
                        _ => None,
                    })
                    .collect();
                for c in &clamps {
                    let shown = s.var(c.of).map(numbers_of).unwrap_or_default();
                    if shown != c.clamped() || !said.contains("is clamped to") {
                        wrong.push(format!(
                            "{run}, step {}: the clamp of {} is not shown or not said: {said}",
                            k + 1,
                            c.of
                        ));
                    }
                }
                let Some((of, formula)) = by_formula(lesson.as_ref(), s) else {
                    continue;
                };
                redone += 1;
                let outside = formula.iter().any(|v| !(-1e-12..=1.0 + 1e-12).contains(v));
                if outside && !clamps.iter().any(|c| c.of == of) {
                    wrong.push(format!(
                        "{run}, step {} (line {}): the formula gives {of} = {formula:?}, shown \
                         clamped without a word: {said}",
                        k + 1,
                        s.line
                    ));
                }
            }
        }
    }
    wrong.dedup_by_key(|w| w.split(',').next().unwrap_or_default().to_owned());
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    assert!(redone > 1000, "only {redone} steps' formulas redone");
}
