//! `rotmod derive --noise`: the exact covariance of (ΔV(T), ΔS(T)) under
//! sensor noise, per process, for the static platform and continuous
//! rotation (a scenario picks one; a schedule has no symbolic form).

use std::path::Path;

use serde::Serialize;

use rotmod::model::noise::derivation::{NOISE_LABELS, NoiseForms, NoisePlatform, NoiseProcess};
use rotmod::output::format::escape::escape;

use super::Failure;
use super::args::DeriveFormat;

const SYMBOLS: &str = "N_i = VRW_i/60 (white noise, m/s/sqrt(s)); sigma_i, tau_i (Gauss-Markov bias, m/s^2, s); \
K_i (bias random walk, m/s^(5/2)); E_i = exp(-T/tau_i); L_i = 1/(1 + w^2*tau_i^2)";

const FRAME: &str = "noise n(t) in the block frame, entering as C(t)^T n(t); axes independent; \
dV = int_0^T C^T n dt, dS = int_0^T (T - t) C^T n dt; order dVx dVy dVz dSx dSy dSz";

const HAND_DERIVED: &str = "not derived by the engine (the algebra has no exponential atom): the static form by hand, the rotating one by SymPy, in one canonical form (no term with L_i holds w to a power other than 0 or 1); checked against the numeric closed form and quadrature in the tests";

fn platform_of(path: &Path) -> Result<(NoisePlatform, String), Failure> {
    let s = super::navigation::load_open_loop(path, "derive --noise")?;
    let Some(rate) = s.rate() else {
        return Err(Failure::Input(anyhow::anyhow!(
            "{}: derive --noise has no symbolic form for a schedule (`[[platform.stage]]`): \
             only the static platform (`platform.rate = 0`) and continuous rotation are derived symbolically; \
             the covariance of a schedule can only be computed numerically",
            path.display()
        )));
    };
    let platform = if rate == 0.0 {
        NoisePlatform::Static
    } else {
        NoisePlatform::Continuous
    };
    Ok((
        platform,
        format!("{} ({}), platform.rate = {}", s.name, path.display(), rate),
    ))
}

fn platform_text(p: NoisePlatform) -> &'static str {
    match p {
        NoisePlatform::Static => "static platform, C = I",
        NoisePlatform::Continuous => "continuous rotation, C(t) = R_y(w*t) (12)",
    }
}

fn process_latex(p: NoiseProcess) -> &'static str {
    match p {
        NoiseProcess::White => "white noise, $E\\,n(t)n(s) = N^2\\delta(t - s)$",
        NoiseProcess::GaussMarkov => {
            "Gauss--Markov bias, stationary, $E\\,b(t)b(s) = \\sigma^2 e^{-|t - s|/\\tau}$"
        }
        NoiseProcess::RandomWalk => "bias random walk from 0, $E\\,b(t)b(s) = K^2\\min(t, s)$",
    }
}

fn platform_latex(p: NoisePlatform) -> &'static str {
    match p {
        NoisePlatform::Static => "static platform, $C = I$",
        NoisePlatform::Continuous => "continuous rotation, $C(t) = R_y(\\omega t)$ (12)",
    }
}

/// The upper triangle's nonzero entries (the matrix is symmetric).
fn entries(c: &NoiseForms) -> impl Iterator<Item = (usize, usize, &rotmod::algebra::expr::Expr)> {
    (0..6)
        .flat_map(|i| (i..6).map(move |j| (i, j)))
        .map(|(i, j)| (i, j, c.entry(i, j)))
        .filter(|(_, _, e)| !e.is_empty())
}

fn text(platforms: &[NoisePlatform], source: &str) -> String {
    let mut out =
        format!("# Noise covariance of (dV, dS) at T, exact{source}\n# {FRAME}\n# {SYMBOLS}\n");
    out.push_str("# symmetric: the upper triangle is listed; entries not listed are 0\n");
    for &platform in platforms {
        out.push_str(&format!("\n## {}\n", platform_text(platform)));
        for process in NoiseProcess::ALL {
            out.push_str(&format!("\n{}: {}\n", process.name(), process.describe()));
            match rotmod::model::noise::derivation::derive_noise(process, platform) {
                Err(e) => out.push_str(&format!("  not available symbolically: {e}\n")),
                Ok(c) => {
                    if c.hand_derived {
                        out.push_str(&format!("  ({HAND_DERIVED})\n"));
                    }
                    for (i, j, e) in entries(&c) {
                        let (a, b) = (NOISE_LABELS[i], NOISE_LABELS[j]);
                        out.push_str(&format!("  Cov({a}, {b}) = {}\n", e.collected()));
                    }
                }
            }
        }
    }
    out
}

fn label_latex(i: usize) -> String {
    let (q, a) = NOISE_LABELS[i].split_at(2);
    let q = if q == "dV" { "V" } else { "S" };
    format!("\\Delta {q}_{{{a}}}")
}

fn latex(platforms: &[NoisePlatform], source: &str) -> String {
    let mut out = format!(
        "% Noise covariance of (dV, dS) at T, exact{}\n% {FRAME}\n% {SYMBOLS}\n\
         % symmetric: the upper triangle is listed; entries not listed are 0\n{}",
        source,
        rotmod::output::format::render::ALIGN_PREAMBLE
    );
    for &platform in platforms {
        out.push_str(&format!("\n\\paragraph{{{}}}\n", platform_latex(platform)));
        for process in NoiseProcess::ALL {
            out.push_str(&format!("\n\\subparagraph{{{}}}\n", process_latex(process)));
            match rotmod::model::noise::derivation::derive_noise(process, platform) {
                Err(e) => out.push_str(&format!(
                    "Not available symbolically: {}.\n",
                    escape(&e.to_string())
                )),
                Ok(c) => {
                    if c.hand_derived {
                        out.push_str(&format!("{}.\n", escape(HAND_DERIVED)));
                    }
                    out.push_str("\\begin{align*}\n");
                    let lines: Vec<String> = entries(&c)
                        .map(|(i, j, e)| {
                            let name = format!(
                                "\\operatorname{{Cov}}({}, {})",
                                label_latex(i),
                                label_latex(j)
                            );
                            rotmod::output::format::render::latex_entry_rows(&name, e)
                        })
                        .collect();
                    out.push_str(&lines.join(" \\\\\n"));
                    out.push_str("\n\\end{align*}\n");
                }
            }
        }
    }
    out + rotmod::output::format::render::ALIGN_END
}

/// The JSON of `derive --noise` (fields in sorted order, as every JSON
/// object of rotmod lists its keys; docs/json.md).
#[derive(Serialize)]
struct NoiseJson<'a> {
    forms: Vec<NoiseFormJson>,
    frame: &'static str,
    order: [&'static str; 6],
    source: &'a str,
    symbols: &'static str,
    units: NoiseUnits,
}

/// One process on one platform: its covariance, or why there is none.
#[derive(Serialize)]
struct NoiseFormJson {
    available: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    covariance: Option<Vec<Vec<String>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    hand_derived: Option<bool>,
    platform: &'static str,
    process: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    why: Option<String>,
}

#[derive(Serialize)]
struct NoiseUnits {
    #[serde(rename = "dS dS")]
    position_position: &'static str,
    #[serde(rename = "dV dS")]
    velocity_position: &'static str,
    #[serde(rename = "dV dV")]
    velocity_velocity: &'static str,
}

fn json(platforms: &[NoisePlatform], source: &str) -> String {
    let mut forms = Vec::new();
    for &platform in platforms {
        for process in NoiseProcess::ALL {
            let derived = rotmod::model::noise::derivation::derive_noise(process, platform);
            let (process, platform) = (process.name(), platform.name());
            forms.push(match derived {
                Err(e) => NoiseFormJson {
                    available: false,
                    covariance: None,
                    hand_derived: None,
                    platform,
                    process,
                    why: Some(e.to_string()),
                },
                Ok(c) => NoiseFormJson {
                    available: true,
                    covariance: Some(
                        (0..6)
                            .map(|i| (0..6).map(|j| c.entry(i, j).to_string()).collect())
                            .collect(),
                    ),
                    hand_derived: Some(c.hand_derived),
                    platform,
                    process,
                    why: None,
                },
            });
        }
    }
    let value = NoiseJson {
        forms,
        frame: FRAME,
        order: NOISE_LABELS,
        source: source.trim_start_matches(": "),
        symbols: SYMBOLS,
        units: NoiseUnits {
            position_position: "m^2",
            velocity_position: "m^2/s",
            velocity_velocity: "m^2/s^2",
        },
    };
    serde_json::to_string_pretty(&value).expect("JSON of strings serialises") + "\n"
}

/// The symbolic noise covariance: both platforms, or the scenario's.
pub fn derive_noise(scenario: Option<&Path>, format: DeriveFormat) -> Result<String, Failure> {
    let (platforms, source) = match scenario {
        None => (
            vec![NoisePlatform::Static, NoisePlatform::Continuous],
            String::new(),
        ),
        Some(path) => {
            let (p, what) = platform_of(path)?;
            (vec![p], format!(": {what}"))
        }
    };
    Ok(match format {
        DeriveFormat::Text => text(&platforms, &source),
        DeriveFormat::Latex => latex(&platforms, &source),
        DeriveFormat::Json => json(&platforms, &source),
    })
}
