//! How a noise covariance fails, and the accuracy it is held to: the
//! error every stage of the computation (the processes, the segments'
//! maps, their composition) returns, in a file of its own so that each
//! stage can return it without using the others.

/// The relative error (of each entry's scale) up to which
/// [`NoiseCovariance::warning`](crate::numeric::noise::covariance::NoiseCovariance::warning) is silent: 1e-10, issue 12's target.
pub const NOISE_ACCURACY: f64 = 1e-10;

/// The estimated relative error past which [`noise_covariance`](crate::numeric::noise::covariance::noise_covariance) refuses
/// ([`NoiseError::Inaccurate`]): 1e-6, where σ would no longer have its
/// six printed digits.
pub const NOISE_ACCURACY_LIMIT: f64 = 1e-6;

/// A rate past which a transition's overflow is put down to the rotation
/// (its powers of ω), not to the run's length: ω² is 1e200 there.
const LARGE_RATE: f64 = 1e100;

/// Why a noise covariance cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NoiseError {
    /// A run length that is negative or not finite.
    #[error("run.duration = {value}: must be a finite number of seconds >= 0")]
    Duration {
        /// The duration given, s.
        value: f64,
    },
    /// A run of more cycles of a schedule than a cycle count holds (2⁶³).
    #[error(
        "run.duration = {value} s: {cycles:e} cycles of the schedule, more than the 2^63 the noise covariance counts"
    )]
    TooManyCycles {
        /// The duration given, s.
        value: f64,
        /// Cycles in it.
        cycles: f64,
    },
    /// A noise value that is negative or not finite.
    #[error("noise.{key}[{axis}] = {value}: must be a finite number >= 0")]
    Value {
        /// The key of `[noise]`.
        key: &'static str,
        /// Its axis letter.
        axis: char,
        /// The value given.
        value: f64,
    },
    /// A Gauss–Markov bias with no correlation time.
    #[error(
        "noise.correlation_time[{axis}] = {value}: must be > 0 when noise.bias_instability is set"
    )]
    CorrelationTime {
        /// Its axis letter.
        axis: char,
        /// The value given, s.
        value: f64,
    },
    /// A run whose covariance cannot be computed to
    /// [`NOISE_ACCURACY_LIMIT`]: too many radians of rotation for the
    /// rounding of the cycle map, or too many in one stage.
    #[error(
        "run.duration = {duration} s: the noise covariance would be accurate only to about {estimate:.1e} of each entry's scale (the rounding of {turn:.1e} rad of rotation, {largest:.1e} rad in one step), past the limit of {limit:e}; {advice}",
        limit = NOISE_ACCURACY_LIMIT
    )]
    Inaccurate {
        /// What brings it within: for a schedule, shorter stages' angles;
        /// for continuous rotation, a lower rate.
        advice: &'static str,
        /// The run length, s.
        duration: f64,
        /// The estimated relative error.
        estimate: f64,
        /// The angle turned over the run, rad.
        turn: f64,
        /// The largest angle of one step, rad.
        largest: f64,
    },
    /// A Gauss–Markov bias whose step (~τ⁵) underflows f64, on a run too
    /// short to take it as white noise.
    #[error(
        "noise.correlation_time[{axis}] = {tau:e} s with noise.bias_instability[{axis}] = {sigma:e}: the Gauss-Markov covariance of one step (~tau^5) underflows f64, and run.duration = {duration:e} s is shorter than the 1e17 correlation times from which it is white noise of density 2 sigma^2 tau; lengthen the run or the correlation time"
    )]
    ShortCorrelationTime {
        /// Its axis letter.
        axis: char,
        /// The bias instability.
        sigma: f64,
        /// The correlation time, s.
        tau: f64,
        /// The run length, s.
        duration: f64,
    },
    /// A transition that overflows for a unit drive: the rotation, not
    /// the noise's size, is out of f64's range (ω = 1e300 rad/s).
    #[error(
        "the {process} noise covariance at T = {duration} s is not a finite number for any size of noise: {}",
        if *rate > LARGE_RATE {
            format!("the rotation's transition overflows f64 at the fastest rate of {rate:e} rad/s; lower platform.rate (or the stages' rates)")
        } else {
            "the powers of T in its transition overflow f64; shorten the run".to_string()
        }
    )]
    UnitOverflow {
        /// "white", "Gauss-Markov" or "random-walk".
        process: &'static str,
        /// The run length, s.
        duration: f64,
        /// The platform's fastest rate, rad/s.
        rate: f64,
    },
    /// A result too large for f64.
    #[error(
        "the {process} noise covariance at T = {duration} s is not a finite number: it overflows the largest f64 (1.8e308); shorten the run or reduce noise.{key}"
    )]
    Overflow {
        /// "white", "Gauss-Markov" or "random-walk".
        process: &'static str,
        /// The key of `[noise]` that sets it.
        key: &'static str,
        /// The run length, s.
        duration: f64,
    },
}
