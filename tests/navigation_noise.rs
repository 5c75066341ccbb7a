//! The navigation loop's noise covariance (`numeric::navigation::covariance`)
//! against independent results: the open loop's covariance of
//! `numeric::noise` (a block-frame formulation with its own segments) for
//! every shipped scheme, and hand formulas for the Schuler oscillator and
//! the gyros' angle random walk and Gauss–Markov bias.

use nalgebra::{SMatrix, Vector3};
use rotmod::Scenario;
use rotmod::model::navigation::{Navigation, Vertical};
use rotmod::model::noise::Noise;
use rotmod::model::scenario::gyro_noise::GyroNoise;
use rotmod::model::schedule::Platform;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::numeric::navigation::covariance::navigation_covariance;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::real::dd::DoubleDouble as D;
use rotmod::numeric::real::scalar::Real;

/// Per-axis noise with every accelerometer process on.
fn accelerometer_noise() -> Noise {
    Noise {
        velocity_random_walk: Vector3::new(0.07, 0.05, 0.03),
        bias_instability: Vector3::new(4.9e-4, 2e-4, 3e-4),
        correlation_time: Vector3::new(600.0, 600.0, 250.0),
        bias_random_walk: Vector3::new(1e-6, 0.0, 3e-6),
        seed: 1,
    }
}

fn scenario(platform: Platform, duration: f64, noise: Noise, gyro: Option<GyroNoise>) -> Scenario {
    let mut s = Scenario::paper_experiment();
    s.platform = platform;
    s.duration = duration;
    s.errors.clear();
    s.acceleration = Vector3::new(0.0, 9.80665, 0.0);
    s.noise = Some(noise);
    s.gyro_noise = gyro;
    s
}

fn covariance(s: &Scenario, nav: &Navigation) -> SMatrix<f64, 9, 9> {
    navigation_covariance::<D>(s, nav)
        .unwrap()
        .unwrap()
        .map(|x| x.to_f64())
}

/// The largest |a_ij − b_ij| / √(b_ii·b_jj) (0/0 read as 0).
fn scaled_gap(a: &SMatrix<f64, 6, 6>, b: &SMatrix<f64, 6, 6>) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..6 {
        for j in 0..6 {
            let scale = (b[(i, i)] * b[(j, j)]).sqrt();
            let d = (a[(i, j)] - b[(i, j)]).abs();
            if d > 0.0 {
                worst = worst.max(d / scale);
            }
        }
    }
    worst
}

#[test]
fn the_open_loop_is_todays_covariance_under_every_scheme() {
    // Loop open, no Earth rate, vertical open, no gyro noise: x's δV, δS
    // block is the open loop's covariance of numeric::noise, which
    // rotates the noise in the block frame by its own segments. 1e-13 of
    // each entry's scale: numeric::noise is good to about 1e-14 (its
    // relative_error), the closed form here is double-double.
    let nav = Navigation {
        schuler: false,
        vertical: Vertical::Open,
        latitude: None,
        ..Navigation::default()
    };
    let mut platforms: Vec<(String, Platform)> = shipped_schemes()
        .into_iter()
        .map(|s| (s.name, s.platform))
        .collect();
    platforms.push(("continuous 0.63".into(), Platform::Continuous(0.63)));
    for (name, platform) in platforms {
        let t = 2000.0;
        let s = scenario(platform.clone(), t, accelerometer_noise(), None);
        let p = covariance(&s, &nav);
        let want = noise_covariance(&platform, &accelerometer_noise(), t)
            .unwrap()
            .total();
        let got = p.fixed_view::<6, 6>(3, 3).into_owned();
        let gap = scaled_gap(&got, &want);
        eprintln!("{name}: {gap:.2e}");
        assert!(gap < 1e-13, "{name}: {gap:e}");
        // No gyro noise: ψ is exactly 0.
        assert_eq!(p.fixed_view::<3, 9>(0, 0).norm(), 0.0, "{name}");
    }
}

#[test]
fn a_white_accelerometer_noise_in_the_schuler_loop() {
    // Static, loop closed, no Earth rate: δS̈ = −ω_s²δS + n, so
    // Var δS = q(T/2 − sin 2ω_sT/(4ω_s))/ω_s² and
    // Var δV = q(T/2 + sin 2ω_sT/(4ω_s)); the held vertical's y is 0.
    // 1e-12 relative: the hand formula in f64.
    let mut noise = accelerometer_noise();
    noise.bias_instability = Vector3::zeros();
    noise.bias_random_walk = Vector3::zeros();
    let nav = Navigation::default();
    let w = nav.schuler_frequency();
    let t = 5400.0;
    let p = covariance(
        &scenario(Platform::Continuous(0.0), t, noise.clone(), None),
        &nav,
    );
    let q = noise.white_density();
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    for (axis, row) in [(0, 0), (2, 2)] {
        let s = q[axis] * (t / 2.0 - (2.0 * w * t).sin() / (4.0 * w)) / (w * w);
        let v = q[axis] * (t / 2.0 + (2.0 * w * t).sin() / (4.0 * w));
        assert!(rel(p[(6 + row, 6 + row)], s) < 1e-12, "{axis}");
        assert!(rel(p[(3 + row, 3 + row)], v) < 1e-12, "{axis}");
    }
    assert_eq!(p[(4, 4)], 0.0);
    assert_eq!(p[(7, 7)], 0.0);
}

#[test]
fn the_gyros_noise_through_the_specific_force() {
    // Static, loop open, no Earth rate: ψ = ∫n, δV_x = −g∫ψ_z,
    // δV_z = g∫ψ_x. White gyro noise q: Var ψ = qT, Var δV = g²qT³/3,
    // Var δS = g²qT⁵/20. A stationary Gauss–Markov rate bias (σ, τ):
    // Var ψ = 2σ²τ²(T/τ − 1 + e^{−T/τ}). 1e-12 relative: f64 formulas.
    let g = 9.80665;
    let zero = Noise {
        velocity_random_walk: Vector3::zeros(),
        bias_instability: Vector3::zeros(),
        correlation_time: Vector3::zeros(),
        bias_random_walk: Vector3::zeros(),
        seed: 1,
    };
    let nav = Navigation {
        schuler: false,
        vertical: Vertical::Open,
        ..Navigation::default()
    };
    let t = 3000.0;
    let white = GyroNoise {
        angle_random_walk: Vector3::new(0.15, 0.1, 0.05),
        bias_instability: Vector3::zeros(),
        correlation_time: Vector3::zeros(),
    };
    let p = covariance(
        &scenario(
            Platform::Continuous(0.0),
            t,
            zero.clone(),
            Some(white.clone()),
        ),
        &nav,
    );
    let q = white.white_density();
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    for i in 0..3 {
        assert!(rel(p[(i, i)], q[i] * t) < 1e-12, "psi {i}");
    }
    assert!(rel(p[(3, 3)], g * g * q[2] * t.powi(3) / 3.0) < 1e-12);
    assert!(rel(p[(5, 5)], g * g * q[0] * t.powi(3) / 3.0) < 1e-12);
    assert!(rel(p[(6, 6)], g * g * q[2] * t.powi(5) / 20.0) < 1e-12);
    assert!(rel(p[(8, 8)], g * g * q[0] * t.powi(5) / 20.0) < 1e-12);
    let markov = GyroNoise {
        angle_random_walk: Vector3::zeros(),
        bias_instability: Vector3::new(0.5, 0.3, 1.0),
        correlation_time: Vector3::new(300.0, 300.0, 40.0),
    };
    let p = covariance(
        &scenario(Platform::Continuous(0.0), t, zero, Some(markov.clone())),
        &nav,
    );
    let sigma = markov.instability();
    for i in 0..3 {
        let tau = markov.correlation_time[i];
        let want = 2.0 * sigma[i] * sigma[i] * tau * tau * (t / tau - 1.0 + (-t / tau).exp());
        assert!(
            rel(p[(i, i)], want) < 1e-12,
            "psi {i}: {} vs {want}",
            p[(i, i)]
        );
    }
}

#[test]
fn double_double_and_f64_agree_through_the_loop() {
    // A determinism check of the working types (not an independent
    // result): 16-position scheme, every process, loop closed at 50.45°.
    // 1e-9 of each entry's scale: f64's exponentials lose about 2ˢ·ε.
    let nav = Navigation {
        latitude: Some(50.45),
        ..Navigation::default()
    };
    let gyro = GyroNoise {
        angle_random_walk: Vector3::repeat(0.15),
        bias_instability: Vector3::repeat(0.5),
        correlation_time: Vector3::repeat(300.0),
    };
    let platform = shipped_schemes()
        .into_iter()
        .find(|s| s.name.starts_with("dual-axis-16"))
        .unwrap()
        .platform;
    let s = scenario(platform, 5400.0, accelerometer_noise(), Some(gyro));
    let dd = covariance(&s, &nav);
    let fast = navigation_covariance::<f64>(&s, &nav).unwrap().unwrap();
    for i in 0..9 {
        for j in 0..9 {
            let scale = (dd[(i, i)] * dd[(j, j)]).sqrt();
            if scale > 0.0 {
                assert!((fast[(i, j)] - dd[(i, j)]).abs() / scale < 1e-9, "{i} {j}");
            }
        }
    }
}
