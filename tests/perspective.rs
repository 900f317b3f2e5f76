//! Perspective-correct interpolation (§1.6.1): the booklet's worked example, corrected, and
//! agreement with interpolation along the 3-D segment itself.

use pixelstep::algo::perspective::{from_hyperbolic, perspective_line, to_hyperbolic, HPoint};
use pixelstep::algo::{PVec, Screen};
use pixelstep::trace::{Fragment, Trace, Value};
use proptest::prelude::*;

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
}

#[test]
fn the_worked_example_step_by_step() {
    let p0: HPoint = PVec([-1.0, 0.0, 1.0, 1.0, 1.0, 0.0]);
    let p1: HPoint = PVec([3.0, 0.0, 3.0, 1.0, 0.0, 1.0]);
    let a = to_hyperbolic(&p0).expect("w > 0");
    let b = to_hyperbolic(&p1).expect("w > 0");
    assert!(close(&a.0, &[-1.0, 0.0, 1.0, 1.0, 1.0, 0.0]));
    assert!(close(
        &b.0,
        &[1.0, 0.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 3.0]
    ));
    let dp = (b - a) / (b[0] - a[0]);
    assert!(close(
        &dp.0,
        &[1.0, 0.0, -1.0 / 3.0, -1.0 / 3.0, -0.5, 1.0 / 6.0]
    ));
    let middle = a + dp;
    assert!(close(
        &middle.0,
        &[0.0, 0.0, 2.0 / 3.0, 2.0 / 3.0, 0.5, 1.0 / 6.0]
    ));
    // Mapped back: (0, 0, 3/2, 1, ¾, ¼), not the printed (0, 0, 1, ¾, 0, ¼) (ERRATA 9).
    assert!(close(
        &from_hyperbolic(&middle).0,
        &[0.0, 0.0, 1.5, 1.0, 0.75, 0.25]
    ));
}

#[test]
fn the_lessons_preset_shows_the_corrected_middle_pixel() {
    let mut t = Trace::default();
    let p0: HPoint = PVec([2.0, 4.0, 1.0, 1.0, 1.0, 0.0]);
    let p1: HPoint = PVec([54.0, 12.0, 3.0, 1.0, 0.0, 1.0]);
    perspective_line(p0, p1, Screen::new(24, 9), &mut t);
    let at10 = t.pixels.iter().find(|f| f.x == 10).expect("pixel 10");
    assert!(
        close(&at10.rgba, &[1.0, 0.75, 0.25, 1.0]),
        "{:?}",
        at10.rgba
    );
    let step = t
        .steps
        .iter()
        .find(|s| s.line == 8 && s.var("pixel") == Some(&Value::Pixel(10, 4)))
        .expect("step");
    let Some(Value::Vector { values, .. }) = step.var("recovered") else {
        panic!("recovered")
    };
    assert!((values[2] - 1.5).abs() < 1e-12, "w = {}", values[2]);
    let Some(Value::Vector { values, .. }) = step.var("linear (wrong) colour") else {
        panic!("linear")
    };
    assert!(
        close(values, &[1.0, 0.5, 0.5]),
        "the linear colour is the screen midpoint's"
    );
}

#[test]
fn bad_w_draws_nothing_and_says_why() {
    let mut t = Trace::default();
    perspective_line(
        PVec([0.0, 0.0, 0.0, 1.0, 1.0, 1.0]),
        PVec([5.0, 0.0, 1.0, 0.0, 0.0, 0.0]),
        Screen::new(8, 8),
        &mut t,
    );
    assert!(t.pixels.is_empty());
    assert!(matches!(t.steps[0].var("stopped"), Some(Value::Text(_))));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn colours_match_interpolation_along_the_3d_segment(
        x0 in 0.0..30.0_f64, x1 in 0.0..30.0_f64, y0 in 0.0..10.0_f64, y1 in 0.0..10.0_f64,
        w0 in 0.5..4.0_f64, w1 in 0.5..4.0_f64, r0 in 0.0..1.0_f64, r1 in 0.0..1.0_f64,
    ) {
        // Screen positions (x/w, y/w); pre-multiply so the ends land where generated.
        let p0: HPoint = PVec([x0 * w0, y0 * w0, w0, r0, 0.0, 1.0]);
        let p1: HPoint = PVec([x1 * w1, y1 * w1, w1, r1, 1.0, 0.0]);
        let mut out: Vec<Fragment> = Vec::new();
        perspective_line(p0, p1, Screen::new(32, 32), &mut out);
        let steps_in_x = (x1 - x0).abs() > (y1 - y0).abs();
        for f in &out {
            // The 3-D parameter s whose projection is this pixel's coordinate along i:
            // (a0 + s·(a1 − a0)) / (w0 + s·(w1 − w0)) = X, with a = x·w (or y·w).
            let (a0, a1, target) = if steps_in_x {
                (x0 * w0, x1 * w1, f.x as f64)
            } else {
                (y0 * w0, y1 * w1, f.y as f64)
            };
            let s = (target * w0 - a0) / ((a1 - a0) - target * (w1 - w0));
            let r = r0 + s * (r1 - r0);
            prop_assert!((f.rgba[0] - r.clamp(0.0, 1.0)).abs() < 1e-9, "r {} vs {}", f.rgba[0], r);
            prop_assert!((f.rgba[1] - s.clamp(0.0, 1.0)).abs() < 1e-9);
        }
    }
}
