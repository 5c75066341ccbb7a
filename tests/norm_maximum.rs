//! `rotmod::numeric::forms::norm_maximum::run_horizontal_maxima` (the max of |(ΔV_x, ΔV_z)| and
//! |(ΔS_x, ΔS_z)| over [0, T] that `schemes` prints) against a dense scan
//! of the whole run written here: the norm at 64 samples a period of the
//! fastest turn, refined by golden section (`maximum_abs`), for runs past
//! the 1e4 periods of the scan the table used to stop at ("-").
//!
//! Tolerance: 1e-9 relative to the largest norm, as tests/run_maximum.rs:
//! both refine a two-sample bracket to 3e-13 of its width, so each value is
//! the peak to rounding; the scan evaluates the forms at t itself, whose
//! phase ωt carries up to about 1e-10 rad of f64 rounding at these runs.

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::forms::maximum::maximum_abs;
use rotmod::numeric::forms::norm_maximum::run_horizontal_maxima;
use rotmod::numeric::forms::schedule::PlatformForms;

const TOLERANCE: f64 = 1e-9;

fn forms(s: &Scenario, dphi: f64) -> PlatformForms {
    PlatformForms::new(
        &s.platform,
        Model::Complete,
        rotmod::model::frames::AngleTreatment::Exact,
        dphi,
    )
    .unwrap()
}

/// The dense scan of the two norms over [0, T].
fn scanned(forms: &PlatformForms, s: &Scenario) -> [f64; 2] {
    let value = |v: &rotmod::algebra::symbol::Var| s.value(v);
    let errors = forms.with_values(&value).unwrap();
    let errors = &errors;
    let norm = |q: usize| {
        move |t: f64| {
            let (v, p) = errors(t).unwrap();
            let e = if q == 0 { v } else { p };
            e[0].hypot(e[2])
        }
    };
    [0, 1].map(|q| maximum_abs(&norm(q), 0.0, s.duration, forms.scan_rate()).value)
}

fn agrees(s: &Scenario) {
    let forms = forms(s, s.angle_error);
    let found = run_horizontal_maxima(&forms, &|v| s.value(v), s.duration).unwrap();
    let dense = scanned(&forms, s);
    for q in 0..2 {
        assert!(
            (found[q].value - dense[q]).abs() <= TOLERANCE * dense[q],
            "norm {q}: {:?} against the scan's {}",
            found[q],
            dense[q]
        );
        assert!(
            (0.0..=s.duration).contains(&found[q].time),
            "{:?}",
            found[q]
        );
    }
}

fn stim300(duration: f64) -> Scenario {
    let text = std::fs::read_to_string("scenarios/paper-stim300.toml")
        .unwrap()
        .replacen("duration = 5400.0", &format!("duration = {duration:?}"), 1);
    Scenario::parse(&text, "paper-stim300.toml").unwrap()
}

#[test]
fn schemes_finds_the_maxima_of_a_27_8_hour_run() {
    // Before: the continuous and reversing rows and the scenario's own row
    // printed '-' for both maxima of the paper's scenario at 1e5 s
    // (10 027 periods of 0.63 rad/s, past the scan's 1e4).
    let s = stim300(100_000.0);
    let own = rotmod::output::reports::schemes::own_platform_figures(&s, Model::Complete, 1e9)
        .unwrap()
        .0;
    let mut rows = vec![("own".to_string(), own, s.platform.clone())];
    for scheme in rotmod::model::schedule::schemes::shipped_schemes() {
        if scheme.name == "continuous" || scheme.name == "reversing" {
            let f =
                rotmod::output::reports::schemes::figures(&s, &scheme, Model::Complete).unwrap();
            rows.push((scheme.name.clone(), f, scheme.platform.clone()));
        }
    }
    assert_eq!(rows.len(), 3);
    for (name, f, platform) in rows {
        let mut with = s.clone();
        with.platform = platform;
        let dense = scanned(&forms(&with, 0.0), &with);
        for (found, d) in [(f.velocity_max, dense[0]), (f.position_max, dense[1])] {
            assert!(
                (found - d).abs() <= TOLERANCE * d,
                "{name}: {found} against the scan's {d}"
            );
        }
    }
}

fn with_platform(platform: &str, duration: f64) -> Scenario {
    let errors = std::fs::read_to_string("scenarios/tactical-grade.toml").unwrap();
    let errors = &errors[errors.find("[accelerometers]").unwrap()..];
    let errors = &errors[..errors.find("[run]").unwrap()];
    Scenario::parse(
        &format!("name = 'x'\n{platform}\n{errors}\n[run]\nduration = {duration:?}\n"),
        "test.toml",
    )
    .unwrap()
}

#[test]
fn slow_rotation_and_a_slow_schedule_to_1e9_s() {
    // Turns slow enough for a dense scan of 1e9 s: rotation at 1e-4 rad/s
    // (15 915 periods) and 90° in 2e4 s between dwells of 2e4 s (25 000
    // cycles of the schedule, a super-cycle of four).
    agrees(&with_platform(
        "[platform]\nrate = 1e-4\nangle_error = 1e-3",
        1e9,
    ));
    agrees(&with_platform(
        "[platform]\nangle_error = 0.0
[[platform.stage]]
axis = 'y'
angle = 90.0
duration = 2e4
dwell_before = 0.0
dwell_after = 2e4",
        1e9,
    ));
}

#[test]
fn a_static_platform_and_a_run_shorter_than_a_period() {
    agrees(&with_platform(
        "[platform]\nrate = 0.0\nangle_error = 0.0",
        1e5,
    ));
    agrees(&with_platform(
        "[platform]\nrate = 0.63\nangle_error = 1e-3",
        7.0,
    ));
}
