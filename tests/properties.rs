//! Invariants of the DDA line and the grid walk on random segments (proptest).

mod common;
use common::{dda, dda_trace, walk, walk_trace};
use pixelstep::algo::dda_line::{dda_line, line_point};
use pixelstep::algo::grid_walk::grid_walk;
use pixelstep::algo::Screen;
use pixelstep::trace::{Fragment, Trace};
use proptest::prelude::*;
use std::collections::BTreeSet;

/// The stepping axis and the ends in stepping order, from the booklet's rule alone.
fn ordered(a: [f64; 2], b: [f64; 2]) -> (usize, [f64; 2], [f64; 2]) {
    let i = if (b[0] - a[0]).abs() > (b[1] - a[1]).abs() {
        0
    } else {
        1
    };
    if b[i] < a[i] {
        (i, b, a)
    } else {
        (i, a, b)
    }
}

/// A t-interval `{t : lo ≤ t ≤ hi}` with each end open or closed.
#[derive(Clone, Copy)]
struct Interval {
    lo: f64,
    lo_closed: bool,
    hi: f64,
    hi_closed: bool,
}

impl Interval {
    fn meet(self, o: Self) -> Self {
        let (lo, lo_closed) = match self.lo.partial_cmp(&o.lo) {
            Some(std::cmp::Ordering::Greater) => (self.lo, self.lo_closed),
            Some(std::cmp::Ordering::Less) => (o.lo, o.lo_closed),
            _ => (self.lo, self.lo_closed && o.lo_closed),
        };
        let (hi, hi_closed) = match self.hi.partial_cmp(&o.hi) {
            Some(std::cmp::Ordering::Less) => (self.hi, self.hi_closed),
            Some(std::cmp::Ordering::Greater) => (o.hi, o.hi_closed),
            _ => (self.hi, self.hi_closed && o.hi_closed),
        };
        Self {
            lo,
            lo_closed,
            hi,
            hi_closed,
        }
    }

    fn is_empty(self) -> bool {
        !(self.lo < self.hi || (self.lo == self.hi && self.lo_closed && self.hi_closed))
    }
}

/// The ts where `lo ≤ a + t·d < hi`.
fn slab(a: f64, d: f64, lo: f64, hi: f64) -> Interval {
    let all = Interval {
        lo: f64::NEG_INFINITY,
        lo_closed: true,
        hi: f64::INFINITY,
        hi_closed: true,
    };
    if d == 0.0 {
        return if lo <= a && a < hi {
            all
        } else {
            Interval {
                lo: 1.0,
                lo_closed: false,
                hi: 0.0,
                hi_closed: false,
            }
        };
    }
    let (t_lo, t_hi) = ((lo - a) / d, (hi - a) / d);
    if d > 0.0 {
        Interval {
            lo: t_lo,
            lo_closed: true,
            hi: t_hi,
            hi_closed: false,
        }
    } else {
        Interval {
            lo: t_hi,
            lo_closed: false,
            hi: t_lo,
            hi_closed: true,
        }
    }
}

/// Brute force: every on-screen pixel whose half-open square holds a point of the half-open
/// segment `[p1, p2)` (p2 the larger-i end), tested square by square.
fn oracle(a: [f64; 2], b: [f64; 2], screen: Screen) -> BTreeSet<(i64, i64)> {
    let (_, p1, p2) = ordered(a, b);
    let d = [p2[0] - p1[0], p2[1] - p1[1]];
    let mut out = BTreeSet::new();
    if d == [0.0, 0.0] {
        return out;
    }
    let along = Interval {
        lo: 0.0,
        lo_closed: true,
        hi: 1.0,
        hi_closed: false,
    };
    for y in 0..screen.height {
        for x in 0..screen.width {
            let sx = slab(p1[0], d[0], x as f64 - 0.5, x as f64 + 0.5);
            let sy = slab(p1[1], d[1], y as f64 - 0.5, y as f64 + 0.5);
            if !along.meet(sx).meet(sy).is_empty() {
                out.insert((x, y));
            }
        }
    }
    out
}

fn coord() -> impl Strategy<Value = f64> {
    -6.0..38.0_f64
}

fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e30),
        Just(-1e30),
        Just(1e300),
        Just(-1e300),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE / 4.0),
        Just(0.0),
        -1e6..1e6_f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn dda_writes_one_pixel_per_whole_i_within_half_a_pixel(
        ax in 0.0..1000.0_f64, ay in 0.0..1000.0_f64, bx in 0.0..1000.0_f64, by in 0.0..1000.0_f64,
    ) {
        let screen = Screen::new(1024, 1024);
        let (a, b) = ([ax, ay], [bx, by]);
        let (i, p1, p2) = ordered(a, b);
        let j = 1 - i;
        let px = dda(a, b, screen);
        let expected_is: Vec<i64> = ((p1[i].ceil() as i64)..)
            .take_while(|&k| (k as f64) < p2[i])
            .collect();
        let got_is: Vec<i64> = px.iter().map(|&(x, y)| if i == 0 { x } else { y }).collect();
        prop_assert_eq!(got_is, expected_is);
        let slope = (p2[j] - p1[j]) / (p2[i] - p1[i]);
        for &(x, y) in &px {
            let (pi, pj) = if i == 0 { (x, y) } else { (y, x) };
            let ideal = p1[j] + (pi as f64 - p1[i]) * slope;
            // Within half a pixel along j; f64 rounding matters only at exact ties.
            prop_assert!((pj as f64 - ideal).abs() <= 0.5 + 1e-9 * ideal.abs().max(1.0),
                "pixel ({x}, {y}) vs ideal {ideal}");
        }
    }

    #[test]
    fn grid_walk_is_exactly_the_pixels_the_segment_passes_through(
        ax in coord(), ay in coord(), bx in coord(), by in coord(),
    ) {
        let screen = Screen::new(32, 32);
        let (a, b) = ([ax, ay], [bx, by]);
        let px = walk(a, b, screen);
        let set: BTreeSet<(i64, i64)> = px.iter().copied().collect();
        prop_assert_eq!(set.len(), px.len(), "a pixel written twice");
        prop_assert_eq!(set, oracle(a, b, screen));
    }

    #[test]
    fn grid_walk_contains_every_dda_pixel(
        ax in coord(), ay in coord(), bx in coord(), by in coord(),
    ) {
        let screen = Screen::new(32, 32);
        let walked: BTreeSet<(i64, i64)> = walk([ax, ay], [bx, by], screen).into_iter().collect();
        for p in dda([ax, ay], [bx, by], screen) {
            prop_assert!(walked.contains(&p), "{p:?}");
        }
    }

    #[test]
    fn traced_and_untraced_runs_write_the_same_pixels(
        ax in coord(), ay in coord(), bx in coord(), by in coord(),
    ) {
        let screen = Screen::new(32, 32);
        let (a, b) = ([ax, ay], [bx, by]);
        let pa = line_point(a[0], a[1], [1.0, 0.0, 0.0]);
        let pb = line_point(b[0], b[1], [0.0, 1.0, 0.5]);
        let mut plain: Vec<Fragment> = Vec::new();
        let mut traced = Trace::default();
        dda_line(pa, pb, screen, &mut plain);
        dda_line(pa, pb, screen, &mut traced);
        prop_assert_eq!(&plain, &traced.pixels);
        let mut plain: Vec<Fragment> = Vec::new();
        let mut traced = Trace::default();
        grid_walk(pa, pb, screen, &mut plain);
        grid_walk(pa, pb, screen, &mut traced);
        prop_assert_eq!(&plain, &traced.pixels);
        // The no-op recorder runs the same code without keeping anything.
        dda_line(pa, pb, screen, &mut ());
    }

    #[test]
    fn wild_inputs_never_panic_and_stay_bounded(
        ax in wild(), ay in wild(), bx in wild(), by in wild(),
    ) {
        let screen = Screen::new(16, 16);
        for t in [dda_trace([ax, ay], [bx, by], screen), walk_trace([ax, ay], [bx, by], screen)] {
            prop_assert!(!t.capped);
            // Setup is at most 12 steps, then at most 7 per column (lines 14–21) of 16 columns.
            prop_assert!(t.len() <= 12 + 7 * 17, "{} steps", t.len());
            prop_assert!(t.pixels.len() <= 2 * 17);
            for f in &t.pixels {
                prop_assert!(screen.contains(f.x, f.y));
                prop_assert!(f.rgba.iter().all(|c| (0.0..=1.0).contains(c)));
            }
        }
    }
}

#[test]
fn a_small_step_cap_stops_the_run_and_says_so() {
    let mut t = Trace::with_cap(10);
    dda_line(
        line_point(0.0, 0.0, [0.0; 3]),
        line_point(30.0, 3.0, [0.0; 3]),
        Screen::new(32, 32),
        &mut t,
    );
    assert!(t.capped);
    assert_eq!(t.len(), 10);
}

/// The cast-based floor agrees with `f64::floor` everywhere, NaN and the infinities included.
#[test]
fn the_fast_floor_is_floor() {
    use pixelstep::algo::floor;
    let edge = [
        0.0,
        -0.0,
        0.5,
        -0.5,
        1.0,
        -1.0,
        0.999_999_999_999_999_9,
        -1e-300,
        2.5,
        -2.5,
        4_503_599_627_370_495.5,
        -4_503_599_627_370_495.5,
        4_503_599_627_370_496.0,
        1e300,
        -1e300,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        9.2e18,
        -9.3e18,
    ];
    for v in edge {
        assert_eq!(floor(v), v.floor(), "{v}");
    }
    assert!(floor(f64::NAN).is_nan());
    let mut s = 0x1234_5678_u64;
    for _ in 0..200_000 {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        let v = f64::from_bits(s);
        if v.is_nan() {
            continue;
        }
        assert_eq!(floor(v), v.floor(), "{v}");
        let w = (s % 2_000_001) as f64 / 1000.0 - 1000.0;
        assert_eq!(floor(w), w.floor(), "{w}");
    }
}
