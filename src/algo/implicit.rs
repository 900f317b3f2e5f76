//! Implicit curves, §1.6.3: follow `f(x, y) = 0` across the pixel lattice with forward
//! differences only.
//!
//! The walk keeps `f` and every difference `Δxⁱ Δyʲ f` at one lattice point, the lower-left
//! corner of the current *cell* (the unit square between four pixel centres). From that state
//! the four corners are known without evaluating `f`: `f`, `f + fx`, `f + fy` and
//! `f + fx + fy + fxy`. The curve enters the cell through an edge whose two ends differ in
//! sign (the booklet's "keep f and f + fx of different signs") and leaves through the other
//! such edge; crossing it moves the corner one step in x or y, which updates the whole table
//! by additions:
//!
//! - to increment a coordinate, add each difference to the one below it in *increasing* order
//!   (`fx += fxy` before `fxy += fxyy`), so each sum uses the old value;
//! - to decrement, subtract in *decreasing* order (`fxy −= fxyy` before `fx −= fxy`), so each
//!   subtraction uses the value already moved. The booklet's example of this case prints
//!   `+=`; it must be `−=` (ERRATA 13).
//!
//! A pixel is *inside* when `f ≤ 0` there (a point on the curve counts as inside, as in
//! Algorithm 1.3). On each edge the walk crosses it plots the inside end, so the pixels are the
//! curve's interior border: inside pixels with a 4-neighbour outside. When all four edges of a
//! cell change sign (a saddle), the inside is taken to be 8-connected: the walk turns around
//! the outside corner of the edge it came in by.
//!
//! Only closed curves are offered, each with the centre inside; the walk starts there, walks
//! left to the curve, and stops when it is back in its first cell.
//!
//! `x, y` (and so `f` and the corners' values) are measured from the curve's centre, the frame
//! the formula is written in; the trace shows the same point on the grid as
//! [`DEVICE_XY`] = `centre + (x, y)`, and the pixels it writes in device coordinates.

use super::Screen;
use crate::trace::{Fragment, PushSome, Recorder, Value, Var};

/// The highest degree a curve may have.
pub const DEGREE: usize = 4;

/// The largest size parameter (radius, semi-axis) a curve accepts; it bounds every loop.
pub const MAX_SIZE: i64 = 1000;

/// The colour of the plotted pixels.
pub const RGB: [f64; 3] = [0.0, 0.447, 0.698];

/// The names of the differences `Δxⁱ Δyʲ f`, indexed `[i][j]`.
const NAMES: [[&str; DEGREE + 1]; DEGREE + 1] = [
    ["f", "fy", "fyy", "fyyy", "fyyyy"],
    ["fx", "fxy", "fxyy", "fxyyy", ""],
    ["fxx", "fxxy", "fxxyy", "", ""],
    ["fxxx", "fxxxy", "", "", ""],
    ["fxxxx", "", "", "", ""],
];

/// The name of difference `Δxⁱ Δyʲ f` (`i + j ≤ 4`).
pub fn difference_name(i: usize, j: usize) -> &'static str {
    NAMES[i][j]
}

/// A closed curve `f(x, y) = 0` around the origin, with whole-number parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Curve {
    /// `x² + y² − r²`.
    Circle {
        /// Radius.
        r: i64,
    },
    /// `b²x² + a²y² − a²b²`: semi-axes `a` (along x) and `b` (along y).
    Ellipse {
        /// Semi-axis along x.
        a: i64,
        /// Semi-axis along y.
        b: i64,
    },
    /// `x⁴ + y⁴ − r⁴`, a rounded square.
    Squircle {
        /// Half the side.
        r: i64,
    },
    /// The Cassini oval `(x² + y²)² − 2c²(x² − y²) − (a⁴ − c⁴)`: the points whose distances to
    /// the foci `(±c, 0)` multiply to `a²`. One loop (a peanut when `a < c√2`) for `a > c`.
    Cassini {
        /// `a²` is the product of the distances to the foci.
        a: i64,
        /// Half the distance between the foci.
        c: i64,
    },
}

impl Curve {
    /// The coefficients: `[i][j]` multiplies `xⁱ yʲ`.
    pub fn coefficients(self) -> [[i64; DEGREE + 1]; DEGREE + 1] {
        let mut k = [[0; DEGREE + 1]; DEGREE + 1];
        match self {
            Self::Circle { r } => {
                k[2][0] = 1;
                k[0][2] = 1;
                k[0][0] = -r * r;
            }
            Self::Ellipse { a, b } => {
                k[2][0] = b * b;
                k[0][2] = a * a;
                k[0][0] = -a * a * b * b;
            }
            Self::Squircle { r } => {
                k[4][0] = 1;
                k[0][4] = 1;
                k[0][0] = -(r * r) * (r * r);
            }
            Self::Cassini { a, c } => {
                let (a2, c2) = (a * a, c * c);
                k[4][0] = 1;
                k[2][2] = 2;
                k[0][4] = 1;
                k[2][0] = -2 * c2;
                k[0][2] = 2 * c2;
                k[0][0] = c2 * c2 - a2 * a2;
            }
        }
        k
    }

    /// `f(x, y)`, exactly.
    pub fn eval(self, x: i64, y: i64) -> i64 {
        let k = self.coefficients();
        let mut sum = 0;
        let mut xi = 1;
        for row in &k {
            let mut yj = 1;
            for &c in row {
                sum += c * xi * yj;
                yj *= y;
            }
            xi *= x;
        }
        sum
    }

    /// How far the curve reaches from the origin along either axis, rounded up.
    pub fn extent(self) -> i64 {
        match self {
            Self::Circle { r } | Self::Squircle { r } => r,
            Self::Ellipse { a, b } => a.max(b),
            // On the x axis (x² − c²)² = a⁴, so x² = a² + c²; the oval is widest there.
            Self::Cassini { a, c } => {
                let s = a * a + c * c;
                let mut e = (s as f64).sqrt() as i64;
                while e * e < s {
                    e += 1;
                }
                e
            }
        }
    }

    /// True when difference `[i][j]` is zero everywhere (no term `xᵏ yˡ` with `k ≥ i`, `l ≥ j`).
    pub fn always_zero(self, i: usize, j: usize) -> bool {
        let k = self.coefficients();
        (i..=DEGREE).all(|a| (j..=DEGREE).all(|b| k[a][b] == 0))
    }

    /// Why the walk cannot draw this curve, if it cannot.
    pub fn problem(self) -> Option<&'static str> {
        let sizes: &[i64] = match self {
            Self::Circle { r } | Self::Squircle { r } => &[r],
            Self::Ellipse { a, b } => &[a, b],
            Self::Cassini { a, c } => &[a, c],
        };
        if sizes.iter().any(|s| !(0..=MAX_SIZE).contains(s)) {
            return Some("the curve's sizes must lie in 0..=1000");
        }
        if let Self::Ellipse { a: 0, .. } | Self::Ellipse { b: 0, .. } = self {
            return Some(
                "an ellipse needs both semi-axes ≥ 1: with one of them 0 the inside is a whole \
                 line of pixels, not a closed curve",
            );
        }
        if let Self::Cassini { a, c } = self {
            if a <= c {
                return Some(
                    "a Cassini oval with a ≤ c is two loops (or a lemniscate) with the centre \
                     outside; the walk starts at the centre, so it needs a > c",
                );
            }
        }
        None
    }
}

/// The four edges of a cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    /// From `(x, y)` to `(x + 1, y)`.
    Bottom,
    /// From `(x + 1, y)` to `(x + 1, y + 1)`.
    Right,
    /// From `(x, y + 1)` to `(x + 1, y + 1)`.
    Top,
    /// From `(x, y)` to `(x, y + 1)`.
    Left,
}

impl Edge {
    const ALL: [Self; 4] = [Self::Bottom, Self::Right, Self::Top, Self::Left];

    /// Its name, as the trace shows it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Bottom => "bottom",
            Self::Right => "right",
            Self::Top => "top",
            Self::Left => "left",
        }
    }

    /// Its two ends as corner indices (0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1)).
    fn ends(self) -> [usize; 2] {
        match self {
            Self::Bottom => [0, 1],
            Self::Right => [1, 3],
            Self::Top => [2, 3],
            Self::Left => [0, 2],
        }
    }

    /// The same edge seen from the neighbouring cell across it.
    fn opposite(self) -> Self {
        match self {
            Self::Bottom => Self::Top,
            Self::Right => Self::Left,
            Self::Top => Self::Bottom,
            Self::Left => Self::Right,
        }
    }
}

/// Corner `k`'s offset from the cell's lower-left corner.
const CORNER: [(i64, i64); 4] = [(0, 0), (1, 0), (0, 1), (1, 1)];

/// The difference table at one lattice point.
#[derive(Clone, Debug, PartialEq)]
struct Table {
    d: [[i64; DEGREE + 1]; DEGREE + 1],
}

impl Table {
    /// Evaluates `f` and every difference at `(x, y)` directly (line 1 of the listing).
    fn at(curve: Curve, x: i64, y: i64) -> Self {
        Self::of(|x, y| curve.eval(x, y), x, y)
    }

    /// The table of any polynomial `f` of degree at most [`DEGREE`] at `(x, y)`.
    fn of(f: impl Fn(i64, i64) -> i64, x: i64, y: i64) -> Self {
        let binom = |n: usize, k: usize| -> i64 {
            (0..k).fold(1, |acc, m| acc * (n - m) as i64 / (m + 1) as i64)
        };
        let mut d = [[0; DEGREE + 1]; DEGREE + 1];
        for (i, row) in d.iter_mut().enumerate() {
            for (j, slot) in row.iter_mut().enumerate().take(DEGREE + 1 - i) {
                let mut sum = 0;
                for k in 0..=i {
                    for l in 0..=j {
                        let sign = if (i - k + j - l) % 2 == 0 { 1 } else { -1 };
                        sum += sign * binom(i, k) * binom(j, l) * f(x + k as i64, y + l as i64);
                    }
                }
                *slot = sum;
            }
        }
        Self { d }
    }

    fn f(&self) -> i64 {
        self.d[0][0]
    }

    /// `f` at the cell's four corners, from the table alone.
    fn corners(&self) -> [i64; 4] {
        let d = &self.d;
        [
            d[0][0],
            d[0][0] + d[1][0],
            d[0][0] + d[0][1],
            d[0][0] + d[1][0] + d[0][1] + d[1][1],
        ]
    }

    /// Moves one step along `axis` (0 = x, 1 = y), up when `up`.
    fn step(&mut self, axis: usize, up: bool) {
        let d = &mut self.d;
        // Along x the differences of one chain are d[0][j], d[1][j], …; along y d[i][0], ….
        for other in 0..=DEGREE {
            let len = DEGREE - other; // the chain's last entry is constant
            let idx = |k: usize| if axis == 0 { (k, other) } else { (other, k) };
            if up {
                for k in 0..len {
                    let (a, b) = (idx(k), idx(k + 1));
                    d[a.0][a.1] += d[b.0][b.1];
                }
            } else {
                for k in (0..len).rev() {
                    let (a, b) = (idx(k), idx(k + 1));
                    d[a.0][a.1] -= d[b.0][b.1];
                }
            }
        }
    }
}

#[derive(Default)]
struct State {
    problem: Option<&'static str>,
    /// The curve's centre, a pixel: the origin of the frame `x, y` and `f` are in.
    centre: (i64, i64),
    /// The current lattice point `(x, y)`, measured from the centre (the frame `f` is
    /// evaluated in).
    xy: Option<(i64, i64)>,
    table: Option<Table>,
    shown: Vec<(usize, usize)>,
    inside: Option<bool>,
    crosses: Option<bool>,
    corners: Option<[i64; 4]>,
    entry: Option<Edge>,
    exit: Option<Edge>,
    saddle: Option<bool>,
    closed: Option<bool>,
    pixel: Option<(i64, i64)>,
    moved: Option<&'static str>,
}

/// The name of the variable that gives the current point `(x, y)` on the grid: the pixel
/// `centre + (x, y)`, device coordinates.
pub const DEVICE_XY: &str = "centre + (x, y)";

const CORNER_LABELS: &[&str] = &["f(x, y)", "f(x+1, y)", "f(x, y+1)", "f(x+1, y+1)"];

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(24);
        v.push_some("cannot walk", self.problem, Value::Text);
        if let Some((x, y)) = self.xy {
            v.push(("x", Value::Int(x)));
            v.push(("y", Value::Int(y)));
            // The same point on the grid (device coordinates), saturating like the pixels.
            v.push((
                DEVICE_XY,
                Value::Pixel(
                    self.centre.0.saturating_add(x),
                    self.centre.1.saturating_add(y),
                ),
            ));
        }
        if let Some(t) = &self.table {
            for &(i, j) in &self.shown {
                v.push((NAMES[i][j], Value::Int(t.d[i][j])));
            }
        }
        v.push_some("f ≤ 0", self.inside, Value::Bool);
        v.push_some("f > 0 ≥ f + fx", self.crosses, Value::Bool);
        if let Some(c) = self.corners {
            v.push((
                "corners",
                Value::Vector {
                    labels: CORNER_LABELS,
                    values: c.map(|v| v as f64).into(),
                },
            ));
        }
        v.push_some("entry", self.entry, |e| Value::Text(e.name()));
        v.push_some("exit", self.exit, |e| Value::Text(e.name()));
        v.push_some("saddle", self.saddle, Value::Bool);
        v.push_some("back at the start", self.closed, Value::Bool);
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.push_some("move", self.moved, Value::Text);
        v
    }
}

/// The edge the walk leaves a cell by, given the corner values and the edge it came in by;
/// `None` when the entry edge does not change sign. Also says whether the cell is a saddle.
pub fn exit_edge(corners: [i64; 4], entry: Edge) -> Option<(Edge, bool)> {
    let inside = corners.map(|f| f <= 0);
    let crossed = |e: Edge| {
        let [a, b] = e.ends();
        inside[a] != inside[b]
    };
    if !crossed(entry) {
        return None;
    }
    let others: Vec<Edge> = Edge::ALL
        .into_iter()
        .filter(|&e| e != entry && crossed(e))
        .collect();
    match others.as_slice() {
        [only] => Some((*only, false)),
        _ => {
            // A saddle: every edge changes sign. Keep the inside 8-connected by cutting off the
            // entry edge's outside corner: leave by the other crossed edge that meets it.
            let [a, b] = entry.ends();
            let out = if inside[a] { b } else { a };
            let exit = others.into_iter().find(|e| e.ends().contains(&out))?;
            Some((exit, true))
        }
    }
}

/// Walks `curve` centred on pixel `centre`, writing its interior border; pixels off the screen
/// are skipped. A curve with a [`Curve::problem`] records one step saying so and draws nothing.
pub fn implicit_curve<R: Recorder>(curve: Curve, centre: (i64, i64), screen: Screen, rec: &mut R) {
    let mut st = State {
        centre,
        ..State::default()
    };
    if let Some(problem) = curve.problem() {
        st.problem = Some(problem);
        st.xy = Some((0, 0));
        rec.step(1, || st.vars());
        return;
    }
    st.shown = (0..=DEGREE)
        .flat_map(|s| (0..=s).map(move |j| (s - j, j)))
        .filter(|&(i, j)| !curve.always_zero(i, j))
        .collect();
    st.shown.sort_by_key(|&(i, j)| (i + j, j));

    // Coordinates relative to the centre, the frame f is evaluated in (and the trace shows);
    // the table never needs the absolute ones.
    let (mut x, mut y) = (0_i64, 0_i64);
    // Saturating: a centre anywhere (any i64) must not overflow.
    let abs = |x: i64, y: i64| (centre.0.saturating_add(x), centre.1.saturating_add(y));
    let mut table = Table::at(curve, x, y);
    st.xy = Some((x, y));
    st.table = Some(table.clone());
    rec.step(1, || st.vars());

    // Lines 2–3: walk left until f > 0; the curve is bounded, so this ends within its extent.
    let limit = curve.extent() + 2;
    loop {
        let inside = table.f() <= 0;
        st.inside = Some(inside);
        rec.step(2, || st.vars());
        if !inside || x < -limit || rec.is_full() {
            break;
        }
        x -= 1;
        table.step(0, false);
        st.xy = Some((x, y));
        st.table = Some(table.clone());
        rec.step(3, || st.vars());
    }
    st.inside = None;

    // Line 4: the edge from (x, y) to (x + 1, y) is crossed: enter the cell above it.
    let crosses = table.f() > 0 && table.f() + table.d[1][0] <= 0;
    st.crosses = Some(crosses);
    let start = (x, y);
    let first = abs(x + 1, y);
    let mut last = first;
    let plotted = crosses && screen.contains(first.0, first.1);
    if plotted {
        st.pixel = Some(first);
    }
    st.entry = Some(Edge::Bottom);
    rec.step(4, || st.vars());
    if plotted {
        rec.plot(fragment(first));
    }
    if !crosses {
        return;
    }
    st.crosses = None;

    let mut entry = Edge::Bottom;
    // Every crossed edge is visited at most twice (once per side), so this bounds the loop.
    let max_moves = 8 * (2 * limit + 2) * (2 * limit + 2);
    for _ in 0..max_moves {
        if rec.is_full() {
            break;
        }
        st.pixel = None;
        st.moved = None;
        st.closed = None;
        let corners = table.corners();
        st.corners = Some(corners);
        st.entry = Some(entry);
        st.exit = None;
        st.saddle = None;
        rec.step(5, || st.vars());
        let Some((exit, saddle)) = exit_edge(corners, entry) else {
            break; // cannot happen: the entry edge is crossed by construction
        };
        st.exit = Some(exit);
        st.saddle = Some(saddle);
        rec.step(6, || st.vars());

        // Line 7: leaving by the start edge means entering the first cell as at first.
        let next = match exit {
            Edge::Bottom => (x, y - 1),
            Edge::Right => (x + 1, y),
            Edge::Top => (x, y + 1),
            Edge::Left => (x - 1, y),
        };
        let closed = next == start && exit.opposite() == Edge::Bottom;
        st.closed = Some(closed);
        rec.step(7, || st.vars());
        if closed {
            break;
        }

        // Line 8: plot the exit edge's inside end.
        let [a, b] = exit.ends();
        let k = if corners[a] <= 0 { a } else { b };
        let p = abs(x + CORNER[k].0, y + CORNER[k].1);
        let plotted = p != last && p != first;
        if plotted {
            last = p;
            st.pixel = Some(p);
        }
        rec.step(8, || st.vars());
        if plotted && screen.contains(p.0, p.1) {
            rec.plot(fragment(p));
        }

        // Line 9: cross the exit edge.
        let (axis, up, name) = match exit {
            Edge::Bottom => (1, false, "y − 1"),
            Edge::Right => (0, true, "x + 1"),
            Edge::Top => (1, true, "y + 1"),
            Edge::Left => (0, false, "x − 1"),
        };
        table.step(axis, up);
        (x, y) = next;
        entry = exit.opposite();
        st.xy = Some((x, y));
        st.table = Some(table.clone());
        st.moved = Some(name);
        st.pixel = None;
        rec.step(9, || st.vars());
        if x.abs() > limit || y.abs() > limit {
            break; // cannot happen for a closed curve inside its extent
        }
    }
}

fn fragment((x, y): (i64, i64)) -> Fragment {
    let [r, g, b] = RGB;
    Fragment {
        x,
        y,
        rgba: [r, g, b, 1.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_booklets_example_differences() {
        // §1.6.3 (ERRATA 12): f = 2x²y has fx = 4xy + 2y, fy = 2x², fxx = 4y, fxy = 4x + 2,
        // fyy = 0, fxxy = 4, fxxx = 0.
        for (x, y) in [(0, 0), (3, -2), (-5, 7)] {
            let t = Table::of(|x, y| 2 * x * x * y, x, y);
            let d = |name: &str| {
                let (i, j) = (0..=DEGREE)
                    .flat_map(|i| (0..=DEGREE - i).map(move |j| (i, j)))
                    .find(|&(i, j)| difference_name(i, j) == name)
                    .expect("a difference of degree ≤ 4");
                t.d[i][j]
            };
            assert_eq!(d("fx"), 4 * x * y + 2 * y);
            assert_eq!(d("fy"), 2 * x * x);
            assert_eq!(d("fxx"), 4 * y);
            assert_eq!(d("fxy"), 4 * x + 2);
            assert_eq!(d("fyy"), 0);
            assert_eq!(d("fxxy"), 4);
            assert_eq!(d("fxxx"), 0);
        }
    }

    #[test]
    fn stepping_the_table_matches_direct_evaluation() {
        let curve = Curve::Cassini { a: 9, c: 7 };
        let mut t = Table::at(curve, 2, -3);
        let (mut x, mut y) = (2, -3);
        for (axis, up) in [
            (0, true),
            (1, false),
            (1, false),
            (0, false),
            (1, true),
            (0, false),
        ] {
            t.step(axis, up);
            match (axis, up) {
                (0, true) => x += 1,
                (0, false) => x -= 1,
                (1, true) => y += 1,
                _ => y -= 1,
            }
            assert_eq!(t, Table::at(curve, x, y), "after a step to ({x}, {y})");
        }
    }

    #[test]
    fn decrementing_with_plus_goes_wrong() {
        // ERRATA 13: the booklet's "fxy += fxyy before fx += fxy" for a decrement. Doing that
        // on the Cassini oval (fxyy ≠ 0) disagrees with direct evaluation.
        let curve = Curve::Cassini { a: 9, c: 7 };
        let mut t = Table::at(curve, 1, 1);
        let d = &mut t.d;
        d[1][1] += d[1][2];
        d[1][0] += d[1][1];
        assert_ne!(d[1][0], Table::at(curve, 1, 0).d[1][0]);
    }

    #[test]
    fn a_saddle_turns_around_the_outside_corner() {
        // Corners (x,y) and (x+1,y+1) inside, the other two outside; enter by the bottom.
        let c = [-1, 1, 1, -1];
        assert_eq!(exit_edge(c, Edge::Bottom), Some((Edge::Right, true)));
        assert_eq!(exit_edge(c, Edge::Top), Some((Edge::Left, true)));
        assert_eq!(exit_edge([1, 1, 1, 1], Edge::Bottom), None);
    }
}
