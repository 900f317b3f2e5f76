//! §1.2: the NDC-to-device mapping, both conventions (ERRATA 3).

use pixelstep::lessons::ndc::{Ndc, POINTS};
use pixelstep::lessons::Lesson;
use pixelstep::trace::Value;

fn lesson(range: &str, convention: &str, w: i64, h: i64) -> Ndc {
    let mut l = Ndc::default();
    for (k, v) in [
        ("range", range),
        ("convention", convention),
        ("width", &w.to_string()),
        ("height", &h.to_string()),
    ] {
        l.set_param(k, v).expect("valid");
    }
    l
}

#[test]
fn centres_put_ndc_ends_on_the_screen_edges() {
    let l = lesson("-1..1", "centres", 8, 6);
    assert_eq!(l.to_device(-1.0, 8), -0.5);
    assert_eq!(l.to_device(1.0, 8), 7.5);
    assert_eq!(
        l.to_device(0.0, 8),
        3.5,
        "the NDC centre is the screen's middle"
    );
    assert_eq!(l.to_device(0.0, 6), 2.5);
    let l = lesson("0..1", "centres", 10, 4);
    assert_eq!(l.to_device(0.0, 10), -0.5);
    assert_eq!(l.to_device(1.0, 10), 9.5);
    assert_eq!(l.to_device(0.5, 4), 1.5);
}

#[test]
fn the_booklets_edges_are_half_a_pixel_off() {
    let l = lesson("-1..1", "edges", 8, 6);
    assert_eq!(
        l.to_device(-1.0, 8),
        0.0,
        "NDC −1 lands on pixel 0's centre"
    );
    assert_eq!(
        l.to_device(1.0, 8),
        8.0,
        "NDC 1 lands on the centre of pixel 8, off screen"
    );
    assert_eq!(
        l.to_device(0.0, 8),
        4.0,
        "half a pixel right of the middle, 3.5"
    );
}

#[test]
fn each_pixel_centre_maps_back_to_its_pixel_only_with_centres() {
    for w in 1..=64_i64 {
        let centres = lesson("-1..1", "centres", w, 4);
        let edges = lesson("-1..1", "edges", w, 4);
        for k in 0..w {
            // The NDC of pixel k's centre: k + ½ of W equal parts of [−1, 1].
            let n = -1.0 + 2.0 * (k as f64 + 0.5) / w as f64;
            let s = centres.to_device(n, w);
            assert!((s - k as f64).abs() < 1e-9, "w = {w}, k = {k}: {s}");
            let s = edges.to_device(n, w);
            assert!((s - (k as f64 + 0.5)).abs() < 1e-9, "w = {w}, k = {k}: {s}");
        }
    }
}

#[test]
fn the_trace_names_which_points_are_on_the_screen() {
    let on_screen = |l: &Ndc| -> Vec<(String, bool)> {
        l.trace()
            .steps
            .iter()
            .filter(|s| s.line == 4)
            .map(|s| {
                let name = match s.var("point") {
                    Some(Value::Text(t)) => t.to_string(),
                    _ => String::new(),
                };
                (name, s.var("on the screen") == Some(&Value::Bool(true)))
            })
            .collect()
    };
    let names = |v: &[(String, bool)]| v.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    let c = on_screen(&lesson("-1..1", "centres", 8, 6));
    assert_eq!(names(&c), POINTS);
    // The upper-right corner is the screen's own corner: on no pixel's half-open square. The
    // corner pixels' centres are on the screen.
    assert_eq!(
        c.iter().map(|(_, b)| *b).collect::<Vec<_>>(),
        [true, true, true, false, true, true]
    );
    // Edges, 8 × 6: the upper-right pixel's centre, NDC (7/8, 5/6), lands on (7.5, 5.5), and
    // rounds off the screen.
    let e = on_screen(&lesson("-1..1", "edges", 8, 6));
    assert_eq!(
        e.iter().map(|(_, b)| *b).collect::<Vec<_>>(),
        [true, true, true, false, true, false]
    );
}

/// Line 4's step for point `name`: (xs, ys), the pixel, whether it is on the screen, and the
/// sentence saying why.
fn at_line_4(l: &Ndc, name: &str) -> ([f64; 2], (i64, i64), bool, &'static str) {
    let t = l.trace();
    let s = t
        .steps
        .iter()
        .find(|s| {
            s.line == 4
                && s.var("point")
                    == Some(&Value::Text(
                        POINTS[POINTS.iter().position(|p| *p == name).expect("a point")],
                    ))
        })
        .expect("the point's line 4");
    let num = |k| match s.var(k) {
        Some(Value::Num(v)) => *v,
        _ => panic!("{k}"),
    };
    let Some(Value::Pixel(x, y)) = s.var("pixel") else {
        panic!("pixel")
    };
    let Some(Value::Bool(on)) = s.var("on the screen") else {
        panic!("on the screen")
    };
    let Some(Value::Text(why)) = s.var("why") else {
        panic!("why")
    };
    ([num("xs"), num("ys")], (*x, *y), *on, why)
}

#[test]
fn the_corners_land_where_the_notes_say() {
    let notes = |l: &Ndc| l.notes().join(" ");
    for range in ["-1..1", "0..1"] {
        for (w, h) in [(8, 6), (1, 1), (5, 3), (24, 16), (7, 64)] {
            let (wf, hf) = (w as f64, h as f64);
            // centres: the corners on the screen's outer corners, (−½, −½) in pixel (0, 0),
            // (W − ½, H − ½) in pixel (W, H), off; the corner pixels' centres on themselves.
            let l = lesson(range, "centres", w, h);
            let (s, px, on, why) = at_line_4(&l, "lower-left corner");
            assert_eq!((s, px, on), ([-0.5, -0.5], (0, 0), true), "{range} {w}×{h}");
            assert!(
                why.contains("(−½, −½)") && why.contains("pixel (0, 0)"),
                "{why}"
            );
            let (s, px, on, why) = at_line_4(&l, "upper-right corner");
            assert_eq!(
                (s, px, on),
                ([wf - 0.5, hf - 0.5], (w, h), false),
                "{range} {w}×{h}"
            );
            assert!(
                why.contains("(W − ½, H − ½)")
                    && why.contains("pixel (W, H)")
                    && why.contains("off the screen"),
                "{why}"
            );
            let (s, px, on, _) = at_line_4(&l, "lower-left pixel's centre");
            assert!(s[0].abs() < 1e-12 && s[1].abs() < 1e-12, "{s:?}");
            assert_eq!((px, on), ((0, 0), true));
            let (s, px, on, _) = at_line_4(&l, "upper-right pixel's centre");
            assert!((s[0] - (wf - 1.0)).abs() < 1e-12 && (s[1] - (hf - 1.0)).abs() < 1e-12);
            assert_eq!((px, on), ((w - 1, h - 1), true));
            let text = notes(&l);
            assert!(
                text.contains("(W − ½, H − ½), which belongs to pixel (W, H), just off the screen")
            );
            assert!(text.contains("(−½, −½), which pixel (0, 0) holds"));

            // edges: (0, 0) on pixel (0, 0)'s centre, (W, H) on pixel (W, H)'s, off; the
            // corner pixels' centres on pixel corners, where round-off picks the pixel.
            let l = lesson(range, "edges", w, h);
            let (s, px, on, _) = at_line_4(&l, "lower-left corner");
            assert_eq!((s, px, on), ([0.0, 0.0], (0, 0), true), "{range} {w}×{h}");
            let (s, px, on, why) = at_line_4(&l, "upper-right corner");
            assert_eq!((s, px, on), ([wf, hf], (w, h), false), "{range} {w}×{h}");
            assert!(
                why.contains("(W, H)") && why.contains("off the screen"),
                "{why}"
            );
            let (s, px, on, why) = at_line_4(&l, "lower-left pixel's centre");
            assert!(
                (s[0] - 0.5).abs() < 1e-12 && (s[1] - 0.5).abs() < 1e-12,
                "{s:?}"
            );
            assert!((0..=1).contains(&px.0) && (0..=1).contains(&px.1), "{px:?}");
            assert_eq!(on, px.0 < w && px.1 < h, "{px:?}");
            assert!(why.contains("round-off"), "{why}");
            let (s, px, on, why) = at_line_4(&l, "upper-right pixel's centre");
            assert!((s[0] - (wf - 0.5)).abs() < 1e-12 && (s[1] - (hf - 0.5)).abs() < 1e-12);
            assert!((w - 1..=w).contains(&px.0) && (h - 1..=h).contains(&px.1));
            assert_eq!(on, px == (w - 1, h - 1));
            assert!(why.contains("round-off"), "{why}");
        }
    }
}

#[test]
fn with_centres_every_point_short_of_the_top_and_right_edges_is_on_the_screen() {
    // The notes: every point strictly inside NDC lands on the screen (centres), while with
    // edges the last half pixel of NDC lands off it.
    for range in ["-1..1", "0..1"] {
        for (w, h) in [(8, 6), (3, 5), (1, 2)] {
            let centres = lesson(range, "centres", w, h);
            let edges = lesson(range, "edges", w, h);
            let (n0, n1) = if range == "0..1" {
                (0.0, 1.0)
            } else {
                (-1.0, 1.0)
            };
            let mut edges_off = 0;
            for k in 0..=1000 {
                // From n0 to within 1e−9 of n1.
                let n = n0 + (n1 - n0 - 1e-9) * f64::from(k) / 1000.0;
                let round = |v: f64| (v + 0.5).floor() as i64;
                let x = round(centres.to_device(n, w));
                assert!((0..w).contains(&x), "{range} {w}: n = {n} → {x}");
                let x = round(edges.to_device(n, w));
                edges_off += usize::from(!(0..w).contains(&x));
            }
            assert!(edges_off > 0, "{range} {w}");
            let _ = h;
        }
    }
}

#[test]
fn dragging_p_round_trips() {
    let mut l = lesson("-1..1", "centres", 8, 6);
    l.drag(0, [2.0, 4.0]);
    let at = l.handles()[0].at;
    assert!(
        (at[0] - 2.0).abs() < 0.01 && (at[1] - 4.0).abs() < 0.01,
        "{at:?}"
    );
    l.drag(0, [f64::NAN, 1.0]);
    l.drag(0, [1e300, -1e300]);
    assert!(l.handles()[0].at.iter().all(|v| v.is_finite()));
    assert!(l.set_param("xn", "inf").is_err());
    assert!(l.set_param("convention", "corners").is_err());
}

#[test]
fn line_4_writes_the_pixel_it_names() {
    // A pixel belongs to the step before it: line 4 ("plot it"), not line 3.
    let t = lesson("-1..1", "centres", 8, 6).trace();
    let mut written = 0;
    for (k, s) in t.steps.iter().enumerate() {
        let before = k.checked_sub(1).map_or(0, |j| t.steps[j].pixels());
        let new = &t.pixels[before..s.pixels()];
        if !new.is_empty() {
            assert_eq!(s.line, 4, "step {k}");
            let Some(Value::Pixel(x, y)) = s.var("pixel") else {
                panic!("pixel")
            };
            assert_eq!((new[0].x, new[0].y), (*x, *y));
            written += 1;
        }
    }
    assert_eq!(written, 5, "every point but the upper-right corner");
}
