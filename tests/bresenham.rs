//! The integer-only DDA (§1.6.4) against hand-worked cases, exact arithmetic and the float DDA.

use pixelstep::algo::bresenham::{bresenham, Variant};
use pixelstep::algo::dda_line::{dda_line, line_point};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;

const VARIANTS: [Variant; 2] = [Variant::Divide, Variant::NoDivide];

fn run(a: (i64, i64), b: (i64, i64), v: Variant, screen: Screen) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    bresenham(a, b, v, screen, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

fn float_dda(a: (i64, i64), b: (i64, i64), screen: Screen) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    let p = |q: (i64, i64)| line_point(q.0 as f64, q.1 as f64, [0.0; 3]);
    dda_line(p(a), p(b), screen, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// The DDA in exact rational arithmetic: at each whole i in [p1_i, p2_i) on the screen, the
/// pixel ⌊q_j + ½⌋ with q_j = p1_j + (i − p1_i)·Δj/Δi. Also says whether q_j + ½ was whole.
fn exact(a: (i64, i64), b: (i64, i64), screen: Screen) -> Vec<((i64, i64), bool)> {
    let i_axis = usize::from((b.0 - a.0).abs() <= (b.1 - a.1).abs());
    let get = |p: (i64, i64), k: usize| if k == 0 { p.0 } else { p.1 };
    let (p1, p2) = if get(b, i_axis) < get(a, i_axis) {
        (b, a)
    } else {
        (a, b)
    };
    let j_axis = 1 - i_axis;
    let (di, dj) = (
        get(p2, i_axis) - get(p1, i_axis),
        get(p2, j_axis) - get(p1, j_axis),
    );
    let mut out = Vec::new();
    for i in get(p1, i_axis).max(0)..get(p2, i_axis).min(screen.size(i_axis)) {
        // 2Δi·(q_j + ½) = 2(p1_j·Δi + (i − p1_i)·Δj) + Δi
        let twice = 2 * (get(p1, j_axis) * di + (i - get(p1, i_axis)) * dj) + di;
        let j = twice.div_euclid(2 * di);
        let tie = twice.rem_euclid(2 * di) == 0;
        let px = if i_axis == 0 { (i, j) } else { (j, i) };
        if screen.contains(px.0, px.1) {
            out.push((px, tie));
        }
    }
    out
}

#[test]
fn hand_worked_lines() {
    let screen = Screen::new(32, 32);
    for v in VARIANTS {
        // Δy = 6 (x major here), Δx = 3: b goes 0, 3, 0, 3 …; 2b ≥ 6 at b = 3 rounds up.
        assert_eq!(
            run((0, 0), (6, 3), v, screen),
            [(0, 0), (1, 1), (2, 1), (3, 2), (4, 2), (5, 3)],
            "{v:?}"
        );
        // Falling: Δx = −3. Floor division gives i = −1, r = 3 (C's `%` would give −3).
        assert_eq!(
            run((0, 3), (6, 0), v, screen),
            [(0, 3), (1, 3), (2, 2), (3, 2), (4, 1), (5, 1)],
            "{v:?}"
        );
        // Steep, given top end first: rows 0..4, x = ¼ steps, ½ rounds up.
        assert_eq!(
            run((1, 4), (0, 0), v, screen),
            [(0, 0), (0, 1), (1, 2), (1, 3)],
            "{v:?}"
        );
        assert_eq!(run((3, 3), (3, 3), v, screen), [], "{v:?}: zero length");
    }
}

#[test]
fn starts_on_screen_and_stops_at_its_edge() {
    let screen = Screen::new(10, 10);
    for v in VARIANTS {
        let px = run((-1000, 2), (1000, 7), v, screen);
        assert_eq!(px.len(), 10, "{v:?}: one pixel per on-screen column");
        let expected: Vec<(i64, i64)> = exact((-1000, 2), (1000, 7), screen)
            .into_iter()
            .map(|(p, _)| p)
            .collect();
        assert_eq!(px, expected, "{v:?}");
        let mut t = Trace::default();
        bresenham((i64::MIN, 0), (i64::MAX, 3), v, screen, &mut t);
        assert!(t.len() < 200 && !t.capped, "{v:?}: {} steps", t.len());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn both_listings_equal_the_exact_dda(
        ax in -40_i64..80, ay in -40_i64..80, bx in -40_i64..80, by in -40_i64..80,
    ) {
        let screen = Screen::new(64, 64);
        let expected: Vec<(i64, i64)> = exact((ax, ay), (bx, by), screen).into_iter().map(|(p, _)| p).collect();
        for v in VARIANTS {
            prop_assert_eq!(run((ax, ay), (bx, by), v, screen), expected.clone());
        }
    }

    #[test]
    fn the_float_dda_agrees_except_where_round_off_meets_a_tie(
        ax in 0_i64..400, ay in 0_i64..400, bx in 0_i64..400, by in 0_i64..400,
    ) {
        let screen = Screen::new(512, 512);
        let exact = exact((ax, ay), (bx, by), screen);
        let float = float_dda((ax, ay), (bx, by), screen);
        let ints = run((ax, ay), (bx, by), Variant::NoDivide, screen);
        prop_assert_eq!(float.len(), ints.len());
        for ((&f, &n), &(_, tie)) in float.iter().zip(&ints).zip(&exact) {
            prop_assert!(f == n || tie, "float {:?} vs integer {:?} away from a tie", f, n);
        }
    }

    #[test]
    fn traced_equals_untraced(ax in -5_i64..40, ay in -5_i64..40, bx in -5_i64..40, by in -5_i64..40) {
        for v in VARIANTS {
            let mut plain: Vec<Fragment> = Vec::new();
            let mut traced = Trace::default();
            bresenham((ax, ay), (bx, by), v, Screen::new(32, 32), &mut plain);
            bresenham((ax, ay), (bx, by), v, Screen::new(32, 32), &mut traced);
            prop_assert_eq!(&plain, &traced.pixels);
        }
    }
}
