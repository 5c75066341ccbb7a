//! The syntax of a noise claim's target, `noise(PROCESS, PLATFORM)[ROW, COL]`
//! ([`Target::Noise`]).

use crate::model::noise::derivation::{NOISE_LABELS, NoisePlatform, NoiseProcess};
use crate::paper::claim::Target;

/// Parses `(PROCESS, PLATFORM)[ROW, COL]`, after `noise`.
pub(crate) fn target(rest: &str) -> Option<Target> {
    let (args, ix) = rest.strip_prefix('(')?.split_once(')')?;
    let (process, platform) = args.split_once(',')?;
    let (row, column) = ix
        .trim()
        .strip_prefix('[')?
        .strip_suffix(']')?
        .split_once(',')?;
    let label = |s: &str| NOISE_LABELS.iter().position(|l| *l == s.trim());
    Some(Target::Noise {
        process: NoiseProcess::from_name(process.trim())?,
        platform: NoisePlatform::from_name(platform.trim())?,
        row: label(row)?,
        column: label(column)?,
    })
}
