//! The noise processes of [`noise_covariance`] as linear systems: per
//! process its decay rates 1/τ, the drive W of the local state (n, q, p) and
//! the initial covariance of (n, ΔV, ΔS), checked from [`Noise`]; and the
//! split of a process whose axes' rates are far apart into one per axis.
//!
//! [`noise_covariance`]: crate::numeric::noise::covariance::noise_covariance

use nalgebra::Vector3;

use crate::model::noise::Noise;
use crate::model::schedule::Platform;
use crate::numeric::noise::error::NoiseError;
use crate::numeric::noise::segment::M9;

const AXES: [char; 3] = ['x', 'y', 'z'];

/// One noise process: its decay 1/τ, drive W of the local state (n, q, p)
/// and initial covariance of (n, ΔV, ΔS).
#[derive(Clone)]
pub(crate) struct Process {
    pub(crate) name: &'static str,
    pub(crate) key: &'static str,
    pub(crate) decay: Vector3<f64>,
    pub(crate) drive: M9,
    pub(crate) initial: M9,
}

impl Process {
    /// Whether the noise state n is never driven nor started (white
    /// noise): then its gain, and the gain's rounding, reach nothing.
    pub(crate) fn quiet(&self) -> bool {
        self.drive.fixed_view::<3, 3>(0, 0).amax() == 0.0
            && self.initial.fixed_view::<3, 3>(0, 0).amax() == 0.0
    }

    /// The same process with its drive and start multiplied by `factor`.
    pub(crate) fn scaled(&self, factor: f64) -> Process {
        Process {
            drive: self.drive * factor,
            initial: self.initial * factor,
            ..self.clone()
        }
    }
}

fn check(key: &'static str, v: &Vector3<f64>) -> Result<(), NoiseError> {
    for (i, &value) in v.iter().enumerate() {
        if !(value.is_finite() && value >= 0.0) {
            return Err(NoiseError::Value {
                key,
                axis: AXES[i],
                value,
            });
        }
    }
    Ok(())
}

/// The shortest run, in correlation times, from which a Gauss–Markov axis
/// is taken as white noise of density 2σ²τ (see [`processes`]).
const WHITE_RUN: f64 = 1e17;

/// The largest ωτ at which it is, ω the platform's fastest rate.
const WHITE_TURN: f64 = 1e-9;

/// The smallest τ⁵ whose Taylor step stays clear of f64's subnormals: the
/// drive is scaled to W = 1 ([`noise_covariance`]), the step's ΔS block is
/// about W·h⁵/20 ≥ 5e-5·τ⁵ (h ≥ τ/4), and its terms are summed to 1e-19
/// of it (τ ≥ 2.6e-57 s).
///
/// [`noise_covariance`]: crate::numeric::noise::covariance::noise_covariance
const SMALLEST_STEP: f64 = 1e-284;

/// The fastest |ω| of `platform`, rad/s.
pub(crate) fn fastest_rate(platform: &Platform) -> f64 {
    match platform {
        Platform::Continuous(rate) => rate.abs(),
        Platform::Schedule(s) => s
            .stages()
            .iter()
            .map(|st| st.rate().abs())
            .fold(0.0, f64::max),
    }
}

/// The three processes of `noise` over a run of `t` s on `platform`.
///
/// A Gauss–Markov axis whose τ is at most t/[`WHITE_RUN`] and
/// [`WHITE_TURN`]/ω is white noise of density 2σ²τ (no n state): the exact
/// covariance differs by the end terms, relative O(τ/t) (static
/// Var ΔV = 2σ²τt·(1 − (τ/t)(1 − e^{−t/τ})), ΔS 3τ/t), and by O((ωτ)²)
/// under rotation, below 3e-17. Its own map would take a step of τ/2: 1/τ
/// and T/τ overflow for τ = 1e-300 s (a false "overflows the largest f64"),
/// and the ΔS block of the step, ~τ⁵, underflows to 0 for τ = 1e-200 s
/// (a variance of 5e-198 read as exactly 0). A τ below ~2.6e-57 s on a run
/// shorter than 1e17 τ is an error ([`NoiseError::ShortCorrelationTime`]).
pub(crate) fn processes(
    noise: &Noise,
    platform: &Platform,
    t: f64,
) -> Result<[Process; 3], NoiseError> {
    check("velocity_random_walk", &noise.velocity_random_walk)?;
    check("bias_instability", &noise.bias_instability)?;
    check("correlation_time", &noise.correlation_time)?;
    check("bias_random_walk", &noise.bias_random_walk)?;
    let density = noise.white_density();
    let fastest = fastest_rate(platform);
    let mut white = M9::zeros();
    let mut markov = M9::zeros();
    let mut markov_start = M9::zeros();
    let mut decay = Vector3::zeros();
    let mut walk = M9::zeros();
    for i in 0..3 {
        white[(3 + i, 3 + i)] = density[i];
        let (sigma, tau) = (noise.bias_instability[i], noise.correlation_time[i]);
        if sigma > 0.0 {
            if tau <= 0.0 {
                return Err(NoiseError::CorrelationTime {
                    axis: AXES[i],
                    value: tau,
                });
            }
            if tau <= t / WHITE_RUN && fastest * tau <= WHITE_TURN {
                markov[(3 + i, 3 + i)] = 2.0 * sigma * sigma * tau;
            } else if tau.powi(5) < SMALLEST_STEP {
                return Err(NoiseError::ShortCorrelationTime {
                    axis: AXES[i],
                    sigma,
                    tau,
                    duration: t,
                });
            } else {
                decay[i] = 1.0 / tau;
                markov[(i, i)] = 2.0 * sigma * sigma / tau;
                markov_start[(i, i)] = sigma * sigma;
            }
        }
        walk[(i, i)] = noise.bias_random_walk[i] * noise.bias_random_walk[i];
    }
    Ok([
        Process {
            name: "white",
            key: "velocity_random_walk",
            decay: Vector3::zeros(),
            drive: white,
            initial: M9::zeros(),
        },
        Process {
            name: "Gauss-Markov",
            key: "bias_instability",
            decay,
            drive: markov,
            initial: markov_start,
        },
        Process {
            name: "random-walk",
            key: "bias_random_walk",
            decay: Vector3::zeros(),
            drive: walk,
            initial: M9::zeros(),
        },
    ])
}
