#![cfg(feature = "app")]
//! The quiz's questions (`pixelstep::lessons::quiz`): for each kind, a scripted right answer is
//! accepted and a wrong one refused, and the right answer agrees with a check of its own.
//! Practice inputs: the same seed gives the same inputs, and every lesson takes them back
//! through a link.

use pixelstep::lessons::quiz::Question;
use pixelstep::lessons::{self, Lesson};
use pixelstep::trace::{Trace, Value};

/// Every question `lesson` asks of its trace, with the step it is about.
fn questions(lesson: &dyn Lesson, trace: &Trace) -> Vec<(usize, Question)> {
    (0..trace.len())
        .filter_map(|k| lesson.question(trace, k).map(|q| (k, q)))
        .collect()
}

/// The right option and one wrong one of a choice.
fn right_and_wrong(q: &Question) -> (usize, usize) {
    let Question::Choice {
        options, answer, ..
    } = q
    else {
        panic!("not a choice: {q:?}");
    };
    assert!(options.len() >= 2, "{options:?}");
    (*answer, (answer + 1) % options.len())
}

fn accepted(verdict: Option<(bool, String)>) -> bool {
    verdict.expect("the right kind of question").0
}

/// Lesson `id` on its defaults, its trace, and the choice questions it asks of that trace.
fn choices(id: &str) -> (Box<dyn Lesson>, Trace, Vec<(usize, Question)>) {
    let lesson = lessons::by_id(id).expect("registered");
    let trace = lesson.trace();
    let asked = questions(lesson.as_ref(), &trace)
        .into_iter()
        .filter(|(_, q)| q.kind() == "choice")
        .collect();
    (lesson, trace, asked)
}

/// The right option of choice `q`, once it is accepted and a wrong one refused (`at` says
/// which lesson and step, should either fail).
fn checked_right(q: &Question, at: &str) -> usize {
    let (right, wrong) = right_and_wrong(q);
    assert!(accepted(q.check_choice(right)), "{at}: the right option");
    assert!(!accepted(q.check_choice(wrong)), "{at}: a wrong option");
    right
}

#[test]
fn the_sign_of_p_is_asked_at_every_test_and_checked() {
    let (lesson, trace, signs) = choices("circle");
    let tests = trace.steps.iter().filter(|s| s.line == 10).count();
    assert_eq!(signs.len(), tests, "one question per `if P > 0`");
    for (k, q) in &signs {
        let right = checked_right(q, &format!("step {k}"));
        // Its own check: P as the step before shows it decides the branch.
        let Some(Value::Int(p)) = trace.steps[k - 1].var("P") else {
            panic!("P is shown before step {k}");
        };
        assert_eq!(right == 0, *p > 0, "step {k}: P = {p}");
    }
    // The pixel questions are still asked in between.
    assert!(questions(lesson.as_ref(), &trace)
        .iter()
        .any(|(_, q)| *q == Question::Pixel));
}

#[test]
fn the_next_active_edge_table_is_the_edges_spanning_the_scanline() {
    let (_, trace, tables) = choices("polygon-fill");
    assert!(tables.len() >= 2, "edges enter and leave: {}", tables.len());
    let Some(Value::Table { columns, rows }) = trace.steps[1].var("global edge table") else {
        panic!("the global edge table");
    };
    let col = |name: &str| columns.iter().position(|c| *c == name).expect("column");
    let (ylo, yhi, from, to) = (col("ylo"), col("yhi"), col("from"), col("to"));
    for (k, q) in &tables {
        let right = checked_right(q, &format!("step {k}"));
        // After edges leave (line 5), the table holds exactly the edges with ylo ≤ Y < yhi.
        if trace.steps[*k].line != 5 {
            continue;
        }
        let Some(Value::Int(y)) = trace.steps[*k].var("Y") else {
            panic!("Y at step {k}");
        };
        let mut spanning: Vec<(i64, i64)> = rows
            .iter()
            .filter(|r| r[ylo] <= *y as f64 && (*y as f64) < r[yhi])
            .map(|r| (r[from] as i64, r[to] as i64))
            .collect();
        spanning.sort_unstable();
        let text = spanning
            .iter()
            .map(|(a, b)| format!("v{a}–v{b}"))
            .collect::<Vec<_>>()
            .join(", ");
        let Question::Choice { options, .. } = q else {
            unreachable!()
        };
        let want = if text.is_empty() {
            "no edges".to_owned()
        } else {
            text
        };
        assert_eq!(options[right], want, "step {k}, Y = {y}");
    }
}

#[test]
fn where_the_ray_first_meets_the_sphere_is_clicked() {
    let lesson = lessons::by_id("ray-sphere").expect("registered");
    let trace = lesson.trace();
    let asked = questions(lesson.as_ref(), &trace);
    assert_eq!(asked.len(), 1, "{asked:?}");
    let q = &asked[0].1;
    let Question::Point { at: Some(at), .. } = q else {
        panic!("a hit to click: {q:?}");
    };
    // Its own check: the nearer root of |o + t d − c|² = r² in the default inputs
    // (o = (2, 3), d = (2, 0.8), c = (15, 10), r = 4.5, all at z = 0).
    let (o, d, c, r) = ([2.0, 3.0], [2.0, 0.8], [15.0, 10.0], 4.5_f64);
    let f = [o[0] - c[0], o[1] - c[1]];
    let a = d[0] * d[0] + d[1] * d[1];
    let b = 2.0 * (f[0] * d[0] + f[1] * d[1]);
    let cc = f[0] * f[0] + f[1] * f[1] - r * r;
    let t = (-b - (b * b - 4.0 * a * cc).sqrt()) / (2.0 * a);
    let want = [o[0] + t * d[0], o[1] + t * d[1]];
    assert!((at[0] - want[0]).abs() < 1e-9 && (at[1] - want[1]).abs() < 1e-9);
    assert!(accepted(
        q.check_point(Some([want[0] + 0.3, want[1] - 0.2]))
    ));
    assert!(!accepted(q.check_point(Some([want[0] + 1.0, want[1]]))));
    assert!(!accepted(q.check_point(None)), "it does not miss");
}

#[test]
fn a_missing_ray_is_answered_with_it_misses() {
    let mut lesson = lessons::by_id("ray-sphere").expect("registered");
    assert!(lesson.act("Preset: miss"));
    let trace = lesson.trace();
    let asked = questions(lesson.as_ref(), &trace);
    assert_eq!(asked.len(), 1);
    let (k, q) = &asked[0];
    assert_eq!(*k, trace.len() - 1, "asked before the verdict");
    assert!(matches!(q, Question::Point { at: None, .. }));
    assert!(accepted(q.check_point(None)));
    assert!(!accepted(q.check_point(Some([10.0, 5.0]))));
    // The plane and the box ask the same way.
    for id in ["ray-plane", "ray-aabb"] {
        let lesson = lessons::by_id(id).expect("registered");
        let trace = lesson.trace();
        let asked = questions(lesson.as_ref(), &trace);
        assert_eq!(asked.len(), 1, "{id}");
        assert_eq!(asked[0].1.kind(), "point", "{id}");
    }
}

#[test]
fn what_each_ray_of_the_tree_meets_first_is_asked() {
    let lesson = lessons::by_id("raytrace").expect("registered");
    let trace = lesson.trace();
    let asked = questions(lesson.as_ref(), &trace);
    assert!(!asked.is_empty());
    assert!(
        asked.iter().all(|(_, q)| q.kind() == "choice"),
        "the image's pixels are not asked"
    );
    for (k, q) in &asked {
        let right = checked_right(q, &format!("step {k}"));
        let Question::Choice { options, .. } = q else {
            unreachable!()
        };
        let Some(Value::Text(hit)) = trace.steps[*k].var("hit") else {
            panic!("hit at step {k}");
        };
        assert_eq!(options[right], *hit);
    }
}

#[test]
fn the_integer_dda_and_the_implicit_curve_ask_their_tests() {
    for (id, test_var) in [("bresenham", "b ≥ Δy"), ("implicit-curve", "f ≤ 0")] {
        let (_, trace, asked) = choices(id);
        assert!(!asked.is_empty(), "{id}");
        for (k, q) in &asked {
            let right = checked_right(q, &format!("{id} step {k}"));
            let Some(Value::Bool(outcome)) = trace.steps[*k].var(test_var) else {
                panic!("{id}: {test_var} at step {k}");
            };
            assert_eq!(right == 0, *outcome, "{id} step {k}");
        }
    }
}

#[test]
fn practice_inputs_are_the_same_for_the_same_seed_and_always_valid() {
    for mut lesson in lessons::all() {
        let id = lesson.id();
        let mut seen = Vec::new();
        for seed in 1..=25 {
            lesson.practise(seed);
            let params = lesson.params();
            // Valid: a fresh lesson takes every value back.
            let mut fresh = lessons::by_id(id).expect("registered");
            let link = pixelstep::ui::permalink::parse(&pixelstep::ui::permalink::format(
                lesson.as_ref(),
                0,
            ));
            let refused = pixelstep::ui::permalink::apply_params(&link, fresh.as_mut());
            assert!(refused.is_empty(), "{id} seed {seed}: {refused:?}");
            assert_eq!(fresh.params(), params, "{id} seed {seed}");
            let trace = lesson.trace();
            assert!(!trace.is_empty(), "{id} seed {seed}");
            // Reproducible.
            lesson.practise(seed);
            assert_eq!(lesson.params(), params, "{id} seed {seed}");
            seen.push(params);
        }
        seen.sort_by_key(|p| format!("{p:?}"));
        seen.dedup();
        let handles = lessons::by_id(id).expect("registered").handles().len();
        if handles > 0 {
            assert!(
                seen.len() >= 5,
                "{id}: only {} different inputs",
                seen.len()
            );
        }
    }
}

#[test]
fn a_practice_circle_fits_on_the_grid() {
    let mut lesson = lessons::by_id("circle").expect("registered");
    for seed in 0..200 {
        lesson.practise(seed);
        let v = |name: &str| -> i64 {
            lesson
                .params()
                .into_iter()
                .find(|p| p.name == name)
                .and_then(|p| p.value.to_text().parse().ok())
                .expect("a whole number")
        };
        let (r, cx, cy, w, h) = (v("r"), v("cx"), v("cy"), v("width"), v("height"));
        assert!(r >= 2, "seed {seed}: r = {r}");
        assert!(cx - r >= 0 && cx + r < w, "seed {seed}: cx {cx} r {r}");
        assert!(cy - r >= 0 && cy + r < h, "seed {seed}: cy {cy} r {r}");
    }
}
