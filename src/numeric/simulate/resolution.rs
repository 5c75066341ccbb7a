//! The closed-form covariance as the simulation draws it. The closed form
//! ([`noise_covariance`](crate::numeric::noise_covariance::noise_covariance))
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

use crate::numeric::orientation::rotation_y;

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

impl crate::numeric::noise_covariance::NoiseCovariance {
    /// The covariance as the navigation resolves the noise, with the
    /// measured C̃ (an `angle_error` Δφ about y): each process's P turned
    /// to G·P·Gᵀ, exactly (the rotation commutes with every turn about y).
    /// The relative error estimate is kept as it is: the turn mixes the x
    /// and z entries, so it bounds each turned entry against the larger of
    /// the two scales mixed into it.
    ///
    /// ```
    /// use nalgebra::Vector3;
    /// use rotmod::{Noise, Platform, noise_covariance};
    /// // White noise on x only, static, Δφ = 0.5 rad: the z axis sees
    /// // sin Δφ of it, σ(ΔV_z) = 0.2·sin 0.5 m/s over one hour.
    /// let noise = Noise {
    ///     velocity_random_walk: Vector3::new(0.2, 0.0, 0.0),
    ///     bias_instability: Vector3::zeros(),
    ///     correlation_time: Vector3::zeros(),
    ///     bias_random_walk: Vector3::zeros(),
    ///     seed: 1,
    /// };
    /// let true_c = noise_covariance(&Platform::Continuous(0.0), &noise, 3600.0).unwrap();
    /// let measured = true_c.resolved_with_measured_angle(0.5);
    /// assert_eq!(true_c.sigma().0.z, 0.0);
    /// assert!((measured.sigma().0.z - 0.2 * 0.5f64.sin()).abs() < 1e-15);
    /// ```
    pub fn resolved_with_measured_angle(&self, angle_error: f64) -> Self {
        if angle_error == 0.0 {
            return self.clone();
        }
        let turn = |p: &Matrix6<f64>| resolved_with_measured_angle(p, angle_error);
        Self {
            white: turn(&self.white),
            gauss_markov: turn(&self.gauss_markov),
            random_walk: turn(&self.random_walk),
            relative_error: self.relative_error,
        }
    }
}
