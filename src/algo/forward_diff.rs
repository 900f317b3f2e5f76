//! Plotting a cubic by forward differences, §1.6.2: a DDA for polynomials.
//!
//! For a polynomial of degree n the n-th differences are constant, so `y = ax³ + bx² + cx + d`
//! can be stepped along x with three additions per column and no multiplication: keep `y0`, its
//! first difference `y′0`, second `y″0` and third `y‴0 = 6a`, and add each into the one above.
//!
//! - Line 4 of the booklet's listing reads "y‴0 = y″i+1 − y″i"; the index is y″1 − y″0
//!   (ERRATA 11). The update order (y0 first, y‴ last) is right.
//! - It plots one pixel per column, `(x, round(y0))`, so the curve has gaps wherever |y′| > 1;
//!   that is the algorithm, not a bug, and the lesson says so.
//! - §1.8: the table starts at the first on-screen column (line 1 evaluates the cubic directly
//!   there) and stops at the screen's edge.

use super::{round_half_up, to_pixel, Screen};
use crate::trace::{Fragment, PushSome, Recorder, Value, Var};

/// The cubic `a x³ + b x² + c x + d`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cubic {
    /// The x³ coefficient.
    pub a: f64,
    /// The x² coefficient.
    pub b: f64,
    /// The x coefficient.
    pub c: f64,
    /// The constant.
    pub d: f64,
}

impl Cubic {
    /// The cubic evaluated directly (Horner's rule), for comparison.
    pub fn at(&self, x: f64) -> f64 {
        ((self.a * x + self.b) * x + self.c) * x + self.d
    }
}

/// The colour the curve is plotted in.
pub const RGB: [f64; 3] = [0.8, 0.475, 0.655];

#[derive(Default)]
struct State {
    table: [Option<f64>; 4],
    x: Option<i64>,
    looping: Option<bool>,
    direct: Option<f64>,
    pixel: Option<(i64, i64)>,
    /// y0 when it lies within [`crate::trace::TIE`] of a half as line 7 rounds it.
    tie: Option<f64>,
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(8);
        for (value, name) in self.table.iter().zip(["y0", "y′0", "y″0", "y‴0"]) {
            if let Some(value) = value {
                v.push((name, Value::Num(*value)));
            }
        }
        v.push_some("x", self.x, Value::Int);
        v.push_some("x < xe", self.looping, Value::Bool);
        v.push_some("direct a x³ + b x² + c x + d", self.direct, Value::Num);
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.extend(
            self.tie
                .and_then(|t| crate::trace::tie_var("y0 near a half", t)),
        );
        v
    }
}

/// Plots `cubic` at the whole columns `xs ≤ x < xe` (clipped to the screen) by forward
/// differences.
pub fn forward_diff<R: Recorder>(cubic: Cubic, xs: i64, xe: i64, screen: Screen, rec: &mut R) {
    let mut st = State::default();
    // Within the screen (a start anywhere in i64 must not overflow xs + 3 below).
    let xs = xs.clamp(0, screen.width);
    let xe = xe.min(screen.width);
    // Lines 1–4: the first four values, their differences, and the constant third difference.
    let y: [f64; 4] = std::array::from_fn(|i| cubic.at((xs + i as i64) as f64));
    let mut y0 = y[0];
    st.table[0] = Some(y0);
    rec.step(1, || st.vars());
    let d1: [f64; 3] = std::array::from_fn(|i| y[i + 1] - y[i]);
    let mut y1 = d1[0];
    st.table[1] = Some(y1);
    rec.step(2, || st.vars());
    let d2: [f64; 2] = std::array::from_fn(|i| d1[i + 1] - d1[i]);
    let mut y2 = d2[0];
    st.table[2] = Some(y2);
    rec.step(3, || st.vars());
    let y3 = d2[1] - d2[0];
    st.table[3] = Some(y3);
    rec.step(4, || st.vars());
    let mut x = xs;
    st.x = Some(x);
    rec.step(5, || st.vars());
    loop {
        let looping = x < xe;
        st.looping = Some(looping);
        rec.step(6, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        let row = to_pixel(round_half_up(y0));
        st.pixel = Some((x, row));
        st.direct = Some(cubic.at(x as f64));
        st.tie = Some(y0).filter(|&v| crate::trace::near_tie(v));
        rec.step(7, || st.vars());
        if screen.contains(x, row) {
            rec.plot(Fragment {
                x,
                y: row,
                rgba: [RGB[0], RGB[1], RGB[2], 1.0],
            });
        }
        x += 1;
        st.x = Some(x);
        st.pixel = None;
        st.direct = None;
        st.tie = None;
        rec.step(8, || st.vars());
        y0 += y1;
        st.table[0] = Some(y0);
        rec.step(9, || st.vars());
        y1 += y2;
        st.table[1] = Some(y1);
        rec.step(10, || st.vars());
        y2 += y3;
        st.table[2] = Some(y2);
        rec.step(11, || st.vars());
    }
}
