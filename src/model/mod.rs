//! Layer 2, the model: signals in time ([`Signal`](signal::Signal)), the
//! frames and matrices of eqs. (4), (12)-(17), the variants and conventions,
//! the exact derivation of ΔV and ΔS, and scenarios (the numbers of a run).
//!
//! Builds on [`algebra`](crate::algebra) only.

pub(crate) mod derivation;
pub(crate) mod frames;
pub(crate) mod noise;
pub(crate) mod noise_derivation;
pub(crate) mod noise_gauss_markov;
pub(crate) mod propagation;
pub(crate) mod scenario;
mod scenario_file;
pub(crate) mod schedule;
pub(crate) mod schedule_derivation;
pub(crate) mod schedule_exact;
pub(crate) mod schedule_shapes;
pub(crate) mod schemes;
pub(crate) mod signal;
pub(crate) mod sources;
mod transforms;
