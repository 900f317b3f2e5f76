//! Fuzzing: every core algorithm on arbitrary inputs (NaN, ±∞, subnormals, ±1e300, the
//! largest and smallest whole numbers, coincident and collinear points, zero radii and
//! zero-length rays), and every lesson through what a user can reach (any text for any
//! input, drags to any point, practice seeds). Nothing may panic; every run ends (each trace
//! is bounded by its cap, and the untraced run, which has no cap, must end too); a trace stays
//! within its cap, its pixel counts only grow and its pixels are on the screen; and the traced
//! run writes exactly the pixels of the untraced one.
//!
//! `cargo test --test fuzz` runs a smoke version (a few thousand inputs per algorithm). The
//! long run, once per change to an algorithm:
//!
//! ```text
//! PIXELSTEP_FUZZ=1000000 cargo test --release --test fuzz -- --nocapture
//! ```
//!
//! runs that many inputs per core algorithm (and a hundredth as many per lesson, whose runs are
//! larger) and prints the counts.

mod common;

use common::Gen;
use glam::DVec3;
use pixelstep::algo::bresenham::{bresenham, Variant as Integer};
use pixelstep::algo::circle::{circle_read, Variant as CircleVariant};
use pixelstep::algo::dda_line::{dda_line, dda_line_with, line_point, Clip};
use pixelstep::algo::forward_diff::{forward_diff, Cubic};
use pixelstep::algo::grid_walk::grid_walk;
use pixelstep::algo::implicit::{implicit_curve, Curve};
use pixelstep::algo::perspective::perspective_line;
use pixelstep::algo::polygon::polygon_fill;
use pixelstep::algo::pvec::PVec;
use pixelstep::algo::rays::{ray_aabb_read, ray_plane, ray_sphere_read, Ray};
use pixelstep::algo::refract::refract_read;
use pixelstep::algo::triangle::triangle;
use pixelstep::algo::{aa_line::aa_line, Reading, Screen};
use pixelstep::lessons;
use pixelstep::trace::{Fragment, Trace};

/// Inputs per core algorithm: `PIXELSTEP_FUZZ`, or a smoke count.
fn count() -> u64 {
    std::env::var("PIXELSTEP_FUZZ")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000)
}

/// The fuzz's own inputs, drawn from the shared seeded generator.
impl Gen {
    /// A real number: most often an ordinary one near the screen, often a nasty one.
    fn real(&mut self) -> f64 {
        const NASTY: [f64; 16] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            5e-324,
            -1e-310,
            f64::MIN_POSITIVE,
            1e300,
            -1e300,
            f64::MAX,
            f64::MIN,
            0.5,
            -0.5,
            1e15 + 0.5,
            9.007_199_254_740_993e15,
        ];
        match self.below(10) {
            0..=1 => NASTY[self.below(NASTY.len() as u64) as usize],
            2 => (self.unit() - 0.5) * 2e6,
            3 => (self.below(64) as f64) - 8.0,
            _ => (self.unit() - 0.25) * 48.0,
        }
    }

    /// A whole number: ordinary, or one of the extremes.
    fn int(&mut self) -> i64 {
        match self.below(8) {
            0 => [i64::MIN, i64::MAX, i64::MIN + 1, -1, 0, 1 << 40][self.below(6) as usize],
            1 => (self.next() as i64) >> self.below(63),
            _ => self.below(80) as i64 - 16,
        }
    }

    /// A small screen, now and then a degenerate or oversized one.
    fn screen(&mut self) -> Screen {
        match self.below(12) {
            0 => Screen::new(self.int(), self.int()),
            _ => Screen::new(1 + self.below(40) as i64, 1 + self.below(40) as i64),
        }
    }

    /// A 3-vector: one of the real numbers above per component, now and then zero.
    fn vec3(&mut self) -> DVec3 {
        if self.below(16) == 0 {
            DVec3::ZERO
        } else {
            DVec3::new(self.real(), self.real(), self.real())
        }
    }

    /// `n` real numbers, some repeating earlier ones (coincident and collinear points).
    fn reals<const N: usize>(&mut self) -> [f64; N] {
        let mut out = [0.0; N];
        for k in 0..N {
            out[k] = if k > 0 && self.below(6) == 0 {
                out[self.below(k as u64) as usize]
            } else {
                self.real()
            };
        }
        out
    }
}

/// The checks every traced run must pass, against the untraced run's pixels.
fn check(what: &str, case: u64, screen: Screen, trace: &Trace, untraced: &[Fragment]) {
    assert!(
        trace.len() <= trace.step_cap,
        "{what} #{case}: {} steps",
        trace.len()
    );
    let mut before = 0;
    for (k, s) in trace.steps.iter().enumerate() {
        assert!(
            s.pixels() >= before && s.pixels() <= trace.pixels.len(),
            "{what} #{case}: step {k} counts {} pixels",
            s.pixels()
        );
        before = s.pixels();
    }
    for f in &trace.pixels {
        assert!(
            (0..screen.width).contains(&f.x) && (0..screen.height).contains(&f.y),
            "{what} #{case}: pixel ({}, {}) off the {}×{} screen",
            f.x,
            f.y,
            screen.width,
            screen.height
        );
    }
    if !trace.capped {
        // NaN colours compare unequal: compare their bits.
        let bits = |p: &[Fragment]| -> Vec<(i64, i64, [u64; 4])> {
            p.iter()
                .map(|f| (f.x, f.y, f.rgba.map(f64::to_bits)))
                .collect()
        };
        assert_eq!(
            bits(&trace.pixels),
            bits(untraced),
            "{what} #{case}: traced and untraced pixels differ"
        );
    }
}

/// Runs `algo` on `n` generated inputs traced (with a step cap of 2,000, so that a long run
/// is also a capped one) and untraced, and checks each; returns the count.
fn fuzz<I: std::fmt::Debug>(
    what: &str,
    seed: u64,
    n: u64,
    make: impl Fn(&mut Gen) -> I,
    run: impl Fn(&I, Screen, &mut Trace, &mut Vec<Fragment>),
) -> u64 {
    let mut g = Gen(seed);
    let started = std::time::Instant::now();
    for case in 0..n {
        let screen = g.screen();
        let input = make(&mut g);
        let mut trace = Trace::with_cap(2_000);
        let mut untraced = Vec::new();
        let done = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run(&input, screen, &mut trace, &mut untraced);
        }));
        assert!(
            done.is_ok(),
            "{what} #{case} panicked on {input:?} ({}×{})",
            screen.width,
            screen.height
        );
        check(what, case, screen, &trace, &untraced);
    }
    // For the record only: tests never assert on time.
    println!(
        "  {what}: {n} inputs in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    n
}

/// Capped runs seen so far (see [`both`]).
static CAPPED: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Runs `f` with the recorder as traced and as untraced; what `f` returns (a ray test's
/// outcome) is not looked at here. The untraced twin of a capped run is long by design (the
/// naive clip makes up to 10^6 fragments and throws them away) and there is nothing to compare
/// it with: it runs for one capped input in a hundred, to show it ends.
macro_rules! both {
    ($trace:expr, $untraced:expr, |$rec:ident| $body:expr) => {{
        {
            let $rec = &mut *$trace;
            let _ = $body;
        }
        let sample = || CAPPED.fetch_add(1, std::sync::atomic::Ordering::Relaxed) % 100 == 0;
        if !$trace.capped || sample() {
            let $rec = &mut *$untraced;
            let _ = $body;
        }
    }};
}

fn rgb(g: &mut Gen) -> [f64; 3] {
    if g.below(8) == 0 {
        [g.real(), g.real(), g.real()]
    } else {
        [g.unit(), g.unit(), g.unit()]
    }
}

#[test]
fn lines_never_panic_and_trace_as_they_draw() {
    let n = count();
    type Ends = ([f64; 4], [f64; 3], [f64; 3]);
    let ends = |g: &mut Gen| -> Ends { (g.reals::<4>(), rgb(g), rgb(g)) };
    let pts = |(p, c0, c1): &Ends| (line_point(p[0], p[1], *c0), line_point(p[2], p[3], *c1));
    let mut total = 0;
    total += fuzz("dda_line", 1, n, ends, |e, s, t, u| {
        let (a, b) = pts(e);
        both!(t, u, |r| dda_line(a, b, s, r));
    });
    total += fuzz("dda_line naive", 2, n, ends, |e, s, t, u| {
        let (a, b) = pts(e);
        both!(t, u, |r| dda_line_with(a, b, s, Clip::Naive, r));
    });
    total += fuzz("grid_walk", 3, n, ends, |e, s, t, u| {
        let (a, b) = pts(e);
        both!(t, u, |r| grid_walk(a, b, s, r));
    });
    total += fuzz("aa_line", 4, n, ends, |e, s, t, u| {
        let (a, b) = pts(e);
        both!(t, u, |r| aa_line(a, b, s, r));
    });
    total += fuzz(
        "perspective_line",
        5,
        n,
        |g| (g.reals::<6>(), g.reals::<6>()),
        |(a, b), s, t, u| {
            let (a, b) = (PVec(*a), PVec(*b));
            both!(t, u, |r| perspective_line(a, b, s, r));
        },
    );
    for (k, variant) in [Integer::Divide, Integer::NoDivide].into_iter().enumerate() {
        total += fuzz(
            "bresenham",
            6 + k as u64,
            n,
            |g| ((g.int(), g.int()), (g.int(), g.int())),
            |(a, b), s, t, u| both!(t, u, |r| bresenham(*a, *b, variant, s, r)),
        );
    }
    println!("lines: {total} inputs");
}

#[test]
fn curves_never_panic_and_trace_as_they_draw() {
    let n = count();
    let mut total = 0;
    for (k, (variant, reading)) in [
        (CircleVariant::Midpoint, Reading::Corrected),
        (CircleVariant::Midpoint, Reading::Printed),
        (CircleVariant::Interior, Reading::Corrected),
        (CircleVariant::Interior, Reading::Printed),
    ]
    .into_iter()
    .enumerate()
    {
        total += fuzz(
            "circle",
            10 + k as u64,
            n,
            |g| (g.int(), (g.int(), g.int())),
            |(radius, centre), s, t, u| {
                both!(t, u, |r| circle_read(
                    *radius, *centre, variant, reading, s, r
                ))
            },
        );
    }
    total += fuzz(
        "implicit_curve",
        14,
        n,
        |g| {
            let curve = match g.below(4) {
                0 => Curve::Circle { r: g.int() },
                1 => Curve::Ellipse {
                    a: g.int(),
                    b: g.int(),
                },
                2 => Curve::Squircle { r: g.int() },
                _ => Curve::Cassini {
                    a: g.int(),
                    c: g.int(),
                },
            };
            (curve, (g.int(), g.int()))
        },
        |(curve, centre), s, t, u| both!(t, u, |r| implicit_curve(*curve, *centre, s, r)),
    );
    total += fuzz(
        "forward_diff",
        15,
        n,
        |g| (g.reals::<4>(), g.int(), g.int()),
        |(c, xs, xe), s, t, u| {
            let cubic = Cubic {
                a: c[0],
                b: c[1],
                c: c[2],
                d: c[3],
            };
            both!(t, u, |r| forward_diff(cubic, *xs, *xe, s, r))
        },
    );
    println!("curves: {total} inputs");
}

#[test]
fn fills_never_panic_and_trace_as_they_draw() {
    let n = count();
    let mut total = 0;
    total += fuzz(
        "triangle",
        20,
        n,
        |g| (g.reals::<6>(), rgb(g)),
        |(p, c), s, t, u| {
            let corners = [
                line_point(p[0], p[1], *c),
                line_point(p[2], p[3], *c),
                line_point(p[4], p[5], *c),
            ];
            both!(t, u, |r| triangle(corners, 0, s, r))
        },
    );
    total += fuzz(
        "polygon_fill",
        21,
        n,
        |g| {
            let k = g.below(9) as usize;
            let mut pts: Vec<[f64; 2]> = Vec::new();
            for _ in 0..k {
                let p = if !pts.is_empty() && g.below(5) == 0 {
                    pts[g.below(pts.len() as u64) as usize]
                } else {
                    [g.real(), g.real()]
                };
                pts.push(p);
            }
            pts
        },
        |pts, s, t, u| both!(t, u, |r| polygon_fill(pts, s, r)),
    );
    println!("fills: {total} inputs");
}

#[test]
fn ray_tests_never_panic() {
    let n = count();
    let ray = |g: &mut Gen| Ray {
        origin: g.vec3(),
        dir: g.vec3(),
    };
    let mut total = 0;
    total += fuzz(
        "ray_plane",
        30,
        n,
        |g| (ray(g), g.vec3(), g.vec3()),
        |(ray, p, normal), _, t, u| both!(t, u, |r| ray_plane(*ray, *p, *normal, r)),
    );
    for (k, reading) in [Reading::Corrected, Reading::Printed]
        .into_iter()
        .enumerate()
    {
        total += fuzz(
            "ray_sphere",
            31 + k as u64,
            n,
            |g| (ray(g), g.vec3(), g.real()),
            |(ray, c, radius), _, t, u| {
                both!(t, u, |r| ray_sphere_read(*ray, *c, *radius, reading, r))
            },
        );
        total += fuzz(
            "ray_aabb",
            33 + k as u64,
            n,
            |g| (ray(g), g.vec3(), g.vec3()),
            |(ray, lo, hi), _, t, u| both!(t, u, |r| ray_aabb_read(*ray, *lo, *hi, reading, r)),
        );
        total += fuzz(
            "refract",
            35 + k as u64,
            n,
            |g| (g.vec3(), g.vec3(), g.real(), g.real()),
            |(e, normal, n1, n2), _, t, u| {
                both!(t, u, |r| refract_read(*e, *normal, *n1, *n2, reading, r))
            },
        );
    }
    println!("rays: {total} inputs");
}

/// Text a user might type (or a link might carry) for any input.
fn text(g: &mut Gen) -> String {
    const WORDS: [&str; 18] = [
        "",
        " ",
        "NaN",
        "inf",
        "-inf",
        "1e300",
        "-1e300",
        "5e-324",
        "-0",
        "9223372036854775807",
        "-9223372036854775808",
        "99999999999999999999",
        "0x10",
        "1,2",
        "1,2;3,4;5",
        "é",
        "1;;;;",
        "0,0,0",
    ];
    match g.below(4) {
        0 => WORDS[g.below(WORDS.len() as u64) as usize].to_owned(),
        1 => format!("{}", g.real()),
        2 => format!("{}", g.int()),
        _ => (0..g.below(6))
            .map(|_| format!("{},{}", g.real(), g.real()))
            .collect::<Vec<_>>()
            .join(";"),
    }
}

#[test]
fn every_lesson_survives_any_input_a_user_can_give() {
    let n = (count() / 100).max(30);
    let mut total = 0;
    for (k, lesson) in lessons::all().into_iter().enumerate() {
        let id = lesson.id();
        let mut g = Gen(100 + k as u64);
        for case in 0..n {
            let mut l = lessons::by_id(id).expect("registered");
            let done = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                let mut what = Vec::new();
                if g.below(4) == 0 {
                    let seed = g.next() as u32;
                    l.practise(seed);
                    what.push(format!("practice {seed}"));
                }
                // Keep screens small, so that the heavy lessons stay quick.
                let _ = l.set_param("width", &(1 + g.below(48)).to_string());
                let _ = l.set_param("height", &(1 + g.below(48)).to_string());
                for _ in 0..g.below(4) {
                    let params = l.params();
                    if params.is_empty() {
                        break;
                    }
                    let p = &params[g.below(params.len() as u64) as usize];
                    let v = text(&mut g);
                    let said = l.set_param(p.name, &v);
                    what.push(format!("{}={v:?} → {said:?}", p.name));
                    if let Err(e) = said {
                        assert!(!e.trim().is_empty(), "{id}: an empty message");
                    }
                }
                for _ in 0..g.below(3) {
                    let handles = l.handles().len();
                    if handles == 0 {
                        break;
                    }
                    let h = g.below(handles as u64) as usize;
                    let to = [g.real(), g.real()];
                    l.drag(h, to);
                    what.push(format!("drag {h} to {to:?}"));
                }
                let trace = l.trace();
                let s = l.screen();
                assert!(trace.len() <= trace.step_cap, "{id}: {what:?}");
                assert!(!trace.is_empty(), "{id}: no steps after {what:?}");
                for f in &trace.pixels {
                    assert!(
                        (0..s.width).contains(&f.x) && (0..s.height).contains(&f.y),
                        "{id}: pixel ({}, {}) off screen after {what:?}",
                        f.x,
                        f.y
                    );
                }
                // Whatever was typed, the inputs read back and are taken again.
                for p in l.params() {
                    let again = p.value.to_text();
                    let mut fresh = lessons::by_id(id).expect("registered");
                    let _ = fresh.set_param("width", "48");
                    let _ = fresh.set_param("height", "48");
                    let _ = fresh.set_param(p.name, &again);
                }
                if let Some(last) = trace.steps.last() {
                    let _ = l.marks(last);
                }
            }));
            assert!(done.is_ok(), "{id} #{case} panicked (see above)");
            total += 1;
        }
    }
    println!("lessons: {total} input sets");
}
