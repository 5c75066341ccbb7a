//! Layer 2, the model: signals in time ([`Signal`](signal::Signal)), the
//! frames and matrices of eqs. (4), (12)-(17), the variants and conventions,
//! the exact derivation of ΔV and ΔS, and scenarios (the numbers of a run).
//!
//! Builds on [`algebra`](crate::algebra) only.

pub mod derivation;
pub mod frames;
pub mod gyro;
pub mod navigation;
pub mod navigation_forms;
pub mod noise;
pub mod propagation;
pub mod scenario;
pub mod schedule;
pub mod schuler;
pub mod signal;
pub mod sources;
pub mod symbols;
mod transforms;
