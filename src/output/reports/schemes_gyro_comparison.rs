//! The gyros' part of the schemes comparison at T (issue 18): for a
//! scenario with a `[gyroscopes]` table, under each scheme (its platform
//! replacing the scenario's), ψ(T) and the ΔV(T), ΔS(T) the gyros add to
//! the accelerometers' errors, from the evaluator of `rotmod eval`
//! ([`evaluate_gyro`]) and not a copy of it: the closed forms of the gyro
//! channel, or its double-double quadrature where they are refused for
//! their size.
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::model::schedule::schemes::shipped_schemes;
//! use rotmod::output::reports::schemes_gyro_comparison::gyro_at_end;
//!
//! let text = include_str!("../../../scenarios/rins-tactical.toml");
//! let s = Scenario::parse(text, "rins-tactical.toml").unwrap();
//! let reversing = shipped_schemes().into_iter().find(|s| s.name == "reversing").unwrap();
//! let g = gyro_at_end(&s, &reversing.platform).unwrap();
//! assert!(g.attitude_error.iter().all(|x| x.is_finite()));
//! ```

use crate::model::gyro::Mount;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::numeric::evaluation::EvaluationError;
use crate::numeric::forms::run_maximum::RunMaximumError;
use crate::numeric::gyro_evaluation::{GyroEvaluation, GyroEvaluationError, evaluate_gyro};
use crate::output::format::table::{Align, Cell, Table};

/// Why the gyros' part of a scheme is not in the comparison.
#[derive(Debug, thiserror::Error)]
pub enum GyroComparisonError {
    /// The scenario has no `[gyroscopes]` table: there is no gyro part.
    #[error("the scenario has no [gyroscopes] table")]
    NoGyroscopes,
    /// What `rotmod eval` says of the same scenario on this platform.
    #[error(transparent)]
    Evaluation(EvaluationError),
    /// A value is not a finite number at T.
    #[error(
        "run.duration = {duration} s: the gyro errors are not finite numbers there ({quantity} = {value})"
    )]
    NotFinite {
        /// T, s.
        duration: f64,
        /// `psi`, `dV` or `dS`, with its axis.
        quantity: String,
        /// The value.
        value: f64,
    },
}

/// The gyros' part at T of `scenario` on `platform` (which replaces the
/// scenario's own), as `rotmod eval` of that scenario gives it.
pub fn gyro_at_end(
    scenario: &Scenario,
    platform: &Platform,
) -> Result<GyroEvaluation, GyroComparisonError> {
    let on_platform = Scenario {
        platform: platform.clone(),
        ..scenario.clone()
    };
    // The messages of `rotmod eval` for the same failures.
    let g = evaluate_gyro(&on_platform)
        .map_err(|e| {
            GyroComparisonError::Evaluation(match e {
                GyroEvaluationError::Forms(e) => EvaluationError::Forms(e),
                GyroEvaluationError::MissingValue => EvaluationError::MissingValue,
                GyroEvaluationError::Quadrature(e) => EvaluationError::GyroQuadrature(e),
            })
        })?
        .ok_or(GyroComparisonError::NoGyroscopes)?;
    for (quantity, values) in [
        ("psi", g.attitude_error),
        ("dV", g.velocity_error),
        ("dS", g.position_error),
    ] {
        for (axis, value) in ['x', 'y', 'z'].into_iter().zip(values) {
            if !value.is_finite() {
                return Err(GyroComparisonError::NotFinite {
                    duration: scenario.duration,
                    quantity: format!("{quantity}_{axis}"),
                    value,
                });
            }
        }
    }
    Ok(g)
}

/// The table of the gyros' part at T: one row per `(name, part)`.
pub fn gyro_comparison_table(scenario: &Scenario, rows: &[(String, GyroEvaluation)]) -> Table {
    let mount = rows.first().map(|(_, g)| g.mount);
    let where_ = match mount {
        Some(Mount::Platform) => {
            "gyros fixed in P (mount = \"platform\"): they see no rate, psi grows as G0*t under every scheme and no scheme modulates it"
        }
        _ => {
            "gyros on the block (mount = \"block\"): they turn with the accelerometers, and psi is integrated from the measured rate"
        }
    };
    // The rows whose values are the quadrature's, as eval says of them.
    let by_quadrature: String = (rows.iter())
        .filter(|(_, g)| matches!(g.attitude_maxima, Err(RunMaximumError::ByQuadrature)))
        .map(|(name, _)| format!("; {name}: its exact forms are refused for their size, its values at T are by the double-double gyro quadrature"))
        .collect();
    let mut t = Table::new(
        &format!(
            "{}: the gyros' part of the errors at T = {} s under each scheme ({where_}; psi: the attitude error, the small rotation in P for which the computed block-to-P transform is (I + [psi x])C(T)^T, rad (1 arcsec = 4.8481e-6 rad); dV, dS: what the gyros add, through psi x A_P, to the accelerometers' errors of the comparison, horizontal = |(x, z)|, y = the vertical axis; the values of `rotmod eval` of the scenario on each scheme's platform){by_quadrature}",
            scenario.name, scenario.duration
        ),
        &[
            ("scheme", Align::Left),
            ("psi_x at T, rad", Align::Right),
            ("psi_y at T, rad", Align::Right),
            ("psi_z at T, rad", Align::Right),
            ("gyro dV_xz at T, m/s", Align::Right),
            ("gyro dS_xz at T, m", Align::Right),
            ("gyro dV_y at T, m/s", Align::Right),
            ("gyro dS_y at T, m", Align::Right),
        ],
    );
    // Five significant digits, as the accelerometers' comparison.
    let g = |x: f64| Cell::scientific(x, 4);
    for (name, part) in rows {
        let (v, s) = (part.velocity_error, part.position_error);
        let psi = part.attitude_error;
        t.push(vec![
            name.clone().into(),
            g(psi[0]),
            g(psi[1]),
            g(psi[2]),
            g(v[0].hypot(v[2])),
            g(s[0].hypot(s[2])),
            g(v[1]),
            g(s[1]),
        ]);
    }
    t
}
