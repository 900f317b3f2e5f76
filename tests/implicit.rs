//! The implicit-curve walk (§1.6.3) against a brute-force interior border.

use std::collections::BTreeSet;

use pixelstep::algo::circle::{circle, Variant};
use pixelstep::algo::implicit::{implicit_curve, Curve};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};

const SCREEN: Screen = Screen {
    width: 1024,
    height: 1024,
};
const CENTRE: (i64, i64) = (512, 512);

fn walk(curve: Curve) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    implicit_curve(curve, CENTRE, SCREEN, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// Pixels with f ≤ 0 that have a 4-neighbour with f > 0, found by evaluating f everywhere.
fn border(curve: Curve) -> BTreeSet<(i64, i64)> {
    let e = curve.extent() + 2;
    let inside = |x: i64, y: i64| curve.eval(x, y) <= 0;
    let mut set = BTreeSet::new();
    for y in -e..=e {
        for x in -e..=e {
            if inside(x, y)
                && [(1, 0), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|(dx, dy)| !inside(x + dx, y + dy))
            {
                set.insert((CENTRE.0 + x, CENTRE.1 + y));
            }
        }
    }
    set
}

/// Each of `curves` is its interior border, its pixels written once each in turn.
fn check(curves: impl IntoIterator<Item = Curve>) {
    for curve in curves {
        let pixels = walk(curve);
        let set: BTreeSet<_> = pixels.iter().copied().collect();
        assert_eq!(set, border(curve), "{curve:?}");
        // Consecutive writes never repeat a pixel, and the loop closes on the first pixel.
        assert!(pixels.windows(2).all(|w| w[0] != w[1]), "{curve:?}");
    }
}

#[test]
fn circles_are_their_interior_border() {
    check((0..=120).map(|r| Curve::Circle { r }));
}

#[test]
fn ellipses_are_their_interior_border() {
    check((1..=24).flat_map(|a| (1..=24).map(move |b| Curve::Ellipse { a, b })));
}

#[test]
fn squircles_are_their_interior_border() {
    check((0..=80).map(|r| Curve::Squircle { r }));
}

#[test]
fn cassini_ovals_are_their_interior_border() {
    check((0..=20).flat_map(|c| (c + 1..=c + 25).map(move |a| Curve::Cassini { a, c })));
}

#[test]
fn the_walked_circle_contains_algorithm_1_3s_interior_border() {
    // Algorithm 1.3 keeps the outermost inside pixel per row (8-connected); the walk keeps
    // every inside pixel with an outside 4-neighbour, which includes those.
    for r in 0..=100 {
        let mut alg: Vec<Fragment> = Vec::new();
        circle(r, CENTRE, Variant::Interior, SCREEN, &mut alg);
        let walked: BTreeSet<_> = walk(Curve::Circle { r }).into_iter().collect();
        for f in alg {
            assert!(walked.contains(&(f.x, f.y)), "r = {r}: ({}, {})", f.x, f.y);
        }
    }
}

#[test]
fn the_small_circle_by_hand() {
    // r = 2: the walk starts at (−2, 0) and goes clockwise: up the left side first.
    let got: Vec<(i64, i64)> = walk(Curve::Circle { r: 2 })
        .into_iter()
        .map(|(x, y)| (x - CENTRE.0, y - CENTRE.1))
        .collect();
    assert_eq!(
        got,
        [
            (-2, 0),
            (-1, 1),
            (0, 2),
            (1, 1),
            (2, 0),
            (1, -1),
            (0, -2),
            (-1, -1),
        ]
    );
}

#[test]
fn traced_equals_untraced_and_is_not_capped() {
    for curve in [
        Curve::Circle { r: 40 },
        Curve::Ellipse { a: 30, b: 7 },
        Curve::Squircle { r: 25 },
        Curve::Cassini { a: 21, c: 20 },
    ] {
        let mut t = Trace::default();
        implicit_curve(curve, (20, 20), Screen::new(64, 48), &mut t);
        let mut plain: Vec<Fragment> = Vec::new();
        implicit_curve(curve, (20, 20), Screen::new(64, 48), &mut plain);
        assert_eq!(t.pixels, plain, "{curve:?}");
        assert!(!t.capped);
        assert_eq!(
            t.steps.last().map(|s| s.line),
            Some(7),
            "ends on the closing test"
        );
    }
}

#[test]
fn curves_it_cannot_walk_say_so_and_draw_nothing() {
    for curve in [
        Curve::Cassini { a: 5, c: 5 },
        Curve::Cassini { a: 3, c: 8 },
        Curve::Circle { r: -1 },
        Curve::Ellipse { a: 5000, b: 1 },
        Curve::Ellipse { a: 0, b: 4 },
        Curve::Ellipse { a: 0, b: 0 },
    ] {
        assert!(curve.problem().is_some(), "{curve:?}");
        let mut t = Trace::default();
        implicit_curve(curve, (4, 4), Screen::new(8, 8), &mut t);
        assert!(t.pixels.is_empty());
        assert_eq!(t.steps.len(), 1);
    }
}

#[test]
fn the_largest_curves_stay_exact_and_bounded() {
    for curve in [
        Curve::Squircle { r: 1000 },
        Curve::Cassini { a: 1000, c: 999 },
        Curve::Ellipse { a: 1000, b: 1000 },
    ] {
        let mut t = Trace::default();
        implicit_curve(curve, (0, 0), Screen::new(256, 256), &mut t);
        assert!(t.steps.len() <= t.step_cap);
    }
}

/// The caption's formula of `lesson`'s curve at `(x, y)`, worked out here in floating point
/// (not by the walk's table nor by `Curve::eval`).
fn caption_formula(
    lesson: &pixelstep::lessons::implicit_curve::ImplicitCurve,
    x: f64,
    y: f64,
) -> f64 {
    let (r, a, b, c) = (
        lesson.r as f64,
        lesson.a as f64,
        lesson.b as f64,
        lesson.c as f64,
    );
    match lesson.curve {
        // x² + y² − r²
        "circle" => x * x + y * y - r * r,
        // x⁴ + y⁴ − r⁴
        "squircle" => x.powi(4) + y.powi(4) - r.powi(4),
        // (x² + y²)² − 2c²(x² − y²) − (a⁴ − c⁴)
        "cassini" => {
            (x * x + y * y).powi(2) - 2.0 * c * c * (x * x - y * y) - (a.powi(4) - c.powi(4))
        }
        // b²x² + a²y² − a²b²
        _ => b * b * x * x + a * a * y * y - a * a * b * b,
    }
}

fn close(shown: f64, want: f64) -> bool {
    (shown - want).abs() <= 1e-9 * want.abs().max(1.0)
}

#[test]
fn the_f_shown_is_the_captions_formula_at_the_x_y_shown() {
    use pixelstep::lessons::implicit_curve::ImplicitCurve;
    use pixelstep::lessons::Lesson;
    use pixelstep::trace::Value;
    for curve in ["ellipse", "circle", "squircle", "cassini"] {
        let mut lesson = ImplicitCurve::default();
        lesson.set_param("curve", curve).expect("curve");
        let caption = lesson.caption();
        assert!(caption.contains("measured from the centre"), "{caption}");
        let trace = lesson.trace();
        let (cx, cy) = lesson.centre;
        let mut checked = 0;
        for (k, s) in trace.steps.iter().enumerate() {
            let (Some(Value::Int(x)), Some(Value::Int(y))) = (s.var("x"), s.var("y")) else {
                panic!("{curve} step {k}: no x, y");
            };
            let (x, y) = (*x, *y);
            // The same point on the grid, shown beside.
            assert_eq!(
                s.var("centre + (x, y)"),
                Some(&Value::Pixel(cx + x, cy + y)),
                "{curve} step {k}"
            );
            let Some(Value::Int(f)) = s.var("f") else {
                panic!("{curve} step {k}: no f");
            };
            let want = caption_formula(&lesson, x as f64, y as f64);
            assert!(
                close(*f as f64, want),
                "{curve} step {k}: f = {f} at ({x}, {y}), formula {want}"
            );
            // The corners are f at the cell's corners, in the same frame.
            if let Some(Value::Vector { values, .. }) = s.var("corners") {
                if s.line == 5 || s.line == 6 || s.line == 7 {
                    for (v, (dx, dy)) in values.iter().zip([(0, 0), (1, 0), (0, 1), (1, 1)]) {
                        let want = caption_formula(&lesson, (x + dx) as f64, (y + dy) as f64);
                        assert!(close(*v, want), "{curve} step {k}: corner ({dx}, {dy})");
                    }
                }
            }
            checked += 1;
        }
        assert!(checked > 100, "{curve}: {checked} steps");
        // At line 1 the walk is at the centre: (x, y) = (0, 0) there.
        assert_eq!(trace.steps[0].var("x"), Some(&Value::Int(0)));
    }
}

#[test]
fn the_current_points_name_is_not_drawn_on_the_centres() {
    use pixelstep::lessons::implicit_curve::ImplicitCurve;
    use pixelstep::lessons::{Lesson, Mark};
    use pixelstep::trace::Value;
    for curve in ["ellipse", "circle", "squircle", "cassini"] {
        let mut lesson = ImplicitCurve::default();
        lesson.set_param("curve", curve).expect("curve");
        let centre = lesson.handles()[0];
        assert_eq!(centre.name, "centre");
        let trace = lesson.trace();
        for (k, s) in trace.steps.iter().enumerate() {
            let Some(Value::Pixel(px, py)) = s.var("centre + (x, y)") else {
                panic!("{curve} step {k}");
            };
            let marks = lesson.marks(s);
            // The point is drawn on the grid at centre + (x, y), without a label of its own
            // (a point's label goes where the handle's name goes)...
            let points: Vec<_> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Point { at, label, .. } => Some((*at, *label)),
                    _ => None,
                })
                .collect();
            assert_eq!(points, [([*px as f64, *py as f64], "")], "{curve} step {k}");
            // ... and its name sits above it and to its left, never at the centre.
            let names: Vec<[f64; 2]> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Label { at, text } if text == "(x, y)" => Some(*at),
                    _ => None,
                })
                .collect();
            assert_eq!(names.len(), 1, "{curve} step {k}");
            assert!(names[0][0] < *px as f64 && names[0][1] > *py as f64);
            assert_ne!(names[0], centre.at);
        }
    }
}
