//! The full-resolution picture beside the grid: the same scene, finer.

use pixelstep::algo::Screen;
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
