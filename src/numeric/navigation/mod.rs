//! The navigation loop's errors in closed form (issue 19): F from the
//! model's description, each segment's forcing as a few harmonics, the
//! segment's map as the exponential of the augmented system, cycles
//! composed and raised to a power; the noise's covariance by the same walk.

pub mod covariance;
pub mod exponential;
pub mod forced_exponential;
pub mod forcing;
pub mod harmonic_covariance;
pub mod maxima;
pub mod noise_input;
pub mod run;
pub mod segment;
pub mod system;
