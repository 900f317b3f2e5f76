//! Ray intersections (§2.3) against independent forms: the quadratic for spheres, bisection
//! on the signed distance for planes, brute-force sampling for boxes.

use glam::DVec3;
use pixelstep::algo::rays::{ray_aabb, ray_plane, ray_sphere, Ray};
use proptest::prelude::*;

mod common;
use common::set_inputs;

fn v3() -> impl Strategy<Value = DVec3> {
    [-10.0..10.0_f64, -10.0..10.0_f64, -10.0..10.0_f64].prop_map(DVec3::from_array)
}

fn dir() -> impl Strategy<Value = DVec3> {
    prop_oneof![
        v3(),
        // Directions with zero components, which the box must handle without 0·∞.
        [-3.0..3.0_f64, -3.0..3.0_f64].prop_map(|[a, b]| DVec3::new(a, 0.0, b)),
        (-3.0..3.0_f64).prop_map(|a| DVec3::new(0.0, 0.0, a)),
    ]
    .prop_filter("a direction", |d| d.length() > 1e-3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn spheres_match_the_quadratic(o in v3(), d in dir(), c in v3(), r in 0.1..8.0_f64) {
        let ray = Ray { origin: o, dir: d };
        let got = ray_sphere(ray, c, r, &mut ());
        // |o + t d − c|² = r²: a t² + b t + k = 0.
        let oc = o - c;
        let (a, b, k) = (d.dot(d), 2.0 * d.dot(oc), oc.dot(oc) - r * r);
        let disc = b * b - 4.0 * a * k;
        let scale = b * b + (4.0 * a * k).abs();
        prop_assume!(disc.abs() > 1e-9 * scale.max(1.0)); // not a tangent within round-off
        prop_assume!(k.abs() > 1e-9); // the origin not on the sphere
        let want = if disc < 0.0 {
            None
        } else {
            let s = disc.sqrt();
            let (t1, t2) = ((-b - s) / (2.0 * a), (-b + s) / (2.0 * a));
            if t1 >= 0.0 { Some(t1) } else if t2 >= 0.0 { Some(t2) } else { None }
        };
        match (got, want) {
            (Ok(t), Some(w)) => prop_assert!((t - w).abs() <= 1e-7 * (1.0 + w.abs()), "{} vs {}", t, w),
            (Err(_), None) => {}
            (g, w) => prop_assert!(false, "got {:?}, quadratic {:?}", g, w),
        }
        if let Ok(t) = got {
            prop_assert!(((ray.at(t) - c).length() - r).abs() < 1e-6 * (1.0 + r));
        }
    }

    #[test]
    fn planes_match_bisection(o in v3(), d in dir(), p in v3(), n in v3()) {
        prop_assume!(n.length() > 1e-3);
        let ray = Ray { origin: o, dir: d };
        let got = ray_plane(ray, p, n, &mut ());
        let f = |t: f64| (ray.at(t) - p).dot(n);
        let cos = d.dot(n) / (d.length() * n.length());
        prop_assume!(cos.abs() > 1e-6);
        // The signed distance is linear in t; find its root past 0 by bisection, if any.
        let far = 1e4;
        if f(0.0).signum() == f(far).signum() {
            prop_assert!(got.is_err() || got.is_ok_and(|t| t > far), "{:?}", got);
        } else {
            let (mut lo, mut hi) = (0.0, far);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid).signum() == f(lo).signum() { lo = mid } else { hi = mid }
            }
            let t = got.expect("a hit");
            prop_assert!((t - lo).abs() < 1e-6 * (1.0 + lo), "{} vs {}", t, lo);
        }
    }

    #[test]
    fn boxes_match_sampling(o in v3(), d in dir(), a in v3(), b in v3()) {
        let (min, max) = (a.min(b), a.max(b));
        prop_assume!((max - min).min_element() > 0.5);
        let ray = Ray { origin: o, dir: d };
        let got = ray_aabb(ray, min, max, &mut ());
        let inside = |t: f64| {
            let q = ray.at(t);
            q.cmpge(min).all() && q.cmple(max).all()
        };
        // Sample t finely; the first sample inside bounds the hit from above.
        let step = 0.001 / d.length();
        let first = (0..200_000).map(|k| k as f64 * step).find(|&t| inside(t));
        match (got, first) {
            (Ok(t), Some(s)) => prop_assert!(t <= s + 1e-9 && s - t <= step + 1e-9, "{} vs {}", t, s),
            (Ok(t), None) => {
                // A hit beyond the samples, or one that only grazes a face or an edge between
                // two samples: its point still lies on the box (within round-off).
                let q = ray.at(t);
                let eps = 1e-9 * (1.0 + q.abs().max_element());
                let on_box = (q - min).min_element() >= -eps && (max - q).min_element() >= -eps;
                prop_assert!(t > 199_999.0 * step || on_box, "t = {} at {:?}", t, q);
            }
            (Err(_), Some(s)) => prop_assert!(false, "missed, but t = {} is inside", s),
            (Err(_), None) => {}
        }
    }
}

#[test]
fn bad_input_is_a_miss_not_a_panic() {
    let bad = [f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, 0.0];
    for &x in &bad {
        let ray = Ray {
            origin: DVec3::new(x, 0.0, 0.0),
            dir: DVec3::new(1.0, x, 0.0),
        };
        let _ = ray_sphere(ray, DVec3::new(x, 1.0, 2.0), x.abs(), &mut ());
        let _ = ray_plane(ray, DVec3::splat(x), DVec3::new(0.0, x, 1.0), &mut ());
        let _ = ray_aabb(ray, DVec3::splat(-1.0), DVec3::splat(x), &mut ());
    }
    let zero = Ray {
        origin: DVec3::ZERO,
        dir: DVec3::ZERO,
    };
    assert!(ray_sphere(zero, DVec3::X, 1.0, &mut ()).is_err());
    assert!(ray_plane(zero, DVec3::X, DVec3::X, &mut ()).is_err());
    assert!(ray_aabb(zero, DVec3::ZERO, DVec3::ONE, &mut ()).is_err());
}

#[test]
fn the_command_line_gives_t_or_null() {
    use pixelstep::lessons::by_id;
    let mut l = by_id("ray-sphere").expect("registered");
    set_inputs(l.as_mut(), "ox=0 oy=0 oz=-5 dx=0 dy=0 dz=2");
    set_inputs(l.as_mut(), "cx=0 cy=0 cz=0 r=1");
    assert_eq!(l.result(), Some(serde_json::json!({"t": 2.0})));
    l.set_param("dz", "-2").expect("set");
    assert_eq!(
        l.result().and_then(|r| r.get("t").cloned()),
        Some(serde_json::Value::Null)
    );
}

#[test]
fn the_listings_as_printed_show_errata_26_and_27() {
    use pixelstep::algo::rays::{ray_aabb_read, ray_sphere_read};
    use pixelstep::algo::Reading;
    // ERRATA 26's example: ro = (0, 0, −5), rd = (0, 0, 2), the unit sphere. As printed tc is
    // 5 (two units of rd too far, past the sphere's far side): the closest point is at
    // z = 5, 5 from the centre, so the ray "passes by". Corrected, t = 2 (z = −1).
    let ray = Ray {
        origin: DVec3::new(0.0, 0.0, -5.0),
        dir: DVec3::new(0.0, 0.0, 2.0),
    };
    let printed = ray_sphere_read(ray, DVec3::ZERO, 1.0, Reading::Printed, &mut ());
    let corrected = ray_sphere_read(ray, DVec3::ZERO, 1.0, Reading::Corrected, &mut ());
    assert!(printed.is_err(), "{printed:?}");
    assert_eq!(corrected, Ok(2.0));
    // With a unit direction the printed division is the same.
    let unit = Ray {
        dir: DVec3::new(0.0, 0.0, 1.0),
        ..ray
    };
    assert_eq!(
        ray_sphere_read(unit, DVec3::ZERO, 1.0, Reading::Printed, &mut ()),
        Ok(4.0)
    );
    // ERRATA 27: a ray toward −x into the box [0, 1]³ from x = 3: the printed interval
    // [t(x=0), t(x=1)] = [3, 2] is empty; ordered it is [2, 3] and the hit is at t = 2.
    let back = Ray {
        origin: DVec3::new(3.0, 0.5, 0.5),
        dir: DVec3::new(-1.0, 0.0, 0.0),
    };
    let (lo, hi) = (DVec3::ZERO, DVec3::ONE);
    assert!(ray_aabb_read(back, lo, hi, Reading::Printed, &mut ()).is_err());
    assert_eq!(
        ray_aabb_read(back, lo, hi, Reading::Corrected, &mut ()),
        Ok(2.0)
    );
    // Toward +x both agree.
    let fore = Ray {
        origin: DVec3::new(-2.0, 0.5, 0.5),
        dir: DVec3::new(1.0, 0.0, 0.0),
    };
    assert_eq!(
        ray_aabb_read(fore, lo, hi, Reading::Printed, &mut ()),
        Ok(2.0)
    );
}

#[test]
fn ray_plane_marks_its_parallel_guard() {
    use pixelstep::lessons::ray_plane::{RayPlane, LISTING};
    use pixelstep::lessons::Lesson;
    use pixelstep::trace::Value;
    // Line 2's guard is not in §2.3.1: it carries a ◆ saying so (ERRATA 25).
    let fix = LISTING.iter().find(|l| l.number == 2).and_then(|l| l.fix);
    assert!(fix.is_some_and(|f| f.contains("ERRATA 25") && f.contains("parallel")));
    // The parallel preset stops there: rd = (2, 1), n = (−1, 2), rd·n = 0.
    let mut l = RayPlane::default();
    assert!(l.act("Preset: parallel"));
    let t = l.trace();
    let last = t.steps.last().expect("steps");
    assert_eq!(last.line, 3);
    assert_eq!(last.var("rd·n = 0"), Some(&Value::Bool(true)));
    // The defaults by hand: (ro − p)·n = (−11, 8)·(−1, 2) = 27, rd·n = (2, −1)·(−1, 2) = −4,
    // so dist = 27/√5, speed = −4/√5 and t = −dist ÷ speed = 27/4.
    let t = RayPlane::default().trace();
    let s1 = t.steps.iter().find(|s| s.line == 1).expect("line 1");
    let num = |s: &pixelstep::trace::Step, k| match s.var(k) {
        Some(Value::Num(v)) => *v,
        _ => panic!("{k}"),
    };
    assert!((num(s1, "dist") - 27.0 / 5f64.sqrt()).abs() < 1e-12);
    assert!((num(s1, "speed") + 4.0 / 5f64.sqrt()).abs() < 1e-12);
    let s4 = t.steps.iter().find(|s| s.line == 4).expect("line 4");
    assert_eq!(num(s4, "t"), 6.75);
}
