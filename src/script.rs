//! Runs a student's script (Rhai, sandboxed) into a [`Run`]: one step per statement, at the
//! student's line, with every variable in scope; the pixels it plots; its last value.
//!
//! The script is bounded every way the app can think of: operations, steps, plots, call
//! depth, expression depth, string, array and map sizes, printed lines. Whatever it does, it
//! ends with a [`Run`] whose error says why it stopped, at which line and column — never a
//! panic, never a hang.

use crate::student::{Input, Run, ScriptError};
use crate::trace::{Fragment, Recorder as _, Trace, Value, Var};
use rhai::debugger::{DebuggerCommand, DebuggerEvent};
use rhai::{Dynamic, Engine, EvalAltResult, Map, Position, Scope, FLOAT, INT};
use std::cell::RefCell;
use std::rc::Rc;

mod vectors;
use vectors::{array, register_vectors};

/// How far a script may go.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Rhai operations (an expression's parts, a loop's turns).
    pub operations: u64,
    /// Statements run (the trace's steps).
    pub steps: usize,
    /// Calls of `plot`.
    pub plots: usize,
    /// Nested function calls.
    pub call_depth: usize,
    /// Characters in one string.
    pub string: usize,
    /// Items in one array.
    pub array: usize,
    /// Entries in one map.
    pub map: usize,
    /// Seconds of running, a safety net only: a script within the other limits ends far
    /// sooner, but while it is stepped Rhai copies the arguments of every call, so one that
    /// passes big arrays to functions in a long loop could run for minutes.
    pub seconds: f64,
}

impl Default for Limits {
    /// Far beyond what any lesson's algorithm needs on the largest screen (512 × 512 is
    /// 262,144 pixels; the traces stop at 100,000 steps), small enough to end in well under a
    /// second.
    fn default() -> Self {
        Self {
            operations: 5_000_000,
            steps: crate::trace::DEFAULT_STEP_CAP,
            plots: 300_000,
            call_depth: 48,
            string: 10_000,
            array: 5_000,
            map: 500,
            seconds: 10.0,
        }
    }
}

/// The most lines `print` keeps.
const PRINTED: usize = 200;

/// What the run has gathered so far, shared by the engine's callbacks.
struct State {
    trace: Trace,
    screen: (i64, i64),
    plots: usize,
    off_screen: usize,
    plain_plots: usize,
    printed: Vec<String>,
    limits: Limits,
    /// Why the app stopped the script (a limit of its own), and where.
    stopped: Option<(String, Position)>,
    /// The line of the last statement, for the closing step.
    last_line: u32,
    /// Where the expressions that are statements (`a.push(1);`) live in the AST: Rhai's
    /// debugger stops at those as expressions, not statements.
    statements: std::collections::HashSet<usize>,
}

impl State {
    fn new(screen: (i64, i64), limits: &Limits) -> Self {
        State {
            trace: Trace::default(),
            screen,
            plots: 0,
            off_screen: 0,
            plain_plots: 0,
            printed: Vec::new(),
            limits: limits.clone(),
            stopped: None,
            last_line: 1,
            statements: std::collections::HashSet::new(),
        }
    }
}

type Shared = Rc<RefCell<State>>;

/// Runs `code` with `inputs` as its variables, on a `width × height` screen.
pub fn run(code: &str, inputs: &[(String, Input)], screen: (i64, i64), limits: &Limits) -> Run {
    let state: Shared = Rc::new(RefCell::new(State::new(screen, limits)));
    let engine = engine(&state, limits);
    let mut scope = Scope::new();
    for (name, input) in inputs {
        scope.push_dynamic(name.as_str(), to_dynamic(input));
    }
    let outcome = engine
        .compile(code)
        .map_err(|e| syntax_error(&e))
        .and_then(|ast| {
            state.borrow_mut().statements = expression_statements(&ast);
            engine
                .eval_ast_with_scope::<Dynamic>(&mut scope, &ast)
                .map_err(|e| runtime_error(&e, &state))
        });
    // The engine holds clones of `state` in its callbacks: drop it to take the state back.
    drop(engine);
    let state = match Rc::try_unwrap(state) {
        Ok(cell) => cell.into_inner(),
        Err(shared) => shared.replace(State::new(screen, limits)),
    };
    let (result, error) = match outcome {
        Ok(v) => (to_json(&v, 0), None),
        Err(e) => (serde_json::Value::Null, Some(e)),
    };
    Run {
        trace: state.trace,
        result,
        printed: state.printed,
        off_screen: state.off_screen,
        plain_plots: state.plain_plots,
        error,
    }
}

/// A sandboxed engine whose callbacks record into `state`.
fn engine(state: &Shared, limits: &Limits) -> Engine {
    let mut engine = Engine::new();
    engine.set_max_operations(limits.operations);
    engine.set_max_call_levels(limits.call_depth);
    engine.set_max_expr_depths(64, 32);
    engine.set_max_string_size(limits.string);
    engine.set_max_array_size(limits.array);
    engine.set_max_map_size(limits.map);
    // Scripts are plain statements: nothing may be evaluated from a string at run time.
    engine.disable_symbol("eval");

    // The safety net: the clock, read every 65,536 operations.
    let (deadline, seconds) = (clock() + limits.seconds, limits.seconds);
    let s = state.clone();
    engine.on_progress(move |ops| {
        if ops % 65_536 != 0 || clock() < deadline {
            return None;
        }
        s.borrow_mut().stopped = Some((format!("stopped after {seconds} s"), Position::NONE));
        Some(Dynamic::UNIT)
    });
    let s = state.clone();
    engine.on_print(move |text| say(&s, text));
    let s = state.clone();
    engine.on_debug(move |text, _, _| say(&s, text));

    register_exact_comparisons(&mut engine);
    register_plot(&mut engine, state);
    register_vectors(&mut engine);
    // Whole numbers where Rhai's maths takes floats only: Bresenham's inputs are integers.
    engine.register_fn("floor", |x: INT| x as FLOAT);
    engine.register_fn("ceiling", |x: INT| x as FLOAT);
    engine.register_fn("round", |x: INT| x as FLOAT);
    engine.register_fn("sqrt", |x: INT| (x as FLOAT).sqrt());

    let s = state.clone();
    #[allow(deprecated)] // Rhai marks its debugger interface "volatile", not deprecated
    engine.register_debugger(
        |_, debugger| debugger,
        move |context, event, node, _source, pos| {
            let mut st = s.borrow_mut();
            match event {
                DebuggerEvent::Start | DebuggerEvent::Step => {
                    let statement = match node {
                        rhai::ASTNode::Stmt(stmt) => !stmt.is_noop(),
                        rhai::ASTNode::Expr(e) => st.statements.contains(&address(e)),
                        _ => false,
                    };
                    if !statement || pos.is_none() {
                        return Ok(DebuggerCommand::StepInto);
                    }
                    let line = pos.line().unwrap_or(0) as u32;
                    if st.trace.len() >= st.limits.steps {
                        let n = st.limits.steps;
                        return Err(stop(
                            &mut st,
                            format!("stopped after {} statements", thousands(n)),
                            pos,
                        ));
                    }
                    if st.trace.is_full() {
                        let n = st.trace.len();
                        let why = format!(
                            "stopped after {} statements: the trace is full",
                            thousands(n)
                        );
                        return Err(stop(&mut st, why, pos));
                    }
                    if let Some(what) = too_large(context.scope(), &st.limits) {
                        return Err(stop(&mut st, what, pos));
                    }
                    st.last_line = line;
                    let vars = snapshot(context.scope());
                    st.trace.step(line, || vars);
                }
                DebuggerEvent::End => {
                    // The closing step: every variable as the script left them.
                    let line = st.last_line;
                    let vars = snapshot(context.scope());
                    st.trace.step(line, || vars);
                }
                _ => {}
            }
            Ok(DebuggerCommand::StepInto)
        },
    );
    engine
}

/// Exact `<`, `<=`, `>`, `>=`, `==`, `!=` on floats (and a float with an integer). Rhai's own
/// are approximate without its `unchecked` feature (which would also drop the limits): `9.0 <
/// 9.000000000000002` is false there and `0.0 == 1e-17` true, so a student's plain
/// comparison would differ from the booklet's at the very edges where rasterizers decide.
fn register_exact_comparisons(engine: &mut Engine) {
    // Registered operators are looked up only with Rhai's fast built-in operators off.
    engine.set_fast_operators(false);
    macro_rules! exact {
        ($($op:tt)*) => {$(
            engine.register_fn(stringify!($op), |a: FLOAT, b: FLOAT| a $op b);
            engine.register_fn(stringify!($op), |a: FLOAT, b: INT| a $op b as FLOAT);
            engine.register_fn(stringify!($op), |a: INT, b: FLOAT| (a as FLOAT) $op b);
        )*};
    }
    exact!(< <= > >= == !=);
}

/// Where an expression lives, to know it again when the debugger stops at it.
fn address(e: &rhai::Expr) -> usize {
    std::ptr::from_ref(e) as usize
}

/// The expressions of `ast` that are statements of their own (a call of a method, a bare
/// value), functions' bodies included.
fn expression_statements(ast: &rhai::AST) -> std::collections::HashSet<usize> {
    let mut found = std::collections::HashSet::new();
    ast.walk(&mut |path: &[rhai::ASTNode]| {
        if let Some(rhai::ASTNode::Stmt(rhai::Stmt::Expr(e))) = path.last() {
            found.insert(address(e));
        }
        true
    });
    found
}

/// Seconds since some fixed moment, for [`Limits::seconds`].
fn clock() -> f64 {
    #[cfg(target_arch = "wasm32")]
    return js_sys::Date::now() / 1000.0;
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static START: OnceLock<std::time::Instant> = OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
}

/// Keeps one printed line, up to [`PRINTED`].
fn say(state: &Shared, text: &str) {
    let mut st = state.borrow_mut();
    if st.printed.len() < PRINTED {
        st.printed.push(text.chars().take(300).collect());
    }
}

/// Stops the script on a limit of the app's own: the error Rhai unwinds with, the reason
/// (`what`, which " at line L" follows) kept.
fn stop(st: &mut State, what: String, pos: Position) -> Box<EvalAltResult> {
    st.stopped = Some((what, pos));
    Box::new(EvalAltResult::ErrorTerminated(Dynamic::UNIT, pos))
}

/// `plot(x, y)` and `plot(x, y, r, g, b)`.
fn register_plot(engine: &mut Engine, state: &Shared) {
    let s = state.clone();
    engine.register_fn(
        "plot",
        move |ctx: rhai::NativeCallContext, x: Dynamic, y: Dynamic| {
            plot(&s, ctx.call_position(), &x, &y, None)
        },
    );
    let s = state.clone();
    engine.register_fn(
        "plot",
        move |ctx: rhai::NativeCallContext,
              x: Dynamic,
              y: Dynamic,
              r: Dynamic,
              g: Dynamic,
              b: Dynamic| {
            let pos = ctx.call_position();
            let channel = |name: &str, v: &Dynamic| -> Result<f64, Box<EvalAltResult>> {
                let c = number(v).ok_or_else(|| {
                    fail(format!("plot: {name} is {}, not a number", type_of(v)), pos)
                })?;
                // Clamped as a framebuffer (and every lesson's fragment) clamps.
                if c.is_finite() {
                    Ok(c.clamp(0.0, 1.0))
                } else {
                    Err(fail(format!("plot: {name} is {}", show(c)), pos))
                }
            };
            let rgb = [channel("r", &r)?, channel("g", &g)?, channel("b", &b)?];
            plot(&s, pos, &x, &y, Some(rgb))
        },
    );
}

/// The colour of a pixel plotted without one.
const PLAIN: [f64; 3] = crate::algo::okabe_ito::BLUE;

/// Writes one pixel, checked: whole-number coordinates, within the plot limit; a pixel off the
/// screen is dropped and counted.
fn plot(
    state: &Shared,
    pos: Position,
    x: &Dynamic,
    y: &Dynamic,
    rgb: Option<[f64; 3]>,
) -> Result<(), Box<EvalAltResult>> {
    let px = coordinate("x", x, pos)?;
    let py = coordinate("y", y, pos)?;
    let mut st = state.borrow_mut();
    if st.plots >= st.limits.plots {
        let n = st.limits.plots;
        return Err(stop(
            &mut st,
            format!("stopped after {} plots", thousands(n)),
            pos,
        ));
    }
    st.plots += 1;
    if rgb.is_none() {
        st.plain_plots += 1;
    }
    let (w, h) = st.screen;
    if !(0..w).contains(&px) || !(0..h).contains(&py) {
        st.off_screen += 1;
        return Ok(());
    }
    let [r, g, b] = rgb.unwrap_or(PLAIN);
    st.trace.plot(Fragment {
        x: px,
        y: py,
        rgba: [r, g, b, 1.0],
    });
    Ok(())
}

/// A pixel coordinate: a whole number, as an integer or a float with nothing after the point.
fn coordinate(name: &str, v: &Dynamic, pos: Position) -> Result<i64, Box<EvalAltResult>> {
    if let Ok(i) = v.as_int() {
        return Ok(i);
    }
    let Ok(f) = v.as_float() else {
        return Err(fail(
            format!("plot: {name} is {}, not a number", type_of(v)),
            pos,
        ));
    };
    if !f.is_finite() {
        return Err(fail(format!("plot: {name} is {}", show(f)), pos));
    }
    if f.fract() != 0.0 {
        return Err(fail(
            format!(
                "plot: {name} is {}, not a whole number: round it first (the app rounds v to floor(v + 0.5))",
                show(f)
            ),
            pos,
        ));
    }
    if f.abs() > 1e15 {
        return Err(fail(
            format!("plot: {name} is {}, far off any screen", show(f)),
            pos,
        ));
    }
    Ok(f as i64)
}

/// A runtime error raised by a helper, at `pos`.
fn fail(message: String, pos: Position) -> Box<EvalAltResult> {
    Box::new(EvalAltResult::ErrorRuntime(message.into(), pos))
}

/// `v` as a number, from an integer or a float.
fn number(v: &Dynamic) -> Option<f64> {
    v.as_float()
        .ok()
        .or_else(|| v.as_int().ok().map(|i| i as f64))
}

/// What kind of value `v` is, in words.
fn type_of(v: &Dynamic) -> String {
    match v.type_name() {
        "()" => "() (nothing)".to_owned(),
        "string" => format!("the string {v:?}"),
        t => format!("a value of type {t}"),
    }
}

/// A number as the app writes it.
fn show(v: f64) -> String {
    crate::trace::fmt_value(&Value::Num(v))
}

/// `n` with thousands separated by commas.
fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (k, c) in s.chars().enumerate() {
        if k > 0 && (s.len() - k).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// An input as a script's value.
fn to_dynamic(input: &Input) -> Dynamic {
    match input {
        Input::Int(v) => Dynamic::from_int(*v),
        Input::Num(v) => Dynamic::from_float(*v),
        Input::Colour(c) => Dynamic::from_array(array(c)),
        Input::Points(ps) => {
            Dynamic::from_array(ps.iter().map(|p| Dynamic::from_array(array(p))).collect())
        }
        Input::Numbers(ns) => Dynamic::from_array(array(ns)),
        Input::Word(w) => Dynamic::from(w.clone()),
        Input::Nothing => Dynamic::UNIT,
    }
}

/// A variable that has outgrown its limit where Rhai does not check it (a map grown one
/// `m[key] = v` at a time), as the reason to stop.
fn too_large(scope: &Scope, limits: &Limits) -> Option<String> {
    scope.iter_raw().find_map(|(name, _, v)| {
        let (len, most, what) = if let Ok(m) = v.as_map_ref() {
            (m.len(), limits.map, "entries")
        } else if let Ok(a) = v.as_array_ref() {
            (a.len(), limits.array, "items")
        } else {
            return None;
        };
        (len > most).then(|| format!("stopped: {name} grew past {} {what}", thousands(most)))
    })
}

/// Every variable in scope, for a step: names and words are [interned](crate::student::run::intern).
fn snapshot(scope: &Scope) -> Vec<Var> {
    let mut vars: Vec<Var> = Vec::with_capacity(scope.len());
    for (name, _, value) in scope.iter() {
        let name = crate::student::run::intern(name);
        // A name declared again (shadowed) shows its latest value once.
        vars.retain(|(n, _)| *n != name);
        vars.push((name, to_value(&value)));
    }
    vars
}

/// The most items of an array a step shows one by one; a longer one is shown by its length,
/// so that recording a step costs little whatever the script holds.
const SHOWN_ITEMS: usize = 1_000;
/// The most characters of a string a step shows.
const SHOWN_CHARS: usize = 60;

/// A script's value as a step's [`Value`]: numbers, truth values, lists of numbers and of
/// pixels as they are; anything else in a few words.
fn to_value(v: &Dynamic) -> Value {
    use crate::student::run::intern;
    if let Ok(i) = v.as_int() {
        return Value::Int(i);
    }
    if let Ok(f) = v.as_float() {
        return Value::Num(f);
    }
    if let Ok(b) = v.as_bool() {
        return Value::Bool(b);
    }
    if v.is_unit() {
        return Value::Text("()");
    }
    if let Ok(items) = v.as_array_ref() {
        if items.len() <= SHOWN_ITEMS {
            if let Some(n) = items.iter().map(number).collect::<Option<Vec<f64>>>() {
                return Value::Numbers(n);
            }
            let pixel = |p: &Dynamic| {
                let p = p.as_array_ref().ok()?;
                match &p[..] {
                    [x, y] => Some((x.as_int().ok()?, y.as_int().ok()?)),
                    _ => None,
                }
            };
            if let Some(p) = items.iter().map(pixel).collect::<Option<Vec<_>>>() {
                return Value::Pixels(p);
            }
        }
        return Value::Text(intern(&format!("an array of {} items", items.len())));
    }
    if let Ok(map) = v.as_map_ref() {
        return Value::Text(intern(&format!("a map of {} entries", map.len())));
    }
    if let Ok(s) = v.as_immutable_string_ref() {
        let mut shown: String = s.chars().take(SHOWN_CHARS).collect();
        if s.chars().nth(SHOWN_CHARS).is_some() {
            shown.push('…');
        }
        return Value::Text(intern(&format!("{shown:?}")));
    }
    Value::Text(intern(v.type_name()))
}

/// A script's last value as JSON (`null` for `()`), at most a few levels deep.
fn to_json(v: &Dynamic, depth: usize) -> serde_json::Value {
    use serde_json::Value as Json;
    if depth > 8 {
        return Json::String("…".to_owned());
    }
    if let Ok(i) = v.as_int() {
        return Json::from(i);
    }
    if let Ok(f) = v.as_float() {
        return crate::trace::num_json(f);
    }
    if let Ok(b) = v.as_bool() {
        return Json::Bool(b);
    }
    if v.is_unit() {
        return Json::Null;
    }
    if v.is_array() {
        let items = v.clone().into_array().unwrap_or_default();
        return Json::Array(items.iter().map(|x| to_json(x, depth + 1)).collect());
    }
    if v.is_map() {
        let map: Map = v.clone().cast::<Map>();
        return Json::Object(
            map.iter()
                .map(|(k, x)| (k.to_string(), to_json(x, depth + 1)))
                .collect(),
        );
    }
    Json::String(v.to_string())
}

/// A script that does not parse.
fn syntax_error(e: &rhai::ParseError) -> ScriptError {
    let (line, column) = line_column(e.position());
    ScriptError {
        message: strip_position(&e.err_type().to_string()),
        line,
        column,
        syntax: true,
    }
}

/// A script that failed (or was stopped) as it ran.
fn runtime_error(e: &EvalAltResult, state: &Shared) -> ScriptError {
    if let Some((message, pos)) = state.borrow_mut().stopped.take() {
        let slow = pos.is_none();
        let (line, column) = line_column(if slow { e.position() } else { pos });
        let why = if slow {
            ": too slow to step through (while stepping, every call copies its arguments: big arrays passed to functions in a loop?)"
        } else {
            ""
        };
        return ScriptError {
            message: format!("{message} at line {line}{why}"),
            line,
            column,
            syntax: false,
        };
    }
    // The error inside a call (`plot`'s, a helper's, a function's of the script's own).
    let mut inner = e;
    while let EvalAltResult::ErrorInFunctionCall(_, _, err, _) = inner {
        inner = err;
    }
    let (line, column) = line_column(inner.position());
    let message = match inner {
        EvalAltResult::ErrorTooManyOperations(_) => {
            let n = state.borrow().limits.operations;
            format!(
                "stopped after {} operations at line {line}: an endless loop?",
                thousands(n as usize)
            )
        }
        EvalAltResult::ErrorStackOverflow(_) => {
            format!("stopped at line {line}: functions called each other too deeply (more than {} calls)", state.borrow().limits.call_depth)
        }
        EvalAltResult::ErrorDataTooLarge(what, _) => {
            format!("stopped at line {line}: {what} grew too large")
        }
        EvalAltResult::ErrorRuntime(value, _) => match value.to_string() {
            // `throw` with nothing, or with an empty string.
            thrown if thrown.is_empty() || value.is_unit() => "your script threw ()".to_owned(),
            // A helper's own message (plot's), or the student's `throw "…"`.
            thrown if value.is_string() => thrown,
            thrown => format!("your script threw {thrown}"),
        },
        other => strip_position(&other.to_string()),
    };
    ScriptError {
        message,
        line,
        column,
        syntax: false,
    }
}

/// Line and column from 1, or 0 where there is none.
fn line_column(pos: Position) -> (u32, u32) {
    (
        pos.line().unwrap_or(0) as u32,
        pos.position().unwrap_or(0) as u32,
    )
}

/// A Rhai message without the `(line L, position P)` it ends with: the app says where itself.
fn strip_position(message: &str) -> String {
    match message.rfind(" (line ") {
        Some(at) if message.ends_with(')') => message[..at].to_owned(),
        _ => message.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn go(code: &str) -> Run {
        run(
            code,
            &[
                ("x0".to_owned(), Input::Num(1.5)),
                ("n".to_owned(), Input::Int(3)),
            ],
            (10, 10),
            &Limits::default(),
        )
    }

    #[test]
    fn a_step_per_statement_at_its_line_with_the_variables_in_scope() {
        let r = go("let s = 0;\nfor i in 0..n {\n  s += i;\n  plot(i, 2);\n}\ns");
        assert_eq!(r.error, None);
        assert_eq!(r.result, serde_json::json!(3));
        let lines: Vec<u32> = r.trace.steps.iter().map(|s| s.line).collect();
        // let, for, then (s +=, plot) three times, the last value `s`, then the closing step
        // (every variable as the script left them).
        assert_eq!(lines, [1, 2, 3, 4, 3, 4, 3, 4, 6, 6]);
        let pix: Vec<(i64, i64)> = r.trace.pixels.iter().map(|f| (f.x, f.y)).collect();
        assert_eq!(pix, [(0, 2), (1, 2), (2, 2)]);
        // The plot at step 3 (i = 0) is that step's.
        assert_eq!(r.trace.steps[3].pixels(), 1);
        assert_eq!(r.trace.steps[3].var("i"), Some(&Value::Int(0)));
        assert_eq!(r.trace.steps[3].var("x0"), Some(&Value::Num(1.5)));
        assert_eq!(
            r.trace.steps.last().and_then(|s| s.var("s")),
            Some(&Value::Int(3))
        );
    }

    #[test]
    fn plot_wants_whole_numbers_and_drops_what_is_off_the_screen() {
        let r = go("plot(2.0, 3);\nplot(-1, 4);\nplot(x0, 1);");
        let e = r.error.expect("3.5 is not whole");
        assert_eq!((e.line, e.syntax), (3, false));
        assert!(e.message.contains("x is 1.5, not a whole number"), "{e}");
        assert!(e.message.contains("floor(v + 0.5)"), "{e}");
        assert_eq!(r.off_screen, 1);
        assert_eq!(r.trace.pixels.len(), 1);
    }

    #[test]
    fn endless_loops_and_deep_recursion_stop_with_where() {
        let r = go("let i = 0;\nwhile true {\n  i += 1;\n}");
        let e = r.error.expect("stopped");
        assert!(e.message.starts_with("stopped after"), "{e}");
        assert_eq!(e.line, 3, "{e}");
        let r = go("let x = 0;\nloop { }");
        let e = r.error.expect("stopped");
        assert!(e.message.contains("operations at line 2"), "{e}");
        let r = go("fn f(n) { f(n + 1) }\nf(0)");
        let e = r.error.expect("stopped");
        assert!(e.message.contains("too deeply"), "{e}");
    }

    #[test]
    fn syntax_errors_say_line_and_column() {
        let r = go("let x = 1;\nlet y = (2 + ;");
        let e = r.error.expect("does not parse");
        assert!(e.syntax);
        assert_eq!(e.line, 2, "{e}");
        assert!(e.column > 0, "{e}");
        assert!(r.trace.is_empty());
    }
}
