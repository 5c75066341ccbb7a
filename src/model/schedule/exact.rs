//! The exact numbers of a schedule: the rationals its decimals stand for,
//! the errors of a schedule the exact derivation cannot take, and the
//! number of cycles after which its net rotation returns to I.

use nalgebra::Matrix3;

use crate::algebra::cyclotomic::MAX_PI_DENOMINATOR;
use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;
use crate::algebra::symbol::Axis;
use crate::model::schedule::shapes::rotation;

/// A schedule the exact derivation cannot take.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ScheduleDerivationError {
    /// A stage angle whose field of exact cos and sin is past the limit.
    #[error(
        "platform.stage[{stage}].angle = {}: the exact forms need the stage angles to be multiples of 180/M degrees with an even M at most {max} (here M {}); the angle is read as the exact decimal it is written as, so an angle like 360/7 = 51.4285714... (no finite decimal) cannot be exact; simulate and the noise covariance take any angle",
        short(*angle),
        field.map_or("past 2^64".to_string(), |m| format!("= {m}"))
    )]
    AngleField {
        /// 0-based stage index.
        stage: usize,
        /// The angle, degrees.
        angle: f64,
        /// The least M of the schedule's angles so far; `None` past u64.
        field: Option<u64>,
        /// The limit, [`MAX_PI_DENOMINATOR`].
        max: u32,
    },
    /// A cycle whose net rotation does not return to I.
    #[error(
        "platform.stage: the cycle's net rotation does not return to C = I within {cycles} cycles, so its errors have no super-cycle and no growth law; the exact forms need a net rotation of finite order (turns about two axes by angles other than multiples of 90 degrees usually have none); simulate and the noise covariance take it"
    )]
    NoReturn {
        /// The cycles searched.
        cycles: usize,
    },
    /// A super-cycle too long to derive.
    #[error(
        "platform.stage: the cycle returns to C = I after {cycles} {}, {segments} segments, whose exact numbers have {dimension} basis atoms each (the field of cos(k*pi/{field})): {segments} x {dimension} is more than the exact derivation's {max}; fewer stages, or coarser angles (a shorter super-cycle, a smaller field), bring it within; simulate and the noise covariance take it",
        if *cycles == 1 { "cycle" } else { "cycles" },
        max = MAX_SUPER_CYCLE_SEGMENTS
    )]
    SuperCycleTooLong {
        /// The cycles of the super-cycle.
        cycles: usize,
        /// Its segments.
        segments: usize,
        /// M of the field of the schedule's angles.
        field: u32,
        /// The field's dimension, 1 + its atoms.
        dimension: usize,
    },
    /// An angle error with a stage that does not turn about y.
    #[error(
        "platform.angle_error = {angle_error}: the angle error is defined only when every stage turns about y (measured angle = true angle + dphi); stage {stage} turns about {axis}"
    )]
    AngleErrorOffAxis {
        /// The angle error given, rad.
        angle_error: f64,
        /// 0-based stage index.
        stage: usize,
        /// Its axis.
        axis: char,
    },
    /// More stages than [`MAX_STAGES`](crate::model::schedule::MAX_STAGES).
    #[error(
        "platform.stage: {count} stages, more than the {max} the exact derivation takes (it keeps every segment's forms, about 2 MB a stage); simulate takes it",
        max = crate::model::schedule::MAX_STAGES
    )]
    TooManyStages {
        /// The number of stages given.
        count: usize,
    },
    /// A number that has no exact decimal form (not finite).
    #[error("{key} = {value}: not a finite number")]
    NotFinite {
        /// Which number.
        key: &'static str,
        /// Its value.
        value: f64,
    },
}

impl ScheduleDerivationError {
    /// Whether the exact forms are refused for their size alone (a field
    /// of cos(kπ/M) past the limit, no super-cycle, one too long to
    /// derive, more stages than the derivation's memory takes), not for
    /// the scenario: the numeric quadrature then gives the values at T
    /// instead, within its own work limit (`--max-quadrature-work`).
    pub fn is_size_limit(&self) -> bool {
        matches!(
            self,
            ScheduleDerivationError::AngleField { .. }
                | ScheduleDerivationError::NoReturn { .. }
                | ScheduleDerivationError::SuperCycleTooLong { .. }
                | ScheduleDerivationError::TooManyStages { .. }
        )
    }
}

/// `x` as written in a scenario, or in exponent form when that is far
/// shorter (1e-300, not 300 digits).
pub(crate) fn short(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() > 24 {
        format!("{x:e}")
    } else {
        plain
    }
}

/// The exact rational a decimal number stands for: `30.0` is 30, `0.63`
/// is 63/100 (the shortest decimal that reads back as the same f64).
pub fn exact_decimal(key: &'static str, value: f64) -> Result<Rational, ScheduleDerivationError> {
    let not_finite = ScheduleDerivationError::NotFinite { key, value };
    if !value.is_finite() {
        return Err(not_finite);
    }
    let text = format!("{value}");
    let e: Expr = text.parse().map_err(|_| not_finite.clone())?;
    e.as_constant().ok_or(not_finite)
}

/// The most cycles a super-cycle may have: the order of a rotation whose
/// entries lie in the field of cos(kπ/M) divides 4M, so this covers every
/// M ≤ [`MAX_PI_DENOMINATOR`]; [`MAX_SUPER_CYCLE_SEGMENTS`] bounds the work.
pub const MAX_SUPER_CYCLE: usize = 4 * MAX_PI_DENOMINATOR as usize;

/// The most segments a super-cycle may have, times the dimension of its
/// field (1 for quarter turns, 2 for 45°, 32 for 1.5°): the derivation's
/// time and memory grow as their product. Measured in release: 45° steps
/// (24 segments × 2) take 0.03 s; 1.5° steps (720 × 32, refused) took
/// 6.9 s and 0.9 GB.
pub const MAX_SUPER_CYCLE_SEGMENTS: usize = 4096;

/// One segment's (stage, length, turn as (axis, k in π/M, rate)).
pub(crate) type Piece = (usize, Rational, Option<(Axis, i64, Expr)>);

/// The number n of cycles after which C returns to I, found on the rounded
/// net rotation R_c (its powers, up to [`MAX_SUPER_CYCLE`], within 1e-9 of
/// I); `None` when none does. Only a candidate: the derivation then checks
/// C = I after n cycles exactly, so a rounding can cost an error, never a
/// wrong answer. Without it, a rotation of infinite order would cost the
/// whole symbolic derivation of the longest super-cycle before its error.
pub(crate) fn candidate_order(pieces: &[Piece], m: u32) -> Option<usize> {
    let mut r = Matrix3::<f64>::identity();
    let angle = std::f64::consts::PI / f64::from(m);
    for (_, _, turn) in pieces {
        if let Some((axis, k, _)) = turn {
            // k mod 2M, so the rounded angle is that of the exact turn.
            let x = angle * (k.rem_euclid(2 * i64::from(m)) as f64);
            r = rotation(*axis, x.cos(), x.sin()) * r;
        }
    }
    let mut power = r;
    for n in 1..=MAX_SUPER_CYCLE {
        if (power - Matrix3::identity()).abs().max() < 1e-9 {
            return Some(n);
        }
        power = r * power;
    }
    None
}
