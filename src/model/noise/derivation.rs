//! The covariance of (ΔV(T), ΔS(T)) under sensor noise, exactly: the 6×6
//! matrix, in the order ΔV x y z, ΔS x y z, per noise process, for the
//! static platform (C = I) and continuous rotation (C = R_y(ωt), eq. (12)).
//!
//! The noise n(t) is in the block frame and enters as C(t)ᵀn(t), so
//! ΔV(T) = ∫₀ᵀ C(t)ᵀn dt and ΔS(T) = ∫₀ᵀ (T−t)C(t)ᵀn dt: with weights
//! w_V = 1 and w_S = T − t, the (p, q) block is a double integral of the
//! autocovariance against w_p(t)C(t)ᵀ ⊗ w_q(s)C(s)ᵀ. The axes of n are
//! independent.
//!
//! - White noise, E n_i(t)n_i(s) = N_i²δ(t−s): one integral,
//!   Cov_pq = ∫₀ᵀ w_p w_q C(t)ᵀ diag(N²) C(t) dt.
//! - Random walk of the bias, E b_i(t)b_i(s) = K_i² min(t, s), b(0) = 0:
//!   b = K∫dW, so by exchanging the order of integration
//!   Cov_pq = ∫₀ᵀ H_p(s) diag(K²) H_q(s)ᵀ ds with H_p(s) = ∫ₛᵀ w_p(t)C(t)ᵀ dt.
//! - Gauss–Markov bias, E b_i(t)b_i(s) = σ_i² e^{−|t−s|/τ_i}: its forms hold
//!   e^{−T/τ} and, under rotation, 1/(1 + ω²τ²), which the algebra has no
//!   atom for. They are written in `E_x` = e^{−T/τ_x} and
//!   `L_x` = 1/(1 + ω²τ_x²), derived outside the engine (static by hand,
//!   rotating by SymPy) and checked against the numeric closed form and
//!   quadrature in the tests (see `noise_gauss_markov.rs` and its canonical
//!   form).
//!
//! All integrals but the Gauss–Markov ones are done by the engine
//! ([`Signal::integral`]), exactly.
//!
//! ```
//! use rotmod::model::noise::derivation::{NoisePlatform, NoiseProcess, derive_noise};
//! let c = derive_noise(NoiseProcess::White, NoisePlatform::Static).unwrap();
//! assert_eq!(c.entry(0, 0).to_string(), "N_x^2*T");
//! assert_eq!(c.entry(3, 3).to_string(), "1/3*N_x^2*T^3");
//! ```

use nalgebra::{Matrix3, SMatrix};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::model::frames::{Convention, instrument_to_platform};
use crate::model::noise::gauss_markov::{gauss_markov_rotating, gauss_markov_static};
use crate::model::noise::parameter::NoiseParameter;
use crate::model::signal::Signal;

/// A noise process of the accelerometers (the scenario's `[noise]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NoiseProcess {
    /// White acceleration noise of density N² (velocity random walk).
    White,
    /// First-order Gauss–Markov bias, stationary, steady-state σ, time τ.
    GaussMarkov,
    /// Random walk of the bias, Var b(t) = K²t, b(0) = 0.
    RandomWalk,
}

impl NoiseProcess {
    /// Every process.
    pub const ALL: [NoiseProcess; 3] = [
        NoiseProcess::White,
        NoiseProcess::GaussMarkov,
        NoiseProcess::RandomWalk,
    ];

    /// The name in claims and output: `white`, `gm`, `walk`.
    pub fn name(self) -> &'static str {
        match self {
            NoiseProcess::White => "white",
            NoiseProcess::GaussMarkov => "gm",
            NoiseProcess::RandomWalk => "walk",
        }
    }

    /// What it is, with its autocovariance.
    pub fn describe(self) -> &'static str {
        match self {
            NoiseProcess::White => "white noise, E n(t)n(s) = N^2*delta(t - s)",
            NoiseProcess::GaussMarkov => {
                "Gauss-Markov bias, stationary, E b(t)b(s) = sigma^2*exp(-|t - s|/tau)"
            }
            NoiseProcess::RandomWalk => "bias random walk from 0, E b(t)b(s) = K^2*min(t, s)",
        }
    }

    /// The process named `name` ([`NoiseProcess::name`]).
    pub fn from_name(name: &str) -> Option<NoiseProcess> {
        NoiseProcess::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// The platform whose noise covariance is derived symbolically.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NoisePlatform {
    /// C = I.
    Static,
    /// C(t) = R_y(ωt), eq. (12).
    Continuous,
}

impl NoisePlatform {
    /// The name in claims and output: `static`, `rotating`.
    pub fn name(self) -> &'static str {
        match self {
            NoisePlatform::Static => "static",
            NoisePlatform::Continuous => "rotating",
        }
    }

    /// The platform named `name` ([`NoisePlatform::name`]).
    pub fn from_name(name: &str) -> Option<NoisePlatform> {
        [NoisePlatform::Static, NoisePlatform::Continuous]
            .into_iter()
            .find(|p| p.name() == name)
    }
}

/// A covariance with no symbolic form in rotmod. Every process and
/// platform of [`derive_noise`] has one now, so it has no value; it stays
/// so that a process or platform without one can be added.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NoiseDerivationError {}

/// The 6×6 covariance of (ΔV x y z, ΔS x y z) at T for one process and
/// platform, each entry an exact expression in T, ω and the noise symbols.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseForms {
    /// The process.
    pub process: NoiseProcess,
    /// The platform.
    pub platform: NoisePlatform,
    /// True when the entries are not derived by the engine: the
    /// Gauss–Markov forms (static by hand, rotating by SymPy), checked
    /// numerically in the tests.
    pub hand_derived: bool,
    entries: SMatrix<Expr, 6, 6>,
}

/// Labels of the six rows and columns: `dVx` … `dSz`.
pub const NOISE_LABELS: [&str; 6] = ["dVx", "dVy", "dVz", "dSx", "dSy", "dSz"];

impl NoiseForms {
    /// Entry (i, j), 0-based in the order of [`NOISE_LABELS`].
    ///
    /// **Panics** if i or j is past 5.
    pub fn entry(&self, i: usize, j: usize) -> &Expr {
        &self.entries[(i, j)]
    }

    /// The 6×6 matrix.
    pub fn matrix(&self) -> &SMatrix<Expr, 6, 6> {
        &self.entries
    }
}

fn noise_var(p: NoiseParameter, a: Axis) -> Expr {
    Expr::var(p.var(a))
}

/// C(t)ᵀ: block to instrument, so that column i is the direction axis i
/// of the block's noise takes in the instrument frame.
fn block_to_instrument(platform: NoisePlatform) -> Matrix3<Signal> {
    match platform {
        NoisePlatform::Static => Matrix3::from_fn(|i, j| {
            Signal::constant(if i == j { Expr::one() } else { Expr::zero() })
        }),
        NoisePlatform::Continuous => instrument_to_platform(Convention::default()).transpose(),
    }
}

/// w_V = 1 and w_S = T − t.
fn weights() -> [Signal; 2] {
    let t = Signal::time_power(1);
    [
        Signal::constant(Expr::one()),
        Signal::constant(Expr::var(Var::Time)) - t,
    ]
}

/// The diagonal of a per-axis parameter squared, as constant signals.
fn squared(p: NoiseParameter) -> [Signal; 3] {
    Axis::ALL.map(|a| Signal::constant(noise_var(p, a).pow(2)))
}

fn assemble(block: impl Fn(usize, usize, usize, usize) -> Expr) -> SMatrix<Expr, 6, 6> {
    SMatrix::from_fn(|r, c| block(r / 3, c / 3, r % 3, c % 3))
}

/// Σ_k a[i][k]·d[k]·b[j][k]: the (i, j) entry of A·diag(d)·Bᵀ.
fn weighted(
    a: &Matrix3<Signal>,
    d: &[Signal; 3],
    b: &Matrix3<Signal>,
    i: usize,
    j: usize,
) -> Signal {
    let mut out = Signal::default();
    for (k, dk) in d.iter().enumerate() {
        out += &(&(&a[(i, k)] * dk) * &b[(j, k)]);
    }
    out
}

fn white(platform: NoisePlatform) -> SMatrix<Expr, 6, 6> {
    let ct = block_to_instrument(platform);
    let w = weights();
    let d = squared(NoiseParameter::White);
    assemble(|p, q, i, j| {
        let integrand = &(&w[p] * &w[q]) * &weighted(&ct, &d, &ct, i, j);
        integrand.integral().at_time()
    })
}

fn random_walk(platform: NoisePlatform) -> SMatrix<Expr, 6, 6> {
    let ct = block_to_instrument(platform);
    let w = weights();
    let d = squared(NoiseParameter::Walk);
    // H_p(s) = F_p(T) − F_p(s), F_p(s) = ∫₀ˢ w_p C(t)ᵀ dt.
    let h = w.map(|wp| {
        ct.map(|c| {
            let f = (&wp * &c).integral();
            Signal::constant(f.at_time()) - f
        })
    });
    assemble(|p, q, i, j| weighted(&h[p], &d, &h[q], i, j).integral().at_time())
}

/// The exact covariance of (ΔV(T), ΔS(T)) for `process` on `platform`.
pub fn derive_noise(
    process: NoiseProcess,
    platform: NoisePlatform,
) -> Result<NoiseForms, NoiseDerivationError> {
    let (entries, hand_derived) = match (process, platform) {
        (NoiseProcess::White, _) => (white(platform), false),
        (NoiseProcess::RandomWalk, _) => (random_walk(platform), false),
        (NoiseProcess::GaussMarkov, NoisePlatform::Static) => (gauss_markov_static(), true),
        (NoiseProcess::GaussMarkov, NoisePlatform::Continuous) => (gauss_markov_rotating(), true),
    };
    Ok(NoiseForms {
        process,
        platform,
        hand_derived,
        entries,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cov(process: NoiseProcess, platform: NoisePlatform) -> NoiseForms {
        derive_noise(process, platform).unwrap()
    }

    #[test]
    fn static_limits() {
        let w = cov(NoiseProcess::White, NoisePlatform::Static);
        assert_eq!(w.entry(1, 4).to_string(), "1/2*N_y^2*T^2");
        let k = cov(NoiseProcess::RandomWalk, NoisePlatform::Static);
        assert_eq!(k.entry(0, 0).to_string(), "1/3*K_x^2*T^3");
        assert_eq!(k.entry(5, 5).to_string(), "1/20*K_z^2*T^5");
        assert_eq!(k.entry(0, 1).to_string(), "0");
    }

    #[test]
    fn symmetric_and_rotation_limit_is_static() {
        for process in [NoiseProcess::White, NoiseProcess::RandomWalk] {
            let r = cov(process, NoisePlatform::Continuous);
            let s = cov(process, NoisePlatform::Static);
            for i in 0..6 {
                for j in 0..6 {
                    assert_eq!(r.entry(i, j), r.entry(j, i), "{process:?} {i} {j}");
                    assert_eq!(
                        r.entry(i, j).rate_to_zero().as_ref(),
                        Some(s.entry(i, j)),
                        "{process:?} {i} {j}"
                    );
                }
            }
        }
    }

    #[test]
    fn gauss_markov_rotation_limit_is_static() {
        // ω → 0 in the Gauss–Markov forms: L = 1 at ω = 0, but the forms
        // hold negative powers of ω that cancel only through L's own ω, so
        // the limit is not a substitution; it is checked numerically in
        // tests/noise_derivation.rs. Here: the y axis, untouched by the
        // rotation, is the static form exactly.
        let r = cov(NoiseProcess::GaussMarkov, NoisePlatform::Continuous);
        let s = cov(NoiseProcess::GaussMarkov, NoisePlatform::Static);
        for (i, j) in [(1, 1), (1, 4), (4, 4)] {
            assert_eq!(r.entry(i, j), s.entry(i, j));
        }
        assert!(r.hand_derived);
    }
}
