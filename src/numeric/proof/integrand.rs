//! ΔA_P for the numeric proof, written once: the error of the acceleration
//! in the instrument frame for any orientation (continuous rotation, a
//! schedule's segment, the static block), from numbers and independently
//! of the symbolic engine.
//!
//! The error sources are affine in the specific force f_B (4), so they are
//! read once into K = K1 + K2 and K0 ([`error_matrices`]), and the
//! integrand at one instant is affine in A_P: ΔA_P = M·A_P + g
//! ([`IntegrandParts`]), M = C̃·K·C and g = C̃·K0 in the paper's model (17),
//! M = C̃·(I + K)·C − I in the complete one. The quadrature integrates M
//! and g (their moments), so it can sum many cycles with 3×3 algebra.
//!
//! ```
//! use nalgebra::{Matrix3, Vector3};
//! use rotmod::numeric::proof::integrand::{IntegrandParts, error_matrices};
//! use rotmod::model::frames::Model;
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.set_axes(Source::Bias, [0.01, 0.0, 0.0]);
//! let still = Matrix3::identity();
//! let parts = IntegrandParts::new(&still, &still, &error_matrices(&p), Model::Paper);
//! assert_eq!(parts.at(&Vector3::new(0.0, 9.8, 0.0)), Vector3::new(0.01, 0.0, 0.0));
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::Model;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::sources::block_error_numeric;
use crate::numeric::real::scalar::Number;

/// K = K1 + K2 and K0 of (4), read from the numeric sources: K0 = f(0),
/// column j of K = f(e_j) − f(0), f = [`block_error_numeric`].
pub fn error_matrices<R: Number>(p: &Parameters<R>) -> (Matrix3<R>, Vector3<R>) {
    let bias = block_error_numeric(p, &Vector3::zeros());
    let k = Matrix3::from_fn(|i, j| {
        let mut unit = Vector3::zeros();
        unit[j] = R::one();
        block_error_numeric(p, &unit)[i] - bias[i]
    });
    (k, bias)
}

/// ΔA_P at one instant as an affine map of A_P: ΔA_P = `m`·A_P + `g`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegrandParts<R: Number> {
    /// The coefficient of A_P.
    pub m: Matrix3<R>,
    /// The part that does not depend on A_P (the biases, resolved).
    pub g: Vector3<R>,
}

impl<R: Number> IntegrandParts<R> {
    /// The parts for the block turned by `orientation` C (f_B = C·A_P), its
    /// output resolved back by `resolution` (C̃, or Cᵀ), the sources read
    /// as `errors` = (K, K0) ([`error_matrices`]), in `model`.
    pub fn new(
        orientation: &Matrix3<R>,
        resolution: &Matrix3<R>,
        errors: &(Matrix3<R>, Vector3<R>),
        model: Model,
    ) -> IntegrandParts<R> {
        let (k, bias) = errors;
        let m = match model {
            Model::Paper => resolution * (k * orientation),
            // The navigation also resolves the true force with C̃, not Cᵀ.
            Model::Complete => resolution * (orientation + k * orientation) - Matrix3::identity(),
        };
        IntegrandParts {
            m,
            g: resolution * bias,
        }
    }

    /// ΔA_P for the acceleration `a` = A_P.
    pub fn at(&self, a: &Vector3<R>) -> Vector3<R> {
        self.m * a + self.g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::sources::Source;

    #[test]
    fn the_sources_are_affine_in_the_force() {
        // error_matrices reads K and K0 off block_error_numeric, which is
        // right only while every source of (4) is affine in f_B: a source
        // that is not (quadratic scale, say) fails here. 1e-15 relative: a
        // few f64 roundings.
        let mut p = Parameters::<f64>::zero(0.0);
        p.set_axes(Source::Bias, [0.1, -0.2, 0.3]);
        p.set_axes(Source::ScaleFactor, [1e-3, 2e-3, -3e-3]);
        p.set_matrix(
            Source::NonOrthogonality,
            [[0.0, 1e-4, 2e-4], [3e-4, 0.0, -4e-4], [5e-4, -6e-4, 0.0]],
        );
        let (k, bias) = error_matrices(&p);
        for f in [Vector3::new(0.7, -9.8, 1.3), Vector3::new(-30.0, 2.0, 55.0)] {
            let direct = block_error_numeric(&p, &f);
            assert!((direct - (k * f + bias)).norm() < 1e-15 * direct.norm().max(1.0));
        }
    }

    #[test]
    fn the_parts_are_the_measured_force_resolved_back() {
        // Against the definition, term by term: paper C̃·ΔA_B(C·A), complete
        // C̃·(C·A + ΔA_B(C·A)) − A, for a turned block and a C̃ that is not
        // Cᵀ. 1e-14 absolute: a few dozen f64 roundings of terms ~10
        // (the complete model's C̃·C·A − A cancels to ~1e-2).
        let mut p = Parameters::<f64>::zero(0.0);
        p.set_axes(Source::Bias, [0.01, -0.02, 0.03]);
        p.set_axes(Source::ScaleFactor, [3e-4, -2e-4, 1.5e-4]);
        p.set_matrix(
            Source::NonOrthogonality,
            [
                [0.0, 1e-4, -2e-4],
                [1.5e-4, 0.0, 0.5e-4],
                [-1e-4, 2e-4, 0.0],
            ],
        );
        let (c, s) = (0.3_f64.cos(), 0.3_f64.sin());
        let turn = Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c);
        let (cd, sd) = (0.301_f64.cos(), 0.301_f64.sin());
        let back = Matrix3::new(cd, 0.0, sd, 0.0, 1.0, 0.0, -sd, 0.0, cd).transpose();
        let a = Vector3::new(0.05, 9.81, -0.03);
        let force = turn * a;
        let sensed = block_error_numeric(&p, &force);
        let errors = error_matrices(&p);
        for (model, expected) in [
            (Model::Paper, back * sensed),
            (Model::Complete, back * (force + sensed) - a),
        ] {
            let got = IntegrandParts::new(&turn, &back, &errors, model).at(&a);
            assert!(
                (got - expected).norm() < 1e-14,
                "{model:?}: {got:?} against {expected:?}"
            );
        }
    }
}
