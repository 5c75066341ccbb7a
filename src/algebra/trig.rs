//! Trigonometric atoms `cos(m·x)`, `sin(m·x)` of an [`Angle`](crate::algebra::symbol::Angle)
//! and their product-to-sum rules, which keep {1, cos mx, sin mx} a basis.

use num_bigint::BigInt;
use num_traits::One;

use crate::algebra::rational::{Rational, rational};

/// cos or sin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Func {
    /// The cosine.
    Cos,
    /// The sine.
    Sin,
}

/// A trigonometric atom `func(multiple * angle)` with `multiple ≥ 1`.
///
/// The multiple is a `u64`, never truncated: the parser accepts multiples up
/// to [`MAX_MULTIPLE`](crate::algebra::limits::MAX_MULTIPLE) (2^53, exact in
/// f64), so products of parsed atoms stay far inside the type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Trig {
    /// cos or sin.
    pub func: Func,
    /// The integer multiple m of the angle, m ≥ 1.
    pub multiple: u64,
}

impl Trig {
    /// Normalises `func(multiple·x)` for any integer multiple: the sign it
    /// brings out and the atom (`None` for cos 0 = 1); `None` overall for sin 0.
    ///
    /// **Panics** if |multiple| does not fit in a `u64` (only a product of
    /// atoms with multiples past 2^63 can ask for that).
    pub(crate) fn normalise(func: Func, multiple: i128) -> Option<(i64, Option<Trig>)> {
        let m = u64::try_from(multiple.unsigned_abs())
            .expect("a multiple of a cos/sin atom past u64::MAX");
        match (func, multiple.signum()) {
            (Func::Cos, 0) => Some((1, None)),
            (Func::Sin, 0) => None,
            (Func::Cos, _) => Some((1, Some(Trig { func, multiple: m }))),
            (Func::Sin, s) => Some((if s < 0 { -1 } else { 1 }, Some(Trig { func, multiple: m }))),
        }
    }

    /// Product-to-sum: `a·b` as a list of (coefficient, atom).
    pub(crate) fn product(a: Option<Trig>, b: Option<Trig>) -> Vec<(Rational, Option<Trig>)> {
        let (a, b) = match (a, b) {
            (None, b) => return vec![(Rational::one(), b)],
            (a, None) => return vec![(Rational::one(), a)],
            (Some(a), Some(b)) => (a, b),
        };
        let (p, q) = (i128::from(a.multiple), i128::from(b.multiple));
        let half = rational(1, 2);
        // (func, multiple, sign) of each of the two product-to-sum terms.
        let parts = match (a.func, b.func) {
            (Func::Cos, Func::Cos) => [(Func::Cos, p - q, 1), (Func::Cos, p + q, 1)],
            (Func::Sin, Func::Sin) => [(Func::Cos, p - q, 1), (Func::Cos, p + q, -1)],
            (Func::Sin, Func::Cos) => [(Func::Sin, p + q, 1), (Func::Sin, p - q, 1)],
            (Func::Cos, Func::Sin) => [(Func::Sin, p + q, 1), (Func::Sin, p - q, -1)],
        };
        parts
            .into_iter()
            .filter_map(|(func, m, sign)| {
                let (s, atom) = Trig::normalise(func, m)?;
                Some((&half * Rational::from_integer(BigInt::from(sign * s)), atom))
            })
            .collect()
    }
}
