//! The gyro channel of a rotation schedule, exactly (issue 18), for both
//! mounts: ψ, ΔV and ΔS from the gyros alone at the end of one cycle and
//! of the super-cycle (after which C = I), and the growth law over N
//! super-cycles, all read from [`ErrorStateSystem::GYROSCOPES`].
//!
//! The platform mount's gyros are fixed in P and see no rate: ψ̇ = G0 on
//! every segment whatever the schedule does, so its shape is one and the
//! same and its ψ is not resolved through C_s. The accelerometers of that
//! mount (through C̃ with Δφ, [`derive_schedule`]) add by linearity.
//!
//! On a segment from C_s turning about a at rate w, C(τ) = R_a(wτ)·C_s,
//! ω_rel = −w·e_a ([`relative_rate`], the same for every C_s), Δω_O is
//! constant and ψ̇ = C_sᵀ·R_a(wτ)ᵀ·Δω_O. So each shape (a dwell, a turn
//! about x, y, z) gives ψ_shape(τ) = ∫R_aᵀΔω_O and its two integrals
//! Ψ₁, Ψ₂ once; the segment's own errors at its end are C_sᵀψ_shape(d),
//! (C_sᵀΨ₁(d)) × A_P and (C_sᵀΨ₂(d)) × A_P, and the start is carried by
//! the system's free response Φ(d). Over N super-cycles of P seconds,
//! Σ_{k<N} Φ(kP)·x_P ([`GyroScheduleDerivation::after_super_cycles`]):
//! ψ(NP) = N·ψ_P, ΔV(NP) = N·ΔV_P + P·N(N−1)/2·ψ_P × A_P,
//! ΔS(NP) = N·ΔS_P + P·N(N−1)/2·ΔV_P + P²·N(N−1)(2N−1)/12·ψ_P × A_P.

use nalgebra::{Matrix3, Vector3};
use num_traits::ToPrimitive;

use crate::algebra::expr::Expr;
use crate::algebra::rational::Rational;
use crate::algebra::symbol::{Axis, Var};
use crate::model::frames::{AngleTreatment, Model, acceleration_vector};
use crate::model::gyro::{Mount, angular_rate_error, relative_rate};
use crate::model::propagation::{ErrorState, ErrorStateSystem, Gain};
use crate::model::schedule::Schedule;
use crate::model::schedule::derivation::{ExactSegment, at_end, derive_schedule};
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::model::schedule::shapes::rotation;
use crate::model::signal::Signal;
use crate::model::sources::Source;

/// ψ, ΔV, ΔS (in the order of the system's states: see `state`).
pub type GyroStates = Vec<Vector3<Expr>>;

/// The gyro-induced errors of a schedule.
#[derive(Clone, Debug, PartialEq)]
pub struct GyroScheduleDerivation {
    /// Where the gyros sit.
    pub mount: Mount,
    /// Seconds in one cycle.
    pub cycle: Rational,
    /// n: the cycles after which C = I again.
    pub cycles_to_identity: usize,
    /// The states after one cycle, from zero.
    pub cycle_end: GyroStates,
    /// The states after the super-cycle of n cycles, from zero.
    pub super_cycle_end: GyroStates,
}

/// ψ_shape, Ψ₁, Ψ₂ of a shape from C = I, in its local time (the
/// platform mount's: of G0 alone, whatever the shape).
pub fn shape_signals(axis: Option<Axis>, mount: Mount) -> [Vector3<Signal>; 3] {
    let turn = match axis {
        None => Matrix3::identity(),
        Some(a) => rotation(a, Signal::cos(1), Signal::sin(1)),
    };
    let drive = match mount {
        Mount::Block => {
            let rate = relative_rate(&turn).expect("a turn is a rotation");
            turn.transpose() * angular_rate_error(&rate)
        }
        Mount::Platform => angular_rate_error(&Vector3::from_element(Signal::default())),
    };
    let psi = drive.map(|x| x.integral());
    let first = psi.map(|x| x.integral());
    let second = first.map(|x| x.integral());
    [psi, first, second]
}

/// Φ(d)·x for the gyro system, exactly.
fn carry(x: &GyroStates, length: &Rational) -> GyroStates {
    let a = acceleration_vector();
    ErrorStateSystem::GYROSCOPES.free_response(
        x.clone(),
        |p, q| {
            for (p, q) in p.iter_mut().zip(<[Expr; 3]>::from(q)) {
                *p += q;
            }
        },
        |gain, y, k| {
            let d = Expr::constant(length / Rational::from_integer(k.into()));
            let y = match gain {
                Gain::Identity => y.clone(),
                Gain::CrossAcceleration => y.cross(&a),
            };
            y.map(|e| e * &d)
        },
    )
}

/// (k, M) of a turn by k·π/M for a rate `rate` = c·π over `length` s.
fn turn_of(rate: &Expr, length: &Rational) -> (i64, u32) {
    let c = rate
        .coefficient(&Var::Pi, 1)
        .as_constant()
        .expect("a rate is a rational times pi");
    let half_turns = c * length;
    let denominator = half_turns.denom().to_u64().expect("a small field");
    let m = num_integer::Integer::lcm(&2u64, &denominator);
    let k = (half_turns * Rational::from_integer(m.into())).to_integer();
    let period = num_bigint::BigInt::from(2 * m);
    let k = ((k % &period) + &period) % &period;
    (
        k.to_i64().expect("0 <= k < 2M"),
        u32::try_from(m).expect("a small field"),
    )
}

/// A shape's signal `v` (ψ_shape, Ψ₁ or Ψ₂ of [`shape_signals`]) at the
/// end of `segment`, in P, exact: the block's gyros are turned by C_s from
/// the shape's C = I, the platform's are in P already.
pub fn segment_end_in_p(
    segment: &ExactSegment,
    v: &Vector3<Signal>,
    mount: Mount,
) -> Vector3<Expr> {
    let turn = segment
        .rate
        .as_ref()
        .map_or((0, 2), |w| turn_of(w, &segment.length));
    let end = v.map(|s| at_end(&s, &segment.length, segment.rate.as_ref(), turn));
    match mount {
        Mount::Block => segment.orientation.transpose() * end,
        Mount::Platform => end,
    }
}

impl GyroScheduleDerivation {
    /// Derives the gyro channel of `schedule`, mount "block" (no angle
    /// sensor, so Δφ = 0).
    pub fn new(schedule: &Schedule) -> Result<GyroScheduleDerivation, ScheduleDerivationError> {
        Self::with_mount(schedule, Mount::Block)
    }

    /// Derives the gyro channel of `schedule` with the gyros on `mount`.
    pub fn with_mount(
        schedule: &Schedule,
        mount: Mount,
    ) -> Result<GyroScheduleDerivation, ScheduleDerivationError> {
        // The segments and shapes alone are read: the accelerometer errors
        // of this call are not the gyros' (Δφ does not enter them).
        let d = derive_schedule(schedule, Model::Complete, AngleTreatment::Exact, 0.0)?;
        let system = ErrorStateSystem::GYROSCOPES;
        let a = acceleration_vector();
        let shapes: Vec<[Vector3<Signal>; 3]> = d
            .shapes
            .iter()
            .map(|s| shape_signals(s.axis, mount))
            .collect();
        let per_cycle = d.segments.len() / d.cycles_to_identity;
        let mut x: GyroStates = vec![Vector3::from_element(Expr::zero()); system.states.len()];
        let mut cycle_end = None;
        for (j, segment) in d.segments.iter().enumerate() {
            let [psi, first, second] = &shapes[segment.shape];
            let at = |v| segment_end_in_p(segment, v, mount);
            let mut own: GyroStates = vec![Vector3::from_element(Expr::zero()); 3];
            own[system.index(ErrorState::Attitude)] = at(psi);
            own[system.index(ErrorState::Velocity)] = at(first).cross(&a);
            own[system.index(ErrorState::Position)] = at(second).cross(&a);
            let carried = carry(&x, &segment.length);
            x = carried.iter().zip(&own).map(|(c, o)| c + o).collect();
            if j + 1 == per_cycle {
                cycle_end = Some(x.clone());
            }
        }
        Ok(GyroScheduleDerivation {
            mount,
            cycle: d.cycle.clone(),
            cycles_to_identity: d.cycles_to_identity,
            cycle_end: cycle_end.expect("a cycle has segments"),
            super_cycle_end: x,
        })
    }

    /// `state` of `states`.
    pub fn state(states: &GyroStates, state: ErrorState) -> &Vector3<Expr> {
        &states[ErrorStateSystem::GYROSCOPES.index(state)]
    }

    /// The super-cycle's length P, s.
    pub fn super_cycle(&self) -> Rational {
        &self.cycle * Rational::from_integer(self.cycles_to_identity.into())
    }

    /// The states after `n` super-cycles: Σ_{k<n} Φ(kP)·x_P, the growth
    /// law read from the system (weights Σ_k (kP)^p/p!).
    pub fn after_super_cycles(&self, n: u64) -> GyroStates {
        let system = ErrorStateSystem::GYROSCOPES;
        let p = self.super_cycle();
        let count = Rational::from_integer(n.into());
        let one = Rational::from_integer(1.into());
        let two = Rational::from_integer(2.into());
        // Σ_{k<n} k^q for q = 0, 1, 2, then the weights Σ(kP)^q/q!.
        let sums = [
            count.clone(),
            &count * (&count - &one) / &two,
            &count * (&count - &one) * (&count * &two - &one) / Rational::from_integer(6.into()),
        ];
        let weights = [sums[0].clone(), &sums[1] * &p, &sums[2] * &p * &p / &two];
        let a = acceleration_vector();
        system.weighted_response(
            &self.super_cycle_end,
            |gain, y| match gain {
                Gain::Identity => y.clone(),
                Gain::CrossAcceleration => y.cross(&a),
            },
            |y, q| y.map(|e| e * Expr::constant(weights[q as usize].clone())),
            |u, v| u + v,
        )
    }

    /// Per gyro parameter, its coefficient in ψ, ΔV, ΔS of `states`.
    pub fn per_parameter(states: &GyroStates) -> Vec<(Var, [Vector3<Expr>; 3])> {
        Source::GYROSCOPES
            .iter()
            .flat_map(|s| s.symbols())
            .map(|v| {
                let forms = [
                    ErrorState::Attitude,
                    ErrorState::Velocity,
                    ErrorState::Position,
                ]
                .map(|s| Self::state(states, s).map(|e| e.coefficient(&v, 1)));
                (v, forms)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::schedule::Stage;

    fn four_stage() -> Schedule {
        let turn = |angle| Stage {
            axis: Axis::Y,
            angle,
            duration: 30.0,
            dwell_before: 30.0,
            dwell_after: 30.0,
        };
        Schedule::new(vec![turn(180.0), turn(-180.0), turn(-180.0), turn(180.0)]).unwrap()
    }

    #[test]
    fn the_growth_law_is_the_super_cycles_carried() {
        // Three super-cycles by the law equal the super-cycle's end
        // carried twice more and added: exact equality of forms.
        let d = GyroScheduleDerivation::new(&four_stage()).unwrap();
        let p = d.super_cycle();
        let mut x = d.super_cycle_end.clone();
        for _ in 0..2 {
            x = carry(&x, &p)
                .iter()
                .zip(&d.super_cycle_end)
                .map(|(c, o)| c + o)
                .collect();
        }
        assert_eq!(d.after_super_cycles(3), x);
        assert_ne!(d.after_super_cycles(2), x);
    }

    #[test]
    fn the_platform_mount_integrates_the_bias_alone() {
        // ψ̇ = G0 in P: ψ(T_c) = G0·T_c, ΔV = G0×A_P·T_c²/2, whatever the
        // turns, and no scale or non-orthogonality term.
        let d = GyroScheduleDerivation::with_mount(&four_stage(), Mount::Platform).unwrap();
        let psi = GyroScheduleDerivation::state(&d.cycle_end, ErrorState::Attitude);
        assert_eq!(
            psi.map(|e| e.to_string()),
            Vector3::new("360*G0x", "360*G0y", "360*G0z").map(String::from)
        );
        let dv = GyroScheduleDerivation::state(&d.cycle_end, ErrorState::Velocity);
        assert_eq!(dv[0].to_string(), "-64800*a_y*G0z + 64800*a_z*G0y");
    }

    #[test]
    fn the_rotation_axis_bias_accumulates() {
        // G0y: the y gyro's bias, on the axis of every turn, is never
        // modulated: ψ_y = G0y·T_c after a cycle.
        let d = GyroScheduleDerivation::new(&four_stage()).unwrap();
        let psi = GyroScheduleDerivation::state(&d.cycle_end, ErrorState::Attitude);
        assert_eq!(
            psi[1]
                .coefficient(&Source::GyroBias.at(Axis::Y), 1)
                .to_string(),
            "360"
        );
    }
}
