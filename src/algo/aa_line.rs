//! An anti-aliased line from the grid walk's offsets: the exercise at the end of §1.4.2.
//!
//! The line is given a thickness of one pixel across its minor axis `j`: a band from
//! `q_j − ½` to `q_j + ½` in every column. A pixel's coverage is the area of the band inside its
//! square, so the coverages of a whole column add up to exactly 1, as the aliased DDA's single
//! pixel does, and the line keeps its brightness at every slope step.
//!
//! The walk is the corrected grid walk's: the same columns, the same part `[lo, hi)` of each
//! column that the segment covers (so the end columns are covered in part). Within a column the
//! band's edges cross a row boundary where the centre line passes a pixel centre `round(q_j)`;
//! that is the grid walk's offset taken for the band's edge instead of the line,
//! `offset = (round(q_j) − q_j) / dq_j`. Either side of that point the coverage of the two rows
//! the band touches is linear along the column, so it is the piece's length times the row's
//! share at the piece's middle: `1 − f` for row `⌊y⌋` and `f` for row `⌊y⌋ + 1`, where
//! `f = y − ⌊y⌋`. Sampling only the column's centre instead gives Xiaolin Wu's weights.
//!
//! ```text
//! (0, 0) → (4, 1): coverage in percent (* marks the pixels the DDA writes)
//!   1    3    25    50*   75*   47
//!   0   47*   75*   50    25     3
//!        0     1     2     3     4
//! ```

use super::dda_line::{setup, start_at, LineState};
use super::{round_half_up, to_pixel, Screen};
use crate::trace::{fragment, LinePoint, Recorder, Value, Var};

/// The coverage of one column.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Where the band's edges cross a row boundary, along `i` from the column's centre
    /// (infinite when the line is parallel to the axis).
    pub offset: f64,
    /// The ends of the pieces the column is split into, along `i`: `lo`, the crossing if it
    /// lies inside, `hi`.
    pub pieces: Vec<f64>,
    /// Each row the band touches (along `j`) with the area of the band in that pixel, rows in
    /// increasing order, zero areas left out.
    pub rows: Vec<(f64, f64)>,
}

/// The band's coverage in the column centred on `q_i`, over the segment's part `[lo, hi)` of
/// it, for a line through `(q_i, q_j)` with slope `dq_j` (`|dq_j| ≤ 1`).
pub fn column(q_i: f64, q_j: f64, dq_j: f64, lo: f64, hi: f64) -> Column {
    let offset = (round_half_up(q_j) - q_j) / dq_j;
    let offset = if offset.is_nan() {
        f64::INFINITY
    } else {
        offset
    };
    let cut = q_i + offset;
    let mut pieces = vec![lo];
    if cut > lo && cut < hi {
        pieces.push(cut);
    }
    pieces.push(hi);
    let mut rows: Vec<(f64, f64)> = Vec::with_capacity(3);
    let mut add = |row: f64, area: f64| {
        if area <= 0.0 {
            return;
        }
        match rows.iter_mut().find(|(r, _)| *r == row) {
            Some((_, a)) => *a += area,
            None => rows.push((row, area)),
        }
    };
    for w in pieces.windows(2) {
        let len = w[1] - w[0];
        if len <= 0.0 {
            continue;
        }
        let y = q_j + ((w[0] + w[1]) * 0.5 - q_i) * dq_j;
        let n = y.floor();
        let f = y - n;
        add(n, len * (1.0 - f));
        add(n + 1.0, len * f);
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    Column {
        offset,
        pieces,
        rows,
    }
}

#[derive(Default)]
struct State {
    line: LineState,
    column: Option<Column>,
    show_rows: bool,
}

const COVERAGE_COLUMNS: &[&str] = &["j (row)", "coverage"];

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = self.line.vars();
        if let Some(c) = &self.column {
            v.push(("offset", Value::Num(c.offset)));
            v.push(("pieces", Value::Numbers(c.pieces.clone())));
            if self.show_rows {
                v.push((
                    "coverage",
                    Value::Table {
                        columns: COVERAGE_COLUMNS,
                        rows: c.rows.iter().map(|&(r, a)| vec![r, a]).collect(),
                    },
                ));
            }
        }
        v
    }
}

/// Draws the anti-aliased segment `p1 → p2`, each pixel's alpha its coverage; §1.8 clipping.
pub fn aa_line<R: Recorder>(p1: LinePoint, p2: LinePoint, screen: Screen, rec: &mut R) {
    let mut st = State::default();
    let Some(ax) = setup(p1, p2, &mut st.line, rec) else {
        return;
    };
    let (i, j) = (ax.i, ax.j);
    let (p1_i, p2_i) = (ax.p1[i], ax.p2[i]);
    // Lines 12–13: start in the column holding p1, as the corrected grid walk does.
    let mut q: LinePoint = start_at(&ax, round_half_up(p1_i).max(0.0), &mut st.line, rec);
    let end = (p2_i + 0.5).min(screen.size(i) as f64);
    let dq_j = ax.dp[j];
    loop {
        let looping = q[i] < end;
        st.line.looping = Some(looping);
        st.line.pixels = None;
        rec.step(14, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        let lo = (q[i] - 0.5).max(p1_i);
        let hi = (q[i] + 0.5).min(p2_i);
        let col = column(q[i], q[j], dq_j, lo, hi);
        st.column = Some(Column {
            pieces: Vec::new(),
            rows: Vec::new(),
            ..col.clone()
        });
        st.show_rows = false;
        rec.step(15, || st.vars());
        st.line.lo_hi = Some((lo, hi));
        rec.step(16, || st.vars());
        st.column = Some(Column {
            rows: Vec::new(),
            ..col.clone()
        });
        rec.step(17, || st.vars());
        st.column = Some(col.clone());
        st.show_rows = true;
        rec.step(18, || st.vars());

        let column_px = to_pixel(q[i]);
        let pixel = |row: f64| {
            let r = to_pixel(row);
            if i == 0 {
                (column_px, r)
            } else {
                (r, column_px)
            }
        };
        st.line.pixels = Some(col.rows.iter().map(|&(row, _)| pixel(row)).collect());
        rec.step(19, || st.vars());
        // Line 19 writes them: its step first, so that the pixels are its own.
        for &(row, area) in &col.rows {
            let (x, y) = pixel(row);
            if screen.contains(x, y) {
                let mut f = fragment(x, y, &q);
                f.rgba[3] = area.clamp(0.0, 1.0);
                rec.plot(f);
            }
        }

        q = q + ax.dp;
        st.line.q = Some(q);
        st.line.lo_hi = None;
        st.line.pixels = None;
        st.column = None;
        rec.step(20, || st.vars());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_column_by_hand() {
        // q = (1, ¼), slope ¼: the line passes round(q_j) = 0 at t = 1 + (0 − ¼)/¼ = 0,
        // outside [½, 1½): one piece, whose middle is y = ¼.
        let c = column(1.0, 0.25, 0.25, 0.5, 1.5);
        assert_eq!(c.pieces, vec![0.5, 1.5]);
        assert_eq!(c.rows, vec![(0.0, 0.75), (1.0, 0.25)]);
        // q = (0, 0), slope 1: passes y = 0 at the centre, split there.
        let c = column(0.0, 0.0, 1.0, -0.5, 0.5);
        assert_eq!(c.pieces, vec![-0.5, 0.0, 0.5]);
        assert_eq!(c.rows, vec![(-1.0, 0.125), (0.0, 0.75), (1.0, 0.125)]);
    }
}
