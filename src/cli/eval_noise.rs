//! The noise part of `rotmod eval`, for a scenario with `[noise]`: the
//! closed-form covariance of (ΔV(T), ΔS(T)) per process and in all, its
//! 1σ beside each value of the text, and the matrices in the JSON.

use nalgebra::Matrix6;
use serde::Serialize;

use rotmod::model::noise::Noise;
use rotmod::numeric::noise::covariance::NoiseCovariance;
use rotmod::numeric::readable::plain;

/// The order and units of the covariance, for the JSON's "units".
pub const COVARIANCE_UNITS: &str = "6x6, rows and columns dV_x dV_y dV_z dS_x dS_y dS_z; m^2/s^2 (dV with dV), m^2/s (dV with dS), m^2 (dS with dS)";

/// The units of σ, for the JSON's "units".
pub const SIGMA_UNITS: &str = "1 sigma at T: dV m/s, dS m";

/// The JSON's "covariance" and "covariance_by_process" (docs/json.md);
/// flattened into the report, so in the order of the keys around them.
#[derive(Serialize)]
pub struct NoiseMatrices {
    covariance: Vec<Vec<f64>>,
    covariance_by_process: ByProcess,
}

#[derive(Serialize)]
struct ByProcess {
    gauss_markov: Vec<Vec<f64>>,
    random_walk: Vec<Vec<f64>>,
    white: Vec<Vec<f64>>,
}

/// The JSON's "sigma".
#[derive(Serialize)]
pub struct NoiseSigma {
    sigma: SigmaJson,
}

#[derive(Serialize)]
struct SigmaJson {
    #[serde(rename = "dS")]
    position_error: Vec<f64>,
    #[serde(rename = "dV")]
    velocity_error: Vec<f64>,
}

/// The JSON's "noise": the scenario's `[noise]` values.
#[derive(Serialize)]
pub struct NoiseValues {
    noise: NoiseJson,
}

#[derive(Serialize)]
struct NoiseJson {
    bias_instability: Vec<f64>,
    bias_random_walk: Vec<f64>,
    correlation_time: Vec<f64>,
    frame: &'static str,
    velocity_random_walk: Vec<f64>,
}

/// The units of the JSON's "noise".
#[derive(Serialize)]
pub struct NoiseUnits {
    bias_instability: &'static str,
    bias_random_walk: &'static str,
    correlation_time: &'static str,
    velocity_random_walk: &'static str,
}

impl Default for NoiseUnits {
    fn default() -> NoiseUnits {
        NoiseUnits {
            bias_instability: "m/s^2",
            bias_random_walk: "m/s^2.5",
            correlation_time: "s",
            velocity_random_walk: "m/s/sqrt(h)",
        }
    }
}

fn xyz(v: &nalgebra::Vector3<f64>) -> Vec<f64> {
    vec![v.x, v.y, v.z]
}

/// What the noise adds to the report.
pub struct NoiseReport {
    /// The scenario's `[noise]`.
    pub noise: Noise,
    /// Its covariance at T, from [`rotmod::evaluate`].
    pub covariance: NoiseCovariance,
}

fn rows(m: &Matrix6<f64>) -> Vec<Vec<f64>> {
    (0..6)
        .map(|i| (0..6).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A value per axis, as the text shows it.
fn per_axis(v: &nalgebra::Vector3<f64>, digits: usize) -> String {
    if v.x == v.y && v.y == v.z {
        plain(v.x, digits)
    } else {
        format!(
            "[{}, {}, {}]",
            plain(v.x, digits),
            plain(v.y, digits),
            plain(v.z, digits)
        )
    }
}

impl NoiseReport {
    /// 1σ of ΔV (`position` false, m/s) or ΔS (m) along `axis` at T.
    pub fn sigma(&self, position: bool, axis: usize) -> f64 {
        let (dv, ds) = self.covariance.sigma();
        if position { ds[axis] } else { dv[axis] }
    }

    /// The processes that are on, in words with their values.
    fn processes(&self) -> (Vec<String>, Vec<&'static str>) {
        let n = &self.noise;
        let mut on = Vec::new();
        let mut off = Vec::new();
        if n.velocity_random_walk.amax() > 0.0 {
            on.push(format!(
                "white (velocity random walk {} m/s/√h)",
                per_axis(&n.velocity_random_walk, 4)
            ));
        } else {
            off.push("white");
        }
        if n.bias_instability.amax() > 0.0 {
            on.push(format!(
                "Gauss–Markov bias (σ {} m/s², τ {} s)",
                per_axis(&n.bias_instability, 4),
                per_axis(&n.correlation_time, 6)
            ));
        } else {
            off.push("Gauss–Markov bias");
        }
        if n.bias_random_walk.amax() > 0.0 {
            on.push(format!(
                "bias random walk (K {} m/s^2.5)",
                per_axis(&n.bias_random_walk, 4)
            ));
        } else {
            off.push("bias random walk");
        }
        (on, off)
    }

    /// The text's lines about the noise, after the table.
    pub fn text_lines(&self, duration: f64) -> String {
        let (on, off) = self.processes();
        let mut out = format!(
            "noise: ± is 1σ at T = {} s of the noise alone, from its closed-form covariance\n  (noise in the block frame, resolved by the measured C~(t), as a navigation does)\n  on:  {}\n",
            plain(duration, 6),
            if on.is_empty() {
                "none".to_string()
            } else {
                on.join(", ")
            }
        );
        if !off.is_empty() {
            out.push_str(&format!("  off: {}\n", off.join(", ")));
        }
        out
    }

    /// The covariance matrices, for the JSON.
    pub fn matrices(&self) -> NoiseMatrices {
        let c = &self.covariance;
        NoiseMatrices {
            covariance: rows(&c.total()),
            covariance_by_process: ByProcess {
                gauss_markov: rows(&c.gauss_markov),
                random_walk: rows(&c.random_walk),
                white: rows(&c.white),
            },
        }
    }

    /// 1σ at T, for the JSON.
    pub fn sigma_json(&self) -> NoiseSigma {
        let (dv, ds) = self.covariance.sigma();
        NoiseSigma {
            sigma: SigmaJson {
                position_error: xyz(&ds),
                velocity_error: xyz(&dv),
            },
        }
    }

    /// The scenario's noise, for the JSON.
    pub fn values(&self) -> NoiseValues {
        let n = &self.noise;
        NoiseValues {
            noise: NoiseJson {
                bias_instability: xyz(&n.bias_instability),
                bias_random_walk: xyz(&n.bias_random_walk),
                correlation_time: xyz(&n.correlation_time),
                frame: "block frame, resolved by the measured C~(t) (14), as a navigation does",
                velocity_random_walk: xyz(&n.velocity_random_walk),
            },
        }
    }
}
