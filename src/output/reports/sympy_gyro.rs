//! The gyro channel's data for the SymPy export (issue 18): every
//! per-parameter form of ψ, ΔV, ΔS that `rotmod derive --gyro` prints,
//! for continuous rotation (both mounts, any T and whole periods), the
//! static platform (both mounts) and one cycle of each exported schedule
//! (both mounts). `check_sympy.py` rebuilds the channel on its own (ω_rel
//! from C, ψ integrated, ψ × A_P) and compares each form.

use nalgebra::Vector3;
use serde::Serialize;

use crate::algebra::expr::Expr;
use crate::algebra::symbol::Var;
use crate::model::frames::Periods;
use crate::model::gyro::{GyroDerivation, Mount};
use crate::model::schedule::Platform;
use crate::model::schedule::gyro::GyroScheduleDerivation;
use crate::model::schedule::schemes::{example_schemes, shipped_schemes};
use crate::model::sources::Source;

/// `DATA["gyro"]`.
#[derive(Serialize)]
pub struct GyroData {
    continuous: Vec<GyroForms>,
    schedules: Vec<GyroScheduleForms>,
    #[serde(rename = "static")]
    still: Vec<GyroForms>,
}

/// One mount's per-parameter forms at T.
#[derive(Serialize)]
struct GyroForms {
    mount: &'static str,
    parameters: Vec<ParameterForms>,
    periods: Periods,
}

/// One scheme's per-parameter forms after one cycle, per mount (its stages
/// are in `DATA["schedules"]`, under the same name).
#[derive(Serialize)]
struct GyroScheduleForms {
    mounts: Vec<GyroForms>,
    scheme: String,
}

/// One parameter's forms, in the claim syntax.
#[derive(Serialize)]
struct ParameterForms {
    #[serde(rename = "dS")]
    position: [String; 3],
    psi: [String; 3],
    symbol: String,
    #[serde(rename = "dV")]
    velocity: [String; 3],
}

const MOUNTS: [Mount; 2] = [Mount::Block, Mount::Platform];

/// How many forms (entries of ψ, ΔV, ΔS per parameter) the data holds for
/// each mount and stretch: every gyro parameter (12: G0, G1, γ) × 3
/// quantities, one check each.
pub fn checks_per_mount() -> usize {
    let parameters: usize = Source::GYROSCOPES.iter().map(|s| s.symbols().len()).sum();
    parameters * 3
}

fn forms(mount: Mount, periods: Periods, parameters: Vec<(Var, [Vector3<Expr>; 3])>) -> GyroForms {
    let strings = |v: &Vector3<Expr>| [0, 1, 2].map(|i| v[i].to_string());
    GyroForms {
        mount: mount.name(),
        periods,
        parameters: parameters
            .into_iter()
            .map(|(v, [psi, dv, ds])| ParameterForms {
                position: strings(&ds),
                psi: strings(&psi),
                symbol: v.to_string(),
                velocity: strings(&dv),
            })
            .collect(),
    }
}

/// The data. **Panics** if a shipped scheme does not derive: `cargo test`
/// derives them all.
pub fn gyro_data() -> GyroData {
    let continuous = [Periods::Any, Periods::Whole]
        .into_iter()
        .flat_map(|periods| {
            MOUNTS.map(|m| {
                forms(
                    m,
                    periods,
                    GyroDerivation::continuous(m, periods).per_parameter(),
                )
            })
        })
        .collect();
    let still = MOUNTS
        .map(|m| {
            let d = GyroDerivation::static_platform(m);
            forms(m, Periods::Any, d.per_parameter())
        })
        .into();
    let schedules = shipped_schemes()
        .into_iter()
        .chain(example_schemes())
        .filter_map(|scheme| match scheme.platform {
            Platform::Schedule(s) => Some((scheme.name, s)),
            Platform::Continuous(_) => None,
        })
        .map(|(name, s)| {
            let mounts = MOUNTS
                .map(|m| {
                    let d = GyroScheduleDerivation::with_mount(&s, m)
                        .unwrap_or_else(|e| panic!("shipped scheme {name}: {e}"));
                    let parameters = GyroScheduleDerivation::per_parameter(&d.cycle_end);
                    forms(m, Periods::Any, parameters)
                })
                .into();
            GyroScheduleForms {
                mounts,
                scheme: name,
            }
        })
        .collect();
    GyroData {
        continuous,
        schedules,
        still,
    }
}

/// The script's gyro checks: per mount, 4 stretches of continuous rotation
/// and the static platform (any T, whole periods, static), and one cycle of
/// each of `schedules` exported schemes.
pub fn exported_gyro_checks(schedules: usize) -> usize {
    MOUNTS.len() * checks_per_mount() * (3 + schedules)
}
