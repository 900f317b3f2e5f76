//! Rasterization-time clipping (§1.8): the clipped DDA writes what the naive one writes, with
//! far less work, and the naive one is kept from running away.

use pixelstep::algo::dda_line::{dda_line_with, line_point, Clip, NAIVE_LIMIT};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace, Value};
use proptest::prelude::*;

fn run(a: [f64; 2], b: [f64; 2], clip: Clip) -> (Vec<(i64, i64)>, Trace) {
    let mut t = Trace::default();
    let p = |q: [f64; 2]| line_point(q[0], q[1], [0.0; 3]);
    dda_line_with(p(a), p(b), Screen::new(24, 16), clip, &mut t);
    (t.pixels.iter().map(|f| (f.x, f.y)).collect(), t)
}

fn counts(t: &Trace) -> (i64, i64) {
    let last = t.steps.last().expect("steps");
    match (
        last.var("fragments made"),
        last.var("off the screen, thrown away"),
    ) {
        (Some(Value::Int(m)), Some(Value::Int(o))) => (*m, *o),
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_lessons_default_by_hand() {
    // (−60, −27.5) → (20.5, 12.75), slope ½: naive makes columns −60 … 20 (81 fragments); the
    // 60 left of column 0 are thrown away. Clipped starts at column 0 (q_y = 2.5 → row 3).
    let (naive, tn) = run([-60.0, -27.5], [20.5, 12.75], Clip::Naive);
    let (clipped, tc) = run([-60.0, -27.5], [20.5, 12.75], Clip::Screen);
    assert_eq!(naive, clipped);
    assert_eq!(clipped.first(), Some(&(0, 3)));
    assert_eq!(counts(&tn), (81, 60));
    assert_eq!(counts(&tc), (21, 0));
}

#[test]
fn the_naive_loop_is_stopped_before_it_runs_away() {
    // Far out, q_i + 1 = q_i: the booklet's infinite loop.
    let (px, t) = run([-1e30, 0.0], [1e30, 5.0], Clip::Naive);
    assert!(px.is_empty() && t.len() < 20);
    // Long but finite: at most NAIVE_LIMIT fragments, untraced too.
    let mut out: Vec<Fragment> = Vec::new();
    let p = |x: f64| line_point(x, 3.0, [0.0; 3]);
    dda_line_with(p(-1e7), p(10.0), Screen::new(24, 16), Clip::Naive, &mut out);
    assert!(
        out.is_empty(),
        "the screen is never reached within the limit"
    );
    assert!(NAIVE_LIMIT < 1e7 as u64);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn clipped_writes_what_naive_writes_with_less_work(
        ax in -200.0..200.0_f64, ay in -200.0..200.0_f64, bx in -200.0..200.0_f64, by in -200.0..200.0_f64,
    ) {
        let (naive, tn) = run([ax, ay], [bx, by], Clip::Naive);
        let (clipped, tc) = run([ax, ay], [bx, by], Clip::Screen);
        prop_assert_eq!(naive, clipped.clone());
        if tn.steps.len() > 11 && tc.steps.len() > 11 {
            // Made minus thrown away is what was written, in both; clipping only saves work.
            let ((mn, on), (mc, oc)) = (counts(&tn), counts(&tc));
            prop_assert!(mc <= mn);
            prop_assert_eq!(mn - on, clipped.len() as i64);
            prop_assert_eq!(mc - oc, clipped.len() as i64);
        }
    }
}
