//! The photon-map lesson (§2.7): its gathered numbers against the photons counted directly,
//! its shadow and caustic, and its refusals.

use pixelstep::algo::photon::{direct, shoot, PhotonMap, Setup};
use pixelstep::lessons::photon_map::PhotonMapLesson;
use pixelstep::lessons::Lesson;

use glam::DVec3;

fn setup(l: &PhotonMapLesson) -> Setup {
    Setup {
        light: DVec3::new(l.light[0], l.light[1], 0.0),
        intensity: 40.0,
        centre: DVec3::new(l.centre[0], l.centre[1], 0.0),
        radius: 0.8,
        ior: l.ior.parse().expect("present"),
    }
}

#[test]
fn the_gathered_pixel_counts_the_photons_within_r() {
    for (radius, px, py) in [("0.2", 11, 12), ("0.1", 12, 12), ("0.4", 5, 18)] {
        let mut l = PhotonMapLesson::default();
        l.set_param("radius", radius).expect("a valid input");
        l.set_param("px", &px.to_string()).expect("a valid input");
        l.set_param("py", &py.to_string()).expect("a valid input");
        let r = l.result().expect("present");
        let (photons, _) = shoot(&setup(&l), 2000, 1);
        let at = [
            -2.4 + (f64::from(px) + 0.5) * 0.2,
            -2.4 + (f64::from(py) + 0.5) * 0.2,
        ];
        let rr: f64 = radius.parse().expect("present");
        let near: Vec<_> = photons
            .iter()
            .filter(|p| (p.at[0] - at[0]).hypot(p.at[1] - at[1]) <= rr)
            .collect();
        assert_eq!(r["photons_within_r"], near.len());
        let want = near.iter().map(|p| p.power).sum::<f64>() / (std::f64::consts::PI * rr * rr);
        let got = r["caustic_irradiance"].as_f64().expect("present");
        assert!(
            (got - want).abs() <= 1e-12 * want.max(1.0),
            "{got} vs {want}"
        );
    }
}

#[test]
fn the_shadow_is_dark_by_direct_light_and_filled_by_photons() {
    let mut l = PhotonMapLesson::default();
    // Pixel (11, 12) is under the sphere, in its shadow.
    let r = l.result().expect("present");
    assert_eq!(r["in_shadow"], true);
    assert_eq!(r["direct_irradiance"], 0.0);
    assert!(r["caustic_irradiance"].as_f64().expect("present") > 1.0);
    // The shown colour follows `show`.
    for (show, dark) in [("direct", true), ("caustic", false), ("both", false)] {
        l.set_param("show", show).expect("a valid input");
        let t = l.trace();
        let step = t.steps.iter().find(|s| s.line == 9).expect("present");
        let c = match step.var("colour").expect("present") {
            pixelstep::trace::Value::Vector { values, .. } => values.to_vec(),
            v => panic!("{v:?}"),
        };
        assert_eq!(c.iter().all(|&v| v == 0.0), dark, "{show}: {c:?}");
    }
    // Out in the open the direct light is the inverse-square law and no photon lands.
    let s = setup(&l);
    let (e, blocked) = direct(&s, [2.2, 2.2]);
    assert!(!blocked);
    let to = s.light - DVec3::new(2.2, 0.0, 2.2);
    assert!((e - 40.0 * to.normalize().y / to.length_squared()).abs() < 1e-12);
    let map = PhotonMap::new(shoot(&s, 2000, 1).0, 0.2);
    assert_eq!(map.within([2.2, 2.2], 0.2).len(), 0);
}

#[test]
fn lines_8_and_9_show_what_their_formulas_give() {
    // Line 8 is the radiance ρ/π·(direct + caustic), linear; line 9 encodes it for the screen:
    // min(L, 1)^(1/2.2), tinted. Each shows its own value (the review found line 8 showing
    // line 9's).
    for index in ["1.0", "1.5"] {
        let mut l = PhotonMapLesson::default();
        l.set_param("index", index).expect("a valid input");
        let t = l.trace();
        let at = |line: u32| t.steps.iter().find(|s| s.line == line).expect("present");
        let num = |line: u32, name: &str| match at(line).var(name) {
            Some(pixelstep::trace::Value::Num(v)) => *v,
            v => panic!("line {line} {name}: {v:?}"),
        };
        let (caustic, direct, rho) = (num(6, "caustic"), num(7, "direct"), num(8, "ρ"));
        let radiance = num(8, "L");
        let want = rho / std::f64::consts::PI * (direct + caustic);
        assert!((radiance - want).abs() <= 1e-12, "{radiance} vs {want}");
        let shown = match at(9).var("colour") {
            Some(pixelstep::trace::Value::Vector { values, .. }) => values.to_vec(),
            v => panic!("{v:?}"),
        };
        let v = radiance.min(1.0).powf(1.0 / 2.2);
        for (got, tint) in shown.iter().zip([1.0, 0.97, 0.9]) {
            assert!((got - v * tint).abs() <= 1e-12, "{got} vs {}", v * tint);
        }
        // The pixel it writes is line 9's colour.
        let k = t.steps.iter().position(|s| s.line == 9).expect("present");
        let f = t.pixels_at(k).last().expect("written");
        assert_eq!(f.rgba[..3].to_vec(), shown);
    }
}

#[test]
fn every_photon_is_a_step_and_every_floor_pixel_a_pixel() {
    let l = PhotonMapLesson::default();
    let t = l.trace();
    let photons = t.steps.iter().filter(|s| s.line == 4).count();
    assert_eq!(photons, 2000);
    assert_eq!(t.pixels.len(), 24 * 24);
    assert_eq!(
        t.steps.iter().filter(|s| s.line == 2).count(),
        3,
        "three in detail"
    );
}

#[test]
fn the_light_cannot_enter_the_sphere() {
    let mut l = PhotonMapLesson::default();
    l.set_param("lx", "0").expect("a valid input");
    let before = l.clone();
    assert!(l.set_param("ly", "1.7").is_err(), "inside the sphere");
    assert_eq!(l, before, "a refused input changes nothing");
    for (name, text) in [
        ("photons", "0"),
        ("photons", "100000"),
        ("lx", "NaN"),
        ("ly", "inf"),
        ("cy", "0.2"),
        ("index", "0.5"),
        ("radius", "-1"),
        ("px", "24"),
    ] {
        assert!(l.set_param(name, text).is_err(), "{name}={text}");
    }
    // Dragging the light onto the sphere's centre is refused; the handle stays.
    let handles = l.handles();
    let at = l.light;
    l.drag(0, handles[1].at);
    assert_eq!(l.light, at);
    l.drag(0, [f64::NAN, 3.0]);
    assert_eq!(l.light, at);
    // A click picks a floor pixel, not a point of the side view.
    let pick = l.pick().expect("present");
    l.drag(pick, [3.4, 20.6]);
    assert_eq!(l.pixel, (3, 21));
    l.drag(pick, [30.0, 5.0]);
    assert_eq!(l.pixel, (3, 21));
}
