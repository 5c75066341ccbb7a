//! `rotmod::numeric::forms::run_maximum::run_maxima`, the maximum over [0, T] from one period and the
//! growth law, against a brute-force dense scan of the whole run (the grid
//! search of `maximum_abs_each`, 64 samples a period of the fastest turn,
//! then a golden-section refinement) where that scan is affordable, T up
//! to 1e9 s.
//!
//! Tolerance of the comparisons: 1e-9 relative to the largest |error|.
//! Both refine a two-sample bracket to 3e-13 of its width, so each value is
//! the peak to rounding (it is quadratic in the time's error); the dense
//! scan evaluates the forms at t itself, whose phase ωt carries up to about
//! 1e-10 rad of f64 rounding at these runs, and in its sums of N periods'
//! drift an ulp of N·V_P per term. 1e-9 is ten times the larger.

use rotmod::Scenario;
use rotmod::numeric::forms::maximum::maximum_abs_each;
use rotmod::numeric::forms::run_maximum::{RunMaximum, run_maxima};
use rotmod::numeric::forms::schedule::PlatformForms;

const TOLERANCE: f64 = 1e-9;

fn scenario(text: &str) -> Scenario {
    Scenario::parse(text, "test.toml").unwrap()
}

const ERRORS: &str = "
[accelerometers]
bias = [9.8e-3, 4.9e-3, -7.4e-3]
scale = [3.0e-4, -2.0e-4, 1.5e-4]
nonorthogonality = { xy = 1.0e-4, xz = -2.0e-4, yx = 1.5e-4, yz = 0.5e-4, zx = -1.0e-4, zy = 2.0e-4 }
[motion]
acceleration = [0.05, 9.81, -0.03]
";

/// A scenario of `platform` (a TOML `[platform]` table and its stages),
/// the errors of reversing.toml, and a run of `duration` s.
fn with_platform(platform: &str, duration: f64) -> Scenario {
    scenario(&format!(
        "name = 'x'\n{platform}\n{ERRORS}\n[run]\nduration = {duration:?}\n"
    ))
}

/// The `[platform]` table of a schedule about y, a stage a row:
/// (angle in degrees, duration, dwell before, dwell after in s).
fn about_y(stages: &[(f64, f64, f64, f64)]) -> String {
    let mut text = "[platform]\nangle_error = 0.0".to_string();
    for (angle, duration, before, after) in stages {
        text += &format!(
            "\n[[platform.stage]]\naxis = 'y'\nangle = {angle:?}\nduration = {duration:?}\ndwell_before = {before:?}\ndwell_after = {after:?}"
        );
    }
    text
}

fn forms(s: &Scenario) -> PlatformForms {
    PlatformForms::new(
        &s.platform,
        rotmod::model::frames::Model::Complete,
        rotmod::model::frames::AngleTreatment::Exact,
        s.angle_error,
    )
    .unwrap()
}

/// The six errors at t from the forms themselves.
fn errors_at(forms: &PlatformForms, s: &Scenario, t: f64) -> [f64; 6] {
    let (v, p) = forms.eval(&|v| s.value(v), t).unwrap();
    [v[0], v[1], v[2], p[0], p[1], p[2]]
}

/// The brute-force scan of the whole run.
fn dense(forms: &PlatformForms, s: &Scenario) -> [rotmod::numeric::forms::maximum::Maximum; 6] {
    let value = |v: &rotmod::algebra::symbol::Var| s.value(v);
    let errors = forms.with_values(&value).unwrap();
    let all = |t: f64| {
        let (v, p) = errors(t).unwrap();
        [v[0], v[1], v[2], p[0], p[1], p[2]]
    };
    maximum_abs_each(&all, &|c, t| all(t)[c], 0.0, s.duration, forms.scan_rate())
}

/// `run_maxima` agrees with the dense scan, and each maximum's time gives
/// its value.
fn agrees(s: &Scenario) -> [RunMaximum; 6] {
    let forms = forms(s);
    let found = run_maxima(&forms, &|v| s.value(v), s.duration).unwrap();
    let scanned = dense(&forms, s);
    let scale = scanned.iter().map(|m| m.value).fold(0.0, f64::max);
    for c in 0..6 {
        let (f, d) = (found[c], scanned[c]);
        assert!(
            (f.value - d.value).abs() <= TOLERANCE * scale,
            "component {c}: {f:?} against the scan's {d:?}"
        );
        assert!((0.0..=s.duration).contains(&f.time), "{f:?}");
        let at = errors_at(&forms, s, f.time)[c].abs();
        assert!(
            (at - f.value).abs() <= TOLERANCE * scale,
            "component {c}: {f:?}, but {at} there"
        );
    }
    found
}

#[test]
fn continuous_rotation_past_the_old_scan_limit() {
    // The paper's rate for 40 h: 14 400 periods, past the 1e4 of the scan
    // that printed "-".
    let s = with_platform("[platform]\nrate = 0.63\nangle_error = 1e-3", 144_000.0);
    agrees(&s);
}

#[test]
fn reversing_past_three_and_a_half_hours() {
    let platform = about_y(&[(360.0, 10.0, 0.0, 0.0), (-360.0, 10.0, 0.0, 0.0)]);
    // 10 h and a part of a cycle.
    agrees(&with_platform(&platform, 36_007.5));
}

#[test]
fn a_fast_flip_between_long_dwells() {
    // A half turn in 1 s between dwells of an hour: the search of the whole
    // run must resolve the 1 s turn; 6 cycles.
    let platform = about_y(&[(180.0, 1.0, 0.0, 3600.0)]);
    agrees(&with_platform(&platform, 21_700.0));
}

#[test]
fn slow_schedules_and_rotation_to_1e9_s() {
    // Turns slow enough for a dense scan of 1e9 s: 90° in 2e4 s between
    // dwells of 2e4 s (6250 cycles, about 1.6e6 samples), and rotation at
    // 1e-4 rad/s (15 915 periods).
    let platform = about_y(&[(90.0, 2e4, 0.0, 2e4)]);
    agrees(&with_platform(&platform, 1e9));
    agrees(&with_platform(
        "[platform]\nrate = 1e-4\nangle_error = 0.0",
        1e9,
    ));
}

#[test]
fn a_static_platform_has_its_maximum_at_an_end_or_turning_point() {
    agrees(&with_platform(
        "[platform]\nrate = 0.0\nangle_error = 0.0",
        1e5,
    ));
}

#[test]
fn a_periodic_error_repeats_and_is_reported_at_its_first_time() {
    // A bias along x alone on the paper's turntable: ΔV_x = Δ0x·sin(ωt)/ω
    // is periodic, its peak Δ0x/ω first reached after a quarter turn; ΔS_x
    // drifts by Δ0x/ω·t.
    let s = scenario(
        "name = 'x'
[platform]
rate = 0.63
angle_error = 0.0
[accelerometers]
bias = [0.023, 0.0, 0.0]
scale = [0.0, 0.0, 0.0]
nonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }
[motion]
acceleration = [0.0, 9.81, 0.0]
[run]
duration = 1e9
",
    );
    let forms = forms(&s);
    let m = run_maxima(&forms, &|v| s.value(v), s.duration).unwrap();
    let period = std::f64::consts::TAU / 0.63;
    // 1e-15: the peak Δ0x/ω = 0.0365 is the closed form's at ωt = π/2,
    // rounded.
    assert!((m[0].value - 0.023 / 0.63).abs() <= 1e-15, "{:?}", m[0]);
    // The time to 1e-6 s: near a peak the value moves with the square of
    // the time's error, so the refinement finds the time to the square
    // root of the value's rounding, about 1e-8 of a period.
    assert!((m[0].time - period / 4.0).abs() < 1e-6, "{:?}", m[0]);
    let repeat = m[0].repeats_every.unwrap();
    assert!((repeat - period).abs() <= 1e-15 * period, "{repeat}");
    // ΔS_x = Δ0x·(1 − cos ωt)/ω² is periodic too (peak 2·Δ0x/ω² after
    // half a turn); ΔS_z drifts by Δ0x/ω·t: its maximum is at the end, and
    // does not repeat.
    assert!(m[3].repeats_every.is_some(), "{:?}", m[3]);
    assert!(
        (m[3].value - 2.0 * 0.023 / 0.63 / 0.63).abs() <= 1e-15,
        "{:?}",
        m[3]
    );
    assert_eq!(m[5].repeats_every, None);
    assert!((m[5].time - s.duration).abs() <= period, "{:?}", m[5]);
}

#[test]
fn at_1e9_s_the_maximum_is_the_first_or_last_periods() {
    // The growth law puts |ΔV|'s maximum in the first or the last whole
    // period (or the partial one): a dense scan of the first two and the
    // last three periods of 1e9 s at the paper's rate (1e8 periods) must
    // find the same values.
    let s = with_platform("[platform]\nrate = 0.63\nangle_error = 1e-3", 1e9);
    let forms = forms(&s);
    let m = run_maxima(&forms, &|v| s.value(v), s.duration).unwrap();
    let period = std::f64::consts::TAU / 0.63;
    let value = |v: &rotmod::algebra::symbol::Var| s.value(v);
    let errors = forms.with_values(&value).unwrap();
    let all = |t: f64| {
        let (v, p) = errors(t).unwrap();
        [v[0], v[1], v[2], p[0], p[1], p[2]]
    };
    let first = maximum_abs_each(&all, &|c, t| all(t)[c], 0.0, 2.0 * period, 0.63);
    let last = maximum_abs_each(
        &all,
        &|c, t| all(t)[c],
        s.duration - 3.0 * period,
        s.duration,
        0.63,
    );
    for c in 0..3 {
        let scanned = first[c].value.max(last[c].value);
        // 1e-9: as the module's tolerance; at 1e9 s the direct forms' phase
        // ωt = 6.3e8 rad is reduced in double-double (PHASE_EXACT_FROM).
        assert!(
            (m[c].value - scanned).abs() <= TOLERANCE * scanned,
            "component {c}: {:?} against {scanned}",
            m[c]
        );
    }
    // ΔS grows as T²: its maximum is at least |ΔS(T)|, to rounding.
    let end = errors_at(&forms, &s, s.duration);
    for c in 3..6 {
        assert!(m[c].value >= end[c].abs() * (1.0 - TOLERANCE), "{c}");
    }
}
