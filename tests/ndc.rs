//! §1.2: the NDC-to-device mapping, both conventions (ERRATA 3).

use pixelstep::lessons::ndc::Ndc;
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
    assert_eq!(
        names(&c),
        [
            "p",
            "the NDC centre",
            "lower-left corner",
            "upper-right corner"
        ]
    );
    // The upper-right corner is the screen's own corner: on no pixel's half-open square.
    assert_eq!(
        c.iter().map(|(_, b)| *b).collect::<Vec<_>>(),
        [true, true, true, false]
    );
    let e = on_screen(&lesson("-1..1", "edges", 8, 6));
    assert_eq!(
        e.iter().map(|(_, b)| *b).collect::<Vec<_>>(),
        [true, true, true, false]
    );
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
