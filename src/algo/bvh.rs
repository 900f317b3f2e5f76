//! §2.1's spatial hierarchy: a bounding volume hierarchy over spheres, built and traversed,
//! in the plane z = 0 seen from above (every sphere's centre and the ray lie in it, so a
//! sphere is the circle it cuts, and a box is its x and y slabs).
//!
//! The listing (the lesson's; §2.1 names hierarchies but gives none):
//!
//! ```text
//!    Build(prims):
//!  1   box ⇐ the bounds of the prims' boxes
//!  2   if |prims| ≤ leaf size: a leaf holding prims
//!  3   else: axis and split: the longer side of the centres' bounds at their median
//!            (split = sah: the cheapest cut, C = 1 + (P_L·N_L + P_R·N_R) / P)
//!  4         left ⇐ Build(centres before the split); right ⇐ Build(the rest)
//!    Traverse(ray):
//!  5   stack ⇐ [root]; best ⇐ ∞; hit ⇐ none
//!  6   while the stack is not empty: node ⇐ pop
//!  7     [t_enter, t_exit] ⇐ the slab test of the ray and node's box (ray–AABB)
//!  8     if the box is missed, or t_enter > best: skip node and all below it
//!  9     if node is a leaf: for each prim: t ⇐ ray–sphere; if t < best: best ⇐ t, hit ⇐ prim
//! 10     else: push the far child, then the near child (the near one is popped first)
//! 11   return hit and best
//! ```
//!
//! Choices the listing makes, each for a reason a student meets:
//! - A box is a sphere's `[c − r, c + r]` on each axis, widened by a billionth of `|c| + r`
//!   ([`Aabb::of_sphere`]): computed in floating point, `c − r` can round inward, and a ray
//!   grazing the sphere would then miss its box, or enter it after its hit, and the hierarchy
//!   would lose a hit that brute force finds. (The margin covers the rounding of rays that
//!   start within a thousand times the scene's size: the lesson's rays start on its screen.)
//! - The near child is the one on the ray's side of the split: the left (lower) child when the
//!   ray's direction along the split axis is ≥ 0. Popped first, its hits can make the far
//!   child's entry lie beyond the best hit, and line 8 then skips the far child whole.
//! - Line 8 skips only when `t_enter > best`, never at equality, and line 9 takes a hit at the
//!   same `t` when its index is lower: the hierarchy then finds exactly the hit brute force
//!   finds (the nearest, and of equal ones the first), not merely one as near.
//! - The surface area heuristic, in the plane, weighs a child by its box's perimeter: the
//!   chance that a random line crossing a convex region also crosses a convex part of it is the
//!   ratio of their perimeters (Cauchy–Crofton), as in space it is the ratio of surface areas.

use glam::DVec3;

use super::rays::{ray_sphere, slab, Ray};
use crate::trace::{Recorder, Value, Var};

/// A sphere of centre `(x, y, 0)` and radius `r`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// The centre's x.
    pub x: f64,
    /// The centre's y.
    pub y: f64,
    /// The radius (positive).
    pub r: f64,
}

impl Sphere {
    /// Where the ray first meets the sphere (`t ≥ 0`, in units of the ray's direction), by
    /// Algorithm 2.1 as `ray-sphere` runs it.
    pub fn hit(&self, ray: Ray) -> Option<f64> {
        ray_sphere(ray, DVec3::new(self.x, self.y, 0.0), self.r, &mut ()).ok()
    }
}

/// An axis-aligned box in the plane: `min ≤ max` on x and y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The lower corner.
    pub min: [f64; 2],
    /// The upper corner.
    pub max: [f64; 2],
}

impl Aabb {
    /// No box: the bounds of nothing, which any box's union replaces.
    pub const EMPTY: Self = Self {
        min: [f64::INFINITY; 2],
        max: [f64::NEG_INFINITY; 2],
    };

    /// A sphere's box, widened past the rounding of `c ± r` (see the module's doc).
    pub fn of_sphere(s: &Sphere) -> Self {
        let pad = |c: f64| (c.abs() + s.r) * 1e-9;
        Self {
            min: [s.x - s.r - pad(s.x), s.y - s.r - pad(s.y)],
            max: [s.x + s.r + pad(s.x), s.y + s.r + pad(s.y)],
        }
    }

    /// The smallest box holding both.
    pub fn union(&self, o: &Self) -> Self {
        Self {
            min: [self.min[0].min(o.min[0]), self.min[1].min(o.min[1])],
            max: [self.max[0].max(o.max[0]), self.max[1].max(o.max[1])],
        }
    }

    /// The box grown to hold point `p`.
    pub fn with_point(&self, p: [f64; 2]) -> Self {
        Self {
            min: [self.min[0].min(p[0]), self.min[1].min(p[1])],
            max: [self.max[0].max(p[0]), self.max[1].max(p[1])],
        }
    }

    /// Whether `o` lies inside.
    pub fn holds(&self, o: &Self) -> bool {
        (0..2).all(|k| self.min[k] <= o.min[k] && o.max[k] <= self.max[k])
    }

    /// Its perimeter (0 for no box).
    pub fn perimeter(&self) -> f64 {
        let w = (self.max[0] - self.min[0]).max(0.0);
        let h = (self.max[1] - self.min[1]).max(0.0);
        2.0 * (w + h)
    }

    /// The ray's parameter interval `[t_enter, t_exit]` inside the box, from `t = 0` on: the
    /// x and y slabs of `ray-aabb` (§2.3), or `None` when the ray misses.
    pub fn interval(&self, ray: Ray) -> Option<(f64, f64)> {
        let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
        for k in 0..2 {
            let (a, b) = slab(ray.origin[k], ray.dir[k], self.min[k], self.max[k]).ok()?;
            lo = lo.max(a);
            hi = hi.min(b);
            if lo > hi {
                return None;
            }
        }
        Some((lo, hi))
    }
}

/// How a node's primitives are split between its children.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// At the median centre along the longer side of the centres' bounds.
    Median,
    /// Where the surface area heuristic's cost is least (perimeters in the plane).
    Sah,
}

/// One node of a [`Bvh`].
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// The box holding every primitive below it.
    pub bounds: Aabb,
    /// A leaf's primitives, or an inner node's children.
    pub kind: Kind,
    /// How deep it is (the root is 0).
    pub depth: u32,
}

/// A [`Node`]'s contents.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// The indices of the primitives it holds.
    Leaf(Vec<usize>),
    /// Its children (indices into [`Bvh::nodes`]), the lower side first, and the axis (0 for
    /// x, 1 for y) and position of the split between them.
    Inner {
        /// The child on the lower side of the split.
        left: usize,
        /// The child on the upper side.
        right: usize,
        /// 0 for x, 1 for y.
        axis: usize,
        /// Where the split is, along the axis (between the two sides' centres).
        at: f64,
    },
}

/// A bounding volume hierarchy: its nodes, the root first, each parent before its children.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    /// The nodes.
    pub nodes: Vec<Node>,
}

/// What a traversal found and what it cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Found {
    /// The nearest hit: its `t` and the primitive's index.
    pub hit: Option<(f64, usize)>,
    /// Slab tests made (one per node popped).
    pub node_tests: usize,
    /// Ray–sphere tests made.
    pub primitive_tests: usize,
}

impl Found {
    /// Nothing found, nothing tested.
    pub const NONE: Self = Self {
        hit: None,
        node_tests: 0,
        primitive_tests: 0,
    };

    /// The best `t` so far (∞ before any hit).
    pub fn best(&self) -> f64 {
        self.hit.map_or(f64::INFINITY, |h| h.0)
    }

    /// Tests sphere `i` (a leaf's line), keeping its hit when it is nearer than the best, or
    /// as near with a lower index; gives its `t`, if it is hit.
    pub fn test(&mut self, prims: &[Sphere], i: usize, ray: Ray) -> Option<f64> {
        self.primitive_tests += 1;
        let t = prims[i].hit(ray);
        let better = t.is_some_and(|t| match self.hit {
            None => true,
            Some((b, j)) => t < b || (t == b && i < j),
        });
        if better {
            self.hit = t.map(|t| (t, i));
        }
        t
    }

    /// The variables every traversal step ends with: `stack` (node indices), then `extra`,
    /// then the best t, the hit, the nodes visited and skipped so far, and the counts.
    pub fn vars(
        &self,
        stack: impl Iterator<Item = usize>,
        walk: &Walk,
        extra: Vec<Var>,
    ) -> Vec<Var> {
        let list = |ids: &[usize]| Value::Numbers(ids.iter().map(|&n| n as f64).collect());
        let mut v = vec![("stack", Value::Numbers(stack.map(|n| n as f64).collect()))];
        v.extend(extra);
        v.push(("best t", Value::Num(self.best())));
        v.push((
            "hit",
            self.hit
                .map_or(Value::Text("none"), |h| Value::Int(h.1 as i64)),
        ));
        v.push(("visited", list(&walk.visited)));
        v.push(("skipped", list(&walk.skipped)));
        v.push(("node tests", Value::Int(self.node_tests as i64)));
        v.push(("primitive tests", Value::Int(self.primitive_tests as i64)));
        v
    }

    /// The last step's variables (line `line`): the hit, the counts, and brute force's count
    /// beside them (`n`, every primitive tested once).
    pub fn last_vars(&self, walk: &Walk, n: usize) -> Vec<Var> {
        let mut v = self.vars(std::iter::empty(), walk, vec![]);
        v.push(("brute force tests", Value::Int(n as i64)));
        v
    }
}

/// The nodes a traversal has been through so far, for the drawing: those it went into (their
/// box or cell reached before the best hit), and those it skipped with all below them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Walk {
    /// Popped and gone into, in order.
    pub visited: Vec<usize>,
    /// Popped and skipped, in order.
    pub skipped: Vec<usize>,
}

/// The most primitives a node may hold for its step to list the SAH's cost of every cut.
pub const SAH_COSTS_SHOWN: usize = 24;

/// The SAH cost of a node's traversal against one primitive test (line 3).
pub const TRAVERSAL_COST: f64 = 1.0;

/// The primitives' indices sorted by their centres along `axis` (ties by index, so that a
/// build is the same on every machine).
fn sorted(prims: &[Sphere], ids: &[usize], axis: usize) -> Vec<usize> {
    let centre = |i: usize| if axis == 0 { prims[i].x } else { prims[i].y };
    let mut out = ids.to_vec();
    out.sort_by(|&a, &b| centre(a).total_cmp(&centre(b)).then(a.cmp(&b)));
    out
}

/// The SAH's cost of cutting `ordered` after its first `i`: `1 + (P_L·N_L + P_R·N_R) / P`.
fn sah_costs(prims: &[Sphere], ordered: &[usize], parent: f64) -> Vec<f64> {
    let n = ordered.len();
    let boxes: Vec<Aabb> = ordered
        .iter()
        .map(|&i| Aabb::of_sphere(&prims[i]))
        .collect();
    let mut right = vec![Aabb::EMPTY; n + 1];
    for k in (0..n).rev() {
        right[k] = right[k + 1].union(&boxes[k]);
    }
    let mut left = Aabb::EMPTY;
    let mut costs = vec![f64::INFINITY; n + 1];
    for i in 1..n {
        left = left.union(&boxes[i - 1]);
        costs[i] = TRAVERSAL_COST
            + (left.perimeter() * i as f64 + right[i].perimeter() * (n - i) as f64)
                / parent.max(f64::MIN_POSITIVE);
    }
    costs
}

impl Bvh {
    /// Builds the hierarchy over `prims`, leaves holding at most `leaf_size` of them (at least
    /// one), recording lines 1–4 for each node, depth first.
    pub fn build<R: Recorder>(
        prims: &[Sphere],
        split: Split,
        leaf_size: usize,
        rec: &mut R,
    ) -> Self {
        let mut bvh = Self { nodes: Vec::new() };
        let ids: Vec<usize> = (0..prims.len()).collect();
        bvh.build_node(prims, &ids, split, leaf_size.max(1), 0, rec);
        bvh
    }

    fn build_node<R: Recorder>(
        &mut self,
        prims: &[Sphere],
        ids: &[usize],
        split: Split,
        leaf_size: usize,
        depth: u32,
        rec: &mut R,
    ) -> usize {
        let me = self.nodes.len();
        let bounds = ids
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.union(&Aabb::of_sphere(&prims[i])));
        self.nodes.push(Node {
            bounds,
            kind: Kind::Leaf(ids.to_vec()),
            depth,
        });
        let head = |extra: Vec<Var>| {
            let mut v = vec![
                ("node", Value::Int(me as i64)),
                ("depth", Value::Int(i64::from(depth))),
                ("prims", Value::Int(ids.len() as i64)),
                ("box min", Value::xy(bounds.min)),
                ("box max", Value::xy(bounds.max)),
            ];
            v.extend(extra);
            v
        };
        rec.step(1, || head(vec![]));
        let centres = ids
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.with_point([prims[i].x, prims[i].y]));
        let flat = (0..2).all(|k| centres.max[k] <= centres.min[k]);
        if ids.len() <= leaf_size || flat || rec.is_full() {
            rec.step(2, || {
                head(vec![(
                    "leaf",
                    Value::Numbers(ids.iter().map(|&i| i as f64).collect()),
                )])
            });
            return me;
        }
        let (axis, ordered, cut, cost) = match split {
            Split::Median => {
                let axis =
                    usize::from(centres.max[1] - centres.min[1] > centres.max[0] - centres.min[0]);
                let ordered = sorted(prims, ids, axis);
                (axis, ordered, ids.len() / 2, None)
            }
            Split::Sah => {
                let parent = bounds.perimeter();
                let mut best: Option<(f64, usize, Vec<usize>, usize)> = None;
                let mut by_cut: [Vec<f64>; 2] = Default::default();
                for (axis, by_cut) in by_cut.iter_mut().enumerate() {
                    let ordered = sorted(prims, ids, axis);
                    let costs = sah_costs(prims, &ordered, parent);
                    for (i, &c) in costs.iter().enumerate() {
                        if best.as_ref().is_none_or(|b| c < b.0) {
                            best = Some((c, axis, ordered.clone(), i));
                        }
                    }
                    // The cost of each cut, after the first 1, 2, … of the sorted centres.
                    *by_cut = costs[1..ids.len()].to_vec();
                }
                let (c, axis, ordered, cut) = best.expect("two primitives or more");
                (axis, ordered, cut, Some((c, by_cut)))
            }
        };
        let centre = |i: usize| if axis == 0 { prims[i].x } else { prims[i].y };
        let at = 0.5 * (centre(ordered[cut - 1]) + centre(ordered[cut]));
        rec.step(3, || {
            let mut v = vec![
                ("axis", Value::Text(if axis == 0 { "x" } else { "y" })),
                ("split", Value::Num(at)),
                ("left", Value::Int(cut as i64)),
                ("right", Value::Int((ordered.len() - cut) as i64)),
            ];
            if let Some((c, by_cut)) = &cost {
                v.push(("cost C", Value::Num(*c)));
                v.push(("as a leaf", Value::Num(ids.len() as f64)));
                // Every cut's cost, while the lists are short enough to read.
                if ids.len() <= SAH_COSTS_SHOWN {
                    v.push(("C by cut, x", Value::Numbers(by_cut[0].clone())));
                    v.push(("C by cut, y", Value::Numbers(by_cut[1].clone())));
                }
            }
            head(v)
        });
        rec.step(4, || head(vec![]));
        let left = self.build_node(prims, &ordered[..cut], split, leaf_size, depth + 1, rec);
        let right = self.build_node(prims, &ordered[cut..], split, leaf_size, depth + 1, rec);
        self.nodes[me].kind = Kind::Inner {
            left,
            right,
            axis,
            at,
        };
        me
    }

    /// The nearest hit of `ray` among `prims` (those the hierarchy was built over), by lines
    /// 5–11, recording each.
    pub fn traverse<R: Recorder>(&self, prims: &[Sphere], ray: Ray, rec: &mut R) -> Found {
        let mut found = Found::NONE;
        let mut walk = Walk::default();
        if self.nodes.is_empty() {
            rec.step(11, || found.last_vars(&walk, prims.len()));
            return found;
        }
        let mut stack = vec![0_usize];
        let vars = |stack: &[usize], f: &Found, walk: &Walk, extra: Vec<Var>| {
            f.vars(stack.iter().copied(), walk, extra)
        };
        rec.step(5, || vars(&stack, &found, &walk, vec![]));
        while let Some(n) = stack.pop() {
            if rec.is_full() {
                break;
            }
            let node = &self.nodes[n];
            let here = ("node", Value::Int(n as i64));
            rec.step(6, || vars(&stack, &found, &walk, vec![here.clone()]));
            found.node_tests += 1;
            let span = node.bounds.interval(ray);
            let span_var = || match span {
                Some((a, b)) => ("[t_enter, t_exit]", Value::Numbers(vec![a, b])),
                None => ("[t_enter, t_exit]", Value::Text("missed")),
            };
            rec.step(7, || {
                vars(&stack, &found, &walk, vec![here.clone(), span_var()])
            });
            let best = found.best();
            if !span.is_some_and(|(enter, _)| enter <= best) {
                walk.skipped.push(n);
                rec.step(8, || {
                    let why = if span.is_none() {
                        "the box is missed"
                    } else {
                        "it starts beyond the best hit"
                    };
                    vars(
                        &stack,
                        &found,
                        &walk,
                        vec![here.clone(), span_var(), ("why skipped", Value::Text(why))],
                    )
                });
                continue;
            }
            walk.visited.push(n);
            match &node.kind {
                Kind::Leaf(ids) => {
                    for &i in ids {
                        let t = found.test(prims, i, ray);
                        rec.step(9, || {
                            vars(
                                &stack,
                                &found,
                                &walk,
                                vec![
                                    here.clone(),
                                    ("prim", Value::Int(i as i64)),
                                    ("t", t.map_or(Value::Text("miss"), Value::Num)),
                                ],
                            )
                        });
                    }
                }
                Kind::Inner {
                    left, right, axis, ..
                } => {
                    let (near, far) = if ray.dir[*axis] >= 0.0 {
                        (*left, *right)
                    } else {
                        (*right, *left)
                    };
                    stack.push(far);
                    stack.push(near);
                    rec.step(10, || {
                        vars(
                            &stack,
                            &found,
                            &walk,
                            vec![
                                here.clone(),
                                ("near", Value::Int(near as i64)),
                                ("far", Value::Int(far as i64)),
                            ],
                        )
                    });
                }
            }
        }
        rec.step(11, || found.last_vars(&walk, prims.len()));
        found
    }
}

/// The nearest hit by testing every primitive: its `t` and index (the first of equal ones).
pub fn brute_force(prims: &[Sphere], ray: Ray) -> Option<(f64, usize)> {
    let mut best: Option<(f64, usize)> = None;
    for (i, p) in prims.iter().enumerate() {
        if let Some(t) = p.hit(ray) {
            if best.is_none_or(|(b, _)| t < b) {
                best = Some((t, i));
            }
        }
    }
    best
}
