//! Lesson `photon-map`: §2.7, photons shot from a light through a glass sphere onto the
//! floor, stored where they land, and gathered into the caustic.
//!
//! Left, the floor seen from above, one pixel per 0.2 × 0.2 of floor; right, the side view
//! (the plane z = 0) with the light, the sphere and the photons' paths drawn to scale.

use glam::DVec3;

use super::params::{parse_choice, parse_int, parse_num, set_xy, unknown_input};
use super::refine::Part;
use super::{
    full_view_of, line, About, FullView, Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::photon::{direct, problem, shoot, solid_angle, Flight, PhotonMap, Setup};
use crate::algo::Screen;
use crate::trace::{Fragment, Recorder, Step, Trace, Value};

/// The listing, in the app's words.
pub const LISTING: [ListingLine; 10] = [
    line(
        1,
        0,
        "for each of N photons: a direction in the cone toward the sphere; Φ ⇐ I·Ω / N",
    ),
    line(
        2,
        1,
        "into the glass at p1: bend by Snell's law (n1 = 1, n2 = index)",
    ),
    line(3, 1, "out at p2: bend back (or reflect inside and go on)"),
    line(
        4,
        1,
        "onto the floor: store (x, z, Φ) in the photon map; a photon that misses is lost",
    ),
    line(
        5,
        0,
        "for each floor pixel: find the photons within R of its centre",
    ),
    line(6, 1, "caustic ⇐ Σ Φ / (π R²)"),
    line(
        7,
        1,
        "direct ⇐ I cos θ / d², or 0 in the sphere's shadow (a shadow ray)",
    ),
    line(
        8,
        1,
        "L ⇐ ρ/π · (direct + caustic)     — the floor's radiance, linear",
    ),
    line(
        9,
        1,
        "colour ⇐ min(L, 1)^(1/2.2) · the floor's tint (1, 0.97, 0.9)     — encoded for the screen",
    )
    .writes(),
    line(10, 0, "every other photon, every other pixel: the same").writes(),
];

/// The floor's pixels: `SIDE` × `SIDE`, each `CELL` wide, centred on the origin.
const SIDE: i64 = 24;
const CELL: f64 = 0.2;
const HALF: f64 = SIDE as f64 * CELL / 2.0;
/// The side view: device x of world x = −`HALF`, and cells per world unit.
const SIDE_X0: f64 = SIDE as f64 + 1.5;
const SIDE_SCALE: f64 = 4.0;
const SCREEN_W: i64 = 46;
/// Photons stepped line by line before the rest go one step each.
const DETAIL: usize = 3;
/// Paths drawn in the side view: the most recent ones.
const PATHS: usize = 40;
const RADII: &[&str] = &["0.1", "0.2", "0.4"];
const INDICES: &[&str] = &["1.0", "1.33", "1.5", "1.9"];
const SHOWS: &[&str] = &["both", "caustic", "direct"];
/// The floor's albedo and the light's intensity.
const ALBEDO: f64 = 0.75;
const INTENSITY: f64 = 40.0;
const PHOTON_RGB: [f64; 3] = [0.95, 0.7, 0.05];

/// The photon-mapping lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct PhotonMapLesson {
    /// Photons shot, N.
    pub photons: i64,
    /// The gather radius R (one of [`RADII`]).
    pub radius: &'static str,
    /// The glass's index (one of [`INDICES`]).
    pub ior: &'static str,
    /// What the floor shows (one of [`SHOWS`]).
    pub show: &'static str,
    /// The random numbers' seed.
    pub seed: i64,
    /// The light, in the plane z = 0: `x`, `y`.
    pub light: [f64; 2],
    /// The sphere's centre, in the plane z = 0: `x`, `y`.
    pub centre: [f64; 2],
    /// The floor pixel gathered in detail.
    pub pixel: (i64, i64),
}

impl Default for PhotonMapLesson {
    fn default() -> Self {
        Self {
            photons: 2000,
            radius: "0.2",
            ior: "1.5",
            show: "both",
            seed: 1,
            light: [0.8, 5.0],
            centre: [0.0, 1.6],
            pixel: (11, 12),
        }
    }
}

const SPHERE_R: f64 = 0.8;

/// Floor pixel `(px, py)`'s centre on the floor (`x`, `z`), on a grid `k` times finer.
fn floor_at(px: i64, py: i64, k: i64) -> [f64; 2] {
    let cell = CELL / k as f64;
    [
        -HALF + (px as f64 + 0.5) * cell,
        -HALF + (py as f64 + 0.5) * cell,
    ]
}

/// Where floor point (`x`, `z`) is on the top view, device coordinates.
fn top(at: [f64; 2]) -> [f64; 2] {
    [(at[0] + HALF) / CELL - 0.5, (at[1] + HALF) / CELL - 0.5]
}

/// Where world point `p` is on the side view (its `x`, `y`), device coordinates.
fn side(p: DVec3) -> [f64; 2] {
    [SIDE_X0 + (p.x + HALF) * SIDE_SCALE, -0.5 + p.y * SIDE_SCALE]
}

/// The world (`x`, `y`) of side-view device point `d`.
fn side_inverse(d: [f64; 2]) -> [f64; 2] {
    [
        (d[0] - SIDE_X0) / SIDE_SCALE - HALF,
        (d[1] + 0.5) / SIDE_SCALE,
    ]
}

/// The floor's tint, applied after the display's encoding (line 9).
const TINT: [f64; 3] = [1.0, 0.97, 0.9];

/// Line 9: the radiance `l` as the screen shows it, clamped to 1, γ-encoded (1/2.2) and tinted.
fn display(l: f64) -> [f64; 3] {
    let v = l.clamp(0.0, 1.0).powf(1.0 / 2.2);
    TINT.map(|t| v * t)
}

impl PhotonMapLesson {
    fn setup(&self) -> Setup {
        Setup {
            light: DVec3::new(self.light[0], self.light[1], 0.0),
            intensity: INTENSITY,
            centre: DVec3::new(self.centre[0], self.centre[1], 0.0),
            radius: SPHERE_R,
            ior: self.ior.parse().unwrap_or(1.5),
        }
    }

    fn r(&self) -> f64 {
        self.radius.parse().unwrap_or(0.2)
    }

    /// The photons shot and their map, kept for the inputs they were made for: the trace, each
    /// part of the full view and the marks at every step need them, and none of those changes
    /// them (nor does the chosen pixel or what the floor shows).
    fn map(&self) -> std::rc::Rc<(PhotonMap, Vec<Flight>)> {
        type Inputs = ([f64; 2], [f64; 2], &'static str, &'static str, i64, i64);
        type Made = Option<(Inputs, std::rc::Rc<(PhotonMap, Vec<Flight>)>)>;
        thread_local! {
            static MAP: std::cell::RefCell<Made> = const { std::cell::RefCell::new(None) };
        }
        let inputs = (
            self.light,
            self.centre,
            self.ior,
            self.radius,
            self.photons,
            self.seed,
        );
        super::remembered(&MAP, inputs, || {
            let (photons, flights) = shoot(&self.setup(), self.photons as usize, self.seed);
            std::rc::Rc::new((PhotonMap::new(photons, self.r()), flights))
        })
    }

    /// A floor point's caustic and direct irradiance, whether it is in shadow, its radiance
    /// L (line 8) and the colour shown (line 9).
    fn shade(&self, map: &PhotonMap, at: [f64; 2]) -> (f64, f64, bool, f64, [f64; 3]) {
        let caustic = map.irradiance(at, self.r());
        let (dir, blocked) = direct(&self.setup(), at);
        let e = match self.show {
            "caustic" => caustic,
            "direct" => dir,
            _ => dir + caustic,
        };
        let radiance = ALBEDO / std::f64::consts::PI * e;
        (caustic, dir, blocked, radiance, display(radiance))
    }

    fn floor<R: Recorder>(&self, map: &PhotonMap, k: i64, skip: Option<(i64, i64)>, rec: &mut R) {
        let n = SIDE * k;
        for py in 0..n {
            for px in 0..n {
                if rec.is_full() {
                    return;
                }
                if Some((px, py)) == skip || !rec.wants(px, py) {
                    continue;
                }
                let (c, d, _, _, rgb) = self.shade(map, floor_at(px, py, k));
                rec.step(10, || {
                    vec![
                        ("pixel", Value::Pixel(px, py)),
                        ("caustic", Value::Num(c)),
                        ("direct", Value::Num(d)),
                    ]
                });
                rec.plot(Fragment {
                    x: px,
                    y: py,
                    rgba: [rgb[0], rgb[1], rgb[2], 1.0],
                });
            }
        }
    }

    fn photon_steps<R: Recorder>(&self, flights: &[Flight], rec: &mut R) {
        let s = self.setup();
        let omega = solid_angle(&s);
        let power = s.intensity * omega / self.photons.max(1) as f64;
        let mut stored = 0_i64;
        for (k, f) in flights.iter().enumerate() {
            if rec.is_full() {
                return;
            }
            let number = Value::Int(k as i64 + 1);
            stored += i64::from(f.landed.is_some());
            let landed = match f.landed {
                Some(at) => Value::Numbers(at.to_vec()),
                None => Value::Text("lost: it never reaches the floor"),
            };
            if k >= DETAIL {
                rec.step(4, || {
                    vec![
                        ("photon", number),
                        ("lands at (x, z)", landed),
                        ("stored so far", Value::Int(stored)),
                    ]
                });
                continue;
            }
            rec.step(1, || {
                vec![
                    ("photon", number.clone()),
                    ("direction", Value::dvec3(f.dir)),
                    ("Ω", Value::Num(omega)),
                    ("Φ", Value::Num(power)),
                ]
            });
            let angle =
                |d: DVec3, n: DVec3| d.normalize().dot(n).abs().min(1.0).acos().to_degrees();
            if let (Some(&p1), Some(&inside)) = (f.path.get(1), f.bends.first()) {
                let n = (p1 - s.centre) / s.radius;
                rec.step(2, || {
                    vec![
                        ("photon", number.clone()),
                        ("p1", Value::dvec3(p1)),
                        ("n", Value::dvec3(n)),
                        ("θ1 (°)", Value::Num(angle(f.dir, n))),
                        ("θ2 (°)", Value::Num(angle(inside, n))),
                        ("inside", Value::dvec3(inside)),
                    ]
                });
                if let (Some(&p2), Some(&out)) = (f.path.get(2), f.bends.get(1)) {
                    let n = (p2 - s.centre) / s.radius;
                    rec.step(3, || {
                        vec![
                            ("photon", number.clone()),
                            ("p2", Value::dvec3(p2)),
                            ("θ1 (°)", Value::Num(angle(inside, n))),
                            ("θ2 (°)", Value::Num(angle(out, n))),
                            ("out", Value::dvec3(out)),
                        ]
                    });
                }
            }
            rec.step(4, || {
                vec![
                    ("photon", number),
                    ("lands at (x, z)", landed),
                    ("stored so far", Value::Int(stored)),
                ]
            });
        }
    }

    fn gather_steps<R: Recorder>(&self, map: &PhotonMap, rec: &mut R) {
        let (px, py) = self.pixel;
        let at = floor_at(px, py, 1);
        let near = map.within(at, self.r());
        let sum: f64 = near.iter().map(|p| p.power).sum();
        let (caustic, dir, blocked, radiance, rgb) = self.shade(map, at);
        rec.step(5, || {
            vec![
                ("pixel", Value::Pixel(px, py)),
                ("centre (x, z)", Value::Numbers(at.to_vec())),
                ("R", Value::Num(self.r())),
                ("photons within R", Value::Int(near.len() as i64)),
            ]
        });
        rec.step(6, || {
            vec![
                ("ΣΦ", Value::Num(sum)),
                (
                    "π R²",
                    Value::Num(std::f64::consts::PI * self.r() * self.r()),
                ),
                ("caustic", Value::Num(caustic)),
            ]
        });
        rec.step(7, || {
            vec![
                ("in the sphere's shadow", Value::Bool(blocked)),
                ("direct", Value::Num(dir)),
            ]
        });
        rec.step(8, || {
            vec![
                ("ρ", Value::Num(ALBEDO)),
                ("shows", Value::Text(self.show)),
                ("L", Value::Num(radiance)),
            ]
        });
        rec.step(9, || {
            vec![
                ("L", Value::Num(radiance)),
                ("min(L, 1)", Value::Num(radiance.clamp(0.0, 1.0))),
                ("colour", Value::rgb(rgb)),
            ]
        });
        rec.plot(Fragment {
            x: px,
            y: py,
            rgba: [rgb[0], rgb[1], rgb[2], 1.0],
        });
    }

    /// How many photons the step has shot.
    fn shot_at(&self, step: &Step) -> usize {
        match step.var("photon") {
            Some(Value::Int(k)) => *k as usize,
            _ if step.line >= 5 => self.photons as usize,
            _ => 0,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "photon-map",
    section: "2.7",
    title: "Photon mapping and caustics",
    resizable: false,
    listed_by: &[],
    versions: &[Version {
        caption: "§2.7 — photons from the light, through glass, onto the floor",
        listing: &LISTING,
    }],
    notes: &[
        "The booklet gives no listing for §2.7; this one shoots caustic photons only: \
         every photon aims at the glass sphere, so none is wasted on the open floor, \
         which the direct light (a shadow ray per point) already handles.",
        "Left, the floor from above (x →, z ↑), each pixel 0.2 wide, with every stored \
         photon as a dot while they are shot (from line 5 on, only those the chosen pixel \
         gathers, so that the caustic shows). Right, the side view (x →, y ↑): drag the \
         light or the sphere. The first three photons are followed line by line; after them \
         one step per photon.",
        "The direct light alone leaves a plain shadow (show = direct); the photons fill \
         it with the focused caustic (show = caustic). A bigger R is smoother but blurs \
         the caustic; fewer photons make it noisy. Index 1.0 bends nothing: the photons \
         then carry the light the shadow removed, so the shadow fills back in, on average: \
         each pixel only within the noise of the few dozen photons it gathers, and the \
         disc's edge shows, blurred over R.",
        "Glass here transmits every photon (no Fresnel reflection). The light shines \
         with intensity I = 40 in every direction; each photon carries I·Ω / N.",
    ],
};
impl Lesson for PhotonMapLesson {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![
            Param::int(
                "photons",
                self.photons,
                "1..20000",
                "how many photons are shot",
            ),
            Param::choice(
                "radius",
                self.radius,
                RADII,
                "R, the radius a floor pixel gathers photons within",
            ),
            Param::choice(
                "index",
                self.ior,
                INDICES,
                "the glass sphere's index of refraction (1.0 bends nothing)",
            ),
            Param::choice(
                "show",
                self.show,
                SHOWS,
                "which light the floor shows: the caustic, the direct light, or both",
            ),
            Param::int("seed", self.seed, "0..1000000", "the random numbers' seed"),
            Param::num(
                "lx",
                self.light[0],
                "-2.4..2.4, not inside the sphere",
                "x of the point light, in the plane z = 0 (not inside the sphere)",
            ),
            Param::num(
                "ly",
                self.light[1],
                "0.1..6, not inside the sphere",
                "y (height) of the point light",
            ),
            Param::num(
                "cx",
                self.centre[0],
                "-2.4..2.4, the light outside it",
                "x of the glass sphere's centre (its radius is 0.8)",
            ),
            Param::num(
                "cy",
                self.centre[1],
                "0.8..5, the light outside it",
                "y (height) of the glass sphere's centre",
            ),
            Param::int(
                "px",
                self.pixel.0,
                "0..23",
                "x of the floor pixel that gathers",
            ),
            Param::int(
                "py",
                self.pixel.1,
                "0..23",
                "y of the floor pixel that gathers",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let mut next = self.clone();
        let within = |v: f64, lo: f64, hi: f64| {
            if (lo..=hi).contains(&v) {
                Ok(v)
            } else {
                Err(format!("{name}: {v} is outside {lo}..{hi}"))
            }
        };
        match name {
            "photons" => next.photons = parse_int(name, text, 1..=20_000)?,
            "radius" => next.radius = parse_choice(name, text, RADII)?,
            "index" => next.ior = parse_choice(name, text, INDICES)?,
            "show" => next.show = parse_choice(name, text, SHOWS)?,
            "seed" => next.seed = parse_int(name, text, 0..=1_000_000)?,
            "lx" => next.light[0] = within(parse_num(name, text)?, -HALF, HALF)?,
            "ly" => next.light[1] = within(parse_num(name, text)?, 0.1, 6.0)?,
            "cx" => next.centre[0] = within(parse_num(name, text)?, -HALF, HALF)?,
            "cy" => next.centre[1] = within(parse_num(name, text)?, SPHERE_R, 5.0)?,
            "px" | "py" => set_xy(name, text, &mut next.pixel, 0..=SIDE - 1, 0..=SIDE - 1)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        if let Some(why) = problem(&next.setup()) {
            return Err(format!("{name}: {why}"));
        }
        *self = next;
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(SCREEN_W, SIDE)
    }
    /// The image; right of it, the side view.
    fn grid_columns(&self) -> i64 {
        SIDE
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let made = self.map();
        let (map, flights) = &*made;
        self.photon_steps(flights, &mut trace);
        self.gather_steps(map, &mut trace);
        self.floor(map, 1, Some(self.pixel), &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        let made = self.map();
        let (map, flights) = &*made;
        let at = floor_at(self.pixel.0, self.pixel.1, 1);
        let (caustic, dir, blocked, _, _) = self.shade(map, at);
        Some(serde_json::json!({
            "photons_shot": flights.len(),
            "photons_stored": map.photons().len(),
            "pixel": [self.pixel.0, self.pixel.1],
            "floor_point": at,
            "photons_within_r": map.within(at, self.r()).len(),
            "caustic_irradiance": caustic,
            "direct_irradiance": dir,
            "in_shadow": blocked,
        }))
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = 8;
        let made = self.map();
        let mut out = part.pixels();
        self.floor(&made.0, k, None, &mut out);
        Some(full_view_of(
            Screen::new(SIDE * k, SIDE * k),
            &out.fragments,
            [0.0; 3],
            k,
        ))
    }
    fn full_view_refines(&self) -> bool {
        true
    }
    fn pick(&self) -> Option<usize> {
        Some(2)
    }
    fn backdrop(&self) -> bool {
        true
    }
    fn outline_overdraw(&self) -> bool {
        false
    }
    fn handles(&self) -> Vec<Handle> {
        let s = self.setup();
        vec![
            Handle::new("light", side(s.light), [1.0, 0.85, 0.3]),
            Handle::new("sphere", side(s.centre), [0.6, 0.85, 0.95]),
            super::pixel_handle(self.pixel),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        let mut next = self.clone();
        let w = side_inverse(to);
        let round = |v: f64| (v * 100.0).round() / 100.0;
        match index {
            0 => next.light = [round(w[0].clamp(-HALF, HALF)), round(w[1].clamp(0.1, 6.0))],
            1 => {
                next.centre = [
                    round(w[0].clamp(-HALF, HALF)),
                    round(w[1].clamp(SPHERE_R, 5.0)),
                ];
            }
            2 => match super::pixel_within(to, SIDE, SIDE) {
                Some(p) => next.pixel = p,
                None => return,
            },
            _ => return,
        }
        // The light must stay clear of the sphere.
        if problem(&next.setup()).is_none() {
            *self = next;
        }
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let s = self.setup();
        let r_px = s.radius / CELL;
        let mut marks = vec![
            Mark::segment(
                [SIDE as f64 + 0.5, -0.5],
                [SIDE as f64 + 0.5, SIDE as f64 - 0.5],
                Role::Ideal,
            ),
            Mark::circle(top([s.centre.x, s.centre.z]), r_px, Role::Boundary),
            // Named, so that it is not taken for the gathering radius R.
            Mark::Label {
                at: {
                    let c = top([s.centre.x, s.centre.z]);
                    [c[0] - 0.7 * r_px, c[1] - 0.85 * r_px]
                },
                text: "sphere, from above".into(),
            },
            Mark::point(
                top([s.light.x, s.light.z]),
                "under the light",
                Role::Boundary,
            ),
            // The side view.
            Mark::segment(
                side(DVec3::new(-HALF, 0.0, 0.0)),
                side(DVec3::new(HALF, 0.0, 0.0)),
                Role::Ideal,
            ),
            Mark::circle(side(s.centre), s.radius * SIDE_SCALE, Role::Ideal),
            Mark::label([SIDE_X0, SIDE as f64 - 1.0], "x →, y ↑".into()),
            Mark::label([SIDE_X0 + 0.3, 0.6], "floor".into()),
        ];
        let made = self.map();
        let (map, flights) = &*made;
        let shot = self.shot_at(step).min(flights.len());
        // Every stored photon while they are shot; from the gathering on (line 5), only those
        // the chosen pixel gathers (below), so that the floor's colours, the caustic, show.
        let stored = if step.line < 5 { shot } else { 0 };
        for f in &flights[..stored] {
            if let Some(at) = f.landed {
                marks.push(Mark::Dot {
                    at: top(at),
                    radius: 0.07,
                    rgb: PHOTON_RGB,
                });
            }
        }
        // The latest paths, the current photon's up to the line reached.
        let from = shot.saturating_sub(PATHS);
        for (k, f) in flights.iter().enumerate().take(shot).skip(from) {
            let current = k + 1 == shot && step.line <= 4;
            let upto = if current && k < DETAIL {
                match step.line {
                    1 => 1,
                    2 => 2,
                    3 => 3,
                    _ => f.path.len(),
                }
            } else {
                f.path.len()
            };
            let mut points: Vec<[f64; 2]> = f.path[..upto.min(f.path.len())]
                .iter()
                .map(|p| side(*p))
                .collect();
            if points.len() == 1 || f.landed.is_none() {
                // Show where it heads: along its first or last direction.
                let last = *f.path.last().unwrap_or(&s.light);
                let d = if points.len() == 1 {
                    f.dir
                } else {
                    *f.bends.last().unwrap_or(&f.dir)
                };
                points.push(side(last + 1.5 * d));
            }
            marks.push(Mark::Polyline {
                points,
                role: if current {
                    Role::Focus
                } else {
                    Role::Extension
                },
            });
            if current {
                if let Some(at) = f.landed {
                    marks.push(Mark::Dot {
                        at: top(at),
                        radius: 0.25,
                        rgb: PHOTON_RGB,
                    });
                }
            }
        }
        // Gathering: the chosen pixel's circle of radius R and the photons in it.
        if (5..=9).contains(&step.line) {
            let at = floor_at(self.pixel.0, self.pixel.1, 1);
            let r_gather = self.r() / CELL;
            marks.push(Mark::circle(
                [self.pixel.0 as f64, self.pixel.1 as f64],
                r_gather,
                Role::Ideal,
            ));
            marks.push(Mark::Label {
                at: [
                    self.pixel.0 as f64 + 0.75 * r_gather,
                    self.pixel.1 as f64 + 0.75 * r_gather,
                ],
                text: "R".into(),
            });
            for p in map.within(at, self.r()) {
                marks.push(Mark::Dot {
                    at: top(p.at),
                    radius: 0.14,
                    rgb: [0.85, 0.2, 0.1],
                });
            }
            if step.line == 7 {
                marks.push(Mark::segment(
                    side(DVec3::new(at[0], 0.0, 0.0)),
                    side(s.light),
                    Role::Boundary,
                ));
            }
        }
        marks.push(Mark::PixelOutline {
            x: self.pixel.0,
            y: self.pixel.1,
        });
        marks
    }
}
