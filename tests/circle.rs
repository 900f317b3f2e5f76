//! The midpoint circle (§1.6.6, Algorithm 1.3): hand-worked cases and exhaustive checks.

use pixelstep::algo::circle::{circle, circle_read, mirrors, Reading, Variant, MAX_RADIUS};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use std::collections::BTreeSet;

const BIG: Screen = Screen {
    width: 1024,
    height: 1024,
};
const C: (i64, i64) = (512, 512);

/// The distinct pixels, relative to the centre, and how many writes there were.
fn walk(r: i64, variant: Variant) -> (BTreeSet<(i64, i64)>, usize) {
    let mut out: Vec<Fragment> = Vec::new();
    circle(r, C, variant, BIG, &mut out);
    let set = out.iter().map(|f| (f.x - C.0, f.y - C.1)).collect();
    (set, out.len())
}

/// Integer square root: the largest s with s² ≤ n (0 for n ≤ 0).
fn isqrt(n: i64) -> i64 {
    if n <= 0 {
        return 0;
    }
    let mut s = (n as f64).sqrt() as i64;
    while s * s > n {
        s -= 1;
    }
    while (s + 1) * (s + 1) <= n {
        s += 1;
    }
    s
}

/// The octant 0 ≤ y ≤ −x, mirrored, with the pixel `column(y)` chosen in each row.
fn mirrored_octant(column: impl Fn(i64) -> i64) -> BTreeSet<(i64, i64)> {
    let mut set = BTreeSet::new();
    let mut y = 0;
    loop {
        let x = -column(y);
        if y > -x {
            break;
        }
        set.extend(mirrors(x, y));
        y += 1;
    }
    set
}

fn set(points: &[(i64, i64)]) -> BTreeSet<(i64, i64)> {
    points.iter().copied().collect()
}

/// The distinct pixels the listing as printed plots, relative to the centre.
fn walk_printed(r: i64, variant: Variant) -> BTreeSet<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    circle_read(r, C, variant, Reading::Printed, BIG, &mut out);
    out.iter().map(|f| (f.x - C.0, f.y - C.1)).collect()
}

/// The pixel nearest the circle in row `y`: the nearest integer to √(r² − y²).
fn nearest_column(r: i64, y: i64) -> i64 {
    let n = r * r - y * y;
    let s = isqrt(n);
    // s + 1 is nearer when n > (s + ½)², i.e. 4n > 4s² + 4s + 1 (never a tie).
    if 4 * n > 4 * s * s + 4 * s + 1 {
        s + 1
    } else {
        s
    }
}

#[test]
fn the_listing_as_printed_shows_errata_18_and_19() {
    // ERRATA 18: with `y < −x` r = 0 draws nothing and r = 2 only the four axis pixels.
    assert!(walk_printed(0, Variant::Interior).is_empty());
    assert_eq!(
        walk_printed(2, Variant::Interior),
        set(&[(-2, 0), (2, 0), (0, -2), (0, 2)])
    );
    // ERRATA 18 counts 201 of r = 0..399 wrong as printed, against the exact interior border.
    // ERRATA 19 counts 396 of r = 1..399 wrong with the printed midpoint start values alone
    // (loop test corrected); with the printed loop test as well, as here, two more are wrong
    // (r = 3 and r = 4, right with `≤`, lose their diagonal pixels): 398, against the nearest
    // pixel per row.
    let wrong_interior = (0..400)
        .filter(|&r| {
            walk_printed(r, Variant::Interior) != mirrored_octant(|y| isqrt(r * r - y * y))
        })
        .count();
    let wrong_midpoint = (1..400)
        .filter(|&r| {
            walk_printed(r, Variant::Midpoint) != mirrored_octant(|y| nearest_column(r, y))
        })
        .count();
    assert_eq!((wrong_interior, wrong_midpoint), (201, 398));
    // Corrected, none is wrong (checked in full below up to r = 300).
}

#[test]
fn radius_zero_is_one_pixel_and_radius_one_a_plus() {
    // The booklet's `y < −x` would draw nothing at all for r = 0 (ERRATA 18).
    for v in [Variant::Interior, Variant::Midpoint] {
        assert_eq!(walk(0, v).0, set(&[(0, 0)]), "{v:?}");
        assert_eq!(
            walk(1, v).0,
            set(&[(-1, 0), (1, 0), (0, -1), (0, 1)]),
            "{v:?}"
        );
    }
}

#[test]
fn radius_two_reaches_the_diagonal() {
    // Interior: y = 0: (−2, 0), P = 0. y = 1: P = 0 + 1 = 1 > 0, so x = −1, P = 1 − 3 = −2.
    // y = 1 ≤ 1: plot (−1, 1) — the diagonal pixel the booklet's `y < −x` never plots.
    let (px, writes) = walk(2, Variant::Interior);
    assert_eq!(
        px,
        set(&[
            (-2, 0),
            (2, 0),
            (0, -2),
            (0, 2),
            (-1, 1),
            (1, 1),
            (-1, -1),
            (1, -1)
        ])
    );
    // Each of the two loop turns writes all eight mirror images, duplicates included.
    assert_eq!(writes, 16);
}

#[test]
fn radius_three_by_hand() {
    // Midpoint: P = 1 − 12 = −11, Px = −16, Py = 4. y = 1: P = −7, no step: (−3, 1).
    // y = 2: P = −7 + 12 = 5 > 0: x = −2, P = −11. y = 2 ≤ 2: (−2, 2). y = 3: stop.
    let mid = mirrored_octant(|y| [3, 3, 2, 0][y as usize]);
    assert_eq!(walk(3, Variant::Midpoint).0, mid);
    // Interior: (−3, 0); y = 1: P = 1 > 0, x = −2, P = −4; y = 2: P = −1: (−2, 2).
    let interior = mirrored_octant(|y| [3, 2, 2, 0][y as usize]);
    assert_eq!(walk(3, Variant::Interior).0, interior);
}

#[test]
fn interior_variant_is_the_exact_interior_border_up_to_r_300() {
    for r in 0..=300 {
        let expected = mirrored_octant(|y| isqrt(r * r - y * y));
        assert_eq!(walk(r, Variant::Interior).0, expected, "r = {r}");
    }
}

#[test]
fn midpoint_variant_is_the_nearest_pixel_in_each_row_up_to_r_300() {
    for r in 0..=300 {
        // Nearest integer to √(r² − y²): never a tie, since (k + ½)² is not a whole number.
        let nearest = |y: i64| {
            let s = isqrt(r * r - y * y);
            let n = r * r - y * y;
            // s + 1 is nearer when n > (s + ½)², i.e. 4n > 4s² + 4s + 1.
            if 4 * n > 4 * s * s + 4 * s + 1 {
                s + 1
            } else {
                s
            }
        };
        let expected = mirrored_octant(nearest);
        let (got, _) = walk(r, Variant::Midpoint);
        assert_eq!(got, expected, "r = {r}");
        for &(x, y) in &got {
            let d = ((x * x + y * y) as f64).sqrt() - r as f64;
            assert!(d.abs() <= 0.5, "r = {r}: ({x}, {y}) is {d} from the circle");
        }
    }
}

#[test]
fn both_variants_are_eight_way_symmetric() {
    for v in [Variant::Interior, Variant::Midpoint] {
        for r in [0, 1, 2, 5, 17, 64, 99, 250] {
            let (px, _) = walk(r, v);
            for &(x, y) in &px {
                for m in mirrors(x, y) {
                    assert!(px.contains(&m), "{v:?} r = {r}: ({x}, {y}) lacks {m:?}");
                }
            }
        }
    }
}

#[test]
fn traced_equals_untraced_and_huge_radii_stay_bounded() {
    for v in [Variant::Interior, Variant::Midpoint] {
        for r in [0, 3, 40] {
            let mut plain: Vec<Fragment> = Vec::new();
            let mut traced = Trace::default();
            circle(r, (20, 20), v, Screen::new(48, 48), &mut plain);
            circle(r, (20, 20), v, Screen::new(48, 48), &mut traced);
            assert_eq!(plain, traced.pixels);
        }
        // Radii past the cap are clamped, negative ones are 0; off-screen writes are skipped.
        let mut t = Trace::default();
        circle(i64::MAX, (0, 0), v, Screen::new(16, 16), &mut t);
        assert!(t.len() <= 13 * (MAX_RADIUS as usize) + 10);
        assert!(t
            .pixels
            .iter()
            .all(|f| (0..16).contains(&f.x) && (0..16).contains(&f.y)));
        let mut t = Trace::default();
        circle(-5, (3, 3), v, Screen::new(16, 16), &mut t);
        assert_eq!(
            t.pixels.len(),
            8,
            "r = 0 after clamping: one pixel, written 8 times"
        );
    }
}

#[test]
fn a_clipped_circle_draws_the_on_screen_part_of_the_whole_one() {
    // Around C on BIG, every circle up to r = 500 lies inside the screen, and its pixels are
    // written without testing each one; moved to cross a smaller screen's edges, each pixel is
    // tested. The clipped circle must be the whole one moved, less the pixels off the screen,
    // in the same order (some of the centres leave it whole on the small screen too).
    let screen = Screen::new(301, 257);
    for variant in [Variant::Midpoint, Variant::Interior] {
        for reading in [Reading::Corrected, Reading::Printed] {
            for r in (0..=500).step_by(7) {
                let mut whole: Vec<Fragment> = Vec::new();
                circle_read(r, C, variant, reading, BIG, &mut whole);
                for centre in [(0, 0), (r, r), (r + 1, 3), (37, -r), (150, 128), (-r, 40)] {
                    let mut clipped: Vec<Fragment> = Vec::new();
                    circle_read(r, centre, variant, reading, screen, &mut clipped);
                    let want: Vec<Fragment> = whole
                        .iter()
                        .map(|f| Fragment {
                            x: f.x - C.0 + centre.0,
                            y: f.y - C.1 + centre.1,
                            ..*f
                        })
                        .filter(|f| screen.contains(f.x, f.y))
                        .collect();
                    assert_eq!(clipped, want, "r = {r} around {centre:?}");
                }
            }
        }
    }
}
