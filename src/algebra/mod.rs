//! Layer 1, the exact algebra: symbols ([`Var`](symbol::Var)), canonical
//! expressions ([`Expr`](expr::Expr)) over big rationals and trigonometric
//! atoms, their arithmetic, parser, text and LaTeX forms, and Taylor series.
//!
//! Knows nothing of the model: no rotation, no error source, no time
//! variable beyond what a symbol names. Imports nothing from the layers above.

pub mod cyclotomic;
pub mod dimension;
pub mod display;
pub mod expr;
pub mod latex;
pub mod limits;
pub(crate) mod ops;
pub mod parse;
pub(crate) mod parse_trig;
pub(crate) mod pi_field;
pub mod rational;
pub(crate) mod series;
pub mod symbol;
pub mod trig;
