//! egui's CPU time per frame (the app's layout and painting, then tessellation) on a 512 × 512
//! grid, natively, while the timeline moves: `cargo run --release --example large_grid`.
//! Zoomed out that far the canvas draws the written pixels as one texture; zoomed in, only
//! the grid lines, dots and labels of the cells in view. The browser test prints the same
//! figures for wasm.

use pixelstep::ui::PixelstepApp;

/// Runs `frames` frames of the app on `link`, pressing the keys of `keys` in turn, one before
/// each frame, and returns the frame times in milliseconds.
fn frames(link: &str, keys: &[egui::Key], frames: usize) -> Vec<f64> {
    let press = |key| egui::Event::Key {
        key,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    frames_of(link, frames, |k| vec![press(keys[k % keys.len()])])
}

/// Runs `frames` frames of the app on `link`, frame `k` with the events `events(k)` (after
/// one that presses the mouse button at the first of them, for a drag), and returns the
/// frame times in milliseconds.
fn frames_of(link: &str, frames: usize, events: impl Fn(usize) -> Vec<egui::Event>) -> Vec<f64> {
    let ctx = egui::Context::default();
    let mut app = PixelstepApp::new(Some(link));
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0));
    let input = |events: Vec<egui::Event>| egui::RawInput {
        screen_rect: Some(screen),
        events,
        ..Default::default()
    };
    // The first frames install the fonts and lay everything out once.
    for _ in 0..3 {
        let out = ctx.run_ui(input(Vec::new()), |ui| app.ui(ui));
        let _ = ctx.tessellate(out.shapes, out.pixels_per_point);
    }
    (0..frames)
        .map(|k| {
            let start = std::time::Instant::now();
            let out = ctx.run_ui(input(events(k)), |ui| app.ui(ui));
            let shapes = out.shapes.len();
            let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
            let vertices: usize = prims
                .iter()
                .map(|p| match &p.primitive {
                    egui::epaint::Primitive::Mesh(m) => m.vertices.len(),
                    egui::epaint::Primitive::Callback(_) => 0,
                })
                .sum();
            if k == 0 {
                println!(
                    "  ({shapes} shapes, {vertices} vertices, at step {})",
                    app.step()
                );
            }
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect()
}

fn report(what: &str, mut t: Vec<f64>) {
    t.sort_by(f64::total_cmp);
    let (median, p95) = (t[t.len() / 2], t[t.len() * 95 / 100]);
    println!(
        "{what}: median {median:.2} ms, 95th percentile {p95:.2} ms per frame, of {} ({:.0} frames/s at the median)",
        t.len(),
        1e3 / median
    );
}

fn main() {
    let dda = "lesson=dda-line&x0=3.5&y0=7.25&x1=505.5&y1=480&width=512&height=512&step=0";
    report(
        "dda-line, 512 × 512, stepping (full trace)",
        frames(dda, &[egui::Key::ArrowRight], 200),
    );
    let tri =
        "lesson=triangle-fill&x0=10&y0=10&x1=500&y1=60&x2=250&y2=500&width=512&height=512&step=0";
    report(
        "triangle-fill, 512 × 512, stepping",
        frames(tri, &[egui::Key::ArrowRight], 200),
    );
    report(
        "triangle-fill, 512 × 512, jumping between the first and the last step (End, Home)",
        frames(tri, &[egui::Key::End, egui::Key::Home], 200),
    );
    let tri_end =
        "lesson=triangle-fill&x0=10&y0=10&x1=500&y1=60&x2=250&y2=500&width=512&height=512&step=99999";
    report(
        "triangle-fill, 512 × 512, at its last step, stepping back",
        frames(tri_end, &[egui::Key::ArrowLeft], 200),
    );
    // Zoomed in 8× (a view of about 80 × 80 pixels), the grid is panned by a drag that moves
    // the pointer a little every frame, and scrubbed by the keys.
    let zoomed = format!("{tri_end}&zoom=8,256,256");
    report(
        "triangle-fill, 512 × 512, zoomed in 8×, stepping back",
        frames(&zoomed, &[egui::Key::ArrowLeft], 200),
    );
    report(
        "triangle-fill, 512 × 512, zoomed in 8×, panning (a drag, moved every frame)",
        frames_of(&zoomed, 200, |k| {
            // Back and forth over 60 points, so that the view stays on the grid.
            let x = 300.0 + 60.0 * ((k as f32) * 0.1).sin();
            let at = egui::pos2(x, 400.0);
            let mut events = vec![egui::Event::PointerMoved(at)];
            if k == 0 {
                events.push(egui::Event::PointerButton {
                    pos: at,
                    button: egui::PointerButton::Primary,
                    pressed: true,
                    modifiers: egui::Modifiers::NONE,
                });
            }
            events
        }),
    );
    report(
        "triangle-fill, 512 × 512, zooming in and out with the wheel",
        frames_of(&format!("{tri_end}&zoom=2,256,256"), 200, |k| {
            let up = if (k / 20) % 2 == 0 { 1.0 } else { -1.0 };
            vec![
                egui::Event::PointerMoved(egui::pos2(300.0, 400.0)),
                egui::Event::MouseWheel {
                    unit: egui::MouseWheelUnit::Point,
                    delta: egui::vec2(0.0, 30.0 * up),
                    phase: egui::TouchPhase::Move,
                    source: egui::MouseWheelSource::Wheel,
                    modifiers: egui::Modifiers::NONE,
                },
            ]
        }),
    );
}
