//! Lesson `triangle-fill`: §1.5, Algorithm 1.2, the double-DDA triangle fill.

use super::about::decided_exactly;
use super::line_inputs::{current_point_marks, xy};
use super::params::{parse_choice, parse_color, parse_num, unknown_input};
use super::{
    decision_marks, fixed, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine,
    Mark, Param, Role, Version,
};
use crate::algo::dda_line::line_point;
use crate::algo::triangle::triangle;
use crate::algo::Screen;
use crate::trace::{Step, Trace};

/// Algorithm 1.2 (lines 1–10) and the span DDA it calls (lines 11–16).
pub const LISTING: [ListingLine; 18] = [
    fixed(
        1,
        0,
        "sort the vertices so that pb_y ≤ pm_y ≤ pt_y",
        "The booklet asserts this order; the app sorts instead.",
    ),
    fixed(
        2,
        0,
        "find dp and initial q for (pb, pm): dqa, qa",
        "Stepping in y, whatever the edge's slope: Algorithm 1.1's slope test would step a \
         shallow edge in x (ERRATA 6a). dp = Δp ÷ Δp_y, dp0 = (max(⌈pb_y⌉, 0) − pb_y) dp. A \
         flat bottom (pb_y = pm_y) has no such edge: this line would divide by zero, so lines \
         4–6 are skipped (ERRATA 6b).",
    ),
    line(3, 0, "find dp and initial q for (pb, pt): dqc, qc"),
    fixed(
        4,
        0,
        "while qa_y < min(pm_y, height) do",
        "“<”: the row through pm belongs to the upper half. §1.8 adds the stop at the \
         screen's top.",
    ),
    line(5, 1, "DDA-Line(qa, qc)"),
    line(6, 1, "(qa, qc) ⇐ (qa + dqa, qc + dqc)"),
    fixed(
        7,
        0,
        "find dp and initial q for (pm, pt): dqe, qe",
        "A flat top (pm_y = pt_y) has no such edge: lines 8–10 are skipped (ERRATA 6b).",
    ),
    line(8, 0, "while qe_y < min(pt_y, height) do"),
    line(9, 1, "DDA-Line(qe, qc)"),
    line(10, 1, "(qe, qc) ⇐ (qe + dqe, qc + dqc)"),
    line(0, 0, "DDA-Line(e1, e2), stepping in x along one row:"),
    fixed(
        11,
        1,
        "(l, r) ⇐ the ends ordered by x;  dp ⇐ (r − l) ÷ (r_x − l_x)",
        "Spans always step in x (ERRATA 6a); an empty span (l_x = r_x) writes nothing.",
    ),
    fixed(
        12,
        1,
        "dp0 ⇐ (max(⌈l_x⌉, 0) − l_x) dp",
        "§1.8: start at the first on-screen column.",
    ),
    line(13, 1, "q ⇐ l + dp0"),
    fixed(
        14,
        1,
        "while q_x < min(r_x, width) do",
        decided_exactly!(
            "Together with line 4's “<”: left and bottom edges are in, right and top edges \
             out (ERRATA 6c), so triangles sharing an edge never write a pixel twice nor leave \
             a gap. ⌈l_x⌉ (line 12) and this end are found on the edges through the corners."
        ),
    ),
    line(15, 2, "plotPixel(q_x, q_y, q colour)").writes(),
    line(16, 2, "q ⇐ q + dp"),
    line(0, 1, "— q_x and q_y are whole here: no rounding at all"),
];

const SECOND: &[&str] = &["off", "on"];

/// The listing's names of a triangle's corners, bottom to top (line 1).
const ROLES: [&str; 3] = ["pb", "pm", "pt"];

/// The names of a corner of both triangles: `[in the first][in the second]`.
const BOTH_ROLES: [[&str; 3]; 3] = [
    ["pb", "pb, pm", "pb, pt"],
    ["pm, pb", "pm", "pm, pt"],
    ["pt, pb", "pt, pm", "pt"],
];

/// Where line 1 sorts each of three corners with heights `y`: 0 for `pb`, 1 for `pm`, 2 for
/// `pt`, ties in the given order (the algorithm's stable sort by y).
fn roles(y: [f64; 3]) -> [usize; 3] {
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| y[a].total_cmp(&y[b]));
    let mut out = [0; 3];
    for (role, &k) in order.iter().enumerate() {
        out[k] = role;
    }
    out
}

/// The triangle lesson: three draggable vertices with colours, and a neighbour to toggle.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleFill {
    /// The vertices, device coordinates.
    pub p: [[f64; 2]; 4],
    /// Their colours; the fourth belongs to the neighbour's own vertex.
    pub c: [[f64; 3]; 4],
    /// When true, the neighbour (p1, p2, p3) is filled too; it shares the edge p1–p2.
    pub second: bool,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for TriangleFill {
    fn default() -> Self {
        Self {
            p: [[2.5, 1.5], [14.2, 4.6], [6.4, 13.7], [21.3, 12.2]],
            c: [
                [0.9, 0.15, 0.1],
                [0.1, 0.7, 0.2],
                [0.1, 0.3, 0.95],
                [0.95, 0.8, 0.1],
            ],
            second: false,
            screen: Screen::new(24, 16),
        }
    }
}

const NAMES: [(&str, &str, &str); 4] = [
    ("x0", "y0", "c0"),
    ("x1", "y1", "c1"),
    ("x2", "y2", "c2"),
    ("x3", "y3", "c3"),
];

impl TriangleFill {
    fn point(&self, k: usize) -> crate::algo::dda_line::LinePoint {
        line_point(self.p[k][0], self.p[k][1], self.c[k])
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "triangle-fill",
    section: "1.5",
    title: "Triangle fill (double DDA)",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "Algorithm 1.2 — double-DDA triangle fill",
        listing: &LISTING,
    }],
    notes: &[
        "A pixel is filled when its centre is inside: ymin ≤ Y < ymax and \
         x_left(Y) ≤ X < x_right(Y). Left and bottom edges are in, right and top out.",
        "Each corner is named as line 1 sorts it, pb, pm or pt from the bottom up (drag one \
         past another and the names change places). Turn on the second triangle: it shares \
         an edge with the first, and no pixel along it is written twice (a pixel written \
         twice would be outlined) nor left out; a corner of both has a name in each, the \
         first triangle's first (pm, pb).",
        "Every attribute rides along in the vector: the colour of each fragment is \
         interpolated up the edges and then along the span.",
    ],
};
impl Lesson for TriangleFill {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        const DOCS: [(&str, &str, &str); 4] = [
            (
                "x of corner 0 (device coordinates)",
                "y of corner 0",
                "corner 0's colour",
            ),
            (
                "x of corner 1, shared with the second triangle",
                "y of corner 1",
                "corner 1's colour",
            ),
            (
                "x of corner 2, shared with the second triangle",
                "y of corner 2",
                "corner 2's colour",
            ),
            (
                "x of the second triangle's own corner (it is corners 1, 2 and 3)",
                "y of the second triangle's own corner",
                "the second triangle's own corner's colour",
            ),
        ];
        let mut out = Vec::with_capacity(16);
        for (k, (xn, yn, cn)) in NAMES.iter().enumerate() {
            out.push(Param::num(xn, self.p[k][0], "any", DOCS[k].0));
            out.push(Param::num(yn, self.p[k][1], "any", DOCS[k].1));
            out.push(Param::color(cn, self.c[k], DOCS[k].2));
        }
        out.push(Param::choice(
            "second",
            SECOND[usize::from(self.second)],
            SECOND,
            "a second triangle beside the first, sharing an edge: no pixel written twice, none missed",
        ));
        out
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        for (k, (xn, yn, cn)) in NAMES.iter().enumerate() {
            if name == *xn {
                self.p[k][0] = parse_num(name, text)?;
                return Ok(());
            }
            if name == *yn {
                self.p[k][1] = parse_num(name, text)?;
                return Ok(());
            }
            if name == *cn {
                self.c[k] = parse_color(name, text)?;
                return Ok(());
            }
        }
        match name {
            "second" => self.second = parse_choice(name, text, SECOND)? == "on",
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        let screen = self.screen();
        triangle(
            [self.point(0), self.point(1), self.point(2)],
            1,
            screen,
            &mut trace,
        );
        if self.second {
            triangle(
                [self.point(1), self.point(2), self.point(3)],
                2,
                screen,
                &mut trace,
            );
        }
        trace
    }
    /// Each corner named as the listing names it once line 1 has sorted the triangle: `pb`,
    /// `pm` or `pt`. A corner of both triangles has a name in each, the first triangle's first
    /// (`pm, pb`), or one name when the two agree.
    fn handles(&self) -> Vec<Handle> {
        let first = roles([self.p[0][1], self.p[1][1], self.p[2][1]]);
        let names: Vec<&'static str> = if self.second {
            let second = roles([self.p[1][1], self.p[2][1], self.p[3][1]]);
            vec![
                ROLES[first[0]],
                BOTH_ROLES[first[1]][second[0]],
                BOTH_ROLES[first[2]][second[1]],
                ROLES[second[2]],
            ]
        } else {
            first.iter().map(|&r| ROLES[r]).collect()
        };
        names
            .into_iter()
            .enumerate()
            .map(|(k, name)| Handle {
                name,
                at: self.p[k],
                rgb: self.c[k],
                hollow: false,
                away_from: None,
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if to[0].is_finite() && to[1].is_finite() && index < 4 {
            self.p[index] = to;
        }
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let outline = |a: usize, b: usize| Mark::segment(self.p[a], self.p[b], Role::Ideal);
        let mut marks = vec![outline(0, 1), outline(1, 2), outline(2, 0)];
        if self.second {
            marks.push(outline(2, 3));
            marks.push(outline(3, 1));
        }
        if let (Some(l), Some(r)) = (xy(step, "span l"), xy(step, "span r")) {
            marks.push(Mark::segment(l, r, Role::Focus));
        }
        for (name, label) in [("qa", "qa"), ("qc", "qc"), ("qe", "qe")] {
            if let Some(p) = xy(step, name) {
                marks.push(Mark::Point {
                    at: p,
                    label,
                    role: Role::Boundary,
                });
            }
        }
        marks.extend(current_point_marks(step));
        marks.extend(step_pixel_mark(step));
        marks.extend(decision_marks(step));
        marks
    }
}
