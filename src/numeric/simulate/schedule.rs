//! What limits the samples per turn of a simulated rotation schedule:
//! [`fastest_turn`]. The walk in time is
//! `Cursor`; the simulation's
//! integrand is its own (simulate.rs), independent of the closed forms and
//! of the quadrature.

use crate::model::schedule::Schedule;

/// The fastest turn of `schedule`, rad/s (`None` when it only dwells): what
/// limits the samples per period of a simulation, as ω does for continuous
/// rotation.
pub fn fastest_turn(schedule: &Schedule) -> Option<f64> {
    schedule
        .stages()
        .iter()
        .map(|s| s.rate().abs())
        .filter(|rate| *rate > 0.0)
        .reduce(f64::max)
}
