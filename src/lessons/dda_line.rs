//! Lesson `dda-line`: §1.4.1, Algorithm 1.1, the basic DDA.

use super::about::decided_exactly;
use super::line_inputs::{dda_marks, line_lesson, LineInputs};
use super::{fixed, join, line, About, Lesson, ListingLine, Mark, Version};
use crate::algo::dda_line::dda_line;
use crate::trace::Step;

/// Lines 1–11 of Algorithm 1.1, which the grid walk (§1.4.2) shares.
pub const SETUP: [ListingLine; 11] = [
    line(1, 0, "Δp ⇐ p2 − p1"),
    line(2, 0, "if |Δp_x| > |Δp_y| then      — step in columns"),
    line(3, 1, "i ⇐ x"),
    line(4, 1, "j ⇐ y"),
    line(5, 0, "else                          — step in rows"),
    line(6, 1, "i ⇐ y"),
    line(7, 1, "j ⇐ x"),
    line(8, 0, "if Δp_i < 0 then"),
    line(9, 1, "swap p1 and p2"),
    line(10, 1, "Δp ⇐ −Δp"),
    fixed(
        11,
        0,
        "dp ⇐ Δp ÷ Δp_i   (stop if Δp_i = 0)",
        "Added: when Δp_i = 0 the line has zero length and this division is 0 ÷ 0; \
         the booklet does not say, so the app stops and draws nothing (ERRATA 4a).",
    ),
];

/// Algorithm 1.1 as the app shows it; numbers match the booklet's.
pub const LISTING: [ListingLine; 17] = join(
    SETUP,
    [
        fixed(
            12,
            0,
            "dp0 ⇐ (max(⌈p1_i⌉, 0) − p1_i) dp",
            "§1.8's version of this line: the booklet's §1.4.1 form is (⌈p1_i⌉ − p1_i) dp. \
         Starting at the first column on the screen keeps the work bounded by the screen.",
        ),
        line(13, 0, "q ⇐ p1 + dp0"),
        fixed(
            14,
            0,
            "while q_i < min(p2_i, size_i) do   — “<”, not “≤”",
            "§1.8: the loop also ends at the screen's edge. The excluded end is the one with \
         the larger i, whichever end was given first (ERRATA 4c).",
        ),
        line(0, 1, "— q_i is already whole; only q_j is rounded"),
        fixed(
            16,
            1,
            "plotPixel(round(q_x), round(q_y), q colour)",
            decided_exactly!(
                "round(v) is ⌊v + ½⌋ here: the booklet does not say, and banker's rounding \
                 would change which pixels are drawn (ERRATA 4b). Pixels off the screen in j \
                 are skipped."
            ),
        )
        .writes(),
        line(17, 1, "q ⇐ q + dp"),
    ],
);

/// The DDA line lesson: two draggable end points and Algorithm 1.1.
#[derive(Clone, Debug, Default)]
pub struct DdaLine {
    /// The end points, colours and screen.
    pub inputs: LineInputs,
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "dda-line",
    section: "1.4.1",
    title: "DDA line drawing",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "Algorithm 1.1 — basic DDA",
        listing: &LISTING,
    }],
    notes: &[
        "Pixel (x, y) is the unit square centred on the integer point (x, y); y points up.",
        "One pixel per column for a mostly horizontal line, one per row for a mostly \
         vertical one: the nearest to the line at each whole i from ⌈p1_i⌉ up to, \
         not including, p2_i.",
        "The point carries its colour (r, g, b), so q ⇐ q + dp steps the colour too.",
    ],
};

impl Lesson for DdaLine {
    line_lesson!(ABOUT, dda_line);
    fn marks(&self, step: &Step) -> Vec<Mark> {
        dda_marks(&self.inputs, step)
    }
}
