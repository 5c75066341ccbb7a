//! # rotmod
//!
//! Executable proof of the error model of an inertial navigation system
//! whose accelerometer block rotates about the vertical axis
//! (auto-compensation of accelerometer errors).
//!
//! The crate derives, exactly, the velocity and position errors of eqs.
//! (7)-(8) and (18)-(26) from the model (4), (12)-(17): symbols
//! ([`algebra::symbol::Var`]) → exact expressions ([`algebra::expr::Expr`])
//! → signals in time ([`model::signal::Signal`]) → the model's matrices
//! ([`Variant`], [`model::sources::block_error`]) → the derivation
//! ([`derive()`]) → scenarios and numbers ([`Scenario`],
//! [`numeric::forms::evaluate::ClosedForms`]), and what `rotmod eval`
//! reports, in one call ([`evaluate()`]).
//!
//! ```
//! use rotmod::{derive, Variant};
//! let d = derive(Variant::default());
//! // Over whole periods the y channel (the rotation axis) is not modulated.
//! assert_eq!(d.velocity_matrices().multiplicative[(1, 1)].to_string(), "D1y*T");
//! ```
//!
//! ## Where things are
//!
//! The root holds the few types a user starts from: [`Scenario`] (with its
//! [`Platform`] and [`ScenarioError`]), [`evaluate()`] with its [`Options`],
//! [`Evaluation`] and [`EvaluationError`], and [`derive()`] with its
//! [`Variant`] and [`Derivation`]. Everything else is reached through the
//! five layer modules, by the path of the file that defines it, for example
//! `rotmod::algebra::expr::Expr`, `rotmod::model::signal::Signal`,
//! `rotmod::numeric::simulate::simulate`, `rotmod::paper::claims::verify_paper`
//! and `rotmod::output::format::render::json`:
//!
//! - [`algebra`]: the exact algebra (rationals, symbols, expressions, trig, LaTeX, parsing);
//! - [`model`]: the model (frames, sources, signals, derivation, scenarios, schedules, noise);
//! - [`numeric`]: numbers and the numeric proof (closed forms, maxima, quadrature, simulation);
//! - [`paper`]: the paper's claims, their verdicts and Table 2;
//! - [`output`]: text, LaTeX, JSON, figures and the reports of `rotmod reproduce`.

#![warn(missing_docs)] // the public API is what a user reads: every item says what it is

// The module tree is the architecture: five layers, each importing only
// from the layers before it (checked by tests/layers.rs). An item has one
// public path, the file that defines it; lib.rs alone re-exports, and only
// the root types below.
pub mod algebra;
pub mod model;
pub mod numeric;
pub mod output;
pub mod paper;

pub use model::derivation::{Derivation, derive};
pub use model::frames::Variant;
pub use model::scenario::{Scenario, ScenarioError};
pub use model::schedule::Platform;
pub use numeric::evaluation::{Evaluation, EvaluationError, Options, evaluate};
