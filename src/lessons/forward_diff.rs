//! Lesson `forward-diff`: §1.6.2, a cubic plotted by forward differences.

use super::params::{parse_coord, parse_int, unknown_input};
use super::{
    fixed, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine, Mark, Param,
    Role, Version,
};
use crate::algo::forward_diff::{forward_diff, Cubic};
use crate::algo::Screen;
use crate::trace::{Step, Trace, Value};

/// The listing of §1.6.2, line 4 corrected.
pub const LISTING: [ListingLine; 11] = [
    fixed(
        1,
        0,
        "y_i ⇐ a(xs + i)³ + b(xs + i)² + c(xs + i) + d,  i = 0 … 3",
        "§1.8: when xs is left of the screen the table starts at column 0 instead, evaluated \
         there directly.",
    ),
    line(2, 0, "y′_i ⇐ y_(i+1) − y_i,  i = 0 … 2"),
    line(3, 0, "y″_i ⇐ y′_(i+1) − y′_i,  i = 0, 1"),
    fixed(
        4,
        0,
        "y‴_0 ⇐ y″_1 − y″_0            — always 6a",
        "The booklet prints y″_(i+1) − y″_i here; with only y″_0 and y″_1 there is one \
         difference, y″_1 − y″_0 (ERRATA 11).",
    ),
    line(5, 0, "x ⇐ xs"),
    fixed(
        6,
        0,
        "while x < min(xe, width) do",
        "§1.8 adds the stop at the screen's edge.",
    ),
    fixed(
        7,
        1,
        "plot (x, round(y_0))",
        "One pixel per column: wherever the curve is steeper than 1 (|y′| > 1) it leaves \
         gaps — that is this algorithm, which steps in x only.",
    )
    .writes(),
    line(8, 1, "x ⇐ x + 1"),
    line(9, 1, "y_0 ⇐ y_0 + y′_0"),
    line(10, 1, "y′_0 ⇐ y′_0 + y″_0"),
    line(11, 1, "y″_0 ⇐ y″_0 + y‴_0"),
];

/// The forward-difference lesson: a cubic, and the columns to plot it over.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardDiff {
    /// The cubic's coefficients.
    pub cubic: Cubic,
    /// The first column.
    pub xs: i64,
    /// The column after the last.
    pub xe: i64,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for ForwardDiff {
    fn default() -> Self {
        Self {
            cubic: Cubic {
                a: 0.01,
                b: -0.33,
                c: 3.0,
                // 0.6 rather than 1: with d = 1, y(15) is exactly 5.5, a rounding tie that
                // the table's round-off decides. Every default column is ≥ 0.1 from a tie.
                d: 0.6,
            },
            xs: 0,
            xe: 23,
            screen: Screen::new(24, 16),
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "forward-diff",
    section: "1.6.2",
    title: "Polynomials by forward differences",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§1.6.2 — a cubic by forward differences",
        listing: &LISTING,
    }],
    notes: &[
        "A polynomial of degree n has constant n-th differences, so a cubic is stepped with \
         three additions per column and no multiplication.",
        "Compare y0 with the directly evaluated value in the variables: with whole-number \
         coefficients they agree exactly; otherwise only round-off separates them.",
        "The booklet's second difference table (t² − 1, t = 1 … 6) prints its f_t row as \
         1 3 5 7 9 11; the leading 1 is f_t(0), outside the table: it reads 3 5 7 9 11 \
         (ERRATA 10).",
        "Drag the two handles: the curve's value at xs and at xe − 1 (they change d and c).",
    ],
};
impl Lesson for ForwardDiff {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let coef = "-1e6..1e6";
        let column = "-100000..100000";
        vec![
            Param::num(
                "a",
                self.cubic.a,
                coef,
                "the cubic's x³ coefficient: y = ax³ + bx² + cx + d",
            ),
            Param::num("b", self.cubic.b, coef, "the cubic's x² coefficient"),
            Param::num("c", self.cubic.c, coef, "the cubic's x coefficient"),
            Param::num("d", self.cubic.d, coef, "the cubic's constant term"),
            Param::int(
                "xs",
                self.xs,
                column,
                "the first column drawn (whole columns xs ≤ x < xe)",
            ),
            Param::int(
                "xe",
                self.xe,
                column,
                "the column the curve stops before (x < xe)",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let coef = |t: &str| parse_coord(name, t);
        let column = -100_000..=100_000;
        match name {
            "a" => self.cubic.a = coef(text)?,
            "b" => self.cubic.b = coef(text)?,
            "c" => self.cubic.c = coef(text)?,
            "d" => self.cubic.d = coef(text)?,
            "xs" => self.xs = parse_int(name, text, column)?,
            "xe" => self.xe = parse_int(name, text, column)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        forward_diff(self.cubic, self.xs, self.xe, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let x0 = self.xs as f64;
        let x1 = (self.xe - 1) as f64;
        vec![
            Handle::new("y(xs)", [x0, self.cubic.at(x0)], [0.8, 0.475, 0.655]),
            Handle::new("y(xe − 1)", [x1, self.cubic.at(x1)], [0.8, 0.475, 0.655]),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !to[1].is_finite() {
            return;
        }
        let x0 = self.xs as f64;
        let x1 = (self.xe - 1) as f64;
        match index {
            // Moving y(xs) shifts the whole curve: change d.
            0 => self.cubic.d += to[1] - self.cubic.at(x0),
            // Moving y(xe − 1) tilts it about xs: change c, keeping y(xs).
            1 if x1 != x0 => {
                let delta = to[1] - self.cubic.at(x1);
                self.cubic.c += delta / (x1 - x0);
                self.cubic.d -= delta / (x1 - x0) * x0;
            }
            _ => {}
        }
        let round = |v: f64| (v * 1000.0).round() / 1000.0;
        self.cubic.c = round(self.cubic.c);
        self.cubic.d = round(self.cubic.d);
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let lo = self.xs.max(0) as f64 - 0.5;
        let hi = (self.xe.min(self.screen.width) as f64 - 0.5).max(lo);
        let n = 200;
        let points = (0..=n)
            .map(|k| {
                let x = lo + (hi - lo) * f64::from(k) / f64::from(n);
                [x, self.cubic.at(x)]
            })
            .collect();
        let mut marks = vec![Mark::Polyline {
            points,
            role: Role::Ideal,
        }];
        let num = |name| match step.var(name) {
            Some(Value::Num(v)) => Some(*v),
            _ => None,
        };
        if let (Some(Value::Int(x)), Some(y0)) = (step.var("x"), num("y0")) {
            let p = [*x as f64, y0];
            if let Some(y1) = num("y′0") {
                marks.push(Mark::arrow(
                    p,
                    [p[0] + 1.0, y0 + y1],
                    "y′0",
                    Role::Increment,
                ));
            }
            marks.push(Mark::point(p, "(x, y0)", Role::Current));
        }
        marks.extend(step_pixel_mark(step));
        marks
    }
}
