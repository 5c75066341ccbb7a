//! The numbers the numeric side computes in: `f64` and the double-double
//! [`DoubleDouble`](dd::DoubleDouble), the traits the evaluation and the
//! proof are generic over, and the small exact rationals of the series
//! coefficients.

pub mod dd;
pub mod float;
pub mod scalar;
pub(crate) mod small_rational;
