//! The closed-form noise covariance against exact references where the
//! f64 method lost digits without a warning (found by a hostile try):
//! a Gauss–Markov bias of very short τ on a turning segment, slow rotation
//! (ωh below √eps per Taylor step), static Gauss–Markov at large T and τ,
//! and τ so short that 1/τ overflows the step. The references are
//! closed forms free of cancellation at these arguments, evaluated in f64
//! (a few ulps): white noise equal on x and z does not see a rotation
//! about y, Var ΔV = N²T, Cov(ΔV, ΔS) = N²T²/2, Var ΔS = N²T³/3; the
//! Gauss–Markov bias 2σ²τ²(T/τ − 1 + e^{−T/τ}), with 1/τ → 1/τ − iω (real
//! part) under rotation; the random walk 2K²(ωT − sin ωT)/ω³.

use nalgebra::{Matrix6, Vector3};
use rotmod::Platform;
use rotmod::model::noise::Noise;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::noise::error::NoiseError;

fn noise(vrw: f64, sigma: f64, tau: f64, k: f64) -> Noise {
    Noise {
        velocity_random_walk: Vector3::repeat(vrw),
        bias_instability: Vector3::repeat(sigma),
        correlation_time: Vector3::repeat(tau),
        bias_random_walk: Vector3::repeat(k),
        seed: 1,
    }
}

/// White noise of density n2 on x (and z), any rotation about y: entries
/// (ΔV_x, ΔV_x), (ΔV_x, ΔS_x), (ΔS_x, ΔS_x).
fn white(n2: f64, t: f64) -> [(usize, usize, f64); 3] {
    [
        (0, 0, n2 * t),
        (0, 3, n2 * t * t / 2.0),
        (3, 3, n2 * t * t * t / 3.0),
    ]
}

/// Var ΔV_x of a Gauss–Markov bias rotating about y at ω (0: static):
/// 2σ²·Re(T/z − (1 − e^{−zT})/z²), z = 1/τ − iω, written as
/// 2σ²·(T·Re(1/z) − Re(1/z²) + Re(e^{−zT}/z²)) in τ, with 1/z = τ/(1 − iωτ),
/// so that no 1/τ is formed (τ = 1e-300 stays finite).
fn gauss_markov(sigma: f64, tau: f64, omega: f64, t: f64) -> f64 {
    let w = omega * tau;
    let m = 1.0 + w * w;
    let re_inv = tau / m;
    let (re_inv2, im_inv2) = (
        tau * tau * (1.0 - w * w) / (m * m),
        tau * tau * 2.0 * w / (m * m),
    );
    let (s, c) = (omega * t).sin_cos();
    let decay = (-(t / tau)).exp();
    // T/τ − 1 + e^{−T/τ} static: T·τ + τ²·expm1(−T/τ), no cancellation.
    if omega == 0.0 {
        return 2.0 * sigma * sigma * (t * tau + tau * tau * (-(t / tau)).exp_m1());
    }
    2.0 * sigma * sigma * (t * re_inv - re_inv2 + decay * (c * re_inv2 - s * im_inv2))
}

/// The relative error of each listed entry of `p`, of its scale from the
/// exact diagonal, √(exact_ii·exact_jj).
fn off(p: &Matrix6<f64>, listed: &[(usize, usize, f64)]) -> f64 {
    let diag = |i: usize| {
        listed
            .iter()
            .find(|&&(a, b, _)| a == i && b == i)
            .map_or(p[(i, i)], |e| e.2)
    };
    listed
        .iter()
        .map(|&(i, j, exact)| (p[(i, j)] - exact).abs() / (diag(i).sqrt() * diag(j).sqrt()))
        .fold(0.0, f64::max)
}

type Case = (
    u32,
    &'static str,
    Platform,
    Noise,
    f64,
    Vec<(usize, usize, f64)>,
);

fn cases() -> Vec<Case> {
    let vrw = 0.06;
    let n2 = (vrw / 60.0) * (vrw / 60.0);
    let (sigma, k) = (5e-4, 1e-6);
    let mut out: Vec<Case> = Vec::new();
    // 1. Short τ on a turning segment.
    for tau in [1e-15, 1e-100, 1e-8, 1e-6, 1e-4] {
        out.push((
            1,
            "Gauss-Markov, short tau, 0.63 rad/s",
            Platform::Continuous(0.63),
            noise(0.0, sigma, tau, 0.0),
            5400.0,
            vec![(0, 0, gauss_markov(sigma, tau, 0.63, 5400.0))],
        ));
    }
    out.push((
        1,
        "Gauss-Markov tau 1e-15, 100 rad/s, 1e9 s",
        Platform::Continuous(100.0),
        noise(0.0, sigma, 1e-15, 0.0),
        1e9,
        vec![(0, 0, gauss_markov(sigma, 1e-15, 100.0, 1e9))],
    ));
    // A schedule: equal axes make the Gauss–Markov bias isotropic, and for
    // ωτ ≪ 1 its covariance is the static one on every axis (to (ωτ)²).
    let dual = shipped_scheme("dual-axis-16")
        .expect("a shipped scheme")
        .platform;
    for (item, tau) in [(1, 1e-10), (4, 1e-15), (4, 1e-250)] {
        let v = gauss_markov(sigma, tau, 0.0, 5400.0);
        out.push((
            item,
            "Gauss-Markov, isotropic, dual-axis-16",
            dual.clone(),
            noise(0.0, sigma, tau, 0.0),
            5400.0,
            vec![(0, 0, v), (1, 1, v), (2, 2, v)],
        ));
    }
    // 2. Slow rotation.
    for (omega, t) in [(1e-8, 1e9), (1e-10, 1e12), (1e-6, 1e9), (1e-3, 5400.0)] {
        out.push((
            2,
            "white, slow rotation",
            Platform::Continuous(omega),
            noise(vrw, 0.0, 0.0, 0.0),
            t,
            white(n2, t).to_vec(),
        ));
    }
    let (omega, t) = (1e-9, 1e11);
    let x = omega * t;
    out.push((
        2,
        "random walk, slow rotation",
        Platform::Continuous(omega),
        noise(0.0, 0.0, 0.0, k),
        t,
        vec![(0, 0, 2.0 * k * k * (x - x.sin()) / omega.powi(3))],
    ));
    out.push((
        2,
        "Gauss-Markov tau 300, slow rotation",
        Platform::Continuous(1e-6),
        noise(0.0, sigma, 300.0, 0.0),
        1e9,
        vec![(0, 0, gauss_markov(sigma, 300.0, 1e-6, 1e9))],
    ));
    // 3. Static Gauss–Markov, large T and τ.
    for (t, tau) in [(1e11, 1e9), (1e9, 1e9), (1e9, 1e6), (5400.0, 300.0)] {
        out.push((
            3,
            "Gauss-Markov, static",
            Platform::Continuous(0.0),
            noise(0.0, sigma, tau, 0.0),
            t,
            vec![(0, 0, gauss_markov(sigma, tau, 0.0, t))],
        ));
    }
    // 4. τ whose 1/τ overflows a step.
    // Either side of the switch to white noise at τ = t/1e17 (5.4e-14 s).
    for (tau, t) in [
        (1e-200, 5400.0),
        (1e-300, 1e9),
        (1e-300, 5400.0),
        (1e-13, 5400.0),
        (1e-14, 5400.0),
    ] {
        for omega in [0.0, 0.63, 1e8] {
            out.push((
                4,
                "Gauss-Markov, tiny tau",
                Platform::Continuous(omega),
                noise(0.0, sigma, tau, 0.0),
                t,
                vec![(0, 0, gauss_markov(sigma, tau, omega, t))],
            ));
        }
    }
    out
}

/// Every case of `item` to `tolerance` of the exact entry's scale, and no
/// warning (the estimate stays below 1e-10 where the answer is right).
fn check(item: u32, tolerance: f64) {
    for (_, label, platform, noise, t, listed) in cases().into_iter().filter(|c| c.0 == item) {
        let tau = noise.correlation_time.x;
        let c = noise_covariance(&platform, &noise, t)
            .unwrap_or_else(|e| panic!("{label} {platform:?} tau {tau:e} T {t:e}: {e}"));
        let error = off(&c.total(), &listed);
        assert!(
            error <= tolerance && c.warning().is_none(),
            "{label} {platform:?} tau {tau:e} T {t:e}: {error:.2e} > {tolerance:e} ({:?})",
            c.warning()
        );
    }
}

/// Item 1: a Gauss–Markov τ of 1e-4 to 1e-100 s on a turn was off by up to
/// 4.1e-8 (the rotation block's cosine lost while (ωh)² < eps, squared up
/// over the levels), now ≤ 6e-16. Tolerance 1e-14: a few ulps of the
/// reference and ~log₂(L/h) ≤ 60 roundings of the doublings' sums.
#[test]
fn a_short_correlation_time_on_a_turn_is_exact() {
    check(1, 1e-14);
}

/// Item 2: slow rotation (ω = 1e-10..1e-3 rad/s), white, random walk and
/// Gauss–Markov, was off by up to 5.1e-8, now ≤ 3.2e-16. Tolerance 1e-14
/// as above.
#[test]
fn a_slow_rotation_is_exact() {
    check(2, 1e-14);
}

/// Item 3: a static Gauss–Markov bias at large T and τ (e^{−h/τ} squared 37
/// times) was off by up to 1.2e-8, now ≤ 1e-15. Tolerance 1e-14 as above.
#[test]
fn a_static_gauss_markov_bias_at_large_t_and_tau_is_exact() {
    check(3, 1e-14);
}

/// Item 4: τ = 1e-200 s gave a variance of exactly 0 (the step's ΔS block
/// underflowed), τ = 1e-300 s at 1e9 s a false overflow; now white noise of
/// density 2σ²τ past 1e17 τ, and either side of that switch (τ = 1e-13,
/// 1e-14 s at 5400 s) and on a schedule within 1e-14 of the exact
/// covariance (the white form's own error is below 3e-17). At 1e8 rad/s its
/// density 5e-307 made the Taylor terms subnormal (7.2e-10): the drive is
/// now scaled to 1.
#[test]
fn a_tiny_correlation_time_is_white_noise() {
    check(4, 1e-14);
}

/// Item 5: white noise under 1e22 and 1e24 rad of rotation was exact to
/// 1e-15 but warned of 1e-9 and 1e-7 (the double-double residue of the
/// gain, which white noise, with no n state, does not have). Now silent,
/// and exact to 1e-14 (the estimate's own 8·eps per squaring, ~80 of them).
#[test]
fn white_noise_under_fast_rotation_is_exact_and_silent() {
    let vrw = 0.06;
    let n2 = (vrw / 60.0) * (vrw / 60.0);
    for (omega, t) in [(1e8, 1e14), (1e12, 1e12)] {
        let c =
            noise_covariance(&Platform::Continuous(omega), &noise(vrw, 0.0, 0.0, 0.0), t).unwrap();
        let error = off(&c.total(), &white(n2, t));
        assert!(
            error <= 1e-14 && c.warning().is_none(),
            "{omega} rad/s, {t} s: {error:e}, {:?}",
            c.warning()
        );
    }
}

/// A τ whose step underflows on a run too short to be white noise is an
/// error, not a 0.
#[test]
fn a_tiny_correlation_time_on_a_tiny_run_is_an_error() {
    let err = noise_covariance(
        &Platform::Continuous(0.63),
        &noise(0.0, 5e-4, 1e-300, 0.0),
        1e-290,
    )
    .unwrap_err();
    assert!(
        matches!(err, NoiseError::ShortCorrelationTime { axis: 'x', .. }),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "noise.correlation_time[x] = 1e-300 s with noise.bias_instability[x] = 5e-4: the Gauss-Markov covariance of one step (~tau^5) underflows f64, and run.duration = 1e-290 s is shorter than the 1e17 correlation times from which it is white noise of density 2 sigma^2 tau; lengthen the run or the correlation time"
    );
}

/// Var ΔV_x of the random walk K² under rotation at ω about y,
/// 2K²(ωT − sin ωT)/ω³, by its series below ωT = 1e-2 (no cancellation).
fn random_walk_velocity(k: f64, omega: f64, t: f64) -> f64 {
    let x = omega * t;
    if x.abs() < 1e-2 {
        let x2 = x * x;
        return 2.0 * k * k * t.powi(3) * (1.0 / 6.0 - x2 / 120.0 + x2 * x2 / 5040.0);
    }
    2.0 * k * k * (x - x.sin()) / omega.powi(3)
}

/// The estimate covers the error everywhere: over ω from 0 to 1e8 rad/s,
/// T from 1 to 1e18 s and τ from 1e-300 to 1e12 s, every answer is within
/// its own `relative_error` of the exact closed form (measured: at most
/// 0.74 of it), and every refusal is the accuracy limit's.
#[test]
fn the_estimate_covers_every_rate_duration_and_correlation_time() {
    let (vrw, sigma, k) = (0.06, 5e-4, 1e-6);
    let n2 = (vrw / 60.0) * (vrw / 60.0);
    let mut worst: f64 = 0.0;
    for omega in [0.0, 1e-12, 1e-9, 1e-6, 1e-3, 0.63, 100.0, 1e4, 1e8] {
        for t in [1.0, 5400.0, 1e6, 1e9, 1e12, 1e15, 1e18] {
            let mut runs = vec![
                ("white", noise(vrw, 0.0, 0.0, 0.0), white(n2, t).to_vec()),
                (
                    "random walk",
                    noise(0.0, 0.0, 0.0, k),
                    vec![(0, 0, random_walk_velocity(k, omega, t))],
                ),
            ];
            for tau in [1e-300, 1e-100, 1e-15, 1e-6, 1.0, 300.0, 1e6, 1e9, 1e12] {
                if t >= 10.0 * tau {
                    let v = gauss_markov(sigma, tau, omega, t);
                    runs.push(("Gauss-Markov", noise(0.0, sigma, tau, 0.0), vec![(0, 0, v)]));
                }
            }
            for (label, n, listed) in runs {
                let platform = Platform::Continuous(omega);
                match noise_covariance(&platform, &n, t) {
                    Ok(c) => {
                        let error = off(&c.total(), &listed);
                        worst = worst.max(error / c.relative_error.max(1e-300));
                        assert!(
                            error <= c.relative_error,
                            "{label} w {omega:e} T {t:e} tau {:e}: {error:.2e} above its estimate {:.1e}",
                            n.correlation_time.x,
                            c.relative_error
                        );
                    }
                    Err(e) => assert!(
                        e.to_string().contains("past the limit of 1e-6"),
                        "{label} w {omega:e} T {t:e}: {e}"
                    ),
                }
            }
        }
    }
    assert!(worst <= 1.0, "worst error / estimate {worst:.2e}");
}

/// The same over schedules: isotropic noise (equal axes) sees no
/// rotation, so white noise is N²T on every axis and a Gauss–Markov bias
/// with ωτ ≪ 1 its static covariance (to (ωτ)²): dual-axis-16 and one slow
/// stage of 90° in 1e6 s (1.6e-6 rad/s) with dwells, each within its
/// estimate (measured: at most 5.6e-16 against estimates of 2e-15 and up).
#[test]
fn the_estimate_covers_isotropic_noise_on_schedules() {
    let (vrw, sigma) = (0.06, 5e-4);
    let n2 = (vrw / 60.0) * (vrw / 60.0);
    let slow = rotmod::model::schedule::Stage {
        axis: rotmod::algebra::symbol::Axis::X,
        angle: 90.0,
        duration: 1e6,
        dwell_before: 10.0,
        dwell_after: 1e5,
    };
    let platforms = [
        (
            "dual-axis-16",
            shipped_scheme("dual-axis-16").unwrap().platform,
        ),
        (
            "slow stage",
            Platform::Schedule(rotmod::model::schedule::Schedule::new(vec![slow]).unwrap()),
        ),
    ];
    for (name, platform) in &platforms {
        for t in [5400.0, 1e6, 1e9, 1e12] {
            let mut runs = vec![("white", noise(vrw, 0.0, 0.0, 0.0), n2 * t)];
            for tau in [1e-300, 1e-15, 1e-10] {
                let v = gauss_markov(sigma, tau, 0.0, t);
                runs.push(("Gauss-Markov", noise(0.0, sigma, tau, 0.0), v));
            }
            for (label, n, v) in runs {
                let c = noise_covariance(platform, &n, t).unwrap();
                let error = off(&c.total(), &[(0, 0, v), (1, 1, v), (2, 2, v)]);
                assert!(
                    error <= c.relative_error,
                    "{name} {label} T {t:e} tau {:e}: {error:.2e} above its estimate {:.1e}",
                    n.correlation_time.x,
                    c.relative_error
                );
            }
        }
    }
}

/// One stage of many turns, one step: the random walk and white noise
/// against the continuous rotation's exact covariance, at 2π rad/s, within
/// the estimate (measured: at most 3.3e-16, where the estimate, which
/// charges eps per rad of the longest step, says 1.4e-12 to 1.4e-8).
#[test]
fn one_long_stage_is_within_its_estimate() {
    let k = 1e-6;
    let n2 = (0.06f64 / 60.0).powi(2);
    for turns in [1e3, 1e5, 1e6, 1e7] {
        let stage = rotmod::model::schedule::Stage {
            axis: rotmod::algebra::symbol::Axis::Y,
            angle: 360.0 * turns,
            duration: turns,
            dwell_before: 0.0,
            dwell_after: 0.0,
        };
        let spin = Platform::Schedule(rotmod::model::schedule::Schedule::new(vec![stage]).unwrap());
        let omega = std::f64::consts::TAU;
        let rw = noise_covariance(&spin, &noise(0.0, 0.0, 0.0, k), turns).unwrap();
        let w = noise_covariance(&spin, &noise(0.06, 0.0, 0.0, 0.0), turns).unwrap();
        let rw_off = off(
            &rw.total(),
            &[(0, 0, random_walk_velocity(k, omega, turns))],
        );
        let w_off = off(&w.total(), &white(n2, turns));
        assert!(
            rw_off <= rw.relative_error && w_off <= w.relative_error,
            "{turns:e} turns: random walk {rw_off:.2e} (estimate {:.1e}), white {w_off:.2e} (estimate {:.1e})",
            rw.relative_error,
            w.relative_error
        );
    }
}

/// The closed-form σ of `simulate`'s csv snapshot agrees with the
/// double-double reference to 1e-15 relative (measured: dV_y 1.2e-16 off,
/// the rest equal), so the snapshot's digits are the reference's.
#[test]
fn the_snapshot_sigmas_are_the_reference_s() {
    let n = Noise {
        velocity_random_walk: Vector3::repeat(0.07),
        bias_instability: Vector3::repeat(5e-4),
        correlation_time: Vector3::repeat(30.0),
        bias_random_walk: Vector3::repeat(1e-5),
        seed: 5,
    };
    let p = Platform::Continuous(0.63);
    let fast = noise_covariance(&p, &n, 60.0).unwrap().sigma();
    let reference = rotmod::numeric::noise::covariance::noise_covariance_reference(&p, &n, 60.0)
        .unwrap()
        .sigma();
    for (f, r) in fast
        .0
        .iter()
        .chain(fast.1.iter())
        .zip(reference.0.iter().chain(reference.1.iter()))
    {
        assert!((f - r).abs() <= 1e-15 * r.abs(), "{f} vs {r}");
    }
}
