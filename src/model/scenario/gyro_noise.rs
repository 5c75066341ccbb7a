//! The `[gyro_noise]` table of a scenario file (issue 19): the gyros'
//! noise, read with each value's place in the file so that a bad value is
//! reported at its line and column with its key:
//!
//! ```toml
//! [gyro_noise]
//! angle_random_walk = 0.15   # white rate noise, deg/√h
//! bias_instability = 0.5     # first-order Gauss–Markov bias, steady-state σ, deg/h
//! correlation_time = 300.0   # its τ, s
//! ```
//!
//! All three keys are required; each is a number (every axis) or
//! `[x, y, z]`, per block axis, the axes independent; 0 turns a process
//! off. The noise is in the block frame and enters ψ as C(t)ᵀ·n(t), as G0
//! does. The bias starts in its stationary law, as the accelerometers'
//! does. The table needs a `[noise]` table beside it (whose processes may
//! be 0: the Monte-Carlo seed lives there) and a `[navigation]` table (the
//! gyros' noise is modelled only through the navigation loop).
//!
//! ```
//! use rotmod::Scenario;
//! let text = rotmod::model::scenario::PAPER_EXPERIMENT.to_string()
//!     + "[noise]\nvelocity_random_walk = 0.0\nbias_instability = 0.0\ncorrelation_time = 0.0\n\
//!        bias_random_walk = 0.0\nseed = 1\n[navigation]\n\
//!        [gyro_noise]\nangle_random_walk = 0.15\nbias_instability = [0.5, 0.5, 0.2]\ncorrelation_time = 300\n";
//! let g = Scenario::parse(&text, "g.toml").unwrap().gyro_noise.unwrap();
//! assert_eq!(g.bias_instability.z, 0.2);
//! // 0.15 deg/√h is 0.15·(π/180)/60 rad/√s.
//! assert!((g.white_density().x.sqrt() - 0.15_f64.to_radians() / 60.0).abs() < 1e-20);
//! ```

use nalgebra::Vector3;
use serde::Deserialize;
use toml::Spanned;

/// The gyros' noise, per axis of the block, in the units of a data sheet.
#[derive(Clone, Debug, PartialEq)]
pub struct GyroNoise {
    /// White rate noise as angle random walk, deg/√h.
    pub angle_random_walk: Vector3<f64>,
    /// Steady-state σ of the Gauss–Markov bias (bias instability), deg/h.
    pub bias_instability: Vector3<f64>,
    /// Its correlation time τ, s (> 0 where the bias instability is set).
    pub correlation_time: Vector3<f64>,
}

impl GyroNoise {
    /// The white rate noise's density per axis, rad²/s (ARW in rad/√s,
    /// squared: deg/√h · (π/180) / 60).
    pub fn white_density(&self) -> Vector3<f64> {
        self.angle_random_walk.map(|v| {
            let n = v.to_radians() / 60.0;
            n * n
        })
    }

    /// The bias's steady-state σ per axis, rad/s (deg/h · (π/180) / 3600).
    pub fn instability(&self) -> Vector3<f64> {
        self.bias_instability.map(|v| v.to_radians() / 3600.0)
    }
}

/// The table as the file writes it: each value with its span.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct GyroNoiseFile {
    angle_random_walk: Spanned<toml::Value>,
    bias_instability: Spanned<toml::Value>,
    correlation_time: Spanned<toml::Value>,
}

/// A bad value of the table, at byte `offset` of the file.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct GyroNoiseValueError {
    /// Where the value starts in the file, bytes.
    pub(super) offset: usize,
    /// Its dotted key, with the axis when one axis is at fault.
    pub(super) key: String,
    /// The value as the file writes it.
    pub(super) value: String,
    /// The rule it breaks.
    pub(super) reason: String,
}

impl std::fmt::Display for GyroNoiseValueError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "`{}` = {}: {}", self.key, self.value, self.reason)
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// A number or exactly three, each finite and ≥ 0.
fn per_axis(
    key: &'static str,
    v: &Spanned<toml::Value>,
    unit: &str,
) -> Result<Vector3<f64>, GyroNoiseValueError> {
    let bad = |key: String, value: String, reason: String| GyroNoiseValueError {
        offset: v.span().start,
        key,
        value,
        reason,
    };
    let number = |x: &toml::Value| match x {
        toml::Value::Float(f) => Some(*f),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    let whole = format!("gyro_noise.{key}");
    let shape = "expected a number or exactly 3 numbers [x, y, z]".to_string();
    let values: Vec<f64> = match v.get_ref() {
        toml::Value::Array(items) => {
            let numbers: Option<Vec<f64>> = items.iter().map(number).collect();
            match numbers {
                Some(n) if n.len() == 3 => n,
                _ => return Err(bad(whole, v.get_ref().to_string(), shape)),
            }
        }
        x => match number(x) {
            Some(n) => vec![n; 3],
            None => return Err(bad(whole, x.to_string(), shape)),
        },
    };
    let scalar = !matches!(v.get_ref(), toml::Value::Array(_));
    for (i, x) in values.iter().enumerate() {
        if !(x.is_finite() && *x >= 0.0) {
            let key = if scalar {
                whole.clone()
            } else {
                format!("{whole}[{}]", AXES[i])
            };
            return Err(bad(
                key,
                crate::model::schedule::exact::short(*x),
                format!("must be a finite number >= 0 of {unit} (0 turns the process off)"),
            ));
        }
    }
    Ok(Vector3::from_column_slice(&values))
}

impl GyroNoiseFile {
    /// The noise, each key checked; the first bad value is the error.
    pub(super) fn settings(&self) -> Result<GyroNoise, GyroNoiseValueError> {
        let noise = GyroNoise {
            angle_random_walk: per_axis(
                "angle_random_walk",
                &self.angle_random_walk,
                "deg/sqrt(h)",
            )?,
            bias_instability: per_axis("bias_instability", &self.bias_instability, "deg/h")?,
            correlation_time: per_axis("correlation_time", &self.correlation_time, "s")?,
        };
        for (i, axis) in AXES.iter().enumerate() {
            if noise.bias_instability[i] > 0.0 && noise.correlation_time[i] == 0.0 {
                let scalar = !matches!(self.correlation_time.get_ref(), toml::Value::Array(_));
                return Err(GyroNoiseValueError {
                    offset: self.correlation_time.span().start,
                    key: if scalar {
                        "gyro_noise.correlation_time".to_string()
                    } else {
                        format!("gyro_noise.correlation_time[{axis}]")
                    },
                    value: "0".to_string(),
                    reason: format!(
                        "must be > 0 s where bias_instability is set ({} deg/h on {}): a Gauss-Markov bias needs a correlation time",
                        crate::model::schedule::exact::short(noise.bias_instability[i]),
                        axis
                    ),
                });
            }
        }
        Ok(noise)
    }
}

/// The table-level rules: `[gyro_noise]` needs `[noise]` and
/// `[navigation]` beside it; the error is reported at its header.
pub(super) fn settings(
    table: &Spanned<GyroNoiseFile>,
    has_noise: bool,
    has_navigation: bool,
) -> Result<GyroNoise, GyroNoiseValueError> {
    let noise = table.get_ref().settings()?;
    let missing = |needed: &str, why: &str| GyroNoiseValueError {
        offset: table.span().start,
        key: "gyro_noise".to_string(),
        value: "{ ... }".to_string(),
        reason: format!("needs a [{needed}] table beside it: {why}"),
    };
    if !has_noise {
        return Err(missing(
            "noise",
            "the accelerometers' noise and the Monte-Carlo seed live there (its processes may be 0)",
        ));
    }
    if !has_navigation {
        return Err(missing(
            "navigation",
            "the gyros' noise is modelled only through the navigation loop; without it the noise sigma would leave the gyros out",
        ));
    }
    Ok(noise)
}

/// The same rules for a scenario built in code: the first broken one as
/// (key, value, reason).
pub(super) fn check_built(
    noise: &GyroNoise,
    has_noise: bool,
    has_navigation: bool,
) -> Result<(), (String, f64, String)> {
    let keys = [
        ("angle_random_walk", &noise.angle_random_walk, "deg/sqrt(h)"),
        ("bias_instability", &noise.bias_instability, "deg/h"),
        ("correlation_time", &noise.correlation_time, "s"),
    ];
    for (key, v, unit) in keys {
        for (i, x) in v.iter().enumerate() {
            if !(x.is_finite() && *x >= 0.0) {
                return Err((
                    format!("gyro_noise.{key}[{}]", AXES[i]),
                    *x,
                    format!("must be a finite number >= 0 of {unit} (0 turns the process off)"),
                ));
            }
            if key == "correlation_time" && noise.bias_instability[i] > 0.0 && *x == 0.0 {
                return Err((
                    format!("gyro_noise.correlation_time[{}]", AXES[i]),
                    *x,
                    "must be > 0 s where bias_instability is set: a Gauss-Markov bias needs a correlation time".to_string(),
                ));
            }
        }
    }
    for (has, needed) in [(has_noise, "noise"), (has_navigation, "navigation")] {
        if !has {
            return Err((
                "gyro_noise".to_string(),
                f64::NAN,
                format!("needs a [{needed}] table beside it (Scenario::{needed} is None)"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct Only {
        gyro_noise: Spanned<GyroNoiseFile>,
    }

    fn read(body: &str, noise: bool, navigation: bool) -> Result<GyroNoise, String> {
        let text = format!("[gyro_noise]\n{body}\n");
        let file: Only = toml::from_str(&text).map_err(|e| e.message().to_string())?;
        settings(&file.gyro_noise, noise, navigation).map_err(|e| e.to_string())
    }

    const GOOD: &str =
        "angle_random_walk = 0.15\nbias_instability = [0.5, 0.4, 0.3]\ncorrelation_time = 300";

    #[test]
    fn a_good_table_is_read_per_axis() {
        let g = read(GOOD, true, true).unwrap();
        assert_eq!(g.angle_random_walk, Vector3::repeat(0.15));
        assert_eq!(g.bias_instability, Vector3::new(0.5, 0.4, 0.3));
        assert_eq!(g.correlation_time, Vector3::repeat(300.0));
    }

    #[test]
    fn each_bad_value_names_its_key_and_value() {
        let cases = [
            (
                "angle_random_walk = -0.1\nbias_instability = 0\ncorrelation_time = 0",
                "`gyro_noise.angle_random_walk` = -0.1: must be a finite number >= 0 of deg/sqrt(h) (0 turns the process off)",
            ),
            (
                "angle_random_walk = 0\nbias_instability = [0.5, nan, 0]\ncorrelation_time = 10",
                "`gyro_noise.bias_instability[y]` = NaN: must be a finite number >= 0 of deg/h (0 turns the process off)",
            ),
            (
                "angle_random_walk = 0\nbias_instability = [0.5, 1]\ncorrelation_time = 10",
                "`gyro_noise.bias_instability` = [0.5, 1]: expected a number or exactly 3 numbers [x, y, z]",
            ),
            (
                "angle_random_walk = \"low\"\nbias_instability = 0\ncorrelation_time = 0",
                "`gyro_noise.angle_random_walk` = \"low\": expected a number or exactly 3 numbers [x, y, z]",
            ),
            (
                "angle_random_walk = 0\nbias_instability = [0, 0, 0.5]\ncorrelation_time = [10, 10, 0]",
                "`gyro_noise.correlation_time[z]` = 0: must be > 0 s where bias_instability is set (0.5 deg/h on z): a Gauss-Markov bias needs a correlation time",
            ),
        ];
        for (body, message) in cases {
            assert_eq!(read(body, true, true).unwrap_err(), message, "{body}");
        }
        assert!(
            read("angle_random_walk = 0\nbias_instability = 0", true, true)
                .unwrap_err()
                .starts_with("missing field `correlation_time`")
        );
        assert!(
            read(&format!("{GOOD}\nseed = 3"), true, true)
                .unwrap_err()
                .starts_with("unknown field `seed`")
        );
        assert!(
            read(GOOD, false, true)
                .unwrap_err()
                .starts_with("`gyro_noise` = { ... }: needs a [noise] table beside it")
        );
        assert!(
            read(GOOD, true, false)
                .unwrap_err()
                .starts_with("`gyro_noise` = { ... }: needs a [navigation] table beside it")
        );
    }
}
