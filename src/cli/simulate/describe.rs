//! What a `simulate` output says about itself: the same fields as `#`
//! comment lines atop a CSV and as the leading keys of the JSON object.

use std::path::Path;

use serde_json::{Value, json};

use rotmod::{Model, Sampling, Scenario};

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
            json!({ "name": run.scenario.name, "file": run.path.display().to_string() }),
            format!(
                "scenario: {} (file {})",
                one_line(&run.scenario.name),
                one_line(&run.path.display().to_string())
            ),
        );
        add(
            "model",
            json!(run.model.name()),
            format!("model: {} ({})", run.model.name(), model_formula(run.model)),
        );
        add(
            "dphi",
            json!("exact"),
            if run.scenario.schedule.is_some() {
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
            json!(s.rate()),
            format!(
                "sample rate: {} Hz (step {} s; {} samples from t = 0 to T = {} s{last}; trapezoidal rule)",
                s.rate(),
                s.step(),
                s.samples(),
                s.duration()
            ),
        );
        add("step_s", json!(s.step()), String::new());
        add("last_step_s", json!(s.last_step()), String::new());
        add("samples", json!(s.samples()), String::new());
        add("duration_s", json!(s.duration()), String::new());
        match run.points {
            Some(points) => add(
                "points",
                json!(points),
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
            json!(if run.points.is_some() {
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
                    json!({
                        "velocity_random_walk_m_s_per_sqrt_h": vrw,
                        "bias_instability_m_s2": bi,
                        "correlation_time_s": tau,
                        "bias_random_walk_m_s2_5": rw,
                    }),
                    format!(
                        "noise: on (velocity random walk {vrw_text} m/s/sqrt(h), bias instability {bi_text} m/s^2, correlation time {tau_text} s, bias random walk {rw_text} m/s^2.5)"
                    ),
                );
                add(
                    "seed",
                    json!(n.seed),
                    format!("seed: {} (run k has the seed + k, k from 0)", n.seed),
                );
            }
        }
        add("runs", json!(run.runs), format!("runs: {}", run.runs));
        add(
            "units",
            json!({ "t": "s", "dV": "m/s", "dS": "m", "frame": "instrument (P)" }),
            "units: t in s, dV in m/s, dS in m (instrument frame P)".to_string(),
        );
        add(
            "warnings",
            json!(run.warnings),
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
            .map(|(key, value, _)| {
                format!(
                    "  {}: {},\n",
                    json!(key),
                    serde_json::to_string(value).expect("JSON serialises")
                )
            })
            .collect()
    }
}

/// A per-axis noise value as the file may give it: one number when the
/// three axes agree, else `[x, y, z]`.
fn per_axis(v: nalgebra::Vector3<f64>) -> (Value, String) {
    if v.x == v.y && v.y == v.z {
        (json!(v.x), v.x.to_string())
    } else {
        (
            json!([v.x, v.y, v.z]),
            format!("[{}, {}, {}]", v.x, v.y, v.z),
        )
    }
}
