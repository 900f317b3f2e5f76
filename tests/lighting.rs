//! Lighting models (§2.5): ranges, back-facing light, limits, and the Beckmann term's
//! normalisation.

use glam::DVec3;
use pixelstep::algo::lighting::{diffuse, specular, Diffuse, Geometry, Specular};
use proptest::prelude::*;

fn unit() -> impl Strategy<Value = DVec3> {
    [-1.0..1.0_f64, -1.0..1.0_f64, -1.0..1.0_f64]
        .prop_map(DVec3::from_array)
        .prop_filter("not tiny", |v| v.length() > 0.1)
        .prop_map(DVec3::normalize)
}

const SPECULARS: [Specular; 5] = [
    Specular::Phong { s: 20.0 },
    Specular::BlinnPhong { s: 40.0 },
    Specular::Gaussian { m: 5.0 },
    Specular::Beckmann { m: 5.0 },
    Specular::CookTorrance { m: 5.0, f0: 0.2 },
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn terms_stay_in_range_and_vanish_for_back_light(n in unit(), l in unit(), e in unit()) {
        let g = Geometry::new(n, l, e);
        let lambert = diffuse(Diffuse::Lambert, &g);
        prop_assert!((0.0..=1.0).contains(&lambert));
        let on = diffuse(Diffuse::OrenNayar { sigma: 0.7 }, &g);
        prop_assert!(on >= 0.0 && on.is_finite());
        let minnaert = diffuse(Diffuse::Minnaert { k: 0.6 }, &g);
        prop_assert!(minnaert >= 0.0, "Minnaert {}", minnaert);
        // Minnaert with k = 1 is Lambert.
        let one = diffuse(Diffuse::Minnaert { k: 1.0 }, &g);
        prop_assert!((one - lambert).abs() < 1e-12, "{} vs {}", one, lambert);
        for s in SPECULARS {
            let v = specular(s, &g);
            prop_assert!(v >= 0.0 && v.is_finite(), "{:?}: {}", s, v);
            if matches!(s, Specular::Phong { .. } | Specular::BlinnPhong { .. } | Specular::Gaussian { .. }) {
                prop_assert!(v <= 1.0 + 1e-12);
            }
        }
        if n.dot(l) <= 0.0 {
            prop_assert_eq!(lambert, 0.0);
            prop_assert_eq!(on, 0.0);
            for s in SPECULARS {
                prop_assert_eq!(specular(s, &g), 0.0);
            }
        }
    }
}

#[test]
fn beckmann_as_printed_integrates_to_pi() {
    // ∫ β(n·h) (n·h) dω over the hemisphere of h = π for the printed (π × normalised) form.
    for m in [1.0, 5.0, 30.0] {
        let steps = 200_000;
        let mut sum = 0.0;
        for k in 0..steps {
            let a = (k as f64 + 0.5) / steps as f64 * std::f64::consts::FRAC_PI_2;
            let h = DVec3::new(a.sin(), 0.0, a.cos());
            // n = z, and l = e = h so that h is the halfway vector.
            let g = Geometry::new(DVec3::Z, h, h);
            let beta = specular(Specular::Beckmann { m }, &g);
            sum += beta * a.cos() * a.sin() * std::f64::consts::FRAC_PI_2 / steps as f64;
        }
        let total = sum * std::f64::consts::TAU;
        assert!(
            (total - std::f64::consts::PI).abs() < 1e-3,
            "m = {m}: {total}"
        );
    }
}

#[test]
fn the_highlights_peak_where_they_should() {
    let l = DVec3::new(0.6, 0.0, 0.8);
    let e = DVec3::Z;
    let h = (l + e).normalize();
    // Blinn–Phong and the Gaussian peak at n = h, Phong where r = e (also n = h here).
    for s in [
        Specular::BlinnPhong { s: 30.0 },
        Specular::Gaussian { m: 4.0 },
        Specular::Phong { s: 30.0 },
    ] {
        let at = specular(s, &Geometry::new(h, l, e));
        let off = specular(s, &Geometry::new(DVec3::Z, l, e));
        assert!((at - 1.0).abs() < 1e-12 && off < at, "{s:?}");
    }
}

mod lesson {
    use pixelstep::lessons::lighting::{Lighting, LISTING};
    use pixelstep::lessons::Lesson;
    use pixelstep::trace::Value;

    #[test]
    fn the_hardness_is_s_and_the_normal_is_n() {
        // One symbol, one meaning: n is the normal, the hardness exponent is s (as in
        // gouraud-phong's ⌊r·e⌋₊^s), on the listing and in the variables.
        for l in &LISTING {
            assert!(!l.text.contains("^n"), "line {}: {}", l.number, l.text);
        }
        let text = |n: u32| LISTING.iter().find(|l| l.number == n).expect("line").text;
        assert!(text(8).contains("⌊r·e⌋₊^s"), "{}", text(8));
        assert!(text(9).contains("⌊h·n⌋₊^s"), "{}", text(9));
        for n in [8, 9] {
            let fix = LISTING.iter().find(|l| l.number == n).and_then(|l| l.fix);
            assert!(fix.is_some_and(|f| f.contains("hardness")), "line {n} ◆");
        }
        for (spec, line) in [("phong", 8), ("blinn-phong", 9)] {
            let mut l = Lighting::default();
            l.set_param("specular", spec).expect("valid");
            l.set_param("hardness", "35").expect("valid");
            let t = l.trace();
            let step = t
                .steps
                .iter()
                .find(|s| s.line == line)
                .expect("the specular line");
            assert_eq!(step.var("s"), Some(&Value::Num(35.0)), "{spec}");
            // The normal n is the vector, not the exponent.
            assert!(matches!(step.var("n"), Some(Value::Vector { .. })));
        }
    }

    #[test]
    fn no_specular_lights_no_specular_line() {
        // Before, specular = none stopped at Phong's line 8 with ls = 0.
        let mut l = Lighting::default();
        l.set_param("specular", "none").expect("valid");
        let t = l.trace();
        assert!((8..=12).all(|n| t.steps.iter().all(|s| s.line != n)));
        let last = t.steps.iter().find(|s| s.line == 13).expect("line 13");
        assert_eq!(last.var("ls"), Some(&Value::Num(0.0)));
    }
}

#[test]
fn line_13_writes_the_chosen_pixel() {
    // A pixel belongs to the step before it: the chosen pixel's colour is line 13's write.
    use pixelstep::lessons::lighting::Lighting;
    use pixelstep::lessons::Lesson;
    let t = Lighting::default().trace();
    let k = t.steps.iter().position(|s| s.line == 13).expect("line 13");
    let before = t.steps[k - 1].pixels();
    assert_eq!(before, 0, "no pixel before line 13");
    let p = &t.pixels[before..t.steps[k].pixels()];
    assert_eq!(p.len(), 1);
    assert_eq!((p[0].x, p[0].y), (8, 12));
}
