//! Layer 1, the exact algebra: symbols ([`Var`](symbol::Var)), canonical
//! expressions ([`Expr`](expr::Expr)) over big rationals and trigonometric
//! atoms, their arithmetic, parser, text and LaTeX forms, and Taylor series.
//!
//! Knows nothing of the model: no rotation, no error source, no time
//! variable beyond what a symbol names. Imports nothing from the layers above.

pub(crate) mod cyclotomic;
pub(crate) mod dimension;
pub(crate) mod display;
pub(crate) mod expr;
pub(crate) mod latex;
pub(crate) mod limits;
pub(crate) mod ops;
pub(crate) mod parse;
pub(crate) mod parse_trig;
pub(crate) mod pi_field;
pub(crate) mod rational;
pub(crate) mod series;
pub(crate) mod symbol;
pub(crate) mod trig;
