//! The depth test, §1.7, as the depth-buffered algorithms share it (`zbuffer`, `fog`,
//! `transparency`): the fragments of a triangle with their depths, the buffer of the nearest
//! depth drawn at each pixel, and the variables every depth-tested fragment shows.
//!
//! - Depth is `z` in `[0, 1]`, smaller nearer. It is z/w already, so it is interpolated
//!   linearly with the position and not divided back (ERRATA 8).
//! - The test is strict: of two fragments at exactly the same depth the first drawn stays.

use super::triangle::fragments;
use super::{PVec, Screen};
use crate::trace::{Fragment, PushSome, Recorder, Value, Var};

/// The fragments `(x, y, z)` of the triangle with corners `x, y, z`, in the order Algorithm
/// 1.2 makes them, the depth `z` interpolated along with the position.
pub fn depth_fragments(
    corners: [[f64; 3]; 3],
    screen: Screen,
) -> impl Iterator<Item = (i64, i64, f64)> {
    fragments(corners.map(PVec), screen)
        .into_iter()
        .map(|(x, y, q)| (x, y, q[2]))
}

/// Per pixel, the depth of the nearest fragment drawn there so far: ∞ before any.
pub struct DepthBuffer {
    width: i64,
    depth: Vec<f64>,
}

impl DepthBuffer {
    /// A buffer for `screen` with nothing drawn yet.
    pub fn new(screen: Screen) -> Self {
        Self {
            width: screen.width,
            depth: vec![f64::INFINITY; (screen.width * screen.height) as usize],
        }
    }

    /// Where pixel `(x, y)` is in this buffer, and in any other per-pixel buffer of the same
    /// screen (row by row from the bottom).
    pub fn index(&self, x: i64, y: i64) -> usize {
        (y * self.width + x) as usize
    }

    /// The depth drawn at pixel `(x, y)` so far.
    pub fn at(&self, x: i64, y: i64) -> f64 {
        self.depth[self.index(x, y)]
    }

    /// The depth test of fragment `(x, y, z)`: true when it is strictly nearer than what is
    /// drawn there. Notes in `vars` the depth there and the outcome.
    pub fn test(&self, x: i64, y: i64, z: f64, vars: &mut DepthTest) -> bool {
        let stored = self.at(x, y);
        let nearer = z < stored;
        vars.stored = Some(stored);
        vars.nearer = Some(nearer);
        nearer
    }

    /// Stores `z` as the depth at pixel `(x, y)`.
    pub fn write(&mut self, x: i64, y: i64, z: f64) {
        let k = self.index(x, y);
        self.depth[k] = z;
    }
}

/// The variables of a depth-tested fragment, each shown once it is known, in this order.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DepthTest {
    /// The triangle being drawn (`triangle`).
    pub triangle: Option<&'static str>,
    /// The fragment's pixel (`pixel`).
    pub pixel: Option<(i64, i64)>,
    /// The fragment's depth (`z`).
    pub z: Option<f64>,
    /// The depth drawn at its pixel so far (`depth[x, y]`).
    pub stored: Option<f64>,
    /// The test's outcome (`z < depth[x, y]`).
    pub nearer: Option<bool>,
}

impl DepthTest {
    /// Triangle `name` begun, before its first fragment.
    pub fn triangle(name: &'static str) -> Self {
        Self {
            triangle: Some(name),
            ..Self::default()
        }
    }

    /// Fragment `(x, y, z)` of triangle `name`, not yet tested.
    pub fn fragment(name: &'static str, x: i64, y: i64, z: f64) -> Self {
        Self {
            triangle: Some(name),
            pixel: Some((x, y)),
            z: Some(z),
            ..Self::default()
        }
    }

    /// Appends the variables that are known to `v`.
    pub fn push_vars(&self, v: &mut Vec<Var>) {
        v.push_some("triangle", self.triangle, Value::Text);
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.push_some("z", self.z, Value::Num);
        v.push_some("depth[x, y]", self.stored, Value::Num);
        v.push_some("z < depth[x, y]", self.nearer, Value::Bool);
    }
}

/// Writes pixel `(x, y)` in colour `rgb`, opaque.
pub fn plot_rgb<R: Recorder>(rec: &mut R, x: i64, y: i64, [r, g, b]: [f64; 3]) {
    rec.plot(Fragment {
        x,
        y,
        rgba: [r, g, b, 1.0],
    });
}
