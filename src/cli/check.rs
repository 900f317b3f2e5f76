//! `pixelstep check <lesson-id> <file.rhai> [--set name=value]... [--random N] [--seed S]
//! [--json]`: a student's script judged against the lesson's algorithm, for course graders.
//!
//! It runs the script on the lesson's input (the defaults, with the `--set`s), and with
//! `--random N` on N practice inputs after it. Exit 0 when it agrees everywhere; 1 at the first
//! difference (one line on stdout: the verdict and the input as `--set` arguments); 2 for bad
//! usage, or a script that does not parse or fails (one line on stderr, with line and column).
//!
//! `pixelstep starter <lesson-id> [--solution]` prints the code a student starts from (or the
//! app's own script).

use super::Command;
use crate::lessons::Lesson;
#[cfg(feature = "script")]
use crate::student::practice;
use crate::student::practice::{Failure, Report};
use crate::student::verdict::Verdict;

/// The most random inputs one check runs.
const MOST_RANDOM: usize = 100_000;

/// `pixelstep check …` (the arguments after `check`).
pub fn check(args: &[String]) -> Result<Command, String> {
    let (file, rest) = match args {
        [id, file, rest @ ..] if !file.starts_with("--") => {
            let mut with_id = vec![id.clone()];
            with_id.extend(rest.iter().cloned());
            (file.clone(), with_id)
        }
        _ => {
            return Err(
                "check takes a lesson id and a script file: pixelstep check dda-line mine.rhai"
                    .to_owned(),
            )
        }
    };
    // `--json` takes no value: take it out before the options that do.
    let json = rest.iter().any(|a| a == "--json");
    let rest: Vec<String> = rest.into_iter().filter(|a| a != "--json").collect();
    let (lesson, options) = super::lesson_from(&rest, &["random", "seed"])?;
    if crate::student::contract(lesson.id()).is_none() {
        let ids: Vec<&str> = crate::student::CONTRACTS.iter().map(|c| c.id).collect();
        return Err(format!(
            "the lesson '{}' takes no code of yours (these do: {})",
            lesson.id(),
            ids.join(", ")
        ));
    }
    let (mut random, mut seed) = (0, 1_u32);
    for (name, value) in options {
        let n = value
            .parse::<u64>()
            .map_err(|_| format!("--{name} {value}: expected a whole number ≥ 0"))?;
        if name == "random" {
            random = (n as usize).min(MOST_RANDOM);
        } else {
            seed = n as u32;
        }
    }
    let code = std::fs::read(&file).map_err(|e| format!("could not read {file}: {e}"))?;
    let code = String::from_utf8(code).map_err(|_| format!("{file} is not UTF-8 text"))?;
    judge_script(lesson.as_ref(), &file, &code, random, seed, json)
}

/// The verdict on `code` for `lesson` (and `random` practice inputs from `seed`), as the
/// command's output.
#[cfg(feature = "script")]
fn judge_script(
    lesson: &dyn Lesson,
    file: &str,
    code: &str,
    random: usize,
    seed: u32,
    json: bool,
) -> Result<Command, String> {
    let limits = crate::script::Limits::default();
    let mut runner = |inputs: &[(String, crate::student::Input)], screen: (i64, i64)| {
        crate::script::run(code, inputs, screen, &limits)
    };
    let (verdict, run) = practice::check_one(lesson, &mut runner);
    let here = Failure {
        inputs: practice::assignments(lesson),
        verdict,
        index: 0,
        tries: 0,
    };
    if !here.verdict.agrees() {
        return outcome(lesson, file, &here, None, json, &run.printed);
    }
    let report = practice::check_random(lesson, random, seed, &mut runner);
    match &report.failure {
        Some(f) => outcome(lesson, file, f, Some((&report, seed)), json, &[]),
        None => {
            let mut text = format!(
                "{file}: {} {}",
                lesson.id(),
                here.verdict.sentence().replacen(
                    "agrees with the booklet's algorithm",
                    "agrees with the booklet's algorithm on the given input",
                    1
                )
            );
            if random > 0 {
                text.push_str(&format!(
                    " And on all {random} random inputs (seed {seed})."
                ));
            }
            if json {
                let mut doc = here.verdict.to_json();
                if let Some(map) = doc.as_object_mut() {
                    map.insert("lesson".into(), lesson.id().into());
                    map.insert("random".into(), random.into());
                    map.insert("agreed".into(), (report.agreed + 1).into());
                    map.insert("seed".into(), seed.into());
                    map.insert("printed".into(), run.printed.clone().into());
                }
                text = doc.to_string();
            }
            Ok(Command::Print(format!("{text}\n")))
        }
    }
}

/// Without the script engine there is nothing to run a script with.
#[cfg(not(feature = "script"))]
fn judge_script(
    _lesson: &dyn Lesson,
    _file: &str,
    _code: &str,
    _random: usize,
    _seed: u32,
    _json: bool,
) -> Result<Command, String> {
    Err("this build has no script engine: build pixelstep with --features script".to_owned())
}

/// What a failing input prints: exit 1 for a difference, 2 for a script that stopped (with
/// `--json`, what the script printed on the given input too: `printed`).
#[cfg_attr(not(feature = "script"), allow(dead_code))]
fn outcome(
    lesson: &dyn Lesson,
    file: &str,
    failure: &Failure,
    random: Option<(&Report, u32)>,
    json: bool,
    printed: &[String],
) -> Result<Command, String> {
    let on = match random {
        None => "on the given input".to_owned(),
        Some((report, seed)) => {
            let shrunk = match failure.tries {
                0 => String::new(),
                n => format!(", then shrunk in {n} tries"),
            };
            format!(
                "on random input {} (seed {seed}; {} agreed before it{shrunk})",
                failure.index + 1,
                report.agreed
            )
        }
    };
    let args = failure.set_arguments();
    let failed = matches!(failure.verdict, Verdict::Failed(_));
    if let (Verdict::Failed(e), false) = (&failure.verdict, json) {
        return Err(format!("{file}: {e} ({} {on}: {args})", lesson.id()));
    }
    if json {
        let mut doc = failure.verdict.to_json();
        if let Some(map) = doc.as_object_mut() {
            map.insert("lesson".into(), lesson.id().into());
            map.insert("printed".into(), printed.to_vec().into());
            map.insert(
                "inputs".into(),
                failure
                    .inputs
                    .iter()
                    .map(|(n, v)| (n.clone(), serde_json::Value::from(v.clone())))
                    .collect::<serde_json::Map<_, _>>()
                    .into(),
            );
            if let Some((report, seed)) = random {
                map.insert("random_index".into(), failure.index.into());
                map.insert("agreed".into(), report.agreed.into());
                map.insert("seed".into(), seed.into());
                map.insert("shrink_tries".into(), failure.tries.into());
            }
        }
        return Ok(Command::Verdict {
            text: format!("{doc}\n"),
            status: if failed { 2 } else { 1 },
        });
    }
    Ok(Command::Verdict {
        text: format!(
            "{file}: {} differs {on}: {} Input: {args}\n",
            lesson.id(),
            failure.verdict.sentence()
        ),
        status: 1,
    })
}

/// `pixelstep starter <lesson-id> [--solution]`.
pub fn starter(args: &[String]) -> Result<String, String> {
    let (id, solution) = match args {
        [id] => (id, false),
        [id, flag] if flag == "--solution" => (id, true),
        _ => {
            return Err(
                "starter takes a lesson id, and --solution for the app's own script".to_owned(),
            )
        }
    };
    let lesson = crate::lessons::by_id(id)
        .ok_or_else(|| format!("unknown lesson '{id}' (see: pixelstep list)"))?;
    let Some(contract) = crate::student::contract(id) else {
        let ids: Vec<&str> = crate::student::CONTRACTS.iter().map(|c| c.id).collect();
        return Err(format!(
            "the lesson '{id}' takes no code of yours (these do: {})",
            ids.join(", ")
        ));
    };
    Ok(if solution {
        contract.solution.to_owned()
    } else {
        crate::student::starter(lesson.as_ref())
    })
}
