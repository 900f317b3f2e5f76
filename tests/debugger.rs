#![cfg(feature = "app")]
//! Stepping like a debugger in the app, driven as a student drives it (egui_kittest): a click on
//! a listing line's number sets a breakpoint, Shift+→ runs to it, ↑ steps out and ↓ over, Play
//! stops at it, a click on a pixel lists the steps behind it and a click on one goes there; the
//! link keeps the breakpoints, and so do a deck's slides and a comparison.

use egui::{Key, Modifiers, Pos2};
use egui_kittest::Harness;
use pixelstep::lessons;
use pixelstep::stepping::Nesting;
use pixelstep::ui::canvas::RefineBudget;
use pixelstep::ui::controls;
use pixelstep::ui::PixelstepApp;

fn harness(mut app: PixelstepApp) -> Harness<'static, PixelstepApp> {
    // Each frame settled: the full view made whole in the frame that asks for it.
    app.refine = RefineBudget::Whole;
    let mut h = Harness::builder()
        .with_size(egui::vec2(1600.0, 900.0))
        .build_ui_state(|ui, app: &mut PixelstepApp| app.ui(ui), app);
    h.run();
    h
}

/// Where the place `name` was drawn in the last frame (see `Drawn::places`).
fn place(h: &Harness<'_, PixelstepApp>, name: &str) -> Pos2 {
    let drawn = controls::drawn(&h.ctx).expect("a frame was drawn");
    drawn
        .places
        .iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| {
            let names: Vec<&str> = drawn.places.iter().map(|p| p.name.as_str()).collect();
            panic!("no place {name}: {names:?}")
        })
        .rect
        .center()
}

/// A click at `at`: press and release there, a frame each (one frame while pressed: a window
/// asks for frames for as long as the pointer is down on it).
fn click(h: &mut Harness<'_, PixelstepApp>, at: Pos2) {
    h.drag_at(at);
    h.step();
    h.drop_at(at);
    h.run();
}

/// Where pixel `(x, y)` of the canvas is, from the grid's corner pixels.
fn pixel(h: &Harness<'_, PixelstepApp>, x: i64, y: i64) -> Pos2 {
    let drawn = controls::drawn(&h.ctx).expect("a frame was drawn");
    let first = place(h, "grid pixel 0 0");
    let far = drawn
        .places
        .iter()
        .find(|p| p.name.starts_with("grid pixel ") && p.name != "grid pixel 0 0")
        .expect("the last pixel");
    let n: Vec<f32> = far.name[11..]
        .split(' ')
        .map(|v| v.parse().expect("n"))
        .collect();
    let last = far.rect.center();
    Pos2::new(
        first.x + (last.x - first.x) * x as f32 / n[0],
        first.y + (last.y - first.y) * y as f32 / n[1],
    )
}

fn line_of(h: &Harness<'_, PixelstepApp>) -> u32 {
    let app = h.state();
    app.trace().steps[app.lesson_step()].line
}

#[test]
fn a_breakpoint_set_on_a_line_number_is_run_to_and_stepped_out_of() {
    let mut h = harness(PixelstepApp::new(Some("lesson=triangle-fill&step=0")));
    let at = place(&h, "line 15 number");
    click(&mut h, at);
    assert_eq!(h.state().breakpoints().to_link(), "15");
    assert!(
        h.state().permalink().contains("&bp=15"),
        "{}",
        h.state().permalink()
    );
    h.key_press_modifiers(Modifiers::SHIFT, Key::ArrowRight);
    h.run();
    // The first pixel of the first span: step 10, line 15 (see tests/stepping.rs).
    assert_eq!((h.state().lesson_step(), line_of(&h)), (9, 15));
    h.key_press(Key::ArrowUp);
    h.run();
    assert_eq!(
        (h.state().lesson_step(), line_of(&h)),
        (15, 6),
        "out: the next row"
    );
    h.key_press(Key::ArrowDown);
    h.run();
    assert_eq!(
        (h.state().lesson_step(), line_of(&h)),
        (16, 4),
        "over: the row's test"
    );
    // Shift+← back to the breakpoint before; another Shift+→ to the next stop after it.
    h.key_press_modifiers(Modifiers::SHIFT, Key::ArrowLeft);
    h.run();
    assert_eq!(line_of(&h), 15);
    let here = h.state().lesson_step();
    h.key_press_modifiers(Modifiers::SHIFT, Key::ArrowRight);
    h.run();
    assert!(h.state().lesson_step() > here && line_of(&h) == 15);
    // A second click on the number clears it.
    let at = place(&h, "line 15 number");
    click(&mut h, at);
    assert!(h.state().breakpoints().is_empty());
    assert!(!h.state().permalink().contains("bp="));
}

#[test]
fn play_stops_at_a_breakpoint_with_its_condition() {
    let mut h = harness(PixelstepApp::new(Some("lesson=circle&step=0&speed=32")));
    h.state_mut().toggle_breakpoint(10);
    h.state_mut()
        .set_breakpoint_condition(10, "P > 0")
        .expect("reads");
    let full = h.state().lesson().trace();
    let first = (0..full.len())
        .find(|&k| {
            full.steps[k].line == 10
                && matches!(full.steps[k].var("P"), Some(pixelstep::trace::Value::Int(p)) if *p > 0)
        })
        .expect("some step has P > 0 at line 10");
    h.key_press(Key::Space);
    for _ in 0..600 {
        h.run();
        if !h.state().timeline().playing {
            break;
        }
    }
    assert!(!h.state().timeline().playing, "play stopped");
    assert_eq!(h.state().lesson_step(), first);
    assert!(h.state().message().unwrap_or_default().contains("line 10"));
    // The link keeps the condition, and opening it brings it back.
    let link = h.state().permalink();
    assert!(link.contains("&bp=10[P%20%3E%200]"), "{link}");
    let again = PixelstepApp::new(Some(&link));
    assert_eq!(again.breakpoints().to_link(), "10[P > 0]");
    // Garbage in the field is named, not fatal.
    let bad = PixelstepApp::new(Some("lesson=circle&bp=10[P >],99,x"));
    let said = bad.message().unwrap_or_default().to_owned();
    assert!(said.contains("no value") && said.contains("'99'"), "{said}");
    assert_eq!(bad.breakpoints().to_link(), "10");
}

#[test]
fn a_click_on_a_pixel_lists_its_steps_and_one_click_goes_there() {
    let mut h = harness(PixelstepApp::new(Some("lesson=zbuffer&step=0")));
    let at = pixel(&h, 10, 8);
    click(&mut h, at);
    let list = h.state().why_list().expect("the list is open").clone();
    assert_eq!(list.pixel, (10, 8));
    let want = pixelstep::stepping::why(h.state().lesson(), h.state().trace(), 10, 8);
    assert_eq!(list.causes, want);
    assert_eq!(list.causes.len(), 9);
    // Triangle A's write, the list's second entry: click it.
    let writer = list
        .causes
        .iter()
        .find(|c| c.role == pixelstep::stepping::Role::Wrote)
        .expect("a write")
        .step;
    h.run();
    let at = place(&h, &format!("why step {}", writer + 1));
    click(&mut h, at);
    assert_eq!(h.state().lesson_step(), writer);
    assert!(h.state().why_list().is_some(), "the list stays open");
    h.key_press(Key::Escape);
    h.run();
    assert!(h.state().why_list().is_none());
}

#[test]
fn in_a_ray_lesson_a_click_picks_the_pixel_and_lists_its_rays() {
    let mut h = harness(PixelstepApp::new(Some("lesson=raytrace&step=0")));
    let at = pixel(&h, 5, 4);
    click(&mut h, at);
    let app = h.state();
    let list = app.why_list().expect("open");
    assert_eq!(list.pixel, (5, 4));
    assert!(app.permalink().contains("px=5&py=4"), "{}", app.permalink());
    // Its rays come first: the primary ray at step 1.
    assert_eq!((list.causes[0].step, list.causes[0].line), (0, 1));
}

#[test]
fn side_by_side_over_and_out_move_the_joint_timeline_by_the_left_lesson() {
    let mut h = harness(PixelstepApp::new(Some(
        "lesson=triangle-fill&step=0&vs=triangle-fill&vs.second=on",
    )));
    assert!(h.state().comparison().is_some());
    h.state_mut().go_to_lesson_step(9);
    h.run();
    assert_eq!(h.state().lesson_step(), 9);
    h.key_press(Key::ArrowUp);
    h.run();
    let l = lessons::by_id("triangle-fill").expect("registered");
    let n = Nesting::of(l.listing(), &l.trace());
    assert_eq!(h.state().lesson_step(), n.out(9).expect("out"));
}

#[test]
fn a_slide_keeps_its_breakpoints() {
    let mut h = harness(PixelstepApp::new(Some("lesson=dda-line&step=0")));
    h.state_mut().toggle_breakpoint(16);
    h.state_mut().add_to_deck();
    h.state_mut().toggle_breakpoint(16);
    h.state_mut().go_to_slide(0);
    h.run();
    assert_eq!(h.state().breakpoints().to_link(), "16");
}

#[test]
fn a_refused_condition_stays_in_its_field_as_typed() {
    let mut h = harness(PixelstepApp::new(Some("lesson=circle&step=0")));
    h.state_mut().toggle_breakpoint(10);
    h.run();
    let at = place(&h, "condition 10");
    click(&mut h, at);
    h.event(egui::Event::Text("P >".to_owned()));
    h.run();
    h.key_press(Key::Enter);
    h.run();
    h.run();
    assert_eq!(h.state().breakpoints().to_link(), "10", "not taken");
    use egui_kittest::kittest::Queryable as _;
    assert!(
        h.query_all_by_value("P >").next().is_some(),
        "what was typed is still in the field"
    );
    assert!(h.query_by_label_contains("no value").is_some());
}

#[test]
fn over_and_out_follow_the_run_after_an_input_changes() {
    // The nesting is kept between frames: it must be the new run's once an input changes.
    let mut h = harness(PixelstepApp::new(Some("#lesson=triangle-fill")));
    h.key_press(Key::ArrowDown);
    h.run();
    for (x, y) in [("2", "1"), ("30", "1"), ("4", "2")] {
        let app = h.state_mut();
        app.lesson_mut().set_param("x1", x).expect("x1");
        app.lesson_mut().set_param("y0", y).expect("y0");
        app.rerun();
        h.run();
        for (key, go) in [(Key::ArrowDown, true), (Key::ArrowUp, false)] {
            let here = h.state().lesson_step();
            let l = h.state().lesson();
            let full = lessons::by_id(l.id()).map(|mut m| {
                for p in l.params() {
                    m.set_param(p.name, &p.value.to_text())
                        .expect("same inputs");
                }
                m.trace()
            });
            let n = Nesting::of(l.listing(), &full.expect("registered"));
            let want = if go { n.over(here) } else { n.out(here) }.unwrap_or(here);
            h.key_press(key);
            h.run();
            assert_eq!(
                h.state().lesson_step(),
                want,
                "x1 = {x}, {key:?} from {here}"
            );
        }
    }
}
