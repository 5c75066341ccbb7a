//! ψ, δV, δS of the navigation loop at T (issue 19) by stepping its linear
//! error equations ([`navigation_model`](crate::numeric::proof::navigation_model))
//! with Gauss–Legendre collocation of [`STAGES`] stages (order 16), in the
//! working type (`f64` or double-double): independent of the symbolic
//! engine and of any closed form (no matrix exponential, no harmonic
//! solve), its own orientation from [`RatePlan`].
//!
//! The steps never straddle a segment of the rotation schedule, so the
//! forcing u(t) is smooth (a few sinusoids of the turn angle) on each step
//! and the method keeps its order. Within a segment the steps are equal,
//! each turning at most [`OdeSteps::degrees`] and lasting at most
//! [`OdeSteps::seconds`]; the step maps are built once per step length.
//!
//! ```
//! use rotmod::numeric::proof::gyro_rate::GyroErrors;
//! use rotmod::numeric::proof::navigation_model::NavigationSettings;
//! use rotmod::numeric::proof::navigation_ode::{OdeSteps, integrate_navigation};
//! use rotmod::numeric::proof::parameters::Parameters;
//! use rotmod::model::sources::Source;
//! use rotmod::numeric::proof::rate_plan::RatePlan;
//! // A static north bias b with the loop closed and no Earth rate:
//! // δS_x = b(1 − cos ω_s T)/ω_s².
//! let mut p = Parameters::<f64>::zero(0.0);
//! p.set_axis(Source::Bias, 0, 1e-3);
//! p.acceleration = [0.0, 9.80665, 0.0];
//! let nav = NavigationSettings::default();
//! let plan = RatePlan::continuous(0.0, 1000.0);
//! let e = integrate_navigation(&p, &GyroErrors::zero(), &nav, &plan, 1000.0, OdeSteps::default()).unwrap();
//! let w = nav.schuler_frequency();
//! let want = 1e-3 * (1.0 - (w * 1000.0).cos()) / (w * w);
//! // In f64 the stage solve's rounding leaves about 5e-12 relative (measured);
//! // double-double reaches 1e-20 (tests/navigation_proof.rs).
//! assert!(((e.position[0] - want) / want).abs() < 1e-10);
//! ```

use nalgebra::Vector3;

use crate::numeric::proof::collocation::{Collocation, LinearStep};
use crate::numeric::proof::gyro_rate::GyroErrors;
use crate::numeric::proof::navigation_model::{
    NavigationError, NavigationSettings, NavigationState,
};
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::rate_plan::{Piece, RatePlan};
use crate::numeric::proof::schedule_orientation::ScheduleRunError;
use crate::numeric::real::scalar::Number;

/// Collocation stages: order 16, so that halving the step divides the
/// error by 65 536 and steps of a fraction of a turn reach double-double's
/// 1e-30 long before their count costs anything.
pub const STAGES: usize = 8;

/// The step size: each step turns at most `degrees` and lasts at most
/// `seconds`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OdeSteps {
    /// Largest turn per step, degrees.
    pub degrees: f64,
    /// Longest step, s.
    pub seconds: f64,
}

impl Default for OdeSteps {
    /// 30° and 60 s: the error of one step is about (h·ν)^17 times a small
    /// constant, ν the fastest frequency of the forcing (twice the turn
    /// rate) or of the loop (ω_s, Ω); tests/navigation_proof.rs shows these
    /// reach 1e-20 relative.
    fn default() -> OdeSteps {
        OdeSteps {
            degrees: 30.0,
            seconds: 60.0,
        }
    }
}

/// ψ, δV, δS at T.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigationErrors<R> {
    /// ψ, rad: the attitude error relative to the computed navigation
    /// frame, issue 18's sign (computed = (I + [ψ×])·true).
    pub attitude: [R; 3],
    /// δV, m/s, P (x north, y up, z east).
    pub velocity: [R; 3],
    /// δS, m.
    pub position: [R; 3],
}

impl<R: Number> NavigationErrors<R> {
    /// φ = ψ − δθ, the attitude error relative to the true frame, rad.
    pub fn true_frame_attitude(&self, settings: &NavigationSettings) -> [R; 3] {
        let turn = settings.frame_rotation(&Vector3::from(self.position));
        std::array::from_fn(|i| self.attitude[i] - turn[i])
    }
}

/// A navigation run that cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NavigationRunError {
    /// Δφ ≠ 0: the navigation is the strapdown block's, no angle sensor.
    #[error(
        "platform.angle_error = {value}: must be 0 with [navigation]; the navigation loop is modelled for the gyros on the block, whose attitude comes from the gyros, not an angle sensor"
    )]
    AngleError {
        /// The angle error given, rad.
        value: f64,
    },
    /// The nonlinear navigation's vehicle is at rest: its specific force
    /// is fixed by gravity.
    #[error(
        "motion.acceleration = {acceleration:?}: must be [0, {gravity}, 0] (navigation.gravity, up) for the nonlinear navigation, whose vehicle is at rest"
    )]
    NotAtRest {
        /// A_P given, m/s².
        acceleration: [f64; 3],
        /// g, m/s².
        gravity: f64,
    },
    /// A `[navigation]` value out of range.
    #[error(transparent)]
    Settings(#[from] NavigationError),
    /// A bad schedule or duration.
    #[error(transparent)]
    Schedule(#[from] ScheduleRunError),
}

/// The common checks of a navigation run.
pub fn check_run<R: Number>(
    accel: &Parameters<R>,
    settings: &NavigationSettings,
    duration: R,
) -> Result<(), NavigationRunError> {
    let total = duration.to_f64();
    if !(total.is_finite() && total >= 0.0) {
        return Err(ScheduleRunError::Duration { value: total }.into());
    }
    let dphi = accel.angle_error.to_f64();
    if dphi != 0.0 {
        return Err(NavigationRunError::AngleError { value: dphi });
    }
    settings.check()?;
    Ok(())
}

/// Steps on a piece of `run` s turning at `rate` rad/s.
pub fn step_count(run: f64, rate: f64, steps: OdeSteps) -> usize {
    let turned = (rate.abs() * run).to_degrees();
    (turned / steps.degrees)
        .ceil()
        .max((run / steps.seconds).ceil())
        .max(1.0) as usize
}

/// ψ(T), δV(T), δS(T) of the linear navigation error equations for the
/// block moving by `plan`, T = `duration` s, the accelerometer errors of
/// `accel` (its `rate` unused: the plan sets the motion) and the gyro
/// errors `gyro`, the gyros on the block. An error for Δφ ≠ 0, for
/// settings out of range and for a negative or non-finite duration.
pub fn integrate_navigation<R: Number>(
    accel: &Parameters<R>,
    gyro: &GyroErrors<R>,
    settings: &NavigationSettings,
    plan: &RatePlan<R>,
    duration: R,
    steps: OdeSteps,
) -> Result<NavigationErrors<R>, NavigationRunError> {
    check_run(accel, settings, duration)?;
    let tableau = Collocation::<R>::new(STAGES);
    let f = settings.state_matrix(&Vector3::from(accel.acceleration));
    let mut maps: Vec<LinearStep<R, 9>> = Vec::new();
    let mut x = NavigationState::<R>::zeros();
    for Piece {
        start,
        segment,
        run,
    } in plan.pieces(duration)
    {
        let count = step_count(run.to_f64(), segment.angular_rate().to_f64(), steps);
        let h = run / R::from_f64(count as f64);
        let map = match maps.iter().position(|m| m.length == h) {
            Some(i) => i,
            None => {
                // A schedule has few distinct step lengths; the cap
                // only bounds memory for an unusual one.
                if maps.len() > 64 {
                    maps.clear();
                }
                maps.push(LinearStep::new(&tableau, &f, h));
                maps.len() - 1
            }
        };
        let map = &maps[map];
        for j in 0..count {
            let from = R::from_f64(j as f64) * h;
            let mut next = map.transition * x;
            for (c, gamma) in tableau.nodes.iter().zip(&map.inputs) {
                let tau = from + *c * h;
                let orientation = segment.orientation(tau) * start;
                let rate = segment.relative_rate(tau);
                next += gamma * settings.forcing(accel, gyro, &orientation, &rate);
            }
            x = next;
        }
    }
    let part = |i: usize| [x[i], x[i + 1], x[i + 2]];
    Ok(NavigationErrors {
        attitude: part(0),
        velocity: part(3),
        position: part(6),
    })
}
