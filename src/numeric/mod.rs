//! Layer 3, numbers: the number types (`real`: double-double and the
//! traits over it), stable evaluation of the closed forms (`forms`), the
//! numeric proof (`proof`: quadrature and cross-check), the simulation
//! (`simulate`), the noise covariance (`noise`) and the statistics a
//! Monte-Carlo is judged by (`stats`).
//!
//! The numeric proof (`proof`, `simulate`) is independent of the symbolic
//! engine: its own matrices of numbers, no `Expr` or `Signal`.
//! Builds on [`algebra`](crate::algebra) and [`model`](crate::model).

pub mod evaluation;
pub mod forms;
pub mod gyro_evaluation;
pub mod navigation;
pub mod noise;
pub mod proof;
pub mod readable;
pub mod real;
pub mod simulate;
pub mod stats;
pub mod warnings;
