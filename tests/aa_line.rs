//! The anti-aliased line (§1.4.2's exercise) against an independent area oracle.

use std::collections::BTreeMap;

use pixelstep::algo::aa_line::aa_line;
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;

mod common;
use common::{dda, run_line, BIG};

fn coverage(a: [f64; 2], b: [f64; 2], screen: Screen) -> BTreeMap<(i64, i64), f64> {
    let out: Vec<Fragment> = run_line(aa_line, a, b, screen);
    let mut map = BTreeMap::new();
    for f in out {
        assert!(
            map.insert((f.x, f.y), f.rgba[3]).is_none(),
            "({}, {}) written twice",
            f.x,
            f.y
        );
    }
    map
}

/// The band's area in every pixel, by the midpoint rule over `n` slices of each column, each
/// slice's overlap of `[y − ½, y + ½]` with the pixel's `[k − ½, k + ½]` computed directly.
fn oracle(a: [f64; 2], b: [f64; 2], n: usize) -> BTreeMap<(i64, i64), f64> {
    let (i, j) = if (b[0] - a[0]).abs() > (b[1] - a[1]).abs() {
        (0, 1)
    } else {
        (1, 0)
    };
    let (lo, hi) = if a[i] <= b[i] { (a, b) } else { (b, a) };
    let slope = (hi[j] - lo[j]) / (hi[i] - lo[i]);
    let mut map = BTreeMap::new();
    let first = (lo[i] + 0.5).floor() as i64;
    let last = (hi[i] + 0.5).floor() as i64;
    for col in first..=last {
        let c0 = (col as f64 - 0.5).max(lo[i]);
        let c1 = (col as f64 + 0.5).min(hi[i]);
        if c1 <= c0 {
            continue;
        }
        let w = (c1 - c0) / n as f64;
        for s in 0..n {
            let t = c0 + (s as f64 + 0.5) * w;
            let y = lo[j] + (t - lo[i]) * slope;
            let (y0, y1) = (y - 0.5, y + 0.5);
            for k in (y0.floor() as i64)..=(y1.ceil() as i64) {
                let overlap = (y1.min(k as f64 + 0.5) - y0.max(k as f64 - 0.5)).max(0.0);
                if overlap > 0.0 {
                    let key = if i == 0 { (col, k) } else { (k, col) };
                    *map.entry(key).or_insert(0.0) += overlap * w;
                }
            }
        }
    }
    map
}

fn close(got: &BTreeMap<(i64, i64), f64>, want: &BTreeMap<(i64, i64), f64>, tol: f64) {
    for (k, v) in want {
        let g = got.get(k).copied().unwrap_or(0.0);
        assert!((g - v).abs() <= tol, "pixel {k:?}: got {g}, oracle {v}");
    }
    for (k, g) in got {
        let v = want.get(k).copied().unwrap_or(0.0);
        assert!((g - v).abs() <= tol, "pixel {k:?}: got {g}, oracle {v}");
    }
}

#[test]
fn the_worked_example() {
    let got = coverage([0.0, 0.0], [4.0, 1.0], BIG);
    let want: BTreeMap<(i64, i64), f64> = [
        ((0, 0), 0.46875),
        ((0, 1), 0.03125),
        ((1, 0), 0.75),
        ((1, 1), 0.25),
        ((2, 0), 0.5),
        ((2, 1), 0.5),
        ((3, 0), 0.25),
        ((3, 1), 0.75),
        ((4, 0), 0.03125),
        ((4, 1), 0.46875),
    ]
    .into_iter()
    .collect();
    close(&got, &want, 1e-12);
}

#[test]
fn a_zero_length_line_has_no_coverage() {
    assert!(coverage([3.0, 3.0], [3.0, 3.0], BIG).is_empty());
}

#[test]
fn traced_equals_untraced() {
    let (a, b) = ([1.3, 2.7], [20.2, 11.9]);
    let t: Trace = run_line(aa_line, a, b, BIG);
    let plain: Vec<Fragment> = run_line(aa_line, a, b, BIG);
    assert_eq!(t.pixels, plain);
}

fn point() -> impl Strategy<Value = [f64; 2]> {
    [8.0..56.0_f64, 8.0..56.0_f64]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn coverage_is_the_band_area(a in point(), b in point()) {
        prop_assume!((a[0] - b[0]).abs().max((a[1] - b[1]).abs()) > 0.01);
        close(&coverage(a, b, BIG), &oracle(a, b, 4000), 1e-5);
    }

    #[test]
    fn columns_sum_to_the_segments_share(a in point(), b in point()) {
        let major = if (b[0] - a[0]).abs() > (b[1] - a[1]).abs() { 0 } else { 1 };
        prop_assume!((a[major] - b[major]).abs() > 0.01);
        let cov = coverage(a, b, BIG);
        let mut per: BTreeMap<i64, f64> = BTreeMap::new();
        for (&(x, y), &v) in &cov {
            *per.entry(if major == 0 { x } else { y }).or_insert(0.0) += v;
        }
        let (lo, hi) = (a[major].min(b[major]), a[major].max(b[major]));
        for (&col, &sum) in &per {
            let share = ((col as f64 + 0.5).min(hi) - (col as f64 - 0.5).max(lo)).max(0.0);
            prop_assert!((sum - share).abs() < 1e-9, "column {}: {} vs {}", col, sum, share);
        }
        let total: f64 = per.values().sum();
        prop_assert!((total - (hi - lo)).abs() < 1e-8);
    }

    #[test]
    fn the_dda_pixel_has_the_most_coverage(a in point(), b in point()) {
        prop_assume!((a[0] - b[0]).abs().max((a[1] - b[1]).abs()) > 0.01);
        let cov = coverage(a, b, BIG);
        let major = if (b[0] - a[0]).abs() > (b[1] - a[1]).abs() { 0 } else { 1 };
        let (lo, hi) = (a[major].min(b[major]), a[major].max(b[major]));
        for (x, y) in dda(a, b, BIG) {
            let col = if major == 0 { x } else { y };
            if (col as f64 - 0.5) < lo || (col as f64 + 0.5) > hi {
                continue; // an end column: covered only in part
            }
            let mine = cov.get(&(x, y)).copied().unwrap_or(0.0);
            let best = cov
                .iter()
                .filter(|((px, py), _)| if major == 0 { *px == col } else { *py == col })
                .map(|(_, v)| *v)
                .fold(0.0, f64::max);
            prop_assert!(mine >= best - 1e-9, "({}, {}): {} < {}", x, y, mine, best);
        }
    }

    #[test]
    fn either_direction_gives_the_same_coverage(a in point(), b in point()) {
        let ab = coverage(a, b, BIG);
        let ba = coverage(b, a, BIG);
        close(&ab, &ba, 1e-9);
    }
}

#[test]
fn bad_input_never_panics() {
    let bad = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        5e-324,
    ];
    for &u in &bad {
        for &v in &[0.0, 3.5, u] {
            coverage([u, v], [10.0, 3.0], Screen::new(32, 32));
            coverage([1.0, 2.0], [v, u], Screen::new(32, 32));
        }
    }
}
