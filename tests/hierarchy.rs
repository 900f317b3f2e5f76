//! §2.1's hierarchies, a bounding volume hierarchy and a k-d tree, against brute force: the
//! same hit (t and sphere) on many random scenes and rays, boxes and cells that hold what is
//! below them, no subtree skipped that holds a nearer hit, and tests that grow like log N.

use glam::DVec3;
use pixelstep::algo::bvh::{brute_force, Aabb, Bvh, Kind, Sphere, Split};
use pixelstep::algo::hash01;
use pixelstep::algo::kdtree::{max_depth, KdKind, KdTree};
use pixelstep::algo::rays::Ray;
use pixelstep::trace::{Recorder, Value, Var};

/// `n` spheres in `[0, size]²`, radii up to `r_max`.
fn scene(seed: i64, n: usize, size: f64, r_max: f64) -> Vec<Sphere> {
    (0..n as i64)
        .map(|i| Sphere {
            x: hash01(seed, i, 1, 0) * size,
            y: hash01(seed, i, 2, 0) * size,
            r: r_max * (0.05 + 0.95 * hash01(seed, i, 3, 0)),
        })
        .collect()
}

fn ray(o: [f64; 2], d: [f64; 2]) -> Ray {
    Ray {
        origin: DVec3::new(o[0], o[1], 0.0),
        dir: DVec3::new(d[0], d[1], 0.0),
    }
}

/// A ray from anywhere around the scene: at random, or aimed to graze a sphere's edge (where a
/// box computed carelessly would lose the hit), or along an axis (a zero slab direction).
fn some_ray(seed: i64, k: i64, prims: &[Sphere], size: f64) -> Ray {
    let h = |c: i64| hash01(seed, k, c, 9);
    let o = [
        h(1) * 1.6 * size - 0.3 * size,
        h(2) * 1.6 * size - 0.3 * size,
    ];
    match k % 4 {
        0 | 1 => {
            let a = h(3) * std::f64::consts::TAU;
            ray(o, [a.cos(), a.sin()])
        }
        2 if !prims.is_empty() => {
            // Toward a point on a sphere's edge, seen from the origin: a tangent, nearly.
            let s = prims[(h(4) * prims.len() as f64) as usize % prims.len()];
            let (dx, dy) = (s.x - o[0], s.y - o[1]);
            let d = dx.hypot(dy).max(1e-9);
            let side = if h(5) < 0.5 { 1.0 } else { -1.0 };
            let edge = [s.x - side * dy / d * s.r, s.y + side * dx / d * s.r];
            ray(o, [edge[0] - o[0], edge[1] - o[1]])
        }
        _ => {
            let dirs = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -2.5]];
            ray(o, dirs[(h(6) * 4.0) as usize % 4])
        }
    }
}

#[test]
fn each_hierarchy_finds_exactly_the_hit_brute_force_finds() {
    let (mut cases, mut hits) = (0, 0);
    for seed in 0..625 {
        let n = 1 + (hash01(seed, 0, 0, 1) * 80.0) as usize;
        // Crowded scenes too, where spheres overlap and hits tie.
        let mut prims = scene(seed, n, 10.0, if seed % 3 == 0 { 3.0 } else { 0.8 });
        if seed % 5 == 0 {
            // Copies of earlier spheres, far down the list: hits that tie exactly, where the
            // first of them is the one to find.
            for i in (n / 2..n).step_by(2) {
                prims[i] = prims[i - n / 2];
            }
        }
        let leaf = 1 + (seed as usize % 4);
        let median = Bvh::build(&prims, Split::Median, leaf, &mut ());
        let sah = Bvh::build(&prims, Split::Sah, leaf, &mut ());
        let kd = KdTree::build(&prims, leaf, &mut ());
        for k in 0..16 {
            let r = some_ray(seed, k, &prims, 10.0);
            let want = brute_force(&prims, r).map(|(t, i)| (t.to_bits(), i));
            let found = [
                ("median", median.traverse(&prims, r, &mut ())),
                ("sah", sah.traverse(&prims, r, &mut ())),
                ("k-d", kd.traverse(&prims, r, &mut ())),
            ];
            for (name, f) in found {
                let got = f.hit.map(|(t, i)| (t.to_bits(), i));
                assert_eq!(got, want, "seed {seed} {name} ray {k}: {r:?}");
            }
            cases += 1;
            hits += usize::from(want.is_some());
        }
    }
    assert_eq!(cases, 10_000);
    // Enough of them hit something for the comparison to mean something.
    assert!(hits > 4_000, "{hits} of {cases} rays hit");
}

#[test]
fn every_box_holds_what_is_below_it_and_every_sphere_is_in_one_leaf() {
    for seed in 0..200 {
        let n = 1 + (hash01(seed, 0, 0, 2) * 120.0) as usize;
        let prims = scene(seed, n, 10.0, 1.5);
        for split in [Split::Median, Split::Sah] {
            let bvh = Bvh::build(&prims, split, 2, &mut ());
            let mut seen = vec![0; n];
            for node in &bvh.nodes {
                match &node.kind {
                    Kind::Leaf(ids) => {
                        assert!(
                            ids.len() <= 2
                                || ids.iter().all(|&i| {
                                    (prims[i].x, prims[i].y) == (prims[ids[0]].x, prims[ids[0]].y)
                                })
                        );
                        for &i in ids {
                            seen[i] += 1;
                            assert!(node.bounds.holds(&Aabb::of_sphere(&prims[i])));
                        }
                    }
                    Kind::Inner { left, right, .. } => {
                        for c in [left, right] {
                            assert!(node.bounds.holds(&bvh.nodes[*c].bounds));
                            assert_eq!(bvh.nodes[*c].depth, node.depth + 1);
                        }
                    }
                }
            }
            assert!(seen.iter().all(|&s| s == 1), "seed {seed}: {seen:?}");
        }
    }
}

/// What the skipping line (the second field: 8 in the hierarchy, 6 in the k-d tree) skipped:
/// the node, and the best t when it did.
struct Skips(Vec<(usize, f64)>, u32);

impl Recorder for Skips {
    fn step(&mut self, line: u32, vars: impl FnOnce() -> Vec<Var>) {
        if line != self.1 {
            return;
        }
        let vars = vars();
        let get = |name: &str| {
            vars.iter()
                .find(|(n, _)| *n == name)
                .map(|(_, v)| v.clone())
        };
        let Some(Value::Int(node)) = get("node") else {
            panic!("the skip names no node: {vars:?}")
        };
        let Some(Value::Num(best)) = get("best t") else {
            panic!("the skip has no best t: {vars:?}")
        };
        self.0.push((node as usize, best));
    }

    fn plot(&mut self, _: pixelstep::trace::Fragment) {}
}

/// The primitives below node `n`.
fn below(bvh: &Bvh, n: usize) -> Vec<usize> {
    match &bvh.nodes[n].kind {
        Kind::Leaf(ids) => ids.clone(),
        Kind::Inner { left, right, .. } => {
            let mut out = below(bvh, *left);
            out.extend(below(bvh, *right));
            out
        }
    }
}

#[test]
fn no_subtree_is_skipped_that_holds_a_nearer_hit() {
    let (mut skipped, mut beyond) = (0, 0);
    for seed in 0..300 {
        let prims = scene(seed, 60, 10.0, 0.7);
        let bvh = Bvh::build(&prims, Split::Median, 2, &mut ());
        for k in 0..6 {
            let r = some_ray(seed, k, &prims, 10.0);
            let mut skips = Skips(Vec::new(), 8);
            bvh.traverse(&prims, r, &mut skips);
            for (node, best) in skips.0 {
                skipped += 1;
                beyond += usize::from(best.is_finite());
                for i in below(&bvh, node) {
                    if let Some(t) = prims[i].hit(r) {
                        assert!(
                            t >= best,
                            "seed {seed}: node {node} skipped, sphere {i} at {t} < {best}"
                        );
                    }
                }
            }
        }
    }
    // Enough skips looked at, many of them early exits (a hit already found).
    assert!(
        skipped > 5_000 && beyond > 1_000,
        "{skipped} skips, {beyond} beyond a hit"
    );
}

#[test]
fn the_tests_grow_like_log_n() {
    // Spheres spread evenly (radius shrinking as the scene fills), rays from all around. Brute
    // force tests N spheres per ray; the hierarchy's node tests, per log₂ N, stay within a
    // narrow band from N = 16 to 4096, and its sphere tests stay a handful.
    let (mut nodes_per_log, mut report) = (Vec::new(), Vec::new());
    let mut prim_tests = Vec::new();
    for p in 4..=12 {
        let n = 1usize << p;
        let r = 0.3 * 10.0 / (n as f64).sqrt();
        let (mut nodes, mut prims_tested) = (0, 0);
        let rays = 400;
        for seed in 0..4 {
            let prims = scene(1000 + seed, n, 10.0, r);
            let bvh = Bvh::build(&prims, Split::Median, 2, &mut ());
            for k in 0..rays / 4 {
                let ray = some_ray(7000 + seed, k * 4, &prims, 10.0);
                let found = bvh.traverse(&prims, ray, &mut ());
                nodes += found.node_tests;
                prims_tested += found.primitive_tests;
            }
        }
        let (nodes, prims_tested) = (
            nodes as f64 / rays as f64,
            prims_tested as f64 / rays as f64,
        );
        report.push(format!(
            "N = {n}: {nodes:.1} node tests, {prims_tested:.1} sphere tests (brute force {n})"
        ));
        nodes_per_log.push(nodes / p as f64);
        prim_tests.push(prims_tested);
    }
    let (lo, hi) = nodes_per_log
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(l, h), &v| (l.min(v), h.max(v)));
    println!("{}", report.join("\n"));
    assert!(
        hi <= 1.5 * lo,
        "node tests per log₂ N range {lo:.2}..{hi:.2}: {report:?}"
    );
    // They grow, about as log₂ N does from 4 to 12 (threefold), nowhere near N (256-fold).
    let growth = nodes_per_log[8] * 12.0 / (nodes_per_log[0] * 4.0);
    assert!((2.0..6.0).contains(&growth), "{growth:.2}: {report:?}");
    assert!(prim_tests.iter().all(|&t| t < 8.0), "{report:?}");
}

#[test]
fn the_k_d_trees_cells_part_the_plane_and_list_every_sphere_reaching_in() {
    for seed in 0..200 {
        let n = 1 + (hash01(seed, 0, 0, 3) * 120.0) as usize;
        let prims = scene(seed, n, 10.0, 1.5);
        let kd = KdTree::build(&prims, 2, &mut ());
        let mut listed = vec![false; n];
        for node in &kd.nodes {
            assert!(node.depth <= max_depth(n));
            match &node.kind {
                KdKind::Leaf(ids) => {
                    for (i, p) in prims.iter().enumerate() {
                        let b = Aabb::of_sphere(p);
                        let (c, has) = (&node.cell, ids.contains(&i));
                        let touches = (0..2).all(|k| b.min[k] <= c.max[k] && c.min[k] <= b.max[k]);
                        let overlaps = (0..2).all(|k| b.min[k] < c.max[k] && c.min[k] < b.max[k]);
                        // Listed only where its box reaches, and wherever its box reaches in.
                        assert!(
                            !has || touches,
                            "seed {seed}: sphere {i} listed away from it"
                        );
                        assert!(
                            has || !overlaps,
                            "seed {seed}: sphere {i} missing from a leaf"
                        );
                        listed[i] |= has;
                    }
                }
                &KdKind::Inner {
                    axis,
                    at,
                    left,
                    right,
                } => {
                    let (l, r) = (&kd.nodes[left].cell, &kd.nodes[right].cell);
                    let mut lower = node.cell;
                    lower.max[axis] = at;
                    let mut upper = node.cell;
                    upper.min[axis] = at;
                    assert_eq!((*l, *r), (lower, upper), "seed {seed}");
                }
            }
        }
        assert!(listed.iter().all(|&l| l), "seed {seed}");
    }
}

#[test]
fn no_k_d_cell_is_skipped_that_holds_a_nearer_hit() {
    let (mut skipped, mut checked) = (0, 0);
    for seed in 0..300 {
        let prims = scene(seed, 60, 10.0, 0.7);
        let kd = KdTree::build(&prims, 2, &mut ());
        let leaves_below = |n: usize| {
            let mut out = Vec::new();
            let mut todo = vec![n];
            while let Some(m) = todo.pop() {
                match &kd.nodes[m].kind {
                    KdKind::Leaf(ids) => out.extend(ids.iter().copied()),
                    KdKind::Inner { left, right, .. } => todo.extend([*left, *right]),
                }
            }
            out
        };
        for k in 0..6 {
            let r = some_ray(seed, k, &prims, 10.0);
            let mut skips = Skips(Vec::new(), 6);
            kd.traverse(&prims, r, &mut skips);
            for (node, best) in skips.0 {
                skipped += 1;
                let cell = kd.nodes[node].cell;
                for i in leaves_below(node) {
                    let Some(t) = prims[i].hit(r).filter(|&t| t < best) else {
                        continue;
                    };
                    // A nearer hit of a sphere in the skipped cell lies outside the cell (it
                    // is found in another one): none inside, beyond rounding.
                    checked += 1;
                    let p = r.at(t);
                    let inside = (0..2).all(|k| {
                        let m = 1e-9 * (1.0 + p[k].abs());
                        cell.min[k] + m < p[k] && p[k] < cell.max[k] - m
                    });
                    assert!(
                        !inside,
                        "seed {seed}: cell {node} skipped with sphere {i}'s hit {t} < {best} in it"
                    );
                }
            }
        }
    }
    assert!(
        skipped > 1_000,
        "{skipped} skips, {checked} nearer hits elsewhere"
    );
}

#[test]
fn the_k_d_trees_tests_grow_like_log_n() {
    let (mut per_log, mut report) = (Vec::new(), Vec::new());
    for p in 4..=12 {
        let n = 1usize << p;
        let r = 0.3 * 10.0 / (n as f64).sqrt();
        let (mut nodes, mut tested) = (0, 0);
        let rays = 400;
        for seed in 0..4 {
            let prims = scene(1000 + seed, n, 10.0, r);
            let kd = KdTree::build(&prims, 2, &mut ());
            for k in 0..rays / 4 {
                let found =
                    kd.traverse(&prims, some_ray(7000 + seed, k * 4, &prims, 10.0), &mut ());
                nodes += found.node_tests;
                tested += found.primitive_tests;
            }
        }
        let (nodes, tested) = (nodes as f64 / rays as f64, tested as f64 / rays as f64);
        report.push(format!(
            "N = {n}: {nodes:.1} node tests, {tested:.1} sphere tests"
        ));
        per_log.push((nodes / p as f64, tested));
    }
    println!("{}", report.join("\n"));
    let (lo, hi) = per_log
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(l, h), &(v, _)| {
            (l.min(v), h.max(v))
        });
    assert!(
        hi <= 1.5 * lo,
        "node tests per log₂ N range {lo:.2}..{hi:.2}: {report:?}"
    );
    assert!(per_log.iter().all(|&(_, t)| t < 12.0), "{report:?}");
}

// ——— The lesson `hierarchy` (§2.1) ———

use pixelstep::lessons::hierarchy::scene as lesson_scene;
use pixelstep::lessons::quiz::Question;
use pixelstep::lessons::{self, Lesson, Mark, Role};
use pixelstep::trace::{Step, Trace};

/// The lesson with inputs `set` (name, value) over its defaults.
fn lesson(set: &[(&str, String)]) -> Box<dyn Lesson> {
    let mut l = lessons::by_id("hierarchy").expect("registered");
    for (name, value) in set {
        l.set_param(name, value)
            .unwrap_or_else(|e| panic!("{name}={value}: {e}"));
    }
    l
}

const STRUCTURES: [[(&str, &str); 2]; 3] = [
    [("structure", "bvh"), ("split", "median")],
    [("structure", "bvh"), ("split", "sah")],
    [("structure", "kd"), ("structure", "kd")],
];

fn var<'a>(step: &'a Step, name: &str) -> Option<&'a Value> {
    step.var(name)
}

fn int(step: &Step, name: &str) -> Option<i64> {
    match var(step, name) {
        Some(Value::Int(v)) => Some(*v),
        _ => None,
    }
}

#[test]
fn the_lesson_finds_brute_force_s_hit_and_says_so_in_its_result_and_last_step() {
    let mut hits = 0;
    for case in 0..240_i64 {
        let count = 1 + (hash01(case, 1, 7, 0) * 300.0) as i64;
        let seed = case * 7;
        let leaf = 1 + (hash01(case, 2, 7, 0) * 4.0) as i64;
        let o = [hash01(case, 3, 7, 0) * 23.0, hash01(case, 4, 7, 0) * 15.0];
        let a = std::f64::consts::TAU * hash01(case, 5, 7, 0);
        let d = [
            (2.0 * a.cos() * 100.0).round() / 100.0,
            (2.0 * a.sin() * 100.0).round() / 100.0,
        ];
        if d == [0.0, 0.0] {
            continue;
        }
        let prims = lesson_scene(count, seed);
        let want = brute_force(&prims, ray(o, d));
        hits += usize::from(want.is_some());
        for structure in STRUCTURES {
            let mut set: Vec<(&str, String)> = structure
                .iter()
                .map(|(n, v)| (*n, (*v).to_owned()))
                .collect();
            set.extend([
                ("count", count.to_string()),
                ("seed", seed.to_string()),
                ("leaf", leaf.to_string()),
                ("ox", o[0].to_string()),
                ("oy", o[1].to_string()),
                ("dx", d[0].to_string()),
                ("dy", d[1].to_string()),
            ]);
            let l = lesson(&set);
            let result = l.result().expect("a result");
            let what = format!("case {case}, {set:?}: {result}, brute force {want:?}");
            assert_eq!(result["t"].as_f64(), want.map(|w| w.0), "{what}");
            assert_eq!(
                result["object"].as_u64(),
                want.map(|w| w.1 as u64),
                "{what}"
            );
            assert_eq!(result["brute_force_tests"].as_i64(), Some(count), "{what}");
            let (nodes, prims_tested) = (
                result["node_tests"].as_u64().expect("node tests"),
                result["primitive_tests"].as_u64().expect("primitive tests"),
            );
            // A hit takes a node and a sphere test at least (the k-d tree's root cell is
            // tried before any node is popped, and a ray that misses it pops none).
            if want.is_some() {
                assert!(nodes >= 1 && prims_tested >= 1, "{what}");
            }
            // The trace ends where the result does.
            let trace = l.trace();
            let last = trace.steps.last().expect("steps");
            assert_eq!(
                int(last, "hit").map(|h| h as usize),
                want.map(|w| w.1),
                "{what}"
            );
            assert_eq!(int(last, "brute force tests"), Some(count), "{what}");
            assert_eq!(
                int(last, "primitive tests"),
                Some(prims_tested as i64),
                "{what}"
            );
        }
    }
    assert!(hits > 100, "{hits} of 240 rays hit something");
}

/// Every popped node of a trace, in order, with the step that popped it (line `pop`).
fn popped(trace: &Trace, pop: u32) -> Vec<(usize, i64)> {
    (0..trace.len())
        .filter(|&k| trace.steps[k].line == pop)
        .filter_map(|k| int(&trace.steps[k], "node").map(|n| (k, n)))
        .collect()
}

#[test]
fn the_quiz_asks_which_child_comes_first_and_what_is_skipped_and_the_run_agrees() {
    let (mut child, mut skip) = ([0; 2], [0; 2]);
    for seed in 0..30_i64 {
        for (s, structure) in STRUCTURES.iter().enumerate() {
            let mut set: Vec<(&str, String)> = structure
                .iter()
                .map(|(n, v)| (*n, (*v).to_owned()))
                .collect();
            set.push(("seed", seed.to_string()));
            set.push(("count", "24".to_owned()));
            let l = lesson(&set);
            let trace = l.trace();
            let kd = s == 2;
            let (pop, skip_line) = if kd { (5, 6) } else { (6, 8) };
            let pops = popped(&trace, pop);
            for k in 0..trace.len() {
                let Some(Question::Choice {
                    prompt,
                    options,
                    answer,
                    why,
                }) = l.question(&trace, k)
                else {
                    continue;
                };
                assert!(
                    options.len() == 2 && answer < 2 && !why.is_empty(),
                    "{prompt}"
                );
                if prompt.contains("visit first") {
                    child[usize::from(kd)] += 1;
                    // The node the answer names is the next one popped.
                    let next = pops.iter().find(|(j, _)| *j > k).map(|(_, n)| *n);
                    let named: i64 = options[answer]
                        .trim_start_matches("node ")
                        .split(' ')
                        .next()
                        .and_then(|n| n.parse().ok())
                        .expect("a node number");
                    assert_eq!(
                        next,
                        Some(named),
                        "seed {seed}, step {k}: {prompt} {options:?}"
                    );
                    // The hierarchy's "near" is by the direction alone: the reason must not
                    // say it is the side the ray comes from (false for a ray starting past
                    // the split), and it names line 10, where "near" is defined.
                    if !kd {
                        assert!(
                            why.contains("meets first") && !why.contains("comes from"),
                            "{why}"
                        );
                    }
                } else {
                    assert!(prompt.contains("skipped"), "{prompt}");
                    skip[usize::from(kd)] += 1;
                    let skipped = trace.steps[k].line == skip_line;
                    assert_eq!(answer == 0, skipped, "seed {seed}, step {k}: {prompt}");
                }
            }
        }
    }
    assert!(
        child.iter().all(|&c| c > 30) && skip.iter().all(|&c| c > 30),
        "{child:?} {skip:?}"
    );
}

#[test]
fn each_step_lights_its_own_node_and_the_nodes_it_names() {
    for structure in STRUCTURES {
        let set: Vec<(&str, String)> = structure
            .iter()
            .map(|(n, v)| (*n, (*v).to_owned()))
            .collect();
        let l = lesson(&set);
        let trace = l.trace();
        for (k, step) in trace.steps.iter().enumerate() {
            let marks = l.marks(step);
            let thick = marks
                .iter()
                .filter(|m| matches!(m, Mark::Polyline { role: Role::Focus, points } if points.len() == 5))
                .count();
            // The node's box or cell, thick, exactly when the step is about a node.
            assert_eq!(
                thick,
                usize::from(int(step, "node").is_some()),
                "{structure:?} step {k}"
            );
            let dots = marks
                .iter()
                .filter(|m| matches!(m, Mark::Dot { .. }))
                .count();
            assert!(dots >= 1, "{structure:?} step {k}: the tree is drawn");
        }
    }
}

#[test]
fn the_lesson_refuses_a_ray_that_points_nowhere_and_inputs_out_of_range() {
    let mut l = lesson(&[]);
    let before = l.params();
    assert!(l.set_param("dx", "0").is_ok());
    assert!(l.set_param("dy", "0").is_err(), "rd = (0, 0)");
    for (name, bad) in [
        ("count", "0"),
        ("count", "4097"),
        ("leaf", "0"),
        ("ox", "NaN"),
        ("oy", "1e300"),
        ("structure", "octree"),
        ("split", "middle"),
    ] {
        assert!(l.set_param(name, bad).is_err(), "{name}={bad}");
    }
    assert_ne!(l.params(), before, "dx = 0 was taken");
    assert_eq!(
        int(l.trace().steps.last().expect("steps"), "brute force tests"),
        Some(12)
    );
}

#[test]
fn the_sah_step_lists_every_cut_s_cost_and_takes_the_least() {
    let mut checked = 0;
    for seed in 0..20_i64 {
        let l = lesson(&[
            ("split", "sah".to_owned()),
            ("seed", seed.to_string()),
            ("count", "20".to_owned()),
        ]);
        for step in l.trace().steps.iter().filter(|s| s.line == 3) {
            let (Some(Value::Num(c)), Some(Value::Numbers(x)), Some(Value::Numbers(y))) = (
                var(step, "cost C"),
                var(step, "C by cut, x"),
                var(step, "C by cut, y"),
            ) else {
                panic!("seed {seed}: a SAH step without its costs: {step:?}");
            };
            let n = int(step, "prims").expect("prims") as usize;
            assert!(
                x.len() == n - 1 && y.len() == n - 1,
                "seed {seed}: {n} prims"
            );
            let least = x.iter().chain(y).copied().fold(f64::INFINITY, f64::min);
            assert_eq!(*c, least, "seed {seed}");
            // The chosen cut is where that cost is: `left` centres before it on its axis.
            let on = if matches!(var(step, "axis"), Some(Value::Text("x"))) {
                x
            } else {
                y
            };
            let left = int(step, "left").expect("left") as usize;
            assert_eq!(on[left - 1], *c, "seed {seed}");
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn the_tree_s_numbers_sit_beside_their_own_dots_or_are_left_out() {
    // The figure's boxes at a phone's cell size and a projector's: a node's number is drawn
    // exactly where its tag asks (right of its dot), covering no dot, or not at all; it is
    // never moved off to where it would seem to name a neighbour. A node the step or its
    // variables name is numbered at every size: a label, moved off with a leader line only
    // where its place is taken.
    for structure in ["bvh", "kd"] {
        let l = lesson(&[("structure", structure.to_owned())]);
        tree_numbers(l.as_ref(), structure);
    }
}

fn tree_numbers(l: &dyn Lesson, structure: &str) {
    use pixelstep::export::label_boxes;
    let trace = l.trace();
    for cell in [8.0, 40.0] {
        let (mut asked, mut drawn, mut named_seen) = (0, 0, 0);
        let mut origin: Option<[f64; 2]> = None;
        for k in (0..trace.len()).step_by(3) {
            let marks = l.marks(&trace.steps[k]);
            let tags: Vec<([f64; 2], String)> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Tag { at, text } => Some((*at, text.to_string())),
                    _ => None,
                })
                .collect();
            let dots: Vec<([f64; 2], f64)> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Dot { at, radius, .. } => Some((*at, *radius)),
                    _ => None,
                })
                .collect();
            let named: Vec<String> = marks
                .iter()
                .filter_map(|m| match m {
                    Mark::Label { text, .. } if text.chars().all(|c| c.is_ascii_digit()) => {
                        Some(text.to_string())
                    }
                    _ => None,
                })
                .collect();
            asked += tags.len();
            named_seen += named.len();
            let boxes = label_boxes(l, &trace, k, cell);
            let numbers: Vec<&(String, pixelstep::labels::Bbox)> = boxes
                .labels
                .iter()
                .filter(|(t, _)| t.chars().all(|c| c.is_ascii_digit()))
                .collect();
            for n in &named {
                assert!(
                    numbers.iter().any(|(t, _)| t == n),
                    "{structure} cell {cell} step {k}: node {n} is named but not numbered"
                );
            }
            for (text, b) in numbers {
                if named.contains(text) {
                    continue;
                }
                drawn += 1;
                let (at, _) = tags
                    .iter()
                    .find(|(_, t)| t == text)
                    .unwrap_or_else(|| panic!("step {k}: number {text} is no node's tag"));
                // The figure maps device (x, y) to (ox + x·cell, oy − y·cell); the box starts
                // at its tag's point and is centred on it vertically.
                let o = [b.x0 - at[0] * cell, 0.5 * (b.y0 + b.y1) + at[1] * cell];
                let o0 = *origin.get_or_insert(o);
                let b = *b;
                assert!(
                    (o[0] - o0[0]).abs() < 1e-6 && (o[1] - o0[1]).abs() < 1e-6,
                    "cell {cell} step {k}: number {text} at {b:?} moved from its tag {at:?}"
                );
                for &(p, r) in &dots {
                    let c = [o0[0] + p[0] * cell, o0[1] - p[1] * cell];
                    let r = (r * cell).max(2.0);
                    let w = b.x1.min(c[0] + r) - b.x0.max(c[0] - r);
                    let h = b.y1.min(c[1] + r) - b.y0.max(c[1] - r);
                    assert!(
                        w <= 0.5 || h <= 0.5,
                        "cell {cell} step {k}: number {text} {b:?} covers the dot at {p:?}"
                    );
                }
            }
        }
        println!(
            "{structure} cell {cell}: {named_seen} named numbers, all drawn; {drawn} of {asked} \
             others"
        );
        assert!(named_seen > 50, "{structure}: {named_seen}");
        if structure == "kd" {
            // Too many cells to number them all: only the named ones are.
            continue;
        }
        assert!(asked > 100, "{asked}");
        if cell < 10.0 {
            // Crowded: some are left out.
            assert!(drawn < asked, "cell {cell}: all {asked} drawn");
        } else {
            // Roomy: nearly all are drawn.
            assert!(drawn * 10 >= asked * 9, "cell {cell}: {drawn} of {asked}");
        }
    }
}

#[test]
fn a_dragged_ray_direction_reads_in_hundredths() {
    // ro (0.5, 3.5) and a tip dragged to (6.16, 6.97): rd = (5.66, 3.47), not the plain
    // difference 3.4699999999999998 that the link and the inputs had shown. The same for the
    // §2.3 ray lessons, which share the drag.
    for id in ["hierarchy", "ray-sphere", "ray-aabb", "ray-plane"] {
        let mut l = lessons::by_id(id).expect("registered");
        l.drag(0, [0.5, 3.5]);
        l.drag(1, [6.16, 6.97]);
        let text = |name: &str| {
            l.params()
                .into_iter()
                .find(|p| p.name == name)
                .map(|p| p.value.to_text())
        };
        assert_eq!(text("dx").as_deref(), Some("5.66"), "{id}");
        assert_eq!(text("dy").as_deref(), Some("3.47"), "{id}");
    }
    // The hierarchy keeps both ends in its scene.
    let mut l = lesson(&[]);
    l.drag(1, [1e9, f64::NAN]);
    l.drag(0, [-50.0, 99.0]);
    let origin: Vec<String> = ["ox", "oy"]
        .iter()
        .filter_map(|n| l.params().into_iter().find(|p| p.name == *n))
        .map(|p| p.value.to_text())
        .collect();
    assert_eq!(origin, ["0", "15"]);
}
