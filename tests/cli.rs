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
    assert!(out.contains("\\begin{bmatrix}"));
}
