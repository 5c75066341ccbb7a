//! ΔV(T), ΔS(T) by Gauss–Legendre quadrature, piecewise over the segments
//! of a rotation schedule, continuous rotation being the one-segment case
//! ([`integrate`]); independent of the symbolic engine.
//!
//! The error resolved into the instrument frame is ΔA_P = C̃·(K·C·A_P + K0)
//! for the paper's model (17) and C̃·((I + K)·C·A_P + K0) − A_P for the
//! complete one, K = K1 + K2 and K0 read from the numeric error sources
//! ([`IntegrandParts`], the proof's one integrand), C and C̃ from
//! [`ScheduleOrientation`]. ΔV(T) = ∫₀ᵀ ΔA_P dt and
//! ΔS(T) = ∫₀ᵀ (T − t)·ΔA_P dt.
//!
//! **Nodes per segment.** The proof's one segment walk
//! ([`segment_walk`](crate::numeric::proof::segment_walk)): a dwell exact
//! from one value, a turn 24 nodes per piece of at most 360°.
//!
//! **Any number of cycles.** Cycle k has C = C₀(τ)·Pₖ and C̃ = Pₖᵀ·C̃₀(τ),
//! Pₖ = R_cᵏ, so ΔA_P = Pₖᵀ·(M(τ)·Pₖ·A_P + g(τ)) with M = C̃₀KC₀ (paper) or
//! C̃₀(I + K)C₀ − I (complete) and g = C̃₀K0. The quadrature therefore runs
//! once over cycle 0 for the moments ∫τ^i·M, ∫τ^i·g (and once over the
//! last, partial cycle), and the cycles are summed with 3×3 algebra through
//! the error-state system ([`cycle_sum`](crate::numeric::proof::cycle_sum):
//! its free response, with the power sums of the levers T − kT_c):
//! - R_c = I (exactly, every turn a multiple of 90°): all cycles alike,
//!   their levers' power sums in closed form (continuous rotation among
//!   them, a period being its cycle): O(1);
//! - R_c of exact order n ≤ 4 (quarter turns): the cycles grouped by
//!   k mod n, the super-cycle: O(n);
//! - otherwise (R_c of unknown or infinite order): cycle by cycle, at a
//!   cost of two 3×3 matrix products and four matrix–vector products per
//!   cycle, no integrand evaluation. R_cᵏ carries ~k roundings, as R_cᵏ by
//!   squaring would: R_c itself is known to a rounding, and its angle's
//!   error is multiplied by k (so ~1e-13 after 10³ cycles in f64, 1e-29 in
//!   double-double).
//!
//! [`Parameters::rate`] is not used: the schedule sets the rates.
//!
//! ```
//! use rotmod::model::frames::{AngleTreatment, Model};
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! use rotmod::model::schedule::{Schedule, Stage};
//! use rotmod::numeric::proof::schedule_quadrature::integrate_schedule;
//! let turn = |angle| Stage { axis: Axis::Y, angle, duration: 30.0, dwell_before: 30.0, dwell_after: 30.0 };
//! let s = Schedule::new(vec![turn(180.0), turn(-180.0), turn(-180.0), turn(180.0)]).unwrap();
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.set_axis(Source::Bias, 0, 0.01);
//! let (dv, _) = integrate_schedule(&p, &s, Model::Paper, AngleTreatment::Exact, 360.0).unwrap();
//! assert!(dv[0].abs() < 1e-15); // a horizontal bias leaves no velocity error over a cycle
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::{AngleTreatment, Model};
use crate::model::propagation::{Drive, ErrorState, ErrorStateSystem, Gain};
use crate::model::schedule::{Motion, Schedule};
use crate::numeric::proof::cycle_sum::{progression_powers, states_from_cycles};
use crate::numeric::proof::integrand::{IntegrandParts, error_matrices};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::schedule_orientation::{ScheduleOrientation, ScheduleRunError};
use crate::numeric::proof::segment_walk::{Span, walk};
use crate::numeric::real::scalar::Number;

/// ∫τ^i·M and ∫τ^i·g over part of cycle 0 (τ from the cycle's start), i
/// below the number of states of the system.
#[derive(Clone, Debug)]
struct Moments<R: Number> {
    m: Vec<Matrix3<R>>,
    g: Vec<Vector3<R>>,
}

/// The integrand over cycle 0: the sources as (K, K0), the model.
struct Integrand<R: Number> {
    errors: (Matrix3<R>, Vector3<R>),
    model: Model,
}

impl<R: Number> Integrand<R> {
    /// The moments over [0, upto] of cycle 0 (upto ≤ T_c), through the
    /// proof's one segment walk.
    fn moments(&self, orientation: &ScheduleOrientation<R>, upto: R, powers: usize) -> Moments<R> {
        let mut out = Moments {
            m: vec![Matrix3::zeros(); powers],
            g: vec![Vector3::zeros(); powers],
        };
        let segments = orientation.segments();
        let spans = segments.iter().map(|s| Span {
            start: s.start,
            length: s.length,
            turns: match s.motion {
                Motion::Dwell => None,
                Motion::Turn { angle, .. } => Some(angle.abs() / 360.0),
            },
        });
        walk(spans, upto, powers, |j, local, weights| {
            // (M, g) of ΔA_P = M·A_P + g at this time.
            let (c, back) = segments[j].at(local);
            let parts = IntegrandParts::new(&c, &back, &self.errors, self.model);
            for (i, &w) in weights.iter().enumerate() {
                out.m[i] += parts.m * w;
                out.g[i] += parts.g * w;
            }
        });
        out
    }
}

/// ΔV(T), ΔS(T) for `schedule`, T = `duration` s, by piecewise
/// Gauss–Legendre quadrature in `R` (`f64` or
/// [`DoubleDouble`](crate::numeric::real::dd::DoubleDouble)). `p.rate` is not
/// used (the stages set the rates); `p.angle_error` is Δφ, which must be 0
/// unless every stage turns about y. An error for that, and for a negative
/// or non-finite duration.
pub fn integrate_schedule<R: Number>(
    p: &Parameters<R>,
    schedule: &Schedule,
    model: Model,
    angle: AngleTreatment,
    duration: R,
) -> Result<([R; 3], [R; 3]), ScheduleRunError> {
    integrate_cycles(p, schedule, model, angle, duration, true)
}

/// [`integrate_schedule`], with the grouping by the order of R_c on or off
/// (off: cycle by cycle, for the test that holds the two equal).
fn integrate_cycles<R: Number>(
    p: &Parameters<R>,
    schedule: &Schedule,
    model: Model,
    angle: AngleTreatment,
    duration: R,
    grouped: bool,
) -> Result<([R; 3], [R; 3]), ScheduleRunError> {
    let total = duration.to_f64();
    if !(total.is_finite() && total >= 0.0) {
        return Err(ScheduleRunError::Duration { value: total });
    }
    let orientation = ScheduleOrientation::new(schedule, p.angle_error, angle)?;
    Ok(integrate_orientation(
        p,
        &orientation,
        model,
        duration,
        grouped,
    ))
}

/// ΔV(T), ΔS(T) under continuous rotation at `p.rate` (ω = 0: the static
/// block), T = `duration` s: the one-segment case of the schedule's
/// quadrature, a turn of 360° about y per period 2π/|ω| (or one dwell of T
/// for ω = 0), C̃ of (14) exact or to first order (15)-(16). Each whole
/// period gets the same [`NODES`](crate::numeric::proof::quadrature::NODES) nodes in local time, so ωt is reduced
/// exactly and no large trigonometric argument appears; the periods are
/// summed in closed form. An error for a negative or non-finite duration.
///
/// ```
/// use rotmod::numeric::proof::parameters::Parameters;
/// use rotmod::model::sources::Source;
/// use rotmod::numeric::proof::schedule_quadrature::integrate;
/// use rotmod::model::frames::{AngleTreatment, Model};
/// let mut p = Parameters::<f64>::zero(0.63);
/// p.set_axis(Source::Bias, 0, 0.023);
/// let whole = 10.0 * std::f64::consts::TAU / 0.63;
/// let (dv, _) = integrate(&p, Model::Paper, AngleTreatment::Exact, whole).unwrap();
/// assert!(dv[0].abs() < 1e-14); // a bias in the plane leaves no velocity error over whole periods
/// ```
pub fn integrate<R: Number>(
    p: &Parameters<R>,
    model: Model,
    angle: AngleTreatment,
    duration: R,
) -> Result<([R; 3], [R; 3]), ScheduleRunError> {
    let total = duration.to_f64();
    if !(total.is_finite() && total >= 0.0) {
        return Err(ScheduleRunError::Duration { value: total });
    }
    if total == 0.0 {
        // A static block's one dwell would be empty.
        let zero = [R::zero(); 3];
        return Ok((zero, zero));
    }
    let orientation = ScheduleOrientation::continuous(p.rate, p.angle_error, angle, duration);
    Ok(integrate_orientation(
        p,
        &orientation,
        model,
        duration,
        true,
    ))
}

/// The quadrature over the cycles of `orientation` up to T = `duration`
/// (finite, ≥ 0), grouped by the order of R_c when `grouped`; the cycles
/// summed through the error-state system ([`states_from_cycles`]).
fn integrate_orientation<R: Number>(
    p: &Parameters<R>,
    orientation: &ScheduleOrientation<R>,
    model: Model,
    duration: R,
    grouped: bool,
) -> ([R; 3], [R; 3]) {
    let system = ErrorStateSystem::ACCELEROMETERS;
    let powers = system.states.len();
    let integrand = Integrand {
        errors: error_matrices(p),
        model,
    };
    let zero = R::zero();
    let cycle = orientation.cycle();
    // Whole cycles and the rest, 0 ≤ rest < T_c despite the division's rounding.
    let mut whole = (duration / cycle).to_f64().floor().max(0.0) as u64;
    let mut rest = duration - R::from_f64(whole as f64) * cycle;
    if rest < zero && whole > 0 {
        whole -= 1;
        rest += cycle;
    } else if rest >= cycle {
        whole += 1;
        rest -= cycle;
    }
    let a = Vector3::from(p.acceleration);
    let mut states = vec![Vector3::zeros(); powers];
    // Cycles with start matrix P and levers' power sums `levers`: on each
    // ΔA_P = Pᵀ·(M(τ)·P·A_P + g(τ)), so its moments are Pᵀ(M_i·P·A_P + g_i).
    let mut add = |m: &Moments<R>, p: &Matrix3<R>, levers: &[R]| {
        let b = p * a;
        let pt = p.transpose();
        let input: Vec<Vector3<R>> =
            m.m.iter()
                .zip(&m.g)
                .map(|(mi, gi)| pt * (mi * b + gi))
                .collect();
        let out = states_from_cycles(
            &system,
            |drive| match drive {
                Drive::Acceleration => Some(input.clone()),
                Drive::AngularRate => None,
            },
            levers,
            |gain, y| match gain {
                Gain::Identity => *y,
                Gain::CrossAcceleration => y.cross(&a),
            },
        );
        for (s, o) in states.iter_mut().zip(out) {
            *s += o;
        }
    };
    if whole > 0 {
        let full = integrand.moments(orientation, cycle, powers);
        let order = if grouped { orientation.order() } else { None };
        match order {
            // Residue classes k = j + n·i, i < c_j: levers T − jT_c − i·nT_c,
            // their power sums in closed form, so the cost is the same for
            // any number of cycles (continuous rotation is order 1). The
            // counts are carried in `R`, not in u64 products, which
            // overflowed past 4e9 cycles (verify --numeric --periods 1e12).
            Some(order) => {
                for j in 0..(order as u64).min(whole) {
                    let c = (whole - j - 1) / order as u64 + 1;
                    let first = duration - cycle * R::from_f64(j as f64);
                    let step = cycle * R::from_f64(order as f64);
                    let levers = progression_powers(first, step, R::from_f64(c as f64), powers);
                    add(&full, &orientation.cycle_start(j), &levers);
                }
            }
            None => {
                let net = orientation.net_rotation();
                let mut start = Matrix3::identity();
                for c in 0..whole {
                    let lever = duration - R::from_f64(c as f64) * cycle;
                    add(
                        &full,
                        &start,
                        &progression_powers(lever, zero, R::one(), powers),
                    );
                    start *= net;
                }
            }
        }
    }
    if rest > zero {
        let partial = integrand.moments(orientation, rest, powers);
        let levers = progression_powers(rest, zero, R::one(), powers);
        add(&partial, &orientation.cycle_start(whole), &levers);
    }
    let arr = |v: Vector3<R>| [v[0], v[1], v[2]];
    (
        arr(states[system.index(ErrorState::Velocity)]),
        arr(states[system.index(ErrorState::Position)]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;
    use crate::model::schedule::Stage;
    use crate::model::sources::Source;

    #[test]
    fn the_super_cycle_equals_cycle_by_cycle() {
        // A quarter turn about z (order 4), 300 cycles and a half, summed by
        // residue class and cycle by cycle: the same numbers in another
        // order, so 1e-13 relative (f64 roundings of 300 terms).
        let s = Schedule::new(vec![Stage {
            axis: Axis::Z,
            angle: 90.0,
            duration: 10.0,
            dwell_before: 2.0,
            dwell_after: 3.0,
        }])
        .unwrap();
        let mut p = Parameters::<f64>::zero(0.0);
        p.set_axes(Source::Bias, [0.01, 0.002, -0.003]);
        p.set_axes(Source::ScaleFactor, [3e-4, -2e-4, 1.5e-4]);
        p.acceleration = [0.05, 9.81, -0.03];
        let t = 300.0 * 15.0 + 7.5;
        for model in [Model::Paper, Model::Complete] {
            let run = |grouped| {
                integrate_cycles(&p, &s, model, AngleTreatment::Exact, t, grouped).unwrap()
            };
            let ((v1, s1), (v2, s2)) = (run(true), run(false));
            let scale = |x: &[f64; 3]| x.iter().map(|e| e.abs()).fold(0.0, f64::max);
            for i in 0..3 {
                assert!(
                    (v1[i] - v2[i]).abs() < 1e-13 * scale(&v1),
                    "{model:?} {v1:?} {v2:?}"
                );
                assert!(
                    (s1[i] - s2[i]).abs() < 1e-13 * scale(&s1),
                    "{model:?} {s1:?} {s2:?}"
                );
            }
        }
    }

    #[test]
    fn a_bad_duration_is_an_error() {
        let s = Schedule::new(vec![Stage {
            axis: Axis::Y,
            angle: 90.0,
            duration: 1.0,
            dwell_before: 0.0,
            dwell_after: 0.0,
        }])
        .unwrap();
        let p = Parameters::<f64>::zero(0.0);
        let rotating = Parameters::<f64>::zero(0.63);
        for (bad, text) in [(-1.0, "-1"), (f64::NAN, "NaN"), (f64::INFINITY, "inf")] {
            let expected =
                format!("run.duration = {text}: must be a finite number of seconds >= 0");
            let err = integrate_schedule(&p, &s, Model::Paper, AngleTreatment::Exact, bad);
            assert_eq!(err.unwrap_err().to_string(), expected);
            // Continuous rotation and the static block alike (before, a
            // negative T gave zeros or a negative-length segment silently).
            for q in [&p, &rotating] {
                let err = integrate(q, Model::Paper, AngleTreatment::Exact, bad);
                assert_eq!(err.unwrap_err().to_string(), expected);
            }
        }
    }
}
