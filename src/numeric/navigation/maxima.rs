//! max |ψ_i|, |φ_i|, |δV_i|, |δS_i| over [0, T] with their times through
//! the navigation loop (issue 19), in f64.
//!
//! With the loop the errors are not periodic (the Schuler period, 84.4 min,
//! beside the rotation's), so the run is walked segment by segment: each
//! segment is scanned on a grid of at least [`SAMPLES_PER_PERIOD`] points
//! per period of the fastest frequency the state can carry (twice the
//! fastest turn rate, the forcing's second harmonic, plus ω_s and 2Ω, the
//! free response's), each step the closed-form map of that step (the
//! shape's exponential once, the harmonics from the step's start
//! orientation; the steps of a segment share one map, their forcings the
//! segment's shifted in angle). The [`CANDIDATES`] largest local maxima of
//! each |x_i| on the grid are refined by golden section over the two steps
//! around them, each trial the state's Taylor series about the point
//! before, summed to f64's precision (the closed form of that step where
//! the series would not converge in [`SERIES_TERMS`] terms or cancels).
//! The work grows with T
//! (one step per grid point): it is estimated first and refused past a
//! limit ([`MAX_SCAN_SAMPLES`] unless lifted).

use nalgebra::{Matrix3, SVector};

use crate::algebra::symbol::Axis;
use crate::model::navigation::Navigation;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::model::schedule::shapes::rotation;
use crate::numeric::navigation::run::{
    Inputs, NavigationErrors, NavigationRunError, Piece, cycle_pieces,
};
use crate::numeric::navigation::segment::ShapeResponse;

/// Grid points per period of the fastest frequency: |x_i| between two
/// points is then near a cosine's peak, which golden section refines.
pub const SAMPLES_PER_PERIOD: f64 = 8.0;

/// The local maxima of the grid refined per component.
pub const CANDIDATES: usize = 3;

/// The most grid points scanned (about a microsecond each).
pub const MAX_SCAN_SAMPLES: u64 = 20_000_000;

/// One maximum: max |x_i| and the time it is reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Maximum {
    /// The value, in the component's unit.
    pub value: f64,
    /// Its time, s.
    pub time: f64,
}

/// The maxima of the twelve components, x y z each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationMaxima {
    /// |ψ_i|, rad.
    pub attitude: [Maximum; 3],
    /// |φ_i| = |ψ_i − δθ_i|, rad.
    pub true_frame_attitude: [Maximum; 3],
    /// |δV_i|, m/s.
    pub velocity: [Maximum; 3],
    /// |δS_i|, m.
    pub position: [Maximum; 3],
}

/// A grid point: its time, state and where its step starts.
struct Sample {
    time: f64,
    state: SVector<f64, 9>,
    /// The segment's axis and rate, and C at this point.
    axis: Option<Axis>,
    rate: f64,
    orientation: Matrix3<f64>,
    /// The time left in the segment after this point.
    left: f64,
}

/// ψ, φ, δV, δS of a state, as twelve numbers.
fn components(x: &SVector<f64, 9>, nav: &Navigation) -> [f64; 12] {
    let e = NavigationErrors {
        attitude: [x[0], x[1], x[2]],
        velocity: [x[3], x[4], x[5]],
        position: [x[6], x[7], x[8]],
    };
    let phi = e.true_frame_attitude(nav);
    [
        x[0], x[1], x[2], phi[0], phi[1], phi[2], x[3], x[4], x[5], x[6], x[7], x[8],
    ]
}

/// The segments of [0, T] in order, as (piece, C at its start, length).
fn segments(platform: &Platform, duration: f64) -> Vec<(Option<Axis>, f64, Matrix3<f64>, f64)> {
    if let Platform::Continuous(w) = platform
        && *w == 0.0
    {
        return vec![(None, 0.0, Matrix3::identity(), duration)];
    }
    let (pieces, turn, _, _): (Vec<Piece<f64>>, _, _, _) = cycle_pieces(platform);
    let mut out = Vec::new();
    let (mut t, mut shift) = (0.0, Matrix3::identity());
    let cycle: f64 = pieces.iter().map(|p| p.length).sum();
    if cycle <= 0.0 {
        return out;
    }
    'cycles: loop {
        for p in &pieces {
            if t >= duration {
                break 'cycles;
            }
            let run = p.length.min(duration - t);
            out.push((p.axis, p.rate, p.start * shift, run));
            t += p.length;
        }
        shift *= turn;
    }
    out
}

/// The maxima of `scenario` under `nav`, scanning at most `max_samples`
/// grid points.
pub fn navigation_maxima(
    scenario: &Scenario,
    nav: &Navigation,
    max_samples: u64,
) -> Result<NavigationMaxima, NavigationRunError> {
    let mut inputs = Inputs::<f64>::new(scenario, nav)?;
    let duration = scenario.duration;
    // The estimate before any work: the cycles in T times their grid.
    let (pieces, _, cycle, _): (Vec<Piece<f64>>, _, _, _) = cycle_pieces(&scenario.platform);
    let fastest_turn = pieces.iter().map(|p| p.rate.abs()).fold(0.0, f64::max);
    let schuler = if nav.schuler {
        nav.schuler_frequency()
    } else {
        0.0
    };
    let earth = if nav.latitude.is_some() {
        nav.earth_rate
    } else {
        0.0
    };
    let fastest = 2.0 * fastest_turn + schuler + 2.0 * earth;
    let step = if fastest > 0.0 {
        std::f64::consts::TAU / fastest / SAMPLES_PER_PERIOD
    } else {
        f64::INFINITY
    };
    let cycles = match scenario.platform {
        Platform::Continuous(0.0) => 1.0,
        _ => (duration / cycle).ceil(),
    };
    let estimate = duration / step + cycles * pieces.len() as f64 + 1.0;
    if estimate > max_samples as f64 {
        return Err(NavigationRunError::TooManySamples {
            duration,
            samples: estimate,
            limit: max_samples,
        });
    }
    let mut samples = vec![Sample {
        time: 0.0,
        state: SVector::zeros(),
        axis: None,
        rate: 0.0,
        orientation: Matrix3::identity(),
        left: 0.0,
    }];
    let mut t = 0.0;
    let mut x = SVector::<f64, 9>::zeros();
    for (axis, rate, start, length) in segments(&scenario.platform, duration) {
        let n = (length / step).ceil().max(1.0);
        let h = length / n;
        let n = n as u64;
        let mut c = start;
        // Every step of a segment has its shape; step j's forcing is the
        // segment's with θ shifted by θⱼ = w·j·h, so its offset is
        // W₀h₀ + Σₘ cos mθⱼ·(Wₘᶜhₘᶜ + Wₘˢhₘˢ) + sin mθⱼ·(Wₘᶜhₘˢ − Wₘˢhₘᶜ),
        // five vectors formed once per segment.
        let shape = inputs.shape(rate, h);
        let forcing = inputs.forcing(axis, rate, &start);
        let w = &shape.responses;
        let constant = w[0] * forcing[0];
        let parts: [(SVector<f64, 9>, SVector<f64, 9>); 2] = std::array::from_fn(|m| {
            let (wc, ws, hc, hs) = (
                &w[2 * m + 1],
                &w[2 * m + 2],
                &forcing[2 * m + 1],
                &forcing[2 * m + 2],
            );
            (wc * hc + ws * hs, wc * hs - ws * hc)
        });
        for j in 0..n {
            // The point this step starts from carries the step's segment.
            let last = samples.last_mut().expect("the start");
            (last.axis, last.rate, last.orientation) = (axis, rate, c);
            last.left = length - j as f64 * h;
            let mut offset = constant;
            for (m, (cosine, sine)) in parts.iter().enumerate() {
                let (sin, cos) = (rate * (m + 1) as f64 * j as f64 * h).sin_cos();
                offset += cosine * cos + sine * sin;
            }
            x = shape.transition * x + offset;
            let angle = rate * (j + 1) as f64 * h;
            c = match axis {
                Some(a) => rotation(a, angle.cos(), angle.sin()) * start,
                None => start,
            };
            samples.push(Sample {
                time: t + (j + 1) as f64 * h,
                state: x,
                axis,
                rate,
                orientation: c,
                left: length - (j + 1) as f64 * h,
            });
        }
        t += length;
    }
    let f = inputs.f;
    let grid: Vec<[f64; 12]> = samples.iter().map(|s| components(&s.state, nav)).collect();
    let best: [Maximum; 12] =
        std::array::from_fn(|i| refine(&samples, &grid, i, &f, &mut inputs, nav));
    Ok(NavigationMaxima {
        attitude: [best[0], best[1], best[2]],
        true_frame_attitude: [best[3], best[4], best[5]],
        velocity: [best[6], best[7], best[8]],
        position: [best[9], best[10], best[11]],
    })
}

/// The refined maximum of component `i`: the best grid point, raised by
/// golden section around each of the [`CANDIDATES`] largest local maxima.
fn refine(
    samples: &[Sample],
    grid: &[[f64; 12]],
    i: usize,
    f: &crate::numeric::navigation::system::Matrix9<f64>,
    inputs: &mut Inputs<f64>,
    nav: &Navigation,
) -> Maximum {
    let value = |k: usize| grid[k][i].abs();
    let mut peaks: Vec<usize> = (0..samples.len())
        .filter(|&k| {
            (k == 0 || value(k) >= value(k - 1))
                && (k + 1 == samples.len() || value(k) >= value(k + 1))
        })
        .collect();
    peaks.sort_by(|&a, &b| value(b).total_cmp(&value(a)));
    peaks.truncate(CANDIDATES);
    let mut best = Maximum {
        value: value(peaks[0]),
        time: samples[peaks[0]].time,
    };
    if best.value == 0.0 {
        return Maximum {
            value: 0.0,
            time: 0.0,
        };
    }
    for k in peaks {
        // From the point before (or this one at t = 0), over the steps to
        // the point after, within the segment the point before starts.
        let from = k.saturating_sub(1);
        let s = &samples[from];
        let span = (samples[(k + 1).min(samples.len() - 1)].time - s.time).min(s.left);
        if span <= 0.0 {
            continue;
        }
        let forcing = inputs.forcing(s.axis, s.rate, &s.orientation);
        let series = local_series(f, &s.state, &forcing, s.rate, span);
        let at = |tau: f64| -> f64 {
            if tau <= 0.0 {
                return components(&s.state, nav)[i].abs();
            }
            let x = match &series {
                // Horner's rule on the state's Taylor coefficients.
                Some(a) => a.iter().rev().fold(SVector::zeros(), |x, c| x * tau + c),
                None => ShapeResponse::new(f, s.rate, tau)
                    .map(&forcing)
                    .apply(&s.state),
            };
            components(&x, nav)[i].abs()
        };
        let (mut a, mut b) = (0.0, span);
        let ratio = (5f64.sqrt() - 1.0) / 2.0;
        let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
        let (mut fc, mut fd) = (at(c), at(d));
        // To 1e-9 of the bracket (or a microsecond).
        while b - a > (1e-9 * span).max(1e-6) {
            if fc > fd {
                (b, d, fd) = (d, c, fc);
                c = b - ratio * (b - a);
                fc = at(c);
            } else {
                (a, c, fc) = (c, d, fd);
                d = a + ratio * (b - a);
                fd = at(d);
            }
        }
        let (tau, v) = if fc > fd { (c, fc) } else { (d, fd) };
        if v > best.value {
            best = Maximum {
                value: v,
                time: s.time + tau,
            };
        }
    }
    best
}

/// The most Taylor terms of a state over a step.
pub const SERIES_TERMS: usize = 80;

/// The Taylor coefficients aₙ of x(τ) = Σ aₙτⁿ on a step from `x0` (the
/// state's own series: x′ = F·x + g(τ) with g the harmonics `forcing` of
/// `rate`·τ, so (n+1)·aₙ₊₁ = F·aₙ + g⁽ⁿ⁾(0)/n!), summed until each
/// component's terms at τ = `span` have fallen below 1e-3·u of its largest
/// for three in a row. A golden-section trial is then a polynomial in τ,
/// where the closed form would take a new exponential per trial. `None`
/// (the caller takes the closed form) when the terms do not fall within
/// [`SERIES_TERMS`], or grow past 1e6 of the component's values at the
/// step's ends (a cancellation that would cost more than 6 of f64's 16
/// digits; the maxima are held to 1e-9).
fn local_series(
    f: &crate::numeric::navigation::system::Matrix9<f64>,
    x0: &SVector<f64, 9>,
    forcing: &crate::numeric::navigation::forcing::Harmonics<f64>,
    rate: f64,
    span: f64,
) -> Option<Vec<SVector<f64, 9>>> {
    let mut coefficients = vec![*x0];
    let mut largest = x0.map(f64::abs);
    let mut quiet = [0usize; 9];
    let mut power = span;
    // (m·w)ⁿ/n! for m = 1, 2.
    let mut carrier = [1.0, 1.0];
    for n in 0..SERIES_TERMS {
        let mut g = if n == 0 { forcing[0] } else { SVector::zeros() };
        for m in 0..2 {
            // dⁿ/dτⁿ of cos and sin at 0: cos and sin of nπ/2.
            let (c, s) = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][n % 4];
            g += forcing[2 * m + 1] * (carrier[m] * c) + forcing[2 * m + 2] * (carrier[m] * s);
            carrier[m] *= rate * (m + 1) as f64 / (n + 1) as f64;
        }
        let last = coefficients.last().expect("the start");
        let next = (f * last + g) / (n + 1) as f64;
        for i in 0..9 {
            let size = next[i].abs() * power;
            largest[i] = largest[i].max(size);
            if size <= 1e-3 * f64::EPSILON / 2.0 * largest[i] {
                quiet[i] += 1;
            } else {
                quiet[i] = 0;
            }
        }
        coefficients.push(next);
        power *= span;
        if quiet.iter().all(|&q| q >= 3) {
            let end = coefficients
                .iter()
                .rev()
                .fold(SVector::<f64, 9>::zeros(), |x, c| x * span + c);
            let cancels = (0..9)
                .any(|i| largest[i] > 1e6 * x0[i].abs().max(end[i].abs()) && largest[i] > 0.0);
            return (!cancels).then_some(coefficients);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::navigation::Vertical;
    use crate::numeric::navigation::system::state_matrix;
    use nalgebra::Vector3;

    #[test]
    fn the_local_series_is_the_closed_form_and_refuses_a_long_step() {
        // The loop's F (closed, 50.45°, vertical open), a tilted start and a
        // forcing in every harmonic, a step of 2.5 s at 0.314 rad/s: the
        // polynomial within 1e-13 of the closed-form map's scale per
        // component at five times (two f64 evaluations of one function).
        let nav = Navigation {
            latitude: Some(50.45),
            vertical: Vertical::Open,
            ..Navigation::default()
        };
        let f = state_matrix(&nav, &Vector3::new(0.0, 9.80665, 0.0));
        let x0 = SVector::<f64, 9>::from_fn(|i, _| {
            ((i as f64) * 1.3).sin() * 10f64.powi(i as i32 / 3 * 2 - 4)
        });
        let forcing: crate::numeric::navigation::forcing::Harmonics<f64> =
            std::array::from_fn(|k| {
                SVector::from_fn(|i, _| ((i * 5 + k) as f64 * 0.7).cos() * 1e-5)
            });
        let (rate, span) = (0.314, 2.5);
        let a = local_series(&f, &x0, &forcing, rate, span).expect("a short step");
        for tau in [0.1, 0.7, 1.3, 2.0, 2.5] {
            let want = ShapeResponse::new(&f, rate, tau).map(&forcing).apply(&x0);
            let got = a
                .iter()
                .rev()
                .fold(SVector::<f64, 9>::zeros(), |x, c| x * tau + c);
            for i in 0..9 {
                let scale = want[i].abs().max(x0[i].abs()).max(1e-300);
                assert!(
                    (got[i] - want[i]).abs() <= 1e-13 * scale,
                    "{i} at {tau}: {} vs {}",
                    got[i],
                    want[i]
                );
            }
        }
        // 20 rad/s over 100 s: the terms peak near n = 2000, past the
        // series' 80; the caller takes the closed form.
        assert!(local_series(&f, &x0, &forcing, 10.0, 100.0).is_none());
    }
}
