//! Issue 20's eval items: the quadrature where the exact forms are refused
//! for their size (bounded, the flag named), the scenario's own row in
//! `schemes --scenario` under the same rules, and messages that point the
//! right way.

use nalgebra::Vector3;
use rotmod::Platform;
use rotmod::Scenario;
use rotmod::model::frames::{AngleTreatment, Model};
use rotmod::model::noise::Noise;
use rotmod::numeric::forms::schedule::PlatformForms;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::proof::quadrature_fallback::quadrature_at_end;

use crate::cli::rotmod;

const ERRORS: &str = "
[accelerometers]
bias = [9.8e-3, 4.9e-3, -7.4e-3]
scale = [3.0e-4, -2.0e-4, 1.5e-4]
nonorthogonality = { xy = 1.0e-4, xz = -2.0e-4, yx = 1.5e-4, yz = 0.5e-4, zx = -1.0e-4, zy = 2.0e-4 }
[motion]
acceleration = [0.05, 9.81, -0.03]
";

const NOISE: &str = "
[noise]
velocity_random_walk = 0.07
bias_instability = 5.0e-4
correlation_time = 300.0
bias_random_walk = 0.0
seed = 2026
";

/// One stage about y by `angle` degrees in 1 s, then 9 s of dwell; an
/// hour.
fn step(angle: &str, noise: bool) -> String {
    format!(
        "name = 'step {angle}'
[platform]
angle_error = 0.0
[[platform.stage]]
axis = 'y'
angle = {angle}
duration = 1.0
dwell_before = 0.0
dwell_after = 9.0
{ERRORS}{}
[run]
duration = 3600.0
",
        if noise { NOISE } else { "" }
    )
}

fn write(name: &str, text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("rotmod-eval-rules-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn the_quadrature_agrees_with_the_exact_forms() {
    // Where both exist, the fallback and the exact forms are independent
    // routes (Gauss–Legendre in double-double; the symbolic forms in f64):
    // 1e-12 of the largest error, as the f64 evaluation of 180 cycles'
    // forms rounds to about 1e-14 of its largest term.
    for file in [
        "scenarios/schemes/reversing.toml",
        "scenarios/schemes/four-stage-180.toml",
        "scenarios/examples/indexing-8.toml",
    ] {
        let text = std::fs::read_to_string(file).unwrap();
        let s = Scenario::parse(&text, file).unwrap();
        let q = quadrature_at_end(&s, Model::Complete, AngleTreatment::Exact, 1e7).unwrap();
        let forms = PlatformForms::new(
            &s.platform,
            Model::Complete,
            AngleTreatment::Exact,
            s.angle_error,
        )
        .unwrap();
        let (v, p) = forms.eval(&|x| s.value(x), s.duration).unwrap();
        let exact = [v[0], v[1], v[2], p[0], p[1], p[2]];
        let by_quadrature = [q.velocity, q.position].concat();
        for (block, range) in [(0, 0..3), (1, 3..6)] {
            let scale = exact[range.clone()]
                .iter()
                .map(|x| x.abs())
                .fold(0.0, f64::max);
            for c in range {
                assert!(
                    (exact[c] - by_quadrature[c]).abs() <= 1e-12 * scale,
                    "{file} {block} {c}: {} against {}",
                    exact[c],
                    by_quadrature[c]
                );
            }
        }
        assert!(q.accuracy <= 1e-15, "{q:?}");
    }
}

#[test]
fn eval_falls_back_to_the_quadrature_for_fine_steps() {
    // Before: a 0.5° step, 359.5° and 51.4285714° (no finite decimal of
    // 180/M) were refused with exit 2, noise included.
    for angle in ["0.5", "359.5", "51.4285714"] {
        let path = write(&format!("step-{angle}.toml"), &step(angle, true));
        let (code, out, err) = rotmod(&["eval", "--scenario", &path]);
        assert_eq!(code, 0, "{angle}: {err}");
        assert!(
            out.contains("values at T    by the double-double schedule quadrature, to about 1e-16 of the errors' scale: the exact forms are refused ("),
            "{out}"
        );
        // The noise is there, its 1σ beside each value.
        assert!(
            out.lines()
                .any(|l| l.starts_with("dS_x") && l.contains('±')),
            "{out}"
        );
        assert!(
            out.contains(
                "note: max |error| over [0, T] not computed: the schedule's exact forms are refused"
            ),
            "{out}"
        );
        // And where warnings go: a dropped maximum is not an exit 0 in
        // silence on stderr (before: nothing there).
        assert!(
            err.contains("warning: ") && err.contains("max |error| over [0, T] not computed"),
            "{angle}: {err}"
        );
        let (code, json, _) = rotmod(&["eval", "--scenario", &path, "--format", "json"]);
        assert_eq!(code, 0);
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        let q = &v["values_at_end"];
        assert_eq!(q["method"], "double-double schedule quadrature");
        assert!(q["accuracy"].as_f64().unwrap() <= 1e-15, "{q}");
        // The values are the quadrature's: to 4e-16 relative, as serde_json
        // (without its float_roundtrip feature) may read a printed double
        // back one ulp off.
        let s = Scenario::parse(&step(angle, true), "x").unwrap();
        let expected = quadrature_at_end(&s, Model::Complete, AngleTreatment::Exact, 1e7).unwrap();
        let close = |json: &serde_json::Value, x: f64| {
            let y = json.as_f64().unwrap();
            assert!((y - x).abs() <= 4e-16 * x.abs(), "{y} against {x}");
        };
        for axis in 0..3 {
            close(&v["dV"][axis], expected.velocity[axis]);
            close(&v["dS"][axis], expected.position[axis]);
        }
    }
}

#[test]
fn the_quadrature_is_bounded_and_names_the_flag_that_lifts_it() {
    let path = write("step-work.toml", &step("0.5", false));
    for command in ["eval", "schemes"] {
        let (code, _, err) =
            rotmod(&[command, "--scenario", &path, "--max-quadrature-work", "100"]);
        assert_eq!(code, 2, "{command}: {err}");
        assert!(
            err.contains("the schedule quadrature would take 4.100e2 steps (integrand values and cycles), more than the limit of 1e2; raise it with --max-quadrature-work"),
            "{command}: {err}"
        );
    }
    let (code, _, err) = rotmod(&["eval", "--scenario", &path, "--max-quadrature-work", "1000"]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn schemes_gives_the_scenarios_own_platform_as_a_row() {
    // Before: only the six shipped schemes; the scenario's platform, even
    // one eval refused, was not in the table.
    let (code, out, err) = rotmod(&["schemes", "--scenario", "scenarios/schemes/reversing.toml"]);
    assert_eq!(code, 0, "{err}");
    let row = |name: &str| {
        out.lines()
            .rev()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("{name}: {out}"))
            .trim_start_matches(name)
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    // reversing.toml's own platform is the reversing scheme, and its errors
    // are the scheme's: the same row (a determinism check of one path).
    assert_eq!(row("(this scenario's own platform)"), row("reversing"));
    // A 0.5° step: its values at T by the quadrature, its max '-', said.
    let path = write("step-schemes.toml", &step("0.5", false));
    let (code, out, err) = rotmod(&["schemes", "--scenario", &path]);
    assert_eq!(code, 0, "{err}");
    let own = out
        .lines()
        .find(|l| l.starts_with("(this scenario's own platform)"))
        .unwrap_or_else(|| panic!("{out}"));
    assert_eq!(
        own.split_whitespace().filter(|t| *t == "-").count(),
        2,
        "{own}"
    );
    assert!(out.contains("the scenario's own platform: its exact forms are refused for their size, its values at T are by the double-double schedule quadrature"), "{out}");
    // Without --scenario, the six shipped schemes alone.
    let (_, out, _) = rotmod(&["schemes"]);
    assert!(!out.contains("own platform)"), "{out}");
}

#[test]
fn a_stage_key_is_named_with_its_index() {
    // Before: "missing field `dwell_after` in [platform]", then
    // "missing field `dwell_after` in platform.stage[3]": the key's own
    // dotted path is what the value messages print.
    let text = std::fs::read_to_string("scenarios/schemes/four-stage-180.toml").unwrap();
    let fourth = text.match_indices("dwell_after").nth(3).unwrap().0;
    let end = fourth + text[fourth..].find('\n').unwrap();
    let missing = format!("{}{}", &text[..fourth], &text[end + 1..]);
    let err = Scenario::parse(&missing, "a.toml").unwrap_err().to_string();
    assert!(
        err.starts_with("a.toml:") && err.contains(": missing key `platform.stage[3].dwell_after`"),
        "{err}"
    );
    assert!(!err.contains(" in platform.stage[3]"), "named twice: {err}");
    let typed = format!("{}dwell_after = 'x'{}", &text[..fourth], &text[end..]);
    let err = Scenario::parse(&typed, "a.toml").unwrap_err().to_string();
    assert!(
        err.contains("expected f64 in platform.stage[3]: `dwell_after = 'x'`"),
        "{err}"
    );
    // A plain table keeps its header.
    let bad = text.replace("angle_error = 0.0", "angle_error = 'x'");
    let err = Scenario::parse(&bad, "a.toml").unwrap_err().to_string();
    assert!(err.contains("in [platform]:"), "{err}");
}

#[test]
fn an_empty_name_is_refused_by_name() {
    // Before: accepted, and every output opened with a blank line.
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml").unwrap();
    let first = text.lines().next().unwrap();
    for name in ["''", "'  '"] {
        let edited = text.replacen(first, &format!("name = {name}"), 1);
        let err = Scenario::parse(&edited, "a.toml").unwrap_err().to_string();
        assert!(err.starts_with("a.toml: key `name` = "), "{err}");
        assert!(
            err.ends_with("must not be empty: a name titles every output"),
            "{err}"
        );
    }
}

#[test]
fn the_noise_advice_fits_the_platform() {
    // Before: "shorten the run or the stages' angles" for continuous
    // rotation, which has no stages.
    let noise = Noise {
        velocity_random_walk: Vector3::zeros(),
        bias_instability: Vector3::zeros(),
        correlation_time: Vector3::zeros(),
        bias_random_walk: Vector3::repeat(1e-6),
        seed: 1,
    };
    let err = noise_covariance(&Platform::Continuous(100.0), &noise, 1e25)
        .unwrap_err()
        .to_string();
    assert!(
        err.ends_with("shorten the run or lower platform.rate"),
        "{err}"
    );
    assert!(!err.contains("stages"), "{err}");
}

#[test]
fn a_rate_read_as_the_nearest_double_is_said_where_it_shows() {
    // 0.63 rad/s is 0.63000000000000000444 as a double: at 1e12 s the phase
    // is 4.4e-6 rad from the decimal's, said; at 5400 s (2.4e-14 rad) not.
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml").unwrap();
    let long = write(
        "rate-long.toml",
        &text.replace("duration = 5400.0", "duration = 1e12"),
    );
    let (code, _, err) = rotmod(&["eval", "--scenario", &long]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("platform.rate = 0.63 is used as the nearest double, 0.6300000000000000044408921, not the exact decimal: at T the phase differs from the decimal's by 4.44e-6 rad"),
        "{err}"
    );
    let (code, _, err) = rotmod(&["eval", "--scenario", "scenarios/paper-stim300.toml"]);
    assert_eq!(code, 0);
    assert!(!err.contains("nearest double"), "{err}");
}

/// A scenario of the paper's experiment whose platform is `platform`.
fn paper_with(platform: &str, duration: f64) -> String {
    format!(
        "name = \"fast\"\n[platform]\nangle_error = 0.0\n{platform}\n\
         [accelerometers]\nbias = [0.023, 0.0, 0.013]\nscale = [0.0, 0.0, 0.0]\n\
         nonorthogonality = {{ xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n\
         [motion]\nacceleration = [0.0, 9.81, 0.0]\n[run]\nduration = {duration:?}\n"
    )
}

fn eval_json(text: &str, name: &str) -> (i32, serde_json::Value, String) {
    let path = std::env::temp_dir().join(format!("rotmod-{name}-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let (code, out, err) = rotmod(&[
        "eval",
        "--scenario",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let _ = std::fs::remove_file(&path);
    (
        code,
        serde_json::from_str(&out).unwrap_or(serde_json::Value::Null),
        err,
    )
}

/// A stage of 1e20° in 10 000 s (ω = 1.7e14 rad/s) was refused as NaN, as
/// was the same rate: the series the search and the segments use where
/// |ωτ| < 1 had coefficients b_k = p·ω^n that overflow (ω^24 = inf, and
/// inf·0 at τ = 0 is NaN), though each term b_k·τ^k is tiny there.
#[test]
fn a_huge_rate_evaluates_as_a_stage_and_as_a_rate() {
    let (d0x, d0z) = (0.023_f64, 0.013_f64);
    let stage = "[[platform.stage]]\naxis = \"y\"\nangle = 1e20\nduration = 10000.0\n\
                 dwell_before = 0.0\ndwell_after = 0.0";
    let (code, json, err) = eval_json(&paper_with(stage, 10000.0), "huge-stage");
    assert_eq!(code, 0, "{err}");
    // The paper's (24) at Δφ = 0 with θ = ωT, reduced exactly: 1e20° is
    // 280° modulo 360° (an integer), ω = 1e20° / 1e4 s.
    let theta = ((10u128.pow(20) % 360) as f64).to_radians();
    let w = 1e20_f64.to_radians() / 1e4;
    let want = [
        (d0z * (theta.cos() - 1.0) + d0x * theta.sin()) / w,
        (d0x * (1.0 - theta.cos()) + d0z * theta.sin()) / w,
    ];
    let dv = &json["dV"];
    for (got, want) in [dv[0].as_f64().unwrap(), dv[2].as_f64().unwrap()]
        .into_iter()
        .zip(want)
    {
        // f64 rounding of ω and of the trigonometry at 280°: 1e-12 relative.
        assert!((got - want).abs() <= 1e-12 * want.abs(), "{got} vs {want}");
    }
    // The same rate: its values and maxima are numbers. |ΔV_x| = |D0z·cos θ
    // + D0x·sin θ − D0z|/ω peaks at (√(D0x² + D0z²) + D0z)/ω.
    let (code, json, err) = eval_json(&paper_with(&format!("rate = {w:?}"), 5400.0), "huge-rate");
    assert_eq!(code, 0, "{err}");
    let peak = json["max_abs"]["dV"][0]["value"].as_f64().unwrap();
    let want = (d0x.hypot(d0z) + d0z) / w;
    // Golden section to 3e-13 of the bracket: the value is f64-exact to 1e-9.
    assert!((peak - want).abs() <= 1e-9 * want, "{peak} vs {want}");
}

/// `stages` stages about y alternating +90° and −90° (1 s of turn, 2 s of
/// dwell each), T = 3600 s.
fn alternating(stages: usize) -> String {
    let stage = |angle: &str| {
        format!(
            "[[platform.stage]]\naxis = 'y'\nangle = {angle}\nduration = 1.0\ndwell_before = 0.0\ndwell_after = 2.0\n"
        )
    };
    let pair = stage("90.0") + &stage("-90.0");
    format!(
        "name = '{stages} stages'\n[platform]\nangle_error = 0.0\n{}{ERRORS}[run]\nduration = 3600.0\n",
        pair.repeat(stages / 2)
    )
}

/// 720 stages, more than the 128 the exact derivation takes: eval gives
/// the values at T by the quadrature (it refused with exit 2, and no flag
/// lifted it). The same motion as 2 stages repeated, whose exact forms
/// are the independent reference. Tolerance 1e-12 of the largest |value|:
/// the quadrature is stated to 1e-16 of the errors' scale, the exact forms
/// evaluated in f64 at T carry a few ulps of their sums of 600 cycles.
#[test]
fn eval_takes_720_stages_by_the_quadrature() {
    let values = |path: &str| -> (String, Vec<f64>) {
        let (code, json, err) = rotmod(&["eval", "--scenario", path, "--format", "json"]);
        assert_eq!(code, 0, "{path}: {err}");
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        let all = ["dV", "dS"]
            .iter()
            .flat_map(|key| {
                (0..3)
                    .map(|i| v[key][i].as_f64().unwrap())
                    .collect::<Vec<_>>()
            })
            .collect();
        (v["values_at_end"]["method"].to_string(), all)
    };
    let many = write("stages-720.toml", &alternating(720));
    let two = write("stages-2.toml", &alternating(2));
    let (method, by_quadrature) = values(&many);
    assert_eq!(method, "\"double-double schedule quadrature\"");
    let (_, exact) = values(&two);
    let scale = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (q, e) in by_quadrature.iter().zip(&exact) {
        assert!((q - e).abs() <= 1e-12 * scale, "{q} against {e}");
    }
    let (code, out, err) = rotmod(&["eval", "--scenario", &many]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("by the double-double schedule quadrature")
            && out.contains("720 stages, more than the 128 the exact derivation takes"),
        "{out}"
    );
}

#[test]
fn schemes_refuses_and_warns_of_its_own_platform_as_eval_does() {
    // Before: rate = 1e27 printed the own-platform row with exit 0, where
    // eval exits 2 (the phase at T resolved to about 0.36 rad), and 1e19
    // gave no warning of its phase (hostile-17b item 6).
    let text = include_str!("../scenarios/tactical-grade.toml");
    let rate = |r: &str| {
        let line = text
            .lines()
            .find(|l| l.starts_with("rate ="))
            .expect("a rate line");
        write(
            &format!("rate-{r}.toml"),
            &text.replace(line, &format!("rate = {r}")),
        )
    };
    let path = rate("1e27");
    for command in ["eval", "schemes"] {
        let (code, out, err) = rotmod(&[command, "--scenario", &path]);
        assert_eq!(code, 2, "{command}: {err}");
        assert!(out.is_empty(), "{command}: {out}");
        assert!(err.contains("the phase at T"), "{command}: {err}");
    }
    let path = rate("1e19");
    let (code, _, eval_err) = rotmod(&["eval", "--scenario", &path]);
    assert_eq!(code, 0, "{eval_err}");
    let (code, _, err) = rotmod(&["schemes", "--scenario", &path]);
    assert_eq!(code, 0, "{err}");
    let phase = |e: &str| {
        e.lines()
            .any(|l| l.contains("warning") && l.contains("the phase at T"))
    };
    assert!(phase(&eval_err), "{eval_err}");
    assert!(phase(&err), "{err}");
}
