//! `rotmod derive --gyro`: ψ(T), ΔV(T), ΔS(T) per gyro parameter (issue
//! 18), exactly, with ω, T and A_P symbolic, for continuous rotation and
//! both mounts. A schedule's per-cycle forms are not derived yet: asking
//! for them is an error, not a continuous answer.

use std::path::Path;

use serde::Serialize;

use rotmod::{Expr, GyroDerivation, Latex, Mount, Periods, Scenario};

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
        let s = Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
        if s.schedule.is_some() {
            return Err(Failure::Input(anyhow::anyhow!(
                "{}: derive --gyro derives continuous rotation only so far: the per-cycle forms of a schedule (`[[platform.stage]]`) with the gyro growth law are not implemented",
                path.display()
            )));
        }
        source = format!(
            "{} ({}): platform.rate = {}, the forms hold with w = {}\n",
            s.name,
            path.display(),
            s.rate,
            s.rate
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
