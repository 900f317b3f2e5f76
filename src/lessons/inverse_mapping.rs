//! Lesson `inverse-mapping`: §2.4, where a hit lies on a sphere (longitude, latitude, the
//! texel) or a triangle (barycentrics, and the colour they interpolate).

use glam::DVec3;

use super::params::{parse_choice, unknown_input};
use super::ray_inputs::dragged;
use super::{
    fixed, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine, Mark, Param,
    Role, Version,
};
use crate::algo::inverse::{sphere_point, Barycentric, PlaneTriangle};
use crate::algo::Screen;
use crate::trace::{Clamp, Fragment, PushSome, Recorder, Step, Trace, Value, Var};

/// §2.4.1.
pub const SPHERE: [ListingLine; 6] = [
    line(1, 0, "n ⇐ (p − c) ÷ r"),
    line(2, 0, "lon ⇐ atan2(n_x, n_z)"),
    fixed(
        3,
        0,
        "lat ⇐ atan2(n_y, √(n_x² + n_z²))",
        "y is up, so this is asin(n_y) (ERRATA 28: correct as printed).",
    ),
    line(4, 0, "u, v ⇐ lon ÷ 2π + ½, lat ÷ π + ½;  texel at (u, v)"),
    line(5, 0, "plot the texel's colour").writes(),
    line(6, 0, "every other pixel of the sphere: the same").writes(),
];

/// §2.4.2.
pub const TRIANGLE: [ListingLine; 7] = [
    line(1, 0, "n ⇐ (p1 − p0) × (p2 − p0)"),
    line(2, 0, "a1 ⇐ (p2 − p0) × n;  e1 ⇐ a1 ÷ (a1·(p1 − p0))"),
    line(3, 0, "a2 ⇐ (p1 − p0) × n;  e2 ⇐ a2 ÷ (a2·(p2 − p0))"),
    fixed(
        4,
        0,
        "b1 ⇐ e1·(p − p0);  b2 ⇐ e2·(p − p0);  b0 ⇐ 1 − b1 − b2",
        "Six multiplies and nine adds once e1 and e2 are stored, as the booklet says (ERRATA \
         29: checked on random triangles). Rounded, a b that is exactly 0 (p on an edge or at \
         a corner) can come out as ±1e−16, and a b within round-off of 0 can get the wrong \
         sign; where the rounded sign differs from the exact one (line 5), the app shows the \
         b computed from exact edge functions instead: exactly 0 on an edge.",
    ),
    fixed(
        5,
        0,
        "inside ⇐ every b > 0, or b = 0 on a left or bottom edge",
        "Changed: the booklet's test is b0 > 0 and b1 > 0 and b2 > 0, strictly inside \
         (ERRATA 29), which leaves out a pixel whose centre lies exactly on an edge. The app \
         fills shapes half-open (its convention; ERRATA 6c): a point on an edge counts \
         when the triangle lies to the edge's right (a left edge) or, for a horizontal edge, \
         above it (a bottom edge), so two triangles sharing an edge fill each centre on it \
         exactly once. At a corner both of its edges must count: the default top corner p2 = \
         (8, 14) is out. Whether a b is 0, and its sign, are decided exactly (from the sign \
         of that edge's edge function), not from the rounded b.",
    ),
    line(6, 0, "colour ⇐ b0 c0 + b1 c1 + b2 c2"),
    line(7, 0, "every pixel of the triangle: the same").writes(),
];

const SHAPES: &[&str] = &["triangle", "sphere"];
const CORNER_RGB: [[f64; 3]; 3] = [[0.9, 0.15, 0.1], [0.1, 0.75, 0.2], [0.1, 0.3, 0.95]];

/// The texture on the sphere: a globe's grid, 12 × 6 cells, the prime meridian marked.
pub fn globe(u: f64, v: f64) -> [f64; 3] {
    let (i, j) = ((u * 12.0).floor() as i64, (v * 6.0).floor() as i64);
    let meridian = (u * 12.0 - 6.0).abs() < 0.25;
    if meridian {
        [0.85, 0.2, 0.2]
    } else if (i + j).rem_euclid(2) == 0 {
        [0.2, 0.45, 0.75]
    } else {
        [0.35, 0.65, 0.4]
    }
}

/// The inverse-mapping lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseMapping {
    /// Which object.
    pub shape: &'static str,
    /// The triangle's corners (in z = 0).
    pub corners: [DVec3; 3],
    /// The hit point on the triangle's plane.
    pub p: DVec3,
    /// The sphere's centre.
    pub centre: DVec3,
    /// The sphere's radius.
    pub radius: f64,
    /// The hit on the sphere, as the point of the visible disc it is seen at.
    pub seen: [f64; 2],
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for InverseMapping {
    fn default() -> Self {
        Self {
            shape: "triangle",
            corners: [
                DVec3::new(2.0, 2.0, 0.0),
                DVec3::new(21.0, 4.0, 0.0),
                DVec3::new(8.0, 14.0, 0.0),
            ],
            p: DVec3::new(11.0, 6.5, 0.0),
            centre: DVec3::new(12.0, 8.0, 0.0),
            radius: 7.0,
            seen: [15.0, 10.0],
            screen: Screen::new(24, 16),
        }
    }
}

impl InverseMapping {
    /// The sphere point seen at device point `at` (the visible hemisphere, facing +z), if on
    /// the disc.
    fn on_sphere(&self, at: [f64; 2]) -> Option<DVec3> {
        let (dx, dy) = (at[0] - self.centre.x, at[1] - self.centre.y);
        let s = self.radius * self.radius - dx * dx - dy * dy;
        (s >= 0.0).then(|| self.centre + DVec3::new(dx, dy, s.sqrt()))
    }

    fn sphere_trace<R: Recorder>(&self, screen: Screen, rec: &mut R) {
        let c = self.centre;
        let one = |p: DVec3, px: i64, py: i64, rec: &mut R, detail: bool| {
            let s = sphere_point(p, c, self.radius);
            let mut v: Vec<Var> = vec![("pixel", Value::Pixel(px, py)), ("p", Value::dvec3(p))];
            v.push(("n", Value::dvec3(s.n)));
            if detail {
                rec.step(1, || v.clone());
            }
            v.push(("lon (degrees)", Value::Num(s.lon.to_degrees())));
            if detail {
                rec.step(2, || v.clone());
            }
            v.push(("lat (degrees)", Value::Num(s.lat.to_degrees())));
            if detail {
                rec.step(3, || v.clone());
            }
            v.push(("u", Value::Num(s.u)));
            v.push(("v", Value::Num(s.v)));
            let rgb = globe(s.u, s.v);
            v.push(("texel colour", Value::rgb(rgb)));
            if detail {
                rec.step(4, || v.clone());
            }
            // The step first: a pixel belongs to the step before it (the line that writes it).
            rec.step(if detail { 5 } else { 6 }, || v.clone());
            if screen.contains(px, py) {
                rec.plot(Fragment {
                    x: px,
                    y: py,
                    rgba: [rgb[0], rgb[1], rgb[2], 1.0],
                });
            }
        };
        if let Some(p) = self.on_sphere(self.seen) {
            let (px, py) = super::nearest_pixel(self.seen, 1e6);
            one(p, px, py, rec, true);
        }
        for py in 0..screen.height {
            for px in 0..screen.width {
                if rec.is_full() {
                    return;
                }
                if let Some(p) = self.on_sphere([px as f64, py as f64]) {
                    one(p, px, py, rec, false);
                }
            }
        }
    }

    fn triangle_trace<R: Recorder>(&self, screen: Screen, rec: &mut R) {
        let [p0, p1, p2] = self.corners;
        let mut v: Vec<Var> = vec![
            ("p0", Value::dvec3(p0)),
            ("p1", Value::dvec3(p1)),
            ("p2", Value::dvec3(p2)),
            ("p", Value::dvec3(self.p)),
        ];
        let n = (p1 - p0).cross(p2 - p0);
        v.push(("n", Value::dvec3(n)));
        rec.step(1, || v.clone());
        let plane = PlaneTriangle::new([[p0.x, p0.y], [p1.x, p1.y], [p2.x, p2.y]]);
        let (Some(b), Some(plane)) = (Barycentric::new(p0, p1, p2), plane) else {
            v.push((
                "problem",
                Value::Text("the corners are in a line: no triangle"),
            ));
            rec.step(1, || v.clone());
            return;
        };
        v.push(("e1", Value::dvec3(b.e1)));
        rec.step(2, || v.clone());
        v.push(("e2", Value::dvec3(b.e2)));
        rec.step(3, || v.clone());
        // Line 4 as the booklet computes it, each b whose rounded sign is not its exact sign
        // replaced by the exact edge functions' (exactly 0 on an edge).
        let bary = |q: DVec3| -> [f64; 3] {
            let booklet = b.of(q);
            let exact = plane.barycentrics([q.x, q.y]);
            std::array::from_fn(|k| {
                if booklet[k].partial_cmp(&0.0) == exact[k].partial_cmp(&0.0) {
                    booklet[k]
                } else {
                    exact[k]
                }
            })
        };
        let [b0, b1, b2] = bary(self.p);
        v.push(("b0", Value::Num(b0)));
        v.push(("b1", Value::Num(b1)));
        v.push(("b2", Value::Num(b2)));
        rec.step(4, || v.clone());
        let inside = plane.covers([self.p.x, self.p.y]);
        v.push(("inside", Value::Bool(inside)));
        rec.step(5, || v.clone());
        let mix = |w: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|k| (0..3).map(|i| w[i] * CORNER_RGB[i][k]).sum::<f64>())
        };
        let colour = mix([b0, b1, b2]);
        v.push(("colour", Value::rgb(colour.map(|c| c.clamp(0.0, 1.0)))));
        v.push_some(
            "colour by the formula",
            Clamp::rgb("colour", colour),
            Value::clamped,
        );
        rec.step(6, || v.clone());
        // Line 7 writes every pixel of the triangle: its step first, as a pixel belongs to the
        // step before it.
        rec.step(7, || v.clone());
        for py in 0..screen.height {
            for px in 0..screen.width {
                if rec.is_full() {
                    return;
                }
                // Line 5's test, half-open, decided exactly.
                if plane.covers([px as f64, py as f64]) {
                    let c = mix(bary(DVec3::new(px as f64, py as f64, 0.0)));
                    rec.plot(Fragment {
                        x: px,
                        y: py,
                        rgba: [c[0], c[1], c[2], 1.0],
                    });
                }
            }
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "inverse-mapping",
    section: "2.4",
    title: "Inverse mapping and barycentrics",
    resizable: true,
    listed_by: &["shape"],
    versions: &[
Version { caption: "§2.4.2 — inverse triangle mapping (barycentrics)", listing: &TRIANGLE },
Version { caption: "§2.4.1 — inverse sphere mapping", listing: &SPHERE },
],
    notes: &[
        "triangle: drag p and the corners. e1 (its direction drawn from p0) is \
         perpendicular to the edge p0–p2 and scaled so that e1·(p1 − p0) = 1: b1 grows from 0 on that edge to 1 at p1 (the \
         dashed lines are b1 = ½ and b2 = ½). The pixels are coloured by their own \
         barycentrics, blending the corners' red, green and blue. A pixel is filled when \
         line 5 finds its centre inside: centres exactly on a left or bottom edge are in, \
         on a right or top edge out (the app's half-open rule). A corner dragged onto whole \
         numbers is itself a pixel centre, filled only where both its edges are left or \
         bottom ones.",
        "sphere: the disc is the sphere seen from +z; drag the point to choose the hit. \
         Every pixel of the disc is mapped back to longitude and latitude and coloured \
         by a globe texture (12 × 6 cells, the prime meridian red): the cells crowd \
         toward the rim and the poles.",
    ],
};
impl Lesson for InverseMapping {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let coord = "-1e6..1e6";
        let mut p = vec![Param::choice(
            "shape",
            self.shape,
            SHAPES,
            "what is mapped back: a triangle (barycentrics) or a sphere (longitude, latitude)",
        )];
        if self.shape == "sphere" {
            p.extend([
                Param::num(
                    "cx",
                    self.centre.x,
                    coord,
                    "x of the sphere's centre (device coordinates)",
                ),
                Param::num("cy", self.centre.y, coord, "y of the sphere's centre"),
                Param::num(
                    "r",
                    self.radius,
                    "> 0, ≤ 1e6",
                    "the sphere's radius, in pixels",
                ),
                Param::num(
                    "sx",
                    self.seen[0],
                    coord,
                    "x of the hit, where it is seen on the disc",
                ),
                Param::num(
                    "sy",
                    self.seen[1],
                    coord,
                    "y of the hit, where it is seen on the disc",
                ),
            ]);
        } else {
            const DOCS: [[&str; 2]; 3] = [
                ["x of corner p0 (device coordinates)", "y of corner p0"],
                ["x of corner p1", "y of corner p1"],
                ["x of corner p2", "y of corner p2"],
            ];
            for (k, names) in [["x0", "y0"], ["x1", "y1"], ["x2", "y2"]]
                .iter()
                .enumerate()
            {
                p.push(Param::num(names[0], self.corners[k].x, coord, DOCS[k][0]));
                p.push(Param::num(names[1], self.corners[k].y, coord, DOCS[k][1]));
            }
            p.push(Param::num(
                "px",
                self.p.x,
                coord,
                "x of the point p whose barycentrics are found",
            ));
            p.push(Param::num("py", self.p.y, coord, "y of the point p"));
        }
        p
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        if name == "shape" {
            self.shape = parse_choice(name, text, SHAPES)?;
            return Ok(());
        }
        let v = super::params::parse_coord(name, text)?;
        match name {
            "x0" => self.corners[0].x = v,
            "y0" => self.corners[0].y = v,
            "x1" => self.corners[1].x = v,
            "y1" => self.corners[1].y = v,
            "x2" => self.corners[2].x = v,
            "y2" => self.corners[2].y = v,
            "px" => self.p.x = v,
            "py" => self.p.y = v,
            "cx" => self.centre.x = v,
            "cy" => self.centre.y = v,
            "r" if v > 0.0 => self.radius = v,
            "r" => return Err(format!("r: {v} must be > 0")),
            "sx" => self.seen[0] = v,
            "sy" => self.seen[1] = v,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        if self.shape == "sphere" {
            self.sphere_trace(self.screen(), &mut trace);
        } else {
            self.triangle_trace(self.screen(), &mut trace);
        }
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        if self.shape == "sphere" {
            return vec![
                // The hit point is the listing's p ("n ⇐ (p − c) ÷ r"), seen at its (x, y).
                Handle::new("p", self.seen, [0.941, 0.894, 0.259]),
                Handle::new(
                    "r",
                    [self.centre.x + self.radius, self.centre.y],
                    [0.337, 0.706, 0.914],
                ),
            ];
        }
        let mut h: Vec<Handle> = ["p0", "p1", "p2"]
            .iter()
            .zip(self.corners)
            .zip(CORNER_RGB)
            .map(|((name, c), rgb)| Handle {
                name,
                at: [c.x, c.y],
                rgb,
                hollow: false,
                away_from: None,
            })
            .collect();
        h.push(Handle::new(
            "p",
            [self.p.x, self.p.y],
            [0.941, 0.894, 0.259],
        ));
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        let Some(q) = dragged(to, 0.0) else { return };
        if self.shape == "sphere" {
            match index {
                0 => {
                    // Keep the point on the disc.
                    let d = [q.x - self.centre.x, q.y - self.centre.y];
                    let len = d[0].hypot(d[1]);
                    let k = if len > self.radius * 0.999 {
                        self.radius * 0.999 / len
                    } else {
                        1.0
                    };
                    self.seen = [self.centre.x + k * d[0], self.centre.y + k * d[1]];
                }
                1 => {
                    let r = (q.x - self.centre.x).hypot(q.y - self.centre.y);
                    if r > 0.5 {
                        self.radius = (r * 100.0).round() / 100.0;
                    }
                }
                _ => {}
            }
            return;
        }
        match index {
            0..=2 => self.corners[index] = q,
            3 => self.p = q,
            _ => {}
        }
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = Vec::new();
        if self.shape == "sphere" {
            marks.push(Mark::circle(
                [self.centre.x, self.centre.y],
                self.radius,
                Role::Ideal,
            ));
            marks.extend(step_pixel_mark(step));
            return marks;
        }
        let [p0, p1, p2] = self.corners;
        marks.push(Mark::Polyline {
            points: [p0, p1, p2, p0].iter().map(|c| [c.x, c.y]).collect(),
            role: Role::Ideal,
        });
        // The lines b1 = ½ and b2 = ½: halfway between an edge and the opposite corner.
        let mid = |a: DVec3, b: DVec3| (a + b) / 2.0;
        marks.push(Mark::segment(
            [mid(p0, p1).x, mid(p0, p1).y],
            [mid(p2, p1).x, mid(p2, p1).y],
            Role::Extension,
        ));
        marks.push(Mark::segment(
            [mid(p0, p2).x, mid(p0, p2).y],
            [mid(p1, p2).x, mid(p1, p2).y],
            Role::Extension,
        ));
        for (name, label) in [("e1", "e1"), ("e2", "e2")] {
            if let Some(Value::Vector { values, .. }) = step.var(name) {
                // e is short (one over the corner's height above the edge): drawn here as
                // its direction, three cells long; its length is in the variables.
                let e = DVec3::new(values[0], values[1], values[2]);
                let len = e.length();
                if len > 0.0 {
                    let d = e / len * 3.0;
                    marks.push(Mark::Arrow {
                        from: [p0.x, p0.y],
                        to: [p0.x + d.x, p0.y + d.y],
                        label,
                        role: Role::Increment,
                    });
                }
            }
        }
        // Unlabelled: the handle at the same place already says "p".
        marks.push(Mark::point([self.p.x, self.p.y], "", Role::Current));
        marks
    }
}
