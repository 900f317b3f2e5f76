//! Gouraud and Phong shading (§1.7).

use glam::DVec3;
use pixelstep::algo::shading::{gouraud, phong, sphere_mesh, Lighting, Vertex};
use pixelstep::algo::Screen;
use pixelstep::lessons::gouraud_phong::GouraudPhong;
use pixelstep::lessons::Lesson;
use pixelstep::trace::{Fragment, Trace, Value};
use proptest::prelude::*;

const SCREEN: Screen = Screen {
    width: 40,
    height: 40,
};

fn light(l: [f64; 2]) -> Lighting {
    let z = (1.0 - l[0] * l[0] - l[1] * l[1]).max(0.0).sqrt();
    Lighting {
        light: DVec3::new(l[0], l[1], z),
        colour: [0.9, 0.45, 0.25],
        ka: 0.12,
        kd: 0.8,
        ks: 0.7,
        shininess: 20.0,
    }
}

fn brightest(px: &[Fragment]) -> f64 {
    px.iter()
        .map(|f| f.rgba[0] + f.rgba[1] + f.rgba[2])
        .fold(0.0, f64::max)
}

/// The brightest pixel of each sphere `lesson` draws: Gouraud's on the left, Phong's on the
/// right.
fn brightest_each(lesson: &GouraudPhong) -> (f64, f64) {
    let trace = lesson.trace();
    let half = trace
        .pixels
        .iter()
        .position(|f| f.x >= lesson.screen.width / 2)
        .expect("both spheres drawn");
    let (left, right) = trace.pixels.split_at(half);
    (brightest(left), brightest(right))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// Gouraud can only blend its corners: each fragment's colour lies between its
    /// triangle's vertex colours, channel by channel.
    #[test]
    fn gouraud_stays_between_its_corners(lx in -0.7..0.7_f64, ly in -0.7..0.7_f64) {
        let lighting = light([lx, ly]);
        let mesh = sphere_mesh([20.0, 20.0], 15.0, 3, 8);
        for tri in &mesh {
            let corners: Vec<[f64; 3]> = tri.iter().map(|v| lighting.at(v.n).colour).collect();
            let mut out: Vec<Fragment> = Vec::new();
            gouraud(&[*tri], &lighting, SCREEN, &mut out);
            for f in &out {
                for k in 0..3 {
                    let lo = corners.iter().map(|c| c[k]).fold(f64::INFINITY, f64::min);
                    let hi = corners.iter().map(|c| c[k]).fold(f64::NEG_INFINITY, f64::max);
                    prop_assert!(f.rgba[k] >= lo - 1e-9 && f.rgba[k] <= hi + 1e-9);
                }
            }
        }
    }

    /// Phong shading renormalises: every fragment is lit with a unit normal, and its colour
    /// is the lighting model at that normal.
    #[test]
    fn phong_lights_a_unit_normal(lx in -0.7..0.7_f64, ly in -0.7..0.7_f64) {
        let lighting = light([lx, ly]);
        let mesh = sphere_mesh([20.0, 20.0], 15.0, 2, 6);
        let mut t = Trace::default();
        phong(&mesh, &lighting, true, SCREEN, &mut t);
        let mut seen = 0;
        for s in t.steps.iter().filter(|s| s.line == 5) {
            let Some(Value::Vector { values, .. }) = s.var("n") else { continue };
            let n = DVec3::new(values[0], values[1], values[2]);
            prop_assert!((n.length() - 1.0).abs() < 1e-12);
            let Some(Value::Vector { values: c, .. }) = s.var("colour") else { continue };
            let want = lighting.at(n).colour;
            prop_assert!((0..3).all(|k| (c[k] - want[k]).abs() < 1e-12));
            seen += 1;
        }
        prop_assert_eq!(seen, t.pixels.len());
    }
}

#[test]
fn with_equal_normals_phong_and_gouraud_agree() {
    let n = DVec3::new(0.3, -0.2, 0.9).normalize();
    let v = |x, y| Vertex { at: [x, y], n };
    let tri = [v(2.0, 3.0), v(30.0, 8.0), v(12.0, 35.0)];
    let lighting = light([-0.3, 0.4]);
    let (mut g, mut p): (Vec<Fragment>, Vec<Fragment>) = (Vec::new(), Vec::new());
    gouraud(&[tri], &lighting, SCREEN, &mut g);
    phong(&[tri], &lighting, true, SCREEN, &mut p);
    assert_eq!(g.len(), p.len());
    for (a, b) in g.iter().zip(&p) {
        assert_eq!((a.x, a.y), (b.x, b.y));
        assert!((0..3).all(|k| (a.rgba[k] - b.rgba[k]).abs() < 1e-12));
    }
}

#[test]
fn gouraud_loses_the_highlight_that_phong_finds() {
    // The default light puts the highlight inside the central fan, far from any vertex.
    let (g, p) = brightest_each(&GouraudPhong::default());
    assert!(p > g + 0.3, "Phong's brightest {p} vs Gouraud's {g}");
    // With a fine mesh the two converge.
    let mut fine = GouraudPhong::default();
    fine.set_param("rings", "12").expect("rings");
    fine.set_param("segments", "48").expect("segments");
    let (g, p) = brightest_each(&fine);
    assert!(
        (g - p).abs() < 0.25,
        "Phong's brightest {p} vs Gouraud's {g}"
    );
}

#[test]
fn without_renormalising_the_normals_are_short() {
    let mesh = sphere_mesh([20.0, 20.0], 15.0, 3, 8);
    let mut t = Trace::default();
    phong(&mesh, &light([0.0, 0.0]), false, SCREEN, &mut t);
    let shortest = t
        .steps
        .iter()
        .filter_map(|s| match s.var("|n|") {
            Some(Value::Num(v)) => Some(*v),
            _ => None,
        })
        .fold(1.0, f64::min);
    assert!(shortest < 0.95, "{shortest}");
}

/// The pixels each sphere covers, left (Gouraud) and right (Phong), the right one moved left by
/// half the screen, onto the left one.
fn coverage(lesson: &dyn Lesson, half: i64) -> [Vec<(i64, i64)>; 2] {
    let trace = lesson.trace();
    let mut left: Vec<(i64, i64)> = Vec::new();
    let mut right: Vec<(i64, i64)> = Vec::new();
    for f in &trace.pixels {
        if f.x < half {
            left.push((f.x, f.y));
        } else {
            right.push((f.x - half, f.y));
        }
    }
    for side in [&mut left, &mut right] {
        side.sort_unstable();
        side.dedup();
    }
    [left, right]
}

/// "One coarse sphere twice": both copies cover the same pixels, the Phong copy half the screen
/// (22 columns at the defaults) right of the Gouraud one, on every mesh, screen and light the
/// lesson takes. The vertices sit on a fixed-point grid from the centre, so the copies are exact
/// translations, and the fill decides exactly (at the defaults a vertex lies exactly on row 10's
/// centres: the copies had written 254 and 255 pixels).
#[test]
fn both_copies_cover_the_same_pixels_half_the_screen_apart() {
    let mut checked = 0;
    for (rings, segments) in [(3, 8), (1, 3), (2, 5), (4, 12), (6, 24), (12, 48), (5, 7)] {
        for (width, height) in [(44, 22), (64, 32), (40, 30), (100, 40), (30, 10)] {
            for (lx, ly) in [(-0.3, 0.4), (0.0, 0.0), (0.6, -0.5)] {
                for renormalise in ["on", "off"] {
                    let mut l = pixelstep::lessons::by_id("gouraud-phong").expect("registered");
                    for (name, v) in [
                        ("rings", rings.to_string()),
                        ("segments", segments.to_string()),
                        ("width", width.to_string()),
                        ("height", height.to_string()),
                        ("lx", lx.to_string()),
                        ("ly", ly.to_string()),
                        ("renormalise", renormalise.to_owned()),
                    ] {
                        l.set_param(name, &v).expect("accepted");
                    }
                    let [left, right] = coverage(l.as_ref(), width / 2);
                    assert!(!left.is_empty());
                    assert_eq!(
                        left, right,
                        "rings {rings}, segments {segments}, {width} × {height}: the copies differ"
                    );
                    checked += 1;
                }
            }
        }
    }
    // The defaults, as the bug report counted them: 22 columns apart, (1, 10) and (23, 10) both.
    let l = GouraudPhong::default();
    let [left, right] = coverage(&l, 22);
    assert_eq!(left, right);
    assert!(left.contains(&(1, 10)));
    assert_eq!(checked, 7 * 5 * 3 * 2);
}
