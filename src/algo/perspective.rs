//! Perspective-correct (hyperbolic) interpolation along a line, §1.6.1.
//!
//! A point `(x, y, w, r, g, b)` is drawn at the screen position `(x/w, y/w)`. Interpolating its
//! attributes linearly across the screen is wrong in perspective; interpolating
//! `p′ = (x/w, y/w, 1/w, r/w, g/w, b/w)` linearly is right, and at each pixel the attributes
//! are recovered by dividing by the interpolated `1/w` (Blinn's hyperbolic interpolation).
//!
//! - Only the attributes are divided back: the screen coordinates `x/w, y/w` stay as they are
//!   (ERRATA 8).
//! - The booklet's worked example, `(−1, 0, 1, 1, 1, 0) → (3, 0, 3, 1, 0, 1)`, gets every
//!   intermediate value right but prints the middle pixel as `(0, 0, 1, ¾, 0, ¼)`; it is
//!   `(0, 0, 3/2, 1, ¾, ¼)` (ERRATA 9): r is 1 at both ends, so it cannot be ¾.
//!
//! The stepping is Algorithm 1.1's on `p′`, with §1.8's clipping; each fragment gets the
//! perspective-correct colour, and the trace also records the linear colour for comparison.

use super::exact::dda_pixel;
use super::{PVec, Screen};
use crate::trace::{Decision, Fragment, PushSome, Recorder, Value, Var};

/// A homogeneous point with colour: `(x, y, w, r, g, b)`.
pub type HPoint = PVec<6>;

/// The names of `p′`'s components.
pub const PRIME_LABELS: &[&str] = &["x/w", "y/w", "1/w", "r/w", "g/w", "b/w"];
/// The names of a recovered point's components.
pub const LABELS: &[&str] = &["x/w", "y/w", "w", "r", "g", "b"];
/// The names of a colour's components.
const RGB_LABELS: &[&str] = &["r", "g", "b"];

/// `p′ = (x/w, y/w, 1/w, r/w, g/w, b/w)`; `None` unless `w` is positive and finite.
pub fn to_hyperbolic(p: &HPoint) -> Option<HPoint> {
    let w = p[2];
    if !(w > 0.0 && w.is_finite() && p.is_finite()) {
        return None;
    }
    Some(PVec([
        p[0] / w,
        p[1] / w,
        1.0 / w,
        p[3] / w,
        p[4] / w,
        p[5] / w,
    ]))
}

/// Back from `p′`: `(x/w, y/w, w, r, g, b)`, the attributes divided by the interpolated `1/w`.
pub fn from_hyperbolic(q: &HPoint) -> HPoint {
    let w = 1.0 / q[2];
    PVec([q[0], q[1], w, q[3] * w, q[4] * w, q[5] * w])
}

#[derive(Default)]
struct State {
    primes: Option<(HPoint, HPoint)>,
    axis: Option<usize>,
    dp: Option<HPoint>,
    dp0: Option<HPoint>,
    q: Option<HPoint>,
    looping: Option<bool>,
    recovered: Option<HPoint>,
    linear: Option<[f64; 3]>,
    pixel: Option<(i64, i64)>,
    /// Line 8's rounding of q_j, where the exact value is a half or the float would have
    /// rounded the other way ([`crate::algo::exact`]).
    tie: Option<Decision>,
    stop: Option<&'static str>,
}

fn vector<const N: usize>(labels: &'static [&'static str], p: [f64; N]) -> Value {
    Value::Vector {
        labels,
        values: p.into(),
    }
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(12);
        if let Some((a, b)) = &self.primes {
            v.push(("p1′", vector(PRIME_LABELS, a.0)));
            v.push(("p2′", vector(PRIME_LABELS, b.0)));
        }
        v.push_some("i", self.axis, |i| Value::Text(["x", "y"][i]));
        v.push_some("dp", self.dp.as_ref(), |p| vector(PRIME_LABELS, p.0));
        v.push_some("dp0", self.dp0.as_ref(), |p| vector(PRIME_LABELS, p.0));
        v.push_some("q", self.q.as_ref(), |p| vector(PRIME_LABELS, p.0));
        v.push_some("loop goes on", self.looping, Value::Bool);
        v.push_some("recovered", self.recovered.as_ref(), |p| {
            vector(LABELS, p.0)
        });
        v.push_some("linear (wrong) colour", self.linear.as_ref(), |c| {
            vector(RGB_LABELS, *c)
        });
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.push_some("stopped", self.stop, Value::Text);
        v.push_some("q_j, exactly", self.tie, |d| Value::Decided(Box::new(d)));
        v
    }
}

fn fragment(x: i64, y: i64, rgb: [f64; 3]) -> Fragment {
    let c = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    Fragment {
        x,
        y,
        rgba: [c(rgb[0]), c(rgb[1]), c(rgb[2]), 1.0],
    }
}

/// Draws the line `e0 → e1` (homogeneous, `w > 0`) with perspective-correct colours.
pub fn perspective_line<R: Recorder>(e0: HPoint, e1: HPoint, screen: Screen, rec: &mut R) {
    let mut st = State::default();
    // Line 1: into hyperbolic space.
    let (Some(a), Some(b)) = (to_hyperbolic(&e0), to_hyperbolic(&e1)) else {
        st.stop = Some("each end needs finite values and w > 0 (in front of the eye)");
        rec.step(1, || st.vars());
        return;
    };
    st.primes = Some((a, b));
    rec.step(1, || st.vars());

    // Line 2: Algorithm 1.1's lines 1–10 on p′.
    let i = usize::from((b[0] - a[0]).abs() <= (b[1] - a[1]).abs());
    let (p1, p2) = if b[i] < a[i] { (b, a) } else { (a, b) };
    st.primes = Some((p1, p2));
    st.axis = Some(i);
    rec.step(2, || st.vars());
    let delta = p2 - p1;
    if delta[i] == 0.0 {
        st.stop = Some("the ends fall on one screen point: nothing to draw");
        rec.step(3, || st.vars());
        return;
    }
    let dp = delta / delta[i];
    st.dp = Some(dp);
    rec.step(3, || st.vars());
    let start = p1[i].ceil().max(0.0);
    let dp0 = dp * (start - p1[i]);
    st.dp0 = Some(dp0);
    rec.step(4, || st.vars());
    let mut q = p1 + dp0;
    q.set(i, start);
    st.q = Some(q);
    rec.step(5, || st.vars());

    let end = p2[i].min(screen.size(i) as f64);
    let c1 = [e0[3], e0[4], e0[5]];
    let c2 = [e1[3], e1[4], e1[5]];
    let (c_lo, c_hi) = if b[i] < a[i] { (c2, c1) } else { (c1, c2) };
    loop {
        let looping = q[i] < end;
        st.looping = Some(looping);
        rec.step(6, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        // Line 7: back to Euclidean space; the linear colour beside it for comparison.
        let back = from_hyperbolic(&q);
        let t = (q[i] - p1[i]) / delta[i];
        st.recovered = Some(back);
        st.linear = Some(std::array::from_fn(|k| c_lo[k] + t * (c_hi[k] - c_lo[k])));
        rec.step(7, || st.vars());
        // q_i is whole; q_j (x/w or y/w) is rounded exactly for the screen line p1′ → p2′,
        // where the accumulated q_j may have drifted across a half.
        let j = 1 - i;
        let ends = ([p1[i], p1[j]], [p2[i], p2[j]]);
        let ((x, y), said) = dda_pixel(ends, i, (q[i], q[j]), rec.keeps_steps());
        st.pixel = Some((x, y));
        st.tie = said;
        rec.step(8, || st.vars());
        st.tie = None;
        if screen.contains(x, y) {
            rec.plot(fragment(x, y, [back[3], back[4], back[5]]));
        }
        q = q + dp;
        st.q = Some(q);
        st.pixel = None;
        rec.step(9, || st.vars());
    }
}
