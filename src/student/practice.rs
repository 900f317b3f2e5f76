//! A student's code on many inputs: the quiz's practice inputs (each handle dragged to a random
//! point), each run beside the lesson's algorithm; the first input where they differ is
//! shrunk, as property tests shrink, to a smaller one that still fails.

use super::verdict::{judge, Verdict};
use super::{inputs, Input, Run};
use crate::lessons::{self, Lesson, ParamValue};

/// Runs a student's script on inputs (its variables, and the screen's width and height).
pub type Runner<'a> = dyn FnMut(&[(String, Input)], (i64, i64)) -> Run + 'a;

/// A run a check needs: the script's inputs, and the screen's width and height.
pub type Job = (Vec<(String, Input)>, (i64, i64));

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
    let mut check = Checking::new(base, n, seed);
    loop {
        if let Some(report) = check.report() {
            return report.clone();
        }
        if let Some((inputs, screen)) = check.need() {
            let run = runner(&inputs, screen);
            check.give(&run);
        }
    }
}

/// [`check_random`] one run at a time, for a caller whose runs come back later (the web page's
/// script worker): ask [`Self::need`] for the next run's inputs, [`Self::give`] it the run,
/// until [`Self::report`] has the report.
pub struct Checking {
    /// The lesson as the student set it, as assignments.
    start: Vec<(String, String)>,
    /// The lesson's id.
    id: &'static str,
    /// How many practice inputs to try, and from which seed.
    n: usize,
    seed: u32,
    /// On how many the student's code agreed so far.
    agreed: usize,
    /// Where the check is.
    phase: Phase,
}

/// Where a [`Checking`] is.
enum Phase {
    /// Waiting for the run on practice input `i`, which `lesson` holds.
    Trying { i: usize, lesson: Box<dyn Lesson> },
    /// Shrinking the failure found at practice input `index`.
    Shrinking(Box<Shrinking>),
    /// Finished.
    Done(Report),
}

/// A failing input being shrunk: waiting for the run on a candidate that `lesson` holds.
struct Shrinking {
    index: usize,
    lesson: Box<dyn Lesson>,
    /// The smallest failing input's size so far, and its verdict.
    best: (usize, usize, usize),
    verdict: Verdict,
    /// Candidates tried so far, in all.
    tries: usize,
    /// The candidates from the smallest failing input, and which is being tried.
    candidates: Vec<(String, String)>,
    at: usize,
    /// The candidate's size, and the assignments that put the lesson back without it.
    size: (usize, usize, usize),
    before: Vec<(String, String)>,
}

impl Checking {
    /// A check of `n` practice inputs from `seed`, starting from `base` (see [`check_random`]).
    pub fn new(base: &dyn Lesson, n: usize, seed: u32) -> Self {
        let mut check = Self {
            start: assignments(base),
            id: base.id(),
            n,
            seed,
            agreed: 0,
            phase: Phase::Done(Report {
                tried: 0,
                agreed: 0,
                failure: None,
            }),
        };
        check.try_input(0);
        check
    }

    /// The inputs and the screen of the run the check needs next, until it is done.
    pub fn need(&self) -> Option<Job> {
        let lesson = match &self.phase {
            Phase::Trying { lesson, .. } => lesson.as_ref(),
            Phase::Shrinking(s) => s.lesson.as_ref(),
            Phase::Done(_) => return None,
        };
        let screen = lesson.screen();
        Some((inputs(lesson), (screen.width, screen.height)))
    }

    /// How far it is: practice inputs tried (the one being run included) and agreed, and, while
    /// shrinking, the smaller inputs tried.
    pub fn progress(&self) -> (usize, usize, Option<usize>) {
        match &self.phase {
            Phase::Trying { i, .. } => (i + 1, self.agreed, None),
            Phase::Shrinking(s) => (s.index + 1, self.agreed, Some(s.tries)),
            Phase::Done(r) => (r.tried, r.agreed, r.failure.as_ref().map(|f| f.tries)),
        }
    }

    /// The report, once the check is done.
    pub fn report(&self) -> Option<&Report> {
        match &self.phase {
            Phase::Done(r) => Some(r),
            _ => None,
        }
    }

    /// The student's run on the inputs [`Self::need`] gave.
    pub fn give(&mut self, run: &Run) {
        let phase = std::mem::replace(
            &mut self.phase,
            Phase::Done(Report {
                tried: 0,
                agreed: 0,
                failure: None,
            }),
        );
        match phase {
            Phase::Done(r) => self.phase = Phase::Done(r),
            Phase::Trying { i, lesson } => {
                let verdict = judge(lesson.as_ref(), &lesson.trace(), run);
                if verdict.agrees() {
                    self.agreed += 1;
                    self.try_input(i + 1);
                } else {
                    let candidates = candidates(lesson.as_ref());
                    let best = size(lesson.as_ref());
                    self.shrink(Box::new(Shrinking {
                        index: i,
                        lesson,
                        best,
                        verdict,
                        tries: 0,
                        candidates,
                        at: 0,
                        size: best,
                        before: Vec::new(),
                    }));
                }
            }
            Phase::Shrinking(mut s) => {
                let verdict = judge(s.lesson.as_ref(), &s.lesson.trace(), run);
                if verdict.agrees() {
                    // Back to where it was, and on to the next candidate.
                    for (n, v) in &s.before {
                        let _ = s.lesson.set_param(n, v);
                    }
                    s.at += 1;
                } else {
                    // Smaller and still failing: shrink from here.
                    (s.best, s.verdict) = (s.size, verdict);
                    s.candidates = candidates(s.lesson.as_ref());
                    s.at = 0;
                }
                self.shrink(s);
            }
        }
    }

    /// Waits for the run on practice input `i`, or finishes when there are no more.
    fn try_input(&mut self, i: usize) {
        let lesson = (i < self.n).then(|| lessons::by_id(self.id)).flatten();
        self.phase = match lesson {
            Some(mut lesson) => {
                for (name, value) in &self.start {
                    let _ = lesson.set_param(name, value);
                }
                lesson.scatter(self.seed.wrapping_add(i as u32));
                Phase::Trying { i, lesson }
            }
            None => Phase::Done(Report {
                tried: i.min(self.n),
                agreed: self.agreed,
                failure: None,
            }),
        };
    }

    /// Takes the next candidate that is smaller than the failure so far and waits for its run;
    /// with none left (or the tries used up), finishes with the smallest failure found.
    fn shrink(&mut self, mut s: Box<Shrinking>) {
        while s.tries < SHRINK_TRIES && s.at < s.candidates.len() {
            let (name, value) = &s.candidates[s.at];
            let before = assignments(s.lesson.as_ref());
            if s.lesson.set_param(name, value).is_err() {
                s.at += 1;
                continue;
            }
            s.tries += 1;
            let smaller = size(s.lesson.as_ref());
            if smaller < s.best {
                (s.size, s.before) = (smaller, before);
                self.phase = Phase::Shrinking(s);
                return;
            }
            for (n, v) in &before {
                let _ = s.lesson.set_param(n, v);
            }
            s.at += 1;
        }
        self.phase = Phase::Done(Report {
            tried: s.index + 1,
            agreed: self.agreed,
            failure: Some(Failure {
                inputs: assignments(s.lesson.as_ref()),
                verdict: s.verdict,
                index: s.index,
                tries: s.tries,
            }),
        });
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
