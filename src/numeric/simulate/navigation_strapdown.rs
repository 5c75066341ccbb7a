//! A nonlinear strapdown navigation on a rotating spherical Earth, to
//! check issue 19's linear error equations rather than assume them:
//! nothing here is linearised.
//!
//! - Frame E: Earth-fixed, its origin at the Earth's centre, its axes
//!   those of P at the true point (x north, y up, z east), so the true
//!   position is r₀ = (0, R, 0) and the Earth's rate Ω_P = Ω·(cos L,
//!   sin L, 0) (0 without a latitude). The vehicle is at rest: its
//!   specific force is A_P = (0, g, 0) exactly (anything else is refused).
//! - Gravity (plumb-bob, centrifugal included) points to the centre with
//!   the constant magnitude g: γ(r) = −g·r/|r|. With the Schuler loop it
//!   is taken at the computed position; without it, at the true one. (A
//!   magnitude falling as 1/r² would add +2ω_s²·δS_y to an open vertical,
//!   which the issue's equations do not have.)
//! - Measured rate and force: ω̃ = ω_ib + (G1 + G2)·ω_ib + G0, ω_ib =
//!   ω_rel + C·Ω_P the block's inertial rate; f̃ = f_B + ΔA_B(f_B),
//!   f_B = C·A_P ([`block_error_numeric`]).
//! - Computed attitude Ĉ (block to E), velocity v and position r₀ + d:
//!   dĈ/dt = Ĉ·[ω̃×] − [Ω_P×]·Ĉ, dv/dt = Ĉ·f̃ − 2Ω_P × v + γ, dd/dt = v,
//!   from the truth (Ĉ = C(0)ᵀ, v = d = 0).
//! - A held vertical: with the loop, the computed point is held on the
//!   sphere |r| = R (the acceleration's radial part replaced by the
//!   centripetal −|v|²/|r|·r̂ that keeps v tangent); without it, v_y = d_y = 0.
//! - Integration: Gauss–Legendre collocation ([`SIMULATION_STAGES`]
//!   stages, order 12) by fixed-point iteration, steps that never straddle
//!   a segment and turn at most [`StrapdownSteps::degrees`].
//! - Output, computed minus true: δS = d, δV = v, ψ the rotation vector of
//!   Ĉ·C(T) (Ĉ = exp([ψ×])·C(T)ᵀ, the attitude error in E, to first order
//!   that relative to the computed frame), and φ the rotation vector of the
//!   computed local-level attitude against the true: C_c·Ĉ·C(T), C_c the
//!   local-level axes (north, up, east) at the computed point, north
//!   toward the pole of the axis (cos L, sin L, 0) (L = 0 without a
//!   latitude).
//!
//! ```
//! use rotmod::numeric::proof::gyro_rate::GyroErrors;
//! use rotmod::numeric::proof::navigation_model::NavigationSettings;
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::proof::rate_plan::RatePlan;
//! use rotmod::numeric::simulate::strapdown::StrapdownSteps;
//! use rotmod::numeric::simulate::navigation_strapdown::simulate_navigation;
//! // A static north bias with the loop closed: to first order
//! // δS_x = b(1 − cos ω_s T)/ω_s².
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.acceleration = [0.0, 9.80665, 0.0];
//! p.set_axis(Source::Bias, 0, 1e-4);
//! let nav = NavigationSettings::default();
//! let plan = RatePlan::continuous(0.0, 600.0);
//! let r = simulate_navigation(&p, &GyroErrors::zero(), &nav, &plan, 600.0, StrapdownSteps::default()).unwrap();
//! let w = nav.schuler_frequency();
//! let linear = 1e-4 * (1.0 - (w * 600.0).cos()) / (w * w);
//! assert!((r.errors.position[0] / linear - 1.0).abs() < 1e-4, "{}", r.errors.position[0] / linear - 1.0);
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::numeric::proof::collocation::Collocation;
use crate::numeric::proof::gyro_rate::GyroErrors;
use crate::numeric::proof::navigation_model::{NavigationSettings, Vertical, cross_matrix};
use crate::numeric::proof::navigation_ode::{
    NavigationErrors, NavigationRunError, OdeSteps, check_run, step_count,
};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::rate_plan::{Piece, RatePlan};
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::proof::sources::block_error_numeric;
use crate::numeric::real::scalar::Number;
use crate::numeric::simulate::strapdown::{StrapdownSteps, rotation_vector};

/// Collocation stages of the simulation: order 12, so that with steps of
/// 2° its error (about (2°·2)^12 relative) is far below the third-order
/// terms the ±s test measures.
pub const SIMULATION_STAGES: usize = 6;

/// Fixed-point iterations at most per step: each gains a factor of about
/// h·|ω̃| (0.035 at 2° a step), so 40 reach double-double's rounding.
const MAX_ITERATIONS: usize = 40;

/// The nonlinear run's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulatedNavigation<R> {
    /// ψ, δV, δS at T.
    pub errors: NavigationErrors<R>,
    /// φ at T, rad: the computed local-level attitude against the true.
    pub true_frame_attitude: [R; 3],
}

/// The computed navigation state.
#[derive(Clone, Copy, Debug, PartialEq)]
struct State<R: Number> {
    attitude: Matrix3<R>,
    velocity: Vector3<R>,
    displacement: Vector3<R>,
}

impl<R: Number> State<R> {
    fn plus(&self, k: &State<R>, factor: R) -> State<R> {
        State {
            attitude: self.attitude + k.attitude * factor,
            velocity: self.velocity + k.velocity * factor,
            displacement: self.displacement + k.displacement * factor,
        }
    }

    fn size(&self) -> f64 {
        self.attitude.map(|x| x.to_f64()).norm()
            + self.velocity.map(|x| x.to_f64()).norm()
            + self.displacement.map(|x| x.to_f64()).norm()
    }

    fn zero() -> State<R> {
        State {
            attitude: Matrix3::zeros(),
            velocity: Vector3::zeros(),
            displacement: Vector3::zeros(),
        }
    }
}

/// √x to the type's precision: the f64 root and one Newton step.
fn root<R: Number>(x: R) -> R {
    let guess = R::from_f64(x.to_f64().sqrt());
    if guess.to_f64() == 0.0 {
        return guess;
    }
    (guess + x / guess) * R::from_f64(0.5)
}

/// The measured rate and force at one instant.
struct Sensed<R: Number> {
    rate: Vector3<R>,
    force: Vector3<R>,
}

/// The equations of the computed state.
struct Mechanisation<'a, R: Number> {
    settings: &'a NavigationSettings,
    earth_rate: Vector3<R>,
    gravity: R,
    centre_to_truth: Vector3<R>,
}

impl<R: Number> Mechanisation<'_, R> {
    fn rate(&self, y: &State<R>, sensed: &Sensed<R>) -> State<R> {
        let two = R::from_f64(2.0);
        let omega = cross_matrix(&self.earth_rate);
        let attitude = y.attitude * cross_matrix(&sensed.rate) - omega * y.attitude;
        let thrust = y.attitude * sensed.force - self.earth_rate.cross(&y.velocity) * two;
        let velocity = if self.settings.schuler {
            let r = self.centre_to_truth + y.displacement;
            let length = root(r.dot(&r));
            let up = r * (R::one() / length);
            let acceleration = thrust - up * self.gravity;
            match self.settings.vertical {
                Vertical::Open => acceleration,
                Vertical::Held => {
                    let centripetal = y.velocity.dot(&y.velocity) / length;
                    acceleration - up * (acceleration.dot(&up) + centripetal)
                }
            }
        } else {
            let mut acceleration = thrust - Vector3::y() * self.gravity;
            if self.settings.vertical == Vertical::Held {
                acceleration[1] = R::zero();
            }
            acceleration
        };
        State {
            attitude,
            velocity,
            displacement: y.velocity,
        }
    }
}

/// One collocation step of length `h` from `y`, the measurements at the
/// stages given.
fn step<R: Number>(
    tableau: &Collocation<R>,
    mech: &Mechanisation<R>,
    y: &State<R>,
    sensed: &[Sensed<R>],
    h: R,
) -> State<R> {
    let s = tableau.stages();
    let first = mech.rate(y, &sensed[0]);
    let mut k: Vec<State<R>> = vec![first; s];
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_ITERATIONS {
        let next: Vec<State<R>> = (0..s)
            .map(|i| {
                let stage = (0..s).fold(*y, |acc, j| acc.plus(&k[j], tableau.matrix[i][j] * h));
                mech.rate(&stage, &sensed[i])
            })
            .collect();
        let change: f64 = (0..s).map(|i| next[i].plus(&k[i], -R::one()).size()).sum();
        let scale: f64 = next.iter().map(State::size).sum();
        k = next;
        // Converged, or the change no longer falls: rounding noise.
        if change <= 1e-32 * scale || (change >= previous && change < 1e-12 * scale) {
            break;
        }
        previous = change;
    }
    (0..s).fold(*y, |acc, i| acc.plus(&k[i], tableau.weights[i] * h))
}

/// The nonlinear navigation of the block moving by `plan` for `duration`
/// s with the accelerometer errors of `accel` (its `rate` unused; its
/// `acceleration` must be the vehicle at rest, (0, g, 0)) and the gyro
/// errors `gyro`, the gyros on the block.
pub fn simulate_navigation<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    settings: &NavigationSettings,
    plan: &RatePlan<R>,
    duration: R,
    steps: StrapdownSteps,
) -> Result<SimulatedNavigation<R>, NavigationRunError> {
    let mut last = None;
    simulate_navigation_at(accel, gyro, settings, plan, &[duration], steps, |_, r| {
        last = Some(*r)
    })?;
    Ok(last.expect("one time asked, one result"))
}

/// The vehicle at rest: its specific force must be (0, g, 0), and the
/// common checks of a run ([`check_run`]), before any step.
pub fn check_navigation_run<R: Number>(
    accel: &Parameters<R>,
    settings: &NavigationSettings,
    duration: R,
) -> Result<(), NavigationRunError> {
    check_run(accel, settings, duration)?;
    let gravity = R::from_f64(settings.gravity);
    let at_rest = Vector3::new(R::zero(), gravity, R::zero());
    let given = Vector3::from(accel.acceleration);
    if given != at_rest {
        return Err(NavigationRunError::NotAtRest {
            acceleration: [given[0].to_f64(), given[1].to_f64(), given[2].to_f64()],
            gravity: settings.gravity,
        });
    }
    Ok(())
}

/// The steps [`simulate_navigation_at`] takes over [0, `duration`] (each
/// output time inside a segment adds at most one): the work of a run,
/// known before it starts.
pub fn navigation_steps<R: Number>(plan: &RatePlan<R>, duration: R, steps: StrapdownSteps) -> f64 {
    let within = OdeSteps {
        degrees: steps.degrees,
        seconds: steps.seconds,
    };
    plan.pieces(duration)
        .map(|p| step_count(p.run.to_f64(), p.segment.angular_rate().to_f64(), within) as f64)
        .sum()
}

/// [`simulate_navigation`] reporting the errors at each of `times`
/// (ascending, in [0, T], T the last of them) as `each(index, errors)`,
/// in order, from one run: a step never straddles an output time, so each
/// is reached exactly, not interpolated. An error for times that are not
/// ascending, negative or not finite (reported as the duration).
pub fn simulate_navigation_at<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    settings: &NavigationSettings,
    plan: &RatePlan<R>,
    times: &[R],
    steps: StrapdownSteps,
    mut each: impl FnMut(usize, &SimulatedNavigation<R>),
) -> Result<(), NavigationRunError> {
    let Some(&duration) = times.last() else {
        return Ok(());
    };
    check_navigation_run(accel, settings, duration)?;
    for (i, t) in times.iter().enumerate() {
        let t = t.to_f64();
        let before = if i == 0 { 0.0 } else { times[i - 1].to_f64() };
        if !(t.is_finite() && t >= before) {
            return Err(ScheduleRunError::Duration { value: t }.into());
        }
    }
    let gravity = R::from_f64(settings.gravity);
    let at_rest = Vector3::new(R::zero(), gravity, R::zero());
    let mech = Mechanisation {
        settings,
        earth_rate: settings.earth_rate_vector::<R>(),
        gravity,
        centre_to_truth: Vector3::new(R::zero(), R::from_f64(settings.earth_radius), R::zero()),
    };
    let tableau = Collocation::<R>::new(SIMULATION_STAGES);
    let within = OdeSteps {
        degrees: steps.degrees,
        seconds: steps.seconds,
    };
    let mut truth = plan.segments()[0].orientation(R::zero());
    let mut y = State {
        attitude: truth.transpose(),
        ..State::zero()
    };
    let mut next = 0;
    let mut elapsed = R::zero();
    for Piece {
        start,
        segment,
        run,
    } in plan.pieces(duration)
    {
        let end = elapsed + run;
        let mut from = R::zero();
        loop {
            // The next stop in this piece: an output time, or its end.
            let cut = next < times.len() && times[next] <= end;
            let to = if cut {
                let at = times[next] - elapsed;
                if at > from { at } else { from }
            } else {
                run
            };
            if to > from {
                let count = step_count(
                    (to - from).to_f64(),
                    segment.angular_rate().to_f64(),
                    within,
                );
                let h = (to - from) / R::from_f64(count as f64);
                for j in 0..count {
                    let offset = from + R::from_f64(j as f64) * h;
                    let sensed: Vec<Sensed<R>> = tableau
                        .nodes
                        .iter()
                        .map(|&c| {
                            let tau = offset + c * h;
                            let orientation = segment.orientation(tau) * start;
                            let inertial =
                                segment.relative_rate(tau) + orientation * mech.earth_rate;
                            let force = orientation * at_rest;
                            Sensed {
                                rate: inertial + gyro.rate_error(&inertial),
                                force: force + block_error_numeric(accel, &force),
                            }
                        })
                        .collect();
                    y = step(&tableau, &mech, &y, &sensed, h);
                }
            }
            from = to;
            truth = segment.orientation(to) * start;
            if !cut {
                break;
            }
            each(next, &errors_of(settings, &mech, &y, &truth));
            next += 1;
        }
        elapsed = end;
    }
    // Times past the pieces' summed length by its rounding: the end state.
    while next < times.len() {
        each(next, &errors_of(settings, &mech, &y, &truth));
        next += 1;
    }
    Ok(())
}

/// ψ, δV, δS and φ of the computed state `y` against the true attitude
/// `truth`.
fn errors_of<R: Number>(
    settings: &NavigationSettings,
    mech: &Mechanisation<R>,
    y: &State<R>,
    truth: &Matrix3<R>,
) -> SimulatedNavigation<R> {
    let psi = rotation_vector(&(y.attitude * truth));
    let computed_frame = local_level(settings, &(mech.centre_to_truth + y.displacement));
    let phi = rotation_vector(&(computed_frame * y.attitude * truth));
    let arr = |v: Vector3<R>| [v[0], v[1], v[2]];
    SimulatedNavigation {
        errors: NavigationErrors {
            attitude: arr(psi),
            velocity: arr(y.velocity),
            position: arr(y.displacement),
        },
        true_frame_attitude: arr(phi),
    }
}

/// The rows north, up, east at the point `r` of E, north toward the pole
/// of the axis (cos L, sin L, 0).
fn local_level<R: Number>(settings: &NavigationSettings, r: &Vector3<R>) -> Matrix3<R> {
    let (c, s) = settings.latitude_cos_sin::<R>();
    let axis = Vector3::new(c, s, R::zero());
    let up = r * (R::one() / root(r.dot(r)));
    let east = axis.cross(&up);
    let east = east * (R::one() / root(east.dot(&east)));
    let north = up.cross(&east);
    Matrix3::from_rows(&[north.transpose(), up.transpose(), east.transpose()])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_local_level_frame_at_the_truth_is_p() {
        // At r₀ = (0, R, 0) the axes are x, y, z for any latitude below 90°
        // (a unit vector's roundings: 1e-15).
        for latitude in [None, Some(0.0), Some(50.45), Some(-89.0)] {
            let settings = NavigationSettings {
                latitude,
                ..NavigationSettings::default()
            };
            let frame = local_level(&settings, &Vector3::new(0.0, 6.371e6, 0.0));
            assert!((frame - Matrix3::identity()).norm() < 1e-15, "{latitude:?}");
        }
    }
}
