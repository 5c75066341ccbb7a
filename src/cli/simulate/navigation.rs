//! `rotmod simulate` with a `[navigation]` table (issue 19): the nonlinear
//! strapdown navigation on a rotating spherical Earth
//! (`rotmod::numeric::simulate::navigation_strapdown`), computed minus
//! true ψ, φ, δV, δS at evenly spaced times of [0, T], each beside the
//! linear closed form `rotmod eval` evaluates (`numeric::navigation`) and
//! their gap, which is second order in the errors.
//!
//! The run is the numeric proof's: its own matrices and orientation (the
//! `RatePlan`), the scenario's errors read as numbers; the closed form is
//! the other side, so the gap is a comparison of two implementations.

use std::path::Path;

use anyhow::anyhow;
use serde::Serialize;

use rotmod::Scenario;
use rotmod::model::gyro::Mount;
use rotmod::model::navigation::{Navigation, Vertical};
use rotmod::model::schedule::Platform;
use rotmod::numeric::navigation::run::navigation_errors;
use rotmod::numeric::proof::gyro_rate::GyroErrors;
use rotmod::numeric::proof::navigation_model::{NavigationSettings, Vertical as ProofVertical};
use rotmod::numeric::proof::parameters::Parameters;
use rotmod::numeric::proof::rate_plan::RatePlan;
use rotmod::numeric::simulate::navigation_strapdown::{
    SimulatedNavigation, check_navigation_run, navigation_steps, simulate_navigation_at,
};
use rotmod::numeric::simulate::strapdown::StrapdownSteps;

use super::super::Failure;
use super::super::args::{SimulateArgs, SimulateFormat};
use super::super::navigation_json::LoopJson;
use super::gyro::{FORCED_STRAPDOWN_STEPS, MAX_STRAPDOWN_STEPS};

/// Rows above this are refused without `--force`: each row is a closed
/// form of its own (about a millisecond for a 90-minute run of the
/// 16-position scheme in f64), and the output grows with them.
pub const MAX_NAVIGATION_ROWS: u64 = 10_000;

/// The quantities of a row, in order, and their columns' stem.
const QUANTITIES: [&str; 4] = ["psi", "phi", "dV", "dS"];

fn input(message: String) -> Failure {
    Failure::Input(anyhow!(message))
}

/// The proof side's copy of the table's settings (the proof reads no
/// model type beyond plain numbers).
fn settings_of(nav: &Navigation) -> NavigationSettings {
    NavigationSettings {
        schuler: nav.schuler,
        latitude: nav.latitude,
        vertical: match nav.vertical {
            Vertical::Held => ProofVertical::Held,
            Vertical::Open => ProofVertical::Open,
        },
        earth_rate: nav.earth_rate,
        earth_radius: nav.earth_radius,
        gravity: nav.gravity,
    }
}

/// ψ, φ, δV, δS as twelve numbers.
fn flat(q: [[f64; 3]; 4]) -> [f64; 12] {
    std::array::from_fn(|i| q[i / 3][i % 3])
}

#[derive(Serialize)]
struct ScenarioJson {
    file: String,
    name: String,
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct UnitsJson {
    dS: &'static str,
    dV: &'static str,
    frame: &'static str,
    phi: &'static str,
    psi: &'static str,
    t: &'static str,
}

/// The JSON output (keys sorted, as every rotmod JSON object).
#[derive(Serialize)]
struct NavigationSimulationJson {
    columns: Vec<String>,
    duration_s: f64,
    first_order: &'static str,
    gap: &'static str,
    method: &'static str,
    navigation: LoopJson,
    rows: Vec<Vec<f64>>,
    scenario: ScenarioJson,
    simulated: &'static str,
    strapdown_steps: f64,
    units: UnitsJson,
}

const METHOD: &str = "nonlinear strapdown navigation on a rotating spherical Earth (gravity of constant magnitude toward the centre, at the computed position with the loop closed), the measured rate and specific force integrated by 6-stage Gauss-Legendre collocation, steps of at most 2 degrees and 5 s that never straddle a row's time";
const SIMULATED: &str = "computed minus true: psi the rotation vector of the computed attitude against the true (Earth frame), phi the computed local-level attitude against the true, dV, dS in P";
const FIRST_ORDER: &str = "the linear closed form of rotmod eval at each row's time (f64)";
const GAP: &str = "simulated - first_order: second order in the errors";

/// What simulate refuses with `[navigation]`, before any work.
fn refusals(scenario: &Scenario, path: &Path, args: &SimulateArgs) -> Result<(), Failure> {
    let file = path.display();
    if args.runs.is_some() {
        return Err(input(format!(
            "{file}: --runs with [navigation]: the nonlinear navigation draws no noise; `rotmod eval` gives the noise sigma and covariance through the loop"
        )));
    }
    if scenario.noise.is_some() {
        return Err(input(format!(
            "{file}: [noise] with [navigation]: the nonlinear navigation is deterministic (it draws no noise), to be compared with the first-order closed form; remove [noise] (`rotmod eval` gives the noise sigma through the loop)"
        )));
    }
    if scenario.gyro_mount == Some(Mount::Platform) {
        return Err(input(format!(
            "{file}: gyroscopes.mount = \"platform\" with [navigation]: the navigation loop is modelled for the gyros on the block (mount = \"block\")"
        )));
    }
    Ok(())
}

/// The row times: `points` evenly spaced over [0, T], both ends included.
fn row_times(duration: f64, points: u64) -> Vec<f64> {
    let last = (points - 1) as f64;
    (0..points)
        .map(|k| {
            if k + 1 == points {
                duration
            } else {
                duration * k as f64 / last
            }
        })
        .collect()
}

/// Runs `rotmod simulate` on a scenario with `[navigation]`.
pub fn simulate_navigation(
    scenario: &Scenario,
    nav: &Navigation,
    path: &Path,
    args: &SimulateArgs,
) -> Result<String, Failure> {
    refusals(scenario, path, args)?;
    let file = path.display();
    let failed = |e: &dyn std::fmt::Display| input(format!("{file}: {e}"));
    let settings = settings_of(nav);
    let accel = Parameters::<f64>::of_scenario(scenario);
    check_navigation_run(&accel, &settings, scenario.duration).map_err(|e| failed(&e))?;
    let points = args.points.unwrap_or(super::DEFAULT_POINTS);
    if points < 2 {
        return Err(input(format!(
            "--points {points}: at least 2 rows (t = 0 and t = T)"
        )));
    }
    if points > MAX_NAVIGATION_ROWS && !args.force {
        return Err(input(format!(
            "--points {points} with {file}: over the limit of {MAX_NAVIGATION_ROWS} rows with [navigation] (each row is a closed form of its own); pass --force to run it anyway"
        )));
    }
    let plan = match &scenario.platform {
        &Platform::Continuous(rate) => RatePlan::continuous(rate, scenario.duration),
        Platform::Schedule(schedule) => RatePlan::schedule(schedule).map_err(|e| failed(&e))?,
    };
    let steps = navigation_steps(&plan, scenario.duration, StrapdownSteps::default());
    if steps > FORCED_STRAPDOWN_STEPS {
        return Err(input(format!(
            "simulate: {file}: the nonlinear navigation would take {steps:.3e} steps (each at most 2 degrees of the table's turn, and 5 s), past any run that ends (more than {FORCED_STRAPDOWN_STEPS:e}, which --force does not lift)"
        )));
    }
    if steps > MAX_STRAPDOWN_STEPS && !args.force {
        return Err(input(format!(
            "simulate: {file}: the nonlinear navigation takes {steps:.3e} steps (each at most 2 degrees and 5 s), over the limit of {MAX_STRAPDOWN_STEPS:e}; pass --force to run it anyway, or shorten run.duration"
        )));
    }
    super::super::output::note(&format!(
        "simulate: nonlinear navigation, {steps} steps and {points} rows, each row beside its closed form (--rate is not used: the steps turn at most 2 degrees and last at most 5 s)"
    ));
    let times = row_times(scenario.duration, points);
    // The closed form of each row's time, first: a scenario it refuses
    // (too many cycles walked) is an error before the run.
    let mut at = scenario.clone();
    let linear: Vec<[f64; 12]> = times
        .iter()
        .map(|&t| {
            at.duration = t;
            let e = navigation_errors::<f64>(&at, nav).map_err(|e| failed(&e))?;
            Ok(flat([
                e.attitude,
                e.true_frame_attitude(nav),
                e.velocity,
                e.position,
            ]))
        })
        .collect::<Result<_, Failure>>()?;
    let mut rows = Vec::with_capacity(times.len());
    let mut not_finite = None;
    simulate_navigation_at(
        &accel,
        &GyroErrors::<f64>::of_scenario(scenario),
        &settings,
        &plan,
        &times,
        StrapdownSteps::default(),
        |k, r: &SimulatedNavigation<f64>| {
            let e = r.errors;
            let simulated = flat([e.attitude, r.true_frame_attitude, e.velocity, e.position]);
            if not_finite.is_none() && simulated.iter().any(|x| !x.is_finite()) {
                not_finite = Some(times[k]);
            }
            let mut row = vec![times[k]];
            row.extend(simulated);
            row.extend(linear[k]);
            row.extend((0..12).map(|i| simulated[i] - linear[k][i]));
            rows.push(row);
        },
    )
    .map_err(|e| failed(&e))?;
    if let Some(t) = not_finite {
        return Err(input(format!(
            "{file}: the nonlinear navigation gives a value that is not finite at t = {t} s (an overflow of the inputs)"
        )));
    }
    let out = NavigationSimulationJson {
        columns: columns(),
        duration_s: scenario.duration,
        first_order: FIRST_ORDER,
        gap: GAP,
        method: METHOD,
        navigation: LoopJson::of(nav),
        rows,
        scenario: ScenarioJson {
            file: file.to_string(),
            name: scenario.name.clone(),
        },
        simulated: SIMULATED,
        strapdown_steps: steps,
        units: UnitsJson {
            dS: "m",
            dV: "m/s",
            frame: "P: x north, y up, z east",
            phi: "rad",
            psi: "rad",
            t: "s",
        },
    };
    Ok(match args.format {
        SimulateFormat::Json => {
            let mut text = serde_json::to_string_pretty(&out).expect("finite numbers serialise");
            text.push('\n');
            text
        }
        SimulateFormat::Csv => csv(&out),
    })
}

/// t, then the simulated, first-order and gap columns of ψ, φ, δV, δS.
fn columns() -> Vec<String> {
    let mut names = vec!["t".to_string()];
    for prefix in ["", "linear_", "gap_"] {
        for q in QUANTITIES {
            for axis in ["x", "y", "z"] {
                names.push(format!("{prefix}{q}_{axis}"));
            }
        }
    }
    names
}

/// The CSV: `#` lines that say what the run was, then the rows.
fn csv(out: &NavigationSimulationJson) -> String {
    let one_line = |t: &str| t.replace(['\n', '\r'], " ");
    let n = &out.navigation;
    let mut text = format!(
        "# rotmod simulate\n# scenario: {} (file {})\n# navigation: schuler = {}, latitude = {}, vertical = \"{}\", earth_rate = {} rad/s, earth_radius = {} m, gravity = {} m/s^2\n# simulated: {}, {}\n# steps: {}\n# linear_*: {}\n# gap_*: {}\n# units: t in s, psi and phi in rad, dV in m/s, dS in m (frame P: x north, y up, z east)\n",
        one_line(&out.scenario.name),
        one_line(&out.scenario.file),
        n.schuler,
        n.latitude
            .map_or("none (no Earth rate)".to_string(), |l| format!("{l} deg")),
        n.vertical,
        n.earth_rate,
        n.earth_radius,
        n.gravity,
        SIMULATED,
        METHOD,
        out.strapdown_steps,
        FIRST_ORDER,
        GAP,
    );
    text.push_str(&out.columns.join(","));
    text.push('\n');
    for row in &out.rows {
        let cells: Vec<String> = row.iter().map(|x| x.to_string()).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    text
}
