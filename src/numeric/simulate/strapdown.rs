//! A nonlinear strapdown simulation of the gyros on the block, to check
//! issue 18's first-order equations rather than assume them: nothing here
//! is linearised.
//!
//! - True motion: C(t) from a [`RatePlan`], the block's rate ω_rel from
//!   dC/dt = −[ω_rel ×]·C (`RateSegment::relative_rate`).
//! - Measured rate: ω̃ = ω_rel + (G1 + G2)·ω_rel + G0; measured specific
//!   force: f̃ = f_B + ΔA_B(f_B), f_B = C·A_P ([`block_error_numeric`]).
//! - Computed attitude: the block-to-P transform Ĉ starts at the true
//!   C(0)ᵀ and is propagated by Ĉ(t + τ) = Ĉ(t)·exp([ω̃·τ ×]), Rodrigues'
//!   formula, with ω̃ taken at the step's midpoint. Steps never straddle a
//!   segment boundary, and on a segment ω_rel (a fixed axis at a fixed
//!   rate) and hence ω̃ are constant, so this increment is the exact
//!   solution of dĈ/dt = Ĉ·[ω̃ ×], with no coning error: the simulation's
//!   only approximation is the quadrature of velocity and position within
//!   a step. (For a rate varying within a step the midpoint rule would be
//!   second order; it is not needed here.)
//! - Velocity and position errors: d(ΔV)/dt = Ĉ·f̃ − A_P, d(ΔS)/dt = ΔV,
//!   by Gauss–Legendre with [`STEP_NODES`] nodes inside each step, Ĉ at
//!   each node from the exact increment.
//! - Attitude error: ψ = the rotation vector of Ĉ·C_trueᵀ = Ĉ·C(T), the
//!   exact small rotation for which Ĉ = exp([ψ×])·C_trueᵀ (the issue's
//!   (I + [ψ×])·Cᵀ to first order). (Its axial part alone, sin|ψ|·ψ/|ψ|,
//!   differs by |ψ|³/6, which the scaling test sees as third order.)
//!
//! ```
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::proof::gyro_rate::GyroErrors;
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::numeric::proof::rate_plan::RatePlan;
//! use rotmod::numeric::simulate::strapdown::{StrapdownSteps, simulate_strapdown};
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.acceleration = [0.0, 9.81, 0.0];
//! let mut g = GyroErrors::<f64>::zero();
//! g.set_axis(Source::GyroBias, 2, 1e-6);
//! let plan = RatePlan::continuous(0.0, 100.0);
//! let e = simulate_strapdown(&p, &g, &plan, 100.0, StrapdownSteps::default()).unwrap();
//! assert!((e.attitude[2] - 1e-4).abs() < 1e-15);
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::numeric::proof::gyro_quadrature::{AttitudeErrors, GyroRunError};
use crate::numeric::proof::gyro_rate::{GyroErrors, RateSegment, vee};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::quadrature::gauss_legendre;
use crate::numeric::proof::rate_plan::{Piece, RatePlan};
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::proof::sources::block_error_numeric;
use crate::numeric::real::scalar::Number;

/// Gauss–Legendre nodes inside each step (degree 15: with steps of a few
/// degrees the rule's error is far below the second-order terms).
pub const STEP_NODES: usize = 8;

/// The step size: each step turns at most `degrees` and lasts at most
/// `seconds`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrapdownSteps {
    /// Largest turn per step, degrees.
    pub degrees: f64,
    /// Longest step, s.
    pub seconds: f64,
}

impl Default for StrapdownSteps {
    fn default() -> StrapdownSteps {
        StrapdownSteps {
            degrees: 2.0,
            seconds: 5.0,
        }
    }
}

/// [v×], the cross-product matrix.
fn cross_matrix<R: Number>(v: &Vector3<R>) -> Matrix3<R> {
    let o = R::zero();
    Matrix3::new(o, -v[2], v[1], v[2], o, -v[0], -v[1], v[0], o)
}

/// sin x / x, by its series below 1e-3 (five terms: the first left out,
/// x¹⁰/11!, is below 1e-37, double-double's rounding) and directly above.
fn sinc<R: Number>(x: R) -> R {
    if x.abs().to_f64() < 1e-3 {
        let x2 = x * x;
        let f = |n: f64| R::from_f64(n);
        R::one()
            - x2 / f(6.0)
                * (R::one() - x2 / f(20.0) * (R::one() - x2 / f(42.0) * (R::one() - x2 / f(72.0))))
    } else {
        x.sin() / x
    }
}

/// exp([v ×]) = I + sinc|v|·[v×] + ½·sinc²(|v|/2)·[v×]² (Rodrigues, with
/// 1 − cos x = 2 sin²(x/2) so that a tiny turn loses nothing).
pub fn rodrigues<R: Number>(v: &Vector3<R>) -> Matrix3<R> {
    let squared = v.dot(v);
    let mut x = R::from_f64(squared.to_f64().sqrt());
    if x.to_f64() > 0.0 {
        // One Newton step takes the f64 root to the type's precision.
        x = (x + squared / x) * R::from_f64(0.5);
    }
    let k = cross_matrix(v);
    let half = sinc(x * R::from_f64(0.5));
    Matrix3::identity() + k * sinc(x) + k * k * (half * half * R::from_f64(0.5))
}

/// The rotation vector φ of a rotation R = exp([φ×]) (|φ| < π): the axial
/// part vee(R) is sin|φ|·φ/|φ| and (tr R − 1)/2 is cos|φ|; |φ| from the
/// f64 atan2, refined by one Newton step in `R`.
pub fn rotation_vector<R: Number>(rotation: &Matrix3<R>) -> Vector3<R> {
    let axial = vee(rotation);
    let sine_squared = axial.dot(&axial);
    if sine_squared.to_f64() == 0.0 {
        return axial;
    }
    let mut sine = R::from_f64(sine_squared.to_f64().sqrt());
    sine = (sine + sine_squared / sine) * R::from_f64(0.5);
    let cosine = (rotation.trace() - R::one()) * R::from_f64(0.5);
    let mut angle = R::from_f64(sine.to_f64().atan2(cosine.to_f64()));
    // sin(φ − φ₀) = sin φ cos φ₀ − cos φ sin φ₀ ≈ φ − φ₀.
    let (c, s) = angle.cos_sin();
    angle += sine * c - cosine * s;
    axial * (angle / sine)
}

/// The steps of a piece of `run` s on `segment`: each turns at most
/// `steps.degrees` and lasts at most `steps.seconds`, at least one. The
/// turn is the larger of the block's and of the gyro rate error's, since
/// the resolved force turns at both: an error of the gyros beyond the
/// table's rate (absurd, but given) shortens the steps rather than
/// aliasing them.
fn steps_in<R: Number>(
    segment: &RateSegment<R>,
    gyro: &GyroErrors<R>,
    run: R,
    steps: StrapdownSteps,
) -> f64 {
    let rate = segment.relative_rate(R::zero());
    let error = gyro.rate_error(&rate).map(|x| x.to_f64()).norm();
    let turned = (segment.angular_rate().abs().to_f64().max(error) * run.to_f64()).to_degrees();
    (turned / steps.degrees)
        .ceil()
        .max((run.to_f64() / steps.seconds).ceil())
        .max(1.0)
}

/// The steps [`simulate_strapdown`] takes over `duration` s of `plan` with
/// the gyro errors `gyro`: its work, known before it runs.
pub fn step_count<R: Number>(
    plan: &RatePlan<R>,
    gyro: &GyroErrors<R>,
    duration: R,
    steps: StrapdownSteps,
) -> f64 {
    plan.pieces(duration)
        .map(|piece| steps_in(piece.segment, gyro, piece.run, steps))
        .sum()
}

/// ψ(T), ΔV(T), ΔS(T) of the nonlinear strapdown run of `plan` for
/// `duration` s with the accelerometer errors of `accel` (`accel.rate`
/// unused: the plan sets the motion) and the gyro errors `gyro`, the gyros
/// on the block. An error for Δφ ≠ 0 (no angle sensor here) and for a
/// negative or non-finite duration.
pub fn simulate_strapdown<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    plan: &RatePlan<R>,
    duration: R,
    steps: StrapdownSteps,
) -> Result<AttitudeErrors<R>, GyroRunError> {
    let total = duration.to_f64();
    if !(total.is_finite() && total >= 0.0) {
        return Err(ScheduleRunError::Duration { value: total }.into());
    }
    let dphi = accel.angle_error.to_f64();
    if dphi != 0.0 {
        return Err(GyroRunError::AngleError { value: dphi });
    }
    let rule = gauss_legendre::<R>(STEP_NODES);
    let half = R::from_f64(0.5);
    let a = Vector3::from(accel.acceleration);
    let mut truth = plan.segments()[0].orientation(R::zero());
    let mut computed = truth.transpose();
    let (mut velocity, mut position) = (Vector3::<R>::zeros(), Vector3::<R>::zeros());
    for Piece {
        start,
        segment,
        run,
    } in plan.pieces(duration)
    {
        let count = steps_in(segment, gyro, run, steps);
        let h = run / R::from_f64(count);
        for j in 0..count as usize {
            let from = R::from_f64(j as f64) * h;
            let true_rate = segment.relative_rate(from + h * half);
            let measured = true_rate + gyro.rate_error(&true_rate);
            let (mut dv, mut ds) = (Vector3::zeros(), Vector3::zeros());
            for &(x, w) in &rule {
                let tau = (x + R::one()) * half * h;
                let weight = w * half * h;
                let force = segment.orientation(from + tau) * start * a;
                let sensed = force + block_error_numeric(accel, &force);
                let resolved = computed * rodrigues(&(measured * tau)) * sensed;
                let error = resolved - a;
                dv += error * weight;
                ds += error * (weight * (h - tau));
            }
            position += velocity * h + ds;
            velocity += dv;
            computed *= rodrigues(&(measured * h));
        }
        truth = segment.orientation(run) * start;
    }
    let psi = rotation_vector(&(computed * truth));
    let arr = |v: Vector3<R>| [v[0], v[1], v[2]];
    Ok(AttitudeErrors {
        attitude: arr(psi),
        velocity: arr(velocity),
        position: arr(position),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rodrigues_is_orthogonal_and_its_small_angles_are_smooth() {
        // exp([v×]) is a rotation: ‖RᵀR − I‖ below 1e-15 (roundings).
        // Below the series switch (|v| < 1e-3) the series is sin x / x to
        // f64 rounding.
        for v in [Vector3::new(0.3, -1.2, 0.7), Vector3::new(1e-9, 0.0, -2e-9)] {
            let r = rodrigues(&v);
            assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-15);
            // Its axis is v: R·v = v.
            assert!((r * v - v).norm() < 1e-15);
        }
        for x in [0.9e-3_f64, 1e-5, 0.0] {
            let direct = if x == 0.0 { 1.0 } else { x.sin() / x };
            assert!((sinc(x) - direct).abs() < 2e-16, "{x}");
        }
        // The rotation vector inverts Rodrigues: 1e-15 (roundings).
        for v in [Vector3::new(0.3, -1.2, 0.7), Vector3::new(1e-9, 0.0, -2e-9)] {
            assert!((rotation_vector(&rodrigues(&v)) - v).norm() < 1e-15 * v.norm().max(1e-9));
        }
        // A quarter turn about z maps x to y.
        let quarter = rodrigues(&Vector3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
        assert!((quarter * Vector3::x() - Vector3::y()).norm() < 1e-15);
    }
}
