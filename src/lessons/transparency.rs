//! Lesson `transparency`: §1.7, blending transparent triangles, sorted, unsorted or by
//! per-pixel lists.

use super::params::{
    parse_choice, parse_num, parse_numbers, screen_params, set_screen, unknown_param,
};
use super::{
    fixed, full_view_factor, full_view_of, join, line, upscale_corners, About, FullView, Handle,
    Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::transparency::{transparency, Method, Surface, BACKGROUND};
use crate::algo::Screen;
use crate::trace::{Fragment, Step, Trace, Value};

const OPAQUE: [ListingLine; 3] = [
    line(1, 0, "every pixel: depth ⇐ ∞, colour ⇐ white"),
    line(
        2,
        0,
        "for each fragment (x, y, z) of the opaque triangles do",
    ),
    line(3, 1, "if z < depth[x, y]: colour ⇐ its colour, depth ⇐ z"),
];

const BLEND: [ListingLine; 3] = [
    line(5, 0, "for each of their fragments, in turn, do"),
    fixed(
        6,
        1,
        "if z < depth[x, y]: colour ⇐ α·src + (1 − α)·dst",
        "src is the fragment's colour, dst the colour already there. Depth is tested against \
         the opaque picture but not written, so a transparent surface never hides another \
         transparent one: their order alone decides the blend.",
    ),
    line(7, 1, "else discard it            — hidden"),
];

/// Whole triangles sorted far to near.
pub const SORTED: [ListingLine; 7] = join(
    OPAQUE,
    join::<1, 3, 4>(
        [fixed(
            4,
            0,
            "sort the transparent triangles far to near",
            "By each triangle's mean depth: right as long as they do not cut through each \
             other; where they do, no order of whole triangles is right everywhere.",
        )],
        BLEND,
    ),
);

/// Whole triangles in the order given.
pub const UNSORTED: [ListingLine; 7] = join(
    OPAQUE,
    join::<1, 3, 4>(
        [fixed(
            4,
            0,
            "keep the transparent triangles in the order given",
            "Not sorted: wherever a nearer one is drawn before a farther one, the farther is \
             blended over it as if it were in front. Compare with order = sorted.",
        )],
        BLEND,
    ),
);

/// Per-pixel fragment lists, sorted afterwards.
pub const PER_PIXEL: [ListingLine; 10] = join(
    OPAQUE,
    [
        line(4, 0, "keep the transparent triangles in the order given"),
        line(5, 0, "for each of their fragments, in turn, do"),
        line(
            6,
            1,
            "if z < depth[x, y]: append (z, triangle) to list[x, y]",
        ),
        line(7, 1, "else discard it            — hidden"),
        line(8, 0, "for each pixel with a list: sort it far to near"),
        line(9, 1, "colour ⇐ α·src + (1 − α)·colour, each in turn"),
        line(10, 1, "write colour[x, y]"),
    ],
);

const METHODS: &[&str] = &["sorted", "unsorted", "per-pixel"];
const CLEAR_NAMES: [&str; 3] = ["R", "G", "B"];
const CLEAR_RGB: [[f64; 3]; 3] = [[0.9, 0.1, 0.1], [0.1, 0.75, 0.2], [0.1, 0.3, 0.95]];
const OPAQUE_RGB: [f64; 3] = [0.902, 0.624, 0.0];
const WALL_RGB: [f64; 3] = [0.6, 0.6, 0.6];

/// The transparency lesson: a wall, an opaque triangle, three transparent ones.
#[derive(Clone, Debug, PartialEq)]
pub struct Transparency {
    /// The transparent triangles' corners, `x, y, z`, in the order given.
    pub clear: [[[f64; 3]; 3]; 3],
    /// The opaque triangle's corners.
    pub opaque: [[f64; 3]; 3],
    /// The transparent triangles' opacity.
    pub alpha: f64,
    /// How the transparent triangles are ordered.
    pub method: Method,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for Transparency {
    fn default() -> Self {
        Self {
            clear: [
                [[5.0, 2.0, 0.2], [15.0, 2.0, 0.2], [10.0, 11.0, 0.2]],
                [[2.0, 6.0, 0.6], [12.0, 6.0, 0.6], [7.0, 15.0, 0.6]],
                [[9.0, 6.0, 0.4], [19.0, 6.0, 0.4], [14.0, 15.0, 0.4]],
            ],
            opaque: [[13.0, 0.5, 0.5], [23.0, 3.0, 0.5], [18.0, 12.0, 0.5]],
            alpha: 0.5,
            method: Method::Sorted,
            width: 24,
            height: 16,
        }
    }
}

impl Transparency {
    /// Every surface, in the order given: the wall, the opaque triangle, R, G, B.
    pub fn surfaces(&self) -> Vec<Surface> {
        let (w, h) = (self.width as f64 - 0.5, self.height as f64 - 0.5);
        let mut s = vec![
            Surface {
                name: "wall",
                corners: [[-0.5, h, 0.95], [w, h, 0.95], [w, h * 0.45, 0.95]],
                rgb: WALL_RGB,
                alpha: 1.0,
            },
            Surface {
                name: "O (opaque)",
                corners: self.opaque,
                rgb: OPAQUE_RGB,
                alpha: 1.0,
            },
        ];
        s.extend((0..3).map(|k| Surface {
            name: CLEAR_NAMES[k],
            corners: self.clear[k],
            rgb: CLEAR_RGB[k],
            alpha: self.alpha,
        }));
        s
    }

    fn corners_mut(&mut self, index: usize) -> Option<&mut [[f64; 3]; 3]> {
        match index {
            0..=2 => Some(&mut self.clear[index]),
            3 => Some(&mut self.opaque),
            _ => None,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "transparency",
    section: "1.7",
    title: "Transparency",
    versions: &[
        Version {
            caption: "§1.7 — transparency: opaque first, then far to near",
            listing: &SORTED,
        },
        Version {
            caption: "§1.7 — transparency: unsorted (wrong)",
            listing: &UNSORTED,
        },
        Version {
            caption: "§1.7 — transparency: per-pixel fragment lists",
            listing: &PER_PIXEL,
        },
    ],
    notes: &[
        "R is nearest (z 0.2), B in the middle (0.4), G farthest (0.6), each half \
         transparent; the orange O is opaque at z 0.5, the grey wall at 0.95.",
        "sorted draws G, B, R. unsorted keeps R, G, B: where G or B overlaps R it is \
         blended over R as if it were nearer, so those overlaps take the wrong colour. \
         per-pixel sorts each pixel's own fragments, which stays right even when \
         triangles cut through each other (tilt one with its corners' z in the link), at \
         the cost of storing them all.",
        "O is opaque: R and B, nearer, are blended over it; a transparent fragment behind \
         it is discarded (drag G under O to see).",
    ],
};

impl Lesson for Transparency {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn version(&self) -> usize {
        match self.method {
            Method::Sorted => 0,
            Method::Unsorted => 1,
            Method::PerPixel => 2,
        }
    }
    fn outline_overdraw(&self) -> bool {
        false
    }
    fn params(&self) -> Vec<Param> {
        let corners = "9 numbers; x, y in -1e6..1e6, z in 0..1";
        let numbers = |name, c: &[[f64; 3]; 3], doc| {
            Param::numbers(name, c.iter().flatten().copied().collect(), corners, doc)
        };
        vec![
            numbers("r", &self.clear[0], "the red transparent triangle's corners, x,y,z ×3 (z 0 nearest); unsorted draws r, g, b in that order"),
            numbers("g", &self.clear[1], "the green transparent triangle's corners, x,y,z ×3"),
            numbers("b", &self.clear[2], "the blue transparent triangle's corners, x,y,z ×3"),
            numbers("o", &self.opaque, "the opaque triangle's corners, x,y,z ×3"),
            Param::num("alpha", self.alpha, "≥ 0, < 1", "the transparent triangles' opacity α (1 would be opaque)"),
            Param::choice(
                "order",
                match self.method {
                    Method::Sorted => "sorted",
                    Method::Unsorted => "unsorted",
                    Method::PerPixel => "per-pixel",
                },
                METHODS,
                "sorted: opaque first, then far to near; unsorted: as given (wrong); per-pixel: lists sorted afterwards",
            ),
        ]
        .into_iter()
        .chain(screen_params(self.width, self.height))
        .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        match name {
            "r" | "g" | "b" | "o" => {
                let v = parse_numbers(name, text, 9, -1e6..=1e6)?;
                if let Some(z) = v.chunks(3).map(|c| c[2]).find(|z| !(0.0..=1.0).contains(z)) {
                    return Err(format!("{name}: depth {z} is outside 0..1"));
                }
                let index = ["r", "g", "b", "o"].iter().position(|n| *n == name);
                if let Some(c) = index.and_then(|k| self.corners_mut(k)) {
                    for (corner, chunk) in c.iter_mut().zip(v.chunks(3)) {
                        corner.copy_from_slice(chunk);
                    }
                }
            }
            "alpha" => {
                let v = parse_num(name, text)?;
                if !(0.0..1.0).contains(&v) {
                    return Err(format!(
                        "alpha: {v} is outside 0..1 (1 would be opaque; use 0.99)"
                    ));
                }
                self.alpha = v;
            }
            "order" => {
                self.method = match parse_choice(name, text, METHODS)? {
                    "unsorted" => Method::Unsorted,
                    "per-pixel" => Method::PerPixel,
                    _ => Method::Sorted,
                }
            }
            _ => return Err(unknown_param(name, "r g b o alpha order width height")),
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        transparency(&self.surfaces(), self.method, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        const NAMES: [[&str; 3]; 4] = [
            ["R0", "R1", "R2"],
            ["G0", "G1", "G2"],
            ["B0", "B1", "B2"],
            ["O0", "O1", "O2"],
        ];
        let all = [self.clear[0], self.clear[1], self.clear[2], self.opaque];
        let rgb = [CLEAR_RGB[0], CLEAR_RGB[1], CLEAR_RGB[2], OPAQUE_RGB];
        (0..4)
            .flat_map(|k| {
                (0..3).map(move |c| Handle {
                    name: NAMES[k][c],
                    at: [all[k][c][0], all[k][c][1]],
                    rgb: rgb[k],
                })
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        if let Some(c) = self.corners_mut(index / 3) {
            c[index % 3][0] = to[0].clamp(-1e6, 1e6);
            c[index % 3][1] = to[1].clamp(-1e6, 1e6);
        }
    }
    fn full_view(&self) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        (big.width, big.height) = (self.width * k, self.height * k);
        upscale_corners(
            big.clear.iter_mut().flatten().chain(big.opaque.iter_mut()),
            k,
        );
        let mut out: Vec<Fragment> = Vec::new();
        transparency(&big.surfaces(), big.method, big.screen(), &mut out);
        Some(full_view_of(big.screen(), &out, BACKGROUND, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let current = match step.var("triangle") {
            Some(Value::Text(t)) => Some(*t),
            _ => None,
        };
        let mut marks = Vec::new();
        for s in self.surfaces().iter().skip(1) {
            let c = s.corners;
            marks.push(Mark::Polyline {
                points: [0, 1, 2, 0].iter().map(|&i| [c[i][0], c[i][1]]).collect(),
                role: if current == Some(s.name) {
                    Role::Focus
                } else {
                    Role::Ideal
                },
            });
            let centroid = [
                (c[0][0] + c[1][0] + c[2][0]) / 3.0,
                (c[0][1] + c[1][1] + c[2][1]) / 3.0,
            ];
            marks.push(Mark::Label {
                at: centroid,
                text: format!("{} z {:.2}", &s.name[..1], s.mean_depth()).into(),
            });
        }
        if let Some(Value::Pixel(x, y)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *x, y: *y });
        }
        marks
    }
}
