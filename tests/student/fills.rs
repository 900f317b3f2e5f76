//! Fills and curves: triangle-fill (§1.5, Algorithm 1.2), polygon-fill (§1.5, the edge table)
//! and forward-diff (§1.6.2). Each lesson's own script agrees everywhere; each script with a
//! classic mistake is caught where working the algorithm by hand says it must be: the pixel,
//! and what the booklet's algorithm does instead. The hand work is in each test's comment; the
//! pixel sets were also checked with a few lines of Python apart from the app (exact fractions:
//! a pixel centre (X, Y) is in a triangle or polygon iff ymin ≤ Y < ymax and x_l(Y) ≤ X <
//! x_r(Y), the even-odd pairs for the polygon; the difference table of y = x² by integers).

use super::{
    agrees, agrees_at_random_with, agrees_everywhere, caught_at_random, caught_at_random_with,
    differs, script, solution,
};

// ---- triangle-fill -------------------------------------------------------------------------

/// The right triangle (0, 0), (4, 0), (0, 4): rows 0 … 3, row Y spans [0, 4 − Y).
const RIGHT_TRIANGLE: [(&str, &str); 6] = [
    ("x0", "0"),
    ("y0", "0"),
    ("x1", "4"),
    ("y1", "0"),
    ("x2", "0"),
    ("y2", "4"),
];

#[test]
fn triangle_fill_solution_agrees_everywhere() {
    agrees_everywhere("triangle-fill", solution("triangle-fill"));
    for sets in [
        // Flat bottom, flat top, and the right triangle of the module doc.
        &RIGHT_TRIANGLE[..],
        &[
            ("x0", "0"),
            ("y0", "0"),
            ("x1", "4"),
            ("y1", "4"),
            ("x2", "0"),
            ("y2", "4"),
        ],
        // Off the screen on every side: edges start at row 0, spans at column 0.
        &[
            ("x0", "-5.5"),
            ("y0", "-3"),
            ("x1", "30"),
            ("y1", "7.25"),
            ("x2", "3"),
            ("y2", "40"),
        ],
        // Collinear corners: the long edge reaches row 6 at x = 9.000000000000002 and the
        // upper edge starts at pm = (9, 6) exactly, so the span [9, 9.000000000000002) holds
        // pixel 9. The comparison must be exact (Rhai's own `<` on floats would call the two
        // equal and plot nothing).
        &[
            ("x0", "12"),
            ("y0", "4.25"),
            ("x1", "9"),
            ("y1", "6"),
            ("x2", "6"),
            ("y2", "7.75"),
        ],
        // No height at all.
        &[
            ("x0", "1"),
            ("y0", "3"),
            ("x1", "9"),
            ("y1", "3"),
            ("x2", "5"),
            ("y2", "3"),
        ],
    ] {
        agrees("triangle-fill", solution("triangle-fill"), sets);
    }
}

#[test]
fn triangle_fill_solution_agrees_with_the_second_triangle() {
    let code = solution("triangle-fill");
    // The defaults' neighbour shares the edge p1–p2: the two fills tile it, no pixel twice.
    let remarks = agrees("triangle-fill", code, &[("second", "on")]);
    assert!(remarks.is_empty(), "{remarks:?}");
    // The right triangle and its mirror (4, 0), (0, 4), (4, 4) tile the 4 × 4 square.
    let mut square = RIGHT_TRIANGLE.to_vec();
    square.extend([("x3", "4"), ("y3", "4"), ("second", "on")]);
    let remarks = agrees("triangle-fill", code, &square);
    assert!(remarks.is_empty(), "{remarks:?}");
    agrees_at_random_with("triangle-fill", code, &[("second", "on")]);
}

#[test]
fn triangle_fill_less_or_equal_at_the_top_writes_the_flat_top_row() {
    let code = script("triangle-fill", "top-edge-included");
    // (0, 0), (4, 4), (0, 4): sorted pb = (0, 0), pm = (4, 4), pt = (0, 4) (the tie stays in
    // order), a flat top at y = 4, so only lines 4–6 run: qa on (0, 0) → (4, 4), qc on
    // (0, 0) → (0, 4), row Y spans [0, Y): rows 1, 2, 3 give 1 + 2 + 3 = 6 pixels, and row 4
    // is out (4 < 4 fails). With `<=` the student's loop also runs Y = 4, span [0, 4): pixels
    // (0, 4) … (3, 4), whose centres lie on the top edge. The first is the 7th write.
    let d = differs(
        "triangle-fill",
        &code,
        &[
            ("x0", "0"),
            ("y0", "0"),
            ("x1", "4"),
            ("y1", "4"),
            ("x2", "0"),
            ("y2", "4"),
        ],
        &[
            "plotted (0, 4), which the booklet's algorithm never plots",
            "stops after 6",
            "4 pixels of yours not in its picture",
        ],
    );
    assert_eq!(d.pixel, Some((0, 4)));
    // A pointed top adds only an empty span (l_x = r_x at pt): the defaults agree.
    agrees("triangle-fill", &code, &[]);
    caught_at_random("triangle-fill", &code, "never plots");
}

#[test]
fn triangle_fill_less_or_equal_at_the_right_writes_the_hypotenuse_pixel() {
    let code = script("triangle-fill", "right-edge-included");
    // (0, 0), (4, 0), (0, 4): flat bottom, lines 7–10: qe on (4, 0) → (0, 4), x = 4 − Y,
    // qc on (0, 0) → (0, 4), x = 0. Row 0 spans [0, 4): (0, 0) … (3, 0), then row 1 starts
    // with (0, 1), the booklet's 5th write. With `q_x <= r_x` the student's row 0 goes on to
    // (4, 0), whose centre lies on the right edge (the hypotenuse): its 5th write.
    let d = differs(
        "triangle-fill",
        &code,
        &RIGHT_TRIANGLE,
        &[
            "plotted (4, 0)",
            "(0, 1)",
            "4 pixels of yours not in its picture",
        ],
    );
    assert_eq!(d.pixel, Some((4, 0)));
    caught_at_random("triangle-fill", &code, "");
}

#[test]
fn triangle_fill_rounded_span_start_writes_a_pixel_left_of_the_edge() {
    let code = script("triangle-fill", "span-start-rounded");
    // (0.3, 0), (6, 0), (0.3, 4): flat bottom; the left edge is x = 0.3 on every row. Row 0
    // spans [0.3, 6): the booklet starts at ⌈0.3⌉ = 1 and writes (1, 0) first; the student's
    // ⌊0.3 + ½⌋ = 0 writes (0, 0) first, whose centre x = 0 is left of the edge. One such
    // pixel on each of rows 0 … 3.
    let d = differs(
        "triangle-fill",
        &code,
        &[
            ("x0", "0.3"),
            ("y0", "0"),
            ("x1", "6"),
            ("y1", "0"),
            ("x2", "0.3"),
            ("y2", "4"),
        ],
        &[
            "plotted (0, 0)",
            "(1, 0)",
            "4 pixels of yours not in its picture",
        ],
    );
    assert_eq!(d.pixel, Some((0, 0)));
    // On the defaults too: the left end of the rows is the long edge (2.5, 1.5) → (6.4, 13.7),
    // x = 2.5 + (Y − 1.5) · 3.9/12.2: 2.66 and 2.98 on rows 2 and 3 (⌈x⌉ = ⌊x + ½⌋ = 3), then
    // 3.30 on row 4, where the booklet starts at 4 and the student at 3.
    differs("triangle-fill", &code, &[], &["plotted (3, 4)", "(4, 4)"]);
}

#[test]
fn triangle_fill_colour_not_interpolated_along_the_span() {
    let code = script("triangle-fill", "colour-not-interpolated");
    // (0, 0) red, (4, 0) green, (0, 4) blue: row 0 runs from qc = (0, 0) red to qe = (4, 0)
    // green, dp = (1, 0, −¼, ¼, 0). Pixel (0, 0) is red on both sides; at (1, 0) the booklet
    // has red + dp = (0.75, 0.25, 0), the student still l's red (1, 0, 0). Same pixels.
    let d = differs(
        "triangle-fill",
        &code,
        &[
            ("x0", "0"),
            ("y0", "0"),
            ("c0", "1,0,0"),
            ("x1", "4"),
            ("y1", "0"),
            ("c1", "0,1,0"),
            ("x2", "0"),
            ("y2", "4"),
            ("c2", "0,0,1"),
        ],
        &[
            "plotted (1, 0) in colour",
            "1, 0, 0",
            "colours it",
            "0.75, 0.25, 0",
        ],
    );
    assert_eq!(d.pixel, Some((1, 0)));
}

#[test]
fn triangle_fill_ignoring_second_misses_the_neighbour() {
    let code = script("triangle-fill", "second-ignored");
    // The right triangle (10 pixels, as above), then with second=on its mirror (4, 0),
    // (0, 4), (4, 4): pb = (4, 0), pm = (0, 4), pt = (4, 4), a flat top; qa on (4, 0) →
    // (0, 4), x = 4 − Y, qc on x = 4: row 0 is empty, row 1 gives (3, 1) first — the
    // booklet's 11th write, after the student's code has stopped.
    let mut sets = RIGHT_TRIANGLE.to_vec();
    sets.extend([("x3", "4"), ("y3", "4"), ("second", "on")]);
    let d = differs(
        "triangle-fill",
        &code,
        &sets,
        &[
            "stopped after 10",
            "goes on to plot (3, 1)",
            "triangle = 2",
            "6 pixels of its missing from yours",
        ],
    );
    assert_eq!(d.pixel, Some((3, 1)));
    // With second=off there is nothing to miss; with it on, random neighbours are missed.
    agrees("triangle-fill", &code, &RIGHT_TRIANGLE);
    caught_at_random_with("triangle-fill", &code, &[("second", "on")], "triangle = 2");
}

// ---- polygon-fill --------------------------------------------------------------------------

/// A pentagon with a vertex on a whole row: A(2, 0), B(6, 0), C(6, 4), D(2, 4), E(0, 2).
/// Edges AB and CD are horizontal; AE runs (2, 0) → (0, 2), ED (0, 2) → (2, 4), BC x = 6.
/// Rows 0 … 3 span [2, 6), [1, 6), [0, 6), [1, 6): 4 + 5 + 6 + 5 = 20 pixels.
const PENTAGON: (&str, &str) = ("points", "2,0;6,0;6,4;2,4;0,2");

#[test]
fn polygon_fill_solution_agrees_everywhere() {
    agrees_everywhere("polygon-fill", solution("polygon-fill"));
    for points in [
        PENTAGON.1,
        // A bow tie (edges cross), a triangle off the screen, a repeated vertex.
        "0,0;10,10;10,0;0,10",
        "-3.5,-2;30,3.25;5,20",
        "1,1;5,1;5,1;3,6",
    ] {
        agrees(
            "polygon-fill",
            solution("polygon-fill"),
            &[("points", points)],
        );
    }
}

#[test]
fn polygon_fill_vertex_counted_twice_breaks_the_pairs_on_its_row() {
    let code = script("polygon-fill", "vertex-counted-twice");
    // The pentagon: at Y = 2 AE has reached its top (yhi = 2) and ED starts there. The
    // booklet drops AE (yhi ≤ Y): crossings [0, 6], row 2 is (0, 2) … (5, 2). The student
    // keeps AE too (its x = 2 − 2 = 0): crossings [0, 0, 6], the pair (0, 0) is empty and 6
    // is left unpaired: row 2 is empty. Rows 0 and 1 agree (9 pixels), so the booklet's 10th
    // write is (0, 2) while the student's is (1, 3), row 3's first.
    let d = differs(
        "polygon-fill",
        &code,
        &[PENTAGON],
        &[
            "plotted (1, 3); the booklet's algorithm plots (0, 2), which your code never plots",
            "Y = 2",
            "6 pixels of its missing from yours",
        ],
    );
    assert_eq!(d.pixel, Some((0, 2)));
    caught_at_random("polygon-fill", &code, "never plots");
}

#[test]
fn polygon_fill_less_or_equal_along_the_scanline_writes_the_right_edge() {
    let code = script("polygon-fill", "span-end-included");
    // The pentagon's right edge is x = 6 on every row. Row 0 spans [2, 6): (2, 0) … (5, 0),
    // then row 1 starts with (1, 1), the booklet's 5th write. With `X <= xb` the student's
    // 5th write is (6, 0), whose centre lies on the right edge; one such pixel per row.
    let d = differs(
        "polygon-fill",
        &code,
        &[PENTAGON],
        &[
            "plotted (6, 0)",
            "(1, 1)",
            "4 pixels of yours not in its picture",
        ],
    );
    assert_eq!(d.pixel, Some((6, 0)));
    caught_at_random("polygon-fill", &code, "");
}

#[test]
fn polygon_fill_horizontal_edges_in_the_table_are_inert() {
    let code = script("polygon-fill", "horizontal-edges-kept");
    // Keeping horizontal edges is no difference under the half-open rule: such an edge has
    // ylo = yhi, so on the row it enters (line 4, ylo ≤ Y) it also leaves (line 5, yhi ≤ Y)
    // before its x (infinite, or NaN from 0 · ∞) reaches the crossings. The pentagon has
    // two, on whole rows 0 and 4; the verdict rightly agrees, here and at random.
    let remarks = agrees("polygon-fill", &code, &[PENTAGON]);
    assert!(remarks.is_empty(), "{remarks:?}");
    agrees_everywhere("polygon-fill", &code);
}

// ---- forward-diff --------------------------------------------------------------------------

/// y = x², columns 0 … 3: y = 0, 1, 4, 9; y′ = 1, 3, 5; y″ = 2, 2; y‴ = 0.
const SQUARE: [(&str, &str); 6] = [
    ("a", "0"),
    ("b", "1"),
    ("c", "0"),
    ("d", "0"),
    ("xs", "0"),
    ("xe", "4"),
];

#[test]
fn forward_diff_solution_agrees_everywhere() {
    agrees_everywhere("forward-diff", solution("forward-diff"));
    for sets in [
        &SQUARE[..],
        // Starting left of the screen and ending past it, an empty range, huge coefficients.
        &[("xs", "-5"), ("xe", "40")],
        &[("xs", "10"), ("xe", "3")],
        &[("a", "1e6"), ("b", "-1e6"), ("c", "1e6"), ("d", "-1e6")],
        // y(15) = 6.5 exactly, a tie the table's round-off decides (6.499999999999451 → 6):
        // the script's table must be built as the lesson's is.
        &[("a", "0.01"), ("b", "-0.33"), ("c", "3"), ("d", "2")],
    ] {
        agrees("forward-diff", solution("forward-diff"), sets);
    }
}

#[test]
fn forward_diff_updating_y1_before_y0_runs_ahead() {
    let code = script("forward-diff", "update-order");
    // y = x²: the booklet plots (0, 0), then y0 = 0 + 1 = 1, y′0 = 1 + 2 = 3: (1, 1), (2, 4),
    // (3, 9). The student adds y″0 to y′0 first (y′0 = 3), then y0 = 0 + 3 = 3: its second
    // pixel is (1, 3), then (2, 8), (3, 15).
    let d = differs(
        "forward-diff",
        &code,
        &SQUARE,
        &[
            "plotted (1, 3); the booklet's algorithm plots (1, 1)",
            "y0 = 1",
            "3 pixels of yours not in its picture, 3 pixels of its missing from yours",
        ],
    );
    assert_eq!(d.pixel, Some((1, 3)));
    // On the defaults y0 runs ahead from the second column too.
    differs("forward-diff", &code, &[], &["plots (2, 5)"]);
}

#[test]
fn forward_diff_less_or_equal_plots_column_xe() {
    let code = script("forward-diff", "end-included");
    // y = x², xe = 3: the booklet plots x = 0, 1, 2 and stops (3 < 3 fails); the student's
    // loop also runs x = 3: (3, 9).
    let mut sets = SQUARE.to_vec();
    sets[5] = ("xe", "3");
    let d = differs(
        "forward-diff",
        &code,
        &sets,
        &[
            "plotted (3, 9), which the booklet's algorithm never plots",
            "stops after 3",
        ],
    );
    assert_eq!(d.pixel, Some((3, 9)));
    // On the defaults the extra column x = 23 has y = 16.7, row 17: off the 16-row screen.
    agrees("forward-diff", &code, &[]);
    caught_at_random("forward-diff", &code, "never plots");
}

#[test]
fn forward_diff_round_half_away_from_zero_loses_a_row_0_tie() {
    let code = script("forward-diff", "rounds-half-away");
    // y = x − ½: y(0) = −0.5 exactly. ⌊−0.5 + ½⌋ = 0, so the booklet plots (0, 0); Rhai's
    // round(−0.5) = −1, off the screen. Then y = 0.5, 1.5, 2.5 round up both ways: the
    // student's first write is (1, 1), in the booklet's picture. Only ties at −½ differ on
    // the screen, and the practice inputs do not make one: this is caught by hand only.
    let d = differs(
        "forward-diff",
        &code,
        &[
            ("a", "0"),
            ("b", "0"),
            ("c", "1"),
            ("d", "-0.5"),
            ("xe", "4"),
        ],
        &[
            "plotted (1, 1); the booklet's algorithm plots (0, 0), which your code never plots",
            "y0 = −0.5 is exactly halfway between two pixels",
            "1 pixel of its missing from yours",
        ],
    );
    assert_eq!(d.pixel, Some((0, 0)));
}

#[test]
fn triangle_fill_in_plain_floats_is_caught_at_a_centre_on_the_right_edge() {
    // Corners (28, 8), (25, 29), (17, 9): the long edge (28, 8)–(25, 29) is at
    // x = 28 − 3·7/21 = 27 on row 15 (and 26 on row 22), exactly on pixel (27, 15)'s centre, a
    // right edge, so the pixel is out; r_x stepped up 7 rows is 27.000000000000004, so a script
    // following the listing in floats writes it: the first difference.
    let code = script("triangle-fill", "floats-as-listed");
    let d = differs(
        "triangle-fill",
        &code,
        &[
            ("x0", "28"),
            ("y0", "8"),
            ("x1", "25"),
            ("y1", "29"),
            ("x2", "17"),
            ("y2", "9"),
            ("second", "off"),
            ("width", "64"),
            ("height", "64"),
        ],
        &[
            "(27, 15)",
            "This is an exact tie",
            "r_x is exactly 27",
            "a centre on a right edge is out",
            "orient(a, b, [X, Y]) ≤ 0",
        ],
    );
    assert_eq!(d.pixel, Some((27, 15)));
}
