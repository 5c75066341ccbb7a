//! The turntable run simulated sample by sample, as a user of an IMU would
//! process it: independent of the closed forms and of the quadrature.
//!
//! At each sample t_k the block sees the true acceleration in its own
//! frame, f_B = C(t_k)·A_P, C = C(ωt_k) under continuous rotation or the
//! schedule's orientation (walked forward by its cursor); the accelerometers report
//! f̃_B = (I + K1 + K2) f_B + K0 (+ noise); the navigation resolves it into
//! the instrument frame with the measured angle ωt_k + Δφ, f̃_P = C̃ f̃_B
//! (Δφ exact, (14)), so the noise, in the block's frame, enters as C̃·n. The error is f̃_P − A_P for the complete model, or
//! C̃(f̃_B − f_B) for the paper's (17). Velocity and position errors are
//! integrated by the trapezoidal rule (second order), whose error on a
//! harmonic at ω is ≈ (ωh)²/12 relative ([`Sampling::harmonic_error`]).
//!
//! The sample times are a [`Sampling`]: whole steps of 1/rate and a last
//! step ending at exactly T. [`Simulation`] yields every sample in turn,
//! in constant memory, so a caller can stream rows (the [`Rows`](sampling::Rows) it
//! selects) as they are computed; [`simulate`] collects them into a
//! [`Series`]. A Monte-Carlo ([`monte_carlo`](ensemble::monte_carlo), [`noise_maxima`](maxima::noise_maxima)) runs its
//! runs in parallel, the same to the bit on any number of threads.
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::model::frames::Model;
//! use rotmod::numeric::simulate::{SeriesRequest, simulate};
//! let s = Scenario::paper_experiment();
//! let request = SeriesRequest { points: 7, run: 0 };
//! let series = simulate(&s, Model::Paper, 10.0, request).unwrap();
//! assert_eq!(series.time, [0.0, 900.0, 1800.0, 2700.0, 3600.0, 4500.0, 5400.0]);
//! ```
//!
//! Default sample rate: 1000 Hz, one of the STIM300's output rates (it
//! samples internally at 2000 Hz and outputs 125-2000 Hz).

pub(crate) mod cursor;
pub mod ensemble;
pub mod gyro_run;
pub mod maxima;
pub mod navigation_strapdown;
pub(crate) mod noise;
pub mod parallel;
pub mod sampling;
pub mod schedule;
pub mod strapdown;

use nalgebra::{Matrix3, Vector3};

use crate::model::frames::{AngleTreatment, Model};
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::model::sources::{FAMILIES, Layout, SensedQuantity};
use crate::numeric::proof::orientation::Turntable;
use crate::numeric::proof::parameters::Parameters;
use crate::numeric::proof::sources::BoundSources;
use crate::numeric::simulate::cursor::Cursor;
use crate::numeric::simulate::sampling::{Sampling, SimulateError};
use noise::NoiseSource;

/// The default sample rate, Hz.
pub const SAMPLE_RATE: f64 = 1000.0;

/// One sample of the simulated errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Its index, 0 at t = 0.
    pub index: u64,
    /// t, s.
    pub time: f64,
    /// ΔV(t), m/s, instrument frame.
    pub velocity: [f64; 3],
    /// ΔS(t), m, instrument frame.
    pub position: [f64; 3],
}

impl Sample {
    /// An error when a value is not finite (an overflow of the inputs).
    pub fn check_finite(&self) -> Result<(), SimulateError> {
        if self
            .velocity
            .iter()
            .chain(&self.position)
            .all(|x| x.is_finite())
        {
            Ok(())
        } else {
            Err(SimulateError::NotFinite { time: self.time })
        }
    }
}

/// The simulated errors at the rows kept.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Series {
    /// t, s.
    pub time: Vec<f64>,
    /// ΔV(t), m/s.
    pub velocity: Vec<[f64; 3]>,
    /// ΔS(t), m.
    pub position: Vec<[f64; 3]>,
}

/// How the block moves: (C, C̃) at t.
enum Orientation {
    /// Continuous rotation at ω about y.
    Turntable { table: Turntable<f64>, omega: f64 },
    /// A rotation schedule, walked forward sample by sample.
    Schedule(Cursor),
}

impl Orientation {
    fn at(&mut self, t: f64) -> (Matrix3<f64>, Matrix3<f64>) {
        match self {
            Orientation::Turntable { table, omega } => table.at_phase(*omega * t),
            Orientation::Schedule(cursor) => cursor.at(t),
        }
    }
}

/// The rounding of one sample's error, m/s², and its share of the sensor
/// errors the run simulates. A sample forms the measured specific force
/// and subtracts the true one, f64 numbers of size |A_P|: its error is off
/// by about 4·u·|A_P|, against the sensor errors' own size, the largest
/// bias plus the largest scale or non-orthogonality times |A_P|, plus the
/// noise's per-sample σ (white, N/√h; the Gauss–Markov σ; the random walk's
/// K·√T). At A_P = 1e14 m/s² a bias run gave dV_x 0.2809 for 0.4310, at
/// 1e100 9.9e83 m/s (hostile try of issue 17); past [`REFUSE_FROM`] the run
/// is refused, past [`WARN_FROM`] `rotmod simulate` says so.
pub fn cancellation_share(scenario: &Scenario, step: f64) -> (f64, f64) {
    let a = scenario.acceleration.norm();
    let rounding = 4.0 * f64::EPSILON / 2.0 * a;
    let mut drive = 0.0f64;
    for family in FAMILIES
        .iter()
        .filter(|f| f.corrupts == SensedQuantity::SpecificForce)
    {
        let largest = scenario.error(family.source).amax();
        let size = match family.layout {
            Layout::Added => largest,
            Layout::Diagonal | Layout::OffDiagonal => largest * a,
        };
        drive = drive.max(size);
    }
    if let Some(n) = &scenario.noise {
        let white = n.velocity_random_walk.amax() / 60.0 / step.sqrt();
        let walk = n.bias_random_walk.amax() * scenario.duration.sqrt();
        drive = drive.max(white).max(n.bias_instability.amax()).max(walk);
    }
    if rounding == 0.0 {
        return (0.0, 0.0);
    }
    // No sensor error at all: nothing is lost but the exact 0 (a run of
    // zeros); the floor is the closed forms' (1e-12 m/s in a second).
    (rounding, rounding / drive.max(SCALE_FLOOR))
}

/// Past this share of the sensor errors, a run's rounding is refused: with
/// fewer than three digits left it would mislead more than it tells (eval's
/// threshold for its closed forms, kept here on the proof's side).
pub const REFUSE_FROM: f64 = 1e-3;

/// Past this share, `rotmod simulate` says the rounding: the closed forms
/// are held to 1e-9 of their scale against this simulation.
pub const WARN_FROM: f64 = 1e-9;

/// The least size of the sensor errors a rounding is read against, m/s².
const SCALE_FLOOR: f64 = 1e-12;

/// One run, sample after sample: an iterator over every [`Sample`] of its
/// [`Sampling`], t = 0 first and t = T last, in constant memory.
pub struct Simulation {
    sampling: Sampling,
    model: Model,
    errors: BoundSources<f64>,
    orientation: Orientation,
    truth: Vector3<f64>,
    noise: Option<NoiseSource>,
    next: u64,
    velocity: Vector3<f64>,
    position: Vector3<f64>,
    acceleration: Vector3<f64>,
    /// d, rad/s: the true specific force seen from P is exp([d·t ×])·A_P,
    /// P drifting as gyros with errors hold it ([`gyro_run`]); `None`: P
    /// is inertial.
    drift: Option<Vector3<f64>>,
}

impl Simulation {
    /// Run `run` of `scenario` (the noise seed is offset by `run`), under
    /// continuous rotation or its schedule. An error for a schedule with
    /// Δφ ≠ 0 and a turn off y (which [`Scenario::parse`] already refuses),
    /// and for a seed + `run` past u64 ([`SimulateError::SeedOverflow`]).
    /// A scenario built in code is held to the rules of a scenario file
    /// ([`Scenario::validate`], [`SimulateError::Invalid`]).
    pub fn new(
        scenario: &Scenario,
        model: Model,
        sampling: &Sampling,
        run: u64,
    ) -> Result<Simulation, SimulateError> {
        scenario.validate()?;
        let (rounding, share) = cancellation_share(scenario, sampling.step());
        if share > REFUSE_FROM {
            return Err(SimulateError::Cancellation {
                acceleration: scenario.acceleration.norm(),
                rounding,
                share,
            });
        }
        let seed = match &scenario.noise {
            Some(n) => Some(
                n.seed
                    .checked_add(run)
                    .ok_or(SimulateError::SeedOverflow { seed: n.seed, run })?,
            ),
            None => None,
        };
        let orientation = match &scenario.platform {
            Platform::Schedule(schedule) => Orientation::Schedule(
                Cursor::new(schedule, scenario.angle_error).map_err(SimulateError::Schedule)?,
            ),
            &Platform::Continuous(rate) => Orientation::Turntable {
                table: Turntable {
                    rate,
                    angle_error: scenario.angle_error,
                    angle: AngleTreatment::Exact,
                },
                omega: rate,
            },
        };
        Ok(Simulation {
            sampling: *sampling,
            model,
            // Under a schedule the orientation is the cursor's, and `rate` unused.
            errors: BoundSources::new(&Parameters::of_scenario(scenario)),
            orientation,
            truth: scenario.acceleration,
            noise: scenario
                .noise
                .as_ref()
                .zip(seed)
                .map(|(n, seed)| NoiseSource::new(n, sampling.step(), seed)),
            next: 0,
            velocity: Vector3::zeros(),
            position: Vector3::zeros(),
            acceleration: Vector3::zeros(),
            drift: None,
        })
    }

    /// The same run with P turned by gyros on the platform: the true
    /// specific force in P is exp([`drift`·t ×])·A_P, exactly (Rodrigues),
    /// and the error is measured against A_P. The paper's model then adds
    /// (exp([d·t ×]) − I)·A_P, the complete one takes it as sensed.
    pub fn with_platform_drift(mut self, drift: Vector3<f64>) -> Simulation {
        self.drift = Some(drift);
        self
    }

    /// The error of the acceleration at `t`, the sample `dt` s after the
    /// previous one (`None`: a whole step).
    fn error_at(&mut self, t: f64, dt: Option<f64>) -> Vector3<f64> {
        let (to_block, back) = self.orientation.at(t);
        let sensed = match self.drift {
            Some(d) => strapdown::rodrigues(&(d * t)) * self.truth,
            None => self.truth,
        };
        let ideal = to_block * sensed;
        let mut measured = ideal + self.errors.error(&ideal);
        if let Some(n) = self.noise.as_mut() {
            measured += n.sample(dt);
        }
        match self.model {
            Model::Complete => back * measured - self.truth,
            Model::Paper => match self.drift {
                Some(_) => back * (measured - ideal) + (sensed - self.truth),
                None => back * (measured - ideal),
            },
        }
    }

    fn sample(&self, index: u64, time: f64) -> Sample {
        let (v, s) = (&self.velocity, &self.position);
        Sample {
            index,
            time,
            velocity: [v[0], v[1], v[2]],
            position: [s[0], s[1], s[2]],
        }
    }
}

impl Iterator for Simulation {
    type Item = Sample;

    fn next(&mut self) -> Option<Sample> {
        let index = self.next;
        let samples = self.sampling.samples();
        if index >= samples {
            return None;
        }
        self.next += 1;
        if index == 0 {
            self.acceleration = self.error_at(0.0, None);
            return Some(self.sample(0, 0.0));
        }
        let step = self.sampling.step();
        let (time, step, dt) = if index + 1 < samples {
            (index as f64 * step, step, None)
        } else {
            let last = self.sampling.last_step();
            let dt = (last != step).then_some(last);
            (self.sampling.duration(), last, dt)
        };
        let next = self.error_at(time, dt);
        let v_next = self.velocity + (self.acceleration + next) * (step / 2.0);
        self.position += (self.velocity + v_next) * (step / 2.0);
        self.velocity = v_next;
        self.acceleration = next;
        Some(self.sample(index, time))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = usize::try_from(self.sampling.samples() - self.next).ok();
        (left.unwrap_or(usize::MAX), left)
    }
}

/// Which run of a scenario [`simulate`] draws, and how many of its samples
/// it keeps: two counts that a signature of two `u64`s would let a caller
/// swap unnoticed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SeriesRequest {
    /// Rows kept, t = 0 and t = T included, at least 2 and at most the
    /// sample count (see [`Sampling::rows`]).
    pub points: u64,
    /// The run: its noise is drawn with the scenario's seed + `run`.
    pub run: u64,
}

/// Simulates run `request.run` of `scenario` at `sample_rate` Hz and keeps
/// `request.points` rows, t = 0 and t = T included (see [`Sampling::rows`]).
///
/// An error when the scenario breaks a rule of a scenario file
/// ([`Scenario::validate`]: checked first, so that T ≤ 0 is named as the
/// scenario's), when no step fits, when `points` is below 2 or above the
/// sample count, or when the result is not finite.
pub fn simulate(
    scenario: &Scenario,
    model: Model,
    sample_rate: f64,
    request: SeriesRequest,
) -> Result<Series, SimulateError> {
    scenario.validate()?;
    let SeriesRequest { points, run } = request;
    let sampling = Sampling::new(scenario.duration, sample_rate)?;
    let mut rows = sampling.rows(points)?.peekable();
    let mut series = Series::default();
    for sample in Simulation::new(scenario, model, &sampling, run)? {
        if rows.next_if_eq(&sample.index).is_some() {
            sample.check_finite()?;
            series.time.push(sample.time);
            series.velocity.push(sample.velocity);
            series.position.push(sample.position);
        }
    }
    Ok(series)
}
