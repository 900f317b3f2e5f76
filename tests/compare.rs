//! Side by side (`pixelstep::compare`): the joint timeline, the shared inputs, and every
//! comparison the app offers.

use pixelstep::compare::{align, carry, suggestions, Comparison, FEATURED};
use pixelstep::lessons::{self, Lesson};
use pixelstep::trace::{Step, Trace};

/// A trace whose steps write the given numbers of pixels (0 for a step that writes none).
fn trace_writing(writes: &[usize]) -> Trace {
    let mut t = Trace::default();
    let mut total = 0;
    for (k, &w) in writes.iter().enumerate() {
        total += w;
        t.steps.push(Step::new(k as u32, total, Vec::new()));
    }
    t.pixels = vec![
        pixelstep::trace::Fragment {
            x: 0,
            y: 0,
            rgba: [0.0; 4]
        };
        total
    ];
    t
}

/// The invariants of a joint timeline of `a` and `b`.
fn check(a: &Trace, b: &Trace, joint: &[(usize, usize)]) {
    assert!(!joint.is_empty());
    assert_eq!(joint[0], (0, 0));
    let last = |t: &Trace| t.len().saturating_sub(1);
    assert_eq!(*joint.last().expect("non-empty"), (last(a), last(b)));
    for w in joint.windows(2) {
        let ((a0, b0), (a1, b1)) = (w[0], w[1]);
        // Each side moves on by one step or waits; at least one moves.
        assert!(a1 == a0 || a1 == a0 + 1, "{w:?}");
        assert!(b1 == b0 || b1 == b0 + 1, "{w:?}");
        assert!((a1, b1) != (a0, b0), "{w:?}");
    }
    assert!(joint.len() <= a.len() + b.len());
    // The k-th writing step of each side falls on the same position, while both have one
    // (unless it is a side's step 0, which shows from the start).
    let writes = |t: &Trace| -> Vec<usize> {
        (0..t.len())
            .filter(|&k| t.steps[k].pixels() > k.checked_sub(1).map_or(0, |j| t.steps[j].pixels()))
            .collect()
    };
    let (wa, wb) = (writes(a), writes(b));
    for (ka, kb) in wa.iter().zip(&wb).filter(|(&ka, &kb)| ka > 0 && kb > 0) {
        let pa = joint.iter().position(|&(s, _)| s == *ka).expect("shown");
        let pb = joint.iter().position(|&(_, s)| s == *kb).expect("shown");
        assert_eq!(pa, pb, "write steps {ka} and {kb}");
    }
}

#[test]
fn a_hand_worked_joint_timeline() {
    // A: step 0 prepares, 1 writes, 2 writes, 3 finishes. B: 0, 1 prepare, 2 writes, 3
    // writes, 4 writes (one more pixel).
    let a = trace_writing(&[0, 1, 1, 0]);
    let b = trace_writing(&[0, 0, 1, 1, 1]);
    let joint = align(&a, &b);
    // Piece 1: A [0, 1], B [0, 1, 2]: A waits at 0 first. Piece 2: [2] with [3]. Piece 3: B's
    // [4] alone, A holding at 2. Tail: A's [3], B holding at 4.
    assert_eq!(joint, vec![(0, 0), (0, 1), (1, 2), (2, 3), (2, 4), (3, 4)]);
    check(&a, &b, &joint);
}

#[test]
fn traces_without_pixels_run_from_the_start_together() {
    let a = trace_writing(&[0, 0, 0]);
    let b = trace_writing(&[0]);
    assert_eq!(align(&a, &b), vec![(0, 0), (1, 0), (2, 0)]);
    let empty = Trace::default();
    assert_eq!(align(&empty, &empty), vec![(0, 0)]);
}

#[test]
fn random_traces_keep_the_invariants() {
    // A small xorshift, so the cases are the same every run.
    let mut s = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move |n: u64| {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s % n) as usize
    };
    for _ in 0..2000 {
        let a: Vec<usize> = (0..1 + next(40))
            .map(|_| next(3).saturating_sub(1))
            .collect();
        let b: Vec<usize> = (0..1 + next(40))
            .map(|_| next(4).saturating_sub(2))
            .collect();
        let (ta, tb) = (trace_writing(&a), trace_writing(&b));
        check(&ta, &tb, &align(&ta, &tb));
    }
}

#[test]
fn a_number_reaches_a_whole_number_input_rounded() {
    let mut a = lessons::by_id("dda-line").expect("registered");
    a.set_param("x0", "3.5").expect("valid");
    a.set_param("y1", "9.49").expect("valid");
    let mut b = lessons::by_id("bresenham").expect("registered");
    carry(a.as_ref(), b.as_mut(), &[]);
    let value = |l: &dyn Lesson, name: &str| {
        l.params()
            .into_iter()
            .find(|p| p.name == name)
            .map(|p| p.value.to_text())
            .expect("has it")
    };
    assert_eq!(value(b.as_ref(), "x0"), "4", "3.5 rounds half up");
    assert_eq!(value(b.as_ref(), "y1"), "9");
    assert_eq!(value(b.as_ref(), "y0"), "2", "2.25 rounds to 2");
    // Kept inputs are not carried.
    let mut c = lessons::by_id("circle").expect("registered");
    let mut d = lessons::by_id("circle").expect("registered");
    c.set_param("r", "4").expect("valid");
    c.set_param("variant", "interior").expect("valid");
    carry(
        c.as_ref(),
        d.as_mut(),
        &[("variant".to_owned(), "midpoint".to_owned())],
    );
    assert_eq!(value(d.as_ref(), "r"), "4");
    assert_eq!(value(d.as_ref(), "variant"), "midpoint");
}

#[test]
fn every_offered_comparison_opens_and_follows_its_left_side() {
    for a in lessons::all() {
        let trace = a.trace();
        for s in suggestions(a.as_ref()) {
            let (c, problems) =
                Comparison::new(a.as_ref(), &trace, s.id, s.own.clone()).expect("known lesson");
            assert!(
                problems.is_empty(),
                "{} beside {}: {problems:?}",
                s.label,
                a.id()
            );
            check(&trace, &c.trace, &c.joint);
            // The same lesson: B is A with its own inputs set (which may move others, as a
            // new curve brings its own size).
            if s.id == a.id() {
                let mut want = lessons::by_id(a.id()).expect("registered");
                for p in a.params() {
                    want.set_param(p.name, &p.value.to_text())
                        .expect("A's own values");
                }
                for (name, value) in &s.own {
                    want.set_param(name, value).expect("offered");
                }
                assert_eq!(
                    want.params(),
                    c.lesson.params(),
                    "{} beside {}",
                    s.label,
                    a.id()
                );
                assert_ne!(
                    a.params(),
                    c.lesson.params(),
                    "{} beside {}",
                    s.label,
                    a.id()
                );
            }
        }
    }
    assert!(Comparison::new(
        lessons::by_id("circle").expect("registered").as_ref(),
        &Trace::default(),
        "no-such",
        Vec::new()
    )
    .is_err());
}

#[test]
fn the_ready_made_comparisons_differ_where_they_should() {
    for f in FEATURED {
        let mut a = lessons::by_id(f.a.0).expect("registered");
        for (name, value) in f.a.1 {
            a.set_param(name, value).expect("valid");
        }
        let trace = a.trace();
        let own =
            f.b.1
                .iter()
                .map(|(n, v)| (n.to_string(), v.to_string()))
                .collect();
        let (c, problems) = Comparison::new(a.as_ref(), &trace, f.b.0, own).expect("known");
        assert!(problems.is_empty(), "{}: {problems:?}", f.label);
        check(&trace, &c.trace, &c.joint);
        // The point of each: the two sides do not compute the same thing.
        let same = c.trace.pixels == trace.pixels
            && c.trace
                .steps
                .iter()
                .map(|s| &s.vars)
                .eq(trace.steps.iter().map(|s| &s.vars));
        assert!(!same, "{}: both sides are the same", f.label);
    }
}

#[test]
fn printed_against_corrected_shows_the_missing_diagonal() {
    // ERRATA 18 side by side: r = 2, Algorithm 1.3 as printed beside the corrected listing.
    let mut a = lessons::by_id("circle").expect("registered");
    for (name, value) in [("r", "2"), ("variant", "interior"), ("listing", "printed")] {
        a.set_param(name, value).expect("valid");
    }
    let trace = a.trace();
    let own = vec![("listing".to_owned(), "corrected".to_owned())];
    let (c, _) = Comparison::new(a.as_ref(), &trace, "circle", own).expect("known");
    let distinct = |t: &Trace| {
        t.pixels
            .iter()
            .map(|f| (f.x, f.y))
            .collect::<std::collections::BTreeSet<_>>()
            .len()
    };
    assert_eq!((distinct(&trace), distinct(&c.trace)), (4, 8));
    // At the end, the left has written its 8 writes and the right its 16.
    let (sa, sb) = c.steps(c.len() - 1);
    assert_eq!(
        (trace.pixels_at(sa).len(), c.trace.pixels_at(sb).len()),
        (8, 16)
    );
    // Position of the left's first write: both have written their first eight.
    let first = c.position_of(
        trace
            .steps
            .iter()
            .position(|s| s.pixels() > 0)
            .expect("writes"),
    );
    let (sa, sb) = c.steps(first);
    assert_eq!(
        (trace.steps[sa].pixels(), c.trace.steps[sb].pixels()),
        (8, 8)
    );
}
