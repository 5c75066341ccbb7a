//! A schedule's ΔV(T), ΔS(T) by the double-double schedule quadrature
//! ([`integrate_schedule`]), for a schedule whose exact forms are refused
//! (a field of cos(kπ/M) too large, as for 0.5° or 3° steps or 359.5°; a
//! net rotation of no finite order; a super-cycle too long to derive).
//!
//! **Accuracy.** The Gauss–Legendre rule is exact to below double-double
//! rounding on each piece (quadrature.rs), so the error is the rounding of
//! the sums: about [`DD_ROUNDING`] of the errors' scale per integrand
//! value and per cycle step (R_cᵏ carries k roundings), and then the f64
//! rounding of the result. [`QuadratureValues::accuracy`] states
//! max(f64 rounding, work × [`DD_ROUNDING`]) relative to the errors' scale.
//!
//! **Work.** One integrand value per node (24 per 360° of each turn, one
//! per dwell) over a cycle and over the partial last one, plus one step of
//! 3×3 algebra per cycle when R_c is not a quarter-turn rotation
//! ([`quadrature_work`]). Past the caller's limit it is refused, not
//! waited on.
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::model::frames::{Model, AngleTreatment};
//! use rotmod::numeric::proof::quadrature_fallback::quadrature_at_end;
//! let text = std::fs::read_to_string("scenarios/schemes/indexing-4.toml").unwrap()
//!     .replace("angle = 90.0", "angle = 90.5");
//! let s = Scenario::parse(&text, "x.toml").unwrap();
//! let q = quadrature_at_end(&s, Model::Complete, AngleTreatment::Exact, 1e7).unwrap();
//! assert!(q.accuracy < 1e-15);
//! ```

use crate::model::frames::{AngleTreatment, Model};
use crate::model::scenario::Scenario;
use crate::model::schedule::{Motion, Schedule};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::quadrature::NODES;
use crate::numeric::proof::schedule_orientation::{ScheduleOrientation, ScheduleRunError};
use crate::numeric::proof::schedule_quadrature::integrate_schedule;
use crate::numeric::real::dd::DoubleDouble;

/// The relative rounding of one double-double operation, 2⁻¹⁰⁴ ≈ 5e-32,
/// taken as 1e-31 for the few operations of one integrand value or step.
pub const DD_ROUNDING: f64 = 1e-31;

/// The default limit of [`quadrature_work`] for `eval` (`--max-quadrature-work`):
/// about 10 s of one core in a release build.
pub const MAX_QUADRATURE_WORK: f64 = 1e7;

/// ΔV(T), ΔS(T) by quadrature, with the accuracy it is known to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadratureValues {
    /// ΔV(T), m/s, x y z.
    pub velocity: [f64; 3],
    /// ΔS(T), m, x y z.
    pub position: [f64; 3],
    /// The error bound relative to the errors' scale (module docs).
    pub accuracy: f64,
    /// The work, integrand values and cycle steps ([`quadrature_work`]).
    pub work: f64,
}

/// Why the quadrature was not run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum QuadratureError {
    /// The scenario has no schedule.
    #[error("the scenario has no [[platform.stage]] schedule")]
    NotASchedule,
    /// More work than the limit.
    #[error(
        "the schedule quadrature would take {work:.3e} steps (integrand values and cycles), more than the limit of {limit:.0e}; raise it with --max-quadrature-work, or shorten the run or the stages' angles"
    )]
    TooMuchWork {
        /// The estimated work.
        work: f64,
        /// The limit given.
        limit: f64,
    },
    /// The orientation could not be built.
    #[error(transparent)]
    Run(#[from] ScheduleRunError),
}

/// Integrand values and cycle steps of [`integrate_schedule`] for
/// `schedule` over `duration` s (see the module docs).
pub fn quadrature_work(
    schedule: &Schedule,
    duration: f64,
    angle_error: f64,
    angle: AngleTreatment,
) -> Result<f64, ScheduleRunError> {
    let orientation = ScheduleOrientation::<f64>::new(schedule, angle_error, angle)?;
    let nodes: f64 = schedule
        .segments()
        .iter()
        .map(|s| match s.motion {
            Motion::Dwell | Motion::Turn { angle: 0.0, .. } => 1.0,
            #[allow(clippy::cast_precision_loss)] // NODES = 24
            Motion::Turn { angle, .. } => (angle.abs() / 360.0).ceil().max(1.0) * NODES as f64,
        })
        .sum();
    let cycles = duration / schedule.cycle();
    #[allow(clippy::cast_precision_loss)] // an order is at most 4
    let steps = orientation.order().map_or(cycles, |n| n as f64);
    Ok(2.0 * nodes + steps)
}

/// ΔV(T), ΔS(T) of the scenario's schedule by double-double quadrature,
/// refused past `work_limit` ([`quadrature_work`]).
pub fn quadrature_at_end(
    scenario: &Scenario,
    model: Model,
    angle: AngleTreatment,
    work_limit: f64,
) -> Result<QuadratureValues, QuadratureError> {
    let schedule = scenario.schedule().ok_or(QuadratureError::NotASchedule)?;
    let work = quadrature_work(schedule, scenario.duration, scenario.angle_error, angle)?;
    // A NaN work or limit is refused too.
    if work.partial_cmp(&work_limit) != Some(std::cmp::Ordering::Less) && work != work_limit {
        return Err(QuadratureError::TooMuchWork {
            work,
            limit: work_limit,
        });
    }
    let (v, s) = integrate_schedule(
        &Parameters::<DoubleDouble>::of_scenario(scenario),
        schedule,
        model,
        angle,
        DoubleDouble::from(scenario.duration),
    )?;
    Ok(QuadratureValues {
        velocity: v.map(DoubleDouble::leading),
        position: s.map(DoubleDouble::leading),
        accuracy: (f64::EPSILON / 2.0).max(work * DD_ROUNDING),
        work,
    })
}
