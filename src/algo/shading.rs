//! Gouraud and Phong shading, §1.7: light the vertices and interpolate the colour, or
//! interpolate the normal and light every fragment.
//!
//! The mesh is a coarse sphere seen along −z (orthographic, the eye direction `e = (0, 0, 1)`
//! everywhere): rings of vertices on the visible hemisphere, each vertex's normal the sphere's
//! true normal there. The light is directional, `l` a unit vector toward it.
//!
//! Lighting (§2.5, Phong's model with white light): `ambient + diffuse + specular` with
//! `ambient = ka·m`, `diffuse = kd·⌊n·l⌋₊·m`, `specular = ks·⌊r·e⌋₊^s` where
//! `r = 2(n·l)n − l` (and no specular where `n·l ≤ 0`), each channel clamped to `[0, 1]`.
//!
//! - Gouraud shading lights only the vertices; inside a triangle the colour is a blend of its
//!   three corners, so a highlight that falls between vertices is lost.
//! - Phong shading interpolates the normal. A blend of unit vectors is shorter than one, so it
//!   is renormalised before lighting (ERRATA 20); without that, the middle of each triangle
//!   comes out darker.
//!
//! Under an orthographic view screen-space interpolation is exact; with perspective the normal
//! (and position) would be interpolated hyperbolically (§1.6.1).

use glam::DVec3;

use super::triangle::fragments_of_rows;
use super::{PVec, Screen};
use crate::trace::{Clamp, Fragment, PushSome, Recorder, Value, Var};

/// A material and light, the inputs of the lighting model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// Unit vector toward the (directional) light.
    pub light: DVec3,
    /// The surface colour `m`.
    pub colour: [f64; 3],
    /// Ambient weight.
    pub ka: f64,
    /// Diffuse weight.
    pub kd: f64,
    /// Specular weight.
    pub ks: f64,
    /// Phong exponent `s`.
    pub shininess: f64,
}

/// The three terms and their sum at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lit {
    /// `n·l`.
    pub n_dot_l: f64,
    /// The mirror direction `r = 2(n·l)n − l`.
    pub r: DVec3,
    /// `r·e`.
    pub r_dot_e: f64,
    /// `ka·m`.
    pub ambient: [f64; 3],
    /// `kd·⌊n·l⌋₊·m`.
    pub diffuse: [f64; 3],
    /// `ks·⌊r·e⌋₊^s`, the same in every channel (white light).
    pub specular: f64,
    /// The sum, clamped to `[0, 1]`.
    pub colour: [f64; 3],
    /// The sum before the clamp.
    pub sum: [f64; 3],
}

/// The eye direction: the view is orthographic along −z.
pub const EYE: DVec3 = DVec3::Z;

impl Lighting {
    /// Lights a point with unit normal `n`.
    pub fn at(&self, n: DVec3) -> Lit {
        let l = self.light;
        let n_dot_l = n.dot(l);
        let r = 2.0 * n_dot_l * n - l;
        let r_dot_e = r.dot(EYE);
        let m = self.colour;
        let ambient = m.map(|c| self.ka * c);
        let diffuse = m.map(|c| self.kd * n_dot_l.max(0.0) * c);
        let specular = if n_dot_l > 0.0 {
            self.ks * r_dot_e.max(0.0).powf(self.shininess)
        } else {
            0.0
        };
        let sum: [f64; 3] = std::array::from_fn(|k| ambient[k] + diffuse[k] + specular);
        Lit {
            colour: sum.map(|v| v.clamp(0.0, 1.0)),
            sum,
            n_dot_l,
            r,
            r_dot_e,
            ambient,
            diffuse,
            specular,
        }
    }
}

/// A vertex of the mesh: where it lands on the screen and its normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vertex {
    /// Device coordinates.
    pub at: [f64; 2],
    /// Unit normal.
    pub n: DVec3,
}

/// `v` on the fixed-point grid of 2⁻²⁰ pixel the mesh's vertices sit on. Hardware rasterizers
/// keep vertices in fixed point (commonly 1/256 pixel) so that the same shape decides the same
/// way wherever it is drawn; here an offset from the centre on the grid, added to a centre that
/// is a multiple of ½, is exact, so two meshes whole pixels apart are exact translations and
/// cover the same pixels (and a vertex trigonometry puts at 10 + 1e-15 sits at 10).
fn on_grid(v: f64) -> f64 {
    const STEPS: f64 = 1_048_576.0; // 2²⁰
    (v * STEPS).round() / STEPS
}

/// The visible hemisphere of a sphere of `radius` around device point `centre`: `rings`
/// rings of `segments` vertices around the one facing the eye, as triangles, the vertices
/// [`on_grid`] relative to the centre.
pub fn sphere_mesh(
    centre: [f64; 2],
    radius: f64,
    rings: usize,
    segments: usize,
) -> Vec<[Vertex; 3]> {
    let rings = rings.clamp(1, 16);
    let segments = segments.clamp(3, 64);
    let vertex = |ring: usize, seg: usize| {
        let theta = std::f64::consts::FRAC_PI_2 * ring as f64 / rings as f64;
        let phi = std::f64::consts::TAU * seg as f64 / segments as f64;
        let n = DVec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        );
        Vertex {
            at: [
                centre[0] + on_grid(radius * n.x),
                centre[1] + on_grid(radius * n.y),
            ],
            n,
        }
    };
    let mut tris = Vec::with_capacity(segments * (2 * rings - 1));
    for s in 0..segments {
        let t = (s + 1) % segments;
        tris.push([vertex(0, 0), vertex(1, s), vertex(1, t)]);
        for ring in 1..rings {
            let (a, b) = (vertex(ring, s), vertex(ring, t));
            let (c, d) = (vertex(ring + 1, s), vertex(ring + 1, t));
            tris.push([a, c, d]);
            tris.push([a, d, b]);
        }
    }
    tris
}

fn lit_vars(v: &mut Vec<Var>, lit: &Lit) {
    v.push(("n·l", Value::Num(lit.n_dot_l)));
    v.push(("r = 2(n·l)n − l", Value::dvec3(lit.r)));
    v.push(("r·e", Value::Num(lit.r_dot_e)));
    v.push(("ambient", Value::rgb(lit.ambient)));
    v.push(("diffuse", Value::rgb(lit.diffuse)));
    v.push(("specular", Value::Num(lit.specular)));
    v.push(("colour", Value::rgb(lit.colour)));
    v.push_some(
        "colour by the formula",
        Clamp::rgb("colour", lit.sum),
        Value::clamped,
    );
}

fn plot<R: Recorder>(rec: &mut R, x: i64, y: i64, c: [f64; 3]) {
    rec.plot(Fragment {
        x,
        y,
        rgba: [c[0], c[1], c[2], 1.0],
    });
}

/// Gouraud shading of `mesh`: lines 1–2.
pub fn gouraud<R: Recorder>(mesh: &[[Vertex; 3]], light: &Lighting, screen: Screen, rec: &mut R) {
    for (t, tri) in mesh.iter().enumerate() {
        if rec.is_full() {
            return;
        }
        let mut corners = [PVec([0.0; 5]); 3];
        for (k, v) in tri.iter().enumerate() {
            let lit = light.at(v.n);
            rec.step(1, || {
                let mut vars: Vec<Var> = vec![
                    ("shading", Value::Text("Gouraud")),
                    ("triangle", Value::Int(t as i64)),
                    (
                        "vertex",
                        Value::Vector {
                            labels: &["x", "y"],
                            values: v.at.into(),
                        },
                    ),
                    ("n", Value::dvec3(v.n)),
                    ("l", Value::dvec3(light.light)),
                    ("e", Value::dvec3(EYE)),
                ];
                lit_vars(&mut vars, &lit);
                vars
            });
            let c = lit.colour;
            corners[k] = PVec([v.at[0], v.at[1], c[0], c[1], c[2]]);
        }
        for (x, y, q) in fragments_of_rows(corners, screen, |y| rec.wants_row(y)) {
            if rec.is_full() {
                return;
            }
            if !rec.wants(x, y) {
                // A part of the full view: each pixel is its fragment's alone.
                continue;
            }
            let c = [q[2], q[3], q[4]].map(|v| v.clamp(0.0, 1.0));
            rec.step(2, || {
                vec![
                    ("shading", Value::Text("Gouraud")),
                    ("triangle", Value::Int(t as i64)),
                    ("pixel", Value::Pixel(x, y)),
                    ("colour (interpolated)", Value::rgb(c)),
                ]
            });
            plot(rec, x, y, c);
        }
    }
}

/// Phong shading of `mesh`: lines 3–5. With `renormalise` off the interpolated normal is lit
/// as it is, to show why it must not be.
pub fn phong<R: Recorder>(
    mesh: &[[Vertex; 3]],
    light: &Lighting,
    renormalise: bool,
    screen: Screen,
    rec: &mut R,
) {
    for (t, tri) in mesh.iter().enumerate() {
        let corners = tri.map(|v| PVec([v.at[0], v.at[1], v.n.x, v.n.y, v.n.z]));
        for (x, y, q) in fragments_of_rows(corners, screen, |y| rec.wants_row(y)) {
            if rec.is_full() {
                return;
            }
            if !rec.wants(x, y) {
                continue;
            }
            let raw = DVec3::new(q[2], q[3], q[4]);
            let len = raw.length();
            let n = if renormalise && len > 0.0 {
                raw / len
            } else {
                raw
            };
            let head = |v: &mut Vec<Var>| {
                v.push(("shading", Value::Text("Phong")));
                v.push(("triangle", Value::Int(t as i64)));
                v.push(("pixel", Value::Pixel(x, y)));
                v.push(("n (interpolated)", Value::dvec3(raw)));
                v.push(("|n|", Value::Num(len)));
                v.push(("n", Value::dvec3(n)));
            };
            // Lines 4 and 5 light the fragment: its head, then the light and eye directions.
            let lighting = |v: &mut Vec<Var>| {
                head(v);
                v.push(("l", Value::dvec3(light.light)));
                v.push(("e", Value::dvec3(EYE)));
            };
            rec.step(3, || {
                let mut v = Vec::with_capacity(16);
                head(&mut v);
                v
            });
            let lit = light.at(n);
            rec.step(4, || {
                let mut v = Vec::with_capacity(16);
                lighting(&mut v);
                v.push(("n·l", Value::Num(lit.n_dot_l)));
                v.push(("r = 2(n·l)n − l", Value::dvec3(lit.r)));
                v
            });
            rec.step(5, || {
                let mut v = Vec::with_capacity(16);
                lighting(&mut v);
                lit_vars(&mut v, &lit);
                v
            });
            plot(rec, x, y, lit.colour);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::triangle::fragments;

    #[test]
    fn lighting_by_hand() {
        let l = Lighting {
            light: DVec3::Z,
            colour: [0.5, 0.25, 1.0],
            ka: 0.2,
            kd: 0.5,
            ks: 0.25,
            shininess: 8.0,
        };
        // n = l = e: full diffuse, r = e so the highlight peaks.
        let lit = l.at(DVec3::Z);
        assert_eq!(lit.n_dot_l, 1.0);
        assert_eq!(lit.r, DVec3::Z);
        assert_eq!(lit.specular, 0.25);
        assert_eq!(
            lit.colour,
            [0.1 + 0.25 + 0.25, 0.05 + 0.125 + 0.25, 0.2 + 0.5 + 0.25]
        );
        // A normal at 60° from the light: n·l = ½, r = 2·½·n − l is 60° the other way.
        let n = DVec3::new(3.0_f64.sqrt() / 2.0, 0.0, 0.5);
        let lit = l.at(n);
        assert!((lit.n_dot_l - 0.5).abs() < 1e-12);
        assert!(
            (lit.r_dot_e - (-0.5)).abs() < 1e-12,
            "r points away from the eye"
        );
        assert_eq!(lit.specular, 0.0);
        // Facing away: ambient only.
        let lit = l.at(-DVec3::Z);
        assert_eq!(lit.colour, [0.1, 0.05, 0.2]);
    }

    #[test]
    fn the_mesh_covers_the_disc_without_overlap() {
        let mesh = sphere_mesh([20.0, 20.0], 15.0, 3, 8);
        assert_eq!(mesh.len(), 8 * 5);
        let screen = Screen::new(40, 40);
        let mut seen = std::collections::HashSet::new();
        for tri in &mesh {
            for (x, y, _) in fragments(tri.map(|v| PVec([v.at[0], v.at[1]])), screen) {
                assert!(seen.insert((x, y)), "({x}, {y}) covered twice");
            }
        }
        assert!(seen.contains(&(20, 20)) && !seen.contains(&(20, 36)));
        for v in mesh.iter().flatten() {
            assert!((v.n.length() - 1.0).abs() < 1e-12);
        }
    }
}
