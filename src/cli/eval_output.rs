//! The text and JSON reports of `rotmod eval` (docs/json.md).

use std::path::Path;

use serde::Serialize;

use rotmod::model::frames::Model;
use rotmod::numeric::evaluation::ByQuadrature;
use rotmod::numeric::forms::run_maximum::RunMaximum;
use rotmod::numeric::gyro_evaluation::GyroEvaluation;
use rotmod::numeric::readable::{plain, significant};
use rotmod::{Platform, Scenario, Variant};

use super::eval_noise::{
    COVARIANCE_UNITS, NoiseMatrices, NoiseReport, NoiseSigma, NoiseUnits, NoiseValues, SIGMA_UNITS,
};

/// The frame of ΔV and ΔS, in words.
const FRAME: &str = "instrument frame P: x and z horizontal, y the rotation axis";

/// Arcseconds in a radian: 180·3600/π.
const ARCSEC_PER_RAD: f64 = 180.0 * 3600.0 / std::f64::consts::PI;

/// Significant digits of the text output (JSON has every digit).
const DIGITS: usize = 4;

const AXES: [char; 3] = ['x', 'y', 'z'];

/// The model, in a line.
fn model_description(model: Model) -> &'static str {
    match model {
        Model::Paper => "eq. (17), the accelerometer errors carried through C and C~",
        Model::Complete => {
            "eq. (17) and the misresolution of the true acceleration by the angle error dphi"
        }
    }
}

/// One quantity's values at T and maxima over [0, T].
pub(super) struct Quantity {
    pub(super) name: &'static str,
    pub(super) unit: &'static str,
    pub(super) at_end: [f64; 3],
    pub(super) maxima: Option<[RunMaximum; 3]>,
}

/// The JSON of `rotmod eval` (docs/json.md). The fields are in the order
/// of their keys, sorted, as the output has always had them.
#[derive(Serialize)]
struct EvalJson<'a> {
    angle_error: f64,
    #[serde(flatten)]
    noise_matrices: Option<NoiseMatrices>,
    #[serde(rename = "dS")]
    position_error: [f64; 3],
    #[serde(rename = "dV")]
    velocity_error: [f64; 3],
    dphi: &'static str,
    duration: f64,
    frame: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    gyroscopes: Option<GyroJson>,
    max_abs: Option<MaximaJson>,
    max_abs_note: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_abs_psi: Option<Vec<MaximumJson>>,
    model: &'static str,
    #[serde(flatten)]
    noise: Option<NoiseValues>,
    periods: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    psi: Option<[f64; 3]>,
    rate: Option<f64>,
    scenario: &'a str,
    scenario_file: String,
    schedule: Option<ScheduleJson>,
    #[serde(flatten)]
    sigma: Option<NoiseSigma>,
    units: EvalUnits,
    #[serde(skip_serializing_if = "Option::is_none")]
    values_at_end: Option<ValuesAtEndJson>,
}

/// The gyros of a scenario with a `[gyroscopes]` table: the mount and the
/// gyro-induced part of dV and dS (included in them).
#[derive(Serialize)]
struct GyroJson {
    #[serde(rename = "dS")]
    position_error: [f64; 3],
    #[serde(rename = "dV")]
    velocity_error: [f64; 3],
    mount: &'static str,
}

/// max |error| over [0, T] per axis, x y z.
#[derive(Serialize)]
struct MaximaJson {
    #[serde(rename = "dS")]
    position_error: Vec<MaximumJson>,
    #[serde(rename = "dV")]
    velocity_error: Vec<MaximumJson>,
}

#[derive(Serialize)]
struct MaximumJson {
    /// The period after which a periodic maximum (drift exactly 0) is
    /// reached again; null otherwise.
    repeats_every: Option<f64>,
    time: f64,
    value: f64,
}

/// How the values at T were computed where the exact forms are refused.
#[derive(Serialize)]
struct ValuesAtEndJson {
    accuracy: f64,
    accuracy_of: &'static str,
    exact_forms_refused: String,
    method: &'static str,
    work: f64,
}

#[derive(Serialize)]
struct ScheduleJson {
    cycle: f64,
    cycles: f64,
    stages: usize,
}

#[derive(Serialize)]
struct EvalUnits {
    angle_error: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    covariance: Option<&'static str>,
    #[serde(rename = "dS")]
    position_error: &'static str,
    #[serde(rename = "dV")]
    velocity_error: &'static str,
    duration: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    noise: Option<NoiseUnits>,
    #[serde(skip_serializing_if = "Option::is_none")]
    psi: Option<&'static str>,
    rate: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    sigma: Option<&'static str>,
    time: &'static str,
}

/// What a report adds to the errors at T: the note on the maxima, the
/// noise, the quadrature that gave the values, the gyros.
pub(super) struct Extras<'a> {
    pub(super) note: Option<String>,
    pub(super) noise: Option<&'a NoiseReport>,
    pub(super) quadrature: Option<&'a ByQuadrature>,
    pub(super) gyro: Option<&'a GyroEvaluation>,
}

fn maximum_json(m: &RunMaximum) -> MaximumJson {
    MaximumJson {
        repeats_every: m.repeats_every,
        time: m.time,
        value: m.value,
    }
}

pub(super) fn json_output(
    path: &Path,
    scenario: &Scenario,
    variant: Variant,
    quantities: &[Quantity],
    extras: Extras,
) -> String {
    let Extras {
        note,
        noise,
        quadrature,
        gyro,
    } = extras;
    let maxima = |q: &Quantity| q.maxima.map(|m| Vec::from(m.map(|m| maximum_json(&m))));
    // Where max |psi| is not computed either, the note says so too.
    let psi_note = gyro.and_then(|g| {
        g.attitude_maxima
            .as_ref()
            .err()
            .map(|e| format!("max |psi| over [0, T] not computed: {e}"))
    });
    let note = match (note, psi_note) {
        (Some(n), Some(p)) => Some(format!("{n}; {p}")),
        (n, p) => n.or(p),
    };
    let (dv, ds) = (&quantities[0], &quantities[1]);
    let max_abs = match (note.is_none(), maxima(dv), maxima(ds)) {
        (true, Some(velocity_error), Some(position_error)) => Some(MaximaJson {
            position_error,
            velocity_error,
        }),
        _ => None,
    };
    let json = EvalJson {
        angle_error: scenario.angle_error,
        noise_matrices: noise.map(NoiseReport::matrices),
        position_error: ds.at_end,
        velocity_error: dv.at_end,
        dphi: variant.angle.name(),
        duration: scenario.duration,
        frame: FRAME,
        gyroscopes: gyro.map(|g| GyroJson {
            position_error: g.position_error,
            velocity_error: g.velocity_error,
            mount: g.mount.name(),
        }),
        max_abs,
        max_abs_note: note,
        max_abs_psi: gyro.and_then(|g| {
            g.attitude_maxima
                .as_ref()
                .ok()
                .map(|m| m.iter().map(maximum_json).collect())
        }),
        model: variant.model.name(),
        noise: noise.map(NoiseReport::values),
        periods: scenario.periods(),
        psi: gyro.map(|g| g.attitude_error),
        rate: scenario.rate(),
        scenario: &scenario.name,
        scenario_file: path.display().to_string(),
        schedule: scenario.schedule().map(|s| ScheduleJson {
            cycle: s.cycle(),
            cycles: scenario.duration / s.cycle(),
            stages: s.stages().len(),
        }),
        sigma: noise.map(NoiseReport::sigma_json),
        units: EvalUnits {
            angle_error: "rad",
            covariance: noise.map(|_| COVARIANCE_UNITS),
            position_error: "m",
            velocity_error: "m/s",
            duration: "s",
            noise: noise.map(|_| NoiseUnits::default()),
            psi: gyro.map(|_| "rad"),
            rate: "rad/s",
            sigma: noise.map(|_| SIGMA_UNITS),
            time: "s",
        },
        values_at_end: quadrature.map(|q| ValuesAtEndJson {
            accuracy: q.values.accuracy,
            accuracy_of: "the errors' scale, relative",
            exact_forms_refused: q.refused.to_string(),
            method: "double-double schedule quadrature",
            work: q.values.work,
        }),
    };
    serde_json::to_string_pretty(&json).expect("JSON of numbers and strings serialises") + "\n"
}

pub(super) fn text_output(
    path: &Path,
    scenario: &Scenario,
    variant: Variant,
    quantities: &[Quantity],
    extras: Extras,
) -> String {
    let Extras {
        note,
        noise,
        quadrature,
        gyro,
    } = extras;
    let duration = scenario.duration;
    let mut out = format!(
        "{}\n  scenario file  {}\n  model          {}: {}\n  dphi           {} (dphi = {} rad)\n  platform       {}\n  frame          {FRAME}\n\n",
        scenario.name,
        path.display(),
        variant.model.name(),
        model_description(variant.model),
        variant.angle.name(),
        plain(scenario.angle_error, 6),
        platform_line(scenario),
    );
    if let Some(g) = gyro {
        // Before the blank line that ends the header.
        out.pop();
        out.push_str(&format!(
            "  gyroscopes     mount {}: psi the attitude error (computed = (I + [psi x]) C^T), dV and dS include the gyro terms\n\n",
            g.mount.name()
        ));
    }
    if let Some(q) = quadrature {
        // Before the blank line that ends the header.
        out.pop();
        out.push_str(&format!(
            "  values at T    by the double-double schedule quadrature, to about {:.0e} of the errors' scale: the exact forms are refused ({})\n\n",
            q.values.accuracy, q.refused
        ));
    }
    let mut rows = vec![[
        "error".to_string(),
        "unit".to_string(),
        match noise {
            None => format!("at T = {} s", plain(duration, 6)),
            Some(_) => format!("at T = {} s, ± 1σ noise", plain(duration, 6)),
        },
        "max |error| over [0, T]".to_string(),
        "reached at t, s".to_string(),
    ]];
    if let Some(g) = gyro {
        // rad, with arcseconds beside: the unit of a gyro datasheet's angles.
        let both = |x: f64| {
            format!(
                "{} ({} arcsec)",
                significant(x, DIGITS),
                significant(x * ARCSEC_PER_RAD, DIGITS)
            )
        };
        for axis in 0..3 {
            let (max, time) = match &g.attitude_maxima {
                Ok(m) if m[axis].value == 0.0 => ("0".to_string(), "-".to_string()),
                Ok(m) => (both(m[axis].value), time_of(&m[axis])),
                Err(_) => ("-".to_string(), "-".to_string()),
            };
            rows.push([
                format!("psi_{}", AXES[axis]),
                "rad".to_string(),
                both(g.attitude_error[axis]),
                max,
                time,
            ]);
        }
    }
    for q in quantities {
        for axis in 0..3 {
            let (max, time) = match q.maxima {
                Some(m) if m[axis].value == 0.0 => ("0".to_string(), "-".to_string()),
                Some(m) => (
                    significant(m[axis].value, DIGITS),
                    match m[axis].repeats_every {
                        Some(period) => {
                            format!(
                                "{}, again every {}",
                                plain(m[axis].time, 6),
                                plain(period, 6)
                            )
                        }
                        None => plain(m[axis].time, 6),
                    },
                ),
                None => ("-".to_string(), "-".to_string()),
            };
            rows.push([
                format!("{}_{}", q.name, AXES[axis]),
                q.unit.to_string(),
                match noise {
                    None => significant(q.at_end[axis], DIGITS),
                    Some(n) => format!(
                        "{} ± {}",
                        significant(q.at_end[axis], DIGITS),
                        significant(n.sigma(q.name == "dS", axis), DIGITS)
                    ),
                },
                max,
                time,
            ]);
        }
    }
    let widths: Vec<usize> = (0..5)
        .map(|j| rows.iter().map(|r| r[j].chars().count()).max().unwrap_or(0))
        .collect();
    for r in &rows {
        let line = format!(
            "{:<w0$}  {:<w1$}  {:>w2$}  {:>w3$}  {:>w4$}",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            w0 = widths[0],
            w1 = widths[1],
            w2 = widths[2],
            w3 = widths[3],
            w4 = widths[4]
        );
        out.push_str(line.trim_end());
        out.push('\n');
    }
    if let Some(noise) = noise {
        out.push_str(&noise.text_lines(duration));
    }
    if let Some(note) = note {
        out.push_str(&format!("note: {note}\n"));
    }
    if let Some(Err(e)) = gyro.map(|g| &g.attitude_maxima) {
        out.push_str(&format!("note: max |psi| over [0, T] not computed: {e}\n"));
    }
    out
}

/// When a maximum is first reached, and its period if it comes back.
fn time_of(m: &RunMaximum) -> String {
    match m.repeats_every {
        Some(period) => format!("{}, again every {}", plain(m.time, 6), plain(period, 6)),
        None => plain(m.time, 6),
    }
}

/// The platform in a line: the rate and periods, or the schedule's cycle.
fn platform_line(scenario: &Scenario) -> String {
    let duration = scenario.duration;
    let run = format!(
        "T = {} s ({} min)",
        plain(duration, 6),
        plain(duration / 60.0, 6)
    );
    match &scenario.platform {
        &Platform::Continuous(rate) => format!(
            "w = {} rad/s, {} periods in {run}",
            plain(rate, 6),
            significant(scenario.periods().unwrap_or(f64::NAN), DIGITS)
        ),
        Platform::Schedule(s) => format!(
            "schedule of {} stage{}, cycle T_c = {} s, {} cycles in {run}",
            s.stages().len(),
            if s.stages().len() == 1 { "" } else { "s" },
            plain(s.cycle(), 6),
            significant(duration / s.cycle(), DIGITS)
        ),
    }
}
