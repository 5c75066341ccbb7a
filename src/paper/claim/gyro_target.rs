//! The gyro targets of the claim syntax (issue 18): the gyro-induced part
//! of ψ, ΔV or ΔS (the accelerometers' is `dV[i]`'s, by linearity).
//!
//! - `gyro(MOUNT).psi[i]`, `.dV[i]`, `.dS[i]`: at T under continuous
//!   rotation (12), whole periods or any T as the claim's assumptions say;
//! - `gyro(MOUNT, SCHEME).psi[i]`, …: after one cycle of the shipped
//!   scheme `scenarios/schemes/SCHEME.toml` (a schedule; `continuous` is
//!   the first form at T = 2π/ω).
//!
//! MOUNT is `block` or `platform`. A last `.PARAMETER` (`.G1y`) takes
//! the entry's coefficient of that gyro parameter alone (the entries are
//! linear in them): `gyro(block, reversing).dV[x].G1y`.
//!
//! ```
//! use rotmod::paper::claim::ClaimLine;
//! let c: ClaimLine = "gyro(block).psi[y] = -G1y*w*T + G0y*T".parse().unwrap();
//! assert_eq!(c.derived(Default::default()).unwrap(), c.formula);
//! ```

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Dimension, Var};
use crate::model::frames::Periods;
use crate::model::gyro::{GyroDerivation, Mount};
use crate::model::propagation::ErrorState;
use crate::model::schedule::Platform;
use crate::model::schedule::gyro::GyroScheduleDerivation;
use crate::model::schedule::schemes::shipped_scheme;
use crate::model::sources::Source;

/// A gyro claim's target.
#[derive(Clone, Debug, PartialEq)]
pub struct GyroTarget {
    /// Where the gyros sit.
    pub mount: Mount,
    /// After one cycle of this shipped scheme, or at T under (12).
    pub scheme: Option<String>,
    /// ψ, ΔV or ΔS.
    pub state: ErrorState,
    /// The entry.
    pub axis: Axis,
    /// Its coefficient of this parameter alone, or the whole entry.
    pub parameter: Option<Var>,
}

/// Parses what follows `gyro(`: `MOUNT[, SCHEME]).Q[i]`.
pub(crate) fn parse(rest: &str) -> Option<GyroTarget> {
    let (args, entry) = rest.split_once(").")?;
    let (mount, scheme) = match args.split_once(',') {
        Some((m, s)) => (m.trim(), Some(s.trim().to_string())),
        None => (args.trim(), None),
    };
    let mount = [Mount::Block, Mount::Platform]
        .into_iter()
        .find(|m| m.name() == mount)?;
    let (entry, parameter) = match entry.split_once("].") {
        Some((e, p)) => (format!("{e}]"), Some(gyro_parameter(p.trim())?)),
        None => (entry.to_string(), None),
    };
    let (name, index) = entry.trim().strip_suffix(']')?.split_once('[')?;
    let state = match name {
        "psi" => ErrorState::Attitude,
        "dV" => ErrorState::Velocity,
        "dS" => ErrorState::Position,
        _ => return None,
    };
    let axis = Axis::ALL
        .into_iter()
        .find(|a| a.letter().to_string() == index.trim())?;
    Some(GyroTarget {
        mount,
        scheme,
        state,
        axis,
        parameter,
    })
}

/// The gyro parameter named `name` (`G0x`, `gamma_xy`, …).
fn gyro_parameter(name: &str) -> Option<Var> {
    Source::GYROSCOPES
        .iter()
        .flat_map(|s| s.symbols())
        .find(|v| v.to_string() == name)
}

impl GyroTarget {
    /// Its value, or why the scheme has none.
    pub(crate) fn value(&self, periods: Periods) -> Result<Expr, String> {
        let entry = self.entry(periods)?;
        Ok(match &self.parameter {
            Some(v) => entry.coefficient(v, 1),
            None => entry,
        })
    }

    fn entry(&self, periods: Periods) -> Result<Expr, String> {
        let i = self.axis.index();
        let Some(name) = &self.scheme else {
            let d = GyroDerivation::continuous(self.mount, periods);
            return Ok(match self.state {
                ErrorState::Attitude => d.attitude_at_end()[i].clone(),
                ErrorState::Velocity => d.velocity_at_end()[i].clone(),
                _ => d.position_at_end()[i].clone(),
            });
        };
        let scheme = shipped_scheme(name).ok_or("no shipped scheme of this name")?;
        match &scheme.platform {
            Platform::Schedule(s) => {
                let d =
                    GyroScheduleDerivation::with_mount(s, self.mount).map_err(|e| e.to_string())?;
                Ok(GyroScheduleDerivation::state(&d.cycle_end, self.state)[i].clone())
            }
            Platform::Continuous(_) => {
                let at = GyroTarget {
                    scheme: None,
                    parameter: None,
                    ..self.clone()
                };
                let period = Expr::int(2)
                    * Expr::var(Var::Pi)
                    * Expr::var(Var::Rate).inverse().expect("w is a monomial");
                at.entry(Periods::Whole)?
                    .substitute(&Var::Time, &period)
                    .ok_or_else(|| "T = 2*pi/w does not substitute".to_string())
            }
        }
    }

    /// Its physical dimension: ψ in rad, ΔV in m/s, ΔS in m.
    pub(crate) fn dimension(&self) -> Dimension {
        let second = Dimension::new(0, 1);
        match self.state {
            ErrorState::Attitude => Dimension::NONE,
            ErrorState::Velocity => Dimension::ACCELERATION.times(second, 1),
            _ => Dimension::ACCELERATION.times(second, 2),
        }
    }
}
