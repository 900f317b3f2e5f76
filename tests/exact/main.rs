//! Exact agreement of the rasterizers with their rules: the DDA line, the grid walk, the
//! triangle fill (`triangle`, `fragments`, `depth_fragments`) and the even-odd polygon fill.
//!
//! The reference here is written apart from the app's code, from the rules alone, in exact
//! rational arithmetic (`i128` numerator and denominator; no float takes part in any decision).
//! Device coordinates: pixel `(X, Y)` is the half-open unit square `[X − ½, X + ½) × [Y − ½,
//! Y + ½)` centred on the integer point, y up; a `W × H` screen holds pixels `0..W × 0..H`.
//!
//! 1. DDA line: the axis `i` is x when `|Δx| > |Δy|`, else y; the ends are ordered so that
//!    `p1_i < p2_i`; for each whole `k` with `max(⌈p1_i⌉, 0) ≤ k < min(p2_i, size_i)` the
//!    other coordinate is `q_j = p1_j + (k − p1_i)·Δ_j/Δ_i` and the pixel's `j` is
//!    `⌊q_j + ½⌋`, in increasing `k`.
//! 2. Grid walk: every pixel whose square holds a point of the half-open segment `[p1, p2)`
//!    (the ends ordered as the DDA orders them).
//! 3. Triangle fill: centre `(X, Y)` is in when `ymin ≤ Y < ymax` and `xl(Y) ≤ X < xr(Y)`,
//!    `[xl, xr]` the triangle's intersection with the line `y = Y`.
//! 4. Polygon fill: `X` is in on row `Y` when an odd number of edges with `ylo ≤ Y < yhi`
//!    cross the row at or left of `X`.
//!
//! The inputs are whole numbers, halves and quarters (each exact in an `f64`), on a 64 × 64
//! screen, inside it (2…40) or across its sides (−8…72), plus the cases of the bug report.

#[path = "../common/mod.rs"]
mod common;
mod reference;

use common::Gen;
use pixelstep::algo::dda_line::{dda_line, line_point};
use pixelstep::algo::depth_test::depth_fragments;
use pixelstep::algo::grid_walk::grid_walk;
use pixelstep::algo::polygon::polygon_fill;
use pixelstep::algo::triangle::{fragments, triangle};
use pixelstep::algo::{PVec, Screen};
use pixelstep::trace::Fragment;
use reference::*;
use std::collections::BTreeSet;
use std::fmt;

/// The screen every case is drawn on.
const SCREEN: Screen = Screen {
    width: 64,
    height: 64,
};

/// Random cases per algorithm and per kind of input.
const CASES: usize = 300;

/// How many failing cases an assertion message shows in full.
const SHOWN: usize = 6;

/// How many pixels of one list (missing, extra…) a message shows.
const SHOWN_PIXELS: usize = 10;

// ---------------------------------------------------------------------------------------------
// The app.

/// The colour of every line point.
const GREY: [f64; 3] = [0.5; 3];

/// The positions of the app's fragments, in order.
fn positions(f: &[Fragment]) -> Vec<Pixel> {
    f.iter().map(|f| (f.x, f.y)).collect()
}

/// The pixels the app's DDA writes for `p1 → p2`, in order.
fn app_dda(p1: Pt, p2: Pt, screen: Screen) -> Vec<Pixel> {
    let (a, b) = (to_f64(p1), to_f64(p2));
    let mut rec: Vec<Fragment> = Vec::new();
    dda_line(
        line_point(a[0], a[1], GREY),
        line_point(b[0], b[1], GREY),
        screen,
        &mut rec,
    );
    positions(&rec)
}

/// The pixels the app's grid walk writes for `p1 → p2`, in order.
fn app_walk(p1: Pt, p2: Pt, screen: Screen) -> Vec<Pixel> {
    let (a, b) = (to_f64(p1), to_f64(p2));
    let mut rec: Vec<Fragment> = Vec::new();
    grid_walk(
        line_point(a[0], a[1], GREY),
        line_point(b[0], b[1], GREY),
        screen,
        &mut rec,
    );
    positions(&rec)
}

/// The pixels the app's `triangle` writes for corners `p`, in order.
fn app_triangle(p: [Pt; 3], tag: i64, screen: Screen) -> Vec<Pixel> {
    let mut rec: Vec<Fragment> = Vec::new();
    let v = p.map(|q| {
        let [x, y] = to_f64(q);
        line_point(x, y, GREY)
    });
    triangle(v, tag, screen, &mut rec);
    positions(&rec)
}

/// The pixels of the app's `fragments` for corners `p`, in order.
fn app_fragments(p: [Pt; 3], screen: Screen) -> Vec<Pixel> {
    fragments(p.map(|q| PVec(to_f64(q))), screen)
        .into_iter()
        .map(|(x, y, _)| (x, y))
        .collect()
}

/// The pixels of the app's `depth_fragments` for corners `p` at depths `z`, in order.
fn app_depth(p: [Pt; 3], z: [f64; 3], screen: Screen) -> Vec<Pixel> {
    let c = [0, 1, 2].map(|k| {
        let [x, y] = to_f64(p[k]);
        [x, y, z[k]]
    });
    depth_fragments(c, screen).map(|(x, y, _)| (x, y)).collect()
}

/// The pixels the app's polygon fill writes for `points`, in order.
fn app_polygon(points: &[Pt], screen: Screen) -> Vec<Pixel> {
    let p: Vec<[f64; 2]> = points.iter().map(|&q| to_f64(q)).collect();
    let mut rec: Vec<Fragment> = Vec::new();
    polygon_fill(&p, screen, &mut rec);
    positions(&rec)
}

// ---------------------------------------------------------------------------------------------
// Comparing and reporting.

/// Up to [`SHOWN_PIXELS`] of `p`, and how many more there are.
fn list(p: &[Pixel]) -> String {
    let mut s: Vec<String> = p
        .iter()
        .take(SHOWN_PIXELS)
        .map(|(x, y)| format!("({x}, {y})"))
        .collect();
    if p.len() > SHOWN_PIXELS {
        s.push(format!("… {} more", p.len() - SHOWN_PIXELS));
    }
    format!("[{}]", s.join(", "))
}

/// How the app's pixels `got` differ from the set `want`, as a set, with any pixel written
/// more than once: `None` when they agree, else the number of pixels wrong and what they are.
fn set_diff(got: &[Pixel], want: &BTreeSet<Pixel>) -> Option<(usize, String)> {
    let mut seen = BTreeSet::new();
    let mut twice = BTreeSet::new();
    for &p in got {
        if !seen.insert(p) {
            twice.insert(p);
        }
    }
    let missing: Vec<Pixel> = want.difference(&seen).copied().collect();
    let extra: Vec<Pixel> = seen.difference(want).copied().collect();
    let twice: Vec<Pixel> = twice.into_iter().collect();
    let wrong = missing.len() + extra.len() + twice.len();
    if wrong == 0 {
        return None;
    }
    let mut parts = Vec::new();
    for (name, v) in [("missing", &missing), ("extra", &extra), ("twice", &twice)] {
        if !v.is_empty() {
            parts.push(format!("{name} {}", list(v)));
        }
    }
    Some((wrong, parts.join("; ")))
}

/// How the app's pixels `got` differ from the sequence `want`: as [`set_diff`], and when the
/// pixels are the same but their order is not, the two orders.
fn seq_diff(got: &[Pixel], want: &[Pixel]) -> Option<(usize, String)> {
    if got == want {
        return None;
    }
    let set: BTreeSet<Pixel> = want.iter().copied().collect();
    set_diff(got, &set).or_else(|| {
        Some((
            1,
            format!("same pixels, other order: {} for {}", list(got), list(want)),
        ))
    })
}

/// Panics, naming `what` and the case, when `diff` found a disagreement.
fn assert_agrees(what: &str, case: &str, diff: Option<(usize, String)>) {
    if let Some((wrong, text)) = diff {
        panic!("{what} {case}: {wrong} pixel(s) disagree with the exact rule: {text}");
    }
}

/// One case that disagrees: its inputs, the number of pixels wrong, and what they are.
struct Mismatch {
    /// The case's inputs.
    case: String,
    /// Pixels missing, extra or written twice.
    wrong: usize,
    /// Which they are.
    text: String,
}

/// Collects the disagreements of a run of random cases and fails with a summary.
struct Tally {
    /// The test's name.
    name: &'static str,
    /// Cases checked.
    cases: usize,
    /// The cases that disagree.
    failed: Vec<Mismatch>,
}

impl Tally {
    /// An empty tally for test `name`.
    fn new(name: &'static str) -> Self {
        Tally {
            name,
            cases: 0,
            failed: Vec::new(),
        }
    }

    /// Counts one case described by `case`; `diff` is its comparison.
    fn check(&mut self, case: impl FnOnce() -> String, diff: Option<(usize, String)>) {
        self.cases += 1;
        if let Some((wrong, text)) = diff {
            self.failed.push(Mismatch {
                case: case(),
                wrong,
                text,
            });
        }
    }

    /// Panics when any case disagreed, with the counts and the first few cases.
    fn finish(self) {
        if self.failed.is_empty() {
            return;
        }
        let pixels: usize = self.failed.iter().map(|m| m.wrong).sum();
        let shown: Vec<String> = self
            .failed
            .iter()
            .take(SHOWN)
            .map(|m| format!("  {}: {} wrong: {}", m.case, m.wrong, m.text))
            .collect();
        panic!(
            "{}: {} of {} cases disagree with the exact rule ({} pixels wrong in all); first \
             ones:\n{}",
            self.name,
            self.failed.len(),
            self.cases,
            pixels,
            shown.join("\n")
        );
    }
}

/// A point for a message.
struct Show(Pt);

impl fmt::Display for Show {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}, {})", self.0[0].to_f64(), self.0[1].to_f64())
    }
}

/// Points for a message.
fn show_all(p: &[Pt]) -> String {
    p.iter()
        .map(|&q| Show(q).to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

// ---------------------------------------------------------------------------------------------
// Random inputs.

/// What random coordinates a test draws.
#[derive(Clone, Copy, Debug)]
enum Kind {
    /// Whole numbers in 2…40.
    Whole,
    /// Multiples of ½ in 2…40.
    Half,
    /// Multiples of ¼ in 2…40.
    Quarter,
    /// Whole numbers, halves or quarters (one of them per case) in −8…72: across the
    /// screen's sides.
    Clipped,
}

/// Draws of exact inputs.
impl Gen {
    /// The denominator of a case's coordinates.
    fn den(&mut self, kind: Kind) -> i128 {
        match kind {
            Kind::Whole => 1,
            Kind::Half => 2,
            Kind::Quarter => 4,
            Kind::Clipped => [1, 2, 4][self.below(3) as usize],
        }
    }

    /// A coordinate, a multiple of `1 / den` in the range of `kind`.
    fn coord(&mut self, kind: Kind, den: i128) -> Rat {
        let (lo, hi): (i128, i128) = match kind {
            Kind::Clipped => (-8, 72),
            _ => (2, 40),
        };
        let steps = (hi - lo) * den + 1;
        let k = i128::from(self.below(steps as u64));
        Rat::new(lo * den + k, den)
    }

    /// A point with coordinates in the range of `kind`, multiples of `1 / den`.
    fn point(&mut self, kind: Kind, den: i128) -> Pt {
        [self.coord(kind, den), self.coord(kind, den)]
    }

    /// `N` points for one case of `kind`.
    fn points<const N: usize>(&mut self, kind: Kind) -> [Pt; N] {
        let den = self.den(kind);
        [(); N].map(|()| self.point(kind, den))
    }
}

/// The seed of a test: its name hashed (FNV-1a), so that each test has its own cases and the
/// same ones on every run.
fn seed(name: &str) -> u64 {
    name.bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01B3)
    })
}

// ---------------------------------------------------------------------------------------------
// Random cases, per algorithm.

/// `CASES` random cases of `kind`: `case` draws one from the generator and gives its
/// description and the comparison of the app with the reference.
fn random_cases(
    name: &'static str,
    mut case: impl FnMut(&mut Gen) -> (String, Option<(usize, String)>),
) {
    let mut g = Gen(seed(name));
    let mut t = Tally::new(name);
    for _ in 0..CASES {
        let (what, diff) = case(&mut g);
        t.check(|| what, diff);
    }
    t.finish();
}

/// The DDA on `CASES` random lines of `kind`, the pixels and their order.
fn dda_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let [a, b] = g.points(kind);
        let what = format!("dda_line {} → {}", Show(a), Show(b));
        (
            what,
            seq_diff(&app_dda(a, b, SCREEN), &ref_dda(a, b, SCREEN)),
        )
    });
}

/// The grid walk on `CASES` random lines of `kind`, as sets, no pixel twice.
fn walk_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let [a, b] = g.points(kind);
        let what = format!("grid_walk {} → {}", Show(a), Show(b));
        (
            what,
            set_diff(&app_walk(a, b, SCREEN), &ref_walk(a, b, SCREEN)),
        )
    });
}

/// `triangle` on `CASES` random triangles of `kind`, as sets, no pixel twice.
fn triangle_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let p: [Pt; 3] = g.points(kind);
        let what = format!("triangle {}", show_all(&p));
        (
            what,
            set_diff(&app_triangle(p, 1, SCREEN), &ref_triangle(p, SCREEN)),
        )
    });
}

/// `fragments` on `CASES` random triangles of `kind`, as sets, no pixel twice.
fn fragments_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let p: [Pt; 3] = g.points(kind);
        let what = format!("fragments {}", show_all(&p));
        (
            what,
            set_diff(&app_fragments(p, SCREEN), &ref_triangle(p, SCREEN)),
        )
    });
}

/// `depth_fragments` on `CASES` random triangles of `kind` with fractional depths in [0, 1),
/// as sets, no pixel twice.
fn depth_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let p: [Pt; 3] = g.points(kind);
        let z = [g.unit(), g.unit(), g.unit()];
        let what = format!("depth_fragments {} depths {z:?}", show_all(&p));
        (
            what,
            set_diff(&app_depth(p, z, SCREEN), &ref_triangle(p, SCREEN)),
        )
    });
}

/// `polygon_fill` on `CASES` random polygons of 3–6 vertices (self-crossing allowed) of
/// `kind`, as sets, no pixel twice.
fn polygon_random(name: &'static str, kind: Kind) {
    random_cases(name, |g| {
        let n = 3 + g.below(4) as usize;
        let den = g.den(kind);
        let p: Vec<Pt> = (0..n).map(|_| g.point(kind, den)).collect();
        let what = format!("polygon_fill {}", show_all(&p));
        (
            what,
            set_diff(&app_polygon(&p, SCREEN), &ref_polygon(&p, SCREEN)),
        )
    });
}

/// Twice the signed area of `o, a, b`: positive when they turn counter-clockwise.
fn orient(o: Pt, a: Pt, b: Pt) -> Rat {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// `CASES` pairs of random triangles of `kind` sharing an edge `a`–`b`, their third corners on
/// either side of it (each triangle's corners in a random order): every pixel of the union
/// is written by exactly one of the two, and the union is the reference's.
fn shared_random(name: &'static str, kind: Kind) {
    let mut g = Gen(seed(name));
    let mut t = Tally::new(name);
    while t.cases < CASES {
        let [a, b, c, d] = g.points(kind);
        let zero = Rat::int(0);
        let (sc, sd) = (orient(a, b, c), orient(a, b, d));
        if !((sc > zero && sd < zero) || (sc < zero && sd > zero)) {
            continue;
        }
        let r1 = g.below(3) as usize;
        let r2 = g.below(3) as usize;
        let mut t1 = [a, b, c];
        let mut t2 = [b, a, d];
        t1.rotate_left(r1);
        t2.rotate_left(r2);
        let (w1, w2) = (ref_triangle(t1, SCREEN), ref_triangle(t2, SCREEN));
        let both: Vec<Pixel> = w1.intersection(&w2).copied().collect();
        assert!(
            both.is_empty(),
            "the reference fills {} from both {} and {}",
            list(&both),
            show_all(&t1),
            show_all(&t2)
        );
        let want: BTreeSet<Pixel> = w1.union(&w2).copied().collect();
        let mut got = app_triangle(t1, 1, SCREEN);
        got.extend(app_triangle(t2, 2, SCREEN));
        t.check(
            || {
                format!(
                    "triangles {} and {} (shared edge {} – {})",
                    show_all(&t1),
                    show_all(&t2),
                    Show(a),
                    Show(b)
                )
            },
            set_diff(&got, &want),
        );
    }
    t.finish();
}

/// A test for each kind of input, named `<prefix>_whole`, `_half`, `_quarter`, `_clipped`,
/// each running `$run`.
macro_rules! per_kind {
    ($run:ident: $whole:ident, $half:ident, $quarter:ident, $clipped:ident) => {
        #[test]
        fn $whole() {
            $run(stringify!($whole), Kind::Whole);
        }
        #[test]
        fn $half() {
            $run(stringify!($half), Kind::Half);
        }
        #[test]
        fn $quarter() {
            $run(stringify!($quarter), Kind::Quarter);
        }
        #[test]
        fn $clipped() {
            $run(stringify!($clipped), Kind::Clipped);
        }
    };
}

per_kind!(dda_random: dda_whole, dda_half, dda_quarter, dda_clipped);
per_kind!(walk_random: walk_whole, walk_half, walk_quarter, walk_clipped);
per_kind!(triangle_random: triangle_whole, triangle_half, triangle_quarter, triangle_clipped);
per_kind!(fragments_random: fragments_whole, fragments_half, fragments_quarter, fragments_clipped);
per_kind!(depth_random: depth_whole, depth_half, depth_quarter, depth_clipped);
per_kind!(polygon_random: polygon_whole, polygon_half, polygon_quarter, polygon_clipped);
per_kind!(shared_random: shared_edge_whole, shared_edge_half, shared_edge_quarter, shared_edge_clipped);

// ---------------------------------------------------------------------------------------------
// The bug report's cases.

/// Both the traced triangle and its fragments give exactly `want`.
fn triangle_and_fragments_agree(p: [Pt; 3], want: &BTreeSet<Pixel>) {
    let case = show_all(&p);
    let traced = set_diff(&app_triangle(p, 1, SCREEN), want);
    assert_agrees("triangle", &case, traced);
    assert_agrees(
        "fragments",
        &case,
        set_diff(&app_fragments(p, SCREEN), want),
    );
}

/// Triangle (28, 8), (25, 29), (17, 9): rows 22 and 15 end exactly at x = 26 and x = 27 on its
/// right edge, so (26, 22) and (27, 15) are out.
#[test]
fn report_triangle_right_edge_centres_are_out() {
    let p = pts([[28, 8], [25, 29], [17, 9]]);
    let want = ref_triangle(p, SCREEN);
    for q in [(26, 22), (27, 15)] {
        assert!(!want.contains(&q), "the reference fills {q:?}");
    }
    assert!(want.contains(&(25, 22)) && want.contains(&(26, 15)));
    triangle_and_fragments_agree(p, &want);
}

/// Triangle (7, 9), (13, 0), (12, 4): rows 6 and 3 start exactly at x = 9 and x = 11 on its
/// left edges, so (9, 6) and (11, 3) are in.
#[test]
fn report_triangle_left_edge_centres_are_in() {
    let p = pts([[7, 9], [13, 0], [12, 4]]);
    let want = ref_triangle(p, SCREEN);
    for q in [(9, 6), (11, 3)] {
        assert!(want.contains(&q), "the reference leaves out {q:?}");
    }
    triangle_and_fragments_agree(p, &want);
}

/// Polygon (29, 9), (28, 8), (25, 29), (17, 9), (23, 3): on row 22 the span is [22.2, 26),
/// its right end exactly on pixel 26, which stays out.
#[test]
fn report_polygon_span_right_end_is_out() {
    let p = pts([[29, 9], [28, 8], [25, 29], [17, 9], [23, 3]]);
    let want = ref_polygon(&p, SCREEN);
    assert!(!want.contains(&(26, 22)), "the reference fills (26, 22)");
    assert!(want.contains(&(25, 22)));
    assert_agrees(
        "polygon_fill",
        &show_all(&p),
        set_diff(&app_polygon(&p, SCREEN), &want),
    );
}

/// Grid walk (2, 21) → (29, 30): slope ⅓ through the corners (3.5, 21.5), (6.5, 22.5)…, so it
/// never enters (4, 21), (7, 22), (10, 23), (13, 24).
#[test]
fn report_walk_through_pixel_corners() {
    let (a, b) = (pt(2, 21), pt(29, 30));
    let want = ref_walk(a, b, SCREEN);
    for q in [(4, 21), (7, 22), (10, 23), (13, 24)] {
        assert!(!want.contains(&q), "the reference enters {q:?}");
    }
    for q in [(3, 21), (4, 22), (6, 22), (7, 23)] {
        assert!(want.contains(&q), "the reference leaves out {q:?}");
    }
    assert_agrees(
        "grid_walk",
        &format!("{} → {}", Show(a), Show(b)),
        set_diff(&app_walk(a, b, SCREEN), &want),
    );
}

/// Grid walk (23, 3) → (37, 5): at x = 26.5 it is at y = 3.5 exactly, so it never enters
/// (27, 3).
#[test]
fn report_walk_through_a_pixel_corner() {
    let (a, b) = (pt(23, 3), pt(37, 5));
    let want = ref_walk(a, b, SCREEN);
    assert!(!want.contains(&(27, 3)), "the reference enters (27, 3)");
    assert!(want.contains(&(26, 3)) && want.contains(&(27, 4)));
    assert_agrees(
        "grid_walk",
        &format!("{} → {}", Show(a), Show(b)),
        set_diff(&app_walk(a, b, SCREEN), &want),
    );
}

/// DDA (11, 33) → (8, 19): at y = 26, q_x = 8 + 7·3/14 = 9.5 exactly, which rounds up: the
/// pixel is (10, 26), not (9, 26).
#[test]
fn report_dda_half_rounds_up() {
    let (a, b) = (pt(11, 33), pt(8, 19));
    let want = ref_dda(a, b, SCREEN);
    assert!(want.contains(&(10, 26)) && !want.contains(&(9, 26)));
    assert_agrees(
        "dda_line",
        &format!("{} → {}", Show(a), Show(b)),
        seq_diff(&app_dda(a, b, SCREEN), &want),
    );
}

/// Depth fragments of (3, 11), (24, 2), (14, 30): the centres (10, 8) and (17, 5) lie exactly
/// on its bottom edge, which is in.
#[test]
fn report_depth_bottom_edge_centres_are_in() {
    let p = pts([[3, 11], [24, 2], [14, 30]]);
    let want = ref_triangle(p, SCREEN);
    for q in [(10, 8), (17, 5)] {
        assert!(want.contains(&q), "the reference leaves out {q:?}");
    }
    for z in [[0.25, 0.5, 0.75], [0.9, 0.1, 0.3]] {
        assert_agrees(
            "depth_fragments",
            &format!("{} depths {z:?}", show_all(&p)),
            set_diff(&app_depth(p, z, SCREEN), &want),
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The reference against hand-worked cases, so that a mistake in it is not mistaken for the
// app's.

/// The reference's rules on small cases worked by hand.
#[test]
fn the_reference_by_hand() {
    let s = Screen::new(8, 8);
    // DDA: x steps 0..4 (4 = p2_x excluded), y = x/2 rounded half up.
    assert_eq!(
        ref_dda(pt(0, 0), pt(4, 2), s),
        [(0, 0), (1, 1), (2, 1), (3, 2)]
    );
    // A tie steps in y, and reversed ends give the same pixels.
    assert_eq!(ref_dda(pt(3, 3), pt(0, 0), s), [(0, 0), (1, 1), (2, 2)]);
    assert!(ref_dda(pt(2, 2), pt(2, 2), s).is_empty());
    // Grid walk: a horizontal segment on a row boundary is in the upper row, and the pixel
    // holding only p2 is out; (0, 1) → (3, 1) has points of pixel (3, 1) before p2.
    let h = Rat::HALF;
    let w: Vec<Pixel> = ref_walk([h, h], [Rat::int(2) + h, h], s)
        .into_iter()
        .collect();
    assert_eq!(w, [(1, 1), (2, 1)]);
    let w: Vec<Pixel> = ref_walk(pt(0, 1), pt(3, 1), s).into_iter().collect();
    assert_eq!(w, [(0, 1), (1, 1), (2, 1), (3, 1)]);
    // (0.5, 0.5) → (2.5, 2.5), a tie stepped in y: through the corner (1.5, 1.5), never in
    // (1, 2) or (2, 1); it ends (excluded) on the corner of pixel (3, 3).
    let two_h = Rat::int(2) + h;
    let w: Vec<Pixel> = ref_walk([h, h], [two_h, two_h], s).into_iter().collect();
    assert_eq!(w, [(1, 1), (2, 2)]);
    // Falling: (0, 2) → (4, 0) holds (1, 1.5) in (1, 2) and (3, 0.5) in (3, 1), and x in
    // [3.5, 4) in (4, 0) before p2.
    let w: Vec<Pixel> = ref_walk(pt(0, 2), pt(4, 0), s).into_iter().collect();
    assert_eq!(w, [(0, 2), (1, 1), (1, 2), (2, 1), (3, 0), (3, 1), (4, 0)]);
    // Triangle: the right triangle worked in tests/triangle.rs.
    let t: Vec<Pixel> = ref_triangle(pts([[0, 0], [4, 0], [0, 4]]), s)
        .into_iter()
        .collect();
    assert_eq!(
        t,
        [
            (0, 0),
            (0, 1),
            (0, 2),
            (0, 3),
            (1, 0),
            (1, 1),
            (1, 2),
            (2, 0),
            (2, 1),
            (3, 0)
        ]
    );
    assert!(ref_triangle(pts([[0, 2], [4, 2], [7, 2]]), s).is_empty());
    // Polygon: a square fills its half-open interior.
    let sq = ref_polygon(&pts([[0, 0], [4, 0], [4, 4], [0, 4]]), s);
    let want: BTreeSet<Pixel> = (0..4).flat_map(|x| (0..4).map(move |y| (x, y))).collect();
    assert_eq!(sq, want);
    // The same triangle as a polygon and as a triangle.
    let p = pts([[1, 0], [7, 3], [2, 7]]);
    assert_eq!(ref_polygon(&p, s), ref_triangle(p, s));
}
