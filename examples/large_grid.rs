//! egui's CPU time per frame (the app's layout and painting, then tessellation) on a 512 × 512
//! grid, natively, while the timeline moves: `cargo run --release --example large_grid`.
//! Zoomed out that far the canvas draws the written pixels as one texture; the browser test
//! prints the same figure for wasm.

use pixelstep::ui::PixelstepApp;

/// Runs `frames` frames of the app on `link`, pressing the keys of `keys` in turn, one before
/// each frame, and returns the frame times in milliseconds.
fn frames(link: &str, keys: &[egui::Key], frames: usize) -> Vec<f64> {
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
    let press = |key| egui::Event::Key {
        key,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    (0..frames)
        .map(|k| {
            let start = std::time::Instant::now();
            let out = ctx.run_ui(input(vec![press(keys[k % keys.len()])]), |ui| app.ui(ui));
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
}
