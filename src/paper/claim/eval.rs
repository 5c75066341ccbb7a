//! What a claim's target is worth: the engine's derivation of it, and its
//! physical dimension. The syntax lives in [`claim`](super).

use nalgebra::Vector3;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Angle, Axis, Dimension, Var};
use crate::model::derivation::{Derivation, ErrorMatrices, derive, static_errors};
use crate::model::frames::{self, AngleTreatment, Convention, Periods, Variant};
use crate::model::noise::derivation::{NoiseDerivationError, derive_noise};
use crate::model::noise::parameter::NoiseParameter;
use crate::model::schedule::Platform;
use crate::model::schedule::derivation::derive_schedule;
use crate::model::schedule::schemes::{EXAMPLE_SCHEMES, SHIPPED_SCHEMES, shipped_scheme};
use crate::model::signal::Signal;
use crate::model::sources;
use crate::model::symbols::angle_error;
use crate::paper::claim::error::ClaimError;
use crate::paper::claim::{ClaimLine, Part, Quantity, Source, Target, Transform, VectorKind};

/// The highest power of T in a term of an integrand that also holds
/// cos/sin(m*w*T): integration by parts makes k + 1 terms of `T^k·cos`, and
/// `int2` about k²/2, so a larger k would run for minutes.
pub const MAX_INTEGRAND_DEGREE: i32 = 100;

/// A claim target the engine cannot derive.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DeriveError {
    /// An integrand with a negative power of T.
    #[error(
        "`{integrand}` is not integrable in closed form: its term `{term}` has a negative power of T (rotmod integrates T^k*cos/sin(m*w*T), k >= 0)"
    )]
    NotIntegrable {
        /// The integrand.
        integrand: Expr,
        /// Its first term with a negative power of T.
        term: Expr,
    },
    /// A `cycle(NAME)` that names no shipped scheme, or one rotmod cannot
    /// derive exactly.
    #[error("cycle({scheme}): {reason}")]
    Scheme {
        /// The name given.
        scheme: String,
        /// Why not.
        reason: String,
    },
    /// A noise covariance with no symbolic form.
    #[error(transparent)]
    Noise(#[from] NoiseDerivationError),
    /// An integrand term `T^k·cos/sin(m*w*T)` with k past [`MAX_INTEGRAND_DEGREE`].
    #[error(
        "the term `{term}` of the integrand has T^{power} with cos/sin(m*w*T): past the limit of {MAX_INTEGRAND_DEGREE}"
    )]
    Degree {
        /// The term.
        term: Expr,
        /// Its power of T.
        power: i32,
    },
}

/// The signal `f` is the value at t = T of, checked for integration.
fn integrand(f: &Expr) -> Result<Signal, DeriveError> {
    for (m, c) in f.terms() {
        let term = || Expr::term(c.clone(), m.clone());
        let power = m.power(&Var::Time);
        if power < 0 {
            return Err(DeriveError::NotIntegrable {
                integrand: f.clone(),
                term: term(),
            });
        }
        if power > MAX_INTEGRAND_DEGREE && m.trig_of(Angle::RateTime).is_some() {
            return Err(DeriveError::Degree {
                term: term(),
                power,
            });
        }
    }
    Ok(Signal::from_value_at_time(f).expect("no negative power of T, checked above"))
}

/// Sets every α_ij = 0 and Δφ = 0, atoms of Δφ included.
pub fn ideal_case(e: &Expr) -> Expr {
    e.first_order_in_angle_error().filter(|m| {
        m.powers().all(|(v, _)| {
            sources::Source::of(v) != Some(sources::Source::NonOrthogonality) && *v != angle_error()
        })
    })
}

/// Every y and z noise symbol written as its x one (`K_z` → `K_x`).
fn isotropic(e: &Expr) -> Expr {
    let mut out = e.clone();
    for p in NoiseParameter::ALL {
        let x = Expr::var(p.var(Axis::X));
        for a in [Axis::Y, Axis::Z] {
            out = out
                .substitute(&p.var(a), &x)
                .expect("a monomial substitutes for any power");
        }
    }
    out
}

fn entry(v: &Vector3<Expr>, a: Axis) -> Expr {
    v[a.index()].clone()
}

/// ΔA (at t = T), ΔV or ΔS split into matrix and bias.
fn split(d: &Derivation, quantity: Quantity) -> ErrorMatrices {
    match quantity {
        Quantity::Acceleration => ErrorMatrices::split(&d.acceleration.map(|s| s.at_time())),
        Quantity::Velocity => d.velocity_matrices(),
        Quantity::Position => d.position_matrices(),
    }
}

impl ClaimLine {
    /// The variant the claim's assumptions select, under `convention`.
    pub fn variant(&self, convention: Convention) -> Variant {
        let a = self.assumptions;
        Variant {
            model: a.model,
            angle: a.angle,
            periods: a.periods,
            convention,
        }
    }

    /// What the engine derives for the target, under `convention`; an
    /// error for an integrand `int(f)` the engine cannot integrate.
    pub fn derived(&self, convention: Convention) -> Result<Expr, DeriveError> {
        let variant = self.variant(convention);
        let value = match &self.target {
            Target::Error {
                statics,
                quantity,
                part,
                derivatives,
            } => {
                let d = if *statics {
                    static_errors()
                } else {
                    derive(variant)
                };
                let d = Derivation {
                    periods: variant.periods,
                    ..d
                };
                let mut value = match (quantity, part) {
                    (Quantity::Acceleration, Part::Entry(a)) => d.acceleration[a.index()].at_time(),
                    (Quantity::Velocity, Part::Entry(a)) => entry(&d.velocity_at_end(), *a),
                    (Quantity::Position, Part::Entry(a)) => entry(&d.position_at_end(), *a),
                    (q, Part::Matrix(i, j)) => {
                        split(&d, *q).multiplicative[(i.index(), j.index())].clone()
                    }
                    (q, Part::Bias(a)) => entry(&split(&d, *q).bias, *a),
                };
                for _ in 0..*derivatives {
                    value = value.derivative_time();
                }
                value
            }
            Target::PlatformError(a) => {
                frames::platform_acceleration_error(convention)[a.index()].at_time()
            }
            Target::Cycle {
                scheme,
                quantity,
                part,
            } => cycle_entry(scheme, variant, *quantity, *part)?,
            Target::Transform(t, i, j) => {
                let (i, j) = (i.index(), j.index());
                let c = frames::instrument_to_platform(convention);
                let exact = frames::platform_to_instrument(AngleTreatment::Exact, convention);
                // C̃ to first order is the expansion of (14), not the model's
                // (15), so that (15) and (16) are checked against (14).
                let first = exact.map(|s| s.map_coefficients(Expr::first_order_in_angle_error));
                match t {
                    Transform::C => c[(i, j)].at_time(),
                    Transform::CTilde => match variant.angle {
                        AngleTreatment::Exact => exact[(i, j)].at_time(),
                        AngleTreatment::FirstOrder => first[(i, j)].at_time(),
                    },
                    Transform::D => (c.transpose() - first)[(i, j)].at_time(),
                }
            }
            Target::ErrorMatrix(s, i, j) => match s {
                Source::ScaleFactor => {
                    frames::scale_factor_matrix()[(i.index(), j.index())].clone()
                }
                Source::NonOrthogonality => {
                    frames::nonorthogonality_matrix()[(i.index(), j.index())].clone()
                }
            },
            Target::ErrorVector(k, a) => match k {
                VectorKind::Bias => entry(&frames::bias_vector(), *a),
                VectorKind::Acceleration => entry(&frames::acceleration_vector(), *a),
            },
            Target::Noise {
                process,
                platform,
                row,
                column,
            } => derive_noise(*process, *platform)?
                .entry(*row, *column)
                .clone(),
            Target::Gyro(g) => g
                .value(variant.periods)
                .map_err(|reason| DeriveError::Scheme {
                    scheme: g.scheme.clone().unwrap_or_else(|| "continuous".into()),
                    reason,
                })?,
            Target::Navigation(n) => {
                n.value(variant.periods)
                    .map_err(|reason| DeriveError::Scheme {
                        scheme: "navigation".into(),
                        reason,
                    })?
            }
            Target::Integral(f, times) => {
                let mut s = integrand(f)?;
                for _ in 0..*times {
                    s = s.integral();
                }
                s.at_time()
            }
        };
        let value = if self.assumptions.isotropic {
            isotropic(&value)
        } else {
            value
        };
        Ok(if self.assumptions.ideal {
            ideal_case(&value)
        } else {
            value
        })
    }

    /// The physical dimension of the target.
    pub fn dimension(&self) -> Dimension {
        let acc = Dimension::ACCELERATION;
        let second = Dimension::new(0, 1);
        match &self.target {
            Target::Error {
                quantity,
                part,
                derivatives,
                ..
            } => {
                let primes = i32::try_from(*derivatives).unwrap_or(i32::MAX);
                let base = acc.times(second, quantity.integrations().saturating_sub(primes));
                match part {
                    Part::Matrix(..) => base.times(acc, -1),
                    _ => base,
                }
            }
            Target::Cycle { quantity, part, .. } => {
                let base = acc.times(second, quantity.integrations());
                match part {
                    Part::Matrix(..) => base.times(acc, -1),
                    _ => base,
                }
            }
            // (m/s)^2, m^2/s or m^2: ΔV is in m/s, ΔS in m.
            Target::Noise { row, column, .. } => Dimension::NONE
                .times(Dimension::VELOCITY, 2)
                .times(second, i32::from(*row >= 3) + i32::from(*column >= 3)),
            Target::Gyro(g) => g.dimension(),
            Target::Navigation(n) => n.dimension(),
            Target::PlatformError(_) | Target::ErrorVector(..) => acc,
            Target::Transform(..) | Target::ErrorMatrix(..) => Dimension::NONE,
            Target::Integral(f, times) => {
                let d = f.dimension().ok().flatten().unwrap_or_default();
                d.times(second, i32::try_from(*times).unwrap_or(i32::MAX))
            }
        }
    }

    /// Checks the dimension of the formula's legible terms (those without
    /// an unknown) against the target's.
    pub fn check_dimension(&self) -> Result<(), ClaimError> {
        // A cycle's times are numbers (T_c = 360, not the symbol T): its
        // terms carry their seconds implicitly, so only their consistency
        // with each other is checked.
        let consistent_only = match &self.target {
            Target::Cycle { .. } => true,
            // Per cycle, times are numbers; a parameter's coefficient has
            // the entry's dimension over the parameter's.
            Target::Gyro(g) => g.scheme.is_some() || g.parameter.is_some(),
            _ => false,
        };
        let legible = self
            .formula
            .filter(|m| m.powers().all(|(v, _)| !matches!(v, Var::Unknown(_))));
        match legible.dimension() {
            Err(e) => Err(ClaimError::Dimension(e)),
            Ok(Some(found)) if !consistent_only && found != self.dimension() => {
                Err(ClaimError::WrongDimension {
                    target: self.target_text.clone(),
                    found,
                    expected: self.dimension(),
                })
            }
            Ok(_) => Ok(()),
        }
    }
}

/// An entry of the error after one cycle of the shipped scheme `name`.
fn cycle_entry(
    name: &str,
    variant: Variant,
    quantity: Quantity,
    part: Part,
) -> Result<Expr, DeriveError> {
    let fail = |reason: String| DeriveError::Scheme {
        scheme: name.to_string(),
        reason,
    };
    let scheme = shipped_scheme(name).ok_or_else(|| {
        fail(format!(
            "no shipped scheme of this name (the shipped ones: {})",
            SHIPPED_SCHEMES
                .iter()
                .chain(&EXAMPLE_SCHEMES)
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
                .join(", ")
        ))
    })?;
    let (velocity, position) = match &scheme.platform {
        Platform::Schedule(s) => {
            derive_schedule(s, variant.model, variant.angle, 0.0)
                .map_err(|e| fail(e.to_string()))?
                .cycle_end
        }
        Platform::Continuous(_) => {
            // One period of the whole-period forms: T = 2π/ω, Δφ = 0.
            let d = derive(Variant {
                periods: Periods::Whole,
                ..variant
            });
            let period = Expr::int(2)
                * Expr::var(Var::Pi)
                * Expr::var(Var::Rate).inverse().expect("w is a monomial");
            let at = |e: &Expr| {
                e.substitute(&Var::Time, &period)
                    .expect("T is a polynomial variable")
                    .first_order_in_angle_error()
                    .order_in_angle_error(0)
            };
            (
                d.velocity_at_end().map(|e| at(&e)),
                d.position_at_end().map(|e| at(&e)),
            )
        }
    };
    let v = if quantity == Quantity::Velocity {
        velocity
    } else {
        position
    };
    Ok(match part {
        Part::Entry(a) => v[a.index()].clone(),
        Part::Matrix(i, j) => {
            ErrorMatrices::split(&v).multiplicative[(i.index(), j.index())].clone()
        }
        Part::Bias(a) => ErrorMatrices::split(&v).bias[a.index()].clone(),
    })
}
