//! A student's run: the inputs a script is given, and what running it left — a trace (one step
//! per statement, at the student's own line), its result, what it printed and the error that
//! stopped it. As JSON too, so that a run made in a Web Worker reaches the app whole.

use crate::trace::{Fragment, Step, Trace, Value};
use serde_json::{json, Value as Json};

/// One input a script is given, as a variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// A whole number (an integer in the script).
    Int(i64),
    /// A real number (a float).
    Num(f64),
    /// A colour, `[r, g, b]`.
    Colour([f64; 3]),
    /// A list of points, `[[x, y], …]`.
    Points(Vec<[f64; 2]>),
    /// A list of numbers.
    Numbers(Vec<f64>),
    /// A word (a choice), as a string.
    Word(String),
    /// Nothing, `()` in the script (a given that does not exist, such as the normal at a pixel
    /// off the sphere).
    Nothing,
}

impl Input {
    /// As JSON: `{"int": 3}`, `{"num": 1.5}`, `{"colour": [r, g, b]}`, `{"points": [[x, y]…]}`,
    /// `{"numbers": […]}`, `{"word": "…"}`, `{"nothing": null}`.
    pub fn to_json(&self) -> Json {
        match self {
            Self::Int(v) => json!({ "int": v }),
            Self::Num(v) => json!({ "num": crate::trace::num_json(*v) }),
            Self::Colour(c) => json!({ "colour": c }),
            Self::Points(p) => json!({ "points": p }),
            Self::Numbers(n) => json!({ "numbers": n }),
            Self::Word(w) => json!({ "word": w }),
            Self::Nothing => json!({ "nothing": null }),
        }
    }

    /// From [`Self::to_json`]'s form; `None` for anything else.
    pub fn from_json(j: &Json) -> Option<Self> {
        let (kind, v) = j.as_object()?.iter().next()?;
        let num = |v: &Json| v.as_f64().or_else(|| v.as_str()?.parse().ok());
        let nums = |v: &Json| -> Option<Vec<f64>> { v.as_array()?.iter().map(num).collect() };
        Some(match kind.as_str() {
            "int" => Self::Int(v.as_i64()?),
            "num" => Self::Num(num(v)?),
            "colour" => Self::Colour(nums(v)?.try_into().ok()?),
            "points" => Self::Points(
                v.as_array()?
                    .iter()
                    .map(|p| nums(p)?.try_into().ok())
                    .collect::<Option<_>>()?,
            ),
            "numbers" => Self::Numbers(nums(v)?),
            "word" => Self::Word(v.as_str()?.to_owned()),
            "nothing" => Self::Nothing,
            _ => return None,
        })
    }
}

/// Inputs as one JSON object, name to [`Input::to_json`].
pub fn inputs_json(inputs: &[(String, Input)]) -> Json {
    Json::Object(
        inputs
            .iter()
            .map(|(n, i)| (n.clone(), i.to_json()))
            .collect(),
    )
}

/// The inputs of [`inputs_json`]'s form, in order; `None` if any is malformed.
pub fn inputs_from_json(j: &Json) -> Option<Vec<(String, Input)>> {
    j.as_object()?
        .iter()
        .map(|(n, v)| Some((n.clone(), Input::from_json(v)?)))
        .collect()
}

/// Why a script stopped before its end, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptError {
    /// What went wrong, in a sentence, without the position.
    pub message: String,
    /// The line, from 1; 0 where none is known.
    pub line: u32,
    /// The column, from 1; 0 where none is known.
    pub column: u32,
    /// Whether the script did not parse (nothing ran) rather than failing as it ran.
    pub syntax: bool,
}

impl std::fmt::Display for ScriptError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // A message that says its line already ("stopped after … at line 4") needs no prefix.
        let says_where = self.message.contains(&format!("at line {}", self.line));
        match (self.line, self.column) {
            (0, _) => write!(f, "{}", self.message),
            _ if says_where => write!(f, "{}", self.message),
            (l, 0) => write!(f, "line {l}: {}", self.message),
            (l, c) => write!(f, "line {l}, column {c}: {}", self.message),
        }
    }
}

/// What running a student's script left.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Run {
    /// One step per statement run, at the student's line, with every variable in scope (as
    /// it was when the statement began); the pixels the script plotted on the screen.
    pub trace: Trace,
    /// The script's last value, as JSON (`null` for `()`).
    pub result: Json,
    /// What `print` and `debug` wrote, line by line (the first few hundred).
    pub printed: Vec<String>,
    /// Plots that fell off the screen and were dropped (the lessons clip to the screen too).
    pub off_screen: usize,
    /// Plots given no colour (`plot(x, y)`): where there are any, colours are not compared.
    pub plain_plots: usize,
    /// Why it stopped early, if it did.
    pub error: Option<ScriptError>,
}

impl Run {
    /// The run as JSON, for the page: the trace as the command line writes it, and the rest.
    pub fn to_json(&self) -> Json {
        let (steps, pixels) = self.trace.to_json();
        let error = self.error.as_ref().map(|e| {
            json!({ "message": e.message, "line": e.line, "column": e.column, "syntax": e.syntax })
        });
        json!({
            "steps": steps,
            "pixels": pixels,
            "capped": self.trace.capped,
            "result": self.result,
            "printed": self.printed,
            "off_screen": self.off_screen,
            "plain_plots": self.plain_plots,
            "error": error,
        })
    }

    /// A run from [`Self::to_json`]'s form. Variable names and words are kept for the life of
    /// the program (a run's are few, and bounded: see [`intern`]). `None` if it is malformed.
    pub fn from_json(j: &Json) -> Option<Self> {
        let mut trace = Trace::default();
        let mut pixels = Vec::new();
        for p in j.get("pixels")?.as_array()? {
            let c = p.get("rgba")?.as_array()?;
            let c: Vec<f64> = c.iter().map(|v| v.as_f64().unwrap_or(0.0)).collect();
            pixels.push(Fragment {
                x: p.get("x")?.as_i64()?,
                y: p.get("y")?.as_i64()?,
                rgba: c.try_into().ok()?,
            });
        }
        for s in j.get("steps")?.as_array()? {
            let vars = s
                .get("vars")?
                .as_object()?
                .iter()
                .map(|(n, v)| (intern(n), value_from_json(v)))
                .collect();
            let count = s.get("pixels")?.as_u64()? as usize;
            trace.steps.push(Step::new(
                s.get("line")?.as_u64()? as u32,
                count.min(pixels.len()),
                vars,
            ));
        }
        trace.pixels = pixels;
        trace.capped = j.get("capped")?.as_bool()?;
        let error = match j.get("error")? {
            Json::Null => None,
            e => Some(ScriptError {
                message: e.get("message")?.as_str()?.to_owned(),
                line: e.get("line")?.as_u64()? as u32,
                column: e.get("column")?.as_u64()? as u32,
                syntax: e.get("syntax")?.as_bool()?,
            }),
        };
        Some(Self {
            trace,
            result: j.get("result")?.clone(),
            printed: j
                .get("printed")?
                .as_array()?
                .iter()
                .filter_map(|p| Some(p.as_str()?.to_owned()))
                .collect(),
            off_screen: j.get("off_screen")?.as_u64()? as usize,
            plain_plots: j.get("plain_plots")?.as_u64()? as usize,
            error,
        })
    }
}

/// A variable's value read back from the command line's JSON: numbers, truth values, words,
/// lists of numbers and pixels; anything else as a word.
fn value_from_json(v: &Json) -> Value {
    match v {
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(n) => match n.as_i64() {
            Some(i) if !n.is_f64() => Value::Int(i),
            _ => Value::Num(n.as_f64().unwrap_or(f64::NAN)),
        },
        Json::String(s) => match s.as_str() {
            "NaN" => Value::Num(f64::NAN),
            "inf" => Value::Num(f64::INFINITY),
            "-inf" => Value::Num(f64::NEG_INFINITY),
            _ => Value::Text(intern(s)),
        },
        Json::Array(items) => {
            let nums: Option<Vec<f64>> = items.iter().map(Json::as_f64).collect();
            let pixel = |p: &Json| {
                let p = p.as_array()?;
                Some((p.first()?.as_i64()?, p.get(1)?.as_i64()?))
            };
            match (nums, items.iter().map(pixel).collect::<Option<Vec<_>>>()) {
                (_, Some(px)) if !items.is_empty() => Value::Pixels(px),
                (Some(n), _) => Value::Numbers(n),
                _ => Value::Text(intern(&v.to_string())),
            }
        }
        other => Value::Text(intern(&other.to_string())),
    }
}

/// How many bytes of names and words [`intern`] keeps in all before it gives `…` instead.
const INTERNED_BYTES: usize = 1 << 20;

/// `s` as a string that lives as long as the program, as a [`Value`]'s words and a
/// variable's name must: each distinct string is kept once, and at most [`INTERNED_BYTES`] of
/// them in all (a script's variables are few; a run that prints ever new strings into its
/// variables gets `…` past that), each cut to 200 characters.
pub fn intern(s: &str) -> &'static str {
    use std::collections::HashSet;
    use std::sync::Mutex;
    static KEPT: Mutex<Option<(HashSet<&'static str>, usize)>> = Mutex::new(None);
    let s = match s.char_indices().nth(200) {
        Some((cut, _)) => &s[..cut],
        None => s,
    };
    let Ok(mut kept) = KEPT.lock() else {
        return "…";
    };
    let (set, bytes) = kept.get_or_insert_with(|| (HashSet::new(), 0));
    if let Some(k) = set.get(s) {
        return k;
    }
    if *bytes + s.len() > INTERNED_BYTES {
        return "…";
    }
    let leaked: &'static str = Box::leak(s.to_owned().into_boxed_str());
    *bytes += s.len();
    set.insert(leaked);
    leaked
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_survive_json() {
        let inputs = vec![
            ("x0".to_owned(), Input::Num(1.5)),
            ("r".to_owned(), Input::Int(7)),
            ("c0".to_owned(), Input::Colour([0.1, 0.2, 0.3])),
            (
                "points".to_owned(),
                Input::Points(vec![[1.0, 2.0], [3.5, 4.0]]),
            ),
            ("listing".to_owned(), Input::Word("printed".to_owned())),
            ("nan".to_owned(), Input::Num(f64::NAN)),
        ];
        let back = inputs_from_json(&inputs_json(&inputs)).expect("well formed");
        assert_eq!(back[..5], inputs[..5]);
        assert!(matches!(back[5].1, Input::Num(v) if v.is_nan()));
        assert_eq!(inputs_from_json(&json!({"x": {"bogus": 1}})), None);
        assert_eq!(inputs_from_json(&json!([1, 2])), None);
    }

    /// A run read back from its JSON (as the page will get it from its worker) is the run.
    #[test]
    fn a_run_survives_json() {
        use crate::trace::Recorder as _;
        let mut trace = Trace::default();
        trace.step(1, || {
            vec![("x", Value::Int(3)), ("q", Value::Numbers(vec![1.0, 2.5]))]
        });
        trace.plot(Fragment {
            x: 3,
            y: 4,
            rgba: [0.5, 0.25, 0.0, 1.0],
        });
        trace.step(2, || {
            vec![("ok", Value::Bool(true)), ("w", Value::Text("\"a\""))]
        });
        let run = Run {
            trace,
            result: json!({ "t": 1.5 }),
            printed: vec!["hello".to_owned()],
            off_screen: 2,
            plain_plots: 1,
            error: Some(ScriptError {
                message: "stopped".to_owned(),
                line: 2,
                column: 5,
                syntax: false,
            }),
        };
        let back = Run::from_json(&run.to_json()).expect("well formed");
        assert_eq!(back.trace.steps, run.trace.steps);
        assert_eq!(back.trace.pixels, run.trace.pixels);
        assert_eq!(
            (
                &back.result,
                &back.printed,
                back.off_screen,
                back.plain_plots,
                &back.error
            ),
            (
                &run.result,
                &run.printed,
                run.off_screen,
                run.plain_plots,
                &run.error
            )
        );
        assert_eq!(Run::from_json(&json!({ "steps": [] })), None);
    }

    #[test]
    fn interned_strings_are_shared_and_cut() {
        let a = intern("dp0");
        let b = intern(&String::from_utf8_lossy(b"dp0"));
        assert!(std::ptr::eq(a, b), "the same string, kept once");
        assert_eq!(intern(&"x".repeat(500)).chars().count(), 200);
    }
}
