//! `rotmod simulate` with a `[gyroscopes]` table, as a user runs it: the
//! nonlinear run beside the first-order closed form (issue 18).

use crate::cli::rotmod;

/// A scenario with every error (accelerometers, gyros, Δφ) times `s`.
fn scenario(motion: &str, mount: &str, angle_error: f64, s: f64) -> String {
    format!(
        "name = \"scaled by {s}\"
[platform]
angle_error = {dphi:e}
{motion}
[accelerometers]
bias = [{a0:e}, {a1:e}, {a2:e}]
scale = [{k0:e}, {k1:e}, {k2:e}]
nonorthogonality = {{ xy = {n1:e}, xz = {n2:e}, yx = {n1:e}, yz = {n1:e}, zx = {n2:e}, zy = {n1:e} }}
[gyroscopes]
mount = \"{mount}\"
bias = [{g0:e}, {g1:e}, {g0:e}]
scale = [{c0:e}, {c1:e}, {c0:e}]
nonorthogonality = {{ xy = {m0:e}, xz = {m1:e}, yx = {m0:e}, yz = {m0:e}, zx = {m1:e}, zy = {m0:e} }}
[motion]
acceleration = [0.05, 9.81, -0.03]
[run]
duration = 600.0
",
        dphi = angle_error * s,
        a0 = 9.8e-3 * s,
        a1 = -4.9e-3 * s,
        a2 = 7.4e-3 * s,
        k0 = 3e-4 * s,
        k1 = -2e-4 * s,
        k2 = 1.5e-4 * s,
        n1 = 1e-4 * s,
        n2 = -1e-4 * s,
        g0 = 4.8481368e-6 * s,
        g1 = -4.8481368e-6 * s,
        c0 = 1e-4 * s,
        c1 = -1e-4 * s,
        m0 = 5e-5 * s,
        m1 = -5e-5 * s,
    )
}

const CONTINUOUS: &str = "rate = 0.6283185307179586";

/// The ±180° four-stage scheme, shortened: 180° in 10 s between dwells of 10 s.
const FOUR_STAGE: &str = "[[platform.stage]]
axis = \"y\"
angle = 180.0
duration = 10.0
dwell_before = 10.0
dwell_after = 0.0
[[platform.stage]]
axis = \"y\"
angle = -180.0
duration = 10.0
dwell_before = 10.0
dwell_after = 0.0
[[platform.stage]]
axis = \"y\"
angle = -180.0
duration = 10.0
dwell_before = 10.0
dwell_after = 0.0
[[platform.stage]]
axis = \"y\"
angle = 180.0
duration = 10.0
dwell_before = 10.0
dwell_after = 0.0";

/// A turn about x, which only the block mount takes (Δφ = 0).
const ABOUT_X: &str = "[[platform.stage]]
axis = \"x\"
angle = 90.0
duration = 5.0
dwell_after = 5.0
dwell_before = 0.0
[[platform.stage]]
axis = \"z\"
angle = -90.0
duration = 5.0
dwell_after = 5.0
dwell_before = 0.0";

fn write(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("rotmod-simulate-gyro-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// |difference| of psi, dV, dS from `simulate --format json`.
fn gaps(name: &str, text: &str) -> [f64; 3] {
    let v = crate::cli::rotmod_json("simulate", &write(name, text));
    ["psi", "dV", "dS"].map(|q| {
        let d = v[q]["difference"].as_array().unwrap();
        d.iter()
            .map(|x| x.as_f64().unwrap().powi(2))
            .sum::<f64>()
            .sqrt()
    })
}

/// Second order: a ratio of 4 up to third-order terms (errors of 1e-4 to
/// 1e-3 times angles of a few radians: a few per cent at most), and
/// first order (ratio 2) far outside; the platform's trapezoidal rule at
/// 1000 Hz adds a first-order error of (wh)²/12 ≈ 3e-8 relative, far
/// below the second-order gap (1e-5 relative).
const SECOND_ORDER: std::ops::RangeInclusive<f64> = 3.9..=4.1;

#[test]
fn simulate_with_gyros_differs_from_first_order_at_second_order() {
    let cases = [
        ("block-continuous", CONTINUOUS, "block", 0.0),
        ("block-four-stage", FOUR_STAGE, "block", 0.0),
        ("block-about-x-z", ABOUT_X, "block", 0.0),
        ("platform-continuous", CONTINUOUS, "platform", 1e-3),
        ("platform-four-stage", FOUR_STAGE, "platform", 1e-3),
    ];
    for (name, motion, mount, dphi) in cases {
        let full = gaps(
            &format!("{name}-1.toml"),
            &scenario(motion, mount, dphi, 1.0),
        );
        let half = gaps(
            &format!("{name}-half.toml"),
            &scenario(motion, mount, dphi, 0.5),
        );
        let ratios: [f64; 3] = std::array::from_fn(|q| full[q] / half[q]);
        eprintln!("{name}: gaps {full:?}, ratios {ratios:?}");
        for r in ratios {
            assert!(SECOND_ORDER.contains(&r), "{name}: ratios {ratios:?}");
        }
    }
}

#[test]
fn simulate_with_gyros_states_what_it_refuses() {
    let base = scenario(CONTINUOUS, "block", 0.0, 1.0);
    let path = write("refusals.toml", &base);
    let p = path.to_str().unwrap();
    let (code, _, err) = rotmod(&["simulate", "--scenario", p, "--runs", "4"]);
    assert_eq!(code, 2);
    assert!(err.contains("--runs with [gyroscopes]"), "{err}");
    let (code, _, err) = rotmod(&["simulate", "--scenario", p, "--points", "5"]);
    assert_eq!(code, 2);
    assert!(err.contains("--points 5 with [gyroscopes]"), "{err}");
    let noisy = write(
        "noise.toml",
        &format!(
            "{base}[noise]\nvelocity_random_walk = 0.01\nbias_instability = 0.0\ncorrelation_time = 300.0\nbias_random_walk = 0.0\nseed = 1\n"
        ),
    );
    let (code, _, err) = rotmod(&["simulate", "--scenario", noisy.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("[noise] with [gyroscopes]"), "{err}");
    // Absurd gyro values: a step count past any run that ends, even with --force.
    let absurd = write(
        "absurd.toml",
        &base.replace("bias = [4.8481368e-6,", "bias = [1e300,"),
    );
    let (code, _, err) = rotmod(&[
        "simulate",
        "--scenario",
        absurd.to_str().unwrap(),
        "--force",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("past any run that ends"), "{err}");
}

/// `max_abs_psi[i].repeats_every` of `eval --format json` on `text`.
fn repeats_every(name: &str, text: &str) -> [Option<f64>; 3] {
    let path = write(name, text);
    let (code, out, err) = rotmod(&[
        "eval",
        "--scenario",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    std::array::from_fn(|i| v["max_abs_psi"][i]["repeats_every"].as_f64())
}

#[test]
fn an_exactly_periodic_psi_repeats_every_period() {
    // rins-tactical: psi_x, psi_z have no drift per 10 s turn (derive:
    // psi[x] @ whole = 0); psi_y drifts by (G0y - w*G1y)*10 s per turn.
    let rins = std::fs::read_to_string("scenarios/rins-tactical.toml").unwrap();
    assert_eq!(
        repeats_every("rins.toml", &rins),
        [Some(10.0), None, Some(10.0)]
    );
    // Reversing (+360, -360 deg in 10 s each): the super-cycle is 20 s.
    let reversing = std::fs::read_to_string("scenarios/schemes/reversing.toml")
        .unwrap()
        .replace(
            "[motion]",
            "[gyroscopes]\nmount = \"block\"\nbias = [4.8e-6, -4.8e-6, 4.8e-6]\nscale = [1e-4, -1e-4, 1e-4]\n\
             nonorthogonality = { xy = 5e-5, xz = -5e-5, yx = 5e-5, yz = 5e-5, zx = -5e-5, zy = 5e-5 }\n[motion]",
        );
    assert_eq!(
        repeats_every("reversing.toml", &reversing),
        [Some(20.0), None, Some(20.0)]
    );
}

#[test]
fn the_readme_quotes_the_gyro_simulate_figures() {
    let (code, out, err) = rotmod(&[
        "simulate",
        "--scenario",
        "scenarios/rins-tactical.toml",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let largest = |q: &str, key: &str| {
        v[q][key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap().abs())
            .fold(0.0, f64::max)
    };
    let flat: String = include_str!("../README.md")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    // Two significant digits for the difference, three for the first order
    // (44487 m: all five, as quoted).
    let quoted = format!(
        "{:.1e} rad in ψ (of {:.3}), {:.1e} m/s in ΔV (of {:.1}) and {:.1} m in ΔS (of {:.0})",
        largest("psi", "difference"),
        largest("psi", "first_order"),
        largest("dV", "difference"),
        largest("dV", "first_order"),
        largest("dS", "difference"),
        largest("dS", "first_order"),
    );
    assert!(flat.contains(&quoted), "README.md should quote {quoted}");
}

#[test]
fn eval_warns_past_the_small_attitude_bound_and_refuses_an_overflow() {
    let rins = std::fs::read_to_string("scenarios/rins-tactical.toml").unwrap();
    let run = |name: &str, text: &str| {
        let path = write(name, text);
        rotmod(&["eval", "--scenario", path.to_str().unwrap()])
    };
    // A gyro bias of 1e300 rad/s: psi of 1.6e300 rad, stated, not silent,
    // its numbers readable (the degrees were a 300-digit integer and the
    // time 17 digits: hostile try of issue 18).
    let (code, _, err) = run(
        "huge.toml",
        &rins.replace("bias = [4.8481368e-6,", "bias = [1e300,"),
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("warning:")
            && err.contains("|psi| reaches 3.183e300 rad (1.824e302 deg) at t = 5 s")
            && err.contains("(more than that effect itself;"),
        "{err}"
    );
    // Past the largest f64: exit 2.
    let (code, _, err) = run(
        "overflow.toml",
        &rins.replace("bias = [4.8481368e-6,", "bias = [1e307,"),
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a finite number"), "{err}");
    // Within the bound: no warning (max |psi| 0.0173 rad of 1 deg/h over an
    // hour, the rins IMU without its scale errors, G1y*w*T being 0.23 rad).
    let (code, _, err) = run(
        "small.toml",
        &rins.replace(
            "scale = [1.0e-4, -1.0e-4, 1.0e-4]",
            "scale = [0.0, 0.0, 0.0]",
        ),
    );
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("|psi| reaches"), "{err}");
}
