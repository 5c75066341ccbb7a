//! `reproduce`'s section "the same IMU in a navigating INS" (issue 19):
//! the paper's experiment integrates the accelerometers open loop; the
//! same errors and the same STIM300 noise in an INS that closes the
//! Schuler loop, at [`NAVIGATION_LATITUDE`], vertical held. Table 2's
//! rotmod columns at T under the loop beside the open loop and the
//! experiment, the noise σ open and closed, the efficiency of rotation
//! against T open and closed ([`EFFICIENCY_DATA`], pgfplots), and the
//! finding: how many σ of the noise through the loop mode 2's excess over
//! rotmod's open-loop maximum is. Every number from the closed forms of
//! `numeric::navigation` (values, maxima, covariance), in f64.

use crate::model::navigation::{Navigation, Vertical};
use crate::model::scenario::Scenario;
use crate::numeric::navigation::covariance::navigation_covariance;
use crate::numeric::navigation::maxima::{MAX_SCAN_SAMPLES, navigation_maxima};
use crate::numeric::navigation::run::{NavigationRunError, navigation_errors};
use crate::output::format::escape::escape;
use crate::output::format::table::{Align, Cell, Table};
use crate::output::reports::table2_noise::FIG3_CORRELATION_TIME;
use crate::paper::stim300_noise::stim300_noise;
use crate::paper::table2::Row;

/// The latitude of the section's loop, degrees: Kyiv's, where the paper
/// (in Ukrainian) was written. The experiment states none, and the Earth
/// rate's coupling needs one; at 0° the Earth rate would not turn north
/// into east (Ω sin L = 0), which no INS off the equator sees.
pub const NAVIGATION_LATITUDE: f64 = 50.45;

/// The file of the efficiency figure's data.
pub const EFFICIENCY_DATA: &str = "navigation-efficiency.dat";
/// The file of the section's table.
pub const NAVIGATION_TEX: &str = "navigation.tex";
/// The Markdown of the table and the finding.
pub const NAVIGATION_MD: &str = "navigation.md";

/// Points of the efficiency figure: evenly spaced in (0, 2T], enough for
/// 8 points per Schuler half-swing at the paper's 90 min (2T = 3 h, 2.1
/// Schuler periods), each four closed forms of a few hundred µs.
const EFFICIENCY_POINTS: usize = 120;

/// The loop of the section: closed, vertical held, at
/// [`NAVIGATION_LATITUDE`], with g the scenario's |A_P| (9.81 for the
/// paper), so that ω_s² = g/R uses the specific force the errors scale.
pub fn closed_loop(scenario: &Scenario) -> Navigation {
    Navigation {
        schuler: true,
        latitude: Some(NAVIGATION_LATITUDE),
        vertical: Vertical::Held,
        gravity: scenario.acceleration.norm(),
        ..Navigation::default()
    }
}

/// The open loop through the same closed forms: no Schuler term, no
/// Earth rate, the vertical free: the paper's integration.
pub fn open_loop(scenario: &Scenario) -> Navigation {
    Navigation {
        schuler: false,
        latitude: None,
        vertical: Vertical::Open,
        ..closed_loop(scenario)
    }
}

/// The section's figures, for the paper's experiment.
pub struct NavigationFigures {
    /// Per Table 2 row (V_x, V_z, S_x, S_z): mode 1 at T, mode 2 at T,
    /// mode 2's max over [0, T], loop closed, the table's unit.
    pub closed: Vec<[f64; 3]>,
    /// Per row: 1σ at T of mode 2 from noise alone, loop open and closed.
    pub sigma: Vec<[f64; 2]>,
    /// (t in minutes, efficiency open, efficiency closed): |ΔS_xz| static
    /// over |ΔS_xz| rotating at t.
    pub efficiency: Vec<(f64, f64, f64)>,
}

/// The axis of P and the factor to the table's unit of a Table 2 row.
fn axis_of(row: &Row) -> (usize, usize, f64) {
    let axis = if row.quantity.ends_with('x') { 0 } else { 2 };
    match row.unit {
        "km" => (6 + axis, axis, 1e-3),
        _ => (3 + axis, axis, 1.0),
    }
}

/// Computes the section's figures for the experiment `scenario` (mode 2)
/// and its Table 2 `rows`.
pub fn navigation_figures(
    scenario: &Scenario,
    rows: &[Row],
) -> Result<NavigationFigures, NavigationRunError> {
    let closed = closed_loop(scenario);
    let still = scenario.with_rate(0.0);
    let (at_rest, turning) = (
        navigation_errors::<f64>(&still, &closed)?,
        navigation_errors::<f64>(scenario, &closed)?,
    );
    let maxima = navigation_maxima(scenario, &closed, MAX_SCAN_SAMPLES)?;
    let noisy = Scenario {
        noise: Some(stim300_noise(FIG3_CORRELATION_TIME)),
        ..scenario.clone()
    };
    let sigma_of = |nav: &Navigation| -> Result<[f64; 9], NavigationRunError> {
        let p = navigation_covariance::<f64>(&noisy, nav)?.expect("a [noise] table");
        Ok(std::array::from_fn(|i| p[(i, i)].max(0.0).sqrt()))
    };
    let (open_sigma, closed_sigma) = (sigma_of(&open_loop(scenario))?, sigma_of(&closed)?);
    let mut closed_rows = Vec::new();
    let mut sigma = Vec::new();
    for row in rows {
        let (state, axis, unit) = axis_of(row);
        let (rest, turn) = if state >= 6 {
            (at_rest.position[axis], turning.position[axis])
        } else {
            (at_rest.velocity[axis], turning.velocity[axis])
        };
        let max = if state >= 6 {
            maxima.position[axis].value
        } else {
            maxima.velocity[axis].value
        };
        closed_rows.push([rest * unit, turn * unit, max * unit]);
        sigma.push([open_sigma[state] * unit, closed_sigma[state] * unit]);
    }
    let horizontal = |s: [f64; 3]| s[0].hypot(s[2]);
    let open = open_loop(scenario);
    let mut efficiency = Vec::with_capacity(EFFICIENCY_POINTS);
    for k in 1..=EFFICIENCY_POINTS {
        let t = 2.0 * scenario.duration * k as f64 / EFFICIENCY_POINTS as f64;
        let ratio = |nav: &Navigation| -> Result<f64, NavigationRunError> {
            let s = navigation_errors::<f64>(
                &Scenario {
                    duration: t,
                    ..still.clone()
                },
                nav,
            )?;
            let r = navigation_errors::<f64>(
                &Scenario {
                    duration: t,
                    ..scenario.clone()
                },
                nav,
            )?;
            Ok(horizontal(s.position) / horizontal(r.position))
        };
        efficiency.push((t / 60.0, ratio(&open)?, ratio(&closed)?));
    }
    Ok(NavigationFigures {
        closed: closed_rows,
        sigma,
        efficiency,
    })
}

/// The section's table: per Table 2 row, the open loop (rotmod's columns
/// of Table 2), the loop closed, the experiment, σ open and closed, and
/// mode 2's excess over the open-loop maximum in each σ.
pub fn navigation_table(rows: &[Row], f: &NavigationFigures) -> Table {
    let mut t = Table::new(
        &format!(
            "Table 2's rotmod columns with the Schuler loop closed (latitude {NAVIGATION_LATITUDE}°, vertical held, g = |A_P|), beside the open loop of the paper's integration and the experiment; σ: 1σ at T of mode 2's error from the STIM300 datasheet noise alone (τ = {FIG3_CORRELATION_TIME} s), open and closed; the excess: experiment − rotmod's open-loop maximum over [0, T] in mode 2, in each σ"
        ),
        &[
            ("quantity", Align::Left),
            ("mode 1 at T, open", Align::Right),
            ("mode 1 at T, closed", Align::Right),
            ("mode 2 max, open", Align::Right),
            ("mode 2 at T, closed", Align::Right),
            ("mode 2 max, closed", Align::Right),
            ("mode 2 experiment", Align::Right),
            ("σ open", Align::Right),
            ("σ closed", Align::Right),
            ("excess / σ open", Align::Right),
            ("excess / σ closed", Align::Right),
        ],
    );
    let g = |x: f64| Cell::scientific(x, 3);
    let fixed = |x: f64| Cell::from(format!("{x:.1}"));
    for ((row, closed), sigma) in rows.iter().zip(&f.closed).zip(&f.sigma) {
        let [m1, m2] = &row.modes;
        let excess = m2.excess();
        t.push(vec![
            format!("{} ({})", row.quantity, row.unit).into(),
            g(m1.at_end),
            g(closed[0]),
            g(m2.maximum),
            g(closed[1]),
            g(closed[2]),
            m2.experiment.into(),
            g(sigma[0]),
            g(sigma[1]),
            fixed(excess / sigma[0]),
            fixed(excess / sigma[1]),
        ]);
    }
    t
}

/// An excess past this many σ of the noise is one the noise does not
/// explain (a normal error passes 3σ in 0.27 % of runs).
pub const EXPLAINED_SIGMAS: f64 = 3.0;

/// The finding, in words, from the figures (S_z's row).
pub fn navigation_finding(rows: &[Row], f: &NavigationFigures) -> String {
    let z = rows
        .iter()
        .position(|r| r.quantity == "S_z")
        .expect("Table 2 has S_z");
    let excess = rows[z].modes[1].excess() * 1e3;
    let [open, closed] = f.sigma[z].map(|s| s * 1e3);
    let at = |minutes: f64| {
        (f.efficiency.iter())
            .min_by(|a, b| (a.0 - minutes).abs().total_cmp(&(b.0 - minutes).abs()))
            .copied()
            .expect("points")
    };
    let (t, e_open, e_closed) = at(rows_duration_minutes(f));
    let verdict = if excess / closed > EXPLAINED_SIGMAS {
        format!("over {EXPLAINED_SIGMAS}σ: in a navigating INS the noise could not explain it")
    } else {
        format!("within {EXPLAINED_SIGMAS}σ: in a navigating INS the noise could still explain it")
    };
    format!(
        "σ(ΔS_z) at T from the datasheet noise is {open:.0} m open loop and {closed:.0} m with the loop closed, so mode 2's excess of {excess:.0} m over rotmod's open-loop maximum is {:.1}σ open and {:.1}σ closed, {verdict}. The efficiency of rotation (|ΔS_xz| static over rotating) at {t:.0} min is {e_open:.0} open loop and {e_closed:.0} closed; closed, it follows where T falls in the Schuler cycle (the figure).",
        excess / open,
        excess / closed
    )
}

/// T in minutes: the middle point of the efficiency figure's (0, 2T].
fn rows_duration_minutes(f: &NavigationFigures) -> f64 {
    f.efficiency.last().map_or(0.0, |p| p.0 / 2.0)
}

/// The efficiency figure's data for pgfplots.
pub fn efficiency_data(f: &NavigationFigures) -> String {
    let mut text = String::from(
        "# t: time (minutes); the run length T; open, closed: the efficiency |dS_xz| static / |dS_xz| rotating at T, loop open and closed (ratio)\nt open closed\n",
    );
    for (t, open, closed) in &f.efficiency {
        text.push_str(&format!("{t:.6e} {open:.6e} {closed:.6e}\n"));
    }
    text
}

/// The report's section: the finding, the table, the figure.
pub fn navigation_section_tex(rows: &[Row], f: &NavigationFigures) -> String {
    let table = navigation_table(rows, f);
    format!(
        "\\section*{{The same IMU in a navigating INS}}\n\\noindent {}\n\n\\medskip\n\\noindent {}\n\n\\noindent{{\\small\\resizebox{{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}}{{!}}{{\\input{{{NAVIGATION_TEX}}}}}}}\n\n\\ifdefined\\rotmodnofigures\\else\n\\begin{{center}}\\begin{{tikzpicture}}\\begin{{axis}}[width=0.9\\linewidth, height=6cm, ymode=log, xlabel={{run length $T$, min}}, ylabel={{efficiency $|\\Delta S_{{xz}}|$ static / rotating}}, legend pos=north west, legend style={{font=\\small}}]\n\\addplot[scheme0, thick, no marks] table[x=t, y=open] {{{EFFICIENCY_DATA}}};\n\\addlegendentry{{loop open}}\n\\addplot[scheme1, thick, no marks] table[x=t, y=closed] {{{EFFICIENCY_DATA}}};\n\\addlegendentry{{loop closed, {NAVIGATION_LATITUDE}$^\\circ$}}\n\\end{{axis}}\\end{{tikzpicture}}\\end{{center}}\n\\fi\n",
        escape(&navigation_finding(rows, f)),
        escape(&table.caption),
    )
}

/// The table's Markdown with its caption, and the finding.
pub fn navigation_markdown(rows: &[Row], f: &NavigationFigures) -> String {
    let table = navigation_table(rows, f);
    format!(
        "{}\n\n{}\n{}\n",
        table.caption,
        table.markdown(),
        navigation_finding(rows, f)
    )
}
