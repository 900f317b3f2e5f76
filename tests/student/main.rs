//! Students' own code: for every lesson that takes it, the app's own script (written from the
//! booklet) agrees on the defaults and on 200 random inputs, and scripts with a classic mistake
//! are caught at the first difference a person working it by hand expects. One module per
//! group of lessons; the scripts with mistakes are in `tests/student/scripts/<lesson>/`.

mod cli;
mod fills;
mod interpreter;
mod lighting;
mod lines;
mod rays;

use pixelstep::lessons::{self, Lesson};
use pixelstep::script::{self, Limits};
use pixelstep::student::practice::{self, Report};
use pixelstep::student::verdict::{Difference, Verdict};
use pixelstep::student::{contract, Run};

/// The lesson `id` with the `--set` assignments `sets` applied.
pub fn lesson(id: &str, sets: &[(&str, &str)]) -> Box<dyn Lesson> {
    let mut l = lessons::by_id(id).unwrap_or_else(|| panic!("no lesson {id}"));
    for (n, v) in sets {
        l.set_param(n, v)
            .unwrap_or_else(|e| panic!("{id}: --set {n}={v}: {e}"));
    }
    l
}

/// Runs `code` as the student's script on `lesson`'s inputs.
pub fn run(lesson: &dyn Lesson, code: &str) -> Run {
    let mut runner = runner(code);
    practice::check_one(lesson, &mut runner).1
}

/// A runner for `code` with the default limits.
pub fn runner(
    code: &str,
) -> impl FnMut(&[(String, pixelstep::student::Input)], (i64, i64)) -> Run + '_ {
    move |inputs, screen| script::run(code, inputs, screen, &Limits::default())
}

/// The verdict on `code` for lesson `id` with `sets`.
pub fn verdict(id: &str, code: &str, sets: &[(&str, &str)]) -> Verdict {
    let l = lesson(id, sets);
    let mut runner = runner(code);
    practice::check_one(l.as_ref(), &mut runner).0
}

/// The app's own script for lesson `id`.
pub fn solution(id: &str) -> &'static str {
    contract(id)
        .unwrap_or_else(|| panic!("{id} takes no code"))
        .solution
}

/// The script `tests/student/scripts/<id>/<name>.rhai`.
pub fn script(id: &str, name: &str) -> String {
    let path = format!(
        "{}/tests/student/scripts/{id}/{name}.rhai",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Asserts that `code` agrees with lesson `id` set by `sets`, and gives the remarks.
pub fn agrees(id: &str, code: &str, sets: &[(&str, &str)]) -> Vec<String> {
    match verdict(id, code, sets) {
        Verdict::Agrees { remarks } => remarks,
        other => panic!("{id} {sets:?}: {}", other.sentence()),
    }
}

/// Asserts that `code` agrees with lesson `id` set by `sets`, there and on 200 random
/// practice inputs (seed 1): the choices in `sets` stay, the handles move. Gives the report.
pub fn agrees_at_random_with(id: &str, code: &str, sets: &[(&str, &str)]) -> Report {
    agrees(id, code, sets);
    let l = lesson(id, sets);
    let mut runner = runner(code);
    let report = practice::check_random(l.as_ref(), 200, 1, &mut runner);
    assert_eq!(
        report.agreed,
        200,
        "{id} {sets:?}: {:?}",
        report
            .failure
            .as_ref()
            .map(|f| (f.verdict.sentence(), f.set_arguments()))
    );
    report
}

/// Asserts that `code` agrees with lesson `id` on its defaults and on 200 random practice
/// inputs (seed 1), and gives the report.
pub fn agrees_everywhere(id: &str, code: &str) -> Report {
    agrees_at_random_with(id, code, &[])
}

/// Asserts that `code` differs from lesson `id` with `sets`, and that the sentence holds
/// every one of `expected`; gives the difference.
pub fn differs(id: &str, code: &str, sets: &[(&str, &str)], expected: &[&str]) -> Difference {
    match verdict(id, code, sets) {
        Verdict::Differs(d) => {
            for e in expected {
                assert!(
                    d.sentence.contains(e),
                    "{id}: expected {e:?} in: {}",
                    d.sentence
                );
            }
            d
        }
        other => panic!("{id}: expected a difference, got: {}", other.sentence()),
    }
}

/// Asserts that `code` is caught on some of 200 random inputs of lesson `id` set by `sets`
/// (seed 1), with a verdict that says `saying` (anything, for ""); gives the shrunk failing
/// input's verdict and `--set` arguments.
pub fn caught_at_random_with(
    id: &str,
    code: &str,
    sets: &[(&str, &str)],
    saying: &str,
) -> (Verdict, String) {
    let l = lesson(id, sets);
    let mut runner = runner(code);
    let report = practice::check_random(l.as_ref(), 200, 1, &mut runner);
    let f = report
        .failure
        .unwrap_or_else(|| panic!("{id} {sets:?}: the mistake agreed on all 200 random inputs"));
    let (sentence, at) = (f.verdict.sentence(), f.set_arguments());
    assert!(!f.verdict.agrees(), "{id}: {at}");
    assert!(
        sentence.contains(saying),
        "{id}: expected {saying:?} at {at} in: {sentence}"
    );
    (f.verdict.clone(), at)
}

/// [`caught_at_random_with`] on the lesson's defaults.
pub fn caught_at_random(id: &str, code: &str, saying: &str) -> (Verdict, String) {
    caught_at_random_with(id, code, &[], saying)
}
