//! The exact transition of the noise over one segment of constant motion:
//! the local state X = (n, q, p) ∈ R⁹ of [`noise_covariance`] obeys
//! dX = A·X du + dW with constant
//!
//! $$ A = \begin{pmatrix} -D & 0 & 0 \\ I & \omega S_a & 0 \\ 0 & I & \omega S_a \end{pmatrix}, \qquad E\,dW\,dW^T = W\,du, $$
//!
//! so over a length L the state maps by Φ = e^{AL} and gains the covariance
//! Q(L) = ∫₀ᴸ e^{Av} W e^{Aᵀv} dv (Van Loan 1978, *Computing integrals
//! involving the matrix exponential*: the blocks of the exponential of
//! [[−A, W], [0, Aᵀ]]). Both are entire functions of ω and 1/τ: no
//! division by ω or by 1/τ, so no cancellation as ω → 0 or for the random
//! walk (D = 0), where the closed forms written out, such as
//! 2K²(ωT − sin ωT)/ω³, cancel catastrophically.
//!
//! They are evaluated in two steps, each stable:
//! - on a short step h = L/2ʲ, j the least with ‖A‖∞·h ≤ 1/2, by their
//!   Taylor series, Φ(h) = Σ (Ah)ᵏ/k! and Q(h) = Σ hᵏ⁺¹/(k+1)!·adᵏ(W),
//!   ad(X) = AX + XAᵀ (F(v) = e^{Av}We^{Aᵀv} solves F' = ad F); at that
//!   norm the terms fall as 1/k!, with no large intermediate (the Van Loan
//!   block itself holds e^{+L/τ}, which overflows for L ≫ τ);
//! - then doubling, Φ(2h) = Φ(h)², Q(2h) = Q(h) + Φ(h)·Q(h)·Φ(h)ᵀ: a sum
//!   of positive semi-definite terms, j times.
//!
//! [`noise_covariance`]: crate::numeric::noise_covariance::noise_covariance

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::algebra::symbol::Axis;

/// A 9×9 matrix of the state (n, q, p), or of (n, ΔV, ΔS).
pub(crate) type M9 = SMatrix<f64, 9, 9>;

/// The bound on ‖A‖∞·h of the Taylor step.
const STEP_NORM: f64 = 0.5;

/// Taylor terms at most; at ‖A‖h ≤ 1/2 the k-th term of Q is below
/// ‖W‖h/(k+1)!, and 1/25! ≈ 6e-26 is far below rounding.
const MAX_TERMS: usize = 25;

/// S_a = skew(e_a), so that R_a(θ) = exp(θ·S_a) is
/// [`rotation_about`](crate::numeric::orientation::rotation_about)`(a, cos θ, sin θ)`.
pub(crate) fn skew(axis: Axis) -> Matrix3<f64> {
    match axis {
        Axis::X => Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0),
        Axis::Y => Matrix3::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0),
        Axis::Z => Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    }
}

/// A of the local state on a segment turning at `rate` rad/s about `axis`
/// (rate 0 for a dwell), the bias decaying at `decay` (1/τ per axis, 0 for
/// white noise and the random walk).
pub(crate) fn drift(decay: &Vector3<f64>, axis: Axis, rate: f64) -> M9 {
    let mut a = M9::zeros();
    for i in 0..3 {
        a[(i, i)] = -decay[i];
        a[(3 + i, i)] = 1.0;
        a[(6 + i, 3 + i)] = 1.0;
    }
    let turn = skew(axis) * rate;
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&turn);
    a.fixed_view_mut::<3, 3>(6, 6).copy_from(&turn);
    a
}

/// ‖A‖∞, the largest absolute row sum.
fn norm_inf(a: &M9) -> f64 {
    (0..9)
        .map(|i| (0..9).map(|j| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// (Φ, Q) of dX = AX du + dW, E dW dWᵀ = W du, over `length` ≥ 0 s.
/// `None` when ‖A‖·length is not finite.
pub(crate) fn transition(a: &M9, w: &M9, length: f64) -> Option<(M9, M9)> {
    let scale = norm_inf(a) * length;
    if !scale.is_finite() {
        return None;
    }
    let mut doublings = 0;
    let mut h = length;
    while norm_inf(a) * h > STEP_NORM {
        h *= 0.5;
        doublings += 1;
    }
    let (mut phi, mut q) = taylor_step(a, w, h);
    for _ in 0..doublings {
        q += phi * q * phi.transpose();
        phi *= phi;
    }
    Some((phi, (q + q.transpose()) * 0.5))
}

/// Φ(h), Q(h) by their Taylor series, for ‖A‖∞·h ≤ 1/2.
fn taylor_step(a: &M9, w: &M9, h: f64) -> (M9, M9) {
    let ah = a * h;
    let mut phi = M9::identity();
    let mut term = M9::identity();
    for k in 1..=MAX_TERMS {
        term = term * ah / k as f64;
        phi += term;
        if term.amax() <= f64::EPSILON * 1e-3 * phi.amax() {
            break;
        }
    }
    // term_k = h^{k+1}/(k+1)!·ad^k(W), term_k = ad(term_{k-1})·h/(k+1);
    // W is symmetric and ad keeps it so: ad(X) = AX + (AX)ᵀ, one product.
    let mut term = w * h;
    let mut q = term;
    for k in 1..=MAX_TERMS {
        let left = a * term;
        term = (left + left.transpose()) * (h / (k + 1) as f64);
        q += term;
        if term.amax() <= f64::EPSILON * 1e-3 * q.amax() {
            break;
        }
    }
    (phi, q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::orientation::rotation_about;

    /// The q-block of Φ is R_a(ωL): the skew matrices turn the right way.
    /// Tolerance 1e-13: ωL = 30 rad takes 7 doublings, each doubling the
    /// relative rounding, about 2⁷·eps ≈ 3e-14.
    #[test]
    fn the_rotation_block_is_the_rotation() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            let a = drift(&Vector3::zeros(), axis, 0.3);
            let (phi, _) = transition(&a, &M9::zeros(), 100.0).unwrap();
            let r = rotation_about(axis, 30.0_f64.cos(), 30.0_f64.sin());
            let block = phi.fixed_view::<3, 3>(3, 3).into_owned();
            assert!((block - r).amax() < 1e-13, "{axis:?}: {block} vs {r}");
        }
    }

    /// A static Gauss–Markov bias decays as e^{−L/τ} and keeps its
    /// stationary variance: Φσ²Φᵀ + Q = σ² in the n block, to 1e-13
    /// (rounding of about 20 doublings).
    #[test]
    fn the_gauss_markov_bias_stays_stationary() {
        let tau = 7.0;
        let sigma2 = 4.0;
        let a = drift(&Vector3::repeat(1.0 / tau), Axis::Y, 0.0);
        let mut w = M9::zeros();
        for i in 0..3 {
            w[(i, i)] = 2.0 * sigma2 / tau;
        }
        let (phi, q) = transition(&a, &w, 1e4).unwrap();
        assert!((phi[(0, 0)] - (-1e4 / tau).exp()).abs() < 1e-300);
        let n = phi[(0, 0)] * sigma2 * phi[(0, 0)] + q[(0, 0)];
        assert!((n - sigma2).abs() < 1e-13 * sigma2, "{n}");
    }

    #[test]
    fn an_infinite_length_is_refused() {
        let a = drift(&Vector3::zeros(), Axis::Y, 1.0);
        assert!(transition(&a, &M9::zeros(), f64::INFINITY).is_none());
    }
}
