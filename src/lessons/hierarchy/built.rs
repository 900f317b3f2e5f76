//! The structure the hierarchy lesson builds on its inputs, untraced, and the layout of its tree
//! as drawn beside the scene.

use std::rc::Rc;

use super::{
    scene, Hierarchy, Structure, LEVEL_MOST, ROOM_TO_NUMBER, SCREEN_W, TREE_BOTTOM, TREE_TOP,
    TREE_X0,
};
use crate::algo::bvh::{Aabb, Bvh, Found, Kind, Sphere};
use crate::algo::kdtree::{KdKind, KdTree};
use crate::algo::rays::Ray;

/// A node as the drawing sees it, whichever the structure.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct NodeView {
    /// Its box (hierarchy) or cell (k-d tree).
    pub(super) bounds: Aabb,
    pub(super) depth: u32,
    /// The children, lower side first.
    pub(super) children: Option<[usize; 2]>,
    /// The split's axis and position.
    pub(super) split: Option<(usize, f64)>,
}

impl NodeView {
    /// A node of `bounds` at `depth`; `inner` gives an inner node's children and split.
    pub(super) fn new(bounds: Aabb, depth: u32, inner: Option<([usize; 2], (usize, f64))>) -> Self {
        Self {
            bounds,
            depth,
            children: inner.map(|i| i.0),
            split: inner.map(|i| i.1),
        }
    }
}

/// The structure built on the inputs (untraced), and its drawing's layout.
#[derive(Debug)]
pub(super) struct Built {
    pub(super) prims: Vec<Sphere>,
    pub(super) tree: Tree,
    pub(super) nodes: Vec<NodeView>,
    /// Where each node is drawn in the tree's panel (`None` below the drawn levels).
    pub(super) at: Vec<Option<[f64; 2]>>,
    /// The deepest level drawn, and whether levels below it are left out.
    pub(super) drawn_depth: u32,
    pub(super) cut: bool,
    /// Whether the leaves drawn are far enough apart to number every node.
    pub(super) roomy: bool,
}

#[derive(Debug)]
pub(super) enum Tree {
    Bvh(Bvh),
    Kd(KdTree),
}

impl Built {
    pub(super) fn new(lesson: &Hierarchy) -> Self {
        let prims = scene(lesson.count, lesson.seed);
        let leaf = lesson.leaf.max(1) as usize;
        let (tree, nodes): (Tree, Vec<NodeView>) = match lesson.structure {
            Structure::Bvh => {
                let bvh = Bvh::build(&prims, lesson.split, leaf, &mut ());
                let nodes = bvh.nodes.iter().map(|n| {
                    let inner = match n.kind {
                        Kind::Leaf(_) => None,
                        Kind::Inner {
                            left,
                            right,
                            axis,
                            at,
                        } => Some(([left, right], (axis, at))),
                    };
                    NodeView::new(n.bounds, n.depth, inner)
                });
                let nodes = nodes.collect();
                (Tree::Bvh(bvh), nodes)
            }
            Structure::Kd => {
                let kd = KdTree::build(&prims, leaf, &mut ());
                let nodes = kd.nodes.iter().map(|n| {
                    let inner = match n.kind {
                        KdKind::Leaf(_) => None,
                        KdKind::Inner {
                            axis,
                            at,
                            left,
                            right,
                        } => Some(([left, right], (axis, at))),
                    };
                    NodeView::new(n.cell, n.depth, inner)
                });
                let nodes = nodes.collect();
                (Tree::Kd(kd), nodes)
            }
        };
        let (at, drawn_depth, cut, gap) = layout(&nodes);
        Self {
            prims,
            tree,
            nodes,
            at,
            drawn_depth,
            cut,
            roomy: gap >= ROOM_TO_NUMBER,
        }
    }

    pub(super) fn traverse(&self, ray: Ray) -> Found {
        match &self.tree {
            Tree::Bvh(b) => b.traverse(&self.prims, ray, &mut ()),
            Tree::Kd(k) => k.traverse(&self.prims, ray, &mut ()),
        }
    }

    /// Node `n` and every node below it.
    pub(super) fn subtree(&self, n: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut todo = vec![n];
        while let Some(m) = todo.pop() {
            if let Some(node) = self.nodes.get(m) {
                out.push(m);
                todo.extend(node.children.into_iter().flatten());
            }
        }
        out
    }
}

/// The tree's drawing: each node's place in the panel, the root at the top and each level
/// below the one before, leaves spread evenly from left to right in order and a parent above
/// the middle of its children; levels holding more than [`LEVEL_MOST`] nodes are left out.
/// Gives the places, the deepest level drawn, whether deeper ones are left out, and the room
/// between neighbouring leaves.
pub(super) fn layout(nodes: &[NodeView]) -> (Vec<Option<[f64; 2]>>, u32, bool, f64) {
    let mut per_level: Vec<usize> = Vec::new();
    for n in nodes {
        let d = n.depth as usize;
        if per_level.len() <= d {
            per_level.resize(d + 1, 0);
        }
        per_level[d] += 1;
    }
    let deepest = per_level
        .iter()
        .take_while(|&&c| c <= LEVEL_MOST)
        .count()
        .saturating_sub(1) as u32;
    let cut = per_level.len() > deepest as usize + 1;
    // The drawing's leaves: real leaves and the nodes of the deepest level drawn, in order.
    let mut slots = Vec::new();
    let mut todo = vec![0_usize];
    while let Some(n) = todo.pop() {
        let Some(node) = nodes.get(n) else { continue };
        match node.children {
            Some([l, r]) if node.depth < deepest => {
                todo.push(r);
                todo.push(l);
            }
            _ => slots.push(n),
        }
    }
    let mut at = vec![None; nodes.len()];
    let width = SCREEN_W as f64 - 0.9 - TREE_X0;
    let gap = width / slots.len().max(1) as f64;
    let dy = ((TREE_TOP - TREE_BOTTOM) / f64::from(deepest.max(1))).min(3.0);
    let y = |d: u32| TREE_TOP - f64::from(d) * dy;
    for (k, &n) in slots.iter().enumerate() {
        at[n] = Some([TREE_X0 + 0.2 + gap * (k as f64 + 0.5), y(nodes[n].depth)]);
    }
    // Parents after their children: nodes come parent first, so walk them backwards.
    for n in (0..nodes.len()).rev() {
        if at[n].is_some() || nodes[n].depth > deepest {
            continue;
        }
        if let Some([l, r]) = nodes[n].children {
            if let (Some(a), Some(b)) = (at[l], at[r]) {
                at[n] = Some([0.5 * (a[0] + b[0]), y(nodes[n].depth)]);
            }
        }
    }
    (at, deepest, cut, gap)
}

thread_local! {
    pub(super) static BUILT: std::cell::RefCell<Option<(String, Rc<Built>)>> =
        const { std::cell::RefCell::new(None) };
}
