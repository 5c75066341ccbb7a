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
//! [`noise_covariance`]: crate::numeric::noise::covariance::noise_covariance

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::algebra::symbol::Axis;
use crate::model::propagation::{Drive, ErrorState, ErrorStateSystem, Gain};
use crate::numeric::proof::orientation::rotation_about;
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Number;
use crate::numeric::real::scalar::Real;
use num_traits::One;

/// A 9×9 matrix of the state (n, q, p), or of (n, ΔV, ΔS).
pub(crate) type M9<R = f64> = SMatrix<R, 9, 9>;

/// The bound on ‖A‖∞·h of the Taylor step.
const STEP_NORM: f64 = 0.5;

/// Taylor terms at most; at ‖A‖h ≤ 1/2 the k-th term is below
/// ‖W‖h/(k+1)!, and 1/30! ≈ 4e-33 is below double-double rounding.
const MAX_TERMS: usize = 30;

/// S_a = skew(e_a), so that R_a(θ) = exp(θ·S_a) is
/// [`rotation_about`](crate::numeric::proof::orientation::rotation_about)`(a, cos θ, sin θ)`.
pub(crate) fn skew<R: Number>(axis: Axis) -> Matrix3<R> {
    let (o, l) = (R::zero(), R::one());
    match axis {
        Axis::X => Matrix3::new(o, o, o, o, o, -l, o, l, o),
        Axis::Y => Matrix3::new(o, o, l, o, o, o, -l, o, o),
        Axis::Z => Matrix3::new(o, -l, o, l, o, o, o, o, o),
    }
}

/// A of the local state on a segment turning at `rate` rad/s about `axis`
/// (rate 0 for a dwell), the bias decaying at `decay` (1/τ per axis, 0 for
/// white noise and the random walk).
///
/// The error states' rows (ΔV at 3, ΔS at 6) and their coupling come from
/// the error-state system ([`ErrorStateSystem::ACCELEROMETERS`]): the noise
/// n is the drive ΔA_P of the states it enters. The exact blocks of
/// [`transition`] are the double integrator's: a system whose free
/// response is not Φ_pq = h·R fails the test that holds `drift`'s
/// exponential to them.
pub(crate) fn drift<R: Number>(decay: &Vector3<R>, axis: Axis, rate: R) -> M9<R> {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let row = |state: ErrorState| 3 + 3 * system.index(state);
    let block = |gain: Gain| match gain {
        Gain::Identity => Matrix3::<R>::identity(),
        // The noise reads ACCELEROMETERS: no attitude state, no ψ × A_P.
        Gain::CrossAcceleration => unreachable!("the accelerometer system has no ψ × A_P"),
    };
    let mut a = M9::<R>::zeros();
    for i in 0..3 {
        a[(i, i)] = -decay[i];
    }
    for input in system.inputs {
        match input.from {
            Drive::Acceleration => a
                .fixed_view_mut::<3, 3>(row(input.to), 0)
                .copy_from(&block(input.gain)),
            Drive::AngularRate => unreachable!("the accelerometer system has no gyro drive"),
        }
    }
    for c in system.couplings {
        a.fixed_view_mut::<3, 3>(row(c.to), row(c.from))
            .copy_from(&block(c.gain));
    }
    let turn = skew::<R>(axis) * rate;
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(&turn);
    a.fixed_view_mut::<3, 3>(6, 6).copy_from(&turn);
    a
}

/// The largest |entry|.
pub(crate) fn largest<R: Number, const N: usize, const M: usize>(m: &SMatrix<R, N, M>) -> f64 {
    m.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max)
}

/// The unit rounding of `R`: f64's, or about 1e-32 for double-double.
pub(crate) fn rounding<R: Number>() -> f64 {
    let one = R::one();
    if ((one + R::from_f64(1e-20)) - one).to_f64() == 0.0 {
        f64::EPSILON
    } else {
        1e-32
    }
}

/// ‖A‖∞, the largest absolute row sum.
fn norm_inf<R: Number>(a: &M9<R>) -> f64 {
    (0..9)
        .map(|i| (0..9).map(|j| a[(i, j)].to_f64().abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The halvings j of `length` to a step h = length/2ʲ with norm·h ≤ 1/2.
fn halvings(norm: f64, length: f64) -> u32 {
    let mut doublings = 0;
    let mut h = length;
    while norm * h > STEP_NORM {
        h *= 0.5;
        doublings += 1;
    }
    doublings
}

/// (Φ, Q) of dX = AX du + dW, E dW dWᵀ = W du, over `length` ≥ 0 s, A the
/// [`drift`] of `decay`, `axis` and `rate`. `None` when ‖A‖·length is not
/// finite.
///
/// The blocks of Φ that are near I at every level, E = e^{−Dh} and the
/// rotation R = e^{ωS_a h} (with Φ_pq = h·R), are set from their closed
/// forms after each doubling rather than squared: squaring carries a
/// perturbation of a near-identity matrix twice into the next level, so
/// over j levels the rounding of R's cosine (lost entirely while
/// (ωh)² < eps) grew to about θ·√eps, θ the angle of the segment, and E's
/// to 2ʲ·eps: 4e-8 of Q for a Gauss–Markov τ ≤ 1e-8 s on a turn, for
/// ω = 1e-8 rad/s, and 1e-8 for a static τ = 1e9 s at 1e11 s (a hostile
/// try). The n columns Φ_qn, Φ_pn double stably (R·Φ_qn + Φ_qn·E, E ≤ 1).
pub(crate) fn transition<R: Number>(
    decay: &Vector3<R>,
    axis: Axis,
    rate: R,
    w: &M9<R>,
    length: R,
) -> Option<(M9<R>, M9<R>)> {
    let a = drift(decay, axis, rate);
    let scale = norm_inf(&a) * length.to_f64();
    if !scale.is_finite() {
        return None;
    }
    let doublings = halvings(norm_inf(&a), length.to_f64());
    let mut h = length * R::from_f64(0.5f64.powi(doublings as i32));
    let (mut phi, mut q) = taylor_step(&a, w, h);
    exact_blocks(&mut phi, decay, axis, rate, h);
    for _ in 0..doublings {
        q += phi * q * phi.transpose();
        phi = phi * phi;
        h = h + h;
        exact_blocks(&mut phi, decay, axis, rate, h);
    }
    let half = R::from_f64(0.5);
    Some((phi, (q + q.transpose()) * half))
}

/// Sets E = e^{−Dh}, R = R_a(ωh) and Φ_pq = h·R in `phi`, see [`transition`].
fn exact_blocks<R: Number>(phi: &mut M9<R>, decay: &Vector3<R>, axis: Axis, rate: R, h: R) {
    for i in 0..3 {
        phi[(i, i)] = (-decay[i] * h).exp();
    }
    let (c, s) = (rate * h).cos_sin();
    let r = rotation_about(axis, c, s);
    phi.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    phi.fixed_view_mut::<3, 3>(6, 6).copy_from(&r);
    phi.fixed_view_mut::<3, 3>(6, 3).copy_from(&(r * h));
}

/// Φ(h), Q(h) by their Taylor series, for ‖A‖∞·h ≤ 1/2.
fn taylor_step<R: Number>(a: &M9<R>, w: &M9<R>, h: R) -> (M9<R>, M9<R>) {
    // 1e-3 of the type's rounding: f64 or double-double.
    let tiny = rounding::<R>() * 1e-3;
    let ah = a * h;
    let mut phi = M9::<R>::identity();
    let mut term = M9::<R>::identity();
    for k in 1..=MAX_TERMS {
        term = term * ah * (R::one() / R::from_f64(k as f64));
        phi += term;
        if largest(&term) <= tiny * largest(&phi) {
            break;
        }
    }
    // term_k = h^{k+1}/(k+1)!·ad^k(W), term_k = ad(term_{k-1})·h/(k+1);
    // W is symmetric and ad keeps it so: ad(X) = AX + (AX)ᵀ, one product.
    let mut term = w * h;
    let mut q = term;
    for k in 1..=MAX_TERMS {
        let left = a * term;
        term = (left + left.transpose()) * (h / R::from_f64((k + 1) as f64));
        q += term;
        if largest(&term) <= tiny * largest(&q) {
            break;
        }
    }
    (phi, q)
}

/// ω·S_a·X, by rows (S_a has two entries).
fn turn_times(axis: Axis, rate: DoubleDouble, x: &Matrix3<DoubleDouble>) -> Matrix3<DoubleDouble> {
    let row = |i: usize, sign: f64| x.row(i).map(|v| v * rate * DoubleDouble::from(sign));
    let mut out = Matrix3::zeros();
    // (row of the result, row of x, sign): S_x X = (0, −x₂, x₁),
    // S_y X = (x₂, 0, −x₀), S_z X = (−x₁, x₀, 0).
    let rows = match axis {
        Axis::X => [(1, 2, -1.0), (2, 1, 1.0)],
        Axis::Y => [(0, 2, 1.0), (2, 0, -1.0)],
        Axis::Z => [(0, 1, -1.0), (1, 0, 1.0)],
    };
    for (target, source, sign) in rows {
        out.set_row(target, &row(source, sign));
    }
    out
}

/// a·b skipping a's zero entries (rotations by quarter turns, skews).
pub(crate) fn sparse_product(
    a: &Matrix3<DoubleDouble>,
    b: &Matrix3<DoubleDouble>,
) -> Matrix3<DoubleDouble> {
    let mut out = Matrix3::<DoubleDouble>::zeros();
    for i in 0..3 {
        for k in 0..3 {
            let x = a[(i, k)];
            if x.hi != 0.0 {
                for j in 0..3 {
                    out[(i, j)] += x * b[(k, j)];
                }
            }
        }
    }
    out
}

/// m·diag(d).
pub(crate) fn scale_columns(
    m: &Matrix3<DoubleDouble>,
    d: &Vector3<DoubleDouble>,
) -> Matrix3<DoubleDouble> {
    let mut out = *m;
    for (j, mut column) in out.column_iter_mut().enumerate() {
        column *= d[j];
    }
    out
}

/// The blocks of Φ = e^{AL} that act on the noise n, in double-double:
/// (E, Φ_qn, Φ_pn), E = e^{−DL} (diagonal, as a vector). They are what the
/// cycles multiply: a rounding of eps·L in Φ_qn, where the cycle's exact
/// sum cancels, grows with the number of cycles (eps·ωT relative, 2e-5 at
/// T = 1e9 s, ω = 100 rad/s); in double-double it is 1e-32·L. Only the 9×3
/// columns of n are summed (Taylor), then doubled with the blocks
/// R = e^{ωS_a h} and Φ_pq = h·R (S_a commutes with itself):
/// Φ_qn(2h) = R·Φ_qn + Φ_qn·E, Φ_pn(2h) = R·Φ_pn + h·R·Φ_qn + Φ_pn·E.
pub(crate) fn noise_columns(
    decay: &Vector3<f64>,
    axis: Axis,
    rate: DoubleDouble,
    length: DoubleDouble,
) -> (
    Vector3<DoubleDouble>,
    Matrix3<DoubleDouble>,
    Matrix3<DoubleDouble>,
) {
    type D = DoubleDouble;
    if length.to_f64() <= 0.0 {
        return (
            Vector3::repeat(D::one()),
            Matrix3::zeros(),
            Matrix3::zeros(),
        );
    }
    let decay = decay.map(D::from);
    // The coupling blocks (the I of q̇ = … + n) are nilpotent: the series'
    // convergence is set by ωh and h/τ alone (each block scaled by its h-power).
    let norm = decay
        .iter()
        .map(|d| d.to_f64())
        .fold(rate.to_f64().abs(), f64::max);
    let doublings = halvings(norm, length.to_f64());
    let mut h = length * D::from(0.5f64.powi(doublings as i32));
    let tiny = rounding::<D>() * 1e-3;
    // Taylor: X_k = (h/k)·A·X_{k−1}, X = (E, Φ_qn, Φ_pn), X_0 = (I, 0, 0);
    // and R = Σ (ωS_a h)ᵏ/k!.
    let mut e = Vector3::repeat(D::one());
    let mut q = Matrix3::<D>::zeros();
    let mut p = Matrix3::<D>::zeros();
    let mut rotation = Matrix3::<D>::identity();
    let (mut te, mut tq, mut tp) = (e, q, p);
    let mut tr = rotation;
    let hf = h.to_f64();
    for k in 1..=MAX_TERMS {
        let f = h / D::from(k as f64);
        let wf = rate * f;
        let ne = te.component_mul(&decay).map(|x| -x * f);
        let mut nq = turn_times(axis, wf, &tq);
        for i in 0..3 {
            nq[(i, i)] += te[i] * f;
        }
        let np = tq * f + turn_times(axis, wf, &tp);
        (te, tq, tp) = (ne, nq, np);
        tr = turn_times(axis, wf, &tr);
        e += te;
        q += tq;
        p += tp;
        rotation += tr;
        // Each block relative to its scale: 1, h, h², 1.
        let size = largest(&te) + largest(&tr) + largest(&tq) / hf + largest(&tp) / (hf * hf);
        if size <= tiny {
            break;
        }
    }
    for _ in 0..doublings {
        let rq = sparse_product(&rotation, &q);
        let p2 = sparse_product(&rotation, &p) + rq * h + scale_columns(&p, &e);
        q = rq + scale_columns(&q, &e);
        p = p2;
        e = e.component_mul(&e);
        rotation = sparse_product(&rotation, &rotation);
        h = h + h;
    }
    (e, q, p)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The q-block of Φ is R_a(ωL): the skew matrices turn the right way.
    /// Tolerance 1e-13: ωL = 30 rad takes 7 doublings, each doubling the
    /// relative rounding, about 2⁷·eps ≈ 3e-14.
    #[test]
    fn the_rotation_block_is_the_rotation() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            let (phi, _) = transition(&Vector3::zeros(), axis, 0.3, &M9::zeros(), 100.0).unwrap();
            let r = rotation_about(axis, 30.0_f64.cos(), 30.0_f64.sin());
            let block = phi.fixed_view::<3, 3>(3, 3).into_owned();
            assert!((block - r).amax() < 1e-13, "{axis:?}: {block} vs {r}");
        }
    }

    /// The exact blocks set after each doubling are the exponential of
    /// `drift` itself, whose coupling comes from the error-state system: a
    /// change of the system that is not the double integrator fails here.
    /// On one short step (‖A‖∞·h ≤ 1/2) the Taylor series is exact to a
    /// few roundings: 1e-15.
    #[test]
    fn the_exact_blocks_are_the_drift_exponential() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            let d = Vector3::new(0.1, 0.2, 0.05);
            let (rate, h) = (0.3, 0.25);
            let a = drift(&d, axis, rate);
            let (series, _) = taylor_step(&a, &M9::zeros(), h);
            let mut exact = series;
            exact_blocks(&mut exact, &d, axis, rate, h);
            assert!(
                (exact - series).amax() < 1e-15,
                "{axis:?}: {}",
                (exact - series).amax()
            );
        }
    }

    /// A static Gauss–Markov bias decays as e^{−L/τ} and keeps its
    /// stationary variance: Φσ²Φᵀ + Q = σ² in the n block, to 1e-13
    /// (rounding of about 20 doublings).
    #[test]
    fn the_gauss_markov_bias_stays_stationary() {
        let tau = 7.0;
        let sigma2 = 4.0;
        let mut w = M9::zeros();
        for i in 0..3 {
            w[(i, i)] = 2.0 * sigma2 / tau;
        }
        let (phi, q) = transition(&Vector3::repeat(1.0 / tau), Axis::Y, 0.0, &w, 1e4).unwrap();
        assert!((phi[(0, 0)] - (-1e4 / tau).exp()).abs() < 1e-300);
        let n = phi[(0, 0)] * sigma2 * phi[(0, 0)] + q[(0, 0)];
        assert!((n - sigma2).abs() < 1e-13 * sigma2, "{n}");
    }

    /// The double-double noise columns are the n columns of the f64
    /// transition, every axis, with and without decay, a turn and a dwell,
    /// to 1e-13 of their scale (the f64 side's ~2⁷ doublings of rounding).
    #[test]
    fn the_noise_columns_are_the_transitions() {
        for axis in [Axis::X, Axis::Y, Axis::Z] {
            for (decay, rate, length) in [
                (0.0, 0.3, 100.0),
                (1.0 / 7.0, -0.3, 100.0),
                (0.01, 0.0, 30.0),
            ] {
                let d = Vector3::new(decay, 2.0 * decay, 0.5 * decay);
                let (phi, _) = transition(&d, axis, rate, &M9::zeros(), length).unwrap();
                let (e, q, p) = noise_columns(
                    &d,
                    axis,
                    DoubleDouble::from(rate),
                    DoubleDouble::from(length),
                );
                let f = |m: Matrix3<DoubleDouble>| m.map(|x| x.to_f64());
                for i in 0..3 {
                    assert!((e[i].to_f64() - phi[(i, i)]).abs() < 1e-13);
                }
                let dq = (f(q) - phi.fixed_view::<3, 3>(3, 0)).amax() / length;
                let dp = (f(p) - phi.fixed_view::<3, 3>(6, 0)).amax() / (length * length);
                assert!(
                    dq < 1e-13 && dp < 1e-13,
                    "{axis:?} {decay} {rate}: {dq:e} {dp:e}"
                );
            }
        }
    }

    #[test]
    fn an_infinite_length_is_refused() {
        let infinite = transition(&Vector3::zeros(), Axis::Y, 1.0, &M9::zeros(), f64::INFINITY);
        assert!(infinite.is_none());
    }
}
