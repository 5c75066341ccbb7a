//! Where a simulation is on a rotation schedule: a cursor that walks the
//! schedule forward in time, shared by the scenario simulation
//! ([`Simulation`](crate::numeric::simulate::Simulation)) and the
//! deterministic schedule run
//! ([`simulate_schedule`](crate::numeric::simulate::schedule::simulate_schedule)).

use nalgebra::Matrix3;

use crate::model::frames::AngleTreatment;
use crate::model::schedule::Schedule;
use crate::numeric::proof::schedule_orientation::{ScheduleOrientation, ScheduleRunError};

/// Walks the schedule forward in time: the current cycle, its start matrix
/// R_cᵏ and the current segment, so each sample costs one segment
/// evaluation and no search. [`Simulation`](crate::numeric::simulate::Simulation)
/// uses it for a schedule scenario, noise included.
#[derive(Clone, Debug)]
pub(crate) struct Cursor {
    orientation: ScheduleOrientation<f64>,
    cycle: u64,
    start: Matrix3<f64>,
    segment: usize,
}

impl Cursor {
    /// The cursor at t = 0 of `schedule` with the angle error `angle_error`
    /// (C̃ exact, (14)): an error for Δφ ≠ 0 with a turn off y.
    pub(crate) fn new(schedule: &Schedule, angle_error: f64) -> Result<Cursor, ScheduleRunError> {
        Ok(Cursor {
            orientation: ScheduleOrientation::new(schedule, angle_error, AngleTreatment::Exact)?,
            cycle: 0,
            start: Matrix3::identity(),
            segment: 0,
        })
    }

    /// (C, C̃) at t, no earlier than the previous call's t.
    pub(crate) fn at(&mut self, t: f64) -> (Matrix3<f64>, Matrix3<f64>) {
        let o = &self.orientation;
        let length = o.cycle();
        let mut tau = t - self.cycle as f64 * length;
        while tau >= length {
            self.cycle += 1;
            self.start *= o.net_rotation();
            self.segment = 0;
            tau = t - self.cycle as f64 * length;
        }
        let segments = o.segments();
        while self.segment + 1 < segments.len() && tau >= segments[self.segment + 1].start {
            self.segment += 1;
        }
        let s = &segments[self.segment];
        let local = (tau - s.start).clamp(0.0, s.length);
        let (c, back) = s.at(local);
        (c * self.start, self.start.transpose() * back)
    }
}
