//! Layer 2, the model: signals in time ([`Signal`](signal::Signal)), the
//! frames and matrices of eqs. (4), (12)-(17), the variants and conventions,
//! the exact derivation of ΔV and ΔS, and scenarios (the numbers of a run).
//!
//! Builds on [`algebra`](crate::algebra) only.

pub(crate) mod derivation;
pub(crate) mod frames;
pub(crate) mod gyro;
pub(crate) mod noise;
pub(crate) mod propagation;
pub(crate) mod scenario;
pub(crate) mod schedule;
pub(crate) mod signal;
pub(crate) mod sources;
pub(crate) mod symbols;
mod transforms;
