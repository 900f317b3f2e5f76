//! Lesson `ndc`: §1.2, from normalized device coordinates to device coordinates, drawn as two
//! pairs of linked axes, with the pixel-centre and pixel-edge choice (ERRATA 1–3).

use super::params::{parse_choice, parse_coord, unknown_input};
use super::{
    fixed, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine, Mark, Param,
    Role, Version,
};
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
    fixed(
        1,
        0,
        "xs ⇐ xs0 + (xn − xn0)(xs1 − xs0) ÷ (xn1 − xn0)",
        "The booklet gives the y relation only, as (ys − ys0)(yn1 − yn0) = (yn − yn0)(ys1 − \
         ys0); lines 1 and 2 are it solved for the device coordinate, for x and for y.",
    ),
    line(2, 0, "ys ⇐ ys0 + (yn − yn0)(ys1 − ys0) ÷ (yn1 − yn0)"),
    fixed(
        3,
        0,
        "pixel ⇐ (round(xs), round(ys))",
        "Added: round(v) = ⌊v + ½⌋, the pixel whose half-open square [x − ½, x + ½) × [y − ½, \
         y + ½) holds (xs, ys). A point on a square's left or bottom edge is in it, one on \
         its right or top edge in the next pixel out, as with a triangle's edges; so the \
         screen's own right and top edges, x = W − ½ and y = H − ½, belong to no pixel on \
         the screen.",
    ),
    fixed(
        4,
        0,
        "plot it if it is on the screen",
        "Added: the booklet only maps coordinates. The app plots the pixel to show where the \
         point lands, if that pixel exists: 0 ≤ x < W and 0 ≤ y < H.",
    )
    .writes(),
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
             ends must go (ERRATA 3). Then each pixel centre's NDC lands on that centre, and \
             NDC's upper-right corner lands exactly on the screen's corner (W − ½, H − ½), \
             which the half-open pixels give to pixel (W, H), off the screen (line 3).",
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

/// The points the trace maps, in order: the draggable one first, then NDC's centre, its two
/// corners, and the NDC of the two corner pixels' centres.
pub const POINTS: [&str; 6] = [
    "p",
    "the NDC centre",
    "lower-left corner",
    "upper-right corner",
    "lower-left pixel's centre",
    "upper-right pixel's centre",
];
const POINT_RGB: [[f64; 3]; 6] = {
    use crate::algo::okabe_ito::{BLUE, GREY, ORANGE, PURPLE, SKY_BLUE, VERMILLION};
    [BLUE, GREY, ORANGE, VERMILLION, PURPLE, SKY_BLUE]
};

/// What line 4 finds for the corners and corner pixels' centres (points 2–5), and why, with
/// pixel centres at integers (`centres`).
const WHY_CENTRES: [&str; 4] = [
    "NDC's corner lands on the screen's corner (−½, −½): the lower-left corner of pixel \
     (0, 0), which that pixel's half-open square holds",
    "NDC's corner lands on the screen's corner (W − ½, H − ½): the lower-left corner of \
     pixel (W, H), as pixels are half-open, so it is just off the screen. NDC is a closed \
     square; its top and right edges, like a triangle's, fill no pixel, while every point \
     strictly inside it lands on the screen",
    "the NDC of pixel (0, 0)'s centre lands on that centre, (0, 0)",
    "the NDC of pixel (W − 1, H − 1)'s centre lands on that centre: the last pixel on the \
     screen",
];

/// The same, with NDC's ends on device 0 and W as the booklet prints (`edges`).
const WHY_EDGES: [&str; 4] = [
    "NDC's corner lands on (0, 0), the centre of pixel (0, 0), half a pixel in from the \
     screen's corner (−½, −½)",
    "NDC's corner lands on (W, H), the centre of pixel (W, H), a whole pixel off the screen: \
     with these ends the last half pixel of NDC, device W − ½ to W (and H − ½ to H), lands \
     off the screen",
    "the NDC of pixel (0, 0)'s centre lands on (½, ½), a corner shared by four pixels: exactly \
     halfway, so which pixel it rounds to is decided by the round-off in xs and ys (halves \
     up would give (1, 1)). With centres at integers it lands on (0, 0)",
    "the NDC of pixel (W − 1, H − 1)'s centre lands on (W − ½, H − ½), the screen's own \
     corner: exactly halfway again, so round-off decides between pixel (W − 1, H − 1) and \
     (W, H), off the screen (halves up). With centres at integers it lands on (W − 1, H − 1)",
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
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Ndc {
    fn default() -> Self {
        Self {
            p: [0.3, -0.45],
            range: "-1..1",
            convention: "centres",
            screen: Screen::new(8, 6),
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
    pub fn point(&self, k: usize) -> [f64; 2] {
        let (n0, n1) = self.ends();
        let s = self.screen();
        // The NDC of pixel `i`'s centre along an axis of `size` pixels: i + ½ of size equal
        // parts of [n0, n1].
        let centre = |i: i64, size: i64| n0 + (i as f64 + 0.5) * (n1 - n0) / size as f64;
        match k {
            0 => self.p,
            1 => [(n0 + n1) / 2.0; 2],
            2 => [n0, n0],
            3 => [n1, n1],
            4 => [centre(0, s.width), centre(0, s.height)],
            _ => [centre(s.width - 1, s.width), centre(s.height - 1, s.height)],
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

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ndc",
    section: "1.2",
    title: "Normalized device coordinates",
    resizable: true,
    listed_by: &["convention"],
    versions: &[
        Version {
            caption: "§1.2 — NDC to device, ends on the screen's edges (corrected)",
            listing: &CENTRES,
        },
        Version {
            caption: "§1.2 — NDC to device, ends on 0 and W as printed",
            listing: &EDGES,
        },
    ],
    notes: &[
        "Below and left of the grid: the NDC axes, spanning the whole display surface. \
         Dashed lines link each NDC tick to where the mapping puts it on the device axis.",
        "centres: NDC's ends land on the screen's outer edges, −½ and W − ½, so the links \
         are straight, the NDC square's image (solid outline) is the screen's outline, and \
         the NDC centre lands on the middle of the screen. Each pixel centre's NDC lands on \
         that centre.",
        "The corners: pixels are half-open squares, [x − ½, x + ½) × [y − ½, y + ½), while \
         NDC is a closed square. NDC's lower-left corner lands on (−½, −½), which pixel \
         (0, 0) holds; its upper-right corner lands on (W − ½, H − ½), which belongs to \
         pixel (W, H), just off the screen (line 4 says so), as a triangle's top and right \
         edges fill no pixel. Every point strictly inside NDC lands on the screen; the \
         last two points traced, the corner pixels' centres, land on (0, 0) and \
         (W − 1, H − 1).",
        "edges (as the booklet prints, ys0 = 0, ys1 = height): every link leans half a \
         pixel right (and up) and the NDC square's image is the screen moved half a pixel \
         right and up. Its lower-left corner lands on the centre of pixel (0, 0), its \
         upper-right one on the centre of pixel (W, H), a whole pixel off the screen, and \
         NDC's last half pixel along each axis lands off the screen too. Each pixel \
         centre's NDC lands on a pixel corner, halfway between pixels, where round-off \
         picks the pixel.",
        "The OpenGL lines are the booklet's resize() corrected (ERRATA 1 and 2); steps \
         stop only at the mapping, lines 1–4.",
        "Drag p on the grid; its NDC coordinates follow.",
    ],
};
impl Lesson for Ndc {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![
            Param::num("xn", self.p[0], "-1e6..1e6", "x of the point, in normalized device coordinates"),
            Param::num("yn", self.p[1], "-1e6..1e6", "y of the point, in normalized device coordinates"),
            Param::choice("range", self.range, RANGES, "the NDC range that maps onto the screen"),
            Param::choice("convention", self.convention, CONVENTIONS, "centres: pixel centres at integers, NDC's ends on the outer edges; edges: the booklet's ys0 = 0, ys1 = height"),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let coord = |t: &str| parse_coord(name, t);
        match name {
            "xn" => self.p[0] = coord(text)?,
            "yn" => self.p[1] = coord(text)?,
            "range" => self.range = parse_choice(name, text, RANGES)?,
            "convention" => self.convention = parse_choice(name, text, CONVENTIONS)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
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
            let ties: Vec<Var> = crate::trace::tie_var("xs near a half", xs)
                .into_iter()
                .chain(crate::trace::tie_var("ys near a half", ys))
                .collect();
            let plain = vars.len();
            vars.extend(ties);
            trace.step(3, || vars.clone());
            // The tie is this line's: the next steps do not round.
            vars.truncate(plain);
            let on = screen.contains(x, y);
            vars.push(("on the screen", Value::Bool(on)));
            if k >= 2 {
                let why = if self.convention == "edges" {
                    WHY_EDGES
                } else {
                    WHY_CENTRES
                };
                vars.push(("why", Value::Text(why[k - 2])));
            }
            // The step first: a pixel belongs to the step before it (line 4 writes it).
            trace.step(4, || vars.clone());
            if on {
                let [r, g, b] = POINT_RGB[k];
                trace.plot(Fragment {
                    x,
                    y,
                    rgba: [r, g, b, 1.0],
                });
            }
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
            hollow: false,
            away_from: None,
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
            Mark::segment([-0.5, ax_y], [w - 0.5, ax_y], Role::Ideal),
            Mark::segment([ax_x, -0.5], [ax_x, h - 0.5], Role::Ideal),
            Mark::label([w - 0.4, ax_y], "xn".into()),
            Mark::label([ax_x - 0.2, h - 0.1], "yn".into()),
        ];
        for (n, label) in self.ticks() {
            let (sx, sy) = (surface(n, w), surface(n, h));
            let (dx, dy) = (self.to_device(n, s.width), self.to_device(n, s.height));
            marks.push(Mark::segment(
                [sx, ax_y - 0.15],
                [sx, ax_y + 0.15],
                Role::Ideal,
            ));
            marks.push(Mark::label([sx - 0.1, ax_y - 0.45], label.into()));
            marks.push(Mark::segment([sx, ax_y], [dx, -0.5], Role::Extension));
            marks.push(Mark::segment(
                [ax_x - 0.15, sy],
                [ax_x + 0.15, sy],
                Role::Ideal,
            ));
            marks.push(Mark::label([ax_x - 0.85, sy], label.into()));
            marks.push(Mark::segment([ax_x, sy], [-0.5, dy], Role::Extension));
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
            marks.push(Mark::segment([surface(xn, w), ax_y], at, Role::Focus));
            if let (Some(yn), Some(ys)) = (num("yn"), ys) {
                marks.push(Mark::segment([ax_x, surface(yn, h)], [xs, ys], Role::Focus));
                // p's own handle is named below and right of it: the point's name goes above
                // it then, so that the two names do not print over each other.
                let on_handle = step.var("point") == Some(&Value::Text(POINTS[0]));
                marks.push(Mark::point(
                    [xs, ys],
                    if on_handle { "" } else { "(xs, ys)" },
                    Role::Current,
                ));
                if on_handle {
                    marks.push(Mark::label([xs + 0.2, ys + 0.8], "(xs, ys)".into()));
                }
            }
        }
        marks.extend(step_pixel_mark(step));
        marks
    }
}
