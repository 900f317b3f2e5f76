//! The untraced triangle fill hands whole spans to the recorder ([`Recorder::plot_span`])
//! instead of walking lines 14–16 pixel by pixel. These tests prove the two give the same
//! fragments, bit for bit and in the same order, on many random triangles with colour
//! gradients, constant colours and colours out of range or not finite: for the default
//! `plot_span` (a `Vec<Fragment>`), for a recorder that fills a row at once when its colour
//! is constant (as the bench's framebuffer does), and for `triangle::fragments`.

mod common;

use common::Gen;
use pixelstep::algo::dda_line::{fragment, line_point, LinePoint};
use pixelstep::algo::triangle::{fragments, triangle};
use pixelstep::algo::Screen;
use pixelstep::trace::{walk_span, Fragment, Recorder, Trace, Var};

/// The listing's pixel-by-pixel walk, untraced: keeps no variables, but does not promise to
/// ignore steps either, so the fill walks every span.
#[derive(Default)]
struct Walk(Vec<Fragment>);

impl Recorder for Walk {
    fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}

    fn keeps_steps(&self) -> bool {
        false
    }

    fn plot(&mut self, fragment: Fragment) {
        self.0.push(fragment);
    }
}

/// A framebuffer of every pixel's colour bits (the last written wins), `walk` deciding whether
/// the fill may hand it spans; with spans, a span of one colour is written as one row fill.
struct Grid {
    screen: Screen,
    cells: Vec<Option<[u64; 4]>>,
    spans: bool,
    filled: usize,
    walked: usize,
}

impl Grid {
    fn new(screen: Screen, spans: bool) -> Self {
        Self {
            screen,
            cells: vec![None; (screen.width * screen.height) as usize],
            spans,
            filled: 0,
            walked: 0,
        }
    }

    fn index(&self, x: i64, y: i64) -> usize {
        (y * self.screen.width + x) as usize
    }
}

impl Recorder for Grid {
    fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}

    fn keeps_steps(&self) -> bool {
        false
    }

    fn records_steps(&self) -> bool {
        !self.spans
    }

    fn plot(&mut self, f: Fragment) {
        let k = self.index(f.x, f.y);
        self.cells[k] = Some(f.rgba.map(f64::to_bits));
    }

    fn plot_span(&mut self, y: i64, x0: i64, x1: i64, q0: &LinePoint, dp: &LinePoint) {
        if dp.0[2..] == [0.0; 3] {
            self.filled += 1;
            let bits = fragment(x0, y, q0).rgba.map(f64::to_bits);
            let (a, b) = (self.index(x0, y), self.index(x1, y));
            self.cells[a..b].fill(Some(bits));
        } else {
            self.walked += 1;
            walk_span(self, y, x0, x1, q0, dp);
        }
    }
}

/// The triangles of this test, drawn from the shared seeded generator (the same triangles
/// every run).
impl Gen {
    /// A coordinate: mostly near and on the screen, on a half-pixel lattice now and then (so
    /// that edges pass through pixel centres), sometimes far away or not finite.
    fn coordinate(&mut self) -> f64 {
        match self.below(16) {
            0 => [f64::NAN, f64::INFINITY, -1e300, 1e300, 1e15 + 0.5][self.below(5) as usize],
            1..=4 => (self.below(120) as f64) / 2.0 - 10.0,
            _ => self.unit() * 70.0 - 10.0,
        }
    }

    /// A colour: random per vertex (a gradient), or one for all three, sometimes out of range
    /// or not finite.
    fn colour(&mut self) -> [f64; 3] {
        match self.below(8) {
            0 => [f64::NAN, f64::INFINITY, -0.0].map(|v| if self.below(2) == 0 { v } else { 0.5 }),
            1 => [self.unit() * 4.0 - 2.0, self.unit(), -self.unit()],
            _ => [self.unit(), self.unit(), self.unit()],
        }
    }

    fn triangle(&mut self) -> [LinePoint; 3] {
        let constant = self.below(3) == 0;
        let c = self.colour();
        std::array::from_fn(|_| {
            let (x, y) = (self.coordinate(), self.coordinate());
            line_point(x, y, if constant { c } else { self.colour() })
        })
    }
}

fn bits(f: &[Fragment]) -> Vec<(i64, i64, [u64; 4])> {
    f.iter()
        .map(|f| (f.x, f.y, f.rgba.map(f64::to_bits)))
        .collect()
}

#[test]
fn spans_write_the_fragments_of_the_pixel_by_pixel_walk() {
    let mut g = Gen(42);
    let (mut pixels, mut filled, mut walked) = (0, 0, 0);
    for case in 0..20_000 {
        let screen = Screen::new(1 + g.below(48) as i64, 1 + g.below(48) as i64);
        let p = g.triangle();

        let mut walk = Walk::default();
        triangle(p, 0, screen, &mut walk);
        let mut spans: Vec<Fragment> = Vec::new();
        triangle(p, 0, screen, &mut spans);
        assert_eq!(bits(&spans), bits(&walk.0), "#{case}: {p:?} on {screen:?}");
        pixels += spans.len();

        // The traced run walks every pixel through its steps.
        let mut trace = Trace::default();
        triangle(p, 0, screen, &mut trace);
        assert!(!trace.capped);
        assert_eq!(bits(&trace.pixels), bits(&spans), "#{case}: traced");

        // Row fills where the colour is constant: the same picture.
        let mut by_pixel = Grid::new(screen, false);
        triangle(p, 0, screen, &mut by_pixel);
        let mut by_span = Grid::new(screen, true);
        triangle(p, 0, screen, &mut by_span);
        assert_eq!(by_pixel.filled + by_pixel.walked, 0);
        assert!(
            by_span.cells == by_pixel.cells,
            "#{case}: {p:?} on {screen:?}"
        );
        filled += by_span.filled;
        walked += by_span.walked;

        // `fragments` hands its spans to a list, with each pixel's whole vector.
        let listed: Vec<Fragment> = fragments(p, screen)
            .iter()
            .map(|(x, y, q)| fragment(*x, *y, q))
            .collect();
        assert_eq!(bits(&listed), bits(&walk.0), "#{case}: fragments");
    }
    // Both kinds of span, and plenty of pixels, were seen.
    assert!(pixels > 1_000_000 && filled > 10_000 && walked > 10_000);
}
