//! The Monte-Carlo's sample variance of ΔV(T), ΔS(T) against the exact
//! variance of each noise process, by a chi-square test: (N − 1)s²/σ² is
//! χ² with N − 1 degrees of freedom, so s²/σ² must lie between the 0.05 %
//! and 99.95 % points of χ²_{N−1}/(N − 1) (99.9 % two-sided).
//!
//! Sizing. N = 4000 runs: the bounds are s²/σ² ∈ [0.928, 1.076], so a
//! variance 20 % off (s²/σ² ≈ 0.833 or 1.25) is out by at least 4
//! standard deviations of s²/σ² (√(2/N) ≈ 2.2 %): rejected on every
//! component. T = 100 s at 2.5 Hz (251 samples): the trapezoidal rule's
//! bias on the variance is O(h/T) = 4e-3 (white noise: −h/(2T) = 2e-3
//! exactly on ΔV, computed below), and O((h/τ)²) = 4e-4 more for the
//! Gauss–Markov bias at τ = 20 s: 18× below the ±7.4 % resolution, so the
//! closed forms of the continuous processes are the expectation. 4000 ×
//! 251 samples per case, 5e6 in all: a few seconds in the test profile.
//!
//! Each case checks 3 axes × (ΔV, ΔS) at 99.9 %: a correct simulation
//! fails one of them with probability ≤ 0.6 % per case (the seeds are
//! fixed, so the outcome is too).

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::simulate::ensemble::{MonteCarlo, monte_carlo};

/// Runs of each case, and the sample rate, Hz.
pub(super) const RUNS: u64 = 4000;
pub(super) const RATE: f64 = 2.5;
pub(super) const DURATION: f64 = 100.0;

/// The exact variances at T, per axis: ΔV (m²/s²) and, when known, ΔS (m²).
#[derive(Clone, Copy, Debug)]
pub(super) struct Expected {
    pub(super) velocity: [f64; 3],
    pub(super) position: Option<[f64; 3]>,
}

impl Expected {
    fn scaled(self, k: f64) -> Expected {
        Expected {
            velocity: self.velocity.map(|v| v * k),
            position: self.position.map(|p| p.map(|v| v * k)),
        }
    }
}

/// The 99.9 % bounds of s²/σ² for `runs` runs.
pub(super) fn bounds(runs: u64) -> (f64, f64) {
    let k = (runs - 1) as f64;
    (
        rotmod::numeric::stats::chi_square::chi_square_quantile(0.0005, k).unwrap() / k,
        rotmod::numeric::stats::chi_square::chi_square_quantile(0.9995, k).unwrap() / k,
    )
}

/// A scenario of `platform` with every instrument error off and `noise`.
pub(super) fn scenario(platform: &str, noise: &str) -> Scenario {
    let text = format!(
        "name = 'chi-square'\n[platform]\n{platform}\n\
         [accelerometers]\nbias = [0.0, 0.0, 0.0]\nscale = [0.0, 0.0, 0.0]\n\
         nonorthogonality = {{ xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }}\n\
         [motion]\nacceleration = [0.0, 9.81, 0.0]\n[run]\nduration = {DURATION}\n[noise]\n{noise}"
    );
    Scenario::parse(&text, "chi-square.toml").unwrap()
}

pub(super) const STATIC: &str = "rate = 0.0\nangle_error = 0.0";

/// The place for every case with a closed form: the sample variance of
/// `RUNS` runs of `scenario` against `expected`. `Err` names each
/// component whose s²/σ² is outside the 99.9 % bounds.
pub(super) fn check_variances(scenario: &Scenario, expected: Expected) -> Result<(), Vec<String>> {
    let mc = monte_carlo(scenario, Model::Paper, RATE, RUNS).unwrap();
    match outside(&mc, expected) {
        wrong if wrong.is_empty() => Ok(()),
        wrong => Err(wrong),
    }
}

/// The components of `mc` whose s²/σ² is outside the 99.9 % bounds.
fn outside(mc: &MonteCarlo, expected: Expected) -> Vec<String> {
    let (low, high) = bounds(mc.runs);
    let mut outside = Vec::new();
    let mut check = |name: &str, sd: [f64; 3], variance: [f64; 3]| {
        for (axis, (s, v)) in ["x", "y", "z"].iter().zip(sd.iter().zip(variance)) {
            let ratio = s * s / v;
            if !(low..=high).contains(&ratio) {
                outside.push(format!(
                    "{name}_{axis}: s²/σ² = {ratio:.4}, outside [{low:.4}, {high:.4}]"
                ));
            }
        }
    };
    check("dV", mc.velocity.sd.unwrap(), expected.velocity);
    if let Some(position) = expected.position {
        check("dS", mc.position.sd.unwrap(), position);
    }
    outside
}

/// Checks `expected` passes and that 20 % off either way is rejected on
/// every component (one Monte-Carlo, three expectations).
pub(super) fn passes_and_rejects_20_percent(scenario: &Scenario, expected: Expected) {
    let mc = monte_carlo(scenario, Model::Paper, RATE, RUNS).unwrap();
    assert_eq!(outside(&mc, expected), Vec::<String>::new());
    let components = 3 * (1 + usize::from(expected.position.is_some()));
    for k in [0.8, 1.2] {
        let wrong = outside(&mc, expected.scaled(k));
        assert_eq!(wrong.len(), components, "×{k}: {wrong:?}");
    }
}

/// White noise of VRW [0.06, 0.07, 0.08] m/s/√h: Var ΔV(T) = N²T,
/// Var ΔS(T) = N²T³/3, N = VRW/60.
#[test]
fn white_noise_static() {
    let vrw = [0.06, 0.07, 0.08];
    let s = scenario(
        STATIC,
        "velocity_random_walk = [0.06, 0.07, 0.08]\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 11\n",
    );
    let n2 = vrw.map(|v: f64| (v / 60.0).powi(2));
    let t = DURATION;
    // The trapezoidal sum of white samples of variance N²/h has variance
    // h²·N²/h·(n − 1/2) = N²(T − h/2) exactly: 2e-3 below N²T here, the
    // discretisation bias the header states, < 1/30 of the resolution.
    let h = 1.0 / RATE;
    assert!(h / (2.0 * t) < (bounds(RUNS).1 - 1.0) / 30.0);
    passes_and_rejects_20_percent(
        &s,
        Expected {
            velocity: n2.map(|n| n * t),
            position: Some(n2.map(|n| n * t.powi(3) / 3.0)),
        },
    );
}

/// A Gauss–Markov bias of σ = 5e-4 m/s², τ = 20 s, stationary start:
/// Var ΔV(T) = 2σ²τ²(T/τ − 1 + e^{−T/τ}).
#[test]
fn gauss_markov_static() {
    let (sigma, tau, t) = (5e-4f64, 20.0f64, DURATION);
    let s = scenario(
        STATIC,
        "velocity_random_walk = 0.0\nbias_instability = 5e-4\ncorrelation_time = 20.0\nbias_random_walk = 0.0\nseed = 12\n",
    );
    let v = 2.0 * sigma * sigma * tau * tau * (t / tau - 1.0 + (-t / tau).exp());
    passes_and_rejects_20_percent(
        &s,
        Expected {
            velocity: [v; 3],
            position: None,
        },
    );
}

/// A random walk of the bias, K = [1, 2, 3]e-5 m/s^2.5 from b(0) = 0:
/// Var ΔV(T) = K²T³/3, Var ΔS(T) = K²T⁵/20.
#[test]
fn bias_random_walk_static() {
    let k = [1e-5f64, 2e-5, 3e-5];
    let s = scenario(
        STATIC,
        "velocity_random_walk = 0.0\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = [1e-5, 2e-5, 3e-5]\nseed = 13\n",
    );
    let t = DURATION;
    passes_and_rejects_20_percent(
        &s,
        Expected {
            velocity: k.map(|k| k * k * t.powi(3) / 3.0),
            position: Some(k.map(|k| k * k * t.powi(5) / 20.0)),
        },
    );
}

/// White noise the same on every axis is invariant under any rotation
/// (C(t)ᵀn(t) is white with the same density), so the static variances
/// hold for continuous rotation and for a schedule; even sample by sample,
/// since C_kᵀ of an isotropic Gaussian sample is one. The other processes
/// under rotation are checked against the closed-form covariance in
/// `chi_square_closed_form.rs`.
#[test]
fn white_noise_rotating_and_scheduled() {
    let noise = "velocity_random_walk = 0.07\nbias_instability = 0.0\ncorrelation_time = 0.0\nbias_random_walk = 0.0\nseed = 14\n";
    let n2 = (0.07f64 / 60.0).powi(2);
    let t = DURATION;
    let expected = Expected {
        velocity: [n2 * t; 3],
        position: Some([n2 * t.powi(3) / 3.0; 3]),
    };
    let schedule = "angle_error = 0.0\n\
        [[platform.stage]]\naxis = 'y'\nangle = 180.0\nduration = 10.0\ndwell_before = 5.0\ndwell_after = 5.0\n\
        [[platform.stage]]\naxis = 'x'\nangle = 90.0\nduration = 10.0\ndwell_before = 5.0\ndwell_after = 5.0";
    check_variances(&scenario("rate = 0.63\nangle_error = 0.0", noise), expected).unwrap();
    passes_and_rejects_20_percent(&scenario(schedule, noise), expected);
}

/// Φ in the lower tail, where 1/2 − P(1/2, z²/2)/2 cancelled (Φ(−8) 1.8 %
/// off, Φ(−9) = 0): mpmath's ncdf at 30 digits, to 1e-14 + 4e-16·z²
/// relative (e^{−z²/2} takes its argument's rounding, ~z²·1e-16, as a
/// relative error); and statrs' erfc, a second opinion to 1e-9 only (it
/// is itself 8.6e-11 off at z = −1).
#[test]
fn the_normal_tail_is_right_to_1e_13() {
    for (z, want) in [
        (-1.0, 0.158_655_253_931_457_05),
        (-3.0, 1.349_898_031_630_094_5e-3),
        (-8.0, 6.220_960_574_271_784e-16),
        (-9.0, 1.128_588_405_953_840_6e-19),
        (-20.0, 2.753_624_118_606_233_7e-89),
        (-37.0, 5.725_571_222_524_577e-300),
    ] {
        let got = rotmod::numeric::stats::chi_square::normal_cdf(z).unwrap();
        let tolerance = 1e-14 + 4e-16 * z * z;
        assert!(
            (got / want - 1.0).abs() < tolerance,
            "Φ({z}) = {got:e}, want {want:e}"
        );
    }
    for k in 0..=70 {
        let z = -0.5 * k as f64;
        let statrs = 0.5 * statrs::function::erf::erfc(-z / std::f64::consts::SQRT_2);
        let got = rotmod::numeric::stats::chi_square::normal_cdf(z).unwrap();
        assert!(
            (got / statrs - 1.0).abs() < 1e-9,
            "Φ({z}) = {got:e}, statrs {statrs:e}"
        );
    }
}
