//! The command line, run as a user runs it: the real binary, its stdout, stderr and status.

use std::process::{Command, Output};

fn pixelstep(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// The positions of the pixels a trace's JSON `v` lists, in order.
fn positions(v: &serde_json::Value) -> Vec<(i64, i64)> {
    v["pixels"]
        .as_array()
        .expect("pixels")
        .iter()
        .map(|p| (p["x"].as_i64().expect("x"), p["y"].as_i64().expect("y")))
        .collect()
}

#[test]
fn list_names_every_lesson_with_its_section() {
    let out = pixelstep(&["list"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert!(
        text.contains("dda-line") && text.contains("§1.4.1"),
        "{text}"
    );
    assert!(
        text.contains("grid-walk") && text.contains("§1.4.2"),
        "{text}"
    );
}

#[test]
fn trace_prints_the_documented_shape() {
    let out = pixelstep(&[
        "trace",
        "dda-line",
        "--set",
        "x0=0",
        "--set",
        "y0=0",
        "--set",
        "x1=6",
        "--set=y1=3",
        "--set",
        "c0=1,0,0",
        "--set",
        "c1=0,0,1",
    ]);
    let v = json(&out);
    assert_eq!(v["lesson"], "dda-line");
    assert_eq!(v["section"], "1.4.1");
    assert_eq!(v["params"]["x1"], 6.0);
    assert_eq!(v["params"]["c0"], serde_json::json!([1.0, 0.0, 0.0]));
    assert_eq!(v["capped"], false);
    let pixels = positions(&v);
    assert_eq!(pixels, [(0, 0), (1, 1), (2, 1), (3, 2), (4, 2), (5, 3)]);
    assert_eq!(
        v["pixels"][0]["rgba"],
        serde_json::json!([1.0, 0.0, 0.0, 1.0])
    );
    let steps = v["steps"].as_array().expect("steps");
    assert_eq!(steps[0]["line"], 1);
    assert!(steps[0]["vars"]["Δp"].is_object());
    let counts: Vec<u64> = steps
        .iter()
        .map(|s| s["pixels"].as_u64().expect("count"))
        .collect();
    assert!(counts.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!(*counts.last().expect("a step") as usize, pixels.len());
    // Variables keep listing order, as the app shows them.
    let names: Vec<&String> = steps[12]["vars"]
        .as_object()
        .expect("vars")
        .keys()
        .collect();
    assert_eq!(names[..3], ["p1", "p2", "Δp"]);
}

#[test]
fn grid_walk_trace_runs_with_defaults() {
    let v = json(&pixelstep(&["trace", "grid-walk"]));
    assert_eq!(v["section"], "1.4.2");
    assert!(!v["pixels"].as_array().expect("pixels").is_empty());
}

#[test]
fn bad_input_exits_2_with_one_line_on_stderr() {
    // Each lesson's refused `--set` values, one at a time.
    let refused: &[(&str, &[&str])] = &[
        (
            "dda-line",
            &["z=1", "x0=abc", "x0", "x0=NaN", "y1=inf", "y1=-infinity"],
        ),
        (
            "grid-walk",
            &[
                "c0=1,0",
                "c1=2,0,0",
                "width=0",
                "height=99999999999999999999",
            ],
        ),
        ("circle", &["variant=fancy", "r=-1", "r=1e9"]),
        ("bresenham", &["x0=1.5", "variant=c"]),
        ("triangle-fill", &["y2=nan", "second=maybe", "c3=0,0"]),
        ("forward-diff", &["a=1e9", "xs=0.5"]),
        ("perspective", &["w0=0", "w1=-2"]),
        (
            "polygon-fill",
            &["points=0,0;1,1", "points=0,0;4,0;x,3", "points=0,0;4,0;4"],
        ),
        ("clipping", &["variant=partly"]),
    ];
    let sets = refused.iter().flat_map(|&(lesson, values)| {
        values
            .iter()
            .map(move |&v| vec!["trace", lesson, "--set", v])
    });
    // And the other refusals: unknown names, missing or stray arguments.
    let others: &[&[&str]] = &[
        &["trace", "no-such-lesson"],
        &["trace"],
        &["trace", "dda-line", "--set"],
        &["trace", "dda-line", "stray"],
        &["list", "extra"],
        &["params", "no-such-lesson"],
        &["params"],
        &["params", "dda-line", "--html"],
        &["list", "--markdown"],
        &["list", "--params", "extra"],
        &["frobnicate"],
    ];
    let cases = sets.chain(others.iter().map(|args| args.to_vec()));
    for args in cases {
        let out = pixelstep(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?}");
        let err = String::from_utf8(out.stderr).expect("utf-8");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("pixelstep: "), "{err}");
    }
}

#[test]
fn huge_coordinates_are_clipped_not_refused() {
    let v = json(&pixelstep(&[
        "trace", "dda-line", "--set", "x0=-1e30", "--set", "y0=3", "--set", "x1=1e30", "--set",
        "y1=3",
    ]));
    assert_eq!(
        v["pixels"].as_array().expect("pixels").len(),
        24,
        "one per screen column"
    );
}

#[test]
fn help_is_printed() {
    let out = pixelstep(&["--help"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("pixelstep trace"));
}

#[test]
fn circle_trace_names_its_variant_and_octant_pixels() {
    let v = json(&pixelstep(&[
        "trace",
        "circle",
        "--set",
        "r=2",
        "--set",
        "variant=interior",
        "--set",
        "cx=5",
        "--set",
        "cy=5",
    ]));
    assert_eq!(v["section"], "1.6.6");
    assert_eq!(v["params"]["variant"], "interior");
    // Two loop turns of eight writes each (the axis and diagonal pixels more than once).
    assert_eq!(v["pixels"].as_array().expect("pixels").len(), 16);
    let first = &v["steps"][1]["vars"];
    assert_eq!(first["P"], 0);
    let v = json(&pixelstep(&["trace", "circle", "--set", "r=2"]));
    assert_eq!(
        v["steps"][1]["vars"]["P"],
        1 - 4 * 2,
        "the corrected midpoint start"
    );
}

#[test]
fn bresenham_trace_matches_the_dda_on_integer_input() {
    let args = [
        "--set", "x0=0", "--set", "y0=3", "--set", "x1=6", "--set", "y1=0",
    ];
    let pixels = |lesson: &str, extra: &[&str]| -> Vec<(i64, i64)> {
        let mut all = vec!["trace", lesson];
        all.extend_from_slice(&args);
        all.extend_from_slice(extra);
        positions(&json(&pixelstep(&all)))
    };
    let dda = pixels("dda-line", &[]);
    assert_eq!(pixels("bresenham", &[]), dda);
    assert_eq!(pixels("bresenham", &["--set", "variant=no-divide"]), dda);
}

#[test]
fn triangle_pair_shares_its_edge_without_overlap() {
    let v = json(&pixelstep(&[
        "trace",
        "triangle-fill",
        "--set",
        "second=on",
    ]));
    assert_eq!(v["section"], "1.5");
    let pixels = positions(&v);
    let distinct: std::collections::BTreeSet<_> = pixels.iter().collect();
    assert_eq!(distinct.len(), pixels.len(), "no pixel written twice");
    let second = v["steps"]
        .as_array()
        .expect("steps")
        .iter()
        .filter(|s| s["vars"]["triangle"] == 2)
        .count();
    assert!(second > 0, "the second triangle is traced too");
}

#[test]
fn polygon_trace_carries_its_points_and_edge_tables() {
    let v = json(&pixelstep(&[
        "trace",
        "polygon-fill",
        "--set",
        "points=0,0;4,0;4,4;0,4",
    ]));
    assert_eq!(
        v["params"]["points"],
        serde_json::json!([[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]])
    );
    assert_eq!(v["pixels"].as_array().expect("pixels").len(), 16);
    let get = &v["steps"][0]["vars"]["global edge table"];
    assert_eq!(
        get.as_array().expect("a table").len(),
        2,
        "the two vertical edges"
    );
    assert_eq!(get[0]["ylo"], 0.0);
}

#[test]
fn every_lesson_is_listed_traced_and_toured_by_the_browser_test() {
    let out = pixelstep(&["list"]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    // The browser tests tour what `pixelstep list` names first on each line (harness.mjs and
    // firefox.py ask it): the registry's lessons, in its order.
    let listed: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let ids: Vec<&str> = pixelstep::lessons::all().iter().map(|l| l.id()).collect();
    assert_eq!(
        listed, ids,
        "`pixelstep list`'s first column is the registry's ids"
    );
    for lesson in pixelstep::lessons::all() {
        let id = lesson.id();
        assert!(text.contains(id), "`pixelstep list` lacks {id}");
        let out = pixelstep(&["trace", id]);
        assert!(out.status.success(), "trace {id} failed");
        let doc = json(&out);
        assert_eq!(doc["lesson"], id);
        assert!(
            doc["steps"].as_array().is_some_and(|s| !s.is_empty()),
            "{id}: no steps"
        );
    }
}

#[test]
fn open_takes_exactly_one_permalink() {
    use pixelstep::cli::{run, Command};
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    assert_eq!(
        run(&args(&["open", "#lesson=zbuffer&step=3"])),
        Ok(Command::Window(Some("lesson=zbuffer&step=3".to_owned())))
    );
    assert!(run(&args(&["open"])).is_err());
    assert!(run(&args(&["open", "a", "b"])).is_err());
    let out = pixelstep(&["open"]);
    assert_eq!(out.status.code(), Some(2));
}

/// Any argument list: `run` never panics, and every refusal is one non-empty line (the binary
/// prints it after "pixelstep: " and exits with status 2). Arguments are drawn from the real
/// words, lesson ids and input names, and garbage: NaN, ±∞, 1e300, empty, non-ASCII, = signs.
#[test]
fn any_argument_list_is_refused_in_one_line_or_run() {
    use pixelstep::cli::run;
    let ids: Vec<&str> = pixelstep::lessons::all().iter().map(|l| l.id()).collect();
    let words = [
        "trace",
        "render",
        "list",
        "open",
        "help",
        "--help",
        "-h",
        "--set",
        "--step",
        "--out",
        "--scale",
        "--listing",
        "x0=NaN",
        "x0=inf",
        "r=1e300",
        "r=-1",
        "width=0",
        "width=513",
        "=",
        "==",
        "a=b=c",
        "",
        " ",
        "é",
        "🙂",
        "NaN",
        "inf",
        "-inf",
        "1e300",
        "-0",
        "5e-324",
        "9223372036854775808",
        "lesson=circle&r=5",
        "#",
        "-",
        "--",
        "/tmp/pixelstep-fuzz.png",
        "/tmp/pixelstep-fuzz.svg",
        "/nonexistent/dir/x.png",
        "0",
        "2",
        "8",
        "1e9",
        "step=3",
    ];
    let mut state: u64 = 0x5eed;
    let mut next = |n: usize| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % n as u64) as usize
    };
    let mut ran = 0;
    for _ in 0..20_000 {
        // Commands first more often, so that their arguments get tried.
        let len = next(6);
        let mut args: Vec<String> = Vec::new();
        for k in 0..len {
            let arg = match next(5) {
                _ if k == 0 && next(2) == 0 => ["trace", "render"][next(2)].to_owned(),
                0 if k > 0 => ids[next(ids.len())].to_owned(),
                1 => {
                    let names = [
                        "x0", "y0", "r", "width", "height", "points", "variant", "px",
                    ];
                    let values = ["1", "NaN", "1e300", "", "a", "-5", "3;4", "0,0;1,1;2,0"];
                    format!(
                        "{}={}",
                        names[next(names.len())],
                        values[next(values.len())]
                    )
                }
                _ => words[next(words.len())].to_owned(),
            };
            args.push(arg);
        }
        match std::panic::catch_unwind(|| run(&args)) {
            Ok(Err(message)) => {
                let line = message.replace('\n', " ");
                assert!(!line.trim().is_empty(), "{args:?}: an empty message");
            }
            Ok(Ok(_)) => {
                if matches!(args.first().map(String::as_str), Some("trace" | "render")) {
                    ran += 1;
                }
            }
            Err(_) => panic!("run panicked on {args:?}"),
        }
    }
    // Not every list is refused: traces and figures were made too.
    assert!(ran > 100, "{ran} traces or figures made");
}

#[test]
fn an_argument_that_is_not_utf8_exits_2_with_one_line() {
    use std::os::unix::ffi::OsStrExt as _;
    let bad = std::ffi::OsStr::from_bytes(b"tr\xffce");
    let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .arg(bad)
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("pixelstep: "), "{err}");
}

#[test]
fn why_lists_the_steps_behind_a_pixel_one_per_line() {
    // Pixel (10, 8) of the z-buffer: triangle A writes it, B is tested and discarded, C is
    // nearer and writes it again: each fragment's three steps (lines 3, 4, then 5 or 6).
    let out = pixelstep(&["why", "zbuffer", "10", "8"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).expect("utf-8");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 9, "{text}");
    let trace = json(&pixelstep(&["trace", "zbuffer"]));
    let steps = trace["steps"].as_array().expect("steps");
    for line in &lines {
        let fields: Vec<&str> = line.split('\t').collect();
        assert_eq!(fields.len(), 4, "{line}");
        let step: usize = fields[0]
            .strip_prefix("step ")
            .expect("step")
            .parse()
            .expect("n");
        let listing: u64 = fields[1]
            .strip_prefix("line ")
            .expect("line")
            .parse()
            .expect("n");
        assert_eq!(steps[step - 1]["line"].as_u64(), Some(listing), "{line}");
        assert!(
            steps[step - 1]["vars"]["pixel"] == serde_json::json!([10, 8]),
            "{line}"
        );
    }
    assert_eq!(
        lines.iter().filter(|l| l.contains("\twrites it\t")).count(),
        2
    );
    assert!(lines.iter().any(|l| l.contains("discard")), "{text}");
    // --set changes the run asked about: drawn C, B, A, the pixel is written once (by C, the
    // nearest) and the two farther fragments are discarded.
    let out = pixelstep(&["why", "zbuffer", "10", "8", "--set", "order=CBA"]);
    let text = String::from_utf8(out.stdout).expect("utf-8");
    assert_eq!(
        text.lines().filter(|l| l.contains("\twrites it\t")).count(),
        1,
        "{text}"
    );
    // Nobody wrote or named it: said, exit 0.
    let out = pixelstep(&["why", "dda-line", "0", "15"]);
    assert!(out.status.success());
    let said = String::from_utf8(out.stdout).expect("utf-8");
    assert!(said.starts_with("No step of dda-line"), "{said}");
    let out = pixelstep(&["why", "dda-line", "500", "-3"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("off the screen"));
    // Bad input: one line on stderr, exit 2.
    for args in [
        &["why"][..],
        &["why", "dda-line"],
        &["why", "dda-line", "3"],
        &["why", "dda-line", "x", "3"],
        &["why", "dda-line", "3", "NaN"],
        &["why", "dda-line", "3", "1e99"],
        &["why", "nope", "3", "3"],
        &["why", "dda-line", "3", "3", "--set", "x0=inf"],
        &["why", "dda-line", "3", "3", "--frob"],
    ] {
        let out = pixelstep(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn the_trace_says_what_each_step_changed() {
    let doc = json(&pixelstep(&["trace", "dda-line"]));
    let steps = doc["steps"].as_array().expect("steps");
    // Line 17, q ⇐ q + dp, changes q and nothing else.
    let k = steps
        .iter()
        .position(|s| s["line"] == 17)
        .expect("a step at line 17");
    assert_eq!(steps[k]["changed"], serde_json::json!(["q"]));
    // The first step's variables are all new.
    let first: Vec<&String> = steps[0]["vars"].as_object().expect("vars").keys().collect();
    assert_eq!(
        steps[0]["changed"].as_array().expect("changed").len(),
        first.len()
    );
}
