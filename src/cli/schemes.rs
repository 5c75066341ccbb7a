//! `rotmod schemes`: what each shipped rotation scheme cancels, exactly,
//! and the errors of one scenario under each.

use std::path::Path;

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::output::format::table::Table;
use rotmod::output::reports::schemes::{comparison_table, cycle_errors, residual_table};

use super::Failure;
use super::args::TableFormat;

/// The scenario the schemes are compared on when none is given.
const DEFAULT_SCENARIO: &str = include_str!("../../scenarios/tactical-grade.toml");

pub(super) fn render(t: &Table, format: TableFormat) -> String {
    match format {
        TableFormat::Text => t.text(),
        TableFormat::Markdown => format!("{}\n\n{}", t.caption, t.markdown()),
        TableFormat::Latex => t.latex(),
    }
}

/// Every shipped scheme's residuals, then the comparison for `scenario`.
pub fn schemes(
    scenario: Option<&Path>,
    model: Model,
    format: TableFormat,
    max_quadrature_work: f64,
) -> Result<String, Failure> {
    let own = scenario.is_some();
    let (scenario, file) = match scenario {
        Some(path) => {
            let s = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
            if s.navigation.is_some() {
                return Err(Failure::Input(anyhow::anyhow!(
                    "{}: [navigation]: `rotmod schemes` compares the schemes open loop and does not model the navigation loop; `rotmod schemes --navigation --scenario FILE` compares them under the loop (remove the table for the paper's open loop)",
                    path.display()
                )));
            }
            (s, path.display().to_string())
        }
        None => {
            let file = "scenarios/tactical-grade.toml (embedded)".to_string();
            let s =
                Scenario::parse(DEFAULT_SCENARIO, &file).map_err(|e| Failure::Input(e.into()))?;
            (s, file)
        }
    };
    // A comment line in LaTeX, so that the file can be \input as it is.
    let comment = if matches!(format, TableFormat::Latex) {
        "% "
    } else {
        ""
    };
    let mut out = format!(
        "{comment}rotmod schemes: the {} shipped schemes of scenarios/schemes/, their exact residuals per cycle, then the errors of {} ({file}) under each, {} model\n\n",
        rotmod::model::schedule::schemes::SHIPPED_SCHEMES.len(),
        scenario.name,
        model.name()
    );
    if matches!(format, TableFormat::Latex) {
        // The tables are booktabs tabulars: say so where a reader pastes them.
        out.insert_str(
            out.len() - 1,
            "% The tables need \\usepackage{booktabs} (\\toprule, \\midrule, \\bottomrule) in the preamble.\n",
        );
    }
    let mut rows = Vec::new();
    // With a [gyroscopes] table, the gyros' part at T under each scheme,
    // as `rotmod eval` gives it.
    let mut gyro_rows = Vec::new();
    let gyro_at_end = |platform: &rotmod::Platform, row: &str| {
        rotmod::output::reports::schemes_gyro_comparison::gyro_at_end(&scenario, platform)
            .map_err(|e| Failure::Input(anyhow::anyhow!("{file}: {row}: the gyros: {e}")))
    };
    for scheme in rotmod::model::schedule::schemes::shipped_schemes() {
        let errors = cycle_errors(&scheme.platform)
            .map_err(|e| Failure::Input(anyhow::anyhow!("scheme {}: {e}", scheme.name)))?;
        out += &render(&residual_table(&scheme, &errors), format);
        out.push('\n');
        let gyro = rotmod::output::reports::schemes_gyro::gyro_cycle(&scheme.platform)
            .map_err(|e| Failure::Input(anyhow::anyhow!("scheme {}: {e}", scheme.name)))?;
        out += &render(
            &rotmod::output::reports::schemes_gyro::gyro_residual_table(&scheme, &gyro),
            format,
        );
        out.push('\n');
        let figures = rotmod::output::reports::schemes::figures(&scenario, &scheme, model)
            .map_err(|e| Failure::Input(anyhow::anyhow!("scheme {}: {e}", scheme.name)))?;
        let values = [
            figures.velocity_at_end,
            figures.position_at_end,
            figures.vertical_velocity,
            figures.vertical_position,
        ];
        if values.iter().any(|x| !x.is_finite()) {
            return Err(Failure::Input(anyhow::anyhow!(
                "{file}: run.duration = {} s: the errors of scheme {} are not finite numbers there",
                scenario.duration,
                scheme.name
            )));
        }
        rows.push((scheme.name.clone(), figures));
        if scenario.gyro_mount.is_some() {
            let row = format!("scheme {}", scheme.name);
            gyro_rows.push((scheme.name.clone(), gyro_at_end(&scheme.platform, &row)?));
        }
    }
    // The scenario's own platform as a row, under eval's rules: an error
    // where eval refuses it, the quadrature's values at T where eval
    // falls back to it.
    let mut by_quadrature = None;
    if own {
        // eval's own refusals and warnings of this platform (a phase it
        // cannot resolve, a rounding it must say): the row was printed
        // where eval exits 2 (hostile-17b item 6: rate = 1e27).
        let options = rotmod::Options {
            model,
            max_quadrature_work,
            ..rotmod::Options::default()
        };
        let evaluation = rotmod::evaluate(&scenario, &options)
            .map_err(|e| Failure::Input(anyhow::anyhow!("{file}: its own platform: {e}")))?;
        for warning in &evaluation.warnings {
            super::output::note(&format!("warning: {file}: its own platform: {warning}"));
        }
        let (figures, quadrature) = rotmod::output::reports::schemes::own_platform_figures(
            &scenario,
            model,
            max_quadrature_work,
        )
        .map_err(|e| Failure::Input(anyhow::anyhow!("{file}: its own platform: {e}")))?;
        by_quadrature = quadrature;
        let values = [
            figures.velocity_at_end,
            figures.position_at_end,
            figures.vertical_velocity,
            figures.vertical_position,
        ];
        if values.iter().any(|x| !x.is_finite()) {
            return Err(Failure::Input(anyhow::anyhow!(
                "{file}: run.duration = {} s: the errors of its own platform are not finite numbers there",
                scenario.duration
            )));
        }
        let own_row = "(this scenario's own platform)";
        if scenario.gyro_mount.is_some() {
            // After the accelerometers' row: their quadrature has bounded
            // the work of the gyros' over the same segments.
            let part = gyro_at_end(&scenario.platform, "its own platform")?;
            gyro_rows.push((own_row.to_string(), part));
        }
        rows.push((own_row.to_string(), figures));
    }
    let schemes = rotmod::model::schedule::schemes::shipped_schemes();
    let cancels = rotmod::output::reports::schemes_gyro::cancels_table(&schemes)
        .map_err(|e| Failure::Input(anyhow::anyhow!("the shipped schemes: {e}")))?;
    out += &render(&cancels, format);
    out.push('\n');
    let mut table = comparison_table(&scenario, &rows, model);
    table.caption = format!("{} (errors from {file})", table.caption);
    if let Some(q) = by_quadrature {
        table.caption = format!(
            "{}; the scenario's own platform: its exact forms are refused for their size, its values at T are by the double-double schedule quadrature, to about {:.0e} of the errors' scale, and its max is not searched",
            table.caption, q.accuracy
        );
    }
    if !gyro_rows.is_empty() {
        table.caption += "; the accelerometers' errors alone: the gyros' part is the next table";
    }
    out += &render(&table, format);
    // A row whose ψ leaves the small angles is said, as `eval` says it
    // (it was silent here at 3.18 rad: hostile try of issue 18).
    for (row, part) in &gyro_rows {
        let (value, time) = part.largest_attitude();
        if value > rotmod::numeric::warnings::ATTITUDE_BOUND {
            let warning = rotmod::numeric::warnings::Warning::LargeAttitude { value, time };
            super::output::note(&format!("warning: {file}: {row}: {warning}"));
        }
    }
    if !gyro_rows.is_empty() {
        let mut gyro = rotmod::output::reports::schemes_gyro_comparison::gyro_comparison_table(
            &scenario, &gyro_rows,
        );
        gyro.caption = format!("{} (errors from {file})", gyro.caption);
        out.push('\n');
        out += &render(&gyro, format);
    }
    Ok(out)
}
