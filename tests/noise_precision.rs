//! The closed-form noise covariance at large T: against the analytic
//! covariance of the random walk and of ΔV under the Gauss–Markov bias
//! under continuous rotation (derived below, independent of the state
//! form), and against `noise_covariance_reference` (the same closed form in
//! double-double) for the Gauss–Markov bias and for schedules.
//!
//! The scale of an entry is √(P_ii·P_jj) (`assert_close`): a correlation
//! agrees to the tolerance.

use nalgebra::{Matrix6, Vector3};
use rotmod::Platform;
use rotmod::model::noise::Noise;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::numeric::noise::covariance::{noise_covariance, noise_covariance_reference};

use crate::noise_quadrature::assert_close;

fn noise(sigma: f64, tau: f64, k: f64) -> Noise {
    Noise {
        velocity_random_walk: Vector3::zeros(),
        bias_instability: Vector3::repeat(sigma),
        correlation_time: Vector3::repeat(tau),
        bias_random_walk: Vector3::repeat(k),
        seed: 1,
    }
}

/// The random walk of the bias, E n(t)n(s)ᵀ = K²·min(t, s)·I, under
/// continuous rotation about y at ω, at T. With min(t, s) = ∫₀ᵀ1[r<t]1[r<s]dr
/// and (C(t)ᵀn)_x = cos ωt·n_x ± sin ωt·n_z, a variance is K²∫₀ᵀ|∫ᵣᵀf(u)e^{iωu}du|²dr:
/// Var ΔV_x = (2K²/ω²)(T − sin ωT/ω);
/// Var ΔS_x = K²(T³/(3ω²) + 2T(1 + cos ωT)/ω⁴ − 4 sin ωT/ω⁵) (→ K²T⁵/20 as ω → 0);
/// Cov(ΔV_x, ΔS_x) = K²(T²/(2ω²) − T sin ωT/ω³ + (1 − cos ωT)/ω⁴);
/// the same for z; y, the axis, static: K²T³/3, K²T⁴/8, K²T⁵/20.
/// Only these entries: the rest (x with z, x or z with y) is compared
/// with the reference.
fn random_walk(k: f64, omega: f64, t: f64) -> [(usize, usize, f64); 9] {
    let (x, k2) = (omega * t, k * k);
    let (s, c) = x.sin_cos();
    let vv = 2.0 * k2 / (omega * omega) * (t - s / omega);
    let ss = k2
        * (t.powi(3) / (3.0 * omega * omega) + 2.0 * t * (1.0 + c) / omega.powi(4)
            - 4.0 * s / omega.powi(5));
    let vs =
        k2 * (t * t / (2.0 * omega * omega) - t * s / omega.powi(3) + (1.0 - c) / omega.powi(4));
    [
        (0, 0, vv),
        (2, 2, vv),
        (3, 3, ss),
        (5, 5, ss),
        (0, 3, vs),
        (2, 5, vs),
        (1, 1, k2 * t.powi(3) / 3.0),
        (1, 4, k2 * t.powi(4) / 8.0),
        (4, 4, k2 * t.powi(5) / 20.0),
    ]
}

/// Var ΔV_x under a Gauss–Markov bias σ²e^{−|t−s|/τ} rotating at ω:
/// 2σ²·Re ∫₀ᵀ(T − u)e^{−zu}du = 2σ²·Re(T/z − (1 − e^{−zT})/z²), z = 1/τ − iω.
fn gauss_markov_velocity(sigma: f64, tau: f64, omega: f64, t: f64) -> f64 {
    let a = 1.0 / tau;
    let m = a * a + omega * omega;
    let re_inv = a / m;
    let (re_inv2, im_inv2) = ((a * a - omega * omega) / (m * m), 2.0 * a * omega / (m * m));
    let decay = (-a * t).exp();
    let (s, c) = (omega * t).sin_cos();
    // Re(e^{−zT}/z²) with e^{−zT} = e^{−T/τ}(cos ωT + i sin ωT).
    let re_tail = decay * (c * re_inv2 - s * im_inv2);
    2.0 * sigma * sigma * (t * re_inv - re_inv2 + re_tail)
}

/// Relative error of each listed entry, of its scale √(P_ii·P_jj).
fn worst_listed(p: &Matrix6<f64>, listed: &[(usize, usize, f64)]) -> f64 {
    listed
        .iter()
        .map(|&(i, j, exact)| {
            let scale = (p[(i, i)] * p[(j, j)]).sqrt();
            (p[(i, j)] - exact).abs() / scale
        })
        .fold(0.0, f64::max)
}

/// The largest |a − b| of every entry, of its scale √(b_ii·b_jj).
fn worst(a: &Matrix6<f64>, b: &Matrix6<f64>) -> f64 {
    let mut out: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            let scale = (b[(i, i)] * b[(j, j)]).abs().sqrt().max(1e-300);
            out = out.max((a[(i, j)] - b[(i, j)]).abs() / scale);
        }
    }
    out
}

/// Issue 12's target: 1e-10 of the scale up to T = 1e9 s at ω up to 100
/// rad/s, the random walk against its analytic covariance (a sum of a
/// dominant T-power and bounded terms: its own f64 rounding is ~1e-15).
/// The old f64 cycle map was off by about eps·ωT: 1.4e-9 at 1e7 s,
/// 0.63 rad/s, 2e-5 at 1e9 s, 100 rad/s.
#[test]
fn the_rotating_random_walk_matches_its_analytic_covariance_at_large_t() {
    let k = 1e-6;
    for (omega, t) in [
        (0.63, 1e4),
        (0.63, 1e7),
        (0.63, 1e9),
        (100.0, 1e7),
        (100.0, 1e9),
    ] {
        let p = noise_covariance(&Platform::Continuous(omega), &noise(0.0, 0.0, k), t)
            .unwrap()
            .random_walk;
        let off = worst_listed(&p, &random_walk(k, omega, t));
        assert!(off <= 1e-10, "omega {omega}, T {t}: {off:.2e} of the scale");
    }
}

/// The reference itself against the analytic forms, to 1e-13 (its own
/// rounding is ~1e-30; the analytic forms' f64 rounding ~1e-15): the
/// random walk, and ΔV under the Gauss–Markov bias.
#[test]
fn the_reference_matches_the_analytic_covariances() {
    for (omega, t) in [(0.63, 1e7), (100.0, 1e9)] {
        let walk =
            noise_covariance_reference(&Platform::Continuous(omega), &noise(0.0, 0.0, 1e-6), t)
                .unwrap()
                .random_walk;
        let off = worst_listed(&walk, &random_walk(1e-6, omega, t));
        assert!(off <= 1e-13, "random walk, omega {omega}, T {t}: {off:.2e}");
        let (sigma, tau) = (4.9e-4, 600.0);
        let gm =
            noise_covariance_reference(&Platform::Continuous(omega), &noise(sigma, tau, 0.0), t)
                .unwrap()
                .gauss_markov;
        let exact = gauss_markov_velocity(sigma, tau, omega, t);
        for i in [0, 2] {
            let off = (gm[(i, i)] - exact).abs() / exact;
            assert!(
                off <= 1e-13,
                "Gauss-Markov, omega {omega}, T {t}, axis {i}: {off:.2e}"
            );
        }
    }
}

/// Every entry against the double-double reference, 1e-10 of its scale:
/// the Gauss–Markov bias and the random walk, continuous rotation and two
/// shipped schedules, up to T = 1e9 s.
#[test]
fn the_covariance_matches_the_double_double_reference_at_large_t() {
    let n = noise(4.9e-4, 600.0, 1e-6);
    let mut platforms = vec![
        (
            "continuous 0.63".to_string(),
            Platform::Continuous(0.63),
            vec![1e5, 1e7, 1e9],
        ),
        (
            "continuous 100".to_string(),
            Platform::Continuous(100.0),
            vec![1e7, 1e9],
        ),
    ];
    for name in ["dual-axis-16", "four-stage-180"] {
        let platform = shipped_scheme(name).expect("a shipped scheme").platform;
        platforms.push((name.to_string(), platform, vec![5400.0, 1e7, 1e9]));
    }
    for (label, platform, times) in platforms {
        for t in times {
            let fast = noise_covariance(&platform, &n, t).unwrap();
            let reference = noise_covariance_reference(&platform, &n, t).unwrap();
            for (what, a, b) in [
                ("Gauss-Markov", fast.gauss_markov, reference.gauss_markov),
                ("random walk", fast.random_walk, reference.random_walk),
            ] {
                assert_close(&a, &b, 1e-10, &format!("{label}, {what}, T = {t}"));
            }
        }
    }
}

/// Past 1e12 s too, to 1e21 s: the estimate bounds the error against the
/// reference wherever an answer is given (measured at 1e21 s: random walk
/// 4.7e-12 under 6.3e-11 at 0.63 rad/s, 5.5e-10 under 1.0e-8 at 100), and
/// a refusal is the accuracy limit's.
#[test]
fn the_estimate_bounds_the_error_up_to_1e21_s() {
    let n = noise(4.9e-4, 600.0, 1e-6);
    let mut platforms = vec![
        ("continuous 0.63", Platform::Continuous(0.63)),
        ("continuous 100", Platform::Continuous(100.0)),
    ];
    let dual = shipped_scheme("dual-axis-16")
        .expect("a shipped scheme")
        .platform;
    platforms.push(("dual-axis-16", dual));
    for (label, platform) in &platforms {
        for t in [1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e12, 1e15, 1e18, 1e21] {
            let fast = noise_covariance(platform, &n, t);
            let reference = noise_covariance_reference(platform, &n, t);
            match (fast, reference) {
                (Ok(f), Ok(r)) => {
                    let off = worst(&f.gauss_markov, &r.gauss_markov)
                        .max(worst(&f.random_walk, &r.random_walk));
                    assert!(
                        off <= f.relative_error,
                        "{label} T = {t:e}: {off:.2e} above its estimate {:.2e}",
                        f.relative_error
                    );
                }
                (f, r) => assert!(
                    f.as_ref()
                        .err()
                        .is_some_and(|e| e.to_string().contains("past the limit of 1e-6")),
                    "{label} T = {t:e}: {:?} / {:?}",
                    f.err(),
                    r.err()
                ),
            }
        }
    }
}

/// The estimate (`relative_error`) bounds the error measured against the
/// reference, and stays far below the warning's 1e-10 up to 1e12 s.
#[test]
fn the_estimate_bounds_the_measured_error() {
    let n = noise(4.9e-4, 600.0, 1e-6);
    let dual = shipped_scheme("dual-axis-16")
        .expect("a shipped scheme")
        .platform;
    for platform in [
        Platform::Continuous(0.63),
        Platform::Continuous(100.0),
        dual,
    ] {
        for t in [1e3, 1e6, 1e9, 1e12] {
            let fast = noise_covariance(&platform, &n, t).unwrap();
            let reference = noise_covariance_reference(&platform, &n, t).unwrap();
            let off = worst(&fast.gauss_markov, &reference.gauss_markov)
                .max(worst(&fast.random_walk, &reference.random_walk));
            assert!(
                off <= fast.relative_error,
                "{platform:?} at {t}: {off:e} > {:e}",
                fast.relative_error
            );
            assert!(
                fast.relative_error < 1e-12 && fast.warning().is_none(),
                "{:e}",
                fast.relative_error
            );
        }
    }
}

/// Where the estimate passes 1e-10 the covariance says so, and past 1e-6 it
/// is an error: 1e21 s at 100 rad/s (1e23 rad, the double-double residue
/// 1e-31 per rad: 1e-8), a single stage of 3.6e8° (6e6 rad in one step:
/// eps per rad, 1.4e-9), and 1e25 s (1e-4).
#[test]
fn the_warning_and_the_refusal_fire_where_they_must() {
    let n = noise(0.0, 0.0, 1e-6);
    let long = noise_covariance(&Platform::Continuous(100.0), &n, 1e21).unwrap();
    let warning = long.warning().expect("a warning at 1e21 s");
    assert!(
        warning.starts_with(
            "the noise covariance is accurate only to about 1.0e-8 of each entry's scale"
        ),
        "{warning}"
    );
    let stage = rotmod::model::schedule::Stage {
        axis: rotmod::algebra::symbol::Axis::Y,
        angle: 3.6e8,
        duration: 1e6,
        dwell_before: 0.0,
        dwell_after: 0.0,
    };
    let spin = Platform::Schedule(rotmod::model::schedule::Schedule::new(vec![stage]).unwrap());
    let one = noise_covariance(&spin, &n, 1e6).unwrap();
    assert!(
        one.relative_error > 1e-9 && one.warning().is_some(),
        "{:e}",
        one.relative_error
    );
    let err = noise_covariance(&Platform::Continuous(100.0), &n, 1e25).unwrap_err();
    assert!(
        matches!(
            err,
            rotmod::numeric::noise::error::NoiseError::Inaccurate { .. }
        ),
        "{err}"
    );
    assert!(err.to_string().starts_with("run.duration = 10000000000000000000000000 s: the noise covariance would be accurate only to about 1.0e-4"), "{err}");
    // The paper's run: silent.
    let paper = noise_covariance(&Platform::Continuous(0.63), &n, 5400.0).unwrap();
    assert!(
        paper.warning().is_none() && paper.relative_error < 1e-13,
        "{:e}",
        paper.relative_error
    );
}

#[test]
fn a_very_short_correlation_time_on_one_axis_leaves_the_others_exact() {
    // Found by a hostile try: τ_y = 1e-15 s sized the Taylor step of all
    // three axes, and σ(ΔV_x) read 1.383e-3 instead of 9.785e-4; y, the
    // rotation axis, cannot reach the x and z entries at all. So they must
    // equal those with σ_y = 0 (one map of two equal rates, no split), to
    // 1e-12 of the scale (two f64 runs of the same x–z map).
    let platform = Platform::Continuous(0.63);
    let mut with = noise(0.0, 1.0, 0.0);
    with.bias_instability = Vector3::new(1e-4, 5e-4, 1e-4);
    with.correlation_time = Vector3::new(300.0, 1e-15, 300.0);
    let mut without = with.clone();
    without.bias_instability[1] = 0.0;
    let a = noise_covariance(&platform, &with, 5400.0)
        .unwrap()
        .gauss_markov;
    let b = noise_covariance(&platform, &without, 5400.0)
        .unwrap()
        .gauss_markov;
    let xz = [0, 2, 3, 5];
    for &i in &xz {
        for &j in &xz {
            let scale = (b[(i, i)] * b[(j, j)]).sqrt();
            assert!(
                (a[(i, j)] - b[(i, j)]).abs() <= 1e-12 * scale,
                "({i}, {j}): {:e} vs {:e}",
                a[(i, j)],
                b[(i, j)]
            );
        }
    }
    // Rates 600 times apart, against the independent kernel quadrature:
    // 1e-10 of the scale, as the quadrature tests hold the closed form.
    let mut spread = noise(0.0, 1.0, 0.0);
    spread.bias_instability = Vector3::new(2e-4, 5e-4, 1e-4);
    spread.correlation_time = Vector3::new(0.5, 30.0, 300.0);
    let closed = noise_covariance(&platform, &spread, 100.0)
        .unwrap()
        .gauss_markov;
    let quadrature = crate::noise_quadrature::covariance(&platform, &spread, 100.0, 0.05);
    assert_close(&closed, &quadrature, 1e-10, "τ = 0.5, 30, 300 s");
}
