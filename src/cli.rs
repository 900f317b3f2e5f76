//! The command line: `pixelstep list` and `pixelstep trace <lesson-id> [--set name=value]...`.
//!
//! [`run`] does the work and returns what to print, so it is tested in-process; `main` prints
//! it and exits with status 2 and one line on stderr when it fails.

use crate::lessons;

/// What `pixelstep --help` prints.
pub const USAGE: &str = "\
pixelstep — step through the booklet's rasterization and ray-tracing algorithms

usage:
  pixelstep                                   open the app in a window
  pixelstep open '<permalink>'                open the window on a permalink's view,
                                              e.g. 'lesson=zbuffer&order=CBA&step=40'
  pixelstep list                              the lesson ids with their booklet sections
  pixelstep trace <lesson-id> [--set name=value]...
                                              the whole trace of one run, as JSON on stdout
  pixelstep render <lesson-id> [--set name=value]... [--step N] [--cell PX] [--scale S]
                 --out FILE.svg|FILE.png      one step as a figure: SVG, or PNG (PX units per
                                              pixel, default 24; S image pixels per unit for a
                                              PNG, 0.25..8, default 2; N past the end is the
                                              last step)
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
        "list" => {
            if let Some(extra) = args.get(1) {
                return Err(format!("list takes no arguments (got '{extra}')"));
            }
            Ok(Command::Print(list()))
        }
        "trace" => trace(&args[1..]).map(Command::Print),
        "render" => render(&args[1..]),
        "open" => match &args[1..] {
            [link] => Ok(Command::Window(Some(link.trim_start_matches('#').to_owned()))),
            _ => Err("open takes one permalink, such as 'lesson=circle&r=5'".to_owned()),
        },
        other => Err(format!(
            "unknown command '{other}' (try: pixelstep list, pixelstep trace <lesson-id>, pixelstep --help)"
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
            "step" => {
                step = Some(
                    value
                        .parse::<usize>()
                        .map_err(|_| format!("--step {value}: expected a whole number ≥ 0"))?,
                )
            }
            "cell" => {
                cell = value
                    .parse::<f64>()
                    .ok()
                    .filter(|c| (2.0..=200.0).contains(c))
                    .ok_or_else(|| format!("--cell {value}: expected a number in 2..200"))?
            }
            "scale" => {
                scale = value
                    .parse::<f64>()
                    .ok()
                    .filter(|s| (0.25..=8.0).contains(s))
                    .ok_or_else(|| format!("--scale {value}: expected a number in 0.25..8"))?
            }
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

#[cfg(not(target_arch = "wasm32"))]
fn png_bytes(
    lesson: &dyn lessons::Lesson,
    trace: &crate::trace::Trace,
    step: usize,
    cell: f64,
    scale: f64,
) -> Result<Vec<u8>, String> {
    crate::export::png(lesson, trace, step, cell, scale)
}

#[cfg(target_arch = "wasm32")]
fn png_bytes(
    _: &dyn lessons::Lesson,
    _: &crate::trace::Trace,
    _: usize,
    _: f64,
    _: f64,
) -> Result<Vec<u8>, String> {
    Err("PNG figures are written by the native command line".to_owned())
}

fn trace(args: &[String]) -> Result<String, String> {
    let (lesson, _) = lesson_from(args, &[])?;
    let trace = lesson.trace();
    let json = lessons::trace_json(lesson.as_ref(), &trace);
    Ok(format!("{json}\n"))
}
