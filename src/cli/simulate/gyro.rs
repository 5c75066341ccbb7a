//! `rotmod simulate` with a `[gyroscopes]` table: the nonlinear run's ψ,
//! ΔV, ΔS at T (computed minus true), beside `eval`'s first-order closed
//! forms and their difference, which is second order in the errors.

use std::path::Path;

use anyhow::anyhow;
use serde::Serialize;

use rotmod::model::frames::Model;
use rotmod::model::gyro::Mount;
use rotmod::numeric::simulate::gyro_run::{GyroRun, run_gyros, strapdown_work};
use rotmod::numeric::simulate::sampling::Sampling;
use rotmod::{Options, Scenario, evaluate};

use super::super::Failure;
use super::super::args::{SimulateArgs, SimulateFormat};
use super::work::Estimate;

/// Strapdown steps above this are refused without `--force`: at a few
/// microseconds a step (eight Gauss–Legendre nodes, each a Rodrigues
/// increment and two products of 3×3 matrices), minutes of work.
pub const MAX_STRAPDOWN_STEPS: f64 = 1e8;

/// Strapdown steps above this are refused even with `--force`: days of
/// work, and a count past which the step index stops being exact is near.
pub const FORCED_STRAPDOWN_STEPS: f64 = 1e11;

fn input(message: String) -> Failure {
    Failure::Input(anyhow!(message))
}

/// One quantity: the run, the first order, run minus first order.
#[derive(Serialize)]
struct Compared {
    difference: [f64; 3],
    first_order: [f64; 3],
    simulated: [f64; 3],
}

impl Compared {
    fn new(simulated: [f64; 3], first_order: [f64; 3]) -> Compared {
        Compared {
            difference: std::array::from_fn(|i| simulated[i] - first_order[i]),
            first_order,
            simulated,
        }
    }
}

#[derive(Serialize)]
struct ScenarioJson {
    file: String,
    name: String,
}

#[derive(Serialize)]
struct UnitsJson {
    #[serde(rename = "dS")]
    position: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
    frame: &'static str,
    psi: &'static str,
}

/// The JSON output (keys in sorted order, as every rotmod JSON object).
#[derive(Serialize)]
struct GyroJson {
    #[serde(rename = "dS")]
    position: Compared,
    #[serde(rename = "dV")]
    velocity: Compared,
    duration_s: f64,
    method: String,
    model: &'static str,
    mount: &'static str,
    psi: Compared,
    /// The platform mount's sample rate; `null` for the block's strapdown.
    sample_rate_hz: Option<f64>,
    scenario: ScenarioJson,
    /// The block's strapdown steps; `null` for the platform's samples.
    strapdown_steps: Option<f64>,
    units: UnitsJson,
    warnings: Vec<String>,
}

/// What simulate refuses with gyros, before any work.
fn refusals(path: &Path, args: &SimulateArgs) -> Result<(), Failure> {
    let path = path.display();
    if args.runs.is_some() {
        return Err(input(format!(
            "{path}: --runs with [gyroscopes]: the Monte-Carlo draws the accelerometers' [noise] only, and the gyro run has no noise; `rotmod eval` gives the noise covariance"
        )));
    }
    if let Some(points) = args.points {
        return Err(input(format!(
            "--points {points} with [gyroscopes] in {path}: the gyro run is compared with the first order at T only (one row per quantity)"
        )));
    }
    Ok(())
}

/// Runs `rotmod simulate` on a scenario with `[gyroscopes]`.
pub fn simulate_gyros(
    scenario: &Scenario,
    path: &Path,
    args: &SimulateArgs,
) -> Result<String, Failure> {
    refusals(path, args)?;
    let mount = scenario.gyro_mount.expect("called with [gyroscopes]");
    let model: Model = args.model.into();
    let failed = |e: &dyn std::fmt::Display| input(format!("{}: {e}", path.display()));
    if scenario.noise.is_some() {
        return Err(failed(
            &rotmod::numeric::simulate::gyro_run::GyroSimulateError::Noise,
        ));
    }
    let sampling = Sampling::new(scenario.duration, args.rate)
        .map_err(|e| input(format!("--rate {} with {}: {e}", args.rate, path.display())))?;
    let steps = strapdown_work(scenario).map_err(|e| failed(&e))?;
    let mut warnings = Vec::new();
    match steps {
        Some(n) => {
            if n > FORCED_STRAPDOWN_STEPS {
                return Err(input(format!(
                    "simulate: {}: the strapdown run would take {n:.3e} steps (each at most 2 degrees of the table's or the gyro error's turn, and 5 s), past any run that ends (more than {FORCED_STRAPDOWN_STEPS:e}, which --force does not lift): are the [gyroscopes] values in rad/s and rad?",
                    path.display()
                )));
            }
            if n > MAX_STRAPDOWN_STEPS && !args.force {
                return Err(input(format!(
                    "simulate: {}: the strapdown run takes {n:.3e} steps (each at most 2 degrees and 5 s), over the limit of {MAX_STRAPDOWN_STEPS:e}; pass --force to run it anyway, or shorten run.duration",
                    path.display()
                )));
            }
            super::super::output::note(&format!(
                "simulate: nonlinear strapdown, {n} steps (--rate is not used: the steps turn at most 2 degrees and last at most 5 s)"
            ));
        }
        None => {
            warnings = super::coarseness(scenario, &sampling);
            for w in &warnings {
                eprintln!("warning: {w}");
            }
            let estimate =
                Estimate::measure(scenario, model, &sampling, 1).map_err(|e| failed(&e))?;
            if estimate.too_long() && !args.force {
                return Err(input(format!(
                    "simulate: {estimate}: over the limit of an hour; pass --force to run it anyway, or lower --rate"
                )));
            }
            super::super::output::note(&format!("simulate: {estimate}"));
        }
    }
    let options = Options {
        model,
        ..Options::default()
    };
    let linear = evaluate(scenario, &options).map_err(|e| failed(&e))?;
    for w in &linear.warnings {
        eprintln!("warning: {}: {w}", path.display());
        warnings.push(w.to_string());
    }
    let gyro = linear
        .gyro
        .as_ref()
        .expect("an evaluation with [gyroscopes] has a gyro part");
    let run: GyroRun = run_gyros(scenario, model, &sampling).map_err(|e| failed(&e))?;
    let method = match mount {
        Mount::Block => "nonlinear strapdown: the computed attitude integrated from the measured rate by exact rotation increments (Rodrigues), the measured specific force resolved with it, 8 Gauss-Legendre nodes per step".to_string(),
        Mount::Platform => format!(
            "platform held by its gyros at zero output, turning at (I + G1 + G2)^-1 G0 in P (psi = that rate times t, exactly); specific force exp([psi x]) A_P sensed through the turntable, resolved with the measured angle ({}), trapezoidal rule",
            match model {
                Model::Complete => "complete model",
                Model::Paper => "paper's model (17) plus (exp([psi x]) - I) A_P",
            }
        ),
    };
    let out = GyroJson {
        position: Compared::new(run.position, linear.position_error),
        velocity: Compared::new(run.velocity, linear.velocity_error),
        duration_s: scenario.duration,
        method,
        model: model.name(),
        mount: mount.name(),
        psi: Compared::new(run.attitude, gyro.attitude_error),
        sample_rate_hz: steps.is_none().then(|| sampling.rate()),
        scenario: ScenarioJson {
            file: path.display().to_string(),
            name: scenario.name.clone(),
        },
        strapdown_steps: steps,
        units: UnitsJson {
            position: "m",
            velocity: "m/s",
            frame: "instrument (P)",
            psi: "rad",
        },
        warnings,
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

/// The CSV: `#` lines that say what the run was, then one row per quantity.
fn csv(out: &GyroJson) -> String {
    let one_line = |t: &str| t.replace(['\n', '\r'], " ");
    let mut text = format!(
        "# rotmod simulate\n# scenario: {} (file {})\n# gyroscopes: mount = \"{}\"\n# simulated: computed minus true at T = {} s, {}\n",
        one_line(&out.scenario.name),
        one_line(&out.scenario.file),
        out.mount,
        out.duration_s,
        out.method
    );
    match (out.strapdown_steps, out.sample_rate_hz) {
        (Some(n), _) => text.push_str(&format!("# steps: {n}\n")),
        (None, Some(rate)) => text.push_str(&format!("# sample rate: {rate} Hz\n")),
        (None, None) => {}
    }
    text.push_str(&format!(
        "# first_order: rotmod eval's closed forms (model {}, dphi exact)\n# difference: simulated - first_order (second order in the errors)\n# units: psi in rad, dV in m/s, dS in m (instrument frame P)\n",
        out.model
    ));
    for w in &out.warnings {
        text.push_str(&format!("# warning: {w}\n"));
    }
    text.push_str("quantity,simulated_x,simulated_y,simulated_z,first_order_x,first_order_y,first_order_z,difference_x,difference_y,difference_z\n");
    for (name, q) in [
        ("psi", &out.psi),
        ("dV", &out.velocity),
        ("dS", &out.position),
    ] {
        let cells: Vec<String> = [q.simulated, q.first_order, q.difference]
            .iter()
            .flatten()
            .map(|x| x.to_string())
            .collect();
        text.push_str(&format!("{name},{}\n", cells.join(",")));
    }
    text
}
