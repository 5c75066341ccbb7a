//! The navigation targets of the claim syntax (issue 19): ψ, δV or δS at T
//! under the Schuler loop without the Earth rate, the vertical held
//! (`rotmod derive --navigation`'s forms, [`navigation_forms`]).
//!
//! - `navigation(rotating).dS[x]`: continuous rotation (12), any T;
//! - `navigation(static).dV[z]`: the static block, C = I.
//!
//! A last `.PARAMETER` (`.D0x`, `.G0z`) takes the entry's coefficient of
//! that accelerometer or gyro parameter alone; without it the entry is the
//! sum over the parameters. The forms hold ω_s (`w_s`), its atoms
//! `cos(w_s*T)`, and the resonance factors `Q_m` = 1/(m²ω² − ω_s²); a
//! claim is compared in their canonical spelling
//! ([`resonance_reduced`](crate::model::schuler::resonance_reduced)).
//!
//! ```
//! use rotmod::paper::claim::ClaimLine;
//! let c: ClaimLine = "navigation(static).dV[x].D0x = sin(w_s*T)/w_s".parse().unwrap();
//! assert_eq!(c.derived(Default::default()).unwrap(), c.formula);
//! ```

use crate::algebra::expr::Expr;
use crate::algebra::symbol::{Axis, Dimension, Var};
use crate::model::frames::Periods;
use crate::model::navigation_forms::navigation_forms;
use crate::model::propagation::ErrorState;
use crate::model::sources::Source;

/// A navigation claim's target.
#[derive(Clone, Debug, PartialEq)]
pub struct NavigationTarget {
    /// Continuous rotation (12), or the static block.
    pub rotating: bool,
    /// ψ, δV or δS.
    pub state: ErrorState,
    /// The entry.
    pub axis: Axis,
    /// Its coefficient of this parameter alone, or the whole entry.
    pub parameter: Option<Var>,
}

/// Parses what follows `navigation(`: `PLATFORM).Q[i][.PARAMETER]`.
pub(crate) fn parse(rest: &str) -> Option<NavigationTarget> {
    let (platform, entry) = rest.split_once(").")?;
    let rotating = match platform.trim() {
        "rotating" => true,
        "static" => false,
        _ => return None,
    };
    let (entry, parameter) = match entry.split_once("].") {
        Some((e, p)) => (format!("{e}]"), Some(parameter(p.trim())?)),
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
    Some(NavigationTarget {
        rotating,
        state,
        axis,
        parameter,
    })
}

/// The accelerometer or gyro parameter named `name`.
fn parameter(name: &str) -> Option<Var> {
    Source::ALL
        .iter()
        .chain(&Source::GYROSCOPES)
        .flat_map(|s| s.symbols())
        .find(|v| v.to_string() == name)
}

impl NavigationTarget {
    /// Its value at T (at whole periods of the table: cos mωT = 1,
    /// sin mωT = 0, the ω_s atoms kept), or why it has none.
    pub(crate) fn value(&self, periods: Periods) -> Result<Expr, String> {
        let forms = navigation_forms(self.rotating).map_err(|e| e.to_string())?;
        let q = match self.state {
            ErrorState::Attitude => 0,
            ErrorState::Velocity => 1,
            _ => 2,
        };
        let i = self.axis.index();
        let entry: Expr = forms
            .iter()
            .filter(|(v, _)| self.parameter.as_ref().is_none_or(|p| p == v))
            .map(|(v, quantities)| match self.parameter {
                Some(_) => quantities[q][i].clone(),
                None => &quantities[q][i] * Expr::var(v.clone()),
            })
            .sum();
        Ok(match periods {
            Periods::Whole => entry.at_whole_periods(),
            Periods::Any => entry,
        })
    }

    /// Its physical dimension: ψ in rad, δV in m/s, δS in m; a
    /// parameter's coefficient divides by the parameter's.
    pub(crate) fn dimension(&self) -> Dimension {
        let second = Dimension::new(0, 1);
        let whole = match self.state {
            ErrorState::Attitude => Dimension::NONE,
            ErrorState::Velocity => Dimension::ACCELERATION.times(second, 1),
            _ => Dimension::ACCELERATION.times(second, 2),
        };
        match &self.parameter {
            Some(v) => whole.times(v.dimension(), -1),
            None => whole,
        }
    }
}
