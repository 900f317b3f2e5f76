//! The double-DDA triangle fill, §1.5, Algorithm 1.2: DDA up the edges in y, then along each
//! row in x.
//!
//! Corrections and choices (ERRATA 6):
//! - "Find dp and initial q" steps the edges in **y** and the spans in **x**, whatever the
//!   slope: Algorithm 1.1's slope test would step a shallow edge in x.
//! - A flat bottom (`pb_y = pm_y`) or flat top (`pm_y = pt_y`) has no edge there to step; the
//!   listing's division by zero is skipped with its loop.
//! - The result is the half-open rule of DESIGN.md: the pixel centre `(X, Y)` is filled when
//!   `ymin ≤ Y < ymax` and `x_left(Y) ≤ X < x_right(Y)`. Triangles that share an edge step it
//!   from the same end (its lower one) with the same arithmetic, so no pixel is written twice and
//!   none is missed.
//! - §1.8: edges start at the first on-screen row, spans at the first on-screen column, and both
//!   stop at the screen's edge.
//!
//! ```text
//! (0, 0), (4, 0), (0, 4): rows 0..3, spans [0, 4 − Y)
//!   3 # . . . .
//!   2 # # . . .
//!   1 # # # . .
//!   0 # # # # .     (centres on the hypotenuse, a right edge, are left out)
//! ```

use super::exact::{ceil_at, clear_of, span_decisions};
use super::{PVec, Screen};
use crate::trace::{fragment, Decision, LinePoint, PushSome, Recorder, Value, Var, LINE_LABELS};

/// An edge as its two end points in `(y, x)` order, the frame [`crate::algo::exact`] decides
/// in when the edges are stepped in y.
type EdgeYX = ([f64; 2], [f64; 2]);

/// The edge `a → b` of any vector whose first two components are x and y, as [`EdgeYX`].
fn edge_yx<const N: usize>(a: &PVec<N>, b: &PVec<N>) -> EdgeYX {
    ([a[1], a[0]], [b[1], b[0]])
}

/// Every variable Algorithm 1.2 and its span DDA show.
#[derive(Clone)]
struct State<const N: usize> {
    labels: &'static [&'static str],
    triangle: Option<i64>,
    sorted: Option<[PVec<N>; 3]>,
    edges: [Option<(PVec<N>, PVec<N>)>; 3],
    looping: Option<bool>,
    span: Option<(PVec<N>, PVec<N>)>,
    span_dp: Option<PVec<N>>,
    span_dp0: Option<PVec<N>>,
    q: Option<PVec<N>>,
    pixel: Option<(i64, i64)>,
    note: Option<&'static str>,
    /// The span's first and end pixel, where the exact edge and the float `l_x`, `r_x` differ.
    decided: [Option<Decision>; 2],
}

const EDGE_NAMES: [(&str, &str); 3] = [("dqa", "qa"), ("dqc", "qc"), ("dqe", "qe")];

impl<const N: usize> State<N> {
    fn new(labels: &'static [&'static str], tag: i64) -> Self {
        Self {
            labels,
            triangle: Some(tag),
            sorted: None,
            edges: [None; 3],
            looping: None,
            span: None,
            span_dp: None,
            span_dp0: None,
            q: None,
            pixel: None,
            note: None,
            decided: [None; 2],
        }
    }

    fn vars(&self) -> Vec<Var> {
        let vector = |p: &PVec<N>| Value::Vector {
            labels: self.labels,
            values: p.0.into(),
        };
        // Exactly as many as there are: a step's list is kept as long as the trace.
        let len = usize::from(self.triangle.is_some())
            + 3 * usize::from(self.sorted.is_some())
            + 2 * self.edges.iter().flatten().count()
            + usize::from(self.looping.is_some())
            + 2 * usize::from(self.span.is_some())
            + [&self.span_dp, &self.span_dp0, &self.q]
                .iter()
                .filter(|p| p.is_some())
                .count()
            + usize::from(self.pixel.is_some())
            + usize::from(self.note.is_some())
            + self.decided.iter().flatten().count();
        let mut v = Vec::with_capacity(len);
        v.push_some("triangle", self.triangle, Value::Int);
        if let Some([pb, pm, pt]) = &self.sorted {
            v.push(("pb", vector(pb)));
            v.push(("pm", vector(pm)));
            v.push(("pt", vector(pt)));
        }
        for (edge, (dname, qname)) in self.edges.iter().zip(EDGE_NAMES) {
            if let Some((dq, q)) = edge {
                v.push((dname, vector(dq)));
                v.push((qname, vector(q)));
            }
        }
        v.push_some("loop goes on", self.looping, Value::Bool);
        if let Some((l, r)) = &self.span {
            v.push(("span l", vector(l)));
            v.push(("span r", vector(r)));
        }
        v.push_some("dp", self.span_dp.as_ref(), vector);
        v.push_some("dp0", self.span_dp0.as_ref(), vector);
        v.push_some("q", self.q.as_ref(), vector);
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.push_some("note", self.note, Value::Text);
        v.push_some("l_x, exactly", self.decided[0], |d| {
            Value::Decided(Box::new(d))
        });
        v.push_some("r_x, exactly", self.decided[1], |d| {
            Value::Decided(Box::new(d))
        });
        debug_assert_eq!(v.len(), len, "the count above misses a variable");
        v
    }
}

/// "Find dp and initial q" for the edge `a → b` (a the lower end), stepping in y, starting at
/// the first whole row at or above `a_y` that is on the screen. `None` for a flat edge.
fn edge_start<const N: usize>(a: &PVec<N>, b: &PVec<N>) -> Option<(PVec<N>, PVec<N>)> {
    let dy = b[1] - a[1];
    if dy == 0.0 {
        return None;
    }
    let dp = (*b - *a) / dy;
    let start = a[1].ceil().max(0.0);
    let mut q = *a + dp * (start - a[1]);
    q.set(1, start);
    Some((dp, q))
}

/// Where the fill's fragments go. The listing's walk hands them over one at a time; for a
/// recorder that does not record steps, the fill hands over a whole span at once.
trait Emit<const N: usize, R> {
    /// The fragment at pixel `(x, y)`, with its interpolated vector `q`.
    fn pixel(&mut self, rec: &mut R, x: i64, y: i64, q: &PVec<N>);

    /// The pixels `x0..x1` of row `y`, the first at `q0` and each next one `dp` further: what
    /// the listing's walk would hand to [`Emit::pixel`], in the same order (the default does
    /// just that walk).
    fn span(&mut self, rec: &mut R, y: i64, x0: i64, x1: i64, q0: &PVec<N>, dp: &PVec<N>) {
        let mut q = *q0;
        for x in x0..x1 {
            self.pixel(rec, x, y, &q);
            q = q + *dp;
        }
    }
}

/// [`triangle`]'s fragments go to the recorder, spans through [`Recorder::plot_span`].
struct Plot;

impl<R: Recorder> Emit<5, R> for Plot {
    #[inline]
    fn pixel(&mut self, rec: &mut R, x: i64, y: i64, q: &LinePoint) {
        rec.plot(fragment(x, y, q));
    }

    #[inline]
    fn span(&mut self, rec: &mut R, y: i64, x0: i64, x1: i64, q0: &LinePoint, dp: &LinePoint) {
        rec.plot_span(y, x0, x1, q0, dp);
    }
}

/// [`fragments`]' fragments go to a list, with their vectors: those of the rows `.1` keeps.
struct Collect<'a, const N: usize, K>(&'a mut Vec<(i64, i64, PVec<N>)>, K);

impl<const N: usize, R, K: Fn(i64) -> bool> Emit<N, R> for Collect<'_, N, K> {
    #[inline]
    fn pixel(&mut self, _rec: &mut R, x: i64, y: i64, q: &PVec<N>) {
        if (self.1)(y) {
            self.0.push((x, y, *q));
        }
    }

    fn span(&mut self, rec: &mut R, y: i64, x0: i64, x1: i64, q0: &PVec<N>, dp: &PVec<N>) {
        if !(self.1)(y) {
            // A row not kept is skipped whole: no walk.
            return;
        }
        let mut q = *q0;
        for x in x0..x1 {
            self.pixel(rec, x, y, &q);
            q = q + *dp;
        }
    }
}

/// Where the span on row `y` starts and ends, decided exactly: `⌈x⌉` of each edge at `y` (the
/// least whole X at or right of it), the smaller first. The floats `l_x`, `r_x` stepped up
/// the edges carry round-off, and a whole-number edge passes exactly through pixel centres.
fn span_ends(edges: [EdgeYX; 2], y: f64, floats: [f64; 2]) -> [(f64, EdgeYX); 2] {
    let [c1, c2] = [0, 1].map(|k| {
        let (a, b) = edges[k];
        let guess = floats[k].ceil();
        let exact = if clear_of(floats[k], 0.0, edges[k]) {
            guess
        } else {
            ceil_at(a, b, y, guess)
        };
        (exact, edges[k])
    });
    if c2.0 < c1.0 {
        [c2, c1]
    } else {
        [c1, c2]
    }
}

/// DDA-Line between the edge points `e1` and `e2` on one row (on the edges `edges`, in the
/// same order): the pixels with `x_left ≤ X < x_right`, decided exactly, colours interpolated
/// (lines 11–16).
fn span<const N: usize, R: Recorder, E: Emit<N, R>>(
    (e1, e2): (PVec<N>, PVec<N>),
    edges: [EdgeYX; 2],
    screen: Screen,
    st: &mut State<N>,
    rec: &mut R,
    emit: &mut E,
) {
    let (l, r) = if e2[0] < e1[0] { (e2, e1) } else { (e1, e2) };
    // The variables are kept up to date only while a step may still show them.
    let keep = rec.keeps_steps();
    if keep {
        st.span = Some((l, r));
        st.span_dp = None;
        st.span_dp0 = None;
        st.q = None;
        st.pixel = None;
    }
    let row_y = l[1];
    let floats = [l[0], r[0]];
    let ends = span_ends(edges, row_y, [e1[0], e2[0]]);
    let width = screen.width as f64;
    // Exactly: the first pixel in, and the first one out, clipped to the screen (§1.8).
    let start = ends[0].0.max(0.0);
    let end = ends[1].0.min(width);
    let decided = if keep {
        let end = |k: usize| (ends[k].1, floats[k], ends[k].0);
        span_decisions([end(0), end(1)], row_y, width)
    } else {
        [None; 2]
    };
    let dx = r[0] - l[0];
    if dx == 0.0 && start >= end {
        st.note = Some("an empty span: l_x = r_x");
        rec.step(11, || st.vars());
        st.note = None;
        return;
    }
    // (l_x = r_x in floating point, yet a centre lies exactly between the edges: the span's
    // one pixel takes l's values.)
    let dp = if dx == 0.0 {
        let mut unit = PVec([0.0; N]);
        unit.set(0, 1.0);
        unit
    } else {
        (r - l) / dx
    };
    if keep {
        st.span_dp = Some(dp);
    }
    rec.step(11, || st.vars());
    let dp0 = dp * (start - l[0]);
    if keep {
        st.span_dp0 = Some(dp0);
        st.decided[0] = decided[0];
    }
    rec.step(12, || st.vars());
    st.decided[0] = None;
    let mut q = l + dp0;
    q.set(0, start);
    q.set(1, l[1]);
    if keep {
        st.q = Some(q);
    }
    rec.step(13, || st.vars());
    let y = l[1] as i64;
    if !rec.records_steps() && dp[0] == 1.0 {
        // A recorder that records no steps gets the loop's pixels as one span. With dp_x = 1
        // exactly (dx is finite, so are l_x, r_x and end), q_x runs through the whole numbers
        // start, start + 1, … while below end ≤ width, itself whole: the pixels start..end,
        // all on the screen if row y is.
        if start < end && (0..screen.height).contains(&y) {
            emit.span(rec, y, start as i64, end as i64, &q, &dp);
        }
        return;
    }
    // Where the float r_x would end the span elsewhere, the loop test at that column says so.
    let end_said = decided[1].map(|d| d.exact_result().min(d.float_result()));
    loop {
        let looping = q[0] < end;
        if keep {
            st.looping = Some(looping);
            st.decided[1] = decided[1].filter(|_| end_said == Some(q[0]));
        }
        rec.step(14, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        let x = q[0] as i64;
        if keep {
            st.pixel = Some((x, y));
            st.decided = [None; 2];
        }
        rec.step(15, || st.vars());
        if screen.contains(x, y) {
            emit.pixel(rec, x, y, &q);
        }
        q = q + dp;
        if keep {
            st.q = Some(q);
            // Written: q has moved on, and the steps are no longer about that pixel.
            st.pixel = None;
        }
        rec.step(16, || st.vars());
    }
    st.looping = None;
    st.decided = [None; 2];
}

/// Fills the triangle `p` by Algorithm 1.2 (corrected, with §1.8's clipping). `tag` numbers the
/// triangle in the trace when a lesson draws more than one.
pub fn triangle<R: Recorder>(p: [LinePoint; 3], tag: i64, screen: Screen, rec: &mut R) {
    fill(p, tag, screen, LINE_LABELS, rec, &mut Plot);
}

/// The fragments of triangle `p`, each with its interpolated vector, in the order Algorithm 1.2
/// makes them: exactly the pixels [`triangle`] writes for the same corners, untraced.
pub fn fragments<const N: usize>(p: [PVec<N>; 3], screen: Screen) -> Vec<(i64, i64, PVec<N>)> {
    fragments_of_rows(p, screen, |_| true)
}

/// [`fragments`] on the rows `keep` says yes to: the same fragments there, in the same order,
/// and the other rows' spans skipped without a walk (a part of a full view wants few rows).
pub fn fragments_of_rows<const N: usize>(
    p: [PVec<N>; 3],
    screen: Screen,
    keep: impl Fn(i64) -> bool,
) -> Vec<(i64, i64, PVec<N>)> {
    let mut out = Vec::new();
    fill(p, 0, screen, &[], &mut (), &mut Collect(&mut out, keep));
    out
}

/// Algorithm 1.2 over any vector whose first two components are x and y; `emit` receives
/// each fragment on the screen (or span of them), `labels` names the components in the trace.
fn fill<const N: usize, R: Recorder, E: Emit<N, R>>(
    p: [PVec<N>; 3],
    tag: i64,
    screen: Screen,
    labels: &'static [&'static str],
    rec: &mut R,
    emit: &mut E,
) {
    let mut st = State::new(labels, tag);
    // Line 1: sort by y (the booklet only asserts the order).
    let mut sorted = p;
    sorted.sort_by(|a, b| a[1].total_cmp(&b[1]));
    st.sorted = Some(sorted);
    if !sorted.iter().all(PVec::is_finite) {
        st.note = Some("a vertex is not a finite number: nothing to draw");
        rec.step(1, || st.vars());
        return;
    }
    rec.step(1, || st.vars());
    let [pb, pm, pt] = sorted;
    let height = screen.height as f64;

    // Lines 2–3: the lower edge (pb, pm) and the long edge (pb, pt).
    let lower = edge_start(&pb, &pm);
    st.edges[0] = lower;
    if lower.is_none() {
        st.note = Some("flat bottom: pb_y = pm_y, no (pb, pm) edge; lines 4–6 are skipped");
    }
    rec.step(2, || st.vars());
    let Some((dqc, mut qc)) = edge_start(&pb, &pt) else {
        st.note = Some("pb_y = pt_y: a triangle with no height has no pixels");
        rec.step(3, || st.vars());
        return;
    };
    st.edges[1] = Some((dqc, qc));
    rec.step(3, || st.vars());
    st.note = None;

    if let Some((dqa, mut qa)) = lower {
        let end = pm[1].min(height);
        loop {
            let looping = qa[1] < end;
            if rec.keeps_steps() {
                st.looping = Some(looping);
            }
            rec.step(4, || st.vars());
            if !looping || rec.is_full() {
                break;
            }
            rec.step(5, || st.vars());
            let edges = [edge_yx(&pb, &pm), edge_yx(&pb, &pt)];
            span((qa, qc), edges, screen, &mut st, rec, emit);
            qa = qa + dqa;
            qc = qc + dqc;
            if rec.keeps_steps() {
                st.span = None;
                st.edges[0] = Some((dqa, qa));
                st.edges[1] = Some((dqc, qc));
                st.pixel = None;
            }
            rec.step(6, || st.vars());
        }
    }

    // Line 7: the upper edge (pm, pt). The lower edge's qa and dqa are done with.
    st.edges[0] = None;
    let Some((dqe, mut qe)) = edge_start(&pm, &pt) else {
        st.note = Some("flat top: pm_y = pt_y, no (pm, pt) edge; lines 8–10 are skipped");
        st.looping = None;
        rec.step(7, || st.vars());
        return;
    };
    st.edges[2] = Some((dqe, qe));
    st.looping = None;
    rec.step(7, || st.vars());
    let end = pt[1].min(height);
    loop {
        let looping = qe[1] < end;
        if rec.keeps_steps() {
            st.looping = Some(looping);
        }
        rec.step(8, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        rec.step(9, || st.vars());
        let edges = [edge_yx(&pm, &pt), edge_yx(&pb, &pt)];
        span((qe, qc), edges, screen, &mut st, rec, emit);
        qe = qe + dqe;
        qc = qc + dqc;
        if rec.keeps_steps() {
            st.span = None;
            st.edges[2] = Some((dqe, qe));
            st.edges[1] = Some((dqc, qc));
            st.pixel = None;
        }
        rec.step(10, || st.vars());
    }
}
