//! DDA grid walking, §1.4.2: every pixel the segment passes through.
//!
//! The booklet replaces line 16 of Algorithm 1.1: at each column it finds where the line crosses
//! the row boundary `⌊q_j⌋ + ½`, `offset = (½ − q_j + ⌊q_j⌋) / dq_j` from the column centre, and
//! plots both `⌊q_j⌋` and `⌈q_j⌉` when `|offset| < ½`, else `round(q_j)`.
//!
//! As printed that is right for the *infinite* line in the columns it visits, and wrong for the
//! segment (ERRATA row 5):
//! - it visits the columns `⌈p1_i⌉ … < p2_i`, so the part columns at either end, which hold the
//!   end points, are never visited;
//! - in the first and last visited column the crossing can lie beyond the end point, so it
//!   reports a pixel that only the line's extension enters.
//!
//! This version is corrected: it starts in the column holding `p1` (`round(p1_i)`), runs while
//! `q_i < p2_i + ½`, and in each column looks only at the segment's part `[lo, hi)` of it, writing
//! the rows that part passes through. The result is exactly the set of pixels whose half-open
//! square holds a point of the half-open segment `[p1, p2)` — the larger-`i` end excluded, as in
//! §1.4.1 — clipped to the screen.
//!
//! ```text
//! (0, 0) → (4, 1): the corrected walk      the booklet's walk misses column 4
//!   1 . . # # #                              1 . . # # .
//!   0 # # # . .                              0 # # # . .
//!     0 1 2 3 4                                0 1 2 3 4
//! ```

use super::dda_line::{setup, start_at, LineState};
use super::exact::{decision, last_below, round_at};
use super::{round_half_up, to_pixel, Screen};
use crate::trace::{fragment, Decision, LinePoint, Recorder, Rule};

/// Words for which rows a column's plot line wrote.
const BOTH: &str = "⌊q_j⌋ and ⌈q_j⌉";
const ROUND: &str = "round(q_j)";
const OTHER: &str = "the segment's one row here (q_j itself is on the extension)";

/// The rows, first to last, that the values `j_lo + s·dq_j` for `s` in `[0, hi − lo)` fall in,
/// with half-open rows `[Y − ½, Y + ½)`, as the floats `j_lo`, `j_hi` give them.
fn rows_covered(j_lo: f64, j_hi: f64, dq_j: f64) -> (f64, f64) {
    if dq_j >= 0.0 {
        // [j_lo, j_hi): from the row holding j_lo to the row holding values just below j_hi.
        let first = round_half_up(j_lo);
        (first, ((j_hi + 0.5).ceil() - 1.0).max(first))
    } else {
        // (j_hi, j_lo]: from the row holding values just above j_hi to the row holding j_lo.
        (round_half_up(j_hi), round_half_up(j_lo))
    }
}

/// [`rows_covered`] decided exactly for the segment on `line` (its ends as `(i, j)`) between
/// `i = lo` and `i = hi`, refining the float rows `float`; with the decisions the floats would
/// have made otherwise, for the first and the last row.
fn rows_exactly(
    line: ([f64; 2], [f64; 2]),
    (lo, hi): (f64, f64),
    (j_lo, j_hi): (f64, f64),
    dq_j: f64,
    float: (f64, f64),
) -> ((f64, f64), [Option<Decision>; 2]) {
    let (a, b) = line;
    if dq_j >= 0.0 {
        let first = round_at(a, b, lo, float.0);
        let last = last_below(a, b, hi, ((j_hi + 0.5).ceil() - 1.0).max(first)).max(first);
        let d0 = decision(Rule::Round, (a, b, lo), j_lo, first, float.0);
        // A flat segment's last row is its first (the max above), whatever j_hi's rounding.
        let d1 = if dq_j > 0.0 {
            decision(Rule::Last, (a, b, hi), j_hi, last, float.1)
        } else {
            None
        };
        ((first, last), [d0, d1])
    } else {
        let first = round_at(a, b, hi, float.0);
        let last = round_at(a, b, lo, float.1);
        let d0 = decision(Rule::Round, (a, b, lo), j_lo, last, float.1);
        let d1 = decision(Rule::Round, (a, b, hi), j_hi, first, float.0);
        ((first, last), [d0, d1])
    }
}

/// Walks the grid along the segment `p1 → p2`: §1.4.2, corrected, with §1.8's clipping.
pub fn grid_walk<R: Recorder>(p1: LinePoint, p2: LinePoint, screen: Screen, rec: &mut R) {
    let mut st = LineState::default();
    let Some(ax) = setup(p1, p2, &mut st, rec) else {
        return;
    };
    let (i, j) = (ax.i, ax.j);
    let (p1_i, p2_i) = (ax.p1[i], ax.p2[i]);

    // Line 12, corrected: start in the column that holds p1 (the booklet starts at ⌈p1_i⌉),
    // and per §1.8 no further left than the screen's first column.
    let mut q = start_at(&ax, round_half_up(p1_i).max(0.0), &mut st, rec);

    // Line 14, corrected: also visit the column that holds p2 (the booklet stops at p2_i).
    let end = (p2_i + 0.5).min(screen.size(i) as f64);
    let dq_j = ax.dp[j];
    loop {
        let looping = q[i] < end;
        st.looping = Some(looping);
        st.pixels = None;
        st.written = None;
        rec.step(14, || st.vars());
        if !looping || rec.is_full() {
            break;
        }

        // Line 15: the booklet's crossing offset (infinite when dq_j = 0: no crossing).
        let q_i = q[i];
        let offset = (0.5 - q[j] + q[j].floor()) / dq_j;
        st.offset = Some(offset);
        st.booklet_two = Some(offset.abs() < 0.5);
        st.rows = None;
        rec.step(15, || st.vars());

        // Line 16, corrected: the part of this column the segment covers.
        let lo = (q_i - 0.5).max(p1_i);
        let hi = (q_i + 0.5).min(p2_i);
        st.lo_hi = Some((lo, hi));
        rec.step(16, || st.vars());

        // Line 17: does that part reach two rows?
        // The rows are decided exactly for the segment (the floats j_lo, j_hi carry q_j's
        // round-off, and a segment through a pixel corner lies exactly on a half).
        let j_lo = q[j] + (lo - q_i) * dq_j;
        let j_hi = q[j] + (hi - q_i) * dq_j;
        let float_rows = rows_covered(j_lo, j_hi, dq_j);
        let line = ([ax.p1[i], ax.p1[j]], [ax.p2[i], ax.p2[j]]);
        let ((first, last), mut decided) =
            rows_exactly(line, (lo, hi), (j_lo, j_hi), dq_j, float_rows);
        let column = to_pixel(q_i);
        let pixel = |row: f64| {
            let r = to_pixel(row);
            if i == 0 {
                (column, r)
            } else {
                (r, column)
            }
        };
        // The pixel each decision is about: the row at that end that one side reaches and
        // the other does not (d0 decides the end at lo, d1 the end at hi).
        let lo_is_first = dq_j >= 0.0;
        for (d, low_row) in decided.iter_mut().zip([lo_is_first, !lo_is_first]) {
            let Some(d) = d.as_mut().filter(|d| d.differs()) else {
                continue;
            };
            let (e, f) = (d.exact_result(), d.float_result());
            let r = if low_row { e.min(f) } else { e.max(f) };
            if (first..=last).contains(&r) {
                d.exact_pixel = Some(pixel(r));
            } else {
                d.float_pixel = Some(pixel(r));
            }
        }
        let two = last > first;
        st.rows_exact = decided;
        rec.step(17, || st.vars());
        st.rows_exact = [None; 2];

        let mut written = Vec::with_capacity(2);
        let mut row = first;
        while row <= last && written.len() < 3 {
            written.push(pixel(row));
            row += 1.0;
        }
        let on_screen: Vec<bool> = written
            .iter()
            .map(|&(x, y)| screen.contains(x, y))
            .collect();
        let rows = if two {
            BOTH
        } else if first == round_at(line.0, line.1, q_i, round_half_up(q[j])) {
            ROUND
        } else {
            OTHER
        };
        let written_words = |on: &[bool]| match (on.iter().all(|&b| b), on.iter().any(|&b| b)) {
            (true, _) => "yes",
            (false, true) => "partly: one pixel is off the screen (§1.8)",
            (false, false) => "no: off the screen (§1.8)",
        };
        st.rows = Some(rows);
        if two {
            // Lines 18 and 19: ⌊q⌋ then ⌈q⌉ (q_i is whole, so they differ in j only), a step each.
            for (line, (&(x, y), on)) in (18..).zip(written.iter().zip(on_screen)) {
                st.pixels = Some(vec![(x, y)]);
                st.written = Some(written_words(&[on]));
                rec.step(line, || st.vars());
                if on {
                    rec.plot(fragment(x, y, &q));
                }
            }
        } else {
            // Line 20 (else), then line 21: the one row.
            st.rows = None;
            st.written = None;
            rec.step(20, || st.vars());
            st.rows = Some(rows);
            st.written = Some(written_words(&on_screen));
            st.pixels = Some(written.clone());
            rec.step(21, || st.vars());
            for (&(x, y), on) in written.iter().zip(on_screen) {
                if on {
                    rec.plot(fragment(x, y, &q));
                }
            }
        }

        // Line 22: q moves on, and the steps are no longer about the pixels just written.
        q = q + ax.dp;
        st.q = Some(q);
        st.pixels = None;
        st.written = None;
        st.offset = None;
        st.booklet_two = None;
        st.lo_hi = None;
        rec.step(22, || st.vars());
    }
}
