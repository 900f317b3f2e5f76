//! `pixelstep check`, as a course grader runs it: exit 0 when the script agrees, 1 at the first
//! difference (one line on stdout, with the input as `--set` arguments), 2 for bad usage or a
//! script that does not parse or fails (one line on stderr, with line and column).

use std::process::Command;

/// Runs `pixelstep check` with `args`, the script `code` written to a file first; gives the
/// exit status, stdout and stderr.
fn check(code: &str, args: &[&str]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("pixelstep-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let file = dir.join(format!("{:x}.rhai", fxhash(code)));
    std::fs::write(&file, code).expect("the script written");
    let mut all = vec!["check".to_owned()];
    let mut rest = args.iter().map(|a| (*a).to_owned());
    all.extend(rest.next());
    all.push(file.display().to_string());
    all.extend(rest);
    let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .args(&all)
        .output()
        .expect("pixelstep runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A name for a script's file.
fn fxhash(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
    })
}

#[test]
fn a_correct_script_exits_0_on_its_input_and_on_random_ones() {
    let (status, out, err) = check(super::solution("dda-line"), &["dda-line", "--random", "50"]);
    assert_eq!((status, err.as_str()), (0, ""), "{out}");
    assert!(
        out.contains("agrees with the booklet's algorithm on the given input"),
        "{out}"
    );
    assert!(
        out.contains("And on all 50 random inputs (seed 1)."),
        "{out}"
    );
    assert_eq!(out.lines().count(), 1, "{out}");
}

#[test]
fn the_first_difference_exits_1_with_the_input_as_set_arguments() {
    let wrong = super::solution("dda-line").replace("while q[i] < end", "while q[i] <= end");
    // (6, 3) is whole: the excluded end's column is plotted as well.
    let (status, out, _) = check(
        &wrong,
        &[
            "dda-line", "--set", "x0=0", "--set", "y0=0", "--set", "x1=6", "--set", "y1=3",
        ],
    );
    assert_eq!(status, 1, "{out}");
    assert!(
        out.contains("plotted (6, 3), which the booklet's algorithm never plots"),
        "{out}"
    );
    assert!(
        out.contains("--set x0=0 --set y0=0 --set x1=6 --set y1=3"),
        "{out}"
    );
    assert_eq!(out.lines().count(), 1, "{out}");
    // On the defaults it agrees; random inputs find it, shrunk.
    let (status, out, _) = check(&wrong, &["dda-line", "--random", "200", "--seed", "3"]);
    assert_eq!(status, 1, "{out}");
    assert!(out.contains("on random input"), "{out}");
    let (status, json, _) = check(&wrong, &["dda-line", "--random", "200", "--json"]);
    assert_eq!(status, 1);
    let doc: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    assert_eq!(doc["verdict"], "differs");
    assert_eq!(doc["lesson"], "dda-line");
    assert!(
        doc["pixel"].is_array() && doc["inputs"]["x0"].is_string(),
        "{doc}"
    );
}

#[test]
fn a_script_that_fails_exits_2_with_line_and_column_on_stderr() {
    let (status, out, err) = check("let x = 1;\nplot(x, 2.5);\n", &["dda-line"]);
    assert_eq!((status, out.as_str()), (2, ""));
    assert!(
        err.contains("line 2, column 1: plot: y is 2.5, not a whole number"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    let (status, _, err) = check("let x = (1;\n", &["bresenham"]);
    assert_eq!(status, 2);
    assert!(err.contains("line 1, column"), "{err}");
    let (status, json, _) = check("let x = (1;\n", &["bresenham", "--json"]);
    assert_eq!(status, 2);
    let doc: serde_json::Value = serde_json::from_str(&json).expect("JSON");
    assert_eq!(
        (doc["verdict"].as_str(), doc["syntax"].as_bool()),
        (Some("failed"), Some(true))
    );
}

#[test]
fn bad_usage_exits_2() {
    for args in [
        &["zbuffer"][..],
        &["no-such-lesson"][..],
        &["dda-line", "--random", "many"][..],
        &["dda-line", "--set", "x0=north"][..],
    ] {
        let (status, out, err) = check("plot(1, 1);", args);
        assert_eq!((status, out.as_str()), (2, ""), "{args:?}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .args(["check", "dda-line"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn the_starter_names_every_input_and_runs_and_the_solution_is_the_apps_own() {
    for c in pixelstep::student::CONTRACTS {
        let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
            .args(["starter", c.id])
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(0), "{}", c.id);
        let starter = String::from_utf8_lossy(&out.stdout);
        let lesson = super::lesson(c.id, &[]);
        for p in lesson.params() {
            assert!(
                starter.contains(p.name),
                "{}: {} unnamed in\n{starter}",
                c.id,
                p.name
            );
        }
        // Every helper is named; a corrected listing says so, with its ERRATA, and ◆ marks
        // each line that differs (as the app's listing does).
        // (plot only where the script plots.)
        for (signature, _) in pixelstep::student::HELPERS.iter().skip(2) {
            let name = signature.split('(').next().unwrap_or_default();
            assert!(starter.contains(name), "{}: helper {name} unnamed", c.id);
        }
        let fixed = lesson.listing().iter().filter(|l| l.fix.is_some()).count();
        assert_eq!(starter.matches('◆').count() > fixed, fixed > 0, "{}", c.id);
        if lesson
            .listing()
            .iter()
            .any(|l| l.fix.is_some_and(|f| f.contains("ERRATA")))
        {
            assert!(starter.contains("as corrected here (ERRATA "), "{}", c.id);
        } else {
            assert!(
                !starter.contains("The booklet's listing:") || fixed == 0,
                "{}",
                c.id
            );
        }
        // All comments: it runs, and plots nothing.
        let run = super::run(lesson.as_ref(), &starter);
        assert_eq!(run.error, None, "{}", c.id);
        assert!(run.trace.pixels.is_empty(), "{}", c.id);
        let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
            .args(["starter", c.id, "--solution"])
            .output()
            .expect("runs");
        assert_eq!(String::from_utf8_lossy(&out.stdout), c.solution, "{}", c.id);
    }
    let out = Command::new(env!("CARGO_BIN_EXE_pixelstep"))
        .args(["starter", "zbuffer"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
}
