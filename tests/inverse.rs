//! Inverse mapping (§2.4): barycentrics reconstruct the point and sum to one; longitude and
//! latitude give the point back.

use glam::DVec3;
use pixelstep::algo::inverse::{sphere_point, Barycentric};
use proptest::prelude::*;

fn v3() -> impl Strategy<Value = DVec3> {
    [-10.0..10.0_f64, -10.0..10.0_f64, -10.0..10.0_f64].prop_map(DVec3::from_array)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn barycentrics_rebuild_the_point(p0 in v3(), p1 in v3(), p2 in v3(), s in 0.0..1.0_f64, t in 0.0..1.0_f64) {
        let Some(b) = Barycentric::new(p0, p1, p2) else { return Ok(()) };
        prop_assume!(b.n.length() > 1e-3);
        // A point of the plane: p0 + s(p1 − p0) + t(p2 − p0).
        let p = p0 + s * (p1 - p0) + t * (p2 - p0);
        let [b0, b1, b2] = b.of(p);
        prop_assert!((b0 + b1 + b2 - 1.0).abs() < 1e-12);
        prop_assert!((b1 - s).abs() < 1e-6 && (b2 - t).abs() < 1e-6, "({}, {}) vs ({}, {})", b1, b2, s, t);
        let back = b0 * p0 + b1 * p1 + b2 * p2;
        prop_assert!((back - p).length() < 1e-6 * (1.0 + p.length()));
        // All positive exactly when inside: s, t > 0 and s + t < 1.
        let inside = b0 > 0.0 && b1 > 0.0 && b2 > 0.0;
        if s > 1e-6 && t > 1e-6 && s + t < 1.0 - 1e-6 {
            prop_assert!(inside);
        }
        if s + t > 1.0 + 1e-6 {
            prop_assert!(!inside);
        }
    }

    #[test]
    fn longitude_and_latitude_give_the_point_back(c in v3(), r in 0.1..5.0_f64, lon in -3.1..3.1_f64, lat in -1.5..1.5_f64) {
        let n = DVec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos());
        let s = sphere_point(c + r * n, c, r);
        prop_assert!((s.lon - lon).abs() < 1e-9 && (s.lat - lat).abs() < 1e-9);
        prop_assert!((0.0..=1.0).contains(&s.u) && (0.0..=1.0).contains(&s.v));
    }
}

// ---- Which pixels the triangle covers: the half-open rule, decided exactly (line 5). ----

use pixelstep::algo::inverse::{orient2d, PlaneTriangle};
use pixelstep::lessons::inverse_mapping::InverseMapping;
use pixelstep::lessons::Lesson;
use pixelstep::trace::Value;

/// A small deterministic generator (64-bit LCG), so that the cases are the same every run.
struct Lcg(u64);
impl Lcg {
    fn below(&mut self, n: i64) -> i64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 33) % n as u64) as i64
    }
}

/// The lesson with integer corners `c`, the point p at `p`.
fn lesson_with(c: [[i64; 2]; 3], p: [f64; 2]) -> InverseMapping {
    let mut l = InverseMapping::default();
    for (k, names) in [["x0", "y0"], ["x1", "y1"], ["x2", "y2"]]
        .iter()
        .enumerate()
    {
        l.set_param(names[0], &c[k][0].to_string()).expect("x");
        l.set_param(names[1], &c[k][1].to_string()).expect("y");
    }
    l.set_param("px", &p[0].to_string()).expect("px");
    l.set_param("py", &p[1].to_string()).expect("py");
    l
}

/// The oracle, independent of the code under test: the half-open rule says a centre P is
/// covered when the point just right of it, and a hair above that, P + (1/K, 1/K²), is strictly
/// inside. With integer corners and K = 2¹⁶, that point is exact in i128 after scaling by K².
fn oracle_covers(c: [[i64; 2]; 3], p: [i64; 2]) -> bool {
    const K: i128 = 1 << 16;
    let s = |v: i64| i128::from(v) * K * K;
    let q = [s(p[0]) + K, s(p[1]) + 1];
    let c: Vec<[i128; 2]> = c.iter().map(|v| [s(v[0]), s(v[1])]).collect();
    let orient = |a: [i128; 2], b: [i128; 2], p: [i128; 2]| {
        // Each factor < 2⁴⁰, each product < 2⁸⁰: no overflow.
        (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    };
    let area = orient(c[0], c[1], c[2]);
    let d = [
        orient(c[1], c[2], q),
        orient(c[2], c[0], q),
        orient(c[0], c[1], q),
    ];
    area != 0 && d.iter().all(|&x| x.signum() == area.signum())
}

/// The exact position of centre `p`: on an edge's line (some b = 0) or not.
fn on_an_edge(c: [[i64; 2]; 3], p: [i64; 2]) -> bool {
    let e = |a: [i64; 2], b: [i64; 2]| {
        (i128::from(b[0] - a[0]) * i128::from(p[1] - a[1]))
            - (i128::from(b[1] - a[1]) * i128::from(p[0] - a[0]))
    };
    e(c[0], c[1]) == 0 || e(c[1], c[2]) == 0 || e(c[2], c[0]) == 0
}

fn filled(l: &InverseMapping) -> std::collections::BTreeSet<(i64, i64)> {
    l.trace().pixels.iter().map(|f| (f.x, f.y)).collect()
}

#[test]
fn integer_triangles_cover_every_centre_by_the_half_open_rule() {
    let mut rng = Lcg(0x1badb002);
    let (w, h) = (24, 16);
    let (mut on_edges, mut on_edges_filled, mut cases) = (0, 0, 0);
    while cases < 400 {
        // Corners on whole numbers, some off the screen, many with shared x or y (flat edges).
        let mut c = [[0; 2]; 3];
        for v in &mut c {
            *v = [rng.below(w + 6) - 3, rng.below(h + 6) - 3];
        }
        if rng.below(3) == 0 {
            c[1][1] = c[0][1];
        }
        let area =
            (c[1][0] - c[0][0]) * (c[2][1] - c[0][1]) - (c[1][1] - c[0][1]) * (c[2][0] - c[0][0]);
        if area == 0 {
            continue;
        }
        cases += 1;
        let l = lesson_with(c, [0.0, 0.0]);
        let got = filled(&l);
        for y in 0..h {
            for x in 0..w {
                let want = oracle_covers(c, [x, y]);
                assert_eq!(
                    got.contains(&(x, y)),
                    want,
                    "corners {c:?}, pixel ({x}, {y}): on an edge {}",
                    on_an_edge(c, [x, y])
                );
                if on_an_edge(c, [x, y]) && (oracle_covers(c, [x, y]) || got.contains(&(x, y))) {
                    on_edges_filled += 1;
                }
                on_edges += usize::from(on_an_edge(c, [x, y]));
            }
        }
        // Line 5 for p on a corner: the same rule, the same answer.
        for (k, corner) in c.iter().enumerate() {
            if corner[0] < 0 || corner[1] < 0 {
                continue;
            }
            let l = lesson_with(c, [corner[0] as f64, corner[1] as f64]);
            let t = l.trace();
            let step = t.steps.iter().find(|s| s.line == 5).expect("line 5");
            assert_eq!(
                step.var("inside"),
                Some(&Value::Bool(oracle_covers(c, *corner))),
                "corners {c:?}, p on corner {k}"
            );
        }
    }
    // The cases did put centres on edges, and some of those in the picture.
    assert!(
        on_edges > 1000 && on_edges_filled > 100,
        "{on_edges} {on_edges_filled}"
    );
}

#[test]
fn two_triangles_sharing_an_edge_fill_each_centre_once() {
    let mut rng = Lcg(7);
    for _ in 0..300 {
        // A quadrilateral a, b, c, d split along a–c: the two halves share the edge a–c.
        let mut v = [[0; 2]; 4];
        for p in &mut v {
            *p = [rng.below(24), rng.below(16)];
        }
        let [a, b, c, d] = v;
        let cross = |p: [i64; 2], q: [i64; 2], r: [i64; 2]| {
            (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
        };
        // b and d strictly on opposite sides of a–c: the halves meet only along a–c.
        if cross(a, c, b).signum() * cross(a, c, d).signum() != -1 {
            continue;
        }
        let one = filled(&lesson_with([a, b, c], [0.0, 0.0]));
        let two = filled(&lesson_with([a, c, d], [0.0, 0.0]));
        assert!(
            one.is_disjoint(&two),
            "{v:?}: {:?}",
            one.intersection(&two).collect::<Vec<_>>()
        );
        // Every centre strictly inside the union, or on a–c between a and c, is filled once.
        for y in 0..16 {
            for x in 0..24 {
                let on_ac = cross(a, c, [x, y]) == 0
                    && (x - a[0]) * (x - c[0]) + (y - a[1]) * (y - c[1]) < 0;
                if on_ac {
                    assert!(
                        one.contains(&(x, y)) || two.contains(&(x, y)),
                        "{v:?}: ({x}, {y})"
                    );
                }
            }
        }
    }
}

#[test]
fn the_reviews_vertex_p2_is_not_filled_and_its_b_are_exactly_zero() {
    // The review's case: p2 = (8, 14) as by default, p0 dragged from (2, 2) to (2.5, 1) (or
    // onto whole numbers, (12, 0)). p is put on p2 too. Exactly, b0 = b1 = 0 there; rounded,
    // the booklet's e1·(p2 − p0) and 1 − b1 − b2 both come out a little above 0, so the
    // strict test b > 0 used to fill pixel (8, 14).
    for to in [[2.5, 1.0], [12.0, 0.0]] {
        let mut l = InverseMapping::default();
        l.drag(0, to);
        l.drag(3, [8.0, 14.0]);
        let [p0, p1, p2] = l.corners;
        assert_eq!(p2, DVec3::new(8.0, 14.0, 0.0));
        let booklet = Barycentric::new(p0, p1, p2).expect("a triangle").of(p2);
        assert!(
            booklet.iter().all(|&b| b > 0.0),
            "p0 at {to:?}: the booklet's rounded b at p2 were all positive: {booklet:?}"
        );
        let t = l.trace();
        assert!(
            !t.pixels.iter().any(|f| (f.x, f.y) == (8, 14)),
            "p0 at {to:?}: pixel (8, 14), on the top corner p2, is filled"
        );
        let step = t.steps.iter().find(|s| s.line == 5).expect("line 5");
        assert_eq!(step.var("b0"), Some(&Value::Num(0.0)));
        assert_eq!(step.var("b1"), Some(&Value::Num(0.0)));
        assert_eq!(step.var("inside"), Some(&Value::Bool(false)));
    }
    // By hand, the defaults (counter-clockwise): every corner is out. p0 = (2, 2) is the
    // lowest, where both edges rise from it (an empty span); p1 = (21, 4) the rightmost;
    // p2 = (8, 14) the top.
    let got = filled(&InverseMapping::default());
    assert!(!got.contains(&(2, 2)) && !got.contains(&(21, 4)) && !got.contains(&(8, 14)));
    // A flat bottom, (1, 1), (5, 1), (1, 5): the lower-left corner is on the bottom edge and
    // on the left edge, so it is in; (5, 1) ends the bottom edge on the right, (1, 5) tops the
    // left edge: both out. The centres (2, 1)…(4, 1) on the bottom edge are in, (1, 2)…(1, 4)
    // on the left edge in, and (2, 4), (3, 3), (4, 2) on the right-hand edge x + y = 6 out.
    let got = filled(&lesson_with([[1, 1], [5, 1], [1, 5]], [0.0, 0.0]));
    let want: std::collections::BTreeSet<(i64, i64)> = [
        (1, 1),
        (2, 1),
        (3, 1),
        (4, 1),
        (1, 2),
        (2, 2),
        (3, 2),
        (1, 3),
        (2, 3),
        (1, 4),
    ]
    .into_iter()
    .collect();
    assert_eq!(got, want);
}

#[test]
fn orient2d_is_exact_near_the_line() {
    // Points on the line through a and b, a = (0.1, 0.1) and b = (0.3, 0.7) as f64 values, are
    // not representable; the sign must agree with exact arithmetic on the f64 values
    // themselves. Dyadic coordinates m/2²⁰ (|m| < 2⁴⁰) are exact in i128 after scaling.
    let mut rng = Lcg(99);
    let scale = (1u64 << 20) as f64;
    for _ in 0..20_000 {
        let m = |rng: &mut Lcg| rng.below(1 << 30) - (1 << 29);
        let a = [m(&mut rng), m(&mut rng)];
        let b = [m(&mut rng), m(&mut rng)];
        // c on the line a–b, or one unit of 2⁻²⁰ off it.
        let t = rng.below(9) - 4;
        let c = [
            a[0] + t * (b[0] - a[0]) + rng.below(3) - 1,
            a[1] + t * (b[1] - a[1]) + rng.below(3) - 1,
        ];
        let exact = {
            let d = |p: [i64; 2], q: [i64; 2]| [i128::from(p[0] - q[0]), i128::from(p[1] - q[1])];
            let (ac, bc) = (d(a, c), d(b, c));
            (ac[0] * bc[1] - ac[1] * bc[0]).signum()
        };
        let f = |p: [i64; 2]| [p[0] as f64 / scale, p[1] as f64 / scale];
        let got = orient2d(f(a), f(b), f(c));
        let got = if got > 0.0 {
            1
        } else if got < 0.0 {
            -1
        } else {
            0
        };
        assert_eq!(got, exact as i32, "{a:?} {b:?} {c:?}");
    }
    // By hand: c is one unit in the last place (δ = 2⁻⁴⁸) above the line y = x through a and
    // b: (a − c) × (b − c) = (−23.5)(−12 − δ) − (−23.5 − δ)(−12) = 11.5 δ > 0.
    let (a, b, c) = ([0.5, 0.5], [12.0, 12.0], [24.0, 24.000000000000004]);
    assert!(orient2d(a, b, c) > 0.0);
    assert!(PlaneTriangle::new([[0.0, 0.0], [1.0, 1.0], [3.0, 3.0]]).is_none());
}
