//! Forward differences (§1.6.2) against the booklet's tables and direct evaluation.

use pixelstep::algo::forward_diff::{forward_diff, Cubic};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace, Value};
use proptest::prelude::*;

const BIG: Screen = Screen {
    width: 64,
    height: 64,
};

fn plot(cubic: Cubic, xs: i64, xe: i64) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    forward_diff(cubic, xs, xe, BIG, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

fn num(step: &pixelstep::trace::Step, name: &str) -> f64 {
    match step.var(name) {
        Some(Value::Num(v)) => *v,
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn the_booklets_tables() {
    // f(t) = 2t + 1 for t = 0 … 5: 1 3 5 7 9 11, differences all 2.
    let linear = Cubic {
        a: 0.0,
        b: 0.0,
        c: 2.0,
        d: 1.0,
    };
    assert_eq!(
        plot(linear, 0, 6),
        [(0, 1), (1, 3), (2, 5), (3, 7), (4, 9), (5, 11)]
    );
    // f(t) = t² − 1 for t = 1 … 6: 0 3 8 15 24 35; f_t starts at 3 (not 1: ERRATA 10), f_tt = 2.
    let square = Cubic {
        a: 0.0,
        b: 1.0,
        c: 0.0,
        d: -1.0,
    };
    assert_eq!(
        plot(square, 1, 7),
        [(1, 0), (2, 3), (3, 8), (4, 15), (5, 24), (6, 35)]
    );
    let mut t = Trace::default();
    forward_diff(square, 1, 7, BIG, &mut t);
    let start = t.steps.iter().find(|s| s.line == 4).expect("line 4");
    assert_eq!(
        (
            num(start, "y0"),
            num(start, "y′0"),
            num(start, "y″0"),
            num(start, "y‴0")
        ),
        (0.0, 3.0, 2.0, 0.0)
    );
    let firsts: Vec<f64> = t
        .steps
        .iter()
        .filter(|s| s.line == 7)
        .map(|s| num(s, "y′0"))
        .collect();
    assert_eq!(firsts, [3.0, 5.0, 7.0, 9.0, 11.0, 13.0]);
}

#[test]
fn the_third_difference_is_6a() {
    let mut t = Trace::default();
    forward_diff(
        Cubic {
            a: 0.5,
            b: -2.0,
            c: 1.0,
            d: 3.0,
        },
        2,
        9,
        BIG,
        &mut t,
    );
    let start = t.steps.iter().find(|s| s.line == 4).expect("line 4");
    assert_eq!(num(start, "y‴0"), 3.0);
}

#[test]
fn steep_curves_leave_gaps_one_pixel_per_column() {
    // y = 3x: one pixel per column, rows 0, 3, 6 …
    let px = plot(
        Cubic {
            a: 0.0,
            b: 0.0,
            c: 3.0,
            d: 0.0,
        },
        0,
        5,
    );
    assert_eq!(px, [(0, 0), (1, 3), (2, 6), (3, 9), (4, 12)]);
}

#[test]
fn off_screen_columns_are_skipped_and_the_walk_is_bounded() {
    let mut t = Trace::default();
    forward_diff(
        Cubic {
            a: 1.0,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        },
        -100_000,
        100_000,
        Screen::new(16, 16),
        &mut t,
    );
    assert!(t.len() < 16 * 6 + 10, "{} steps", t.len());
    assert!(t
        .pixels
        .iter()
        .all(|f| (0..16).contains(&f.x) && (0..16).contains(&f.y)));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn integer_coefficients_match_direct_evaluation_exactly(
        a in -5_i32..=5, b in -20_i32..=20, c in -50_i32..=50, d in -100_i32..=100, xs in -10_i64..30,
    ) {
        let cubic = Cubic { a: a.into(), b: b.into(), c: c.into(), d: d.into() };
        let mut t = Trace::default();
        forward_diff(cubic, xs, xs + 40, BIG, &mut t);
        for s in t.steps.iter().filter(|s| s.line == 7) {
            prop_assert_eq!(num(s, "y0"), num(s, "direct a x³ + b x² + c x + d"));
        }
    }

    #[test]
    fn real_coefficients_stay_within_round_off(
        a in -0.1..0.1_f64, b in -1.0..1.0_f64, c in -5.0..5.0_f64, d in -10.0..10.0_f64,
    ) {
        let cubic = Cubic { a, b, c, d };
        let mut plain: Vec<Fragment> = Vec::new();
        let mut t = Trace::default();
        forward_diff(cubic, 0, 60, BIG, &mut t);
        forward_diff(cubic, 0, 60, BIG, &mut plain);
        prop_assert_eq!(&plain, &t.pixels);
        for s in t.steps.iter().filter(|s| s.line == 7) {
            let (y0, direct) = (num(s, "y0"), num(s, "direct a x³ + b x² + c x + d"));
            prop_assert!((y0 - direct).abs() <= 1e-9 * direct.abs().max(1.0), "{} vs {}", y0, direct);
        }
    }
}
