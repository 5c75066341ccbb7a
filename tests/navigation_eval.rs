//! `rotmod eval` of a scenario with `[navigation]`, `[noise]` and
//! `[gyro_noise]` (issue 19): the `[gyro_noise]` table's errors on the
//! command line, and the noise's σ and covariance in the text and the JSON.

/// rins-tactical.toml (gyros on the block) with `extra` appended.
pub fn navigating(extra: &str, name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-nav-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let text = include_str!("../scenarios/rins-tactical.toml");
    std::fs::write(&path, format!("{text}{extra}")).unwrap();
    path.to_string_lossy().into_owned()
}

/// The tables of a navigating INS with every noise process on.
pub const NOISY: &str = "[noise]\nvelocity_random_walk = 0.06\nbias_instability = 4.9e-4\ncorrelation_time = 600.0\nbias_random_walk = 0.0\nseed = 1\n\
[navigation]\nlatitude = 50.45\n\
[gyro_noise]\nangle_random_walk = 0.15\nbias_instability = 0.5\ncorrelation_time = 300.0\n";

fn lines_of(text: &str) -> usize {
    text.lines().count()
}

#[test]
fn a_bad_gyro_noise_value_exits_2_at_its_place() {
    let base = include_str!("../scenarios/rins-tactical.toml");
    let noise = "[noise]\nvelocity_random_walk = 0.0\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 1\n[navigation]\n";
    let path = navigating(
        &format!(
            "{noise}[gyro_noise]\nangle_random_walk = [0.1, -0.2, 0.1]\nbias_instability = 0\ncorrelation_time = 0\n"
        ),
        "bad-gyro-noise.toml",
    );
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    let want = format!(
        "bad-gyro-noise.toml:{}:21: `gyro_noise.angle_random_walk[y]` = -0.2: must be a finite number >= 0 of deg/sqrt(h)",
        lines_of(base) + lines_of(noise) + 2
    );
    assert!(err.contains(&want), "{want}\n in {err}");
    // Without [noise] beside it: at the table's header.
    let path = navigating(
        "[navigation]\n[gyro_noise]\nangle_random_walk = 0.1\nbias_instability = 0\ncorrelation_time = 0\n",
        "lonely-gyro-noise.toml",
    );
    let (code, _, err) = crate::cli::rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 2, "{err}");
    let want = format!(
        "lonely-gyro-noise.toml:{}:1: `gyro_noise` = {{ ... }}: needs a [noise] table beside it",
        lines_of(base) + 2
    );
    assert!(err.contains(&want), "{want}\n in {err}");
    // A missing key names its dotted path.
    let path = navigating(
        &format!("{noise}[gyro_noise]\nangle_random_walk = 0.1\nbias_instability = 0\n"),
        "short-gyro-noise.toml",
    );
    let (code, _, err) = crate::cli::rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("missing key `gyro_noise.correlation_time`"),
        "{err}"
    );
}

#[test]
fn eval_gives_sigma_and_covariance_in_text_and_json() {
    let path = navigating(NOISY, "noisy.toml");
    let (code, text, err) = crate::cli::rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 0, "{err}");
    for line in [
        "  sigma psi ",
        "  sigma phi ",
        "  sigma dV ",
        "  sigma dS ",
        "covariance of (psi x y z, dV x y z, dS x y z)",
        "gyros: ARW [0.15, 0.15, 0.15] deg/sqrt(h)",
        "  max |psi| ",
        "  max |phi| ",
    ] {
        assert!(text.contains(line), "{line} in {text}");
    }
    let (code, out, err) = crate::cli::rotmod(&["eval", "--scenario", &path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let noise = &v["noise"];
    let p = |i: usize, j: usize| noise["covariance"][i][j].as_f64().unwrap();
    for i in 0..9 {
        for j in 0..9 {
            // Symmetric to the last bit: the map symmetrises each segment's
            // added covariance and Φ·Σ·Φᵀ keeps it so up to rounding, 1e-12
            // of the entry's scale.
            let scale = (p(i, i) * p(j, j)).sqrt();
            assert!((p(i, j) - p(j, i)).abs() <= 1e-12 * scale, "{i} {j}");
        }
    }
    for (k, name) in ["psi", "dV", "dS"].iter().enumerate() {
        for i in 0..3 {
            let sigma = noise["sigma"][name][i].as_f64().unwrap();
            // serde_json reads a float to within an ulp or two (no
            // float_roundtrip feature): 1e-15 relative.
            let want = p(3 * k + i, 3 * k + i).sqrt();
            assert!((sigma - want).abs() <= 1e-15 * want, "{name} {i}");
        }
    }
    // The held vertical: no σ on δV_y, δS_y.
    assert_eq!(p(4, 4), 0.0);
    assert_eq!(p(7, 7), 0.0);
    // ψ at T is the text's, to its 7 digits.
    let psi_x = v["psi"][0].as_f64().unwrap();
    assert!(
        text.contains(&format!("{psi_x:>14.6e}")),
        "{psi_x} in {text}"
    );
    assert_eq!(v["navigation"]["latitude"].as_f64(), Some(50.45));
    assert!(v["max_abs"]["dS"][0]["time"].as_f64().unwrap() > 0.0);
    assert!(v["max_abs_note"].is_null());
}

#[test]
fn the_cycles_walked_one_by_one_are_limited_by_a_flag() {
    // indexing-8 (45° steps: no return to the start after 4 cycles), one
    // hour: 53 cycles of 67.5 s composed one by one.
    let dir = std::env::temp_dir().join(format!("rotmod-nav-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("indexing-8-nav.toml");
    let text = include_str!("../scenarios/examples/indexing-8.toml");
    std::fs::write(&path, format!("{text}[navigation]\n")).unwrap();
    let path = path.to_str().unwrap();
    let run = |limit: &str| {
        crate::cli::rotmod(&["eval", "--scenario", path, "--max-cycles-walked", limit])
    };
    let (code, out, err) = run("50");
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(
        err.contains("duration = 3600: 53 cycles of a schedule whose orientation does not return to the start after 4 cycles, above the 50 composed one by one (--max-cycles-walked lifts the limit"),
        "{err}"
    );
    let (code, out, err) = run("53");
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("  dS "), "{out}");
}

#[test]
fn eval_refuses_the_loop_with_the_gyros_on_the_platform() {
    // Before: exit 0, "gyros on the block" printed, the block's numbers
    // given for a file that says mount = "platform" (nav19's note).
    let text = include_str!("../scenarios/rins-tactical.toml");
    assert!(text.contains("mount = \"block\""));
    let dir = std::env::temp_dir().join(format!("rotmod-nav-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("platform-loop.toml");
    let platform = text.replace("mount = \"block\"", "mount = \"platform\"");
    std::fs::write(&path, format!("{platform}[navigation]\nlatitude = 50.45\n")).unwrap();
    let path = path.to_string_lossy().into_owned();
    for format in ["text", "json"] {
        let (code, out, err) =
            crate::cli::rotmod(&["eval", "--scenario", &path, "--format", format]);
        assert_eq!(code, 2, "{format}: {err}");
        assert!(out.is_empty(), "{format}: {out}");
        assert!(
            err.contains("gyroscopes.mount = \"platform\" with [navigation]"),
            "{err}"
        );
    }
}

#[test]
fn eval_with_the_loop_warns_past_the_small_angle_bound() {
    // Before: silent at any |psi| (schemes --navigation warned, eval did
    // not). A gyro bias of 1e-4 rad/s on x over 5400 s tilts psi_x past
    // 0.1 rad (the loop couples it only through the Earth rate).
    let text = include_str!("../scenarios/rins-tactical.toml");
    let line = text
        .lines()
        .find(|l| l.starts_with("bias = [") && text.find(l) > text.find("[gyroscopes]"))
        .expect("the gyro bias line");
    let dir = std::env::temp_dir().join(format!("rotmod-nav-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("large-psi.toml");
    let big = text.replacen(line, "bias = [1e-4, 0.0, 0.0]", 1);
    std::fs::write(&path, format!("{big}[navigation]\nlatitude = 50.45\n")).unwrap();
    let path = path.to_string_lossy().into_owned();
    let (code, _, err) = crate::cli::rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning") && err.contains("|psi| reaches"),
        "{err}"
    );
    // rins-tactical's own gyros reach 0.2077 rad at 3600 s with the loop
    // (0.209 open loop): said too. Under the bound, nothing is said.
    let (code, _, err) = crate::cli::rotmod(&[
        "eval",
        "--scenario",
        &navigating("[navigation]\nlatitude = 50.45\n", "tactical-psi.toml"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("|psi| reaches 0.2077 rad"), "{err}");
    let small = text.replacen(line, "bias = [1e-7, 0.0, 0.0]", 1);
    let gyro_scale = "scale = [1.0e-4, -1.0e-4, 1.0e-4]";
    assert_eq!(text.matches(gyro_scale).count(), 1);
    let small = small.replacen(gyro_scale, "scale = [0.0, 0.0, 0.0]", 1);
    let path = dir.join("small-psi.toml");
    std::fs::write(&path, format!("{small}[navigation]\nlatitude = 50.45\n")).unwrap();
    let (code, _, err) = crate::cli::rotmod(&["eval", "--scenario", &path.to_string_lossy()]);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("|psi| reaches"), "{err}");
}

#[test]
fn eval_with_the_loop_refuses_what_is_not_a_finite_number() {
    // Before (hostile try of issue 19), each exit 0: an angle random walk
    // of 1e150 deg/sqrt(h) printed every sigma as 0 (the square root clamped
    // a NaN variance), earth_radius = 1e-300 printed NaN (null in the
    // JSON), and latitude = 90 printed phi_y NaN and max |phi_y| inf.
    let noise = "[noise]\nvelocity_random_walk = 0.06\nbias_instability = 4.9e-4\ncorrelation_time = 600.0\nbias_random_walk = 0.0\nseed = 1\n";
    let cases = [
        (
            format!(
                "{noise}[navigation]\nlatitude = 50.45\n[gyro_noise]\nangle_random_walk = 1e150\nbias_instability = 0.5\ncorrelation_time = 300.0\n"
            ),
            "the noise covariance at T is not a finite number",
        ),
        (
            "[navigation]\nlatitude = 50.45\nearth_radius = 1e-300\n".to_string(),
            "is not a finite number",
        ),
        (
            "[navigation]\nlatitude = 90.0\n".to_string(),
            "navigation.latitude = 90: at the pole",
        ),
    ];
    for (k, (extra, want)) in cases.iter().enumerate() {
        let path = navigating(extra, &format!("not-finite-{k}.toml"));
        for format in ["text", "json"] {
            let (code, out, err) =
                crate::cli::rotmod(&["eval", "--scenario", &path, "--format", format]);
            assert_eq!(code, 2, "case {k} {format}: {out}\n{err}");
            assert!(out.is_empty(), "case {k} {format}: {out}");
            assert!(err.contains(want), "case {k} {format}: {err}");
        }
    }
}
