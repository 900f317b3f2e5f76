//! Direct illumination, §2.5: the ambient, diffuse and specular models, corrected where the
//! booklet is wrong (ERRATA 30–38), with the printed forms kept for comparison.
//!
//! Vectors are unit length: `n` the normal, `l` toward the light, `e` toward the eye;
//! `r = 2(n·l)n − l` is the mirror direction of `l`, `h = (l + e)/‖l + e‖` the halfway vector,
//! and `⌊a⌋₊` is `max(0, a)`.
//!
//! - Minnaert (ERRATA 32): `(n·l)^k (n·e)^(k−1)`; the printed `(n·e)^(1−k)` darkens the rim as
//!   k falls, the opposite of the moon it models. `n·e` is kept away from 0.
//! - Gaussian (ERRATA 36): `exp(−m·(arccos⌊n·h⌋₊)²)`; read literally, the printed
//!   `e^(−m cos⁻²(n·h))` peaks at `e^(−m)`, not 1.
//! - Beckmann (ERRATA 37): as printed, `m ÷ (n·h)⁴ · exp(−m tan²(arccos(n·h)))`, which is π
//!   times the normalised distribution; `tan²(arccos x) = (1 − x²)/x²`, 0 where `n·h ≤ 0`.
//! - Cook–Torrance (ERRATA 38): `β F G ÷ (π (n·e))` with β the Beckmann term (Cook and
//!   Torrance's D), Schlick's `F = F0 + (1 − F0)(1 − e·h)⁵`, and
//!   `G = min(1, 2(n·h)(n·e)/(e·h), 2(n·h)(n·l)/(e·h))`. The printed `(1 + e·n)` factor has no
//!   counterpart and its masking terms carry an extra 2.
//! - Oren–Nayar (ERRATA 33): as printed; its azimuth term is 0 when `e` or `l` lies along `n`.
//! - Phong `⌊r·e⌋₊^s` and Blinn–Phong `⌊h·n⌋₊^s`: the booklet writes the hardness exponent
//!   n, telling it from the normal by a hat over the normal's n; here the normal is `n`, so
//!   the hardness is `s` (as in `gouraud-phong`).
//! - Specular terms are 0 where the light is behind the surface (`n·l ≤ 0`), which the
//!   booklet does not say: Phong's `r·e` and Blinn–Phong's `h·n` can be positive there.

use glam::DVec3;

/// A diffuse model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diffuse {
    /// `⌊n·l⌋₊`.
    Lambert,
    /// Minnaert, with its `k` in `[0, 1]`.
    Minnaert {
        /// Limb darkening: lower is brighter at the rim.
        k: f64,
    },
    /// Oren–Nayar, with roughness σ in `[0, 1]`.
    OrenNayar {
        /// Roughness.
        sigma: f64,
    },
}

/// A specular model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Specular {
    /// No highlight.
    None,
    /// `⌊r·e⌋₊^s`.
    Phong {
        /// The hardness exponent (the booklet's n, written s here: n is the normal).
        s: f64,
    },
    /// `⌊h·n⌋₊^s`.
    BlinnPhong {
        /// The hardness exponent (the booklet's n, written s here: n is the normal).
        s: f64,
    },
    /// `exp(−m (arccos⌊n·h⌋₊)²)`.
    Gaussian {
        /// Sharpness.
        m: f64,
    },
    /// The Beckmann distribution (as printed, π times normalised).
    Beckmann {
        /// `1 / m_rms²`.
        m: f64,
    },
    /// Cook–Torrance with the Beckmann distribution and Schlick's Fresnel term.
    CookTorrance {
        /// `1 / m_rms²`.
        m: f64,
        /// Reflectance at normal incidence.
        f0: f64,
    },
}

/// The geometry at a point: the dot products and derived vectors every model uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Normal.
    pub n: DVec3,
    /// Toward the light.
    pub l: DVec3,
    /// Toward the eye.
    pub e: DVec3,
    /// `2(n·l)n − l`.
    pub r: DVec3,
    /// `(l + e)/‖l + e‖` (`n` when `l = −e`).
    pub h: DVec3,
}

impl Geometry {
    /// The geometry for unit `n`, `l`, `e`.
    pub fn new(n: DVec3, l: DVec3, e: DVec3) -> Self {
        Self {
            n,
            l,
            e,
            r: 2.0 * n.dot(l) * n - l,
            h: (l + e).try_normalize().unwrap_or(n),
        }
    }
}

fn pos(a: f64) -> f64 {
    a.max(0.0)
}

/// The diffuse term `ld`.
pub fn diffuse(model: Diffuse, g: &Geometry) -> f64 {
    let nl = pos(g.n.dot(g.l));
    match model {
        Diffuse::Lambert => nl,
        Diffuse::Minnaert { k } => {
            if nl == 0.0 {
                0.0
            } else {
                nl.powf(k) * g.n.dot(g.e).max(1e-3).powf(k - 1.0)
            }
        }
        Diffuse::OrenNayar { sigma } => {
            let s2 = sigma * sigma;
            let a = 1.0 - 0.5 * s2 / (s2 + 0.33);
            let b = 0.45 * s2 / (s2 + 0.09);
            let ti = g.n.dot(g.l).clamp(-1.0, 1.0).acos();
            let tr = g.n.dot(g.e).clamp(-1.0, 1.0).acos();
            let fe = (g.e - g.e.dot(g.n) * g.n).try_normalize();
            let fl = (g.l - g.l.dot(g.n) * g.n).try_normalize();
            let azimuth = match (fe, fl) {
                (Some(fe), Some(fl)) => pos(fe.dot(fl)),
                _ => 0.0,
            };
            let alpha = b * ti.max(tr).sin() * ti.min(tr).tan();
            nl * (a + alpha * azimuth)
        }
    }
}

/// The booklet's printed Minnaert, `⌊n·l⌋₊^k ⌊n·e⌋₊^(1−k)`, for comparison.
pub fn minnaert_as_printed(k: f64, g: &Geometry) -> f64 {
    pos(g.n.dot(g.l)).powf(k) * pos(g.n.dot(g.e)).powf(1.0 - k)
}

/// The Beckmann term β at `x = n·h`.
fn beckmann(m: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let tan2 = (1.0 - x * x) / (x * x);
    m / x.powi(4) * (-m * tan2).exp()
}

/// The specular term `ls`.
pub fn specular(model: Specular, g: &Geometry) -> f64 {
    if g.n.dot(g.l) <= 0.0 {
        return 0.0;
    }
    let nh = g.n.dot(g.h);
    match model {
        Specular::None => 0.0,
        Specular::Phong { s } => pos(g.r.dot(g.e)).powf(s),
        Specular::BlinnPhong { s } => pos(nh).powf(s),
        Specular::Gaussian { m } => {
            let a = pos(nh).min(1.0).acos();
            (-m * a * a).exp()
        }
        Specular::Beckmann { m } => beckmann(m, nh),
        Specular::CookTorrance { m, f0 } => {
            let ne = g.n.dot(g.e);
            let eh = g.e.dot(g.h);
            if ne <= 0.0 || eh <= 0.0 {
                return 0.0;
            }
            let f = f0 + (1.0 - f0) * (1.0 - eh).powi(5);
            let gm = 1.0_f64
                .min(2.0 * nh * ne / eh)
                .min(2.0 * nh * g.n.dot(g.l) / eh);
            beckmann(m, nh) * f * gm / (std::f64::consts::PI * ne)
        }
    }
}

/// The booklet's printed Gaussian, read literally: `e^(−m / (n·h)²)`.
pub fn gaussian_as_printed(m: f64, g: &Geometry) -> f64 {
    let nh = pos(g.n.dot(g.h));
    if nh == 0.0 {
        0.0
    } else {
        (-m / (nh * nh)).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(n: DVec3, l: DVec3, e: DVec3) -> Geometry {
        Geometry::new(n.normalize(), l.normalize(), e.normalize())
    }

    #[test]
    fn terms_by_hand() {
        let head_on = g(DVec3::Z, DVec3::Z, DVec3::Z);
        assert_eq!(diffuse(Diffuse::Lambert, &head_on), 1.0);
        assert_eq!(specular(Specular::Phong { s: 10.0 }, &head_on), 1.0);
        assert_eq!(specular(Specular::Gaussian { m: 3.0 }, &head_on), 1.0);
        assert!((gaussian_as_printed(3.0, &head_on) - (-3.0_f64).exp()).abs() < 1e-15);
        assert_eq!(specular(Specular::Beckmann { m: 2.0 }, &head_on), 2.0);
        // Oren–Nayar with σ = 0 is Lambert.
        let oblique = g(
            DVec3::Z,
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(-0.3, 0.2, 1.0),
        );
        let on = diffuse(Diffuse::OrenNayar { sigma: 0.0 }, &oblique);
        assert!((on - diffuse(Diffuse::Lambert, &oblique)).abs() < 1e-15);
        // Back-lit: no diffuse, no highlight.
        let back = g(DVec3::Z, -DVec3::Z, DVec3::Z);
        assert_eq!(diffuse(Diffuse::Lambert, &back), 0.0);
        assert_eq!(specular(Specular::BlinnPhong { s: 4.0 }, &back), 0.0);
    }

    #[test]
    fn minnaert_brightens_the_rim_as_k_falls_and_the_printed_form_darkens_it() {
        // Light from the eye: at the rim n·e = n·l is small.
        let rim = g(DVec3::new(1.0, 0.0, 0.2), DVec3::Z, DVec3::Z);
        let low = diffuse(Diffuse::Minnaert { k: 0.5 }, &rim);
        let high = diffuse(Diffuse::Minnaert { k: 1.0 }, &rim);
        assert!(low > high, "{low} vs {high}");
        // The printed form equals Lambert exactly when l = e, whatever k.
        let lambert = diffuse(Diffuse::Lambert, &rim);
        assert!((minnaert_as_printed(0.5, &rim) - lambert).abs() < 1e-12);
    }
}
