//! Lesson `grid-walk`: §1.4.2, DDA grid walking, corrected.

use super::about::decided_exactly;
use super::dda_line::SETUP;
use super::line_inputs::{dda_marks, line_lesson, major_axis, xy, LineInputs};
use super::{fixed, join, line, About, Lesson, ListingLine, Mark, Role, Version};
use crate::algo::grid_walk::grid_walk;
use crate::trace::{Step, Value};

/// Algorithm 1.1 with line 16 replaced as §1.4.2 describes, corrected. Lines 1–11 are
/// Algorithm 1.1's; the numbers after them are the app's own.
pub const LISTING: [ListingLine; 22] = join(
    SETUP,
    [
        fixed(
            12,
            0,
            "dp0 ⇐ (max(round(p1_i), 0) − p1_i) dp",
            "Corrected: the booklet starts at ⌈p1_i⌉. With columns [k − ½, k + ½), p1 lies in \
         column round(p1_i), and ⌈p1_i⌉ is the next column whenever p1_i lies right of that \
         column's centre (p1_i = 2.3: column 2 holds p1, the walk starts at 3), so a pixel \
         holding the end point is missed (ERRATA 5). max(…, 0) is §1.8's clipping.",
        ),
        line(13, 0, "q ⇐ p1 + dp0"),
        fixed(
            14,
            0,
            "while q_i < min(p2_i + ½, size_i) do",
            "Corrected: the booklet loops while q_i < p2_i. The column holding p2 is k = \
         round(p2_i), and q_i = k passes that test only when p2_i lies right of k, so the \
         column is never visited when p2_i is at or before its centre (p2_i = 6.7 or 7: \
         column 7 holds p2, the walk ends at 6) (ERRATA 5).",
        ),
        fixed(
            15,
            1,
            "offset ⇐ (½ − q_j + ⌊q_j⌋) ÷ dq_j",
            "The booklet's crossing offset: where the line crosses the row boundary ⌊q_j⌋ + ½, \
         measured along i from the column's centre q_i. It is infinite for an axis-parallel \
         line (dq_j = 0), which never crosses.",
        ),
        fixed(
            16,
            1,
            "lo ⇐ max(q_i − ½, p1_i);  hi ⇐ min(q_i + ½, p2_i)",
            "Added: [lo, hi) is the part of this column the segment covers. The booklet tests \
         the infinite line, so in an end column it can report a pixel that only the line's \
         extension enters (ERRATA 5).",
        ),
        fixed(
            17,
            1,
            "if [lo, hi) reaches two rows then",
            decided_exactly!(
                "The booklet tests |offset| < ½: the crossing q_i + offset lies in the whole \
                 column. Corrected: it must lie in [lo, hi), the segment's part of the column. \
                 Which rows that part reaches (a segment through a pixel corner enters only \
                 the pixel that holds the corner) is decided for the segment itself."
            ),
        ),
        fixed(
            18,
            2,
            "plotPixel(⌊q_x⌋, ⌊q_y⌋, q colour)",
            "The booklet prints a stray ')' after ⌊q_x⌋ (ERRATA 5). q_i is a whole number, \
         so this line and the next write the pixels below and above the row boundary.",
        )
        .writes(),
        line(19, 2, "plotPixel(⌈q_x⌉, ⌈q_y⌉, q colour)").writes(),
        line(20, 1, "else"),
        fixed(
            21,
            2,
            "plotPixel(the row [lo, hi) lies in, q colour)",
            "That row is round(q_j), except in an end column where q_j, at the column's centre, \
         is on the line's extension and the segment stays in the other row.",
        )
        .writes(),
        line(22, 1, "q ⇐ q + dp"),
    ],
);

/// The grid-walk lesson: two draggable end points, every pixel the segment passes through.
#[derive(Clone, Debug, Default)]
pub struct GridWalk {
    /// The end points, colours and screen.
    pub inputs: LineInputs,
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "grid-walk",
    section: "1.4.2",
    title: "DDA grid walking",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "Algorithm 1.1 with line 16 replaced (§1.4.2), corrected",
        listing: &LISTING,
    }],
    notes: &[
        "Writes every pixel whose square holds a point of the segment; as in §1.4.1 the \
         end with the larger i is left out, so a polyline writes each vertex once.",
        "Corrected from the booklet, which misses the end columns and can report a pixel \
         only the line's extension enters: see the flagged lines 12, 14, 16 and 17.",
        "Squares are half-open, [x − ½, x + ½) × [y − ½, y + ½): a segment through a \
         pixel corner enters just one of the four pixels there.",
    ],
};

impl Lesson for GridWalk {
    line_lesson!(ABOUT, grid_walk);
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = dda_marks(&self.inputs, step);
        marks.insert(0, extension(&self.inputs));
        let Some(q) = xy(step, "q") else {
            return marks;
        };
        let i = major_axis(step);
        let j = 1 - i;
        let Some(dp) = xy(step, "dp") else {
            return marks;
        };
        // The point of the line at coordinate `t` along i.
        let at = |t: f64| {
            let mut p = [0.0; 2];
            p[i] = t;
            p[j] = q[j] + (t - q[i]) * dp[j];
            p
        };
        if let (Some(Value::Num(lo)), Some(Value::Num(hi))) = (step.var("lo"), step.var("hi")) {
            marks.push(Mark::segment(at(*lo), at(*hi), Role::Focus));
        }
        if let Some(Value::Num(offset)) = step.var("offset") {
            if offset.is_finite() {
                // The row boundary ⌊q_j⌋ + ½ across this column, and where the line crosses it.
                let b = q[j].floor() + 0.5;
                let mut from = [0.0; 2];
                let mut to = [0.0; 2];
                from[i] = q[i] - 0.5;
                to[i] = q[i] + 0.5;
                from[j] = b;
                to[j] = b;
                marks.push(Mark::Segment {
                    from,
                    to,
                    role: Role::Boundary,
                });
                marks.push(Mark::point(at(q[i] + offset), "crossing", Role::Boundary));
            }
        }
        marks
    }
}

/// The whole line through the end points, drawn faintly: the booklet's test sees it all.
fn extension(inputs: &LineInputs) -> Mark {
    let (p0, p1) = (inputs.p0, inputs.p1);
    let d = [p1[0] - p0[0], p1[1] - p0[1]];
    let reach = (inputs.screen.width.max(inputs.screen.height) as f64) * 2.0;
    let len = d[0].hypot(d[1]);
    if !(len.is_finite() && len > 0.0) {
        return Mark::segment(p0, p1, Role::Extension);
    }
    let u = [d[0] / len * reach, d[1] / len * reach];
    Mark::segment(
        [p0[0] - u[0], p0[1] - u[1]],
        [p1[0] + u[0], p1[1] + u[1]],
        Role::Extension,
    )
}
