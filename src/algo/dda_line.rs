//! DDA line drawing, §1.4.1, Algorithm 1.1.
//!
//! Draws one pixel per column for mostly horizontal lines and one per row for mostly vertical
//! ones: the pixel nearest the ideal line at each whole `i` in `[p1_i, p2_i)`.
//!
//! - The end with the larger `i` is excluded (listing line 14 tests `q_i < p2_i`), so two lines
//!   that meet at a vertex write it once — when the vertex is the high-`i` end of one line and the
//!   low-`i` end of the other (ERRATA row 4c).
//! - A zero-length line writes nothing: line 11 would divide by zero (ERRATA row 4a).
//! - Rounding is `⌊v + ½⌋` (ERRATA row 4b).
//! - §1.8: `dp0` steps straight to the first on-screen column and the loop stops at the screen's
//!   edge, so the work is bounded by the screen, however long the line. Pixels whose `j` falls
//!   off the screen are not written (ERRATA row 21).
//!
//! ```text
//! (0, 0) → (6, 3): dp = (1, ½), q_y = 0, ½, 1, 1½, 2, 2½ rounds to 0, 1, 1, 2, 2, 3
//!
//!   3 . . . . . # .
//!   2 . . . # # . .
//!   1 . # # . . . .
//!   0 # . . . . . .      (6, 3) itself is the excluded end
//!     0 1 2 3 4 5 6
//! ```

use super::exact::dda_pixel;
use super::{round_half_up, to_pixel, Screen};
use crate::trace::{Decision, PushSome, Recorder, Value, Var, LINE_LABELS};

/// A line point and the fragment it gives live on the trace model's floor (its
/// [`Recorder::plot_span`] walks a span with them); here too, where the lines use them.
pub use crate::trace::{fragment, line_point, LinePoint};

/// The axis names, for the `i` and `j` variables.
const AXES: [&str; 2] = ["x", "y"];

/// What lines 1–11 establish, shared by the DDA line and the grid walk.
pub(crate) struct Axes {
    /// The end with the smaller `i` (after the swap).
    pub p1: LinePoint,
    /// The end with the larger `i`.
    pub p2: LinePoint,
    /// The stepping axis.
    pub i: usize,
    /// The other axis.
    pub j: usize,
    /// The increment: one whole unit along `i`.
    pub dp: LinePoint,
}

/// Every variable a DDA-family listing can show; each step snapshots the ones set so far.
#[derive(Clone, Default)]
pub(crate) struct LineState {
    pub p1: Option<LinePoint>,
    pub p2: Option<LinePoint>,
    pub delta: Option<LinePoint>,
    pub steps_in_x: Option<bool>,
    pub i: Option<usize>,
    pub j: Option<usize>,
    pub swap: Option<bool>,
    pub dp: Option<LinePoint>,
    pub dp0: Option<LinePoint>,
    pub q: Option<LinePoint>,
    /// The loop condition's value at line 14.
    pub looping: Option<bool>,
    /// Grid walk: the booklet's crossing offset along `i`.
    pub offset: Option<f64>,
    /// Grid walk: the booklet's own test, `|offset| < ½`.
    pub booklet_two: Option<bool>,
    /// Grid walk: the segment's part `[lo, hi)` of the current column, along `i`.
    pub lo_hi: Option<(f64, f64)>,
    /// Grid walk: which rows were plotted, in words.
    pub rows: Option<&'static str>,
    /// The pixels written by the latest plot line.
    pub pixels: Option<Vec<(i64, i64)>>,
    /// Whether those pixels were on the screen.
    pub written: Option<&'static str>,
    /// Why the algorithm stopped early, if it did.
    pub stop: Option<&'static str>,
    /// The naive DDA's count of fragments made and of those thrown away off the screen.
    pub counts: Option<(u64, u64)>,
    /// The plot line's rounding, where the exact value is a half or the listing's float would
    /// have rounded the other way ([`crate::algo::exact`]).
    pub tie: Option<Decision>,
    /// The grid walk's first and last row in a column, where the exact segment and the float
    /// one reach different rows.
    pub rows_exact: [Option<Decision>; 2],
}

fn vector(p: &LinePoint) -> Value {
    Value::Vector {
        labels: LINE_LABELS,
        values: p.0.into(),
    }
}

impl LineState {
    /// The snapshot: every variable with a value, in listing order.
    pub fn vars(&self) -> Vec<Var> {
        // Exactly as many as there are: a step's list is kept as long as the trace.
        let points = [
            &self.p1,
            &self.p2,
            &self.delta,
            &self.dp,
            &self.dp0,
            &self.q,
        ];
        let flags = [self.steps_in_x, self.swap, self.looping, self.booklet_two];
        let texts = [self.rows, self.written, self.stop];
        let len = points.iter().filter(|p| p.is_some()).count()
            + flags.iter().flatten().count()
            + texts.iter().flatten().count()
            + usize::from(self.i.is_some())
            + usize::from(self.j.is_some())
            + usize::from(self.offset.is_some())
            + 2 * usize::from(self.lo_hi.is_some())
            + usize::from(self.pixels.is_some())
            + 2 * usize::from(self.counts.is_some())
            + usize::from(self.tie.is_some())
            + self.rows_exact.iter().flatten().count();
        let mut v: Vec<Var> = Vec::with_capacity(len);
        v.push_some("p1", self.p1.as_ref(), vector);
        v.push_some("p2", self.p2.as_ref(), vector);
        v.push_some("Δp", self.delta.as_ref(), vector);
        v.push_some("|Δp_x| > |Δp_y|", self.steps_in_x, Value::Bool);
        v.push_some("i", self.i, |i| Value::Text(AXES[i]));
        v.push_some("j", self.j, |j| Value::Text(AXES[j]));
        v.push_some("Δp_i < 0", self.swap, Value::Bool);
        v.push_some("dp", self.dp.as_ref(), vector);
        v.push_some("dp0", self.dp0.as_ref(), vector);
        v.push_some("q", self.q.as_ref(), vector);
        v.push_some("loop goes on", self.looping, Value::Bool);
        v.push_some("offset", self.offset, Value::Num);
        v.push_some("booklet: |offset| < ½", self.booklet_two, Value::Bool);
        if let Some((lo, hi)) = self.lo_hi {
            v.push(("lo", Value::Num(lo)));
            v.push(("hi", Value::Num(hi)));
        }
        v.push_some("plotted", self.rows, Value::Text);
        if let Some(px) = &self.pixels {
            v.push(match px.as_slice() {
                [(x, y)] => ("pixel", Value::Pixel(*x, *y)),
                _ => ("pixels", Value::Pixels(px.clone())),
            });
        }
        v.push_some("written", self.written, Value::Text);
        if let Some((made, thrown)) = self.counts {
            v.push(("fragments made", Value::Int(made as i64)));
            v.push(("off the screen, thrown away", Value::Int(thrown as i64)));
        }
        v.push_some("stopped", self.stop, Value::Text);
        v.push_some("q_j, exactly", self.tie, |d| Value::Decided(Box::new(d)));
        v.push_some("j(lo), exactly", self.rows_exact[0], |d| {
            Value::Decided(Box::new(d))
        });
        v.push_some("j(hi), exactly", self.rows_exact[1], |d| {
            Value::Decided(Box::new(d))
        });
        debug_assert_eq!(v.len(), len, "the count above misses a variable");
        v
    }
}

/// Lines 1–11 of Algorithm 1.1: pick the axes, order the ends, find `dp`.
///
/// Returns `None` (after recording why) when there is nothing to draw: an end point that is not
/// finite, a zero-length line, or a line so long that `Δp` overflows.
pub(crate) fn setup<R: Recorder>(
    p1: LinePoint,
    p2: LinePoint,
    st: &mut LineState,
    rec: &mut R,
) -> Option<Axes> {
    let (mut p1, mut p2) = (p1, p2);
    st.p1 = Some(p1);
    st.p2 = Some(p2);
    let mut delta = p2 - p1;
    st.delta = Some(delta);
    rec.step(1, || st.vars());
    if !(p1.is_finite() && p2.is_finite()) {
        st.stop = Some("an end point is not a finite number: nothing to draw");
        rec.step(1, || st.vars());
        return None;
    }

    let steps_in_x = delta[0].abs() > delta[1].abs();
    st.steps_in_x = Some(steps_in_x);
    rec.step(2, || st.vars());
    let (i, j) = if steps_in_x {
        st.i = Some(0);
        rec.step(3, || st.vars());
        st.j = Some(1);
        rec.step(4, || st.vars());
        (0, 1)
    } else {
        rec.step(5, || st.vars());
        st.i = Some(1);
        rec.step(6, || st.vars());
        st.j = Some(0);
        rec.step(7, || st.vars());
        (1, 0)
    };

    let swap = delta[i] < 0.0;
    st.swap = Some(swap);
    rec.step(8, || st.vars());
    if swap {
        std::mem::swap(&mut p1, &mut p2);
        st.p1 = Some(p1);
        st.p2 = Some(p2);
        rec.step(9, || st.vars());
        delta = -delta;
        st.delta = Some(delta);
        rec.step(10, || st.vars());
    }

    if delta[i] == 0.0 {
        st.stop = Some("Δp_i = 0: a zero-length line has no pixels (ERRATA 4a)");
        rec.step(11, || st.vars());
        return None;
    }
    let dp = delta / delta[i];
    st.dp = Some(dp);
    if !dp.is_finite() {
        st.stop = Some("Δp overflows: the line is too long for f64 arithmetic");
        rec.step(11, || st.vars());
        return None;
    }
    rec.step(11, || st.vars());
    Some(Axes { p1, p2, i, j, dp })
}

/// Lines 12 and 13: `dp0` moves `p1` along the line to the whole number `start` on axis `i`,
/// and `q` starts there. `q_i` is stored as `start` exactly, so round-off cannot creep in.
pub(crate) fn start_at<R: Recorder>(
    ax: &Axes,
    start: f64,
    st: &mut LineState,
    rec: &mut R,
) -> LinePoint {
    let dp0 = ax.dp * (start - ax.p1[ax.i]);
    st.dp0 = Some(dp0);
    rec.step(12, || st.vars());
    let mut q = ax.p1 + dp0;
    q.set(ax.i, start);
    st.q = Some(q);
    rec.step(13, || st.vars());
    q
}

/// How the DDA treats the screen's edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clip {
    /// §1.8: start at the first on-screen column, stop at the screen's edge.
    Screen,
    /// §1.4.1 as printed: every column from `⌈p1_i⌉` to `p2_i`, fragments off the screen made and
    /// thrown away (counted), at most [`NAIVE_LIMIT`] of them.
    Naive,
}

/// The most fragments the naive (unclipped) DDA makes before it gives up: a line can be
/// far longer than any screen, and beyond 2⁵³ `q_i + 1 = q_i` would loop for ever.
pub const NAIVE_LIMIT: u64 = 1_000_000;

/// Draws the line from `p1` to `p2` by Algorithm 1.1 (with §1.8's clipping to `screen`).
///
/// Writes one pixel per whole `i` in `[max(⌈p1_i⌉, 0), min(p2_i, size_i))`, at
/// `(⌊q_x + ½⌋, ⌊q_y + ½⌋)`, skipping those whose `j` is off the screen.
pub fn dda_line<R: Recorder>(p1: LinePoint, p2: LinePoint, screen: Screen, rec: &mut R) {
    dda(p1, p2, screen, Clip::Screen, false, Decide::Exactly, rec);
}

/// [`dda_line`] with line 16's rounding decided on the accumulated float `q_j` itself, as a
/// plain floating-point DDA would: for the `bresenham` lesson's comparison, which shows where
/// round-off sends `q_j` across a half.
pub fn dda_line_in_floats<R: Recorder>(p1: LinePoint, p2: LinePoint, screen: Screen, rec: &mut R) {
    dda(p1, p2, screen, Clip::Screen, false, Decide::InFloats, rec);
}

/// How line 16 rounds `q_j`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Decide {
    /// Exactly, for the line through the given end points ([`crate::algo::exact`]).
    Exactly,
    /// On the accumulated float, round-off and all.
    InFloats,
}

/// Algorithm 1.1 with either clipping, recording how many fragments it makes and how many of
/// them it throws away off the screen.
pub fn dda_line_with<R: Recorder>(
    p1: LinePoint,
    p2: LinePoint,
    screen: Screen,
    clip: Clip,
    rec: &mut R,
) {
    dda(p1, p2, screen, clip, true, Decide::Exactly, rec);
}

fn dda<R: Recorder>(
    p1: LinePoint,
    p2: LinePoint,
    screen: Screen,
    clip: Clip,
    count: bool,
    decide: Decide,
    rec: &mut R,
) {
    let mut st = LineState::default();
    let Some(ax) = setup(p1, p2, &mut st, rec) else {
        return;
    };
    let (i, j) = (ax.i, ax.j);
    let naive = clip == Clip::Naive;

    // Lines 12–13, with §1.8: step to the first column on the screen, not just the first column.
    let first = if naive {
        ax.p1[i].ceil()
    } else {
        ax.p1[i].ceil().max(0.0)
    };
    let mut q = start_at(&ax, first, &mut st, rec);

    let end = if naive {
        ax.p2[i]
    } else {
        ax.p2[i].min(screen.size(i) as f64)
    };
    let (mut made, mut thrown) = (0_u64, 0_u64);
    if count {
        st.counts = Some((made, thrown));
    }
    loop {
        let looping = q[i] < end;
        st.looping = Some(looping);
        rec.step(14, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        if naive && (made >= NAIVE_LIMIT || q[i] + ax.dp[i] == q[i]) {
            st.stop = Some(if made >= NAIVE_LIMIT {
                "gave up after a million fragments: the naive DDA is unbounded (§1.8)"
            } else {
                "q_i + 1 = q_i in f64 here: the naive loop would never end (§1.8)"
            });
            rec.step(14, || st.vars());
            break;
        }
        // Line 16 (line 15 is a comment: q_i is already whole, only q_j needs rounding):
        // q_j's rounding decided exactly for the line through the end points, where the
        // accumulated q_j may have drifted across a half.
        let ends = ([ax.p1[i], ax.p1[j]], [ax.p2[i], ax.p2[j]]);
        let ((x, y), said) = match decide {
            Decide::Exactly => dda_pixel(ends, i, (q[i], q[j]), rec.keeps_steps()),
            Decide::InFloats => (
                (to_pixel(round_half_up(q[0])), to_pixel(round_half_up(q[1]))),
                None,
            ),
        };
        let on_screen = screen.contains(x, y);
        made += 1;
        thrown += u64::from(!on_screen);
        if count {
            st.counts = Some((made, thrown));
        }
        // The one-pixel list is built only for a recorder that keeps steps (no allocation per
        // pixel on the fast path).
        if rec.keeps_steps() {
            st.pixels = Some(vec![(x, y)]);
            st.tie = said;
        }
        st.written = Some(if on_screen {
            "yes"
        } else {
            "no: off the screen (§1.8)"
        });
        rec.step(16, || st.vars());
        if on_screen {
            rec.plot(fragment(x, y, &q));
        }

        // Line 17: q_i stays a whole number, since dp_i = 1 exactly.
        q = q + ax.dp;
        st.q = Some(q);
        st.tie = None;
        // q has moved on: the steps are no longer about the pixel just written.
        st.pixels = None;
        st.written = None;
        rec.step(17, || st.vars());
    }
}
