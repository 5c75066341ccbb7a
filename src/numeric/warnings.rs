//! What `evaluate` says beside its numbers: the warnings on a result that
//! is still given ([`Warning`]), and why the maxima over [0, T] were not
//! computed ([`NotScanned`]).

use std::fmt;

use crate::model::schedule::exact::ScheduleDerivationError;
use crate::numeric::forms::resolved::{MaximumRounding, Rounding, UnresolvedMaximum};
use crate::numeric::forms::run_maximum::RunMaximumError;
use crate::numeric::readable::plain;

/// The largest |ψ_i| over [0, T] past which `evaluate` warns, rad (5.7°):
/// the first-order model replaces the attitude's rotation exp([ψ×]) by
/// I + [ψ×], and the term it drops, [ψ×]²/2, is up to |ψ|/2 of the one it
/// keeps; past 0.1 rad that is 5%, more than the model's other neglected
/// terms (products of the errors, 1e-4 relative for a tactical IMU).
pub const ATTITUDE_BOUND: f64 = 0.1;

/// The share of a component's first-order value at T past which the
/// attitude's dropped term of second order in ψ is said (1 %: the value's
/// second digit moves). A component whose value is below 1e-6 of the
/// largest of its quantity is held to that instead (a first-order zero is
/// not said for a round-off).
pub const SECOND_ORDER_SHARE: f64 = 0.01;

/// Why the maxima over [0, T] were not computed.
#[derive(Clone, Debug, PartialEq)]
pub enum NotScanned {
    /// The search of one period is refused ([`RunMaximumError`]).
    Search(RunMaximumError),
    /// The schedule's exact forms are refused, and the quadrature gives the
    /// values at T only ([`Evaluation::quadrature`](crate::numeric::evaluation::Evaluation::quadrature)).
    Quadrature,
    /// The gyro channel's exact forms are refused (for their size, or a
    /// cycle that never returns to C = I: the reason), and its quadrature
    /// gives the values at T only ([`GyroEvaluation`](crate::numeric::gyro_evaluation::GyroEvaluation)).
    Gyroscopes(Box<ScheduleDerivationError>),
    /// The search, in double precision, cannot see the maximum for the
    /// cancellation of the terms ([`UnresolvedMaximum`]).
    Rounding(UnresolvedMaximum),
}

impl fmt::Display for NotScanned {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NotScanned::Search(e) => write!(f, "max |error| over [0, T] not computed: {e}"),
            NotScanned::Quadrature => f.write_str(
                "max |error| over [0, T] not computed: the schedule's exact forms are refused, and the quadrature gives the values at T only",
            ),
            NotScanned::Rounding(e) => write!(f, "max |error| over [0, T] not computed: {e}"),
            NotScanned::Gyroscopes(refused) => write!(
                f,
                "max |dV|, |dS| over [0, T] not computed with [gyroscopes]: the gyro channel's exact forms are refused ({refused}), and its quadrature gives the values at T only"
            ),
        }
    }
}

/// What the caller should know about a result that is still given.
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// The phase ωT of the fastest turn at T is past 1e21 rad: the periodic
    /// parts of the values at T carry an error of about ωT·1e-31 rad.
    Phase {
        /// ωT, rad.
        phase: f64,
    },
    /// `platform.rate` is used as the nearest double, not the exact decimal
    /// written (a stage angle is read as its exact decimal), and the phase
    /// at T differs from the decimal's by more than 1e-9 rad
    /// ([`Scenario::rate_phase_rounding`](crate::model::scenario::Scenario::rate_phase_rounding)).
    RateRounding {
        /// The rate, rad/s.
        rate: f64,
        /// (ω_f64 − ω_decimal)·T, rad.
        rounding: f64,
    },
    /// max |ψ_i| over [0, T] (or |ψ_i(T)| where the maximum is not
    /// computed) exceeds [`ATTITUDE_BOUND`]: the first-order model's
    /// I + [ψ×] is off by about |ψ|/2 relative, at worst.
    LargeAttitude {
        /// The largest |ψ_i|, rad.
        value: f64,
        /// Its time, s.
        time: f64,
    },
    /// The attitude's terms of second order in ψ, ½ψ×(ψ×A_P), add more
    /// than [`SECOND_ORDER_SHARE`] of a component's first-order value at T
    /// ([`second_order_attitude`](crate::numeric::forms::gyro_second_order::second_order_attitude)).
    SecondOrder {
        /// `dV` or `dS`.
        quantity: &'static str,
        /// `x`, `y` or `z`.
        axis: char,
        /// The first-order value at T, m/s or m.
        first_order: f64,
        /// The second-order term's part of it, m/s or m.
        second_order: f64,
    },
    /// The noise covariance is less accurate than
    /// [`NOISE_ACCURACY`](crate::numeric::noise::error::NOISE_ACCURACY)
    /// ([`NoiseCovariance::warning`](crate::numeric::noise::covariance::NoiseCovariance::warning)).
    NoiseAccuracy(String),
    /// A value at T whose rounding bound passes
    /// [`WARN_FROM`](crate::numeric::forms::resolved::WARN_FROM) of its scale.
    Rounding(Rounding),
    /// A maximum over [0, T] whose search compared values that lost digits
    /// ([`MaximumRounding`]).
    MaximumRounding(MaximumRounding),
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::Phase { phase } => write!(
                f,
                "the phase at T, w*T = {phase:.3e} rad, is resolved to about {:.1e} rad: the periodic parts of the values at T carry that error",
                phase * 1e-31
            ),
            Warning::RateRounding { rate, rounding } => write!(
                f,
                "platform.rate = {rate} is used as the nearest double, {rate:.25}, not the exact decimal: at T the phase differs from the decimal's by {rounding:.2e} rad, which the periodic parts of the values carry"
            ),
            Warning::LargeAttitude { value, time } => write!(
                f,
                "|psi| reaches {} rad ({} deg) at t = {} s, over {ATTITUDE_BOUND} rad: the first-order model takes exp([psi x]) as I + [psi x], whose neglected [psi x]^2/2 is up to |psi|/2 of the attitude's effect on dV and dS ({}; less when psi is about A_P); `rotmod simulate` gives the nonlinear run beside it",
                plain(*value, 4),
                plain(value.to_degrees(), 4),
                plain(*time, 6),
                if *value < 2.0 {
                    format!("{:.0}%", 50.0 * value)
                } else {
                    "more than that effect itself".to_string()
                }
            ),
            Warning::SecondOrder {
                quantity,
                axis,
                first_order,
                second_order,
            } => {
                let unit = if *quantity == "dV" { "m/s" } else { "m" };
                let ratio = (second_order / first_order).abs();
                let share = if ratio > 10.0 {
                    // A first-order value near 0 (a round-off): no share.
                    "more than 10 times it".to_string()
                } else {
                    format!("{:.0}% of it", 100.0 * ratio)
                };
                write!(
                    f,
                    "{quantity}_{axis} = {} {unit} at T, to first order in psi: the term of second order that the model drops, [psi x]^2/2 A_P (the computed attitude is exp([psi x]) C^T), adds about {} {unit} ({share}); `rotmod simulate` gives the nonlinear run",
                    plain(*first_order, 4),
                    plain(*second_order, 4),
                )
            }
            Warning::NoiseAccuracy(why) => f.write_str(why),
            Warning::Rounding(r) => write!(f, "{r}"),
            Warning::MaximumRounding(r) => write!(f, "{r}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A first-order value that is a round-off of 0 gets no share of it
    /// (it printed "431424567175649408% of it", hostile-18f).
    #[test]
    fn a_second_order_term_over_a_near_zero_value_has_no_percentage() {
        let said = |first_order: f64| {
            Warning::SecondOrder {
                quantity: "dV",
                axis: 'z',
                first_order,
                second_order: -1.793,
            }
            .to_string()
        };
        assert!(
            said(-4.156e-16).contains("(more than 10 times it)"),
            "{}",
            said(-4.156e-16)
        );
        assert!(said(-5.518).contains("(32% of it)"), "{}", said(-5.518));
    }
}
