//! What a step records of a variable: its [`Value`] (numbers, vectors, pixels, tables), and
//! the value as JSON.

use serde_json::{json, Map, Value as Json};

/// The value of one variable at one step.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A whole number (a loop counter, a pixel coordinate).
    Int(i64),
    /// A real number.
    Num(f64),
    /// A truth value (a branch's condition).
    Bool(bool),
    /// A word or short phrase (which axis `i` is, which pixels were plotted).
    Text(&'static str),
    /// A vector with named components, such as the booklet's `p = (x, y, r, g, b)`.
    Vector {
        /// The components' names, in order.
        labels: &'static [&'static str],
        /// The components' values, one per label (held inline: a vector allocates nothing).
        values: Components,
    },
    /// A pixel's device coordinates.
    Pixel(i64, i64),
    /// A list of pixels (several written by one line).
    Pixels(Vec<(i64, i64)>),
    /// A list of numbers (sorted intersections, say).
    Numbers(Vec<f64>),
    /// A value rounded to a pixel by `⌊v + ½⌋` that lies within [`TIE`](super::TIE) of a half
    /// (see [`near_tie`](super::near_tie)): shown with every digit it has, since round-off may
    /// have decided which way it went.
    Tie(f64),
    /// A decision made exactly where the listing's floating-point value would have gone the
    /// other way (or an exact half): see [`Decision`](super::Decision). Boxed: it is rare, and
    /// keeps every other value small.
    Decided(Box<super::Decision>),
    /// What a clamp did to the variable beside it, recorded only where it changed it (see
    /// [`Clamp`](super::Clamp)). Boxed, as [`Value::Decided`] is.
    Clamped(Box<super::Clamp>),
    /// A table with named columns (an edge table), one `Vec` per row.
    Table {
        /// The columns' names.
        columns: &'static [&'static str],
        /// The rows, each as long as `columns`.
        rows: Vec<Vec<f64>>,
    },
}

/// The most components a [`Value::Vector`] holds: the perspective lesson's
/// `(x/w, y/w, w, r, g, b)`.
pub const MAX_COMPONENTS: usize = 6;

/// How many components a [`Components`] holds: an enum rather than a `u8`, so that the values
/// it cannot take leave room for [`Value`]'s tag (a `Value` is 72 bytes, not 80).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
enum Len {
    L0,
    L1,
    L2,
    L3,
    L4,
    L5,
    L6,
}

/// Every [`Len`], indexed by its count.
const LENS: [Len; MAX_COMPONENTS + 1] = [
    Len::L0,
    Len::L1,
    Len::L2,
    Len::L3,
    Len::L4,
    Len::L5,
    Len::L6,
];

/// A vector's components, up to [`MAX_COMPONENTS`] of them, held inline rather than on the
/// heap: recording a step's vectors allocates nothing. Reads as a `[f64]` slice of its
/// components (and prints as one).
#[derive(Clone, Copy)]
pub struct Components {
    len: Len,
    values: [f64; MAX_COMPONENTS],
}

impl<const N: usize> From<[f64; N]> for Components {
    /// The components of an array of at most [`MAX_COMPONENTS`] (checked when compiled).
    #[inline]
    fn from(v: [f64; N]) -> Self {
        const {
            assert!(
                N <= MAX_COMPONENTS,
                "a Value::Vector holds at most MAX_COMPONENTS"
            )
        };
        let mut values = [0.0; MAX_COMPONENTS];
        values[..N].copy_from_slice(&v);
        Self {
            len: LENS[N],
            values,
        }
    }
}

impl std::ops::Deref for Components {
    type Target = [f64];

    #[inline]
    fn deref(&self) -> &[f64] {
        &self.values[..self.len as usize]
    }
}

impl<'a> IntoIterator for &'a Components {
    type Item = &'a f64;
    type IntoIter = std::slice::Iter<'a, f64>;

    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl PartialEq for Components {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl std::fmt::Debug for Components {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

/// The component names of a 3-vector.
pub const XYZ: &[&str] = &["x", "y", "z"];
/// The component names of a point in the plane.
pub const XY: &[&str] = &["x", "y"];
/// The component names of a colour.
pub const RGB: &[&str] = &["r", "g", "b"];

impl Value {
    /// A point in the plane, shown `(x, y)`.
    pub fn xy(p: [f64; 2]) -> Self {
        Self::Vector {
            labels: XY,
            values: p.into(),
        }
    }

    /// A 3-vector, components named x, y, z.
    pub fn xyz(v: [f64; 3]) -> Self {
        Self::Vector {
            labels: XYZ,
            values: v.into(),
        }
    }

    /// A 3-vector from glam, components named x, y, z.
    pub fn dvec3(v: glam::DVec3) -> Self {
        Self::xyz(v.to_array())
    }

    /// What a clamp did, for the variable beside it.
    pub fn clamped(c: super::Clamp) -> Self {
        Self::Clamped(Box::new(c))
    }

    /// A colour, components named r, g, b.
    pub fn rgb(c: [f64; 3]) -> Self {
        Self::Vector {
            labels: RGB,
            values: c.into(),
        }
    }

    /// The value as JSON: numbers, strings, `[x, y]` for pixels, an object for vectors.
    pub fn to_json(&self) -> Json {
        match self {
            Self::Int(v) => json!(v),
            Self::Num(v) => num_json(*v),
            Self::Bool(v) => json!(v),
            Self::Text(v) => json!(v),
            Self::Vector { labels, values } => labelled(labels, values),
            Self::Pixel(x, y) => json!([x, y]),
            Self::Tie(v) => num_json(*v),
            Self::Decided(d) => {
                let exact = match d.exact {
                    std::cmp::Ordering::Less => "below",
                    std::cmp::Ordering::Equal => "equal",
                    std::cmp::Ordering::Greater => "above",
                };
                json!({
                    "float": num_json(d.float),
                    "boundary": num_json(d.boundary),
                    "exact": exact,
                    "exact_result": num_json(d.exact_result()),
                    "float_result": num_json(d.float_result()),
                    "exact_pixel": d.exact_pixel.map(|(x, y)| json!([x, y])),
                    "float_pixel": d.float_pixel.map(|(x, y)| json!([x, y])),
                })
            }
            Self::Clamped(c) => json!({
                "of": c.of,
                "before": c.raw.iter().map(|v| num_json(*v)).collect::<Vec<_>>(),
                "after": c.clamped().iter().map(|v| num_json(*v)).collect::<Vec<_>>(),
                "range": [num_json(c.lo), num_json(c.hi)],
            }),
            Self::Pixels(list) => Json::Array(list.iter().map(|(x, y)| json!([x, y])).collect()),
            Self::Numbers(list) => Json::Array(list.iter().map(|v| num_json(*v)).collect()),
            Self::Table { columns, rows } => {
                Json::Array(rows.iter().map(|row| labelled(columns, row)).collect())
            }
        }
    }
}

/// A real number as JSON; JSON has no NaN or infinity, so those become strings.
pub fn num_json(v: f64) -> Json {
    if v.is_finite() {
        json!(v)
    } else {
        json!(v.to_string())
    }
}

/// Numbers under their labels, as a JSON object (a vector's components, a table's row).
fn labelled(labels: &[&str], values: &[f64]) -> Json {
    let map: Map<String, Json> = labels
        .iter()
        .zip(values)
        .map(|(label, v)| ((*label).to_owned(), num_json(*v)))
        .collect();
    Json::Object(map)
}

/// One named variable of a step.
pub type Var = (&'static str, Value);

/// A step's variables built one optional field at a time: a variable the run has not reached
/// yet (`None`) is left out.
pub trait PushSome {
    /// Adds `name = value(x)` when there is an `x`.
    fn push_some<T>(&mut self, name: &'static str, x: Option<T>, value: impl FnOnce(T) -> Value);
}

impl PushSome for Vec<Var> {
    fn push_some<T>(&mut self, name: &'static str, x: Option<T>, value: impl FnOnce(T) -> Value) {
        if let Some(x) = x {
            self.push((name, value(x)));
        }
    }
}
