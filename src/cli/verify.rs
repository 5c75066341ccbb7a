//! `rotmod verify`: a verdict on every printed formula, or (`--numeric`)
//! every closed form against quadrature.

use serde::Serialize;

use rotmod::Scenario;
use rotmod::numeric::proof::crosscheck::{self, Comparison};
use rotmod::numeric::real::scalar::Real;

use super::Failure;
use super::args::VerifyFormat;

pub fn verify(format: VerifyFormat) -> Result<String, Failure> {
    let findings = rotmod::paper::claims::verify_paper();
    Ok(match format {
        VerifyFormat::Text => rotmod::output::reports::verdicts::text(&findings),
        VerifyFormat::Json => {
            serde_json::to_string_pretty(&rotmod::output::reports::verdicts::json(&findings))
                .expect("JSON serialises")
                + "\n"
        }
        VerifyFormat::Markdown => {
            let mode2 = Scenario::paper_experiment();
            let mode1 = mode2.with_rate(0.0);
            let table2 = rotmod::paper::table2::table2(&mode1, &mode2);
            let noise = rotmod::paper::table2_noise::table2_noise(&table2, &mode1, &mode2)
                .map_err(|e| Failure::Check(format!("{e}\n")))?;
            rotmod::output::reports::errata::markdown(&findings, &table2, Some(&noise))
        }
    })
}

/// The JSON of `rotmod verify --numeric` (docs/json.md), keys sorted.
#[derive(Serialize)]
struct NumericJson<'a> {
    entries: Vec<ComparisonJson<'a>>,
    tolerance: f64,
    worst: f64,
}

/// One entry: a closed form against its quadrature.
#[derive(Serialize)]
struct ComparisonJson<'a> {
    axis: char,
    case: &'a str,
    closed: f64,
    discrepancy: f64,
    dphi: &'static str,
    model: &'static str,
    periods: f64,
    quadrature: f64,
    quantity: &'static str,
}

pub fn verify_numeric(periods: f64, format: VerifyFormat) -> Result<String, Failure> {
    if !(periods.is_finite() && periods > 0.0) {
        return Err(Failure::Input(anyhow::anyhow!(
            "--periods {periods}: must be a positive number"
        )));
    }
    if periods > crosscheck::MAX_PERIODS {
        return Err(Failure::Input(anyhow::anyhow!(
            "--periods {periods}: the tolerance there, {:.0e} (it grows as periods² with the double-double rounding), is past {:.0e} relative and no longer tells a right closed form from a wrong one; the largest --periods that still checks is {:.0e}",
            crosscheck::tolerance(periods),
            crosscheck::MAX_RELATIVE_TOLERANCE,
            crosscheck::MAX_PERIODS
        )));
    }
    let all = crosscheck::compare(&crosscheck::cases(), periods)
        .map_err(|e| Failure::Input(anyhow::anyhow!("--periods {periods}: {e}")))?;
    let worst = crosscheck::worst(&all).expect("there are cases");
    let tolerance = crosscheck::tolerance(periods);
    let out = match format {
        VerifyFormat::Json => {
            let entries = (all.iter())
                .map(|c| ComparisonJson {
                    axis: c.axis,
                    case: &c.case,
                    closed: c.closed.to_f64(),
                    discrepancy: c.discrepancy,
                    dphi: c.angle.name(),
                    model: c.model.name(),
                    periods: c.periods,
                    quadrature: c.quadrature.to_f64(),
                    quantity: c.quantity,
                })
                .collect();
            let json = NumericJson {
                entries,
                tolerance,
                worst: worst.discrepancy,
            };
            serde_json::to_string_pretty(&json).expect("JSON serialises") + "\n"
        }
        VerifyFormat::Markdown => {
            let mut out = format!(
                "Closed forms against double-double quadrature at {periods} platform periods; \
                 relative discrepancy, tolerance {tolerance:.0e}.\n\n\
                 | case | model | dphi | entry | closed form | quadrature | rel. disc. |\n\
                 |---|---|---|---|---:|---:|---:|\n"
            );
            for c in &all {
                out.push_str(&format!(
                    "| {} | {} | {} | {}{} | {:.16e} | {:.16e} | {:.2e} |\n",
                    c.case,
                    c.model.name(),
                    c.angle.name(),
                    c.quantity,
                    c.axis,
                    c.closed.to_f64(),
                    c.quadrature.to_f64(),
                    c.discrepancy
                ));
            }
            out.push_str(&format!("\n{}\n", summary(&all, worst, periods, tolerance)));
            out
        }
        VerifyFormat::Text => {
            let mut out = format!(
                "{:<24} {:<8} {:<11} {:<3} {:>24} {:>24} {:>10}\n",
                "case", "model", "dphi", "", "closed form", "quadrature", "rel. disc."
            );
            for c in &all {
                out.push_str(&format!(
                    "{:<24} {:<8} {:<11} {}{} {:>24.16e} {:>24.16e} {:>10.2e}\n",
                    c.case,
                    c.model.name(),
                    c.angle.name(),
                    c.quantity,
                    c.axis,
                    c.closed.to_f64(),
                    c.quadrature.to_f64(),
                    c.discrepancy
                ));
            }
            out.push_str(&summary(&all, worst, periods, tolerance));
            out.push('\n');
            out
        }
    };
    // A NaN discrepancy fails.
    if worst.discrepancy.is_nan() || worst.discrepancy > tolerance {
        Err(Failure::Check(out))
    } else {
        Ok(out)
    }
}

/// The last line: how many entries, the worst and the tolerance.
fn summary(all: &[Comparison], worst: &Comparison, periods: f64, tolerance: f64) -> String {
    format!(
        "{} entries at {periods} periods; worst relative discrepancy {:.2e} ({} {} {} {}{}); tolerance {tolerance:.0e}",
        all.len(),
        worst.discrepancy,
        worst.case,
        worst.model.name(),
        worst.angle.name(),
        worst.quantity,
        worst.axis
    )
}
