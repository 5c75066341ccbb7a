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
//! An optional `[gyroscopes]` table (issue 18) gives the gyro errors, read
//! as the accelerometers' are, with a `mount` (see `scenario/mount.rs`).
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

use std::collections::BTreeMap;
use std::path::Path;

use crate::algebra::symbol::Var;
use crate::model::gyro::Mount;
use crate::model::navigation::Navigation;
use crate::model::noise::Noise;
use crate::model::noise::parameter::NoiseParameter;
use crate::model::scenario::file::{File, context, source_line, table_at};
use crate::model::scenario::gyro_noise::GyroNoise;
use crate::model::schedule::{Platform, Schedule, ScheduleError};
use crate::model::sources::Source;
use crate::model::symbols::{ANGLE_ERROR, MEASURED_ACCELERATION, is_kind};
use nalgebra::{Matrix3, Vector3};

mod file;
pub mod gyro_noise;
mod mount;
mod navigation;
mod validate;

/// A value of a scenario built in code that a scenario file could not
/// hold ([`Scenario::validate`]).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("key `{key}` = {value}: {reason}")]
pub struct InvalidValue {
    /// Dotted key of the value, as a scenario file names it.
    pub key: String,
    /// The offending value.
    pub value: String,
    /// The rule it breaks.
    pub reason: String,
}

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
    /// The values of the error sources, by family ([`FAMILIES`](crate::model::sources::FAMILIES)):
    /// the value of a family's symbol at its (row, column), (i, i) for a
    /// symbol of one axis, so K0 (m/s²) and K1 on the diagonal, K2 (rad)
    /// off it. A family absent from the map is zero ([`Scenario::error`]).
    pub errors: BTreeMap<Source, Matrix3<f64>>,
    /// A_P, m/s².
    pub acceleration: Vector3<f64>,
    /// T, s, > 0.
    pub duration: f64,
    /// Sensor noise ([`Noise`]); `None` when the file has no `[noise]`.
    pub noise: Option<Noise>,
    /// The navigation loop (issue 19); `None` without a `[navigation]`
    /// table: the paper's open-loop integration, every output as before.
    pub navigation: Option<Navigation>,
    /// Where the gyros sit, the `[gyroscopes]` table's `mount` (issue 18);
    /// `None` without one, and then the gyro families are zero. Their
    /// values are in [`Scenario::errors`] with the accelerometers'.
    pub gyro_mount: Option<Mount>,
    /// The gyros' noise ([`GyroNoise`], issue 19): `[gyro_noise]`, only
    /// with [`Scenario::navigation`] and [`Scenario::noise`].
    pub gyro_noise: Option<GyroNoise>,
}

/// Why Δφ must be 0 with the gyros on the block.
const BLOCK_MOUNT_ANGLE: &str = "must be 0 with [gyroscopes] mount = \"block\": a strapdown block has no angle sensor, its attitude comes from the gyros";

/// The key of serde's "missing field `key`" message.
fn missing_field(message: &str) -> Option<&str> {
    message
        .strip_prefix("missing field `")?
        .strip_suffix('`')
        .filter(|key| !key.contains('`'))
}

/// A value error at byte `offset` of the file, reported as the syntax
/// errors are: file:line:column, the table and the line.
fn syntax_at(text: &str, file: &str, offset: usize, message: String) -> ScenarioError {
    let (line, column) = line_column(text, offset);
    let source = text.lines().nth(line - 1).unwrap_or("");
    let source = source.split('#').next().unwrap_or("").trim();
    let header = source.starts_with('[');
    ScenarioError::Syntax {
        file: file.to_string(),
        line,
        column,
        message,
        table: if header { None } else { table_at(text, line) },
        text: if header {
            String::new()
        } else {
            source.to_string()
        },
    }
}

fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, column)
}

/// The platform of a file: a rate (continuous rotation about y) or the
/// schedule of its stages, one or the other.
fn platform(
    rate: Option<f64>,
    stages: Option<Vec<file::StageFile>>,
    file: &str,
    text: &str,
) -> Result<Platform, ScenarioError> {
    let schedule = |error| ScenarioError::Schedule {
        file: file.to_string(),
        error,
    };
    match (rate, stages) {
        (Some(rate), Some(_)) => Err(ScenarioError::Invalid {
            file: file.to_string(),
            key: "platform.rate".to_string(),
            value: crate::model::schedule::exact::short(rate),
            reason: "give either `rate` (continuous rotation about y) or `[[platform.stage]]` tables, not both".to_string(),
        }),
        (None, None) => Err(schedule(ScheduleError::Missing)),
        (Some(rate), None) => Ok(Platform::Continuous(rate)),
        // A rule on one stage's value is said at the value's place.
        (None, Some(stages)) => Ok(Platform::Schedule(file::schedule(&stages).map_err(
            |error| match file::StageFile::offset_of(&stages, &error) {
                Some(offset) => syntax_at(text, file, offset, error.to_string()),
                None => schedule(error),
            },
        )?)),
    }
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
        let angle_error = *raw.platform.angle_error.get_ref();
        // The file's own rules: the platform's shape (a rate or stages, and
        // the schedule's rules) and the noise, whose keys are those of its
        // file form (a scalar or per axis). Every rule on the values is
        // `validate`'s, so that a file and a scenario built in code are held
        // to one set.
        let navigation = match &raw.navigation {
            None => None,
            Some(table) => Some(
                navigation::settings(table, angle_error)
                    .map_err(|e| syntax_at(text, file, e.offset, e.to_string()))?,
            ),
        };
        let gyro_noise = (raw.gyro_noise.as_ref())
            .map(|t| gyro_noise::settings(t, raw.noise.is_some(), raw.navigation.is_some()))
            .transpose()
            .map_err(|e| syntax_at(text, file, e.offset, e.to_string()))?;
        let platform = platform(raw.platform.rate, raw.platform.stage, file, text)?;
        let gyro_mount = raw.gyroscopes.as_ref().and_then(|g| g.1);
        if gyro_mount == Some(Mount::Block) && angle_error != 0.0 {
            // A rule across two tables, said at the value's place.
            let (line, column) = line_column(text, raw.platform.angle_error.span().start);
            let source = text.lines().nth(line - 1).unwrap_or("");
            return Err(ScenarioError::Syntax {
                file: file.to_string(),
                line,
                column,
                message: format!(
                    "key `platform.angle_error` = {}: {BLOCK_MOUNT_ANGLE}",
                    crate::model::schedule::exact::short(angle_error)
                ),
                table: Some("platform".to_string()),
                text: source.split('#').next().unwrap_or("").trim().to_string(),
            });
        }
        let mut errors = raw.accelerometers.0;
        errors.extend(raw.gyroscopes.map(|g| g.0).unwrap_or_default());
        let mut scenario = Scenario {
            name: raw.name,
            platform,
            angle_error,
            errors,
            acceleration: raw.motion.acceleration.into(),
            duration: raw.run.duration,
            noise: None,
            navigation,
            gyro_mount,
            gyro_noise: None, // set with the noise: validate wants [noise] first
        };
        scenario.validate().map_err(|e| ScenarioError::Invalid {
            file: file.to_string(),
            key: e.key,
            value: e.value,
            reason: e.reason,
        })?;
        if let Some(noise) = &raw.noise {
            scenario.noise = Some(noise.validate().map_err(|e| ScenarioError::Invalid {
                file: file.to_string(),
                key: e.key,
                value: e.value,
                reason: e.reason.to_string(),
            })?);
        }
        scenario.gyro_noise = gyro_noise;
        Ok(scenario)
    }

    /// The value of a model variable in this scenario (`None` for unknowns,
    /// for a noise parameter when the scenario has no `[noise]` and for ω_s
    /// when it has no `[navigation]`).
    pub fn value(&self, var: &Var) -> Option<f64> {
        Some(match var {
            Var::Symbol(s) => {
                let (i, j) = s.pair();
                match Source::of(var) {
                    Some(source) => self.error(source)[(i.index(), j.index())],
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
            // ω_s = √(g/R) of the `[navigation]` table; none without it.
            Var::SchulerRate => self.navigation.as_ref()?.schuler_frequency(),
            Var::Time => self.duration,
            Var::Pi => std::f64::consts::PI,
            Var::Unknown(_) => return None,
        })
    }

    /// The values of a source family's symbols, at their (row, column)
    /// ([`Scenario::errors`]); zero for a family the scenario does not
    /// set.
    pub fn error(&self, source: Source) -> Matrix3<f64> {
        self.errors
            .get(&source)
            .copied()
            .unwrap_or_else(Matrix3::zeros)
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
