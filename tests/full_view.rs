//! The full-resolution picture beside the grid: the same scene, finer.

use pixelstep::algo::Screen;
use pixelstep::lessons::refine::{Part, Refining};
use pixelstep::lessons::{all, full_view_of, upscale};
use pixelstep::trace::Fragment;

#[test]
fn upscaling_keeps_the_screens_edges() {
    assert_eq!(upscale(-0.5, 8), -0.5);
    assert_eq!(upscale(23.5, 8), 24.0 * 8.0 - 0.5);
    // A pixel centre lands on the centre of its k × k block.
    assert_eq!(upscale(3.0, 4), 13.5);
}

#[test]
fn the_picture_is_the_last_write_top_row_first() {
    let f = |x, y, rgba| Fragment { x, y, rgba };
    let v = full_view_of(
        Screen::new(2, 2),
        &[
            f(0, 0, [1.0, 0.0, 0.0, 1.0]),
            f(0, 0, [0.0, 1.0, 0.0, 1.0]),
            f(1, 1, [0.0, 0.0, 1.0, 0.5]),
            f(9, 9, [0.0, 0.0, 0.0, 1.0]),
        ],
        [1.0, 1.0, 1.0],
        1,
    );
    assert_eq!((v.width, v.height), (2, 2));
    assert_eq!(
        v.rgb[2],
        [0.0, 1.0, 0.0],
        "(0, 0) is the bottom-left, row 1 of the image"
    );
    assert_eq!(
        v.rgb[1],
        [0.5, 0.5, 1.0],
        "(1, 1) top right, half blue over white"
    );
    assert_eq!(v.rgb[0], [1.0, 1.0, 1.0]);
}

#[test]
fn the_picture_lessons_show_a_finer_picture_that_matches_the_grid() {
    let mut with = Vec::new();
    for lesson in all() {
        let Some(v) = lesson.full_view() else {
            continue;
        };
        with.push(lesson.id());
        let s = lesson.screen();
        // The picture covers the grid, or (raytrace, whose right part is a map) its left
        // part, in whole blocks of factor × factor.
        assert_eq!(v.width as i64 % v.factor, 0, "{}", lesson.id());
        assert!(v.width as i64 <= s.width * v.factor, "{}", lesson.id());
        assert_eq!(v.height as i64, s.height * v.factor, "{}", lesson.id());
        // Each grid pixel the lesson writes is, at its centre, about the colour the finer
        // picture has at the centre of that pixel's block (the same scene, the same shader).
        let grid = full_view_of(s, &lesson.trace().pixels, [1.0, 1.0, 1.0], 1);
        let k = v.factor as usize;
        let mut close = 0;
        let mut total = 0;
        for row in 0..grid.height {
            for col in 0..v.width / k {
                let g = grid.rgb[row * grid.width + col];
                let fine = v.rgb[(row * k + k / 2) * v.width + col * k + k / 2];
                total += 1;
                if (0..3).all(|c| (g[c] - fine[c]).abs() < 0.2) {
                    close += 1;
                }
            }
        }
        assert!(
            close * 10 >= total * 8,
            "{}: only {close} of {total} pixels agree",
            lesson.id()
        );
    }
    with.sort_unstable();
    assert_eq!(
        with,
        [
            "fog",
            "global-illumination",
            "gouraud-phong",
            "lighting",
            "photon-map",
            "ray-generation",
            "raytrace",
            "sampling",
            "texture",
            "transparency",
            "zbuffer"
        ]
    );
}

/// The lessons whose full view is made a part at a time, each on its default inputs, with each
/// handle moved a little, and (when it takes a size) on an odd-sized screen whose rows do not
/// split evenly into the parts' bands.
fn refining_cases() -> Vec<(String, Box<dyn pixelstep::lessons::Lesson>)> {
    let mut out = Vec::new();
    for lesson in all().into_iter().filter(|l| l.full_view_refines()) {
        let id = lesson.id();
        out.push((format!("{id} (defaults)"), lesson));
        let mut moved = pixelstep::lessons::by_id(id).expect("registered");
        for (k, h) in moved.handles().into_iter().enumerate() {
            moved.drag(k, [h.at[0] + 1.3, h.at[1] - 0.7]);
        }
        out.push((format!("{id} (handles moved)"), moved));
        let mut odd = pixelstep::lessons::by_id(id).expect("registered");
        if odd.set_param("width", "13").is_ok() && odd.set_param("height", "11").is_ok() {
            out.push((format!("{id} (13 × 11)"), odd));
        }
    }
    out
}

#[test]
fn a_refined_picture_is_the_one_made_in_one_go_pixel_for_pixel() {
    let cases = refining_cases();
    let mut ids: Vec<&str> = cases.iter().map(|(_, l)| l.id()).collect();
    ids.dedup();
    assert_eq!(
        ids,
        [
            "gouraud-phong",
            "texture",
            "ray-generation",
            "lighting",
            "raytrace",
            "global-illumination",
            "photon-map",
            "sampling"
        ]
    );
    for (name, lesson) in &cases {
        let whole = lesson.full_view().expect("a full view");
        let refined = Refining::whole(lesson.as_ref()).expect("a refined full view");
        assert_eq!(
            (refined.width, refined.height, refined.factor),
            (whole.width, whole.height, whole.factor),
            "{name}"
        );
        // Bit for bit: the same numbers, not merely close ones.
        let differ = (0..whole.rgb.len())
            .filter(|&k| (0..3).any(|c| refined.rgb[k][c].to_bits() != whole.rgb[k][c].to_bits()))
            .count();
        assert_eq!(differ, 0, "{name}: {differ} pixels differ");
    }
}

#[test]
fn a_part_computes_its_own_pixels_and_no_others() {
    for (name, lesson) in &refining_cases() {
        let whole = lesson.full_view().expect("a full view");
        let (w, h) = (whole.width as i64, whole.height as i64);
        // A part with no pixel: the background everywhere.
        let empty = Part {
            pass: Some(0),
            rows: 0..0,
        };
        let background = lesson.full_view_part(&empty).expect("a full view");
        let parts = Part::all(h);
        for part in [&parts[0], &parts[parts.len() / 2], &parts[parts.len() - 1]] {
            let v = lesson.full_view_part(part).expect("a full view");
            for y in 0..h {
                for x in 0..w {
                    let k = ((h - 1 - y) * w + x) as usize;
                    let want = if part.contains(x, y) {
                        whole.rgb[k]
                    } else {
                        background.rgb[k]
                    };
                    assert_eq!(v.rgb[k], want, "{name}: pixel ({x}, {y}) of {part:?}");
                }
            }
        }
    }
}

#[test]
fn the_parts_hold_every_pixel_once_coarse_passes_first() {
    for h in [1, 2, 7, 8, 9, 18, 64, 72, 144, 192] {
        let parts = Part::all(h);
        assert_eq!(parts[0].pass, Some(0));
        // Passes never go back to a coarser one.
        assert!(parts.windows(2).all(|p| p[0].pass <= p[1].pass), "{h}");
        for y in 0..h {
            for x in 0..40 {
                let n = parts.iter().filter(|p| p.contains(x, y)).count();
                assert_eq!(
                    n, 1,
                    "({x}, {y}) of a picture {h} rows high is in {n} parts"
                );
            }
        }
    }
    // About a sixty-fourth of the picture each.
    let parts = Part::all(192);
    assert_eq!(parts.len(), 64);
    for p in &parts {
        let n = (0..192)
            .flat_map(|y| (0..192).map(move |x| (x, y)))
            .filter(|&(x, y)| p.contains(x, y))
            .count();
        assert_eq!(n, 192 * 192 / 64, "{p:?}");
    }
}

#[test]
fn the_first_part_is_a_preview_of_the_whole_picture() {
    let lesson = pixelstep::lessons::by_id("global-illumination").expect("registered");
    let whole = lesson.full_view().expect("a full view");
    let mut r = Refining::default();
    assert!(r.advance(lesson.as_ref()));
    let preview = r.view().expect("a picture after one part").clone();
    assert!(!r.done());
    assert!((r.progress() - 1.0 / 64.0).abs() < 0.01, "{}", r.progress());
    // Every pixel stands for its 8 × 8 block's corner: exact there, and the block's colour
    // elsewhere.
    let w = whole.width;
    let h = whole.height;
    for row in 0..h {
        for col in 0..w {
            let y = h - 1 - row;
            let (cx, cy) = (col / 8 * 8, y / 8 * 8);
            let corner = whole.rgb[(h - 1 - cy) * w + cx];
            assert_eq!(preview.rgb[row * w + col], corner, "({col}, {y})");
        }
    }
    while r.advance(lesson.as_ref()) {}
    assert!(r.done());
    assert_eq!(r.progress(), 1.0);
    assert_eq!(r.view(), Some(&whole));
}

#[test]
fn a_lesson_that_does_not_refine_is_made_in_one_part() {
    let lesson = pixelstep::lessons::by_id("zbuffer").expect("registered");
    assert!(!lesson.full_view_refines());
    let mut r = Refining::default();
    assert!(r.advance(lesson.as_ref()));
    assert!(r.done());
    assert_eq!(r.view(), lesson.full_view().as_ref());
    assert!(!r.advance(lesson.as_ref()));
    // No full view at all: done at once, with nothing to show.
    let line = pixelstep::lessons::by_id("dda-line").expect("registered");
    let mut r = Refining::default();
    r.advance(line.as_ref());
    assert!(r.done() && r.view().is_none());
}
