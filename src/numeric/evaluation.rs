//! The evaluation of a scenario, as `rotmod eval` reports it: the closed
//! forms of ΔV and ΔS at the run's duration T, the maximum of each |error|
//! over [0, T] with the time it is reached (on a rotating platform the value
//! at T is a snapshot of the phase), and, for a scenario with `[noise]`, the
//! noise covariance at T. [`evaluate`] chooses the forms (continuous
//! rotation or a schedule; for a schedule whose exact forms are refused for
//! their size, the values at T by the double-double quadrature), finds the
//! maxima over [0, T] for any T from one period's forms and the growth law
//! ([`run_maxima`]), checks
//! that every number is finite, and returns its warnings as data.
//!
//! ```
//! use rotmod::{Options, Scenario, evaluate};
//! let scenario = Scenario::load("scenarios/tactical-grade.toml".as_ref())?;
//! let evaluation = evaluate(&scenario, &Options::default())?;
//! let dv_x = evaluation.velocity_error[0]; // ΔV_x at T, m/s
//! let largest = evaluation.maxima.as_ref().expect("the maxima of a one-hour run");
//! let peak = largest.velocity_error[0]; // max |ΔV_x| over [0, T]
//! println!("dV_x = {dv_x:.4} m/s at T, {:.4} m/s at t = {:.1} s", peak.value, peak.time);
//! // `rotmod eval --scenario scenarios/tactical-grade.toml` prints the same 0.1538 m/s.
//! assert_eq!(format!("{dv_x:.4}"), "0.1538");
//! assert!(evaluation.warnings.is_empty());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::algebra::symbol::Var;
use crate::model::derivation::derive;
use crate::model::frames::{AngleTreatment, Model, Periods, Variant};
use crate::model::gyro::Mount;
use crate::model::scenario::{InvalidValue, Scenario};
use crate::model::schedule::derivation::derive_schedule;
use crate::model::schedule::exact::ScheduleDerivationError;
use crate::model::sources::FAMILIES;
use crate::numeric::forms::evaluate::ClosedForms;
use crate::numeric::forms::gyro_maxima::run_maxima_with_gyros;
use crate::numeric::forms::gyro_second_order::second_order_attitude;
use crate::numeric::forms::resolved::{Rounding, resolve, resolve_maxima};
use crate::numeric::forms::run_maximum::{RunMaximum, run_maxima};
use crate::numeric::forms::schedule::PlatformForms;
use crate::numeric::gyro_evaluation::{
    GyroEvaluation, GyroEvaluationError, evaluate_gyro_forms_with,
};
use crate::numeric::noise::covariance::{NoiseCovariance, noise_covariance};
use crate::numeric::noise::error::NoiseError;
use crate::numeric::proof::quadrature_fallback::{
    MAX_QUADRATURE_WORK, QuadratureError, QuadratureValues, quadrature_at_end,
};
use crate::numeric::readable::plain;
use crate::numeric::warnings::{ATTITUDE_BOUND, NotScanned, SECOND_ORDER_SHARE, Warning};

/// Past this phase ωT of the fastest turn, in rad, the value at T carries a
/// phase error worth a warning: double-double resolves it to about
/// |ωT|·1e-31 rad ([`PHASE_EXACT_FROM`](crate::numeric::forms::evaluate::PHASE_EXACT_FROM)),
/// so 1e-10 rad here.
const PHASE_WARNING_FROM: f64 = 1e21;

/// Past this resolution of the phase ωT at T, in rad, the values at T are
/// refused ([`EvaluationError::PhaseUnresolved`]): each periodic term
/// a·sin(ωT + φ) is then off by up to 0.1·|a|, its first digit only just
/// held, and from about 1 rad it holds nothing (at T = 1e33 s eval printed
/// dV = [0, 0, 0] against mpmath's dV_x = −0.0556). At |ωT|·1e-31 rad this
/// is ωT = 1e30 rad.
pub const PHASE_RESOLUTION_LIMIT: f64 = 0.1;

/// Past this phase difference at T, in rad, between the rate used (the
/// nearest double) and the decimal written, a warning: 1e-9 rad in the
/// periodic parts (6e-6 rad at 1e12 s at 0.63 rad/s).
const RATE_ROUNDING_WARNING_FROM: f64 = 1e-9;

/// How to evaluate: the command line's defaults (`rotmod eval` without
/// `--model`, `--dphi` or `--max-quadrature-work`) are [`Options::default`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// The paper's model (17) or the complete one (the default).
    pub model: Model,
    /// C̃ exact (14) (the default) or to first order in Δφ (15)-(16).
    pub angle: AngleTreatment,
    /// The most work of the double-double schedule quadrature, for a
    /// schedule whose exact forms are refused for their size
    /// ([`quadrature_work`](crate::numeric::proof::quadrature_fallback::quadrature_work));
    /// [`MAX_QUADRATURE_WORK`] by default.
    pub max_quadrature_work: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            model: Model::default(),
            angle: AngleTreatment::default(),
            max_quadrature_work: MAX_QUADRATURE_WORK,
        }
    }
}

/// The maxima of the six |errors| over [0, T].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Maxima {
    /// max |ΔV_i| over [0, T] (m/s), x y z, with the first time it is
    /// reached and whether it is reached again every period.
    pub velocity_error: [RunMaximum; 3],
    /// max |ΔS_i| over [0, T] (m), x y z, likewise.
    pub position_error: [RunMaximum; 3],
}

/// The values at T by the double-double schedule quadrature, where the
/// exact forms are refused for their size.
#[derive(Clone, Debug, PartialEq)]
pub struct ByQuadrature {
    /// ΔV(T), ΔS(T), their accuracy and the work taken.
    pub values: QuadratureValues,
    /// Why the exact forms were refused
    /// ([`ScheduleDerivationError::is_size_limit`]).
    pub refused: ScheduleDerivationError,
}

/// A scenario that cannot be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvaluationError {
    /// The gyro channel's exact forms are refused for their size, and its
    /// double-double quadrature could not be run either.
    #[error("the gyro channel's forms are refused for their size, and its quadrature too: {0}")]
    GyroQuadrature(crate::numeric::proof::gyro_quadrature::GyroRunError),
    /// The scenario holds a value a scenario file could not (it was built
    /// in code: its fields are public).
    #[error("the scenario: {0}")]
    Invalid(#[from] InvalidValue),
    /// The schedule's exact forms cannot be derived.
    #[error(transparent)]
    Forms(#[from] ScheduleDerivationError),
    /// The exact forms are refused for their size, and the quadrature too.
    #[error("{refused}; and the quadrature instead: {quadrature}")]
    Quadrature {
        /// Why the exact forms were refused.
        refused: ScheduleDerivationError,
        /// Why the quadrature was.
        quadrature: QuadratureError,
    },
    /// A symbol of the forms has no value in the scenario.
    #[error("a value of the model is missing")]
    MissingValue,
    /// An error is not a finite f64: the scenario's values are too large.
    #[error(
        "{quantity}_{axis} at t = {} s is {value}, not a finite number: {cause}. Shorten the run or reduce the values",
        plain(*time, 6)
    )]
    NotFinite {
        /// `psi`, `dV` or `dS`.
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
    /// A value at T lost its digits to cancellation, in double-double too.
    #[error("refused: {0}")]
    Unresolved(#[from] Rounding),
    /// The phase ωT at T is resolved worse than [`PHASE_RESOLUTION_LIMIT`].
    #[error(
        "run.duration = {} s at {rate_key} = {} rad/s: the phase at T, w*T = {:.3e} rad, is resolved to about {:.1e} rad (double-double keeps about 1e-31 of it), more than {PHASE_RESOLUTION_LIMIT} rad, so each periodic part of the values at T would be off by more than a tenth of its size; shorten run.duration or lower the rate to w*T <= {:.0e} rad",
        plain(*duration, 6), plain(*rate, 6), (rate * duration).abs(), (rate * duration).abs() * 1e-31, PHASE_RESOLUTION_LIMIT / 1e-31
    )]
    PhaseUnresolved {
        /// T, s.
        duration: f64,
        /// The fastest turn's rate, rad/s.
        rate: f64,
        /// The key it comes from: `platform.rate`, or the schedule's fastest
        /// stage.
        rate_key: &'static str,
    },
}

/// A scenario evaluated: see [`evaluate`].
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// ΔV(T), m/s, in the instrument frame P (x and z horizontal, y the
    /// rotation axis).
    pub velocity_error: [f64; 3],
    /// ΔS(T), m, in the instrument frame P.
    pub position_error: [f64; 3],
    /// The maxima over [0, T], or why they were not computed.
    pub maxima: Result<Maxima, NotScanned>,
    /// `Some` where the values at T are the double-double quadrature's,
    /// the schedule's exact forms being refused for their size.
    pub quadrature: Option<ByQuadrature>,
    /// The covariance at T of the scenario's `[noise]`, resolved with the
    /// measured C̃ (14) as a navigation does; `None` without one.
    pub noise: Option<NoiseCovariance>,
    /// What the caller should know (the command line prints them on stderr).
    pub warnings: Vec<Warning>,
    /// ψ and the gyros' part of ΔV, ΔS (included above) for a scenario
    /// with a `[gyroscopes]` table; `None` without one.
    pub gyro: Option<GyroEvaluation>,
}

const AXES: [char; 3] = ['x', 'y', 'z'];

/// Evaluates `scenario` as `rotmod eval` does: the forms at any T of
/// continuous rotation or the piecewise forms of a schedule (where those
/// are refused for their size, the double-double quadrature of the values
/// at T within `options.max_quadrature_work`), the values at T, the maxima
/// over [0, T] for any T ([`run_maxima`]), and the noise covariance at T.
///
/// # Errors
///
/// [`EvaluationError`]: a schedule the exact derivation cannot take (and,
/// where refused for its size, the quadrature neither), a value that is not
/// finite (ΔV at T is checked before the maxima), or noise whose covariance
/// cannot be computed.
pub fn evaluate(scenario: &Scenario, options: &Options) -> Result<Evaluation, EvaluationError> {
    scenario.validate()?;
    let variant = Variant::new(options.model, options.angle, Periods::Any);
    let value_of = |v: &Var| scenario.value(v);
    let at = |t: f64| {
        move |v: &Var| match v {
            Var::Time => Some(t),
            other => scenario.value(other),
        }
    };
    let mut quadrature = None;
    // Continuous rotation: each form alone; a schedule: its piecewise forms,
    // all six at a time, derived once for the accelerometers and the gyros.
    let derivation = scenario.schedule().is_none().then(|| derive(variant));
    let mut schedule_derivation = None;
    let (continuous, scheduled) = match scenario.schedule() {
        None => (derivation.as_ref().map(ClosedForms::new), None),
        Some(schedule) => {
            match derive_schedule(schedule, variant.model, variant.angle, scenario.angle_error) {
                Ok(d) => {
                    let forms = PlatformForms::of_schedule(&d);
                    schedule_derivation = Some(d);
                    (None, Some(forms))
                }
                // The exact forms are refused for their size, not for the
                // scenario: the values at T by the double-double quadrature.
                Err(refused) if refused.is_size_limit() => {
                    let values = quadrature_at_end(
                        scenario,
                        variant.model,
                        variant.angle,
                        options.max_quadrature_work,
                    )
                    .map_err(|quadrature| EvaluationError::Quadrature {
                        refused: refused.clone(),
                        quadrature,
                    })?;
                    quadrature = Some(ByQuadrature { values, refused });
                    (None, None)
                }
                Err(e) => return Err(e.into()),
            }
        }
    };
    // A schedule's forms bound to the values once.
    let bound = match &scheduled {
        Some(PlatformForms::Schedule(forms)) => {
            Some(forms.bind(&value_of).ok_or(EvaluationError::MissingValue)?)
        }
        _ => None,
    };
    let missing = ([f64::NAN; 3], [f64::NAN; 3]);
    let all = |t: f64| -> [f64; 6] {
        match (&continuous, &bound) {
            (Some(forms), _) => {
                std::array::from_fn(|c| forms.form(c >= 3, c % 3).eval(&at(t)).unwrap_or(f64::NAN))
            }
            (_, Some(b)) => {
                let (v, s) = b.eval(t).unwrap_or(missing);
                [v[0], v[1], v[2], s[0], s[1], s[2]]
            }
            _ => [f64::NAN; 6],
        }
    };
    let mut warnings = Vec::new();
    // The phase of the fastest turn at T is resolved to about |ωT|·1e-31
    // rad (double-double): past 1e21 rad, said.
    // (A schedule whose forms are refused has neither: no phase is said.)
    let rate = (scheduled.as_ref().map(PlatformForms::scan_rate))
        .or(scenario.rate())
        .unwrap_or(0.0);
    let phase = rate * scenario.duration;
    if phase > PHASE_WARNING_FROM {
        warnings.push(Warning::Phase { phase });
    }
    // A rate is read as the nearest double, a stage angle as its exact
    // decimal: where the difference shows in the phase at T, said.
    let rounding = scenario.rate_phase_rounding();
    if let Some(rate) = scenario.rate()
        && rounding.abs() > RATE_ROUNDING_WARNING_FROM
    {
        warnings.push(Warning::RateRounding { rate, rounding });
    }
    // Continuous rotation's forms at T with their rounding bounded, in
    // double-double where f64 has lost digits to cancellation.
    let resolved = match (&continuous, &derivation) {
        (Some(forms), Some(d)) => {
            Some(resolve(forms, d, &at(scenario.duration)).ok_or(EvaluationError::MissingValue)?)
        }
        _ => None,
    };
    let at_end = match (&quadrature, &resolved) {
        (Some(q), _) => {
            let (v, s) = (q.values.velocity, q.values.position);
            [v[0], v[1], v[2], s[0], s[1], s[2]]
        }
        (None, Some(r)) => r.values,
        (None, None) => all(scenario.duration),
    };
    let (gyro, gyro_forms) = evaluate_gyro_forms_with(scenario, schedule_derivation.as_ref())
        .map_err(|e| match e {
            GyroEvaluationError::Forms(e) => EvaluationError::Forms(e),
            GyroEvaluationError::MissingValue => EvaluationError::MissingValue,
            GyroEvaluationError::Quadrature(e) => EvaluationError::GyroQuadrature(e),
        })?
        .map_or((None, None), |(g, forms)| (Some(g), forms));
    let gyro_bound = gyro_forms.as_ref().and_then(|f| f.bind(&value_of));
    // The gyros' ΔV, ΔS at t, added to the accelerometers' (zero without).
    let gyro_at = |t: f64| gyro_bound.as_ref().map_or([0.0; 6], |g| g.errors_at(t));
    // The errors are linear in the sources: the gyros' part is added.
    let (dv, ds) = gyro.as_ref().map_or(([0.0; 3], [0.0; 3]), |g| {
        (g.velocity_error, g.position_error)
    });
    let velocity_error = [0, 1, 2].map(|i| at_end[i] + dv[i]);
    let position_error = [0, 1, 2].map(|i| at_end[3 + i] + ds[i]);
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
    if let Some(g) = &gyro {
        finite("psi", false, g.attitude_error, end)?;
        if let Ok(m) = &g.attitude_maxima {
            finite("psi", false, m.map(|m| m.value), m.map(|m| m.time))?;
        }
        let (value, time) = g.largest_attitude();
        if value > ATTITUDE_BOUND {
            warnings.push(Warning::LargeAttitude { value, time });
        }
    }
    // What the first order drops where a component is small beside it:
    // with the gyros on the platform, ψ = G0·t turns about a fixed axis,
    // and ½ψ×(ψ×A_P) is its whole term of second order in ψ (on the block
    // the attitude's own ½∫ψ×ψ̇ joins it, which this does not estimate).
    if let (Some(g), Some(Mount::Platform)) = (&gyro_bound, scenario.gyro_mount) {
        let (v2, s2) = second_order_attitude(g, scenario.duration);
        for (quantity, first, second) in [("dV", velocity_error, v2), ("dS", position_error, s2)] {
            let largest = first.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            for ((axis, value), extra) in AXES.into_iter().zip(first).zip(second) {
                let scale = value.abs().max(1e-6 * largest);
                if extra.abs() > SECOND_ORDER_SHARE * scale {
                    warnings.push(Warning::SecondOrder {
                        quantity,
                        axis,
                        first_order: value,
                        second_order: extra,
                    });
                }
            }
        }
    }
    // ΔV at T is checked before the maxima, which would only repeat its overflow.
    finite("dV", false, velocity_error, end)?;
    // The six maxima over [0, T] from one period's forms and the growth
    // law, for any T.
    let continuous_forms;
    let platform_forms = match (&scheduled, &quadrature) {
        (Some(forms), _) => Some(forms),
        (None, Some(_)) => None,
        (None, None) => {
            continuous_forms = PlatformForms::new(
                &scenario.platform,
                variant.model,
                variant.angle,
                scenario.angle_error,
            )?;
            Some(&continuous_forms)
        }
    };
    let maxima = match platform_forms {
        // The gyros' forms are refused where the accelerometers' are (one
        // schedule, one derivation): the reason is the quadrature's.
        _ if gyro.is_some() && gyro_bound.is_none() => Err(match &quadrature {
            Some(q) => NotScanned::Gyroscopes(Box::new(q.refused.clone())),
            None => NotScanned::Quadrature,
        }),
        Some(forms) => match &gyro_bound {
            Some(g) => run_maxima_with_gyros(forms, &value_of, scenario.duration, g),
            None => run_maxima(forms, &value_of, scenario.duration),
        }
        .map_err(NotScanned::Search)
        .and_then(|mut m| {
            // Each maximum's value resolved at its time as the values at T
            // are (its time, from the f64 search, is kept where the search
            // could see it).
            if let (Some(forms), Some(d)) = (&continuous, &derivation) {
                let rate = scenario.rate().unwrap_or(0.0);
                let said = resolve_maxima(&mut m, forms, d, &at, &gyro_at, scenario.duration, rate)
                    .map_err(NotScanned::Rounding)?;
                warnings.extend(said.into_iter().map(Warning::MaximumRounding));
            }
            Ok(m)
        })
        .map(|m| Maxima {
            velocity_error: [m[0], m[1], m[2]],
            position_error: [m[3], m[4], m[5]],
        }),
        None => Err(NotScanned::Quadrature),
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
    if let Some(r) = &resolved {
        let totals = [velocity_error, position_error].concat();
        let totals: [f64; 6] = std::array::from_fn(|c| totals[c]);
        warnings.extend(r.check(&totals)?.into_iter().map(Warning::Rounding));
    }
    // After the overflow checks, which name a cause more precisely (the
    // T² of a bias at 1e160 s); before the noise, which would be wasted.
    if phase.abs() * 1e-31 > PHASE_RESOLUTION_LIMIT {
        return Err(EvaluationError::PhaseUnresolved {
            duration: scenario.duration,
            rate,
            rate_key: if scenario.rate().is_some() {
                "platform.rate"
            } else {
                "the fastest [[platform.stage]]'s rate"
            },
        });
    }
    let noise = match &scenario.noise {
        None => None,
        Some(noise) => {
            // Resolved with the measured C̃, as a navigation (and `simulate`)
            // does: with Δφ ≠ 0 and unequal x and z noise the true C's σ is
            // not the error's (σ(ΔV_z) was 0 where the runs spread by 0.059 m/s).
            let covariance = noise_covariance(&scenario.platform, noise, scenario.duration)?
                .resolved_with_measured_angle(scenario.angle_error);
            warnings.extend(covariance.warning().map(Warning::NoiseAccuracy));
            Some(covariance)
        }
    };
    Ok(Evaluation {
        velocity_error,
        position_error,
        maxima,
        quadrature,
        noise,
        warnings,
        gyro,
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
        let mut sources: Vec<_> = FAMILIES.iter().collect();
        // K0, K1, K2: the order of the file's keys.
        sources.sort_by_key(|f| f.symbols.order);
        let sources = sources.into_iter().map(|f| {
            (
                format!("{}.{}", f.table, f.key),
                scenario.error(f.source).amax(),
            )
        });
        let large: Vec<String> = sources
            .chain([
                (
                    "motion.acceleration".to_string(),
                    scenario.acceleration.amax(),
                ),
                // A schedule has no rate: nothing to check there.
                ("platform.rate".to_string(), scenario.rate().unwrap_or(0.0)),
                ("run.duration".to_string(), scenario.duration),
            ])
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
