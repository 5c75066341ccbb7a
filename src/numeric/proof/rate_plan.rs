//! The block's motion as a walk of [`RateSegment`]s, for the gyro channel
//! of the numeric proof: continuous rotation about y (one segment per
//! period, every period starting at C = I) or a rotation schedule (the
//! segments of cycle 0, cycle k starting at R_cᵏ, from
//! [`ScheduleOrientation`]). On cycle k, C(τ) = C₀(τ)·Pₖ, so ω_rel, which
//! depends on dC/dt·Cᵀ = dC₀/dt·C₀ᵀ, is the same in every cycle.
//!
//! ```
//! use rotmod::numeric::proof::rate_plan::RatePlan;
//! let plan = RatePlan::<f64>::continuous(0.5, 100.0);
//! assert_eq!(plan.segments().len(), 1);
//! assert!((plan.cycle() - std::f64::consts::TAU / 0.5).abs() < 1e-15);
//! ```

use nalgebra::Matrix3;

use crate::model::frames::AngleTreatment;
use crate::model::schedule::{Motion, Schedule};
use crate::numeric::proof::gyro_rate::RateSegment;
use crate::numeric::proof::schedule_orientation::{ScheduleOrientation, ScheduleRunError};
use crate::numeric::real::scalar::Number;

/// C at the start of each cycle.
#[derive(Clone, Debug, PartialEq)]
enum CycleStarts<R> {
    /// Every cycle starts at I (continuous rotation, whole turns).
    Identity,
    /// Cycle k starts at R_cᵏ.
    Schedule(ScheduleOrientation<R>),
}

/// A stretch of one segment in a run ([`RatePlan::pieces`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Piece<'a, R> {
    /// Pₖ, C at the start of the segment's cycle: C(τ) = C₀(τ)·Pₖ.
    pub start: Matrix3<R>,
    /// The segment, in its cycle's local time.
    pub segment: &'a RateSegment<R>,
    /// The time the run spends in it, s: its length, or less in the last,
    /// partial cycle.
    pub run: R,
}

/// The segments of one cycle and the cycles' starts.
#[derive(Clone, Debug, PartialEq)]
pub struct RatePlan<R> {
    segments: Vec<RateSegment<R>>,
    cycle: R,
    starts: CycleStarts<R>,
}

impl<R: Number> RatePlan<R> {
    /// Continuous rotation about y at `rate` rad/s, C = R_y(ωt) (12): a
    /// cycle is one period 2π/|ω|. At ω = 0 (static) one dwell at I, the
    /// whole run `duration` long (1 s if the run is empty).
    pub fn continuous(rate: R, duration: R) -> RatePlan<R> {
        let identity = Matrix3::identity();
        let segment = if rate.to_f64() == 0.0 {
            let length = if duration.to_f64() > 0.0 {
                duration
            } else {
                R::one()
            };
            RateSegment {
                start: R::zero(),
                length,
                axis: None,
                radians: R::zero(),
                initial: identity,
            }
        } else {
            let turn = if rate.to_f64() > 0.0 {
                R::tau()
            } else {
                -R::tau()
            };
            RateSegment {
                start: R::zero(),
                length: R::tau() / rate.abs(),
                axis: Some(crate::algebra::symbol::Axis::Y),
                radians: turn,
                initial: identity,
            }
        };
        RatePlan {
            cycle: segment.length,
            segments: vec![segment],
            starts: CycleStarts::Identity,
        }
    }

    /// The plan of a rotation schedule, starting at C = I.
    pub fn schedule(schedule: &Schedule) -> Result<RatePlan<R>, ScheduleRunError> {
        let orientation = ScheduleOrientation::new(schedule, R::zero(), AngleTreatment::Exact)?;
        let segments = orientation
            .segments()
            .iter()
            .map(|s| RateSegment {
                start: s.start,
                length: s.length,
                axis: match s.motion {
                    Motion::Dwell => None,
                    Motion::Turn { axis, .. } => Some(axis),
                },
                radians: s.angle_at(s.length),
                initial: s.initial,
            })
            .collect();
        Ok(RatePlan {
            segments,
            cycle: orientation.cycle(),
            starts: CycleStarts::Schedule(orientation),
        })
    }

    /// The segments of cycle 0.
    pub fn segments(&self) -> &[RateSegment<R>] {
        &self.segments
    }

    /// A cycle's length, s.
    pub fn cycle(&self) -> R {
        self.cycle
    }

    /// Pₖ, C at the start of cycle `k`.
    pub fn cycle_start(&self, k: u64) -> Matrix3<R> {
        match &self.starts {
            CycleStarts::Identity => Matrix3::identity(),
            CycleStarts::Schedule(o) => o.cycle_start(k),
        }
    }

    /// The order of the net rotation R_c (Pₖ depends on k modulo it):
    /// 1 for continuous rotation, `None` when unknown or infinite.
    pub fn order(&self) -> Option<usize> {
        match &self.starts {
            CycleStarts::Identity => Some(1),
            CycleStarts::Schedule(o) => o.order(),
        }
    }

    /// The walk of a run of `duration` s, in order: every segment of every
    /// whole cycle, then the segments the partial last cycle reaches, each
    /// with its cycle's start and the time spent in it. Every integration
    /// of the plan over a run (the navigation proof, the strapdown
    /// simulations) reads it, so that none walks the cycles its own way.
    /// Lazy: a run of many cycles takes no memory per cycle.
    ///
    /// ```
    /// use rotmod::numeric::proof::rate_plan::RatePlan;
    /// let plan = RatePlan::<f64>::continuous(std::f64::consts::TAU, 2.5);
    /// let runs: Vec<f64> = plan.pieces(2.5).map(|p| p.run).collect();
    /// assert_eq!(runs.len(), 3); // two whole periods of 1 s, then half of one
    /// assert!((runs[2] - 0.5).abs() < 1e-15);
    /// ```
    pub fn pieces(&self, duration: R) -> impl Iterator<Item = Piece<'_, R>> + '_ {
        let (whole, rest) = self.split(duration);
        (0..=whole).flat_map(move |k| {
            let upto = if k < whole { self.cycle } else { rest };
            let start = self.cycle_start(k);
            (self.segments.iter())
                .take_while(move |segment| segment.start < upto)
                .map(move |segment| {
                    let left = upto - segment.start;
                    Piece {
                        start,
                        segment,
                        run: if left < segment.length {
                            left
                        } else {
                            segment.length
                        },
                    }
                })
        })
    }

    /// Whole cycles in `duration` s and the rest, 0 ≤ rest < cycle despite
    /// the division's rounding.
    pub fn split(&self, duration: R) -> (u64, R) {
        let zero = R::zero();
        let mut whole = (duration / self.cycle).to_f64().floor().max(0.0) as u64;
        let mut rest = duration - R::from_f64(whole as f64) * self.cycle;
        if rest < zero && whole > 0 {
            whole -= 1;
            rest += self.cycle;
        } else if rest >= self.cycle {
            whole += 1;
            rest -= self.cycle;
        }
        (whole, rest)
    }
}
