//! The gyro channel on the symbolic side (issue 18): the block's rate
//! relative to the instrument frame derived from C, the gyro errors of the
//! registry's angular-rate families, and ψ, ΔV, ΔS from the error-state
//! system [`ErrorStateSystem::GYROSCOPES`] by its symbolic solver.
//!
//! - ω_rel is defined by dC/dt = −[ω_rel×]·C: ω_rel = −vee(dC/dt·Cᵀ),
//!   derived, not assumed: (0, −ω, 0) for (12) ([`relative_rate`]).
//! - Δω_O = (G1 + G2)·ω_rel + G0, the terms of [`Source::GYROSCOPES`].
//! - Mount "block": ψ̇ = C(t)ᵀ·Δω_O; mount "platform": ψ̇ = G0 (the gyros
//!   fixed in P see no rate). Then ΔV̇ = ΔA_P + ψ × A_P, ΔṠ = ΔV.
//!
//! `derive_gyro` gives the gyro-induced part alone (the accelerometer
//! drive left out): ψ, ΔV and ΔS are linear in the sources, so the whole
//! error is this plus the accelerometers' [`derive`](crate::model::derivation::derive)
//! (with Δφ = 0 for the block mount, which has no angle sensor).
//!
//! ```
//! use rotmod::algebra::symbol::Axis;
//! use rotmod::model::frames::Periods;
//! use rotmod::model::gyro::{GyroDerivation, Mount};
//! use rotmod::model::sources::Source;
//! let d = GyroDerivation::continuous(Mount::Block, Periods::Whole);
//! // A bias of the rotation-axis gyro: ψ_y grows as G0y·T, whole periods or not.
//! assert_eq!(d.attitude_at_end()[1].coefficient(&Source::GyroBias.at(Axis::Y), 1).to_string(), "T");
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::model::frames::{Convention, Periods, instrument_to_platform};
use crate::model::propagation::{Drive, ErrorState, ErrorStateSystem, integrate_drives};
use crate::model::signal::Signal;
use crate::model::sources::Source;
use crate::model::sources::block_error;

/// Where the gyros sit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mount {
    /// On the block, turning with the accelerometers (a rotary strapdown
    /// INS): no angle sensor, the attitude integrated from the gyros.
    Block,
    /// Fixed in P (the paper's stabilised platform), for comparison.
    Platform,
}

impl Mount {
    /// Its name in a scenario and in the output.
    pub fn name(self) -> &'static str {
        match self {
            Mount::Block => "block",
            Mount::Platform => "platform",
        }
    }
}

/// vee of a skew matrix: [v×] ↦ v, from the antisymmetric part (an exact
/// skew matrix has no other).
fn vee(m: &Matrix3<Signal>) -> Vector3<Signal> {
    let half = Signal::constant(Expr::constant(crate::algebra::rational::rational(1, 2)));
    Vector3::new(
        &(&m[(2, 1)] - &m[(1, 2)]) * &half,
        &(&m[(0, 2)] - &m[(2, 0)]) * &half,
        &(&m[(1, 0)] - &m[(0, 1)]) * &half,
    )
}

/// ω_rel = −vee(dC/dt·Cᵀ), block coordinates, for the orientation C(t).
/// `None` when dC/dt·Cᵀ is not skew (C not a rotation): the definition
/// dC/dt = −[ω_rel×]·C would not hold.
pub fn relative_rate(c: &Matrix3<Signal>) -> Option<Vector3<Signal>> {
    let rate = c.map(|x| x.derivative()) * c.transpose();
    let symmetric = (0..3).all(|i| (0..3).all(|j| (&rate[(i, j)] + &rate[(j, i)]).is_empty()));
    symmetric.then(|| vee(&rate).map(|x| -&x))
}

/// Δω_O = (G1 + G2)·ω_rel + G0: the gyro families' terms for the rate
/// `rate` in block coordinates.
pub fn angular_rate_error(rate: &Vector3<Signal>) -> Vector3<Signal> {
    block_error(&Source::GYROSCOPES, rate)
}

/// The gyro-induced errors, as signals in time.
#[derive(Clone, Debug, PartialEq)]
pub struct GyroDerivation {
    /// Whole periods or any T, for the values at the end of the run.
    pub periods: Periods,
    /// The mount.
    pub mount: Mount,
    /// ψ̇(t), the attitude error's drive.
    pub attitude_rate: Vector3<Signal>,
    /// ψ(t), rad.
    pub attitude: Vector3<Signal>,
    /// ΔV(t) from ψ × A_P, m/s.
    pub velocity: Vector3<Signal>,
    /// ΔS(t), m.
    pub position: Vector3<Signal>,
}

impl GyroDerivation {
    /// Under continuous rotation (12), C = R_y(ωt).
    ///
    /// **Panics** if the system is not nilpotent or (12) not a rotation,
    /// neither of which a change of input can cause.
    pub fn continuous(mount: Mount, periods: Periods) -> GyroDerivation {
        Self::from_orientation(
            mount,
            periods,
            &instrument_to_platform(Convention::default()),
        )
    }

    /// On a static platform (ω = 0, C = I): the forms have no ω to divide
    /// by. They are derived from C = I, not by setting ω = 0 in
    /// [`continuous`](Self::continuous)'s forms, which divide by ω; the
    /// tests hold them equal to those forms' exact limit ω → 0. At any T
    /// (a static platform has no period).
    pub fn static_platform(mount: Mount) -> GyroDerivation {
        let one = || Signal::constant(Expr::one());
        let o = Signal::default;
        let identity = Matrix3::new(one(), o(), o(), o(), one(), o(), o(), o(), one());
        Self::from_orientation(mount, Periods::Any, &identity)
    }

    fn from_orientation(mount: Mount, periods: Periods, c: &Matrix3<Signal>) -> GyroDerivation {
        let attitude_rate = match mount {
            Mount::Block => {
                let rate = relative_rate(c).expect("(12) and I are rotations");
                c.transpose() * angular_rate_error(&rate)
            }
            // Fixed in P, the gyros see no rate: of every gyro family only
            // the terms that need none (the biases) remain.
            Mount::Platform => block_error(
                &Source::GYROSCOPES,
                &Vector3::from_element(Signal::default()),
            ),
        };
        let system = ErrorStateSystem::GYROSCOPES;
        let states = integrate_drives(
            &system,
            |d| match d {
                Drive::AngularRate => Some(attitude_rate.clone()),
                // The accelerometers' part is derive()'s (linearity).
                Drive::Acceleration => None,
            },
            Signal::integral,
        )
        .expect("the gyro system is nilpotent");
        let state = |s: ErrorState| states[system.index(s)].clone();
        GyroDerivation {
            periods,
            mount,
            attitude: state(ErrorState::Attitude),
            velocity: state(ErrorState::Velocity),
            position: state(ErrorState::Position),
            attitude_rate,
        }
    }

    fn at_end(&self, v: &Vector3<Signal>) -> Vector3<Expr> {
        v.map(|s| match self.periods {
            Periods::Whole => s.at_whole_periods(),
            Periods::Any => s.at_time(),
        })
    }

    /// ψ(T).
    pub fn attitude_at_end(&self) -> Vector3<Expr> {
        self.at_end(&self.attitude)
    }

    /// ΔV(T).
    pub fn velocity_at_end(&self) -> Vector3<Expr> {
        self.at_end(&self.velocity)
    }

    /// ΔS(T).
    pub fn position_at_end(&self) -> Vector3<Expr> {
        self.at_end(&self.position)
    }

    /// Per gyro parameter (in the registry's order), its coefficient in
    /// ψ(T), ΔV(T) and ΔS(T): the errors are linear in the parameters.
    pub fn per_parameter(&self) -> Vec<(Var, [Vector3<Expr>; 3])> {
        let ends = [
            self.attitude_at_end(),
            self.velocity_at_end(),
            self.position_at_end(),
        ];
        Source::GYROSCOPES
            .iter()
            .flat_map(|s| s.symbols())
            .map(|v| {
                let forms = ends.clone().map(|e| e.map(|x| x.coefficient(&v, 1)));
                (v, forms)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::symbol::Axis;

    #[test]
    fn the_table_rate_is_minus_omega_about_y() {
        let c = instrument_to_platform(Convention::default());
        let rate = relative_rate(&c).unwrap();
        assert_eq!(
            rate.map(|x| x.to_string()),
            Vector3::new("0", "-w", "0").map(String::from)
        );
    }

    #[test]
    fn a_turn_about_any_axis_is_minus_its_rate() {
        // C = R_a(ωt) for a = x, y, z (rotation_about's convention, the
        // schedules'): ω_rel = −ω·e_a.
        for axis in Axis::ALL {
            let (c, s) = (Signal::cos(1), Signal::sin(1));
            let m = crate::model::schedule::shapes::rotation(axis, c, s);
            let rate = relative_rate(&m).unwrap();
            for (i, r) in rate.iter().enumerate() {
                let expected = if i == axis.index() { "-w" } else { "0" };
                assert_eq!(r.to_string(), expected, "{axis:?} {i}");
            }
        }
    }

    #[test]
    fn a_matrix_that_is_not_a_rotation_has_no_rate() {
        let mut m = instrument_to_platform(Convention::default());
        m[(0, 0)] = &m[(0, 0)] * &Signal::constant(Expr::int(2));
        assert_eq!(relative_rate(&m), None);
    }

    /// Where the signals of `d` break ψ̇ = drive, ΔV̇ = ψ × A_P, ΔṠ = ΔV or
    /// do not start from zero.
    fn equation_errors(d: &GyroDerivation) -> Vec<String> {
        let mut bad = Vec::new();
        let cross = crate::model::propagation::signal_gain(
            crate::model::propagation::Gain::CrossAcceleration,
            &d.attitude,
        );
        for i in 0..3 {
            for (name, state, rate) in [
                ("psi", &d.attitude[i], &d.attitude_rate[i]),
                ("dV", &d.velocity[i], &cross[i]),
                ("dS", &d.position[i], &d.velocity[i]),
            ] {
                if !(&state.derivative() - rate).is_empty() {
                    bad.push(format!("d{name}/dt {i}"));
                }
                if !state.at_zero().is_empty() {
                    bad.push(format!("{name}(0) {i}"));
                }
            }
        }
        bad
    }

    #[test]
    fn the_signals_solve_the_system_from_zero() {
        for mount in [Mount::Block, Mount::Platform] {
            let d = GyroDerivation::continuous(mount, Periods::Any);
            assert_eq!(equation_errors(&d), Vec::<String>::new(), "{mount:?}");
        }
        // The check rejects a velocity that misses ψ × A_P's sign.
        let mut wrong = GyroDerivation::continuous(Mount::Block, Periods::Any);
        wrong.velocity = wrong.velocity.map(|x| -&x);
        assert!(equation_errors(&wrong).contains(&"ddV/dt 0".to_string()));
    }

    #[test]
    fn the_static_forms_are_the_limit_of_the_rotating_ones() {
        // ω → 0 of the continuous forms (their exact series), term by
        // term, equals the forms derived from C = I: finite, no ω left.
        for mount in [Mount::Block, Mount::Platform] {
            let still = GyroDerivation::static_platform(mount).per_parameter();
            let turning = GyroDerivation::continuous(mount, Periods::Any).per_parameter();
            for ((v, s), (_, t)) in still.iter().zip(&turning) {
                for q in 0..3 {
                    for i in 0..3 {
                        let limit = t[q][i].rate_to_zero().expect("no pole at w = 0");
                        assert_eq!(s[q][i], limit, "{mount:?} {v} [{q}][{i}]");
                        assert!(!s[q][i].contains(&Var::Rate), "{mount:?} {v}");
                    }
                }
            }
        }
        // A static block keeps each bias: ψ = G0·T, and a rate error sees
        // no rate.
        let still = GyroDerivation::static_platform(Mount::Block);
        assert_eq!(still.attitude_at_end()[1].to_string(), "G0y*T");
    }

    #[test]
    fn the_platform_mount_sees_the_bias_alone() {
        let d = GyroDerivation::continuous(Mount::Platform, Periods::Any);
        let psi = d.attitude_at_end();
        // A declared symbol precedes T in the canonical order (was T*G0x).
        assert_eq!(psi[0].to_string(), "G0x*T");
        assert!(!psi[1].contains(&Source::GyroScale.at(Axis::Y)));
    }
}
