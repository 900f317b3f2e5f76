//! Lesson `implicit-curve`: §1.6.3, an implicit curve followed across the lattice by forward
//! differences, the sign test choosing each move.

use super::params::{parse_choice, parse_int, set_centre, unknown_input};
use super::{
    fixed, line, screen_field, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::implicit::{implicit_curve, Curve, DEVICE_XY, MAX_SIZE};
use crate::algo::Screen;
use crate::trace::{Step, Trace, Value};

/// The curves offered, in the order the UI offers them.
const CURVES: &[&str] = &["ellipse", "circle", "squircle", "cassini"];

/// The walk, numbered as the trace reports it.
pub const LISTING: [ListingLine; 10] = [
    line(1, 0, "(x, y) ⇐ (0, 0): f and its differences at the centre"),
    line(
        2,
        0,
        "while f ≤ 0 do                — walk left to the curve",
    ),
    fixed(
        3,
        1,
        "decrement x: each x-difference −= the next higher one, highest first (… fx −= fxx, \
         then f −= fx)",
        "To decrement, subtract in decreasing order, so each difference is already the one \
         at the new point. The booklet's example of this rule prints \"fxy += fxyy before \
         fx += fxy\"; for a decrement it must be fxy −= fxyy before fx −= fxy (ERRATA 13).",
    ),
    line(
        4,
        0,
        "f > 0 ≥ f + fx: plot centre + (x + 1, y), enter the cell above",
    )
    .writes(),
    line(0, 0, "repeat"),
    line(5, 1, "corners ⇐ f, f + fx, f + fy, f + fx + fy + fxy"),
    fixed(
        6,
        1,
        "exit ⇐ the other edge whose ends differ in sign",
        "The booklet leaves its \"pathological cases\" to Van Aken & Novak. The one that \
         matters here is a saddle, where all four edges change sign; the walk then turns \
         around the outside corner of the edge it came in by, so the inside is 8-connected.",
    ),
    line(7, 1, "if the exit is the edge we began on: stop"),
    line(
        8,
        1,
        "plot the exit's inside end (f ≤ 0), unless just plotted",
    )
    .writes(),
    fixed(
        9,
        1,
        "step across the exit: x ± 1 or y ± 1",
        "Going up, add each difference into the one below it in increasing order (fx += fxy \
         before fxy += fxyy); going down, subtract in decreasing order (fxy −= fxyy before \
         fx −= fxy). The booklet prints += in the second example (ERRATA 13).",
    ),
];

/// The implicit-curve lesson: a closed curve around a draggable centre.
#[derive(Clone, Debug, PartialEq)]
pub struct ImplicitCurve {
    /// Which curve (one of [`CURVES`]).
    pub curve: &'static str,
    /// The circle's and the squircle's size.
    pub r: i64,
    /// The ellipse's and the Cassini oval's `a`.
    pub a: i64,
    /// The ellipse's semi-axis along y.
    pub b: i64,
    /// The Cassini oval's focal half-distance.
    pub c: i64,
    /// The centre, a pixel.
    pub centre: (i64, i64),
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for ImplicitCurve {
    fn default() -> Self {
        Self {
            curve: "ellipse",
            r: 7,
            a: 10,
            b: 6,
            c: 8,
            centre: (12, 8),
            screen: Screen::new(25, 17),
        }
    }
}

impl ImplicitCurve {
    /// The curve the inputs describe.
    pub fn shape(&self) -> Curve {
        match self.curve {
            "circle" => Curve::Circle { r: self.r },
            "squircle" => Curve::Squircle { r: self.r },
            "cassini" => Curve::Cassini {
                a: self.a,
                c: self.c,
            },
            _ => Curve::Ellipse {
                a: self.a,
                b: self.b,
            },
        }
    }

    /// Points along the true curve, relative to the centre, closed.
    fn outline(&self) -> Vec<[f64; 2]> {
        let n = 360;
        let (r, a, b, c) = (self.r as f64, self.a as f64, self.b as f64, self.c as f64);
        (0..=n)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / f64::from(n);
                let (s, co) = t.sin_cos();
                match self.curve {
                    "circle" => [r * co, r * s],
                    "squircle" => [
                        r * co.signum() * co.abs().sqrt(),
                        r * s.signum() * s.abs().sqrt(),
                    ],
                    "cassini" => {
                        // Polar form: ρ² = c² cos 2t + √(a⁴ − c⁴ sin² 2t).
                        let (s2, c2) = (2.0 * t).sin_cos();
                        let rho2 = c * c * c2 + (a.powi(4) - c.powi(4) * s2 * s2).max(0.0).sqrt();
                        let rho = rho2.max(0.0).sqrt();
                        [rho * co, rho * s]
                    }
                    _ => [a * co, b * s],
                }
            })
            .collect()
    }
}

fn sign_label(f: f64) -> &'static str {
    if f > 0.0 {
        "+"
    } else if f < 0.0 {
        "−"
    } else {
        "0"
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "implicit-curve",
    section: "1.6.3",
    title: "Implicit curves",
    resizable: true,
    listed_by: &["curve"],
    versions: &[
Version { caption: "§1.6.3 — following b²x² + a²y² − a²b² = 0, x and y measured from the centre", listing: &LISTING },
Version { caption: "§1.6.3 — following x² + y² − r² = 0, x and y measured from the centre", listing: &LISTING },
Version { caption: "§1.6.3 — following x⁴ + y⁴ − r⁴ = 0, x and y measured from the centre", listing: &LISTING },
Version { caption: "§1.6.3 — following (x² + y²)² − 2c²(x² − y²) − (a⁴ − c⁴) = 0, x and y measured from the centre", listing: &LISTING },
],
    notes: &[
        "x and y are measured from the curve's centre (the centre handle, pixel (cx, cy)), \
         the frame the caption's formula and every f, fx, … and corner value are in: at \
         line 1, (x, y) = (0, 0). centre + (x, y) is the same point on the grid, and the \
         pixels plotted are in grid (device) coordinates too.",
        "The walk never evaluates f after line 1: every corner value comes from the \
         difference table, and every move updates the table by additions only. The \
         variables list each difference that is not zero everywhere.",
        "A pixel is inside when f ≤ 0 there. Each edge the curve crosses has one end \
         inside and one outside; the walk plots the inside end, so the result is the \
         curve's interior border, pixels inside with a neighbour outside (on the circle, \
         a superset of Algorithm 1.3's).",
        "The booklet's worked differences of f = 2x²y (fx = 4xy + 2y, fy = 2x², fxx = 4y, \
         fxy = 4x + 2, fyy = 0, fxxy = 4, fxxx = 0) are all correct (ERRATA 12); the \
         tests check this walk's table against them.",
        "Pick the Cassini oval to see mixed differences (fxy, fxyy, fxxyy) at work; with \
         a close to c it pinches into a peanut.",
        "Drag the centre and the size handles on the axes.",
    ],
};
impl Lesson for ImplicitCurve {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let size = "0..1000";
        let mut p = vec![Param::choice(
            "curve",
            self.curve,
            CURVES,
            "the curve: an ellipse, a circle, a squircle x⁴ + y⁴ = r⁴ or a Cassini oval",
        )];
        match self.curve {
            "circle" | "squircle" => p.push(Param::int("r", self.r, size, "the radius, in pixels")),
            "cassini" => {
                p.push(Param::int(
                    "a",
                    self.a,
                    size,
                    "a: a point is on the oval when its distances to the foci multiply to a² (a > c)",
                ));
                p.push(Param::int(
                    "c",
                    self.c,
                    size,
                    "half the distance between the foci (±c, 0); a > c",
                ));
            }
            _ => {
                p.push(Param::int(
                    "a",
                    self.a,
                    size,
                    "the ellipse's semi-axis along x, in pixels (≥ 1)",
                ));
                p.push(Param::int(
                    "b",
                    self.b,
                    size,
                    "the ellipse's semi-axis along y, in pixels (≥ 1)",
                ));
            }
        }
        p.push(Param::int(
            "cx",
            self.centre.0,
            "-100000..100000",
            "x of the centre pixel",
        ));
        p.push(Param::int(
            "cy",
            self.centre.1,
            "-100000..100000",
            "y of the centre pixel",
        ));
        p
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let size = 0..=MAX_SIZE;
        match name {
            "curve" => self.curve = parse_choice(name, text, CURVES)?,
            "r" => self.r = parse_int(name, text, size)?,
            "a" => self.a = parse_int(name, text, size)?,
            "b" => self.b = parse_int(name, text, size)?,
            "c" => self.c = parse_int(name, text, size)?,
            "cx" | "cy" => set_centre(name, text, &mut self.centre)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        implicit_curve(self.shape(), self.centre, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let (cx, cy) = (self.centre.0 as f64, self.centre.1 as f64);
        let grey = [0.6, 0.6, 0.6];
        let orange = [0.902, 0.624, 0.0];
        let mut h = vec![Handle::new("centre", [cx, cy], grey)];
        match self.curve {
            // The size handles sit on the curve's pixels: rings, so that those show.
            "circle" | "squircle" => h.push(Handle::ring("r", [cx + self.r as f64, cy], orange)),
            "cassini" => {
                let reach = (self.a as f64).hypot(self.c as f64);
                h.push(Handle::ring("a", [cx + reach, cy], orange));
                h.push(Handle::new(
                    "focus (c, 0)",
                    [cx + self.c as f64, cy],
                    [0.337, 0.706, 0.914],
                ));
            }
            _ => {
                h.push(Handle::ring("a", [cx + self.a as f64, cy], orange));
                h.push(Handle::ring("b", [cx, cy + self.b as f64], orange));
            }
        }
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        let dx = (to[0] - self.centre.0 as f64).abs();
        let dy = (to[1] - self.centre.1 as f64).abs();
        let whole = |v: f64| ((v + 0.5).floor().min(MAX_SIZE as f64) as i64).max(0);
        match (index, self.curve) {
            (0, _) => self.centre = super::nearest_pixel(to, 100_000.0),
            (1, "circle" | "squircle") => self.r = whole(dx),
            (1, "cassini") => {
                let a = (dx * dx - (self.c * self.c) as f64).max(0.0).sqrt();
                self.a = whole(a).max(self.c + 1).min(MAX_SIZE);
            }
            (2, "cassini") => self.c = whole(dx).min(self.a - 1).max(0),
            (1, _) => self.a = whole(dx).max(1),
            (2, _) => self.b = whole(dy).max(1),
            _ => {}
        }
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::sign_question(
            trace,
            k,
            2,
            "f ≤ 0",
            ["inside or on the curve", "outside the curve"],
            &["x", "y", "f"],
        )
        .or_else(|| super::quiz::pixel_question(trace, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let c = [self.centre.0 as f64, self.centre.1 as f64];
        let points = self
            .outline()
            .into_iter()
            .map(|[x, y]| [c[0] + x, c[1] + y])
            .collect();
        let mut marks = vec![Mark::Polyline {
            points,
            role: Role::Ideal,
        }];
        // The trace's x, y are measured from the centre; the marks are on the grid, at the
        // same point centre + (x, y).
        let Some(Value::Pixel(x, y)) = step.var(DEVICE_XY) else {
            return marks;
        };
        let (x, y) = (*x as f64, *y as f64);
        if let Some(Value::Vector { values, .. }) = step.var("corners") {
            let corners = [[x, y], [x + 1.0, y], [x, y + 1.0], [x + 1.0, y + 1.0]];
            marks.push(Mark::Polyline {
                points: vec![corners[0], corners[1], corners[3], corners[2], corners[0]],
                role: Role::Focus,
            });
            for (k, (&at, &f)) in corners.iter().zip(values).enumerate() {
                // Labels sit just outside the cell, at each corner.
                let off = [
                    if k % 2 == 0 { -0.3 } else { 0.1 },
                    if k < 2 { -0.1 } else { 0.3 },
                ];
                marks.push(Mark::label(
                    [at[0] + off[0], at[1] + off[1]],
                    sign_label(f).into(),
                ));
            }
            let mid = |name: &str| match name {
                "bottom" => Some([x + 0.5, y]),
                "right" => Some([x + 1.0, y + 0.5]),
                "top" => Some([x + 0.5, y + 1.0]),
                "left" => Some([x, y + 0.5]),
                _ => None,
            };
            let edge = |var: &str| match step.var(var) {
                Some(Value::Text(t)) => mid(t),
                _ => None,
            };
            let centre = [x + 0.5, y + 0.5];
            if let Some(from) = edge("entry") {
                marks.push(Mark::Arrow {
                    from,
                    to: centre,
                    label: "",
                    role: Role::Boundary,
                });
            }
            if let Some(to) = edge("exit") {
                marks.push(Mark::Arrow {
                    from: centre,
                    to,
                    label: "exit",
                    role: Role::Increment,
                });
            }
        }
        // The point's name goes above it and to its left: the centre handle's name sits below
        // it and to its right (where a point's own label would go), and the current point is
        // at the centre at line 1. Above-left is clear of the corner signs and the cell too.
        marks.push(Mark::point([x, y], "", Role::Current));
        marks.push(Mark::label([x - 1.25, y + 0.45], "(x, y)".into()));
        if let Some(Value::Pixel(px, py)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *px, y: *py });
        }
        marks
    }
}
