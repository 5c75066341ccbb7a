//! The exact coefficient type of the algebra, big rationals, in a file of
//! its own because every other file of the algebra builds on it (the
//! trigonometric atoms and the cyclotomic fields as much as [`Expr`]).
//!
//! [`Expr`]: crate::algebra::expr::Expr
//!
//! ```
//! use rotmod::algebra::rational::{Rational, rational};
//! assert_eq!(rational(2, 4), Rational::new(1.into(), 2.into()));
//! ```

use num_bigint::BigInt;
use num_rational::BigRational;

/// The exact coefficient type.
pub type Rational = BigRational;

/// Builds the rational `numer/denom`.
pub fn rational(numer: i64, denom: i64) -> Rational {
    Rational::new(BigInt::from(numer), BigInt::from(denom))
}
