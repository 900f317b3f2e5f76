//! Refraction (§2.6.3): Snell's law, unit length, total internal reflection, equal angles.

use glam::DVec3;
use pixelstep::algo::refract::{reflect, refract};
use proptest::prelude::*;

fn unit() -> impl Strategy<Value = DVec3> {
    [-1.0..1.0_f64, -1.0..1.0_f64, -1.0..1.0_f64]
        .prop_map(DVec3::from_array)
        .prop_filter("not tiny", |v| v.length() > 0.1)
        .prop_map(DVec3::normalize)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]

    #[test]
    fn snell_holds_or_the_ray_is_reflected(e in unit(), n in unit(), n1 in 1.0..2.5_f64, n2 in 1.0..2.5_f64) {
        let a = e.dot(n);
        prop_assume!(a.abs() > 1e-6);
        let bent = refract(e, n, n1, n2, &mut ()).expect("valid input");
        let d = bent.direction;
        prop_assert!((d.length() - 1.0).abs() < 1e-9, "‖d‖ = {}", d.length());
        // The normal facing the incoming side, and the angles against it.
        let m = if a < 0.0 { -n } else { n };
        let sin1 = e.cross(m).length();
        // In the plane of e and n.
        prop_assert!(d.dot(e.cross(m)).abs() < 1e-9);
        if bent.reflected {
            prop_assert!(n1 / n2 * sin1 >= 1.0 - 1e-12, "reflected below the critical angle");
            prop_assert!((d - reflect(e, m)).length() < 1e-9);
            // Equal angles on the same side.
            prop_assert!((d.dot(m) - e.dot(m)).abs() < 1e-9);
        } else {
            prop_assert!(n1 / n2 * sin1 < 1.0 + 1e-12);
            let sin2 = d.cross(m).length();
            prop_assert!((n1 * sin1 - n2 * sin2).abs() < 1e-9, "{} vs {}", n1 * sin1, n2 * sin2);
            prop_assert!(d.dot(m) < 0.0, "through the surface");
        }
    }
}

#[test]
fn equal_indices_go_straight_through() {
    let e = DVec3::new(0.3, 0.8, 0.1).normalize();
    let b = refract(e, DVec3::Y, 1.33, 1.33, &mut ()).expect("valid");
    assert!(!b.reflected);
    assert!((b.direction + e).length() < 1e-12);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    for (e, n, n1, n2) in [
        (DVec3::ZERO, DVec3::Y, 1.0, 1.5),
        (DVec3::X, DVec3::ZERO, 1.0, 1.5),
        (DVec3::new(f64::NAN, 1.0, 0.0), DVec3::Y, 1.0, 1.5),
        (DVec3::X, DVec3::Y, 0.0, 1.5),
        (DVec3::X, DVec3::Y, 1.0, f64::INFINITY),
    ] {
        assert!(refract(e, n, n1, n2, &mut ()).is_err());
    }
    // Grazing (e ⟂ n) is valid: sin θ1 = 1.
    assert!(refract(DVec3::X, DVec3::Y, 1.0, 1.5, &mut ()).is_ok());
}

#[test]
fn the_listing_as_printed_breaks_snells_law_as_errata_41_says() {
    use pixelstep::algo::refract::refract_read;
    use pixelstep::algo::Reading;
    // 30° from the normal, air into glass.
    let (s, c) = 30.0_f64.to_radians().sin_cos();
    let e = glam::DVec3::new(-s, c, 0.0);
    let printed =
        refract_read(e, glam::DVec3::Y, 1.0, 1.5, Reading::Printed, &mut ()).expect("refracts");
    let corrected =
        refract_read(e, glam::DVec3::Y, 1.0, 1.5, Reading::Corrected, &mut ()).expect("refracts");
    // ERRATA 41: ‖T‖ = 2.15 and sin θ2 = 0.155 as printed; Snell gives 1 and 1/3.
    let sin2 = |t: glam::DVec3| t.cross(glam::DVec3::Y).length() / t.length();
    assert!(
        (printed.direction.length() - 2.15).abs() < 0.005,
        "{}",
        printed.direction.length()
    );
    assert!(
        (sin2(printed.direction) - 0.155).abs() < 0.001,
        "{}",
        sin2(printed.direction)
    );
    assert!((corrected.direction.length() - 1.0).abs() < 1e-12);
    assert!((sin2(corrected.direction) - 1.0 / 3.0).abs() < 1e-12);
}
