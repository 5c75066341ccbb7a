//! The derivation: ΔV_P(T) = ∫₀ᵀ ΔA_P dt and ΔS_P(T) = ∫₀ᵀ∫₀ᵗ ΔA_P dτ dt,
//! errors starting from zero at t = 0, for every [`Variant`], and the static
//! INS (7)-(8). Results come as [`ErrorMatrices`]: the multiplicative 3×3
//! matrix (coefficient of A_P) and the bias vector, grouped by source, by
//! order in Δφ, or as the paper groups them in (18)-(24) (diagonal K1^P vs
//! off-diagonal K2^P).
//!
//! ```
//! use rotmod::{derive, Variant};
//! use rotmod::model::frames::{AngleTreatment, Periods, Model};
//! let d = derive(Variant::new(Model::Paper, AngleTreatment::FirstOrder, Periods::Whole));
//! // Over whole periods the x velocity bias vanishes (errors start at zero)
//! // and the x position bias grows only linearly in T, as 1/ω.
//! assert_eq!(d.velocity_matrices().bias[0].to_string(), "0");
//! assert_eq!(d.position_matrices().bias[0].to_string(), "-D0x*dphi*T*w^-1 - D0z*T*w^-1");
//! ```

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use nalgebra::{Matrix3, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Dimension};
use crate::model::frames::{self, Periods, Variant};
use crate::model::propagation::{ErrorState, ErrorStateSystem, integrate_signals};
use crate::model::signal::Signal;
use crate::model::sources::Source;
use crate::model::symbols::acceleration;

/// Acceleration, velocity and position errors of one variant, as signals.
#[derive(Clone, Debug, PartialEq)]
pub struct Derivation {
    /// Whole periods or any T, for the values at the end of the run.
    pub periods: Periods,
    /// ΔA_P(t) (17), or ΔA_B for the static INS (4).
    pub acceleration: Vector3<Signal>,
    /// ΔV(t) = ∫₀ᵗ ΔA.
    pub velocity: Vector3<Signal>,
    /// ΔS(t) = ∫₀ᵗ ΔV.
    pub position: Vector3<Signal>,
}

/// Derives the errors of a rotating platform, eqs. (12)-(24).
pub fn derive(variant: Variant) -> Derivation {
    // Claims ask for the same few variants many times: derive each once.
    static CACHE: OnceLock<Mutex<HashMap<Variant, Derivation>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some(d) = cache.lock().expect("cache lock").get(&variant) {
        return d.clone();
    }
    let d = derive_uncached(variant);
    cache.lock().expect("cache lock").insert(variant, d.clone());
    d
}

fn derive_uncached(variant: Variant) -> Derivation {
    let acceleration = frames::acceleration_error(variant);
    if variant.convention.indefinite_integrals {
        return solve(variant.periods, acceleration, Signal::antiderivative);
    }
    from_acceleration(variant.periods, acceleration)
}

/// The static INS, eqs. (5)-(8): no rotation, so C = C̃ = I.
pub fn static_errors() -> Derivation {
    from_acceleration(Periods::Any, frames::static_acceleration_error())
}

fn from_acceleration(periods: Periods, acceleration: Vector3<Signal>) -> Derivation {
    solve(periods, acceleration, Signal::integral)
}

/// ΔV and ΔS from ΔA_P, by the error-state system's symbolic solver.
fn solve(
    periods: Periods,
    acceleration: Vector3<Signal>,
    integral: impl Fn(&Signal) -> Signal,
) -> Derivation {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let states = integrate_signals(&system, &acceleration, integral)
        .expect("the accelerometer system is nilpotent");
    let state = |s: ErrorState| states[system.index(s)].clone();
    Derivation {
        periods,
        velocity: state(ErrorState::Velocity),
        position: state(ErrorState::Position),
        acceleration,
    }
}

/// A derived quantity that fails a derivative or dimension check.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CheckError {
    /// The derivative of ΔS or ΔV is not ΔV or ΔA.
    #[error("d/d{variable} of {quantity} {axis} differs from {expected} by `{difference}`")]
    Derivative {
        /// The differentiated quantity, `dS` or `dV`.
        quantity: &'static str,
        /// What its derivative should be, `dV` or `dA`.
        expected: &'static str,
        /// `t` for the signal in time, `T` for the value at a general T.
        variable: char,
        /// The axis of the entry, `x`, `y` or `z`.
        axis: char,
        /// Derivative minus expected, as printed.
        difference: String,
    },
    /// ΔS or ΔV is not zero at t = 0.
    #[error("{quantity} {axis} does not start from zero: at t = 0 it is `{value}`")]
    Start {
        /// The quantity, `dS` or `dV`.
        quantity: &'static str,
        /// The axis of the entry, `x`, `y` or `z`.
        axis: char,
        /// Its value at t = 0, as printed.
        value: String,
    },
    /// ΔV(T) is not in m/s or ΔS(T) not in m.
    #[error("{quantity} {axis} should be in {expected}: {found}; value `{value}`")]
    Dimension {
        /// The quantity, `dV` or `dS`.
        quantity: &'static str,
        /// The axis of the entry, `x`, `y` or `z`.
        axis: char,
        /// The entry's value at T, as printed.
        value: String,
        /// The dimension found, or why none could be computed.
        found: String,
        /// The dimension required: m/s for ΔV, m for ΔS.
        expected: Dimension,
    },
}

impl Derivation {
    fn at_end(&self, s: &Signal) -> Expr {
        match self.periods {
            Periods::Whole => s.at_whole_periods(),
            Periods::Any => s.at_time(),
        }
    }

    /// ΔV(T) in the instrument frame.
    pub fn velocity_at_end(&self) -> Vector3<Expr> {
        self.velocity.map(|s| self.at_end(&s))
    }

    /// ΔS(T) in the instrument frame.
    pub fn position_at_end(&self) -> Vector3<Expr> {
        self.position.map(|s| self.at_end(&s))
    }

    /// ΔV(T) split as multiplicative matrix and bias, eq. (18).
    pub fn velocity_matrices(&self) -> ErrorMatrices {
        ErrorMatrices::split(&self.velocity_at_end())
    }

    /// ΔS(T) split as multiplicative matrix and bias, eq. (19).
    pub fn position_matrices(&self) -> ErrorMatrices {
        ErrorMatrices::split(&self.position_at_end())
    }

    /// ΔV and ΔS start from zero at t = 0, d/dt ΔS = ΔV and d/dt ΔV = ΔA as signals, and d/dT of the values at
    /// a general T likewise, all exactly. (At whole periods only, T is not a
    /// continuous variable: there d/dT of ΔS(T) is the mean slope, not ΔV(T).)
    pub fn check_derivatives(&self) -> Result<(), CheckError> {
        let pairs = [
            ("dS", "dV", &self.position, &self.velocity),
            ("dV", "dA", &self.velocity, &self.acceleration),
        ];
        for (quantity, expected, integral, integrand) in pairs {
            for axis in Axis::ALL {
                let (f, g) = (&integral[axis.index()], &integrand[axis.index()]);
                let start = f.at_zero();
                if !start.is_empty() {
                    return Err(CheckError::Start {
                        quantity,
                        axis: axis.letter(),
                        value: start.to_string(),
                    });
                }
                let in_time = f.derivative() - g;
                if !in_time.is_empty() {
                    return Err(CheckError::Derivative {
                        quantity,
                        expected,
                        variable: 't',
                        axis: axis.letter(),
                        difference: in_time.to_string(),
                    });
                }
                let at_end = f.at_time().derivative_time() - g.at_time();
                if !at_end.is_empty() {
                    return Err(CheckError::Derivative {
                        quantity,
                        expected,
                        variable: 'T',
                        axis: axis.letter(),
                        difference: at_end.to_string(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Every entry of ΔV(T) is in m/s and of ΔS(T) in m.
    pub fn check_dimensions(&self) -> Result<(), CheckError> {
        let quantities = [
            ("dV", self.velocity_at_end(), Dimension::VELOCITY),
            ("dS", self.position_at_end(), Dimension::LENGTH),
        ];
        for (quantity, values, expected) in quantities {
            for axis in Axis::ALL {
                let value = &values[axis.index()];
                let found = match value.dimension() {
                    Ok(None) => continue,
                    Ok(Some(d)) if d == expected => continue,
                    Ok(Some(d)) => format!("it is in {d}"),
                    Err(e) => e.to_string(),
                };
                return Err(CheckError::Dimension {
                    quantity,
                    axis: axis.letter(),
                    value: value.to_string(),
                    found,
                    expected,
                });
            }
        }
        Ok(())
    }
}

/// An error vector split as `multiplicative · A_P + bias` (18)-(19).
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorMatrices {
    /// Coefficient of a_jP in entry i: the K1^P + K2^P of (18).
    pub multiplicative: Matrix3<Expr>,
    /// The part free of A_P: K0^P of (18).
    pub bias: Vector3<Expr>,
}

impl ErrorMatrices {
    /// Splits `v`, linear in a_x, a_y, a_z, by the power of each.
    ///
    /// # Panics
    /// If a term holds a power of an acceleration other than 1, or two of
    /// them: the model is linear in A_P, so that is a defect of the model.
    pub fn split(v: &Vector3<Expr>) -> ErrorMatrices {
        let accel = |j: usize| acceleration(Axis::ALL[j]);
        let multiplicative = Matrix3::from_fn(|i, j| v[i].coefficient(&accel(j), 1));
        let bias = v.map(|e| e.filter(|m| (0..3).all(|j| m.power(&accel(j)) == 0)));
        let split = ErrorMatrices {
            multiplicative,
            bias,
        };
        assert_eq!(&split.recombine(), v, "error vector not linear in A_P");
        split
    }

    /// `multiplicative · A_P + bias`.
    pub fn recombine(&self) -> Vector3<Expr> {
        &self.multiplicative * frames::acceleration_vector() + &self.bias
    }

    fn map(&self, f: impl Fn(&Expr) -> Expr) -> ErrorMatrices {
        ErrorMatrices {
            multiplicative: self.multiplicative.map(|e| f(&e)),
            bias: self.bias.map(|e| f(&e)),
        }
    }

    /// The terms that come from one error source (scale factor,
    /// non-orthogonality or bias), whatever their order in Δφ.
    pub fn by_source(&self, source: Source) -> ErrorMatrices {
        self.map(|e| e.filter(|m| m.powers().any(|(v, _)| Source::of(v) == Some(source))))
    }

    /// The terms of a given degree in Δφ (first-order variant).
    pub fn by_order(&self, order: i32) -> ErrorMatrices {
        self.map(|e| e.order_in_angle_error(order))
    }

    /// The diagonal of the multiplicative matrix: K1^P (20) or K1^P′ (21).
    pub fn diagonal(&self) -> Matrix3<Expr> {
        Matrix3::from_fn(|i, j| {
            if i == j {
                self.multiplicative[(i, j)].clone()
            } else {
                Expr::zero()
            }
        })
    }

    /// The off-diagonal entries: K2^P (22) or K2^P′ (23).
    pub fn off_diagonal(&self) -> Matrix3<Expr> {
        &self.multiplicative - self.diagonal()
    }
}
