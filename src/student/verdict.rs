//! The verdict on a student's run: it agrees with the lesson's algorithm, or here is the first
//! difference, in words, with the step of each side where it shows.
//!
//! Pixels are compared as the picture: the set of pixels written (the last colour written to
//! each), so that plotting in another order, or a pixel twice, is a remark and not a failure.
//! The first difference is found walking both sides' writes in order, as the side-by-side
//! timeline aligns them: the first write of either side that the other side's picture lacks.
//! A ray's parameter and a refracted direction agree within 1e-9 relative (1e-12 absolute
//! near zero).

use super::{contract, Produces, Run, ScriptError};
use crate::lessons::Lesson;
use crate::trace::{fmt_pixel, fmt_value, Fragment, Rule, Trace, Value};
use serde_json::{json, Value as Json};
use std::collections::HashMap;

/// How closely numbers must agree: relative, and absolute near zero.
const RELATIVE: f64 = 1e-9;
const ABSOLUTE: f64 = 1e-12;
/// How closely colour channels must agree.
const CHANNEL: f64 = 1e-6;

/// What the comparison found.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// The same picture (or result); with remarks on what differs harmlessly.
    Agrees {
        /// Order, repeats, dropped plots, colours not compared.
        remarks: Vec<String>,
    },
    /// The first difference.
    Differs(Difference),
    /// The script stopped before its end (a syntax error, a runtime error, a limit).
    Failed(ScriptError),
}

/// Where the student's run first differs from the lesson's.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// What differs, in a sentence or two.
    pub sentence: String,
    /// The student's step where it shows (0-based).
    pub student_step: usize,
    /// The lesson's step where it shows (0-based).
    pub lesson_step: usize,
    /// The pixel to outline, if a pixel differs.
    pub pixel: Option<(i64, i64)>,
}

impl Verdict {
    /// Whether the run agrees.
    pub fn agrees(&self) -> bool {
        matches!(self, Self::Agrees { .. })
    }

    /// The verdict in words, for the page and the command line.
    pub fn sentence(&self) -> String {
        match self {
            Self::Agrees { remarks } if remarks.is_empty() => {
                "agrees with the booklet's algorithm.".to_owned()
            }
            Self::Agrees { remarks } => {
                format!("agrees with the booklet's algorithm. {}", remarks.join(" "))
            }
            Self::Differs(d) => d.sentence.clone(),
            Self::Failed(e) => format!("your script stopped: {e}"),
        }
    }

    /// As JSON: `{"verdict": "agrees" | "differs" | "failed", "sentence": …, …}`.
    pub fn to_json(&self) -> Json {
        match self {
            Self::Agrees { remarks } => {
                json!({ "verdict": "agrees", "sentence": self.sentence(), "remarks": remarks })
            }
            Self::Differs(d) => json!({
                "verdict": "differs",
                "sentence": d.sentence,
                "student_step": d.student_step,
                "lesson_step": d.lesson_step,
                "pixel": d.pixel.map(|(x, y)| [x, y]),
            }),
            Self::Failed(e) => json!({
                "verdict": "failed",
                "sentence": self.sentence(),
                "message": e.message,
                "line": e.line,
                "column": e.column,
                "syntax": e.syntax,
            }),
        }
    }
}

/// Judges `run` (the student's, on `lesson`'s current inputs) against `reference`, the
/// lesson's own trace of those inputs.
pub fn judge(lesson: &dyn Lesson, reference: &Trace, run: &Run) -> Verdict {
    if let Some(e) = &run.error {
        return Verdict::Failed(e.clone());
    }
    let Some(c) = contract(lesson.id()) else {
        return Verdict::Failed(ScriptError {
            message: format!("the lesson '{}' takes no code of yours", lesson.id()),
            line: 0,
            column: 0,
            syntax: false,
        });
    };
    match c.produces {
        Produces::Pixels { colours } => pixels(reference, run, colours),
        Produces::RayT => ray_t(lesson, reference, run),
        Produces::Refraction => refraction(lesson, reference, run),
        Produces::Specular => specular(lesson, reference, run),
    }
}

/// The picture a list of writes leaves: each pixel's last colour.
fn picture(writes: &[Fragment]) -> HashMap<(i64, i64), [f64; 3]> {
    writes
        .iter()
        .map(|f| ((f.x, f.y), [f.rgba[0], f.rgba[1], f.rgba[2]]))
        .collect()
}

/// The step (0-based) of `trace` that wrote its pixel `k`.
fn step_writing(trace: &Trace, k: usize) -> usize {
    trace
        .steps
        .partition_point(|s| s.pixels() <= k)
        .min(trace.len().saturating_sub(1))
}

/// A count with its noun: "1 pixel", "3 pixels".
fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

fn pixels(reference: &Trace, run: &Run, colours: bool) -> Verdict {
    let (mine, theirs) = (&run.trace.pixels, &reference.pixels);
    let (my_picture, their_picture) = (picture(mine), picture(theirs));
    let at = |p: &Fragment| (p.x, p.y);
    // The first write of either side that the other's picture lacks.
    let first = (0..mine.len().max(theirs.len())).find(|&k| {
        let s = mine.get(k).filter(|p| !their_picture.contains_key(&at(p)));
        let l = theirs.get(k).filter(|p| !my_picture.contains_key(&at(p)));
        s.is_some() || l.is_some()
    });
    if let Some(k) = first {
        return Verdict::Differs(first_difference(
            reference,
            run,
            k,
            &my_picture,
            &their_picture,
        ));
    }
    // The same pixels: the colours, where the lesson's are the algorithm's and the student
    // gave them.
    let compare_colours = colours && run.plain_plots == 0;
    if compare_colours {
        let wrong = mine.iter().enumerate().find(|(_, p)| {
            let (a, b) = (my_picture[&at(p)], their_picture[&at(p)]);
            a.iter().zip(&b).any(|(u, v)| (u - v).abs() > CHANNEL)
        });
        if let Some((k, p)) = wrong {
            let (a, b) = (my_picture[&at(p)], their_picture[&at(p)]);
            let lesson_k = theirs.iter().rposition(|q| at(q) == at(p)).unwrap_or(0);
            let lesson_step = step_writing(reference, lesson_k);
            return Verdict::Differs(Difference {
                sentence: format!(
                    "your step {} plotted {} in colour {}; the booklet's algorithm colours it {}{}.",
                    step_writing(&run.trace, k) + 1,
                    fmt_pixel(p.x, p.y),
                    rgb(a),
                    rgb(b),
                    at_that_point(reference, lesson_step)
                ),
                student_step: step_writing(&run.trace, k),
                lesson_step,
                pixel: Some(at(p)),
            });
        }
    }
    let mut remarks = Vec::new();
    let my_order: Vec<(i64, i64)> = first_writes(mine);
    if my_order != first_writes(theirs) {
        remarks.push(
            "Your pixels come in another order than the booklet's: the picture is the same."
                .to_owned(),
        );
    }
    // Repeats beyond the booklet's own (a circle's axis pixels are written by several
    // octants in the listing too).
    let (repeats, its_repeats) = (
        mine.len() - my_picture.len(),
        theirs.len() - their_picture.len(),
    );
    if repeats > its_repeats {
        remarks.push(format!(
            "You wrote {} where the booklet's algorithm writes {}: the picture is the same.",
            count(mine.len(), "plot"),
            theirs.len()
        ));
    }
    if run.off_screen > 0 {
        remarks.push(format!(
            "{} fell off the screen and {} dropped, as the app clips.",
            count(run.off_screen, "plot"),
            if run.off_screen == 1 { "was" } else { "were" }
        ));
    }
    if colours && run.plain_plots > 0 {
        remarks.push(
            "Colours were not compared: plot(x, y, r, g, b) every pixel to compare them too."
                .to_owned(),
        );
    }
    Verdict::Agrees { remarks }
}

/// Each pixel once, in the order first written.
fn first_writes(writes: &[Fragment]) -> Vec<(i64, i64)> {
    let mut seen = std::collections::HashSet::new();
    writes
        .iter()
        .map(|f| (f.x, f.y))
        .filter(|p| seen.insert(*p))
        .collect()
}

/// A colour as `(r, g, b)`.
fn rgb(c: [f64; 3]) -> String {
    let v = fmt_value(&Value::Numbers(c.to_vec()));
    format!("({})", v.trim_start_matches('[').trim_end_matches(']'))
}

/// The sentence for the first difference, at write `k` of either side.
fn first_difference(
    reference: &Trace,
    run: &Run,
    k: usize,
    my_picture: &HashMap<(i64, i64), [f64; 3]>,
    their_picture: &HashMap<(i64, i64), [f64; 3]>,
) -> Difference {
    let (mine, theirs) = (&run.trace.pixels, &reference.pixels);
    let s = mine.get(k).map(|p| (p.x, p.y));
    let l = theirs.get(k).map(|p| (p.x, p.y));
    let student_step = if k < mine.len() {
        step_writing(&run.trace, k)
    } else {
        run.trace.len().saturating_sub(1)
    };
    let lesson_step = if k < theirs.len() {
        step_writing(reference, k)
    } else {
        reference.len().saturating_sub(1)
    };
    let extra = mine
        .iter()
        .filter(|p| !their_picture.contains_key(&(p.x, p.y)));
    let extra = first_writes(&extra.copied().collect::<Vec<_>>()).len();
    let missing = theirs
        .iter()
        .filter(|p| !my_picture.contains_key(&(p.x, p.y)));
    let missing = first_writes(&missing.copied().collect::<Vec<_>>()).len();
    let mut tally = Vec::new();
    if extra > 0 {
        tally.push(format!(
            "{} of yours not in its picture",
            count(extra, "pixel")
        ));
    }
    if missing > 0 {
        tally.push(format!(
            "{} of its missing from yours",
            count(missing, "pixel")
        ));
    }
    let tally = format!(" In all: {}.", tally.join(", "));
    let point = at_that_point(reference, lesson_step);
    let plotted = |n: usize| count(n, "plot");
    // "your step 18 plotted (12, 6)", and the booklet's pixel, for the sentences below.
    let yours = s.map(|s| {
        format!(
            "your step {} plotted {}",
            student_step + 1,
            fmt_pixel(s.0, s.1)
        )
    });
    let yours = yours.unwrap_or_default();
    let its = l.map_or(String::new(), |l| fmt_pixel(l.0, l.1));
    let (sentence, pixel) = match (s, l) {
        // A pixel of the student's that the booklet's picture lacks, where the booklet's
        // write at the same point is one the student makes too (or there is none).
        (Some(s), l)
            if !their_picture.contains_key(&s) && l.is_none_or(|l| my_picture.contains_key(&l)) =>
        {
            let then = match theirs.len() {
                0 => ": it plots no pixel at all here".to_owned(),
                n if k >= n => format!(": it stops after {}", plotted(n)),
                _ => point.clone(),
            };
            (
                format!("{yours}, which the booklet's algorithm never plots{then}."),
                s,
            )
        }
        (Some(s), Some(_)) if !their_picture.contains_key(&s) => (
            format!("{yours}; the booklet's algorithm plots {its}{point}."),
            s,
        ),
        (Some(_), Some(l)) => (
            format!(
                "{yours}; the booklet's algorithm plots {its}, which your code never plots{point}."
            ),
            l,
        ),
        (None, Some(l)) if mine.is_empty() => (
            format!(
                "your code plotted no pixel; the booklet's algorithm plots {its} first{point}."
            ),
            l,
        ),
        (None, Some(l)) => (
            format!(
                "your code stopped after {}; the booklet's algorithm goes on to plot {its}{point}.",
                plotted(mine.len())
            ),
            l,
        ),
        // (No difference at k: `first` never picks such a k.)
        _ => (String::new(), (0, 0)),
    };
    // An exact decision about one of the two pixels, where the listing's floats would decide
    // the other way (a script that follows the listing in floats differs just there); else a
    // rounding tie where the booklet's algorithm decides: the same maths in another order can
    // round the other way, and a student checking by hand should know it.
    let concerned = [s, l];
    let tie = exact_tie(reference, &concerned)
        .or_else(|| {
            reference.steps.get(lesson_step).and_then(|s| {
                s.vars.iter().find_map(|(name, v)| {
                    crate::trace::tie_or_decision_sentence(name, v).map(|t| format!(" {t}"))
                })
            })
        })
        .unwrap_or_default();
    Difference {
        sentence: format!("{sentence}{tally}{tie}"),
        student_step,
        lesson_step,
        pixel: Some(pixel),
    }
}

/// What a verdict says where the first difference is about a pixel (one of `pixels`) that the
/// booklet's algorithm decided exactly and the listing's floats would have decided otherwise:
/// the tie, the exact value and the rule, and how to decide it exactly.
fn exact_tie(reference: &Trace, pixels: &[Option<(i64, i64)>]) -> Option<String> {
    let (name, d) = reference.steps.iter().find_map(|s| {
        s.vars.iter().find_map(|(name, v)| match v {
            Value::Decided(d)
                if d.differs()
                    && pixels
                        .iter()
                        .flatten()
                        .any(|p| [d.exact_pixel, d.float_pixel].contains(&Some(*p))) =>
            {
                Some((*name, d))
            }
            _ => None,
        })
    })?;
    let how = match d.rule {
        Rule::Round | Rule::Last => {
            "check the float's rounding against the line itself with orient, the exact \
             side-of-line test among the helpers: with the end points a, b as [i, j] \
             (a_i < b_i), the line's j at i = c lies below the half h exactly when \
             orient(a, b, [c, h]) > 0 (the app's solution does just that)"
        }
        Rule::Start | Rule::End => {
            "check ⌈x⌉ against the edge itself with orient, the exact side-of-line test among \
             the helpers: for an edge from a up to b, the centre (X, Y) is at or right of it \
             exactly when orient(a, b, [X, Y]) ≤ 0 (the app's solution does just that)"
        }
    };
    Some(format!(
        " This is an exact tie, decided by the rule: {} A script that follows the listing in \
         floating point lands on the other side here; to decide it exactly, {how}.",
        crate::trace::decision_sentence(name, d)
    ))
}

/// " — at that point its q = (7, 3.52), …": up to three of the lesson's variables at `step`,
/// those this step changed first, then those changed since the step that wrote the pixel
/// before (the inputs, which no step changes, are left out).
fn at_that_point(reference: &Trace, step: usize) -> String {
    let Some(s) = reference.steps.get(step) else {
        return String::new();
    };
    let before = step.checked_sub(1).and_then(|j| reference.steps.get(j));
    // The step that wrote the pixel before this one; for the first, the first step (what
    // the inputs set there, the end points, is not news at the first pixel).
    let k = s.pixels().saturating_sub(1);
    let since = if k > 0 {
        reference
            .steps
            .get(reference.steps[..step].partition_point(|p| p.pixels() < k))
    } else {
        reference.steps.first().filter(|_| step > 0)
    };
    let changed = |from: Option<&crate::trace::Step>, name: &str, v: &Value| {
        from.is_none_or(|p| p.var(name) != Some(v))
    };
    let mut vars: Vec<(bool, &crate::trace::Var)> = s
        .vars
        .iter()
        .filter(|(_, v)| {
            !matches!(
                v,
                Value::Table { .. }
                    | Value::Text(_)
                    | Value::Tie(_)
                    | Value::Decided(_)
                    | Value::Clamped(_)
            )
        })
        .filter(|(name, v)| changed(since, name, v))
        .map(|var| (!changed(before, var.0, &var.1), var))
        .collect();
    // What this step changed, then values before truth values (a condition of an earlier line).
    vars.sort_by_key(|(unchanged_here, (_, v))| (*unchanged_here, matches!(v, Value::Bool(_))));
    let shown: Vec<String> = vars
        .iter()
        .take(3)
        .map(|(_, (name, v))| {
            let v = fmt_value(v);
            format!(
                "{name} = {}",
                v.split_whitespace().collect::<Vec<_>>().join(" ")
            )
        })
        .collect();
    if shown.is_empty() {
        String::new()
    } else {
        format!(" — at that point its {}", shown.join(", "))
    }
}

/// Whether two numbers agree.
fn close(a: f64, b: f64) -> bool {
    // (An infinity agrees only with itself: ∞ − t is never within a tolerance of ∞.)
    a == b
        || (a.is_finite()
            && b.is_finite()
            && (a - b).abs() <= ABSOLUTE.max(RELATIVE * a.abs().max(b.abs())))
}

/// A number as the app writes it.
fn num(v: f64) -> String {
    fmt_value(&Value::Num(v))
}

/// A script's value in words, for a verdict.
fn shown(v: &Json) -> String {
    match v {
        Json::Null => "()".to_owned(),
        Json::Number(n) => n.as_f64().map_or_else(|| n.to_string(), num),
        other => {
            let s = other.to_string();
            if s.chars().count() > 80 {
                format!("{}…", s.chars().take(80).collect::<String>())
            } else {
                s
            }
        }
    }
}

/// A number from JSON, with the names the app gives infinities and NaN.
fn json_num(v: &Json) -> Option<f64> {
    v.as_f64().or_else(|| match v.as_str()? {
        "NaN" => Some(f64::NAN),
        "inf" => Some(f64::INFINITY),
        "-inf" => Some(f64::NEG_INFINITY),
        _ => None,
    })
}

/// The last steps of both sides, for a verdict on a result.
fn last_steps(reference: &Trace, run: &Run) -> (usize, usize) {
    (
        run.trace.len().saturating_sub(1),
        reference.len().saturating_sub(1),
    )
}

/// The first variable both sides name whose last values differ, as " (your tc = …, its tc =
/// …)", with the student's and the lesson's steps where those values were set.
fn first_named_difference(reference: &Trace, run: &Run) -> Option<(String, usize, usize)> {
    first_named_difference_at(reference, reference.len().checked_sub(1)?, run)
}

/// [`first_named_difference`] against the lesson's step `k` (where the lesson's result is
/// complete, when steps about other things follow).
fn first_named_difference_at(
    reference: &Trace,
    k: usize,
    run: &Run,
) -> Option<(String, usize, usize)> {
    let theirs = reference.steps.get(k)?;
    let mine = run.trace.steps.last()?;
    for (name, v) in theirs.vars.iter() {
        let (Some(a), Some(b)) = (mine.var(name).and_then(scalar), scalar(v)) else {
            continue;
        };
        if close(a, b) || (a.is_nan() && b.is_nan()) {
            continue;
        }
        let set_at = |t: &Trace, want: &Value| {
            t.steps
                .iter()
                .position(|s| s.var(name) == Some(want))
                .unwrap_or(0)
        };
        let (ms, ls) = (set_at(&run.trace, mine.var(name)?), set_at(reference, v));
        return Some((
            format!(" Your {name} = {}; its {name} = {}.", num(a), num(b)),
            ms,
            ls,
        ));
    }
    None
}

/// A value as one number, if it is one.
fn scalar(v: &Value) -> Option<f64> {
    match v {
        Value::Int(i) => Some(*i as f64),
        Value::Num(x) | Value::Tie(x) => Some(*x),
        _ => None,
    }
}

/// A difference with no pixel, between the student's step `s` and the lesson's `l`.
fn differs_at(sentence: String, (s, l): (usize, usize)) -> Verdict {
    Verdict::Differs(Difference {
        sentence,
        student_step: s,
        lesson_step: l,
        pixel: None,
    })
}

/// The script's last value as a number, `None` for `()`, or what else it was (shown) when it
/// is neither.
fn number_or_nothing(run: &Run) -> Result<Option<f64>, String> {
    match &run.result {
        Json::Null => Ok(None),
        v => json_num(v).map(Some).ok_or_else(|| shown(v)),
    }
}

fn ray_t(lesson: &dyn Lesson, reference: &Trace, run: &Run) -> Verdict {
    let expected = lesson.result().unwrap_or(Json::Null);
    let want = expected.get("t").and_then(json_num);
    let (student_step, lesson_step) = last_steps(reference, run);
    let differs = |sentence: String, steps: Option<(usize, usize)>| {
        differs_at(sentence, steps.unwrap_or((student_step, lesson_step)))
    };
    let got = match number_or_nothing(run) {
        Ok(t) => t,
        Err(v) => {
            return differs(
                format!(
                    "your script ended with {v}: a ray's script ends with t (a number) or () for a miss."
                ),
                None,
            )
        }
    };
    let named = first_named_difference(reference, run);
    let why = named.as_ref().map_or("", |n| n.0.as_str());
    let steps = named.as_ref().map(|n| (n.1, n.2));
    let miss = expected
        .get("miss")
        .and_then(Json::as_str)
        .map_or(String::new(), |m| format!(" ({m})"));
    match (got, want) {
        (None, None) => Verdict::Agrees {
            remarks: Vec::new(),
        },
        (Some(t), Some(w)) if close(t, w) => Verdict::Agrees {
            remarks: Vec::new(),
        },
        (Some(t), Some(w)) => differs(
            format!(
                "your t = {}; the booklet's algorithm finds t = {}.{why}",
                num(t),
                num(w)
            ),
            steps,
        ),
        (None, Some(w)) => differs(
            format!(
                "your script says the ray misses; the booklet's algorithm hits at t = {}.{why}",
                num(w)
            ),
            steps,
        ),
        (Some(t), None) => differs(
            format!(
                "your t = {}; the booklet's algorithm says the ray misses{miss}.{why}",
                num(t)
            ),
            steps,
        ),
    }
}

/// The specular term at the lighting lesson's chosen pixel: the script's last value against
/// the lesson's `ls` there, within 1e-9 relative; `()` where the pixel is off the sphere.
fn specular(lesson: &dyn Lesson, reference: &Trace, run: &Run) -> Verdict {
    let expected = lesson.result().unwrap_or(Json::Null);
    let want = expected.get("ls").and_then(json_num);
    // The chosen pixel's steps come first; its last (line 13) holds every term.
    let chosen = reference
        .steps
        .iter()
        .rposition(|s| s.var("e").is_some())
        .unwrap_or(0);
    let student_step = run.trace.len().saturating_sub(1);
    let named = first_named_difference_at(reference, chosen, run);
    let why = named.as_ref().map_or("", |n| n.0.as_str());
    let (s, l) = named
        .as_ref()
        .map_or((student_step, chosen), |n| (n.1, n.2));
    let differs = |sentence: String| differs_at(sentence, (s, l));
    let got = match number_or_nothing(run) {
        Ok(ls) => ls,
        Err(v) => {
            return differs(format!(
                "your script ended with {v}: the specular term's script ends with ls (a number), or () where the pixel is off the sphere."
            ))
        }
    };
    match (got, want) {
        (None, None) => Verdict::Agrees {
            remarks: Vec::new(),
        },
        (Some(a), Some(b)) if close(a, b) => Verdict::Agrees {
            remarks: Vec::new(),
        },
        (Some(a), Some(b)) => differs(format!(
            "your ls = {}; the booklet's model gives ls = {}.{why}",
            num(a),
            num(b)
        )),
        (None, Some(b)) => differs(format!(
            "your script gives no ls; the chosen pixel is on the sphere, where the booklet's model gives ls = {}.",
            num(b)
        )),
        (Some(a), None) => differs(format!(
            "your ls = {}; the chosen pixel is off the sphere, where there is no ls (end with ()).",
            num(a)
        )),
    }
}

fn refraction(lesson: &dyn Lesson, reference: &Trace, run: &Run) -> Verdict {
    let expected = lesson.result().unwrap_or(Json::Null);
    let steps = last_steps(reference, run);
    let differs = |sentence: String| differs_at(sentence, steps);
    let vector = |v: Option<&Json>| -> Option<Vec<f64>> {
        let v: Vec<f64> = v?.as_array()?.iter().map(json_num).collect::<Option<_>>()?;
        (v.len() == 3).then_some(v)
    };
    let want = vector(expected.get("direction"));
    let want_reflected = expected.get("reflected").and_then(Json::as_bool);
    let (got, got_reflected) = match &run.result {
        Json::Null => (None, None),
        v => match (vector(v.get("direction")), v.get("reflected").and_then(Json::as_bool)) {
            (Some(d), Some(r)) => (Some(d), Some(r)),
            _ => {
                return differs(format!(
                    "your script ended with {}: refract's script ends with #{{ direction: [x, y, z], reflected: true or false }}, or () where there is no direction.",
                    shown(v)
                ))
            }
        },
    };
    let vec_text = |v: &[f64]| rgb([v[0], v[1], v[2]]);
    match (got, want) {
        (None, None) => Verdict::Agrees {
            remarks: Vec::new(),
        },
        (None, Some(w)) => differs(format!(
            "your script gives no direction; the booklet's algorithm gives {}.",
            vec_text(&w)
        )),
        (Some(d), None) => {
            let why = expected
                .get("error")
                .and_then(Json::as_str)
                .unwrap_or("there is none");
            differs(format!(
                "your direction is {}; the booklet's algorithm gives none: {why}.",
                vec_text(&d)
            ))
        }
        (Some(d), Some(w)) => {
            if got_reflected != want_reflected {
                let said = |r: Option<bool>| {
                    if r == Some(true) {
                        "reflects (total internal reflection)"
                    } else {
                        "refracts"
                    }
                };
                return differs(format!(
                    "your ray {} to {}; in the booklet's algorithm it {} to {}.",
                    said(got_reflected),
                    vec_text(&d),
                    said(want_reflected),
                    vec_text(&w)
                ));
            }
            let scale = w.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let agree = d
                .iter()
                .zip(&w)
                .all(|(a, b)| (a - b).abs() <= ABSOLUTE.max(RELATIVE * scale));
            if agree {
                Verdict::Agrees {
                    remarks: Vec::new(),
                }
            } else {
                let why = first_named_difference(reference, run).map_or(String::new(), |n| n.0);
                differs(format!(
                    "your direction is {}; the booklet's algorithm gives {}.{why}",
                    vec_text(&d),
                    vec_text(&w)
                ))
            }
        }
    }
}
