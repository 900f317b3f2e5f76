//! Lesson `aa-line`: the exercise of §1.4.2, an anti-aliased line whose coverage comes from
//! the grid walk's offsets, beside the aliased DDA's pixels.

use super::dda_line::SETUP;
use super::line_inputs::{dda_marks, line_lesson, major_axis, xy, LineInputs};
use super::{fixed, join, line, About, Lesson, ListingLine, Mark, Role, Version};
use crate::algo::aa_line::aa_line;
use crate::algo::dda_line::dda_line;
use crate::trace::{Fragment, Step, Value};

/// Lines 1–11 are Algorithm 1.1's; the rest answer the exercise, numbered by the app.
pub const LISTING: [ListingLine; 20] = join(
    SETUP,
    [
        fixed(
            12,
            0,
            "dp0 ⇐ (max(round(p1_i), 0) − p1_i) dp",
            "As in the corrected grid walk: start in the column holding p1, so the end \
             columns are covered too (ERRATA 5); max(…, 0) is §1.8's clipping.",
        ),
        line(13, 0, "q ⇐ p1 + dp0"),
        fixed(
            14,
            0,
            "while q_i < min(p2_i + ½, size_i) do",
            "Algorithm 1.1's line 14 stops before p2_i; this one goes on through the column \
             that holds p2, which is covered over the segment's part of it (line 16), as the \
             first column is.",
        ),
        fixed(
            15,
            1,
            "offset ⇐ (round(q_j) − q_j) ÷ dq_j",
            "The grid walk's offset (½ − q_j + ⌊q_j⌋) ÷ dq_j, taken for the band's edge \
             q_j + ½ instead of the line: where the edge crosses a row boundary, which is \
             where the line passes the pixel centre round(q_j).",
        ),
        line(16, 1, "lo ⇐ max(q_i − ½, p1_i);  hi ⇐ min(q_i + ½, p2_i)"),
        line(17, 1, "pieces ⇐ [lo, hi), cut at q_i + offset if inside"),
        line(18, 1, "per piece: ⌊y⌋ gets len·(1 − f), ⌊y⌋ + 1 gets len·f").says(&["coverage"]),
        line(19, 1, "plotPixel(each row, q colour, alpha = coverage)").writes(),
        line(20, 1, "q ⇐ q + dp"),
    ],
);

/// The anti-aliased line lesson: two draggable end points.
#[derive(Clone, Debug, Default)]
pub struct AaLine {
    /// The end points, colours and screen.
    pub inputs: LineInputs,
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "aa-line",
    section: "1.4.2",
    title: "Anti-aliased line (exercise)",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§1.4.2's exercise: coverage from the grid walk's offsets",
        listing: &LISTING,
    }],
    notes: &[
        "The line is a band one pixel thick along j (dashed edges). A pixel's alpha is the \
         area of the band inside it, so each whole column adds up to exactly 1 and the \
         line is equally bright at every slope step.",
        "y is the line's j at a piece's middle and f = y − ⌊y⌋; across one piece the \
         coverage is linear, so the middle gives the exact area. Using only the column's \
         centre instead is Xiaolin Wu's line.",
        "Rings mark the pixels the aliased DDA (Algorithm 1.1) writes on the same input: \
         in every full column it is the pixel with the largest coverage.",
        "The end columns are covered only over the segment's part of them, so the ends \
         fade out instead of stopping at a whole column.",
    ],
};

impl Lesson for AaLine {
    line_lesson!(ABOUT, aa_line);
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = Vec::new();
        // The band's two edges, half a pixel either side of the line along j.
        let (p0, p1) = (self.inputs.p0, self.inputs.p1);
        let steep = (p1[1] - p0[1]).abs() >= (p1[0] - p0[0]).abs();
        for s in [-0.5, 0.5] {
            let shift = if steep { [s, 0.0] } else { [0.0, s] };
            marks.push(Mark::segment(
                [p0[0] + shift[0], p0[1] + shift[1]],
                [p1[0] + shift[0], p1[1] + shift[1]],
                Role::Extension,
            ));
        }
        // The aliased DDA's pixels, for comparison.
        let (a, b) = self.inputs.points();
        let mut dda: Vec<Fragment> = Vec::new();
        dda_line(a, b, self.screen(), &mut dda);
        marks.extend(
            dda.iter()
                .map(|f| Mark::circle([f.x as f64, f.y as f64], 0.16, Role::Ideal)),
        );
        marks.extend(dda_marks(&self.inputs, step));

        let (Some(q), Some(dp)) = (xy(step, "q"), xy(step, "dp")) else {
            return marks;
        };
        let i = major_axis(step);
        let j = 1 - i;
        let at = |t: f64| {
            let mut p = [0.0; 2];
            p[i] = t;
            p[j] = q[j] + (t - q[i]) * dp[j];
            p
        };
        if let (Some(Value::Num(lo)), Some(Value::Num(hi))) = (step.var("lo"), step.var("hi")) {
            marks.push(Mark::segment(at(*lo), at(*hi), Role::Focus));
        }
        if let Some(Value::Numbers(pieces)) = step.var("pieces") {
            if let [_, cut, _] = pieces.as_slice() {
                marks.push(Mark::point(at(*cut), "cut", Role::Boundary));
            }
        }
        marks
    }
}
