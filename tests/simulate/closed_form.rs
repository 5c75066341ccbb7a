//! `simulate --runs N` prints the closed-form σ beside the sample spread:
//! the ratio sd/σ and its 99.9 % chi-square interval; the noise's spread
//! whatever the deterministic errors; and what resolving with C̃ changes.

use std::process::Command;

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::noise::covariance::{noise_covariance, resolved_with_measured_angle};
use rotmod::numeric::simulate::ensemble::monte_carlo;

const NOISE: &str = "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 5e-4\ncorrelation_time = 30.0\nbias_random_walk = 1e-5\nseed = 5\n";

/// A scenario text: `errors` true for the deterministic errors on.
fn text(platform: &str, errors: bool, noise: &str) -> String {
    let (bias, scale, non) = if errors {
        ("[0.023, -0.004, 0.013]", "[3e-4, -2e-4, 5e-4]", "1e-4")
    } else {
        ("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0]", "0.0")
    };
    format!(
        "name = 'closed form'\n[platform]\n{platform}\n\
         [accelerometers]\nbias = {bias}\nscale = {scale}\n\
         nonorthogonality = {{ xy = {non}, xz = 0.0, yx = 0.0, yz = {non}, zx = 0.0, zy = 0.0 }}\n\
         [motion]\nacceleration = [0.3, 9.81, -0.2]\n[run]\nduration = 60.0\n{noise}"
    )
}

/// `rotmod simulate --scenario NAME ARGS…` on a file written in a
/// temporary folder (named relatively, so the output names no temp path).
fn run(name: &str, contents: &str, args: &[&str]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("rotmod-closed-form-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), contents).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(["simulate", "--scenario", name])
        .args(args)
        .current_dir(&dir)
        .env("RAYON_NUM_THREADS", "2")
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

const ROTATING: &str = "rate = 0.63\nangle_error = 0.0";

#[test]
fn the_csv_has_sigma_and_ratio_beside_the_spread() {
    let (code, out, err) = run(
        "csv.toml",
        &text(ROTATING, true, NOISE),
        &["--rate", "10", "--runs", "200"],
    );
    assert_eq!(code, 0, "{err}");
    // In the top-level snapshots/, two folders up from this file. The
    // figures to 10 significant digits: a Monte-Carlo of 200 runs is
    // reproducible to the bit, but a reordered sum in the closed-form σ
    // moves its last digits (1e-15) and would move the snapshot.
    let out = crate::rounded_floats(&out, 10);
    insta::with_settings!({
        snapshot_path => "../../snapshots",
        prepend_module_to_snapshot => false,
        omit_expression => true,
    }, {
        insta::assert_snapshot!("simulate_monte_carlo_closed_form_csv", out);
    });
}

#[test]
fn the_json_ratios_are_sd_over_sigma_and_lie_in_the_interval() {
    let contents = text(ROTATING, true, NOISE);
    let (code, out, err) = run(
        "json.toml",
        &contents,
        &["--rate", "10", "--runs", "400", "--format", "json"],
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let c = &v["closed_form"];
    let s = Scenario::parse(&contents, "json.toml").unwrap();
    let cov = noise_covariance(&s.platform, s.noise.as_ref().unwrap(), s.duration).unwrap();
    let (dv, ds) = cov.sigma();
    let interval = rotmod::numeric::stats::chi_square::sd_ratio_interval(400, 0.999).unwrap();
    let bound = |j: usize| c["ratio_interval"][j].as_f64().unwrap();
    assert!((bound(0) - interval.0).abs() < 1e-15 && (bound(1) - interval.1).abs() < 1e-15);
    for (q, sigma) in [("dV", dv), ("dS", ds)] {
        for i in 0..3 {
            // The same σ as eval's, and the ratio sd/σ: 1e-15 relative,
            // serde_json's float parsing (no float_roundtrip) may be off
            // by an ulp.
            let near = |a: f64, b: f64| (a / b - 1.0).abs() < 1e-15;
            let json = |key: String| c[key][i].as_f64().unwrap();
            assert!(near(json(format!("{q}_sigma")), sigma[i]));
            let sd = v[format!("{q}_sd")][i].as_f64().unwrap();
            let ratio = json(format!("{q}_ratio"));
            assert!(near(ratio, sd / sigma[i]), "{ratio} vs {sd}/{}", sigma[i]);
            assert!(
                (interval.0..=interval.1).contains(&ratio),
                "{q}[{i}]: {ratio} outside {interval:?}"
            );
        }
    }
    assert!(
        c["resolution"]
            .as_str()
            .unwrap()
            .contains("C~ = C^T here, dphi = 0")
    );
}

#[test]
fn the_spread_is_the_noise_s_with_the_deterministic_errors_on() {
    // Same seeds: run k draws the same noise, the deterministic part is
    // the same in every run, so the spreads agree to rounding. Tolerance
    // 1e-9 relative: the deterministic part (~1e-1 m/s) adds rounding of
    // ~1e-17 per step to values whose spread is ~1e-2, over 600 steps.
    let platform = "rate = 0.63\nangle_error = 0.002";
    let with = Scenario::parse(&text(platform, true, NOISE), "a.toml").unwrap();
    let without = Scenario::parse(&text(platform, false, NOISE), "b.toml").unwrap();
    let (a, b) = (
        monte_carlo(&with, Model::Complete, 10.0, 50).unwrap(),
        monte_carlo(&without, Model::Complete, 10.0, 50).unwrap(),
    );
    let close = |x: [f64; 3], y: [f64; 3]| (0..3).all(|i| (x[i] / y[i] - 1.0).abs() < 1e-9);
    assert!(
        close(a.velocity.sd.unwrap(), b.velocity.sd.unwrap()),
        "{a:?} {b:?}"
    );
    assert!(
        close(a.position.sd.unwrap(), b.position.sd.unwrap()),
        "{a:?} {b:?}"
    );
    // The check can fail: the means do differ, by the deterministic error.
    assert!(!close(a.velocity.mean, b.velocity.mean));
}

#[test]
fn resolving_with_the_measured_angle_turns_unequal_x_and_z_noise() {
    // Δφ = 0.5 rad, static, white noise of 0.2 on x and 0.02 on z: the
    // simulation sees R_y(Δφ)ᵀ·n, so Var ΔV_z takes sin²Δφ of x's. The
    // closed form with the true C is rejected (z ratio ≈ 5); turned by
    // resolved_with_measured_angle it is within the 99.9 % interval.
    let noise = "[noise]\nvelocity_random_walk = [0.2, 0.1, 0.02]\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 9\n";
    let s = Scenario::parse(
        &text("rate = 0.0\nangle_error = 0.5", false, noise),
        "dphi.toml",
    )
    .unwrap();
    let runs = 2000;
    let mc = monte_carlo(&s, Model::Complete, 10.0, runs).unwrap();
    let p = noise_covariance(&s.platform, s.noise.as_ref().unwrap(), s.duration)
        .unwrap()
        .total();
    let turned = resolved_with_measured_angle(&p, 0.5);
    let (low, high) = rotmod::numeric::stats::chi_square::sd_ratio_interval(runs, 0.999).unwrap();
    let sd = mc.velocity.sd.unwrap();
    let ratio = |m: &nalgebra::Matrix6<f64>, i: usize| sd[i] / m[(i, i)].sqrt();
    for i in 0..3 {
        assert!(
            (low..=high).contains(&ratio(&turned, i)),
            "{i}: {}",
            ratio(&turned, i)
        );
    }
    assert!(ratio(&p, 2) > high, "{}", ratio(&p, 2));
    // The CLI says so, with the size of the difference.
    let (code, out, _) = run(
        "dphi.toml",
        &text("rate = 0.0\nangle_error = 0.5", false, noise),
        &["--rate", "10", "--runs", "3"],
    );
    assert_eq!(code, 0);
    assert!(out.contains("the x and z noise differ here"), "{out}");
    // Equal x and z: no difference, whatever Δφ.
    let (_, out, _) = run(
        "iso.toml",
        &text("rate = 0.0\nangle_error = 0.5", false, NOISE),
        &["--rate", "10", "--runs", "3"],
    );
    assert!(
        out.contains("so the true C(t) would give the same sigma"),
        "{out}"
    );
}

/// The defect of issue 20: white noise on x only, none on z, static,
/// Δφ = 0.5 rad. `eval` printed σ(ΔV_z) = 0 (the true C's) where the runs
/// spread by sin Δφ of x's. Now both commands give the measured C̃'s σ.
#[test]
fn eval_and_simulate_resolve_the_noise_with_the_measured_angle() {
    let noise = "[noise]\nvelocity_random_walk = [0.2, 0.1, 0.0]\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 21\n";
    let contents = text("rate = 0.0\nangle_error = 0.5", false, noise);
    // Independent reference, by hand: static, ΔV = R_y(Δφ)ᵀ∫n dt, so
    // ΔV_z = sin Δφ·∫n_x + cos Δφ·∫n_z and ΔV_x = cos Δφ·∫n_x − sin Δφ·∫n_z,
    // each ∫n_i of variance (N_i/60)²·T (N in m/s/√h, T = 60 s); ΔS the
    // same with T³/3. Tolerance 1e-13 relative: the covariance is exact to
    // ~1e-15 here (no rotation), the turn and the roots add a few ulps.
    let (s, c) = 0.5f64.sin_cos();
    let white = |n: f64| (n / 60.0) * (n / 60.0);
    let t: f64 = 60.0;
    let want_v = [
        (c * c * white(0.2) * t).sqrt(),
        (white(0.1) * t).sqrt(),
        (s * s * white(0.2) * t).sqrt(),
    ];
    let want_s: Vec<f64> = want_v.iter().map(|v| v * (t * t / 3.0).sqrt()).collect();
    let dir = std::env::temp_dir().join(format!("rotmod-closed-form-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("measured.toml"), &contents).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .args(["eval", "--scenario", "measured.toml", "--format", "json"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let eval: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for i in 0..3 {
        let (v, p) = (
            eval["sigma"]["dV"][i].as_f64().unwrap(),
            eval["sigma"]["dS"][i].as_f64().unwrap(),
        );
        assert!(
            (v / want_v[i] - 1.0).abs() < 1e-13,
            "dV {i}: {v} vs {}",
            want_v[i]
        );
        assert!(
            (p / want_s[i] - 1.0).abs() < 1e-13,
            "dS {i}: {p} vs {}",
            want_s[i]
        );
    }
    // The Monte-Carlo's spread against it: every ratio sd/σ inside the
    // 99.9 % chi-square interval of 2000 runs (before: σ_z = 0, no ratio,
    // and a warning that the runs spread where the closed form said 0).
    let (code, out, err) = run(
        "measured.toml",
        &contents,
        &["--rate", "10", "--runs", "2000", "--format", "json"],
    );
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("the closed form gives sigma = 0"), "{err}");
    let sim: serde_json::Value = serde_json::from_str(&out).unwrap();
    let closed = &sim["closed_form"];
    let low = closed["ratio_interval"][0].as_f64().unwrap();
    let high = closed["ratio_interval"][1].as_f64().unwrap();
    for key in ["dV_ratio", "dS_ratio"] {
        for i in 0..3 {
            let r = closed[key][i].as_f64().unwrap_or(f64::NAN);
            assert!(
                (low..=high).contains(&r),
                "{key} {i}: {r} not in [{low}, {high}]"
            );
        }
    }
    // What the true C would have given is said, the zero axis by name.
    let resolution = closed["resolution"].as_str().unwrap();
    assert!(
        resolution.contains("dV_z sigma 0.000000e0 with C against 1.237871e-2")
            && resolution.contains("dS_z sigma 0.000000e0 with C against"),
        "{resolution}"
    );
}
