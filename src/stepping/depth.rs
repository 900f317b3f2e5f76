//! How deep each step is nested, from the listing's indentation, and the steps *over* and *out*
//! go to.
//!
//! A step's depth is its listing line's indentation, plus, for a line of a subroutine listed
//! apart (the triangle fill's `DDA-Line(e1, e2), stepping in x along one row:`), the depth of
//! the step that called it, plus the call level the algorithm reported
//! ([`Recorder::level`](crate::trace::Recorder::level): a child ray sits inside the line that
//! cast it).

use crate::lessons::ListingLine;
use crate::trace::Trace;

/// What stepping needs to know of one numbered listing line.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Shape {
    /// Its indentation.
    indent: u8,
    /// The indentation of the heading of the subroutine it belongs to, if it is in one.
    routine: Option<u8>,
    /// A branch (`if …`, `else …`): stepping out leaves the loop around it, not the branch.
    branch: bool,
    /// A loop or block heading over deeper numbered lines (`while …`, a call).
    heads: bool,
    /// A loop of one line, each of its steps the next item (`for each pixel: one ray …`).
    one_line_loop: bool,
    /// The nearest unnumbered heading over it that is not a branch (`repeat`, a subroutine's
    /// heading), with its indentation.
    unnumbered: Option<u8>,
}

/// Whether a line's text is a branch.
fn is_branch(text: &str) -> bool {
    let t = text.trim_start().to_lowercase();
    t.starts_with("if ") || t.starts_with("else") || t.starts_with("otherwise")
}

/// Whether a line's text is a loop over items, even with no lines of its own under it.
fn is_loop(text: &str) -> bool {
    let t = text.trim_start().to_lowercase();
    ["for ", "while ", "every ", "repeat"]
        .iter()
        .any(|w| t.starts_with(w))
}

/// The shapes of a listing's numbered lines, by number: a list, not a map, as a trace asks for
/// a line's shape at each of its (up to 100,000) steps, and the numbers are small.
#[derive(Clone, Debug, Default, PartialEq)]
struct Shapes(Vec<Option<Shape>>);

impl Shapes {
    fn get(&self, line: &u32) -> Option<&Shape> {
        self.0.get(*line as usize).and_then(Option::as_ref)
    }

    fn insert(&mut self, line: u32, shape: Shape) {
        let k = line as usize;
        if self.0.len() <= k {
            self.0.resize(k + 1, None);
        }
        self.0[k] = Some(shape);
    }
}

/// The shape of every numbered line of `listing`, by number.
fn shapes(listing: &[ListingLine]) -> Shapes {
    let mut out = Shapes::default();
    for (k, l) in listing.iter().enumerate() {
        if l.number == 0 {
            continue;
        }
        // The lines under it: those after it, up to the first as shallow as it.
        let under = listing[k + 1..]
            .iter()
            .take_while(|m| m.indent > l.indent)
            .collect::<Vec<_>>();
        // The headings over it: the nearest shallower line before it at each indentation.
        let mut over: Vec<&ListingLine> = Vec::new();
        let mut indent = l.indent;
        for m in listing[..k].iter().rev() {
            if m.indent < indent {
                over.push(m);
                indent = m.indent;
            }
        }
        let routine = over
            .iter()
            .find(|m| m.number == 0 && m.text.trim_end().ends_with(':'))
            .map(|m| m.indent);
        let unnumbered = over
            .iter()
            .find(|m| m.number == 0 && !is_branch(m.text) && !m.text.trim_start().starts_with('—'))
            .map(|m| m.indent);
        let heads = !is_branch(l.text) && under.iter().any(|m| m.number != 0);
        out.insert(
            l.number,
            Shape {
                indent: l.indent,
                routine,
                branch: is_branch(l.text),
                heads,
                one_line_loop: !heads && is_loop(l.text),
                unnumbered,
            },
        );
    }
    out
}

/// The nesting of a trace's steps over its listing: each step's depth, and where *over* and
/// *out* go from a step.
#[derive(Clone, Debug, PartialEq)]
pub struct Nesting {
    /// Each step's depth.
    depths: Vec<u16>,
    /// Each step's line.
    lines: Vec<u32>,
    /// The listing's lines by number.
    shapes: Shapes,
}

impl Nesting {
    /// The nesting of `trace`'s steps over `listing` (the lesson's, for the trace's inputs).
    pub fn of(listing: &[ListingLine], trace: &Trace) -> Self {
        let shapes = shapes(listing);
        let mut depths = Vec::with_capacity(trace.len());
        // The depth of the last step outside the subroutine being run: the call's.
        let mut caller: Option<u16> = None;
        for (k, step) in trace.steps.iter().enumerate() {
            let level = u16::from(trace.level_of(k));
            let depth = match shapes.get(&step.line) {
                Some(s) => match s.routine {
                    Some(head) => {
                        let inside = u16::from(s.indent.saturating_sub(head));
                        match caller {
                            Some(c) => c + inside,
                            None => inside.saturating_sub(1),
                        }
                    }
                    None => u16::from(s.indent),
                },
                None => 0,
            } + level;
            if shapes.get(&step.line).is_none_or(|s| s.routine.is_none()) {
                caller = Some(depth);
            }
            depths.push(depth);
        }
        Self {
            depths,
            lines: trace.steps.iter().map(|s| s.line).collect(),
            shapes,
        }
    }

    /// How many steps.
    pub fn len(&self) -> usize {
        self.depths.len()
    }

    /// True for a trace without steps.
    pub fn is_empty(&self) -> bool {
        self.depths.is_empty()
    }

    /// Step `k`'s depth (0 past the end).
    pub fn depth(&self, k: usize) -> u16 {
        self.depths.get(k).copied().unwrap_or(0)
    }

    fn shape(&self, k: usize) -> Option<&Shape> {
        self.lines.get(k).and_then(|l| self.shapes.get(l))
    }

    /// *Step over* from step `k`: the next step at the same depth or shallower (past whatever
    /// is nested under step `k`); `None` when there is none.
    pub fn over(&self, k: usize) -> Option<usize> {
        let d = self.depth(k);
        (k + 1..self.len()).find(|&j| self.depths[j] <= d)
    }

    /// The loop (or block) step `k` is in, as its heading's line (`None` for an unnumbered
    /// heading such as `repeat`), that heading's depth and whether it loops over lines of its
    /// own: the step's own line when it heads a loop, else the nearest step before it that is
    /// shallower and not a branch, else the unnumbered heading over its line.
    fn enclosing(&self, k: usize) -> Option<(Option<u32>, u16, bool)> {
        let shape = self.shape(k)?;
        let d = self.depth(k);
        if shape.heads || shape.one_line_loop {
            return Some((Some(self.lines[k]), d, shape.heads));
        }
        let unnumbered = shape
            .unnumbered
            .map(|indent| d.saturating_sub(u16::from(shape.indent.saturating_sub(indent))));
        let mut want = d;
        let mut found = None;
        for j in (0..k).rev() {
            if self.depths[j] < want {
                let s = self.shape(j);
                if s.is_some_and(|s| s.branch) {
                    want = self.depths[j];
                    continue;
                }
                found = Some((Some(self.lines[j]), self.depths[j], true));
                break;
            }
        }
        match (found, unnumbered) {
            // Past the unnumbered heading (a `repeat` with no step of its own): that one.
            (Some((_, fd, _)), Some(ud)) if fd < ud => Some((None, ud, true)),
            (Some(f), _) => Some(f),
            (None, Some(ud)) => Some((None, ud, true)),
            (None, None) => None,
        }
    }

    /// *Step out* from step `k`: the first step after the loop (or block) it is in; when the
    /// loop runs to the trace's end, its last step. `None` for a step in no loop, or at the
    /// end already.
    pub fn out(&self, k: usize) -> Option<usize> {
        let (line, dh, has_body) = self.enclosing(k)?;
        let last = self.len().checked_sub(1)?;
        for j in k + 1..self.len() {
            let d = self.depths[j];
            if d < dh {
                return Some(j);
            }
            if d > dh {
                continue;
            }
            match line {
                Some(h) if self.lines[j] == h => {
                    // The heading again: another time round, unless nothing nested follows
                    // (a loop's last, failing test), after which the loop is done.
                    if !has_body {
                        continue;
                    }
                    let next_deeper = self.depths.get(j + 1).is_some_and(|&n| n > dh);
                    if next_deeper {
                        continue;
                    }
                    return Some((j + 1).min(last));
                }
                _ => return Some(j),
            }
        }
        (last > k).then_some(last)
    }
}
