//! # rotmod
//!
//! Executable proof of the error model of an inertial navigation system
//! whose accelerometer block rotates about the vertical axis
//! (auto-compensation of accelerometer errors).
//!
//! The crate derives, exactly, the velocity and position errors of eqs.
//! (7)-(8) and (18)-(26) from the model (4), (12)-(17): symbols
//! ([`Var`]) → exact expressions ([`Expr`]) → signals in time ([`Signal`])
//! → the model's matrices ([`model`]) → the derivation ([`derive()`]) →
//! scenarios and numbers ([`scenario`], [`evaluate`]).
//!
//! ```
//! use rotmod::{derive, Variant};
//! let d = derive(Variant::default());
//! // Over whole periods the y channel (the rotation axis) is not modulated.
//! assert_eq!(d.velocity_matrices().multiplicative[(1, 1)].to_string(), "D1y*T");
//! ```

// Private modules, one concept each; the public API is the `pub use` below.
pub mod check;
mod claim;
pub mod dd;
mod derivation;
pub(crate) mod display;
pub mod evaluate;
mod expr;
pub mod figures;
mod latex;
pub mod model;
pub mod numeric;
mod ops;
mod paper;
mod parse;
pub mod quadrature;
pub mod render;
pub mod report;
pub mod reproduce;
pub mod scenario;
mod series;
mod signal;
pub mod simulate;
mod symbol;
pub mod table2;
mod verdict;

pub use claim::{Assumptions, ClaimError, ClaimLine, Part, Target};
pub use derivation::{Derivation, ErrorMatrices, derive, static_errors};
pub use display::{Collected, Group};
pub use expr::{DimensionError, Expr, Func, Monomial, Rational, Trig, rational};
pub use latex::Latex;
pub use model::{AngleTreatment, Convention, Model, Periods, Variant};
pub use paper::{Finding, PaperClaim, paper_claims, verify_paper};
pub use parse::ParseError;
pub use signal::Signal;
pub use symbol::{Angle, Axis, Dimension, Source, Var};
pub use verdict::{Alternative, Verdict, verdict};
