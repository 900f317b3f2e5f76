//! Inverse mapping, §2.4: where on an object a hit lies.
//!
//! - Sphere (§2.4.1): `n = (p − c)/r`, longitude `atan2(n_x, n_z)`, latitude
//!   `atan2(n_y, √(n_x² + n_z²))` (y up; the latitude is `asin n_y`). Texture coordinates are
//!   `u = lon/2π + ½`, `v = lat/π + ½`.
//! - Triangle (§2.4.2): precompute `a1 = (p2 − p0) × n`, `e1 = a1 ÷ (a1·(p1 − p0))` and
//!   `a2 = (p1 − p0) × n`, `e2 = a2 ÷ (a2·(p2 − p0))`; then `b1 = e1·(p − p0)`,
//!   `b2 = e2·(p − p0)`, `b0 = 1 − b1 − b2`. All three positive means strictly inside
//!   (ERRATA 29, checked).
//! - Which points a triangle covers (the app's half-open rule, as the rasterizers have it,
//!   ERRATA 6c): every `b > 0`, or `b = 0` on an edge the triangle lies to the right of (a left
//!   edge) or, for a horizontal edge, above (a bottom edge). Whether a `b` is 0 is decided
//!   exactly by [`PlaneTriangle`], from the sign of an exact edge function, not from the
//!   rounded `b`, which can come out ±1e−16 at a corner.

use glam::DVec3;

/// A sphere hit's longitude, latitude and texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpherePoint {
    /// The unit normal `(p − c)/r`.
    pub n: DVec3,
    /// Longitude, radians, `(−π, π]`.
    pub lon: f64,
    /// Latitude, radians, `[−π/2, π/2]`.
    pub lat: f64,
    /// `lon/2π + ½`.
    pub u: f64,
    /// `lat/π + ½`.
    pub v: f64,
}

/// Inverse sphere mapping of `p` on the sphere `(c, r)`.
pub fn sphere_point(p: DVec3, c: DVec3, r: f64) -> SpherePoint {
    let n = (p - c) / r;
    let lon = n.x.atan2(n.z);
    let lat = n.y.atan2(n.x.hypot(n.z));
    SpherePoint {
        n,
        lon,
        lat,
        u: lon / std::f64::consts::TAU + 0.5,
        v: lat / std::f64::consts::PI + 0.5,
    }
}

/// A triangle's precomputed `n`, `e1`, `e2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Barycentric {
    /// The first corner.
    pub p0: DVec3,
    /// `(p1 − p0) × (p2 − p0)`.
    pub n: DVec3,
    /// `a1 ÷ (a1·(p1 − p0))`.
    pub e1: DVec3,
    /// `a2 ÷ (a2·(p2 − p0))`.
    pub e2: DVec3,
}

impl Barycentric {
    /// The precomputation; `None` for a degenerate triangle (no area).
    pub fn new(p0: DVec3, p1: DVec3, p2: DVec3) -> Option<Self> {
        let n = (p1 - p0).cross(p2 - p0);
        let a1 = (p2 - p0).cross(n);
        let a2 = (p1 - p0).cross(n);
        let (d1, d2) = (a1.dot(p1 - p0), a2.dot(p2 - p0));
        if !(n.length_squared() > 0.0 && d1 != 0.0 && d2 != 0.0 && n.is_finite()) {
            return None;
        }
        Some(Self {
            p0,
            n,
            e1: a1 / d1,
            e2: a2 / d2,
        })
    }

    /// `(b0, b1, b2)` of point `p`.
    pub fn of(&self, p: DVec3) -> [f64; 3] {
        let b1 = self.e1.dot(p - self.p0);
        let b2 = self.e2.dot(p - self.p0);
        [1.0 - b1 - b2, b1, b2]
    }
}

/// The exact orientation test the rasterizers decide with too (Shewchuk's adaptive predicate).
pub use super::exact::orient2d;

/// The sign of `v`: 1, 0 or −1.
fn sign(v: f64) -> i8 {
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// A triangle in the plane `z = 0`, for deciding exactly where a point lies: inside, outside,
/// or on an edge, and whether the triangle covers it by the half-open rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneTriangle {
    /// The corners `p0, p1, p2`, device coordinates.
    pub corners: [[f64; 2]; 3],
    /// `orient(p0, p1, p2)`: positive counter-clockwise, negative clockwise (never 0).
    pub area2: f64,
}

impl PlaneTriangle {
    /// The triangle; `None` when its corners lie exactly on one line.
    pub fn new(corners: [[f64; 2]; 3]) -> Option<Self> {
        if !corners.iter().flatten().all(|v| v.is_finite()) {
            return None;
        }
        let area2 = orient2d(corners[0], corners[1], corners[2]);
        (area2 != 0.0).then_some(Self { corners, area2 })
    }

    /// The ends of the edge opposite corner `k` (the edge on which `b_k = 0`), in the order
    /// that makes `b_k = orient(a, b, p) ÷ orient(p0, p1, p2)`.
    fn edge(&self, k: usize) -> ([f64; 2], [f64; 2]) {
        (self.corners[(k + 1) % 3], self.corners[(k + 2) % 3])
    }

    /// `(b0, b1, b2)` of `p` as twice-areas over the whole: each with its exact sign, and
    /// exactly 0 where `p` is on that edge's line.
    pub fn barycentrics(&self, p: [f64; 2]) -> [f64; 3] {
        std::array::from_fn(|k| {
            let (a, b) = self.edge(k);
            let num = orient2d(a, b, p);
            if num == 0.0 {
                0.0
            } else {
                num / self.area2
            }
        })
    }

    /// The exact sign of each barycentric of `p`: 1 (the side of corner `k`), 0 (on the edge
    /// opposite corner `k`, or its line) or −1.
    pub fn signs(&self, p: [f64; 2]) -> [i8; 3] {
        std::array::from_fn(|k| {
            let (a, b) = self.edge(k);
            sign(orient2d(a, b, p)) * sign(self.area2)
        })
    }

    /// Whether the points of the edge opposite corner `k` count as covered: a left edge (the
    /// triangle lies to its right, +x) or a horizontal bottom edge (the triangle lies above
    /// it, +y). Of two triangles sharing an edge, exactly one takes it.
    pub fn takes_edge(&self, k: usize) -> bool {
        let (a, b) = self.edge(k);
        let s = sign(self.area2);
        // The direction in which b_k grows: s·(a_y − b_y, b_x − a_x), its signs exact.
        let toward_x = s * sign(a[1] - b[1]);
        if toward_x != 0 {
            return toward_x > 0;
        }
        s * sign(b[0] - a[0]) > 0
    }

    /// Whether the triangle covers `p` by the half-open rule: every `b > 0`, or `b = 0` on an
    /// edge it takes ([`Self::takes_edge`]). At a corner both edges through it must be taken.
    pub fn covers(&self, p: [f64; 2]) -> bool {
        self.signs(p)
            .iter()
            .enumerate()
            .all(|(k, &s)| s > 0 || (s == 0 && self.takes_edge(k)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn barycentrics_by_hand() {
        let b = Barycentric::new(
            DVec3::ZERO,
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        )
        .expect("a triangle");
        assert_eq!(b.of(DVec3::new(1.0, 0.5, 0.0)), [0.5, 0.25, 0.25]);
        assert_eq!(b.e1, DVec3::new(0.25, 0.0, 0.0));
        assert!(Barycentric::new(DVec3::ZERO, DVec3::X, 2.0 * DVec3::X).is_none());
    }

    #[test]
    fn sphere_by_hand() {
        let s = sphere_point(DVec3::new(0.0, 0.0, 2.0), DVec3::ZERO, 2.0);
        assert_eq!((s.lon, s.lat, s.u, s.v), (0.0, 0.0, 0.5, 0.5));
        let s = sphere_point(DVec3::new(0.0, 3.0, 0.0), DVec3::new(0.0, 1.0, 0.0), 2.0);
        assert!((s.lat - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let s = sphere_point(DVec3::new(1.0, 0.0, 0.0), DVec3::ZERO, 1.0);
        assert!((s.lon - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}
