//! The model's numbers for the numeric proof: the errors of (4), the
//! angle error, the rate and the acceleration, as plain numbers in the
//! working type (`f64` or
//! [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble)).
//!
//! ```
//! use rotmod::algebra::symbol::{Axis, Var};
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! let mut p = Parameters::<f64>::zero(0.63);
//! p.bias[2] = 0.01;
//! assert_eq!(p.value(&Source::Bias.at(Axis::Z)), Some(0.01));
//! assert_eq!(p.value(&Var::Time), None); // T is the caller's
//! ```

use crate::algebra::symbol::Var;
use crate::model::scenario::Scenario;
use crate::model::sources::Source;
use crate::model::symbols::{ANGLE_ERROR, MEASURED_ACCELERATION, is_kind};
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

    /// A scenario's numbers: its errors, angle error, acceleration and
    /// rate (0 for a schedule, whose orientation is the caller's). The one
    /// copy of a scenario's families into these fields, which the
    /// simulation and the schedule quadrature both read.
    pub fn of_scenario(scenario: &Scenario) -> Parameters<R> {
        let mut p = Parameters::zero(scenario.rate().unwrap_or(0.0));
        let number = |x: f64| R::from_f64(x);
        p.bias = scenario.error(Source::Bias).diagonal().map(number).into();
        p.scale = (scenario.error(Source::ScaleFactor).diagonal())
            .map(number)
            .into();
        let n = scenario.error(Source::NonOrthogonality);
        p.nonorthogonality = std::array::from_fn(|i| std::array::from_fn(|j| number(n[(i, j)])));
        p.angle_error = number(scenario.angle_error);
        p.acceleration = scenario.acceleration.map(number).into();
        p
    }

    /// The value of a model variable, for the closed forms (T excluded).
    pub fn value(&self, v: &Var) -> Option<R> {
        Some(match v {
            Var::Symbol(s) => {
                let (i, j) = s.pair();
                match Source::of(v) {
                    Some(Source::Bias) => self.bias[i.index()],
                    Some(Source::ScaleFactor) => self.scale[i.index()],
                    Some(Source::NonOrthogonality) => self.nonorthogonality[i.index()][j.index()],
                    // The gyros' values are the proof's `GyroErrors`, not these.
                    Some(Source::GyroBias | Source::GyroScale | Source::GyroNonOrthogonality) => {
                        return None;
                    }
                    None if is_kind(v, &ANGLE_ERROR) => self.angle_error,
                    None if is_kind(v, &MEASURED_ACCELERATION) => self.acceleration[i.index()],
                    // The noise parameters are the noise forms'.
                    None => return None,
                }
            }
            Var::Rate => self.rate,
            Var::Pi => R::tau() * R::from_f64(0.5),
            Var::Time | Var::Unknown(_) => return None,
        })
    }
}
