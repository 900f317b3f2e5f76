//! Lesson `bresenham`: §1.6.4, the DDA with integers only, in both of the booklet's forms.

use super::params::{parse_choice, parse_int, unknown_input};
use super::{
    fixed, join, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine, Mark,
    Param, Role, Version,
};
use crate::algo::bresenham::{bresenham, Variant, MAX_COORD};
use crate::algo::dda_line::{dda_line_in_floats, line_point};
use crate::algo::Screen;
use crate::trace::{Fragment, Step, Trace, Value};

/// The variants' names, in the order the UI offers them.
const VARIANTS: &[&str] = &["divide", "no-divide"];

const START: [ListingLine; 2] = [
    line(1, 0, "pick the major axis as Algorithm 1.1 does; call it y"),
    line(
        2,
        0,
        "order the ends so Δy = p2_y − p1_y > 0; Δx ⇐ p2_x − p1_x",
    ),
];

const WALK: [ListingLine; 3] = [
    fixed(
        4,
        0,
        "(y, a, b) ⇐ (p1_y, p1_x, 0)      — x = a + b/Δy",
        "x is kept as a + b/Δy with whole a and 0 ≤ b < Δy. The booklet's \"x = a b/Δy\" \
         lost a '+' in extraction: x = a + b/Δy with a = ⌊x⌋ (ERRATA 14). With §1.8, a line starting below the screen starts at row 0 instead: \
         one division gives a and b there.",
    ),
    fixed(
        5,
        0,
        "while y < min(p2_y, height) do",
        "As in Algorithm 1.1 the end with the larger y is left out; §1.8 adds the stop at \
         the screen's edge.",
    ),
    fixed(
        6,
        1,
        "plotPixel(a + [2b ≥ Δy], y)       — round(a + b/Δy)",
        "round(a + b/Δy) is a + 1 exactly when b/Δy ≥ ½, i.e. 2b ≥ Δy: halves round up, \
         as ⌊v + ½⌋ does in the float DDA.",
    ).writes(),
];

/// Listing 1: quotient and remainder once, then one carry per row.
pub const DIVIDE: [ListingLine; 12] = join(
    join::<2, 1, 3>(
        START,
        [fixed(
            3,
            0,
            "(i, r) ⇐ (Δx div Δy, Δx mod Δy)",
            "Floor division, so that 0 ≤ r < Δy even when Δx < 0. C's `/` and `%` truncate \
             toward zero and give r < 0 for a falling line, and the listing then goes wrong \
             (ERRATA 15).",
        )],
    ),
    join::<3, 6, 9>(
        WALK,
        [
            line(7, 1, "y ⇐ y + 1"),
            line(8, 1, "b ⇐ b + r"),
            line(9, 1, "a ⇐ a + i"),
            line(10, 1, "if b ≥ Δy then"),
            line(11, 2, "a ⇐ a + 1"),
            line(12, 2, "b ⇐ b − Δy"),
        ],
    ),
);

/// Listing 2, corrected: add Δx and carry or borrow until `0 ≤ b < Δy`.
pub const NO_DIVIDE: [ListingLine; 11] = join(
    START,
    join::<3, 6, 9>(
        WALK,
        [
            line(7, 1, "y ⇐ y + 1"),
            fixed(
                8,
                1,
                "b ⇐ b + Δx",
                "Corrected: the booklet prints \"a = a + Δx\", which moves x by a whole Δx \
                 each row; in a test of 1800 lines it drew 1512 wrong (ERRATA 16).",
            ),
            line(9, 1, "while b ≥ Δy do"),
            line(10, 2, "a ⇐ a + 1;  b ⇐ b − Δy"),
            fixed(
                11,
                1,
                "while b < 0 do",
                "Added: for a falling line Δx < 0, so b can drop below 0 and must borrow \
                 (ERRATA 16).",
            ),
            line(12, 2, "a ⇐ a − 1;  b ⇐ b + Δy"),
        ],
    ),
);

/// The float toggle's options.
const ON_OFF: &[&str] = &["on", "off"];

/// The integer-DDA lesson: integer end points, either listing.
#[derive(Clone, Debug, PartialEq)]
pub struct Bresenham {
    /// The first end point (whole numbers).
    pub p0: (i64, i64),
    /// The second end point (whole numbers).
    pub p1: (i64, i64),
    /// Which of the booklet's listings runs.
    pub variant: Variant,
    /// Whether the float DDA's pixels are drawn beside it, as rings.
    pub float: bool,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Bresenham {
    fn default() -> Self {
        Self {
            p0: (2, 3),
            p1: (19, 10),
            variant: Variant::Divide,
            float: true,
            screen: Screen::new(24, 16),
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "bresenham",
    section: "1.6.4",
    title: "Integer-only DDA (Bresenham)",
    resizable: true,
    listed_by: &["variant"],
    versions: &[
        Version {
            caption: "§1.6.4, first listing: divide once",
            listing: &DIVIDE,
        },
        Version {
            caption: "§1.6.4, second listing: no division (corrected)",
            listing: &NO_DIVIDE,
        },
    ],
    notes: &[
        "On integer end points every q_j of the DDA is a fraction over Δy, kept exactly as \
         a + b/Δy: no floating point, so no round-off.",
        "Rings (float = on) mark the pixels Algorithm 1.1 writes when it rounds its \
         accumulated float q_j as it is, and that q_j is in the variables; the two agree \
         except where round-off nudges q_j across a half, and such a pixel is crossed out. \
         (The dda-line lesson decides each rounding exactly, and agrees with this one.)",
        "End points snap to pixel centres: this algorithm takes whole numbers only.",
    ],
};
impl Lesson for Bresenham {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let coord = "-16777216..16777216";
        vec![
            Param::int("x0", self.p0.0, coord, "x of the first end point (device coordinates, a whole number)"),
            Param::int("y0", self.p0.1, coord, "y of the first end point (device coordinates, a whole number)"),
            Param::int("x1", self.p1.0, coord, "x of the second end point (device coordinates, a whole number)"),
            Param::int("y1", self.p1.1, coord, "y of the second end point (device coordinates, a whole number)"),
            Param::choice("variant", self.variant.name(), VARIANTS, "the first listing (divide once) or the second (no division at all)"),
            Param::choice("float", if self.float { "on" } else { "off" }, ON_OFF, "the float DDA beside it: its q_j in the variables, its pixels as rings, a cross where they differ"),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let coord = -MAX_COORD..=MAX_COORD;
        let _side = 1..=super::line_inputs::MAX_SIDE;
        match name {
            "x0" => self.p0.0 = parse_int(name, text, coord)?,
            "y0" => self.p0.1 = parse_int(name, text, coord)?,
            "x1" => self.p1.0 = parse_int(name, text, coord)?,
            "y1" => self.p1.1 = parse_int(name, text, coord)?,
            "variant" => {
                self.variant = match parse_choice(name, text, VARIANTS)? {
                    "no-divide" => Variant::NoDivide,
                    _ => Variant::Divide,
                }
            }
            "float" => self.float = parse_choice(name, text, ON_OFF)? == "on",
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        bresenham(self.p0, self.p1, self.variant, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let at = |p: (i64, i64)| [p.0 as f64, p.1 as f64];
        // Named as the listing names the ends ("Δy = p2_y − p1_y"): p1 the first given.
        vec![
            Handle::new("p1", at(self.p0), [0.9, 0.15, 0.1]),
            Handle::new("p2", at(self.p1), [0.1, 0.3, 0.95]),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        match index {
            0 => self.p0 = super::nearest_pixel(to, MAX_COORD as f64),
            1 => self.p1 = super::nearest_pixel(to, MAX_COORD as f64),
            _ => {}
        }
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::sign_question(
            trace,
            k,
            10,
            "b ≥ Δy",
            ["a moves on by one and b ⇐ b − Δy", "a stays"],
            &["a", "b", "Δy (major)"],
        )
        .or_else(|| super::quiz::pixel_question(trace, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let at = |p: (i64, i64)| [p.0 as f64, p.1 as f64];
        let mut marks = vec![Mark::segment(at(self.p0), at(self.p1), Role::Ideal)];
        let steps_in_x = (self.p1.0 - self.p0.0).abs() > (self.p1.1 - self.p0.1).abs();
        if let (
            Some(Value::Int(major)),
            Some(Value::Int(a)),
            Some(Value::Int(b)),
            Some(Value::Int(d)),
        ) = (
            step.var("y (major)"),
            step.var("a"),
            step.var("b"),
            step.var("Δy (major)"),
        ) {
            // The exact point a + b/Δy on the current row.
            let minor = *a as f64 + *b as f64 / *d as f64;
            let q = if steps_in_x {
                [*major as f64, minor]
            } else {
                [minor, *major as f64]
            };
            marks.push(Mark::point(q, "a + b/Δy", Role::Current));
        }
        if self.float {
            marks.extend(self.float_marks());
        }
        marks.extend(step_pixel_mark(step));
        marks
    }
}

impl Bresenham {
    /// Rings at the float DDA's pixels on the same input; a cross where it writes a pixel the
    /// integer version (run to the end) does not.
    fn float_marks(&self) -> Vec<Mark> {
        let point = |p: (i64, i64)| line_point(p.0 as f64, p.1 as f64, [0.5; 3]);
        let mut float: Vec<Fragment> = Vec::new();
        dda_line_in_floats(point(self.p0), point(self.p1), self.screen(), &mut float);
        let mut exact: Vec<Fragment> = Vec::new();
        bresenham(self.p0, self.p1, self.variant, self.screen(), &mut exact);
        let exact: std::collections::HashSet<(i64, i64)> =
            exact.iter().map(|f| (f.x, f.y)).collect();
        let mut marks = Vec::with_capacity(float.len());
        for f in &float {
            let at = [f.x as f64, f.y as f64];
            marks.push(Mark::circle(at, 0.16, Role::Ideal));
            if !exact.contains(&(f.x, f.y)) {
                marks.push(Mark::Point {
                    at,
                    label: "float differs",
                    role: Role::Boundary,
                });
            }
        }
        marks
    }
}
