//! Bands of the sensor noise around Fig. 3's closed-form curves: ±1σ and
//! ±3σ of the error from noise alone, σ(t) from the closed-form covariance
//! ([`noise_covariance`]) at each time the band is drawn at.
//!
//! Around a curve drawn point by point the band is value ± kσ; around an
//! envelope (mode 2 over many periods) it is [lower − kσ, upper + kσ].

use crate::model::noise::Noise;
use crate::model::scenario::Scenario;
use crate::numeric::noise::covariance::noise_covariance;
use crate::numeric::noise::error::NoiseError;
use crate::output::figures::curve::{Band, BandPoint, Curve, Role};
use crate::output::figures::data::Fig3;

/// At most this many times per band: σ(t) is smooth, and each costs a
/// covariance (under a millisecond).
pub const BAND_POINTS: usize = 200;

fn find(curves: &[Curve], axis: char, role: Role) -> Option<&Curve> {
    curves.iter().find(|c| c.axis == axis && c.role == role)
}

/// Adds to every panel of `fig` (for `scenario`, mode 2, and its mode 1 at
/// rate 0) the bands of `noise`, described in the legend as `words`.
pub fn add_noise_bands(
    fig: &mut Fig3,
    scenario: &Scenario,
    noise: &Noise,
    words: &str,
) -> Result<(), NoiseError> {
    let platforms = [scenario.with_rate(0.0).platform(), scenario.platform()];
    for panel in &mut fig.panels {
        let platform = &platforms[panel.mode - 1];
        let position = panel.unit == "km";
        let scale = if position { 1e-3 } else { 1.0 };
        // The curves of a panel share their times: σ once per time.
        let mut sigmas: Vec<(f64, nalgebra::Vector3<f64>)> = Vec::new();
        let mut bands = Vec::new();
        for axis in ['x', 'z'] {
            let index = if axis == 'x' { 0 } else { 2 };
            let (lower, upper) = match (
                find(&panel.closed, axis, Role::Lower),
                find(&panel.closed, axis, Role::Upper),
                find(&panel.closed, axis, Role::Value),
            ) {
                (Some(l), Some(u), _) => (l, u),
                (_, _, Some(v)) => (v, v),
                _ => continue,
            };
            let n = lower.points.len().min(upper.points.len());
            let every = n.div_ceil(BAND_POINTS).max(1);
            let mut indices: Vec<usize> = (0..n).step_by(every).collect();
            if n > 0 && indices.last() != Some(&(n - 1)) {
                indices.push(n - 1);
            }
            let mut points = Vec::new();
            for (j, k) in indices.into_iter().enumerate() {
                let time = lower.points[k].0;
                if sigmas.get(j).is_none_or(|(t, _)| *t != time) {
                    let (dv, ds) = noise_covariance(platform, noise, (time * 60.0).max(0.0))?
                        .resolved_with_measured_angle(scenario.angle_error)
                        .sigma();
                    let s = if position { ds } else { dv } * scale;
                    sigmas.truncate(j);
                    sigmas.push((time, s));
                }
                points.push(BandPoint {
                    time,
                    lower: lower.points[k].1,
                    upper: upper.points[k].1,
                    sigma: sigmas[j].1[index],
                });
            }
            bands.push(Band { axis, points });
        }
        panel.noise = bands;
    }
    fig.noise = words.to_string();
    Ok(())
}
