//! Texture mapping, §1.7: texture coordinates interpolated to each fragment, the texel looked
//! up, mip-mapping, procedural textures and bump mapping.
//!
//! - The quad's corners carry `(x, y, w, u, v)`. Each fragment gets
//!   `p′ = (x, y, 1/w, u/w, v/w)` from Algorithm 1.2 and recovers `u = (u/w) ÷ (1/w)` (§1.6.1).
//!   [`Interp::Linear`] interpolates `u, v` themselves, which bends straight texture lines.
//! - Texture coordinates repeat; texel `(⌊u·T⌋ mod T, ⌊v·T⌋ mod T)` for a `T × T` image
//!   ([`Filter::Nearest`]), or a blend of the four texel centres around `(u·T − ½, v·T − ½)`
//!   ([`Filter::Bilinear`]).
//! - Mip-mapping ([`Filter::Mipmap`]): level `k` is the image averaged down to `T/2ᵏ`. The level
//!   comes from how many texels one pixel step spans, `ρ = T·max(|(∂u/∂x, ∂v/∂x)|,
//!   |(∂u/∂y, ∂v/∂y)|)`, as `λ = log₂ ρ`; the two levels either side of `λ` are sampled
//!   bilinearly and blended. The derivatives are those of the *recovered* `u, v` (ERRATA 20),
//!   found exactly from the planes of `1/w`, `u/w` and `v/w`: `∂u/∂x = (∂(u/w)/∂x − u·∂(1/w)/∂x)
//!   ÷ (1/w)`. The entries of `dp` are derivatives of `u/w`, not of `u`.
//! - Procedural textures compute the colour from `u, v` by a formula: no texels, no mip levels
//!   (and so no filtering: they alias where the image's mip-map would not).
//! - Bump mapping offsets the normal by the slope of a height field `h(u, v)`. It changes only
//!   the lighting of each fragment, so it shows under Phong shading and not at all under
//!   Gouraud shading, which lights the four corners with the flat normal.

use glam::DVec3;

use super::triangle::fragments;
use super::{PVec, Screen};
use crate::trace::{Fragment, Recorder, Value, Vars};

/// A corner of the quad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexVertex {
    /// Device coordinates.
    pub at: [f64; 2],
    /// The homogeneous `w` (distance from the eye), > 0.
    pub w: f64,
    /// Texture coordinates.
    pub uv: [f64; 2],
}

/// How `u, v` are interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interp {
    /// Hyperbolically: `u/w`, `v/w`, `1/w`, divided back (right).
    Perspective,
    /// Linearly on the screen (wrong under perspective).
    Linear,
}

/// How the image texture is sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// The texel the point falls in.
    Nearest,
    /// The four nearest texel centres, blended.
    Bilinear,
    /// Bilinear in the two mip levels around `λ`, blended.
    Mipmap,
}

/// Where the colour comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// The checkerboard image (with its mip levels).
    CheckerImage,
    /// The value-noise image (with its mip levels).
    NoiseImage,
    /// A checkerboard computed from `u, v`.
    CheckerFunction,
    /// Value noise computed from `u, v`.
    NoiseFunction,
}

/// Lighting with a bump map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bump {
    /// No lighting: the texture colour as it is.
    Off,
    /// Per-fragment lighting with the offset normal.
    Phong,
    /// Per-corner lighting with the flat normal, interpolated: the bumps cannot show.
    Gouraud,
}

/// The texture image's side, in texels.
pub const SIDE: usize = 16;

/// A square RGB image and its mip levels, level 0 first.
#[derive(Clone, Debug, PartialEq)]
pub struct MipChain {
    /// Each level's side and texels, row-major, row 0 at v = 0.
    pub levels: Vec<(usize, Vec<[f64; 3]>)>,
}

fn hash(x: i64, y: i64) -> f64 {
    let mut h = (x as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (y as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    h ^= h >> 29;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 32;
    (h >> 11) as f64 / (1u64 << 53) as f64
}

const LIGHT_CHECK: [f64; 3] = [0.95, 0.9, 0.75];
const DARK_CHECK: [f64; 3] = [0.2, 0.35, 0.6];

/// The checkerboard's colour at `(u, v)`: 4 × 4 checks per unit square.
pub fn checker(u: f64, v: f64) -> [f64; 3] {
    let (a, b) = ((u * 4.0).floor() as i64, (v * 4.0).floor() as i64);
    if (a + b).rem_euclid(2) == 0 {
        LIGHT_CHECK
    } else {
        DARK_CHECK
    }
}

/// Value noise at `(u, v)`: random values on an 8 × 8 lattice per unit square, repeating,
/// blended smoothly.
pub fn noise(u: f64, v: f64) -> [f64; 3] {
    let (x, y) = (u * 8.0, v * 8.0);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let s = |t: f64| t * t * (3.0 - 2.0 * t);
    let at = |i: f64, j: f64| hash((i as i64).rem_euclid(8), (j as i64).rem_euclid(8));
    let top = at(x0, y0) + (at(x0 + 1.0, y0) - at(x0, y0)) * s(fx);
    let bottom = at(x0, y0 + 1.0) + (at(x0 + 1.0, y0 + 1.0) - at(x0, y0 + 1.0)) * s(fx);
    let n = top + (bottom - top) * s(fy);
    [0.3 + 0.6 * n, 0.25 + 0.5 * n, 0.15 + 0.3 * n]
}

impl MipChain {
    /// The image of `f` sampled at texel centres, and its levels averaged 2 × 2.
    pub fn of(f: fn(f64, f64) -> [f64; 3]) -> Self {
        let base: Vec<[f64; 3]> = (0..SIDE * SIDE)
            .map(|k| {
                let (i, j) = (k % SIDE, k / SIDE);
                f(
                    (i as f64 + 0.5) / SIDE as f64,
                    (j as f64 + 0.5) / SIDE as f64,
                )
            })
            .collect();
        let mut levels = vec![(SIDE, base)];
        while levels.last().is_some_and(|(s, _)| *s > 1) {
            let (side, prev) = levels.last().cloned().unwrap_or((1, Vec::new()));
            let half = side / 2;
            let next = (0..half * half)
                .map(|k| {
                    let (i, j) = (2 * (k % half), 2 * (k / half));
                    let px = |a: usize, b: usize| prev[b * side + a];
                    std::array::from_fn(|c| {
                        (px(i, j)[c] + px(i + 1, j)[c] + px(i, j + 1)[c] + px(i + 1, j + 1)[c])
                            / 4.0
                    })
                })
                .collect();
            levels.push((half, next));
        }
        Self { levels }
    }

    /// Texel `(i, j)` of `level`, coordinates wrapping.
    pub fn texel(&self, level: usize, i: i64, j: i64) -> [f64; 3] {
        let (side, texels) = &self.levels[level.min(self.levels.len() - 1)];
        let s = *side as i64;
        texels[(j.rem_euclid(s) * s + i.rem_euclid(s)) as usize]
    }

    /// Texel `(i, j)` of `level` wrapped into the level's `side × side`: the index the
    /// texel is stored at, each coordinate in `[0, side)`.
    pub fn wrap(&self, level: usize, i: i64, j: i64) -> [i64; 2] {
        let s = self.levels[level.min(self.levels.len() - 1)].0 as i64;
        [i.rem_euclid(s), j.rem_euclid(s)]
    }

    /// The texel `(u, v)` falls in at `level` (wrapped into the level), and its colour.
    pub fn nearest(&self, level: usize, u: f64, v: f64) -> ([i64; 2], [f64; 3]) {
        let side = self.levels[level.min(self.levels.len() - 1)].0 as f64;
        let (i, j) = ((u * side).floor() as i64, (v * side).floor() as i64);
        (self.wrap(level, i, j), self.texel(level, i, j))
    }

    /// The bilinear blend at `(u, v)` of `level`: the lower-left texel of the four (wrapped
    /// into the level), and the colour.
    pub fn bilinear(&self, level: usize, u: f64, v: f64) -> ([i64; 2], [f64; 3]) {
        let taps = self.bilinear_taps(level, u, v);
        (taps.texels[0], taps.rgb)
    }

    /// The bilinear blend at `(u, v)` of `level`, with the four texels it reads and their
    /// weights.
    pub fn bilinear_taps(&self, level: usize, u: f64, v: f64) -> Taps {
        let side = self.levels[level.min(self.levels.len() - 1)].0 as f64;
        let (x, y) = (u * side - 0.5, v * side - 0.5);
        let (i, j) = (x.floor(), y.floor());
        let (fx, fy) = (x - i, y - j);
        let (i, j) = (i as i64, j as i64);
        let t = |a, b| self.texel(level, a, b);
        let rgb = std::array::from_fn(|k| {
            let bottom = t(i, j)[k] * (1.0 - fx) + t(i + 1, j)[k] * fx;
            let top = t(i, j + 1)[k] * (1.0 - fx) + t(i + 1, j + 1)[k] * fx;
            bottom * (1.0 - fy) + top * fy
        });
        Taps {
            texels: [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                .map(|(a, b)| self.wrap(level, a, b)),
            weights: [
                (1.0 - fx) * (1.0 - fy),
                fx * (1.0 - fy),
                (1.0 - fx) * fy,
                fx * fy,
            ],
            rgb,
        }
    }
}

/// What a bilinear lookup reads: four texels of one level and how much of each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Taps {
    /// The texels, wrapped into the level: `(i, j)`, `(i + 1, j)`, `(i, j + 1)`,
    /// `(i + 1, j + 1)` around the lookup point.
    pub texels: [[i64; 2]; 4],
    /// Their weights, in the same order (they sum to 1).
    pub weights: [f64; 4],
    /// The blend (computed as two lerps along u, then one along v).
    pub rgb: [f64; 3],
}

/// The names of the texels read at level `k` (`16 >> k` texels a side).
pub const LEVEL_TEXELS: [&str; 5] = [
    "level 0 (16×16) texels",
    "level 1 (8×8) texels",
    "level 2 (4×4) texels",
    "level 3 (2×2) texels",
    "level 4 (1×1) texels",
];

/// The names of the weights of the texels read at level `k`.
pub const LEVEL_WEIGHTS: [&str; 5] = [
    "level 0 weights",
    "level 1 weights",
    "level 2 weights",
    "level 3 weights",
    "level 4 weights",
];

/// The name of the one texel `filter = nearest` reads (always at level 0).
pub const NEAREST_TEXEL: &str = "level 0 (16×16) texel";

/// The names of mip-mapping's blend of levels `k` and `k + 1` (`1 − frac λ`, `frac λ`), and
/// last of level 4 alone (λ at the top, 1).
pub const LEVEL_BLEND: [&str; 5] = [
    "weights of levels 0, 1",
    "weights of levels 1, 2",
    "weights of levels 2, 3",
    "weights of levels 3, 4",
    "weight of level 4",
];

const _: () = assert!(
    SIDE == 16,
    "the level names above spell out a 16 × 16 image's sizes"
);

/// The bump map's height at `(u, v)` and its slope `(∂h/∂u, ∂h/∂v)`: 2 × 2 round bumps per unit.
pub fn bump(u: f64, v: f64) -> (f64, [f64; 2]) {
    use std::f64::consts::TAU;
    let k = 2.0 * TAU;
    let (su, cu) = (k * u).sin_cos();
    let (sv, cv) = (k * v).sin_cos();
    (0.5 * su * sv, [0.5 * k * cu * sv, 0.5 * k * su * cv])
}

/// How strongly the bumps tilt the normal.
pub const BUMP_SCALE: f64 = 0.08;

/// The light direction for bump mapping.
pub fn light() -> DVec3 {
    DVec3::new(-0.5, 0.6, 0.62).normalize()
}

/// Diffuse lighting of colour `c` with normal `n`: `c·(0.25 + 0.75·⌊n·l⌋₊)`.
pub fn lit(c: [f64; 3], n: DVec3) -> ([f64; 3], f64) {
    let d = n.dot(light()).max(0.0);
    (c.map(|v| (v * (0.25 + 0.75 * d)).clamp(0.0, 1.0)), d)
}

/// The fragment's level of detail `λ = log₂ ρ` and `ρ`, from the recovered `u, v`'s
/// derivatives.
pub fn level_of_detail(du: [f64; 2], dv: [f64; 2]) -> (f64, f64) {
    let side = SIDE as f64;
    let rho = side * du[0].hypot(dv[0]).max(du[1].hypot(dv[1]));
    (rho, rho.log2())
}

/// The gradient `(∂/∂x, ∂/∂y)` of the plane through three `(x, y, value)` points.
fn gradient(p: [[f64; 3]; 3]) -> [f64; 2] {
    let (a, b, c) = (p[0], p[1], p[2]);
    let (e1, e2) = (
        [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
    );
    let det = e1[0] * e2[1] - e1[1] * e2[0];
    if det == 0.0 {
        return [0.0, 0.0];
    }
    [
        (e1[2] * e2[1] - e2[2] * e1[1]) / det,
        (e2[2] * e1[0] - e1[2] * e2[0]) / det,
    ]
}

/// Everything the texture lesson chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Interpolation.
    pub interp: Interp,
    /// Image filtering.
    pub filter: Filter,
    /// The colour's source.
    pub source: Source,
    /// Colour the fragments by mip level instead.
    pub overlay: bool,
    /// Bump-mapped lighting.
    pub bump: Bump,
}

/// The overlay colour of mip level `k` (Okabe–Ito, level 0 first).
pub const LEVEL_RGB: [[f64; 3]; 5] = {
    use super::okabe_ito::{BLUE, BLUISH_GREEN, ORANGE, VERMILLION, YELLOW};
    [VERMILLION, ORANGE, YELLOW, BLUISH_GREEN, BLUE]
};

const P_LABELS: &[&str] = &["x", "y", "1/w", "u/w", "v/w"];
const UV: &[&str] = &["∂/∂x", "∂/∂y"];

/// Textures the quad `corners` (in order around it) by `opt` on `screen`.
pub fn texture<R: Recorder>(corners: [TexVertex; 4], opt: Options, screen: Screen, rec: &mut R) {
    let chain = match opt.source {
        Source::NoiseImage => MipChain::of(noise),
        _ => MipChain::of(checker),
    };
    let image = matches!(opt.source, Source::CheckerImage | Source::NoiseImage);
    // Gouraud: the corners' lighting with the flat normal, the same at all four.
    let (_, flat) = lit([1.0; 3], DVec3::Z);
    for tri in [[0, 1, 2], [0, 2, 3]] {
        let p = tri.map(|k| {
            let c = corners[k];
            let w = if opt.interp == Interp::Perspective {
                c.w
            } else {
                1.0
            };
            PVec([c.at[0], c.at[1], 1.0 / w, c.uv[0] / w, c.uv[1] / w])
        });
        let grad = |k: usize| gradient(p.map(|q| [q[0], q[1], q[k]]));
        let (g_b, g_u, g_v) = (grad(2), grad(3), grad(4));
        for (x, y, q) in fragments(p, screen) {
            if rec.is_full() {
                return;
            }
            if !rec.wants(x, y) {
                continue;
            }
            // Built only for a recorder that keeps steps: the full view's pixels allocate nothing.
            let mut vars = Vars::new(rec);
            vars.add("pixel", || Value::Pixel(x, y));
            vars.add("p′", || Value::Vector {
                labels: P_LABELS,
                values: q.0.into(),
            });
            rec.step(1, || vars.get());
            let b = q[2];
            let (u, v) = (q[3] / b, q[4] / b);
            vars.add("u", || Value::Num(u));
            vars.add("v", || Value::Num(v));
            rec.step(2, || vars.get());
            let du = [(g_u[0] - u * g_b[0]) / b, (g_u[1] - u * g_b[1]) / b];
            let dv = [(g_v[0] - v * g_b[0]) / b, (g_v[1] - v * g_b[1]) / b];
            let (rho, lambda) = level_of_detail(du, dv);
            let top = (chain.levels.len() - 1) as f64;
            let lambda_c = if lambda.is_finite() {
                lambda.clamp(0.0, top)
            } else {
                0.0
            };
            vars.add("∂u", || Value::Vector {
                labels: UV,
                values: du.into(),
            });
            vars.add("∂v", || Value::Vector {
                labels: UV,
                values: dv.into(),
            });
            vars.add("ρ (texels per pixel)", || Value::Num(rho));
            vars.add("λ = log₂ ρ", || Value::Num(lambda));
            rec.step(3, || vars.get());

            // The texels read, wrapped into their level, with their weights: what the
            // lesson's panel outlines.
            let taps = |vars: &mut Vars, level: usize, t: &Taps| {
                vars.add(LEVEL_TEXELS[level], || {
                    Value::Pixels(t.texels.iter().map(|p| (p[0], p[1])).collect())
                });
                vars.add(LEVEL_WEIGHTS[level], || Value::Numbers(t.weights.to_vec()));
            };
            let colour = if !image {
                if opt.source == Source::NoiseFunction {
                    noise(u, v)
                } else {
                    checker(u, v)
                }
            } else {
                match opt.filter {
                    Filter::Nearest => {
                        let (t, c) = chain.nearest(0, u, v);
                        vars.add(NEAREST_TEXEL, || Value::Pixel(t[0], t[1]));
                        c
                    }
                    Filter::Bilinear => {
                        let t = chain.bilinear_taps(0, u, v);
                        taps(&mut vars, 0, &t);
                        t.rgb
                    }
                    Filter::Mipmap => {
                        let lo = lambda_c.floor() as usize;
                        let hi = (lo + 1).min(top as usize);
                        let f = lambda_c - lo as f64;
                        let ta = chain.bilinear_taps(lo, u, v);
                        let tb = chain.bilinear_taps(hi, u, v);
                        let (a, c2) = (ta.rgb, tb.rgb);
                        taps(&mut vars, lo, &ta);
                        if hi != lo {
                            taps(&mut vars, hi, &tb);
                            vars.add(LEVEL_BLEND[lo], || Value::Numbers(vec![1.0 - f, f]));
                        } else {
                            // At the top level: f = 0, the same level twice.
                            vars.add(LEVEL_BLEND[4], || Value::Numbers(vec![1.0]));
                        }
                        std::array::from_fn(|k| a[k] * (1.0 - f) + c2[k] * f)
                    }
                }
            };
            vars.add("texture colour", || Value::rgb(colour));
            rec.step(4, || vars.get());

            let shaded = match opt.bump {
                Bump::Off => colour,
                Bump::Gouraud => {
                    vars.add("n·l (corners, flat normal)", || Value::Num(flat));
                    colour.map(|c| (c * (0.25 + 0.75 * flat)).clamp(0.0, 1.0))
                }
                Bump::Phong => {
                    let (h, slope) = bump(u, v);
                    let n =
                        DVec3::new(-BUMP_SCALE * slope[0], -BUMP_SCALE * slope[1], 1.0).normalize();
                    let (c, d) = lit(colour, n);
                    vars.add("h(u, v)", || Value::Num(h));
                    vars.add("n (bumped)", || Value::xyz(n.to_array()));
                    vars.add("n·l", || Value::Num(d));
                    c
                }
            };
            let shown = if opt.overlay && image && opt.filter == Filter::Mipmap {
                LEVEL_RGB[(lambda_c.round() as usize).min(LEVEL_RGB.len() - 1)]
            } else {
                shaded
            };
            vars.add("colour", || Value::rgb(shown));
            rec.step(5, || vars.get());
            rec.plot(Fragment {
                x,
                y,
                rgba: [shown[0], shown[1], shown[2], 1.0],
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mip_chain_averages_down_to_one_texel() {
        let chain = MipChain::of(checker);
        let sides: Vec<usize> = chain.levels.iter().map(|l| l.0).collect();
        assert_eq!(sides, [16, 8, 4, 2, 1]);
        // Checks of 4 texels average to themselves down to level 2 and to grey below.
        assert_eq!(chain.texel(2, 0, 0), LIGHT_CHECK);
        let grey: [f64; 3] = std::array::from_fn(|k| (LIGHT_CHECK[k] + DARK_CHECK[k]) / 2.0);
        let top = chain.texel(4, 0, 0);
        assert!((0..3).all(|k| (top[k] - grey[k]).abs() < 1e-12));
    }

    #[test]
    fn bilinear_at_a_texel_centre_is_that_texel() {
        let chain = MipChain::of(noise);
        for (i, j) in [(0, 0), (5, 9), (15, 15)] {
            let (u, v) = ((i as f64 + 0.5) / 16.0, (j as f64 + 0.5) / 16.0);
            let (_, c) = chain.bilinear(0, u, v);
            let t = chain.texel(0, i, j);
            assert!((0..3).all(|k| (c[k] - t[k]).abs() < 1e-12));
            assert_eq!(chain.nearest(0, u, v).0, [i, j]);
        }
    }

    #[test]
    fn the_plane_gradient_by_hand() {
        // value = 2x − 3y + 1
        let f = |x: f64, y: f64| [x, y, 2.0 * x - 3.0 * y + 1.0];
        assert_eq!(
            gradient([f(0.0, 0.0), f(4.0, 1.0), f(1.0, 5.0)]),
            [2.0, -3.0]
        );
    }
}
