//! Rotation schedules: a cycle of stages, each a dwell, a turn about one of
//! the block's own axes at a constant rate, and a dwell, repeated until the
//! run ends. The data here is plain numbers, shared by the exact derivation
//! and by the numeric proof, which each build C(t) from it their own way.
//!
//! Semantics (the scenario's `[[platform.stage]]`):
//! - C(t) maps instrument coordinates to block coordinates: f_B = C(t)·A_P;
//!   the schedule starts at C = I and its stages repeat cyclically;
//! - during a turn that starts from C_start, C(t) = R_axis(θ(t))·C_start,
//!   θ going linearly from 0 to `angle` over `duration` (composition about
//!   the block's own axis, as PSINS's `attrottt`); R_x, R_y, R_z are the
//!   right-handed rotations, R_y being C (12);
//! - a run may end anywhere in a cycle.
//!
//! ```
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::model::schedule::{Schedule, Stage};
//! let s = Schedule::new(vec![
//!     Stage { axis: Axis::Y, angle: 180.0, duration: 30.0, dwell_before: 30.0, dwell_after: 30.0 },
//!     Stage { axis: Axis::Y, angle: -180.0, duration: 30.0, dwell_before: 30.0, dwell_after: 30.0 },
//! ]).unwrap();
//! assert_eq!(s.cycle(), 180.0);
//! assert_eq!(s.segments().len(), 6);
//! ```

use crate::algebra::symbol::Axis;

pub mod derivation;
pub mod exact;
pub mod gyro;
pub mod schemes;
pub mod shapes;

/// How the block moves: the paper's continuous rotation about y, or a
/// schedule of stages.
#[derive(Clone, Debug, PartialEq)]
pub enum Platform {
    /// Continuous rotation about y at ω rad/s (0: static), eq. (10).
    Continuous(f64),
    /// A cycle of stages, repeated.
    Schedule(Schedule),
}

/// One stage: dwell, turn, dwell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// The block's own axis turned about.
    pub axis: Axis,
    /// The turn, degrees, signed (right-handed about `axis`).
    pub angle: f64,
    /// Seconds spent turning, at the constant rate angle/duration.
    pub duration: f64,
    /// Seconds held still before the turn.
    pub dwell_before: f64,
    /// Seconds held still after it.
    pub dwell_after: f64,
}

impl Stage {
    /// The turn's rate, rad/s (0 for a stage with no turn).
    pub fn rate(&self) -> f64 {
        if self.duration > 0.0 {
            self.angle.to_radians() / self.duration
        } else {
            0.0
        }
    }

    /// Seconds the stage lasts.
    pub fn length(&self) -> f64 {
        self.dwell_before + self.duration + self.dwell_after
    }
}

/// What the block does during a segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// Held still.
    Dwell,
    /// Turning about `axis` by `angle` degrees over the segment.
    Turn {
        /// The block's own axis.
        axis: Axis,
        /// Degrees, signed.
        angle: f64,
    },
}

/// A piece of the cycle on which C(t) is constant or turns at one rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// The stage it belongs to (0-based).
    pub stage: usize,
    /// Start, seconds from the start of the cycle.
    pub start: f64,
    /// Length, seconds, > 0.
    pub length: f64,
    /// Dwell or turn.
    pub motion: Motion,
}

/// A schedule that is not a schedule, with the key at fault.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScheduleError {
    /// Neither a rate nor stages.
    #[error(
        "platform: give `rate` (continuous rotation about y) or one or more `[[platform.stage]]` tables"
    )]
    Missing,
    /// No stage at all.
    #[error("platform.stage: the stage list is empty")]
    Empty,
    /// An axis that is not x, y or z.
    #[error("platform.stage[{stage}].axis = {value:?}: must be \"x\", \"y\" or \"z\"")]
    Axis {
        /// 0-based stage index.
        stage: usize,
        /// The value given.
        value: String,
    },
    /// A duration or dwell that is negative or not finite.
    #[error("platform.stage[{stage}].{key} = {value}: must be a finite number of seconds >= 0")]
    Time {
        /// 0-based stage index.
        stage: usize,
        /// `duration`, `dwell_before` or `dwell_after`.
        key: &'static str,
        /// The value given.
        value: f64,
    },
    /// An angle that is not finite.
    #[error("platform.stage[{stage}].angle = {value}: must be a finite number of degrees")]
    Angle {
        /// 0-based stage index.
        stage: usize,
        /// The value given.
        value: f64,
    },
    /// A turn of no duration.
    #[error(
        "platform.stage[{stage}]: angle = {angle} with duration = 0: a turn needs time (give a duration > 0, or angle = 0 for a pure dwell)"
    )]
    InstantTurn {
        /// 0-based stage index.
        stage: usize,
        /// The angle given.
        angle: f64,
    },
    /// A cycle of zero length.
    #[error("platform.stage: every duration and dwell is 0, so the cycle has no length")]
    NoTime,
}

/// The most stages the exact derivation takes (`derive_schedule` refuses
/// more; a schedule itself may have any number, as `simulate` takes them).
/// The shipped schemes have at most 16; the derivation holds about 2 MB of
/// forms per stage, so 128 stages take about 250 MB, and 1000 took 2.3 GB
/// before this limit.
pub const MAX_STAGES: usize = 128;

/// A cycle of stages, validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    stages: Vec<Stage>,
}

impl Schedule {
    /// Validates `stages` as a schedule.
    pub fn new(stages: Vec<Stage>) -> Result<Schedule, ScheduleError> {
        if stages.is_empty() {
            return Err(ScheduleError::Empty);
        }
        for (i, s) in stages.iter().enumerate() {
            for (key, value) in [
                ("duration", s.duration),
                ("dwell_before", s.dwell_before),
                ("dwell_after", s.dwell_after),
            ] {
                if !(value.is_finite() && value >= 0.0) {
                    return Err(ScheduleError::Time {
                        stage: i,
                        key,
                        value,
                    });
                }
            }
            if !s.angle.is_finite() {
                return Err(ScheduleError::Angle {
                    stage: i,
                    value: s.angle,
                });
            }
            if s.duration == 0.0 && s.angle != 0.0 {
                return Err(ScheduleError::InstantTurn {
                    stage: i,
                    angle: s.angle,
                });
            }
        }
        let schedule = Schedule { stages };
        if schedule.cycle() <= 0.0 {
            return Err(ScheduleError::NoTime);
        }
        Ok(schedule)
    }

    /// The stages, in order.
    pub fn stages(&self) -> &[Stage] {
        &self.stages
    }

    /// Seconds in one cycle.
    pub fn cycle(&self) -> f64 {
        self.stages.iter().map(Stage::length).sum()
    }

    /// True when every stage turns about y (or not at all): only then does
    /// the angle error Δφ keep its meaning (measured = true + Δφ about y).
    pub fn about_y_only(&self) -> bool {
        self.stages
            .iter()
            .all(|s| s.axis == Axis::Y || s.angle == 0.0)
    }

    /// The segments of one cycle, in order, zero-length ones left out.
    pub fn segments(&self) -> Vec<Segment> {
        let mut out = Vec::new();
        let mut start = 0.0;
        for (i, s) in self.stages.iter().enumerate() {
            let pieces = [
                (s.dwell_before, Motion::Dwell),
                (
                    s.duration,
                    Motion::Turn {
                        axis: s.axis,
                        angle: s.angle,
                    },
                ),
                (s.dwell_after, Motion::Dwell),
            ];
            for (length, motion) in pieces {
                if length > 0.0 {
                    out.push(Segment {
                        stage: i,
                        start,
                        length,
                        motion,
                    });
                    start += length;
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stage(angle: f64, duration: f64) -> Stage {
        Stage {
            axis: Axis::Y,
            angle,
            duration,
            dwell_before: 0.0,
            dwell_after: 0.0,
        }
    }

    #[test]
    fn bad_schedules_name_the_key() {
        let msg = |s: Vec<Stage>| Schedule::new(s).unwrap_err().to_string();
        assert_eq!(msg(vec![]), "platform.stage: the stage list is empty");
        assert_eq!(
            msg(vec![stage(90.0, 10.0), stage(90.0, -1.0)]),
            "platform.stage[1].duration = -1: must be a finite number of seconds >= 0"
        );
        assert!(
            msg(vec![stage(90.0, 0.0)])
                .starts_with("platform.stage[0]: angle = 90 with duration = 0")
        );
        assert_eq!(
            msg(vec![stage(f64::NAN, 1.0)]),
            "platform.stage[0].angle = NaN: must be a finite number of degrees"
        );
        assert_eq!(
            msg(vec![stage(0.0, 0.0)]),
            "platform.stage: every duration and dwell is 0, so the cycle has no length"
        );
    }

    #[test]
    fn a_dwell_only_stage_is_valid() {
        let s = Schedule::new(vec![Stage {
            dwell_before: 5.0,
            ..stage(0.0, 0.0)
        }])
        .unwrap();
        assert_eq!(s.segments().len(), 1);
        assert!(s.about_y_only());
    }
}
