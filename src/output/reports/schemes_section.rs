//! The schemes comparison of `reproduce`'s report: the table of `rotmod
//! schemes` for the report's scenario, the figure of error growth, and a
//! sentence (LaTeX) on what they show, its figures from the computation.

use crate::model::frames::Model;
use crate::model::scenario::Scenario;
use crate::output::figures::scheme_growth::{
    GROWTH_DATA_FILE, GrowthCurve, GrowthQuantity, SchemeGrowth, growth_point_times, growth_times,
};
use crate::output::format::escape::escape;
use crate::output::format::table::Table;
use crate::output::reports::schemes::{SchemeFigures, comparison_table, figures_and_samples};

/// A shipped scheme's errors could not be derived, or are not finite
/// numbers for the scenario.
#[derive(Debug, thiserror::Error)]
#[error("schemes comparison: scheme {scheme}: {reason}")]
pub struct SchemesError {
    /// The scheme.
    pub scheme: String,
    /// What went wrong.
    pub reason: String,
}

/// The model the schemes are compared in: the default of every command.
pub const SCHEMES_MODEL: Model = Model::Complete;

/// The schemes comparison for `scenario`'s errors: the table of
/// [`comparison_table`] (as `rotmod schemes`), the figure of error growth,
/// and a sentence on what they show (LaTeX), its figures from the
/// computation.
pub fn schemes_comparison(
    scenario: &Scenario,
) -> Result<(Table, SchemeGrowth, String), SchemesError> {
    let times = growth_times(scenario.duration);
    let mut rows: Vec<(String, SchemeFigures)> = Vec::new();
    let mut curves = Vec::new();
    for scheme in crate::model::schedule::schemes::shipped_schemes() {
        let failed = |reason: String| SchemesError {
            scheme: scheme.name.clone(),
            reason,
        };
        let (f, samples) = figures_and_samples(scenario, &scheme, SCHEMES_MODEL, &times)
            .map_err(|e| failed(e.to_string()))?;
        let values: Vec<f64> = samples
            .iter()
            .map(|(_, s)| s[0].hypot(s[2]) / 1e3)
            .collect();
        let finite = [
            f.velocity_at_end,
            f.position_at_end,
            f.vertical_velocity,
            f.vertical_position,
        ];
        if !(finite.iter().chain(&values)).all(|x| x.is_finite()) {
            return Err(failed(format!(
                "the errors of {} are not finite numbers over [0, {} s]",
                scenario.name, scenario.duration
            )));
        }
        curves.push(GrowthCurve::from_samples(&scheme.name, &values));
        rows.push((scheme.name.clone(), f));
    }
    let table = comparison_table(scenario, &rows, SCHEMES_MODEL);
    let growth = SchemeGrowth {
        title: "Error growth per rotation scheme: horizontal position error".into(),
        errors: format!(
            "errors of {}, {} model",
            scenario.name,
            SCHEMES_MODEL.name()
        ),
        times: growth_point_times(scenario.duration),
        curves,
        quantity: GrowthQuantity::horizontal_position(),
        data_file: GROWTH_DATA_FILE.into(),
    };
    let text = format!(
        "{} Table: {}.",
        schemes_sentence(scenario, &rows),
        escape(&table.caption)
    );
    Ok((table, growth, text))
}

/// A length in m, to 3 significant digits, in km from 1 km up.
fn length(metres: f64) -> String {
    let (x, unit) = if metres.abs() >= 1e3 {
        (metres / 1e3, "km")
    } else {
        (metres, "m")
    };
    if x == 0.0 || !x.is_finite() {
        return format!("{x} {unit}");
    }
    let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$} {unit}")
}

/// A ratio in LaTeX, to 2 significant digits: `3.4`, `42`, and from 100
/// on as the schemes table writes its numbers, $9.2\times10^{5}$.
fn ratio_tex(ratio: f64) -> String {
    if ratio < 100.0 {
        let digits = if ratio < 10.0 { 1 } else { 0 };
        return format!("{ratio:.digits$}");
    }
    let (mantissa, exponent) = format!("{ratio:.1e}")
        .split_once('e')
        .map(|(m, e)| (m.to_string(), e.to_string()))
        .unwrap_or_default();
    format!("${mantissa}\\times10^{{{exponent}}}$")
}

/// What the comparison shows, in one or two sentences, as LaTeX.
fn schemes_sentence(scenario: &Scenario, rows: &[(String, SchemeFigures)]) -> String {
    let peak = |f: &SchemeFigures| {
        if f.position_max.is_nan() {
            f.position_at_end
        } else {
            f.position_max
        }
    };
    let by_peak = |a: &&(String, SchemeFigures), b: &&(String, SchemeFigures)| {
        peak(&a.1).total_cmp(&peak(&b.1))
    };
    let Some(best) = rows.iter().min_by(by_peak) else {
        return "No scheme was compared.".into();
    };
    let worst = rows.iter().max_by(by_peak).unwrap_or(best);
    let km = |x: f64| length(x);
    let text = format!(
        "With the errors of {} over T = {} s, the horizontal position error peaks at {} under {} (the worst scheme) and at {} under {} (the best)",
        scenario.name,
        scenario.duration,
        km(peak(&worst.1)),
        worst.0,
        km(peak(&best.1)),
        best.0
    );
    let mut text = escape(&text);
    let ratio = peak(&worst.1) / peak(&best.1);
    if ratio.is_finite() {
        text += &format!(", {} times less", ratio_tex(ratio));
    }
    text.push_str(". The table gives, per scheme, the errors at $T$ and their maxima over $[0, T]$; the figure, the horizontal position error against time.");
    text
}
