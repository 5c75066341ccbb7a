//! Why a claim line cannot be read, with the column of a formula's error in
//! the whole line; in a file of its own because the claim's parts (its
//! [`Assumptions`](crate::paper::claim::assumptions::Assumptions)) fail with
//! it as the claim does.

use crate::algebra::dimension::DimensionError;
use crate::algebra::parse::ParseError;
use crate::algebra::symbol::Dimension;

/// A claim line that cannot be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ClaimError {
    /// Not of the form `target [@ assumptions] = formula`.
    #[error("`{0}` is not a claim: expected `target [@ assumptions] = formula`")]
    Shape(String),
    /// A target the syntax does not know.
    #[error("unknown target `{0}`")]
    Target(String),
    /// An assumption word the syntax does not know.
    #[error(
        "unknown assumption `{0}` (expected whole, any, exact, first-order, paper, complete, ideal, isotropic)"
    )]
    Assumption(String),
    /// The formula, or the integrand of `int(…)`, does not parse; the
    /// error's input and column are those of the whole claim line.
    #[error(transparent)]
    Formula(#[from] ParseError),
    /// The formula adds terms of different dimensions.
    #[error("the printed formula is dimensionally wrong")]
    Dimension(#[source] DimensionError),
    /// The formula's dimension is not the target's.
    #[error("wrong dimension: the formula's terms are in {found} but {target} is in {expected}")]
    WrongDimension {
        /// The target as written.
        target: String,
        /// The formula's dimension.
        found: Dimension,
        /// The target's dimension.
        expected: Dimension,
    },
}

impl ClaimError {
    /// The 1-based column, in characters, of the error in the claim line,
    /// when it has one.
    pub fn column(&self) -> Option<usize> {
        match self {
            ClaimError::Formula(e) => Some(e.column),
            _ => None,
        }
    }

    /// The same error, its column counted in `input`, where the text that
    /// was parsed starts `offset` characters in.
    pub(crate) fn within(self, input: &str, offset: usize) -> ClaimError {
        match self {
            ClaimError::Formula(e) => ClaimError::Formula(e.within(input, offset)),
            other => other,
        }
    }
}
