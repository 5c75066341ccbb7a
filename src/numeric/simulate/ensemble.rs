//! Monte-Carlo over sensor noise: the spread of ΔV(T), ΔS(T) over runs
//! that differ only in their noise seed, run in parallel and accumulated
//! in run order (Welford): only a batch of runs' ends is kept at a time.

use crate::model::frames::Model;
use crate::model::scenario::Scenario;
use crate::numeric::simulate::Sample;
use crate::numeric::simulate::parallel::{Progress, each_run_in_order, run_to_end};
use crate::numeric::simulate::sampling::{Sampling, SimulateError};

/// The mean and standard deviation of a vector over runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The mean per axis.
    pub mean: [f64; 3],
    /// The sample standard deviation per axis (divisor n − 1); `None` for
    /// a single run, which has no spread.
    pub sd: Option<[f64; 3]>,
}

/// The spread of the errors at T over a Monte-Carlo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonteCarlo {
    /// The number of runs.
    pub runs: u64,
    /// ΔV(T), m/s.
    pub velocity: Spread,
    /// ΔS(T), m.
    pub position: Spread,
}

/// The running mean and sum of squared deviations of ΔV(T), ΔS(T).
#[derive(Clone, Debug, Default)]
pub struct Ensemble {
    runs: u64,
    mean: [[f64; 3]; 2],
    squares: [[f64; 3]; 2],
}

impl Ensemble {
    /// Adds the end of one run (its sample at T).
    pub fn add(&mut self, end: &Sample) {
        self.runs += 1;
        let n = self.runs as f64;
        for (q, x) in [end.velocity, end.position].into_iter().enumerate() {
            for (i, x) in x.into_iter().enumerate() {
                let delta = x - self.mean[q][i];
                self.mean[q][i] += delta / n;
                self.squares[q][i] += delta * (x - self.mean[q][i]);
            }
        }
    }

    /// The runs added so far.
    pub fn runs(&self) -> u64 {
        self.runs
    }

    /// The spread of the runs added: an error when there are none.
    pub fn summary(&self) -> Result<MonteCarlo, SimulateError> {
        if self.runs == 0 {
            return Err(SimulateError::NoRuns);
        }
        let spread = |q: usize| Spread {
            mean: self.mean[q],
            sd: (self.runs > 1)
                .then(|| self.squares[q].map(|s| (s / (self.runs - 1) as f64).max(0.0).sqrt())),
        };
        Ok(MonteCarlo {
            runs: self.runs,
            velocity: spread(0),
            position: spread(1),
        })
    }
}

/// Spread of ΔV(T), ΔS(T) over `runs` noisy runs of `scenario` at
/// `sample_rate` Hz (run k has the noise seed + k), in parallel over the
/// cores: see [`monte_carlo_with`].
pub fn monte_carlo(
    scenario: &Scenario,
    model: Model,
    sample_rate: f64,
    runs: u64,
) -> Result<MonteCarlo, SimulateError> {
    let sampling = Sampling::new(scenario.duration, sample_rate)?;
    monte_carlo_with(scenario, model, &sampling, runs, &|_| ())
}

/// Spread of ΔV(T), ΔS(T) over `runs` noisy runs of `scenario` sampled as
/// `sampling` (run k has the noise seed + k), calling `progress` as the
/// samples are computed.
///
/// The runs go in parallel on rayon's pool (`RAYON_NUM_THREADS`, or one
/// thread per core), in batches of a thousand; their ends are accumulated
/// in run order, so the result is the same to the bit whatever the number
/// of threads, in memory bounded whatever the number of runs. An error for 0
/// runs, for a schedule that cannot be run, or for a non-finite result (the
/// first failing run's, in run order).
pub fn monte_carlo_with(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
    runs: u64,
    progress: Progress,
) -> Result<MonteCarlo, SimulateError> {
    let mut ensemble = Ensemble::default();
    each_run_in_order(
        scenario,
        model,
        sampling,
        runs,
        |simulation| {
            let end = run_to_end(simulation, progress, |_| ());
            end.check_finite()?;
            Ok(end)
        },
        |end| ensemble.add(&end),
    )?;
    ensemble.summary()
}
