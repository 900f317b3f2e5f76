//! Photon mapping, §2.7: light traced from the light instead of the eye. Photons leave a point
//! light toward a glass sphere, bend into and out of it by Snell's law (the corrected §2.6.3
//! refraction), and land on the floor, where each is stored with its power. Gathering the
//! photons within a radius `R` of a floor point estimates the light they bring there — the
//! caustic the sphere focuses, which shadow rays alone cannot find.
//!
//! Units: the light has intensity `I` (power per steradian). It shoots `N` photons uniformly
//! into the cone of directions that meets the sphere, solid angle `Ω = 2π(1 − cos α)` with
//! `sin α = r / |c − light|`; each carries `Φ = I Ω / N`. The irradiance from the photons
//! within `R` of a point is `Σ Φ / (π R²)`, directly comparable with the direct light's
//! `I cos θ / d²`. The glass transmits every photon (no Fresnel reflection), so energy only
//! leaves the map through photons that never reach the floor.

use glam::DVec3;

use super::hash01;
use super::rays::{ray_plane, ray_sphere, Ray};
use super::refract::refract;

/// The offset a ray leaving a surface starts at.
const EPSILON: f64 = 1e-9;
/// The most reflections inside the glass before a photon is given up.
const MAX_INSIDE: usize = 8;

/// A scene for photons: a glass sphere over the floor `y = 0` and a point light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// The light's position.
    pub light: DVec3,
    /// The light's intensity `I`.
    pub intensity: f64,
    /// The sphere's centre.
    pub centre: DVec3,
    /// The sphere's radius.
    pub radius: f64,
    /// The glass's refractive index.
    pub ior: f64,
}

/// Why a setup cannot shoot photons.
pub fn problem(s: &Setup) -> Option<&'static str> {
    let finite = s.light.is_finite() && s.centre.is_finite() && s.radius.is_finite();
    if !finite || !s.ior.is_finite() || !s.intensity.is_finite() {
        Some("the light, the sphere and the index must be finite numbers")
    } else if s.radius <= 0.0 {
        Some("the sphere needs a radius above 0")
    } else if (s.light - s.centre).length() <= s.radius {
        Some("the light is inside the sphere: no cone of photons reaches it from outside")
    } else if s.ior < 1.0 {
        Some("the glass's index must be at least 1")
    } else {
        None
    }
}

/// One photon's flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// Its direction from the light (unit).
    pub dir: DVec3,
    /// The points it passes: the light, the sphere's entry, any inner reflections, the exit
    /// and, if it lands, the floor.
    pub path: Vec<DVec3>,
    /// The direction after each bend (into the glass, then each reflection or exit).
    pub bends: Vec<DVec3>,
    /// How many times it reflected inside (total internal reflection).
    pub inside_reflections: usize,
    /// Where it landed on the floor (`x`, `z`), if it did.
    pub landed: Option<[f64; 2]>,
}

/// A stored photon: where on the floor, and its power.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Photon {
    /// Floor position (`x`, `z`).
    pub at: [f64; 2],
    /// Its power `Φ`.
    pub power: f64,
}

/// The cone toward the sphere: its axis and `cos α`.
pub fn cone(s: &Setup) -> (DVec3, f64) {
    let to = s.centre - s.light;
    let d = to.length();
    let sin = (s.radius / d).min(1.0);
    (to / d, (1.0 - sin * sin).max(0.0).sqrt())
}

/// The cone's solid angle `Ω = 2π(1 − cos α)`.
pub fn solid_angle(s: &Setup) -> f64 {
    std::f64::consts::TAU * (1.0 - cone(s).1)
}

/// Photon `k`'s direction out of `n` (uniform in the cone's solid angle).
pub fn emit(s: &Setup, k: i64, seed: i64) -> DVec3 {
    let (axis, cos_a) = cone(s);
    let (u1, u2) = (hash01(k, 0, 11, seed), hash01(k, 1, 11, seed));
    let cos = 1.0 - u1 * (1.0 - cos_a);
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let phi = std::f64::consts::TAU * u2;
    let (t, b) = axis.any_orthonormal_pair();
    (sin * (phi.cos() * t + phi.sin() * b) + cos * axis).normalize()
}

/// Follows a photon leaving the light along `dir`.
pub fn fly(s: &Setup, dir: DVec3) -> Flight {
    let mut f = Flight {
        dir,
        path: vec![s.light],
        bends: Vec::new(),
        inside_reflections: 0,
        landed: None,
    };
    let ray = Ray {
        origin: s.light,
        dir,
    };
    // Into the glass (a photon grazing past the sphere is not a caustic photon).
    let Ok(t) = ray_sphere(ray, s.centre, s.radius, &mut ()) else {
        return f;
    };
    let mut p = ray.at(t);
    let mut d = dir;
    f.path.push(p);
    let n = (p - s.centre) / s.radius;
    let Ok(bent) = refract(-d, n, 1.0, s.ior, &mut ()) else {
        return f;
    };
    d = bent.direction;
    f.bends.push(d);
    // Inside: to the far side; out, or reflect and go on.
    loop {
        let inside = Ray {
            origin: p - EPSILON * (p - s.centre) / s.radius,
            dir: d,
        };
        let Ok(t) = ray_sphere(inside, s.centre, s.radius, &mut ()) else {
            return f;
        };
        p = inside.at(t);
        f.path.push(p);
        let out = (p - s.centre) / s.radius;
        let Ok(bent) = refract(-d, -out, s.ior, 1.0, &mut ()) else {
            return f;
        };
        d = bent.direction;
        f.bends.push(d);
        if !bent.reflected {
            break;
        }
        f.inside_reflections += 1;
        if f.inside_reflections >= MAX_INSIDE {
            return f;
        }
    }
    // To the floor.
    let leave = Ray {
        origin: p + EPSILON * (p - s.centre) / s.radius,
        dir: d,
    };
    if let Ok(t) = ray_plane(leave, DVec3::ZERO, DVec3::Y, &mut ()) {
        if t > 0.0 {
            let q = leave.at(t);
            f.path.push(q);
            f.landed = Some([q.x, q.z]);
        }
    }
    f
}

/// Shoots `n` photons and keeps those that land: the photon map, and every flight.
pub fn shoot(s: &Setup, n: usize, seed: i64) -> (Vec<Photon>, Vec<Flight>) {
    if problem(s).is_some() || n == 0 {
        return (Vec::new(), Vec::new());
    }
    let power = s.intensity * solid_angle(s) / n as f64;
    let flights: Vec<Flight> = (0..n as i64).map(|k| fly(s, emit(s, k, seed))).collect();
    let photons = flights
        .iter()
        .filter_map(|f| f.landed.map(|at| Photon { at, power }))
        .collect();
    (photons, flights)
}

/// The photons binned into square cells of side `cell`, to find those near a point quickly.
#[derive(Clone, Debug)]
pub struct PhotonMap {
    photons: Vec<Photon>,
    cell: f64,
    bins: Bins,
}

/// The photons' indices by cell.
type Bins = std::collections::HashMap<(i64, i64), Vec<usize>, CellHash>;

/// A hash for cell coordinates, quicker than the standard one (which resists inputs built to
/// collide, of no concern here: a gather looks up many cells per pixel). Only looked up, never
/// iterated, so the order it gives the map changes nothing.
type CellHash = std::hash::BuildHasherDefault<CellHasher>;

/// A multiply-rotate hash of whole words (as Firefox's and rustc's).
#[derive(Default)]
pub struct CellHasher(u64);

impl std::hash::Hasher for CellHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_u64(&mut self, n: u64) {
        self.0 = (self.0.rotate_left(5) ^ n).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }

    fn write_i64(&mut self, n: i64) {
        self.write_u64(n as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// Whether `(dx, dz)` is within `r` of the origin, exactly as `dx.hypot(dz) <= r` says, but
/// mostly without the (slow) `hypot`: `r2` is `r * r`, and the squares decide wherever they
/// are clearly apart, far beyond their rounding. Near the circle, and where squares could
/// overflow or lose precision, `hypot` decides.
fn inside(dx: f64, dz: f64, r: f64, r2: f64) -> bool {
    const CLEAR: f64 = 1e-9;
    if r2.is_normal() && r2 > 1e-290 {
        let d2 = dx * dx + dz * dz;
        if d2 < r2 * (1.0 - CLEAR) {
            return true;
        }
        if d2 > r2 * (1.0 + CLEAR) {
            return false;
        }
    }
    dx.hypot(dz) <= r
}

impl PhotonMap {
    /// The map of `photons`, with cells of side `cell` (the gather radius is a good choice).
    pub fn new(photons: Vec<Photon>, cell: f64) -> Self {
        let cell = if cell.is_finite() && cell > 0.0 {
            cell
        } else {
            1.0
        };
        let mut bins = Bins::default();
        for (k, p) in photons.iter().enumerate() {
            bins.entry(Self::bin(p.at, cell)).or_default().push(k);
        }
        Self {
            photons,
            cell,
            bins,
        }
    }

    fn bin(at: [f64; 2], cell: f64) -> (i64, i64) {
        ((at[0] / cell).floor() as i64, (at[1] / cell).floor() as i64)
    }

    /// Every stored photon.
    pub fn photons(&self) -> &[Photon] {
        &self.photons
    }

    /// The photons within `r` of floor point `at` (`x`, `z`).
    pub fn within(&self, at: [f64; 2], r: f64) -> Vec<Photon> {
        let mut out = Vec::new();
        self.each_within(at, r, |p| out.push(p));
        out
    }

    /// Calls `f` with each photon within `r` of floor point `at`, in the order [`Self::within`]
    /// lists them.
    fn each_within(&self, at: [f64; 2], r: f64, mut f: impl FnMut(Photon)) {
        if !(r > 0.0 && r.is_finite() && at[0].is_finite() && at[1].is_finite()) {
            return;
        }
        let r2 = r * r;
        let near = |p: &Photon| inside(p.at[0] - at[0], p.at[1] - at[1], r, r2);
        let reach = (r / self.cell).ceil() as i64;
        let (bx, bz) = Self::bin(at, self.cell);
        if reach > 64 {
            // A radius far bigger than the cells: look at every photon.
            self.photons.iter().filter(|p| near(p)).for_each(|&p| f(p));
            return;
        }
        for i in bx - reach..=bx + reach {
            for j in bz - reach..=bz + reach {
                for &k in self.bins.get(&(i, j)).map_or(&[][..], |v| v.as_slice()) {
                    let p = self.photons[k];
                    if near(&p) {
                        f(p);
                    }
                }
            }
        }
    }

    /// The irradiance the photons within `r` of `at` estimate: `Σ Φ / (π r²)`.
    pub fn irradiance(&self, at: [f64; 2], r: f64) -> f64 {
        let mut sum = 0.0;
        self.each_within(at, r, |p| sum += p.power);
        sum / (std::f64::consts::PI * r * r)
    }
}

/// The direct irradiance at floor point `(x, 0, z)`: `I cos θ / d²`, and whether the sphere
/// blocks the shadow ray (glass or not, a shadow ray stops at it).
pub fn direct(s: &Setup, at: [f64; 2]) -> (f64, bool) {
    let p = DVec3::new(at[0], 0.0, at[1]);
    let to = s.light - p;
    let d2 = to.length_squared();
    if !(to.y > 0.0 && d2 > 0.0) {
        return (0.0, false);
    }
    let l = to / d2.sqrt();
    let ray = Ray { origin: p, dir: l };
    let blocked = ray_sphere(ray, s.centre, s.radius, &mut ()).is_ok_and(|t| t * t < d2);
    if blocked {
        (0.0, true)
    } else {
        (s.intensity * l.y / d2, false)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quick_test_of_distance_agrees_with_hypot() {
        let h = |k: i64, c: i64| super::super::hash01(k, c, 7, 3);
        let mut near_circle = 0;
        for k in 0..200_000 {
            // Radii across the scales a gather can be given, points anywhere from well inside
            // to well outside, and many on the circle itself, within a few units in the last
            // place.
            let r = 10f64.powf(h(k, 0) * 600.0 - 300.0);
            let angle = h(k, 1) * std::f64::consts::TAU;
            let scale = if k % 2 == 0 {
                1.0 + (h(k, 2) - 0.5) * 1e-15
            } else {
                h(k, 2) * 2.0
            };
            let (dx, dz) = (r * scale * angle.cos(), r * scale * angle.sin());
            let r2 = r * r;
            near_circle += usize::from((dx.hypot(dz) / r - 1.0).abs() < 1e-12);
            assert_eq!(
                inside(dx, dz, r, r2),
                dx.hypot(dz) <= r,
                "({dx}, {dz}) r {r}"
            );
        }
        assert!(near_circle > 50_000, "{near_circle} points near the circle");
        // No photon near: no light, and a plain 0 (a sum of nothing had printed as -0 in
        // the trace and the result).
        let map = PhotonMap::new(vec![], 0.2);
        assert_eq!(map.irradiance([0.0, 0.0], 0.2).to_bits(), 0f64.to_bits());
        for (dx, dz, r) in [
            (0.0, 0.0, f64::MIN_POSITIVE),
            (1e-310, 0.0, 2e-310),
            (3e-310, 0.0, 2e-310),
            (1e200, 1e200, 1e300),
            (1e300, 1e300, 1e300),
            (f64::MAX, f64::MAX, f64::MAX),
            (3.0, 4.0, 5.0),
            (3.0, 4.0, 5.0 - 1e-15),
        ] {
            assert_eq!(
                inside(dx, dz, r, r * r),
                dx.hypot(dz) <= r,
                "({dx}, {dz}) r {r}"
            );
        }
    }

    fn setup(ior: f64) -> Setup {
        Setup {
            light: DVec3::new(0.8, 5.0, 0.0),
            intensity: 40.0,
            centre: DVec3::new(0.0, 1.6, 0.0),
            radius: 0.8,
            ior,
        }
    }

    #[test]
    fn flights_obey_snell_at_both_surfaces() {
        let s = setup(1.5);
        for k in 0..500 {
            let f = fly(&s, emit(&s, k, 1));
            assert!(
                f.path.len() >= 3,
                "photon {k} missed a sphere its cone aims at"
            );
            let mut d = f.dir;
            for (i, &next) in f.bends.iter().enumerate() {
                let at = f.path[i + 1];
                let n = (at - s.centre) / s.radius;
                let (n1, n2) = if i == 0 { (1.0, s.ior) } else { (s.ior, 1.0) };
                let sin1 = d.cross(n).length();
                let sin2 = next.cross(n).length();
                assert!((n1 * sin1 - n2 * sin2).abs() < 1e-9, "photon {k} bend {i}");
                assert!((next.length() - 1.0).abs() < 1e-12);
                d = next;
            }
            // A sphere never traps light that entered it from outside.
            assert_eq!(f.inside_reflections, 0);
        }
    }

    #[test]
    fn the_map_finds_what_brute_force_finds() {
        let s = setup(1.5);
        let (photons, _) = shoot(&s, 3000, 2);
        for cell in [0.05, 0.2, 1.0] {
            let map = PhotonMap::new(photons.clone(), cell);
            for k in 0..200 {
                let at = [
                    hash01(k, 0, 0, 5) * 4.0 - 2.0,
                    hash01(k, 1, 0, 5) * 4.0 - 2.0,
                ];
                let r = 0.05 + hash01(k, 2, 0, 5) * 0.5;
                let mut a: Vec<[f64; 2]> = map.within(at, r).iter().map(|p| p.at).collect();
                let mut b: Vec<[f64; 2]> = photons
                    .iter()
                    .filter(|p| (p.at[0] - at[0]).hypot(p.at[1] - at[1]) <= r)
                    .map(|p| p.at)
                    .collect();
                a.sort_by(|x, y| x.partial_cmp(y).expect("finite"));
                b.sort_by(|x, y| x.partial_cmp(y).expect("finite"));
                assert_eq!(a, b);
            }
        }
    }

    /// With index 1 the photons fly straight through: gathered, they must give the direct
    /// light the sphere's shadow takes away. Two independent routes to one number.
    #[test]
    fn photons_through_index_one_glass_give_the_unblocked_direct_light() {
        let s = setup(1.0);
        let (photons, flights) = shoot(&s, 200_000, 3);
        assert_eq!(photons.len(), flights.len(), "every photon lands");
        let map = PhotonMap::new(photons, 0.1);
        for at in [[-0.3, 0.0], [-0.4, 0.2], [-0.2, -0.25]] {
            let (_, blocked) = direct(&s, at);
            assert!(blocked, "{at:?} is in the shadow");
            let p = DVec3::new(at[0], 0.0, at[1]);
            let to = s.light - p;
            let want = s.intensity * to.normalize().y / to.length_squared();
            let got = map.irradiance(at, 0.1);
            assert!((got / want - 1.0).abs() < 0.05, "{at:?}: {got} vs {want}");
        }
    }

    #[test]
    fn glass_focuses_light_into_a_caustic() {
        let s = setup(1.5);
        let (photons, _) = shoot(&s, 50_000, 4);
        let total: f64 = photons.iter().map(|p| p.power).sum();
        assert!(total <= s.intensity * solid_angle(&s) * (1.0 + 1e-9));
        let map = PhotonMap::new(photons, 0.1);
        let peak = (0..41)
            .flat_map(|i| (0..41).map(move |j| [i as f64 * 0.05 - 1.0, j as f64 * 0.05 - 1.0]))
            .map(|at| map.irradiance(at, 0.1))
            .fold(0.0, f64::max);
        let open = direct(&setup(1.5), [2.0, 2.0]).0.max(s.intensity / 25.0);
        assert!(peak > 3.0 * open, "peak {peak} vs open floor {open}");
    }

    #[test]
    fn bad_setups_shoot_nothing() {
        let mut s = setup(1.5);
        s.light = s.centre;
        assert!(problem(&s).is_some());
        assert!(shoot(&s, 100, 1).0.is_empty());
        s = setup(f64::NAN);
        assert!(shoot(&s, 100, 1).0.is_empty());
        s = setup(1.5);
        s.radius = 0.0;
        assert!(shoot(&s, 100, 1).0.is_empty());
    }
}
