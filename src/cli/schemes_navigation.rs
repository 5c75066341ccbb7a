//! `rotmod schemes --navigation --scenario FILE`: the shipped schemes
//! compared through the navigation loop of the scenario's `[navigation]`
//! table (issue 19), with the scenario's own platform as the last row.

use std::path::Path;

use anyhow::anyhow;

use rotmod::Scenario;
use rotmod::model::gyro::Mount;
use rotmod::model::schedule::schemes::shipped_schemes;
use rotmod::output::reports::schemes_navigation::{navigation_at, navigation_comparison_table};

use super::Failure;
use super::args::TableFormat;

/// Runs `rotmod schemes --navigation` on the scenario at `path`.
pub fn schemes_navigation(path: &Path, format: TableFormat) -> Result<String, Failure> {
    let file = path.display().to_string();
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    let Some(nav) = scenario.navigation else {
        return Err(Failure::Input(anyhow!(
            "{file}: --navigation needs a [navigation] table in the scenario (its loop, latitude and vertical are the comparison's)"
        )));
    };
    if scenario.gyro_mount == Some(Mount::Platform) {
        return Err(Failure::Input(anyhow!(
            "{file}: gyroscopes.mount = \"platform\" with [navigation]: the navigation loop is modelled for the gyros on the block (mount = \"block\")"
        )));
    }
    let mut rows = Vec::new();
    for scheme in shipped_schemes() {
        let row = navigation_at(&scenario, &nav, &scheme.platform)
            .map_err(|e| Failure::Input(anyhow!("{file}: scheme {}: {e}", scheme.name)))?;
        rows.push((scheme.name.clone(), row));
    }
    let own = navigation_at(&scenario, &nav, &scenario.platform)
        .map_err(|e| Failure::Input(anyhow!("{file}: its own platform: {e}")))?;
    rows.push(("(this scenario's own platform)".to_string(), own));
    // A row whose ψ leaves the small angles is said, as schemes says it
    // of the gyros' open-loop part: the closed form is first order in ψ.
    for (name, row) in &rows {
        if let Ok(m) = &row.maxima
            && let Some(worst) = (m.attitude.iter()).max_by(|a, b| a.value.total_cmp(&b.value))
            && worst.value > rotmod::numeric::warnings::ATTITUDE_BOUND
        {
            let warning = rotmod::numeric::warnings::Warning::LargeAttitude {
                value: worst.value,
                time: worst.time,
            };
            super::output::note(&format!("warning: {file}: {name}: {warning}"));
        }
    }
    let mut table = navigation_comparison_table(&scenario, &nav, &rows);
    table.caption = format!("{} (errors from {file})", table.caption);
    let comment = if matches!(format, TableFormat::Latex) {
        "% "
    } else {
        ""
    };
    let head = format!(
        "{comment}rotmod schemes --navigation: the {} shipped schemes of scenarios/schemes/ and the scenario's own platform, through the navigation loop of {} ({file})\n\n",
        rows.len() - 1,
        scenario.name
    );
    Ok(head + &super::schemes::render(&table, format))
}
