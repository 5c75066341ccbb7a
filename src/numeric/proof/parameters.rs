//! The model's numbers for the numeric proof: the errors of (4), the
//! angle error, the rate and the acceleration, as plain numbers in the
//! working type (`f64` or
//! [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble)).
//!
//! ```
//! use rotmod::{Parameters, Var, Axis};
//! let mut p = Parameters::<f64>::zero(0.63);
//! p.bias[2] = 0.01;
//! assert_eq!(p.value(&Var::Bias(Axis::Z)), Some(0.01));
//! assert_eq!(p.value(&Var::Time), None); // T is the caller's
//! ```

use crate::algebra::symbol::Var;
use crate::numeric::real::scalar::Number;

/// The model's numbers: errors (4), angle error, rate, acceleration.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters<R> {
    /// Δ0x, Δ0y, Δ0z, m/s².
    pub bias: [R; 3],
    /// Δ1x, Δ1y, Δ1z, dimensionless.
    pub scale: [R; 3],
    /// α_ij at (i, j), rad; the diagonal is ignored.
    pub nonorthogonality: [[R; 3]; 3],
    /// Δφ, rad.
    pub angle_error: R,
    /// ω, rad/s.
    pub rate: R,
    /// A_P, the measured acceleration in the instrument frame, m/s².
    pub acceleration: [R; 3],
}

impl<R: Number> Parameters<R> {
    /// All errors zero, at the given rate.
    pub fn zero(rate: f64) -> Parameters<R> {
        let z = R::zero();
        Parameters {
            bias: [z; 3],
            scale: [z; 3],
            nonorthogonality: [[z; 3]; 3],
            angle_error: z,
            rate: R::from_f64(rate),
            acceleration: [z; 3],
        }
    }

    /// The value of a model variable, for the closed forms (T excluded).
    pub fn value(&self, v: &Var) -> Option<R> {
        Some(match v {
            Var::Bias(a) => self.bias[a.index()],
            Var::Scale(a) => self.scale[a.index()],
            Var::NonOrthogonality(i, j) => self.nonorthogonality[i.index()][j.index()],
            Var::AngleError => self.angle_error,
            Var::Acceleration(a) => self.acceleration[a.index()],
            Var::Rate => self.rate,
            Var::Pi => R::tau() * R::from_f64(0.5),
            Var::Time | Var::Noise(..) | Var::Unknown(_) => return None,
            // The gyros' values are the proof's `GyroErrors`, not these.
            Var::GyroBias(_) | Var::GyroScale(_) | Var::GyroNonOrthogonality(..) => return None,
        })
    }
}
