//! The physical dimension of an expression: every term must share one
//! (a claim that adds m/s to m is wrong before it is compared).
//!
//! ```
//! use rotmod::algebra::expr::Expr;
//! let e: Expr = "D0x*T + a_x".parse().unwrap();
//! assert!(e.dimension().is_err());
//! ```

use crate::algebra::expr::{Expr, Monomial};
use crate::algebra::rational::Rational;
use crate::algebra::symbol::Dimension;

/// An expression whose terms do not share one physical dimension.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "dimension mismatch: term `{first}` is {first_dimension} but term `{second}` is {second_dimension}"
)]
pub struct DimensionError {
    /// The first term, as text.
    pub first: String,
    /// Its dimension.
    pub first_dimension: Dimension,
    /// A later term of another dimension, as text.
    pub second: String,
    /// Its dimension.
    pub second_dimension: Dimension,
}

impl Expr {
    /// The physical dimension shared by every term; `Ok(None)` for 0.
    pub fn dimension(&self) -> Result<Option<Dimension>, DimensionError> {
        let mut first: Option<(&Monomial, &Rational, Dimension)> = None;
        for (m, c) in self.terms() {
            let d = m.dimension();
            match first {
                None => first = Some((m, c, d)),
                Some((fm, fc, fd)) if fd != d => {
                    return Err(DimensionError {
                        first: Expr::term(fc.clone(), fm.clone()).to_string(),
                        first_dimension: fd,
                        second: Expr::term(c.clone(), m.clone()).to_string(),
                        second_dimension: d,
                    });
                }
                Some(_) => {}
            }
        }
        Ok(first.map(|(_, _, d)| d))
    }
}
