//! `rotmod derive`: the derived error matrices of a variant.

use std::path::Path;

use serde::Serialize;

use rotmod::model::frames::AngleTreatment;
use rotmod::output::format::render::Grouping;
use rotmod::{Scenario, Variant};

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

/// The `variant` key of `derive --scenario` on a continuous rotation.
#[derive(Serialize)]
struct ContinuousVariantJson<'a> {
    angle_error: f64,
    dphi: &'static str,
    duration: f64,
    model: &'static str,
    periods: &'static str,
    rate: f64,
    scenario: &'a str,
    scenario_file: String,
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
        let s = super::navigation::load_open_loop(path, "derive")?;
        super::refuse_gyroscopes(
            &s,
            path,
            "derive",
            "`rotmod derive --gyro --scenario` gives the gyro channel's forms, `rotmod eval` the whole error",
        )?;
        return match s.schedule() {
            Some(schedule) => derive_schedule(path, &s, schedule, variant, group, format),
            None => Ok(derive_continuous(path, &s, variant, group, format)),
        };
    }
    let d = rotmod::derive(variant);
    let title = format!(
        "Derived errors: model {}, dphi {}, {} periods",
        variant.model.name(),
        variant.angle.name(),
        variant.periods.name()
    );
    Ok(match format {
        DeriveFormat::Text => rotmod::output::format::render::text(&d, &title, group),
        DeriveFormat::Latex => rotmod::output::format::render::latex(&d, &title, group),
        DeriveFormat::Json => {
            serde_json::to_string_pretty(&rotmod::output::format::render::json(
                &d,
                variant_json(variant),
            ))
            .expect("JSON of strings serialises")
                + "\n"
        }
    })
}

/// The exact errors of a schedule after one cycle, and the growth law.
fn derive_schedule(
    path: &Path,
    scenario: &Scenario,
    schedule: &rotmod::model::schedule::Schedule,
    variant: Variant,
    group: Grouping,
    format: DeriveFormat,
) -> Result<String, Failure> {
    let d = rotmod::model::schedule::derivation::derive_schedule(
        schedule,
        variant.model,
        variant.angle,
        scenario.angle_error,
    )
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
        DeriveFormat::Text => rotmod::output::reports::schedule::schedule_text(&d, &title, group),
        DeriveFormat::Latex => rotmod::output::reports::schedule::schedule_latex(&d, &title, group),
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
            serde_json::to_string_pretty(&rotmod::output::reports::schedule::schedule_json(
                &d, info,
            ))
            .expect("JSON of strings serialises")
                + "\n"
        }
    })
}

/// The errors of a scenario's continuous rotation (or static platform)
/// at its T: the forms for any T (its T is not a whole number of periods
/// in general), symbolic in ω, T, Δφ and the error parameters, the
/// scenario's values of ω, Δφ and T named in the title.
fn derive_continuous(
    path: &Path,
    scenario: &Scenario,
    variant: Variant,
    group: Grouping,
    format: DeriveFormat,
) -> String {
    let variant = Variant {
        periods: rotmod::model::frames::Periods::Any,
        ..variant
    };
    // The caller sends only a scenario without a schedule here.
    let rate = scenario.rate().unwrap_or(0.0);
    let (d, platform) = if rate == 0.0 {
        // ω = 0: the forms in ω divide by it; the static INS's (5)-(8) are
        // its limit.
        (
            rotmod::model::derivation::static_errors(),
            "static platform (rate 0)".to_string(),
        )
    } else {
        (
            rotmod::derive(variant),
            format!(
                "rate w = {} rad/s, {:.6} periods in T",
                rate,
                scenario.periods().unwrap_or(0.0)
            ),
        )
    };
    let title = format!(
        "{} ({}): {platform}, dphi = {} rad, T = {} s; model {}, dphi {}, any T; w, T, dphi and the error parameters symbolic",
        scenario.name,
        path.display(),
        scenario.angle_error,
        scenario.duration,
        variant.model.name(),
        variant.angle.name(),
    );
    match format {
        DeriveFormat::Text => rotmod::output::format::render::text(&d, &title, group),
        DeriveFormat::Latex => rotmod::output::format::render::latex(&d, &title, group),
        DeriveFormat::Json => {
            let info = ContinuousVariantJson {
                angle_error: scenario.angle_error,
                dphi: variant.angle.name(),
                duration: scenario.duration,
                model: variant.model.name(),
                periods: variant.periods.name(),
                rate,
                scenario: &scenario.name,
                scenario_file: path.display().to_string(),
            };
            serde_json::to_string_pretty(&rotmod::output::format::render::json(&d, info))
                .expect("JSON of strings serialises")
                + "\n"
        }
    }
}
