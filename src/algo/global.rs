//! Global illumination, §2.6.4: the light a diffuse point gets from the rest of the scene,
//! estimated with secondary rays whose directions follow the diffuse model (§2.5.2).
//!
//! A Lambertian point `p` of albedo `ρ` sends toward the eye `L(p) = ρ/π ∫ L_in(ω) cos θ dω`
//! over the hemisphere around its normal `n`. The point light gives the direct part,
//! `ρ/π · I cos θ_l / d²` (zero when the shadow ray is blocked); the rest, the light arriving
//! from every other surface, is the integral estimated here by Monte Carlo:
//!
//! - `Cosine` draws `ω` with density `cos θ / π`, the diffuse model's own shape: a uniform
//!   point `(x, y)` of the unit disc lifted onto the hemisphere, `ω = x t + y b + √(1 − x² −
//!   y²) n` (Malley's method). Each sample then weighs exactly `ρ`: the estimate is `ρ` times
//!   the mean of the light the rays bring back.
//! - `Uniform` draws `ω` uniformly over the hemisphere (density `1 / 2π`); each sample weighs
//!   `2ρ cos θ`. Same mean, more noise: rays near the horizon count for little.
//!
//! Random numbers are a fixed hash of (pixel, sample, bounce, seed), so traces repeat exactly.

use glam::DVec3;

use super::hash01;
use super::rays::Ray;
use super::raytrace::{Hit, Material, Scene, EPSILON};

/// The point light's intensity `I` (radiant intensity, the same in every direction).
pub const INTENSITY: f64 = 40.0;

/// How the secondary directions are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Distribution {
    /// Density `cos θ / π`, as Lambert's law weighs them.
    Cosine,
    /// Density `1 / 2π`, every direction alike.
    Uniform,
}

/// A surface point seen along a ray: where, the normal facing the ray, and its albedo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// The hit.
    pub hit: Hit,
    /// The object's name.
    pub object: &'static str,
    /// The unit normal on the side the ray came from.
    pub n: DVec3,
    /// The albedo `ρ`.
    pub albedo: [f64; 3],
}

/// The nearest surface along `ray`, if any.
pub fn surface(scene: &Scene, ray: Ray) -> Option<Surface> {
    let hit = scene.nearest(ray)?;
    let obj = &scene.objects[hit.object];
    let n = if hit.normal.dot(ray.dir) > 0.0 {
        -hit.normal
    } else {
        hit.normal
    };
    let albedo = match obj.material {
        Material::Diffuse(c) => c,
        Material::Checker => {
            super::raytrace::checker(hit.point, [0.75, 0.75, 0.7], [0.25, 0.25, 0.3])
        }
        // This estimator treats every surface as diffuse; mirrors and glass are grey here.
        Material::Mirror | Material::Glass(_) => [0.7, 0.7, 0.7],
    };
    Some(Surface {
        hit,
        object: obj.name,
        n,
        albedo,
    })
}

/// The direct light at `s`: `ρ/π · I cos θ_l / d²`, and whether the shadow ray was blocked.
pub fn direct(scene: &Scene, s: &Surface) -> ([f64; 3], bool) {
    let to_light = scene.light - s.hit.point;
    let d2 = to_light.length_squared();
    let l = to_light / d2.sqrt();
    let cos = s.n.dot(l);
    if !(cos > 0.0 && d2 > 0.0) {
        return ([0.0; 3], false);
    }
    let shadow = Ray {
        origin: s.hit.point + EPSILON * s.n,
        dir: l,
    };
    let blocked = scene
        .nearest(shadow)
        .is_some_and(|b| b.t * b.t < d2 * (1.0 - 1e-9));
    if blocked {
        return ([0.0; 3], true);
    }
    let k = INTENSITY * cos / d2 / std::f64::consts::PI;
    (s.albedo.map(|a| a * k), false)
}

/// The tangent plane's axes `(t, b)` at a point with normal `n`, turned as the room's camera
/// (looking along +z, y up, so world −x is the image's right) sees them: `b` is the image's up
/// laid onto the plane (on a floor or a ceiling, away from the camera) and `t = b × n` the
/// image's right. So the hemisphere drawn as a disc with t to the right and b up is not
/// mirrored against the image: a ray toward the red left wall lands on the disc's left.
pub fn disc_axes(n: DVec3) -> (DVec3, DVec3) {
    let onto = |v: DVec3| v - v.dot(n) * n;
    let up = onto(DVec3::Y);
    let b = if up.length_squared() > 1e-6 {
        up.normalize()
    } else {
        onto(DVec3::Z).normalize_or(DVec3::Z)
    };
    (b.cross(n).normalize_or(DVec3::X), b)
}

/// A direction about `n` from two numbers in `[0, 1)`: its projection `(x, y)` onto the disc
/// of the tangent plane (along `t`, `b`: [`disc_axes`]), the unit direction, and the weight a
/// sample in it gets (times `ρ` and the light it brings back).
pub fn direction(n: DVec3, u: [f64; 2], dist: Distribution) -> ([f64; 2], DVec3, f64) {
    let phi = std::f64::consts::TAU * u[1];
    let (t, b) = disc_axes(n);
    let (r, cos) = match dist {
        Distribution::Cosine => (u[0].sqrt(), (1.0 - u[0]).max(0.0).sqrt()),
        Distribution::Uniform => ((1.0 - u[0] * u[0]).max(0.0).sqrt(), u[0]),
    };
    let (x, y) = (r * phi.cos(), r * phi.sin());
    let d = (x * t + y * b + cos * n).normalize_or(n);
    let weight = match dist {
        Distribution::Cosine => 1.0,
        Distribution::Uniform => 2.0 * cos,
    };
    ([x, y], d, weight)
}

/// One secondary ray from the point being estimated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The two random numbers.
    pub u: [f64; 2],
    /// The direction's projection onto the tangent disc.
    pub disc: [f64; 2],
    /// The ray.
    pub ray: Ray,
    /// What it hit.
    pub hit: Option<Surface>,
    /// The light it brings back, `L_i`.
    pub light: [f64; 3],
    /// Its contribution to the estimate: weight · ρ · `L_i`.
    pub value: [f64; 3],
}

/// What an estimate depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// How many bounces of indirect light (0: direct light only).
    pub bounces: u32,
    /// How directions are drawn.
    pub dist: Distribution,
    /// The seed.
    pub seed: i64,
}

/// The light leaving `s` back along the ray that found it: direct, plus `bounces` levels of
/// indirect light, each below the first by a single sample (a path). `key` makes the random
/// numbers of different pixels and samples differ.
pub fn outgoing(
    scene: &Scene,
    s: &Surface,
    bounces: u32,
    set: Settings,
    key: [i64; 2],
) -> [f64; 3] {
    let (mut out, _) = direct(scene, s);
    if bounces > 0 {
        let level = i64::from(set.bounces - bounces);
        let u = [
            hash01(key[0], key[1], 2 * level + 2, set.seed),
            hash01(key[0], key[1], 2 * level + 3, set.seed),
        ];
        let (_, d, w) = direction(s.n, u, set.dist);
        let ray = Ray {
            origin: s.hit.point + EPSILON * s.n,
            dir: d,
        };
        if let Some(next) = surface(scene, ray) {
            let back = outgoing(scene, &next, bounces - 1, set, key);
            for k in 0..3 {
                out[k] += w * s.albedo[k] * back[k];
            }
        }
    }
    out
}

/// The `count` secondary rays of the estimate at `s`, for pixel key `pixel`.
pub fn samples(scene: &Scene, s: &Surface, count: usize, set: Settings, pixel: i64) -> Vec<Sample> {
    (0..count as i64)
        .map(|i| {
            let u = [hash01(pixel, i, 0, set.seed), hash01(pixel, i, 1, set.seed)];
            let (disc, d, w) = direction(s.n, u, set.dist);
            let ray = Ray {
                origin: s.hit.point + EPSILON * s.n,
                dir: d,
            };
            let hit = surface(scene, ray);
            let light = hit.map_or(scene.sky, |h| {
                outgoing(scene, &h, set.bounces.saturating_sub(1), set, [pixel, i])
            });
            let value = std::array::from_fn(|k| w * s.albedo[k] * light[k]);
            Sample {
                u,
                disc,
                ray,
                hit,
                light,
                value,
            }
        })
        .collect()
}

/// The light leaving `s` toward the eye: direct plus the mean of `count` samples' values
/// (none when `bounces` is 0).
pub fn estimate(scene: &Scene, s: &Surface, count: usize, set: Settings, pixel: i64) -> [f64; 3] {
    let (mut c, _) = direct(scene, s);
    if set.bounces > 0 && count > 0 {
        let all = samples(scene, s, count, set, pixel);
        for (k, ck) in c.iter_mut().enumerate() {
            *ck += all.iter().map(|x| x.value[k]).sum::<f64>() / count as f64;
        }
    }
    c
}

/// The luminance of a linear colour (Rec. 709 weights).
pub fn luminance(c: [f64; 3]) -> f64 {
    0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
}

/// A linear colour as shown: clamped to `[0, 1]` and gamma-encoded (1 / 2.2), so that the
/// dim indirect light is visible.
pub fn display(c: [f64; 3]) -> [f64; 3] {
    c.map(|v| v.clamp(0.0, 1.0).powf(1.0 / 2.2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::raytrace::room_scene;

    fn floor_point() -> Surface {
        let scene = room_scene();
        let ray = Ray {
            origin: DVec3::new(-0.5, 2.0, 0.5),
            dir: DVec3::new(0.0, -1.0, 0.3),
        };
        let s = surface(&scene, ray).expect("the floor");
        assert_eq!(s.object, "floor");
        s
    }

    #[test]
    fn the_disc_is_turned_as_the_camera_sees_the_surface() {
        // The camera looks along +z with y up: the image's right is world −x.
        let right = DVec3::NEG_X;
        for (n, t, b) in [
            // Floor: right is −x, up (away from the camera) is +z.
            (DVec3::Y, right, DVec3::Z),
            // Back wall, facing the camera: right is −x, up is +y.
            (DVec3::NEG_Z, right, DVec3::Y),
            // The red left wall (x = 2, facing −x): along it to the right is deeper, +z.
            (DVec3::NEG_X, DVec3::Z, DVec3::Y),
            // The green right wall (x = −2, facing +x): to the right comes toward the camera.
            (DVec3::X, DVec3::NEG_Z, DVec3::Y),
        ] {
            let (got_t, got_b) = disc_axes(n);
            assert!((got_t - t).length() < 1e-12, "n {n}: t {got_t}, want {t}");
            assert!((got_b - b).length() < 1e-12, "n {n}: b {got_b}, want {b}");
            // Seen from outside (along −n), t right and b up: t × b points at the viewer.
            assert!((got_t.cross(got_b) - n).length() < 1e-12);
        }
        // Any normal gets unit, perpendicular axes.
        let n = DVec3::new(0.3, -0.5, 0.8).normalize();
        let (t, b) = disc_axes(n);
        assert!((t.length() - 1.0).abs() < 1e-12 && (b.length() - 1.0).abs() < 1e-12);
        assert!(t.dot(n).abs() < 1e-12 && b.dot(n).abs() < 1e-12 && t.dot(b).abs() < 1e-12);
    }

    #[test]
    fn directions_are_unit_above_the_surface_and_cosine_distributed() {
        let n = DVec3::new(0.3, -0.5, 0.8).normalize();
        for dist in [Distribution::Cosine, Distribution::Uniform] {
            let mut mean_cos = 0.0;
            let mut inside_half = 0;
            let m = 20_000;
            for i in 0..m {
                let u = [hash01(i, 0, 0, 9), hash01(i, 1, 0, 9)];
                let (disc, d, _) = direction(n, u, dist);
                assert!((d.length() - 1.0).abs() < 1e-12);
                assert!(d.dot(n) >= 0.0);
                // The disc point is the direction's own projection.
                let (t, b) = disc_axes(n);
                assert!((d.dot(t) - disc[0]).abs() < 1e-12 && (d.dot(b) - disc[1]).abs() < 1e-12);
                mean_cos += d.dot(n) / m as f64;
                inside_half += usize::from(disc[0].hypot(disc[1]) < 0.5);
            }
            // E[cos θ] is 2/3 under cos θ / π and 1/2 under 1 / 2π; the disc's inner half
            // radius holds a quarter of cosine samples (uniform in the disc) and
            // 1 − √(3/4) ≈ 0.134 of uniform ones.
            let (want_cos, want_half) = match dist {
                Distribution::Cosine => (2.0 / 3.0, 0.25),
                Distribution::Uniform => (0.5, 1.0 - 0.75_f64.sqrt()),
            };
            assert!((mean_cos - want_cos).abs() < 0.01, "{dist:?}: {mean_cos}");
            let frac = inside_half as f64 / m as f64;
            assert!((frac - want_half).abs() < 0.01, "{dist:?}: {frac}");
        }
    }

    #[test]
    fn direct_light_is_the_inverse_square_cosine_law() {
        let scene = room_scene();
        let s = floor_point();
        let (c, blocked) = direct(&scene, &s);
        assert!(!blocked);
        let v = scene.light - s.hit.point;
        let want =
            s.albedo[0] / std::f64::consts::PI * INTENSITY * v.normalize().y / v.length_squared();
        assert!((c[0] - want).abs() < 1e-12, "{} vs {want}", c[0]);
        // Under the block's overhang nothing: a point on the floor right behind the block.
        let hidden = surface(
            &scene,
            Ray {
                origin: DVec3::new(-0.8, 0.5, 3.5),
                dir: DVec3::new(0.0, -1.0, 0.0),
            },
        )
        .expect("floor");
        assert_eq!(direct(&scene, &hidden), ([0.0; 3], true));
    }

    /// The estimate against the hemisphere integral done by quadrature (midpoint rule in
    /// θ and φ), for one bounce: two independent ways to the same number.
    #[test]
    fn the_estimate_converges_to_the_hemisphere_integral() {
        let scene = room_scene();
        let s = floor_point();
        let (t, b) = s.n.any_orthonormal_pair();
        let (nt, np) = (300, 600);
        let mut integral = 0.0;
        for i in 0..nt {
            let th = (i as f64 + 0.5) / nt as f64 * std::f64::consts::FRAC_PI_2;
            for j in 0..np {
                let ph = (j as f64 + 0.5) / np as f64 * std::f64::consts::TAU;
                let d = th.sin() * (ph.cos() * t + ph.sin() * b) + th.cos() * s.n;
                let ray = Ray {
                    origin: s.hit.point + EPSILON * s.n,
                    dir: d,
                };
                let l = surface(&scene, ray).map_or(0.0, |h| direct(&scene, &h).0[1]);
                let dw = th.sin()
                    * (std::f64::consts::FRAC_PI_2 / nt as f64)
                    * (std::f64::consts::TAU / np as f64);
                integral += l * th.cos() * dw;
            }
        }
        let want = s.albedo[1] / std::f64::consts::PI * integral;
        for dist in [Distribution::Cosine, Distribution::Uniform] {
            let set = Settings {
                bounces: 1,
                dist,
                seed: 3,
            };
            let all = samples(&scene, &s, 40_000, set, 17);
            let v: Vec<f64> = all.iter().map(|x| x.value[1]).collect();
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len() - 1) as f64;
            let err = (var / v.len() as f64).sqrt();
            assert!(
                (mean - want).abs() < 4.0 * err + 2e-4,
                "{dist:?}: {mean} vs {want} (σ/√n = {err})"
            );
        }
    }

    /// Inside a sphere lit from its centre every point gets the same direct light, so every
    /// secondary ray brings back the same `L`: the cosine estimate is exact from one sample,
    /// the uniform one only on average.
    #[test]
    fn inside_a_lit_sphere_cosine_sampling_is_exact() {
        use crate::algo::raytrace::{Object, Shape};
        let r = 3.0;
        let scene = Scene {
            objects: vec![Object {
                name: "sphere",
                shape: Shape::Sphere { c: DVec3::ZERO, r },
                material: Material::Diffuse([0.5, 0.5, 0.5]),
            }],
            light: DVec3::ZERO,
            sky: [0.0; 3],
        };
        let s = surface(
            &scene,
            Ray {
                origin: DVec3::ZERO,
                dir: DVec3::new(0.2, -1.0, 0.4),
            },
        )
        .expect("the inside");
        let l = 0.5 / std::f64::consts::PI * INTENSITY / (r * r);
        assert!((direct(&scene, &s).0[0] - l).abs() < 1e-12);
        let want = 0.5 * l;
        let at = |dist| {
            let set = Settings {
                bounces: 1,
                dist,
                seed: 2,
            };
            samples(&scene, &s, 4000, set, 0)
                .iter()
                .map(|x| x.value[0])
                .collect::<Vec<f64>>()
        };
        for v in at(Distribution::Cosine) {
            assert!((v - want).abs() < 1e-9 * want, "{v} vs {want}");
        }
        let u = at(Distribution::Uniform);
        let mean = u.iter().sum::<f64>() / u.len() as f64;
        let spread = u.iter().fold(0.0_f64, |m, v| m.max((v - want).abs()));
        assert!((mean - want).abs() < 0.02 * want, "{mean} vs {want}");
        assert!(spread > 0.5 * want, "the uniform samples should scatter");
    }

    #[test]
    fn bounces_only_add_light() {
        let scene = room_scene();
        let s = floor_point();
        let mut last = 0.0;
        for bounces in 0..=3 {
            let set = Settings {
                bounces,
                dist: Distribution::Cosine,
                seed: 1,
            };
            let y = luminance(estimate(&scene, &s, 2000, set, 0));
            assert!(y >= last, "{bounces}: {y} < {last}");
            last = y;
        }
    }
}
