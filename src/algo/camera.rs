//! Primary rays, §2.2: from a pixel to a ray direction, for the perspective, fish-eye and
//! cylindrical projections, and a small scene to see what each makes of it.
//!
//! A pixel's centre `(X, Y)` on a `W × H` screen has normalized coordinates
//! `x = (2X + 1)/W − 1`, `y = (2Y + 1)/H − 1` (pixel centres, §1.2 corrected). The screen is
//! wider than tall, so `x` is scaled by the aspect ratio `W/H` before use (ERRATA 22).
//!
//! - Perspective: `f cos θ + (x r + y u) sin θ`, where θ is the *half* field of view: at
//!   `y = 0, x = 1` (before the aspect) the ray is θ from `f`. That is `f + tan θ (x r + y u)`
//!   scaled, a true pinhole camera (ERRATA 22).
//! - Fish-eye: `x r + y u + √(1 − x² − y²) f`, a unit vector, undefined where
//!   `x² + y² > 1`: those pixels get no ray and are shown as undefined, not wrapped (ERRATA 23).
//! - Cylindrical: `y tan θ u + cos φ f + sin φ r` with the angle `φ = x θ`. The booklet uses
//!   `x` itself as the angle, which fixes the view at 2 radians; scaling by θ makes θ the half
//!   field of view here too (ERRATA 24).

use glam::DVec3;

use super::rays::{ray_plane, ray_sphere, Ray};

/// Which projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Projection {
    /// The pinhole camera.
    Perspective,
    /// The orthographic fish-eye, 180° across the unit disc.
    FishEye,
    /// A panorama: angles across, heights up.
    Cylindrical,
}

/// A camera: eye and orthonormal frame, and the half field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye `e`.
    pub eye: DVec3,
    /// Forward `f`.
    pub f: DVec3,
    /// Up `u`.
    pub u: DVec3,
    /// Right `r`.
    pub r: DVec3,
    /// Half the field of view, radians.
    pub theta: f64,
}

impl Camera {
    /// A camera at `eye` looking at `target`, with `up` roughly up and half field of view
    /// `theta` (radians).
    pub fn looking_at(eye: DVec3, target: DVec3, up: DVec3, theta: f64) -> Self {
        let f = (target - eye).normalize_or(DVec3::Z);
        let r = f.cross(up).normalize_or(DVec3::X);
        let u = r.cross(f);
        Self {
            eye,
            f,
            u,
            r,
            theta,
        }
    }

    /// The normalized coordinates of pixel `(px, py)`'s centre, `x` already times the aspect.
    pub fn ndc(px: i64, py: i64, width: i64, height: i64) -> [f64; 2] {
        Self::ndc_at(px as f64, py as f64, width, height)
    }

    /// The normalized coordinates of device point `(x, y)`, `x` already times the aspect.
    pub fn ndc_at(x: f64, y: f64, width: i64, height: i64) -> [f64; 2] {
        let aspect = width as f64 / height as f64;
        let nx = (2.0 * x + 1.0) / width as f64 - 1.0;
        let ny = (2.0 * y + 1.0) / height as f64 - 1.0;
        [nx * aspect, ny]
    }

    /// The perspective primary ray (unit direction) through device point `(x, y)` of a
    /// `width × height` image.
    pub fn ray_through(&self, x: f64, y: f64, width: i64, height: i64) -> Ray {
        let [nx, ny] = Self::ndc_at(x, y, width, height);
        let dir = self
            .direction(Projection::Perspective, nx, ny)
            .unwrap_or(self.f)
            .normalize();
        Ray {
            origin: self.eye,
            dir,
        }
    }

    /// Where world point `p` appears on a `width × height` perspective image, in device
    /// coordinates (the inverse of [`Camera::ray_through`]), or `None` if it is not in front
    /// of the eye.
    pub fn project(&self, p: DVec3, width: i64, height: i64) -> Option<[f64; 2]> {
        let v = p - self.eye;
        let z = v.dot(self.f);
        let tan = self.theta.tan();
        if !(z > 1e-9 && tan > 0.0 && z.is_finite()) {
            return None;
        }
        let aspect = width as f64 / height as f64;
        let nx = v.dot(self.r) / (z * tan) / aspect;
        let ny = v.dot(self.u) / (z * tan);
        let x = ((nx + 1.0) * width as f64 - 1.0) / 2.0;
        let y = ((ny + 1.0) * height as f64 - 1.0) / 2.0;
        (x.is_finite() && y.is_finite()).then_some([x, y])
    }

    /// The ray direction for normalized `(x, y)`, or `None` where the projection has none.
    pub fn direction(&self, p: Projection, x: f64, y: f64) -> Option<DVec3> {
        let t = self.theta;
        match p {
            Projection::Perspective => Some(self.f * t.cos() + (x * self.r + y * self.u) * t.sin()),
            Projection::FishEye => {
                let s = 1.0 - x * x - y * y;
                (s >= 0.0).then(|| x * self.r + y * self.u + s.sqrt() * self.f)
            }
            Projection::Cylindrical => {
                let phi = x * t;
                Some(y * t.tan() * self.u + phi.cos() * self.f + phi.sin() * self.r)
            }
        }
    }
}

/// What a primary ray found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shade {
    /// The object's name, or `"sky"`.
    pub object: &'static str,
    /// The ray's t at the hit (∞ for the sky).
    pub t: f64,
    /// The colour.
    pub rgb: [f64; 3],
}

/// A sphere of the demo scene.
const SPHERES: [(&str, [f64; 3], f64, [f64; 3]); 3] = [
    ("red sphere", [-1.6, 0.8, 0.5], 0.8, [0.85, 0.25, 0.2]),
    ("green sphere", [0.2, 1.0, 1.8], 1.0, [0.25, 0.7, 0.35]),
    ("blue sphere", [1.7, 0.6, 0.0], 0.6, [0.2, 0.4, 0.9]),
];

/// The light direction in the demo scene.
fn light() -> DVec3 {
    DVec3::new(-0.5, 1.0, -0.6).normalize()
}

/// Shades the ray: the nearest of three spheres and a checkered ground `y = 0`, Lambert lit,
/// or the sky.
pub fn shade(ray: Ray) -> Shade {
    let mut best: Option<(f64, &'static str, DVec3, [f64; 3])> = None;
    let mut consider = |t: f64, name, n: DVec3, rgb| {
        if t > 1e-9 && best.is_none_or(|b| t < b.0) {
            best = Some((t, name, n, rgb));
        }
    };
    for (name, c, r, rgb) in SPHERES {
        let c = DVec3::from_array(c);
        if let Ok(t) = ray_sphere(ray, c, r, &mut ()) {
            consider(t, name, (ray.at(t) - c) / r, rgb);
        }
    }
    if let Ok(t) = ray_plane(ray, DVec3::ZERO, DVec3::Y, &mut ()) {
        let p = ray.at(t);
        let check = (p.x.floor() + p.z.floor()).rem_euclid(2.0) == 0.0;
        let rgb = if check {
            [0.85, 0.85, 0.8]
        } else {
            [0.35, 0.35, 0.4]
        };
        consider(t, "ground", DVec3::Y, rgb);
    }
    match best {
        Some((t, object, n, rgb)) => {
            let k = 0.25 + 0.75 * n.dot(light()).max(0.0);
            Shade {
                object,
                t,
                rgb: rgb.map(|c| (c * k).clamp(0.0, 1.0)),
            }
        }
        None => {
            let up = ray.dir.normalize_or(DVec3::Z).y.clamp(-1.0, 1.0);
            let s = 0.5 + 0.5 * up;
            Shade {
                object: "sky",
                t: f64::INFINITY,
                rgb: [0.75 - 0.35 * s, 0.85 - 0.25 * s, 1.0],
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn theta_is_the_half_field_of_view() {
        let cam = Camera::looking_at(DVec3::ZERO, DVec3::Z, DVec3::Y, 30_f64.to_radians());
        let d = cam
            .direction(Projection::Perspective, 1.0, 0.0)
            .expect("ray");
        assert!((d.normalize().dot(DVec3::Z).acos().to_degrees() - 30.0).abs() < 1e-9);
        let d = cam
            .direction(Projection::Cylindrical, 1.0, 0.0)
            .expect("ray");
        assert!((d.normalize().dot(DVec3::Z).acos().to_degrees() - 30.0).abs() < 1e-9);
        // Fish-eye: the rim of the disc looks sideways, outside it there is no ray.
        let d = cam.direction(Projection::FishEye, 1.0, 0.0).expect("ray");
        assert!(d.dot(DVec3::Z).abs() < 1e-12);
        assert!(cam.direction(Projection::FishEye, 0.8, 0.8).is_none());
    }

    #[test]
    fn pixel_centres_in_ndc() {
        assert_eq!(Camera::ndc(0, 0, 4, 4), [-0.75, -0.75]);
        assert_eq!(Camera::ndc(3, 3, 4, 4), [0.75, 0.75]);
        assert_eq!(Camera::ndc(0, 0, 8, 4), [-1.75, -0.75]);
    }

    #[test]
    fn project_inverts_ray_through() {
        let cam = Camera::looking_at(
            DVec3::new(0.3, 2.0, -4.0),
            DVec3::new(0.0, 1.0, 2.0),
            DVec3::Y,
            0.45,
        );
        for (x, y) in [(0.0, 0.0), (23.0, 17.0), (7.25, 11.5), (-3.0, 40.0)] {
            let ray = cam.ray_through(x, y, 24, 18);
            for t in [0.5, 3.0, 40.0] {
                let p = cam.project(ray.at(t), 24, 18).expect("in front");
                assert!((p[0] - x).abs() < 1e-9 && (p[1] - y).abs() < 1e-9, "{p:?}");
            }
        }
        assert_eq!(cam.project(cam.eye - cam.f, 24, 18), None);
        assert_eq!(cam.project(DVec3::splat(f64::NAN), 24, 18), None);
    }
}
