//! The double-DDA triangle fill (§1.5, Algorithm 1.2): hand-worked cases, a brute-force
//! pixel-centre oracle, and watertight meshes.

use pixelstep::algo::dda_line::line_point;
use pixelstep::algo::triangle::triangle;
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;
use std::collections::{BTreeMap, BTreeSet};

fn fill(p: [[f64; 2]; 3], screen: Screen) -> Vec<(i64, i64)> {
    let mut out: Vec<Fragment> = Vec::new();
    let v = p.map(|q| line_point(q[0], q[1], [0.5; 3]));
    triangle(v, 1, screen, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Brute force by edge functions: the on-screen pixel centres strictly inside the triangle.
/// (Random real vertices put no centre exactly on an edge.)
fn inside_oracle(p: [[f64; 2]; 3], screen: Screen) -> BTreeSet<(i64, i64)> {
    let w = cross(p[0], p[1], p[2]);
    let mut out = BTreeSet::new();
    if w == 0.0 {
        return out;
    }
    for y in 0..screen.height {
        for x in 0..screen.width {
            let c = [x as f64, y as f64];
            let e = [
                cross(p[0], p[1], c),
                cross(p[1], p[2], c),
                cross(p[2], p[0], c),
            ];
            if e.iter().all(|v| v * w > 0.0) {
                out.insert((x, y));
            }
        }
    }
    out
}

#[test]
fn right_triangle_by_hand() {
    // Rows 0..3 (4 is the top vertex's row, excluded); row Y spans [0, 4 − Y): the centres on
    // the hypotenuse x + y = 4 are on a right edge and left out.
    assert_eq!(
        fill([[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]], Screen::new(8, 8)),
        [
            (0, 0),
            (1, 0),
            (2, 0),
            (3, 0),
            (0, 1),
            (1, 1),
            (2, 1),
            (0, 2),
            (1, 2),
            (0, 3)
        ]
    );
}

#[test]
fn flat_top_and_flat_bottom_need_no_division_by_zero() {
    let screen = Screen::new(8, 8);
    // Flat bottom at y = 0: only lines 7–10 run. (0, 0)-(4, 0)-(2, 2): row Y spans [Y, 4 − Y),
    // so row 0 is [0, 4) and row 1 is [1, 3); row 2 is the top vertex's, excluded.
    assert_eq!(
        fill([[0.0, 0.0], [4.0, 0.0], [2.0, 2.0]], screen),
        [(0, 0), (1, 0), (2, 0), (3, 0), (1, 1), (2, 1)]
    );
    // Flat top at y = 2: only lines 2–6 run. Row 0 spans [2, 2) — empty; row 1 spans [1, 3).
    assert_eq!(
        fill([[2.0, 0.0], [0.0, 2.0], [4.0, 2.0]], screen),
        [(1, 1), (2, 1)]
    );
}

#[test]
fn degenerate_and_non_finite_triangles_write_nothing() {
    let screen = Screen::new(8, 8);
    assert_eq!(fill([[0.0, 0.0], [2.0, 2.0], [4.0, 4.0]], screen), []);
    assert_eq!(fill([[1.0, 1.0], [1.0, 1.0], [1.0, 1.0]], screen), []);
    assert_eq!(fill([[0.0, 3.0], [5.0, 3.0], [7.0, 3.0]], screen), []);
    assert_eq!(fill([[0.0, 0.0], [f64::NAN, 2.0], [4.0, 4.0]], screen), []);
    let mut t = Trace::default();
    let v =
        [[0.0, 0.0], [f64::INFINITY, 2.0], [4.0, 4.0]].map(|q| line_point(q[0], q[1], [0.0; 3]));
    triangle(v, 1, screen, &mut t);
    assert!(t.pixels.is_empty() && t.len() == 1);
}

#[test]
fn a_huge_triangle_is_clipped_to_the_screen() {
    let screen = Screen::new(16, 16);
    let px = fill([[-1e12, -1e12], [1e12, -1e12], [0.0, 1e12]], screen);
    let set: BTreeSet<_> = px.iter().copied().collect();
    assert_eq!(set.len(), px.len(), "no pixel twice");
    assert_eq!(set.len(), 256, "the whole screen, once");
}

/// A jittered grid of `n × n` cells of side `s` over `[0, n·s]²`, each cell cut along a random
/// diagonal; inner vertices move by `jitter(k)`. Jitter up to `s/5` in each coordinate keeps
/// every cell convex, so its two triangles never overlap.
fn mesh(n: usize, s: f64, jitter: &[[f64; 2]], diagonals: &[bool]) -> Vec<[[f64; 2]; 3]> {
    let at = |i: usize, j: usize| {
        let mut p = [i as f64 * s, j as f64 * s];
        if i > 0 && i < n && j > 0 && j < n {
            let d = jitter[(j * (n + 1) + i) % jitter.len()];
            p = [p[0] + d[0], p[1] + d[1]];
        }
        p
    };
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if diagonals[(j * n + i) % diagonals.len()] {
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            } else {
                tris.push([a, b, d]);
                tris.push([b, c, d]);
            }
        }
    }
    tris
}

fn assert_watertight(tris: &[[[f64; 2]; 3]], side: i64) -> Result<(), TestCaseError> {
    let screen = Screen::new(side, side);
    let mut count: BTreeMap<(i64, i64), usize> = BTreeMap::new();
    for t in tris {
        for p in fill(*t, screen) {
            *count.entry(p).or_default() += 1;
        }
    }
    for y in 0..side {
        for x in 0..side {
            let n = count.get(&(x, y)).copied().unwrap_or(0);
            prop_assert_eq!(n, 1, "pixel ({}, {}) written {} times", x, y, n);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    #[test]
    fn fill_is_exactly_the_centres_inside(
        ax in -4.0..36.0_f64, ay in -4.0..36.0_f64,
        bx in -4.0..36.0_f64, by in -4.0..36.0_f64,
        cx in -4.0..36.0_f64, cy in -4.0..36.0_f64,
    ) {
        let screen = Screen::new(32, 32);
        let p = [[ax, ay], [bx, by], [cx, cy]];
        let px = fill(p, screen);
        let set: BTreeSet<(i64, i64)> = px.iter().copied().collect();
        prop_assert_eq!(set.len(), px.len(), "a pixel written twice");
        prop_assert_eq!(set, inside_oracle(p, screen));
    }

    #[test]
    fn meshes_with_half_integer_vertices_cover_every_pixel_once(
        jitter in prop::collection::vec((-1_i32..=1, -1_i32..=1), 49),
        diagonals in prop::collection::vec(any::<bool>(), 36),
    ) {
        // Vertices on a half-integer lattice put many pixel centres exactly on shared edges.
        let jitter: Vec<[f64; 2]> = jitter.iter().map(|&(a, b)| [f64::from(a) * 0.5, f64::from(b) * 0.5]).collect();
        assert_watertight(&mesh(6, 4.0, &jitter, &diagonals), 24)?;
    }

    #[test]
    fn meshes_with_real_vertices_cover_every_pixel_once(
        jitter in prop::collection::vec((-0.75..0.75_f64, -0.75..0.75_f64), 49),
        diagonals in prop::collection::vec(any::<bool>(), 36),
    ) {
        let jitter: Vec<[f64; 2]> = jitter.iter().map(|&(a, b)| [a, b]).collect();
        assert_watertight(&mesh(6, 4.0, &jitter, &diagonals), 24)?;
    }

    #[test]
    fn traced_equals_untraced(
        ax in -4.0..20.0_f64, ay in -4.0..20.0_f64,
        bx in -4.0..20.0_f64, by in -4.0..20.0_f64,
        cx in -4.0..20.0_f64, cy in -4.0..20.0_f64,
    ) {
        let v = [[ax, ay], [bx, by], [cx, cy]].map(|q| line_point(q[0], q[1], [0.2, 0.4, 0.6]));
        let mut plain: Vec<Fragment> = Vec::new();
        let mut traced = Trace::default();
        triangle(v, 1, Screen::new(16, 16), &mut plain);
        triangle(v, 1, Screen::new(16, 16), &mut traced);
        prop_assert_eq!(&plain, &traced.pixels);
    }
}

proptest! {
    /// The generic fill the fragment-shading lessons use makes exactly Algorithm 1.2's pixels,
    /// in the same order, with the same interpolated vector.
    #[test]
    fn fragments_are_the_triangles_pixels(
        p in prop::array::uniform3([-4.0..40.0_f64, -4.0..40.0_f64])
    ) {
        use pixelstep::algo::triangle::fragments;
        use pixelstep::algo::PVec;
        let screen = Screen::new(36, 36);
        let colours = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let mut out: Vec<Fragment> = Vec::new();
        let v: [_; 3] = std::array::from_fn(|k| line_point(p[k][0], p[k][1], colours[k]));
        triangle(v, 1, screen, &mut out);
        let f = fragments(v.map(|q| PVec(q.0)), screen);
        prop_assert_eq!(out.len(), f.len());
        for (a, (x, y, q)) in out.iter().zip(&f) {
            prop_assert_eq!((a.x, a.y), (*x, *y));
            prop_assert_eq!(a.rgba[0], q[2].clamp(0.0, 1.0));
        }
    }
}

/// Many random meshes, from a fixed seed (and so the same each run): half of them on the
/// half-integer lattice, where pixel centres fall on shared edges, half with real jitter.
/// `PIXELSTEP_MESHES` sets how many (the long run: 100,000); `cargo test` runs 2,000.
#[test]
fn random_meshes_are_watertight() {
    let n: u64 = std::env::var("PIXELSTEP_MESHES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000);
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for k in 0..n {
        let lattice = k % 2 == 0;
        let jitter: Vec<[f64; 2]> = (0..49)
            .map(|_| {
                let mut d = || {
                    if lattice {
                        (next() % 3) as f64 * 0.5 - 0.5
                    } else {
                        ((next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 1.5
                    }
                };
                [d(), d()]
            })
            .collect();
        let diagonals: Vec<bool> = (0..36).map(|_| next() % 2 == 0).collect();
        if let Err(e) = assert_watertight(&mesh(6, 4.0, &jitter, &diagonals), 24) {
            panic!(
                "mesh {k} ({}): {e}",
                if lattice { "lattice" } else { "real" }
            );
        }
    }
    println!("{n} meshes watertight");
}
