//! `rotmod eval`: the closed forms at a scenario's duration T, and the
//! maximum of each |error| over [0, T] with the time it is reached (on a
//! rotating platform the value at T is a snapshot of the phase).

use std::path::Path;

use rotmod::{ClosedForms, PlatformForms, Scenario, Var, Variant, derive};

use super::Failure;
use super::args::EvalFormat;
use super::eval_noise::noise_report;
use super::eval_output::{AXES, ByQuadrature, Quantity, json_output, text_output};
use super::number::plain;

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
