//! `rotmod derive` with a scenario and as LaTeX (issue 20).

use crate::cli::rotmod;

/// `derive --scenario` of a continuous rotation ended without a newline,
/// refusing: it gives the scenario's own matrices, for any T, its values
/// named.
#[test]
fn derive_scenario_of_a_continuous_rotation_gives_its_matrices() {
    let (code, out, err) = rotmod(&["derive", "--scenario", "scenarios/tactical-grade.toml"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.ends_with('\n'), "{out}");
    let title = out.lines().next().unwrap();
    assert!(
        title.contains("scenarios/tactical-grade.toml")
            && title.contains("rate w = 0.6283185307179586 rad/s")
            && title.contains("dphi = 0.001 rad")
            && title.contains("T = 3600 s")
            && title.contains("any T"),
        "{title}"
    );
    // The forms for any T, as `derive --periods any` prints them.
    let (_, any, _) = rotmod(&["derive", "--periods", "any"]);
    let body = |s: &str| s.split_once('\n').unwrap().1.to_string();
    assert_eq!(body(&out), body(&any));
    // A static platform: the static INS's forms, not a division by ω = 0.
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml")
        .unwrap()
        .replace("rate = 0.63 ", "rate = 0.0 ");
    let path = std::env::temp_dir().join(format!("rotmod-static-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = rotmod(&["derive", "--scenario", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("static platform (rate 0)") && !out.contains("w^-1"), "{out}");
}
