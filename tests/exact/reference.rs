//! The exact reference of the four rules (see `main.rs`): rationals with `i128` numerator and
//! denominator, and the rules written from their statements alone, apart from the app's code.

use pixelstep::algo::Screen;
use std::cmp::Ordering;
use std::collections::BTreeSet;
use std::ops::{Add, Div, Mul, Neg, Sub};

// ---------------------------------------------------------------------------------------------
// Exact rationals.

/// An exact rational number `n / d`, kept reduced with `d > 0`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Rat {
    /// Numerator.
    n: i128,
    /// Denominator, always positive.
    d: i128,
}

/// The greatest common divisor of `|a|` and `|b|` (`gcd(0, 0) = 0`).
pub(crate) fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.abs(), b.abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Rat {
    /// One half.
    pub(crate) const HALF: Rat = Rat { n: 1, d: 2 };

    /// `n / d`, reduced; `d` must not be 0.
    pub(crate) fn new(n: i128, d: i128) -> Self {
        assert!(d != 0, "a rational with denominator 0");
        let g = gcd(n, d).max(1);
        let s = d.signum();
        Rat {
            n: s * n / g,
            d: s * d / g,
        }
    }

    /// The whole number `n`.
    pub(crate) fn int(n: i64) -> Self {
        Rat {
            n: i128::from(n),
            d: 1,
        }
    }

    /// The largest whole number `≤ self`.
    pub(crate) fn floor(self) -> i64 {
        i64::try_from(self.n.div_euclid(self.d)).expect("floor fits an i64")
    }

    /// The smallest whole number `≥ self`.
    pub(crate) fn ceil(self) -> i64 {
        -(-self).floor()
    }

    /// The absolute value.
    pub(crate) fn abs(self) -> Self {
        Rat {
            n: self.n.abs(),
            d: self.d,
        }
    }

    /// True when the number is 0.
    pub(crate) fn is_zero(self) -> bool {
        self.n == 0
    }

    /// The same number as an `f64`: exact for the halves and quarters the cases use, and only
    /// ever the app's input, never a decision of the reference.
    pub(crate) fn to_f64(self) -> f64 {
        self.n as f64 / self.d as f64
    }
}

impl Add for Rat {
    type Output = Rat;
    fn add(self, o: Rat) -> Rat {
        Rat::new(self.n * o.d + o.n * self.d, self.d * o.d)
    }
}

impl Sub for Rat {
    type Output = Rat;
    fn sub(self, o: Rat) -> Rat {
        self + -o
    }
}

impl Mul for Rat {
    type Output = Rat;
    fn mul(self, o: Rat) -> Rat {
        Rat::new(self.n * o.n, self.d * o.d)
    }
}

impl Div for Rat {
    type Output = Rat;
    fn div(self, o: Rat) -> Rat {
        assert!(!o.is_zero(), "a division by 0");
        Rat::new(self.n * o.d, self.d * o.n)
    }
}

impl Neg for Rat {
    type Output = Rat;
    fn neg(self) -> Rat {
        Rat {
            n: -self.n,
            d: self.d,
        }
    }
}

impl Ord for Rat {
    fn cmp(&self, o: &Rat) -> Ordering {
        // Both denominators are positive, so cross-multiplying keeps the order.
        (self.n * o.d).cmp(&(o.n * self.d))
    }
}

impl PartialOrd for Rat {
    fn partial_cmp(&self, o: &Rat) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl PartialEq for Rat {
    fn eq(&self, o: &Rat) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}

impl Eq for Rat {}

/// A point `[x, y]` with exact coordinates.
pub(crate) type Pt = [Rat; 2];

/// A pixel `(x, y)`.
pub(crate) type Pixel = (i64, i64);

/// The point `(x, y)` from whole numbers.
pub(crate) fn pt(x: i64, y: i64) -> Pt {
    [Rat::int(x), Rat::int(y)]
}

/// The points from whole-number pairs.
pub(crate) fn pts<const N: usize>(p: [[i64; 2]; N]) -> [Pt; N] {
    p.map(|[x, y]| pt(x, y))
}

/// The point as the app takes it.
pub(crate) fn to_f64(p: Pt) -> [f64; 2] {
    [p[0].to_f64(), p[1].to_f64()]
}

/// The pixel whose coordinate along axis `i` (0 = x, 1 = y) is `ki` and along the other `kj`.
pub(crate) fn pixel_on(i: usize, ki: i64, kj: i64) -> Pixel {
    if i == 0 {
        (ki, kj)
    } else {
        (kj, ki)
    }
}

/// The screen's size along axis `i` (0 = x, 1 = y).
pub(crate) fn size(screen: Screen, i: usize) -> i64 {
    if i == 0 {
        screen.width
    } else {
        screen.height
    }
}

/// The axis a line steps along (0 = x when `|Δx| > |Δy|`, else 1 = y) and its ends ordered so
/// that the first has the smaller coordinate along it.
pub(crate) fn line_axis(p1: Pt, p2: Pt) -> (usize, Pt, Pt) {
    let d = [p2[0] - p1[0], p2[1] - p1[1]];
    let i = if d[0].abs() > d[1].abs() { 0 } else { 1 };
    if d[i] < Rat::int(0) {
        (i, p2, p1)
    } else {
        (i, p1, p2)
    }
}

// ---------------------------------------------------------------------------------------------
// The reference, rule by rule.

/// Rule 1: the pixels of the DDA line `p1 → p2`, in the order it writes them.
pub(crate) fn ref_dda(p1: Pt, p2: Pt, screen: Screen) -> Vec<Pixel> {
    let (i, a, b) = line_axis(p1, p2);
    let j = 1 - i;
    let (di, dj) = (b[i] - a[i], b[j] - a[j]);
    let mut out = Vec::new();
    if di.is_zero() {
        return out;
    }
    let mut k = a[i].ceil().max(0);
    while Rat::int(k) < b[i] && k < size(screen, i) {
        let q = a[j] + (Rat::int(k) - a[i]) * dj / di;
        let kj = (q + Rat::HALF).floor();
        if (0..size(screen, j)).contains(&kj) {
            out.push(pixel_on(i, k, kj));
        }
        k += 1;
    }
    out
}

/// Rule 2: the pixels whose half-open squares hold a point of the half-open segment
/// `[p1, p2)` (the end with the larger coordinate along the line's axis left out), on screen.
pub(crate) fn ref_walk(p1: Pt, p2: Pt, screen: Screen) -> BTreeSet<Pixel> {
    let (i, a, b) = line_axis(p1, p2);
    let j = 1 - i;
    let (di, dj) = (b[i] - a[i], b[j] - a[j]);
    let mut out = BTreeSet::new();
    if di.is_zero() {
        return out;
    }
    // The line's other coordinate where its own along the axis is t.
    let at = |t: Rat| a[j] + (t - a[i]) * dj / di;
    // Columns X with [X − ½, X + ½) ∩ [a_i, b_i) not empty: X + ½ > a_i and X − ½ < b_i.
    let first = (a[i] + Rat::HALF).floor().max(0);
    let last = ((b[i] + Rat::HALF).ceil() - 1).min(size(screen, i) - 1);
    for col in first..=last {
        let lo = a[i].max(Rat::int(col) - Rat::HALF);
        let hi = b[i].min(Rat::int(col) + Rat::HALF);
        if lo >= hi {
            continue;
        }
        // On t ∈ [lo, hi) the other coordinate runs over [at(lo), at(hi)) rising, over
        // (at(hi), at(lo)] falling, or stays at at(lo).
        let (ylo, yhi) = match dj.cmp(&Rat::int(0)) {
            Ordering::Equal => {
                let y = (at(lo) + Rat::HALF).floor();
                (y, y)
            }
            // Y + ½ > at(lo) and Y − ½ < at(hi).
            Ordering::Greater => (
                (at(lo) + Rat::HALF).floor(),
                (at(hi) + Rat::HALF).ceil() - 1,
            ),
            // Y + ½ > at(hi) and Y − ½ ≤ at(lo).
            Ordering::Less => ((at(hi) + Rat::HALF).floor(), (at(lo) + Rat::HALF).floor()),
        };
        for row in ylo.max(0)..=yhi.min(size(screen, j) - 1) {
            out.insert(pixel_on(i, col, row));
        }
    }
    out
}

/// The x of the points on segment `a`–`b` (not horizontal) at height `y`.
pub(crate) fn x_at(a: Pt, b: Pt, y: Rat) -> Rat {
    a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
}

/// Rule 3: the pixel centres the triangle `p` fills (bottom and left edges in, top and right
/// out), on screen.
pub(crate) fn ref_triangle(p: [Pt; 3], screen: Screen) -> BTreeSet<Pixel> {
    let ymin = p.iter().map(|q| q[1]).min().expect("three corners");
    let ymax = p.iter().map(|q| q[1]).max().expect("three corners");
    let mut out = BTreeSet::new();
    let mut y = ymin.ceil().max(0);
    while Rat::int(y) < ymax && y < screen.height {
        let yr = Rat::int(y);
        // The triangle's intersection with the line: where its edges meet it.
        let mut xs = Vec::new();
        for k in 0..3 {
            let (a, b) = (p[k], p[(k + 1) % 3]);
            if a[1].min(b[1]) <= yr && yr <= a[1].max(b[1]) {
                if a[1] == b[1] {
                    xs.extend([a[0], b[0]]);
                } else {
                    xs.push(x_at(a, b, yr));
                }
            }
        }
        let xl = *xs.iter().min().expect("ymin ≤ y ≤ ymax meets two edges");
        let xr = *xs.iter().max().expect("ymin ≤ y ≤ ymax meets two edges");
        let mut x = xl.ceil().max(0);
        while Rat::int(x) < xr && x < screen.width {
            out.insert((x, y));
            x += 1;
        }
        y += 1;
    }
    out
}

/// Rule 4: the pixel centres the even-odd fill of `points` fills, on screen.
pub(crate) fn ref_polygon(points: &[Pt], screen: Screen) -> BTreeSet<Pixel> {
    let n = points.len();
    let mut out = BTreeSet::new();
    for y in 0..screen.height {
        let yr = Rat::int(y);
        // The crossings of the active edges: ylo ≤ y < yhi.
        let mut xs = Vec::new();
        for k in 0..n {
            let (a, b) = (points[k], points[(k + 1) % n]);
            let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
            if lo[1] < hi[1] && lo[1] <= yr && yr < hi[1] {
                xs.push(x_at(lo, hi, yr));
            }
        }
        for x in 0..screen.width {
            let xr = Rat::int(x);
            if xs.iter().filter(|&&c| c <= xr).count() % 2 == 1 {
                out.insert((x, y));
            }
        }
    }
    out
}
