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

use criterion::measurement::WallTime;
use criterion::{criterion_group, BenchmarkGroup, Criterion};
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
/// the window around step 0, as after an input changes on the first step). Each with what its
/// benches' names end with, and its name in the report.
const TRACES: [(&str, &str, MakeTrace); 2] = [
    ("", "tracing", Trace::default),
    (", app's window", "app", app_window),
];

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

/// Steps are taken as the crate's fast path `()` takes them (not at all); pixels are stored.
impl Recorder for Frame {
    #[inline(always)]
    fn step(&mut self, line: u32, vars: impl FnOnce() -> Vec<Var>) {
        ().step(line, vars);
    }
    #[inline(always)]
    fn keeps_steps(&self) -> bool {
        ().keeps_steps()
    }
    #[inline(always)]
    fn records_steps(&self) -> bool {
        ().records_steps()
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
    fn step(&mut self, line: u32, vars: impl FnOnce() -> Vec<Var>) {
        self.0.step(line, vars);
    }
    #[inline(always)]
    fn keeps_steps(&self) -> bool {
        self.0.keeps_steps()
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

/// Line `[p, q]` in white, by the DDA (Algorithm 1.1).
fn dda<R: Recorder>([p, q]: &[[f64; 2]; 2], rec: &mut R) {
    let white = [1.0; 3];
    dda_line(
        line_point(p[0], p[1], white),
        line_point(q[0], q[1], white),
        SCREEN,
        rec,
    );
}

/// Triangle `t` filled white, by the double DDA (Algorithm 1.2).
fn fill<R: Recorder>(t: &[[f64; 2]; 3], rec: &mut R) {
    triangle(t.map(|p| line_point(p[0], p[1], [1.0; 3])), 0, SCREEN, rec);
}

/// The midpoint circle (Algorithm 1.3) of radius `r` about the framebuffer's middle.
fn ring<R: Recorder>(r: &i64, rec: &mut R) {
    circle(*r, (512, 512), Variant::Midpoint, SCREEN, rec);
}

/// The benches' group type.
type Group<'a> = BenchmarkGroup<'a, WallTime>;

/// Benches `name`: `draw` of every one of `items` into the one framebuffer `fb`, kept from
/// one iteration to the next.
fn untraced<T, R: Recorder>(
    g: &mut Group,
    name: &str,
    items: &[T],
    mut fb: R,
    draw: impl Fn(&T, &mut R),
) {
    g.bench_function(name, |b| {
        b.iter(|| {
            for item in items {
                draw(item, &mut fb);
            }
            black_box(&fb);
        })
    });
}

/// Benches `{name} traced{kind}` for each of the [`TRACES`]: `draw` of each of `items` into a
/// new trace of its own, as the app keeps one per run.
fn traced<T>(g: &mut Group, name: &str, items: &[T], draw: impl Fn(&T, &mut Trace)) {
    for (kind, _, make) in TRACES {
        g.bench_function(format!("{name} traced{kind}"), |b| {
            b.iter(|| {
                for item in items {
                    let mut t = make();
                    draw(item, &mut t);
                    black_box(&t);
                }
            })
        });
    }
}

/// A tiny-skia pixmap of the framebuffer's size, and a paint without anti-aliasing.
fn skia() -> (tiny_skia::Pixmap, tiny_skia::Paint<'static>) {
    let pixmap = tiny_skia::Pixmap::new(SIDE as u32, SIDE as u32).expect("a pixmap");
    let paint = tiny_skia::Paint {
        anti_alias: false,
        ..Default::default()
    };
    (pixmap, paint)
}

fn bench_lines(c: &mut Criterion) {
    let lines = lines();
    let mut g = c.benchmark_group("lines");
    let name = "ours: DDA (Algorithm 1.1)";
    untraced(&mut g, name, &lines, Frame::new(), dda);
    let round = |v: f64| (v + 0.5).floor() as i64;
    untraced(
        &mut g,
        "ours: integer DDA (§1.6.4)",
        &lines,
        Frame::new(),
        |[p, q], fb| {
            bresenham(
                (round(p[0]), round(p[1])),
                (round(q[0]), round(q[1])),
                Integer::Divide,
                SCREEN,
                fb,
            )
        },
    );
    let first = &lines[..200];
    untraced(
        &mut g,
        "ours: DDA, first 200 lines",
        first,
        Frame::new(),
        dda,
    );
    traced(&mut g, "ours: DDA, first 200 lines", first, dda);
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
        let (mut pixmap, paint) = skia();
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
    // A thousand circles, of radius 1 to 500 twice over.
    let radii: Vec<i64> = (1..=1000).map(|r| 1 + (r - 1) % 500).collect();
    let name = "ours: midpoint circle (Algorithm 1.3)";
    untraced(&mut g, name, &radii, Frame::new(), ring);
    let small = &radii[..100];
    let name = "ours: midpoint circle, r = 1..100";
    untraced(&mut g, name, small, Frame::new(), ring);
    traced(&mut g, name, small, ring);
    g.bench_function("imageproc: draw_hollow_circle_mut", |b| {
        let mut img = GrayImage::new(SIDE as u32, SIDE as u32);
        b.iter(|| {
            for &r in &radii {
                draw_hollow_circle_mut(&mut img, (512, 512), r as i32, Luma([255]));
            }
            black_box(&img);
        })
    });
    g.finish();
}

fn bench_triangles(c: &mut Criterion) {
    let tris = triangles();
    let mut g = c.benchmark_group("triangles");
    let name = "ours: double DDA (Algorithm 1.2)";
    untraced(&mut g, name, &tris, Frame::new(), fill);
    // Traced, small ones only: a large one runs into the trace's step cap.
    let small: Vec<[[f64; 2]; 3]> = tris.iter().skip(1).step_by(2).take(200).copied().collect();
    // One large triangle (about 45,000 pixels, under the step cap): most of its steps lie
    // outside the app's window, so this measures what a step costs without its variables.
    let large = [[[100.5, 100.5], [400.5, 130.5], [220.5, 420.5]]];
    for (name, some) in [
        ("ours: double DDA, 200 small", &small[..]),
        ("ours: double DDA, one large", &large[..]),
    ] {
        untraced(&mut g, name, some, Frame::new(), fill);
        let walked = format!("{name}, pixel by pixel");
        untraced(&mut g, &walked, some, Walked(Frame::new()), fill);
        traced(&mut g, name, some, fill);
    }
    g.bench_function("tiny-skia: fill_path, no anti-aliasing", |b| {
        let (mut pixmap, paint) = skia();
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
    let hits = |rays: &[Ray]| -> u32 {
        rays.iter()
            .map(|ray| u32::from(ray_sphere(*ray, DVec3::ZERO, 1.0, &mut ()).is_ok()))
            .sum()
    };
    let mut g = c.benchmark_group("rays");
    g.bench_function("ours: 10^6 ray–sphere tests (Algorithm 2.1)", |b| {
        b.iter(|| black_box(hits(&rays)))
    });
    let name = "ours: 10^4 ray–sphere tests";
    g.bench_function(name, |b| b.iter(|| black_box(hits(&rays[..10_000]))));
    traced(&mut g, name, &rays[..10_000], |ray, t| {
        let _ = ray_sphere(*ray, DVec3::ZERO, 1.0, t);
    });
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

/// Ours against the peers, for speed: the group, our bench, and the peers' benches.
const SPEED: [(&str, &str, &[&str]); 4] = [
    (
        "lines",
        "ours: DDA (Algorithm 1.1)",
        &[
            "imageproc: draw_line_segment_mut",
            "tiny-skia: hairline, no anti-aliasing",
        ],
    ),
    (
        "lines",
        "ours: integer DDA (§1.6.4)",
        &["line_drawing: Midpoint", "imageproc: draw_line_segment_mut"],
    ),
    (
        "circles",
        "ours: midpoint circle (Algorithm 1.3)",
        &["imageproc: draw_hollow_circle_mut"],
    ),
    (
        "triangles",
        "ours: double DDA (Algorithm 1.2)",
        &[
            "tiny-skia: fill_path, no anti-aliasing",
            "imageproc: draw_polygon_mut",
        ],
    ),
];

/// Traced against untraced, each way of [`TRACES`]: the group, the name the traced benches
/// start with (see [`traced`]), and whether the untraced bench they are set against is the
/// one that walks every span pixel by pixel (its name then ends ", pixel by pixel").
const TRACING: [(&str, &str, bool); 7] = [
    ("lines", "ours: DDA, first 200 lines", false),
    ("circles", "ours: midpoint circle, r = 1..100", false),
    ("triangles", "ours: double DDA, 200 small", false),
    ("triangles", "ours: double DDA, one large", false),
    ("triangles", "ours: double DDA, 200 small", true),
    ("triangles", "ours: double DDA, one large", true),
    ("rays", "ours: 10^4 ray–sphere tests", false),
];

/// The ratios the issue asks for: peer ÷ ours for speed, traced ÷ untraced for recording.
fn report() {
    let speed = SPEED.iter().flat_map(|&(group, ours, peers)| {
        peers
            .iter()
            .map(move |&peer| (group, ours.to_owned(), peer.to_owned(), "speed".to_owned()))
    });
    let tracing = TRACING.iter().flat_map(|&(group, name, walked)| {
        TRACES.iter().map(move |&(kind, label, _)| {
            let (untraced, mark) = if walked {
                (format!("{name}, pixel by pixel"), "*")
            } else {
                (name.to_owned(), "")
            };
            (
                group,
                untraced,
                format!("{name} traced{kind}"),
                format!("{label}{mark}"),
            )
        })
    });
    println!(
        "\nratios (speed: peer time ÷ our time, above 1 we are faster; tracing: traced ÷ untraced, every step's variables; app: traced ÷ untraced, as the app records; *: against the untraced run walking every span pixel by pixel)"
    );
    for (group, ours, other, kind) in speed.chain(tracing) {
        match (mean_ns(group, &ours), mean_ns(group, &other)) {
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
