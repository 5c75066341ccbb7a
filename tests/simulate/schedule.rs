//! `rotmod simulate` on a rotation schedule: noise included, the same
//! output as for continuous rotation, the warning of an undersampled turn,
//! and the same bytes on one thread or two.

use std::path::{Path, PathBuf};
use std::process::Command;

const SCHEDULE: &str = "name = 'schedule'\n[platform]\nangle_error = 0.0\n\
    [[platform.stage]]\naxis = 'y'\nangle = 180.0\nduration = 2.0\ndwell_before = 1.0\ndwell_after = 1.0\n\
    [[platform.stage]]\naxis = 'x'\nangle = -90.0\nduration = 1.0\ndwell_before = 0.5\ndwell_after = 0.5\n\
    [accelerometers]\nbias = [0.023, -0.004, 0.013]\nscale = [3e-4, -2e-4, 5e-4]\n\
    nonorthogonality = { xy = 1e-4, xz = -2e-4, yx = 3e-4, yz = 1e-4, zx = 2e-4, zy = -1e-4 }\n\
    [motion]\nacceleration = [0.3, 9.81, -0.2]\n[run]\nduration = 20.0\n";

const NOISE: &str = "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 5e-4\ncorrelation_time = 30.0\nbias_random_walk = 1e-5\nseed = 5\n";

fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-schedule-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// (exit code, stdout, stderr) of `rotmod simulate --scenario PATH ARGS…`
/// on `threads` rayon threads.
fn simulate(path: &Path, args: &[&str], threads: &str) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_rotmod"))
        .arg("simulate")
        .arg("--scenario")
        .arg(path)
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("the rotmod binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_schedule_is_simulated_with_noise() {
    // Before: exit 2, "simulate takes continuous rotation only".
    let path = file("noisy.toml", &(SCHEDULE.to_string() + NOISE));
    let (code, out, err) = simulate(&path, &["--rate", "100", "--points", "3"], "1");
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("warning"), "{err}");
    assert!(
        out.contains(
            "\n# dphi: exact (the simulation resolves with the measured orientation of the schedule"
        ),
        "{out}"
    );
    assert!(out.contains("\n# noise: on ("), "{out}");
    assert!(out.contains("\nt,dV_x,dV_y,dV_z,dS_x,dS_y,dS_z\n"), "{out}");
    let last = out.lines().last().unwrap();
    assert!(last.starts_with("20,"), "{out}");
    // Noise changes the run: the same schedule without it ends elsewhere,
    // and a Monte-Carlo of it has a spread.
    let quiet = file("quiet.toml", SCHEDULE);
    let (_, quiet_out, _) = simulate(&quiet, &["--rate", "100", "--points", "3"], "1");
    assert_ne!(quiet_out.lines().last().unwrap(), last);
    let (code, json, err) = simulate(
        &path,
        &["--rate", "100", "--runs", "6", "--format", "json"],
        "1",
    );
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(v["dV_sd"][0].as_f64().unwrap() > 0.0, "{v}");
    assert_eq!(v["runs"], 6);
    // One thread or two: the same bytes.
    let (_, twice, _) = simulate(
        &path,
        &["--rate", "100", "--runs", "6", "--format", "json"],
        "2",
    );
    assert_eq!(json, twice);
}

#[test]
fn an_undersampled_turn_is_warned_of() {
    // The fastest turn, 180° in 2 s (π/2 rad/s), at 2 Hz: 8 samples per
    // period of that rate, fewer than 20.
    let path = file("coarse.toml", SCHEDULE);
    let (code, out, err) = simulate(&path, &["--rate", "2", "--points", "3"], "1");
    assert_eq!(code, 0, "{err}");
    let warning = "warning: 8.000 samples per period of the fastest turn of the schedule (w = 1.5707963267948966 rad/s, step h = 0.5 s), fewer than 20";
    assert!(err.contains(warning), "{err}");
    assert!(out.contains(&format!("# {warning}")), "{out}");
    // A schedule that only dwells turns at no rate: no warning.
    let still = SCHEDULE
        .replace("angle = 180.0", "angle = 0.0")
        .replace("angle = -90.0", "angle = 0.0");
    let (code, _, err) = simulate(
        &file("still.toml", &still),
        &["--rate", "2", "--points", "3"],
        "1",
    );
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("warning"), "{err}");
}

/// Rotation schedules run through `Simulation` without noise (the tests of
/// the former `simulate_schedule`, which only tests used).
mod deterministic {
    use rotmod::algebra::symbol::Axis;
    use rotmod::model::frames::Model;
    use rotmod::model::schedule::{Schedule, Stage};
    use rotmod::model::sources::Source;
    use rotmod::numeric::proof::parameters::Parameters;
    use rotmod::numeric::simulate::Simulation;
    use rotmod::numeric::simulate::sampling::Sampling;

    use crate::simulate::{schedule_scenario, simulated_schedule_end};

    #[test]
    fn a_dwell_only_schedule_is_the_static_error() {
        // Held still at C = I: ΔV = K0·T and ΔS = K0·T²/2 exactly for a
        // constant integrand, up to the trapezoid sums' f64 rounding (1e-12
        // relative over 1000 steps).
        let s = Schedule::new(vec![Stage {
            axis: Axis::Y,
            angle: 0.0,
            duration: 0.0,
            dwell_before: 7.0,
            dwell_after: 0.0,
        }])
        .unwrap();
        let mut p = Parameters::<f64>::zero(0.0);
        p.set_axes(Source::Bias, [0.01, -0.02, 0.03]);
        let (v, x) = simulated_schedule_end(&p, &s, Model::Paper, 10.0, 100.0).unwrap();
        for i in 0..3 {
            assert!(
                (v[i] - p.axes(Source::Bias)[i] * 10.0).abs() < 1e-12 * 0.3,
                "{v:?}"
            );
            assert!(
                (x[i] - p.axes(Source::Bias)[i] * 50.0).abs() < 1e-12 * 1.5,
                "{x:?}"
            );
        }
    }

    #[test]
    fn an_angle_error_with_a_turn_off_y_is_an_error() {
        let s = Schedule::new(vec![Stage {
            axis: Axis::X,
            angle: 90.0,
            duration: 1.0,
            dwell_before: 0.0,
            dwell_after: 0.0,
        }])
        .unwrap();
        let mut p = Parameters::<f64>::zero(0.0);
        let sampling = Sampling::new(2.0, 100.0).unwrap();
        let run = |p: &Parameters<f64>| {
            Simulation::new(&schedule_scenario(p, &s, 2.0), Model::Paper, &sampling, 0).err()
        };
        assert!(run(&p).is_none(), "Δφ = 0 runs");
        p.angle_error = 1e-3;
        // Refused as the scenario file's rule (`Scenario::validate`), before
        // the cursor's own check is reached.
        let message = run(&p).expect("Δφ ≠ 0 with a turn about x").to_string();
        assert!(
            message.starts_with(
                "scenario key `platform.angle_error` = 0.001: must be 0 when a stage turns about x or z"
            ),
            "{message}"
        );
    }
}
