//! The noise of the paper's accelerometers, from the STIM300 datasheet
//! (Safran Sensing Technologies, TS1524 rev. 9), in one place.
//!
//! - Velocity random walk 0.06 m/s/√h: the datasheet's figure for the
//!   10 g accelerometers. The paper does not say which range its STIM300
//!   has; the other ranges' figures lie within 0.06-0.07 m/s/√h. The σ of
//!   the white part scales linearly with it, so 0.07 would give 7/6 of it.
//! - Bias instability 0.05 mg = 0.05·10⁻³·9.80665 m/s², taken as the
//!   steady-state σ of a first-order Gauss–Markov bias. The paper gives no
//!   correlation time, so rotmod shows two, [`CORRELATION_TIMES`]: 600 s
//!   and 3600 s.
//! - No bias random walk: the datasheet gives none.
//!
//! ```
//! use rotmod::paper::stim300_noise::stim300_noise;
//! use rotmod::paper::stim300_noise;
//! let noise = stim300_noise(stim300_noise::CORRELATION_TIMES[0]);
//! assert_eq!(noise.velocity_random_walk.x, 0.06);
//! assert_eq!(noise.correlation_time.z, 600.0);
//! ```

use nalgebra::Vector3;

use crate::model::noise::Noise;

/// Velocity random walk of the STIM300's 10 g accelerometers, m/s/√h.
pub const VELOCITY_RANDOM_WALK: f64 = 0.06;

/// Standard gravity, m/s², to turn the datasheet's mg into m/s².
const STANDARD_GRAVITY: f64 = 9.80665;

/// Bias instability, 0.05 mg, in m/s²: the Gauss–Markov bias's σ.
pub const BIAS_INSTABILITY: f64 = 0.05e-3 * STANDARD_GRAVITY;

/// The correlation times shown, s: the paper gives none.
pub const CORRELATION_TIMES: [f64; 2] = [600.0, 3600.0];

/// The seed of the Monte-Carlo of the datasheet noise (run k: seed + k).
pub const SEED: u64 = 1;

/// The datasheet noise on every axis, with the Gauss–Markov bias of
/// correlation time `tau` s, no bias random walk, seed [`SEED`].
pub fn stim300_noise(tau: f64) -> Noise {
    Noise {
        velocity_random_walk: Vector3::repeat(VELOCITY_RANDOM_WALK),
        bias_instability: Vector3::repeat(BIAS_INSTABILITY),
        correlation_time: Vector3::repeat(tau),
        bias_random_walk: Vector3::zeros(),
        seed: SEED,
    }
}
