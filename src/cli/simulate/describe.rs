//! What a `simulate` output says about itself: the same fields as `#`
//! comment lines atop a CSV and as the leading keys of the JSON object.

use std::path::Path;

use serde::Serialize;
use serde_json::Value;

use rotmod::Scenario;
use rotmod::model::frames::Model;
use rotmod::numeric::simulate::sampling::Sampling;

/// A field's JSON value, from its typed form.
fn value(x: impl Serialize) -> Value {
    serde_json::to_value(x).expect("a description field serialises")
}

/// The `scenario` key.
#[derive(Serialize)]
struct ScenarioJson<'a> {
    file: String,
    name: &'a str,
}

/// The `noise` key, each value one number or `[x, y, z]` (fields in sorted
/// order, as every JSON object of rotmod lists its keys; docs/json.md).
#[derive(Serialize)]
struct NoiseJson {
    bias_instability_m_s2: PerAxis,
    bias_random_walk_m_s2_5: PerAxis,
    correlation_time_s: PerAxis,
    velocity_random_walk_m_s_per_sqrt_h: PerAxis,
}

/// The `units` key.
#[derive(Serialize)]
struct UnitsJson {
    #[serde(rename = "dS")]
    position: &'static str,
    #[serde(rename = "dV")]
    velocity: &'static str,
    frame: &'static str,
    t: &'static str,
}

/// A per-axis noise value as the file may give it.
#[derive(Serialize)]
#[serde(untagged)]
enum PerAxis {
    /// The three axes agree.
    One(f64),
    /// `[x, y, z]`.
    Three([f64; 3]),
}

/// The description of a run: (JSON key, JSON value, CSV comment) per field.
pub struct Description {
    fields: Vec<(&'static str, Value, String)>,
}

/// What a simulation run was.
pub struct Run<'a> {
    pub scenario: &'a Scenario,
    pub path: &'a Path,
    pub model: Model,
    pub sampling: &'a Sampling,
    /// `None` for a Monte-Carlo (no rows).
    pub points: Option<u64>,
    pub runs: u64,
    pub warnings: &'a [String],
}

fn model_formula(model: Model) -> &'static str {
    match model {
        Model::Paper => {
            "eq. (17), dA_P = C~(K1 + K2)C·A_P + C~·K0: the accelerometer errors carried through the transforms"
        }
        Model::Complete => {
            "C~(I + K1 + K2)C·A_P + C~·K0 - A_P: also the misresolution of the true acceleration by dphi"
        }
    }
}

/// One line, for a `#` comment: a scenario name may hold line breaks.
fn one_line(text: &str) -> String {
    text.replace(['\n', '\r'], " ")
}

impl Description {
    pub fn new(run: &Run) -> Description {
        let s = run.sampling;
        let mut fields = Vec::new();
        let mut add = |key, value, comment: String| fields.push((key, value, comment));
        add(
            "scenario",
            value(ScenarioJson {
                file: run.path.display().to_string(),
                name: &run.scenario.name,
            }),
            format!(
                "scenario: {} (file {})",
                one_line(&run.scenario.name),
                one_line(&run.path.display().to_string())
            ),
        );
        add(
            "model",
            value(run.model.name()),
            format!("model: {} ({})", run.model.name(), model_formula(run.model)),
        );
        add(
            "dphi",
            value("exact"),
            if run.scenario.schedule().is_some() {
                "dphi: exact (the simulation resolves with the measured orientation of the schedule, its turns about y measured + dphi, eq. (14))"
            } else {
                "dphi: exact (the simulation resolves with the measured angle w·t + dphi, eq. (14))"
            }
            .to_string(),
        );
        let last = if s.last_step() < s.step() {
            format!(", the last step {} s", s.last_step())
        } else {
            String::new()
        };
        add(
            "sample_rate_hz",
            value(s.rate()),
            format!(
                "sample rate: {} Hz (step {} s; {} samples from t = 0 to T = {} s{last}; trapezoidal rule)",
                s.rate(),
                s.step(),
                s.samples(),
                s.duration()
            ),
        );
        add("step_s", value(s.step()), String::new());
        add("last_step_s", value(s.last_step()), String::new());
        add("samples", value(s.samples()), String::new());
        add("duration_s", value(s.duration()), String::new());
        match run.points {
            Some(points) => add(
                "points",
                value(points),
                format!(
                    "points: {points} (rows at the samples nearest to t = T·j/{}, j = 0..{}, not interpolated; t = 0 and T exact)",
                    points - 1,
                    points - 1
                ),
            ),
            None => add(
                "points",
                Value::Null,
                "points: none (a Monte-Carlo prints the spread at T)".to_string(),
            ),
        }
        add(
            "row_times",
            value(if run.points.is_some() {
                "the sample nearest to T*j/(points - 1), j = 0..points - 1 (the next one when two would coincide)"
            } else {
                "T"
            }),
            String::new(),
        );
        match &run.scenario.noise {
            None => {
                add("noise", Value::Null, "noise: off".to_string());
                add("seed", Value::Null, "seed: none (no noise)".to_string());
            }
            Some(n) => {
                let (vrw, vrw_text) = per_axis(n.velocity_random_walk);
                let (bi, bi_text) = per_axis(n.bias_instability);
                let (tau, tau_text) = per_axis(n.correlation_time);
                let (rw, rw_text) = per_axis(n.bias_random_walk);
                add(
                    "noise",
                    value(NoiseJson {
                        bias_instability_m_s2: bi,
                        bias_random_walk_m_s2_5: rw,
                        correlation_time_s: tau,
                        velocity_random_walk_m_s_per_sqrt_h: vrw,
                    }),
                    format!(
                        "noise: on (velocity random walk {vrw_text} m/s/sqrt(h), bias instability {bi_text} m/s^2, correlation time {tau_text} s, bias random walk {rw_text} m/s^2.5)"
                    ),
                );
                add(
                    "seed",
                    value(n.seed),
                    format!("seed: {} (run k has the seed + k, k from 0)", n.seed),
                );
            }
        }
        add("runs", value(run.runs), format!("runs: {}", run.runs));
        add(
            "units",
            value(UnitsJson {
                position: "m",
                velocity: "m/s",
                frame: "instrument (P)",
                t: "s",
            }),
            "units: t in s, dV in m/s, dS in m (instrument frame P)".to_string(),
        );
        add(
            "warnings",
            value(run.warnings),
            run.warnings
                .iter()
                .map(|w| format!("warning: {w}"))
                .collect::<Vec<_>>()
                .join("\n# "),
        );
        Description { fields }
    }

    /// The `#` comment lines of a CSV.
    pub fn csv(&self) -> String {
        let mut out = String::from("# rotmod simulate\n");
        for (_, _, comment) in &self.fields {
            if !comment.is_empty() {
                out.push_str(&format!("# {comment}\n"));
            }
        }
        out
    }

    /// The leading keys of the JSON object, each line ending with a comma.
    pub fn json(&self) -> String {
        self.fields
            .iter()
            .map(|(key, field, _)| format!("  {}: {field},\n", value(key)))
            .collect()
    }
}

/// A per-axis noise value as the file may give it: one number when the
/// three axes agree, else `[x, y, z]`.
fn per_axis(v: nalgebra::Vector3<f64>) -> (PerAxis, String) {
    if v.x == v.y && v.y == v.z {
        (PerAxis::One(v.x), v.x.to_string())
    } else {
        (
            PerAxis::Three([v.x, v.y, v.z]),
            format!("[{}, {}, {}]", v.x, v.y, v.z),
        )
    }
}
