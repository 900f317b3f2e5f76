//! The inputs the line lessons share: two end points with colours, on a screen.

use super::params::{parse_color, parse_num, screen_params, set_screen, unknown_input};
use super::{Handle, Mark, Param, Role};
use crate::algo::dda_line::{line_point, LinePoint};
use crate::algo::Screen;
use crate::trace::{Step, Value};

pub use super::params::MAX_SIDE;

/// Two end points with colours, on a `width × height` screen.
#[derive(Clone, Debug, PartialEq)]
pub struct LineInputs {
    /// The first end point, device coordinates.
    pub p0: [f64; 2],
    /// The second end point, device coordinates.
    pub p1: [f64; 2],
    /// The first end point's colour.
    pub c0: [f64; 3],
    /// The second end point's colour.
    pub c1: [f64; 3],
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for LineInputs {
    fn default() -> Self {
        Self {
            p0: [1.5, 2.25],
            p1: [17.5, 9.0],
            c0: [0.9, 0.15, 0.1],
            c1: [0.1, 0.3, 0.95],
            screen: Screen::new(24, 16),
        }
    }
}
impl LineInputs {
    /// The inputs in their fixed order: `x0 y0 x1 y1 c0 c1 width height`.
    pub fn params(&self) -> Vec<Param> {
        vec![
            Param::num(
                "x0",
                self.p0[0],
                "any",
                "x of the first end point, p1 in the listing (device coordinates)",
            ),
            Param::num(
                "y0",
                self.p0[1],
                "any",
                "y of the first end point, p1 in the listing (device coordinates)",
            ),
            Param::num(
                "x1",
                self.p1[0],
                "any",
                "x of the second end point, p2 in the listing (device coordinates)",
            ),
            Param::num(
                "y1",
                self.p1[1],
                "any",
                "y of the second end point, p2 in the listing (device coordinates)",
            ),
            Param::color("c0", self.c0, "the first end point's colour (p1's r, g, b)"),
            Param::color(
                "c1",
                self.c1,
                "the second end point's colour (p2's r, g, b)",
            ),
        ]
        .into_iter()
        .chain(screen_params(self.screen.width, self.screen.height))
        .collect()
    }

    /// Sets one input from its text; unknown names and bad values are errors.
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), String> {
        if let Some(done) = set_screen(name, text, &mut self.screen.width, &mut self.screen.height)
        {
            return done;
        }
        match name {
            "x0" => self.p0[0] = parse_num(name, text)?,
            "y0" => self.p0[1] = parse_num(name, text)?,
            "x1" => self.p1[0] = parse_num(name, text)?,
            "y1" => self.p1[1] = parse_num(name, text)?,
            "c0" => self.c0 = parse_color(name, text)?,
            "c1" => self.c1 = parse_color(name, text)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }

    /// The screen.
    pub fn screen(&self) -> Screen {
        self.screen
    }

    /// The end points as the algorithm's big vectors, in input order.
    pub fn points(&self) -> (LinePoint, LinePoint) {
        (
            line_point(self.p0[0], self.p0[1], self.c0),
            line_point(self.p1[0], self.p1[1], self.c1),
        )
    }

    /// The two end-point handles, named as the listing names the end points: `p1` the first
    /// given (`x0 y0`), `p2` the second (`x1 y1`), as in "Δp ⇐ p2 − p1".
    pub fn handles(&self) -> Vec<Handle> {
        vec![
            Handle::new("p1", self.p0, self.c0),
            Handle::new("p2", self.p1, self.c1),
        ]
    }

    /// Moves end point `index` (0 or 1) to `to`; non-finite positions are ignored.
    pub fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        match index {
            0 => self.p0 = to,
            1 => self.p1 = to,
            _ => {}
        }
    }
}

/// The `(x, y)` of a vector-valued variable of `step`.
pub fn xy(step: &Step, name: &str) -> Option<[f64; 2]> {
    match step.var(name)? {
        Value::Vector { values, .. } if values.len() >= 2 => Some([values[0], values[1]]),
        _ => None,
    }
}

/// The marks every DDA-family lesson shows: the segment, `dp0` from `p1`, `q` and `dp`, and
/// the pixels the step wrote.
pub fn dda_marks(inputs: &LineInputs, step: &Step) -> Vec<Mark> {
    let mut marks = vec![Mark::segment(inputs.p0, inputs.p1, Role::Ideal)];
    if let (Some(p1), Some(dp0)) = (xy(step, "p1"), xy(step, "dp0")) {
        marks.push(Mark::arrow(
            p1,
            [p1[0] + dp0[0], p1[1] + dp0[1]],
            "dp0",
            Role::StartOffset,
        ));
    }
    marks.extend(current_point_marks(step));
    match step.var("pixel").or(step.var("pixels")) {
        Some(Value::Pixel(x, y)) => marks.push(Mark::PixelOutline { x: *x, y: *y }),
        Some(Value::Pixels(list)) => {
            marks.extend(list.iter().map(|&(x, y)| Mark::PixelOutline { x, y }));
        }
        _ => {}
    }
    marks.extend(super::decision_marks(step));
    marks
}

/// The DDA's current point `q` with, where the step has one, its step `dp` drawn from it.
pub fn current_point_marks(step: &Step) -> Vec<Mark> {
    let Some(q) = xy(step, "q") else {
        return Vec::new();
    };
    let mut marks = Vec::new();
    if let Some(dp) = xy(step, "dp") {
        marks.push(Mark::arrow(
            q,
            [q[0] + dp[0], q[1] + dp[1]],
            "dp",
            Role::Increment,
        ));
    }
    marks.push(Mark::point(q, "q", Role::Current));
    marks
}

/// The axis a DDA step walks along, as the step's variable `i` names it: 0 for x, 1 for y.
pub fn major_axis(step: &Step) -> usize {
    usize::from(matches!(step.var("i"), Some(Value::Text("y"))))
}

/// The [`Lesson`](super::Lesson) methods of a line lesson: its fixed facts `$about`, the inputs
/// it hands to its `inputs: LineInputs`, and its run, `$algorithm(p1, p2, screen, recorder)`.
macro_rules! line_lesson {
    ($about:expr, $algorithm:path) => {
        fn about(&self) -> &'static $crate::lessons::About {
            &$about
        }
        fn record(&self, mut trace: $crate::trace::Trace) -> $crate::trace::Trace {
            let (p1, p2) = self.inputs.points();
            $algorithm(p1, p2, self.inputs.screen(), &mut trace);
            trace
        }
        fn params(&self) -> Vec<$crate::lessons::Param> {
            self.inputs.params()
        }
        fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
            self.inputs.set(name, text)
        }
        fn screen(&self) -> $crate::algo::Screen {
            self.inputs.screen()
        }
        fn handles(&self) -> Vec<$crate::lessons::Handle> {
            self.inputs.handles()
        }
        fn drag(&mut self, index: usize, to: [f64; 2]) {
            self.inputs.drag(index, to);
        }
    };
}
pub(crate) use line_lesson;
