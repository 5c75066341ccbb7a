//! The gyro errors and the block's rate, for the numeric proof (issue 18):
//! plain numbers, no `Expr` or `Signal`.
//!
//! C(t) maps instrument-frame (P) coordinates to block (O) coordinates.
//! The block's rate relative to P, in block coordinates, is *defined* by
//! dC/dt = −[ω_rel ×]·C, so ω_rel = −vee(dC/dt·Cᵀ). [`RateSegment`] gets
//! dC/dt analytically from its own C (no sign assumed: the derivative of
//! the rotation's entries, which are affine in cos θ and sin θ) and takes
//! ω_rel from that formula; a test holds both against finite differences
//! of C. The gyros then measure ω_rel + Δω_O with
//! Δω_O = (G1 + G2)·ω_rel + G0 ([`GyroErrors::rate_error`]), G1 the
//! diagonal scale error, G2 the non-orthogonality (row = output axis, zero
//! diagonal, laid out as the accelerometers' α_ij), G0 the bias in rad/s.
//!
//! ```
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::numeric::proof::gyro_rate::RateSegment;
//! // A turn about y at 0.5 rad/s from C = I: ω_rel = (0, −0.5, 0).
//! let turn = RateSegment::<f64>::turn(0.0, 4.0, Axis::Y, 2.0, nalgebra::Matrix3::identity());
//! let w = turn.relative_rate(1.3);
//! assert!((w - nalgebra::Vector3::new(0.0, -0.5, 0.0)).norm() < 1e-15);
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::algebra::symbol::Axis;
use crate::numeric::proof::orientation::rotation_about;
use crate::numeric::real::scalar::Number;

/// Where the gyros sit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GyroMount {
    /// On the turning block with the accelerometers (a rotary strapdown
    /// INS): dψ/dt = C(t)ᵀ·Δω_O(t).
    Block,
    /// Fixed in P (the paper's stabilised platform): dψ/dt = G0.
    Platform,
}

/// The gyro errors, plain numbers (`f64` or double-double).
#[derive(Clone, Debug, PartialEq)]
pub struct GyroErrors<R> {
    /// G0x, G0y, G0z, rad/s.
    pub bias: [R; 3],
    /// G1x, G1y, G1z, dimensionless.
    pub scale: [R; 3],
    /// γ_ij at (i, j) (row = output axis), rad; the diagonal is ignored.
    pub nonorthogonality: [[R; 3]; 3],
}

impl<R: Number> GyroErrors<R> {
    /// No gyro error.
    pub fn zero() -> GyroErrors<R> {
        let z = R::zero();
        GyroErrors {
            bias: [z; 3],
            scale: [z; 3],
            nonorthogonality: [[z; 3]; 3],
        }
    }

    /// G1 + G2: the scale error on the diagonal, γ_ij off it.
    pub fn rate_matrix(&self) -> Matrix3<R> {
        Matrix3::from_fn(|i, j| {
            if i == j {
                self.scale[i]
            } else {
                self.nonorthogonality[i][j]
            }
        })
    }

    /// Δω_O = (G1 + G2)·ω_rel + G0, block coordinates, rad/s.
    pub fn rate_error(&self, relative_rate: &Vector3<R>) -> Vector3<R> {
        self.rate_matrix() * relative_rate + Vector3::from(self.bias)
    }

    /// Every error multiplied by `factor` (the nonlinear test's scaling).
    pub fn scaled(&self, factor: R) -> GyroErrors<R> {
        GyroErrors {
            bias: self.bias.map(|x| x * factor),
            scale: self.scale.map(|x| x * factor),
            nonorthogonality: self.nonorthogonality.map(|row| row.map(|x| x * factor)),
        }
    }
}

/// A piece of time on which the block is still or turns at one rate about
/// one of its own axes: C(τ) = R_axis(θ(τ))·C_s, θ = radians·τ/length.
#[derive(Clone, Debug, PartialEq)]
pub struct RateSegment<R> {
    /// Start, s from the cycle's start.
    pub start: R,
    /// Length, s, > 0.
    pub length: R,
    /// The axis turned about; `None` on a dwell.
    pub axis: Option<Axis>,
    /// The angle turned over the whole segment, rad (0 on a dwell).
    pub radians: R,
    /// C_s, C at the segment's start.
    pub initial: Matrix3<R>,
}

/// vee of a skew matrix: [v×] = [[0,−v₃,v₂],[v₃,0,−v₁],[−v₂,v₁,0]] ↦ v,
/// from the antisymmetric part (so a rounding-level symmetric part is
/// ignored).
pub fn vee<R: Number>(m: &Matrix3<R>) -> Vector3<R> {
    let half = R::from_f64(0.5);
    Vector3::new(
        (m[(2, 1)] - m[(1, 2)]) * half,
        (m[(0, 2)] - m[(2, 0)]) * half,
        (m[(1, 0)] - m[(0, 1)]) * half,
    )
}

impl<R: Number> RateSegment<R> {
    /// A dwell at C_s.
    pub fn dwell(start: f64, length: f64, initial: Matrix3<R>) -> RateSegment<R> {
        RateSegment {
            start: R::from_f64(start),
            length: R::from_f64(length),
            axis: None,
            radians: R::zero(),
            initial,
        }
    }

    /// A turn by `radians` about `axis` over `length` s, from C_s.
    pub fn turn(
        start: f64,
        length: f64,
        axis: Axis,
        radians: f64,
        initial: Matrix3<R>,
    ) -> RateSegment<R> {
        RateSegment {
            start: R::from_f64(start),
            length: R::from_f64(length),
            axis: Some(axis),
            radians: R::from_f64(radians),
            initial,
        }
    }

    /// dθ/dτ, rad/s (0 on a dwell).
    pub fn angular_rate(&self) -> R {
        self.radians / self.length
    }

    /// θ at local time `local`, rad.
    pub fn angle_at(&self, local: R) -> R {
        self.radians * (local / self.length)
    }

    /// C at local time `local` (s), in this segment's cycle.
    pub fn orientation(&self, local: R) -> Matrix3<R> {
        match self.axis {
            None => self.initial,
            Some(axis) => {
                let (c, s) = self.angle_at(local).cos_sin();
                rotation_about(axis, c, s) * self.initial
            }
        }
    }

    /// dC/dτ at `local`: θ̇·(dR/dθ)·C_s. R's entries are affine in (cos θ,
    /// sin θ), R = R(c, s), so dR/dθ = R(−s, c) − R(0, 0): the derivative
    /// read off the rotation's own formula, not a sign assumed.
    pub fn orientation_rate(&self, local: R) -> Matrix3<R> {
        match self.axis {
            None => Matrix3::zeros(),
            Some(axis) => {
                let (c, s) = self.angle_at(local).cos_sin();
                let z = R::zero();
                let derivative = rotation_about(axis, -s, c) - rotation_about(axis, z, z);
                derivative * self.initial * self.angular_rate()
            }
        }
    }

    /// ω_rel = −vee(dC/dt·Cᵀ) at `local`, block coordinates, rad/s.
    pub fn relative_rate(&self, local: R) -> Vector3<R> {
        -vee(&(self.orientation_rate(local) * self.orientation(local).transpose()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn turns() -> Vec<RateSegment<f64>> {
        let start = crate::numeric::proof::orientation::rotation_x(0.6, 0.8);
        [Axis::X, Axis::Y, Axis::Z]
            .into_iter()
            .flat_map(|axis| {
                [1.3, -2.1].map(|radians| RateSegment::turn(0.0, 3.0, axis, radians, start))
            })
            .collect()
    }

    #[test]
    fn the_rate_is_the_finite_difference_of_c() {
        // Central difference, h = 1e-5 s: truncation |C'''|h²/6 ~ 1e-11
        // (rates below 1 rad/s) plus rounding 1e-16/h ~ 1e-11, so 1e-9.
        let h = 1e-5;
        for seg in turns() {
            for local in [0.0, 0.7, 2.9] {
                let difference =
                    (seg.orientation(local + h) - seg.orientation(local - h)) / (2.0 * h);
                assert!((difference - seg.orientation_rate(local)).norm() < 1e-9);
                let from_difference = -vee(&(difference * seg.orientation(local).transpose()));
                assert!((from_difference - seg.relative_rate(local)).norm() < 1e-9);
                // dC/dt·Cᵀ is skew (C orthogonal): its symmetric part is
                // rounding, 1e-15 for entries of size 1.
                let product = seg.orientation_rate(local) * seg.orientation(local).transpose();
                assert!((product + product.transpose()).norm() < 1e-15);
            }
        }
    }

    #[test]
    fn a_turn_about_an_axis_has_rate_minus_theta_dot_along_it() {
        // The issue's statement: ω_rel = −θ̇·e_a for a turn about a, 0 on a
        // dwell; the derivation above did not assume it. 1e-15: roundings.
        for seg in turns() {
            let mut expected = Vector3::zeros();
            expected[seg.axis.unwrap().index()] = -seg.angular_rate();
            assert!((seg.relative_rate(1.1) - expected).norm() < 1e-15);
        }
        let still = RateSegment::<f64>::dwell(0.0, 5.0, Matrix3::identity());
        assert_eq!(still.relative_rate(2.0), Vector3::zeros());
    }

    #[test]
    fn the_rate_error_reads_row_as_output_axis() {
        // Δω_x gets γ_xy·ω_y: row x, column y, as the accelerometers' α_xy.
        let mut g = GyroErrors::<f64>::zero();
        g.nonorthogonality[0][1] = 2.0;
        g.nonorthogonality[1][1] = 7.0; // the diagonal is ignored
        g.scale[1] = 3.0;
        g.bias = [0.0, 0.0, 5.0];
        let error = g.rate_error(&Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(error, Vector3::new(2.0, 3.0, 5.0));
    }
}
