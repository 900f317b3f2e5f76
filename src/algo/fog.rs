//! Fog, §1.7: each fragment that passes the depth test is blended toward a fog colour by a
//! factor that depends on its depth alone.
//!
//! The factor `f` is the share of the fragment's own colour that survives, `1` near and `0`
//! lost in fog: `colour = f·own + (1 − f)·fog`. Three of the usual laws (those of OpenGL's
//! fixed pipeline), with `z` standing for the distance from the eye, `0..1`:
//!
//! - linear: `f = (end − z) / (end − start)`, so no fog before `start` and only fog past `end`;
//! - exponential: `f = e^(−density·z)`;
//! - squared exponential: `f = e^(−(density·z)²)`, clear near the eye and thick beyond.
//!
//! `f` is clamped to `[0, 1]`.

use super::depth_test::{depth_fragments, plot_rgb, DepthBuffer, DepthTest};
use super::zbuffer::DepthTriangle;
use super::Screen;
use crate::trace::{Clamp, PushSome, Recorder, Value, Var};

/// How the fog thickens with depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogLaw {
    /// Linear between `start` (no fog) and `end` (only fog).
    Linear {
        /// Where the fog begins.
        start: f64,
        /// Where it hides everything.
        end: f64,
    },
    /// `e^(−density·z)`.
    Exp {
        /// How thick.
        density: f64,
    },
    /// `e^(−(density·z)²)`.
    Exp2 {
        /// How thick.
        density: f64,
    },
}

impl FogLaw {
    /// The share `f` of a fragment's own colour left at depth `z`, in `[0, 1]`.
    pub fn factor(self, z: f64) -> f64 {
        let f = self.formula(z);
        if f.is_nan() {
            1.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// The law's formula at depth `z`, before [`Self::factor`] clamps it to `[0, 1]`: linear
    /// fog is above 1 nearer than `start` and below 0 past `end`.
    pub fn formula(self, z: f64) -> f64 {
        match self {
            Self::Linear { start, end } => {
                if end > start {
                    (end - z) / (end - start)
                } else if z < start {
                    1.0
                } else {
                    0.0 // start = end: a wall of fog
                }
            }
            Self::Exp { density } => (-density * z).exp(),
            Self::Exp2 { density } => (-(density * z).powi(2)).exp(),
        }
    }
}

/// `f·own + (1 − f)·fog`.
pub fn blend(f: f64, own: [f64; 3], fog: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| f * own[k] + (1.0 - f) * fog[k])
}

#[derive(Default)]
struct State {
    at: DepthTest,
    f: Option<f64>,
    /// The law's value where the clamp to `[0, 1]` changed it.
    clamp: Option<Clamp>,
    own: Option<[f64; 3]>,
    result: Option<[f64; 3]>,
}

impl State {
    fn vars(&self, fog: [f64; 3]) -> Vec<Var> {
        let mut v = Vec::with_capacity(10);
        v.push(("fog colour", Value::rgb(fog)));
        self.at.push_vars(&mut v);
        v.push_some("f", self.f, Value::Num);
        v.push_some("f by the formula", self.clamp.clone(), Value::clamped);
        v.push_some("own colour", self.own, Value::rgb);
        v.push_some("colour[x, y]", self.result, Value::rgb);
        v
    }
}

/// Draws `triangles` with a depth buffer and fog of colour `fog` by `law`.
pub fn fog<R: Recorder>(
    triangles: &[DepthTriangle],
    law: FogLaw,
    fog: [f64; 3],
    screen: Screen,
    rec: &mut R,
) {
    let mut st = State::default();
    let mut depth = DepthBuffer::new(screen);
    rec.step(1, || st.vars(fog));
    for t in triangles {
        if rec.is_full() {
            break;
        }
        st = State {
            at: DepthTest::triangle(t.name),
            ..State::default()
        };
        rec.step(2, || st.vars(fog));
        for (x, y, z) in depth_fragments(t.corners, screen) {
            if rec.is_full() {
                break;
            }
            st = State {
                at: DepthTest::fragment(t.name, x, y, z),
                ..State::default()
            };
            rec.step(3, || st.vars(fog));
            let nearer = depth.test(x, y, z, &mut st.at);
            rec.step(4, || st.vars(fog));
            if !nearer {
                rec.step(7, || st.vars(fog));
                continue;
            }
            depth.write(x, y, z);
            let f = law.factor(z);
            st.f = Some(f);
            st.clamp = Clamp::num("f", law.formula(z), 0.0, 1.0);
            st.own = Some(t.rgb);
            rec.step(5, || st.vars(fog));
            let c = blend(f, t.rgb, fog);
            st.result = Some(c);
            rec.step(6, || st.vars(fog));
            plot_rgb(rec, x, y, c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_laws_by_hand() {
        let lin = FogLaw::Linear {
            start: 0.25,
            end: 0.75,
        };
        assert_eq!(lin.factor(0.0), 1.0);
        assert_eq!(lin.factor(0.5), 0.5);
        assert_eq!(lin.factor(1.0), 0.0);
        let exp = FogLaw::Exp { density: 2.0 };
        assert!((exp.factor(0.5) - (-1.0_f64).exp()).abs() < 1e-15);
        let exp2 = FogLaw::Exp2 { density: 2.0 };
        assert!((exp2.factor(0.5) - (-1.0_f64).exp()).abs() < 1e-15);
        assert!(
            exp2.factor(0.25) > exp.factor(0.25),
            "exp2 is clearer near the eye"
        );
        let wall = FogLaw::Linear {
            start: 0.5,
            end: 0.5,
        };
        assert_eq!((wall.factor(0.4), wall.factor(0.6)), (1.0, 0.0));
        assert_eq!(
            blend(0.25, [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            [0.25, 0.0, 0.75]
        );
    }
}
