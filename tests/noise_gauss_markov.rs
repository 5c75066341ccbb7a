//! The Gauss–Markov covariance under continuous rotation (the SymPy-derived
//! forms of `model/noise/gauss_markov.rs`, in `E_x` = e^{−T/τ_x} and
//! `L_x` = 1/(1 + ω²τ_x²)) against the engine-independent numeric closed
//! form ([`noise_covariance`], Van Loan) and a quadrature of the kernel
//! double integral, at ωτ ≪ 1, ~1 and ≫ 1, T ≪ τ and T ≫ τ, and small ω.
//!
//! The forms are evaluated in double-double ([`DoubleDouble`]), E and L
//! included: in f64 they cancel (see `f64_loses_digits_where_stated`).

use nalgebra::Vector3;
use rotmod::Platform;
use rotmod::algebra::symbol::Var;
use rotmod::model::noise::Noise;
use rotmod::model::noise::derivation::{NOISE_LABELS, NoisePlatform, NoiseProcess, derive_noise};
use rotmod::model::noise::parameter::NoiseParameter;
use rotmod::numeric::forms::evaluate::Compiled;
use rotmod::numeric::noise::covariance::noise_covariance;
use rotmod::numeric::real::dd::DoubleDouble;
use rotmod::numeric::real::scalar::Real;
use rotmod::paper::check::{CheckFailure, check_text};

use crate::noise_derivation::{Matrix6, assert_close, integrate, rows, symmetric};

const SIGMA: [f64; 3] = [4.9e-4, 3.0e-4, 2.0e-4]; // m/s², unequal so rotation mixes x and z

/// e^y in double-double, y ≤ 0 (given in double-double: −T/τ rounded to
/// f64 would cost 1e-16·T/τ of E, which 2τ⁴E in Var ΔS magnifies): y/2^k below 2^-10, its Taylor series to
/// 1e-35, squared k times (relative error 2^k·1e-32 ≤ 1e-25 for k ≤ 24).
fn dd_exp(y: DoubleDouble) -> DoubleDouble {
    let mut k = 0;
    let mut r = y;
    while r.hi.abs() > 1.0 / 1024.0 {
        r = r / DoubleDouble::from_f64(2.0);
        k += 1;
    }
    let (mut sum, mut term) = (DoubleDouble::from_f64(1.0), DoubleDouble::from_f64(1.0));
    for n in 1..12 {
        term = term * r / DoubleDouble::from_f64(n as f64);
        sum += term;
    }
    for _ in 0..k {
        sum = sum * sum;
    }
    sum
}

struct Case {
    rate: f64,
    tau: [f64; 3],
    duration: f64,
}

impl Case {
    fn value<'a, R: Real>(&'a self, exp: &'a dyn Fn(R) -> R) -> impl Fn(&Var) -> Option<R> + 'a {
        move |v: &Var| match v {
            Var::Rate => Some(R::from_f64(self.rate)),
            Var::Time => Some(R::from_f64(self.duration)),
            v if rotmod::model::noise::parameter::NoiseParameter::of(v).is_some() => {
                let (p, a) =
                    rotmod::model::noise::parameter::NoiseParameter::of(v).expect("a noise symbol");
                let i = a.index();
                let tau = R::from_f64(self.tau[i]);
                Some(match p {
                    NoiseParameter::Instability => R::from_f64(SIGMA[i]),
                    NoiseParameter::CorrelationTime => tau,
                    NoiseParameter::Decay => exp(-R::from_f64(self.duration) / tau),
                    NoiseParameter::Lorentz => {
                        let x = R::from_f64(self.rate) * tau;
                        R::from_f64(1.0) / (R::from_f64(1.0) + x * x)
                    }
                    _ => return None,
                })
            }
            _ => None,
        }
    }

    /// The symbolic forms evaluated in `R`.
    fn forms<R: Real>(&self, exp: &dyn Fn(R) -> R) -> Matrix6 {
        let c = derive_noise(NoiseProcess::GaussMarkov, NoisePlatform::Continuous).unwrap();
        let at = self.value(exp);
        let mut out = [[0.0; 6]; 6];
        for (r, row) in out.iter_mut().enumerate() {
            for (k, x) in row.iter_mut().enumerate() {
                *x = Compiled::<R>::new(c.entry(r, k))
                    .eval(&at)
                    .unwrap()
                    .to_f64();
            }
        }
        out
    }

    fn exact(&self) -> Matrix6 {
        self.forms(&dd_exp)
    }

    fn numeric(&self) -> Matrix6 {
        let noise = Noise {
            velocity_random_walk: Vector3::zeros(),
            bias_instability: Vector3::from(SIGMA),
            correlation_time: Vector3::from(self.tau),
            bias_random_walk: Vector3::zeros(),
            seed: 1,
        };
        let p = noise_covariance(&Platform::Continuous(self.rate), &noise, self.duration)
            .unwrap()
            .gauss_markov;
        let mut out = [[0.0; 6]; 6];
        for (r, row) in out.iter_mut().enumerate() {
            for (k, x) in row.iter_mut().enumerate() {
                *x = p[(r, k)];
            }
        }
        out
    }

    /// ∫∫ w_p Cᵀ(t) σ²e^{−|t−s|/τ} C(s) w_q over the square, split on the diagonal.
    fn quadrature(&self) -> Matrix6 {
        let (rate, duration) = (self.rate, self.duration);
        let tau_min = self.tau.iter().copied().fold(f64::MAX, f64::min);
        let piece = (duration / 8.0).min(2.0 / rate).min(tau_min);
        integrate(0.0, duration, piece, &mut |t| {
            let a = rows(rate, duration, t);
            integrate(0.0, t, piece, &mut |s| {
                let b = rows(rate, duration, s);
                let kernel = [0, 1, 2].map(|k| SIGMA[k].powi(2) * (-(t - s) / self.tau[k]).exp());
                symmetric(&a, &b, kernel)
            })
        })
    }

    fn name(&self) -> String {
        format!(
            "w = {}, tau = {:?}, T = {}",
            self.rate, self.tau, self.duration
        )
    }
}

/// Against the numeric closed form, within 1e-12 of each entry's scale
/// √(C_rr·C_cc) (see `assert_close`). Why 1e-12: the forms in
/// double-double carry 32 digits and lose at most (ωτ)² (≤ 6e6 here) or
/// (ωT)⁻³·τ/T (≤ 1e14 at ω = 1e-5) of them, so ≤ 1e-18; the numeric closed
/// form is an f64 Taylor-and-doubling computation whose error the existing
/// tests hold to 1e-13-ish of the scale. Any wrong coefficient is off by
/// far more.
#[test]
fn rotating_gauss_markov_matches_the_numeric_closed_form() {
    let cases = [
        // ωτ ≪ 1, T ≫ τ: the white-noise limit, density 2σ²τ.
        Case {
            rate: 1e-3,
            tau: [60.0, 30.0, 20.0],
            duration: 3000.0,
        },
        // ωτ ~ 1, T ~ τ.
        Case {
            rate: 0.05,
            tau: [40.0, 30.0, 20.0],
            duration: 200.0,
        },
        // ωτ ≫ 1 (2268 on x), the paper's rate, 90 minutes.
        Case {
            rate: 0.63,
            tau: [3600.0, 600.0, 100.0],
            duration: 5400.0,
        },
        // ωτ ≫ 1 and T ≪ τ: the bias nearly constant over the run.
        Case {
            rate: 0.63,
            tau: [3600.0, 600.0, 100.0],
            duration: 30.0,
        },
        // ω small: ωT = 1e-3, towards the static limit.
        Case {
            rate: 1e-5,
            tau: [600.0, 300.0, 100.0],
            duration: 100.0,
        },
    ];
    for case in cases {
        assert_close(&case.exact(), &case.numeric(), 1e-12, &case.name());
    }
}

/// Against quadrature, same tolerance (the quadrature's own error is below
/// 1e-14 of the scale: `integrate`), on runs short enough to integrate.
#[test]
fn rotating_gauss_markov_matches_quadrature() {
    let period = 2.0 * std::f64::consts::PI / 0.63;
    for case in [
        Case {
            rate: 0.63,
            tau: [600.0, 300.0, 100.0],
            duration: 3.7 * period,
        },
        Case {
            rate: 0.63,
            tau: [2.0, 3.0, 5.0],
            duration: 3.7 * period,
        },
        Case {
            rate: 0.63,
            tau: [3600.0, 600.0, 100.0],
            duration: 30.0,
        },
    ] {
        assert_close(&case.exact(), &case.quadrature(), 1e-12, &case.name());
    }
}

/// ω → 0: the rotating forms tend to the static ones (hand-derived, held to
/// quadrature in `static_forms_match_quadrature`). At ω = 1e-7, T = 100 s,
/// the difference is O(ωT) = 1e-5 of the scale on the x–z cross terms and
/// O((ωT)²) on each axis's own entries; held to 1e-4 and 1e-9.
#[test]
fn rotating_gauss_markov_tends_to_the_static_form() {
    let case = Case {
        rate: 1e-7,
        tau: [600.0, 300.0, 100.0],
        duration: 100.0,
    };
    let rotating = case.exact();
    let s = derive_noise(NoiseProcess::GaussMarkov, NoisePlatform::Static).unwrap();
    let at = case.value(&dd_exp);
    for r in 0..6 {
        for c in 0..6 {
            let limit = Compiled::<DoubleDouble>::new(s.entry(r, c))
                .eval(&at)
                .unwrap()
                .to_f64();
            let scale = (rotating[r][r] * rotating[c][c]).sqrt();
            let error = (rotating[r][c] - limit).abs() / scale;
            let tolerance = if r % 3 == c % 3 { 1e-9 } else { 1e-4 };
            let (a, b) = (NOISE_LABELS[r], NOISE_LABELS[c]);
            assert!(error < tolerance, "{a} {b}: {error:e}");
        }
    }
}

/// In f64 the forms lose digits as ωT → 0 (derivations/09-noise.md,
/// "Evaluating them"): the Laurent terms down to ω⁻³ cancel against the L
/// terms. Measured against double-double: at ω = 1e-5 rad/s, T = 100 s the
/// worst entry is off by 1.0e-7 of its scale, measured (at the paper's rate,
/// ωτ = 2268, by 3.4e-14 only: large ωτ costs little).
#[test]
fn f64_loses_digits_as_the_rate_vanishes() {
    let case = Case {
        rate: 1e-5,
        tau: [600.0, 300.0, 100.0],
        duration: 100.0,
    };
    let exact = case.exact();
    let rough = case.forms::<f64>(&|y: f64| y.exp());
    let worst = (0..36)
        .map(|k| {
            let (r, c) = (k / 6, k % 6);
            (rough[r][c] - exact[r][c]).abs() / (exact[r][r] * exact[c][c]).sqrt()
        })
        .fold(0.0, f64::max);
    assert!(worst > 1e-8, "{}: {worst:e}", case.name());
    eprintln!("{}: f64 off by {worst:e} of the scale", case.name());
}

/// `rotmod check` takes the rotating Gauss–Markov claims in any spelling
/// of L (ω²τ²L = 1 − L), and rejects a false one: the static form claimed
/// under rotation.
#[test]
fn check_takes_any_spelling_and_rejects_a_false_claim() {
    let doc = "```claim\n\
        noise(gm, rotating)[dVx, dVz] @ isotropic = 0\n\
        noise(gm, rotating)[dVx, dVx] @ isotropic = 2*sigma_x^2*tau_x*L_x*T - 2*sigma_x^2*tau_x^2*L_x^2 + 2*sigma_x^2*tau_x^4*w^2*L_x^2 + 2*sigma_x^2*tau_x^2*E_x*L_x*(2*L_x - 1)*cos(w*T) - 4*sigma_x^2*tau_x^3*E_x*L_x^2*w*sin(w*T)\n\
        noise(gm, rotating)[dVx, dVx] @ isotropic = 2*sigma_x^2*tau_x*(T - tau_x + tau_x*E_x)\n\
        ```\n";
    let results = check_text(doc, "gm.md").unwrap();
    assert!(results[0].failure.is_none(), "{}", results[0]);
    assert!(results[1].failure.is_none(), "{}", results[1]);
    assert!(
        matches!(results[2].failure, Some(CheckFailure::Differs { .. })),
        "{}",
        results[2]
    );
}
