//! Rays: ray-plane (§2.3.1), ray-sphere (§2.3.2, Algorithm 2.1), ray-aabb (§2.3.3) and
//! refract (§2.6.3). Each lesson's own script agrees everywhere, on both listings where the
//! lesson has two; each script with a classic mistake is caught where working the algorithm by
//! hand says it must be: the t (or direction) the script gives, and what the booklet's
//! algorithm gives instead. Every number asserted here was worked out apart from the app, by
//! hand and with a few lines of Python in plain floats (the formulas of the booklet with
//! ERRATA 25–27 and 41); each test's comment shows the working.
//!
//! The verdict on a ray prints numbers to four places (`fmt_num`: 4.8707, −0.5285, ∞, NaN,
//! with the minus sign −) and a direction as (x, y, z).

use super::{
    agrees, agrees_at_random_with, agrees_everywhere, caught_at_random, caught_at_random_with,
    differs, lesson, run, script, solution,
};
use pixelstep::trace::{Trace, Value};

/// The last value of number variable `name` in `trace`.
fn last_num(trace: &Trace, name: &str) -> Option<f64> {
    match trace.steps.last()?.var(name)? {
        Value::Num(v) => Some(*v),
        Value::Int(v) => Some(*v as f64),
        _ => None,
    }
}

/// The last values of variable `name` in the script's run of `code` and in the lesson's own
/// trace, on lesson `id` set by `sets`.
fn both(id: &str, code: &str, sets: &[(&str, &str)], name: &str) -> (Option<f64>, Option<f64>) {
    let l = lesson(id, sets);
    let mine = run(l.as_ref(), code);
    (last_num(&mine.trace, name), last_num(&l.trace(), name))
}

/// Whether `a` is `b` within 1e-12 (the hand-worked values are to 16 digits).
fn near(a: Option<f64>, b: f64) -> bool {
    a.is_some_and(|a| (a - b).abs() <= 1e-12 * b.abs().max(1.0))
}

/// The script's result on lesson `id` set by `sets`, as JSON.
fn result(id: &str, code: &str, sets: &[(&str, &str)]) -> serde_json::Value {
    let l = lesson(id, sets);
    run(l.as_ref(), code).result
}

/// The three numbers of a direction in JSON.
fn direction(v: &serde_json::Value) -> [f64; 3] {
    let d = v["direction"].as_array().expect("a direction");
    std::array::from_fn(|k| d[k].as_f64().expect("a number"))
}

// ---- ray-plane -----------------------------------------------------------------------------

#[test]
fn ray_plane_solution_agrees_everywhere() {
    agrees_everywhere("ray-plane", solution("ray-plane"));
    // The named cases: a hit (the defaults), parallel (rd = (2, 1)), behind (rd = (−2, 1)),
    // parallel and in the plane (ro on the plane), a zero normal.
    let s = solution("ray-plane");
    for sets in [
        &[("dx", "2"), ("dy", "1")][..],
        &[("dx", "-2"), ("dy", "1")],
        &[("ox", "14"), ("oy", "4"), ("dx", "2"), ("dy", "1")],
        &[("ox", "14"), ("oy", "4")],
        &[("nx", "0"), ("ny", "0")],
    ] {
        agrees("ray-plane", s, sets);
    }
}

#[test]
fn ray_plane_solution_names_its_variables_as_the_lesson_does() {
    // Defaults: ro = (3, 12, 0), rd = (2, −1, 0), p = (14, 4, 0), n = (−1, 2, 0); ‖n‖ = √5.
    // dist = (ro − p)·n ÷ ‖n‖ = ((−11)(−1) + 8·2) ÷ √5 = 27/√5 = 12.0748…;
    // speed = rd·n ÷ ‖n‖ = (−2 − 2) ÷ √5 = −4/√5; t = (p − ro)·n ÷ rd·n = −27 ÷ −4 = 6.75.
    let s = solution("ray-plane");
    let r5 = 5.0_f64.sqrt();
    for (name, want) in [("dist", 27.0 / r5), ("speed", -4.0 / r5), ("t", 6.75)] {
        let (mine, theirs) = both("ray-plane", s, &[], name);
        assert!(near(mine, want), "{name}: mine {mine:?}, want {want}");
        assert!(
            near(theirs, want),
            "{name}: the lesson's {theirs:?}, want {want}"
        );
    }
}

#[test]
fn ray_plane_without_the_behind_test_returns_a_negative_t() {
    let code = script("ray-plane", "no-behind-test");
    // Preset "behind": rd = (−2, 1, 0), the rest the defaults. rd·n = 2 + 2 = 4 ≠ 0;
    // (p − ro)·n = (11, −8)·(−1, 2) = −11 − 16 = −27, so t = −27/4 = −6.75 < 0: the line
    // meets the plane behind the origin and the booklet's algorithm (line 5–6) says it
    // misses; without the test the script returns −6.75.
    let d = differs(
        "ray-plane",
        &code,
        &[("dx", "-2"), ("dy", "1")],
        &[
            "your t = −6.75",
            "the booklet's algorithm says the ray misses (behind the origin: the line meets the plane at t < 0)",
        ],
    );
    assert_eq!(d.pixel, None);
    // On the defaults t = 6.75 ≥ 0: nothing to reject, the mistake does not show.
    agrees("ray-plane", &code, &[]);
    caught_at_random("ray-plane", &code, "behind the origin");
}

#[test]
fn ray_plane_without_the_parallel_test_divides_by_zero() {
    let code = script("ray-plane", "no-parallel-test");
    // rd = (2, 1, 0) and the normal turned round, n = (1, −2, 0) (the same plane):
    // rd·n = 2 − 2 = 0, and (p − ro)·n = (11, −8)·(1, −2) = 11 + 16 = 27 > 0, so line 4 gives
    // t = 27/0 = +∞, which passes t < 0; the booklet's algorithm stops at line 3, parallel.
    let d = differs(
        "ray-plane",
        &code,
        &[("dx", "2"), ("dy", "1"), ("nx", "1"), ("ny", "-2")],
        &[
            "your t = ∞",
            "the booklet's algorithm says the ray misses (parallel: the ray never meets the plane)",
        ],
    );
    assert_eq!(d.pixel, None);
    // The ray in the plane: ro = p = (14, 4, 0), rd = (2, 1, 0): (p − ro)·n = 0 and rd·n = 0,
    // so t = 0/0 = NaN (no comparison with NaN holds, so it is returned).
    differs(
        "ray-plane",
        &code,
        &[("ox", "14"), ("oy", "4"), ("dx", "2"), ("dy", "1")],
        &[
            "your t = NaN",
            "says the ray misses (parallel, in the plane: every t touches it, no single hit)",
        ],
    );
    // On the defaults rd·n = −4: nothing divides by zero.
    agrees("ray-plane", &code, &[]);
}

// ---- ray-sphere ----------------------------------------------------------------------------

#[test]
fn ray_sphere_solution_agrees_everywhere() {
    agrees_everywhere("ray-sphere", solution("ray-sphere"));
    agrees_at_random_with(
        "ray-sphere",
        solution("ray-sphere"),
        &[("listing", "printed")],
    );
    // The presets (inside, tangent, miss), on both listings; rd = 0; a sphere of radius 0.
    let s = solution("ray-sphere");
    for listing in ["corrected", "printed"] {
        for sets in [
            &[("ox", "13"), ("oy", "7"), ("dx", "1.5"), ("dy", "1")][..],
            &[("ox", "2"), ("oy", "12.5"), ("dx", "2.5"), ("dy", "0")],
            &[("ox", "2"), ("oy", "2"), ("dx", "2"), ("dy", "2.4")],
            &[("dx", "0"), ("dy", "0")],
            &[("r", "0")],
        ] {
            let mut sets = sets.to_vec();
            sets.push(("listing", listing));
            agrees("ray-sphere", s, &sets);
        }
    }
}

#[test]
fn ray_sphere_solution_names_its_variables_as_the_lesson_does() {
    // Defaults: ro = (2, 3, 0), rd = (2, 0.8, 0), c = (15, 10, 0), r = 4.5.
    // c − ro = (13, 7, 0); (c − ro)·rd = 26 + 5.6 = 31.6; ‖rd‖² = 4 + 0.64 = 4.64.
    // tc = 31.6/4.64 = 6.810344827586206; closest = ro + tc·rd = (15.6207, 8.4483, 0),
    // d² = 2.793103448275864; toffset = √(20.25 − d²)/√4.64 = 1.9396551724137925;
    // t = tc − toffset = 4.870689655172414 (Python, plain floats).
    let s = solution("ray-sphere");
    for (name, want) in [
        ("tc", 6.810344827586206),
        ("toffset", 1.9396551724137925),
        ("t", 4.870689655172414),
    ] {
        let (mine, theirs) = both("ray-sphere", s, &[], name);
        assert!(near(mine, want), "{name}: mine {mine:?}, want {want}");
        assert!(
            near(theirs, want),
            "{name}: the lesson's {theirs:?}, want {want}"
        );
    }
}

#[test]
fn ray_sphere_tc_over_length_misses_on_the_defaults() {
    let code = script("ray-sphere", "tc-over-length");
    // Defaults (rd = (2, 0.8, 0), ‖rd‖ = √4.64 = 2.15407, not 1): the printed line 2 gives
    // tc = 31.6/2.15407 = 14.669931715987095, ‖rd‖ times too far along the ray; the closest
    // point there is ro + tc·rd = (31.34, 14.736, 0), d² = 289.42 > r² = 20.25: line 6 says
    // it passes by. The corrected tc = 31.6/4.64 = 6.8103 gives the hit at t = 4.870689…
    // (worked out in ray_sphere_solution_names_its_variables_as_the_lesson_does).
    let d = differs(
        "ray-sphere",
        &code,
        &[],
        &[
            "your script says the ray misses",
            "the booklet's algorithm hits at t = 4.8707",
        ],
    );
    assert_eq!(d.pixel, None);
    let (mine, theirs) = both("ray-sphere", &code, &[], "tc");
    assert!(near(mine, 14.669931715987095), "{mine:?}");
    assert!(near(theirs, 6.810344827586206), "{theirs:?}");
    // With a unit rd the printed line is right: ro = (2, 10, 0), rd = (1, 0, 0) straight at
    // the centre: tc = 13, d² = 0, t = 13 − 4.5 = 8.5 either way.
    agrees(
        "ray-sphere",
        &code,
        &[("oy", "10"), ("dx", "1"), ("dy", "0")],
    );
    // And it is the lesson's own printed listing.
    agrees("ray-sphere", &code, &[("listing", "printed")]);
}

#[test]
fn ray_sphere_without_the_inside_test_returns_the_entry_behind_the_origin() {
    let code = script("ray-sphere", "no-inside-test");
    // Preset "inside": ro = (13, 7, 0), rd = (1.5, 1, 0): ‖c − ro‖² = 2² + 3² = 13 < 20.25,
    // inside. tc = (2, 3)·(1.5, 1) ÷ 3.25 = 6/3.25 = 1.8461538461538463; closest =
    // (15.769, 8.846), d² = 0.5917 + 1.3314 = 1.9231; toffset = √(20.25 − 1.9231)/√3.25 =
    // 2.3746690831435586. From inside the hit is the exit, tc + toffset = 4.220822929297405;
    // treated as outside, the script returns tc − toffset = −0.5285152369897124.
    let sets = [("ox", "13"), ("oy", "7"), ("dx", "1.5"), ("dy", "1")];
    let d = differs(
        "ray-sphere",
        &code,
        &sets,
        &[
            "your t = −0.5285",
            "the booklet's algorithm finds t = 4.2208",
        ],
    );
    assert_eq!(d.pixel, None);
    // Its tc and toffset are the lesson's; t is where they part.
    for (name, want) in [("tc", 1.8461538461538463), ("toffset", 2.3746690831435586)] {
        let (mine, theirs) = both("ray-sphere", &code, &sets, name);
        assert!(
            near(mine, want) && near(theirs, want),
            "{name}: {mine:?} {theirs:?}"
        );
    }
    // From outside (the defaults) nothing changes.
    agrees("ray-sphere", &code, &[]);
    caught_at_random("ray-sphere", &code, "your t = −");
}

#[test]
fn ray_sphere_without_the_behind_test_returns_a_negative_t() {
    let code = script("ray-sphere", "no-behind-test");
    // The defaults with rd reversed, rd = (−2, −0.8, 0): the origin is outside (218 > 20.25)
    // and tc = −31.6/4.64 = −6.8103 < 0, so the booklet's algorithm stops at line 4 (behind
    // the origin). Without the test: the closest point on the line is the same as on the
    // defaults, d² = 2.7931 ≤ r², toffset = 1.9397, and t = tc − toffset = −8.75.
    let d = differs(
        "ray-sphere",
        &code,
        &[("dx", "-2"), ("dy", "-0.8")],
        &[
            "your t = −8.75",
            "the booklet's algorithm says the ray misses (the sphere is behind the origin)",
        ],
    );
    assert_eq!(d.pixel, None);
    agrees("ray-sphere", &code, &[]);
    caught_at_random("ray-sphere", &code, "the sphere is behind the origin");
}

// ---- ray-aabb ------------------------------------------------------------------------------

#[test]
fn ray_aabb_solution_agrees_everywhere() {
    agrees_everywhere("ray-aabb", solution("ray-aabb"));
    agrees_at_random_with("ray-aabb", solution("ray-aabb"), &[("listing", "printed")]);
    // The presets (backwards, zero component, inside, miss), rd = 0, and min > max.
    let s = solution("ray-aabb");
    for listing in ["corrected", "printed"] {
        for sets in [
            &[("ox", "22"), ("oy", "13"), ("dx", "-2"), ("dy", "-0.8")][..],
            &[("ox", "2"), ("oy", "8"), ("dx", "2"), ("dy", "0")],
            &[("ox", "13"), ("oy", "7"), ("dx", "1"), ("dy", "1.5")],
            &[("ox", "2"), ("oy", "6"), ("dx", "1"), ("dy", "2")],
            &[("ox", "13"), ("oy", "7"), ("dx", "0"), ("dy", "0")],
            &[("minx", "20")],
        ] {
            let mut sets = sets.to_vec();
            sets.push(("listing", listing));
            agrees("ray-aabb", s, &sets);
        }
    }
}

#[test]
fn ray_aabb_solution_names_its_t_as_the_lesson_does() {
    // Defaults: ro = (2, 2, 0), rd = (2, 1, 0), box (10, 5, −2)–(18, 11, 2). x slab
    // [(10 − 2)/2, (18 − 2)/2] = [4, 8], y slab [3, 9], z slab (−∞, ∞) (rd_z = 0, 0 in
    // [−2, 2]); [0, ∞) ∩ … = [4, 8]: t = 4.
    let (mine, theirs) = both("ray-aabb", solution("ray-aabb"), &[], "t");
    assert!(near(mine, 4.0) && near(theirs, 4.0), "{mine:?} {theirs:?}");
}

#[test]
fn ray_aabb_printed_interval_order_misses_a_backward_ray() {
    let code = script("ray-aabb", "printed-order");
    // Preset "backwards": ro = (22, 13, 0), rd = (−2, −0.8, 0). x: t₁ = (10 − 22)/−2 = 6,
    // t₂ = (18 − 22)/−2 = 2; y: t₁ = (5 − 13)/−0.8 = 10, t₂ = (11 − 13)/−0.8 = 2.5; z: (−∞, ∞).
    // Corrected: [0, ∞) ∩ [2, 6] ∩ [2.5, 10] = [2.5, 6], t = 2.5. Printed (ERRATA 27): the x
    // slab is [6, 2], and [0, ∞) ∩ [6, 2] = [6, 2] is empty at line 6: a miss.
    let d = differs(
        "ray-aabb",
        &code,
        &[("ox", "22"), ("oy", "13"), ("dx", "-2"), ("dy", "-0.8")],
        &[
            "your script says the ray misses",
            "the booklet's algorithm hits at t = 2.5",
        ],
    );
    assert_eq!(d.pixel, None);
    // A ray with no negative component (the defaults) has t₁ ≤ t₂ on every axis.
    agrees("ray-aabb", &code, &[]);
    // It is the lesson's own printed listing.
    agrees(
        "ray-aabb",
        &code,
        &[
            ("ox", "22"),
            ("oy", "13"),
            ("dx", "-2"),
            ("dy", "-0.8"),
            ("listing", "printed"),
        ],
    );
    caught_at_random("ray-aabb", &code, "your script says the ray misses");
}

#[test]
fn ray_aabb_swap_for_x_only_misses_a_ray_going_down() {
    let code = script("ray-aabb", "swap-x-only");
    // ro = (2, 13, 0), rd = (2, −1, 0): x slab [(10 − 2)/2, (18 − 2)/2] = [4, 8]; y: t₁ =
    // (5 − 13)/−1 = 8, t₂ = (11 − 13)/−1 = 2, so the y slab is [2, 8]; z (−∞, ∞). The
    // booklet's algorithm: [0, ∞) ∩ [4, 8] ∩ [2, 8] = [4, 8], t = 4. The script keeps the
    // y slab as [8, 2]: [4, 8] ∩ [8, 2] = [8, 2], empty: a miss.
    let d = differs(
        "ray-aabb",
        &code,
        &[("ox", "2"), ("oy", "13"), ("dx", "2"), ("dy", "-1")],
        &[
            "your script says the ray misses",
            "the booklet's algorithm hits at t = 4",
        ],
    );
    assert_eq!(d.pixel, None);
    // Going toward −x only, the swap it has is enough: ro = (22, 4, 0), rd = (−2, 1, 0):
    // x [2, 6], y [0.5, 6.5], t = 2 on both sides.
    agrees(
        "ray-aabb",
        &code,
        &[("ox", "22"), ("oy", "4"), ("dx", "-2"), ("dy", "1")],
    );
    agrees("ray-aabb", &code, &[]);
    caught_at_random("ray-aabb", &code, "your script says the ray misses");
}

#[test]
fn ray_aabb_interval_from_minus_infinity_hits_behind_the_origin() {
    let code = script("ray-aabb", "no-zero-start");
    // Preset "inside": ro = (13, 7, 0), rd = (1, 1.5, 0): x slab [(10 − 13)/1, (18 − 13)/1] =
    // [−3, 5], y slab [(5 − 7)/1.5, (11 − 7)/1.5] = [−1.3333, 2.6667], z (−∞, ∞). From
    // [0, ∞) the interval is [0, 2.6667]: t = 0, the origin itself. From (−∞, ∞) it is
    // [−1.3333, 2.6667]: t = −4/3, where the ray's line entered the box behind the origin.
    let sets = [("ox", "13"), ("oy", "7"), ("dx", "1"), ("dy", "1.5")];
    let d = differs(
        "ray-aabb",
        &code,
        &sets,
        &["your t = −1.3333", "the booklet's algorithm finds t = 0"],
    );
    assert_eq!(d.pixel, None);
    let (mine, theirs) = both("ray-aabb", &code, &sets, "t");
    assert!(
        near(mine, -4.0 / 3.0) && near(theirs, 0.0),
        "{mine:?} {theirs:?}"
    );
    // From outside, in front of the box (the defaults), the entry is at t = 4 > 0 either way.
    agrees("ray-aabb", &code, &[]);
    caught_at_random("ray-aabb", &code, "your t = −");
}

// ---- refract -------------------------------------------------------------------------------

#[test]
fn refract_solution_agrees_everywhere() {
    agrees_everywhere("refract", solution("refract"));
    agrees_at_random_with("refract", solution("refract"), &[("listing", "printed")]);
    // From glass into air, where total internal reflection happens on many inputs.
    agrees_at_random_with(
        "refract",
        solution("refract"),
        &[("n1", "1.5"), ("n2", "1")],
    );
    // The presets (glass → air 50°, leaving through the back), grazing and normal incidence,
    // and the inputs with no direction at all (e = 0, n = 0: the script ends with ()).
    let s = solution("refract");
    for listing in ["corrected", "printed"] {
        for sets in [
            &[
                ("ex", "-0.766044443118978"),
                ("ey", "0.6427876096865394"),
                ("n1", "1.5"),
                ("n2", "1"),
            ][..],
            &[
                ("ex", "-0.3420201433256687"),
                ("ey", "0.9396926207859084"),
                ("ny", "-1"),
                ("n1", "1.5"),
                ("n2", "1"),
            ],
            &[("ex", "1"), ("ey", "0")],
            &[("ex", "0"), ("ey", "1"), ("n1", "1.5"), ("n2", "1")],
            &[("ex", "0"), ("ey", "0")],
            &[("nx", "0"), ("ny", "0")],
        ] {
            let mut sets = sets.to_vec();
            sets.push(("listing", listing));
            agrees("refract", s, &sets);
        }
    }
    assert!(result("refract", s, &[("ex", "0"), ("ey", "0")]).is_null());
}

#[test]
fn refract_printed_listing_gives_a_long_t() {
    let code = script("refract", "printed-listing");
    // Defaults, 30° from air (n1 = 1) into glass (n2 = 1.5): e = (−0.5, 0.8660, 0),
    // n = (0, 1, 0), a = 0.8660, n1/n2 = 2/3. Corrected: b = (2/3)·√(1 − 0.75) = 1/3,
    // c = √(1 − (4/9)·0.25) = √(8/9) = 0.9428, T = (2/3)((0.5, −0.866) + 0.866·(0, 1)) −
    // 0.9428·(0, 1) = (0.3333, −0.9428, 0). Printed: b = (2/3)·√(1 − 0.8660) = 0.2440,
    // c = √(1 − (4/9)·0.1340) = 0.9698, T = (2/3)((0.5, −0.866) − 0.866·(0, 1)) − 0.9698·(0, 1)
    // = (0.3333, −2.1245, 0), ‖T‖ = 2.1505 (ERRATA 41's 2.15). Python: −2.124471508771388.
    let d = differs(
        "refract",
        &code,
        &[],
        &[
            "your direction is (0.3333, −2.1245, 0)",
            "the booklet's algorithm gives (0.3333, −0.9428, 0)",
        ],
    );
    assert_eq!(d.pixel, None);
    let t = direction(&result("refract", &code, &[]));
    assert!((t[1] + 2.124471508771388).abs() < 1e-12, "{t:?}");
    // At grazing incidence (a = 0) √(1 − a) = √(1 − a²) and −a·n = +a·n: no difference.
    agrees("refract", &code, &[("ex", "1"), ("ey", "0")]);
    // It is the lesson's own printed listing.
    agrees("refract", &code, &[("listing", "printed")]);
    caught_at_random("refract", &code, "your direction is");
}

#[test]
fn refract_minus_a_n_alone_still_gives_a_long_t() {
    let code = script("refract", "minus-a-n");
    // Defaults as above, with b = 1/3 and c = 0.9428 right: only line 7's sign is printed,
    // T = (2/3)((0.5, −0.866) − 0.866·(0, 1)) − 0.9428·(0, 1) = (0.3333, −1.1547 − 0.9428) =
    // (0.3333, −2.0975, 0). Python: −2.097509579961315.
    let d = differs(
        "refract",
        &code,
        &[],
        &[
            "your direction is (0.3333, −2.0975, 0)",
            "the booklet's algorithm gives (0.3333, −0.9428, 0)",
        ],
    );
    assert_eq!(d.pixel, None);
    agrees("refract", &code, &[("ex", "1"), ("ey", "0")]);
}

#[test]
fn refract_without_total_internal_reflection_refracts_past_the_critical_angle() {
    let code = script("refract", "no-tir");
    // Preset "glass → air 50°": e = (−sin 50°, cos 50°, 0) = (−0.7660, 0.6428, 0),
    // n = (0, 1, 0), n1 = 1.5, n2 = 1. a = 0.6428, b = 1.5 · sin 50° = 1.1491 ≥ 1: the
    // booklet's algorithm reflects, 2(n·e)n − e = (0.7660, 0.6428, 0), reflected. Without
    // lines 4–5 the script goes on: 1 − 2.25 · (1 − 0.4132) = −0.3203, clamped to 0, so c = 0
    // and T = 1.5 · (−e + a·n) = 1.5 · (0.7660, 0, 0) = (1.1491, 0, 0), "refracted".
    let sets = [
        ("ex", "-0.766044443118978"),
        ("ey", "0.6427876096865394"),
        ("n1", "1.5"),
        ("n2", "1"),
    ];
    let d = differs(
        "refract",
        &code,
        &sets,
        &["your ray refracts", "reflects (total internal reflection)"],
    );
    assert_eq!(d.pixel, None);
    // The sentence names no direction: the two are checked here.
    let mine = result("refract", &code, &sets);
    let t = direction(&mine);
    assert_eq!(mine["reflected"], false);
    assert!(
        (t[0] - 1.149066664678467).abs() < 1e-12 && t[1].abs() < 1e-12,
        "{t:?}"
    );
    let theirs = lesson("refract", &sets).result().expect("a result");
    let r = direction(&theirs);
    assert_eq!(theirs["reflected"], true);
    assert!((r[0] - 0.766044443118978).abs() < 1e-12, "{r:?}");
    assert!((r[1] - 0.6427876096865394).abs() < 1e-12, "{r:?}");
    // From air into glass (the defaults) b < 1 always: the mistake cannot show.
    agrees("refract", &code, &[]);
    caught_at_random_with(
        "refract",
        &code,
        &[("n1", "1.5"), ("n2", "1")],
        "your ray refracts",
    );
}

// ---- what the verdict and the engine should do, and do not yet -----------------------------

/// The verdict names the first variable both sides share whose values differ ("Your tc = …;
/// its tc = …"), but `first_named_difference` (src/student/verdict.rs) returns at the first
/// lesson variable the script does not have (`scalar(mine.var(name)?)`), and every ray lesson
/// has one before tc or t (‖c − ro‖², rd·n, the x slab): the sentence never names one.
#[test]
fn ray_verdicts_name_the_variable_where_the_runs_part() {
    // tc as worked out in ray_sphere_tc_over_length_misses_on_the_defaults.
    differs(
        "ray-sphere",
        &script("ray-sphere", "tc-over-length"),
        &[],
        &["Your tc = 14.6699; its tc = 6.8103."],
    );
    // t as worked out in ray_sphere_without_the_inside_test_…
    differs(
        "ray-sphere",
        &script("ray-sphere", "no-inside-test"),
        &[("ox", "13"), ("oy", "7"), ("dx", "1.5"), ("dy", "1")],
        &["Your t = −0.5285; its t = 4.2208."],
    );
    // t as worked out in ray_aabb_interval_from_minus_infinity_hits_behind_the_origin.
    differs(
        "ray-aabb",
        &script("ray-aabb", "no-zero-start"),
        &[("ox", "13"), ("oy", "7"), ("dx", "1"), ("dy", "1.5")],
        &["Your t = −1.3333; its t = 0."],
    );
}

/// `close` (src/student/verdict.rs) takes |a − b| ≤ 1e-9 · max(|a|, |b|), which holds for
/// a = ∞ and any finite b (∞ ≤ ∞): a script ending with t = ∞ agrees with every hit.
#[test]
fn an_infinite_t_does_not_agree_with_a_hit() {
    // The defaults hit at t = 6.75.
    differs(
        "ray-plane",
        "1.0 / 0.0",
        &[],
        &["your t = ∞", "finds t = 6.75"],
    );
}

/// Rhai built without `unchecked` compares floats with a tolerance: `x < y` is
/// `(y − x) / max(|x|, |y|) > f64::EPSILON`, or with 1 in place of the max when either is 0.
/// So `t < 0.0` is false for t = −1e-20, `x == 0.0` true for x = 1e-17, and ∞ and −∞ compare
/// with nothing (`-1.0 / 0.0 < 0.0` is false). A correct script then differs from the lesson
/// near those ties.
#[test]
fn float_comparisons_are_exact() {
    let s = solution("ray-plane");
    // The plane y = 0, ro 1e-20 above it, rd = (0, 1, 0) away from it: t = −1e-20 < 0, behind
    // the origin; the script's `t < 0.0` is false and it returns t (shown as 0).
    let sets = [
        ("ox", "0"),
        ("oy", "1e-20"),
        ("dx", "0"),
        ("dy", "1"),
        ("px", "0"),
        ("py", "0"),
        ("nx", "0"),
        ("ny", "1"),
    ];
    agrees("ray-plane", s, &sets);
    // The plane x = 0, ro on it, rd = (1e-17, 1, 0): rd·n = 1e-17 ≠ 0 and t = 0/1e-17 = 0;
    // the script's `dot(rd, n) == 0.0` is true and it says parallel.
    let sets = [
        ("ox", "0"),
        ("oy", "0.5"),
        ("dx", "1e-17"),
        ("dy", "1"),
        ("px", "0"),
        ("py", "0"),
        ("nx", "1"),
        ("ny", "0"),
    ];
    agrees("ray-plane", s, &sets);
}
