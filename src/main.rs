//! The `rotmod` command line. See `rotmod --help` and docs/guide.md.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use serde_json::json;

use rotmod::evaluate::ClosedForms;
use rotmod::evaluate::Real;
use rotmod::render::{self, Grouping};
use rotmod::scenario::Scenario;
use rotmod::{AngleTreatment, Model, Periods, Variant, derive};

/// Exact derivation and verification of rotation-modulation error formulas
/// for an INS whose accelerometers rotate about the vertical axis.
#[derive(Parser)]
#[command(name = "rotmod", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate the derived closed forms for a scenario at its duration T.
    Eval {
        /// Scenario file (TOML).
        #[arg(long)]
        scenario: PathBuf,
        /// Treatment of the angle error in the transform (14)-(16).
        #[arg(long, value_enum, default_value_t = AngleTreatment::Exact)]
        dphi: AngleTreatment,
        /// Error model: the paper's (17) or the complete one.
        #[arg(long, value_enum, default_value_t = Model::Paper)]
        model: Model,
        #[arg(long, value_enum, default_value_t = EvalFormat::Text)]
        format: EvalFormat,
    },
    /// Print the derived error matrices.
    Derive {
        /// Whole number of periods (the paper's (18)-(26)) or any T.
        #[arg(long, value_enum, default_value_t = Periods::Whole)]
        periods: Periods,
        #[arg(long, value_enum, default_value_t = AngleTreatment::Exact)]
        dphi: AngleTreatment,
        #[arg(long, value_enum, default_value_t = Model::Paper)]
        model: Model,
        /// How to split the entries.
        #[arg(long, value_enum, default_value_t = Grouping::Paper)]
        group: Grouping,
        #[arg(long, value_enum, default_value_t = DeriveFormat::Text)]
        format: DeriveFormat,
    },
    /// Give a verdict on every printed formula of the paper; with
    /// --numeric, check every closed form against quadrature instead.
    Verify {
        #[arg(long, value_enum, default_value_t = VerifyFormat::Text)]
        format: VerifyFormat,
        /// Cross-check closed forms against double-double quadrature.
        #[arg(long)]
        numeric: bool,
        /// Run length in platform periods for --numeric (any positive number).
        #[arg(long, default_value_t = 1000.0, requires = "numeric")]
        periods: f64,
    },
    /// Simulate the run sample by sample and print the error time series.
    Simulate {
        #[arg(long)]
        scenario: PathBuf,
        /// Sample rate, Hz (default: 1000, a STIM300 output rate).
        #[arg(long, default_value_t = rotmod::simulate::SAMPLE_RATE)]
        rate: f64,
        #[arg(long, value_enum, default_value_t = Model::Complete)]
        model: Model,
        /// Number of points kept in the printed series.
        #[arg(long, default_value_t = 200)]
        points: usize,
        /// Monte-Carlo: the spread of dV(T), dS(T) over this many noisy runs.
        #[arg(long)]
        runs: Option<usize>,
        #[arg(long, value_enum, default_value_t = SimulateFormat::Csv)]
        format: SimulateFormat,
    },
    /// Reproduce the paper: tables, matrices, errata, figures, report.
    Reproduce {
        /// Scenario file (default: the embedded paper experiment).
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Check the claim blocks of derivation files (default: derivations/).
    Check {
        /// Files or folders of Markdown files.
        paths: Vec<PathBuf>,
        /// Print every claim, not only failures.
        #[arg(long)]
        verbose: bool,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum VerifyFormat {
    Text,
    Json,
    Markdown,
}

#[derive(Clone, Copy, ValueEnum)]
enum SimulateFormat {
    Csv,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum EvalFormat {
    Text,
    Json,
}

#[derive(Clone, Copy, ValueEnum)]
enum DeriveFormat {
    Text,
    Latex,
    Json,
}

/// Exit codes: 1 for a failed check, 2 for bad input.
enum Failure {
    Input(anyhow::Error),
    /// A check ran and failed; the report goes to stdout.
    Check(String),
}

fn name<T: ValueEnum>(v: T) -> String {
    v.to_possible_value()
        .map_or_else(String::new, |p| p.get_name().to_string())
}

fn variant_json(v: Variant) -> serde_json::Value {
    json!({ "model": name(v.model), "dphi": name(v.angle), "periods": name(v.periods) })
}

fn eval(path: &std::path::Path, variant: Variant, format: EvalFormat) -> Result<String, Failure> {
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    let forms = ClosedForms::new(&derive(variant));
    let (dv, ds) = forms
        .eval(&|v| scenario.value(v))
        .expect("a scenario gives every model variable a value");
    Ok(match format {
        EvalFormat::Json => {
            serde_json::to_string_pretty(&json!({
                "scenario": scenario.name,
                "model": name(variant.model),
                "dphi": name(variant.angle),
                "duration": scenario.duration,
                "periods": scenario.periods(),
                "dV": dv,
                "dS": ds,
            }))
            .expect("JSON of numbers serialises")
                + "\n"
        }
        EvalFormat::Text => {
            let row = |v: [f64; 3]| format!("{:>16.6e} {:>16.6e} {:>16.6e}", v[0], v[1], v[2]);
            format!(
                "{}\nmodel {}, dphi {}, T = {} s ({:.3} periods)\n{:8} {:>16} {:>16} {:>16}\n{:8} {}\n{:8} {}\n",
                scenario.name,
                name(variant.model),
                name(variant.angle),
                scenario.duration,
                scenario.periods(),
                "",
                "x",
                "y",
                "z",
                "dV, m/s",
                row(dv),
                "dS, m",
                row(ds),
            )
        }
    })
}

fn verify(format: VerifyFormat) -> String {
    let findings = rotmod::verify_paper();
    match format {
        VerifyFormat::Text => rotmod::report::text(&findings),
        VerifyFormat::Json => {
            serde_json::to_string_pretty(&rotmod::report::json(&findings)).expect("JSON serialises")
                + "\n"
        }
        VerifyFormat::Markdown => {
            let mode2 = Scenario::paper_experiment();
            let table2 = rotmod::table2::table2(&mode2.with_rate(0.0), &mode2);
            rotmod::report::markdown(&findings, &table2)
        }
    }
}

fn verify_numeric(periods: f64, format: VerifyFormat) -> Result<String, Failure> {
    if !(periods.is_finite() && periods > 0.0) {
        return Err(Failure::Input(anyhow::anyhow!(
            "--periods {periods}: must be a positive number"
        )));
    }
    let all = rotmod::numeric::compare(&rotmod::numeric::cases(), periods);
    let worst = rotmod::numeric::worst(&all).expect("there are cases");
    let tolerance = rotmod::numeric::TOLERANCE;
    let out = match format {
        VerifyFormat::Json => {
            let rows: Vec<_> = all
                .iter()
                .map(|c| {
                    json!({
                        "case": c.case, "model": name(c.model), "dphi": name(c.angle),
                        "periods": c.periods, "quantity": c.quantity, "axis": c.axis.to_string(),
                        "closed": c.closed.to_f64(), "quadrature": c.quadrature.to_f64(),
                        "discrepancy": c.discrepancy,
                    })
                })
                .collect();
            serde_json::to_string_pretty(
                &json!({ "entries": rows, "worst": worst.discrepancy, "tolerance": tolerance }),
            )
            .expect("JSON serialises")
                + "\n"
        }
        _ => {
            let mut out = format!(
                "{:<24} {:<8} {:<11} {:<3} {:>24} {:>24} {:>10}\n",
                "case", "model", "dphi", "", "closed form", "quadrature", "rel. disc."
            );
            for c in &all {
                out.push_str(&format!(
                    "{:<24} {:<8} {:<11} {}{} {:>24.16e} {:>24.16e} {:>10.2e}\n",
                    c.case,
                    name(c.model),
                    name(c.angle),
                    c.quantity,
                    c.axis,
                    c.closed.to_f64(),
                    c.quadrature.to_f64(),
                    c.discrepancy
                ));
            }
            out.push_str(&format!(
                "{} entries at {periods} periods; worst relative discrepancy {:.2e} ({} {} {} {}{}); tolerance {tolerance:.0e}\n",
                all.len(), worst.discrepancy, worst.case, name(worst.model), name(worst.angle), worst.quantity, worst.axis
            ));
            out
        }
    };
    if worst.discrepancy > tolerance {
        Err(Failure::Check(out))
    } else {
        Ok(out)
    }
}

fn simulate(
    path: &std::path::Path,
    rate: f64,
    model: Model,
    points: usize,
    runs: Option<usize>,
    format: SimulateFormat,
) -> Result<String, Failure> {
    let scenario = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    if !(rate.is_finite() && rate > 0.0) {
        return Err(Failure::Input(anyhow::anyhow!(
            "--rate {rate}: must be a positive number of Hz"
        )));
    }
    if let Some(runs) = runs {
        if scenario.noise.is_none() {
            return Err(Failure::Input(anyhow::anyhow!(
                "{}: --runs needs a [noise] table in the scenario",
                path.display()
            )));
        }
        let [(vm, vs), (sm, ss)] = rotmod::simulate::monte_carlo(&scenario, model, rate, runs);
        return Ok(match format {
            SimulateFormat::Json => {
                serde_json::to_string_pretty(&json!({
                    "runs": runs, "dV_mean": vm, "dV_sd": vs, "dS_mean": sm, "dS_sd": ss,
                }))
                .expect("JSON serialises")
                    + "\n"
            }
            SimulateFormat::Csv => format!(
                "quantity,mean_x,mean_y,mean_z,sd_x,sd_y,sd_z\ndV,{},{},{},{},{},{}\ndS,{},{},{},{},{},{}\n",
                vm[0], vm[1], vm[2], vs[0], vs[1], vs[2], sm[0], sm[1], sm[2], ss[0], ss[1], ss[2]
            ),
        });
    }
    let series = rotmod::simulate::simulate(&scenario, model, rate, points, 0);
    Ok(match format {
        SimulateFormat::Json => {
            serde_json::to_string_pretty(&json!({
                "t": series.time, "dV": series.velocity, "dS": series.position,
            }))
            .expect("JSON serialises")
                + "\n"
        }
        SimulateFormat::Csv => {
            let mut out = String::from("t,dV_x,dV_y,dV_z,dS_x,dS_y,dS_z\n");
            for ((t, v), s) in series
                .time
                .iter()
                .zip(&series.velocity)
                .zip(&series.position)
            {
                out.push_str(&format!(
                    "{t},{},{},{},{},{},{}\n",
                    v[0], v[1], v[2], s[0], s[1], s[2]
                ));
            }
            out
        }
    })
}

fn check(paths: Vec<PathBuf>, verbose: bool) -> Result<String, Failure> {
    let paths = if paths.is_empty() {
        vec![PathBuf::from("derivations")]
    } else {
        paths
    };
    let mut results = Vec::new();
    for path in &paths {
        let files = rotmod::check::markdown_files(path)
            .map_err(|e| Failure::Input(anyhow::anyhow!("{}: cannot read: {e}", path.display())))?;
        for file in files {
            let text = std::fs::read_to_string(&file).map_err(|e| {
                Failure::Input(anyhow::anyhow!("{}: cannot read: {e}", file.display()))
            })?;
            results.extend(rotmod::check::check_text(
                &text,
                &file.display().to_string(),
            ));
        }
    }
    let failed = results.iter().filter(|r| r.failure.is_some()).count();
    let mut out = String::new();
    for r in results.iter().filter(|r| verbose || r.failure.is_some()) {
        out.push_str(&format!("{r}\n"));
    }
    out.push_str(&format!(
        "{} claims checked, {} failed\n",
        results.len(),
        failed
    ));
    if failed > 0 {
        Err(Failure::Check(out))
    } else {
        Ok(out)
    }
}

fn run(cli: Cli) -> Result<String, Failure> {
    match cli.command {
        Command::Reproduce { scenario, out } => {
            let scenario = match scenario {
                Some(path) => Scenario::load(&path).map_err(|e| Failure::Input(e.into()))?,
                None => Scenario::paper_experiment(),
            };
            let started = std::time::Instant::now();
            let summary =
                rotmod::reproduce::reproduce(&scenario, &out, &mut |line| eprintln!("{line}"))
                    .map_err(|e| Failure::Input(e.into()))?;
            Ok(format!(
                "reproduced into {} in {:.1} s: {} files{}\nclaims: {} agree, {} differ, {} solved, {} illegible\nworst closed-form vs quadrature discrepancy: {:.1e}\n",
                out.display(),
                started.elapsed().as_secs_f64(),
                summary.written.len(),
                summary.pdf.map_or(String::new(), |p| format!(" and {p}")),
                summary.agree,
                summary.differ,
                summary.solved,
                summary.illegible,
                summary.worst_discrepancy
            ))
        }
        Command::Verify {
            format,
            numeric: true,
            periods,
        } => verify_numeric(periods, format),
        Command::Verify { format, .. } => Ok(verify(format)),
        Command::Simulate {
            scenario,
            rate,
            model,
            points,
            runs,
            format,
        } => simulate(&scenario, rate, model, points, runs, format),
        Command::Check { paths, verbose } => check(paths, verbose),
        Command::Eval {
            scenario,
            dphi,
            model,
            format,
        } => {
            let variant = Variant::new(model, dphi, Periods::Any);
            eval(&scenario, variant, format)
        }
        Command::Derive {
            periods,
            dphi,
            model,
            group,
            format,
        } => {
            let variant = Variant::new(model, dphi, periods);
            let d = derive(variant);
            let title = format!(
                "Derived errors: model {}, dphi {}, {} periods",
                name(model),
                name(dphi),
                name(periods)
            );
            Ok(match format {
                DeriveFormat::Text => render::text(&d, &title, group),
                DeriveFormat::Latex => render::latex(&d, &title, group),
                DeriveFormat::Json => {
                    serde_json::to_string_pretty(&render::json(&d, variant_json(variant)))
                        .expect("JSON of strings serialises")
                        + "\n"
                }
            })
        }
    }
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(Failure::Input(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
        Err(Failure::Check(report)) => {
            print!("{report}");
            ExitCode::from(1)
        }
    }
}
