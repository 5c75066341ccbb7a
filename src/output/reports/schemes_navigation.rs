//! The schemes compared under the navigation loop (issue 19): for a
//! scenario with a `[navigation]` table, under each shipped scheme (its
//! platform replacing the scenario's), ψ, δV, δS at T and their maxima
//! over [0, T], from the closed forms `rotmod eval` uses
//! ([`navigation_errors`], [`navigation_maxima`]), not a copy of them.
//!
//! ```
//! use rotmod::Scenario;
//! use rotmod::model::schedule::schemes::shipped_schemes;
//! use rotmod::output::reports::schemes_navigation::navigation_at;
//!
//! let text = include_str!("../../../scenarios/rins-tactical.toml");
//! let s = Scenario::parse(&format!("{text}[navigation]\nlatitude = 50.45\n"), "nav.toml").unwrap();
//! let nav = s.navigation.unwrap();
//! let reversing = shipped_schemes().into_iter().find(|s| s.name == "reversing").unwrap();
//! let row = navigation_at(&s, &nav, &reversing.platform).unwrap();
//! assert!(row.at_end.position.iter().all(|x| x.is_finite()));
//! ```

use crate::model::navigation::Navigation;
use crate::model::scenario::Scenario;
use crate::model::schedule::Platform;
use crate::numeric::navigation::maxima::{MAX_SCAN_SAMPLES, NavigationMaxima, navigation_maxima};
use crate::numeric::navigation::run::{NavigationErrors, NavigationRunError, navigation_errors};
use crate::numeric::real::dd::DoubleDouble;
use crate::numeric::real::scalar::Real;
use crate::output::format::table::{Align, Cell, Table};

/// One scheme's errors under the loop.
#[derive(Clone, Debug, PartialEq)]
pub struct NavigationRow {
    /// ψ, δV, δS at T (double-double, rounded to f64, as `eval` gives them).
    pub at_end: NavigationErrors<f64>,
    /// The maxima over [0, T]; the reason when the scan is refused for
    /// its length (past [`MAX_SCAN_SAMPLES`] points).
    pub maxima: Result<NavigationMaxima, String>,
}

/// The errors of `scenario` on `platform` (which replaces the
/// scenario's own) under the loop `nav`, as `rotmod eval` of that
/// scenario gives them.
pub fn navigation_at(
    scenario: &Scenario,
    nav: &Navigation,
    platform: &Platform,
) -> Result<NavigationRow, NavigationRunError> {
    let on_platform = Scenario {
        platform: platform.clone(),
        ..scenario.clone()
    };
    let e = navigation_errors::<DoubleDouble>(&on_platform, nav)?;
    let f = |v: [DoubleDouble; 3]| v.map(|x| x.to_f64());
    let maxima = match navigation_maxima(&on_platform, nav, MAX_SCAN_SAMPLES) {
        Ok(m) => Ok(m),
        Err(e @ NavigationRunError::TooManySamples { .. }) => Err(e.to_string()),
        Err(e) => return Err(e),
    };
    Ok(NavigationRow {
        at_end: NavigationErrors {
            attitude: f(e.attitude),
            velocity: f(e.velocity),
            position: f(e.position),
        },
        maxima,
    })
}

/// The loop's settings in words.
pub fn loop_words(nav: &Navigation) -> String {
    format!(
        "Schuler loop {}, {}, vertical {}",
        if nav.schuler { "closed" } else { "open" },
        match nav.latitude {
            Some(l) => format!("Earth rate at latitude {l} deg"),
            None => "no Earth rate (no latitude)".to_string(),
        },
        nav.vertical.name()
    )
}

/// The comparison table under the loop: one row per `(name, row)`.
pub fn navigation_comparison_table(
    scenario: &Scenario,
    nav: &Navigation,
    rows: &[(String, NavigationRow)],
) -> Table {
    let refused: String = (rows.iter())
        .filter_map(|(name, r)| {
            r.maxima
                .as_ref()
                .err()
                .map(|why| format!("; {name}: max not computed ({why})"))
        })
        .collect();
    let mut t = Table::new(
        &format!(
            "{}: the errors at T = {} s and their maxima over [0, T] under each scheme through the navigation loop ({}; P: x north, y up, z east, gyros on the block; psi relative to the computed frame, rad; horizontal = |(x, z)| at T, the larger of the x and z maxima over [0, T]; the values of `rotmod eval` of the scenario on each scheme's platform){refused}",
            scenario.name,
            scenario.duration,
            loop_words(nav)
        ),
        &[
            ("scheme", Align::Left),
            ("psi_x at T, rad", Align::Right),
            ("psi_y at T, rad", Align::Right),
            ("psi_z at T, rad", Align::Right),
            ("dV_xz at T, m/s", Align::Right),
            ("dS_xz at T, m", Align::Right),
            ("dS_y at T, m", Align::Right),
            ("max abs psi_i, rad", Align::Right),
            ("max abs dV_x, dV_z, m/s", Align::Right),
            ("max abs dS_x, dS_z, m", Align::Right),
        ],
    );
    // Five significant digits, as the other comparisons.
    let g = |x: f64| Cell::scientific(x, 4);
    for (name, row) in rows {
        let e = &row.at_end;
        let (v, s, psi) = (e.velocity, e.position, e.attitude);
        let (max_psi, max_v, max_s) = match &row.maxima {
            Ok(m) => (
                m.attitude.iter().map(|x| x.value).fold(0.0, f64::max),
                m.velocity[0].value.max(m.velocity[2].value),
                m.position[0].value.max(m.position[2].value),
            ),
            Err(_) => (f64::NAN, f64::NAN, f64::NAN),
        };
        t.push(vec![
            name.clone().into(),
            g(psi[0]),
            g(psi[1]),
            g(psi[2]),
            g(v[0].hypot(v[2])),
            g(s[0].hypot(s[2])),
            g(s[1]),
            g(max_psi),
            g(max_v),
            g(max_s),
        ]);
    }
    t
}
