//! The model of the paper as matrices of [`Signal`]s: C(t) (12), C̃(t)
//! exact (14) or to first order in Δφ (15)-(16), K1, K2, K0 (4), A_P (11),
//! and the error of the acceleration in the instrument frame ΔA_P(t),
//! either the paper's (17) or the complete one.
//!
//! ```
//! use rotmod::model::frames::{platform_to_instrument, AngleTreatment, Convention};
//! let c = platform_to_instrument(AngleTreatment::FirstOrder, Convention::default());
//! assert_eq!(c[(0, 0)].to_string(), "cos(w*t) - dphi*sin(w*t)");
//! ```

use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Var};
use crate::algebra::trig::Func;
use crate::model::signal::Signal;
use crate::model::sources::Source;
use crate::model::sources::block_error;
use crate::model::symbols::{acceleration, angle_error, angle_error_argument};

/// Which error of the acceleration is integrated.
///
/// The default is [`Model::Complete`], as on the command line (`rotmod eval`,
/// `derive`, `simulate`, `table`): a library user and the command line get
/// the same numbers for the same scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// Eq. (17): ΔA_P = C̃(K1 + K2)C·A_P + C̃·K0, the accelerometer errors
    /// carried through the transforms (the paper's model).
    Paper,
    /// C̃(I + K1 + K2)C·A_P + C̃·K0 − A_P: also the misresolution of the true
    /// acceleration by the angle error Δφ, as a real INS sees it (the default).
    #[default]
    Complete,
}

/// How C̃ treats the angle error Δφ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AngleTreatment {
    /// Eq. (14), cos(ωt + Δφ) expanded with atoms cos Δφ, sin Δφ.
    #[default]
    Exact,
    /// Eqs. (15)-(16): C̃ ≈ Cᵀ − D, linear in Δφ.
    FirstOrder,
}

/// At which operating times T the result is stated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Periods {
    /// T = n·2π/ω, the paper's simplification for (18)-(26).
    #[default]
    Whole,
    /// Any T: atoms cos(mωT), sin(mωT) remain.
    Any,
}

impl Model {
    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Model::Paper => "paper",
            Model::Complete => "complete",
        }
    }
}

impl AngleTreatment {
    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            AngleTreatment::Exact => "exact",
            AngleTreatment::FirstOrder => "first-order",
        }
    }
}

impl Periods {
    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            Periods::Whole => "whole",
            Periods::Any => "any",
        }
    }
}

/// Conventions a printed formula may have used instead of the paper's
/// stated ones (the default, all `false`): tried when a claim differs, to
/// say under which convention it would hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize)]
pub struct Convention {
    /// The platform turns the other way: φ = −ωt in (10).
    pub reversed_rotation: bool,
    /// The angle error enters with the opposite sign, φ̃ = φ − Δφ in (9):
    /// the opposite sign of D in (15).
    pub negated_angle_error: bool,
    /// Antiderivatives taken without their constants, so the errors do not
    /// start from zero at t = 0.
    pub indefinite_integrals: bool,
}

impl Convention {
    /// Every convention, the paper's first, then one change, two, three.
    pub fn all() -> Vec<Convention> {
        let mut all: Vec<Convention> = (0..8u8)
            .map(|bits| Convention {
                reversed_rotation: bits & 1 != 0,
                negated_angle_error: bits & 2 != 0,
                indefinite_integrals: bits & 4 != 0,
            })
            .collect();
        all.sort_by_key(|c| c.changes().len());
        all
    }

    /// What differs from the paper's stated conventions, in words.
    pub fn changes(&self) -> Vec<&'static str> {
        let mut out = Vec::new();
        if self.reversed_rotation {
            out.push("the opposite sense of rotation (phi = -w*t)");
        }
        if self.negated_angle_error {
            out.push("the opposite sign of dphi (C~ = C^T + D in (15))");
        }
        if self.indefinite_integrals {
            out.push(
                "antiderivatives without their constants (errors not starting from zero at t = 0)",
            );
        }
        out
    }
}

/// A choice of model, Δφ treatment, periods and conventions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize)]
pub struct Variant {
    /// The paper's model (17) or the complete one.
    pub model: Model,
    /// C̃ exact (14) or to first order (15)-(16).
    pub angle: AngleTreatment,
    /// Whole periods or any T.
    pub periods: Periods,
    /// The sense of rotation, sign of Δφ and integration constants.
    pub convention: Convention,
}

impl Variant {
    /// A variant with the paper's stated conventions.
    pub fn new(model: Model, angle: AngleTreatment, periods: Periods) -> Variant {
        Variant {
            model,
            angle,
            periods,
            convention: Convention::default(),
        }
    }
}

fn var(v: Var) -> Expr {
    Expr::var(v)
}

/// cos φ and sin φ of the platform angle φ = ±ωt (10).
fn platform_angle(convention: Convention) -> (Signal, Signal) {
    let sense = if convention.reversed_rotation { -1 } else { 1 };
    (Signal::cos(1), Signal::sin(sense))
}

/// C = C_P^O (12): instrument to platform frame, rotation by φ about Y.
pub fn instrument_to_platform(convention: Convention) -> Matrix3<Signal> {
    let (c, s) = platform_angle(convention);
    let (o, l) = (Signal::default(), Signal::constant(Expr::one()));
    Matrix3::new(
        c.clone(),
        o.clone(),
        s.clone(),
        o.clone(),
        l,
        o.clone(),
        -s,
        o,
        c,
    )
}

/// C̃ = C̃_O^P (14), built with the measured angle φ̃ = φ + Δφ (9).
pub fn platform_to_instrument(angle: AngleTreatment, convention: Convention) -> Matrix3<Signal> {
    let (c, s) = platform_angle(convention);
    let sign = Expr::int(if convention.negated_angle_error {
        -1
    } else {
        1
    });
    let (cos_error, sin_error) = match angle {
        AngleTreatment::Exact => (
            Expr::trig(Func::Cos, 1, angle_error_argument()),
            Expr::trig(Func::Sin, 1, angle_error_argument()),
        ),
        AngleTreatment::FirstOrder => (Expr::one(), var(angle_error())),
    };
    let (cd, sd) = (
        Signal::constant(cos_error),
        Signal::constant(sign * sin_error),
    );
    let cos_sum = &c * &cd - &s * &sd;
    let sin_sum = &s * &cd + &c * &sd;
    let (o, l) = (Signal::default(), Signal::constant(Expr::one()));
    Matrix3::new(
        cos_sum.clone(),
        o.clone(),
        -sin_sum.clone(),
        o.clone(),
        l,
        o.clone(),
        sin_sum,
        o,
        cos_sum,
    )
}

/// D of (16), so that C̃ ≈ Cᵀ − D (15).
pub fn angle_error_matrix() -> Matrix3<Signal> {
    let d = Signal::constant(var(angle_error()));
    let (c, s) = (&Signal::cos(1) * &d, &Signal::sin(1) * &d);
    let o = Signal::default();
    Matrix3::new(
        s.clone(),
        o.clone(),
        c.clone(),
        o.clone(),
        o.clone(),
        o.clone(),
        -c,
        o,
        s,
    )
}

/// K1 = diag(Δ1x, Δ1y, Δ1z), scale-factor errors (4).
pub fn scale_factor_matrix() -> Matrix3<Expr> {
    Matrix3::from_diagonal(&Vector3::from_fn(|i, _| {
        var(Source::ScaleFactor.at(Axis::ALL[i]))
    }))
}

/// K2, non-orthogonality angles α_ij off the diagonal (4).
pub fn nonorthogonality_matrix() -> Matrix3<Expr> {
    Matrix3::from_fn(|i, j| {
        if i == j {
            Expr::zero()
        } else {
            var(Source::NonOrthogonality.symbol(Axis::ALL[i], Axis::ALL[j]))
        }
    })
}

/// K0 = [Δ0x, Δ0y, Δ0z]ᵀ, biases (4).
pub fn bias_vector() -> Vector3<Expr> {
    Vector3::from_fn(|i, _| var(Source::Bias.at(Axis::ALL[i])))
}

/// A_P = [a_x, a_y, a_z]ᵀ, measured acceleration in the instrument frame (11).
pub fn acceleration_vector() -> Vector3<Expr> {
    Vector3::from_fn(|i, _| var(acceleration(Axis::ALL[i])))
}

fn constant<const R: usize, const C: usize>(
    m: &nalgebra::SMatrix<Expr, R, C>,
) -> nalgebra::SMatrix<Signal, R, C> {
    m.map(Signal::constant)
}

/// ΔA_O(t) (13), the error in the platform frame: (K1 + K2)C·A_P + K0,
/// the sum of every error source's term ([`block_error`]).
pub fn platform_acceleration_error(convention: Convention) -> Vector3<Signal> {
    let c = instrument_to_platform(convention);
    block_error(&Source::ALL, &(c * constant(&acceleration_vector())))
}

/// ΔA_P, the error of the acceleration in the instrument frame, written
/// once for every orientation (continuous rotation, a schedule's segment,
/// the static block): the block turned by `orientation` C, f_B = C·A_P;
/// the terms of `sources` summed into ΔA_B (4); the block's output
/// resolved back into the instrument frame by `resolution` (C̃ of (14)-(16),
/// or Cᵀ). The paper's model (17) is C̃·ΔA_B; the complete one also
/// misresolves the true force, C̃·(f_B + ΔA_B) − A_P.
///
/// ```
/// use nalgebra::Matrix3;
/// use rotmod::model::frames::{Model, resolved_acceleration_error};
/// use rotmod::model::signal::Signal;
/// use rotmod::model::sources::Source;
/// let still = Matrix3::<Signal>::identity();
/// let error = resolved_acceleration_error(&still, &still, &[Source::Bias], Model::Paper);
/// assert_eq!(error[0].to_string(), "D0x");
/// ```
pub fn resolved_acceleration_error(
    orientation: &Matrix3<Signal>,
    resolution: &Matrix3<Signal>,
    sources: &[Source],
    model: Model,
) -> Vector3<Signal> {
    let a = constant(&acceleration_vector());
    let force = orientation * &a;
    let error = resolution * block_error(sources, &force);
    match model {
        Model::Paper => error,
        // The navigation also resolves the true force with C̃, not Cᵀ.
        Model::Complete => error + resolution * force - a,
    }
}

/// ΔA_P(t) under continuous rotation (12), C̃ by `variant` (14)-(16).
pub fn acceleration_error(variant: Variant) -> Vector3<Signal> {
    let c = instrument_to_platform(variant.convention);
    let c_tilde = platform_to_instrument(variant.angle, variant.convention);
    resolved_acceleration_error(&c, &c_tilde, &Source::ALL, variant.model)
}

/// ΔA_B of the static INS (4), the block not rotating: constant in time.
pub fn static_acceleration_error() -> Vector3<Signal> {
    let still = Matrix3::identity();
    resolved_acceleration_error(&still, &still, &Source::ALL, Model::Paper)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_transform_is_transpose_minus_d() {
        let paper = Convention::default();
        let expected = instrument_to_platform(paper).transpose() - angle_error_matrix();
        assert_eq!(
            platform_to_instrument(AngleTreatment::FirstOrder, paper),
            expected
        );
        // With the opposite sign of Δφ it is Cᵀ + D instead.
        let negated = Convention {
            negated_angle_error: true,
            ..paper
        };
        let plus = instrument_to_platform(paper).transpose() + angle_error_matrix();
        assert_eq!(
            platform_to_instrument(AngleTreatment::FirstOrder, negated),
            plus
        );
    }

    #[test]
    fn exact_transform_expands_to_first_order() {
        for convention in Convention::all() {
            let exact = platform_to_instrument(AngleTreatment::Exact, convention)
                .map(|s| s.map_coefficients(Expr::first_order_in_angle_error));
            let first = platform_to_instrument(AngleTreatment::FirstOrder, convention);
            assert_eq!(exact, first);
        }
    }

    #[test]
    fn transforms_are_inverse_without_angle_error() {
        for convention in Convention::all() {
            let c_tilde = platform_to_instrument(AngleTreatment::FirstOrder, convention)
                .map(|s| s.map_coefficients(|e| e.order_in_angle_error(0)));
            let c = instrument_to_platform(convention);
            assert_eq!(&c_tilde * &c, Matrix3::identity());
            // The check itself can fail: C·C is a rotation by 2ωt, not I.
            assert_ne!(&c * &c, Matrix3::identity());
        }
    }
}
