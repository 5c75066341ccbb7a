//! The nonlinear run behind `rotmod simulate` with a `[gyroscopes]` table
//! (issue 18): ψ(T), ΔV(T), ΔS(T), computed minus true, with nothing
//! linearised, for either mount.
//!
//! - `mount = "block"`: the strapdown run of [`simulate_strapdown`] (the
//!   computed attitude integrated from the measured rate by exact rotation
//!   increments, the measured specific force resolved with it).
//! - `mount = "platform"`: the gyros stabilise P, torqued so that their
//!   output is zero; the platform then turns in inertial space at the rate
//!   ω_p with (I + G1 + G2)·ω_p + G0 = 0, a constant vector in P, so that
//!   the navigation frame is seen from P turned by exp([d·t ×]),
//!   d = (I + G1 + G2)⁻¹·G0 ([`platform_drift_rate`]), and
//!   ψ(t) = d·t exactly. The accelerometers sense the true specific force
//!   exp([d·t ×])·A_P through the turntable, and are resolved with the
//!   measured angle, sample by sample, as [`Simulation`] does without gyros
//!   ([`Simulation::with_platform_drift`]).
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::model::frames::Model;
//! use rotmod::numeric::simulate::gyro_run::run_gyros;
//! use rotmod::numeric::simulate::sampling::Sampling;
//! let s = Scenario::load(std::path::Path::new("scenarios/rins-tactical.toml")).unwrap();
//! let sampling = Sampling::new(s.duration, 100.0).unwrap();
//! let run = run_gyros(&s, Model::Complete, &sampling).unwrap();
//! // The rotation-axis gyro's heading error, (G0y - w*G1y)*T = 0.2087 rad
//! // to first order; the nonlinear run differs at 1e-5.
//! assert!((run.attitude[1] - 0.2087).abs() < 1e-4);
//! ```

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::Model;
use crate::model::gyro::Mount;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::numeric::proof::gyro_quadrature::GyroRunError;
use crate::numeric::proof::gyro_rate::GyroErrors;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::rate_plan::RatePlan;
use crate::numeric::simulate::Simulation;
use crate::numeric::simulate::sampling::{Sampling, SimulateError};
use crate::numeric::simulate::strapdown::{StrapdownSteps, simulate_strapdown, step_count};

/// ψ(T), ΔV(T), ΔS(T) of a nonlinear gyro run, instrument frame P.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GyroRun {
    /// ψ(T), rad: the rotation vector of computed times true-transposed.
    pub attitude: [f64; 3],
    /// ΔV(T), m/s.
    pub velocity: [f64; 3],
    /// ΔS(T), m.
    pub position: [f64; 3],
}

/// Why a nonlinear gyro run could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GyroSimulateError {
    /// The scenario has no `[gyroscopes]` table.
    #[error("the scenario has no [gyroscopes] table")]
    NoGyroscopes,
    /// Noise is drawn by the accelerometers' simulation only.
    #[error(
        "[noise] with [gyroscopes]: the gyro run is deterministic (the strapdown run draws no noise), to be compared with the first-order closed form; remove [noise] (`rotmod eval` gives the noise covariance)"
    )]
    Noise,
    /// I + G1 + G2 is singular: no torque holds the platform's gyros at zero.
    #[error(
        "[gyroscopes]: I + scale + nonorthogonality is singular (a scale error of -1?): no rate zeroes the platform gyros' output"
    )]
    Singular,
    /// The block's strapdown run refused the scenario.
    #[error(transparent)]
    Strapdown(#[from] GyroRunError),
    /// The platform's sampled run refused the scenario.
    #[error(transparent)]
    Sampled(#[from] SimulateError),
    /// A value of the run overflowed.
    #[error(
        "the nonlinear run gives a value that is not finite (an overflow of the inputs): psi {attitude:?}, dV {velocity:?}, dS {position:?}"
    )]
    NotFinite {
        /// ψ(T).
        attitude: [f64; 3],
        /// ΔV(T).
        velocity: [f64; 3],
        /// ΔS(T).
        position: [f64; 3],
    },
}

/// d = (I + G1 + G2)⁻¹·G0, rad/s: the rate at which a platform held by
/// gyros with these errors turns the navigation frame as P sees it;
/// `None` when I + G1 + G2 is singular.
pub fn platform_drift_rate(gyro: &GyroErrors<f64>) -> Option<Vector3<f64>> {
    let m = Matrix3::identity() + gyro.rate_matrix();
    m.try_inverse().map(|inverse| inverse * gyro.bias())
}

/// The plan of the block's motion over [0, `duration`].
fn plan_of(scenario: &Scenario) -> Result<RatePlan<f64>, GyroRunError> {
    Ok(match &scenario.platform {
        &Platform::Continuous(rate) => RatePlan::continuous(rate, scenario.duration),
        Platform::Schedule(schedule) => RatePlan::schedule(schedule)?,
    })
}

/// The work of the block's strapdown run: its steps (for a platform
/// mount, `None`: its work is the sampled run's).
pub fn strapdown_work(scenario: &Scenario) -> Result<Option<f64>, GyroSimulateError> {
    if scenario.gyro_mount != Some(Mount::Block) {
        return Ok(None);
    }
    let plan = plan_of(scenario)?;
    Ok(Some(step_count(
        &plan,
        &GyroErrors::of_scenario(scenario),
        scenario.duration,
        StrapdownSteps::default(),
    )))
}

/// The nonlinear run of `scenario` at its T. The block mount takes its
/// steps from [`StrapdownSteps::default`] (model and sampling unused: with
/// no angle sensor, Δφ = 0 and both models agree); the platform mount is
/// sampled by `sampling` and resolved by `model`. An error without
/// `[gyroscopes]`, with `[noise]`, and for a result that is not finite.
pub fn run_gyros(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
) -> Result<GyroRun, GyroSimulateError> {
    let mount = scenario.gyro_mount.ok_or(GyroSimulateError::NoGyroscopes)?;
    if scenario.noise.is_some() {
        return Err(GyroSimulateError::Noise);
    }
    let gyro = GyroErrors::of_scenario(scenario);
    let run = match mount {
        Mount::Block => {
            let accel = Parameters::<f64>::of_scenario(scenario);
            let e = simulate_strapdown(
                &accel,
                &gyro,
                &plan_of(scenario)?,
                scenario.duration,
                StrapdownSteps::default(),
            )?;
            GyroRun {
                attitude: e.attitude,
                velocity: e.velocity,
                position: e.position,
            }
        }
        Mount::Platform => {
            let drift = platform_drift_rate(&gyro).ok_or(GyroSimulateError::Singular)?;
            let last = Simulation::new(scenario, model, sampling, 0)?
                .with_platform_drift(drift)
                .last()
                .expect("a sampling has at least two samples");
            GyroRun {
                attitude: (drift * sampling.duration()).into(),
                velocity: last.velocity,
                position: last.position,
            }
        }
    };
    let all = run
        .attitude
        .iter()
        .chain(&run.velocity)
        .chain(&run.position);
    if all.clone().all(|x| x.is_finite()) {
        Ok(run)
    } else {
        Err(GyroSimulateError::NotFinite {
            attitude: run.attitude,
            velocity: run.velocity,
            position: run.position,
        })
    }
}
