//! The hierarchy lesson's quiz: which child is popped first, and whether a node is skipped.

use super::{ids, int, number, pair, Hierarchy, Structure};
use crate::lessons::quiz::Question;
use crate::trace::{fmt_num, Trace};

impl Hierarchy {
    /// The question before step `k`, if it has one.
    pub(super) fn quiz(&self, trace: &Trace, k: usize) -> Option<Question> {
        let step = trace.steps.get(k)?;
        let before = trace.steps.get(k.checked_sub(1)?)?;
        let lines = self.structure.lines();
        if step.line == lines.children {
            return self.child_question(trace, k);
        }
        // The skip: asked once a hit is found (before it, nothing is skipped for being far).
        if before.line == lines.tested && step.line != lines.pop {
            let n = int(before, "node")?;
            let (enter, exit) = pair(before, "[t_enter, t_exit]")?;
            let best = number(before, "best t").filter(|b| b.is_finite())?;
            let skipped = step.line == lines.skip;
            let what = match self.structure {
                Structure::Bvh => "box",
                Structure::Kd => "cell",
            };
            return Some(Question::Choice {
                prompt: format!(
                    "Step {}: node {n}'s {what} gives [t_enter, t_exit] = [{}, {}], and the \
                     best hit so far is at t = {}. Is node {n} skipped, with all below it?",
                    k + 1,
                    fmt_num(enter),
                    fmt_num(exit),
                    fmt_num(best)
                ),
                options: vec![
                    "Yes: skipped".to_owned(),
                    "No: the ray goes into it".to_owned(),
                ],
                answer: usize::from(!skipped),
                why: format!(
                    "A node is skipped when its {what} starts beyond the best hit (t_enter > \
                     best): nothing in it can be nearer. Here t_enter = {} {} best = {}.",
                    fmt_num(enter),
                    if skipped { ">" } else { "≤" },
                    fmt_num(best)
                ),
            });
        }
        None
    }

    /// Before the step that chooses node `n`'s children: which is popped first. The answer is
    /// the top of the stack once the children are pushed (the step itself for the hierarchy,
    /// the one after it for the k-d tree, which may push one child only).
    fn child_question(&self, trace: &Trace, k: usize) -> Option<Question> {
        let step = trace.steps.get(k)?;
        let n = int(step, "node")?;
        let built = self.built();
        let v = built.nodes.get(n)?;
        let ([left, right], (axis, at)) = (v.children?, v.split?);
        let pushed = match self.structure {
            Structure::Bvh => step,
            Structure::Kd => trace.steps.get(k + 1)?,
        };
        let first = *ids(pushed, "stack").last()?;
        let answer = [left, right].iter().position(|&c| c == first)?;
        let name = if axis == 0 { "x" } else { "y" };
        let (o, d) = (self.ray.origin[axis], self.ray.dir[axis]);
        let why = match (self.structure, pushed.line) {
            (Structure::Bvh, _) => format!(
                "Near, in line 10, is the child that a ray heading along rd meets first if it \
                 meets both, whichever side it starts on: rd_{name} = {} is {}, so the child {} \
                 the split. It is pushed last, so it is popped first; if the ray misses its box \
                 (or it lies behind the ray), line 8 skips it.",
                fmt_num(d),
                if d >= 0.0 { "≥ 0" } else { "< 0" },
                if d >= 0.0 { "below" } else { "above" },
            ),
            (_, 9) => format!(
                "The ray does not reach the split {name} = {} inside the cell, so only the \
                 child on ro's side (ro_{name} = {}) is visited.",
                fmt_num(at),
                fmt_num(o)
            ),
            (_, 10) => format!(
                "The ray crosses the split {name} = {} before it enters the cell, so only the \
                 far child is visited.",
                fmt_num(at)
            ),
            _ => format!(
                "The near child is the cell on ro's side of the split (ro_{name} = {} against \
                 {}): pushed last, it is popped first, and the far one after it.",
                fmt_num(o),
                fmt_num(at)
            ),
        };
        Some(Question::Choice {
            prompt: format!(
                "Step {}: node {n} is split at {name} = {}, and rd = ({}, {}). Which child does \
                 the ray visit first?",
                k + 1,
                fmt_num(at),
                fmt_num(self.ray.dir.x),
                fmt_num(self.ray.dir.y)
            ),
            options: vec![
                format!("node {left} ({name} below the split)"),
                format!("node {right} ({name} above it)"),
            ],
            answer,
            why,
        })
    }
}
