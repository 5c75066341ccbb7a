//! `rotmod derive`: the derived error matrices of a variant.

use serde_json::json;

use std::path::Path;

use rotmod::{AngleTreatment, Grouping, Scenario, Variant};

use super::Failure;
use super::args::DeriveFormat;

fn variant_json(v: Variant) -> serde_json::Value {
    json!({ "model": v.model.name(), "dphi": v.angle.name(), "periods": v.periods.name() })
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
        return match &s.schedule {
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
            let info = json!({
                "model": variant.model.name(),
                "dphi": variant.angle.name(),
                "scenario": scenario.name,
                "scenario_file": path.display().to_string(),
                "units": { "cycle": "s", "dV": "m/s", "dS": "m" },
            });
            serde_json::to_string_pretty(&rotmod::schedule_json(&d, info))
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
        periods: rotmod::Periods::Any,
        ..variant
    };
    let (d, platform) = if scenario.rate == 0.0 {
        // ω = 0: the forms in ω divide by it; the static INS's (5)-(8) are
        // its limit.
        (
            rotmod::static_errors(),
            "static platform (rate 0)".to_string(),
        )
    } else {
        (
            rotmod::derive(variant),
            format!(
                "rate w = {} rad/s, {:.6} periods in T",
                scenario.rate,
                scenario.periods()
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
        DeriveFormat::Text => rotmod::derivation_text(&d, &title, group),
        DeriveFormat::Latex => rotmod::derivation_latex(&d, &title, group),
        DeriveFormat::Json => {
            let mut info = variant_json(variant);
            info["scenario"] = json!(scenario.name);
            info["scenario_file"] = json!(path.display().to_string());
            info["rate"] = json!(scenario.rate);
            info["angle_error"] = json!(scenario.angle_error);
            info["duration"] = json!(scenario.duration);
            serde_json::to_string_pretty(&rotmod::derivation_json(&d, info))
                .expect("JSON of strings serialises")
                + "\n"
        }
    }
}
