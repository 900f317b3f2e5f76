//! Speed, side by side with peer crates in one run, reported as ratios (`cargo bench`).
//!
//! Every workload writes into a 1024 × 1024 one-byte framebuffer (ours through a recorder
//! that stores a byte per pixel, and that fills a triangle's span of one colour as one row, as
//! tiny-skia fills its opaque spans; the peers into their own image types), from inputs made
//! with a fixed seed, so each run draws the same thing. `cargo bench` builds with the release
//! profile, at `opt-level = 3` (the web bundle is built for size instead, with its own
//! profile), so ours and the peers are compiled as for a native release. After criterion's own report the run
//! prints a table of ratios, peer time ÷ our time (above 1: we are faster), and the cost of
//! recording a full trace as traced time ÷ untraced time (on a part of each workload, the
//! same part both ways; for the triangles also against an untraced run that walks every span
//! pixel by pixel, as the trace does, rather than filling it whole). Which peers draw the right pixels
//! is checked in `tests/peers.rs`; speed is only compared with those.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, Criterion};
use glam::DVec3;
use imageproc::drawing::{draw_hollow_circle_mut, draw_line_segment_mut, draw_polygon_mut};
use imageproc::image::{GrayImage, Luma};
use imageproc::point::Point;
use pixelstep::algo::bresenham::{bresenham, Variant as Integer};
use pixelstep::algo::circle::{circle, Variant};
use pixelstep::algo::dda_line::{dda_line, fragment, line_point, LinePoint};
use pixelstep::algo::rays::{ray_sphere, Ray};
use pixelstep::algo::raytrace::{demo_camera, demo_scene, render_frame};
use pixelstep::algo::triangle::triangle;
use pixelstep::algo::{hash01, Screen};
use pixelstep::trace::{walk_span, Fragment, Recorder, Trace, Var};

/// The two ways a trace is recorded: with every step's variables (the command line's JSON,
/// the tests), and as the app records it, with the variables of a window of steps only (here
/// the window around step 0, as after an input changes on the first step).
const TRACES: [(&str, MakeTrace); 2] = [("", Trace::default), (", app's window", app_window)];

/// How a bench makes an empty trace.
type MakeTrace = fn() -> Trace;

/// A trace as the app records it when step 0 is shown.
fn app_window() -> Trace {
    Trace::around(0)
}

const SIDE: i64 = 1024;
const SCREEN: Screen = Screen {
    width: SIDE,
    height: SIDE,
};

/// Our framebuffer: one byte per pixel, row 0 at the bottom (our y is up).
struct Frame(Vec<u8>);

impl Frame {
    fn new() -> Self {
        Self(vec![0; (SIDE * SIDE) as usize])
    }
}

impl Recorder for Frame {
    #[inline(always)]
    fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}
    #[inline(always)]
    fn keeps_steps(&self) -> bool {
        false
    }
    #[inline(always)]
    fn records_steps(&self) -> bool {
        false
    }
    #[inline(always)]
    fn plot(&mut self, f: Fragment) {
        // The algorithms clip to the screen: every fragment is on it.
        self.0[(f.y * SIDE + f.x) as usize] = (f.rgba[0] * 255.0) as u8;
    }
    /// A span whose red does not change is one fill of its row (as tiny-skia fills a span of
    /// one opaque colour); any other is walked pixel by pixel.
    #[inline(always)]
    fn plot_span(&mut self, y: i64, x0: i64, x1: i64, q0: &LinePoint, dp: &LinePoint) {
        if dp[2] == 0.0 {
            let row = (y * SIDE) as usize;
            let red = (fragment(x0, y, q0).rgba[0] * 255.0) as u8;
            self.0[row + x0 as usize..row + x1 as usize].fill(red);
        } else {
            walk_span(self, y, x0, x1, q0, dp);
        }
    }
}

/// The same framebuffer, but without the promise to ignore steps: the fills walk every span
/// pixel by pixel, as the listing does (what the untraced run cost before spans).
struct Walked(Frame);

impl Recorder for Walked {
    #[inline(always)]
    fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}
    #[inline(always)]
    fn keeps_steps(&self) -> bool {
        false
    }
    #[inline(always)]
    fn plot(&mut self, f: Fragment) {
        self.0.plot(f);
    }
}

/// A number in `[0, 1)`: input `k`'s coordinate `axis` of workload `seed`.
fn u(k: usize, axis: i64, seed: i64) -> f64 {
    hash01(k as i64, axis, 7, seed)
}

/// 10,000 lines with end points anywhere on the framebuffer, on a quarter-pixel lattice
/// (so that the integer DDA, which takes whole end points, draws them rounded).
fn lines() -> Vec<[[f64; 2]; 2]> {
    let at = |k, a| ((u(k, a, 1) * (SIDE - 1) as f64) * 4.0).floor() / 4.0;
    (0..10_000)
        .map(|k| [[at(k, 0), at(k, 1)], [at(k, 2), at(k, 3)]])
        .collect()
}

/// 10,000 triangles: half large (corners anywhere), half small (within a 32-pixel box).
fn triangles() -> Vec<[[f64; 2]; 3]> {
    let side = (SIDE - 1) as f64;
    (0..10_000)
        .map(|k| {
            if k % 2 == 0 {
                std::array::from_fn(|c| {
                    [
                        u(k, 2 * c as i64, 2) * side,
                        u(k, 2 * c as i64 + 1, 2) * side,
                    ]
                })
            } else {
                let (ox, oy) = (u(k, 10, 2) * (side - 32.0), u(k, 11, 2) * (side - 32.0));
                std::array::from_fn(|c| {
                    [
                        ox + u(k, 2 * c as i64, 3) * 32.0,
                        oy + u(k, 2 * c as i64 + 1, 3) * 32.0,
                    ]
                })
            }
        })
        .collect()
}

fn bench_lines(c: &mut Criterion) {
    let lines = lines();
    let white = [1.0; 3];
    let mut g = c.benchmark_group("lines");
    g.bench_function("ours: DDA (Algorithm 1.1)", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for [p, q] in &lines {
                dda_line(
                    line_point(p[0], p[1], white),
                    line_point(q[0], q[1], white),
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    let round = |v: f64| (v + 0.5).floor() as i64;
    g.bench_function("ours: integer DDA (§1.6.4)", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for [p, q] in &lines {
                bresenham(
                    (round(p[0]), round(p[1])),
                    (round(q[0]), round(q[1])),
                    Integer::Divide,
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    g.bench_function("ours: DDA, first 200 lines", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for [p, q] in &lines[..200] {
                dda_line(
                    line_point(p[0], p[1], white),
                    line_point(q[0], q[1], white),
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    for (kind, make) in TRACES {
        g.bench_function(format!("ours: DDA, first 200 lines traced{kind}"), |b| {
            b.iter(|| {
                // A trace per line, as the app keeps one per run.
                for [p, q] in &lines[..200] {
                    let mut t = make();
                    dda_line(
                        line_point(p[0], p[1], white),
                        line_point(q[0], q[1], white),
                        SCREEN,
                        &mut t,
                    );
                    black_box(&t);
                }
            })
        });
    }
    g.bench_function("imageproc: draw_line_segment_mut", |b| {
        let mut img = GrayImage::new(SIDE as u32, SIDE as u32);
        b.iter(|| {
            for [p, q] in &lines {
                draw_line_segment_mut(
                    &mut img,
                    (p[0] as f32, p[1] as f32),
                    (q[0] as f32, q[1] as f32),
                    Luma([255]),
                );
            }
            black_box(&img);
        })
    });
    g.bench_function("line_drawing: Midpoint", |b| {
        let mut fb = vec![0u8; (SIDE * SIDE) as usize];
        b.iter(|| {
            for [p, q] in &lines {
                let line = line_drawing::Midpoint::<f64, i64>::new((p[0], p[1]), (q[0], q[1]));
                for (x, y) in line {
                    if (0..SIDE).contains(&x) && (0..SIDE).contains(&y) {
                        fb[(y * SIDE + x) as usize] = 255;
                    }
                }
            }
            black_box(&fb);
        })
    });
    g.bench_function("tiny-skia: hairline, no anti-aliasing", |b| {
        let mut pixmap = tiny_skia::Pixmap::new(SIDE as u32, SIDE as u32).expect("a pixmap");
        let paint = tiny_skia::Paint {
            anti_alias: false,
            ..Default::default()
        };
        let stroke = tiny_skia::Stroke {
            width: 0.0,
            ..Default::default()
        };
        b.iter(|| {
            for [p, q] in &lines {
                let mut pb = tiny_skia::PathBuilder::new();
                pb.move_to(p[0] as f32 + 0.5, p[1] as f32 + 0.5);
                pb.line_to(q[0] as f32 + 0.5, q[1] as f32 + 0.5);
                if let Some(path) = pb.finish() {
                    pixmap.stroke_path(
                        &path,
                        &paint,
                        &stroke,
                        tiny_skia::Transform::identity(),
                        None,
                    );
                }
            }
            black_box(&pixmap);
        })
    });
    g.finish();
}

fn bench_circles(c: &mut Criterion) {
    let mut g = c.benchmark_group("circles");
    g.bench_function("ours: midpoint circle (Algorithm 1.3)", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for r in 1..=1000 {
                circle(
                    1 + (r - 1) % 500,
                    (512, 512),
                    Variant::Midpoint,
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    g.bench_function("ours: midpoint circle, r = 1..100", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for r in 1..=100 {
                circle(r, (512, 512), Variant::Midpoint, SCREEN, &mut fb);
            }
            black_box(&fb.0);
        })
    });
    for (kind, make) in TRACES {
        g.bench_function(
            format!("ours: midpoint circle, r = 1..100 traced{kind}"),
            |b| {
                b.iter(|| {
                    for r in 1..=100 {
                        let mut t = make();
                        circle(r, (512, 512), Variant::Midpoint, SCREEN, &mut t);
                        black_box(&t);
                    }
                })
            },
        );
    }
    g.bench_function("imageproc: draw_hollow_circle_mut", |b| {
        let mut img = GrayImage::new(SIDE as u32, SIDE as u32);
        b.iter(|| {
            for r in 1..=1000 {
                draw_hollow_circle_mut(&mut img, (512, 512), 1 + (r - 1) % 500, Luma([255]));
            }
            black_box(&img);
        })
    });
    g.finish();
}

fn bench_triangles(c: &mut Criterion) {
    let tris = triangles();
    let mut g = c.benchmark_group("triangles");
    g.bench_function("ours: double DDA (Algorithm 1.2)", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for t in &tris {
                triangle(
                    t.map(|p| line_point(p[0], p[1], [1.0; 3])),
                    0,
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    // Traced, small ones only: a large one runs into the trace's step cap.
    let small: Vec<[[f64; 2]; 3]> = tris.iter().skip(1).step_by(2).take(200).copied().collect();
    g.bench_function("ours: double DDA, 200 small", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            for t in &small {
                triangle(
                    t.map(|p| line_point(p[0], p[1], [1.0; 3])),
                    0,
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0);
        })
    });
    g.bench_function("ours: double DDA, 200 small, pixel by pixel", |b| {
        let mut fb = Walked(Frame::new());
        b.iter(|| {
            for t in &small {
                triangle(
                    t.map(|p| line_point(p[0], p[1], [1.0; 3])),
                    0,
                    SCREEN,
                    &mut fb,
                );
            }
            black_box(&fb.0 .0);
        })
    });
    for (kind, make) in TRACES {
        g.bench_function(format!("ours: double DDA, 200 small traced{kind}"), |b| {
            b.iter(|| {
                for t in &small {
                    let mut trace = make();
                    triangle(
                        t.map(|p| line_point(p[0], p[1], [1.0; 3])),
                        0,
                        SCREEN,
                        &mut trace,
                    );
                    black_box(&trace);
                }
            })
        });
    }
    // One large triangle (about 45,000 pixels, under the step cap): most of its steps lie
    // outside the app's window, so this measures what a step costs without its variables.
    let large = [[100.5, 100.5], [400.5, 130.5], [220.5, 420.5]];
    g.bench_function("ours: double DDA, one large", |b| {
        let mut fb = Frame::new();
        b.iter(|| {
            triangle(
                large.map(|p| line_point(p[0], p[1], [1.0; 3])),
                0,
                SCREEN,
                &mut fb,
            );
            black_box(&fb.0);
        })
    });
    g.bench_function("ours: double DDA, one large, pixel by pixel", |b| {
        let mut fb = Walked(Frame::new());
        b.iter(|| {
            triangle(
                large.map(|p| line_point(p[0], p[1], [1.0; 3])),
                0,
                SCREEN,
                &mut fb,
            );
            black_box(&fb.0 .0);
        })
    });
    for (kind, make) in TRACES {
        g.bench_function(format!("ours: double DDA, one large traced{kind}"), |b| {
            b.iter(|| {
                let mut trace = make();
                triangle(
                    large.map(|p| line_point(p[0], p[1], [1.0; 3])),
                    0,
                    SCREEN,
                    &mut trace,
                );
                black_box(&trace);
            })
        });
    }
    g.bench_function("tiny-skia: fill_path, no anti-aliasing", |b| {
        let mut pixmap = tiny_skia::Pixmap::new(SIDE as u32, SIDE as u32).expect("a pixmap");
        let paint = tiny_skia::Paint {
            anti_alias: false,
            ..Default::default()
        };
        b.iter(|| {
            for t in &tris {
                let mut pb = tiny_skia::PathBuilder::new();
                pb.move_to(t[0][0] as f32 + 0.5, t[0][1] as f32 + 0.5);
                pb.line_to(t[1][0] as f32 + 0.5, t[1][1] as f32 + 0.5);
                pb.line_to(t[2][0] as f32 + 0.5, t[2][1] as f32 + 0.5);
                pb.close();
                if let Some(path) = pb.finish() {
                    pixmap.fill_path(
                        &path,
                        &paint,
                        tiny_skia::FillRule::Winding,
                        tiny_skia::Transform::identity(),
                        None,
                    );
                }
            }
            black_box(&pixmap);
        })
    });
    g.bench_function("imageproc: draw_polygon_mut", |b| {
        let mut img = GrayImage::new(SIDE as u32, SIDE as u32);
        b.iter(|| {
            for t in &tris {
                // imageproc takes whole-pixel corners (so it is not exact: see tests/peers.rs),
                // and refuses a polygon whose first and last points coincide.
                let pts: Vec<Point<i32>> = t
                    .iter()
                    .map(|p| Point::new(p[0].round() as i32, p[1].round() as i32))
                    .collect();
                if pts[0] != pts[2] {
                    draw_polygon_mut(&mut img, &pts, Luma([255]));
                }
            }
            black_box(&img);
        })
    });
    g.finish();
}

fn bench_rays(c: &mut Criterion) {
    let rays: Vec<Ray> = (0..1_000_000)
        .map(|k| Ray {
            origin: DVec3::new(u(k, 0, 4) * 4.0 - 2.0, u(k, 1, 4) * 4.0 - 2.0, -5.0),
            dir: DVec3::new(u(k, 2, 4) - 0.5, u(k, 3, 4) - 0.5, 1.0),
        })
        .collect();
    let mut g = c.benchmark_group("rays");
    g.bench_function("ours: 10^6 ray–sphere tests (Algorithm 2.1)", |b| {
        b.iter(|| {
            let mut hits = 0_u32;
            for ray in &rays {
                hits += u32::from(ray_sphere(*ray, DVec3::ZERO, 1.0, &mut ()).is_ok());
            }
            black_box(hits)
        })
    });
    g.bench_function("ours: 10^4 ray–sphere tests", |b| {
        b.iter(|| {
            let mut hits = 0_u32;
            for ray in &rays[..10_000] {
                hits += u32::from(ray_sphere(*ray, DVec3::ZERO, 1.0, &mut ()).is_ok());
            }
            black_box(hits)
        })
    });
    for (kind, make) in TRACES {
        g.bench_function(format!("ours: 10^4 ray–sphere tests traced{kind}"), |b| {
            b.iter(|| {
                for ray in &rays[..10_000] {
                    let mut t = make();
                    let _ = ray_sphere(*ray, DVec3::ZERO, 1.0, &mut t);
                    black_box(&t);
                }
            })
        });
    }
    let (scene, camera) = (demo_scene(), demo_camera());
    g.bench_function("ours: a 320×240 frame of the ray tracer (§2.6)", |b| {
        b.iter(|| black_box(render_frame(&scene, &camera, 320, 240, true)))
    });
    g.finish();
}

// The macro's function has no documentation of its own to give.
#[allow(missing_docs)]
mod group {
    use super::*;
    criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    targets = bench_lines, bench_circles, bench_triangles, bench_rays
    }
}

/// Criterion's mean estimate for `group/name`, in nanoseconds, from its report on disk.
fn mean_ns(group: &str, name: &str) -> Option<f64> {
    // Criterion turns the characters a path cannot hold into '_'.
    let dir: String = name
        .chars()
        .map(|c| if ":/\\?*\"<>|^".contains(c) { '_' } else { c })
        .collect();
    let root = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".to_owned());
    let path = format!("{root}/criterion/{group}/{dir}/new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let json: serde_json::Value = serde_json::from_str(&text).ok()?;
    json["mean"]["point_estimate"].as_f64()
}

/// The ratios the issue asks for: peer ÷ ours for speed, traced ÷ untraced for recording.
fn report() {
    let rows: &[(&str, &str, &str, &str)] = &[
        (
            "lines",
            "ours: DDA (Algorithm 1.1)",
            "imageproc: draw_line_segment_mut",
            "speed",
        ),
        (
            "lines",
            "ours: DDA (Algorithm 1.1)",
            "tiny-skia: hairline, no anti-aliasing",
            "speed",
        ),
        (
            "lines",
            "ours: integer DDA (§1.6.4)",
            "line_drawing: Midpoint",
            "speed",
        ),
        (
            "lines",
            "ours: integer DDA (§1.6.4)",
            "imageproc: draw_line_segment_mut",
            "speed",
        ),
        (
            "circles",
            "ours: midpoint circle (Algorithm 1.3)",
            "imageproc: draw_hollow_circle_mut",
            "speed",
        ),
        (
            "triangles",
            "ours: double DDA (Algorithm 1.2)",
            "tiny-skia: fill_path, no anti-aliasing",
            "speed",
        ),
        (
            "triangles",
            "ours: double DDA (Algorithm 1.2)",
            "imageproc: draw_polygon_mut",
            "speed",
        ),
        (
            "lines",
            "ours: DDA, first 200 lines",
            "ours: DDA, first 200 lines traced",
            "tracing",
        ),
        (
            "lines",
            "ours: DDA, first 200 lines",
            "ours: DDA, first 200 lines traced, app's window",
            "app",
        ),
        (
            "circles",
            "ours: midpoint circle, r = 1..100",
            "ours: midpoint circle, r = 1..100 traced",
            "tracing",
        ),
        (
            "circles",
            "ours: midpoint circle, r = 1..100",
            "ours: midpoint circle, r = 1..100 traced, app's window",
            "app",
        ),
        (
            "triangles",
            "ours: double DDA, 200 small",
            "ours: double DDA, 200 small traced",
            "tracing",
        ),
        (
            "triangles",
            "ours: double DDA, 200 small",
            "ours: double DDA, 200 small traced, app's window",
            "app",
        ),
        (
            "triangles",
            "ours: double DDA, one large",
            "ours: double DDA, one large traced",
            "tracing",
        ),
        (
            "triangles",
            "ours: double DDA, one large",
            "ours: double DDA, one large traced, app's window",
            "app",
        ),
        (
            "triangles",
            "ours: double DDA, 200 small, pixel by pixel",
            "ours: double DDA, 200 small traced",
            "tracing*",
        ),
        (
            "triangles",
            "ours: double DDA, 200 small, pixel by pixel",
            "ours: double DDA, 200 small traced, app's window",
            "app*",
        ),
        (
            "triangles",
            "ours: double DDA, one large, pixel by pixel",
            "ours: double DDA, one large traced",
            "tracing*",
        ),
        (
            "triangles",
            "ours: double DDA, one large, pixel by pixel",
            "ours: double DDA, one large traced, app's window",
            "app*",
        ),
        (
            "rays",
            "ours: 10^4 ray–sphere tests",
            "ours: 10^4 ray–sphere tests traced",
            "tracing",
        ),
        (
            "rays",
            "ours: 10^4 ray–sphere tests",
            "ours: 10^4 ray–sphere tests traced, app's window",
            "app",
        ),
    ];
    println!(
        "\nratios (speed: peer time ÷ our time, above 1 we are faster; tracing: traced ÷ untraced, every step's variables; app: traced ÷ untraced, as the app records; *: against the untraced run walking every span pixel by pixel)"
    );
    for (group, ours, other, kind) in rows {
        match (mean_ns(group, ours), mean_ns(group, other)) {
            (Some(a), Some(b)) => println!(
                "  {kind:8} {group:10} {:>8.2}  {other} ({:.2} ms) vs {ours} ({:.2} ms)",
                b / a,
                b / 1e6,
                a / 1e6
            ),
            _ => {
                println!("  {kind:8} {group:10}     (not measured in this run)  {other} vs {ours}")
            }
        }
    }
    if let Some(frame) = mean_ns("rays", "ours: a 320×240 frame of the ray tracer (§2.6)") {
        println!("  frame    rays       {:.2} ms for 320×240", frame / 1e6);
    }
}

fn main() {
    group::benches();
    Criterion::default().configure_from_args().final_summary();
    report();
}
