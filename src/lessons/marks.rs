//! What the canvas shows of a lesson, as plain data: [`Mark`]s in device coordinates (with
//! the [`Role`] each plays) and the draggable [`Handle`]s; and the marks and handles several
//! lessons draw alike. The egui canvas and the figure export both paint these.

use crate::trace::Step;

/// What a mark on the canvas stands for; the UI picks its colour and weight from this.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The ideal geometry (the true segment).
    Ideal,
    /// Where the ideal geometry goes on beyond the input (the line's extension).
    Extension,
    /// The start offset `dp0`.
    StartOffset,
    /// The current point `q`.
    Current,
    /// The step `dp`.
    Increment,
    /// A part of the geometry the current step looks at (such as a column's `[lo, hi)`).
    Focus,
    /// A crossing or boundary the current step tests against.
    Boundary,
}

/// A mark on the canvas, in device coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum Mark {
    /// A straight segment.
    Segment {
        /// One end.
        from: [f64; 2],
        /// The other end.
        to: [f64; 2],
        /// What it stands for.
        role: Role,
    },
    /// An arrow with a label at its middle.
    Arrow {
        /// The tail.
        from: [f64; 2],
        /// The head.
        to: [f64; 2],
        /// Its name (`dp`, `dp0`).
        label: &'static str,
        /// What it stands for.
        role: Role,
    },
    /// A point with a label.
    Point {
        /// Where.
        at: [f64; 2],
        /// Its name (`q`).
        label: &'static str,
        /// What it stands for.
        role: Role,
    },
    /// A curve through points, in order.
    Polyline {
        /// The points.
        points: Vec<[f64; 2]>,
        /// What it stands for.
        role: Role,
    },
    /// A circle.
    Circle {
        /// Its centre.
        center: [f64; 2],
        /// Its radius.
        radius: f64,
        /// What it stands for.
        role: Role,
    },
    /// A pixel painted for comparison only (not written by the algorithm).
    PixelFill {
        /// Column.
        x: i64,
        /// Row.
        y: i64,
        /// Its colour, each channel in `[0, 1]`.
        rgb: [f64; 3],
    },
    /// A caption on the canvas, left-aligned at `at`.
    Label {
        /// Where, device coordinates.
        at: [f64; 2],
        /// The words (a value, such as a corner's depth, when formatted at run time).
        text: std::borrow::Cow<'static, str>,
    },
    /// A short name beside a point (a tree's node number), drawn left-aligned at `at` only
    /// where it fits there: in a crowd it is left out rather than moved away, where it would
    /// seem to name something else.
    Tag {
        /// Where, device coordinates.
        at: [f64; 2],
        /// The words.
        text: std::borrow::Cow<'static, str>,
    },
    /// A filled dot of a given colour (a sample and the light it brought back).
    Dot {
        /// Its centre.
        at: [f64; 2],
        /// Its radius, device units.
        radius: f64,
        /// Its colour, each channel in `[0, 1]`.
        rgb: [f64; 3],
    },
    /// A pixel outlined because the current step wrote (or tried to write) it.
    PixelOutline {
        /// Column.
        x: i64,
        /// Row.
        y: i64,
    },
}

impl Mark {
    /// A [`Mark::Segment`] from `from` to `to`.
    pub const fn segment(from: [f64; 2], to: [f64; 2], role: Role) -> Self {
        Self::Segment { from, to, role }
    }
    /// A [`Mark::Point`] named `label`.
    pub const fn point(at: [f64; 2], label: &'static str, role: Role) -> Self {
        Self::Point { at, label, role }
    }
    /// A [`Mark::Arrow`] from `from` to `to`, named `label`.
    pub const fn arrow(from: [f64; 2], to: [f64; 2], label: &'static str, role: Role) -> Self {
        Self::Arrow {
            from,
            to,
            label,
            role,
        }
    }
    /// A [`Mark::Circle`] about `center`.
    pub const fn circle(center: [f64; 2], radius: f64, role: Role) -> Self {
        Self::Circle {
            center,
            radius,
            role,
        }
    }
    /// A [`Mark::Label`] saying `text`, left-aligned at `at`.
    pub const fn label(at: [f64; 2], text: std::borrow::Cow<'static, str>) -> Self {
        Self::Label { at, text }
    }
    /// A [`Mark::Tag`] saying `text` at `at`, left out where there is no room for it.
    pub const fn tag(at: [f64; 2], text: std::borrow::Cow<'static, str>) -> Self {
        Self::Tag { at, text }
    }
}

/// A draggable input on the canvas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Handle {
    /// Its name, shown beside it (`p1`).
    pub name: &'static str,
    /// Where it is, in device coordinates.
    pub at: [f64; 2],
    /// Its colour (an end point's colour), each channel in `[0, 1]`.
    pub rgb: [f64; 3],
    /// Drawn as a ring, not a disc: a chosen pixel's handle, which must not hide what the step
    /// draws inside the pixel (its jittered rays).
    pub hollow: bool,
    /// A point (device coordinates) its name is placed away from, where right below the
    /// handle would sit on what it points at (the light's name on the highlight).
    pub away_from: Option<[f64; 2]>,
}

impl Handle {
    /// The handle `name` at `at`, drawn in `rgb`.
    pub const fn new(name: &'static str, at: [f64; 2], rgb: [f64; 3]) -> Self {
        Self {
            name,
            at,
            rgb,
            hollow: false,
            away_from: None,
        }
    }

    /// The handle `name` at `at`, drawn as a ring in `rgb`: for a handle on pixels the lesson
    /// writes or draws in (a chosen pixel, a point on the curve).
    pub const fn ring(name: &'static str, at: [f64; 2], rgb: [f64; 3]) -> Self {
        Self {
            hollow: true,
            ..Self::new(name, at, rgb)
        }
    }
}

/// The handle of a lesson's chosen pixel (the one whose rays or estimate are stepped first).
pub fn pixel_handle(pixel: (i64, i64)) -> Handle {
    Handle::ring(
        "pixel",
        [pixel.0 as f64, pixel.1 as f64],
        [0.941, 0.894, 0.259],
    )
}

/// The outline of pixel `(x, y)`.
pub fn pixel_outline((x, y): (i64, i64)) -> Mark {
    Mark::PixelOutline { x, y }
}

/// The outline of the pixel the step names in its variable `pixel`, if it names one.
pub fn step_pixel_mark(step: &Step) -> Option<Mark> {
    match step.var("pixel") {
        Some(crate::trace::Value::Pixel(x, y)) => Some(pixel_outline((*x, *y))),
        _ => None,
    }
}

/// For each decision the step made exactly where the listing's floats would have decided
/// otherwise ([`crate::trace::Decision`]), a labelled point on the pixel concerned: "float: in"
/// where the floats would also write it, "float: out" where they would leave it out.
pub fn decision_marks(step: &Step) -> Vec<Mark> {
    step.vars
        .iter()
        .filter_map(|(_, v)| match v {
            crate::trace::Value::Decided(d) => Some(d),
            _ => None,
        })
        .filter_map(|d| match (d.exact_pixel, d.float_pixel) {
            (_, Some((x, y))) => Some(([x as f64, y as f64], "float: in")),
            (Some((x, y)), None) => Some(([x as f64, y as f64], "float: out")),
            (None, None) => None,
        })
        .map(|(at, label)| Mark::point(at, label, Role::Boundary))
        .collect()
}

/// The first marks of a lesson with a panel beside its image: the chosen `pixel` outlined,
/// and the line between the image's last column (`image_w − 1`) and the panel, `height` rows
/// high.
pub fn beside_panel_marks(pixel: (i64, i64), image_w: i64, height: i64) -> Vec<Mark> {
    let x = image_w as f64 + 0.5;
    vec![
        pixel_outline(pixel),
        Mark::segment([x, -0.5], [x, height as f64 - 0.5], Role::Ideal),
    ]
}

/// A depth-tested triangle's marks: its outline (lit while `current`) and each corner's
/// depth beside the corner.
pub fn depth_triangle_marks(c: &[[f64; 3]; 3], current: bool) -> Vec<Mark> {
    let mut marks = vec![Mark::Polyline {
        points: [0, 1, 2, 0].iter().map(|&i| [c[i][0], c[i][1]]).collect(),
        role: if current { Role::Focus } else { Role::Ideal },
    }];
    marks.extend(c.iter().map(|corner| {
        Mark::label(
            [corner[0] + 0.45, corner[1] + 0.45],
            format!("z {}", corner[2]).into(),
        )
    }));
    marks
}
