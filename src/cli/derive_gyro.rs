//! `rotmod derive --gyro`: ψ(T), ΔV(T), ΔS(T) per gyro parameter (issue
//! 18), exactly, with ω, T and A_P symbolic, for continuous rotation and
//! both mounts; with `--scenario` of a static platform (rate 0), the forms
//! of C = I (the exact limit ω → 0, nothing divided by ω); of a schedule,
//! per cycle and per super-cycle for both mounts, with the growth law.
//!
//! Every output is one list of [`Part`]s (a mount's or a stretch's
//! per-parameter forms) rendered once per format.

use std::path::Path;

use nalgebra::Vector3;
use serde::Serialize;

use rotmod::Platform;
use rotmod::algebra::expr::Expr;
use rotmod::algebra::latex::Latex;
use rotmod::algebra::symbol::Var;
use rotmod::model::frames::Periods;
use rotmod::model::gyro::GyroDerivation;
use rotmod::model::gyro::Mount;
use rotmod::model::schedule::gyro::GyroScheduleDerivation;

use super::Failure;
use super::args::DeriveFormat;

const MODEL: &str = "C(t) = R_y(w*t) (12); w_rel = -vee(dC/dt*C^T) = (0, -w, 0) (derived); \
dw_O = (G1 + G2)*w_rel + G0; mount block: dpsi/dt = C^T*dw_O; mount platform: dpsi/dt = G0; \
dV/dt = psi x A_P (the gyro-induced part; the accelerometers' is `rotmod derive`'s), dS/dt = dV, all from 0";

const STATIC_MODEL: &str = "C(t) = I (static platform, rate 0); w_rel = 0; dw_O = G0; \
both mounts: dpsi/dt = G0; dV/dt = psi x A_P (the gyro-induced part; the accelerometers' is \
`rotmod derive`'s), dS/dt = dV, all from 0: the exact limit w -> 0 of the rotating forms";

const GROWTH: &str = "over N super-cycles of P s (after which C = I): psi(NP) = N*psi_P; \
dV(NP) = N*dV_P + P*N(N-1)/2*psi_P x A_P; dS(NP) = N*dS_P + P*N(N-1)/2*dV_P + P^2*N(N-1)(2N-1)/12*psi_P x A_P \
(the free response of the gyro error-state system summed over the super-cycles)";

/// One block of the output: a mount's forms at T, or a stretch's of a
/// schedule (`after`: "one cycle" or "the super-cycle", with its seconds).
struct Part {
    mount: Mount,
    after: Option<(&'static str, String)>,
    parameters: Vec<(Var, [Vector3<Expr>; 3])>,
}

impl Part {
    /// Its heading in the text and LaTeX outputs.
    fn heading(&self) -> String {
        match &self.after {
            None => format!("mount {}", self.mount.name()),
            Some((after, seconds)) => {
                format!("after {after} ({seconds} s), mount {}", self.mount.name())
            }
        }
    }
}

/// One parameter's forms (keys sorted, as every rotmod JSON object).
#[derive(Serialize)]
struct ParameterForms {
    #[serde(rename = "dS")]
    position: [String; 3],
    #[serde(rename = "dV")]
    velocity: [String; 3],
    psi: [String; 3],
    symbol: String,
}

/// One part in JSON.
#[derive(Serialize)]
struct PartForms {
    #[serde(skip_serializing_if = "Option::is_none")]
    after: Option<&'static str>,
    mount: &'static str,
    parameters: Vec<ParameterForms>,
    #[serde(skip_serializing_if = "Option::is_none")]
    seconds: Option<String>,
}

/// The JSON document of continuous rotation or of the static platform.
#[derive(Serialize)]
struct GyroDocument {
    model: &'static str,
    mounts: Vec<PartForms>,
    periods: &'static str,
    platform: &'static str,
    units: Units,
}

/// The JSON document of a schedule.
#[derive(Serialize)]
struct GyroScheduleDocument {
    growth_law: &'static str,
    stretches: Vec<PartForms>,
    title: String,
    units: Units,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "dS")]
    position: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
    psi: &'static str,
}

const UNITS: Units = Units {
    psi: "rad",
    velocity: "m/s",
    position: "m",
};

const MOUNTS: [Mount; 2] = [Mount::Block, Mount::Platform];

fn strings(v: &Vector3<Expr>) -> [String; 3] {
    [0, 1, 2].map(|i| v[i].to_string())
}

fn json_parts(parts: &[Part]) -> Vec<PartForms> {
    parts
        .iter()
        .map(|p| PartForms {
            after: p.after.as_ref().map(|(a, _)| *a),
            mount: p.mount.name(),
            parameters: (p.parameters.iter())
                .map(|(v, [psi, dv, ds])| ParameterForms {
                    symbol: v.to_string(),
                    psi: strings(psi),
                    velocity: strings(dv),
                    position: strings(ds),
                })
                .collect(),
            seconds: p.after.as_ref().map(|(_, s)| s.clone()),
        })
        .collect()
}

/// The parts as text (`latex` false) or LaTeX, each after `header`'s
/// lines (commented out in LaTeX); `at` names the time of the forms in
/// LaTeX ("(T)" at the end of the run, "" per stretch).
fn render(header: &[&str], parts: &[Part], latex: bool, at: &str) -> String {
    let mut out = String::new();
    for line in header {
        out.push_str(&format!("{}{line}\n", if latex { "% " } else { "" }));
    }
    for part in parts {
        if latex {
            out.push_str(&format!("% {}\n\\begin{{align*}}\n", part.heading()));
        } else {
            out.push_str(&format!("\n{}\n", part.heading()));
        }
        for (v, forms) in &part.parameters {
            let names = ["\\psi", "\\Delta V", "\\Delta S"];
            out += &parameter_forms(v, forms, latex.then_some((names, at)));
        }
        if latex {
            out.push_str("\\end{align*}\n");
        }
    }
    out
}

/// One parameter's ψ, ΔV, ΔS: as text, a line per axis, or with `latex`
/// (the LaTeX names of the three and the time they are at), a row of
/// `align*` each (shared with `derive --navigation`).
pub(super) fn parameter_forms(
    v: &Var,
    [psi, dv, ds]: &[Vector3<Expr>; 3],
    latex: Option<([&str; 3], &str)>,
) -> String {
    let mut out = String::new();
    match latex {
        Some((names, at)) => {
            for (name, f) in names.into_iter().zip([psi, dv, ds]) {
                let column = f.iter().map(|e| e.latex()).collect::<Vec<_>>();
                out.push_str(&format!(
                    "\\frac{{\\partial {name}{at}}}{{\\partial {}}} &= \\begin{{pmatrix}} {} \\end{{pmatrix}} \\\\\n",
                    v.latex(),
                    column.join(" \\\\ ")
                ));
            }
        }
        None => {
            out.push_str(&format!("{v}:\n"));
            for (name, f) in [("psi", psi), ("dV", dv), ("dS", ds)] {
                for (axis, e) in ["x", "y", "z"].iter().zip(f.iter()) {
                    out.push_str(&format!("  {name} {axis} = {e}\n"));
                }
            }
        }
    }
    out
}

/// The per-parameter forms in `format`; with `scenario`, of its platform:
/// continuous rotation at any T (its T need not be whole periods), the
/// static platform from C = I, a schedule per cycle.
pub fn derive_gyro(
    scenario: Option<&Path>,
    periods: Periods,
    format: DeriveFormat,
) -> Result<String, Failure> {
    let Some(path) = scenario else {
        return Ok(continuous(None, periods, format));
    };
    let s = super::navigation::load_open_loop(path, "derive --gyro")?;
    match &s.platform {
        Platform::Continuous(rate) => {
            let source = format!(
                "{} ({}): platform.rate = {rate}, T = {} s",
                s.name,
                path.display(),
                s.duration
            );
            Ok(if *rate == 0.0 {
                still(&source, format)
            } else {
                let source = format!("{source}: the forms hold with w = {rate}, any T");
                continuous(Some(&source), Periods::Any, format)
            })
        }
        Platform::Schedule(schedule) => {
            let derived = MOUNTS
                .iter()
                .map(|&m| GyroScheduleDerivation::with_mount(schedule, m))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| Failure::Input(anyhow::anyhow!("{}: {e}", path.display())))?;
            let title = format!("{} ({}): both mounts", s.name, path.display());
            Ok(schedule_output(&derived, &title, format))
        }
    }
}

/// Continuous rotation's forms at T, both mounts.
fn continuous(source: Option<&str>, periods: Periods, format: DeriveFormat) -> String {
    let parts: Vec<Part> = MOUNTS
        .iter()
        .map(|&mount| Part {
            mount,
            after: None,
            parameters: GyroDerivation::continuous(mount, periods).per_parameter(),
        })
        .collect();
    let title = format!(
        "Gyro errors per parameter at T, continuous rotation, {} periods",
        periods.name()
    );
    at_end(source, &title, MODEL, "continuous", periods, &parts, format)
}

/// The static platform's forms at T (from C = I), both mounts.
fn still(source: &str, format: DeriveFormat) -> String {
    let parts: Vec<Part> = MOUNTS
        .iter()
        .map(|&mount| Part {
            mount,
            after: None,
            parameters: GyroDerivation::static_platform(mount).per_parameter(),
        })
        .collect();
    let title = "Gyro errors per parameter at T, static platform (rate 0), any T";
    let (model, periods) = (STATIC_MODEL, Periods::Any);
    at_end(
        Some(source),
        title,
        model,
        "static",
        periods,
        &parts,
        format,
    )
}

fn at_end(
    source: Option<&str>,
    title: &str,
    model: &'static str,
    platform: &'static str,
    periods: Periods,
    parts: &[Part],
    format: DeriveFormat,
) -> String {
    match format {
        DeriveFormat::Json => {
            let doc = GyroDocument {
                model,
                mounts: json_parts(parts),
                periods: periods.name(),
                platform,
                units: UNITS,
            };
            serde_json::to_string_pretty(&doc).expect("JSON of strings serialises") + "\n"
        }
        DeriveFormat::Text => {
            let header: Vec<&str> = source.into_iter().chain([title, model]).collect();
            render(&header, parts, false, "(T)")
        }
        DeriveFormat::Latex => render(&[title], parts, true, "(T)"),
    }
}

fn schedule_output(
    derived: &[GyroScheduleDerivation],
    title: &str,
    format: DeriveFormat,
) -> String {
    let mut parts = Vec::new();
    for d in derived {
        for (after, seconds, states) in [
            ("one cycle", d.cycle.to_string(), &d.cycle_end),
            (
                "the super-cycle",
                d.super_cycle().to_string(),
                &d.super_cycle_end,
            ),
        ] {
            parts.push(Part {
                mount: d.mount,
                after: Some((after, seconds)),
                parameters: GyroScheduleDerivation::per_parameter(states),
            });
        }
    }
    match format {
        DeriveFormat::Json => {
            let doc = GyroScheduleDocument {
                growth_law: GROWTH,
                stretches: json_parts(&parts),
                title: title.to_string(),
                units: UNITS,
            };
            serde_json::to_string_pretty(&doc).expect("JSON of strings serialises") + "\n"
        }
        DeriveFormat::Text => render(&[title, GROWTH], &parts, false, ""),
        DeriveFormat::Latex => render(&[title, &format!("growth law: {GROWTH}")], &parts, true, ""),
    }
}
