//! `rotmod eval`: the closed forms at a scenario's duration T, and the
//! maximum of each |error| over [0, T] with the time it is reached (on a
//! rotating platform the value at T is a snapshot of the phase).

use std::path::Path;

use serde_json::json;

use rotmod::{ClosedForms, Model, PlatformForms, RunMaximum, Scenario, Var, Variant, derive};

use super::Failure;
use super::args::EvalFormat;
use super::eval_noise::{NoiseReport, noise_report};
use super::number::{plain, significant};

/// The frame of ΔV and ΔS, in words.
const FRAME: &str = "instrument frame P: x and z horizontal, y the rotation axis";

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
struct Quantity {
    name: &'static str,
    unit: &'static str,
    at_end: [f64; 3],
    maxima: Option<[RunMaximum; 3]>,
}

/// Values at T from the schedule quadrature, and why the exact forms
/// were refused.
struct ByQuadrature {
    values: rotmod::QuadratureValues,
    refused: String,
}

pub fn eval(
    path: &Path,
    variant: Variant,
    format: EvalFormat,
    max_quadrature_work: f64,
) -> Result<String, Failure> {
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    let values = &scenario;
    let at = |t: f64| {
        move |v: &Var| match v {
            Var::Time => Some(t),
            other => values.value(other),
        }
    };
    let mut quadrature = None;
    // Continuous rotation: each form alone (the scan evaluates one of six);
    // a schedule: its piecewise forms, all six at a time.
    let (continuous, scheduled) = match &scenario.schedule {
        None => (Some(ClosedForms::new(&derive(variant))), None),
        Some(_) => match PlatformForms::new(
            &scenario.platform(),
            variant.model,
            variant.angle,
            scenario.angle_error,
        ) {
            Ok(forms) => (None, Some(forms)),
            // The exact forms are refused for their size, not for the
            // scenario: the values at T by the double-double quadrature.
            Err(refused) if refused.is_size_limit() => {
                let values = rotmod::quadrature_at_end(
                    &scenario,
                    variant.model,
                    variant.angle,
                    max_quadrature_work,
                )
                .map_err(|e| {
                    Failure::Input(anyhow::anyhow!(
                        "{}: {refused}; and the quadrature instead: {e}",
                        path.display()
                    ))
                })?;
                quadrature = Some(ByQuadrature {
                    values,
                    refused: refused.to_string(),
                });
                (None, None)
            }
            Err(e) => {
                return Err(Failure::Input(anyhow::anyhow!("{}: {e}", path.display())));
            }
        },
    };
    let value_of = |v: &Var| values.value(v);
    // A schedule's forms bound to the values once; no memo of times: the
    // one-pass scan below evaluates each sampled time once.
    let bound = match &scheduled {
        Some(PlatformForms::Schedule(forms)) => Some(forms.bind(&value_of).ok_or_else(|| {
            Failure::Input(anyhow::anyhow!(
                "{}: a value of the model is missing",
                path.display()
            ))
        })?),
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
            _ => f64::NAN,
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
    // The phase of the fastest turn at T is resolved to about |ωT|·1e-31
    // rad (double-double; `rotmod::PHASE_EXACT_FROM`): past 1e21 rad, said.
    let phase = scheduled
        .as_ref()
        .map_or(scenario.rate, PlatformForms::scan_rate)
        * scenario.duration;
    if phase > 1e21 {
        super::output::note(&format!(
            "warning: {}: the phase at T, w*T = {phase:.3e} rad, is resolved to about {:.1e} rad: the periodic parts of the values at T carry that error",
            path.display(),
            phase * 1e-31
        ));
    }
    // A rate is read as the nearest double, a stage angle as its exact
    // decimal: where the difference shows in the phase at T (1e-9 rad in
    // the periodic parts; 6e-6 rad at 1e12 s at 0.63 rad/s), said.
    let rate_rounding = scenario.rate_phase_rounding();
    if rate_rounding.abs() > 1e-9 {
        super::output::note(&format!(
            "warning: {}: platform.rate = {} is used as the nearest double, {:.25}, not the exact decimal: at T the phase differs from the decimal's by {rate_rounding:.2e} rad, which the periodic parts of the values carry",
            path.display(),
            scenario.rate,
            scenario.rate
        ));
    }
    let at_end = match &quadrature {
        Some(q) => {
            let (v, s) = (q.values.velocity, q.values.position);
            [v[0], v[1], v[2], s[0], s[1], s[2]]
        }
        None => all(scenario.duration),
    };
    let dv = [at_end[0], at_end[1], at_end[2]];
    let ds = [at_end[3], at_end[4], at_end[5]];
    let check_end = |name: &str, position: bool, at_end: [f64; 3]| -> Result<(), Failure> {
        for (axis, x) in AXES.into_iter().zip(at_end) {
            if !x.is_finite() {
                let why = not_finite(&scenario, name, axis, x, scenario.duration, position);
                return Err(Failure::Input(anyhow::anyhow!("{}: {why}", path.display())));
            }
        }
        Ok(())
    };
    // ΔV at T is checked before any scan (as when each was scanned alone).
    check_end("dV", false, dv)?;
    // The six maxima over [0, T] from one period's forms and the growth
    // law, for any T (`rotmod::run_maxima`).
    let continuous_forms;
    let platform_forms = match (&scheduled, &quadrature) {
        (Some(forms), _) => Some(forms),
        (None, Some(_)) => None,
        (None, None) => {
            continuous_forms = PlatformForms::new(
                &scenario.platform(),
                variant.model,
                variant.angle,
                scenario.angle_error,
            )
            .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
            Some(&continuous_forms)
        }
    };
    let (maxima, note) = match platform_forms {
        Some(forms) => match rotmod::run_maxima(forms, &value_of, scenario.duration) {
            Ok(m) => (Some(m), None),
            Err(e) => (None, Some(format!("max |error| over [0, T] not computed: {e}"))),
        },
        None => (
            None,
            Some(
                "max |error| over [0, T] not computed: the schedule's exact forms are refused, and the quadrature gives the values at T only"
                    .to_string(),
            ),
        ),
    };
    let mut quantities = Vec::new();
    for (position, name, unit, at_end) in [(false, "dV", "m/s", dv), (true, "dS", "m", ds)] {
        check_end(name, position, at_end)?;
        let maxima = maxima.map(|m| {
            let k = if position { 3 } else { 0 };
            [m[k], m[k + 1], m[k + 2]]
        });
        if let Some(m) = maxima {
            for (axis, m) in AXES.into_iter().zip(m) {
                if !m.value.is_finite() {
                    let why = not_finite(&scenario, name, axis, m.value, m.time, position);
                    return Err(Failure::Input(anyhow::anyhow!("{}: {why}", path.display())));
                }
            }
        }
        quantities.push(Quantity {
            name,
            unit,
            at_end,
            maxima,
        });
    }
    let noise = noise_report(path, &scenario)?;
    let noise = noise.as_ref();
    Ok(match format {
        EvalFormat::Json => json_output(
            path,
            &scenario,
            variant,
            &quantities,
            note,
            noise,
            quadrature.as_ref(),
        ),
        EvalFormat::Text => text_output(
            path,
            &scenario,
            variant,
            &quantities,
            note,
            noise,
            quadrature.as_ref(),
        ),
    })
}

fn json_output(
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

fn text_output(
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

/// Why `quantity` along `axis` at time `t` is `value`, not a number: what
/// overflowed, and the scenario's value that made it.
fn not_finite(
    scenario: &Scenario,
    quantity: &str,
    axis: char,
    value: f64,
    t: f64,
    position: bool,
) -> String {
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
    format!(
        "{quantity}_{axis} at t = {} s is {value}, not a finite number: {what}; {cause}. Shorten the run or reduce the values",
        plain(t, 6)
    )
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
