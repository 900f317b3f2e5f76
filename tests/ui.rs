#![cfg(feature = "app")]
//! The app driven as a user drives it, with egui_kittest: keys, clicks and drags, then a look
//! at what the labels say.

use egui::Key;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use egui_kittest::Harness;
use pixelstep::ui::canvas::RefineBudget;
use pixelstep::ui::PixelstepApp;

fn harness(mut app: PixelstepApp) -> Harness<'static, PixelstepApp> {
    // Each frame settled: the full view made whole in the frame that asks for it.
    app.refine = RefineBudget::Whole;
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut PixelstepApp| app.ui(ui), app);
    h.run();
    h
}

/// Presses `keys` in one frame (a burst, as a clicker sends), then runs that frame.
fn press(h: &mut Harness<'_, PixelstepApp>, keys: &[Key]) {
    for &key in keys {
        h.key_press(key);
    }
    h.run();
}

/// Drags from `at` by `by`, a frame at each of the press, the move and the release.
fn drag(h: &mut Harness<'_, PixelstepApp>, at: egui::Pos2, by: egui::Vec2) {
    h.drag_at(at);
    h.run();
    h.hover_at(at + by);
    h.run();
    h.drop_at(at + by);
    h.run();
}

/// Asserts that the timeline shows step `n` (counting from 1); `at` says where, if it fails.
fn assert_shows_step(h: &Harness<'_, PixelstepApp>, n: usize, at: &str) {
    let label = step_label(h);
    assert!(label.starts_with(&format!("Step {n} of")), "{at}: {label}");
}

/// The timeline's "Step k of n · line l" (the sentence under the canvas starts with "Step "
/// too, but has no "·").
fn step_label(h: &Harness<'_, PixelstepApp>) -> String {
    let texts: Vec<String> = h
        .query_all_by_label_contains("Step ")
        .map(|node| {
            // A label's text is its accessible value.
            node.value()
                .or_else(|| node.accesskit_node().label())
                .unwrap_or_default()
        })
        .collect();
    texts
        .iter()
        .find(|t| t.contains(" · line"))
        .or(texts.first())
        .cloned()
        .unwrap_or_default()
}

#[test]
fn the_sentence_under_the_canvas_says_the_step() {
    let mut h = harness(PixelstepApp::default());
    press(&mut h, &[Key::ArrowRight]);
    let said = h.state().description();
    assert!(said.starts_with("Step 2 of "), "{said}");
    assert!(
        h.query_by_label(&said).is_some(),
        "the sentence is shown: {said}"
    );
}

#[test]
fn every_lesson_steps_with_the_keys_and_reruns_on_drag() {
    let count = pixelstep::lessons::all().len();
    for k in 0..count {
        let mut h = harness(PixelstepApp::default());
        h.state_mut().select(k);
        h.run();
        let id = h.state().lesson().id();
        assert_shows_step(&h, 1, id);
        // The first step with a variable that step 1 does not have: its row appears when the
        // timeline reaches it.
        let steps = &h.state().trace().steps;
        let (first_new, new_var) = steps
            .iter()
            .enumerate()
            .skip(1)
            .find_map(|(k, s)| {
                s.vars
                    .iter()
                    .map(|(name, _)| *name)
                    .find(|name| steps[0].var(name).is_none())
                    .map(|name| (k, name))
            })
            .expect("some step sets a new variable");
        assert!(
            h.query_by_label(new_var).is_none(),
            "{id}: {new_var} not set yet"
        );

        press(&mut h, &[Key::ArrowRight]);
        assert_eq!(h.state().step(), 1, "{id}");
        assert_shows_step(&h, 2, id);
        for _ in 1..first_new {
            h.key_press(Key::ArrowRight);
        }
        h.run();
        assert_eq!(h.state().step(), first_new, "{id}");
        assert!(
            h.query_by_label(new_var).is_some(),
            "{id}: {new_var} appears at step {}",
            first_new + 1
        );
        press(&mut h, &[Key::Home, Key::ArrowRight]);
        assert_eq!(h.state().step(), 1, "{id}");

        // Two presses in one frame are two steps (clickers send bursts).
        press(&mut h, &[Key::PageDown, Key::PageDown]);
        assert_eq!(h.state().step(), 3, "{id}");
        press(&mut h, &[Key::ArrowLeft]);
        assert_eq!(h.state().step(), 2, "{id}");
        press(&mut h, &[Key::End]);
        let last = h.state().trace().len() - 1;
        assert_eq!(h.state().step(), last, "{id}");
        press(&mut h, &[Key::Home]);
        assert_eq!(h.state().step(), 0, "{id}");

        // Drag the last handle and check that the algorithm ran again on the new input.
        let before = h.state().lesson().params();
        let trace_before = h.state().trace().clone();
        let name = h.state().lesson().handles().last().expect("a handle").name;
        let handle = h.get_by_label(&format!("Drag {name}")).rect().center();
        drag(&mut h, handle, egui::vec2(-120.0, 90.0));
        let after = h.state().lesson().params();
        assert_ne!(before, after, "{id}: the drag moved {name}");
        // A new run: new pixels, or (for the ray lessons, which write none) new steps.
        assert_ne!(
            &trace_before,
            h.state().trace(),
            "{id}: the trace ran again"
        );
    }
}

#[test]
fn the_buttons_step_and_the_listing_lights_the_line() {
    let mut h = harness(PixelstepApp::default());
    h.get_by_label("Next ▶").click();
    h.run();
    h.get_by_label("Next ▶").click();
    h.run();
    assert_eq!(h.state().step(), 2);
    let line = h.state().trace().steps[2].line;
    assert!(
        step_label(&h).ends_with(&format!("line {line}")),
        "{}",
        step_label(&h)
    );
    h.get_by_label("◀ Back").click();
    h.run();
    assert_eq!(h.state().step(), 1);
    h.get_by_label("End ▶|").click();
    h.run();
    assert_eq!(h.state().step(), h.state().trace().len() - 1);
}

#[test]
fn a_garbled_permalink_opens_with_defaults_and_a_message() {
    let mut h = harness(PixelstepApp::new(Some(
        "#lesson=grid-walk&x0=NaN&step=zzz&bogus",
    )));
    h.run();
    assert_eq!(h.state().lesson().id(), "grid-walk");
    let message = h.state().message().expect("a message").to_owned();
    assert!(
        message.contains("x0") && message.contains("step=zzz") && message.contains("bogus"),
        "{message}"
    );
    assert!(h.query_by_label_contains("Ignored in the link").is_some());
    let mut h = harness(PixelstepApp::new(Some("#lesson=dda-line&x1=20&step=9999")));
    h.run();
    assert_eq!(
        h.state().step(),
        h.state().trace().len() - 1,
        "clamped to the last step"
    );
}

#[test]
fn the_variant_drop_down_switches_the_circle_listing() {
    let mut h = harness(PixelstepApp::new(Some("#lesson=circle&variant=midpoint")));
    h.run();
    assert!(h.query_by_label_contains("P ⇐ 1 − 4r").is_some());
    h.get_by_label("variant").click();
    h.run();
    h.get_by_label("interior").click();
    h.run();
    assert_eq!(h.state().lesson().params()[1].value.to_text(), "interior");
    assert!(h.query_by_label_contains("P ⇐ 0").is_some());
}

#[test]
fn polygon_vertices_are_added_and_removed_with_buttons() {
    let mut h = harness(PixelstepApp::new(Some("#lesson=polygon-fill")));
    h.run();
    let count = |h: &Harness<'_, PixelstepApp>| h.state().lesson().handles().len();
    assert_eq!(count(&h), 5);
    h.get_by_label("Add vertex").click();
    h.run();
    assert_eq!(count(&h), 6);
    assert!(h.query_by_label("Drag v5").is_some());
    for _ in 0..5 {
        h.get_by_label("Remove vertex").click();
        h.run();
    }
    assert_eq!(count(&h), 3, "never fewer than three");
}

#[test]
fn lecture_keys_blank_hide_and_enlarge() {
    let mut h = harness(PixelstepApp::default());
    assert!(h.query_by_label("Variables").is_some());
    press(&mut h, &[Key::L]);
    assert!(h.state().lecture());
    assert!(h.state().permalink().ends_with("&lecture=1"));
    assert!((h.ctx.zoom_factor() - pixelstep::ui::app::LECTURE_ZOOM).abs() < 1e-6);
    // Lecture mode gives the grid the room: the listing and variables are put away, and the
    // current line stands under the canvas. H brings them back, H again puts them away.
    h.run();
    assert!(h.query_by_label("Variables").is_none());
    let line = h.state().trace().steps[0].line;
    let text = pixelstep::lessons::Lesson::listing(h.state().lesson())
        .iter()
        .find(|l| l.number == line)
        .map(|l| format!("line {line}:  {}", l.text))
        .unwrap_or_default();
    assert!(
        h.query_by_label(&text).is_some(),
        "no {text:?} under the canvas"
    );
    press(&mut h, &[Key::H]);
    assert!(h.query_by_label("Variables").is_some());
    press(&mut h, &[Key::H]);
    assert!(h.query_by_label("Variables").is_none());
    // B blanks everything but a hint; B again restores the lesson at the same step.
    press(&mut h, &[Key::ArrowRight]);
    press(&mut h, &[Key::B]);
    assert!(h.query_by_label_contains("Step ").is_none());
    assert!(h.query_by_label("B: back to the lesson").is_some());
    press(&mut h, &[Key::B]);
    assert_shows_step(&h, 2, "B again");
    press(&mut h, &[Key::L]);
    assert!(!h.state().lecture());
    assert!((h.ctx.zoom_factor() - 1.0).abs() < 1e-6);
}

#[test]
fn the_clicker_goes_on_to_the_next_view_of_the_deck() {
    use pixelstep::ui::permalink::encode;
    let link = format!(
        "lesson=circle&r=3&step=0&deck={}%7C{}&slide=1",
        encode("lesson=circle&r=3&step=0"),
        encode("lesson=dda-line&step=0")
    );
    let mut h = harness(PixelstepApp::new(Some(&link)));
    press(&mut h, &[Key::End]);
    press(&mut h, &[Key::PageDown]);
    assert_eq!(h.state().lesson().id(), "dda-line");
    assert_shows_step(&h, 1, "the next view");
    // Back before the first step: the previous view, at the step its link gives.
    press(&mut h, &[Key::PageUp]);
    assert_eq!(h.state().lesson().id(), "circle");
    assert_eq!(h.state().deck().1, 0);
}

#[test]
fn the_quiz_stops_before_each_pixel_and_checks_the_click() {
    let mut h = harness(PixelstepApp::new(Some("lesson=dda-line&step=0")));
    press(&mut h, &[Key::Q]);
    assert!(h.state().quiz().on);
    // Step on until the app holds before the first pixel-writing step.
    for _ in 0..40 {
        if h.state().quiz().awaiting.is_some() {
            break;
        }
        press(&mut h, &[Key::ArrowRight]);
    }
    let k = h
        .state()
        .quiz()
        .awaiting
        .expect("a question before the first pixel");
    let steps = h.state().trace().steps.clone();
    assert!(steps[k].pixels() > steps[k - 1].pixels());
    assert_eq!(h.state().timeline().step, k - 1, "held before the step");
    // Pressing on does not get past the question.
    press(&mut h, &[Key::ArrowRight]);
    assert_eq!(h.state().timeline().step, k - 1);
    assert!(h
        .query_by_label_contains("Predict: click the pixel")
        .is_some());
    // The right pixel is accepted and the step taken.
    let p = h.state().trace().pixels[steps[k - 1].pixels()];
    h.state_mut().answer([p.x as f64 + 0.2, p.y as f64 - 0.3]);
    h.run();
    let q = h.state().quiz();
    assert_eq!((q.right, q.asked), (1, 1));
    assert!(q
        .feedback
        .as_ref()
        .is_some_and(|(ok, t)| *ok && t.starts_with("Right")));
    assert_eq!(h.state().timeline().step, k);
    // The next question: a wrong pixel is refused, with the right one named.
    for _ in 0..40 {
        if h.state().quiz().awaiting.is_some() {
            break;
        }
        press(&mut h, &[Key::ArrowRight]);
    }
    let k2 = h.state().quiz().awaiting.expect("a second question");
    let steps = h.state().trace().steps.clone();
    let truth = h.state().trace().pixels[steps[k2 - 1].pixels()];
    h.state_mut()
        .answer([truth.x as f64 + 5.0, truth.y as f64 + 5.0]);
    h.run();
    let q = h.state().quiz();
    assert_eq!((q.right, q.asked), (1, 2));
    let (ok, text) = q.feedback.clone().expect("feedback");
    assert!(
        !ok && text.contains(&format!("({}, {})", truth.x, truth.y)),
        "{text}"
    );
    assert!(h.query_by_label_contains("Quiz: 1 right of 2").is_some());
    // Q again ends it.
    press(&mut h, &[Key::Q]);
    assert!(!h.state().quiz().on);
}

#[test]
fn side_by_side_steps_both_on_one_timeline_and_a_drag_moves_both() {
    let link = "lesson=circle&r=2&variant=interior&listing=printed&vs=circle&vs.listing=corrected";
    let mut h = harness(PixelstepApp::new(Some(link)));
    assert_eq!(h.state().message(), None);
    let (left, right) = {
        let app = h.state();
        let c = app.comparison().expect("a lesson beside");
        (app.trace().len(), c.trace.len())
    };
    assert!(right > left, "the corrected walk goes one row further");
    // Both headings and both listings' loop lines are shown.
    assert!(h.query_by_label_contains("Left · §1.6.6").is_some());
    assert!(h
        .query_by_label_contains("Right · §1.6.6 Midpoint circle, listing = corrected")
        .is_some());
    assert!(h.query_by_label_contains("while y < −x do").is_some());
    assert!(h.query_by_label_contains("while y ≤ −x do").is_some());
    // The sentence says both steps.
    assert!(h.state().description_beside().is_some());
    // End: each side at its own last step.
    press(&mut h, &[Key::End]);
    let app = h.state();
    let c = app.comparison().expect("still beside");
    assert_eq!(app.step(), c.len() - 1);
    assert_eq!(c.steps(app.step()), (left - 1, right - 1));
    assert_eq!(app.lesson_step(), left - 1);
    // The link carries the comparison and reopens it at the same position.
    let permalink = app.permalink();
    assert!(
        permalink.contains("&vs=circle&vs.listing=corrected"),
        "{permalink}"
    );
    let again = PixelstepApp::new(Some(&permalink));
    assert_eq!(
        again.comparison().map(|c| c.steps(again.step())),
        Some((left - 1, right - 1))
    );
    // Drag the right-hand centre: the left lesson's centre moves too.
    let centres: Vec<egui::Pos2> = h
        .query_all_by_label("Drag centre")
        .map(|n| n.rect().center())
        .collect();
    assert_eq!(centres.len(), 2, "one handle on each canvas");
    let right_centre = if centres[0].x > centres[1].x {
        centres[0]
    } else {
        centres[1]
    };
    drag(&mut h, right_centre, egui::vec2(-60.0, 0.0));
    let cx = |l: &dyn pixelstep::lessons::Lesson| {
        l.params()
            .into_iter()
            .find(|p| p.name == "cx")
            .map(|p| p.value.to_text())
    };
    let app = h.state();
    let c = app.comparison().expect("still beside");
    assert_ne!(
        cx(app.lesson()),
        Some("12".to_owned()),
        "the left centre moved"
    );
    assert_eq!(
        cx(app.lesson()),
        cx(c.lesson.as_ref()),
        "both centres agree"
    );
    // The quiz asks about one lesson: refused while comparing.
    press(&mut h, &[Key::Q]);
    assert!(!h.state().quiz().on);
    assert!(h
        .state()
        .message()
        .is_some_and(|m| m.contains("stop comparing")));
}

#[test]
fn the_compare_menu_puts_a_variant_beside_the_lesson() {
    let mut h = harness(PixelstepApp::new(Some("lesson=texture")));
    h.get_by_label("Compare").click();
    h.run();
    h.get_by_label("filter = nearest").click();
    h.run();
    let app = h.state();
    let c = app.comparison().expect("a variant beside");
    assert_eq!(c.own, vec![("filter".to_owned(), "nearest".to_owned())]);
    assert!(h.query_by_label_contains("Right · §").is_some());
    h.get_by_label("Compare: on").click();
    h.run();
    h.get_by_label("Stop comparing").click();
    h.run();
    assert!(h.state().comparison().is_none());
}

#[test]
fn the_quiz_asks_the_sign_of_p_with_buttons_and_keeps_a_practice_seed() {
    let mut h = harness(PixelstepApp::new(Some("lesson=circle&quiz=1&practice=3")));
    assert!(h.state().quiz().on, "quiz=1 opens with the quiz on");
    assert_eq!(h.state().practice(), Some(3));
    // The inputs are practice #3's.
    let mut want = pixelstep::lessons::by_id("circle").expect("registered");
    want.practise(3);
    assert_eq!(h.state().lesson().params(), want.params());
    assert!(h.state().permalink().contains("&quiz=1&practice=3"));
    // Step on to the first `if P > 0`, answered with its buttons.
    let mut question = None;
    for _ in 0..80 {
        match h.state().quiz().question.clone() {
            Some(pixelstep::lessons::quiz::Question::Pixel) => {
                // Answer pixel questions rightly to get on.
                let k = h.state().quiz().awaiting.expect("waiting");
                let steps = h.state().trace().steps.clone();
                let p = h.state().trace().pixels[steps[k - 1].pixels()];
                h.state_mut().answer([p.x as f64, p.y as f64]);
                h.run();
            }
            Some(q) => {
                question = Some(q);
                break;
            }
            None => {
                press(&mut h, &[Key::ArrowRight]);
            }
        }
    }
    let Some(pixelstep::lessons::quiz::Question::Choice {
        options, answer, ..
    }) = question
    else {
        panic!("a choice about P: {question:?}");
    };
    assert!(options[0].starts_with("P > 0"), "{options:?}");
    let before = h.state().quiz().right;
    h.get_by_label(&options[answer]).click();
    h.run();
    let q = h.state().quiz();
    assert_eq!(q.right, before + 1, "{:?}", q.feedback);
    assert!(q.question.is_none());
    // A new practice input: the next seed, from the first step, and a changed input ends it.
    h.get_by_label("New practice input").click();
    h.run();
    assert_eq!(h.state().practice(), Some(4));
    assert_eq!(h.state().step(), 0);
    h.state_mut()
        .lesson_mut()
        .set_param("r", "5")
        .expect("valid");
    h.state_mut().rerun();
    assert_eq!(h.state().practice(), None);
}

#[test]
fn a_deck_keeps_a_comparison() {
    let mut app = PixelstepApp::new(Some(
        "lesson=circle&r=6&variant=interior&listing=printed&vs=circle&vs.listing=corrected&step=3",
    ));
    app.add_to_deck();
    assert!(app.deck().0[0].contains("&vs=circle&vs.listing=corrected"));
    // A second slide without one, then back to the first.
    let dda = pixelstep::lessons::all()
        .iter()
        .position(|l| l.id() == "dda-line")
        .expect("registered");
    app.select(dda);
    app.add_to_deck();
    assert!(app.comparison().is_none());
    app.go_to_slide(1);
    assert!(app.comparison().is_none());
    app.go_to_slide(0);
    let c = app
        .comparison()
        .expect("the comparison comes back with its slide");
    assert_eq!(c.own, vec![("listing".to_owned(), "corrected".to_owned())]);
    assert_eq!(app.step(), 3);
}

/// The app keeps the variables of a window of steps only; wherever the timeline goes (End,
/// Home, a step back from the end, a link to a step), the step shown and the one before have
/// theirs, side by side too, and the variables panel shows them.
#[test]
fn the_step_shown_always_has_its_variables() {
    let shows = |h: &Harness<'_, PixelstepApp>| {
        let app = h.state();
        let k = app.lesson_step();
        assert!(app.trace().shows(k), "step {k} of {}", app.trace().len());
        assert!(!app.trace().steps[k].vars.is_empty(), "step {k}");
        if let Some(c) = app.comparison() {
            let b = c.steps(app.step()).1;
            assert!(c.trace.shows(b), "the right-hand step {b}");
        }
    };
    for link in [
        "lesson=dda-line&width=64&height=48&x0=1.5&y0=2.25&x1=60.5&y1=40",
        "lesson=triangle-fill&step=900",
        "lesson=circle&r=30&vs=circle&vs.variant=interior",
    ] {
        let mut h = harness(PixelstepApp::new(Some(link)));
        shows(&h);
        let len = h.state().span();
        assert!(len > 64, "{link}: {len} steps, longer than a window");
        press(&mut h, &[Key::End]);
        shows(&h);
        assert_eq!(h.state().step(), len - 1);
        // The end of a long trace is outside the first window: the sentence under the canvas
        // names its variables (it has none to name without them).
        let said = h.state().description();
        assert!(said.contains(" = "), "{link}: {said}");
        for _ in 0..40 {
            h.key_press(Key::ArrowLeft);
        }
        h.run();
        shows(&h);
        assert_eq!(h.state().step(), len - 41);
        press(&mut h, &[Key::Home]);
        shows(&h);
    }
}

#[test]
fn the_canvas_zooms_pans_and_keeps_its_zoom_in_the_link() {
    let link = "lesson=dda-line&x0=1&y0=1&x1=62&y1=40&width=64&height=48";
    let mut h = harness(PixelstepApp::new(Some(link)));
    assert!(h.state().zoom().is_fit());
    assert!(h.query_by_label_contains("Zoom: whole grid").is_some());
    let handles = |h: &Harness<'_, PixelstepApp>| {
        ["Drag p1", "Drag p2"]
            .into_iter()
            .filter(|name| h.query_by_label(name).is_some())
            .count()
    };
    assert_eq!(handles(&h), 2, "both end points are shown at the fit");

    // + zooms in about the middle of the grid, and the link says so.
    press(&mut h, &[Key::Plus]);
    let zoom = h.state().zoom();
    assert_eq!(zoom.factor, 2.0);
    assert_eq!(zoom.centre, [31.5, 23.5], "the middle of a 64 × 48 grid");
    assert!(
        h.state().permalink().contains("&zoom=2,31.5,23.5"),
        "{}",
        h.state().permalink()
    );
    assert!(h.query_by_label_contains("Zoom 2×").is_some());
    // Zoomed in 4× on the middle, the end points (1, 1) and (62, 40) are off the frame: they
    // are neither drawn nor draggable.
    press(&mut h, &[Key::Plus]);
    assert_eq!(h.state().zoom().factor, 4.0);
    assert_eq!(handles(&h), 0, "the end points are off the frame");

    // A drag on the grid pans it: dragging right shows what is to the left.
    let canvas = h
        .query_by_label_contains("Zoom 4×")
        .expect("the zoom label")
        .rect();
    let at = egui::pos2(300.0, canvas.top() - 300.0);
    drag(&mut h, at, egui::vec2(80.0, 0.0));
    let panned = h.state().zoom();
    assert_eq!(panned.factor, 4.0);
    assert!(
        panned.centre[0] < 31.5 && (panned.centre[1] - 23.5).abs() < 1e-6,
        "{panned:?}"
    );
    // The trace did not run again: a pan is not a drag of an input.
    assert!(h
        .state()
        .lesson()
        .params()
        .iter()
        .any(|p| p.name == "x0" && p.value.to_text() == "1"));

    // The wheel zooms about the pointer: wheeling over the lower left zooms in on it.
    press(&mut h, &[Key::Num0]);
    assert!(h.state().zoom().is_fit(), "0 shows the whole grid");
    assert!(!h.state().permalink().contains("zoom="));
    let lower_left = egui::pos2(120.0, canvas.top() - 120.0);
    h.hover_at(lower_left);
    h.run();
    for _ in 0..4 {
        h.event(egui::Event::MouseWheel {
            unit: egui::MouseWheelUnit::Point,
            delta: egui::vec2(0.0, 120.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Wheel,
            modifiers: egui::Modifiers::NONE,
        });
        h.run();
    }
    let wheeled = h.state().zoom();
    assert!(wheeled.factor > 2.0, "{wheeled:?}");
    assert!(
        wheeled.centre[0] < 31.5 && wheeled.centre[1] < 23.5,
        "zoomed in on the lower left: {wheeled:?}"
    );
    // − zooms out; all the way out is the fit again.
    for _ in 0..8 {
        h.key_press(Key::Minus);
    }
    h.run();
    assert!(h.state().zoom().is_fit());

    // The link's zoom reopens the same view, and a garbled one is named and left out.
    let again = PixelstepApp::new(Some(&format!("{link}&zoom=3,2.5,4")));
    assert_eq!(again.message(), None);
    assert_eq!(again.zoom().factor, 3.0);
    assert_eq!(again.zoom().centre, [2.5, 4.0]);
    for bad in ["abc", "0.5,1,1", "NaN,1,1", "2,inf,1", "2,1", "2,1,1,1"] {
        let app = PixelstepApp::new(Some(&format!("{link}&zoom={bad}")));
        assert!(app.zoom().is_fit(), "zoom={bad}");
        assert!(
            app.message()
                .is_some_and(|m| m.contains(&format!("zoom={bad}"))),
            "zoom={bad}: {:?}",
            app.message()
        );
    }
    // A zoom past what the canvas can show, or a centre off the grid, is brought back.
    let mut h = harness(PixelstepApp::new(Some(&format!(
        "{link}&zoom=1e30,-1e300,1e300"
    ))));
    h.run();
    let z = h.state().zoom();
    assert!(z.factor.is_finite() && z.factor < 1e3, "{z:?}");
    // Near the grid's top left corner, as far as the grid still covers the canvas.
    assert!(z.centre[0] < 8.0 && z.centre[1] > 40.0, "{z:?}");
    // Another lesson starts at the fit.
    h.state_mut().select(0);
    h.run();
    assert!(h.state().zoom().is_fit());
}

#[test]
fn stepping_never_moves_the_side_panel() {
    // The review saw perspective's grid go from 31 to 25 px a cell as a wide value widened the
    // variables panel. The "Variables" heading's left edge is the panel's: it must stay put.
    for lesson in ["perspective", "texture", "polygon-fill", "raytrace"] {
        let mut h = harness(PixelstepApp::new(Some(&format!("lesson={lesson}"))));
        let left = |h: &Harness<'_, PixelstepApp>| h.get_by_label("Variables").rect().left();
        let first = left(&h);
        let len = h.state().span();
        let every = (len / 60).max(1);
        let mut k = 0;
        while k + every < len {
            for _ in 0..every {
                h.key_press(Key::ArrowRight);
            }
            h.run();
            k += every;
            let now = left(&h);
            assert!(
                (now - first).abs() < 0.5,
                "{lesson}, step {k}: the panel moved from x = {first} to {now}"
            );
        }
    }
}

/// The texts painted in the last frame (the canvas's captions, which are not widgets).
fn painted_texts(h: &Harness<'_, PixelstepApp>) -> Vec<String> {
    h.output()
        .shapes
        .iter()
        .filter_map(|c| match &c.shape {
            egui::Shape::Text(t) => Some(t.galley.text().to_owned()),
            _ => None,
        })
        .collect()
}

#[test]
fn the_full_view_says_preview_until_it_is_refined_and_a_drag_starts_it_again() {
    let mut app = PixelstepApp::new(Some("lesson=photon-map"));
    // One of its 64 parts a frame: the same frames on any machine.
    app.refine = RefineBudget::Parts(1);
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .build_ui_state(|ui, app: &mut PixelstepApp| app.ui(ui), app);
    let caption = |h: &Harness<'_, PixelstepApp>| {
        painted_texts(h)
            .into_iter()
            .find(|t| t.contains("finer"))
            .unwrap_or_default()
    };
    // Refined frame after frame (a frame may run its passes twice, so count up to twice).
    let mut frames = 0;
    let mut seen = Vec::new();
    loop {
        h.step();
        frames += 1;
        let now = caption(&h);
        if !now.contains("preview") || frames > 200 {
            break;
        }
        seen.push(now);
    }
    assert!(
        (16..=64).contains(&frames),
        "finished after {frames} frames: {seen:?}"
    );
    // The share said grows frame by frame, from a coarse start.
    let shares: Vec<u32> = seen
        .iter()
        .filter_map(|t| {
            t.split("(preview: ")
                .nth(1)?
                .split(' ')
                .next()?
                .parse()
                .ok()
        })
        .collect();
    assert_eq!(shares.len(), seen.len(), "{seen:?}");
    assert!(shares[0] <= 15, "{seen:?}");
    assert!(shares.windows(2).all(|s| s[0] < s[1]), "{seen:?}");
    assert!(caption(&h).contains("8× finer"), "{:?}", caption(&h));
    // Nothing left to refine: the app stops asking for frames.
    h.run();
    // The light moved: the picture is made again, a preview first.
    h.state_mut().lesson_mut().drag(0, [30.0, 20.0]);
    h.state_mut().rerun();
    h.step();
    assert!(caption(&h).contains("preview"), "{:?}", caption(&h));
}

#[test]
fn each_drop_down_shows_its_own_name_before_its_value() {
    // egui's own label sits on a box's right, where in the top bar it read as the next box's
    // name: "Lesson [0.2] radius".
    let mut h = harness(PixelstepApp::new(Some("#lesson=photon-map")));
    h.run();
    let texts = painted_texts(&h);
    for shown in ["radius: 0.2", "index: 1.5", "show: both", "4 steps/s"] {
        assert!(
            texts.iter().any(|t| t == shown),
            "{shown:?} not in {texts:?}"
        );
    }
    for alone in ["radius", "index", "show", "Speed"] {
        assert!(
            !texts.iter().any(|t| t == alone),
            "{alone:?} painted apart from its box"
        );
    }
    let drawn = pixelstep::ui::controls::drawn(&h.ctx).expect("a frame drawn");
    let picker = drawn
        .controls
        .iter()
        .find(|c| c.name == "Lesson")
        .expect("the picker")
        .rect;
    let name = h
        .output()
        .shapes
        .iter()
        .find_map(|c| match &c.shape {
            egui::Shape::Text(t) if t.galley.text() == "Lesson" => Some(t.pos),
            _ => None,
        })
        .expect("the picker's name");
    assert!(name.x < picker.min.x, "{name:?} is not left of {picker:?}");
    assert!((picker.min.y..picker.max.y).contains(&(name.y + 4.0)));
}
