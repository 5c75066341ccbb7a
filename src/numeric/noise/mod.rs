//! The closed-form covariance of (ΔV, ΔS) under sensor noise: each noise
//! process as a linear system, its exact transition over a segment, and
//! their composition over a run.

pub mod covariance;
pub mod error;
pub(crate) mod gain;
pub(crate) mod process;
pub(crate) mod propagation;
pub(crate) mod segment;
