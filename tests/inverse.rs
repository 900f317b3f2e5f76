//! Inverse mapping (§2.4): barycentrics reconstruct the point and sum to one; longitude and
//! latitude give the point back.

use glam::DVec3;
use pixelstep::algo::inverse::{sphere_point, Barycentric};
use proptest::prelude::*;

fn v3() -> impl Strategy<Value = DVec3> {
    [-10.0..10.0_f64, -10.0..10.0_f64, -10.0..10.0_f64].prop_map(DVec3::from_array)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn barycentrics_rebuild_the_point(p0 in v3(), p1 in v3(), p2 in v3(), s in 0.0..1.0_f64, t in 0.0..1.0_f64) {
        let Some(b) = Barycentric::new(p0, p1, p2) else { return Ok(()) };
        prop_assume!(b.n.length() > 1e-3);
        // A point of the plane: p0 + s(p1 − p0) + t(p2 − p0).
        let p = p0 + s * (p1 - p0) + t * (p2 - p0);
        let [b0, b1, b2] = b.of(p);
        prop_assert!((b0 + b1 + b2 - 1.0).abs() < 1e-12);
        prop_assert!((b1 - s).abs() < 1e-6 && (b2 - t).abs() < 1e-6, "({}, {}) vs ({}, {})", b1, b2, s, t);
        let back = b0 * p0 + b1 * p1 + b2 * p2;
        prop_assert!((back - p).length() < 1e-6 * (1.0 + p.length()));
        // All positive exactly when inside: s, t > 0 and s + t < 1.
        let inside = b0 > 0.0 && b1 > 0.0 && b2 > 0.0;
        if s > 1e-6 && t > 1e-6 && s + t < 1.0 - 1e-6 {
            prop_assert!(inside);
        }
        if s + t > 1.0 + 1e-6 {
            prop_assert!(!inside);
        }
    }

    #[test]
    fn longitude_and_latitude_give_the_point_back(c in v3(), r in 0.1..5.0_f64, lon in -3.1..3.1_f64, lat in -1.5..1.5_f64) {
        let n = DVec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
        let s = sphere_point(c + r * n, c, r);
        prop_assert!((s.lon - lon).abs() < 1e-9 && (s.lat - lat).abs() < 1e-9);
        prop_assert!((0.0..=1.0).contains(&s.u) && (0.0..=1.0).contains(&s.v));
    }
}
