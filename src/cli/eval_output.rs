//! The text and JSON reports of `rotmod eval`.

use std::path::Path;

use serde_json::json;

use rotmod::{Model, RunMaximum, Scenario, Variant};

use super::eval_noise::NoiseReport;
use super::number::{plain, significant};

/// The frame of ΔV and ΔS, in words.
pub(super) const FRAME: &str = "instrument frame P: x and z horizontal, y the rotation axis";

/// Significant digits of the text output (JSON has every digit).
pub(super) const DIGITS: usize = 4;

pub(super) const AXES: [char; 3] = ['x', 'y', 'z'];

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

/// Values at T from the schedule quadrature, and why the exact forms
/// were refused.
pub(super) struct ByQuadrature {
    pub(super) values: rotmod::QuadratureValues,
    pub(super) refused: String,
}

pub(super) fn json_output(
    path: &Path,
    scenario: &Scenario,
    variant: Variant,
    quantities: &[Quantity],
    note: Option<String>,
    noise: Option<&NoiseReport>,
    quadrature: Option<&ByQuadrature>,
) -> String {
    let maxima = |q: &Quantity| {
        q.maxima.map(|m| {
            m.map(|m| json!({ "value": m.value, "time": m.time, "repeats_every": m.repeats_every }))
                .to_vec()
        })
    };
    let (dv, ds) = (&quantities[0], &quantities[1]);
    let mut value = json!({
        "scenario": scenario.name,
        "scenario_file": path.display().to_string(),
        "model": variant.model.name(),
        "dphi": variant.angle.name(),
        "frame": FRAME,
        "units": {
            "duration": "s", "rate": "rad/s", "angle_error": "rad",
            "dV": "m/s", "dS": "m", "time": "s",
        },
        "rate": scenario.schedule.is_none().then_some(scenario.rate),
        "schedule": scenario.schedule.as_ref().map(|s| json!({
            "stages": s.stages().len(),
            "cycle": s.cycle(),
            "cycles": scenario.duration / s.cycle(),
        })),
        "angle_error": scenario.angle_error,
        "duration": scenario.duration,
        "periods": scenario.schedule.is_none().then(|| scenario.periods()),
        "dV": dv.at_end,
        "dS": ds.at_end,
        "max_abs": if note.is_none() {
            json!({ "dV": maxima(dv), "dS": maxima(ds) })
        } else {
            serde_json::Value::Null
        },
        "max_abs_note": note,
    });
    if let Some(q) = quadrature {
        value["values_at_end"] = json!({
            "method": "double-double schedule quadrature",
            "accuracy": q.values.accuracy,
            "accuracy_of": "the errors' scale, relative",
            "work": q.values.work,
            "exact_forms_refused": q.refused,
        });
    }
    if let Some(noise) = noise {
        noise.add_to_json(&mut value);
    }
    serde_json::to_string_pretty(&value).expect("JSON of numbers and strings serialises") + "\n"
}

pub(super) fn text_output(
    path: &Path,
    scenario: &Scenario,
    variant: Variant,
    quantities: &[Quantity],
    note: Option<String>,
    noise: Option<&NoiseReport>,
    quadrature: Option<&ByQuadrature>,
) -> String {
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
    out
}

/// The platform in a line: the rate and periods, or the schedule's cycle.
fn platform_line(scenario: &Scenario) -> String {
    let duration = scenario.duration;
    let run = format!(
        "T = {} s ({} min)",
        plain(duration, 6),
        plain(duration / 60.0, 6)
    );
    match &scenario.schedule {
        None => format!(
            "w = {} rad/s, {} periods in {run}",
            plain(scenario.rate, 6),
            significant(scenario.periods(), DIGITS)
        ),
        Some(s) => format!(
            "schedule of {} stage{}, cycle T_c = {} s, {} cycles in {run}",
            s.stages().len(),
            if s.stages().len() == 1 { "" } else { "s" },
            plain(s.cycle(), 6),
            significant(duration / s.cycle(), DIGITS)
        ),
    }
}
