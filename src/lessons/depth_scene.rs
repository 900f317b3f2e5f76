//! The inputs the depth-tested lessons share (§1.7: `zbuffer`, `fog`, `transparency`):
//! triangles with corners `x, y, z` on a screen. Each triangle is one input of nine numbers,
//! three handles (its corners' `x, y`; depth is typed, not dragged) and an outline on the
//! canvas. A lesson on a scene holds it as its field `scene`, says how it draws
//! ([`DepthLesson`]) and takes the rest of its [`Lesson`](super::Lesson) methods from
//! [`depth_scene_methods`]; what is left to it is its listing, its own inputs and its marks.

use std::borrow::Cow;

use super::params::{parse_numbers, screen_params, set_screen};
use super::{
    full_view_factor, full_view_of, step_pixel_mark, upscale_corners, FullView, Handle, Mark,
    Param, Role,
};
use crate::algo::zbuffer::DepthTriangle;
use crate::algo::Screen;
use crate::trace::{Fragment, Recorder, Step, Value};

/// What a triangle's input holds, as `pixelstep params` shows it.
const CORNERS: &str = "9 numbers; x, y in -1e6..1e6, z in 0..1";

/// How far a corner may be typed or dragged from the screen, in device units.
const REACH: f64 = 1e6;

/// One triangle of a scene: what the trace, its input and its handles call it, and its colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleInput {
    /// Its name in the trace (`A`).
    pub name: &'static str,
    /// The input holding its corners (`a`).
    pub input: &'static str,
    /// What that input is, for `pixelstep params`.
    pub doc: &'static str,
    /// Its corners' handles (`A0`, `A1`, `A2`).
    pub handles: [&'static str; 3],
    /// Its colour, and its handles'.
    pub rgb: [f64; 3],
}

/// Triangle A, B or C (`k` = 0, 1, 2) of the lessons that letter their triangles, in colour
/// `rgb`: named `A`, its input `a`, its handles `A0`, `A1`, `A2`.
pub const fn lettered(k: usize, rgb: [f64; 3]) -> TriangleInput {
    const NAMES: [&str; 3] = ["A", "B", "C"];
    const INPUTS: [&str; 3] = ["a", "b", "c"];
    const DOCS: [&str; 3] = [
        "triangle A's corners, x,y,z ×3 (device x, y; depth z, 0 nearest)",
        "triangle B's corners, x,y,z ×3",
        "triangle C's corners, x,y,z ×3",
    ];
    const HANDLES: [[&str; 3]; 3] = [["A0", "A1", "A2"], ["B0", "B1", "B2"], ["C0", "C1", "C2"]];
    TriangleInput {
        name: NAMES[k],
        input: INPUTS[k],
        doc: DOCS[k],
        handles: HANDLES[k],
        rgb,
    }
}

/// `N` triangles with corners `x, y, z` on a `width × height` screen; the first `shown` of
/// them are drawn, listed as inputs and dragged.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthScene<const N: usize> {
    /// What each triangle is called, and its colour.
    pub triangles: &'static [TriangleInput; N],
    /// Each triangle's corners: `x, y` in device coordinates, `z` the depth in `[0, 1]` (0
    /// nearest).
    pub corners: [[[f64; 3]; 3]; N],
    /// How many of the triangles, from the first, are in the scene (the others keep their
    /// corners for when they come back).
    pub shown: usize,
    /// Screen columns.
    pub width: i64,
    /// Screen rows.
    pub height: i64,
}

impl<const N: usize> DepthScene<N> {
    /// The triangles `triangles` with `corners`, all in the scene, on the 24 × 16 screen the
    /// lessons open on.
    pub fn new(triangles: &'static [TriangleInput; N], corners: [[[f64; 3]; 3]; N]) -> Self {
        Self {
            triangles,
            corners,
            shown: N,
            width: 24,
            height: 16,
        }
    }

    /// The size of the pixel grid.
    pub fn screen(&self) -> Screen {
        Screen::new(self.width, self.height)
    }

    /// The triangles in the scene, in order, each with its corners.
    pub fn shown(&self) -> impl Iterator<Item = (&TriangleInput, [[f64; 3]; 3])> {
        self.triangles.iter().zip(self.corners).take(self.shown)
    }

    /// Triangle `k` as the depth buffer draws it.
    pub fn depth_triangle(&self, k: usize) -> DepthTriangle {
        DepthTriangle {
            name: self.triangles[k].name,
            corners: self.corners[k],
            rgb: self.triangles[k].rgb,
        }
    }

    /// The inputs in their fixed order: the triangles in the scene, the lesson's `own`, the
    /// screen's.
    pub fn params(&self, own: impl IntoIterator<Item = Param>) -> Vec<Param> {
        self.shown()
            .map(|(t, c)| {
                Param::numbers(
                    t.input,
                    c.iter().flatten().copied().collect(),
                    CORNERS,
                    t.doc,
                )
            })
            .chain(own)
            .chain(screen_params(self.width, self.height))
            .collect()
    }

    /// Sets a triangle's corners (any of the `N`, in the scene or not) or the screen's size
    /// from `text`; `None` when `name` is none of those. On error nothing changes.
    pub fn set_param(&mut self, name: &str, text: &str) -> Option<Result<(), String>> {
        if let Some(done) = set_screen(name, text, &mut self.width, &mut self.height) {
            return Some(done);
        }
        let k = self.triangles.iter().position(|t| t.input == name)?;
        Some(parse_corners(name, text).map(|c| self.corners[k] = c))
    }

    /// A handle on each corner of the triangles in the scene, in order.
    pub fn handles(&self) -> Vec<Handle> {
        self.shown()
            .flat_map(|(t, c)| {
                (0..3).map(move |i| Handle::new(t.handles[i], [c[i][0], c[i][1]], t.rgb))
            })
            .collect()
    }

    /// Moves the corner of handle `index` to `to`, keeping its depth.
    pub fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) || index >= 3 * self.shown {
            return;
        }
        let c = &mut self.corners[index / 3][index % 3];
        c[0] = to[0].clamp(-REACH, REACH);
        c[1] = to[1].clamp(-REACH, REACH);
    }

    /// The full view: `draw` draws the lesson, untraced, on the scene it is given (this one
    /// made finer: the screen and the corners' `x, y` scaled, the depths kept), over
    /// `background`.
    pub fn full_view(
        &self,
        background: [f64; 3],
        draw: impl FnOnce(Self, &mut Vec<Fragment>),
    ) -> FullView {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        (big.width, big.height) = (self.width * k, self.height * k);
        upscale_corners(big.corners.iter_mut().flatten(), k);
        let screen = big.screen();
        let mut out: Vec<Fragment> = Vec::new();
        draw(big, &mut out);
        full_view_of(screen, &out, background, k)
    }
}

/// What a lesson on a [`DepthScene`] (its field `scene`) adds to it: how it draws.
pub trait DepthLesson: Clone {
    /// Draws the lesson's picture into `rec`: its algorithm on the scene and its other inputs.
    fn draw<R: Recorder>(&self, rec: &mut R);
    /// The colour the full view shows where nothing is drawn.
    fn background(&self) -> [f64; 3];
}

/// The [`Lesson`](super::Lesson) methods of a [`DepthLesson`], from its scene: `screen`,
/// `record` (by [`DepthLesson::draw`]), `handles`, `drag` and `full_view` (the lesson again,
/// on the scene made finer).
macro_rules! depth_scene_methods {
    () => {
        fn screen(&self) -> $crate::algo::Screen {
            self.scene.screen()
        }
        fn record(&self, mut trace: $crate::trace::Trace) -> $crate::trace::Trace {
            $crate::lessons::depth_scene::DepthLesson::draw(self, &mut trace);
            trace
        }
        fn handles(&self) -> Vec<$crate::lessons::Handle> {
            self.scene.handles()
        }
        fn drag(&mut self, index: usize, to: [f64; 2]) {
            self.scene.drag(index, to);
        }
        fn full_view_part(
            &self,
            _part: &$crate::lessons::refine::Part,
        ) -> Option<$crate::lessons::FullView> {
            use $crate::lessons::depth_scene::DepthLesson;
            let draw = |scene, out: &mut _| {
                Self {
                    scene,
                    ..self.clone()
                }
                .draw(out)
            };
            Some(self.scene.full_view(self.background(), draw))
        }
    };
}
pub(crate) use depth_scene_methods;

/// A triangle's corners from `text`, nine numbers `x, y, z` per corner, each depth in `0..1`.
fn parse_corners(name: &str, text: &str) -> Result<[[f64; 3]; 3], String> {
    let v = parse_numbers(name, text, 9, -REACH..=REACH)?;
    let mut corners = [[0.0; 3]; 3];
    for (c, chunk) in corners.iter_mut().zip(v.chunks(3)) {
        if !(0.0..=1.0).contains(&chunk[2]) {
            return Err(format!(
                "{name}: depth {} is outside 0..1 (each corner is x,y,z; z = 0 is nearest)",
                chunk[2]
            ));
        }
        c.copy_from_slice(chunk);
    }
    Ok(corners)
}

/// The canvas at `step`: the marks `each` gives each of `triangles` (by name and corners, and
/// whether the step is drawing it), then an outline around the step's pixel.
pub fn marks<'a>(
    step: &Step,
    triangles: impl IntoIterator<Item = (&'a str, [[f64; 3]; 3])>,
    each: impl Fn(&'a str, &[[f64; 3]; 3], bool) -> Vec<Mark>,
) -> Vec<Mark> {
    let current = match step.var("triangle") {
        Some(Value::Text(t)) => Some(*t),
        _ => None,
    };
    let mut marks: Vec<Mark> = triangles
        .into_iter()
        .flat_map(|(name, c)| each(name, &c, current == Some(name)))
        .collect();
    marks.extend(step_pixel_mark(step));
    marks
}

/// A triangle's outline, lit while `current`.
pub fn outline(c: &[[f64; 3]; 3], current: bool) -> Mark {
    Mark::Polyline {
        points: [0, 1, 2, 0].iter().map(|&i| [c[i][0], c[i][1]]).collect(),
        role: if current { Role::Focus } else { Role::Ideal },
    }
}

/// `text` at a triangle's centroid.
pub fn centroid_label(c: &[[f64; 3]; 3], text: impl Into<Cow<'static, str>>) -> Mark {
    Mark::Label {
        at: [
            (c[0][0] + c[1][0] + c[2][0]) / 3.0,
            (c[0][1] + c[1][1] + c[2][1]) / 3.0,
        ],
        text: text.into(),
    }
}
