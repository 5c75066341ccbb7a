//! The gyro part of [`evaluate`](crate::numeric::evaluation::evaluate)
//! (issue 18): for a scenario with a `[gyroscopes]` table, ψ(T), the
//! gyro-induced ΔV(T), ΔS(T) that the evaluation adds to the
//! accelerometers', and max |ψ_i| over [0, T] with its time, from the
//! gyro channel's closed forms ([`GyroForms`]); for a schedule whose exact
//! forms are refused for their size, the values at T by the double-double
//! gyro quadrature, as the accelerometers' evaluation does.

use nalgebra::Vector3;

use crate::algebra::symbol::Var;
use crate::model::frames::{AngleTreatment, Model};
use crate::model::gyro::Mount;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::model::schedule::derivation::ScheduleDerivation;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::numeric::forms::gyro::GyroForms;
use crate::numeric::forms::run_maximum::{RunMaximum, RunMaximumError};
use crate::numeric::proof::gyro_quadrature::{GyroRunError, integrate_gyro_schedule};
use crate::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Real;

/// The gyros' part of an evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct GyroEvaluation {
    /// Where the gyros sit.
    pub mount: Mount,
    /// ψ(T), rad, instrument frame: the small rotation for which the
    /// computed block-to-P transform is (I + [ψ×])·C(T)ᵀ.
    pub attitude_error: [f64; 3],
    /// max |ψ_i| over [0, T], x y z, with its first time; or why not.
    pub attitude_maxima: Result<[RunMaximum; 3], RunMaximumError>,
    /// [`largest_attitude`](Self::largest_attitude)'s angle and time.
    largest_angle: (f64, f64),
    /// The gyro-induced part of ΔV(T), m/s (included in the evaluation's
    /// `velocity_error`).
    pub velocity_error: [f64; 3],
    /// The gyro-induced part of ΔS(T), m (included in `position_error`).
    pub position_error: [f64; 3],
}

impl GyroEvaluation {
    /// The largest |ψ| found over [0, T] and its time: the rotation's
    /// angle (not a component's: ψ = (0.097, −0.097, 0.097) is 0.168 rad)
    /// at T and where each component peaks, never less than the largest
    /// component; at T alone where the maxima were not computed.
    pub fn largest_attitude(&self) -> (f64, f64) {
        self.largest_angle
    }
}

/// |ψ|, scaled so that 1e300 rad does not overflow; `None` when it is not
/// a finite number.
fn angle(psi: &Vector3<f64>) -> Option<f64> {
    let most = psi.amax();
    let angle = if most > 0.0 {
        most * (psi / most).norm()
    } else {
        0.0
    };
    angle.is_finite().then_some(angle)
}

/// [`GyroEvaluation::largest_attitude`] from the maxima, ψ(T) and, where
/// the forms give it, ψ at any t.
fn largest_angle(
    maxima: &Result<[RunMaximum; 3], RunMaximumError>,
    at_end: [f64; 3],
    duration: f64,
    psi_at: Option<&dyn Fn(f64) -> Vector3<f64>>,
) -> (f64, f64) {
    let components: Vec<(f64, f64)> = match maxima {
        Ok(m) => m.iter().map(|m| (m.value, m.time)).collect(),
        Err(_) => at_end.map(|x| (x.abs(), duration)).to_vec(),
    };
    let mut angles: Vec<(f64, f64)> = Vec::new();
    angles.extend(angle(&at_end.into()).map(|a| (a, duration)));
    if let (Some(psi_at), Ok(m)) = (psi_at, maxima) {
        angles.extend(
            m.iter()
                .filter_map(|m| Some((angle(&psi_at(m.time))?, m.time))),
        );
    }
    (components.into_iter().chain(angles))
        .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best })
}

/// Why the gyro part could not be evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum GyroEvaluationError {
    /// The schedule's exact forms cannot be derived (or are refused for
    /// their size: the gyro channel has no quadrature fallback here).
    Forms(ScheduleDerivationError),
    /// A value of the forms is missing from the scenario.
    MissingValue,
    /// The exact forms are refused for their size, and the quadrature
    /// cannot be run either.
    Quadrature(GyroRunError),
}

/// The gyro part of `scenario`'s evaluation at its T; `None` without a
/// `[gyroscopes]` table.
pub fn evaluate_gyro(scenario: &Scenario) -> Result<Option<GyroEvaluation>, GyroEvaluationError> {
    evaluate_gyro_forms(scenario).map(|g| g.map(|(g, _)| g))
}

/// [`evaluate_gyro`] with the gyro channel's forms it used, for the
/// maxima of ΔV, ΔS over [0, T] with the gyros
/// ([`run_maxima_with_gyros`](crate::numeric::forms::gyro_maxima::run_maxima_with_gyros));
/// `None` for the forms where they are refused for their size and the
/// values at T are the quadrature's.
pub fn evaluate_gyro_forms(
    scenario: &Scenario,
) -> Result<Option<(GyroEvaluation, Option<GyroForms>)>, GyroEvaluationError> {
    evaluate_gyro_forms_with(scenario, None)
}

/// [`evaluate_gyro_forms`] given the derivation of the scenario's schedule
/// where the caller has it (for the accelerometers' forms, any model):
/// the gyros' forms take its segments' geometry rather than derive the
/// schedule again.
pub fn evaluate_gyro_forms_with(
    scenario: &Scenario,
    schedule: Option<&ScheduleDerivation>,
) -> Result<Option<(GyroEvaluation, Option<GyroForms>)>, GyroEvaluationError> {
    let Some(mount) = scenario.gyro_mount else {
        return Ok(None);
    };
    let derived = match (schedule, &scenario.platform, mount) {
        (Some(d), Platform::Schedule(_), Mount::Block) => Ok(GyroForms::of_schedule(d)),
        _ => GyroForms::new(&scenario.platform, mount),
    };
    let forms = match derived {
        Ok(forms) => forms,
        // Refused for their size, not for the scenario (a stage of 25.1°):
        // the values at T by the double-double quadrature. Its work is that
        // of the accelerometers' fallback over the same segments, which
        // `evaluate` has bounded before it comes here.
        Err(refused) if refused.is_size_limit() => {
            return by_quadrature(scenario, mount)
                .map(|g| Some((g, None)))
                .map_err(|e| e.unwrap_or(GyroEvaluationError::Forms(refused)));
        }
        Err(e) => return Err(GyroEvaluationError::Forms(e)),
    };
    let value = |v: &Var| scenario.value(v);
    let bound = forms
        .bind(&value)
        .ok_or(GyroEvaluationError::MissingValue)?;
    let [psi, v, s] = bound.eval(scenario.duration);
    let attitude_maxima = bound.attitude_maxima(scenario.duration);
    let psi_at = |t: f64| bound.eval(t)[0];
    let evaluation = GyroEvaluation {
        mount,
        attitude_error: psi.into(),
        largest_angle: largest_angle(
            &attitude_maxima,
            psi.into(),
            scenario.duration,
            Some(&psi_at),
        ),
        attitude_maxima,
        velocity_error: v.into(),
        position_error: s.into(),
    };
    Ok(Some((evaluation, Some(forms))))
}

/// The gyro part at T by the double-double gyro quadrature of a schedule,
/// the accelerometers' errors left out (they are the evaluation's own):
/// `Err(None)` for a platform that is not a schedule.
fn by_quadrature(
    scenario: &Scenario,
    mount: Mount,
) -> Result<GyroEvaluation, Option<GyroEvaluationError>> {
    let Platform::Schedule(schedule) = &scenario.platform else {
        return Err(None);
    };
    type D = DoubleDouble;
    let mut accel = Parameters::<D>::zero(0.0);
    accel.acceleration = [0, 1, 2].map(|i| D::from_f64(scenario.acceleration[i]));
    let gyro = GyroErrors::<D>::of_scenario(scenario);
    let proof_mount = match mount {
        Mount::Block => GyroMount::Block,
        Mount::Platform => GyroMount::Platform,
    };
    // With the accelerometers' errors zero, the model and the angle
    // treatment change nothing.
    let e = integrate_gyro_schedule(
        &accel,
        &gyro,
        schedule,
        proof_mount,
        Model::Complete,
        AngleTreatment::Exact,
        D::from_f64(scenario.duration),
    )
    .map_err(|e| Some(GyroEvaluationError::Quadrature(e)))?;
    let f = |v: [D; 3]| v.map(|x| x.to_f64());
    let at_end = f(e.attitude);
    let attitude_maxima = Err(RunMaximumError::ByQuadrature);
    Ok(GyroEvaluation {
        mount,
        attitude_error: at_end,
        largest_angle: largest_angle(&attitude_maxima, at_end, scenario.duration, None),
        attitude_maxima,
        velocity_error: f(e.velocity),
        position_error: f(e.position),
    })
}
