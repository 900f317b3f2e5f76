//! How long one 320 × 240 frame of the `raytrace` lesson's scene takes natively (shadow rays,
//! mirror and glass to depth 4): `cargo run --release --example frame_speed`. The browser
//! figure comes from the same function compiled to wasm (`web/e2e/e2e.mjs` prints it). Then,
//! for every lesson with a full view, what one change of input costs.

use pixelstep::algo::raytrace::{demo_camera, demo_scene, render_frame};

fn main() {
    let (scene, cam) = (demo_scene(), demo_camera());
    let mut times: Vec<f64> = (0..7)
        .map(|_| {
            let start = std::time::Instant::now();
            let frame = render_frame(&scene, &cam, 320, 240, true);
            let ms = start.elapsed().as_secs_f64() * 1e3;
            assert_eq!(frame.len(), 320 * 240);
            ms
        })
        .collect();
    times.sort_by(f64::total_cmp);
    println!(
        "raytrace 320×240: median {:.1} ms per frame ({:.0} frames/s), fastest {:.1} ms, of 7",
        times[3],
        1e3 / times[3],
        times[0]
    );
    // What a change of input costs in each lesson with a full view: the trace (the grid)
    // and the finer picture beside it.
    for lesson in pixelstep::lessons::all() {
        let start = std::time::Instant::now();
        let Some(view) = lesson.full_view() else {
            continue;
        };
        let picture = start.elapsed().as_secs_f64() * 1e3;
        let start = std::time::Instant::now();
        let steps = lesson.trace().len();
        let trace = start.elapsed().as_secs_f64() * 1e3;
        println!(
            "{:<20} full view {}×{} in {picture:.1} ms; trace of {steps} steps in {trace:.1} ms",
            lesson.id(),
            view.width,
            view.height
        );
    }
}
