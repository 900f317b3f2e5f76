//! The ray tracer (§2.6): ray trees obey reflection and Snell's law, the offset removes acne,
//! and every pixel gets one tree.

use std::collections::HashSet;

use glam::DVec3;
use pixelstep::algo::rays::Ray;
use pixelstep::algo::raytrace::{demo_scene, trace, Kind, Node};
use pixelstep::lessons::raytrace::Raytrace;
use pixelstep::lessons::Lesson;

fn tree(ray: Ray) -> Vec<Node> {
    let mut nodes = Vec::new();
    trace(
        &demo_scene(),
        ray,
        Kind::Primary,
        0,
        true,
        &mut Some(&mut nodes),
    );
    nodes
}

#[test]
fn refraction_into_the_glass_sphere_obeys_snell() {
    let c = DVec3::new(0.9, 0.8, 0.2);
    let mut checked = 0;
    for k in 0..50 {
        let off = DVec3::new(0.01 * f64::from(k) - 0.25, 0.1, 0.0);
        let ray = Ray {
            origin: DVec3::new(0.9, 0.9, -4.0),
            dir: (c + off - DVec3::new(0.9, 0.9, -4.0)).normalize(),
        };
        let nodes = tree(ray);
        if nodes[0].object != "glass sphere" {
            continue;
        }
        let hit = nodes[0].hit.expect("a hit");
        let into = nodes
            .iter()
            .find(|n| n.kind == Kind::Refraction)
            .expect("refracted");
        let n = hit.normal;
        let sin1 = ray.dir.normalize().cross(n).length();
        let sin2 = into.ray.dir.normalize().cross(n).length();
        assert!((sin1 - 1.5 * sin2).abs() < 1e-9, "{sin1} vs 1.5 × {sin2}");
        assert!(into.ray.dir.dot(n) < 0.0, "into the sphere");
        checked += 1;
    }
    assert!(checked > 20, "{checked}");
}

#[test]
fn mirror_reflection_keeps_equal_angles() {
    let c = DVec3::new(-1.4, 1.0, 2.0);
    for k in 0..20 {
        let target = c + DVec3::new(0.03 * f64::from(k) - 0.3, 0.2, -0.5);
        let origin = DVec3::new(-1.0, 1.5, -4.0);
        let ray = Ray {
            origin,
            dir: (target - origin).normalize(),
        };
        let nodes = tree(ray);
        if nodes[0].object != "mirror sphere" {
            continue;
        }
        let n = nodes[0].hit.expect("hit").normal;
        let out = nodes
            .iter()
            .find(|n| n.kind == Kind::Reflection)
            .expect("reflected");
        let d = ray.dir.normalize();
        assert!(
            (out.ray.dir.dot(n) + d.dot(n)).abs() < 1e-12,
            "equal angles"
        );
        assert!((out.ray.dir.length() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn every_pixel_gets_one_tree_and_the_result_exports_it() {
    let l = Raytrace::default();
    let t = l.trace();
    assert_eq!(t.pixels.len(), 24 * 18);
    let seen: HashSet<(i64, i64)> = t.pixels.iter().map(|f| (f.x, f.y)).collect();
    assert_eq!(seen.len(), t.pixels.len());
    let r = l.result().expect("a result");
    let rays = r["rays"].as_array().expect("rays");
    assert_eq!(rays[0]["kind"], "primary");
    assert!(rays.iter().any(|x| x["kind"] == "shadow"));
}

#[test]
fn without_the_offset_more_of_the_image_is_in_shadow() {
    let mut off = Raytrace::default();
    off.set_param("offset", "off").expect("offset");
    let dark = |l: &Raytrace| {
        l.trace()
            .pixels
            .iter()
            .filter(|f| f.rgba[0] + f.rgba[1] + f.rgba[2] < 0.6)
            .count()
    };
    assert!(dark(&off) > dark(&Raytrace::default()));
}

#[test]
fn the_room_preset_traces_its_own_scene() {
    let mut l = Raytrace::default();
    l.set_param("scene", "room").expect("a preset");
    l.set_param("px", "6").expect("a valid input");
    l.set_param("py", "2").expect("a valid input");
    let r = l.result().expect("a tree");
    assert_eq!(r["rays"][0]["object"], "floor");
    // In the sphere's shadow: the shadow ray stops at the sphere, only ambient is left.
    assert_eq!(r["rays"][1]["kind"], "shadow");
    assert_eq!(r["rays"][1]["object"], "sphere");
    assert!(l.set_param("scene", "cornell").is_err());
}
