//! Lesson inputs: typed values with a text form for the command line and the permalink.

use crate::trace::num_json;

/// The value of one input.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    /// A real number (a coordinate).
    Num(f64),
    /// A whole number (a screen size).
    Int(i64),
    /// A colour, `r, g, b` each in `[0, 1]`.
    Color([f64; 3]),
    /// A list of points (a polygon's vertices), written `x,y;x,y;…`.
    Points(Vec<[f64; 2]>),
    /// A list of numbers (one per vertex, such as depths), written `a,b,…`.
    Numbers(Vec<f64>),
    /// One word out of a fixed list (a variant of the algorithm).
    Choice {
        /// The word chosen.
        value: &'static str,
        /// Every word allowed, in the order the UI offers them.
        options: &'static [&'static str],
    },
}

/// One named input of a lesson, with what `pixelstep params` says of it.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// Its name, as in `--set name=value` and the permalink.
    pub name: &'static str,
    /// Its value.
    pub value: ParamValue,
    /// What it means, in one line (its space or unit included).
    pub doc: &'static str,
    /// The values `set_param` takes beyond what the kind says: `lo..hi` (both ends taken),
    /// `> lo`, `≥ lo` or `any` for a number (`tests/params.rs` tries the ends); words for a
    /// list (`3 to 64 vertices`). Empty for a choice (its options say it) and a colour (each
    /// channel in `0..1`).
    pub range: &'static str,
}

impl Param {
    /// A real number.
    pub fn num(name: &'static str, v: f64, range: &'static str, doc: &'static str) -> Self {
        Self::new(name, ParamValue::Num(v), range, doc)
    }

    /// A whole number.
    pub fn int(name: &'static str, v: i64, range: &'static str, doc: &'static str) -> Self {
        Self::new(name, ParamValue::Int(v), range, doc)
    }

    /// A colour, `r,g,b` each in `0..1`.
    pub fn color(name: &'static str, rgb: [f64; 3], doc: &'static str) -> Self {
        Self::new(name, ParamValue::Color(rgb), "", doc)
    }

    /// One word out of `options`.
    pub fn choice(
        name: &'static str,
        value: &'static str,
        options: &'static [&'static str],
        doc: &'static str,
    ) -> Self {
        Self::new(name, ParamValue::Choice { value, options }, "", doc)
    }

    /// A list of points, `x,y;x,y;…`.
    pub fn points(
        name: &'static str,
        points: Vec<[f64; 2]>,
        range: &'static str,
        doc: &'static str,
    ) -> Self {
        Self::new(name, ParamValue::Points(points), range, doc)
    }

    /// A list of numbers, `a,b,…`.
    pub fn numbers(
        name: &'static str,
        list: Vec<f64>,
        range: &'static str,
        doc: &'static str,
    ) -> Self {
        Self::new(name, ParamValue::Numbers(list), range, doc)
    }

    fn new(name: &'static str, value: ParamValue, range: &'static str, doc: &'static str) -> Self {
        Self {
            name,
            value,
            doc,
            range,
        }
    }

    /// What kind of value it takes, and how it is written after `name=`.
    pub fn kind(&self) -> &'static str {
        match self.value {
            ParamValue::Num(_) => "number",
            ParamValue::Int(_) => "whole number",
            ParamValue::Color(_) => "colour r,g,b",
            ParamValue::Points(_) => "points x,y;x,y;…",
            ParamValue::Numbers(_) => "numbers a,b,…",
            ParamValue::Choice { .. } => "choice",
        }
    }

    /// Its range, or its choices (`a, b, c`), as `pixelstep params` prints it.
    pub fn range_text(&self) -> String {
        match &self.value {
            ParamValue::Choice { options, .. } => options.join(", "),
            ParamValue::Color(_) if self.range.is_empty() => "each 0..1".to_owned(),
            _ => self.range.to_owned(),
        }
    }
}

impl ParamValue {
    /// The value as JSON: a number, or `[r, g, b]`.
    pub fn to_json(&self) -> serde_json::Value {
        match self {
            Self::Num(v) => num_json(*v),
            Self::Int(v) => serde_json::json!(v),
            Self::Color(c) => serde_json::Value::Array(c.iter().map(|v| num_json(*v)).collect()),
            Self::Choice { value, .. } => serde_json::json!(value),
            Self::Points(points) => serde_json::Value::Array(
                points
                    .iter()
                    .map(|p| serde_json::json!([num_json(p[0]), num_json(p[1])]))
                    .collect(),
            ),
            Self::Numbers(list) => {
                serde_json::Value::Array(list.iter().map(|v| num_json(*v)).collect())
            }
        }
    }

    /// The value's text form, which [`parse_num`] or [`parse_color`] read back exactly.
    pub fn to_text(&self) -> String {
        match self {
            Self::Num(v) => format!("{v}"),
            Self::Int(v) => format!("{v}"),
            Self::Color([r, g, b]) => format!("{r},{g},{b}"),
            Self::Choice { value, .. } => (*value).to_owned(),
            Self::Points(points) => points
                .iter()
                .map(|p| format!("{},{}", p[0], p[1]))
                .collect::<Vec<_>>()
                .join(";"),
            Self::Numbers(list) => list
                .iter()
                .map(|v| format!("{v}"))
                .collect::<Vec<_>>()
                .join(","),
        }
    }
}

/// Reads a finite real number; NaN and infinities are refused.
pub fn parse_num(name: &str, text: &str) -> Result<f64, String> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("{name}: '{text}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name}: '{text}' is not a finite number"))
    }
}

/// Reads a finite real number in `lo..=hi`; the refusal names the range as `lo..hi`.
pub fn parse_num_in(name: &str, text: &str, lo: f64, hi: f64) -> Result<f64, String> {
    let v = parse_num(name, text)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(format!("{name}: {v} is outside {lo}..{hi}"))
    }
}

/// Reads a finite real number of magnitude at most 1e6, the coordinates' bound.
pub fn parse_coord(name: &str, text: &str) -> Result<f64, String> {
    let v = parse_num(name, text)?;
    if v.abs() > 1e6 {
        Err(format!("{name}: {v} is outside ±1e6"))
    } else {
        Ok(v)
    }
}

/// Reads a whole number in `range`.
pub fn parse_int(
    name: &str,
    text: &str,
    range: std::ops::RangeInclusive<i64>,
) -> Result<i64, String> {
    let v: i64 = text
        .trim()
        .parse()
        .map_err(|_| format!("{name}: '{text}' is not a whole number"))?;
    if range.contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "{name}: {v} is outside {}..={}",
            range.start(),
            range.end()
        ))
    }
}

/// Sets the x or the y (as `name` ends in x or y: `px`, `py`) of the whole-number point `p`
/// from `text`, within `xs` or `ys`.
pub fn set_xy(
    name: &str,
    text: &str,
    p: &mut (i64, i64),
    xs: std::ops::RangeInclusive<i64>,
    ys: std::ops::RangeInclusive<i64>,
) -> Result<(), String> {
    if name.ends_with('y') {
        p.1 = parse_int(name, text, ys)?;
    } else {
        p.0 = parse_int(name, text, xs)?;
    }
    Ok(())
}

/// Sets a centre pixel's `cx` or `cy` (the circle's, the implicit curve's), each whole and
/// within ±100,000.
pub fn set_centre(name: &str, text: &str, centre: &mut (i64, i64)) -> Result<(), String> {
    set_xy(name, text, centre, -100_000..=100_000, -100_000..=100_000)
}

/// Reads exactly `n` comma-separated numbers, each in `range`.
pub fn parse_numbers(
    name: &str,
    text: &str,
    n: usize,
    range: std::ops::RangeInclusive<f64>,
) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != n {
        return Err(format!(
            "{name}: '{text}' has {} numbers, not {n}",
            parts.len()
        ));
    }
    parts
        .iter()
        .map(|t| parse_num_in(name, t, *range.start(), *range.end()))
        .collect()
}

/// Reads a colour `r,g,b`, each a number in `[0, 1]`.
pub fn parse_color(name: &str, text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').collect();
    let [r, g, b] = parts.as_slice() else {
        return Err(format!("{name}: '{text}' is not a colour r,g,b"));
    };
    let mut rgb = [0.0; 3];
    for (slot, part) in rgb.iter_mut().zip([r, g, b]) {
        let v = parse_num(name, part)?;
        if !(0.0..=1.0).contains(&v) {
            return Err(format!(
                "{name}: {v} is outside 0..1 (colours are r,g,b in 0..1)"
            ));
        }
        *slot = v;
    }
    Ok(rgb)
}

/// Reads one word out of `options`.
pub fn parse_choice(
    name: &str,
    text: &str,
    options: &'static [&'static str],
) -> Result<&'static str, String> {
    options
        .iter()
        .find(|o| **o == text.trim())
        .copied()
        .ok_or_else(|| format!("{name}: '{text}' is not one of {}", options.join(", ")))
}

/// The largest screen side a lesson offers (the canvas draws every pixel).
pub const MAX_SIDE: i64 = 512;

/// The screen-size inputs every lesson has, in the order they come last: `width`, `height`.
pub fn screen_params(width: i64, height: i64) -> [Param; 2] {
    [
        Param::int("width", width, "1..512", "the screen's width, in pixels"),
        Param::int("height", height, "1..512", "the screen's height, in pixels"),
    ]
}

/// Sets `width` or `height` (each `1..=MAX_SIDE`) from `text`; `None` when `name` is neither.
pub fn set_screen(
    name: &str,
    text: &str,
    width: &mut i64,
    height: &mut i64,
) -> Option<Result<(), String>> {
    let slot = match name {
        "width" => width,
        "height" => height,
        _ => return None,
    };
    Some(parse_int(name, text, 1..=MAX_SIDE).map(|v| *slot = v))
}

/// The refusal of a name that is not one of the lesson's inputs, `params` (its current
/// [`Lesson::params`](super::Lesson::params)), listing their names.
pub fn unknown_input(name: &str, params: &[Param]) -> String {
    let names: Vec<&str> = params.iter().map(|p| p.name).collect();
    format!(
        "unknown parameter '{name}' (this lesson takes {})",
        names.join(" ")
    )
}
