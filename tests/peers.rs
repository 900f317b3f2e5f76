//! Agreement with well-kept crates that do the same job: `imageproc`'s hollow circle and
//! `tiny-skia`'s non-anti-aliased path fill. Each peer is first checked on a case worked by
//! hand, so that agreement means something; the differences that remain are explained where
//! they are allowed.

use std::collections::BTreeSet;

use imageproc::drawing::draw_hollow_circle_mut;
use imageproc::image::{GrayImage, Luma};
use pixelstep::algo::circle::{circle, Variant};
use pixelstep::algo::dda_line::line_point;
use pixelstep::algo::triangle::triangle;
use pixelstep::algo::Screen;
use pixelstep::trace::Fragment;
use proptest::prelude::*;
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Transform};

type Pixels = BTreeSet<(i64, i64)>;

fn ours_circle(r: i64, c: (i64, i64), screen: Screen) -> Pixels {
    let mut out: Vec<Fragment> = Vec::new();
    circle(r, c, Variant::Midpoint, screen, &mut out);
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// imageproc's circle, in its own image coordinates (y down). A circle is symmetric about its
/// centre's row, so flipping y is not needed to compare sets around the same centre.
fn imageproc_circle(r: i64, c: (i64, i64), screen: Screen) -> Pixels {
    let mut img = GrayImage::new(screen.width as u32, screen.height as u32);
    draw_hollow_circle_mut(&mut img, (c.0 as i32, c.1 as i32), r as i32, Luma([255]));
    img.enumerate_pixels()
        .filter(|(_, _, p)| p.0[0] > 0)
        .map(|(x, y, _)| (i64::from(x), i64::from(y)))
        .collect()
}

#[test]
fn imageproc_draws_the_hand_worked_circle() {
    // r = 3 (the midpoint figure in algo::circle): rows ±3 hold x = −1..1, rows ±2 hold ±2,
    // rows −1..1 hold ±3.
    let mut want = Pixels::new();
    for (x, y) in [(0, 3), (1, 3), (2, 2), (3, 1), (3, 0)] {
        for (sx, sy) in [(1, 1), (-1, 1), (1, -1), (-1, -1)] {
            want.insert((8 + sx * x, 8 + sy * y));
        }
    }
    let screen = Screen::new(17, 17);
    assert_eq!(imageproc_circle(3, (8, 8), screen), want);
    assert_eq!(ours_circle(3, (8, 8), screen), want);
}

#[test]
fn the_midpoint_circle_equals_imageprocs_for_every_radius_up_to_300() {
    // imageproc walks the octant from the top, x ≤ y, with p = 1 − r: the integer form of the
    // midpoint test, which our corrected §1.6.6 variant also is. So the sets must be equal.
    let screen = Screen::new(640, 640);
    for r in 0..=300 {
        assert_eq!(
            ours_circle(r, (320, 320), screen),
            imageproc_circle(r, (320, 320), screen),
            "r = {r}"
        );
    }
}

fn ours_triangle(p: [[f64; 2]; 3], screen: Screen) -> Pixels {
    let mut out: Vec<Fragment> = Vec::new();
    triangle(
        p.map(|q| line_point(q[0], q[1], [0.5; 3])),
        1,
        screen,
        &mut out,
    );
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// tiny-skia's fill, anti-aliasing off. Its pixel (x, r) is the square [x, x + 1) × [r, r + 1)
/// with y down; ours is centred on (x, y) with y up, so a device point maps to
/// (x + ½, H − ½ − y) and row r is our row H − 1 − r.
fn skia_triangle(p: [[f64; 2]; 3], screen: Screen) -> Pixels {
    let (w, h) = (screen.width, screen.height);
    let mut pixmap = Pixmap::new(w as u32, h as u32).expect("a non-empty pixmap");
    let map = |q: [f64; 2]| ((q[0] + 0.5) as f32, (h as f64 - 0.5 - q[1]) as f32);
    let mut pb = PathBuilder::new();
    let (x, y) = map(p[0]);
    pb.move_to(x, y);
    for q in &p[1..] {
        let (x, y) = map(*q);
        pb.line_to(x, y);
    }
    pb.close();
    let mut pixels = Pixels::new();
    let Some(path) = pb.finish() else {
        return pixels; // degenerate: tiny-skia refuses an empty path
    };
    let mut paint = Paint::default();
    paint.set_color_rgba8(0, 0, 0, 255);
    paint.anti_alias = false;
    pixmap.fill_path(
        &path,
        &paint,
        FillRule::Winding,
        Transform::identity(),
        None,
    );
    for (k, px) in pixmap.pixels().iter().enumerate() {
        if px.alpha() > 0 {
            let (x, r) = (k as i64 % w, k as i64 / w);
            pixels.insert((x, h - 1 - r));
        }
    }
    pixels
}

/// The distance from `c` to the nearest edge of triangle `p`.
fn edge_distance(p: [[f64; 2]; 3], c: [f64; 2]) -> f64 {
    (0..3)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let len2 = d[0] * d[0] + d[1] * d[1];
            let t = if len2 > 0.0 {
                (((c[0] - a[0]) * d[0] + (c[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (c[0] - a[0] - t * d[0]).hypot(c[1] - a[1] - t * d[1])
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn tiny_skia_fills_the_hand_worked_triangle() {
    // (0.2, 0.3), (6.7, 0.9), (2.1, 5.6): no pixel centre within 0.05 of an edge, so every
    // rule agrees. By hand, the left edge is at x = 0.2 + (y − 0.3)·19/53 and the right one
    // at x = 6.7 − (y − 0.9)·46/47; the bottom edge stays below y = 1. Row by row:
    // y = 1: 0.45 … 6.60, x 1..=6;  y = 2: 0.81 … 5.62, 1..=5;  y = 3: 1.17 … 4.65, 2..=4;
    // y = 4: 1.53 … 3.67, 2..=3;  y = 5: 1.89 … 2.69, 2..=2.
    let p = [[0.2, 0.3], [6.7, 0.9], [2.1, 5.6]];
    let screen = Screen::new(8, 8);
    let mut want = Pixels::new();
    for (y, xs) in [(1, 1..=6), (2, 1..=5), (3, 2..=4), (4, 2..=3), (5, 2..=2)] {
        for x in xs {
            want.insert((x, y));
        }
    }
    assert_eq!(skia_triangle(p, screen), want);
    assert_eq!(ours_triangle(p, screen), want);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Both sample pixel centres, so they differ only where a centre lies (nearly) on an edge:
    /// there each applies its own tie rule (ours: left and bottom edges in, right and top out;
    /// tiny-skia's: its edges are stepped in 16.16 fixed point from vertices snapped to 1/64
    /// of a pixel, so a centre close to an edge may go either way). Measured once on 20,000
    /// random triangles in 48 × 48: 16,797 of 3,534,405 pixels differ, about one per
    /// triangle, and the farthest seen from an edge was 0.018 of a pixel; a later run found
    /// one at 0.032 (kept in peers.proptest-regressions), so the bound is 1/16: its edges
    /// carry x in 1/64 steps from vertices snapped to 1/64, about 1/32 between them.
    #[test]
    fn triangles_agree_with_tiny_skia_away_from_edges(
        p in prop::array::uniform3([0.0..48.0_f64, 0.0..48.0_f64])
    ) {
        let screen = Screen::new(48, 48);
        let ours = ours_triangle(p, screen);
        let skia = skia_triangle(p, screen);
        for &(x, y) in ours.symmetric_difference(&skia) {
            let d = edge_distance(p, [x as f64, y as f64]);
            prop_assert!(
                d < 1.0 / 16.0,
                "pixel ({}, {}) is {} from an edge; ours {}, tiny-skia {}",
                x, y, d, ours.contains(&(x, y)), skia.contains(&(x, y))
            );
        }
    }
}

/// How a line drawer does against the exact segment from `p` to `q`: along the major axis,
/// every whole coordinate strictly between the end points should get exactly one pixel,
/// within half a pixel of the segment. Returns (columns checked, columns with no pixel or
/// more than one, the farthest a pixel lies from the segment along the minor axis). The
/// pixel centres are at whole coordinates, y up, as ours are.
fn line_error(p: [f64; 2], q: [f64; 2], pixels: &Pixels) -> (usize, usize, f64) {
    // Steps in x only when x changes more, as Algorithm 1.1 decides (a 45° line steps in y).
    let major = if (q[0] - p[0]).abs() > (q[1] - p[1]).abs() {
        0
    } else {
        1
    };
    let minor = 1 - major;
    let (a, b) = if p[major] <= q[major] { (p, q) } else { (q, p) };
    let slope = (b[minor] - a[minor]) / (b[major] - a[major]);
    let (lo, hi) = (a[major].floor() as i64 + 1, b[major].ceil() as i64 - 1);
    let (mut checked, mut wrong, mut worst) = (0, 0, 0.0_f64);
    for i in lo..=hi {
        let exact = a[minor] + (i as f64 - a[major]) * slope;
        let here: Vec<i64> = pixels
            .iter()
            .filter(|px| if major == 0 { px.0 == i } else { px.1 == i })
            .map(|px| if major == 0 { px.1 } else { px.0 })
            .collect();
        checked += 1;
        if here.len() != 1 {
            wrong += 1;
        }
        for j in here {
            worst = worst.max((j as f64 - exact).abs());
        }
    }
    (checked, wrong, worst)
}

fn ours_line(p: [f64; 2], q: [f64; 2], screen: Screen) -> Pixels {
    let mut out: Vec<Fragment> = Vec::new();
    pixelstep::algo::dda_line::dda_line(
        line_point(p[0], p[1], [1.0; 3]),
        line_point(q[0], q[1], [1.0; 3]),
        screen,
        &mut out,
    );
    out.iter().map(|f| (f.x, f.y)).collect()
}

/// imageproc's line, given our device coordinates (its pixel (x, y) is centred on (x, y) too,
/// y down; we flip rows so that a line and its picture are the same set).
fn imageproc_line(p: [f64; 2], q: [f64; 2], screen: Screen) -> Pixels {
    let (w, h) = (screen.width, screen.height);
    let mut img = GrayImage::new(w as u32, h as u32);
    let flip = |v: [f64; 2]| (v[0] as f32, (h as f64 - 1.0 - v[1]) as f32);
    imageproc::drawing::draw_line_segment_mut(&mut img, flip(p), flip(q), Luma([255]));
    img.enumerate_pixels()
        .filter(|(_, _, px)| px.0[0] > 0)
        .map(|(x, y, _)| (x as i64, h - 1 - y as i64))
        .collect()
}

fn midpoint_crate_line(p: [f64; 2], q: [f64; 2]) -> Pixels {
    line_drawing::Midpoint::<f64, i64>::new((p[0], p[1]), (q[0], q[1])).collect()
}

fn bresenham_crate_line(p: [f64; 2], q: [f64; 2]) -> Pixels {
    let r = |v: f64| (v + 0.5).floor() as i64;
    line_drawing::Bresenham::new((r(p[0]), r(p[1])), (r(q[0]), r(q[1]))).collect()
}

/// tiny-skia's hairline without anti-aliasing: its pixel (x, r) is the square
/// [x, x + 1) × [r, r + 1), y down, so our device point maps to (x + ½, H − ½ − y).
fn skia_line(p: [f64; 2], q: [f64; 2], screen: Screen) -> Pixels {
    let (w, h) = (screen.width, screen.height);
    let mut pixmap = Pixmap::new(w as u32, h as u32).expect("a non-empty pixmap");
    let map = |v: [f64; 2]| ((v[0] + 0.5) as f32, (h as f64 - 0.5 - v[1]) as f32);
    let mut pb = PathBuilder::new();
    let (x, y) = map(p);
    pb.move_to(x, y);
    let (x, y) = map(q);
    pb.line_to(x, y);
    let mut pixels = Pixels::new();
    let Some(path) = pb.finish() else {
        return pixels;
    };
    let paint = Paint {
        anti_alias: false,
        ..Default::default()
    };
    let stroke = tiny_skia::Stroke {
        width: 0.0,
        ..Default::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    for (k, px) in pixmap.pixels().iter().enumerate() {
        if px.alpha() > 0 {
            pixels.insert((k as i64 % w, h - 1 - k as i64 / w));
        }
    }
    pixels
}

#[test]
fn which_line_drawers_draw_the_nearest_pixels() {
    // 2000 lines on a quarter-pixel lattice in 64 × 64, and the same lines with whole end
    // points. Per drawer: columns missing a pixel or with two, and the worst distance from
    // the segment (0.5 is the most a nearest-pixel line can have).
    let screen = Screen::new(64, 64);
    let mut s = 0x9e37_79b9_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s % 252) as f64) / 4.0 + 0.5
    };
    type Drawer = (&'static str, fn([f64; 2], [f64; 2], Screen) -> Pixels);
    let drawers: [Drawer; 5] = [
        ("ours (DDA)", ours_line),
        ("imageproc", imageproc_line),
        ("line_drawing::Midpoint", |p, q, _| {
            midpoint_crate_line(p, q)
        }),
        ("line_drawing::Bresenham (rounded ends)", |p, q, _| {
            bresenham_crate_line(p, q)
        }),
        ("tiny-skia hairline", skia_line),
    ];
    let mut report = Vec::new();
    for whole in [false, true] {
        let mut cases = Vec::new();
        for _ in 0..2000 {
            let mut v = [next(), next(), next(), next()];
            if whole {
                v = v.map(|c| c.round());
            }
            if (v[0] - v[2]).abs().max((v[1] - v[3]).abs()) >= 2.0 {
                cases.push(([v[0], v[1]], [v[2], v[3]]));
            }
        }
        for (name, draw) in drawers {
            let (mut checked, mut wrong, mut worst) = (0, 0, 0.0_f64);
            for &(p, q) in &cases {
                let (c, w, d) = line_error(p, q, &draw(p, q, screen));
                checked += c;
                wrong += w;
                worst = worst.max(d);
            }
            report.push((whole, name, checked, wrong, worst));
        }
    }
    for r in &report {
        println!(
            "whole ends {}: {:40} {} columns, {} wrong, worst {:.3}",
            r.0, r.1, r.2, r.3, r.4
        );
    }
    let get = |whole: bool, name: &str| {
        *report
            .iter()
            .find(|r| r.0 == whole && r.1 == name)
            .expect("measured")
    };
    // What this measures (fixed cases, so the same every run), which README and the bench
    // report repeat:
    // - with whole end points imageproc and line_drawing::Midpoint draw the nearest pixels too;
    // - with end points between pixel centres none of the peers does: imageproc truncates
    //   them (up to 1.96 off), line_drawing::Midpoint is up to 0.95 off (half a pixel more than
    //   the nearest pixel allows);
    // - line_drawing::Bresenham is half a pixel off even with whole end points (0.98);
    // - tiny-skia's hairline samples each column at its left edge, half a pixel early (1.48).
    for name in ["imageproc", "line_drawing::Midpoint"] {
        let (_, _, _, wrong, worst) = get(true, name);
        assert_eq!(wrong, 0, "{name}");
        assert!(worst <= 0.5 + 1e-9, "{name}: {worst}");
        let (_, _, _, _, worst) = get(false, name);
        assert!(worst > 0.9, "{name} with fractional ends: {worst}");
    }
    for (whole, name) in [
        (true, "line_drawing::Bresenham (rounded ends)"),
        (true, "tiny-skia hairline"),
        (false, "tiny-skia hairline"),
    ] {
        let (_, _, _, _, worst) = get(whole, name);
        assert!(worst > 0.9, "{name}, whole ends {whole}: {worst}");
    }
    // Ours is the nearest pixel everywhere (a tie, exactly ½, can go either way).
    for whole in [false, true] {
        let (_, _, checked, wrong, worst) = get(whole, "ours (DDA)");
        assert!(checked > 10_000);
        assert_eq!(wrong, 0);
        assert!(worst <= 0.5 + 1e-9, "{worst}");
    }
}
