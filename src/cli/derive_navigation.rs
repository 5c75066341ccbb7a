//! `rotmod derive --navigation`: ψ(T), δV(T), δS(T) per accelerometer and
//! gyro parameter under the Schuler loop (issue 19), exactly: no Earth
//! rate, vertical held, loop closed, the gyros on the block, continuous
//! rotation (or, with `--scenario` of a static platform, C = I). ω, ω_s,
//! T and A_P stay symbols; the resonance factors are `Q_m`.

use std::path::Path;

use nalgebra::Vector3;
use serde::Serialize;

use rotmod::Platform;
use rotmod::algebra::expr::Expr;
use rotmod::model::navigation::Vertical;
use rotmod::model::navigation_forms::{ParameterForms, navigation_forms};

use super::Failure;
use super::args::DeriveFormat;

const MODEL: &str = "C(t) = R_y(w*t) (12), gyros on the block; dpsi/dt = C^T*dw_O (no Earth rate); \
dV/dt = C^T*dA_B(C*A_P) + psi x A_P - w_s^2*(dS_x, 0, dS_z), dS/dt = dV, the vertical held \
(dV_y = dS_y = 0), all from 0: on x and z the driven oscillator dS'' + w_s^2*dS = f(t)";

const STATIC_MODEL: &str = "C(t) = I (static platform, rate 0), gyros on the block; dpsi/dt = G0; \
dV/dt = dA_B(A_P) + psi x A_P - w_s^2*(dS_x, 0, dS_z), dS/dt = dV, the vertical held \
(dV_y = dS_y = 0), all from 0: the exact forms of w = 0, nothing divided by w";

const RESONANCE: &str = "w_s = sqrt(g/R), the Schuler rate; Q_m = 1/(m^2*w^2 - w_s^2), the resonance \
factors, singular at w = w_s/m; the forms are finite there (the singularity is removable: forced and \
free responses cancel), but lose digits near it, where `rotmod eval` (the numeric closed form) is stable";

/// One parameter's forms (keys sorted, as every rotmod JSON object).
#[derive(Serialize)]
struct ParameterJson {
    #[serde(rename = "dS")]
    position: [String; 3],
    #[serde(rename = "dV")]
    velocity: [String; 3],
    psi: [String; 3],
    symbol: String,
}

#[derive(Serialize)]
struct Units {
    #[serde(rename = "dS")]
    position: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
    psi: &'static str,
}

/// The JSON document.
#[derive(Serialize)]
struct NavigationDocument {
    model: &'static str,
    parameters: Vec<ParameterJson>,
    periods: &'static str,
    platform: &'static str,
    resonance: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    scenario: Option<String>,
    units: Units,
}

fn strings(v: &Vector3<Expr>) -> [String; 3] {
    [0, 1, 2].map(|i| v[i].to_string())
}

/// The forms in `format`; with `scenario`, of its platform (a turning one
/// at any T, a static one from C = I). A schedule, and a `[navigation]`
/// table whose loop these forms are not (a latitude, an open loop or an
/// open vertical), are refused (exit 2).
pub fn derive_navigation(scenario: Option<&Path>, format: DeriveFormat) -> Result<String, Failure> {
    let (rotating, source) = match scenario {
        None => (true, None),
        Some(path) => platform_of(path)?,
    };
    let forms = navigation_forms(rotating)
        .map_err(|e| Failure::Input(anyhow::anyhow!("derive --navigation: {e}")))?;
    let (title, model, platform) = if rotating {
        (
            "Navigation errors per parameter at T, Schuler loop closed, no Earth rate, vertical held, continuous rotation, any T",
            MODEL,
            "continuous",
        )
    } else {
        (
            "Navigation errors per parameter at T, Schuler loop closed, no Earth rate, vertical held, static platform (rate 0), any T",
            STATIC_MODEL,
            "static",
        )
    };
    Ok(match format {
        DeriveFormat::Json => {
            let doc = NavigationDocument {
                model,
                parameters: forms
                    .iter()
                    .map(|(v, [psi, dv, ds])| ParameterJson {
                        symbol: v.to_string(),
                        psi: strings(psi),
                        velocity: strings(dv),
                        position: strings(ds),
                    })
                    .collect(),
                periods: "any",
                platform,
                resonance: RESONANCE,
                scenario: source,
                units: Units {
                    psi: "rad",
                    velocity: "m/s",
                    position: "m",
                },
            };
            serde_json::to_string_pretty(&doc).expect("JSON of strings serialises") + "\n"
        }
        DeriveFormat::Text => {
            let header: Vec<&str> = source
                .as_deref()
                .into_iter()
                .chain([title, model, RESONANCE])
                .collect();
            render(&header, &forms, false)
        }
        DeriveFormat::Latex => render(&[title, RESONANCE], &forms, true),
    })
}

/// Whether the scenario's platform turns, and its line for the header.
fn platform_of(path: &Path) -> Result<(bool, Option<String>), Failure> {
    let s = rotmod::Scenario::load(path).map_err(|e| Failure::Input(e.into()))?;
    let refuse = |why: String| {
        Err(Failure::Input(anyhow::anyhow!(
            "{}: {why}; `rotmod derive --navigation` derives the loop closed without the Earth rate, the vertical held (`rotmod eval` gives every other case)",
            path.display()
        )))
    };
    if let Some(nav) = &s.navigation {
        if let Some(latitude) = nav.latitude {
            return refuse(format!(
                "[navigation] latitude = {latitude}: the forms have no Earth rate"
            ));
        }
        if !nav.schuler {
            return refuse(
                "[navigation] schuler = false: the forms are the closed loop's".to_string(),
            );
        }
        if nav.vertical == Vertical::Open {
            return refuse(
                "[navigation] vertical = \"open\": the forms hold the vertical".to_string(),
            );
        }
    }
    if s.gyro_mount == Some(rotmod::model::gyro::Mount::Platform) {
        return refuse("[gyroscopes] mount = \"platform\": the forms are the block mount's (a navigating strapdown INS)".to_string());
    }
    let rate = match &s.platform {
        Platform::Continuous(rate) => *rate,
        Platform::Schedule(_) => {
            return refuse(
                "a schedule (`[[platform.stage]]`) has no symbolic navigation form".to_string(),
            );
        }
    };
    let schuler = s
        .navigation
        .map(|n| format!(", w_s = {:e} rad/s", n.schuler_frequency()))
        .unwrap_or_default();
    let line = format!(
        "{} ({}): platform.rate = {rate}{schuler}, T = {} s",
        s.name,
        path.display(),
        s.duration
    );
    Ok((rate != 0.0, Some(line)))
}

/// The forms as text (`latex` false) or LaTeX, after `header`'s lines
/// (commented out in LaTeX).
fn render(header: &[&str], forms: &[ParameterForms], latex: bool) -> String {
    let mut out = String::new();
    for line in header {
        out.push_str(&format!("{}{line}\n", if latex { "% " } else { "" }));
    }
    if latex {
        out.push_str("\\begin{align*}\n");
    } else {
        out.push('\n');
    }
    for (v, f) in forms {
        let names = ["\\psi", "\\delta V", "\\delta S"];
        out += &super::derive_gyro::parameter_forms(v, f, latex.then_some((names, "(T)")));
    }
    if latex {
        out.push_str("\\end{align*}\n");
    }
    out
}
