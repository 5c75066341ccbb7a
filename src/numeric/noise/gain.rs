//! The linear part of the noise's affine maps, in double-double and in
//! blocks. A segment, a cycle or a whole run maps Y = (n, ΔV, ΔS) as
//!
//! n' = E·n, ΔV' = R·ΔV + M·n, ΔS' = R·ΔS + L·R·ΔV + N·n,
//!
//! E diagonal (e^{−L/τ} per axis, 1 for the random walk), R a rotation (I
//! but for the change of frame of a cycle that does not return to I), L the
//! elapsed time. The form is closed under composition, so a gain is five
//! small blocks and a composition a few 3×3 products.
//!
//! Why double-double: over a cycle whose turns cancel a bias, M (and part of
//! N) sums to zero exactly, but in f64 to a rounding of eps·L; the power
//! over k cycles carries it k times onto a bias n that persists (the random
//! walk grows as √t), a relative error of about eps·ωT of the covariance
//! (1e-9 at T = 1e7 s, ω = 0.63 rad/s). In double-double the residue is
//! 1e-32·L, and the gain's entries keep their own relative accuracy
//! through the squarings (its zero blocks are exact zeros, its identity
//! blocks exact ones), so f64 suffices for the added covariance.

use nalgebra::{Matrix3, Vector3};

use crate::numeric::noise::segment::{M9, scale_columns, sparse_product};
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Number;
use num_traits::{One, Zero};

type D = DoubleDouble;

/// The gain of an affine map of (n, ΔV, ΔS), see the module docs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Gain {
    /// E, the diagonal of n ↦ n.
    pub(crate) decay: Vector3<D>,
    /// R, the change of frame of ΔV and ΔS; `None` for I, the usual case,
    /// which composes by sums and column scalings instead of products.
    pub(crate) turn: Option<Matrix3<D>>,
    /// M, n ↦ ΔV.
    pub(crate) velocity: Matrix3<D>,
    /// N, n ↦ ΔS.
    pub(crate) position: Matrix3<D>,
    /// L, s.
    pub(crate) lever: D,
}

impl Gain {
    pub(crate) fn identity() -> Gain {
        Gain {
            decay: Vector3::repeat(D::one()),
            turn: None,
            velocity: Matrix3::zeros(),
            position: Matrix3::zeros(),
            lever: D::zero(),
        }
    }

    /// A segment of `length` whose local blocks are (E, Φ_qn, Φ_pn), ending
    /// at C = `end`: ΔV and ΔS gain Cᵀ·q and Cᵀ·p.
    pub(crate) fn segment(
        (decay, q, p): (Vector3<D>, Matrix3<D>, Matrix3<D>),
        length: D,
        end: &Matrix3<D>,
    ) -> Gain {
        let back = end.transpose();
        Gain {
            decay,
            turn: None,
            velocity: sparse_product(&back, &q),
            position: sparse_product(&back, &p),
            lever: length,
        }
    }

    /// The change of frame of a cycle that starts from B instead of I: ΔV
    /// and ΔS turned by Bᵀ.
    pub(crate) fn frame(b: &Matrix3<D>) -> Gain {
        Gain {
            turn: Some(b.transpose()),
            ..Gain::identity()
        }
    }

    /// `self` after `first`.
    pub(crate) fn after(&self, first: &Gain) -> Gain {
        let turn = |m: &Matrix3<D>| self.turn.map_or(*m, |r| sparse_product(&r, m));
        let decayed = |m: &Matrix3<D>| scale_columns(m, &first.decay);
        let rm = turn(&first.velocity);
        Gain {
            decay: self.decay.component_mul(&first.decay),
            turn: match (self.turn, first.turn) {
                (Some(a), Some(b)) => Some(a * b),
                (a, b) => a.or(b),
            },
            velocity: rm + decayed(&self.velocity),
            position: turn(&first.position) + rm * self.lever + decayed(&self.position),
            lever: self.lever + first.lever,
        }
    }

    /// F∘self∘F⁻¹, F = [`frame`](Self::frame)(B).
    pub(crate) fn rotated(&self, b: &Matrix3<D>) -> Gain {
        let bt = b.transpose();
        Gain {
            decay: self.decay,
            turn: self.turn.map(|r| bt * r * b),
            velocity: bt * self.velocity,
            position: bt * self.position,
            lever: self.lever,
        }
    }

    /// The 9×9 matrix, rounded to `R`.
    pub(crate) fn matrix<R: Number>(&self) -> M9<R> {
        let r = |x: D| R::from_f64(x.hi) + R::from_f64(x.lo);
        let turn = self.turn.unwrap_or_else(Matrix3::identity);
        let mut m = M9::<R>::zeros();
        for i in 0..3 {
            m[(i, i)] = r(self.decay[i]);
            for j in 0..3 {
                m[(3 + i, j)] = r(self.velocity[(i, j)]);
                m[(6 + i, j)] = r(self.position[(i, j)]);
                m[(3 + i, 3 + j)] = r(turn[(i, j)]);
                m[(6 + i, 6 + j)] = r(turn[(i, j)]);
                m[(6 + i, 3 + j)] = r(turn[(i, j)] * self.lever);
            }
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(seed: f64) -> Gain {
        let m = |k: f64| {
            Matrix3::from_fn(|i, j| D::from((seed * (1.0 + i as f64) + k * j as f64).sin()))
        };
        Gain {
            decay: Vector3::new(D::from(0.9), D::from(0.5), D::from(1.0)),
            turn: Some(Matrix3::from_fn(|i, j| {
                D::from(((i + 2 * j) as f64 * seed).cos())
            })),
            velocity: m(0.3),
            position: m(1.7),
            lever: D::from(seed * 3.0),
        }
    }

    /// The block composition is the product of the 9×9 matrices, with and
    /// without a change of frame, and the rotation is the conjugation, to
    /// 1e-14 (f64 products of O(1) entries).
    #[test]
    fn blocks_compose_as_the_matrices() {
        let plain = |g: Gain| Gain { turn: None, ..g };
        for (a, b) in [
            (sample(0.7), sample(1.3)),
            (plain(sample(0.7)), sample(1.3)),
            (sample(0.7), plain(sample(1.3))),
            (plain(sample(0.7)), plain(sample(1.3))),
        ] {
            let product = a.matrix::<f64>() * b.matrix::<f64>();
            assert!((a.after(&b).matrix::<f64>() - product).amax() < 1e-14);
        }
        let a = sample(0.7);
        let turn = Matrix3::from_fn(|i, j| {
            D::from([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]][i][j])
        });
        let f = Gain::frame(&turn).matrix::<f64>();
        let conjugated = f * a.matrix::<f64>() * f.transpose();
        assert!((a.rotated(&turn).matrix::<f64>() - conjugated).amax() < 1e-14);
    }
}
