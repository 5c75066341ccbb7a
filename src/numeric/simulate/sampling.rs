//! The sample times of a simulated run and the rows kept of them.
//!
//! A run of duration T sampled at f Hz has its samples at t_k = k·h,
//! h = 1/f, for every whole step that fits, and one more at exactly T when
//! T is not a whole number of steps: the last step is then shorter. A run
//! shorter than one step is an error, not a single sample at t = 0.
//!
//! The rows printed are the samples nearest to `points` evenly spaced
//! times T·j/(points − 1): t = 0 and t = T are always rows, and every row
//! is within one step of its evenly spaced time. Nothing is interpolated:
//! a row is a sample the integrator produced.
//!
//! ```
//! use rotmod::numeric::simulate::sampling::Sampling;
//! let s = Sampling::new(2.5, 1.0).unwrap();
//! assert_eq!(s.samples(), 4); // t = 0, 1, 2 and 2.5
//! assert_eq!(s.time(3), 2.5);
//! let rows: Vec<u64> = s.rows(3).unwrap().collect();
//! assert_eq!(rows, [0, 1, 3]); // t = 0, the sample nearest 1.25, and T
//! ```

use thiserror::Error;

use crate::model::scenario::InvalidValue;
use crate::numeric::proof::schedule_orientation::ScheduleRunError;

/// Why a run cannot be simulated as asked.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SimulateError {
    /// The sample rate is not a positive finite number.
    #[error("sample rate {rate} Hz: must be a positive finite number")]
    Rate {
        /// The rate asked for, Hz.
        rate: f64,
    },
    /// The run is shorter than one step.
    #[error(
        "sample rate {rate} Hz: the step 1/rate = {step} s is longer than the run (T = {duration} s), \
         no step fits; the rate must be at least 1/T = {min_rate} Hz"
    )]
    NoStep {
        /// The rate asked for, Hz.
        rate: f64,
        /// 1/rate, s.
        step: f64,
        /// T, s.
        duration: f64,
        /// 1/T, Hz.
        min_rate: f64,
    },
    /// More samples than f64 times can number exactly.
    #[error(
        "sample rate {rate} Hz: {samples:e} samples over T = {duration} s, more than 2^53 (sample times would not be exact)"
    )]
    TooManySamples {
        /// The rate asked for, Hz.
        rate: f64,
        /// T·rate.
        samples: f64,
        /// T, s.
        duration: f64,
    },
    /// Fewer than two points: t = 0 and t = T are both rows.
    #[error("points = {points}: at least 2 are needed (t = 0 and t = T)")]
    TooFewPoints {
        /// The number of points asked for.
        points: u64,
    },
    /// More points than the run has samples.
    #[error("points = {points}, but the run has only {samples} samples at {rate} Hz")]
    TooManyPoints {
        /// The number of points asked for.
        points: u64,
        /// The run's samples, t = 0 and t = T included.
        samples: u64,
        /// The sample rate, Hz.
        rate: f64,
    },
    /// A Monte-Carlo of no run.
    #[error("a Monte-Carlo needs at least 1 run")]
    NoRuns,
    /// A run whose seed, the scenario's seed + the run's index, does not
    /// fit a u64 (it is not wrapped: run k would repeat run k − 2⁶⁴'s noise).
    #[error(
        "noise.seed = {seed}: run {run} has the seed {seed} + {run}, past the largest u64 (18446744073709551615); noise.seed must be at most {max} for {runs} runs",
        runs = *run as u128 + 1,
        max = u64::MAX - run
    )]
    SeedOverflow {
        /// The scenario's seed.
        seed: u64,
        /// The index of the run (from 0).
        run: u64,
    },
    /// A specific force so large that forming the measured one and
    /// subtracting the true one in double precision loses the sensor
    /// errors ([`cancellation_share`](crate::numeric::simulate::cancellation_share)).
    #[error(
        "motion.acceleration: |A_P| = {acceleration:e} m/s^2: the simulation forms the measured specific force and subtracts the true one in double precision, whose rounding (about {rounding:.1e} m/s^2 a sample) is {share:.1e} of the sensor errors simulated, past the 1e-3 taken; `rotmod eval` gives the closed form, which subtracts nothing"
    )]
    Cancellation {
        /// |A_P|, m/s².
        acceleration: f64,
        /// The rounding of one sample's error, m/s².
        rounding: f64,
        /// Its share of the sensor errors.
        share: f64,
    },
    /// A Monte-Carlo of noise alone on a scenario without noise.
    #[error("the scenario has no [noise] table: there is no noise to simulate")]
    NoNoise,
    /// A schedule that cannot be run (Δφ ≠ 0 with a turn off y).
    #[error(transparent)]
    Schedule(ScheduleRunError),
    /// A scenario built in code with a value that a scenario file could
    /// not hold ([`Scenario::validate`](crate::model::scenario::Scenario::validate)):
    /// a rate of −1 was simulated in silence.
    #[error("scenario {0}")]
    Invalid(#[from] InvalidValue),
    /// The simulated error overflowed.
    #[error("the simulated error is not finite at t = {time} s (an overflow of the inputs)")]
    NotFinite {
        /// The time of the first non-finite value found, s.
        time: f64,
    },
}

/// The largest sample count whose indices f64 holds exactly.
const MAX_SAMPLES: f64 = 9_007_199_254_740_992.0; // 2^53

/// A duration T over which T·rate is within this of a whole number of
/// steps counts as whole: the last sample is then put at exactly T rather
/// than followed by a step a billionth of h long.
const WHOLE_STEPS: f64 = 1e-9;

/// The sample times of a run: whole steps of 1/rate from t = 0, and a
/// shorter last step ending at exactly T when T is not a whole number of
/// steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    duration: f64,
    rate: f64,
    step: f64,
    whole_steps: u64,
    short_last: bool,
}

impl Sampling {
    /// The sampling of a run of `duration` s at `rate` Hz.
    ///
    /// An error when the rate is not positive and finite, when not one step
    /// fits in the run, or when the run has more than 2^53 samples.
    pub fn new(duration: f64, rate: f64) -> Result<Sampling, SimulateError> {
        if !(rate.is_finite() && rate > 0.0) {
            return Err(SimulateError::Rate { rate });
        }
        let steps = duration * rate;
        // Also catches a NaN or infinite product.
        if steps.is_nan() || steps >= MAX_SAMPLES {
            return Err(SimulateError::TooManySamples {
                rate,
                samples: steps,
                duration,
            });
        }
        let nearest = steps.round();
        let (whole_steps, short_last) = if (steps - nearest).abs() <= WHOLE_STEPS * nearest {
            (nearest as u64, false)
        } else {
            (steps.floor() as u64, true)
        };
        if whole_steps == 0 {
            return Err(SimulateError::NoStep {
                rate,
                step: 1.0 / rate,
                duration,
                min_rate: 1.0 / duration,
            });
        }
        Ok(Sampling {
            duration,
            rate,
            step: 1.0 / rate,
            whole_steps,
            short_last,
        })
    }

    /// T, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The sample rate, Hz.
    pub fn rate(&self) -> f64 {
        self.rate
    }

    /// The step h = 1/rate, s.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The number of samples, t = 0 and t = T included.
    pub fn samples(&self) -> u64 {
        self.whole_steps + 1 + u64::from(self.short_last)
    }

    /// The length of the last step, s: h, or less when T is not a whole
    /// number of steps.
    pub fn last_step(&self) -> f64 {
        if self.short_last {
            self.duration - self.whole_steps as f64 * self.step
        } else {
            self.step()
        }
    }

    /// The time of sample `index`, s: `index`·h, and exactly T for the
    /// last.
    pub fn time(&self, index: u64) -> f64 {
        if index + 1 >= self.samples() {
            self.duration
        } else {
            index as f64 * self.step
        }
    }

    /// The sample nearest to time `t` (in [0, T]).
    fn nearest(&self, t: f64) -> u64 {
        let last = self.samples() - 1;
        let k = ((t * self.rate).round().max(0.0) as u64).min(self.whole_steps);
        if self.short_last && k == self.whole_steps && self.duration - t < t - self.time(k) {
            last
        } else {
            k.min(last)
        }
    }

    /// The indices of `points` rows: the samples nearest to the times
    /// T·j/(points − 1), j = 0 … points − 1 (the next one when two would
    /// fall on the same sample), in increasing order; the first is t = 0,
    /// the last t = T.
    pub fn rows(&self, points: u64) -> Result<Rows, SimulateError> {
        if points < 2 {
            return Err(SimulateError::TooFewPoints { points });
        }
        if points > self.samples() {
            return Err(SimulateError::TooManyPoints {
                points,
                samples: self.samples(),
                rate: self.rate,
            });
        }
        Ok(Rows {
            sampling: *self,
            points,
            next: 0,
            previous: None,
        })
    }

    /// Samples per period of a rotation at `omega` rad/s (`None` when
    /// static).
    pub fn samples_per_period(&self, omega: f64) -> Option<f64> {
        (omega != 0.0).then(|| std::f64::consts::TAU * self.rate / omega.abs())
    }

    /// How much the trapezoidal rule shrinks a harmonic at `omega` rad/s:
    /// its integral over the samples is x·cot x times the exact one,
    /// x = ωh/2, exactly for every whole step. Returns the relative error
    /// (1 − x·cot x for ΔV, 1 − (x·cot x)² for ΔS, integrated twice), or
    /// `None` when the harmonic is aliased (ωh ≥ π: two samples per period
    /// or fewer). For small ωh, ≈ (ωh)²/12 and (ωh)²/6.
    pub fn harmonic_error(&self, omega: f64) -> Option<(f64, f64)> {
        let x = omega.abs() * self.step() / 2.0;
        if x >= std::f64::consts::FRAC_PI_2 {
            return None;
        }
        let shrink = if x == 0.0 { 1.0 } else { x / x.tan() };
        Some((1.0 - shrink, 1.0 - shrink * shrink))
    }
}

/// The sample indices of the rows of a run, in order (see
/// [`Sampling::rows`]).
#[derive(Clone, Debug)]
pub struct Rows {
    sampling: Sampling,
    points: u64,
    next: u64,
    previous: Option<u64>,
}

impl Iterator for Rows {
    type Item = u64;

    fn next(&mut self) -> Option<u64> {
        if self.next >= self.points {
            return None;
        }
        let (j, last_row) = (self.next, self.points - 1);
        let last_sample = self.sampling.samples() - 1;
        let target = self.sampling.duration * j as f64 / last_row as f64;
        // At least one past the previous row, and room left for the rows
        // after this one: possible since points ≤ samples.
        let lowest = self.previous.map_or(0, |p| p + 1);
        let highest = last_sample - (last_row - j);
        let index = if j == last_row {
            last_sample
        } else {
            self.sampling.nearest(target).clamp(lowest, highest)
        };
        self.next += 1;
        self.previous = Some(index);
        Some(index)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = (self.points - self.next) as usize;
        (left, Some(left))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_sample_is_at_t() {
        // 5400 s at 0.001 Hz: five whole steps of 1000 s, then 400 s.
        let s = Sampling::new(5400.0, 0.001).unwrap();
        assert_eq!(s.samples(), 7);
        assert_eq!(s.time(5), 5000.0);
        assert_eq!(s.time(6), 5400.0);
        // 1e-12 relative: 5400 − 5·1000 computed in f64.
        approx::assert_relative_eq!(s.last_step(), 400.0, max_relative = 1e-12);
        // A whole number of steps: no extra sample.
        let s = Sampling::new(5400.0, 1000.0).unwrap();
        assert_eq!(s.samples(), 5_400_001);
        assert_eq!(s.time(5_400_000), 5400.0);
        assert_eq!(s.last_step(), 0.001);
    }

    #[test]
    fn no_step_and_bad_rates_are_errors() {
        let e = Sampling::new(5400.0, 1e-9).unwrap_err();
        assert!(matches!(e, SimulateError::NoStep { .. }), "{e}");
        for rate in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Sampling::new(1.0, rate),
                Err(SimulateError::Rate { .. })
            ));
        }
        assert!(matches!(
            Sampling::new(1e160, 1000.0),
            Err(SimulateError::TooManySamples { .. })
        ));
    }

    #[test]
    fn rows_are_distinct_increasing_and_end_at_t() {
        for (duration, rate, points) in [(10.1, 1.0, 12), (2.5, 1.0, 4), (5400.0, 1000.0, 7)] {
            let s = Sampling::new(duration, rate).unwrap();
            let rows: Vec<u64> = s.rows(points).unwrap().collect();
            assert_eq!(rows.len() as u64, points);
            assert_eq!(rows[0], 0);
            assert_eq!(*rows.last().unwrap(), s.samples() - 1);
            assert!(rows.windows(2).all(|w| w[0] < w[1]), "{rows:?}");
            for (j, &k) in rows.iter().enumerate() {
                let target = duration * j as f64 / (points - 1) as f64;
                assert!((s.time(k) - target).abs() <= s.step(), "{rows:?}");
            }
        }
        // Every combination of a few durations, rates and point counts up
        // to the sample count, where rows crowd the samples most.
        for duration in [1.0, 2.5, 10.1, 17.999, 33.3] {
            for rate in [1.0, 3.0, 7.7] {
                let s = Sampling::new(duration, rate).unwrap();
                for points in 2..=s.samples() {
                    let rows: Vec<u64> = s.rows(points).unwrap().collect();
                    assert!(rows.windows(2).all(|w| w[0] < w[1]), "{rows:?}");
                    assert_eq!(*rows.last().unwrap(), s.samples() - 1);
                    for (j, &k) in rows.iter().enumerate() {
                        let target = duration * j as f64 / (points - 1) as f64;
                        assert!(
                            (s.time(k) - target).abs() <= s.step(),
                            "T {duration} rate {rate} points {points}: {rows:?}"
                        );
                    }
                }
            }
        }
        let s = Sampling::new(2.5, 1.0).unwrap();
        assert!(matches!(
            s.rows(5),
            Err(SimulateError::TooManyPoints { samples: 4, .. })
        ));
        assert!(matches!(s.rows(1), Err(SimulateError::TooFewPoints { .. })));
    }

    #[test]
    fn harmonic_error_is_about_omega_h_squared_over_12() {
        // 1000 samples per period: ωh = 2π/1000, (ωh)²/12 ≈ 3.3e-6; the
        // series' next term is (ωh)⁴/720 ≈ 2e-12 relative to it.
        let s = Sampling::new(100.0, 1000.0).unwrap();
        let omega = std::f64::consts::TAU;
        let (dv, ds) = s.harmonic_error(omega).unwrap();
        let wh = omega / 1000.0;
        approx::assert_relative_eq!(dv, wh * wh / 12.0, max_relative = 1e-5);
        approx::assert_relative_eq!(ds, wh * wh / 6.0, max_relative = 1e-5);
        // Two samples per period: aliased.
        let s = Sampling::new(100.0, 2.0).unwrap();
        assert_eq!(s.harmonic_error(omega), None);
    }
}
