//! `rotmod derive`: the derived error matrices of a variant.

use std::path::Path;

use serde::Serialize;

use rotmod::{AngleTreatment, Grouping, Scenario, Variant};

use super::Failure;
use super::args::DeriveFormat;

/// The `variant` key of `derive`'s JSON (fields in sorted order, as every
/// JSON object of rotmod lists its keys).
#[derive(Serialize)]
struct VariantJson {
    dphi: &'static str,
    model: &'static str,
    periods: &'static str,
}

fn variant_json(v: Variant) -> VariantJson {
    VariantJson {
        dphi: v.angle.name(),
        model: v.model.name(),
        periods: v.periods.name(),
    }
}

/// The `variant` key of `derive --scenario`'s JSON.
#[derive(Serialize)]
struct ScheduleVariantJson<'a> {
    dphi: &'static str,
    model: &'static str,
    scenario: &'a str,
    scenario_file: String,
    units: CycleUnits,
}

/// The units of `derive --scenario`'s JSON.
#[derive(Serialize)]
struct CycleUnits {
    cycle: &'static str,
    #[serde(rename = "dS")]
    position: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
}

/// The matrices of `variant`, split by `group`, in `format`.
///
/// `--group order` needs `--dphi first-order`: with the exact Δφ, cos Δφ
/// and sin Δφ are atoms, not powers of Δφ, and every term would be filed
/// under order 0. It is refused rather than expanded, since expanding is
/// what `--dphi first-order` does, and it says so.
pub fn derive(
    scenario: Option<&Path>,
    variant: Variant,
    group: Grouping,
    format: DeriveFormat,
) -> Result<String, Failure> {
    if group == Grouping::Order && variant.angle == AngleTreatment::Exact {
        return Err(Failure::Input(anyhow::anyhow!(
            "--group order splits the entries by their power of dphi, which needs --dphi first-order: \
             with --dphi exact (the default) cos(dphi) and sin(dphi) are not powers of dphi, and every term would be filed under order 0"
        )));
    }
    if let Some(path) = scenario {
        let s = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
        let Some(schedule) = s.schedule() else {
            return Err(Failure::Input(anyhow::anyhow!(
                "{}: --scenario takes a schedule (`[[platform.stage]]`); this scenario turns continuously (`platform.rate`), whose matrices `rotmod derive` without --scenario gives",
                path.display()
            )));
        };
        return derive_schedule(path, &s, schedule, variant, group, format);
    }
    let d = rotmod::derive(variant);
    let title = format!(
        "Derived errors: model {}, dphi {}, {} periods",
        variant.model.name(),
        variant.angle.name(),
        variant.periods.name()
    );
    Ok(match format {
        DeriveFormat::Text => rotmod::derivation_text(&d, &title, group),
        DeriveFormat::Latex => rotmod::derivation_latex(&d, &title, group),
        DeriveFormat::Json => {
            serde_json::to_string_pretty(&rotmod::derivation_json(&d, variant_json(variant)))
                .expect("JSON of strings serialises")
                + "\n"
        }
    })
}

/// The exact errors of a schedule after one cycle, and the growth law.
fn derive_schedule(
    path: &Path,
    scenario: &Scenario,
    schedule: &rotmod::Schedule,
    variant: Variant,
    group: Grouping,
    format: DeriveFormat,
) -> Result<String, Failure> {
    let d = rotmod::derive_schedule(schedule, variant.model, variant.angle, scenario.angle_error)
        .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
    let title = format!(
        "{} ({}): model {}, dphi {}{}; pi = π, error parameters symbolic",
        scenario.name,
        path.display(),
        variant.model.name(),
        variant.angle.name(),
        if scenario.angle_error == 0.0 {
            " (dphi = 0 in the scenario)"
        } else {
            ""
        }
    );
    Ok(match format {
        DeriveFormat::Text => rotmod::schedule_text(&d, &title, group),
        DeriveFormat::Latex => rotmod::schedule_latex(&d, &title, group),
        DeriveFormat::Json => {
            let info = ScheduleVariantJson {
                dphi: variant.angle.name(),
                model: variant.model.name(),
                scenario: &scenario.name,
                scenario_file: path.display().to_string(),
                units: CycleUnits {
                    cycle: "s",
                    position: "m",
                    velocity: "m/s",
                },
            };
            serde_json::to_string_pretty(&rotmod::schedule_json(&d, info))
                .expect("JSON of strings serialises")
                + "\n"
        }
    })
}
