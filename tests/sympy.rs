//! `rotmod export --format sympy`: the exported script re-checks the
//! derivation, the verdicts, the per-cycle forms of the shipped schemes and
//! the gyro channel's per-parameter forms in SymPy, and catches a wrong
//! derived entry, a wrong difference, a wrong per-cycle entry and two gyro
//! forms of flipped sign planted in its data, all else passing (one run of
//! the script, about 60 s of CPU). Skipped, with a notice, when `python3` cannot
//! import sympy, and failed under `CI=true`.

use std::path::{Path, PathBuf};
use std::process::Command;

use rotmod::output::reports::sympy::{DATA_PREFIX, DATA_SUFFIX, script_with_data};
use serde_json::Value;

use crate::cli::rotmod;
use crate::tools::available;

fn sympy_available() -> bool {
    available(
        "python3",
        &["-c", "import sympy"],
        "the SymPy re-check (python3 with sympy: pip install sympy)",
    )
}

/// The number that follows `before` in `text`.
fn number_after(text: &str, before: &str) -> usize {
    let at = text
        .find(before)
        .unwrap_or_else(|| panic!("README.md: no `{before}` in {text}"));
    let digits: String = text[at + before.len()..]
        .chars()
        .take_while(char::is_ascii_digit)
        .collect();
    digits
        .parse()
        .unwrap_or_else(|_| panic!("README.md: no number after `{before}`"))
}

/// What the README says of the script: (shipped schemes with a schedule,
/// examples, checks, checks of the schemes, checks of the gyro channel,
/// checks of the navigation forms).
fn readme_script_counts() -> [usize; 6] {
    let readme = include_str!("../README.md");
    let line = (readme.lines())
        .find(|l| l.starts_with("- `rotmod export --format sympy"))
        .expect("the README's line on export --format sympy");
    [
        number_after(line, "for each of the "),
        number_after(line, " shipped schemes with a schedule and the "),
        number_after(line, "compared ("),
        number_after(line, " checks, "),
        number_after(line, " of them the schemes', "),
        number_after(line, " the gyro channel's, "),
    ]
}

#[test]
fn the_readme_quotes_the_scripts_scheme_counts() {
    let [
        shipped,
        examples,
        _,
        scheme_checks,
        gyro_checks,
        navigation_checks,
    ] = readme_script_counts();
    let fix = "update the README's line on `rotmod export --format sympy`";
    assert_eq!(
        shipped,
        rotmod::output::reports::sympy::exported_schedules()
            - rotmod::output::reports::sympy::exported_examples(),
        "{fix}"
    );
    assert_eq!(
        examples,
        rotmod::output::reports::sympy::exported_examples(),
        "{fix}"
    );
    assert_eq!(
        scheme_checks,
        rotmod::output::reports::sympy::exported_schedules()
            * rotmod::output::reports::sympy::EXPORTED_SCHEDULE_CHECKS,
        "{fix}"
    );
    assert_eq!(
        gyro_checks,
        rotmod::output::reports::sympy_gyro::exported_gyro_checks(
            rotmod::output::reports::sympy::exported_schedules()
        ),
        "{fix}"
    );
    assert_eq!(
        navigation_checks,
        rotmod::output::reports::sympy_navigation::exported_navigation_checks(),
        "{fix}"
    );
}

fn exported(name: &str) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("rotmod-sympy-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let (code, _, err) = rotmod(&[
        "export",
        "--format",
        "sympy",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let script = std::fs::read_to_string(&path).unwrap();
    (path, script)
}

/// Runs the script: exit code, failure lines, (passed, failed).
fn run(path: &Path) -> (i32, Vec<String>, (usize, usize)) {
    let out = Command::new("python3").arg(path).output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let last = stdout.lines().last().unwrap_or_default().to_string();
    let counts = last
        .strip_suffix(" failed")
        .and_then(|s| s.split_once(" passed, "))
        .and_then(|(p, f)| Some((p.parse().ok()?, f.parse().ok()?)))
        .unwrap_or_else(|| {
            panic!(
                "no `N passed, M failed` line:\n{stdout}\n{}",
                String::from_utf8_lossy(&out.stderr)
            )
        });
    let failures = stdout
        .lines()
        .filter(|l| l.starts_with("FAIL "))
        .map(String::from)
        .collect();
    (out.status.code().unwrap_or(-1), failures, counts)
}

#[test]
fn exported_script_catches_planted_errors() {
    if !sympy_available() {
        return;
    }
    let (path, script) = exported("planted.py");
    let line = script
        .lines()
        .find(|l| l.starts_with(DATA_PREFIX))
        .expect("the script has a data line");
    let json = &line[DATA_PREFIX.len()..line.len() - DATA_SUFFIX.len()];
    let mut data: Value = serde_json::from_str(json).unwrap();
    assert_eq!(script_with_data(&data), script, "the data line round-trips");
    // A wrong derived entry: dV.M[yy] at any T, exact, the paper's model.
    let derivation = data["derivations"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|d| {
            let v = &d["variant"];
            v["model"] == "paper"
                && v["angle"] == "exact"
                && v["periods"] == "any"
                && v["convention"]
                    .as_object()
                    .unwrap()
                    .values()
                    .all(|b| b == false)
        })
        .unwrap();
    let entry = &mut derivation["dV"]["multiplicative"][1][1];
    *entry = format!("{} + D1y*T^2", entry.as_str().unwrap()).into();
    // A wrong difference: (24) K0^P[x], whose derived - printed is not 0.
    let claim = data["claims"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|c| c["equation"] == "24" && c["entry"] == "K0^P[x]")
        .unwrap();
    let difference = claim["difference"].as_str().expect("(24) K0^P[x] differs");
    claim["difference"] = format!("{difference} + 2*D0z*w^-1").into();
    // A wrong per-cycle entry of a scheme: four-stage-180's dS(T_c).b[x].
    let scheme = data["schedules"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|s| s["scheme"] == "four-stage-180")
        .expect("four-stage-180 is exported");
    let entry = &mut scheme["dS"]["bias"][0];
    *entry = format!("{} + 3*D0y*pi^-1", entry.as_str().unwrap()).into();
    // A flipped sign in two exported gyro forms: G1y's psi_y under
    // continuous rotation (block, whole periods), and G1y's dS_x after a
    // cycle of four-stage-180 (block).
    let flip = |form: &mut Value| *form = format!("-({})", form.as_str().unwrap()).into();
    let continuous = (data["gyro"]["continuous"].as_array_mut().unwrap())
        .iter_mut()
        .find(|r| r["mount"] == "block" && r["periods"] == "whole")
        .unwrap();
    let parameter = |record: &Value, symbol: &str| -> usize {
        (record["parameters"].as_array().unwrap())
            .iter()
            .position(|p| p["symbol"] == symbol)
            .unwrap()
    };
    let k = parameter(continuous, "G1y");
    flip(&mut continuous["parameters"][k]["psi"][1]);
    let cycle = (data["gyro"]["schedules"].as_array_mut().unwrap())
        .iter_mut()
        .find(|s| s["scheme"] == "four-stage-180")
        .expect("four-stage-180's gyro forms are exported");
    let block = &mut cycle["mounts"][0];
    assert_eq!(block["mount"], "block");
    let k = parameter(block, "G1y");
    assert_ne!(
        block["parameters"][k]["dS"][0], "0",
        "a form that a flip changes"
    );
    flip(&mut block["parameters"][k]["dS"][0]);
    // Forms of a gyro parameter the script's own model lacks (a family
    // declared in rotmod but not written in G_RATE or G_BIAS): before, the
    // script checked only its own list and passed such a family unchecked
    // (hostile try of issue 17, with a second gyro bias G9#).
    let k = parameter(block, "G0x");
    let mut unknown = block["parameters"][k].clone();
    unknown["symbol"] = "G9x".into();
    block["parameters"].as_array_mut().unwrap().push(unknown);
    // Two Schuler forms: D0x's dS_x under rotation without its free
    // response (the oscillator holds, the start is not at rest), and D0z's
    // static dS_z flipped (the unstable oscillator's sign).
    let navigation = |data: &Value, platform: &str, symbol: &str| -> usize {
        (data["navigation"][platform].as_array().unwrap())
            .iter()
            .position(|p| p["symbol"] == symbol)
            .unwrap()
    };
    let k = navigation(&data, "continuous", "D0x");
    data["navigation"]["continuous"][k]["dS"][0] = "-Q_1*cos(w*T)".into();
    let k = navigation(&data, "static", "D0z");
    flip(&mut data["navigation"]["static"][k]["dS"][2]);
    std::fs::write(&path, script_with_data(&data)).unwrap();

    let (code, failures, (passed, failed)) = run(&path);
    assert_eq!(code, 1);
    assert!(failed >= 8, "{failures:#?}");
    assert!(passed > 1000, "only {passed} checks passed");
    // A planted error fails a check; it does not add or remove one, but
    // for the unknown parameter, which is one check more.
    let checks = readme_script_counts()[2];
    assert_eq!(
        passed + failed,
        checks + 1,
        "the README says the script makes {checks} checks: update its line on `rotmod export --format sympy`"
    );
    // Everything else agrees: rotmod and SymPy differ only where planted.
    let planted = |l: &String| {
        l.contains("M[yy]")
            || l.contains("claim (24) K0^P[x]:")
            || l.starts_with("FAIL schedule four-stage-180: one cycle, dS(T_c).b[x]: ")
            || l.starts_with("FAIL gyro (continuous, mount block, whole periods) dpsi/dG1y: [y]")
            || l.starts_with(
                "FAIL gyro schedule four-stage-180: one cycle, mount block, ddS/dG1y: [x]",
            )
            || l.starts_with("FAIL gyro schedule four-stage-180: one cycle, mount block, G9x")
            || l.starts_with("FAIL navigation (continuous) D0x: [x]: ")
            || l.starts_with("FAIL navigation (static) D0z: [z]: dS'' + w_s^2 dS - f")
    };
    assert!(failures.iter().all(planted), "{failures:#?}");
    let named = |parts: &[&str]| failures.iter().any(|l| parts.iter().all(|p| l.contains(p)));
    assert!(
        named(&["derive (paper, exact, any T) dV.M[yy]", "d/dT dV = dA_P"]),
        "{failures:#?}"
    );
    assert!(named(&["claim (24) K0^P[x]: difference"]), "{failures:#?}");
    assert!(
        named(&["gyro (continuous, mount block, whole periods) dpsi/dG1y"]),
        "{failures:#?}"
    );
    assert!(
        named(&["gyro schedule four-stage-180: one cycle, mount block, ddS/dG1y"]),
        "{failures:#?}"
    );
    assert!(
        named(&["mount block, G9x", "does not have"]),
        "{failures:#?}"
    );
    assert!(
        named(&[
            "schedule four-stage-180: one cycle, dS(T_c).b[x]",
            "3*D0y*pi^-1"
        ]),
        "{failures:#?}"
    );
    assert!(
        named(&["navigation (continuous) D0x: [x]: "]),
        "{failures:#?}"
    );
    assert!(
        named(&["navigation (static) D0z: [z]: dS'' + w_s^2 dS - f"]),
        "{failures:#?}"
    );
}

/// The script's list of names is the model's vocabulary (DATA's
/// `symbols`): a name its own model uses that rotmod does not declare
/// stops it at once, naming the name.
#[test]
fn exported_script_rejects_a_name_rotmod_does_not_declare() {
    if !sympy_available() {
        return;
    }
    let mut data = rotmod::output::reports::sympy::data();
    let symbols = data["symbols"].as_array_mut().expect("a list of names");
    assert!(symbols.iter().any(|s| s == "D0x") && symbols.iter().any(|s| s == "N_x"));
    symbols.retain(|s| s != "alpha_xz");
    let dir = std::env::temp_dir().join(format!("rotmod-sympy-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("undeclared.py");
    std::fs::write(&path, script_with_data(&data)).unwrap();
    let out = Command::new("python3").arg(&path).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("the script's model uses `alpha_xz`, which rotmod does not declare"),
        "{stderr}"
    );
}
