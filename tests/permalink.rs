#![cfg(feature = "app")]
//! Permalinks: every lesson's view survives the trip through its hash, and no hash, however
//! mangled, makes the app panic or lose its defaults.

use pixelstep::lessons::{self, Lesson};
use pixelstep::ui::permalink;
use pixelstep::ui::PixelstepApp;

/// A small, fixed random source (xorshift), so that a failure repeats.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Every lesson with its first handle moved, so that the link carries inputs that are not the
/// defaults.
fn moved_lessons() -> Vec<Box<dyn Lesson>> {
    let mut out = lessons::all();
    for l in &mut out {
        if let Some(h) = l.handles().first().copied() {
            let to = [h.at[0] + 1.0, h.at[1] + 1.0];
            l.drag(0, to);
        }
    }
    out
}

#[test]
fn every_lesson_round_trips_through_its_link() {
    for lesson in moved_lessons() {
        let id = lesson.id();
        let len = lesson.trace().len();
        let step = len / 2;
        let hash = format!(
            "{}&theme=dark&snap=1&speed=8&lecture=1",
            permalink::format(lesson.as_ref(), step)
        );
        let app = PixelstepApp::new(Some(&hash));
        assert_eq!(app.message(), None, "{id}: {hash}");
        assert_eq!(app.permalink(), hash, "{id}");
        let again = PixelstepApp::new(Some(&app.permalink()));
        assert_eq!(again.permalink(), hash, "{id}: the second trip");
        assert_eq!(again.theme(), Some(egui::Theme::Dark));
        assert!(again.lecture());
    }
}

/// The canvas keeps a lesson's marks until its inputs or the step change (`marks_of` in
/// src/ui/canvas/mod.rs): that is right only if the marks depend on nothing else. A lesson made
/// again from its link draws the same marks at every step.
#[test]
fn a_lesson_made_again_from_its_inputs_draws_the_same_marks() {
    let mut cases = moved_lessons();
    for l in lessons::all() {
        for seed in [3, 40] {
            let mut l = lessons::by_id(l.id()).expect("registered");
            l.practise(seed);
            cases.push(l);
        }
    }
    for lesson in cases {
        let id = lesson.id();
        let mut again = lessons::by_id(id).expect("registered");
        let link = permalink::parse(&permalink::format(lesson.as_ref(), 0));
        let refused = permalink::apply_params(&link, again.as_mut());
        assert!(refused.is_empty(), "{id}: {refused:?}");
        assert_eq!(
            format!("{:?}", again.params()),
            format!("{:?}", lesson.params()),
            "{id}: the link holds its inputs exactly"
        );
        let (a, b) = (lesson.trace(), again.trace());
        assert_eq!(a.len(), b.len(), "{id}");
        // Every step of a short trace; a long one's at a stride, and its last.
        let stride = (a.len() / 200).max(1);
        for k in (0..a.len()).step_by(stride).chain([a.len() - 1]) {
            assert_eq!(
                lesson.marks(&a.steps[k]),
                again.marks(&b.steps[k]),
                "{id} step {k}"
            );
        }
    }
}

#[test]
fn a_link_without_view_fields_resets_them() {
    let mut app = PixelstepApp::new(Some("lesson=circle&theme=light&snap=1&embed=1"));
    assert!(app.embedded());
    app.open_link("lesson=circle");
    assert!(!app.embedded());
    assert_eq!(app.theme(), None);
    assert!(!app.permalink().contains("snap"));
}

#[test]
fn a_step_past_the_end_is_said_as_the_screen_counts() {
    // aa-line has 121 steps, "Step 121 of 121" the last: the message counts from 1 too, for
    // a link's at=200 and an old link's step=121 (from 0, the screen's 122) alike.
    for (link, said) in [
        (
            "lesson=aa-line&at=200",
            "step 200 is past the last step, 121",
        ),
        (
            "lesson=aa-line&step=121",
            "step 122 is past the last step, 121",
        ),
    ] {
        let app = PixelstepApp::new(Some(link));
        let m = app.message().expect("a message");
        assert!(m.contains(said), "{link}: {m}");
        assert!(app.permalink().ends_with("&at=121"), "{}", app.permalink());
    }
}

#[test]
fn bad_view_fields_are_named_and_ignored() {
    let app = PixelstepApp::new(Some(
        "lesson=dda-line&theme=purple&snap=maybe&speed=3&embed=2&step=1",
    ));
    let m = app.message().expect("a message");
    for bad in ["theme=purple", "snap=maybe", "speed=3", "embed=2"] {
        assert!(m.contains(bad), "{m}");
    }
    assert_eq!(app.theme(), None);
    // The old link's step=1 (from 0) is the screen's step 2, written at=2.
    assert!(app.permalink().ends_with("&at=2"), "{}", app.permalink());
}

/// A valid link, then mangled: characters dropped, doubled, swapped for troublesome ones,
/// the whole cut short.
fn mangle(rng: &mut Rng, hash: &str) -> String {
    const NASTY: &[&str] = &[
        "&",
        "=",
        "%",
        "%zz",
        "%00",
        "NaN",
        "-inf",
        "1e308",
        "-0",
        "",
        ";",
        ",",
        "é",
        "∞",
        "step=",
        "lesson=",
        "&&",
        "==",
        "99999999999999999999",
        "0x10",
        " ",
    ];
    let mut chars: Vec<String> = hash.chars().map(String::from).collect();
    for _ in 0..=rng.below(4) {
        if chars.is_empty() {
            break;
        }
        let at = rng.below(chars.len());
        match rng.below(4) {
            0 => {
                chars.remove(at);
            }
            1 => chars.insert(at, NASTY[rng.below(NASTY.len())].to_owned()),
            2 => chars[at] = NASTY[rng.below(NASTY.len())].to_owned(),
            _ => chars.truncate(at),
        }
    }
    chars.concat()
}

#[test]
fn a_hundred_thousand_mangled_links_never_panic() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let originals: Vec<String> = moved_lessons()
        .iter()
        .map(|l| format!("{}&theme=dark", permalink::format(l.as_ref(), 3)))
        .collect();
    let mut fresh = lessons::all();
    for n in 0..100_000 {
        let hash = mangle(&mut rng, &originals[n % originals.len()]);
        let link = permalink::parse(&hash);
        // What the app does with a link, short of tracing: pick the lesson, apply the inputs.
        if let Some(lesson) = link
            .lesson
            .as_deref()
            .and_then(|id| fresh.iter_mut().find(|l| l.id() == id))
        {
            lesson.reset();
            let _ = permalink::apply_params(&link, lesson.as_mut());
            // Whatever was refused, the inputs left are ones the lesson accepts again.
            let again = lesson.params();
            for p in &again {
                let text = p.value.to_text();
                assert!(
                    lesson.set_param(p.name, &text).is_ok(),
                    "{hash}: {}={text} is shown but refused",
                    p.name
                );
            }
        }
    }
    // And the whole app, tracing included, on a share of them.
    let mut app = PixelstepApp::new(None);
    for _ in 0..300 {
        let k = rng.below(originals.len());
        let hash = mangle(&mut rng, &originals[k]);
        app.open_link(&hash);
        let link = app.permalink();
        assert!(link.starts_with("lesson="), "{hash} gave {link}");
        assert!(!app.description().is_empty());
    }
}

#[test]
fn every_step_of_every_lesson_has_a_sentence() {
    for lesson in lessons::all() {
        let trace = lesson.trace();
        for k in [0, trace.len() / 2, trace.len().saturating_sub(1)] {
            let s = lessons::describe(lesson.as_ref(), &trace, k);
            assert!(
                s.starts_with(&format!("Step {} of {}, line ", k + 1, trace.len())),
                "{}: {s}",
                lesson.id()
            );
            assert!(!s.contains('\n'), "{}: {s}", lesson.id());
        }
    }
    // The DDA's first plotting step names its pixel.
    let dda = lessons::by_id("dda-line").expect("registered");
    let trace = dda.trace();
    let k = trace
        .steps
        .iter()
        .position(|s| s.pixels() == 1)
        .expect("a first pixel");
    let p = trace.pixels[0];
    let s = lessons::describe(dda.as_ref(), &trace, k);
    assert!(
        s.ends_with(&format!("Writes pixel ({}, {}).", p.x, p.y)),
        "{s}"
    );
}

#[test]
fn a_deck_steps_from_one_view_to_the_next_with_the_clicker_keys() {
    let mut app = PixelstepApp::new(Some("lesson=circle&r=4&step=2&lecture=1"));
    app.add_to_deck();
    app.open_link("lesson=dda-line&x1=9&y1=4&step=0&lecture=1");
    // Opening a link without a deck clears it; build it again from here.
    assert!(app.deck().0.is_empty());
    let first = "lesson=circle&r=4&step=2";
    app.open_link(&format!(
        "lesson=circle&r=4&step=2&lecture=1&deck={}%7C{}&slide=1",
        permalink::encode(first),
        permalink::encode("lesson=dda-line&x1=9&y1=4&step=0")
    ));
    assert_eq!(app.message(), None);
    assert_eq!(app.deck().0.len(), 2);
    assert_eq!(app.deck().1, 0);
    // The link carries the deck, and reopening it gives the same view.
    let link = app.permalink();
    assert!(
        link.contains("&deck=") && link.ends_with("&slide=1"),
        "{link}"
    );
    let again = PixelstepApp::new(Some(&link));
    assert_eq!(again.permalink(), link);
    // Slide 2 keeps lecture mode and the deck.
    app.go_to_slide(1);
    assert_eq!(app.lesson().id(), "dda-line");
    assert!(app.lecture());
    assert_eq!(app.deck(), (again.deck().0, 1));
    assert!(app.permalink().ends_with("&slide=2"));
    // Bad decks and slides are named.
    let bad = PixelstepApp::new(Some("lesson=circle&deck=junk&slide=9"));
    let m = bad.message().expect("a message");
    assert!(m.contains("deck=junk") && m.contains("slide=9"), "{m}");
}

#[test]
fn a_deck_title_says_what_is_beside_the_lesson() {
    for (link, title) in [
        ("lesson=dda-line&x0=1&step=4", "dda-line, step 5"),
        (
            "lesson=circle&r=6&step=3&vs=circle&vs.listing=corrected",
            "circle, step 4, vs circle (listing = corrected)",
        ),
        (
            "lesson=bresenham&step=0&vs=dda-line",
            "bresenham, step 1, vs dda-line",
        ),
        (
            "lesson=circle&step=2&zoom=4,3.5,7",
            "circle, step 3, zoomed 4×",
        ),
    ] {
        assert_eq!(permalink::title(link), title, "{link}");
    }
}

#[test]
fn a_deck_slide_keeps_its_zoom() {
    let mut app = PixelstepApp::new(Some(
        "lesson=dda-line&width=64&height=48&step=2&zoom=4,20.5,10",
    ));
    app.add_to_deck();
    assert!(
        app.deck().0[0].ends_with("&zoom=4,20.5,10"),
        "{:?}",
        app.deck()
    );
    app.open_keeping_view("lesson=dda-line&width=64&height=48&step=5");
    assert!(app.zoom().is_fit(), "a link without a zoom fits");
    app.add_to_deck();
    app.go_to_slide(0);
    assert_eq!(app.zoom().factor, 4.0);
    assert_eq!(app.zoom().centre, [20.5, 10.0]);
    assert_eq!(app.step(), 2);
    app.go_to_slide(1);
    assert!(app.zoom().is_fit());
    // The deck's own link carries the slides' zooms.
    let again = PixelstepApp::new(Some(&app.permalink()));
    assert_eq!(again.deck().0, app.deck().0);
}
