//! The `[navigation]` table of a scenario file (issue 19): its defaults,
//! and each bad value reported at file:line:column with its key and value.

use rotmod::Scenario;
use rotmod::model::navigation::{Navigation, Vertical};

fn with(table: &str) -> String {
    format!(
        "{}{table}",
        rotmod::model::scenario::PAPER_EXPERIMENT.replace("rate = 0.63", "rate = 0.0")
    )
}

fn error(table: &str) -> String {
    Scenario::parse(&with(table), "nav.toml")
        .unwrap_err()
        .to_string()
}

/// The 1-based line of the first line of `table` appended to the paper's file.
fn first_line() -> usize {
    rotmod::model::scenario::PAPER_EXPERIMENT.lines().count() + 1
}

#[test]
fn without_the_table_there_is_no_navigation() {
    assert_eq!(Scenario::paper_experiment().navigation, None);
}

#[test]
fn the_table_reads_its_keys_and_defaults_the_rest() {
    let s = Scenario::parse(&with("[navigation]\nlatitude = 50.45\n"), "nav.toml").unwrap();
    assert_eq!(
        s.navigation,
        Some(Navigation {
            latitude: Some(50.45),
            ..Navigation::default()
        })
    );
    let d = Navigation::default();
    assert_eq!(
        (
            d.schuler,
            d.vertical,
            d.earth_rate,
            d.earth_radius,
            d.gravity
        ),
        (true, Vertical::Held, 7.292115e-5, 6_371_000.0, 9.80665)
    );
    let s = Scenario::parse(
        // Every key read (an Earth rate needs a latitude to act on).
        &with("[navigation]\nschuler = false\nlatitude = 10.0\nvertical = \"open\"\nearth_rate = 7e-5\nearth_radius = 6.4e6\ngravity = 9.8\n"),
        "nav.toml",
    )
    .unwrap();
    assert_eq!(
        s.navigation,
        Some(Navigation {
            schuler: false,
            latitude: Some(10.0),
            vertical: Vertical::Open,
            earth_rate: 7e-5,
            earth_radius: 6.4e6,
            gravity: 9.8,
        })
    );
}

#[test]
fn each_bad_value_exits_with_its_place_key_and_value() {
    let n = first_line() + 1;
    let cases = [
        (
            "latitude = 91",
            12,
            "`navigation.latitude` = 91: must be a finite number of degrees in [-90, 90] in [navigation]: `latitude = 91`",
        ),
        (
            "schuler = \"on\"",
            11,
            "`navigation.schuler` = \"on\": must be true or false in [navigation]: `schuler = \"on\"`",
        ),
        (
            "vertical = \"free\"",
            12,
            "`navigation.vertical` = \"free\": must be \"held\" (an aided vertical) or \"open\" in [navigation]: `vertical = \"free\"`",
        ),
        (
            "earth_radius = -1.0",
            16,
            "`navigation.earth_radius` = -1.0: must be a positive finite number of m in [navigation]: `earth_radius = -1.0`",
        ),
        (
            "gravity = 0",
            11,
            "`navigation.gravity` = 0: must be a positive finite number of m/s² in [navigation]: `gravity = 0`",
        ),
        (
            "earth_rate = nan",
            14,
            "`navigation.earth_rate` = nan: must be a positive finite number of rad/s in [navigation]: `earth_rate = nan`",
        ),
    ];
    for (line, column, message) in cases {
        assert_eq!(
            error(&format!("[navigation]\n{line}\n")),
            format!("nav.toml:{n}:{column}: {message}"),
            "{line}"
        );
    }
    // An unknown key, as serde reports one.
    assert!(
        error("[navigation]\naltitude = 3\n")
            .starts_with(&format!("nav.toml:{n}:1: unknown field `altitude`")),
        "{}",
        error("[navigation]\naltitude = 3\n")
    );
}

#[test]
fn the_paper_models_angle_error_is_refused_with_navigation() {
    let text = with("[navigation]\n").replace("angle_error = 0.0", "angle_error = 0.001");
    let e = Scenario::parse(&text, "nav.toml").unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "nav.toml:{}:1: `platform.angle_error` = 0.001: must be 0 with [navigation]: the navigation loop is modelled for the gyros on the block, whose attitude comes from the gyros, not an angle sensor (the paper model's dphi)",
            first_line()
        )
    );
    // Without the table the same angle error is the paper's model.
    let text = with("").replace("angle_error = 0.0", "angle_error = 0.001");
    assert!(Scenario::parse(&text, "nav.toml").is_ok());
}

#[test]
fn a_scenario_built_in_code_is_checked_too() {
    let mut s = Scenario::paper_experiment();
    s.navigation = Some(Navigation {
        latitude: Some(-95.0),
        ..Navigation::default()
    });
    assert_eq!(
        s.validate().unwrap_err().to_string(),
        "key `navigation.latitude` = -95: must be a finite number of degrees in [-90, 90]"
    );
    s.navigation = Some(Navigation::default());
    s.angle_error = 1e-3;
    assert!(
        s.validate()
            .unwrap_err()
            .to_string()
            .starts_with("key `platform.angle_error` = 0.001: must be 0 with [navigation]")
    );
}

/// A scenario file with `table` appended, in a fresh folder.
fn file_with(table: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-nav-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, with(table)).unwrap();
    path
}

#[test]
fn the_command_line_exits_2_on_a_bad_value_and_evaluates_a_good_table() {
    let bad = file_with("[navigation]\nvertical = \"up\"\n", "bad.toml");
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    let want = format!(
        "bad.toml:{}:12: `navigation.vertical` = \"up\": must be \"held\" (an aided vertical) or \"open\"",
        first_line() + 1
    );
    assert!(err.contains(&want), "{err}");
    let good = file_with("[navigation]\nlatitude = 50.45\n", "good.toml");
    let path = good.to_str().unwrap();
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", path]);
    assert_eq!(code, 0, "{err}");
    for line in ["  psi ", "  phi = psi - dtheta ", "  dV ", "  dS "] {
        assert!(out.contains(line), "{line} in {out}");
    }
    // The maxima over [0, T] with their times (issue 19; before, a warning
    // that they were not computed).
    assert!(
        out.contains("  max |dS| ") && out.contains("    at t "),
        "{out}"
    );
    assert!(!err.contains("warning:"), "{err}");
    // The commands that integrate open loop refuse the table (simulate
    // runs the nonlinear navigation: tests/navigation_simulate.rs).
    for args in [
        vec!["schemes", "--scenario", path],
        vec!["derive", "--scenario", path],
        vec![
            "reproduce",
            "--scenario",
            path,
            "--out",
            "/nonexistent/nav19",
        ],
    ] {
        let (code, _, err) = crate::cli::rotmod(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(
            err.contains("does not model the navigation loop"),
            "{args:?}: {err}"
        );
    }
}
