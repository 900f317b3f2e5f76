//! Side by side: two lessons, or two variants of one, on the same input and one timeline.
//!
//! The second lesson (B, on the right) takes every input the first (A) has under the same name,
//! except the few that make it different: its *own* inputs (`variant=interior`,
//! `listing=printed`). A whole number takes a dragged end point rounded, so integer DDA follows
//! the basic DDA's end points to the nearest pixel.
//!
//! The two traces rarely have the same number of steps, so they are [`align`]ed: the k-th
//! pixel-writing step of each lands on the same position of the joint timeline, and between
//! writes the side with fewer steps waits. Both write their k-th pixel at the same moment,
//! which is what a student compares.
//!
//! No egui: the app shows a [`Comparison`], the tests check it.

use crate::lessons::{self, Lesson, ParamValue};
use crate::trace::Trace;

/// Positions of a joint timeline: for each, the step of A and the step of B shown.
///
/// Each trace is cut after each step that writes a pixel; the k-th pieces of the two run side
/// by side, the shorter one waiting at its previous step so that both pieces end (and write)
/// together. What follows the last write runs from the same position, the shorter one waiting
/// at its end. Both sides start at step 0 and end at their last step; every step of each is
/// shown at least once, in order. (A side whose step 0 writes shows that write from the start.)
pub fn align(a: &Trace, b: &Trace) -> Vec<(usize, usize)> {
    let (pa, ta) = pieces(a);
    let (pb, tb) = pieces(b);
    let mut out = Vec::with_capacity(a.len().max(b.len()) + pa.len().min(pb.len()));
    // The step each side shows while it waits: its last one so far.
    let (mut at_a, mut at_b) = (0_usize, 0_usize);
    for k in 0..pa.len().max(pb.len()) {
        let ra = pa.get(k).cloned().unwrap_or(0..0);
        let rb = pb.get(k).cloned().unwrap_or(0..0);
        let n = ra.len().max(rb.len());
        for j in 0..n {
            // The shorter piece starts late, so that the two writes coincide.
            let late = |r: &std::ops::Range<usize>, at: usize| {
                let wait = n - r.len();
                if j < wait {
                    at
                } else {
                    r.start + (j - wait)
                }
            };
            push(&mut out, (late(&ra, at_a), late(&rb, at_b)));
            (at_a, at_b) = *out.last().unwrap_or(&(0, 0));
        }
    }
    // The tails start together; the shorter one holds its last step.
    for j in 0..ta.len().max(tb.len()) {
        let sa = ta.clone().nth(j).unwrap_or(at_a);
        let sb = tb.clone().nth(j).unwrap_or(at_b);
        push(&mut out, (sa, sb));
        (at_a, at_b) = (sa, sb);
    }
    if out.is_empty() {
        out.push((0, 0));
    }
    out
}

/// Appends a position unless it repeats the last one (a side's first step can be shown while it
/// waits, before its own piece reaches it).
fn push(out: &mut Vec<(usize, usize)>, at: (usize, usize)) {
    if out.last() != Some(&at) {
        out.push(at);
    }
}

/// A trace cut into pieces that each end with a pixel-writing step, and the steps after the
/// last write.
fn pieces(t: &Trace) -> (Vec<std::ops::Range<usize>>, std::ops::Range<usize>) {
    let mut cuts = Vec::new();
    let mut start = 0;
    let mut before = 0;
    for (k, s) in t.steps.iter().enumerate() {
        if s.pixels() > before {
            cuts.push(start..k + 1);
            start = k + 1;
        }
        before = s.pixels();
    }
    (cuts, start..t.len())
}

/// Sets each input of `to` that `from` has under the same name to `from`'s value, except those
/// named in `keep`. A value `to` refuses is skipped, but a number offered to a whole-number
/// input is rounded (half up) first. Two passes, so that an input whose range depends on
/// another (an end point within the screen) lands once the other has.
pub fn carry(from: &dyn Lesson, to: &mut dyn Lesson, keep: &[(String, String)]) {
    let given = from.params();
    for _ in 0..2 {
        let theirs = to.params();
        for p in &given {
            if keep.iter().any(|(name, _)| name == p.name) {
                continue;
            }
            let Some(q) = theirs.iter().find(|q| q.name == p.name) else {
                continue;
            };
            let text = p.value.to_text();
            if q.value.to_text() == text || to.set_param(p.name, &text).is_ok() {
                continue;
            }
            if let (ParamValue::Num(v), ParamValue::Int(_)) = (&p.value, &q.value) {
                if v.is_finite() && v.abs() < 1e15 {
                    let _ = to.set_param(p.name, &format!("{}", (v + 0.5).floor() as i64));
                }
            }
        }
    }
}

/// What can be put beside a lesson: another lesson or the same one with other inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Suggestion {
    /// Shown in the menu.
    pub label: String,
    /// B's lesson.
    pub id: &'static str,
    /// B's own inputs.
    pub own: Vec<(String, String)>,
}

/// Lessons that take the same inputs (the same end points): each and what it pairs with.
const RELATED: &[(&str, &[&str])] = &[
    ("dda-line", &["bresenham", "grid-walk", "aa-line"]),
    ("bresenham", &["dda-line"]),
    ("grid-walk", &["dda-line", "aa-line"]),
    ("aa-line", &["dda-line", "grid-walk"]),
];

/// Everything the Compare menu offers beside `a`: each other option of each of its
/// drop-downs (the same lesson, one input changed), then the lessons that take its inputs.
pub fn suggestions(a: &dyn Lesson) -> Vec<Suggestion> {
    let mut out = Vec::new();
    for p in a.params() {
        if let ParamValue::Choice { value, options } = p.value {
            for &option in options.iter().filter(|&&o| o != value) {
                out.push(Suggestion {
                    label: format!("{} = {option}", p.name),
                    id: a.id(),
                    own: vec![(p.name.to_owned(), option.to_owned())],
                });
            }
        }
    }
    let all = lessons::all();
    for (_, ids) in RELATED.iter().filter(|(id, _)| *id == a.id()) {
        for id in ids.iter() {
            if let Some(l) = all.iter().find(|l| l.id() == *id) {
                out.push(Suggestion {
                    label: format!("§{} {}", l.section(), l.title()),
                    id: l.id(),
                    own: Vec::new(),
                });
            }
        }
    }
    out
}

/// A ready-made comparison: both sides' lessons and the inputs that make them differ.
#[derive(Clone, Copy, Debug)]
pub struct Featured {
    /// Shown in the menu.
    pub label: &'static str,
    /// A's lesson and the inputs it is opened with (others at their defaults).
    pub a: (&'static str, &'static [(&'static str, &'static str)]),
    /// B's lesson and its own inputs.
    pub b: (&'static str, &'static [(&'static str, &'static str)]),
}

impl Featured {
    /// The permalink that opens it (without `#`).
    pub fn link(&self) -> String {
        let mut out = format!("lesson={}", self.a.0);
        for (name, value) in self.a.1 {
            out.push_str(&format!("&{name}={value}"));
        }
        out.push_str(&format!("&vs={}", self.b.0));
        for (name, value) in self.b.1 {
            out.push_str(&format!("&vs.{name}={value}"));
        }
        out
    }
}

/// The comparisons a lecture most often wants, by name.
pub const FEATURED: &[Featured] = &[
    Featured {
        label: "Basic DDA vs integer DDA (§1.4.1 / §1.6.4)",
        a: ("dda-line", &[]),
        b: ("bresenham", &[]),
    },
    Featured {
        label: "Algorithm 1.3 interior border vs midpoint circle (§1.6.6)",
        a: ("circle", &[("variant", "interior")]),
        b: ("circle", &[("variant", "midpoint")]),
    },
    Featured {
        label: "Algorithm 1.3 as printed vs corrected (ERRATA 18)",
        // r = 6: its diagonal pixel (−4, 4) is on the border, and the printed test skips it.
        a: (
            "circle",
            &[("r", "6"), ("variant", "interior"), ("listing", "printed")],
        ),
        b: ("circle", &[("listing", "corrected")]),
    },
    Featured {
        label: "Midpoint start values as printed vs corrected (ERRATA 19)",
        a: ("circle", &[("listing", "printed")]),
        b: ("circle", &[("listing", "corrected")]),
    },
    Featured {
        label: "Ray–sphere tc as printed vs corrected (ERRATA 26)",
        a: ("ray-sphere", &[("listing", "printed")]),
        b: ("ray-sphere", &[("listing", "corrected")]),
    },
    Featured {
        label: "Ray–box slabs as printed vs corrected, a ray toward −x (ERRATA 27)",
        a: (
            "ray-aabb",
            &[
                ("ox", "22"),
                ("oy", "13"),
                ("dx", "-2"),
                ("dy", "-0.8"),
                ("listing", "printed"),
            ],
        ),
        b: ("ray-aabb", &[("listing", "corrected")]),
    },
    Featured {
        label: "Refraction as printed vs corrected (ERRATA 41)",
        a: ("refract", &[("listing", "printed")]),
        b: ("refract", &[("listing", "corrected")]),
    },
    Featured {
        label: "Linear vs perspective-correct texture (§1.6.1, §1.7)",
        a: ("texture", &[("interp", "linear")]),
        b: ("texture", &[("interp", "perspective")]),
    },
    Featured {
        label: "Nearest texel vs mip-mapped (§1.7)",
        a: ("texture", &[("filter", "nearest")]),
        b: ("texture", &[("filter", "mipmap")]),
    },
    Featured {
        label: "Phong normals not renormalised vs renormalised (§1.7)",
        a: ("gouraud-phong", &[("renormalise", "off")]),
        b: ("gouraud-phong", &[("renormalise", "on")]),
    },
    Featured {
        label: "Naive vs clipped line (§1.8)",
        a: ("clipping", &[("variant", "naive")]),
        b: ("clipping", &[("variant", "clipped")]),
    },
    Featured {
        label: "BVH vs k-d tree on one scene of 200 spheres (§2.1)",
        a: ("hierarchy", &[("structure", "bvh"), ("count", "200")]),
        b: ("hierarchy", &[("structure", "kd"), ("count", "200")]),
    },
];

/// The right-hand side of a side-by-side view: its lesson, what makes it differ, its trace and
/// the joint timeline with the left-hand side.
pub struct Comparison {
    /// B's lesson.
    pub lesson: Box<dyn Lesson>,
    /// B's own inputs (not taken from A).
    pub own: Vec<(String, String)>,
    /// B's trace.
    pub trace: Trace,
    /// The joint timeline: A's step and B's at each position.
    pub joint: Vec<(usize, usize)>,
    /// B's step shown last, around which its trace keeps its variables.
    shown: usize,
    /// B's trace is a student's run of their own code on A's inputs (see [`Self::of_run`]),
    /// not recorded from B's lesson, which only holds the inputs.
    pub student: bool,
}

impl Comparison {
    /// Lesson `id` beside `a` (whose trace is `a_trace`), on `a`'s inputs but for `own`.
    /// An unknown lesson is an error; own inputs the lesson refuses are named in the second
    /// part and left out.
    pub fn new(
        a: &dyn Lesson,
        a_trace: &Trace,
        id: &str,
        own: Vec<(String, String)>,
    ) -> Result<(Self, Vec<String>), String> {
        let mut lesson = lessons::by_id(id).ok_or_else(|| format!("unknown lesson '{id}'"))?;
        let mut problems = Vec::new();
        let mut kept = Vec::new();
        for (name, value) in own {
            match lesson.set_param(&name, &value) {
                Ok(()) => kept.push((name, value)),
                Err(e) => problems.push(format!("vs.{name}: {e}")),
            }
        }
        let mut made = Self {
            lesson,
            own: kept,
            trace: Trace::default(),
            joint: Vec::new(),
            shown: 0,
            student: false,
        };
        made.follow(a, a_trace);
        Ok((made, problems))
    }

    /// A student's run of their own code for lesson `a` (its trace `run`, every step kept),
    /// beside `a`'s trace on one timeline. Its lesson is `a` again, holding the inputs the run
    /// was given.
    pub fn of_run(a: &dyn Lesson, a_trace: &Trace, run: Trace) -> Option<Self> {
        let mut lesson = lessons::by_id(a.id())?;
        carry(a, lesson.as_mut(), &[]);
        let joint = align(a_trace, &run);
        Some(Self {
            lesson,
            own: Vec::new(),
            trace: run,
            joint,
            shown: 0,
            student: true,
        })
    }

    /// A new run of the student's code, on `a`'s inputs as they are now (`a_trace`).
    pub fn set_run(&mut self, a: &dyn Lesson, a_trace: &Trace, run: Trace) {
        carry(a, self.lesson.as_mut(), &[]);
        self.trace = run;
        self.joint = align(a_trace, &self.trace);
    }

    /// Takes `a`'s inputs again (after they changed) and re-runs B. A student's run stays as it
    /// was until the app runs their code again on the new inputs ([`Self::set_run`]); the
    /// joint timeline follows `a`'s new trace meanwhile.
    pub fn follow(&mut self, a: &dyn Lesson, a_trace: &Trace) {
        if self.student {
            carry(a, self.lesson.as_mut(), &[]);
            self.joint = align(a_trace, &self.trace);
            return;
        }
        carry(a, self.lesson.as_mut(), &self.own);
        // B's own inputs win over anything carried (a choice both lessons have).
        for (name, value) in &self.own {
            let _ = self.lesson.set_param(name, value);
        }
        // Around B's step at the position shown before (the joint timeline only needs the
        // pixel counts, which every window has).
        self.trace = self.lesson.trace_around(self.shown);
        self.joint = align(a_trace, &self.trace);
    }

    /// Records B again if its step at position `k` has left its trace's window.
    pub fn keep_window(&mut self, k: usize) {
        self.shown = self.steps(k).1;
        if self.student {
            return;
        }
        self.lesson.show_step(&mut self.trace, self.shown);
    }

    /// Gives B's inputs (after a drag on B's canvas) back to `a`; re-run `a` and call
    /// [`Self::follow`] after.
    pub fn lead(&self, a: &mut dyn Lesson) {
        carry(self.lesson.as_ref(), a, &self.own);
    }

    /// The positions of the joint timeline.
    pub fn len(&self) -> usize {
        self.joint.len()
    }

    /// Always false: a joint timeline has at least one position.
    pub fn is_empty(&self) -> bool {
        self.joint.is_empty()
    }

    /// A's and B's steps at position `k` (clamped to the last).
    pub fn steps(&self, k: usize) -> (usize, usize) {
        self.joint
            .get(k.min(self.joint.len().saturating_sub(1)))
            .copied()
            .unwrap_or((0, 0))
    }

    /// The first position that shows A's step `s` (or the last position).
    pub fn position_of(&self, s: usize) -> usize {
        self.joint
            .iter()
            .position(|&(a, _)| a >= s)
            .unwrap_or(self.joint.len().saturating_sub(1))
    }

    /// Where a first difference between the two is seen: the first position that shows B's
    /// step `sb`, moved on (while B stays at that step) toward A's step `sa`; the last
    /// position if B never gets there.
    pub fn position_of_both(&self, sa: usize, sb: usize) -> usize {
        let last = self.joint.len().saturating_sub(1);
        let Some(mut k) = self.joint.iter().position(|&(_, b)| b >= sb) else {
            return last;
        };
        while k < last && self.joint[k].0 < sa && self.joint[k + 1].1 == self.joint[k].1 {
            k += 1;
        }
        k
    }

    /// What B is: its lesson and its own inputs (`circle, listing = corrected`).
    pub fn label(&self) -> String {
        if self.student {
            return "Your code".to_owned();
        }
        let mut out = format!("§{} {}", self.lesson.section(), self.lesson.title());
        for (name, value) in &self.own {
            out.push_str(&format!(", {name} = {value}"));
        }
        out
    }

    /// The permalink's fields for B (`&vs=circle&vs.listing=corrected`).
    pub fn link_fields(&self) -> String {
        // A student's code is the app's to write in the link (`code=`), compressed.
        if self.student {
            return String::new();
        }
        let mut out = format!("&vs={}", self.lesson.id());
        for (name, value) in &self.own {
            out.push_str(&format!("&vs.{name}={value}"));
        }
        out
    }
}
