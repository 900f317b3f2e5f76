//! The trace model: one implementation of each algorithm, three uses.
//!
//! An algorithm is straight-line Rust that reads like its listing and is generic over a
//! [`Recorder`]. At each listing line it calls [`Recorder::step`] with a closure that builds the
//! step's snapshot of variables, and it writes every pixel through [`Recorder::plot`].
//!
//! - `()` records nothing: the closures are never called, so the fast path is the plain loop.
//! - `Vec<Fragment>` keeps the pixels only (the "untraced" run the tests compare against).
//! - [`Trace`] keeps both, bounded by a step cap; the UI scrubs it and the command line prints it.
//!
//! A recorder that neither records steps nor fills up ([`Recorder::records_steps`]) may also be
//! handed a whole span of a fill at once ([`Recorder::plot_span`]), with the fragments the
//! listing's walk of the span would give it, in the same order.
//!
//! The view of step `k` is `steps[k]` plus `pixels[..steps[k].pixels()]`. A trace keeps the line
//! and pixel count of every step, but the variables only of the steps in its window
//! ([`Trace::window`]; all of them by default). The app records with a window around the step
//! it shows, which makes recording cheap (most steps cost a line number and a count, not a
//! snapshot); it records again, with the window moved, only when the timeline leaves the
//! window. The same input gives the same steps and pixels whatever the window.
//!
//! The trace model is the ground floor: it and its parts below import nothing from the rest of
//! the crate.
//!
//! - [`value`]: what a step records of a variable ([`Value`], [`Var`]) and its JSON;
//! - [`format`]: values as text ([`fmt_num`], [`fmt_value`], ties);
//! - [`fragment`](mod@fragment): a written pixel ([`Fragment`]) and the [`LinePoint`] it is
//!   made from;
//! - [`pvec`]: the booklet's "one big vector" ([`PVec`]) that the algorithms step.

use serde_json::{json, Map, Value as Json};

pub mod clamp;
pub mod decision;
pub mod format;
pub mod fragment;
pub mod pvec;
pub mod value;

pub use clamp::Clamp;
pub use decision::{decision_sentence, Decision, Rule};
pub use format::{
    fmt_int, fmt_num, fmt_pixel, fmt_value, near_tie, tie_or_decision_sentence, tie_sentence,
    tie_var, NOISE, TIE,
};
pub use fragment::{fragment, line_point, Fragment, LinePoint, LINE_LABELS};
pub use pvec::PVec;
pub use value::{num_json, Components, PushSome, Value, Var, MAX_COMPONENTS, RGB, XYZ};

/// The default bound on the number of steps a [`Trace`] records.
pub const DEFAULT_STEP_CAP: usize = 100_000;

/// How many steps before the shown one [`Trace::around`] keeps the variables of.
pub const WINDOW_BEFORE: usize = 32;
/// How many steps from the shown one on [`Trace::around`] keeps the variables of.
pub const WINDOW_AFTER: usize = 32;

/// The default bound on the memory a [`Trace`]'s steps and pixels take, by [`Trace::bytes`]:
/// 96 MiB. With the vectors' spare capacity a trace stays under twice this (`tests/memory.rs`
/// measures the largest inputs of every lesson with a counting allocator).
pub const DEFAULT_BYTE_CAP: usize = 96 << 20;

/// The heap bytes one value holds beyond its own size.
fn heap_bytes(v: &Value) -> usize {
    match v {
        Value::Pixels(p) => p.len() * 16,
        Value::Numbers(n) => n.len() * 8,
        Value::Table { rows, .. } => rows
            .iter()
            .map(|r| std::mem::size_of::<Vec<f64>>() + r.len() * 8)
            .sum(),
        _ => 0,
    }
}

/// What one step takes: the step, its variables and what they hold.
fn step_bytes(vars: &Snapshot) -> usize {
    std::mem::size_of::<Step>()
        + vars.heap_bytes()
        + vars.iter().map(|(_, v)| heap_bytes(v)).sum::<usize>()
}

/// The variables of one step, in listing order; empty for a step outside a trace's window.
///
/// One pointer wide (the list is boxed, and absent when empty), so that a [`Step`] is 16
/// bytes: most steps of a windowed trace keep no variables, and recording them costs little
/// more than their line and pixel count.
///
/// The box costs a kept step one more allocation (a `Box<[Var]>` would not, but it is two
/// words, which makes every step 24 bytes): kept steps are few in the app's traces, bare ones
/// many.
#[derive(Clone, Debug, Default, PartialEq)]
#[allow(clippy::box_collection)] // one word, not three: see above
pub struct Snapshot(Option<Box<Vec<Var>>>);

impl Snapshot {
    /// The list's room, in variables (what it holds on the heap, with [`Snapshot::heap_bytes`]).
    pub fn capacity(&self) -> usize {
        self.0.as_ref().map_or(0, |v| v.capacity())
    }

    /// The bytes the list itself takes on the heap: its box and its room (not what the values
    /// hold beyond their own size).
    pub fn heap_bytes(&self) -> usize {
        self.0.as_ref().map_or(0, |v| {
            std::mem::size_of::<Vec<Var>>() + v.capacity() * std::mem::size_of::<Var>()
        })
    }
}

impl From<Vec<Var>> for Snapshot {
    fn from(vars: Vec<Var>) -> Self {
        Self((!vars.is_empty()).then(|| Box::new(vars)))
    }
}

impl std::ops::Deref for Snapshot {
    type Target = [Var];

    fn deref(&self) -> &[Var] {
        self.0.as_deref().map_or(&[], |v| v.as_slice())
    }
}

impl<'a> IntoIterator for &'a Snapshot {
    type Item = &'a Var;
    type IntoIter = std::slice::Iter<'a, Var>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// One step of a trace: a listing line reached, the variables then, and the pixels so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    /// The listing line reached (1-based, as numbered in the lesson's listing).
    pub line: u32,
    /// How many fragments had been written when this step was recorded (after its own). A
    /// trace's byte cap keeps this far below `u32::MAX`.
    pixels: u32,
    /// Every variable that has a value at this point, in listing order.
    pub vars: Snapshot,
}

impl Step {
    /// Step at listing `line` with its variables, after `pixels` fragments were written (at
    /// most `u32::MAX`: more are counted as that many).
    pub fn new(line: u32, pixels: usize, vars: Vec<Var>) -> Self {
        Self {
            line,
            pixels: u32::try_from(pixels).unwrap_or(u32::MAX),
            vars: vars.into(),
        }
    }

    /// The value of variable `name`, if it has one at this step.
    pub fn var(&self, name: &str) -> Option<&Value> {
        self.vars.iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    /// How many fragments had been written when this step was recorded (after its own): the
    /// view of the step is the trace's `pixels[..step.pixels()]`.
    pub fn pixels(&self) -> usize {
        self.pixels as usize
    }
}

/// The names of the variables `step` changed since `before` (the step before it, if any):
/// those it has that `before` did not have, or had with another value. Two values are the
/// same when they are equal or read the same in JSON (a NaN stays a NaN).
pub fn changed(before: Option<&Step>, step: &Step) -> Vec<&'static str> {
    step.vars
        .iter()
        .filter(|(name, v)| {
            !before
                .and_then(|b| b.var(name))
                .is_some_and(|was| was == v || was.to_json() == v.to_json())
        })
        .map(|(name, _)| *name)
        .collect()
}

/// Where an algorithm reports its steps and writes its pixels.
pub trait Recorder {
    /// Records that the algorithm reached listing `line`; `vars` builds the snapshot and is only
    /// called by recorders that keep steps.
    fn step(&mut self, line: u32, vars: impl FnOnce() -> Vec<Var>);

    /// Writes one pixel. It counts to the latest step, so the step that writes it is recorded
    /// first (a pixel plotted before its step would show, and be said, one step early).
    fn plot(&mut self, fragment: Fragment);

    /// Says that the steps from the next one on are at call `level` (0 at first): how much
    /// deeper than its listing line's indentation a step is nested, for stepping *over* and
    /// *out* (a child ray's steps sit inside the line that cast it). Algorithms whose nesting
    /// the listing's indentation shows in full never call it.
    fn level(&mut self, level: u8) {
        let _ = level;
    }

    /// True once the recorder has refused a step (its cap is reached); algorithms stop their
    /// loops then, so a capped run ends soon after the cap.
    fn is_full(&self) -> bool {
        false
    }

    /// Whether the recorder wants pixel `(x, y)` at all. A picture made a part at a time
    /// (see `lessons::refine`) wants only its part's pixels, and an algorithm whose pixels
    /// do not depend on one another skips the others without computing them. True by default;
    /// algorithms that never ask compute every pixel, which is always right.
    fn wants(&self, x: i64, y: i64) -> bool {
        let _ = (x, y);
        true
    }

    /// False when no pixel of row `y` is [wanted](Self::wants), so that an algorithm may skip
    /// the row whole. True by default.
    fn wants_row(&self, y: i64) -> bool {
        let _ = y;
        true
    }

    /// False for recorders that never call `step`'s closure: algorithms then skip building
    /// their variables at all (see [`Vars`]). Once false it stays false for the rest of the
    /// run, so an algorithm may stop keeping its variables up to date then.
    fn keeps_steps(&self) -> bool {
        true
    }

    /// False for recorders whose `step` does nothing at all (not even count the step, as a
    /// [`Trace`] does outside its window) and that are never full. An algorithm may then
    /// leave out a loop's steps and hand a whole span of pixels to [`Recorder::plot_span`].
    fn records_steps(&self) -> bool {
        true
    }

    /// Writes the pixels `x0..x1` of row `y`: the first with `q0`'s colour, each next one with
    /// the colour of the one before plus `dp`'s, exactly as a DDA's `q ⇐ q + dp` walks the
    /// span (`q0` and `dp` are the DDA's, position and colour). The default walks the span
    /// pixel by pixel through [`Recorder::plot`] (see [`walk_span`]); a recorder may write
    /// the row at once instead, provided the fragments come out the same. Algorithms call it
    /// only for recorders that do not [record steps](Recorder::records_steps).
    fn plot_span(&mut self, y: i64, x0: i64, x1: i64, q0: &LinePoint, dp: &LinePoint) {
        walk_span(self, y, x0, x1, q0, dp);
    }
}

/// The span `x0..x1` of row `y` pixel by pixel, as the DDA walks it: the default
/// [`Recorder::plot_span`], for recorders that write a row at once only sometimes (a
/// constant colour) to fall back on.
#[inline]
pub fn walk_span<R: Recorder + ?Sized>(
    rec: &mut R,
    y: i64,
    x0: i64,
    x1: i64,
    q0: &LinePoint,
    dp: &LinePoint,
) {
    let mut q = *q0;
    for x in x0..x1 {
        rec.plot(fragment(x, y, &q));
        q = q + *dp;
    }
}

/// How many variables a [`Vars`] list has room for before it grows: enough for the longest
/// intersection test's.
const VARS_ROOM: usize = 16;

/// A growing list of a step's variables that is built only for a recorder that keeps steps,
/// so that the untraced fast path (an intersection test inside a ray tracer) allocates
/// nothing.
#[derive(Clone, Debug, Default)]
pub struct Vars {
    keep: bool,
    list: Vec<Var>,
}

impl Vars {
    /// An empty list for `rec`.
    pub fn new<R: Recorder + ?Sized>(rec: &R) -> Self {
        let keep = rec.keeps_steps();
        Self {
            keep,
            // Room for the variables of a whole intersection test, so that a kept list grows
            // without moving; nothing at all for the fast path.
            list: if keep {
                Vec::with_capacity(VARS_ROOM)
            } else {
                Vec::new()
            },
        }
    }

    /// Appends `name`, computing its value only if the list is kept.
    #[inline]
    pub fn add(&mut self, name: &'static str, value: impl FnOnce() -> Value) {
        if self.keep {
            self.list.push((name, value()));
        }
    }

    /// Whether the list is kept.
    pub fn kept(&self) -> bool {
        self.keep
    }

    /// A copy of the list, for one step.
    pub fn get(&self) -> Vec<Var> {
        self.list.clone()
    }
}

/// The [`Recorder`] methods of a recorder that keeps no steps: each step is skipped before
/// its variables are built.
macro_rules! no_steps {
    () => {
        #[inline(always)]
        fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}

        #[inline(always)]
        fn keeps_steps(&self) -> bool {
            false
        }

        #[inline(always)]
        fn records_steps(&self) -> bool {
            false
        }
    };
}

/// The fast path: records nothing.
impl Recorder for () {
    no_steps!();

    #[inline(always)]
    fn plot(&mut self, _fragment: Fragment) {}

    #[inline(always)]
    fn plot_span(&mut self, _y: i64, _x0: i64, _x1: i64, _q0: &LinePoint, _dp: &LinePoint) {}
}

/// Keeps the pixels, in the order they are written, and no steps.
impl Recorder for Vec<Fragment> {
    no_steps!();

    #[inline(always)]
    fn plot(&mut self, fragment: Fragment) {
        self.push(fragment);
    }
}

/// A finished (or capped) recording of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    /// The steps in order.
    pub steps: Vec<Step>,
    /// Every fragment written, in the order written (append-only).
    pub pixels: Vec<Fragment>,
    /// The most steps this trace keeps.
    pub step_cap: usize,
    /// True when the algorithm was stopped because the step cap (or the byte cap) was reached.
    pub capped: bool,
    /// The bytes the steps and pixels take so far (see [`DEFAULT_BYTE_CAP`]).
    pub bytes: usize,
    /// The most bytes this trace takes.
    pub byte_cap: usize,
    /// The steps whose variables are kept (`0..usize::MAX`: all of them); the others keep their
    /// line and pixel count only.
    pub keep: std::ops::Range<usize>,
    /// The run is stopped before this step (see [`Trace::part`]); `usize::MAX` otherwise.
    pub stop: usize,
    /// How many steps before `steps[0]` a part left out (zero for any other trace).
    pub skipped: usize,
    /// Where the steps' call level changes, as (first step, level), in order: a step's
    /// nesting beyond its listing line's indentation (a ray's place in its ray tree; see
    /// [`Recorder::level`]). Empty when every step is at level 0.
    pub levels: Vec<(u32, u8)>,
}

/// How many steps a new [`Trace`] has room for before it grows.
const STEPS_ROOM: usize = 16;

/// Every step's variables.
const KEEP_ALL: std::ops::Range<usize> = 0..usize::MAX;

impl Default for Trace {
    fn default() -> Self {
        Self::with_cap(DEFAULT_STEP_CAP)
    }
}

impl Trace {
    /// An empty trace that keeps at most `step_cap` steps (at least one).
    pub fn with_cap(step_cap: usize) -> Self {
        Self {
            // Most traces are short (an intersection test is a dozen steps): room for one up
            // front saves growing the list step by step.
            steps: Vec::with_capacity(step_cap.clamp(1, STEPS_ROOM)),
            pixels: Vec::new(),
            step_cap: step_cap.max(1),
            capped: false,
            bytes: 0,
            byte_cap: DEFAULT_BYTE_CAP,
            keep: KEEP_ALL,
            stop: usize::MAX,
            skipped: 0,
            levels: Vec::new(),
        }
    }

    /// An empty trace that keeps the steps in `keep` only, with their variables, and stops the
    /// run at the window's end: what [`Trace::refill`] needs to move a window, without running
    /// to the end or keeping anything else (its steps start at step `skipped`, and it keeps no
    /// pixels).
    pub fn part(keep: std::ops::Range<usize>) -> Self {
        Self {
            stop: keep.end,
            ..Self::window(keep)
        }
    }

    /// Moves this windowed trace's window to `part`'s (a [`Trace::part`] of the same run): the
    /// steps of the old window lose their variables and those of the new one get theirs. The
    /// steps and pixels stay as they are.
    pub fn refill(&mut self, part: Trace) {
        let len = self.steps.len();
        for s in &mut self.steps[self.keep.start.min(len)..self.keep.end.min(len)] {
            s.vars = Snapshot::default();
        }
        for (s, p) in self.steps.iter_mut().skip(part.skipped).zip(part.steps) {
            s.vars = p.vars;
        }
        self.keep = part.keep;
    }

    /// An empty trace that keeps the variables of the steps in `keep` only. Its step and byte
    /// caps count every step as if it had no variables, so any two windows over the same run
    /// give the same steps and pixels.
    pub fn window(keep: std::ops::Range<usize>) -> Self {
        Self {
            keep,
            ..Self::default()
        }
    }

    /// A window for showing step `k`: a few steps before it (the one before is compared with
    /// it) and more after it (playing goes forward).
    pub fn around(k: usize) -> Self {
        Self::window(k.saturating_sub(WINDOW_BEFORE)..k.saturating_add(WINDOW_AFTER))
    }

    /// True for a [`Trace::part`].
    fn is_part(&self) -> bool {
        self.stop != usize::MAX
    }

    /// True when every step's variables are kept.
    pub fn keeps_all(&self) -> bool {
        self.keep == KEEP_ALL
    }

    /// True when step `k`, and the step before it, have their variables here (or `k` is past
    /// the end, where there is nothing to keep).
    pub fn shows(&self, k: usize) -> bool {
        let k = k.min(self.len().saturating_sub(1));
        self.keep.contains(&k) && (k == 0 || self.keep.contains(&(k - 1)))
    }

    /// The number of steps; the timeline runs over `0..len()`.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// True when no step was recorded.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// The fragments visible at step `k`: those written up to and including that step.
    pub fn pixels_at(&self, k: usize) -> &[Fragment] {
        let n = self.steps.get(k).map_or(0, Step::pixels);
        &self.pixels[..n.min(self.pixels.len())]
    }

    /// The call level of step `k` (see [`Recorder::level`]).
    pub fn level_of(&self, k: usize) -> u8 {
        let at = self
            .levels
            .partition_point(|&(first, _)| first as usize <= k);
        at.checked_sub(1).map_or(0, |i| self.levels[i].1)
    }

    /// The names of the variables step `k` changed: those it has that the step before did not
    /// have, or had with another value (every one of the first step's). Empty for a step whose
    /// variables this trace does not keep.
    pub fn changed(&self, k: usize) -> Vec<&'static str> {
        let Some(step) = self.steps.get(k) else {
            return Vec::new();
        };
        changed(k.checked_sub(1).and_then(|j| self.steps.get(j)), step)
    }

    /// The steps and pixels as JSON (`steps[s].pixels` counts the fragments written by step s,
    /// `steps[s].changed` names the variables it changed).
    pub fn to_json(&self) -> (Json, Json) {
        let steps = self
            .steps
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let vars: Map<String, Json> = s
                    .vars
                    .iter()
                    .map(|(n, v)| ((*n).to_owned(), v.to_json()))
                    .collect();
                let changed = self.changed(k);
                json!({ "line": s.line, "vars": vars, "pixels": s.pixels(), "changed": changed })
            })
            .collect();
        let pixels = self
            .pixels
            .iter()
            .map(|f| {
                json!({
                    "x": f.x,
                    "y": f.y,
                    "rgba": f.rgba.iter().map(|c| num_json(*c)).collect::<Vec<_>>(),
                })
            })
            .collect();
        (Json::Array(steps), Json::Array(pixels))
    }
}

impl Trace {
    /// Takes the next step if it may be: `false` when it is refused (the cap is reached, or a
    /// part has not reached its window yet) and when it keeps no variables, in which case it
    /// is appended here; `true` when its variables are to be kept, for the caller to build
    /// them and [push](Trace::push) it. Not generic, so that the one generic `step` each call
    /// site gets stays small, and one call for a step outside the window.
    #[inline(never)]
    fn admit(&mut self, line: u32) -> bool {
        let k = self.skipped + self.steps.len();
        if k >= self.step_cap.min(self.stop) || self.capped {
            self.capped = true;
            return false;
        }
        if self.is_part() && k < self.keep.start {
            self.skipped += 1;
            return false;
        }
        if self.keep.contains(&k) {
            return true;
        }
        self.append(line, Snapshot::default());
        false
    }

    /// Appends a step that [`Trace::admit`] took, with its variables.
    #[inline(never)]
    fn push(&mut self, line: u32, vars: Vec<Var>) {
        self.append(line, Snapshot::from(vars));
    }

    /// Appends a step, unless it would pass the byte cap.
    #[inline(always)]
    fn append(&mut self, line: u32, vars: Snapshot) {
        // A windowed trace counts every step without its variables, so that where it stops
        // does not depend on where its window is; what the window holds is bounded by its
        // length instead.
        let bytes = if self.keeps_all() {
            step_bytes(&vars)
        } else {
            std::mem::size_of::<Step>()
        };
        if self.bytes + bytes > self.byte_cap && !self.steps.is_empty() {
            self.capped = true;
            return;
        }
        self.bytes += bytes;
        // The byte cap bounds the pixels far below `u32::MAX` (a fragment takes 48 bytes).
        let pixels = self.pixels.len() as u32;
        self.steps.push(Step { line, pixels, vars });
    }
}

impl Recorder for Trace {
    fn step(&mut self, line: u32, vars: impl FnOnce() -> Vec<Var>) {
        if self.admit(line) {
            self.push(line, vars());
        }
    }

    fn level(&mut self, level: u8) {
        let next = u32::try_from(self.skipped + self.steps.len()).unwrap_or(u32::MAX);
        let now = self.levels.last().map_or(0, |&(_, l)| l);
        if now == level {
            return;
        }
        // A change before any step of its own replaces the one before it.
        if self.levels.last().is_some_and(|&(first, _)| first == next) {
            self.levels.pop();
        }
        if self.levels.last().map_or(0, |&(_, l)| l) != level {
            self.levels.push((next, level));
        }
    }

    fn plot(&mut self, fragment: Fragment) {
        if self.capped || self.is_part() {
            return;
        }
        self.bytes += std::mem::size_of::<Fragment>();
        self.pixels.push(fragment);
        // The step that wrote this pixel is the latest one: its view includes it.
        if let Some(last) = self.steps.last_mut() {
            last.pixels = self.pixels.len() as u32;
        }
    }

    fn is_full(&self) -> bool {
        self.capped
    }

    /// Until the window is passed: a list of variables built before the window starts can be
    /// read by a step inside it.
    fn keeps_steps(&self) -> bool {
        !self.capped && self.skipped + self.steps.len() < self.keep.end
    }
}

#[cfg(all(test, target_pointer_width = "64"))]
mod tests {
    use super::*;

    /// What a step's variable takes in place, as `step_bytes` counts it: a vector's
    /// components are inline, and the tag sits in [`Len`]'s spare values. A step is its line,
    /// its pixel count and one pointer.
    #[test]
    fn a_value_is_72_bytes_and_a_step_16() {
        assert_eq!(std::mem::size_of::<Value>(), 72);
        assert_eq!(std::mem::size_of::<Var>(), 88);
        assert_eq!(std::mem::size_of::<Snapshot>(), 8);
        assert_eq!(std::mem::size_of::<Step>(), 16);
    }

    #[test]
    fn a_snapshot_reads_as_its_variables_and_an_empty_one_holds_nothing() {
        let s = Snapshot::from(vec![("x", Value::Int(3)), ("P", Value::Int(-5))]);
        assert_eq!(s.len(), 2);
        assert_eq!(s[1], ("P", Value::Int(-5)));
        assert!(s.heap_bytes() >= 24 + 2 * 88);
        let empty = Snapshot::from(Vec::with_capacity(8));
        assert!(empty.is_empty());
        assert_eq!((empty.capacity(), empty.heap_bytes()), (0, 0));
        assert_eq!(empty, Snapshot::default());
        let step = Step::new(4, 7, vec![("x", Value::Int(3))]);
        assert_eq!((step.line, step.pixels()), (4, 7));
        assert_eq!(step.var("x"), Some(&Value::Int(3)));
        assert_eq!(step.var("y"), None);
        assert_eq!(
            Step::new(1, usize::MAX, Vec::new()).pixels(),
            u32::MAX as usize
        );
    }

    #[test]
    fn components_read_as_their_slice() {
        let v = Value::rgb([1.0, 0.5, 0.0]);
        let Value::Vector { values, .. } = &v else {
            panic!("{v:?}");
        };
        assert_eq!(&values[..], &[1.0, 0.5, 0.0]);
        assert_eq!(format!("{values:?}"), "[1.0, 0.5, 0.0]");
        assert_eq!(*values, Components::from([1.0, 0.5, 0.0]));
        assert_ne!(*values, Components::from([1.0, 0.5]));
    }
}
