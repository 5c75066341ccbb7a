//! The noise parameters as symbols (the scenario's `[noise]`), declared
//! once: their names, LaTeX and dimensions, per axis of the block.
//!
//! The ASCII names, as claims write them: `N_x` (white noise, the root of
//! its two-sided density N² = (VRW/60)², m/s/√s), `sigma_x` (steady-state σ
//! of the Gauss–Markov bias, m/s²), `tau_x` (its correlation time, s), `K_x`
//! (the bias random walk, Var b(t) = K²t, m/s^(5/2)) and `E_x`, which
//! stands for e^{−T/τ_x} in the hand-derived Gauss–Markov forms (the
//! algebra has no exponential atom: `E_x` is not differentiated or
//! integrated, only evaluated), and `L_x`, which stands for
//! 1/(1 + ω²τ_x²) in the Gauss–Markov forms under rotation (the algebra
//! has no polynomial denominator; likewise only evaluated, and the relation
//! L_x·(1 + ω²τ_x²) = 1 is applied by the forms' canonical reduction,
//! not by the algebra).
//!
//! ```
//! use rotmod::algebra::symbol::{Axis, Var};
//! use rotmod::model::noise::parameter::NoiseParameter;
//! let n = NoiseParameter::White.var(Axis::X);
//! assert_eq!(n.to_string(), "N_x");
//! assert_eq!(n.dimension().to_string(), "m s^(-3/2)");
//! let tau: Var = rotmod::model::symbols::var_named("tau_z").unwrap();
//! assert_eq!(NoiseParameter::of(&tau), Some((NoiseParameter::CorrelationTime, Axis::Z)));
//! ```

use crate::algebra::symbol::{Axis, Dimension, Index, SymbolKind, Var};

/// Which noise parameter a symbol is, per axis of the block.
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

/// Their symbols, in the order of [`NoiseParameter::ALL`]; they come after
/// the accelerometer's symbols in the canonical order (orders 5 to 10).
const KINDS: [SymbolKind; 6] = [
    noise_kind(5, "N_#", "N_{#}", Dimension::new(1, -2).with_half_second()),
    noise_kind(6, "sigma_#", "\\sigma_{#}", Dimension::ACCELERATION),
    noise_kind(7, "tau_#", "\\tau_{#}", Dimension::new(0, 1)),
    noise_kind(8, "K_#", "K_{#}", Dimension::new(1, -3).with_half_second()),
    noise_kind(9, "E_#", "{e^{-T/\\tau_{#}}}", Dimension::NONE),
    noise_kind(
        10,
        "L_#",
        "\\left(\\frac{1}{1+\\omega^{2}\\tau_{#}^{2}}\\right)",
        Dimension::NONE,
    ),
];

const fn noise_kind(
    order: u16,
    text: &'static str,
    latex: &'static str,
    dimension: Dimension,
) -> SymbolKind {
    SymbolKind {
        order,
        text,
        latex,
        dimension,
        angle: false,
    }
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

    /// Its kind of symbol.
    pub fn kind(self) -> &'static SymbolKind {
        const K: &[SymbolKind; 6] = &KINDS;
        &K[self as usize]
    }

    /// The ASCII name before `_axis`: `N`, `sigma`, `tau`, `K`, `E`, `L`.
    pub fn name(self) -> &'static str {
        self.kind().text.trim_end_matches("_#")
    }

    /// Physical dimension.
    pub fn dimension(self) -> Dimension {
        self.kind().dimension
    }

    /// Its symbol for `axis`: `N_x`.
    pub fn var(self, axis: Axis) -> Var {
        let symbol = self.kind().at(Index::One(axis));
        Var::Symbol(symbol.expect("a noise parameter has one axis"))
    }

    /// The parameter and axis of a noise symbol.
    pub fn of(v: &Var) -> Option<(NoiseParameter, Axis)> {
        let s = v.symbol()?;
        let p = NoiseParameter::ALL
            .into_iter()
            .find(|p| *p.kind() == *s.kind)?;
        Some((p, s.axis()))
    }

    /// Every noise kind of symbol, for the vocabulary.
    pub fn kinds() -> impl Iterator<Item = &'static SymbolKind> {
        NoiseParameter::ALL.into_iter().map(NoiseParameter::kind)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_dimensions_have_half_seconds() {
        assert_eq!(NoiseParameter::White.dimension().to_string(), "m s^(-3/2)");
        assert_eq!(NoiseParameter::Walk.dimension().to_string(), "m s^(-5/2)");
    }

    #[test]
    fn every_parameter_reads_back_from_its_symbol() {
        for p in NoiseParameter::ALL {
            for a in Axis::ALL {
                assert_eq!(NoiseParameter::of(&p.var(a)), Some((p, a)));
            }
        }
        assert_eq!(NoiseParameter::of(&Var::Time), None);
    }
}
