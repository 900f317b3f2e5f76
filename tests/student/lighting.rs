//! The lighting lesson's specular term (§2.5): the script is given the chosen pixel's unit
//! normal, light and eye directions (`n`, `l`, `e`) and ends with `ls`. The lesson's own script
//! agrees for every model, on the defaults and on random inputs (the pixel on the sphere and
//! off it); each classic mistake is caught, with the value the mistake gives worked out here
//! apart from the app, in plain floats from the given directions.

use super::{agrees, agrees_at_random_with, caught_at_random_with, differs, lesson, script};
use pixelstep::student;
use pixelstep::trace::fmt_num;

/// The given directions on lesson `lighting` set by `sets`.
fn given(sets: &[(&str, &str)]) -> [[f64; 3]; 3] {
    let l = lesson("lighting", sets);
    let given = student::givens(l.as_ref());
    let vector = |k: usize| match &given[k].1 {
        student::Input::Numbers(v) => [v[0], v[1], v[2]],
        other => panic!("{}: {other:?}", given[k].0),
    };
    [vector(0), vector(1), vector(2)]
}

/// The `name=value` pairs of `--set name=value …` arguments.
fn assignments(arguments: &str) -> Vec<(&str, &str)> {
    arguments
        .split_whitespace()
        .filter(|w| *w != "--set")
        .filter_map(|w| w.split_once('='))
        .collect()
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[test]
fn lighting_solution_agrees_for_every_specular_model_on_and_off_the_sphere() {
    let s = super::solution("lighting");
    for model in [
        "phong",
        "blinn-phong",
        "gaussian",
        "beckmann",
        "cook-torrance",
        "none",
    ] {
        agrees_at_random_with("lighting", s, &[("specular", model)]);
    }
    // The hardness and roughness at their ends, and a light from straight ahead (h = n at
    // the sphere's centre).
    for sets in [
        &[("specular", "phong"), ("hardness", "1000")][..],
        &[("specular", "beckmann"), ("m", "0.01")],
        &[("specular", "cook-torrance"), ("m", "1000"), ("f0", "1")],
        &[("specular", "gaussian"), ("lx", "0"), ("ly", "0")],
    ] {
        agrees("lighting", s, sets);
    }
}

#[test]
fn lighting_off_the_sphere_gives_nothing_and_a_number_there_is_caught() {
    // Pixel (43, 0): the sphere of the 44 × 22 screen is the circle of radius 9.5 about
    // (10.5, 10.5), far from the top right corner.
    let off = [("px", "43"), ("py", "0")];
    let l = lesson("lighting", &off);
    let given = student::givens(l.as_ref());
    assert!(
        given.iter().all(|(_, g)| *g == student::Input::Nothing),
        "{given:?}"
    );
    agrees("lighting", super::solution("lighting"), &off);
    differs(
        "lighting",
        "0.0",
        &off,
        &["your ls = 0", "off the sphere", "end with ()"],
    );
    // And on the sphere, a script that gives nothing is told the value.
    differs(
        "lighting",
        "()",
        &[],
        &["your script gives no ls", "on the sphere"],
    );
}

#[test]
fn lighting_unnormalised_h_is_caught_with_its_value() {
    let code = script("lighting", "unnormalised-h");
    let sets = [("specular", "blinn-phong")];
    let [n, l, e] = given(&sets);
    // Blinn–Phong with hardness 20: the booklet's ⌊n·ĥ⌋₊^20 with ĥ = (l + e)/‖l + e‖, the
    // mistake's ⌊n·(l + e)⌋₊^20.
    let le = [l[0] + e[0], l[1] + e[1], l[2] + e[2]];
    let norm = dot(le, le).sqrt();
    let theirs = (dot(n, le) / norm).max(0.0).powf(20.0);
    let mine = dot(n, le).max(0.0).powf(20.0);
    // At the default pixel n·(l + e) is about 1.9, so the mistake's highlight is huge.
    assert!(mine > 1e4 && theirs < 1.0, "{mine} {theirs}");
    differs(
        "lighting",
        &code,
        &sets,
        &[
            &format!("your ls = {}", fmt_num(mine)),
            &format!("the booklet's model gives ls = {}", fmt_num(theirs)),
        ],
    );
    // Phong does not use h: the mistake agrees there.
    agrees("lighting", &code, &[("specular", "phong")]);
}

#[test]
fn lighting_a_highlight_on_the_unlit_side_is_caught() {
    let code = script("lighting", "lit-everywhere");
    // Blinn–Phong's n·h = (n·l + n·e)/‖l + e‖ is positive where n·l < 0 < n·l + n·e: a pixel the
    // light does not reach, where the booklet's model gives 0.
    let (_, at) = caught_at_random_with(
        "lighting",
        &code,
        &[("specular", "blinn-phong")],
        "the booklet's model gives ls = 0.",
    );
    let sets = assignments(&at);
    let [n, l, _] = given(&sets);
    assert!(dot(n, l) < 0.0, "n·l = {} at {at}", dot(n, l));
}

#[test]
fn lighting_phong_without_its_clamp_is_caught_where_r_e_is_negative() {
    let code = script("lighting", "no-clamp");
    // Hardness 20 is even: (r·e)^20 > 0 where r·e < 0, on the lit side (n·l > 0) away from
    // the highlight.
    let (_, at) = caught_at_random_with("lighting", &code, &[("specular", "phong")], "your ls = ");
    let sets = assignments(&at);
    let [n, l, e] = given(&sets);
    let nl = dot(n, l);
    let r = [
        2.0 * nl * n[0] - l[0],
        2.0 * nl * n[1] - l[1],
        2.0 * nl * n[2] - l[2],
    ];
    assert!(
        nl > 0.0 && dot(r, e) < 0.0,
        "n·l = {nl}, r·e = {} at {at}",
        dot(r, e)
    );
    // The booklet's value there is 0, the mistake's (r·e)^20.
    differs(
        "lighting",
        &code,
        &sets,
        &[
            &format!("your ls = {}", fmt_num(dot(r, e).powf(20.0))),
            "the booklet's model gives ls = 0.",
        ],
    );
}
