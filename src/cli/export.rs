//! `rotmod export`: the derivation and the verdicts for an independent
//! re-check, today as a SymPy script.

use std::path::Path;

use super::Failure;
use super::args::ExportFormat;

/// The script, to stdout or to `out`.
pub fn export(format: ExportFormat, out: Option<&Path>) -> Result<String, Failure> {
    let script = match format {
        ExportFormat::Sympy => rotmod::output::reports::sympy::sympy_script(),
    };
    match out {
        None => Ok(script),
        Some(path) => std::fs::write(path, script)
            .map(|()| {
                format!(
                    "wrote {}: run it with `python3 {}` (needs only sympy)\n",
                    path.display(),
                    path.display()
                )
            })
            .map_err(|e| Failure::Output(anyhow::anyhow!("{}: cannot write: {e}", path.display()))),
    }
}
