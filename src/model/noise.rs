//! Sensor noise of the accelerometers, the scenario's `[noise]` table.
//!
//! ```toml
//! [noise]
//! velocity_random_walk = 0.07      # white acceleration noise, m/s/√h
//! bias_instability = 4.9e-4        # first-order Gauss–Markov bias, steady-state σ, m/s²
//! correlation_time = 600.0         # its τ, s
//! bias_random_walk = 1.0e-6        # random walk of the bias, K in m/s^2.5
//! seed = 1
//! ```
//!
//! Every key is required once the table is present; 0 turns a process off.
//! Each value but `seed` is a scalar (the same on every axis) or
//! `[x, y, z]`; the axes are independent. The noise n(t) is in the block's
//! frame and enters the error as C(t)ᵀ·n(t), like K0. The three processes:
//! - white noise of two-sided density N² (N = VRW/60 in m/s/√s): a static
//!   platform gives σ(ΔV(T)) = N·√T;
//! - a Gauss–Markov bias ḃ = −b/τ + w of steady-state σ, started from its
//!   stationary law (b(0) ~ N(0, σ²)), so E b(t)b(s) = σ²·e^{−|t−s|/τ};
//! - a random walk of the bias, ḃ = K·w, started at b(0) = 0, so
//!   E b(t)b(s) = K²·min(t, s).
//!
//! ```
//! use rotmod::Scenario;
//! let text = rotmod::model::scenario::PAPER_EXPERIMENT.to_string()
//!     + "[noise]\nvelocity_random_walk = [0.07, 0.07, 0.06]\nbias_instability = 4.9e-4\n\
//!        correlation_time = 600.0\nbias_random_walk = 0.0\nseed = 1\n";
//! let noise = Scenario::parse(&text, "n.toml").unwrap().noise.unwrap();
//! assert_eq!(noise.velocity_random_walk.z, 0.06);
//! assert_eq!(noise.bias_instability.y, 4.9e-4);
//! ```

use nalgebra::Vector3;

use crate::algebra::symbol::Axis;
use crate::model::noise::parameter::NoiseParameter;
use serde::Deserialize;

pub mod derivation;
pub(crate) mod gauss_markov;
pub mod parameter;

/// The accelerometers' noise, per axis of the block.
#[derive(Clone, Debug, PartialEq)]
pub struct Noise {
    /// White acceleration noise as velocity random walk, m/s/√h.
    pub velocity_random_walk: Vector3<f64>,
    /// Steady-state σ of the Gauss–Markov bias (bias instability), m/s².
    pub bias_instability: Vector3<f64>,
    /// Its correlation time τ, s (> 0 where the bias instability is set).
    pub correlation_time: Vector3<f64>,
    /// K of the bias random walk, Var b(t) = K²·t, m/s^2.5.
    pub bias_random_walk: Vector3<f64>,
    /// Seed of the random generator (run r uses seed + r).
    pub seed: u64,
}

impl Noise {
    /// The white noise's density N² per axis, m²/s³ (N = VRW/60).
    pub fn white_density(&self) -> Vector3<f64> {
        self.velocity_random_walk.map(|v| (v / 60.0) * (v / 60.0))
    }

    /// The value of the symbol `p` of `axis` (`N_x` = VRW/60, `sigma_x`,
    /// `tau_x`, `K_x`, `E_x` = e^{−T/τ} at `duration` T, 0 when τ = 0, and
    /// `L_x` = 1/(1 + ω²τ²) at `rate` ω).
    pub fn value(&self, p: NoiseParameter, axis: Axis, duration: f64, rate: f64) -> f64 {
        let i = axis.index();
        match p {
            NoiseParameter::White => self.velocity_random_walk[i] / 60.0,
            NoiseParameter::Instability => self.bias_instability[i],
            NoiseParameter::CorrelationTime => self.correlation_time[i],
            NoiseParameter::Walk => self.bias_random_walk[i],
            NoiseParameter::Decay => match self.correlation_time[i] {
                tau if tau > 0.0 => (-duration / tau).exp(),
                _ => 0.0,
            },
            NoiseParameter::Lorentz => {
                let x = rate * self.correlation_time[i];
                1.0 / (1.0 + x * x)
            }
        }
    }
}

/// The `[noise]` table as the file spells it.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct NoiseFile {
    velocity_random_walk: PerAxis,
    bias_instability: PerAxis,
    correlation_time: PerAxis,
    bias_random_walk: PerAxis,
    seed: u64,
}

/// A scalar, or exactly three numbers `[x, y, z]`.
#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "expected a number or exactly 3 numbers [x, y, z]"
)]
enum PerAxis {
    Scalar(f64),
    Xyz(Vec<toml::Value>),
}

/// A bad `[noise]` value: the key (with its axis when given per axis), the
/// value as written and why it is refused.
pub(super) struct Invalid {
    pub(super) key: String,
    pub(super) value: String,
    pub(super) reason: &'static str,
}

impl PerAxis {
    fn values(&self, key: &str) -> Result<Vector3<f64>, Invalid> {
        let numbers: Vec<f64> = match self {
            PerAxis::Scalar(x) => vec![*x; 3],
            PerAxis::Xyz(items) => {
                let shown = items
                    .iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(", ");
                let mut numbers = Vec::new();
                for item in items {
                    match item {
                        toml::Value::Float(x) => numbers.push(*x),
                        toml::Value::Integer(i) => numbers.push(*i as f64),
                        _ => {
                            return Err(Invalid {
                                key: format!("noise.{key}"),
                                value: format!("[{shown}]"),
                                reason: "expected a number or exactly 3 numbers [x, y, z]",
                            });
                        }
                    }
                }
                if numbers.len() != 3 {
                    return Err(Invalid {
                        key: format!("noise.{key}"),
                        value: format!("[{shown}]"),
                        reason: "expected a number or exactly 3 numbers [x, y, z]",
                    });
                }
                numbers
            }
        };
        Ok(Vector3::new(numbers[0], numbers[1], numbers[2]))
    }
}

impl NoiseFile {
    /// The validated noise, each bad value named as the file writes it
    /// (`noise.KEY` for a scalar, `noise.KEY[x]` per axis).
    pub(super) fn validate(&self) -> Result<Noise, Invalid> {
        let noise = Noise {
            velocity_random_walk: self.velocity_random_walk.values("velocity_random_walk")?,
            bias_instability: self.bias_instability.values("bias_instability")?,
            correlation_time: self.correlation_time.values("correlation_time")?,
            bias_random_walk: self.bias_random_walk.values("bias_random_walk")?,
            seed: self.seed,
        };
        noise.check().map_err(|bad| {
            let written = match bad.key {
                "velocity_random_walk" => &self.velocity_random_walk,
                "bias_instability" => &self.bias_instability,
                "correlation_time" => &self.correlation_time,
                _ => &self.bias_random_walk,
            };
            Invalid {
                key: match written {
                    PerAxis::Scalar(_) => format!("noise.{}", bad.key),
                    PerAxis::Xyz(_) => format!("noise.{}[{}]", bad.key, bad.axis.letter()),
                },
                value: crate::model::schedule::exact::short(bad.value),
                reason: bad.reason,
            }
        })?;
        Ok(noise)
    }
}

/// A value of a [`Noise`] its rules refuse: the key of `[noise]`, the axis,
/// the value and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BadNoiseValue {
    pub(crate) key: &'static str,
    pub(crate) axis: Axis,
    pub(crate) value: f64,
    pub(crate) reason: &'static str,
}

impl Noise {
    /// The rules on the values, written once for a file's `[noise]` and a
    /// `Noise` built in code (which `Scenario::validate` checks): every
    /// value finite and not negative, and a correlation time above 0 (with
    /// a finite 1/τ) where the bias instability is set. The first value
    /// refused, key by key, then axis by axis.
    pub(crate) fn check(&self) -> Result<(), BadNoiseValue> {
        let keys = [
            ("velocity_random_walk", self.velocity_random_walk),
            ("bias_instability", self.bias_instability),
            ("correlation_time", self.correlation_time),
            ("bias_random_walk", self.bias_random_walk),
        ];
        for (key, values) in keys {
            for axis in Axis::ALL {
                let value = values[axis.index()];
                let bad = |reason| {
                    Err(BadNoiseValue {
                        key,
                        axis,
                        value,
                        reason,
                    })
                };
                if !value.is_finite() {
                    return bad("must be a finite number");
                }
                // A correlation time's bound depends on the bias
                // instability of its axis (> 0 where it is set, >= 0
                // elsewhere): checked below, so that −1 and 0 hear one
                // bound.
                if value < 0.0 && key != "correlation_time" {
                    return bad("must be >= 0");
                }
            }
        }
        for axis in Axis::ALL {
            let i = axis.index();
            let tau = self.correlation_time[i];
            let bad = |reason| {
                Err(BadNoiseValue {
                    key: "correlation_time",
                    axis,
                    value: tau,
                    reason,
                })
            };
            // A subnormal τ makes 1/τ infinite: the covariance would then
            // overflow and blame the bias instability.
            if self.bias_instability[i] > 0.0 && tau > 0.0 && !(1.0 / tau).is_finite() {
                return bad("too small: 1/τ is not a finite number");
            }
            if self.bias_instability[i] > 0.0 && tau <= 0.0 {
                return bad("must be > 0 when noise.bias_instability is set");
            }
            if tau < 0.0 {
                return bad("must be >= 0 (it is unused while noise.bias_instability is 0)");
            }
        }
        Ok(())
    }
}
