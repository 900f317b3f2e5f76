//! The bodies of [`Lesson`]'s provided methods, each written once for `&dyn Lesson`: the
//! trait's defaults call them through [`super::AsLesson`], so that the lesson types share one
//! copy of each instead of one per type.

use super::ListingLine;
use super::{at_least_one_step, params, practice_draw, Lesson, Mark, Param, ParamValue, Role};
use crate::trace::Trace;

/// [`Lesson::version`]: the version the values of [`super::About::listed_by`] pick.
pub(super) fn version(lesson: &dyn Lesson) -> usize {
    let params = lesson.params();
    let (mut version, mut place) = (0, 1);
    for name in lesson.about().listed_by {
        let chosen = params.iter().find(|p| p.name == *name).map(|p| &p.value);
        if let Some(ParamValue::Choice { value, options }) = chosen {
            version += place * options.iter().position(|o| o == value).unwrap_or(0);
            place *= options.len();
        }
    }
    version
}

/// [`Lesson::caption`].
pub(super) fn caption(lesson: &dyn Lesson) -> &'static str {
    lesson.about().version(lesson.version()).caption
}

/// [`Lesson::listing`].
pub(super) fn listing(lesson: &dyn Lesson) -> &'static [ListingLine] {
    lesson.about().version(lesson.version()).listing
}

/// [`Lesson::params`]: the lesson's own inputs, then the screen's size where it is the
/// student's to set.
pub(super) fn params(lesson: &dyn Lesson) -> Vec<Param> {
    let mut params = lesson.inputs();
    if lesson.about().resizable {
        let screen = lesson.screen();
        params.extend(params::screen_params(screen.width, screen.height));
    }
    params
}

/// [`Lesson::set_param`]: the screen's size through `size_mut`, the rest through
/// `set_input`.
pub(super) fn set_param(lesson: &mut dyn Lesson, name: &str, text: &str) -> Result<(), String> {
    if let Some((width, height)) = lesson.size_mut() {
        if let Some(done) = params::set_screen(name, text, width, height) {
            return done;
        }
    }
    lesson.set_input(name, text)
}

/// [`Lesson::trace`] (every step's variables, `around` none) and [`Lesson::trace_around`]
/// (those of the steps around step `around`).
pub(super) fn trace_around(lesson: &dyn Lesson, around: Option<usize>) -> Trace {
    let empty = around.map_or_else(Trace::default, Trace::around);
    at_least_one_step(lesson.listing(), lesson.record(empty))
}

/// [`Lesson::show_step`].
pub(super) fn show_step(lesson: &dyn Lesson, trace: &mut Trace, k: usize) {
    if !trace.shows(k) {
        trace.refill(lesson.record(Trace::part(Trace::around(k).keep)));
    }
}

/// [`Lesson::input_marks`]: the segment between the first two handles.
pub(super) fn input_marks(lesson: &dyn Lesson) -> Vec<Mark> {
    match lesson.handles().as_slice() {
        [a, b, ..] => vec![Mark::segment(a.at, b.at, Role::Ideal)],
        _ => Vec::new(),
    }
}

/// [`Lesson::full_view_key`]: the id and every input but the chosen pixel's.
pub(super) fn full_view_key(lesson: &dyn Lesson) -> String {
    std::iter::once(lesson.id().to_owned())
        .chain(
            lesson
                .params()
                .iter()
                .filter(|p| !matches!(p.name, "px" | "py"))
                .map(|p| format!("{}={}", p.name, p.value.to_text())),
        )
        .collect::<Vec<_>>()
        .join("&")
}

/// [`Lesson::scatter`]: each handle dragged to a random point of the grid's middle on a
/// quarter-pixel lattice.
pub(super) fn scatter(lesson: &mut dyn Lesson, seed: u32) {
    let screen = lesson.screen();
    let (w, h) = (screen.width.max(1) as f64, screen.height.max(1) as f64);
    for i in 0..lesson.handles().len() {
        let at = |axis: i64, size: f64| {
            let u = practice_draw(seed, i as i64, axis);
            let v = (0.1 + 0.8 * u) * (size - 1.0);
            (v * 4.0).floor() / 4.0
        };
        lesson.drag(i, [at(0, w), at(1, h)]);
    }
}
