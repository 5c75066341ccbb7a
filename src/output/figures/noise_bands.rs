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

/// About this many times per band (and the last) around a curve over the
/// whole run: σ(t) and the curve are smooth there, so a band drawn
/// straight between them is within 0.02 % of its panel's range of the
/// exact edge in the paper's Fig. 3 (a test holds every band, at every
/// midpoint, to 0.2 %: 0.08 mm of a 4 cm axis);
/// and pgfplots' fills cost in proportion to them (at 200 a band, a
/// quarter of the report's compile time).
pub const BAND_POINTS: usize = 50;

/// Times per band around an envelope, which rises steeply at first, and
/// in a detail panel (the last periods, drawn in full), whose edges follow
/// the oscillation: 50 would be 0.7 % of the range off, 200 are 0.15 %.
pub const DETAIL_BAND_POINTS: usize = 200;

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
    let platforms = [
        scenario.with_rate(0.0).platform.clone(),
        scenario.platform.clone(),
    ];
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
            // A detail panel is a window that starts after 0; an envelope
            // has a lower curve of its own.
            let most = if panel.window.0 > 0.0 || !std::ptr::eq(lower, upper) {
                DETAIL_BAND_POINTS
            } else {
                BAND_POINTS
            };
            let every = n.div_ceil(most).max(1);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::figures::data::fig3;
    use crate::paper::stim300_noise::stim300_noise;

    #[test]
    fn a_band_drawn_straight_between_its_points_is_within_0_2_percent_of_its_panel() {
        let scenario = Scenario::paper_experiment();
        let noise = stim300_noise(3600.0);
        let mut fig = fig3(&scenario, 6000);
        add_noise_bands(&mut fig, &scenario, &noise, "").unwrap();
        let platforms = [
            scenario.with_rate(0.0).platform.clone(),
            scenario.platform.clone(),
        ];
        let mut worsts = Vec::new();
        for panel in &fig.panels {
            let mut worst = 0.0f64;
            let position = panel.unit == "km";
            let scale = if position { 1e-3 } else { 1.0 };
            for band in &panel.noise {
                let index = if band.axis == 'x' { 0 } else { 2 };
                let upper = (panel.closed.iter())
                    .find(|c| c.axis == band.axis && matches!(c.role, Role::Upper | Role::Value))
                    .unwrap();
                let edge = |p: &BandPoint| p.upper + 3.0 * p.sigma;
                let (top, bottom) = band.points.iter().fold((f64::MIN, f64::MAX), |(t, b), p| {
                    (t.max(edge(p)), b.min(p.lower - 3.0 * p.sigma))
                });
                for w in band.points.windows(2) {
                    // The curve's own point nearest the middle, and σ there.
                    let middle = (w[0].time + w[1].time) / 2.0;
                    let &(time, value) = (upper.points.iter())
                        .min_by(|a, b| (a.0 - middle).abs().total_cmp(&(b.0 - middle).abs()))
                        .unwrap();
                    let (dv, ds) =
                        noise_covariance(&platforms[panel.mode - 1], &noise, time * 60.0)
                            .unwrap()
                            .sigma();
                    let sigma = if position { ds } else { dv }[index] * scale;
                    let f = (time - w[0].time) / (w[1].time - w[0].time);
                    let chord = edge(&w[0]) + f * (edge(&w[1]) - edge(&w[0]));
                    worst = worst.max((chord - (value + 3.0 * sigma)).abs() / (top - bottom));
                }
            }
            worsts.push((panel.title.clone(), worst));
        }
        assert!(
            // 0.2 % of a 4 cm axis is 0.08 mm: not to be seen.
            worsts.iter().all(|(_, w)| *w <= 2e-3),
            "the worst of each panel, of its range: {worsts:#?}"
        );
    }
}
