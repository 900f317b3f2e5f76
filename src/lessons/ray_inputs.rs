//! What the ray lessons share (§2.3, §2.6.3), drawn to scale in the cross-section z = 0 (one
//! grid cell per world unit).
//!
//! - [`Frame`]: the listing a lesson reads (corrected, or as printed) and its screen, the
//!   inputs that come last in every ray lesson.
//! - [`RayLesson`]: a ray-intersection lesson (§2.3) whole, generic over its [`Target`] (a
//!   plane, a sphere, a box): the ray's inputs, handles and marks, the frame, the presets, the
//!   `{"t": …}` result and the hit are written here once, so a target's file holds only its
//!   listing, its inputs and its arithmetic.
//! - The pieces both are made of: vector inputs ([`Vec3Input`]), dragging, the off-plane note.

use glam::DVec3;

use super::params::{parse_choice, parse_coord, screen_params, set_screen, unknown_input};
use super::{About, Handle, Lesson, Mark, Param, Role};
use crate::algo::rays::{Outcome, Ray};
use crate::algo::{Reading, Screen};
use crate::trace::{Recorder, Step, Trace, Value};

/// The largest coordinate an input may have.
pub const LIMIT: f64 = 1e6;

/// A vector input: the names of its three components and what each means. Each component
/// is a number in ±[`LIMIT`].
#[derive(Clone, Copy, Debug)]
pub struct Vec3Input {
    /// The names of its x, y and z inputs (`ox oy oz`).
    pub names: [&'static str; 3],
    /// What each of them means.
    pub docs: [&'static str; 3],
}

impl Vec3Input {
    /// Its three inputs, holding `v`.
    pub fn params(&self, v: DVec3) -> [Param; 3] {
        std::array::from_fn(|k| Param::num(self.names[k], v[k], "-1e6..1e6", self.docs[k]))
    }

    /// Sets the component of `v` that `name` stands for; `None` when `name` is none of its
    /// names.
    pub fn set(&self, name: &str, text: &str, v: &mut DVec3) -> Option<Result<(), String>> {
        let k = self.names.iter().position(|n| *n == name)?;
        Some(parse_coord(name, text).map(|x| v[k] = x))
    }
}

/// A [`Vec3Input`] of inputs `[$x, $y, $z]`, each component's meaning written from one
/// phrase: `of "the ray's origin ro"` gives "x of the ray's origin ro", "y of …", "z of …"
/// (the x's may add a note); `ending "the box's least"` gives "the box's least x", ….
macro_rules! vec3_input {
    ([$x:literal, $y:literal, $z:literal] of $what:literal $(, $note:literal)?) => {
        $crate::lessons::ray_inputs::Vec3Input {
            names: [$x, $y, $z],
            docs: [
                concat!("x of ", $what $(, " ", $note)?),
                concat!("y of ", $what),
                concat!("z of ", $what),
            ],
        }
    };
    ([$x:literal, $y:literal, $z:literal] ending $what:literal) => {
        $crate::lessons::ray_inputs::Vec3Input {
            names: [$x, $y, $z],
            docs: [concat!($what, " x"), concat!($what, " y"), concat!($what, " z")],
        }
    };
}
pub(crate) use vec3_input;

/// The ray's origin `ro`, as an input.
pub const RAY_ORIGIN: Vec3Input = vec3_input!(["ox", "oy", "oz"] of "the ray's origin ro");

/// The ray's direction `rd`, as an input.
pub const RAY_DIR: Vec3Input =
    vec3_input!(["dx", "dy", "dz"] of "the ray's direction rd", "(need not be unit length)");

/// A dragged position in the cross-section, rounded to hundredths; its z stays.
pub fn dragged(to: [f64; 2], z: f64) -> Option<DVec3> {
    if !(to[0].is_finite() && to[1].is_finite()) {
        return None;
    }
    let r = |v: f64| ((v * 100.0).round() / 100.0).clamp(-LIMIT, LIMIT);
    Some(DVec3::new(r(to[0]), r(to[1]), z))
}

/// The `(x, y)` of a vector variable of `step`.
pub fn xy(step: &Step, name: &str) -> Option<[f64; 2]> {
    match step.var(name)? {
        Value::Vector { values, .. } if values.len() >= 2 => Some([values[0], values[1]]),
        _ => None,
    }
}

/// A number variable of `step`.
pub fn num(step: &Step, name: &str) -> Option<f64> {
    match step.var(name)? {
        Value::Num(v) => Some(*v),
        _ => None,
    }
}

/// What a ray lesson frames its geometry with: the listing it reads and the screen it is drawn
/// on. Its inputs come last: `listing` (for a lesson with a printed listing), `width`,
/// `height`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The corrected listing, or the booklet's as printed.
    pub reading: Reading,
    /// Screen columns (world units across the cross-section).
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl Default for Frame {
    fn default() -> Self {
        Self {
            reading: Reading::Corrected,
            width: 24,
            height: 16,
        }
    }
}

impl Frame {
    /// Which of the lesson's versions the reading shows: the corrected first, the printed
    /// second.
    pub fn version(&self) -> usize {
        match self.reading {
            Reading::Corrected => 0,
            Reading::Printed => 1,
        }
    }

    /// Its inputs: `listing`, meaning `listing` (what the printed listing gets wrong), when
    /// the lesson has a printed listing; then `width` and `height`.
    pub fn params(&self, listing: Option<&'static str>) -> Vec<Param> {
        let choice =
            listing.map(|doc| Param::choice("listing", self.reading.name(), Reading::NAMES, doc));
        choice
            .into_iter()
            .chain(screen_params(self.width, self.height))
            .collect()
    }

    /// Sets `listing` (only when the lesson has a printed listing, `listing`), `width` or
    /// `height`; `None` for any other name.
    pub fn set(&mut self, name: &str, text: &str, listing: bool) -> Option<Result<(), String>> {
        if listing && name == "listing" {
            let read = parse_choice(name, text, Reading::NAMES);
            return Some(read.map(|word| self.reading = Reading::from_name(word)));
        }
        set_screen(name, text, &mut self.width, &mut self.height)
    }

    /// The pixel grid.
    pub fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }
}

/// The [`Lesson`] methods of a ray lesson that follow from its [`Frame`], `self.frame`, and
/// its run of the listing into a recorder, `self.run(rec)`: the version its reading shows, its
/// screen, and its trace.
macro_rules! frame_and_run {
    () => {
        fn version(&self) -> usize {
            self.frame.version()
        }
        fn screen(&self) -> $crate::algo::Screen {
            self.frame.screen()
        }
        fn record(&self, mut trace: $crate::trace::Trace) -> $crate::trace::Trace {
            let _ = self.run(&mut trace);
            trace
        }
    };
}
pub(crate) use frame_and_run;

/// The ray's two handles: its origin and the tip of `rd` (one unit of t along).
fn ray_handles(ray: &Ray) -> [Handle; 2] {
    [
        Handle::new("ro", [ray.origin.x, ray.origin.y], [0.9, 0.15, 0.1]),
        Handle::new(
            "ro + rd",
            [ray.origin.x + ray.dir.x, ray.origin.y + ray.dir.y],
            [0.902, 0.624, 0.0],
        ),
    ]
}

/// Moves the ray's handle `index` (0 origin, 1 the tip of `rd`, which keeps `rd ≠ 0`).
pub(crate) fn drag_ray(ray: &mut Ray, index: usize, to: [f64; 2]) {
    match index {
        0 => {
            if let Some(p) = dragged(to, ray.origin.z) {
                ray.origin = p;
            }
        }
        1 => {
            if let Some(tip) = dragged(to, ray.origin.z + ray.dir.z) {
                // In hundredths, as the tip and the origin are: their plain difference can
                // be 3.4699999999999998, and the link and the inputs would say so.
                let r = |v: f64| (v * 100.0).round() / 100.0;
                let o = ray.origin;
                let d = DVec3::new(r(tip.x - o.x), r(tip.y - o.y), ray.dir.z);
                if d.length_squared() > 1e-6 {
                    ray.dir = d;
                }
            }
        }
        _ => {}
    }
}

/// The ray's marks: the half-line from `ro` (dashed beyond `reach`), `rd` as an arrow.
fn ray_marks(ray: &Ray, reach: f64) -> Vec<Mark> {
    let o = [ray.origin.x, ray.origin.y];
    let d = [ray.dir.x, ray.dir.y];
    let len = d[0].hypot(d[1]);
    let mut marks = Vec::new();
    if len > 0.0 && len.is_finite() {
        let far = reach / len;
        marks.push(Mark::segment(
            o,
            [o[0] + far * d[0], o[1] + far * d[1]],
            Role::Extension,
        ));
    }
    marks.push(Mark::arrow(
        o,
        [o[0] + d[0], o[1] + d[1]],
        "rd",
        Role::Increment,
    ));
    marks
}

/// A caption for the canvas when some input leaves the plane z = 0 (`off`): the drawing is
/// then the inputs' projection onto it, and lengths with a z part are foreshortened, while
/// the variables stay exact.
fn off_plane_note(off: bool, height: i64) -> Option<Mark> {
    off.then(|| Mark::Label {
        at: [0.0, height as f64 - 1.0],
        text: "z ≠ 0: drawn projected onto z = 0 (lengths with a z part look shorter); \
               the variables are exact"
            .into(),
    })
}

/// The `result` object of the command line: `{"t": t}` or `{"t": null}` for a miss.
fn t_result(outcome: Result<f64, &'static str>) -> serde_json::Value {
    match outcome {
        Ok(t) => serde_json::json!({ "t": t }),
        Err(why) => serde_json::json!({ "t": null, "miss": why }),
    }
}

/// What the ray is aimed at in a ray-intersection lesson: its inputs, the listing's test, its
/// handles and marks. [`RayLesson`] makes the lesson of it.
pub trait Target: Clone + std::fmt::Debug + Default + PartialEq + 'static {
    /// The lesson's fixed facts.
    const ABOUT: &'static About;
    /// What the `listing` input says of the two listings (what the printed one gets wrong);
    /// `None` for a lesson with one listing, and so no such input.
    const LISTING_INPUT: Option<&'static str>;
    /// The presets the lesson offers as buttons.
    const PRESETS: &'static [&'static str];
    /// What the quiz calls the target ("Click where the ray first meets the plane").
    const NOUN: &'static str;
    /// The ray on the lesson's defaults.
    const RAY: Ray;

    /// The target's inputs, after the ray's.
    fn params(&self) -> Vec<Param>;
    /// Sets input `name` of the target; `None` when it is none of the target's.
    fn set(&mut self, name: &str, text: &str) -> Option<Result<(), String>>;
    /// The listing run on `ray` and the target, as `reading` has it.
    fn intersect<R: Recorder>(&self, ray: Ray, reading: Reading, rec: &mut R) -> Outcome;
    /// The target's handles, after the ray's two.
    fn handles(&self) -> Vec<Handle>;
    /// Moves the target's handle `index` (0 its first) to `to`; other indices are ignored.
    fn drag(&mut self, index: usize, to: [f64; 2]);
    /// The ray and the target preset `name` sets (the listing read and the screen stay), or
    /// `None` for a name that is none of [`Self::PRESETS`].
    fn preset(name: &str) -> Option<(Ray, Self)>;
    /// The marks drawn before the ray's, under it (the target itself).
    fn marks_under(&self, ray: &Ray, step: &Step, reach: f64) -> Vec<Mark>;
    /// The marks drawn after the ray's, over it (what `step` has worked out); the hit, once
    /// there is one, comes last.
    fn marks_over(&self, ray: &Ray, step: &Step, reach: f64) -> Vec<Mark>;
    /// Whether an input of the target leaves the plane z = 0 that the canvas draws.
    fn off_plane(&self) -> bool;
}

/// A ray-intersection lesson (§2.3): a ray, what it is aimed at, and the frame. Its inputs are
/// the ray's six, the target's, then the frame's.
#[derive(Clone, Debug, PartialEq)]
pub struct RayLesson<T> {
    /// The ray.
    pub ray: Ray,
    /// What it is aimed at.
    pub target: T,
    /// The listing read, and the screen.
    pub frame: Frame,
}

impl<T: Target> Default for RayLesson<T> {
    fn default() -> Self {
        Self {
            ray: T::RAY,
            target: T::default(),
            frame: Frame::default(),
        }
    }
}

impl<T: Target> RayLesson<T> {
    /// The listing run on the current inputs into `rec`.
    fn run<R: Recorder>(&self, rec: &mut R) -> Outcome {
        self.target.intersect(self.ray, self.frame.reading, rec)
    }
}

impl<T: Target> Lesson for RayLesson<T> {
    fn about(&self) -> &'static About {
        T::ABOUT
    }
    frame_and_run!();
    fn params(&self) -> Vec<Param> {
        let mut p = [
            RAY_ORIGIN.params(self.ray.origin),
            RAY_DIR.params(self.ray.dir),
        ]
        .concat();
        p.extend(self.target.params());
        p.extend(self.frame.params(T::LISTING_INPUT));
        p
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        let done = RAY_ORIGIN
            .set(name, text, &mut self.ray.origin)
            .or_else(|| RAY_DIR.set(name, text, &mut self.ray.dir))
            .or_else(|| self.target.set(name, text))
            .or_else(|| self.frame.set(name, text, T::LISTING_INPUT.is_some()));
        done.unwrap_or_else(|| Err(unknown_input(name, &self.params())))
    }
    fn result(&self) -> Option<serde_json::Value> {
        Some(t_result(self.run(&mut ())))
    }
    fn handles(&self) -> Vec<Handle> {
        let mut h = ray_handles(&self.ray).to_vec();
        h.extend(self.target.handles());
        h
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        match index {
            0 | 1 => drag_ray(&mut self.ray, index, to),
            _ => self.target.drag(index - 2, to),
        }
    }
    fn actions(&self) -> &'static [&'static str] {
        T::PRESETS
    }
    fn act(&mut self, name: &str) -> bool {
        let Some((ray, target)) = T::preset(name) else {
            return false;
        };
        (self.ray, self.target) = (ray, target);
        true
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::hit_question(trace, k, T::NOUN)
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let reach = (self.frame.width + self.frame.height) as f64 * 2.0;
        let mut marks = self.target.marks_under(&self.ray, step, reach);
        marks.extend(ray_marks(&self.ray, reach));
        marks.extend(self.target.marks_over(&self.ray, step, reach));
        if let Some(h) = xy(step, "hit") {
            marks.push(Mark::point(h, "hit", Role::Current));
        }
        let off = self.ray.origin.z != 0.0 || self.ray.dir.z != 0.0 || self.target.off_plane();
        marks.extend(off_plane_note(off, self.frame.height));
        marks
    }
}
