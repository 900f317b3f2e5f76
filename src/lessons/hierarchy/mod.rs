//! Lesson `hierarchy`: §2.1, a ray through a spatial hierarchy over spheres, seen from above
//! in the plane z = 0: a bounding volume hierarchy (`structure=bvh`, split at the median or by
//! the surface area heuristic) or a k-d tree (`structure=kd`), built step by step and then
//! traversed, with the tree drawn beside the scene.
//!
//! §2.1 names hierarchies and gives no listing; the two listings are the app's own, and their
//! arithmetic is [`crate::algo::bvh`] and [`crate::algo::kdtree`].

mod built;
mod quiz;

use std::rc::Rc;

use built::{Built, BUILT};

use glam::DVec3;

use super::params::{parse_choice, parse_int, parse_num_in, unknown_input};
use super::quiz::Question;
use super::ray_inputs::drag_ray;
use super::{line, About, Handle, Lesson, ListingLine, Mark, Param, Role, Version};
use crate::algo::bvh::{Aabb, Bvh, Sphere, Split};
use crate::algo::kdtree::KdTree;
use crate::algo::rays::Ray;
use crate::algo::{hash01, Screen};
use crate::trace::{fmt_num, Step, Trace, Value};

/// The hierarchy's listing (lines 1–4 build, 5–11 traverse).
pub const BVH_LISTING: [ListingLine; 14] = [
    line(0, 0, "Build(prims):"),
    line(1, 1, "box ⇐ the bounds of the prims' boxes"),
    line(
        2,
        1,
        "if |prims| ≤ leaf size, or their centres all coincide: a leaf holding prims",
    ),
    line(
        3,
        1,
        "else: axis, split ⇐ the longer side of the centres' bounds, at their median \
         (split = sah: the cut of least cost C = 1 + (P_L·N_L + P_R·N_R) ÷ P)",
    ),
    line(
        4,
        2,
        "left ⇐ Build(the prims whose centres come before the split); right ⇐ Build(the rest)",
    ),
    line(0, 0, "Traverse(ray):"),
    line(5, 1, "stack ⇐ [root]; best ⇐ ∞; hit ⇐ none"),
    line(6, 1, "while the stack is not empty: node ⇐ pop"),
    line(
        7,
        2,
        "[t_enter, t_exit] ⇐ where the ray ro + t·rd is in node's box, by slabs (§2.3.3)",
    ),
    line(
        8,
        2,
        "if the box is missed, or t_enter > best: skip node and all below it",
    ),
    line(
        9,
        2,
        "if node is a leaf: for each prim: t ⇐ ray–sphere (§2.3.2); if t < best: best ⇐ t, hit ⇐ prim",
    )
    .says(SPHERE_TEST),
    line(
        10,
        2,
        "else: push the far child, then the near child (so the near one is popped first)",
    ),
    line(
        0,
        3,
        "— near: the child a ray along rd meets first if it meets both: the lower one if rd ≥ 0 \
         on the split axis",
    ),
    line(11, 1, "return hit and best"),
];

/// What a sphere test's sentence says, whether or not it changed: its outcome.
const SPHERE_TEST: &[&str] = &["prim", "t", "best t", "hit"];

/// The k-d tree's listing (lines 1–3 build, 4–12 traverse).
pub const KD_LISTING: [ListingLine; 14] = [
    line(0, 0, "Build(cell, prims, depth):"),
    line(
        1,
        1,
        "if |prims| ≤ leaf size, depth = the deepest allowed (⌊8 + 1.3 log₂ N⌋, N the spheres), \
         or no split parts them: a leaf holding prims",
    ),
    line(
        2,
        1,
        "else: axis ⇐ the cell's longer side; split ⇐ the median of the prims' centres on it",
    ),
    line(
        3,
        2,
        "left ⇐ Build(the cell below the split, the prims reaching below it); right ⇐ \
         Build(the cell above it, the prims reaching above it)",
    ),
    line(0, 0, "Traverse(ray):"),
    line(
        4,
        1,
        "[t_enter, t_exit] ⇐ the ray in the root's cell; stack ⇐ [(root, t_enter, t_exit)]",
    ),
    line(
        5,
        1,
        "while the stack is not empty: (node, t_enter, t_exit) ⇐ pop",
    ),
    line(
        6,
        2,
        "if t_enter > best: skip node (a hit nearer than its cell is found)",
    ),
    line(
        7,
        2,
        "if node is a leaf: for each prim: t ⇐ ray–sphere (§2.3.2); if t < best: best ⇐ t, hit ⇐ prim",
    )
    .says(SPHERE_TEST),
    line(
        8,
        2,
        "else: t_split ⇐ (split − ro_axis) ÷ rd_axis; near ⇐ the child on ro's side",
    ),
    line(
        9,
        3,
        "if the ray does not reach the split inside the cell: push (near, t_enter, t_exit)",
    ),
    line(
        10,
        3,
        "else if it crosses the split before the cell: push (far, t_enter, t_exit)",
    ),
    line(
        11,
        3,
        "else: push (far, t_split, t_exit), then (near, t_enter, t_split); a ray along the \
         split itself: both, each with (t_enter, t_exit)",
    ),
    line(12, 1, "return hit and best"),
];

/// The scene's columns and rows (world units; one cell each).
const SCENE_W: i64 = 24;
const SCENE_H: i64 = 16;
/// The tree's panel: from this x to the screen's right edge.
const TREE_X0: f64 = SCENE_W as f64 + 1.0;
/// The whole screen: the scene, a column between, the tree.
const SCREEN_W: i64 = SCENE_W + 17;
/// Where the tree's title is drawn (its middle: on a phone its text is two rows high, and a
/// title any higher would not fit under the grid's top edge and be moved over the root).
const TITLE_Y: f64 = 14.6;
/// Where the root is drawn, and the lowest row the tree may use.
const TREE_TOP: f64 = 12.4;
const TREE_BOTTOM: f64 = 0.4;
/// The most nodes one level of the drawn tree holds; deeper levels are left out.
const LEVEL_MOST: usize = 32;
/// The least room, in cells between neighbouring leaves, for every node to be numbered.
const ROOM_TO_NUMBER: f64 = 1.5;

/// Which hierarchy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Structure {
    /// A bounding volume hierarchy: groups of spheres in boxes that may overlap.
    Bvh,
    /// A k-d tree: cells split by lines, a sphere in every cell it reaches.
    Kd,
}

impl Structure {
    const NAMES: &'static [&'static str] = &["bvh", "kd"];
    fn name(self) -> &'static str {
        match self {
            Self::Bvh => "bvh",
            Self::Kd => "kd",
        }
    }
    /// The listing's lines that skip a node, test a node, and choose the children.
    fn lines(self) -> Lines {
        match self {
            Self::Bvh => Lines {
                last_build: 4,
                pop: 6,
                tested: 7,
                skip: 8,
                children: 10,
            },
            Self::Kd => Lines {
                last_build: 3,
                pop: 5,
                tested: 5,
                skip: 6,
                children: 8,
            },
        }
    }
}

/// The listing lines the marks and the quiz read, by what they do.
struct Lines {
    last_build: u32,
    pop: u32,
    tested: u32,
    skip: u32,
    children: u32,
}

const SPLITS: &[&str] = &["median", "sah"];

/// The lesson's inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Hierarchy {
    /// Which hierarchy.
    pub structure: Structure,
    /// How the hierarchy splits a node's spheres (the k-d tree always at the median).
    pub split: Split,
    /// How many spheres.
    pub count: i64,
    /// The scene's seed.
    pub seed: i64,
    /// The most spheres a leaf holds.
    pub leaf: i64,
    /// The ray, in the plane z = 0.
    pub ray: Ray,
}

impl Default for Hierarchy {
    fn default() -> Self {
        Self {
            structure: Structure::Bvh,
            split: Split::Median,
            count: 12,
            seed: 1,
            leaf: 2,
            ray: Ray {
                origin: DVec3::new(0.5, 3.5, 0.0),
                dir: DVec3::new(2.0, 0.35, 0.0),
            },
        }
    }
}

/// The spheres of a scene: `count` of them, their centres on hundredths inside the scene, their
/// radii shrinking as the scene fills so that a crowded scene stays a scene of separate things.
pub fn scene(count: i64, seed: i64) -> Vec<Sphere> {
    let n = count.max(1);
    let (w, h) = (SCENE_W as f64, SCENE_H as f64);
    let size = (0.55 * (w * h / n as f64).sqrt()).min(1.6);
    let hundredths = |v: f64| (v * 100.0).round() / 100.0;
    (0..n)
        .map(|k| {
            let u = |axis: i64| hash01(k, axis, 0x2_1b5, seed);
            Sphere {
                x: hundredths(1.0 + u(0) * (w - 3.0)),
                y: hundredths(1.0 + u(1) * (h - 3.0)),
                r: hundredths(size * (0.35 + 0.65 * u(2))).max(0.01),
            }
        })
        .collect()
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "hierarchy",
    section: "2.1",
    title: "Spatial hierarchies: BVH and k-d tree",
    resizable: false,
    listed_by: &[],
    versions: &[
        Version {
            caption: "§2.1 — a bounding volume hierarchy, built and traversed (the app's listing)",
            listing: &BVH_LISTING,
        },
        Version {
            caption: "§2.1 — a k-d tree, built and traversed (the app's listing)",
            listing: &KD_LISTING,
        },
    ],
    notes: &[
        "§2.1 says a ray tracer's speed rests on its spatial hierarchy and names k-d trees, but \
         gives no listing: these two are the app's own. The scene is spheres seen from above \
         in the plane z = 0, so a sphere is a circle and a box is its x and y slabs.",
        "The steps build the structure first, node by node (the current node's box or cell is \
         thick, its split dashed), then send the ray through it. In the tree on the right the \
         orange dot is this step's node, blue dots are on the stack, green ones were visited \
         (or, while building, made), a cross marks a node skipped with everything below it, \
         and grey ones are not reached.",
        "Early exit: once a hit is found, a node whose interval starts beyond it (t_enter > \
         best) cannot hold a nearer hit, so it is skipped whole. Popping the near child first \
         makes that likely. The counts of node and sphere tests are beside brute force's, \
         which tests every sphere.",
        "A hierarchy's boxes may overlap, and each sphere is in one leaf; a k-d tree's cells \
         do not overlap, and a sphere reaching across a split is in both cells, so it may be \
         tested twice.",
        "With split = sah (the hierarchy's choice; the k-d tree always splits at the median), \
         line 3 weighs each cut by C = 1 + (P_L·N_L + P_R·N_R) ÷ P: one \
         box test, then each side's sphere count times the chance a ray through the parent \
         also crosses that side's box, which in the plane is the ratio of perimeters P. For a \
         node of 24 spheres or fewer it lists C for every cut on x and on y (after the first \
         1, 2, … centres in order) and takes the least; as a leaf the node would cost N.",
        "Equal hits (two spheres met at the same t) go to the lower index, as brute force \
         finds them: the hierarchy skips only beyond the best hit, never at it.",
    ],
};

impl Hierarchy {
    /// The structure built on the current inputs, made once per scene and kept.
    fn built(&self) -> Rc<Built> {
        let key = format!(
            "{}|{:?}|{}|{}|{}",
            self.structure.name(),
            self.split,
            self.count,
            self.seed,
            self.leaf
        );
        super::remembered(&BUILT, key, || Rc::new(Built::new(self)))
    }

    /// The ray's part inside the scene, as `[t_in, t_out]`.
    fn in_scene(&self) -> Option<(f64, f64)> {
        let scene = Aabb {
            min: [-0.5, -0.5],
            max: [SCENE_W as f64 - 0.5, SCENE_H as f64 - 0.5],
        };
        scene.interval(self.ray)
    }

    fn along(&self, t: f64) -> [f64; 2] {
        let (o, d) = (self.ray.origin, self.ray.dir);
        [o.x + t * d.x, o.y + t * d.y]
    }

    /// The ray's marks: the half-line to the scene's edge, `rd` as an arrow, and `span` (an
    /// interval of t) thick along it.
    fn ray_marks(&self, span: Option<(f64, f64)>) -> Vec<Mark> {
        let o = [self.ray.origin.x, self.ray.origin.y];
        let mut marks = Vec::new();
        if let Some((_, out)) = self.in_scene() {
            marks.push(Mark::segment(o, self.along(out), Role::Extension));
            if let Some((a, b)) = span {
                let (a, b) = (a.max(0.0), b.min(out));
                if a <= b {
                    marks.push(Mark::segment(self.along(a), self.along(b), Role::Focus));
                }
            }
        }
        marks.push(Mark::arrow(o, self.along(1.0), "rd", Role::Increment));
        marks
    }
}

/// The corners of box `b`, closed.
fn outline(b: &Aabb, role: Role) -> Mark {
    let (a, c) = (b.min, b.max);
    Mark::Polyline {
        points: vec![
            [a[0], a[1]],
            [c[0], a[1]],
            [c[0], c[1]],
            [a[0], c[1]],
            [a[0], a[1]],
        ],
        role,
    }
}

/// A circle drawn as a thick polygon, for the sphere a step tests.
fn thick_circle(s: &Sphere) -> Mark {
    let points = (0..=32)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 32.0;
            [s.x + s.r * a.cos(), s.y + s.r * a.sin()]
        })
        .collect();
    Mark::Polyline {
        points,
        role: Role::Focus,
    }
}

/// Node ids held in a list variable of `step`.
fn ids(step: &Step, name: &str) -> Vec<usize> {
    match step.var(name) {
        Some(Value::Numbers(v)) => v.iter().map(|&x| x as usize).collect(),
        _ => Vec::new(),
    }
}

fn int(step: &Step, name: &str) -> Option<usize> {
    match step.var(name) {
        Some(Value::Int(v)) => usize::try_from(*v).ok(),
        _ => None,
    }
}

fn pair(step: &Step, name: &str) -> Option<(f64, f64)> {
    match step.var(name) {
        Some(Value::Numbers(v)) if v.len() == 2 => Some((v[0], v[1])),
        _ => None,
    }
}

fn number(step: &Step, name: &str) -> Option<f64> {
    match step.var(name) {
        Some(Value::Num(v)) => Some(*v),
        _ => None,
    }
}

/// The colours of the tree's dots.
/// (Okabe and Ito's colours, told apart with either colour vision and on the light or the
/// dark canvas; grey, the nodes not reached, recedes on both.)
const NOT_REACHED: [f64; 3] = [0.6, 0.6, 0.6];
const VISITED: [f64; 3] = [0.0, 0.620, 0.451];
const ON_STACK: [f64; 3] = [0.0, 0.447, 0.698];
const CURRENT: [f64; 3] = [0.902, 0.624, 0.0];

impl Lesson for Hierarchy {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn version(&self) -> usize {
        match self.structure {
            Structure::Bvh => 0,
            Structure::Kd => 1,
        }
    }
    fn caption(&self) -> &'static str {
        match (self.structure, self.split) {
            (Structure::Bvh, Split::Sah) => {
                "§2.1 — a bounding volume hierarchy split by the surface area heuristic (the app's listing)"
            }
            _ => self.about().version(self.version()).caption,
        }
    }
    fn screen(&self) -> Screen {
        Screen::new(SCREEN_W, SCENE_H)
    }
    fn grid_columns(&self) -> i64 {
        SCENE_W
    }
    fn inputs(&self) -> Vec<Param> {
        let mut p = vec![Param::choice(
            "structure",
            self.structure.name(),
            Structure::NAMES,
            "bvh: a bounding volume hierarchy (groups of spheres in boxes); kd: a k-d tree \
             (the plane cut into cells)",
        )];
        if self.structure == Structure::Bvh {
            p.push(Param::choice(
                "split",
                match self.split {
                    Split::Median => "median",
                    Split::Sah => "sah",
                },
                SPLITS,
                "how a node's spheres are parted: at the median centre along the longer side, \
                 or where the surface area heuristic's cost is least",
            ));
        }
        p.extend([
            Param::int("count", self.count, "1..4096", "how many spheres"),
            Param::int("seed", self.seed, "0..1000000", "the scene's random seed"),
            Param::int("leaf", self.leaf, "1..16", "the most spheres a leaf holds"),
            Param::num("ox", self.ray.origin.x, "0..23", "x of the ray's origin ro"),
            Param::num("oy", self.ray.origin.y, "0..15", "y of the ray's origin ro"),
            Param::num(
                "dx",
                self.ray.dir.x,
                "-100..100",
                "x of the ray's direction rd (need not be unit length)",
            ),
            Param::num(
                "dy",
                self.ray.dir.y,
                "-100..100",
                "y of the ray's direction rd",
            ),
        ]);
        p
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let mut next = self.clone();
        let (w, h) = ((SCENE_W - 1) as f64, (SCENE_H - 1) as f64);
        match name {
            "structure" => {
                next.structure = match parse_choice(name, text, Structure::NAMES)? {
                    "kd" => Structure::Kd,
                    _ => Structure::Bvh,
                }
            }
            "split" => {
                next.split = match parse_choice(name, text, SPLITS)? {
                    "sah" => Split::Sah,
                    _ => Split::Median,
                }
            }
            "count" => next.count = parse_int(name, text, 1..=4096)?,
            "seed" => next.seed = parse_int(name, text, 0..=1_000_000)?,
            "leaf" => next.leaf = parse_int(name, text, 1..=16)?,
            "ox" => next.ray.origin.x = parse_num_in(name, text, 0.0, w)?,
            "oy" => next.ray.origin.y = parse_num_in(name, text, 0.0, h)?,
            "dx" => next.ray.dir.x = parse_num_in(name, text, -100.0, 100.0)?,
            "dy" => next.ray.dir.y = parse_num_in(name, text, -100.0, 100.0)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        if next.ray.dir.x == 0.0 && next.ray.dir.y == 0.0 {
            return Err(format!(
                "{name}: rd would be (0, 0), which points nowhere; set the other component first"
            ));
        }
        *self = next;
        Ok(())
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let prims = scene(self.count, self.seed);
        let leaf = self.leaf.max(1) as usize;
        match self.structure {
            Structure::Bvh => {
                let bvh = Bvh::build(&prims, self.split, leaf, &mut trace);
                bvh.traverse(&prims, self.ray, &mut trace);
            }
            Structure::Kd => {
                let kd = KdTree::build(&prims, leaf, &mut trace);
                kd.traverse(&prims, self.ray, &mut trace);
            }
        }
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        let built = self.built();
        let found = built.traverse(self.ray);
        Some(serde_json::json!({
            "t": found.hit.map(|h| h.0),
            "object": found.hit.map(|h| h.1),
            "node_tests": found.node_tests,
            "primitive_tests": found.primitive_tests,
            "brute_force_tests": built.prims.len(),
        }))
    }
    fn handles(&self) -> Vec<Handle> {
        let o = [self.ray.origin.x, self.ray.origin.y];
        vec![
            Handle::new("ro", o, [0.9, 0.15, 0.1]),
            Handle::new("ro + rd", self.along(1.0), [0.902, 0.624, 0.0]),
        ]
    }
    /// The origin stays in the scene; the tip of rd too, and never on the origin.
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        let (w, h) = ((SCENE_W - 1) as f64, (SCENE_H - 1) as f64);
        drag_ray(
            &mut self.ray,
            index,
            [to[0].clamp(0.0, w), to[1].clamp(0.0, h)],
        );
    }
    fn input_marks(&self) -> Vec<Mark> {
        let built = self.built();
        let mut marks: Vec<Mark> = built
            .prims
            .iter()
            .map(|s| Mark::circle([s.x, s.y], s.r, Role::Ideal))
            .collect();
        marks.extend(self.ray_marks(None));
        marks
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let built = self.built();
        let lines = self.structure.lines();
        let building = step.line <= lines.last_build;
        let node = int(step, "node");
        let stack = ids(step, "stack");
        let visited = ids(step, "visited");
        let skipped = ids(step, "skipped");
        let below_skipped: Vec<usize> = skipped.iter().flat_map(|&n| built.subtree(n)).collect();
        // Which nodes exist at this step: while building, those made so far (a node is made
        // before its children, so their numbers are at most the current one).
        let made = |n: usize| !building || node.is_some_and(|c| n <= c);
        let drawn = |n: usize| built.nodes[n].depth <= built.drawn_depth;

        let mut marks = vec![Mark::segment(
            [TREE_X0 - 0.5, -0.5],
            [TREE_X0 - 0.5, SCENE_H as f64 - 0.5],
            Role::Ideal,
        )];
        // The spheres.
        marks.extend(
            built
                .prims
                .iter()
                .map(|s| Mark::circle([s.x, s.y], s.r, Role::Ideal)),
        );
        // The boxes (hierarchy) or the splits (k-d tree) made so far, down to the drawn
        // levels; the nodes the step names whatever their depth.
        let named = |n: usize| Some(n) == node || stack.contains(&n) || skipped.contains(&n);
        for (n, v) in built.nodes.iter().enumerate() {
            if !made(n) || !(drawn(n) || named(n)) {
                continue;
            }
            match self.structure {
                Structure::Bvh => {
                    let role = if stack.contains(&n) {
                        Role::Boundary
                    } else {
                        Role::Extension
                    };
                    if Some(n) != node {
                        marks.push(outline(&v.bounds, role));
                    }
                }
                Structure::Kd => {
                    if let (Some((axis, at)), true) = (v.split, !building || Some(n) != node) {
                        let b = v.bounds;
                        let (from, to) = if axis == 0 {
                            ([at, b.min[1]], [at, b.max[1]])
                        } else {
                            ([b.min[0], at], [b.max[0], at])
                        };
                        marks.push(Mark::segment(from, to, Role::Ideal));
                    }
                    if stack.contains(&n) {
                        marks.push(outline(&v.bounds, Role::Boundary));
                    }
                }
            }
        }
        // Skipped nodes: a cross where the ray enters their box or cell, beyond the best hit
        // (a box the ray misses has no such point; the tree shows it crossed out).
        for &n in &skipped {
            if let Some((enter, _)) = built.nodes.get(n).and_then(|v| v.bounds.interval(self.ray)) {
                let word = if Some(n) == node { "skipped" } else { "" };
                marks.push(Mark::point(self.along(enter), word, Role::Boundary));
            }
        }
        // The current node: its box or cell thick, and while building its split dashed.
        if let Some(v) = node.and_then(|n| built.nodes.get(n)) {
            marks.push(outline(&v.bounds, Role::Focus));
            if let (true, Some(at)) = (building, number(step, "split")) {
                let axis = usize::from(matches!(step.var("axis"), Some(Value::Text("y"))));
                let b = v.bounds;
                let (from, to) = if axis == 0 {
                    ([at, b.min[1]], [at, b.max[1]])
                } else {
                    ([b.min[0], at], [b.max[0], at])
                };
                marks.push(Mark::segment(from, to, Role::Boundary));
                let mid = [0.5 * (from[0] + to[0]), 0.5 * (from[1] + to[1])];
                marks.push(Mark::label(
                    [mid[0] + 0.2, mid[1] + 0.25],
                    format!(
                        "split {} = {}",
                        if axis == 0 { "x" } else { "y" },
                        fmt_num(at)
                    )
                    .into(),
                ));
            }
        }
        // A leaf's spheres as it is made, and the sphere a step tests.
        if building {
            for i in ids(step, "leaf") {
                if let Some(s) = built.prims.get(i) {
                    marks.push(thick_circle(s));
                }
            }
        } else if let Some(s) = int(step, "prim").and_then(|i| built.prims.get(i)) {
            marks.push(thick_circle(s));
        }
        // The ray, its interval in the current node, and the best hit so far.
        if !building {
            marks.extend(self.ray_marks(pair(step, "[t_enter, t_exit]")));
            if let (Some(best), Some(_)) = (number(step, "best t"), int(step, "hit")) {
                if best.is_finite() {
                    marks.push(Mark::point(self.along(best), "hit", Role::Current));
                }
            }
        }
        // The tree.
        let title = match (self.structure, self.split) {
            (Structure::Kd, _) => "k-d tree",
            (Structure::Bvh, Split::Median) => "BVH (median)",
            (Structure::Bvh, Split::Sah) => "BVH (SAH)",
        };
        marks.push(Mark::label([TREE_X0, TITLE_Y], title.into()));
        for (n, v) in built.nodes.iter().enumerate() {
            let (Some(p), Some([l, r])) = (built.at[n], v.children) else {
                continue;
            };
            for c in [l, r] {
                if let (Some(q), true) = (built.at[c], made(c)) {
                    let role = if below_skipped.contains(&c) {
                        Role::Extension
                    } else {
                        Role::Ideal
                    };
                    marks.push(Mark::segment(p, q, role));
                }
            }
        }
        // Every node numbered when there is room; else only those the variables name. A node
        // the step or its variables name (the step's node, the near and far child, the stack,
        // the skipped, the visited, in that order) is always numbered, moved off with a
        // leader line where its place is taken; any other number is a tag, drawn only where it
        // fits beside its dot (on a phone many do not).
        let numbered = built.roomy;
        let near_far = [int(step, "near"), int(step, "far")];
        let mut tags: Vec<(u8, usize, [f64; 2])> = Vec::new();
        for (n, p) in built.at.iter().enumerate() {
            let Some(p) = *p else { continue };
            if !made(n) {
                continue;
            }
            let (rgb, radius) = if Some(n) == node {
                (CURRENT, 0.42)
            } else if stack.contains(&n) {
                (ON_STACK, 0.3)
            } else if visited.contains(&n) || (building && made(n)) {
                (VISITED, 0.26)
            } else {
                (NOT_REACHED, 0.26)
            };
            marks.push(Mark::Dot { at: p, radius, rgb });
            // A cross, without the word: beside a crowd of numbers, "skipped" read as naming
            // the neighbour's (the sentence and the variables say which node it is).
            if skipped.contains(&n) {
                marks.push(Mark::point(p, "", Role::Boundary));
            }
            let rank = if Some(n) == node {
                0
            } else if near_far.contains(&Some(n)) {
                1
            } else if stack.contains(&n) {
                2
            } else if skipped.contains(&n) {
                3
            } else if visited.contains(&n) {
                4
            } else {
                5
            };
            if numbered || rank < 5 {
                tags.push((rank, n, [p[0] + radius + 0.05, p[1] + 0.15]));
            }
        }
        // A node deeper than the drawing: said in words under the title.
        let under_title = [TREE_X0, TITLE_Y - 0.7];
        if let Some(n) = node.filter(|&n| built.at.get(n).is_some_and(Option::is_none)) {
            marks.push(Mark::label(
                under_title,
                // (Short: the panel is some 40 characters wide on a laptop.)
                format!("node {n} (depth {}) is not drawn", built.nodes[n].depth).into(),
            ));
        } else if built.cut {
            marks.push(Mark::label(
                under_title,
                format!("levels below depth {} not drawn", built.drawn_depth).into(),
            ));
        }
        // (Last, so that no caption gives way to a number.)
        tags.sort_by_key(|&(rank, n, _)| (rank, n));
        marks.extend(tags.into_iter().map(|(rank, n, at)| {
            if rank < 5 {
                Mark::label(at, n.to_string().into())
            } else {
                Mark::tag(at, n.to_string().into())
            }
        }));
        marks
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<Question> {
        self.quiz(trace, k)
    }
}
