//! The step says so exactly where floating point would have decided otherwise.
//!
//! The rasterizers decide every rounding and span end exactly and show the listing's floats
//! (DESIGN: exact decisions, shown floats). Here, on random whole-, half- and quarter-pixel
//! inputs, each step's decision is worked out twice from what the step shows: with the float
//! the listing computed (in the variables), and exactly, in whole numbers (every input times 4
//! is an integer). The sentence under the canvas must carry the floating-point remark at exactly
//! the steps where the two differ, and nowhere else; and there must be such steps.

mod common;

use common::Gen;
use pixelstep::lessons::{self, describe};
use pixelstep::trace::{Step, Trace, Value};

/// The words the sentence uses for a decision floating point would have made otherwise.
const SAID: &str = "the listing's floating-point arithmetic makes it";

/// The screen every case runs on.
const SIDE: i128 = 64;

/// A quarter-pixel value times 4, as a whole number.
fn q4(v: f64) -> i128 {
    let s = v * 4.0;
    assert_eq!(s.fract(), 0.0, "{v} is not a multiple of ¼");
    s as i128
}

/// ⌊n / d⌋ for d > 0.
fn floor_div(n: i128, d: i128) -> i128 {
    n.div_euclid(d)
}

/// ⌈n / d⌉ for d > 0.
fn ceil_div(n: i128, d: i128) -> i128 {
    -(-n).div_euclid(d)
}

/// A step's vector variable's components.
fn vector(s: &Step, name: &str) -> Vec<f64> {
    match s.var(name) {
        Some(Value::Vector { values, .. }) => values.to_vec(),
        other => panic!("{name} is not a vector: {other:?}"),
    }
}

fn num(s: &Step, name: &str) -> f64 {
    match s.var(name) {
        Some(Value::Num(v)) => *v,
        other => panic!("{name} is not a number: {other:?}"),
    }
}

/// A random value in 2…40, whole, half or quarter as `kind` (1, 2 or 4) says.
fn coordinate(g: &mut Gen, kind: u64) -> f64 {
    (g.below(38 * kind) + 2 * kind) as f64 / kind as f64
}

/// Runs `id` on `sets` (plus the 64 × 64 screen) and checks each step: the remark is in its
/// sentence exactly when `differs(k, step)` says. Returns how many steps differed.
fn check(
    id: &str,
    sets: &[(&str, String)],
    mut differs: impl FnMut(&Trace, usize) -> bool,
) -> usize {
    let mut lesson = lessons::by_id(id).expect("registered");
    for (name, v) in sets
        .iter()
        .chain(&[("width", SIDE.to_string()), ("height", SIDE.to_string())])
    {
        lesson.set_param(name, v).expect("accepted");
    }
    let trace = lesson.trace();
    let mut count = 0;
    for k in 0..trace.len() {
        let expected = differs(&trace, k);
        let sentence = describe(lesson.as_ref(), &trace, k);
        assert_eq!(
            sentence.contains(SAID),
            expected,
            "{id} {sets:?}, step {k}: {sentence}"
        );
        count += usize::from(expected);
    }
    count
}

/// The exact line `j` at `i = c` (all ×4) for the segment p1 → p2 given as (i, j) ×4, as the
/// fraction `n / d` of pixels, `d > 0`.
fn line_at(p1: (i128, i128), p2: (i128, i128), c: i128) -> (i128, i128) {
    let (di, dj) = (p2.0 - p1.0, p2.1 - p1.1);
    let (di, dj) = if di < 0 { (-di, -dj) } else { (di, dj) };
    let a = if p2.0 < p1.0 { p2 } else { p1 };
    (a.1 * di + (c - a.0) * dj, 4 * di)
}

/// The axes a line step shows: (i, j) as indices into (x, y).
fn axes(s: &Step) -> (usize, usize) {
    match s.var("j") {
        Some(Value::Text("x")) => (1, 0),
        _ => (0, 1),
    }
}

fn dda_differs(trace: &Trace, k: usize) -> bool {
    let s = &trace.steps[k];
    if s.line != 16 {
        return false;
    }
    let (i, j) = axes(s);
    let (p1, p2, q) = (vector(s, "p1"), vector(s, "p2"), vector(s, "q"));
    let (n, d) = line_at((q4(p1[i]), q4(p1[j])), (q4(p2[i]), q4(p2[j])), q4(q[i]));
    let exact = floor_div(2 * n + d, 2 * d);
    let float = (q[j] + 0.5).floor() as i128;
    exact != float
}

/// Line lesson `id` on 300 random lines (whole, half and quarter in turn): how many steps
/// differed.
fn random_lines(id: &str, seed: u64, differs: fn(&Trace, usize) -> bool) -> usize {
    let mut g = Gen(seed);
    let mut said = 0;
    for case in 0..300 {
        let kind = [1, 2, 4][case % 3];
        let c: Vec<String> = (0..4)
            .map(|_| coordinate(&mut g, kind).to_string())
            .collect();
        let sets = [("x0", 0), ("y0", 1), ("x1", 2), ("y1", 3)].map(|(n, k)| (n, c[k].clone()));
        said += check(id, &sets, differs);
    }
    said
}

#[test]
fn the_dda_says_where_the_accumulated_q_j_rounds_the_other_way() {
    let said = random_lines("dda-line", 31, dda_differs);
    // The bug report's line: at y = 26, q_x is exactly 9.5.
    let sets =
        [("x0", "11"), ("y0", "33"), ("x1", "8"), ("y1", "19")].map(|(n, v)| (n, v.to_string()));
    assert_eq!(check("dda-line", &sets, dda_differs), 1);
    assert!(
        said > 10,
        "only {said} steps where floats would differ: the test tests little"
    );
}

fn walk_differs(trace: &Trace, k: usize) -> bool {
    let s = &trace.steps[k];
    if s.line != 17 {
        return false;
    }
    let (i, j) = axes(s);
    let (p1, p2, q, dp) = (
        vector(s, "p1"),
        vector(s, "p2"),
        vector(s, "q"),
        vector(s, "dp"),
    );
    let (lo, hi) = (num(s, "lo"), num(s, "hi"));
    // The floats, as the listing computes them.
    let dq = dp[j];
    let (j_lo, j_hi) = (q[j] + (lo - q[i]) * dq, q[j] + (hi - q[i]) * dq);
    let float = if dq >= 0.0 {
        let first = (j_lo + 0.5).floor();
        (first, ((j_hi + 0.5).ceil() - 1.0).max(first))
    } else {
        ((j_hi + 0.5).floor(), (j_lo + 0.5).floor())
    };
    let float = (float.0 as i128, float.1 as i128);
    // Exactly.
    let ends = ((q4(p1[i]), q4(p1[j])), (q4(p2[i]), q4(p2[j])));
    let (nl, d) = line_at(ends.0, ends.1, q4(lo));
    let (nh, _) = line_at(ends.0, ends.1, q4(hi));
    let round = |n: i128| floor_div(2 * n + d, 2 * d);
    let exact = if dq >= 0.0 {
        let first = round(nl);
        (first, (ceil_div(2 * nh + d, 2 * d) - 1).max(first))
    } else {
        (round(nh), round(nl))
    };
    exact != float
}

#[test]
fn the_grid_walk_says_where_the_float_rows_differ_from_the_segments() {
    let said = random_lines("grid-walk", 32, walk_differs);
    assert!(said > 10, "only {said} steps where floats would differ");
}

/// ⌈x⌉ of the edge a → b at row `y` (all ×4; a_y ≠ b_y), in pixels.
fn edge_ceil(a: (i128, i128), b: (i128, i128), y: i128) -> i128 {
    let (a, b) = if b.1 < a.1 { (b, a) } else { (a, b) };
    let (n, d) = (a.0 * (b.1 - a.1) + (y - a.1) * (b.0 - a.0), 4 * (b.1 - a.1));
    ceil_div(n, d)
}

/// Where a span starts and ends, exactly and as the floats say, both clipped to the screen.
struct Ends {
    exact: (i128, i128),
    float: (i128, i128),
}

/// Checks the triangle fill's steps: line 12 says a start the floats would put elsewhere, and
/// line 14 an end, at the column where the two loop tests differ.
fn triangle_checker() -> impl FnMut(&Trace, usize) -> bool {
    let mut upper = false;
    let mut ends: Option<Ends> = None;
    move |trace, k| {
        let s = &trace.steps[k];
        match s.line {
            5 => upper = false,
            9 => upper = true,
            _ => {}
        }
        let clip = |v: i128| v.clamp(0, SIDE);
        if s.line == 12 {
            let v = |n: &str| {
                let p = vector(s, n);
                (q4(p[0]), q4(p[1]))
            };
            let (pb, pm, pt) = (v("pb"), v("pm"), v("pt"));
            let (l, r) = (vector(s, "span l"), vector(s, "span r"));
            let y = q4(l[1]);
            let first = if upper { (pm, pt) } else { (pb, pm) };
            let (c1, c2) = (edge_ceil(first.0, first.1, y), edge_ceil(pb, pt, y));
            let e = Ends {
                exact: (clip(c1.min(c2)), clip(c1.max(c2))),
                float: (clip(l[0].ceil() as i128), clip(r[0].ceil() as i128)),
            };
            let differs = e.exact.0 != e.float.0;
            ends = Some(e);
            return differs;
        }
        if s.line == 14 {
            if let (Some(e), Some(Value::Vector { values, .. })) = (&ends, s.var("q")) {
                let x = values[0] as i128;
                return e.exact.1 != e.float.1 && x == e.exact.1.min(e.float.1);
            }
        }
        if matches!(s.line, 11 | 6 | 10) {
            ends = None;
        }
        false
    }
}

#[test]
fn the_triangle_fill_says_where_the_float_span_ends_differ_from_the_edges() {
    let mut g = Gen(33);
    let mut said = 0;
    for case in 0..300 {
        let kind = [1, 2, 4][case % 3];
        let c: Vec<String> = (0..6)
            .map(|_| coordinate(&mut g, kind).to_string())
            .collect();
        let names = ["x0", "y0", "x1", "y1", "x2", "y2"];
        let mut sets: Vec<(&str, String)> =
            names.iter().zip(&c).map(|(n, v)| (*n, v.clone())).collect();
        sets.push(("second", "off".to_owned()));
        said += check("triangle-fill", &sets, triangle_checker());
    }
    assert!(said > 10, "only {said} steps where floats would differ");
}

/// Checks the polygon fill's line-7 steps: the span the floats give against the exact
/// crossings of the row, paired in order.
fn polygon_checker(points: Vec<(i128, i128)>) -> impl FnMut(&Trace, usize) -> bool {
    let mut pairs: Vec<(i128, i128)> = Vec::new();
    let mut next = 0;
    move |trace, k| {
        let s = &trace.steps[k];
        if s.line == 6 {
            let Some(Value::Int(y)) = s.var("Y") else {
                panic!("line 6 shows Y");
            };
            let y4 = 4 * i128::from(*y);
            // Every edge active on the row, its crossing as n / d (d > 0), sorted exactly.
            let mut xs: Vec<(i128, i128)> = Vec::new();
            for (a, b) in points.iter().zip(points.iter().cycle().skip(1)) {
                let (lo, hi) = if a.1 < b.1 { (a, b) } else { (b, a) };
                if lo.1 == hi.1 || !(lo.1 <= y4 && y4 < hi.1) {
                    continue;
                }
                xs.push((
                    lo.0 * (hi.1 - lo.1) + (y4 - lo.1) * (hi.0 - lo.0),
                    4 * (hi.1 - lo.1),
                ));
            }
            xs.sort_by(|a, b| (a.0 * b.1).cmp(&(b.0 * a.1)));
            pairs = xs
                .chunks_exact(2)
                .map(|p| (ceil_div(p[0].0, p[0].1), ceil_div(p[1].0, p[1].1)))
                .collect();
            next = 0;
        }
        if s.line != 7 {
            return false;
        }
        let Some(Value::Numbers(span)) = s.var("span [xa, xb)") else {
            panic!("line 7 shows the span");
        };
        let clip = |v: i128| v.clamp(0, SIDE);
        let (a, b) = pairs[next];
        next += 1;
        clip(a) != clip(span[0].ceil() as i128) || clip(b) != clip(span[1].ceil() as i128)
    }
}

#[test]
fn the_polygon_fill_says_where_the_float_crossings_end_a_span_elsewhere() {
    let mut g = Gen(34);
    let mut said = 0;
    for case in 0..300 {
        let kind = [1, 2, 4][case % 3];
        let n = 3 + g.below(4) as usize;
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|_| (coordinate(&mut g, kind), coordinate(&mut g, kind)))
            .collect();
        let text = pts
            .iter()
            .map(|(x, y)| format!("{x},{y}"))
            .collect::<Vec<_>>()
            .join(";");
        let exact = pts.iter().map(|&(x, y)| (q4(x), q4(y))).collect();
        said += check("polygon-fill", &[("points", text)], polygon_checker(exact));
    }
    assert!(said > 10, "only {said} steps where floats would differ");
}
