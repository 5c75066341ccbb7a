//! The symbolic noise covariance (model/noise/derivation.rs) against an
//! independent quadrature of its kernel integral, its stable evaluation as
//! ω → 0, the claims that must be rejected, and `derive --noise`.
//!
//! The quadrature here uses nothing of the engine: its own Gauss–Legendre
//! nodes, its own C(t) = R_y(ωt) from eq. (12), and the autocovariance
//! itself (δ, min(t, s), e^{−|t−s|/τ}) integrated over the square [0, T]²,
//! split along the diagonal where the kernel has a kink.

use rotmod::algebra::symbol::Var;
use rotmod::model::noise::derivation::{NOISE_LABELS, NoisePlatform, NoiseProcess, derive_noise};
use rotmod::model::noise::parameter::NoiseParameter;
use rotmod::numeric::forms::evaluate::{Stable, eval_direct};
use rotmod::paper::check::{CheckFailure, check_text};

use crate::cli::rotmod;

const RATE: f64 = 0.63; // rad/s, the paper's experiment
const WHITE: [f64; 3] = [3.0e-3, 2.0e-3, 1.2e-3]; // N, m/s/√s: unequal, so rotation mixes them
const WALK: [f64; 3] = [2.0e-6, 1.5e-6, 0.7e-6]; // K, m/s^2.5
const SIGMA: [f64; 3] = [4.9e-4, 3.0e-4, 2.0e-4]; // m/s²
const TAU: [f64; 3] = [600.0, 300.0, 100.0]; // s

/// Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1]:
/// Newton's method on the three-term recurrence of P_n.
fn legendre_rule(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let mut x = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for j in 2..=n {
                    let j = j as f64;
                    (p0, p1) = (p1, ((2.0 * j - 1.0) * x * p1 - (j - 1.0) * p0) / j);
                }
                derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let step = p1 / derivative;
                x -= step;
                if step.abs() < 1e-17 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * derivative * derivative))
        })
        .collect()
}

pub(crate) type Matrix6 = [[f64; 6]; 6];

/// ∫ₐᵇ f (a 6×6 matrix of integrands), by the 20-point rule on pieces no
/// longer than `piece`: the integrands are entire, and 20 points on a piece
/// of at most 2 rad of ωt or τ of the exponential leave a truncation error
/// below 1e-40 by the rule's error bound, h^41 (20!)^4 / (41 (40!)^3) · max|f^(40)|.
pub(crate) fn integrate(a: f64, b: f64, piece: f64, f: &mut dyn FnMut(f64) -> Matrix6) -> Matrix6 {
    thread_local!(static RULE: Vec<(f64, f64)> = legendre_rule(20));
    let mut sum = [[0.0; 6]; 6];
    if b <= a {
        return sum;
    }
    let pieces = ((b - a) / piece).ceil().max(1.0);
    let h = (b - a) / pieces;
    RULE.with(|rule| {
        for p in 0..pieces as usize {
            let mid = a + h * (p as f64 + 0.5);
            for &(x, w) in rule {
                let v = f(mid + 0.5 * h * x);
                for r in 0..6 {
                    for c in 0..6 {
                        sum[r][c] += 0.5 * h * w * v[r][c];
                    }
                }
            }
        }
    });
    sum
}

/// Cᵀ(t), block to instrument: C = R_y(ωt) of (12) is
/// [[cos, 0, sin], [0, 1, 0], [−sin, 0, cos]].
fn ct(rate: f64, t: f64) -> [[f64; 3]; 3] {
    let (s, c) = (rate * t).sin_cos();
    [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]]
}

/// The rows of (w_V(t)Cᵀ(t), w_S(t)Cᵀ(t)), w_V = 1, w_S = T − t: row r, column k
/// is how noise axis k enters error r.
pub(crate) fn rows(rate: f64, duration: f64, t: f64) -> [[f64; 3]; 6] {
    let m = ct(rate, t);
    let mut out = [[0.0; 3]; 6];
    for (r, row) in out.iter_mut().enumerate() {
        let w = if r < 3 { 1.0 } else { duration - t };
        for k in 0..3 {
            row[k] = w * m[r % 3][k];
        }
    }
    out
}

/// Σ_k kernel_k · a[r][k] · b[c][k] + the same with a and b swapped.
pub(crate) fn symmetric(a: &[[f64; 3]; 6], b: &[[f64; 3]; 6], kernel: [f64; 3]) -> Matrix6 {
    let mut out = [[0.0; 6]; 6];
    for r in 0..6 {
        for c in 0..6 {
            out[r][c] = (0..3)
                .map(|k| kernel[k] * (a[r][k] * b[c][k] + b[r][k] * a[c][k]))
                .sum();
        }
    }
    out
}

/// The 6×6 covariance by quadrature of the kernel integral
/// ∫∫ w_p(t)Cᵀ(t) R(t, s) C(s) w_q(s) dt ds.
fn quadrature(process: NoiseProcess, rate: f64, duration: f64) -> Matrix6 {
    let mut piece = duration / 8.0;
    if rate > 0.0 {
        piece = piece.min(2.0 / rate);
    }
    if process == NoiseProcess::GaussMarkov {
        piece = piece.min(TAU.iter().copied().fold(f64::MAX, f64::min));
    }
    match process {
        // δ(t − s): the double integral collapses onto the diagonal (the
        // symmetric sum counts it twice).
        NoiseProcess::White => integrate(0.0, duration, piece, &mut |t| {
            let a = rows(rate, duration, t);
            let half = WHITE.map(|n| 0.5 * n * n);
            symmetric(&a, &a, half)
        }),
        // Over the triangle s < t, and its mirror by the symmetric sum.
        _ => integrate(0.0, duration, piece, &mut |t| {
            let a = rows(rate, duration, t);
            integrate(0.0, t, piece, &mut |s| {
                let b = rows(rate, duration, s);
                let kernel = match process {
                    NoiseProcess::RandomWalk => WALK.map(|k| k * k * s),
                    _ => [0, 1, 2].map(|k| SIGMA[k].powi(2) * (-(t - s) / TAU[k]).exp()),
                };
                symmetric(&a, &b, kernel)
            })
        }),
    }
}

fn value(rate: f64, duration: f64) -> impl Fn(&Var) -> Option<f64> {
    move |v: &Var| match v {
        Var::Rate => Some(rate),
        Var::Time => Some(duration),
        v if rotmod::model::noise::parameter::NoiseParameter::of(v).is_some() => {
            let (p, a) =
                rotmod::model::noise::parameter::NoiseParameter::of(v).expect("a noise symbol");
            let i = a.index();
            Some(match p {
                NoiseParameter::White => WHITE[i],
                NoiseParameter::Walk => WALK[i],
                NoiseParameter::Instability => SIGMA[i],
                NoiseParameter::CorrelationTime => TAU[i],
                NoiseParameter::Decay => (-duration / TAU[i]).exp(),
                NoiseParameter::Lorentz => 1.0 / (1.0 + (rate * TAU[i]).powi(2)),
            })
        }
        _ => None,
    }
}

/// The symbolic covariance, evaluated stably.
fn closed_form(
    process: NoiseProcess,
    platform: NoisePlatform,
    rate: f64,
    duration: f64,
) -> Matrix6 {
    let c = derive_noise(process, platform).unwrap();
    let at = value(rate, duration);
    let mut out = [[0.0; 6]; 6];
    for (r, row) in out.iter_mut().enumerate() {
        for (k, x) in row.iter_mut().enumerate() {
            *x = Stable::<f64>::new(c.entry(r, k)).eval(&at).unwrap();
        }
    }
    out
}

/// |a − b| within `tolerance` of √(C_rr·C_cc), the largest a covariance
/// entry can be (Cauchy–Schwarz): relative on the diagonal, and a fair
/// scale for the cross terms, some of which are exactly 0.
pub(crate) fn assert_close(a: &Matrix6, b: &Matrix6, tolerance: f64, what: &str) {
    for r in 0..6 {
        for c in 0..6 {
            let scale = (b[r][r] * b[c][c]).sqrt();
            let error = (a[r][c] - b[r][c]).abs() / scale;
            assert!(
                error <= tolerance,
                "{what}: Cov({}, {}) = {:e}, expected {:e}: off by {error:e} of its scale {scale:e}",
                NOISE_LABELS[r],
                NOISE_LABELS[c],
                a[r][c],
                b[r][c]
            );
        }
    }
}

/// The rotating forms against quadrature, relative 1e-12 of each entry's
/// scale. Why 1e-12: the quadrature's truncation error is below 1e-16 (see
/// `integrate`) and its rounding, over up to ~1e5 nodes summed in f64,
/// about 1e-14; the closed forms lose at most a factor ~10 to cancellation
/// at ωT ≥ 1 (their terms carry ω^−1 to ω^−5 against T to T^5), and below
/// ωT = 1 they are evaluated by their series. 1e-12 leaves a margin of 100
/// over both and still catches any wrong coefficient.
#[test]
fn rotating_forms_match_quadrature() {
    let period = 2.0 * std::f64::consts::PI / RATE;
    // Not whole numbers of periods; ωT = 0.4 goes through the series.
    for duration in [3.7 * period, 0.3 * period, 0.4 / RATE, 12.25 * period] {
        for process in [NoiseProcess::White, NoiseProcess::RandomWalk] {
            let what = format!("{} at T = {duration} s, w = {RATE}", process.name());
            let exact = closed_form(process, NoisePlatform::Continuous, RATE, duration);
            assert_close(&exact, &quadrature(process, RATE, duration), 1e-12, &what);
        }
    }
}

/// The static forms, Gauss–Markov (hand-derived) included, against
/// quadrature; same tolerance and reasons for T ≥ τ (τ/T up to 0.6).
/// Below, the hand-derived Gauss–Markov forms cancel: Var ΔS holds 2σ²τ⁴
/// against a value near σ²T⁴/4, so they lose (τ/T)⁴ of f64's 1.1e-16 —
/// 1e-12 at T = 60 s, τ = 600 s (measured: 6.6e-12) — with no series in
/// T/τ to rescue them (rotmod has none: see derivations/09-noise.md).
#[test]
fn static_forms_match_quadrature() {
    for duration in [60.0, 1000.0, 5400.0] {
        for process in NoiseProcess::ALL {
            let tolerance = match (process, duration) {
                // 1.1e-16 · (600/60)⁴ = 1.1e-12, times a cancellation constant ≤ 10.
                (NoiseProcess::GaussMarkov, 60.0) => 1e-11,
                _ => 1e-12,
            };
            let what = format!("static {} at T = {duration} s", process.name());
            let exact = closed_form(process, NoisePlatform::Static, 0.0, duration);
            assert_close(
                &exact,
                &quadrature(process, 0.0, duration),
                tolerance,
                &what,
            );
        }
    }
}

/// At ω = 1e-9 rad/s the rotating forms go through the series path of
/// `Stable`: the closed form evaluated directly cancels catastrophically
/// (checked to be off, which shows the series path is the one taken).
/// T = 100 s, so ωT = 1e-7. Each axis's own entries (ΔV_x with ΔV_x and
/// ΔS_x, …) differ from the static limit by O((ωT)²) = 1e-14 of their
/// scale and are held to it within 1e-12; the cross terms between x and z
/// are O(ωT) (rotation couples ΔV_x to ΔS_z at first order in ω), so the
/// whole matrix is held to the quadrature at the same ω within 1e-12 of
/// each entry's scale, the tolerance of `rotating_forms_match_quadrature`.
#[test]
fn rotating_forms_are_stable_as_the_rate_vanishes() {
    let (rate, duration) = (1e-9, 100.0);
    let at = value(rate, duration);
    for process in [NoiseProcess::White, NoiseProcess::RandomWalk] {
        let rotating = derive_noise(process, NoisePlatform::Continuous).unwrap();
        let stable = closed_form(process, NoisePlatform::Continuous, rate, duration);
        let limit = closed_form(process, NoisePlatform::Static, 0.0, duration);
        let mut direct_failed = false;
        for r in 0..6 {
            for c in (0..6).filter(|c| c % 3 == r % 3) {
                let scale = (limit[r][r] * limit[c][c]).sqrt();
                let error = (stable[r][c] - limit[r][c]).abs() / scale;
                let (a, b) = (NOISE_LABELS[r], NOISE_LABELS[c]);
                assert!(error < 1e-12, "{} {a} {b}: {error:e}", process.name());
                let direct: f64 = eval_direct(rotating.entry(r, c), &at).unwrap();
                direct_failed |= (direct - limit[r][c]).abs() / scale > 1e-6;
            }
        }
        assert!(
            direct_failed,
            "{}: the closed forms alone should cancel",
            process.name()
        );
        let what = format!("{} at w = {rate}", process.name());
        assert_close(&stable, &quadrature(process, rate, duration), 1e-12, &what);
    }
}

/// `rotmod check` rejects a false noise claim (the static walk variance
/// claimed under rotation), one of the wrong dimension, and a wrong
/// Gauss–Markov form under rotation.
#[test]
fn check_rejects_false_noise_claims() {
    let doc = "```claim\n\
        noise(walk, rotating)[dVx, dVx] @ isotropic = 2*K_x^2*(w*T - sin(w*T))/w^3\n\
        noise(walk, rotating)[dVx, dVx] @ isotropic = K_x^2*T^3/3\n\
        noise(white, static)[dSx, dSx] = N_x^2*T^2/3\n\
        noise(gm, rotating)[dVx, dVx] = 2*sigma_x^2*tau_x*T\n\
        noise(white, rotating)[dVx, dQx] = 0\n\
        ```\n";
    let results = check_text(doc, "noise.md").unwrap();
    assert!(results[0].failure.is_none(), "{}", results[0]);
    assert!(
        matches!(results[1].failure, Some(CheckFailure::Differs { .. })),
        "{}",
        results[1]
    );
    insta::assert_snapshot!(results[1].to_string(), @"noise.md:3: FAILED: noise(walk, rotating)[dVx, dVx] @ isotropic = K_x^2*T^3/3: derived - claimed = -1/3*K_x^2*T^3 + 2*K_x^2*T*w^-2 - 2*K_x^2*w^-3*sin(w*T)");
    insta::assert_snapshot!(results[2].to_string(), @"noise.md:4: FAILED: noise(white, static)[dSx, dSx] = N_x^2*T^2/3: wrong dimension: the formula's terms are in m^2 s^-1 but noise(white, static)[dSx, dSx] is in m^2");
    // Derived now (SymPy forms in L_x): a claim that drops them differs.
    assert!(
        matches!(results[3].failure, Some(CheckFailure::Differs { .. })),
        "{}",
        results[3]
    );
    insta::assert_snapshot!(results[4].to_string(), @"noise.md:6: FAILED: noise(white, rotating)[dVx, dQx] = 0: unknown target `noise(white, rotating)[dVx, dQx]`");
}

#[test]
fn derive_noise_text_and_latex() {
    for (name, args) in [
        ("derive-noise", vec!["derive", "--noise"]),
        (
            "derive-noise-latex",
            vec!["derive", "--noise", "--format", "latex"],
        ),
    ] {
        let (code, out, err) = rotmod(&args);
        assert_eq!(code, 0, "{err}");
        snapshot!(name, out);
    }
    // The paper's experiment turns: its platform only.
    let (code, out, _) = rotmod(&[
        "derive",
        "--noise",
        "--scenario",
        "scenarios/paper-stim300.toml",
    ]);
    assert_eq!(code, 0);
    assert!(
        out.contains("## continuous rotation") && !out.contains("## static"),
        "{out}"
    );
    // With platform.rate = 0: the static platform only.
    let dir = std::env::temp_dir().join(format!("rotmod-noise-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("static.toml");
    let good = include_str!("../scenarios/paper-stim300.toml");
    std::fs::write(&path, good.replace("rate = 0.63", "rate = 0.0")).unwrap();
    let (code, out, _) = rotmod(&["derive", "--noise", "--scenario", path.to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(
        out.contains("## static") && !out.contains("## continuous"),
        "{out}"
    );
    let (code, out, _) = rotmod(&["derive", "--noise", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["forms"].as_array().unwrap().len(), 6);
}

#[test]
fn derive_noise_refuses_what_it_cannot_take() {
    let (code, out, err) = rotmod(&[
        "derive",
        "--noise",
        "--scenario",
        "scenarios/schemes/four-stage-180.toml",
    ]);
    assert_eq!((code, out.as_str()), (2, ""));
    insta::assert_snapshot!(err, @"error: scenarios/schemes/four-stage-180.toml: derive --noise has no symbolic form for a schedule (`[[platform.stage]]`): only the static platform (`platform.rate = 0`) and continuous rotation are derived symbolically; the covariance of a schedule can only be computed numerically");
    let (code, _, err) = rotmod(&["derive", "--noise", "--periods", "any"]);
    assert_eq!(code, 2);
    assert!(err.contains("--periods"), "{err}");
}
