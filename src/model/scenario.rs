//! Scenario files: the parameters of one run, in TOML.
//!
//! ```toml
//! name = "STIM300 on a turntable, mode 2"
//! [platform]
//! rate = 0.63            # omega, rad/s; 0 means a static platform
//! angle_error = 0.0      # delta phi, rad
//! [accelerometers]
//! bias = [0.023, 0.0, 0.013]     # Delta_0x, Delta_0y, Delta_0z in m/s^2
//! scale = [0.0, 0.0, 0.0]        # Delta_1x, Delta_1y, Delta_1z
//! nonorthogonality = { xy = 0.0, xz = 0.0, yx = 0.0, yz = 0.0, zx = 0.0, zy = 0.0 }  # rad
//! [motion]
//! acceleration = [0.0, 9.81, 0.0]   # A_P in the instrument frame, m/s^2, constant
//! [run]
//! duration = 5400.0      # T, s
//! ```
//!
//! Every key is required and unknown keys are rejected; a value that is not
//! finite, a negative rate or a non-positive duration is an error that names
//! the file, the key and the value. A vector is exactly three numbers
//! (x, y, z); `nonorthogonality` is only the table of its six named angles.
//! A file is at most [`MAX_FILE_SIZE`] bytes.
//!
//! ```
//! use rotmod::Scenario;
//! let err = Scenario::parse("name = 'x'", "a.toml").unwrap_err();
//! assert!(err.to_string().starts_with("a.toml:1:1: missing field `platform`"));
//! ```

use std::path::Path;

use crate::algebra::symbol::Var;
use crate::model::noise::Noise;
use crate::model::noise::parameter::NoiseParameter;
use crate::model::scenario::file::{File, context, schedule, source_line, table_at};
use crate::model::schedule::{Platform, Schedule, ScheduleError};
use crate::model::sources::Source;
use crate::model::symbols::{ANGLE_ERROR, MEASURED_ACCELERATION, is_kind};
use nalgebra::{Matrix3, Vector3};

mod file;

/// A scenario that could not be read, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file is larger than [`MAX_FILE_SIZE`]: not a scenario (or
    /// `/dev/zero`), refused before it fills the memory.
    #[error(
        "{file}: larger than {limit} bytes, not a scenario file (a scenario is a few hundred bytes)"
    )]
    TooLarge {
        /// Path of the file.
        file: String,
        /// The limit, [`MAX_FILE_SIZE`].
        limit: u64,
    },
    /// The file could not be read.
    #[error("{file}: cannot read: {reason}")]
    Io {
        /// Path of the file.
        file: String,
        /// The I/O error.
        reason: std::io::Error,
    },
    /// The text is not valid TOML or does not match the scenario's keys.
    #[error(
        "{file}:{line}:{column}: {message}{}{}",
        context(table),
        source_line(text)
    )]
    Syntax {
        /// Name of the file, as given to [`Scenario::parse`].
        file: String,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// The TOML parser's message.
        message: String,
        /// The `[table]` the error is in, if any.
        table: Option<String>,
        /// The offending line of the file.
        text: String,
    },
    /// A rotation schedule that is not one.
    #[error("{file}: {error}")]
    Schedule {
        /// Name of the file, as given to [`Scenario::parse`].
        file: String,
        /// What is wrong with it (shown in the message, so not a `source`
        /// that a chain would print a second time).
        error: ScheduleError,
    },
    /// A value is out of range (not finite, negative rate, non-positive duration, ...).
    #[error("{file}: key `{key}` = {value}: {reason}")]
    Invalid {
        /// Name of the file, as given to [`Scenario::parse`].
        file: String,
        /// Dotted key of the value, e.g. `platform.rate` or `accelerometers.bias[x]`.
        key: String,
        /// The offending value.
        value: String,
        /// The rule it breaks.
        reason: String,
    },
}

/// The largest scenario file read, in bytes: a scenario is a few hundred.
pub const MAX_FILE_SIZE: u64 = 1 << 20;

/// The paper's experiment (mode 2; mode 1 is the same with rate 0), the
/// embedded default scenario, shipped as `scenarios/paper-stim300.toml`.
pub const PAPER_EXPERIMENT: &str = include_str!("../../scenarios/paper-stim300.toml");

/// The validated parameters of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The scenario's `name`.
    pub name: String,
    /// How the block moves: continuous rotation about y at ω ≥ 0 rad/s
    /// (`platform.rate`; 0 is the static platform), or the schedule of its
    /// `[[platform.stage]]` tables. One or the other: a schedule has no
    /// rate.
    pub platform: Platform,
    /// Δφ, rad.
    pub angle_error: f64,
    /// K0, m/s².
    pub bias: Vector3<f64>,
    /// diag K1.
    pub scale: Vector3<f64>,
    /// K2, rad, zero diagonal.
    pub nonorthogonality: Matrix3<f64>,
    /// A_P, m/s².
    pub acceleration: Vector3<f64>,
    /// T, s, > 0.
    pub duration: f64,
    /// Sensor noise ([`Noise`]); `None` when the file has no `[noise]`.
    pub noise: Option<Noise>,
}

/// The key of serde's "missing field `key`" message.
fn missing_field(message: &str) -> Option<&str> {
    message
        .strip_prefix("missing field `")?
        .strip_suffix('`')
        .filter(|key| !key.contains('`'))
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

impl Scenario {
    /// The embedded default: the paper's experiment.
    pub fn paper_experiment() -> Scenario {
        Scenario::parse(PAPER_EXPERIMENT, "scenarios/paper-stim300.toml (embedded)")
            .expect("the embedded scenario is valid")
    }

    /// Reads and validates a scenario file of at most [`MAX_FILE_SIZE`]
    /// bytes (a larger one, or an endless one such as `/dev/zero`, is
    /// refused after reading one byte past the limit).
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        use std::io::Read;
        let file = path.display().to_string();
        let io = |reason| ScenarioError::Io {
            file: file.clone(),
            reason,
        };
        let mut bytes = Vec::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_FILE_SIZE + 1).read_to_end(&mut bytes))
            .map_err(io)?;
        if bytes.len() as u64 > MAX_FILE_SIZE {
            return Err(ScenarioError::TooLarge {
                file,
                limit: MAX_FILE_SIZE,
            });
        }
        let text = String::from_utf8(bytes).map_err(|e| {
            io(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("not UTF-8 text ({})", e.utf8_error()),
            ))
        })?;
        Scenario::parse(&text, &file)
    }

    /// Parses and validates scenario text; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Scenario, ScenarioError> {
        let raw: File = toml::from_str(text).map_err(|e| {
            let (line, column) = line_column(text, e.span().map_or(0, |s| s.start));
            let source = text.lines().nth(line - 1).unwrap_or("");
            let source = source.split('#').next().unwrap_or("").trim();
            // An error inside a table names the table; on a header line
            // (a missing key points there) the table is all there is to show.
            let mut table = table_at(text, line);
            let header = source.starts_with('[');
            let source = if header { "" } else { source };
            let mut message = e.message().trim().to_string();
            // A key missing from a table is reported at the table's header:
            // name it by its full dotted path, `platform.stage[3].dwell_after`,
            // as the value messages do. (A key missing from an inline table
            // points at its own line, whose table the header does not name.)
            if let (true, Some(t)) = (header, &table)
                && let Some(key) = missing_field(&message)
            {
                message = format!("missing key `{t}.{key}`");
                table = None;
            }
            ScenarioError::Syntax {
                file: file.to_string(),
                line,
                column,
                message,
                table,
                text: source.to_string(),
            }
        })?;
        let n = &raw.accelerometers.nonorthogonality.0;
        let xyz = |key: &str, v: [f64; 3]| {
            ["x", "y", "z"]
                .into_iter()
                .zip(v)
                .map(|(a, x)| (format!("{key}[{a}]"), x))
                .collect::<Vec<_>>()
        };
        let mut values = vec![
            (
                "platform.rate".to_string(),
                raw.platform.rate.unwrap_or(0.0),
            ),
            ("platform.angle_error".to_string(), raw.platform.angle_error),
            ("run.duration".to_string(), raw.run.duration),
        ];
        values.extend(xyz("accelerometers.bias", raw.accelerometers.bias));
        values.extend(xyz("accelerometers.scale", raw.accelerometers.scale));
        values.extend(xyz("motion.acceleration", raw.motion.acceleration));
        for (k, v) in [
            ("xy", n.xy),
            ("xz", n.xz),
            ("yx", n.yx),
            ("yz", n.yz),
            ("zx", n.zx),
            ("zy", n.zy),
        ] {
            values.push((format!("accelerometers.nonorthogonality.{k}"), v));
        }
        let invalid = |key: &str, value: f64, reason: &str| ScenarioError::Invalid {
            file: file.to_string(),
            key: key.to_string(),
            value: crate::model::schedule::exact::short(value),
            reason: reason.to_string(),
        };
        for (key, value) in &values {
            if !value.is_finite() {
                return Err(invalid(key, *value, "must be a finite number"));
            }
        }
        let noise = match &raw.noise {
            None => None,
            Some(noise) => Some(noise.validate().map_err(|e| ScenarioError::Invalid {
                file: file.to_string(),
                key: e.key,
                value: e.value,
                reason: e.reason.to_string(),
            })?),
        };
        let rate = raw.platform.rate.unwrap_or(0.0);
        if rate < 0.0 {
            return Err(invalid(
                "platform.rate",
                rate,
                "must be >= 0 (reverse the axis to rotate the other way)",
            ));
        }
        let schedule = match (raw.platform.rate, raw.platform.stage) {
            (Some(_), Some(_)) => {
                return Err(invalid(
                    "platform.rate",
                    rate,
                    "give either `rate` (continuous rotation about y) or `[[platform.stage]]` tables, not both",
                ));
            }
            (None, None) => {
                return Err(ScenarioError::Schedule {
                    file: file.to_string(),
                    error: ScheduleError::Missing,
                });
            }
            (Some(_), None) => None,
            (None, Some(stages)) => {
                let schedule = schedule(stages).map_err(|error| ScenarioError::Schedule {
                    file: file.to_string(),
                    error,
                })?;
                if raw.platform.angle_error != 0.0 && !schedule.about_y_only() {
                    return Err(invalid(
                        "platform.angle_error",
                        raw.platform.angle_error,
                        "must be 0 when a stage turns about x or z: the angle error is defined for rotation about y only (measured angle = true angle + dphi)",
                    ));
                }
                Some(schedule)
            }
        };
        if let Some(c) = raw.name.chars().find(|c| c.is_control()) {
            return Err(ScenarioError::Invalid {
                file: file.to_string(),
                key: "name".to_string(),
                value: format!("{:?}", raw.name),
                reason: format!(
                    "holds the control character U+{:04X}: a name is printed in every output",
                    u32::from(c)
                ),
            });
        }
        // An empty name would print as a blank first line of every output.
        if raw.name.trim().is_empty() {
            return Err(ScenarioError::Invalid {
                file: file.to_string(),
                key: "name".to_string(),
                value: format!("{:?}", raw.name),
                reason: "must not be empty: a name titles every output".to_string(),
            });
        }
        if raw.run.duration <= 0.0 {
            return Err(invalid("run.duration", raw.run.duration, "must be > 0 s"));
        }
        Ok(Scenario {
            name: raw.name,
            platform: match schedule {
                Some(schedule) => Platform::Schedule(schedule),
                None => Platform::Continuous(rate),
            },
            angle_error: raw.platform.angle_error,
            bias: raw.accelerometers.bias.into(),
            scale: raw.accelerometers.scale.into(),
            nonorthogonality: Matrix3::new(0.0, n.xy, n.xz, n.yx, 0.0, n.yz, n.zx, n.zy, 0.0),
            acceleration: raw.motion.acceleration.into(),
            duration: raw.run.duration,
            noise,
        })
    }

    /// The value of a model variable in this scenario (`None` for unknowns,
    /// and for a noise parameter when the scenario has no `[noise]`).
    pub fn value(&self, var: &Var) -> Option<f64> {
        Some(match var {
            Var::Symbol(s) => {
                let (i, j) = s.pair();
                match Source::of(var) {
                    Some(Source::Bias) => self.bias[i.index()],
                    Some(Source::ScaleFactor) => self.scale[i.index()],
                    Some(Source::NonOrthogonality) => self.nonorthogonality[(i.index(), j.index())],
                    // A scenario has no [gyroscopes] table yet (issue 18 item 3).
                    Some(Source::GyroBias | Source::GyroScale | Source::GyroNonOrthogonality) => {
                        return None;
                    }
                    None if is_kind(var, &ANGLE_ERROR) => self.angle_error,
                    None if is_kind(var, &MEASURED_ACCELERATION) => self.acceleration[i.index()],
                    None => {
                        let (p, a) = NoiseParameter::of(var)?;
                        self.noise
                            .as_ref()?
                            .value(p, a, self.duration, self.rate()?)
                    }
                }
            }
            Var::Rate => self.rate()?,
            Var::Time => self.duration,
            Var::Pi => std::f64::consts::PI,
            Var::Unknown(_) => return None,
        })
    }

    /// The same scenario turning continuously at `rate` (0: static),
    /// whatever its platform was.
    pub fn with_rate(&self, rate: f64) -> Scenario {
        Scenario {
            platform: Platform::Continuous(rate),
            ..self.clone()
        }
    }

    /// ω of continuous rotation, rad/s; `None` for a schedule.
    pub fn rate(&self) -> Option<f64> {
        match self.platform {
            Platform::Continuous(rate) => Some(rate),
            Platform::Schedule(_) => None,
        }
    }

    /// The schedule, `None` for continuous rotation.
    pub fn schedule(&self) -> Option<&Schedule> {
        match &self.platform {
            Platform::Continuous(_) => None,
            Platform::Schedule(s) => Some(s),
        }
    }

    /// The phase at T by which the rate used, the f64 nearest the decimal
    /// written as `platform.rate`, differs from that exact decimal:
    /// (ω_f64 − ω_decimal)·T, rad (stage angles are read as exact decimals;
    /// a rate as the nearest double, up to 1.1e-16 relative off).
    /// 0 for a schedule.
    pub fn rate_phase_rounding(&self) -> f64 {
        use num_traits::ToPrimitive;
        let Some(rate) = self.rate() else {
            return 0.0;
        };
        let (Ok(decimal), Some(double)) = (
            crate::model::schedule::exact::exact_decimal("platform.rate", rate),
            crate::algebra::rational::Rational::from_float(rate),
        ) else {
            return 0.0;
        };
        (double - decimal).to_f64().unwrap_or(0.0) * self.duration
    }

    /// Number of platform periods in the run, ωT/2π; `None` for a
    /// schedule.
    pub fn periods(&self) -> Option<f64> {
        Some(self.rate()? * self.duration / std::f64::consts::TAU)
    }
}
