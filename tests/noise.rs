//! The closed-form noise covariance (`noise_covariance`): exact static
//! formulas, the kernel quadrature of `noise_quadrature` under rotation,
//! white-noise invariance, the ω → 0 limit, and its errors.

use nalgebra::{Matrix6, Vector3};
use proptest::prelude::*;
use rotmod::Platform;
use rotmod::algebra::symbol::Axis;
use rotmod::model::noise::Noise;
use rotmod::model::schedule::schemes::shipped_scheme;
use rotmod::model::schedule::{Schedule, Stage};
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::noise::error::NoiseError;

use crate::noise_quadrature::{assert_close, covariance};

fn noise(vrw: [f64; 3], sigma: [f64; 3], tau: [f64; 3], k: [f64; 3]) -> Noise {
    Noise {
        velocity_random_walk: Vector3::from(vrw),
        bias_instability: Vector3::from(sigma),
        correlation_time: Vector3::from(tau),
        bias_random_walk: Vector3::from(k),
        seed: 1,
    }
}

/// Unequal on every axis, every process on.
fn mixed() -> Noise {
    noise(
        [0.07, 0.05, 0.09],
        [4.9e-4, 3.0e-4, 6.0e-4],
        [300.0, 600.0, 120.0],
        [1.0e-6, 2.0e-6, 0.5e-6],
    )
}

fn scheme(name: &str) -> Platform {
    shipped_scheme(name).expect("a shipped scheme").platform
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The static closed forms, per axis (axis i of ΔV is entry i, of ΔS 3 + i).
///
/// White, density N²: ΔV = ∫n, ΔS = ∫(T−t)n, so Var ΔV = N²T,
/// Cov = N²∫(T−t) = N²T²/2, Var ΔS = N²∫(T−t)² = N²T³/3.
/// Random walk, E b(t)b(s) = K²min(t, s): Var ΔV = K²T³/3, Cov = K²T⁴/8,
/// Var ΔS = K²T⁵/20.
/// Gauss–Markov, k = σ²e^{−|t−s|/τ}: Var ΔV = 2σ²τ²(T/τ − 1 + e^{−T/τ}).
/// With g(s) = ∫₀ᵀe^{−|t−s|/τ}dt = τ(2 − e^{−s/τ} − e^{−(T−s)/τ}),
/// Cov = σ²∫₀ᵀ(T−s)g(s)ds, and ∫₀ᵀ(T−s)e^{−s/τ}ds = τT − τ²(1 − e^{−T/τ}),
/// ∫₀ᵀ(T−s)e^{−(T−s)/τ}ds = τ² − τ(T+τ)e^{−T/τ}, so
/// Cov = σ²τT(T − τ + τe^{−T/τ}) (→ σ²T³/2, a constant bias, as τ → ∞).
/// Var ΔS = σ²∫∫ab·e^{−|a−b|/τ} (a = T−t, b = T−s)
/// = 2σ²∫₀ᵀ b(bτ − τ² + τ²e^{−b/τ})db
/// = 2σ²(τT³/3 − τ²T²/2 + τ⁴ − τ³(T+τ)e^{−T/τ}) (→ σ²T⁴/4 as τ → ∞).
#[test]
fn static_closed_forms_are_exact() {
    let t: f64 = 5400.0;
    let n = mixed();
    for platform in [Platform::Continuous(0.0), scheme("static")] {
        let p = noise_covariance(&platform, &n, t).unwrap();
        let density = n.white_density();
        for i in 0..3 {
            let (n2, k2) = (density[i], n.bias_random_walk[i].powi(2));
            let (s2, tau) = (n.bias_instability[i].powi(2), n.correlation_time[i]);
            let e = (-t / tau).exp();
            let expected = [
                (&p.white, n2 * t, n2 * t * t / 2.0, n2 * t.powi(3) / 3.0),
                (
                    &p.random_walk,
                    k2 * t.powi(3) / 3.0,
                    k2 * t.powi(4) / 8.0,
                    k2 * t.powi(5) / 20.0,
                ),
                (
                    &p.gauss_markov,
                    2.0 * s2 * tau * tau * (t / tau - 1.0 + e),
                    s2 * tau * t * (t - tau + tau * e),
                    2.0 * s2
                        * (tau * t.powi(3) / 3.0 - tau * tau * t * t / 2.0 + tau.powi(4)
                            - tau.powi(3) * (t + tau) * e),
                ),
            ];
            // 1e-12: about 20 doublings of a positive sum, each adding a
            // rounding of a few eps; the formulas themselves lose at most
            // T/τ = 45 in the Gauss–Markov Var ΔS (its terms alternate).
            for (m, vv, vs, ss) in expected {
                assert!(
                    relative(m[(i, i)], vv) < 1e-12,
                    "Var dV {i}: {} vs {vv}",
                    m[(i, i)]
                );
                assert!(
                    relative(m[(i, 3 + i)], vs) < 1e-12,
                    "Cov {i}: {} vs {vs}",
                    m[(i, 3 + i)]
                );
                assert!(relative(m[(3 + i, i)], vs) < 1e-12, "Cov {i} symmetric");
                assert!(
                    relative(m[(3 + i, 3 + i)], ss) < 1e-12,
                    "Var dS {i}: {}",
                    m[(3 + i, 3 + i)]
                );
                for j in (0..3).filter(|&j| j != i) {
                    assert_eq!(m[(i, j)], 0.0, "static axes are independent");
                }
            }
        }
    }
}

/// The closed form against the kernel quadrature, for continuous
/// rotation and three shipped schemes, T mid-stage. 1e-10 of each entry's
/// scale (√(P_ii P_jj)): both sides are accurate to ~1e-13 (the closed
/// form's doublings, the quadrature's sum over up to 2000 pieces), and
/// 1e-10 leaves room for the rounding of C(t) at large ωt (0.63·1000 rad).
#[test]
fn rotation_matches_the_kernel_quadrature() {
    let n = mixed();
    let cases = [
        (Platform::Continuous(0.63), 1000.3),
        (Platform::Continuous(-0.01), 2000.0),
        (scheme("four-stage-180"), 1234.5), // mid-turn of a later cycle
        (scheme("dual-axis-16"), 5407.0),   // 16.9 cycles: mid-stage
        (scheme("indexing-4"), 777.7),
        (scheme("reversing"), 900.0),
    ];
    for (platform, t) in cases {
        let closed = noise_covariance(&platform, &n, t).unwrap().total();
        let quadrature = covariance(&platform, &n, t, 60.0);
        assert_close(
            &closed,
            &quadrature,
            1e-10,
            &format!("{platform:?} at T = {t}"),
        );
    }
}

/// The checker can fail: a 5 % error in one correlation time is seen.
#[test]
fn the_quadrature_check_rejects_a_wrong_covariance() {
    let n = mixed();
    let platform = scheme("four-stage-180");
    let closed = noise_covariance(&platform, &n, 1234.5).unwrap().total();
    let mut wrong = n.clone();
    wrong.correlation_time.x *= 1.05;
    let quadrature = covariance(&platform, &wrong, 1234.5, 60.0);
    let failed = std::panic::catch_unwind(|| assert_close(&closed, &quadrature, 1e-10, "wrong"));
    assert!(failed.is_err());
}

/// White noise of equal density on the three axes is isotropic: C(t)ᵀ N²I
/// C(t) = N²I, so any rotation gives the static covariance, to 1e-12 of
/// each entry's scale (rounding of the doublings). Unequal densities are
/// not: the covariance then depends on the rotation.
#[test]
fn isotropic_white_noise_is_invariant_under_rotation() {
    let equal = noise([0.07; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let unequal = noise([0.07, 0.03, 0.05], [0.0; 3], [0.0; 3], [0.0; 3]);
    let t = 5400.0;
    let fixed = |n: &Noise| {
        noise_covariance(&Platform::Continuous(0.0), n, t)
            .unwrap()
            .white
    };
    for platform in [
        Platform::Continuous(0.63),
        scheme("dual-axis-16"),
        scheme("four-stage-180"),
        scheme("indexing-4"),
    ] {
        let p = noise_covariance(&platform, &equal, t).unwrap().white;
        assert_close(&p, &fixed(&equal), 1e-12, &format!("{platform:?}"));
        let q = noise_covariance(&platform, &unequal, t).unwrap().white;
        let differs = (q - fixed(&unequal)).amax() / fixed(&unequal).amax();
        assert!(
            differs > 1e-3,
            "{platform:?}: unequal white noise must feel the rotation ({differs:e})"
        );
    }
}

/// Continuous rotation at ω → 0 tends to the static covariance smoothly,
/// with no 1/ω³ cancellation: an entry of one axis (a variance, or ΔV_x
/// with ΔS_x) is even in ω and differs by O((ωT)²) of its scale; one
/// coupling x and z differs by O(ωT) (C(t) turns x into z by θ = ωt). The
/// bounds: 10·(ωT)² or 10·ωT, + 1e-13 for rounding. Smooth: the x–z
/// coupling divided by ωT is the same constant at ω = 1e-6 and 1e-9, to
/// 1e-2 (its next term is O(ωT) = 5e-3 relative; rounding is 1e-13/5e-6).
#[test]
fn slow_rotation_tends_to_static() {
    let n = mixed();
    let t: f64 = 5400.0;
    let fixed = noise_covariance(&Platform::Continuous(0.0), &n, t)
        .unwrap()
        .total();
    let mut slope = Vec::new();
    for omega in [1e-3, 1e-6, 1e-9] {
        let p = noise_covariance(&Platform::Continuous(omega), &n, t)
            .unwrap()
            .total();
        let wt = omega * t;
        for i in 0..6 {
            for j in 0..6 {
                let scale = (fixed[(i, i)] * fixed[(j, j)]).sqrt();
                let off = (p[(i, j)] - fixed[(i, j)]).abs() / scale;
                let order = if i % 3 == j % 3 { wt * wt } else { wt };
                assert!(
                    off <= 10.0 * order + 1e-13,
                    "omega = {omega}, ({i}, {j}): {off:e} of its scale"
                );
            }
        }
        slope.push(p[(0, 2)] / (fixed[(0, 0)] * fixed[(2, 2)]).sqrt() / wt);
    }
    assert!(slope[1].abs() > 1e-3, "x and z couple: {slope:?}");
    assert!(
        relative(slope[2], slope[1]) < 1e-2,
        "smooth in omega: {slope:?}"
    );
}

#[test]
fn bad_inputs_are_named_errors() {
    let n = mixed();
    let p = Platform::Continuous(0.63);
    let msg = |e: NoiseError| e.to_string();
    assert_eq!(
        msg(noise_covariance(&p, &n, -1.0).unwrap_err()),
        "run.duration = -1: must be a finite number of seconds >= 0"
    );
    assert!(noise_covariance(&p, &n, f64::NAN).is_err());
    let mut bad = n.clone();
    bad.correlation_time.y = 0.0;
    assert_eq!(
        msg(noise_covariance(&p, &bad, 10.0).unwrap_err()),
        "noise.correlation_time[y] = 0: must be > 0 when noise.bias_instability is set"
    );
    bad.correlation_time.y = f64::NAN;
    assert_eq!(
        msg(noise_covariance(&p, &bad, 10.0).unwrap_err()),
        "noise.correlation_time[y] = NaN: must be a finite number >= 0"
    );
    let e = noise_covariance(&p, &n, 1e300).unwrap_err();
    // T = 1e300 s overflows for a unit drive: the run's length is the
    // cause, and the advice says so (no noise value could help).
    assert!(matches!(e, NoiseError::UnitOverflow { .. }), "{e}");
    assert!(msg(e).contains("the powers of T in its transition overflow f64; shorten the run"));
    // 1e25 s of the 360 s four-stage cycle: 2.8e22 cycles, past a u64
    // count (which would saturate and give a wrong, finite answer).
    assert_eq!(
        msg(noise_covariance(&scheme("four-stage-180"), &n, 1e25).unwrap_err()),
        "run.duration = 10000000000000000000000000 s: 2.777777777777778e22 cycles of the schedule, more than the 2^63 the noise covariance counts"
    );
    assert_eq!(
        noise_covariance(&p, &n, 0.0).unwrap().total(),
        Matrix6::zeros()
    );
}

/// A cycle that never returns to C = I exactly (45° about z; its order,
/// 8, is not known exactly) is powered by squaring too: 1e7 cycles take
/// no time. Against the quadrature over 40.5 cycles (the 1e-10 of
/// `rotation_matches_the_kernel_quadrature`), and over 1e7 cycles isotropic
/// white noise still gives the static covariance (1e-12, rounding).
#[test]
fn a_cycle_of_any_angle_is_powered_too() {
    let odd = Platform::Schedule(
        Schedule::new(vec![Stage {
            axis: Axis::Z,
            angle: 45.0,
            duration: 20.0,
            dwell_before: 5.0,
            dwell_after: 0.0,
        }])
        .unwrap(),
    );
    let n = mixed();
    let t = 40.5 * 25.0;
    let closed = noise_covariance(&odd, &n, t).unwrap().total();
    assert_close(&closed, &covariance(&odd, &n, t, 60.0), 1e-10, "45 degrees");
    let white = noise([0.07; 3], [0.0; 3], [0.0; 3], [0.0; 3]);
    let start = std::time::Instant::now();
    let long = noise_covariance(&odd, &white, 2.5e8 + 3.0).unwrap().white;
    assert!(
        start.elapsed().as_secs_f64() < 1.0,
        "log(cycles), not cycles"
    );
    let fixed = noise_covariance(&Platform::Continuous(0.0), &white, 2.5e8 + 3.0)
        .unwrap()
        .white;
    assert_close(&long, &fixed, 1e-12, "isotropic over 1e7 cycles");
}

fn stage() -> impl Strategy<Value = Stage> {
    (
        prop_oneof![Just(Axis::X), Just(Axis::Y), Just(Axis::Z)],
        prop_oneof![
            Just(90.0),
            Just(-180.0),
            Just(360.0),
            Just(45.0),
            Just(-120.0),
            Just(0.0)
        ],
        1.0..30.0f64,
        0.0..20.0f64,
        0.0..20.0f64,
    )
        .prop_map(|(axis, angle, duration, dwell_before, dwell_after)| Stage {
            axis,
            angle,
            duration,
            dwell_before,
            dwell_after,
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Random schedules and T anywhere in a cycle, against the quadrature,
    /// to 1e-10 of each entry's scale (as above).
    #[test]
    fn random_schedules_match_the_quadrature(
        stages in prop::collection::vec(stage(), 1..4),
        cycles in 0.0..6.0f64,
    ) {
        let schedule = Schedule::new(stages).unwrap();
        let t = cycles * schedule.cycle();
        let platform = Platform::Schedule(schedule);
        let n = mixed();
        let closed = noise_covariance(&platform, &n, t).unwrap().total();
        if t > 0.0 {
            assert_close(&closed, &covariance(&platform, &n, t, 60.0), 1e-10, &format!("{platform:?} at {t}"));
        }
    }
}

/// A `Noise` built in code is held to the rules of a file's `[noise]`
/// (`rotmod::evaluate` of a scenario built by hand), with the file's key,
/// value and rule: before, `Scenario::validate` did not look at the noise,
/// and a negative velocity random walk was refused only deep in the
/// covariance (`NoiseError::Value`: no `noise.` key, no rule).
#[test]
fn evaluate_refuses_a_noise_built_in_code_that_a_file_could_not_hold() {
    use rotmod::{EvaluationError, Options, Scenario, evaluate};
    let with = |noise: Noise| Scenario {
        noise: Some(noise),
        ..Scenario::paper_experiment()
    };
    assert!(evaluate(&with(mixed()), &Options::default()).is_ok());
    let refused = |noise: Noise| match evaluate(&with(noise), &Options::default()) {
        Err(EvaluationError::Invalid(e)) => e.to_string(),
        other => panic!("not refused: {other:?}"),
    };
    let z = [0.0; 3];
    let cases = [
        (
            noise([0.07, -0.01, 0.07], z, z, z),
            "key `noise.velocity_random_walk[y]` = -0.01: must be >= 0",
        ),
        (
            noise(z, z, z, [0.0, 0.0, f64::NAN]),
            "key `noise.bias_random_walk[z]` = NaN: must be a finite number",
        ),
        (
            noise(z, [f64::INFINITY, 0.0, 0.0], [600.0; 3], z),
            "key `noise.bias_instability[x]` = inf: must be a finite number",
        ),
        (
            noise(z, [0.0, 4.9e-4, 0.0], [600.0, 0.0, 600.0], z),
            "key `noise.correlation_time[y]` = 0: must be > 0 when noise.bias_instability is set",
        ),
        (
            noise(z, z, [0.0, 0.0, -1.0], z),
            "key `noise.correlation_time[z]` = -1: must be >= 0 (it is unused while noise.bias_instability is 0)",
        ),
        (
            noise(z, [4.9e-4; 3], [1e-310; 3], z),
            "key `noise.correlation_time[x]` = 1e-310: too small: 1/τ is not a finite number",
        ),
    ];
    for (noise, message) in cases {
        assert_eq!(refused(noise), message);
    }
}

/// The library's `simulate` is held to the same rules (it calls
/// `Scenario::validate` first): before, a negative velocity random walk, a
/// negative σ or τ, and σ with τ = 0 were simulated with Ok (hostile-17,
/// item 2), and a NaN was "not finite at t = T (an overflow of the
/// inputs)", naming no key.
#[test]
fn simulate_refuses_a_noise_built_in_code_that_a_file_could_not_hold() {
    use rotmod::Scenario;
    use rotmod::model::frames::Model;
    use rotmod::numeric::simulate::{SeriesRequest, simulate};
    let z = [0.0; 3];
    let cases = [
        (
            noise([-0.07, 0.0, 0.0], z, z, z),
            "key `noise.velocity_random_walk[x]` = -0.07: must be >= 0",
        ),
        (
            noise([f64::NAN, 0.0, 0.0], z, z, z),
            "key `noise.velocity_random_walk[x]` = NaN: must be a finite number",
        ),
        (
            noise(z, [4.9e-4, 0.0, 0.0], z, z),
            "key `noise.correlation_time[x]` = 0: must be > 0 when noise.bias_instability is set",
        ),
    ];
    for (noise, message) in cases {
        let s = Scenario {
            noise: Some(noise),
            duration: 20.0,
            ..Scenario::paper_experiment()
        };
        let request = SeriesRequest { points: 2, run: 0 };
        match simulate(&s, Model::Complete, 100.0, request) {
            Err(e) => assert!(e.to_string().contains(message), "{e}"),
            Ok(_) => panic!("not refused: {message}"),
        }
    }
}
