//! `rotmod derive --gyro`: ψ(T), ΔV(T), ΔS(T) per gyro parameter (issue
//! 18), exactly, with ω, T and A_P symbolic, for continuous rotation and
//! both mounts; with `--scenario` of a schedule, per cycle and per
//! super-cycle (mount "block"), with the growth law.

use std::path::Path;

use serde::Serialize;

use rotmod::Platform;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::latex::Latex;
use rotmod::model::frames::Periods;
use rotmod::model::gyro::GyroDerivation;
use rotmod::model::gyro::Mount;

use super::Failure;
use super::args::DeriveFormat;

const MODEL: &str = "C(t) = R_y(w*t) (12); w_rel = -vee(dC/dt*C^T) = (0, -w, 0) (derived); \
dw_O = (G1 + G2)*w_rel + G0; mount block: dpsi/dt = C^T*dw_O; mount platform: dpsi/dt = G0; \
dV/dt = psi x A_P (the gyro-induced part; the accelerometers' is `rotmod derive`'s), dS/dt = dV, all from 0";

/// One parameter's forms.
#[derive(Serialize)]
struct ParameterForms {
    symbol: String,
    psi: [String; 3],
    #[serde(rename = "dV")]
    velocity: [String; 3],
    #[serde(rename = "dS")]
    position: [String; 3],
}

/// One mount's forms.
#[derive(Serialize)]
struct MountForms {
    mount: &'static str,
    parameters: Vec<ParameterForms>,
}

/// The JSON document.
#[derive(Serialize)]
struct GyroDocument {
    platform: &'static str,
    periods: &'static str,
    model: &'static str,
    units: Units,
    mounts: Vec<MountForms>,
}

#[derive(Serialize)]
struct Units {
    psi: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
    #[serde(rename = "dS")]
    position: &'static str,
}

fn strings(v: &nalgebra::Vector3<Expr>) -> [String; 3] {
    [0, 1, 2].map(|i| v[i].to_string())
}

fn mounts(periods: Periods) -> Vec<(Mount, GyroDerivation)> {
    [Mount::Block, Mount::Platform]
        .into_iter()
        .map(|m| (m, GyroDerivation::continuous(m, periods)))
        .collect()
}

/// The per-parameter forms in `format`; with `scenario`, its platform must
/// turn continuously (a schedule is refused, naming the file).
pub fn derive_gyro(
    scenario: Option<&Path>,
    periods: Periods,
    format: DeriveFormat,
) -> Result<String, Failure> {
    let mut source = String::new();
    if let Some(path) = scenario {
        let s = super::navigation::load_open_loop(path, "derive --gyro")?;
        let rate = match &s.platform {
            Platform::Continuous(rate) => *rate,
            Platform::Schedule(schedule) => {
                let d = rotmod::model::schedule::gyro::GyroScheduleDerivation::new(schedule)
                    .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
                let title = format!(
                    "{} ({}): mount block (the platform mount's psi = G0*t whatever the motion: see derive --gyro without --scenario)",
                    s.name,
                    path.display()
                );
                return Ok(schedule_output(&d, &title, format));
            }
        };
        source = format!(
            "{} ({}): platform.rate = {}, the forms hold with w = {}\n",
            s.name,
            path.display(),
            rate,
            rate
        );
    }
    let derived = mounts(periods);
    Ok(match format {
        DeriveFormat::Text => source + &text(&derived, periods),
        DeriveFormat::Latex => latex(&derived, periods),
        DeriveFormat::Json => {
            let doc = GyroDocument {
                platform: "continuous",
                periods: periods.name(),
                model: MODEL,
                units: Units {
                    psi: "rad",
                    velocity: "m/s",
                    position: "m",
                },
                mounts: derived
                    .iter()
                    .map(|(m, d)| MountForms {
                        mount: m.name(),
                        parameters: d
                            .per_parameter()
                            .into_iter()
                            .map(|(v, [psi, dv, ds])| ParameterForms {
                                symbol: v.to_string(),
                                psi: strings(&psi),
                                velocity: strings(&dv),
                                position: strings(&ds),
                            })
                            .collect(),
                    })
                    .collect(),
            };
            serde_json::to_string_pretty(&doc).expect("JSON of strings serialises") + "\n"
        }
    })
}

const GROWTH: &str = "over N super-cycles of P s (after which C = I): psi(NP) = N*psi_P; \
dV(NP) = N*dV_P + P*N(N-1)/2*psi_P x A_P; dS(NP) = N*dS_P + P*N(N-1)/2*dV_P + P^2*N(N-1)(2N-1)/12*psi_P x A_P \
(the free response of the gyro error-state system summed over the super-cycles)";

/// One stretch's per-parameter forms.
#[derive(Serialize)]
struct StretchForms {
    after: &'static str,
    seconds: String,
    parameters: Vec<ParameterForms>,
}

/// The JSON document of a schedule.
#[derive(Serialize)]
struct GyroScheduleDocument {
    title: String,
    mount: &'static str,
    growth_law: &'static str,
    units: Units,
    stretches: Vec<StretchForms>,
}

fn schedule_output(
    d: &rotmod::model::schedule::gyro::GyroScheduleDerivation,
    title: &str,
    format: DeriveFormat,
) -> String {
    let stretches = [
        ("one cycle", d.cycle.to_string(), &d.cycle_end),
        (
            "the super-cycle",
            d.super_cycle().to_string(),
            &d.super_cycle_end,
        ),
    ];
    let forms =
        |states| rotmod::model::schedule::gyro::GyroScheduleDerivation::per_parameter(states);
    match format {
        DeriveFormat::Json => {
            let doc = GyroScheduleDocument {
                title: title.to_string(),
                mount: "block",
                growth_law: GROWTH,
                units: Units {
                    psi: "rad",
                    velocity: "m/s",
                    position: "m",
                },
                stretches: stretches
                    .iter()
                    .map(|(after, seconds, states)| StretchForms {
                        after,
                        seconds: seconds.clone(),
                        parameters: forms(states)
                            .into_iter()
                            .map(|(v, [psi, dv, ds])| ParameterForms {
                                symbol: v.to_string(),
                                psi: strings(&psi),
                                velocity: strings(&dv),
                                position: strings(&ds),
                            })
                            .collect(),
                    })
                    .collect(),
            };
            serde_json::to_string_pretty(&doc).expect("JSON of strings serialises") + "\n"
        }
        DeriveFormat::Text | DeriveFormat::Latex => {
            let latex = matches!(format, DeriveFormat::Latex);
            let mut out = if latex {
                format!("% {title}\n% growth law: {GROWTH}\n")
            } else {
                format!("{title}\n{GROWTH}\n")
            };
            for (after, seconds, states) in &stretches {
                if latex {
                    out.push_str(&format!(
                        "% after {after} ({seconds} s)\n\\begin{{align*}}\n"
                    ));
                } else {
                    out.push_str(&format!("\nafter {after} ({seconds} s)\n"));
                }
                for (v, [psi, dv, ds]) in forms(states) {
                    if latex {
                        for (name, f) in [("\\psi", psi), ("\\Delta V", dv), ("\\Delta S", ds)] {
                            let column = f
                                .iter()
                                .map(|e| e.latex())
                                .collect::<Vec<_>>()
                                .join(" \\\\ ");
                            out.push_str(&format!(
                                "\\frac{{\\partial {name}}}{{\\partial {}}} &= \\begin{{pmatrix}} {column} \\end{{pmatrix}} \\\\\n",
                                v.latex()
                            ));
                        }
                    } else {
                        out.push_str(&format!("{v}:\n"));
                        for (name, f) in [("psi", psi), ("dV", dv), ("dS", ds)] {
                            for (axis, e) in ["x", "y", "z"].iter().zip(f.iter()) {
                                out.push_str(&format!("  {name} {axis} = {e}\n"));
                            }
                        }
                    }
                }
                if latex {
                    out.push_str("\\end{align*}\n");
                }
            }
            out
        }
    }
}

fn text(derived: &[(Mount, GyroDerivation)], periods: Periods) -> String {
    let mut out = format!(
        "Gyro errors per parameter at T, continuous rotation, {} periods\n{MODEL}\n",
        periods.name()
    );
    for (mount, d) in derived {
        out.push_str(&format!("\nmount {}\n", mount.name()));
        for (v, [psi, dv, ds]) in d.per_parameter() {
            out.push_str(&format!("{v}:\n"));
            for (name, forms) in [("psi", psi), ("dV", dv), ("dS", ds)] {
                for (axis, f) in ["x", "y", "z"].iter().zip(forms.iter()) {
                    out.push_str(&format!("  {name} {axis} = {f}\n"));
                }
            }
        }
    }
    out
}

fn latex(derived: &[(Mount, GyroDerivation)], periods: Periods) -> String {
    let mut out = format!(
        "% Gyro errors per parameter at T, continuous rotation, {} periods\n",
        periods.name()
    );
    for (mount, d) in derived {
        out.push_str(&format!("% mount {}\n\\begin{{align*}}\n", mount.name()));
        for (v, [psi, dv, ds]) in d.per_parameter() {
            for (name, forms) in [("\\psi", psi), ("\\Delta V", dv), ("\\Delta S", ds)] {
                let column = forms
                    .iter()
                    .map(|f| f.latex())
                    .collect::<Vec<_>>()
                    .join(" \\\\ ");
                out.push_str(&format!(
                    "\\frac{{\\partial {name}(T)}}{{\\partial {}}} &= \\begin{{pmatrix}} {column} \\end{{pmatrix}} \\\\\n",
                    v.latex()
                ));
            }
        }
        out.push_str("\\end{align*}\n");
    }
    out
}
