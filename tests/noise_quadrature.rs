//! An independent reference for `noise_covariance`: the covariance of
//! (ΔV(T), ΔS(T)) as the kernel integral itself,
//!
//! Cov = ∫₀ᵀ∫₀ᵀ f(t)·k(t, s)·f(s)ᵀ dt ds, f(t) = [C(t)ᵀeᵢ; (T − t)·C(t)ᵀeᵢ],
//!
//! summed over the block's axes i, with k = σ²e^{−|t−s|/τ} (Gauss–Markov) or
//! K²·min(t, s) (random walk), and the single integral N²∫f fᵀ dt for white
//! noise. No matrix exponential, no state space: C(t) from
//! `ScheduleOrientation::at` (or R_y(ωt)), Gauss–Legendre on pieces of
//! [0, T] on which C turns at most 1 rad, each at most `max_piece` long.
//! The kink of k at t = s is handled by splitting each piece's square into
//! its two triangles (the inner rule on [a, t]); across pieces k factorises
//! exactly, e^{−(t−s)/τ} = e^{−(t−a)/τ}·e^{−(a−s)/τ} and min(t, s) = s for
//! s < a ≤ t, so the far field is a running sum and the cost is linear in
//! the pieces.

use nalgebra::{Matrix3, Matrix6, Vector6};
use rotmod::Platform;
use rotmod::model::frames::AngleTreatment;
use rotmod::model::noise::Noise;
use rotmod::numeric::proof::orientation::rotation_y;
use rotmod::numeric::proof::quadrature::gauss_legendre;
use rotmod::numeric::proof::schedule_orientation::ScheduleOrientation;

/// Gauss–Legendre nodes per piece: with ≤ 1 rad per piece, no longer than τ/2 the
/// integrands are entire with small derivatives and the 16-point rule's
/// error is far below f64 rounding.
const NODES: usize = 16;

/// The pieces of [0, t] on which C(t) is smooth, each turning ≤ 1 rad.
fn pieces(platform: &Platform, t: f64, max_piece: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut split = |a: f64, b: f64, rate: f64| {
        let n = ((rate.abs() * (b - a)).max((b - a) / max_piece))
            .ceil()
            .max(1.0) as usize;
        for k in 0..n {
            out.push((
                a + (b - a) * k as f64 / n as f64,
                a + (b - a) * (k + 1) as f64 / n as f64,
            ));
        }
    };
    match platform {
        Platform::Continuous(rate) => split(0.0, t, *rate),
        Platform::Schedule(s) => {
            let mut cycle_start = 0.0;
            'run: loop {
                for seg in s.segments() {
                    let a = cycle_start + seg.start;
                    if a >= t {
                        break 'run;
                    }
                    let b = (a + seg.length).min(t);
                    let rate = match seg.motion {
                        rotmod::model::schedule::Motion::Dwell => 0.0,
                        rotmod::model::schedule::Motion::Turn { angle, .. } => {
                            angle.to_radians() / seg.length
                        }
                    };
                    split(a, b, rate);
                }
                cycle_start += s.cycle();
            }
        }
    }
    out
}

/// C(t) of `platform`.
fn orientation(platform: &Platform) -> impl Fn(f64) -> Matrix3<f64> + '_ {
    let schedule = match platform {
        Platform::Schedule(s) => {
            Some(ScheduleOrientation::<f64>::new(s, 0.0, AngleTreatment::Exact).unwrap())
        }
        Platform::Continuous(_) => None,
    };
    move |t| match (platform, &schedule) {
        (Platform::Continuous(rate), _) => rotation_y((rate * t).cos(), (rate * t).sin()),
        (_, Some(o)) => o.at(t).unwrap().0,
        _ => unreachable!(),
    }
}

/// Nodes and weights of the rule on [a, b].
fn rule(a: f64, b: f64) -> Vec<(f64, f64)> {
    gauss_legendre::<f64>(NODES)
        .into_iter()
        .map(|(x, w)| (0.5 * (a + b) + 0.5 * (b - a) * x, 0.5 * (b - a) * w))
        .collect()
}

/// The 6×6 covariance of (ΔV(t), ΔS(t)) by quadrature, summed over the
/// three processes of `noise`; pieces at most `max_piece` s long.
pub fn covariance(platform: &Platform, noise: &Noise, t: f64, max_piece: f64) -> Matrix6<f64> {
    let c = orientation(platform);
    // f(s) for the three axes at once: C(s) is the costly part.
    let f = |s: f64| -> [Vector6<f64>; 3] {
        let m = c(s);
        std::array::from_fn(|axis| {
            let mut v = Vector6::zeros();
            for j in 0..3 {
                v[j] = m[(axis, j)];
                v[3 + j] = (t - s) * m[(axis, j)];
            }
            v
        })
    };
    let density = noise.white_density();
    let sigma = noise.bias_instability;
    let tau = noise.correlation_time;
    let decay = |axis: usize, d: f64| {
        if sigma[axis] > 0.0 {
            (-d / tau[axis]).exp()
        } else {
            0.0
        }
    };
    let mut white = Matrix6::zeros();
    // M = ∫∫_{s<t} k f(t) f(s)ᵀ per axis; the kernel part is M + Mᵀ.
    let mut markov = [Matrix6::zeros(); 3];
    let mut walk = [Matrix6::zeros(); 3];
    let mut far_markov = [Vector6::zeros(); 3]; // ∫_{s<a} e^{−(a−s)/τ} f(s) ds
    let mut far_walk = [Vector6::zeros(); 3]; // ∫_{s<a} s f(s) ds
    for (a, b) in pieces(platform, t, max_piece) {
        let mut near_markov = [Vector6::zeros(); 3];
        let mut near_walk = [Vector6::zeros(); 3];
        let mut sum_f = [Vector6::zeros(); 3];
        let mut sum_decayed = [Vector6::zeros(); 3];
        for (x, w) in rule(a, b) {
            let fx = f(x);
            let mut inner_markov = [Vector6::zeros(); 3];
            let mut inner_walk = [Vector6::zeros(); 3];
            for (y, v) in rule(a, x) {
                let fy = f(y);
                for i in 0..3 {
                    inner_markov[i] += fy[i] * (v * decay(i, x - y));
                    inner_walk[i] += fy[i] * (v * y);
                }
            }
            for i in 0..3 {
                white += fx[i] * fx[i].transpose() * (w * density[i]);
                sum_f[i] += fx[i] * w;
                markov[i] += fx[i] * inner_markov[i].transpose() * w;
                walk[i] += fx[i] * inner_walk[i].transpose() * w;
                sum_decayed[i] += fx[i] * (w * decay(i, x - a));
                near_markov[i] += fx[i] * (w * decay(i, b - x));
                near_walk[i] += fx[i] * (w * x);
            }
        }
        for i in 0..3 {
            markov[i] += sum_decayed[i] * far_markov[i].transpose();
            walk[i] += sum_f[i] * far_walk[i].transpose();
            far_markov[i] = far_markov[i] * decay(i, b - a) + near_markov[i];
            far_walk[i] += near_walk[i];
        }
    }
    let mut total = white;
    for i in 0..3 {
        total += (markov[i] + markov[i].transpose()) * sigma[i].powi(2);
        total += (walk[i] + walk[i].transpose()) * noise.bias_random_walk[i].powi(2);
    }
    total
}

/// |a − b| ≤ tolerance·√(a_ii·a_jj) for every entry (the scale of a
/// covariance entry is that of its variances: correlations agree to
/// `tolerance`), with a floor of 1e-300 for the all-zero case.
pub fn assert_close(a: &Matrix6<f64>, b: &Matrix6<f64>, tolerance: f64, what: &str) {
    for i in 0..6 {
        for j in 0..6 {
            let scale = (a[(i, i)] * a[(j, j)]).abs().sqrt().max(1e-300);
            let off = (a[(i, j)] - b[(i, j)]).abs() / scale;
            assert!(
                off <= tolerance,
                "{what}: entry ({i}, {j}) {:e} vs {:e}, {off:.2e} of its scale > {tolerance:e}\n{a}\n{b}",
                a[(i, j)],
                b[(i, j)]
            );
        }
    }
}
