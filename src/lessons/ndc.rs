//! Lesson `ndc`: §1.2, from normalized device coordinates to device coordinates, drawn as two
//! pairs of linked axes, with the pixel-centre and pixel-edge choice (ERRATA 1–3).

use super::params::{parse_choice, parse_num, screen_params, set_screen};
use super::{fixed, line, Handle, Lesson, ListingLine, Mark, Param, ParamValue, Role};
use crate::algo::{round_half_up, to_pixel, Screen};
use crate::trace::{Fragment, Recorder, Step, Trace, Value, Var};

/// The normalizations offered: NDC from −1 to 1 (OpenGL) or from 0 to 1.
const RANGES: &[&str] = &["-1..1", "0..1"];
/// Where the screen's NDC ends land: on the outer edges of the outer pixels, or (as the
/// booklet prints) on device 0 and W, which in Chapter 1's coordinates are pixel centres.
const CONVENTIONS: &[&str] = &["centres", "edges"];

/// OpenGL's resize handler as it should read (comment lines: no step stops there).
const RESIZE: [ListingLine; 5] = [
    line(0, 0, "resize(width, height):"),
    fixed(
        0,
        1,
        "glViewport(0, 0, width, height)",
        "Corrected: the booklet prints glViewport(0, width, 0, height), but the arguments \
         are (x, y, width, height) (ERRATA 1).",
    ),
    fixed(
        0,
        1,
        "glMatrixMode(GL_PROJECTION); glLoadIdentity()",
        "Reordered: the booklet switches to GL_MODELVIEW before calling glOrtho, so the ortho \
         matrix lands on the modelview stack and the next glLoadIdentity erases it. Set the \
         projection first, then switch (ERRATA 2). Points then also need glBegin(GL_POINTS) \
         … glEnd().",
    ),
    fixed(
        0,
        1,
        "glOrtho(0, width, 0, height, −1, 1)",
        "With this ortho OpenGL's pixel centres sit at k + ½, so glVertex2f(x + 0.5, y + 0.5) \
         reaches the centre of pixel (x, y); y = 0 is the bottom row here, while most \
         setPixel APIs put it at the top (ERRATA 2).",
    ),
    line(0, 1, "glMatrixMode(GL_MODELVIEW); glLoadIdentity()"),
];

/// The mapping, shared by both conventions.
const MAP: [ListingLine; 4] = [
    line(1, 0, "xs ⇐ xs0 + (xn − xn0)(xs1 − xs0) ÷ (xn1 − xn0)"),
    line(2, 0, "ys ⇐ ys0 + (yn − yn0)(ys1 − ys0) ÷ (yn1 − yn0)"),
    fixed(
        3,
        0,
        "pixel ⇐ (round(xs), round(ys))",
        "Added: the pixel whose half-open square holds (xs, ys), halves rounding up. The \
         screen's right and top edges belong to the next pixel out, as with a triangle's \
         right and top edges.",
    ),
    line(4, 0, "plot it if it is on the screen"),
];

/// The listing with pixel centres at integers (the app's and Chapter 1's convention).
pub const CENTRES: [ListingLine; 10] = super::join(
    RESIZE,
    super::join::<1, 4, 5>(
        [fixed(
            0,
            0,
            "— (xs0, xs1) = (−½, W − ½), (ys0, ys1) = (−½, H − ½)",
            "The booklet takes ys0 = 0 and ys1 = height. Chapter 1 puts pixel centres at \
             integers, so the screen's edges are at −½ and H − ½, and those are where NDC's \
             ends must go (ERRATA 3).",
        )],
        MAP,
    ),
);

/// The listing as the booklet prints it: `ys0 = 0`, `ys1 = height`.
pub const EDGES: [ListingLine; 10] = super::join(
    RESIZE,
    super::join::<1, 4, 5>(
        [fixed(
            0,
            0,
            "— (xs0, xs1) = (0, W), (ys0, ys1) = (0, H)",
            "The booklet's choice: right where pixel centres are at k + ½ (OpenGL's window \
             coordinates), but half a pixel off in Chapter 1's, where centres are integers: \
             NDC's lower-left corner lands on the centre of pixel (0, 0) and its upper-right \
             one on the centre of (W, H), off the screen (ERRATA 3).",
        )],
        MAP,
    ),
);

/// The points the trace maps, in order: the draggable one first.
const POINTS: [&str; 4] = [
    "p",
    "the NDC centre",
    "lower-left corner",
    "upper-right corner",
];
const POINT_RGB: [[f64; 3]; 4] = [
    [0.0, 0.447, 0.698],
    [0.6, 0.6, 0.6],
    [0.902, 0.624, 0.0],
    [0.835, 0.369, 0.0],
];

/// The NDC lesson: a draggable NDC point on a small screen.
#[derive(Clone, Debug, PartialEq)]
pub struct Ndc {
    /// The point, normalized device coordinates.
    pub p: [f64; 2],
    /// Which normalization (one of [`RANGES`]).
    pub range: &'static str,
    /// Where NDC's ends land (one of [`CONVENTIONS`]).
    pub convention: &'static str,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for Ndc {
    fn default() -> Self {
        Self {
            p: [0.3, -0.45],
            range: "-1..1",
            convention: "centres",
            width: 8,
            height: 6,
        }
    }
}

impl Ndc {
    /// NDC's two ends, `(n0, n1)`.
    fn ends(&self) -> (f64, f64) {
        if self.range == "0..1" {
            (0.0, 1.0)
        } else {
            (-1.0, 1.0)
        }
    }

    /// Device `(s0, s1)` along an axis of `size` pixels.
    fn device_ends(&self, size: i64) -> (f64, f64) {
        if self.convention == "edges" {
            (0.0, size as f64)
        } else {
            (-0.5, size as f64 - 0.5)
        }
    }

    /// The device coordinate of NDC value `n` along an axis of `size` pixels (lines 1–2).
    pub fn to_device(&self, n: f64, size: i64) -> f64 {
        let (n0, n1) = self.ends();
        let (s0, s1) = self.device_ends(size);
        s0 + (n - n0) * (s1 - s0) / (n1 - n0)
    }

    /// The NDC value of device coordinate `s` (the inverse, for dragging).
    fn to_ndc(&self, s: f64, size: i64) -> f64 {
        let (n0, n1) = self.ends();
        let (s0, s1) = self.device_ends(size);
        n0 + (s - s0) * (n1 - n0) / (s1 - s0)
    }

    /// The NDC point `k` of [`POINTS`].
    fn point(&self, k: usize) -> [f64; 2] {
        let (n0, n1) = self.ends();
        match k {
            0 => self.p,
            1 => [(n0 + n1) / 2.0; 2],
            2 => [n0, n0],
            _ => [n1, n1],
        }
    }

    /// The tick values and their labels along an NDC axis.
    fn ticks(&self) -> [(f64, &'static str); 5] {
        if self.range == "0..1" {
            [(0.0, "0"), (0.25, "¼"), (0.5, "½"), (0.75, "¾"), (1.0, "1")]
        } else {
            [
                (-1.0, "−1"),
                (-0.5, "−½"),
                (0.0, "0"),
                (0.5, "½"),
                (1.0, "1"),
            ]
        }
    }
}

/// How far outside the grid the NDC axes are drawn, device units.
const AXIS_GAP: f64 = 2.4;

impl Lesson for Ndc {
    fn id(&self) -> &'static str {
        "ndc"
    }
    fn section(&self) -> &'static str {
        "1.2"
    }
    fn title(&self) -> &'static str {
        "Normalized device coordinates"
    }
    fn caption(&self) -> &'static str {
        if self.convention == "edges" {
            "§1.2 — NDC to device, ends on 0 and W as printed"
        } else {
            "§1.2 — NDC to device, ends on the screen's edges (corrected)"
        }
    }
    fn listing(&self) -> &'static [ListingLine] {
        if self.convention == "edges" {
            &EDGES
        } else {
            &CENTRES
        }
    }
    fn notes(&self) -> &'static [&'static str] {
        &[
            "Below and left of the grid: the NDC axes, spanning the whole display surface. \
             Dashed lines link each NDC tick to where the mapping puts it on the device axis.",
            "centres: NDC's ends land on the screen's outer edges, −½ and W − ½, so the links \
             are straight and the NDC centre lands on the middle of the screen.",
            "edges (as the booklet prints, ys0 = 0, ys1 = height): every link leans half a \
             pixel right (and up), the NDC square (solid outline) sticks out of the screen, \
             and its upper-right corner maps to pixel (W, H), which does not exist.",
            "The OpenGL lines are the booklet's resize() corrected (ERRATA 1 and 2); steps \
             stop only at the mapping, lines 1–4.",
            "Drag p on the grid; its NDC coordinates follow.",
        ]
    }
    fn params(&self) -> Vec<Param> {
        let num = |name, v| Param {
            name,
            value: ParamValue::Num(v),
        };
        vec![
            num("xn", self.p[0]),
            num("yn", self.p[1]),
            Param {
                name: "range",
                value: ParamValue::Choice {
                    value: self.range,
                    options: RANGES,
                },
            },
            Param {
                name: "convention",
                value: ParamValue::Choice {
                    value: self.convention,
                    options: CONVENTIONS,
                },
            },
        ]
        .into_iter()
        .chain(screen_params(self.width, self.height))
        .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        let coord = |t: &str| -> Result<f64, String> {
            let v = parse_num(name, t)?;
            if v.abs() > 1e6 {
                Err(format!("{name}: {v} is outside ±1e6"))
            } else {
                Ok(v)
            }
        };
        match name {
            "xn" => self.p[0] = coord(text)?,
            "yn" => self.p[1] = coord(text)?,
            "range" => self.range = parse_choice(name, text, RANGES)?,
            "convention" => self.convention = parse_choice(name, text, CONVENTIONS)?,
            _ => {
                return Err(format!(
                    "unknown parameter '{name}' (this lesson takes xn yn range convention width \
                     height)"
                ))
            }
        }
        Ok(())
    }
    fn reset(&mut self) {
        *self = Self::default();
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let screen = self.screen();
        for (k, name) in POINTS.iter().enumerate() {
            let n = self.point(k);
            let mut vars: Vec<Var> = vec![
                ("point", Value::Text(name)),
                ("xn", Value::Num(n[0])),
                ("yn", Value::Num(n[1])),
            ];
            let xs = self.to_device(n[0], screen.width);
            vars.push(("xs", Value::Num(xs)));
            trace.step(1, || vars.clone());
            let ys = self.to_device(n[1], screen.height);
            vars.push(("ys", Value::Num(ys)));
            trace.step(2, || vars.clone());
            let (x, y) = (to_pixel(round_half_up(xs)), to_pixel(round_half_up(ys)));
            vars.push(("pixel", Value::Pixel(x, y)));
            trace.step(3, || vars.clone());
            let on = screen.contains(x, y);
            if on {
                let [r, g, b] = POINT_RGB[k];
                trace.plot(Fragment {
                    x,
                    y,
                    rgba: [r, g, b, 1.0],
                });
            }
            vars.push(("on the screen", Value::Bool(on)));
            trace.step(4, || vars.clone());
        }
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let s = self.screen();
        vec![Handle {
            name: "p",
            at: [
                self.to_device(self.p[0], s.width),
                self.to_device(self.p[1], s.height),
            ],
            rgb: POINT_RGB[0],
        }]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if index != 0 || !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        let s = self.screen();
        let round = |v: f64| ((v * 1000.0).round() / 1000.0).clamp(-1e6, 1e6);
        self.p = [
            round(self.to_ndc(to[0], s.width)),
            round(self.to_ndc(to[1], s.height)),
        ];
    }
    fn margin(&self) -> f64 {
        AXIS_GAP + 1.0
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let s = self.screen();
        let (w, h) = (s.width as f64, s.height as f64);
        let (n0, n1) = self.ends();
        // The display surface, along each axis: from −½ to size − ½.
        let surface = |n: f64, size: f64| -0.5 + (n - n0) / (n1 - n0) * size;
        let (ax_y, ax_x) = (-0.5 - AXIS_GAP, -0.5 - AXIS_GAP);
        let mut marks = vec![
            Mark::Segment {
                from: [-0.5, ax_y],
                to: [w - 0.5, ax_y],
                role: Role::Ideal,
            },
            Mark::Segment {
                from: [ax_x, -0.5],
                to: [ax_x, h - 0.5],
                role: Role::Ideal,
            },
            Mark::Label {
                at: [w - 0.4, ax_y],
                text: "xn".into(),
            },
            Mark::Label {
                at: [ax_x - 0.2, h - 0.1],
                text: "yn".into(),
            },
        ];
        for (n, label) in self.ticks() {
            let (sx, sy) = (surface(n, w), surface(n, h));
            let (dx, dy) = (self.to_device(n, s.width), self.to_device(n, s.height));
            marks.push(Mark::Segment {
                from: [sx, ax_y - 0.15],
                to: [sx, ax_y + 0.15],
                role: Role::Ideal,
            });
            marks.push(Mark::Label {
                at: [sx - 0.1, ax_y - 0.45],
                text: label.into(),
            });
            marks.push(Mark::Segment {
                from: [sx, ax_y],
                to: [dx, -0.5],
                role: Role::Extension,
            });
            marks.push(Mark::Segment {
                from: [ax_x - 0.15, sy],
                to: [ax_x + 0.15, sy],
                role: Role::Ideal,
            });
            marks.push(Mark::Label {
                at: [ax_x - 0.85, sy],
                text: label.into(),
            });
            marks.push(Mark::Segment {
                from: [ax_x, sy],
                to: [-0.5, dy],
                role: Role::Extension,
            });
        }
        // The NDC square's image.
        let (a, b) = (self.to_device(n0, s.width), self.to_device(n1, s.width));
        let (c, d) = (self.to_device(n0, s.height), self.to_device(n1, s.height));
        marks.push(Mark::Polyline {
            points: vec![[a, c], [b, c], [b, d], [a, d], [a, c]],
            role: Role::Ideal,
        });
        // The current point, linked to its place on both NDC axes.
        let num = |name| match step.var(name) {
            Some(Value::Num(v)) => Some(*v),
            _ => None,
        };
        if let (Some(xn), Some(xs)) = (num("xn"), num("xs")) {
            let ys = num("ys");
            let at = [xs, ys.unwrap_or(-0.5)];
            marks.push(Mark::Segment {
                from: [surface(xn, w), ax_y],
                to: at,
                role: Role::Focus,
            });
            if let (Some(yn), Some(ys)) = (num("yn"), ys) {
                marks.push(Mark::Segment {
                    from: [ax_x, surface(yn, h)],
                    to: [xs, ys],
                    role: Role::Focus,
                });
                marks.push(Mark::Point {
                    at: [xs, ys],
                    label: "(xs, ys)",
                    role: Role::Current,
                });
            }
        }
        if let Some(Value::Pixel(x, y)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *x, y: *y });
        }
        marks
    }
}
