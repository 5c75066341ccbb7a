//! Table 2 weighed against the accelerometers' noise: for each row and
//! each correlation time of the STIM300 datasheet noise
//! ([`stim300_noise`](crate::paper::stim300_noise)), the σ at T of the
//! error from noise alone (closed form, [`noise_covariance`]) in mode 1
//! (static) and mode 2 (rotating), the experiment's excess over rotmod's
//! deterministic maximum in units of that σ, and, by Monte-Carlo
//! ([`noise_maxima`]), the law of the maximum over [0, T] of the |error|
//! from noise alone and the probability that it reaches the excess.
//!
//! A maximum over the run is not a value at T, so the probability is the
//! figure to weigh a measured maximum against; σ at T only scales it.
//!
//! The Monte-Carlo samples at [`NOISE_RATE`] Hz: the white noise's ΔV is a
//! Brownian motion whose sampled maximum falls short of the continuous one
//! by about 0.5826·σ_h, σ_h = N·√h (N = VRW/60, h the step); at 10 Hz that
//! is 1.8e-4 m/s, which [`Table2Noise::velocity_sampling_bias`] gives and a
//! test holds small against every σ of ΔV. ΔS is smooth (its rate is ΔV),
//! so its sampled maximum is short by at most max|ΔV|·h.

use crate::model::scenario::Scenario;
use crate::numeric::noise::covariance::noise_covariance;
use crate::numeric::noise::error::NoiseError;
use crate::numeric::simulate::maxima::{MaximumSummary, Peaks, noise_maxima};
use crate::numeric::simulate::sampling::{Sampling, SimulateError};
use crate::paper::stim300_noise::{CORRELATION_TIMES, SEED, VELOCITY_RANDOM_WALK, stim300_noise};
use crate::paper::table2::Row;

/// The Monte-Carlo's sample rate, Hz: white noise plus a bias with
/// τ ≥ 600 s needs no more (see the module's docs for the bias it leaves).
pub const NOISE_RATE: f64 = 10.0;

/// The Monte-Carlo's number of runs per correlation time, mode 1 and
/// mode 2: a fraction p is known to √(p(1 − p)/N), at most 2.9 % at
/// N = 300 (mode 2, whose excess is in question) and 5 % at N = 100. At
/// 10 Hz a 90-minute run costs about 7 ms of CPU: the 800 runs add about
/// 6 s of CPU to `reproduce`, 3 s on two cores.
pub const NOISE_RUNS: [u64; 2] = [100, 300];

/// The shortfall of a sampled Brownian maximum, in steps' σ (Broadie,
/// Glasserman and Kou, 1997: −ζ(1/2)/√(2π)).
const SAMPLED_MAXIMUM_SHORTFALL: f64 = 0.5826;

/// The law of max over [0, T] of one |error| from noise alone, in the
/// table's unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaximumLaw {
    /// Its median over the runs.
    pub median: f64,
    /// Its 95th percentile.
    pub p95: f64,
    /// The fraction of runs whose maximum reaches the row's excess.
    pub reach: f64,
    /// That fraction's binomial standard error.
    pub standard_error: f64,
}

/// One row of Table 2 against the noise.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseRow {
    /// The quantity, e.g. `V_x`.
    pub quantity: &'static str,
    /// Its unit in the table: m/s or km.
    pub unit: &'static str,
    /// Per mode (1, 2): the experiment − rotmod's maximum, table's unit.
    pub excess: [f64; 2],
    /// Per correlation time ([`CORRELATION_TIMES`]) and mode: σ at T from
    /// the noise alone, table's unit.
    pub sigma: [[f64; 2]; 2],
    /// Per correlation time and mode: the law of the maximum over [0, T].
    pub maximum: [[MaximumLaw; 2]; 2],
}

impl NoiseRow {
    /// The excess of `mode` (0: mode 1, 1: mode 2) in σ of correlation
    /// time number `tau`.
    pub fn excess_sigmas(&self, tau: usize, mode: usize) -> f64 {
        self.excess[mode] / self.sigma[tau][mode]
    }
}

/// Table 2 against the datasheet noise, with how it was computed.
#[derive(Clone, Debug, PartialEq)]
pub struct Table2Noise {
    /// The rows, as Table 2's.
    pub rows: Vec<NoiseRow>,
    /// The correlation times, s.
    pub correlation_times: [f64; 2],
    /// Monte-Carlo runs per correlation time, for mode 1 and mode 2.
    pub runs: [u64; 2],
    /// Their sample rate, Hz.
    pub rate: f64,
    /// Their seed (run k: seed + k).
    pub seed: u64,
}

impl Table2Noise {
    /// How far the sampled maximum of the white part of ΔV falls short of
    /// the continuous one, m/s: 0.5826·N·√h.
    pub fn velocity_sampling_bias(&self) -> f64 {
        SAMPLED_MAXIMUM_SHORTFALL * VELOCITY_RANDOM_WALK / 60.0 * (1.0 / self.rate).sqrt()
    }
}

/// Why Table 2's noise figures could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum Table2NoiseError {
    /// The closed-form covariance failed.
    #[error("Table 2 noise, tau = {tau} s: covariance: {source}")]
    Covariance {
        /// The correlation time.
        tau: f64,
        /// What failed.
        source: NoiseError,
    },
    /// The covariance of Fig. 3's noise bands failed.
    #[error("Fig. 3 noise bands: covariance: {source}")]
    Bands {
        /// What failed.
        source: NoiseError,
    },
    /// The Monte-Carlo failed.
    #[error("Table 2 noise, tau = {tau} s: Monte-Carlo: {source}")]
    MonteCarlo {
        /// The correlation time.
        tau: f64,
        /// What failed.
        source: SimulateError,
    },
}

/// The axis of a Table 2 quantity (`V_x` → 0, `S_z` → 2) and its scale
/// from m/s or m to the table's unit.
fn axis_and_scale(quantity: &str) -> (usize, f64) {
    let axis = if quantity.ends_with('x') { 0 } else { 2 };
    let scale = if quantity.starts_with('V') { 1.0 } else { 1e-3 };
    (axis, scale)
}

/// Table 2's `rows` (of [`table2`](crate::paper::table2::table2) for
/// `mode1`, `mode2`) against the STIM300 datasheet noise: σ at T, excess
/// in σ, and the Monte-Carlo law of the maximum, [`NOISE_RUNS`] runs at
/// [`NOISE_RATE`] Hz per mode and correlation time.
pub fn table2_noise(
    rows: &[Row],
    mode1: &Scenario,
    mode2: &Scenario,
) -> Result<Table2Noise, Table2NoiseError> {
    table2_noise_with(rows, mode1, mode2, NOISE_RUNS, NOISE_RATE)
}

/// [`table2_noise`] with `runs` runs (mode 1, mode 2) at `rate` Hz.
pub fn table2_noise_with(
    rows: &[Row],
    mode1: &Scenario,
    mode2: &Scenario,
    runs: [u64; 2],
    rate: f64,
) -> Result<Table2Noise, Table2NoiseError> {
    let excess: Vec<[f64; 2]> = rows
        .iter()
        .map(|r| [r.modes[0].excess(), r.modes[1].excess()])
        .collect();
    // Per τ and mode: the σ of (ΔV, ΔS) and the summary of the maxima.
    let mut laws = Vec::new();
    for tau in CORRELATION_TIMES {
        let mut per_mode = Vec::new();
        // Mode 2 first: it is the one whose excess is in question.
        for (mode, scenario) in [(1, mode2), (0, mode1)] {
            let mut noisy = scenario.clone();
            noisy.noise = Some(stim300_noise(tau));
            let covariance = noise_covariance(&noisy.platform, &stim300_noise(tau), noisy.duration)
                .map_err(|source| Table2NoiseError::Covariance { tau, source })?
                .resolved_with_measured_angle(noisy.angle_error);
            let mut thresholds = Peaks::default();
            for (r, e) in rows.iter().zip(&excess) {
                let (axis, scale) = axis_and_scale(r.quantity);
                if scale == 1.0 {
                    thresholds.velocity[axis] = e[mode];
                } else {
                    thresholds.position[axis] = e[mode] / scale;
                }
            }
            let monte_carlo = |source| Table2NoiseError::MonteCarlo { tau, source };
            let sampling = Sampling::new(noisy.duration, rate).map_err(monte_carlo)?;
            let summary: MaximumSummary = noise_maxima(&noisy, &sampling, runs[mode], &|_| ())
                .map_err(monte_carlo)?
                .summary(&thresholds);
            per_mode.push((mode, covariance.sigma(), summary));
        }
        per_mode.sort_by_key(|(mode, ..)| *mode);
        laws.push(per_mode);
    }
    let rows = rows
        .iter()
        .zip(excess)
        .map(|(r, excess)| {
            let (axis, scale) = axis_and_scale(r.quantity);
            let velocity = scale == 1.0;
            let pick = |tau: usize, mode: usize| {
                let (_, (dv, ds), summary) = &laws[tau][mode];
                let sigma = if velocity { dv[axis] } else { ds[axis] * scale };
                let (q, reach) = if velocity {
                    (
                        summary.quantiles.velocity[axis],
                        summary.reach.velocity[axis],
                    )
                } else {
                    (
                        summary.quantiles.position[axis],
                        summary.reach.position[axis],
                    )
                };
                let law = MaximumLaw {
                    median: q.median * scale,
                    p95: q.p95 * scale,
                    reach: reach.fraction,
                    standard_error: reach.standard_error,
                };
                (sigma, law)
            };
            let cell = |tau| [pick(tau, 0), pick(tau, 1)];
            let [t0, t1] = [cell(0), cell(1)];
            NoiseRow {
                quantity: r.quantity,
                unit: r.unit,
                excess,
                sigma: [[t0[0].0, t0[1].0], [t1[0].0, t1[1].0]],
                maximum: [[t0[0].1, t0[1].1], [t1[0].1, t1[1].1]],
            }
        })
        .collect();
    Ok(Table2Noise {
        rows,
        correlation_times: CORRELATION_TIMES,
        runs,
        rate,
        seed: SEED,
    })
}
