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

mod lesson {
    use pixelstep::lessons::perspective::{Perspective, LISTING};
    use pixelstep::lessons::{Lesson, Mark};
    use pixelstep::trace::Value;

    #[test]
    fn the_lines_that_change_algorithm_1_1_carry_a_diamond() {
        // Line 3's stop, line 4's and line 6's §1.8 clip, line 8's rounding: each a ◆.
        for (n, word) in [(3, "ERRATA 4a"), (4, "§1.8"), (6, "§1.8"), (8, "ERRATA 4b")] {
            let l = LISTING.iter().find(|l| l.number == n).expect("line");
            assert!(l.fix.is_some_and(|f| f.contains(word)), "line {n}");
        }
        let six = LISTING.iter().find(|l| l.number == 6).expect("line 6");
        assert!(six.text.contains("min(p2′_i, size_i)"));
    }

    #[test]
    fn q_is_never_named_where_an_end_is_named() {
        // The defaults: p0 at (2, 4) and p1 at (18, 4); q starts on p0 (line 5) and ends on
        // p1 (the last line 9 and 6). The handles' names sit beside the handles, so q's
        // name must not sit beside q there.
        let l = Perspective::default();
        let ends = l.handles().iter().map(|h| h.at).collect::<Vec<_>>();
        assert_eq!(ends, [[2.0, 4.0], [18.0, 4.0]]);
        let t = l.trace();
        let (mut moved, mut plain) = (0, 0);
        for step in &t.steps {
            let marks = l.marks(step);
            for m in &marks {
                match m {
                    Mark::Point { at, label: "q", .. } => {
                        plain += 1;
                        for e in &ends {
                            assert!(
                                (at[0] - e[0]).abs() >= 1.0 || (at[1] - e[1]).abs() >= 1.0,
                                "line {}: q named at {at:?}, on an end",
                                step.line
                            );
                        }
                    }
                    Mark::Label { at, text } if text == "q" => {
                        moved += 1;
                        for e in &ends {
                            let d = (at[0] - e[0]).hypot(at[1] - e[1]);
                            assert!(d > 0.8, "line {}: q's name {d} from an end", step.line);
                        }
                    }
                    _ => {}
                }
            }
        }
        assert!(moved >= 2 && plain > 10, "{moved} {plain}");
    }

    #[test]
    fn q_steps_to_the_far_end_within_round_off() {
        // Worked by hand for x1 = 45 (so that dp has no short binary form): p1′ = (2, 4, 1,
        // 1, 1, 0), p2′ = (15, 4, 1/3, 1/3, 0, 1/3), Δx′ = 13, dp = Δp′ ÷ 13. After 13 steps
        // q sits on p2′ (the excluded end) and the loop stops; its g/w is 0 but for the
        // round-off of adding dp 13 times (the review's −2.5e−16 is of this kind), which
        // must stay at that size.
        let mut l = Perspective::default();
        l.set_param("x1", "45").expect("valid");
        let t = l.trace();
        let last_q = t
            .steps
            .iter()
            .rev()
            .find_map(|s| match s.var("q") {
                Some(Value::Vector { values, .. }) => Some(values.to_vec()),
                _ => None,
            })
            .expect("q");
        let want = [15.0, 4.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 3.0];
        assert_eq!(last_q[0], 15.0);
        for (got, want) in last_q.iter().zip(want) {
            assert!((got - want).abs() < 1e-14, "{last_q:?} vs {want:?}");
        }
        assert_eq!(t.pixels.len(), 13, "x = 2, …, 14");
        // The last pixel written, x = 14: k = 12/13 of the way in p′, so 1/w = 1 − (2/3)k =
        // 5/13, g/w = 1 − k = 1/13 and g = (1/13) ÷ (5/13) = 1/5.
        let last = t.pixels.last().expect("a pixel");
        assert_eq!((last.x, last.y), (14, 4));
        assert!((last.rgba[1] - 0.2).abs() < 1e-12, "{:?}", last.rgba);
    }
}
