//! The gyro part of [`evaluate`](crate::numeric::evaluation::evaluate)
//! (issue 18): for a scenario with a `[gyroscopes]` table, ψ(T), the
//! gyro-induced ΔV(T), ΔS(T) that the evaluation adds to the
//! accelerometers', and max |ψ_i| over [0, T] with its time, from the
//! gyro channel's closed forms ([`GyroForms`]).

use crate::algebra::symbol::Var;
use crate::model::gyro::Mount;
use crate::model::scenario::Scenario;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::numeric::forms::gyro::GyroForms;
use crate::numeric::forms::run_maximum::{RunMaximum, RunMaximumError};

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
    /// The gyro-induced part of ΔV(T), m/s (included in the evaluation's
    /// `velocity_error`).
    pub velocity_error: [f64; 3],
    /// The gyro-induced part of ΔS(T), m (included in `position_error`).
    pub position_error: [f64; 3],
}

/// Why the gyro part could not be evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum GyroEvaluationError {
    /// The schedule's exact forms cannot be derived (or are refused for
    /// their size: the gyro channel has no quadrature fallback here).
    Forms(ScheduleDerivationError),
    /// A value of the forms is missing from the scenario.
    MissingValue,
}

/// The gyro part of `scenario`'s evaluation at its T; `None` without a
/// `[gyroscopes]` table.
pub fn evaluate_gyro(scenario: &Scenario) -> Result<Option<GyroEvaluation>, GyroEvaluationError> {
    let Some(mount) = scenario.gyro_mount else {
        return Ok(None);
    };
    let forms = GyroForms::new(&scenario.platform, mount).map_err(GyroEvaluationError::Forms)?;
    let value = |v: &Var| scenario.value(v);
    let bound = forms
        .bind(&value)
        .ok_or(GyroEvaluationError::MissingValue)?;
    let [psi, v, s] = bound.eval(scenario.duration);
    Ok(Some(GyroEvaluation {
        mount,
        attitude_error: psi.into(),
        attitude_maxima: bound.attitude_maxima(scenario.duration),
        velocity_error: v.into(),
        position_error: s.into(),
    }))
}
