//! ψ(T), ΔV(T), ΔS(T) with the gyro errors, by Gauss–Legendre quadrature
//! in the working type (`f64` or double-double), independent of the
//! symbolic engine (issue 18's first-order model).
//!
//! Mount "block": dψ/dt = C(t)ᵀ·Δω_O(t), ψ(0) = 0, and
//! dΔV/dt = C(t)ᵀ(K1 + K2)C(t)·A_P + C(t)ᵀK0 + ψ × A_P, dΔS/dt = ΔV (no
//! angle sensor, so Δφ must be 0). Mount "platform": dψ/dt = G0, the
//! accelerometers resolved through C̃ with Δφ as today, plus ψ × A_P.
//!
//! The nested integrals reduce to single ones by Cauchy's formula:
//! with ψ̇ the rate of ψ, ∫₀ᵀψ dt = ∫₀ᵀ(T − u)·ψ̇(u) du and
//! ∫₀ᵀ(T − t)ψ(t) dt = ∫₀ᵀ(T − u)²/2·ψ̇(u) du, so
//! ΔV(T) = ΔV_acc(T) + (∫(T − u)ψ̇) × A_P and
//! ΔS(T) = ΔS_acc(T) + (∫(T − u)²/2·ψ̇) × A_P, the accelerometer parts
//! ΔV_acc, ΔS_acc from [`integrate`] or [`integrate_schedule`].
//!
//! On cycle k (start kT_c, C = C₀(τ)·Pₖ) ψ̇ = Pₖᵀ·C₀(τ)ᵀ·Δω_O(τ), so the
//! quadrature runs once over cycle 0 for m_j = ∫τʲ·C₀ᵀΔω_O (j = 0, 1, 2)
//! and once over the last, partial cycle; with L = T − kT_c the cycle adds
//! Pₖᵀm₀ to ψ, Pₖᵀ(L·m₀ − m₁) and Pₖᵀ(L²m₀ − 2L·m₁ + m₂)/2 to the two
//! levers: the powers of F of [`ErrorStateSystem::GYROSCOPES`], read from
//! it by the proof's one cycle sum
//! ([`cycle_sum`](crate::numeric::proof::cycle_sum)), cycles alike
//! (k equal modulo the order of R_c) summed in closed form. The moments come from the proof's one segment walk
//! ([`segment_walk`](crate::numeric::proof::segment_walk)), as the
//! accelerometers' do.
//!
//! ```
//! use rotmod::model::frames::{AngleTreatment, Model};
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::numeric::proof::gyro_quadrature::integrate_gyro;
//! let mut p = Parameters::<f64>::zero(0.0); // static
//! p.acceleration = [0.0, 9.81, 0.0];
//! let mut g = GyroErrors::<f64>::zero();
//! g.set_axis(Source::GyroBias, 0, 1e-6);
//! let e = integrate_gyro(&p, &g, GyroMount::Block, Model::Complete, AngleTreatment::Exact, 100.0).unwrap();
//! assert!((e.attitude[0] - 1e-4).abs() < 1e-18); // ψ = G0·T
//! assert!((e.velocity[2] - 1e-6 * 5000.0 * 9.81).abs() < 1e-15); // (G0 T²/2) × A_P
//! ```

use nalgebra::Vector3;

use crate::model::frames::{AngleTreatment, Model};
use crate::model::propagation::{Drive, ErrorState, ErrorStateSystem, Gain};
use crate::model::schedule::Schedule;
use crate::numeric::proof::cycle_sum::{progression_powers, states_from_cycles};
use crate::numeric::proof::gyro_rate::{GyroErrors, GyroMount};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::rate_plan::RatePlan;
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::proof::schedule_quadrature::integrate;
use crate::numeric::proof::schedule_quadrature::integrate_schedule;
use crate::numeric::proof::segment_walk::{Span, walk};
use crate::numeric::real::scalar::Number;

/// ψ(T), ΔV(T), ΔS(T).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttitudeErrors<R> {
    /// ψ, rad, instrument frame.
    pub attitude: [R; 3],
    /// ΔV, m/s.
    pub velocity: [R; 3],
    /// ΔS, m.
    pub position: [R; 3],
}

/// A gyro run that cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GyroRunError {
    /// Δφ ≠ 0 with the gyros on the block.
    #[error(
        "platform.angle_error = {value}: must be 0 with [gyroscopes] mount = \"block\"; a strapdown block has no angle sensor, its attitude comes from the gyros"
    )]
    AngleError {
        /// The angle error given, rad.
        value: f64,
    },
    /// A bad schedule or duration.
    #[error(transparent)]
    Schedule(#[from] ScheduleRunError),
}

/// ψ(T) and the gyro-induced ΔV(T), ΔS(T).
type Levers<R> = (Vector3<R>, Vector3<R>, Vector3<R>);

/// m₀, m₁, m₂ of C₀ᵀΔω_O over [0, upto] of cycle 0, through the proof's
/// one segment walk.
fn moments<R: Number>(plan: &RatePlan<R>, gyro: &GyroErrors<R>, upto: R) -> [Vector3<R>; 3] {
    let mut m = [Vector3::zeros(); 3];
    let segments = plan.segments();
    let spans = segments.iter().map(|s| Span {
        start: s.start,
        length: s.length,
        turns: s.axis.map(|_| (s.radians.abs() / R::tau()).to_f64()),
    });
    walk(spans, upto, 3, |j, local, weights| {
        let segment = &segments[j];
        // On a dwell ω_rel = 0: the rate of ψ is C_sᵀ·G0 throughout.
        let rate = match segment.axis {
            None => gyro.bias(),
            Some(_) => gyro.rate_error(&segment.relative_rate(local)),
        };
        let value = segment.orientation(local).transpose() * rate;
        for (mi, &w) in m.iter_mut().zip(weights) {
            *mi += value * w;
        }
    });
    m
}

/// ψ(T) and the gyro-induced ΔV(T), ΔS(T), from cycles whose drive ψ̇
/// has the moments `moments` and whose levers' power sums are `levers`,
/// through [`ErrorStateSystem::GYROSCOPES`] (ψ × A_P its coupling).
fn through_system<R: Number>(moments: Vec<Vector3<R>>, levers: &[R], a: &Vector3<R>) -> Levers<R> {
    let system = ErrorStateSystem::GYROSCOPES;
    let states = states_from_cycles(
        &system,
        |drive| match drive {
            Drive::AngularRate => Some(moments.clone()),
            // The accelerometers' part is integrate's (linearity).
            Drive::Acceleration => None,
        },
        levers,
        |gain, y| match gain {
            Gain::Identity => *y,
            Gain::CrossAcceleration => y.cross(a),
        },
    );
    let state = |s: ErrorState| states[system.index(s)];
    (
        state(ErrorState::Attitude),
        state(ErrorState::Velocity),
        state(ErrorState::Position),
    )
}

fn sum<R: Number>(a: Levers<R>, b: Levers<R>) -> Levers<R> {
    (a.0 + b.0, a.1 + b.1, a.2 + b.2)
}

/// ψ(T) and the gyro-induced ΔV, ΔS for gyros on the block: cycle k
/// drives ψ by Pₖᵀ·C₀ᵀΔω_O, and cycles with the same Pₖ (k alike modulo
/// the order of R_c, when it is known) are summed in closed form.
fn block_states<R: Number>(
    plan: &RatePlan<R>,
    gyro: &GyroErrors<R>,
    a: &Vector3<R>,
    duration: R,
) -> Levers<R> {
    let (whole, rest) = plan.split(duration);
    let zero = Vector3::zeros();
    let mut out = (zero, zero, zero);
    let rotated = |m: &[Vector3<R>; 3], k: u64| {
        let p = plan.cycle_start(k).transpose();
        m.iter().map(|x| p * x).collect::<Vec<_>>()
    };
    if whole > 0 {
        let full = moments(plan, gyro, plan.cycle());
        match plan.order() {
            Some(order) => {
                for j in 0..(order as u64).min(whole) {
                    let c = (whole - j - 1) / order as u64 + 1;
                    let first = duration - plan.cycle() * R::from_f64(j as f64);
                    let step = plan.cycle() * R::from_f64(order as f64);
                    let levers = progression_powers(first, step, R::from_f64(c as f64), 3);
                    out = sum(out, through_system(rotated(&full, j), &levers, a));
                }
            }
            None => {
                for k in 0..whole {
                    let lever = duration - R::from_f64(k as f64) * plan.cycle();
                    let levers = progression_powers(lever, R::zero(), R::one(), 3);
                    out = sum(out, through_system(rotated(&full, k), &levers, a));
                }
            }
        }
    }
    if rest > R::zero() {
        let partial = moments(plan, gyro, rest);
        let levers = progression_powers(rest, R::zero(), R::one(), 3);
        out = sum(out, through_system(rotated(&partial, whole), &levers, a));
    }
    out
}

/// ψ = G0·T and the gyro-induced ΔV, ΔS for gyros fixed in P: the whole
/// run one stretch of constant drive G0 (moments G0·T^{i+1}/(i+1)).
fn platform_states<R: Number>(gyro: &GyroErrors<R>, a: &Vector3<R>, duration: R) -> Levers<R> {
    let g0 = gyro.bias();
    let t = duration;
    let moments = (0..3)
        .map(|i| g0 * (t.powi(i + 1) / R::from_f64(f64::from(i + 1))))
        .collect();
    through_system(moments, &progression_powers(t, R::zero(), R::one(), 3), a)
}

/// Adds the gyro-induced ΔV, ΔS to the accelerometers'.
fn assemble<R: Number>(
    (velocity, position): ([R; 3], [R; 3]),
    (psi, v_gyro, s_gyro): Levers<R>,
) -> AttitudeErrors<R> {
    let v = Vector3::from(velocity) + v_gyro;
    let s = Vector3::from(position) + s_gyro;
    AttitudeErrors {
        attitude: [psi[0], psi[1], psi[2]],
        velocity: [v[0], v[1], v[2]],
        position: [s[0], s[1], s[2]],
    }
}

fn check<R: Number>(
    accel: &Parameters<R>,
    mount: GyroMount,
    duration: R,
) -> Result<(), GyroRunError> {
    let total = duration.to_f64();
    if !(total.is_finite() && total >= 0.0) {
        return Err(ScheduleRunError::Duration { value: total }.into());
    }
    let dphi = accel.angle_error.to_f64();
    if mount == GyroMount::Block && dphi != 0.0 {
        return Err(GyroRunError::AngleError { value: dphi });
    }
    Ok(())
}

/// ψ(T), ΔV(T), ΔS(T) under continuous rotation about y at `accel.rate`
/// (0: static), T = `duration` s. `model` and `angle` apply to the
/// accelerometers of the platform mount (with Δφ = 0, as the block mount
/// requires, both models are the same). An error for Δφ ≠ 0 with the
/// block mount, and for a negative or non-finite duration.
pub fn integrate_gyro<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    mount: GyroMount,
    model: Model,
    angle: AngleTreatment,
    duration: R,
) -> Result<AttitudeErrors<R>, GyroRunError> {
    check(accel, mount, duration)?;
    let a = Vector3::from(accel.acceleration);
    let levers = match mount {
        GyroMount::Block => block_states(
            &RatePlan::continuous(accel.rate, duration),
            gyro,
            &a,
            duration,
        ),
        GyroMount::Platform => platform_states(gyro, &a, duration),
    };
    let acc = integrate(accel, model, angle, duration)?;
    Ok(assemble(acc, levers))
}

/// [`integrate_gyro`] for a rotation schedule (`accel.rate` unused).
pub fn integrate_gyro_schedule<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    schedule: &Schedule,
    mount: GyroMount,
    model: Model,
    angle: AngleTreatment,
    duration: R,
) -> Result<AttitudeErrors<R>, GyroRunError> {
    check(accel, mount, duration)?;
    let a = Vector3::from(accel.acceleration);
    let levers = match mount {
        GyroMount::Block => block_states(&RatePlan::schedule(schedule)?, gyro, &a, duration),
        GyroMount::Platform => platform_states(gyro, &a, duration),
    };
    let acc = integrate_schedule(accel, schedule, model, angle, duration)?;
    Ok(assemble(acc, levers))
}
