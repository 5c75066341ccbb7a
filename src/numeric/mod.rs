//! Layer 3, numbers: stable evaluation of the closed forms, double-double
//! arithmetic, and the numeric proof (quadrature, cross-check, simulation).
//!
//! The numeric proof (`quadrature`, `simulate`, and for rotation schedules
//! `schedule_orientation`, `schedule_quadrature`, `schedule_simulate`) is
//! independent of the symbolic engine: its own matrices of numbers, no
//! `Expr` or `Signal`.
//! Builds on [`algebra`](crate::algebra) and [`model`](crate::model).

pub(crate) mod crosscheck;
pub(crate) mod dd;
pub(crate) mod evaluate;
pub(crate) mod maximum;
pub(crate) mod noise_covariance;
pub(crate) mod noise_gain;
pub(crate) mod noise_process;
pub(crate) mod noise_propagation;
pub(crate) mod noise_segment;
pub(crate) mod orientation;
pub(crate) mod quadrature;
pub(crate) mod quadrature_fallback;
pub(crate) mod run_maximum;
pub(crate) mod schedule_eval;
pub(crate) mod schedule_orientation;
pub(crate) mod schedule_quadrature;
pub(crate) mod schedule_simulate;
pub(crate) mod shape_forms;
pub(crate) mod simulate;
pub(crate) mod small_rational;
pub(crate) mod sources;
