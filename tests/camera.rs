//! Primary rays (§2.2): each projection's defining property, and one ray per pixel.

use std::collections::HashSet;

use glam::DVec3;
use pixelstep::algo::camera::{Camera, Projection};
use pixelstep::lessons::ray_generation::RayGeneration;
use pixelstep::lessons::Lesson;
use proptest::prelude::*;

mod common;
use common::set_inputs;

fn camera(theta: f64) -> Camera {
    Camera::looking_at(
        DVec3::new(0.3, 1.0, -4.0),
        DVec3::new(-0.2, 0.5, 2.0),
        DVec3::Y,
        theta.to_radians(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The booklet's f cos θ + (x r + y u) sin θ is the pinhole f + tan θ (x r + y u), scaled.
    #[test]
    fn perspective_is_a_pinhole(x in -2.0..2.0_f64, y in -1.0..1.0_f64, theta in 5.0..80.0_f64) {
        let cam = camera(theta);
        let d = cam.direction(Projection::Perspective, x, y).expect("always a ray");
        let pinhole = cam.f + theta.to_radians().tan() * (x * cam.r + y * cam.u);
        prop_assert!((d.normalize() - pinhole.normalize()).length() < 1e-12);
    }

    #[test]
    fn fish_eye_is_unit_inside_the_disc_and_undefined_outside(x in -1.5..1.5_f64, y in -1.5..1.5_f64) {
        let cam = camera(30.0);
        match cam.direction(Projection::FishEye, x, y) {
            Some(d) => {
                prop_assert!(x * x + y * y <= 1.0);
                prop_assert!((d.length() - 1.0).abs() < 1e-12);
                // Its angle from f grows with the distance from the centre: sin = √(x² + y²).
                prop_assert!((d.cross(cam.f).length() - x.hypot(y)).abs() < 1e-9);
            }
            None => prop_assert!(x * x + y * y > 1.0),
        }
    }

    #[test]
    fn cylindrical_turns_by_x_theta(x in -1.5..1.5_f64, y in -1.0..1.0_f64, theta in 5.0..80.0_f64) {
        let cam = camera(theta);
        let d = cam.direction(Projection::Cylindrical, x, y).expect("always a ray");
        let across = d.dot(cam.r).atan2(d.dot(cam.f));
        prop_assert!((across - x * theta.to_radians()).abs() < 1e-9);
        prop_assert!((d.dot(cam.u) - y * theta.to_radians().tan()).abs() < 1e-9);
    }
}

#[test]
fn every_pixel_gets_one_ray_and_the_chosen_one_comes_first() {
    for projection in ["perspective", "fisheye", "cylindrical"] {
        let mut l = RayGeneration::default();
        l.set_param("projection", projection).expect("projection");
        let t = l.trace();
        let s = l.screen();
        assert_eq!(t.pixels.len() as i64, s.width * s.height, "{projection}");
        let seen: HashSet<(i64, i64)> = t.pixels.iter().map(|f| (f.x, f.y)).collect();
        assert_eq!(seen.len(), t.pixels.len(), "{projection}: a pixel twice");
        assert_eq!((t.pixels[0].x, t.pixels[0].y), l.pixel);
    }
}

#[test]
fn the_middle_pixel_looks_straight_ahead() {
    let mut l = RayGeneration::default();
    set_inputs(&mut l, "width=33 height=25 px=16 py=12");
    let cam = l.camera();
    let [x, y] = Camera::ndc(16, 12, 33, 25);
    assert!(x.abs() < 1e-12 && y.abs() < 1e-12);
    for p in [
        Projection::Perspective,
        Projection::FishEye,
        Projection::Cylindrical,
    ] {
        let d = cam.direction(p, x, y).expect("a ray");
        assert!((d.normalize() - cam.f).length() < 1e-12, "{p:?}");
    }
}
