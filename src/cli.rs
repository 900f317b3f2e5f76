//! The command line: `pixelstep list`, `pixelstep params <lesson-id>`,
//! `pixelstep trace <lesson-id> [--set name=value]...`, `why` (the steps behind one pixel),
//! `render` and `check` (a student's
//! script judged, in [`check`]).
//!
//! [`run`] does the work and returns what to print, so it is tested in-process; `main` prints
//! it and exits with status 2 and one line on stderr when it fails.

pub mod check;

use crate::lessons;

/// What `pixelstep --help` prints.
pub const USAGE: &str = "\
pixelstep — step through the booklet's rasterization and ray-tracing algorithms

usage:
  pixelstep                                   open the app in a window
  pixelstep open '<permalink>'                open the window on a permalink's view,
                                              e.g. 'lesson=zbuffer&order=CBA&at=41'
  pixelstep list                              the lesson ids with their booklet sections
  pixelstep params <lesson-id> [--markdown]   the lesson's inputs: name, kind, range or
                                              choices, default and meaning (a Markdown
                                              table with --markdown)
  pixelstep list --params [--markdown]        the same for every lesson
  pixelstep trace <lesson-id> [--set name=value]...
                                              the whole trace of one run, as JSON on stdout
  pixelstep why <lesson-id> <x> <y> [--set name=value]...
                                              the steps that wrote pixel (x, y), or whose
                                              variables name it (tested, rejected, a ray
                                              through it), one per line: step, line, what it
                                              did, its sentence
  pixelstep render <lesson-id> [--set name=value]... [--step N] [--cell PX] [--scale S]
                 --out FILE.svg|FILE.png      one step as a figure: SVG, or PNG (PX units per
                                              pixel, default 24; S image pixels per unit for a
                                              PNG, 0.25..8, default 2; N counts from 1, as
                                              the screen and why do; past the end is the
                                              last step)
  pixelstep check <lesson-id> <file.rhai> [--set name=value]... [--random N] [--seed S] [--json]
                                              a student's script (Rhai) against the lesson's
                                              algorithm: on its input, then on N random
                                              practice inputs; exit 0 when it agrees, 1 at the
                                              first difference (said on stdout, with the input
                                              as --set arguments), 2 for a script that does
                                              not parse or fails (line and column on stderr)
  pixelstep starter <lesson-id> [--solution]  the code a student starts from for check: what
                                              the script is given and must do, the helpers,
                                              the booklet's listing as comments (with
                                              --solution: the app's own script instead)
  pixelstep --help                            this text

example:
  pixelstep trace dda-line --set x0=0 --set y0=0 --set x1=6 --set y1=3 --set c0=1,0,0
";

/// What the command line was asked to do.
#[derive(Debug, PartialEq)]
pub enum Command {
    /// Open the app, on a permalink's view when one is given (the part after `#`).
    Window(Option<String>),
    /// Print `text` and exit 0.
    Print(String),
    /// Print `text` and exit with `status` (`check`'s verdict: 1 for a difference, 2 for a
    /// script that failed, as JSON).
    Verdict {
        /// What to print on stdout.
        text: String,
        /// The exit status.
        status: u8,
    },
    /// Write `contents` to the file `path`, then print `note`.
    Write {
        /// Where.
        path: String,
        /// What (text for an SVG, bytes for a PNG).
        contents: Vec<u8>,
        /// What to print once it is written.
        note: String,
    },
}

/// Runs the command line `args` (without the program name).
pub fn run(args: &[String]) -> Result<Command, String> {
    let Some(first) = args.first() else {
        return Ok(Command::Window(None));
    };
    match first.as_str() {
        "-h" | "--help" | "help" => Ok(Command::Print(USAGE.to_owned())),
        "list" => match &args[1..] {
            [] => Ok(Command::Print(list())),
            [p] if p == "--params" => Ok(Command::Print(all_params(false))),
            [p, m] if p == "--params" && m == "--markdown" => Ok(Command::Print(all_params(true))),
            [extra, ..] => Err(format!(
                "list takes --params [--markdown] or nothing (got '{extra}')"
            )),
        },
        "params" => params_command(&args[1..]).map(Command::Print),
        "trace" => trace(&args[1..]).map(Command::Print),
        "why" => why(&args[1..]).map(Command::Print),
        "render" => render(&args[1..]),
        "check" => check::check(&args[1..]),
        "starter" => check::starter(&args[1..]).map(Command::Print),
        "open" => match &args[1..] {
            [link] => Ok(Command::Window(Some(link.trim_start_matches('#').to_owned()))),
            _ => Err("open takes one permalink, such as 'lesson=circle&r=5'".to_owned()),
        },
        other => Err(format!(
            "unknown command '{other}' (try: pixelstep list, pixelstep params <lesson-id>, pixelstep trace <lesson-id>, pixelstep --help)"
        )),
    }
}

fn list() -> String {
    let mut out = String::new();
    let all = lessons::all();
    let wide = all.iter().map(|l| l.id().len()).max().unwrap_or(0);
    for lesson in all {
        out.push_str(&format!(
            "{:<wide$} §{:<7} {}\n",
            lesson.id(),
            lesson.section(),
            lesson.title()
        ));
    }
    out
}

/// One row of `pixelstep params`: an input, and the settings of the lesson's choices it is an
/// input in (`None`: in all of them).
#[derive(Debug)]
pub struct ParamRow {
    /// The input, with its default value.
    pub param: lessons::Param,
    /// When it is an input only for some values of a choice: the choice's name and those
    /// values (`curve`, `[ellipse, cassini]`).
    pub when: Option<(&'static str, Vec<&'static str>)>,
    /// `--set` assignments of choices that make it an input (none for an input of the defaults).
    pub setting: Vec<(&'static str, &'static str)>,
}

/// The most settings of its choices [`param_rows`] looks at for one lesson.
const MAX_SETTINGS: usize = 4096;

/// Every input lesson `id` has, in the order it lists them: those of its defaults, and those
/// that only some values of its choices bring in (a fog law's `density`), each once per
/// meaning (an implicit curve's `a` is a semi-axis for the ellipse, a product for the Cassini
/// oval). Found by trying every reachable setting of the choices.
pub fn param_rows(id: &str) -> Option<Vec<ParamRow>> {
    type Setting = Vec<(&'static str, &'static str)>;
    lessons::by_id(id)?;
    let lesson_with = |setting: &Setting| {
        let mut lesson = lessons::by_id(id).expect("the lesson exists");
        for (name, value) in setting {
            lesson
                .set_param(name, value)
                .expect("a choice's own option is taken");
        }
        lesson
    };
    // Every setting reachable from the defaults by changing one choice at a time.
    let mut settings: Vec<(Setting, Vec<lessons::Param>)> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut queue = std::collections::VecDeque::from([Setting::new()]);
    while let Some(setting) = queue.pop_front() {
        let params = lesson_with(&setting).params();
        let key: Vec<String> = params
            .iter()
            .map(|p| format!("{}={}", p.name, p.value.to_text()))
            .collect();
        if !seen.insert(key) || settings.len() == MAX_SETTINGS {
            continue;
        }
        for p in &params {
            if let lessons::ParamValue::Choice { value, options } = p.value {
                for option in options.iter().filter(|o| **o != value) {
                    let mut next: Setting = setting
                        .iter()
                        .filter(|(n, _)| *n != p.name)
                        .copied()
                        .collect();
                    next.push((p.name, option));
                    queue.push_back(next);
                }
            }
        }
        settings.push((setting, params));
    }
    // The rows, each placed after the input before it where it first appears.
    let same = |a: &lessons::Param, b: &lessons::Param| {
        a.name == b.name && a.doc == b.doc && a.range == b.range
    };
    let mut rows: Vec<ParamRow> = Vec::new();
    let mut present: Vec<Vec<usize>> = Vec::new();
    for (s, (setting, params)) in settings.iter().enumerate() {
        let mut after = None;
        for p in params {
            let k = match rows.iter().position(|r| same(&r.param, p)) {
                Some(k) => k,
                None => {
                    // After the input before it here, and after the rows of other settings
                    // that follow that input.
                    let mut k = after.map_or(0, |a: usize| a + 1);
                    while k < rows.len() && !params.iter().any(|q| same(&rows[k].param, q)) {
                        k += 1;
                    }
                    rows.insert(
                        k,
                        ParamRow {
                            param: p.clone(),
                            when: None,
                            setting: setting.clone(),
                        },
                    );
                    present.insert(k, Vec::new());
                    k
                }
            };
            present[k].push(s);
            after = Some(k);
        }
    }
    // Which choice decides whether each row is an input.
    let choice_of = |s: usize, name: &str| {
        settings[s].1.iter().find_map(|p| match p.value {
            lessons::ParamValue::Choice { value, .. } if p.name == name => Some(value),
            _ => None,
        })
    };
    for (row, present) in rows.iter_mut().zip(&present) {
        if present.len() == settings.len() {
            continue;
        }
        let choices = settings[0].1.iter().filter_map(|p| match p.value {
            lessons::ParamValue::Choice { options, .. } => Some((p.name, options)),
            _ => None,
        });
        for (name, options) in choices {
            let values: Vec<&'static str> = options
                .iter()
                .copied()
                .filter(|o| present.iter().any(|&s| choice_of(s, name) == Some(o)))
                .collect();
            let decides = (0..settings.len()).all(|s| {
                let v = choice_of(s, name);
                v.is_some() && values.contains(&v.unwrap_or_default()) == present.contains(&s)
            });
            if decides {
                row.when = Some((name, values));
                break;
            }
        }
    }
    Some(rows)
}

/// `pixelstep params <lesson-id> [--markdown]`.
fn params_command(args: &[String]) -> Result<String, String> {
    let (id, markdown) = match args {
        [id] => (id, false),
        [id, m] if m == "--markdown" => (id, true),
        [] => return Err("params needs a lesson id (see: pixelstep list)".to_owned()),
        [_, extra, ..] => {
            return Err(format!(
                "params takes a lesson id and --markdown or nothing (got '{extra}')"
            ))
        }
    };
    params_of(id, markdown).ok_or_else(|| format!("unknown lesson '{id}' (see: pixelstep list)"))
}

/// Every lesson's inputs, one table after another.
fn all_params(markdown: bool) -> String {
    lessons::all()
        .iter()
        .filter_map(|l| params_of(l.id(), markdown))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Lesson `id`'s inputs as aligned text or a Markdown table; `None` for an unknown id.
fn params_of(id: &str, markdown: bool) -> Option<String> {
    let lesson = lessons::by_id(id)?;
    let head = ["name", "kind", "range or choices", "default", "meaning"];
    let rows: Vec<[String; 5]> = param_rows(id)?
        .iter()
        .map(|r| {
            let meaning = match &r.when {
                Some((choice, values)) => format!(
                    "{} (only with {choice} = {})",
                    r.param.doc,
                    values.join(" or ")
                ),
                None => r.param.doc.to_owned(),
            };
            [
                r.param.name.to_owned(),
                r.param.kind().to_owned(),
                r.param.range_text(),
                r.param.value.to_text(),
                meaning,
            ]
        })
        .collect();
    let mut out = String::new();
    if markdown {
        out.push_str(&format!(
            "**`{}`** — {} (§{})\n\n| {} |\n|{}\n",
            lesson.id(),
            lesson.title(),
            lesson.section(),
            head.join(" | "),
            "---|".repeat(head.len())
        ));
        let cell = |s: &str| s.replace('|', "\\|");
        for [name, kind, range, default, meaning] in &rows {
            out.push_str(&format!(
                "| `{name}` | {} | {} | `{}` | {} |\n",
                cell(kind),
                cell(range),
                cell(default),
                cell(meaning)
            ));
        }
    } else {
        out.push_str(&format!(
            "{} — {} (§{}): --set name=value\n",
            lesson.id(),
            lesson.title(),
            lesson.section()
        ));
        let mut widths = head.map(|h| h.chars().count());
        for row in &rows {
            for (w, c) in widths.iter_mut().zip(row) {
                *w = (*w).max(c.chars().count());
            }
        }
        let line = |cells: [&str; 5]| {
            let mut l = String::from(" ");
            for (k, c) in cells.iter().enumerate() {
                l.push(' ');
                l.push_str(c);
                if k + 1 < cells.len() {
                    l.push_str(&" ".repeat(widths[k] - c.chars().count() + 1));
                }
            }
            l.push('\n');
            l
        };
        out.push_str(&line(head));
        for row in &rows {
            out.push_str(&line(row.each_ref().map(String::as_str)));
        }
    }
    Some(out)
}

/// Named options of a command (`--step 3`), in the order given.
type Options = Vec<(String, String)>;

/// The lesson `args[0]` with the `--set` assignments among `args` applied; the other options
/// (`--name value`, for the names in `options`) are returned by name.
fn lesson_from(
    args: &[String],
    options: &[&str],
) -> Result<(Box<dyn lessons::Lesson>, Options), String> {
    let Some(id) = args.first() else {
        return Err("a lesson id is needed (see: pixelstep list)".to_owned());
    };
    let mut lesson =
        lessons::by_id(id).ok_or_else(|| format!("unknown lesson '{id}' (see: pixelstep list)"))?;
    let mut taken = Vec::new();
    let mut rest = args[1..].iter();
    while let Some(arg) = rest.next() {
        if let Some(name) = arg.strip_prefix("--").filter(|n| options.contains(n)) {
            let value = rest
                .next()
                .ok_or_else(|| format!("--{name} needs a value"))?;
            taken.push((name.to_owned(), value.clone()));
            continue;
        }
        let assignment = if arg == "--set" {
            rest.next()
                .ok_or_else(|| "--set needs name=value".to_owned())?
                .as_str()
        } else if let Some(a) = arg.strip_prefix("--set=") {
            a
        } else {
            let expected = std::iter::once("--set name=value".to_owned())
                .chain(options.iter().map(|o| format!("--{o}")))
                .collect::<Vec<_>>()
                .join(", ");
            return Err(format!("unexpected argument '{arg}' (expected {expected})"));
        };
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set {assignment}: expected name=value"))?;
        lesson.set_param(name.trim(), value)?;
    }
    Ok((lesson, taken))
}

fn render(args: &[String]) -> Result<Command, String> {
    let (lesson, options) = lesson_from(args, &["step", "cell", "scale", "out"])?;
    let (mut step, mut cell, mut scale, mut out) = (None, 24.0, 2.0, None);
    for (name, value) in options {
        match name.as_str() {
            // Counted from 1, as the screen's "Step N of M" and `why` count.
            "step" => {
                step = Some(
                    value
                        .parse::<usize>()
                        .ok()
                        .and_then(|n| n.checked_sub(1))
                        .ok_or_else(|| {
                            format!("--step {value}: expected a step number, counted from 1")
                        })?,
                )
            }
            "cell" => cell = number_in("cell", &value, 2.0, 200.0)?,
            "scale" => scale = number_in("scale", &value, 0.25, 8.0)?,
            _ => out = Some(value),
        }
    }
    let path = out.ok_or_else(|| "render needs --out FILE.svg or FILE.png".to_owned())?;
    let lower = path.to_ascii_lowercase();
    let png = lower.ends_with(".png");
    if !(png || lower.ends_with(".svg")) {
        return Err(format!("--out {path}: figures are written as .svg or .png"));
    }
    let trace = lesson.trace();
    let last = trace.len().saturating_sub(1);
    let step = step.unwrap_or(last).min(last);
    let contents = if png {
        png_bytes(lesson.as_ref(), &trace, step, cell, scale)?
    } else {
        crate::export::svg(lesson.as_ref(), &trace, step, cell).into_bytes()
    };
    Ok(Command::Write {
        note: format!(
            "wrote {path}: {} step {} of {}\n",
            lesson.id(),
            step + 1,
            trace.len()
        ),
        path,
        contents,
    })
}

/// The number given to option `--{flag}`, which must lie in `lo..=hi`.
fn number_in(flag: &str, value: &str, lo: f64, hi: f64) -> Result<f64, String> {
    value
        .parse::<f64>()
        .ok()
        .filter(|v| (lo..=hi).contains(v))
        .ok_or_else(|| format!("--{flag} {value}: expected a number in {lo}..{hi}"))
}

/// The PNG of one step: written by the native command line only (the web build has no PNG
/// encoder).
fn png_bytes(
    lesson: &dyn lessons::Lesson,
    trace: &crate::trace::Trace,
    step: usize,
    cell: f64,
    scale: f64,
) -> Result<Vec<u8>, String> {
    #[cfg(not(target_arch = "wasm32"))]
    return crate::export::png(lesson, trace, step, cell, scale);
    #[cfg(target_arch = "wasm32")]
    {
        let _ = (lesson, trace, step, cell, scale);
        Err("PNG figures are written by the native command line".to_owned())
    }
}

/// `why <lesson-id> <x> <y> [--set name=value]...`: the steps behind one pixel, one per line.
fn why(args: &[String]) -> Result<String, String> {
    let usage = "why takes a lesson id and a pixel: pixelstep why <lesson-id> <x> <y> [--set name=value]...";
    let (Some(id), Some(x), Some(y)) = (args.first(), args.get(1), args.get(2)) else {
        return Err(usage.to_owned());
    };
    let coordinate = |name: &str, text: &str| {
        text.trim()
            .replace('−', "-")
            .parse::<i64>()
            .ok()
            .filter(|v| v.abs() <= 1 << 20)
            .ok_or_else(|| format!("{name} = '{text}' is not a whole pixel coordinate ({usage})"))
    };
    let (x, y) = (coordinate("x", x)?, coordinate("y", y)?);
    let rest: Vec<String> = std::iter::once(id.clone())
        .chain(args[3..].iter().cloned())
        .collect();
    let (lesson, _) = lesson_from(&rest, &[])?;
    let trace = lesson.trace();
    let causes = crate::stepping::why(lesson.as_ref(), &trace, x, y);
    let pixel = crate::trace::fmt_pixel(x, y);
    if causes.is_empty() {
        let screen = lesson.screen();
        let off = if screen.contains(x, y) {
            ""
        } else {
            " (it is off the screen)"
        };
        return Ok(format!(
            "No step of {} wrote pixel {pixel} or named it{off}.\n",
            lesson.id()
        ));
    }
    let mut out = String::new();
    for c in causes {
        out.push_str(&format!(
            "step {}\tline {}\t{}\t{}\n",
            c.step + 1,
            c.line,
            c.role_text(),
            c.text()
        ));
    }
    Ok(out)
}

fn trace(args: &[String]) -> Result<String, String> {
    let (lesson, _) = lesson_from(args, &[])?;
    let trace = lesson.trace();
    let json = lessons::trace_json(lesson.as_ref(), &trace);
    Ok(format!("{json}\n"))
}
