//! The interpreter's boundary: whatever a script is — random bytes, token soup, an endless
//! loop, endless recursion, a huge allocation, a million plots, NaN — the run ends with a
//! clear message within the limits, and never panics.

use pixelstep::script::{self, Limits};
use pixelstep::student::{Input, Run};
use proptest::prelude::*;

/// A lesson-like set of inputs: floats, whole numbers, a colour, points, a word.
fn inputs() -> Vec<(String, Input)> {
    vec![
        ("x0".to_owned(), Input::Num(1.5)),
        ("y0".to_owned(), Input::Num(f64::NAN)),
        ("x1".to_owned(), Input::Num(f64::INFINITY)),
        ("r".to_owned(), Input::Int(7)),
        ("c0".to_owned(), Input::Colour([0.9, 0.15, 0.1])),
        (
            "points".to_owned(),
            Input::Points(vec![[1.0, 2.0], [3.0, 4.0]]),
        ),
        ("listing".to_owned(), Input::Word("corrected".to_owned())),
    ]
}

/// Smaller limits than the app's, so that the soup runs quickly.
fn small() -> Limits {
    Limits {
        operations: 20_000,
        steps: 5_000,
        plots: 2_000,
        ..Limits::default()
    }
}

fn go(code: &str, limits: &Limits) -> Run {
    script::run(code, &inputs(), (24, 16), limits)
}

/// The run stopped with a message that names a line.
fn stopped(r: &Run, words: &str) -> String {
    let e = r
        .error
        .as_ref()
        .unwrap_or_else(|| panic!("expected it to stop ({words})"));
    let text = e.to_string();
    assert!(text.contains(words), "expected {words:?} in: {text}");
    assert!(e.line > 0, "no line in: {text}");
    text
}

#[test]
fn an_endless_loop_stops_at_its_line_with_its_partial_trace() {
    let r = go(
        "let i = 0;\nwhile true {\n  i += 1;\n  plot(i % 24, 3);\n}",
        &Limits::default(),
    );
    let text = stopped(&r, "stopped after");
    assert!(
        text.contains("at line 3") || text.contains("at line 4"),
        "{text}"
    );
    assert!(
        !r.trace.is_empty() && !r.trace.pixels.is_empty(),
        "the partial trace is kept"
    );
    let r = go("loop {}", &Limits::default());
    stopped(&r, "5,000,000 operations at line 1: an endless loop?");
}

#[test]
fn endless_recursion_and_deep_nesting_stop() {
    stopped(
        &go("fn f(n) { f(n + 1) }\nf(0)", &Limits::default()),
        "too deeply",
    );
    // Nested brackets far past the parser's depth: a syntax error, not a stack overflow.
    for open in ["(", "[", "{", "-", "!"] {
        let code = format!("let x = {}1", open.repeat(100_000));
        let r = go(&code, &Limits::default());
        let e = r.error.expect("too deep to parse");
        assert!(e.syntax, "{open}: {e}");
    }
}

/// Limits on sizes small enough that the runs stop by size, quickly (while stepping, Rhai
/// copies a call's arguments, so growing a big array costs time as its square).
fn small_sizes() -> Limits {
    Limits {
        array: 1_000,
        map: 100,
        ..Limits::default()
    }
}

#[test]
fn huge_allocations_stop_at_their_limits() {
    stopped(
        &go("let a = [];\nloop { a.push(1); }", &small_sizes()),
        "grew too large",
    );
    stopped(
        &go("let s = \"ab\";\nloop { s += s; }", &Limits::default()),
        "grew too large",
    );
    stopped(
        &go(
            "let m = #{};\nfor i in 0..100000 { m[`k${i}`] = i; }",
            &small_sizes(),
        ),
        "m grew past 100 entries at line 2",
    );
    // A big value in scope at every step: bounded by the array's limit and the trace's.
    let r = go(
        "let a = [];\nfor i in 0..100000 {\n  a.push(i);\n}",
        &small_sizes(),
    );
    let text = stopped(&r, "stopped");
    assert!(
        text.contains("the trace is full") || text.contains("grew too large"),
        "{text}"
    );
}

#[test]
fn the_clock_is_a_last_safety_net() {
    let r = go(
        "let i = 0;\nloop {\n  i += 1;\n}",
        &Limits {
            seconds: 0.0,
            ..Limits::default()
        },
    );
    stopped(&r, "stopped after 0 s at line");
}

#[test]
fn a_million_plots_and_plotting_nan_end_with_a_message() {
    let r = go("for i in 0..1000000 { plot(1, 1); }", &Limits::default());
    stopped(&r, "100,000 statements at line 1");
    let r = go(
        "for i in 0..1000000 { plot(1, 1); }",
        &Limits {
            plots: 1_000,
            ..Limits::default()
        },
    );
    stopped(&r, "stopped after 1,000 plots at line 1");
    assert_eq!(r.trace.pixels.len(), 1_000);
    stopped(&go("plot(y0, 1);", &Limits::default()), "plot: x is NaN");
    stopped(&go("plot(1, x1);", &Limits::default()), "plot: y is ∞");
    stopped(
        &go("plot(1, 2, 0.5, y0, 0);", &Limits::default()),
        "plot: g is NaN",
    );
    stopped(&go("plot(\"a\", 2);", &Limits::default()), "not a number");
    stopped(
        &go("plot(1e300, 2);", &Limits::default()),
        "far off any screen",
    );
}

#[test]
fn runtime_errors_say_line_and_column() {
    let r = go(
        "let a = 1;\nlet b = a +\n  undefined_thing;",
        &Limits::default(),
    );
    let e = r.error.expect("an unknown variable");
    assert!(!e.syntax);
    assert_eq!(e.line, 3, "{e}");
    assert!(e.column > 0, "{e}");
    let r = go("let v = [1, 2];\nlet w = cross(v, v);", &Limits::default());
    assert!(stopped(&r, "cross").contains("line 2"));
    let r = go("eval(\"plot(1, 1)\")", &Limits::default());
    assert!(r.error.is_some(), "eval is not available");
}

#[test]
fn printing_is_kept_but_bounded() {
    let r = go(
        "for i in 0..3000 { print(`line ${i}`); }",
        &Limits::default(),
    );
    assert_eq!(r.error, None);
    assert_eq!(r.printed.len(), 200);
    assert_eq!(r.printed[2], "line 2");
}

/// Pieces of Rhai to make soup of.
const TOKENS: &[&str] = &[
    "let",
    "x",
    "y",
    "=",
    "1",
    "2.5",
    "+",
    "-",
    "*",
    "/",
    "%",
    "(",
    ")",
    "[",
    "]",
    "{",
    "}",
    ";",
    ",",
    "for",
    "in",
    "..",
    "while",
    "loop",
    "if",
    "else",
    "fn",
    "f",
    "return",
    "break",
    "plot",
    "dot",
    "cross",
    "length",
    "normalize",
    "sqrt",
    "floor",
    "c0",
    "points",
    "x0",
    "y0",
    "x1",
    "\"s\"",
    "true",
    "<",
    "<=",
    "==",
    "!",
    "#{",
    ":",
    ".",
    "push",
    "0..10",
    "\n",
    "print",
    "throw",
    "try",
    "catch",
    "switch",
    "=>",
    "||",
    "&&",
    "1e308",
    "-0.0",
    "NaN",
    "//",
    "/*",
];

fn soup() -> impl Strategy<Value = String> {
    prop::collection::vec(0..TOKENS.len(), 0..60)
        .prop_map(|ks| ks.iter().map(|&k| TOKENS[k]).collect::<Vec<_>>().join(" "))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Random bytes (as text) never panic, and a failure names where.
    #[test]
    fn random_bytes_end_with_a_run(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        let code = String::from_utf8_lossy(&bytes);
        let r = go(&code, &small());
        if let Some(e) = &r.error {
            prop_assert!(!e.message.is_empty());
        }
        prop_assert!(r.trace.len() <= 5_001);
    }

    /// Token soup parses sometimes and runs within the limits; never panics.
    #[test]
    fn token_soup_ends_within_the_limits(code in soup()) {
        let r = go(&code, &small());
        if let Some(e) = &r.error {
            prop_assert!(!e.message.is_empty());
        }
        prop_assert!(r.trace.len() <= 5_001);
        prop_assert!(r.trace.pixels.len() <= 2_000);
    }
}
