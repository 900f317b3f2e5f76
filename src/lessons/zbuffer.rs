//! Lesson `zbuffer`: §1.7, depth buffering, fragment by fragment.

use super::params::{parse_choice, parse_numbers, screen_params, set_screen, unknown_param};
use super::{
    depth_triangle_marks, fixed, full_view_factor, full_view_of, line, upscale_corners, About,
    FullView, Handle, Lesson, ListingLine, Mark, Param, Version,
};
use crate::algo::zbuffer::{zbuffer, DepthTriangle, Show};
use crate::algo::Screen;
use crate::trace::{Fragment, Step, Trace, Value};

/// The listing, in the app's words (§1.7 describes it in prose).
pub const LISTING: [ListingLine; 7] = [
    line(1, 0, "every pixel: depth ⇐ ∞, colour ⇐ background"),
    line(2, 0, "for each triangle, in the draw order, do"),
    fixed(
        3,
        1,
        "for each fragment (x, y, z) of it do",
        "The fragments come from Algorithm 1.2; z is interpolated with the position by the same double DDA. It is z/w already, so \
         linear interpolation on the screen is exact; depth is not divided back (ERRATA 8).",
    ),
    line(4, 2, "if z < depth[x, y] then     — nearer?"),
    line(5, 3, "colour[x, y] ⇐ its colour;  depth[x, y] ⇐ z"),
    line(6, 2, "else discard it"),
    line(7, 0, "show the colour buffer (or the depth buffer)"),
];

const NAMES: [&str; 3] = ["A", "B", "C"];
const RGB: [[f64; 3]; 3] = [
    [0.902, 0.624, 0.0],
    [0.337, 0.706, 0.914],
    [0.0, 0.620, 0.451],
];
const ORDERS: &[&str] = &["ABC", "ACB", "BAC", "BCA", "CAB", "CBA"];
const COUNTS: &[&str] = &["3", "2"];
const SHOWS: &[&str] = &["colour", "depth"];

/// The depth-buffer lesson: two or three interpenetrating triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct ZBuffer {
    /// Each triangle's corners, `x, y, z`.
    pub corners: [[[f64; 3]; 3]; 3],
    /// How many of the triangles are drawn (2 or 3).
    pub count: usize,
    /// The draw order, as triangle names (`"BCA"`); with two triangles C is skipped.
    pub order: &'static str,
    /// What the pixels show.
    pub show: Show,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for ZBuffer {
    fn default() -> Self {
        Self {
            corners: [
                [[1.0, 2.0, 0.15], [21.0, 4.0, 0.85], [7.0, 14.5, 0.5]],
                [[3.0, 11.0, 0.9], [22.5, 13.0, 0.2], [13.0, 0.5, 0.45]],
                [[9.0, 1.0, 0.3], [17.0, 15.0, 0.3], [2.0, 8.0, 0.7]],
            ],
            count: 3,
            order: "ABC",
            show: Show::Colour,
            width: 24,
            height: 16,
        }
    }
}

impl ZBuffer {
    /// The triangles in draw order.
    pub fn triangles(&self) -> Vec<DepthTriangle> {
        self.order
            .chars()
            .filter_map(|c| NAMES.iter().position(|n| n.starts_with(c)))
            .filter(|&k| k < self.count)
            .map(|k| DepthTriangle {
                name: NAMES[k],
                corners: self.corners[k],
                rgb: RGB[k],
            })
            .collect()
    }
}

impl ZBuffer {
    /// The draw order as it applies: with two triangles, C is left out.
    fn order_shown(&self) -> &'static str {
        if self.count == 3 {
            return self.order;
        }
        if self.order.find('A') < self.order.find('B') {
            "AB"
        } else {
            "BA"
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "zbuffer",
    section: "1.7",
    title: "Depth buffer",
    versions: &[Version {
        caption: "§1.7 — depth buffering (z-buffering)",
        listing: &LISTING,
    }],
    notes: &[
        "Depth z runs from 0 (nearest) to 1 (farthest); each corner's z is printed beside \
         it. The triangles cut through each other, so no order of whole triangles could \
         draw them right: only a per-pixel test can.",
        "Change the draw order: the counts of written and discarded fragments change, the \
         picture does not (up to exact ties, where the first drawn stays).",
        "show = depth draws the depth buffer itself: dark is near, light is far.",
        "Outlined pixels were written more than once: a nearer fragment replaced an \
         earlier one.",
        "Drag the corners; change a depth with the corners' z in the link, e.g. \
         a=1,2,0.15,21,4,0.85,7,14.5,0.5.",
    ],
};

impl Lesson for ZBuffer {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn params(&self) -> Vec<Param> {
        const DOCS: [&str; 3] = [
            "triangle A's corners, x,y,z ×3 (device x, y; depth z, 0 nearest)",
            "triangle B's corners, x,y,z ×3",
            "triangle C's corners, x,y,z ×3",
        ];
        let mut p: Vec<Param> = (0..self.count)
            .map(|k| {
                Param::numbers(
                    ["a", "b", "c"][k],
                    self.corners[k].iter().flatten().copied().collect(),
                    "9 numbers; x, y in -1e6..1e6, z in 0..1",
                    DOCS[k],
                )
            })
            .collect();
        p.push(Param::choice(
            "count",
            COUNTS[3 - self.count],
            COUNTS,
            "how many triangles: A, B and C, or A and B",
        ));
        p.push(Param::choice(
            "order",
            self.order,
            ORDERS,
            "the order the triangles are drawn in (it changes the steps, not the picture)",
        ));
        p.push(Param::choice(
            "show",
            match self.show {
                Show::Colour => "colour",
                Show::Depth => "depth",
            },
            SHOWS,
            "draw the colour buffer, or the depth buffer as grey",
        ));
        p.into_iter()
            .chain(screen_params(self.width, self.height))
            .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        match name {
            "a" | "b" | "c" => {
                let k = usize::from(name.as_bytes()[0] - b'a');
                let v = parse_numbers(name, text, 9, -1e6..=1e6)?;
                let mut corners = [[0.0; 3]; 3];
                for (c, chunk) in corners.iter_mut().zip(v.chunks(3)) {
                    if !(0.0..=1.0).contains(&chunk[2]) {
                        return Err(format!(
                            "{name}: depth {} is outside 0..1 (each corner is x,y,z; z = 0 \
                             is nearest)",
                            chunk[2]
                        ));
                    }
                    c.copy_from_slice(chunk);
                }
                self.corners[k] = corners;
            }
            "count" => {
                self.count = if parse_choice(name, text, COUNTS)? == "2" {
                    2
                } else {
                    3
                }
            }
            "order" => self.order = parse_choice(name, text, ORDERS)?,
            "show" => {
                self.show = match parse_choice(name, text, SHOWS)? {
                    "depth" => Show::Depth,
                    _ => Show::Colour,
                }
            }
            _ => return Err(unknown_param(name, "a b c count order show width height")),
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        zbuffer(
            &self.triangles(),
            self.order_shown(),
            self.show,
            self.screen(),
            &mut trace,
        );
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        const CORNER: [[&str; 3]; 3] = [["A0", "A1", "A2"], ["B0", "B1", "B2"], ["C0", "C1", "C2"]];
        (0..self.count)
            .flat_map(|k| {
                (0..3).map(move |c| Handle {
                    name: CORNER[k][c],
                    at: [self.corners[k][c][0], self.corners[k][c][1]],
                    rgb: RGB[k],
                })
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) || index >= 3 * self.count {
            return;
        }
        let c = &mut self.corners[index / 3][index % 3];
        c[0] = to[0].clamp(-1e6, 1e6);
        c[1] = to[1].clamp(-1e6, 1e6);
    }
    fn full_view(&self) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        (big.width, big.height) = (self.width * k, self.height * k);
        upscale_corners(big.corners.iter_mut().flatten(), k);
        let mut out: Vec<Fragment> = Vec::new();
        zbuffer(
            &big.triangles(),
            big.order_shown(),
            big.show,
            big.screen(),
            &mut out,
        );
        Some(full_view_of(big.screen(), &out, [1.0, 1.0, 1.0], k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let current = match step.var("triangle") {
            Some(Value::Text(t)) => Some(*t),
            _ => None,
        };
        let mut marks = Vec::new();
        for (&c, name) in self.corners.iter().zip(NAMES).take(self.count) {
            marks.extend(depth_triangle_marks(&c, current == Some(name)));
            let centroid = [
                (c[0][0] + c[1][0] + c[2][0]) / 3.0,
                (c[0][1] + c[1][1] + c[2][1]) / 3.0,
            ];
            marks.push(Mark::Label {
                at: centroid,
                text: name.into(),
            });
        }
        if let Some(Value::Pixel(x, y)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *x, y: *y });
        }
        marks
    }
}
