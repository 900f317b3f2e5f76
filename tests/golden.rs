//! Hand-worked pixel lists for the DDA line (§1.4.1) and the grid walk (§1.4.2).
//!
//! Every expected list below was worked out by hand from the listing; the comments show the
//! arithmetic so that a reader can check it without running anything.

mod common;
use common::{dda, dda_trace, walk, walk_trace, BIG};
use pixelstep::algo::dda_line::{dda_line, line_point};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace, Value};

/// A hand-worked line: its ends, and the pixels written, in order.
type Worked = ([f64; 2], [f64; 2], &'static [(i64, i64)]);

/// The DDA's hand-worked lines that need nothing but their pixels checked.
const DDA_LINES: [Worked; 5] = [
    // Horizontal, the far end left out. i = x, dp = (1, 0); q_x = 0, 1, 2, 3; 4 is p2.
    ([0.0, 0.0], [4.0, 0.0], &[(0, 0), (1, 0), (2, 0), (3, 0)]),
    // Vertical, stepping rows: |Δx| > |Δy| is false, so i = y.
    ([1.0, 0.0], [1.0, 3.0], &[(1, 0), (1, 1), (1, 2)]),
    // 45°, stepping rows: |Δx| = |Δy|, the test is ">", so i = y; one pixel per row.
    ([0.0, 0.0], [3.0, 3.0], &[(0, 0), (1, 1), (2, 2)]),
    // Steep, halves rounded up. i = y, dp = (¼, 1): q_x = 0, ¼, ½, ¾ → 0, 0, 1 (½ rounds
    // up), 1.
    ([0.0, 0.0], [1.0, 4.0], &[(0, 0), (0, 1), (1, 2), (1, 3)]),
    // Fractional end points, starting at the ceiling. Δp = (3.2, 1.6), dp = (1, ½),
    // dp0 = (⌈0.5⌉ − 0.5)·dp = (½, ¼): q = (1, 0.45), then (2, 0.95), (3, 1.45); q_x = 4 is
    // not < 3.7.
    ([0.5, 0.2], [3.7, 1.8], &[(1, 0), (2, 1), (3, 1)]),
];

#[test]
fn dda_hand_worked_lines() {
    for (a, b, want) in DDA_LINES {
        assert_eq!(dda(a, b, BIG), want, "{a:?} → {b:?}");
    }
}

#[test]
fn dda_negative_slope_and_either_order() {
    // i = x, dp = (1, −½): q_y = 3, 2½, 2, 1½, 1, ½ → 3, 3, 2, 2, 1, 1.
    let expected = [(0, 3), (1, 3), (2, 2), (3, 2), (4, 1), (5, 1)];
    assert_eq!(dda([0.0, 3.0], [6.0, 0.0], BIG), expected);
    // Given the other way round, lines 8–10 swap the ends: the same pixels, (6, 0) still out.
    assert_eq!(dda([6.0, 0.0], [0.0, 3.0], BIG), expected);
}

#[test]
fn dda_end_points_in_one_pixel_may_draw_nothing() {
    // Both ends are in pixel (1, 1), but no whole x lies in [1.1, 1.3): no column centre.
    assert_eq!(dda([1.1, 1.2], [1.3, 1.25], BIG), []);
    // The grid walk does report the one pixel the segment is in.
    assert_eq!(walk([1.1, 1.2], [1.3, 1.25], BIG), [(1, 1)]);
}

#[test]
fn zero_length_lines_write_nothing_and_say_why() {
    for p in [[2.0, 3.0], [2.5, 3.5], [0.0, 0.0]] {
        assert_eq!(dda(p, p, BIG), []);
        assert_eq!(walk(p, p, BIG), []);
        let t = dda_trace(p, p, BIG);
        let last = t.steps.last().expect("steps");
        assert_eq!(last.line, 11);
        assert!(matches!(last.var("stopped"), Some(Value::Text(s)) if s.contains("zero-length")));
    }
}

#[test]
fn dda_colour_is_interpolated_along_the_line() {
    let mut out: Vec<Fragment> = Vec::new();
    let (a, b) = (
        line_point(0.0, 0.0, [1.0, 0.0, 0.0]),
        line_point(4.0, 0.0, [0.0, 0.0, 1.0]),
    );
    dda_line(a, b, BIG, &mut out);
    let rgba: Vec<[f64; 4]> = out.iter().map(|f| f.rgba).collect();
    assert_eq!(
        rgba,
        [
            [1.0, 0.0, 0.0, 1.0],
            [0.75, 0.0, 0.25, 1.0],
            [0.5, 0.0, 0.5, 1.0],
            [0.25, 0.0, 0.75, 1.0]
        ]
    );
}

#[test]
fn dda_trace_walks_the_listing_lines_in_order() {
    let t = dda_trace([0.0, 0.0], [2.0, 1.0], BIG);
    let lines: Vec<u32> = t.steps.iter().map(|s| s.line).collect();
    // No swap (lines 9, 10 skipped); two pixels, then the failing loop test.
    assert_eq!(
        lines,
        [1, 2, 3, 4, 8, 11, 12, 13, 14, 16, 17, 14, 16, 17, 14]
    );
    // Each step counts the pixels written so far, its own included.
    let counts: Vec<usize> = t.steps.iter().map(|s| s.pixels()).collect();
    assert_eq!(counts, [0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2]);
    assert!(matches!(t.steps[9].var("pixel"), Some(Value::Pixel(0, 0))));
    let swap = dda_trace([2.0, 1.0], [0.0, 0.0], BIG);
    let lines: Vec<u32> = swap.steps.iter().take(8).map(|s| s.line).collect();
    assert_eq!(lines, [1, 2, 3, 4, 8, 9, 10, 11]);
}

#[test]
fn dda_is_clipped_to_the_screen_and_bounded() {
    let screen = Screen::new(8, 8);
    // §1.8: dp0 jumps straight to column 0, and the loop stops at column 8.
    let px = dda([-1e30, 2.0], [1e30, 2.0], screen);
    assert_eq!(px, (0..8).map(|x| (x, 2)).collect::<Vec<_>>());
    let t = dda_trace([-1e30, 2.0], [1e30, 2.0], screen);
    assert!(t.len() < 40, "{} steps", t.len());
    // A line whose j leaves the screen writes only its on-screen pixels.
    // q_y = 6, 6½, 7, 7½ …: rows 6, 7, 7, then 8 and up, off the 8-row screen.
    assert_eq!(
        dda([0.0, 6.0], [8.0, 10.0], screen),
        [(0, 6), (1, 7), (2, 7)]
    );
}

#[test]
fn grid_walk_includes_both_end_columns() {
    // (0, 0) → (4, 1), dp = (1, ¼). Columns 0..=4, each with its part [lo, hi):
    //   0: [0, ½)    j 0 … ⅛     row 0
    //   1: [½, 1½)   j ⅛ … ⅜     row 0
    //   2: [1½, 2½)  j ⅜ … ⅝     rows 0 and 1 (crossing ½ at x = 2)
    //   3: [2½, 3½)  j ⅝ … ⅞     row 1
    //   4: [3½, 4)   j ⅞ … 1     row 1   ← the booklet never visits column 4
    assert_eq!(
        walk([0.0, 0.0], [4.0, 1.0], BIG),
        [(0, 0), (1, 0), (2, 0), (2, 1), (3, 1), (4, 1)]
    );
}

#[test]
fn grid_walk_ignores_the_lines_extension() {
    // (0.875, 0.5625) → (3.875, 2.0625), dp = (1, ½), all exact in binary.
    // Column 1: q_j = 0.625, offset = (½ − 0.625) / ½ = −¼, so the booklet plots rows 0 and 1.
    // But the crossing x = 0.75 lies before p1 (0.875): only the extension enters (1, 0).
    //   1: [0.875, 1½)  j 0.5625 … 0.875   row 1
    //   2: [1½, 2½)     j 0.875 … 1.375    row 1
    //   3: [2½, 3½)     j 1.375 … 1.875    rows 1 and 2
    //   4: [3½, 3.875)  j 1.875 … 2.0625   row 2   ← the booklet never visits column 4
    let a = [0.875, 0.5625];
    let b = [3.875, 2.0625];
    assert_eq!(walk(a, b, BIG), [(1, 1), (2, 1), (3, 1), (3, 2), (4, 2)]);
    // The trace records the booklet's own test beside the corrected one.
    let t = walk_trace(a, b, BIG);
    let first_column = t.steps.iter().find(|s| s.line == 15).expect("a column");
    assert_eq!(first_column.var("offset"), Some(&Value::Num(-0.25)));
    assert_eq!(
        first_column.var("booklet: |offset| < ½"),
        Some(&Value::Bool(true))
    );
    let plot = t
        .steps
        .iter()
        .find(|s| s.line == 21)
        .expect("a single-row plot");
    assert!(matches!(plot.var("pixel"), Some(Value::Pixel(1, 1))));
    // Column 3 reaches two rows: line 18 writes ⌊q⌋ = (3, 1), then line 19 ⌈q⌉ = (3, 2).
    let lower = t
        .steps
        .iter()
        .position(|s| s.line == 18)
        .expect("a two-row plot");
    assert_eq!(t.steps[lower].var("pixel"), Some(&Value::Pixel(3, 1)));
    assert_eq!(t.steps[lower + 1].line, 19);
    assert_eq!(t.steps[lower + 1].var("pixel"), Some(&Value::Pixel(3, 2)));
}

#[test]
fn grid_walk_starts_in_the_column_holding_p1() {
    // p1_x = 0.25 lies in column 0 ([−½, ½)); the booklet would start at ⌈0.25⌉ = 1.
    // Column 2 holds the points just before p2 = (2, 0), so it is in; p2 itself is not.
    assert_eq!(walk([0.25, 0.0], [2.0, 0.0], BIG), [(0, 0), (1, 0), (2, 0)]);
}

#[test]
fn grid_walk_through_corners_enters_one_pixel_there() {
    // (0, 0) → (2, 2) passes the corners (½, ½) and (1½, 1½), each of which belongs to the
    // pixel above and right of it alone (squares are half-open). i = y, rows 0, 1, 2.
    assert_eq!(walk([0.0, 0.0], [2.0, 2.0], BIG), [(0, 0), (1, 1), (2, 2)]);
    // Falling: (0, 2) → (2, 0); the swap walks rows up from p1 = (2, 0), x = 2 − y.
    //   row 0, y in [0, ½):    x in (1½, 2]  → column 2
    //   row 1, y in [½, 1½):   x in (½, 1½]  → columns 1 and 2 (x = 1½ at y = ½ is (2, 1))
    //   row 2, y in [1½, 2):   x in (0, ½]   → columns 0 and 1 (p2 = (0, 2) itself excluded)
    assert_eq!(
        walk([0.0, 2.0], [2.0, 0.0], BIG),
        [(2, 0), (1, 1), (2, 1), (0, 2), (1, 2)]
    );
}

#[test]
fn traces_have_bounded_steps_and_consistent_pixel_counts() {
    let t: Trace = walk_trace([0.0, 0.0], [63.0, 20.0], BIG);
    assert!(!t.capped);
    let mut last = 0;
    for s in &t.steps {
        assert!(s.pixels() >= last);
        last = s.pixels();
    }
    assert_eq!(last, t.pixels.len());
}
