//! Lesson `global-illumination`: §2.6.4, the light a diffuse point gets from the rest of the
//! room, estimated ray by ray with secondary rays drawn in proportion to Lambert's cosine.
//!
//! The canvas has three parts: the room's image (one estimate per pixel, N rays each), the
//! hemisphere over the chosen pixel's point seen along its normal (each secondary ray a dot
//! where it leaves the disc, coloured by the light it brought back), and the running estimate
//! against the number of rays, with its standard error and a reference from many more rays.

use super::params::{parse_choice, parse_int, set_xy, unknown_input};
use super::refine::Part;
use super::{
    chosen_pixel_handle, full_view_of, line, About, FullView, Lesson, ListingLine, Mark, Param,
    Role, Version,
};
use crate::algo::global::{
    direct, display, estimate, luminance, samples, surface, Distribution, Sample, Settings, Surface,
};
use crate::algo::raytrace::{room_camera, room_scene, Scene};
use crate::algo::Screen;
use crate::trace::{Fragment, Recorder, Step, Trace, Value};

/// The listing with cosine-weighted directions.
pub const COSINE: [ListingLine; 9] = [
    line(
        1,
        0,
        "primary ray ⇐ (eye, through the pixel): hit p, normal n, albedo ρ",
    ),
    line(
        2,
        0,
        "direct ⇐ ρ/π · I cos θl / d², or 0 if the shadow ray is blocked",
    ),
    line(3, 0, "for i = 1, …, N:"),
    line(
        4,
        1,
        "(x, y) ⇐ a random point of the unit disc: r = √u1, φ = 2π·u2",
    ),
    line(
        5,
        1,
        "di ⇐ x·t + y·b + √(1 − x² − y²)·n   (density cos θ / π)",
    ),
    line(
        6,
        1,
        "Li ⇐ light back along (p + εn, di): direct at its hit q (+ q's own bounce)",
    ),
    line(
        7,
        1,
        "indirect ⇐ ρ · mean(L1 … Li); standard error ⇐ s / √i",
    ),
    line(8, 0, "colour ⇐ direct + indirect").writes(),
    line(9, 0, "every other pixel: the same, with N rays of its own").writes(),
];

/// The listing with uniformly drawn directions.
pub const UNIFORM: [ListingLine; 9] = [
    COSINE[0],
    COSINE[1],
    COSINE[2],
    line(
        4,
        1,
        "cos θ ⇐ u1, φ ⇐ 2π·u2: a uniform direction, r = √(1 − cos² θ)",
    ),
    line(
        5,
        1,
        "di ⇐ r cos φ·t + r sin φ·b + cos θ·n   (density 1 / 2π)",
    ),
    COSINE[5],
    line(
        7,
        1,
        "indirect ⇐ mean(2 cos θi · ρ · Li); standard error ⇐ s / √i",
    ),
    COSINE[7],
    COSINE[8],
];

const W: i64 = 24;
const H: i64 = 18;
const SCREEN_W: i64 = 50;
/// The hemisphere disc: centre and radius, device units.
const DISC: [f64; 2] = [30.5, 9.0];
const DISC_R: f64 = 5.0;
/// The plot's box, device units.
const PLOT_X: [f64; 2] = [38.0, 49.0];
const PLOT_Y: [f64; 2] = [3.0, 15.0];
const BOUNCES: &[&str] = &["0", "1", "2"];
const DISTRIBUTIONS: &[&str] = &["cosine", "uniform"];
/// Rays behind the reference line on the plot.
const REFERENCE_RAYS: usize = 4096;
/// The full view is this much finer than the grid.
const FULL_VIEW_FACTOR: i64 = 4;

/// The chosen pixel's point, its secondary rays and the reference estimate of its indirect
/// light (none when the pixel sees nothing).
type ChosenRays = Option<(Surface, Vec<Sample>, Option<f64>)>;

/// The global-illumination lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalIllumination {
    /// The pixel whose estimate is stepped through.
    pub pixel: (i64, i64),
    /// Secondary rays per pixel, N.
    pub samples: i64,
    /// Bounces of indirect light: 0 is direct light only.
    pub bounces: u32,
    /// How directions are drawn.
    pub dist: Distribution,
    /// The random numbers' seed.
    pub seed: i64,
}

impl Default for GlobalIllumination {
    fn default() -> Self {
        Self {
            // On the floor in the sphere's shadow: all its light is indirect.
            pixel: (7, 2),
            samples: 64,
            bounces: 1,
            dist: Distribution::Cosine,
            seed: 1,
        }
    }
}

/// One number per pixel for the random numbers, distinct for every pixel of a `w`-wide image.
fn key(px: i64, py: i64, w: i64) -> i64 {
    py * w + px
}

/// The running estimate after each sample: the luminance of `ρ · mean`, and its standard
/// error (`None` until there are two samples).
fn running(all: &[Sample]) -> Vec<(f64, Option<f64>)> {
    let (mut sum, mut sum2) = (0.0, 0.0);
    all.iter()
        .enumerate()
        .map(|(k, s)| {
            let y = luminance(s.value);
            sum += y;
            sum2 += y * y;
            let n = (k + 1) as f64;
            let mean = sum / n;
            let err = (k > 0).then(|| {
                let var = ((sum2 - n * mean * mean) / (n - 1.0)).max(0.0);
                (var / n).sqrt()
            });
            (mean, err)
        })
        .collect()
}

/// Clips segment `a`–`b` to the image's pixels, `[−½, W − ½] × [−½, H − ½]`.
fn clip_to_image(a: [f64; 2], b: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    crate::algo::clip_segment(a, b, [-0.5, -0.5], [W as f64 - 0.5, H as f64 - 0.5])
}

impl GlobalIllumination {
    fn settings(&self) -> Settings {
        Settings {
            bounces: self.bounces,
            dist: self.dist,
            seed: self.seed,
        }
    }

    fn count(&self) -> usize {
        if self.bounces == 0 {
            0
        } else {
            self.samples as usize
        }
    }

    /// The surface seen through image pixel `(px, py)` of a `w × h` image.
    fn seen(scene: &Scene, px: i64, py: i64, w: i64, h: i64) -> Option<Surface> {
        surface(scene, room_camera().ray_through(px as f64, py as f64, w, h))
    }

    /// The chosen pixel's point and its secondary rays.
    fn chosen(&self, scene: &Scene) -> Option<(Surface, Vec<Sample>)> {
        let (px, py) = self.pixel;
        let s = Self::seen(scene, px, py, W, H)?;
        let all = samples(scene, &s, self.count(), self.settings(), key(px, py, W));
        Some((s, all))
    }

    /// The colour of pixel `(px, py)` of a `w × h` image: N rays' estimate at what it sees.
    fn colour(&self, scene: &Scene, px: i64, py: i64, w: i64, h: i64) -> [f64; 3] {
        Self::seen(scene, px, py, w, h).map_or(scene.sky, |s| {
            estimate(scene, &s, self.count(), self.settings(), key(px, py, w))
        })
    }

    /// Every pixel's colour on the grid (`W × H`, row by row from the bottom), kept for the
    /// inputs it was made for: it does not depend on the chosen pixel, so moving that pixel
    /// (the lesson's handle) costs only its own rays, not the whole image's again.
    fn grid_colours(&self, scene: &Scene) -> std::rc::Rc<Vec<[f64; 3]>> {
        type Made = Option<((usize, Settings), std::rc::Rc<Vec<[f64; 3]>>)>;
        thread_local! {
            static GRID: std::cell::RefCell<Made> = const { std::cell::RefCell::new(None) };
        }
        super::remembered(&GRID, (self.count(), self.settings()), || {
            std::rc::Rc::new(
                (0..H)
                    .flat_map(|py| (0..W).map(move |px| (px, py)))
                    .map(|(px, py)| self.colour(scene, px, py, W, H))
                    .collect(),
            )
        })
    }

    /// The chosen pixel's point, its secondary rays and the reference estimate, kept for the
    /// inputs they were made for: the marks need them at every step (the reference alone is
    /// [`REFERENCE_RAYS`] rays), and they do not change from one step to the next.
    fn chosen_for_marks(&self, scene: &Scene) -> std::rc::Rc<ChosenRays> {
        type Made = Option<(((i64, i64), usize, Settings), std::rc::Rc<ChosenRays>)>;
        thread_local! {
            static CHOSEN: std::cell::RefCell<Made> = const { std::cell::RefCell::new(None) };
        }
        let inputs = (self.pixel, self.count(), self.settings());
        super::remembered(&CHOSEN, inputs, || {
            std::rc::Rc::new(self.chosen(scene).map(|(s, all)| {
                let reference = self.reference(scene, &s);
                (s, all, reference)
            }))
        })
    }

    /// Every pixel of a `w × h` image, untraced.
    fn image(&self, w: i64, h: i64, skip: Option<(i64, i64)>, rec: &mut impl Recorder) {
        let scene = room_scene();
        let grid = ((w, h) == (W, H)).then(|| self.grid_colours(&scene));
        super::each_pixel_but(w, h, skip, rec, |rec, px, py| {
            let c = match &grid {
                Some(colours) => colours[(py * W + px) as usize],
                None => self.colour(&scene, px, py, w, h),
            };
            let shown = display(c);
            rec.step(9, || {
                vec![("pixel", Value::Pixel(px, py)), ("colour", Value::rgb(c))]
            });
            rec.plot(Fragment {
                x: px,
                y: py,
                rgba: [shown[0], shown[1], shown[2], 1.0],
            });
        });
    }

    /// The indirect light's luminance at `s` by [`REFERENCE_RAYS`] other rays.
    fn reference(&self, scene: &Scene, s: &Surface) -> Option<f64> {
        (self.count() > 0).then(|| {
            let set = Settings {
                seed: self.seed.wrapping_add(7919),
                ..self.settings()
            };
            let (px, py) = self.pixel;
            let many = samples(scene, s, REFERENCE_RAYS, set, key(px, py, W));
            many.iter().map(|x| luminance(x.value)).sum::<f64>() / REFERENCE_RAYS as f64
        })
    }

    fn chosen_steps(&self, rec: &mut impl Recorder) {
        let scene = room_scene();
        let (px, py) = self.pixel;
        // Every step of the chosen pixel names it: they are the pixel's rays.
        let here = ("pixel", Value::Pixel(px, py));
        let ray = room_camera().ray_through(px as f64, py as f64, W, H);
        let mut v = vec![
            here.clone(),
            ("ro", Value::dvec3(ray.origin)),
            ("rd", Value::dvec3(ray.dir)),
        ];
        // The rays and the reference the marks show: made once for these inputs.
        let made = self.chosen_for_marks(&scene);
        let Some((s, all, reference)) = made.as_ref() else {
            v.push(("hit", Value::Text("nothing: out of the room")));
            rec.step(1, || v);
            rec.step(8, || vec![here.clone(), ("colour", Value::rgb(scene.sky))]);
            rec.plot(Fragment {
                x: px,
                y: py,
                rgba: [scene.sky[0], scene.sky[1], scene.sky[2], 1.0],
            });
            return;
        };
        v.push(("hit", Value::Text(s.object)));
        v.push(("p", Value::dvec3(s.hit.point)));
        v.push(("n", Value::dvec3(s.n)));
        v.push(("ρ", Value::rgb(s.albedo)));
        rec.step(1, || v);
        let (dir, blocked) = direct(&scene, s);
        let to_light = scene.light - s.hit.point;
        rec.step(2, || {
            vec![
                here.clone(),
                ("l", Value::dvec3(to_light.normalize())),
                ("d", Value::Num(to_light.length())),
                ("cos θl", Value::Num(s.n.dot(to_light.normalize()))),
                ("shadow ray blocked", Value::Bool(blocked)),
                ("direct", Value::rgb(dir)),
            ]
        });
        let run = running(all);
        let mut sum = [0.0; 3];
        for (k, (smp, (mean, err))) in all.iter().zip(&run).enumerate() {
            if rec.is_full() {
                break;
            }
            let i = Value::Int(k as i64 + 1);
            rec.step(4, || {
                vec![
                    here.clone(),
                    ("i", i.clone()),
                    ("u1, u2", Value::Numbers(smp.u.to_vec())),
                    ("(x, y)", Value::Numbers(smp.disc.to_vec())),
                ]
            });
            let cos = smp.ray.dir.dot(s.n);
            rec.step(5, || {
                vec![
                    here.clone(),
                    ("i", i.clone()),
                    ("di", Value::dvec3(smp.ray.dir)),
                    ("cos θi", Value::Num(cos)),
                    (
                        "weight",
                        Value::Num(match self.dist {
                            Distribution::Cosine => 1.0,
                            Distribution::Uniform => 2.0 * cos,
                        }),
                    ),
                ]
            });
            rec.step(6, || {
                let mut v = vec![here.clone(), ("i", i.clone())];
                match smp.hit {
                    Some(h) => {
                        v.push(("hit", Value::Text(h.object)));
                        v.push(("q", Value::dvec3(h.hit.point)));
                    }
                    None => v.push(("hit", Value::Text("nothing: out of the room"))),
                }
                v.push(("Li", Value::rgb(smp.light)));
                v
            });
            for (total, v) in sum.iter_mut().zip(smp.value) {
                *total += v;
            }
            let n = (k + 1) as f64;
            rec.step(7, || {
                vec![
                    here.clone(),
                    ("i", i.clone()),
                    ("indirect", Value::rgb(sum.map(|x| x / n))),
                    ("its luminance", Value::Num(*mean)),
                    (
                        "standard error",
                        err.map_or(Value::Text("needs two rays"), Value::Num),
                    ),
                    ("reference", reference.map_or(Value::Text("—"), Value::Num)),
                ]
            });
        }
        let colour = estimate(&scene, s, self.count(), self.settings(), key(px, py, W));
        let shown = display(colour);
        rec.step(8, || {
            vec![
                here.clone(),
                ("direct", Value::rgb(dir)),
                ("colour", Value::rgb(colour)),
                ("shown (γ 2.2)", Value::rgb(shown)),
            ]
        });
        rec.plot(Fragment {
            x: px,
            y: py,
            rgba: [shown[0], shown[1], shown[2], 1.0],
        });
    }

    fn plot_marks(
        &self,
        run: &[(f64, Option<f64>)],
        upto: usize,
        reference: Option<f64>,
    ) -> Vec<Mark> {
        let n = run.len();
        let mut marks = vec![
            Mark::Polyline {
                points: vec![
                    [PLOT_X[0], PLOT_Y[1]],
                    [PLOT_X[0], PLOT_Y[0]],
                    [PLOT_X[1], PLOT_Y[0]],
                ],
                role: Role::Ideal,
            },
            Mark::label(
                [PLOT_X[0], PLOT_Y[1] + 1.7],
                "indirect vs rays (rays on a log scale)".into(),
            ),
            Mark::label([PLOT_X[0] - 1.0, PLOT_Y[0] + 0.3], "0".into()),
            Mark::label([PLOT_X[0] - 0.2, PLOT_Y[0] - 0.8], "1".into()),
            Mark::label([PLOT_X[1] - 1.2, PLOT_Y[0] - 0.8], format!("{n}").into()),
        ];
        if n == 0 {
            marks.push(Mark::label(
                [PLOT_X[0] + 0.5, (PLOT_Y[0] + PLOT_Y[1]) / 2.0],
                "bounces = 0: no secondary rays".into(),
            ));
            return marks;
        }
        let top = run
            .iter()
            .map(|(m, e)| m + e.unwrap_or(0.0))
            .chain(reference)
            .fold(1e-9_f64, f64::max)
            * 1.15;
        let x = |i: usize| {
            if n <= 1 {
                PLOT_X[0]
            } else {
                PLOT_X[0] + (PLOT_X[1] - PLOT_X[0]) * ((i + 1) as f64).log2() / (n as f64).log2()
            }
        };
        let y = |v: f64| PLOT_Y[0] + (PLOT_Y[1] - PLOT_Y[0]) * (v / top).clamp(0.0, 1.0);
        marks.push(Mark::label(
            [PLOT_X[0] - 1.6, PLOT_Y[1]],
            format!("{top:.2}").into(),
        ));
        if let Some(r) = reference {
            marks.push(Mark::segment(
                [PLOT_X[0], y(r)],
                [PLOT_X[1], y(r)],
                Role::Extension,
            ));
            marks.push(Mark::label(
                [PLOT_X[1] - 4.2, y(r) + 0.5],
                format!("{REFERENCE_RAYS} rays").into(),
            ));
        }
        let shown = &run[..upto.min(n)];
        marks.push(Mark::Polyline {
            points: shown
                .iter()
                .enumerate()
                .map(|(i, (m, _))| [x(i), y(*m)])
                .collect(),
            role: Role::Ideal,
        });
        for sign in [1.0, -1.0] {
            marks.push(Mark::Polyline {
                points: shown
                    .iter()
                    .enumerate()
                    .filter_map(|(i, (m, e))| e.map(|e| [x(i), y(m + sign * e)]))
                    .collect(),
                role: Role::Boundary,
            });
        }
        if let Some((m, _)) = shown.last() {
            marks.push(Mark::point([x(shown.len() - 1), y(*m)], "", Role::Current));
        }
        marks
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "global-illumination",
    section: "2.6.4",
    title: "Global illumination: diffuse bounces",
    resizable: false,
    listed_by: &["distribution"],
    versions: &[
        Version {
            caption: "§2.6.4 — the light from other surfaces, by secondary rays",
            listing: &COSINE,
        },
        Version {
            caption: "§2.6.4 — the light from other surfaces, by secondary rays",
            listing: &UNIFORM,
        },
    ],
    notes: &[
        "The booklet gives no listing for §2.6.4; this one is the Monte Carlo estimate it \
         describes. A Lambertian point sends ρ/π ∫ L cos θ dω toward the eye. Drawing \
         directions with density cos θ / π, the diffuse model's own shape, makes each \
         ray weigh exactly ρ.",
        "Left, the room (an open-fronted box: red left wall, green right wall, a block, \
         a sphere and a point light under a black lamp shade), every pixel estimated with \
         N rays. With bounces = 0 (direct light only) the ceiling and the shadows are \
         black; one bounce lights them and the walls tint the floor.",
        "Middle, the hemisphere over the chosen point seen along n: each ray is a dot \
         where its direction crosses the disc, coloured by the light it brought back. \
         Cosine-weighted rays fill the disc evenly; uniform ones crowd its rim.",
        "Right, the estimate as rays are added (log scale), ± one standard error, and a \
         reference from 4096 other rays. The error falls as 1/√N: four times the rays \
         for half the noise. Compare samples = 4, 16 and 64 in the image.",
        "Colours are linear in the variables and gamma-encoded (1/2.2) on the canvas. \
         Click a pixel, or drag its handle, to step through its estimate.",
    ],
};
impl Lesson for GlobalIllumination {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![
            Param::int(
                "samples",
                self.samples,
                "1..256",
                "N, the secondary rays per pixel",
            ),
            Param::choice(
                "bounces",
                BOUNCES[self.bounces.min(2) as usize],
                BOUNCES,
                "how many diffuse bounces are followed (0: direct light only)",
            ),
            Param::choice(
                "distribution",
                match self.dist {
                    Distribution::Cosine => "cosine",
                    Distribution::Uniform => "uniform",
                },
                DISTRIBUTIONS,
                "how the secondary rays' directions are drawn over the hemisphere",
            ),
            Param::int("seed", self.seed, "0..1000000", "the random numbers' seed"),
            Param::int(
                "px",
                self.pixel.0,
                "0..23",
                "x of the pixel whose rays are followed",
            ),
            Param::int(
                "py",
                self.pixel.1,
                "0..17",
                "y of the pixel whose rays are followed",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        match name {
            "samples" => self.samples = parse_int(name, text, 1..=256)?,
            "bounces" => {
                self.bounces = match parse_choice(name, text, BOUNCES)? {
                    "0" => 0,
                    "1" => 1,
                    _ => 2,
                }
            }
            "distribution" => {
                self.dist = if parse_choice(name, text, DISTRIBUTIONS)? == "uniform" {
                    Distribution::Uniform
                } else {
                    Distribution::Cosine
                }
            }
            "seed" => self.seed = parse_int(name, text, 0..=1_000_000)?,
            "px" | "py" => set_xy(name, text, &mut self.pixel, 0..=W - 1, 0..=H - 1)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(SCREEN_W, H)
    }
    /// The image; right of it, the hemisphere and the estimate's plot.
    fn grid_columns(&self) -> i64 {
        W
    }
    fn record(&self, mut trace: Trace) -> Trace {
        self.chosen_steps(&mut trace);
        self.image(W, H, Some(self.pixel), &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        let scene = room_scene();
        let (s, all) = self.chosen(&scene)?;
        let (dir, blocked) = direct(&scene, &s);
        let colour = estimate(
            &scene,
            &s,
            self.count(),
            self.settings(),
            key(self.pixel.0, self.pixel.1, W),
        );
        let last = running(&all).last().copied();
        Some(serde_json::json!({
            "pixel": [self.pixel.0, self.pixel.1],
            "object": s.object,
            "point": s.hit.point.to_array(),
            "normal": s.n.to_array(),
            "direct": dir,
            "in_shadow": blocked,
            "colour": colour,
            "rays": all.len(),
            "indirect_luminance": last.map(|l| l.0),
            "standard_error": last.and_then(|l| l.1),
        }))
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = FULL_VIEW_FACTOR;
        let (w, h) = (W * k, H * k);
        let mut out = part.pixels();
        self.image(w, h, None, &mut out);
        Some(full_view_of(Screen::new(w, h), &out.fragments, [0.0; 3], k))
    }
    fn full_view_refines(&self) -> bool {
        true
    }
    chosen_pixel_handle!(W, H, pixel_within);
    fn backdrop(&self) -> bool {
        true
    }
    fn outline_overdraw(&self) -> bool {
        false
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = super::beside_panel_marks(self.pixel, W, H);
        marks.extend([
            Mark::circle(DISC, DISC_R, Role::Ideal),
            Mark::label(
                [DISC[0] - DISC_R, H as f64 - 1.3],
                "hemisphere over p, along n".into(),
            ),
            Mark::label([DISC[0] + DISC_R + 0.2, DISC[1]], "t".into()),
            Mark::label([DISC[0] - 0.2, DISC[1] + DISC_R + 0.6], "b".into()),
        ]);
        let scene = room_scene();
        let chosen = self.chosen_for_marks(&scene);
        let Some((_, all, reference)) = chosen.as_ref() else {
            return marks;
        };
        // Which sample the step is at: all of them once past the loop.
        let current = match step.var("i") {
            Some(Value::Int(i)) => Some(*i as usize),
            _ => None,
        };
        let upto = match (current, step.line) {
            (Some(i), _) => i,
            (None, 1 | 2) => 0,
            (None, _) => all.len(),
        };
        let cam = room_camera();
        for (k, smp) in all.iter().enumerate().take(upto) {
            let rgb = display(smp.light);
            let focus = current == Some(k + 1);
            let at = [
                DISC[0] + DISC_R * smp.disc[0],
                DISC[1] + DISC_R * smp.disc[1],
            ];
            if focus {
                marks.push(Mark::segment(DISC, at, Role::Focus));
            }
            marks.push(Mark::Dot {
                at,
                radius: if focus { 0.45 } else { 0.22 },
                rgb,
            });
            // Where the ray landed, seen in the image.
            let end = smp.hit.map_or(smp.ray.at(3.0), |h| h.hit.point);
            let Some(q) = cam.project(end, W, H) else {
                continue;
            };
            if focus {
                let p = [self.pixel.0 as f64, self.pixel.1 as f64];
                if let Some((a, b)) = clip_to_image(p, q) {
                    marks.push(Mark::segment(a, b, Role::Focus));
                }
            }
            if smp.hit.is_some() && clip_to_image(q, q).is_some() {
                marks.push(Mark::Dot {
                    at: q,
                    radius: if focus { 0.3 } else { 0.12 },
                    rgb,
                });
            }
        }
        if step.line == 2 {
            if let Some(l) = cam.project(scene.light, W, H) {
                let p = [self.pixel.0 as f64, self.pixel.1 as f64];
                if let Some((a, b)) = clip_to_image(p, l) {
                    marks.push(Mark::segment(a, b, Role::Extension));
                }
                marks.push(Mark::point(l, "light", Role::Boundary));
            }
        }
        marks.extend(self.plot_marks(&running(all), upto, *reference));
        marks
    }
}
