//! Lesson `ray-plane`: §2.3.1, a ray and a plane (point and normal) drawn to scale.

use glam::DVec3;

use super::params::{screen_params, set_screen, unknown_param};
use super::ray_inputs::{
    drag_ray, dragged, num, ray_handles, ray_marks, set_vec3, t_result, vec3_params, xy, DIR,
    ORIGIN,
};
use super::{fixed, line, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_plane, Ray};
use crate::algo::Screen;
use crate::trace::{Step, Trace};

/// The ray–plane intersection, as §2.3.1 derives it, with its two misses named.
pub const LISTING: [ListingLine; 7] = [
    fixed(
        1,
        0,
        "dist ⇐ (ro − p)·n ÷ ‖n‖;  speed ⇐ rd·n ÷ ‖n‖",
        "dist is ro's signed distance from the plane (positive on the side n points to), \
         speed how much that distance changes per unit of t (of the opposite sign to dist \
         while the ray closes in: the booklet's distance travelled toward the plane per unit \
         t is −rd·n ÷ ‖n‖, that is −speed). §2.3.1 sets these two \"equal\"; dividing one by \
         the other is what gives t = −dist ÷ speed, line 4's formula (ERRATA 25).",
    ),
    fixed(
        2,
        0,
        "if rd·n = 0 then",
        "Added (lines 2–3): the booklet divides by rd·n without a check. rd·n = 0 means the \
         ray runs parallel to the plane: it never meets it, or, when (p − ro)·n = 0 too, lies \
         in it and touches it at every t, so there is no single hit to return; either way \
         line 4 would divide by 0 (ERRATA 25).",
    ),
    line(3, 1, "return no intersection          — parallel"),
    line(4, 0, "t ⇐ (p − ro)·n ÷ (rd·n)"),
    fixed(
        5,
        0,
        "if t < 0 then",
        "Added (lines 5–6): the booklet stops at the formula, but a plane behind the origin \
         is not hit (ERRATA 25).",
    ),
    line(6, 1, "return no intersection          — behind the origin"),
    line(7, 0, "return t"),
];

const POINT: [&str; 3] = ["px", "py", "pz"];
const NORMAL: [&str; 3] = ["nx", "ny", "nz"];
const PRESETS: &[&str] = &["Preset: hit", "Preset: parallel", "Preset: behind"];

/// The ray–plane lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct RayPlane {
    /// The ray.
    pub ray: Ray,
    /// A point on the plane.
    pub p: DVec3,
    /// The plane's normal (any length but zero).
    pub n: DVec3,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for RayPlane {
    fn default() -> Self {
        Self {
            ray: Ray {
                origin: DVec3::new(3.0, 12.0, 0.0),
                dir: DVec3::new(2.0, -1.0, 0.0),
            },
            p: DVec3::new(14.0, 4.0, 0.0),
            n: DVec3::new(-1.0, 2.0, 0.0),
            width: 24,
            height: 16,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-plane",
    section: "2.3.1",
    title: "Ray–plane intersection",
    versions: &[Version {
        caption: "§2.3.1 — ray–plane intersection",
        listing: &LISTING,
    }],
    notes: &[
        "Drawn to scale in the plane z = 0: the plane is the line through p across n. The \
         dashed segment is ro's distance to the plane, dist; each unit of t changes it by \
         speed = rd·n ÷ ‖n‖, so t = −dist ÷ speed.",
        "Neither rd nor n needs unit length: their lengths cancel in t.",
        "Buttons set the named cases: a hit, a parallel ray (rd·n = 0) and a plane behind \
         the origin (t < 0).",
    ],
};

impl Lesson for RayPlane {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn params(&self) -> Vec<Param> {
        let mut p = super::ray_inputs::ray_params(&self.ray);
        p.extend(vec3_params(
            POINT,
            self.p,
            [
                "x of a point on the plane",
                "y of a point on the plane",
                "z of a point on the plane",
            ],
        ));
        p.extend(vec3_params(
            NORMAL,
            self.n,
            [
                "x of the plane's normal n (any length)",
                "y of the plane's normal n",
                "z of the plane's normal n",
            ],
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
            (POINT, &mut self.p),
            (NORMAL, &mut self.n),
        ] {
            if let Some(done) = set_vec3(name, text, names, v) {
                return done;
            }
        }
        Err(unknown_param(
            name,
            "ox oy oz dx dy dz px py pz nx ny nz width height",
        ))
    }
    fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let _ = ray_plane(self.ray, self.p, self.n, &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        Some(t_result(ray_plane(self.ray, self.p, self.n, &mut ())))
    }
    fn handles(&self) -> Vec<Handle> {
        let mut h = ray_handles(&self.ray).to_vec();
        h.push(Handle {
            name: "p",
            at: [self.p.x, self.p.y],
            rgb: [0.0, 0.620, 0.451],
        });
        let len = self.n.truncate().length().max(1e-9);
        let tip = [
            self.p.x + 2.0 * self.n.x / len,
            self.p.y + 2.0 * self.n.y / len,
        ];
        h.push(Handle {
            name: "n",
            at: tip,
            rgb: [0.337, 0.706, 0.914],
        });
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        match index {
            0 | 1 => drag_ray(&mut self.ray, index, to),
            2 => {
                if let Some(p) = dragged(to, self.p.z) {
                    self.p = p;
                }
            }
            3 => {
                if let Some(tip) = dragged(to, self.p.z) {
                    let n = tip - self.p;
                    if n.truncate().length() > 1e-3 {
                        self.n = DVec3::new(n.x, n.y, self.n.z);
                    }
                }
            }
            _ => {}
        }
    }
    fn actions(&self) -> &'static [&'static str] {
        PRESETS
    }
    fn act(&mut self, name: &str) -> bool {
        let d = Self::default();
        match name {
            "Preset: hit" => {
                *self = Self {
                    width: self.width,
                    height: self.height,
                    ..d
                }
            }
            "Preset: parallel" => {
                *self = Self {
                    width: self.width,
                    height: self.height,
                    ..d
                };
                self.ray.dir = DVec3::new(2.0, 1.0, 0.0);
            }
            "Preset: behind" => {
                *self = Self {
                    width: self.width,
                    height: self.height,
                    ..d
                };
                self.ray.dir = DVec3::new(-2.0, 1.0, 0.0);
            }
            _ => return false,
        }
        true
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::hit_question(trace, k, "plane")
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let reach = (self.width + self.height) as f64 * 2.0;
        let mut marks = Vec::new();
        // The plane's trace in z = 0: through p, across n.
        let (nx, ny) = (self.n.x, self.n.y);
        let len = nx.hypot(ny);
        if len > 0.0 {
            let along = [-ny / len * reach, nx / len * reach];
            marks.push(Mark::Segment {
                from: [self.p.x - along[0], self.p.y - along[1]],
                to: [self.p.x + along[0], self.p.y + along[1]],
                role: Role::Ideal,
            });
            marks.push(Mark::Arrow {
                from: [self.p.x, self.p.y],
                to: [self.p.x + 2.0 * nx / len, self.p.y + 2.0 * ny / len],
                label: "n",
                role: Role::StartOffset,
            });
            // ro's foot on the plane: its distance, drawn.
            if let Some(dist) = num(step, "dist") {
                let o = [self.ray.origin.x, self.ray.origin.y];
                marks.push(Mark::Segment {
                    from: o,
                    to: [o[0] - dist * nx / len, o[1] - dist * ny / len],
                    role: Role::Boundary,
                });
            }
        }
        marks.extend(ray_marks(&self.ray, reach));
        if let Some(h) = xy(step, "hit") {
            marks.push(Mark::Point {
                at: h,
                label: "hit",
                role: Role::Current,
            });
        } else if let Some(t) = num(step, "t") {
            let o = self.ray.origin;
            marks.push(Mark::Point {
                at: [o.x + t * self.ray.dir.x, o.y + t * self.ray.dir.y],
                label: "ro + t·rd",
                role: Role::Boundary,
            });
        }
        let off =
            self.ray.origin.z != 0.0 || self.ray.dir.z != 0.0 || self.p.z != 0.0 || self.n.z != 0.0;
        marks.extend(super::ray_inputs::off_plane_note(off, self.height));
        marks
    }
}
