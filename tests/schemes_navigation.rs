//! `rotmod schemes --navigation --scenario FILE` (issue 19): the shipped
//! schemes compared through the scenario's navigation loop, and what it
//! refuses.

/// rins-tactical.toml (gyros on the block) with a `[navigation]` table at
/// 50.45°, in a file named `name`.
fn navigating(name: &str) -> String {
    crate::navigation_eval::navigating("[navigation]\nlatitude = 50.45\n", name)
}

#[test]
fn the_comparison_under_the_loop_is_its_snapshot() {
    let path = navigating("schemes-navigation.toml");
    let (code, out, err) = crate::cli::rotmod(&[
        "schemes",
        "--navigation",
        "--scenario",
        &path,
        "--format",
        "markdown",
    ]);
    assert_eq!(code, 0, "{err}");
    // The scenario's own platform turns 0.2 rad about y by the gyros'
    // scale error: past the small angles, which is said.
    assert!(
        err.contains("(this scenario's own platform): |psi| reaches 0.2077 rad"),
        "{err}"
    );
    // Floats are printed to 5 significant digits (Cell::scientific with 4
    // decimals), which the snapshot holds; the temporary path is not.
    snapshot!("schemes-navigation", out.replace(&path, "FILE"));
}

#[test]
fn the_own_platform_row_is_eval_at_t() {
    // A wiring check (the same closed forms): the last row's dS_xz at T is
    // eval's hypot(dS_x, dS_z) to the table's 5 digits.
    let path = navigating("schemes-navigation-eval.toml");
    let (code, out, err) = crate::cli::rotmod(&["schemes", "--navigation", "--scenario", &path]);
    assert_eq!(code, 0, "{err}");
    let v = crate::cli::rotmod_json("eval", std::path::Path::new(&path));
    let ds = |i: usize| v["dS"][i].as_f64().unwrap();
    let want = format!("{:.4e}", ds(0).hypot(ds(2)));
    let own = out
        .lines()
        .find(|l| l.starts_with("(this scenario's own platform)"))
        .unwrap();
    let cells: Vec<&str> = own.split_whitespace().collect();
    assert_eq!(cells[8], want, "{own}");
}

#[test]
fn schemes_refuse_the_table_or_its_absence_as_they_should() {
    let path = navigating("schemes-navigation-refused.toml");
    let (code, _, err) = crate::cli::rotmod(&["schemes", "--scenario", &path]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("does not model the navigation loop; `rotmod schemes --navigation --scenario FILE` compares them under the loop"),
        "{err}"
    );
    let (code, _, err) = crate::cli::rotmod(&[
        "schemes",
        "--navigation",
        "--scenario",
        "scenarios/rins-tactical.toml",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("scenarios/rins-tactical.toml: --navigation needs a [navigation] table"),
        "{err}"
    );
    let (code, _, err) = crate::cli::rotmod(&["schemes", "--navigation"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--scenario"), "{err}");
    let platform =
        crate::navigation_eval::navigating("[navigation]\n", "schemes-navigation-platform.toml");
    let text = std::fs::read_to_string(&platform).unwrap();
    std::fs::write(
        &platform,
        text.replace("mount = \"block\"", "mount = \"platform\""),
    )
    .unwrap();
    let (code, _, err) = crate::cli::rotmod(&["schemes", "--navigation", "--scenario", &platform]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("gyroscopes.mount = \"platform\" with [navigation]"),
        "{err}"
    );
}
