//! `rotmod simulate`: the run sample by sample, or a Monte-Carlo over noise.
//!
//! Rows are written as they are computed (nothing of the series is kept),
//! after `#` lines (CSV) or leading keys (JSON) that say what the run was.
//! Before it starts, the work is measured and stated on stderr; work
//! estimated at over an hour is refused without `--force`; a progress bar
//! shows on stderr when it is a terminal.

mod closed_form;
mod describe;
mod gyro;
mod navigation;
mod work;

use std::io::{self, BufWriter, Write};

use anyhow::anyhow;

use rotmod::model::frames::Model;
use rotmod::model::sources::Source;
use rotmod::numeric::simulate::Simulation;
use rotmod::numeric::simulate::ensemble::MonteCarlo;
use rotmod::numeric::simulate::sampling::{Sampling, SimulateError};
use rotmod::{Platform, Scenario};

use super::Failure;
use super::args::{SimulateArgs, SimulateFormat};
use closed_form::ClosedForm;
use describe::{Description, Run};
use work::{Estimate, drive, progress};

/// The rows printed when `--points` is not given (or every sample of a
/// shorter run).
const DEFAULT_POINTS: u64 = 200;

/// Fewer samples per period of the rotation than this draws a warning.
const SAMPLES_PER_PERIOD: f64 = 20.0;

fn input(message: String) -> Failure {
    Failure::Input(anyhow!(message))
}

/// A failed write: a closed pipe (`| head`) ends the output quietly, as
/// Unix tools do; any other failure is reported.
fn written(result: io::Result<()>) -> Result<String, Failure> {
    match result {
        Ok(()) => Ok(String::new()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(String::new()),
        // A full disk is no fault of the input: exit 3, as every command.
        Err(e) => Err(Failure::Output(anyhow!("cannot write to stdout: {e}"))),
    }
}

/// What a coarse sampling does to the result, in words (empty when fine):
/// against ω for continuous rotation, the fastest turn's rate for a
/// schedule (a turn is a rotation at that rate while it lasts).
fn coarseness(scenario: &Scenario, sampling: &Sampling) -> Vec<String> {
    let (rate, what) = match &scenario.platform {
        &Platform::Continuous(rate) => (rate, "the rotation"),
        Platform::Schedule(schedule) => {
            match rotmod::numeric::simulate::schedule::fastest_turn(schedule) {
                Some(rate) => (rate, "the fastest turn of the schedule"),
                None => return Vec::new(),
            }
        }
    };
    let Some(per_period) = sampling.samples_per_period(rate) else {
        return Vec::new();
    };
    if per_period >= SAMPLES_PER_PERIOD {
        return Vec::new();
    }
    let head = format!(
        "{per_period:.3} samples per period of {what} (w = {rate} rad/s, step h = {} s), fewer than {SAMPLES_PER_PERIOD}",
        sampling.step()
    );
    let percent =
        |(v, s): (f64, f64)| format!("{:.2}% in dV and {:.2}% in dS", 100.0 * v, 100.0 * s);
    let second = [Source::ScaleFactor, Source::NonOrthogonality]
        .into_iter()
        .any(|s| scenario.error(s).iter().any(|x| *x != 0.0));
    let twice = |shrink: Option<(f64, f64)>| match (second, shrink) {
        (false, _) => String::new(),
        (true, Some(e)) => format!(
            "; those at 2w (scale factor, non-orthogonality) by {}",
            percent(e)
        ),
        (true, None) => "; those at 2w (scale factor, non-orthogonality) are aliased".to_string(),
    };
    let rotated = sampling.harmonic_error(2.0 * rate);
    vec![match sampling.harmonic_error(rate) {
        Some(e) => format!(
            "{head}: the trapezoidal rule shrinks the terms oscillating at w by {} (1 - x·cot x with x = wh/2, about (wh)^2/12 and (wh)^2/6){}",
            percent(e),
            twice(rotated)
        ),
        None => format!(
            "{head}: the rotation is aliased (2 samples per period or fewer), the oscillating terms of dV and dS are meaningless; only the unmodulated terms are still exact"
        ),
    }]
}

/// A library error as the command line states it: the flag and value.
fn explain(e: SimulateError, args: &SimulateArgs) -> Failure {
    let path = args.scenario.display();
    input(match e {
        SimulateError::Rate { .. }
        | SimulateError::NoStep { .. }
        | SimulateError::TooManySamples { .. } => {
            format!("--rate {} with {path}: {e}", args.rate)
        }
        SimulateError::TooFewPoints { points } => format!("--points {points}: {e}"),
        SimulateError::TooManyPoints { points, .. } => {
            format!("--points {points} with {path}: {e}; lower --points or raise --rate")
        }
        SimulateError::NoRuns => format!("--runs 0: {e}"),
        SimulateError::NotFinite { .. }
        | SimulateError::NoNoise
        | SimulateError::Schedule(_)
        | SimulateError::Cancellation { .. }
        | SimulateError::Invalid(_) => format!("{path}: {e}"),
        SimulateError::SeedOverflow { .. } => format!("{path}: {e}; or lower --runs"),
    })
}

/// Runs `rotmod simulate`: the rows go straight to stdout as they are
/// computed, so the returned text is empty.
pub fn simulate(args: &SimulateArgs) -> Result<String, Failure> {
    let path = args.scenario.as_path();
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    if let Some(nav) = &scenario.navigation {
        return navigation::simulate_navigation(&scenario, nav, path, args);
    }
    if scenario.gyro_mount.is_some() {
        return gyro::simulate_gyros(&scenario, path, args);
    }
    let model: Model = args.model.into();
    let sampling = Sampling::new(scenario.duration, args.rate).map_err(|e| explain(e, args))?;
    let runs = match args.runs {
        Some(0) => return Err(explain(SimulateError::NoRuns, args)),
        Some(_) if scenario.noise.is_none() => {
            return Err(input(format!(
                "{}: --runs needs a [noise] table in the scenario",
                path.display()
            )));
        }
        Some(runs) => runs,
        None => 1,
    };
    // Validated before any work: a bad --points is an error at once.
    let points = args
        .points
        .unwrap_or_else(|| DEFAULT_POINTS.min(sampling.samples()));
    let rows = match args.runs {
        None => Some(sampling.rows(points).map_err(|e| explain(e, args))?),
        Some(_) => None,
    };
    // The closed form beside the spread, computed first (well under 1 ms):
    // a scenario it cannot take is an error before any run.
    let closed = match (&args.runs, &scenario.noise) {
        (Some(_), Some(noise)) => Some(
            ClosedForm::new(&scenario, noise)
                .map_err(|e| input(format!("{}: {e}", path.display())))?,
        ),
        _ => None,
    };
    let mut warnings = coarseness(&scenario, &sampling);
    let (rounding, share) =
        rotmod::numeric::simulate::cancellation_share(&scenario, sampling.step());
    if share > rotmod::numeric::simulate::REFUSE_FROM {
        let acceleration = scenario.acceleration.norm();
        let e = SimulateError::Cancellation {
            acceleration,
            rounding,
            share,
        };
        return Err(explain(e, args));
    }
    if share > rotmod::numeric::simulate::WARN_FROM {
        warnings.push(format!(
            "|A_P| = {:e} m/s^2: each sample's error is formed by subtracting the true specific force from the measured one, and its rounding (about {rounding:.1e} m/s^2) is {share:.1e} of the sensor errors simulated",
            scenario.acceleration.norm()
        ));
    }
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let estimate =
        Estimate::measure(&scenario, model, &sampling, runs).map_err(|e| explain(e, args))?;
    if estimate.too_long() && !args.force {
        return Err(input(format!(
            "simulate: {estimate}: over the limit of an hour; pass --force to run it anyway, or lower --rate{}",
            if args.runs.is_some() {
                " or --runs"
            } else {
                ""
            }
        )));
    }
    super::output::note(&format!("simulate: {estimate}"));
    let description = Description::new(&Run {
        scenario: &scenario,
        path,
        model,
        sampling: &sampling,
        points: rows.as_ref().map(|_| points),
        runs,
        warnings: &warnings,
    });
    let bar = progress(estimate.total());
    let mut out = BufWriter::with_capacity(1 << 16, io::stdout().lock());
    let result = match rows {
        Some(rows) => series(
            &scenario,
            model,
            &sampling,
            rows,
            &description,
            args.format,
            &bar,
            &mut out,
        ),
        None => ensemble(&scenario, model, &sampling, runs, &bar).map(|spread| {
            if spread.velocity.sd.is_none() {
                eprintln!(
                    "note: 1 run has no spread: sd is {} (use --runs 2 or more)",
                    match args.format {
                        SimulateFormat::Csv => "left empty",
                        SimulateFormat::Json => "null",
                    }
                );
            }
            let closed = closed.as_ref().expect("a Monte-Carlo has noise");
            for w in closed.disagreements(&spread) {
                eprintln!("warning: {w}");
            }
            monte_carlo(&spread, closed, &description, args.format, &mut out)
        }),
    };
    bar.finish_and_clear();
    match result {
        Ok(write) => written(write.and_then(|()| out.flush())),
        Err(e) => {
            // The rows written so far stay; the error says why they end.
            let _ = out.flush();
            Err(explain(e, args))
        }
    }
}

/// The spread at T over `runs` runs, in parallel (rayon's pool: one
/// thread per core, or `RAYON_NUM_THREADS`), the bar advanced from every
/// thread.
fn ensemble(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
    runs: u64,
    bar: &indicatif::ProgressBar,
) -> Result<MonteCarlo, SimulateError> {
    rotmod::numeric::simulate::ensemble::monte_carlo_with(scenario, model, sampling, runs, &|n| {
        bar.inc(n)
    })
}

/// Why writing the series stopped: the output, or the simulation.
enum Stop {
    Write(io::Error),
    Simulation(SimulateError),
}

/// The series, row by row as the samples are computed.
#[allow(clippy::too_many_arguments)]
fn series(
    scenario: &Scenario,
    model: Model,
    sampling: &Sampling,
    rows: rotmod::numeric::simulate::sampling::Rows,
    description: &Description,
    format: SimulateFormat,
    bar: &indicatif::ProgressBar,
    out: &mut impl Write,
) -> Result<io::Result<()>, SimulateError> {
    let mut rows = rows.peekable();
    let mut first = true;
    let head = match format {
        SimulateFormat::Csv => {
            writeln!(out, "{}t,dV_x,dV_y,dV_z,dS_x,dS_y,dS_z", description.csv())
        }
        SimulateFormat::Json => write!(
            out,
            "{{\n{}  \"columns\": [\"t\", \"dV_x\", \"dV_y\", \"dV_z\", \"dS_x\", \"dS_y\", \"dS_z\"],\n  \"rows\": [",
            description.json()
        ),
    };
    if let Err(e) = head {
        return Ok(Err(e));
    }
    let simulation = Simulation::new(scenario, model, sampling, 0)?;
    let ran = drive(simulation, bar, |s| {
        if rows.next_if_eq(&s.index).is_none() {
            return Ok(());
        }
        s.check_finite().map_err(Stop::Simulation)?;
        let [vx, vy, vz] = s.velocity;
        let [sx, sy, sz] = s.position;
        let t = s.time;
        match format {
            SimulateFormat::Csv => writeln!(out, "{t},{vx},{vy},{vz},{sx},{sy},{sz}"),
            SimulateFormat::Json => {
                let sep = if std::mem::take(&mut first) { "" } else { "," };
                let row = serde_json::to_string(&[t, vx, vy, vz, sx, sy, sz])
                    .expect("finite numbers serialise");
                write!(out, "{sep}\n    {row}")
            }
        }
        .map_err(Stop::Write)
    });
    match ran {
        Err(Stop::Simulation(e)) => Err(e),
        Err(Stop::Write(e)) => Ok(Err(e)),
        Ok(_) => Ok(match format {
            SimulateFormat::Csv => Ok(()),
            SimulateFormat::Json => writeln!(out, "\n  ]\n}}"),
        }),
    }
}

/// The spread at T of a Monte-Carlo.
fn monte_carlo(
    spread: &MonteCarlo,
    closed: &ClosedForm,
    description: &Description,
    format: SimulateFormat,
    out: &mut impl Write,
) -> io::Result<()> {
    let (v, s) = (&spread.velocity, &spread.position);
    match format {
        SimulateFormat::Json => write!(
            out,
            "{{\n{}  \"dV_mean\": {},\n  \"dV_sd\": {},\n  \"dS_mean\": {},\n  \"dS_sd\": {},\n{}\n}}\n",
            description.json(),
            serde_json::to_string(&v.mean).expect("JSON serialises"),
            serde_json::to_string(&v.sd).expect("JSON serialises"),
            serde_json::to_string(&s.mean).expect("JSON serialises"),
            serde_json::to_string(&s.sd).expect("JSON serialises"),
            closed.json(spread).trim_end().trim_end_matches(','),
        ),
        SimulateFormat::Csv => {
            let line = |name: &str, q: usize, x: &rotmod::numeric::simulate::ensemble::Spread| {
                let sd =
                    x.sd.map_or([String::new(), String::new(), String::new()], |sd| {
                        sd.map(|v| v.to_string())
                    });
                let [mx, my, mz] = x.mean;
                format!(
                    "{name},{mx},{my},{mz},{},{},{}{}\n",
                    sd[0],
                    sd[1],
                    sd[2],
                    closed.csv_columns(spread, q)
                )
            };
            write!(
                out,
                "{}{}quantity,mean_x,mean_y,mean_z,sd_x,sd_y,sd_z,sigma_x,sigma_y,sigma_z,ratio_x,ratio_y,ratio_z\n{}{}",
                description.csv(),
                closed.csv_comments(spread.runs),
                line("dV", 0, v),
                line("dS", 1, s)
            )
        }
    }
}
