//! Lesson `fog`: §1.7, fragments blended toward a fog colour by depth.

use super::depth_scene::{
    depth_scene_methods, lettered, marks, DepthLesson, DepthScene, TriangleInput,
};
use super::params::{parse_choice, parse_color, parse_num, unknown_input};
use super::{depth_triangle_marks, line, About, Lesson, ListingLine, Mark, Param, Version};
use crate::algo::fog::{fog, FogLaw};
use crate::algo::zbuffer::DepthTriangle;
use crate::trace::{Recorder, Step};

/// The listing, in the app's words (§1.7 describes fog in one sentence).
pub const LISTING: [ListingLine; 7] = [
    line(1, 0, "every pixel: depth ⇐ ∞"),
    line(2, 0, "for each triangle do"),
    line(3, 1, "for each fragment (x, y, z) of it do"),
    line(4, 2, "if z < depth[x, y] then"),
    line(5, 3, "f ⇐ fog factor at z     — 1 clear, 0 fog"),
    line(6, 3, "colour ⇐ f·own + (1 − f)·fog;  depth[x, y] ⇐ z").writes(),
    line(7, 2, "else discard it"),
];

const LAWS: &[&str] = &["linear", "exp", "exp2"];
const TRIANGLES: [TriangleInput; 2] = [
    lettered(0, [0.902, 0.624, 0.0]),
    lettered(1, [0.0, 0.447, 0.698]),
];
const GROUND: [f64; 3] = [0.35, 0.55, 0.35];

/// The fog lesson: two triangles in front of a receding ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Fog {
    /// The triangles A and B, and the screen.
    pub scene: DepthScene<2>,
    /// The fog law's name (one of [`LAWS`]).
    pub law: &'static str,
    /// Linear fog's start.
    pub start: f64,
    /// Linear fog's end.
    pub end: f64,
    /// The exponential laws' density.
    pub density: f64,
    /// The fog's colour.
    pub colour: [f64; 3],
}

impl Default for Fog {
    fn default() -> Self {
        Self {
            scene: DepthScene::new(
                &TRIANGLES,
                [
                    [[2.0, 1.0, 0.05], [10.0, 2.5, 0.15], [5.5, 9.5, 0.3]],
                    [[12.0, 6.0, 0.5], [21.5, 7.0, 0.55], [16.5, 14.5, 0.6]],
                ],
            ),
            law: "linear",
            start: 0.2,
            end: 1.0,
            density: 2.5,
            colour: [0.85, 0.87, 0.9],
        }
    }
}

impl Fog {
    /// The fog law the inputs describe.
    pub fn fog_law(&self) -> FogLaw {
        match self.law {
            "exp" => FogLaw::Exp {
                density: self.density,
            },
            "exp2" => FogLaw::Exp2 {
                density: self.density,
            },
            _ => FogLaw::Linear {
                start: self.start,
                end: self.end,
            },
        }
    }

    /// The triangles drawn, in order: A and B, then the ground behind them (two triangles, from z 0.3 at the
    /// bottom row to 1 at the top). Drawn in that order, the ground's fragments behind A and B
    /// are discarded rather than overwritten.
    pub fn triangles(&self) -> Vec<DepthTriangle> {
        let (w, h) = (
            self.scene.width as f64 - 0.5,
            self.scene.height as f64 - 0.5,
        );
        let ground = |name, corners| DepthTriangle {
            name,
            corners,
            rgb: GROUND,
        };
        let mut s: Vec<DepthTriangle> = (0..2).map(|k| self.scene.depth_triangle(k)).collect();
        s.push(ground(
            "ground, right half",
            [[-0.5, -0.5, 0.3], [w, -0.5, 0.3], [w, h, 1.0]],
        ));
        s.push(ground(
            "ground, left half",
            [[-0.5, -0.5, 0.3], [w, h, 1.0], [-0.5, h, 1.0]],
        ));
        s
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "fog",
    section: "1.7",
    title: "Fog",
    resizable: true,
    listed_by: &["law"],
    versions: &[
        Version {
            caption: "§1.7 — fog, f = (end − z) ÷ (end − start)",
            listing: &LISTING,
        },
        Version {
            caption: "§1.7 — fog, f = e^(−density·z)",
            listing: &LISTING,
        },
        Version {
            caption: "§1.7 — fog, f = e^(−(density·z)²)",
            listing: &LISTING,
        },
    ],
    notes: &[
        "Fog depends on depth alone: the ground recedes from z 0.3 (bottom row) to 1 (top), \
         and its colour fades into the fog with it; A is near, B far.",
        "linear: clear before start, all fog past end. exp: thickens at once. exp2: clear \
         near the eye, then quickly thick.",
        "Here z stands for the distance from the eye. With a perspective camera a \
         renderer would use the eye-space distance, not the non-linear z/w.",
        "The depth test comes first, so a hidden fragment is never fogged (nor drawn).",
    ],
};

impl DepthLesson for Fog {
    fn draw<R: Recorder>(&self, rec: &mut R) {
        fog(
            &self.triangles(),
            self.fog_law(),
            self.colour,
            self.scene.screen(),
            rec,
        );
    }
    fn background(&self) -> [f64; 3] {
        self.colour
    }
}

impl Lesson for Fog {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn params(&self) -> Vec<Param> {
        let mut own = vec![Param::choice(
            "law",
            self.law,
            LAWS,
            "the fog law: linear between start and end, or exp or exp2 with a density",
        )];
        if self.law == "linear" {
            own.push(Param::num(
                "start",
                self.start,
                "0..1",
                "the depth where the fog begins (linear law)",
            ));
            own.push(Param::num(
                "end",
                self.end,
                "0..1",
                "the depth where the fog is total (linear law)",
            ));
        } else {
            own.push(Param::num(
                "density",
                self.density,
                "0..100",
                "the fog's density (exp and exp2 laws)",
            ));
        }
        own.push(Param::color("fog", self.colour, "the fog's colour"));
        self.scene.params(own)
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = self.scene.set_param(name, text) {
            return done;
        }
        let unit = |t: &str| -> Result<f64, String> {
            let v = parse_num(name, t)?;
            if (0.0..=1.0).contains(&v) {
                Ok(v)
            } else {
                Err(format!("{name}: {v} is outside 0..1"))
            }
        };
        match name {
            "law" => self.law = parse_choice(name, text, LAWS)?,
            "start" => self.start = unit(text)?,
            "end" => self.end = unit(text)?,
            "density" => {
                let v = parse_num(name, text)?;
                if !(0.0..=100.0).contains(&v) {
                    return Err(format!("density: {v} is outside 0..100"));
                }
                self.density = v;
            }
            "fog" => self.colour = parse_color(name, text)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    depth_scene_methods!();
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let triangles = self.scene.shown().map(|(t, c)| (t.name, c));
        marks(step, triangles, |_, c, current| {
            depth_triangle_marks(c, current)
        })
    }
}
