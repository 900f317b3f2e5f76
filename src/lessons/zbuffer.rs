//! Lesson `zbuffer`: §1.7, depth buffering, fragment by fragment.

use super::depth_scene::{
    centroid_label, depth_scene_methods, lettered, marks, DepthLesson, DepthScene, TriangleInput,
};
use super::params::{parse_choice, unknown_input};
use super::{depth_triangle_marks, fixed, line, About, Lesson, ListingLine, Mark, Param, Version};
use crate::algo::zbuffer::{zbuffer, DepthTriangle, Show};
use crate::trace::{Recorder, Step};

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
    line(5, 3, "colour[x, y] ⇐ its colour;  depth[x, y] ⇐ z").writes(),
    line(6, 2, "else discard it"),
    line(7, 0, "show the colour buffer (or the depth buffer)"),
];

const TRIANGLES: [TriangleInput; 3] = [
    lettered(0, [0.902, 0.624, 0.0]),
    lettered(1, [0.337, 0.706, 0.914]),
    lettered(2, [0.0, 0.620, 0.451]),
];
const ORDERS: &[&str] = &["ABC", "ACB", "BAC", "BCA", "CAB", "CBA"];
const COUNTS: &[&str] = &["3", "2"];
const SHOWS: &[&str] = &["colour", "depth"];

/// The depth-buffer lesson: two or three interpenetrating triangles.
#[derive(Clone, Debug, PartialEq)]
pub struct ZBuffer {
    /// The triangles A, B, C (two or three of them in the scene) and the screen.
    pub scene: DepthScene<3>,
    /// The draw order, as triangle names (`"BCA"`); with two triangles C is skipped.
    pub order: &'static str,
    /// What the pixels show.
    pub show: Show,
}

impl Default for ZBuffer {
    fn default() -> Self {
        Self {
            scene: DepthScene::new(
                &TRIANGLES,
                [
                    [[1.0, 2.0, 0.15], [21.0, 4.0, 0.85], [7.0, 14.5, 0.5]],
                    [[3.0, 11.0, 0.9], [22.5, 13.0, 0.2], [13.0, 0.5, 0.45]],
                    [[9.0, 1.0, 0.3], [17.0, 15.0, 0.3], [2.0, 8.0, 0.7]],
                ],
            ),
            order: "ABC",
            show: Show::Colour,
        }
    }
}

impl ZBuffer {
    /// The triangles in draw order.
    pub fn triangles(&self) -> Vec<DepthTriangle> {
        self.order
            .chars()
            .filter_map(|c| TRIANGLES.iter().position(|t| t.name.starts_with(c)))
            .filter(|&k| k < self.scene.shown)
            .map(|k| self.scene.depth_triangle(k))
            .collect()
    }

    /// The draw order as it applies: with two triangles, C is left out.
    fn order_shown(&self) -> &'static str {
        if self.scene.shown == 3 {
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
    resizable: true,
    listed_by: &[],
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

impl DepthLesson for ZBuffer {
    fn draw<R: Recorder>(&self, rec: &mut R) {
        zbuffer(
            &self.triangles(),
            self.order_shown(),
            self.show,
            self.scene.screen(),
            rec,
        );
    }
    fn background(&self) -> [f64; 3] {
        [1.0, 1.0, 1.0]
    }
}

impl Lesson for ZBuffer {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn params(&self) -> Vec<Param> {
        self.scene.params([
            Param::choice(
                "count",
                COUNTS[3 - self.scene.shown],
                COUNTS,
                "how many triangles: A, B and C, or A and B",
            ),
            Param::choice(
                "order",
                self.order,
                ORDERS,
                "the order the triangles are drawn in (it changes the steps, not the picture)",
            ),
            Param::choice(
                "show",
                match self.show {
                    Show::Colour => "colour",
                    Show::Depth => "depth",
                },
                SHOWS,
                "draw the colour buffer, or the depth buffer as grey",
            ),
        ])
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = self.scene.set_param(name, text) {
            return done;
        }
        match name {
            "count" => {
                self.scene.shown = if parse_choice(name, text, COUNTS)? == "2" {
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
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    depth_scene_methods!();
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let triangles = self.scene.shown().map(|(t, c)| (t.name, c));
        marks(step, triangles, |name, c, current| {
            let mut m = depth_triangle_marks(c, current);
            m.push(centroid_label(c, name));
            m
        })
    }
}
