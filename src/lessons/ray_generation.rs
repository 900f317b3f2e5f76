//! Lesson `ray-generation`: §2.2, primary rays for the perspective, fish-eye and cylindrical
//! projections, and the image each makes of one scene.

use glam::DVec3;

use super::params::{parse_choice, parse_num, set_xy, unknown_input};
use super::refine::Part;
use super::{
    chosen_pixel_handle, fixed, full_view_factor, full_view_of, line, pixel_outline, screen_field,
    step_pixel_mark, About, FullView, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::camera::{shade, Camera, Projection};
use crate::algo::rays::Ray;
use crate::algo::Screen;
use crate::trace::{fmt_num, Fragment, Recorder, Step, Trace, Value, Var};

const HEAD: ListingLine = fixed(
    1,
    0,
    "x, y ⇐ the pixel centre in NDC; x ⇐ x·W/H",
    "x = (2X + 1)/W − 1 and y = (2Y + 1)/H − 1, pixel centres as in §1.2 (corrected). The \
     booklet leaves out the aspect ratio; without it a wide image stretches (ERRATA 22).",
);
const TAIL: [ListingLine; 4] = [
    line(4, 0, "ray ⇐ (e, d ÷ ‖d‖);  find its nearest hit"),
    line(5, 0, "plot the hit's colour (the sky if none)").writes(),
    line(0, 0, ""),
    line(6, 0, "every other pixel: the same").writes(),
];

/// Perspective.
pub const PERSPECTIVE: [ListingLine; 7] = super::join(
    [
        HEAD,
        fixed(
            2,
            0,
            "d ⇐ f cos θ + (x r + y u) sin θ",
            "θ is half the field of view up and down: at y = 1, the top edge, the ray is θ from \
             f. Across, x runs to W/H after line 1, so the view's half-width is atan(W/H·tan θ) \
             (37.6° at θ = 30° on a 4:3 screen). Scaled, this is f + tan θ (x r + y u), a \
             pinhole camera (ERRATA 22).",
        ),
        line(3, 0, "— every pixel has a ray"),
    ],
    TAIL,
);

/// Fish-eye.
pub const FISH_EYE: [ListingLine; 7] = super::join(
    [
        HEAD,
        line(2, 0, "d ⇐ x r + y u + √(1 − x² − y²) f"),
        fixed(
            3,
            0,
            "if x² + y² > 1: no ray — undefined",
            "Outside the unit disc the square root has no value; those pixels (dark grey) \
             have no ray rather than a wrapped one (ERRATA 23).",
        ),
    ],
    TAIL,
);

/// Cylindrical.
pub const CYLINDRICAL: [ListingLine; 7] = super::join(
    [
        HEAD,
        fixed(
            2,
            0,
            "d ⇐ y tan θ u + cos(xθ) f + sin(xθ) r",
            "The booklet's y u + cos(x) f + sin(x) r takes x itself as the angle, fixing the \
             view at 2 radians (about 115°) across, and y as the height, fixing it at 45° above \
             and below. Here the angle is xθ and the height y·tan θ, so that θ is half the field \
             of view up and down, as for perspective: the top row looks θ above the horizon. \
             Across, x runs to W/H after line 1, so the view is 2θ·W/H wide (80° at θ = 30° on \
             a 4:3 screen) (ERRATA 24).",
        ),
        line(3, 0, "— every pixel has a ray"),
    ],
    TAIL,
);

const PROJECTIONS: &[&str] = &["perspective", "fisheye", "cylindrical"];
const UNDEFINED: [f64; 3] = [0.25, 0.25, 0.25];

/// The ray-generation lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct RayGeneration {
    /// The projection.
    pub projection: Projection,
    /// Half the field of view, degrees.
    pub theta: f64,
    /// The pixel whose ray is followed first.
    pub pixel: (i64, i64),
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for RayGeneration {
    fn default() -> Self {
        Self {
            projection: Projection::Perspective,
            theta: 30.0,
            pixel: (20, 9),
            screen: Screen::new(32, 24),
        }
    }
}

impl RayGeneration {
    /// The camera: from above and behind the scene, looking at it.
    pub fn camera(&self) -> Camera {
        Camera::looking_at(
            DVec3::new(0.0, 1.4, -5.0),
            DVec3::new(0.0, 0.8, 1.0),
            DVec3::Y,
            self.theta.to_radians(),
        )
    }

    fn name(&self) -> &'static str {
        match self.projection {
            Projection::Perspective => "perspective",
            Projection::FishEye => "fisheye",
            Projection::Cylindrical => "cylindrical",
        }
    }

    /// Renders the image on `screen`, the chosen pixel `(px, py)` first in detail.
    fn render<R: Recorder>(&self, screen: Screen, pixel: (i64, i64), rec: &mut R) {
        let cam = self.camera();
        let (w, h) = (screen.width, screen.height);
        let pixel_at = |px: i64, py: i64, rec: &mut R, detail: bool| {
            let [x, y] = Camera::ndc(px, py, w, h);
            let d = cam.direction(self.projection, x, y);
            let shaded = d.map(|d| {
                shade(Ray {
                    origin: cam.eye,
                    dir: d.normalize(),
                })
            });
            let colour = shaded.as_ref().map_or(UNDEFINED, |s| s.rgb);
            // The pixel's variables, up to d or on to what its ray hit: made only for a
            // recorder that keeps them (most of a large screen's pixels are outside the
            // app's window, and each drag records them all again).
            let vars = |upto_d: bool, hit: bool| -> Vec<Var> {
                let mut v: Vec<Var> = vec![
                    ("pixel", Value::Pixel(px, py)),
                    ("x (times W/H)", Value::Num(x)),
                    ("y", Value::Num(y)),
                ];
                if upto_d {
                    v.push(match d {
                        None => ("d", Value::Text("undefined: x² + y² > 1")),
                        Some(d) => ("d", Value::dvec3(d)),
                    });
                }
                if let (true, Some(s)) = (hit, &shaded) {
                    v.push(("hit", Value::Text(s.object)));
                    v.push(("t", Value::Num(s.t)));
                }
                v
            };
            if detail {
                let with_camera = |v: Vec<Var>| -> Vec<Var> {
                    let mut all = vec![
                        ("e", Value::dvec3(cam.eye)),
                        ("f", Value::dvec3(cam.f)),
                        ("u", Value::dvec3(cam.u)),
                        ("r", Value::dvec3(cam.r)),
                        ("θ (half the view, up and down; °)", Value::Num(self.theta)),
                    ];
                    all.extend(v);
                    all
                };
                rec.step(1, || with_camera(vars(false, false)));
                if d.is_some() {
                    rec.step(2, || with_camera(vars(true, false)));
                    rec.step(3, || with_camera(vars(true, false)));
                    rec.step(4, || with_camera(vars(true, true)));
                } else {
                    rec.step(3, || with_camera(vars(true, false)));
                }
                rec.step(5, || with_camera(vars(true, true)));
            } else {
                rec.step(6, || vars(true, true));
            }
            rec.plot(Fragment {
                x: px,
                y: py,
                rgba: [colour[0], colour[1], colour[2], 1.0],
            });
        };
        if screen.contains(pixel.0, pixel.1) {
            pixel_at(pixel.0, pixel.1, rec, true);
        }
        super::each_pixel_but(w, h, Some(pixel), rec, |rec, px, py| {
            pixel_at(px, py, rec, false)
        });
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "ray-generation",
    section: "2.2",
    title: "Primary rays and projections",
    resizable: true,
    listed_by: &["projection"],
    versions: &[
        Version {
            caption: "§2.2 — perspective rays",
            listing: &PERSPECTIVE,
        },
        Version {
            caption: "§2.2 — fish-eye rays",
            listing: &FISH_EYE,
        },
        Version {
            caption: "§2.2 — cylindrical rays",
            listing: &CYLINDRICAL,
        },
    ],
    notes: &[
        "The image is the grid: each pixel is one ray from the eye, coloured by the \
         nearest thing it hits (three spheres on a checkered ground, lit from above, or \
         the sky). The first steps follow the chosen pixel (drag its handle); the \
         rest fill in the image.",
        "Perspective keeps straight lines straight; fish-eye fits 180° into the unit disc \
         and bends them; cylindrical bends only horizontal lines, like a panorama.",
        "θ is half the field of view up and down, in degrees (fish-eye ignores it: it always \
         sees 180° across the disc). While the chosen pixel's ray is followed, the grid shows \
         the camera frame as the image sees it: f through the centre, r and u, and the ray \
         through the pixel, then what it hits.",
    ],
};
impl Lesson for RayGeneration {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![
            Param::choice(
                "projection",
                self.name(),
                PROJECTIONS,
                "perspective (θ half the field of view), fisheye or cylindrical (angle xθ)",
            ),
            Param::num(
                "theta",
                self.theta,
                "1..85",
                "θ, half the field of view up and down, in degrees",
            ),
            Param::int(
                "px",
                self.pixel.0,
                "0..1023",
                "x of the pixel whose ray is followed first",
            ),
            Param::int(
                "py",
                self.pixel.1,
                "0..1023",
                "y of the pixel whose ray is followed first",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        match name {
            "projection" => {
                self.projection = match parse_choice(name, text, PROJECTIONS)? {
                    "fisheye" => Projection::FishEye,
                    "cylindrical" => Projection::Cylindrical,
                    _ => Projection::Perspective,
                }
            }
            "theta" => {
                let v = parse_num(name, text)?;
                if !(1.0..=85.0).contains(&v) {
                    return Err(format!(
                        "theta: {v} is outside 1..85 (degrees, half the view)"
                    ));
                }
                self.theta = v;
            }
            "px" | "py" => set_xy(name, text, &mut self.pixel, 0..=1023, 0..=1023)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        self.render(self.screen(), self.pixel, &mut trace);
        trace
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let big = Screen::new(self.screen.width * k, self.screen.height * k);
        let mut out = part.pixels();
        self.render(big, (-1, -1), &mut out);
        Some(full_view_of(big, &out.fragments, UNDEFINED, k))
    }
    fn full_view_refines(&self) -> bool {
        true
    }
    chosen_pixel_handle!(screen, clamped_pixel);
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = vec![pixel_outline(self.pixel)];
        marks.extend(step_pixel_mark(step));
        // While the chosen pixel's ray is followed (lines 1–5): the camera frame as the image
        // sees it (f through the centre, r to the right, u up), the ray through the pixel's
        // centre from there, and what it hits.
        if step.line <= 5 {
            let (w, h) = (self.screen.width as f64, self.screen.height as f64);
            let centre = [(w - 1.0) / 2.0, (h - 1.0) / 2.0];
            let arm = (w.min(h) / 4.0).max(1.0);
            marks.push(Mark::point(centre, "f", Role::Current));
            marks.push(Mark::arrow(
                centre,
                [centre[0] + arm, centre[1]],
                "r",
                Role::Increment,
            ));
            marks.push(Mark::arrow(
                centre,
                [centre[0], centre[1] + arm],
                "u",
                Role::Increment,
            ));
            let at = [self.pixel.0 as f64, self.pixel.1 as f64];
            if step.line >= 2 && matches!(step.var("d"), Some(Value::Vector { .. })) {
                marks.push(Mark::arrow(centre, at, "ray", Role::StartOffset));
            }
            if let (Some(Value::Text(hit)), Some(Value::Num(t))) = (step.var("hit"), step.var("t"))
            {
                let text = if t.is_finite() {
                    format!("hits {hit}, t = {}", fmt_num(*t))
                } else {
                    format!("hits {hit}")
                };
                marks.push(Mark::label([at[0] + 0.6, at[1] + 0.6], text.into()));
            }
        }
        marks
    }
}
