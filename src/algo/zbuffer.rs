//! Depth buffering, §1.7: of all the fragments that land on a pixel, keep the nearest.
//!
//! Each triangle is filled by Algorithm 1.2 with its depth `z` interpolated along with the
//! position, so every fragment knows its own depth. A buffer holds, per pixel, the depth of the
//! fragment drawn there so far (∞ before any). A fragment is drawn only when it is strictly
//! nearer than that, and then its depth is stored.
//!
//! - Depth is `z` in `[0, 1]`, smaller nearer, as after OpenGL's viewport transform. `z` is
//!   already divided by `w`, so interpolating it linearly across the screen is exact (ERRATA 8:
//!   depth is not divided back).
//! - Ties: the test is strict, so of two fragments at exactly the same depth the first drawn
//!   stays. Apart from exact ties the picture does not depend on the order the triangles are
//!   drawn in; the tests check that on random scenes.

use super::triangle::fragments;
use super::{PVec, Screen};
use crate::trace::{Fragment, Recorder, Value, Var};

/// A triangle with a depth at each corner and one colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthTriangle {
    /// Its name in the trace (`A`).
    pub name: &'static str,
    /// The corners: `x, y` in device coordinates, `z` the depth.
    pub corners: [[f64; 3]; 3],
    /// Its colour, each channel in `[0, 1]`.
    pub rgb: [f64; 3],
}

/// What the pixels show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Show {
    /// The triangles' colours.
    Colour,
    /// The depth buffer as a grey image: black nearest (`z = 0`), white farthest (`z = 1`).
    Depth,
}

/// The colour a fragment is drawn in.
pub fn shown_rgb(show: Show, z: f64, rgb: [f64; 3]) -> [f64; 3] {
    match show {
        Show::Colour => rgb,
        Show::Depth => [z.clamp(0.0, 1.0); 3],
    }
}

#[derive(Default)]
struct State {
    triangle: Option<&'static str>,
    pixel: Option<(i64, i64)>,
    z: Option<f64>,
    stored: Option<f64>,
    nearer: Option<bool>,
    outcome: Option<&'static str>,
    written: i64,
    discarded: i64,
}

impl State {
    fn vars(&self, order: &'static str) -> Vec<Var> {
        let mut v = Vec::with_capacity(10);
        v.push(("draw order", Value::Text(order)));
        if let Some(t) = self.triangle {
            v.push(("triangle", Value::Text(t)));
        }
        if let Some((x, y)) = self.pixel {
            v.push(("pixel", Value::Pixel(x, y)));
        }
        if let Some(z) = self.z {
            v.push(("z", Value::Num(z)));
        }
        if let Some(d) = self.stored {
            v.push(("depth[x, y]", Value::Num(d)));
        }
        if let Some(b) = self.nearer {
            v.push(("z < depth[x, y]", Value::Bool(b)));
        }
        if let Some(o) = self.outcome {
            v.push(("fragment", Value::Text(o)));
        }
        v.push(("written", Value::Int(self.written)));
        v.push(("discarded", Value::Int(self.discarded)));
        v
    }
}

/// Draws `triangles` in the order given with a depth buffer, on `screen`; `order` names that
/// order in the trace (`"BCA"`).
pub fn zbuffer<R: Recorder>(
    triangles: &[DepthTriangle],
    order: &'static str,
    show: Show,
    screen: Screen,
    rec: &mut R,
) {
    let labels = order;
    let mut st = State::default();
    let w = screen.width;
    let mut depth = vec![f64::INFINITY; (w * screen.height) as usize];
    rec.step(1, || st.vars(labels));
    for t in triangles {
        if rec.is_full() {
            break;
        }
        st.triangle = Some(t.name);
        st.pixel = None;
        st.z = None;
        st.stored = None;
        st.nearer = None;
        st.outcome = None;
        rec.step(2, || st.vars(labels));
        let corners = t.corners.map(|[x, y, z]| PVec([x, y, z]));
        for (x, y, q) in fragments(corners, screen) {
            if rec.is_full() {
                break;
            }
            let z = q[2];
            st.pixel = Some((x, y));
            st.z = Some(z);
            st.stored = None;
            st.nearer = None;
            st.outcome = None;
            rec.step(3, || st.vars(labels));
            let slot = &mut depth[(y * w + x) as usize];
            let nearer = z < *slot;
            st.stored = Some(*slot);
            st.nearer = Some(nearer);
            rec.step(4, || st.vars(labels));
            if nearer {
                *slot = z;
                st.written += 1;
                st.outcome = Some("written");
                let [r, g, b] = shown_rgb(show, z, t.rgb);
                rec.plot(Fragment {
                    x,
                    y,
                    rgba: [r, g, b, 1.0],
                });
                rec.step(5, || st.vars(labels));
            } else {
                st.discarded += 1;
                st.outcome = Some("discarded");
                rec.step(6, || st.vars(labels));
            }
        }
    }
    st.triangle = None;
    st.pixel = None;
    st.z = None;
    st.stored = None;
    st.nearer = None;
    st.outcome = None;
    rec.step(7, || st.vars(labels));
}
