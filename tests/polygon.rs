//! The edge-table polygon fill (§1.5): hand-worked shapes, a brute-force even-odd oracle, and
//! agreement with the triangle fill on convex polygons.

use pixelstep::algo::dda_line::line_point;
use pixelstep::algo::polygon::{global_edge_table, polygon_fill};
use pixelstep::algo::triangle::triangle;
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;
use std::collections::BTreeSet;

fn fill(points: &[[f64; 2]], screen: Screen) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    polygon_fill(points, screen, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// Brute force: a centre is inside when an odd number of edges (bottom y in, top y out) cross
/// its row at or left of it.
fn even_odd(points: &[[f64; 2]], screen: Screen) -> BTreeSet<(i64, i64)> {
    let n = points.len();
    let mut out = BTreeSet::new();
    for y in 0..screen.height {
        for x in 0..screen.width {
            let (px, py) = (x as f64, y as f64);
            let mut crossings = 0;
            for k in 0..n {
                let (a, b) = (points[k], points[(k + 1) % n]);
                let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
                if lo[1] <= py && py < hi[1] {
                    let cx = lo[0] + (py - lo[1]) * (hi[0] - lo[0]) / (hi[1] - lo[1]);
                    if cx <= px {
                        crossings += 1;
                    }
                }
            }
            if crossings % 2 == 1 {
                out.insert((x, y));
            }
        }
    }
    out
}

#[test]
fn a_square_fills_its_half_open_interior() {
    let px = fill(
        &[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
        Screen::new(8, 8),
    );
    let expected: Vec<(i64, i64)> = (0..4).flat_map(|y| (0..4).map(move |x| (x, y))).collect();
    assert_eq!(px, expected);
}

#[test]
fn the_global_edge_table_skips_horizontal_edges_and_sorts_by_ylo() {
    let get = global_edge_table(&[[0.0, 0.0], [4.0, 0.0], [2.0, 3.0]]);
    assert_eq!(get.len(), 2);
    assert!(get.iter().all(|e| e.ylo == 0.0 && e.yhi == 3.0));
    assert_eq!((get[0].x, get[0].dxdy), (0.0, 2.0 / 3.0));
    assert_eq!((get[1].x, get[1].dxdy), (4.0, -2.0 / 3.0));
}

#[test]
fn a_concave_u_by_hand() {
    // A U: outer 0..6 × 0..4, notch 2..4 × 2..4. Rows 0, 1 are full; rows 2, 3 have two spans.
    let u = [
        [0.0, 0.0],
        [6.0, 0.0],
        [6.0, 4.0],
        [4.0, 4.0],
        [4.0, 2.0],
        [2.0, 2.0],
        [2.0, 4.0],
        [0.0, 4.0],
    ];
    let px = fill(&u, Screen::new(8, 8));
    let mut expected: Vec<(i64, i64)> = (0..2).flat_map(|y| (0..6).map(move |x| (x, y))).collect();
    for y in 2..4 {
        expected.extend([(0, y), (1, y), (4, y), (5, y)]);
    }
    assert_eq!(px, expected);
}

#[test]
fn a_self_crossing_bow_tie_and_a_star_keep_their_even_odd_holes() {
    let screen = Screen::new(24, 16);
    let bow = [[0.0, 0.0], [8.0, 8.0], [8.0, 0.0], [0.0, 8.0]];
    assert_eq!(
        fill(&bow, screen).into_iter().collect::<BTreeSet<_>>(),
        even_odd(&bow, screen)
    );
    let star: Vec<[f64; 2]> = (0..5)
        .map(|k| {
            let a = std::f64::consts::FRAC_PI_2 + f64::from(k) * 4.0 * std::f64::consts::PI / 5.0;
            [11.5 + 7.6 * a.cos(), 7.3 + 7.2 * a.sin()]
        })
        .collect();
    let px: BTreeSet<_> = fill(&star, screen).into_iter().collect();
    assert!(!px.contains(&(11, 7)), "the centre of the star is a hole");
    assert!(px.contains(&(11, 13)), "its top point is filled");
    assert_eq!(px, even_odd(&star, screen));
}

#[test]
fn bad_polygons_stop_with_a_reason() {
    let screen = Screen::new(8, 8);
    assert_eq!(fill(&[[0.0, 0.0], [1.0, 1.0]], screen), []);
    assert_eq!(fill(&[[0.0, 0.0], [4.0, 0.0], [f64::NAN, 3.0]], screen), []);
    assert_eq!(fill(&[[0.0, 2.0], [4.0, 2.0], [6.0, 2.0]], screen), []);
    let huge = fill(
        &[[-1e15, -1e15], [1e15, -1e15], [1e15, 1e15], [-1e15, 1e15]],
        screen,
    );
    assert_eq!(huge.len(), 64, "clipped to the screen");
}

fn polygon() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec(
        (-4.0..36.0_f64, -4.0..36.0_f64).prop_map(|(x, y)| [x, y]),
        3..9,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn fill_equals_the_even_odd_oracle(points in polygon()) {
        let screen = Screen::new(32, 32);
        let px = fill(&points, screen);
        let set: BTreeSet<(i64, i64)> = px.iter().copied().collect();
        prop_assert_eq!(set.len(), px.len(), "a pixel written twice");
        prop_assert_eq!(set, even_odd(&points, screen));
    }

    #[test]
    fn a_convex_polygon_equals_its_triangle_fan(
        cx in 8.0..24.0_f64, cy in 8.0..24.0_f64, r in 2.0..9.0_f64, n in 3_usize..9, turn in 0.0..6.3_f64,
    ) {
        let screen = Screen::new(32, 32);
        let points: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let a = turn + k as f64 * std::f64::consts::TAU / n as f64;
                [cx + r * a.cos(), cy + r * a.sin()]
            })
            .collect();
        let mut fan: Vec<Fragment> = Vec::new();
        for k in 1..n - 1 {
            let v = [points[0], points[k], points[k + 1]].map(|p| line_point(p[0], p[1], [0.0; 3]));
            triangle(v, 1, screen, &mut fan);
        }
        let fan_set: BTreeSet<(i64, i64)> = fan.iter().map(|f| (f.x, f.y)).collect();
        prop_assert_eq!(fan_set.len(), fan.len(), "the fan overlaps itself");
        prop_assert_eq!(fill(&points, screen).into_iter().collect::<BTreeSet<_>>(), fan_set);
    }

    #[test]
    fn traced_equals_untraced(points in polygon()) {
        let mut plain: Vec<Fragment> = Vec::new();
        let mut traced = Trace::default();
        polygon_fill(&points, Screen::new(32, 32), &mut plain);
        polygon_fill(&points, Screen::new(32, 32), &mut traced);
        prop_assert_eq!(&plain, &traced.pixels);
    }
}
