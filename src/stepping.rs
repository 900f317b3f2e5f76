//! Stepping like a debugger, for every lesson: breakpoints (with conditions on a variable),
//! *step over* and *step out* by the listing's nesting, and *why is this pixel this colour?*
//!
//! All of it reads the trace, as the timeline does: a step's line and pixels are kept for every
//! step, so breakpoints without a condition, over and out cost nothing more; a condition, and
//! the steps that name a pixel, need every step's variables, which [`each_step`] reads in
//! windows (the app keeps only those around the step shown).
//!
//! - [`depth`]: each step's depth, and where over and out go ([`Nesting`]);
//! - [`condition`]: a breakpoint's condition ([`Condition`]).

pub mod condition;
pub mod depth;

pub use condition::Condition;
pub use depth::Nesting;

use crate::lessons::{self, Lesson};
use crate::trace::{Step, Trace, Value};

/// How many steps' variables [`each_step`] holds at once.
const SCAN_WINDOW: usize = 16_384;

/// Calls `f` with every step of `lesson`'s run (on its current inputs) and the step before
/// it, with their variables: at once from `trace` when it keeps them all, else by running the
/// lesson again for one window of steps after another (the same steps, whatever the window).
/// `trace` is the run's trace (for its length).
pub fn each_step(lesson: &dyn Lesson, trace: &Trace, f: impl FnMut(usize, &Step, Option<&Step>)) {
    each_step_in(lesson, trace, SCAN_WINDOW, f);
}

/// [`each_step`] with windows of `window` steps (at least one).
pub fn each_step_in(
    lesson: &dyn Lesson,
    trace: &Trace,
    window: usize,
    mut f: impl FnMut(usize, &Step, Option<&Step>),
) {
    if trace.keeps_all() {
        for (k, s) in trace.steps.iter().enumerate() {
            f(k, s, k.checked_sub(1).map(|j| &trace.steps[j]));
        }
        return;
    }
    let len = trace.len();
    let mut before: Option<Step> = None;
    let mut start = 0;
    while start < len {
        let end = (start + window.max(1)).min(len);
        let part = lesson.record(Trace::part(start..end));
        if part.steps.is_empty() {
            break;
        }
        for (i, s) in part.steps.iter().enumerate() {
            f(part.skipped + i, s, before.as_ref());
            before = Some(s.clone());
        }
        start = part.skipped + part.steps.len();
    }
    // A run that reached no listing line has one step made up for it (see
    // `lessons::at_least_one_step`), which no window records.
    if start == 0 {
        if let Some(s) = trace.steps.first() {
            f(0, s, None);
        }
    }
}

/// A breakpoint: a listing line, and the condition a step there must meet to stop, if any.
#[derive(Clone, Debug, PartialEq)]
pub struct Breakpoint {
    /// The listing line.
    pub line: u32,
    /// Stop only where this holds.
    pub condition: Option<Condition>,
}

/// A lesson's breakpoints, one per line at most, by line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Breakpoints(Vec<Breakpoint>);

impl Breakpoints {
    /// The breakpoints, by line.
    pub fn list(&self) -> &[Breakpoint] {
        &self.0
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The breakpoint on `line`, if any.
    pub fn on(&self, line: u32) -> Option<&Breakpoint> {
        self.0.iter().find(|b| b.line == line)
    }

    /// Sets a breakpoint on `line` (without a condition), or clears the one there.
    pub fn toggle(&mut self, line: u32) {
        if let Some(k) = self.0.iter().position(|b| b.line == line) {
            self.0.remove(k);
        } else {
            self.0.push(Breakpoint {
                line,
                condition: None,
            });
            self.0.sort_by_key(|b| b.line);
        }
    }

    /// Clears every breakpoint.
    pub fn clear(&mut self) {
        self.0.clear();
    }

    /// Gives the breakpoint on `line` the condition `text` (none when it is blank); on error it
    /// is left as it was.
    pub fn set_condition(&mut self, line: u32, text: &str) -> Result<(), String> {
        let condition = if text.trim().is_empty() {
            None
        } else {
            Some(Condition::parse(text)?)
        };
        match self.0.iter_mut().find(|b| b.line == line) {
            Some(b) => {
                b.condition = condition;
                Ok(())
            }
            None => Err(format!("line {line} has no breakpoint")),
        }
    }

    /// The link's form: lines separated by commas, each condition after its line in brackets
    /// (`14,16[P > 0]`).
    pub fn to_link(&self) -> String {
        self.0
            .iter()
            .map(|b| match &b.condition {
                Some(c) => format!("{}[{}]", b.line, c.text),
                None => b.line.to_string(),
            })
            .collect::<Vec<_>>()
            .join(",")
    }

    /// Reads a link's `bp=` value for a listing with the line numbers `lines`; what cannot be
    /// used (a line the listing does not have, a condition that does not read) is left out and
    /// named.
    pub fn from_link(text: &str, lines: &[u32]) -> (Self, Vec<String>) {
        let mut out = Self::default();
        let mut problems = Vec::new();
        // Split at the commas outside brackets (a condition may hold `(5, 3)`).
        let mut entries = Vec::new();
        let (mut depth, mut from) = (0i32, 0);
        for (i, c) in text.char_indices() {
            match c {
                '[' | '(' => depth += 1,
                ']' | ')' => depth -= 1,
                ',' if depth == 0 => {
                    entries.push(&text[from..i]);
                    from = i + 1;
                }
                _ => {}
            }
        }
        entries.push(&text[from..]);
        for entry in entries.into_iter().map(str::trim).filter(|e| !e.is_empty()) {
            let (line, condition) = match entry.split_once('[') {
                Some((l, rest)) => (l.trim(), Some(rest.strip_suffix(']').unwrap_or(rest))),
                None => (entry, None),
            };
            let Some(line) = line.parse::<u32>().ok().filter(|l| lines.contains(l)) else {
                problems.push(format!("breakpoint '{entry}' (no such line)"));
                continue;
            };
            if out.on(line).is_some() {
                continue;
            }
            out.toggle(line);
            if let Some(c) = condition {
                if let Err(e) = out.set_condition(line, c) {
                    problems.push(format!("breakpoint on line {line}: {e}"));
                }
            }
        }
        (out, problems)
    }

    /// Whether any breakpoint has a condition (which needs every step's variables).
    pub fn conditional(&self) -> bool {
        self.0.iter().any(|b| b.condition.is_some())
    }

    /// Whether step `step` stops here.
    fn stops(&self, step: &Step) -> bool {
        self.on(step.line)
            .is_some_and(|b| b.condition.as_ref().is_none_or(|c| c.holds(step)))
    }

    /// The steps of `lesson`'s run (`trace`, on its current inputs) that stop at a breakpoint,
    /// in order.
    pub fn hits(&self, lesson: &dyn Lesson, trace: &Trace) -> Vec<usize> {
        self.run_through(lesson, trace).0
    }

    /// For each breakpoint with a condition, whether some step at its line has the variable it
    /// names: the conditions that name a variable its line never has, with the names it has.
    pub fn unknown_names(&self, lesson: &dyn Lesson, trace: &Trace) -> Vec<(u32, String)> {
        self.run_through(lesson, trace).1
    }

    /// [`Self::hits`] and [`Self::unknown_names`] from one reading of the run's steps (a
    /// condition needs every step's variables, which costs runs of the lesson).
    pub fn run_through(
        &self,
        lesson: &dyn Lesson,
        trace: &Trace,
    ) -> (Vec<usize>, Vec<(u32, String)>) {
        if !self.conditional() {
            let hits = (0..trace.len())
                .filter(|&k| self.on(trace.steps[k].line).is_some())
                .collect();
            return (hits, Vec::new());
        }
        let conditional: Vec<&Breakpoint> =
            self.0.iter().filter(|b| b.condition.is_some()).collect();
        let mut hits = Vec::new();
        let mut seen = vec![false; conditional.len()];
        let mut names: Vec<Vec<&'static str>> = vec![Vec::new(); conditional.len()];
        each_step(lesson, trace, |k, s, _| {
            let bare = self.on(s.line).is_some_and(|b| b.condition.is_none());
            if bare || self.stops(s) {
                hits.push(k);
            }
            for (i, b) in conditional.iter().enumerate() {
                if b.line == s.line {
                    let c = b.condition.as_ref().expect("filtered");
                    seen[i] |= c.reads(s);
                    for (n, _) in s.vars.iter() {
                        if !names[i].contains(n) {
                            names[i].push(n);
                        }
                    }
                }
            }
        });
        let unknown = conditional
            .iter()
            .zip(seen)
            .zip(names)
            .filter(|((_, seen), _)| !seen)
            .map(|((b, _), names)| {
                let c = b.condition.as_ref().expect("filtered");
                let has = if names.is_empty() {
                    "no step reaches that line".to_owned()
                } else {
                    format!("its variables are {}", names.join(", "))
                };
                (
                    b.line,
                    format!("no step at line {} has '{}': {has}", b.line, c.name),
                )
            })
            .collect();
        (hits, unknown)
    }
}

/// The next breakpoint hit after `k` in `hits` (sorted), or the one before it.
pub fn next_hit(hits: &[usize], k: usize, forward: bool) -> Option<usize> {
    if forward {
        hits.iter().copied().find(|&h| h > k)
    } else {
        hits.iter().rev().copied().find(|&h| h < k)
    }
}

/// How a step had to do with a pixel.
#[derive(Clone, Debug, PartialEq)]
pub enum Role {
    /// It wrote the pixel (a fragment at it).
    Wrote,
    /// Its variables name the pixel (it was tested, rejected by the depth test, discarded, or
    /// a ray through it was traced), under these names.
    Named(Vec<&'static str>),
}

/// A step that had to do with a pixel: *why is this pixel this colour?*
#[derive(Clone, Debug, PartialEq)]
pub struct Cause {
    /// The step (0-based).
    pub step: usize,
    /// Its listing line.
    pub line: u32,
    /// What it did with the pixel.
    pub role: Role,
    /// The step's sentence (as under the canvas).
    pub sentence: String,
}

impl Cause {
    /// The sentence without its head's step and line numbers ("Step 9 of 20, line 16: "),
    /// which a list of causes shows apart.
    pub fn text(&self) -> &str {
        let head = format!("Step {} of ", self.step + 1);
        self.sentence
            .strip_prefix(&head)
            .and_then(|rest| rest.split_once(&format!(", line {}", self.line)))
            .map_or(&self.sentence, |(_, rest)| {
                rest.trim_start_matches([':', '.']).trim_start()
            })
    }

    /// What the step did with the pixel, in a few words.
    pub fn role_text(&self) -> String {
        match &self.role {
            Role::Wrote => "writes it".to_owned(),
            Role::Named(names) => format!("names it ({})", names.join(", ")),
        }
    }
}

/// Whether `v` names pixel `(x, y)`.
/// Whether variable `name` = `v` names pixel `(x, y)`. A texel's indices are not a pixel's,
/// though they are shown alike: a variable whose name says "texel" names none.
fn names_pixel(name: &str, v: &Value, x: i64, y: i64) -> bool {
    if name.contains("texel") {
        return false;
    }
    match v {
        Value::Pixel(a, b) => (*a, *b) == (x, y),
        Value::Pixels(list) => list.contains(&(x, y)),
        // A decision made exactly where floating point would have written it, or left it out.
        Value::Decided(d) => [d.exact_pixel, d.float_pixel].contains(&Some((x, y))),
        _ => false,
    }
}

/// Every step of `lesson`'s run (`trace`, on its current inputs) that wrote pixel `(x, y)` or
/// whose variables name it, in order, each with its sentence. (A lesson drops a pixel
/// variable once its steps are about another pixel: tests/stepping.rs checks that none is
/// left stale.)
pub fn why(lesson: &dyn Lesson, trace: &Trace, x: i64, y: i64) -> Vec<Cause> {
    let text_of = lessons::listing_text(lesson);
    let written = |k: usize| lessons::written_by(trace, k);
    let mut out = Vec::new();
    each_step(lesson, trace, |k, s, before| {
        let wrote = written(k).iter().any(|f| (f.x, f.y) == (x, y));
        let names: Vec<&'static str> = s
            .vars
            .iter()
            .filter(|(n, v)| names_pixel(n, v, x, y))
            .map(|(n, _)| *n)
            .collect();
        if !wrote && names.is_empty() {
            return;
        }
        let says = lessons::says_of(lesson, s.line);
        let sentence =
            lessons::describe_step(&text_of, says, k, trace.len(), s, before, written(k));
        out.push(Cause {
            step: k,
            line: s.line,
            role: if wrote {
                Role::Wrote
            } else {
                Role::Named(names)
            },
            sentence,
        });
    });
    out
}
