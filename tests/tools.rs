//! External programs some tests need (pdflatex, pdftotext, python3 with
//! SymPy): outside CI a missing one skips the check with a notice, under
//! `CI=true` it fails the test, so that CI cannot pass without the check.

use std::process::Command;

/// Whether the value of `CI` marks a CI run: `true` or `1`, as CI services
/// set it (GitHub Actions, GitLab, Travis all set `CI=true`).
fn is_ci(value: Option<&str>) -> bool {
    value.is_some_and(|v| v.eq_ignore_ascii_case("true") || v == "1")
}

/// Whether `program args…` runs and succeeds. When it does not, `check`
/// (what the test could not verify) is skipped with a notice outside CI,
/// and the test panics under `CI=true`.
pub fn available(program: &str, args: &[&str], check: &str) -> bool {
    let ok = Command::new(program)
        .args(args)
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        missing(program, check, is_ci(std::env::var("CI").ok().as_deref()));
    }
    ok
}

/// Says that `program` is missing and `check` is not done: a panic under
/// CI, a notice on stderr otherwise.
fn missing(program: &str, check: &str, ci: bool) {
    let message = format!("{program} is not available: {check} is not checked");
    assert!(!ci, "CI=true: {message}; install it in the CI image");
    eprintln!("notice: {message}");
}

#[test]
fn a_missing_tool_fails_under_ci_and_skips_outside() {
    assert!(is_ci(Some("true")) && is_ci(Some("TRUE")) && is_ci(Some("1")));
    assert!(!is_ci(None) && !is_ci(Some("false")) && !is_ci(Some("")));
    missing("no-such-tool", "nothing", false);
    let under_ci = std::panic::catch_unwind(|| missing("no-such-tool", "nothing", true));
    let message = *under_ci
        .expect_err("a missing tool under CI must fail the test")
        .downcast::<String>()
        .unwrap();
    assert_eq!(
        message,
        "CI=true: no-such-tool is not available: nothing is not checked; install it in the CI image"
    );
}
