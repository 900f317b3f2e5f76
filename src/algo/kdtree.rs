//! §2.1's other hierarchy: a k-d tree over spheres, in the plane z = 0 seen from above as
//! [`bvh`](super::bvh). Where a bounding volume hierarchy splits the spheres into two groups
//! whose boxes may overlap, a k-d tree splits space into two cells that do not, and a sphere
//! that straddles the plane goes to both.
//!
//! The listing (the lesson's; §2.1 names k-d trees but gives no listing):
//!
//! ```text
//!    Build(cell, prims, depth):
//!  1   if |prims| ≤ leaf size, or depth = the deepest allowed (⌊8 + 1.3 log₂ N⌋ for N
//!      spheres): a leaf holding prims
//!  2   else: axis ⇐ the cell's longer side; split ⇐ the median of the prims' centres on it
//!  3         left ⇐ Build(the cell below the split, the prims whose boxes reach below it)
//!            right ⇐ Build(the cell above it, the prims whose boxes reach above it)
//!    Traverse(ray):
//!  4   [t_enter, t_exit] ⇐ the ray in the root's cell; stack ⇐ [(root, t_enter, t_exit)]
//!  5   while the stack is not empty: (node, t_enter, t_exit) ⇐ pop
//!  6     if t_enter > best: skip node (a hit nearer than its cell is found)
//!  7     if node is a leaf: for each prim: t ⇐ ray–sphere; if t < best: best ⇐ t, hit ⇐ prim
//!  8     else: t_split ⇐ (split − o_axis) ÷ d_axis; near ⇐ the child on the origin's side
//!  9       if the ray never reaches the split in the cell: push (near, t_enter, t_exit)
//! 10       else if it crosses the split before the cell: push (far, t_enter, t_exit)
//! 11       else: push (far, t_split, t_exit), then (near, t_enter, t_split)
//!            (a ray along the split itself: both, each with [t_enter, t_exit])
//! 12   return hit and best
//! ```
//!
//! As in the hierarchy, line 6 skips only beyond the best hit, never at it, and a hit at the
//! same `t` with a lower index is taken, so that the tree finds exactly brute force's hit. A
//! hit found in one leaf may lie beyond that leaf's cell (its sphere reaches further); it is
//! kept, and the cells after it are skipped by line 6 once they start beyond it. A sphere in
//! several leaves is tested once in each (a *mailbox* would remember it; the counts show the
//! cost). A parallel ray (`d_axis = 0`) never crosses the split: line 9, the near child being
//! the side its origin is on (both, when it runs along the plane itself).
//!
//! Building stops, too, when a split would leave every sphere on both sides, and below
//! [`max_depth`]: spheres that all overlap cannot be told apart by any plane.

use super::bvh::{Aabb, Found, Sphere, Walk};
use super::rays::Ray;
use crate::trace::{Recorder, Value, Var};

/// One node of a [`KdTree`].
#[derive(Clone, Debug, PartialEq)]
pub struct KdNode {
    /// The cell: the part of the plane the node stands for.
    pub cell: Aabb,
    /// A leaf's spheres, or an inner node's children and split.
    pub kind: KdKind,
    /// How deep it is (the root is 0).
    pub depth: u32,
}

/// A [`KdNode`]'s contents.
#[derive(Clone, Debug, PartialEq)]
pub enum KdKind {
    /// The indices of the spheres whose boxes reach into the cell.
    Leaf(Vec<usize>),
    /// The split: axis (0 for x, 1 for y), position, and the children below and above it.
    Inner {
        /// 0 for x, 1 for y.
        axis: usize,
        /// Where the splitting line is.
        at: f64,
        /// The child below the split.
        left: usize,
        /// The child above it.
        right: usize,
    },
}

/// A k-d tree: its nodes, the root first, each parent before its children.
#[derive(Clone, Debug, PartialEq)]
pub struct KdTree {
    /// The nodes.
    pub nodes: Vec<KdNode>,
}

/// What line 8 shows of `t_split`: the number, or for a ray parallel to the split (`d = 0`,
/// where the division gives ±∞ or, along the split itself, NaN) why there is none.
fn t_split_var(o: f64, d: f64, at: f64, t_split: f64) -> Value {
    match (d == 0.0, o == at) {
        (false, _) => Value::Num(t_split),
        (true, false) => Value::Text("none: the ray is parallel to the split"),
        (true, true) => Value::Text("none: the ray runs along the split"),
    }
}

/// The deepest a tree over `n` spheres goes: `8 + 1.3 log₂ n`, rounded down (the rule of
/// thumb of Pharr, Jakob and Humphreys' *Physically Based Rendering*).
pub fn max_depth(n: usize) -> u32 {
    (8.0 + 1.3 * (n.max(1) as f64).log2()) as u32
}

impl KdTree {
    /// Builds the tree over `prims` in the bounds of their boxes, leaves holding at most
    /// `leaf_size` (at least one) unless no split helps, recording lines 1–3 for each node.
    pub fn build<R: Recorder>(prims: &[Sphere], leaf_size: usize, rec: &mut R) -> Self {
        let cell = prims
            .iter()
            .fold(Aabb::EMPTY, |b, p| b.union(&Aabb::of_sphere(p)));
        let mut tree = Self { nodes: Vec::new() };
        let ids: Vec<usize> = (0..prims.len()).collect();
        let deepest = max_depth(prims.len());
        tree.build_node(prims, cell, ids, leaf_size.max(1), 0, deepest, rec);
        tree
    }

    #[allow(clippy::too_many_arguments)] // the listing's Build, with the recorder
    fn build_node<R: Recorder>(
        &mut self,
        prims: &[Sphere],
        cell: Aabb,
        ids: Vec<usize>,
        leaf_size: usize,
        depth: u32,
        deepest: u32,
        rec: &mut R,
    ) -> usize {
        let me = self.nodes.len();
        let head = |ids: &[usize], extra: Vec<Var>| {
            let mut v = vec![
                ("node", Value::Int(me as i64)),
                ("depth", Value::Int(i64::from(depth))),
                ("deepest allowed", Value::Int(i64::from(deepest))),
                ("cell min", Value::xy(cell.min)),
                ("cell max", Value::xy(cell.max)),
                ("prims", Value::Int(ids.len() as i64)),
            ];
            v.extend(extra);
            v
        };
        let leaf = |tree: &mut Self, ids: Vec<usize>, why: &'static str, rec: &mut R| {
            rec.step(1, || {
                // The leaf and why it is one next to the node's number: the sentence says them.
                let mut v = head(&ids, Vec::new());
                let prims = Value::Numbers(ids.iter().map(|&i| i as f64).collect());
                v.insert(1, ("a leaf because", Value::Text(why)));
                v.insert(2, ("leaf", prims));
                v
            });
            tree.nodes.push(KdNode {
                cell,
                kind: KdKind::Leaf(ids),
                depth,
            });
            me
        };
        if ids.len() <= leaf_size || depth >= deepest || rec.is_full() {
            let why = if ids.len() <= leaf_size {
                "|prims| ≤ leaf size"
            } else if depth >= deepest {
                "depth = the deepest allowed"
            } else {
                "the recording is full"
            };
            return leaf(self, ids, why, rec);
        }
        let extent = |k: usize| cell.max[k] - cell.min[k];
        let axis = usize::from(extent(1) > extent(0));
        let centre = |i: usize| if axis == 0 { prims[i].x } else { prims[i].y };
        let mut along: Vec<f64> = ids.iter().map(|&i| centre(i)).collect();
        along.sort_by(f64::total_cmp);
        let at = along[along.len() / 2];
        let boxes = |i: usize| Aabb::of_sphere(&prims[i]);
        let below: Vec<usize> = ids
            .iter()
            .copied()
            .filter(|&i| boxes(i).min[axis] <= at)
            .collect();
        let above: Vec<usize> = ids
            .iter()
            .copied()
            .filter(|&i| boxes(i).max[axis] >= at)
            .collect();
        let useless = below.len() == ids.len() && above.len() == ids.len();
        if useless || !(cell.min[axis] < at && at < cell.max[axis]) {
            // No plane through the median parts these spheres: a leaf, however many.
            let why = "no split through the median parts them";
            return leaf(self, ids, why, rec);
        }
        rec.step(2, || {
            head(
                &ids,
                vec![
                    ("axis", Value::Text(if axis == 0 { "x" } else { "y" })),
                    ("split", Value::Num(at)),
                ],
            )
        });
        self.nodes.push(KdNode {
            cell,
            kind: KdKind::Leaf(Vec::new()),
            depth,
        });
        rec.step(3, || {
            head(
                &ids,
                vec![
                    ("below", Value::Int(below.len() as i64)),
                    ("above", Value::Int(above.len() as i64)),
                    (
                        "in both",
                        Value::Int((below.len() + above.len() - ids.len()) as i64),
                    ),
                ],
            )
        });
        let mut lower = cell;
        lower.max[axis] = at;
        let mut upper = cell;
        upper.min[axis] = at;
        let left = self.build_node(prims, lower, below, leaf_size, depth + 1, deepest, rec);
        let right = self.build_node(prims, upper, above, leaf_size, depth + 1, deepest, rec);
        self.nodes[me].kind = KdKind::Inner {
            axis,
            at,
            left,
            right,
        };
        me
    }

    /// The nearest hit of `ray` among `prims` (those the tree was built over), by lines 4–12,
    /// recording each.
    pub fn traverse<R: Recorder>(&self, prims: &[Sphere], ray: Ray, rec: &mut R) -> Found {
        let mut found = Found::NONE;
        let mut walk = Walk::default();
        let vars = |stack: &[(usize, f64, f64)], f: &Found, walk: &Walk, extra: Vec<Var>| {
            f.vars(stack.iter().map(|&(n, _, _)| n), walk, extra)
        };
        let root = self.nodes.first().and_then(|n| n.cell.interval(ray));
        let mut stack: Vec<(usize, f64, f64)> = root.map(|(a, b)| (0, a, b)).into_iter().collect();
        rec.step(4, || {
            let span = match root {
                Some((a, b)) => Value::Numbers(vec![a, b]),
                None => Value::Text("the ray misses every cell"),
            };
            vars(&stack, &found, &walk, vec![("[t_enter, t_exit]", span)])
        });
        while let Some((n, t0, t1)) = stack.pop() {
            if rec.is_full() {
                break;
            }
            found.node_tests += 1;
            let here = |v: &mut Vec<Var>| {
                v.push(("node", Value::Int(n as i64)));
                v.push(("[t_enter, t_exit]", Value::Numbers(vec![t0, t1])));
            };
            let with = |stack: &[(usize, f64, f64)], f: &Found, walk: &Walk, extra: Vec<Var>| {
                let mut v = Vec::new();
                here(&mut v);
                v.extend(extra);
                vars(stack, f, walk, v)
            };
            rec.step(5, || with(&stack, &found, &walk, vec![]));
            if t0 > found.best() {
                walk.skipped.push(n);
                rec.step(6, || {
                    with(
                        &stack,
                        &found,
                        &walk,
                        vec![(
                            "why skipped",
                            Value::Text("its cell starts beyond the best hit"),
                        )],
                    )
                });
                continue;
            }
            walk.visited.push(n);
            match &self.nodes[n].kind {
                KdKind::Leaf(ids) => {
                    for &i in ids {
                        let t = found.test(prims, i, ray);
                        rec.step(7, || {
                            with(
                                &stack,
                                &found,
                                &walk,
                                vec![
                                    ("prim", Value::Int(i as i64)),
                                    ("t", t.map_or(Value::Text("miss"), Value::Num)),
                                ],
                            )
                        });
                    }
                }
                &KdKind::Inner {
                    axis,
                    at,
                    left,
                    right,
                } => {
                    let (o, d) = (ray.origin[axis], ray.dir[axis]);
                    let t_split = (at - o) / d;
                    let near_is_left = o < at || (o == at && d <= 0.0);
                    let (near, far) = if near_is_left {
                        (left, right)
                    } else {
                        (right, left)
                    };
                    rec.step(8, || {
                        with(
                            &stack,
                            &found,
                            &walk,
                            vec![
                                ("t_split", t_split_var(o, d, at, t_split)),
                                ("near", Value::Int(near as i64)),
                                ("far", Value::Int(far as i64)),
                            ],
                        )
                    });
                    if d == 0.0 && o == at {
                        // Along the splitting line itself: both cells hold it.
                        stack.push((far, t0, t1));
                        stack.push((near, t0, t1));
                        rec.step(11, || with(&stack, &found, &walk, vec![]));
                    } else if d == 0.0 || t_split <= 0.0 || t_split > t1 {
                        stack.push((near, t0, t1));
                        rec.step(9, || with(&stack, &found, &walk, vec![]));
                    } else if t_split < t0 {
                        stack.push((far, t0, t1));
                        rec.step(10, || with(&stack, &found, &walk, vec![]));
                    } else {
                        stack.push((far, t_split, t1));
                        stack.push((near, t0, t_split));
                        rec.step(11, || with(&stack, &found, &walk, vec![]));
                    }
                }
            }
        }
        rec.step(12, || found.last_vars(&walk, prims.len()));
        found
    }
}
