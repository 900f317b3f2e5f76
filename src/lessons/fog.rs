//! Lesson `fog`: §1.7, fragments blended toward a fog colour by depth.

use super::params::{
    parse_choice, parse_color, parse_num, parse_numbers, screen_params, set_screen, unknown_param,
};
use super::{
    depth_triangle_marks, full_view_factor, full_view_of, line, upscale_corners, About, FullView,
    Handle, Lesson, ListingLine, Mark, Param, Version,
};
use crate::algo::fog::{fog, FogLaw};
use crate::algo::zbuffer::DepthTriangle;
use crate::algo::Screen;
use crate::trace::{Fragment, Step, Trace, Value};

/// The listing, in the app's words (§1.7 describes fog in one sentence).
pub const LISTING: [ListingLine; 7] = [
    line(1, 0, "every pixel: depth ⇐ ∞"),
    line(2, 0, "for each triangle do"),
    line(3, 1, "for each fragment (x, y, z) of it do"),
    line(4, 2, "if z < depth[x, y] then"),
    line(5, 3, "f ⇐ fog factor at z     — 1 clear, 0 fog"),
    line(6, 3, "colour ⇐ f·own + (1 − f)·fog;  depth[x, y] ⇐ z"),
    line(7, 2, "else discard it"),
];

const LAWS: &[&str] = &["linear", "exp", "exp2"];
const NAMES: [&str; 2] = ["A", "B"];
const RGB: [[f64; 3]; 2] = [[0.902, 0.624, 0.0], [0.0, 0.447, 0.698]];
const GROUND: [f64; 3] = [0.35, 0.55, 0.35];

/// The fog lesson: two triangles in front of a receding ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Fog {
    /// The two triangles' corners, `x, y, z`.
    pub corners: [[[f64; 3]; 3]; 2],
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
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for Fog {
    fn default() -> Self {
        Self {
            corners: [
                [[2.0, 1.0, 0.05], [10.0, 2.5, 0.15], [5.5, 9.5, 0.3]],
                [[12.0, 6.0, 0.5], [21.5, 7.0, 0.55], [16.5, 14.5, 0.6]],
            ],
            law: "linear",
            start: 0.2,
            end: 1.0,
            density: 2.5,
            colour: [0.85, 0.87, 0.9],
            width: 24,
            height: 16,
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

    /// The scene: A and B, then the ground behind them (two triangles, from z 0.3 at the
    /// bottom row to 1 at the top). Drawn in that order, the ground's fragments behind A and B
    /// are discarded rather than overwritten.
    pub fn scene(&self) -> Vec<DepthTriangle> {
        let (w, h) = (self.width as f64 - 0.5, self.height as f64 - 0.5);
        let ground = |name, corners| DepthTriangle {
            name,
            corners,
            rgb: GROUND,
        };
        let mut s: Vec<DepthTriangle> = (0..2)
            .map(|k| DepthTriangle {
                name: NAMES[k],
                corners: self.corners[k],
                rgb: RGB[k],
            })
            .collect();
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

impl Lesson for Fog {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn version(&self) -> usize {
        LAWS.iter().position(|&l| l == self.law).unwrap_or(0)
    }
    fn params(&self) -> Vec<Param> {
        let corners = "9 numbers; x, y in -1e6..1e6, z in 0..1";
        let mut p = vec![
            Param::numbers(
                "a",
                self.corners[0].iter().flatten().copied().collect(),
                corners,
                "triangle A's corners, x,y,z ×3 (device x, y; depth z, 0 nearest)",
            ),
            Param::numbers(
                "b",
                self.corners[1].iter().flatten().copied().collect(),
                corners,
                "triangle B's corners, x,y,z ×3",
            ),
            Param::choice(
                "law",
                self.law,
                LAWS,
                "the fog law: linear between start and end, or exp or exp2 with a density",
            ),
        ];
        if self.law == "linear" {
            p.push(Param::num(
                "start",
                self.start,
                "0..1",
                "the depth where the fog begins (linear law)",
            ));
            p.push(Param::num(
                "end",
                self.end,
                "0..1",
                "the depth where the fog is total (linear law)",
            ));
        } else {
            p.push(Param::num(
                "density",
                self.density,
                "0..100",
                "the fog's density (exp and exp2 laws)",
            ));
        }
        p.push(Param::color("fog", self.colour, "the fog's colour"));
        p.into_iter()
            .chain(screen_params(self.width, self.height))
            .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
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
            "a" | "b" => {
                let k = usize::from(name == "b");
                let v = parse_numbers(name, text, 9, -1e6..=1e6)?;
                if let Some(z) = v.chunks(3).map(|c| c[2]).find(|z| !(0.0..=1.0).contains(z)) {
                    return Err(format!("{name}: depth {z} is outside 0..1"));
                }
                for (c, chunk) in self.corners[k].iter_mut().zip(v.chunks(3)) {
                    c.copy_from_slice(chunk);
                }
            }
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
            _ => {
                return Err(unknown_param(
                    name,
                    "a b law start end density fog width height",
                ))
            }
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        fog(
            &self.scene(),
            self.fog_law(),
            self.colour,
            self.screen(),
            &mut trace,
        );
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        const CORNER: [[&str; 3]; 2] = [["A0", "A1", "A2"], ["B0", "B1", "B2"]];
        (0..2)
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
        if !(to[0].is_finite() && to[1].is_finite()) || index >= 6 {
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
        fog(
            &big.scene(),
            big.fog_law(),
            big.colour,
            big.screen(),
            &mut out,
        );
        Some(full_view_of(big.screen(), &out, self.colour, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let current = match step.var("triangle") {
            Some(Value::Text(t)) => Some(*t),
            _ => None,
        };
        let mut marks = Vec::new();
        for (&c, name) in self.corners.iter().zip(NAMES) {
            marks.extend(depth_triangle_marks(&c, current == Some(name)));
        }
        if let Some(Value::Pixel(x, y)) = step.var("pixel") {
            marks.push(Mark::PixelOutline { x: *x, y: *y });
        }
        marks
    }
}
