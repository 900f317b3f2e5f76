//! Lesson `ray-sphere`: §2.3.2, Algorithm 2.1, a ray and a sphere drawn to scale.

use glam::DVec3;

use super::params::parse_num;
use super::ray_inputs::{dragged, num, vec3_input, xy, RayLesson, Target, Vec3Input};
use super::{fixed, line, About, Handle, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_sphere_read, Outcome, Ray};
use crate::algo::Reading;
use crate::trace::{Recorder, Step};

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

const CENTRE: Vec3Input = vec3_input!(["cx", "cy", "cz"] of "the sphere's centre c");
/// The radius's range, as `r`'s input writes it.
const RADIUS: &str = "0..1e6";

/// The ray–sphere lesson: a ray aimed at a [`Sphere`].
pub type RaySphere = RayLesson<Sphere>;

/// The sphere a ray is aimed at.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// The sphere's centre.
    pub c: DVec3,
    /// The sphere's radius.
    pub r: f64,
}

impl Default for Sphere {
    fn default() -> Self {
        Self {
            c: DVec3::new(15.0, 10.0, 0.0),
            r: 4.5,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-sphere",
    section: "2.3.2",
    title: "Ray–sphere intersection",
    resizable: true,
    listed_by: &[],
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

impl Target for Sphere {
    const ABOUT: &'static About = &ABOUT;
    const LISTING_INPUT: Option<&'static str> =
        Some("corrected (tc ÷ ‖rd‖²), or printed: ÷ ‖rd‖ as the booklet prints (ERRATA 26)");
    const PRESETS: &'static [&'static str] = &[
        "Preset: hit",
        "Preset: inside",
        "Preset: tangent",
        "Preset: miss",
    ];
    const NOUN: &'static str = "sphere";
    const RAY: Ray = Ray {
        origin: DVec3::new(2.0, 3.0, 0.0),
        dir: DVec3::new(2.0, 0.8, 0.0),
    };

    fn params(&self) -> Vec<Param> {
        let mut p = Vec::from(CENTRE.params(self.c));
        p.push(Param::num("r", self.r, RADIUS, "the sphere's radius"));
        p
    }
    fn set(&mut self, name: &str, text: &str) -> Option<Result<(), String>> {
        if name == "r" {
            let r = parse_num(name, text).and_then(|v| {
                if (0.0..=1e6).contains(&v) {
                    Ok(v)
                } else {
                    Err(format!("r: {v} is outside {RADIUS}"))
                }
            });
            return Some(r.map(|r| self.r = r));
        }
        CENTRE.set(name, text, &mut self.c)
    }
    fn intersect<R: Recorder>(&self, ray: Ray, reading: Reading, rec: &mut R) -> Outcome {
        ray_sphere_read(ray, self.c, self.r, reading, rec)
    }
    fn handles(&self) -> Vec<Handle> {
        vec![
            Handle::new("c", [self.c.x, self.c.y], [0.0, 0.447, 0.698]),
            Handle::new("r", [self.c.x + self.r, self.c.y], [0.337, 0.706, 0.914]),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        let Some(p) = dragged(to, self.c.z) else {
            return;
        };
        match index {
            0 => self.c = p,
            1 => self.r = ((p - self.c).truncate().length() * 100.0).round() / 100.0,
            _ => {}
        }
    }
    fn preset(name: &str) -> Option<(Ray, Self)> {
        let (origin, dir, c, r) = match name {
            "Preset: hit" => return Some((Self::RAY, Self::default())),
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
            _ => return None,
        };
        Some((Ray { origin, dir }, Self { c, r }))
    }
    fn marks_under(&self, _ray: &Ray, _step: &Step, _reach: f64) -> Vec<Mark> {
        vec![Mark::circle([self.c.x, self.c.y], self.r, Role::Ideal)]
    }
    fn marks_over(&self, ray: &Ray, step: &Step, _reach: f64) -> Vec<Mark> {
        let c = [self.c.x, self.c.y];
        let along = |t: f64| [ray.origin.x + t * ray.dir.x, ray.origin.y + t * ray.dir.y];
        // (Its handle already says "c".)
        let mut marks = vec![Mark::point(c, "", Role::Current)];
        if let Some(p) = xy(step, "closest point") {
            marks.push(Mark::segment(c, p, Role::Boundary));
            marks.push(Mark::point(p, "ro + tc·rd", Role::Boundary));
            if let Some(t_off) = num(step, "toffset") {
                let d = [ray.dir.x * t_off, ray.dir.y * t_off];
                marks.push(Mark::segment(
                    [p[0] - d[0], p[1] - d[1]],
                    [p[0] + d[0], p[1] + d[1]],
                    Role::Focus,
                ));
            }
        } else if let Some(tc) = num(step, "tc") {
            marks.push(Mark::point(along(tc), "ro + tc·rd", Role::Boundary));
        }
        if let Some(tb) = num(step, "booklet's tc, ÷ ‖rd‖") {
            if num(step, "toffset").is_none() {
                let at = along(tb);
                marks.push(Mark::label(
                    [at[0] + 0.3, at[1] - 0.6],
                    "booklet's tc".into(),
                ));
                marks.push(Mark::circle(at, 0.2, Role::Focus));
            }
        }
        marks
    }
    fn off_plane(&self) -> bool {
        self.c.z != 0.0
    }
}
