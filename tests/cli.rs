//! The `rotmod` binary as a user runs it: outputs and exit codes.

use std::process::Command;

pub fn rotmod(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the rotmod binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// `rotmod COMMAND --scenario PATH --format json` that must succeed: its
/// JSON (the exit code and stderr in the failure message otherwise).
pub fn rotmod_json(command: &str, scenario: &std::path::Path) -> serde_json::Value {
    let path = scenario.to_str().unwrap();
    let (code, out, err) = rotmod(&[command, "--scenario", path, "--format", "json"]);
    assert_eq!(code, 0, "{command} {path}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{command} {path}: {e}: {out}"))
}

#[test]
fn eval_json_has_velocity_and_position() {
    let (code, out, _) = rotmod(&[
        "eval",
        "--scenario",
        "scenarios/paper-stim300.toml",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    for key in ["dV", "dS"] {
        let xs = v[key].as_array().unwrap();
        assert_eq!(xs.len(), 3);
        assert!(xs.iter().all(|x| x.as_f64().unwrap().is_finite()));
    }
    // The y channel carries no bias or scale error in this scenario.
    assert_eq!(v["dV"][1].as_f64(), Some(0.0));
}

#[test]
fn bad_scenario_exits_2_with_the_file_named() {
    let dir = std::env::temp_dir().join(format!("rotmod-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("typo.toml");
    let good = include_str!("../scenarios/paper-stim300.toml");
    std::fs::write(&path, good.replace("angle_error", "angel_error")).unwrap();
    let (code, out, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("typo.toml:4:1: unknown field `angel_error`"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["eval", "--scenario", "no/such/file.toml"]);
    assert_eq!(code, 2);
    assert!(err.contains("no/such/file.toml: cannot read"), "{err}");
}

#[test]
fn derive_json_and_latex() {
    let (code, out, _) = rotmod(&["derive", "--format", "json", "--dphi", "first-order"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["dV"]["multiplicative"][1][1], "D1y*T");
    assert_eq!(v["variant"]["dphi"], "first-order");
    let (code, out, _) = rotmod(&["derive", "--format", "latex", "--periods", "any"]);
    assert_eq!(code, 0);
    // Each part an align* of entries broken into rows (tests/derive_cli.rs).
    assert!(out.contains("\\begin{align*}") && out.contains("\n&\\quad "));
}

/// A scenario file in a scratch folder: the paper's, with `edit` applied.
fn scenario_file(name: &str, edit: (&str, &str)) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = include_str!("../scenarios/paper-stim300.toml");
    assert!(good.contains(edit.0), "edit `{}` does not apply", edit.0);
    let path = dir.join(name);
    std::fs::write(&path, good.replacen(edit.0, edit.1, 1)).unwrap();
    path
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = rotmod(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap()
}

#[test]
fn one_default_model_for_every_command() {
    for command in ["eval", "derive", "simulate"] {
        let (code, help, _) = rotmod(&[command, "--help"]);
        assert_eq!(code, 0);
        let model = help
            .split("--model <MODEL>")
            .nth(1)
            .and_then(|h| h.split("[default: ").nth(1))
            .and_then(|h| h.split(']').next());
        assert_eq!(model, Some("complete"), "rotmod {command} --help");
    }
    // The tactical-grade scenario's dV_x by default is the complete model's
    // (0.1538 m/s), not the paper's (0.0459 m/s); the same numbers, exactly.
    let scenario = "scenarios/tactical-grade.toml";
    let default = json(&["eval", "--scenario", scenario, "--format", "json"]);
    let complete = json(&[
        "eval",
        "--scenario",
        scenario,
        "--format",
        "json",
        "--model",
        "complete",
    ]);
    assert_eq!(default["model"], "complete");
    assert_eq!(default["dV"], complete["dV"]);
    let dv_x = default["dV"][0].as_f64().unwrap();
    // 0.1538 as the issue prints it: 5e-5 is half its last digit.
    assert!((dv_x - 0.1538).abs() < 5e-5, "{dv_x}");
    let (_, derived, _) = rotmod(&["derive"]);
    assert!(
        derived.starts_with("# Derived errors: model complete,"),
        "{derived}"
    );
}

#[test]
fn eval_output_describes_itself() {
    let v = json(&[
        "eval",
        "--scenario",
        "scenarios/paper-stim300.toml",
        "--format",
        "json",
    ]);
    assert_eq!(v["scenario_file"], "scenarios/paper-stim300.toml");
    assert_eq!(v["model"], "complete");
    assert_eq!(v["dphi"], "exact");
    assert!(
        v["frame"]
            .as_str()
            .unwrap()
            .starts_with("instrument frame P")
    );
    assert_eq!(v["units"]["dV"], "m/s");
    assert_eq!(v["units"]["dS"], "m");
    assert_eq!(v["units"]["duration"], "s");
    let (_, text, _) = rotmod(&["eval", "--scenario", "scenarios/paper-stim300.toml"]);
    for word in [
        "model          complete",
        "frame          instrument frame P",
        " m/s ",
        "T = 5400 s",
    ] {
        assert!(text.contains(word), "`{word}` in\n{text}");
    }
}

/// Runs rotmod with a stdout whose reader has gone before anything is
/// written: every write fails with a broken pipe.
fn closed_stdout(args: &[&str]) -> (i32, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the rotmod binary runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.status.code().unwrap_or(-1), err)
}

#[test]
fn a_closed_pipe_is_a_quiet_exit() {
    let paper = "scenarios/paper-stim300.toml";
    for args in [
        &["eval", "--scenario", paper, "--format", "json"][..],
        &["simulate", "--scenario", paper, "--rate", "10"],
        &["verify", "--numeric"],
        &["derive"],
    ] {
        let (code, err) = closed_stdout(args);
        // Quiet: exit 0 and nothing on stderr but simulate's estimate of
        // its work, which it gives before starting (issue 10).
        let noise: Vec<&str> = err
            .lines()
            .filter(|l| !l.starts_with("simulate: ") || l.contains("error"))
            .collect();
        assert_eq!((code, noise), (0, Vec::<&str>::new()), "{args:?}: {err}");
    }
    // As under `| head -1`: one line read, then the reader closes while
    // rotmod still writes (744 rows, more than a pipe buffer holds).
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(["verify", "--numeric"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert!(first.starts_with("case"), "{first}");
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

#[test]
fn a_write_failure_exits_3_and_the_codes_are_documented() {
    let full = std::fs::File::create("/dev/full").expect("Linux has /dev/full");
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(["derive"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(full)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{err}");
    assert!(
        err.starts_with("error: cannot write to stdout: No space left"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["reproduce", "--out", "/dev/null/out"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("/dev/null/out: cannot write"), "{err}");
    // --out a file: refused before any work, saying what was being done.
    let file = "Cargo.toml";
    let (code, _, err) = rotmod(&["reproduce", "--out", file]);
    assert_eq!(code, 3, "{err}");
    assert_eq!(
        err,
        "error: Cargo.toml: cannot write: making the output folder: it is a file, not a folder (name a new or empty folder)\n"
    );
    // A folder with files of one's own is not replaced.
    let (code, _, err) = rotmod(&["reproduce", "--out", "scenarios"]);
    assert_eq!(code, 3, "{err}");
    assert!(
        err.starts_with("error: scenarios: cannot write: replacing the output folder: it holds "),
        "{err}"
    );
    assert!(std::path::Path::new("scenarios/paper-stim300.toml").is_file());
    let (_, help, _) = rotmod(&["--help"]);
    for line in ["  2  bad input", "  3  the output could not be written"] {
        assert!(help.contains(line), "{help}");
    }
}

#[test]
fn negative_values_are_values_and_are_refused_by_name() {
    let paper = "scenarios/paper-stim300.toml";
    let (code, _, err) = rotmod(&["simulate", "--scenario", paper, "--rate", "-1"]);
    assert_eq!(code, 2);
    // The message names the flag and its value, and says what is allowed.
    assert!(
        err.contains("--rate -1") && err.contains("must be a positive"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["verify", "--numeric", "--periods", "-5"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--periods -5: must be a positive number"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["simulate", "--scenario", paper, "--points", "-3"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("invalid value '-3' for '--points <POINTS>'"),
        "{err}"
    );
}

#[test]
fn verify_numeric_in_markdown_is_a_table() {
    let (code, out, _) = rotmod(&["verify", "--numeric", "--format", "markdown"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("Closed forms against double-double quadrature"));
    assert_eq!(
        lines[2],
        "| case | model | dphi | entry | closed form | quadrature | rel. disc. |"
    );
    let rows = lines.iter().filter(|l| l.starts_with("| ")).count();
    assert!(rows > 700, "{rows} rows");
}

#[test]
fn group_by_order_needs_first_order() {
    let (code, out, err) = rotmod(&["derive", "--group", "order"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("--group order") && err.contains("--dphi first-order"),
        "{err}"
    );
    let (code, out, _) = rotmod(&["derive", "--group", "order", "--dphi", "first-order"]);
    assert_eq!(code, 0);
    assert!(out.contains("order 1 in dphi"));
}

#[test]
fn a_scenario_too_large_is_refused() {
    let big = scenario_file(
        "big.toml",
        ("[run]", &format!("{}[run]", "# padding\n".repeat(110_000))),
    );
    for path in [big.to_str().unwrap(), "/dev/zero"] {
        let (code, _, err) = rotmod(&["eval", "--scenario", path]);
        assert_eq!(code, 2, "{path}");
        assert!(
            err.contains(&format!("{path}: larger than 1048576 bytes")),
            "{err}"
        );
    }
}

#[test]
fn a_result_that_is_not_finite_is_an_error() {
    // A y bias: ΔS_y = ½·Δ0y·T² overflows at T = 1e160. (Without one, as
    // in the paper's scenario, no T² term survives and the answer is
    // finite: a positive power of an exact 0 is 0, not 0·inf.)
    let path = scenario_file("long.toml", ("duration = 5400.0", "duration = 1e160"));
    let text = std::fs::read_to_string(&path).unwrap().replacen(
        "bias = [0.023, 0.0, 0.013]",
        "bias = [0.023, 0.001, 0.013]",
        1,
    );
    assert!(text.contains("0.001, 0.013]"), "{text}");
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = rotmod(&[
        "eval",
        "--scenario",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 2, "{out}");
    assert!(out.is_empty());
    assert!(
        err.contains("long.toml: dS_y at t = 1e160 s is inf, not a finite number"),
        "{err}"
    );
    assert!(
        err.contains("run.duration = 1e160 s makes T^2 = 1e320"),
        "{err}"
    );
}

#[test]
fn eval_text_reads_like_a_navigation_report() {
    let (code, text, _) = rotmod(&["eval", "--scenario", "scenarios/paper-stim300.toml"]);
    assert_eq!(code, 0);
    let row = |name: &str| {
        text.lines()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("{name} in {text}"))
            .split_whitespace()
            .skip(1)
            .collect::<Vec<_>>()
    };
    // at T, then max |error| over [0, T], then when: the issue's -0.0277
    // at T and 0.0626 at the maximum, to 4 significant digits.
    assert_eq!(row("dV_x")[..3], ["m/s", "-0.02771", "0.06257"]);
    assert_eq!(row("dV_y"), ["m/s", "0", "0", "-"]);
    assert_eq!(row("dS_z")[..3], ["m", "197.2", "197.2"]);
    // No powers of ten (`1.057680e1`) for numbers of everyday size (the
    // numbers of the row; its words, "again every", are not numbers).
    for name in ["dV_x", "dV_z", "dS_x", "dS_z"] {
        let numbers = row(name)
            .into_iter()
            .filter(|t| t.starts_with(|c: char| c.is_ascii_digit() || c == '-'));
        assert!(
            numbers.into_iter().all(|t| !t.contains('e')),
            "{name}: {text}"
        );
    }
    let v = json(&[
        "eval",
        "--scenario",
        "scenarios/paper-stim300.toml",
        "--format",
        "json",
    ]);
    let max = &v["max_abs"]["dV"][0];
    let (value, time) = (
        max["value"].as_f64().unwrap(),
        max["time"].as_f64().unwrap(),
    );
    // 0.0626 as Table 2 prints it (4 decimals, so 5e-5); the maximum is
    // reached inside the run, not at T.
    assert!((value - 0.0626).abs() < 5e-5, "{value}");
    assert!(time > 0.0 && time < 5400.0, "{time}");
    assert!(v["dV"][0].as_f64().unwrap().abs() < value);
}

#[test]
fn the_maximum_is_given_for_a_run_of_any_length() {
    // 63 rad/s for 90 min (54145 periods) and the paper's rate for 1e9 s
    // (1e8 periods): a dense scan printed "-" past 1e4 periods.
    for (edit, name) in [
        (("rate = 0.63", "rate = 63.0"), "fast.toml"),
        (("duration = 5400.0", "duration = 1e9"), "long.toml"),
    ] {
        let path = scenario_file(name, edit);
        let path = path.to_str().unwrap();
        let v = json(&["eval", "--scenario", path, "--format", "json"]);
        assert!(v["max_abs_note"].is_null(), "{v}");
        for q in ["dV", "dS"] {
            for axis in 0..3 {
                let m = &v["max_abs"][q][axis];
                let at_end = v[q][axis].as_f64().unwrap().abs();
                // The maximum over [0, T] is at least the value at T, to
                // the rounding of the two evaluations (1e-12 relative).
                assert!(
                    m["value"].as_f64().unwrap() >= at_end * (1.0 - 1e-12),
                    "{q} {axis}: {m}"
                );
            }
        }
        // dV_x of the paper's bias is periodic: reached first within the
        // first turn, and said to repeat every turn (2π/ω).
        let m = &v["max_abs"]["dV"][0];
        let rate = if name == "fast.toml" { 63.0 } else { 0.63 };
        let period = std::f64::consts::TAU / rate;
        assert!(m["time"].as_f64().unwrap() < period, "{m}");
        // 1e-15 relative: 2π/ω in double-double, rounded once.
        let every = m["repeats_every"].as_f64().unwrap();
        assert!((every - period).abs() <= 1e-15 * period, "{m}");
        let (code, text, _) = rotmod(&["eval", "--scenario", path]);
        assert_eq!(code, 0);
        assert!(!text.contains("not computed"), "{text}");
        let row = text.lines().find(|l| l.starts_with("dV_x")).unwrap();
        assert!(row.contains(", again every "), "{text}");
    }
}

/// A fresh folder for this test's files.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `rotmod check` on hostile input (issue 9's table): each a non-zero exit
/// with a message, never a pass, a panic (exit 101) or a hang.
#[test]
fn check_rejects_hostile_input() {
    let dir = scratch("hostile");
    let claim = |line: &str| format!("```claim\n{line}\n```\n");
    let cases = [
        (
            "multiple.md",
            claim("int(D0x*cos(4294967297*w*T)) = D0x*sin(w*T)/w"),
            1,
            "multiple.md:2: FAILED: int(D0x*cos(4294967297*w*T)) = D0x*sin(w*T)/w: derived - claimed = -D0x*w^-1*sin(w*T) + 1/4294967297*D0x*w^-1*sin(4294967297*w*T)",
        ),
        (
            "exponent.md",
            claim("int(D0x*dphi^100000000) = D0x*dphi^100000000*T"),
            1,
            "exponent.md:2:14: FAILED: int(D0x*dphi^100000000) = D0x*dphi^100000000*T: cannot parse `int(D0x*dphi^100000000) = D0x*dphi^100000000*T` at column 14: the power 100000000 of `dphi` is past the limit of 1000000",
        ),
        (
            "pole.md",
            claim("int(T^-1) = 0"),
            1,
            "pole.md:2: FAILED: int(T^-1) = 0: `T^-1` is not integrable in closed form",
        ),
        (
            "nbsp.md",
            claim("int(D0x) = D0x\u{a0}*T"),
            1,
            "nbsp.md:2:15: FAILED: int(D0x) = D0x\u{a0}*T: cannot parse `int(D0x) = D0x\u{a0}*T` at column 15: unexpected non-ASCII character U+00A0",
        ),
        ("empty.md", String::new(), 1, "no claims found in "),
        (
            "prose.md",
            "# Title\n\nNo block.\n".into(),
            1,
            "no claims found in ",
        ),
        (
            "fence.md",
            "```clam\nint(D0x) = D0x*T\n```\n".into(),
            1,
            "(line 1 opens a block with ```clam: a mistyped ```claim?)",
        ),
    ];
    for (name, text, exit, message) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let (code, out, err) = rotmod(&["check", path.to_str().unwrap()]);
        assert_eq!(code, exit, "{name}: {out}{err}");
        let out = out.replace(&format!("{}/", dir.display()), "");
        assert!(out.contains(message), "{name}: {out}");
        if message.starts_with("no claims") {
            assert!(out.contains(&format!("no claims found in {name}")), "{out}");
            assert!(
                out.ends_with("0 claims checked in 1 file, 0 failed; 1 file without claims\n"),
                "{out}"
            );
        }
    }
    // An empty folder is no pass either.
    let empty = scratch("empty-folder");
    let (code, out, _) = rotmod(&["check", empty.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("it holds no Markdown (.md) file, sub-folders included"),
        "{out}"
    );
}

#[test]
fn verify_text_explains_its_symbols_and_counts_by_verdict() {
    let (code, out, _) = rotmod(&["verify"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("Symbols: D0x = Δ0x (bias),"), "{out}");
    for symbol in ["alpha_xz = α_xz", "w = ω", "dphi = Δφ"] {
        assert_eq!(out.matches(symbol).count(), 1, "{symbol}");
    }
    let (_, json, _) = rotmod(&["verify", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let differs = v
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["verdict"] == "differs")
        .count();
    let last = out.lines().last().unwrap();
    assert!(last.contains(&format!(", {differs} differ ")), "{last}");
}

/// Found by a hostile try of the schedules: each was exit 0 with a wrong
/// or silent answer, a hang, or a message printed twice.
#[test]
fn schedules_are_never_silently_ignored() {
    let scheme = "scenarios/schemes/four-stage-180.toml";
    let (code, _, err) = rotmod(&["reproduce", "--scenario", scheme, "--out", "target/never"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("for a schedule use `rotmod schemes --scenario`"),
        "{err}"
    );
    // Named by its file, not its title (a hostile try).
    assert!(
        err.starts_with("error: scenarios/schemes/four-stage-180.toml: [[platform.stage]]"),
        "{err}"
    );
    // simulate runs the schedule itself, and says so.
    let (code, out, err) = rotmod(&[
        "simulate",
        "--scenario",
        scheme,
        "--rate",
        "10",
        "--points",
        "3",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("measured orientation of the schedule"),
        "{out}"
    );
    // A continuous rotation's own matrices (tests/derive_cli.rs), not a
    // schedule ignored.
    let (code, out, err) = rotmod(&["derive", "--scenario", "scenarios/tactical-grade.toml"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("rate w = ") && !out.contains("schedule"),
        "{out}"
    );
    // A bad stage is said once.
    let dir = scratch("stage");
    let bad = std::fs::read_to_string(scheme)
        .unwrap()
        .replacen("axis = \"y\"", "axis = \"w\"", 1);
    let path = dir.join("bad.toml");
    std::fs::write(&path, bad).unwrap();
    let (code, _, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert_eq!(
        err.matches("must be \"x\", \"y\" or \"z\"").count(),
        1,
        "{err}"
    );
    // A run past the old scan's 1e4 periods is answered at once, its
    // maxima found from one period and the growth law (no '-').
    let long = std::fs::read_to_string("scenarios/tactical-grade.toml")
        .unwrap()
        .replacen("duration = 3600.0", "duration = 1.0e7", 1);
    let path = dir.join("long.toml");
    std::fs::write(&path, long).unwrap();
    let started = std::time::Instant::now();
    let (code, out, err) = rotmod(&["schemes", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let table = out.split("errors at T = ").last().unwrap();
    assert!(
        !table
            .lines()
            .skip(2)
            .any(|l| l.split_whitespace().any(|w| w == "-")),
        "{out}"
    );
    // Generous: the answer is a few seconds of closed forms, the hang was hours.
    assert!(started.elapsed().as_secs() < 120, "{:?}", started.elapsed());
}

#[test]
fn grouping_by_source_keeps_the_misresolution_terms() {
    // Before: `--group source` showed scale, non-orthogonality and bias
    // only, and the complete model's -(1 - cos dphi)·T... terms of M, which
    // hold no error parameter, were in no group (found by a hostile try).
    let (code, out, _) = rotmod(&["derive", "--group", "source", "--model", "complete"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("misresolution terms (no error parameter: A_P resolved through dphi)"),
        "{out}"
    );
    assert!(
        out.contains("    M[xx] = -1/2*(1 - cos(dphi))*T^2\n"),
        "{out}"
    );
    // The paper's model has no such term, and no such group.
    let (_, paper, _) = rotmod(&["derive", "--group", "source", "--model", "paper"]);
    assert!(!paper.contains("misresolution"), "{paper}");
}

#[test]
fn derive_refuses_periods_with_a_schedule() {
    // Before: `--periods any` was accepted and ignored (exit 0).
    let (code, _, err) = rotmod(&[
        "derive",
        "--scenario",
        "scenarios/schemes/four-stage-180.toml",
        "--periods",
        "any",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--periods"), "{err}");
}

#[test]
fn schemes_latex_opens_with_a_comment() {
    // Before: the first line was plain text, typeset when \input.
    let (code, out, _) = rotmod(&["schemes", "--format", "latex"]);
    assert_eq!(code, 0);
    assert!(out.starts_with("% rotmod schemes: "), "{}", &out[..80]);
}

#[test]
fn a_long_schedule_has_its_maximum() {
    // Before: 100 h of four-stage-180 was "not computed: the search grid
    // would span 16000 periods"; the maximum is now from one super-cycle.
    let dir = std::env::temp_dir().join(format!("rotmod-scan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string("scenarios/schemes/four-stage-180.toml")
        .unwrap()
        .replace("duration = 3600.0", "duration = 360000.0");
    assert!(text.contains("duration = 360000.0"));
    let path = dir.join("long.toml");
    std::fs::write(&path, text).unwrap();
    let (code, out, _) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(!out.contains("not computed"), "{out}");
    assert!(
        !out.lines()
            .any(|l| l.starts_with("dS_x") && l.ends_with('-')),
        "{out}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn angles_that_are_not_quarter_turns_run_or_are_refused_by_name() {
    // 45° steps: exact, with the atom cos(pi/4) in derive's output.
    let example = "scenarios/examples/indexing-8.toml";
    let (code, out, err) = rotmod(&["derive", "--scenario", example]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("cos(pi/4)"), "{out}");
    assert!(out.contains("8 cycles"), "{out}");
    let (code, out, err) = rotmod(&["eval", "--scenario", example, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["dV"][0].as_f64().unwrap().is_finite(), "{out}");
    // A quarter turn about x, then 45° about y: no return to I, exit 2.
    let dir = scratch("endless");
    let endless = std::fs::read_to_string(example).unwrap().replacen(
        "[[platform.stage]]",
        "[[platform.stage]]\naxis = \"x\"\nangle = 90.0\nduration = 10.0\ndwell_before = 0.0\ndwell_after = 0.0\n[[platform.stage]]",
        1,
    );
    let path = dir.join("endless.toml");
    std::fs::write(&path, endless).unwrap();
    // derive refuses it; eval gives its values at T by the quadrature,
    // with the refusal of the exact forms said (issue 20).
    let (code, _, err) = rotmod(&["derive", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("platform.stage: the cycle's net rotation does not return"),
        "{err}"
    );
    let (code, out, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(
            "the exact forms are refused (platform.stage: the cycle's net rotation does not return"
        ),
        "{out}"
    );
    // 0.1°: a field past M = 360, named by its key.
    let fine = std::fs::read_to_string(example)
        .unwrap()
        .replace("angle = 45.0", "angle = 0.1");
    let path = dir.join("fine.toml");
    std::fs::write(&path, fine).unwrap();
    let (code, _, err) = rotmod(&["derive", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("platform.stage[0].angle = 0.1"), "{err}");
    let (code, out, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("the exact forms are refused (platform.stage[0].angle = 0.1"),
        "{out}"
    );
}

#[test]
fn a_static_run_of_1e12_seconds_is_a_number() {
    // ω = 0 and T^k past f64 in the series' higher terms made 0·inf = NaN
    // and a false overflow refusal past 7e11 s (a hostile try): a positive
    // power of an exact 0 is 0.
    let dir = scratch("static12");
    let text = std::fs::read_to_string("scenarios/tactical-grade.toml").unwrap();
    let text = text
        .replacen("rate = 0.6283185307179586 ", "rate = 0.0 ", 1)
        .replacen("duration = 3600.0", "duration = 1e12", 1);
    assert!(
        text.contains("rate = 0.0 ") && text.contains("duration = 1e12"),
        "{text}"
    );
    let path = dir.join("static.toml");
    std::fs::write(&path, text).unwrap();
    let v = rotmod_json("eval", &path);
    let dv = v["dV"][1].as_f64().unwrap();
    let ds = v["dS"][1].as_f64().unwrap();
    // Static: dS = dV·T/2 exactly in the model (a constant error), to the
    // rounding of two evaluations, 1e-12.
    assert!(
        (ds - dv * 1e12 / 2.0).abs() <= 1e-12 * ds.abs(),
        "{dv} {ds}"
    );
}

#[test]
fn a_phase_past_1e21_rad_is_warned_of() {
    // Double-double resolves ωT to about |ωT|·1e-31 rad: past 1e21 rad the
    // periodic parts carry more than 1e-10 rad, and eval says so.
    for (duration, warned) in [("1e17", false), ("1e22", true)] {
        let path = scenario_file(
            &format!("phase{duration}.toml"),
            ("duration = 5400.0", &format!("duration = {duration}")),
        );
        let (code, _, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(
            err.contains("the phase at T, w*T = "),
            warned,
            "{duration}: {err}"
        );
    }
}

/// Past a resolution of 0.1 rad (ωT = 1e30 rad) the phase is refused,
/// naming run.duration and the rate: at T = 1e33 s eval printed
/// dV = [0, 0, 0] (mpmath: dV_x = −0.0556) with only a warning.
#[test]
fn a_phase_resolved_worse_than_a_tenth_of_a_radian_is_refused() {
    for (duration, refused) in [("1e29", false), ("1e33", true)] {
        let path = scenario_file(
            &format!("unresolved{duration}.toml"),
            ("duration = 5400.0", &format!("duration = {duration}")),
        );
        let (code, out, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
        assert_eq!(code, if refused { 2 } else { 0 }, "{duration}: {out}{err}");
        if refused {
            assert!(out.is_empty(), "{out}");
            assert!(
                err.contains(&format!(
                    "run.duration = {duration} s at platform.rate = 0.63 rad/s: the phase at T, w*T = 6.300e32 rad, is resolved to about 6.3e1 rad",
                )) && err.contains("shorten run.duration or lower the rate to w*T <= 1e30 rad"),
                "{err}"
            );
        }
    }
}

/// `reproduce` simulates the whole run for Fig. 3: a long T is refused at
/// once, naming the flag that lifts the limit (it was 301 s at 1e6 s, and
/// killed at 1e9 s), while the paper's run is well within it.
#[test]
fn reproduce_refuses_a_run_too_long_to_simulate() {
    let paper = include_str!("../scenarios/tactical-grade.toml");
    let dir = std::env::temp_dir().join(format!("rotmod-long-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for duration in ["1.0e6", "1.0e9"] {
        let scenario = dir.join(format!("long-{duration}.toml"));
        std::fs::write(
            &scenario,
            paper.replace("duration = 3600.0", &format!("duration = {duration}")),
        )
        .unwrap();
        let started = std::time::Instant::now();
        let (code, _, err) = rotmod(&[
            "reproduce",
            "--scenario",
            scenario.to_str().unwrap(),
            "--out",
            dir.join("out").to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{err}");
        // A refusal, not the work: well under a second in a debug build.
        assert!(started.elapsed().as_secs_f64() < 10.0, "{err}");
        assert!(
            err.contains(&format!(
                "run.duration = {} s: reproduce: ",
                duration.parse::<f64>().unwrap()
            )),
            "{err}"
        );
        assert!(
            err.contains("samples to simulate for Fig. 3 (limit 1.1e9)"),
            "{err}"
        );
        assert!(err.contains("pass --force to run it anyway"), "{err}");
        assert!(!dir.join("out").exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
    let paper =
        rotmod::output::reports::reproduce_work::Work::of(&rotmod::Scenario::paper_experiment());
    assert_eq!(paper.over_limit(), None);
    // The limits are 100 times the paper's run, to 2 %.
    let ratio =
        rotmod::output::reports::reproduce_work::MAX_SIMULATED_SAMPLES / paper.simulated_samples;
    assert!((ratio / 100.0 - 1.0).abs() < 0.02, "{ratio}");
    let ratio =
        rotmod::output::reports::reproduce_work::MAX_CLOSED_EVALUATIONS / paper.closed_evaluations;
    assert!((ratio / 100.0 - 1.0).abs() < 0.02, "{ratio}");
}

/// Every command, its stdout on a full disk: exit 3 (the documented code of
/// a failed write), the error on stderr. `simulate` exited 2, as for bad
/// input; a Monte-Carlo and a reproduce too, whose summary goes to stdout.
#[test]
fn every_command_on_a_full_disk_exits_3() {
    let paper = "scenarios/paper-stim300.toml";
    let folder = std::env::temp_dir().join(format!("rotmod-full-{}", std::process::id()));
    let out_folder = folder.to_str().unwrap().to_string();
    let commands: Vec<Vec<&str>> = vec![
        vec!["derive"],
        vec!["derive", "--noise"],
        vec!["eval", "--scenario", paper],
        vec!["verify"],
        vec!["verify", "--numeric"],
        vec!["simulate", "--scenario", paper, "--rate", "10"],
        vec![
            "simulate",
            "--scenario",
            "scenarios/slow-rotation.toml",
            "--rate",
            "1",
            "--runs",
            "2",
        ],
        vec!["schemes"],
        vec!["check", "derivations"],
        vec!["export", "--format", "sympy"],
        vec!["reproduce", "--out", &out_folder],
    ];
    for args in commands {
        let full = std::fs::File::create("/dev/full").expect("Linux has /dev/full");
        let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(full)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(3), "{args:?}: {err}");
        assert!(
            err.contains("error: cannot write to stdout: No space left"),
            "{args:?}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&folder);
}

/// ω = 1e300 rad/s overflows the noise covariance whatever the noise's
/// size (its drive is scaled to 1): the advice was "reduce
/// noise.velocity_random_walk", which cannot help; it names the rate.
#[test]
fn an_overflow_of_the_rotation_is_not_blamed_on_the_noise() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/slow-rotation.toml"),
    )
    .unwrap();
    let (head, tail) = text.split_once("rate = 0.01").expect("the scenario's rate");
    let fast = format!("{head}rate = 1e300{tail}");
    let path = std::env::temp_dir().join(format!("rotmod-fast-{}.toml", std::process::id()));
    std::fs::write(&path, fast).unwrap();
    let (code, _, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 2, "{err}");
    // Since the evaluation facade checks the values at T before the noise
    // covariance, the non-finite check answers first; either way the cause
    // named is the rate, and the noise is not blamed.
    assert!(
        err.contains("platform.rate")
            && err.contains("1e300")
            && !err.contains("reduce noise")
            && !err.contains("velocity_random_walk"),
        "{err}"
    );
}

/// `verify --numeric --periods N` summed the quadrature's weights period
/// by period: 84 s at 1e6, unbounded at 1e12. The sum is in closed form
/// now; 1e10 periods (the most it takes: past them the tolerance is past
/// 1e-6 relative, tests/numeric.rs) must finish well within 60 s (it takes
/// well under a second), and within the tolerance the command states.
#[test]
fn verify_numeric_is_bounded_in_the_number_of_periods() {
    // stdout to a file: an unread pipe (the JSON is ~150 kB) would block
    // the child and fake a hang.
    let path = std::env::temp_dir().join(format!("rotmod-verify-{}.json", std::process::id()));
    let file = std::fs::File::create(&path).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args([
            "verify",
            "--numeric",
            "--periods",
            "1e10",
            "--format",
            "json",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(file)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > std::time::Duration::from_secs(60) {
            child.kill().unwrap();
            panic!("verify --numeric --periods 1e10 still running after 60 s");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(0));
    let json = std::fs::read(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    let v: serde_json::Value = serde_json::from_slice(&json).unwrap();
    let (worst, tolerance) = (
        v["worst"].as_f64().unwrap(),
        v["tolerance"].as_f64().unwrap(),
    );
    assert!(worst <= tolerance, "{worst} > {tolerance}");
}
