//! The orientation of the accelerometer block, for the numeric proof: C(t)
//! maps instrument-frame coordinates to block coordinates (f_B = C·A_P, as
//! in (12)), and C̃(t) resolves the block's output back with the angle the
//! navigation measures. Written with numbers, independently of the
//! symbolic engine's matrices. The quadrature and the simulation both take
//! their orientation from here, so a new rotation scheme replaces this one
//! module, not each integrator.
//!
//! ```
//! use rotmod::model::frames::AngleTreatment;
//! use rotmod::numeric::proof::orientation::Turntable;
//! let table = Turntable { rate: 1.0, angle_error: 0.0, angle: AngleTreatment::Exact };
//! let (c, back) = table.at_phase(0.3_f64);
//! assert!((back * c - nalgebra::Matrix3::identity()).norm() < 1e-15);
//! ```

use nalgebra::Matrix3;

use crate::algebra::symbol::Axis;
use crate::model::frames::AngleTreatment;
use crate::numeric::real::scalar::Number;

/// The right-handed rotation by an angle with cosine `c` and sine `s`
/// about the block's x axis: `[[1,0,0],[0,c,−s],[0,s,c]]`.
pub fn rotation_x<R: Number>(c: R, s: R) -> Matrix3<R> {
    let (o, l) = (R::zero(), R::one());
    Matrix3::new(l, o, o, o, c, -s, o, s, c)
}

/// The rotation by an angle with cosine `c` and sine `s` about the block's
/// y axis: C (12) with θ = ωt, `[[c,0,s],[0,1,0],[−s,0,c]]`.
pub fn rotation_y<R: Number>(c: R, s: R) -> Matrix3<R> {
    let (o, l) = (R::zero(), R::one());
    Matrix3::new(c, o, s, o, l, o, -s, o, c)
}

/// The right-handed rotation by an angle with cosine `c` and sine `s`
/// about the block's z axis: `[[c,−s,0],[s,c,0],[0,0,1]]`.
pub fn rotation_z<R: Number>(c: R, s: R) -> Matrix3<R> {
    let (o, l) = (R::zero(), R::one());
    Matrix3::new(c, -s, o, s, c, o, o, o, l)
}

/// [`rotation_x`], [`rotation_y`] or [`rotation_z`], by axis.
pub fn rotation_about<R: Number>(axis: Axis, c: R, s: R) -> Matrix3<R> {
    match axis {
        Axis::X => rotation_x(c, s),
        Axis::Y => rotation_y(c, s),
        Axis::Z => rotation_z(c, s),
    }
}

/// cos and sin of an angle in degrees, exactly 0 and ±1 at multiples of
/// 90° (so that a schedule of quarter turns composes exact signed
/// permutations, whose order is then known exactly); otherwise from the
/// angle reduced mod 360° (exact in `f64`) and converted to radians in `R`.
pub fn cos_sin_degrees<R: Number>(degrees: f64) -> (R, R) {
    let reduced = degrees % 360.0;
    let (o, l) = (R::zero(), R::one());
    if reduced % 90.0 == 0.0 {
        match ((reduced / 90.0) as i64).rem_euclid(4) {
            0 => (l, o),
            1 => (o, l),
            2 => (-l, o),
            _ => (o, -l),
        }
    } else {
        let radians = R::from_f64(reduced) * R::tau() / R::from_f64(360.0);
        (radians.cos(), radians.sin())
    }
}

/// The paper's platform: continuous rotation about y at `rate`, the angle
/// sensor off by `angle_error` (measured = true + Δφ (9)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turntable<R> {
    /// ω, rad/s.
    pub rate: R,
    /// Δφ, rad.
    pub angle_error: R,
    /// C̃ exact (14), or to first order (15)-(16).
    pub angle: AngleTreatment,
}

impl<R: Number> Turntable<R> {
    /// (C, C̃) at platform phase θ = ωt (reduced mod 2π by the caller, so
    /// that no large argument reaches cos and sin).
    pub fn at_phase(&self, phase: R) -> (Matrix3<R>, Matrix3<R>) {
        let (c, s) = (phase.cos(), phase.sin());
        let to_block = rotation_y(c, s);
        let back = match self.angle {
            // C̃ (14) from the measured angle itself, not an angle-sum formula.
            AngleTreatment::Exact => {
                let measured = phase + self.angle_error;
                rotation_y(measured.cos(), measured.sin()).transpose()
            }
            // C̃ ≈ Cᵀ − D (15)-(16).
            AngleTreatment::FirstOrder => {
                let d = self.angle_error;
                let o = R::zero();
                let dm = Matrix3::new(d * s, o, d * c, o, o, o, -(d * c), o, d * s);
                to_block.transpose() - dm
            }
        };
        (to_block, back)
    }
}
