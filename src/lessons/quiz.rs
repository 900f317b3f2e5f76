//! Predict the next step: the questions a lesson asks before its decisions, and how an answer
//! is checked against the trace.
//!
//! Every lesson that writes pixels asks for the next pixel ([`pixel_question`]); lessons add
//! their own decisions: the sign of the midpoint decision variable, the next active edge
//! table, where a ray first meets the object, what a ray of the ray tracer hits. The answer is
//! always taken from the trace the real algorithm recorded, never worked out a second way.

use crate::trace::{fmt_value, Step, Trace, Value};

/// A question asked before step `k`, about what step `k` will do.
#[derive(Clone, Debug, PartialEq)]
pub enum Question {
    /// Which pixel step `k` writes: the student clicks it.
    Pixel,
    /// One of a few answers, as buttons.
    Choice {
        /// What is asked.
        prompt: String,
        /// The answers offered.
        options: Vec<String>,
        /// The index of the right one.
        answer: usize,
        /// Why it is right, shown after any answer.
        why: String,
    },
    /// A point on the canvas: where the ray first meets the object, or `None` when it misses
    /// (a button says so).
    Point {
        /// What is asked.
        prompt: String,
        /// The right point, device coordinates.
        at: Option<[f64; 2]>,
        /// How far off a click may be and still count, in device units.
        within: f64,
    },
}

impl Question {
    /// A one-word name of the kind (for tests and the score's tally).
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Pixel => "pixel",
            Self::Choice { .. } => "choice",
            Self::Point { .. } => "point",
        }
    }

    /// Whether a click at `at` (device coordinates; `None` for "it misses") answers a
    /// [`Question::Point`] rightly, and what to say.
    pub fn check_point(&self, click: Option<[f64; 2]>) -> Option<(bool, String)> {
        let Self::Point { at, within, .. } = self else {
            return None;
        };
        Some(match (*at, click) {
            (None, None) => (true, "Right: the ray misses.".to_owned()),
            (None, Some(_)) => (
                false,
                "The ray misses: there is no hit to click.".to_owned(),
            ),
            (Some(p), None) => (false, format!("It hits, at ({:.2}, {:.2}).", p[0], p[1])),
            (Some(p), Some(c)) => {
                let d = (p[0] - c[0]).hypot(p[1] - c[1]);
                if d.is_finite() && d <= *within {
                    (
                        true,
                        format!("Right: the hit is at ({:.2}, {:.2}).", p[0], p[1]),
                    )
                } else {
                    (
                        false,
                        format!(
                            "Not there: the hit is at ({:.2}, {:.2}), {d:.2} away.",
                            p[0], p[1]
                        ),
                    )
                }
            }
        })
    }

    /// Whether choosing option `i` answers a [`Question::Choice`] rightly, and what to say.
    pub fn check_choice(&self, i: usize) -> Option<(bool, String)> {
        let Self::Choice {
            options,
            answer,
            why,
            ..
        } = self
        else {
            return None;
        };
        let right = options.get(*answer).map_or("", String::as_str);
        Some(if i == *answer {
            (true, format!("Right: {right}. {why}"))
        } else {
            (false, format!("Not so: {right}. {why}"))
        })
    }
}

/// The number of fragments written before step `k`.
fn written_before(trace: &Trace, k: usize) -> usize {
    k.checked_sub(1)
        .and_then(|j| trace.steps.get(j))
        .map_or(0, |s| s.pixels())
}

/// [`Question::Pixel`] when step `k` (not the first) writes a pixel: the default question.
pub fn pixel_question(trace: &Trace, k: usize) -> Option<Question> {
    let step = trace.steps.get(k)?;
    (k > 0 && step.pixels() > written_before(trace, k)).then_some(Question::Pixel)
}

/// Before a step at `line` that tests the boolean `var` (`P > 0`): which way it goes. `yes` and
/// `no` say what each answer means; `why` is built from the previous step's variables.
pub fn sign_question(
    trace: &Trace,
    k: usize,
    line: u32,
    var: &str,
    [yes, no]: [&str; 2],
    shown: &[&str],
) -> Option<Question> {
    let step = trace.steps.get(k).filter(|s| s.line == line)?;
    let Some(Value::Bool(outcome)) = step.var(var) else {
        return None;
    };
    let before = trace.steps.get(k.checked_sub(1)?)?;
    let values: Vec<String> = shown
        .iter()
        .filter_map(|name| {
            before
                .var(name)
                .map(|v| format!("{name} = {}", fmt_value(v)))
        })
        .collect();
    Some(Question::Choice {
        prompt: format!("Step {} tests {var}: which way does it go?", k + 1),
        options: vec![format!("{var}: {yes}"), format!("not {var}: {no}")],
        answer: usize::from(!*outcome),
        why: if values.is_empty() {
            String::new()
        } else {
            format!("With {}.", values.join(", "))
        },
    })
}

/// The edges of an edge table, by the vertices they join (`v0–v1`), in table order.
fn edges(step: &Step, var: &str) -> Option<Vec<(i64, i64)>> {
    match step.var(var)? {
        Value::Table { columns, rows } => {
            let from = columns.iter().position(|c| *c == "from")?;
            let to = columns.iter().position(|c| *c == "to")?;
            Some(
                rows.iter()
                    .map(|r| (r[from] as i64, r[to] as i64))
                    .collect(),
            )
        }
        _ => None,
    }
}

fn edge_list(edges: &[(i64, i64)]) -> String {
    if edges.is_empty() {
        return "no edges".to_owned();
    }
    edges
        .iter()
        .map(|(a, b)| format!("v{a}–v{b}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Before a step that changes which edges are in the table `var` (an edge enters or leaves):
/// which edges it holds after. The wrong answers are the mistakes the rule is there to avoid:
/// keeping the table as it was, keeping an edge past its top, missing one that starts here.
pub fn table_question(trace: &Trace, k: usize, var: &str, at: &str) -> Option<Question> {
    let step = trace.steps.get(k)?;
    let before = trace.steps.get(k.checked_sub(1)?)?;
    let (new, old) = (edges(step, var)?, edges(before, var)?);
    let sorted = |mut e: Vec<(i64, i64)>| {
        e.sort_unstable();
        e.dedup();
        e
    };
    let (new_set, old_set) = (sorted(new.clone()), sorted(old.clone()));
    if new_set == old_set {
        return None;
    }
    let union = sorted(old_set.iter().chain(&new_set).copied().collect());
    let both: Vec<(i64, i64)> = old_set
        .iter()
        .filter(|e| new_set.contains(e))
        .copied()
        .collect();
    let mut options: Vec<Vec<(i64, i64)>> = vec![new_set.clone()];
    for wrong in [old_set, union, both] {
        if !options.contains(&wrong) {
            options.push(wrong);
        }
    }
    // A fixed shuffle by step, so the right answer is not always first.
    let turn = k % options.len();
    options.rotate_left(turn);
    let answer = options.iter().position(|o| *o == new_set).unwrap_or(0);
    let where_ = step
        .var(at)
        .map(|v| format!(" at {at} = {}", fmt_value(v)))
        .unwrap_or_default();
    Some(Question::Choice {
        prompt: format!(
            "Step {}: which edges does the {var} hold next{where_}?",
            k + 1
        ),
        options: options.iter().map(|o| edge_list(o)).collect(),
        answer,
        why: "An edge is active from its lower end (in) to its upper end (out): Y ≥ ylo and \
              Y < yhi."
            .to_owned(),
    })
}

/// Before the step where the ray's `hit` first appears (or, if it never does, before the last
/// step): click where the ray first meets the object, or say it misses.
pub fn hit_question(trace: &Trace, k: usize, what: &str) -> Option<Question> {
    let hit_xy = |s: &Step| match s.var("hit") {
        Some(Value::Vector { values, .. }) if values.len() >= 2 => Some([values[0], values[1]]),
        _ => None,
    };
    let first = trace.steps.iter().position(|s| hit_xy(s).is_some());
    let (ask_at, at) = match first {
        Some(j) => (j, hit_xy(&trace.steps[j])),
        None => (trace.len().checked_sub(1)?, None),
    };
    (k == ask_at && k > 0).then(|| Question::Point {
        prompt: format!("Click where the ray first meets the {what}, or say that it misses."),
        at,
        within: 0.5,
    })
}

/// Before each step that starts a new ray (its `ray #` changes): what does this ray meet
/// first? The options are `names`; the trace's `hit` says which is right.
pub fn first_hit_question(trace: &Trace, k: usize, names: &[&str]) -> Option<Question> {
    let step = trace.steps.get(k)?;
    let before = trace.steps.get(k.checked_sub(1)?)?;
    let ray = step.var("ray #")?;
    if before.var("ray #") == Some(ray) {
        return None;
    }
    let Some(Value::Text(hit)) = step.var("hit") else {
        return None;
    };
    let kind = match step.var("kind") {
        Some(Value::Text(kind)) => *kind,
        _ => "next",
    };
    let mut options: Vec<String> = names.iter().map(|n| (*n).to_owned()).collect();
    let answer = match options.iter().position(|o| o == hit) {
        Some(i) => i,
        None => {
            options.push((*hit).to_owned());
            options.len() - 1
        }
    };
    Some(Question::Choice {
        prompt: format!(
            "Step {}: ray {} ({kind}) — what does it meet first?",
            k + 1,
            fmt_value(ray)
        ),
        options,
        answer,
        why: "The nearest hit with t > ε wins; a shadow ray only asks whether anything lies \
              before the light."
            .to_owned(),
    })
}
