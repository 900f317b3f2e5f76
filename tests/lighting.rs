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
    Specular::Phong { n: 20.0 },
    Specular::BlinnPhong { n: 40.0 },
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
        Specular::BlinnPhong { n: 30.0 },
        Specular::Gaussian { m: 4.0 },
        Specular::Phong { n: 30.0 },
    ] {
        let at = specular(s, &Geometry::new(h, l, e));
        let off = specular(s, &Geometry::new(DVec3::Z, l, e));
        assert!((at - 1.0).abs() < 1e-12 && off < at, "{s:?}");
    }
}
