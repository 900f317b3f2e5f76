//! `pixelstep params` and `pixelstep list --params`: every lesson's inputs, as the lessons
//! define them, and the README's tables generated from them.

use std::process::{Command, Output};

use pixelstep::cli::param_rows;
use pixelstep::lessons;

fn pixelstep(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stdout(args: &[&str]) -> String {
    let out = pixelstep(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

const BEGIN: &str = "<!-- params:begin";
const END: &str = "<!-- params:end -->";
const REGENERATE: &str = "cargo run --no-default-features -- list --params --markdown";

/// The README's parameter tables are the command's output, byte for byte.
#[test]
fn the_readme_tables_are_generated_from_the_lessons() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let start = readme
        .find(BEGIN)
        .expect("README.md has the params:begin marker");
    let body = start + readme[start..].find('\n').expect("the marker's line ends") + 1;
    let end = readme
        .find(END)
        .expect("README.md has the params:end marker");
    assert!(body <= end, "params:end comes before params:begin");
    let generated = stdout(&["list", "--params", "--markdown"]);
    if readme[body..end] != generated {
        let first = readme[body..end]
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or("a line added or removed at the end".to_owned(), |k| {
                format!("first difference at table line {}", k + 1)
            });
        panic!(
            "README.md's parameter tables differ from the lessons' own ({first}). Regenerate \
             them: replace the lines between `{BEGIN} …` and `{END}` with the output of \
             `{REGENERATE}`"
        );
    }
}

/// Every input of every lesson, on its defaults and on every setting of its choices, has a
/// row (with a meaning) in `pixelstep params`, and `list --params` holds every lesson's table.
#[test]
fn every_lesson_lists_every_input() {
    let all = stdout(&["list", "--params"]);
    for lesson in lessons::all() {
        let id = lesson.id();
        let text = stdout(&["params", id]);
        assert!(all.contains(&text), "list --params lacks {id}'s table");
        let rows = param_rows(id).expect("a known lesson");
        for p in lesson.params() {
            let line = text
                .lines()
                .skip(2)
                .find(|l| l.split_whitespace().next() == Some(p.name))
                .unwrap_or_else(|| panic!("params {id} lacks {}", p.name));
            assert!(line.contains(p.doc), "{id} {}: {line}", p.name);
        }
        for row in &rows {
            let p = &row.param;
            assert!(!p.doc.is_empty(), "{id} {} has no meaning", p.name);
            assert!(
                !p.range_text().is_empty(),
                "{id} {} says nothing of its values",
                p.name
            );
            // An input of some settings only says which.
            let mut lesson = lessons::by_id(id).expect("a known lesson");
            let on_defaults = lesson.params().iter().any(|q| q == p);
            assert!(on_defaults || row.when.is_some(), "{id} {}", p.name);
            // What it says is so: from the defaults, that choice alone brings it in or not.
            if let Some((choice, values)) = &row.when {
                let Some(lessons::ParamValue::Choice { options, .. }) = lesson
                    .params()
                    .into_iter()
                    .find(|q| q.name == *choice)
                    .map(|q| q.value)
                else {
                    panic!("{id} {}: {choice} is not a choice", p.name);
                };
                for option in options {
                    let mut l = lessons::by_id(id).expect("a known lesson");
                    l.set_param(choice, option).expect("a choice's option");
                    let is = l
                        .params()
                        .iter()
                        .any(|q| q.name == p.name && q.doc == p.doc);
                    assert_eq!(
                        is,
                        values.contains(option),
                        "{id} {} with {choice}={option}",
                        p.name
                    );
                }
            }
            for (name, value) in &row.setting {
                lesson.set_param(name, value).expect("a choice's option");
            }
            assert!(
                lesson
                    .params()
                    .iter()
                    .any(|q| q.name == p.name && q.doc == p.doc),
                "{id} {}: not an input in its own setting {:?}",
                p.name,
                row.setting
            );
        }
    }
}

/// One end of a range: the number, and whether it is taken.
type End = Option<(f64, bool)>;

/// One bound of a number's range, as `range` writes it.
fn bounds(range: &str) -> Option<(End, End, bool)> {
    // (low, whether taken), (high, whether taken), whether every clause was understood
    let num = |t: &str| t.trim().parse::<f64>().ok();
    let (mut lo, mut hi, mut all) = (None, None, true);
    if range == "any" {
        return Some((None, None, true));
    }
    for clause in range.split(", ") {
        if let Some((a, b)) = clause.split_once("..") {
            match (num(a), num(b)) {
                (Some(a), Some(b)) => (lo, hi) = (Some((a, true)), Some((b, true))),
                _ => all = false,
            }
        } else if let Some(v) = clause.strip_prefix("≥ ").and_then(num) {
            lo = Some((v, true));
        } else if let Some(v) = clause.strip_prefix("> ").and_then(num) {
            lo = Some((v, false));
        } else if let Some(v) = clause.strip_prefix("≤ ").and_then(num) {
            hi = Some((v, true));
        } else if let Some(v) = clause.strip_prefix("< ").and_then(num) {
            hi = Some((v, false));
        } else {
            all = false;
        }
    }
    (lo.is_some() || hi.is_some()).then_some((lo, hi, all))
}

/// Every number's range is the one `set_param` keeps: its ends are taken (when the range says
/// so and says all there is to it), and just past them refused.
#[test]
fn every_number_range_is_what_set_param_takes() {
    let mut checked = 0;
    for lesson in lessons::all() {
        let id = lesson.id();
        for row in param_rows(id).expect("a known lesson") {
            let p = &row.param;
            let whole = match p.value {
                lessons::ParamValue::Num(_) => false,
                lessons::ParamValue::Int(_) => true,
                _ => continue,
            };
            let (lo, hi, complete) = bounds(p.range)
                .unwrap_or_else(|| panic!("{id} {}: range '{}' unread", p.name, p.range));
            let set = |v: f64| {
                let mut l = lessons::by_id(id).expect("a known lesson");
                for (name, value) in &row.setting {
                    l.set_param(name, value).expect("a choice's option");
                }
                l.set_param(p.name, &format!("{v}")).is_ok()
            };
            let step = |v: f64| if whole { 1.0 } else { v.abs().max(1.0) * 1e-6 };
            for (end, sign) in [(lo, -1.0), (hi, 1.0)] {
                let Some((v, taken)) = end else { continue };
                if complete {
                    assert_eq!(set(v), taken, "{id} {}={v} ({})", p.name, p.range);
                }
                assert!(
                    !set(v + sign * step(v)),
                    "{id} {}: past {v} is taken",
                    p.name
                );
                checked += 1;
            }
            if lo.is_none() && hi.is_none() {
                assert!(set(-1e300) && set(1e300) || whole, "{id} {}: any", p.name);
            }
        }
    }
    assert!(checked > 150, "only {checked} ends checked");
}

/// The dda-line table, worked out from the lesson's inputs: its defaults are (1.5, 2.25) →
/// (17.5, 9) on 24 × 16, red to blue.
#[test]
fn dda_line_params_read_as_checked_by_hand() {
    let expected = "\
dda-line — DDA line drawing (§1.4.1): --set name=value
  name    kind          range or choices  default       meaning
  x0      number        any               1.5           x of the first end point, p1 in the listing (device coordinates)
  y0      number        any               2.25          y of the first end point, p1 in the listing (device coordinates)
  x1      number        any               17.5          x of the second end point, p2 in the listing (device coordinates)
  y1      number        any               9             y of the second end point, p2 in the listing (device coordinates)
  c0      colour r,g,b  each 0..1         0.9,0.15,0.1  the first end point's colour (p1's r, g, b)
  c1      colour r,g,b  each 0..1         0.1,0.3,0.95  the second end point's colour (p2's r, g, b)
  width   whole number  1..512            24            the screen's width, in pixels
  height  whole number  1..512            16            the screen's height, in pixels
";
    assert_eq!(stdout(&["params", "dda-line"]), expected);
    let md = stdout(&["params", "dda-line", "--markdown"]);
    assert!(md.starts_with(
        "**`dda-line`** — DDA line drawing (§1.4.1)\n\n\
         | name | kind | range or choices | default | meaning |\n|---|---|---|---|---|\n\
         | `x0` | number | any | `1.5` | x of the first end point"
    ));
}

/// A conditional input says when it is one: the fog law's `density` only for exp and exp2.
#[test]
fn a_conditional_input_says_which_choice_brings_it() {
    let text = stdout(&["params", "fog"]);
    let density = text
        .lines()
        .find(|l| l.trim_start().starts_with("density"))
        .expect("fog lists density");
    assert!(
        density.ends_with("(only with law = exp or exp2)"),
        "{density}"
    );
    let start = text
        .lines()
        .find(|l| l.trim_start().starts_with("start"))
        .expect("fog lists start");
    assert!(start.ends_with("(only with law = linear)"), "{start}");
}

/// An unknown lesson is refused by name.
#[test]
fn an_unknown_lesson_is_refused_by_name() {
    // The refusals' shape (status 2, one line) is checked with the others in tests/cli.rs.
    let err = String::from_utf8(pixelstep(&["params", "no-such-lesson"]).stderr).expect("utf-8");
    assert_eq!(
        err,
        "pixelstep: unknown lesson 'no-such-lesson' (see: pixelstep list)\n"
    );
}

/// `--help` names the new commands.
#[test]
fn help_names_params() {
    let help = stdout(&["--help"]);
    assert!(help.contains("pixelstep params <lesson-id> [--markdown]"));
    assert!(help.contains("pixelstep list --params [--markdown]"));
}
