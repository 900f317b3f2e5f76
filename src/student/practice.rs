//! A student's code on many inputs: the quiz's practice inputs (each handle dragged to a random
//! point), each run beside the lesson's algorithm; the first input where they differ is
//! shrunk, as property tests shrink, to a smaller one that still fails.

use super::verdict::{judge, Verdict};
use super::{inputs, Input, Run};
use crate::lessons::{self, Lesson, ParamValue};

/// Runs a student's script on inputs (its variables, and the screen's width and height).
pub type Runner<'a> = dyn FnMut(&[(String, Input)], (i64, i64)) -> Run + 'a;

/// The lesson's inputs as `--set` assignments, in order.
pub fn assignments(lesson: &dyn Lesson) -> Vec<(String, String)> {
    lesson
        .params()
        .iter()
        .map(|p| (p.name.to_owned(), p.value.to_text()))
        .collect()
}

/// The verdict on one input: the student's run and the lesson's, compared.
pub fn check_one(lesson: &dyn Lesson, runner: &mut Runner) -> (Verdict, Run) {
    let screen = lesson.screen();
    let run = runner(&inputs(lesson), (screen.width, screen.height));
    let reference = lesson.trace();
    (judge(lesson, &reference, &run), run)
}

/// What checking on random inputs found.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// How many inputs were tried.
    pub tried: usize,
    /// On how many the student's code agreed.
    pub agreed: usize,
    /// The first input where it did not, shrunk.
    pub failure: Option<Failure>,
}

/// An input where the student's code differs (or fails), as small as shrinking found.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// The input, as `--set` assignments.
    pub inputs: Vec<(String, String)>,
    /// The verdict there.
    pub verdict: Verdict,
    /// Which practice input (0-based) failed first, before shrinking.
    pub index: usize,
    /// How many smaller inputs shrinking tried.
    pub tries: usize,
}

impl Failure {
    /// The input as command-line arguments: `--set x0=1.5 --set y0=2 …`.
    pub fn set_arguments(&self) -> String {
        self.inputs
            .iter()
            .map(|(n, v)| format!("--set {n}={v}"))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The input as a permalink's fields: `x0=1.5&y0=2&…`.
    pub fn link_fields(&self) -> String {
        self.inputs
            .iter()
            .map(|(n, v)| format!("{n}={v}"))
            .collect::<Vec<_>>()
            .join("&")
    }
}

/// How many smaller inputs shrinking tries at most.
const SHRINK_TRIES: usize = 300;

/// Runs the student's code on `n` practice inputs drawn from `seed`, starting from `base`
/// (the lesson as the student set it: its choices and screen stay). Stops at the first input
/// where it differs, and shrinks that.
pub fn check_random(base: &dyn Lesson, n: usize, seed: u32, runner: &mut Runner) -> Report {
    let start = assignments(base);
    let mut agreed = 0;
    for i in 0..n {
        let Some(mut lesson) = lessons::by_id(base.id()) else {
            break;
        };
        for (name, value) in &start {
            let _ = lesson.set_param(name, value);
        }
        lesson.scatter(seed.wrapping_add(i as u32));
        let (verdict, _) = check_one(lesson.as_ref(), runner);
        if verdict.agrees() {
            agreed += 1;
            continue;
        }
        let (inputs, verdict, tries) = shrink(lesson.as_mut(), verdict, runner);
        return Report {
            tried: i + 1,
            agreed,
            failure: Some(Failure {
                inputs,
                verdict,
                index: i,
                tries,
            }),
        };
    }
    Report {
        tried: n,
        agreed,
        failure: None,
    }
}

/// How big an input is, for shrinking: the lesson's steps on it, then how many of its numbers
/// are not whole, then how many are not halves.
fn size(lesson: &dyn Lesson) -> (usize, usize, usize) {
    let mut fractions = (0, 0);
    for p in lesson.params() {
        let mut count = |v: f64| {
            fractions.0 += usize::from(v.fract() != 0.0);
            fractions.1 += usize::from((2.0 * v).fract() != 0.0);
        };
        match p.value {
            ParamValue::Num(v) => count(v),
            ParamValue::Points(ps) => ps.iter().flatten().for_each(|v| count(*v)),
            _ => {}
        }
    }
    (lesson.trace().len(), fractions.0, fractions.1)
}

/// An input's value as one number, if it is one.
fn number_of(v: &ParamValue) -> Option<f64> {
    match v {
        ParamValue::Num(v) => Some(*v),
        ParamValue::Int(v) => Some(*v as f64),
        _ => None,
    }
}

/// Smaller values to try for each input: whole and half numbers, its default and halfway to
/// it, and halfway toward its sibling (`x1` toward `x0`, which shortens a line).
fn candidates(lesson: &dyn Lesson) -> Vec<(String, String)> {
    let params = lesson.params();
    let defaults = lessons::by_id(lesson.id())
        .map(|l| l.params())
        .unwrap_or_default();
    let stem = |name: &'static str| name.trim_end_matches(|c: char| c.is_ascii_digit());
    let mut out = Vec::new();
    for p in &params {
        if let ParamValue::Points(ps) = &p.value {
            let round = |f: &dyn Fn(f64) -> f64| {
                ps.iter()
                    .map(|q| format!("{},{}", f(q[0]), f(q[1])))
                    .collect::<Vec<_>>()
                    .join(";")
            };
            out.push((p.name.to_owned(), round(&f64::round)));
            out.push((p.name.to_owned(), round(&|v| (2.0 * v).round() / 2.0)));
            continue;
        }
        let Some(v) = number_of(&p.value) else {
            continue;
        };
        let mut targets = vec![v.round(), (2.0 * v).round() / 2.0];
        if let Some(d) = defaults
            .iter()
            .find(|d| d.name == p.name)
            .and_then(|d| number_of(&d.value))
        {
            targets.extend([d, (v + d) / 2.0]);
        }
        if stem(p.name).len() < p.name.len() {
            let siblings = params
                .iter()
                .filter(|q| q.name != p.name && stem(q.name) == stem(p.name));
            targets.extend(
                siblings
                    .filter_map(|q| number_of(&q.value))
                    .map(|w| ((v + w) / 2.0 * 4.0).round() / 4.0),
            );
        }
        let whole = matches!(p.value, ParamValue::Int(_));
        for t in targets {
            let t = if whole { t.round() } else { t };
            if t != v && t.is_finite() {
                out.push((p.name.to_owned(), format!("{t}")));
            }
        }
    }
    out
}

/// Shrinks a failing input: takes any candidate that still fails and is smaller, until none
/// is or the tries run out. Gives the input, its verdict and the number of tries.
fn shrink(
    lesson: &mut dyn Lesson,
    mut verdict: Verdict,
    runner: &mut Runner,
) -> (Vec<(String, String)>, Verdict, usize) {
    let mut tries = 0;
    let mut best = size(lesson);
    'better: while tries < SHRINK_TRIES {
        for (name, value) in candidates(lesson) {
            if tries >= SHRINK_TRIES {
                break 'better;
            }
            let before = assignments(lesson);
            if lesson.set_param(&name, &value).is_err() {
                continue;
            }
            tries += 1;
            let smaller = size(lesson);
            if smaller < best {
                let (v, _) = check_one(lesson, runner);
                if !v.agrees() {
                    (best, verdict) = (smaller, v);
                    continue 'better;
                }
            }
            // Back to where it was.
            for (n, v) in &before {
                let _ = lesson.set_param(n, v);
            }
        }
        break;
    }
    (assignments(lesson), verdict, tries)
}
