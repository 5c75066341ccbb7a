//! The orientation of a rotation [`Schedule`], for the numeric proof: C(t)
//! and C̃(t) built from numbers, independently of the symbolic engine (no
//! `Expr`, no `Signal`), for dwells and turns about x, y and z.
//!
//! The schedule starts at C = I and repeats its cycle. On a segment that
//! starts from C_s, C = R_axis(θ(τ))·C_s, τ the segment's local time and
//! θ = angle·τ/length (a dwell keeps C_s): composition about the block's own
//! axis, as in [`model::schedule`](crate::model::schedule). Every stage
//! composes on the right of the cycle's start, so cycle k is cycle 0 times
//! R_cᵏ, R_c the cycle's net rotation: C(kT_c + τ) = C₀(τ)·R_cᵏ. Hence the
//! two types: [`SegmentOrientation`] holds C at a segment's start and gives
//! C, C̃ as functions of local time (no trigonometric argument larger than
//! the turn itself, which matters in double-double), and
//! [`ScheduleOrientation`] assembles the cycles.
//!
//! The navigation resolves the block's output back with C̃: Cᵀ when Δφ = 0.
//! When every stage turns about y ([`Schedule::about_y_only`]) the measured
//! angle is the true one + Δφ, so C̃ = R_y(θ(t) + Δφ)ᵀ exactly (14), or
//! C̃ = Cᵀ − D to first order (15)-(16), D = Δφ·Cᵀ·J with J = dR_y/dθ at 0:
//! for C = R_y(θ) that is [`Turntable`](crate::numeric::proof::orientation::Turntable)'s
//! D = Δφ·`[[s,0,c],[0,0,0],[−c,0,s]]`, the same convention. In both,
//! C̃ of cycle k is R_c⁻ᵏ·C̃₀(τ). With a turn about x or z, Δφ must be 0.
//!
//! ```
//! use rotmod::model::frames::AngleTreatment;
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::model::schedule::{Schedule, Stage};
//! use rotmod::numeric::proof::schedule_orientation::ScheduleOrientation;
//! let quarter = Stage { axis: Axis::Z, angle: 90.0, duration: 10.0, dwell_before: 5.0, dwell_after: 0.0 };
//! let s = Schedule::new(vec![quarter]).unwrap();
//! let o = ScheduleOrientation::<f64>::new(&s, 0.0, AngleTreatment::Exact).unwrap();
//! assert_eq!(o.order(), Some(4)); // four cycles of a quarter turn return to I
//! let (c, back) = o.at(15.0 + 2.0).unwrap(); // cycle 1, 2 s into its dwell
//! assert!((c[(0, 1)] - (-1.0)).abs() < 1e-15 && (back * c - nalgebra::Matrix3::identity()).norm() < 1e-15);
//! ```

use nalgebra::Matrix3;

use crate::algebra::symbol::Axis;
use crate::model::frames::AngleTreatment;
use crate::model::schedule::{Motion, Schedule};
use crate::numeric::proof::orientation::{cos_sin_degrees, rotation_about, rotation_y};
use crate::numeric::real::scalar::Number;

/// The cycles [`ScheduleOrientation::locate`] counts: fewer than 2⁶³.
pub const MAX_CYCLES: f64 = 9_223_372_036_854_775_808.0;

/// A schedule that cannot be run numerically, or a bad run length.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScheduleRunError {
    /// Δφ ≠ 0 with a turn about x or z: Δφ is the error of the y angle sensor.
    #[error(
        "platform.angle_error = {value}: must be 0 when a stage turns about {axis} (platform.stage[{stage}]); the angle error is defined for turns about y only"
    )]
    AngleError {
        /// The angle error given, rad.
        value: f64,
        /// The first stage turning about another axis (0-based).
        stage: usize,
        /// Its axis letter.
        axis: char,
    },
    /// A run length that is negative or not finite.
    #[error("run.duration = {value}: must be a finite number of seconds >= 0")]
    Duration {
        /// The duration given, s.
        value: f64,
    },
}

/// How C̃ is formed from C.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Back<R> {
    /// C̃ = Cᵀ (Δφ = 0).
    Transpose,
    /// C̃ = R_y(θ + Δφ)ᵀ, about y only.
    Exact(R),
    /// C̃ = Cᵀ − Δφ·Cᵀ·J, about y only.
    FirstOrder(R),
}

impl<R: Number> Back<R> {
    /// C̃ from C for the angle error Δφ = `angle_error` about y.
    fn new(angle_error: R, angle: AngleTreatment) -> Back<R> {
        match (angle_error.to_f64() == 0.0, angle) {
            (true, _) => Back::Transpose,
            (false, AngleTreatment::Exact) => Back::Exact(angle_error),
            (false, AngleTreatment::FirstOrder) => Back::FirstOrder(angle_error),
        }
    }
}

/// One segment of cycle 0: C at its start and C, C̃ in its local time.
#[derive(Clone, Debug, PartialEq)]
pub struct SegmentOrientation<R> {
    /// Start, s from the cycle's start (summed in `R`).
    pub start: R,
    /// Length, s, > 0.
    pub length: R,
    /// Dwell or turn.
    pub motion: Motion,
    /// C at the segment's start, in cycle 0.
    pub initial: Matrix3<R>,
    radians: R,
    back: Back<R>,
}

impl<R: Number> SegmentOrientation<R> {
    /// The angle turned by local time `local` (s), rad; 0 on a dwell.
    pub fn angle_at(&self, local: R) -> R {
        self.radians * (local / self.length)
    }

    /// (C, C̃) at local time `local` ∈ [0, length], in cycle 0.
    pub fn at(&self, local: R) -> (Matrix3<R>, Matrix3<R>) {
        let (to_block, turned_about_y) = match self.motion {
            Motion::Dwell => (self.initial, R::zero()),
            Motion::Turn { axis, .. } => {
                let theta = self.angle_at(local);
                let (c, s) = theta.cos_sin();
                let turn = rotation_about(axis, c, s);
                let about_y = if axis == Axis::Y { theta } else { R::zero() };
                (turn * self.initial, about_y)
            }
        };
        let back = match self.back {
            Back::Transpose => to_block.transpose(),
            // From the measured angle itself, as Turntable does; `initial`
            // is a rotation about y here, so this is R_y(θ(t) + Δφ)ᵀ.
            Back::Exact(d) => {
                let (c, s) = (turned_about_y + d).cos_sin();
                (rotation_y(c, s) * self.initial).transpose()
            }
            Back::FirstOrder(d) => {
                let t = to_block.transpose();
                // Cᵀ·J: column 0 is −(Cᵀ) column 2, column 2 is (Cᵀ) column 0.
                let o = R::zero();
                let d_matrix = Matrix3::from_fn(|i, j| match j {
                    0 => -(t[(i, 2)] * d),
                    2 => t[(i, 0)] * d,
                    _ => o,
                });
                t - d_matrix
            }
        };
        (to_block, back)
    }
}

/// C(t), C̃(t) of a whole schedule, cycles repeated.
#[derive(Clone, Debug, PartialEq)]
pub struct ScheduleOrientation<R> {
    segments: Vec<SegmentOrientation<R>>,
    cycle: R,
    net: Matrix3<R>,
    order: Option<usize>,
}

/// `m` to the power `k`, by squaring.
pub(crate) fn matrix_power<R: Number>(m: &Matrix3<R>, mut k: u64) -> Matrix3<R> {
    let mut acc = Matrix3::identity();
    let mut base = *m;
    while k > 0 {
        if k & 1 == 1 {
            acc *= base;
        }
        base = base * base;
        k >>= 1;
    }
    acc
}

impl<R: Number> ScheduleOrientation<R> {
    /// The orientation of `schedule` with angle error `angle_error` (rad),
    /// C̃ exact or to first order. An error when Δφ ≠ 0 and a stage turns
    /// about x or z.
    pub fn new(
        schedule: &Schedule,
        angle_error: R,
        angle: AngleTreatment,
    ) -> Result<ScheduleOrientation<R>, ScheduleRunError> {
        let dphi = angle_error.to_f64();
        if dphi != 0.0 {
            let off = schedule
                .stages()
                .iter()
                .position(|s| s.axis != Axis::Y && s.angle != 0.0);
            if let Some(stage) = off {
                return Err(ScheduleRunError::AngleError {
                    value: dphi,
                    stage,
                    axis: schedule.stages()[stage].axis.letter(),
                });
            }
        }
        let back = Back::new(angle_error, angle);
        let mut segments = Vec::new();
        let mut initial = Matrix3::identity();
        let mut start = R::zero();
        let mut quarter_turns = true;
        for segment in schedule.segments() {
            let length = R::from_f64(segment.length);
            let (radians, end) = match segment.motion {
                Motion::Dwell => (R::zero(), Matrix3::identity()),
                Motion::Turn { axis, angle } => {
                    quarter_turns &= angle % 90.0 == 0.0;
                    let (c, s) = cos_sin_degrees::<R>(angle);
                    let radians = R::from_f64(angle) * R::tau() / R::from_f64(360.0);
                    (radians, rotation_about(axis, c, s))
                }
            };
            segments.push(SegmentOrientation {
                start,
                length,
                motion: segment.motion,
                initial,
                radians,
                back,
            });
            initial = end * initial;
            start += length;
        }
        let net = initial;
        // Quarter turns compose exact signed permutations: a rotation of the
        // cube, of order 1, 2, 3 or 4, found by exact comparison.
        let order = if quarter_turns {
            (1..=4).find(|&n| matrix_power(&net, n as u64) == Matrix3::identity())
        } else {
            None
        };
        Ok(ScheduleOrientation {
            segments,
            cycle: start,
            net,
            order,
        })
    }

    /// Continuous rotation about y at `rate` (rad/s, either sense) as a
    /// schedule of one segment: a 360° turn per period 2π/|ω|, its rate and
    /// period kept in `R` (not rounded to the f64 of a [`Schedule`]), so
    /// cycle k starts at I (order 1). For ω = 0, the static block: one
    /// dwell of `duration` s (> 0). C̃ as [`ScheduleOrientation::new`]
    /// forms it, the turn being about y.
    pub fn continuous(
        rate: R,
        angle_error: R,
        angle: AngleTreatment,
        duration: R,
    ) -> ScheduleOrientation<R> {
        let back = Back::new(angle_error, angle);
        let (length, motion, radians) = if rate.to_f64() == 0.0 {
            (duration, Motion::Dwell, R::zero())
        } else {
            let degrees = 360.0_f64.copysign(rate.to_f64());
            let turn = Motion::Turn {
                axis: Axis::Y,
                angle: degrees,
            };
            let radians = if degrees > 0.0 { R::tau() } else { -R::tau() };
            (R::tau() / rate.abs(), turn, radians)
        };
        ScheduleOrientation {
            segments: vec![SegmentOrientation {
                start: R::zero(),
                length,
                motion,
                initial: Matrix3::identity(),
                radians,
                back,
            }],
            cycle: length,
            net: Matrix3::identity(),
            order: Some(1),
        }
    }

    /// The segments of cycle 0.
    pub fn segments(&self) -> &[SegmentOrientation<R>] {
        &self.segments
    }

    /// The cycle's length, s.
    pub fn cycle(&self) -> R {
        self.cycle
    }

    /// R_c, the net rotation of one cycle (C at the end of cycle 0).
    pub fn net_rotation(&self) -> Matrix3<R> {
        self.net
    }

    /// The least n ≥ 1 with R_cⁿ = I, when it is known exactly: every turn
    /// a multiple of 90°. `None` for other angles, whatever R_c is.
    pub fn order(&self) -> Option<usize> {
        self.order
    }

    /// C at the start of cycle `k`: R_cᵏ (reduced mod the order when known).
    pub fn cycle_start(&self, k: u64) -> Matrix3<R> {
        match self.order {
            Some(n) => matrix_power(&self.net, k % n as u64),
            None => matrix_power(&self.net, k),
        }
    }

    /// Where t (s) falls: (cycle, segment index, local time in the segment),
    /// with 0 ≤ local ≤ the segment's length and the cycle counted exactly.
    /// `None` for t < 0, not finite, or [`MAX_CYCLES`] cycles or more (a
    /// `u64` holds the count; a float's quotient t/T_c cannot place t
    /// within a cycle there anyway). The local time is t − k·T_c rounded in
    /// `R`: off by at most about the rounding of t itself.
    pub fn locate(&self, t: R) -> Option<(u64, usize, R)> {
        let zero = R::zero();
        if !t.to_f64().is_finite() || t < zero {
            return None;
        }
        let quotient = (t / self.cycle).to_f64().floor().max(0.0);
        if quotient.is_nan() || quotient >= MAX_CYCLES {
            return None;
        }
        let mut k = quotient as u64;
        let mut tau = t - R::from_f64(quotient) * self.cycle;
        // The division rounds (by up to ~2^10 cycles near 2^63 in f64):
        // correct k by the whole cycles of the remainder, then by one
        // cycle for the rounding of that step, so 0 ≤ τ < T_c.
        let off = (tau / self.cycle).to_f64().floor();
        if off != 0.0 {
            k = k.checked_add_signed(off as i64)?;
            tau -= R::from_f64(off) * self.cycle;
        }
        if tau < zero && k > 0 {
            k -= 1;
            tau += self.cycle;
        } else if tau >= self.cycle {
            k = k.checked_add(1)?;
            tau -= self.cycle;
        }
        if k as f64 >= MAX_CYCLES {
            return None;
        }
        let i = self
            .segments
            .partition_point(|s| s.start <= tau)
            .saturating_sub(1);
        let s = &self.segments[i];
        let mut local = tau - s.start;
        if local < zero {
            local = zero;
        } else if local > s.length {
            local = s.length;
        }
        Some((k, i, local))
    }

    /// (C, C̃) at time t ≥ 0 (s); `None` for t < 0, not finite, or past
    /// [`MAX_CYCLES`] cycles (see [`locate`](Self::locate)).
    pub fn at(&self, t: R) -> Option<(Matrix3<R>, Matrix3<R>)> {
        let (k, i, local) = self.locate(t)?;
        let (c, back) = self.segments[i].at(local);
        let p = self.cycle_start(k);
        Some((c * p, p.transpose() * back))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::schedule::Stage;
    use crate::numeric::real::dd::DoubleDouble as D;

    fn stage(axis: Axis, angle: f64, duration: f64, before: f64, after: f64) -> Stage {
        Stage {
            axis,
            angle,
            duration,
            dwell_before: before,
            dwell_after: after,
        }
    }

    #[test]
    fn quarter_turns_have_an_exact_order() {
        let order = |stages: Vec<Stage>| {
            ScheduleOrientation::<D>::new(
                &Schedule::new(stages).unwrap(),
                D::from(0.0),
                AngleTreatment::Exact,
            )
            .unwrap()
            .order()
        };
        assert_eq!(order(vec![stage(Axis::Z, 90.0, 1.0, 0.0, 0.0)]), Some(4));
        assert_eq!(order(vec![stage(Axis::X, 180.0, 1.0, 0.0, 0.0)]), Some(2));
        // x then y quarter turns: a rotation by 120° about a diagonal.
        assert_eq!(
            order(vec![
                stage(Axis::X, 90.0, 1.0, 0.0, 0.0),
                stage(Axis::Y, 90.0, 1.0, 0.0, 0.0)
            ]),
            Some(3)
        );
        assert_eq!(
            order(vec![
                stage(Axis::Y, 180.0, 1.0, 0.0, 0.0),
                stage(Axis::Y, -180.0, 1.0, 0.0, 0.0)
            ]),
            Some(1)
        );
        assert_eq!(order(vec![stage(Axis::Z, 45.0, 1.0, 0.0, 0.0)]), None);
    }

    #[test]
    fn an_angle_error_with_a_turn_off_y_is_rejected() {
        let s = Schedule::new(vec![
            stage(Axis::Y, 90.0, 1.0, 0.0, 0.0),
            stage(Axis::X, 90.0, 1.0, 0.0, 0.0),
        ])
        .unwrap();
        let err = ScheduleOrientation::<f64>::new(&s, 1e-3, AngleTreatment::Exact).unwrap_err();
        assert_eq!(
            err.to_string(),
            "platform.angle_error = 0.001: must be 0 when a stage turns about x (platform.stage[1]); the angle error is defined for turns about y only"
        );
        assert!(ScheduleOrientation::<f64>::new(&s, 0.0, AngleTreatment::Exact).is_ok());
        assert_eq!(
            ScheduleOrientation::<f64>::new(&s, 0.0, AngleTreatment::Exact)
                .unwrap()
                .at(-1.0),
            None
        );
    }
}
