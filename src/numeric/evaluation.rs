//! The evaluation of a scenario, as `rotmod eval` reports it: the closed
//! forms of ΔV and ΔS at the run's duration T, the maximum of each |error|
//! over [0, T] with the time it is reached (on a rotating platform the value
//! at T is a snapshot of the phase), and, for a scenario with `[noise]`, the
//! noise covariance at T. [`evaluate`] chooses the forms (continuous
//! rotation or a schedule), the scan of the maxima and its rate, checks that
//! every number is finite, and returns its warnings as data.
//!
//! ```
//! use rotmod::{Options, Scenario, evaluate};
//! let scenario = Scenario::load("scenarios/tactical-grade.toml".as_ref())?;
//! let evaluation = evaluate(&scenario, &Options::default())?;
//! let dv_x = evaluation.velocity_error[0]; // ΔV_x at T, m/s
//! let largest = evaluation.maxima.as_ref().expect("a one-hour run is scanned");
//! let peak = largest.velocity_error[0]; // max |ΔV_x| over [0, T]
//! println!("dV_x = {dv_x:.4} m/s at T, {:.4} m/s at t = {:.1} s", peak.value, peak.time);
//! // `rotmod eval scenarios/tactical-grade.toml` prints the same 0.1538 m/s.
//! assert_eq!(format!("{dv_x:.4}"), "0.1538");
//! assert!(evaluation.warnings.is_empty());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;

use crate::algebra::symbol::Var;
use crate::model::derivation::derive;
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::scenario::Scenario;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::numeric::forms::evaluate::ClosedForms;
use crate::numeric::forms::maximum::{Maximum, maximum_abs_each};
use crate::numeric::forms::schedule::PlatformForms;
use crate::numeric::noise::covariance::{NoiseCovariance, noise_covariance};
use crate::numeric::noise::error::NoiseError;
use crate::numeric::readable::{plain, significant};

/// The longest run, in periods of the scan rate, whose maximum over [0, T]
/// is searched: the scan takes 64 samples a period of each of the six
/// forms, about 3 s of one core for this many periods in a release build
/// (24 h at one turn in 10 s is 8640 periods). Beyond it the maximum is
/// reported as not computed ([`NotScanned`]), rather than keeping the user
/// waiting.
pub const MAX_SCAN_PERIODS: f64 = 1e4;

/// Past this phase ωT of the fastest turn, in rad, the value at T carries a
/// phase error worth a warning: double-double resolves it to about
/// |ωT|·1e-31 rad ([`PHASE_EXACT_FROM`](crate::numeric::forms::evaluate::PHASE_EXACT_FROM)),
/// so 1e-10 rad here.
const PHASE_WARNING_FROM: f64 = 1e21;

/// How to evaluate: the command line's defaults (`rotmod eval` without
/// `--model` or `--dphi`) are [`Options::default`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// The paper's model (17) or the complete one (the default).
    pub model: Model,
    /// C̃ exact (14) (the default) or to first order in Δφ (15)-(16).
    pub angle: AngleTreatment,
}

/// The maxima of the six |errors| over [0, T].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Maxima {
    /// max |ΔV_i| over [0, T] (m/s), x y z, with the time it is reached.
    pub velocity_error: [Maximum; 3],
    /// max |ΔS_i| over [0, T] (m), x y z, with the time it is reached.
    pub position_error: [Maximum; 3],
}

/// Why the maxima over [0, T] were not searched: the run is too long for
/// the scan ([`MAX_SCAN_PERIODS`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotScanned {
    /// Periods of the scan rate in [0, T].
    pub periods: f64,
    /// The scan rate, rad/s: the platform rate, or for a schedule its
    /// fastest turn (at least 16 steps a cycle).
    pub scan_rate: f64,
    /// Whether the platform follows a schedule.
    pub schedule: bool,
}

impl fmt::Display for NotScanned {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let periods = significant(self.periods, 4);
        let limit = significant(MAX_SCAN_PERIODS, 1);
        if self.schedule {
            // A schedule's search grid follows its fastest turn, and at
            // least 16 steps a cycle (dwells and turns have kinks): not turns.
            write!(
                f,
                "max |error| over [0, T] not computed: the search grid would span {periods} periods of the schedule's scan rate ({} rad/s: its fastest turn, or 16 per cycle when that is faster), more than the {limit} it scans",
                significant(self.scan_rate, 4)
            )
        } else {
            write!(
                f,
                "max |error| over [0, T] not computed: the run has {periods} periods, more than the {limit} the search scans"
            )
        }
    }
}

/// What the caller should know about a result that is still given.
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// The phase ωT of the fastest turn at T is past 1e21 rad: the periodic
    /// parts of the values at T carry an error of about ωT·1e-31 rad.
    Phase {
        /// ωT, rad.
        phase: f64,
    },
    /// The noise covariance is less accurate than
    /// [`NOISE_ACCURACY`](crate::numeric::noise::covariance::NOISE_ACCURACY)
    /// ([`NoiseCovariance::warning`]).
    NoiseAccuracy(String),
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::Phase { phase } => write!(
                f,
                "the phase at T, w*T = {phase:.3e} rad, is resolved to about {:.1e} rad: the periodic parts of the values at T carry that error",
                phase * 1e-31
            ),
            Warning::NoiseAccuracy(why) => f.write_str(why),
        }
    }
}

/// A scenario that cannot be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvaluationError {
    /// The schedule's exact forms cannot be derived.
    #[error(transparent)]
    Forms(#[from] ScheduleDerivationError),
    /// A symbol of the forms has no value in the scenario.
    #[error("a value of the model is missing")]
    MissingValue,
    /// An error is not a finite f64: the scenario's values are too large.
    #[error(
        "{quantity}_{axis} at t = {} s is {value}, not a finite number: {cause}. Shorten the run or reduce the values",
        plain(*time, 6)
    )]
    NotFinite {
        /// `dV` or `dS`.
        quantity: &'static str,
        /// `x`, `y` or `z`.
        axis: char,
        /// The time, s.
        time: f64,
        /// The value (infinite or NaN).
        value: f64,
        /// What overflowed and which values of the scenario made it.
        cause: String,
    },
    /// The noise covariance cannot be computed.
    #[error(transparent)]
    Noise(#[from] NoiseError),
}

/// A scenario evaluated: see [`evaluate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// ΔV(T), m/s, in the instrument frame P (x and z horizontal, y the
    /// rotation axis).
    pub velocity_error: [f64; 3],
    /// ΔS(T), m, in the instrument frame P.
    pub position_error: [f64; 3],
    /// The maxima over [0, T], or why they were not searched.
    pub maxima: Result<Maxima, NotScanned>,
    /// The covariance at T of the scenario's `[noise]`, resolved with the
    /// measured C̃ (14) as a navigation does; `None` without one.
    pub noise: Option<NoiseCovariance>,
    /// What the caller should know (the command line prints them on stderr).
    pub warnings: Vec<Warning>,
}

const AXES: [char; 3] = ['x', 'y', 'z'];

/// Evaluates `scenario` as `rotmod eval` does: the forms at any T of
/// continuous rotation or the piecewise forms of a schedule, the values at
/// T, the maxima over [0, T] (one scan of all six, at the scan rate), and
/// the noise covariance at T.
///
/// # Errors
///
/// [`EvaluationError`]: a schedule the exact derivation cannot take, a value
/// that is not finite (ΔV at T is checked before the scan), or noise whose
/// covariance cannot be computed.
pub fn evaluate(scenario: &Scenario, options: &Options) -> Result<Evaluation, EvaluationError> {
    let variant = Variant::new(options.model, options.angle, Periods::Any);
    let value_of = |v: &Var| scenario.value(v);
    let at = |t: f64| {
        move |v: &Var| match v {
            Var::Time => Some(t),
            other => scenario.value(other),
        }
    };
    // Continuous rotation: each form alone (the scan evaluates one of six);
    // a schedule: its piecewise forms, all six at a time.
    let (continuous, scheduled) = match &scenario.schedule {
        None => (Some(ClosedForms::new(&derive(variant))), None),
        Some(_) => {
            let forms = PlatformForms::new(
                &scenario.platform(),
                variant.model,
                variant.angle,
                scenario.angle_error,
            )?;
            (None, Some(forms))
        }
    };
    // A schedule's forms bound to the values once; no memo of times: the
    // one-pass scan below evaluates each sampled time once.
    let bound = match &scheduled {
        Some(PlatformForms::Schedule(forms)) => {
            Some(forms.bind(&value_of).ok_or(EvaluationError::MissingValue)?)
        }
        _ => None,
    };
    let missing = ([f64::NAN; 3], [f64::NAN; 3]);
    // Component c of (ΔV x y z, ΔS x y z) at t: for continuous rotation one
    // form alone; for a schedule all six are computed at a time anyway.
    let component = |c: usize, t: f64| -> f64 {
        match (&continuous, &bound) {
            (Some(forms), _) => forms.form(c >= 3, c % 3).eval(&at(t)).unwrap_or(f64::NAN),
            (_, Some(b)) => {
                let (v, s) = b.eval(t).unwrap_or(missing);
                if c >= 3 { s[c - 3] } else { v[c] }
            }
            _ => unreachable!("one of the two is built"),
        }
    };
    let all = |t: f64| -> [f64; 6] {
        match &bound {
            Some(b) => {
                let (v, s) = b.eval(t).unwrap_or(missing);
                [v[0], v[1], v[2], s[0], s[1], s[2]]
            }
            None => std::array::from_fn(|c| component(c, t)),
        }
    };
    let scan_rate = scheduled
        .as_ref()
        .map_or(scenario.rate, PlatformForms::scan_rate);
    let mut warnings = Vec::new();
    let phase = scan_rate * scenario.duration;
    if phase > PHASE_WARNING_FROM {
        warnings.push(Warning::Phase { phase });
    }
    let at_end = all(scenario.duration);
    let velocity_error = [at_end[0], at_end[1], at_end[2]];
    let position_error = [at_end[3], at_end[4], at_end[5]];
    let finite = |quantity: &'static str, position: bool, values: [f64; 3], times: [f64; 3]| {
        for ((axis, value), time) in AXES.into_iter().zip(values).zip(times) {
            if !value.is_finite() {
                let cause = not_finite_cause(scenario, quantity, value, position);
                return Err(EvaluationError::NotFinite {
                    quantity,
                    axis,
                    time,
                    value,
                    cause,
                });
            }
        }
        Ok(())
    };
    let end = [scenario.duration; 3];
    // ΔV at T is checked before the scan, which would only repeat its overflow.
    finite("dV", false, velocity_error, end)?;
    let periods = scan_rate * scenario.duration / std::f64::consts::TAU;
    let maxima = if periods <= MAX_SCAN_PERIODS {
        // The six maxima in one pass: one grid, each time's six errors once,
        // then one golden-section refinement per component.
        let m = maximum_abs_each(&all, &component, 0.0, scenario.duration, scan_rate);
        Ok(Maxima {
            velocity_error: [m[0], m[1], m[2]],
            position_error: [m[3], m[4], m[5]],
        })
    } else {
        Err(NotScanned {
            periods,
            scan_rate,
            schedule: scheduled.is_some(),
        })
    };
    if let Ok(m) = &maxima {
        finite(
            "dV",
            false,
            m.velocity_error.map(|m| m.value),
            m.velocity_error.map(|m| m.time),
        )?;
    }
    finite("dS", true, position_error, end)?;
    if let Ok(m) = &maxima {
        finite(
            "dS",
            true,
            m.position_error.map(|m| m.value),
            m.position_error.map(|m| m.time),
        )?;
    }
    let noise = match &scenario.noise {
        None => None,
        Some(noise) => {
            // Resolved with the measured C̃, as a navigation (and `simulate`)
            // does: with Δφ ≠ 0 and unequal x and z noise the true C's σ is
            // not the error's (σ(ΔV_z) was 0 where the runs spread by 0.059 m/s).
            let covariance = noise_covariance(&scenario.platform(), noise, scenario.duration)?
                .resolved_with_measured_angle(scenario.angle_error);
            warnings.extend(covariance.warning().map(Warning::NoiseAccuracy));
            Some(covariance)
        }
    };
    Ok(Evaluation {
        velocity_error,
        position_error,
        maxima,
        noise,
        warnings,
    })
}

/// Why `quantity` is `value`, not a number: what overflowed, and the
/// scenario's values that made it.
fn not_finite_cause(scenario: &Scenario, quantity: &str, value: f64, position: bool) -> String {
    let what = if value.is_nan() {
        "an intermediate result overflowed the largest f64 (1.8e308) and the overflows cancelled"
    } else {
        "it overflows the largest f64 (1.8e308)"
    };
    let power = if position { 2 } else { 1 };
    let growth_digits = f64::from(power) * scenario.duration.log10();
    let cause = if growth_digits > 300.0 {
        format!(
            "{quantity} grows as T^{power}, and run.duration = {} s makes T^{power} = 1e{growth_digits:.0}",
            plain(scenario.duration, 6)
        )
    } else {
        let large: Vec<String> = [
            ("accelerometers.bias", scenario.bias.amax()),
            ("accelerometers.scale", scenario.scale.amax()),
            (
                "accelerometers.nonorthogonality",
                scenario.nonorthogonality.amax(),
            ),
            ("motion.acceleration", scenario.acceleration.amax()),
            ("platform.rate", scenario.rate),
            ("run.duration", scenario.duration),
        ]
        .into_iter()
        .filter(|(_, v)| v.abs() > 1e100)
        .map(|(k, v)| format!("{k} up to {v:e}"))
        .collect();
        if large.is_empty() {
            "the scenario's values are too large for f64".to_string()
        } else {
            format!("the scenario's values are too large: {}", large.join(", "))
        }
    };
    format!("{what}; {cause}")
}
