//! Exact decisions for the rasterizers (DESIGN: exact decisions, shown floats).
//!
//! Every f64 is an exact binary fraction, so the line through two f64 points is exact too, and
//! each of the rasterizers' decisions (is this pixel centre right of the left edge? does the
//! line at this column lie below the half `m + ½`?) is the sign of a 2 × 2 determinant of the
//! inputs: Shewchuk's adaptive `orient2d` (the `robust` crate) gives that sign exactly, at float
//! speed away from a tie. The listings' own arithmetic (`q ⇐ q + dp`, an edge's x stepped row
//! by row) accumulates round-off and can land on the wrong side of a half or a whole number
//! when the exact value lies on it, which whole-number inputs make common.
//!
//! The functions here take a line by two points given as `(i, j)`: `i` the axis the caller
//! steps along (x for a DDA in columns, y for a triangle's edges), `j` the other. Each refines a
//! float guess (the listing's own decision) to the exact answer by a step or two; where the
//! inputs are too large for the predicate (an overflowing product), or the guess is not a
//! usable number, the guess is kept.
//!
//! ```text
//! (11, 33) → (8, 19) steps in y: at y = 26, x = 11 − 3·7/14 = 9.5 exactly, so ⌊x + ½⌋ = 10;
//! q_x accumulated as 11 − 3/14 − 3/14 − … is 9.4999999999999982, which rounds to 9.
//! ```

use std::cmp::Ordering;

use robust::Coord;

use crate::trace::{Decision, Rule};

/// Beyond this magnitude a guess is left as it is: whole numbers and halves near it are no
/// longer all f64s.
const LARGEST: f64 = 4_503_599_627_370_496.0; // 2⁵²

/// `orient(a, b, c) = (a − c) × (b − c)`, twice the signed area of the triangle `a, b, c`:
/// positive when `a, b, c` turn counter-clockwise (y up), negative clockwise, and exactly 0
/// when the three points are on one line. The sign is exact for the `f64` values given, as long
/// as no product overflows or underflows (coordinates of magnitude below 1e150, and 0 or above
/// 1e−100); the value is the true one to within a few units in the last place.
///
/// Shewchuk's adaptive filter (georust's `robust`): the rounded determinant, unless it lies
/// within its error bound of 0; then more terms of the exact expansion, as many as the sign needs.
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let coord = |p: [f64; 2]| Coord { x: p[0], y: p[1] };
    robust::orient2d(coord(a), coord(b), coord(c))
}

/// Whether the float `v`, computed from the line `a → b` by the listing's sums, lies so far from
/// every `k + offset` (a half for `offset = ½`, a whole number for 0) that round-off cannot have
/// carried it across one: then the float decision is the exact one, and the predicate is not
/// needed. The margin, 10⁻⁶ of the inputs' magnitude, is millions of times the round-off that
/// even a million steps of `q ⇐ q + dp` accumulate (about 10⁻¹⁶ of it a step).
#[inline]
pub fn clear_of(v: f64, offset: f64, (a, b): ([f64; 2], [f64; 2])) -> bool {
    let scale = 1.0_f64
        .max(a[0].abs())
        .max(a[1].abs())
        .max(b[0].abs())
        .max(b[1].abs())
        .max(v.abs());
    let d = v - offset;
    let frac = d - d.floor();
    let margin = 1e-6 * scale;
    v.is_finite() && margin < 0.25 && frac > margin && frac < 1.0 - margin
}

/// The line through `a` and `b` (as `(i, j)`, `a_i ≠ b_i`) at `i = c`, against `j = h`: `Less`
/// when the line passes below `h` there. `None` when the predicate cannot say (non-finite
/// inputs, or products beyond f64's range).
pub fn line_vs(a: [f64; 2], b: [f64; 2], c: f64, h: f64) -> Option<Ordering> {
    if a[0] == b[0] {
        return None;
    }
    let o = orient2d(a, b, [c, h]);
    if !o.is_finite() {
        return None;
    }
    // o > 0: (c, h) lies left of a → b, which is above the line when a → b runs towards +i.
    let above = if a[0] < b[0] { o > 0.0 } else { o < 0.0 };
    Some(if o == 0.0 {
        Ordering::Equal
    } else if above {
        Ordering::Less
    } else {
        Ordering::Greater
    })
}

/// Refines `guess` to the whole number `m` with `lo(m) ≤ j(c) < hi(m)` in the sense `holds`
/// decides: `below(m)` says the line lies on the low side of `m`'s range (so `m` must fall),
/// `above(m)` on the high side (so `m` must rise).
fn settle(
    guess: f64,
    below: impl Fn(f64) -> Option<bool>,
    above: impl Fn(f64) -> Option<bool>,
) -> f64 {
    if guess.is_nan() || guess.abs() >= LARGEST {
        return guess;
    }
    let mut m = guess;
    // The guess is the listing's own decision, off by one at most; a few steps bound the walk.
    for _ in 0..8 {
        match (below(m), above(m)) {
            (Some(true), _) => m -= 1.0,
            (Some(false), Some(true)) => m += 1.0,
            (Some(false), Some(false)) => return m,
            _ => return guess,
        }
    }
    guess
}

/// `⌊j(c) + ½⌋` exactly: the `m` whose half-open `[m − ½, m + ½)` holds the line's `j` at
/// `i = c`. `guess` is the float rounding.
pub fn round_at(a: [f64; 2], b: [f64; 2], c: f64, guess: f64) -> f64 {
    settle(
        guess,
        |m| line_vs(a, b, c, m - 0.5).map(|o| o == Ordering::Less),
        |m| line_vs(a, b, c, m + 0.5).map(|o| o != Ordering::Less),
    )
}

/// `⌈j(c)⌉` exactly: the least whole `m` with `m ≥ j(c)`. `guess` is the float ceiling.
pub fn ceil_at(a: [f64; 2], b: [f64; 2], c: f64, guess: f64) -> f64 {
    settle(
        guess,
        |m| line_vs(a, b, c, m - 1.0).map(|o| o != Ordering::Greater),
        |m| line_vs(a, b, c, m).map(|o| o == Ordering::Greater),
    )
}

/// The largest whole `m` with `m − ½ < j(c)` exactly: the last row whose half-open square holds
/// values just below `j(c)` (`⌈j(c) + ½⌉ − 1`). `guess` is the float value of it.
pub fn last_below(a: [f64; 2], b: [f64; 2], c: f64, guess: f64) -> f64 {
    settle(
        guess,
        |m| line_vs(a, b, c, m - 0.5).map(|o| o != Ordering::Greater),
        |m| line_vs(a, b, c, m + 0.5).map(|o| o == Ordering::Greater),
    )
}

/// Where the exact `j(c)` lies against `boundary` (for a [`crate::trace::Decision`]); `Equal`
/// when the predicate cannot say.
pub fn side(a: [f64; 2], b: [f64; 2], c: f64, boundary: f64) -> Ordering {
    line_vs(a, b, c, boundary).unwrap_or(Ordering::Equal)
}

/// The [`Decision`] to record where `rule` turned the line's `j` at `i = c` into the whole
/// number `exact`, and the listing's floating-point value `float` would give `float_result`:
/// `Some` where the two differ, or (for [`Rule::Round`]) where the exact value is a half. The
/// caller names the pixels concerned.
pub fn decision(
    rule: Rule,
    (a, b, c): ([f64; 2], [f64; 2], f64),
    float: f64,
    exact: f64,
    float_result: f64,
) -> Option<Decision> {
    let half = matches!(rule, Rule::Round | Rule::Last);
    let boundary = if exact != float_result {
        exact.min(float_result) + if half { 0.5 } else { 0.0 }
    } else if rule == Rule::Round && side(a, b, c, exact - 0.5) == Ordering::Equal {
        exact - 0.5
    } else {
        return None;
    };
    Some(Decision {
        rule,
        float,
        boundary,
        exact: side(a, b, c, boundary),
        exact_pixel: None,
        float_pixel: None,
    })
}

/// A span's two ends on row `y`, each as the edge it lies on (its ends as `(y, x)`), the
/// listing's float x there, and `⌈x⌉` decided exactly ([`ceil_at`]): the start first.
pub type SpanEnd = (([f64; 2], [f64; 2]), f64, f64);

/// The decisions a span's float ends would have made otherwise on row `y` (start: the first
/// pixel in, [`Rule::Start`]; end: the first one out, [`Rule::End`]), both clipped to the
/// columns `0..width`, each with the pixel it is about: for the triangle and polygon fills.
pub fn span_decisions(ends: [SpanEnd; 2], y: f64, width: f64) -> [Option<Decision>; 2] {
    let clip = |v: f64| v.clamp(0.0, width);
    let exact = [clip(ends[0].2), clip(ends[1].2)];
    [(Rule::Start, 0), (Rule::End, 1)].map(|(rule, k)| {
        let ((a, b), x_float, _) = ends[k];
        let float = clip(x_float.ceil());
        let mut d = decision(rule, (a, b, y), x_float, exact[k], float)?;
        let x = exact[k].min(float);
        let pixel = Some((x as i64, y as i64));
        if exact[0] <= x && x < exact[1] {
            d.exact_pixel = pixel;
        } else {
            d.float_pixel = pixel;
        }
        Some(d)
    })
}

/// The pixel at `(i, j) = (q_i, m)` in `(x, y)` order, for stepping axis `i` (0 = x, 1 = y).
fn pixel_at(i: usize, q_i: f64, m: f64) -> (i64, i64) {
    let (x, y) = if i == 0 { (q_i, m) } else { (m, q_i) };
    (super::to_pixel(x), super::to_pixel(y))
}

/// A DDA's plot line, `(q_i, round(q_j))` with `q_i` whole, the rounding decided exactly for
/// the line through `ends` (as `(i, j)`, for stepping axis `i`): the pixel, and the
/// [`Decision`] to record where the float `q_j` would have rounded the other way or the exact
/// value is a half (built only when `record` asks: a recorder that keeps no steps needs none).
#[inline]
pub fn dda_pixel(
    ends: ([f64; 2], [f64; 2]),
    i: usize,
    (q_i, q_j): (f64, f64),
    record: bool,
) -> ((i64, i64), Option<Decision>) {
    let line = (ends.0, ends.1, q_i);
    let float_j = super::round_half_up(q_j);
    if clear_of(q_j, 0.5, ends) {
        return (pixel_at(i, q_i, float_j), None);
    }
    let exact_j = round_at(ends.0, ends.1, q_i, float_j);
    let pixel = pixel_at(i, q_i, exact_j);
    let said = record
        .then(|| decision(Rule::Round, line, q_j, exact_j, float_j))
        .flatten()
        .map(|mut d| {
            if d.differs() {
                d.exact_pixel = Some(pixel);
                d.float_pixel = Some(pixel_at(i, q_i, float_j));
            }
            d
        });
    (pixel, said)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (11, 33) → (8, 19) stepping in y, as (i, j) = (y, x): at y = 26 the line is at x = 9.5.
    const A: [f64; 2] = [19.0, 8.0];
    const B: [f64; 2] = [33.0, 11.0];

    #[test]
    fn a_half_on_the_line_rounds_up_whatever_the_guess() {
        assert_eq!(line_vs(A, B, 26.0, 9.5), Some(Ordering::Equal));
        assert_eq!(round_at(A, B, 26.0, 9.0), 10.0);
        assert_eq!(round_at(A, B, 26.0, 10.0), 10.0);
        assert_eq!(round_at(A, B, 26.0, 11.0), 10.0);
        // The same line given the other way round.
        assert_eq!(round_at(B, A, 26.0, 9.0), 10.0);
    }

    #[test]
    fn ceilings_and_last_rows_at_whole_numbers_and_halves() {
        // x = 9.5 at y = 26: ⌈9.5⌉ = 10; the last row below 9.5 is 9.
        assert_eq!(ceil_at(A, B, 26.0, 9.0), 10.0);
        assert_eq!(last_below(A, B, 26.0, 10.0), 9.0);
        // At y = 19 the line is at x = 8 exactly: ⌈8⌉ = 8; the last row below 8 is 8 (7.5 < 8).
        assert_eq!(ceil_at(A, B, 19.0, 9.0), 8.0);
        assert_eq!(last_below(A, B, 19.0, 7.0), 8.0);
    }

    #[test]
    fn what_the_predicate_cannot_decide_keeps_the_guess() {
        // y = x through (0, 0) and (1e300, 1e300) is still decided exactly at x = 5 …
        assert_eq!(round_at([0.0, 0.0], [1e300, 1e300], 5.0, 3.0), 5.0);
        // … but past f64's range the products overflow, and the guess stays.
        assert_eq!(round_at([-1e308, -1e308], [1e308, 1e308], 5.0, 3.0), 3.0);
        assert!(round_at(A, B, 26.0, f64::NAN).is_nan());
        assert_eq!(line_vs(A, A, 1.0, 1.0), None);
    }
}
