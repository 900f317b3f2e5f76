#![cfg(all(feature = "app", feature = "script"))]
//! Your code in the app, driven as a student drives it (egui_kittest): open it, run a script,
//! read the verdict, break a line, run again and find the first difference with both timelines
//! there; the code in the link; a script that never ends; the check on random inputs.

use egui_kittest::kittest::Queryable as _;
use egui_kittest::Harness;
use pixelstep::student::verdict::Verdict;
use pixelstep::ui::canvas::RefineBudget;
use pixelstep::ui::PixelstepApp;

const SOLUTION: &str = include_str!("../src/student/solutions/dda-line.rhai");

fn harness(mut app: PixelstepApp, size: (f32, f32)) -> Harness<'static, PixelstepApp> {
    // Each frame settled: the full view made whole in the frame that asks for it.
    app.refine = RefineBudget::Whole;
    let mut h = Harness::builder()
        .with_size(egui::vec2(size.0, size.1))
        .build_ui_state(|ui, app: &mut PixelstepApp| app.ui(ui), app);
    h.run();
    h
}

/// Runs frames until the script that runs (on its own thread) has come back and been shown.
fn until_done(h: &mut Harness<'_, PixelstepApp>) {
    // A click reaches the app in the next frame or the one after.
    for _ in 0..4 {
        if h.state().code_running() {
            break;
        }
        h.step();
    }
    // Frames one by one: a spinner repaints while the script runs.
    for _ in 0..3000 {
        h.step();
        if !h.state().code_running() {
            h.step();
            h.step();
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    panic!("the script did not come back");
}

/// The app on dda-line with Your code open and `code` in the editor.
fn with_code(link: &str, code: &str, size: (f32, f32)) -> Harness<'static, PixelstepApp> {
    let mut h = harness(PixelstepApp::new(Some(link)), size);
    h.state_mut().set_your_code(true);
    h.state_mut().set_code(code.to_owned());
    h.run();
    h
}

fn click(h: &mut Harness<'_, PixelstepApp>, label: &str) {
    h.get_by_label(label).click();
    h.step();
}

#[test]
fn a_correct_dda_agrees_and_plays_beside_the_lesson() {
    let mut h = with_code("lesson=dda-line", SOLUTION, (1280.0, 800.0));
    click(&mut h, "▶ Run");
    until_done(&mut h);
    let app = h.state();
    assert!(
        matches!(app.verdict(), Some(Verdict::Agrees { .. })),
        "{:?}",
        app.verdict()
    );
    let c = app.comparison().expect("the run is beside the lesson");
    assert!(c.student);
    assert_eq!(c.label(), "Your code");
    // The same pixels, written at the same moments: the joint timeline ends with both sides'
    // pictures equal.
    let (sa, sb) = c.steps(app.span() - 1);
    let picture = |t: &pixelstep::trace::Trace, k: usize| {
        let mut p: Vec<(i64, i64)> = t.pixels_at(k).iter().map(|f| (f.x, f.y)).collect();
        p.sort_unstable();
        p
    };
    assert_eq!(picture(app.trace(), sa), picture(&c.trace, sb));
    assert!(h
        .query_by_label_contains("Your code agrees with the booklet's algorithm")
        .is_some());
    assert!(h.query_by_label("Right · Your code").is_some());
}

#[test]
fn a_broken_line_is_caught_with_both_timelines_at_the_difference() {
    let broken = SOLUTION.replace("while q[i] < end {", "while q[i] <= end {");
    assert_ne!(broken, SOLUTION);
    let mut h = with_code("lesson=dda-line&x1=17", &broken, (1280.0, 800.0));
    click(&mut h, "▶ Run");
    until_done(&mut h);
    let app = h.state();
    let Some(Verdict::Differs(d)) = app.verdict() else {
        panic!("{:?}", app.verdict());
    };
    // The excluded end (17, 9), plotted by the student's 16th plot (see tests/student).
    assert_eq!(d.pixel, Some((17, 9)));
    assert!(d.sentence.contains("plotted (17, 9)"), "{}", d.sentence);
    let c = app.comparison().expect("beside the lesson");
    // The timeline shows the student's step that plotted it; the lesson's side has gone as
    // far toward its own step as the joint timeline lets it while the student's waits there.
    let (sa, sb) = c.steps(app.step());
    assert_eq!(
        sb, d.student_step,
        "at ({sa}, {sb}), the difference at {d:?}"
    );
    assert!(
        sa <= d.lesson_step,
        "at ({sa}, {sb}), the difference at {d:?}"
    );
    // The student's step there plotted (17, 9).
    let plotted = c.trace.pixels_at(sb);
    assert!(plotted.iter().any(|f| (f.x, f.y) == (17, 9)));
    assert!(h
        .query_by_label_contains("First difference: your step")
        .is_some());
    // Fixed and run again: it agrees, and the ring is gone.
    h.state_mut().set_code(SOLUTION.to_owned());
    h.run();
    click(&mut h, "▶ Run");
    until_done(&mut h);
    assert!(h.state().verdict().is_some_and(Verdict::agrees));
}

#[test]
fn the_code_is_in_the_link_and_opens_again() {
    let mine = format!("// mine\n{SOLUTION}");
    let mut h = with_code("lesson=dda-line", &mine, (1280.0, 800.0));
    h.run();
    let link = h.state().permalink();
    assert!(link.contains("&yours=1&code="), "{link}");
    let mut again = harness(PixelstepApp::new(Some(&link)), (1280.0, 800.0));
    assert!(again.state().your_code());
    assert_eq!(again.state_mut().code(), mine);
    // It runs by itself, since it came in a link.
    until_done(&mut again);
    assert!(again.state().verdict().is_some_and(Verdict::agrees));
    // A garbled code field is named, and the editor keeps the starter.
    let garbled = harness(
        PixelstepApp::new(Some("lesson=dda-line&yours=1&code=@@@")),
        (1280.0, 800.0),
    );
    let message = garbled.state().message().unwrap_or_default().to_owned();
    assert!(message.contains("code="), "{message}");
    assert!(garbled.state().your_code());
}

#[test]
fn a_script_that_never_ends_stops_at_its_line() {
    let mut h = with_code(
        "lesson=dda-line",
        "let n = 0;\nwhile true {\n    n += 1;\n}\n",
        (1280.0, 800.0),
    );
    click(&mut h, "▶ Run");
    until_done(&mut h);
    let Some(Verdict::Failed(e)) = h.state().verdict() else {
        panic!("{:?}", h.state().verdict());
    };
    assert!(e.message.contains("stopped after"), "{}", e.message);
    assert!((2..=3).contains(&e.line), "{e:?}");
    // The partial trace plays beside the lesson, at the step where it stopped.
    let c = h.state().comparison().expect("beside the lesson");
    assert!(c.trace.len() > 1);
    assert!(h.query_by_label_contains("Your script stopped").is_some());
}

#[test]
fn a_syntax_error_names_its_line_and_shows_nothing_beside() {
    let mut h = with_code("lesson=dda-line", "let a = 1;\nlet = 2;\n", (1280.0, 800.0));
    click(&mut h, "▶ Run");
    until_done(&mut h);
    let Some(Verdict::Failed(e)) = h.state().verdict() else {
        panic!("{:?}", h.state().verdict());
    };
    assert!(e.syntax && e.line == 2, "{e:?}");
    assert!(h.state().comparison().is_none());
    assert!(h.query_by_label_contains("▲ line 2, column").is_some());
}

#[test]
fn the_check_on_random_inputs_counts_and_opens_the_failing_input() {
    // Tall enough that the report's button is in view without scrolling the side panel.
    let mut h = with_code("lesson=dda-line", SOLUTION, (2000.0, 1700.0));
    click(&mut h, "Check on random inputs");
    until_done(&mut h);
    let report = h.state().check_report().expect("done").clone();
    assert_eq!((report.tried, report.agreed), (200, 200));
    assert!(report.failure.is_none());
    assert!(h
        .query_by_label_contains("Agrees on all 200 random inputs")
        .is_some());

    // Rounding half to even is caught on some practice input, shrunk, and opens.
    let bankers = SOLUTION.replace(
        "p[j] = exact_round(a, b, q[i], m);",
        "p[j] = round_half_even(q[j]);",
    );
    assert_ne!(bankers, SOLUTION);
    let bankers = format!(
        "fn round_half_even(v) {{ let f = floor(v); let d = v - f; \
         if d > 0.5 || (d == 0.5 && f % 2.0 != 0.0) {{ f + 1.0 }} else {{ f }} }}\n{bankers}"
    );
    h.state_mut().set_code(bankers);
    h.run();
    click(&mut h, "Check on random inputs");
    until_done(&mut h);
    let report = h.state().check_report().expect("done").clone();
    let failure = report
        .failure
        .expect("rounding half to even differs somewhere");
    assert!(report.agreed < report.tried);
    click(&mut h, "Open that input");
    until_done(&mut h);
    // The report stays, beside the run on its input.
    assert!(h.state().check_report().is_some());
    let app = h.state();
    assert!(
        matches!(app.verdict(), Some(Verdict::Differs(_))),
        "{:?} {:?} {}",
        app.verdict(),
        failure,
        app.permalink()
    );
    let link = app.permalink();
    for (name, value) in &failure.inputs {
        assert!(
            link.contains(&format!("&{name}={value}")),
            "{name}={value} in {link}"
        );
    }
}

#[test]
fn on_a_phone_your_code_is_a_tab_with_the_editor() {
    let mut h = with_code("lesson=dda-line", SOLUTION, (390.0, 844.0));
    h.run();
    assert!(h.query_by_label("Your code").is_some(), "the tab");
    click(&mut h, "▶ Run");
    until_done(&mut h);
    assert!(h.state().verdict().is_some_and(Verdict::agrees));
}

#[test]
fn a_deck_slide_keeps_a_student_s_code_run_beside_the_lesson() {
    let broken = SOLUTION.replace("while q[i] < end {", "while q[i] <= end {");
    let mut h = with_code("lesson=dda-line&x1=17", &broken, (1280.0, 800.0));
    click(&mut h, "▶ Run");
    until_done(&mut h);
    h.state_mut().add_to_deck();
    h.state_mut().set_your_code(false);
    h.state_mut().select(0);
    h.run();
    assert!(!h.state().your_code());
    h.state_mut().go_to_slide(0);
    until_done(&mut h);
    let app = h.state();
    assert!(app.your_code());
    assert!(
        matches!(app.verdict(), Some(Verdict::Differs(d)) if d.pixel == Some((17, 9))),
        "{:?}",
        app.verdict()
    );
}

#[test]
fn every_lesson_s_own_script_agrees_when_run_from_the_editor() {
    for contract in pixelstep::student::CONTRACTS {
        let mut h = with_code(
            &format!("lesson={}", contract.id),
            contract.solution,
            (1280.0, 800.0),
        );
        click(&mut h, "▶ Run");
        until_done(&mut h);
        let app = h.state();
        assert!(
            app.verdict().is_some_and(Verdict::agrees),
            "{}: {:?}",
            contract.id,
            app.verdict()
        );
        let c = app.comparison().expect("beside the lesson");
        assert!(c.student && !c.is_empty(), "{}", contract.id);
        // The sentence for the right-hand side names a line of the student's code.
        let beside = app.description_beside().unwrap_or_default();
        assert!(
            beside.starts_with("Step 1 of "),
            "{}: {beside}",
            contract.id
        );
    }
}

#[test]
fn a_changed_input_runs_the_code_again_beside_the_lesson() {
    let broken = SOLUTION.replace("while q[i] < end {", "while q[i] <= end {");
    let mut h = with_code("lesson=dda-line", &broken, (1280.0, 800.0));
    click(&mut h, "▶ Run");
    until_done(&mut h);
    // On the default x1 = 17.5 the mistake changes nothing (see tests/student).
    assert!(h.state().verdict().is_some_and(Verdict::agrees));
    // x1 = 17, as a drag would set it: the code runs again by itself, and now differs.
    h.state_mut()
        .lesson_mut()
        .set_param("x1", "17")
        .expect("a valid input");
    h.state_mut().rerun();
    h.step();
    until_done(&mut h);
    let app = h.state();
    assert!(
        matches!(app.verdict(), Some(Verdict::Differs(d)) if d.pixel == Some((17, 9))),
        "{:?}",
        app.verdict()
    );
    let c = app.comparison().expect("beside the lesson");
    assert!(c.trace.pixels.iter().any(|f| (f.x, f.y) == (17, 9)));
}
