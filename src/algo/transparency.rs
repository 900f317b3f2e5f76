//! Transparency, §1.7: blend each transparent fragment over what is already on the screen.
//!
//! Blending keeps part of the colour there: `colour ⇐ α·source + (1 − α)·destination`. That
//! is only right if whatever lies behind is already drawn, so the order matters:
//!
//! - [`Method::Sorted`]: the opaque triangles first, with the depth buffer; then the
//!   transparent ones sorted far to near by their mean depth, each fragment depth-tested
//!   against the opaque ones but not writing depth (so transparent surfaces do not hide each
//!   other). Right whenever the transparent triangles do not cut through each other.
//! - [`Method::Unsorted`]: the same, in the order given: wrong where a nearer one is drawn
//!   before a farther one over it.
//! - [`Method::PerPixel`]: the booklet's alternative. Every transparent fragment in front of
//!   the opaque picture is kept in its pixel's list; afterwards each list is sorted far to near
//!   and blended in turn. Right even for triangles that cut through each other.
//!
//! The screen is cleared to white, so blending over empty pixels has a defined destination.

use super::depth_test::{depth_fragments, plot_rgb, DepthBuffer, DepthTest};
use super::Screen;
use crate::trace::{PushSome, Recorder, Value, Var};

/// A triangle with a depth per corner, a colour and an opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Its name in the trace.
    pub name: &'static str,
    /// Corners: `x, y` device coordinates, `z` depth in `[0, 1]` (0 nearest).
    pub corners: [[f64; 3]; 3],
    /// Its colour.
    pub rgb: [f64; 3],
    /// Its opacity: 1 is opaque.
    pub alpha: f64,
}

impl Surface {
    /// True when it lets nothing through.
    pub fn opaque(&self) -> bool {
        self.alpha >= 1.0
    }

    /// The mean of its corners' depths, the key the sorted method orders by.
    pub fn mean_depth(&self) -> f64 {
        mean_depth(&self.corners)
    }
}

/// The mean of the depths of `corners` (`x, y, z` each).
pub fn mean_depth(corners: &[[f64; 3]; 3]) -> f64 {
    corners.iter().map(|c| c[2]).sum::<f64>() / 3.0
}

/// How the transparent triangles are ordered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Whole triangles, far to near.
    Sorted,
    /// Whole triangles, in the order given.
    Unsorted,
    /// Per-pixel lists, sorted at the end.
    PerPixel,
}

/// The colour the screen is cleared to.
pub const BACKGROUND: [f64; 3] = [1.0, 1.0, 1.0];

/// `α·src + (1 − α)·dst`.
pub fn over(src: [f64; 3], alpha: f64, dst: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| alpha * src[k] + (1.0 - alpha) * dst[k])
}

#[derive(Default, Clone)]
struct State {
    phase: Option<&'static str>,
    order: Option<Vec<f64>>,
    at: DepthTest,
    src: Option<[f64; 3]>,
    alpha: Option<f64>,
    dst: Option<[f64; 3]>,
    result: Option<[f64; 3]>,
    list: Option<Vec<f64>>,
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(12);
        v.push_some("phase", self.phase, Value::Text);
        v.push_some("mean depths, in drawing order", self.order.as_ref(), |o| {
            Value::Numbers(o.clone())
        });
        self.at.push_vars(&mut v);
        v.push_some("list[x, y] depths, far to near", self.list.as_ref(), |l| {
            Value::Numbers(l.clone())
        });
        v.push_some("src", self.src, Value::rgb);
        v.push_some("α", self.alpha, Value::Num);
        v.push_some("dst", self.dst, Value::rgb);
        v.push_some("colour[x, y]", self.result, Value::rgb);
        v
    }

    fn fragment(&mut self, name: &'static str, x: i64, y: i64, z: f64) {
        *self = Self {
            phase: self.phase,
            order: self.order.clone(),
            at: DepthTest::fragment(name, x, y, z),
            ..Self::default()
        };
    }

    /// Blends `s` over `colour[x, y]`, its `slot`, noting the blend's terms; gives the result.
    fn blend(&mut self, s: &Surface, slot: &mut [f64; 3]) -> [f64; 3] {
        self.src = Some(s.rgb);
        self.alpha = Some(s.alpha);
        self.dst = Some(*slot);
        *slot = over(s.rgb, s.alpha, *slot);
        self.result = Some(*slot);
        *slot
    }
}

/// Draws `surfaces` (opaque and transparent, in the order given) by `method` on `screen`.
pub fn transparency<R: Recorder>(
    surfaces: &[Surface],
    method: Method,
    screen: Screen,
    rec: &mut R,
) {
    let mut depth = DepthBuffer::new(screen);
    let mut colour = vec![BACKGROUND; (screen.width * screen.height) as usize];
    let mut st = State::default();
    rec.step(1, || st.vars());

    // Lines 2–3: the opaque triangles with the depth buffer.
    st.phase = Some("opaque");
    for s in surfaces.iter().filter(|s| s.opaque()) {
        for (x, y, z) in depth_fragments(s.corners, screen) {
            if rec.is_full() {
                return;
            }
            st.fragment(s.name, x, y, z);
            st.at.stored = Some(depth.at(x, y));
            rec.step(2, || st.vars());
            let nearer = depth.test(x, y, z, &mut st.at);
            if nearer {
                depth.write(x, y, z);
                colour[depth.index(x, y)] = s.rgb;
                st.result = Some(s.rgb);
            }
            rec.step(3, || st.vars());
            if nearer {
                plot_rgb(rec, x, y, s.rgb);
            }
        }
    }

    // Line 4: the transparent ones, in the order they will be drawn.
    let mut clear: Vec<&Surface> = surfaces.iter().filter(|s| !s.opaque()).collect();
    if method == Method::Sorted {
        clear.sort_by(|a, b| b.mean_depth().total_cmp(&a.mean_depth()));
    }
    st = State {
        phase: Some("transparent"),
        order: Some(clear.iter().map(|s| s.mean_depth()).collect()),
        ..State::default()
    };
    rec.step(4, || st.vars());

    let mut lists: Vec<Vec<(f64, usize)>> = vec![Vec::new(); colour.len()];
    for (index, s) in clear.iter().enumerate() {
        for (x, y, z) in depth_fragments(s.corners, screen) {
            if rec.is_full() {
                return;
            }
            let k = depth.index(x, y);
            st.fragment(s.name, x, y, z);
            let nearer = depth.test(x, y, z, &mut st.at);
            rec.step(5, || st.vars());
            if !nearer {
                rec.step(7, || st.vars());
                continue;
            }
            if method == Method::PerPixel {
                lists[k].push((z, index));
                let mut l: Vec<f64> = lists[k].iter().map(|e| e.0).collect();
                l.sort_by(|a, b| b.total_cmp(a));
                st.list = Some(l);
                rec.step(6, || st.vars());
                continue;
            }
            let c = st.blend(s, &mut colour[k]);
            rec.step(6, || st.vars());
            plot_rgb(rec, x, y, c);
        }
    }
    if method != Method::PerPixel {
        return;
    }

    // Lines 8–10: per pixel, sort the list far to near and blend in turn.
    st = State {
        phase: Some("resolve the lists"),
        order: st.order.take(),
        ..State::default()
    };
    for y in 0..screen.height {
        for x in 0..screen.width {
            let k = depth.index(x, y);
            if lists[k].is_empty() {
                continue;
            }
            if rec.is_full() {
                return;
            }
            let list = &mut lists[k];
            list.sort_by(|a, b| b.0.total_cmp(&a.0));
            st.at.pixel = Some((x, y));
            st.list = Some(list.iter().map(|e| e.0).collect());
            st.at.triangle = None;
            st.src = None;
            st.alpha = None;
            st.dst = None;
            st.result = None;
            rec.step(8, || st.vars());
            for &(z, index) in list.iter() {
                let s = clear[index];
                st.at.triangle = Some(s.name);
                st.at.z = Some(z);
                st.blend(s, &mut colour[k]);
                rec.step(9, || st.vars());
            }
            rec.step(10, || st.vars());
            plot_rgb(rec, x, y, colour[k]);
            st.at.z = None;
        }
    }
}
