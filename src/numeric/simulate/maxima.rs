//! The distribution of the maximum of |ΔV_i| and |ΔS_i| over [0, T] from
//! sensor noise alone, by Monte-Carlo: a maximum over the run is not a
//! value at T, and its law is what a measured maximum (Table 2's
//! experiment) is to be weighed against.
//!
//! Each run is the scenario with its instrument errors off (K0 = K1 = K2 =
//! 0, Δφ = 0), so its error is C̃(t)·n(t), the noise resolved into the
//! instrument frame, integrated once and twice. The maximum is taken over
//! the samples, every one of them: on a Brownian motion of σ per step
//! σ_h = σ√h it falls short of the continuous maximum by about
//! 0.5826·σ_h (Broadie, Glasserman and Kou, 1997), so the sample rate
//! should make √(h/T) small against the resolution wanted.
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::numeric::simulate::maxima::{Peaks, noise_maxima};
//! use rotmod::numeric::simulate::sampling::Sampling;
//! let text = rotmod::model::scenario::PAPER_EXPERIMENT.replace("duration = 5400.0", "duration = 10.0")
//!     + "[noise]\nvelocity_random_walk = 0.07\nbias_instability = 0.0\n\
//!        correlation_time = 0.0\nbias_random_walk = 0.0\nseed = 1\n";
//! let s = Scenario::parse(&text, "n.toml").unwrap();
//! let maxima = noise_maxima(&s, &Sampling::new(10.0, 100.0).unwrap(), 50, &|_| ()).unwrap();
//! let summary = maxima.summary(&Peaks { velocity: [1e-3; 3], position: [1e-3; 3] });
//! assert_eq!(summary.runs, 50);
//! assert!(summary.quantiles.velocity[0].median < summary.quantiles.velocity[0].p95);
//! ```

use crate::model::frames::Model;
use crate::model::scenario::Scenario;
use crate::numeric::simulate::parallel::{Progress, each_run, run_to_end};
use crate::numeric::simulate::sampling::{Sampling, SimulateError};

/// One value per component: ΔV x y z and ΔS x y z.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Peaks<T = f64> {
    /// Of ΔV x, y, z (m/s for a maximum or a threshold).
    pub velocity: [T; 3],
    /// Of ΔS x, y, z (m for a maximum or a threshold).
    pub position: [T; 3],
}

impl<T: Copy> Peaks<T> {
    /// `f` of every component (ΔV x y z then ΔS x y z) with its value.
    fn map<U>(&self, mut f: impl FnMut(usize, T) -> U) -> Peaks<U> {
        Peaks {
            velocity: std::array::from_fn(|i| f(i, self.velocity[i])),
            position: std::array::from_fn(|i| f(3 + i, self.position[i])),
        }
    }
}

/// The median and 95th percentile of a maximum over the runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantiles {
    /// The median.
    pub median: f64,
    /// The 95th percentile.
    pub p95: f64,
}

/// How often the maximum reaches a threshold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reach {
    /// The threshold.
    pub threshold: f64,
    /// The fraction p̂ of runs whose maximum is ≥ the threshold.
    pub fraction: f64,
    /// Its binomial standard error √(p̂(1 − p̂)/N).
    pub standard_error: f64,
}

/// The law of the maxima summarised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaximumSummary {
    /// N, the number of runs.
    pub runs: usize,
    /// Median and 95th percentile per component.
    pub quantiles: Peaks<Quantiles>,
    /// The fraction of runs reaching each component's threshold.
    pub reach: Peaks<Reach>,
}

/// Per run, the maximum over [0, T] of |ΔV_i| and |ΔS_i| from noise alone.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseMaxima {
    runs: Vec<Peaks>,
}

/// The quantile `p` of sorted `x` by linear interpolation between order
/// statistics, x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]) with h = (N − 1)p
/// (NumPy's and R's default).
fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let (low, fraction) = (h.floor() as usize, h - h.floor());
    let high = (low + 1).min(sorted.len() - 1);
    sorted[low] + fraction * (sorted[high] - sorted[low])
}

impl NoiseMaxima {
    /// The maxima of each run, in run order (run k has the seed + k).
    pub fn runs(&self) -> &[Peaks] {
        &self.runs
    }

    /// The values of one component over the runs, sorted (0-2: ΔV x y z,
    /// 3-5: ΔS x y z).
    fn sorted(&self, component: usize) -> Vec<f64> {
        let mut x: Vec<f64> = self
            .runs
            .iter()
            .map(|p| match component {
                0..3 => p.velocity[component],
                _ => p.position[component - 3],
            })
            .collect();
        x.sort_by(f64::total_cmp);
        x
    }

    /// Median, 95th percentile, and for each component's threshold in
    /// `thresholds` the fraction of runs whose maximum reaches it.
    pub fn summary(&self, thresholds: &Peaks) -> MaximumSummary {
        let n = self.runs.len();
        let sorted: Vec<Vec<f64>> = (0..6).map(|c| self.sorted(c)).collect();
        let quantiles = thresholds.map(|c, _| Quantiles {
            median: quantile(&sorted[c], 0.5),
            p95: quantile(&sorted[c], 0.95),
        });
        let reach = thresholds.map(|c, threshold| {
            let reached = sorted[c].iter().filter(|x| **x >= threshold).count();
            let fraction = reached as f64 / n as f64;
            Reach {
                threshold,
                fraction,
                standard_error: (fraction * (1.0 - fraction) / n as f64).sqrt(),
            }
        });
        MaximumSummary {
            runs: n,
            quantiles,
            reach,
        }
    }
}

/// The maximum over [0, T] of |ΔV_i| and |ΔS_i| in each of `runs` runs of
/// `scenario`'s noise alone (its instrument errors off), sampled as
/// `sampling`, continuous rotation or schedule; `progress` as in
/// [`monte_carlo_with`](crate::numeric::simulate::ensemble::monte_carlo_with).
///
/// In parallel, and the same to the bit whatever the number of threads.
/// An error when the scenario has no `[noise]`, for 0 runs, or for a
/// non-finite result.
pub fn noise_maxima(
    scenario: &Scenario,
    sampling: &Sampling,
    runs: u64,
    progress: Progress,
) -> Result<NoiseMaxima, SimulateError> {
    if scenario.noise.is_none() {
        return Err(SimulateError::NoNoise);
    }
    let mut quiet = scenario.clone();
    // No family of errors: each is zero.
    quiet.errors.clear();
    quiet.angle_error = 0.0;
    // The paper's model is C̃(f̃ − f): exactly the resolved noise here.
    let runs = each_run(&quiet, Model::Paper, sampling, runs, |simulation| {
        let mut peaks = Peaks::<f64>::default();
        let end = run_to_end(simulation, progress, |s| {
            for i in 0..3 {
                peaks.velocity[i] = peaks.velocity[i].max(s.velocity[i].abs());
                peaks.position[i] = peaks.position[i].max(s.position[i].abs());
            }
        });
        // A non-finite sample carries to the end through the sums.
        end.check_finite()?;
        Ok(peaks)
    })?;
    Ok(NoiseMaxima { runs })
}
