//! Lesson `perspective`: §1.6.1, perspective-correct (hyperbolic) interpolation.

use super::params::{parse_color, parse_num, unknown_input};
use super::{
    fixed, line, screen_field, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::perspective::{perspective_line, HPoint};
use crate::algo::{PVec, Screen};
use crate::trace::{Step, Trace, Value};

/// The listing: map to hyperbolic space, Algorithm 1.1 on p′, divide back at each pixel.
pub const LISTING: [ListingLine; 9] = [
    line(1, 0, "p′ ⇐ (x/w, y/w, 1/w, r/w, g/w, b/w) for both ends"),
    line(
        2,
        0,
        "pick i and order the ends as Algorithm 1.1 (lines 1–10)",
    ),
    fixed(
        3,
        0,
        "dp ⇐ Δp′ ÷ Δp′_i   (stop if Δp′_i = 0)",
        "Added, as Algorithm 1.1's line 11: when Δp′_i = 0 both ends fall on one screen \
         point and this division is 0 ÷ 0; the booklet does not say, so the app stops and \
         draws nothing (ERRATA 4a).",
    ),
    fixed(
        4,
        0,
        "dp0 ⇐ (max(⌈p1′_i⌉, 0) − p1′_i) dp",
        "§1.8's version of this line: Algorithm 1.1's §1.4.1 form, which §1.6.1 uses, is \
         (⌈p1′_i⌉ − p1′_i) dp. Starting at the first column on the screen keeps the work \
         bounded by the screen.",
    ),
    line(5, 0, "q ⇐ p1′ + dp0"),
    fixed(
        6,
        0,
        "while q_i < min(p2′_i, size_i) do   — “<”, not “≤”",
        "§1.8: the loop also ends at the screen's edge (Algorithm 1.1, which §1.6.1 runs on \
         p′, stops at p2′_i only). The excluded end is the one with the larger i, whichever \
         end was given first (ERRATA 4c).",
    ),
    fixed(
        7,
        1,
        "w ⇐ 1 ÷ q_(1/w);  (r, g, b) ⇐ (q_(r/w), q_(g/w), q_(b/w)) · w",
        "Only the attributes are divided back; the screen position x/w, y/w stays as it is \
         (ERRATA 8). In the booklet's worked example this gives the middle pixel \
         (0, 0, 3/2, 1, ¾, ¼); the booklet prints (0, 0, 1, ¾, 0, ¼), but r is 1 at both ends \
         so it cannot be ¾, and g = 0 would be the far end's colour (ERRATA 9). The preset \
         'booklet example' shows it at pixel 10.",
    ),
    fixed(
        8,
        1,
        "plotPixel(round(q_x), round(q_y), (r, g, b))",
        "round(v) is ⌊v + ½⌋ here: the booklet does not say, and banker's rounding would \
         change which pixels are drawn (ERRATA 4b). Pixels off the screen in j are skipped, \
         and each colour channel is clamped to [0, 1].",
    )
    .writes(),
    line(9, 1, "q ⇐ q + dp"),
];

/// The lesson: two homogeneous end points with colours.
#[derive(Clone, Debug, PartialEq)]
pub struct Perspective {
    /// The ends as `(x, y, w)`, drawn at `(x/w, y/w)`.
    pub p: [[f64; 3]; 2],
    /// Their colours.
    pub c: [[f64; 3]; 2],
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Perspective {
    /// The booklet's worked example, `(−1, 0, 1 | 1, 1, 0) → (3, 0, 3 | 1, 0, 1)`, scaled by 8
    /// and moved onto the screen (x/w + 10, y/w + 4): its middle pixel x = 0 is pixel 10 here.
    fn default() -> Self {
        Self {
            p: [[2.0, 4.0, 1.0], [54.0, 12.0, 3.0]],
            c: [[1.0, 1.0, 0.0], [1.0, 0.0, 1.0]],
            screen: Screen::new(24, 9),
        }
    }
}

const NAMES: [[&str; 4]; 2] = [["x0", "y0", "w0", "c0"], ["x1", "y1", "w1", "c1"]];

impl Perspective {
    fn point(&self, k: usize) -> HPoint {
        let [x, y, w] = self.p[k];
        let [r, g, b] = self.c[k];
        PVec([x, y, w, r, g, b])
    }

    fn screen_at(&self, k: usize) -> [f64; 2] {
        let [x, y, w] = self.p[k];
        [x / w, y / w]
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "perspective",
    section: "1.6.1",
    title: "Perspective-correct interpolation",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§1.6.1 — hyperbolic interpolation along a line",
        listing: &LISTING,
    }],
    notes: &[
        "Each end is (x, y, w) with a colour; it is drawn at (x/w, y/w). A larger w is \
         farther away.",
        "The pixels written carry the perspective-correct colour. The strip two rows below \
         shows, for comparison, the colour plain linear interpolation across the screen \
         would give: the far end's colour takes over too early.",
        "The default is the booklet's worked example, scaled by 8 and moved onto the \
         screen; its middle pixel is pixel 10.",
        "The handles p1 and p2 are the ends of the booklet's worked example, which calls them \
         p0 and p1; line 1 maps them to p1′ and p2′, and line 2 orders those along i as \
         Algorithm 1.1 does, p1′ the end with the smaller i.",
    ],
};
impl Lesson for Perspective {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        const DOCS: [[&str; 4]; 2] = [
            [
                "x of the first end point before the divide (drawn at x/w)",
                "y of the first end point before the divide (drawn at y/w)",
                "the first end point's w (its depth; > 0: in front of the eye)",
                "the first end point's colour",
            ],
            [
                "x of the second end point before the divide (drawn at x/w)",
                "y of the second end point before the divide (drawn at y/w)",
                "the second end point's w (its depth; > 0: in front of the eye)",
                "the second end point's colour",
            ],
        ];
        const RANGES: [&str; 3] = ["any", "any", "> 0"];
        let mut out = Vec::with_capacity(10);
        for (k, names) in NAMES.iter().enumerate() {
            for (n, name) in names.iter().take(3).enumerate() {
                out.push(Param::num(name, self.p[k][n], RANGES[n], DOCS[k][n]));
            }
            out.push(Param::color(names[3], self.c[k], DOCS[k][3]));
        }
        out
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        for (k, names) in NAMES.iter().enumerate() {
            if let Some(n) = names.iter().position(|m| *m == name) {
                if n == 3 {
                    self.c[k] = parse_color(name, text)?;
                } else {
                    let v = parse_num(name, text)?;
                    if n == 2 && v <= 0.0 {
                        return Err(format!(
                            "{name}: w must be > 0 (the point must be in front of the eye)"
                        ));
                    }
                    self.p[k][n] = v;
                }
                return Ok(());
            }
        }
        Err(unknown_input(name, &self.params()))
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        perspective_line(self.point(0), self.point(1), self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        // Algorithm 1.1's names for the ends, which the listing maps to p1′ and p2′.
        ["p1", "p2"]
            .iter()
            .enumerate()
            .map(|(k, name)| Handle {
                name,
                at: self.screen_at(k),
                rgb: self.c[k],
                hollow: false,
                away_from: None,
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if index > 1 || !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        // Keep w: move the screen position by moving x and y.
        let w = self.p[index][2];
        let round = |v: f64| (v * 100.0).round() / 100.0;
        self.p[index][0] = round(to[0]) * w;
        self.p[index][1] = round(to[1]) * w;
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let (a, b) = (self.screen_at(0), self.screen_at(1));
        let mut marks = vec![Mark::segment(a, b, Role::Ideal)];
        // The comparison strip: linear colours for the columns done so far, two rows below.
        if let Some(Value::Pixel(px, py)) = step.var("pixel") {
            let strip = if *py >= 2 { py - 2 } else { py + 2 };
            let (lo, hi) = if a[0] <= b[0] { (a, b) } else { (b, a) };
            let (c_lo, c_hi) = if a[0] <= b[0] {
                (self.c[0], self.c[1])
            } else {
                (self.c[1], self.c[0])
            };
            let span = hi[0] - lo[0];
            if span > 0.0 && (b[0] - a[0]).abs() > (b[1] - a[1]).abs() {
                let first = lo[0].ceil().max(0.0) as i64;
                for x in first..=*px {
                    let t = (x as f64 - lo[0]) / span;
                    let rgb = std::array::from_fn(|k| c_lo[k] + t * (c_hi[k] - c_lo[k]));
                    marks.push(Mark::PixelFill { x, y: strip, rgb });
                }
                marks.push(Mark::Label {
                    at: [first as f64 - 0.4, strip as f64 - 0.9],
                    // Short: it must fit beside the strip on the smallest figure.
                    text: "plain linear (wrong)".into(),
                });
            }
            marks.push(Mark::PixelOutline { x: *px, y: *py });
        }
        if let Some(Value::Vector { values, .. }) = step.var("q") {
            let q = [values[0], values[1]];
            // On (or next to) an end, whose handle's name sits below and right of it, q's
            // name moves off the line to the side away from the handle's name and from the
            // comparison strip: two names at one place would read as one.
            let near = |e: [f64; 2]| (q[0] - e[0]).abs() < 1.0 && (q[1] - e[1]).abs() < 1.0;
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = dx.hypot(dy);
            let crowded = (near(a) || near(b)) && len > 0.0;
            marks.push(Mark::point(
                q,
                if crowded { "" } else { "q" },
                Role::Current,
            ));
            if crowded {
                let strip_above = matches!(step.var("pixel"), Some(Value::Pixel(_, py)) if *py < 2);
                // A normal of the line: up (or down, when the strip is above) for a shallow
                // line, left for a steep one.
                let (mut nx, mut ny) = (-dy / len, dx / len);
                let flip = if dx.abs() > dy.abs() {
                    (ny < 0.0) != strip_above
                } else {
                    nx > 0.0
                };
                if flip {
                    (nx, ny) = (-nx, -ny);
                }
                marks.push(Mark::label(
                    [q[0] + 0.9 * nx - 0.15, q[1] + 0.9 * ny],
                    "q".into(),
                ));
            }
        }
        marks
    }
}
