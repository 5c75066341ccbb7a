//! The commands that do not take a scenario's `[gyroscopes]` table refuse
//! it (exit 2) rather than answer without the gyros in silence.

use std::path::Path;

use rotmod::Scenario;

use super::Failure;

/// Exit 2 when `scenario` (read from `path`) has a `[gyroscopes]` table
/// that `command` would leave out; `instead` says what does take it.
pub fn refuse_gyroscopes(
    scenario: &Scenario,
    path: &Path,
    command: &str,
    instead: &str,
) -> Result<(), Failure> {
    match scenario.gyro_mount {
        None => Ok(()),
        Some(mount) => Err(Failure::Input(anyhow::anyhow!(
            "{}: [gyroscopes] mount = \"{}\": `rotmod {command}` leaves the gyro errors out and would answer without them; {instead}",
            path.display(),
            mount.name()
        ))),
    }
}
