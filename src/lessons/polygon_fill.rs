//! Lesson `polygon-fill`: §1.5, the edge-table polygon fill (even-odd).

use super::about::decided_exactly;
use super::params::{parse_num, unknown_input};
use super::{
    decision_marks, fixed, line, screen_field, step_pixel_mark, About, Handle, Lesson, ListingLine,
    Mark, Param, Role, Version,
};
use crate::algo::polygon::{polygon_fill, MAX_VERTICES};
use crate::algo::Screen;
use crate::trace::{Step, Trace, Value};

/// The edge-table fill in the app's words; §1.5 describes it in three sentences.
pub const LISTING: [ListingLine; 10] = [
    fixed(
        1,
        0,
        "global edge table ⇐ every non-horizontal edge (ylo, yhi, x at ylo, dx/dy), by ylo",
        "An edge includes its bottom y and not its top y, and horizontal edges are left out: \
         then every row crosses an even number of edges (§1.5).",
    ),
    fixed(
        2,
        0,
        "Y ⇐ max(⌈ymin⌉, 0);  active edge table ⇐ empty",
        "The booklet says to begin at the smallest y; the first row to fill is ⌈ymin⌉ \
         (ERRATA 7), and §1.8 starts on the screen.",
    ),
    line(3, 0, "while Y < min(ymax, height) do"),
    fixed(
        4,
        1,
        "move the edges with ylo ≤ Y into the active table, x stepped up to Y",
        "The booklet never says when an edge becomes active; it is when Y reaches its bottom \
         (ERRATA 7).",
    ),
    fixed(
        5,
        1,
        "drop the active edges with yhi ≤ Y",
        "…and it stops being active when Y reaches its top (ERRATA 7).",
    ),
    fixed(
        6,
        1,
        "crossings ⇐ the active edges' x, sorted",
        "Sorted again at every row: edges of a self-intersecting polygon change order.",
    ),
    line(7, 1, "for each pair (xa, xb) — 1st and 2nd, 3rd and 4th, …"),
    fixed(
        8,
        2,
        "plotPixel(X, Y) for ⌈xa⌉ ≤ X < min(xb, width)",
        decided_exactly!(
            "The half-open span, as in Algorithm 1.2. Filling between pairs is the even-odd \
             rule: where a self-intersecting polygon overlaps itself, it leaves a hole. \
             ⌈xa⌉ and ⌈xb⌉ are decided for the edges through the vertices."
        ),
    )
    .writes(),
    line(0, 1, "— a DDA in x, each x whole: nothing to round"),
    line(9, 1, "Y ⇐ Y + 1;  each active edge's x ⇐ x + dx/dy"),
];

/// The polygon lesson: draggable vertices, added and removed with buttons.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonFill {
    /// The vertices, in order; the last joins the first.
    pub points: Vec<[f64; 2]>,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for PolygonFill {
    /// A five-pointed star drawn in one stroke: it crosses itself, so even-odd leaves the
    /// pentagon in the middle empty.
    fn default() -> Self {
        let points = (0..5)
            .map(|k| {
                let a =
                    std::f64::consts::FRAC_PI_2 + f64::from(k) * 4.0 * std::f64::consts::PI / 5.0;
                let round = |v: f64| (v * 100.0).round() / 100.0;
                [round(11.5 + 7.6 * a.cos()), round(7.3 + 7.2 * a.sin())]
            })
            .collect();
        Self {
            points,
            screen: Screen::new(24, 16),
        }
    }
}

/// Reads `x,y;x,y;…`.
fn parse_points(text: &str) -> Result<Vec<[f64; 2]>, String> {
    let points = text
        .split(';')
        .filter(|p| !p.trim().is_empty())
        .map(|p| {
            let (x, y) = p
                .split_once(',')
                .ok_or_else(|| format!("points: '{p}' is not x,y"))?;
            Ok([parse_num("points", x)?, parse_num("points", y)?])
        })
        .collect::<Result<Vec<_>, String>>()?;
    if !(3..=MAX_VERTICES).contains(&points.len()) {
        return Err(format!(
            "points: a polygon needs 3 to {MAX_VERTICES} vertices, not {}",
            points.len()
        ));
    }
    Ok(points)
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "polygon-fill",
    section: "1.5",
    title: "Polygon fill with an edge table",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§1.5 — edge-table scanline fill (even-odd)",
        listing: &LISTING,
    }],
    notes: &[
        "Drag the vertices; Add vertex splits the longest edge, Remove vertex takes the \
         last one away. Edges may cross.",
        "The global edge table holds the edges not yet reached; the active edge table the \
         ones the current row crosses, each with its x on this row (a DDA per edge).",
        "The default star crosses itself: the even-odd rule leaves its centre empty.",
    ],
};
impl Lesson for PolygonFill {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![Param::points(
            "points",
            self.points.clone(),
            "3 to 64 vertices",
            "the polygon's vertices in order, x,y;x,y;… (device coordinates)",
        )]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        match name {
            "points" => self.points = parse_points(text)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        polygon_fill(&self.points, self.screen(), &mut trace);
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        const NAMES: [&str; 16] = [
            "v0", "v1", "v2", "v3", "v4", "v5", "v6", "v7", "v8", "v9", "v10", "v11", "v12", "v13",
            "v14", "v15",
        ];
        self.points
            .iter()
            .enumerate()
            .map(|(k, &at)| Handle {
                name: NAMES.get(k).copied().unwrap_or("v"),
                at,
                rgb: [0.0, 0.620, 0.451],
                hollow: false,
                away_from: None,
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if let Some(p) = self.points.get_mut(index) {
            if to[0].is_finite() && to[1].is_finite() {
                *p = to;
            }
        }
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        super::quiz::table_question(trace, k, "active edge table", "Y")
            .or_else(|| super::quiz::pixel_question(trace, k))
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let n = self.points.len();
        let mut marks: Vec<Mark> = (0..n)
            .map(|k| Mark::segment(self.points[k], self.points[(k + 1) % n], Role::Ideal))
            .collect();
        let Some(Value::Int(y)) = step.var("Y") else {
            return marks;
        };
        let y = *y as f64;
        // The scanline, and the active edges lit.
        marks.push(Mark::segment(
            [-0.5, y],
            [self.screen.width as f64 - 0.5, y],
            Role::Boundary,
        ));
        if let Some(Value::Table { rows, .. }) = step.var("active edge table") {
            for row in rows {
                let (from, to) = (row[4] as usize, row[5] as usize);
                if let (Some(a), Some(b)) = (self.points.get(from), self.points.get(to)) {
                    marks.push(Mark::segment(*a, *b, Role::Focus));
                }
            }
        }
        if let Some(Value::Numbers(xs)) = step.var("crossings (sorted)") {
            marks.extend(xs.iter().map(|&x| Mark::point([x, y], "", Role::Boundary)));
        }
        if let Some(Value::Numbers(span)) = step.var("span [xa, xb)") {
            if let [a, b] = span.as_slice() {
                marks.push(Mark::segment([*a, y], [*b, y], Role::Focus));
            }
        }
        marks.extend(step_pixel_mark(step));
        marks.extend(decision_marks(step));
        marks
    }
    fn actions(&self) -> &'static [&'static str] {
        &["Add vertex", "Remove vertex"]
    }
    fn act(&mut self, name: &str) -> bool {
        let n = self.points.len();
        match name {
            "Add vertex" if n < 16 => {
                // Split the longest edge at its middle.
                let len = |k: usize| {
                    let (a, b) = (self.points[k], self.points[(k + 1) % n]);
                    (b[0] - a[0]).hypot(b[1] - a[1])
                };
                let k = (0..n)
                    .max_by(|&i, &j| len(i).total_cmp(&len(j)))
                    .unwrap_or(0);
                let (a, b) = (self.points[k], self.points[(k + 1) % n]);
                let round = |v: f64| (v * 100.0).round() / 100.0;
                self.points.insert(
                    k + 1,
                    [round((a[0] + b[0]) / 2.0), round((a[1] + b[1]) / 2.0)],
                );
                true
            }
            "Remove vertex" if n > 3 => {
                self.points.pop();
                true
            }
            _ => false,
        }
    }
}
