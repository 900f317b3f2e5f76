//! Transparency (§1.7): sorted whole triangles against per-pixel lists and a brute-force
//! per-pixel reference.

use std::collections::BTreeMap;

use pixelstep::algo::transparency::{over, transparency, Method, Surface, BACKGROUND};
use pixelstep::algo::Screen;
use pixelstep::trace::Fragment;
use proptest::prelude::*;

const SCREEN: Screen = Screen {
    width: 24,
    height: 24,
};

fn picture(s: &[Surface], m: Method) -> BTreeMap<(i64, i64), [f64; 3]> {
    let mut out: Vec<Fragment> = Vec::new();
    transparency(s, m, SCREEN, &mut out);
    out.into_iter()
        .map(|f| ((f.x, f.y), [f.rgba[0], f.rgba[1], f.rgba[2]]))
        .collect()
}

fn flat(name: &'static str, c: [[f64; 2]; 3], z: f64, rgb: [f64; 3], alpha: f64) -> Surface {
    Surface {
        name,
        corners: c.map(|[x, y]| [x, y, z]),
        rgb,
        alpha,
    }
}

/// The right triangle with its right angle at the origin and both legs `leg` long.
fn at_origin(leg: f64) -> [[f64; 2]; 3] {
    [[0.0, 0.0], [leg, 0.0], [0.0, leg]]
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() < 1e-12)
}

#[test]
fn two_layers_by_hand() {
    let red = flat("R", at_origin(12.0), 0.2, [1.0, 0.0, 0.0], 0.5);
    let green = flat("G", at_origin(12.0), 0.6, [0.0, 1.0, 0.0], 0.5);
    // Right: green over white first, then red over that.
    let right = over([1.0, 0.0, 0.0], 0.5, over([0.0, 1.0, 0.0], 0.5, BACKGROUND));
    assert!(close(right, [0.75, 0.5, 0.25]));
    let wrong = over([0.0, 1.0, 0.0], 0.5, over([1.0, 0.0, 0.0], 0.5, BACKGROUND));
    assert!(close(wrong, [0.5, 0.75, 0.25]));
    for (given, m, want) in [
        ([red, green], Method::Sorted, right),
        ([red, green], Method::PerPixel, right),
        ([red, green], Method::Unsorted, wrong),
        // Given far to near already, unsorted is right too.
        ([green, red], Method::Unsorted, right),
    ] {
        let first = given[0].name;
        assert!(
            close(picture(&given, m)[&(2, 2)], want),
            "{m:?}, {first} given first"
        );
    }
}

#[test]
fn an_opaque_triangle_in_front_hides_transparent_ones_behind_it() {
    let wall = flat("O", at_origin(20.0), 0.3, [0.2, 0.2, 0.2], 1.0);
    let behind = flat("G", at_origin(8.0), 0.6, [0.0, 1.0, 0.0], 0.5);
    let front = flat("R", at_origin(8.0), 0.1, [1.0, 0.0, 0.0], 0.5);
    for m in [Method::Sorted, Method::Unsorted, Method::PerPixel] {
        let p = picture(&[behind, wall, front], m);
        assert!(
            close(p[&(1, 1)], over([1.0, 0.0, 0.0], 0.5, [0.2, 0.2, 0.2])),
            "{m:?}"
        );
    }
}

/// Whether pixel centre `c` is inside `s`, `None` within `margin` of an edge.
fn covers(s: &Surface, c: [f64; 2], margin: f64) -> Option<bool> {
    let p = s.corners;
    let cross = |a: [f64; 3], b: [f64; 3]| {
        let d = (b[0] - a[0]).hypot(b[1] - a[1]);
        ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / d
    };
    let e = [cross(p[0], p[1]), cross(p[1], p[2]), cross(p[2], p[0])];
    if e.iter().any(|v| v.abs() < margin || !v.is_finite()) {
        return None;
    }
    Some(e.iter().all(|v| *v > 0.0) || e.iter().all(|v| *v < 0.0))
}

fn corner2() -> impl Strategy<Value = [f64; 2]> {
    [0.0..24.0_f64, 0.0..24.0_f64]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// With each triangle at one depth (so none cuts through another) sorting whole triangles
    /// is right: it equals the per-pixel lists and a brute-force reference at every pixel.
    #[test]
    fn sorted_equals_per_pixel_and_the_reference(
        c in prop::collection::vec(prop::array::uniform3(corner2()), 4),
        z in prop::collection::vec(0.05..0.95_f64, 4),
        alpha in 0.1..0.9_f64,
    ) {
        let colours = [[0.9, 0.1, 0.1], [0.1, 0.8, 0.2], [0.1, 0.3, 0.9], [0.5, 0.5, 0.5]];
        let names = ["R", "G", "B", "O"];
        let s: Vec<Surface> = (0..4)
            .map(|k| flat(names[k], c[k], z[k], colours[k], if k == 3 { 1.0 } else { alpha }))
            .collect();
        let mut zs = z.clone();
        zs.sort_by(f64::total_cmp);
        prop_assume!(zs.windows(2).all(|w| w[1] - w[0] > 1e-6));
        let sorted = picture(&s, Method::Sorted);
        let per_pixel = picture(&s, Method::PerPixel);
        for y in 0..SCREEN.height {
            for x in 0..SCREEN.width {
                let centre = [x as f64, y as f64];
                let cover: Option<Vec<bool>> = s.iter().map(|t| covers(t, centre, 1e-6)).collect();
                let Some(cover) = cover else { continue };
                // The reference: the opaque one if it covers, then the transparent ones in
                // front of it from far to near.
                let mut colour = BACKGROUND;
                let mut limit = f64::INFINITY;
                if cover[3] {
                    colour = s[3].rgb;
                    limit = s[3].corners[0][2];
                }
                let mut layers: Vec<&Surface> = (0..3)
                    .filter(|&k| cover[k] && s[k].corners[0][2] < limit)
                    .map(|k| &s[k])
                    .collect();
                layers.sort_by(|a, b| b.corners[0][2].total_cmp(&a.corners[0][2]));
                for l in &layers {
                    colour = over(l.rgb, l.alpha, colour);
                }
                let any = cover.iter().any(|&b| b);
                let got = sorted.get(&(x, y)).copied();
                if any {
                    prop_assert!(got.is_some_and(|g| close(g, colour)), "sorted ({}, {}): {:?} vs {:?}", x, y, got, colour);
                    let got = per_pixel.get(&(x, y)).copied();
                    prop_assert!(got.is_some_and(|g| close(g, colour)), "per-pixel ({}, {}): {:?} vs {:?}", x, y, got, colour);
                } else {
                    prop_assert!(got.is_none());
                }
            }
        }
    }
}
