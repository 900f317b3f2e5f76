//! Lines and circles: dda-line (§1.4.1), grid-walk (§1.4.2), bresenham (§1.6.4) and circle
//! (§1.6.6). Each lesson's own script agrees everywhere; each script with a classic mistake is
//! caught where working the algorithm by hand says it must be: the pixel, and what the
//! booklet's algorithm does instead. The hand work is in each test's comment (the grid-walk
//! and circle cases were also checked with a few lines of Python in exact fractions, apart
//! from the app: a dense walk along the segment for grid-walk, `⌊√(r² − y²) + ½⌋` and
//! `⌊√(r² − y²)⌋` row by row for the circle).

use super::{
    agrees, agrees_at_random_with, agrees_everywhere, caught_at_random, caught_at_random_with,
    differs, script, solution,
};

// ---- dda-line ------------------------------------------------------------------------------

#[test]
fn dda_line_solution_agrees_everywhere() {
    agrees_everywhere("dda-line", solution("dda-line"));
}

#[test]
fn dda_line_less_or_equal_plots_the_excluded_end_when_p2_i_is_whole() {
    let code = script("dda-line", "less-or-equal");
    // (1.5, 2.25) → (17, 9): Δp = (15.5, 6.75), steps in x. The booklet's loop visits
    // x = ⌈1.5⌉ = 2 … 16 (15 pixels) and stops at q_x = 17 since 17 < 17 is false; with `<=`
    // the student's loop runs once more, at q_x = 17 where q_y = 2.25 + 15.5 · 6.75/15.5 = 9:
    // pixel (17, 9), the excluded end itself.
    let d = differs(
        "dda-line",
        &code,
        &[("x1", "17")],
        &["plotted (17, 9)", "never plots", "it stops after 15 plots"],
    );
    assert_eq!(d.pixel, Some((17, 9)));
    // On the default end (17.5, 9) q_x = 17 < 17.5 is a column both loops visit and 18 is
    // past both ends: the mistake does not show.
    agrees("dda-line", &code, &[]);
    caught_at_random("dda-line", &code, "never plots");
}

#[test]
fn dda_line_bankers_rounding_rounds_a_tie_of_q_y_down() {
    let code = script("dda-line", "bankers-rounding");
    // ERRATA 4b: (0, 0) → (4, 2), dp = (1, ½): q_y = 0, ½, 1, 1½. At x = 1, q_y = 0.5 exactly
    // (0 + ½, no round-off): ⌊0.5 + ½⌋ = 1, but half to even gives 0. So the student's second
    // pixel is (1, 0) where the booklet's is (1, 1). (At x = 3, 1.5 goes to 2 either way.)
    let d = differs(
        "dda-line",
        &code,
        &[("x0", "0"), ("y0", "0"), ("x1", "4"), ("y1", "2")],
        &[
            "plotted (1, 0)",
            "plots (1, 1)",
            "q_j = 0.5 is exactly halfway between two pixels",
        ],
    );
    assert_eq!(d.pixel, Some((1, 0)));
    // The practice inputs lie on a quarter-pixel lattice, so ties come up.
    caught_at_random("dda-line", &code, "");
}

#[test]
fn dda_line_without_the_swap_draws_nothing_toward_smaller_i() {
    let code = script("dda-line", "no-swap");
    // (6, 3) → (0, 0): Δp_x = −6 < 0. The booklet swaps to (0, 0) → (6, 3) and plots
    // q_y = 0, ½, 1, … rounded: (0, 0) first. Without the swap q starts at x = ⌈6⌉ = 6 and
    // 6 < 0 fails at once: no pixel at all.
    let d = differs(
        "dda-line",
        &code,
        &[("x0", "6"), ("y0", "3"), ("x1", "0"), ("y1", "0")],
        &["your code plotted no pixel", "plots (0, 0) first"],
    );
    assert_eq!(d.pixel, Some((0, 0)));
}

// ---- grid-walk -----------------------------------------------------------------------------

#[test]
fn grid_walk_solution_agrees_everywhere() {
    agrees_everywhere("grid-walk", solution("grid-walk"));
    // Vertical (dq_j = 0, the booklet's offset is infinite or NaN), falling, off the screen,
    // zero length, and a short line whose end column's colour must be clamped.
    for sets in [
        &[("x0", "3.5"), ("y0", "1"), ("x1", "3.5"), ("y1", "10")][..],
        &[("x0", "5"), ("y0", "1"), ("x1", "1"), ("y1", "5")],
        &[("x0", "-3.7"), ("y0", "5"), ("x1", "30"), ("y1", "-2")],
        &[("x0", "10"), ("y0", "3"), ("x1", "10"), ("y1", "3")],
        // (9, 12.5) → (9, 12.75): the one row is 13, whose centre q_y = 13 lies 0.25 past p2,
        // so q's red there is 0.9 + 2 · (0.1 − 0.9) = −0.7: the lesson clamps it to 0.
        &[("x0", "9"), ("y0", "12.5"), ("x1", "9"), ("y1", "12.75")],
    ] {
        agrees("grid-walk", solution("grid-walk"), sets);
    }
}

#[test]
fn grid_walk_booklet_test_reports_a_pixel_only_the_extension_enters() {
    let code = script("grid-walk", "booklet-test");
    // (2.3, 0.6) → (10.3, 4.6): dq_y = ½. The first column is round(2.3) = 2, centre q_x = 2,
    // where q_y = 0.6 − 0.3 · ½ = 0.45. The booklet's offset = (½ − 0.45 + 0)/½ = 0.1, and
    // |0.1| < ½ says two pixels, ⌊q⌋ = (2, 0) and ⌈q⌉ = (2, 1). But the crossing of y = ½ is
    // at x = 2.1, left of p1: the segment's part of column 2, x in [2.3, 2.5), has y in
    // [0.6, 0.7), row 1 only. So the student's first pixel (2, 0) is one the booklet's
    // corrected walk never plots (its first is (2, 1)); the rest agree.
    let d = differs(
        "grid-walk",
        &code,
        &[("x0", "2.3"), ("y0", "0.6"), ("x1", "10.3"), ("y1", "4.6")],
        &["plotted (2, 0)", "1 pixel of yours not in its picture"],
    );
    assert_eq!(d.pixel, Some((2, 0)));
    caught_at_random("grid-walk", &code, "");
}

#[test]
fn grid_walk_missing_end_column_stops_a_column_short() {
    let code = script("grid-walk", "missing-end-column");
    // (0, 0) → (4, 1), the example of src/algo/grid_walk.rs: dq_y = ¼, q_y = 0, ¼, ½, ¾, 1 at
    // x = 0 … 4. Columns 0–3 give (0, 0), (1, 0), (2, 0) and (2, 1) (at x = 2 the segment
    // crosses y = ½), (3, 1): 5 pixels. Column 4 holds p2 (4 ∈ [3.5, 4.5)) and the segment's
    // part x in [3.5, 4), y in [0.875, 1): row 1. The booklet's q_x < 4 stops before it.
    let d = differs(
        "grid-walk",
        &code,
        &[("x0", "0"), ("y0", "0"), ("x1", "4"), ("y1", "1")],
        &["stopped after 5 plots", "goes on to plot (4, 1)"],
    );
    assert_eq!(d.pixel, Some((4, 1)));
    caught_at_random("grid-walk", &code, "");
}

#[test]
fn grid_walk_ceiling_start_misses_the_column_holding_p1() {
    let code = script("grid-walk", "ceiling-start");
    // (2.3, 0) → (6, 1): p1 lies in column round(2.3) = 2 (x in [1.5, 2.5)), where the
    // segment has x in [2.3, 2.5), y in [0, 0.054): pixel (2, 0). ⌈2.3⌉ = 3 starts a column
    // late; its first pixel (3, 0) is right, and (2, 0) never comes.
    let d = differs(
        "grid-walk",
        &code,
        &[("x0", "2.3"), ("y0", "0"), ("x1", "6"), ("y1", "1")],
        &[
            "plotted (3, 0)",
            "plots (2, 0), which your code never plots",
        ],
    );
    assert_eq!(d.pixel, Some((2, 0)));
}

// ---- bresenham -----------------------------------------------------------------------------

#[test]
fn bresenham_solution_agrees_everywhere_in_both_variants() {
    agrees_everywhere("bresenham", solution("bresenham"));
    agrees(
        "bresenham",
        solution("bresenham"),
        &[("variant", "no-divide")],
    );
    agrees_at_random_with(
        "bresenham",
        solution("bresenham"),
        &[("variant", "no-divide")],
    );
    // `float` only changes what is drawn beside the pixels; far ends, a falling steep line,
    // a zero-length line and the largest coordinates, in both variants.
    for variant in ["divide", "no-divide"] {
        for sets in [
            &[("float", "off")][..],
            &[("x0", "-40"), ("y0", "-7"), ("x1", "60"), ("y1", "20")],
            &[("x0", "30"), ("y0", "-7"), ("x1", "3"), ("y1", "40")],
            &[("x0", "5"), ("y0", "5"), ("x1", "5"), ("y1", "5")],
            &[
                ("x0", "-16777216"),
                ("y0", "3"),
                ("x1", "16777216"),
                ("y1", "-16777216"),
            ],
        ] {
            let mut sets = sets.to_vec();
            sets.push(("variant", variant));
            agrees("bresenham", solution("bresenham"), &sets);
        }
    }
}

#[test]
fn bresenham_truncating_division_goes_wrong_on_a_falling_line() {
    let code = script("bresenham", "truncating-division");
    // (5, 0) → (4, 3): Δy = 3, Δx = −1. Floor division: i = −1, r = 2; truncating: i = 0,
    // r = −1. Row 1: b = 2, a = 4, no carry, x = 4 + [4 ≥ 3] = 5; truncating b = −1, a = 5,
    // x = 5 + [−2 ≥ 3] = 5: the same. Row 2: b = 4, a = 3, carry: a = 4, b = 1, x = 4 +
    // [2 ≥ 3] = 4, and indeed 5 − 2/3 = 4.33 rounds to 4; truncating b = −2, a = 5, x = 5.
    let d = differs(
        "bresenham",
        &code,
        &[("x0", "5"), ("y0", "0"), ("x1", "4"), ("y1", "3")],
        &["plotted (5, 2)", "plots (4, 2)"],
    );
    assert_eq!(d.pixel, Some((5, 2)));
    caught_at_random("bresenham", &code, "");
}

#[test]
fn bresenham_printed_no_divide_moves_a_whole_dx_a_row() {
    let code = script("bresenham", "printed-no-divide");
    // ERRATA 16, the default line (2, 3) → (19, 10): steps in x, Δy (major) = 17, Δx = 7.
    // The first pixel is (2, 3) either way. Then the booklet's b = 7 (2·7 < 17) keeps a = 3:
    // (3, 3); as printed a = 3 + 7 = 10 and b stays 0: (3, 10).
    let d = differs(
        "bresenham",
        &code,
        &[("variant", "no-divide")],
        &["plotted (3, 10)", "plots (3, 3)"],
    );
    assert_eq!(d.pixel, Some((3, 10)));
    caught_at_random_with("bresenham", &code, &[("variant", "no-divide")], "");
}

#[test]
fn bresenham_no_divide_without_the_borrow_loop_goes_wrong_on_a_falling_line() {
    let code = script("bresenham", "no-borrow");
    // (5, 0) → (4, 3), no-divide: Δy = 3, Δx = −1. Row 1: b = −1, the borrow makes a = 4,
    // b = 2, x = 4 + [4 ≥ 3] = 5; without it a = 5, b = −1, x = 5: the same. Row 2: the
    // booklet's b = 1, a = 4, x = 4; without the borrow b = −2, a = 5, x = 5.
    let d = differs(
        "bresenham",
        &code,
        &[
            ("variant", "no-divide"),
            ("x0", "5"),
            ("y0", "0"),
            ("x1", "4"),
            ("y1", "3"),
        ],
        &["plotted (5, 2)", "plots (4, 2)"],
    );
    assert_eq!(d.pixel, Some((5, 2)));
    caught_at_random_with("bresenham", &code, &[("variant", "no-divide")], "");
}

#[test]
fn bresenham_less_or_equal_plots_the_far_end() {
    let code = script("bresenham", "less-or-equal");
    // The default (2, 3) → (19, 10): the booklet plots x = 2 … 18 (17 pixels); `<=` also
    // plots x = 19, where a + b/Δy = 3 + 17·7/17 = 10: p2 = (19, 10) itself.
    for variant in ["divide", "no-divide"] {
        let d = differs(
            "bresenham",
            &code,
            &[("variant", variant)],
            &["plotted (19, 10)", "never plots", "it stops after 17 plots"],
        );
        assert_eq!(d.pixel, Some((19, 10)));
    }
}

// ---- circle --------------------------------------------------------------------------------

#[test]
fn circle_solution_agrees_everywhere_in_both_variants() {
    agrees_everywhere("circle", solution("circle"));
    agrees_at_random_with("circle", solution("circle"), &[("variant", "interior")]);
    for variant in ["midpoint", "interior"] {
        for r in ["0", "1", "2", "5", "12"] {
            agrees(
                "circle",
                solution("circle"),
                &[("variant", variant), ("r", r)],
            );
        }
        // Partly off the screen, and far off it.
        agrees(
            "circle",
            solution("circle"),
            &[("variant", variant), ("r", "40"), ("cx", "3"), ("cy", "-5")],
        );
        agrees(
            "circle",
            solution("circle"),
            &[
                ("variant", variant),
                ("r", "4096"),
                ("cx", "100000"),
                ("cy", "-100000"),
            ],
        );
    }
}

#[test]
fn circle_printed_loop_never_plots_the_diagonal() {
    let code = script("circle", "printed-loop");
    // ERRATA 18, midpoint r = 7 around (12, 8): the nearest pixel per row of the octant is
    // x = −⌊√(49 − y²) + ½⌋ = −7, −7, −7, −6, −6, −5 for y = 0 … 5, and y = 5 ≤ −x = 5 is the
    // diagonal. `y < −x` stops there after 5 rows · 8 = 40 plots; the booklet's (corrected)
    // walk goes on to plot (−5, 5) + (12, 8) = (7, 13) and its mirrors.
    let d = differs(
        "circle",
        &code,
        &[],
        &["stopped after 40 plots", "goes on to plot (7, 13)"],
    );
    assert_eq!(d.pixel, Some((7, 13)));
    // Interior, r = 2: (−2, 0), then y = 1 gives P = 1 > 0, x = −1, and 1 < 1 stops: only
    // (±2, 0), (0, ±2), as ERRATA 18 says. The booklet's walk plots (−1, 1) + (12, 8) = (11, 9).
    let d = differs(
        "circle",
        &code,
        &[("variant", "interior"), ("r", "2")],
        &["stopped after 8 plots", "goes on to plot (11, 9)"],
    );
    assert_eq!(d.pixel, Some((11, 9)));
}

#[test]
fn circle_printed_start_values_step_inward_a_row_early() {
    let code = script("circle", "printed-start");
    // ERRATA 19, midpoint r = 7: printed P = −8, Px = −56, Py = 4, Pyy = 8. Row 1: P = −4, no
    // step. Row 2: P = −4 + 12 = 8 > 0, so x = −6 already; the corrected walk (P = −27,
    // then −23, −11) keeps x = −7 there (√45 = 6.71 rounds to 7). The student's first plot of row 2
    // is (−6, 2) + (12, 8) = (6, 10); the booklet's is (5, 10).
    let d = differs("circle", &code, &[], &["plotted (6, 10)", "plots (5, 10)"]);
    assert_eq!(d.pixel, Some((6, 10)));
}

#[test]
fn circle_printed_listing_is_what_listing_printed_runs() {
    let code = script("circle", "printed-listing");
    // Against the corrected listing the start values show first, at row 2 as above.
    let d = differs("circle", &code, &[], &["plotted (6, 10)", "plots (5, 10)"]);
    assert_eq!(d.pixel, Some((6, 10)));
    // The lesson set to listing = printed runs exactly these lines.
    for variant in ["midpoint", "interior"] {
        agrees(
            "circle",
            &code,
            &[("listing", "printed"), ("variant", variant)],
        );
        agrees_at_random_with(
            "circle",
            &code,
            &[("listing", "printed"), ("variant", variant)],
        );
    }
}

#[test]
fn circle_wrong_octant_test_plots_nothing() {
    let code = script("circle", "wrong-octant");
    // The walk starts at (−7, 0); `y ≤ x` is 0 ≤ −7, false at once. The booklet's first
    // plot is (−7, 0) + (12, 8) = (5, 8).
    let d = differs(
        "circle",
        &code,
        &[],
        &["your code plotted no pixel", "plots (5, 8) first"],
    );
    assert_eq!(d.pixel, Some((5, 8)));
}

#[test]
fn circle_walking_past_the_diagonal_falls_behind() {
    let code = script("circle", "past-the-diagonal");
    // Midpoint r = 7: rows 0–5 are the booklet's (48 plots). Row 6: P > 0 once more, x = −4;
    // (−4, 6) is the mirror of (−6, 4), already in the picture. Row 7: x = −3, one step per
    // row, though the circle is at x = 0 there: (−3, 7) + (12, 8) = (9, 15) is a pixel of no
    // row of the octant (the booklet has (−3, 6), the mirror of (−6, 3), in that column).
    let d = differs(
        "circle",
        &code,
        &[],
        &["plotted (9, 15)", "never plots", "it stops after 48 plots"],
    );
    assert_eq!(d.pixel, Some((9, 15)));
}

#[test]
fn dda_line_in_plain_floats_is_caught_at_an_exact_tie_and_told_how_to_decide_it() {
    // (11, 33) → (8, 19) steps in y: at y = 26, q_x = 11 − 7·3/14 = 9.5 exactly, so
    // ⌊9.5 + ½⌋ = 10; q_x summed as 8 + 3/14 + 3/14 + … is 9.499999999999995, which a script
    // following the listing in floats rounds to 9.
    let code = script("dda-line", "floats-as-listed");
    let d = differs(
        "dda-line",
        &code,
        &[
            ("x0", "11"),
            ("y0", "33"),
            ("x1", "8"),
            ("y1", "19"),
            ("width", "64"),
            ("height", "64"),
        ],
        &[
            "plotted (9, 26)",
            "plots (10, 26)",
            "This is an exact tie",
            "q_j is exactly 9.5, so ⌊q_j + ½⌋ gives 10",
            "9.499999999999995",
            "orient(a, b, [c, h]) > 0",
        ],
    );
    assert_eq!(d.pixel, Some((9, 26)));
    // Where no half lies on the line it agrees.
    agrees("dda-line", &code, &[]);
}
