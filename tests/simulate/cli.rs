//! `rotmod simulate` as a user runs it: where a run ends, the rows it
//! prints, what it says about itself and its work, and how it fails.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A scenario file in a temporary folder of this test process.
fn scenario_file(name: &str, rate: f64, duration: f64, noise: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let text = format!(
        "name = 'short run'\n[platform]\nrate = {rate}\nangle_error = 0.002\n\
         [accelerometers]\nbias = [0.023, -0.004, 0.013]\nscale = [3e-4, -2e-4, 5e-4]\n\
         nonorthogonality = {{ xy = 1e-4, xz = -2e-4, yx = 3e-4, yz = 1e-4, zx = 2e-4, zy = -1e-4 }}\n\
         [motion]\nacceleration = [0.3, 9.81, -0.2]\n[run]\nduration = {duration}\n{noise}"
    );
    std::fs::write(&path, text).unwrap();
    path
}

const NOISE: &str = "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 5e-4\ncorrelation_time = 30.0\nbias_random_walk = 0.0\nseed = 11\n";

/// `rotmod simulate --scenario PATH ARGS…` run in `dir`: (exit code, stdout, stderr).
fn simulate_in(dir: &Path, path: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .arg("simulate")
        .arg("--scenario")
        .arg(path)
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the rotmod binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn simulate(path: &Path, args: &[&str]) -> (i32, String, String) {
    simulate_in(Path::new(env!("CARGO_MANIFEST_DIR")), path, args)
}

/// The data rows of a CSV: neither `#` comments nor the column names.
fn data(csv: &str) -> Vec<Vec<f64>> {
    csv.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("t,") && !l.starts_with("quantity"))
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

#[test]
fn the_last_row_is_at_t() {
    // Before: T = 2.5 s at 1 Hz ended at t = 3, the paper's run at
    // 0.001 Hz at t = 5000, and at 1e-9 Hz printed t = 0 alone, all exit 0.
    let path = scenario_file("t25.toml", 0.63, 2.5, "");
    let (code, out, err) = simulate(&path, &["--rate", "1"]);
    assert_eq!(code, 0, "{err}");
    let times: Vec<f64> = data(&out).iter().map(|r| r[0]).collect();
    assert_eq!(times, [0.0, 1.0, 2.0, 2.5]);
    // 10 samples per period: a warning that says by how much.
    assert!(err.contains("warning: 9.973 samples per period"), "{err}");
    assert!(err.contains("by 3.33% in dV and 6.55% in dS"), "{err}");
    let paper = Path::new("scenarios/paper-stim300.toml");
    let (code, out, err) = simulate(paper, &["--rate", "0.001"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(data(&out).last().unwrap()[0], 5400.0);
    assert!(err.contains("the rotation is aliased"), "{err}");
    let (code, out, err) = simulate(paper, &["--rate", "1e-9"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(err.contains("--rate 0.000000001 with scenarios/paper-stim300.toml: sample rate 0.000000001 Hz: the step 1/rate = 999999999.9999999 s is longer than the run (T = 5400 s), no step fits"), "{err}");
    // A negative rate is a value to validate, not an unknown flag.
    let (code, _, err) = simulate(&path, &["--rate", "-1"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("sample rate -1 Hz: must be a positive finite number"),
        "{err}"
    );
    // Fine sampling draws no warning.
    let (_, _, err) = simulate(&path, &["--rate", "100"]);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn exactly_the_points_asked_for_or_an_error() {
    // Before: 7 points gave 9 rows, 200 gave 201; 0 or 1 point went through.
    let path = scenario_file("points.toml", 0.63, 20.0, "");
    for (points, rows) in [("7", 7), ("200", 200), ("2", 2)] {
        let (code, out, _) = simulate(&path, &["--rate", "100", "--points", points]);
        assert_eq!(code, 0);
        let data = data(&out);
        assert_eq!(data.len(), rows, "--points {points}");
        assert_eq!((data[0][0], data[rows - 1][0]), (0.0, 20.0));
    }
    let (code, _, err) = simulate(&path, &["--rate", "100", "--points", "1"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--points 1: points = 1: at least 2 are needed"),
        "{err}"
    );
    let (code, _, err) = simulate(&path, &["--rate", "1", "--points", "22"]);
    assert_eq!(code, 2);
    assert!(
        err.contains(
            "points = 22, but the run has only 21 samples at 1 Hz; lower --points or raise --rate"
        ),
        "{err}"
    );
    // Without --points: 200, or every sample of a shorter run.
    let (code, out, _) = simulate(&path, &["--rate", "1"]);
    assert_eq!((code, data(&out).len()), (0, 21));
}

#[test]
fn the_series_is_streamed_not_kept() {
    // 200 000 rows under a 30 MB address-space limit. Before, the series
    // (11 MB) and the whole output as one String (22 MB, grown by
    // doubling) were kept: it aborted below 40 MB. Streamed, it runs in 8.
    if Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 1")
        .status()
        .is_err()
    {
        eprintln!("no sh: skipped");
        return;
    }
    let path = scenario_file("stream.toml", 0.63, 200.0, "");
    let script = format!(
        "ulimit -v 30000 && exec '{}' simulate --scenario '{}' --points 200000",
        env!("CARGO_BIN_EXE_rotmod"),
        path.display()
    );
    let out = Command::new("sh")
        .arg("-c")
        .arg(script)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let rows = out
        .stdout
        .split(|b| *b == b'\n')
        .filter(|l| l.first().is_some_and(u8::is_ascii_digit));
    assert_eq!(rows.count(), 200_000);
}

#[test]
fn the_work_is_estimated_and_refused_over_an_hour() {
    // Before: nothing said, and a run of days started.
    let path = scenario_file("work.toml", 0.63, 10.0, NOISE);
    let (code, _, err) = simulate(&path, &["--rate", "100"]);
    assert_eq!(code, 0);
    assert!(err.contains("simulate: 1001 samples, estimated "), "{err}");
    assert!(
        err.contains(" ns per sample, timed on the whole run)"),
        "{err}"
    );
    let (code, _, err) = simulate(&path, &["--rate", "100", "--runs", "3"]);
    assert_eq!(code, 0);
    // The runs share rayon's threads: as many as the cores, at most 3.
    assert!(
        err.contains("1001 samples × 3 runs = 3.003e3 samples on ") && err.contains(", estimated"),
        "{err}"
    );
    // 1e13 samples: days, refused, and the message says how to force it.
    let (code, out, err) = simulate(&path, &["--rate", "1e12"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(
        err.contains("error: simulate: 10000000000001 samples, estimated "),
        "{err}"
    );
    assert!(
        err.contains("over the limit of an hour; pass --force to run it anyway"),
        "{err}"
    );
    let (code, _, err) = simulate(&path, &["--rate", "100", "--runs", "1000000000000"]);
    assert_eq!(code, 2);
    assert!(err.contains("or lower --rate or --runs"), "{err}");
    // --force lifts the limit only.
    let (code, _, _) = simulate(&path, &["--rate", "100", "--force"]);
    assert_eq!(code, 0);
}

#[test]
fn progress_shows_on_a_terminal_only() {
    let path = scenario_file("progress.toml", 0.63, 10.0, "");
    // stderr a pipe: no bar.
    let (_, _, err) = simulate(&path, &["--rate", "1000"]);
    assert!(!err.contains("% of"), "{err}");
    // stderr a terminal, through script(1) where it is installed.
    let command = format!(
        "'{}' simulate --scenario '{}' --rate 1000 > /dev/null",
        env!("CARGO_BIN_EXE_rotmod"),
        path.display()
    );
    let Ok(out) = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .stdin(Stdio::null())
        .output()
    else {
        eprintln!("no script(1): the terminal case is not checked");
        return;
    };
    let terminal = String::from_utf8_lossy(&out.stdout);
    assert!(terminal.contains("% of 10,001 samples"), "{terminal}");
    // A Monte-Carlo's runs advance one bar from their threads.
    let noisy = scenario_file("progress-mc.toml", 0.63, 10.0, NOISE);
    let command = format!(
        "'{}' simulate --scenario '{}' --rate 1000 --runs 4 > /dev/null",
        env!("CARGO_BIN_EXE_rotmod"),
        noisy.display()
    );
    let out = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let terminal = String::from_utf8_lossy(&out.stdout);
    assert!(terminal.contains("% of 40,004 samples"), "{terminal}");
}

#[test]
fn a_monte_carlo_needs_a_run_and_one_run_has_no_spread() {
    // Before: --runs 0 printed NaN, --runs 1 a spread of 0, exit 0.
    let path = scenario_file("runs.toml", 0.63, 10.0, NOISE);
    let (code, out, err) = simulate(&path, &["--rate", "100", "--runs", "0"]);
    assert_eq!((code, out.as_str()), (2, ""));
    assert!(
        err.contains("--runs 0: a Monte-Carlo needs at least 1 run"),
        "{err}"
    );
    let (code, out, err) = simulate(&path, &["--rate", "100", "--runs", "1"]);
    assert_eq!(code, 0);
    assert!(
        err.contains("note: 1 run has no spread: sd is left empty"),
        "{err}"
    );
    let lines: Vec<&str> = out.lines().filter(|l| l.starts_with("d")).collect();
    assert_eq!(lines.len(), 2);
    assert!(lines.iter().all(|l| l.ends_with(",,,")), "{out}");
    let (code, out, err) = simulate(&path, &["--rate", "100", "--runs", "1", "--format", "json"]);
    assert_eq!(code, 0);
    assert!(err.contains("sd is null"), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["dV_sd"].is_null() && v["dS_sd"].is_null(), "{v}");
    assert_eq!(v["dV_mean"].as_array().unwrap().len(), 3);
    // Two runs have a spread.
    let (_, out, _) = simulate(&path, &["--rate", "100", "--runs", "2", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["dV_sd"][0].as_f64().unwrap() > 0.0, "{v}");
}

#[test]
fn the_csv_says_what_it_is() {
    // Before: a bare header line `t,dV_x,…`.
    let path = scenario_file("described.toml", 0.63, 2.5, NOISE);
    let dir = path.parent().unwrap();
    let (code, out, _) = simulate_in(
        dir,
        Path::new("described.toml"),
        &["--rate", "2", "--points", "3"],
    );
    assert_eq!(code, 0);
    let head: Vec<&str> = out
        .lines()
        .take_while(|l| l.starts_with('#') || l.starts_with("t,"))
        .collect();
    assert_eq!(data(&out).len(), 3);
    insta::assert_snapshot!(head.join("\n"), @r"
    # rotmod simulate
    # scenario: short run (file described.toml)
    # model: complete (C~(I + K1 + K2)C·A_P + C~·K0 - A_P: also the misresolution of the true acceleration by dphi)
    # dphi: exact (the simulation resolves with the measured angle w·t + dphi, eq. (14))
    # sample rate: 2 Hz (step 0.5 s; 6 samples from t = 0 to T = 2.5 s; trapezoidal rule)
    # points: 3 (rows at the samples nearest to t = T·j/2, j = 0..2, not interpolated; t = 0 and T exact)
    # noise: on (velocity random walk 0.07 m/s/sqrt(h), bias instability 0.0005 m/s^2, correlation time 30 s, bias random walk 0 m/s^2.5)
    # seed: 11 (run k has the seed + k, k from 0)
    # runs: 1
    # units: t in s, dV in m/s, dS in m (instrument frame P)
    # warning: 19.947 samples per period of the rotation (w = 0.63 rad/s, step h = 0.5 s), fewer than 20: the trapezoidal rule shrinks the terms oscillating at w by 0.83% in dV and 1.65% in dS (1 - x·cot x with x = wh/2, about (wh)^2/12 and (wh)^2/6); those at 2w (scale factor, non-orthogonality) by 3.33% in dV and 6.55% in dS
    t,dV_x,dV_y,dV_z,dS_x,dS_y,dS_z
    ");
}

#[test]
fn the_json_says_what_it_is() {
    let path = scenario_file("described.json.toml", 0.0, 4.0, "");
    let (code, out, _) = simulate(
        &path,
        &["--rate", "1", "--model", "paper", "--format", "json"],
    );
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["scenario"]["name"], "short run");
    assert_eq!(v["scenario"]["file"], path.display().to_string());
    assert_eq!(v["model"], "paper");
    assert_eq!(v["dphi"], "exact");
    assert_eq!(v["sample_rate_hz"], 1.0);
    assert_eq!(v["points"], 5);
    assert!(v["noise"].is_null() && v["seed"].is_null());
    assert_eq!(v["runs"], 1);
    assert_eq!(v["units"]["dS"], "m");
    assert_eq!(v["columns"][4], "dS_x");
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[4][0], 4.0);
}

/// Run k's seed is the seed + k: past u64 it is an error, exit 2 naming
/// noise.seed and its value, not a silent wrap onto run k − 2⁶⁴'s noise.
/// A TOML integer is at most 2⁶³ − 1, so the runs make up the rest.
#[test]
fn a_seed_past_u64_is_an_error() {
    let noise = NOISE.replace("seed = 11", "seed = 9223372036854775807");
    let path = scenario_file("seed.toml", 0.63, 10.0, &noise);
    let runs = "9223372036854775810"; // 2⁶³ + 2: the last run's seed is 2⁶⁴
    let (code, out, err) = simulate(&path, &["--rate", "100", "--runs", runs, "--force"]);
    assert_eq!((code, out.as_str()), (2, ""), "{err}");
    assert!(
        err.contains("seed.toml: noise.seed = 9223372036854775807: run 9223372036854775809 has the seed 9223372036854775807 + 9223372036854775809, past the largest u64 (18446744073709551615); noise.seed must be at most 9223372036854775806 for 9223372036854775810 runs; or lower --runs"),
        "{err}"
    );
}

/// A schedule of `stages` half-turns about y (with the noise given).
fn stages_file(name: &str, stages: usize, noise: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let stage =
        "[[platform.stage]]\naxis=\"y\"\nangle=180\nduration=3\ndwell_before=0\ndwell_after=1\n";
    let text = format!(
        "name = 'many stages'\n[platform]\nangle_error = 0.0\n{}\
         [accelerometers]\nbias = [0.023, 0.0, 0.013]\nscale = [0.0, 0.0, 0.0]\n\
         nonorthogonality = {{ xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n\
         [motion]\nacceleration = [0.0, 9.81, 0.0]\n[run]\nduration = 600.0\n{noise}",
        stage.repeat(stages)
    );
    std::fs::write(&path, text).unwrap();
    path
}

/// `simulate` refused 129 stages for the exact derivation's memory, which
/// it does not use; its own limit is its estimated work, the set-up of
/// each run included (a run builds the schedule's segments), with --force.
#[test]
fn simulate_takes_any_number_of_stages_within_its_own_work_limit() {
    let many = stages_file(
        "stages-129.toml",
        rotmod::model::schedule::MAX_STAGES + 1,
        "",
    );
    let (code, out, err) = simulate(&many, &["--rate", "10", "--points", "3"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(data(&out).last().map(|row| row[0]), Some(600.0), "{out}");
    // The exact derivation still refuses them; eval gives the values at T
    // by the quadrature instead (tests/schedule_numeric.rs has 720 stages).
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", many.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("129 stages, more than the 128 the exact derivation takes")
            && out.contains("by the double-double schedule quadrature"),
        "{out}"
    );
    // 12 000 stages (about the most a 1 MiB scenario file holds at this
    // spelling) and 4e8 runs of 7 samples: the samples are nothing, the
    // set-up of every run is the work (1 ms or more each, timed here: 2e5 s
    // on two threads at the least): refused past the hour, naming --force,
    // before anything runs. (4e6 runs were estimated at 51 min on a fast
    // machine, under the limit: the test then ran for 51 min.)
    let huge = stages_file("stages-12000.toml", 12_000, NOISE);
    let (code, out, err) = simulate(&huge, &["--rate", "0.01", "--runs", "400000000"]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains("set-up per run") && err.contains("over the limit of an hour; pass --force"),
        "{err}"
    );
}
