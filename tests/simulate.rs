//! The time-domain simulation against the closed forms, and its noise.

mod chi_square;
mod chi_square_closed_form;
mod cli;
mod closed_form;
mod maxima;
mod parallel;
mod schedule;
mod stats;

use nalgebra::Matrix3;
use rotmod::Scenario;
use rotmod::Variant;
use rotmod::derive;
use rotmod::model::frames::{AngleTreatment, Model, Periods};
use rotmod::model::schedule::Schedule;
use rotmod::model::sources::Source;
use rotmod::numeric::forms::evaluate::ClosedForms;
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::simulate::Simulation;
use rotmod::numeric::simulate::ensemble::monte_carlo;
use rotmod::numeric::simulate::sampling::{Sampling, SimulateError};
use rotmod::numeric::simulate::{SeriesRequest, simulate};

/// The errors `p` on `schedule` for `duration` s, noise-free, as a scenario
/// [`Simulation`] runs (the errors of `p` copied field by field; `p.rate`
/// is not used, the stages set the rates).
pub(crate) fn schedule_scenario(
    p: &Parameters<f64>,
    schedule: &Schedule,
    duration: f64,
) -> Scenario {
    Scenario {
        name: "schedule".to_string(),
        platform: rotmod::Platform::Schedule(schedule.clone()),
        angle_error: p.angle_error,
        errors: [
            (
                Source::Bias,
                Matrix3::from_diagonal(&p.axes(Source::Bias).into()),
            ),
            (
                Source::ScaleFactor,
                Matrix3::from_diagonal(&p.axes(Source::ScaleFactor).into()),
            ),
            (
                Source::NonOrthogonality,
                Matrix3::from_fn(|i, j| {
                    if i == j {
                        0.0
                    } else {
                        p.matrix(Source::NonOrthogonality)[i][j]
                    }
                }),
            ),
        ]
        .into(),
        acceleration: p.acceleration.into(),
        duration,
        noise: None,
        navigation: None,
        gyro_mount: None,
        gyro_noise: None,
    }
}

/// (ΔV(T), ΔS(T)) of [`Simulation`] on `schedule` with the errors `p`, at
/// `sample_rate` Hz: its last sample, at T exactly.
pub(crate) fn simulated_schedule_end(
    p: &Parameters<f64>,
    schedule: &Schedule,
    model: Model,
    duration: f64,
    sample_rate: f64,
) -> Result<([f64; 3], [f64; 3]), SimulateError> {
    let scenario = schedule_scenario(p, schedule, duration);
    let sampling = Sampling::new(duration, sample_rate)?;
    let last = Simulation::new(&scenario, model, &sampling, 0)?
        .last()
        .expect("a sampling has at least the sample at t = 0");
    assert_eq!(last.time, duration, "the last sample falls on T");
    last.check_finite()?;
    Ok((last.velocity, last.position))
}

fn scenario(rate: f64, duration: f64, noise: &str) -> Scenario {
    let text = format!(
        "name = 'test'\n[platform]\nrate = {rate}\nangle_error = 0.002\n\
         [accelerometers]\nbias = [0.023, -0.004, 0.013]\nscale = [3e-4, -2e-4, 5e-4]\n\
         nonorthogonality = {{ xy = 1e-4, xz = -2e-4, yx = 3e-4, yz = 1e-4, zx = 2e-4, zy = -1e-4 }}\n\
         [motion]\nacceleration = [0.3, 9.81, -0.2]\n[run]\nduration = {duration}\n{noise}"
    );
    Scenario::parse(&text, "test.toml").unwrap()
}

/// The closed forms at the scenario's T.
fn closed(s: &Scenario, model: Model) -> ([f64; 3], [f64; 3]) {
    let forms: ClosedForms = ClosedForms::new(&derive(Variant::new(
        model,
        AngleTreatment::Exact,
        Periods::Any,
    )));
    forms.eval(&|v| s.value(v)).unwrap()
}

#[test]
fn trapezoidal_simulation_converges_at_second_order() {
    // Error at T against the closed forms for 25, 50, 100, 200 Hz: halving
    // the step divides it by 4. The observed order must lie in [1.9, 2.1].
    // T = 200.013 s is a whole number of steps at none of the rates: the
    // shorter last step must end at exactly T for the order to hold (a run
    // ending at 200 s has an error that does not shrink with the step).
    for model in [Model::Paper, Model::Complete] {
        for duration in [200.0, 200.013] {
            let s = scenario(0.63, duration, "");
            let (_, cs) = closed(&s, model);
            let error = |rate: f64| {
                let series =
                    simulate(&s, model, rate, SeriesRequest { points: 2, run: 0 }).unwrap();
                assert_eq!(*series.time.last().unwrap(), duration);
                let end = series.position.last().unwrap();
                (0..3).map(|i| (end[i] - cs[i]).abs()).fold(0.0, f64::max)
            };
            let errors: Vec<f64> = [25.0, 50.0, 100.0, 200.0].into_iter().map(error).collect();
            for pair in errors.windows(2) {
                let order = (pair[0] / pair[1]).log2();
                assert!(
                    (1.9..=2.1).contains(&order),
                    "{model:?} T {duration}: {errors:?}"
                );
            }
        }
    }
}

#[test]
fn a_run_shorter_than_a_step_is_an_error() {
    let s = scenario(0.63, 5400.0, "");
    let e = simulate(
        &s,
        Model::Complete,
        1e-9,
        SeriesRequest { points: 2, run: 0 },
    )
    .unwrap_err();
    assert!(matches!(e, SimulateError::NoStep { .. }), "{e}");
    insta::assert_snapshot!(e, @"sample rate 0.000000001 Hz: the step 1/rate = 999999999.9999999 s is longer than the run (T = 5400 s), no step fits; the rate must be at least 1/T = 0.00018518518518518518 Hz");
    // 0.001 Hz: five whole steps, then 400 s to T.
    let series = simulate(
        &s,
        Model::Complete,
        0.001,
        SeriesRequest { points: 7, run: 0 },
    )
    .unwrap();
    assert_eq!(
        series.time,
        [0.0, 1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 5400.0]
    );
}

#[test]
fn the_stated_harmonic_error_is_the_actual_one() {
    // A rotating bias alone (paper model, A_P = 0): ΔA_P is a pure harmonic
    // at ω, whose trapezoidal integral is x·cot x times the exact one at
    // every sample (x = ωh/2), so the relative error of ΔV(T) is the one
    // `harmonic_error` states, up to rounding (tolerance 1e-9 relative to
    // an error of ~3%), and that of ΔS_x, the oscillating channel, too.
    let text = "name = 'harmonic'\n[platform]\nrate = 0.63\nangle_error = 0.0\n\
        [accelerometers]\nbias = [0.023, 0.0, 0.0]\nscale = [0.0, 0.0, 0.0]\n\
        nonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }\n\
        [motion]\nacceleration = [0.0, 0.0, 0.0]\n[run]\nduration = 37.0\n";
    let s = Scenario::parse(text, "harmonic.toml").unwrap();
    let rate = 1.0; // ≈ 10 samples per period
    let (dv_error, ds_error) = Sampling::new(s.duration, rate)
        .unwrap()
        .harmonic_error(s.rate().unwrap())
        .unwrap();
    let (cv, cs) = closed(&s, Model::Paper);
    let series = simulate(&s, Model::Paper, rate, SeriesRequest { points: 2, run: 0 }).unwrap();
    let (v, p) = (series.velocity[1], series.position[1]);
    for i in [0, 2] {
        approx::assert_relative_eq!(1.0 - v[i] / cv[i], dv_error, max_relative = 1e-9);
    }
    approx::assert_relative_eq!(1.0 - p[0] / cs[0], ds_error, max_relative = 1e-9);
    // Against (ωh)²/12, 3.3% here: 1 − x·cot x = x²/3 + x⁴/45 + …, the
    // second term (ωh)²/60 = 0.7% of the first; tolerance 1e-2.
    approx::assert_relative_eq!(dv_error, 0.63f64.powi(2) / 12.0, max_relative = 1e-2);
}

#[test]
fn exactly_the_points_asked_for() {
    // Before: 7 points gave 9 rows and 200 gave 201.
    let s = scenario(0.63, 5400.0, "");
    for points in [2, 7, 200, 5401] {
        let series = simulate(&s, Model::Complete, 1.0, SeriesRequest { points, run: 0 }).unwrap();
        assert_eq!(series.time.len() as u64, points);
        assert_eq!(series.time[0], 0.0);
        assert_eq!(*series.time.last().unwrap(), 5400.0);
    }
    assert!(matches!(
        simulate(
            &s,
            Model::Complete,
            1.0,
            SeriesRequest { points: 1, run: 0 }
        ),
        Err(SimulateError::TooFewPoints { points: 1 })
    ));
    assert!(matches!(
        simulate(
            &s,
            Model::Complete,
            1.0,
            SeriesRequest {
                points: 5402,
                run: 0
            }
        ),
        Err(SimulateError::TooManyPoints { samples: 5401, .. })
    ));
}

#[test]
fn the_simulated_run_matches_the_closed_forms() {
    // 90 min at 1000 Hz, the paper's run: the trapezoidal error is
    // ~h²·T·|ΔA''|/12 ~ 1e-8 m; tolerance 1e-6 relative.
    let s = scenario(0.63, 5400.0, "");
    let (cv, cs) = closed(&s, Model::Complete);
    let series = simulate(
        &s,
        Model::Complete,
        1000.0,
        SeriesRequest { points: 10, run: 0 },
    )
    .unwrap();
    let (v, p) = (
        series.velocity.last().unwrap(),
        series.position.last().unwrap(),
    );
    for i in 0..3 {
        approx::assert_relative_eq!(v[i], cv[i], max_relative = 1e-6);
        approx::assert_relative_eq!(p[i], cs[i], max_relative = 1e-6);
    }
    assert_eq!(*series.time.last().unwrap(), 5400.0);
    assert_eq!(series.time.len(), 10);
}

#[test]
fn velocity_random_walk_spreads_as_sqrt_t() {
    // Static platform, white noise only: σ(ΔV(T)) = N·√T with N in m/s/√s.
    // 400 runs estimate σ to ±1/√800 ≈ 3.5%; tolerance 15% (4 σ).
    let noise = "[noise]\nvelocity_random_walk = 0.6\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 7\n";
    let s = scenario(0.0, 100.0, noise);
    let spread = monte_carlo(&s, Model::Paper, 100.0, 400).unwrap();
    let expected = 0.6 / 60.0 * 100f64.sqrt();
    for x in spread.velocity.sd.unwrap() {
        assert!((x / expected - 1.0).abs() < 0.15, "{x} vs {expected}");
    }
    // The check can fail: without noise there is no spread.
    let quiet = scenario(0.0, 100.0, "");
    let sd = monte_carlo(&quiet, Model::Paper, 100.0, 20)
        .unwrap()
        .velocity
        .sd
        .unwrap();
    assert!(sd.iter().all(|x| *x < 1e-12), "{sd:?}");
}

#[test]
fn a_monte_carlo_of_no_run_is_an_error_and_of_one_has_no_spread() {
    // Before: 0 runs gave NaN means, 1 run a spread of 0.
    let noise = "[noise]\nvelocity_random_walk = 0.6\nbias_instability = 1e-4\ncorrelation_time = 30.0\nbias_random_walk = 0.0\nseed = 7\n";
    let s = scenario(0.63, 10.0, noise);
    assert_eq!(
        monte_carlo(&s, Model::Paper, 100.0, 0),
        Err(SimulateError::NoRuns)
    );
    let one = monte_carlo(&s, Model::Paper, 100.0, 1).unwrap();
    assert_eq!(
        (one.runs, one.velocity.sd, one.position.sd),
        (1, None, None)
    );
    // Its mean is that run's end, the series' last row: the same numbers.
    let run = simulate(&s, Model::Paper, 100.0, SeriesRequest { points: 2, run: 0 }).unwrap();
    assert_eq!(one.velocity.mean, run.velocity[1]);
    assert_eq!(one.position.mean, run.position[1]);
}

#[test]
fn noise_errors_name_the_key() {
    let bad = "[noise]\nvelocity_random_walk = -1.0\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 1\n";
    let text = format!(
        "name = 'x'\n[platform]\nrate = 0.0\nangle_error = 0.0\n[accelerometers]\nbias = [0.0, 0.0, 0.0]\nscale = [0.0, 0.0, 0.0]\nnonorthogonality = {{ xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n[motion]\nacceleration = [0.0, 0.0, 0.0]\n[run]\nduration = 1.0\n{bad}"
    );
    let err = Scenario::parse(&text, "n.toml").unwrap_err();
    insta::assert_snapshot!(err, @"n.toml: key `noise.velocity_random_walk` = -1: must be >= 0");
}

/// The simulation holds a scenario built in code to the file's rules, as
/// `rotmod::evaluate` does: a rate of −1 was simulated with Ok, and T = 0
/// was named as the sample rate's fault.
#[test]
fn simulate_refuses_a_scenario_built_in_code_that_a_file_could_not_hold() {
    use rotmod::Platform;
    let mut s = Scenario::paper_experiment();
    s.platform = Platform::Continuous(-1.0);
    let request = SeriesRequest { points: 2, run: 0 };
    let key_of = |e: SimulateError| match e {
        SimulateError::Invalid(e) => e.key,
        other => panic!("not refused as invalid: {other:?}"),
    };
    let err = simulate(&s, Model::Complete, 10.0, request).unwrap_err();
    assert_eq!(
        err.to_string(),
        "scenario key `platform.rate` = -1: must be >= 0 (reverse the axis to rotate the other way)"
    );
    let sampling = Sampling::new(s.duration, 10.0).unwrap();
    let simulation = Simulation::new(&s, Model::Complete, &sampling, 0).err();
    assert_eq!(simulation.map(key_of).as_deref(), Some("platform.rate"));
    let runs = monte_carlo(&s, Model::Complete, 10.0, 2).unwrap_err();
    assert_eq!(key_of(runs), "platform.rate");
    let mut s = Scenario::paper_experiment();
    s.duration = 0.0;
    let err = simulate(&s, Model::Complete, 10.0, request).unwrap_err();
    assert_eq!(key_of(err), "run.duration");
}
