//! Lesson `circle`: §1.6.6, Algorithm 1.3, the midpoint circle, in both variants.

use super::params::{parse_choice, parse_int, set_centre, unknown_input};
use super::{
    fixed, line, screen_field, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::circle::{circle_read, Reading, Variant, MAX_RADIUS};
use crate::algo::Screen;
use crate::trace::{Step, Trace, Value};

/// The variants' names, in the order the UI offers them.
const VARIANTS: &[&str] = &["midpoint", "interior"];
/// The readings of the listing: the corrected one, or the booklet's as printed.
const READINGS: &[&str] = &["corrected", "printed"];

/// The loop line as printed (ERRATA 18), for `listing=printed`.
const LOOP_PRINTED: ListingLine = fixed(
    5,
    0,
    "while y < −x do",
    "As printed, and wrong: the walk stops before the diagonal pixel, so r = 2 draws only \
     (±2, 0), (0, ±2) and r = 0 nothing (ERRATA 18). Compare with listing = corrected.",
);

/// The loop line, shared by both variants.
const LOOP: ListingLine = fixed(
    5,
    0,
    "while y ≤ −x do",
    "Corrected: the booklet prints y < −x, which stops before the diagonal pixel, draws only \
     (±2, 0), (0, ±2) for r = 2 and nothing at all for r = 0 (ERRATA 18).",
);

/// Lines 6–13, shared by both variants.
const WALK: [ListingLine; 8] = [
    fixed(
        6,
        1,
        "plot the eight points (±x, ±y), (±y, ±x)",
        "Points on the axes and the diagonals are their own mirror images, so they are \
         written two to four times (ERRATA 18): mind it when blending or XOR-drawing.",
    )
    .writes(),
    line(7, 1, "increment y"),
    line(8, 1, "add Py to P"),
    line(9, 1, "add Pyy to Py"),
    line(10, 1, "if P > 0 then             — outside: step inward"),
    line(11, 2, "increment x"),
    line(12, 2, "add Px to P"),
    line(13, 2, "add Pxx to Px"),
];

/// Algorithm 1.3 as printed (with the loop bound corrected): `P` at the pixel itself.
pub const INTERIOR: [ListingLine; 13] = super::join(
    [
        line(1, 0, "(x, y) ⇐ (−r, 0)"),
        line(
            2,
            0,
            "P ⇐ 0                     — P = x² + y² − r² at (−r, 0)",
        ),
        line(3, 0, "(Px, Py) ⇐ (−2r + 1, 1)"),
        line(4, 0, "(Pxx, Pxy, Pyy) ⇐ (2, 0, 2)"),
        LOOP,
    ],
    WALK,
);

/// The midpoint variant: `4P` at the inward midpoint `(x + ½, y)`, with corrected start values.
pub const MIDPOINT: [ListingLine; 13] = super::join(
    [
        line(1, 0, "(x, y) ⇐ (−r, 0)"),
        fixed(
            2,
            0,
            "P ⇐ 1 − 4r                — 4·P(−r + ½, 0)",
            "Corrected: the booklet starts from P(−r − ½, 0) = −r − ¼ and gives P = −r − 1. \
             But P(−r − ½, 0) is +r + ¼, 4·(−r − ¼) would be −4r − 1, and the midpoint the \
             test `P > 0` needs is the inward one, (x + ½, y): P(−r + ½, 0) = ¼ − r, so \
             4P = 1 − 4r (ERRATA 19).",
        ),
        fixed(
            3,
            0,
            "(Px, Py) ⇐ (8 − 8r, 4)",
            "Corrected: the booklet gives Px = −8r. At the midpoint Px = 2(x + ½) + 1 = 2 − 2r, \
             times 4 is 8 − 8r (ERRATA 19).",
        ),
        line(4, 0, "(Pxx, Pxy, Pyy) ⇐ (8, 0, 8)"),
        LOOP,
    ],
    WALK,
);

/// Algorithm 1.3 exactly as printed: the interior border with the loop test `y < −x`.
pub const INTERIOR_PRINTED: [ListingLine; 13] = super::join(
    [
        INTERIOR[0],
        INTERIOR[1],
        INTERIOR[2],
        INTERIOR[3],
        LOOP_PRINTED,
    ],
    WALK,
);

/// The midpoint variant with the booklet's start values and loop test, as printed.
pub const MIDPOINT_PRINTED: [ListingLine; 13] = super::join(
    [
        MIDPOINT[0],
        fixed(
            2,
            0,
            "P ⇐ −r − 1",
            "As printed, and wrong: P(−r − ½, 0) is +r + ¼ (not −r − ¼), 4·(−r − ¼) would be \
             −4r − 1, and the test needs the inward midpoint, giving 1 − 4r (ERRATA 19).",
        ),
        fixed(
            3,
            0,
            "(Px, Py) ⇐ (−8r, 4)",
            "As printed, and wrong: 4·Px at the inward midpoint is 8 − 8r (ERRATA 19).",
        ),
        MIDPOINT[3],
        LOOP_PRINTED,
    ],
    WALK,
);

/// The circle lesson: a draggable centre and radius, Algorithm 1.3 in either variant.
#[derive(Clone, Debug, PartialEq)]
pub struct Circle {
    /// The radius, a whole number of pixels.
    pub r: i64,
    /// The centre, a pixel.
    pub centre: (i64, i64),
    /// Which decision variable the walk keeps.
    pub variant: Variant,
    /// The corrected listing, or the booklet's as printed.
    pub reading: Reading,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Circle {
    fn default() -> Self {
        Self {
            r: 7,
            centre: (12, 8),
            variant: Variant::Midpoint,
            reading: Reading::Corrected,
            screen: Screen::new(25, 17),
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "circle",
    section: "1.6.6",
    title: "Midpoint circle",
    resizable: true,
    listed_by: &["variant", "listing"],
    versions: &[
        Version {
            caption: "Algorithm 1.3, midpoint variant (corrected)",
            listing: &MIDPOINT,
        },
        Version {
            caption: "Algorithm 1.3, interior border (corrected)",
            listing: &INTERIOR,
        },
        Version {
            caption: "Algorithm 1.3, midpoint variant as printed",
            listing: &MIDPOINT_PRINTED,
        },
        Version {
            caption: "Algorithm 1.3, interior border as printed",
            listing: &INTERIOR_PRINTED,
        },
    ],
    notes: &[
        "The walk covers one eighth of the circle, 0 ≤ y ≤ −x (from (−r, 0) up to the \
         diagonal); each pixel is plotted with its seven mirror images, coloured here by \
         octant.",
        "Only integers: P and its differences are updated by adding, never by squaring.",
        "interior: P is the circle's x² + y² − r² at the pixel, so pixels inside or on the \
         circle are kept. midpoint: 4P at (x + ½, y), halfway to the next pixel inward, so \
         each row gets the pixel nearest the circle.",
        "listing = printed runs the booklet's listing as printed (loop test y < −x; for \
         midpoint, P = −r − 1 and Px = −8r) so that its errors can be seen; Compare › \
         listing = corrected puts the two side by side.",
    ],
};
impl Lesson for Circle {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let centre = "-100000..100000";
        vec![
            Param::int("r", self.r, "0..4096", "the radius, in pixels"),
            Param::choice(
                "variant",
                self.variant.name(),
                VARIANTS,
                "midpoint: the pixel nearest the circle; interior: the border inside it",
            ),
            Param::choice(
                "listing",
                self.reading.name(),
                READINGS,
                "corrected, or the booklet's printed listing with its errors (ERRATA 18, 19)",
            ),
            Param::int("cx", self.centre.0, centre, "x of the centre pixel"),
            Param::int("cy", self.centre.1, centre, "y of the centre pixel"),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let _side = 1..=super::line_inputs::MAX_SIDE;
        match name {
            "r" => self.r = parse_int(name, text, 0..=MAX_RADIUS)?,
            "variant" => {
                self.variant = match parse_choice(name, text, VARIANTS)? {
                    "interior" => Variant::Interior,
                    _ => Variant::Midpoint,
                }
            }
            "listing" => {
                self.reading = match parse_choice(name, text, READINGS)? {
                    "printed" => Reading::Printed,
                    _ => Reading::Corrected,
                }
            }
            "cx" | "cy" => set_centre(name, text, &mut self.centre)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        circle_read(
            self.r,
            self.centre,
            self.variant,
            self.reading,
            self.screen(),
            &mut trace,
        );
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let (cx, cy) = (self.centre.0 as f64, self.centre.1 as f64);
        vec![
            Handle::new("centre", [cx, cy], [0.6, 0.6, 0.6]),
            Handle::new("(−r, 0)", [cx - self.r as f64, cy], [0.902, 0.624, 0.0]),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        match index {
            0 => self.centre = super::nearest_pixel(to, 100_000.0),
            1 => {
                let d = (to[0] - self.centre.0 as f64).hypot(to[1] - self.centre.1 as f64);
                self.r = ((d + 0.5).floor() as i64).clamp(0, MAX_RADIUS);
            }
            _ => {}
        }
    }
    fn practise(&mut self, seed: u32) {
        // The variant and the listing stay as the student chose them.
        self.scatter(seed);
    }
    fn scatter(&mut self, seed: u32) {
        // A circle that fits on the grid: r from 2 up to what the smaller side allows, and a
        // centre that keeps it inside.
        let (w, h) = (self.screen.width, self.screen.height);
        let most = ((w.min(h) - 1) / 2).max(2);
        let pick = |k: i64, lo: i64, hi: i64| {
            let u = super::practice_draw(seed, k, 0);
            lo + ((u * (hi - lo + 1) as f64) as i64).min(hi - lo)
        };
        let r = pick(0, 2, most);
        self.r = r;
        self.centre = (
            pick(1, r.min(w - 1), (w - 1 - r).max(r.min(w - 1))),
            pick(2, r.min(h - 1), (h - 1 - r).max(r.min(h - 1))),
        );
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::sign_question(
            trace,
            k,
            10,
            "P > 0",
            ["the point is outside, so x steps inward", "x stays"],
            &["P", "x", "y"],
        )
        .or_else(|| super::quiz::pixel_question(trace, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let c = [self.centre.0 as f64, self.centre.1 as f64];
        let r = self.r as f64;
        let reach = r + 1.5;
        let mut marks = vec![
            // The octant the walk covers: from the negative x axis to the diagonal y = −x.
            Mark::segment(c, [c[0] - reach, c[1]], Role::Extension),
            Mark::segment(
                c,
                [c[0] - reach / 2_f64.sqrt(), c[1] + reach / 2_f64.sqrt()],
                Role::Extension,
            ),
            Mark::circle(c, r, Role::Ideal),
        ];
        let int = |name| match step.var(name) {
            Some(Value::Int(v)) => Some(*v as f64),
            _ => None,
        };
        if let (Some(x), Some(y)) = (int("x"), int("y")) {
            if self.variant == Variant::Midpoint {
                marks.push(Mark::point(
                    [c[0] + x + 0.5, c[1] + y],
                    "midpoint",
                    Role::Boundary,
                ));
            }
            marks.push(Mark::point([c[0] + x, c[1] + y], "(x, y)", Role::Current));
        }
        if step.line == 6 {
            if let Some(Value::Pixels(list)) = step.var("pixels") {
                marks.extend(list.iter().map(|&(x, y)| Mark::PixelOutline { x, y }));
            }
        }
        marks
    }
}
