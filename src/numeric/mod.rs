//! Layer 3, numbers: stable evaluation of the closed forms, double-double
//! arithmetic, and the numeric proof (quadrature, cross-check, simulation).
//!
//! The numeric proof (`quadrature`, `simulate`, and for rotation schedules
//! `schedule_orientation`, `schedule_quadrature`, `schedule_simulate`) is
//! independent of the symbolic engine: its own matrices of numbers, no
//! `Expr` or `Signal`.
//! Builds on [`algebra`](crate::algebra) and [`model`](crate::model).

pub(crate) mod forms;
pub(crate) mod noise;
pub(crate) mod proof;
pub(crate) mod real;
pub(crate) mod simulate;
pub(crate) mod stats;
