//! The noise parameters of the accelerometers as symbols of the algebra
//! ([`Var::Noise`](crate::algebra::symbol::Var::Noise)), with their dimensions (half powers of the second) and
//! LaTeX.
//!
//! ```
//! use rotmod::{Axis, NoiseParameter, Var};
//! let n = Var::Noise(NoiseParameter::White, Axis::X);
//! assert_eq!(n.to_string(), "N_x");
//! assert_eq!(n.dimension().to_string(), "m s^(-3/2)");
//! assert_eq!(Var::from_name("tau_z"), Some(Var::Noise(NoiseParameter::CorrelationTime, Axis::Z)));
//! assert_eq!(Var::from_name("L_x"), Some(Var::Noise(NoiseParameter::Lorentz, Axis::X)));
//! ```

use crate::algebra::symbol::{Axis, Dimension};

/// Which noise parameter a [`Var::Noise`](crate::algebra::symbol::Var::Noise) is, per axis of the block.
///
/// The ASCII names, as claims write them: `N_x` (white noise, the root of
/// its two-sided density N² = (VRW/60)², m/s/√s), `sigma_x` (steady-state σ
/// of the Gauss–Markov bias, m/s²), `tau_x` (its correlation time, s), `K_x`
/// (the bias random walk, Var b(t) = K²t, m/s^(5/2)) and `E_x`, which
/// stands for e^{−T/τ_x} in the hand-derived Gauss–Markov forms (the
/// algebra has no exponential atom: `E_x` is not differentiated or
/// integrated, only evaluated), and `L_x`, which stands for
/// 1/(1 + ω²τ_x²) in the Gauss–Markov forms under rotation (the algebra
/// has no polynomial denominator; likewise only evaluated, and the relation
/// L_x·(1 + ω²τ_x²) = 1 is applied by the forms' canonical reduction,
/// not by the algebra).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum NoiseParameter {
    /// N, white acceleration noise, m/s/√s.
    White,
    /// σ, Gauss–Markov bias instability, m/s².
    Instability,
    /// τ, Gauss–Markov correlation time, s.
    CorrelationTime,
    /// K, bias random walk, m/s^(5/2).
    Walk,
    /// E = e^{−T/τ}, dimensionless.
    Decay,
    /// L = 1/(1 + ω²τ²), dimensionless.
    Lorentz,
}

impl NoiseParameter {
    /// Every parameter.
    pub const ALL: [NoiseParameter; 6] = [
        NoiseParameter::White,
        NoiseParameter::Instability,
        NoiseParameter::CorrelationTime,
        NoiseParameter::Walk,
        NoiseParameter::Decay,
        NoiseParameter::Lorentz,
    ];

    /// The ASCII name before `_axis`: `N`, `sigma`, `tau`, `K`, `E`, `L`.
    pub fn name(self) -> &'static str {
        match self {
            NoiseParameter::White => "N",
            NoiseParameter::Instability => "sigma",
            NoiseParameter::CorrelationTime => "tau",
            NoiseParameter::Walk => "K",
            NoiseParameter::Decay => "E",
            NoiseParameter::Lorentz => "L",
        }
    }

    /// Physical dimension.
    pub fn dimension(self) -> Dimension {
        match self {
            NoiseParameter::White => Dimension::new(1, -2).with_half_second(),
            NoiseParameter::Instability => Dimension::ACCELERATION,
            NoiseParameter::CorrelationTime => Dimension::new(0, 1),
            NoiseParameter::Walk => Dimension::new(1, -3).with_half_second(),
            NoiseParameter::Decay | NoiseParameter::Lorentz => Dimension::NONE,
        }
    }

    pub(crate) fn latex(self, a: Axis) -> String {
        let x = a.letter();
        match self {
            NoiseParameter::White => format!("N_{{{x}}}"),
            NoiseParameter::Instability => format!("\\sigma_{{{x}}}"),
            NoiseParameter::CorrelationTime => format!("\\tau_{{{x}}}"),
            NoiseParameter::Walk => format!("K_{{{x}}}"),
            NoiseParameter::Decay => format!("{{e^{{-T/\\tau_{{{x}}}}}}}"),
            NoiseParameter::Lorentz => {
                format!("\\left(\\frac{{1}}{{1+\\omega^{{2}}\\tau_{{{x}}}^{{2}}}}\\right)")
            }
        }
    }
}
