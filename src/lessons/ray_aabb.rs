//! Lesson `ray-aabb`: §2.3.3, a ray and an axis-aligned box, slab by slab.

use glam::DVec3;

use super::ray_inputs::{dragged, vec3_input, RayLesson, Target, Vec3Input};
use super::{fixed, line, About, Handle, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_aabb_read, Outcome, Ray};
use crate::algo::Reading;
use crate::trace::{Recorder, Step, Value};

/// The slab method, corrected.
pub const LISTING: [ListingLine; 8] = [
    line(1, 0, "interval ⇐ [0, ∞)"),
    line(2, 0, "for each axis k do"),
    fixed(
        3,
        1,
        "if rd_k = 0: slab ⇐ (−∞, ∞) if ro_k is in it, else miss",
        "Added: the booklet's (a − ro_k) ÷ rd_k divides by zero here, and 0·∞ would be NaN \
         (ERRATA 27).",
    ),
    fixed(
        4,
        1,
        "else slab ⇐ [min(t₁, t₂), max(t₁, t₂)]",
        "t₁ = (min_k − ro_k) ÷ rd_k and t₂ = (max_k − ro_k) ÷ rd_k, where the ray meets the \
         slab's two planes. Corrected: the booklet's [t_(x=a), t_(x=A)] is empty when rd_k < 0, since then the far \
         plane is met first. Order the two ends (ERRATA 27).",
    ),
    line(0, 2, "— t₁, t₂ = (min_k − ro_k) ÷ rd_k, (max_k − ro_k) ÷ rd_k"),
    line(5, 1, "interval ⇐ interval ∩ slab"),
    line(6, 1, "if the interval is empty: return no intersection"),
    line(7, 0, "return t = the interval's start"),
];

/// The slab method as printed: each slab's interval in the printed order (ERRATA 27), for
/// `listing=printed`.
pub const PRINTED: [ListingLine; 8] = {
    let mut l = LISTING;
    l[3] = fixed(
        4,
        1,
        "else slab ⇐ [t₁, t₂]",
        "As printed, and wrong: when rd_k < 0 the ray meets the max plane first, so t₁ > t₂ \
         and the interval is empty: every ray running toward −x, −y or −z misses (ERRATA 27). \
         Compare with listing = corrected (try Preset: backwards).",
    );
    l
};

const MIN: Vec3Input = vec3_input!(["minx", "miny", "minz"] ending "the box's least");
const MAX: Vec3Input = vec3_input!(["maxx", "maxy", "maxz"] ending "the box's greatest");

/// The ray–box lesson: a ray aimed at an [`Aabb`].
pub type RayAabb = RayLesson<Aabb>;

/// The axis-aligned box a ray is aimed at.
#[derive(Clone, Debug, PartialEq)]
pub struct Aabb {
    /// The box's minimum corner.
    pub min: DVec3,
    /// The box's maximum corner.
    pub max: DVec3,
}

impl Default for Aabb {
    fn default() -> Self {
        Self {
            min: DVec3::new(10.0, 5.0, -2.0),
            max: DVec3::new(18.0, 11.0, 2.0),
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-aabb",
    section: "2.3.3",
    title: "Ray–box (AABB) intersection",
    resizable: true,
    listed_by: &[],
    versions: &[
        Version {
            caption: "§2.3.3 — ray–AABB by slabs (corrected)",
            listing: &LISTING,
        },
        Version {
            caption: "§2.3.3 — ray–AABB by slabs as printed",
            listing: &PRINTED,
        },
    ],
    notes: &[
        "Each slab is the space between two parallel planes of the box. Along the ray it \
         is an interval of t, drawn as a bar beside the ray (x slab below, y slab above); \
         the thick stretch is what is left of [0, ∞) after each intersection.",
        "The ray hits the box where all the intervals overlap: at the start of what is \
         left. A ray starting inside hits at t = 0.",
        "The z slab is taken too (z from the link, −2 … 2 by default); the drawing shows x \
         and y.",
    ],
};

impl Target for Aabb {
    const ABOUT: &'static About = &ABOUT;
    const LISTING_INPUT: Option<&'static str> =
        Some("corrected, or printed: the printed interval order (ERRATA 27)");
    const PRESETS: &'static [&'static str] = &[
        "Preset: hit",
        "Preset: backwards",
        "Preset: zero component",
        "Preset: inside",
        "Preset: miss",
    ];
    const NOUN: &'static str = "box";
    const RAY: Ray = Ray {
        origin: DVec3::new(2.0, 2.0, 0.0),
        dir: DVec3::new(2.0, 1.0, 0.0),
    };

    fn params(&self) -> Vec<Param> {
        [MIN.params(self.min), MAX.params(self.max)].concat()
    }
    fn set(&mut self, name: &str, text: &str) -> Option<Result<(), String>> {
        MIN.set(name, text, &mut self.min)
            .or_else(|| MAX.set(name, text, &mut self.max))
    }
    fn intersect<R: Recorder>(&self, ray: Ray, reading: Reading, rec: &mut R) -> Outcome {
        ray_aabb_read(ray, self.min, self.max, reading, rec)
    }
    fn handles(&self) -> Vec<Handle> {
        vec![
            Handle::new("min", [self.min.x, self.min.y], [0.0, 0.620, 0.451]),
            Handle::new("max", [self.max.x, self.max.y], [0.0, 0.620, 0.451]),
        ]
    }
    /// A corner dragged past the other stops at it: min ≤ max stays true.
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        match index {
            0 => {
                if let Some(p) = dragged(to, self.min.z) {
                    self.min = p.min(DVec3::new(self.max.x, self.max.y, self.min.z));
                }
            }
            1 => {
                if let Some(p) = dragged(to, self.max.z) {
                    self.max = p.max(DVec3::new(self.min.x, self.min.y, self.max.z));
                }
            }
            _ => {}
        }
    }
    fn preset(name: &str) -> Option<(Ray, Self)> {
        let (origin, dir) = match name {
            "Preset: hit" => (Self::RAY.origin, Self::RAY.dir),
            "Preset: backwards" => (DVec3::new(22.0, 13.0, 0.0), DVec3::new(-2.0, -0.8, 0.0)),
            "Preset: zero component" => (DVec3::new(2.0, 8.0, 0.0), DVec3::new(2.0, 0.0, 0.0)),
            "Preset: inside" => (DVec3::new(13.0, 7.0, 0.0), DVec3::new(1.0, 1.5, 0.0)),
            "Preset: miss" => (DVec3::new(2.0, 6.0, 0.0), DVec3::new(1.0, 2.0, 0.0)),
            _ => return None,
        };
        Some((Ray { origin, dir }, Self::default()))
    }
    fn marks_under(&self, _ray: &Ray, _step: &Step, _reach: f64) -> Vec<Mark> {
        let (a, b) = (self.min, self.max);
        vec![Mark::Polyline {
            points: vec![[a.x, a.y], [b.x, a.y], [b.x, b.y], [a.x, b.y], [a.x, a.y]],
            role: Role::Ideal,
        }]
    }
    fn marks_over(&self, ray: &Ray, step: &Step, reach: f64) -> Vec<Mark> {
        let mut marks = Vec::new();
        let o = ray.origin;
        let d = ray.dir;
        let len = d.truncate().length();
        if len > 0.0 {
            // A bar along the ray for interval [t0, t1], offset sideways by `side` cells.
            let normal = [-d.y / len, d.x / len];
            let bar = |t0: f64, t1: f64, side: f64| {
                let clamp = |t: f64| t.clamp(-reach, reach);
                let p = |t: f64| {
                    [
                        o.x + clamp(t) * d.x + side * normal[0],
                        o.y + clamp(t) * d.y + side * normal[1],
                    ]
                };
                (p(t0), p(t1))
            };
            for (name, side) in [("x slab", -0.45), ("y slab", 0.45), ("z slab", 0.9)] {
                if let Some(Value::Numbers(iv)) = step.var(name) {
                    if let [t0, t1] = iv.as_slice() {
                        let (from, to) = bar(*t0, *t1, side);
                        marks.push(Mark::Segment {
                            from,
                            to,
                            role: Role::Boundary,
                        });
                        // End ticks across the bar, so that it reads as an interval of t
                        // (|——|) beside the ray, not as a second ray.
                        for end in [from, to] {
                            marks.push(Mark::segment(
                                [end[0] - 0.2 * normal[0], end[1] - 0.2 * normal[1]],
                                [end[0] + 0.2 * normal[0], end[1] + 0.2 * normal[1]],
                                Role::Boundary,
                            ));
                        }
                        marks.push(Mark::label(
                            [from[0] + 0.2 * normal[0], from[1] + 0.2 * normal[1]],
                            name.into(),
                        ));
                    }
                }
            }
            if let Some(Value::Numbers(iv)) = step.var("interval") {
                if let [t0, t1] = iv.as_slice() {
                    if t0 <= t1 {
                        let (from, to) = bar(*t0, *t1, 0.0);
                        marks.push(Mark::Segment {
                            from,
                            to,
                            role: Role::Focus,
                        });
                    }
                }
            }
        }
        marks
    }
    /// The box leaves the plane z = 0 when it does not reach across it.
    fn off_plane(&self) -> bool {
        !(self.min.z <= 0.0 && 0.0 <= self.max.z)
    }
}
