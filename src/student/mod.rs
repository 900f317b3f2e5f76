//! Students' own code ("Your code"): what a student's script is given and must produce for each
//! lesson that takes one, the starter it begins from, and the app's own version of it.
//!
//! Nothing here runs a script: [`crate::script`] (the `script` feature, the Rhai engine) turns
//! a script and its [`Input`]s into a [`Run`]; [`verdict`] compares a run with the lesson's own
//! trace, and [`practice`] does that on random inputs. So the app's main web bundle, which has
//! no script engine, still judges a run that its script module (a Web Worker) sends back.

pub mod packed;
pub mod practice;
pub mod run;
pub mod verdict;

use crate::lessons::{Lesson, ParamValue};
pub use run::{Input, Run, ScriptError};

/// What a lesson's script must produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Produces {
    /// Pixels, through `plot(x, y)`; with `colours`, `plot(x, y, r, g, b)` is compared in
    /// colour too (the lesson interpolates colours, so a wrong colour is a wrong pixel).
    Pixels {
        /// Whether the lesson's pixels carry the algorithm's colours.
        colours: bool,
    },
    /// A ray parameter: the script ends with `t`, or `()` for a miss.
    RayT,
    /// A refracted direction: the script ends with `#{ direction: [x, y, z], reflected: b }`.
    Refraction,
    /// The specular term `ls` at the lighting lesson's chosen pixel: the script is given the
    /// normal, light and eye directions there (`n`, `l`, `e`) and ends with `ls`, or `()` where
    /// the pixel is off the sphere (and `n`, `l`, `e` are `()`).
    Specular,
}

/// One lesson a student can write: its id and what its script produces.
#[derive(Clone, Copy, Debug)]
pub struct Contract {
    /// The lesson's id.
    pub id: &'static str,
    /// What the script produces.
    pub produces: Produces,
    /// The app's own version of the script (a correct one, written from the booklet).
    pub solution: &'static str,
}

/// A lesson's contract, its solution read from `solutions/<id>.rhai`.
macro_rules! takes {
    ($id:literal, $produces:expr) => {
        Contract {
            id: $id,
            produces: $produces,
            solution: include_str!(concat!("solutions/", $id, ".rhai")),
        }
    };
}

/// Every lesson that takes a student's code, in the registry's order.
pub const CONTRACTS: &[Contract] = &[
    takes!("dda-line", Produces::Pixels { colours: true }),
    takes!("grid-walk", Produces::Pixels { colours: true }),
    takes!("triangle-fill", Produces::Pixels { colours: true }),
    takes!("polygon-fill", Produces::Pixels { colours: false }),
    takes!("forward-diff", Produces::Pixels { colours: false }),
    takes!("bresenham", Produces::Pixels { colours: false }),
    takes!("circle", Produces::Pixels { colours: false }),
    takes!("ray-plane", Produces::RayT),
    takes!("ray-sphere", Produces::RayT),
    takes!("ray-aabb", Produces::RayT),
    takes!("refract", Produces::Refraction),
    takes!("lighting", Produces::Specular),
];

/// The contract of lesson `id`, if it takes a student's code.
pub fn contract(id: &str) -> Option<&'static Contract> {
    CONTRACTS.iter().find(|c| c.id == id)
}

/// The helpers every script has, beside Rhai's own (`floor`, `ceiling`, `round`, `abs`,
/// `sqrt`, `min`, `max`, `to_int`, `to_float`, …), with what each does: the editor lists them.
pub const HELPERS: &[(&str, &str)] = &[
    (
        "plot(x, y)",
        "writes pixel (x, y); x and y whole numbers (round first: the app rounds v to floor(v + 0.5))",
    ),
    (
        "plot(x, y, r, g, b)",
        "writes pixel (x, y) in colour (r, g, b), each channel clamped to 0..1 as the screen does",
    ),
    ("dot(a, b)", "the dot product of two vectors [x, y, z]"),
    ("cross(a, b)", "the cross product a × b"),
    ("length(a)", "the length ‖a‖"),
    ("normalize(a)", "a ÷ ‖a‖"),
    ("add(a, b), sub(a, b)", "a + b and a − b, component by component"),
    ("scale(a, k)", "each component of a times the number k"),
    (
        "orient(a, b, c)",
        "for points [x, y]: 1 when c lies left of the line a → b (a, b, c turn counter-clockwise), \
         −1 right of it, 0 exactly on it; the sign of (a − c) × (b − c), exact for any inputs \
         (the same sum in floats can round to the wrong side), as the app decides its ties",
    ),
];

/// What the starter says above the listing it copies: the booklet's, or the booklet's as the
/// app corrects it (the ERRATA its lines cite), ◆ marking each line that differs.
fn listing_heading(listing: &[crate::lessons::ListingLine]) -> String {
    let mut errata: Vec<&str> = Vec::new();
    for fix in listing.iter().filter_map(|l| l.fix) {
        for (k, _) in fix.match_indices("ERRATA ") {
            let n = fix[k + 7..]
                .split(|c: char| !c.is_ascii_alphanumeric())
                .next()
                .unwrap_or_default();
            if !n.is_empty() && !errata.contains(&n) {
                errata.push(n);
            }
        }
    }
    // In the ERRATA's order: 4a, 4b, 4c, 5, 13.
    errata.sort_by_key(|n| {
        let digits = n.len() - n.trim_start_matches(|c: char| c.is_ascii_digit()).len();
        (
            n[..digits].parse::<u32>().unwrap_or(u32::MAX),
            n[digits..].to_owned(),
        )
    });
    match (listing.iter().any(|l| l.fix.is_some()), errata.is_empty()) {
        (false, _) => "The booklet's listing:".to_owned(),
        (true, true) => "The listing, ◆ where the app adds to or changes the booklet's:".to_owned(),
        (true, false) => format!(
            "The booklet's listing as corrected here (ERRATA {}), ◆ where it differs:",
            errata.join(", ")
        ),
    }
}

/// The variables a script of `lesson` starts with: each input under its command-line name
/// (`--set` names), numbers as floats, whole numbers as integers, a colour as `[r, g, b]`, a
/// polygon's vertices as `[[x, y], …]`, a choice as its word.
pub fn inputs(lesson: &dyn Lesson) -> Vec<(String, Input)> {
    let mut out = params_as_inputs(lesson);
    out.extend(givens(lesson));
    out
}

/// The directions the specular term's script is given beside its inputs, from the lesson's
/// result: `n`, `l`, `e` at the chosen pixel, each `()` where it is off the sphere.
pub fn givens(lesson: &dyn Lesson) -> Vec<(String, Input)> {
    if contract(lesson.id()).map(|c| c.produces) != Some(Produces::Specular) {
        return Vec::new();
    }
    let result = lesson.result().unwrap_or_default();
    SPECULAR_GIVENS
        .iter()
        .map(|&(name, _)| {
            let v: Option<Vec<f64>> = result.get(name).and_then(|v| {
                v.as_array()?
                    .iter()
                    .map(serde_json::Value::as_f64)
                    .collect()
            });
            (name.to_owned(), v.map_or(Input::Nothing, Input::Numbers))
        })
        .collect()
}

/// The specular term's givens, with what each is.
const SPECULAR_GIVENS: &[(&str, &str)] = &[
    ("n", "the sphere's unit normal at the chosen pixel"),
    ("l", "the unit direction toward the light"),
    ("e", "the unit direction toward the eye"),
];

/// Each of the lesson's inputs, as a script's variable.
fn params_as_inputs(lesson: &dyn Lesson) -> Vec<(String, Input)> {
    lesson
        .params()
        .into_iter()
        .map(|p| {
            let input = match p.value {
                ParamValue::Num(v) => Input::Num(v),
                ParamValue::Int(v) => Input::Int(v),
                ParamValue::Color(c) => Input::Colour(c),
                ParamValue::Points(ps) => Input::Points(ps),
                ParamValue::Numbers(ns) => Input::Numbers(ns),
                ParamValue::Choice { value, .. } => Input::Word(value.to_owned()),
            };
            (p.name.to_owned(), input)
        })
        .collect()
}

/// What a kind of input is, in the starter's words.
fn kind_of(input: &Input) -> &'static str {
    match input {
        Input::Int(_) => "whole numbers",
        Input::Num(_) => "numbers",
        Input::Colour(_) => "colours [r, g, b]",
        Input::Points(_) => "a list of points [[x, y], …]",
        Input::Numbers(_) => "lists of numbers",
        Input::Word(_) => "words",
        Input::Nothing => "nothing, ()",
    }
}

/// The code a student starts from: what the script is given and must do, and the booklet's
/// listing as comments, line by line with its numbers.
pub fn starter(lesson: &dyn Lesson) -> String {
    let Some(contract) = contract(lesson.id()) else {
        return String::new();
    };
    let mut out = format!(
        "// {} (§{}): {}\n",
        lesson.title(),
        lesson.section(),
        lesson.caption()
    );
    // The inputs, grouped by kind in the order they come; a choice on its own, with its words.
    let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
    let params = lesson.params();
    for (p, (_, input)) in params.iter().zip(params_as_inputs(lesson).iter()) {
        let kind = match &p.value {
            ParamValue::Choice { options, .. } => {
                let words: Vec<String> = options.iter().map(|o| format!("{o:?}")).collect();
                format!("a word: {}", words.join(" or "))
            }
            _ => kind_of(input).to_owned(),
        };
        match groups
            .iter_mut()
            .find(|(k, _)| *k == kind && !k.starts_with("a word"))
        {
            Some((_, names)) => names.push(p.name),
            None => groups.push((kind, vec![p.name])),
        }
    }
    out.push_str("// Given: ");
    let given: Vec<String> = groups
        .iter()
        .map(|(kind, names)| format!("{} ({kind})", names.join(", ")))
        .collect();
    out.push_str(&given.join("; "));
    out.push_str(".\n");
    if contract.produces == Produces::Specular {
        let what: Vec<String> = SPECULAR_GIVENS
            .iter()
            .map(|(name, what)| format!("{name}, {what}"))
            .collect();
        out.push_str(&format!(
            "// And [x, y, z]: {}; each () where the chosen pixel (px, py) is off the sphere.\n",
            what.join("; ")
        ));
    }
    out.push_str(match contract.produces {
        Produces::Pixels { colours: true } => {
            "// Do: plot(x, y, r, g, b) each pixel, in order (plot(x, y) compares the pixels only).\n// The booklet's round(v) is floor(v + 0.5).\n"
        }
        Produces::Pixels { colours: false } => {
            "// Do: plot(x, y) each pixel, in order. The booklet's round(v) is floor(v + 0.5).\n"
        }
        Produces::RayT => "// End with: t, the ray's parameter at the hit, or () for a miss.\n",
        Produces::Refraction => {
            "// End with: #{ direction: [x, y, z], reflected: false } (true where it reflects).\n"
        }
        Produces::Specular => {
            "// End with: ls, the specular term of the model `specular` names (0 for \"none\"), or ()\n// where the pixel is off the sphere: lines 8 to 12 below, each 0 where n·l <= 0.\n"
        }
    });
    // The helpers' names from their one list (plot is in the line above).
    let helpers: Vec<&str> = HELPERS
        .iter()
        .flat_map(|(signature, _)| signature.split("), "))
        .filter_map(|call| call.split('(').next())
        .filter(|name| *name != "plot")
        .collect();
    out.push_str(&format!(
        "// Helpers: {}; floor, ceiling, abs, sqrt, min, max.\n",
        helpers.join(", ")
    ));
    out.push_str(&format!("//\n// {}\n", listing_heading(lesson.listing())));
    for l in lesson.listing() {
        let indent = "  ".repeat(l.indent as usize);
        let mark = if l.fix.is_some() { "◆" } else { " " };
        if l.number == 0 {
            out.push_str(&format!("//     {mark}{indent}{}\n", l.text));
        } else {
            out.push_str(&format!("// {:>3} {mark}{indent}{}\n", l.number, l.text));
        }
    }
    out.push('\n');
    out
}
