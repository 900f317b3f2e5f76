//! Lesson `ray-sphere`: §2.3.2, Algorithm 2.1, a ray and a sphere drawn to scale.

use glam::DVec3;

use super::params::{parse_num, screen_params, set_screen, unknown_param};
use super::ray_inputs::{
    drag_ray, dragged, num, ray_handles, ray_marks, set_vec3, t_result, vec3_params, xy, DIR,
    ORIGIN,
};
use super::{fixed, line, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_sphere_read, Ray};
use crate::algo::{Reading, Screen};
use crate::trace::{Step, Trace};

/// Algorithm 2.1, line 2 corrected.
pub const LISTING: [ListingLine; 12] = [
    line(1, 0, "inside ⇐ ‖c − ro‖² < r²"),
    fixed(
        2,
        0,
        "tc ⇐ (c − ro)·rd ÷ ‖rd‖²",
        "Corrected: the booklet divides by ‖rd‖, right only when rd has unit length. t counts \
         units of rd, so the closest approach is at (c − ro)·rd ÷ ‖rd‖² (ERRATA 26); the \
         printed value is kept in the variables to compare.",
    ),
    line(3, 0, "if not inside and tc < 0 then"),
    line(4, 1, "return no intersection          — behind the origin"),
    line(5, 0, "d² ⇐ ‖ro + tc·rd − c‖²"),
    line(6, 0, "if not inside and d² > r² then"),
    line(7, 1, "return no intersection          — passes by"),
    line(8, 0, "toffset ⇐ √(r² − d²) ÷ ‖rd‖"),
    line(9, 0, "if inside then"),
    line(10, 1, "return t = tc + toffset         — the exit"),
    line(11, 0, "else"),
    line(12, 1, "return t = tc − toffset"),
];

/// Algorithm 2.1 as printed: line 2 divides by ‖rd‖ (ERRATA 26), for `listing=printed`.
pub const PRINTED: [ListingLine; 12] = {
    let mut l = LISTING;
    l[1] = fixed(
        2,
        0,
        "tc ⇐ (c − ro)·rd ÷ ‖rd‖",
        "As printed, and wrong unless ‖rd‖ = 1: t counts units of rd, so this lands ‖rd‖ \
         times too far along the ray; the closest point, d² and the hit all come out wrong \
         (ERRATA 26). Compare with listing = corrected.",
    );
    l
};

const CENTRE: [&str; 3] = ["cx", "cy", "cz"];

/// The presets the lesson offers as buttons.
const PRESETS: &[&str] = &[
    "Preset: hit",
    "Preset: inside",
    "Preset: tangent",
    "Preset: miss",
];

/// The ray–sphere lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct RaySphere {
    /// The ray.
    pub ray: Ray,
    /// The sphere's centre.
    pub c: DVec3,
    /// The sphere's radius.
    pub r: f64,
    /// The corrected listing, or the booklet's as printed.
    pub reading: Reading,
    /// Screen columns (world units across the cross-section).
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for RaySphere {
    fn default() -> Self {
        Self {
            ray: Ray {
                origin: DVec3::new(2.0, 3.0, 0.0),
                dir: DVec3::new(2.0, 0.8, 0.0),
            },
            c: DVec3::new(15.0, 10.0, 0.0),
            r: 4.5,
            reading: Reading::Corrected,
            width: 24,
            height: 16,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-sphere",
    section: "2.3.2",
    title: "Ray–sphere intersection",
    versions: &[
        Version {
            caption: "Algorithm 2.1 — ray–sphere intersection (corrected)",
            listing: &LISTING,
        },
        Version {
            caption: "Algorithm 2.1 — ray–sphere intersection as printed",
            listing: &PRINTED,
        },
    ],
    notes: &[
        "Drawn to scale in the plane z = 0, one cell per unit: the ray ro + t·rd with rd \
         as an arrow (one unit of t), the sphere's section, the point of closest approach \
         at tc with its distance d from c, and the hit at tc ∓ toffset.",
        "rd is deliberately not of unit length: compare tc with the booklet's tc in the \
         variables; only the corrected one lands on the closest point.",
        "Buttons set the named cases: a plain hit, an origin inside (the exit is the hit), \
         a tangent ray (d = r) and a miss.",
        "z components (from the link) are used in the maths; the drawing shows x and y.",
    ],
};

impl Lesson for RaySphere {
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
            CENTRE,
            self.c,
            [
                "x of the sphere's centre c",
                "y of the sphere's centre c",
                "z of the sphere's centre c",
            ],
        ));
        p.push(Param::num("r", self.r, "0..1e6", "the sphere's radius"));
        p.push(Param::choice(
            "listing",
            self.reading.name(),
            Reading::NAMES,
            "corrected (tc ÷ ‖rd‖²), or printed: ÷ ‖rd‖ as the booklet prints (ERRATA 26)",
        ));
        p.into_iter()
            .chain(screen_params(self.width, self.height))
            .collect()
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return done;
        }
        if let Some(done) = set_vec3(name, text, ORIGIN, &mut self.ray.origin) {
            return done;
        }
        if let Some(done) = set_vec3(name, text, DIR, &mut self.ray.dir) {
            return done;
        }
        if let Some(done) = set_vec3(name, text, CENTRE, &mut self.c) {
            return done;
        }
        match name {
            "r" => {
                let v = parse_num(name, text)?;
                if !(0.0..=1e6).contains(&v) {
                    return Err(format!("r: {v} is outside 0..1e6"));
                }
                self.r = v;
                Ok(())
            }
            "listing" => {
                self.reading =
                    Reading::from_name(super::params::parse_choice(name, text, Reading::NAMES)?);
                Ok(())
            }
            _ => Err(unknown_param(
                name,
                "ox oy oz dx dy dz cx cy cz r listing width height",
            )),
        }
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let _ = ray_sphere_read(self.ray, self.c, self.r, self.reading, &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        Some(t_result(ray_sphere_read(
            self.ray,
            self.c,
            self.r,
            self.reading,
            &mut (),
        )))
    }
    fn handles(&self) -> Vec<Handle> {
        let mut h = ray_handles(&self.ray).to_vec();
        h.push(Handle {
            name: "c",
            at: [self.c.x, self.c.y],
            rgb: [0.0, 0.447, 0.698],
        });
        h.push(Handle {
            name: "r",
            at: [self.c.x + self.r, self.c.y],
            rgb: [0.337, 0.706, 0.914],
        });
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        match index {
            0 | 1 => drag_ray(&mut self.ray, index, to),
            2 => {
                if let Some(p) = dragged(to, self.c.z) {
                    self.c = p;
                }
            }
            3 => {
                if let Some(p) = dragged(to, self.c.z) {
                    self.r = ((p - self.c).truncate().length() * 100.0).round() / 100.0;
                }
            }
            _ => {}
        }
    }
    fn actions(&self) -> &'static [&'static str] {
        PRESETS
    }
    fn act(&mut self, name: &str) -> bool {
        let (o, d, c, r) = match name {
            "Preset: hit" => {
                let s = Self::default();
                (s.ray.origin, s.ray.dir, s.c, s.r)
            }
            "Preset: inside" => (
                DVec3::new(13.0, 7.0, 0.0),
                DVec3::new(1.5, 1.0, 0.0),
                DVec3::new(12.0, 8.0, 0.0),
                5.0,
            ),
            "Preset: tangent" => (
                DVec3::new(2.0, 12.5, 0.0),
                DVec3::new(2.5, 0.0, 0.0),
                DVec3::new(13.0, 8.0, 0.0),
                4.5,
            ),
            "Preset: miss" => (
                DVec3::new(2.0, 2.0, 0.0),
                DVec3::new(2.0, 2.4, 0.0),
                DVec3::new(16.0, 6.0, 0.0),
                3.5,
            ),
            _ => return false,
        };
        self.ray = Ray { origin: o, dir: d };
        self.c = c;
        self.r = r;
        true
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::hit_question(trace, k, "sphere")
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let reach = (self.width + self.height) as f64 * 2.0;
        let c = [self.c.x, self.c.y];
        let mut marks = vec![Mark::Circle {
            center: c,
            radius: self.r,
            role: Role::Ideal,
        }];
        marks.extend(ray_marks(&self.ray, reach));
        marks.push(Mark::Point {
            at: c,
            label: "c",
            role: Role::Current,
        });
        if let Some(p) = xy(step, "closest point") {
            marks.push(Mark::Segment {
                from: c,
                to: p,
                role: Role::Boundary,
            });
            marks.push(Mark::Point {
                at: p,
                label: "ro + tc·rd",
                role: Role::Boundary,
            });
            if let Some(t_off) = num(step, "toffset") {
                let d = [self.ray.dir.x * t_off, self.ray.dir.y * t_off];
                marks.push(Mark::Segment {
                    from: [p[0] - d[0], p[1] - d[1]],
                    to: [p[0] + d[0], p[1] + d[1]],
                    role: Role::Focus,
                });
            }
        } else if let Some(tc) = num(step, "tc") {
            let o = self.ray.origin;
            let p = [o.x + tc * self.ray.dir.x, o.y + tc * self.ray.dir.y];
            marks.push(Mark::Point {
                at: p,
                label: "ro + tc·rd",
                role: Role::Boundary,
            });
        }
        if let Some(tb) = num(step, "booklet's tc, ÷ ‖rd‖") {
            if num(step, "toffset").is_none() {
                let o = self.ray.origin;
                marks.push(Mark::Label {
                    at: [
                        o.x + tb * self.ray.dir.x + 0.3,
                        o.y + tb * self.ray.dir.y - 0.6,
                    ],
                    text: "booklet's tc".into(),
                });
                marks.push(Mark::Circle {
                    center: [o.x + tb * self.ray.dir.x, o.y + tb * self.ray.dir.y],
                    radius: 0.2,
                    role: Role::Focus,
                });
            }
        }
        if let Some(h) = xy(step, "hit") {
            marks.push(Mark::Point {
                at: h,
                label: "hit",
                role: Role::Current,
            });
        }
        let off = self.ray.origin.z != 0.0 || self.ray.dir.z != 0.0 || self.c.z != 0.0;
        marks.extend(super::ray_inputs::off_plane_note(off, self.height));
        marks
    }
}
