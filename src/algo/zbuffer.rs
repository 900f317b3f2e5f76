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

use super::depth_test::{depth_fragments, plot_rgb, DepthBuffer, DepthTest};
use super::Screen;
use crate::trace::{PushSome, Recorder, Value, Var};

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
    at: DepthTest,
    outcome: Option<&'static str>,
    written: i64,
    discarded: i64,
}

impl State {
    fn vars(&self, order: &'static str) -> Vec<Var> {
        let mut v = Vec::with_capacity(10);
        v.push(("draw order", Value::Text(order)));
        self.at.push_vars(&mut v);
        v.push_some("fragment", self.outcome, Value::Text);
        v.push(("written", Value::Int(self.written)));
        v.push(("discarded", Value::Int(self.discarded)));
        v
    }

    /// Moves on to `at`, its outcome not known yet.
    fn reach(&mut self, at: DepthTest) {
        self.at = at;
        self.outcome = None;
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
    let mut st = State::default();
    let mut depth = DepthBuffer::new(screen);
    rec.step(1, || st.vars(order));
    for t in triangles {
        if rec.is_full() {
            break;
        }
        st.reach(DepthTest::triangle(t.name));
        rec.step(2, || st.vars(order));
        for (x, y, z) in depth_fragments(t.corners, screen) {
            if rec.is_full() {
                break;
            }
            st.reach(DepthTest::fragment(t.name, x, y, z));
            rec.step(3, || st.vars(order));
            let nearer = depth.test(x, y, z, &mut st.at);
            rec.step(4, || st.vars(order));
            if nearer {
                depth.write(x, y, z);
                st.written += 1;
                st.outcome = Some("written");
                rec.step(5, || st.vars(order));
                plot_rgb(rec, x, y, shown_rgb(show, z, t.rgb));
            } else {
                st.discarded += 1;
                st.outcome = Some("discarded");
                rec.step(6, || st.vars(order));
            }
        }
    }
    st.reach(DepthTest::default());
    rec.step(7, || st.vars(order));
}
