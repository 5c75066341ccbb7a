//! `rotmod simulate` with `[navigation]` (issue 19) as a user runs it: the
//! nonlinear strapdown navigation's rows beside the closed form, the
//! issue's ±s test through the command line, and the refusals.
//!
//! The issue's test says "scaling every error by ±s and averaging the two
//! runs cancels the second-order part": the half *difference*
//! (run(+s) − run(−s))/2 is what cancels it (the even part, the plain
//! average, is the second-order part itself); that half difference is the
//! first order plus the third, so it agrees with the closed form to a
//! relative s² (docs/navigation-notes.md).

use serde_json::Value;

/// The platform of dual-axis-16, the shipped schedule that turns about
/// two axes: its `[platform]` table and stages.
fn dual_axis_platform() -> String {
    let text = include_str!("../scenarios/schemes/dual-axis-16.toml");
    let from = text.find("[platform]").expect("a platform table");
    let rest = &text[from..];
    let end = rest
        .match_indices("\n[")
        .find(|(i, _)| !rest[i + 1..].starts_with("[[platform.stage]]"))
        .map_or(rest.len(), |(i, _)| i + 1);
    rest[..end].to_string()
}

/// A tactical IMU with every error times `s` (rins-tactical's values),
/// on `platform`, T = 1500 s (0.3 of a Schuler period: the loop has turned
/// the errors well away from open loop), at rest with g = 9.81.
fn scenario(s: f64, platform: &str, navigation: &str, name: &str) -> String {
    let v = |xs: [f64; 3]| format!("[{:e}, {:e}, {:e}]", xs[0] * s, xs[1] * s, xs[2] * s);
    let m = |xs: [f64; 6]| {
        let keys = ["xy", "xz", "yx", "yz", "zx", "zy"];
        let parts: Vec<String> = (0..6)
            .map(|i| format!("{} = {:e}", keys[i], xs[i] * s))
            .collect();
        format!("{{ {} }}", parts.join(", "))
    };
    let text = format!(
        "name = \"navigation strapdown x {s}\"\n{platform}\n[accelerometers]\nbias = {}\nscale = {}\nnonorthogonality = {}\n[gyroscopes]\nmount = \"block\"\nbias = {}\nscale = {}\nnonorthogonality = {}\n[motion]\nacceleration = [0.0, 9.81, 0.0]\n[run]\nduration = 1500.0\n[navigation]\ngravity = 9.81\n{navigation}",
        v([9.80665e-3, -4.903325e-3, 7.35499e-3]),
        v([3.0e-4, -2.0e-4, 1.5e-4]),
        m([1.0e-4, -1.0e-4, 5.0e-5, 1.0e-4, -5.0e-5, 1.0e-4]),
        v([4.8481368e-6, -4.8481368e-6, 4.8481368e-6]),
        v([1.0e-4, -1.0e-4, 1.0e-4]),
        m([5.0e-5, -5.0e-5, 5.0e-5, 5.0e-5, -5.0e-5, 5.0e-5]),
    );
    let dir = std::env::temp_dir().join(format!("rotmod-nav-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// The rows of `simulate --format json --points 4`.
fn rows(path: &str) -> Vec<Vec<f64>> {
    let (code, out, err) = crate::cli::rotmod(&[
        "simulate",
        "--scenario",
        path,
        "--format",
        "json",
        "--points",
        "4",
    ]);
    assert_eq!(code, 0, "{path}: {err}");
    let v: Value = serde_json::from_str(&out).unwrap();
    let names: Vec<&str> = v["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 37);
    assert_eq!(
        [names[1], names[13], names[25], names[36]],
        ["psi_x", "linear_psi_x", "gap_psi_x", "gap_dS_z"]
    );
    (v["rows"].as_array().unwrap().iter())
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

/// Per row after t = 0, per quantity (ψ, φ, δV, δS): |odd part − linear|
/// / |linear|, the odd part from the runs at ±s, the linear columns from
/// `linear` (the run at +s of the model compared with).
fn relative_gaps(plus: &[Vec<f64>], minus: &[Vec<f64>], linear: &[Vec<f64>]) -> Vec<[f64; 4]> {
    (1..plus.len())
        .map(|k| {
            std::array::from_fn(|q| {
                let (mut gap, mut size) = (0.0, 0.0);
                for i in 0..3 {
                    let c = 1 + 3 * q + i;
                    let odd = (plus[k][c] - minus[k][c]) / 2.0;
                    let lin = linear[k][12 + c];
                    gap += (odd - lin) * (odd - lin);
                    size += lin * lin;
                }
                (gap / size).sqrt()
            })
        })
        .collect()
}

/// The relative gap's fall when s halves: 4 for an s² gap, up to the
/// fifth-order terms (the errors' size squared again, ψ up to 0.09 rad
/// about the turn axis here: a few per cent); 3.6 to 4.4 rejects an s¹
/// gap (2) or none (1), as tests/navigation_strapdown.rs.
const SECOND_ORDER: std::ops::RangeInclusive<f64> = 3.6..=4.4;

fn ratios(platform: &str, navigation: &str, name: &str, linear_navigation: &str) -> Vec<[f64; 4]> {
    let run = |s: f64, nav: &str, tag: &str| {
        rows(&scenario(s, platform, nav, &format!("{name}-{tag}.toml")))
    };
    let gaps = |s: f64, tag: &str| {
        let plus = run(s, navigation, &format!("{tag}-plus"));
        let minus = run(-s, navigation, &format!("{tag}-minus"));
        let linear = if linear_navigation == navigation {
            plus.clone()
        } else {
            run(s, linear_navigation, &format!("{tag}-linear"))
        };
        // The gap columns are the simulated minus the linear, to 1e-12 of
        // the larger (serde_json's default parse of a float is not
        // correctly rounded: its last bits differ).
        for row in &plus {
            for c in 1..13 {
                let scale = row[c].abs().max(row[12 + c].abs());
                assert!(
                    (row[24 + c] - (row[c] - row[12 + c])).abs() <= 1e-12 * scale,
                    "{row:?}"
                );
            }
        }
        relative_gaps(&plus, &minus, &linear)
    };
    let (full, half) = (gaps(1.0, "full"), gaps(0.5, "half"));
    (0..full.len())
        .map(|k| std::array::from_fn(|q| full[k][q] / half[k][q]))
        .collect()
}

#[test]
fn the_half_difference_of_the_runs_at_plus_and_minus_s_agrees_with_the_closed_form_to_s_squared() {
    let dual = dual_axis_platform();
    for (name, platform, navigation) in [
        (
            "static",
            "[platform]\nrate = 0.0\nangle_error = 0.0\n",
            "latitude = 50.45\n",
        ),
        (
            "continuous",
            "[platform]\nrate = 0.6283185307179586\nangle_error = 0.0\n",
            "latitude = 50.45\n",
        ),
        (
            "dual-axis-16",
            dual.as_str(),
            "latitude = 50.45\nvertical = \"open\"\n",
        ),
    ] {
        let ratios = ratios(platform, navigation, name, navigation);
        eprintln!("{name}: ratios s -> s/2 per row (psi, phi, dV, dS): {ratios:.3?}");
        for (k, row) in ratios.iter().enumerate() {
            for (q, ratio) in row.iter().enumerate() {
                assert!(
                    SECOND_ORDER.contains(ratio),
                    "{name}: row {} quantity {q}: ratio {ratio}",
                    k + 1
                );
            }
        }
    }
}

#[test]
fn the_check_rejects_a_closed_form_without_the_loop() {
    // The runs with the loop closed against the closed form with it open:
    // a first-order gap, which does not fall when s halves.
    let platform = "[platform]\nrate = 0.6283185307179586\nangle_error = 0.0\n";
    let ratios = ratios(
        platform,
        "latitude = 50.45\n",
        "wrong",
        "latitude = 50.45\nschuler = false\n",
    );
    eprintln!("against the open loop: {ratios:.3?}");
    let last = ratios.last().unwrap();
    assert!(last[2..].iter().all(|r| (0.8..1.2).contains(r)), "{last:?}");
}

#[test]
fn the_csv_has_the_run_the_closed_form_and_the_gap_per_row() {
    let path = scenario(
        1.0,
        "[platform]\nrate = 0.0\nangle_error = 0.0\n",
        "latitude = 50.45\n",
        "csv.toml",
    );
    let (code, out, err) = crate::cli::rotmod(&["simulate", "--scenario", &path, "--points", "3"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("nonlinear navigation, 300 steps and 3 rows"),
        "{err}"
    );
    let lines: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(lines.len(), 4, "{out}");
    assert!(lines[0].starts_with("t,psi_x,psi_y,psi_z,phi_x,"), "{out}");
    assert_eq!(lines[1].split(',').count(), 37);
    assert!(lines[3].starts_with("1500,"), "{out}");
    assert!(
        out.contains("# navigation: schuler = true, latitude = 50.45 deg, vertical = \"held\"")
    );
}

#[test]
fn simulate_with_navigation_refuses_what_it_cannot_run() {
    let at_rest = "[platform]\nrate = 0.0\nangle_error = 0.0\n";
    let path = scenario(1.0, at_rest, "latitude = 50.45\n", "refused.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let variant = |from: &str, to: &str, name: &str| {
        assert!(text.contains(from), "{from}");
        let p = std::path::Path::new(&path).with_file_name(name);
        std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
        p.to_string_lossy().into_owned()
    };
    let cases: Vec<(Vec<String>, String)> = vec![
        (
            vec![variant("gravity = 9.81\n", "", "default-gravity.toml")],
            "default-gravity.toml: motion.acceleration = [0.0, 9.81, 0.0]: must be [0, 9.80665, 0] (navigation.gravity, up)".to_string(),
        ),
        (
            vec![variant("mount = \"block\"", "mount = \"platform\"", "platform.toml")],
            "platform.toml: gyroscopes.mount = \"platform\" with [navigation]".to_string(),
        ),
        (
            vec![variant(
                "[navigation]",
                "[noise]\nvelocity_random_walk = 0.06\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 1\n[navigation]",
                "noisy.toml",
            )],
            "noisy.toml: [noise] with [navigation]".to_string(),
        ),
        (
            vec![path.clone(), "--runs".into(), "10".into()],
            "refused.toml: --runs with [navigation]".to_string(),
        ),
        (
            vec![path.clone(), "--points".into(), "1".into()],
            "--points 1: at least 2 rows".to_string(),
        ),
        (
            vec![path.clone(), "--points".into(), "10001".into()],
            "--points 10001 with ".to_string(),
        ),
        (
            // 2e8 steps of 5 s: over the limit of 1e8 without --force.
            vec![variant("duration = 1500.0", "duration = 1.0e9", "long.toml")],
            "long.toml: the nonlinear navigation takes 2.000e8 steps (each at most 2 degrees and 5 s), over the limit of 1e8; pass --force".to_string(),
        ),
    ];
    for (args, want) in cases {
        let mut all = vec!["simulate".to_string(), "--scenario".to_string()];
        all.extend(args);
        let all: Vec<&str> = all.iter().map(String::as_str).collect();
        let (code, out, err) = crate::cli::rotmod(&all);
        assert_eq!(code, 2, "{all:?}: {err}");
        assert!(out.is_empty(), "{all:?}");
        assert!(err.contains(&want), "{all:?}: want {want}\n in {err}");
    }
}
