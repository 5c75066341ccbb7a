//! The closed-form covariance as the simulation draws it. The closed form
//! ([`noise_covariance`](crate::numeric::noise::covariance::noise_covariance))
//! resolves the block-frame noise with the true C(t); the simulation, as a
//! navigation would, with the measured C̃(t) = R_y(θ(t) + Δφ)ᵀ (14). Δφ ≠ 0
//! is allowed only when every turn is about y, so C(t) = R_y(θ(t)) and
//! C̃(t) = C(t)ᵀ·R_y(Δφ)ᵀ = R_y(Δφ)ᵀ·C(t)ᵀ: the simulated (ΔV, ΔS) is the
//! closed form's turned by the constant R_y(Δφ)ᵀ, exactly, and its
//! covariance G·P·Gᵀ with G = diag(R_y(Δφ)ᵀ, R_y(Δφ)ᵀ). Equivalently the
//! noise is turned by R_y(Δφ)ᵀ in the block frame, which leaves its law
//! unchanged when the x and z axes have the same noise: then the two
//! covariances are equal, whatever Δφ; otherwise they differ at O(Δφ)
//! relative to the x-z difference.

use nalgebra::Matrix6;

use crate::numeric::proof::orientation::rotation_y;

/// `covariance` (order ΔV x y z, ΔS x y z, resolved with the true C) as
/// resolved with the measured angle: G·P·Gᵀ, G = diag(R_y(Δφ)ᵀ, R_y(Δφ)ᵀ),
/// for an `angle_error` Δφ (rad) of a platform turning about y only.
pub fn resolved_with_measured_angle(covariance: &Matrix6<f64>, angle_error: f64) -> Matrix6<f64> {
    let r = rotation_y(angle_error.cos(), angle_error.sin()).transpose();
    let mut g = Matrix6::zeros();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    g.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    g * covariance * g.transpose()
}
