//! Helpers shared by the integration tests.
#![allow(dead_code)]

use pixelstep::algo::dda_line::{dda_line, line_point, LinePoint};
use pixelstep::algo::grid_walk::grid_walk;
use pixelstep::algo::Screen;
use pixelstep::lessons::Lesson;
use pixelstep::trace::{Fragment, Recorder, Trace};

/// A screen big enough that the golden cases are never clipped.
pub const BIG: Screen = Screen {
    width: 64,
    height: 64,
};

const GREY: [f64; 3] = [0.5, 0.5, 0.5];

/// A line algorithm (the DDA, the grid walk, the anti-aliased line) for one recorder.
pub type LineAlgorithm<R> = fn(LinePoint, LinePoint, Screen, &mut R);

/// What `line` records for the grey line `a → b` into a new recorder: a `Vec<Fragment>`
/// (untraced, the pixels in order) or a full [`Trace`].
pub fn run_line<R: Recorder + Default>(
    line: LineAlgorithm<R>,
    a: [f64; 2],
    b: [f64; 2],
    screen: Screen,
) -> R {
    let mut rec = R::default();
    line(
        line_point(a[0], a[1], GREY),
        line_point(b[0], b[1], GREY),
        screen,
        &mut rec,
    );
    rec
}

/// The positions of `pixels`, in order.
fn positions(pixels: &[Fragment]) -> Vec<(i64, i64)> {
    pixels.iter().map(|f| (f.x, f.y)).collect()
}

/// The pixels the DDA writes for `a → b`, untraced, in order.
pub fn dda(a: [f64; 2], b: [f64; 2], screen: Screen) -> Vec<(i64, i64)> {
    positions(&run_line::<Vec<Fragment>>(dda_line, a, b, screen))
}

/// The pixels the grid walk writes for `a → b`, untraced, in order.
pub fn walk(a: [f64; 2], b: [f64; 2], screen: Screen) -> Vec<(i64, i64)> {
    positions(&run_line::<Vec<Fragment>>(grid_walk, a, b, screen))
}

/// The DDA's full trace for `a → b`.
pub fn dda_trace(a: [f64; 2], b: [f64; 2], screen: Screen) -> Trace {
    run_line(dda_line, a, b, screen)
}

/// The grid walk's full trace for `a → b`.
pub fn walk_trace(a: [f64; 2], b: [f64; 2], screen: Screen) -> Trace {
    run_line(grid_walk, a, b, screen)
}

/// Sets each of `inputs`, `name=text` pairs apart by spaces as the command line's `--set`
/// takes them, on `lesson` in turn; each must be accepted.
pub fn set_inputs<L: Lesson + ?Sized>(lesson: &mut L, inputs: &str) {
    for pair in inputs.split_whitespace() {
        let (name, text) = pair.split_once('=').expect("name=text");
        if let Err(e) = lesson.set_param(name, text) {
            panic!("{name} = {text}: {e}");
        }
    }
}

/// SplitMix64: a small, fast, seedable generator (the same seed gives the same inputs), for
/// the tests that draw many random inputs. A test adds the draws it needs in its own `impl`.
pub struct Gen(pub u64);

impl Gen {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A whole number in `0..n` (0 for `n = 0`).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n.max(1)
    }
}
