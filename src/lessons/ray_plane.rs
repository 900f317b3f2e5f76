//! Lesson `ray-plane`: §2.3.1, a ray and a plane (point and normal) drawn to scale.

use glam::DVec3;

use super::ray_inputs::{dragged, num, vec3_input, xy, RayLesson, Target, Vec3Input};
use super::{fixed, line, About, Handle, ListingLine, Mark, Param, Role, Version};
use crate::algo::rays::{ray_plane, Outcome, Ray};
use crate::algo::Reading;
use crate::trace::{Recorder, Step};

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

const POINT: Vec3Input = vec3_input!(["px", "py", "pz"] of "a point on the plane");
const NORMAL: Vec3Input = vec3_input!(["nx", "ny", "nz"] of "the plane's normal n", "(any length)");

/// The ray–plane lesson: a ray aimed at a [`Plane`].
pub type RayPlane = RayLesson<Plane>;

/// The plane a ray is aimed at.
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// A point on the plane.
    pub p: DVec3,
    /// The plane's normal (any length but zero).
    pub n: DVec3,
}

impl Default for Plane {
    fn default() -> Self {
        Self {
            p: DVec3::new(14.0, 4.0, 0.0),
            n: DVec3::new(-1.0, 2.0, 0.0),
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-plane",
    section: "2.3.1",
    title: "Ray–plane intersection",
    resizable: true,
    listed_by: &[],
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

impl Target for Plane {
    const ABOUT: &'static About = &ABOUT;
    const LISTING_INPUT: Option<&'static str> = None;
    const PRESETS: &'static [&'static str] = &["Preset: hit", "Preset: parallel", "Preset: behind"];
    const NOUN: &'static str = "plane";
    const RAY: Ray = Ray {
        origin: DVec3::new(3.0, 12.0, 0.0),
        dir: DVec3::new(2.0, -1.0, 0.0),
    };

    fn params(&self) -> Vec<Param> {
        [POINT.params(self.p), NORMAL.params(self.n)].concat()
    }
    fn set(&mut self, name: &str, text: &str) -> Option<Result<(), String>> {
        POINT
            .set(name, text, &mut self.p)
            .or_else(|| NORMAL.set(name, text, &mut self.n))
    }
    /// §2.3.1 has one listing: `reading` changes nothing.
    fn intersect<R: Recorder>(&self, ray: Ray, _reading: Reading, rec: &mut R) -> Outcome {
        ray_plane(ray, self.p, self.n, rec)
    }
    fn handles(&self) -> Vec<Handle> {
        let len = self.n.truncate().length().max(1e-9);
        let tip = [
            self.p.x + 2.0 * self.n.x / len,
            self.p.y + 2.0 * self.n.y / len,
        ];
        vec![
            Handle::new("p", [self.p.x, self.p.y], [0.0, 0.620, 0.451]),
            Handle::new("n", tip, [0.337, 0.706, 0.914]),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        let Some(p) = dragged(to, self.p.z) else {
            return;
        };
        match index {
            0 => self.p = p,
            1 => {
                let n = p - self.p;
                if n.truncate().length() > 1e-3 {
                    self.n = DVec3::new(n.x, n.y, self.n.z);
                }
            }
            _ => {}
        }
    }
    fn preset(name: &str) -> Option<(Ray, Self)> {
        let dir = match name {
            "Preset: hit" => Self::RAY.dir,
            "Preset: parallel" => DVec3::new(2.0, 1.0, 0.0),
            "Preset: behind" => DVec3::new(-2.0, 1.0, 0.0),
            _ => return None,
        };
        Some((Ray { dir, ..Self::RAY }, Self::default()))
    }
    fn marks_under(&self, ray: &Ray, step: &Step, reach: f64) -> Vec<Mark> {
        let mut marks = Vec::new();
        // The plane's trace in z = 0: through p, across n.
        let (nx, ny) = (self.n.x, self.n.y);
        let len = nx.hypot(ny);
        if len > 0.0 {
            let along = [-ny / len * reach, nx / len * reach];
            marks.push(Mark::segment(
                [self.p.x - along[0], self.p.y - along[1]],
                [self.p.x + along[0], self.p.y + along[1]],
                Role::Ideal,
            ));
            marks.push(Mark::arrow(
                [self.p.x, self.p.y],
                [self.p.x + 2.0 * nx / len, self.p.y + 2.0 * ny / len],
                "n",
                Role::StartOffset,
            ));
            // ro's foot on the plane: its distance, drawn.
            if let Some(dist) = num(step, "dist") {
                let o = [ray.origin.x, ray.origin.y];
                marks.push(Mark::segment(
                    o,
                    [o[0] - dist * nx / len, o[1] - dist * ny / len],
                    Role::Boundary,
                ));
            }
        }
        marks
    }
    fn marks_over(&self, ray: &Ray, step: &Step, _reach: f64) -> Vec<Mark> {
        // Where the line meets the plane, until it is the hit (or is behind the origin).
        match (xy(step, "hit"), num(step, "t")) {
            (None, Some(t)) => vec![Mark::point(
                [ray.origin.x + t * ray.dir.x, ray.origin.y + t * ray.dir.y],
                "ro + t·rd",
                Role::Boundary,
            )],
            _ => Vec::new(),
        }
    }
    fn off_plane(&self) -> bool {
        self.p.z != 0.0 || self.n.z != 0.0
    }
}
