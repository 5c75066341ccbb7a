//! `rotmod eval`: the closed forms at a scenario's duration T, and the
//! maximum of each |error| over [0, T] with the time it is reached (on a
//! rotating platform the value at T is a snapshot of the phase). What is
//! reported is `rotmod::evaluate`'s; this file and `eval_output.rs` format it.

use std::path::Path;

use rotmod::{Options, Scenario, Variant, evaluate};

use super::Failure;
use super::args::EvalFormat;
use super::eval_noise::NoiseReport;
use super::eval_output::{Extras, Quantity, json_output, text_output};

pub fn eval(
    path: &Path,
    variant: Variant,
    format: EvalFormat,
    (max_quadrature_work, max_cycles_walked, max_scan_samples): (f64, u64, u64),
) -> Result<String, Failure> {
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    if let Some(nav) = &scenario.navigation {
        return super::navigation::eval_navigation(
            path,
            &scenario,
            nav,
            format,
            (max_cycles_walked, max_scan_samples),
        );
    }
    let options = Options {
        model: variant.model,
        angle: variant.angle,
        max_quadrature_work,
    };
    let evaluation = evaluate(&scenario, &options)
        .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
    for warning in &evaluation.warnings {
        super::output::note(&format!("warning: {}: {warning}", path.display()));
    }
    // A maximum not computed is said where warnings go, not only in the
    // output's note: the user asked for it (a dropped maximum, exit 0).
    if let Err(why) = &evaluation.maxima {
        super::output::note(&format!("warning: {}: {why}", path.display()));
    }
    let maxima = evaluation.maxima.as_ref().ok();
    let quantities = [
        Quantity {
            name: "dV",
            unit: "m/s",
            at_end: evaluation.velocity_error,
            maxima: maxima.map(|m| m.velocity_error),
        },
        Quantity {
            name: "dS",
            unit: "m",
            at_end: evaluation.position_error,
            maxima: maxima.map(|m| m.position_error),
        },
    ];
    let note = evaluation.maxima.as_ref().err().map(ToString::to_string);
    let noise = scenario
        .noise
        .clone()
        .zip(evaluation.noise)
        .map(|(noise, covariance)| NoiseReport { noise, covariance });
    let noise = noise.as_ref();
    let extras = Extras {
        note,
        noise,
        quadrature: evaluation.quadrature.as_ref(),
        gyro: evaluation.gyro.as_ref(),
    };
    Ok(match format {
        EvalFormat::Json => json_output(path, &scenario, variant, &quantities, extras),
        EvalFormat::Text => text_output(path, &scenario, variant, &quantities, extras),
    })
}
