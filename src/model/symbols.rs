//! The model's vocabulary: every kind of symbol the model declares, in
//! one list read by the claim parser (`Expr`'s `FromStr`) and by the
//! SymPy export. The error sources' kinds are in their families
//! ([`FAMILIES`]), the noise parameters' in [`NoiseParameter`]; the two
//! that are neither, the angle-sensor error Δφ and the measured
//! acceleration a_iP, are declared here.
//!
//! ```
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::algebra::expr::Expr;
//! use rotmod::model::symbols::{acceleration, angle_error, var_named};
//! assert_eq!(var_named("a_y"), Some(acceleration(Axis::Y)));
//! assert_eq!(var_named("dphi"), Some(angle_error()));
//! assert_eq!(var_named("D0q"), None);
//! let e: Expr = "D0x*T + a_x*D1x*T".parse().unwrap();
//! assert_eq!(e.to_string(), "D0x*T + D1x*a_x*T");
//! ```

use std::str::FromStr;

use crate::algebra::expr::Expr;
use crate::algebra::parse::{ParseError, parse_with};
use crate::algebra::symbol::{Angle, Axis, Dimension, Index, SymbolKind, Var};
use crate::model::noise::parameter::NoiseParameter;
use crate::model::sources::FAMILIES;

/// Δφ, error of the platform angle sensor, rad: an argument of cos and sin
/// in the exact model (eq. (14)).
pub const ANGLE_ERROR: SymbolKind = SymbolKind {
    order: 3,
    text: "dphi",
    latex: "\\Delta\\varphi",
    dimension: Dimension::NONE,
    angle: true,
};

/// a_iP, measured acceleration in the instrument frame, m/s².
pub const MEASURED_ACCELERATION: SymbolKind = SymbolKind {
    order: 4,
    text: "a_#",
    latex: "a_{#P}",
    dimension: Dimension::ACCELERATION,
    angle: false,
};

/// The symbol Δφ.
pub fn angle_error() -> Var {
    const K: &SymbolKind = &ANGLE_ERROR;
    Var::Symbol(K.at(Index::None).expect("dphi is a scalar"))
}

/// Δφ as the argument of cos and sin (the exact model, eq. (14)).
pub fn angle_error_argument() -> Angle {
    const K: &SymbolKind = &ANGLE_ERROR;
    Angle::Symbol(K.at(Index::None).expect("dphi is a scalar"))
}

/// The symbol a_iP of `axis`.
pub fn acceleration(axis: Axis) -> Var {
    const K: &SymbolKind = &MEASURED_ACCELERATION;
    Var::Symbol(K.at(Index::One(axis)).expect("a_i has one axis"))
}

/// True when `v` is a symbol of kind `kind`.
pub fn is_kind(v: &Var, kind: &SymbolKind) -> bool {
    v.symbol().is_some_and(|s| *s.kind == *kind)
}

/// Every kind of symbol the model declares: the source families', Δφ,
/// a_iP, the noise parameters' and the Schuler loop's resonance factors.
pub fn vocabulary() -> Vec<&'static SymbolKind> {
    const ANGLE: &SymbolKind = &ANGLE_ERROR;
    const FORCE: &SymbolKind = &MEASURED_ACCELERATION;
    let mut kinds: Vec<&'static SymbolKind> = FAMILIES.iter().map(|f| f.symbols).collect();
    kinds.extend([ANGLE, FORCE]);
    kinds.extend(NoiseParameter::kinds());
    kinds.extend(crate::model::schuler::resonance_kinds());
    kinds
}

/// The variable `name` spells (`D0x`, `alpha_xz`, `dphi`, `a_y`, `N_x`,
/// `w`, `T`, `pi`), if any.
pub fn var_named(name: &str) -> Option<Var> {
    Var::algebraic(name).or_else(|| {
        vocabulary().into_iter().find_map(|kind| {
            let index = kind.index_of(name)?;
            kind.at(index).map(Var::Symbol)
        })
    })
}

/// The parser of the ASCII syntax (`src/algebra/parse.rs`) with the
/// model's vocabulary: the names a claim may use are the declared ones.
impl FromStr for Expr {
    type Err = ParseError;

    fn from_str(s: &str) -> Result<Expr, ParseError> {
        parse_with(s, &vocabulary())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_has_its_own_order_and_name() {
        let kinds = vocabulary();
        for (n, a) in kinds.iter().enumerate() {
            for b in &kinds[n + 1..] {
                assert_ne!(a.order, b.order, "{} and {}", a.text, b.text);
                assert_ne!(a.text, b.text);
            }
        }
    }

    #[test]
    fn names_round_trip() {
        for kind in vocabulary() {
            let index = match kind.arity() {
                0 => Index::None,
                1 => Index::One(Axis::Z),
                _ => Index::Pair(Axis::Z, Axis::X),
            };
            let v = Var::Symbol(kind.at(index).unwrap());
            assert_eq!(var_named(&v.to_string()), Some(v));
        }
    }

    #[test]
    fn rejects_bad_names() {
        for bad in [
            "D0q", "alpha_xx", "alpha_x", "D2x", "a_", "omega", "t", "N_q", "Nx", "sigma_",
            "tau_xy", "K", "E_",
        ] {
            assert_eq!(var_named(bad), None, "{bad}");
        }
    }
}
