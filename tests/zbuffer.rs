//! Depth buffering (§1.7): the picture is the nearest triangle at each pixel centre, whatever
//! the draw order.

use std::collections::BTreeMap;

use pixelstep::algo::zbuffer::{zbuffer, DepthTriangle, Show};
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;

const SCREEN: Screen = Screen {
    width: 32,
    height: 32,
};
const NAMES: [&str; 3] = ["A", "B", "C"];

fn scene(c: [[[f64; 3]; 3]; 3]) -> Vec<DepthTriangle> {
    (0..3)
        .map(|k| DepthTriangle {
            name: NAMES[k],
            corners: c[k],
            rgb: [k as f64 / 2.0, 0.5, 1.0 - k as f64 / 2.0],
        })
        .collect()
}

/// The last colour written at each pixel: what the colour buffer holds at the end.
fn picture(tris: &[DepthTriangle], show: Show) -> BTreeMap<(i64, i64), [f64; 4]> {
    let mut out: Vec<Fragment> = Vec::new();
    zbuffer(tris, "ABC", show, SCREEN, &mut out);
    out.into_iter().map(|f| ((f.x, f.y), f.rgba)).collect()
}

/// Depth of triangle `t` at `(x, y)` from its plane (barycentric), if the point is strictly
/// inside it and not within `margin` of an edge; `None` otherwise.
fn plane_depth(t: &DepthTriangle, x: f64, y: f64, margin: f64) -> Option<f64> {
    let [a, b, c] = t.corners;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if area.abs() < 1e-9 {
        return None;
    }
    let w =
        |p: [f64; 3], q: [f64; 3]| ((q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])) / area;
    let (l0, l1, l2) = (w(b, c), w(c, a), w(a, b));
    let edge = |p: [f64; 3], q: [f64; 3], l: f64| l * area.abs() / (q[0] - p[0]).hypot(q[1] - p[1]);
    let d = [edge(b, c, l0), edge(c, a, l1), edge(a, b, l2)];
    if d.iter().all(|&d| d > margin) {
        Some(l0 * a[2] + l1 * b[2] + l2 * c[2])
    } else if d.iter().any(|&d| d < -margin) {
        Some(f64::INFINITY) // clearly outside
    } else {
        None // too near an edge to call
    }
}

fn corner() -> impl Strategy<Value = [f64; 3]> {
    [0.0..32.0_f64, 0.0..32.0_f64, 0.0..1.0_f64]
}

fn triangles() -> impl Strategy<Value = [[[f64; 3]; 3]; 3]> {
    prop::array::uniform3(prop::array::uniform3(corner()))
}

#[test]
fn a_fragment_behind_is_discarded_by_hand() {
    // Two squares' worth of overlap: B (z 0.2) in front of A (z 0.8) everywhere they meet.
    let a = DepthTriangle {
        name: "A",
        corners: [[0.0, 0.0, 0.8], [8.0, 0.0, 0.8], [0.0, 8.0, 0.8]],
        rgb: [1.0, 0.0, 0.0],
    };
    let b = DepthTriangle {
        name: "B",
        corners: [[0.0, 0.0, 0.2], [4.0, 0.0, 0.2], [0.0, 4.0, 0.2]],
        rgb: [0.0, 0.0, 1.0],
    };
    for order in [[a, b], [b, a]] {
        let p = picture(&order, Show::Colour);
        assert_eq!(p[&(1, 1)], [0.0, 0.0, 1.0, 1.0], "B is nearer at (1, 1)");
        assert_eq!(p[&(5, 1)], [1.0, 0.0, 0.0, 1.0], "only A covers (5, 1)");
        assert!(!p.contains_key(&(7, 7)));
    }
    let mut t = Trace::default();
    zbuffer(&[b, a], "BA", Show::Colour, SCREEN, &mut t);
    let last = t.steps.last().expect("steps");
    // B's 10 fragments (rows 0..3 of the half-open fill) are all written; of A's 36, the 10
    // under B are discarded.
    assert_eq!(
        last.var("written"),
        Some(&pixelstep::trace::Value::Int(10 + 26))
    );
    assert_eq!(
        last.var("discarded"),
        Some(&pixelstep::trace::Value::Int(10))
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn the_picture_does_not_depend_on_the_draw_order(c in triangles()) {
        let tris = scene(c);
        let reference = picture(&tris, Show::Colour);
        for order in [[0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
            let reordered: Vec<_> = order.iter().map(|&k| tris[k]).collect();
            let p = picture(&reordered, Show::Colour);
            // Pixels where two triangles are within round-off of each other may differ.
            for (px, rgba) in &reference {
                let depths: Vec<f64> = tris
                    .iter()
                    .filter_map(|t| plane_depth(t, px.0 as f64, px.1 as f64, -1.0))
                    .filter(|d| d.is_finite())
                    .collect();
                let mut sorted = depths.clone();
                sorted.sort_by(f64::total_cmp);
                let tie = sorted.windows(2).next().is_some_and(|w| w[1] - w[0] < 1e-9);
                if !tie {
                    prop_assert_eq!(p.get(px), Some(rgba), "pixel {:?}", px);
                }
            }
            prop_assert_eq!(p.len(), reference.len());
        }
    }

    #[test]
    fn each_pixel_shows_the_nearest_triangle(c in triangles()) {
        let tris = scene(c);
        let p = picture(&tris, Show::Colour);
        let d = picture(&tris, Show::Depth);
        for y in 0..SCREEN.height {
            for x in 0..SCREEN.width {
                let hits: Vec<Option<f64>> = tris
                    .iter()
                    .map(|t| plane_depth(t, x as f64, y as f64, 1e-6))
                    .collect();
                if hits.iter().any(Option::is_none) {
                    continue; // a centre on (or within 1e-6 of) an edge: the fill's tie rule
                }
                let best = hits
                    .iter()
                    .enumerate()
                    .filter_map(|(k, z)| z.filter(|z| z.is_finite()).map(|z| (k, z)))
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                match best {
                    None => prop_assert!(!p.contains_key(&(x, y))),
                    Some((k, z)) => {
                        let got = p.get(&(x, y)).copied();
                        prop_assert_eq!(got.map(|c| [c[0], c[1], c[2]]), Some(tris[k].rgb));
                        let grey = d.get(&(x, y)).map(|c| c[0]).unwrap_or(f64::NAN);
                        prop_assert!((grey - z).abs() < 1e-9, "depth {} vs {}", grey, z);
                    }
                }
            }
        }
    }
}

#[test]
fn degenerate_and_huge_triangles_never_panic() {
    let bad = [
        [[0.0, 0.0, 0.5], [0.0, 0.0, 0.5], [0.0, 0.0, 0.5]],
        [[0.0, 0.0, 0.5], [10.0, 10.0, 0.5], [20.0, 20.0, 0.5]],
        [[-1e6, -1e6, 0.0], [1e6, -1e6, 1.0], [0.0, 1e6, 0.5]],
        [[f64::NAN, 0.0, 0.5], [3.0, 1.0, 0.5], [0.0, 3.0, 0.5]],
    ];
    for c in bad {
        let t = DepthTriangle {
            name: "A",
            corners: c,
            rgb: [0.5; 3],
        };
        let mut trace = Trace::default();
        zbuffer(&[t], "A", Show::Depth, SCREEN, &mut trace);
        assert!(trace.pixels.len() <= (SCREEN.width * SCREEN.height) as usize);
    }
}
