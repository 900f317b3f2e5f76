//! Lesson `ray-aabb`: §2.3.3, a ray and an axis-aligned box, slab by slab.

use glam::DVec3;

use super::params::{screen_params, set_screen, unknown_param};
use super::ray_inputs::{
    drag_ray, dragged, ray_handles, ray_marks, set_vec3, t_result, vec3_params, xy, DIR, ORIGIN,
};
use super::{fixed, line, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_aabb_read, Ray};
use crate::algo::{Reading, Screen};
use crate::trace::{Step, Trace, Value};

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

const MIN: [&str; 3] = ["minx", "miny", "minz"];
const MAX: [&str; 3] = ["maxx", "maxy", "maxz"];
const PRESETS: &[&str] = &[
    "Preset: hit",
    "Preset: backwards",
    "Preset: zero component",
    "Preset: inside",
    "Preset: miss",
];

/// The ray–box lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct RayAabb {
    /// The ray.
    pub ray: Ray,
    /// The box's minimum corner.
    pub min: DVec3,
    /// The box's maximum corner.
    pub max: DVec3,
    /// Screen columns.
    pub width: i64,
    /// The corrected listing, or the booklet's as printed.
    pub reading: Reading,
    /// Screen rows.
    pub height: i64,
}

impl Default for RayAabb {
    fn default() -> Self {
        Self {
            ray: Ray {
                origin: DVec3::new(2.0, 2.0, 0.0),
                dir: DVec3::new(2.0, 1.0, 0.0),
            },
            min: DVec3::new(10.0, 5.0, -2.0),
            max: DVec3::new(18.0, 11.0, 2.0),
            width: 24,
            reading: Reading::Corrected,
            height: 16,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-aabb",
    section: "2.3.3",
    title: "Ray–box (AABB) intersection",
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

impl Lesson for RayAabb {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn version(&self) -> usize {
        match self.reading {
            Reading::Corrected => 0,
            Reading::Printed => 1,
        }
    }
    fn params(&self) -> Vec<Param> {
        let mut p = super::ray_inputs::ray_params(&self.ray);
        p.extend(vec3_params(
            MIN,
            self.min,
            [
                "the box's least x",
                "the box's least y",
                "the box's least z",
            ],
        ));
        p.extend(vec3_params(
            MAX,
            self.max,
            [
                "the box's greatest x",
                "the box's greatest y",
                "the box's greatest z",
            ],
        ));
        p.push(Param::choice(
            "listing",
            self.reading.name(),
            Reading::NAMES,
            "corrected, or printed: the printed interval order (ERRATA 27)",
        ));
        p.into_iter()
            .chain(screen_params(self.width, self.height))
            .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        for (names, v) in [
            (ORIGIN, &mut self.ray.origin),
            (DIR, &mut self.ray.dir),
            (MIN, &mut self.min),
            (MAX, &mut self.max),
        ] {
            if let Some(done) = set_vec3(name, text, names, v) {
                return done;
            }
        }
        if name == "listing" {
            self.reading =
                Reading::from_name(super::params::parse_choice(name, text, Reading::NAMES)?);
            return Ok(());
        }
        Err(unknown_param(
            name,
            "ox oy oz dx dy dz minx miny minz maxx maxy maxz listing width height",
        ))
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let _ = ray_aabb_read(self.ray, self.min, self.max, self.reading, &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        Some(t_result(ray_aabb_read(
            self.ray,
            self.min,
            self.max,
            self.reading,
            &mut (),
        )))
    }
    fn handles(&self) -> Vec<Handle> {
        let mut h = ray_handles(&self.ray).to_vec();
        h.push(Handle {
            name: "min",
            at: [self.min.x, self.min.y],
            rgb: [0.0, 0.620, 0.451],
        });
        h.push(Handle {
            name: "max",
            at: [self.max.x, self.max.y],
            rgb: [0.0, 0.620, 0.451],
        });
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        match index {
            0 | 1 => drag_ray(&mut self.ray, index, to),
            2 => {
                if let Some(p) = dragged(to, self.min.z) {
                    self.min = p.min(DVec3::new(self.max.x, self.max.y, self.min.z));
                }
            }
            3 => {
                if let Some(p) = dragged(to, self.max.z) {
                    self.max = p.max(DVec3::new(self.min.x, self.min.y, self.max.z));
                }
            }
            _ => {}
        }
    }
    fn actions(&self) -> &'static [&'static str] {
        PRESETS
    }
    fn act(&mut self, name: &str) -> bool {
        let keep = |s: &Self| Self {
            width: s.width,
            height: s.height,
            reading: s.reading,
            ..Self::default()
        };
        let (o, d) = match name {
            "Preset: hit" => {
                *self = keep(self);
                return true;
            }
            "Preset: backwards" => (DVec3::new(22.0, 13.0, 0.0), DVec3::new(-2.0, -0.8, 0.0)),
            "Preset: zero component" => (DVec3::new(2.0, 8.0, 0.0), DVec3::new(2.0, 0.0, 0.0)),
            "Preset: inside" => (DVec3::new(13.0, 7.0, 0.0), DVec3::new(1.0, 1.5, 0.0)),
            "Preset: miss" => (DVec3::new(2.0, 6.0, 0.0), DVec3::new(1.0, 2.0, 0.0)),
            _ => return false,
        };
        *self = keep(self);
        self.ray = Ray { origin: o, dir: d };
        true
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::hit_question(trace, k, "box")
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let reach = (self.width + self.height) as f64 * 2.0;
        let (a, b) = (self.min, self.max);
        let mut marks = vec![Mark::Polyline {
            points: vec![[a.x, a.y], [b.x, a.y], [b.x, b.y], [a.x, b.y], [a.x, a.y]],
            role: Role::Ideal,
        }];
        marks.extend(ray_marks(&self.ray, reach));
        let o = self.ray.origin;
        let d = self.ray.dir;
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
                            marks.push(Mark::Segment {
                                from: [end[0] - 0.2 * normal[0], end[1] - 0.2 * normal[1]],
                                to: [end[0] + 0.2 * normal[0], end[1] + 0.2 * normal[1]],
                                role: Role::Boundary,
                            });
                        }
                        marks.push(Mark::Label {
                            at: [from[0] + 0.2 * normal[0], from[1] + 0.2 * normal[1]],
                            text: name.into(),
                        });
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
        if let Some(h) = xy(step, "hit") {
            marks.push(Mark::Point {
                at: h,
                label: "hit",
                role: Role::Current,
            });
        }
        let off = self.ray.origin.z != 0.0
            || self.ray.dir.z != 0.0
            || !(self.min.z <= 0.0 && 0.0 <= self.max.z);
        marks.extend(super::ray_inputs::off_plane_note(off, self.height));
        marks
    }
}
