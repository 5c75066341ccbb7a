//! The noise part of `rotmod eval`, for a scenario with `[noise]`: the
//! closed-form covariance of (ΔV(T), ΔS(T)) per process and in all, its
//! 1σ beside each value of the text, and the matrices in the JSON.

use std::path::Path;

use nalgebra::Matrix6;
use serde_json::{Value, json};

use rotmod::{Noise, NoiseCovariance, Scenario, noise_covariance};

use super::Failure;
use super::number::plain;

/// The order and units of the covariance, for the JSON's "units".
const COVARIANCE_UNITS: &str = "6x6, rows and columns dV_x dV_y dV_z dS_x dS_y dS_z; m^2/s^2 (dV with dV), m^2/s (dV with dS), m^2 (dS with dS)";

/// What the noise adds to the report.
pub struct NoiseReport {
    noise: Noise,
    covariance: NoiseCovariance,
}

/// The covariance at T of the scenario's noise; `None` without `[noise]`.
pub fn noise_report(path: &Path, scenario: &Scenario) -> Result<Option<NoiseReport>, Failure> {
    let Some(noise) = &scenario.noise else {
        return Ok(None);
    };
    // Resolved with the measured C̃, as a navigation (and `simulate`) does:
    // with Δφ ≠ 0 and unequal x and z noise the true C's σ is not the
    // error's (σ(ΔV_z) was 0 where the runs spread by 0.059 m/s).
    let covariance = noise_covariance(&scenario.platform(), noise, scenario.duration)
        .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?
        .resolved_with_measured_angle(scenario.angle_error);
    if let Some(w) = covariance.warning() {
        super::output::note(&format!("warning: {}: {w}", path.display()));
    }
    Ok(Some(NoiseReport {
        noise: noise.clone(),
        covariance,
    }))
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

    /// Adds "sigma", "covariance", "covariance_by_process", "noise" and
    /// their units to the JSON object `value`.
    pub fn add_to_json(&self, value: &mut Value) {
        let (dv, ds) = self.covariance.sigma();
        let c = &self.covariance;
        let n = &self.noise;
        let xyz = |v: &nalgebra::Vector3<f64>| vec![v.x, v.y, v.z];
        value["sigma"] = json!({ "dV": xyz(&dv), "dS": xyz(&ds) });
        value["covariance"] = json!(rows(&c.total()));
        value["covariance_by_process"] = json!({
            "white": rows(&c.white),
            "gauss_markov": rows(&c.gauss_markov),
            "random_walk": rows(&c.random_walk),
        });
        value["noise"] = json!({
            "velocity_random_walk": xyz(&n.velocity_random_walk),
            "bias_instability": xyz(&n.bias_instability),
            "correlation_time": xyz(&n.correlation_time),
            "bias_random_walk": xyz(&n.bias_random_walk),
            "frame": "block frame, resolved by the measured C~(t) (14), as a navigation does",
        });
        value["units"]["sigma"] = json!("1 sigma at T: dV m/s, dS m");
        value["units"]["covariance"] = json!(COVARIANCE_UNITS);
        value["units"]["noise"] = json!({
            "velocity_random_walk": "m/s/sqrt(h)",
            "bias_instability": "m/s^2",
            "correlation_time": "s",
            "bias_random_walk": "m/s^2.5",
        });
    }
}
