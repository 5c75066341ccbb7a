//! `rotmod eval` on a scenario with `[noise]`: the 1σ beside each value,
//! the covariance in the JSON, for static, continuous and scheduled
//! platforms; a bad noise value exits 2 naming the file and the key.

use crate::cli::rotmod;

/// A scenario file of `base` with `noise` appended, in a fresh directory.
fn with_noise(name: &str, base: &str, noise: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-noise-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, format!("{base}\n[noise]\n{noise}seed = 1\n")).unwrap();
    path
}

const ALL_ON: &str = "velocity_random_walk = [0.07, 0.06, 0.05]\nbias_instability = 4.9e-4\ncorrelation_time = 600.0\nbias_random_walk = 1.0e-6\n";

fn json(path: &str) -> serde_json::Value {
    let (code, out, err) = rotmod(&["eval", "--scenario", path, "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

fn matrix(v: &serde_json::Value) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn eval_text_gives_one_sigma_beside_each_value() {
    let (code, text, err) = rotmod(&["eval", "--scenario", "scenarios/slow-rotation.toml"]);
    assert_eq!(code, 0, "{err}");
    snapshot!("eval-noise-slow-rotation", text);
}

/// The JSON's σ is √diag of its covariance, which is the sum of the three
/// processes' and symmetric: to 1e-15 relative (one rounding per
/// addition, and serde_json's parser rounds a float by up to 1 ulp).
#[test]
fn eval_json_carries_the_covariance_for_every_platform() {
    let paper = include_str!("../scenarios/paper-stim300.toml");
    let four = include_str!("../scenarios/schemes/four-stage-180.toml");
    let files = [
        with_noise(
            "static.toml",
            &paper.replace("rate = 0.63", "rate = 0.0"),
            ALL_ON,
        ),
        with_noise("paper.toml", paper, ALL_ON),
        with_noise("four.toml", four, ALL_ON),
    ];
    for path in &files {
        let v = json(path.to_str().unwrap());
        let total = matrix(&v["covariance"]);
        let parts = ["white", "gauss_markov", "random_walk"]
            .map(|k| matrix(&v["covariance_by_process"][k]));
        assert_eq!(total.len(), 6);
        for i in 0..6 {
            assert_eq!(total[i].len(), 6);
            for j in 0..6 {
                assert_eq!(total[i][j], total[j][i], "symmetric");
                let sum: f64 = parts.iter().map(|p| p[i][j]).sum();
                assert!((sum - total[i][j]).abs() <= 1e-15 * total[i][i].max(total[j][j]));
            }
        }
        for (k, key) in ["dV", "dS"].into_iter().enumerate() {
            for axis in 0..3 {
                let s = v["sigma"][key][axis].as_f64().unwrap();
                // 1e-15: serde_json's parser may round a float by 1 ulp.
                let root = total[3 * k + axis][3 * k + axis].sqrt();
                assert!(
                    (s - root).abs() <= 1e-15 * root,
                    "{key} {axis}: {s} vs {root}"
                );
                assert!(s > 0.0);
            }
        }
        assert!(
            v["units"]["covariance"]
                .as_str()
                .unwrap()
                .contains("dV_x dV_y dV_z dS_x")
        );
    }
    // Static white noise alone: σ(ΔV_x(T)) = VRW·√(T/1 h) = 0.07·√1.5, to
    // 1e-15 relative (one square root of N²·T).
    let white = "velocity_random_walk = 0.07\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\n";
    let path = with_noise(
        "white.toml",
        &paper.replace("rate = 0.63", "rate = 0.0"),
        white,
    );
    let v = json(path.to_str().unwrap());
    let s = v["sigma"]["dV"][0].as_f64().unwrap();
    assert!((s - 0.07 * 1.5f64.sqrt()).abs() < 1e-15 * s, "{s}");
}

#[test]
fn without_noise_eval_has_no_sigma() {
    let v = json("scenarios/paper-stim300.toml");
    for key in ["sigma", "covariance", "covariance_by_process", "noise"] {
        assert!(v.get(key).is_none(), "{key}");
    }
    let (_, text, _) = rotmod(&["eval", "--scenario", "scenarios/paper-stim300.toml"]);
    assert!(!text.contains('±') && !text.contains("noise"), "{text}");
}

#[test]
fn an_overflowing_noise_covariance_exits_2_naming_the_file_and_key() {
    let paper = include_str!("../scenarios/paper-stim300.toml");
    let huge = "velocity_random_walk = 1e200\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\n";
    let path = with_noise("huge.toml", paper, huge);
    let (code, out, err) = rotmod(&["eval", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("huge.toml: the white noise covariance at T = 5400 s is not a finite number"),
        "{err}"
    );
    assert!(err.contains("noise.velocity_random_walk"), "{err}");
}

/// A run past the covariance's accuracy, 1e21 s at 100 rad/s, estimated at
/// 1e-8 of the scale: a warning on stderr naming the estimate, exit 0;
/// 1e25 s, past the limit of 1e-6: exit 2 naming run.duration and the file;
/// the shipped slow rotation: no warning.
#[test]
fn an_inaccurate_noise_covariance_is_warned_of_or_refused() {
    let paper = include_str!("../scenarios/paper-stim300.toml");
    let fast = paper.replace("rate = 0.63", "rate = 100.0");
    let noise = "velocity_random_walk = 0.0\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 1.0e-6\n";
    let warned = with_noise(
        "warned.toml",
        &fast.replace("duration = 5400.0", "duration = 1e21"),
        noise,
    );
    let (code, out, err) = rotmod(&["eval", "--scenario", warned.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains('±'), "{out}");
    assert!(
        err.contains("warned.toml: the noise covariance is accurate only to about 1.0e-8 of each entry's scale"),
        "{err}"
    );
    let refused = with_noise(
        "refused.toml",
        &fast.replace("duration = 5400.0", "duration = 1e25"),
        noise,
    );
    let (code, out, err) = rotmod(&["eval", "--scenario", refused.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(out.is_empty());
    assert!(
        err.contains("refused.toml: run.duration = 10000000000000000000000000 s: the noise covariance would be accurate only to about 1.0e-4"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["eval", "--scenario", "scenarios/slow-rotation.toml"]);
    assert_eq!(code, 0);
    assert!(!err.contains("accurate only"), "{err}");
}
