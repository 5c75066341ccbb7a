//! Values whose closed-form terms cancel: A_P's terms of the complete model
//! at large |A_P| or T, which left `eval` 301 000 km off in dS_x with exit 0
//! (hostile try of issue 17). The reference is the paper's model: with
//! Δφ = 0 the complete model equals it exactly, and a bias-only run of the
//! paper's model has no A_P term to cancel.

use rotmod::model::frames::Model;
use rotmod::numeric::warnings::Warning;
use rotmod::{EvaluationError, Options, Scenario, evaluate};

/// slow-rotation.toml (a bias, Δφ = 0), its noise left out, with a_x and T.
fn bias_run(a_x: f64, duration: f64) -> Scenario {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/slow-rotation.toml");
    let mut scenario = Scenario::load(std::path::Path::new(path)).unwrap();
    scenario.noise = None;
    scenario.acceleration.x = a_x;
    scenario.duration = duration;
    scenario
}

fn with(model: Model) -> Options {
    Options {
        model,
        ..Options::default()
    }
}

/// |a − b| within `rel` of the larger.
fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn cancelling_accelerations_give_the_paper_models_values_and_maxima() {
    // Before: dV_x −1.96875 for −1.97363 (A = 1e10 m/s², 7200 s) and dS_x
    // −1300301348864 for −1300000000034 (A = 10 m/s², 1e12 s).
    for (a_x, duration) in [(10.0, 1e12), (10.0, 1e9), (1e10, 7200.0)] {
        let scenario = bias_run(a_x, duration);
        let paper = evaluate(&scenario, &with(Model::Paper)).unwrap();
        let complete = evaluate(&scenario, &with(Model::Complete)).unwrap();
        let case = format!("a_x = {a_x}, T = {duration}");
        // 1e-11: each side is resolved to 1e-12 of its scale (RESOLVED_TO),
        // the paper's f64 forms to about 1e-14; the phase of 1e12 s at
        // 0.01 rad/s carries its rounding warning, the same on both sides.
        for i in 0..3 {
            let (p, c) = (paper.velocity_error[i], complete.velocity_error[i]);
            assert!(close(p, c, 1e-11), "{case}: dV[{i}] {c} vs {p}");
            let (p, c) = (paper.position_error[i], complete.position_error[i]);
            assert!(close(p, c, 1e-11), "{case}: dS[{i}] {c} vs {p}");
        }
        if duration == 1e12 {
            // The search of the maxima in double precision compares values
            // whose bound is 9.5e-2 of their scale there, and 1.6e9 periods
            // are past the double-double search: refused, with the reason
            // (before, they were given with exit 0 from the same blind search
            // that gave hostile-17b's 817 m for 8985 m).
            let reason = complete.maxima.unwrap_err().to_string();
            assert!(reason.contains("cannot see them"), "{case}: {reason}");
            continue;
        }
        let (p, c) = (
            paper.maxima.unwrap(),
            complete.maxima.unwrap_or_else(|e| panic!("{case}: {e}")),
        );
        for i in 0..3 {
            // The maxima's values at the f64 search's times: 1e-9, the
            // search's own refinement of the time.
            let (pv, cv) = (p.velocity_error[i].value, c.velocity_error[i].value);
            assert!(close(pv, cv, 1e-9), "{case}: max |dV[{i}]| {cv} vs {pv}");
            let (ps, cs) = (p.position_error[i].value, c.position_error[i].value);
            assert!(close(ps, cs, 1e-9), "{case}: max |dS[{i}]| {cs} vs {ps}");
        }
        assert!(
            !complete
                .warnings
                .iter()
                .any(|w| matches!(w, Warning::Rounding(_))),
            "{case}: resolved, so nothing to say: {:?}",
            complete.warnings
        );
    }
}

#[test]
fn an_acceleration_that_cancels_past_double_double_is_refused() {
    // Before: dV_x = 0.0 at T with exit 0 (and max |dV_x| 3.942).
    let refused = evaluate(&bias_run(1e100, 7200.0), &with(Model::Complete)).unwrap_err();
    let EvaluationError::Unresolved(rounding) = &refused else {
        panic!("{refused}")
    };
    assert_eq!((rounding.quantity, rounding.axis), ("dV", 'x'));
    assert!(
        refused.to_string().contains("may be off by up to"),
        "{refused}"
    );
    // The paper's model has no A_P term: the same run is answered.
    assert!(evaluate(&bias_run(1e100, 7200.0), &with(Model::Paper)).is_ok());
}

/// Accelerometers without error, the natural way to look at one gyro
/// parameter alone: their part is 0 (to a rounding of 1e-26), and the run
/// is answered with the gyros' part (it was refused, "dV_x at T = 0 may be
/// off by up to 1.6e-26": hostile try of issue 18), with and without gyros.
#[test]
fn accelerometers_without_error_are_answered() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/rins-tactical.toml");
    let mut scenario = Scenario::load(std::path::Path::new(path)).unwrap();
    for source in rotmod::model::sources::Source::ALL {
        scenario.errors.insert(source, nalgebra::Matrix3::zeros());
    }
    let with_gyros = evaluate(&scenario, &Options::default()).unwrap();
    let gyro = with_gyros.gyro.as_ref().unwrap();
    for i in 0..3 {
        // 1e-12: the accelerometers' part is a rounding of 1e-26 m/s.
        let (total, part) = (with_gyros.velocity_error[i], gyro.velocity_error[i]);
        assert!(
            (total - part).abs() <= 1e-12 * part.abs().max(1e-12),
            "dV[{i}] {total} vs {part}"
        );
    }
    scenario.gyro_mount = None;
    for source in rotmod::model::sources::Source::GYROSCOPES {
        scenario.errors.remove(&source);
    }
    let without = evaluate(&scenario, &Options::default()).unwrap();
    assert!(
        without.velocity_error.iter().all(|v| v.abs() < 1e-20),
        "{without:?}"
    );
}

#[test]
fn a_maximum_the_double_precision_search_cannot_see_is_searched_in_double_double() {
    // Before: max |dS_x| = 816.81 m at 628.3 s, below |dS_x(T)| = 8874.5 m
    // beside it, with exit 0 and no warning, where the paper's model, equal
    // to the complete one at Δφ = 0 and with no A_P term to cancel, gives
    // 8984.95 m at 6911.5 s (hostile try of issue 17).
    let scenario = bias_run(5e13, 7200.0);
    let paper = evaluate(&scenario, &with(Model::Paper)).unwrap();
    let complete = evaluate(&scenario, &with(Model::Complete)).unwrap();
    let (p, c) = (paper.maxima.unwrap(), complete.maxima.unwrap());
    for i in 0..3 {
        // 1e-9: the golden-section refinement of each search's time.
        let (pv, cv) = (p.velocity_error[i].value, c.velocity_error[i].value);
        assert!(close(pv, cv, 1e-9), "max |dV[{i}]| {cv} vs {pv}");
        let (ps, cs) = (p.position_error[i].value, c.position_error[i].value);
        assert!(close(ps, cs, 1e-9), "max |dS[{i}]| {cs} vs {ps}");
    }
}

#[test]
fn a_maximum_neither_search_can_give_is_refused_with_its_reason() {
    // 1e9 s at 0.01 rad/s: 1.6e6 periods, past the double-double search's
    // limit, at an A_P whose terms the double precision search cannot see.
    let scenario = bias_run(5e13, 1e9);
    match evaluate(&scenario, &with(Model::Complete)) {
        Ok(e) => {
            let reason = e.maxima.unwrap_err().to_string();
            assert!(reason.contains("cannot see them"), "{reason}");
        }
        // Refused at T already is also no silent answer.
        Err(EvaluationError::Unresolved(_)) => {}
        Err(other) => panic!("{other}"),
    }
}

#[test]
fn a_simulation_whose_subtraction_loses_the_errors_is_refused() {
    // Before: A_P = 1e14 m/s² gave dV_x 0.2809 for 0.4310 and 1e100 gave
    // 9.9e83 m/s, exit 0 and no warning (hostile try of issue 17); the
    // library's simulate returned Ok at 1e300.
    use rotmod::numeric::simulate::sampling::SimulateError;
    use rotmod::numeric::simulate::{SeriesRequest, simulate};
    for a_x in [1e14, 1e100, 1e300] {
        let mut scenario = bias_run(a_x, 20.0);
        scenario.noise = None;
        let request = SeriesRequest { points: 2, run: 0 };
        let refused = simulate(&scenario, Model::Complete, 100.0, request).unwrap_err();
        assert!(
            matches!(refused, SimulateError::Cancellation { .. }),
            "{a_x}: {refused}"
        );
    }
    // A_P = 10 m/s²: the rounding is 4e-12 of the bias simulated; run.
    let scenario = bias_run(10.0, 20.0);
    let request = SeriesRequest { points: 2, run: 0 };
    assert!(simulate(&scenario, Model::Complete, 100.0, request).is_ok());
}
