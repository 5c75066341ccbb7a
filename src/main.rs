//! The `rotmod` command line. See `rotmod --help` and docs/guide.md.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};
use serde_json::json;

use rotmod::evaluate::ClosedForms;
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
    /// Give a verdict on every printed formula of the paper.
    Verify {
        #[arg(long, value_enum, default_value_t = VerifyFormat::Text)]
        format: VerifyFormat,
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
        Command::Verify { format } => Ok(verify(format)),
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
