//! Polygon fill with an edge table, §1.5: DDA up every active edge, fill between pairs.
//!
//! The booklet's outline, made precise (ERRATA 7):
//! - An edge includes its bottom end's y and not its top's; horizontal edges are left out. Then
//!   every scanline crosses an even number of edges, and filling between the 1st and 2nd, 3rd
//!   and 4th … crossing is the even-odd rule (self-intersecting polygons get their holes).
//! - "Begin at the smallest y" means the first whole row at or above it, `⌈ymin⌉` (§1.8: and no
//!   lower than the screen's row 0).
//! - At each row, edges whose bottom `ylo ≤ Y` enter the active edge table and edges whose top
//!   `yhi ≤ Y` leave it; the crossings are sorted again every row (edges can cross).
//! - Each pair fills `⌈xa⌉ ≤ X < xb`, the half-open rule of DESIGN.md.

use super::exact::{ceil_at, clear_of, span_decisions};
use super::Screen;
use crate::trace::{Decision, Fragment, PushSome, Recorder, Value, Var};

/// An active edge's crossing on the current row: the listing's float x, and `⌈x⌉` decided
/// exactly for the edge through its two vertices.
#[derive(Clone, Copy)]
struct Crossing {
    x: f64,
    ceil: f64,
    /// The edge's ends as `(y, x)`, for the decision's record.
    line: ([f64; 2], [f64; 2]),
}

/// The columns of an edge-table row: the edge's bottom and top y, its x at the current row
/// (at `ylo` in the global table) and its slope `dx/dy`.
pub const EDGE_COLUMNS: &[&str] = &["ylo", "yhi", "x", "dx/dy", "from", "to"];

/// The largest number of vertices a polygon may have.
pub const MAX_VERTICES: usize = 64;

/// The colour of the filled pixels.
pub const RGB: [f64; 3] = [0.0, 0.620, 0.451];

/// One non-horizontal edge: `ylo < yhi`, its x where it starts and its slope; `from` and `to`
/// are the vertex indices it joins (for the canvas).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// The bottom end's y (included).
    pub ylo: f64,
    /// The top end's y (excluded).
    pub yhi: f64,
    /// x at `ylo` in the global table; x at the current row in the active table.
    pub x: f64,
    /// The change in x per row.
    pub dxdy: f64,
    /// The vertex the edge starts at.
    pub from: usize,
    /// The vertex the edge ends at.
    pub to: usize,
}

impl Edge {
    fn row(&self) -> Vec<f64> {
        vec![
            self.ylo,
            self.yhi,
            self.x,
            self.dxdy,
            self.from as f64,
            self.to as f64,
        ]
    }
}

fn table(edges: &[Edge]) -> Value {
    Value::Table {
        columns: EDGE_COLUMNS,
        rows: edges.iter().map(Edge::row).collect(),
    }
}

/// The global edge table of `points` (a closed polygon), sorted by `ylo`, then by x.
pub fn global_edge_table(points: &[[f64; 2]]) -> Vec<Edge> {
    let n = points.len();
    let mut edges: Vec<Edge> = (0..n)
        .filter_map(|k| {
            let (a, b) = (points[k], points[(k + 1) % n]);
            if a[1] == b[1]
                || !(a[0].is_finite() && a[1].is_finite() && b[0].is_finite() && b[1].is_finite())
            {
                return None;
            }
            let (lo, hi) = if a[1] < b[1] { (a, b) } else { (b, a) };
            Some(Edge {
                ylo: lo[1],
                yhi: hi[1],
                x: lo[0],
                dxdy: (hi[0] - lo[0]) / (hi[1] - lo[1]),
                from: k,
                to: (k + 1) % n,
            })
        })
        .collect();
    edges.sort_by(|a, b| a.ylo.total_cmp(&b.ylo).then(a.x.total_cmp(&b.x)));
    edges
}

#[derive(Default)]
struct State {
    get: Option<Vec<Edge>>,
    y: Option<i64>,
    looping: Option<bool>,
    aet: Option<Vec<Edge>>,
    entered: Option<usize>,
    left: Option<usize>,
    crossings: Option<Vec<f64>>,
    span: Option<(f64, f64)>,
    pixel: Option<(i64, i64)>,
    stop: Option<&'static str>,
    /// The span's first and end pixel, where the exact crossings and the float ones differ.
    decided: [Option<Decision>; 2],
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(10);
        v.push_some("global edge table", self.get.as_deref(), table);
        v.push_some("Y", self.y, Value::Int);
        v.push_some("loop goes on", self.looping, Value::Bool);
        v.push_some("active edge table", self.aet.as_deref(), table);
        v.push_some("edges entering", self.entered, |n| Value::Int(n as i64));
        v.push_some("edges leaving", self.left, |n| Value::Int(n as i64));
        v.push_some("crossings (sorted)", self.crossings.as_ref(), |xs| {
            Value::Numbers(xs.clone())
        });
        v.push_some("span [xa, xb)", self.span, |(a, b)| {
            Value::Numbers(vec![a, b])
        });
        v.push_some("pixel", self.pixel, |(x, y)| Value::Pixel(x, y));
        v.push_some("stopped", self.stop, Value::Text);
        v.push_some("xa, exactly", self.decided[0], |d| {
            Value::Decided(Box::new(d))
        });
        v.push_some("xb, exactly", self.decided[1], |d| {
            Value::Decided(Box::new(d))
        });
        v
    }
}

/// Fills the polygon `points` (closed, any shape, self-intersections allowed) by the even-odd
/// rule, scanline by scanline, clipped to `screen`.
pub fn polygon_fill<R: Recorder>(points: &[[f64; 2]], screen: Screen, rec: &mut R) {
    let mut st = State::default();
    let points = &points[..points.len().min(MAX_VERTICES)];
    // Line 1: the global edge table.
    let mut get = global_edge_table(points);
    st.get = Some(get.clone());
    if points.len() < 3
        || points
            .iter()
            .any(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        st.stop = Some("a polygon needs at least 3 vertices, all finite");
        rec.step(1, || st.vars());
        return;
    }
    rec.step(1, || st.vars());
    let Some(ymin) = get.first().map(|e| e.ylo) else {
        st.stop = Some("every edge is horizontal: the polygon has no area");
        rec.step(1, || st.vars());
        return;
    };
    let ymax = get.iter().map(|e| e.yhi).fold(f64::NEG_INFINITY, f64::max);

    // Line 2: the first whole row at or above ymin, on the screen.
    let mut y = ymin.ceil().max(0.0);
    let mut aet: Vec<Edge> = Vec::new();
    st.y = Some(y as i64);
    st.aet = Some(aet.clone());
    rec.step(2, || st.vars());
    let end = ymax.min(screen.height as f64);
    loop {
        let looping = y < end;
        st.looping = Some(looping);
        rec.step(3, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        // Line 4: edges whose bottom is at or below this row enter, with x moved up to it.
        let entering = get.iter().take_while(|e| e.ylo <= y).count();
        for mut e in get.drain(..entering) {
            e.x += (y - e.ylo) * e.dxdy;
            aet.push(e);
        }
        st.entered = Some(entering);
        st.aet = Some(aet.clone());
        st.get = Some(get.clone());
        rec.step(4, || st.vars());
        // Line 5: edges whose top is at or below this row leave.
        let before = aet.len();
        aet.retain(|e| e.yhi > y);
        st.left = Some(before - aet.len());
        st.aet = Some(aet.clone());
        rec.step(5, || st.vars());
        // Line 6: the crossings, sorted: an even number of them. Each span's ends ⌈xa⌉ and
        // ⌈xb⌉ are decided exactly for the edge (its x stepped row by row carries round-off,
        // and a whole-number edge crosses rows exactly at pixel centres); sorting by them first
        // keeps the pairs exact where two crossings lie within round-off of each other.
        let mut xs: Vec<Crossing> = aet
            .iter()
            .map(|e| {
                let (p, q) = (points[e.from], points[e.to]);
                let line = ([p[1], p[0]], [q[1], q[0]]);
                let ceil = if clear_of(e.x, 0.0, line) {
                    e.x.ceil()
                } else {
                    ceil_at(line.0, line.1, y, e.x.ceil())
                };
                Crossing { x: e.x, ceil, line }
            })
            .collect();
        xs.sort_by(|a, b| a.ceil.total_cmp(&b.ceil).then(a.x.total_cmp(&b.x)));
        debug_assert!(xs.len().is_multiple_of(2), "an even number of active edges");
        st.crossings = Some(xs.iter().map(|c| c.x).collect());
        rec.step(6, || st.vars());
        // Lines 7–9: fill between pairs.
        let row = y as i64;
        let width = screen.width as f64;
        for pair in xs.chunks_exact(2) {
            let (xa, xb) = (pair[0], pair[1]);
            st.span = Some((xa.x, xb.x));
            st.pixel = None;
            if rec.keeps_steps() {
                let end = |c: &Crossing| (c.line, c.x, c.ceil);
                st.decided = span_decisions([end(&xa), end(&xb)], y, width);
            }
            rec.step(7, || st.vars());
            st.decided = [None; 2];
            let mut x = xa.ceil.max(0.0);
            let stop = xb.ceil.min(width);
            while x < stop {
                if rec.is_full() {
                    break;
                }
                let col = x as i64;
                st.pixel = Some((col, row));
                rec.step(8, || st.vars());
                rec.plot(Fragment {
                    x: col,
                    y: row,
                    rgba: [RGB[0], RGB[1], RGB[2], 1.0],
                });
                x += 1.0;
            }
        }
        st.span = None;
        st.pixel = None;
        // Line 9: next row; every active edge's x steps by its slope.
        y += 1.0;
        for e in &mut aet {
            e.x += e.dxdy;
        }
        st.y = Some(y as i64);
        st.aet = Some(aet.clone());
        st.entered = None;
        st.left = None;
        st.crossings = None;
        rec.step(9, || st.vars());
    }
}
