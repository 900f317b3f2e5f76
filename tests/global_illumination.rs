//! The global-illumination lesson (§2.6.4): what its steps and image claim, checked against
//! the estimator run directly.

use pixelstep::algo::global::luminance;
use pixelstep::lessons::global_illumination::GlobalIllumination;
use pixelstep::lessons::Lesson;
use pixelstep::trace::Value;

fn rgb(v: &Value) -> [f64; 3] {
    match v {
        Value::Vector { values: c, .. } if c.len() == 3 => [c[0], c[1], c[2]],
        other => panic!("not a colour: {other:?}"),
    }
}

#[test]
fn the_chosen_pixel_takes_n_rays_and_ends_with_the_result_colour() {
    for (samples, bounces) in [("1", "1"), ("16", "1"), ("64", "2"), ("64", "0")] {
        let mut l = GlobalIllumination::default();
        l.set_param("samples", samples).expect("samples");
        l.set_param("bounces", bounces).expect("bounces");
        let t = l.trace();
        let rays = t.steps.iter().filter(|s| s.line == 6).count();
        let want = if bounces == "0" {
            0
        } else {
            samples.parse().expect("present")
        };
        assert_eq!(rays, want, "samples {samples}, bounces {bounces}");
        let last = t.steps.iter().find(|s| s.line == 8).expect("line 8");
        let colour = rgb(last.var("colour").expect("colour"));
        let result = l.result().expect("result");
        let want: Vec<f64> = serde_json::from_value(result["colour"].clone()).expect("present");
        assert_eq!(colour.to_vec(), want);
        if bounces == "0" {
            assert_eq!(colour, rgb(last.var("direct").expect("direct")));
        }
        // One pixel for the chosen one and one for every other: the whole image once.
        assert_eq!(t.pixels.len(), 24 * 18);
    }
}

/// The default point is in the sphere's shadow: no direct light, yet lit by the bounce.
#[test]
fn the_shadowed_default_point_is_lit_only_by_the_bounce() {
    let l = GlobalIllumination::default();
    let r = l.result().expect("a hit");
    assert_eq!(r["in_shadow"], true);
    assert_eq!(r["direct"], serde_json::json!([0.0, 0.0, 0.0]));
    assert!(r["indirect_luminance"].as_f64().expect("present") > 0.0);
    // Its light comes off the red wall beside it: red leads.
    let c: Vec<f64> = serde_json::from_value(r["colour"].clone()).expect("present");
    assert!(c[0] > c[1] && c[0] > c[2], "{c:?}");
}

/// Direct light only leaves the shaded ceiling black; one bounce lights it.
#[test]
fn the_ceiling_is_black_until_light_bounces() {
    let ceiling = |bounces: &str| {
        let mut l = GlobalIllumination::default();
        l.set_param("bounces", bounces).expect("a valid input");
        let mut sum = 0.0;
        let mut n = 0;
        for py in 14..18 {
            for px in 4..20 {
                l.set_param("px", &px.to_string()).expect("a valid input");
                l.set_param("py", &py.to_string()).expect("a valid input");
                if let Some(r) = l.result() {
                    if r["object"] == "ceiling" {
                        let c: Vec<f64> =
                            serde_json::from_value(r["colour"].clone()).expect("present");
                        sum += luminance([c[0], c[1], c[2]]);
                        n += 1;
                    }
                }
            }
        }
        assert!(n > 10, "{n} ceiling pixels");
        sum / f64::from(n)
    };
    assert_eq!(ceiling("0"), 0.0);
    assert!(ceiling("1") > 0.01);
}

#[test]
fn the_standard_error_falls_like_one_over_root_n() {
    // One pixel's error estimate from 16 rays is itself noisy (a few bright rays to the lamp
    // decide it), so the variances of a dozen pixels are pooled.
    let err = |n: &str| {
        let vars: Vec<f64> = (0..12)
            .filter_map(|k| {
                let mut l = GlobalIllumination::default();
                l.set_param("samples", n).expect("a valid input");
                l.set_param("px", &(2 + 2 * (k % 6)).to_string())
                    .expect("a pixel");
                l.set_param("py", &(3 + 6 * (k / 6)).to_string())
                    .expect("a pixel");
                // (None where the pixel sees no matte point to estimate.)
                let se = l.result()?["standard_error"].as_f64()?;
                Some(se * se)
            })
            .collect();
        assert!(vars.len() >= 8, "{} of 12 pixels estimated", vars.len());
        vars.iter().sum::<f64>().sqrt()
    };
    let (a, b) = (err("16"), err("256"));
    // Sixteen times the rays: a quarter of the error, give or take the noise in s itself.
    assert!(b < a / 2.5 && b > a / 6.0, "{a} then {b}");
}

#[test]
fn bad_inputs_are_refused_and_picks_stay_on_the_image() {
    let mut l = GlobalIllumination::default();
    for (name, text) in [
        ("samples", "0"),
        ("samples", "1e9"),
        ("samples", "NaN"),
        ("bounces", "7"),
        ("distribution", "gaussian"),
        ("px", "24"),
        ("py", "-1"),
        ("colour", "red"),
    ] {
        assert!(l.set_param(name, text).is_err(), "{name}={text}");
    }
    assert_eq!(l, GlobalIllumination::default());
    let pick = l.pick().expect("a click picks the pixel");
    l.drag(pick, [3.2, 9.7]);
    assert_eq!(l.pixel, (3, 10));
    for bad in [
        [f64::NAN, 1.0],
        [30.0, 5.0],
        [f64::INFINITY, 0.0],
        [-4.0, 2.0],
    ] {
        l.drag(pick, bad);
        assert_eq!(l.pixel, (3, 10), "{bad:?}");
    }
}

/// The image's pixels are kept for the inputs they were made for (moving the chosen pixel does
/// not make them again); whatever was made before, a trace is the one a fresh run gives.
#[test]
fn the_kept_image_is_the_one_the_inputs_make() {
    // Each grid pixel's colour, in the order the trace writes them.
    let pixels = |l: &GlobalIllumination| l.trace().pixels;
    let mut a = GlobalIllumination::default();
    let first = pixels(&a);
    // The chosen pixel moved: the same image (the pixel's own steps come first, then the
    // rest, so compare as sets of pixels).
    a.set_param("px", "3").expect("px");
    let moved = pixels(&a);
    let sorted = |mut v: Vec<pixelstep::trace::Fragment>| {
        v.sort_by_key(|f| (f.x, f.y));
        v
    };
    assert_eq!(sorted(first.clone()), sorted(moved));
    // Each input the image depends on makes it again: the trace is a fresh run's, whatever
    // was kept before it.
    for (name, value) in [
        ("samples", "16"),
        ("bounces", "2"),
        ("seed", "5"),
        ("distribution", "uniform"),
    ] {
        let mut b = GlobalIllumination::default();
        b.set_param(name, value).expect("an input of the lesson");
        let kept_before = pixels(&b);
        assert_ne!(
            sorted(kept_before.clone()),
            sorted(first.clone()),
            "{name}={value} changes the image"
        );
        // Back to the defaults, then to this input again: what is kept is right each time.
        assert_eq!(pixels(&GlobalIllumination::default()), first);
        assert_eq!(pixels(&b), kept_before, "{name}={value}");
    }
}
