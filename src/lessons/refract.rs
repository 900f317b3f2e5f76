//! Lesson `refract`: §2.6.3, Snell's law at one surface, corrected, drawn to scale.

use glam::DVec3;

use super::params::{parse_num_in, unknown_input};
use super::ray_inputs::{dragged, frame_and_run, vec3_input, xy, Frame, Vec3Input};
use super::{fixed, line, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version};
use crate::algo::refract::{refract_read, Bent};
use crate::trace::{Recorder, Step, Value};

/// The listing of §2.6.3, corrected.
pub const LISTING: [ListingLine; 7] = [
    line(1, 0, "a ⇐ e·n"),
    fixed(
        2,
        0,
        "if a < 0 then n ⇐ −n, a ⇐ −a",
        "Added: the formulas need e·n > 0. A ray leaving through the back of a surface flips \
         n; n1 stays the index of the medium the ray is in (ERRATA 41f).",
    ),
    fixed(
        3,
        0,
        "b ⇐ (n1/n2)·√(1 − a²)              — sin θ2",
        "Corrected: the booklet prints √(1 − a), dropping the square; sin θ1 = √(1 − (e·n)²) = \
         ‖e − (e·n)n‖ (the text's ‖−e − (e·n)n‖ has the wrong sign) (ERRATA 41a, b).",
    ),
    fixed(
        4,
        0,
        "if b ≥ 1 then",
        "This is total internal reflection; the booklet calls it refraction (ERRATA 41e).",
    ),
    line(5, 1, "return 2(n·e)n − e                 — reflect"),
    fixed(
        6,
        0,
        "c ⇐ √(1 − (n1/n2)²(1 − a²))        — cos θ2",
        "Corrected: the square on a is missing in the booklet (ERRATA 41c).",
    ),
    fixed(
        7,
        0,
        "return T = (n1/n2)(−e + a·n) − c·n",
        "Corrected: the booklet prints −a·n. With it, 30° from air into glass gives ‖T‖ = \
         2.15 and sin θ2 = 0.155 instead of Snell's 1 and 0.333 (ERRATA 41d); its T is kept \
         in the variables and drawn dashed.",
    ),
];

/// The listing as printed (ERRATA 41 b–d), for `listing=printed`. Line 2's flip is kept.
pub const PRINTED: [ListingLine; 7] = {
    let mut l = LISTING;
    l[2] = fixed(
        3,
        0,
        "b ⇐ (n1/n2)·√(1 − a)               — sin θ2?",
        "As printed, and wrong: the square on a is missing, so b is not sin θ2 and Snell's \
         law fails (ERRATA 41b).",
    );
    l[5] = fixed(
        6,
        0,
        "c ⇐ √(1 − (n1/n2)²(1 − a))         — cos θ2?",
        "As printed, and wrong: the square on a is missing again (ERRATA 41c).",
    );
    l[6] = fixed(
        7,
        0,
        "return T = (n1/n2)(−e − a·n) − c·n",
        "As printed, and wrong: −a·n instead of +a·n. At 30° from air into glass ‖T‖ comes out \
         2.15, not 1 (ERRATA 41d). Compare with listing = corrected.",
    );
    l
};

const EYE: Vec3Input = vec3_input!(["ex", "ey", "ez"] of "e, the direction toward the eye");
const NORMAL: Vec3Input = vec3_input!(["nx", "ny", "nz"] of "the surface normal n");
/// The indices' range, as their inputs write it.
const INDEX: &str = "0.01..100";
/// What `listing=printed` changes.
const LISTING_DOC: &str = "corrected, or the booklet's printed listing (ERRATA 41 b–d)";
const PRESETS: &[&str] = &[
    "Preset: air → glass 30°",
    "Preset: glass → air 50°",
    "Preset: leaving",
];
/// Where the surface point sits on the canvas, and how long the drawn rays are.
const O: [f64; 2] = [12.0, 8.0];
const LEN: f64 = 6.0;

/// The unit vector along the x and y of `v`, or `None` when they are both zero.
fn unit_xy(v: DVec3) -> Option<[f64; 2]> {
    let l = v.truncate().length();
    (l > 0.0).then(|| [v.x / l, v.y / l])
}

/// The refraction lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct Refract {
    /// Toward where the ray came from (normalised before use).
    pub e: DVec3,
    /// The surface normal (normalised before use).
    pub n: DVec3,
    /// The index of the medium the ray is in.
    pub n1: f64,
    /// The index of the medium beyond the surface.
    pub n2: f64,
    /// The listing read, and the screen.
    pub frame: Frame,
}

impl Default for Refract {
    fn default() -> Self {
        let (s, c) = 30.0_f64.to_radians().sin_cos();
        Self {
            e: DVec3::new(-s, c, 0.0),
            n: DVec3::Y,
            n1: 1.0,
            n2: 1.5,
            frame: Frame::default(),
        }
    }
}

impl Refract {
    /// The listing run on the current inputs into `rec`.
    fn run<R: Recorder>(&self, rec: &mut R) -> Result<Bent, &'static str> {
        refract_read(self.e, self.n, self.n1, self.n2, self.frame.reading, rec)
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "refract",
    section: "2.6.3",
    title: "Refraction (Snell's law)",
    resizable: true,
    listed_by: &[],
    versions: &[
        Version {
            caption: "§2.6.3 — the transmitted ray, corrected",
            listing: &LISTING,
        },
        Version {
            caption: "§2.6.3 — the transmitted ray as printed",
            listing: &PRINTED,
        },
    ],
    notes: &[
        "The surface through the middle of the grid, n its normal, e the unit vector back \
         toward where the ray came from: the ray arrives along −e, and leaves along T.",
        "Snell's law: n1 sin θ1 = n2 sin θ2, both printed in the variables. From the denser \
         medium past the critical angle (sin θ2 would exceed 1) all the light is \
         reflected.",
        "Drag the eye handle to change the angle of incidence, and the normal's tip to \
         tilt the surface; the buttons set the named cases.",
    ],
};

impl Lesson for Refract {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    frame_and_run!();
    fn params(&self) -> Vec<Param> {
        let mut p = [EYE.params(self.e), NORMAL.params(self.n)].concat();
        let indices = [
            ("n1", self.n1, "the index of refraction on the eye's side"),
            ("n2", self.n2, "the index of refraction on the other side"),
        ];
        p.extend(indices.map(|(name, v, doc)| Param::num(name, v, INDEX, doc)));
        p.extend(self.frame.params(Some(LISTING_DOC)));
        p
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        let index = |slot: &mut f64| parse_num_in(name, text, 0.01, 100.0).map(|v| *slot = v);
        let done = match name {
            "n1" => Some(index(&mut self.n1)),
            "n2" => Some(index(&mut self.n2)),
            _ => EYE
                .set(name, text, &mut self.e)
                .or_else(|| NORMAL.set(name, text, &mut self.n))
                .or_else(|| self.frame.set(name, text, true)),
        };
        done.unwrap_or_else(|| Err(unknown_input(name, &self.params())))
    }
    fn result(&self) -> Option<serde_json::Value> {
        Some(match self.run(&mut ()) {
            Ok(b) => serde_json::json!({
                "direction": b.direction.to_array(),
                "reflected": b.reflected,
            }),
            Err(why) => serde_json::json!({ "direction": null, "error": why }),
        })
    }
    fn handles(&self) -> Vec<Handle> {
        let unit = |v: DVec3| unit_xy(v).unwrap_or([0.0, 1.0]);
        let (e, n) = (unit(self.e), unit(self.n));
        vec![
            Handle::new(
                "eye side (e)",
                [O[0] + LEN * e[0], O[1] + LEN * e[1]],
                [0.9, 0.15, 0.1],
            ),
            Handle::new(
                "normal (n)",
                [O[0] + 3.0 * n[0], O[1] + 3.0 * n[1]],
                [0.337, 0.706, 0.914],
            ),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        let Some(p) = dragged(to, 0.0) else { return };
        let d = DVec3::new(p.x - O[0], p.y - O[1], 0.0);
        if d.length() < 0.2 {
            return;
        }
        let d = d.normalize();
        let r = |v: f64| (v * 10_000.0).round() / 10_000.0;
        let d = DVec3::new(r(d.x), r(d.y), 0.0);
        match index {
            0 => self.e = d,
            1 => self.n = d,
            _ => {}
        }
    }
    fn actions(&self) -> &'static [&'static str] {
        PRESETS
    }
    fn act(&mut self, name: &str) -> bool {
        let at = |deg: f64| {
            let (s, c) = deg.to_radians().sin_cos();
            DVec3::new(-s, c, 0.0)
        };
        let (e, n, n1, n2) = match name {
            "Preset: air → glass 30°" => (at(30.0), DVec3::Y, 1.0, 1.5),
            "Preset: glass → air 50°" => (at(50.0), DVec3::Y, 1.5, 1.0),
            "Preset: leaving" => (at(20.0), -DVec3::Y, 1.5, 1.0),
            _ => return false,
        };
        (self.e, self.n, self.n1, self.n2) = (e, n, n1, n2);
        true
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let reach = (self.frame.width + self.frame.height) as f64;
        let nn = unit_xy(self.n).unwrap_or([0.0, 1.0]);
        let along = [-nn[1], nn[0]];
        let at = |d: [f64; 2], k: f64| [O[0] + k * d[0], O[1] + k * d[1]];
        let mut marks = vec![
            Mark::segment(at(along, -reach), at(along, reach), Role::Ideal),
            Mark::arrow(O, at(nn, 3.0), "n", Role::StartOffset),
            Mark::label(
                at([nn[0] + 0.7 * along[0], nn[1] + 0.7 * along[1]], 5.0),
                format!("n1 = {}", self.n1).into(),
            ),
            Mark::label(
                at([-nn[0] + 0.7 * along[0], -nn[1] + 0.7 * along[1]], 5.0),
                format!("n2 = {}", self.n2).into(),
            ),
        ];
        if let Some(e) = unit_xy(self.e) {
            // The head stops a little short of the surface, so that its barbs do not lie
            // along the surface line like a third ray.
            marks.push(Mark::arrow(at(e, LEN), at(e, 0.35), "−e", Role::Increment));
        }
        for (name, label) in [("T", "T"), ("reflected", "reflected")] {
            if let Some(d) = xy(step, name) {
                // A T longer than one (the printed listing's) is drawn at unit length so that
                // it stays on the grid, and says how long it is.
                let len = d[0].hypot(d[1]);
                let (d, label) = if len > 1.0 + 1e-9 {
                    ([d[0] / len, d[1] / len], "T (‖T‖ > 1: drawn at length 1)")
                } else {
                    (d, label)
                };
                marks.push(Mark::Arrow {
                    from: O,
                    to: at(d, LEN),
                    label,
                    role: Role::Increment,
                });
            }
        }
        if let Some(d) = xy(step, "booklet's T") {
            marks.push(Mark::segment(O, at(d, LEN), Role::Boundary));
            marks.push(Mark::label(at(d, LEN + 0.3), "booklet's T".into()));
        }
        if let Some(Value::Num(b)) = step.var("b = sin θ2") {
            marks.push(Mark::label(
                [O[0] + 0.5, O[1] - 0.6],
                format!("sin θ2 = {b:.3}").into(),
            ));
        }
        marks
    }
}
