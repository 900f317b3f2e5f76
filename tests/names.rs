//! Labels follow the listing: every handle, and every canvas label that looks like a name, is a
//! name of the lesson's own listing or of its variables, or one of a few plain words. A student
//! who sees the dot labelled `p1` must read `p1` in the listing for the same point, not `p2`.
//!
//! Checked for every lesson, on its defaults and in every variant (each option of each choice
//! input, the rest on their defaults), at the first, middle and last steps.

use pixelstep::lessons::{self, Lesson, Mark, ParamValue};
use pixelstep::trace::{Trace, Value};

/// Words on the canvas that name no value of any listing, each with why it is one. A handle or
/// label may be one of these, or be made of these and the listing's names ("light (left)",
/// "eye side (e)").
const PLAIN_WORDS: &[(&str, &str)] = &[
    // `lessons::pixel_handle`: the pixel a ray or shading lesson looks at first, which its
    // listing calls by its coordinates.
    ("pixel", "the chosen pixel"),
    // The light source of the lighting, shading and photon-map scenes.
    ("light", "the light source"),
    // The centre of a circle or curve, dragged to move the figure; the listings work in
    // coordinates relative to it (their x and y start at 0).
    ("centre", "the figure's centre"),
    // Where the listing's test is evaluated, which the listing does not name: the midpoint
    // between two candidate pixels (circle), the line's crossing of a row boundary (grid walk).
    ("midpoint", "the midpoint circle's test point"),
    ("crossing", "the grid walk's row crossing"),
    // Descriptions in front of a listing name in brackets: "focus (c, 0)", "eye side (e)",
    // "normal (n)".
    ("focus", "describes (c, 0)"),
    ("eye", "describes e"),
    ("side", "describes e"),
    ("normal", "describes n"),
    // Which one of two or four unnamed inputs: "light (left)", the texture's "near left" corner.
    ("left", "which input"),
    ("right", "which input"),
    ("near", "which input"),
    ("far", "which input"),
];

/// Prefixes that number the corners of an input the listing does not name, each with why.
const PLAIN_PREFIXES: &[(&str, &str)] = &[
    // A polygon's vertices v0, v1, …: the edge table's "from" and "to" number them.
    (
        "v",
        "a polygon's vertex, numbered as the edge table's from and to",
    ),
];

/// Whether `c` can be part of a listing's name (`p1`, `q_j`, `Δp`, `p1′`, `y″0`); superscripts
/// are powers (`b²x²`), not part of a name.
fn name_char(c: char) -> bool {
    (c.is_alphanumeric() && !"⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c)) || matches!(c, '′' | '″' | '‴')
}

/// Whether `text` looks like one name of a listing rather than words or a number: a letter,
/// then letters, digits, `_` and primes (`p1`, `dp0`, `Δp`, `p1′`).
fn looks_like_a_name(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(char::is_alphabetic) && chars.all(|c| name_char(c) || c == '_')
}

/// Whether `name` occurs in `text` as a whole: not inside a longer name (`p1` is not in `p12`
/// nor in `p1′`, but is in `p1_i`, the listing's subscript, and in `(p1 − p2)`).
fn occurs(text: &str, name: &str) -> bool {
    let starts_as_name = name.chars().next().is_some_and(name_char);
    let ends_as_name = name.chars().next_back().is_some_and(name_char);
    text.match_indices(name).any(|(at, _)| {
        let before = text[..at].chars().next_back();
        let after = text[at + name.len()..].chars().next();
        let glued_before = starts_as_name && before.is_some_and(name_char);
        let glued_after = ends_as_name && after.is_some_and(name_char);
        !(glued_before || glued_after)
    })
}

/// What a lesson calls its values: the listing's caption and text, the names of the variables of
/// every step recorded, and the names they give objects (`triangle = A`, `point = p`).
struct Names {
    listing: String,
    vars: Vec<String>,
    objects: Vec<String>,
}

impl Names {
    fn of(lesson: &dyn Lesson, trace: &Trace) -> Self {
        let listing = std::iter::once(lesson.caption())
            .chain(lesson.listing().iter().map(|l| l.text))
            .collect::<Vec<_>>()
            .join("\n");
        let (mut vars, mut objects): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
        for step in &trace.steps {
            for (name, value) in step.vars.iter() {
                if !vars.iter().any(|v| v == name) {
                    vars.push((*name).to_owned());
                }
                if let Value::Text(text) = value {
                    // An object described in brackets ("O (opaque)") is also called by its name.
                    let short = text.split(" (").next().unwrap_or(text);
                    for name in [*text, short] {
                        if !objects.iter().any(|o| o == name) {
                            objects.push(name.to_owned());
                        }
                    }
                }
            }
        }
        Self {
            listing,
            vars,
            objects,
        }
    }

    /// Whether `name` is, as a whole, a name of the listing, a variable or an object, or a plain
    /// word; or `X` where the listing has `X′` (the listing's `p′` is `p` mapped).
    fn knows_whole(&self, name: &str) -> bool {
        let primed = format!("{name}′");
        [name, primed.as_str()].iter().any(|n| {
            self.vars.iter().any(|v| v == n)
                || self.objects.iter().any(|o| o == n)
                || occurs(&self.listing, n)
        }) || PLAIN_WORDS.iter().any(|(w, _)| *w == name)
    }

    /// Whether `name` is a known name as a whole; or corner `k` of a named object (`A0` for
    /// triangle `A`, `v3` for a polygon's vertex 3); or an expression or phrase made only of
    /// known names, plain words and numbers (`ro + rd`, `y(xe − 1)`, `eye side (e)`).
    fn knows(&self, name: &str) -> bool {
        if self.knows_whole(name) {
            return true;
        }
        let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
        if digits > 0 && digits < name.len() {
            let prefix = &name[..name.len() - digits];
            if self.objects.iter().any(|o| o == prefix)
                || PLAIN_PREFIXES.iter().any(|(p, _)| *p == prefix)
            {
                return true;
            }
        }
        let tokens: Vec<&str> = name
            .split(|c: char| !(name_char(c) || c == '_'))
            .filter(|t| !t.is_empty())
            .collect();
        tokens.len() > 1
            && tokens
                .iter()
                .all(|t| t.chars().all(|c| c.is_ascii_digit()) || self.knows_whole(t))
    }
}

/// The texts of `marks` that the canvas shows beside a mark.
fn mark_texts(marks: &[Mark]) -> Vec<String> {
    marks
        .iter()
        .filter_map(|m| match m {
            Mark::Arrow { label, .. } | Mark::Point { label, .. } => Some((*label).to_owned()),
            Mark::Label { text, .. } | Mark::Tag { text, .. } => Some(text.to_string()),
            _ => None,
        })
        .collect()
}

/// The lesson with id `id` in each of its variants: its defaults, then each option of each
/// choice input (the others on their defaults), with a description of each.
fn variants(id: &str) -> Vec<(String, Box<dyn Lesson>)> {
    let fresh = || lessons::by_id(id).expect("a lesson id from the registry");
    let mut out = vec![("defaults".to_owned(), fresh())];
    for param in fresh().params() {
        if let ParamValue::Choice { value, options } = param.value {
            for &option in options.iter().filter(|o| **o != value) {
                let mut lesson = fresh();
                lesson
                    .set_param(param.name, option)
                    .expect("every offered option is accepted");
                out.push((format!("{}={option}", param.name), lesson));
            }
        }
    }
    out
}

/// Every handle or name-like label, in every lesson and variant, that is not a name of the
/// listing, its variables or a plain word: one line per lesson and name, with the variants.
fn strangers() -> Vec<String> {
    let mut found: Vec<(String, Vec<String>)> = Vec::new();
    // Each problem once, with the variants it is found in (once each).
    let note = |found: &mut Vec<(String, Vec<String>)>, problem: String, variant: &str| match found
        .iter_mut()
        .find(|(p, _)| *p == problem)
    {
        Some((_, variants)) if variants.last().is_some_and(|v| v == variant) => {}
        Some((_, variants)) => variants.push(variant.to_owned()),
        None => found.push((problem, vec![variant.to_owned()])),
    };
    for lesson in lessons::all() {
        let id = lesson.id();
        for (variant, lesson) in variants(id) {
            let trace = lesson.trace();
            let names = Names::of(lesson.as_ref(), &trace);
            for handle in lesson.handles() {
                if !names.knows(handle.name) {
                    note(
                        &mut found,
                        format!("{id}: handle \"{}\"", handle.name),
                        &variant,
                    );
                }
            }
            let n = trace.steps.len();
            let mut ks = vec![0, n / 2, n.saturating_sub(1)];
            ks.dedup();
            for k in ks {
                let Some(step) = trace.steps.get(k) else {
                    continue;
                };
                for text in mark_texts(&lesson.marks(step)) {
                    if looks_like_a_name(&text) && !names.knows(&text) {
                        note(
                            &mut found,
                            format!("{id}: canvas label \"{text}\""),
                            &variant,
                        );
                    }
                }
            }
        }
    }
    found
        .into_iter()
        .map(|(problem, variants)| {
            format!(
                "{problem} is not a name of the listing or its variables (in {})",
                variants.join(", ")
            )
        })
        .collect()
}

#[test]
fn handles_and_labels_use_the_listings_names() {
    let problems = strangers();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_line_lessons_call_their_end_points_p1_and_p2() {
    // The case: Algorithm 1.1 says "Δp ⇐ p2 − p1", and its first step shows
    // p1 = (1.5, 2.25), the first end point; the dot there is p1, the other p2.
    for id in ["dda-line", "grid-walk", "aa-line", "clipping", "bresenham"] {
        let lesson = lessons::by_id(id).expect("a line lesson");
        let names: Vec<&str> = lesson.handles().iter().map(|h| h.name).collect();
        assert_eq!(names, ["p1", "p2"], "{id}");
        let param = |name: &str| match lesson.params().iter().find(|p| p.name == name) {
            Some(p) => p.value.to_text().parse::<f64>().expect("a number"),
            None => panic!("{id} has no {name}"),
        };
        let first = [param("x0"), param("y0")];
        assert_eq!(
            lesson.handles()[0].at,
            first,
            "{id}: p1 is the first end point, x0 y0"
        );
    }
    // Perspective's ends are Algorithm 1.1's p1 and p2 too, mapped by line 1 to p1′ and p2′:
    // by default p1 = (2, 4, 1) is drawn at (2, 4).
    let lesson = lessons::by_id("perspective").expect("perspective");
    let names: Vec<&str> = lesson.handles().iter().map(|h| h.name).collect();
    assert_eq!(names, ["p1", "p2"]);
    assert_eq!(lesson.handles()[0].at, [2.0, 4.0]);
    // Triangle fill names its corners as line 1 sorts them: by default (2.5, 1.5), (14.2, 4.6),
    // (6.4, 13.7) are pb, pm, pt; with the second triangle (14.2, 4.6), (6.4, 13.7),
    // (21.3, 12.2) the shared corner (14.2, 4.6) is pm in the first and pb in the second.
    let mut lesson = lessons::by_id("triangle-fill").expect("triangle-fill");
    let names = |l: &dyn Lesson| l.handles().iter().map(|h| h.name).collect::<Vec<_>>();
    assert_eq!(names(lesson.as_ref()), ["pb", "pm", "pt"]);
    lesson.set_param("second", "on").expect("second=on");
    assert_eq!(names(lesson.as_ref()), ["pb", "pm, pb", "pt", "pm"]);
    lesson.set_param("y0", "20").expect("y0=20");
    assert_eq!(names(lesson.as_ref()), ["pt", "pb", "pm, pt", "pm"]);
    let lesson = lessons::by_id("dda-line").expect("dda-line");
    let trace = lesson.trace();
    let p1 = trace.steps[0].var("p1").expect("step 1 shows p1");
    let shown = pixelstep::trace::fmt_value(p1);
    assert!(shown.starts_with("(1.5, 2.25)"), "{shown}");
}

#[test]
fn the_name_matcher_respects_name_edges() {
    let listing = "Δp ⇐ p2 − p1\nq ⇐ p1 + dp0\nwhile q_i < min(p2_i, size_i)\np1′ ⇐ M p1";
    for name in ["p1", "p2", "Δp", "dp0", "q", "p1′", "q_i"] {
        assert!(occurs(listing, name), "{name}");
    }
    for name in ["p0", "p", "dp", "p12", "Δ"] {
        assert!(!occurs(listing, name), "{name}");
    }
    assert!(looks_like_a_name("dp0") && looks_like_a_name("Δp") && looks_like_a_name("p1′"));
    assert!(!looks_like_a_name("z 0.5") && !looks_like_a_name("0.5") && !looks_like_a_name(""));
}
