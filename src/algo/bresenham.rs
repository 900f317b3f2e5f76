//! The integer-only DDA ("Bresenham"), §1.6.4: the DDA line without floating point.
//!
//! On integer end points every `q_j` the DDA visits is a fraction with denominator `Δ` (the
//! major axis's length), so it is kept as `q_j = a + b/Δ` with whole `a` and `0 ≤ b < Δ`
//! (the booklet's garbled "x = a b/Δy", ERRATA 14). The pixel is `round(q_j) = a + [2b ≥ Δ]`,
//! exactly what the float DDA computes when round-off does not get in its way.
//!
//! The booklet writes it for a line stepping in y (`Δy` major, `Δx` minor); a mostly horizontal
//! line swaps the roles, as in Algorithm 1.1. Its two increments, both run here:
//! - [`Variant::Divide`] (listing 1): with `i = Δx div Δy` and `r = Δx mod Δy` once at the start,
//!   each row adds `r` to `b` and `i` to `a`, then carries once. It needs floor division, so
//!   that `0 ≤ r < Δy` also when `Δx < 0`; C's truncating `/` and `%` break it (ERRATA 15).
//! - [`Variant::NoDivide`] (listing 2): each row adds `Δx` to `b` and carries as often as
//!   needed. The booklet prints "a = a + Δx", which is wrong; and a falling line also needs a
//!   borrow loop (ERRATA 16). Both are corrected here.
//!
//! §1.8: the walk starts at the first on-screen row (one division to find `a` and `b` there) and
//! stops at the screen's edge. Like Algorithm 1.1 it leaves out the end with the larger `i`.

use super::Screen;
use crate::trace::{Fragment, PushSome, Recorder, Value, Var};

/// Which increment the walk uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// Listing 1: quotient and remainder found once, one carry per step.
    Divide,
    /// Listing 2, corrected: add `Δx`, carry (or borrow) until `0 ≤ b < Δy`.
    NoDivide,
}

impl Variant {
    /// The variant's name, as in `--set variant=…`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Divide => "divide",
            Self::NoDivide => "no-divide",
        }
    }
}

/// The largest coordinate magnitude accepted; it keeps every product inside i64.
pub const MAX_COORD: i64 = 1 << 24;

/// The colour the integer DDA writes.
pub const RGB: [f64; 3] = [0.0, 0.447, 0.698];

#[derive(Default)]
struct State {
    major: Option<&'static str>,
    deltas: Option<(i64, i64)>,
    quot_rem: Option<(i64, i64)>,
    row: Option<i64>,
    ab: Option<(i64, i64)>,
    looping: Option<bool>,
    carry: Option<bool>,
    pixel: Option<(i64, i64)>,
    float: Option<(f64, i64)>,
    stop: Option<&'static str>,
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(14);
        v.push_some("steps in", self.major, Value::Text);
        if let Some((dmaj, dmin)) = self.deltas {
            v.push(("Δy (major)", Value::Int(dmaj)));
            v.push(("Δx (minor)", Value::Int(dmin)));
        }
        if let Some((i, r)) = self.quot_rem {
            v.push(("i = Δx div Δy", Value::Int(i)));
            v.push(("r = Δx mod Δy", Value::Int(r)));
        }
        v.push_some("y (major)", self.row, Value::Int);
        if let Some((a, b)) = self.ab {
            v.push(("a", Value::Int(a)));
            v.push(("b", Value::Int(b)));
        }
        v.push_some("loop goes on", self.looping, Value::Bool);
        v.push_some("b ≥ Δy", self.carry, Value::Bool);
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        if let Some((qj, px)) = self.float {
            v.push(("float DDA q_j", Value::Num(qj)));
            v.push(("float DDA pixel j", Value::Int(px)));
        }
        v.push_some("stopped", self.stop, Value::Text);
        v
    }
}

/// Draws the line between integer points `p1` and `p2` with integers only (§1.6.4).
///
/// Writes the same pixels as the DDA of Algorithm 1.1 computed in exact arithmetic; coordinates
/// are clamped to `±MAX_COORD`.
pub fn bresenham<R: Recorder>(
    p1: (i64, i64),
    p2: (i64, i64),
    variant: Variant,
    screen: Screen,
    rec: &mut R,
) {
    let clamp = |p: (i64, i64)| {
        (
            p.0.clamp(-MAX_COORD, MAX_COORD),
            p.1.clamp(-MAX_COORD, MAX_COORD),
        )
    };
    let (mut p1, mut p2) = (clamp(p1), clamp(p2));
    let mut st = State::default();

    // Line 1: which axis is major (the booklet's "y"), as in Algorithm 1.1.
    let steps_in_x = (p2.0 - p1.0).abs() > (p2.1 - p1.1).abs();
    let (i_axis, j_axis) = if steps_in_x { (0, 1) } else { (1, 0) };
    let get = |p: (i64, i64), k: usize| if k == 0 { p.0 } else { p.1 };
    st.major = Some(if steps_in_x {
        "x (the roles of x and y swap)"
    } else {
        "y"
    });
    rec.step(1, || st.vars());

    // Line 2: order the ends so that Δy > 0.
    if get(p2, i_axis) < get(p1, i_axis) {
        std::mem::swap(&mut p1, &mut p2);
    }
    let dmaj = get(p2, i_axis) - get(p1, i_axis);
    let dmin = get(p2, j_axis) - get(p1, j_axis);
    st.deltas = Some((dmaj, dmin));
    rec.step(2, || st.vars());
    if dmaj == 0 {
        st.stop = Some("Δy = 0: a zero-length line has no pixels");
        rec.step(2, || st.vars());
        return;
    }

    // Line 3 (listing 1 only): quotient and remainder, by floor division.
    let (quot, rem) = (dmin.div_euclid(dmaj), dmin.rem_euclid(dmaj));
    if variant == Variant::Divide {
        st.quot_rem = Some((quot, rem));
        rec.step(3, || st.vars());
    }

    // Line 4, with §1.8: start at the first on-screen row. There q_j = p1_j + k·Δx/Δy with
    // k = rows skipped, which one floor division splits into a and b.
    let first = get(p1, i_axis).max(0);
    let skipped = first - get(p1, i_axis);
    let num = skipped * dmin;
    let mut y = first;
    let mut a = get(p1, j_axis) + num.div_euclid(dmaj);
    let mut b = num.rem_euclid(dmaj);
    st.row = Some(y);
    st.ab = Some((a, b));
    rec.step(4, || st.vars());

    let end = get(p2, i_axis).min(screen.size(i_axis));
    // The float DDA beside it, as Algorithm 1.1 computes it (q_j += dp_j), for comparison.
    let dp_j = dmin as f64 / dmaj as f64;
    let mut q_j = get(p1, j_axis) as f64 + skipped as f64 * dp_j;
    loop {
        let looping = y < end;
        st.looping = Some(looping);
        st.carry = None;
        rec.step(5, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        // Line 6: round(a + b/Δy) = a + [2b ≥ Δy].
        let j = a + i64::from(2 * b >= dmaj);
        let (x_px, y_px) = if i_axis == 1 { (j, y) } else { (y, j) };
        st.pixel = Some((x_px, y_px));
        st.float = Some((q_j, (q_j + 0.5).floor() as i64));
        rec.step(6, || st.vars());
        if screen.contains(x_px, y_px) {
            rec.plot(Fragment {
                x: x_px,
                y: y_px,
                rgba: [RGB[0], RGB[1], RGB[2], 1.0],
            });
        }
        y += 1;
        q_j += dp_j;
        st.row = Some(y);
        st.pixel = None;
        st.float = Some((q_j, (q_j + 0.5).floor() as i64));
        rec.step(7, || st.vars());
        match variant {
            Variant::Divide => {
                b += rem;
                st.ab = Some((a, b));
                rec.step(8, || st.vars());
                a += quot;
                st.ab = Some((a, b));
                rec.step(9, || st.vars());
                let carry = b >= dmaj;
                st.carry = Some(carry);
                rec.step(10, || st.vars());
                if carry {
                    a += 1;
                    st.ab = Some((a, b));
                    rec.step(11, || st.vars());
                    b -= dmaj;
                    st.ab = Some((a, b));
                    rec.step(12, || st.vars());
                }
            }
            Variant::NoDivide => {
                b += dmin;
                st.ab = Some((a, b));
                rec.step(8, || st.vars());
                // |Δx| ≤ Δy, so each loop runs at most once per row.
                while b >= dmaj {
                    st.carry = Some(true);
                    rec.step(9, || st.vars());
                    a += 1;
                    b -= dmaj;
                    st.ab = Some((a, b));
                    rec.step(10, || st.vars());
                }
                st.carry = Some(false);
                rec.step(9, || st.vars());
                while b < 0 {
                    rec.step(11, || st.vars());
                    a -= 1;
                    b += dmaj;
                    st.ab = Some((a, b));
                    rec.step(12, || st.vars());
                }
                rec.step(11, || st.vars());
            }
        }
        debug_assert!((0..dmaj).contains(&b), "b stays in [0, Δy)");
    }
}
