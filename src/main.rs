//! The `rotmod` command line. See `rotmod --help` and docs/cli.md.
//!
//! Exit codes ([`cli::EXIT_CODES`]): 0 success, 1 a check ran and failed,
//! 2 bad input, 3 the output could not be written. A reader that closes
//! stdout early (`rotmod … | head -1`) ends the command quietly with the
//! code it would have had: every command prints through one locked
//! [`cli::output::Out`], which turns the broken pipe into
//! [`cli::output::WriteError::Closed`], never a panic.

mod cli;

use std::process::ExitCode;

use cli::Failure;
use cli::args::{Cli, Command};
use cli::output::{Out, WriteError, note};
use rotmod::Scenario;
use rotmod::Variant;
use rotmod::model::frames::Periods;

/// Runs the command; what it returns is printed after anything it wrote
/// into `out` as it went.
fn run(cli: Cli, _out: &mut Out) -> Result<String, Failure> {
    match cli.command {
        Command::Reproduce {
            scenario,
            out,
            force,
        } => {
            let (scenario, file) = match &scenario {
                Some(path) => {
                    let s = cli::navigation::load_open_loop(path, "reproduce")?;
                    if let Some(mount) = s.gyro_mount {
                        // Said, not dropped: the paper's sections are its
                        // accelerometer model, the gyros have their own.
                        note(&format!(
                            "{}: [gyroscopes] mount = \"{}\": its gyro errors are those of the report's section \"Gyro errors under each scheme\"; the paper's sections (Tables 1 and 2, Fig. 3, the schemes compared) model the accelerometers alone and leave them out",
                            path.display(),
                            mount.name()
                        ));
                    }
                    (s, path.display().to_string())
                }
                None => (
                    Scenario::paper_experiment(),
                    "the paper's scenario".to_string(),
                ),
            };
            if scenario.schedule().is_some() {
                return Err(Failure::Input(anyhow::anyhow!(
                    "{file}: [[platform.stage]]: reproduce re-derives the paper, whose platform turns continuously (`platform.rate`); for a schedule use `rotmod schemes --scenario` and `rotmod eval`"
                )));
            }
            let work = rotmod::output::reports::reproduce_work::Work::of(&scenario);
            if let (Some(over), false) = (work.over_limit(), force) {
                return Err(Failure::Input(anyhow::anyhow!(
                    "{file}: run.duration = {} s: reproduce: {over}; pass --force to run it anyway, or shorten run.duration (`rotmod eval` gives the errors at any T at once)",
                    scenario.duration
                )));
            }
            let started = std::time::Instant::now();
            remove_staging_on_signal();
            let summary =
                rotmod::output::reports::reproduce::reproduce(&scenario, &out, &mut |line| {
                    note(line)
                })
                .map_err(|e| Failure::Output(e.into()))?;
            Ok(format!(
                "reproduced into {} in {:.1} s: {} files{}\n{}\nworst closed-form vs quadrature discrepancy: {:.1e}\n",
                out.display(),
                started.elapsed().as_secs_f64(),
                summary.written.len(),
                summary.pdf.map_or(String::new(), |p| format!(" and {p}")),
                summary.counts,
                summary.worst_discrepancy
            ))
        }
        Command::Verify {
            format,
            numeric: true,
            periods,
        } => cli::verify_numeric(periods, format),
        Command::Verify { format, .. } => cli::verify(format),
        Command::Simulate(args) => cli::simulate(&args),
        Command::Check { paths, verbose } => cli::check(paths, verbose),
        Command::Eval {
            scenario,
            dphi,
            model,
            format,
            max_quadrature_work,
            max_cycles_walked,
            max_scan_samples,
        } => {
            let variant = Variant::new(model.into(), dphi.into(), Periods::Any);
            cli::eval(
                &scenario,
                variant,
                format,
                (max_quadrature_work, max_cycles_walked, max_scan_samples),
            )
        }
        Command::Derive {
            scenario,
            format,
            noise: true,
            ..
        } => cli::derive_noise(scenario.as_deref(), format),
        Command::Derive {
            scenario,
            format,
            navigation: true,
            ..
        } => cli::derive_navigation(scenario.as_deref(), format),
        Command::Derive {
            scenario,
            periods,
            format,
            gyro: true,
            ..
        } => cli::derive_gyro(scenario.as_deref(), periods.into(), format),
        Command::Derive {
            scenario,
            periods,
            dphi,
            model,
            group,
            format,
            noise: false,
            gyro: false,
            navigation: false,
        } => cli::derive(
            scenario.as_deref(),
            Variant::new(model.into(), dphi.into(), periods.into()),
            group.into(),
            format,
        ),
        Command::Schemes {
            scenario,
            model,
            format,
            max_quadrature_work,
            navigation,
        } => match (navigation, scenario.as_deref()) {
            (true, Some(path)) => cli::schemes_navigation(path, format),
            _ => cli::schemes(
                scenario.as_deref(),
                model.into(),
                format,
                max_quadrature_work,
            ),
        },
        Command::Export { format, out } => cli::export(format, out.as_deref()),
    }
}

/// On SIGINT, SIGTERM or SIGHUP, reproduce's staging folder is removed
/// before the process ends (exit 128 + the signal, as a shell reports a
/// signal): the default action would end it at once and leave the folder
/// beside `--out` (`--out` itself is only ever replaced whole). Where the
/// handler cannot be installed the run goes on as before.
fn remove_staging_on_signal() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
        return;
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            rotmod::output::reports::out_folder::remove_staging_folders();
            std::process::exit(128 + signal);
        }
    });
}

fn main() -> ExitCode {
    let cli = cli::args::parse();
    let mut out = Out::stdout();
    let (text, code) = match run(cli, &mut out) {
        Ok(text) => (text, 0),
        Err(Failure::Check(report)) => (report, 1),
        Err(Failure::Closed) => return ExitCode::SUCCESS,
        Err(Failure::Input(e)) => (error(&mut out, &e), 2),
        Err(Failure::Output(e)) => (error(&mut out, &e), 3),
    };
    match write!(out, "{text}").and_then(|()| out.flush()) {
        Ok(()) | Err(WriteError::Closed) => ExitCode::from(code),
        Err(WriteError::Failed(e)) => {
            note(&format!("error: {e:#}"));
            ExitCode::from(3)
        }
    }
}

/// Reports `e` on stderr after what was already written to stdout; nothing
/// more goes to stdout.
fn error(out: &mut Out, e: &anyhow::Error) -> String {
    // What a streaming command wrote before failing goes out first; a
    // failure to write it is secondary to `e`.
    let _ = out.flush();
    note(&format!("error: {e:#}"));
    String::new()
}
