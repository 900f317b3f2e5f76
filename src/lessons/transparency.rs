//! Lesson `transparency`: §1.7, blending transparent triangles, sorted, unsorted or by
//! per-pixel lists.

use super::depth_scene::{
    centroid_label, depth_scene_methods, marks, outline, DepthLesson, DepthScene, TriangleInput,
};
use super::params::{parse_choice, parse_num, unknown_input};
use super::{fixed, join, line, About, Lesson, ListingLine, Mark, Param, Version};
use crate::algo::transparency::{mean_depth, transparency, Method, Surface, BACKGROUND};
use crate::trace::{Recorder, Step, Value};

const OPAQUE: [ListingLine; 3] = [
    line(1, 0, "every pixel: depth ⇐ ∞, colour ⇐ white"),
    line(
        2,
        0,
        "for each fragment (x, y, z) of the opaque triangles do",
    ),
    line(3, 1, "if z < depth[x, y]: colour ⇐ its colour, depth ⇐ z").writes(),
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
    )
    .writes(),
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
        line(10, 1, "write colour[x, y]").writes(),
    ],
);

const METHODS: &[&str] = &["sorted", "unsorted", "per-pixel"];
/// The transparent triangles R, G, B, then the opaque one O: the inputs' order.
const TRIANGLES: [TriangleInput; 4] = [
    TriangleInput {
        name: "R",
        input: "r",
        doc: "the red transparent triangle's corners, x,y,z ×3 (z 0 nearest); unsorted \
              draws r, g, b in that order",
        handles: ["R0", "R1", "R2"],
        rgb: [0.9, 0.1, 0.1],
    },
    TriangleInput {
        name: "G",
        input: "g",
        doc: "the green transparent triangle's corners, x,y,z ×3",
        handles: ["G0", "G1", "G2"],
        rgb: [0.1, 0.75, 0.2],
    },
    TriangleInput {
        name: "B",
        input: "b",
        doc: "the blue transparent triangle's corners, x,y,z ×3",
        handles: ["B0", "B1", "B2"],
        rgb: [0.1, 0.3, 0.95],
    },
    TriangleInput {
        name: "O (opaque)",
        input: "o",
        doc: "the opaque triangle's corners, x,y,z ×3",
        handles: ["O0", "O1", "O2"],
        rgb: [0.902, 0.624, 0.0],
    },
];
/// Where the opaque O is in [`TRIANGLES`], after the transparent ones.
const O: usize = 3;
const WALL_RGB: [f64; 3] = [0.6, 0.6, 0.6];

/// The transparency lesson: a wall, an opaque triangle, three transparent ones.
#[derive(Clone, Debug, PartialEq)]
pub struct Transparency {
    /// The transparent triangles R, G, B (in the order given), the opaque O, and the screen.
    pub scene: DepthScene<4>,
    /// The transparent triangles' opacity.
    pub alpha: f64,
    /// How the transparent triangles are ordered.
    pub method: Method,
}

impl Default for Transparency {
    fn default() -> Self {
        Self {
            scene: DepthScene::new(
                &TRIANGLES,
                [
                    [[5.0, 2.0, 0.2], [15.0, 2.0, 0.2], [10.0, 11.0, 0.2]],
                    [[2.0, 6.0, 0.6], [12.0, 6.0, 0.6], [7.0, 15.0, 0.6]],
                    [[9.0, 6.0, 0.4], [19.0, 6.0, 0.4], [14.0, 15.0, 0.4]],
                    [[13.0, 0.5, 0.5], [23.0, 3.0, 0.5], [18.0, 12.0, 0.5]],
                ],
            ),
            alpha: 0.5,
            method: Method::Sorted,
        }
    }
}

impl Transparency {
    /// Every surface, in the order given: the wall, the opaque triangle, R, G, B.
    pub fn surfaces(&self) -> Vec<Surface> {
        let (w, h) = (
            self.scene.width as f64 - 0.5,
            self.scene.height as f64 - 0.5,
        );
        let surface = |k: usize, alpha| Surface {
            name: TRIANGLES[k].name,
            corners: self.scene.corners[k],
            rgb: TRIANGLES[k].rgb,
            alpha,
        };
        let mut s = vec![
            Surface {
                name: "wall",
                corners: [[-0.5, h, 0.95], [w, h, 0.95], [w, h * 0.45, 0.95]],
                rgb: WALL_RGB,
                alpha: 1.0,
            },
            surface(O, 1.0),
        ];
        s.extend((0..O).map(|k| surface(k, self.alpha)));
        s
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "transparency",
    section: "1.7",
    title: "Transparency",
    resizable: true,
    listed_by: &["order"],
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

impl DepthLesson for Transparency {
    fn draw<R: Recorder>(&self, rec: &mut R) {
        transparency(&self.surfaces(), self.method, self.scene.screen(), rec);
    }
    fn background(&self) -> [f64; 3] {
        BACKGROUND
    }
}

impl Lesson for Transparency {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn outline_overdraw(&self) -> bool {
        false
    }
    fn params(&self) -> Vec<Param> {
        self.scene.params([
            Param::num(
                "alpha",
                self.alpha,
                "≥ 0, < 1",
                "the transparent triangles' opacity α (1 would be opaque)",
            ),
            Param::choice(
                "order",
                match self.method {
                    Method::Sorted => "sorted",
                    Method::Unsorted => "unsorted",
                    Method::PerPixel => "per-pixel",
                },
                METHODS,
                "sorted: opaque first, then far to near; unsorted: as given (wrong); \
                 per-pixel: lists sorted afterwards",
            ),
        ])
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = self.scene.set_param(name, text) {
            return done;
        }
        match name {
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
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    depth_scene_methods!();
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let surfaces = self.surfaces();
        // O, R, G, B: the wall is the backdrop, not an input.
        let triangles = surfaces.iter().skip(1).map(|s| (s.name, s.corners));
        let mut out = marks(step, triangles, |name, c, current| {
            vec![
                outline(c, current),
                centroid_label(c, format!("{} z {:.2}", &name[..1], mean_depth(c))),
            ]
        });
        // The wall's outline too (thick while its fragments are drawn), unlabelled: it is
        // named in the notes, and its own label would sit on the others'.
        if let Some(wall) = surfaces.first() {
            let current = matches!(step.var("triangle"), Some(Value::Text(t)) if *t == wall.name);
            out.push(outline(&wall.corners, current));
        }
        out
    }
}
