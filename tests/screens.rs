#![cfg(feature = "app")]
//! The layout decision on every screen, natively with egui_kittest: for each size and every
//! lesson, the form the app takes, the canvas's share of the screen, and that every control of
//! the shell is on the screen and, on touch, a finger wide.

use egui_kittest::Harness;
use pixelstep::lessons;
use pixelstep::ui::canvas::RefineBudget;
use pixelstep::ui::controls::{self, Drawn};
use pixelstep::ui::layout::Form;
use pixelstep::ui::PixelstepApp;

/// A screen to try: its size in CSS pixels, touch or not, lecture mode or not, the form it
/// must get, and the least share of its area the canvas must have. In portrait (a phone, a
/// tablet) the canvas is as high as the grid's shape needs at the full width, and the tabs get
/// the rest: a wide grid has a small share there, and the check is that the canvas has the
/// full width.
struct Screen {
    name: &'static str,
    size: [f32; 2],
    touch: bool,
    lecture: bool,
    form: Form,
    share: f32,
}

const SCREENS: &[Screen] = &[
    Screen {
        name: "phone",
        size: [390.0, 844.0],
        touch: true,
        lecture: false,
        form: Form::Phone,
        share: 0.15,
    },
    Screen {
        name: "phone held sideways",
        size: [844.0, 390.0],
        touch: true,
        lecture: false,
        form: Form::Phone,
        share: 0.35,
    },
    Screen {
        name: "tablet portrait",
        size: [768.0, 1024.0],
        touch: true,
        lecture: false,
        form: Form::Narrow,
        share: 0.25,
    },
    Screen {
        name: "tablet landscape",
        size: [1024.0, 768.0],
        touch: true,
        lecture: false,
        form: Form::Narrow,
        share: 0.5,
    },
    Screen {
        name: "projector 1024 × 768, lecture",
        size: [1024.0, 768.0],
        touch: false,
        lecture: true,
        form: Form::Narrow,
        share: 0.6,
    },
    Screen {
        name: "projector 1280 × 720, lecture",
        size: [1280.0, 720.0],
        touch: false,
        lecture: true,
        form: Form::Narrow,
        share: 0.6,
    },
    Screen {
        name: "projector 1920 × 1080, lecture",
        size: [1920.0, 1080.0],
        touch: false,
        lecture: true,
        form: Form::Wide,
        share: 0.6,
    },
    Screen {
        name: "laptop",
        size: [1280.0, 720.0],
        touch: false,
        lecture: false,
        form: Form::Wide,
        share: 0.35,
    },
    Screen {
        name: "desktop",
        size: [1920.0, 1080.0],
        touch: false,
        lecture: false,
        form: Form::Wide,
        share: 0.45,
    },
];

/// The app on `link` at `screen`'s size, after the frames it takes to settle.
fn open(screen: &Screen, link: &str) -> Harness<'static, PixelstepApp> {
    let mut app = PixelstepApp::new(Some(link));
    app.set_touch(screen.touch);
    app.set_lecture(screen.lecture);
    // Each frame settled: the full view made whole in the frame that asks for it.
    app.refine = RefineBudget::Whole;
    let mut h = Harness::builder()
        .with_size(egui::vec2(screen.size[0], screen.size[1]))
        .build_ui_state(|ui, app: &mut PixelstepApp| app.ui(ui), app);
    // Fonts, then lecture mode's zoom, then the layout for the zoomed size.
    for _ in 0..4 {
        h.run();
    }
    h
}

fn drawn(h: &Harness<'_, PixelstepApp>) -> Drawn {
    controls::drawn(&h.ctx).expect("a frame was drawn")
}

/// What is wrong with one frame at `screen`, in words (empty when nothing is).
fn problems(screen: &Screen, lesson: &str, d: &Drawn, view: egui::Rect) -> Vec<String> {
    let mut out = Vec::new();
    let at = format!("{} / {lesson}", screen.name);
    if d.layout.form != screen.form {
        out.push(format!(
            "{at}: form {:?}, not {:?}",
            d.layout.form, screen.form
        ));
    }
    if d.canvases.is_empty() {
        out.push(format!("{at}: no canvas"));
    }
    let area: f32 = d.canvases.iter().map(|r| r.area()).sum();
    let share = area / view.area();
    if share < screen.share {
        out.push(format!(
            "{at}: the canvas has {:.0} % of the screen, under {:.0} %",
            share * 100.0,
            screen.share * 100.0
        ));
    }
    let portrait = screen.size[1] > screen.size[0];
    for r in &d.canvases {
        // (The harness's root ui keeps 8 points on each side, which the page does not.)
        if portrait && r.width() < view.width() - 16.0 - 8.0 {
            out.push(format!("{at}: canvas {r:?} is not the full width"));
        }
    }
    let inside = view.expand(1.0);
    for r in &d.canvases {
        if !inside.contains_rect(*r) {
            out.push(format!("{at}: canvas {r:?} leaves the screen {view:?}"));
        }
    }
    for c in &d.controls {
        if !inside.contains_rect(c.rect) {
            out.push(format!(
                "{at}: control {:?} at {:?} is cut off",
                c.name, c.rect
            ));
        }
        let side = c.rect.width().min(c.rect.height());
        if screen.touch && c.enabled && side < d.layout.target - 0.5 {
            out.push(format!(
                "{at}: control {:?} is {:.0} × {:.0}, under a finger's {}",
                c.name,
                c.rect.width(),
                c.rect.height(),
                d.layout.target
            ));
        }
    }
    out
}

#[test]
fn every_lesson_fits_every_screen_with_the_canvas_first() {
    let mut found = Vec::new();
    let mut shares = Vec::new();
    for screen in SCREENS {
        let mut least = f32::INFINITY;
        for lesson in lessons::all() {
            let h = open(screen, &format!("lesson={}", lesson.id()));
            let d = drawn(&h);
            let view = h.ctx.content_rect();
            let area: f32 = d.canvases.iter().map(|r| r.area()).sum();
            least = least.min(area / view.area());
            found.extend(problems(screen, lesson.id(), &d, view));
        }
        shares.push(format!("{}: {:.0} %", screen.name, least * 100.0));
    }
    println!("the canvas's least share per screen: {}", shares.join("; "));
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn going_from_lesson_to_lesson_keeps_every_screen_in_order() {
    // One app, as on the page: each lesson follows the last, and the frame just after the
    // switch must already fit (the bars were once placed at the last lesson's heights).
    let mut found = Vec::new();
    for screen in SCREENS {
        let mut h = open(screen, "lesson=ndc");
        for k in 0..lessons::all().len() {
            h.state_mut().select(k);
            h.run();
            let id = h.state().lesson().id();
            let view = h.ctx.content_rect();
            found.extend(problems(screen, id, &drawn(&h), view));
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn turning_the_phone_keeps_the_step_the_inputs_and_the_zoom() {
    let phone = &SCREENS[0];
    let mut h = open(phone, "lesson=dda-line&x0=2&y0=3&step=5&zoom=2,8,6");
    let before = h.state().permalink();
    assert!(before.contains("at=6"), "{before}");
    assert_eq!(drawn(&h).layout.form, Form::Phone);
    for size in [[844.0, 390.0], [1024.0, 768.0], [390.0, 844.0]] {
        h.set_size(egui::vec2(size[0], size[1]));
        for _ in 0..3 {
            h.run();
        }
        assert_eq!(h.state().permalink(), before, "at {size:?}");
    }
    let d = drawn(&h);
    assert_eq!(d.layout.form, Form::Phone);
}

#[test]
fn on_a_phone_the_tabs_hold_the_listing_variables_notes_and_inputs() {
    use egui_kittest::kittest::Queryable as _;
    let mut h = open(&SCREENS[0], "lesson=dda-line&step=3");
    for tab in ["Listing", "Variables", "Notes", "Inputs"] {
        assert!(h.query_by_label(tab).is_some(), "no {tab} tab");
    }
    // Variables: the step's values are there to read.
    h.get_by_label("Variables").click();
    h.run();
    h.run();
    assert!(
        h.query_by_label("Δp").is_some(),
        "the variables tab shows Δp"
    );
    // The listing out of view, the current line stands under the canvas.
    let line = h.state().trace().steps[h.state().lesson_step()].line;
    assert!(
        h.query_all_by_label_contains(&format!("line {line}:"))
            .next()
            .is_some(),
        "the current line under the canvas"
    );
    // The open listing shows a good part of itself, not a strip of two lines.
    h.get_by_label("Listing").click();
    h.run();
    h.run();
    let sheet = drawn(&h).sheet.expect("the listing tab is open");
    let screen = h.ctx.content_rect();
    assert!(
        sheet.height() >= 0.2 * screen.height() && sheet.bottom() <= screen.bottom() + 1.0,
        "the open tab shows {sheet:?} of {screen:?}"
    );
    // The top bar keeps the picker; the rest is in the menu.
    assert!(h.query_by_label("Lesson").is_some());
    assert!(h.query_by_label("Menu").is_some());
    assert!(h.query_by_label("Copy link").is_none());
}
